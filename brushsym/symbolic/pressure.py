r"""Vertical pressure distributions and Assumption 4.2.

For a fixed lateral coordinate :math:`\eta` the pressure
:math:`q_z^{(\eta)}(\xi)` lives on :math:`\mathscr P^{(\eta)} = [0, \xi_\mathscr{T}(\eta)]`
(distance from the entrance, Eq. 37).  Assumption 4.2 asks for

* :math:`q_z^{(\eta)} \in C^1(\mathscr P^{(\eta)})` (Remark B.2 relaxes this to the interior),
* :math:`q_z^{(\eta)} = 0` on the boundary :math:`\xi \in \{0, \xi_\mathscr{T}\}`,
* :math:`q_z^{(\eta)}` strictly concave (Remark B.1 relaxes this to concave),

and a pressure is non-negative (which concavity with zero end values implies).
These are the hypotheses of Lemmata B.1 and B.2, hence of the sliding
solutions (44)-(47) of pure lateral slip.

:class:`Pressure` holds one such distribution, given as a SymPy expression in
:math:`\xi` with numeric coefficients or as a Python callable, and
:meth:`Pressure.check` verifies the conditions, raising
:class:`brushsym.errors.InputError` naming the violated condition, Assumption
4.2 and the equation, with the offending point.  How each condition was
verified is reported honestly (:class:`PressureReport`):

* a **polynomial** with rational (or exactly representable) coefficients is
  decided exactly: the real roots of :math:`q_z` and :math:`q_z''` in the
  interval are isolated (``sympy.Poly.intervals``) and the sign is evaluated
  exactly at a point of every sub-interval between them;
* any other **symbolic** expression: :math:`q_z''` (obtained symbolically) is
  enclosed by interval arithmetic (``mpmath.iv``, outward rounding) on
  :data:`IV_PIECES` pieces of :math:`[0, \xi_\mathscr{T}]`, a piece whose
  enclosure holds 0 bisected up to :data:`BISECTIONS` times; concavity is *proved* on the pieces whose
  enclosure lies in :math:`(-\infty, 0]`, *refuted* on a piece whose enclosure
  lies in :math:`(0, \infty)`, and the remaining pieces (around the zeros of
  :math:`q_z''`, or where the expression holds functions interval arithmetic
  does not cover, such as ``Piecewise``) are sampled at ``dps`` digits:
  evidence, not a proof, and the report says which;
* a **callable** is sampled on a grid of ``n`` points, concavity tested on
  the second differences: evidence, not a proof.

Inputs are never evaluated as code: numbers (``int``, ``float``,
``fractions.Fraction``, NumPy scalars), SymPy expressions and Python callables
are accepted, a string is an :class:`~brushsym.errors.InputError`.  A float is
converted exactly (``sympy.Rational(0.1)`` is the binary value of ``0.1``),
so the end point of a pressure given with the same float as its length is an
exact zero and ``1e-300`` stays ``1e-300``.  The sampled checks ask for at
least :data:`N_MIN` points (a coarser grid could let a pressure that is not
concave pass) and at most :data:`N_MAX_CALLABLE` (callables) or
:data:`N_MAX_EXPR` (expressions); ``dps`` lies in [30, 200] and ``tol`` in
[0, 1e-6].

The parabola (49) is :meth:`Pressure.parabola`.

A pressure over a whole patch, :math:`q_z(x, y)` (the input of the steady state with limited
friction, :mod:`brushsym.solvers.friction`), is a :class:`PatchPressure`; its restriction to a line
:math:`y = \eta`, :meth:`PatchPressure.line`, is a :class:`Pressure` of :math:`\xi`.
"""

from __future__ import annotations

import dataclasses
import fractions
import math
import numbers
from typing import Callable, Optional

import mpmath
import numpy as np
import sympy as sp

from . import symbols as S
from ..errors import InputError
from .patches import half_length

__all__ = ["Pressure", "PatchPressure", "PressureReport", "ASSUMPTION", "N_MIN", "N_MAX_CALLABLE", "N_MAX_EXPR",
           "BISECTIONS", "IV_PIECES"]

#: the assumption of the paper these conditions make up
ASSUMPTION = "4.2"

