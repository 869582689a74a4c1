r"""Numerical solution of the transport PDEs along their characteristics.

This module is an *independent* numerical solver of the linear transport
equations of the brush theory under vanishing sliding (Assumption 3.1).  It
never uses a closed-form solution: it integrates the characteristic ODEs (16)
numerically and is meant to validate the closed forms of the derivations and
the generated evaluators of :mod:`brushsym.numeric`.

The PDE (15) of the exact theory reads

.. math::
    \frac{\partial \boldsymbol u_t}{\partial s}
    + (\bar{\boldsymbol v}_t\cdot\nabla_t)\,\boldsymbol u_t
    = \boldsymbol\sigma(s) + \mathbf A_\varphi(s)\,\boldsymbol x
    + \mathbf A_{\varphi_\psi}(s)\,\boldsymbol u_t,
    \qquad \bar{\boldsymbol v}_t(\boldsymbol x, s)
    = -\hat{\boldsymbol e}_x + \mathbf A_{\varphi_\gamma}(s)\,\boldsymbol x \quad (2a),

with the spin, camber and turning tensors (2b), (2c) and
:math:`\mathbf A_{\varphi_\psi} = \chi_\psi\mathbf A_\varphi`.  Its
characteristics (16) are

.. math::
    \frac{ds}{d\varsigma} = 1, \qquad
    \frac{d\boldsymbol x}{d\varsigma} = \bar{\boldsymbol v}_t(\boldsymbol x, s), \qquad
    \frac{d\boldsymbol\zeta}{d\varsigma} = \mathbf A_{\varphi_\psi}(s)\boldsymbol\zeta
    + \boldsymbol\sigma(s) + \mathbf A_\varphi(s)\boldsymbol x .

The classic theory of Sect. 4.1 (PDE 39) is the special case
:math:`\bar{\boldsymbol v}_t = -\hat{\boldsymbol e}_x`, :math:`\chi_\psi = 0`,
i.e. :math:`\varphi_\gamma = \varphi_\psi = 0` in the velocity field and in the
coupling, with the full spin :math:`\varphi` kept in the forcing
:math:`\mathbf A_\varphi\boldsymbol x` (:meth:`TransportModel.classic`).

.. rubric:: Algorithm

For a query point :math:`\boldsymbol x` at travelled distance :math:`s`:

1. the trajectory (16b) through :math:`\boldsymbol x` is integrated *backward*
   in :math:`\varsigma` until either it leaves the patch (a terminal event on
   the patch boundary: the trajectory entered through the leading edge
   :math:`\mathscr L`, Definition 2.1, Eq. 9a) or the elapsed distance reaches
   :math:`s` (the characteristic starts on the patch at :math:`s = 0`, at the
   back-traced point :math:`\boldsymbol x_0`, cf. Eq. 32);
2. the full characteristic system (16b)-(16c) is integrated *forward* from the
   start point to the query point, from :math:`\boldsymbol\zeta = \boldsymbol 0`
   (BC, Eq. 10) or from :math:`\boldsymbol\zeta = \boldsymbol u_{t0}(\boldsymbol x_0)`
   (IC, Eq. 11).

Two integrators are available: an adaptive one (:func:`scipy.integrate.solve_ivp`,
default ``DOP853`` with tight tolerances, boundary crossings located by its
event root finder on the dense output; the maxima of each smooth constraint of
the patch along the trajectory are events too, so that a trajectory leaving the
patch and coming back within one step, a shallow dip out of it, is seen at its
maximum and its exit located before it), and a classic fixed-step fourth-order
Runge-Kutta scheme (``method="rk4"``), vectorised over the points, whose
boundary crossings are located by solving for the length of the last RK4 step
so that the order of the scheme is kept (used by the convergence tests; it
checks the boundary at the ends of its steps only, so its step must be smaller
than any dip out of the patch).  In
the classic theory the trajectories are straight and the deflection rate is
linear in :math:`\varsigma`, so RK4 is exact there up to rounding.

Units: lengths in m, slips dimensionless, spins in 1/m; the solver itself is
scale-free.

:func:`steady_deflection` was called ``steady_state`` (a name that stays importable, deprecated:
:func:`brushsym.solvers.friction.steady_state` is the steady state with limited friction).
The patches (:class:`~brushsym.symbolic.patches.RectanglePatch`,
:class:`~brushsym.symbolic.patches.EllipsePatch`,
:func:`~brushsym.symbolic.patches.make_patch`, ``BOUNDARY_TOL``) live in
:mod:`brushsym.symbolic.patches`; importing them from this module still works
but is deprecated.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Callable, Union

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from ..errors import InputError, require
# the patches live in brushsym.symbolic.patches; the names stay importable from here
from ..symbolic.patches import BOUNDARY_TOL, EllipsePatch, RectanglePatch, make_patch  # noqa: F401

Slip = Union[float, Callable[[float], float]]

__all__ = [
    "TransportModel",
    "CharacteristicResult",
    "solve",
    "steady_deflection",
    "classic_u",
    "classic_u_steady",
    "rk4_step",
]


# --------------------------------------------------------------------------
# the transport model: velocity field (2a) and right-hand side (16c)
# --------------------------------------------------------------------------
def _as_function(value, name):
    if callable(value):
        return value, False
    v = float(value)
    require(math.isfinite(v), f"{name} is finite", None, f"{name} = {value!r}")
    return (lambda s, v=v: v), True


@dataclasses.dataclass(frozen=True)
class TransportModel:
    r"""Slips and spins of the transport system (15)/(16).

    Each quantity is a float (constant input) or a callable of the travelled
    distance :math:`s` returning a float.

    Parameters
    ----------
    sigma_x, sigma_y : float or callable
        Theoretical longitudinal and lateral slips :math:`\sigma_x, \sigma_y`, -.
    phi : float or callable
        Total spin :math:`\varphi` in the forcing :math:`\mathbf A_\varphi\boldsymbol x`
        of (16c), 1/m.
    phi_gamma : float or callable
        Camber spin :math:`\varphi_\gamma` in the velocity field (2a), (16b), 1/m.
        Zero in the classic theory.
    phi_psi : float or callable
        Turn spin :math:`\varphi_\psi = \chi_\psi\varphi` in the coupling
        :math:`\mathbf A_{\varphi_\psi}\boldsymbol\zeta` of (16c), 1/m.  Zero in the
        classic theory.

    Notes
    -----
    In the exact theory :math:`\varphi = \varphi_\gamma + \varphi_\psi`
    (:meth:`exact`); the classic theory (:meth:`classic`) drops
    :math:`\varphi_\gamma` from the velocity field and :math:`\varphi_\psi` from the
    coupling but keeps :math:`\varphi` in the forcing.
    """

    sigma_x: Slip = 0.0
    sigma_y: Slip = 0.0
    phi: Slip = 0.0
    phi_gamma: Slip = 0.0
    phi_psi: Slip = 0.0

    def __post_init__(self):
        constant = True
        for name in ("sigma_x", "sigma_y", "phi", "phi_gamma", "phi_psi"):
            f, const = _as_function(getattr(self, name), name)
            object.__setattr__(self, "_" + name, f)
            constant &= const
        object.__setattr__(self, "_constant", constant)

    @classmethod
    def classic(cls, sigma_x=0.0, sigma_y=0.0, phi=0.0):
        r"""The classic theory, Sect. 4.1: :math:`\bar{\boldsymbol v}_t = -\hat{\boldsymbol e}_x`,
        :math:`\chi_\psi = 0` (PDE 39)."""
        return cls(sigma_x, sigma_y, phi, 0.0, 0.0)

    @classmethod
    def exact(cls, sigma_x=0.0, sigma_y=0.0, phi=0.0, chi_gamma=1.0):
        r"""The exact theory, Sect. 3 (PDE 15), with :math:`\varphi_\gamma = \chi_\gamma\varphi`,
        :math:`\varphi_\psi = \chi_\psi\varphi`, :math:`\chi_\psi = 1 - \chi_\gamma`
        (text after Eqs. 3)."""
        cg = float(chi_gamma)
        if callable(phi):
            pg, pp = (lambda s: cg * phi(s)), (lambda s: (1.0 - cg) * phi(s))
        else:
            pg, pp = cg * float(phi), (1.0 - cg) * float(phi)
        return cls(sigma_x, sigma_y, phi, pg, pp)

    @property
    def constant(self):
        """``True`` if all the inputs are constants (needed for the steady state)."""
        return self._constant

    def _values(self, s):
        """(sigma_x, sigma_y, phi, phi_gamma, phi_psi) at s (floats, or arrays for array s)."""
        names = ("sigma_x", "sigma_y", "phi", "phi_gamma", "phi_psi")
        if self._constant:
            return tuple(getattr(self, "_" + n)(0.0) for n in names)
        if np.ndim(s) == 0:
            s = float(s)
            return tuple(float(getattr(self, "_" + n)(s)) for n in names)
        s = np.asarray(s, float)
        return tuple(np.array([float(getattr(self, "_" + n)(t)) for t in s.ravel()]).reshape(s.shape)
                     for n in names)

    def velocity(self, x, y, s):
        r"""Velocity field (2a), :math:`\bar{\boldsymbol v}_t = -\hat{\boldsymbol e}_x
        + \mathbf A_{\varphi_\gamma}(s)\boldsymbol x` with the camber tensor (2c):
        returns :math:`(-1 + \varphi_\gamma y,\ -\varphi_\gamma x)`."""
        _, _, _, pg, _ = self._values(s)
        return -1.0 + pg * y, -pg * x

    def deflection_rate(self, zx, zy, x, y, s):
        r"""Right-hand side of (16c), :math:`\mathbf A_{\varphi_\psi}\boldsymbol\zeta
        + \boldsymbol\sigma + \mathbf A_\varphi\boldsymbol x` with the spin tensor (2b)."""
        sx, sy, ph, _, pp = self._values(s)
        return -pp * zy + sx - ph * y, pp * zx + sy + ph * x

    def characteristic_rhs(self, s, state):
        """Right-hand side of the system (16b)-(16c) for ``state = (x, y, zeta_x, zeta_y)``
        (arrays of shape ``(4,)`` or ``(4, n)``), at travelled distance ``s``."""
        x, y, zx, zy = state
        vx, vy = self.velocity(x, y, s)
        dzx, dzy = self.deflection_rate(zx, zy, x, y, s)
        return np.array([vx, vy, dzx, dzy], dtype=float)

    def backward_rhs(self, s, state):
        """Right-hand side of the trajectory (16b) integrated backward:
        :math:`d\\boldsymbol x/d\\tau = -\\bar{\\boldsymbol v}_t(\\boldsymbol x, s)` with
        ``s`` the travelled distance at the current point."""
        vx, vy = self.velocity(state[0], state[1], s)
        return -np.array([vx, vy], dtype=float)


# --------------------------------------------------------------------------
# fixed-step RK4
# --------------------------------------------------------------------------
def rk4_step(f, t, Y, h):
    """One step of the classic fourth-order Runge-Kutta method.

    Parameters
    ----------
    f : callable
        ``f(t, Y)`` with ``Y`` of shape ``(dim, n)`` and ``t`` a scalar or an
        array of shape ``(n,)``.
    t : float or ndarray
        Current value of the independent variable.
    Y : ndarray
        Current state, shape ``(dim, n)``.
    h : float or ndarray
        Step size(s), broadcast against ``n``.

    Returns
    -------
    ndarray
        The state after the step (local error :math:`O(h^5)`, global :math:`O(h^4)`).
    """
    k1 = f(t, Y)
    k2 = f(t + h / 2, Y + h / 2 * k1)
    k3 = f(t + h / 2, Y + h / 2 * k2)
    k4 = f(t + h, Y + h * k3)
    return Y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


# --------------------------------------------------------------------------
# result object
# --------------------------------------------------------------------------
@dataclasses.dataclass
class CharacteristicResult:
    """Solution at the query points and the characteristics that produced it.

    Attributes
    ----------
    ux, uy : ndarray
        Deflection components at the query points, m.
    x0, y0 : ndarray
        Start point of the characteristic: on the leading edge (BC) or in the
        patch at :math:`s = 0` (IC).
    elapsed : ndarray
        Length :math:`\\varsigma` of the characteristic from its start to the
        query point, m.
    from_leading_edge : ndarray of bool
        ``True`` where the characteristic enters through the leading edge
        (steady-state region :math:`\\mathscr P^-`, Eq. 30), ``False`` where it
        starts from the IC (transient region :math:`\\mathscr P^+`, Eq. 35).
    closure : ndarray
        Distance between the end of the forward-integrated trajectory and the
        query point (a diagnostic of the integration accuracy), m.
    """

    ux: np.ndarray
    uy: np.ndarray
    x0: np.ndarray
    y0: np.ndarray
    elapsed: np.ndarray
    from_leading_edge: np.ndarray
    closure: np.ndarray


# --------------------------------------------------------------------------
# the solver
# --------------------------------------------------------------------------
def _check_points(patch, x, y, s):
    require(bool(np.all(np.isfinite(x)) and np.all(np.isfinite(y))), "x, y finite")
    require(bool(np.all(s >= 0)) and not np.any(np.isnan(s)), "s >= 0 (travelled distance)", "11")
    ok = patch.inside(x, y, tol=1e-9)
    if not np.all(ok):
        i = int(np.flatnonzero(~ok)[0])
        raise InputError(f"point inside the {patch.name} patch", getattr(patch, "eq", None),
                         f"(x, y) = ({float(x.flat[i])!r}, {float(y.flat[i])!r})")


def _start_tol(patch, x, y, tol):
    """Exit threshold of a trajectory starting at (x, y): ``tol``, raised just above
    the start value of the exit function for a start point on the boundary that is
    outside by rounding, so that a crossing right at the start is still seen."""
    return np.maximum(tol, patch.exit_function(x, y) + 1e-15)


def _backtrace_adaptive(patch, model, x, y, s, method, rtol, atol, tol):
    """Backward trajectory of one point: returns (x0, y0, elapsed, exited)."""
    if s == 0.0:
        return x, y, 0.0, False
    horizon = s if math.isfinite(s) else patch.max_path

    def rhs(tau, X):
        return model.backward_rhs(s - tau, X)

    start_tol = _start_tol(patch, x, y, tol)
    event = patch.boundary_event(start_tol)
    # the maxima of each smooth constraint along the trajectory (non-terminal events): an exit
    # and re-entry within one step (a shallow dip out of the patch) is seen at its maximum,
    # which the exit event, evaluated at the ends of the steps only, would miss
    maxima = []
    for c, grad in (patch.constraints() if hasattr(patch, "constraints") else ()):
        def turning(tau, X, grad=grad):
            gx, gy = grad(X[0], X[1])
            v = rhs(tau, X)
            return gx * v[0] + gy * v[1]
        turning.terminal, turning.direction = False, -1.0
        maxima.append(turning)
    sol = solve_ivp(rhs, (0.0, horizon), [x, y], method=method, rtol=rtol, atol=atol,
                    events=[event, *maxima], dense_output=bool(maxima))
    if sol.status == -1:
        raise RuntimeError(f"backward integration failed at (x, y) = ({x}, {y}): {sol.message}")
    exit_tau = float(sol.t_events[0][0]) if sol.t_events[0].size else math.inf
    dips = [float(t_) for te, ye in zip(sol.t_events[1:], sol.y_events[1:]) for t_, X in zip(te, ye)
            if t_ < exit_tau and float(patch.exit_function(X[0], X[1])) > start_tol]
    if dips:  # left the patch before the first such maximum: locate the crossing before it
        t_max = min(dips)
        t_lo = float(sol.t[np.searchsorted(sol.t, t_max, side="right") - 1])
        f = lambda t_: float(patch.exit_function(*sol.sol(t_)[:2])) - start_tol  # noqa: E731
        if f(t_lo) > 0.0:  # the maximum is at the start of a step: search from the start
            t_lo = 0.0
        tau = brentq(f, t_lo, t_max, xtol=1e-16, rtol=4 * np.finfo(float).eps)
        X = sol.sol(tau)
        return float(X[0]), float(X[1]), tau, True
    if sol.t_events[0].size:
        tau = float(sol.t_events[0][0])
        X = sol.y_events[0][0]
        return float(X[0]), float(X[1]), tau, True
    if not math.isfinite(s):
        raise RuntimeError(f"the trajectory through (x, y) = ({x}, {y}) does not leave the patch "
                           f"within {horizon} m: no steady state")
    return float(sol.y[0, -1]), float(sol.y[1, -1]), horizon, False


def _forward_adaptive(model, x0, y0, s0, zeta0, length, method, rtol, atol):
    """Forward integration of (16b)-(16c) over ``length`` from s = s0."""
    if length == 0.0:
        return np.array([x0, y0, zeta0[0], zeta0[1]])

    def rhs(t, Y):
        return model.characteristic_rhs(s0 + t, Y)

    sol = solve_ivp(rhs, (0.0, length), [x0, y0, zeta0[0], zeta0[1]], method=method,
                    rtol=rtol, atol=atol)
    if sol.status != 0:
        raise RuntimeError(f"forward integration failed: {sol.message}")
    return sol.y[:, -1]


def _backtrace_rk4(patch, model, x, y, s, h, tol):
    """Vectorised fixed-step RK4 backward trajectories with exit detection."""
    n = x.size
    finite = np.isfinite(s)
    horizon = np.where(finite, s, patch.max_path)
    nsteps = np.where(horizon > 0, np.ceil(horizon / h - 1e-9), 0).astype(int)
    hh = np.where(nsteps > 0, horizon / np.maximum(nsteps, 1), 0.0)
    X = np.vstack([x, y]).astype(float)
    tau = np.zeros(n)
    exited = np.zeros(n, bool)
    active = nsteps > 0
    sref = np.where(finite, s, 0.0)  # steady state: constant inputs, s irrelevant
    tols = _start_tol(patch, x, y, tol) * np.ones(n)

    def f(t, Z, sr):
        return model.backward_rhs(sr - t, Z)

    k = 0
    while np.any(active):
        idx = np.flatnonzero(active)
        Xk, tk, hk, sr = X[:, idx], tau[idx], hh[idx], sref[idx]
        Xn = rk4_step(lambda t, Z: f(t, Z, sr), tk, Xk, hk)
        g = patch.exit_function(Xn[0], Xn[1]) - tols[idx]
        out = g > 0
        for j in np.flatnonzero(out):
            i = idx[j]
            Xi, ti, si, toli = Xk[:, j:j + 1], tk[j], sr[j], tols[i]

            def step(hp, Xi=Xi, ti=ti, si=si):
                return rk4_step(lambda t, Z: f(t, Z, si), ti, Xi, hp)

            def gfun(hp, toli=toli):
                Z = step(hp)
                return float(patch.exit_function(Z[0, 0], Z[1, 0])) - toli

            g0 = gfun(0.0)
            hstar = 0.0 if g0 >= 0 else brentq(gfun, 0.0, hk[j], xtol=1e-15 * max(hk[j], 1.0),
                                               rtol=4 * np.finfo(float).eps, maxiter=200)
            Z = step(hstar)
            X[:, i] = Z[:, 0]
            tau[i] = ti + hstar
            exited[i] = True
            active[i] = False
        keep = ~out
        X[:, idx[keep]] = Xn[:, keep]
        tau[idx[keep]] = tk[keep] + hk[keep]
        k += 1
        done = k >= nsteps
        active &= ~done
    if np.any(~finite & ~exited):
        i = int(np.flatnonzero(~finite & ~exited)[0])
        raise RuntimeError(f"the trajectory through (x, y) = ({x[i]}, {y[i]}) does not leave the "
                           f"patch: no steady state")
    tau = np.where(exited, tau, horizon)
    return X[0], X[1], tau, exited


def _forward_rk4(model, x0, y0, s0, zx0, zy0, length, h):
    """Vectorised fixed-step RK4 forward integration of (16b)-(16c)."""
    nsteps = np.where(length > 0, np.ceil(length / h - 1e-9), 0).astype(int)
    hh = np.where(nsteps > 0, length / np.maximum(nsteps, 1), 0.0)
    Y = np.vstack([x0, y0, zx0, zy0]).astype(float)
    t = np.zeros_like(length)
    for k in range(int(nsteps.max(initial=0))):
        idx = np.flatnonzero(nsteps > k)
        s0i = s0[idx]
        Y[:, idx] = rk4_step(lambda tt, Z: model.characteristic_rhs(s0i + tt, Z), t[idx], Y[:, idx], hh[idx])
        t[idx] += hh[idx]
    return Y


def solve(x, y, s, patch, model, ic=None, *, method="DOP853", rtol=1e-11, atol=1e-14,
          h=None, boundary_tol=None, full_output=False):
    r"""Bristle deflection :math:`\boldsymbol u_t(\boldsymbol x, s)` by integration along
    the characteristics (16), with the BC (10) and the IC (11).

    Parameters
    ----------
    x, y : array_like
        Query points in patch coordinates, m (broadcast together with ``s``).
        They must lie in the closed patch.
    s : array_like
        Travelled distance since the start of the manoeuvre (:math:`s = 0` is
        the IC), m; ``numpy.inf`` gives the steady state (27)/(42a) (constant
        inputs only).
    patch : patch object
        :class:`~brushsym.symbolic.patches.RectanglePatch`, :class:`~brushsym.symbolic.patches.EllipsePatch` or any object with
        ``inside(x, y, tol)``, ``exit_function(x, y)`` (continuous, negative
        inside, positive outside), ``boundary_event(tol)``, ``max_path`` and
        ``name``.
    model : TransportModel
        Slips and spins; :meth:`TransportModel.classic` for Sect. 4.1,
        :meth:`TransportModel.exact` for Sect. 3.
    ic : callable, optional
        ``ic(x, y) -> (ux0, uy0)``, vectorised, the initial deflection
        :math:`\boldsymbol u_{t0}` at patch coordinates (11), m.  ``None`` means
        :math:`\boldsymbol u_{t0} = \boldsymbol 0`.  It should vanish on the
        leading edge (as Eq. 11 requires) for a continuous solution; the solver
        does not require it.
    method : str
        ``"rk4"`` for the fixed-step scheme with step ``h``, otherwise a
        :func:`scipy.integrate.solve_ivp` method (default ``"DOP853"``).
    rtol, atol : float
        Tolerances of the adaptive integrator.
    h : float
        Step length of ``"rk4"``, m (the steps are shortened so that each
        integration ends exactly at its end point).
    boundary_tol : float, optional
        The trajectory has left the patch when ``patch.exit_function`` exceeds
        this value (protects points on a straight neutral edge, Eq. 9b);
        default ``patch.boundary_tol`` (:data:`BOUNDARY_TOL` for the rectangle,
        0 for the ellipse).
    full_output : bool
        Return a :class:`CharacteristicResult` instead of ``(ux, uy)``.

    Returns
    -------
    (ux, uy) : tuple of ndarray
        The deflection at the query points, m, with the broadcast shape of
        ``x, y, s``; or a :class:`CharacteristicResult` if ``full_output``.

    Notes
    -----
    The characteristic through :math:`(\boldsymbol x, s)` is first traced back
    along (16b), :math:`d\boldsymbol x/d\tau = -\bar{\boldsymbol v}_t(\boldsymbol x, s-\tau)`,
    until it leaves the patch (it entered through the leading edge, 9a: the
    point belongs to :math:`\mathscr P^-`, Eq. 30) or until :math:`\tau = s`
    (the point belongs to :math:`\mathscr P^+`, Eq. 35, and the characteristic
    starts at :math:`\boldsymbol x_0(\boldsymbol x, s)`, Eq. 32).  Then
    (16b)-(16c) are integrated forward from :math:`\boldsymbol\zeta = \boldsymbol 0`
    (10) or :math:`\boldsymbol\zeta = \boldsymbol u_{t0}(\boldsymbol x_0)` (11) to the
    query point.  This realises the global solution (36) without using (27),
    (33) or (42).
    """
    x, y, s = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float), np.asarray(s, float))
    shape = x.shape
    x, y, s = x.ravel().copy(), y.ravel().copy(), s.ravel().copy()
    _check_points(patch, x, y, s)
    if np.any(np.isinf(s)) and not model.constant:
        raise InputError("constant inputs for the steady state (s = inf)", "20")
    n = x.size
    if boundary_tol is None:
        boundary_tol = float(getattr(patch, "boundary_tol", BOUNDARY_TOL))

    if method == "rk4":
        require(h is not None and h > 0, "h > 0 (RK4 step length)", None, f"h = {h!r}")
        x0, y0, tau, exited = _backtrace_rk4(patch, model, x, y, s, float(h), boundary_tol)
    else:
        x0, y0, tau, exited = (np.empty(n), np.empty(n), np.empty(n), np.zeros(n, bool))
        for i in range(n):
            x0[i], y0[i], tau[i], exited[i] = _backtrace_adaptive(
                patch, model, x[i], y[i], s[i], method, rtol, atol, boundary_tol)

    # initial values of the deflection: BC (10) or IC (11)
    zx0, zy0 = np.zeros(n), np.zeros(n)
    from_ic = ~exited
    if ic is not None and np.any(from_ic):
        u0 = ic(x0[from_ic], y0[from_ic])
        zx0[from_ic] = np.broadcast_to(np.asarray(u0[0], float), (int(from_ic.sum()),))
        zy0[from_ic] = np.broadcast_to(np.asarray(u0[1], float), (int(from_ic.sum()),))
    s_start = np.where(np.isfinite(s), s - tau, 0.0)

    if method == "rk4":
        Y = _forward_rk4(model, x0, y0, s_start, zx0, zy0, tau, float(h))
    else:
        Y = np.empty((4, n))
        for i in range(n):
            Y[:, i] = _forward_adaptive(model, x0[i], y0[i], s_start[i], (zx0[i], zy0[i]), tau[i],
                                        method, rtol, atol)
    ux, uy = Y[2].reshape(shape), Y[3].reshape(shape)
    if not full_output:
        return ux, uy
    return CharacteristicResult(
        ux=ux, uy=uy, x0=x0.reshape(shape), y0=y0.reshape(shape), elapsed=tau.reshape(shape),
        from_leading_edge=exited.reshape(shape),
        closure=np.hypot(Y[0] - x, Y[1] - y).reshape(shape))


def steady_deflection(x, y, patch, model, **options):
    r"""Steady-state deflection :math:`\boldsymbol u_t^-(\boldsymbol x)` (27), (42a) under full
    adhesion: the characteristic of every point is traced back to the leading edge.  Same
    options as :func:`solve`; the inputs must be constant.  (Not the steady state with limited
    friction, :func:`brushsym.solvers.friction.steady_state`.)"""
    return solve(x, y, np.inf, patch, model, None, **options)


#: deprecated name of :func:`steady_deflection`
steady_state = steady_deflection


def classic_u(patch, x, y, s, sigma_x, sigma_y, phi, a, b, ic=None, **options):
    r"""Classic theory (Sect. 4.1, PDE 39) after a step in the slips at :math:`s = 0`,
    from the IC ``ic`` (11), by integration along the characteristics.

    The argument order follows the generated evaluators
    ``brushsym.numeric.brushsym_numeric.classic_u_<patch>``, with the patch
    name first.

    Parameters
    ----------
    patch : {"rectangle", "ellipse"} or patch object
    x, y, s : array_like
        Points (m) and travelled distance (m).
    sigma_x, sigma_y, phi : float or callable
        Slips (-) and spin (1/m).
    a, b : float
        Semiaxes of the patch, m (ignored if ``patch`` is an object).
    ic : callable, optional
        ``ic(x, y) -> (ux0, uy0)``, the initial deflection in patch coordinates.
    **options
        Passed to :func:`solve`.

    Returns
    -------
    (ux, uy) : tuple of ndarray
        Deflection, m.
    """
    return solve(x, y, s, make_patch(patch, a, b), TransportModel.classic(sigma_x, sigma_y, phi),
                 ic, **options)


def classic_u_steady(patch, x, y, sigma_x, sigma_y, phi, a, b, **options):
    r"""Steady-state deflection of the classic theory (42a), numerically; see
    :func:`classic_u`."""
    return steady_deflection(x, y, make_patch(patch, a, b),
                             TransportModel.classic(sigma_x, sigma_y, phi), **options)
