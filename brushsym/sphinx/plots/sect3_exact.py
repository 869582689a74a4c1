r"""Figures of the exact theory (Sect. 3 and Appendix A): characteristics,
regions, steady state and travelling edge on the rectangle and the ellipse.

Every figure compares a closed form with an independent computation:

* the closed form is the generated evaluator
  :func:`brushsym.numeric.brushsym_numeric.exact_u_steady_rectangle` or
  ``exact_u_steady_ellipse`` (the steady state (27) with :math:`\Sigma` of
  (28a), (63), (69) in the regular form of :doc:`sect3`), together with the
  formulas of the paper that need no evaluator: the circles (20b)/(26a) about
  the cambering centre and the regions (57)-(60);
* the independent computation is the arbitrary-precision characteristic solver
  :class:`brushsym.solvers.mp_reference.MPReference` (at :data:`MP_DPS`
  digits), which integrates (16) backward until the trajectory leaves the
  patch and knows neither the circles, nor the leading edges, nor the regions.

Each figure function writes a PNG and returns a paragraph stating the inputs
and the largest difference between the two measured in that call.  The
patches are those of Figs. 1-2 of the paper, :data:`A` x :data:`B`, with
:math:`\varphi` = :data:`PHI`, :math:`\chi_\gamma` = :data:`CHI_GAMMA` unless a
figure says otherwise.

Matplotlib is used through :class:`matplotlib.figure.Figure` and the Agg
canvas only: importing this module does not touch pyplot or the global
backend.
"""

from __future__ import annotations

import importlib

import numpy as np
from scipy.optimize import brentq

from ...solvers.mp_reference import MPReference
from ...symbolic import patches as PT
from ..registry import figure

__all__ = [
    "A", "B", "PHI", "CHI_GAMMA", "SIGMA_Y", "PHI_GAMMA_STRONG", "MP_DPS", "TRAVEL",
    "figure_exact_circles",
    "figure_exact_regions",
    "figure_exact_steady_field",
    "figure_exact_travelling_edge",
]

#: semilength of both patches, m (Figs. 1-2 of the paper)
A = 0.075
#: semiwidth of both patches, m
B = 0.05
#: total spin, 1/m (Figs. 1-2 of the paper)
PHI = 3.33
#: camber ratio, - (Figs. 1-2 of the paper): phi_gamma = chi_gamma phi, phi_psi = (1 - chi_gamma) phi
CHI_GAMMA = 0.9
#: lateral slip of the steady-state field, -
SIGMA_Y = 0.05
#: camber spin of the figure of the characteristics, 1/m (:math:`b|\varphi_\gamma| = 0.6`: visibly curved)
PHI_GAMMA_STRONG = 12.0
#: digits of the independent solver
MP_DPS = 20
#: travelled distances of the travelling edge, in units of a
TRAVEL = (0.25, 0.5, 1.0, 1.5, 2.0)

_DPI = 110
_PATCHES = ("rectangle", "ellipse")
_SHRINK = 1 - 1e-10  # boundary points are moved inside by this relative amount
_EDGE_COLOURS = {1: "#1b4f9c", 2: "#e07b00", 3: "#2a9d5c", 0: "#d1495b"}
_REGION_NAMES = {1: r"$\mathscr{P}_1$: enters through $x = a$ (56a)",
                 2: r"$\mathscr{P}_2$: enters through $y = b\,\mathrm{sgn}\,\varphi_\gamma$ (56b)",
                 3: r"$\mathscr{P}_3$: enters through $y = -b\,\mathrm{sgn}\,\varphi_\gamma$ (56c)"}


# --------------------------------------------------------------------------
# closed forms and independent solver
# --------------------------------------------------------------------------
def _evaluator(patch):
    """The generated closed-form evaluator ``exact_u_steady_<patch>``."""
    gen = importlib.import_module("brushsym.numeric.brushsym_numeric")
    fn = getattr(gen, f"exact_u_steady_{patch}", None)
    if fn is None:
        raise RuntimeError(f"brushsym.numeric.brushsym_numeric has no exact_u_steady_{patch}: "
                           f"run 'brushsym codegen'")
    return fn


def _steady(patch, x, y, sigma_x, sigma_y, phi, chi_gamma, a, b):
    """Closed-form steady state: (ux, uy, Sigma) as float arrays."""
    x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
    r = _evaluator(patch)(x, y, sigma_x, sigma_y, phi, chi_gamma, a, b)
    return (np.asarray(r.ux, float), np.asarray(r.uy, float), np.asarray(r.Sigma, float))