#: fewest grid points of a sampled check: a spacing of at most xi_T / 100, so that a
#: departure from concavity wider than 1/50 of the patch holds at least two grid points
N_MIN = 101
#: most grid points of a sampled check of a callable (a few arrays of this size)
N_MAX_CALLABLE = 10 ** 7
#: most grid points (and interval pieces) of the check of a non-polynomial expression
#: (evaluated one by one at ``dps`` digits: about a second per 2000 points)
N_MAX_EXPR = 10 ** 5
#: pieces of [0, xi_T] on which q_z'' is first enclosed by interval arithmetic (at most n)
IV_PIECES = 200
#: most bisections of a piece whose interval enclosure of q_z'' contains 0
BISECTIONS = 10
DPS_MIN, DPS_MAX = 30, 200
TOL_MAX = 1e-6

_CONCAVE = "q_z strictly concave in xi on [0, xi_T] (required by Lemmata B.1, B.2)"
_CONCAVE_WEAK = "q_z concave in xi on [0, xi_T] (Remark B.1)"
_ZERO = "q_z = 0 on the boundary xi = 0 and xi = xi_T"
_NONNEG = "q_z >= 0 on [0, xi_T]"
_FINITE = "q_z finite (a real number) on [0, xi_T]"
_C1 = "q_z continuously differentiable on the closed [0, xi_T] (C^1; Remark B.2 relaxes it to the interior)"
_LENGTH = "xi_T > 0 (length of the patch at this eta)"
_NUMBER = "a finite real number (int, float, fractions.Fraction, NumPy scalar or SymPy number; never a string)"

#: the functions interval arithmetic encloses rigorously (mpmath.iv); an expression holding
#: any other function (Piecewise, Abs, ...) is sampled only
_IV_FUNCS = (sp.sin, sp.cos, sp.exp, sp.log, sp.tan)


def _exact_number(value, what, equation=None):
    """``value`` as an exact real SymPy number, never by evaluating a string.

    ``int`` and NumPy integers -> ``Integer``; ``float``, NumPy floats and
    ``Fraction`` -> the ``Rational`` of their exact (binary) value; SymPy numbers are
    kept (a ``Float`` becomes the ``Rational`` of its binary value).  Anything else
    (strings, bytes, ``None``, ``bool``, complex, arrays, NaN, infinities) is an
    :class:`~brushsym.errors.InputError` naming ``what``."""
    def bad(detail):
        return InputError(f"{what} {_NUMBER}", equation, detail, ASSUMPTION)

    if isinstance(value, (str, bytes, bytearray)):
        raise bad(f"got the string {value!r}: strings are not evaluated")
    if isinstance(value, (bool, np.bool_)) or value is None:
        raise bad(f"got {value!r}")
    if isinstance(value, np.ndarray):
        if value.ndim != 0:
            raise bad(f"got an array of shape {value.shape}")
        value = value[()]
    if isinstance(value, sp.Basic):
        if not value.is_number:
            raise bad(f"got {sp.sstr(value)}, which is not a number")
        if isinstance(value, sp.Float):
            if not value.is_finite:
                raise bad(f"got {value}")
            return sp.Rational(value)
        if value.is_real is not True or value.is_finite is not True:
            raise bad(f"got {sp.sstr(value)}, not a finite real number")
        return value
    if isinstance(value, (numbers.Integral, np.integer)):
        return sp.Integer(int(value))
    if isinstance(value, fractions.Fraction):
        return sp.Rational(value.numerator, value.denominator)
    if isinstance(value, (float, np.floating)):
        if not np.isfinite(value):
            raise bad(f"got {value!r}")
        p, q = value.as_integer_ratio()  # exact, also for np.longdouble
        return sp.Rational(int(p), int(q))
    raise bad(f"got {type(value).__name__} {value!r}")


def _exact_floats(expr):
    """``expr`` with every ``Float`` replaced by the ``Rational`` of its binary value
    (not by ``nsimplify``'s guess of a decimal or a surd)."""
    floats = expr.atoms(sp.Float)
    if not floats:
        return expr
    for f in floats:
        if not f.is_finite:
            raise InputError("q_z with finite coefficients", None, f"coefficient {f}", ASSUMPTION)
    return expr.xreplace({f: sp.Rational(f) for f in floats})


