r"""Figures of the steady state with limited friction (Figs. 1-2 of the paper and their validation).

Every force shown comes from :func:`brushsym.solvers.friction.steady_state`; each
figure function writes a PNG and returns a paragraph with the parameters and
the validation numbers of that very computation.  Matplotlib is used through
:class:`matplotlib.figure.Figure` and the Agg canvas only.
"""

from __future__ import annotations

import importlib
import time

import numpy as np

from ...solvers import friction as fr
from ..registry import figure

__all__ = [
    "PAPER", "SIGMA_Y_FAMILY", "SIGMA_X_RANGE", "PRESSURE_OF_PATCH", "FIGURE_LINES",
    "OVERLAY_POINTS", "OVERLAY_RESOLUTION", "gough_family", "overlay_check", "figure_friction_gough_rectangle", "figure_friction_gough_ellipse",
    "figure_friction_validation", "figure_friction_convergence", "convergence_study", "accuracy_study",
    "figure_friction_accuracy", "ACCURACY_REFERENCE",
]

#: parameters of Figs. 1-2 (Sect. 3.3): spin, camber ratio, load, semiaxes, friction, stiffness
PAPER = dict(phi=3.33, chi_gamma=0.9, Fz=3000.0, a=0.075, b=0.05, mu=1.0, k=4.52e7)
#: lateral slips of the families (the paper does not list them)
SIGMA_Y_FAMILY = (0.01, 0.03, 0.06, 0.12)
#: longitudinal slip range of the families
SIGMA_X_RANGE = (-0.3, 0.3)
#: pressure used for each patch (see the docs page for why)
PRESSURE_OF_PATCH = {"rectangle": "parabolic", "ellipse": "paraboloid"}
#: characteristics used for the figures: more than the defaults, whose discretisation error in Mz
#: would show as wiggles in the moment curves (errors of the defaults: the convergence figure)
FIGURE_LINES = {("classic", "rectangle"): 48, ("classic", "ellipse"): 48,
                ("exact", "rectangle"): 128, ("exact", "ellipse"): 48}
#: operating points of the bristle-simulation markers on Figs. 1-2: (index of the sigma_y family,
#: sigma_x, on the sigma_x grid of the curves)
OVERLAY_POINTS = ((0, -0.2), (1, 0.1), (2, -0.05), (3, 0.25))
#: steps along each path and paths across the patch of the bristle simulation of the markers
OVERLAY_RESOLUTION = dict(steps=1600, paths=400)


def _steady(*args, **kw):
    """:func:`brushsym.solvers.friction.steady_state` without the error estimate (the figures compare
    against independent references instead)."""
    kw.setdefault("estimate", False)
    return fr.steady_state(*args, **kw)


_COLOURS = ["#1f4fbf", "#d1495b", "#2a9d5c", "#7b3fa0", "#e07b00"]
_DPI = 110


def _nx():
    return 61


def gough_family(theory, patch, sigma_y=SIGMA_Y_FAMILY, sigma_x=None, **over):
    """Forces and moment of a Gough family: arrays of shape ``(len(sigma_y), len(sigma_x))``."""
    p = dict(PAPER, **over)
    sx = np.linspace(*SIGMA_X_RANGE, _nx()) if sigma_x is None else np.asarray(sigma_x, float)
    SX, SY = np.meshgrid(sx, np.asarray(sigma_y, float))
    r = _steady(theory, patch, SX, SY, p["phi"], p["chi_gamma"], mu=p["mu"], k=p["k"], Fz=p["Fz"],
                        a=p["a"], b=p["b"], pressure=over.get("pressure", PRESSURE_OF_PATCH[patch]),
                        m=over.get("m", FIGURE_LINES[(theory, patch)]))
    return sx, r.Fx, r.Fy, r.Mz


def overlay_check(theory, patch, points=OVERLAY_POINTS, **over):
    """Forces of the operating points ``points`` by the bristle simulation
    :func:`brushsym.solvers.friction_bristles.bristle_steady_forces` (no code of
    :mod:`brushsym.solvers.friction`) and by :func:`brushsym.solvers.friction.steady_state` with the settings of the
    figure curves.  ``over`` overrides parameters of the simulation only (e.g. ``mu``, to show that
    a wrong input is detected).  Returns ``(sx, sy, sim, steady)``, each of the last two a tuple
    ``(Fx, Fy, Mz)`` of arrays."""
    from ...solvers.friction_bristles import bristle_steady_forces

    p = PAPER
    sy = np.array([SIGMA_Y_FAMILY[i] for i, _ in points])
    sx = np.array([x for _, x in points], float)
    kw = dict(k=p["k"], Fz=p["Fz"], a=p["a"], b=p["b"], pressure=PRESSURE_OF_PATCH[patch])
    r = _steady(theory, patch, sx, sy, p["phi"], p["chi_gamma"], mu=p["mu"],
                        m=FIGURE_LINES[(theory, patch)], **kw)
    sim_kw = dict(kw, mu=p["mu"], **OVERLAY_RESOLUTION)
    sim_kw.update(over)
    sim = bristle_steady_forces(theory, patch, sx, sy, p["phi"], p["chi_gamma"], **sim_kw)
    return sx, sy, sim, (r.Fx, r.Fy, r.Mz)


