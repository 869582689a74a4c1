r"""Steady forces with limited friction by following bristles through the patch.

An independent check of :func:`brushsym.solvers.friction.steady_state` that shares no code with it:
its own paths, its own time integration and its own quadrature.  Every bristle moves with
the velocity (2a), :math:`\bar{\boldsymbol v}_t = -\hat{\boldsymbol e}_x + \mathbf A_{\varphi_\gamma}\boldsymbol x`:
in the classic theory along the lines :math:`y = \eta` at unit speed, in the exact theory by a
rigid rotation about the cambering centre :math:`(0, 1/\varphi_\gamma)` at the rate
:math:`-\varphi_\gamma` (the characteristic circles (26a)).  A bristle enters undeformed and is
followed to its exit in ``steps`` equal steps :math:`h` of its travel; over each step its
deflection is advanced by the adhesion law (1) with :math:`\bar{\boldsymbol v}_s = 0`,

.. math::
    \boldsymbol u_{j+1} = \Pi_{j+1}\Big(\mathbf R(\chi_\psi\varphi h)\,\boldsymbol u_j
    + h\,\big(\boldsymbol\sigma + \mathbf A_\varphi\boldsymbol x_{j+1/2}\big)\Big),
    \qquad \Pi(\boldsymbol v) = \boldsymbol v\min\Big(1, \frac{\mu q_z}{k\|\boldsymbol v\|}\Big),

(:math:`\mathbf R(\alpha)` the rotation by :math:`\alpha`, the exact flow of the coupling
:math:`\chi_\psi\mathbf A_\varphi\boldsymbol u_t`; :math:`\boldsymbol x_{j+1/2}` the position at
mid-step), then projected onto the friction disc (4a): Moreau's catching-up scheme, first order
in general.  With a general symmetric stiffness :math:`\mathbf K_t` (8) the friction set is the
ellipse :math:`\|\mathbf K_t\boldsymbol u\| \le \mu q_z` and the projection is the implicit
step of the sliding law (5), :math:`\boldsymbol u = \boldsymbol v - h\lambda\mathbf K_t\boldsymbol u/(\mu q_z)`,
i.e. :math:`\boldsymbol u = (\mathbf I + c\mathbf K_t)^{-1}\boldsymbol v` with the :math:`c \ge 0` that
puts it on the bound (found by bisection in the eigenbasis of :math:`\mathbf K_t`).  For constant slips every bristle entering a path repeats the history of the one
before, so once the patch has been crossed the bristles present on a path carry exactly these
values: the steady state.  Forces and moment are sums over the bristles of :math:`k\boldsymbol u_t`
times their area, :math:`d\xi\,d\eta` (classic) or :math:`|\varphi_\gamma|\,r\,dr\,d\varsigma`
(exact; the flow turns each circle of radius :math:`r` at the rate :math:`|\varphi_\gamma|`):
midpoint rule across the paths, trapezoidal rule along them.  The pressure is written here from
its definition and normalised so that the same sum of :math:`q_z` gives :math:`F_z`.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import require
from ..symbolic.patches import half_length

__all__ = ["bristle_steady_forces"]


def _shape(pressure, patch, a, b):
    def parabolic(x, y):
        xl = half_length(patch, a, b, y)
        return np.clip(1 - (x / np.maximum(xl, 1e-300)) ** 2, 0, None)

    def paraboloid(x, y):
        return np.clip(1 - (x / a) ** 2 - (y / b) ** 2, 0, None)

    require(pressure == "parabolic" or (pressure == "paraboloid" and patch == "ellipse"),
            "pressure 'parabolic' (rectangle or ellipse) or 'paraboloid' (ellipse)", None, f"pressure = {pressure!r}")
    return parabolic if pressure == "parabolic" else paraboloid


def _project(vx, vy, bound, kev, Q):
    """u = (I + c K)^-1 v with c >= 0 the smallest that gives |K u| <= bound (K = Q diag(kev) Q^T)."""
    w1 = Q[0, 0] * vx + Q[1, 0] * vy  # Q^T v
    w2 = Q[0, 1] * vx + Q[1, 1] * vy
    k1, k2 = kev

    def tq(c):  # |K u(c)|
        return np.hypot(k1 * w1 / (1 + c * k1), k2 * w2 / (1 + c * k2))

    over = tq(0.0) > bound
    lo = np.zeros_like(vx)
    hi = np.where(over, np.hypot(w1, w2) / np.where(bound > 0, bound, 1e-300), 0.0)
    for _ in range(64):
        mid = 0.5 * (lo + hi)
        big = tq(mid) > bound
        lo = np.where(big, mid, lo)
        hi = np.where(big, hi, mid)
    c = np.where(over, hi, 0.0)
    u1, u2 = w1 / (1 + c * k1), w2 / (1 + c * k2)
    zero = over & (bound <= 0)
    u1, u2 = np.where(zero, 0.0, u1), np.where(zero, 0.0, u2)
    return Q[0, 0] * u1 + Q[0, 1] * u2, Q[1, 0] * u1 + Q[1, 1] * u2


def _paths(theory, patch, a, b, phi_gamma, paths):
    """Entry points, travel lengths and area factors of the paths, and a function giving the
    positions at travelled distances ``s`` (array ``(paths, ...)``)."""
    if theory == "classic" or phi_gamma == 0.0:
        eta = -b + (np.arange(paths) + 0.5) * (2 * b / paths)
        xl = half_length(patch, a, b, eta)

        def pos(s):
            return xl[:, None] - s, np.broadcast_to(eta[:, None], s.shape)
        return 2 * xl, np.full(paths, 2 * b / paths), pos
    Rm = 1.0 / abs(phi_gamma)  # work with the centre above the patch; mirror y at the end
    require(Rm > b, "cambering centre outside the patch: 1/|phi_gamma| > b", "26a", f"1/|phi_gamma| = {Rm!r}")
    if patch == "rectangle":
        rmax = math.hypot(a, Rm + b)
    else:
        require(a > b, "a > b for the ellipse (paths of this simulation)", "65", f"a = {a!r}, b = {b!r}")
        d2 = lambda u: a * a - (a * a - b * b) * u * u - 2 * Rm * b * u + Rm * Rm  # noqa: E731
        us = min(max(-Rm * b / (a * a - b * b), -1.0), 1.0)
        rmax = math.sqrt(max(d2(-1.0), d2(us)))
    rmin = Rm - b
    dr = (rmax - rmin) / paths
    r = rmin + (np.arange(paths) + 0.5) * dr
    # the lower half of the circle, y = Rm - sqrt(r^2 - x^2), meets the patch where xlo <= |x| <= xhi
    if patch == "rectangle":
        xlo = np.sqrt(np.clip(r * r - (Rm + b) ** 2, 0, None))
        xhi = np.minimum(a, np.sqrt(np.clip(r * r - (Rm - b) ** 2, 0, None)))
    else:  # x^2/a^2 + (Rm - w)^2/b^2 <= 1 with x^2 = r^2 - w^2: a quadratic in w
        A2, B1, C0 = 1 / b ** 2 - 1 / a ** 2, -2 * Rm / b ** 2, r * r / a ** 2 + Rm * Rm / b ** 2 - 1
        disc = np.sqrt(np.clip(B1 * B1 - 4 * A2 * C0, 0, None))
        w1, w2 = (-B1 - disc) / (2 * A2), (-B1 + disc) / (2 * A2)
        xlo = np.sqrt(np.clip(r * r - np.minimum(w2, r) ** 2, 0, None))
        xhi = np.sqrt(np.clip(r * r - np.maximum(w1, 0) ** 2, 0, None))
    one = xlo <= 0.0
    # arcs: (radius, x at entry, x at exit); the bristles move towards -x
    R_ = np.concatenate([r[one], r[~one], r[~one]])
    X0 = np.concatenate([xhi[one], xhi[~one], -xlo[~one]])
    X1 = np.concatenate([-xhi[one], xlo[~one], -xhi[~one]])
    ok = X0 > X1
    R_, X0, X1 = R_[ok], X0[ok], X1[ok]
    th0 = np.arcsin(np.clip(X0 / R_, -1, 1))
    length = (th0 - np.arcsin(np.clip(X1 / R_, -1, 1))) * Rm
    sgn = 1.0 if phi_gamma > 0 else -1.0

    def pos(s):
        th = th0[:, None] - s / Rm
        return R_[:, None] * np.sin(th), sgn * (Rm - R_[:, None] * np.cos(th))
    return length, abs(phi_gamma) * R_ * dr, pos


def bristle_steady_forces(theory, patch, sigma_x, sigma_y, phi, chi_gamma=1.0, *, mu, k, Fz, a, b,
                          pressure, steps=400, paths=200):
    """Steady ``(Fx, Fy, Mz)`` (N, N, N m), arrays of the broadcast shape of the slips, by the
    bristle simulation above.  ``k`` a scalar (isotropic) or a symmetric positive definite 2x2
    K_t (N/m^3); ``phi_gamma = chi_gamma phi`` equal at
    every point in the exact theory; ``steps`` steps along each path, ``paths`` lines y = const
    (classic) or circle radii (exact)."""
    require(theory in ("classic", "exact"), "theory is 'classic' or 'exact'", None, f"theory = {theory!r}")
    Kt = np.asarray(k, float)
    if Kt.ndim == 0:
        Kt = np.array([[float(Kt), 0.0], [0.0, float(Kt)]])
    require(Kt.shape == (2, 2) and np.allclose(Kt, Kt.T, rtol=1e-12, atol=0), "K_t a scalar or a symmetric 2x2 matrix",
            "8")
    kev, Q = np.linalg.eigh(Kt)
    require(mu > 0 and kev.min() > 0 and Fz > 0, "mu, Fz > 0 and K_t positive definite", "4")
    iso = Kt[0, 1] == 0.0 and Kt[0, 0] == Kt[1, 1]
    sx, sy, ph, cg = (np.asarray(v, float) for v in np.broadcast_arrays(sigma_x, sigma_y, phi, chi_gamma))
    shape = sx.shape
    sx, sy, ph, cg = (v.reshape(-1) for v in (sx, sy, ph, cg))
    if theory == "classic":
        chi_psi, pg = np.zeros_like(sx), 0.0
    else:
        chi_psi = 1.0 - cg
        pg = float((cg * ph)[0])
        require(np.allclose(cg * ph, pg, rtol=0, atol=1e-14), "phi_gamma equal at every point", "2c")
    q = _shape(pressure, patch, a, b)
    length, across, pos = _paths(theory, patch, a, b, pg, paths)
    h = length / steps
    j = np.arange(steps + 1)
    X, Y = pos(h[:, None] * j)                      # nodes, (arcs, steps + 1)
    Xm, Ym = pos(h[:, None] * (j[:-1] + 0.5))       # mid-steps
    wt = np.full(steps + 1, 1.0)
    wt[[0, -1]] = 0.5
    W = across[:, None] * h[:, None] * wt           # area of each bristle
    qz = q(X, Y)
    qz = qz * (Fz / np.sum(W * qz))
    bound = mu * qz / Kt[0, 0] if iso else mu * qz  # |u| <= bound (isotropic), |K u| <= bound
    P = sx[:, None]
    ux = np.zeros((sx.size, length.size))
    uy = np.zeros_like(ux)
    ang = chi_psi[:, None] * ph[:, None] * h[None]
    c, s_ = np.cos(ang), np.sin(ang)
    Fx = np.zeros(sx.size)
    Fy = np.zeros(sx.size)
    Mz = np.zeros(sx.size)
    for n in range(1, steps + 1):
        vx = c * ux - s_ * uy + h * (P - ph[:, None] * Ym[:, n - 1])
        vy = s_ * ux + c * uy + h * (sy[:, None] + ph[:, None] * Xm[:, n - 1])
        bd = bound[:, n]
        if iso:
            nrm = np.hypot(vx, vy)
            f = np.where(nrm > bd, bd / np.where(nrm > 0, nrm, 1.0), 1.0)
            ux, uy = vx * f, vy * f
        else:
            ux, uy = _project(vx, vy, np.broadcast_to(bd, vx.shape), kev, Q)
        w = W[:, n]
        qx = Kt[0, 0] * ux + Kt[0, 1] * uy
        qy = Kt[1, 0] * ux + Kt[1, 1] * uy
        Fx += qx @ w
        Fy += qy @ w
        Mz += (X[:, n] * qy - Y[:, n] * qx) @ w
    return Fx.reshape(shape), Fy.reshape(shape), Mz.reshape(shape)
