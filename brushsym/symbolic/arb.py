"""High-precision references of the special functions, certified by interval arithmetic.

The four functions of :mod:`brushsym.symbolic.special` (:class:`~brushsym.symbolic.special.Sinc`,
:class:`~brushsym.symbolic.special.Atan2c`, :class:`~brushsym.symbolic.special.Ediv`,
:class:`~brushsym.symbolic.special.EllipseDepth`) evaluated at double-precision arguments with
the ball arithmetic of Arb (python-flint's ``flint.arb``): each value is computed as a ball
(midpoint and radius) that is guaranteed to contain the exact value of the function at the
given (binary, exact) arguments, and the working precision is raised until the ball's
*relative* radius is below the requested accuracy.  The error bound of each reference value
is therefore certified by interval arithmetic (resting on the correctness of Arb and of the
closed forms below, which the exact tests of :mod:`brushsym.symbolic.special` check against
the definitions); the values are not "proved" in any other sense.

The closed forms evaluated:

``Sinc(z)``
    ``arb.sinc`` (``sin(z)/z``, 1 at 0); near the zeros ``k pi`` the ball widens and the
    precision is raised.
``Atan2c(p, n, d)``
    ``atan2(p*n, d)/p`` (``p*n`` is exact in ball arithmetic: no underflow), ``n/d`` at
    ``p = 0`` if ``d > 0``, NaN if ``d <= 0`` (undefined there, as in
    :func:`~brushsym.symbolic.special.mp_atan2c`).
``Ediv(p, q)``
    ``(E(p) - E(q))/(p - q)`` with ``E(t) = exp(i t/2) sinc(t/2)``, ``(exp(i p) - E(p))/p``
    at ``p = q``, ``i/2`` at ``p = q = 0``.  Each of the real and imaginary parts is
    certified to the relative accuracy separately; the starting precision covers the
    cancellation estimated from the magnitudes (as in
    :func:`~brushsym.symbolic.special.mp_ediv`), further cancellation (near the zeros
    ``(2 pi j, 2 pi k)``) shows as a wide ball and raises it.  At ``q = -p`` the real part is
    exactly 0 (``E(-t)`` is the conjugate of ``E(t)`` for real ``t``), which no ball of
    positive radius could certify relatively, so it is set to 0 there.
``EllipseDepth(x, y, a, b)``
    ``((a b)**2 - (b x)**2 - (a y)**2)/(a b)**2`` at a precision that holds the products
    exactly (and the sums, unless the terms' exponents lie far apart: then the ball shows
    the rounding and the precision is raised), so no cancellation is left but in the ball (no cancellation is left; NaN if ``a`` or ``b``
    is 0).

:func:`references` evaluates many points of one function and returns them in the
double-double format the accuracy tests compare with (``hi + lo``, ``hi = fl(v)``,
``lo = fl(v - hi)`` with ``v`` the midpoint).  Points are evaluated in one pass at a starting
precision; only those whose ball is not yet tight enough are evaluated again, at a precision
raised by the bits missing (so most points cost one evaluation).  A point that cannot be
certified below :data:`MAX_PREC` bits raises :class:`CertificationError`.
"""

from __future__ import annotations

import math

import numpy as np
from flint import acb, arb, ctx

from brushsym.errors import require

__all__ = ["CertificationError", "FUNCTIONS", "MAX_PREC", "bits_for_digits", "ball",
           "references", "to_dd"]

#: the largest working precision (bits) tried before a point is refused
MAX_PREC = 1 << 15
#: guard bits of the first evaluation
GUARD = 24


class CertificationError(ArithmeticError):
    """A reference value could not be certified to the requested accuracy."""


def bits_for_digits(dps):
    """Relative accuracy (bits) equivalent to ``dps`` decimal digits: the precision mpmath
    uses at ``mp.dps = dps`` (169 bits for 50 digits), so that a certified radius below
    ``2**-bits`` is at least as accurate as an mpmath evaluation at ``dps`` digits."""
    return max(1, int(round((int(dps) + 1) * 3.3219280948873626)))


def _mag(v):
    """``floor(log2(abs(v))) + 1`` of a nonzero float (the exponent of ``frexp``)."""
    return math.frexp(v)[1]


