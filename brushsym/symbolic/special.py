"""Special functions for kernel expressions with removable singularities.

Closed forms of the brush model contain quotients such as ``sin(z)/z``,
``atan2(p*n, d)/p``, divided differences of ``exp(i*z)`` and the depth
``1 - x**2/a**2 - y**2/b**2`` of a point of an elliptical patch.  Printed as
written, the generated code loses every digit near ``z = 0``, ``p = 0``,
``p = q`` (0/0, or a difference of nearly equal numbers divided by a tiny one)
and near the edge of the patch (where the depth is a difference of nearly
equal numbers).  A derivation writes such a quantity with one of the functions
below instead: the expression keeps its exact meaning for the proofs
(:func:`expand_special`, ``rewrite("elementary")``), SymPy and mpmath evaluate
it at any precision (``evalf``, ``lambdify(..., modules="mpmath")``), and the
generated NumPy and C evaluators call accurate implementations
(:mod:`brushsym.codegen.helpers`).

All arguments are real.

:class:`Sinc` ``(z)``
    ``sin(z)/z``, 1 at ``z = 0`` (the unnormalised ``sympy.sinc``, which the
    kernel lowering turns into :class:`Sinc`).
:class:`Atan2c` ``(p, n, d)``
    ``atan2(p*n, d)/p``, ``n/d`` at ``p = 0``.  The limit ``p -> 0`` exists only
    for ``d > 0`` (the case the derivations need): at ``p = 0`` with ``d <= 0``
    the function is undefined (NaN; the generated evaluators report a
    non-finite output).
:class:`Ediv` ``(p, q)``
    the divided difference ``(E(p) - E(q))/(p - q)`` of
    ``E(z) = (exp(i*z) - 1)/(i*z) = exp(i*z/2)*sinc(z/2)`` (``E(0) = 1``),
    ``E'(p) = (exp(i*p) - E(p))/p`` at ``p = q`` (``E'(0) = i/2``).  It is
    complex: derivations use ``sympy.re(Ediv(p, q))`` and
    ``sympy.im(Ediv(p, q))``, which :func:`sympy.cse` shares as one
    temporary, so the generated code evaluates ``Ediv`` once per point.
    Equivalently ``Ediv(p, q) = i * integral of exp(i*(t*p + u*q))`` over the
    triangle ``t, u >= 0, t + u <= 1``: it is symmetric and entire.
:class:`EllipseDepth` ``(x, y, a, b)``
    ``1 - x**2/a**2 - y**2/b**2`` (``a, b > 0``), with a small *relative*
    error also where it is tiny, near the ellipse ``x**2/a**2 + y**2/b**2 = 1``.

Exact meaning.  ``f.rewrite("elementary")`` gives the definition above in
elementary functions (valid for the arguments where it is defined: ``z != 0``,
``p != 0``, ...); so do the natural rewrites ``Sinc(z).rewrite(sympy.sin)``,
``Atan2c(p, n, d).rewrite(sympy.atan2)``, ``Ediv(p, q).rewrite(sympy.exp)``
(``rewrite(sympy.sin)``: its real and imaginary parts in ``sin`` and ``cos``).
:func:`expand_special` rewrites every special function of an expression.

Arbitrary precision.  :func:`mp_sinc`, :func:`mp_atan2c`, :func:`mp_ediv` and
:func:`mp_ellipse_depth` evaluate at the working precision of mpmath, handling
the removable singularities (series, precision raised to cover the
cancellation, exact rational arithmetic); each class evaluates through them
with ``evalf`` and is found by ``lambdify(..., modules="mpmath")`` (the
``_imp_`` attribute; :data:`MPMATH_NAMESPACE` names them explicitly).

The double-precision algorithms, and the accuracy they reach, are described
in :mod:`brushsym.codegen.helpers`; the power-series coefficients they use are
the exact rationals of :func:`ediv_series_coefficients` and
:data:`ATAN_SERIES`, which the tests compare with :func:`sympy.series`.
"""

from __future__ import annotations

import mpmath
import sympy as sp

