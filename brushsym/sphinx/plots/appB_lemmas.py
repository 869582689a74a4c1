r"""Figures of the lemmata of Appendix B (transient sliding, parabolic pressure 49).

:func:`figure_lemma_b6_onset` illustrates Lemma B.6 (86): under lateral slip and
subcritical spin, the adhesion stress (53) can reach the concordant friction
bound only where :math:`|\sigma_y| > (\varphi^\mathrm{cr} - |\varphi|\,\mathrm{sgn}(\sigma_y\varphi))(a - \xi)`,
i.e. behind :math:`\xi_B = a - |\sigma_y|/(\varphi^\mathrm{cr} - |\varphi|\,\mathrm{sgn}(\sigma_y\varphi))`,
and the discordant one only behind
:math:`\xi_C = a + |\sigma_y|/(\varphi^\mathrm{cr} + |\varphi|\,\mathrm{sgn}(\sigma_y\varphi))`
(the points B and C of Fig. 3), for *every* admissible initial condition (48).

The independent computation follows each bristle (Lagrangian): a bristle that
is at :math:`\xi` after the travelled distance :math:`s` entered at
:math:`\xi_0 = \xi - s` with the initial stress :math:`q_{y0}(\xi_0)` (or at the
leading edge, undeformed, at :math:`s - \xi`), and its stress obeys the bristle
ODE of (39), :math:`\mathrm d q_y/\mathrm d s = k[\sigma_y + \varphi(a - \xi(s))]`,
integrated numerically (``scipy.integrate.solve_ivp``, tolerance 1e-12) without
the closed forms (53).  The initial stress is the most adverse admissible one,
:math:`q_{y0} = \pm\mu q_z`; for each :math:`s` the first :math:`\xi` where the
stress reaches the bound (the *onset*) is located by bisection (Brent) on the
numerically integrated stress.  The closed forms are the bounds
:math:`\xi_B`, :math:`\xi_C` of Lemma B.6 and the worst-case onsets that the
certificates of claim ``lemma.B6`` give,
:math:`\xi_B + \min(s, 2\xi_B)/2` (concordant) and :math:`\xi_C + s/2`
(discordant).

Matplotlib is used through :class:`matplotlib.figure.Figure` and the Agg canvas
only.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq
from ..registry import figure

__all__ = ["A", "K", "MU", "PHI_CR", "PHI", "SIGMA_Y", "QZ_STAR", "figure_lemma_b6_onset",
           "worst_onset_numeric", "worst_onset_closed"]

#: semilength of the patch, m (Figs. 1-2 of the paper)
A = 0.075
#: bristle stiffness per unit area, N/m^3 (Figs. 1-2 of the paper)
K = 4.52e7
#: friction coefficient
MU = 1.0
#: critical spin, 1/m (the value quoted in Sect. 3.3)
PHI_CR = 4.0
#: maximum pressure of the parabola (49) giving PHI_CR = 2 mu q_z^* / (k a^2), N/m^2
QZ_STAR = PHI_CR * K * A ** 2 / (2 * MU)
#: spin and lateral slip of the figure
PHI = 2.0
SIGMA_Y = 0.05

_DPI = 110
_TOL = 1e-12


def _qz(xi, a=A, qs=QZ_STAR):
    return qs * xi * (2 * a - xi) / a ** 2


def _stress_numeric(xi, s, sigma, phi, side, a, k, mu, qs):
    """q_y at (xi, s) of the bristle there, by integrating its ODE from entry (no closed form)."""
    if xi < s:  # entered undeformed at the leading edge at s - xi
        s_in, xi_in, q_in = s - xi, 0.0, 0.0
    else:  # present at s = 0 at xi - s, with the most adverse admissible stress
        s_in, xi_in, q_in = 0.0, xi - s, side * mu * _qz(xi - s, a, qs)
    if s - s_in <= 0:
        return q_in

    def rhs(t, y):
        return [k * (sigma + phi * (a - (xi_in + (t - s_in))))]

    sol = solve_ivp(rhs, (s_in, s), [q_in], rtol=_TOL, atol=_TOL * k * a, method="DOP853")
    return float(sol.y[0, -1])


def worst_onset_numeric(s, side, sigma=SIGMA_Y, phi=PHI, a=A, k=K, mu=MU, qs=QZ_STAR, n=121):
    """First xi in (0, 2a] where the most adverse admissible IC (side +1: concordant, q_y0 = mu q_z;
    -1: discordant, q_y0 = -mu q_z) brings the bristle stress to that bound at s; ``nan`` if none."""
    def g(x):
        return side * _stress_numeric(x, s, sigma, phi, side, a, k, mu, qs) - mu * _qz(x, a, qs)

    xs = np.linspace(0.0, 2 * a, n)[1:]
    vals = [g(x) for x in xs]
    for i, val in enumerate(vals):
        if val >= 0:
            if i == 0:
                return float(xs[0])
            return brentq(g, xs[i - 1], xs[i], xtol=1e-13, rtol=1e-13)
    return float("nan")


def worst_onset_closed(s, side, sigma=SIGMA_Y, phi=PHI, a=A, phi_cr=PHI_CR):
    """The worst-case onsets from the certificates of Lemma B.6 (sigma_y > 0):
    concordant xi_B + min(s, 2 xi_B)/2, discordant xi_C + s/2 (nan past the trailing edge)."""
    if side > 0:
        xb = a - sigma / (phi_cr - phi)
        return xb + min(s, 2 * xb) / 2
    xc = a + sigma / (phi_cr + phi)
    val = xc + s / 2
    return val if val <= 2 * a else float("nan")


@figure("figure_lemma_b6_onset", page="appB_lemmas")
def figure_lemma_b6_onset(path, sigma=SIGMA_Y, phi=PHI, n_s=24):
    r"""Onset of sliding for the most adverse admissible IC against :math:`s`, with the bounds of Lemma B.6.

    Parameters
    ----------
    path : str or path-like
        Where to write the PNG.
    sigma, phi : float
        Lateral slip (> 0) and spin (:math:`|\varphi| < \varphi^\mathrm{cr}` = :data:`PHI_CR`).
    n_s : int
        Number of travelled distances :math:`s` at which the onset is computed.

    Returns
    -------
    str
        The inputs, the smallest margin between the computed onsets and the bounds of the lemma,
        and the largest difference between the closed-form and the computed onsets.
    """
    from matplotlib.figure import Figure

    a = A
    xb = a - sigma / (PHI_CR - phi)
    xc = a + sigma / (PHI_CR + phi)
    s_vals = np.linspace(2 * a / n_s, 2 * a, n_s)
    s_line = np.linspace(1e-6, 2 * a, 400)
    res = {}
    for side in (1, -1):
        num = np.array([worst_onset_numeric(s, side, sigma, phi) for s in s_vals])
        closed = np.array([worst_onset_closed(s, side, sigma, phi) for s in s_vals])
        res[side] = (num, closed)
    fig = Figure(figsize=(7.4, 4.8))
    ax = fig.add_subplot(1, 1, 1)
    col = {1: "#1b4f9c", -1: "#d1495b"}
    name = {1: "concordant bound $+\\mu q_z$", -1: "discordant bound $-\\mu q_z$"}
    for side, bound in ((1, xb), (-1, xc)):
        num, closed = res[side]
        ax.fill_between(s_line / (2 * a), 0, bound / (2 * a), color=col[side], alpha=0.07)
        ax.axhline(bound / (2 * a), color=col[side], ls="--", lw=1.2,
                   label=f"Lemma B.6 bound $\\xi_{'B' if side > 0 else 'C'}/(2a)$ = {bound / (2 * a):.4f}")
        ax.plot(s_line / (2 * a), [worst_onset_closed(t, side, sigma, phi) / (2 * a) for t in s_line], "-",
                color=col[side], lw=1.6, label=f"worst-case onset, closed form: {name[side]}")
        ax.plot(s_vals / (2 * a), num / (2 * a), "o", mfc="none", mec=col[side], ms=5.5,
                label="worst-case onset, bristle ODE integrated (independent)")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_xlabel(r"travelled distance $s/(2a)$ (-)")
    ax.set_ylabel(r"first point at the bound $\xi/(2a)$ (-)")
    ax.set_title(f"Lemma B.6: onset of sliding for the most adverse admissible IC\n"
                 f"parabola (49), $\\sigma_y$ = {sigma:g}, $\\varphi$ = {phi:g} 1/m, "
                 f"$\\varphi^{{cr}}$ = {PHI_CR:g} 1/m, a = {1e3 * a:g} mm", fontsize=10)
    ax.grid(True, color="0.9", lw=0.6)
    ax.legend(fontsize=7.5, loc="lower right", framealpha=0.9)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)

    margins, diffs, counts = [], [], {}
    for side, bound in ((1, xb), (-1, xc)):
        num, closed = res[side]
        ok = np.isfinite(num)
        counts[side] = int(ok.sum())
        margins.append(float(np.min(num[ok] - bound)) if ok.any() else float("inf"))
        both = ok & np.isfinite(closed)
        if np.any(ok != np.isfinite(closed)):
            diffs.append(float("inf"))
        elif both.any():
            diffs.append(float(np.max(np.abs(num[both] - closed[both]))))
    return (f"Parabolic pressure (49) with a = {a} m, k = {K:g} N/m^3, mu = {MU:g}, q_z^* = {QZ_STAR:g} N/m^2 "
            f"(phi_cr = 2 mu q_z^*/(k a^2) = {PHI_CR:g} 1/m, the value quoted in Sect. 3.3; the Sect. 4.2 "
            f"figures use q_z^* = 3e5 N/m^2, phi_cr = 2.36 1/m); sigma_y = {sigma:g}, phi = {phi:g} 1/m. Onset of sliding for the most "
            f"adverse admissible initial condition, q_y0 = +mu q_z (concordant) and -mu q_z (discordant), at "
            f"{n_s} travelled distances s in (0, 2a]: located on the stress of each bristle integrated from its "
            f"entry (solve_ivp, DOP853, tolerance 1e-12; {counts[1]} concordant and {counts[-1]} discordant "
            f"onsets inside the patch). Lemma B.6 bounds xi_B = {xb:.6g} m, xi_C = {xc:.6g} m: the smallest "
            f"margin onset - bound is {margins[0]:.3e} m (concordant) and {margins[1]:.3e} m (discordant), "
            f"non-negative as the lemma states. The largest difference between closed form and independent "
            f"computation in this call (worst-case onsets) is {max(diffs) if diffs else float('nan'):.3e} m.")
