"""Appendix B.1 — the BC and the IC are noncharacteristic (Eq. 19, Prop. B.1).

The PDE (15) is solved along its characteristics (16): a point of the data
curve, labelled by :math:`\\boldsymbol\\rho = (\\rho_1, \\rho_2)`, starts at
:math:`(\\boldsymbol x_0(\\boldsymbol\\rho), s_0(\\boldsymbol\\rho))` and is carried by
the bristle velocity for a distance :math:`\\varsigma`.  The solution can be
transformed back to :math:`(\\boldsymbol x, s)` near the data where the Jacobian
determinant (19) of :math:`(\\rho_1, \\rho_2, \\varsigma) \\mapsto (x, y, s)` is
neither zero nor infinite.

This module

* computes :math:`\\det\\mathbf J(\\boldsymbol\\rho, 0)` for a data curve
  :math:`\\boldsymbol x_0(\\boldsymbol\\rho)`, :math:`s_0 = \\rho_1` given by arbitrary
  functions and an arbitrary velocity field :math:`\\bar{\\boldsymbol v}_t(\\boldsymbol x, s)`
  (a characteristic written by Taylor's theorem with an arbitrary remainder), and
  proves that it is (70), the bristle flux (71)-(72) through the edge relative to
  its own motion, and (73)-(74); for the velocity field (2a) with a camber spin
  varying with :math:`s` it derives (70) from the integral solution (17b);
* proves (75): the IC gives :math:`\\det\\mathbf J(\\boldsymbol\\rho, 0) = 1`;
* for a counter-clockwise parametrisation of the boundary shows
  :math:`\\det\\mathbf J_0 = -\\lVert\\partial_{\\rho_2}\\boldsymbol x_0\\rVert\\,
  (\\bar{\\boldsymbol v}_t - \\bar{\\boldsymbol v}_{\\partial\\mathscr P})\\cdot\\hat{\\boldsymbol\\nu}_{\\partial\\mathscr P}`,
  so that the sign of :math:`\\det\\mathbf J_0` classifies the boundary as in
  Definition 2.1 (9): positive on the leading edge, zero exactly at the neutral
  points, negative on the trailing edge;
* computes :math:`\\det\\mathbf J_0` along the whole boundary of the rectangle
  (55) and of the ellipse (65) for the exact velocity field (2a) and for the
  classic one :math:`-\\hat{\\boldsymbol e}_x`, classifies every edge, and shows
  where an edge changes classification (the lateral sides of the rectangle at
  :math:`x = 0`; its front and rear sides once :math:`b|\\varphi_\\gamma| > 1`; the
  ellipse once :math:`a^2 > b(b + 1/|\\varphi_\\gamma|)`);
* proves that :math:`\\det\\mathbf J` is constant along every characteristic
  (Liouville's formula; the field (2a) is solenoidal), so that
  :math:`|\\det\\mathbf J_0(\\rho_2)|\\,\\mathrm d\\rho_2\\,\\mathrm d\\varsigma` is the area
  element of the patch in characteristic coordinates: a force
  :math:`\\int_{\\mathscr P} f\\,\\mathrm dA` is
  :math:`\\int_{\\mathscr L}\\int_0^{T(\\rho_2)} f\\,\\det\\mathbf J_0(\\rho_2)\\,\\mathrm d\\varsigma\\,\\mathrm d\\rho_2`.

The numeric checks compare :math:`\\det\\mathbf J` with finite differences of the
characteristic map obtained by integrating (16b) with mpmath (never from the
closed forms), and the area element with finite differences of the entry point
and entry distance found by the independent solver
:mod:`brushsym.solvers.mp_reference`.
"""

from functools import cache

import mpmath
import sympy as sp

from brushsym.symbolic import model as M
from brushsym.symbolic import symbols as S
from brushsym.verification.checks import (
    Counterexample,
    Domain,
    ExactEqual,
    ExactSign,
    ExactZero,
    NumericCompare,
)
from brushsym.verification.claims import ClaimBody, claim
from brushsym.errors import require
from brushsym.derivations import sect3_exact as E
from brushsym.derivations.appA_exact_patches import SIGNS, ellipse_flux, g, hb, on_side
from brushsym.symbolic.patches import inside

r1, r2, vs = S.rho1, S.rho2, S.varsigma
x, y, s = S.x, S.y, S.s
a, b = S.a, S.b
pg = S.phi_gamma
X = sp.Matrix([x, y])
theta = sp.Symbol("theta", real=True)  # parameter of the ellipse x = a cos(theta), y = b sin(theta)
xp = sp.Symbol("x_p", positive=True)  # |x| of a point of a lateral side of the rectangle

#: data curve x_0(rho), y_0(rho) (BC: a parametrisation of the leading edge) as arbitrary functions
X0f = sp.Function("x_0", real=True)(r1, r2)
Y0f = sp.Function("y_0", real=True)(r1, r2)
#: an arbitrary velocity field vbar_t(x, s)
Vx, Vy = sp.Function("vbar_x", real=True), sp.Function("vbar_y", real=True)


def general_velocity(px, py, ps):
    """An arbitrary tangential velocity field :math:`\\bar{\\boldsymbol v}_t(\\boldsymbol x, s)`."""
    return sp.Matrix([Vx(px, py, ps), Vy(px, py, ps)])


def exact_velocity(px, py, ps, phi_gamma=None):
    """The velocity field (2a), with a constant camber spin or ``phi_gamma(s)``."""
    spin = pg if phi_gamma is None else phi_gamma(ps)
    return M.velocity_field(sp.Matrix([px, py]), spin)


def classic_velocity(px, py, ps):
    """The classic velocity field :math:`-\\hat{\\boldsymbol e}_x` (Sect. 4.1)."""
    return M.classic_velocity_field()


def jacobian(xs, ss):
    """The matrix of (19): d(x, y, s)/d(rho_1, rho_2, varsigma)."""
    return sp.Matrix([xs[0], xs[1], ss]).jacobian([r1, r2, vs])


def taylor_characteristic(x0, s0, velocity):
    """A C^2 solution of (16a), (16b) with data (x_0, s_0) at varsigma = 0, written by Taylor's
    theorem: x = x_0 + varsigma v(x_0, s_0) + varsigma^2 R(rho, varsigma), R arbitrary; s = varsigma + s_0 (17a)."""
    R = [sp.Function(n, real=True)(r1, r2, vs) for n in ("R_x", "R_y")]
    v0 = velocity(x0[0], x0[1], s0)
    xs = sp.Matrix([x0[i] + vs * v0[i] + vs ** 2 * R[i] for i in range(2)])
    return xs, vs + s0


def J0(x0, s0, velocity):
    """J(rho, 0) of (19) for the data (x_0, s_0), from :func:`taylor_characteristic`."""
    xs, ss = taylor_characteristic(x0, s0, velocity)
    return jacobian(xs, ss).subs(vs, 0).doit()


def det_J0_boundary(xB, velocity):
    """det J(rho, 0) for the BC of a fixed patch: x_0 = x_B(rho_2), s_0 = rho_1 (Prop. B.1)."""
    return sp.expand(J0(xB, r1, velocity).det())


# --------------------------------------------------------------------------
# the paper's forms (70)-(75)
# --------------------------------------------------------------------------
def paper_J0_bc(v_third=None):
    """(70): the matrix J_0 for the BC; ``v_third`` is its third column (v_x, v_y), by default the
    arbitrary field at (x_0(rho), rho_1)."""
    v = general_velocity(X0f, Y0f, r1) if v_third is None else v_third
    return sp.Matrix([[X0f.diff(r1), X0f.diff(r2), v[0]],
                      [Y0f.diff(r1), Y0f.diff(r2), v[1]],
                      [1, 0, 1]])


