"""The runtime of the generated NumPy module: its support code (``runtime/runtime.py``: the
argument checks, :class:`InputError`, broadcasting, chunking) and the helper functions of
:mod:`brushsym.codegen.runtime`, each a file ``runtime/<helper>.py`` (``.py.in``: a template
whose ``@NAME@`` placeholders are computed literals), copied into the generated module."""

from __future__ import annotations

import functools

from brushsym.symbolic import special

from ... import runtime as common
from ...printing import SinOver
from ...sources import fill, read

PACKAGE = __package__

#: names of the helper functions in the generated module
NAMES = {special.Sinc: "_brushsym_sinc", SinOver: "_brushsym_sin_over",
         special.Atan2c: "_brushsym_atan2c", special.Ediv: "_brushsym_ediv",
         special.EllipseDepth: "_brushsym_ellipse_depth"}


def support() -> str:
    """The module's support code (imports, InputError, argument checks, broadcasting)."""
    return read(PACKAGE, "runtime/runtime.py")


@functools.lru_cache(maxsize=None)
def helper_source(name) -> str:
    """The NumPy source of helper ``name`` ('' if NumPy needs none: sincos, minmax, sign)."""
    if name == "atan2c":
        return fill(read(PACKAGE, "runtime/atan2c.py.in"), ATAN_TAIL=common._ATAN_TAIL,
                    ATAN_BOUND=common._ATAN_BOUND)
    if name in ("ediv_series", "ediv_near"):
        pieces = common.ediv_series_pieces(name[len("ediv_"):])
        values = {k: pieces[k] for k in ("TIER", "RADIUS", "TERMS", "TABLES")}
        return fill(read(PACKAGE, "runtime/ediv_series.py.in"), STEPS=pieces["py_steps"], **values)
    if name in ("sincos", "minmax", "sign"):
        return ""
    return read(PACKAGE, f"runtime/{name}.py")


def source(names) -> str:
    """The NumPy sources of helpers ``names`` (in that order), as one text."""
    return "\n\n\n".join(helper_source(n).strip("\n") for n in names if helper_source(n))
