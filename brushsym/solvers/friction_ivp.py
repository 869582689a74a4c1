r"""One characteristic with limited friction by adaptive ODE integration (isotropic stiffness).

An independent check of :mod:`brushsym.solvers.friction`: instead of its fixed-step BDF2
return map, this integrates the *continuous* law of the claim
``friction.sliding_law`` with :func:`scipy.integrate.solve_ivp` (Radau, tight
tolerances) and locates the switches with its event root finder.  The state is
the position :math:`\boldsymbol x` (Eq. 16b, :math:`d\boldsymbol x/d\varsigma = \bar{\boldsymbol v}_t`)
and either the deflection :math:`\boldsymbol u_t` (adhesion, 16c) or the angle
:math:`\theta` of the sliding direction (sliding):

.. math::
    \frac{d\theta}{d\varsigma} = \frac{k\,\hat{\boldsymbol s}^\perp\cdot\boldsymbol f}{\mu q_z}, \qquad
    \lambda = \hat{\boldsymbol s}\cdot\boldsymbol f - \frac{\mu}{k}\frac{dq_z}{d\varsigma},

with :math:`\boldsymbol f = \boldsymbol\sigma + \mathbf A_\varphi(\boldsymbol x + \chi_\psi\boldsymbol u_t)`
and :math:`\boldsymbol u_t = \mu q_z\hat{\boldsymbol s}/k`.  Adhesion ends where
:math:`k\|\boldsymbol u_t\| = \mu q_z` is crossed upwards, sliding where :math:`\lambda`
crosses zero downwards.  The derivative of the pressure along the path is taken by
central differences.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

__all__ = ["characteristic_ivp"]


def characteristic_ivp(x0, y0, length, *, sigma_x, sigma_y, phi, phi_gamma, chi_psi, mu, k, pressure,
                       s_eval, rtol=1e-10, atol=1e-13, end_margin=1e-6):
    """Deflection ``(ux, uy)`` at the travelled distances ``s_eval`` (from the entry point
    ``(x0, y0)`` on the leading edge) along a characteristic of length ``length``.
    ``pressure(x, y)`` is a vectorised callable.  The integration stops at
    ``length (1 - end_margin)`` (the law is singular where :math:`q_z = 0`); later
    points get the value there."""
    s_req = np.asarray(s_eval, float)
    s_end = length * (1 - end_margin)
    s_eval = np.minimum(s_req, s_end)
    sig = np.array([sigma_x, sigma_y], float)
    hq = 1e-7 * max(abs(x0), abs(y0), 1e-3)

    def vel(x, y):
        return -1.0 + phi_gamma * y, -phi_gamma * x

    def q(x, y):
        return float(pressure(np.array(x), np.array(y)))

    def dq(x, y):
        vx, vy = vel(x, y)
        return (q(x + hq * vx, y + hq * vy) - q(x - hq * vx, y - hq * vy)) / (2 * hq)

    def force(x, y, ux, uy):
        return sig[0] - phi * (y + chi_psi * uy), sig[1] + phi * (x + chi_psi * ux)

    def rhs_adh(s, Y):
        x, y, ux, uy = Y
        fx, fy = force(x, y, ux, uy)
        vx, vy = vel(x, y)
        return [vx, vy, fx, fy]

    def u_slide(x, y, th):
        r = mu * max(q(x, y), 0.0) / k
        return r * np.cos(th), r * np.sin(th)

    def lam(x, y, th):
        ux, uy = u_slide(x, y, th)
        fx, fy = force(x, y, ux, uy)
        return np.cos(th) * fx + np.sin(th) * fy - mu / k * dq(x, y)

    def rhs_sl(s, Y):
        x, y, th = Y
        ux, uy = u_slide(x, y, th)
        fx, fy = force(x, y, ux, uy)
        vx, vy = vel(x, y)
        qq = max(q(x, y), 1e-300)
        return [vx, vy, k * (-np.sin(th) * fx + np.cos(th) * fy) / (mu * qq)]

    def ev_bound(s, Y):
        x, y, ux, uy = Y
        return k * np.hypot(ux, uy) - mu * q(x, y)

    ev_bound.terminal, ev_bound.direction = True, 1.0

    def ev_release(s, Y):
        return lam(*Y)

    ev_release.terminal, ev_release.direction = True, -1.0

    out_x = np.zeros_like(s_eval)
    out_y = np.zeros_like(s_eval)
    s, x, y = 0.0, float(x0), float(y0)
    # start: slide at once if the adhesion rate beats the rise of the bound (direction of f)
    fx, fy = force(x, y, 0.0, 0.0)
    th = float(np.arctan2(fy, fx))
    vx, vy = vel(x, y)
    dq0 = (q(x + hq * vx, y + hq * vy) - q(x, y)) / hq  # one-sided: the boundary point
    # where the characteristic enters at q_z = 0 (up to a rounding residue, relative to the pressure a
    # little way in) the bristle slides at once if the adhesion rate beats the rise of the bound; where
    # it enters at q_z > 0 (e.g. through y = +-b of the rectangle) it adheres
    tt = np.linspace(0.0, 0.2 * length, 9)[1:]
    qref = max(q(x + t * vx, y + t * vy) for t in tt)
    sliding = bool(q(x, y) <= 1e-9 * qref and np.hypot(fx, fy) > mu / k * dq0)
    ux = uy = 0.0
    if q(x, y) <= 1e-9 * qref:
        # the law is singular where q_z = 0, and the switch k |u| = mu q_z is degenerate there (both
        # sides 0): step into the patch along the path, in adhesion with u = f s
        s = 1e-9 * length
        x, y = x + s * vx, y + s * vy
        if not sliding:
            ux, uy = fx * s, fy * s
    guard = 0
    while s < s_end and guard < 50:
        guard += 1
        sel = (s_eval >= s) & (s_eval <= s_end)
        if sliding:
            sol = solve_ivp(rhs_sl, (s, s_end), [x, y, th], method="Radau", rtol=rtol, atol=atol,
                            events=ev_release, dense_output=True)
            if np.any(sel) and sol.t.size > 1:  # no dense output if an event ended it at once
                X = sol.sol(s_eval[sel])
                for i, j in enumerate(np.nonzero(sel)[0]):
                    if s_eval[j] <= sol.t[-1]:
                        out_x[j], out_y[j] = u_slide(X[0, i], X[1, i], X[2, i])
            s = sol.t[-1]
            x, y, th = sol.y[:, -1]
            ux, uy = u_slide(x, y, th)
            sliding = False
            s += 1e-12 * length
        else:
            sol = solve_ivp(rhs_adh, (s, s_end), [x, y, ux, uy], method="DOP853", rtol=rtol, atol=atol,
                            events=ev_bound, dense_output=True)
            if np.any(sel) and sol.t.size > 1:  # no dense output if an event ended it at once
                X = sol.sol(s_eval[sel])
                for i, j in enumerate(np.nonzero(sel)[0]):
                    if s_eval[j] <= sol.t[-1]:
                        out_x[j], out_y[j] = X[2, i], X[3, i]
            s = sol.t[-1]
            x, y, ux, uy = sol.y[:, -1]
            th = float(np.arctan2(uy, ux))
            sliding = True
            s += 1e-12 * length
    return out_x, out_y
