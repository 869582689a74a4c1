"""Steady state with limited friction — the law on the friction bound and the closed-form brush model.

The numerical solver :mod:`brushsym.solvers.friction` (Figs. 1–2 of Sect. 3.3) integrates, where a bristle
slides, a differential law for the sliding direction that follows from the micro-sliding velocity
(1) and the sliding conditions (4b), (5), (14); the first claim derives it. The second derives the
closed-form brush model with the parabolic pressure (49) for pure and combined translational slip,
from the sliding law of the first, the literature result used to validate the solver (Pacejka, *Tire
and Vehicle Dynamics*, 3rd ed., Sect. 3.2).
"""

import sympy as sp

from brushsym.symbolic import symbols as S
from brushsym.symbolic.calculus import trig_reduce
from brushsym.verification.checks import ExactEqual
from brushsym.verification.claims import REGISTRY, ClaimBody, claim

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


#: direction of the translational slip, sigma = |sigma| (cos psi, sin psi)
psi = sp.Symbol("psi", real=True)
#: L = theta |sigma| of the brush model
L_brush = sp.Symbol("L", nonnegative=True)
Fz_brush = sp.Symbol("F_z", positive=True)


@claim("friction.brush_parabolic", equations=["43", "49"], section="4.1",
       title="Closed-form brush model with parabolic pressure, pure and combined translational slip",
       statement="Classic theory, rectangle of width 2b, isotropic k, parabolic pressure (49) with "
                 "q_z^* = 3 F_z/(8ab), phi = 0, translational slip sigma = |sigma| (cos psi, sin psi) in any "
                 "direction. Adhesion u = sigma xi holds up to xi_s = 2a(1 - L), L = theta |sigma|, "
                 "theta = 4 k a^2 b/(3 mu F_z). Beyond it the sliding law (claim friction.sliding_law) keeps "
                 "the direction of the slip, s = sigma/|sigma|, with lambda >= 0 up to the trailing edge (no "
                 "re-adhesion). Then F = mu F_z (3L - 3L^2 + L^3) sigma/|sigma| and "
                 "M_z = -mu F_z a L (1 - L)^3 sin psi for 0 <= L <= 1; for L >= 1 every bristle slides from "
                 "the leading edge, F = mu F_z sigma/|sigma|, M_z = 0, the values at L = 1 (Pacejka's form "
                 "with c_p = 2bk).")
