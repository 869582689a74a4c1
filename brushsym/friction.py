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
(2a) is area preserving (:math:`\nabla_t\cdot\bar{\boldsymbol v}_t = 0`); in
polar coordinates :math:`(r, \alpha)` about the cambering centre the bristle
turns at the rate :math:`|\varphi_\gamma|`, so
:math:`dA = r\,dr\,d\alpha = |\varphi_\gamma|\,r\,dr\,d\varsigma`: Simpson's rule
in :math:`\varsigma`, Gauss-Legendre in :math:`r` on panels between the radii
where the arcs change edges (a smooth-step change of variable on each panel
removes the square-root ends).  In the classic theory :math:`dA = d\xi\,d\eta`
with :math:`\xi` the distance from the leading edge (37); on the ellipse
:math:`\eta = b\sin t`.

Everything is vectorised over the operating points and the characteristics:
a whole Gough family is one call of :func:`steady_forces`.

Units: SI (m, N, Pa, N/m^3); slips dimensionless, spin in 1/m.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Callable, Optional

import numpy as np

from .errors import InputError, require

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
]

#: default number of steps along each characteristic
DEFAULT_STEPS = 128
#: default number of characteristics (Gauss nodes across the patch, all panels together) per
#: theory and patch: the exact theory on the rectangle has three panels in the radius and a kink of
#: the line force inside them (sliding onset), so it needs more
DEFAULT_LINES = {("classic", "rectangle"): 16, ("classic", "ellipse"): 16,
                 ("exact", "rectangle"): 64, ("exact", "ellipse"): 16}

_PATCH_EQ = {"rectangle": "55", "ellipse": "65"}

#: built-in pressure distributions
PRESSURES = ("parabolic", "biparabolic", "paraboloid")


# ---------------------------------------------------------------------------
# pressure distributions
# ---------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class Pressure:
    r"""A vertical pressure distribution :math:`q_z(x, y) \ge 0`, zero on the boundary.

    ``fn(x, y)`` returns the pressure in Pa (vectorised); ``peak`` is its
    reference value :math:`q_z^*` where one exists; ``name`` describes it.
    """

    name: str
    fn: Callable
    peak: Optional[float]
    Fz: float
    #: the patch and semiaxes it was built for (``None``: unknown)
    patch: Optional[str] = None
    a: Optional[float] = None
    b: Optional[float] = None

    def __call__(self, x, y):
        return self.fn(x, y)


def _line_halflength(patch, a, b, y):
    if patch == "rectangle":
        return np.full_like(np.asarray(y, float), a)
    return a * np.sqrt(np.clip(1.0 - (np.asarray(y, float) / b) ** 2, 0.0, None))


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
    require(patch in _PATCH_EQ, "patch is 'rectangle' (55) or 'ellipse' (65)", None, f"patch = {patch!r}")
    for name, v in (("a", a), ("b", b), ("Fz", Fz)):
        require(np.isfinite(v) and v > 0, f"{name} > 0 and finite", _PATCH_EQ[patch] if name != "Fz" else None,
                f"{name} = {v!r}")
    a, b, Fz = float(a), float(b), float(Fz)
    if callable(pressure):
        raw = pressure
        _check_pressure_shape(raw, patch, a, b)
        total = _fine_area_integral(raw, patch, a, b)
        require(total > 0, "pressure integral over the patch > 0", None, f"integral = {total!r}")
        scale = Fz / total
        return Pressure(getattr(pressure, "__name__", "callable"),
                        lambda x, y: scale * np.asarray(raw(x, y), float), None, Fz, patch, a, b)
    require(pressure in PRESSURES, "pressure is 'parabolic', 'biparabolic', 'paraboloid' or a callable", None,
            f"pressure = {pressure!r}")
    if pressure == "paraboloid":
        if patch == "rectangle":
            raise InputError("pressure zero on the boundary of the patch (Assumption 4.2): the elliptical "
                             "paraboloid 1 - x^2/a^2 - y^2/b^2 is negative at the corners of the rectangle",
                             "55", "use 'parabolic' or 'biparabolic' on the rectangle")
        peak = 2.0 * Fz / (math.pi * a * b)

        def fn(x, y):
            return peak * np.clip(1.0 - (x / a) ** 2 - (y / b) ** 2, 0.0, None)

        return Pressure("elliptical paraboloid", fn, peak, Fz, patch, a, b)
    if patch == "rectangle":
        peak = 3.0 * Fz / (8.0 * a * b) if pressure == "parabolic" else 9.0 * Fz / (16.0 * a * b)
    else:
        peak = 3.0 * Fz / (2.0 * math.pi * a * b) if pressure == "parabolic" else 2.0 * Fz / (math.pi * a * b)
    bi = pressure == "biparabolic"

    def fn(x, y):
        x, y = np.asarray(x, float), np.asarray(y, float)
        xl = _line_halflength(patch, a, b, y)
        with np.errstate(divide="ignore", invalid="ignore"):
            px = np.where(xl > 0, 1.0 - (x / np.where(xl > 0, xl, 1.0)) ** 2, 0.0)
        q = peak * np.clip(px, 0.0, None)
        if bi:
            q = q * np.clip(1.0 - (y / b) ** 2, 0.0, None)
        return q

    return Pressure(f"{pressure} in x" if not bi else "bi-parabolic", fn, peak, Fz, patch, a, b)


