"""The error messages of the generated code, shared by every backend: each backend reports a
violated condition, a non-finite output or a non-finite callback value in these words, worded
as :class:`brushsym.errors.InputError` (so a C error message and the NumPy exception read the
same)."""

from __future__ import annotations

from brushsym.errors import InputError


def message(condition, equation=None) -> str:
    """The error message, worded exactly as InputError's (without the detail)."""
    return str(InputError(condition, equation))


def output_text(o) -> str:
    """The condition an output ``o`` (an :class:`~brushsym.codegen.ir.OutInfo`) must meet."""
    return f"finite output {o.name} ({o.doc}, {o.unit})"


def callback_text(cb) -> str:
    """The condition the values of callback ``cb`` must meet."""
    return f"finite values of the callback {cb.name}"
