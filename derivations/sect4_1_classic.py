"""Sect. 4.1 — the classic brush theory with vanishing sliding.

In the classic theory the velocity field of the bristles is approximated by
:math:`\\bar{\\boldsymbol v}_t \\simeq -\\hat{\\boldsymbol e}_x` and the turn spin is
neglected (:math:`\\chi_\\psi \\to 0`).  In the local coordinates (37),
:math:`\\xi = x_\\mathscr{L}(y) - x`, :math:`\\eta = y`, the micro-sliding velocity
(1) becomes (38), and vanishing sliding gives the PDE (39)

.. math::
    \\frac{\\partial \\boldsymbol u_t}{\\partial s} + \\frac{\\partial \\boldsymbol u_t}{\\partial \\xi}
    = \\boldsymbol\\sigma + \\mathbf A_\\varphi\\begin{bmatrix} x_\\mathscr{L}(\\eta) - \\xi \\\\ \\eta\\end{bmatrix},

with the BC (40) :math:`\\boldsymbol u_t(0,\\eta,s) = \\boldsymbol 0` on the leading edge
and the IC (41) :math:`\\boldsymbol u_t(\\boldsymbol\\xi, 0) = \\boldsymbol u_{t0}(\\boldsymbol\\xi)`.

The derivation below integrates the characteristics of (39) with
:func:`sympy.dsolve` — from the leading edge for the steady state, from the
patch at :math:`s = 0` for the transient — inverts the characteristic map and
compares the result with the paper's (42).  The leading edge
:math:`x_\\mathscr{L}(\\eta)` and the IC :math:`\\boldsymbol u_{t0}` are arbitrary
functions throughout; the rectangular (55) and elliptical (65) patches are
then specialisations.
"""

from functools import cache

import mpmath
import sympy as sp

from brushsym.symbolic import model as M
from brushsym.symbolic import symbols as S
from brushsym.symbolic.characteristics import TransportSystem
from brushsym.symbolic.integrate import integrate_ellipse
from brushsym.verification.checks import (
    Counterexample,
    Domain,
    ExactEqual,
    ExactSign,
    ExactZero,
    NumericCompare,
)
from brushsym.verification.claims import REGISTRY, ClaimBody, claim, definition, kernel
from brushsym.verification.patterns import solution_tie
from brushsym.codegen.spec import Arg, Callback, Condition, KernelSpec, Output
from brushsym.derivations import _kernels
from brushsym.symbolic.patches import PATCHES, input_conditions

xi, eta, s, x, y = S.xi, S.eta, S.s, S.x, S.y
a, b, k, phi = S.a, S.b, S.k, S.phi
sx, sy = S.sigma_x, S.sigma_y
U0 = sp.Matrix([S.u_x0(xi - s, eta), S.u_y0(xi - s, eta)])

definition(["37"], section="4", title="Local coordinates: distance from the entrance",
           where="brushsym.derivations.sect4_1_classic.to_local",
           obj=lambda: sp.Matrix([S.x_L(y) - x, y]))
definition(["40"], section="4.1", title="BC of the classic theory: u_t(0, eta, s) = 0",
           where="brushsym.derivations.sect4_1_classic.steady_state_derivation")
definition(["41"], section="4.1", title="IC of the classic theory: u_t(xi, 0) = u_t0(xi)",
           where="brushsym.derivations.sect4_1_classic.transient_derivation")
definition(["55"], section="A.1", title="Rectangular contact patch |x| <= a, |y| <= b",
           where="brushsym.symbolic.patches.PATCHES['rectangle']")
definition(["65"], section="A.2", title="Elliptical contact patch x^2/a^2 + y^2/b^2 <= 1",
           where="brushsym.symbolic.patches.PATCHES['ellipse']")
definition(["66"], section="A.2", title="Leading and trailing edges of the ellipse",
           where="brushsym.symbolic.patches.PATCHES['ellipse']")


# --------------------------------------------------------------------------
# the paper's forms, as transcribed
# --------------------------------------------------------------------------
def paper_u_minus(xL=None):
    """Eq. (42a): :math:`\\boldsymbol u_t^- = \\boldsymbol\\sigma\\xi + \\mathbf A_\\varphi \\xi [x_\\mathscr{L}(\\eta) - \\xi/2,\\ \\eta]^T`."""
    xL = S.x_L(eta) if xL is None else xL
    return S.sigma * xi + M.spin_tensor(phi) * xi * sp.Matrix([xL - xi / 2, eta])


