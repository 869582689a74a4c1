"""The support functions of the generated code, backend by backend the same: which helper
implements which function (the special functions of :mod:`brushsym.symbolic.special`, and ``Min``,
``Max``, ``sign``, ``sin``, ``cos`` in C), which helpers a set of expressions needs
(:func:`used_helpers`, each after those it calls) and the computed pieces of their sources
(literals of series coefficients).  The sources themselves are files of each backend
(``backends/numpy/runtime/*.py``, ``backends/c/runtime/*.c``), read by
:mod:`brushsym.codegen.backends.numpy.runtime` and :mod:`brushsym.codegen.backends.c.runtime`;
a helper is emitted only when a kernel uses it, so that files whose kernels use none of them
do not change.  NumPy and C perform the same floating-point operations in the same order.
The algorithms and their measured accuracies are described in ``benchmarks/README.md``.
"""

from __future__ import annotations

import dataclasses

import sympy as sp

from brushsym.symbolic import special

from . import dag
from .printing import SinOver, float_literal


@dataclasses.dataclass(frozen=True)
class Helper:
    """A support function: its name, the helpers it calls, whether its C source needs
    ``<complex.h>``."""
    name: str
    requires: tuple = ()  # helpers called by this one
    complex_h: bool = False  # the C source needs <complex.h>


def _lit(v):
    """A rational as the literal of its correctly rounded double."""
    v = sp.Rational(v)
    return float_literal(int(v.p) / int(v.q))  # int / int is correctly rounded


def _horner(coefs, var):
    """``c0 + var*(c1 + var*(...))`` (the same text in Python and C)."""
    text = _lit(coefs[-1])
    for c in reversed(coefs[:-1]):
        text = f"{_lit(c)} + {var} * ({text})"
    return text


# ---------------------------------------------------------------------------
# Atan2c: the computed pieces of its sources
# ---------------------------------------------------------------------------
_ATAN_TAIL = _horner(special.ATAN_SERIES[1:], "t2")
_ATAN_BOUND = _lit(special.ATAN2C_SERIES_BOUND)


# ---------------------------------------------------------------------------
# Ediv: the computed pieces of its series helpers (both backends: the same operations)
# ---------------------------------------------------------------------------
def ediv_series_pieces(tier):
    """The computed pieces of the templates ``ediv_series.py.in`` / ``ediv_series.c.in`` of the
    helper ``ediv_<tier>`` (``tier``: ``"series"`` or ``"near"``): its radius and number of
    terms, the coefficient tables (NumPy, the series tier only) and the Horner steps of each
    backend (``py_steps``, ``c_steps``)."""
    terms, radius = ((special.EDIV_SERIES_TERMS, special.EDIV_SERIES_RADIUS) if tier == "series"
                     else (special.EDIV_NEAR_TERMS, special.EDIV_NEAR_RADIUS))
    alpha, beta = special.ediv_series_coefficients(terms)
    a = [_lit(c) for c in alpha]  # alpha_1 .. alpha_M
    b = [_lit(c) for c in beta]  # beta_0 .. beta_{M-1}
    M = len(a)
    # A(x) = sum_{m>=1} alpha_m x^m and B(x) = sum_{m>=0} beta_m x^m split again by parity,
    # F(x) = Fe(x^2) + x Fo(x^2): F[u, v] = (u + v) (Fe[U, V] + u Fo[U, V]) + Fo(V), U = u^2,
    # V = v^2 (chains of half the length, which run in parallel)
    cA = ["0.0"] + a
    parts = dict(ae=cA[0::2], ao=cA[1::2], be=b[0::2], bo=b[1::2])

    def table(name, values):
        rows = [", ".join(values[i:i + 4]) + "," for i in range(0, len(values), 4)]
        return [f"{name} = ("] + [f"    {r}" for r in rows] + [")"]

    def dd_lines(name, cs, end=";"):
        """F[U, V] of F = sum cs[j] X^j (synthetic division, Horner's scheme)."""
        out = [f"{name}b = {name}d = {cs[-1]}" if end == "" else
               f"double {name}b = {cs[-1]}, {name}d = {name}b;"]
        for c in cs[-2:0:-1]:
            out += [f"{name}b = {c} + U * {name}b{end}", f"{name}d = {name}b + V * {name}d{end}"]
        return out

    def horner_lines(name, cs, end=";"):
        out = [f"{name} = {cs[-1]}" if end == "" else f"double {name} = {cs[-1]};"]
        for c in cs[-2::-1]:
            out.append(f"{name} = {c} + V * {name}{end}")
        return out

    tables = ""
    if tier == "series":
        tables = "\n".join([f"#: Ediv's series: alpha_1 .. alpha_{M}, beta_0 .. beta_{M - 1} "
                            f"(brushsym.symbolic.special)", *table("_BRUSHSYM_EDIV_ALPHA", a),
                            *table("_BRUSHSYM_EDIV_BETA", b), "", "", ""])
    py, c = [], []
    for nm in ("ae", "ao", "be", "bo"):
        py += ["    " + ln for ln in dd_lines(nm, parts[nm], end="")]
        c += ["    " + ln for ln in dd_lines(nm, parts[nm])]
    for nm, cs in (("aov", parts["ao"]), ("bov", parts["bo"]), ("bev", parts["be"])):
        py += ["    " + ln for ln in horner_lines(nm, cs, end="")]
        c += ["    " + ln for ln in horner_lines(nm, cs)]
    return dict(TIER=tier, RADIUS=str(radius), TERMS=str(terms), TABLES=tables,
                py_steps="\n".join(py), c_steps="\n".join(c))


