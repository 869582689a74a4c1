r"""Transient brush tyre with limited friction and inputs varying with the travelled distance.

The general problem of Sect. 2: the PDE (15) with the velocity field (2a) (exact theory) or
the PDE (39) (classic theory), the friction law (4)-(5) with the anisotropic stiffness (8), on
the rectangle (55) or the ellipse (65), from an admissible initial state (IC (11)) with
:math:`\boldsymbol u_t = \boldsymbol 0` on the leading edge (BC (10)).  The inputs
:math:`\sigma_x, \sigma_y, \varphi, \chi_\gamma` and the load :math:`F_z` with the contact
semilength :math:`a` may change from step to step (the varying patch of the errata).

.. rubric:: Grid

A fixed grid in *normalised* coordinates: ``m`` rows :math:`y = \eta_j` (the Gauss-Legendre
nodes of :func:`brushsym.solvers.friction.characteristics` for the classic theory: on the
ellipse :math:`\eta = b\sin(\pi t/2)`), and on each row ``n + 1`` equally spaced columns
:math:`x_{ij} = x_\mathscr{L}(\eta_j)\,(1 - 2i/n)`, ``i = 0`` on the leading edge.  When
:math:`a` changes, every node moves with it (:math:`x \propto a`), the rows stay.  Quadrature:
Simpson's rule along the rows times the Gauss weights across them, the quadrature of the
classic grid of :mod:`brushsym.solvers.friction` (so a converged transient run and the steady
state there share their quadrature error).

.. rubric:: One step (semi-Lagrangian, then projection)

Over a step :math:`s \to s + \Delta s` the inputs are constant (the values given for the step;
:func:`simulate` passes the mean of the two ends) and :math:`a` moves linearly from its old to
its new value.  For every node :math:`\boldsymbol x` of the new grid:

1. *Foot.*  The trajectory (16b) through :math:`\boldsymbol x` is traced back over
   :math:`\Delta s` in closed form: classic, :math:`\boldsymbol x_f = \boldsymbol x + \Delta s\,\hat{\boldsymbol e}_x`;
   exact, a rotation by :math:`\varphi_\gamma\Delta s` about the cambering centre
   :math:`(0, 1/\varphi_\gamma)`, :math:`\boldsymbol x_f = \boldsymbol c + \mathbf R(\varphi_\gamma\Delta s)(\boldsymbol x - \boldsymbol c)`.
2. *Deflection at the foot.*  If the foot is in the old patch, the old field is interpolated
   there (cubic Lagrange along the rows in the normalised column coordinate and across the
   rows) and the bristle has been in contact for the whole step, :math:`T = \Delta s`; if not,
   the bristle entered during the step through the (moving) leading edge: the entry is found by
   bisection on the gauge of the patch along the back-traced path, :math:`T` is the time since
   then and the start value is 0 (BC).
3. *Adhesion increment* (the characteristic ODE (16c) with constant inputs), integrated with
   the exact propagator of the turning coupling :math:`\mathbf A_{\varphi_\psi} = \chi_\psi\varphi\mathbf J`
   and Simpson's rule for the forcing (:math:`\beta` the back-traced time):

   .. math::
       \boldsymbol v = \mathbf R(\varphi_\psi T)\,\boldsymbol u_f + \int_0^T \mathbf R(\varphi_\psi\beta)
       \big(\boldsymbol\sigma + \varphi\mathbf J\boldsymbol x(\beta)\big)\,d\beta .

   In the classic theory :math:`\boldsymbol x(\beta)` is linear and :math:`\varphi_\psi = 0`: the
   rule is exact, and on the rectangle with :math:`\Delta s = 2a/n` the foot is a node, so full
   adhesion is exact to rounding.
4. *Friction* (4)-(5), Moreau's catching-up projection (as :mod:`brushsym.solvers.sliding`):
   isotropic :math:`\mathbf K_t = k\mathbf I`, the radial return onto the disc
   :math:`k\|\boldsymbol u\| \le \mu q_z`; anisotropic, the return map of
   :func:`brushsym.solvers.friction._slide_aniso` (:math:`\boldsymbol v - \boldsymbol u` parallel
   to the stress :math:`\mathbf K_t\boldsymbol u` on the bound, :math:`\|\mathbf K_t\boldsymbol u\| = \mu q_z`).
   A node is *sliding* when the projection was active.  ``mu = inf``: no projection.

Forces :math:`F_x, F_y = \sum w\,\mathbf K_t\boldsymbol u`, :math:`M_z = \sum w\,(x q_y - y q_x)`;
sliding fraction :math:`\sum_{\text{sliding}} w / \sum w`.

The pressure is built once (:func:`brushsym.solvers.friction.make_pressure`) for the model's
``a``, ``Fz`` and scaled at the fixed normalised nodes,
:math:`q_z = q_{z0}(\boldsymbol x_0)\,(F_z/F_{z0})(a_0/a)`: exact for the built-in pressures
(self-similar in :math:`x/a`), the definition for a callable when :math:`a` varies.

.. rubric:: Self-checks

At construction: the grid's area against the patch's and its load against :math:`F_z` (to
:data:`~brushsym.solvers.friction.AREA_TOL`, :data:`~brushsym.solvers.friction.LOAD_TOL`).
After every step: finite deflections and the friction bound
:math:`\|\mathbf K_t\boldsymbol u\| \le \mu q_z` at every node.  A failure raises
:class:`~brushsym.errors.InputError` naming the check.

The core of a step is :func:`step_arrays`, a pure function of arrays (the specification of
the C port ``brushsym_transient_step``).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Callable, Optional

import numpy as np

from ..errors import InputError, require
from ..symbolic.patches import EQ, area, gauge, half_length
from ..symbolic.pressure import PatchPressure
from . import friction as _fr

__all__ = [
    "TransientModel",
    "TransientState",
    "TransientResult",
    "step",
    "step_arrays",
    "simulate",
    "forces",
    "INPUTS",
    "DEFAULT_GRID",
    "MAX_STEPS_RUN",
]

#: input names of a step, in order (``Fz`` and ``a`` optional)
INPUTS = ("sigma_x", "sigma_y", "phi", "chi_gamma")
#: default grid (columns n, rows m)
DEFAULT_GRID = (64, 16)
#: largest number of steps of one :func:`simulate` call
MAX_STEPS_RUN = 10_000_000
#: bisection iterations locating the entry of a bristle through the leading edge during a step
ENTRY_ITER = 50


# ---------------------------------------------------------------------------
# the core step on arrays (specification of the C port)
# ---------------------------------------------------------------------------
def _rot(c, s, x, y):
    """Rotation of (x, y) by the angle with cosine c and sine s."""
    return c * x - s * y, s * x + c * y


def _backtrace(x, y, beta, pg):
    r"""Position at back-traced time ``beta`` of the trajectory (16b) through (x, y): classic
    (``pg == 0``) ``(x + beta, y)``; exact, rotation by ``pg beta`` about ``(0, 1/pg)``."""
    if pg == 0.0:
        return x + beta, y
    ang = pg * beta
    c, s = np.cos(ang), np.sin(ang)
    # x_c + R (x - x_c), x_c = (0, 1/pg); written without 1/pg (regular as pg -> 0):
    # x' = c x - s (y - 1/pg) = c x - s y + s/pg ; y' = 1/pg + s x + c (y - 1/pg) = s x + c y + (1 - c)/pg
    sp = beta * np.sinc(ang / np.pi)  # sin(ang)/pg
    cp = beta * np.sin(0.5 * ang) * np.sinc(0.5 * ang / np.pi)  # (1 - cos ang)/pg
    return c * x - s * y + sp, s * x + c * y + cp


def _forcing(x, y, sx, sy, ph):
    """sigma + phi J x, J = [[0, -1], [1, 0]] (the forcing of (16c) with the spin tensor (2b))."""
    return sx - ph * y, sy + ph * x


def _increment(x, y, T, sx, sy, ph, pg, pp):
    r"""Integral over the last ``T`` of the adhesion rate at the node (x, y), with the propagator
    of the coupling: :math:`\int_0^T \mathbf R(\varphi_\psi\beta)(\boldsymbol\sigma + \varphi\mathbf J\boldsymbol x(\beta))d\beta`
    by Simpson's rule (exact in the classic theory)."""
    g0x, g0y = _forcing(x, y, sx, sy, ph)
    xm, ym = _backtrace(x, y, 0.5 * T, pg)
    g1x, g1y = _forcing(xm, ym, sx, sy, ph)
    xe, ye = _backtrace(x, y, T, pg)
    g2x, g2y = _forcing(xe, ye, sx, sy, ph)
    if pp != 0.0:
        c1, s1 = np.cos(0.5 * pp * T), np.sin(0.5 * pp * T)
        c2, s2 = np.cos(pp * T), np.sin(pp * T)
        g1x, g1y = _rot(c1, s1, g1x, g1y)
        g2x, g2y = _rot(c2, s2, g2x, g2y)
    return T / 6.0 * (g0x + 4.0 * g1x + g2x), T / 6.0 * (g0y + 4.0 * g1y + g2y)


