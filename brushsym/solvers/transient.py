r"""Transient brush tyre with limited friction and inputs varying with the travelled distance.

The general problem of Sect. 2: the PDE (15) with the velocity field (2a) (exact theory) or
the PDE (39) (classic theory), the friction law (4)-(5) with the anisotropic stiffness (8), on
the rectangle (55) or the ellipse (65), from an admissible initial state (IC (11)) with
:math:`\boldsymbol u_t = \boldsymbol 0` on the leading edge (BC (10)).  The inputs
:math:`\sigma_x, \sigma_y, \varphi, \chi_\gamma` and the load :math:`F_z` with the contact
semilength :math:`a` may change from step to step (the varying patch of the errata).

.. rubric:: Grid

A fixed grid in *normalised* coordinates: ``m`` rows :math:`y = \eta_j` and on each row
``n + 1`` equally spaced columns
:math:`x_{ij} = x_\mathscr{L}(\eta_j)\,(1 - 2i/n)`, ``i = 0`` on the leading edge.  When
:math:`a` changes, every node moves with it (:math:`x \propto a`), the rows stay.  Quadrature:
Simpson's rule along the rows times the weights of the rows.  The rows are, in the classic
theory, the Gauss-Legendre nodes of :func:`brushsym.solvers.friction.characteristics` (on the
ellipse :math:`\eta = b\sin(\pi t/2)`): the quadrature of its classic grid; in the exact theory,
whose characteristics cross the rows, Gauss-Lobatto nodes (the same maps), so that the sides
:math:`y = \pm b` are rows and every foot lies between two rows.  ``m = 1`` (classic theory only):
the single row :math:`y = 0` with unit width, forces per unit width (the thin tyre of Sect. 4.2).

In the exact theory the rows may follow the arcs (26a) of one camber spin (``grid_spin`` of
:class:`TransientModel`, :func:`_lobatto_rows`, :func:`_rectangle_arc_rows`): row ``j`` is the arc
through the foot :math:`(0, \eta_j)` about :math:`(0, 1/\varphi_{\gamma g})`, its nodes equally spaced
in the travel along it, so that a step at that camber spin (on the patch of the model's semilength)
keeps every foot on its row; other steps locate the feet on the arcs (:func:`_foot_value`).  On the
rectangle, whose arcs change edges at the corners, the rows come in the four families of
:class:`ArcRows` (the split arcs' two pieces, the whole arcs, the arcs through the side), and a
foot is read among the rows of its own family.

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
   the bristle entered during the step through the (moving) leading edge: the entry is found in
   closed form on a straight path (classic theory) and by Newton steps safeguarded by bisection
   on the edge of the patch along the back-traced circle (exact theory), :math:`T` is the time since then and the start
   value is 0 (BC).  In the classic theory the feet stay on their rows (no interpolation across
   the rows).
3. *Integration along the characteristic* (the ODE (16c) with constant inputs).  Where the
   foot over this step *and* the foot over the step before are in the patch (the bristle was in
   contact at both earlier times), the second-order backward differentiation formula of the
   steady march of :mod:`brushsym.solvers.friction`, with variable-step coefficients
   (:math:`\omega = \Delta s/\Delta s_{-1}`; :math:`\boldsymbol x_1` the foot over this step,
   :math:`\boldsymbol x_2` the foot of :math:`\boldsymbol x_1` over the step before, traced with that
   step's camber spin, :math:`\boldsymbol u_{-1}` the field at the start of the step before):

   .. math::
       \boldsymbol T = \tfrac{(1+\omega)^2}{1+2\omega}\boldsymbol u(\boldsymbol x_1)
       - \tfrac{\omega^2}{1+2\omega}\boldsymbol u_{-1}(\boldsymbol x_2) + c\,\boldsymbol g(\boldsymbol x),
       \quad c = \tfrac{1+\omega}{1+2\omega}\Delta s, \quad
       (\mathbf I - c\varphi_\psi\mathbf J)\,\boldsymbol v = \boldsymbol T,

   :math:`\boldsymbol g = \boldsymbol\sigma + \varphi\mathbf J\boldsymbol x`.  Elsewhere (the first
   step of a run, bristles that entered within the last two steps) the one-step update with the
   exact propagator of the turning coupling :math:`\mathbf A_{\varphi_\psi} = \chi_\psi\varphi\mathbf J`
   and Simpson's rule for the forcing (:math:`\beta` the back-traced time, :math:`T` the time in
   contact during the step):

   .. math::
       \boldsymbol v = \mathbf R(\varphi_\psi T)\,\boldsymbol u_f + \int_0^T \mathbf R(\varphi_\psi\beta)
       \big(\boldsymbol\sigma + \varphi\mathbf J\boldsymbol x(\beta)\big)\,d\beta .

   In the classic theory :math:`\boldsymbol x(\beta)` is linear and :math:`\varphi_\psi = 0`: both
   updates are exact for the quadratic adhesion solution along a characteristic, and on the
   rectangle with :math:`\Delta s = 2a/n` the feet are nodes, so full adhesion (any IC) and the
   sliding solutions of Sect. 4.2 are exact to rounding.
4. *Friction* (4)-(5): the return map of :func:`brushsym.solvers.friction._march`
   (:func:`_return_map`): ``v`` is kept where :math:`\|\mathbf K_t\boldsymbol v\| \le \mu q_z`
   (adhesion); otherwise the deflection on the bound with
   :math:`[(\mathbf I - c\varphi_\psi\mathbf J)\,\mu q_z\mathbf K_t^{-1} + c\lambda\mathbf I]\hat{\boldsymbol s} = \boldsymbol T`,
   :math:`\lambda > 0`, :math:`\boldsymbol u = \mu q_z\mathbf K_t^{-1}\hat{\boldsymbol s}` (for the
   one-step update :math:`c\varphi_\psi` is 0 and ``T = v``): for an isotropic stiffness without
   coupling the radial return onto the disc :math:`k\|\boldsymbol u\| \le \mu q_z` (Moreau's
   catching-up projection of :mod:`brushsym.solvers.sliding`), with coupling its closed form,
   anisotropic by bisection on :math:`\lambda` (:func:`brushsym.solvers.friction._slide_aniso`).
   A node is *sliding* when the return was active.  ``mu = inf``: no bound.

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
    "auto_grid_spin",
    "ArcRows",
    "ARC_FAMILIES",
    "rectangle_arc_families",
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
#: largest number of iterations (Newton steps safeguarded by bisection) locating the entry of a
#: bristle through the leading edge during a step; each keeps a bracket [lo, hi] of the entry
ENTRY_ITER = 60
#: the entry iteration stops when its last correction or its bracket is below this fraction of ds
ENTRY_TOL = 1e-14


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


def _interp(ux, uy, col, erow, rows, row=None, fam=None, ranges=()):
    """Old field at fractional column ``col`` (0 = leading edge, n = trailing edge) and normalised
    row coordinate ``erow``: cubic Lagrange along the rows and across them (non-uniform rows; linear
    for fewer than 4 rows).  ``row``: the row index of each point when it lies on a row (the
    classic theory: no interpolation across the rows).  ``fam``, ``ranges``: the family of each point
    and the rows ``ranges[f] = (j0, j1)`` of each family (the rows along the arcs on the rectangle,
    :class:`ArcRows`): the four rows of a read are those of its family nearest to it (each family's rows
    increasing, at least four)."""
    m, n1 = ux.shape
    n = n1 - 1
    i0 = np.clip(np.floor(col).astype(int), 1, n - 2)
    f = col - i0
    # cubic Lagrange weights on the nodes i0-1, i0, i0+1, i0+2
    wl = (-f * (f - 1.0) * (f - 2.0) / 6.0, (f + 1.0) * (f - 1.0) * (f - 2.0) / 2.0,
          -(f + 1.0) * f * (f - 2.0) / 2.0, (f + 1.0) * f * (f - 1.0) / 6.0)
    if row is not None or m == 1:
        js = [np.zeros_like(i0) if row is None else row]
        wr = [1.0]
    elif m < 4:
        j0 = np.clip(np.searchsorted(rows, erow) - 1, 0, m - 2)
        r = (erow - rows[j0]) / (rows[j0 + 1] - rows[j0])
        js, wr = [j0, j0 + 1], [1.0 - r, r]
    else:
        if fam is None:
            j0 = np.clip(np.searchsorted(rows, erow) - 2, 0, m - 4)
        else:
            j0 = np.zeros(np.shape(erow), int)
            for f, (r0, r1) in enumerate(ranges):
                sel = fam == f
                if np.any(sel):
                    j0[sel] = r0 + np.clip(np.searchsorted(rows[r0:r1], erow[sel]) - 2, 0, r1 - r0 - 4)
        js = [j0 + k for k in range(4)]
        wr = []
        for k in range(4):
            wk = 1.0
            for l in range(4):
                if l != k:
                    wk = wk * (erow - rows[js[l]]) / (rows[js[k]] - rows[js[l]])
            wr.append(wk)
    # one gather of both components at all stencil points: flat indices j (n + 1) + i
    idx = np.stack([jj * n1 + (i0 - 1 + k) for jj in js for k in range(4)])
    ww = np.stack([np.broadcast_to(wj * wk, col.shape) for wj in wr for wk in wl])
    U = np.stack([ux.reshape(-1), uy.reshape(-1)])
    g = U[:, idx]
    return np.sum(ww * g[0], axis=0), np.sum(ww * g[1], axis=0)


def _entry_time(x, y, ds, pg, patch, a_new, a_old, b):
    """Back-traced time since the bristle at (x, y) entered the patch, for bristles whose foot is
    outside the old patch (closed form on a straight path, :func:`_entry_newton` on a circle; the
    semilength moves linearly from ``a_old`` at ``beta = ds`` to ``a_new`` at ``beta = 0``)."""
    if pg == 0.0:
        # straight path x + beta through the edge x = c(y) a(beta), a linear in beta: closed form
        c = half_length(patch, 1.0, b, y)
        rate = c * (a_old - a_new) / ds  # < 1: the edge recedes slower than the bristles travel
        return np.clip((c * a_new - x) / (1.0 - rate), 0.0, ds)
    return _entry_newton(np.asarray(x, float), np.asarray(y, float), ds, pg, patch, a_new, a_old, b)


def _entry_residual(x, y, beta, ds, pg, patch, a_new, a_old, b):
    """The signed distance ``g`` of the back-traced point from the edge of the patch of semilength
    ``a(beta)`` (``g <= 0`` inside: the gauge minus 1 on the rectangle, the quadratic form of the
    ellipse minus 1 on the ellipse) and its derivative in ``beta``."""
    ang = pg * beta
    c, s = np.cos(ang), np.sin(ang)
    sh = np.sin(0.5 * ang)
    sp = np.where(ang != 0.0, s / np.where(ang != 0.0, pg, 1.0), beta)
    cp = np.where(ang != 0.0, 2.0 * sh * sh / np.where(ang != 0.0, pg, 1.0), 0.0)
    xb = c * x - s * y + sp
    yb = s * x + c * y + cp
    dxb = c - pg * (s * x + c * y)  # d/dbeta of the rotation about (0, 1/pg)
    dyb = s + pg * (c * x - s * y)
    da = (a_old - a_new) / ds
    am = a_new + (a_old - a_new) * (beta / ds)
    if patch == "rectangle":
        gx, gy = np.abs(xb) / am, np.abs(yb) / b
        onx = gx >= gy
        g = np.where(onx, gx, gy) - 1.0
        dg = np.where(onx, np.sign(xb) * (dxb * am - xb * da) / (am * am), np.sign(yb) * dyb / b)
    else:
        u, v = xb / am, yb / b
        g = u * u + v * v - 1.0
        dg = 2.0 * u * (dxb * am - xb * da) / (am * am) + 2.0 * v * dyb / b
    return g, dg


def _entry_newton(x, y, ds, pg, patch, a_new, a_old, b):
    """Entry time on the circles of the exact theory: Newton steps on the residual of
    :func:`_entry_residual` from the straight-path closed form, each kept in the bracket
    ``[lo, hi]`` (``lo`` inside, ``hi`` outside) or replaced by its midpoint (bisection), until the
    correction or the bracket is below ``ENTRY_TOL ds`` (the C port does the same per bristle)."""
    c0 = half_length(patch, 1.0, b, y)
    rate = c0 * (a_old - a_new) / ds
    beta = np.clip((c0 * a_new - x) / (1.0 - rate), 0.0, ds)
    lo = np.zeros_like(x)
    hi = np.full_like(x, ds)
    beta = np.where((beta > lo) & (beta < hi), beta, 0.5 * (lo + hi))
    active = np.ones(x.shape, bool)
    tol = ENTRY_TOL * ds
    for _ in range(ENTRY_ITER):
        if not np.any(active):
            break
        g, dg = _entry_residual(x, y, beta, ds, pg, patch, a_new, a_old, b)
        inside = g <= 0.0
        lo = np.where(active & inside, beta, lo)
        hi = np.where(active & ~inside, beta, hi)
        with np.errstate(divide="ignore", invalid="ignore"):
            nb = beta - g / dg
        ok = np.isfinite(nb) & (nb > lo) & (nb < hi)
        nb = np.where(ok, nb, 0.5 * (lo + hi))
        stop = (np.abs(nb - beta) <= tol) | (hi - lo <= tol) | (g == 0.0)
        beta = np.where(active, np.where(g == 0.0, beta, nb), beta)
        active = active & ~stop
    return np.clip(beta, 0.0, ds)


def _foot_value(ux, uy, xf, yf, rows, xl, a, b, patch, row=None, arcs=None):
    r"""Field (ux, uy) of a grid of semilength ``a`` at the feet (xf, yf); ``inside`` where the foot
    is in that patch (``row``: the row of each foot, when on a row).  ``arcs``: ``None`` for rows
    :math:`y = \eta`, or the :class:`ArcRows` the rows follow (the grid built at semilength ``a0`` and
    stretched in x with the semilength): the foot's row coordinate is the foot :math:`\eta` of its arc
    (:func:`brushsym.solvers.friction.arc_coordinates`; on the rectangle the variable of its family's
    map of its feet, :meth:`ArcRows.t_of`) and its column the travel on it over the travel along its row: on the ellipse from the leading edge to the trailing edge
    (:func:`brushsym.solvers.friction.ellipse_reach`), on the rectangle along the piece of its family
    (:meth:`ArcRows.piece`; on a row the piece of the row, the foot inside where it is behind the row's
    entry)."""
    n = ux.shape[1] - 1
    inside = gauge(patch, xf, yf, a, b) <= 1.0 + 1e-13
    fam = None
    if arcs is None:
        xlf = xl(yf)
        num, erow = xf, yf / b
    elif arcs.fam is not None:
        eta, vs = _fr.arc_coordinates(xf * (arcs.a0 / a), yf, arcs.kap, arcs.S)
        if row is None:
            fam = arcs.family(eta, vs)
            eta, st, en = arcs.piece(eta, fam)
            erow = arcs.t_of(eta, fam)
        else:  # the row's own piece (its ends computed from the foot would carry the rounding of the foot)
            fam, st, en, erow = arcs.fam[row], arcs.st[row], arcs.en[row], rows[row]
        L = st - en
        with np.errstate(divide="ignore", invalid="ignore"):
            # a row of no length (the corner (a, -b), the point (0, b)) holds the bristles entering there
            craw = np.where(L > 0, (st - vs) / np.where(L > 0, L, 1.0) * n, -1.0)
        if row is not None:
            inside = craw >= 0.0
        col = np.clip(craw, 0.0, float(n))
        fx, fy = _interp(ux, uy, col, erow, rows, row, fam, arcs.ranges)
        return fx, fy, inside
    else:
        eta, num = _fr.arc_coordinates(xf * (arcs.a0 / a), yf, arcs.kap, arcs.S)
        eta = np.clip(eta, -b, b)
        xlf, erow = _fr.ellipse_reach(eta, arcs.a0, b, arcs.kap), eta / b
    with np.errstate(divide="ignore", invalid="ignore"):
        tf = np.where(xlf > 0, num / np.where(xlf > 0, xlf, 1.0), 1.0)
    col = np.clip((1.0 - tf) * 0.5 * n, 0.0, float(n))
    fx, fy = _interp(ux, uy, col, np.clip(erow, -1.0, 1.0), rows, row)
    return fx, fy, inside


def step_arrays(ux, uy, prev, *, x, y, rows, xl_old, a_old, a_new, b, patch, ds, sx, sy, ph, pg, pp,
                bound, K, arcs=None):
    r"""One step on arrays: returns ``(ux, uy, sliding)`` on the new grid.

    ``ux, uy``: the deflections at the start of the step, shape ``(m, n + 1)``, on the grid of
    semilength ``a_old``; ``prev``: ``None`` or the step before, ``(ux2, uy2, xl2, a2, ds2, pg2)``
    (its deflections, leading-edge function and semilength, and the length and camber spin of
    the step that followed it); ``x, y``: the nodes of the new grid (m); ``rows``: the normalised
    row coordinates :math:`\eta_j/b` (increasing); ``xl_old``: the function
    ``y -> x_L(y)`` of the old patch; ``bound``: :math:`\mu q_z` at the new nodes (``inf`` for
    full adhesion); ``K``: the 2x2 stiffness; ``pg, pp`` the camber and turn spins of the velocity
    field and of the coupling (0 in the classic theory); ``arcs``: ``None`` (rows :math:`y = \eta`)
    or the :class:`ArcRows` of the grid, the rows along the arcs of its camber spin at its semilength
    ``a0`` (:func:`_foot_value`).

    Nodes whose two feet (over this step and the one before) are in the patch take the BDF2
    step of :mod:`brushsym.solvers.friction` along the characteristic (variable-step
    coefficients, :math:`\omega = \Delta s/\Delta s_{-1}`),
    :math:`\boldsymbol T = \alpha_1\boldsymbol u(\boldsymbol x_1) - \alpha_2\boldsymbol u_{-1}(\boldsymbol x_2) + c\,\boldsymbol g(\boldsymbol x)`
    with :math:`\alpha_1 = (1+\omega)^2/(1+2\omega)`, :math:`\alpha_2 = \omega^2/(1+2\omega)`,
    :math:`c = \Delta s\,(1+\omega)/(1+2\omega)`, the trial :math:`(\mathbf I - c\varphi_\psi\mathbf J)\boldsymbol v = \boldsymbol T`,
    and the return map of :func:`brushsym.solvers.friction._march` where ``v`` violates the bound;
    the others (the first step, bristles that entered within the last two steps) the one-step
    update with the exact adhesion increment (:func:`_increment`) and the catching-up
    projection."""
    xf, yf = _backtrace(x, y, ds, pg)
    # the feet over this step (on1) and over the step before (on2) on the rows of their nodes: the paths
    # of the rows, straight or the arcs of the grid's camber spin on the grid of its semilength
    if arcs is None:
        on1 = pg == 0.0
        on2 = on1 and (prev is None or prev[5] == 0.0)
    else:
        gs, a0 = arcs.S * arcs.kap, arcs.a0
        on1 = pg == gs and a_old == a0 and a_new == a0
        on2 = on1 and prev is not None and prev[5] == gs and prev[3] == a0
    every = np.broadcast_to(np.arange(x.shape[0])[:, None], x.shape)
    row, row2 = (every if on1 else None), (every if on2 else None)
    ufx, ufy, inside = _foot_value(ux, uy, xf, yf, rows, xl_old, a_old, b, patch, row, arcs)
    T = np.full_like(x, ds)
    out = ~inside
    if np.any(out):
        if on1 and arcs is not None and arcs.fam is not None:
            # on the rows along the arcs of the rectangle: the travel since the row's entry (the leading
            # edge, a side), in closed form
            since = (arcs.st - arcs.en)[:, None] * (np.arange(x.shape[1]) / (x.shape[1] - 1))[None, :]
            T[out] = np.minimum(since[out], ds)
        else:
            T[out] = _entry_time(x[out], y[out], ds, pg, patch, a_new, a_old, b)
        ufx = np.where(out, 0.0, ufx)
        ufy = np.where(out, 0.0, ufy)
    ex, ey = ufx, ufy
    if pp != 0.0:
        ex, ey = _rot(np.cos(pp * T), np.sin(pp * T), ex, ey)
    dx, dy = _increment(x, y, T, sx, sy, ph, pg, pp)
    vx, vy = ex + dx, ey + dy  # one-step trial
    e = np.zeros_like(x)
    c = np.ones_like(x)
    Tx, Ty = vx, vy
    if prev is not None:
        ux2, uy2, xl2, a2, ds2, pg2 = prev
        x2, y2 = _backtrace(xf, yf, ds2, pg2)
        u2x, u2y, in2 = _foot_value(ux2, uy2, x2, y2, rows, xl2, a2, b, patch, row2, arcs)
        bdf = inside & in2
        if np.any(bdf):
            w = ds / ds2
            al1 = (1.0 + w) ** 2 / (1.0 + 2.0 * w)
            al2 = w * w / (1.0 + 2.0 * w)
            cb = (1.0 + w) / (1.0 + 2.0 * w) * ds
            gx, gy = _forcing(x, y, sx, sy, ph)
            bx = al1 * ufx - al2 * u2x + cb * gx
            by = al1 * ufy - al2 * u2y + cb * gy
            Tx, Ty = np.where(bdf, bx, vx), np.where(bdf, by, vy)
            c = np.where(bdf, cb, 1.0)
            if pp != 0.0:
                e = np.where(bdf, cb * pp, 0.0)
                den = np.hypot(1.0, e)
                ed = e / den
                cx = (Tx / den - ed * Ty) / den
                cy = (Ty / den + ed * Tx) / den
                vx, vy = np.where(bdf, cx, vx), np.where(bdf, cy, vy)
            else:
                vx, vy = Tx, Ty
    return _return_map(vx, vy, Tx, Ty, e, c, bound, K)


def _return_map(vx, vy, Tx, Ty, e, c, bound, K):
    r"""The friction law (4)-(5) on the trial ``v`` = :math:`(\mathbf I - e\mathbf J)^{-1}\boldsymbol T`:
    ``v`` where :math:`\|\mathbf K_t\boldsymbol v\| \le \mu q_z` (adhesion), else the point of the
    bound with :math:`[(\mathbf I - e\mathbf J)\,\mu q_z\mathbf K_t^{-1} + c\lambda\mathbf I]\hat{\boldsymbol s} = \boldsymbol T`,
    :math:`\lambda > 0` (the return map of :func:`brushsym.solvers.friction._march`; for ``e = 0``
    and an isotropic stiffness the radial return onto the disc)."""
    iso = K[0, 1] == 0.0 and K[0, 0] == K[1, 1]
    if iso:
        k = K[0, 0]
        over = k * np.hypot(vx, vy) > bound
        if np.any(over):
            rho = bound / k
            vx, vy = _fr.coupled_return(Tx, Ty, np.hypot(Tx, Ty), rho, e, over, vx, vy)
        return vx, vy, over
    over = np.hypot(K[0, 0] * vx + K[0, 1] * vy, K[1, 0] * vx + K[1, 1] * vy) > bound
    if np.any(over):
        Kinv = np.linalg.inv(K)
        mq = bound[over]
        shx, shy = np.zeros_like(mq), np.zeros_like(mq)
        pos = mq > 0
        if np.any(pos):
            shx[pos], shy[pos] = _fr._slide_aniso((Tx[over][pos], Ty[over][pos]), mq[pos], Kinv, e[over][pos],
                                                  c[over][pos])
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
        Classic theory (Sect. 4, PDE 39) or exact theory (Sect. 3, PDE 15 with the field 2a).
    patch : {"rectangle", "ellipse"}
        Rectangle (55) or ellipse (65).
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
    grid_spin : float
        Exact theory: the camber spin :math:`\varphi_\gamma` (1/m) whose characteristics, the arcs
        (26a), the rows follow (0, the default: rows :math:`y = \eta`).  Steps with that camber spin
        at the model's semilength ``a`` move every bristle along its row, with no interpolation
        across the rows (as the straight rows of the classic theory); other steps interpolate across
        the rows as on any grid (on the rectangle within the families of :class:`ArcRows`).
        Conditions: ``b |grid_spin| < 1`` (54b); on the ellipse ``|grid_spin| (a^2 - b^2) < b`` (the
        arcs through the ends of the minor axis stay outside the ellipse, so that the arcs with feet
        in [-b, b] cover it); on the rectangle the foot of the arc through the corner (a, b) above
        -b and ``m >= 16`` (four rows in each family).
    """

    def __init__(self, theory="classic", patch="rectangle", *, mu, k, a, b, Fz, pressure="parabolic",
                 grid=DEFAULT_GRID, grid_spin=0.0):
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
        gs = _real("grid_spin", grid_spin, "26a", what="camber spin of the rows, 1/m")
        self.grid_spin = gs
        for ok, condition, eq, detail in _grid_spin_conditions(theory, patch, self.a, self.b, gs, self.m):
            require(ok, condition, eq, detail)
        self.pressure = pressure if isinstance(pressure, PatchPressure) else _fr.make_pressure(
            pressure, patch, self.a, self.b, self.Fz)
        #: ``None`` (rows y = eta) or the :class:`ArcRows` of the arcs the rows follow (step_arrays)
        self.arcs = None if gs == 0.0 else ArcRows(self.a, abs(gs), -1.0 if gs < 0 else 1.0)
        if self.m == 1:  # a single row y = 0 of unit width (line forces, N/m)
            x0, y0, w0, _ = self._one_row()
        elif theory == "classic":
            x0, y0, w0, _ = _fr._lines(patch, self.a, self.b, self.n, self.m)
        elif gs != 0.0 and patch == "rectangle":
            x0, y0, w0, eta, trow, self.arcs = _rectangle_arc_rows(self.a, self.b, self.n, self.m, gs)
        else:
            x0, y0, w0, eta = _lobatto_rows(patch, self.a, self.b, self.n, self.m, gs)
        self.x0, self.y0, self.w0 = x0, y0, w0
        #: normalised row coordinates: the rows' y / b, or the feet eta / b of the arcs they follow (on the
        #: rectangle the variable t of each family's feet, ArcRows.t_of)
        if self.arcs is None:
            self.rows = y0[:, 0] / self.b
        else:
            self.rows = trow if patch == "rectangle" else eta / self.b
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
        st = TransientState(out[0], out[1], np.zeros(shape, bool), s, self.a, self.Fz, None, None, self.grid_spin)
        _check_bound(self, st.ux, st.uy, self.bound(self.a, self.Fz), "initial state (IC (11))", "11")
        return st