def nu_L(x0=None):
    """(72a): nu_L = [-d y_0/d rho_2, d x_0/d rho_2]."""
    x0 = sp.Matrix([X0f, Y0f]) if x0 is None else x0
    return sp.Matrix([-x0[1].diff(r2), x0[0].diff(r2)])


def v_L(x0=None):
    """(72a): velocity of the leading edge, [d x_0/d rho_1, d y_0/d rho_1]."""
    x0 = sp.Matrix([X0f, Y0f]) if x0 is None else x0
    return sp.Matrix([x0[0].diff(r1), x0[1].diff(r1)])


def flux_paper(velocity=general_velocity):
    """(71): [v_t(x_0(rho), rho_1) - v_L(x_0(rho))] . nu_L(x_0(rho))."""
    v = velocity(X0f, Y0f, r1)
    return ((v - v_L()).T * nu_L())[0]


def paper_J0_ic(v_third=None):
    """(75): J_0 for the IC (s_0 = 0, x_0 = rho_1, y_0 = rho_2)."""
    v = general_velocity(r1, r2, 0) if v_third is None else v_third
    return sp.Matrix([[1, 0, v[0]], [0, 1, v[1]], [0, 0, 1]])


_PAPER_TEX_BC = (r"\det \mathbf{J}_{0}(\boldsymbol{\rho}) = \begin{vmatrix} \frac{\partial x_{0}}{\partial "
                 r"\rho_{1}} & \frac{\partial x_{0}}{\partial \rho_{2}} & \bar{v}_{x}(y_{0}(\boldsymbol{\rho}),"
                 r" \rho_{1}) \\ \frac{\partial y_{0}}{\partial \rho_{1}} & \frac{\partial y_{0}}{\partial "
                 r"\rho_{2}} & \bar{v}_{y}(x_{0}(\boldsymbol{\rho}), \rho_{1}) \\ 1 & 0 & 1 \end{vmatrix} = "
                 r"\left[\bar{\boldsymbol{v}}_t \big(\boldsymbol{x}_0(\boldsymbol{\rho}), \rho_1\big) - "
                 r"\bar{\boldsymbol{v}}_{\mathscr{L}}\big(\boldsymbol{x}_0(\boldsymbol{\rho})\big) \right] "
                 r"\cdot \boldsymbol{\nu}_{\mathscr{L}}\big(\boldsymbol{x}_0(\boldsymbol{\rho})\big), \quad "
                 r"\boldsymbol{\nu}_{\mathscr{L}} \triangleq \begin{bmatrix} -\frac{\partial y_{0}}{\partial "
                 r"\rho_{2}} & \frac{\partial x_{0}}{\partial \rho_{2}} \end{bmatrix}^{\mathrm{T}}, \quad "
                 r"\bar{\boldsymbol{v}}_{\mathscr{L}} \triangleq \begin{bmatrix} \frac{\partial x_{0}}{"
                 r"\partial \rho_{1}} & \frac{\partial y_{0}}{\partial \rho_{1}} \end{bmatrix}^{\mathrm{T}}")


@claim("noncharacteristic.jacobian_bc", equations=["70", "71", "72a", "73", "74", "19", "17a", "17b"],
       section="B.1", title="The Jacobian determinant of the BC is the bristle flux through the leading edge",
       statement="For a data curve x_0(rho), s_0 = rho_1 given by arbitrary functions and an arbitrary "
                 "velocity field v_t(x, s), any C^2 solution of (16a)-(16b) has det J(rho, 0) = (70) = "
                 "[v_t(x_0, rho_1) - v_L] . nu_L (71) with nu_L and v_L of (72a); with the unit normal (73) "
                 "it is +-[(v_t - v_L) . hat nu_L] ||nu_L|| (74). Only the normal velocity of the edge "
                 "enters. For the field (2a) with phi_gamma(s) varying with the travelled distance, the "
                 "integral solution (17b) gives (70) as printed.",
       paper_tex=_PAPER_TEX_BC)
def _jacobian_bc():
    x0 = sp.Matrix([X0f, Y0f])
    xs, ss = taylor_characteristic(x0, r1, general_velocity)
    J0d = J0(x0, r1, general_velocity)
    det = J0d.det()
    # (17b) with a camber spin varying with s: the integral solution, data on the edge
    x17, _, _ = E.integral_solution()
    x17 = x17.subs({E.x0v[0]: X0f, E.x0v[1]: Y0f}).subs(E.s0, r1)
    J0_17 = jacobian(x17, vs + r1).subs(vs, 0).doit()
    pgf = E.phig_f
    printed = paper_J0_bc(sp.Matrix([-1 + pgf(r1) * Y0f, -pgf(r1) * X0f]))  # v_x(y_0, rho_1), v_y(x_0, rho_1)
    nu = nu_L()
    norm = sp.sqrt(nu[0] ** 2 + nu[1] ** 2)
    v = general_velocity(X0f, Y0f, r1)
    lam = sp.Function("lambda", real=True)(r1, r2)
    shifted = det.subs({X0f.diff(r1): X0f.diff(r1) + lam * X0f.diff(r2),
                        Y0f.diff(r1): Y0f.diff(r1) + lam * Y0f.diff(r2)}, simultaneous=True)
    return ClaimBody(
        paper=sp.Eq(sp.Symbol(r"\det J_0"), flux_paper()), derived=det,
        tie=lambda P: [ExactEqual("det J(rho, 0) equals the flux (71) with nu_L, v_L of (72a)", det, P.rhs)],
        steps=[("Characteristic through the data by Taylor's theorem (R arbitrary)", xs),
               ("J(rho, 0) of (19)", J0d),
               ("J(rho, 0) from the integral solution (17b), field (2a) with phi_gamma(s)", J0_17)],
        notes="(70) prints the third column as v_x(y_0(rho), rho_1), v_y(x_0(rho), rho_1): the arguments of "
              "the field (2a), whose x-component depends on y only and y-component on x only. For a "
              "general field the column is v_t(x_0(rho), rho_1), as derived here.",
        checks=[
            ExactZero("the Taylor form meets the data and solves (16b) at varsigma = 0",
                      lambda: sp.Matrix.vstack(xs.subs(vs, 0) - x0,
                                               (xs.diff(vs) - general_velocity(xs[0], xs[1], ss)).subs(vs, 0))),
            ExactEqual("derived J(rho, 0) equals the matrix of (70), third column v_t(x_0(rho), rho_1)",
                       J0d, paper_J0_bc()),
            ExactEqual("field (2a), phi_gamma(s): J(rho, 0) from (17b) equals (70) as printed", J0_17, printed),
            ExactZero("(73)-(74): det J_0 = [(v_t - v_L) . hat nu_L] ||nu_L||",
                      lambda: det - (((v - v_L()).T * nu)[0] / norm) * norm),
            ExactEqual("only the normal velocity of the edge enters: v_L + lambda d x_0/d rho_2 gives the "
                       "same det J_0", shifted, det),
            ExactZero("det J_0 != infinity: ||v_t - v_L||^2 ||nu_L||^2 - det J_0^2 = (cross product)^2 >= 0 "
                      "(Lagrange's identity), so |det J_0| <= ||v_t - v_L|| ||nu_L||",
                      lambda: sp.expand(((v - v_L()).T * (v - v_L()))[0] * (nu.T * nu)[0] - det ** 2
                                        - ((v - v_L())[0] * nu[1] - (v - v_L())[1] * nu[0]) ** 2)),
        ])


