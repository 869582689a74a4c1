r"""Figures of the transient sliding solutions (Sect. 4.2, Figs. 3-5 of the paper) and of where
the closed forms stop holding once a hypothesis of the lemmas is dropped.

Every figure compares the closed form with the bristle-by-bristle simulator
:func:`brushsym.solvers.sliding.simulate_thin_tyre`, which projects each bristle's deflection
onto the friction bound after every step and does not use the closed forms:

* the closed form is the generated evaluator
  :func:`brushsym.numeric.brushsym_numeric.sliding_u_lateral` (``_spin``, ``_combined``) for the
  parabola (49), or :func:`closed_form` (the derived form of the claim
  ``sliding.<case>_global`` of the registry, lambdified) for other pressures and outside the
  hypotheses of the lemmas;
* the markers are the simulated bristles.

The paper gives no parameters for Figs. 3-5; those used here are the module constants: the
patch and stiffness of Figs. 1-2 (:data:`A`, :data:`K`, :data:`MU`) and the peak pressure
:data:`QZ_STAR` = 3 F_z/(8ab) of a parabolic-in-x pressure carrying F_z = 3000 N on the
rectangle of Fig. 1 (b = 0.05 m); the slips and the initial conditions are stated by each
figure.  Each figure function writes a PNG and returns a paragraph stating the inputs and the
largest difference between closed form and simulator measured in that call.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import sympy as sp

from ...solvers.sliding import parabola, simulate_thin_tyre
from ...symbolic import symbols as S
from ..registry import figure

__all__ = ["A", "K", "MU", "QZ_STAR", "N_BRISTLES", "dip_pressure",
           "figure_sliding_fig3", "figure_sliding_fig4", "figure_sliding_fig5",
           "figure_sliding_hypotheses", "disagreement_spin", "disagreement_dip", "closed_form"]

#: semilength of the patch, m (Figs. 1-2)
A = 0.075
#: bristle stiffness, N/m^3 (Figs. 1-2)
K = 4.52e7
#: friction coefficient (Figs. 1-2)
MU = 1.0
#: peak pressure of the parabola (49), N/m^2: 3 F_z / (8 a b) with F_z = 3000 N, b = 0.05 m
QZ_STAR = 3 * 3000 / (8 * 0.075 * 0.05)
#: bristles along the patch in the simulations of Figs. 3-5
N_BRISTLES = 120


def _qz():
    return parabola(QZ_STAR, A)


def phi_cr():
    """2 mu q_z^* / (k a^2), 1/m."""
    return 2 * MU * QZ_STAR / (K * A * A)


def dip_pressure(depth, a=A, qz_star=QZ_STAR):
    r"""A pressure with a central dip, :math:`q_z^*\xi(2a-\xi)/a^2\,(1 - d\sin^2(\pi\xi/2a))`:
    the parabola (49) for ``depth`` d = 0, concave up to the depth :func:`dip_concave_limit`
    (about 0.288), not concave beyond."""
    L = 2 * a

    def q(z):
        z = np.asarray(z, float)
        return qz_star / a ** 2 * z * (L - z) * (1 - depth * np.sin(np.pi * z / L) ** 2)
    return q


def dip_concave_limit(a=A):
    """The largest dip depth for which :func:`dip_pressure` is concave (numerically, from the
    second differences on a fine grid)."""
    z = np.linspace(0, 2 * a, 4001)

    def concave(d):
        return np.max(np.diff(dip_pressure(d, a, 1.0)(z), 2)) <= 1e-15

    lo, hi = 0.0, 1.0
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if concave(mid) else (lo, mid)
    return lo


def _kernel(case):
    from ...numeric import brushsym_numeric as bn
    return getattr(bn, f"sliding_u_{case}")


def _closed(case, xi, s, sy, phi, ic):
    args = [xi, s] + ([sy] if case != "spin" else []) + ([phi] if case != "lateral" else [])
    return _kernel(case)(*args, A, K, MU, QZ_STAR, lambda z: (ic(z),)).uy


def cattaneo_ic(sigma0):
    """The bounded steady state of an earlier lateral slip sigma0 (adhesion, then sliding)."""
    q = _qz()
    return lambda z: np.clip(sigma0 * np.asarray(z, float), -MU * q(z) / K, MU * q(z) / K)


def _panel(ax, case, sy, phi, ic, s, n=N_BRISTLES, title=""):
    q = _qz()
    xi = np.linspace(0, 2 * A, 401)
    sn = simulate_thin_tyre(sy, phi, q, MU, K, A, 2 * A / n, [s], ic)[0]
    cf = _closed(case, xi, s, sy, phi, ic)
    err = np.max(np.abs(_closed(case, sn.xi, sn.s, sy, phi, ic) - sn.uy))
    kq = 1e-3 * K
    ax.plot(xi / (2 * A), MU * q(xi) * 1e-3, "k--", lw=0.9, label=r"$\pm\mu q_z$")
    ax.plot(xi / (2 * A), -MU * q(xi) * 1e-3, "k--", lw=0.9)
    ax.plot(xi / (2 * A), kq * cf, "C0-", lw=1.6, label="closed form (45)")
    step = max(1, len(sn.xi) // 30)
    sl = sn.sliding
    ax.plot(sn.xi[::step] / (2 * A), kq * sn.uy[::step], "o", ms=3.5, mfc="none", color="C1",
            label="bristle simulation")
    if sl.any():
        ax.plot(sn.xi[sl][::max(1, step // 2)] / (2 * A), kq * sn.uy[sl][::max(1, step // 2)], ".",
                ms=3, color="C3", label="simulated bristles sliding")
    if 0 < s < 2 * A:
        ax.axvline(s / (2 * A), color="0.6", lw=0.8, ls=":")
    ax.set_xlabel(r"$\bar\xi = \xi/(2a)$")
    ax.set_ylabel(r"$q_y = k u_y$ (kPa)")
    ax.set_title(title or rf"$\bar s = {s / (2 * A):.3g}$", fontsize=10)
    return err, sn


@figure("figure_sliding_fig3", page="sect4_2")
def figure_sliding_fig3(path, sigma_y=0.15, sigma0=-0.15, n=N_BRISTLES):
    r"""Fig. 3: the transient of pure lateral slip at :math:`\bar s = s/(2a) = 1/3` from an
    initial condition of the opposite sign, with the points B and C where the slopes of the
    friction bounds :math:`\pm\mu\,\partial q_z/\partial\xi` equal the slope :math:`k\sigma_y` of the
    shear stress (Lemma B.1: the stress may exceed the positive bound only right of B, the
    negative bound only right of C).  For the parabola (49): :math:`\xi_{B,C} = a \mp
    \sigma_y/\varphi^{cr}`."""
    from matplotlib.figure import Figure

    s = 2 * A / 3
    ic = cattaneo_ic(sigma0)
    q = _qz()
    fig = Figure(figsize=(7.6, 4.8))
    ax = fig.subplots()
    err, sn = _panel(ax, "lateral", sigma_y, 0.0, ic, s, n)
    xb, xc = A - sigma_y / phi_cr(), A + sigma_y / phi_cr()
    # check the slopes at B and C numerically (central differences of the pressure)
    h = 1e-7
    slope_b = MU * (q(xb + h) - q(xb - h)) / (2 * h)
    slope_c = -MU * (q(xc + h) - q(xc - h)) / (2 * h)
    for lab, xx, sgn in (("B", xb, 1), ("C", xc, -1)):
        ax.plot([xx / (2 * A)], [sgn * MU * q(xx) * 1e-3], "ks", ms=6)
        ax.annotate(lab, (xx / (2 * A), sgn * MU * q(xx) * 1e-3), xytext=(6, 6 * sgn),
                    textcoords="offset points", fontsize=11)
        ax.plot(np.array([xx - 0.03, xx + 0.03]) / (2 * A),
                1e-3 * (sgn * MU * q(xx) + K * sigma_y * np.array([-0.03, 0.03])), "k-", lw=0.6)
    ax.plot(sn.xi / (2 * A), 1e-3 * K * ic(sn.xi), color="0.5", lw=0.9, label=r"initial $k u_{y0}$")
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    rel = max(abs(slope_b - K * sigma_y), abs(slope_c - K * sigma_y)) / (K * sigma_y)
    # where the simulated stress is beyond a bound, it is right of B (positive) / C (negative)
    pos = sn.uy >= MU * q(sn.xi) / K * (1 - 1e-12)
    neg = sn.uy <= -MU * q(sn.xi) / K * (1 - 1e-12)
    inner = (sn.xi > 0) & (sn.xi < 2 * A)
    ok_b = bool(np.all(sn.xi[pos & inner] > xb)) if (pos & inner).any() else True
    ok_c = bool(np.all(sn.xi[neg & inner] > xc)) if (neg & inner).any() else True
    return (f"Pure lateral slip sigma_y = {sigma_y:g} at s/(2a) = 1/3 from the bounded steady state "
            f"of sigma_y0 = {sigma0:g} (opposite sign); parabola (49) with q_z^* = {QZ_STAR:.0f} Pa, "
            f"a = {A} m, k = {K:g} N/m^3, mu = {MU:g}; {n} simulated bristles. B at xi/(2a) = "
            f"{xb / (2 * A):.4f}, C at {xc / (2 * A):.4f} (xi = a -+ sigma_y/phi_cr, phi_cr = "
            f"{phi_cr():.4f} 1/m); there the slope of the bound equals k sigma_y to "
            f"{rel:.1e} (relative). Simulated bristles on the positive bound lie right of B: "
            f"{ok_b}; on the negative bound right of C: {ok_c}. The largest difference between "
            f"closed form and simulation in this call is {err:.2e} m.")


def _four(path, case, sy, phi, ic, text, n=N_BRISTLES):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(10.5, 7.2))
    axes = fig.subplots(2, 2).ravel()
    worst = 0.0
    for ax, sb, lab in zip(axes, (0.0, 1 / 3, 2 / 3, 1.0), "abcd"):
        err, _ = _panel(ax, case, sy, phi, ic, 2 * A * sb, n,
                        title=rf"({lab}) $\bar s = {sb:.3g}$")
        worst = max(worst, err)
    axes[0].legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return (text + f"; {n} simulated bristles. The largest difference between closed form and "
            f"simulation in this call is {worst:.2e} m.")


@figure("figure_sliding_fig4", page="sect4_2")
def figure_sliding_fig4(path, sigma_y=0.03, sigma0=0.12, n=N_BRISTLES):
    r"""Fig. 4: transient of the lateral shear stress after a step to the lateral slip
    ``sigma_y``, from the Cattaneo-like distribution left by an earlier, larger slip ``sigma0``
    (adhesion at the front, sliding at the rear), at :math:`\bar s = 0, 1/3, 2/3, 1`."""
    return _four(path, "lateral", sigma_y, 0.0, cattaneo_ic(sigma0),
                 f"Pure lateral slip sigma_y = {sigma_y:g} from the bounded steady state of "
                 f"sigma_y0 = {sigma0:g}; parabola (49), q_z^* = {QZ_STAR:.0f} Pa, a = {A} m, "
                 f"k = {K:g} N/m^3, mu = {MU:g}", n)


@figure("figure_sliding_fig5", page="sect4_2")
def figure_sliding_fig5(path, ratio=0.9, ratio0=-0.6, n=N_BRISTLES):
    r"""Fig. 5: transient of the lateral shear stress after a step to the spin
    :math:`\varphi = ` ``ratio`` :math:`\varphi^{cr}`, from the steady state of the opposite spin
    ``ratio0`` :math:`\varphi^{cr}` (full adhesion), at :math:`\bar s = 0, 1/3, 2/3, 1`."""
    pc = phi_cr()
    phi0 = ratio0 * pc

    def ic(z):
        z = np.asarray(z, float)
        return phi0 * z * (2 * A - z) / 2
    return _four(path, "spin", 0.0, ratio * pc, ic,
                 f"Pure spin phi = {ratio:g} phi_cr = {ratio * pc:.4f} 1/m from the steady state of "
                 f"phi0 = {ratio0:g} phi_cr; parabola (49), q_z^* = {QZ_STAR:.0f} Pa, a = {A} m, "
                 f"k = {K:g} N/m^3, mu = {MU:g}, phi_cr = {pc:.4f} 1/m", n)


# ------------------------------------------------------------------ hypotheses dropped
@cache
def _global_solution(case, general_pressure):
    """The derived form of the claim ``sliding.<case>_global`` (the global solution (45) in
    (xi, s)), read from the registry and lambdified once, with the IC (and for pure lateral slip
    with ``general_pressure`` the pressure) as function arguments.  The IC enters the claim as
    the undefined function u_y0 of xi - s; the pressure of pure lateral slip as the undefined
    q_z(xi, eta), replaced otherwise by the parabola (49) of the claim ``sliding.spin_global``."""
    from brushsym.verification.claims import REGISTRY

    body = REGISTRY.get(f"sliding.{case}_global").build()
    ic_user, qz_user = sp.Function("ic_user"), sp.Function("qz_user")
    swap = {f: ic_user(f.args[0]) for f in body.derived.atoms(sp.core.function.AppliedUndef)
            if f.func == S.u_y0}
    u = body.derived.xreplace(swap)
    if case == "lateral":
        q = body.extra["q"]
        u = u.subs(q, qz_user(S.xi) if general_pressure
                   else REGISTRY.get("sliding.spin_global").build().extra["q"])
    return sp.lambdify([ic_user, qz_user, S.xi, S.s, S.sigma_y, S.phi, S.a, S.k, S.mu, S.qz_star], u,
                       modules="numpy")


def closed_form(case, ic, qz_fn=None):
    """NumPy function ``f(xi, s, sigma_y, phi, a, k, mu, qz_star)`` of the global solution (45)
    of ``case`` ("lateral", "spin", "combined"), with the IC ``ic(xi)`` and, for pure lateral
    slip, any pressure ``qz_fn(xi)`` (default: the parabola 49); it checks nothing (it serves
    the evaluation outside the lemmas' hypotheses)."""
    f = _global_solution(case, qz_fn is not None and case == "lateral")

    def ic_array(z):
        return np.asarray(ic(np.asarray(z, float)), float)

    def qz_array(z):
        return np.asarray(qz_fn(np.asarray(z, float)), float)

    def evaluate(xi, s, sigma_y=0.0, phi=0.0, a=1.0, k=1.0, mu=1.0, qz_star=1.0):
        xi = np.asarray(xi, float)
        with np.errstate(all="ignore"):  # every branch of a Piecewise is evaluated
            return np.broadcast_to(f(ic_array, qz_array, xi, s, sigma_y, phi, a, k, mu, qz_star),
                                   xi.shape)

    return evaluate


def disagreement_spin(ratios, s_bars, n=80):
    r"""Largest :math:`|u_{closed} - u_{sim}|/(\mu q_z^*/k)` over the patch for pure spin
    :math:`\varphi = r\varphi^{cr}` from an undeformed patch, per ratio (rows) and travelled
    distance :math:`\bar s` (columns).  The closed form is (45) with (51), applied also where
    its lemmas do not hold (:math:`|\varphi| > \varphi^{cr}`)."""
    q = _qz()
    out = np.zeros((len(ratios), len(s_bars)))
    f = closed_form("spin", lambda z: 0 * np.asarray(z))
    for i, r in enumerate(ratios):
        phi = r * phi_cr()
        snaps = simulate_thin_tyre(0.0, phi, q, MU, K, A, 2 * A / n, [2 * A * sb for sb in s_bars])
        for j, sn in enumerate(snaps):
            out[i, j] = np.max(np.abs(f(sn.xi, sn.s, 0.0, phi, A, K, MU, QZ_STAR) - sn.uy))
    return out / (MU * QZ_STAR / K)


def disagreement_dip(depths, sigmas, s_bar=1.25, n=80):
    """The same for pure lateral slip with the pressure :func:`dip_pressure` (rows: depth,
    columns: slip), from an undeformed patch, at ``s_bar``."""
    out = np.zeros((len(depths), len(sigmas)))
    for i, d in enumerate(depths):
        q = dip_pressure(d)
        f = closed_form("lateral", lambda z: 0 * np.asarray(z), q)
        for j, sy in enumerate(sigmas):
            sn = simulate_thin_tyre(sy, 0.0, q, MU, K, A, 2 * A / n, [2 * A * s_bar])[0]
            out[i, j] = np.max(np.abs(f(sn.xi, sn.s, sy, 0.0, A, K, MU, QZ_STAR) - sn.uy))
    return out / (MU * QZ_STAR / K)


@figure("figure_sliding_hypotheses", page="sect4_2", claims=('sliding.spin_global', 'sliding.lateral_global'))
def figure_sliding_hypotheses(path, n=80):
    r"""Where the closed form (45) stops agreeing with the simulator: (left) pure spin against
    :math:`\varphi/\varphi^{cr}` and :math:`\bar s` (Lemmata B.3-B.5 need
    :math:`|\varphi| \le \varphi^{cr}`); (right) pure lateral slip with a pressure whose central dip
    makes it non-concave past a depth (Lemmata B.1-B.2 need concavity), against the depth and
    :math:`\sigma_y`, at :math:`\bar s = 1.25` (steady state)."""
    from matplotlib.colors import LogNorm
    from matplotlib.figure import Figure

    ratios = np.linspace(0.0, 2.5, 26)
    s_bars = np.linspace(0.0, 1.5, 31)
    E1 = disagreement_spin(ratios, s_bars, n)
    depths = np.linspace(0.0, 0.95, 14)
    sigmas = np.geomspace(0.003, 0.3, 15)
    E2 = disagreement_dip(depths, sigmas, 1.25, n)
    dlim = dip_concave_limit()
    floor = 1e-16
    fig = Figure(figsize=(11.5, 4.6))
    ax1, ax2 = fig.subplots(1, 2)
    norm = LogNorm(vmin=1e-6, vmax=1.0)
    m1 = ax1.pcolormesh(s_bars, ratios, np.maximum(E1, floor), norm=norm, shading="nearest",
                        cmap="viridis")
    ax1.axhline(1.0, color="w", ls="--", lw=1)
    ax1.text(0.02, 1.04, r"$|\varphi| = \varphi^{cr}$", color="w", fontsize=9)
    ax1.set_xlabel(r"$\bar s = s/(2a)$")
    ax1.set_ylabel(r"$\varphi / \varphi^{cr}$")
    ax1.set_title("pure spin, undeformed start", fontsize=10)
    m2 = ax2.pcolormesh(sigmas, depths, np.maximum(E2, floor), norm=norm, shading="nearest",
                        cmap="viridis")
    ax2.set_xscale("log")
    ax2.axhline(dlim, color="w", ls="--", lw=1)
    ax2.text(sigmas[0] * 1.1, dlim + 0.02, "non-concave above", color="w", fontsize=9)
    ax2.set_xlabel(r"$\sigma_y$")
    ax2.set_ylabel("depth of the pressure dip d")
    ax2.set_title(r"pure lateral slip, $q_z \propto \xi(2a-\xi)(1 - d\,\sin^2(\pi\xi/2a))$",
                  fontsize=10)
    fig.colorbar(m2, ax=[ax1, ax2], label=r"max $|u_{closed} - u_{sim}| / (\mu q_z^*/k)$")
    fig.savefig(path, dpi=100)
    inside1 = E1[ratios <= 1.0].max()
    outside1 = E1[ratios >= 1.1][:, s_bars >= 1.0].min()
    inside2 = E2[depths <= dlim].max()
    outside2 = E2[depths > dlim].max()
    return (f"Parabola (49) with q_z^* = {QZ_STAR:.0f} Pa, a = {A} m, k = {K:g} N/m^3, mu = {MU:g} "
            f"(phi_cr = {phi_cr():.4f} 1/m); {n} simulated bristles per run, "
            f"{E1.size + E2.size} comparisons. Within the hypotheses (|phi| <= phi_cr; concave "
            f"pressure, dip depth <= {dlim:.3f}) the largest relative difference between closed "
            f"form and simulation in this call is {max(inside1, inside2):.1e}; for |phi| >= 1.1 "
            f"phi_cr in the steady state (s/(2a) >= 1) it is at least {outside1:.2f}; for the "
            f"non-concave pressures it reaches {outside2:.2f} (it vanishes where no bristle "
            f"re-adheres, e.g. at slips large enough for full sliding).")