def _gough(path, patch, fig_no):
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    t0 = time.perf_counter()
    sx, cFx, cFy, cMz = gough_family("classic", patch)
    _, eFx, eFy, eMz = gough_family("exact", patch)
    elapsed = time.perf_counter() - t0
    t1 = time.perf_counter()
    ov = {th: overlay_check(th, patch) for th in ("classic", "exact")}
    t_ov = time.perf_counter() - t1
    fig = Figure(figsize=(10.5, 4.4))
    ax1, ax2 = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    for i, sy in enumerate(SIGMA_Y_FAMILY):
        col = _COLOURS[i]
        ax1.plot(cFx[i], cFy[i], "-", color=col, lw=1.6)
        ax1.plot(eFx[i], eFy[i], "--", color=col, lw=1.6)
        ax2.plot(sx, cMz[i], "-", color=col, lw=1.6)
        ax2.plot(sx, eMz[i], "--", color=col, lw=1.6)
    ov_text = []
    for th, mk in (("classic", "o"), ("exact", "s")):
        osx, osy, (fx, fy, mz), (sfx, sfy, smz) = ov[th]
        for n, (i, _) in enumerate(OVERLAY_POINTS):
            kw = dict(marker=mk, ms=7, mfc="none", mew=1.3, color=_COLOURS[i], ls="none", zorder=5)
            ax1.plot(fx[n], fy[n], **kw)
            ax2.plot(osx[n], mz[n], **kw)
        dFo = float(np.max(np.hypot(fx - sfx, fy - sfy)) / PAPER["Fz"])
        dMo = float(np.max(np.abs(mz - smz)))
        ov_text.append(f"{th} {100 * dFo:.3f} % of Fz in the force vector, {dMo:.3f} N m in Mz")
    handles = [Line2D([], [], color=_COLOURS[i], lw=1.6, label=rf"$\sigma_y = {sy:g}$")
               for i, sy in enumerate(SIGMA_Y_FAMILY)]
    handles += [Line2D([], [], color="0.3", lw=1.6, label="classic (Sect. 4)"),
                Line2D([], [], color="0.3", lw=1.6, ls="--", label="exact (Sect. 3)"),
                Line2D([], [], color="0.3", marker="o", mfc="none", ls="none", label="bristle sim., classic"),
                Line2D([], [], color="0.3", marker="s", mfc="none", ls="none", label="bristle sim., exact")]
    p = PAPER
    ax1.set_xlabel(r"$F_x$ (N)")
    ax1.set_ylabel(r"$F_y$ (N)")
    ax1.set_title(f"(a) lateral against longitudinal force, {patch}", fontsize=10)
    ax2.set_xlabel(r"$\sigma_x$ (-)")
    ax2.set_ylabel(r"$M_z$ (N m)")
    ax2.set_title(r"(b) self-aligning moment against $\sigma_x$", fontsize=10)
    for ax in (ax1, ax2):
        ax.grid(True, color="0.9", lw=0.6)
        ax.axhline(0, color="0.6", lw=0.6)
    ax1.set_aspect("equal", adjustable="datalim")
    ax2.legend(handles=handles, fontsize=8, loc="best", framealpha=0.9)
    fig.suptitle(rf"Fig. {fig_no}: $\varphi$ = {p['phi']} 1/m, $\chi_\gamma$ = {p['chi_gamma']}, "
                 rf"$F_z$ = {p['Fz']:g} N, a = {p['a']} m, b = {p['b']} m, $\mu$ = {p['mu']:g}, "
                 rf"k = {p['k']:.3g} N/m$^3$, pressure {PRESSURE_OF_PATCH[patch]}", fontsize=9)
    fig.subplots_adjust(left=0.08, right=0.985, bottom=0.12, top=0.86, wspace=0.22)  # no tight_layout pass
    fig.savefig(path, dpi=_DPI)

    dF = np.hypot(eFx - cFx, eFy - cFy)
    i, j = np.unravel_index(np.argmax(dF), dF.shape)
    dM = np.abs(eMz - cMz)
    im, jm = np.unravel_index(np.argmax(dM), dM.shape)
    rel_by_sy = [float(np.max(dF[r]) / p["Fz"]) for r in range(len(SIGMA_Y_FAMILY))]
    return (f"{patch}, pressure {PRESSURE_OF_PATCH[patch]}, sigma_y in {SIGMA_Y_FAMILY}, sigma_x from "
            f"{SIGMA_X_RANGE[0]} to {SIGMA_X_RANGE[1]} ({sx.size} points): classic and exact families computed in "
            f"{elapsed:.2f} s. Largest difference of the force vector exact - classic: {dF[i, j]:.1f} N "
            f"({100 * dF[i, j] / p['Fz']:.1f} % of Fz) at sigma_y = {SIGMA_Y_FAMILY[i]}, sigma_x = {sx[j]:.3f}; "
            f"per sigma_y (max over sigma_x, % of Fz): "
            + ", ".join(f"{sy:g}: {100 * v:.1f}" for sy, v in zip(SIGMA_Y_FAMILY, rel_by_sy))
            + f". Largest moment difference: {dM[im, jm]:.2f} N m at sigma_y = {SIGMA_Y_FAMILY[im]}, "
            f"sigma_x = {sx[jm]:.3f} (classic Mz ranges over [{cMz.min():.1f}, {cMz.max():.1f}] N m). "
            f"Markers: the bristle-by-bristle simulation (brushsym.solvers.friction_bristles, no code of the "
            f"steady solver; {OVERLAY_RESOLUTION['steps']} steps along each of {OVERLAY_RESOLUTION['paths']} "
            f"paths, explicit adhesion step and projection onto the friction disc) at (sigma_y, sigma_x) = "
            + ", ".join(f"({SIGMA_Y_FAMILY[i]:g}, {x:g})" for i, x in OVERLAY_POINTS)
            + f", computed in {t_ov:.2f} s; largest difference from the curves' solver: " + "; ".join(ov_text) + ".")


@figure("figure_friction_gough_rectangle", page="sect_friction")
def figure_friction_gough_rectangle(path):
    """Fig. 1: Gough plot and self-aligning moment, classic (solid) and exact (dashed), rectangle."""
    return _gough(path, "rectangle", 1)