def _check_options(strict, closed_c1, equation, n, dps, tol, n_max):
    for name, v in (("strict", strict), ("closed_c1", closed_c1)):
        if not isinstance(v, (bool, np.bool_)):
            raise InputError(f"{name} True or False", None, f"got {v!r}", ASSUMPTION)
    if equation is not None and not isinstance(equation, str):
        raise InputError("equation a string such as '47' (or None)", None, f"got {equation!r}", ASSUMPTION)
    if isinstance(n, (bool, np.bool_)) or not isinstance(n, (numbers.Integral, np.integer)):
        raise InputError(f"n an integer, {N_MIN} <= n <= {n_max} (grid of the sampled checks)", None,
                         f"got {n!r}", ASSUMPTION)
    if n < N_MIN:
        raise InputError(f"n >= {N_MIN} (fewer grid points could let a pressure that is not concave pass "
                         f"as concave)", None, f"n = {n}", ASSUMPTION)
    if n > n_max:
        raise InputError(f"n <= {n_max} (more grid points would exhaust memory or time)", None, f"n = {n}",
                         ASSUMPTION)
    if isinstance(dps, (bool, np.bool_)) or not isinstance(dps, (numbers.Integral, np.integer)) \
            or not DPS_MIN <= dps <= DPS_MAX:
        raise InputError(f"dps an integer, {DPS_MIN} <= dps <= {DPS_MAX} (digits of the sampled checks)",
                         None, f"dps = {dps!r}", ASSUMPTION)
    if isinstance(tol, (bool, np.bool_)) or not isinstance(tol, (numbers.Real, np.floating)) \
            or not (0 <= float(tol) <= TOL_MAX):
        raise InputError(f"tol a real number, 0 <= tol <= {TOL_MAX:g} (relative tolerance of the sampled "
                         f"checks)", None, f"tol = {tol!r}", ASSUMPTION)


@dataclasses.dataclass
class PressureReport:
    """What :meth:`Pressure.check` verified: rows ``(condition, method, detail)``.

    ``method`` is ``"exact"`` (decided in exact arithmetic), ``"interval"``
    (proved by rigorous interval enclosures), ``"exact or numeric"`` or
    ``"numeric"`` (sampled: evidence, not a proof)."""

    rows: list

    @property
    def exact(self) -> bool:
        """``True`` when every condition was decided exactly."""
        return all(m == "exact" for _, m, _ in self.rows)

    @property
    def rigorous(self) -> bool:
        """``True`` when every condition was decided exactly or proved by interval arithmetic."""
        return all(m in ("exact", "interval") for _, m, _ in self.rows)

    def __str__(self):
        return "\n".join(f"{c}: {m} ({d})" for c, m, d in self.rows)