def _interp(ux, uy, col, erow, rows):
    """Old field at fractional column ``col`` (0 = leading edge, n = trailing edge) and normalised
    row coordinate ``erow``: cubic Lagrange along the rows, linear across them (extrapolated
    linearly beyond the outer rows)."""
    m, n1 = ux.shape
    n = n1 - 1
    i0 = np.clip(np.floor(col).astype(int), 1, n - 2)
    f = col - i0
    # cubic Lagrange weights on the nodes i0-1, i0, i0+1, i0+2
    wl = (-f * (f - 1.0) * (f - 2.0) / 6.0, (f + 1.0) * (f - 1.0) * (f - 2.0) / 2.0,
          -(f + 1.0) * f * (f - 2.0) / 2.0, (f + 1.0) * f * (f - 1.0) / 6.0)
    if m == 1:
        js = [np.zeros_like(i0)]
        wr = [np.ones_like(col)]
    elif m < 4:
        j0 = np.clip(np.searchsorted(rows, erow) - 1, 0, m - 2)
        r = (erow - rows[j0]) / (rows[j0 + 1] - rows[j0])
        js, wr = [j0, j0 + 1], [1.0 - r, r]
    else:
        # cubic Lagrange across the rows too (non-uniform rows), on the 4 rows around erow
        j0 = np.clip(np.searchsorted(rows, erow) - 2, 0, m - 4)
        js = [j0 + k for k in range(4)]
        wr = []
        for k in range(4):
            wk = np.ones_like(col)
            for l in range(4):
                if l != k:
                    wk = wk * (erow - rows[js[l]]) / (rows[js[k]] - rows[js[l]])
            wr.append(wk)
    outx = np.zeros_like(col)
    outy = np.zeros_like(col)
    for k, wk in enumerate(wl):
        ii = i0 - 1 + k
        for jj, wj in zip(js, wr):
            ww = wk * wj
            outx = outx + ww * ux[jj, ii]
            outy = outy + ww * uy[jj, ii]
    return outx, outy


