"""Sect. 4.2 — transient sliding solutions of the classic theory.

With limited friction the deflection of a sliding bristle is fixed by the
friction bound (43), :math:`\\boldsymbol u_t^{(s)} = (\\mu/k) q_z \\hat{\\boldsymbol s}_t`,
and its micro-sliding velocity is (38).  For the one-dimensional problems of
Sect. 4.2 (pure lateral slip, pure spin, combined lateral slip and spin;
:math:`u_x \\equiv 0`) the derivation below

1. takes the adhesion solution from the characteristics of (39) (the
   derivations of Sect. 4.1, specialised): (46), (51), (53);
2. writes the candidate sliding deflection :math:`\\pm(\\mu/k) q_z(\\xi)` with a constant
   sliding direction, computes its micro-sliding velocity from (38) along the
   characteristic and asks that the sliding direction (5) agree with the
   deflection, :math:`\\hat{\\boldsymbol s}_t = -\\bar{\\boldsymbol v}_s/\\bar v_s = \\operatorname{sgn} u_y
   \\hat{\\boldsymbol e}_y`: this gives the conditions on the right of (44), (50), (52);
3. builds the global solution (45): the adhesion solution where it respects
   the friction bound (47a), the friction bound with the sign of the adhesion
   solution elsewhere (47b).  That (47) are the regions (6) of the model rests on
   Lemma B.1 (where the adhesion stress exceeds a bound, the sliding condition of
   (44) holds there) and Lemma B.2 (a sliding bristle keeps sliding until it
   leaves the patch), for pure spin on Lemmata B.3–B.5 and for combined slips on
   B.6–B.7 (Appendix B, :mod:`brushsym.derivations.appB_lemmas`).

The critical spin (text before Eq. 50) is derived from the full-adhesion
steady state, the supercritical steady state is worked out bristle by bristle,
and the value :math:`\\varphi^{cr} = 4.00\\ \\mathrm{m^{-1}}` quoted in Sect. 3.3 is traced
to the pressure distribution that produces it.

Every closed form here is compared with the bristle-by-bristle simulator
:mod:`brushsym.solvers.sliding`, which does not use it (tests and figures).
"""

from functools import cache

import sympy as sp

from brushsym.symbolic import model as M
from brushsym.symbolic import symbols as S
from brushsym.verification.checks import CasesCover, Counterexample, ExactEqual, ExactSign, ExactZero
from brushsym.verification.claims import ClaimBody, claim, definition, kernel
from brushsym.codegen.spec import Arg, Callback, Condition, KernelSpec, Output
from brushsym.derivations import _kernels
from brushsym.symbolic.integrate import integrate_ellipse

xi, eta, s, x, y = S.xi, S.eta, S.s, S.x, S.y
a, b, k, mu, qs = S.a, S.b, S.k, S.mu, S.qz_star
sy, phi = S.sigma_y, S.phi
qz = S.q_z
#: the lateral IC of the one-dimensional problems, u_y0(xi)
u0 = S.u_y0
#: a positive magnitude (|sigma_y|, |phi|, ...) for the sign cases
p_pos, r_pos, t_pos, m_pos = sp.symbols("p r t m", positive=True)
EPS = (1, -1)  # +1: sliding concordant with the slip (a-branches), -1: discordant (b-branches)

definition(["48"], section="4.2.1", title="Admissible IC: |k u_y0| <= mu q_z",
           where="brushsym.derivations.sect4_2_sliding.admissible_ic")
definition(["49"], section="4.2.2", title="Parabolic pressure q_z = q_z^* xi (2a - xi) / a^2",
           where="brushsym.derivations.sect4_2_sliding.parabola", obj=lambda: parabola())


def parabola(xi_=xi):
    """Eq. (49): :math:`q_z(\\xi) = q_z^* \\xi(2a - \\xi)/a^2`."""
    return qs / a ** 2 * xi_ * (2 * a - xi_)


def phi_cr():
    """The critical spin of the text before Eq. (50): :math:`2\\mu q_z^*/(k a^2)`."""
    return 2 * mu * qs / (k * a ** 2)


def admissible_ic(u, q):
    """Eq. (48) as a relational: :math:`k|u_{y0}| \\le \\mu q_z`."""
    return sp.Le(k * sp.Abs(u), mu * q)


def global_form(ua, q):
    """The global solution (45) with (47) and the sliding deflection of (44)/(50)/(52):
    the adhesion solution ``ua`` where :math:`k|u^{(a)}| \\le \\mu q_z` (47a), else the friction
    bound with the sign of the adhesion solution (47b)."""
    return sp.Piecewise((ua, k * sp.Abs(ua) <= mu * q), (mu * q / k, ua > 0), (-mu * q / k, True))


def paper_global_form(ua, q, slip):
    """(45) as printed: (47) decides the region, the sign condition of (44)/(50)/(52)
    (:math:`\\text{slip}\\cdot u^{(a)} \\ge 0`: concordant with the slip) the sliding branch."""
    return sp.Piecewise((ua, k * sp.Abs(ua) <= mu * q),
                        (mu / k * q * sp.sign(slip), slip * ua >= 0),
                        (-mu / k * q * sp.sign(slip), True))


# --------------------------------------------------------------------------
# adhesion solutions from the characteristics of (39) (Sect. 4.1)
# --------------------------------------------------------------------------
@cache
def adhesion_1d(lateral_only):
    """(u-, u+) of the lateral deflection: (46) on a line eta of a general patch
    (``lateral_only``), else (51)/(53) on the thin tyre (x_L = a, eta = 0)."""
    from brushsym.derivations import sect4_1_classic as C

    st = C.steady_state_derivation().u[1]
    tr = C.transient_derivation().u[1]
    if lateral_only:
        sub = {S.sigma_x: 0, phi: 0}
        return st.subs(sub), tr.subs(sub)
    sub = {S.sigma_x: 0, S.x_L(eta): a}
    um = st.subs(sub).subs(eta, 0)
    up = tr.subs(sub).subs(eta, 0).subs(S.u_y0(xi - s, 0), u0(xi - s))
    return sp.expand(um), sp.expand(up)


def paper_adhesion(case):
    """(46), (51), (53) as printed: (u-, u+)."""
    if case == "lateral":
        return sy * xi, sy * s + S.u_y0(xi - s, eta)
    if case == "spin":
        return phi * xi * (2 * a - xi) / 2, phi * s * (2 * a - 2 * xi + s) / 2 + u0(xi - s)
    return (sy * xi + phi * xi * (2 * a - xi) / 2,
            sy * s + phi * s * (2 * a - 2 * xi + s) / 2 + u0(xi - s))


