r"""Arbitrary-precision reference solution of the exact theory with constant slips.

This module computes the bristle deflection :math:`\boldsymbol u_t(\boldsymbol x, s)`
of the exact theory (Sect. 3, PDE 15, vanishing sliding) with mpmath, at 30
digits by default (40-50 on request), by integrating the characteristic ODEs
(16) numerically.  It is the reference of the high-precision numeric checks.

.. rubric:: Why it is independent

It never uses a closed-form solution of the paper: no circular trajectories
(26a), no rotation matrices (21), no arctangent formulas (26b), (28a), (63),
no leading edges (56), (66) and no regions (57).  It only knows

* the velocity field (2a) with the camber tensor (2c),
  :math:`\bar{\boldsymbol v}_t = (-1 + \varphi_\gamma y,\ -\varphi_\gamma x)`;
* the right-hand side of (16c),
  :math:`\mathbf A_{\varphi_\psi}\boldsymbol\zeta + \boldsymbol\sigma + \mathbf A_\varphi\boldsymbol x`
  with the spin tensor (2b), :math:`\mathbf A_{\varphi_\psi} = \chi_\psi\mathbf A_\varphi`,
  :math:`\varphi_\gamma = \chi_\gamma\varphi`, :math:`\chi_\psi = 1 - \chi_\gamma`;
* the patch as a set, (55) or (65), through functions :math:`g_i(\boldsymbol x)`
  that are :math:`\le 0` on the closed patch (one per edge of the rectangle,
  :math:`\pm x/a - 1` and :math:`\pm y/b - 1`; :math:`x^2/a^2 + y^2/b^2 - 1` for the
  ellipse);
* the BC (10) (:math:`\boldsymbol u_t = \boldsymbol 0` where the characteristic
  enters the patch) and the IC (11).

The leading edge is not given to the solver: it is wherever the backward
trajectory first leaves the patch.  The double-precision solver
:mod:`brushsym.solvers.characteristics` follows the same recipe with SciPy; the
two share no solver code (each takes its patches, mpmath or float, from
:mod:`brushsym.symbolic.patches`; importing ``MPRectangle`` and ``MPEllipse``
from this module still works but is deprecated).

.. rubric:: Algorithm

For a query point :math:`\boldsymbol x` and travelled distance :math:`s`:

1. *Backward trace.*  The trajectory (16b) is integrated backward,
   :math:`d\boldsymbol x/d\tau = -\bar{\boldsymbol v}_t(\boldsymbol x)`, from the query
   point, until it first leaves the closed patch (the characteristic entered
   through the leading edge at :math:`\boldsymbol x_0`, after the elapsed distance
   :math:`\Sigma`: the point lies in :math:`\mathscr P^-`, Eq. 30) or until
   :math:`\tau = s` (the characteristic starts at the back-traced point
   :math:`\boldsymbol x_0` at :math:`s = 0`, from the IC: the point lies in
   :math:`\mathscr P^+`, Eq. 35).  With :math:`s = \infty` the steady state
   (27) is computed.
2. *Forward integration.*  The full system (16b)-(16c) is integrated forward
   from :math:`\boldsymbol x_0` over :math:`\Sigma` (or :math:`s`), from
   :math:`\boldsymbol\zeta = \boldsymbol 0` (BC 10) or
   :math:`\boldsymbol\zeta = \boldsymbol u_{t0}(\boldsymbol x_0)` (IC 11).  The distance
   between the end of this trajectory and the query point is returned as a
   diagnostic (``closure``).

*Integrator.*  A Taylor-series method.  With constant slips the right-hand
side of (16) is affine, so the Taylor coefficients of the state follow from
the recursion :math:`\boldsymbol Y_{k+1} = \boldsymbol f_k(\boldsymbol Y_k)/(k+1)`, where
:math:`\boldsymbol f_k` is the right-hand side with its constant terms kept in
:math:`\boldsymbol f_0` only (the Taylor coefficients of the composition of an
affine map with a series).  This is automatic differentiation of the
right-hand side, not a closed form: the same recursion integrates any affine
field.  Steps are :math:`h \le 2/\max(|\varphi_\gamma|, |\varphi_\psi|)` (the whole
length when both vanish); the order is raised until two consecutive terms
:math:`|\boldsymbol Y_k| h^k` fall below the working precision times the size of
the state (error control by the tail of the series; the order is about 40 at
40 working digits).  The arithmetic runs with :data:`GUARD_DIGITS` more digits
than requested.

*Boundary crossings.*  On each step every :math:`g_i` along the trajectory is
a polynomial :math:`P(\tau)` known to working precision (the dense output of
the Taylor method).  Its first upward crossing of the threshold is found with
a Taylor model: :math:`P(\tau) = c_0 + c_1\tau + c_2\tau^2 + R(\tau)` with
:math:`|R| \le T` and :math:`|R'| \le T'` on :math:`[0, \delta]`, :math:`T` and
:math:`T'` bounded by majorant series (for the ellipse, the majorant of the
product of the series of :math:`x` and :math:`y`).  On an interval the crossing
is excluded when the upper bound of :math:`P` stays below the threshold, or
certified unique when :math:`P' > 0` there and :math:`P` ends above it (then it
is located by safeguarded Newton iteration on the dense output, to full
working precision); otherwise the interval is halved, the left half first.  A
trajectory that leaves the patch and re-enters it within a step (the cambered
rectangle below its edge :math:`y = -b\,\mathrm{sgn}\,\varphi_\gamma`, the cambered
ellipse near :math:`(0, -b\,\mathrm{sgn}\,\varphi_\gamma)`) is therefore never
missed, and the entry point is the *first* crossing going backward.  A
trajectory that runs along the boundary or touches it from inside (a lateral
edge of the rectangle when :math:`\varphi_\gamma = 0`, a neutral point, Eq. 9b)
stays in the closed patch: leaving means exceeding the threshold by more than
a few hundred units of the last place.  A query point on the boundary whose
backward trajectory points outwards (the leading edge, Eq. 9a) gives
:math:`\Sigma = 0` and :math:`\boldsymbol u_t = \boldsymbol 0`.

The threshold of each :math:`g_i` is :math:`\max(0, g_i(\boldsymbol x))`: a query
point outside the patch by rounding (at most a relative :math:`10^{-12}` is
accepted) is treated as lying on the boundary, as in the double-precision
solver.

.. rubric:: Validity

The trajectories are graphs over :math:`x` when (54a)/(54b) hold on the
patch, i.e. :math:`b\,|\varphi_\gamma| < 1`; then
:math:`\bar v_x = -1 + \varphi_\gamma y \le -(1 - b|\varphi_\gamma|) < 0` and every
backward trajectory leaves the patch within :math:`2a/(1 - b|\varphi_\gamma|)`.
The solver refuses other inputs.

.. rubric:: Cost

Measured with ``benchmarks/bench_mp_reference.py`` on a 2-core x86_64
machine (CPython 3.11, mpmath 1.3 with its pure-Python backend), 12 random
parameter sets with :math:`a \in [0.05, 0.2]`, :math:`b \in [0.05, 0.1]`,
:math:`|\varphi| \le 20`, :math:`\chi_\gamma \in [0, 1]`, :math:`|\sigma_x|, |\sigma_y| \le 0.3`,
:math:`b|\varphi_\gamma| \le 0.9`, both patches: at 30 digits about 19 ms per point
on average in the steady state (largest 44 ms) and 10-12 ms in a transient
(largest 30 ms); at 50 digits 27 ms (largest 62 ms).  Strong camber
(:math:`b|\varphi_\gamma| = 0.99`, :math:`|\varphi| = 20`) stays below about 60 ms.

Units: lengths in m, slips dimensionless, spins in 1/m (the solver is
scale-free).
"""