def _entry_time(x, y, ds, pg, patch, a_new, a_old, b):
    """Back-traced time since the bristle at (x, y) entered the patch, for bristles whose foot is
    outside the old patch (bisection on the gauge along the path; the semilength moves linearly
    from ``a_old`` at ``beta = ds`` to ``a_new`` at ``beta = 0``)."""
    lo = np.zeros_like(x)
    hi = np.full_like(x, ds)
    for _ in range(ENTRY_ITER):
        mid = 0.5 * (lo + hi)
        xb, yb = _backtrace(x, y, mid, pg)
        am = a_new + (a_old - a_new) * (mid / ds)
        inside = gauge(patch, xb, yb, am, b) <= 1.0
        lo = np.where(inside, mid, lo)
        hi = np.where(inside, hi, mid)
    return 0.5 * (lo + hi)


def step_arrays(ux, uy, *, x, y, rows, xl_old, a_old, a_new, b, patch, ds, sx, sy, ph, pg, pp,
                bound, K):
    r"""One step on arrays: returns ``(ux, uy, sliding)`` on the new grid.

    ``ux, uy``: the old deflections, shape ``(m, n + 1)`` on the old grid; ``x, y``: the nodes of
    the new grid (m); ``rows``: the normalised row coordinates :math:`\eta_j/b` (increasing);
    ``xl_old``: the function ``y -> x_L(y)`` of the old patch; ``bound``: :math:`\mu q_z` at the
    new nodes (``inf`` for full adhesion); ``K``: the 2x2 stiffness; ``pg, pp`` the camber and
    turn spins of the velocity field and of the coupling (0 in the classic theory)."""
    m, n1 = x.shape
    n = n1 - 1
    xf, yf = _backtrace(x, y, ds, pg)
    inside = gauge(patch, xf, yf, a_old, b) <= 1.0 + 1e-13
    xlf = xl_old(yf)
    with np.errstate(divide="ignore", invalid="ignore"):
        tf = np.where(xlf > 0, xf / np.where(xlf > 0, xlf, 1.0), 1.0)
    col = np.clip((1.0 - tf) * 0.5 * n, 0.0, float(n))
    ufx, ufy = _interp(ux, uy, col, np.clip(yf / b, -1.0, 1.0), rows)
    T = np.full_like(x, ds)
    out = ~inside
    if np.any(out):
        T[out] = _entry_time(x[out], y[out], ds, pg, patch, a_new, a_old, b)
        ufx = np.where(out, 0.0, ufx)
        ufy = np.where(out, 0.0, ufy)
    if pp != 0.0:
        c, s = np.cos(pp * T), np.sin(pp * T)
        ufx, ufy = _rot(c, s, ufx, ufy)
    dx, dy = _increment(x, y, T, sx, sy, ph, pg, pp)
    vx, vy = ufx + dx, ufy + dy
    return _project(vx, vy, bound, K)