def _pde_y(u, thin):
    """y component of (38) for a lateral deflection u(xi, s) (v_s = 0 is the PDE 39)."""
    U = sp.Matrix([0, u])
    if thin:
        return M.classic_pde_residual_xi(U, sigma=sp.Matrix([0, sy]), xL=a).subs(eta, 0)[1]
    return M.classic_pde_residual_xi(U, sigma=sp.Matrix([0, sy]), phi=0)[1]


def micro_sliding(u, thin, sigma_y=sy, phi_=phi):
    """(38) for a lateral deflection u(xi, s): both components."""
    U = sp.Matrix([0, u])
    if thin:
        return M.classic_pde_residual_xi(U, sigma=sp.Matrix([0, sigma_y]), phi=phi_,
                                         xL=a).subs(eta, 0)
    return M.classic_pde_residual_xi(U, sigma=sp.Matrix([0, sigma_y]), phi=0)


# --------------------------------------------------------------------------
# (43): the friction bound in the sliding zone
# --------------------------------------------------------------------------
@claim("sliding.friction_bound", equations=["43", "4b", "7"], section="4.2",
       title="Deflection in the sliding zone",
       statement="With the isotropic constitutive law (7), q_t = k u_t, the sliding condition (4b) "
                 "q_t = mu q_z s_t gives u_t^(s) = (mu/k) q_z s_t (43); the sliding direction (5) "
                 "s_t = -v_s/|v_s| of a 1-D deflection u_y e_y with v_s = v_sy e_y equals "
                 "sgn(u_y) e_y exactly when v_sy u_y < 0.",
       paper_tex=r"\boldsymbol{u}_{\boldsymbol{t}}^{(\mathrm{s})}(\boldsymbol{\xi},s) = \frac{\mu}{k} "
                 r"q_z(\boldsymbol{\xi}) \hat{\boldsymbol{s}}_{\boldsymbol{t}}(\boldsymbol{\xi},s)")
def _friction_bound():
    ux, uy, sx_, sy_ = sp.symbols("u_x u_y s_x s_y", real=True)
    q = sp.Symbol("q_z", positive=True)
    shat = sp.Matrix([sx_, sy_])
    u = sp.Matrix([ux, uy])
    sol = sp.solve(list(M.shear_stress(u, M.stiffness_matrix(isotropic=True)) - S.mu * q * shat),
                   [ux, uy], dict=True)[0]
    derived = sp.Matrix([sol[ux], sol[uy]])
    paper = S.mu / S.k * q * shat
    # 1-D: v_s = v_sy e_y, deflection u_y = eps m q... of sign eps; s_t = -v_s/|v_s|
    checks = []
    for eps in EPS:
        vsy = -eps * m_pos  # v_sy of the sign opposite to u_y = eps (mu/k) q_z
        sdir = -vsy / sp.Abs(vsy)
        checks.append(ExactEqual(f"(5): s_t = -v_s/|v_s| = {eps:+d} e_y when v_sy = {-eps:+d} m "
                                 f"(m > 0), i.e. u_y^(s) = {eps:+d} (mu/k) q_z is (43)", sdir, eps))
    return ClaimBody(paper=paper, derived=derived,
                     tie=lambda P: [ExactEqual("solving (4b) with (7), K_t = k I, for u_t gives (43)", derived, P)],
                     steps=[("(4b) with (7): k u_t = mu q_z s_t, solved for u_t", derived)],
                     checks=checks)


# --------------------------------------------------------------------------
# sliding forms: the sign conditions on the right of (44), (50), (52)
# --------------------------------------------------------------------------
def sliding_margin(case, eps, sgn_slip, sgn_phi=1):
    """Derived: k * (-v_sy) * sgn(u_y^(s)) for u_y^(s) = eps sgn(slip) (mu/k) q_z(xi),
    the sliding direction agreeing with (43) iff this is positive.

    ``sgn_slip`` (and ``sgn_phi`` for combined slips) give the sign case: the slip is
    sgn * p, the spin sgn_phi * r, with p, r > 0."""
    if case == "lateral":
        q = qz(xi, eta)
        sub = {sy: sgn_slip * p_pos}
        slip = sy
    elif case == "spin":
        q = parabola()
        sub = {sy: 0, phi: sgn_slip * r_pos}
        slip = phi
    else:
        q = parabola()
        sub = {sy: sgn_slip * p_pos, phi: sgn_phi * r_pos}
        slip = sy
    us = eps * sp.sign(slip.subs(sub)) * mu / k * q
    vs = micro_sliding(us, thin=(case != "lateral")).subs(sub).doit()
    sgn_u = eps * sgn_slip
    return sp.expand(-k * vs[1] * sgn_u), vs


def paper_margin(case, eps, sgn_slip, sgn_phi=1):
    """The conditions on the right of (44), (50), (52), as ``expr > 0``."""
    if case == "lateral":
        dq = sp.Derivative(qz(xi, eta), xi)
        sub = {sy: sgn_slip * p_pos}
        m = k * sp.Abs(sy) - mu * dq if eps == 1 else -mu * dq - k * sp.Abs(sy)
    elif case == "spin":
        sub = {phi: sgn_slip * r_pos}
        pc = phi_cr()
        # (50a): (|phi| - phi_cr)(a - xi) > 0; (50b): (|phi| + phi_cr)(a - xi) < 0
        m = k * ((sp.Abs(phi) - pc) * (a - xi) if eps == 1 else -(sp.Abs(phi) + pc) * (a - xi))
    else:
        sub = {sy: sgn_slip * p_pos, phi: sgn_phi * r_pos}
        pc = phi_cr()
        sg = sp.sign(sy * phi)
        if eps == 1:  # (52a): |sigma_y| > (phi_cr - |phi| sgn(sigma_y phi)) (a - xi)
            m = sp.Abs(sy) - (pc - sp.Abs(phi) * sg) * (a - xi)
        else:  # (52b): |sigma_y| < (phi_cr + |phi| sgn(sigma_y phi)) (xi - a)
            m = (pc + sp.Abs(phi) * sg) * (xi - a) - sp.Abs(sy)
        m = k * m
    return m.subs(sub)