# ---------------------------------------------------------------------------
# the balls, at the current ctx.prec: (real part, imaginary part or None)
# ---------------------------------------------------------------------------
#: the value of a function where it is undefined (Atan2c at p = 0 with d <= 0, EllipseDepth
#: with a or b = 0): NaN in the references; any other NaN ball is not certified
UNDEFINED = "undefined"


def _sinc(z):
    return arb(z).sinc(), None


def _atan2c(p, n, d):
    if p == 0:
        if d > 0:
            return arb(n) / arb(d), None
        return UNDEFINED, None
    P = arb(p)
    return arb.atan2(P * arb(n), arb(d)) / P, None


def _E(t):
    h = t * 0.5
    s, c = h.sin_cos()
    g = h.sinc()
    return c * g, s * g


def _ediv(p, q):
    if p == 0 and q == 0:
        return arb(0), arb(0.5)
    P = arb(p)
    if p == q:
        s, c = P.sin_cos()
        er, ei = _E(P)
        nr, ni, den = c - er, s - ei, P
    else:
        Q = arb(q)
        ar, ai = _E(P)
        br, bi = _E(Q)
        nr, ni, den = ar - br, ai - bi, P - Q
    re = arb(0) if p == -q else nr / den
    return re, ni / den


def _depth(x, y, a, b):
    if a == 0 or b == 0:
        return UNDEFINED, None
    X, Y, A, B = arb(x), arb(y), arb(a), arb(b)
    ab, bx, ay = A * B, B * X, A * Y
    den = ab * ab
    return (den - bx * bx - ay * ay) / den, None


def _depth_extra(x, y, a, b):
    """Bits that keep the products of ``_depth`` exact (four 53-bit factors) and its sums
    exact unless the terms' exponents lie far apart."""
    return 240


def _ediv_extra(p, q):
    """Bits the numerator of Ediv is expected to cancel (the estimate of mp_ediv)."""
    if p == q or p == 0 and q == 0:
        big = max(abs(p), abs(q))
        return 30 + (max(0, -_mag(big)) * 2 if big else 0)
    diff, total = p - q, p + q  # rounded: an estimate only, the balls are checked
    big = max(abs(p), abs(q))
    gap = _mag(diff)
    return (30 + max(0, -gap) + max(0, -_mag(total if total != 0 else big))
            + max(0, _mag(big) - gap))


FUNCTIONS = {"sinc": _sinc, "atan2c": _atan2c, "ediv": _ediv, "depth": _depth}
_EXTRA = {"ediv": _ediv_extra, "depth": _depth_extra}


def _accuracy(part):
    """Certified relative accuracy (bits) of a ball: exact balls (also an exact 0) are
    infinitely accurate, a NaN ball not at all; :data:`UNDEFINED` (and the absent imaginary
    part, None) need no certificate."""
    if part is None or part is UNDEFINED:
        return math.inf
    if part.is_nan():
        return -math.inf
    if part.is_exact():
        return math.inf
    return part.rel_accuracy_bits()


def to_dd(part):
    """A ball's midpoint as the double-double ``(hi, lo)``: ``hi`` the nearest double,
    ``lo`` the nearest double to the rest (computed exactly at the current precision)."""
    if part is None:
        return 0.0, 0.0
    if part is UNDEFINED:
        return math.nan, math.nan
    m = part.mid()
    hi = float(m)
    return hi, float(m - hi)