# ---------------------------------------------------------------------------
# parameters of the double-precision algorithms (exact, shared with the tests)
# ---------------------------------------------------------------------------
#: Ediv: the power series is used where ``max(|p|, |q|) < EDIV_SERIES_RADIUS``
EDIV_SERIES_RADIUS = 2
#: Ediv: terms of the series, ``n = 1 .. EDIV_SERIES_TERMS`` (the first omitted term
#: is below 1.1e-18 on the disk of radius 2, where ``|Ediv| >= 0.35``)
EDIV_SERIES_TERMS = 24
#: Ediv: where ``max(|p|, |q|) < EDIV_NEAR_RADIUS`` the series has ``EDIV_NEAR_TERMS`` terms
#: only (the first omitted term is below 4.1e-20 on that disk, where ``|Ediv| >= 0.48``)
EDIV_NEAR_RADIUS = sp.Rational(1, 2)
EDIV_NEAR_TERMS = 16
#: sin and cos (C): their Taylor polynomials where ``|z| <= SINCOS_SERIES_BOUND``, up to
#: ``z**15`` and ``z**16`` (the first omitted terms are below 2.2e-20 and 6.2e-22 there)
SINCOS_SERIES_BOUND = sp.Rational(1, 2)
SIN_SERIES = tuple(sp.Rational((-1) ** k, sp.factorial(2 * k + 1)) for k in range(8))
COS_SERIES = tuple(sp.Rational((-1) ** k, sp.factorial(2 * k)) for k in range(9))
#: Atan2c: ``atan(t)/t`` by its series where ``|t| = |p*n/d| <= ATAN2C_SERIES_BOUND``
ATAN2C_SERIES_BOUND = sp.Rational(1, 10000)
#: Atan2c: coefficients of ``atan(t)/t = 1 - t**2/3 + t**4/5 - t**6/7 + O(t**8)``
ATAN_SERIES = (sp.Integer(1), sp.Rational(-1, 3), sp.Rational(1, 5), sp.Rational(-1, 7))


def ediv_series_coefficients(terms=EDIV_SERIES_TERMS):
    """The exact coefficients of the power series of :class:`Ediv`.

    ``Ediv(p, q) = sum_{n >= 1} i**n H_{n-1}(p, q)/(n+1)!`` with
    ``H_m(p, q) = sum_{j=0..m} p**j q**(m-j)``, the divided difference of
    ``E(z) - 1 = sum_{n >= 1} (i z)**n/(n+1)!``.  Split by parity with
    ``u = p**2``, ``v = q**2``::

        Re Ediv = (p + q) * A[u, v]
        Im Ediv = B(v) + p*(p + q) * B[u, v]

    where ``A(x) = sum_{m>=1} alpha_m x**m``, ``B(x) = sum_{m>=0} beta_m x**m``
    and ``F[u, v] = (F(u) - F(v))/(u - v)``; ``alpha_m = (-1)**m/(2m+1)!``,
    ``beta_m = (-1)**m/(2m+2)!``.  Returns ``(alpha, beta)``: ``alpha[m-1]`` for
    m = 1 .. terms/2, ``beta[m]`` for m = 0 .. terms/2 - 1 (terms n <= ``terms``).
    """
    if terms % 2:
        raise ValueError("the number of terms must be even")
    half = terms // 2
    alpha = tuple(sp.Rational((-1) ** m, sp.factorial(2 * m + 1)) for m in range(1, half + 1))
    beta = tuple(sp.Rational((-1) ** m, sp.factorial(2 * m + 2)) for m in range(half))
    return alpha, beta


# ---------------------------------------------------------------------------
# arbitrary precision (mpmath, at the working precision mpmath.mp.prec)
# ---------------------------------------------------------------------------
def _real(v):
    v = mpmath.mpmathify(v)
    if isinstance(v, mpmath.mpc):
        if v.imag != 0:
            raise ValueError(f"real argument expected, got {v}")
        v = v.real
    return v


def mp_sinc(z):
    """``sin(z)/z``, 1 at 0."""
    z = _real(z)
    return mpmath.mpf(1) if z == 0 else mpmath.sin(z) / z


def mp_atan2c(p, n, d):
    """``atan2(p*n, d)/p``; ``n/d`` at ``p = 0`` if ``d > 0``, NaN if ``d <= 0``."""
    p, n, d = _real(p), _real(n), _real(d)
    if p == 0:
        return n / d if d > 0 else mpmath.mpf("nan")
    with mpmath.extraprec(10):
        v = mpmath.atan2(p * n, d) / p
    return +v