def _margin_checks(case):
    checks, steps = [], []
    cases = [(1,), (-1,)] if case != "combined" else [(1, 1), (1, -1), (-1, 1), (-1, -1)]
    # the sign cases checked cover every nonzero slip (and spin): none is left out
    slips = {"lateral": (sy,), "spin": (phi,), "combined": (sy, phi)}[case]
    checks.append(CasesCover(
        f"the sign cases checked cover every {', '.join(sp.sstr(v) for v in slips)} != 0",
        sp.And(*[sp.Ne(v, 0) for v in slips]),
        [(", ".join(f"{sp.sstr(v)} {'>' if g > 0 else '<'} 0" for v, g in zip(slips, sg)),
          sp.And(*[sp.StrictGreaterThan(v, 0) if g > 0 else sp.StrictLessThan(v, 0) for v, g in zip(slips, sg)]))
         for sg in cases]))
    for eps in EPS:
        for sg in cases:
            der, vs = sliding_margin(case, eps, *sg)
            pap = paper_margin(case, eps, *sg)
            lab = {"lateral": "sigma_y", "spin": "phi", "combined": "sigma_y"}[case]
            signs = f"{lab} {'>' if sg[0] > 0 else '<'} 0" + (
                f", phi {'>' if sg[1] > 0 else '<'} 0" if case == "combined" else "")
            branch = {"lateral": "44", "spin": "50", "combined": "52"}[case] + ("a" if eps == 1 else "b")
            checks.append(ExactEqual(
                f"({branch}), {signs}: k (-v_sy) sgn(u_y^(s)) from (38) equals k times the printed "
                f"condition (as > 0)",
                der, pap))
            if eps == 1 and sg == cases[0]:
                steps.append((f"(38) for the sliding deflection of ({branch}), {signs}", vs))
            steps.append((f"({branch}), {signs}: sliding direction agrees with (43) iff "
                          f"this is > 0", der))
    return checks, steps


@claim("sliding.pure_lateral", equations=["44a", "44b", "46", "38", "42"], section="4.2.1",
       title="Pure lateral slip: adhesion and sliding forms",
       statement="For sigma_x = 0, phi = 0, u_x0 = 0: the characteristics of (39) give the adhesion "
                 "solution (46), which makes v_s = 0 in (38); a sliding deflection "
                 "+-(mu/k) q_z sgn(sigma_y) has v_sy = -sigma_y +- (mu/k) sgn(sigma_y) dq_z/dxi, and "
                 "its sliding direction agrees with (43) exactly under the conditions on the right "
                 "of (44a) (concordant: k|sigma_y| > mu dq_z/dxi) and (44b) (discordant: "
                 "k|sigma_y| < -mu dq_z/dxi), for any pressure q_z(xi, eta).",
       paper_tex=r"u_{y}^{(s)}(\boldsymbol{\xi}) = \pm\frac{\mu}{k} q_{z}(\boldsymbol{\xi}) "
                 r"\operatorname{sgn} \sigma_{y} \quad \text{if} \quad \sigma_{y} u_{y}^{(a)} "
                 r"\gtrless 0, \quad k \left| \sigma_{y} \right| \gtrless \pm\mu \frac{\partial "
                 r"q_{z}(\boldsymbol{\xi})}{\partial \xi}")
def _pure_lateral():
    um, up = adhesion_1d(True)
    pm, pp = paper_adhesion("lateral")
    checks, steps = _margin_checks("lateral")
    def tie(P):
        return [ExactEqual("u- from the characteristics (42a) equals (46)", um, P[0]),
                ExactEqual("u+ from the characteristics (42b) equals (46)", up, P[1]),
                ExactZero("(46) makes v_s = 0 in (38): u-", lambda: _pde_y(P[0], False)),
                ExactZero("(46) makes v_s = 0 in (38): u+", lambda: _pde_y(P[1], False))]

    return ClaimBody(paper=sp.Matrix([pm, pp]), derived=sp.Matrix([um, up]), tie=tie,
                     steps=[("u_y^- and u_y^+ from the characteristics of (39) (Sect. 4.1) "
                             "with sigma_x = phi = 0", sp.Matrix([um, up]))] + steps,
                     checks=checks)


@claim("sliding.pure_spin", equations=["50a", "50b", "51", "49", "38"], section="4.2.2",
       title="Pure spin: adhesion and sliding forms",
       statement="On the thin tyre (x_L = a, eta = 0) with the parabola (49) and sigma = 0: the "
                 "characteristics give (51); for u_y^(s) = +-(mu/k) q_z sgn(phi), (38) gives "
                 "v_sy = -phi (a - xi) +- sgn(phi) phi_cr (a - xi), so the sliding direction agrees "
                 "with (43) exactly when (|phi| - phi_cr)(a - xi) > 0 (50a) or "
                 "(|phi| + phi_cr)(a - xi) < 0 (50b).",
       paper_tex=r"u_y^{(s)}(\xi) = \pm\frac{\mu}{k} q_z(\xi) \operatorname{sgn} \varphi \quad "
                 r"\text{if} \quad \varphi u_y^{(a)} \gtrless 0, \quad \big(|\varphi| \mp "
                 r"\varphi^{\operatorname{cr}} \big) (a - \xi) \gtrless 0")
def _pure_spin():
    um, up = adhesion_1d(False)
    pm, pp = paper_adhesion("spin")
    z = {sy: 0}
    checks, steps = _margin_checks("spin")
    def tie(P):
        return [ExactEqual("u- from the characteristics (42a), x_L = a, eta = 0, equals (51)", um.subs(z), P[0]),
                ExactEqual("u+ from the characteristics (42b) equals (51)", up.subs(z), P[1]),
                ExactZero("(51) makes v_s = 0 in (38): u-", lambda: _pde_y(P[0], True).subs(z)),
                ExactZero("(51) makes v_s = 0 in (38): u+", lambda: _pde_y(P[1], True).subs(z))]

    checks = [
        ExactEqual("mu dq_z/dxi / k = phi_cr (a - xi) for the parabola (49)",
                   mu * parabola().diff(xi) / k, phi_cr() * (a - xi)),
    ] + checks
    return ClaimBody(paper=sp.Matrix([pm, pp]), derived=sp.Matrix([um.subs(z), up.subs(z)]), tie=tie,
                     steps=[("u_y^- and u_y^+ from the characteristics, sigma = 0, x_L = a, eta = 0",
                             sp.Matrix([um.subs(z), up.subs(z)]))] + steps,
                     checks=checks)