@figure("figure_friction_gough_ellipse", page="sect_friction")
def figure_friction_gough_ellipse(path):
    """Fig. 2: Gough plot and self-aligning moment, classic (solid) and exact (dashed), ellipse."""
    return _gough(path, "ellipse", 2)


# ---------------------------------------------------------------------------
# validation
# ---------------------------------------------------------------------------
_BRUSH_CACHE = {}


def _brush_evaluator():
    """NumPy evaluator of the derived forces of claim ``friction.brush_parabolic`` (built once)."""
    if "fn" not in _BRUSH_CACHE:
        import sympy as sp

        from ...verification.claims import REGISTRY

        body = REGISTRY.get("friction.brush_parabolic").body()
        syms = sorted(set().union(*(d.free_symbols for d in body.derived)), key=lambda v: v.name)
        names = [v.name for v in syms]
        fn = sp.lambdify(syms, list(body.derived), "numpy")
        _BRUSH_CACHE["fn"] = (names, fn)
    return _BRUSH_CACHE["fn"]


def brush_closed_form(sigma_x, sigma_y, mu, k, Fz, a, b):
    r"""Classic brush model, parabolic pressure (49) on the rectangle, translational slip in any direction.

    Evaluates the derived expressions of the claim ``friction.brush_parabolic`` (lambdified from
    the registry, not a copy) at :math:`L = \min(\theta|\boldsymbol\sigma|, 1)`,
    :math:`\theta = 4ka^2b/(3\mu F_z)` and :math:`\psi` the direction of the slip; the claim
    proves that for :math:`L \ge 1` the forces are those at :math:`L = 1`.
    Returns ``(Fx, Fy, Mz)``.
    """
    sx, sy = np.broadcast_arrays(np.asarray(sigma_x, float), np.asarray(sigma_y, float))
    sg = np.hypot(sx, sy)
    L = np.minimum(4 * k * a * a * b / (3 * mu * Fz) * sg, 1.0)
    names, fn = _brush_evaluator()
    env = {"L": L, "psi": np.arctan2(sy, sx), "mu": mu, "F_z": Fz, "a": a, "b": b, "k": k}
    Fx, Fy, Mz = (np.broadcast_to(np.asarray(v, float), sg.shape) for v in fn(*[env[n] for n in names]))
    return Fx, Fy, Mz


def _line_check(eta=0.02, NB=2000, cases=((0.05, 0.03, 3.33), (0.0, 0.0, 3.33), (-0.1, 0.05, -2.0))):
    """Steady solver on one line against the transient bristle simulation with a friction clip."""
    from ...solvers.bristles import simulate_line

    p = PAPER
    a, b, k, mu = p["a"], p["b"], p["k"], p["mu"]
    pr = fr.make_pressure("parabolic", "rectangle", a, b, p["Fz"])
    g = fr.line("rectangle", a, b, eta, n=400)
    worst, out = 0.0, []
    for sx, sy, ph in cases:
        r = _steady("classic", "rectangle", sx, sy, ph, mu=mu, k=k, Fz=p["Fz"], a=a, b=b, pressure=pr,
                            grid=g)

        def clip(x, e, ux, uy, s):
            bnd = mu * pr(x, np.full_like(x, e)) / k
            nrm = np.hypot(ux, uy)
            f = np.where(nrm > bnd, bnd / np.where(nrm > 0, nrm, 1.0), 1.0)
            return ux * f, uy * f

        # steady once every bristle has entered after the start: s > 2a (Sect. 4.1)
        sn = simulate_line("rectangle", eta, sx, sy, ph, 2 * a / NB, [2.02 * a], a=a, b=b, constraint=clip)[0]
        ux, uy = sn.at(g.x[0])
        d = max(np.max(np.abs(ux - r.ux[0, 0])), np.max(np.abs(uy - r.uy[0, 0])))
        worst = max(worst, d / np.max(np.hypot(r.ux, r.uy)))
        out.append((sx, sy, ph, g.x[0], r.ux[0, 0], r.uy[0, 0], sn))
    return worst, out


def _arc_check(patch, cases=((0.05, 0.03, 3.33), (0.0, 0.0, -3.33)), n=512, every=4, m=None):
    """Exact theory: the solver on the longer characteristics (of a grid of ``m`` lines, default
    :data:`brushsym.solvers.friction.DEFAULT_LINES`) against the adaptive integration of the continuous law
    (:mod:`brushsym.solvers.friction_ivp`); returns the worst relative difference and one profile
    for plotting."""
    import warnings

    from ...solvers.friction_ivp import characteristic_ivp

    p = PAPER
    a, b, k, mu, cg = p["a"], p["b"], p["k"], p["mu"], p["chi_gamma"]
    pr = fr.make_pressure(PRESSURE_OF_PATCH[patch], patch, a, b, p["Fz"])
    worst, prof = 0.0, None
    for sx, sy, ph in cases:
        r = _steady("exact", patch, sx, sy, ph, cg, mu=mu, k=k, Fz=p["Fz"], a=a, b=b, pressure=pr, n=n, m=m)
        g = r.grid
        lengths = g.h * n
        scale = np.max(np.hypot(r.ux, r.uy))
        for i in np.nonzero(lengths > 0.5 * lengths.max())[0][::every]:
            s = g.h[i] * np.arange(n + 1)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                ux, uy = characteristic_ivp(g.x[i, 0], g.y[i, 0], lengths[i], sigma_x=sx, sigma_y=sy, phi=ph,
                                            phi_gamma=cg * ph, chi_psi=1 - cg, mu=mu, k=k, pressure=pr, s_eval=s)
            worst = max(worst, max(np.max(np.abs(ux - r.ux[0, i])), np.max(np.abs(uy - r.uy[0, i]))) / scale)
            if prof is None:
                prof = (sx, sy, ph, s, r.ux[0, i], r.uy[0, i], ux, uy, r.sliding[0, i])
    return worst, prof