def mp_E(z):
    """``E(z) = (exp(i z) - 1)/(i z) = exp(i z/2) sinc(z/2)``, 1 at 0 (no cancellation)."""
    z = _real(z)
    if z == 0:
        return mpmath.mpc(1)
    h = z / 2
    c, s = mpmath.cos_sin(h)
    g = s / h
    return mpmath.mpc(c * g, s * g)


def _lost_bits(a, b, num):
    """Bits lost to cancellation in ``num = a - b`` (a real component), or None
    if it cancelled completely."""
    if num == 0:
        return None if a == b else 0
    return max(mpmath.mag(a), mpmath.mag(b)) - mpmath.mag(num)


def mp_ediv(p, q):
    """``Ediv(p, q)`` (complex) at the working precision, each of its real and
    imaginary parts with a small relative error.

    The closed form ``(E(p) - E(q))/(p - q)`` (``(exp(i p) - E(p))/p`` at
    ``p = q``, ``i/2`` at ``p = q = 0``) with ``p - q`` exact and the
    precision raised by the number of bits the numerator cancels: estimated
    from the magnitudes (``E(p) - E(q)`` is about
    ``(p - q) (i/2 - (p + q)/6)`` for small arguments, ``(p - q) E'`` for
    close ones), then checked on each component,
    and raised again if more were lost (the real part for small arguments,
    near the zeros ``(2 pi j, 2 pi k)`` of Ediv).  A component that cancels
    exactly at twice the precision (the real part at ``q = -p``) is 0."""
    p, q = _real(p), _real(q)
    prec = mpmath.mp.prec
    if p == 0 and q == 0:
        return mpmath.mpc(0, 0.5)
    diff, total = mpmath.fsub(p, q, exact=True), mpmath.fadd(p, q, exact=True)
    big = max(abs(p), abs(q))
    gap = mpmath.mag(diff if diff != 0 else big)
    # imaginary parts: ~ i (p - q)/2; real parts: ~ -(p - q)(p + q)/6 for small arguments
    extra = (30 + max(0, -gap) + max(0, -mpmath.mag(total if total != 0 else big))
             + max(0, mpmath.mag(big) - gap))
    retried = False
    while True:
        with mpmath.workprec(prec + extra):
            if diff == 0:
                a, b, den = mpmath.expj(p), mp_E(p), p
            else:
                a, b, den = mp_E(p), mp_E(q), diff
            num = a - b
            lost = [_lost_bits(a.real, b.real, num.real), _lost_bits(a.imag, b.imag, num.imag)]
            if all(x is not None and x < extra - 20 for x in lost) or (
                    retried and all(x is None or x < extra - 20 for x in lost)):
                v = num / den
                break
        retried = any(x is None for x in lost)
        extra = max([x for x in lost if x is not None] + [extra]) + prec + 60
    return +v


def _exact(v):
    """An mpmath real (or int/float) as ``(mantissa, exponent)``: ``v = m * 2**e``."""
    v = _real(v)
    if not mpmath.isfinite(v):
        raise ValueError(f"finite argument expected, got {v}")
    return v.man_exp


def mp_ellipse_depth(x, y, a, b):
    """``1 - x**2/a**2 - y**2/b**2``, computed exactly from the (binary)
    arguments, in integers, and rounded once to the working precision; NaN if
    ``a`` or ``b`` is 0."""
    (X, ex), (Y, ey), (A, ea), (B, eb) = (_exact(v) for v in (x, y, a, b))
    if A == 0 or B == 0:
        return mpmath.mpf("nan")
    # (a b)^2 - (b x)^2 - (a y)^2 over (a b)^2, each square m * 2**e
    terms = [(A * B) ** 2, (B * X) ** 2, (A * Y) ** 2]
    exps = [2 * (ea + eb), 2 * (eb + ex), 2 * (ea + ey)]
    low = min(e for t, e in zip(terms, exps) if t)
    t1, t2, t3 = (t << (e - low) if t else 0 for t, e in zip(terms, exps))
    return mpmath.mpf(mpmath.libmp.from_rational(t1 - t2 - t3, t1, mpmath.mp.prec, "n"))


