r"""Figures of the transient solver with limited friction (:mod:`brushsym.solvers.transient`).

Every figure compares the solver with a reference that does not use it: a generated evaluator of
a verified closed form, the steady march of :mod:`brushsym.solvers.friction`, or the bristle
simulator of :mod:`brushsym.solvers.sliding`; each figure function writes a PNG and returns a
paragraph stating the inputs and the differences measured in that call.  The tyre is that of
Figs. 1-2 (:data:`PAPER`) unless a figure says otherwise.
"""

from __future__ import annotations

import math

import numpy as np

from ...numeric import brushsym_numeric as bn
from ...solvers import friction as fr
from ...solvers import transient as tr
from ...solvers.sliding import parabola, simulate_thin_tyre
from ..registry import figure

__all__ = ["PAPER", "figure_transient_sliding", "figure_transient_adhesion", "figure_transient_convergence",
           "figure_transient_supercritical", "figure_transient_sinusoid", "figure_transient_load_step",
           "figure_transient_zones", "sinusoid_response", "convergence_study"]

#: the tyre of Figs. 1-2: load, semiaxes, friction, stiffness
PAPER = dict(Fz=3000.0, a=0.075, b=0.05, mu=1.0, k=4.52e7)
A, B, K, MU = PAPER["a"], PAPER["b"], PAPER["k"], PAPER["mu"]
#: peak of the parabolic pressure on the row y = 0 of the rectangle, 3 Fz / (8ab)
QS = 3 * PAPER["Fz"] / (8 * A * B)
PCR = 2 * MU * QS / (K * A * A)


def _line(n):
    return tr.TransientModel("classic", "rectangle", grid=(n, 1), **PAPER)


def _cattaneo(s0):
    q = parabola(QS, A)
    return lambda z: np.clip(s0 * np.asarray(z, float), -MU * q(z) / K, MU * q(z) / K)


def _closed(case, xi, s, sy, ph, ic):
    args = [xi, s] + ([sy] if case != "spin" else []) + ([ph] if case != "lateral" else [])
    return getattr(bn, f"sliding_u_{case}")(*args, A, K, MU, QS, lambda z: (ic(z),)).uy


@figure("figure_transient_sliding", page="transient",
        claims=("sliding.lateral_global", "sliding.spin_global", "sliding.combined_global"))