class Pressure:
    r"""A vertical pressure :math:`q_z^{(\eta)}(\xi)` on :math:`[0, \xi_\mathscr{T}]`.

    Parameters
    ----------
    q : sympy expression, sympy.Lambda or callable
        The pressure as a function of the distance from the entrance
        :math:`\xi`: an expression in ``var`` whose other symbols are all
        given numbers, a one-argument ``Lambda``, or a Python callable
        accepting a NumPy array.  A string is refused (never evaluated).
    length : int, float, fractions.Fraction, NumPy scalar or SymPy number
        :math:`\xi_\mathscr{T} > 0`, the length of the patch at this :math:`\eta`
        (a float is taken at its exact binary value).
    var : sympy.Symbol, optional
        The variable of an expression ``q`` (default :data:`brushsym.symbolic.symbols.xi`).
    name : str
        A name for messages.
    """

    def __init__(self, q, length, *, var=None, name="q_z"):
        if not isinstance(name, str):
            raise InputError("name a string", None, f"got {type(name).__name__}", ASSUMPTION)
        self.name = name
        L = _exact_number(length, "xi_T", "37")
        if not L.is_positive:
            raise InputError(_LENGTH, "37", f"xi_T = {sp.sstr(L)}", ASSUMPTION)
        self.length = L
        if var is not None and not isinstance(var, sp.Symbol):
            raise InputError("var a SymPy Symbol", None, f"got {var!r}", ASSUMPTION)
        self.var = var if var is not None else S.xi
        if isinstance(q, sp.Lambda):
            if len(q.variables) != 1:
                raise InputError(f"{name} a Lambda of one variable", None, f"got {len(q.variables)}",
                                 ASSUMPTION)
            (v,) = q.variables
            q = q.expr.subs(v, self.var)
        if isinstance(q, (str, bytes, bytearray)):
            raise InputError(f"{name} a SymPy expression or a callable of xi", None,
                             f"got the string {q!r}: strings are not evaluated (build the expression "
                             f"with SymPy, e.g. xi * (1 - xi))", ASSUMPTION)
        if isinstance(q, sp.Basic):
            if not isinstance(q, sp.Expr):
                raise InputError(f"{name} a SymPy expression or a callable of xi", None,
                                 f"got {type(q).__name__} {sp.sstr(q)}", ASSUMPTION)
            self.expr = _exact_floats(q)
            if self.expr.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
                raise InputError(f"{name} with finite coefficients", None, f"got {sp.sstr(self.expr)}",
                                 ASSUMPTION)
            extra = self.expr.free_symbols - {self.var}
            if extra:
                raise InputError(f"{name} given with numbers for every parameter", None,
                                 f"free symbols {sorted(map(str, extra))} besides {self.var}: "
                                 f"substitute them, or check the conditions symbolically",
                                 ASSUMPTION)
            self.callable = None
        elif callable(q) and not isinstance(q, type):
            self.expr = None
            self.callable = q
        elif isinstance(q, (numbers.Number, np.number)) and not isinstance(q, (bool, np.bool_)):
            self.expr = _exact_floats(sp.S(_exact_number(q, name)))  # a constant (never admissible)
            self.callable = None
        else:
            raise InputError(f"{name} a SymPy expression or a callable of xi", None,
                             f"got {type(q).__name__} {q!r}", ASSUMPTION)

    # -- constructors ---------------------------------------------------------
    @classmethod
    def parabola(cls, a, qz_star, var=None):
        r"""The parabola (49), :math:`q_z = q_z^*\xi(2a - \xi)/a^2` on :math:`[0, 2a]`.

        ``a > 0`` and ``qz_star`` are numbers (floats taken at their exact binary value;
        a string is refused)."""
        v = var if var is not None else S.xi
        if not isinstance(v, sp.Symbol):
            raise InputError("var a SymPy Symbol", None, f"got {v!r}", ASSUMPTION)
        A = _exact_number(a, "a (semilength of the patch)", "49")
        if not A.is_positive:
            raise InputError("a > 0 (semilength of the patch)", "49", f"a = {sp.sstr(A)}", ASSUMPTION)
        Q = _exact_number(qz_star, "q_z^* (peak pressure)", "49")
        return cls(Q * v * (2 * A - v) / A ** 2, 2 * A, var=v, name="q_z of (49)")

    # -- evaluation -----------------------------------------------------------
    def __call__(self, xi):
        """Values at ``xi`` (NumPy array or float)."""
        x = np.asarray(xi, float)
        if self.callable is not None:
            return np.asarray(self.callable(x), float)
        f = sp.lambdify(self.var, self.expr, "numpy")
        return np.asarray(f(x), float) + 0.0 * x

    # -- Assumption 4.2 ---------------------------------------------------------
    def check(self, strict=True, closed_c1=True, equation="47", n=2001, dps=30, tol=1e-12):
        """Verify Assumption 4.2 (``strict=False``: concave only, Remark B.1;
        ``closed_c1=False``: C^1 in the interior only, Remark B.2).

        Returns a :class:`PressureReport`; raises :class:`~brushsym.errors.InputError`
        naming the first violated condition, Assumption 4.2 and ``equation``
        (the equation the caller needs the assumption for).  ``n``, ``dps`` and
        ``tol`` set the grid (:data:`N_MIN` <= ``n`` <= :data:`N_MAX_CALLABLE` for
        a callable, <= :data:`N_MAX_EXPR` for an expression), the precision
        (30 <= ``dps`` <= 200) and the relative tolerance (0 <= ``tol`` <= 1e-6)
        of the checks of non-polynomial pressures; out-of-range values are an
        InputError before any work starts."""
        n_max = N_MAX_CALLABLE if self.expr is None else N_MAX_EXPR
        _check_options(strict, closed_c1, equation, n, dps, tol, n_max)
        n, dps, tol, strict, closed_c1 = int(n), int(dps), float(tol), bool(strict), bool(closed_c1)
        concave = _CONCAVE if strict else _CONCAVE_WEAK
        if self.expr is not None:
            poly = self._poly()
            if poly is not None:
                return self._check_poly(poly, strict, concave, equation)
            return self._check_sampled_expr(strict, closed_c1, concave, equation, n, dps, tol)
        return self._check_callable(strict, concave, equation, n, tol)

    def _fail(self, condition, equation, detail):
        raise InputError(condition, equation, f"{self.name}: {detail}", ASSUMPTION)

    def _poly(self):
        try:
            p = sp.Poly(sp.expand(self.expr), self.var)
        except sp.PolynomialError:
            return None
        if not all(c.is_rational for c in p.coeffs()):
            return None
        return p

    def _sign_samples(self, p):
        """Rational points of (0, L), one strictly between every two consecutive real
        roots of ``p`` in (0, L) (and before the first, after the last): the sign of ``p``
        on [0, L] is the sign at these points, away from its roots.  Roots at 0 and L are
        divided out; the others are isolated in disjoint rational intervals
        (``Poly.intervals``, refined until they are disjoint and away from 0 and L)."""
        L, v = self.length, self.var
        if p.is_zero:
            return [L / 2]
        for end in (sp.S.Zero, L):
            lin = sp.Poly(v - end, v)
            while p.degree() > 0 and p.eval(end) == 0:
                p = p.exquo(lin)
        eps = L / 8
        for _ in range(200):
            ivs = sorted((sp.Rational(lo), sp.Rational(hi)) for (lo, hi), _m in p.intervals(eps=eps))
            inside = [(lo, hi) for lo, hi in ivs if hi > 0 and lo < L]
            clear = all(0 < lo and hi < L for lo, hi in inside) and all(
                h1 < l2 for (_, h1), (l2, _) in zip(inside, inside[1:]))
            if clear:
                break
            eps /= 16
        else:  # pragma: no cover - refinement always separates distinct roots
            raise RuntimeError("could not isolate the roots")
        cuts = [sp.S.Zero] + [c for iv in inside for c in iv] + [L]
        return [(cuts[i] + cuts[i + 1]) / 2 for i in range(0, len(cuts), 2)]

    def _check_poly(self, p, strict, concave, equation):
        L, v = self.length, self.var
        rows = []
        for end in (sp.S.Zero, L):
            val = p.eval(end)
            if val != 0:
                self._fail(_ZERO, equation, f"{self.name}({end}) = {val} != 0")
        rows.append((_ZERO, "exact", "evaluated in rational arithmetic"))
        # isolate the roots of q in [0, L] exactly; the sign on each piece from a rational point
        for c in self._sign_samples(p):
            if p.eval(c) < 0:
                self._fail(_NONNEG, equation, f"{self.name}({c}) = {p.eval(c)} < 0")
        rows.append((_NONNEG, "exact", "real roots isolated (Poly.intervals), sign at a rational point "
                                      "of each piece"))
        rows.append((_C1, "exact", "a polynomial"))
        d2 = p.diff(v).diff(v)
        if d2.is_zero:
            self._fail(concave, equation, f"{self.name} is linear in xi, hence zero: "
                                          f"q_z'' = 0 identically")
        for c in self._sign_samples(d2):
            if d2.eval(c) > 0:
                self._fail(concave, equation, f"q_z''({c}) = {d2.eval(c)} > 0 at xi = {c} "
                                              f"(= {float(c):.6g})")
        rows.append((concave, "exact", "q_z'' <= 0 on [0, xi_T], not identically zero: real roots of "
                                       "q_z'' isolated, sign at a rational point of each piece"))
        return PressureReport(rows)

    def _interval_concavity(self, d2, strict, n, dps, equation):
        """Enclose q_z'' on ``min(n, IV_PIECES)`` pieces of [0, xi_T] by interval arithmetic
        (``mpmath.iv``), bisecting a piece whose enclosure holds 0 up to :data:`BISECTIONS`
        times (at most ``4 n`` enclosures in all).

        Returns ``(proved_fraction, unresolved_pieces)`` or ``None`` when the
        expression holds a function interval arithmetic does not cover; raises on a
        piece where the enclosure is positive throughout (a rigorous refutation)."""
        allowed = (sp.Add, sp.Mul, sp.Pow, sp.Symbol, sp.Number, sp.NumberSymbol) + _IV_FUNCS
        for node in sp.preorder_traversal(d2):
            if not isinstance(node, allowed):
                return None
        iv = mpmath.iv
        names = {"sin": iv.sin, "cos": iv.cos, "exp": iv.exp, "log": iv.log, "tan": iv.tan,
                 "sqrt": iv.sqrt, "pi": iv.pi, "E": iv.e, "e": iv.e, "mpf": iv.mpf}
        try:
            f = sp.lambdify(self.var, d2, modules=[names])
        except Exception:  # noqa: BLE001 - a printer gap: no interval test, sampled only
            return None
        old = iv.dps
        iv.dps = dps
        try:
            if self.length.is_Rational:
                def endpoint(r):
                    R = r * self.length
                    return iv.mpf(R.p) / iv.mpf(R.q)
            else:
                c = mpmath.mpf(sp.N(self.length, dps + 10)._mpf_)
                Liv = iv.mpf([c * (1 - mpmath.mpf(10) ** (-dps - 5)), c * (1 + mpmath.mpf(10) ** (-dps - 5))])

                def endpoint(r):
                    return iv.mpf(r.p) / iv.mpf(r.q) * Liv
            m = min(n, IV_PIECES)
            budget = 4 * n
            proved = 0.0
            unresolved = 0
            stack = [(sp.Rational(i, m), sp.Rational(i + 1, m), 0) for i in range(m - 1, -1, -1)]
            while stack:
                lo, hi, depth = stack.pop()
                budget -= 1
                try:
                    x = iv.mpf([endpoint(lo).a, endpoint(hi).b])
                    r = f(x)
                    ok = isinstance(r, type(iv.mpf(0)))
                    if ok:
                        ra, rb = (mpmath.mpf(t) for t in r._mpi_)
                        ok = mpmath.isfinite(ra) and mpmath.isfinite(rb)
                except Exception:  # noqa: BLE001 - e.g. log of an enclosure holding 0: unresolved
                    ok = False
                if ok and (rb < 0 or (not strict and rb <= 0)):
                    proved += float(hi - lo)
                    continue
                if ok and ra > 0:
                    self._fail(_CONCAVE if strict else _CONCAVE_WEAK, equation,
                               f"q_z'' in [{mpmath.nstr(ra, 6)}, {mpmath.nstr(rb, 6)}] > 0 for every xi "
                               f"in [{float(lo * self.length):.8g}, {float(hi * self.length):.8g}] "
                               f"(interval arithmetic, mpmath.iv at {dps} digits)")
                if depth < BISECTIONS and budget > len(stack):
                    mid = (lo + hi) / 2
                    stack.append((mid, hi, depth + 1))
                    stack.append((lo, mid, depth + 1))
                else:
                    unresolved += 1
        finally:
            iv.dps = old
        return proved, unresolved

    def _check_sampled_expr(self, strict, closed_c1, concave, equation, n, dps, tol):
        v, L = self.var, self.length
        rows = []
        ends_exact = True
        for end in (sp.S.Zero, L):
            val = sp.simplify(self.expr.subs(v, end))
            if val.is_zero is True:
                continue
            ends_exact = False
            num = sp.N(val, dps)
            if not num.is_real or abs(num) > tol:
                self._fail(_ZERO, equation, f"{self.name}({end}) = {sp.sstr(val)} != 0")
        rows.append((_ZERO, "exact" if ends_exact else "exact or numeric",
                     "simplified to 0" if ends_exact else f"simplified, else within {tol:g} at {dps} digits"))
        d1 = sp.diff(self.expr, v)
        if closed_c1:
            for end, side in ((sp.S.Zero, "+"), (L, "-")):
                lim = sp.limit(d1, v, end, side)
                if not (lim.is_finite and lim.is_real):
                    self._fail(_C1, equation, f"q_z'(xi) -> {sp.sstr(lim)} as xi -> {end}")
            rows.append((_C1, "exact", "finite one-sided limits of q_z' at both ends"))
        d2 = sp.diff(d1, v)
        f0 = sp.lambdify(v, self.expr, "mpmath")
        f2 = sp.lambdify(v, d2, "mpmath")
        scale = mpmath.mpf(0)
        with mpmath.workdps(dps):
            Lm = mpmath.mpf(sp.N(L, dps + 5))
            grid = [Lm * mpmath.mpf(i) / (n + 1) for i in range(1, n + 1)]
            vals = []
            for t in grid:
                q = mpmath.mpmathify(f0(t))
                if not (isinstance(q, mpmath.mpf) and mpmath.isfinite(q)):
                    self._fail(_FINITE, equation, f"{self.name}({mpmath.nstr(t, 8)}) = {q}")
                vals.append(q)
                scale = max(scale, abs(q))
            for t, q in zip(grid, vals):
                if q < -tol * scale:
                    self._fail(_NONNEG, equation, f"{self.name}({mpmath.nstr(t, 8)}) = {mpmath.nstr(q, 8)} < 0")
            flat = None  # strictness: q_z'' may vanish at isolated points, not on two neighbours
            for t in grid:
                c = mpmath.mpmathify(f2(t))
                if not isinstance(c, mpmath.mpf):
                    self._fail(_FINITE, equation, f"q_z''({mpmath.nstr(t, 8)}) = {c} is not real")
                bad = (c > 0) if strict else (c > tol * scale / Lm ** 2)
                if not mpmath.isfinite(c) or bad:
                    self._fail(concave, equation, f"q_z''({mpmath.nstr(t, 8)}) = {mpmath.nstr(c, 8)} > 0 "
                                                  f"at xi = {mpmath.nstr(t, 8)}")
                if strict and c == 0 and flat is not None:
                    self._fail(concave, equation, f"q_z'' = 0 at xi = {mpmath.nstr(flat, 8)} and "
                                                  f"{mpmath.nstr(t, 8)}: linear between them")
                flat = t if c == 0 else None
        ivres = self._interval_concavity(d2, strict, n, dps, equation)
        sampled = f"q_z'' (symbolic) at {n} interior grid points at {dps} digits (evidence, not a proof)"
        if ivres is None:
            conc = ("numeric", sampled + "; no interval test (the expression holds a function mpmath.iv "
                                         "does not enclose)")
        elif ivres[1] == 0:
            conc = ("interval", f"q_z'' {'<' if strict else '<='} 0 enclosed by interval arithmetic "
                                f"(mpmath.iv, {dps} digits, outward rounding) on pieces covering [0, xi_T]")
        else:
            conc = ("numeric", f"q_z'' {'<' if strict else '<='} 0 proved by interval arithmetic on [0, xi_T] "
                               f"but for {ivres[1]} pieces of total length {1 - ivres[0]:.3g} xi_T (around "
                               f"zeros of q_z''); there, and everywhere, " + sampled)
        if conc[0] == "interval" and ends_exact:
            rows.append((_NONNEG, "interval", "implied: concave with q_z = 0 at both ends"))
        else:
            rows.append((_NONNEG, "numeric", f"{n} interior grid points at {dps} digits (evidence, not a proof)"))
        rows.append((concave,) + conc)
        return PressureReport(rows)

    def _check_callable(self, strict, concave, equation, n, tol):
        L = float(self.length)
        if not (np.isfinite(L) and L / (n - 1) >= np.finfo(float).tiny):
            raise InputError(f"xi_T / (n - 1) >= {np.finfo(float).tiny:.4g} and xi_T <= "
                             f"{np.finfo(float).max:.4g} (the grid of n points on which a callable is "
                             f"sampled, in double precision)", "37",
                             f"xi_T = {sp.sstr(sp.N(self.length, 6))}, n = {n}", ASSUMPTION)
        xs = np.linspace(0.0, L, n)
        try:
            with np.errstate(all="ignore"):
                raw = self.callable(xs)
            q = np.asarray(raw)
            if q.dtype.kind == "c":
                if np.any(q.imag != 0):
                    bad = np.flatnonzero(q.imag.ravel() != 0)[0] if q.shape == xs.shape else 0
                    self._fail(_FINITE, equation, f"complex value at xi = {xs[bad]:.6g}")
                q = q.real
            q = np.asarray(q, float)
        except InputError:
            raise
        except Exception as exc:  # the callable itself (or what it returned) is bad input
            raise InputError(_FINITE, equation, f"{self.name} raised {type(exc).__name__}: {exc}"
                             if "raw" not in locals() else
                             f"{self.name} returned {type(raw).__name__}, not real numbers ({exc})",
                             ASSUMPTION) from exc
        if q.ndim == 0:
            q = q + 0.0 * xs  # a constant
        if q.shape != xs.shape or not np.all(np.isfinite(q)):
            bad = np.flatnonzero(~np.isfinite(q)) if q.shape == xs.shape else np.array([], int)
            where = f"at xi = {xs[bad[0]]:.6g}" if bad.size else f"shape {q.shape}, expected {xs.shape}"
            self._fail(_FINITE, equation, f"non-finite value {where}")
        scale = max(float(np.max(np.abs(q))), np.finfo(float).tiny)
        for end, val in ((0.0, q[0]), (L, q[-1])):
            if abs(val) > tol * scale:
                self._fail(_ZERO, equation, f"{self.name}({end:.6g}) = {val:.6g} != 0")
        i = int(np.argmin(q))
        if q[i] < -tol * scale:
            self._fail(_NONNEG, equation, f"{self.name}({xs[i]:.6g}) = {q[i]:.6g} < 0")
        # second differences, not divided by h^2 (no overflow or underflow for any xi_T)
        with np.errstate(over="ignore", under="ignore", invalid="ignore"):
            d2 = q[2:] - 2 * q[1:-1] + q[:-2]
            if not np.all(np.isfinite(d2)):
                j = int(np.flatnonzero(~np.isfinite(d2))[0])
                self._fail(_FINITE, equation, f"second difference overflows at xi = {xs[j + 1]:.6g}")
            lim = 0.0 if strict else tol * scale
            bad = np.flatnonzero(d2 >= lim) if strict else np.flatnonzero(d2 > lim)
            if bad.size:
                j = bad[np.argmax(d2[bad])]
                h = np.float64(xs[1] - xs[0])
                self._fail(concave, equation, f"second difference {d2[j]:.6g} (/h^2 = {d2[j] / h / h:.6g}) "
                                              f"{'>=' if strict else '>'} 0 at xi = {xs[j + 1]:.6g} "
                                              f"(grid of {n} points)")
        return PressureReport([
            (_ZERO, "numeric", f"end values within {tol:g} of the maximum"),
            (_NONNEG, "numeric", f"grid of {n} points (evidence, not a proof)"),
            (concave, "numeric", f"second differences {'<' if strict else '<='} 0 on a grid of {n} points "
                                 f"(evidence, not a proof)"),
        ])