def paper_u_plus(xL=None):
    """Eq. (42b): :math:`\\boldsymbol u_t^+ = \\boldsymbol\\sigma s + \\mathbf A_\\varphi s [x_\\mathscr{L}(\\eta) - \\xi + s/2,\\ \\eta]^T + \\boldsymbol u_{t0}(\\xi - s, \\eta)`."""
    xL = S.x_L(eta) if xL is None else xL
    return S.sigma * s + M.spin_tensor(phi) * s * sp.Matrix([xL - xi + s / 2, eta]) + U0


def classic_system(xL=None):
    """The transport system (39) in the local coordinates (xi, eta)."""
    return TransportSystem(coords=(xi, eta), velocity=sp.Matrix([1, 0]), M=sp.zeros(2, 2),
                           g=M.classic_rhs_xi(xL=xL))


# --------------------------------------------------------------------------
# derivations (cached: every consumer reads the same objects)
# --------------------------------------------------------------------------
@cache
def steady_state_derivation():
    """Characteristics from the leading edge, BC (40): xi(0) = 0, s(0) = rho_1, u = 0."""
    system = classic_system()
    sol = system.solve(x0=[0, S.rho2], s0=S.rho1, u0=[0, 0])
    system.invert(sol, [S.rho1, S.rho2])
    return sol


@cache
def transient_derivation():
    """Characteristics from the patch at s = 0, IC (41): xi(0) = rho_1, s(0) = 0, u = u_t0(rho)."""
    system = classic_system()
    sol = system.solve(x0=[S.rho1, S.rho2], s0=0,
                       u0=[S.u_x0(S.rho1, S.rho2), S.u_y0(S.rho1, S.rho2)])
    system.invert(sol, [S.rho1, S.rho2])
    return sol


def _char_steps(sol, manifold):
    odes, *_ = classic_system().characteristic_odes()
    return [
        ("Characteristic system of (39) (cf. 16)", odes),
        (f"Data on the {manifold}", None),
        ("Travelled distance along the characteristic", sp.Eq(sp.Symbol("s"), sol.s_of)),
        ("Trajectory (xi, eta)", sol.x_of),
        ("Deflection along the characteristic, by dsolve", sol.u_of),
        ("Inverse of the characteristic map", sol.inverse),
        ("Solution in (xi, s)", sol.u),
    ]


@claim("classic.steady_state", equations=["42a", "39", "40"], section="4.1",
       title="Steady-state solution of the classic theory",
       statement="Integrating the characteristics of (39) from the leading edge with the BC (40) "
                 "gives the steady-state deflection (42a), for any leading edge x_L(eta).",
       paper_tex=r"\boldsymbol{u}_{\boldsymbol{t}}^{-}(\boldsymbol{\xi}) = \boldsymbol{\sigma}\xi "
                 r"+ \mathbf{A}_{\varphi}\xi \begin{bmatrix} x_{\mathscr{L}}(\eta) - \xi/2 \\ \eta "
                 r"\end{bmatrix}, \qquad (\boldsymbol{\xi}, s) \in \mathscr{P}^{-} \times \mathbb{R}_{\geq 0}")
def _steady_state():
    sol = steady_state_derivation()
    paper = paper_u_minus()
    return ClaimBody(
        paper=paper, derived=sol.u, steps=_char_steps(sol, "leading edge: xi = 0, s = rho_1, u = 0 (BC 40)"),
        checks=[],
        tie=solution_tie(sol.u, "42a", pde="39", residual=M.classic_pde_residual_xi,
                         side=("the BC (40) at xi = 0", lambda P: P.subs(xi, 0))))