def _project(vx, vy, bound, K):
    """Catching-up projection onto the friction bound ``|K u| <= bound`` (4a)."""
    iso = K[0, 1] == 0.0 and K[0, 0] == K[1, 1]
    if iso:
        k = K[0, 0]
        nv = np.hypot(vx, vy)
        over = k * nv > bound
        if np.any(over):
            rho = bound / k
            fac = np.where(over, rho / np.where(nv > 0, nv, 1.0), 1.0)
            vx, vy = vx * fac, vy * fac
        return vx, vy, over
    over = np.hypot(K[0, 0] * vx + K[0, 1] * vy, K[1, 0] * vx + K[1, 1] * vy) > bound
    if np.any(over):
        Kinv = np.linalg.inv(K)
        mq = bound[over]
        shx, shy = np.zeros_like(mq), np.zeros_like(mq)
        pos = mq > 0
        if np.any(pos):
            one = np.ones(int(pos.sum()))
            shx[pos], shy[pos] = _fr._slide_aniso((vx[over][pos], vy[over][pos]), mq[pos], Kinv, 0.0 * one, one)
        vx, vy = vx.copy(), vy.copy()
        vx[over] = mq * (Kinv[0, 0] * shx + Kinv[0, 1] * shy)
        vy[over] = mq * (Kinv[1, 0] * shx + Kinv[1, 1] * shy)
    return vx, vy, over


# ---------------------------------------------------------------------------
# model, state, result
# ---------------------------------------------------------------------------
def _real(name, v, eq=None, **kw):
    return _fr._real(name, v, eq, **kw)