def _lobatto(m):
    """Gauss-Lobatto-Legendre nodes (increasing, with the ends -1, 1) and weights on [-1, 1]."""
    L = np.polynomial.legendre.Legendre.basis(m - 1)
    inner = np.sort(np.real(L.deriv().roots())) if m > 2 else np.zeros(0)
    t = np.concatenate([[-1.0], inner, [1.0]])
    w = 2.0 / (m * (m - 1) * L(t) ** 2)
    return t, w


def _lobatto_rows(patch, a, b, n, m, grid_spin=0.0):
    r"""Rows of the exact theory: Gauss-Lobatto across the patch (the sides y = +-b are rows, so
    the feet of the characteristics that cross rows are always between two rows), Simpson along.
    Returns ``x, y, w, eta`` (``eta`` the rows' feet).

    With ``grid_spin`` :math:`= S\kappa 
e 0` (ellipse): row ``j`` is the arc of
    :func:`brushsym.solvers.friction._arcs` with the foot :math:`\eta_j` (the same Gauss-Lobatto
    feet), its ``n + 1`` nodes equally spaced in the travel :math:`arsigma` from the leading
    edge :math:`arsigma_\mathscr{L}(\eta_j)` (:func:`brushsym.solvers.friction.ellipse_reach`) to
    the trailing edge :math:`-arsigma_\mathscr{L}`, the weights those of
    :math:`dA = (1 - \kappa\eta)\,d\eta\,darsigma`; at :math:`\kappa = 0` the rows above."""
    t, wt = _lobatto(m)
    if patch == "rectangle":
        eta, weta = b * t, b * wt
    else:
        th = 0.5 * np.pi * t
        eta, weta = b * np.sin(th), b * np.cos(th) * 0.5 * np.pi * wt
        eta[0], eta[-1], weta[0], weta[-1] = -b, b, 0.0, 0.0
    j = np.arange(n + 1)
    if grid_spin == 0.0:
        xl = half_length(patch, a, b, eta)
        h = 2.0 * xl / n
        x = xl[:, None] - h[:, None] * j[None, :]
        y = np.broadcast_to(eta[:, None], x.shape).copy()
        w = weta[:, None] * h[:, None] * _fr._trapezoid(n)[None, :]
        return x, y, w, eta
    kap, S = abs(grid_spin), (-1.0 if grid_spin < 0 else 1.0)
    hi = _fr.ellipse_reach(eta, a, b, kap)
    hi[0] = hi[-1] = 0.0  # the arcs through (0, +-b) touch the ellipse there (the condition of the model)
    h = 2.0 * hi / n
    vs = hi[:, None] - h[:, None] * j[None, :]
    x, y = _fr.arc_points(eta[:, None], vs, kap, S)
    w = (weta * (1.0 - kap * eta))[:, None] * h[:, None] * _fr._trapezoid(n)[None, :]
    return x, y, w, eta


