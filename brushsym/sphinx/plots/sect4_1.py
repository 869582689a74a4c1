r"""Figures of the transient classic theory (Sect. 4.1, Eqs. 39-42).

Each figure shows the lateral deflection :math:`u_y` along the centre line
:math:`y = 0` of the rectangular patch (55) after a step in the inputs at
:math:`s = 0`, at :math:`s/(2a) = 0, 1/3, 2/3, 1`, against the normalised
distance from the leading edge :math:`\xi/(2a)` (37), as in Figs. 3-5 of the
paper (here under vanishing sliding, i.e. without friction limits).

The solid lines come from the generated evaluator
:func:`brushsym.numeric.brushsym_numeric.classic_u_rectangle` (the closed form
42); the markers come from the independent characteristic solver
:func:`brushsym.solvers.characteristics.classic_u`, which does not use any
closed form.  Each figure function writes a PNG and returns a paragraph
stating the parameters and the maximum absolute difference between the two,
computed at the marker points on :math:`y = 0` and :math:`y = b/2`, over both
deflection components.

Matplotlib is used through :class:`matplotlib.figure.Figure` and the Agg
canvas only: importing this module does not touch pyplot or the global
backend.
"""

from __future__ import annotations

import importlib
from fractions import Fraction

import numpy as np

from ...solvers.characteristics import classic_u
from ..registry import figure

__all__ = [
    "A", "B", "SIGMA_Y", "PHI", "SNAPSHOTS",
    "figure_transient_lateral_slip",
    "figure_transient_spin",
]

#: semilength of the rectangular patch, m (Figs. 1-2 of the paper)
A = 0.075
#: semiwidth of the rectangular patch, m
B = 0.05
#: lateral slip after the step, -
SIGMA_Y = 0.05
#: spin after the step, 1/m (Figs. 1-2 of the paper)
PHI = 3.33
#: snapshots s/(2a) (Figs. 4-5 of the paper)
SNAPSHOTS = (Fraction(0), Fraction(1, 3), Fraction(2, 3), Fraction(1))

_N_CURVE = 241  # points of the closed-form curves
_N_MARK = 25  # marker points of the independent solution per curve
_DPI = 110


def _closed_form():
    """The generated evaluator module (imported lazily)."""
    return importlib.import_module("brushsym.numeric.brushsym_numeric")


def _frac_text(f):
    return "0" if f == 0 else (str(f.numerator) if f.denominator == 1 else f"{f.numerator}/{f.denominator}")


def _transient_figure(path, *, sigma_y, phi, ic, title, ic_text, a=A, b=B):
    """Common body of the figure functions: evaluate, compare, draw, save."""
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    gen = _closed_form()
    xi_c = np.linspace(0.0, 2 * a, _N_CURVE)
    xi_m = np.linspace(0.0, 2 * a, _N_MARK)
    lines_y = (0.0, b / 2)

    fig = Figure(figsize=(7.4, 4.8))
    ax = fig.add_subplot(1, 1, 1)
    colours = ["#1b4f9c", "#d1495b", "#2a9d5c", "#7b3fa0"]
    maxdiff = 0.0
    handles = []
    for f, col in zip(SNAPSHOTS, colours):
        s = float(f) * 2 * a
        # closed form (generated evaluator), dense curve on y = 0
        x_c = a - xi_c
        _, uy_c = gen.classic_u_rectangle(x_c, np.zeros_like(x_c), s, 0.0, sigma_y, phi, a, b, ic)
        ax.plot(xi_c / (2 * a), 1e3 * np.asarray(uy_c), "-", color=col, lw=1.6)
        # independent solution at the markers, compared on y = 0 and y = b/2
        x_m = a - xi_m
        for yy in lines_y:
            y_m = np.full_like(x_m, yy)
            ux_g, uy_g = gen.classic_u_rectangle(x_m, y_m, s, 0.0, sigma_y, phi, a, b, ic)
            ux_n, uy_n = classic_u("rectangle", x_m, y_m, s, 0.0, sigma_y, phi, a, b, ic)
            maxdiff = max(maxdiff, float(np.max(np.abs(np.asarray(ux_g) - ux_n))),
                          float(np.max(np.abs(np.asarray(uy_g) - uy_n))))
            if yy == 0.0:
                ax.plot(xi_m / (2 * a), 1e3 * uy_n, "o", mfc="none", mec=col, mew=1.2, ms=5.5)
        if 0 < f < 1:  # travelling edge xi = s (text after Eq. 42)
            ax.axvline(float(f), color=col, lw=0.8, ls=":", alpha=0.8)
        handles.append(Line2D([], [], color=col, lw=1.6, marker="o", mfc="none", mec=col,
                              label=f"$s/(2a) = {_frac_text(f)}$"))
    handles += [Line2D([], [], color="0.25", lw=1.6, label="closed form (42): generated evaluator"),
                Line2D([], [], color="0.25", lw=0, marker="o", mfc="none", mec="0.25",
                       label="independent solver: characteristics (16)"),
                Line2D([], [], color="0.4", lw=0.8, ls=":", label=r"travelling edge $\xi = s$")]
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.set_xlim(0, 1)
    ax.set_xlabel(r"distance from the leading edge $\xi/(2a)$ (-)")
    ax.set_ylabel(r"lateral deflection $u_y$ on $y = 0$ (mm)")
    ax.set_title(title, fontsize=10)
    ax.grid(True, color="0.9", lw=0.6)
    ax.legend(handles=handles, fontsize=8, loc="best", framealpha=0.9)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)

    snaps = ", ".join(_frac_text(f) for f in SNAPSHOTS)
    return (f"Classic brush theory with vanishing sliding (Sect. 4.1, Eqs. 39-42) on the rectangular "
            f"patch a = {a} m, b = {b} m: lateral deflection u_y along y = 0 after a step at s = 0 to "
            f"sigma_x = 0, sigma_y = {sigma_y}, phi = {phi} 1/m, from the initial condition {ic_text}, "
            f"at s/(2a) = {snaps}, against xi/(2a). Solid lines: generated closed-form evaluator "
            f"classic_u_rectangle; markers: independent integration along the characteristics "
            f"(brushsym.solvers.characteristics). The maximum absolute difference between closed form "
            f"and independent solution, over both components at {_N_MARK} points per curve on y = 0 "
            f"and y = b/2, is {maxdiff:.3e} m.")


