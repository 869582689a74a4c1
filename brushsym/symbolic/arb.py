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
from flint import arb, ctx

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
def _sinc(z):
    return arb(z).sinc(), None


def _atan2c(p, n, d):
    if p == 0:
        if d > 0:
            return arb(n) / arb(d), None
        return arb.nan(), None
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
        return arb.nan(), None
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
    """Certified relative accuracy (bits) of a ball; exact balls (also exact 0) are
    infinitely accurate; NaN counts as exact (the function is undefined there)."""
    if part is None or part.is_nan():
        return math.inf
    if part.is_exact():
        return math.inf
    return part.rel_accuracy_bits()


def to_dd(part):
    """A ball's midpoint as the double-double ``(hi, lo)``: ``hi`` the nearest double,
    ``lo`` the nearest double to the rest (computed exactly at the current precision)."""
    if part is None:
        return 0.0, 0.0
    if part.is_nan():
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
    bits = bits_for_digits(dps)
    fn = evaluate or FUNCTIONS[name]
    extra = None if evaluate is not None else _EXTRA.get(name)
    cols = [np.asarray(a, dtype=float).tolist() for a in args]
    m = len(cols[0])
    out = np.zeros((4, m))
    base = bits + GUARD
    old = ctx.prec
    pending = []  # (index, precision of a retry)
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