class TransientModel:
    r"""The transient brush model: theory, patch, pressure, friction, stiffness, size, grid.

    Parameters
    ----------
    theory : {"classic", "exact"}
    patch : {"rectangle", "ellipse"}
    mu : float
        Friction coefficient > 0; ``numpy.inf`` for full adhesion (no bound).
    k : float or (2, 2) array
        Stiffness per unit area (8), N/m^3, symmetric positive definite.
    a, b : float
        Reference semilength and semiwidth (m); ``a`` may vary from step to step.
    Fz : float
        Reference vertical load (N); may vary from step to step.
    pressure : str or callable
        As :func:`brushsym.solvers.friction.make_pressure`.
    grid : (int, int)
        Columns ``n`` (even, >= 4) along each row and rows ``m`` (>= 1).
    """

    def __init__(self, theory="classic", patch="rectangle", *, mu, k, a, b, Fz, pressure="parabolic",
                 grid=DEFAULT_GRID):
        _fr._choice("theory", theory, ("classic", "exact"), "theory is 'classic' (Sect. 4) or 'exact' (Sect. 3)")
        _fr._choice("patch", patch, EQ, "patch is 'rectangle' (55) or 'ellipse' (65)")
        mu = _real("mu", mu, "4b", allow_inf=True, what="friction coefficient")
        require(mu > 0, "mu > 0 (friction coefficient)", "4b", f"mu = {mu!r}")
        self.K = _fr._stiffness(k)
        self.a = _real("a", a, EQ[patch], positive=True, lo=_fr.SIZE_RANGE[0], hi=_fr.SIZE_RANGE[1],
                       what="semilength, m")
        self.b = _real("b", b, EQ[patch], positive=True, lo=_fr.SIZE_RANGE[0], hi=_fr.SIZE_RANGE[1],
                       what="semiwidth, m")
        self.Fz = _real("Fz", Fz, None, positive=True, what="vertical load, N")
        require(isinstance(grid, (tuple, list)) and len(grid) == 2, "grid a pair (n columns, m rows)", None,
                f"grid = {_fr._short(grid)}")
        self.n = _fr._count("n", grid[0], 4, _fr.MAX_STEPS, "columns", even=True)
        self.m = _fr._count("m", grid[1], 1 if theory == "classic" else 3, _fr.MAX_LINES, "rows")
        require(self.n * self.m <= _fr.MAX_NODES, f"grid nodes n x m <= {_fr.MAX_NODES:g}", None,
                f"{self.n} x {self.m}")
        self.theory, self.patch, self.mu = theory, patch, mu
        self.pressure = pressure if isinstance(pressure, PatchPressure) else _fr.make_pressure(
            pressure, patch, self.a, self.b, self.Fz)
        if self.m == 1:  # a single row y = 0 of unit width (line forces, N/m)
            x0, y0, w0, _ = self._one_row()
        elif theory == "classic":
            x0, y0, w0, _ = _fr._lines(patch, self.a, self.b, self.n, self.m)
        else:
            x0, y0, w0 = _lobatto_rows(patch, self.a, self.b, self.n, self.m)
        self.x0, self.y0, self.w0 = x0, y0, w0
        self.rows = y0[:, 0] / self.b
        with np.errstate(all="ignore"):
            q0 = np.asarray(self.pressure(x0, y0), float)
        require(q0.shape == x0.shape and np.all(np.isfinite(q0)) and np.all(q0 >= 0),
                "pressure q_z >= 0 and finite at the nodes", None)
        self.q0 = q0
        self._check_grid()

    def _one_row(self):
        n = self.n
        xl = float(half_length(self.patch, self.a, self.b, np.array([0.0]))[0])
        h = 2.0 * xl / n
        x = (xl - h * np.arange(n + 1))[None, :]
        y = np.zeros_like(x)
        w = h * _fr._trapezoid(n)[None, :]
        return x, y, w, np.array([h])

    @property
    def line(self):
        """``True`` for a single row (the line y = 0, forces per unit width)."""
        return self.m == 1

    def _check_grid(self):
        A = 2.0 * self.a if self.line else area(self.patch, self.a, self.b)
        rel = abs(float(self.w0.sum()) - A) / A
        require(rel <= _fr.AREA_TOL, f"self-check 'grid area': the grid's quadrature area equals the patch's to "
                f"{_fr.AREA_TOL:g} (relative)", EQ[self.patch], f"relative difference {rel:.3g}; more rows m may help")
        if self.line:
            t, w = np.polynomial.legendre.leggauss(200)
            target = float(np.sum(w * self.a * np.asarray(self.pressure(self.a * t, 0 * t), float)))
        else:
            target = self.Fz
        load = float(np.sum(self.w0 * self.q0))
        rel = abs(load - target) / target
        require(rel <= _fr.LOAD_TOL, f"self-check 'load': the grid's quadrature load sum w q_z equals Fz to "
                f"{_fr.LOAD_TOL:g} (relative)", None, f"sum w q_z = {load!r}, Fz = {target!r}; more columns n or "
                "rows m may help")

    # geometry at semilength a, load Fz
    def nodes(self, a):
        r = a / self.a
        return self.x0 * r, self.y0

    def weights(self, a):
        return self.w0 * (a / self.a)

    def bound(self, a, Fz):
        """:math:`\\mu q_z` at the nodes for semilength ``a`` and load ``Fz`` (``inf`` for mu = inf)."""
        if math.isinf(self.mu):
            return np.full(self.x0.shape, np.inf)
        return self.mu * self.q0 * (Fz / self.Fz) * (self.a / a)

    def qz(self, a, Fz):
        return self.q0 * (Fz / self.Fz) * (self.a / a)

    def state(self, ux=None, uy=None, s=0.0):
        """An initial state: deflections (m) on the grid (zero by default), checked admissible
        (IC (11): finite and :math:`\\|\\mathbf K_t\\boldsymbol u\\| \\le \\mu q_z`)."""
        shape = self.x0.shape
        out = []
        for name, u in (("ux", ux), ("uy", uy)):
            if u is None:
                out.append(np.zeros(shape))
                continue
            if callable(u):
                with np.errstate(all="ignore"):
                    u = u(self.x0, self.y0)
            require(_fr._kind_real(u), f"initial {name} real numbers", "11", f"{name} = {_fr._short(u)}")
            u = np.asarray(u, float)
            require(u.shape == shape, f"initial {name} of the grid's shape (m, n + 1)", "11",
                    f"shape {u.shape}, grid {shape}")
            require(np.all(np.isfinite(u)), f"initial {name} finite", "11")
            out.append(u.copy())
        s = _real("s", s, "11", what="travelled distance, m")
        st = TransientState(out[0], out[1], np.zeros(shape, bool), s, self.a, self.Fz, None)
        _check_bound(self, st.ux, st.uy, self.bound(self.a, self.Fz), "initial state (IC (11))", "11")
        return st