@claim("noncharacteristic.jacobian_ic", equations=["75", "11", "19", "17b", "34"], section="B.1",
       title="The Jacobian determinant of the IC is 1, and stays 1",
       statement="For the IC (11), s_0 = 0, x_0 = rho_1, y_0 = rho_2, any C^2 solution of (16a)-(16b) for an "
                 "arbitrary velocity field has det J(rho, 0) = 1 (75). For the field (2a) with phi_gamma(s), "
                 "(17b) gives det J(rho, varsigma) = 1 for every varsigma: the map from the initial positions "
                 "to the positions at s preserves area, and so does its inverse x_0(x, s) of (34).",
       paper_tex=r"\det \mathbf{J}_{0}(\boldsymbol{\rho}) = \begin{vmatrix} 1 & 0 & \bar{v}_x(y_0(\rho_2)) \\ "
                 r"0 & 1 & \bar{v}_y(x_0(\rho_1)) \\ 0 & 0 & 1 \end{vmatrix} = 1 \neq 0, \infty")
def _jacobian_ic():
    rho = sp.Matrix([r1, r2])
    J0d = J0(rho, sp.Integer(0), general_velocity)
    x17, _, _ = E.integral_solution()
    x17 = x17.subs({E.x0v[0]: r1, E.x0v[1]: r2}).subs(E.s0, 0)
    J17 = jacobian(x17, vs)
    x0_34 = E.x0_transient()
    return ClaimBody(
        paper=paper_J0_ic(), derived=J0d,
        tie=lambda P: [ExactEqual("derived J(rho, 0) equals the matrix of (75)", J0d, P)],
        steps=[("J(rho, 0) for the IC", J0d), ("J(rho, varsigma) from (17b), field (2a) with phi_gamma(s)", J17)],
        checks=[
            ExactEqual("det J(rho, 0) = 1 (75)", J0d.det(), 1),
            ExactZero("field (2a), phi_gamma(s): det J(rho, varsigma) = 1 from (17b) for every varsigma",
                      lambda: sp.trigsimp(J17.det().doit()) - 1),
            ExactZero("the inverse map x_0(x, s) of (34) has Jacobian determinant 1",
                      lambda: sp.trigsimp(x0_34.jacobian([x, y]).det()) - 1),
        ])


# --------------------------------------------------------------------------
# the boundaries of the patches
# --------------------------------------------------------------------------
def rectangle_sides():
    """The sides of the rectangle (55), each parametrised counter-clockwise with unit speed by
    rho_2: name -> (x_B(rho_2), outward normal, the point (x, y) written with rho_2, rho_2 of (x, y))."""
    return {
        "x = a": (sp.Matrix([a, r2]), sp.Matrix([1, 0]), {y: r2}, y),
        "y = b": (sp.Matrix([-r2, b]), sp.Matrix([0, 1]), {x: -r2}, -x),
        "x = -a": (sp.Matrix([-a, -r2]), sp.Matrix([-1, 0]), {y: -r2}, -y),
        "y = -b": (sp.Matrix([r2, -b]), sp.Matrix([0, -1]), {x: r2}, x),
    }


def rectangle_det(velocity=exact_velocity):
    """det J_0 on each side of the rectangle, as a function of the point (x, y) of the side."""
    out = {}
    for name, (xB, _, _, back) in rectangle_sides().items():
        out[name] = sp.expand(det_J0_boundary(xB, velocity).subs(r2, back))
    return out


def ellipse_boundary():
    """The ellipse (65), counter-clockwise: x_B(theta) = (a cos theta, b sin theta)."""
    return sp.Matrix([a * sp.cos(r2), b * sp.sin(r2)])


def ellipse_det(velocity=exact_velocity):
    """det J_0 on the ellipse in theta (rho_2 = theta)."""
    return sp.factor(sp.expand(det_J0_boundary(ellipse_boundary(), velocity))).subs(r2, theta)


def _flux(velocity, normal, point):
    v = velocity(point[0], point[1], r1)
    return (v.T * normal)[0]


# --- independent computation: finite differences of the integrated characteristic map ----------
_FD_EXTRA = 15  # digits beyond the check's precision
_v_mp = sp.lambdify((x, y, pg), list(M.velocity_field(X, pg)), "mpmath")  # the field (2a) only


