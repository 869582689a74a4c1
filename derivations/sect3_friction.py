"""Steady state with limited friction — the law on the friction bound and the closed-form brush model.

The numerical solver :mod:`brushsym.friction` (Figs. 1–2 of Sect. 3.3) integrates, where a bristle
slides, a differential law for the sliding direction that follows from the micro-sliding velocity
(1) and the sliding conditions (4b), (5), (14); the first claim derives it. The second derives the
closed-form brush model with the parabolic pressure (49) for translational slip, the literature
result used to validate the solver (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., Sect. 3.2).
"""

import sympy as sp

from brushsym import symbols as S
from brushsym.calculus import trig_reduce
from brushsym.checks import ExactEqual
from brushsym.claims import ClaimBody, claim

vs = S.varsigma
theta = sp.Function("theta", real=True)(vs)  # angle of the sliding direction s_t
qz = sp.Function("q_z", positive=True)(vs)  # pressure along the characteristic
lam = sp.Symbol("lambda", real=True)  # micro-sliding speed |v_s|
fx, fy = sp.symbols("f_x f_y", real=True)  # sigma + A_phi (x + chi_psi u_t) at the point
kxx, kxy, kyy = sp.symbols("k_xx k_xy k_yy", real=True)


#: polynomial identities in cos(theta), sin(theta): reduce modulo cos^2 + sin^2 = 1
_TRIG = (("expand", sp.expand), ("trig_reduce", trig_reduce))


def _sdir():
    return sp.Matrix([sp.cos(theta), sp.sin(theta)]), sp.Matrix([-sp.sin(theta), sp.cos(theta)])


@claim("friction.sliding_law", equations=["1", "4b", "5", "14"], section="2",
       title="Law of the sliding direction on the friction bound (steady state)",
       statement="In steady state, along a characteristic, (1) reads v_s = du/dvarsigma - f with "
                 "f = sigma + A_phi (x + chi_psi u). On the bound (4b), K u = mu q_z s with s = "
                 "(cos theta, sin theta) and, by (5), v_s = -lambda s with lambda = |v_s|. Then "
                 "lambda = (s.K f - mu q_z')/(s.K s) and theta' = s_perp.(K f - lambda K s)/(mu q_z), "
                 "for any symmetric K. The adhesion solution from the same state leaves the bound, "
                 "d/dvarsigma(|K u|^2 - mu^2 q_z^2) > 0, exactly when lambda > 0 (s.K s > 0). "
                 "For K = k I: theta' = k s_perp.f/(mu q_z).")
def _sliding_law():
    K = sp.Matrix([[kxx, kxy], [kxy, kyy]])
    f = sp.Matrix([fx, fy])
    s, sp_ = _sdir()
    th1 = sp.Symbol("theta'", real=True)
    # u on the bound (4b): u = mu q_z K^-1 s; its derivative along the characteristic
    w = S.mu * qz * s  # K u
    dw = w.diff(vs).subs(sp.Derivative(theta, vs), th1)
    # sliding law from (1), (5): du/dvarsigma = f - lambda s, i.e. K^-1 dw = f - lambda s
    eqs = list(dw - K * (f - lam * s))
    Mx, rhs = sp.linear_eq_to_matrix(eqs, [th1, lam])
    det = sp.factor(trig_reduce(Mx.det()))
    adj = Mx.adjugate()
    sol = {th1: (adj.row(0) * rhs)[0] / det, lam: (adj.row(1) * rhs)[0] / det}
    lam_formula = ((s.T * K * f)[0] - S.mu * qz.diff(vs)) / (s.T * K * s)[0]
    th_formula = (sp_.T * (K * f - lam_formula * K * s))[0] / (S.mu * qz)
    # adhesion rate at the same state: du = f, so d/dvarsigma |K u|^2 - mu^2 q_z^2
    g_adh = 2 * (w.T * K * f)[0] - 2 * S.mu ** 2 * qz * qz.diff(vs)
    g_sign = 2 * S.mu * qz * (s.T * K * s)[0] * lam_formula
    # isotropic
    th_iso = th_formula.subs({kxx: S.k, kyy: S.k, kxy: 0})
    th_iso_paper = S.k * (sp_.T * f)[0] / (S.mu * qz)
    # s.K s > 0 for a positive definite K: with k_xx > 0 and det K > 0
    c, d = sp.symbols("c d", real=True)
    quad = (sp.Matrix([c, d]).T * K * sp.Matrix([c, d]))[0]
    return ClaimBody(
        paper=None, derived=[sol[lam], sol[th1]],
        steps=[("K u on the bound (4b), s = (cos theta, sin theta)", w),
               ("determinant of the linear system for (theta', lambda): -mu q_z (s.K s)", det),
               ("d(K u)/dvarsigma", dw),
               ("(1), (5): K^-1 d(K u)/dvarsigma = f - lambda s, solved for lambda", sol[lam]),
               ("and for theta'", sp.simplify(sol[th1])),
               ("adhesion rate of |K u|^2 - mu^2 q_z^2 at the bound", g_adh)],
        checks=[ExactEqual("determinant = -mu q_z (s.K s), nonzero on the bound", det,
                           -S.mu * qz * (s.T * K * s)[0]),
                ExactEqual("lambda = (s.K f - mu q_z')/(s.K s)", sol[lam], lam_formula, strategies=_TRIG),
                ExactEqual("theta' = s_perp.(K f - lambda K s)/(mu q_z)", sol[th1], th_formula,
                           strategies=_TRIG),
                ExactEqual("adhesion rate of the bound function = 2 mu q_z (s.K s) lambda", g_adh, g_sign),
                ExactEqual("isotropic K: theta' = k s_perp.f/(mu q_z)", th_iso, th_iso_paper),
                ExactEqual("k_xx (c, d).K(c, d) = (k_xx c + k_xy d)^2 + det(K) d^2: positive for K positive "
                           "definite (k_xx > 0, det K > 0), so lambda has the sign of the adhesion rate",
                           kxx * quad, (kxx * c + kxy * d) ** 2 + (kxx * kyy - kxy ** 2) * d ** 2)])