@claim("sliding.combined", equations=["52a", "52b", "53", "49", "38"], section="4.2.3",
       title="Lateral slip and spin: adhesion and sliding forms",
       statement="On the thin tyre with the parabola (49): the characteristics give (53); for "
                 "u_y^(s) = +-(mu/k) q_z sgn(sigma_y), (38) gives the sliding direction of (43) "
                 "exactly under the conditions on the right of (52a) and (52b), in each of the four "
                 "sign cases of (sigma_y, phi).",
       paper_tex=r"u_{y}^{(s)}(\xi) = \pm\frac{\mu}{k} q_{z}(\xi) \operatorname{sgn} \sigma_{y} "
                 r"\quad \text{if} \quad \sigma_{y} u_{y}^{(a)} \gtrless 0, \quad |\sigma_y| > "
                 r"\big(\varphi^{\operatorname{cr}} - |\varphi| \operatorname{sgn}(\sigma_y\varphi)"
                 r"\big)(a - \xi) \ \text{(a)}, \quad |\sigma_y| < \big(\varphi^{\operatorname{cr}} + "
                 r"|\varphi| \operatorname{sgn}(\sigma_y\varphi)\big)(\xi - a) \ \text{(b)}")
def _combined():
    um, up = adhesion_1d(False)
    pm, pp = paper_adhesion("combined")
    checks, steps = _margin_checks("combined")
    def tie(P):
        return [ExactEqual("u- from the characteristics (42a), x_L = a, eta = 0, equals (53)", um, P[0]),
                ExactEqual("u+ from the characteristics (42b) equals (53)", up, P[1]),
                ExactZero("(53) makes v_s = 0 in (38): u-", lambda: _pde_y(P[0], True)),
                ExactZero("(53) makes v_s = 0 in (38): u+", lambda: _pde_y(P[1], True))]

    return ClaimBody(paper=sp.Matrix([pm, pp]), derived=sp.Matrix([um, up]), tie=tie,
                     steps=[("u_y^- and u_y^+ from the characteristics, x_L = a, eta = 0",
                             sp.Matrix([um, up]))] + steps,
                     checks=checks)


# --------------------------------------------------------------------------
# global solutions (45)-(47)
# --------------------------------------------------------------------------
def global_solution(case, q=None):
    """The global solution (45) of ``case`` ("lateral", "spin", "combined"), in (xi, s):
    adhesion (46)/(51)/(53) behind or ahead of the travelling edge xi = s, bounded by (47)."""
    pm, pp = paper_adhesion(case)
    if case == "lateral":
        q = qz(xi, eta) if q is None else q
    else:
        q = parabola() if q is None else q
    ua = sp.Piecewise((pm, xi < s), (pp, True))
    return global_form(ua, q), ua, q


def _sign_case_checks(slip_syms, paper_form=None):
    """Exact case analysis: global_form(w, q) equals paper_global_form(w, q, slip) for a
    sliding value w = +-(B + t) (t > 0, B = mu q/k) and either sign of the slip; inside the
    adhesion region, w = +-t with mu q_z = k (t + r) (t, r > 0, so 0 < k|w| < mu q_z), both
    whole forms reduce to the adhesion value w.  ``paper_form`` replaces the printed form
    (a test passes a wrong one)."""
    paper_form = paper_global_form if paper_form is None else paper_form
    q = sp.Symbol("q", positive=True)
    B = mu * q / k
    checks = []
    for sg in (1, -1):
        for side in (1, -1):
            w = side * (B + t_pos)
            slip = sg * p_pos
            checks.append(ExactEqual(
                f"(47b) with the sign rule of {slip_syms}: slip {'>' if sg > 0 else '<'} 0, "
                f"u^(a) {'>' if side > 0 else '<'} {'+' if side > 0 else '-'}mu q_z/k: bound "
                f"with the sign of u^(a)", global_form(w, q), paper_form(w, q, slip)))
    # (47a): q = k (t + r) / mu puts w = +-t strictly inside the bound, and SymPy decides the region
    q_in = k * (t_pos + m_pos) / mu
    for side in (1, -1):
        w = side * t_pos
        sd = '+' if side > 0 else '-'
        checks.append(ExactEqual(f"(47a), u^(a) = {sd}t with k t < mu q_z: (45) with (47) is the "
                                 f"adhesion value u^(a)", global_form(w, q_in), w))
        for sg in (1, -1):
            checks.append(ExactEqual(
                f"(47a), slip {'>' if sg > 0 else '<'} 0, u^(a) = {sd}t with k t < mu q_z: the printed "
                f"form is the adhesion value u^(a)", paper_form(w, q_in, sg * p_pos), w))
    checks.append(ExactEqual("C0 across the sliding edge k u^(a) = mu q_z: adhesion = sliding",
                             global_form(B, q), B))
    checks.append(ExactEqual("C0 across the sliding edge k u^(a) = -mu q_z",
                             global_form(-B, q), -B))
    return checks


def _global_claim(case, eqs, section, title, lemmas):
    cid = f"sliding.{case}_global"

    @claim(cid, equations=eqs, section=section, title=title,
           statement=f"The global solution (45) is the adhesion solution where k|u_y^(a)| <= mu q_z "
                     f"(47a) and the friction bound with the sign of u_y^(a) where k|u_y^(a)| > mu q_z "
                     f"(47b). This equals the printed form, whose sliding branch is chosen by the sign "
                     f"of the slip times u_y^(a) at the sliding edge (u_y^(a) keeps its sign on a "
                     f"sliding stretch, |u_y^(a)| > mu q_z / k > 0 there), and is C0 across the "
                     f"sliding edge (BC 14). That it solves the friction problem rests on {lemmas}.",
           paper_tex=r"\boldsymbol{u}_{\boldsymbol{t}}(\boldsymbol{\xi},s) = \begin{cases} "
                     r"u_{y}^{(\mathrm{a})}(\boldsymbol{\xi},s)\hat{\boldsymbol{e}}_{y}, & k|u_y^{(a)}| "
                     r"\le \mu q_z \\ u_{y}^{(\mathrm{s})}(\boldsymbol{\xi})\hat{\boldsymbol{e}}_{y}, "
                     r"& k|u_y^{(a)}| > \mu q_z \end{cases}")
    def _body():
        u, ua, q = global_solution(case)
        slip = {"lateral": "sigma_y", "spin": "phi", "combined": "sigma_y"}[case]
        return ClaimBody(paper=None, derived=u, extra={"u_adhesion": ua, "q": q},
                         steps=[("adhesion solution (travelling edge xi = s)", ua),
                                ("global solution (45) with (47)", u)],
                         checks=_sign_case_checks(slip))

    return _body


_global_claim("lateral", ["45", "46", "47a", "47b", "44a", "44b"], "4.2.1",
              "Pure lateral slip: global solution",
              "Lemma B.1 (a bound is exceeded only where the sliding condition of (44) holds) and "
              "Lemma B.2 (a sliding bristle keeps sliding)")