@claim("classic.transient", equations=["42b", "39", "41"], section="4.1",
       title="Transient solution of the classic theory",
       statement="Integrating the characteristics of (39) from the patch at s = 0 with the IC (41) "
                 "gives the transient deflection (42b), for an arbitrary IC u_t0 and leading edge.",
       paper_tex=r"\boldsymbol{u}_{\boldsymbol{t}}^{+}(\boldsymbol{\xi},s) = \boldsymbol{\sigma}s "
                 r"+ \mathbf{A}_{\varphi}s \begin{bmatrix} x_{\mathscr{L}}(\eta) - \xi + s/2 \\ \eta "
                 r"\end{bmatrix} + \boldsymbol{u}_{\boldsymbol{t}0}(\xi - s, \eta), \qquad "
                 r"(\boldsymbol{\xi}, s) \in \mathscr{P}^{+} \times \mathbb{R}_{\geq 0}")
def _transient():
    sol = transient_derivation()
    paper = paper_u_plus()
    return ClaimBody(
        paper=paper, derived=sol.u, steps=_char_steps(sol, "patch at s = 0: xi = rho_1, s = 0, u = u_t0(rho) (IC 41)"),
        checks=[],
        tie=solution_tie(sol.u, "42b", pde="39", residual=M.classic_pde_residual_xi,
                         side=("the IC (41) at s = 0",
                               lambda P: P.subs(s, 0) - sp.Matrix([S.u_x0(xi, eta), S.u_y0(xi, eta)]))))


@claim("classic.travelling_edge", equations=["42"], section="4.1",
       title="Travelling edge and continuity of the global solution",
       statement="The characteristic through (xi, s) starts on the leading edge iff xi < s, so the "
                 "travelling edge is gamma_Sigma = xi - s = 0 (text after 42, the classic form of "
                 "29); on it u+ - u- = u_t0(0, eta), which vanishes because the IC (11) vanishes on "
                 "the leading edge: the global solution (the classic form of 36) is C0.",
       paper_tex=r"\gamma_{\Sigma}(\boldsymbol{\xi}, s) \triangleq \xi - s = 0")
def _travelling_edge():
    st = steady_state_derivation()
    # the steady-state characteristic leaves the leading edge at s0 = rho_1 = s - xi (> 0 in P-)
    s0 = st.inverse[S.rho1]
    w = sp.Symbol("w", positive=True)
    jump = paper_u_plus().subs(xi, s) - paper_u_minus().subs(xi, s)
    return ClaimBody(
        paper=sp.Eq(sp.Symbol("gamma_Sigma"), xi - s), derived=sp.Eq(sp.Symbol("gamma_Sigma"), -s0),
        steps=[("Entry distance of the steady-state characteristic through (xi, s)",
                sp.Eq(S.rho1, s0)),
               ("Jump u+ - u- on xi = s", jump)],
        extra={"jump": jump},
        tie=lambda P: [ExactEqual("gamma_Sigma = -s_0(rho(xi, s)) equals xi - s (29)", -s0, P.rhs),
                       # the sign of gamma_Sigma tells P- (from the leading edge) from P+ (from the IC)
                       ExactSign("gamma_Sigma < 0 in P-, where the characteristic entered the leading edge "
                                 "a distance s_0 > 0 ago (xi = s - s_0)", lambda: P.rhs.subs(xi, s - w), "negative"),
                       ExactSign("gamma_Sigma > 0 in P+, where the characteristic runs forward from the IC "
                                 "for the whole distance s (xi = s + w, w > 0)", lambda: P.rhs.subs(xi, s + w),
                                 "positive")],
        checks=[
            ExactEqual("jump across xi = s equals the IC on the leading edge u_t0(0, eta)",
                       jump, sp.Matrix([S.u_x0(0, eta), S.u_y0(0, eta)])),
            ExactZero("u+ = u- on the travelling edge given u_t0 = 0 on L_0 (11)", jump,
                      given=[(S.u_x0(0, eta), 0), (S.u_y0(0, eta), 0)]),
        ])


@claim("classic.ic_on_leading_edge", equations=["11", "42"], section="4.1",
       title="The IC must vanish on the leading edge",
       statement="The condition u_t0 = 0 on the leading edge L_0 in the IC (11) cannot be dropped: "
                 "there is a C1 initial condition not vanishing there for which the global solution "
                 "built from (42) is not C0, as it jumps across the travelling edge xi = s.")