def figure_transient_sliding(path, n=90):
    r"""Figs. 3-5 of the paper from the transient solver (a single row, the thin tyre): the closed
    forms (45) of Sect. 4.2 (lines) and the solver's nodes (markers) for pure lateral slip from
    the opposite-sign state (Fig. 3), from a Cattaneo-like state (Fig. 4) and pure spin from the
    opposite spin (Fig. 5), at :math:`\bar s = 1/3, 2/3`."""
    from matplotlib.figure import Figure

    cases = [("lateral", 0.15, 0.0, _cattaneo(-0.15), "Fig. 3: lateral slip 0.15 from -0.15"),
             ("lateral", 0.03, 0.0, _cattaneo(0.12), "Fig. 4: lateral slip 0.03 from 0.12"),
             ("spin", 0.0, 0.9 * PCR, lambda z: -0.6 * PCR * np.asarray(z) * (2 * A - np.asarray(z)) / 2,
              "Fig. 5: spin 0.9 phi_cr from -0.6 phi_cr")]
    fig = Figure(figsize=(11, 3.8))
    axes = fig.subplots(1, 3)
    worst = 0.0
    M = _line(n)
    xi = A - M.x0[0]
    xf = np.linspace(0, 2 * A, 301)
    q = parabola(QS, A)
    for ax, (case, sy, ph, ic, title) in zip(axes, cases):
        st = M.state(uy=lambda x, y: ic(A - x))
        s = np.arange(n + 1) * (2 * A / n)
        r = tr.simulate(M, s, 0.0, sy, ph, state=st, snapshots=[n // 3, 2 * n // 3])
        ax.plot(xf / (2 * A), 1e-3 * MU * q(xf), "k--", lw=0.8)
        ax.plot(xf / (2 * A), -1e-3 * MU * q(xf), "k--", lw=0.8)
        for sn, col in zip(r.snapshots, ("C0", "C2")):
            cf = _closed(case, xf, sn.s, sy, ph, ic)
            ax.plot(xf / (2 * A), 1e-3 * K * cf, "-", color=col, lw=1.4,
                    label=rf"closed form (45), $\bar s$ = {sn.s / (2 * A):.2f}")
            ax.plot(xi[::3] / (2 * A), 1e-3 * K * sn.uy[0, ::3], "o", ms=3, mfc="none", color="C1")
            worst = max(worst, float(np.max(np.abs(_closed(case, xi, sn.s, sy, ph, ic) - sn.uy[0]))))
        ax.set_title(title, fontsize=9)
        ax.set_xlabel(r"$\xi/(2a)$")
    axes[0].set_ylabel(r"$q_y = k u_y$ (kPa)")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return (f"Thin tyre (one row y = 0 of the rectangle), parabolic pressure q_z^* = {QS:.0f} Pa, a = {A} m, "
            f"k = {K:g} N/m^3, mu = {MU:g}, phi_cr = {PCR:.4f} 1/m; {n} columns, ds = 2a/{n}. Markers: the "
            f"transient solver (every third node); lines: the generated evaluators sliding_u_lateral and "
            f"sliding_u_spin. Largest difference at the nodes in this call: {worst:.2e} m "
            f"({worst / (MU * QS / K):.1e} of mu q_z^*/k): the solver reproduces (45) to rounding.")


@figure("figure_transient_adhesion", page="transient", claims=("classic.transient", "exact.transient_general"))
def figure_transient_adhesion(path, n=40, m=16):
    r"""Full adhesion (:math:`\mu = \infty`) after a step in the inputs from an initial deflection:
    :math:`F_y(s)` of the solver against the quadrature (same grid) of the generated transient
    solutions, classic (42b)/(36) on the rectangle and exact (31)-(36) on the ellipse; after
    :math:`s = 2a` the IC has left the patch (classic) and the forces are the steady closed forms."""
    from matplotlib.figure import Figure

    a, b = 0.05, 0.04
    inp = dict(sigma_x=0.02, sigma_y=-0.03, phi=3.0, chi_gamma=0.5)
    fig = Figure(figsize=(10, 3.8))
    axes = fig.subplots(1, 2)
    lines = []
    for ax, theory, patch in zip(axes, ("classic", "exact"), ("rectangle", "ellipse")):
        if patch == "rectangle":
            ic = lambda x, y: (2e-5 * (a * a - x * x) * (b * b - y * y) / (a * b) ** 2,
                               1e-4 * (a * a - x * x) * (b * b - y * y) / (a * b) ** 2)
        else:
            ic = lambda x, y: (2e-5 * np.clip(1 - (x / a) ** 2 - (y / b) ** 2, 0, None),
                               1e-4 * np.clip(1 - (x / a) ** 2 - (y / b) ** 2, 0, None))
        M = tr.TransientModel(theory, patch, mu=np.inf, k=2e7, a=a, b=b, Fz=3000.0, grid=(n, m))
        ds = 2 * a / n
        s = np.arange(int(2.5 * n) + 1) * ds
        r = tr.simulate(M, s, *inp.values(), state=M.state(*ic(M.x0, M.y0)))
        sel = np.arange(0, s.size, 4)
        w = M.weights(a)
        ref = []
        for si in s[sel]:
            if theory == "classic":
                ux, uy = bn.classic_u_rectangle(M.x0, M.y0, si, 0.02, -0.03, 3.0, a, b, ic)
            else:
                ux, uy = bn.exact_u_ellipse(M.x0, M.y0, si, *inp.values(), a, b, ic)[:2]
            ref.append(float(np.sum(w * 2e7 * uy)))
        ref = np.array(ref)
        err = float(np.max(np.abs(r.Fy[sel] - ref)) / np.max(np.abs(ref)))
        ax.plot(s / (2 * a), r.Fy, "C0-", lw=1.4, label="transient solver")
        ax.plot(s[sel] / (2 * a), ref, "C1o", ms=3.5, mfc="none", label="closed form, same quadrature")
        ax.axvline(1.0, color="0.6", ls=":", lw=0.8)
        ax.set_title(f"{theory} theory, {patch}", fontsize=10)
        ax.set_xlabel(r"$s/(2a)$")
        ax.set_ylabel(r"$F_y$ (N)")
        lines.append(f"{theory} {patch}: largest difference {err:.1e} of the largest |Fy|")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return (f"mu = inf, k = 2e7 N/m^3, a = {a} m, b = {b} m, step to sigma_x = 0.02, sigma_y = -0.03, phi = 3 1/m, "
            f"chi_gamma = 0.5 from an initial deflection vanishing on the boundary; grid {n} x {m}, ds = 2a/{n}. "
            + "; ".join(lines) + ". On the rectangle the classic solver is exact to rounding (the foot of every "
            "node is a node); on the ellipse the exact theory's feet are interpolated.")


def convergence_study(ns=(16, 32, 64)):
    """Errors of the solver against closed forms as the grid is refined (ds = 2a/n, m = n/2 rows):
    (full adhesion, exact ellipse, steady forces of App. A) and (limited friction, classic
    rectangle, brushsym.solvers.friction at n = 512).  Returns dict name -> (ns, relative errors)."""
    a, b = 0.05, 0.04
    inp = (0.02, -0.03, 3.0, 0.5)
    out = {}
    ref = bn.exact_forces_ellipse(*inp, 2e7, a, b)
    e = []
    for n in ns:
        M = tr.TransientModel("exact", "ellipse", mu=np.inf, k=2e7, a=a, b=b, Fz=3000.0, grid=(n, n // 2))
        r = tr.simulate(M, np.arange(int(2.2 * n) + 1) * (2 * a / n), *inp)
        e.append(math.hypot(r.Fx[-1] - ref.Fx, r.Fy[-1] - ref.Fy) / math.hypot(ref.Fx, ref.Fy))
    out["adhesion, exact theory, ellipse"] = (np.array(ns), np.array(e))
    sx, sy = -0.1, 0.05
    reff = fr.steady_forces("classic", "rectangle", sx, sy, 3.33, pressure="parabolic", n=512, m=64, **PAPER)
    e = []
    for n in ns:
        M = tr.TransientModel("classic", "rectangle", grid=(n, max(8, n // 2)), **PAPER)
        r = tr.simulate(M, np.arange(n + 5) * (2 * A / n), sx, sy, 3.33)
        e.append(math.hypot(r.Fx[-1] - reff[0], r.Fy[-1] - reff[1]) / math.hypot(reff[0], reff[1]))
    out["limited friction, classic theory, rectangle"] = (np.array(ns), np.array(e))
    return out


@figure("figure_transient_convergence", page="transient")
def figure_transient_convergence(path):
    """Convergence of the solver as the grid and the step are refined together (ds = 2a/n)."""
    from matplotlib.figure import Figure

    res = convergence_study()
    fig = Figure(figsize=(6, 4.2))
    ax = fig.subplots()
    txt = []
    for (name, (ns, e)), mk in zip(res.items(), "os"):
        slope = -np.polyfit(np.log(ns), np.log(e), 1)[0]
        ax.loglog(ns, e, mk + "-", label=f"{name}: order {slope:.2f}")
        txt.append(f"{name}: relative errors {', '.join(f'{v:.1e}' for v in e)} at n = "
                   f"{', '.join(str(int(v)) for v in ns)} (observed order {slope:.2f})")
    ax.axhline(1e-3, color="0.6", ls=":", lw=0.8)
    ax.set_xlabel("columns n (ds = 2a/n)")
    ax.set_ylabel(r"$\|\Delta F\|/\|F\|$")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return ("Steady forces of a transient run against the closed form of App. A (full adhesion, "
            "k = 2e7 N/m^3, a = 0.05 m, b = 0.04 m, sigma = (0.02, -0.03), phi = 3 1/m, chi_gamma = 0.5; m = n/2 "
            "rows) and against the steady march of brushsym.solvers.friction at 512 steps (Figs. 1-2 tyre, "
            "sigma = (-0.1, 0.05), phi = 3.33 1/m; m = max(8, n/2) rows). " + "; ".join(txt) + ".")


def _supercritical_steady(xi, phi):
    """Steady supercritical spin (claim sliding.supercritical_steady): the concordant bound on
    [0, a], adhesion from it on [a, xi_c], the discordant bound on [xi_c, 2a]."""
    q = parabola(QS, A)(xi)
    xc = A + A * math.sqrt(2 * PCR / (phi + PCR))
    return np.where(xi <= A, MU * q / K, np.where(xi <= xc, MU * QS / K - phi * (xi - A) ** 2 / 2, -MU * q / K)), xc


@figure("figure_transient_supercritical", page="transient", claims=("sliding.supercritical_steady",))
def figure_transient_supercritical(path, ratio=2.0, n=90):
    r"""Super-critical spin :math:`\varphi = 2\varphi^{cr}` from an undeformed tyre, where the
    closed form (45) with (51) of the paper fails (its lemmas need :math:`|\varphi| \le \varphi^{cr}`):
    the solver, the bristle simulator and the closed form, and the steady state of the claim
    ``sliding.supercritical_steady`` (the rear slides on the discordant bound)."""
    from matplotlib.figure import Figure

    from .sect4_2 import closed_form

    phi = ratio * PCR
    M = _line(n)
    ds = 2 * A / n
    s_bars = (0.5, 1.0, 1.5)
    idx = [int(round(sb * n)) for sb in s_bars]
    r = tr.simulate(M, np.arange(max(idx) + 1) * ds, 0.0, 0.0, phi, snapshots=idx)
    sims = simulate_thin_tyre(0.0, phi, parabola(QS, A), MU, K, A, ds, [sb * 2 * A for sb in s_bars])
    f = closed_form("spin", lambda z: 0 * np.asarray(z))
    xi = A - M.x0[0]
    fig = Figure(figsize=(10, 3.8))
    axes = fig.subplots(1, 3)
    d_sim, d_cf = 0.0, 0.0
    for ax, sn, sm, sb in zip(axes, r.snapshots, sims, s_bars):
        u = sn.uy[0]
        us = np.interp(xi, sm.xi, sm.uy)
        cf = f(xi, sn.s, 0.0, phi, A, K, MU, QS)
        d_sim = max(d_sim, float(np.max(np.abs(u - us))))
        d_cf = max(d_cf, float(np.max(np.abs(u - cf))))
        ax.plot(xi / (2 * A), 1e-3 * K * cf, "C3--", lw=1.2, label="closed form (45), (51)")
        ax.plot(xi / (2 * A), 1e-3 * K * u, "C0-", lw=1.6, label="transient solver")
        ax.plot(sm.xi[::4] / (2 * A), 1e-3 * K * sm.uy[::4], "C1o", ms=3, mfc="none", label="bristle simulation")
        ax.set_title(rf"$\bar s$ = {sb:g}", fontsize=10)
        ax.set_xlabel(r"$\xi/(2a)$")
    ust, xc = _supercritical_steady(xi, phi)
    axes[2].plot(xi / (2 * A), 1e-3 * K * ust, "k:", lw=1.5, label="steady (supercritical claim)")
    d_st = float(np.max(np.abs(r.snapshots[-1].uy[0] - ust)))
    axes[0].set_ylabel(r"$q_y = k u_y$ (kPa)")
    axes[0].legend(fontsize=7)
    axes[2].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    B0 = MU * QS / K
    return (f"Pure spin phi = {ratio:g} phi_cr = {phi:.3f} 1/m from an undeformed thin tyre, {n} columns. In "
            f"units of mu q_z^*/k: solver against the bristle simulation {d_sim / B0:.1e} (largest over the three "
            f"distances), solver against the paper's closed form {d_cf / B0:.2f} (it does not hold here); at "
            f"s = 1.5 (2a) solver against the supercritical steady state {d_st / B0:.1e} (xi_c/(2a) = "
            f"{xc / (2 * A):.4f}).")


def sinusoid_response(wavelengths, amplitude, n=24):
    r"""Gain and phase of :math:`F_y` under :math:`\sigma_y = A\sin(2\pi s/\lambda)` (classic theory,
    rectangle with the pressure parabolic in x, Figs. 1-2 tyre, no spin: every row of the patch
    behaves alike, so one row is solved): the first harmonic over the last period, divided by the
    steady force of the same model at the slip amplitude.  The run lasts one period after the
    memory of the patch (2a) and at least two periods.  Returns (gain, phase in degrees)."""
    M = _line(n)
    ds = 2 * A / n
    Fss = tr.simulate(M, np.arange(n + 5) * ds, 0.0, amplitude, 0.0).Fy[-1]
    gains, phases = [], []
    for lam in wavelengths:
        steps = int(math.ceil((lam + max(lam, 4 * A)) / ds))
        s = np.arange(steps + 1) * ds
        r = tr.simulate(M, s, 0.0, amplitude * np.sin(2 * np.pi * s / lam), 0.0)
        last = s >= s[-1] - lam
        th = 2 * np.pi * s[last] / lam
        c1 = np.trapezoid(r.Fy[last] * np.sin(th), th) / np.pi
        c2 = np.trapezoid(r.Fy[last] * np.cos(th), th) / np.pi
        gains.append(math.hypot(c1, c2) / Fss)
        phases.append(math.degrees(math.atan2(c2, c1)))
    return np.array(gains), np.array(phases)


@figure("figure_transient_sinusoid", page="transient")
def figure_transient_sinusoid(path):
    r"""Sinusoidal lateral slip: gain and phase of :math:`F_y` against the wavelength, in the
    linear (small amplitude, adhesion at the front) and the sliding regime, with a first-order
    relaxation model :math:`1/(1 + 2\pi i\,\ell/\lambda)` fitted by its relaxation length."""
    from matplotlib.figure import Figure

    lams = np.array([0.1, 0.2, 0.4, 0.8, 1.6])
    fig = Figure(figsize=(10, 3.8))
    a1, a2 = fig.subplots(1, 2)
    txt = []
    for amp, col in ((0.005, "C0"), (0.05, "C3")):
        g, ph = sinusoid_response(lams, amp)
        # relaxation length fitted to the phase at the longest wavelengths
        ell = float(np.median(lams[-3:] * np.tan(np.radians(-ph[-3:])) / (2 * np.pi)))
        lf = np.geomspace(lams[0], lams[-1], 100)
        model = 1 / (1 + 2j * np.pi * ell / lf)
        a1.semilogx(lams, g, "o-", color=col, label=f"amplitude {amp:g}")
        a1.semilogx(lf, np.abs(model), ":", color=col, lw=1)
        a2.semilogx(lams, ph, "o-", color=col, label=f"amplitude {amp:g} (relaxation {1000 * ell:.0f} mm)")
        a2.semilogx(lf, np.degrees(np.angle(model)), ":", color=col, lw=1)
        txt.append(f"amplitude {amp:g}: gains {', '.join(f'{v:.3f}' for v in g)}, phases "
                   f"{', '.join(f'{v:.1f}' for v in ph)} deg; relaxation length {1000 * ell:.1f} mm")
    a1.set_xlabel(r"wavelength $\lambda$ (m)")
    a1.set_ylabel(r"gain $|F_y|/F_{y,ss}$")
    a2.set_xlabel(r"wavelength $\lambda$ (m)")
    a2.set_ylabel("phase (deg)")
    a1.legend(fontsize=7)
    a2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return (f"Classic theory, rectangle, Figs. 1-2 tyre (a = {A} m, k = {K:g} N/m^3, mu = {MU:g}, parabolic "
            f"pressure; every row alike, one row of 24 columns solved), sigma_y = amplitude sin(2 pi s/lambda), "
            f"first harmonic of Fy over the last period over the steady Fy at the amplitude; wavelengths {', '.join(f'{v:g}' for v in lams)} m. "
            + "; ".join(txt) + ". Dotted: the first-order relaxation model with that length.")


@figure("figure_transient_load_step", page="transient")
def figure_transient_load_step(path, n=40, m=12):
    r"""A step in the load with the contact length (errata: a(s)): :math:`F_z` 3000 -> 4500 N and
    :math:`a = 0.075\sqrt{F_z/3000}` m at :math:`s = 0.3` m, constant slips and spin; the forces move
    to the steady state of the new patch (brushsym.solvers.friction, dotted)."""
    from matplotlib.figure import Figure

    sx, sy, ph = 0.01, 0.02, 2.0
    ds = 2 * A / n
    s = np.arange(int(0.7 / ds) + 1) * ds
    Fz = np.where(s < 0.3, 3000.0, 4500.0)
    a = A * np.sqrt(Fz / 3000.0)
    M = tr.TransientModel("classic", "rectangle", grid=(n, m), **PAPER)
    r = tr.simulate(M, s, sx, sy, ph, Fz=Fz, a=a)
    kw = dict(PAPER)
    ref = []
    for F in (3000.0, 4500.0):
        kw.update(Fz=F, a=A * math.sqrt(F / 3000.0))
        ref.append(fr.steady_forces("classic", "rectangle", sx, sy, ph, pressure="parabolic", n=256, m=m, **kw))
    fig = Figure(figsize=(9, 3.6))
    a1, a2 = fig.subplots(1, 2)
    for ax, v, lab, j in ((a1, r.Fy, r"$F_y$ (N)", 1), (a2, r.Mz, r"$M_z$ (N m)", 2)):
        ax.plot(s, v, "C0-")
        for R, (s0, s1) in zip(ref, ((0, 0.3), (0.3, s[-1]))):
            ax.plot([s0, s1], [R[j], R[j]], "k:", lw=1)
        ax.axvline(0.3, color="0.6", lw=0.8)
        ax.set_xlabel("s (m)")
        ax.set_ylabel(lab)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    i0 = int(np.argmax(s >= 0.3)) - 1
    e0 = abs(r.Fy[i0] - ref[0][1]) / abs(ref[0][1])
    e1 = abs(r.Fy[-1] - ref[1][1]) / abs(ref[1][1])
    return (f"Classic theory, rectangle, parabolic pressure, grid {n} x {m}, sigma = ({sx}, {sy}), phi = {ph} 1/m; "
            f"Fz 3000 -> 4500 N and a 0.075 -> {A * math.sqrt(1.5):.4f} m at s = 0.3 m (the bristles in front of "
            f"the old leading edge enter with u = 0). Fy before the step differs from the steady march by "
            f"{e0:.1e} (relative), at the end from the steady march of the new patch by {e1:.1e}.")


@figure("figure_transient_zones", page="transient")
def figure_transient_zones(path, n=48, m=24):
    r"""Adhesion (light) and sliding (dark) zones in the patch, the deflection (arrows) and the bristle
    trajectories (red) during a
    manoeuvre: exact theory on the ellipse (Figs. 1-2 tyre, paraboloid pressure), lateral slip
    ramped 0 -> 0.1 over 0.3 m with spin 3.33 1/m, chi_gamma = 0.9, then reversed to -0.05."""
    from matplotlib.figure import Figure

    ds = 2 * A / n
    s = np.arange(int(0.6 / ds) + 1) * ds
    sy = np.where(s < 0.3, 0.1 * s / 0.3, -0.05)
    M = tr.TransientModel("exact", "ellipse", grid=(n, m), pressure="paraboloid", **PAPER)
    picks = [int(round(v / ds)) for v in (0.05, 0.15, 0.29, 0.32, 0.36, 0.55)]
    r = tr.simulate(M, s, 0.0, sy, 3.33, 0.9, snapshots=picks)
    fig = Figure(figsize=(11, 6))
    axes = fig.subplots(2, 3).ravel()
    x, y = M.nodes(A)
    from ...symbolic.patches import gauge, half_length

    def paths(pg):
        """Bristle trajectories (16b) from the leading edge: circles about (0, 1/pg)."""
        out = []
        for y0 in np.linspace(-0.8 * B, 0.8 * B, 5):
            x0 = float(half_length("ellipse", A, B, np.array([y0]))[0])
            beta = -np.linspace(0.0, 3 * A, 200)  # forward in s: negative back-traced time
            px, py = tr._backtrace(np.full_like(beta, x0), np.full_like(beta, y0), beta, pg)
            keep = gauge("ellipse", px, py, A, B) <= 1.0 + 1e-9
            out.append((px[keep], py[keep]))
        return out

    for ax, sn, k in zip(axes, r.snapshots, picks):
        for px, py in paths(0.9 * 3.33):
            ax.plot(px, py, color="C3", lw=0.7)
        ax.scatter(x, y, c=np.where(sn.sliding, 0.8, 0.15), cmap="Greys", vmin=0, vmax=1, s=6, marker="s")
        sel = (slice(None, None, 2), slice(None, None, 3))
        ax.quiver(x[sel], y[sel], sn.ux[sel], sn.uy[sel], color="C0", width=0.004)
        ax.set_aspect("equal")
        ax.set_title(f"s = {s[k]:.2f} m, sigma_y = {sy[k]:.3f}, sliding {100 * r.sliding_fraction[k]:.0f} %",
                     fontsize=8)
        ax.set_xticks([])
        ax.set_yticks([])
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    return (f"Exact theory, ellipse, paraboloid pressure, Figs. 1-2 tyre, grid {n} x {m}; grey: sliding nodes, "
            f"white: adhesion; arrows: the deflection; red: bristle trajectories from the leading edge (circles "
            f"about the cambering centre). Sliding fraction at the six distances: "
            + ", ".join(f"{100 * r.sliding_fraction[k]:.1f} %" for k in picks) + "; the bound held at every step "
            "(self-check of the solver).")