_global_claim("spin", ["45", "51", "47a", "47b", "50a", "50b"], "4.2.2",
              "Pure spin: global solution",
              "Lemmata B.3 (no sliding on [0, a]), B.4 (critical spin: only the discordant bound) "
              "and B.5 (a sliding bristle keeps sliding), for |phi| <= phi_cr")
_global_claim("combined", ["45", "53", "47a", "47b", "52a", "52b"], "4.2.3",
              "Lateral slip and spin: global solution",
              "Lemmata B.6 and B.7, for |phi| < phi_cr")


@claim("sliding.lateral_sets", equations=["47a", "47b", "6a", "6b", "48"], section="4.2.1",
       title="The regions (47) are the adhesion and sliding regions (6)",
       statement="With the global solution (45) and an admissible IC (48), checked here: on (47a) the "
                 "adhesion solution has v_s = 0 by (38) (4a); on (47b) the friction bound (43) slides "
                 "laterally with the v_s of the claim sliding.pure_lateral, and the condition that the "
                 "contrapositive of Lemma B.1 gives where the adhesion stress has reached a bound (the "
                 "hypothesis of the B.2 certificates) is exactly the sliding condition of (44) for that "
                 "branch (4b); at s = 0 the adhesion solution is the IC, inside (47a) by (48). Carried "
                 "by the claims lemma.B1 (the bound is exceeded only where (44) holds) and lemma.B2 "
                 "(a sliding bristle keeps sliding, so no bristle of (47a) has slid before), for xi > 0 "
                 "and a strictly concave pressure (Assumption 4.2): with them (47) = (6).",
       paper_tex=r"\mathscr{P}^{(\mathrm{a})} \triangleq \left\{ \boldsymbol{\xi} \in \mathscr{P} "
                 r"\mid k \big| u_y^{(\mathrm{a})}(\boldsymbol{\xi}, s) \big| \le \mu q_z"
                 r"(\boldsymbol{\xi}) \right\}, \quad \mathscr{P}^{(\mathrm{s})} \triangleq \left\{ "
                 r"\boldsymbol{\xi} \in \mathscr{P} \mid k \big| u_y^{(\mathrm{a})}(\boldsymbol{\xi}, "
                 r"s) \big| > \mu q_z(\boldsymbol{\xi}) \right\}")
def _lateral_sets():
    pm, pp = paper_adhesion("lateral")
    q = qz(xi, eta)
    checks = [
        ExactZero("on (47a), xi < s: v_s of (38) vanishes for u = u^- (both components)",
                  lambda: micro_sliding(pm, False)),
        ExactZero("on (47a), xi >= s: v_s of (38) vanishes for u = u^+ (both components)",
                  lambda: micro_sliding(pp, False)),
    ]
    for eps in EPS:
        us = eps * sp.sign(sy) * mu / k * q
        vs = micro_sliding(us, False)
        checks.append(ExactZero(f"on (47b), branch {eps:+d}: v_sx = 0, the sliding is lateral",
                                vs[0]))
        checks.append(ExactEqual(
            f"on (47b), branch {eps:+d}: v_sy = -sigma_y {'+' if eps > 0 else '-'} (mu/k) sgn(sigma_y) "
            f"dq_z/dxi", vs[1], -sy + eps * sp.sign(sy) * mu / k * q.diff(xi)))
    # the link to Appendix B: on (47b) the contrapositive of Lemma B.1 (claim lemma.B1) gives the
    # sliding condition of (44) for the branch with the sign of u^(a)
    from brushsym.derivations import appB_lemmas as L
    to_here = {L.xi: xi}
    for eps in EPS:
        for sg in (1, -1):
            sig = L.sig_0 if sg > 0 else L.sig_n
            bound = "upper" if eps * sg > 0 else "lower"
            h = L.b1_sliding_condition(sig, bound).subs(to_here).subs(L.q(xi), qz(xi, eta))
            h = h.subs(sig, sg * p_pos)
            checks.append(ExactEqual(
                f"on (47b), sigma_y {'>' if sg > 0 else '<'} 0, {bound} bound reached: the condition "
                f"Lemma B.1 gives there is the sliding condition of (44{'a' if eps > 0 else 'b'})",
                h, paper_margin("lateral", eps, sg)))
    # (48) is where the IC starts inside (47a)
    checks.append(ExactEqual("at s = 0 the adhesion solution is the IC: (48) puts every point in (47a)",
                             pp.subs(s, 0), S.u_y0(xi, eta)))
    return ClaimBody(paper=None, derived=None,
                     steps=[("v_s on (47a)", micro_sliding(pp, False)),
                            ("v_s on (47b), concordant branch", micro_sliding(sp.sign(sy) * mu / k * q, False))],
                     checks=checks)


# --------------------------------------------------------------------------
# critical spin (text before Eq. 50)
# --------------------------------------------------------------------------
@claim("sliding.critical_spin", equations=["49", "51"], section="4.2.2",
       title="Critical spin",
       statement="On the thin tyre with the parabola (49) the full-adhesion steady state u_y^- of (51) "
                 "respects the friction bound everywhere iff |phi| <= phi_cr = 2 mu q_z^*/(k a^2): "
                 "the ratio k|u_y^-| / (mu q_z) is |phi| / phi_cr at every xi in (0, 2a). For a general "
                 "pressure q_z the same argument gives phi_cr = inf 2 mu q_z(xi) / (k xi (2a - xi)).",
       paper_tex=r"|\varphi| \leq \varphi^{cr} \triangleq 2\mu \frac{q_z^*}{ka^2}")
def _critical_spin():
    um, _ = adhesion_1d(False)
    um = um.subs(sy, 0)
    ratio = sp.simplify(k * um / (mu * parabola()))
    crit = sp.solve(sp.Eq(ratio.subs(phi, r_pos), 1), r_pos)
    derived = crit[0]
    return ClaimBody(
        paper=phi_cr(), derived=derived,
        tie=lambda P: [ExactEqual("k u_y^- / (mu q_z) = phi / phi_cr, independent of xi", ratio, phi / P),
                       ExactEqual("the ratio reaches 1 at |phi| = 2 mu q_z^*/(k a^2) = phi_cr", derived, P)],
        steps=[("steady state u_y^- (51)", um), ("k u_y^- / (mu q_z) with (49)", ratio),
               ("|phi| for which the ratio is 1", derived)],
        checks=[
                ExactEqual("general pressure: k u_y^- / (mu q_z) = phi / (2 mu q_z/(k xi (2a - xi)))",
                           k * um / (mu * qz(xi)), phi / (2 * mu * qz(xi) / (k * xi * (2 * a - xi)))),
                ], extra={"ratio": ratio})


