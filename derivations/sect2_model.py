"""Sect. 2 — the tyre-road contact equations.

The model objects of Sect. 2 live in :mod:`brushsym.symbolic.model`; this module
records which numbered equations they define and verifies the two facts of
Sects. 2–4 that the rest of brushsym builds on: the rotation matrices (21)
are the matrix exponentials of the camber and turn tensors, and the
micro-sliding velocity (1) becomes (38) in the classic theory written in the
local coordinates (37).
"""

import sympy as sp

from brushsym.symbolic import model as M
from brushsym.symbolic import symbols as S
from brushsym.verification.checks import ExactEqual
from brushsym.verification.claims import REGISTRY, ClaimBody, claim, definition, kernel
from brushsym.codegen.spec import Arg, Condition, KernelSpec, Output
from brushsym.derivations import _kernels

definition(["1"], section="2", title="Nondimensional micro-sliding velocity",
           where="brushsym.symbolic.model.micro_sliding_velocity",
           obj=lambda: M.micro_sliding_velocity(sp.Matrix([sp.Function("u_x")(S.x, S.y, S.s),
                                                            sp.Function("u_y")(S.x, S.y, S.s)])))
definition(["2a"], section="2", title="Tangential velocity field of the bristles",
           where="brushsym.symbolic.model.velocity_field", obj=M.velocity_field)
definition(["2b"], section="2", title="Spin tensor", where="brushsym.symbolic.model.spin_tensor", obj=M.spin_tensor)
definition(["2c"], section="2", title="Camber tensor", where="brushsym.symbolic.model.camber_tensor",
           obj=M.camber_tensor)
definition(["3a", "3b"], section="2", title="Camber and turn spin (phi_gamma = chi_gamma phi, "
                                            "phi_psi = chi_psi phi)", where="brushsym.symbolic.symbols")
definition(["4a", "4b"], section="2", title="Adhesion and sliding conditions (Amontons-Coulomb)",
           where="brushsym.symbolic.model.sliding_indicator")
definition(["5"], section="2", title="Sliding direction", where="brushsym.symbolic.model.micro_sliding_velocity")
definition(["6a", "6b"], section="2", title="Adhesion and sliding regions",
           where="brushsym.symbolic.model.sliding_indicator")
definition(["7"], section="2", title="Constitutive law q_t = K_t u_t", where="brushsym.symbolic.model.shear_stress")
definition(["8"], section="2", title="Tangential stiffness matrix", where="brushsym.symbolic.model.stiffness_matrix",
           obj=M.stiffness_matrix)
definition(["9a", "9b", "9c"], section="2.1", title="Leading, neutral and trailing edges",
           where="brushsym.symbolic.patches.PATCHES (flux checks)")
definition(["10"], section="2.1", title="BC: bristles enter undeformed",
           where="brushsym.symbolic.characteristics.TransportSystem.solve")
definition(["11"], section="2.1", title="IC: u_t(x, 0) = u_t0(x), with u_t0 = 0 on the initial leading edge L_0",
           where="brushsym.symbolic.characteristics.TransportSystem.solve")
definition(["12"], section="2.1", title="Implicit sliding-edge function",
           where="brushsym.symbolic.model.sliding_indicator")
definition(["13"], section="2.1", title="Sliding edge", where="brushsym.symbolic.model.sliding_indicator")
definition(["14"], section="2.1", title="BC from adhesion to sliding", where="brushsym.symbolic.model")
definition(["15"], section="3", title="PDE of the exact theory (vanishing sliding in (1))",
           where="brushsym.symbolic.model.exact_pde_residual")


def _rewrite_trig(e):
    return sp.simplify(sp.expand(e.rewrite(sp.cos)))


@claim("model.rotation_matrices", equations=["21a", "21b"], section="3.1",
       title="Rotation matrices are matrix exponentials",
       statement="R_phi_gamma(varsigma) = exp(A_phi_gamma varsigma) and "
                 "R_phi_psi(varsigma) = exp(A_phi_psi varsigma), with A as in (2b), (2c).",
       paper_tex=r"\mathbf{R}_{\varphi_{\gamma}}(\varsigma) \triangleq e^{\mathbf{A}_{\varphi_{\gamma}}"
                 r"\varsigma} = \begin{bmatrix} \cos(\varphi_{\gamma}\varsigma) & \sin(\varphi_{\gamma}"
                 r"\varsigma) \\ -\sin(\varphi_{\gamma}\varsigma) & \cos(\varphi_{\gamma}\varsigma) "
                 r"\end{bmatrix}, \qquad \mathbf{R}_{\varphi_{\psi}}(\varsigma) \triangleq "
                 r"e^{\mathbf{A}_{\varphi_{\psi}}\varsigma} = \begin{bmatrix} \cos(\varphi_{\psi}\varsigma)"
                 r" & -\sin(\varphi_{\psi}\varsigma) \\ \sin(\varphi_{\psi}\varsigma) & "
                 r"\cos(\varphi_{\psi}\varsigma) \end{bmatrix}")
