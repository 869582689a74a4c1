"""The NumPy backend: the generated module ``brushsym_numeric.py`` (:mod:`.printer`, its
support code and helpers in ``runtime/``, the quadrature drivers in :mod:`.quadrature`)."""

from __future__ import annotations

from ...quadrature import plain
from .printer import render_module
from .quadrature import render_numpy

#: the file this backend writes
MODULE = "brushsym_numeric.py"


def render(kernels, header) -> dict:
    """File name -> text of the backend's files; ``header(title, style)`` gives the
    do-not-edit header."""
    text = render_module(plain(kernels), header("NumPy evaluators of brushsym", "py"))
    return {MODULE: text + render_numpy(kernels)}
