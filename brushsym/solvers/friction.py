r"""Steady state with limited friction: bristle deflection, shear stress, forces and moment.

The steady-state problem of Sect. 2 with a finite friction coefficient
:math:`\mu` is solved along the characteristics, from the leading edge, for
constant slips :math:`\sigma_x, \sigma_y`, spin :math:`\varphi` and camber
ratio :math:`\chi_\gamma` (:math:`\chi_\psi = 1 - \chi_\gamma`), in the classic
theory (Sect. 4: straight characteristics :math:`y = \eta`, no turning
coupling) and in the exact theory (Sect. 3: characteristic circles (26a) about
the cambering centre :math:`(0, 1/\varphi_\gamma)`, Eq. 22, coupling
:math:`\mathbf A_{\varphi_\psi}\boldsymbol u_t`), on the rectangle (55) and on
the ellipse (65).

.. rubric:: The law along a characteristic

In steady state :math:`\partial_s\boldsymbol u_t = 0` and, with :math:`\varsigma`
the distance travelled by the bristle since it entered the patch,
:math:`(\bar{\boldsymbol v}_t\cdot\nabla_t)\boldsymbol u_t = d\boldsymbol u_t/d\varsigma`;
the micro-sliding velocity (1) is

.. math::
    \bar{\boldsymbol v}_s = \frac{d\boldsymbol u_t}{d\varsigma} - \boldsymbol f, \qquad
    \boldsymbol f = \boldsymbol\sigma + \mathbf A_\varphi\,(\boldsymbol x + \chi_\psi\boldsymbol u_t).

*Adhesion* (4a): :math:`\bar{\boldsymbol v}_s = 0`, i.e. the ODE (16c) / (39),
while :math:`\|\mathbf K_t\boldsymbol u_t\| \le \mu q_z`.  *Sliding* (4b), (5):
:math:`\mathbf K_t\boldsymbol u_t = \mu q_z\hat{\boldsymbol s}_t` with
:math:`\bar{\boldsymbol v}_s = -\lambda\hat{\boldsymbol s}_t`, :math:`\lambda = \bar v_s > 0`, so that

.. math::
    \frac{d\boldsymbol u_t}{d\varsigma} = \boldsymbol f - \lambda\,\hat{\boldsymbol s}_t,
    \qquad \mathbf K_t\boldsymbol u_t = \mu q_z\hat{\boldsymbol s}_t .

The sliding direction is *not* assumed: it is the unknown of this differential
law on the friction bound (its derivation and the sign condition
:math:`\lambda > 0 \iff` the adhesion solution would leave the bound are the
claims of :mod:`brushsym.derivations.sect3_friction`).  Transition to
sliding keeps :math:`\boldsymbol u_t` continuous (14); where :math:`\lambda`
would become negative the bristle re-adheres.

.. rubric:: Discretisation

Each characteristic is cut into ``n`` equal steps of :math:`\varsigma`.  The
law is integrated by the second-order backward differentiation formula (BDF2,
the first step by the trapezoidal rule) written as a *return map*: with
:math:`c = 2h/3` and
:math:`\boldsymbol T = \tfrac43\boldsymbol u_n - \tfrac13\boldsymbol u_{n-1} + c(\boldsymbol\sigma + \mathbf A_\varphi\boldsymbol x_{n+1})`,
the adhesion step solves :math:`(\mathbf I - c\chi_\psi\mathbf A_\varphi)\boldsymbol u_{n+1} = \boldsymbol T`;
if that violates the bound, the sliding step solves
:math:`[(\mathbf I - c\chi_\psi\mathbf A_\varphi)\,\mu q_z\mathbf K_t^{-1} + c\lambda\mathbf I]\,\hat{\boldsymbol s} = \boldsymbol T`,
:math:`\|\hat{\boldsymbol s}\| = 1`, for :math:`\lambda > 0` (closed form for an
isotropic :math:`\mathbf K_t`, bisection otherwise).  The implicit step is
stable where the law is stiff (:math:`q_z \to 0` at the trailing edge, where
the direction relaxes at the rate :math:`k\|\boldsymbol f\|/(\mu q_z)`), and
:math:`\lambda \ge 0` in the step is exactly the complementarity of (4a)/(4b),
so sliding onset and re-adhesion need no separate detection.

Forces and moment are quadratures in characteristic coordinates.  The flow
(2a) is area preserving (:math:`\nabla_t\cdot\bar{\boldsymbol v}_t = 0`).  In the exact
theory each circle about the cambering centre is labelled by its foot :math:`\eta` (where it
crosses :math:`x = 0`) and the bristle by its travel :math:`\varsigma` from the foot; then
:math:`dA = (1 - |\varphi_\gamma|\eta)\,d\eta\,d\varsigma` and the positions are regular
functions of :math:`\varphi_\gamma` whose member at :math:`\varphi_\gamma = 0` is the straight
lines (see the docs page *Limited friction in steady state*): Simpson's rule in :math:`\varsigma`, Gauss-Legendre in
:math:`\eta` on panels between the feet where the arcs change edges (a change of variable on each
panel removes its square-root ends, see :func:`_arcs`).  In the classic theory :math:`dA = d\xi\,d\eta`
with :math:`\xi` the distance from the leading edge (37); on the ellipse :math:`\eta = b\sin t`.

.. rubric:: Self-checks and error estimate

Every result passes :func:`check_result` (the grid's area against the patch's and the
quadrature's load against :math:`F_z`, both to 0.1 %; the friction bound at every node; the
force bound :math:`\|\boldsymbol F\| \le \mu\sum w q_z`; finiteness) or
:class:`~brushsym.errors.InputError` names the failed check.  ``err_F``, ``err_Mz`` estimate the
discretisation error: the sum of the differences to a run at half the steps and to one at half
the characteristics.

Everything is vectorised over the operating points and the characteristics:
a whole Gough family is one call of :func:`steady_forces`.

Units: SI (m, N, Pa, N/m^3); slips dimensionless, spin in 1/m.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Optional

import numpy as np

from ..errors import InputError, require
from ..symbolic.pressure import PatchPressure
from ..symbolic.patches import EQ, area, gauge, half_length, inside

__all__ = [
    "PRESSURES",
    "Pressure",
    "make_pressure",
    "Characteristics",
    "characteristics",
    "line",
    "SteadyResult",
    "steady_state",
    "steady_forces",
    "DEFAULT_STEPS",
    "DEFAULT_LINES",
    "MAX_STEPS",
    "MAX_LINES",
    "MAX_NODES",
    "SIZE_RANGE",
    "AREA_TOL",
    "LOAD_TOL",
    "BOUND_TOL",
    "check_grid",
    "check_result",
    "patch_area",
    "ellipse_reach",
    "rectangle_corner_feet",
    "rectangle_reach",
    "arc_points",
    "arc_coordinates",
]

#: default number of steps along each characteristic
DEFAULT_STEPS = 128
#: default number of characteristics (Gauss nodes across the patch, all panels together) per
#: theory and patch: the exact theory on the rectangle has three panels and a kink of the line force
#: inside them (sliding onset), so it needs more; on the ellipse 16 lines left errors up to 0.7 % of
#: Fz at spins of 15-20 1/m, 48 keep them near 0.03 % (the accuracy study of the docs)
DEFAULT_LINES = {("classic", "rectangle"): 16, ("classic", "ellipse"): 48,
                 ("exact", "rectangle"): 64, ("exact", "ellipse"): 48}

#: built-in pressure distributions
PRESSURES = ("parabolic", "biparabolic", "paraboloid")

#: largest steps n along a characteristic and number m of characteristics accepted
MAX_STEPS = 20000
MAX_LINES = 4000
#: largest number of nodes of one call, operating points x characteristics x (steps + 1): each node
#: holds about 50 bytes of working arrays, so this caps the memory of a call near 0.5 GB
MAX_NODES = 10_000_000
#: semiaxes accepted (m): their squares and products stay representable in double precision
SIZE_RANGE = (1e-100, 1e100)
#: tolerances of the self-checks of every result: the grid's area against the patch's (relative),
#: the quadrature's load against Fz (relative), the friction bound at the nodes (relative to mu q_z,
#: plus the same fraction of the largest mu q_z)
AREA_TOL = 1e-3
LOAD_TOL = 1e-3
BOUND_TOL = 1e-9


def _kind_real(v):
    """True for a real (not boolean, not complex) number or array of them."""
    if isinstance(v, (str, bytes, bool, np.bool_)) or v is None:
        return False
    try:
        arr = np.asarray(v)
    except Exception:  # ragged sequences, objects numpy cannot convert
        return False
    return arr.dtype.kind in "iuf"


def _real(name, v, equation=None, *, positive=False, allow_inf=False, lo=None, hi=None, what=""):
    """A real scalar (int, float, numpy scalar or 0-d array) as float, or InputError."""
    label = f"{name}{' (' + what + ')' if what else ''}"
    ok = _kind_real(v) and np.ndim(v) == 0
    require(ok, f"{label} a real number (not a string, None, boolean, complex or array)", equation,
            f"{name} = {_short(v)}")
    f = float(v)
    require(not math.isnan(f) and (allow_inf or math.isfinite(f)),
            f"{label} finite (no NaN{'' if allow_inf else ' or infinity'})", equation, f"{name} = {f!r}")
    if positive:
        require(f > 0, f"{label} > 0", equation, f"{name} = {f!r}")
    if lo is not None or hi is not None:
        require((lo is None or f >= lo) and (hi is None or f <= hi),
                f"{label} in [{lo:g}, {hi:g}]", equation, f"{name} = {f!r}")
    return f


def _short(v, n=60):
    t = repr(v)
    return t if len(t) <= n else t[:n] + "..."


def _choice(name, v, options, condition, equation=None):
    require(isinstance(v, str) and v in options, condition, equation, f"{name} = {_short(v)}")
    return v


# ---------------------------------------------------------------------------
# pressure distributions
# ---------------------------------------------------------------------------
#: deprecated name of :class:`brushsym.symbolic.pressure.PatchPressure` (the pressure distributions over a
#: patch live in :mod:`brushsym.symbolic.pressure`)
Pressure = PatchPressure


def _fine_area_integral(fn, patch, a, b, n=200):
    """Independent Gauss-Legendre quadrature of fn over the patch (for normalisation)."""
    t, w = np.polynomial.legendre.leggauss(n)
    if patch == "rectangle":
        X, Y = np.meshgrid(a * t, b * t, indexing="ij")
        W = np.outer(w, w) * a * b
    else:  # polar-like map x = a r cos th, y = b r sin th
        r = 0.5 * (t + 1.0)
        wr = 0.5 * w
        th = np.pi * (t + 1.0)
        wt = np.pi * w
        R, TH = np.meshgrid(r, th, indexing="ij")
        X, Y = a * R * np.cos(TH), b * R * np.sin(TH)
        W = np.outer(wr * r, wt) * a * b
    return float(np.sum(W * np.asarray(fn(X, Y), float)))


def make_pressure(pressure, patch, a, b, Fz):
    r"""The pressure distribution ``pressure`` on ``patch``, normalised to the load ``Fz``.

    Parameters
    ----------
    pressure : {"parabolic", "biparabolic", "paraboloid"} or callable
        ``"parabolic"``: parabolic in x along each line y = const, as Eq. (49):
        :math:`q_z = q_z^*(1 - x^2/x_\mathscr{L}(y)^2)`; ``"biparabolic"``: that times
        :math:`(1 - y^2/b^2)`; ``"paraboloid"`` (ellipse only): the elliptical paraboloid
        :math:`q_z^*(1 - x^2/a^2 - y^2/b^2)`.  A callable ``q(x, y)`` (vectorised, non-negative,
        zero where the lines y = const end, :math:`x = \pm x_\mathscr{L}(y)`, as Assumption 4.2
        requires) is scaled so that its integral over the patch is ``Fz``.
    patch : {"rectangle", "ellipse"}
    a, b, Fz : float
        Semiaxes (m) and vertical load (N).
    """
    _choice("patch", patch, EQ, "patch is 'rectangle' (55) or 'ellipse' (65)")
    a = _real("a", a, EQ[patch], positive=True, lo=SIZE_RANGE[0], hi=SIZE_RANGE[1], what="semilength, m")
    b = _real("b", b, EQ[patch], positive=True, lo=SIZE_RANGE[0], hi=SIZE_RANGE[1], what="semiwidth, m")
    Fz = _real("Fz", Fz, None, positive=True, what="vertical load, N")
    if isinstance(pressure, PatchPressure):
        raise InputError("pressure passed to make_pressure is a name or a callable q(x, y)", None,
                         "a Pressure object goes directly to steady_state")
    if callable(pressure):
        raw = pressure
        _check_pressure_shape(raw, patch, a, b)
        total = _fine_area_integral(lambda x, y: _call_pressure(raw, x, y), patch, a, b)
        require(math.isfinite(total) and total > 0, "pressure integral over the patch > 0 and finite", None,
                f"integral = {total!r}")
        scale = Fz / total
        require(math.isfinite(scale) and scale > 0, "pressure normalisable to Fz (Fz / integral finite)", None,
                f"Fz / integral = {scale!r}")
        return PatchPressure(getattr(pressure, "__name__", "callable"),
                             lambda x, y: scale * _call_pressure(raw, x, y), None, Fz, patch, a, b)
    require(isinstance(pressure, str) and pressure in PRESSURES, "pressure is 'parabolic', 'biparabolic', 'paraboloid' or a callable", None,
            f"pressure = {pressure!r}")
    if pressure == "paraboloid":
        if patch == "rectangle":
            raise InputError("pressure zero on the boundary of the patch (Assumption 4.2): the elliptical "
                             "paraboloid 1 - x^2/a^2 - y^2/b^2 is negative at the corners of the rectangle",
                             "55", "use 'parabolic' or 'biparabolic' on the rectangle")
        peak = 2.0 * Fz / (math.pi * a * b)

        def fn(x, y):
            return peak * np.clip(1.0 - (x / a) ** 2 - (y / b) ** 2, 0.0, None)

        return PatchPressure("elliptical paraboloid", fn, peak, Fz, patch, a, b)
    if patch == "rectangle":
        peak = 3.0 * Fz / (8.0 * a * b) if pressure == "parabolic" else 9.0 * Fz / (16.0 * a * b)
    else:
        peak = 3.0 * Fz / (2.0 * math.pi * a * b) if pressure == "parabolic" else 2.0 * Fz / (math.pi * a * b)
    bi = pressure == "biparabolic"

    def fn(x, y):
        x, y = np.asarray(x, float), np.asarray(y, float)
        xl = half_length(patch, a, b, y)
        with np.errstate(divide="ignore", invalid="ignore"):
            px = np.where(xl > 0, 1.0 - (x / np.where(xl > 0, xl, 1.0)) ** 2, 0.0)
        q = peak * np.clip(px, 0.0, None)
        if bi:
            q = q * np.clip(1.0 - (y / b) ** 2, 0.0, None)
        return q

    return PatchPressure(f"{pressure} in x" if not bi else "bi-parabolic", fn, peak, Fz, patch, a, b)


def _call_pressure(fn, x, y):
    """A user pressure at the points (x, y): a real finite array of their shape, or InputError."""
    x = np.asarray(x, float)
    try:
        with np.errstate(all="ignore"):
            q = fn(x, np.asarray(y, float))
    except InputError:
        raise
    except Exception as exc:  # the user's function failed: say so, with its message
        raise InputError("pressure callable q(x, y) evaluates on arrays of points", None,
                         f"{type(exc).__name__}: {_short(str(exc), 120)}") from None
    require(_kind_real(q), "pressure callable q(x, y) returns real numbers", None, f"returned {_short(q)}")
    q = np.asarray(q, float)
    try:
        q = np.broadcast_to(q, x.shape)
    except ValueError:
        raise InputError("pressure callable q(x, y) returns an array of the shape of x and y", None,
                         f"shape {q.shape} for points of shape {x.shape}") from None
    return q


def _check_pressure_shape(fn, patch, a, b):
    """A user pressure must be finite, non-negative inside and zero on the boundary where the lines
    y = const end (Assumption 4.2)."""
    t = np.linspace(-1.0, 1.0, 41)
    X, Y = np.meshgrid(a * t, b * t, indexing="ij")
    if patch == "ellipse":
        keep = inside(patch, X, Y, a, b)
        X, Y = X[keep], Y[keep]
    q = _call_pressure(fn, X, Y)
    require(np.all(np.isfinite(q)), "pressure q_z finite on the patch", None)
    bad = q < 0
    require(not np.any(bad), "pressure q_z >= 0 on the patch (Assumption 4.2)", None,
            f"q_z({X[bad].flat[0]:.6g}, {Y[bad].flat[0]:.6g}) = {q[bad].flat[0]:.6g}" if np.any(bad) else "")
    # Assumption 4.2: zero where every line y = const meets the boundary, x = +-x_L(y)
    # (the edges x = +-a of the rectangle, the whole boundary of the ellipse)
    yb = b * np.linspace(-1.0, 1.0, 101)
    xb = half_length(patch, a, b, yb)
    bx, by = np.concatenate([xb, -xb]), np.concatenate([yb, yb])
    qb = _call_pressure(fn, bx, by)
    require(np.all(np.isfinite(qb)), "pressure q_z finite on the boundary of the patch", None)
    qin = np.max(np.abs(q)) if q.size else 0.0
    off = np.abs(qb) > 1e-9 * max(qin, 1e-300)
    require(not np.any(off), "pressure q_z = 0 on the boundary of the patch where the lines y = const end, "
            "x = +-x_L(y) (Assumption 4.2)",
            EQ[patch],
            f"q_z({bx[off][0]:.6g}, {by[off][0]:.6g}) = {qb[off][0]:.6g}" if np.any(off) else "")


# ---------------------------------------------------------------------------
# characteristic grids
# ---------------------------------------------------------------------------
@dataclasses.dataclass
class Characteristics:
    r"""Nodes of the characteristics that cover the patch.

    Arrays of shape ``(m, n + 1)`` (``m`` characteristics, ``n`` steps):
    positions ``x, y`` (m), and ``w`` the quadrature weight of each node (m^2,
    so that :math:`\int g\,dA \approx \sum w\,g`); ``h`` of shape ``(m,)`` is the
    step of :math:`\varsigma` (m) on each characteristic.
    """

    x: np.ndarray
    y: np.ndarray
    w: np.ndarray
    h: np.ndarray
    theory: str
    patch: str
    a: float
    b: float
    phi_gamma: float
    #: what the weights integrate to: the patch (``None``) or one line y = ``line_eta`` (per unit width)
    line_eta: Optional[float] = None

    @property
    def area(self):
        return float(self.w.sum())

    @property
    def n(self):
        """Steps along each characteristic."""
        return int(self.x.shape[1] - 1)

    @property
    def m(self):
        """Number of characteristics (split arcs count twice)."""
        return int(self.x.shape[0])


def _trapezoid(n):
    """Composite Simpson weights (n even), divided by the step."""
    t = np.ones(n + 1)
    t[1:-1:2] = 4.0
    t[2:-1:2] = 2.0
    return t / 3.0


def _gauss01(m):
    """Gauss-Legendre nodes and weights on [0, 1]."""
    t, w = np.polynomial.legendre.leggauss(m)
    return 0.5 * (t + 1.0), 0.5 * w


def _smoothstep_map(r0, r1, t, w):
    """Nodes t and weights w on [0, 1] after r = r0 + (r1 - r0)(3t^2 - 2t^3) (square-root ends at both)."""
    r = r0 + (r1 - r0) * (3 * t ** 2 - 2 * t ** 3)
    return r, w * (r1 - r0) * 6 * t * (1 - t)


def _leaning_map(r0, r1, t, w, lam):
    """Nodes t and weights w on [0, 1] after r = r0 + (r1 - r0)((1 - lam) t + lam (1 - (1 - t)^2)),
    0 <= lam <= 1: the identity at lam = 0, one-sided at lam = 1 (sqrt(r1 - r) linear in t)."""
    u = 1.0 - t
    return r0 + (r1 - r0) * ((1.0 - lam) * t + lam * (1.0 - u * u)), w * (r1 - r0) * ((1.0 - lam) + lam * 2.0 * u)


def _smoothstep_gauss(r0, r1, m):
    """Gauss-Legendre nodes on [r0, r1] after the smooth step of :func:`_smoothstep_map`."""
    return _smoothstep_map(r0, r1, *_gauss01(m))


def _leaning_gauss(r0, r1, m, lam):
    """Gauss-Legendre nodes on [r0, r1] after the map of :func:`_leaning_map`: plain Gauss-Legendre at
    lam = 0, the one-sided map of :func:`_upper_gauss` at lam = 1 (an integrand whose square-root end at
    r1 comes nearer as lam grows)."""
    return _leaning_map(r0, r1, *_gauss01(m), lam)


def _upper_gauss(r0, r1, m):
    """Gauss-Legendre nodes on [r0, r1] after r = r0 + (r1 - r0)(1 - (1 - t)^2): a square-root end at r1
    only (sqrt(r1 - r) is linear in t); :func:`_leaning_gauss` at lam = 1."""
    return _leaning_gauss(r0, r1, m, 1.0)


def rectangle_arc_panels(m):
    """Node counts of the three panels of the feet of the exact theory's arcs on the rectangle
    (:func:`_arcs`): the split arcs below the patch, the whole arcs entering through the leading edge,
    the arcs entering through the side; their sum is ``m`` from m = 9 on."""
    p0 = max(3, int(math.ceil(m / 8)))
    p2 = max(4, int(math.ceil(m / 4)))
    return [p0, max(2, m - p0 - p2), p2]


def _lines(patch, a, b, n, m):
    """Straight characteristics y = eta, from x_L(eta) to -x_L(eta) (classic theory, Sect. 4)."""
    t, wt = np.polynomial.legendre.leggauss(m)
    if patch == "rectangle":
        eta, weta = b * t, b * wt
    else:  # eta = b sin(pi t / 2): smooth integrand at the neutral points (0, +-b)
        th = 0.5 * np.pi * t
        eta, weta = b * np.sin(th), b * np.cos(th) * 0.5 * np.pi * wt
    xl = half_length(patch, a, b, eta)
    h = 2.0 * xl / n
    j = np.arange(n + 1)
    x = xl[:, None] - h[:, None] * j[None, :]
    y = np.broadcast_to(eta[:, None], x.shape).copy()
    w = weta[:, None] * h[:, None] * _trapezoid(n)[None, :]
    return x, y, w, h


def _asinc(z):
    """arcsin(z)/z (1 at z = 0), z in [0, 1]."""
    z = np.asarray(z, float)
    small = z < 1e-8
    return np.where(small, 1.0, np.arcsin(np.where(small, 0.5, z)) / np.where(small, 0.5, z))


def _atanc(z):
    """arctan(z)/z (1 at z = 0), z >= 0."""
    z = np.asarray(z, float)
    small = z < 1e-8
    return np.where(small, 1.0, np.arctan(np.where(small, 0.5, z)) / np.where(small, 0.5, z))


def _sinc(z):
    """sin(z)/z (1 at z = 0)."""
    return np.sinc(np.asarray(z, float) / np.pi)


def _rise(kap, eta, dy):
    r"""Travel :math:`\varsigma \ge 0` after which the arc of curvature ``kap`` >= 0 through its foot
    ``(0, eta)`` has risen by ``dy`` (``inf`` if it never does; 0 for ``dy <= 0``).

    On the arc :math:`y - \eta = (1 - \kappa\eta)\,2\sin^2(\kappa\varsigma/2)/\kappa`, so
    :math:`\varsigma = t\,\operatorname{asinc}(\kappa t/2)` with
    :math:`t = \sqrt{2\,dy/(\kappa(1 - \kappa\eta))}`: regular as :math:`\kappa \to 0` (``inf``,
    the straight line never rises)."""
    dy = np.asarray(dy, float)
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        t = np.sqrt(2.0 * np.clip(dy, 0.0, None) / (kap * (1.0 - kap * eta)))
        z = np.where(np.isfinite(t), 0.5 * kap * t, 0.0)
        out = np.where(np.isfinite(t) & (z <= 1.0), t * _asinc(np.clip(z, 0.0, 1.0)), np.inf)
    return np.where(dy <= 0.0, 0.0, out)


def rectangle_corner_feet(a, b, kap):
    r"""Feet :math:`(\eta_2, \eta_4)` of the arcs of curvature ``kap`` >= 0 of :func:`_arcs` through the
    corners :math:`(\pm a, b)` and :math:`(\pm a, -b)` of the rectangle (55) (mirrored coordinates):
    :func:`arc_coordinates` there, :math:`\eta_2 = b`, :math:`\eta_4 = -b` at ``kap = 0``."""
    q2 = kap * (a * a + b * b)
    e2 = (2.0 * b - q2) / (1.0 + math.hypot(kap * a, 1.0 - kap * b))
    e4 = -(2.0 * b + q2) / (1.0 + math.hypot(kap * a, 1.0 + kap * b))
    return e2, e4


def rectangle_reach(eta, a, b, kap):
    r"""Travels :math:`(\varsigma_{lo}, \varsigma_{hi})` on the arc of foot ``eta`` of :func:`_arcs`
    (curvature ``kap`` >= 0, mirrored coordinates) where it is in the rectangle (55):
    :math:`|\varsigma| \le \varsigma_{hi}`, the travel to the leading edge :math:`x = a` or to the side
    :math:`y_M = b`, whichever comes first, and :math:`|\varsigma| \ge \varsigma_{lo}`, the travel to the
    side :math:`y_M = -b` for a foot below the patch (0 otherwise; :math:`\varsigma_{lo} \le \varsigma_{hi}`)."""
    eta = np.asarray(eta, float)
    c = 1.0 - kap * eta  # kappa r, > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        zx = kap * a / c
        sx_edge = np.where(zx <= 1.0, (a / c) * _asinc(np.clip(zx, 0.0, 1.0)), np.inf)  # |x| = a
    hi = np.minimum(sx_edge, _rise(kap, eta, b - eta))  # y_M = b
    lo = _rise(kap, eta, -b - eta)  # y_M = -b: the foot is below the patch, the arc enters from it
    return np.minimum(lo, hi), hi


def ellipse_reach(eta, a, b, kap):
    r"""Travel :math:`\varsigma_\mathscr{L}` from the foot :math:`(0, \eta)` to the leading edge of the
    ellipse (65) along the arc of curvature ``kap`` >= 0 of :func:`_arcs` (mirrored coordinates,
    :math:`|\eta| \le b`); by symmetry the trailing edge is at :math:`-\varsigma_\mathscr{L}`.

    The arc meets :math:`x^2/a^2 + y^2/b^2 = 1` where :math:`y = b s` with
    :math:`\kappa (b^2 - a^2) s^2 - 2 b s + C = 0`, :math:`C = \kappa a^2 + \eta(2 - \kappa\eta)`, the
    root of smaller magnitude (``s = eta/b`` at ``kap = 0``, where the travel is the half-length
    :math:`a\sqrt{1 - \eta^2/b^2}`); the travel is the angle
    :math:`\operatorname{atan2}(\kappa x_c, 1 - \kappa y_c)` over :math:`\kappa`, regular at 0."""
    eta = np.asarray(eta, float)
    A2 = kap * (b * b - a * a)
    C0 = kap * a * a + eta * (2.0 - kap * eta)
    disc = np.sqrt(np.clip(b * b - A2 * C0, 0.0, None))
    s = np.clip(C0 / (b + disc), -1.0, 1.0)  # the root of smaller magnitude (s = eta/b at kap = 0)
    xc, yc = a * np.sqrt(np.clip(1.0 - s * s, 0.0, None)), b * s
    z = kap * xc / (1.0 - kap * yc)
    return xc / (1.0 - kap * yc) * _atanc(z)


def arc_points(eta, vs, kap, S=1.0):
    r"""The point at travel ``vs`` on the arc of foot ``eta`` of :func:`_arcs` (curvature ``kap`` >= 0,
    ``S`` the sign of the camber spin): :math:`x = (1 - \kappa\eta)\,\varsigma\operatorname{sinc}(\kappa\varsigma)`,
    :math:`S y = \eta + (1 - \kappa\eta)\,\tfrac12\kappa\varsigma^2\operatorname{sinc}^2(\kappa\varsigma/2)`
    (the inverse of :func:`arc_coordinates`)."""
    cc = 1.0 - kap * eta
    return cc * vs * _sinc(kap * vs), S * (eta + cc * 0.5 * kap * vs * vs * _sinc(0.5 * kap * vs) ** 2)


def arc_coordinates(x, y, kap, S=1.0):
    r"""The foot :math:`\eta` and the travel :math:`\varsigma` of the point (x, y) on the arcs of
    :func:`_arcs` (curvature ``kap`` >= 0, ``S`` the sign of the camber spin; :math:`\eta` in mirrored
    coordinates :math:`y_M = S y`): with :math:`q = 1 - \kappa y_M > 0`,

    .. math::
        \eta = \frac{2 y_M - \kappa (x^2 + y_M^2)}{1 + \sqrt{\kappa^2 x^2 + q^2}}, \qquad
        \varsigma = \frac{x}{q}\,\frac{\arctan(\kappa x/q)}{\kappa x/q},

    the radius about :math:`(0, 1/\kappa)` written as :math:`(1 - \kappa\eta)/\kappa` and the angle over
    :math:`\kappa`, both regular at :math:`\kappa = 0` (:math:`\eta = y`, :math:`\varsigma = x`): the
    inverse of the parametrisation of :func:`_arcs`."""
    x, yM = np.asarray(x, float), S * np.asarray(y, float)
    q = 1.0 - kap * yM
    eta = (2.0 * yM - kap * (x * x + yM * yM)) / (1.0 + np.sqrt((kap * x) ** 2 + q * q))
    vs = x / q * _atanc(np.abs(kap * x / q))
    return eta, vs


def _arcs(patch, a, b, phi_gamma, n, m):
    r"""Characteristics of the exact theory: the circles (26a) about :math:`(0, 1/\varphi_\gamma)`,
    parametrised so that the straight lines of :math:`\varphi_\gamma = 0` are a regular member.

    Each characteristic is labelled by its foot :math:`\eta`, the point :math:`(0, \eta)` where it
    crosses :math:`x = 0` (on its extension if outside the patch), and the bristle on it by
    :math:`\varsigma`, the travel from the foot (positive in front).  With
    :math:`\kappa = |\varphi_\gamma|` and, in mirrored coordinates :math:`y_M = y\operatorname{sgn}\varphi_\gamma`,

    .. math::
        x = (1 - \kappa\eta)\,\varsigma\,\operatorname{sinc}(\kappa\varsigma), \qquad
        y_M = \eta + (1 - \kappa\eta)\,\tfrac12\kappa\varsigma^2\operatorname{sinc}^2(\kappa\varsigma/2),

    a circle of radius :math:`(1 - \kappa\eta)/\kappa` about :math:`(0, 1/\kappa)` travelled at the
    angular rate :math:`\kappa` (the flow (2a)), and :math:`dA = (1 - \kappa\eta)\,d\eta\,d\varsigma`
    (the flow is area preserving).  Everything is regular at :math:`\kappa = 0`, where the arcs are
    the lines :math:`y = \eta`, :math:`x = \varsigma`, :math:`dA = d\eta\,d\varsigma`: the grid, and
    so the forces, are continuous in :math:`\varphi_\gamma` down to 0 and at it.

    Gauss-Legendre in :math:`\eta` on panels between the feet where the arcs change edges; the same
    number of nodes per panel for every :math:`\kappa` (panels of zero width at :math:`\kappa = 0`
    carry zero weight), Simpson's rule in :math:`\varsigma`.  A change of variable on a panel removes
    the square-root ends of the line integrand: on the ellipse the arcs shrink to a point at
    :math:`\eta = \pm b` (a smooth step at both ends); on the rectangle the split arcs below it
    (:math:`\eta_4 \le \eta \le -b`, the arc through the corner :math:`(a, -b)` to the one touching
    :math:`y_M = -b`) take the smooth step, the whole arcs through the leading edge
    (:math:`-b \le \eta \le \eta_2`, up to the arc through the corner :math:`(a, b)`), whose line
    integral is smooth at :math:`-b` and at :math:`\eta_2` as long as that arc crosses :math:`x = a`
    (it meets it at the fraction :math:`z_c = \kappa a / (1 - \kappa\eta_2)` of its radius, tangent at
    :math:`z_c = 1`, a square-root end), the map of :func:`_leaning_gauss` with :math:`\lambda = z_c^2`
    (plain Gauss-Legendre at :math:`\kappa = 0`, the one-sided map at tangency, continuous in
    :math:`\kappa` between), and the arcs through the side :math:`y_M = b`
    (:math:`\eta_2 \le \eta \le b`), a square-root end at :math:`b` only, the one-sided map of
    :func:`_upper_gauss`.  At large camber spin, where :math:`\eta_2 < -b`, the middle panel
    :math:`[\eta_2, -b]` has the square-root end of the split arcs and takes the smooth step.
    Node counts: :func:`rectangle_arc_panels`.
    """
    kap = abs(float(phi_gamma))
    S = -1.0 if phi_gamma < 0 else 1.0
    if patch == "rectangle":
        e2, e4 = rectangle_corner_feet(a, b, kap)
        brk = sorted([e4, -b, min(max(e2, e4), b), b])
        counts = rectangle_arc_panels(m)
        # the arc through the corner (a, b) meets x = a at kap a / (1 - kap eta_2) of its radius: tangent to
        # it at 1, where the line integral of the panel [-b, eta_2] gets a square-root end at eta_2
        zc = min(1.0, kap * a / (1.0 - kap * brk[2])) if kap > 0 else 0.0
        rules = [_smoothstep_gauss,
                 (lambda r0, r1, c: _leaning_gauss(r0, r1, c, zc * zc)) if brk[1] == -b else _smoothstep_gauss,
                 _upper_gauss]
    else:
        brk = [-b, b]
        counts = [m]
        rules = [_smoothstep_gauss]
    etas, weights = [], []
    for e0, e1, mp, rule in zip(brk[:-1], brk[1:], counts, rules):
        ee, ww = rule(e0, e1, mp)
        etas.append(ee)
        weights.append(ww)
    eta, weta = np.concatenate(etas), np.concatenate(weights)
    if patch == "rectangle":
        lo, hi = rectangle_reach(eta, a, b, kap)
    else:
        hi = ellipse_reach(eta, a, b, kap)
        lo = np.zeros_like(hi)
    split = lo > 0
    # characteristics: whole arcs (hi -> -hi) and split pairs (hi -> lo, -lo -> -hi)
    st = np.concatenate([hi[~split], hi[split], -lo[split]])
    en = np.concatenate([-hi[~split], lo[split], -hi[split]])
    e0 = np.concatenate([eta[~split], eta[split], eta[split]])
    w0 = np.concatenate([weta[~split], weta[split], weta[split]])
    order = np.lexsort((-st, -e0))  # feet from the far side of the centre to the near, as the radius grows
    st, en, e0, w0 = st[order], en[order], e0[order], w0[order]
    j = np.arange(n + 1) / n
    vs = st[:, None] + (en - st)[:, None] * j[None, :]  # varsigma at the nodes, decreasing: the bristle travels
    x, y = arc_points(e0[:, None], vs, kap, S)
    h = st - en  # travelled distance along each arc
    h = h / n
    w = (w0 * (1.0 - kap * e0))[:, None] * h[:, None] * _trapezoid(n)[None, :]
    return x, y, w, h


def _is_int(v):
    """An integer (int, numpy integer, or a float with an integral value); not a string or boolean."""
    if isinstance(v, (bool, np.bool_, str, bytes)) or v is None:
        return False
    if isinstance(v, (int, np.integer)):
        return True
    if isinstance(v, (float, np.floating)):
        return math.isfinite(v) and float(v).is_integer()
    return False


def _count(name, v, lo, hi, what, even=False):
    require(_is_int(v), f"{what} {name} an integer", None, f"{name} = {_short(v)}")
    v = int(v)
    require(v >= lo, f"{what} {name} an integer >= {lo}", None, f"{name} = {v}")
    require(v <= hi, f"{what} {name} <= {hi} (cap on memory and time)", None, f"{name} = {v}")
    if even:
        require(v % 2 == 0, f"{what} {name} even (Simpson's rule along the characteristics)", None, f"{name} = {v}")
    return v


def line(patch, a, b, eta, n=DEFAULT_STEPS):
    """The single straight characteristic y = ``eta`` (classic theory), weights per unit width
    (so that the forces of :func:`steady_state` on it are line forces, N/m)."""
    _choice("patch", patch, EQ, "patch is 'rectangle' (55) or 'ellipse' (65)")
    a = _real("a", a, EQ[patch], positive=True, lo=SIZE_RANGE[0], hi=SIZE_RANGE[1], what="semilength, m")
    b = _real("b", b, EQ[patch], positive=True, lo=SIZE_RANGE[0], hi=SIZE_RANGE[1], what="semiwidth, m")
    eta = _real("eta", eta, EQ[patch])
    n = _count("n", n, 2, MAX_STEPS, "steps", even=True)
    require(abs(eta) < b, "line y = eta crosses the patch, |eta| < b", EQ[patch], f"eta = {eta!r}")
    xl = float(half_length(patch, a, b, np.array([eta]))[0])
    h = np.array([2.0 * xl / n])
    x = (xl - h[0] * np.arange(n + 1))[None, :]
    y = np.full_like(x, float(eta))
    w = h[:, None] * _trapezoid(n)[None, :]
    g = Characteristics(x, y, w, h, "classic", patch, float(a), float(b), 0.0, line_eta=float(eta))
    check_grid(g)
    return g


def characteristics(theory, patch, a, b, phi_gamma=0.0, n=DEFAULT_STEPS, m=None):
    """The characteristic grid of ``theory`` ("classic" or "exact") on ``patch``.

    In the classic theory the characteristics are the lines y = const (Gauss-Legendre across the
    patch); in the exact theory the circles (26a) parametrised by foot and travel, whose
    member at :math:`\\varphi_\\gamma = 0` is again the straight lines.  The grid passes
    :func:`check_grid` or :class:`~brushsym.errors.InputError` is raised.
    """
    _choice("theory", theory, ("classic", "exact"), "theory is 'classic' (Sect. 4) or 'exact' (Sect. 3)")
    _choice("patch", patch, EQ, "patch is 'rectangle' (55) or 'ellipse' (65)")
    a = _real("a", a, EQ[patch], positive=True, lo=SIZE_RANGE[0], hi=SIZE_RANGE[1], what="semilength, m")
    b = _real("b", b, EQ[patch], positive=True, lo=SIZE_RANGE[0], hi=SIZE_RANGE[1], what="semiwidth, m")
    phi_gamma = _real("phi_gamma", phi_gamma, "2c", what="chi_gamma phi, 1/m")
    if m is None:
        m = DEFAULT_LINES[(theory, patch)]
    n = _count("n", n, 2, MAX_STEPS, "steps", even=True)
    m = _count("m", m, 2, MAX_LINES, "characteristics")
    if theory == "exact":
        require(b * abs(phi_gamma) < 1,
                "b |chi_gamma phi| < 1: every point of the patch on the near side of the cambering centre, "
                "y sgn(phi_gamma) < 1/|phi_gamma|", "54a/54b", f"b |phi_gamma| = {b * abs(phi_gamma)!r}")
        if patch == "ellipse":
            require((a * a - b * b) * abs(phi_gamma) <= b,
                    "a^2 <= b (b + 1/|phi_gamma|): the whole front half is the leading edge (stated in the text of "
                    "Sect. 3.3)", None,
                    f"a = {a!r}, b = {b!r}, phi_gamma = {phi_gamma!r}")
        with np.errstate(all="ignore"):
            x, y, w, h = _arcs(patch, a, b, float(phi_gamma), n, m)
    else:
        with np.errstate(all="ignore"):
            x, y, w, h = _lines(patch, a, b, n, m)
        phi_gamma = 0.0
    g = Characteristics(x, y, w, h, theory, patch, float(a), float(b), float(phi_gamma))
    check_grid(g)
    return g


def patch_area(patch, a, b):
    """Area of the rectangle (55), 4ab, or of the ellipse (65), pi ab
    (:func:`brushsym.symbolic.patches.area`)."""
    return area(patch, a, b)


def check_grid(g, tol=AREA_TOL):
    """Self-check of a characteristic grid: finite nodes inside the patch, non-negative finite
    weights, and the grid's area (the sum of the weights) equal to the patch's to ``tol``
    (relative); raises :class:`~brushsym.errors.InputError` naming the failed self-check."""
    eq = EQ.get(g.patch)
    ok = all(np.all(np.isfinite(v)) for v in (g.x, g.y, g.w, g.h))
    require(ok, "self-check 'grid finite': nodes, weights and steps of the characteristics finite", eq,
            f"{g.theory} theory, {g.patch}, a = {g.a!r}, b = {g.b!r}, phi_gamma = {g.phi_gamma!r}")
    require(np.all(g.w >= 0) and np.all(g.h >= 0), "self-check 'grid weights': quadrature weights >= 0", eq)
    out = gauge(g.patch, g.x, g.y, g.a, g.b)
    worst = float(np.max(out)) if out.size else 0.0
    require(worst <= 1.0 + 1e-9, "self-check 'grid in the patch': every node of the characteristics in the patch",
            eq, f"largest x/a, y/b measure {worst!r}")
    if g.line_eta is None:
        A = patch_area(g.patch, g.a, g.b)
    else:
        A = 2.0 * float(half_length(g.patch, g.a, g.b, np.array([g.line_eta]))[0])
    rel = abs(g.area - A) / A if A > 0 else math.inf
    require(rel <= tol, f"self-check 'grid area': the characteristics' quadrature area equals the patch's to "
            f"{tol:g} (relative)", eq, f"area {g.area!r}, patch {A!r}, relative difference {rel:.3g}; more "
            "characteristics m may help")


# ---------------------------------------------------------------------------
# the march
# ---------------------------------------------------------------------------
@dataclasses.dataclass
class SteadyResult:
    """Steady state at the operating points (leading dimension ``p``).

    ``ux, uy``: deflection at the nodes, shape ``(p, m, n + 1)`` (m);
    ``sliding``: boolean, same shape; ``Fx, Fy, Mz`` of the broadcast shape of the slips (N, N m);
    ``grid``: the :class:`Characteristics`; ``qz``: pressure at the nodes; ``err_F``, ``err_Mz``:
    the error estimate (see :func:`steady_state`).
    """

    ux: np.ndarray
    uy: np.ndarray
    sliding: np.ndarray
    Fx: np.ndarray
    Fy: np.ndarray
    Mz: np.ndarray
    qx: np.ndarray
    qy: np.ndarray
    qz: np.ndarray
    grid: Characteristics
    #: friction coefficient and load of the call
    mu: float = math.inf
    Fz: float = math.nan
    #: the line integral of q_z along a single-line grid (:func:`line`), else ``None``
    line_load: Optional[float] = None
    #: error estimate (N and N m, the broadcast shape of the slips; ``None`` if not computed): the
    #: sum of the differences of the force vector (and of the moment) to a run at half the steps and
    #: to one at half the characteristics
    #: (``half`` = those numbers)
    err_F: Optional[np.ndarray] = None
    err_Mz: Optional[np.ndarray] = None
    half: Optional[tuple] = None
    #: ``Fx``, ``Fy``, ``Mz`` extrapolated in the step count (``steady_state(..., extrapolate=True)``);
    #: the fields (deflections, stresses, sliding map) and ``err_F``, ``err_Mz`` are those of the run at
    #: ``n`` steps
    extrapolated: bool = False

    @property
    def sliding_fraction(self):
        """Fraction of the area (quadrature weights) where the bristles slide, shape ``(p,)``."""
        return (np.sum(self.grid.w[None] * self.sliding, axis=(1, 2)) / self.grid.area).reshape(np.shape(self.Fx))


def _stiffness(k):
    require(_kind_real(k), "K_t is a real number k or a real 2x2 matrix (not a string, None, boolean or complex)",
            "8", f"k = {_short(k)}")
    K = np.asarray(k, float)
    if K.ndim == 0:
        K = np.array([[float(K), 0.0], [0.0, float(K)]])
    require(K.shape == (2, 2), "K_t is a scalar k or a 2x2 matrix", "8", f"shape {K.shape}")
    require(np.all(np.isfinite(K)), "K_t finite", "8", f"K_t = {K.tolist()}")
    # the sliding law on the friction bound (claim friction.sliding_law) is derived for a symmetric K_t
    require(abs(K[0, 1] - K[1, 0]) <= 1e-12 * np.max(np.abs(K)),
            "K_t symmetric, k_xy = k_yx (the sliding law on the friction bound, claim friction.sliding_law, "
            "is derived for a symmetric K_t)", "8", f"k_xy = {K[0, 1]!r}, k_yx = {K[1, 0]!r}")
    K = 0.5 * (K + K.T)
    # positive definite: x^T K x > 0 for x != 0  <=>  symmetric part positive definite
    Ks = 0.5 * (K + K.T)
    ev = np.linalg.eigvalsh(Ks)
    require(ev.min() > 0, "K_t positive definite (x^T K_t x > 0 for every x != 0)", "8",
            f"K_t = {K.tolist()}, eigenvalues of its symmetric part {ev.tolist()}")
    return K


def _slide_aniso(T, mq, Kinv, e, c):
    """Solve [(I - e J) mq K^-1 + c lam I] s = T, |s| = 1 for lam > 0 (bisection, vectorised).

    The problem is invariant under T -> T/t, mq -> mq/t, lam -> lam/t: it is solved for
    t = |T| (no overflow of the squares for huge slips or spins)."""
    tn = np.hypot(T[0], T[1])
    tn = np.where(tn > 0, tn, 1.0)
    T = (T[0] / tn, T[1] / tn)
    mq = mq / tn
    # B = (I - eJ) Kinv * mq ; J = [[0,-1],[1,0]] so (I - eJ) = [[1, e],[-e, 1]]
    k11, k12, k21, k22 = Kinv[0, 0], Kinv[0, 1], Kinv[1, 0], Kinv[1, 1]
    B11 = mq * (k11 + e * k21)
    B12 = mq * (k12 + e * k22)
    B21 = mq * (-e * k11 + k21)
    B22 = mq * (-e * k12 + k22)
    Tx, Ty = T

    def sol(lam):
        M11, M22 = B11 + c * lam, B22 + c * lam
        det = M11 * M22 - B12 * B21
        return (M22 * Tx - B12 * Ty) / det, (-B21 * Tx + M11 * Ty) / det

    norm_B = np.sqrt(B11 ** 2 + B12 ** 2 + B21 ** 2 + B22 ** 2)
    lo = np.zeros_like(Tx)
    hi = (np.hypot(Tx, Ty) + norm_B) / c + 1e-300
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        sx, sy = sol(mid)
        big = sx * sx + sy * sy > 1.0
        lo = np.where(big, mid, lo)
        hi = np.where(big, hi, mid)
    sx, sy = sol(0.5 * (lo + hi))
    nn = np.hypot(sx, sy)
    return sx / nn, sy / nn


def coupled_return(Tx, Ty, tn, rho, e, over, vx, vy):
    r"""The isotropic return map with the turning coupling: where ``over``, the point
    :math:`\rho\hat{\boldsymbol s}` of the bound with :math:`\hat{\boldsymbol s} = \alpha\boldsymbol T/\|\boldsymbol T\|
    + \beta\mathbf J\boldsymbol T/\|\boldsymbol T\|`, :math:`\beta = -\rho e/\|\boldsymbol T\|`,
    :math:`\alpha = \sqrt{1 - \beta^2}` (``tn`` = :math:`\|\boldsymbol T\|`); ``(vx, vy)`` elsewhere."""
    ok = tn > 0
    tq = np.where(ok, tn, 1.0)
    tx, ty = Tx / tq, Ty / tq
    beta = -(rho / tq) * e
    alpha = np.sqrt(np.clip(1.0 - beta * beta, 0.0, None))
    shx = np.where(ok, alpha * tx + beta * ty, 0.0)
    shy = np.where(ok, alpha * ty - beta * tx, 0.0)
    return np.where(over, rho * shx, vx), np.where(over, rho * shy, vy)


def _march(grid, sx, sy, ph, chi_psi, mu, K, qz):
    """BDF2 return map along all characteristics for all points; returns u, sliding."""
    p = sx.shape[0]
    mdim, n1 = grid.x.shape
    iso = K[0, 1] == 0.0 and K[1, 0] == 0.0 and K[0, 0] == K[1, 1]
    kiso = K[0, 0]
    Kinv = np.linalg.inv(K)
    coupled = bool(np.any(chi_psi * ph != 0))  # turning coupling chi_psi A_phi u (exact theory)
    # node-major storage: one contiguous (p, m) slab per step
    ux = np.zeros((n1, p, mdim))
    uy = np.zeros((n1, p, mdim))
    sl = np.zeros((n1, p, mdim), dtype=bool)
    S = sx[:, None]
    Sy = sy[:, None]
    P = ph[:, None]
    chp = chi_psi[:, None]
    h = grid.h[None, :]
    XT = np.ascontiguousarray(grid.x.T)
    YT = np.ascontiguousarray(grid.y.T)
    bound = np.ascontiguousarray((mu * qz).T)  # mu q_z at the nodes, (n + 1, m)
    u0x = np.zeros((p, mdim))
    u0y = np.zeros((p, mdim))
    u1x, u1y = u0x, u0y
    c23 = (2.0 / 3.0) * h
    for j in range(1, n1):
        gx = S - P * YT[j]
        gy = Sy + P * XT[j]
        if j == 1:  # trapezoidal start from u = 0 on the leading edge (exact for quadratic u)
            c = 0.5 * h
            Tx = c * (gx + S - P * YT[0])
            Ty = c * (gy + Sy + P * XT[0])
        else:
            c = c23
            Tx = (4.0 / 3.0) * u1x - (1.0 / 3.0) * u0x + c * gx
            Ty = (4.0 / 3.0) * u1y - (1.0 / 3.0) * u0y + c * gy
        mq = bound[j]
        if coupled:
            e = c * chp * P  # (I - e J) u = T, J = [[0, -1], [1, 0]]
            den = np.hypot(1.0, e)  # sqrt(1 + e^2), divided twice: no overflow of e^2
            ed = e / den
            vx = (Tx / den - ed * Ty) / den
            vy = (Ty / den + ed * Tx) / den
        else:
            e = None
            vx, vy = Tx, Ty
        if iso:
            rho = mq / kiso  # |u| on the bound
            over = np.hypot(vx, vy) > rho  # k |v| > mu q_z, compared without squaring (no overflow)
            if np.any(over):
                tn = np.hypot(Tx, Ty)
                if coupled:
                    vx, vy = coupled_return(Tx, Ty, tn, rho, e, over, vx, vy)
                else:  # radial return: s = T/|T|
                    fac = np.where(over, rho / np.where(over, tn, 1.0), 1.0)
                    vx = vx * fac
                    vy = vy * fac
        else:
            over = np.hypot(K[0, 0] * vx + K[0, 1] * vy, K[1, 0] * vx + K[1, 1] * vy) > mq
            if np.any(over):
                idx = np.nonzero(over)
                ee = np.broadcast_to(e if coupled else 0.0, over.shape)[idx]
                cc = np.broadcast_to(c, over.shape)[idx]
                mqs = np.broadcast_to(mq, over.shape)[idx]
                pos = mqs > 0
                shx, shy = np.zeros_like(mqs), np.zeros_like(mqs)
                if np.any(pos):
                    a1, a2 = _slide_aniso((Tx[idx][pos], Ty[idx][pos]), mqs[pos], Kinv, ee[pos], cc[pos])
                    shx[pos], shy[pos] = a1, a2
                # u = mq K^-1 s
                wx = mqs * (Kinv[0, 0] * shx + Kinv[0, 1] * shy)
                wy = mqs * (Kinv[1, 0] * shx + Kinv[1, 1] * shy)
                vx = vx.copy()
                vy = vy.copy()
                vx[idx] = wx
                vy[idx] = wy
        ux[j] = vx
        uy[j] = vy
        sl[j] = over
        u0x, u0y, u1x, u1y = u1x, u1y, vx, vy
    return ux.transpose(1, 2, 0), uy.transpose(1, 2, 0), sl.transpose(1, 2, 0)


def _as_points(**kw):
    for k, v in kw.items():
        require(_kind_real(v), f"{k} real numbers (a number or an array of them; not a string, None, boolean or "
                "complex)", "1", f"{k} = {_short(v)}")
    try:
        arrs = np.broadcast_arrays(*[np.asarray(v, float) for v in kw.values()])
    except ValueError:
        raise InputError("sigma_x, sigma_y, phi, chi_gamma broadcastable to one shape", None,
                         ", ".join(f"{k}: shape {np.shape(v)}" for k, v in kw.items())) from None
    shape = arrs[0].shape
    out = {k: v.reshape(-1).copy() for k, v in zip(kw, arrs)}
    for k, v in out.items():
        bad = ~np.isfinite(v)
        require(not np.any(bad), f"{k} is finite (no NaN or infinity)", "1",
                f"{k} = {v[bad][0]!r} at point {int(np.argmax(bad))}" if np.any(bad) else "")
    p = arrs[0].size
    require(p >= 1, "at least one operating point (sigma_x, sigma_y, phi, chi_gamma not empty)", None,
            f"shape {shape}")
    return shape, out


def _same(u, v):
    return u is not None and v is not None and abs(float(u) - float(v)) <= 1e-12 * max(abs(float(u)), abs(float(v)))


def _half(n, m):
    """Steps and characteristics of the half-resolution run of the error estimate (``None`` when
    the run would not be coarser in both)."""
    n2, m2 = 2 * (n // 4), m // 2
    if n2 < 2 or m2 < 2:
        return None
    return n2, m2


def _line_load(pr, g):
    """Independent Gauss quadrature (200 nodes) of q_z along the line of a :func:`line` grid."""
    xl = float(half_length(g.patch, g.a, g.b, np.array([g.line_eta]))[0])
    t, w = np.polynomial.legendre.leggauss(200)
    return float(np.sum(w * xl * np.asarray(pr(xl * t, np.full_like(t, g.line_eta)), float)))


def check_result(r, tol_load=LOAD_TOL, tol_bound=BOUND_TOL, tol_area=AREA_TOL):
    """Self-checks of a :class:`SteadyResult`; raises :class:`~brushsym.errors.InputError` naming the
    first that fails:

    * ``grid area`` (and the grid's other checks, :func:`check_grid`);
    * ``load``: the quadrature's total load :math:`\\sum w q_z` equals :math:`F_z` (the grid's line
      integral of :math:`q_z` for a single line) to ``tol_load`` (relative);
    * ``friction bound``: :math:`\\|\\mathbf K_t\\boldsymbol u_t\\| \\le \\mu q_z` at every node (finite
      :math:`\\mu`), to ``tol_bound`` of :math:`\\mu q_z` plus ``tol_bound`` of its largest value;
    * ``force bound``: :math:`\\|\\boldsymbol F\\| \\le \\mu\\sum w q_z` and
      :math:`|M_z| \\le \\mu\\sum w q_z\\|\\boldsymbol x\\|` (a consequence of the previous with
      non-negative weights; finite :math:`\\mu`);
    * ``finite``: forces, moment and deflections finite.
    """
    with np.errstate(all="ignore"):  # overflow shows as a failed check, not as a warning
        return _check_result(r, tol_load, tol_bound, tol_area)


def _check_result(r, tol_load, tol_bound, tol_area):
    g = r.grid
    check_grid(g, tol_area)
    load = float(np.sum(g.w * r.qz))
    target = r.Fz if g.line_eta is None else r.line_load
    rel = abs(load - target) / target if target > 0 else math.inf
    require(math.isfinite(load) and rel <= tol_load,
            f"self-check 'load': the quadrature's total load sum w q_z equals Fz to {tol_load:g} (relative)", None,
            f"sum w q_z = {load!r}, Fz = {target!r}, relative difference {rel:.3g}; more steps n or "
            "characteristics m may help")
    fin = all(np.all(np.isfinite(v)) for v in (r.Fx, r.Fy, r.Mz, r.ux, r.uy, r.qx, r.qy))
    require(fin, "self-check 'finite': forces, moment, deflections and shear stresses finite (the slips, spin "
            "and stiffness give deflections and shear stresses (7) representable in double precision)", "7")
    if math.isfinite(r.mu):
        mq = r.mu * r.qz[None]
        with np.errstate(all="ignore"):
            tq = np.hypot(r.qx, r.qy)
        big = float(np.max(mq)) if mq.size else 0.0
        excess = tq - mq * (1 + tol_bound) - tol_bound * big
        worst = float(np.max(excess)) if excess.size else 0.0
        require(worst <= 0, "self-check 'friction bound': |K_t u_t| <= mu q_z at every node (4a)", "4a",
                f"exceeded by {worst:.3g} Pa (largest mu q_z {big:.3g} Pa)")
        Fmax = r.mu * load
        F = np.hypot(r.Fx, r.Fy)
        Mmax = r.mu * float(np.sum(g.w * r.qz * np.hypot(g.x, g.y)))
        okF = np.all(F <= Fmax * (1 + 1e-9) + 1e-300)
        okM = np.all(np.abs(r.Mz) <= Mmax * (1 + 1e-9) + 1e-300)
        require(okF and okM, "self-check 'force bound': |F| <= mu sum w q_z and |Mz| <= mu sum w q_z |x|", "4a",
                f"largest |F| = {float(np.max(F))!r} (bound {Fmax!r}), largest |Mz| = "
                f"{float(np.max(np.abs(r.Mz)))!r} (bound {Mmax!r})")
    return r


def steady_state(theory, patch, sigma_x, sigma_y, phi, chi_gamma=1.0, *, mu, k, Fz, a, b,
                 pressure="parabolic", n=DEFAULT_STEPS, m=None, grid=None, estimate=True, extrapolate=False):
    r"""Steady state with limited friction at one or many operating points.

    Parameters
    ----------
    theory : {"classic", "exact"}
        Classic theory (Sect. 4) or exact theory (Sect. 3).
    patch : {"rectangle", "ellipse"}
        Rectangle (55) or ellipse (65) with semiaxes ``a``, ``b`` (m), each in :data:`SIZE_RANGE`.
    sigma_x, sigma_y, phi, chi_gamma : array_like
        Slips (-), spin (1/m) and camber ratio (-), real and finite, broadcast together; in the
        exact theory :math:`\varphi_\gamma = \chi_\gamma\varphi` must be the same at
        every point (one characteristic grid), :math:`\chi_\psi = 1 - \chi_\gamma`.
        The classic theory ignores ``chi_gamma``.
    mu : float
        Friction coefficient, > 0 (``numpy.inf``: full adhesion, no bound anywhere).  A finite
        ``mu``, however large, keeps the bound :math:`\mu q_z = 0` where :math:`q_z = 0` and
        clamps the deflection at those edge nodes to zero, so at fixed ``n`` the limit
        :math:`\mu \to \infty` differs from ``mu=numpy.inf`` by a discretisation error that
        vanishes as ``n`` grows.
    k : float or (2, 2) array
        Stiffness per unit area (isotropic) or the matrix :math:`\mathbf K_t` (8), N/m^3,
        symmetric positive definite.
    Fz : float
        Vertical load, N.
    pressure : str or callable
        See :func:`make_pressure`.
    n, m : int
        Steps along each characteristic (even, at most :data:`MAX_STEPS`) and number of
        characteristics (at most :data:`MAX_LINES`), default :data:`DEFAULT_STEPS`,
        :data:`DEFAULT_LINES`; operating points times characteristics times ``n + 1`` at most
        :data:`MAX_NODES`.
    grid : Characteristics, optional
        Use these characteristics instead of building them (e.g. a single line
        y = const of the classic theory); ``n``, ``m`` are then ignored.  The grid must
        be built for ``patch``, ``a``, ``b`` and the :math:`\varphi_\gamma` of the call,
        and a :class:`~brushsym.symbolic.pressure.PatchPressure` passed as ``pressure`` for ``patch``, ``a``, ``b``, ``Fz``
        (:class:`~brushsym.errors.InputError` otherwise).
    estimate : bool
        Compute the error estimate ``err_F``, ``err_Mz``: the sum of the differences to a run at
        half the steps and to a run at half the characteristics (together as long as this run;
        not for a given ``grid`` or ``n``, ``m`` below 4).
    extrapolate : bool
        Richardson extrapolation in the step count (default ``False``: the run at ``n`` steps as
        it is).  The march is second order in the step, so the forces and moment are
        ``F(n) + (F(n) - F(n/2)) / 3`` from this run and one at ``n/2`` steps on the same
        characteristics; both runs pass :func:`check_result` and the extrapolated force and
        moment their bound ``mu (4 L(n) + L(n/2)) / 3`` (L the quadrature's load, resp.
        moment of the load), which follows from the two runs' bounds.  ``n`` a multiple of 4, not
        with a given ``grid``.  The deflections, stresses, sliding map and the error estimate
        are those of the run at ``n`` steps (the estimate is then conservative).  The C
        library's ``brushsym_steady_forces_extrapolated`` computes the same.

    Returns
    -------
    SteadyResult
        Forces of shape ``(p,)`` (p = number of broadcast points), fields ``(p, m', n + 1)``;
        ``err_F``, ``err_Mz`` the error estimate (or ``None``).  Every result has passed
        :func:`check_result` (grid area, load, friction bound, force bound, finiteness).
    """
    with np.errstate(all="ignore"):  # overflow and underflow are checked (self-check 'finite'), not warned
        return _steady_state(theory, patch, sigma_x, sigma_y, phi, chi_gamma, mu=mu, k=k, Fz=Fz, a=a, b=b,
                             pressure=pressure, n=n, m=m, grid=grid, estimate=estimate,
                             extrapolate=extrapolate)


def _steady_state(theory, patch, sigma_x, sigma_y, phi, chi_gamma, *, mu, k, Fz, a, b, pressure, n, m, grid,
                  estimate, extrapolate=False):
    _choice("theory", theory, ("classic", "exact"), "theory is 'classic' (Sect. 4) or 'exact' (Sect. 3)")
    _choice("patch", patch, EQ, "patch is 'rectangle' (55) or 'ellipse' (65)")
    mu = _real("mu", mu, "4b", allow_inf=True, what="friction coefficient")
    require(mu > 0, "mu > 0 (friction coefficient)", "4b", f"mu = {mu!r}")
    K = _stiffness(k)
    Fz = _real("Fz", Fz, None, positive=True, what="vertical load, N")
    a = _real("a", a, EQ[patch], positive=True, lo=SIZE_RANGE[0], hi=SIZE_RANGE[1], what="semilength, m")
    b = _real("b", b, EQ[patch], positive=True, lo=SIZE_RANGE[0], hi=SIZE_RANGE[1], what="semiwidth, m")
    require(isinstance(estimate, (bool, np.bool_)), "estimate True or False", None, f"estimate = {_short(estimate)}")
    require(isinstance(extrapolate, (bool, np.bool_)), "extrapolate True or False", None,
            f"extrapolate = {_short(extrapolate)}")
    if extrapolate:
        require(grid is None, "extrapolate with steps n and characteristics m, not with a given grid", None)
        require(_is_int(n) and int(n) % 4 == 0 and int(n) >= 4,
                "steps n a multiple of 4 with extrapolate (the run at n / 2 steps uses Simpson's rule too)", None,
                f"n = {_short(n)}")
    shape, pts = _as_points(sigma_x=sigma_x, sigma_y=sigma_y, phi=phi, chi_gamma=chi_gamma)
    sx, sy, ph, cg = pts["sigma_x"], pts["sigma_y"], pts["phi"], pts["chi_gamma"]
    p = sx.size
    if grid is None:
        mm = DEFAULT_LINES[(theory, patch)] if m is None else m
        n = _count("n", n, 2, MAX_STEPS, "steps", even=True)
        mm = _count("m", mm, 2, MAX_LINES, "characteristics")
        mmax = mm
        if (theory, patch) == ("exact", "rectangle"):
            # split arcs count twice: those of the first panel, and at large camber spin of the second
            c = rectangle_arc_panels(mm)
            mmax = 2 * (c[0] + c[1]) + c[2]
        require(p * mmax * (n + 1) <= MAX_NODES,
                f"operating points x characteristics x (steps + 1) <= {MAX_NODES:g} (cap on memory and time)", None,
                f"{p} points x {mmax} characteristics x {n + 1} nodes")
    else:
        require(isinstance(grid, Characteristics), "grid a brushsym.solvers.friction.Characteristics", None,
                f"grid = {_short(grid)}")
        require(p * grid.x.size <= MAX_NODES,
                f"operating points x nodes of the grid <= {MAX_NODES:g} (cap on memory and time)", None,
                f"{p} points x {grid.x.size} nodes")
    if isinstance(pressure, PatchPressure):
        pr = pressure
        if pr.patch is not None:
            require(pr.patch == patch and _same(pr.a, a) and _same(pr.b, b),
                    "the pressure is built for the patch and semiaxes of the call", EQ.get(patch),
                    f"pressure for {pr.patch} a = {pr.a!r}, b = {pr.b!r}; call: {patch} a = {a!r}, b = {b!r}")
        require(_same(pr.Fz, Fz), "the pressure is normalised to the load Fz of the call", None,
                f"pressure Fz = {pr.Fz!r}, Fz = {Fz!r}")
    else:
        pr = make_pressure(pressure, patch, a, b, Fz)
    if theory == "classic":
        chi_psi = np.zeros_like(sx)
        pg = 0.0
    else:
        chi_psi = 1.0 - cg
        with np.errstate(over="ignore", invalid="ignore"):
            pgs = cg * ph
        require(np.all(np.isfinite(pgs)), "phi_gamma = chi_gamma phi finite", "2c")
        pg = float(pgs[0])
        require(np.all(np.abs(pgs - pg) <= 1e-12 * abs(pg)),
                "phi_gamma = chi_gamma phi equal at every operating point of one call (to 1e-12 relative)", None,
                f"values {np.unique(pgs)[:4].tolist()}")
    if grid is None:
        grid = characteristics(theory, patch, a, b, pg, n, mm)
        half = _half(n, mm) if estimate else None
    else:
        require(grid.patch == patch and _same(grid.a, a) and _same(grid.b, b),
                "the characteristics (grid) are built for the patch and semiaxes of the call", EQ.get(patch),
                f"grid for {grid.patch} a = {grid.a!r}, b = {grid.b!r}; call: {patch} a = {a!r}, b = {b!r}")
        require((grid.phi_gamma == pg or _same(grid.phi_gamma, pg)) and (grid.theory == theory or grid.phi_gamma == 0.0),
                "the characteristics (grid) are those of the theory and of phi_gamma = chi_gamma phi of the call "
                "(lines y = const for phi_gamma = 0, circles (26a) otherwise)", "26a",
                f"grid: {grid.theory} theory, phi_gamma = {grid.phi_gamma!r}; call: {theory} theory, "
                f"phi_gamma = {pg!r}")
        check_grid(grid)
        half = None
    r = _solve(grid, sx, sy, ph, chi_psi, mu, K, pr, Fz, shape)
    if half is not None:
        # two coarser runs, half the steps and half the characteristics, each against this one: their
        # differences add (no cancellation of the error in n against the error in m)
        eF = np.zeros(shape)
        eM = np.zeros(shape)
        for nn, mh in ((half[0], mm), (n, half[1])):
            h = _solve(characteristics(theory, patch, a, b, pg, nn, mh), sx, sy, ph, chi_psi, mu, K, pr, Fz, shape)
            eF = eF + np.hypot(r.Fx - h.Fx, r.Fy - h.Fy)
            eM = eM + np.abs(r.Mz - h.Mz)
        require(np.all(np.isfinite(eF)) and np.all(np.isfinite(eM)), "self-check 'finite': error estimate finite",
                "7")
        r.err_F, r.err_Mz, r.half = eF, eM, half
    if extrapolate:
        r = _extrapolate(r, _solve(characteristics(theory, patch, a, b, pg, n // 2, mm), sx, sy, ph, chi_psi, mu, K,
                                   pr, Fz, shape))
    return r


def _extrapolate(r, h):
    """Richardson in the step count: ``r`` (n steps) with its forces and moment replaced by
    ``F(n) + (F(n) - F(n/2)) / 3`` (``h`` the run at n/2 steps, both checked), their bound checked."""
    Fx = r.Fx + (r.Fx - h.Fx) / 3.0
    Fy = r.Fy + (r.Fy - h.Fy) / 3.0
    Mz = r.Mz + (r.Mz - h.Mz) / 3.0
    require(all(np.all(np.isfinite(v)) for v in (Fx, Fy, Mz)), "self-check 'finite': extrapolated forces finite", "7")
    if math.isfinite(r.mu):
        def sums(g, qz):
            return float(np.sum(g.w * qz)), float(np.sum(g.w * qz * np.hypot(g.x, g.y)))
        (L1, M1), (L2, M2) = sums(r.grid, r.qz), sums(h.grid, h.qz)
        Fmax, Mmax = r.mu * (4.0 * L1 + L2) / 3.0, r.mu * (4.0 * M1 + M2) / 3.0
        F = np.hypot(Fx, Fy)
        ok = np.all(F <= Fmax * (1 + 1e-9) + 1e-300) and np.all(np.abs(Mz) <= Mmax * (1 + 1e-9) + 1e-300)
        require(ok, "self-check 'force bound' of the extrapolation: |F| <= mu (4 L(n) + L(n/2)) / 3 and the same "
                "for |Mz| (L = sum w q_z, resp. sum w q_z |x|)", "4a",
                f"largest |F| = {float(np.max(F))!r} (bound {Fmax!r}), largest |Mz| = {float(np.max(np.abs(Mz)))!r} "
                f"(bound {Mmax!r})")
    r.Fx, r.Fy, r.Mz, r.extrapolated = Fx, Fy, Mz, True
    return r


def _solve(grid, sx, sy, ph, chi_psi, mu, K, pr, Fz, shape):
    with np.errstate(all="ignore"):
        qz = np.asarray(pr(grid.x, grid.y), float)
    require(qz.shape == grid.x.shape and np.all(np.isfinite(qz)) and np.all(qz >= 0),
            "pressure q_z >= 0 and finite at the nodes", None)
    if math.isinf(mu):
        qz_eff = np.where(qz > 0, qz, 1.0)  # mu q_z = inf: no bound anywhere
    else:
        qz_eff = qz
    with np.errstate(all="ignore"):  # overflow is checked below (self-check 'finite')
        ux, uy, sl = _march(grid, sx, sy, ph, chi_psi, mu, K, qz_eff)
        qx = K[0, 0] * ux + K[0, 1] * uy
        qy = K[1, 0] * ux + K[1, 1] * uy
        W = grid.w[None]
        Fx = np.sum(W * qx, axis=(1, 2))
        Fy = np.sum(W * qy, axis=(1, 2))
        Mz = np.sum(W * (grid.x[None] * qy - grid.y[None] * qx), axis=(1, 2))
    bad = ~(np.isfinite(Fx) & np.isfinite(Fy) & np.isfinite(Mz))
    require(not np.any(bad), "forces and moment finite (the slips, spin and stiffness give deflections "
            "and shear stresses (7) representable in double precision)", "7",
            f"point {int(np.argmax(bad))}: sigma_x = {float(sx[np.argmax(bad)])!r}, "
            f"sigma_y = {float(sy[np.argmax(bad)])!r}, phi = {float(ph[np.argmax(bad)])!r}" if np.any(bad) else "")
    r = SteadyResult(ux, uy, sl, Fx.reshape(shape), Fy.reshape(shape), Mz.reshape(shape), qx, qy, qz, grid,
                     mu=mu, Fz=Fz, line_load=_line_load(pr, grid) if grid.line_eta is not None else None)
    return check_result(r)


def steady_forces(theory, patch, sigma_x, sigma_y, phi, chi_gamma=1.0, **kw):
    """Forces and moment ``(Fx, Fy, Mz)`` (N, N, N m) of :func:`steady_state`, arrays of the
    broadcast shape of the slips (no error estimate unless ``estimate=True`` is passed)."""
    kw.setdefault("estimate", False)
    r = steady_state(theory, patch, sigma_x, sigma_y, phi, chi_gamma, **kw)
    return r.Fx, r.Fy, r.Mz