def _paper():
    """``(PAPER, a, b, k, Fz, mu)``: the parameters of Figs. 1-2 the validation panels use."""
    p = PAPER
    return p, p["a"], p["b"], p["k"], p["Fz"], p["mu"]


def _label(ax, title, xlabel, ylabel=None, **legend):
    """Title (size 9), axis labels and legend of a validation panel."""
    ax.set_title(title, fontsize=9)
    ax.set_xlabel(xlabel)
    if ylabel is not None:
        ax.set_ylabel(ylabel)
    ax.legend(**legend)


def _validation_full_adhesion(ax, gen):
    """(a) full adhesion: the solver with mu = inf against the closed-form classic forces and the
    generated steady deflection of the exact theory.

    Draws on ``ax``; returns the text of the panel."""
    p, a, b, k, Fz, mu = _paper()
    # (a) mu -> infinity against the closed forms (65)/(55)
    sy = np.linspace(-0.02, 0.02, 21)
    worst_a = 0.0
    for patch, col in (("rectangle", _COLOURS[0]), ("ellipse", _COLOURS[1])):
        cf = getattr(gen, f"classic_forces_{patch}")(0.01 + 0 * sy, sy, p["phi"], k, a, b)
        r = _steady("classic", patch, 0.01, sy, p["phi"], mu=np.inf, k=k, Fz=Fz, a=a, b=b,
                    pressure=PRESSURE_OF_PATCH[patch])
        ax.plot(sy, cf.Fy, "-", color=col, label=f"closed form, {patch}")
        ax.plot(sy, r.Fy, "o", mfc="none", color=col, ms=4, label=f"solver mu = inf, {patch}")
        worst_a = max(worst_a, max(np.max(np.abs(r.Fx - cf.Fx)), np.max(np.abs(r.Fy - cf.Fy))) /
                      np.max(np.abs(cf.Fy)))
    worst_u = 0.0
    for patch in ("rectangle", "ellipse"):
        for ph in (p["phi"], -p["phi"]):
            r = _steady("exact", patch, 0.02, 0.03, ph, p["chi_gamma"], mu=np.inf, k=k, Fz=Fz, a=a, b=b,
                                pressure=PRESSURE_OF_PATCH[patch])
            g = r.grid
            ex = getattr(gen, f"exact_u_steady_{patch}")(g.x * (1 - 1e-12), g.y * (1 - 1e-12), 0.02, 0.03, ph,
                                                         p["chi_gamma"], a, b)
            worst_u = max(worst_u, max(np.max(np.abs(ex.ux - r.ux[0])), np.max(np.abs(ex.uy - r.uy[0])))
                          / np.max(np.hypot(ex.ux, ex.uy)))
    _label(ax, r"(a) full adhesion $\mu\to\infty$: $F_y$, $\sigma_x$ = 0.01",
           r"$\sigma_y$", r"$F_y$ (N)", fontsize=7)
    return (f"(a) mu = inf against the closed-form classic forces (55)/(65) at phi = {p['phi']}: largest "
            f"force difference {worst_a:.2e} of max|Fy|; exact theory, deflection at every node against "
            f"the generated evaluators exact_u_steady_* (27): largest difference {worst_u:.2e} of max|u|")


def _validation_lateral_brush(ax):
    """(b) pure lateral slip on the rectangle against the closed-form brush model.

    Draws on ``ax``; returns the text of the panel."""
    p, a, b, k, Fz, mu = _paper()
    # (b) pure lateral slip, rectangle, parabolic pressure: closed-form brush model
    sg = np.linspace(0, 0.25, 26)
    r = _steady("classic", "rectangle", 0 * sg, sg, 0.0, mu=mu, k=k, Fz=Fz, a=a, b=b, pressure="parabolic")
    cx, cy, cm = brush_closed_form(0 * sg, sg, mu, k, Fz, a, b)
    sgf = np.linspace(0, 0.25, 200)
    fx, fy, fm = brush_closed_form(0 * sgf, sgf, mu, k, Fz, a, b)
    ax.plot(sgf, fy / Fz, "-", color=_COLOURS[0], label=r"$F_y/F_z$ closed form")
    ax.plot(sg, r.Fy / Fz, "o", mfc="none", color=_COLOURS[0], ms=4, label="solver")
    ax1b = ax.twinx()
    ax1b.plot(sgf, fm, "-", color=_COLOURS[1])
    ax1b.plot(sg, r.Mz, "s", mfc="none", color=_COLOURS[1], ms=4)
    ax1b.set_ylabel(r"$M_z$ (N m)", color=_COLOURS[1])
    _label(ax, "(b) pure lateral slip, closed-form brush model",
           r"$\sigma_y$", r"$F_y/(\mu F_z)$", fontsize=7, loc="center right")
    eb = max(np.max(np.abs(r.Fy - cy)) / Fz, np.max(np.abs(r.Fx - cx)) / Fz)
    em = np.max(np.abs(r.Mz - cm)) / np.max(np.abs(cm))
    return (f"(b) pure lateral slip, parabolic pressure (49) on the rectangle, against the closed-form brush "
            f"model (derived expressions of claim friction.brush_parabolic) F = mu Fz (3L - 3L^2 + L^3), "
            f"Mz = -mu Fz a L (1 - L)^3, L = min(theta sigma, 1), theta = 4 k a^2 b/(3 mu Fz): largest force "
            f"difference {eb:.2e} Fz, moment {em:.2e} of max|Mz|")