def _check_pressure_shape(fn, patch, a, b):
    """A user pressure must be finite, non-negative inside and zero on the boundary where the lines
    y = const end (Assumption 4.2)."""
    t = np.linspace(-1.0, 1.0, 41)
    X, Y = np.meshgrid(a * t, b * t, indexing="ij")
    if patch == "ellipse":
        keep = (X / a) ** 2 + (Y / b) ** 2 <= 1.0
        X, Y = X[keep], Y[keep]
    q = np.asarray(fn(X, Y), float)
    require(np.all(np.isfinite(q)), "pressure q_z finite on the patch", None)
    bad = q < 0
    require(not np.any(bad), "pressure q_z >= 0 on the patch (Assumption 4.2)", None,
            f"q_z({X[bad].flat[0]:.6g}, {Y[bad].flat[0]:.6g}) = {q[bad].flat[0]:.6g}" if np.any(bad) else "")
    # Assumption 4.2: zero where every line y = const meets the boundary, x = +-x_L(y)
    # (the edges x = +-a of the rectangle, the whole boundary of the ellipse)
    yb = b * np.linspace(-1.0, 1.0, 101)
    xb = _line_halflength(patch, a, b, yb)
    bx, by = np.concatenate([xb, -xb]), np.concatenate([yb, yb])
    qb = np.asarray(fn(bx, by), float)
    qin = np.max(np.abs(q)) if q.size else 0.0
    off = np.abs(qb) > 1e-9 * max(qin, 1e-300)
    require(not np.any(off), "pressure q_z = 0 on the boundary of the patch where the lines y = const end, "
            "x = +-x_L(y) (Assumption 4.2)",
            _PATCH_EQ[patch],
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

    @property
    def area(self):
        return float(self.w.sum())


def _trapezoid(n):
    """Composite Simpson weights (n even), divided by the step."""
    t = np.ones(n + 1)
    t[1:-1:2] = 4.0
    t[2:-1:2] = 2.0
    return t / 3.0


def _smoothstep_gauss(r0, r1, m):
    """Gauss-Legendre nodes on [r0, r1] after r = r0 + (r1 - r0)(3t^2 - 2t^3)."""
    t, w = np.polynomial.legendre.leggauss(m)
    t, w = 0.5 * (t + 1.0), 0.5 * w
    r = r0 + (r1 - r0) * (3 * t ** 2 - 2 * t ** 3)
    return r, w * (r1 - r0) * 6 * t * (1 - t)


def _lines(patch, a, b, n, m):
    """Straight characteristics y = eta, from x_L(eta) to -x_L(eta) (classic theory, Sect. 4)."""
    t, wt = np.polynomial.legendre.leggauss(m)
    if patch == "rectangle":
        eta, weta = b * t, b * wt
    else:  # eta = b sin(pi t / 2): smooth integrand at the neutral points (0, +-b)
        th = 0.5 * np.pi * t
        eta, weta = b * np.sin(th), b * np.cos(th) * 0.5 * np.pi * wt
    xl = _line_halflength(patch, a, b, eta)
    h = 2.0 * xl / n
    j = np.arange(n + 1)
    x = xl[:, None] - h[:, None] * j[None, :]
    y = np.broadcast_to(eta[:, None], x.shape).copy()
    w = weta[:, None] * h[:, None] * _trapezoid(n)[None, :]
    return x, y, w, h


def _arcs(patch, a, b, phi_gamma, n, m):
    r"""Characteristic arcs of the exact theory: circles (26a) about (0, 1/phi_gamma).

    Coordinates: :math:`d = r - R` (:math:`R = 1/|\varphi_\gamma|`) and the angle
    :math:`\delta` from the foot of the centre, :math:`x = (R + d)\sin\delta`,
    :math:`\operatorname{sgn}(\varphi_\gamma)\,y = 2R\sin^2(\delta/2) - d\cos\delta`
    (free of cancellation for large R); the bristle moves with
    :math:`d\delta/d\varsigma = -|\varphi_\gamma|`.
    """
    R = 1.0 / abs(phi_gamma)
    S = 1.0 if phi_gamma > 0 else -1.0
    if patch == "rectangle":
        # d at the radii where the arcs change edges: (0, b), corner (+-a, b), (0, -b), corner (+-a, -b)
        d1 = -b
        d2 = (a * a + b * b - 2 * R * b) / (math.hypot(a, R - b) + R)
        d3 = b
        d4 = (a * a + b * b + 2 * R * b) / (math.hypot(a, R + b) + R)
        brk = sorted({d1, d2, d3, d4})
    else:
        brk = [-b, b]
    npan = len(brk) - 1
    mp = max(2, int(math.ceil(m / npan)))
    ds, wds = [], []
    for d0, d1_ in zip(brk[:-1], brk[1:]):
        dd, ww = _smoothstep_gauss(d0, d1_, mp)
        ds.append(dd)
        wds.append(ww)
    d, wd = np.concatenate(ds), np.concatenate(wds)
    r = R + d
    if patch == "rectangle":
        # |delta| in [lo, hi]: y <= b, y >= -b, |x| <= a (mirrored coordinates: centre above)
        cb = np.clip((R - b) / r, -1.0, 1.0)
        cmb = np.clip((R + b) / r, -1.0, 1.0)
        hi = np.minimum(np.arccos(cb), np.arcsin(np.clip(a / r, 0.0, 1.0)))
        lo = np.arccos(cmb)
        split = lo > 0
    else:
        # crossing with the ellipse: (b^2 - a^2) s^2 - 2 b R s + (a^2 + R^2 - r^2) = 0, s = sin t
        A2 = b * b - a * a
        C0 = a * a + R * R - r * r  # = a^2 - 2 R d - d^2
        C0 = a * a - (2 * R + d) * d
        if abs(A2) < 1e-300:
            s = C0 / (2 * b * R)
        else:
            disc = np.sqrt(np.clip((b * R) ** 2 - A2 * C0, 0.0, None))
            s = C0 / (b * R + disc)  # root of smaller magnitude, stable form
        s = np.clip(s, -1.0, 1.0)
        xc = a * np.sqrt(np.clip(1.0 - s * s, 0.0, None))
        hi = np.arctan2(xc, R - b * s)
        lo = np.zeros_like(hi)
        split = np.zeros_like(hi, dtype=bool)
    # characteristics: single arcs (hi -> -hi) and split pairs (hi -> lo, -lo -> -hi)
    starts, ends, dsel, wsel = [], [], [], []
    for k in range(len(d)):
        if split[k]:
            starts += [hi[k], -lo[k]]
            ends += [lo[k], -hi[k]]
            dsel += [d[k], d[k]]
            wsel += [wd[k], wd[k]]
        else:
            starts.append(hi[k])
            ends.append(-hi[k])
            dsel.append(d[k])
            wsel.append(wd[k])
    d0 = np.array(dsel)
    wd0 = np.array(wsel)
    st, en = np.array(starts), np.array(ends)
    j = np.arange(n + 1) / n
    delta = st[:, None] + (en - st)[:, None] * j[None, :]
    rr = (R + d0)[:, None]
    x = rr * np.sin(delta)
    y = S * (2 * R * np.sin(0.5 * delta) ** 2 - d0[:, None] * np.cos(delta))
    length = (st - en) * R  # travelled distance (arc time) along each arc
    h = length / n
    w = (wd0 * (R + d0) / R)[:, None] * h[:, None] * _trapezoid(n)[None, :]  # |phi_g| r dr dvarsigma
    return x, y, w, h


def _is_int(v):
    try:
        return float(v) == int(v)
    except (TypeError, ValueError, OverflowError):
        return False


def line(patch, a, b, eta, n=DEFAULT_STEPS):
    """The single straight characteristic y = ``eta`` (classic theory), weights per unit width
    (so that the forces of :func:`steady_state` on it are line forces, N/m)."""
    require(patch in _PATCH_EQ, "patch is 'rectangle' (55) or 'ellipse' (65)", None, f"patch = {patch!r}")
    require(_is_int(n) and int(n) >= 2 and int(n) % 2 == 0, "steps n an even integer >= 2", None, f"n = {n!r}")
    require(abs(eta) < b, "line y = eta crosses the patch, |eta| < b", _PATCH_EQ[patch], f"eta = {eta!r}")
    n = int(n)
    xl = float(_line_halflength(patch, a, b, np.array([eta]))[0])
    h = np.array([2.0 * xl / n])
    x = (xl - h[0] * np.arange(n + 1))[None, :]
    y = np.full_like(x, float(eta))
    w = h[:, None] * _trapezoid(n)[None, :]
    return Characteristics(x, y, w, h, "classic", patch, float(a), float(b), 0.0)


def characteristics(theory, patch, a, b, phi_gamma=0.0, n=DEFAULT_STEPS, m=None):
    """The characteristic grid of ``theory`` ("classic" or "exact") on ``patch``.

    In the classic theory and in the exact one with :math:`\\varphi_\\gamma = 0`
    the characteristics are the lines y = const; otherwise the circles (26a).
    """
    require(theory in ("classic", "exact"), "theory is 'classic' (Sect. 4) or 'exact' (Sect. 3)", None,
            f"theory = {theory!r}")
    require(patch in _PATCH_EQ, "patch is 'rectangle' (55) or 'ellipse' (65)", None, f"patch = {patch!r}")
    if m is None:
        m = DEFAULT_LINES[(theory, patch)]
    require(_is_int(n) and int(n) >= 2, "steps n an integer >= 2", None, f"n = {n!r}")
    require(_is_int(m) and int(m) >= 2, "characteristics m an integer >= 2", None, f"m = {m!r}")
    require(int(n) % 2 == 0, "steps n even (Simpson's rule along the characteristics)", None, f"n = {n!r}")
    n, m = int(n), int(m)
    if theory == "exact" and phi_gamma != 0.0:
        require(b * abs(phi_gamma) < 1,
                "b |chi_gamma phi| < 1: every point of the patch on the near side of the cambering centre, "
                "y sgn(phi_gamma) < 1/|phi_gamma|", "54a/54b", f"b |phi_gamma| = {b * abs(phi_gamma)!r}")
        if patch == "ellipse":
            require((a * a - b * b) * abs(phi_gamma) <= b,
                    "a^2 <= b (b + 1/|phi_gamma|): the whole front half is the leading edge (Sect. 3.3)", "69",
                    f"a = {a!r}, b = {b!r}, phi_gamma = {phi_gamma!r}")
        x, y, w, h = _arcs(patch, a, b, float(phi_gamma), n, m)
    else:
        x, y, w, h = _lines(patch, a, b, n, m)
        phi_gamma = 0.0
    return Characteristics(x, y, w, h, theory, patch, float(a), float(b), float(phi_gamma))


# ---------------------------------------------------------------------------
# the march
# ---------------------------------------------------------------------------
@dataclasses.dataclass
class SteadyResult:
    """Steady state at the operating points (leading dimension ``p``).

    ``ux, uy``: deflection at the nodes, shape ``(p, m, n + 1)`` (m);
    ``sliding``: boolean, same shape; ``Fx, Fy, Mz`` shape ``(p,)`` (N, N m);
    ``grid``: the :class:`Characteristics`; ``qz``: pressure at the nodes.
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


def _stiffness(k):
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
                    # s = alpha T/|T| + beta J T/|T| with beta = -rho e/|T|, alpha = sqrt(1 - beta^2)
                    ok = tn > 0
                    tq = np.where(ok, tn, 1.0)
                    tx, ty = Tx / tq, Ty / tq
                    beta = -(rho / tq) * e
                    alpha = np.sqrt(np.clip(1.0 - beta * beta, 0.0, None))
                    shx = np.where(ok, alpha * tx + beta * ty, 0.0)
                    shy = np.where(ok, alpha * ty - beta * tx, 0.0)
                    vx = np.where(over, rho * shx, vx)
                    vy = np.where(over, rho * shy, vy)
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
    arrs = np.broadcast_arrays(*[np.asarray(v, float) for v in kw.values()])
    shape = arrs[0].shape
    out = {k: v.reshape(-1).copy() for k, v in zip(kw, arrs)}
    for k, v in out.items():
        bad = ~np.isfinite(v)
        require(not np.any(bad), f"{k} is finite (no NaN or infinity)", "1",
                f"{k} = {v[bad][0]!r} at point {int(np.argmax(bad))}" if np.any(bad) else "")
    return shape, out


def _same(u, v):
    return u is not None and v is not None and abs(float(u) - float(v)) <= 1e-12 * max(abs(float(u)), abs(float(v)))


def steady_state(theory, patch, sigma_x, sigma_y, phi, chi_gamma=1.0, *, mu, k, Fz, a, b,
                 pressure="parabolic", n=DEFAULT_STEPS, m=None, grid=None):
    r"""Steady state with limited friction at one or many operating points.

    Parameters
    ----------
    theory : {"classic", "exact"}
        Classic theory (Sect. 4) or exact theory (Sect. 3).
    patch : {"rectangle", "ellipse"}
        Rectangle (55) or ellipse (65) with semiaxes ``a``, ``b`` (m).
    sigma_x, sigma_y, phi, chi_gamma : array_like
        Slips (-), spin (1/m) and camber ratio (-), broadcast together; in the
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
        Stiffness per unit area (isotropic) or the matrix :math:`\mathbf K_t` (8), N/m^3.
    Fz : float
        Vertical load, N.
    pressure : str or callable
        See :func:`make_pressure`.
    n, m : int
        Steps along each characteristic (even) and number of characteristics
        (default :data:`DEFAULT_STEPS`, :data:`DEFAULT_LINES`).
    grid : Characteristics, optional
        Use these characteristics instead of building them (e.g. a single line
        y = const of the classic theory); ``n``, ``m`` are then ignored.  The grid must
        be built for ``patch``, ``a``, ``b`` and the :math:`\varphi_\gamma` of the call,
        and a :class:`Pressure` passed as ``pressure`` for ``patch``, ``a``, ``b``, ``Fz``
        (:class:`~brushsym.errors.InputError` otherwise).

    Returns
    -------
    SteadyResult
        Forces of shape ``(p,)`` (p = number of broadcast points), fields ``(p, m', n + 1)``.
    """
    require(theory in ("classic", "exact"), "theory is 'classic' (Sect. 4) or 'exact' (Sect. 3)", None,
            f"theory = {theory!r}")
    mu = float(mu)
    require(not math.isnan(mu) and mu > 0, "mu > 0 (friction coefficient)", "4b", f"mu = {mu!r}")
    K = _stiffness(k)
    shape, pts = _as_points(sigma_x=sigma_x, sigma_y=sigma_y, phi=phi, chi_gamma=chi_gamma)
    if isinstance(pressure, Pressure):
        pr = pressure
        if pr.patch is not None:
            require(pr.patch == patch and _same(pr.a, a) and _same(pr.b, b),
                    "the pressure is built for the patch and semiaxes of the call", _PATCH_EQ.get(patch),
                    f"pressure for {pr.patch} a = {pr.a!r}, b = {pr.b!r}; call: {patch} a = {a!r}, b = {b!r}")
        require(_same(pr.Fz, Fz), "the pressure is normalised to the load Fz of the call", None,
                f"pressure Fz = {pr.Fz!r}, Fz = {Fz!r}")
    else:
        pr = make_pressure(pressure, patch, a, b, Fz)
    sx, sy, ph, cg = pts["sigma_x"], pts["sigma_y"], pts["phi"], pts["chi_gamma"]
    if theory == "classic":
        chi_psi = np.zeros_like(sx)
        pg = 0.0
    else:
        chi_psi = 1.0 - cg
        pgs = cg * ph
        pg = float(pgs[0]) if pgs.size else 0.0
        require(np.all(pgs == pg), "phi_gamma = chi_gamma phi equal at every operating point of one call", None,
                f"values {np.unique(pgs)[:4].tolist()}")
    if grid is None:
        grid = characteristics(theory, patch, a, b, pg, n, m)
    else:
        require(grid.patch == patch and _same(grid.a, a) and _same(grid.b, b),
                "the characteristics (grid) are built for the patch and semiaxes of the call", _PATCH_EQ.get(patch),
                f"grid for {grid.patch} a = {grid.a!r}, b = {grid.b!r}; call: {patch} a = {a!r}, b = {b!r}")
        require(_same(grid.phi_gamma, pg) and (grid.theory == theory or grid.phi_gamma == 0.0),
                "the characteristics (grid) are those of the theory and of phi_gamma = chi_gamma phi of the call "
                "(lines y = const for phi_gamma = 0, circles (26a) otherwise)", "26a",
                f"grid: {grid.theory} theory, phi_gamma = {grid.phi_gamma!r}; call: {theory} theory, "
                f"phi_gamma = {pg!r}")
    qz = np.asarray(pr(grid.x, grid.y), float)
    require(np.all(np.isfinite(qz)) and np.all(qz >= 0), "pressure q_z >= 0 and finite at the nodes", None)
    if math.isinf(mu):
        qz_eff = np.where(qz > 0, qz, 1.0)  # mu q_z = inf: no bound anywhere
    else:
        qz_eff = qz
    ux, uy, sl = _march(grid, sx, sy, ph, chi_psi, mu, K, qz_eff)
    with np.errstate(over="ignore", invalid="ignore"):  # checked below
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
    return SteadyResult(ux, uy, sl, Fx.reshape(shape), Fy.reshape(shape), Mz.reshape(shape), qx, qy, qz, grid)


def steady_forces(theory, patch, sigma_x, sigma_y, phi, chi_gamma=1.0, **kw):
    """Forces and moment ``(Fx, Fy, Mz)`` (N, N, N m) of :func:`steady_state`, arrays of the
    broadcast shape of the slips."""
    r = steady_state(theory, patch, sigma_x, sigma_y, phi, chi_gamma, **kw)
    return r.Fx, r.Fy, r.Mz