#: the families of the rows along the arcs on the rectangle (:class:`ArcRows`), in the order of the rows
ARC_FAMILIES = ("split arcs, front pieces", "split arcs, rear pieces", "whole arcs through the leading edge",
                "arcs through the side")


def rectangle_arc_families(m):
    """Rows of each family of :data:`ARC_FAMILIES` for ``m`` rows (m >= 16): four or m/16 on each piece of
    the split arcs, four or m/8 on the arcs through the side, the rest on the whole arcs (where most of the
    error of the grid is, on the Figs. 1-2 tyre)."""
    p0 = max(4, int(math.ceil(m / 16)))
    p3 = max(4, int(math.ceil(m / 8)))
    return [p0, p0, m - 2 * p0 - p3, p3]


@dataclasses.dataclass(frozen=True, eq=False)
class ArcRows:
    r"""The rows along the arcs (26a) of the camber spin :math:`S\kappa` of a grid built at the
    semilength ``a0`` (:func:`_lobatto_rows`, :func:`_rectangle_arc_rows`).

    On the rectangle the arcs change edges (:func:`brushsym.solvers.friction._arcs`): with the feet
    :math:`\eta_4 < -b < \eta_2` of the arcs through the corners (:func:`brushsym.solvers.friction.rectangle_corner_feet`),
    the rows come in the four families of :data:`ARC_FAMILIES`, each a range of rows with increasing
    feet: the split arcs :math:`\eta_4 \le \eta \le -b` as two pieces, from the leading edge to the
    side :math:`y_M = -b` (travel :math:`\varsigma_{hi} \to \varsigma_{lo}`) and from that side, where
    the bristles enter again undeflected, to the trailing edge (:math:`-\varsigma_{lo} \to -\varsigma_{hi}`);
    the whole arcs :math:`-b \le \eta \le \eta_2` from the leading edge to the trailing edge; and the
    arcs :math:`\eta_2 \le \eta \le b` from the side :math:`y_M = b` to it
    (:func:`brushsym.solvers.friction.rectangle_reach`).  The jump of the deflection across the arc
    tangent to :math:`y_M = -b` and the kink along the arc through the corner :math:`(a, b)` are then
    between families, and a read interpolates within the family of its foot only, in the variable of
    the family's map of its feet (:meth:`t_of`; the model's ``rows`` are those of its rows).  On the
    ellipse only ``a0, kap, S`` are set.
    """

    a0: float
    kap: float
    S: float
    #: rectangle: the family of each row (index into ARC_FAMILIES); None on the ellipse
    fam: Optional[np.ndarray] = None
    #: rectangle: the rows (j0, j1) of each family
    ranges: tuple = ()
    #: rectangle: the feet eta_2, eta_4 of the arcs through the corners (a, b), (a, -b)
    e2: float = 0.0
    e4: float = 0.0
    #: rectangle: the semiwidth
    b: float = 0.0
    #: rectangle: the travels at column 0 and column n of each row
    st: Optional[np.ndarray] = None
    en: Optional[np.ndarray] = None
    #: rectangle: the leaning of the map of each family's feet (-1: the smooth step)
    lams: tuple = ()

    def t_of(self, eta, fam):
        r"""The row coordinate of the foot ``eta`` in its family ``fam``: the variable ``t`` in [0, 1] of the
        family's change of variable (:func:`brushsym.solvers.friction._smoothstep_map`,
        :func:`brushsym.solvers.friction._leaning_map`), inverted in closed form with the distances to both
        ends, so that ``t`` is accurate to rounding in absolute terms at both; the field is smooth in ``t``
        where it has a square root in :math:`\eta` at the family's ends (the reads interpolate in ``t``)."""
        lo_e, hi_e = self.bounds(fam)
        span = hi_e - lo_e
        r = np.clip((eta - lo_e) / span, 0.0, 1.0)
        q = np.clip((hi_e - eta) / span, 0.0, 1.0)  # 1 - r, from the upper end
        lam = np.asarray(self.lams, float)[fam]
        # smooth step r = 3t^2 - 2t^3: t = 1/2 - sin(pi/6 - (2/3) asin(sqrt r)) from the nearer end
        low = 0.5 - np.sin(np.pi / 6 - (2.0 / 3.0) * np.arcsin(np.sqrt(np.minimum(r, 0.5))))
        high = 0.5 - np.sin(np.pi / 6 - (2.0 / 3.0) * np.arcsin(np.sqrt(np.minimum(q, 0.5))))
        t_s = np.where(r <= 0.5, low, 1.0 - high)
        # leaning: lam u^2 + (1 - lam) u - q = 0, u = 1 - t
        lp = np.maximum(lam, 0.0)
        u = 2.0 * q / ((1.0 - lp) + np.sqrt((1.0 - lp) ** 2 + 4.0 * lp * q))
        return np.where(lam < 0, t_s, 1.0 - u)

    def family(self, eta, vs):
        """The family of the point with foot ``eta`` and travel ``vs`` on its arc (the rectangle)."""
        return np.where(eta < -self.b, np.where(vs >= 0.0, 0, 1), np.where(eta <= self.e2, 2, 3))

    def bounds(self, fam):
        """The feet at the ends of family ``fam``: eta_4, -b (the split arcs), -b, eta_2 (the whole arcs),
        eta_2, b (the arcs through the side)."""
        b = self.b
        return (np.where(fam <= 1, self.e4, np.where(fam == 2, -b, self.e2)),
                np.where(fam <= 1, -b, np.where(fam == 2, self.e2, b)))

    def piece(self, eta, fam):
        """``(eta, st, en)``: the foot clipped to its family's range and the travels at the start
        (column 0) and the end (column n) of the piece of its arc in the patch."""
        lo_e, hi_e = self.bounds(fam)
        eta = np.minimum(np.maximum(eta, lo_e), hi_e)
        lo, hi = _fr.rectangle_reach(eta, self.a0, self.b, self.kap)
        st = np.where(fam == 1, -lo, hi)
        en = np.where(fam == 0, lo, -hi)
        return eta, st, en