def fd_det_J(boundary, rho, phi_gamma, sig):
    """det d(x, y)/d(rho_2, varsigma) at (rho_2, varsigma) = (rho, sig) by central differences of the
    map obtained by integrating (16b), d x/d varsigma = v_t(x), with mpmath's Taylor-series ODE
    solver from the boundary points ``boundary(rho +- h)``; it uses neither (20b) nor the
    closed-form determinant.  (With s_0 = rho_1 and x_0 = x_B(rho_2) this is det J of (19).)"""
    with mpmath.workdps(mpmath.mp.dps + _FD_EXTRA):
        h = mpmath.mpf(10) ** (-(mpmath.mp.dps - _FD_EXTRA) // 2 - 2)
        phi_gamma = mpmath.mpf(phi_gamma)

        def flow(r):
            return mpmath.odefun(lambda t, z: _v_mp(z[0], z[1], phi_gamma), 0, list(boundary(r)))

        fp, fm, f0 = flow(rho + h), flow(rho - h), flow(rho)
        dr = [(p - m) / (2 * h) for p, m in zip(fp(sig), fm(sig))]
        ds = [(p - m) / (2 * h) for p, m in zip(f0(sig + h), f0(sig - h))]
        return dr[0] * ds[1] - dr[1] * ds[0]


def _rect_boundary_mp(name, A_, B_):
    return {"x = a": lambda r: (A_, r), "y = b": lambda r: (-r, B_),
            "x = -a": lambda r: (-A_, -r), "y = -b": lambda r: (r, -B_)}[name]


@claim("noncharacteristic.edges", equations=["9a", "9b", "9c", "74"], section="B.1",
       title="The sign of det J_0 classifies the boundary (Definition 2.1)",
       statement="For a fixed or moving boundary parametrised counter-clockwise by rho_2 (x_0 = x_B(rho_2, "
                 "rho_1), s_0 = rho_1), the outward unit normal is the tangent turned clockwise, so det J_0 = "
                 "-||d x_0/d rho_2|| [v_t - v_dP] . hat nu_dP: det J_0 > 0 exactly on the leading edge (9a), "
                 "= 0 exactly on the neutral edge (9b), < 0 exactly on the trailing edge (9c). In particular "
                 "det J_0 != 0 on the leading edge (74).",
       paper_tex=r"\mathscr{L} \triangleq \left\{ \boldsymbol{x} \in \partial \mathscr{P} \mid \left["
                 r"\bar{\boldsymbol{v}}_{\boldsymbol{t}} - \bar{\boldsymbol{v}}_{\partial \mathscr{P}} \right] "
                 r"\cdot \hat{\boldsymbol{\nu}}_{\partial \mathscr{P}} < 0 \right\}, \ \mathscr{N} \triangleq "
                 r"\{ \ldots = 0 \}, \ \mathscr{T} \triangleq \{ \ldots > 0 \}")
def _edges():
    det = J0(sp.Matrix([X0f, Y0f]), r1, general_velocity).det()
    t = sp.Matrix([X0f.diff(r2), Y0f.diff(r2)])
    norm = sp.sqrt(t[0] ** 2 + t[1] ** 2)
    n_out = sp.Matrix([t[1], -t[0]]) / norm
    rel_flux = ((general_velocity(X0f, Y0f, r1) - v_L()).T * n_out)[0]
    nn, F = sp.Symbol("n", positive=True), sp.Symbol("F", positive=True)
    # on a circle, counter-clockwise: the clockwise-turned tangent is the outward normal x/|x|
    R = sp.Symbol("R", positive=True)
    circ = sp.Matrix([R * sp.cos(r2), R * sp.sin(r2)])
    tc = circ.diff(r2)
    def tie(P):
        """On the printed leading edge, {flux < 0} (a point of it: flux = -F, F > 0), det J_0 > 0."""
        if P.lhs != rel_flux or P.rhs != 0:
            raise ValueError(f"not a condition on the relative flux: {sp.sstr(P)}")
        on_edge = -F if isinstance(P, (sp.StrictLessThan, sp.LessThan)) else F
        return [ExactZero("det J_0 = -||d x_0/d rho_2|| [v_t - v_dP] . hat nu_dP",
                          lambda: sp.simplify(det + norm * rel_flux)),
                ExactSign(f"leading edge (9a) as printed, {sp.sstr(P.func(sp.Symbol('flux'), 0))}: det J_0 > 0",
                          (-nn * rel_flux).subs(rel_flux, on_edge), "positive")]

    return ClaimBody(
        paper=sp.Lt(rel_flux, 0), derived=sp.Eq(sp.Symbol(r"\det J_0"), -norm * rel_flux), tie=tie,
        steps=[("outward unit normal of a counter-clockwise parametrisation", n_out)],
        checks=[
            ExactZero("the clockwise-turned tangent is the outward normal (circle, counter-clockwise)",
                      lambda: (sp.Matrix([tc[1], -tc[0]]) - circ).applyfunc(sp.simplify)),
            ExactSign("leading edge (9a), flux = -F < 0: det J_0 = n F > 0", -nn * (-F), "positive"),
            ExactSign("neutral edge (9b), flux = 0: det J_0 = 0", -nn * 0, "zero"),
            ExactSign("trailing edge (9c), flux = F > 0: det J_0 = -n F < 0", -nn * F, "negative"),
        ])


def _fd_compare(name, closed, boundary_of, ranges, constraint=None, n=3, seed=20260101):
    """NumericCompare of a closed-form det J_0(rho_2) with :func:`fd_det_J` at varsigma = a/3."""
    def reference(p):
        return [fd_det_J(boundary_of(p), p[r2], p.get(pg, 0), p[a] * mpmath.mpf(1) / 3)]

    return NumericCompare(name, closed, reference, Domain(ranges, constraint), n=n, dps=30,
                          tol=sp.Float("1e-18"), rel=False, seed=seed)


@claim("noncharacteristic.exact_rectangle", equations=["56a", "56b", "56c", "9a", "9b", "9c", "55", "70",
                                                       "71", "74", "54a", "54b"], section="B.1",
       title="det J_0 along the boundary of the rectangle, exact theory",
       statement="With the field (2a) and unit-speed counter-clockwise sides, det J_0 = 1 - phi_gamma y on "
                 "x = a, phi_gamma x on y = b, -1 + phi_gamma y on x = -a and -phi_gamma x on y = -b: the "
                 "flux (9). Under (54) (b |phi_gamma| < 1) it is positive exactly on the leading edges (56a)-"
                 "(56c), vanishes on the sides only at the neutral points (0, +-b), where the lateral sides "
                 "change from leading to trailing, and det J_0 = 1 - phi_gamma y >= 1 - b|phi_gamma| > 0 on "
                 "x = a. For b |phi_gamma| > 1 the front side x = a changes classification at the neutral "
                 "point (a, 1/phi_gamma) (its part y sgn phi_gamma > 1/|phi_gamma| is trailing) and the rear "
                 "side gains a leading part.",
       paper_tex=r"x = x_{\mathscr{L}_1}(y) = a, \ y \in (-b, b); \quad y = y_{\mathscr{L}_2}(x) = b "
                 r"\operatorname{sgn} \varphi_{\gamma}, \ x \in (0, a); \quad y = y_{\mathscr{L}_3}(x) = -b"
                 r"\operatorname{sgn} \varphi_{\gamma}, \ x \in (-a, 0)")
def _exact_rectangle():
    dets = rectangle_det()
    sides = rectangle_sides()
    checks, steps = [], []
    for name, (xB, n_out, pt, _) in sides.items():
        steps.append((f"det J_0 on {name}", dets[name]))
        pnt = sp.Matrix([a if name == "x = a" else -a if name == "x = -a" else x,
                         b if name == "y = b" else -b if name == "y = -b" else y])
        checks.append(ExactEqual(f"on {name}: det J_0 = -v_t . nu_out, the flux of (9) with v_dP = 0",
                                 dets[name], -_flux(exact_velocity, n_out, pnt)))
    for sgn in SIGNS:
        lab = "phi_gamma > 0" if sgn > 0 else "phi_gamma < 0"
        near, far = ("y = b", "y = -b") if sgn > 0 else ("y = -b", "y = b")
        checks += [
            ExactSign(f"{lab}, (54): det J_0 > 0 on x = a (56a)", on_side(dets["x = a"], sgn), "positive"),
            ExactSign(f"{lab}, (54): det J_0 < 0 on x = -a (trailing)", on_side(dets["x = -a"], sgn), "negative"),
            ExactSign(f"{lab}: det J_0 > 0 on y = b sgn phi_gamma for 0 < x < a (56b)",
                      dets[near].subs(pg, sgn * g).subs(x, xp), "positive"),
            ExactSign(f"{lab}: det J_0 < 0 on y = b sgn phi_gamma for -a < x < 0 (trailing)",
                      dets[near].subs(pg, sgn * g).subs(x, -xp), "negative"),
            ExactSign(f"{lab}: det J_0 > 0 on y = -b sgn phi_gamma for -a < x < 0 (56c)",
                      dets[far].subs(pg, sgn * g).subs(x, -xp), "positive"),
            ExactSign(f"{lab}: det J_0 < 0 on y = -b sgn phi_gamma for 0 < x < a (trailing)",
                      dets[far].subs(pg, sgn * g).subs(x, xp), "negative"),
            ExactSign(f"{lab}, (54) on the patch: det J_0 - (1 - b|phi_gamma|) >= 0 on x = a, |y| <= b",
                      lambda sgn=sgn: sp.expand((dets["x = a"] - (1 - b * g)).subs(pg, sgn * g).subs(
                          y, sgn * (b - sp.Symbol("e_b", nonnegative=True)))), "nonnegative"),
        ]
    for name in ("y = b", "y = -b"):
        checks.append(ExactEqual(f"det J_0 = 0 on {name} only at x = 0: the neutral point",
                                 lambda name=name: sp.Matrix(sp.solve(dets[name], x)), sp.Matrix([0])))
    for name in ("x = a", "x = -a"):
        checks.append(ExactEqual(f"det J_0 = 0 on {name} only at y = 1/phi_gamma",
                                 lambda name=name: sp.Matrix(sp.solve(dets[name], y)), sp.Matrix([1 / pg])))
    checks.append(ExactSign("under (54) y = 1/phi_gamma is off the sides x = +-a: 1/|phi_gamma| - b > 0",
                            (1 / g - b).subs(g, 1 / (b + hb)), "positive"))
    # large spin: b |phi_gamma| > 1
    big = {a: sp.Rational(3, 40), b: sp.Rational(1, 20), pg: 30, y: sp.Rational(1, 25)}
    checks += [
        ExactSign("b|phi_gamma| > 1: the neutral point (a, 1/phi_gamma) lies on the side, b - 1/|phi_gamma| > 0",
                  (b - 1 / g).subs(g, (1 + sp.Symbol("k", positive=True)) / b), "positive"),
        Counterexample("x = a is leading on the whole side (det J_0 >= 0) when b|phi_gamma| > 1",
                       -dets["x = a"], big, [("b|phi_gamma| > 1", sp.Gt(b * sp.Abs(pg), 1)),
                                             ("the point is on the side: |y| <= b", sp.Le(sp.Abs(y), b))],
                       inequality=True,
                       note="b phi_gamma = 3/2: a hypothesis, (54), that cannot be dropped"),
        Counterexample("x = -a is trailing on the whole side (det J_0 <= 0) when b|phi_gamma| > 1",
                       dets["x = -a"], big, [("b|phi_gamma| > 1", sp.Gt(b * sp.Abs(pg), 1)),
                                             ("the point is on the side: |y| <= b", sp.Le(sp.Abs(y), b))],
                       inequality=True),
    ]
    # independent: finite differences of the integrated map, both signs, small and large spins
    for name, (_, _, _, _) in sides.items():
        closed = dets[name].subs(sides[name][2])
        checks.append(_fd_compare(
            f"on {name}: det J_0 vs finite differences of the integrated characteristic map (varsigma = a/3)",
            closed, lambda p, name=name: _rect_boundary_mp(name, p[a], p[b]),
            {r2: (-0.05, 0.05), a: (0.06, 0.1), b: (0.05, 0.08), pg: (-30.0, 30.0)},
            n=3, seed=20260101 + len(checks)))
    sg = sp.sign(pg)
    paper = [sp.Eq(x, a), sp.Eq(y, b * sg), sp.Eq(y, -b * sg)]  # (56a)-(56c)

    def tie(P):
        """Each printed leading edge (56a)-(56c) is a side of the rectangle (55), and det J_0 > 0 on it
        (the side parametrised counter-clockwise with unit speed), for both signs of phi_gamma: on
        x = c for |y| <= b under (54), on y = c for the half 0 < x sgn(c) sgn(phi_gamma) < a."""
        out = []
        for lab, edge in zip(("56a", "56b", "56c"), P):
            if not isinstance(edge, sp.Equality) or edge.lhs not in (x, y):
                raise ValueError(f"({lab}) as printed is not a side x = c or y = c: {sp.sstr(edge)}")
            half = a if edge.lhs == x else b
            for sgn in SIGNS:
                lab2 = f"({lab}) as printed, phi_gamma {'>' if sgn > 0 else '<'} 0"
                c = edge.rhs.subs(sg, sgn)
                out.append(ExactZero(f"{lab2}: {sp.sstr(edge.lhs)} = {sp.sstr(c)} is a side of the rectangle (55)",
                                     c ** 2 - half ** 2))
                pos = 1 if c.subs({a: 1, b: 1}) > 0 else -1
                if edge.lhs == x:
                    det_ = det_J0_boundary(sp.Matrix([c, pos * r2]), exact_velocity).subs(r2, pos * y)
                    e = on_side(det_, sgn)
                else:
                    det_ = det_J0_boundary(sp.Matrix([-pos * r2, c]), exact_velocity).subs(r2, -pos * x)
                    e = det_.subs(pg, sgn * g).subs(x, pos * sgn * xp)
                out.append(ExactSign(f"{lab2}: det J_0 > 0 on it (leading)", e, "positive"))
        return out

    return ClaimBody(paper=paper, derived=sp.Matrix([dets[k] for k in sides]), steps=steps, checks=checks,
                     tie=tie,
                     notes="The corners have no normal; there (9) does not apply (footnote 9). "
                           "The numeric comparison samples b |phi_gamma| up to 2.4 and both signs.")


def _ellipse_front_bracket():
    return b + pg * (a ** 2 - b ** 2) * sp.Symbol("t", real=True)


@claim("noncharacteristic.exact_ellipse", equations=["66a", "66b", "9a", "9b", "9c", "65", "70", "71", "74"],
       section="B.1", title="det J_0 along the boundary of the ellipse, exact theory",
       statement="With the field (2a) and x_0 = (a cos theta, b sin theta), det J_0 = cos theta (b + "
                 "phi_gamma (a^2 - b^2) sin theta) = -(ab/2) v_t . grad(x^2/a^2 + y^2/b^2). If "
                 "a^2 <= b(b + 1/|phi_gamma|) and b|phi_gamma| < 1 the bracket is positive on the boundary "
                 "but at the equality point, so det J_0 > 0 on the front half (66a), < 0 on the rear half "
                 "(66b) and = 0 exactly at the neutral points (0, +-b). Otherwise the bracket vanishes at "
                 "sin theta = -b/(phi_gamma (a^2 - b^2)), four more neutral points, between which part of "
                 "the front half is trailing and part of the rear half leading.",
       paper_tex=r"x = x_{\mathscr{L}}(y) = a\sqrt{1 - \frac{y^2}{b^2}}, \ y \in (-b, b); \quad "
                 r"x = x_{\mathscr{T}}(y) = -a\sqrt{1 - \frac{y^2}{b^2}}, \ y \in (-b, b)")
def _exact_ellipse():
    det = ellipse_det()
    tt = sp.Symbol("t", real=True)
    br = _ellipse_front_bracket()
    bplus, bminus = br.subs(tt, 1), br.subs(tt, -1)
    h = sp.Symbol("h", nonnegative=True)
    k_ = sp.Symbol("k", positive=True)
    gb = {g: 1 / (b * (1 + k_))}  # b g < 1
    checks = [
        ExactEqual("det J_0 = cos theta (b + phi_gamma (a^2 - b^2) sin theta)", det,
                   sp.cos(theta) * br.subs(tt, sp.sin(theta))),
        ExactZero("det J_0 = -(ab/2) v_t . grad(x^2/a^2 + y^2/b^2) on the boundary (flux of (9))",
                  lambda: sp.expand(det + a * b / 2 * ellipse_flux().subs(
                      {x: a * sp.cos(theta), y: b * sp.sin(theta)}, simultaneous=True))),
        ExactZero("the bracket is the convex combination ((1 + t)/2) B(1) + ((1 - t)/2) B(-1), |t| <= 1",
                  sp.expand(br - ((1 + tt) / 2 * bplus + (1 - tt) / 2 * bminus))),
    ]
    for sgn in SIGNS:
        lab = "phi_gamma > 0" if sgn > 0 else "phi_gamma < 0"
        # a <= b: a = b/sqrt(1 + h); a > b within the condition: a^2 = b(b + 1/g)/(1 + h) (may also be < b)
        for Bv, nm in ((bplus, "B(1)"), (bminus, "B(-1)")):
            checks.append(ExactSign(f"{lab}, a <= b, b|phi_gamma| < 1: {nm} > 0",
                                    lambda Bv=Bv, sgn=sgn: sp.expand(Bv.subs(pg, sgn * g).subs(
                                        a, b / sp.sqrt(1 + h)).subs(gb)), "positive"))
            checks.append(ExactSign(f"{lab}, b <= a, a^2 - b^2 = b/(|phi_gamma| (1 + h)) (the condition): "
                                    f"{nm} {'>=' if (sgn > 0) == (nm == 'B(-1)') else '>'} 0",
                                    lambda Bv=Bv, sgn=sgn: sp.expand(Bv.subs(pg, sgn * g).subs(
                                        a, sp.sqrt(b ** 2 + b / (g * (1 + h))))),
                                    "nonnegative" if (sgn > 0) == (nm == "B(-1)") else "positive"))
    checks += [
        ExactEqual("det J_0 = 0 where cos theta = 0: the neutral points (0, +-b)",
                   lambda: sp.Matrix(sorted(sp.solve(sp.cos(theta), theta), key=sp.default_sort_key)),
                   sp.Matrix([sp.pi / 2, 3 * sp.pi / 2])),
        ExactEqual("the other zeros: sin theta = -b/(phi_gamma (a^2 - b^2))",
                   lambda: sp.Matrix(sp.solve(br, tt)), sp.Matrix([-b / (pg * (a ** 2 - b ** 2))])),
        ExactEqual("phi_gamma > 0, a > b: 1 - |sin theta*| = g (a^2 - b(b + 1/g))/(g (a^2 - b^2)): on the "
                   "boundary iff the condition fails",
                   lambda: sp.together(1 - b / (g * (a ** 2 - b ** 2))),
                   g * (a ** 2 - b * (b + 1 / g)) / (g * (a ** 2 - b ** 2))),
    ]
    pt = {a: sp.Rational(3, 20), b: sp.Rational(1, 20), pg: 10, theta: sp.atan2(-4, 3)}
    checks.append(Counterexample("the front half is leading (det J_0 >= 0) when a^2 > b(b + 1/phi_gamma)",
                                 -det, pt, [("a^2 > b(b + 1/|phi_gamma|)", sp.Gt(a ** 2, b * (b + 1 / sp.Abs(pg)))),
                                            ("b|phi_gamma| < 1", sp.Lt(b * sp.Abs(pg), 1)),
                                            ("the point is on the front half: cos theta >= 0",
                                             sp.Ge(sp.cos(theta), 0))],
                                 inequality=True,
                                 note="a = 3/20, b = 1/20, phi_gamma = 10 at (9/100, -1/25): trailing"))
    checks.append(_fd_compare(
        "det J_0(theta) vs finite differences of the integrated characteristic map (varsigma = a/3)",
        det.subs(theta, r2), lambda p: (lambda r, A_=p[a], B_=p[b]: (A_ * mpmath.cos(r), B_ * mpmath.sin(r))),
        {r2: (-3.14, 3.14), a: (0.05, 0.12), b: (0.04, 0.08), pg: (-20.0, 20.0)}, n=6, seed=20260111))
    paper = [sp.Eq(x, a * sp.sqrt(1 - y ** 2 / b ** 2)), sp.Eq(x, -a * sp.sqrt(1 - y ** 2 / b ** 2))]

    def tie(P):
        """(66a), (66b) as printed are halves of the ellipse (65), and x has there the sign of
        cos theta that makes det J_0 = cos theta (bracket) positive on (66a) (leading) and negative on
        (66b) (trailing), the bracket being positive under the condition (checks below)."""
        hh = sp.Symbol("h", positive=True)  # y = b/sqrt(1 + h): |y| < b
        out = []
        for lab, edge, sign in (("66a", P[0], "positive"), ("66b", P[1], "negative")):
            if not isinstance(edge, sp.Equality) or edge.lhs != x:
                raise ValueError(f"({lab}) as printed is not an edge x = x(y): {sp.sstr(edge)}")
            out.append(ExactZero(f"({lab}) as printed lies on the ellipse (65)",
                                 lambda edge=edge: sp.expand(edge.rhs ** 2 / a ** 2 + y ** 2 / b ** 2 - 1)))
            out.append(ExactSign(f"({lab}) as printed: cos theta = x/a is {sign} on it, so det J_0 is {sign}",
                                 lambda edge=edge: edge.rhs.subs(y, b / sp.sqrt(1 + hh)) / a, sign))
        return out

    return ClaimBody(paper=paper, derived=det, checks=checks, tie=tie,
                     steps=[("det J_0(theta)", det), ("bracket in t = sin theta", br)])


@claim("noncharacteristic.classic", equations=["37", "9a", "9b", "9c", "40", "70", "71", "55", "65"],
       section="B.1", title="det J_0 for the classic velocity field -e_x",
       statement="With v_t = -e_x (Sect. 4.1) and a leading edge x = x_L(y) parametrised by rho_2 = y, "
                 "det J_0 = 1 for every x_L: the characteristic coordinates (rho_2, varsigma) are the local "
                 "coordinates (eta, xi) of (37) and dx dy = d xi d eta. On the rectangle det J_0 = 1 on "
                 "x = a (leading), 0 on the whole lateral sides (neutral: the characteristics run along "
                 "them) and -1 on x = -a (trailing); on the ellipse det J_0 = b cos theta. The patch area "
                 "is recovered as the integral of det J_0 times the residence time over the leading edge.",
       paper_tex=r"\boldsymbol{\xi} = \begin{bmatrix} \xi \\ \eta \\ \zeta \end{bmatrix} \triangleq "
                 r"\begin{bmatrix} x_{\mathscr{L}}(y) - x \\ y \\ z \end{bmatrix}")
def _classic():
    xL = S.x_L
    xB = sp.Matrix([xL(r2), r2])
    det = det_J0_boundary(xB, classic_velocity)
    rect = rectangle_det(classic_velocity)
    ell = ellipse_det(classic_velocity)
    # the characteristic from (x_L(rho_2), rho_2): x = x_L(rho_2) - varsigma, y = rho_2
    xs = xB + vs * M.classic_velocity_field()
    T_ell = 2 * a * sp.sqrt(1 - r2 ** 2 / b ** 2)  # from x_L to x_T = -x_L (66)
    return ClaimBody(
        paper=sp.Matrix([xL(y) - x, y]), derived=det,
        tie=lambda P: [ExactZero("along the characteristic, (xi, eta) of (37) as printed = (varsigma, rho_2)",
                                 lambda: P.subs({x: xs[0], y: xs[1]}, simultaneous=True) - sp.Matrix([vs, r2]))],
        steps=[("det J_0 on x = x_L(y)", det), ("det J_0 on the sides x = a, y = b, x = -a, y = -b",
                                                 sp.Matrix([rect[k] for k in rect])),
               ("det J_0 on the ellipse", ell)],
        checks=[
            ExactEqual("det J_0 = 1 on any leading edge x = x_L(y)", det, 1),
            ExactEqual("rectangle: det J_0 = 1, 0, -1, 0 on x = a, y = b, x = -a, y = -b",
                       sp.Matrix([rect[k] for k in rect]), sp.Matrix([1, 0, -1, 0])),
            ExactEqual("ellipse: det J_0 = b cos theta", ell, b * sp.cos(theta)),
            ExactEqual("det d(x, y)/d(rho_2, varsigma) = 1 along the characteristic",
                       sp.Matrix([[xs[0].diff(r2), xs[0].diff(vs)], [xs[1].diff(r2), xs[1].diff(vs)]]).det(), 1),
            ExactEqual("rectangle: int over x = a of det J_0 times the residence time 2a = 4ab",
                       lambda: sp.integrate(1 * 2 * a, (r2, -b, b)), 4 * a * b),
            ExactEqual("ellipse: int over (66a) of det J_0 times the residence time 2 x_L(y) = pi a b",
                       lambda: sp.integrate(T_ell, (r2, -b, b)), sp.pi * a * b),
        ])


# --------------------------------------------------------------------------
# area element of the characteristic coordinates
# --------------------------------------------------------------------------
def liouville_residual():
    """d/d varsigma det J - (div v_t) det J for an arbitrary C^2 solution of (16a)-(16b) with
    arbitrary data s_0(rho) and an arbitrary field: the derivatives of the trajectory in varsigma are
    replaced by the ODE (16b) (mixed partial derivatives commute)."""
    Xf = [sp.Function(n, real=True)(r1, r2, vs) for n in ("X", "Y")]
    Sf = vs + sp.Function("s_0", real=True)(r1, r2)
    V = general_velocity(Xf[0], Xf[1], Sf)
    J = jacobian(Xf, Sf)
    dd = sp.diff(J.det(), vs)
    rules = {}
    for i in range(2):
        for r in (r1, r2):
            rules[sp.Derivative(Xf[i], r, vs)] = sp.diff(V[i], r)
        rules[sp.Derivative(Xf[i], (vs, 2))] = sp.diff(V[i], vs)
    first = {sp.Derivative(Xf[0], vs): V[0], sp.Derivative(Xf[1], vs): V[1]}
    dd = dd.subs(rules).subs(first)
    div = (sp.diff(Vx(x, y, s), x) + sp.diff(Vy(x, y, s), y)).subs({x: Xf[0], y: Xf[1], s: Sf},
                                                                    simultaneous=True)
    return (dd - div * J.subs(first).det()).doit()


def fixed_s_residual():
    """det d(x, y)/d(rho_2, varsigma) of x(s - varsigma, rho_2, varsigma) at fixed s minus det J of
    (19) with s_0 = rho_1, for an arbitrary map x(rho_1, rho_2, varsigma)."""
    Xf = [sp.Function(n, real=True)(r1, r2, vs) for n in ("X", "Y")]
    J = jacobian(Xf, vs + r1)
    rr = sp.Symbol("r", real=True)
    Xs = [F.subs({r1: s - rr, vs: rr}, simultaneous=True) for F in Xf]
    M2 = sp.Matrix([[F.diff(r2), F.diff(rr)] for F in Xs])
    return (M2.det() - J.det().subs({r1: s - rr, vs: rr}, simultaneous=True)).doit()


def _rect_radii(A_, B_, G_):
    sg = 1 if G_ > 0 else -1
    R1, R3 = B_ * sg - 1 / G_, B_ * sg + 1 / G_
    return [R1 ** 2, R1 ** 2 + A_ ** 2, R3 ** 2, R3 ** 2 + A_ ** 2]


def _area_domain(patch):
    def ok(p):
        G_ = p[pg]
        if not inside(patch, p[x], p[y], p[a], p[b], shrink=0.97, strict=True) or p[b] * abs(G_) >= 0.9:
            return False
        if patch == "ellipse":
            return abs(G_) * (p[a] ** 2 - p[b] ** 2) <= p[b]
        Gam = p[x] ** 2 + (p[y] - 1 / G_) ** 2
        return min(abs(Gam - R) for R in _rect_radii(p[a], p[b], G_)) > 1e-3 / G_ ** 2 * abs(G_) * p[b]

    return Domain({x: (-0.1, 0.1), y: (-0.07, 0.07), a: (0.05, 0.1), b: (0.04, 0.07), pg: (1.0, 12.0)}, ok)


@cache
def _det_evaluators():
    dets = rectangle_det()
    sides = rectangle_sides()
    out = {}
    for name in dets:
        out[name.replace(" ", "")] = (sp.lambdify((x, y, a, b, pg), dets[name], "mpmath"),
                                      sp.lambdify((x, y), sides[name][3], "mpmath"))
    out["ellipse"] = (sp.lambdify((theta, a, b, pg), ellipse_det(), "mpmath"), None)
    return out


def mp_area_factor(patch, A_, B_, G_, px, py, h=None, det_J0=None):
    """det d(rho_2, Sigma)/d(x, y) x det J_0(rho_2) at (px, py): the first factor by central
    differences of the entry point and entry distance found by the independent solver
    :class:`~brushsym.solvers.mp_reference.MPReference`; 1 if |det J_0| d rho_2 d varsigma is the
    area element.  ``det_J0(edge, x_0, y_0)`` replaces the closed form of det J_0 (tests)."""
    from brushsym.solvers.mp_reference import MPReference

    ref = MPReference(patch, A_, B_, phi=G_, chi_gamma=1, dps=max(30, mpmath.mp.dps))
    ev = _det_evaluators()
    h = mpmath.mpf(10) ** -12 if h is None else h

    def chart(qx, qy):
        r = ref.solve(qx, qy)
        if patch == "ellipse":
            return mpmath.atan2(r.y0 / B_, r.x0 / A_), r.elapsed, r
        return ev[r.edge][1](r.x0, r.y0), r.elapsed, r

    c = chart(px, py)
    rp, rm = chart(px + h, py), chart(px - h, py)
    up, um = chart(px, py + h), chart(px, py - h)
    edges = {q[2].edge for q in (c, rp, rm, up, um)}
    require(all(q[2].from_leading_edge for q in (c, rp, rm, up, um)) and len(edges) == 1,
            "the difference stencil lies in the steady-state part of one region (57) of the patch, "
            "entered through one leading edge", "57", f"edges crossed: {sorted(map(str, edges))}")
    drx, dsx = (rp[0] - rm[0]) / (2 * h), (rp[1] - rm[1]) / (2 * h)
    dry, dsy = (up[0] - um[0]) / (2 * h), (up[1] - um[1]) / (2 * h)
    r = c[2]
    if det_J0 is not None:
        det0 = det_J0(r.edge, r.x0, r.y0)
    elif patch == "ellipse":
        det0 = ev["ellipse"][0](c[0], A_, B_, G_)
    else:
        det0 = ev[r.edge][0](r.x0, r.y0, A_, B_, G_)
    return (drx * dsy - dry * dsx) * det0


def _x2_along(x0_, y0_, T, G_):
    """int_0^T x(varsigma)^2 d varsigma along (20b) from (x0_, y0_): x = cos(G s) x_0 + sin(G s)(y_0 - 1/G)."""
    W = y0_ - 1 / G_
    s2 = mpmath.sin(2 * G_ * T) / (4 * G_)
    return x0_ ** 2 * (T / 2 + s2) + 2 * x0_ * W * mpmath.sin(G_ * T) ** 2 / (2 * G_) + W ** 2 * (T / 2 - s2)


def _rectangle_exit_time(xe, ye, A_, B_, G_):
    """Residence time of the characteristic entering the rectangle at (xe, ye), phi_gamma = G_ > 0 with
    b G_ < 1: along the circle y = 1/G - sqrt(Gamma - x^2) the bristle moves towards -x and leaves
    through y = -b (x > 0) if the circle dips below the patch before x = 0, else through y = b or
    x = -a, whichever it meets first; the time is the difference of the angles about the centre (26b)."""
    R1s, R3s = (1 / G_ - B_) ** 2, (1 / G_ + B_) ** 2
    Gam = xe ** 2 + (ye - 1 / G_) ** 2
    if xe > 0 and Gam > R3s and xe ** 2 > Gam - R3s:
        xo, yo = mpmath.sqrt(Gam - R3s), -B_
    elif Gam - R1s < A_ ** 2:
        xo, yo = -mpmath.sqrt(Gam - R1s), B_
    else:
        xo, yo = -A_, 1 / G_ - mpmath.sqrt(max(Gam - A_ ** 2, 0))
    return (mpmath.atan(xo / (yo - 1 / G_)) - mpmath.atan(xe / (ye - 1 / G_))) / G_


def characteristic_integrals(patch, A_, B_, G_):
    """Area and second moment int x^2 dA of the patch written in characteristic coordinates,
    sum over the leading edges of int det J_0(rho_2) int_0^T(rho_2) f(x(rho_2, varsigma)) d varsigma
    d rho_2, with the trajectory (20b) and the residence time T, for phi_gamma = G_ > 0 (the case
    phi_gamma < 0 is the mirror image in y).  Ellipse: the exit is the mirror image (-x_0, y_0) of
    the entry point, T = 2 atan2(phi_gamma x_0, 1 - phi_gamma y_0)/phi_gamma (a^2 <= b(b + 1/phi_gamma)).
    Rectangle: the three leading edges (56), T from :func:`_rectangle_exit_time`, split where the
    exit edge changes."""
    out = []
    if patch == "ellipse":
        det0 = _det_evaluators()["ellipse"][0]
        for moment in (False, True):
            def f(th, moment=moment):
                x0_, y0_ = A_ * mpmath.cos(th), B_ * mpmath.sin(th)
                T = 2 * mpmath.atan2(G_ * x0_, 1 - G_ * y0_) / G_
                return det0(th, A_, B_, G_) * (_x2_along(x0_, y0_, T, G_) if moment else T)
            out.append(mpmath.quad(f, [-mpmath.pi / 2, 0, mpmath.pi / 2]))
        return out
    R3s = (1 / G_ + B_) ** 2

    def pieces(lo, hi, brk):
        return [lo] + sorted(p for p in brk if lo < p < hi) + [hi]

    brk1 = [1 / G_ - mpmath.sqrt(R3s - A_ ** 2)] if R3s > A_ ** 2 else []
    brk3 = [-mpmath.sqrt(A_ ** 2 - 4 * B_ / G_)] if A_ ** 2 > 4 * B_ / G_ else []
    for moment in (False, True):
        def f(xe, ye, moment=moment):
            T = _rectangle_exit_time(xe, ye, A_, B_, G_)
            return _x2_along(xe, ye, T, G_) if moment else T
        # det J_0 per unit length: 1 - G y on x = a, G x on y = b, -G x on y = -b
        out.append(mpmath.quad(lambda yy: (1 - G_ * yy) * f(A_, yy), pieces(-B_, B_, brk1))
                   + mpmath.quad(lambda xx: G_ * xx * f(xx, B_), pieces(0, A_, [2 * mpmath.sqrt(B_ / G_)]))
                   + mpmath.quad(lambda xx: -G_ * xx * f(xx, -B_), pieces(-A_, 0, brk3)))
    return out


@claim("noncharacteristic.area_element", equations=["19", "16a", "16b", "17a", "2a", "20b"], section="B.1",
       title="det J is constant along the characteristics: the area element of the characteristic coordinates",
       statement="For any velocity field, d det J(rho, varsigma)/d varsigma = (div v_t) det J (Liouville); "
                 "the field (2a) is solenoidal for every phi_gamma(s), so det J(rho, varsigma) = det J_0(rho) "
                 "along each characteristic (also directly from (20b)). At fixed travelled distance s the "
                 "coordinates (rho_2, varsigma), rho_1 = s - varsigma, have Jacobian det J, hence "
                 "dx dy = |det J_0(rho_2)| d rho_2 d varsigma on the part of the patch reached from the "
                 "leading edge: a force int_P f dA is int_L int_0^T f det J_0 d varsigma d rho_2 with T the "
                 "residence time.")
def _area_element():
    x20 = E.x_char(sp.Matrix([sp.Function("x_0", real=True)(r2), sp.Function("y_0", real=True)(r2)]), vs)
    Jc = jacobian(x20, vs + r1)
    v_t = lambda px, py, ps: exact_velocity(px, py, ps, E.phig_f)  # noqa: E731
    vv = v_t(x, y, s)
    return ClaimBody(
        paper=None, derived=None,
        steps=[("J(rho, varsigma) from (20b), x_0 = x_B(rho_2), s_0 = rho_1", Jc)],
        notes="The numeric area factor samples points of the steady-state part of each patch away from the "
              "circles (60) where the entry edge changes; the area integrals use the ellipse with "
              "a^2 <= b(b + 1/|phi_gamma|), whose characteristics cross it from the front half to the rear "
              "half, and rectangles with and without the overlap a^2 > 4b/phi_gamma of (57b), (57c); "
              "phi_gamma > 0 (phi_gamma < 0 is the mirror image).",
        checks=[
            ExactZero("Liouville: d det J/d varsigma = (div v_t) det J, arbitrary field and data",
                      liouville_residual),
            ExactZero("the field (2a) with phi_gamma(s) is solenoidal", sp.diff(vv[0], x) + sp.diff(vv[1], y)),
            ExactZero("(20b): det J(rho, varsigma) = det J(rho, 0) for every varsigma",
                      lambda: sp.trigsimp(sp.expand(Jc.det() - Jc.subs(vs, 0).det()))),
            ExactZero("at fixed s, det d(x, y)/d(rho_2, varsigma) = det J with rho_1 = s - varsigma",
                      fixed_s_residual),
            *[NumericCompare(f"{patch}: det d(rho_2, Sigma)/d(x, y) x det J_0(rho_2) = 1 by finite "
                             f"differences of the independent solver",
                             sp.Integer(1), lambda p, patch=patch: [mp_area_factor(patch, p[a], p[b], p[pg],
                                                                                   p[x], p[y])],
                             _area_domain(patch), n=4, dps=30, tol=sp.Float("1e-12"), seed=20260121)
              for patch in ("rectangle", "ellipse")],
            NumericCompare("ellipse: area pi a b and int x^2 dA = pi a^3 b/4 from the characteristic coordinates",
                           sp.Matrix([sp.pi * a * b, sp.pi * a ** 3 * b / 4]),
                           lambda p: characteristic_integrals("ellipse", p[a], p[b], p[pg]),
                           Domain({a: (0.05, 0.1), b: (0.04, 0.07), pg: (1.0, 12.0)},
                                  lambda p: p[pg] * (p[a] ** 2 - p[b] ** 2) <= p[b] and p[b] * p[pg] < 0.9),
                           n=3, dps=30, tol=sp.Float("1e-25"), seed=20260131),
            NumericCompare("rectangle: area 4ab and int x^2 dA = 4a^3 b/3 from the characteristic coordinates "
                           "over the three leading edges (56)",
                           sp.Matrix([4 * a * b, 4 * a ** 3 * b / 3]),
                           lambda p: characteristic_integrals("rectangle", p[a], p[b], p[pg]),
                           Domain({a: (0.05, 0.2), b: (0.03, 0.08), pg: (1.0, 15.0)},
                                  lambda p: p[b] * p[pg] < 0.9),
                           n=4, dps=30, tol=sp.Float("1e-25"), seed=20260141),
        ])