@figure("figure_transient_lateral_slip", page="sect4_1")
def figure_transient_lateral_slip(path, initial="opposite"):
    r"""Transient of :math:`u_y` on :math:`y = 0` after a step in lateral slip.

    The slip steps to :math:`\sigma_y` = :data:`SIGMA_Y` (:math:`\sigma_x = \varphi = 0`)
    at :math:`s = 0` on the rectangle :data:`A` x :data:`B`.

    Parameters
    ----------
    path : str or path-like
        Where to write the PNG.
    initial : {"opposite", "cattaneo"}
        The IC (41): ``"opposite"`` is the steady state (42a) of the opposite
        slip, :math:`u_{y0} = -\sigma_y\xi` (cf. Fig. 3 of the paper);
        ``"cattaneo"`` is a Cattaneo-like shape of opposite sign (cf. Fig. 4):
        :math:`u_{y0} = -\min(\sigma_y\xi,\ \sigma_y\xi(2a-\xi)/a)`, the adhesion
        line from the leading edge followed by a parabola vanishing at the
        trailing edge.  Both vanish on the leading edge, as Eq. (11) requires.

    Returns
    -------
    str
        A paragraph with the parameters and the maximum absolute difference
        (m) between the closed form and the independent solution.
    """
    a, sy = A, SIGMA_Y
    if initial == "opposite":
        def ic(x, y):
            x = np.asarray(x, float)
            return np.zeros_like(x + y), -sy * (a - x) + 0.0 * y
        ic_text = f"u_y0 = -sigma_y (a - x) (steady state of the opposite slip -{sy})"
    elif initial == "cattaneo":
        def ic(x, y):
            xi = a - np.asarray(x, float)
            return np.zeros_like(xi + y), -np.minimum(sy * xi, sy * xi * (2 * a - xi) / a) + 0.0 * y
        ic_text = "u_y0 = -min(sigma_y xi, sigma_y xi (2a - xi)/a) (Cattaneo-like, opposite sign)"
    else:
        raise ValueError(f"initial must be 'opposite' or 'cattaneo', not {initial!r}")
    title = (rf"Step in lateral slip: $\sigma_y$ = {-sy:g} $\to$ {sy:g}, $\sigma_x = \varphi = 0$"
             if initial == "opposite" else
             rf"Step in lateral slip to $\sigma_y$ = {sy:g} from a Cattaneo-like IC, $\sigma_x = \varphi = 0$")
    title += f"\nrectangle a = {1e3 * A:g} mm, b = {1e3 * B:g} mm, vanishing sliding (Eq. 42)"
    return _transient_figure(path, sigma_y=sy, phi=0.0, ic=ic, title=title, ic_text=ic_text)


@figure("figure_transient_spin", page="sect4_1")
def figure_transient_spin(path):
    r"""Transient of :math:`u_y` on :math:`y = 0` after a step in spin.

    The spin steps from :math:`-\varphi` to :math:`\varphi` = :data:`PHI`
    (:math:`\sigma_x = \sigma_y = 0`) at :math:`s = 0` on the rectangle
    :data:`A` x :data:`B`; the IC is the steady state (42a) of the opposite
    spin, :math:`u_{x0} = \varphi y (a - x)`, :math:`u_{y0} = -\varphi(a^2 - x^2)/2`
    (cf. Fig. 5 of the paper), which vanishes on the leading edge (11).

    Parameters
    ----------
    path : str or path-like
        Where to write the PNG.

    Returns
    -------
    str
        A paragraph with the parameters and the maximum absolute difference
        (m) between the closed form and the independent solution.
    """
    a, ph = A, PHI

    def ic(x, y):
        x, y = np.asarray(x, float), np.asarray(y, float)
        return ph * y * (a - x), -0.5 * ph * (a - x) * (a + x) + 0.0 * y

    title = (rf"Step in spin: $\varphi$ = {-ph:g} $\to$ {ph:g} 1/m, $\sigma_x = \sigma_y = 0$"
             f"\nrectangle a = {1e3 * A:g} mm, b = {1e3 * B:g} mm, vanishing sliding (Eq. 42)")
    ic_text = f"u_x0 = phi y (a - x), u_y0 = -phi (a^2 - x^2)/2 (steady state of the opposite spin -{ph})"
    return _transient_figure(path, sigma_y=0.0, phi=ph, ic=ic, title=title, ic_text=ic_text)