def _rectangle_arc_rows(a, b, n, m, grid_spin):
    r"""Rows of the exact theory on the rectangle along the arcs of ``grid_spin`` :math:`= S\kappa`
    (:class:`ArcRows`): in each family (:func:`rectangle_arc_families` rows) Gauss-Lobatto feet (the
    family's ends are rows, so that every foot lies between two rows of its family) after the change
    of variable of the steady grid's panel (:func:`brushsym.solvers.friction._arcs`): the smooth step on
    the split arcs (square-root ends at :math:`\eta_4` and :math:`-b`), the map leaning by
    :math:`z_c^2` on the whole arcs, the one-sided map on the arcs through the side (square-root end at
    :math:`b`); on each row ``n + 1`` nodes equally spaced in the travel along its piece, the weights
    those of :math:`dA = (1 - \kappa\eta)\,d\eta\,d\varsigma`.  Returns ``x, y, w, eta, t, arcs`` (``t``: the
    rows' variable of their family's map, :meth:`ArcRows.t_of`)."""
    kap, S = abs(grid_spin), (-1.0 if grid_spin < 0 else 1.0)
    e2, e4 = _fr.rectangle_corner_feet(a, b, kap)
    zc = min(1.0, kap * a / (1.0 - kap * e2))
    counts = rectangle_arc_families(m)
    ends = np.cumsum([0] + counts)
    fam = np.repeat(np.arange(len(counts)), counts)
    ranges = tuple((int(j0), int(j1)) for j0, j1 in zip(ends[:-1], ends[1:]))
    # the leaning of each family's map: the smooth step (-1) on the split arcs, zc^2, one-sided
    arcs = ArcRows(a, kap, S, fam, ranges, e2, e4, b, lams=(-1.0, -1.0, zc * zc, 1.0))
    etas, wts, ts = [], [], []
    for f, cnt in enumerate(counts):
        r0, r1 = (float(v) for v in arcs.bounds(f))
        lam = arcs.lams[f]
        t, wt = _lobatto(cnt)
        t, wt = 0.5 * (t + 1.0), 0.5 * wt
        t[0], t[-1] = 0.0, 1.0
        ee, ww = _fr._smoothstep_map(r0, r1, t, wt) if lam < 0 else _fr._leaning_map(r0, r1, t, wt, lam)
        ee[0], ee[-1] = r0, r1
        etas.append(ee)
        wts.append(ww)
        ts.append(t)
    eta, weta = np.concatenate(etas), np.concatenate(wts)
    _, st, en = arcs.piece(eta, fam)
    L = (st - en)[:, None]
    vs = st[:, None] - L * (np.arange(n + 1) / n)[None, :]
    x, y = _fr.arc_points(eta[:, None], vs, kap, S)
    w = (weta * (1.0 - kap * eta))[:, None] * (L / n) * _fr._trapezoid(n)[None, :]
    return x, y, w, eta, np.concatenate(ts), dataclasses.replace(arcs, st=st, en=en)