from __future__ import annotations

import dataclasses
from typing import Callable, Optional, Tuple

import mpmath
from mpmath import mpf

from ..errors import require
# the patches live in brushsym.symbolic.patches; the names stay importable from here
from ..symbolic.patches import MPEllipse, MPRectangle, make_mp_patch  # noqa: F401

__all__ = [
    "GUARD_DIGITS",
    "MPResult",
    "MPReference",
    "mp_solve",
]

#: digits carried beyond the requested ``dps`` by all the arithmetic
GUARD_DIGITS = 10

#: relative tolerance of the membership test of the query point
INSIDE_RTOL = 1e-12

_NMAX = 200  # highest Taylor order before a step is halved
_MAX_DEPTH = 400  # deepest bisection of a step in the crossing search

IC = Callable[[mpf, mpf], Tuple[mpf, mpf]]


# --------------------------------------------------------------------------
# Taylor expansions
# --------------------------------------------------------------------------
class _Expansion:
    """Taylor coefficients ``c[i][k]`` of the components ``i`` of the state at
    the start of an interval of length ``delta``, for a right-hand side
    ``rate(Y, constant)`` that is affine in ``Y`` (``constant`` says whether
    its constant terms are included)."""

    __slots__ = ("c", "delta", "order")

    def __init__(self, rate, Y0, delta, floor, eps):
        self.delta = delta
        c = [[v] for v in Y0]
        cur = list(Y0)
        size = max([abs(v) for v in Y0] + [floor])
        dk = mpf(1)
        small = 0
        for k in range(_NMAX):
            r = rate(cur, k == 0)
            cur = [v / (k + 1) for v in r]
            dk *= delta
            for ci, v in zip(c, cur):
                ci.append(v)
            term = max(abs(v) for v in cur) * dk
            if term > size:
                size = term
            if term <= eps * size:
                small += 1
                if small == 2:
                    break
            else:
                small = 0
        else:
            raise _NoConvergence
        self.c = c
        self.order = len(c[0]) - 1

    def value(self, tau):
        out = []
        for ci in self.c:
            v = ci[-1]
            for a in reversed(ci[:-1]):
                v = v * tau + a
            out.append(v)
        return out

    def derivative(self, tau):
        out = []
        n = self.order
        for ci in self.c:
            v = n * ci[n]
            for k in range(n - 1, 0, -1):
                v = v * tau + k * ci[k]
            out.append(v)
        return out

    def split(self, i, delta):
        """``(q0, q1, q2, tail, dtail)`` of component ``i`` on ``[0, delta]``:
        the first three coefficients and the majorants
        :math:`\\sum_{k\\ge3}|c_k|\\delta^k` and :math:`\\sum_{k\\ge3}k|c_k|\\delta^{k-1}`."""
        ci = self.c[i]
        n = len(ci)
        q = [ci[k] if k < n else mpf(0) for k in range(3)]
        tail = dtail = mpf(0)
        if n > 3:
            dk = delta * delta  # delta^(k-1) for k = 3
            for k in range(3, n):
                a = abs(ci[k]) * dk
                dtail += k * a
                tail += a * delta
                dk *= delta
        return q[0], q[1], q[2], tail, dtail


