r"""Figures of the exact theory of Appendix A: the regions P1, P2, P3 of the rectangle (57) and
the steady-state deflection field on both patches.

The closed forms, the independent computation and the parameters are those of
:mod:`brushsym.sphinx.plots.exact_common`.
"""

from __future__ import annotations

import numpy as np

from ...symbolic import patches as PT
from ..registry import figure
from .exact_common import (A, B, CHI_GAMMA, MP_DPS, PHI, SIGMA_Y, _DPI, _EDGE_COLOURS, _PATCHES,
                           _REGION_NAMES, _SHRINK, _Counter, _circle, _fmt, _frame, _grid,
                           _leading_edges, _outline, _radii, _reference, _region_of_edge,
                           _regions_closed_form, _steady)

__all__ = ["figure_exact_regions", "figure_exact_steady_field"]


# --------------------------------------------------------------------------
# 2. regions of the rectangle
# --------------------------------------------------------------------------
@figure("figure_exact_regions", page="appA")
def figure_exact_regions(path, phi=PHI, chi_gamma=CHI_GAMMA, a=A, b=B, nx=19, ny=15):
    r"""Regions P1, P2, P3 of the rectangle (57) for both signs of :math:`\varphi_\gamma`.

    Each sampled point is coloured by the leading edge through which its
    characteristic enters, as found by the independent solver (the edge its
    backward trajectory first crosses); the background and the lines are the
    closed form: the regions (57) from :math:`\Gamma` (58) and the circles
    :math:`\mathcal C_1`-:math:`\mathcal C_4` (60) with the radii (59).  The
    points form an ``nx`` x ``ny`` grid, uniform in :math:`x` and clustered
    towards the lateral edges in :math:`y` (where P2 and P3 lie).

    Returns
    -------
    str
        The inputs, the fraction of sampled points classified differently,
        their distance from the region boundaries and the largest difference
        of :math:`\Sigma` (m) at the points classified alike.
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    fig = Figure(figsize=(11.6, 5.6))
    axes = fig.subplots(1, 2)
    xs = a * np.linspace(-1, 1, nx + 2)[1:-1]
    ys = b * np.sin(0.5 * np.pi * np.linspace(-1, 1, ny + 2)[1:-1])
    PX, PY = (v.ravel() for v in np.meshgrid(xs, ys))
    n_total = n_bad = calls = 0
    sig_err = 0.0
    min_dist_bad = np.inf
    min_dist = np.inf
    pale = ListedColormap(["#d6e2f5", "#fbe1c2", "#cdebd9"])
    signs_text = []
    for ax, sg in zip(axes, (1, -1)):
        ph = sg * abs(phi)
        pg = chi_gamma * ph
        ref = _Counter(_reference("rectangle", 0.0, SIGMA_Y, ph, chi_gamma, a, b))
        # closed form: background and circles
        X, Y, _ = _grid("rectangle", a, b, 451, 301)
        ax.pcolormesh(1e3 * X, 1e3 * Y, _regions_closed_form(X, Y, pg, a, b), cmap=pale, vmin=0.5,
                      vmax=3.5, shading="auto", rasterized=True)
        r1, r2, r3, r4 = _radii(pg, a, b)
        _circle(ax, pg, r2, color="k", lw=1.2)
        _circle(ax, pg, r3, color="k", lw=1.2, ls="--")
        _circle(ax, pg, r1, color="0.45", lw=0.8, ls=":")
        _circle(ax, pg, r4, color="0.45", lw=0.8, ls="-.")
        # independent classification
        cls_cf = _regions_closed_form(PX, PY, pg, a, b)
        _, _, sig_cf = _steady("rectangle", PX, PY, 0.0, SIGMA_Y, ph, chi_gamma, a, b)
        cls_mp = np.empty(PX.size, int)
        sig_mp = np.empty(PX.size)
        for i, (x, y) in enumerate(zip(PX, PY)):
            r = ref.solve(x, y)
            cls_mp[i] = _region_of_edge(r.edge, pg)
            sig_mp[i] = float(r.Sigma)
        calls += ref.calls
        G = np.sqrt(PX ** 2 + (PY - 1 / pg) ** 2)
        dist = np.minimum(np.abs(G - r2), np.where(PX < 0, np.abs(G - r3), np.inf))  # from C2, C3
        bad = cls_mp != cls_cf
        n_total += PX.size
        n_bad += int(bad.sum())
        min_dist = min(min_dist, float(dist.min()))
        if bad.any():
            min_dist_bad = min(min_dist_bad, float(dist[bad].min()))
        if (~bad).any():
            sig_err = max(sig_err, float(np.max(np.abs(sig_mp[~bad] - sig_cf[~bad]))))
        for k in (1, 2, 3):
            sel = cls_mp == k
            ax.plot(1e3 * PX[sel], 1e3 * PY[sel], "o", color=_EDGE_COLOURS[k], ms=3.6, mec="k", mew=0.3)
        if bad.any():
            ax.plot(1e3 * PX[bad], 1e3 * PY[bad], "x", color="#d1495b", ms=8, mew=1.8)
        counts = {k: int((cls_mp == k).sum()) for k in (1, 2, 3)}
        signs_text.append(f"phi_gamma = {pg:+.4g} 1/m: {counts[1]}/{counts[2]}/{counts[3]} points in "
                          f"P1/P2/P3, {int(bad.sum())} disagreeing")
        _outline(ax, "rectangle", a, b)
        _leading_edges(ax, "rectangle", pg, a, b)
        _frame(ax, a, b, pad=0.008)
        ax.set_title(rf"$\varphi_\gamma$ = {pg:+.4g} 1/m (cambering centre at y = {1e3 / pg:+.0f} mm)",
                     fontsize=10)
    handles = [Line2D([], [], color=_EDGE_COLOURS[k], lw=0, marker="o", mec="k", mew=0.3,
                      label="independent solver: " + _REGION_NAMES[k]) for k in (1, 2, 3)]
    handles += [Line2D([], [], color="k", lw=1.2, label=r"$\mathcal{C}_2$: $\Gamma = R_2^2$ (60c)"),
                Line2D([], [], color="k", lw=1.2, ls="--", label=r"$\mathcal{C}_3$: $\Gamma = R_3^2$ (60d)"),
                Line2D([], [], color="0.45", lw=0.8, ls=":", label=r"$\mathcal{C}_1$ (60b)"),
                Line2D([], [], color="0.45", lw=0.8, ls="-.", label=r"$\mathcal{C}_4$ (60e)"),
                Line2D([], [], color="0.15", lw=3.2, label="leading edges (56)"),
                Line2D([], [], color="#d1495b", lw=0, marker="x", mew=1.8, label="classifications differ")]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=7.5, framealpha=0.9)
    fig.suptitle(r"Regions (57) of the rectangle: background from $\Gamma$ (58)-(59), points from the "
                 "independent solver", fontsize=11)
    fig.tight_layout(rect=(0, 0.16, 1, 0.95))
    fig.savefig(path, dpi=_DPI)
    frac = n_bad / n_total
    bad_text = (f"the nearest disagreeing point lies {_fmt(min_dist_bad)} m from C2 or C3"
                if n_bad else f"the sampled points lie at least {_fmt(min_dist)} m from C2 and C3")
    return (f"Regions P1, P2, P3 (Eq. 57) of the rectangle a = {a} m, b = {b} m for phi = +-{abs(phi)} "
            f"1/m, chi_gamma = {chi_gamma} (phi_gamma = +-{chi_gamma * abs(phi):.4g} 1/m), at "
            f"{n_total} sampled points ({nx} x {ny} per sign). Background and lines: closed form, "
            f"Gamma (58) against the radii (59) and the circles C1-C4 (60); points: the edge through "
            f"which the independent solver (brushsym.solvers.mp_reference, {MP_DPS} digits, {calls} "
            f"calls) finds the characteristic to enter. {'; '.join(signs_text)}. The fraction of "
            f"sampled points where the two classifications disagree is {frac:.4f} ({n_bad} of "
            f"{n_total}); {bad_text}. At the points classified alike the largest difference of Sigma "
            f"between the generated evaluator exact_u_steady_rectangle and the independent solver is "
            f"{_fmt(sig_err)} m.")


# --------------------------------------------------------------------------
# 3. steady-state field
# --------------------------------------------------------------------------
@figure("figure_exact_steady_field", page="appA")
def figure_exact_steady_field(path, sigma_x=0.0, sigma_y=SIGMA_Y, phi=PHI, chi_gamma=CHI_GAMMA, a=A,
                              b=B, n_cut=13):
    r"""Steady-state deflection :math:`\boldsymbol u_t^-` (27) on the rectangle and the ellipse.

    Top: :math:`|\boldsymbol u_t^-|` from the generated evaluators (colour) with
    the deflection vectors (arrows) and the points where the independent
    solver is compared (circles).  Bottom: :math:`u_x, u_y` along the centre
    line :math:`y = 0` for :math:`\varphi` and :math:`-\varphi` (closed form:
    lines; independent solver: ``n_cut`` markers per curve).  On the rectangle
    the field jumps across :math:`\mathcal C_3` (end of Appendix A.1).

    Returns
    -------
    str
        The inputs and the largest difference (m) over both components
        between closed form and independent solution.
    """
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    fig = Figure(figsize=(11.6, 8.4), layout="constrained")
    axes = fig.subplots(2, 2, gridspec_kw={"height_ratios": [1.0, 0.9]})
    worst = 0.0
    n_points = calls = 0
    umax = 0.0
    fields = []
    for patch in _PATCHES:
        X, Y, inside = _grid(patch, a, b, 301, 201)
        ux, uy, _ = _steady(patch, X[inside], Y[inside], sigma_x, sigma_y, phi, chi_gamma, a, b)
        mag = np.full(X.shape, np.nan)
        mag[inside] = np.hypot(ux, uy)
        umax = max(umax, float(np.nanmax(mag)))
        fields.append((X, Y, mag))
    for j, patch in enumerate(_PATCHES):
        ax, axc = axes[0, j], axes[1, j]
        X, Y, mag = fields[j]
        pcm = ax.pcolormesh(1e3 * X, 1e3 * Y, 1e3 * mag, cmap="viridis", vmin=0, vmax=1e3 * umax,
                            shading="auto", rasterized=True)
        # arrows of the closed form on a coarse grid
        QX, QY, qin = _grid(patch, a, b, 13, 9)
        qx, qy = QX[qin] * 0.97, QY[qin] * 0.97
        qux, quy, _ = _steady(patch, qx, qy, sigma_x, sigma_y, phi, chi_gamma, a, b)
        ax.quiver(1e3 * qx, 1e3 * qy, qux, quy, color="w", alpha=0.85, width=0.004)
        # comparison points over the patch
        ref = _Counter(_reference(patch, sigma_x, sigma_y, phi, chi_gamma, a, b))
        MX, MY = (v.ravel() for v in np.meshgrid(a * np.linspace(-0.9, 0.9, 7),
                                                 b * np.linspace(-0.9, 0.9, 5)))
        keep = PT.inside(patch, MX, MY, a, b)
        MX, MY = MX[keep], MY[keep]
        cux, cuy, _ = _steady(patch, MX, MY, sigma_x, sigma_y, phi, chi_gamma, a, b)
        for x, y, u1, u2 in zip(MX, MY, cux, cuy):
            r = ref.solve(x, y)
            worst = max(worst, abs(float(r.ux) - u1), abs(float(r.uy) - u2))
        n_points += MX.size
        ax.plot(1e3 * MX, 1e3 * MY, "o", mfc="none", mec="#ff5a5f", mew=1.1, ms=6)
        _outline(ax, patch, a, b)
        if patch == "rectangle":  # the region boundaries C2, C3 (60c), (60d): u jumps across C3
            _, r2, r3, _ = _radii(chi_gamma * phi, a, b)
            _circle(ax, chi_gamma * phi, r2, color="w", lw=0.8, ls=":")
            _circle(ax, chi_gamma * phi, r3, color="w", lw=0.8, ls="--")
        _frame(ax, a, b, pad=0.006)
        ax.grid(False)
        ax.set_title(rf"{patch}: $|\boldsymbol{{u}}_t^-|$ and $\boldsymbol{{u}}_t^-$, "
                     rf"$\varphi$ = {phi:g} 1/m", fontsize=10)
        calls += ref.calls
        # centre-line cut, both signs of the spin
        xl = a * np.linspace(-1, 1, 401) * _SHRINK
        xm = a * np.linspace(-0.95, 0.95, n_cut)
        for ph, ls, mk in ((phi, "-", "o"), (-phi, "--", "s")):
            ref = _Counter(_reference(patch, sigma_x, sigma_y, ph, chi_gamma, a, b))
            lux, luy, _ = _steady(patch, xl, 0 * xl, sigma_x, sigma_y, ph, chi_gamma, a, b)
            mux, muy, _ = _steady(patch, xm, 0 * xm, sigma_x, sigma_y, ph, chi_gamma, a, b)
            nx_, ny_ = [], []
            for x, u1, u2 in zip(xm, mux, muy):
                r = ref.solve(x, 0.0)
                nx_.append(float(r.ux))
                ny_.append(float(r.uy))
                worst = max(worst, abs(nx_[-1] - u1), abs(ny_[-1] - u2))
            n_points += xm.size
            calls += ref.calls
            axc.plot(1e3 * xl, 1e3 * lux, ls, color="#1b4f9c", lw=1.5)
            axc.plot(1e3 * xl, 1e3 * luy, ls, color="#d1495b", lw=1.5)
            axc.plot(1e3 * xm, 1e3 * np.array(nx_), mk, mfc="none", mec="#1b4f9c", ms=5.5, mew=1.1)
            axc.plot(1e3 * xm, 1e3 * np.array(ny_), mk, mfc="none", mec="#d1495b", ms=5.5, mew=1.1)
        axc.axhline(0, color="0.6", lw=0.6)
        axc.set_xlim(-1e3 * a * 1.03, 1e3 * a * 1.03)
        axc.set_xlabel("x (mm)")
        axc.set_ylabel("deflection on y = 0 (mm)")
        axc.grid(True, color="0.9", lw=0.6)
        axc.set_title(f"{patch}: centre-line cut", fontsize=10)
        axc.legend(handles=[Line2D([], [], color="#1b4f9c", lw=1.5, label=r"$u_x$"),
                            Line2D([], [], color="#d1495b", lw=1.5, label=r"$u_y$"),
                            Line2D([], [], color="0.3", lw=1.5, marker="o", mfc="none",
                                   label=rf"$\varphi$ = {phi:g} 1/m"),
                            Line2D([], [], color="0.3", lw=1.5, ls="--", marker="s", mfc="none",
                                   label=rf"$\varphi$ = {-phi:g} 1/m")],
                   fontsize=7.5, loc="best", framealpha=0.9)
    fig.colorbar(pcm, ax=list(axes[0]), shrink=0.9, label=r"$|\boldsymbol{u}_t^-|$ (mm)")
    fig.suptitle(rf"Steady state (27) of the exact theory: $\sigma_x$ = {sigma_x:g}, "
                 rf"$\sigma_y$ = {sigma_y:g}, "
                 rf"$\chi_\gamma$ = {chi_gamma:g}; lines: generated evaluators, markers: independent solver",
                 fontsize=10.5)
    fig.savefig(path, dpi=_DPI)
    return (f"Steady-state deflection u^- (Eq. 27) of the exact theory on the rectangle and the ellipse "
            f"a = {a} m, b = {b} m, for sigma_x = {sigma_x:g}, sigma_y = {sigma_y:g}, phi = {phi:g} 1/m "
            f"(and phi = {-phi:g} 1/m on the centre-line cuts), chi_gamma = {chi_gamma}. Colour, arrows "
            f"and lines: the generated evaluators exact_u_steady_rectangle and exact_u_steady_ellipse; "
            f"markers: the independent solver (brushsym.solvers.mp_reference, {MP_DPS} digits) at "
            f"{n_points} points ({calls} calls), over the patches and on y = 0. The largest difference "
            f"between closed form and independent computation in this call, over both components, is "
            f"{_fmt(worst)} m (largest |u| on the patches {_fmt(umax)} m).")