def _grid_spin_conditions(theory, patch, a, b, gs, m=None):
    """The conditions of ``grid_spin`` (``(holds, condition, equation, detail)``, in the order they are
    checked; none for 0, the straight rows; ``m``: the rows, when known)."""
    if gs == 0.0:
        return []
    g = abs(gs)
    out = [(theory == "exact", "grid_spin != 0 only in the exact theory (the rows along its arcs (26a))", "26a",
            f"theory {theory!r}, patch {patch!r}, grid_spin = {gs!r}"),
           (b * g < 1, "b |grid_spin| < 1: the cambering centre of the rows outside the patch", "54b",
            f"b |grid_spin| = {b * g!r}")]
    if patch == "ellipse":
        return out + [(g * (a * a - b * b) < b, "|grid_spin| (a^2 - b^2) < b: the arcs of the rows through (0, +-b) "
                       "outside the ellipse (the arcs with feet in [-b, b] cover it)", "65",
                       f"|grid_spin| (a^2 - b^2) = {g * (a * a - b * b)!r}, b = {b!r}")]
    e2 = _fr.rectangle_corner_feet(a, b, g)[0] if b * g < 1 else -math.inf
    out.append((e2 > -b, "the arc of the rows through the corner (a, b) crossing x = 0 inside the patch (its foot "
                "eta_2 > -b: the four families of rows of ArcRows)", "55", f"eta_2 = {e2!r}, b = {b!r}"))
    if m is not None:
        out.append((m >= 4 * len(ARC_FAMILIES), f"rows m >= {4 * len(ARC_FAMILIES)} on the rectangle with grid_spin "
                    "(four rows in each family of ArcRows)", None, f"m = {m!r}"))
    return out