@claim("friction.brush_parabolic", equations=["43", "49"], section="4.1",
       title="Closed-form brush model with parabolic pressure, translational slip (literature)",
       statement="Classic theory, rectangle of width 2b, isotropic k, parabolic pressure (49) with "
                 "q_z^* = 3 F_z/(8ab), slip sigma with sigma_x = 0 and phi = 0. Adhesion u = sigma xi "
                 "holds up to xi_s = 2a(1 - L), L = theta sigma, theta = 4 k a^2 b/(3 mu F_z). Beyond it "
                 "the bristle slides along the slip. Then F_y = mu F_z (3L - 3L^2 + L^3) and "
                 "M_z = -mu F_z a L (1 - L)^3 for 0 <= L <= 1 (Pacejka's form with c_p = 2bk).")
def _brush():
    xi, L = sp.symbols("xi L", positive=True)
    a, b, k, mu, Fz = S.a, S.b, S.k, S.mu, sp.Symbol("F_z", positive=True)
    q = 3 * Fz / (8 * a * b) * xi * (2 * a - xi) / a ** 2  # (49) with q* = 3 Fz/(8ab)
    sig = L * 3 * mu * Fz / (4 * k * a ** 2 * b)  # sigma = L/theta
    # sliding onset: k sigma xi = mu q_z
    onset = sp.solve(sp.Eq(k * sig * xi, mu * q), xi)
    xs = [r for r in onset if r != 0][0]
    Fy = 2 * b * (sp.integrate(k * sig * xi, (xi, 0, xs)) + sp.integrate(mu * q, (xi, xs, 2 * a)))
    Mz = 2 * b * (sp.integrate((a - xi) * k * sig * xi, (xi, 0, xs)) + sp.integrate((a - xi) * mu * q, (xi, xs, 2 * a)))
    load = 2 * b * sp.integrate(q, (xi, 0, 2 * a))
    Fy_lit = mu * Fz * (3 * L - 3 * L ** 2 + L ** 3)
    Mz_lit = -mu * Fz * a * L * (1 - L) ** 3
    return ClaimBody(
        paper=[Fy_lit, Mz_lit], derived=[sp.factor(Fy), sp.factor(Mz)],
        steps=[("parabolic pressure (49), q* = 3Fz/(8ab)", q), ("sliding onset xi_s", xs),
               ("F_y = 2b [int_0^xi_s k sigma xi + int_xi_s^2a mu q_z]", sp.factor(Fy)),
               ("M_z = 2b int (a - xi) q_y dxi", sp.factor(Mz))],
        checks=[ExactEqual("load of the pressure = F_z", load, Fz),
                ExactEqual("sliding onset xi_s = 2a(1 - L)", xs, 2 * a * (1 - L)),
                ExactEqual("F_y = mu F_z (3L - 3L^2 + L^3)", Fy, Fy_lit),
                ExactEqual("M_z = -mu F_z a L (1 - L)^3", Mz, Mz_lit)])