# the supercritical steady state, bristle by bristle
def supercritical_steady(phi_=None):
    """Steady state for phi > phi_cr (derived along the characteristic): on [0, a] the bristle
    follows the concordant bound; from xi = a it adheres; from xi_c it follows the discordant
    bound. Returns (u_adhesion_part, xi_c)."""
    ph = r_pos if phi_ is None else phi_
    pc = phi_cr()
    B = mu / k * parabola()
    ua = B.subs(xi, a) + sp.integrate(ph * (a - xi), (xi, a, xi))
    xc = a + a * sp.sqrt(2 * pc / (ph + pc))
    return sp.expand(ua), xc, B


@claim("sliding.supercritical_steady", equations=["49", "50a", "50b"], section="4.2.2",
       title="Supercritical spin: the steady state slides at both ends",
       statement="For phi > phi_cr (the case phi < -phi_cr is mirrored) the steady state is: the "
                 "concordant bound (mu/k) q_z on [0, a] (condition 50a holds there), adhesion on "
                 "[a, xi_c] starting from the bound at xi = a, u = mu q_z^*/k - phi (xi - a)^2/2, and "
                 "the discordant bound -(mu/k) q_z on [xi_c, 2a] (condition 50b holds there), with "
                 "xi_c = a + a sqrt(2 phi_cr/(phi + phi_cr)) < 2a. The paper says that the first half "
                 "slides; the rear part [xi_c, 2a] slides too, in the opposite direction.")
def _supercritical():
    ua, xc, B = supercritical_steady()
    pc = phi_cr()
    d = sp.Symbol("delta", positive=True)  # phi = phi_cr + delta > phi_cr
    sup = {r_pos: pc + d}
    w = sp.Symbol("w", positive=True)  # points of the adhesion stretch: xi = a + w, w < xi_c - a
    return ClaimBody(
        paper=None, derived=sp.Matrix([ua, xc]),
        steps=[("adhesion stretch from the bound at xi = a: u = B(a) + int_a^xi phi (a - xi') dxi'", ua),
               ("where it meets the discordant bound -B", sp.Eq(sp.Symbol("xi_c"), xc))],
        checks=[
            ExactSign("(50a) holds on [0, a): (phi - phi_cr)(a - xi) > 0 at xi = a - w",
                      lambda: ((r_pos - pc) * (a - xi)).subs(sup).subs(xi, a - w), "positive"),
            ExactZero("the adhesion stretch solves (39) along the characteristic: du/dxi = phi (a - xi)",
                      ua.diff(xi) - r_pos * (a - xi)),
            ExactZero("it starts on the concordant bound at xi = a", (ua - B).subs(xi, a)),
            ExactSign("it leaves the bound inwards: B - u > 0 for xi = a + w",
                      lambda: sp.factor((B - ua).subs(xi, a + w).subs(sup)), "positive"),
            ExactZero("it meets the discordant bound at xi_c", lambda: sp.simplify((ua + B).subs(xi, xc))),
            ExactSign("xi_c < 2a for phi > phi_cr: 1 - ((xi_c - a)/a)^2 > 0",
                      lambda: sp.simplify(1 - ((xc - a) / a) ** 2).subs(sup), "positive"),
            ExactSign("(50b) holds past a: (phi + phi_cr)(a - xi) < 0 at xi = a + w",
                      lambda: ((r_pos + pc) * (a - xi)).subs(xi, a + w), "negative"),
            ExactSign("at the trailing edge the full-adhesion value is outside the bound "
                      "(u(2a) < 0 = -B(2a)): the rear must slide",
                      lambda: sp.factor(ua.subs(xi, 2 * a).subs(sup)), "negative"),
        ])


# --------------------------------------------------------------------------
# the value phi_cr = 4.00 1/m of Sect. 3.3
# --------------------------------------------------------------------------
Fz = sp.Symbol("F_z", positive=True)
FIG_PARAMS = {Fz: 3000, a: sp.Rational(75, 1000), b: sp.Rational(5, 100), mu: 1,
              k: sp.Rational(452, 10) * 10 ** 6}
#: the parameters of Figs. 1-2 as the paper prints them (Sect. 3.3), the premise of its phi_cr = 4.00
FIG_PREMISES = [("F_z = 3000 N", sp.Eq(Fz, 3000)), ("a = 0.075 m", sp.Eq(a, sp.Rational(75, 1000))),
                ("b = 0.05 m", sp.Eq(b, sp.Rational(1, 20))), ("mu = 1", sp.Eq(mu, 1)),
                ("k = 4.52e7 N/m^3", sp.Eq(k, 45200000))]


def _rect_integral(f):
    return sp.integrate(sp.integrate(sp.expand(f), (x, -a, a)), (y, -b, b))


@cache
def pressure_candidates():
    """Pressure distributions with total load F_z on the patches of Figs. 1-2.

    name -> (shape, patch, normalising peak q0 derived from int q dA = F_z, phi_cr of the
    centre-line slice (eta = 0) of the thin-tyre problem). The centre-line slice of every
    candidate is q0 times the unit shape at y = 0."""
    q0 = sp.Symbol("q_0", positive=True)
    out = {}
    par_x = 1 - x ** 2 / a ** 2
    ell = 1 - x ** 2 / a ** 2 - y ** 2 / b ** 2
    cands = {
        "rectangle, parabolic in x, uniform in y": ("rectangle", par_x, "parabola"),
        "rectangle, bi-parabolic": ("rectangle", par_x * (1 - y ** 2 / b ** 2), "parabola"),
        "ellipse, elliptical paraboloid": ("ellipse", ell, "parabola"),
        "ellipse, parabolic in x on each slice, uniform peak": ("ellipse", None, "parabola"),
        "rectangle, uniform (mean pressure taken as peak)": ("rectangle", sp.Integer(1), "parabola"),
        "ellipse, uniform (mean pressure taken as peak)": ("ellipse", sp.Integer(1), "parabola"),
        "ellipse, Hertzian (semi-ellipsoid)": ("ellipse", None, "hertz"),
    }
    for name, (patch, shape, kind) in cands.items():
        if name.startswith("ellipse, parabolic in x on each slice"):
            # q = q0 (1 - x^2/x_L(y)^2): int over x is (4/3) q0 x_L(y), x_L = a sqrt(1 - y^2/b^2)
            load = sp.integrate(sp.Rational(4, 3) * q0 * a * sp.sqrt(1 - y ** 2 / b ** 2), (y, -b, b))
        elif kind == "hertz":
            # q = q0 sqrt(1 - x^2/a^2 - y^2/b^2): the volume of a half ellipsoid, 2 pi a b q0 / 3
            rr = sp.Symbol("rr", positive=True)
            th = sp.Symbol("th", real=True)
            load = sp.integrate(sp.integrate(q0 * sp.sqrt(1 - rr ** 2) * a * b * rr, (rr, 0, 1)),
                                (th, 0, 2 * sp.pi))
        elif patch == "rectangle":
            load = _rect_integral(q0 * shape)
        else:
            load = integrate_ellipse(q0 * shape, x, y, a, b)
        peak = sp.solve(sp.Eq(load, Fz), q0)[0]
        # thin tyre, centre line: q(xi) = peak (1 - x^2/a^2) = peak xi (2a - xi)/a^2 (parabola 49,
        # q_z^* = peak); Hertz: q = peak sqrt(xi(2a - xi))/a, for which
        # inf 2 mu q/(k xi (2a - xi)) is at xi = a: 2 mu peak/(k a^2) as well
        out[name] = dict(patch=patch, peak=sp.simplify(peak), load=load,
                         phi_cr=sp.simplify(2 * mu * peak / (k * a ** 2)))
    return out