# ---------------------------------------------------------------------------
# SymPy functions
# ---------------------------------------------------------------------------
#: guard bits for the arguments of evalf (the functions are well conditioned in
#: their arguments, but for EllipseDepth within 2**-60 of the ellipse)
_GUARD = 64


class _Special(sp.Function):
    """What the four functions share: evalf through their mpmath implementation
    (``_imp_``, also used by lambdify), the "elementary" rewrite, and series
    through the rewrite."""

    _imp_ = None

    def _eval_evalf(self, prec):
        try:
            args = [a._to_mpmath(prec + _GUARD) for a in self.args]
        except (TypeError, ValueError, AttributeError):
            return None
        with mpmath.workprec(prec):
            v = type(self)._imp_(*args)
            if not (mpmath.isfinite(v.real) and mpmath.isfinite(v.imag)):
                return sp.nan
            return sp.Expr._from_mpmath(v, prec)

    def _eval_rewrite(self, rule, args, **hints):
        if rule == "elementary" or rule in self._rewrite_rules:
            return self._elementary(*args)
        return None

    def _eval_nseries(self, x, n, logx, cdir=0):
        return self.rewrite("elementary")._eval_nseries(x, n, logx, cdir)

    _rewrite_rules = ()

    def _elementary(self, *args):  # pragma: no cover - abstract
        raise NotImplementedError


def _all_real(args):
    return sp.core.logic.fuzzy_and(a.is_extended_real for a in args)


class Sinc(_Special):
    """``Sinc(z) = sin(z)/z``, ``Sinc(0) = 1``: even and entire."""

    nargs = 1
    _imp_ = staticmethod(mp_sinc)
    _rewrite_rules = (sp.sin,)

    @classmethod
    def eval(cls, z):
        if z.is_zero:
            return sp.S.One
        if z.could_extract_minus_sign():
            return cls(-z)
        return None

    def _elementary(self, z):
        return sp.sin(z) / z

    def _eval_is_extended_real(self):
        return self.args[0].is_extended_real

    def _eval_is_finite(self):
        return True if self.args[0].is_extended_real else None


class Atan2c(_Special):
    """``Atan2c(p, n, d) = atan2(p*n, d)/p``, ``n/d`` at ``p = 0`` (which needs
    ``d > 0``: ``Atan2c(0, n, d)`` is NaN for ``d <= 0``).

    ``rewrite(sympy.atan2)`` and ``rewrite("elementary")`` give the definition;
    ``rewrite(sympy.atan)`` gives ``atan(p*n/d)/p``, equal to it for ``d > 0``.
    The partial derivatives in ``n`` and ``d`` are elementary; the one in ``p``
    (itself a removable singularity at ``p = 0``) is left unevaluated:
    differentiate :func:`expand_special` of the expression instead."""

    nargs = 3
    _imp_ = staticmethod(mp_atan2c)
    _rewrite_rules = (sp.atan2,)

    @classmethod
    def eval(cls, p, n, d):
        if p.is_zero:
            if d.is_positive:
                return n / d
            if d.is_nonpositive:
                return sp.nan
        return None

    def _elementary(self, p, n, d):
        return sp.atan2(p * n, d) / p

    def _eval_rewrite(self, rule, args, **hints):
        if rule == sp.atan:
            p, n, d = args
            return sp.atan(p * n / d) / p
        return super()._eval_rewrite(rule, args, **hints)

    def fdiff(self, argindex=1):
        p, n, d = self.args
        if argindex == 2:
            return d / (p ** 2 * n ** 2 + d ** 2)
        if argindex == 3:
            return -n / (p ** 2 * n ** 2 + d ** 2)
        return super().fdiff(argindex)

    def _eval_is_extended_real(self):
        return _all_real(self.args)


def _E(z):
    """``E(z) = (exp(i z) - 1)/(i z)`` in elementary functions, 1 for ``z = 0``."""
    return sp.S.One if z.is_zero else (sp.exp(sp.I * z) - 1) / (sp.I * z)


def _E_re_im(z):
    """Real and imaginary parts of ``E(z)`` for real ``z``: ``sin(z)/z`` and
    ``(1 - cos(z))/z`` (1 and 0 for ``z = 0``)."""
    if z.is_zero:
        return sp.S.One, sp.S.Zero
    return sp.sin(z) / z, (1 - sp.cos(z)) / z


