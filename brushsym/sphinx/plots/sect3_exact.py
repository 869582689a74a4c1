r"""Figures of the exact theory of Sect. 3: the characteristics (circles about the cambering
centre) and the travelling edge of the transient, on the rectangle and the ellipse.

The closed forms, the independent computation and the parameters are those of
:mod:`brushsym.sphinx.plots.exact_common`.  The figures of the regions and of the steady state
(Appendix A) are in :mod:`brushsym.sphinx.plots.appA_exact` (also importable from here, their
former home).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from ...symbolic import patches as PT
from ..registry import figure
from .appA_exact import figure_exact_regions, figure_exact_steady_field  # noqa: F401 (former home)
from .exact_common import (A, B, CHI_GAMMA, MP_DPS, PHI, PHI_GAMMA_STRONG, SIGMA_Y, TRAVEL, _DPI,  # noqa: F401
                           _EDGE_COLOURS, _PATCHES, _REGION_NAMES, _SHRINK, _Counter, _circle,
                           _fmt, _frame, _leading_edges, _outline, _reference, _region_of_edge,
                           _regions_closed_form, _steady)

__all__ = ["figure_exact_circles", "figure_exact_travelling_edge"]


# --------------------------------------------------------------------------
# 1. characteristics: circles about the cambering centre
# --------------------------------------------------------------------------
def _trailing_points(patch, pg, a, b):
    """Query points on the trailing part of the boundary (where the velocity (2a)
    points outwards), from which the characteristics are traced back."""
    sg = np.sign(pg)
    if patch == "rectangle":
        pts = [(-a, yy) for yy in b * np.linspace(-0.9, 0.9, 7)]
        pts += [(xx, sg * b) for xx in -a * np.array([0.25, 0.5, 0.75])]
        pts += [(xx, -sg * b) for xx in a * np.array([0.25, 0.5, 0.75])]
    else:
        ys = b * np.linspace(-0.92, 0.92, 9)
        pts = list(zip(-PT.half_length(patch, a, b, ys), ys))
    return [(x * _SHRINK, y * _SHRINK) for x, y in pts]


def _back_along_circle(q, tau, pg):
    r"""Closed form (20b): the point at distance :math:`\tau` upstream of ``q`` on its
    characteristic, :math:`\boldsymbol x_{C_\gamma} + \mathbf R_{\varphi_\gamma}(-\tau)(\boldsymbol q -
    \boldsymbol x_{C_\gamma})` with :math:`\boldsymbol x_{C_\gamma} = (0, 1/\varphi_\gamma)` (22)."""
    tau = np.asarray(tau, float)
    c, s = np.cos(pg * tau), np.sin(pg * tau)
    dx, dy = q[0], q[1] - 1 / pg
    return c * dx - s * dy, 1 / pg + s * dx + c * dy


@figure("figure_exact_circles", page="sect3")
def figure_exact_circles(path, phi_gamma=PHI_GAMMA_STRONG, chi_gamma=CHI_GAMMA, a=A, b=B,
                         n_markers=5):
    r"""Characteristic projections (20b), (26a) over the rectangle and the ellipse.

    The characteristics through points of the trailing boundary are drawn back
    to the leading edge as arcs of circles about the cambering centre
    :math:`(0, 1/\varphi_\gamma)` (22), over the closed-form distance
    :math:`\Sigma` of the generated evaluator; the markers are the points of
    the independent backward integration at ``n_markers`` intermediate
    distances and its entry point, coloured by the edge it crosses.

    Parameters
    ----------
    path : str or path-like
        Where to write the PNG.
    phi_gamma : float
        Camber spin, 1/m (:math:`b|\varphi_\gamma| < 1`); the default
        :data:`PHI_GAMMA_STRONG` makes the curvature visible.
    chi_gamma : float
        Camber ratio: :math:`\varphi = \varphi_\gamma/\chi_\gamma`.
    a, b : float
        Semiaxes of both patches, m.
    n_markers : int
        Intermediate markers per characteristic.

    Returns
    -------
    str
        The inputs and the largest differences (m) of position and of
        :math:`\Sigma` between closed form and independent solution.
    """
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    pg = float(phi_gamma)
    phi = pg / chi_gamma
    fig = Figure(figsize=(11.6, 5.3))
    axes = fig.subplots(1, 2)
    pos_err = sig_err = 0.0
    n_traj = calls = 0
    for ax, patch in zip(axes, _PATCHES):
        ref = _Counter(_reference(patch, 0.0, 0.0, phi, chi_gamma, a, b))
        pts = _trailing_points(patch, pg, a, b)
        _, _, sig_cf = _steady(patch, [p[0] for p in pts], [p[1] for p in pts], 0.0, 0.0, phi,
                               chi_gamma, a, b)
        for q, scf in zip(pts, sig_cf):
            full = ref.solve(*q)
            smp = float(full.Sigma)
            reg = _region_of_edge(full.edge, pg) if patch == "rectangle" else 1
            col = _EDGE_COLOURS[reg]
            # the circle (26a) through q, faint, and the arc swept back over the closed-form Sigma
            _circle(ax, pg, float(np.hypot(q[0], q[1] - 1 / pg)), color=col, lw=0.5, ls=":", alpha=0.6)
            xa, ya = _back_along_circle(q, np.linspace(0.0, scf, 200), pg)
            ax.plot(1e3 * xa, 1e3 * ya, "-", color=col, lw=1.6)
            ax.plot(1e3 * q[0], 1e3 * q[1], "s", color=col, ms=4)
            # independent: back-traced points at intermediate distances (finite s stops the trace)
            taus = smp * np.arange(1, n_markers + 1) / (n_markers + 1)
            mx, my = [], []
            for t in taus:
                r = ref.solve(*q, s=float(t))
                mx.append(float(r.x0))
                my.append(float(r.y0))
            cx, cy = _back_along_circle(q, taus, pg)
            pos_err = max(pos_err, float(np.max(np.hypot(np.array(mx) - cx, np.array(my) - cy))))
            ex, ey = _back_along_circle(q, scf, pg)
            pos_err = max(pos_err, float(np.hypot(float(full.x0) - ex, float(full.y0) - ey)))
            sig_err = max(sig_err, abs(smp - float(scf)))
            ax.plot(1e3 * np.array(mx), 1e3 * np.array(my), "o", mfc="none", mec="k", mew=0.9, ms=5)
            ax.plot(1e3 * float(full.x0), 1e3 * float(full.y0), "o", mfc=col, mec="k", mew=0.9, ms=6.5,
                    zorder=5)
            n_traj += 1
        calls += ref.calls
        _outline(ax, patch, a, b)
        _leading_edges(ax, patch, pg, a, b)
        top = max(b, 1 / pg) + 0.012 if pg > 0 else b + 0.012
        bottom = min(-b, 1 / pg) - 0.012 if pg < 0 else -b - 0.012
        ax.plot(0, 1e3 / pg, "+", color="k", ms=11, mew=1.6)
        ax.annotate(r"cambering centre $(0, 1/\varphi_\gamma)$", (0, 1e3 / pg), xytext=(8, -4),
                    textcoords="offset points", fontsize=8, va="top")
        _frame(ax, a, b, top=top)
        ax.set_ylim(1e3 * bottom, 1e3 * top)
        ax.set_title(f"{patch}: a = {1e3 * a:g} mm, b = {1e3 * b:g} mm", fontsize=10)
    handles = [Line2D([], [], color="0.3", lw=1.6,
                      label=r"closed form (20b): circle about $C_\gamma$ over $\Sigma$"),
               Line2D([], [], color="0.3", lw=0.5, ls=":", label="the whole circle (26a)"),
               Line2D([], [], color="k", lw=0, marker="o", mfc="none", mec="k",
                      label="independent solver: back-traced points"),
               Line2D([], [], color="k", lw=0, marker="o", mfc="0.6", mec="k",
                      label="independent solver: entry point"),
               Line2D([], [], color="0.15", lw=3.2, label="leading edges (56), (66a)")]
    handles += [Line2D([], [], color=_EDGE_COLOURS[k], lw=1.6, label=_REGION_NAMES[k]) for k in (1, 2, 3)]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=7.5, framealpha=0.9)
    fig.suptitle(rf"Characteristic projections of the exact theory, $\varphi_\gamma$ = {pg:g} 1/m "
                 rf"($b|\varphi_\gamma|$ = {b * abs(pg):.2g})", fontsize=11)
    fig.tight_layout(rect=(0, 0.14, 1, 0.96))
    fig.savefig(path, dpi=_DPI)
    worst = max(pos_err, sig_err)
    return (f"Characteristic projections of the exact theory (Eqs. 20b, 22, 26a) for phi_gamma = {pg:g} "
            f"1/m (chi_gamma = {chi_gamma}, phi = {phi:.4g} 1/m, b*|phi_gamma| = {b * abs(pg):.3g}) on the "
            f"rectangle and the ellipse a = {a} m, b = {b} m: {n_traj} characteristics traced back "
            f"from points of the trailing boundary. Lines: closed form, the circle about the cambering "
            f"centre (0, 1/phi_gamma) = (0, {1 / pg:.4g}) m through the point, swept back over the "
            f"distance Sigma of the generated evaluator exact_u_steady_<patch>; markers: independent "
            f"backward integration of (16b) (brushsym.solvers.mp_reference, {MP_DPS} digits, "
            f"{calls} calls) at {n_markers} intermediate distances and at the entry point, "
            f"coloured by the edge crossed. Largest position difference {_fmt(pos_err)} m, largest "
            f"difference of Sigma {_fmt(sig_err)} m: the largest difference between closed form and "
            f"independent computation in this call is {_fmt(worst)} m.")


# --------------------------------------------------------------------------
# 4. travelling edge
# --------------------------------------------------------------------------
def _roots(f, xs, fs, keys, tol):
    """Zeros of ``f`` on the intervals between consecutive samples ``xs`` (values ``fs``)
    with the same ``keys`` (region) and a change of sign; a zero is kept when |f| <= tol
    there (not a jump)."""
    out = []
    for i in range(len(xs) - 1):
        if fs[i] == 0:
            out.append(xs[i])
            continue
        if keys[i] != keys[i + 1] or np.sign(fs[i]) == np.sign(fs[i + 1]):
            continue
        x = brentq(f, xs[i], xs[i + 1], xtol=1e-12, rtol=1e-14, maxiter=200)
        if abs(f(x)) <= tol:
            out.append(x)
    return out


def _switch(edge_of, xl, el, xr, er, tol=1e-6):
    """Bisection for the point where the entry edge changes between xl and xr."""
    while abs(xr - xl) > tol:
        xm = 0.5 * (xl + xr)
        em = edge_of(xm)
        if em == el:
            xl = xm
        else:
            xr, er = xm, em
    return xl, xr


@figure("figure_exact_travelling_edge", page="sect3")
def figure_exact_travelling_edge(path, phi=PHI, chi_gamma=CHI_GAMMA, a=A, b=B, travel=TRAVEL,
                                 lines=(-0.9, -0.5, 0.0, 0.5, 0.9), n_coarse=13):
    r"""The travelling edge :math:`\gamma_\Sigma(\boldsymbol x, s) = \Sigma(\boldsymbol x) - s = 0`
    (29) on both patches at several travelled distances :math:`s`.

    Lines: level sets of the closed-form :math:`\Sigma` of the generated
    evaluators (on the rectangle drawn region by region, since :math:`\Sigma`
    jumps across :math:`\mathcal C_3`); behind each line lies
    :math:`\mathscr P^-` (30), ahead of it :math:`\mathscr P^+` (35).  Markers:
    the points of the lines :math:`y` = const (``lines``, in units of
    :math:`b`) where the elapsed distance of the independent solver equals
    :math:`s`: its :math:`\Sigma` is sampled at ``n_coarse`` points per line,
    the points where the entry edge changes are located by bisection, and the
    roots are found by Brent's method on the solver's :math:`\Sigma` alone.
    The closed-form roots on the same lines are found the same way on the
    evaluator; the two sets are matched.

    Returns
    -------
    str
        The inputs, the numbers of roots and the largest distance (m) between
        matched roots of the closed form and of the independent solver.
    """
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    pg = chi_gamma * phi
    levels = [t * a for t in travel]
    colours = ["#1b4f9c", "#2a9d5c", "#e07b00", "#d1495b", "#7b3fa0", "#444444"]
    fig = Figure(figsize=(11.6, 5.5))
    axes = fig.subplots(1, 2)
    worst = 0.0
    n_mp = n_cf = n_unmatched = calls = 0
    sig_max = {}
    for ax, patch in zip(axes, _PATCHES):
        # rows clustered towards the lateral edges, where the wedge of P3 is thin
        X, Y = np.meshgrid(a * np.linspace(-1, 1, 451) * _SHRINK,
                           b * np.sin(0.5 * np.pi * np.linspace(-1, 1, 401)) * _SHRINK)
        inside = PT.inside(patch, X, Y, a, b)
        sig = np.full(X.shape, np.nan)
        _, _, sig[inside] = _steady(patch, X[inside], Y[inside], 0.0, 0.0, phi, chi_gamma, a, b)
        sig_max[patch] = float(np.nanmax(sig))
        regions = (_regions_closed_form(X, Y, pg, a, b) if patch == "rectangle"
                   else np.ones(X.shape, int))
        for k in np.unique(regions[inside]):
            Z = np.where(inside & (regions == k), sig, np.nan)
            ax.contour(1e3 * X, 1e3 * Y, Z, levels=levels, colors=colours[:len(levels)],
                       linewidths=1.5)
        ref = _Counter(_reference(patch, 0.0, 0.0, phi, chi_gamma, a, b))
        for yl in lines:
            y = yl * b
            half = a if patch == "rectangle" else a * np.sqrt(max(0.0, 1 - yl ** 2))
            x0, x1 = -half * _SHRINK, half * _SHRINK
            ax.plot(1e3 * np.array([x0, x1]), [1e3 * y] * 2, color="0.6", lw=0.5, ls=":")

            def cf_sigma(x, y=y):
                return float(_steady(patch, x, y, 0.0, 0.0, phi, chi_gamma, a, b)[2])

            cache = {}

            def mp_eval(x, y=y):
                if x not in cache:
                    r = ref.solve(x, y)
                    cache[x] = (float(r.Sigma), r.edge)
                return cache[x]

            # independent: coarse samples, edge switches located, then roots of Sigma_mp - s
            xs = list(np.linspace(x0, x1, n_coarse))
            pts = [(x, *mp_eval(x)) for x in xs]
            dense = [pts[0]]
            for (xl, sl, el), (xr, sr, er) in zip(pts, pts[1:]):
                if el != er:
                    pl, pr = _switch(lambda x: mp_eval(x)[1], xl, el, xr, er)
                    dense += [(pl, *mp_eval(pl)), (pr, *mp_eval(pr))]
                dense.append((xr, sr, er))
            # closed form: a fine scan with its regions (57)
            xf = np.linspace(x0, x1, 3001)
            sf = _steady(patch, xf, np.full_like(xf, y), 0.0, 0.0, phi, chi_gamma, a, b)[2]
            kf = (_regions_closed_form(xf, np.full_like(xf, y), pg, a, b) if patch == "rectangle"
                  else np.ones(xf.size, int))
            for s, col in zip(levels, colours):
                tol = 1e-9 * a
                r_mp = _roots(lambda x: mp_eval(x)[0] - s, [d[0] for d in dense],
                              [d[1] - s for d in dense], [d[2] for d in dense], tol)
                r_cf = _roots(lambda x: cf_sigma(x) - s, xf, sf - s, kf, tol)
                n_mp += len(r_mp)
                n_cf += len(r_cf)
                for xr in r_mp:
                    ax.plot(1e3 * xr, 1e3 * y, "o", mfc="none", mec="k", mew=1.0, ms=6, zorder=5)
                    ax.plot(1e3 * xr, 1e3 * y, "o", color=col, ms=2.5, zorder=6)
                    if r_cf:
                        worst = max(worst, min(abs(xr - xc) for xc in r_cf))
                n_unmatched += abs(len(r_mp) - len(r_cf))
        calls += ref.calls
        _outline(ax, patch, a, b)
        _leading_edges(ax, patch, pg, a, b)
        _frame(ax, a, b, pad=0.008)
        ax.set_title(rf"{patch}: $\Sigma(\boldsymbol{{x}}) = s$, $\varphi_\gamma$ = {pg:.4g} 1/m",
                     fontsize=10)
    handles = [Line2D([], [], color=c, lw=1.5, label=f"s = {t:g} a") for t, c in zip(travel, colours)]
    handles += [Line2D([], [], color="k", lw=0, marker="o", mfc="none", mec="k",
                       label=r"independent solver: $\Sigma = s$ on $y$ = const"),
                Line2D([], [], color="0.15", lw=3.2, label=r"leading edges ($s = 0$)")]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=8, framealpha=0.9)
    fig.suptitle(r"Travelling edge (29): "
                 r"$\gamma_\Sigma(\boldsymbol{x}, s) = \Sigma(\boldsymbol{x}) - s = 0$; "
                 r"$\mathscr{P}^-$ (30) behind it, $\mathscr{P}^+$ (35) ahead", fontsize=11)
    fig.tight_layout(rect=(0, 0.14, 1, 0.95))
    fig.savefig(path, dpi=_DPI)
    s_text = ", ".join(f"{t:g}a" for t in travel)
    lines_text = ", ".join(f"{v:g}" for v in lines)
    return (f"Travelling edge gamma_Sigma(x, s) = Sigma(x) - s = 0 (Eq. 29) of the exact theory on the "
            f"rectangle and the ellipse a = {a} m, b = {b} m, phi = {phi:g} 1/m, chi_gamma = {chi_gamma} "
            f"(phi_gamma = {pg:.4g} 1/m), at s = {s_text}. Lines: level sets of Sigma from the generated "
            f"evaluators exact_u_steady_<patch> (region by region on the rectangle); markers: where the "
            f"elapsed distance of the independent solver (brushsym.solvers.mp_reference, {MP_DPS} digits, "
            f"{calls} calls) equals s on the lines y/b = {lines_text}. The closed-form Sigma reaches at "
            f"most {sig_max['rectangle'] / a:.3f}a on the rectangle and {sig_max['ellipse'] / a:.3f}a on "
            f"the ellipse (sampled): beyond these distances no point lies ahead of the travelling "
            f"edge. Roots found: {n_mp} from the independent solver, {n_cf} from the closed form, "
            f"{n_unmatched} unmatched. The largest difference between closed form and independent "
            f"computation in this call, the distance between matched roots, is {_fmt(worst)} m.")
