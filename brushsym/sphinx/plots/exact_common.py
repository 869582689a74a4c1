r"""What the figures of the exact theory share (Sect. 3, :mod:`brushsym.sphinx.plots.sect3_exact`,
and Appendix A, :mod:`brushsym.sphinx.plots.appA_exact`): the parameters, the closed form and
the independent computation, and the drawing helpers.

Every figure of the exact theory compares a closed form with an independent computation:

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
canvas only: importing these modules does not touch pyplot or the global
backend.
"""

from __future__ import annotations

import importlib

import numpy as np

from ...solvers.mp_reference import MPReference
from ...symbolic import patches as PT

__all__ = ["A", "B", "PHI", "CHI_GAMMA", "SIGMA_Y", "PHI_GAMMA_STRONG", "MP_DPS", "TRAVEL"]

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