#: every helper, in the order their sources are emitted (sincos, minmax, sign: C only)
HELPERS = {h.name: h for h in (
    Helper("sinc"),
    Helper("sin_over"),
    Helper("atan2c"),
    Helper("ediv_series"),
    Helper("ediv_near"),
    Helper("ediv", ("ediv_series", "ediv_near"), complex_h=True),
    Helper("double_double"),
    Helper("ellipse_depth", ("double_double",)),
    Helper("sincos"),
    Helper("minmax"),
    Helper("sign"),
)}


def sincos_pieces():
    """The computed pieces of the C ``sincos`` helper: the bound of its polynomials and the
    Horner steps of the sine's and the cosine's."""
    def steps(cs):
        return "\n".join([f"    double h = {_lit(cs[-1])};"]
                         + [f"    h = {_lit(c)} + w * h;" for c in cs[-2::-1]])

    return dict(BOUND=_lit(special.SINCOS_SERIES_BOUND), SIN_STEPS=steps(special.SIN_SERIES[1:]),
                COS_STEPS=steps(special.COS_SERIES[1:]))


#: the expression type each helper implements
FUNCTION_HELPERS = {
    special.Sinc: "sinc",
    SinOver: "sin_over",
    special.Atan2c: "atan2c",
    special.Ediv: "ediv",
    special.EllipseDepth: "ellipse_depth",
    sp.sin: "sincos",  # C only
    sp.cos: "sincos",
    sp.Min: "minmax",
    sp.Max: "minmax",
    sp.sign: "sign",
}


def used_helpers(exprs) -> list:
    """Names of the helpers the expressions need, each after those it calls, in
    a fixed order (that of :data:`HELPERS`)."""
    found = set()
    for e in exprs:
        for node in dag.nodes(e):
            name = FUNCTION_HELPERS.get(type(node))
            if name:
                found.add(name)
    out = []

    def add(name):
        if name in out:
            return
        for dep in HELPERS[name].requires:
            add(dep)
        out.append(name)

    for name in HELPERS:
        if name in found:
            add(name)
    return out


def needs_complex_h(names) -> bool:
    """Whether the C sources of helpers ``names`` need ``<complex.h>``."""
    return any(HELPERS[n].complex_h for n in names)