class _NoConvergence(Exception):
    """The Taylor series did not converge to working precision: halve the step."""


def _cubic_max(c1, c2, K, delta):
    """Maximum of c1 t + c2 t^2 + K t^3 (K >= 0) on [0, delta]."""
    best = max(mpf(0), ((K * delta + c2) * delta + c1) * delta)
    if K == 0:
        if c2 < 0 and 0 < c1 < -2 * c2 * delta:
            best = max(best, -c1 * c1 / (4 * c2))
        return best
    D = c2 * c2 - 3 * K * c1  # critical points of the cubic: 3K t^2 + 2 c2 t + c1 = 0
    if D >= 0:
        q = -(c2 + (mpmath.sqrt(D) if c2 >= 0 else -mpmath.sqrt(D)))  # without cancellation
        for t in ((q / (3 * K),) + ((c1 / q,) if q != 0 else ())):
            if 0 < t < delta:
                best = max(best, ((K * t + c2) * t + c1) * t)
    return best


# --------------------------------------------------------------------------
# result
# --------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class MPResult:
    r"""Deflection at one point and the characteristic that produced it.

    All the numbers are :class:`mpmath.mpf` at the working precision
    (``dps`` + :data:`GUARD_DIGITS` digits; about ``dps`` of them are correct).

    Attributes
    ----------
    ux, uy : mpf
        Deflection :math:`\boldsymbol u_t(\boldsymbol x, s)`, m.
    x0, y0 : mpf
        Start of the characteristic: the entry point on the leading edge (BC 10)
        or the back-traced point at :math:`s = 0` (IC 11, Eq. 32), m.
    elapsed : mpf
        Length :math:`\Sigma` of the characteristic from its start to the query
        point (:math:`\Sigma(\boldsymbol x)` of (28a) in :math:`\mathscr P^-`,
        :math:`s` in :math:`\mathscr P^+`), m.
    from_leading_edge : bool
        ``True`` if the characteristic enters through the leading edge
        (:math:`\mathscr P^-`, Eq. 30), ``False`` if it starts from the IC
        (:math:`\mathscr P^+`, Eq. 35).
    edge : str or None
        The piece of the boundary crossed: ``"x=a"``, ``"x=-a"``, ``"y=b"``,
        ``"y=-b"`` (rectangle), ``"ellipse"``; ``None`` for the IC.
    closure : mpf
        Distance between the end of the forward-integrated trajectory and the
        query point (a diagnostic of the integration), m.
    path : tuple
        ``(tau, x, y)`` at the nodes of the backward trace, from the query point
        (``tau = 0``) to the start point (``tau = elapsed``).
    dps : int
        The requested number of digits.
    """

    ux: mpf
    uy: mpf
    x0: mpf
    y0: mpf
    elapsed: mpf
    from_leading_edge: bool
    edge: Optional[str]
    closure: mpf
    path: tuple
    dps: int

    @property
    def Sigma(self):
        """Alias of :attr:`elapsed`."""
        return self.elapsed