def auto_grid_spin(theory, patch, a, b, phi, chi_gamma=1.0, m=None):
    r"""A ``grid_spin`` for :class:`TransientModel` from the inputs of a run (numbers or arrays over
    ``s``, as :func:`simulate` takes them): the camber spin :math:`\chi_\gamma\varphi` of its steps
    (of the means of the two ends, as :func:`simulate` forms them) that occurs most often, or their
    median when none repeats; 0 (straight rows) outside the exact theory or when that spin does not
    meet the conditions of ``grid_spin`` for the semilength ``a``, the semiwidth ``b`` and, when given,
    the rows ``m``."""
    ph = np.atleast_1d(np.asarray(phi, float))
    cg = np.atleast_1d(np.asarray(chi_gamma, float))
    N = max(ph.size, cg.size)
    ph, cg = np.broadcast_to(ph, (N,)), np.broadcast_to(cg, (N,))
    require(np.all(np.isfinite(ph)) and np.all(np.isfinite(cg)), "phi, chi_gamma finite", "1")
    if theory != "exact":
        return 0.0
    if N > 1:
        ph, cg = 0.5 * (ph[1:] + ph[:-1]), 0.5 * (cg[1:] + cg[:-1])
    pg = cg * ph
    vals, counts = np.unique(pg, return_counts=True)
    gs = float(vals[np.argmax(counts)]) if counts.max() > 1 or vals.size == 1 else float(np.median(pg))
    return gs if all(ok for ok, *_ in _grid_spin_conditions(theory, patch, float(a), float(b), gs, m)) else 0.0