def _rotations():
    e_g = (M.camber_tensor() * S.varsigma).exp()
    e_p = (M.turn_tensor() * S.varsigma).exp()
    return ClaimBody(
        paper=[M.rotation_camber(), M.rotation_turn()], derived=[e_g, e_p],
        steps=[("exp(A_phi_gamma varsigma), by SymPy", e_g), ("exp(A_phi_psi varsigma)", e_p)],
        checks=[],
        tie=lambda P: [ExactEqual("exp(A_phi_gamma varsigma) = (21a)", e_g, P[0],
                                  extra_strategies=[("rewrite cos", _rewrite_trig)]),
                       ExactEqual("exp(A_phi_psi varsigma) = (21b)", e_p, P[1],
                                  extra_strategies=[("rewrite cos", _rewrite_trig)])])


@claim("model.exact_pde", equations=["15", "1"], section="3",
       title="Vanishing micro-sliding (1) is the PDE (15) of the exact theory",
       statement="With the exact velocity field (2a), the camber spin phi_gamma = chi_gamma phi and "
                 "chi_gamma + chi_psi = 1 (Sect. 2), the micro-sliding velocity (1) of brushsym.symbolic.model, "
                 "set to zero, is the PDE (15) as printed, written out component by component.",
       paper_tex=r"\frac{\partial \boldsymbol{u}_{\boldsymbol{t}}}{\partial s} + \left(\bar{\boldsymbol{v}}"
                 r"_{\boldsymbol{t}} \cdot \nabla_{\boldsymbol{t}}\right) \boldsymbol{u}_{\boldsymbol{t}} = "
                 r"\boldsymbol{\sigma} + \mathbf{A}_{\varphi} \left(\boldsymbol{x} + \chi_{\psi}"
                 r"\boldsymbol{u}_{\boldsymbol{t}}\right)")
def _exact_pde():
    x, y, s = S.x, S.y, S.s
    ux, uy = sp.Function("u_x")(x, y, s), sp.Function("u_y")(x, y, s)
    u = sp.Matrix([ux, uy])
    derived = M.exact_pde_residual(u)
    # (15) written out: v_t = -e_x + A_phi_gamma x = (-1 + phi_gamma y, -phi_gamma x), phi_gamma =
    # chi_gamma phi with chi_gamma = 1 - chi_psi; A_phi (x + chi_psi u) = phi (-(y + chi_psi u_y), x + chi_psi u_x)
    pg = (1 - S.chi_psi) * S.phi
    vx, vy = -1 + pg * y, -pg * x
    rhs = sp.Matrix([S.sigma_x - S.phi * (y + S.chi_psi * uy), S.sigma_y + S.phi * (x + S.chi_psi * ux)])
    lhs = u.diff(s) + vx * u.diff(x) + vy * u.diff(y)
    paper = lhs - rhs
    return ClaimBody(paper=paper, derived=derived,
                     steps=[("(1) of brushsym.symbolic.model with the exact field (2a), chi_gamma = 1 - chi_psi", derived),
                            ("(15) as printed, left minus right side, written out", paper)],
                     checks=[],
                     tie=lambda P: [ExactEqual("(1) with v_s = 0 is (15): the residuals agree component by "
                                               "component", derived, P)])


@claim("classic.micro_sliding_local", equations=["38", "1", "37"], section="4.1",
       title="Micro-sliding velocity of the classic theory in local coordinates",
       statement="With v_t = -e_x and chi_psi = 0, Eq. (1) written in the coordinates (37) "
                 "is Eq. (38).",
       paper_tex=r"\bar{\boldsymbol{v}}_{\mathrm{s}}(\boldsymbol{\xi},s) = -\boldsymbol{\sigma}(s) - "
                 r"\mathbf{A}_{\varphi}(s) \begin{bmatrix} x_{\mathscr{L}}(\eta) - \xi \\ \eta "
                 r"\end{bmatrix} + \frac{\partial \boldsymbol{u}_{\boldsymbol{t}}(\boldsymbol{\xi},s)}"
                 r"{\partial s} + \frac{\partial \boldsymbol{u}_{\boldsymbol{t}}(\boldsymbol{\xi},s)}"
                 r"{\partial \xi}")