def _lobatto(m):
    """Gauss-Lobatto-Legendre nodes (increasing, with the ends -1, 1) and weights on [-1, 1]."""
    L = np.polynomial.legendre.Legendre.basis(m - 1)
    inner = np.sort(np.real(L.deriv().roots())) if m > 2 else np.zeros(0)
    t = np.concatenate([[-1.0], inner, [1.0]])
    w = 2.0 / (m * (m - 1) * L(t) ** 2)
    return t, w


def _lobatto_rows(patch, a, b, n, m):
    """Rows of the exact theory: Gauss-Lobatto across the patch (the sides y = +-b are rows, so
    the feet of the characteristics that cross rows are always between two rows), Simpson along."""
    t, wt = _lobatto(m)
    if patch == "rectangle":
        eta, weta = b * t, b * wt
    else:
        th = 0.5 * np.pi * t
        eta, weta = b * np.sin(th), b * np.cos(th) * 0.5 * np.pi * wt
        eta[0], eta[-1], weta[0], weta[-1] = -b, b, 0.0, 0.0
    xl = half_length(patch, a, b, eta)
    h = 2.0 * xl / n
    j = np.arange(n + 1)
    x = xl[:, None] - h[:, None] * j[None, :]
    y = np.broadcast_to(eta[:, None], x.shape).copy()
    w = weta[:, None] * h[:, None] * _fr._trapezoid(n)[None, :]
    return x, y, w