def _validation_combined_brush(ax):
    """(c) combined translational slip on three circles of the slip against the brush model.

    Draws on ``ax``; returns the text of the panel."""
    p, a, b, k, Fz, mu = _paper()
    # (c) combined translational slip
    ang = np.linspace(0, 2 * np.pi, 37)
    ec = 0.0
    for i, s0 in enumerate((0.03, 0.08, 0.15)):
        sx, sy = s0 * np.cos(ang), s0 * np.sin(ang)
        r = _steady("classic", "rectangle", sx, sy, 0.0, mu=mu, k=k, Fz=Fz, a=a, b=b, pressure="parabolic")
        cx, cy, cm = brush_closed_form(sx, sy, mu, k, Fz, a, b)
        ax.plot(cx, cy, "-", color=_COLOURS[i], label=rf"$\sigma$ = {s0}")
        ax.plot(r.Fx, r.Fy, "o", mfc="none", color=_COLOURS[i], ms=3.5)
        ec = max(ec, np.max(np.hypot(r.Fx - cx, r.Fy - cy)) / Fz)
    ax.set_aspect("equal", adjustable="datalim")
    _label(ax, "(c) combined slip: closed form vs solver", r"$F_x$ (N)", r"$F_y$ (N)", fontsize=7)
    return f"(c) combined slip on three circles of |sigma|: largest difference of the force vector {ec:.2e} Fz"


def _validation_line(ax):
    """(d) the deflection on one line against the bristle-by-bristle simulation, with spin.

    Draws on ``ax``; returns the text of the panel."""
    p = PAPER
    a = p["a"]
    # (d) bristle simulation on a line, with spin: the sliding direction is not the slip direction
    worst_l, cases = _line_check()
    for i, (sx, sy, ph, xs, ux, uy, sn) in enumerate(cases):
        col = _COLOURS[i]
        ax.plot((a - xs) / (2 * a), 1e3 * uy, "-", color=col, label=rf"$\sigma$=({sx:g},{sy:g}), $\varphi$={ph:g}")
        ax.plot((a - xs) / (2 * a), 1e3 * ux, ":", color=col)
        sel = slice(None, None, 300)
        ax.plot(sn.xi[sel] / (2 * a), 1e3 * sn.uy[sel], "o", mfc="none", color=col, ms=3.5)
        ax.plot(sn.xi[sel] / (2 * a), 1e3 * sn.ux[sel], "x", color=col, ms=3.5)
    _label(ax, r"(d) line $y$ = 0.02 m: steady solver (lines) vs bristle sim.",
           r"$\xi/(2a)$", r"$u_y$ solid/o, $u_x$ dotted/x (mm)", fontsize=6.5)
    return (f"(d) deflection on the line y = 0.02 m of the rectangle against the transient bristle-by-bristle "
            f"simulation (brushsym.solvers.bristles, explicit step and friction clip, 2000 bristles, after "
            f"s = 2.02a, once every bristle has entered after the start), three cases with spin: largest difference {worst_l:.2e} of max|u|")


def _validation_full_sliding(ax):
    """(e) full sliding: the force tends to mu Fz along the slip.

    Draws on ``ax``; returns the text of the panel."""
    p, a, b, k, Fz, mu = _paper()
    # (e) full sliding: |F| -> mu Fz along the slip
    big = np.geomspace(0.05, 20, 30)
    angle = np.deg2rad(35.0)
    edir = 0.0
    for i, (th, patch) in enumerate((("classic", "rectangle"), ("exact", "rectangle"), ("classic", "ellipse"),
                                     ("exact", "ellipse"))):
        r = _steady(th, patch, big * np.cos(angle), big * np.sin(angle), p["phi"], p["chi_gamma"], mu=mu,
                    k=k, Fz=Fz, a=a, b=b, pressure=PRESSURE_OF_PATCH[patch])
        F = np.hypot(r.Fx, r.Fy)
        dev = np.abs(np.arctan2(r.Fy, r.Fx) - angle)
        ax.semilogx(big, F / (mu * Fz), "-" if th == "classic" else "--", color=_COLOURS[i],
                    label=f"{th}, {patch}")
        edir = max(edir, float(dev[-1]))
        if i == 0:
            e_last = abs(F[-1] / (mu * Fz) - 1)
        e_last = max(e_last, abs(F[-1] / (mu * Fz) - 1))
    ax.axhline(1.0, color="0.5", lw=0.8)
    _label(ax, r"(e) full sliding: $|F|/(\mu F_z)$, slip at 35 deg, $\varphi$ = 3.33",
           r"$|\sigma|$", fontsize=7)
    return (f"(e) large slip (|sigma| = {big[-1]:g}, direction 35 deg, phi = {p['phi']}): | |F|/(mu Fz) - 1 | "
            f"<= {e_last:.2e}, angle between force and slip <= {np.rad2deg(edir):.3f} deg")