def _micro_sliding_local():
    xi, eta, s, x, y = S.xi, S.eta, S.s, S.x, S.y
    Ux, Uy = sp.Function("u_x"), sp.Function("u_y")
    xL = S.x_L
    # u in patch coordinates, through the change of variables (37)
    w = sp.Matrix([Ux(xL(y) - x, y, s), Uy(xL(y) - x, y, s)])
    vs = M.micro_sliding_velocity(w, vbar=M.classic_velocity_field(), chi_psi=0)
    derived = vs.subs({x: xL(eta) - xi, y: eta}, simultaneous=True).doit()
    u = sp.Matrix([Ux(xi, eta, s), Uy(xi, eta, s)])
    paper = (-S.sigma - M.spin_tensor() * sp.Matrix([xL(eta) - xi, eta]) + u.diff(s) + u.diff(xi))
    return ClaimBody(paper=paper, derived=derived,
                     steps=[("Eq. (1) with v_t = -e_x, chi_psi = 0, u = U(x_L(y) - x, y, s)", vs),
                            ("in the local coordinates (37)", derived)],
                     tie=lambda P: [ExactEqual("(1) under (37) equals (38)", derived, P)],
                     checks=[ExactEqual("(38) with v_s = 0 is the PDE (39) used by the derivations "
                                        "(brushsym.symbolic.model.classic_rhs_xi)", derived,
                                        u.diff(s) + u.diff(xi) - M.classic_rhs_xi())])


def _printed_stiffness():
    """The stiffness matrix (8) as printed: k_xy in the first row, k_yx in the second."""
    return sp.Matrix([[S.kxx, S.kxy], [S.kyx, S.kyy]])


@claim("model.constitutive_law", equations=["7", "8", "14"], section="2",
       title="Constitutive law with a general stiffness matrix",
       statement="For a general K_t of (8) (four independent entries, k_xy != k_yx allowed; positive "
                 "definite, i.e. u.K_t u > 0 for u != 0): q_t = K_t u_t of (7) reads "
                 "q_x = k_xx u_x + k_xy u_y, q_y = k_yx u_x + k_yy u_y, so k_ij is the stress along e_i of a "
                 "unit deflection along e_j; solving the sliding condition (4b) q_t = mu q_z s_t for u_t "
                 "gives the deflection K_t^-1 mu q_z s_t of the BC (14); and det K_t = det K_sym + w^2 > 0 "
                 "(K_sym the symmetric part, positive definite; w = (k_xy - k_yx)/2), so q_t = 0 iff "
                 "u_t = 0, as the BC (10) states.",
       paper_tex=r"\boldsymbol{q_t}(\boldsymbol{x}, s) = \mathbf{K_t} \boldsymbol{u_t}(\boldsymbol{x}, s),"
                 r" \qquad \mathbf{K}_{t} = \begin{bmatrix} k_{xx} & k_{xy} \\ k_{yx} & k_{yy} "
                 r"\end{bmatrix}")
def _constitutive_law():
    ux, uy, sx_, sy_ = sp.symbols("u_x u_y s_x s_y", real=True)
    qz = sp.Symbol("q_z", positive=True)
    u, shat = sp.Matrix([ux, uy]), sp.Matrix([sx_, sy_])
    kxx, kxy, kyx, kyy = S.kxx, S.kxy, S.kyx, S.kyy
    K = M.stiffness_matrix()
    q = M.shear_stress(u, K)
    # (7) with the matrix (8) as printed, written out component by component
    paper = sp.Matrix([kxx * ux + kxy * uy, kyx * ux + kyy * uy])
    # the stiffness seen by unit deflections: column j is q_t for u_t = e_j
    response = sp.Matrix.hstack(M.shear_stress(sp.Matrix([1, 0]), K), M.shear_stress(sp.Matrix([0, 1]), K))
    # (4b) with (7), solved for u_t: the deflection on the sliding edge of the BC (14)
    sol = sp.solve(list(q - S.mu * qz * shat), [ux, uy], dict=True)
    u_s = sp.Matrix([sol[0][ux], sol[0][uy]]) if len(sol) == 1 else sp.Matrix([sp.nan, sp.nan])
    det8 = kxx * kyy - kxy * kyx
    inv8 = sp.Matrix([[kyy, -kxy], [-kyx, kxx]]) / det8  # the inverse of the printed (8), by hand
    paper14 = inv8 * S.mu * qz * shat
    bc14 = M.sliding_deflection(qz, shat, K)
    # (10): q_t = 0 iff u_t = 0; the Jacobian of q_t(u_t) is K_t, its determinant positive
    jac = q.jacobian([ux, uy])
    w = (kxy - kyx) / 2
    k_sym = (kxy + kyx) / 2
    det_split = (kxx * kyy - k_sym ** 2) + w ** 2
    work = (u.T * q)[0]
    work_sym = kxx * ux ** 2 + 2 * k_sym * ux * uy + kyy * uy ** 2
    return ClaimBody(
        paper=paper, derived=q,
        steps=[("q_t = K_t u_t, Eq. (7), with K_t of Eq. (8)", q),
               ("columns: q_t for u_t = e_x and u_t = e_y", response),
               ("(4b) with (7), solved for u_t", u_s),
               ("det dq_t/du_t", sp.factor(jac.det()))],
        tie=lambda P: [ExactEqual("(7) with (8) as printed: q_x = k_xx u_x + k_xy u_y, "
                                  "q_y = k_yx u_x + k_yy u_y", q, P)],
        checks=[ExactEqual("k_ij = e_i . q_t(u_t = e_j): the responses to unit deflections assemble to (8) "
                           "as printed (k_xy couples u_y into q_x, k_yx u_x into q_y)",
                           response, _printed_stiffness()),
                ExactEqual("(4b) q_t = mu q_z s_t with (7), solved for u_t, is the deflection "
                           "K_t^-1 mu q_z s_t of the BC (14) (brushsym.symbolic.model.sliding_deflection)", u_s, bc14),
                ExactEqual("(14) as implemented = the printed (8) inverted by hand, "
                           "[[k_yy, -k_xy], [-k_yx, k_xx]]/det K_t, times mu q_z s_t", bc14, paper14),
                ExactEqual("det dq_t/du_t = det K_sym + ((k_xy - k_yx)/2)^2: positive for a positive "
                           "definite K_t, so q_t = K_t u_t = 0 iff u_t = 0 (BC 10)", jac.det(), det_split),
                ExactEqual("u_t . q_t = u_t . K_sym u_t: positive definiteness of K_t concerns its "
                           "symmetric part only, so k_xy != k_yx is allowed", work, work_sym)])