@claim("sliding.critical_spin_value", equations=["49"], section="3.3",
       title="The value phi_cr = 4.00 1/m quoted with Fig. 1",
       statement="Sect. 3.3 states, for the parameters of Figs. 1-2 (F_z = 3000 N, a = 0.075 m, "
                 "b = 0.05 m, mu = 1, k = 4.52e7 N/m^3) and the rectangular patch of Fig. 1, that the "
                 "critical spin of the classic theory is phi_cr = 4.00 1/m. With phi_cr = "
                 "2 mu q_z^*/(k a^2) and the load F_z carried by a parabolic pressure on the rectangle "
                 "this fails: 2.36 1/m parabolic in x and uniform in y, 3.54 1/m bi-parabolic; "
                 "neither do the mean pressures (1.57, 2.00) nor a Hertzian pressure (3.00) give it.",
       erratum=True,
       erratum_text="phi_cr = 4.00 1/m (Sect. 3.3, discussion of Fig. 1) is not the critical spin of the "
                    "rectangular patch of Fig. 1 for any pressure tried: the paper does not state the "
                    "pressure of Fig. 1, and neither a parabolic one (2.36 1/m parabolic in x, 3.54 1/m "
                    "bi-parabolic) nor the mean pressure taken as peak (1.57 1/m) gives 4.00 on the "
                    "rectangle, nor does a Hertzian pressure (3.00 1/m, on the ellipse). It is that of the elliptical paraboloid on the ellipse of "
                    "Fig. 2, q_z^* = 2 F_z/(pi a b): 4.006 1/m at k = 4.52e7, 4.00 within the rounding of "
                    "the printed k (claim sliding.critical_spin_source).")
def _critical_spin_value():
    cands = pressure_candidates()
    checks = []
    tol = sp.Rational(1, 200)  # "4.00": within half a unit of the last printed digit

    def tie(P):
        P = sp.Rational(str(P))  # the printed value, exactly as printed (4.00)
        return [Counterexample(f"{name}: phi_cr rounds to {P} (|phi_cr - {P}| <= 0.005)",
                               sp.Abs(c["phi_cr"] - P) - tol, FIG_PARAMS, FIG_PREMISES, inequality=True)
                for name, c in cands.items() if name != "ellipse, elliptical paraboloid"]

    rect = cands["rectangle, parabolic in x, uniform in y"]
    checks.insert(0, ExactEqual("rectangle, parabolic in x: F_z = (8/3) q_z^* a b", rect["peak"],
                                3 * Fz / (8 * a * b)))
    return ClaimBody(paper=sp.Float(4.00), tie=tie, derived=sp.Matrix(
        [sp.N(c["phi_cr"].subs(FIG_PARAMS), 6) for c in cands.values()]),
        steps=[(f"{n}: q_z^* and phi_cr", sp.Matrix([c["peak"], c["phi_cr"]])) for n, c in cands.items()]
        + [(f"{n}: phi_cr at the parameters of Figs. 1-2", sp.N(c["phi_cr"].subs(FIG_PARAMS), 6))
           for n, c in cands.items()],
        checks=checks)


# a k inside the rounding interval [4.515e7, 4.525e7) of the printed k at which phi_cr is already
# below 4.005: phi_cr decreases with k, so it rounds to 4.00 for every k in [K_LO, 4.525e7)
K_LO = sp.Rational(45215, 10000) * 10 ** 7


@claim("sliding.critical_spin_source", equations=["49"], section="3.3",
       title="phi_cr = 4.00 1/m is the elliptical paraboloid's",
       statement="For the elliptical paraboloid q_z = q_z^* (1 - x^2/a^2 - y^2/b^2) on the ellipse of "
                 "Fig. 2, F_z = pi a b q_z^*/2, so phi_cr = 4 mu F_z/(pi a^3 b k) = 4.006 1/m at the "
                 "printed k = 4.52e7 N/m^3 and 4.00 (to two decimals) for k in [4.5215e7, 4.525e7), "
                 "inside the rounding of the printed k. Every slice eta of this pressure is a parabola "
                 "(49) with peak q_z^*(1 - eta^2/b^2) and half-length a sqrt(1 - eta^2/b^2), so its "
                 "critical spin is the same on every slice.")
