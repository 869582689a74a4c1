"""The C99 backend: the generated library ``brushsym_numeric.h`` / ``.c`` (:mod:`.printer`,
its support code and helpers in ``runtime/``, the quadrature drivers in :mod:`.quadrature`)."""

from __future__ import annotations

from ...quadrature import plain
from .printer import render_library
from .quadrature import render_c

#: the files this backend writes
HEADER = "brushsym_numeric.h"
SOURCE = "brushsym_numeric.c"


def render(kernels, header) -> dict:
    """File name -> text of the backend's files; ``header(title, style)`` gives the
    do-not-edit header."""
    h, c = render_library(plain(kernels), header("C99 evaluators of brushsym", "c"), HEADER,
                          drivers=render_c(kernels))
    return {HEADER: h, SOURCE: c}