# --------------------------------------------------------------------------
# the solver
# --------------------------------------------------------------------------
def _num(v, name):
    """``v`` as an mpf at the current precision (strings are read at it)."""
    try:
        v = mpf(v) if isinstance(v, str) else mpmath.mpmathify(v)
    except (TypeError, ValueError):
        pass
    require(isinstance(v, mpf) and mpmath.isfinite(v), f"{name} is a finite real number", None,
            f"{name} = {v!r}")
    return v


class MPReference:
    r"""Arbitrary-precision solver of the exact theory (PDE 15) with constant slips.

    Parameters
    ----------
    patch : {"rectangle", "ellipse"}
        Contact patch (55) or (65).
    a, b : number or str
        Semiaxes, m.  Numbers are converted exactly (a float is its binary
        value); strings are read at the working precision (``"0.075"``).
    sigma_x, sigma_y : number or str
        Theoretical slips :math:`\sigma_x, \sigma_y`, -.
    phi : number or str
        Total spin :math:`\varphi`, 1/m.
    chi_gamma : number or str, optional
        Camber ratio :math:`\chi_\gamma` (default 1):
        :math:`\varphi_\gamma = \chi_\gamma\varphi`, :math:`\varphi_\psi = (1 - \chi_\gamma)\varphi`.
    classic : bool
        The classic theory of Sect. 4.1 instead (PDE 39):
        :math:`\bar{\boldsymbol v}_t = -\hat{\boldsymbol e}_x`, :math:`\chi_\psi = 0`, the full
        spin kept in the forcing :math:`\mathbf A_\varphi\boldsymbol x`.  ``chi_gamma``
        must then be left out.
    dps : int
        Decimal digits wanted (default 30); the arithmetic carries
        :data:`GUARD_DIGITS` more.

    Raises
    ------
    brushsym.errors.InputError
        For a or b not positive (55)/(65), non-finite inputs, or
        :math:`b|\varphi_\gamma| \ge 1` (the trajectories are not graphs over
        :math:`x` on the patch, (54a)/(54b)).

    Notes
    -----
    :meth:`velocity` and :meth:`deflection_rate` are the only places where the
    model enters; a subclass may change them (the tests build a deliberately
    wrong model this way).
    """

    def __init__(self, patch, a, b, sigma_x=0, sigma_y=0, phi=0, chi_gamma=None, *, classic=False,
                 dps=30):
        require(isinstance(dps, int) and 15 <= dps <= 1000, "dps is an integer in [15, 1000]", None,
                f"dps = {dps!r}")
        self.dps = dps
        self.wdps = dps + GUARD_DIGITS
        self.classic = bool(classic)
        with mpmath.workdps(self.wdps):
            self.patch = make_mp_patch(patch, _num(a, "a"), _num(b, "b"))
            self.sigma_x = _num(sigma_x, "sigma_x")
            self.sigma_y = _num(sigma_y, "sigma_y")
            self.phi = _num(phi, "phi")
            if self.classic:
                require(chi_gamma is None, "chi_gamma left out in the classic theory (39)", "39",
                        f"chi_gamma = {chi_gamma!r}")
                self.chi_gamma = None
                self.phi_gamma = mpf(0)
                self.phi_psi = mpf(0)
            else:
                cg = _num(1 if chi_gamma is None else chi_gamma, "chi_gamma")
                self.chi_gamma = cg
                self.phi_gamma = cg * self.phi
                self.phi_psi = (1 - cg) * self.phi
            b_ = self.patch.b
            require(b_ * abs(self.phi_gamma) < 1,
                    "b*|phi_gamma| < 1, i.e. y*sgn(phi_gamma) < 1/|phi_gamma| on the whole patch "
                    "(54a)/(54b) (the trajectories are graphs over x)", "54a/54b",
                    f"b*|phi_gamma| = {mpmath.nstr(b_ * abs(self.phi_gamma), 6)}")
            self.eps = mpf(2) ** (-mpmath.mp.prec)
            self.tol_out = mpf(2) ** (12 - mpmath.mp.prec)  # "outside" means above by more than this
            self.floor = self.patch.a + self.patch.b  # size floor of the state in the error control
            rb = abs(self.phi_gamma)
            rf = max(rb, abs(self.phi_psi))
            self.hmax_back = 2 / rb if rb else None
            self.hmax_fwd = 2 / rf if rf else None
            # longest arc of a trajectory inside the patch (dx/dtau >= 1 - b|phi_gamma|)
            self.horizon = (2 * self.patch.a * (1 + mpf(INSIDE_RTOL)) + self.patch.b * mpf("1e-6")) \
                / (1 - b_ * rb) * mpf("1.001")

    # ---------------------------------------------------------------- model
    def velocity(self, x, y, constant=True):
        r"""Velocity field (2a) with the camber tensor (2c),
        :math:`\bar{\boldsymbol v}_t = (-1 + \varphi_\gamma y,\ -\varphi_\gamma x)`; without
        the constant term if ``constant`` is false (higher Taylor coefficients)."""
        vx = self.phi_gamma * y
        if constant:
            vx -= 1
        return vx, -self.phi_gamma * x

    def deflection_rate(self, zx, zy, x, y, constant=True):
        r"""Right-hand side of (16c),
        :math:`\mathbf A_{\varphi_\psi}\boldsymbol\zeta + \boldsymbol\sigma + \mathbf A_\varphi\boldsymbol x
        = (-\varphi_\psi\zeta_y + \sigma_x - \varphi y,\ \varphi_\psi\zeta_x + \sigma_y + \varphi x)`;
        without :math:`\boldsymbol\sigma` if ``constant`` is false."""
        rx = -self.phi_psi * zy - self.phi * y
        ry = self.phi_psi * zx + self.phi * x
        if constant:
            rx += self.sigma_x
            ry += self.sigma_y
        return rx, ry

    def _backward_rate(self, Y, constant):
        vx, vy = self.velocity(Y[0], Y[1], constant)
        return -vx, -vy

    def _forward_rate(self, Y, constant):
        vx, vy = self.velocity(Y[0], Y[1], constant)
        rx, ry = self.deflection_rate(Y[2], Y[3], Y[0], Y[1], constant)
        return vx, vy, rx, ry

    def _expand(self, rate, Y, delta):
        return _Expansion(rate, Y, delta, self.floor, self.eps)

    # ------------------------------------------------------------ crossings
    def _quadratic_up(self, d0, c1, c2, delta):
        """First upward zero of d0 + c1 t + c2 t^2 in [0, delta] (None if none)."""
        if d0 >= 0 and (c1 > 0 or (c1 == 0 and c2 > 0)):
            return mpf(0)
        if c2 == 0:
            if c1 > 0:
                r = -d0 / c1
                return r if 0 <= r <= delta else None
            return None
        D = c1 * c1 - 4 * c2 * d0
        if D < 0:
            return None
        sq = mpmath.sqrt(D)
        q = -(c1 + (sq if c1 >= 0 else -sq)) / 2
        if q == 0:
            return mpf(0)
        r1, r2 = sorted((q / c2, d0 / q))
        r = r2 if c2 > 0 else r1
        return r if 0 <= r <= delta else None

    def _P(self, E, edge, tau, thr):
        x, y = E.value(tau)
        return self.patch.g(edge, x, y) - thr

    def _newton(self, E, edge, thr, lo, hi, plo, phig):
        """Unique zero of the increasing P - thr in [lo, hi] (P(lo) <= thr < P(hi))."""
        t = lo - plo * (hi - lo) / (phig - plo)
        # P carries rounding errors of a few units of the last place: stop at a
        # step of 2^10 of them relative to the bracket
        stop = self.eps * 1024 * (hi - lo)
        for _ in range(100):
            x, y = E.value(t)
            dx, dy = E.derivative(t)
            p = self.patch.g(edge, x, y) - thr
            if p == 0:
                return t
            if p > 0:
                hi = t
            else:
                lo = t
            d = self.patch.dg(edge, x, y, dx, dy)
            tn = t - p / d if d > 0 else (lo + hi) / 2
            if not (lo <= tn <= hi):
                tn = (lo + hi) / 2
            if abs(tn - t) <= stop or hi - lo <= stop:
                return tn
            t = tn
        raise RuntimeError("boundary crossing: Newton iteration did not converge")  # pragma: no cover

    def _first_exit(self, E, delta, thr, depth=0):
        """First upward crossing ``(tau, edge)`` of a threshold by some g_i along
        the expansion E on [0, delta], or None."""
        margin = self.eps * 8 * self.floor
        tol = self.tol_out
        best = None
        uncertain = False
        for edge, c0, c1, c2, T, T1, M in self.patch.models(E, delta, margin):
            th = thr[edge]
            d0 = c0 - th
            if d0 >= 0 and (c1 > 0 or (c1 == 0 and c2 > 0)):
                return mpf(0), edge  # on the boundary, leaving it backward
            if d0 + M + _cubic_max(c1, c2, T / delta ** 3, delta) <= tol:
                continue  # stays in the closed patch
            if T + T1 * delta <= tol:  # a quadratic to working precision
                r = self._quadratic_up(d0, c1, c2, delta)
            elif min(c1, c1 + 2 * c2 * delta - T1) > 0:  # increasing
                pend = self._P(E, edge, delta, th)
                if pend <= 0:
                    continue
                r = mpf(0) if d0 >= 0 else self._newton(E, edge, th, mpf(0), delta, d0, pend)
            elif max(c1, c1 + 2 * c2 * delta + T1) < 0:  # decreasing from inside
                continue
            else:
                uncertain = True
                continue
            if r is not None and (best is None or r < best[0]):
                best = (r, edge)
        if not uncertain:
            return best
        if depth >= _MAX_DEPTH:  # pragma: no cover - guarded by the quadratic case
            raise RuntimeError("boundary crossing: bisection too deep")
        half = delta / 2
        left = self._first_exit(E, half, thr, depth + 1)
        if left is not None:
            return left
        Emid = self._expand(self._backward_rate, E.value(half), half)
        right = self._first_exit(Emid, half, thr, depth + 1)
        if right is not None:
            return half + right[0], right[1]
        return None

    # ---------------------------------------------------------------- passes
    def _backtrace(self, x, y, horizon):
        """Backward trajectory from (x, y) over at most ``horizon``: returns
        (tau, x0, y0, edge or None, nodes)."""
        thr = {e: max(mpf(0), self.patch.g(e, x, y)) for e in self.patch.edges}
        tau = mpf(0)
        X = [x, y]
        nodes = [(tau, x, y)]
        h = horizon if self.hmax_back is None else min(horizon, self.hmax_back)
        while True:
            delta = min(h, horizon - tau)
            try:
                E = self._expand(self._backward_rate, X, delta)
            except _NoConvergence:  # pragma: no cover - steps are chosen to converge
                h /= 2
                continue
            hit = self._first_exit(E, delta, thr)
            if hit is not None:
                t_local, edge = hit
                X = E.value(t_local)
                tau = tau + t_local
                nodes.append((tau, X[0], X[1]))
                return tau, X[0], X[1], edge, nodes
            X = E.value(delta)
            tau = tau + delta
            nodes.append((tau, X[0], X[1]))
            if tau >= horizon:
                return tau, X[0], X[1], None, nodes

    def _forward(self, Y, length):
        t = mpf(0)
        h = length if self.hmax_fwd is None else min(length, self.hmax_fwd)
        while t < length:
            delta = min(h, length - t)
            try:
                E = self._expand(self._forward_rate, Y, delta)
            except _NoConvergence:  # pragma: no cover
                h /= 2
                continue
            Y = E.value(delta)
            t = t + delta
        return Y

    def solve(self, x, y, s=None, ic: Optional[IC] = None) -> MPResult:
        r"""Deflection :math:`\boldsymbol u_t(\boldsymbol x, s)` at one point.

        Parameters
        ----------
        x, y : number or str
            Query point in the closed patch (relative tolerance
            :data:`INSIDE_RTOL`), m.
        s : number, str or None
            Travelled distance since the start of the manoeuvre, m (:math:`s = 0`
            is the IC); ``None`` or ``inf`` for the steady state.
        ic : callable, optional
            ``ic(x0, y0) -> (ux0, uy0)``, the initial deflection (11) at a point
            of the patch, called with and returning :class:`mpmath.mpf` (it runs
            at the working precision).  ``None`` means zero.

        Returns
        -------
        MPResult
        """
        with mpmath.workdps(self.wdps):
            x, y = _num(x, "x"), _num(y, "y")
            P = self.patch
            require(P.contains(x, y, INSIDE_RTOL), f"point inside the {P.name} patch", P.eq,
                    f"(x, y) = ({mpmath.nstr(x, 17)}, {mpmath.nstr(y, 17)})")
            if s is None:
                s = mpmath.inf
            elif isinstance(s, str):
                s = mpf(s)
            else:
                s = mpmath.mpmathify(s)
            require(isinstance(s, mpf) and not mpmath.isnan(s) and s >= 0,
                    "s >= 0 (travelled distance)", "11", f"s = {s!r}")

            def start_value(x0, y0):
                if ic is None:
                    return mpf(0), mpf(0)
                u0 = ic(x0, y0)
                return mpmath.mpmathify(u0[0]), mpmath.mpmathify(u0[1])

            if s == 0:
                ux, uy = start_value(x, y)
                return MPResult(ux, uy, x, y, mpf(0), False, None, mpf(0), ((mpf(0), x, y),), self.dps)
            steady = mpmath.isinf(s)
            horizon = self.horizon if steady else s
            tau, x0, y0, edge, nodes = self._backtrace(x, y, horizon)
            from_edge = edge is not None and (steady or tau < s)
            if not from_edge and steady:
                raise RuntimeError(f"the trajectory through ({mpmath.nstr(x, 17)}, {mpmath.nstr(y, 17)}) "
                                   f"does not leave the patch")  # pragma: no cover
            if from_edge:
                z0 = (mpf(0), mpf(0))
            else:  # the characteristic starts at s = 0 (an exit exactly at s counts here)
                tau, edge = s, None
                z0 = start_value(x0, y0)
            Y = self._forward([x0, y0, z0[0], z0[1]], tau)
            closure = mpmath.hypot(Y[0] - x, Y[1] - y)
            return MPResult(Y[2], Y[3], x0, y0, tau, from_edge, edge, closure, tuple(nodes), self.dps)


def mp_solve(patch, x, y, s=None, *, a, b, sigma_x=0, sigma_y=0, phi=0, chi_gamma=None,
             classic=False, ic: Optional[IC] = None, dps=30) -> MPResult:
    """Deflection at one point in one call (see :class:`MPReference` and
    :meth:`MPReference.solve` for the arguments and the result); the same as::

        MPReference(patch, a, b, sigma_x, sigma_y, phi, chi_gamma, classic=classic,
                    dps=dps).solve(x, y, s, ic)
    """
    return MPReference(patch, a, b, sigma_x, sigma_y, phi, chi_gamma, classic=classic,
                       dps=dps).solve(x, y, s, ic)