def _ic_on_leading_edge():
    jump = REGISTRY.get("classic.travelling_edge").body().extra["jump"]
    p, q = sp.symbols("p q", real=True)
    ic = {S.u_x0: sp.Lambda((p, q), 0), S.u_y0: sp.Lambda((p, q), sp.Rational(1, 1000) * (1 + q))}
    concrete = jump.replace(S.u_x0, ic[S.u_x0]).replace(S.u_y0, ic[S.u_y0])
    return ClaimBody(
        paper=None, derived=concrete,
        steps=[("Jump of (42) across xi = s for an arbitrary IC", jump),
               ("for u_t0 = (0, 10^-3 (1 + eta))", concrete)],
        checks=[Counterexample("(42) continuous across xi = s for an IC not vanishing on L_0",
                               concrete, {eta: 0, s: sp.Rational(1, 20)},
                               # the statement refuted: without the condition on L_0, (42) is C0 for
                               # every IC; at s > 0 and for this IC, which does not vanish on L_0
                               [("s > 0", sp.Gt(s, 0)),
                                ("the IC does not vanish on the leading edge (any xi): u_y0(p, eta) != 0",
                                 sp.Ne(ic[S.u_y0](p, eta), 0)),
                                ("the point eta = 0 is inside the patch", sp.Eq(eta, 0))],
                               note="the continuity claim fails without the condition, so the "
                                    "condition is necessary")])


# --------------------------------------------------------------------------
# the patches: the rectangle (55) and the ellipse (65), with their leading edges
# x = x_L(y) (56a), (66a), from brushsym.symbolic.patches
# --------------------------------------------------------------------------
def to_local(patch):
    """Substitution (37) for a patch: xi = x_L(y) - x, eta = y."""
    xL = PATCHES[patch]["xL"]
    return {xi: xL - x, eta: y}


@cache
def patch_solution(patch):
    """u-, u+ and the global solution (36) in patch coordinates (x, y, s).

    The IC is written in patch coordinates, U0(x, y) = u_t0(xi(x, y), eta)."""
    P = PATCHES[patch]
    loc = to_local(patch)
    u_minus = steady_state_derivation().u.subs(S.x_L(eta), P["xL"]).subs(loc, simultaneous=True)
    # IC in patch coordinates: the bristle at (x, y) at distance s was at (x + s, y) at s = 0
    U0x, U0y = sp.Function("U_x0", real=True), sp.Function("U_y0", real=True)
    tr = transient_derivation().u.subs(S.x_L(eta), P["xL"])
    tr = tr.subs({S.u_x0(xi - s, eta): U0x(x + s, y), S.u_y0(xi - s, eta): U0y(x + s, y)})
    u_plus = tr.subs(loc, simultaneous=True)
    xi_xy = P["xL"] - x
    u_minus, u_plus = u_minus.applyfunc(sp.expand), u_plus.applyfunc(sp.expand)
    glob = sp.Matrix([sp.Piecewise((u_minus[i], xi_xy < s), (u_plus[i], True)) for i in range(2)])
    return dict(u_minus=u_minus, u_plus=u_plus, u=glob, xi=xi_xy, U0=(U0x, U0y))


