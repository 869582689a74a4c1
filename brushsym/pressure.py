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
* any other **symbolic** expression is evaluated at ``dps`` digits on a
  grid (values, and the second derivative obtained symbolically): evidence,
  not a proof;
* a **callable** is sampled on a grid; concavity is tested on the second
  differences: evidence, not a proof.

The parabola (49) is :meth:`Pressure.parabola`.
"""

from __future__ import annotations

import dataclasses

import mpmath
import numpy as np
import sympy as sp

from . import symbols as S
from .errors import InputError

__all__ = ["Pressure", "PressureReport", "ASSUMPTION"]

#: the assumption of the paper these conditions make up
ASSUMPTION = "4.2"

_CONCAVE = "q_z strictly concave in xi on [0, xi_T] (required by Lemmata B.1, B.2)"
_CONCAVE_WEAK = "q_z concave in xi on [0, xi_T] (Remark B.1)"
_ZERO = "q_z = 0 on the boundary xi = 0 and xi = xi_T"
_NONNEG = "q_z >= 0 on [0, xi_T]"
_FINITE = "q_z finite (a real number) on [0, xi_T]"
_C1 = "q_z continuously differentiable on the closed [0, xi_T] (C^1; Remark B.2 relaxes it to the interior)"
_LENGTH = "xi_T > 0 (length of the patch at this eta)"


@dataclasses.dataclass
class PressureReport:
    """What :meth:`Pressure.check` verified: rows ``(condition, method, detail)``."""

    rows: list

    @property
    def exact(self) -> bool:
        """``True`` when every condition was decided exactly."""
        return all(m == "exact" for _, m, _ in self.rows)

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
        accepting a NumPy array.
    length : float or sympy number
        :math:`\xi_\mathscr{T} > 0`, the length of the patch at this :math:`\eta`.
    var : sympy.Symbol, optional
        The variable of an expression ``q`` (default :data:`brushsym.symbols.xi`).
    name : str
        A name for messages.
    """

    def __init__(self, q, length, *, var=None, name="q_z"):
        self.name = name
        try:
            L = sp.nsimplify(length) if isinstance(length, float) else sp.sympify(length)
        except (sp.SympifyError, TypeError) as exc:
            raise InputError(_LENGTH, "37", f"xi_T = {length!r}", ASSUMPTION) from exc
        if not (L.is_number and L.is_real and L.is_positive):
            raise InputError(_LENGTH, "37", f"xi_T = {length!r}", ASSUMPTION)
        self.length = L
        self.var = var if var is not None else S.xi
        if isinstance(q, sp.Lambda):
            (v,) = q.variables
            q = q.expr.subs(v, self.var)
        if isinstance(q, sp.Basic):
            self.expr = sp.sympify(q)
            extra = self.expr.free_symbols - {self.var}
            if extra:
                raise InputError(f"{name} given with numbers for every parameter", None,
                                 f"free symbols {sorted(map(str, extra))} besides {self.var}: "
                                 f"substitute them, or check the conditions symbolically",
                                 ASSUMPTION)
            self.callable = None
        elif callable(q):
            self.expr = None
            self.callable = q
        else:
            raise InputError(f"{name} a SymPy expression or a callable of xi", None, f"got {q!r}",
                             ASSUMPTION)

    # -- constructors ---------------------------------------------------------
    @classmethod
    def parabola(cls, a, qz_star, var=None):
        r"""The parabola (49), :math:`q_z = q_z^*\xi(2a - \xi)/a^2` on :math:`[0, 2a]`."""
        v = var if var is not None else S.xi
        A = sp.nsimplify(a) if isinstance(a, float) else sp.sympify(a)
        Q = sp.nsimplify(qz_star) if isinstance(qz_star, float) else sp.sympify(qz_star)
        return cls(Q * v * (2 * A - v) / A ** 2, 2 * A, var=v, name="q_z of (49)")

    # -- evaluation -----------------------------------------------------------
    def __call__(self, xi):
        """Values at ``xi`` (NumPy array or float)."""
        if self.callable is not None:
            return np.asarray(self.callable(np.asarray(xi, float)), float)
        f = sp.lambdify(self.var, self.expr, "numpy")
        return np.asarray(f(np.asarray(xi, float)), float) + 0.0 * np.asarray(xi, float)

    # -- Assumption 4.2 ---------------------------------------------------------
    def check(self, strict=True, closed_c1=True, equation="47", n=2001, dps=30, tol=1e-12):
        """Verify Assumption 4.2 (``strict=False``: concave only, Remark B.1;
        ``closed_c1=False``: C^1 in the interior only, Remark B.2).

        Returns a :class:`PressureReport`; raises :class:`~brushsym.errors.InputError`
        naming the first violated condition, Assumption 4.2 and ``equation``
        (the equation the caller needs the assumption for).  ``n``, ``dps`` and
        ``tol`` set the grid, precision and tolerance of the sampled checks of
        non-polynomial pressures."""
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
        e = self.expr
        if any(isinstance(c, sp.Float) for c in e.atoms(sp.Number)):
            e = sp.nsimplify(e, rational=True)
        try:
            p = sp.Poly(sp.expand(e), self.var)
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

    def _check_sampled_expr(self, strict, closed_c1, concave, equation, n, dps, tol):
        v, L = self.var, self.length
        rows = []
        for end in (sp.S.Zero, L):
            val = sp.simplify(self.expr.subs(v, end))
            if val.is_zero is True:
                continue
            num = sp.N(val, dps)
            if not num.is_real or abs(num) > tol:
                self._fail(_ZERO, equation, f"{self.name}({end}) = {sp.sstr(val)} != 0")
        rows.append((_ZERO, "exact or numeric", f"simplified, else {dps} digits"))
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
                bad = (c > 0) if strict else (c > tol * scale / Lm ** 2)
                if not mpmath.isfinite(c) or bad:
                    self._fail(concave, equation, f"q_z''({mpmath.nstr(t, 8)}) = {mpmath.nstr(c, 8)} > 0 "
                                                  f"at xi = {mpmath.nstr(t, 8)}")
                if strict and c == 0 and flat is not None:
                    self._fail(concave, equation, f"q_z'' = 0 at xi = {mpmath.nstr(flat, 8)} and "
                                                  f"{mpmath.nstr(t, 8)}: linear between them")
                flat = t if c == 0 else None
        rows.append((_NONNEG, "numeric", f"{n} interior grid points at {dps} digits (evidence, not a proof)"))
        rows.append((concave, "numeric", f"q_z'' (symbolic) at {n} interior grid points at {dps} digits "
                                         f"(evidence, not a proof)"))
        return PressureReport(rows)

    def _check_callable(self, strict, concave, equation, n, tol):
        L = float(self.length)
        xs = np.linspace(0.0, L, n)
        try:
            q = np.asarray(self.callable(xs), float) + 0.0 * xs
        except Exception as exc:  # the callable itself is bad input
            raise InputError(_FINITE, equation, f"{self.name} raised {type(exc).__name__}: {exc}",
                             ASSUMPTION) from exc
        if q.shape != xs.shape or not np.all(np.isfinite(q)):
            bad = np.flatnonzero(~np.isfinite(q))
            where = f"at xi = {xs[bad[0]]:.6g}" if bad.size else f"shape {q.shape}"
            self._fail(_FINITE, equation, f"non-finite value {where}")
        scale = max(float(np.max(np.abs(q))), np.finfo(float).tiny)
        for end, val in ((0.0, q[0]), (L, q[-1])):
            if abs(val) > tol * scale:
                self._fail(_ZERO, equation, f"{self.name}({end:.6g}) = {val:.6g} != 0")
        i = int(np.argmin(q))
        if q[i] < -tol * scale:
            self._fail(_NONNEG, equation, f"{self.name}({xs[i]:.6g}) = {q[i]:.6g} < 0")
        h = xs[1] - xs[0]
        d2 = (q[2:] - 2 * q[1:-1] + q[:-2]) / h ** 2
        lim = 0.0 if strict else tol * scale / h ** 2
        bad = np.flatnonzero(d2 >= lim) if strict else np.flatnonzero(d2 > lim)
        if bad.size:
            j = bad[np.argmax(d2[bad])]
            self._fail(concave, equation, f"second difference {d2[j]:.6g} {'>=' if strict else '>'} 0 "
                                          f"at xi = {xs[j + 1]:.6g} (grid of {n} points)")
        return PressureReport([
            (_ZERO, "numeric", f"end values within {tol:g} of the maximum"),
            (_NONNEG, "numeric", f"grid of {n} points (evidence, not a proof)"),
            (concave, "numeric", f"second differences {'<' if strict else '<='} 0 on a grid of {n} points "
                                 f"(evidence, not a proof)"),
        ])