@claim("model.sliding_indicator", equations=["12", "7"], section="2.1",
       title="Sliding-edge function for an isotropic bristle",
       statement="With K_t = k I (Sect. 4), gamma_S of (12) is k ||u_t|| - mu q_z, so the "
                 "friction bound of (4a) reads gamma_S <= 0. For a general K_t of (8) (k_xy != k_yx "
                 "allowed), gamma_S = sqrt((k_xx u_x + k_xy u_y)^2 + (k_yx u_x + k_yy u_y)^2) - mu q_z.")
def _sliding_indicator():
    ux, uy, qz = sp.symbols("u_x u_y q_z", real=True)
    u = sp.Matrix([ux, uy])
    derived = M.sliding_indicator(u, qz, K=M.stiffness_matrix(isotropic=True))
    paper = S.k * sp.sqrt(ux ** 2 + uy ** 2) - S.mu * qz
    general = M.sliding_indicator(u, qz, K=M.stiffness_matrix())
    general_paper = sp.sqrt((S.kxx * ux + S.kxy * uy) ** 2 + (S.kyx * ux + S.kyy * uy) ** 2) - S.mu * qz
    return ClaimBody(paper=paper, derived=derived, extra={"symbols": (ux, uy, qz)},
                     checks=[ExactEqual("general K_t of (8): ||K_t u_t|| - mu q_z with q_t of (7) as printed",
                                        general, general_paper)],
                     tie=lambda P: [ExactEqual("||K u|| - mu q_z = k ||u|| - mu q_z for K = k I",
                                               derived, P)])


@kernel("sliding_indicator", claim="model.sliding_indicator")
def _sliding_indicator_kernel():
    body = REGISTRY.get("model.sliding_indicator").body()
    ux, uy, qz = body.extra["symbols"]
    return KernelSpec(
        doc="Sliding-edge function gamma_S = k ||u_t|| - mu q_z of Eq. (12) for an isotropic bristle "
            "(K_t = k I): the bristle may adhere (Eq. 4a) where gamma_S <= 0.",
        args=[Arg(ux, "ux", "longitudinal bristle deflection", "m"),
              Arg(uy, "uy", "lateral bristle deflection", "m"),
              Arg(qz, "qz", "vertical pressure", "N/m^2"),
              Arg(S.k, "k", "bristle stiffness per unit area", "N/m^3"),
              Arg(S.mu, "mu", "friction coefficient", "-")],
        conditions=[Condition(sp.Gt(S.k, 0, evaluate=False), "k > 0 (bristle stiffness, K_t positive definite)", "8"),
                    Condition(sp.Gt(S.mu, 0, evaluate=False), "mu > 0 (friction coefficient)", "4"),
                    Condition(qz >= 0, "q_z >= 0 (contact pressure)", "4")],
        domain=_kernels.SLIDING_INDICATOR,
        outputs=[Output("gamma_S", body.derived, "sliding-edge function", "N/m^2")])