def _validation_exact_to_classic(ax):
    """(f) the exact theory tends to the classic one as phi -> 0.

    Draws on ``ax``; returns the text of the panel."""
    p, a, b, k, Fz, mu = _paper()
    # (f) exact -> classic as phi -> 0 (phi_gamma = chi_gamma phi -> 0, chi_psi phi -> 0)
    phis = np.geomspace(1e-3, 3.33, 12)
    diffs = {}
    for patch in ("rectangle", "ellipse"):
        d = []
        for ph in phis:
            c = _steady("classic", patch, 0.05, 0.05, ph, mu=mu, k=k, Fz=Fz, a=a, b=b,
                                pressure=PRESSURE_OF_PATCH[patch], n=256, m=64)
            e = _steady("exact", patch, 0.05, 0.05, ph, p["chi_gamma"], mu=mu, k=k, Fz=Fz, a=a, b=b,
                                pressure=PRESSURE_OF_PATCH[patch], n=256, m=64)
            d.append(float(np.hypot(e.Fx - c.Fx, e.Fy - c.Fy)[()]) / Fz)
        diffs[patch] = np.array(d)
        ax.loglog(phis, diffs[patch], "o-", ms=3.5, label=patch)
    slopes = {pt: float(np.polyfit(np.log(phis[3:9]), np.log(diffs[pt][3:9]), 1)[0]) for pt in diffs}
    _label(ax, r"(f) |exact - classic| / $F_z$ against $\varphi$ ($\chi_\gamma$ = 0.9)",
           r"$\varphi$ (1/m)", fontsize=7)
    return ("(f) sigma = (0.05, 0.05), chi_gamma = 0.9: |F_exact - F_classic|/Fz at phi = 1e-3 is "
            + ", ".join(f"{pt} {diffs[pt][0]:.1e}" for pt in diffs)
            + f" (n = 256, m = 64: the floor is the difference of the two grids); observed order in phi "
            f"for phi from {phis[3]:.3g} to {phis[8]:.3g} 1/m: "
            + ", ".join(f"{pt} {slopes[pt]:.2f}" for pt in slopes))


def _validation_exact_arc(ax):
    """(g) the exact theory with friction on some characteristics against an adaptive
    integration of the law.

    Draws on ``ax``; returns the text of the panel."""
    # (g) exact theory with friction: one characteristic against adaptive integration of the law
    # the characteristics of 64 (rectangle) and 16 (ellipse) lines: on the ellipse at 48 lines one arc
    # of pure spin that slides from its entry defeats the adaptive integrator (it returns zeros)
    wr, prof = _arc_check("rectangle", cases=((0.05, 0.03, 3.33),), every=10, m=64)
    we, _ = _arc_check("ellipse", cases=((0.0, 0.0, -3.33),), every=8, m=16)
    sx, sy, ph, s, ux, uy, vx, vy, sl = prof
    L = s[-1]
    ax.plot(s / L, 1e3 * ux, "-", color=_COLOURS[0], label=r"$u_x$ solver")
    ax.plot(s / L, 1e3 * uy, "-", color=_COLOURS[1], label=r"$u_y$ solver")
    ax.plot(s[::32] / L, 1e3 * vx[::32], "o", mfc="none", color=_COLOURS[0], ms=4, label="adaptive ODE (Radau)")
    ax.plot(s[::32] / L, 1e3 * vy[::32], "o", mfc="none", color=_COLOURS[1], ms=4)
    ax.fill_between(s / L, 0, 1, where=sl, color="0.85", transform=ax.get_xaxis_transform(),
                    label="sliding (solver)")
    _label(ax, rf"(g) exact, one arc, $\sigma$=({sx:g},{sy:g}), $\varphi$={ph:g}",
           r"$\varsigma$ / arc length", "deflection (mm)", fontsize=6.5)
    return (f"(g) exact theory with friction: some of the longer characteristics against an adaptive "
            f"integration (scipy Radau/DOP853, rtol 1e-10, switches by event location) of the continuous "
            f"law of claim friction.sliding_law, n = 512: largest difference {wr:.2e} of max|u| on the "
            f"rectangle (sigma = (0.05, 0.03), phi = 3.33), {we:.2e} on the ellipse (pure spin -3.33)")


#: the panels (b)-(g) of :func:`figure_friction_validation`, in order
_VALIDATION_PANELS = (_validation_lateral_brush, _validation_combined_brush, _validation_line,
                      _validation_full_sliding, _validation_exact_to_classic, _validation_exact_arc)


@figure("figure_friction_validation", page="sect_friction")
def figure_friction_validation(path):
    """Validation of the limited-friction solver: full adhesion, closed-form brush results, bristle
    simulation, full sliding, exact tending to classic (one panel each, :data:`_VALIDATION_PANELS`)."""
    from matplotlib.figure import Figure

    gen = importlib.import_module("brushsym.numeric.brushsym_numeric")
    fig = Figure(figsize=(11, 11.5))
    axs = [fig.add_subplot(3, 3, i) for i in range(1, 8)]
    texts = [_validation_full_adhesion(axs[0], gen)]
    texts += [panel(ax) for panel, ax in zip(_VALIDATION_PANELS, axs[1:])]
    for ax in axs:
        ax.grid(True, color="0.9", lw=0.6)
        ax.tick_params(labelsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)
    return "; ".join(texts) + "."


# ---------------------------------------------------------------------------
# convergence
# ---------------------------------------------------------------------------
_CONV_POINTS = dict(sigma_x=np.array([-0.2, -0.05, 0.0, 0.05, 0.2]), sigma_y=0.05)


def convergence_study(theory, patch, steps=(20, 40, 80, 160, 320), lines=None, ref=(1280, 192)):
    """Error of the forces (max over a few operating points of Figs. 1-2, relative to Fz) against a
    refined solution, refining the steps n at the reference m and the characteristics m at the
    reference n; returns ``(steps, err_n, lines, err_m, order_n, order_m)``."""
    p = PAPER
    pr = PRESSURE_OF_PATCH[patch]
    kw = dict(mu=p["mu"], k=p["k"], Fz=p["Fz"], a=p["a"], b=p["b"], pressure=pr)
    sx, sy = _CONV_POINTS["sigma_x"], _CONV_POINTS["sigma_y"]
    args = (theory, patch, sx, sy, p["phi"], p["chi_gamma"])
    R = _steady(*args, n=ref[0], m=ref[1], **kw)

    def err(r):
        return max(np.max(np.abs(r.Fx - R.Fx)), np.max(np.abs(r.Fy - R.Fy))) / p["Fz"]

    lines = lines or (6, 12, 24, 48, 96)
    en = np.array([err(_steady(*args, n=n, m=ref[1], **kw)) for n in steps])
    em = np.array([err(_steady(*args, n=ref[0], m=m, **kw)) for m in lines])
    on = -np.polyfit(np.log(steps), np.log(en), 1)[0]
    om = -np.polyfit(np.log(lines), np.log(em), 1)[0]
    return np.array(steps), en, np.array(lines), em, on, om


