r"""Figure of the full-adhesion forces of the exact theory (Appendix A).

The closed side is the generated evaluator
:func:`brushsym.numeric.brushsym_numeric.exact_forces_rectangle` /
``exact_forces_ellipse`` (fixed Gauss-Legendre quadrature in characteristic
coordinates, claims ``exact.<patch>.forces``); the independent side integrates
the characteristic ODEs (16) with :func:`brushsym.solvers.characteristics.steady_deflection`
(fixed-step RK4, backward to the leading edge and forward again) at the nodes of a
Cartesian Gauss-Legendre grid over the patch and sums k u there: it knows neither
the closed form nor the characteristic coordinates.  The classic forces (Sect. 4.1,
claim ``classic.<patch>.forces``) are drawn for comparison.
"""

from __future__ import annotations

import importlib

import numpy as np

from .exact_common import A, B, CHI_GAMMA
from ...symbolic import patches as PT
from ..registry import figure

__all__ = ["figure_exact_forces"]

_DPI = 110


def _independent(patch, sx, sy, phi, cg, k, a, b, n):
    from ...solvers import characteristics as C

    xs, ws = np.polynomial.legendre.leggauss(n)
    if patch == "rectangle":
        X, Y = (v.ravel() for v in np.meshgrid(a * xs, b * xs, indexing="ij"))
        W = (np.outer(ws, ws) * a * b).ravel()
        P = PT.RectanglePatch(a, b)
    else:
        th = np.pi / 2 * xs
        T, TH = np.meshgrid(xs, th, indexing="ij")
        Y = (b * np.sin(TH)).ravel()
        XL = (a * np.cos(TH)).ravel()
        X = XL * T.ravel()
        W = (np.outer(ws, ws) * np.pi / 2 * b * np.cos(TH)).ravel() * XL
        P = PT.EllipsePatch(a, b)
    model = C.TransportModel.exact(sx, sy, phi, cg)
    ux, uy = C.steady_deflection(X, Y, P, model, method="rk4", h=a / 200)
    qx, qy = k * np.asarray(ux), k * np.asarray(uy)
    return np.array([W @ qx, W @ qy, W @ (X * qy - Y * qx)])


@figure("figure_exact_forces", page="appA")
def figure_exact_forces(path, sigma_x=0.0, sigma_y=0.02, chi_gamma=CHI_GAMMA, k=1e7, a=A, b=B,
                        phi_max=12.0, n_markers=5, n_grid=16):
    r"""Lateral force :math:`F_y` and moment :math:`M_z` of the exact theory versus the spin
    :math:`\varphi` on the rectangle and the ellipse.

    Lines: the generated evaluators (characteristic-coordinate quadrature); markers: the
    independent ODE solution summed on an ``n_grid`` x ``n_grid`` grid; dashed: the classic
    forces.

    Returns
    -------
    str
        The inputs and the largest relative difference between the evaluators and the
        independent computation.
    """
    from matplotlib.figure import Figure

    gen = importlib.import_module("brushsym.numeric.brushsym_numeric")
    fig = Figure(figsize=(11.0, 6.6), layout="constrained")
    axes = fig.subplots(2, 2, sharex=True)
    phis = np.linspace(-phi_max, phi_max, 241)
    marks = np.linspace(-phi_max, phi_max, n_markers)
    worst = 0.0
    for j, patch in enumerate(("rectangle", "ellipse")):
        ex = np.array(getattr(gen, f"exact_forces_{patch}")(sigma_x, sigma_y, phis, chi_gamma, k, a, b))
        cl = np.array(getattr(gen, f"classic_forces_{patch}")(sigma_x, sigma_y, phis, k, a, b))
        ind = np.array([_independent(patch, sigma_x, sigma_y, p_, chi_gamma, k, a, b, n_grid)
                        for p_ in marks]).T
        at = np.array(getattr(gen, f"exact_forces_{patch}")(sigma_x, sigma_y, marks, chi_gamma, k, a, b))
        for i, (comp, unit, scale) in enumerate(((1, "N", 1.0), (2, "N m", 1.0))):
            ax = axes[i, j]
            ax.plot(phis, ex[comp] * scale, color="#1b4f9c", lw=1.6, label="exact theory (generated)")
            ax.plot(phis, cl[comp] * scale, color="0.45", lw=1.1, ls="--", label="classic theory (Sect. 4.1)")
            ax.plot(marks, ind[comp] * scale, "o", mfc="none", color="#d1495b", ms=7,
                    label=f"ODE (16) on a {n_grid}x{n_grid} grid")
            ax.grid(True, color="0.9", lw=0.6)
            ax.set_ylabel(("$F_y$" if comp == 1 else "$M_z$") + f" ({unit})")
            if i == 1:
                ax.set_xlabel(r"spin $\varphi$ (1/m)")
            if i == 0:
                ax.set_title(patch, fontsize=10)
            if i == 0 and j == 0:
                ax.legend(fontsize=7.5, loc="best")
        rel = np.max(np.abs(at - ind), axis=1) / np.max(np.abs(at), axis=1)
        worst = max(worst, float(np.max(rel[1:])))
    fig.suptitle(rf"Full-adhesion forces: $\sigma_x$ = {sigma_x:g}, $\sigma_y$ = {sigma_y:g}, "
                 rf"$\chi_\gamma$ = {chi_gamma:g}, k = {k:g} N/m$^3$, a = {a} m, b = {b} m", fontsize=10.5)
    fig.savefig(path, dpi=_DPI)
    return (f"Fy and Mz of the exact theory on the rectangle and the ellipse (a = {a} m, b = {b} m), "
            f"sigma_x = {sigma_x:g}, sigma_y = {sigma_y:g}, chi_gamma = {chi_gamma}, k = {k:g} N/m^3, "
            f"phi from {-phi_max:g} to {phi_max:g} 1/m. Lines: the generated evaluators exact_forces_rectangle "
            f"and exact_forces_ellipse; markers: the characteristic ODEs (16) integrated by RK4 "
            f"(brushsym.solvers.characteristics) at the nodes of a {n_grid} x {n_grid} Gauss-Legendre grid "
            f"over the patch, at {n_markers} spins. The largest difference between the two in this call, "
            f"relative to the largest |F_y| resp. |M_z| over the spins, is {worst:.2g} (the grid does not "
            f"follow the discontinuity of u^- across C3 and the kinks of the regions, which limits the "
            f"independent side). Dashed: the classic forces.")