@dataclasses.dataclass(frozen=True)
class PatchPressure:
    r"""A vertical pressure distribution :math:`q_z(x, y) \ge 0` over a patch, zero on the boundary.

    ``fn(x, y)`` returns the pressure in Pa (vectorised); ``peak`` is its
    reference value :math:`q_z^*` where one exists; ``name`` describes it; ``Fz`` is its load.
    :func:`brushsym.solvers.friction.make_pressure` builds and validates one.
    """

    name: str
    fn: Callable
    peak: Optional[float]
    Fz: float
    #: the patch and semiaxes it was built for (``None``: unknown)
    patch: Optional[str] = None
    a: Optional[float] = None
    b: Optional[float] = None

    def __call__(self, x, y):
        return self.fn(x, y)

    def line(self, eta):
        r"""The pressure along the line :math:`y = \eta` as a :class:`Pressure` of the distance from
        the entrance :math:`\xi = x_\mathscr{L}(\eta) - x` (37), on :math:`[0, 2x_\mathscr{L}(\eta)]`
        (a callable: its checks of Assumption 4.2 are sampled).  The patch and semiaxes must be
        known."""
        if self.patch is None or self.a is None or self.b is None:
            raise InputError("a pressure built for a patch (patch, a, b known)", None,
                             f"{self.name}: patch = {self.patch!r}", ASSUMPTION)
        e = float(_exact_number(eta, "eta (lateral coordinate of the line)", "37"))
        xl = float(half_length(self.patch, self.a, self.b, np.array([e]))[0])
        fn = self.fn
        return Pressure(lambda xi: fn(xl - np.asarray(xi, float), np.full(np.shape(xi), e)), 2.0 * xl,
                        name=f"{self.name} on y = {e:g}")