def _brush():
    xi, y = sp.symbols("xi y", real=True)
    L = L_brush
    a, b, k, mu, Fz = S.a, S.b, S.k, S.mu, Fz_brush
    q = 3 * Fz / (8 * a * b) * xi * (2 * a - xi) / a ** 2  # (49) with q* = 3 Fz/(8ab), xi = a - x
    sg = L * 3 * mu * Fz / (4 * k * a ** 2 * b)  # |sigma| = L/theta
    e = sp.Matrix([sp.cos(psi), sp.sin(psi)])
    sigma = sg * e
    # adhesion from u = 0 at the leading edge: du/dxi = f = sigma (phi = 0), so u = sigma xi
    u_adh = sigma * xi
    adh_residual = u_adh.diff(xi) - sigma
    # sliding onset: k |u| = k |sigma| xi = mu q_z
    onset = sp.solve(sp.Eq(k * sg * xi, mu * q), xi)
    xs = [r for r in onset if r != 0][0]
    # the sliding law of claim friction.sliding_law with K = k I, f = sigma, along xi (= varsigma here):
    # the direction at onset is that of u = sigma xi (continuity (14)), theta = psi; the law's
    # theta' vanishes there for every xi, so theta = psi is its solution (unique: the law is
    # Lipschitz in theta where q_z > 0)
    law = REGISTRY.get("friction.sliding_law").body()
    iso = {kxx: k, kyy: k, kxy: 0, fx: sigma[0], fy: sigma[1]}
    q_vs = q.subs(xi, vs)
    th_rate = law.derived[1].subs(iso).subs(qz, q_vs).doit().subs(theta, psi)
    lam_slide = law.derived[0].subs(iso).subs(qz, q_vs).doit().subs(theta, psi).subs(vs, xi)
    lam_form = 3 * mu * Fz * ((xi - xs) + a * (1 - L)) / (4 * k * a ** 3 * b)
    # shear stress: k u in adhesion, mu q_z s on the bound
    F = [2 * b * (sp.integrate(k * u_adh[i], (xi, 0, xs)) + sp.integrate(mu * q * e[i], (xi, xs, 2 * a)))
         for i in range(2)]
    # M_z = int int (x q_y - y q_x) dx dy, x = a - xi; the y q_x term integrates to zero over |y| <= b
    qx_adh, qy_adh = k * u_adh[0], k * u_adh[1]
    qx_sl, qy_sl = mu * q * e[0], mu * q * e[1]
    Mz = sp.integrate(sp.integrate((a - xi) * qy_adh - y * qx_adh, (xi, 0, xs))
                      + sp.integrate((a - xi) * qy_sl - y * qx_sl, (xi, xs, 2 * a)), (y, -b, b))
    load = 2 * b * sp.integrate(q, (xi, 0, 2 * a))
    M_full = sp.integrate(sp.integrate((a - xi) * qy_sl - y * qx_sl, (xi, 0, 2 * a)), (y, -b, b))
    F_full = [2 * b * sp.integrate(mu * q * e[i], (xi, 0, 2 * a)) for i in range(2)]
    G = 3 * L - 3 * L ** 2 + L ** 3
    Fx_lit, Fy_lit = mu * Fz * G * sp.cos(psi), mu * Fz * G * sp.sin(psi)
    Mz_lit = -mu * Fz * a * L * (1 - L) ** 3 * sp.sin(psi)
    derived = [sp.factor(F[0]), sp.factor(F[1]), sp.factor(Mz)]
    return ClaimBody(
        paper=[Fx_lit, Fy_lit, Mz_lit], derived=derived,
        tie=lambda P: [
            ExactEqual("F_x = mu F_z (3L - 3L^2 + L^3) cos psi", F[0], P[0]),
            ExactEqual("F_y = mu F_z (3L - 3L^2 + L^3) sin psi", F[1], P[1]),
            ExactEqual("M_z = -mu F_z a L (1 - L)^3 sin psi", Mz, P[2]),
            ExactEqual("L >= 1 (all sliding): F = mu F_z (cos psi, sin psi), the value at L = 1",
                       sp.Matrix(F_full), sp.Matrix([P[0], P[1]]).subs(L, 1)),
            ExactEqual("L >= 1 (all sliding): M_z = 0, the value at L = 1", M_full, P[2].subs(L, 1))],
        steps=[("parabolic pressure (49), q* = 3Fz/(8ab)", q),
               ("slip sigma = |sigma| (cos psi, sin psi), |sigma| = L/theta", sigma),
               ("adhesion from the leading edge, du/dxi = sigma", u_adh),
               ("sliding onset xi_s: k |sigma| xi = mu q_z", xs),
               ("rate of the sliding direction (friction.sliding_law, K = k I, f = sigma) at theta = psi",
                sp.simplify(th_rate)),
               ("lambda on the bound at theta = psi", sp.factor(lam_slide)),
               ("F_x, F_y = 2b [int_0^xi_s k u + int_xi_s^2a mu q_z s]", [derived[0], derived[1]]),
               ("M_z = int int (x q_y - y q_x), x = a - xi", derived[2])],
        checks=[ExactEqual("load of the pressure = F_z", load, Fz),
                ExactEqual("adhesion u = sigma xi solves du/dxi = sigma", adh_residual, sp.zeros(2, 1)),
                ExactEqual("sliding onset xi_s = 2a(1 - L)", xs, 2 * a * (1 - L)),
                ExactEqual("the sliding law keeps theta = psi: theta' = 0 there", th_rate, 0),
                ExactEqual("lambda = 3 mu F_z ((xi - xi_s) + a (1 - L))/(4 k a^3 b) >= 0 on [xi_s, 2a]: "
                           "no re-adhesion", lam_slide, lam_form),
                ])