def _patch_claim(patch):
    P = PATCHES[patch]

    @claim(f"classic.{patch}.solution", equations=["42", P["eq"], P["leading"], "37", "9"],
           section="4.1", title=f"Classic solution on the {patch} patch",
           statement=f"On the {patch} patch ({P['eq']}), Definition 2.1 (9) makes the front boundary "
                     f"({P['leading']}) the leading edge of the classic velocity field; (42) in patch "
                     f"coordinates solves the classic PDE [(1) with v_t = -e_x, chi_psi = 0, vanishing "
                     f"sliding], vanishes there and meets the IC; the global solution takes u- where "
                     f"xi < s and u+ elsewhere.")
    def _body():
        sol = patch_solution(patch)
        um, up = sol["u_minus"], sol["u_plus"]
        U0x, U0y = sol["U0"]
        v = M.classic_velocity_field()
        # outward normal from the boundary function; flux of the bristles (9)
        def flux_of(F):
            return (v.T * sp.Matrix([F.diff(x), F.diff(y)]))[0]

        flux, rear_flux = flux_of(P["boundary"]), flux_of(P["rear_boundary"])
        on_leading = {x: P["xL"]}
        glob, xi_xy = sol["u"], sol["xi"]
        eps = sp.Symbol("epsilon", positive=True)
        return ClaimBody(
            paper=paper_u_minus(P["xL"]).subs(to_local(patch), simultaneous=True), derived=um,
            extra={"u_plus": up, "u": sol["u"]},
            steps=[("Substitution (37)", sp.Eq(xi, sol["xi"])),
                   ("Steady state u- in patch coordinates", um),
                   ("Transient u+ in patch coordinates, IC U0(x, y)", up)],
            tie=lambda Pf: [ExactEqual("u- equals (42a) under (37)", um, Pf)],
            checks=[
                ExactZero("u- solves the classic PDE in (x, y)", lambda: M.classic_pde_residual_x(um)),
                ExactZero("u+ solves the classic PDE in (x, y)", lambda: M.classic_pde_residual_x(up)),
                ExactZero(f"u- = 0 on the leading edge ({P['leading']})", lambda: um.subs(on_leading)),
                ExactZero("u+ = U0 at s = 0 (IC 41)",
                          lambda: up.subs(s, 0) - sp.Matrix([U0x(x, y), U0y(x, y)])),
                ExactZero("u+ = u- on xi = s given U0 = 0 on the leading edge",
                          lambda: (up - um).subs(x, P["xL"] - s),
                          given=[(U0x(P["xL"], y), 0), (U0y(P["xL"], y), 0)]),
                ExactSign(f"bristle flux v_t . grad(boundary) <= 0 on the front boundary: leading "
                          f"edge (9a), neutral where it vanishes (9b)",
                          lambda: flux.subs(P["leading_point"]), "nonpositive"),
                ExactSign("bristle flux >= 0 on the rear boundary: trailing edge (9c)",
                          lambda: rear_flux.subs(P["trailing_point"]), "nonnegative"),
                ExactEqual("global solution is u- just behind the travelling edge (xi < s)",
                           lambda: glob.subs(s, xi_xy + eps), um),
                ExactEqual("global solution is u+ just ahead of it (xi > s)",
                           lambda: glob.subs(s, xi_xy - eps), lambda: up.subs(s, xi_xy - eps)),
            ])

    return _body


for _p in PATCHES:
    _patch_claim(_p)


@claim("classic.extinction", equations=["42", "55", "65"], section="4.1",
       title="The transient extinguishes at s = 2a",
       statement="The transient region P+ = {xi >= s} empties at s = max over the patch of the "
                 "trailing-edge distance xi_T(eta) = x_L - x_T, which is 2a for the rectangle and "
                 "for the ellipse (text after Eq. 42).",
       paper_tex=r"\text{the transient extinguishes after } s = 2a")
