"""The runtime of the generated C library: its support code (``runtime/support.c``: the
block size and the failure helper), the tabulated callback (``runtime/table1.h``, ``.c``) and
the helper functions of :mod:`brushsym.codegen.runtime`, each a file ``runtime/<helper>.c``
(``.c.in``: a template whose ``@NAME@`` placeholders are computed literals), copied into the
generated source."""

from __future__ import annotations

import functools

import sympy as sp

from brushsym.symbolic import special

from ... import runtime as common
from ...printing import SinOver
from ...sources import fill, read

PACKAGE = __package__

#: names of the helper functions in the generated source
NAMES = {special.Sinc: "brushsym_sinc_", SinOver: "brushsym_sin_over_",
         special.Atan2c: "brushsym_atan2c_", special.Ediv: "brushsym_ediv_",
         special.EllipseDepth: "brushsym_ellipse_depth_", sp.Min: "brushsym_min_",
         sp.Max: "brushsym_max_", sp.sign: "brushsym_sign_", sp.sin: "brushsym_sin_",
         sp.cos: "brushsym_cos_"}


def support() -> str:
    """The source's support code (block size, ``brushsym_fail_``)."""
    return read(PACKAGE, "runtime/support.c")


def table1_declaration() -> list:
    """Header lines of the tabulated callback ``brushsym_table1`` (a blank line last)."""
    return read(PACKAGE, "runtime/table1.h").rstrip("\n").split("\n") + [""]


def table1_source() -> list:
    """Source lines of ``brushsym_table1_eval``."""
    return read(PACKAGE, "runtime/table1.c").rstrip("\n").split("\n")


def sincos() -> str:
    """The source of the ``sincos`` helper (polynomials for small arguments)."""
    return fill(read(PACKAGE, "runtime/sincos.c.in"), **common.sincos_pieces())


@functools.lru_cache(maxsize=None)
def helper_source(name) -> str:
    """The C source of helper ``name``."""
    if name == "atan2c":
        return fill(read(PACKAGE, "runtime/atan2c.c.in"), ATAN_TAIL=common._ATAN_TAIL,
                    ATAN_BOUND=common._ATAN_BOUND)
    if name in ("ediv_series", "ediv_near"):
        pieces = common.ediv_series_pieces(name[len("ediv_"):])
        values = {k: pieces[k] for k in ("TIER", "RADIUS", "TERMS")}
        return fill(read(PACKAGE, "runtime/ediv_series.c.in"), STEPS=pieces["c_steps"], **values)
    if name == "sincos":
        return sincos()
    return read(PACKAGE, f"runtime/{name}.c")


def source(names) -> str:
    """The C sources of helpers ``names`` (in that order), as one text."""
    return "\n\n".join(helper_source(n).strip("\n") for n in names if helper_source(n))