@figure("figure_friction_convergence", page="sect_friction")
def figure_friction_convergence(path):
    """Convergence of the forces with the steps along the characteristics and with their number."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(10, 4.2))
    ax1, ax2 = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    texts = []
    for i, (th, patch) in enumerate((("classic", "rectangle"), ("classic", "ellipse"), ("exact", "rectangle"),
                                     ("exact", "ellipse"))):
        n, en, m, em, on, om = convergence_study(th, patch)
        ls = "-" if th == "classic" else "--"
        ax1.loglog(n, en, "o" + ls, color=_COLOURS[i], ms=4, label=f"{th}, {patch}: order {on:.2f}")
        ax2.loglog(m, em, "o" + ls, color=_COLOURS[i], ms=4, label=f"{th}, {patch}: order {om:.2f}")
        d = _steady(th, patch, _CONV_POINTS["sigma_x"], _CONV_POINTS["sigma_y"], PAPER["phi"],
                            PAPER["chi_gamma"], mu=PAPER["mu"], k=PAPER["k"], Fz=PAPER["Fz"], a=PAPER["a"],
                            b=PAPER["b"], pressure=PRESSURE_OF_PATCH[patch])
        R = _steady(th, patch, _CONV_POINTS["sigma_x"], _CONV_POINTS["sigma_y"], PAPER["phi"],
                            PAPER["chi_gamma"], mu=PAPER["mu"], k=PAPER["k"], Fz=PAPER["Fz"], a=PAPER["a"],
                            b=PAPER["b"], pressure=PRESSURE_OF_PATCH[patch], n=1280, m=192)
        e_def = max(np.max(np.abs(d.Fx - R.Fx)), np.max(np.abs(d.Fy - R.Fy))) / PAPER["Fz"]
        texts.append(f"{th}/{patch}: observed order {on:.2f} in n, {om:.2f} in m, default settings "
                     f"(n = {fr.DEFAULT_STEPS}, m = {fr.DEFAULT_LINES[(th, patch)]}) error {100 * e_def:.3f} % of Fz")
    for ax, lab in ((ax1, "steps n along each characteristic (m = 192)"), (ax2, "characteristics m (n = 1280)")):
        ax.set_xlabel(lab)
        ax.set_ylabel(r"max error of $F_x, F_y$ / $F_z$")
        ax.axhline(1e-3, color="0.5", lw=0.8, ls=":")
        ax.grid(True, which="both", color="0.92", lw=0.5)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)
    return ("Reference n = 1280, m = 192; operating points sigma_x in {-0.2, -0.05, 0, 0.05, 0.2}, sigma_y = 0.05, "
            "parameters of Figs. 1-2. " + "; ".join(texts) + ".")


# ---------------------------------------------------------------------------
# accuracy of the defaults over the documented domain
# ---------------------------------------------------------------------------
#: reference resolution of the accuracy study (steps, characteristics)
ACCURACY_REFERENCE = (768, 192)
#: the combinations of the study: theory, patch, pressure
_ACC_CASES = [(th, patch, pr) for th in ("classic", "exact")
              for patch, prs in (("rectangle", ("parabolic", "biparabolic")),
                                 ("ellipse", ("parabolic", "biparabolic", "paraboloid"))) for pr in prs]


def _phi_gamma_limit(patch, a, b):
    """Largest abs(phi_gamma) of the exact theory, from the conditions (54a/54b) and the ellipse's of
    Sect. 3.3."""
    lim = 1.0 / b
    if patch == "ellipse" and a > b:
        lim = min(lim, b / (a * a - b * b))
    return 0.98 * lim


def accuracy_study(seed=2022, per_case=12, ref=ACCURACY_REFERENCE):
    """The defaults against a reference over the documented domain: abs(phi) <= 20 1/m, chi_gamma in
    [0, 1] (exact theory; phi_gamma within the geometric limits), slips of magnitude 1e-3 to 1 in
    every direction, both theories, both patches, every built-in pressure (parameters of Figs. 1-2
    otherwise).  Seeded random points; in the exact theory three values of phi_gamma per case (0,
    one in the middle of its range, one near its limit) with ``per_case / 3`` points each.
    Returns a list of dicts (case, phi, chi_gamma, sigma, error (N), estimate err_F (N),
    moment error and estimate (N m)); the error is the length of the difference of the force vectors."""
    p = PAPER
    a, b = p["a"], p["b"]
    rng = np.random.default_rng(seed)
    rows = []
    for th, patch, pr in _ACC_CASES:
        kw = dict(mu=p["mu"], k=p["k"], Fz=p["Fz"], a=a, b=b, pressure=pr)
        groups = []
        if th == "classic":
            groups.append((rng.uniform(-20, 20, per_case), rng.uniform(0, 1, per_case)))
        else:
            lim = _phi_gamma_limit(patch, a, b)
            q = max(1, per_case // 3)
            for pg in (0.0, rng.choice([-1, 1]) * rng.uniform(0.3, 0.6) * lim, rng.choice([-1, 1]) * rng.uniform(0.85, 1.0) * lim):
                if pg == 0.0:  # chi_gamma = 0: turning only, phi anywhere in [-20, 20]
                    cg = np.zeros(q)
                    ph = rng.uniform(-20, 20, q)
                else:
                    cg = rng.uniform(abs(pg) / 20.0, 1.0, q)
                    ph = pg / cg
                groups.append((ph, cg))
        for ph, cg in groups:
            s = 10 ** rng.uniform(-3, 0, ph.size)
            ang = rng.uniform(0, 2 * np.pi, ph.size)
            sx, sy = s * np.cos(ang), s * np.sin(ang)
            d = fr.steady_state(th, patch, sx, sy, ph, cg, **kw)
            R = _steady(th, patch, sx, sy, ph, cg, n=ref[0], m=ref[1], **kw)
            e = np.hypot(d.Fx - R.Fx, d.Fy - R.Fy)
            em = np.abs(d.Mz - R.Mz)
            for i in range(ph.size):
                rows.append(dict(theory=th, patch=patch, pressure=pr, phi=float(ph[i]), chi_gamma=float(cg[i]),
                                 sigma_x=float(sx[i]), sigma_y=float(sy[i]), err=float(e[i]), est=float(d.err_F[i]),
                                 err_M=float(em[i]), est_M=float(d.err_Mz[i])))
    return rows


@figure("figure_friction_accuracy", page="sect_friction")
def figure_friction_accuracy(path):
    """Accuracy of the default discretisation over the whole documented domain, and of its error
    estimate."""
    from matplotlib.figure import Figure

    t0 = time.perf_counter()
    rows = accuracy_study()
    elapsed = time.perf_counter() - t0
    Fz = PAPER["Fz"]
    fig = Figure(figsize=(10.5, 4.4))
    ax1, ax2 = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    keys = [(th, patch) for th in ("classic", "exact") for patch in ("rectangle", "ellipse")]
    marks = {"parabolic": "o", "biparabolic": "s", "paraboloid": "^"}
    floor = 1e-9
    for i, key in enumerate(keys):
        for pr, mk in marks.items():
            sel = [r for r in rows if (r["theory"], r["patch"]) == key and r["pressure"] == pr]
            if not sel:
                continue
            e = np.array([max(r["err"], floor * Fz) for r in sel]) / Fz
            est = np.array([max(r["est"], floor * Fz) for r in sel]) / Fz
            ph = np.array([abs(r["phi"]) for r in sel])
            ax1.semilogy(ph, e, mk, mfc="none", color=_COLOURS[i], ms=5)
            ax2.loglog(e, est, mk, mfc="none", color=_COLOURS[i], ms=5)
    lo, hi = floor, 1e-1
    ax2.plot([lo, hi], [lo, hi], "-", color="0.5", lw=0.8)
    for ax in (ax1, ax2):
        ax.axhline(1e-3, color="0.5", lw=0.8, ls=":")
        ax.grid(True, which="both", color="0.92", lw=0.5)
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], color=_COLOURS[i], marker="o", ls="none", mfc="none", label=f"{th}, {pt}")
               for i, (th, pt) in enumerate(keys)]
    handles += [Line2D([], [], color="0.3", marker=mk, ls="none", mfc="none", label=pr) for pr, mk in marks.items()]
    ax1.legend(handles=handles, fontsize=7, loc="lower right")
    ax1.set_xlabel(r"$|\varphi|$ (1/m)")
    ax1.set_ylabel(r"$|\mathbf{F} - \mathbf{F}_{ref}| / F_z$, defaults")
    ax1.set_title("(a) error of the defaults over the domain", fontsize=10)
    ax2.set_xlabel(r"error $/ F_z$")
    ax2.set_ylabel(r"error estimate err_F $/ F_z$")
    ax2.set_title("(b) the estimate returned with every result against the error", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)

    def worst(sel):
        r = max(sel, key=lambda r: r["err"])
        return r

    parts = []
    for key in keys:
        sel = [r for r in rows if (r["theory"], r["patch"]) == key]
        w = worst(sel)
        parts.append(f"{key[0]}/{key[1]}: largest error {100 * w['err'] / Fz:.3f} % of Fz (pressure {w['pressure']}, "
                     f"phi = {w['phi']:.3g}, chi_gamma = {w['chi_gamma']:.2f}, sigma = ({w['sigma_x']:.3g}, "
                     f"{w['sigma_y']:.3g})), largest Mz error {max(r['err_M'] for r in sel):.3g} N m")
    under = [r for r in rows if r["err"] > r["est"]]
    under_m = [r for r in rows if r["err_M"] > r["est_M"]]
    ratio = max(r["err"] / r["est"] for r in rows if r["est"] > 0)
    return (f"{len(rows)} seeded random operating points (|phi| <= 20 1/m, chi_gamma in [0, 1] with phi_gamma "
            f"within its geometric limits, |sigma| from 1e-3 to 1 in every direction; both theories, both patches, "
            f"every built-in pressure; mu = {PAPER['mu']:g}, Fz = {Fz:g} N, a = {PAPER['a']} m, b = {PAPER['b']} m) "
            f"at the defaults (n = {fr.DEFAULT_STEPS}, m = "
            + ", ".join(f"{k[0]}/{k[1]} {v}" for k, v in fr.DEFAULT_LINES.items())
            + f") against n = {ACCURACY_REFERENCE[0]}, m = {ACCURACY_REFERENCE[1]}, computed in {elapsed:.1f} s. "
            + "; ".join(parts)
            + f". Error estimate err_F below the error at {len(under)} of {len(rows)} points (largest ratio error/estimate "
            f"{ratio:.2f}); err_Mz below the moment error at {len(under_m)} of {len(rows)} points.")