def _extinction():
    checks, derived = [], {}
    tt = sp.Symbol("t", real=True)
    for patch, P in PATCHES.items():
        xiT = sp.simplify(P["xL"] - P["xT"])
        # with y = b t the shape function xi_T / (2a) depends on t alone
        shape = sp.simplify((xiT / (2 * a)).subs(y, b * tt))
        smax = 2 * a * sp.maximum(shape, tt, sp.Interval(-1, 1))
        derived[patch] = smax
    # past s = 2a every point of the patch, x = x_T(y) + w (w >= 0), is behind the
    # travelling edge: xi - s < 0 at s = 2a + eps (eps > 0), so the global solution,
    # which is u- behind the edge (claims classic.<patch>.solution), is the steady state.
    # The ellipse is covered by y = b sqrt(1 - 1/(1 + d)^2), d >= 0, i.e. x_L = a/(1 + d).
    w, eps = sp.Symbol("w", nonnegative=True), sp.Symbol("epsilon", positive=True)
    d = sp.Symbol("d", nonnegative=True)
    for patch, P in PATCHES.items():
        sol = patch_solution(patch)
        ys = {y: b * sp.sqrt(1 - 1 / (1 + d) ** 2)} if patch == "ellipse" else {}
        pt = {x: P["xT"].subs(ys) + w, s: 2 * a + eps}
        checks.append(ExactSign(f"{patch}: for s > 2a every point is behind the travelling edge, "
                                f"xi - s < 0", lambda sol=sol, ys=ys, pt=pt:
                                (sol["xi"] - s).subs(ys).subs(pt, simultaneous=True), "negative"))
        rear = {x: P["xT"].subs(y, 0), y: 0, s: 2 * a - eps}
        checks.append(ExactSign(f"{patch}: for s < 2a the rear point (x_T(0), 0) is still in the "
                                f"transient region, xi - s > 0", lambda sol=sol, rear=rear:
                                (sol["xi"] - s).subs(rear, simultaneous=True), "positive"))
    sol = patch_solution("rectangle")
    pt = {x: PATCHES["rectangle"]["xT"] + w, s: 2 * a + eps}
    checks.append(ExactEqual("rectangle: for s > 2a the global solution (36) is u- on the whole patch",
                             lambda: sol["u"].subs(pt, simultaneous=True),
                             lambda: sol["u_minus"].subs(pt, simultaneous=True)))
    return ClaimBody(paper=2 * a, derived=sp.Matrix([derived["rectangle"], derived["ellipse"]]),
                     tie=lambda P: [ExactEqual(f"{patch}: max over the patch of xi_T(eta) = 2a", derived[patch], P)
                                    for patch in PATCHES],
                     steps=[(f"Trailing-edge distance xi_T = x_L - x_T, {patch}",
                             sp.Eq(sp.Symbol("xi_T"), sp.simplify(P["xL"] - P["xT"])))
                            for patch, P in PATCHES.items()]
                     + [("Maximum over the patch", sp.Matrix([derived["rectangle"], derived["ellipse"]]))],
                     checks=checks)


# --------------------------------------------------------------------------
# full-adhesion forces and moment
# --------------------------------------------------------------------------
def _integrate_patch(f, patch):
    P = PATCHES[patch]
    if patch == "ellipse":
        return integrate_ellipse(f, x, y, a, b)
    inner = sp.integrate(sp.expand(f), (x, P["xT"], P["xL"]))
    return sp.simplify(sp.integrate(sp.expand(inner), (y, -b, b)))


@cache
def forces(patch):
    """Fx, Fy, Mz of the full-adhesion steady state, q_t = k u_t^- (7, isotropic)."""
    u = patch_solution(patch)["u_minus"]
    q = k * u
    return sp.Matrix([_integrate_patch(q[0], patch), _integrate_patch(q[1], patch),
                      _integrate_patch(x * q[1] - y * q[0], patch)])


#: classic results for the rectangular brush (e.g. Pacejka, Tire and Vehicle
#: Dynamics, 3rd ed., Sect. 3.2.2, with c_p = 2 b k per unit length): cornering
#: stiffness 2 c_p a^2, pneumatic trail a/3.
LITERATURE = {
    "rectangle": {"C_Fsy": 4 * k * a ** 2 * b, "trail": a / 3},
}


def _quad_forces(patch):
    """Independent reference: mpmath Gauss-Legendre quadrature of k u_t^- from
    (42a) itself over the patch, in coordinates that make the integrand smooth
    (x = x_L(y) tau; y = b sin(theta) for the ellipse)."""

    def ref(p):
        A, B, K = p[a], p[b], p[k]
        Sx, Sy, Ph = p[sx], p[sy], p[phi]

        def density(tau, w):
            if patch == "rectangle":
                yy, xl, jac = B * w, A, B
            else:
                yy, xl, jac = B * mpmath.sin(w), A * mpmath.cos(w), B * mpmath.cos(w)
            xx = xl * tau
            X = xl - xx  # (37)
            ux = Sx * X - Ph * X * yy  # (42a)
            uy = Sy * X + Ph * X * (xl - X / 2)
            return K * ux, K * uy, xx, yy, xl * jac

        def integ(i):
            def f(tau, w):
                qx, qy, xx, yy, J = density(tau, w)
                return J * (qx, qy, xx * qy - yy * qx)[i]
            wr = [-1, 1] if patch == "rectangle" else [-mpmath.pi / 2, mpmath.pi / 2]
            return mpmath.quad(f, [-1, 1], wr, method="gauss-legendre")

        return [integ(0), integ(1), integ(2)]

    return ref