def _check_bound(model, ux, uy, bound, what, eq="4a"):
    require(np.all(np.isfinite(ux)) and np.all(np.isfinite(uy)),
            f"self-check 'finite': deflections of the {what} finite", "7")
    if math.isinf(model.mu):
        return
    K = model.K
    t = np.hypot(K[0, 0] * ux + K[0, 1] * uy, K[1, 0] * ux + K[1, 1] * uy)
    big = float(np.max(bound))
    excess = t - bound * (1 + _fr.BOUND_TOL) - _fr.BOUND_TOL * big
    worst = float(np.max(excess))
    require(worst <= 0, f"self-check 'friction bound': |K_t u_t| <= mu q_z at every node of the {what}", eq,
            f"exceeded by {worst:.3g} Pa (largest mu q_z {big:.3g} Pa)")


@dataclasses.dataclass
class TransientState:
    """Deflection field on the grid (m, shape ``(m, n + 1)``), the sliding map, the travelled
    distance ``s``, the current semilength ``a`` and load ``Fz``, the inputs of the last step."""

    ux: np.ndarray
    uy: np.ndarray
    sliding: np.ndarray
    s: float
    a: float
    Fz: float
    inputs: Optional[dict]

    def copy(self):
        return TransientState(self.ux.copy(), self.uy.copy(), self.sliding.copy(), self.s, self.a, self.Fz,
                              None if self.inputs is None else dict(self.inputs))

    def to_dict(self):
        """Plain JSON-able dictionary (lists of floats) for a restart."""
        return {"ux": self.ux.tolist(), "uy": self.uy.tolist(), "sliding": self.sliding.tolist(),
                "s": float(self.s), "a": float(self.a), "Fz": float(self.Fz),
                "inputs": None if self.inputs is None else {k: float(v) for k, v in self.inputs.items()}}

    @classmethod
    def from_dict(cls, d, model=None):
        """The state of :meth:`to_dict` (numbers only, checked; with ``model``: checked admissible
        on its grid)."""
        require(isinstance(d, dict) and all(k in d for k in ("ux", "uy", "s", "a", "Fz")),
                "state dictionary with keys ux, uy, s, a, Fz", "11", f"got {_fr._short(d)}")
        arr = {}
        for k in ("ux", "uy"):
            require(_fr._kind_real(d[k]), f"state {k} real numbers", "11")
            arr[k] = np.asarray(d[k], float)
            require(arr[k].ndim == 2 and np.all(np.isfinite(arr[k])), f"state {k} a finite 2-d array", "11")
        require(arr["ux"].shape == arr["uy"].shape, "state ux, uy of one shape", "11")
        sl = np.asarray(d.get("sliding", np.zeros(arr["ux"].shape, bool)), bool)
        s = _real("s", d["s"], "11")
        a = _real("a", d["a"], None, positive=True)
        Fz = _real("Fz", d["Fz"], None, positive=True)
        inp = d.get("inputs")
        if inp is not None:
            require(isinstance(inp, dict), "state inputs a dictionary", None)
            inp = {str(k): _real(str(k), v) for k, v in inp.items()}
        st = cls(arr["ux"], arr["uy"], sl, s, a, Fz, inp)
        if model is not None:
            require(st.ux.shape == model.x0.shape, "state of the model's grid shape (m, n + 1)", "11",
                    f"shape {st.ux.shape}, grid {model.x0.shape}")
            _check_bound(model, st.ux, st.uy, model.bound(a, Fz), "restored state", "11")
        return st


