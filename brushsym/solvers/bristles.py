r"""Bristle-by-bristle (Lagrangian) simulation of the classic brush theory.

Along a line :math:`y = \eta` of the patch the classic theory (Sect. 4.1) moves
every bristle with the velocity :math:`\bar{\boldsymbol v}_t = -\hat{\boldsymbol e}_x`,
i.e. at unit speed in the distance from the entrance :math:`\xi` (37), and in
adhesion its deflection grows at the rate (39)

.. math::
    \frac{d\boldsymbol u_t}{ds} = \boldsymbol\sigma(s) + \mathbf A_\varphi(s)
    \begin{bmatrix} x \\ \eta \end{bmatrix} .

:func:`simulate_line` follows a row of bristles spaced by the step
:math:`\Delta s`: at :math:`s = 0` the row fills the line with the deflection of
the IC (41); at each step every bristle moves by :math:`\Delta s` towards the
trailing edge and its deflection is incremented by the integral of the rate
over the step (midpoint rule in :math:`s`, exact in :math:`x` because the rate
is linear in :math:`x`); the bristles that pass the trailing edge leave, and a
new undeformed bristle enters at the leading edge (BC 40).  The bristles
therefore always sit on the grid :math:`\xi_j = j\Delta s`, and for constant
inputs the simulation reproduces (42) there up to rounding.

The ``constraint`` hook is applied to the deflections after every step; the
friction limit (4a)/(43) of Sect. 4.2 is such a constraint
(:func:`brushsym.solvers.sliding.friction_limit`, used by
:func:`brushsym.solvers.sliding.simulate_thin_tyre`).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..errors import require
from ..symbolic.patches import make_patch
from .characteristics import TransportModel

__all__ = ["BristleSnapshot", "simulate_line"]


@dataclasses.dataclass
class BristleSnapshot:
    """The row of bristles on the line :math:`y = \\eta` at travelled distance ``s``.

    Attributes
    ----------
    s : float
        Travelled distance, m.
    eta : float
        Lateral coordinate of the line, m.
    x : ndarray
        Positions of the bristles (decreasing: the first is at the leading edge), m.
    xi : ndarray
        Distance from the entrance :math:`\\xi = x_\\mathscr{L}(\\eta) - x` (37), m.
    ux, uy : ndarray
        Deflections of the bristles, m.
    """

    s: float
    eta: float
    x: np.ndarray
    xi: np.ndarray
    ux: np.ndarray
    uy: np.ndarray

    def at(self, x):
        """Deflection interpolated linearly at positions ``x`` on the line, m."""
        x = np.asarray(x, float)
        order = np.argsort(self.x)
        return (np.interp(x, self.x[order], self.ux[order]),
                np.interp(x, self.x[order], self.uy[order]))


def simulate_line(patch, eta, sigma_x, sigma_y, phi, ds, s_snapshots, ic=None, *, a=None, b=None,
                  constraint=None):
    r"""Lagrangian simulation of the classic theory on the line :math:`y = \eta`.

    Parameters
    ----------
    patch : {"rectangle", "ellipse"} or patch object
        The patch; it must provide ``leading_edge_x(y)`` and ``trailing_edge_x(y)``.
    eta : float
        Lateral coordinate of the line, m (inside the patch).
    sigma_x, sigma_y, phi : float or callable
        Slips (-) and spin (1/m), constant or callables of :math:`s`.
    ds : float
        Step of travelled distance and spacing of the bristles, m.
    s_snapshots : sequence of float
        Travelled distances at which the row is recorded; each is rounded to
        the nearest multiple of ``ds``.
    ic : callable, optional
        ``ic(x, y) -> (ux0, uy0)``, the initial deflection (11) in patch
        coordinates; ``None`` for an undeformed patch.
    a, b : float, optional
        Semiaxes if ``patch`` is given by name.
    constraint : callable, optional
        ``constraint(x, eta, ux, uy, s) -> (ux, uy)`` applied after every step
        (hook for a friction limit, Eq. 43).

    Returns
    -------
    list of BristleSnapshot
        One snapshot per requested distance, in the order given.
    """
    P = make_patch(patch, a, b)
    require(ds > 0 and math.isfinite(ds), "ds > 0 (step of travelled distance)", None, f"ds = {ds!r}")
    model = TransportModel.classic(sigma_x, sigma_y, phi)
    xl = float(P.leading_edge_x(eta))
    xt = float(P.trailing_edge_x(eta))
    require(xl >= xt, "line y = eta crosses the patch", getattr(P, "eq", None), f"eta = {eta!r}")
    length = xl - xt
    targets = [int(round(s / ds)) for s in s_snapshots]
    require(all(t >= 0 for t in targets), "s >= 0 (travelled distance)", "11")

    # the row at s = 0: bristles at xi_j = j ds, deflection from the IC (41)
    nb = int(math.floor(length / ds * (1 + 1e-12))) + 1
    xi = np.arange(nb) * ds
    x = xl - xi
    if ic is None:
        ux, uy = np.zeros(nb), np.zeros(nb)
    else:
        u0 = ic(x, np.full(nb, float(eta)))
        ux = np.array(np.broadcast_to(np.asarray(u0[0], float), (nb,)))
        uy = np.array(np.broadcast_to(np.asarray(u0[1], float), (nb,)))

    out = {}
    if 0 in targets:
        out[0] = (x.copy(), ux.copy(), uy.copy())
    for n in range(1, max(targets, default=0) + 1):
        s_mid = (n - 0.5) * ds
        # deflection increment over the step (39): rate at the midpoint in s and x
        dux, duy = model.deflection_rate(0.0, 0.0, x - ds / 2, float(eta), s_mid)
        ux = ux + dux * ds
        uy = uy + duy * ds
        x = x - ds
        if constraint is not None:
            ux, uy = constraint(x, float(eta), ux, uy, n * ds)
        # bristles past the trailing edge leave, a new one enters undeformed (40)
        keep = (xl - x) <= length * (1 + 1e-12)
        x, ux, uy = x[keep], ux[keep], uy[keep]
        x = np.concatenate([[xl], x])
        ux = np.concatenate([[0.0], ux])
        uy = np.concatenate([[0.0], uy])
        if n in targets:
            out[n] = (x.copy(), ux.copy(), uy.copy())
    return [BristleSnapshot(s=t * ds, eta=float(eta), x=out[t][0], xi=xl - out[t][0],
                            ux=out[t][1], uy=out[t][2]) for t in targets]