def _critical_spin_source():
    c = pressure_candidates()["ellipse, elliptical paraboloid"]
    val = c["phi_cr"]

    def at(kk):
        return val.subs({**FIG_PARAMS, k: kk})

    et = sp.Symbol("eta_1", positive=True)
    half = a * sp.sqrt(1 - et ** 2 / b ** 2)
    peak_eta = qs * (1 - et ** 2 / b ** 2)
    slice_q = qs * (1 - x ** 2 / a ** 2 - et ** 2 / b ** 2)

    def tie(P):
        P = sp.Rational(str(P))  # the printed value, exactly as printed (4.00)
        half_unit = sp.Rational(1, 200)
        return [
            ExactSign(f"at the printed k = 4.52e7: |phi_cr - {P}| < 0.01 (phi_cr = 4.006)",
                      lambda: sp.Rational(1, 100) - sp.Abs(at(FIG_PARAMS[k]) - P), "positive"),
            ExactSign(f"at k = 4.5215e7 phi_cr < {P} + 0.005 (rounds to {P}; phi_cr decreases with k)",
                      lambda: P + half_unit - at(K_LO), "positive"),
            ExactSign(f"at k = 4.525e7 phi_cr > {P} - 0.005", lambda: at(sp.Rational(4525, 1000) * 10 ** 7)
                      - (P - half_unit), "positive")]

    return ClaimBody(
        paper=sp.Float(4.00), derived=sp.N(val.subs(FIG_PARAMS), 8), tie=tie,
        steps=[("q_z^* from int q_z dA = F_z", c["peak"]), ("phi_cr = 2 mu q_z^*/(k a^2)", val),
               ("at the parameters of Figs. 1-2", sp.N(val.subs(FIG_PARAMS), 8))],
        checks=[
            ExactEqual("F_z = pi a b q_z^*/2 (exact integral over the ellipse)", c["peak"],
                       2 * Fz / (sp.pi * a * b)),
            ExactEqual("phi_cr = 4 mu F_z/(pi a^3 b k)", val, 4 * mu * Fz / (sp.pi * a ** 3 * b * k)),
            ExactEqual("slice eta: the pressure is the parabola (49) in xi with peak q_z^*(1 - eta^2/b^2) "
                       "and half-length a sqrt(1 - eta^2/b^2)",
                       slice_q.subs(x, half - xi),
                       peak_eta / half ** 2 * xi * (2 * half - xi)),
            ExactEqual("so its critical spin 2 mu peak/(k half^2) is phi_cr on every slice",
                       2 * mu * peak_eta / (k * half ** 2), phi_cr()),
        ])


# --------------------------------------------------------------------------
# kernels: the transient sliding solutions on the thin tyre with the parabola (49)
# --------------------------------------------------------------------------
U0 = sp.Function("U_y0", real=True)  # the IC as a function of xi, for the kernels


def _kernel_solution(case):
    """Global solution with the IC applied at max(xi - s, 0) (it vanishes at 0 by (48),
    q_z(0) = 0, and is used only where xi >= s)."""
    xi0 = sp.Max(xi - s, 0)
    if case == "lateral":
        pm, pp = sy * xi, sy * s + U0(xi0)
    elif case == "spin":
        pm, pp = paper_adhesion("spin")
        pp = pp.subs(u0(xi - s), U0(xi0))
    else:
        pm, pp = paper_adhesion("combined")
        pp = pp.subs(u0(xi - s), U0(xi0))
    ua = sp.Piecewise((pm, xi < s), (pp, True))
    return global_form(ua, parabola()), xi0


_KERNEL_DOC = {
    "lateral": ("pure lateral slip", "Eqs. (45)-(47), (44), (46)", "sliding.lateral_global"),
    "spin": ("pure spin", "Eqs. (45), (47), (50), (51)", "sliding.spin_global"),
    "combined": ("combined lateral slip and spin", "Eqs. (45), (47), (52), (53)", "sliding.combined_global"),
}


def _sliding_kernel(case):
    what, eqs, cid = _KERNEL_DOC[case]

    @kernel(f"sliding_u_{case}", claim=cid)
    def _k():
        u, xi0 = _kernel_solution(case)
        args = [Arg(xi, "xi", "distance from the leading edge (Eq. 37)", "m"),
                Arg(s, "s", "travelled distance since the slip step", "m")]
        if case in ("lateral", "combined"):
            args.append(Arg(sy, "sigma_y", "theoretical lateral slip", "-"))
        if case in ("spin", "combined"):
            args.append(Arg(phi, "phi", "spin", "1/m"))
        args += [Arg(a, "a", "semilength of the patch", "m"),
                 Arg(k, "k", "bristle stiffness per unit area", "N/m^3"),
                 Arg(mu, "mu", "friction coefficient", "-"),
                 Arg(qs, "qz_star", "maximum pressure q_z^* of the parabola (49)", "N/m^2")]
        conds = [Condition(sp.Gt(a, 0, evaluate=False), "a > 0 (semilength of the patch)", "49"),
                 Condition(sp.Gt(k, 0, evaluate=False), "k > 0 (bristle stiffness)", "8"),
                 Condition(sp.Gt(mu, 0, evaluate=False), "mu > 0 (friction coefficient)", "4"),
                 Condition(sp.Gt(qs, 0, evaluate=False), "q_z^* > 0 (maximum pressure)", "49"),
                 Condition(sp.And(sp.Ge(xi, 0), sp.Le(xi, 2 * a * (1 + sp.Float("1e-12")))),
                           "0 <= xi <= 2a (point of the patch; accepted up to xi = 2a (1 + 1e-12), a rounding margin)", "49"),
                 Condition(sp.Ge(s, 0, evaluate=False), "s >= 0 (travelled distance)", "41")]
        pc = phi_cr()
        if case == "spin":
            conds.append(Condition(sp.Le(sp.Abs(phi), pc * (1 + sp.Float("1e-12"))),
                                   "non-supercritical spin |phi| <= phi_cr = 2 mu q_z^*/(k a^2) "
                                   "(Lemmata B.3-B.5; accepted up to |phi| = phi_cr (1 + 1e-12), a "
                                   "rounding margin)", "50"))
        if case == "combined":
            conds.append(Condition(sp.Lt(sp.Abs(phi), pc),
                                   "subcritical spin |phi| < phi_cr = 2 mu q_z^*/(k a^2) "
                                   "(Lemmata B.6-B.7)", "52"))
        conds.append(Condition(
            sp.Le(k * sp.Abs(U0(xi0)), mu * parabola(xi0) * (1 + sp.Float("1e-9"))
                  + sp.Float("1e-12") * mu * qs),
            "admissible initial condition k |u_y0(xi - s)| <= mu q_z(xi - s) (accepted up to "
            "mu q_z(xi - s) (1 + 1e-9) + 1e-12 mu q_z^*, a rounding margin)", "48"))
        return KernelSpec(
            doc=f"Lateral bristle deflection u_y of the classic theory with limited friction after a "
                f"step to {what} at s = 0, {eqs}, on the thin tyre with the parabolic pressure (49), "
                f"starting from the admissible initial condition u_y0 (Eq. 48).",
            args=args, conditions=conds, domain=_kernels.sliding_u(case),
            callbacks=[Callback("ic", (U0,), ("xi",),
                                "initial lateral deflection u_y0 at distance xi from the leading "
                                "edge, in m; called at max(xi - s, 0) and must satisfy "
                                "k abs(u_y0) <= mu q_z (Eq. 48), hence vanish at xi = 0")],
            outputs=[Output("uy", u, "lateral deflection u_y", "m")])


for _c in ("lateral", "spin", "combined"):
    _sliding_kernel(_c)