FORCE_DOMAIN = Domain({sx: (-0.2, 0.2), sy: (-0.2, 0.2), phi: (-5, 5), k: (1e6, 1e8),
                       a: (0.02, 0.2), b: (0.02, 0.2)})


def _forces_claim(patch):
    P = PATCHES[patch]

    @claim(f"classic.{patch}.forces", equations=[P["eq"], "42a", "7"], section="4.1",
           title=f"Full-adhesion forces and moment, {patch}",
           statement=f"Integrating q_t = k u_t^- over the {patch} patch gives Fx, Fy and "
                     f"Mz = int(x q_y - y q_x) in closed form, linear in sigma_x, sigma_y, phi.")
    def _body():
        F = forces(patch)
        stiff = stiffnesses(patch)
        checks = [
            ExactZero("Fx, Fy, Mz are linear in (sigma_x, sigma_y, phi): zero Hessians",
                      lambda: sp.Matrix.vstack(*[sp.hessian(f, (sx, sy, phi)) for f in F])),
            ExactZero("Fx, Fy, Mz vanish at zero slip and spin",
                      lambda: F.subs({sx: 0, sy: 0, phi: 0})),
            NumericCompare("closed form equals 2-D quadrature of (42a)", F, _quad_forces(patch),
                           FORCE_DOMAIN, n=8, dps=30, rel=True),
        ]
        lit = LITERATURE.get(patch, {})
        if "C_Fsy" in lit:
            checks.append(ExactEqual("cornering stiffness equals the classic 2 c_p a^2",
                                     stiff["C_Fsy"], lit["C_Fsy"]))
            checks.append(ExactEqual("pneumatic trail -Mz/Fy (pure sigma_y) equals a/3",
                                     -stiff["C_Msy"] / stiff["C_Fsy"], lit["trail"]))
        return ClaimBody(paper=None, derived=F, extra={"stiffness": stiff}, checks=checks,
                         steps=[("Fx = int k u_x dA", sp.Eq(sp.Symbol("F_x"), F[0])),
                                ("Fy = int k u_y dA", sp.Eq(sp.Symbol("F_y"), F[1])),
                                ("Mz = int (x q_y - y q_x) dA", sp.Eq(sp.Symbol("M_z"), F[2]))]
                         + [(f"stiffness {name} = d{FORCE_OF[name][0]}/d{FORCE_OF[name][1]}",
                             sp.Eq(sp.Symbol(name), val)) for name, val in stiff.items()])

    return _body


@cache
def stiffnesses(patch):
    """Slip and spin stiffnesses: the derivatives of (Fx, Fy, Mz) at zero slip."""
    F = forces(patch)
    comp = {"F_x": 0, "F_y": 1, "M_z": 2}
    return {n: sp.simplify(F[comp[f]].diff(v)) for n, (f, v) in STIFFNESSES.items()}


#: the stiffnesses reported: name -> (force, slip)
STIFFNESSES = {"C_Fsx": ("F_x", sx), "C_Fsy": ("F_y", sy), "C_Fphi": ("F_y", phi),
               "C_Msy": ("M_z", sy), "C_Mphi": ("M_z", phi), "C_Msx": ("M_z", sx)}
FORCE_OF = {n: (f, sp.sstr(v)) for n, (f, v) in STIFFNESSES.items()}


for _p in PATCHES:
    _forces_claim(_p)


# --------------------------------------------------------------------------
# kernels generated from the claims above
# --------------------------------------------------------------------------
def kernel_conditions(patch, with_s=False):
    """The conditions of a kernel evaluated at a point of a patch (a > 0, b > 0, the point in the
    patch, s >= 0 with ``with_s``)."""
    return [Condition(*c) for c in input_conditions(patch, with_s)]


def kernel_args(with_s=False):
    """The arguments of a kernel evaluated at a point (x, y) of a patch: the point, s with
    ``with_s``, the slips, the spin and the semiaxes."""
    out = [Arg(x, "x", "longitudinal coordinate of the point", "m"),
           Arg(y, "y", "lateral coordinate of the point", "m")]
    if with_s:
        out.append(Arg(s, "s", "travelled distance since the slip step", "m"))
    out += [Arg(sx, "sigma_x", "theoretical longitudinal slip", "-"),
            Arg(sy, "sigma_y", "theoretical lateral slip", "-"),
            Arg(phi, "phi", "spin", "1/m"),
            Arg(a, "a", "semilength of the patch", "m"),
            Arg(b, "b", "semiwidth of the patch", "m")]
    return out