def _check_grid_spin(model, state):
    require(state.grid_spin == model.grid_spin, "state on the model's grid (the same grid_spin: the rows the "
            "deflections are given on)", "11", f"state grid_spin = {state.grid_spin!r}, model grid_spin = "
            f"{model.grid_spin!r}")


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
    #: the step before (for the two-step update): ``None`` or a dict with the deflections ``ux``,
    #: ``uy`` at the start of the last step, its semilength ``a``, and the length ``ds`` and camber
    #: spin ``pg`` of the last step
    prev: Optional[dict] = None
    #: the ``grid_spin`` of the model whose grid the deflections are on (0: rows y = eta)
    grid_spin: float = 0.0

    def copy(self):
        return TransientState(self.ux.copy(), self.uy.copy(), self.sliding.copy(), self.s, self.a, self.Fz,
                              None if self.inputs is None else dict(self.inputs),
                              None if self.prev is None else {k: (v.copy() if isinstance(v, np.ndarray) else v)
                                                              for k, v in self.prev.items()}, self.grid_spin)

    def to_dict(self):
        """Plain JSON-able dictionary (lists of floats) for a restart."""
        return {"ux": self.ux.tolist(), "uy": self.uy.tolist(), "sliding": self.sliding.tolist(),
                "s": float(self.s), "a": float(self.a), "Fz": float(self.Fz), "grid_spin": float(self.grid_spin),
                "inputs": None if self.inputs is None else {k: float(v) for k, v in self.inputs.items()},
                "prev": None if self.prev is None else {
                    "ux": self.prev["ux"].tolist(), "uy": self.prev["uy"].tolist(), "a": float(self.prev["a"]),
                    "ds": float(self.prev["ds"]), "pg": float(self.prev["pg"])}}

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
        prev = d.get("prev")
        if prev is not None:
            require(isinstance(prev, dict) and all(k in prev for k in ("ux", "uy", "a", "ds", "pg")),
                    "state prev a dictionary with ux, uy, a, ds, pg", "11")
            pv = {}
            for k in ("ux", "uy"):
                require(_fr._kind_real(prev[k]), f"state prev {k} real numbers", "11")
                pv[k] = np.asarray(prev[k], float)
                require(pv[k].shape == arr["ux"].shape and np.all(np.isfinite(pv[k])),
                        f"state prev {k} finite, of the shape of ux", "11")
            pv["a"] = _real("prev a", prev["a"], None, positive=True)
            pv["ds"] = _real("prev ds", prev["ds"], None, positive=True)
            pv["pg"] = _real("prev pg", prev["pg"], "2c")
            prev = pv
        gs = _real("grid_spin", d.get("grid_spin", 0.0), "26a")  # states saved before it: rows y = eta
        st = cls(arr["ux"], arr["uy"], sl, s, a, Fz, inp, prev, gs)
        if model is not None:
            require(st.ux.shape == model.x0.shape, "state of the model's grid shape (m, n + 1)", "11",
                    f"shape {st.ux.shape}, grid {model.x0.shape}")
            _check_grid_spin(model, st)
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


def _step_inputs(model, inputs, state, ds):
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
    require(state.a - out["a"] < ds, "a(s) decreasing slower than the travelled distance, (a_old - a_new) < ds "
            "(the leading edge recedes slower than the bristles travel: it stays a leading edge, Eq. 9a)", "9a",
            f"a from {state.a!r} to {out['a']!r} over ds = {ds!r}")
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
    _check_grid_spin(model, state)
    ds = _real("ds", ds, None, positive=True, what="step of travelled distance, m")
    inp = _step_inputs(model, inputs, state, ds)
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

    def xl_of(aa):
        if model.line:
            return lambda yy: np.full_like(yy, aa)
        return lambda yy: half_length(patch, aa, b, yy)

    xl_old = xl_of(a_old)
    pv = state.prev
    prev = None if pv is None else (pv["ux"], pv["uy"], xl_of(pv["a"]), pv["a"], pv["ds"], pv["pg"])
    pch = "rectangle" if model.line else patch
    with np.errstate(all="ignore"):
        ux, uy, sl = step_arrays(state.ux, state.uy, prev, x=x, y=y, rows=model.rows, xl_old=xl_old, a_old=a_old,
                                 a_new=a_new, b=b if not model.line else math.inf, patch=pch, ds=ds,
                                 sx=inp["sigma_x"], sy=inp["sigma_y"], ph=inp["phi"], pg=pg, pp=pp,
                                 bound=bound, K=model.K, arcs=model.arcs)
    _check_bound(model, ux, uy, bound, "step")
    return TransientState(ux, uy, sl, state.s + ds, a_new, Fz_new, inp,
                          {"ux": state.ux, "uy": state.uy, "a": a_old, "ds": ds, "pg": pg}, model.grid_spin)