def _reference(patch, sigma_x, sigma_y, phi, chi_gamma, a, b):
    return MPReference(patch, a, b, sigma_x, sigma_y, phi, chi_gamma, dps=MP_DPS)


class _Counter:
    """Calls of the independent solver (reported in the captions)."""

    def __init__(self, ref):
        self.ref = ref
        self.calls = 0

    def solve(self, x, y, s=None):
        self.calls += 1
        return self.ref.solve(float(x), float(y), s)


def _region_of_edge(edge, sg):
    """Region (57) named by the edge through which the characteristic enters."""
    if edge == "x=a":
        return 1
    if edge in ("y=b", "y=-b"):
        return 2 if (edge == "y=b") == (sg > 0) else 3
    return 0  # x = -a, the IC or anything unexpected


def _regions_closed_form(x, y, pg, a, b):
    r"""Regions (57) of the rectangle from :math:`\Gamma` (58) and the radii (59):
    1, 2 or 3 (P3 first where P2 and P3 overlap, cf. the erratum on (57b)-(57c))."""
    sg = np.sign(pg)
    G = x ** 2 + (y - 1 / pg) ** 2
    R1 = b * sg - 1 / pg
    R3 = b * sg + 1 / pg
    in2 = (R1 ** 2 < G) & (G < R1 ** 2 + a ** 2)
    in3 = (R3 ** 2 < G) & (G < R3 ** 2 + a ** 2) & (x < 0)
    return np.where(in3, 3, np.where(in2, 2, 1))


def _radii(pg, a, b):
    """|R_1| ... |R_4| of (59)."""
    sg = np.sign(pg)
    R1, R3 = b * sg - 1 / pg, b * sg + 1 / pg
    return abs(R1), float(np.hypot(R1, a)), abs(R3), float(np.hypot(R3, a))


# --------------------------------------------------------------------------
# drawing helpers
# --------------------------------------------------------------------------
def _outline(ax, patch, a, b, **kw):
    kw = {"color": "0.15", "lw": 1.1, **kw}
    if patch == "rectangle":
        ax.plot(1e3 * np.array([-a, a, a, -a, -a]), 1e3 * np.array([-b, -b, b, b, -b]), **kw)
    else:
        t = np.linspace(0, 2 * np.pi, 361)
        ax.plot(1e3 * a * np.cos(t), 1e3 * b * np.sin(t), **kw)


def _leading_edges(ax, patch, pg, a, b, **kw):
    """The leading edges (56) and (66a), drawn thick."""
    kw = {"color": "0.15", "lw": 3.2, "solid_capstyle": "butt", "zorder": 4, **kw}
    sg = np.sign(pg)
    if patch == "rectangle":
        ax.plot([1e3 * a, 1e3 * a], [-1e3 * b, 1e3 * b], **kw)
        ax.plot([0, 1e3 * a], [1e3 * b * sg] * 2, **kw)
        ax.plot([-1e3 * a, 0], [-1e3 * b * sg] * 2, **kw)
    else:
        t = np.linspace(-np.pi / 2, np.pi / 2, 181)
        ax.plot(1e3 * a * np.cos(t), 1e3 * b * np.sin(t), **kw)


def _circle(ax, pg, radius, **kw):
    t = np.linspace(0, 2 * np.pi, 2001)
    ax.plot(1e3 * radius * np.cos(t), 1e3 * (1 / pg + radius * np.sin(t)), **kw)


def _grid(patch, a, b, nx, ny):
    """A regular grid over the bounding box and the mask of the points in the patch
    (those on the boundary moved inside by the relative amount _SHRINK)."""
    xs = np.linspace(-a, a, nx) * _SHRINK
    ys = np.linspace(-b, b, ny) * _SHRINK
    X, Y = np.meshgrid(xs, ys)
    return X, Y, PT.inside(patch, X, Y, a, b)


def _frame(ax, a, b, pad=0.012, top=None):
    ax.set_aspect("equal")
    ax.set_xlim(-1e3 * (a + pad), 1e3 * (a + pad))
    ax.set_ylim(-1e3 * (b + pad), 1e3 * (top if top is not None else b + pad))
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.grid(True, color="0.92", lw=0.5)


def _fmt(v):
    return f"{v:.3e}"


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
