r"""Bristle-by-bristle simulation of the classic theory with limited friction.

Each bristle is followed through the patch (:func:`brushsym.solvers.bristles.simulate_line`):
it is transported at unit speed in :math:`\xi`, its deflection grows at the adhesion
rate (39) over a step, and then the friction limit is applied: the deflection is
projected onto the disc :math:`k\|\boldsymbol u_t\| \le \mu q_z` of (4a)
(:func:`friction_limit`, the ``constraint`` hook of ``simulate_line``),

.. math::
    \boldsymbol u_{n+1} = \Pi_{n+1}\Big(\boldsymbol u_n + \int_{s_n}^{s_{n+1}}
    \big(\boldsymbol\sigma + \mathbf A_\varphi \boldsymbol x\big)\,ds\Big),
    \qquad \Pi(\boldsymbol v) = \boldsymbol v\,\min\Big(1, \frac{\mu q_z}{k\|\boldsymbol v\|}\Big).

This is Moreau's catching-up scheme for the friction law (4)-(5): a bristle whose
adhesion increment would take it past the bound stays on the bound with
:math:`\boldsymbol u_t = (\mu/k) q_z \hat{\boldsymbol s}_t` (43), the micro-sliding velocity
:math:`\bar{\boldsymbol v}_s = d\boldsymbol u_t/ds - (\boldsymbol\sigma + \mathbf A_\varphi
\boldsymbol x)` pointing against :math:`\boldsymbol u_t` (the sliding direction (5)); a bristle
the bound would leave behind re-adheres.  Nothing here uses the closed forms of
Sect. 4.2 or their lemmas: it is the reference they are checked against, for any
pressure, concave or not, and any spin, critical or not.

**Accuracy** (the one statement of it; the tests in ``tests/symbolic/test_sliding.py`` and
``tests/solvers/test_sliding_sim.py`` measure each case):

* *Exact on the grid* (to rounding): the bristle values when no bristle re-adheres and the
  slips are constant, the cases of the closed forms (45) inside the hypotheses of their lemmata.
  The adhesion increment over a step is integrated exactly and, a sliding bristle staying on
  the bound (Lemmata B.2, B.5, B.7), each projection returns the closed form's value.
* *Second order* in the step: the bristle values on the grid with re-adhesion between grid
  points (the supercritical steady state against its exact solution) or with a slip varying in
  time (self-convergence), measured slopes 1.8-2.2.  The catching-up scheme itself guarantees
  only first order in general; second is what these cases measure.
* *First order*: the output between bristles, ``ThinTyreSnapshot.at`` (linear
  interpolation), across a kink of the deflection (a sliding edge, where the slope jumps);
  second order on smooth stretches.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..errors import require
from .bristles import simulate_line
from ..symbolic.patches import RectanglePatch

__all__ = ["friction_limit", "simulate_thin_tyre", "ThinTyreSnapshot", "parabola"]


def parabola(qz_star, a):
    """The parabolic pressure (49) as a function of :math:`\\xi` (N/m^2)."""
    def q(xi):
        xi = np.asarray(xi, float)
        return qz_star / a ** 2 * xi * (2 * a - xi)
    return q


def friction_limit(qz_of_xi, mu, k, x_leading):
    r"""The ``constraint`` hook of :func:`~brushsym.solvers.bristles.simulate_line` enforcing
    :math:`k\|\boldsymbol u_t\| \le \mu q_z(\xi)`, :math:`\xi = x_\mathscr{L} - x` (37), by
    projection onto the disc (radial return).  Returns ``constraint(x, eta, ux, uy, s)``."""
    require(mu > 0, "mu > 0 (friction coefficient)", "4")
    require(k > 0, "k > 0 (bristle stiffness)", "8")

    def constraint(x, eta, ux, uy, s):
        bound = mu * np.maximum(np.asarray(qz_of_xi(x_leading - x), float), 0.0) / k
        norm = np.hypot(ux, uy)
        over = norm > bound
        scale = np.ones_like(norm)
        scale[over] = np.where(norm[over] > 0, bound[over] / np.where(norm[over] > 0, norm[over], 1), 0)
        return ux * scale, uy * scale

    return constraint


@dataclasses.dataclass
class ThinTyreSnapshot:
    """The bristles of the thin tyre (eta = 0) at travelled distance ``s``.

    ``xi`` are the distances from the leading edge (increasing), ``uy`` the lateral
    deflections, ``sliding`` whether the friction limit was active on the last step."""

    s: float
    xi: np.ndarray
    uy: np.ndarray
    sliding: np.ndarray

    def at(self, xi):
        """Lateral deflection interpolated linearly at ``xi``."""
        return np.interp(np.asarray(xi, float), self.xi, self.uy)


def simulate_thin_tyre(sigma_y, phi, qz, mu, k, a, ds, s_snapshots, ic=None):
    r"""Lateral deflection of the thin tyre (:math:`0 \le \xi \le 2a`, Sect. 4.2.2) with limited
    friction, bristle by bristle.

    Parameters
    ----------
    sigma_y, phi : float or callable of s
        Lateral slip (-) and spin (1/m).
    qz : callable
        Pressure :math:`q_z(\xi)`, N/m^2 (any shape; negative values count as 0).
    mu, k, a : float
        Friction coefficient, bristle stiffness (N/m^3), semilength (m).
    ds : float
        Step of travelled distance and spacing of the bristles, m.
    s_snapshots : sequence of float
        Travelled distances recorded (rounded to multiples of ``ds``).
    ic : callable, optional
        ``ic(xi) -> uy0``, the initial lateral deflection (41); ``None``: undeformed.
        It must satisfy the friction limit (48); this is checked at 257 equally spaced points
        (:class:`~brushsym.errors.InputError` naming Eq. 48 otherwise).

    Returns
    -------
    list of ThinTyreSnapshot
    """
    require(a > 0 and math.isfinite(a), "a > 0 (semilength of the patch)", "49", f"a = {a!r}")
    patch = RectanglePatch(a, a)  # the centre line eta = 0 of any patch with x_L = a
    if ic is not None:
        xi0 = np.linspace(0.0, 2 * a, 257)
        u0 = np.asarray(ic(xi0), float)
        bound = mu * np.maximum(np.asarray(qz(xi0), float), 0.0) / k
        bad = np.abs(u0) > bound * (1 + 1e-9) + 1e-15
        require(not bad.any(), "admissible initial condition k |u_y0| <= mu q_z", "48",
                f"at xi = {xi0[bad][0]:.6g} if any" if bad.any() else "")
        ic2 = (lambda x, y: (np.zeros_like(x), np.asarray(ic(a - x), float)))
    else:
        ic2 = None
    limit = friction_limit(qz, mu, k, a)
    wanted = {int(round(s / ds)) for s in s_snapshots}
    active = {}

    def constraint(x, eta, ux, uy, s):
        ux2, uy2 = limit(x, eta, ux, uy, s)
        n = int(round(s / ds))
        if n in wanted:
            active[n] = uy2 != uy
        return ux2, uy2

    snaps = simulate_line(patch, 0.0, 0.0, sigma_y, phi, ds, s_snapshots, ic2, constraint=constraint)
    out = []
    for sn in snaps:
        n = round(sn.s / ds)
        order = np.argsort(sn.xi)
        sl = np.zeros(sn.xi.shape, bool)
        if n in active:
            # the first bristle entered after the limit was applied; those past the
            # trailing edge (the last ones) have left
            sl[1:] = active[n][: len(sn.xi) - 1]
        out.append(ThinTyreSnapshot(s=sn.s, xi=sn.xi[order], uy=sn.uy[order], sliding=sl[order]))
    return out