class Ediv(_Special):
    """``Ediv(p, q) = (E(p) - E(q))/(p - q)``, ``E(z) = (exp(i z) - 1)/(i z)``;
    ``Ediv(p, p) = E'(p) = (exp(i p) - E(p))/p``, ``Ediv(0, 0) = i/2``.

    Complex-valued (its real and imaginary parts are ``sympy.re(Ediv(p, q))``,
    ``sympy.im(Ediv(p, q))``), symmetric in ``p`` and ``q`` (the arguments are
    put in a canonical order, so that equal applications are shared) and
    entire.  ``rewrite(sympy.exp)`` / ``rewrite("elementary")`` give the
    definition, ``rewrite(sympy.sin)`` its real and imaginary parts (for real
    ``p``, ``q``) in sines and cosines.  Derivatives are left unevaluated
    (they have removable singularities of their own): differentiate
    :func:`expand_special` of the expression instead."""

    nargs = 2
    _imp_ = staticmethod(mp_ediv)
    _rewrite_rules = (sp.exp,)

    @classmethod
    def eval(cls, p, q):
        if p.is_zero and q.is_zero:
            return sp.I / 2
        if sp.default_sort_key(q) < sp.default_sort_key(p):
            return cls(q, p)
        return None

    def _elementary(self, p, q):
        if p == q:
            return sp.I / 2 if p.is_zero else (sp.exp(sp.I * p) - _E(p)) / p
        return (_E(p) - _E(q)) / (p - q)

    def _eval_rewrite(self, rule, args, **hints):
        if rule in (sp.sin, sp.cos):
            p, q = args
            if p == q:
                if p.is_zero:
                    return sp.I / 2
                re_p, im_p = _E_re_im(p)
                return (sp.cos(p) - re_p) / p + sp.I * (sp.sin(p) - im_p) / p
            (re_p, im_p), (re_q, im_q) = _E_re_im(p), _E_re_im(q)
            return (re_p - re_q) / (p - q) + sp.I * (im_p - im_q) / (p - q)
        return super()._eval_rewrite(rule, args, **hints)

    def _eval_is_finite(self):
        return True if _all_real(self.args) else None


class EllipseDepth(_Special):
    """``EllipseDepth(x, y, a, b) = 1 - x**2/a**2 - y**2/b**2``: positive inside
    the ellipse of semi-axes ``a``, ``b`` (both > 0), zero on it.  Even in every
    argument (signs are dropped, so that equal applications are shared);
    ``rewrite("elementary")`` gives the definition."""

    nargs = 4
    _imp_ = staticmethod(mp_ellipse_depth)

    @classmethod
    def eval(cls, x, y, a, b):
        args = (x, y, a, b)
        if any(v.could_extract_minus_sign() for v in args):
            return cls(*(-v if v.could_extract_minus_sign() else v for v in args))
        return None

    def _elementary(self, x, y, a, b):
        return 1 - x ** 2 / a ** 2 - y ** 2 / b ** 2

    def fdiff(self, argindex=1):
        x, y, a, b = self.args
        return (-2 * x / a ** 2, -2 * y / b ** 2, 2 * x ** 2 / a ** 3,
                2 * y ** 2 / b ** 3)[argindex - 1]

    def _eval_is_extended_real(self):
        return _all_real(self.args)


#: every special function of this module
SPECIAL_FUNCTIONS = (Sinc, Atan2c, Ediv, EllipseDepth)

#: name -> mpmath implementation, for ``lambdify(..., modules=[MPMATH_NAMESPACE, "mpmath"])``
MPMATH_NAMESPACE = {f.__name__: f._imp_ for f in SPECIAL_FUNCTIONS}


def expand_special(expr):
    """``expr`` with every special function of this module rewritten in
    elementary functions (its definition), innermost first; matrices are
    rewritten entry by entry."""
    expr = sp.sympify(expr)
    return expr.replace(lambda e: isinstance(e, SPECIAL_FUNCTIONS),
                        lambda e: e._elementary(*e.args))


def has_special(expr) -> bool:
    """Whether ``expr`` applies a special function of this module."""
    return bool(sp.sympify(expr).atoms(*SPECIAL_FUNCTIONS))