# ---------------------------------------------------------------------------
# a run over s
# ---------------------------------------------------------------------------
@dataclasses.dataclass
class TransientResult:
    """Output of :func:`simulate`: arrays over the travelled distances ``s`` (the first is the
    initial state); ``snapshots`` the :class:`TransientState` copies asked for (a list of them,
    in order); ``state`` the final state (for a restart)."""

    s: np.ndarray
    Fx: np.ndarray
    Fy: np.ndarray
    Mz: np.ndarray
    sliding_fraction: np.ndarray
    snapshots: list
    state: TransientState

    def to_dict(self):
        return {"s": self.s.tolist(), "Fx": self.Fx.tolist(), "Fy": self.Fy.tolist(), "Mz": self.Mz.tolist(),
                "sliding_fraction": self.sliding_fraction.tolist()}


def _series(name, v, n, eq, positive=False):
    """An input over the n distances: a real number or a sequence of n real finite numbers."""
    require(_fr._kind_real(v), f"{name} real numbers (a number or an array over s)", eq, f"{name} = {_fr._short(v)}")
    arr = np.asarray(v, float)
    if arr.ndim == 0:
        arr = np.full(n, float(arr))
    require(arr.shape == (n,), f"{name} a number or an array of the length of s", eq,
            f"{name}: shape {arr.shape}, s: {n} values")
    bad = ~np.isfinite(arr)
    require(not bad.any(), f"{name} finite (no NaN or infinity)", eq,
            f"{name}[{int(np.argmax(bad))}] = {arr[np.argmax(bad)]!r}" if bad.any() else "")
    if positive:
        badp = arr <= 0
        require(not badp.any(), f"{name} > 0", eq, f"{name}[{int(np.argmax(badp))}] = {arr[np.argmax(badp)]!r}"
                if badp.any() else "")
    return arr


def simulate(model, s, sigma_x=0.0, sigma_y=0.0, phi=0.0, chi_gamma=1.0, *, Fz=None, a=None, state=None,
             snapshots=(), progress=None):
    r"""Run the transient model over the travelled distances ``s`` (m, strictly increasing).

    The inputs ``sigma_x, sigma_y, phi, chi_gamma`` (and optionally ``Fz``, N, and ``a``, m) are
    numbers or arrays over ``s``; the step from ``s[k]`` to ``s[k+1]`` uses the mean of their
    values at the two ends (second order for smooth inputs; a step input is written by giving the
    new value from the first distance on), ``Fz`` and ``a`` their values at ``s[k+1]`` (``a``
    moving linearly over the step).  ``state``: the initial :class:`TransientState` (default
    undeformed at ``s[0]``, with the model's ``a`` and ``Fz``; a given state keeps its own ``s``
    offset: only the differences of ``s`` are used).  ``snapshots``: indices into ``s`` whose
    states are kept.  ``progress(k, total)`` is called about a hundred times during the run.

    Every input is checked before the first step (:class:`~brushsym.errors.InputError` naming
    the condition and its equation).
    """
    require(isinstance(model, TransientModel), "model a TransientModel", None, f"model = {_fr._short(model)}")
    require(_fr._kind_real(s), "s real numbers (travelled distances)", None, f"s = {_fr._short(s)}")
    s = np.asarray(s, float)
    require(s.ndim == 1 and s.size >= 2, "s a 1-d array of at least two travelled distances", None,
            f"shape {s.shape}")
    require(s.size - 1 <= MAX_STEPS_RUN, f"at most {MAX_STEPS_RUN} steps in one run", None, f"{s.size - 1} steps")
    require(np.all(np.isfinite(s)), "s finite", None)
    d = np.diff(s)
    require(np.all(d > 0), "s strictly increasing", None,
            f"s[{int(np.argmax(d <= 0)) + 1}] = {s[np.argmax(d <= 0) + 1]!r} after {s[np.argmax(d <= 0)]!r}"
            if np.any(d <= 0) else "")
    N = s.size
    ser = {k: _series(k, v, N, "1") for k, v in (("sigma_x", sigma_x), ("sigma_y", sigma_y), ("phi", phi),
                                                 ("chi_gamma", chi_gamma))}
    ser["Fz"] = _series("Fz", model.Fz if Fz is None else Fz, N, None, positive=True)
    ser["a"] = _series("a", model.a if a is None else a, N, EQ[model.patch], positive=True)
    da = ser["a"][:-1] - ser["a"][1:]
    bad = da >= d
    require(not bad.any(), "a(s) decreasing slower than the travelled distance, a[k] - a[k+1] < s[k+1] - s[k] "
            "(the leading edge recedes slower than the bristles travel: it stays a leading edge)", "9a",
            f"step {int(np.argmax(bad))}" if bad.any() else "")
    if model.theory == "exact":
        pg = 0.5 * (ser["chi_gamma"][1:] * ser["phi"][1:] + ser["chi_gamma"][:-1] * ser["phi"][:-1])
        bad = model.b * np.abs(pg) >= 1
        require(not bad.any(), "b |chi_gamma phi| < 1: the cambering centre outside the patch", "54a/54b",
                f"step {int(np.argmax(bad))}" if bad.any() else "")
    if state is None:
        state = model.state(s=float(s[0]))
        state.a, state.Fz = float(ser["a"][0]), float(ser["Fz"][0])
        if state.a != model.a or state.Fz != model.Fz:
            state = TransientState(state.ux, state.uy, state.sliding, state.s, state.a, state.Fz, None, None,
                                   model.grid_spin)
    else:
        require(isinstance(state, TransientState) and state.ux.shape == model.x0.shape,
                "state a TransientState of the model's grid", "11")
        _check_grid_spin(model, state)
        _check_bound(model, state.ux, state.uy, model.bound(state.a, state.Fz), "initial state (IC (11))", "11")
    snaps = sorted({int(i) for i in snapshots})
    require(all(0 <= i < N for i in snaps), "snapshot indices within s", None, f"{snaps[:5]}")
    require(progress is None or callable(progress), "progress a callable progress(k, total)", None)
    out = np.zeros((4, N))
    out[:, 0] = forces(model, state)
    kept = [state.copy()] if snaps and snaps[0] == 0 else []
    every = max(1, (N - 1) // 100)
    st = state
    for kstep in range(N - 1):
        inp = {k: 0.5 * (ser[k][kstep] + ser[k][kstep + 1]) for k in INPUTS}
        inp["Fz"], inp["a"] = float(ser["Fz"][kstep + 1]), float(ser["a"][kstep + 1])
        st = _step(model, st, float(d[kstep]), inp)
        out[:, kstep + 1] = forces(model, st)
        if snaps and (kstep + 1) in snaps:
            kept.append(st.copy())
        if progress is not None and ((kstep + 1) % every == 0 or kstep + 1 == N - 1):
            progress(kstep + 1, N - 1)
    return TransientResult(s, out[0], out[1], out[2], out[3], kept, st)
