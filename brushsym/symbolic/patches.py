r"""The contact patches: the rectangle (55) and the ellipse (65), in one place.

Everything the library and the derivations know about the shape of a patch is
here, in three arithmetics:

* **symbolic** (SymPy): :data:`PATCHES` holds, for each patch, its equation,
  the leading edge of the classic theory :math:`x = x_\mathscr{L}(y)` (56a),
  (66a) and the trailing edge :math:`x = x_\mathscr{T}(y)` (:func:`leading_edge`,
  :func:`trailing_edge`), the inside test as a SymPy condition, the boundary
  functions whose gradients are the outward normals; :func:`input_conditions`
  lists them as the conditions on the inputs of a generated kernel;
* **float** (NumPy): :func:`half_length` (the leading edge
  :math:`x_\mathscr{L}(y)`, so that a line :math:`y = \eta` crosses the patch on
  :math:`|x| \le x_\mathscr{L}(\eta)`), :func:`inside`, :func:`gauge`, :func:`area`, and the
  patch objects of the characteristic solver, :class:`RectanglePatch` and
  :class:`EllipsePatch` (:func:`make_patch`);
* **mpmath**: :func:`mp_half_length` and the patches of the arbitrary-precision
  reference, :class:`MPRectangle` and :class:`MPEllipse` (:func:`make_mp_patch`).

The names are ``"rectangle"`` and ``"ellipse"`` (:data:`NAMES`); :data:`EQ` gives
the equation of each.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import sympy as sp

from . import symbols as S
from ..errors import require

__all__ = [
    "NAMES",
    "EQ",
    "PATCHES",
    "check_name",
    "leading_edge",
    "trailing_edge",
    "input_conditions",
    "half_length",
    "mp_half_length",
    "inside",
    "gauge",
    "area",
    "BOUNDARY_TOL",
    "Patch",
    "RectanglePatch",
    "EllipsePatch",
    "make_patch",
    "MPPatch",
    "MPRectangle",
    "MPEllipse",
    "make_mp_patch",
]

x, y, s, a, b = S.x, S.y, S.s, S.a, S.b

#: the patches, in the order of the paper
NAMES = ("rectangle", "ellipse")
#: the equation that defines each patch
EQ = {"rectangle": "55", "ellipse": "65"}


def check_name(patch):
    """``patch`` if it is ``"rectangle"`` or ``"ellipse"``, else :class:`~brushsym.errors.InputError`."""
    require(isinstance(patch, str) and patch in EQ, "patch is 'rectangle' (55) or 'ellipse' (65)", None,
            f"patch = {patch!r}")
    return patch


# --------------------------------------------------------------------------
# symbolic
# --------------------------------------------------------------------------
#: per patch: ``eq`` (its equation), ``leading`` (the equation of its leading edge in the
#: classic theory), ``xL`` and ``xT`` (the leading and trailing edges x = x_L(y), x = x_T(y)),
#: ``inside`` (the closed patch as the input condition of a kernel, with a rounding margin on the
#: ellipse) with ``inside_text``, ``closed`` (the closed patch, exactly), ``boundary`` and
#: ``rear_boundary`` (functions vanishing on the front and rear boundary, with the outward
#: normal as gradient) and ``leading_point``, ``trailing_point`` (substitutions giving a
#: point of the front and of the rear boundary)
PATCHES = {
    "rectangle": dict(
        eq="55", leading="56a", xL=a, xT=-a,
        inside=sp.And(sp.Abs(x) <= a, sp.Abs(y) <= b),
        inside_text="point inside the rectangular patch |x| <= a, |y| <= b",
        closed=sp.And(sp.Le(sp.Abs(x), a), sp.Le(sp.Abs(y), b)),
        # the straight edge x = a: boundary function, outward normal its gradient;
        # the edge x = -a is its mirror image (trailing)
        boundary=x - a, rear_boundary=-x - a, leading_point={x: a}, trailing_point={x: -a}),
    "ellipse": dict(
        eq="65", leading="66a", xL=a * sp.sqrt(1 - y ** 2 / b ** 2), xT=-a * sp.sqrt(1 - y ** 2 / b ** 2),
        # |y| <= b keeps x_L real; a relative tolerance of 1e-12 admits boundary points
        # computed in floating point
        inside=sp.And(sp.Abs(y) <= b, x ** 2 / a ** 2 + y ** 2 / b ** 2 <= 1 + sp.Float("1e-12")),
        inside_text="point inside the elliptical patch |y| <= b, x^2/a^2 + y^2/b^2 <= 1 (accepted up to "
                    "1 + 1e-12, a rounding margin)",
        closed=sp.Le(x ** 2 / a ** 2 + y ** 2 / b ** 2, 1),
        # boundary points (a w, +-b sqrt(1 - w^2)) with w >= 0 (front half) and their
        # mirror images (-a w, ...): w = 0 at the points (0, +-b)
        boundary=x ** 2 / a ** 2 + y ** 2 / b ** 2 - 1,
        rear_boundary=x ** 2 / a ** 2 + y ** 2 / b ** 2 - 1,
        leading_point={x: a * sp.Symbol("w", nonnegative=True)},
        trailing_point={x: -a * sp.Symbol("w", nonnegative=True)}),
}


def leading_edge(patch):
    r"""The leading edge of the classic theory, :math:`x_\mathscr{L}(y)`: ``a`` (56a) or
    ``a sqrt(1 - y^2/b^2)`` (66a)."""
    return PATCHES[check_name(patch)]["xL"]


def trailing_edge(patch):
    r"""The trailing edge of the classic theory, :math:`x_\mathscr{T}(y) = -x_\mathscr{L}(y)`."""
    return PATCHES[check_name(patch)]["xT"]


def input_conditions(patch, with_s=False):
    """The conditions on the inputs of a function evaluated at a point (x, y) of ``patch``, as
    ``(condition, text, equation)``: a > 0, b > 0, the point inside the patch and, with
    ``with_s``, s >= 0 (the conditions of the generated kernels are built from them)."""
    P = PATCHES[check_name(patch)]
    c = [(sp.Gt(a, 0, evaluate=False), "a > 0 (semilength of the patch)", P["eq"]),
         (sp.Gt(b, 0, evaluate=False), "b > 0 (semiwidth of the patch)", P["eq"]),
         (P["inside"], P["inside_text"], P["eq"])]
    if with_s:
        c.append((sp.Ge(s, 0, evaluate=False), "s >= 0 (travelled distance)", "11"))
    return c


# --------------------------------------------------------------------------
# float and mpmath functions
# --------------------------------------------------------------------------
def half_length(patch, a, b, y):
    r"""The leading edge :math:`x_\mathscr{L}(y)` in floats (a NumPy array of the shape of ``y``):
    ``a`` on the rectangle, :math:`a\sqrt{1 - y^2/b^2}` on the ellipse (0 for :math:`|y| > b`)."""
    if patch == "rectangle":
        return np.full_like(np.asarray(y, float), a)
    return a * np.sqrt(np.clip(1.0 - (np.asarray(y, float) / b) ** 2, 0.0, None))


def mp_half_length(patch, a, b, y):
    r"""The leading edge :math:`x_\mathscr{L}(y)` in mpmath (0 for :math:`|y| > b` on the ellipse)."""
    if patch == "rectangle":
        return a
    return a * mpmath.sqrt(max(mpmath.mpf(0), 1 - (y / b) ** 2))


def inside(patch, x, y, a, b, *, shrink=1, strict=False):
    """Membership of (x, y) in the patch scaled by ``shrink`` (closed, or open with ``strict``):
    ``|x| <= shrink a`` and ``|y| <= shrink b``, or ``x^2/a^2 + y^2/b^2 <= shrink^2``.

    Works on floats, mpmath numbers and NumPy arrays (elementwise, a boolean array)."""
    if patch == "rectangle":
        if strict:
            return (abs(x) < shrink * a) & (abs(y) < shrink * b)
        return (abs(x) <= shrink * a) & (abs(y) <= shrink * b)
    r = (x / a) ** 2 + (y / b) ** 2
    return r < shrink ** 2 if strict else r <= shrink ** 2


def gauge(patch, x, y, a, b):
    """The gauge of the patch at (x, y), in floats: ``max(|x|/a, |y|/b)`` on the rectangle,
    ``sqrt(x^2/a^2 + y^2/b^2)`` on the ellipse; below 1 inside, 1 on the boundary."""
    if patch == "rectangle":
        return np.maximum(np.abs(x) / a, np.abs(y) / b)
    return np.hypot(x / a, y / b)


def area(patch, a, b):
    """The area of the patch: 4 a b or pi a b."""
    return 4.0 * a * b if patch == "rectangle" else math.pi * a * b


# --------------------------------------------------------------------------
# the float patches of the characteristic solver
# --------------------------------------------------------------------------
#: default tolerance of the boundary test of the rectangle: a trajectory has
#: left the patch when the exit function exceeds it.  It keeps a trajectory
#: running along a straight edge (the neutral lateral edges of the rectangle in
#: the classic theory, Eq. 9b) inside the patch.
BOUNDARY_TOL = 1e-13


class Patch:
    r"""Common interface of the float contact patches (a fixed, compact set).

    A patch provides :meth:`inside` (membership of the closed set) and
    :meth:`exit_function`, a continuous function that is negative in the
    interior, zero on the boundary and positive outside; the solver uses it as
    the terminal event of the backward trajectory.  :meth:`leading_edge_x` and
    :meth:`trailing_edge_x` parametrise the leading and trailing edges
    :math:`x = x_\mathscr{L}(y)`, :math:`x = x_\mathscr{T}(y)` *of the classic
    theory* (:math:`\bar{\boldsymbol v}_t = -\hat{\boldsymbol e}_x`, Sect. 4);
    in the exact theory the leading edge is found by the solver itself.
    """

    name = "patch"
    #: exit threshold used by :func:`solve` unless given
    boundary_tol = 0.0

    def __init__(self, a, b):
        a, b = float(a), float(b)
        require(math.isfinite(a) and a > 0, "a > 0 (semilength of the patch)", self.eq, f"a = {a!r}")
        require(math.isfinite(b) and b > 0, "b > 0 (semiwidth of the patch)", self.eq, f"b = {b!r}")
        self.a, self.b = a, b

    def inside(self, x, y, tol=BOUNDARY_TOL):
        """Boolean array: ``True`` where :math:`(x, y)` lies in the closed patch
        (up to the relative tolerance ``tol``)."""
        return self.exit_function(np.asarray(x, float), np.asarray(y, float)) <= tol

    def boundary_event(self, tol=BOUNDARY_TOL):
        """A terminal :func:`scipy.integrate.solve_ivp` event ``event(tau, X)`` that
        fires when the trajectory state ``X = (x, y, ...)`` leaves the patch,
        i.e. when :meth:`exit_function` rises through ``tol``."""

        def event(tau, X):
            return float(self.exit_function(X[0], X[1])) - tol

        event.terminal, event.direction = True, 1.0
        return event

    @property
    def max_path(self):
        """An upper bound of the length of a trajectory arc inside the patch
        for the velocity fields considered (used as the horizon of the
        steady-state back-trace)."""
        return 50.0 * (self.a + self.b)

    def __repr__(self):
        return f"{type(self).__name__}(a={self.a!r}, b={self.b!r})"


class RectanglePatch(Patch):
    r"""Rectangular contact patch :math:`|x| \le a,\ |y| \le b`, Eq. (55).

    Parameters
    ----------
    a, b : float
        Semilength and semiwidth, m.
    """

    name = "rectangle"
    eq = "55"
    boundary_tol = BOUNDARY_TOL

    def exit_function(self, x, y):
        r""":math:`\max(|x|/a, |y|/b) - 1` (negative inside, zero on the boundary)."""
        return gauge("rectangle", x, y, self.a, self.b) - 1.0

    def constraints(self):
        """Smooth functions whose largest value is the exit function, with their gradients:
        the four edges x/a - 1, -x/a - 1, y/b - 1, -y/b - 1."""
        a, b = self.a, self.b
        return [(lambda x, y: x / a - 1.0, lambda x, y: (1.0 / a, 0.0)),
                (lambda x, y: -x / a - 1.0, lambda x, y: (-1.0 / a, 0.0)),
                (lambda x, y: y / b - 1.0, lambda x, y: (0.0, 1.0 / b)),
                (lambda x, y: -y / b - 1.0, lambda x, y: (0.0, -1.0 / b))]

    def leading_edge_x(self, y):
        """Leading edge of the classic theory, :math:`x_\\mathscr{L} = a` (56a)."""
        return np.full_like(np.asarray(y, float), self.a)

    def trailing_edge_x(self, y):
        """Trailing edge of the classic theory, :math:`x_\\mathscr{T} = -a`."""
        return np.full_like(np.asarray(y, float), -self.a)


class EllipsePatch(Patch):
    r"""Elliptical contact patch :math:`x^2/a^2 + y^2/b^2 \le 1`, Eq. (65).

    Parameters
    ----------
    a, b : float
        Semiaxes along x and y, m.
    """

    name = "ellipse"
    eq = "65"
    #: no trajectory runs along the curved boundary, so no margin is needed;
    #: a zero threshold keeps the error of a tangential exit (near the neutral
    #: points (0, +-b), Eq. 9b) at the square root of the rounding level
    boundary_tol = 0.0

    def exit_function(self, x, y):
        r""":math:`\sqrt{x^2/a^2 + y^2/b^2} - 1` (negative inside, zero on the boundary)."""
        return gauge("ellipse", x, y, self.a, self.b) - 1.0

    def constraints(self):
        """The smooth function x^2/a^2 + y^2/b^2 - 1 (positive exactly where the exit function is)
        with its gradient."""
        a, b = self.a, self.b
        return [(lambda x, y: (x / a) ** 2 + (y / b) ** 2 - 1.0,
                 lambda x, y: (2.0 * x / a ** 2, 2.0 * y / b ** 2))]

    def leading_edge_x(self, y):
        r"""Leading edge of the classic theory, :math:`x_\mathscr{L} = a\sqrt{1-y^2/b^2}` (66a)."""
        y = np.asarray(y, float)
        return self.a * np.sqrt(np.clip(1.0 - (y / self.b) ** 2, 0.0, None))

    def trailing_edge_x(self, y):
        r"""Trailing edge of the classic theory, :math:`x_\mathscr{T} = -a\sqrt{1-y^2/b^2}`."""
        return -self.leading_edge_x(y)


def make_patch(patch, a=None, b=None):
    """A patch object from its name (``"rectangle"`` or ``"ellipse"``) and
    semiaxes, or ``patch`` itself if it already is a patch object."""
    if isinstance(patch, Patch) or (hasattr(patch, "exit_function") and hasattr(patch, "inside")):
        return patch
    kinds = {"rectangle": RectanglePatch, "ellipse": EllipsePatch}
    require(patch in kinds, "patch is 'rectangle' (55) or 'ellipse' (65)", None, f"patch = {patch!r}")
    return kinds[patch](a, b)


# --------------------------------------------------------------------------
# the mpmath patches of the reference (as sets: one function g_i <= 0 per smooth piece of the boundary)
# --------------------------------------------------------------------------
class MPPatch:
    """Common interface of the mpmath contact patches: one function g_i <= 0 per smooth piece of
    the boundary (:meth:`g`, its derivative :meth:`dg`, its Taylor models :meth:`models`) and
    the membership test :meth:`contains` with a relative tolerance."""

    name = "patch"
    eq = None

    def __init__(self, a, b):
        for name, v, what in (("a", a, "semilength"), ("b", b, "semiwidth")):
            ok = mpmath.isfinite(v) and v > 0
            require(ok, f"{name} > 0 ({what} of the patch)", self.eq, f"{name} = {v!r}")
        self.a, self.b = a, b

    def models(self, E, delta, margin):
        r"""Taylor models ``(edge, c0, c1, c2, T, T1, M)`` of every :math:`g_i` along
        the expansion ``E`` of the trajectory on ``[0, delta]``: for
        :math:`0 \le \tau \le \delta`, :math:`|g_i - c_0 - c_1\tau - c_2\tau^2| \le
        T(\tau/\delta)^3 + M` and :math:`|g_i' - c_1 - 2c_2\tau| \le T_1(\tau/\delta)^2`;
        ``margin`` bounds the truncation error of the state, ``M`` its effect on
        :math:`g_i`."""
        raise NotImplementedError  # pragma: no cover - interface

    def __repr__(self):
        return f"{type(self).__name__}(a={mpmath.nstr(self.a, 15)}, b={mpmath.nstr(self.b, 15)})"


class MPRectangle(MPPatch):
    r"""Rectangular patch :math:`|x| \le a,\ |y| \le b`, Eq. (55), as four
    half-planes :math:`g = \pm x/a - 1 \le 0`, :math:`g = \pm y/b - 1 \le 0`."""

    name = "rectangle"
    eq = "55"
    edges = ("x=a", "x=-a", "y=b", "y=-b")
    # (component, sign, semiaxis) of each edge
    _spec = {"x=a": (0, 1, "a"), "x=-a": (0, -1, "a"), "y=b": (1, 1, "b"), "y=-b": (1, -1, "b")}

    def contains(self, x, y, rtol):
        return abs(x) <= self.a * (1 + rtol) and abs(y) <= self.b * (1 + rtol)

    def g(self, edge, x, y):
        i, sg, ax = self._spec[edge]
        return sg * (x, y)[i] / getattr(self, ax) - 1

    def dg(self, edge, x, y, dx, dy):
        i, sg, ax = self._spec[edge]
        return sg * (dx, dy)[i] / getattr(self, ax)

    def models(self, E, delta, margin):
        parts = (E.split(0, delta), E.split(1, delta))
        out = []
        for edge in self.edges:
            i, sg, ax = self._spec[edge]
            L = getattr(self, ax)
            q0, q1, q2, t, t1 = parts[i]
            out.append((edge, sg * q0 / L - 1, sg * q1 / L, sg * q2 / L, t / L, t1 / L, margin / L))
        return out


class MPEllipse(MPPatch):
    r"""Elliptical patch :math:`x^2/a^2 + y^2/b^2 \le 1`, Eq. (65), as one
    function :math:`g = x^2/a^2 + y^2/b^2 - 1 \le 0`."""

    name = "ellipse"
    eq = "65"
    edges = ("ellipse",)

    def contains(self, x, y, rtol):
        return (x / self.a) ** 2 + (y / self.b) ** 2 <= (1 + rtol) ** 2

    def g(self, edge, x, y):
        return (x / self.a) ** 2 + (y / self.b) ** 2 - 1

    def dg(self, edge, x, y, dx, dy):
        return 2 * x * dx / self.a ** 2 + 2 * y * dy / self.b ** 2

    @staticmethod
    def _square(q0, q1, q2, t, t1, delta):
        """Coefficients 0-2 of the square of a series and majorants of the rest
        (and of its derivative) on [0, delta]."""
        A1, A2 = abs(q1), abs(q2)
        Q = abs(q0) + A1 * delta + A2 * delta ** 2  # majorant of the quadratic part
        Q1 = A1 + 2 * A2 * delta
        c0, c1, c2 = q0 * q0, 2 * q0 * q1, q1 * q1 + 2 * q0 * q2
        d3 = delta ** 3
        # degree >= 3 part of the majorant (Q + t)^2: 2 A1 A2 d^3 + A2^2 d^4 + 2 Q t + t^2
        T = 2 * A1 * A2 * d3 + A2 * A2 * d3 * delta + 2 * Q * t + t * t
        T1 = 6 * A1 * A2 * delta ** 2 + 4 * A2 * A2 * d3 + 2 * (Q1 * t + Q * t1) + 2 * t * t1
        return c0, c1, c2, T, T1

    def models(self, E, delta, margin):
        sx = self._square(*E.split(0, delta), delta)
        sy = self._square(*E.split(1, delta), delta)
        a2, b2 = self.a ** 2, self.b ** 2
        c0 = sx[0] / a2 + sy[0] / b2 - 1
        rest = [sx[k] / a2 + sy[k] / b2 for k in range(1, 5)]
        return [("ellipse", c0, *rest, 3 * margin * (1 / self.a + 1 / self.b))]


def make_mp_patch(patch, a, b):
    """An mpmath patch from its name and semiaxes (mpmath numbers)."""
    kinds = {"rectangle": MPRectangle, "ellipse": MPEllipse}
    require(patch in kinds, "patch is 'rectangle' (55) or 'ellipse' (65)", None, f"patch = {patch!r}")
    return kinds[patch](a, b)