def forces(model, state):
    """``(Fx, Fy, Mz, sliding_fraction)`` of a state (N, N, N m, -)."""
    K = model.K
    x, y = model.nodes(state.a)
    w = model.weights(state.a)
    qx = K[0, 0] * state.ux + K[0, 1] * state.uy
    qy = K[1, 0] * state.ux + K[1, 1] * state.uy
    Fx = float(np.sum(w * qx))
    Fy = float(np.sum(w * qy))
    Mz = float(np.sum(w * (x * qy - y * qx)))
    sf = float(np.sum(w * state.sliding) / np.sum(w))
    return Fx, Fy, Mz, sf


def _step_inputs(model, inputs, state):
    require(isinstance(inputs, dict), "inputs a dictionary with sigma_x, sigma_y, phi, chi_gamma (Fz, a optional)",
            None, f"inputs = {_fr._short(inputs)}")
    unknown = set(inputs) - set(INPUTS) - {"Fz", "a"}
    require(not unknown, "inputs named sigma_x, sigma_y, phi, chi_gamma, Fz, a", None, f"unknown {sorted(unknown)}")
    out = {}
    for k in INPUTS:
        require(k in inputs or k == "chi_gamma", f"input {k} given", "1", "")
        out[k] = _real(k, inputs.get(k, 1.0), "1")
    out["Fz"] = _real("Fz", inputs.get("Fz", state.Fz), None, positive=True, what="vertical load, N")
    out["a"] = _real("a", inputs.get("a", state.a), EQ[model.patch], positive=True,
                     lo=_fr.SIZE_RANGE[0], hi=_fr.SIZE_RANGE[1], what="semilength, m")
    if model.theory == "exact":
        pg = out["chi_gamma"] * out["phi"]
        require(model.b * abs(pg) < 1, "b |chi_gamma phi| < 1: the cambering centre outside the patch", "54a/54b",
                f"b |phi_gamma| = {model.b * abs(pg)!r}")
    return out


def step(model, state, ds, inputs):
    """Advance ``state`` by ``ds`` (m) with the inputs (a dict: sigma_x, sigma_y, phi, chi_gamma,
    optionally Fz and a, constant over the step; a moves linearly to its new value).  Returns the
    new :class:`TransientState`; the old one is unchanged."""
    require(isinstance(state, TransientState) and state.ux.shape == model.x0.shape,
            "state a TransientState of the model's grid", "11")
    ds = _real("ds", ds, None, positive=True, what="step of travelled distance, m")
    inp = _step_inputs(model, inputs, state)
    return _step(model, state, ds, inp)


def _step(model, state, ds, inp):
    a_new, Fz_new = inp["a"], inp["Fz"]
    a_old = state.a
    x, y = model.nodes(a_new)
    if model.theory == "exact":
        pg = inp["chi_gamma"] * inp["phi"]
        pp = inp["phi"] - pg
    else:
        pg = pp = 0.0
    bound = model.bound(a_new, Fz_new)
    patch, b = model.patch, model.b

    def xl_old(yy):
        return half_length(patch, a_old, b, yy) if not model.line else np.full_like(yy, a_old)

    pch = "rectangle" if model.line else patch
    with np.errstate(all="ignore"):
        ux, uy, sl = step_arrays(state.ux, state.uy, x=x, y=y, rows=model.rows, xl_old=xl_old, a_old=a_old,
                                 a_new=a_new, b=b if not model.line else math.inf, patch=pch, ds=ds,
                                 sx=inp["sigma_x"], sy=inp["sigma_y"], ph=inp["phi"], pg=pg, pp=pp,
                                 bound=bound, K=model.K)
    _check_bound(model, ux, uy, bound, "step")
    return TransientState(ux, uy, sl, state.s + ds, a_new, Fz_new, inp)