def ball(name, args, bits, prec=None, evaluate=None):
    """The certified ball(s) ``(re, im)`` (``im`` None for the real functions) of one point,
    and the precision used: raised from ``prec`` (default ``bits`` plus guard bits and the
    expected cancellation) until every part has relative radius below ``2**-bits``.
    ``evaluate`` replaces the closed form (for tests of the certification)."""
    fn = evaluate or FUNCTIONS[name]
    if prec is None:
        prec = bits + GUARD + (_EXTRA[name](*args) if name in _EXTRA else 0)
    old = ctx.prec
    try:
        while True:
            if prec > MAX_PREC:
                raise CertificationError(
                    f"{name}{tuple(args)}: not certified to {bits} bits at {MAX_PREC} bits of "
                    f"working precision")
            ctx.prec = prec
            parts = fn(*args)
            acc = min(_accuracy(v) for v in parts)
            if acc >= bits:
                return parts, prec
            # the bits missing, and at least half as many again (a ball that does not
            # tighten reaches the limit in a few steps)
            prec = max(prec * 3 // 2, prec + (bits - max(acc, 0)) + 32)
    finally:
        ctx.prec = old


def references(name, args, dps=50, evaluate=None):
    """Certified references of function ``name`` at the points ``args`` (arrays, one per
    argument), each to a relative radius below ``10**-dps`` (:func:`bits_for_digits`), as an
    array ``(4, m)``: the real part's hi and lo, the imaginary part's hi and lo (0 for the
    real functions).  Raises :class:`CertificationError` if a point cannot be certified."""
    require(name in FUNCTIONS or evaluate is not None, f"function one of {sorted(FUNCTIONS)}",
            detail=repr(name))
    bits = bits_for_digits(dps)
    fn = evaluate or FUNCTIONS[name]
    extra = None if evaluate is not None else _EXTRA.get(name)
    arrays = [np.asarray(a, dtype=float) for a in args]
    require(len({a.shape for a in arrays}) <= 1 and all(np.all(np.isfinite(a)) for a in arrays),
            "arguments finite doubles, one array per argument, of one length")
    cols = [a.ravel().tolist() for a in arrays]
    m = len(cols[0])
    out = np.zeros((4, m))
    base = bits + GUARD
    old = ctx.prec
    pending = []  # the points whose first ball is too wide
    try:
        ctx.prec = base
        for i, pt in enumerate(zip(*cols)):
            if extra is not None:
                e = extra(*pt)
                if e:
                    ctx.prec = base + e
            parts = fn(*pt)
            acc = min(_accuracy(v) for v in parts)
            if acc >= bits:
                re, im = parts
                out[0, i], out[1, i] = to_dd(re)
                out[2, i], out[3, i] = to_dd(im)
            else:
                pending.append(i)
            if extra is not None:
                ctx.prec = base
    finally:
        ctx.prec = old
    for i in pending:
        pt = tuple(c[i] for c in cols)
        start = bits + GUARD + (extra(*pt) if extra is not None else 0)
        (re, im), prec = ball(name, pt, bits, prec=2 * start, evaluate=evaluate)
        old = ctx.prec
        try:
            ctx.prec = prec
            out[0, i], out[1, i] = to_dd(re)
            out[2, i], out[3, i] = to_dd(im)
        finally:
            ctx.prec = old
    return out


# ---------------------------------------------------------------------------
# expressions: a SymPy expression evaluated in ball arithmetic, certified
# ---------------------------------------------------------------------------
class Undecided(ArithmeticError):
    """A comparison of balls that overlap (the branch of a Piecewise is not decided at the
    working precision)."""


def _compare(op):
    def cmp(lhs, rhs):
        d = arb(lhs) - arb(rhs) if not isinstance(lhs, arb) else lhs - rhs
        yes = {"gt": d > 0, "ge": d >= 0, "lt": d < 0, "le": d <= 0}[op]
        no = {"gt": d <= 0, "ge": d < 0, "lt": d >= 0, "le": d > 0}[op]
        if yes:
            return True
        if no:
            return False
        raise Undecided(op)
    return cmp


def _exact_equal(u, v):
    return u.is_exact() and v.is_exact() and u == v


def _b_sinc(z):
    return z.sinc()


def _b_atan2c(p, n, d):
    if p.is_zero():
        if d > 0:
            return n / d
        if d <= 0:
            return arb.nan()  # undefined: never certified
        raise Undecided("Atan2c: sign of d at p = 0")
    return arb.atan2(p * n, d) / p


def _b_ediv(p, q):
    if p.is_zero() and q.is_zero():
        return acb(0, 0.5)
    if _exact_equal(p, q):
        s, c = p.sin_cos()
        er, ei = _E(p)
        return acb((c - er) / p, (s - ei) / p)
    if (p - q).contains(0):
        # overlapping balls: the two-phase form (exp(i q) E(p - q) - E(q))/p, |p| >= |q|,
        # which does not divide by p - q (E is entire, and arb's sinc encloses it on any ball)
        if abs(q.mid()) > abs(p.mid()):
            p, q = q, p
        dr, di = _E(p - q)
        s, c = q.sin_cos()
        qr, qi = _E(q)
        return acb((c * dr - s * di - qr) / p, (s * dr + c * di - qi) / p)
    ar, ai = _E(p)
    br, bi = _E(q)
    den = p - q
    re = arb(0) if _exact_equal(p, -q) else (ar - br) / den
    return acb(re, (ai - bi) / den)


def _b_depth(x, y, a, b):
    ab, bx, ay = a * b, b * x, a * y
    den = ab * ab
    return (den - bx * bx - ay * ay) / den


def _part(z, which):
    if isinstance(z, acb):
        return z.real if which == "re" else z.imag
    return z if which == "re" else arb(0)


NAMESPACE = {
    "mpf": arb, "re": lambda z: _part(z, "re"), "im": lambda z: _part(z, "im"),
    "sign": lambda z: z.sgn(), "sqrt": lambda z: z.sqrt(), "sin": lambda z: z.sin(),
    "cos": lambda z: z.cos(), "exp": lambda z: z.exp(), "atan": lambda z: z.atan(),
    "atan2": lambda u, v: arb.atan2(u, v), "pi": None, "Sinc": _b_sinc, "Atan2c": _b_atan2c,
    "Ediv": _b_ediv, "EllipseDepth": _b_depth, "_gt": _compare("gt"), "_ge": _compare("ge"),
    "_lt": _compare("lt"), "_le": _compare("le"), "nan": arb.nan(),
}


def lambdify(args, exprs):
    """``exprs`` (a list of real SymPy expressions in ``args``, with the special functions,
    ``re``/``im`` of Ediv, Piecewise, Abs, sign, sqrt, sin, cos, exp, atan, atan2) as a Python
    function of balls returning balls.  Comparisons of a Piecewise's conditions are decided
    only when the balls do not overlap; otherwise :class:`Undecided` is raised (and
    :func:`evaluate` raises the precision)."""
    import sympy as sp
    from sympy.printing.pycode import MpmathPrinter

    class _Printer(MpmathPrinter):
        def _print_Relational(self, e):
            op = {">": "_gt", ">=": "_ge", "<": "_lt", "<=": "_le"}.get(e.rel_op)
            if op is None:
                raise TypeError(f"comparison {e.rel_op} cannot be decided on balls")
            return f"{op}({self._print(e.lhs)}, {self._print(e.rhs)})"

        def _print_Pi(self, e):
            return "_pi()"

    ns = dict(NAMESPACE, _pi=arb.pi)
    del ns["pi"]
    printer = _Printer({"fully_qualified_modules": False, "inline": True,
                        "allow_unknown_functions": True, "user_functions": {}})
    f = sp.lambdify(args, list(exprs), modules=[ns], printer=printer)
    # lambdify puts the functions' own (mpmath) implementations (``_imp_``) into the
    # function's namespace, over the ones given: put the ball versions back
    f.__globals__.update(ns)
    return f


def evaluate(f, point, bits, start=None, balls=False):
    """The values of ``f`` (from :func:`lambdify`) at ``point`` (floats, exact), each
    certified by interval arithmetic to a relative radius below ``2**-bits`` (an exact 0 is
    exact), as floats (the nearest double to the midpoint): the precision is raised from
    ``start`` (default ``bits`` plus guard bits) while a ball is too wide or a branch is
    undecided (``balls``: the balls themselves instead of floats).  Raises
    :class:`CertificationError` beyond :data:`MAX_PREC` bits."""
    point = [float(v) for v in point]
    require(all(math.isfinite(v) for v in point), "arguments finite doubles",
            detail=repr(point))
    prec = start or bits + GUARD
    old = ctx.prec
    try:
        while prec <= MAX_PREC:
            ctx.prec = prec
            try:
                vals = [v if isinstance(v, (arb, acb)) else arb(v)  # constants of a Piecewise
                        for v in f(*[arb(v) for v in point])]
                acc = min(_accuracy(v) for v in vals)
            except Undecided:
                acc = -math.inf
            if acc >= bits:
                return (vals if balls else [float(v.mid()) for v in vals]), prec
            prec = max(prec * 3 // 2, prec + (bits - max(acc, 0)) + 32)
    finally:
        ctx.prec = old
    raise CertificationError(f"{tuple(point)}: not certified to {bits} bits at {MAX_PREC} bits "
                             f"of working precision")