def _steady_kernel(patch):
    @kernel(f"classic_u_steady_{patch}", claim=f"classic.{patch}.solution")
    def _k():
        u = patch_solution(patch)["u_minus"]
        return KernelSpec(
            doc=f"Steady-state bristle deflection u_t^- of the classic theory, Eq. (42a), on the "
                f"{patch} patch (Eq. {PATCHES[patch]['eq']}), in patch coordinates.",
            args=kernel_args(), conditions=kernel_conditions(patch), domain=_kernels.classic_u(patch),
            outputs=[Output("ux", u[0], "longitudinal deflection u_x^-", "m"),
                     Output("uy", u[1], "lateral deflection u_y^-", "m")])


def _global_kernel(patch):
    @kernel(f"classic_u_{patch}", claim=f"classic.{patch}.solution")
    def _k():
        sol = patch_solution(patch)
        U0x, U0y = sol["U0"]
        P = PATCHES[patch]
        conds = kernel_conditions(patch, with_s=True)
        conds.append(Condition(
            sp.And(sp.Abs(U0x(P["xL"], y)) <= 1e-9 * a, sp.Abs(U0y(P["xL"], y)) <= 1e-9 * a),
            "initial condition u_t0 = 0 on the leading edge (|u_t0| <= 1e-9 a)", "11"))
        return KernelSpec(
            doc=f"Bristle deflection of the classic theory with vanishing sliding after a step "
                f"in the slips at s = 0, Eqs. (36), (42), on the {patch} patch "
                f"(Eq. {P['eq']}): u_t^- where xi = x_L(y) - x < s, u_t^+ elsewhere.",
            args=kernel_args(with_s=True), conditions=conds,
            domain=_kernels.classic_u(patch, transient=True),
            callbacks=[Callback("ic", (U0x, U0y), ("x", "y"),
                                "initial deflection u_t0 at patch coordinates (x, y), in m; "
                                "must vanish on the leading edge (Eq. 11)")],
            outputs=[Output("ux", sol["u"][0], "longitudinal deflection u_x", "m"),
                     Output("uy", sol["u"][1], "lateral deflection u_y", "m")])


def _forces_kernel(patch):
    @kernel(f"classic_forces_{patch}", claim=f"classic.{patch}.forces")
    def _k():
        F = forces(patch)
        P = PATCHES[patch]
        return KernelSpec(
            doc=f"Full-adhesion steady-state forces and moment of the classic theory on the "
                f"{patch} patch (Eq. {P['eq']}), isotropic stiffness k; Mz = int(x q_y - y q_x) dA "
                f"about the contact centre.",
            args=[Arg(sx, "sigma_x", "theoretical longitudinal slip", "-"),
                  Arg(sy, "sigma_y", "theoretical lateral slip", "-"),
                  Arg(phi, "phi", "spin", "1/m"),
                  Arg(k, "k", "bristle stiffness per unit area", "N/m^3"),
                  Arg(a, "a", "semilength of the patch", "m"),
                  Arg(b, "b", "semiwidth of the patch", "m")],
            conditions=[Condition(sp.Gt(k, 0, evaluate=False), "k > 0 (bristle stiffness, K_t positive definite)", "8"),
                        Condition(sp.Gt(a, 0, evaluate=False), "a > 0 (semilength of the patch)", P["eq"]),
                        Condition(sp.Gt(b, 0, evaluate=False), "b > 0 (semiwidth of the patch)", P["eq"])],
            domain=_kernels.classic_forces(patch),
            outputs=[Output("Fx", F[0], "longitudinal force", "N"),
                     Output("Fy", F[1], "lateral force", "N"),
                     Output("Mz", F[2], "self-aligning moment about the contact centre", "N m")])


for _p in PATCHES:
    _steady_kernel(_p)
    _global_kernel(_p)
    _forces_kernel(_p)
