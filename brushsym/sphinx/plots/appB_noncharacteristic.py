r"""Figure of Appendix B.1: the Jacobian determinant of the BC along the boundary of each patch.

The closed form is :math:`\det\mathbf J_0` of
the claims ``noncharacteristic.exact_rectangle`` and ``noncharacteristic.exact_ellipse``
of the registry (the flux (71) of the velocity
field (2a) through the boundary, parametrised counter-clockwise: unit speed on
the sides of the rectangle, :math:`(a\cos\theta, b\sin\theta)` on the ellipse),
coloured by the classification of Definition 2.1 (9) that its sign gives.

The independent computation is :math:`\det\partial(x, y)/\partial(\rho_2, \varsigma)`
by central differences of the characteristic map obtained by integrating the
trajectory ODE (16b) with SciPy (``DOP853``) from boundary points, at
:math:`\varsigma = a/3`: it checks the closed form and, since it is taken away
from the boundary, that :math:`\det\mathbf J` is constant along the characteristics
(the field is solenoidal).  The velocity field is that of the independent
solver, :meth:`brushsym.solvers.characteristics.TransportModel.velocity`.

The figure function writes a PNG and returns a paragraph stating the inputs and
the largest difference between the two measured in that call.  Matplotlib is
used through :class:`matplotlib.figure.Figure` only.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from ...solvers.characteristics import TransportModel
from ...symbolic import symbols as S
from ..registry import figure

__all__ = ["A", "B", "SPINS_RECTANGLE", "SPINS_ELLIPSE", "FD_STEP", "boundary_det", "fd_boundary_det",
           "figure_noncharacteristic_boundary"]

#: semilength of both patches, m (Figs. 1-2 of the paper)
A = 0.075
#: semiwidth of both patches, m
B = 0.05
#: camber spins of the rectangle's panels, 1/m: the classic field, Figs. 1-2 (0.9 x 3.33), and
#: :math:`b|\varphi_\gamma| = 1.5 > 1`, where the front and rear sides change classification
SPINS_RECTANGLE = (0.0, 2.997, 30.0)
#: camber spins of the ellipse's panels, 1/m: the last one violates
#: :math:`a^2 \le b(b + 1/|\varphi_\gamma|)`
SPINS_ELLIPSE = (0.0, 2.997, 18.0)
#: step of the central differences, in units of a
FD_STEP = 1e-4

_DPI = 110
_COLOURS = {"leading": "#1b4f9c", "neutral": "0.1", "trailing": "#d1495b"}


def _sides(a, b):
    """(name, start point, unit tangent, length) of the sides, counter-clockwise from (a, -b)."""
    return [("x = a", (a, -b), (0.0, 1.0), 2 * b), ("y = b", (a, b), (-1.0, 0.0), 2 * a),
            ("x = -a", (-a, b), (0.0, -1.0), 2 * b), ("y = -b", (-a, -b), (1.0, 0.0), 2 * a)]


#: the order of the sides in the derived form of the claim ``noncharacteristic.exact_rectangle``
_RECTANGLE_SIDES = ("x = a", "y = b", "x = -a", "y = -b")


@cache
def _closed_forms():
    """The closed forms of det J_0 as NumPy functions: the derived forms of the claims
    ``noncharacteristic.exact_rectangle`` (one entry a side, in the order of
    :data:`_RECTANGLE_SIDES`, in (x, y)) and ``noncharacteristic.exact_ellipse`` (in theta),
    read from the registry."""
    from brushsym.verification.claims import REGISTRY

    x, y, a, b, pg = S.x, S.y, S.a, S.b, S.phi_gamma
    theta = sp.Symbol("theta", real=True)
    sides = REGISTRY.get("noncharacteristic.exact_rectangle").build().derived
    rect = {k: sp.lambdify((x, y, a, b, pg), v, "numpy") for k, v in zip(_RECTANGLE_SIDES, sides)}
    det = REGISTRY.get("noncharacteristic.exact_ellipse").build().derived
    ell = sp.lambdify((theta, a, b, pg), det, "numpy")
    return rect, ell


def boundary_det(patch, phi_gamma, a=A, b=B, n=400):
    """Closed-form det J_0 along the boundary: (position in [0, 1), x, y, det J_0), counter-clockwise
    from (a, 0) on the ellipse and from (a, -b) on the rectangle (unit-speed sides)."""
    rect, ell = _closed_forms()
    if patch == "ellipse":
        th = (np.arange(n) + 0.5) * (2 * np.pi / n)
        det = ell(th, a, b, phi_gamma) * np.ones_like(th)
        return th / (2 * np.pi), a * np.cos(th), b * np.sin(th), det
    pos, xs, ys, dets = [], [], [], []
    per = 4 * (a + b)
    done = 0.0
    for name, (x0, y0), (tx, ty), L in _sides(a, b):
        t = (np.arange(n // 4) + 0.5) / (n // 4) * L
        px, py = x0 + t * tx, y0 + t * ty
        pos.append((done + t) / per)
        xs.append(px)
        ys.append(py)
        dets.append(rect[name](px, py, a, b, phi_gamma) * np.ones_like(px))
        done += L
    return tuple(np.concatenate(v) for v in (pos, xs, ys, dets))


def fd_boundary_det(patch, phi_gamma, positions, a=A, b=B, step=FD_STEP):
    """det d(x, y)/d(rho_2, varsigma) at varsigma = a/3 by central differences of the trajectories of
    (16b) integrated with SciPy from the boundary points at ``positions`` (same convention as
    :func:`boundary_det`) and their neighbours at rho_2 +- h; h = step * a (the ellipse: step in theta)."""
    model = TransportModel.exact(phi=phi_gamma, chi_gamma=1.0)
    positions = np.asarray(positions, float)
    h = step * a if patch == "rectangle" else step

    def point(pos):
        if patch == "ellipse":
            th = 2 * np.pi * pos
            return a * np.cos(th), b * np.sin(th)
        per = 4 * (a + b)
        arc = pos * per
        out_x, out_y = np.empty_like(arc), np.empty_like(arc)
        done = 0.0
        for _, (x0, y0), (tx, ty), L in _sides(a, b):
            m = (arc >= done) & (arc < done + L + 1e-15) if done + L < per else (arc >= done)
            out_x[m], out_y[m] = x0 + (arc[m] - done) * tx, y0 + (arc[m] - done) * ty
            done += L
        return out_x, out_y

    dpos = h / (4 * (a + b)) if patch == "rectangle" else h / (2 * np.pi)
    starts = [point(positions - dpos), point(positions + dpos), point(positions)]
    y0 = np.concatenate([np.concatenate([sx, sy]) for sx, sy in starts])
    n = len(positions)

    def rhs(t, Y):
        out = np.empty_like(Y)
        for k in range(3):
            px, py = Y[2 * n * k:2 * n * k + n], Y[2 * n * k + n:2 * n * (k + 1)]
            vx, vy = model.velocity(px, py, t)
            out[2 * n * k:2 * n * k + n], out[2 * n * k + n:2 * n * (k + 1)] = vx, vy
        return out

    sig = a / 3
    sol = solve_ivp(rhs, (0.0, sig + a * step), y0, method="DOP853", rtol=1e-13, atol=1e-16,
                    dense_output=True)
    end, endp, endm = sol.sol(sig), sol.sol(sig + a * step), sol.sol(sig - a * step)

    def xy(Y, k):
        return Y[2 * n * k:2 * n * k + n], Y[2 * n * k + n:2 * n * (k + 1)]

    (xm, ym), (xp_, yp_) = xy(end, 0), xy(end, 1)
    dxr, dyr = (xp_ - xm) / (2 * h), (yp_ - ym) / (2 * h)
    (xsp, ysp), (xsm, ysm) = xy(endp, 2), xy(endm, 2)
    dxs, dys = (xsp - xsm) / (2 * a * step), (ysp - ysm) / (2 * a * step)
    return dxr * dys - dyr * dxs


def _classify(det, tol):
    return np.where(det > tol, 1, np.where(det < -tol, -1, 0))


def _neutral_positions(patch, pg, a, b):
    """Exact zeros of det J_0 on the boundary (the corners of the rectangle excluded)."""
    out = []
    if patch == "ellipse":
        out += [0.25, 0.75]
        if pg != 0 and abs(pg) * abs(a * a - b * b) > b:
            t = -b / (pg * (a * a - b * b))
            for th in (np.arcsin(t), np.pi - np.arcsin(t)):
                out.append((th % (2 * np.pi)) / (2 * np.pi))
        return sorted(out)
    per = 4 * (a + b)
    out += [(2 * b + a) / per, (2 * b + 2 * a + 2 * b + a) / per]  # (0, b), (0, -b)
    if pg != 0 and abs(1 / pg) < b:
        yc = 1 / pg
        out += [(yc + b) / per, (2 * b + 2 * a + (b - yc)) / per]  # (a, 1/phi_gamma), (-a, 1/phi_gamma)
    return sorted(out)


@figure("figure_noncharacteristic_boundary", page="appB_noncharacteristic", claims=('noncharacteristic.exact_rectangle', 'noncharacteristic.exact_ellipse'))
def figure_noncharacteristic_boundary(path, a=A, b=B, spins_rectangle=SPINS_RECTANGLE,
                                      spins_ellipse=SPINS_ELLIPSE, n_markers=48):
    r"""det J_0 along the boundary of the rectangle and of the ellipse for a few camber spins.

    Lines: closed form, coloured by the sign (leading > 0, neutral = 0, trailing < 0; Def. 2.1);
    black diamonds: the exact neutral points; open circles: finite differences of the integrated
    characteristic map at :math:`\varsigma = a/3`.

    Returns
    -------
    str
        The inputs and the largest difference between closed form and finite differences.
    """
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    fig = Figure(figsize=(12.4, 6.6))
    axes = fig.subplots(2, 3)
    worst = 0.0
    n_fd = 0
    per_rect = 4 * (a + b)
    parts = []
    for row, (patch, spins) in enumerate((("rectangle", spins_rectangle), ("ellipse", spins_ellipse))):
        for col, pg in enumerate(spins):
            ax = axes[row, col]
            pos, _, _, det = boundary_det(patch, pg, a, b)
            scale = max(float(np.max(np.abs(det))), 1e-30)
            cls = _classify(det, 1e-12 * scale)
            # break the line at the corners of the rectangle
            cut = _corner_breaks(patch, pos, a, b)
            pos_b, det_b, cls_b = (np.insert(v, cut, np.nan) for v in (pos, det, cls.astype(float)))
            targets = [ax]
            if patch == "ellipse" and pg != 0 and abs(pg) * abs(a * a - b * b) > b:
                ins = ax.inset_axes([0.40, 0.56, 0.40, 0.38], zorder=10)
                ins.set_facecolor("white")
                ins.set_xlim(0.64, 0.86)
                ins.set_xticks([0.65, 0.75, 0.85])
                zoom = np.abs(det[(pos > 0.64) & (pos < 0.86)]).max()
                ins.set_ylim(-1.3 * zoom, 1.3 * zoom)
                ins.tick_params(labelsize=6)
                ins.set_title("zoom: the bottom of the ellipse", fontsize=6.5)
                targets.append(ins)
            for tgt in targets:
                for k, name in ((1, "leading"), (0, "neutral"), (-1, "trailing")):
                    d = np.where(cls_b == k, det_b, np.nan)
                    tgt.plot(pos_b, d, "-", color=_COLOURS[name], lw=2.6 if k == 0 else 1.8)
                tgt.axhline(0, color="0.6", lw=0.6)
                if not (patch == "rectangle" and pg == 0):  # there the whole lateral sides are neutral
                    for npos in _neutral_positions(patch, pg, a, b):
                        tgt.plot(npos, 0, "D", color="k", ms=5, zorder=5)
            mk = (np.arange(n_markers) + 0.5) / n_markers
            fd = fd_boundary_det(patch, pg, mk, a, b)
            # closed form at the marker positions
            if patch == "ellipse":
                _, ell = _closed_forms()
                cf = ell(2 * np.pi * mk, a, b, pg) * np.ones_like(mk)
            else:
                cf = _rect_at(mk, pg, a, b)
            err = float(np.max(np.abs(fd - cf)))
            worst = max(worst, err)
            n_fd += len(mk)
            for tgt in targets:
                tgt.plot(mk, fd, "o", mfc="none", mec="k", mew=0.8, ms=4.5, zorder=6)
            if patch == "rectangle":
                for c in np.cumsum([2 * b, 2 * a, 2 * b])[:3] / per_rect:
                    ax.axvline(c, color="0.75", lw=0.6, ls="--")
                ax.set_ylabel(r"$\det\mathbf{J}_0$ (unit-speed sides)", fontsize=8.5)
                where = "sides x = a | y = b | x = -a | y = -b"
            else:
                ax.set_ylabel(r"$\det\mathbf{J}_0$ in $\theta$ (m)", fontsize=8.5)
                where = r"$\theta/2\pi$ from $(a, 0)$"
            ax.set_xlim(0, 1)
            ax.set_xlabel(f"boundary, counter-clockwise ({where})", fontsize=8)
            lab = "classic field $-\\hat e_x$" if pg == 0 else rf"$\varphi_\gamma$ = {pg:g} 1/m"
            ax.set_title(f"{patch}: {lab}, $b|\\varphi_\\gamma|$ = {b * abs(pg):.2g}", fontsize=9.5)
            ax.grid(True, color="0.93", lw=0.5)
            n_lead = int(np.sum(cls == 1))
            parts.append(f"{patch}, phi_gamma = {pg:g} 1/m: {n_lead} of {len(cls)} boundary samples leading, "
                         f"{int(np.sum(cls == 0))} neutral, {int(np.sum(cls == -1))} trailing, "
                         f"{len(_neutral_positions(patch, pg, a, b))} neutral points, largest difference "
                         f"{err:.2e}")
    handles = [Line2D([], [], color=_COLOURS["leading"], lw=1.8, label=r"leading: $\det\mathbf{J}_0 > 0$ (9a)"),
               Line2D([], [], color=_COLOURS["neutral"], lw=2.6, label=r"neutral: $\det\mathbf{J}_0 = 0$ (9b)"),
               Line2D([], [], color=_COLOURS["trailing"], lw=1.8, label=r"trailing: $\det\mathbf{J}_0 < 0$ (9c)"),
               Line2D([], [], color="k", lw=0, marker="D", ms=5, label="neutral points (exact)"),
               Line2D([], [], color="k", lw=0, marker="o", mfc="none", ms=4.5,
                      label=r"finite differences of the integrated map at $\varsigma = a/3$")]
    fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=8, framealpha=0.9)
    fig.suptitle(r"Jacobian determinant of the BC along the boundary, $a$ = "
                 f"{1e3 * a:g} mm, $b$ = {1e3 * b:g} mm", fontsize=11)
    fig.tight_layout(rect=(0, 0.06, 1, 0.96))
    fig.savefig(path, dpi=_DPI)
    return (f"det J_0 of (19), (70)-(71) along the boundary of the rectangle and the ellipse a = {a} m, "
            f"b = {b} m, for the camber spins phi_gamma = {', '.join(f'{p:g}' for p in spins_rectangle)} 1/m "
            f"(rectangle) and {', '.join(f'{p:g}' for p in spins_ellipse)} 1/m (ellipse); phi_gamma = 0 is "
            f"the classic field -e_x. Lines: closed form, coloured by its sign (Definition 2.1); diamonds: "
            f"its exact zeros; circles: {n_fd} values of det d(x, y)/d(rho_2, varsigma) at varsigma = a/3 by "
            f"central differences (step {FD_STEP:g} a) of the trajectories of (16b) integrated with SciPy "
            f"DOP853. " + "; ".join(parts) + f". The largest difference between closed form and independent "
            f"computation in this call is {worst:.3e} (m on the ellipse, dimensionless on the rectangle).")


def _rect_at(positions, pg, a, b):
    rect, _ = _closed_forms()
    per = 4 * (a + b)
    arc = np.asarray(positions, float) * per
    out = np.empty_like(arc)
    done = 0.0
    for name, (x0, y0), (tx, ty), L in _sides(a, b):
        m = (arc >= done) & (arc < done + L)
        px, py = x0 + (arc[m] - done) * tx, y0 + (arc[m] - done) * ty
        out[m] = rect[name](px, py, a, b, pg)
        done += L
    return out


def _corner_breaks(patch, pos, a, b):
    """Indices before which the line is broken: the corners of the rectangle."""
    if patch != "rectangle":
        return np.array([], int)
    corners = np.cumsum([2 * b, 2 * a, 2 * b]) / (4 * (a + b))
    return np.searchsorted(pos, corners)
