"""Sect. 3 — the exact theory for large camber angles.

Under vanishing sliding (Assumption 3.1) the bristle deflection obeys the PDE
(15), a transport equation whose velocity field (2a) rotates the bristles
about the cambering centre and whose right-hand side couples the two
deflection components through the turn spin.  Its characteristics (16) are
linear ODEs; their integral solution (17) is written with the transition
matrices (18).

This module

* proves the properties of the transition matrices (18) and that (17) solves
  (16) for slips, spins and turn ratio that vary with the travelled distance
  (given as arbitrary functions);
* for constant slips derives the characteristics (20) from the matrix
  exponentials (21), the cambering centre (22) and the particular solution
  (23)-(25) by undetermined coefficients, and shows that (17) reduces to (20);
* proves that the characteristic projections are circles about the cambering
  centre (26a) because the velocity field is solenoidal (footnote 13), and that
  (26b) is the distance travelled along the characteristic;
* derives the steady-state solution (27)-(28) from (20) and the BC (10), the
  travelling edge (29)-(30), (35), the transient solution (33)-(34) from the IC
  (11), and continuity on the travelling edge (36);
* rewrites (27) and (33) in a form free of the paper's 1/phi_psi and
  1/phi_gamma singularities (used by the generated evaluators) and proves it
  equal to the paper's form.

Throughout, phi = phi_gamma + phi_psi (the camber and turn ratios add up to
one, Sect. 2).
"""

from functools import cache

import sympy as sp

from brushsym.symbolic import model as M
from brushsym.symbolic import symbols as S
from brushsym.symbolic.calculus import integrals_to_antiderivative, merge_integrals, trig_reduce
from brushsym.verification.checks import ExactEqual, ExactSign, ExactZero
from brushsym.verification.claims import ClaimBody, claim, definition

x, y, s, vs = S.x, S.y, S.s, S.varsigma
pg, pp = S.phi_gamma, S.phi_psi
sx, sy = S.sigma_x, S.sigma_y
X = sp.Matrix([x, y])
EX = sp.Matrix([1, 0])
Sigma = sp.Symbol("Sigma", real=True)  # the characteristic time of a point (28a)
s0 = sp.Symbol("s_0", real=True)  # s_0(rho): distance at which the characteristic starts
x0v = sp.Matrix(sp.symbols("x_0 y_0", real=True))  # start point x_0(rho)
zeta0 = sp.Matrix(sp.symbols("zeta_x0 zeta_y0", real=True))

definition(["16a", "16b", "16c"], section="3", title="Characteristic system of (15)",
           where="brushsym.derivations.sect3_exact.characteristic_system")
definition(["19"], section="3", title="Noncharacteristic condition det J(rho, 0) != 0, inf",
           where="brushsym.derivations.appB_noncharacteristic")


def exact_residual(u, phi_gamma=pg, phi_psi=pp, sigma=S.sigma):
    """Residual of the PDE (15), i.e. the micro-sliding velocity (1) with the
    exact velocity field (2a) and phi = phi_gamma + phi_psi."""
    phi = phi_gamma + phi_psi
    return M.micro_sliding_velocity(u, sigma=sigma, phi=phi, chi_psi=phi_psi / phi,
                                    vbar=M.velocity_field(X, phi_gamma))


def characteristic_system():
    """The right-hand sides of (16b), (16c) for constant slips: d x / d varsigma
    and d zeta / d varsigma as functions of (x, zeta)."""
    zeta = sp.Matrix(sp.symbols("zeta_x zeta_y", real=True))
    return (M.velocity_field(X, pg),
            M.turn_tensor(pp) * zeta + S.sigma + M.spin_tensor(pg + pp) * X, zeta)


# --------------------------------------------------------------------------
# (16)-(18): slips varying with the travelled distance
# --------------------------------------------------------------------------
_t = sp.Symbol("t", real=True)  # integration variable varsigma'
_u = sp.Symbol("varsigma_m", real=True)  # an intermediate varsigma
_vt = sp.Symbol("varsigma_t", real=True)  # varsigma tilde
phig_f = sp.Function("varphi_gamma", real=True)  # phi_gamma(s)
phi_f = sp.Function("varphi", real=True)  # phi(s)
chipsi_f = sp.Function("chi_psi", real=True)  # chi_psi(s)
sx_f, sy_f = sp.Function("sigma_x", real=True), sp.Function("sigma_y", real=True)
G_gamma = sp.Function("G_gamma", real=True)  # an antiderivative of phi_gamma(s)


def _phipsi_f(z):
    return chipsi_f(z) * phi_f(z)


_tau = sp.Symbol("tau", real=True)  # variable of the integrals of the spins in (18)


def Phi_gamma(a_, b_):
    """(18a) with phi_gamma(s) an arbitrary function."""
    return M.transition_camber(phig_f, a_, b_, s0, dummy=_tau)


def Phi_psi(a_, b_):
    """(18b) with phi_psi(s) = chi_psi(s) phi(s) arbitrary functions."""
    return M.transition_turn(_phipsi_f, a_, b_, s0, dummy=_tau)


phipsi_f = sp.Function("varphi_psi", real=True)  # phi_psi(s) as one function


def _Phi_psi_generic(a_, b_):
    return M.transition_turn(phipsi_f, a_, b_, s0, dummy=_tau)


def _integral(vec, var, lo, hi):
    return vec.applyfunc(lambda e: sp.Integral(e, (var, lo, hi)))


@claim("exact.transition_matrices", equations=["18a", "18b"], section="3",
       title="Transition matrices of the characteristic system",
       statement="For spins varying with the travelled distance, the matrices (18) are the "
                 "transition matrices of d x/d varsigma = A_phi_gamma(s) x and d zeta/d varsigma = "
                 "A_phi_psi(s) zeta: Phi(varsigma, varsigma) = I, d Phi(varsigma, tilde varsigma)/"
                 "d varsigma = A(varsigma + s_0) Phi(varsigma, tilde varsigma), and "
                 "Phi(varsigma, varsigma') Phi(varsigma', tilde varsigma) = Phi(varsigma, tilde varsigma).",
       paper_tex=r"\boldsymbol{\Phi}_{\varphi_{\gamma}}(\varsigma,\tilde{\varsigma}) = \mathrm{e}^{\int_"
                 r"{\tilde\varsigma}^{\varsigma} \mathbf{A}_{\varphi_{\gamma}}(\varsigma'+s_{0}(\boldsymbol"
                 r"{\rho}))\,\mathrm{d}\varsigma'}, \qquad \boldsymbol\Phi_{\varphi_{\psi}}(\varsigma,"
                 r"\tilde{\varsigma}) = \mathrm{e}^{\int_{\tilde{\varsigma}}^{\varsigma} \mathbf{A}_{"
                 r"\varphi_{\psi}}(\varsigma'+s_{0}(\boldsymbol{\rho}))\,\mathrm{d}\varsigma'}")
def _transition():
    Ag = M.camber_tensor(phig_f(vs + s0))
    Ap = M.turn_tensor(_phipsi_f(vs + s0))
    Gp = sp.Function("G_psi", real=True)

    def composition(Phi, f, G):
        return lambda: integrals_to_antiderivative(Phi(vs, _u) * Phi(_u, _vt) - Phi(vs, _vt), f, G)

    def trig(e):
        return sp.simplify(sp.expand_trig(sp.expand(e)))

    def tie(P):
        Pg, Pp = P[:, :2], P[:, 2:]

        def at(F, a_, b_):
            return F.subs({vs: a_, _vt: b_}, simultaneous=True)

        return [
            ExactEqual("(18a) as printed is Phi_gamma(varsigma, tilde varsigma)", Pg, Phi_gamma(vs, _vt)),
            ExactEqual("(18b) as printed is Phi_psi(varsigma, tilde varsigma)", Pp, Phi_psi(vs, _vt)),
            ExactZero("(18a) as printed: d Phi_gamma/d varsigma = A_phi_gamma(varsigma + s_0) Phi_gamma",
                      lambda: Pg.diff(vs) - Ag * Pg),
            ExactZero("(18b) as printed: d Phi_psi/d varsigma = A_phi_psi(varsigma + s_0) Phi_psi",
                      lambda: Pp.diff(vs) - Ap * Pp),
            ExactEqual("(18a) as printed at varsigma = tilde varsigma is I", lambda: at(Pg, vs, vs).doit(), sp.eye(2)),
            ExactEqual("(18b) as printed at varsigma = tilde varsigma is I", lambda: at(Pp, vs, vs).doit(), sp.eye(2))]

    return ClaimBody(
        paper=sp.Matrix.hstack(Phi_gamma(vs, _vt), Phi_psi(vs, _vt)), tie=tie,
        steps=[("Phi_gamma(varsigma, tilde varsigma), (18a)", Phi_gamma(vs, _vt)),
               ("Phi_psi(varsigma, tilde varsigma), (18b)", Phi_psi(vs, _vt))],
        notes="The composition property is shown with the integrals of the spins written as "
              "differences of an antiderivative G (G' = phi_gamma, resp. phi_psi).",
        checks=[
            ExactZero("Phi_gamma(varsigma, varsigma') Phi_gamma(varsigma', tilde varsigma) = "
                      "Phi_gamma(varsigma, tilde varsigma)", composition(Phi_gamma, phig_f, G_gamma),
                      extra_strategies=(("expand_trig", trig),)),
            ExactZero("Phi_psi(varsigma, varsigma') Phi_psi(varsigma', tilde varsigma) = "
                      "Phi_psi(varsigma, tilde varsigma)", composition(_Phi_psi_generic, phipsi_f, Gp),
                      extra_strategies=(("expand_trig", trig),),
                      note="shown for the turn spin phi_psi(s) = chi_psi(s) phi(s) as one function"),
            ExactSign("Phi_gamma is a rotation: det Phi_gamma = 1",
                      lambda: sp.simplify(Phi_gamma(vs, _vt).det()) - 1, "zero"),
        ])


def integral_solution():
    """(17b), (17c) with slips, spins and turn ratio as functions of s; the
    trajectory inside (17c) is an arbitrary function x(varsigma')."""
    xs = Phi_gamma(vs, 0) * x0v - _integral(Phi_gamma(vs, _t) * EX, _t, 0, vs)
    traj = sp.Matrix([sp.Function("x_c", real=True)(_t), sp.Function("y_c", real=True)(_t)])
    src = sp.Matrix([sx_f(_t + s0), sy_f(_t + s0)]) + M.spin_tensor(phi_f(_t + s0)) * traj
    zs = Phi_psi(vs, 0) * zeta0 + _integral(Phi_psi(vs, _t) * src, _t, 0, vs)
    return xs, zs, traj


@claim("exact.integral_solution", equations=["16a", "16b", "16c", "17a", "17b", "17c"],
       section="3", title="Integral solution of the characteristic system",
       statement="For slips sigma(s), spin phi(s), camber spin phi_gamma(s) and turn ratio chi_psi(s) "
                 "varying with the travelled distance, (17a)-(17c) solve the characteristic system "
                 "(16a)-(16c) with the initial data s_0, x_0, zeta_0 at varsigma = 0; (17c) for any "
                 "trajectory x(varsigma').",
       paper_tex=r"\boldsymbol{x}(\boldsymbol{\rho},\varsigma) = \boldsymbol{\Phi}_{\varphi_{\gamma}}"
                 r"(\varsigma,0)\boldsymbol{x}_{0}(\boldsymbol{\rho}) - \int_{0}^{\varsigma} "
                 r"\boldsymbol{\Phi}_{\varphi_{\gamma}}(\varsigma,\varsigma') \begin{bmatrix} 1\\ 0 "
                 r"\end{bmatrix} \mathrm{d}\varsigma', \quad \boldsymbol{\zeta}(\boldsymbol{\rho},"
                 r"\varsigma) = \boldsymbol{\Phi}_{\varphi_{\psi}}(\varsigma,0)\boldsymbol{\zeta}_{0}"
                 r"(\boldsymbol{\rho}) + \int_{0}^{\varsigma} \boldsymbol{\Phi}_{\varphi_{\psi}}(\varsigma,"
                 r"\varsigma') \left[\boldsymbol{\sigma}(\varsigma'+s_{0}) + \mathbf{A}_{\varphi}"
                 r"(\varsigma'+s_{0})\boldsymbol{x}(\boldsymbol{\rho},\varsigma')\right] \mathrm{d}\varsigma'")
def _integral_solution():
    xs, zs, traj = integral_solution()
    s_of = vs + s0  # (17a)
    merge = (("merge integrals over the same range",
              lambda e: merge_integrals(e, simplify_integrand=trig_reduce)),)

    def tie(P):
        Px, Pz = P[:, 0], P[:, 1]
        rhs_x = -EX + M.camber_tensor(phig_f(s_of)) * Px
        rhs_z = (M.turn_tensor(_phipsi_f(s_of)) * Pz + sp.Matrix([sx_f(s_of), sy_f(s_of)])
                 + M.spin_tensor(phi_f(s_of)) * traj.subs(_t, vs))
        return [
            ExactZero("(17b) as printed solves (16b)", lambda: Px.diff(vs) - rhs_x, strategies=merge, doit=False),
            ExactZero("(17c) as printed solves (16c)", lambda: Pz.diff(vs) - rhs_z, strategies=merge, doit=False),
            ExactZero("(17b), (17c) as printed meet the initial data at varsigma = 0",
                      lambda: sp.Matrix.vstack(Px.subs(vs, 0).doit() - x0v, Pz.subs(vs, 0).doit() - zeta0))]

    return ClaimBody(
        paper=sp.Matrix.hstack(xs, zs), derived=None, tie=tie,
        steps=[("x(rho, varsigma), (17b)", xs), ("zeta(rho, varsigma), (17c)", zs),
               ("Residual of (16b): Leibniz rule, integrals merged", None)],
        notes="The residuals are differentiated by the Leibniz rule; integrals over the same range "
              "are merged into one (linearity), whose integrand then vanishes identically.",
        checks=[
            ExactEqual("(17a) solves (16a): d s/d varsigma = 1", sp.diff(s_of, vs), 1),
        ])


# --------------------------------------------------------------------------
# constant slips: (20)-(25)
# --------------------------------------------------------------------------
def x_C():
    """Cambering centre (22)."""
    return sp.Matrix([0, 1 / pg])


def x_Cpsi():
    """Turning centre (24)."""
    return sp.Matrix([0, -1 / pp])


def u_tilde(v=X):
    """(25): tilde u_t(x) = -A_phi_psi^{-1} sigma - x + x_C_psi."""
    return -M.turn_tensor(pp).inv() * S.sigma - v + x_Cpsi()


def x_char(v0=x0v, t=vs):
    """(20b): x(rho, varsigma) = R_gamma(varsigma)(x_0 - x_C) + x_C."""
    return M.rotation_camber(t, pg) * (v0 - x_C()) + x_C()


def zeta_char(z0=zeta0, v0=x0v, t=vs, end=None):
    """(20c) with (23): zeta = R_psi(varsigma)(zeta_0 - tilde zeta_0) + tilde zeta, tilde zeta =
    tilde u(x(rho, varsigma)); ``end`` gives the point x(rho, varsigma) when it is known (after
    the inversion (26): the point where the solution is sought)."""
    end = x_char(v0, t) if end is None else end
    return M.rotation_turn(t, pp) * (z0 - u_tilde(v0)) + u_tilde(end)


@cache
def constant_slip_derivation():
    """Derive (20)-(25): equilibrium of (16b) and a particular solution of (16c)
    affine in x, by undetermined coefficients."""
    Ag, Ap, Aphi = M.camber_tensor(pg), M.turn_tensor(pp), M.spin_tensor(pg + pp)
    c = sp.Matrix(sp.symbols("c_x c_y", real=True))
    centre = sp.solve(list(-EX + Ag * c), list(c), dict=True)[0]
    xC = c.subs(centre)
    # tilde zeta = alpha + beta x(varsigma): d/dvarsigma = beta v(x) must equal A_psi zeta + sigma + A_phi x
    al = sp.Matrix(sp.symbols("alpha_x alpha_y", real=True))
    be = sp.Matrix(2, 2, sp.symbols("beta_0:4", real=True))
    eq = be * (-EX + Ag * X) - (Ap * (al + be * X) + S.sigma + Aphi * X)
    coeffs = [sp.expand(e).coeff(v) for e in eq for v in (x, y)] + [sp.expand(e).subs({x: 0, y: 0}) for e in eq]
    sol = sp.solve(coeffs, list(al) + list(be), dict=True)[0]
    return dict(xC=xC, alpha=al.subs(sol), beta=be.subs(sol), R_gamma=(Ag * vs).exp(),
                R_psi=(Ap * vs).exp())


def _rw(e):
    return sp.simplify(sp.expand(sp.sympify(e).rewrite(sp.cos)))


@claim("exact.constant_slips", equations=["20a", "20b", "20c", "22", "23", "24", "25"],
       section="3.1", title="Characteristics for constant slips",
       statement="With constant slips and spins, (16b) has the equilibrium x_C_gamma (22) and (16c) the "
                 "particular solution tilde zeta = -A_psi^{-1} sigma - x + x_C_psi (23)-(25), found by "
                 "undetermined coefficients; the characteristics are (20); and the general integral "
                 "solution (17) reduces to (20).",
       paper_tex=r"\boldsymbol{x}(\boldsymbol{\rho},\varsigma) = \mathbf{R}_{\varphi_{\gamma}}(\varsigma)"
                 r"\big(\boldsymbol{x}_0(\boldsymbol{\rho}) - \boldsymbol{x}_{C_{\gamma}} \big) + "
                 r"\boldsymbol{x}_{C_{\gamma}}, \quad \boldsymbol{\zeta}(\boldsymbol{\rho},\varsigma) = "
                 r"\mathbf{R}_{\varphi_{\psi}}(\varsigma) \big(\boldsymbol{\zeta}_{0} - "
                 r"\tilde{\boldsymbol{\zeta}}_{0} \big) + \tilde{\boldsymbol{\zeta}}, \quad "
                 r"\tilde{\boldsymbol{u}}_{\boldsymbol{t}}(\boldsymbol{x}) = -\mathbf{A}_{\varphi_{\psi}}^{-1}"
                 r"\boldsymbol{\sigma} - \boldsymbol{x} + \boldsymbol{x}_{C_{\psi}}, \quad "
                 r"\boldsymbol{x}_{C_{\gamma}} = [0,\ 1/\varphi_\gamma]^{\mathrm T}, \quad "
                 r"\boldsymbol{x}_{C_{\psi}} = [0,\ -1/\varphi_\psi]^{\mathrm T}")
def _constant_slips():
    d = constant_slip_derivation()
    vrhs, zrhs, zeta = characteristic_system()
    xs, zs = x_char(), zeta_char()
    # (17) with constant spins: Phi(varsigma, varsigma') = R(varsigma - varsigma')
    Rg, Rp = (lambda v: M.rotation_camber(v, pg)), (lambda v: M.rotation_turn(v, pp))

    def integ(vec):
        return vec.applyfunc(lambda e: sp.integrate(sp.expand(sp.expand_trig(e)), (_t, 0, vs),
                                                    conds="none"))

    x17 = lambda: Rg(vs) * x0v - integ(Rg(vs - _t) * EX)  # noqa: E731
    z17 = lambda: Rp(vs) * zeta0 + integ(Rp(vs - _t) * (S.sigma + M.spin_tensor(pg + pp) * x_char(x0v, _t)))  # noqa: E731
    def tie(P):
        Px, Pz = P[:, 0], P[:, 1]
        return [
            ExactZero("(20b) as printed solves (16b)", lambda: Px.diff(vs) - vrhs.subs({x: Px[0], y: Px[1]},
                                                                                      simultaneous=True)),
            ExactZero("(20c) as printed solves (16c) along (20b)",
                      lambda: Pz.diff(vs) - zrhs.subs({x: Px[0], y: Px[1], zeta[0]: Pz[0], zeta[1]: Pz[1]},
                                                      simultaneous=True)),
            ExactZero("(20) as printed meets the data at varsigma = 0",
                      lambda: sp.Matrix.vstack(Px.subs(vs, 0) - x0v, Pz.subs(vs, 0) - zeta0)),
            ExactZero("(17b) with constant phi_gamma equals (20b) as printed", lambda: x17() - Px),
            ExactZero("(17c) with constant slips equals (20c) as printed", lambda: z17() - Pz)]

    return ClaimBody(
        paper=sp.Matrix.hstack(xs, zs), derived=sp.Matrix.hstack(d["xC"], d["alpha"], d["beta"]), tie=tie,
        steps=[("Equilibrium of (16b): -e_x + A_phi_gamma x_C = 0", d["xC"]),
               ("Particular solution alpha + beta x of (16c): alpha", d["alpha"]),
               ("beta", d["beta"]),
               ("Fundamental matrices exp(A varsigma)", sp.Matrix.hstack(d["R_gamma"], d["R_psi"]))],
        notes="(17) reduces to (20) for every pair of spins for which SymPy's generic antiderivative "
              "holds, i.e. phi_psi != +-phi_gamma; the excluded cases follow by continuity.",
        checks=[
            ExactEqual("derived cambering centre equals (22)", d["xC"], x_C()),
            ExactEqual("beta = -I (the -x of (23))", d["beta"], -sp.eye(2)),
            ExactEqual("alpha = -A_psi^{-1} sigma + x_C_psi (23), (24)", d["alpha"],
                       -M.turn_tensor(pp).inv() * S.sigma + x_Cpsi()),
            ExactZero("exp(A_phi_gamma varsigma) = R_phi_gamma (21a)",
                      lambda: (d["R_gamma"] - M.rotation_camber(vs, pg)).applyfunc(_rw)),
            ExactZero("exp(A_phi_psi varsigma) = R_phi_psi (21b)",
                      lambda: (d["R_psi"] - M.rotation_turn(vs, pp)).applyfunc(_rw)),
        ])


# --------------------------------------------------------------------------
# (26): circles about the cambering centre; the characteristic time
# --------------------------------------------------------------------------
def Gamma(v=X):
    """(58): squared distance from the cambering centre."""
    return v[0] ** 2 + (v[1] - 1 / pg) ** 2


def sigma_paper(v=X, v0=x0v):
    """(26b) / (28a): the distance travelled from x_0 to x along the characteristic."""
    return (sp.atan(v[0] / (v[1] - 1 / pg)) - sp.atan(v0[0] / (v0[1] - 1 / pg))) / pg


@claim("exact.circles", equations=["26a", "26b", "26c"], section="3.1",
       title="Characteristic projections are circles about the cambering centre",
       statement="The velocity field (2a) is solenoidal (footnote 13), Gamma(x) = x^2 + (y - 1/phi_gamma)^2 "
                 "is constant along (20b) (26a), and (26b) is the distance travelled along the "
                 "characteristic: it vanishes at x_0 and grows at unit rate, wherever "
                 "y - 1/phi_gamma != 0 along the arc, which (54) guarantees; (26c) s_0 = s - varsigma.",
       paper_tex=r"x^{2} + \left(y - 1/\varphi_{\gamma}\right)^{2} = x_0^{2} + \left(y_0 - "
                 r"1/\varphi_{\gamma}\right)^{2}, \quad \varsigma = \frac{1}{\varphi_{\gamma}} \left["
                 r"\arctan\left(\frac{x}{y - 1/\varphi_{\gamma}}\right) - \arctan\left(\frac{x_0}{y_0 - "
                 r"1/\varphi_{\gamma}}\right) \right], \quad s_0 = s - \varsigma")
def _circles():
    v = M.velocity_field(X, pg)
    xs = x_char()
    sig_along = sigma_paper(xs, x0v)
    return ClaimBody(
        paper=sp.Eq(Gamma(X), Gamma(x0v)), derived=sp.simplify(Gamma(xs)),
        tie=lambda P: [ExactZero("(26a) as printed holds along (20b): lhs(x(rho, varsigma)) = rhs",
                                 lambda: P.lhs.subs({x: xs[0], y: xs[1]}, simultaneous=True) - P.rhs),
                       ExactZero("(26a) as printed: v_t . grad(lhs) = 0, a first integral of (16b)",
                                 lambda: (v.T * sp.Matrix([P.lhs.diff(x), P.lhs.diff(y)]))[0])],
        steps=[("div v_t", sp.diff(v[0], x) + sp.diff(v[1], y)),
               ("Gamma along (20b)", sp.simplify(Gamma(xs))),
               ("(26b) along the characteristic through x_0", sig_along)],
        checks=[
            ExactZero("v_t of (2a) is solenoidal (footnote 13)", sp.diff(v[0], x) + sp.diff(v[1], y)),
            ExactZero("(26b) vanishes at varsigma = 0", lambda: sig_along.subs(vs, 0)),
            ExactZero("d/d varsigma of (26b) along (20b) is 1", lambda: sp.diff(sig_along, vs) - 1),
        ])


# --------------------------------------------------------------------------
# (27)-(30), (35): steady state and travelling edge
# --------------------------------------------------------------------------
Sig_f = sp.Function("Sigma", real=True)(x, y)
x0_f = sp.Function("x_0", real=True)(x, y)
y0_f = sp.Function("y_0", real=True)(x, y)


def u_minus_paper(Sig=Sig_f, entry=None):
    """(27) with (28b): u^- = R_psi(Sigma) Psi + tilde u(x), Psi = -tilde u(x_0)."""
    entry = sp.Matrix([x0_f, y0_f]) if entry is None else entry
    return M.rotation_turn(Sig, pp) * (-u_tilde(entry)) + u_tilde(X)


def _transport_rules():
    """Given statements v_t . grad F = 1 (F = Sigma) and 0 (F = x_0, y_0), solved for
    d F/dx; v_x = -1 + phi_gamma y != 0 by (54)."""
    v = M.velocity_field(X, pg)
    rules = []
    for F, rate in ((Sig_f, 1), (x0_f, 0), (y0_f, 0)):
        rules.append((sp.Derivative(F, x), (rate - v[1] * sp.Derivative(F, y)) / v[0]))
    return rules


@claim("exact.steady_state", equations=["27", "28a", "28b", "10", "15"], section="3.1",
       title="Steady-state solution of the exact theory",
       statement="The characteristic (20) from the leading edge with the BC zeta_0 = 0 (10), inverted by "
                 "(26), gives (27)-(28) for any leading edge: with Sigma(x) the distance from the entry "
                 "point x_0 along the circle, u^- = R_psi(Sigma) Psi + tilde u. It solves (15) for any "
                 "Sigma and x_0 transported by the bristle velocity (v . grad Sigma = 1, "
                 "v . grad x_0 = 0), vanishes on the leading edge, and (28a) is such a Sigma.",
       paper_tex=r"\boldsymbol{u}_{\boldsymbol{t}}^{-}(\boldsymbol{x}) = \mathbf{R}_{\varphi_{\psi}}"
                 r"\big(\Sigma(\boldsymbol{x}) \big) \boldsymbol{\Psi}(\boldsymbol{x}) + "
                 r"\tilde{\boldsymbol{u}}_{\boldsymbol{t}}(\boldsymbol{x}), \quad \boldsymbol{\Psi}"
                 r"(\boldsymbol{x}) \triangleq -\tilde{\boldsymbol{u}}_t \Big(\boldsymbol{x}_0 \big("
                 r"\rho_2(\boldsymbol{x}) \big) \Big)")
def _steady_state():
    entry = sp.Matrix([x0_f, y0_f])
    # BC: zeta_0 = 0; the inversion (26) maps (rho, varsigma) to x: varsigma = Sigma(x), x_0(rho_2(x))
    derived = zeta_char(sp.zeros(2, 1), entry, Sig_f, end=X)
    paper = u_minus_paper()
    v = M.velocity_field(X, pg)
    sig28 = sigma_paper(X, entry)
    rules = _transport_rules()
    return ClaimBody(
        paper=paper, derived=derived,
        steps=[("BC (10): zeta_0 = 0 on the leading edge; varsigma = Sigma(x), x_0 = x_0(rho_2(x))", None),
               ("zeta from (20c)", derived),
               ("Transport of Sigma and x_0 used in the PDE check", [sp.Eq(a_, b_) for a_, b_ in rules])],
        tie=lambda P: [
            ExactEqual("(20c) with zeta_0 = 0 equals (27)-(28b)", derived, P),
            ExactZero("(27) solves the PDE (15) given v . grad Sigma = 1, v . grad x_0 = 0",
                      lambda: exact_residual(P), given=rules),
            ExactZero("(27) vanishes on the leading edge (Sigma = 0, x_0 = x): BC (10)",
                      lambda: P.subs({Sig_f: 0, x0_f: x, y0_f: y}))],
        checks=[
            ExactZero("(28a) satisfies v . grad Sigma = 1 given x_0 transported",
                      lambda: (v.T * sp.Matrix([sig28.diff(x), sig28.diff(y)]))[0] - 1,
                      given=rules[1:]),
            ExactZero("(28a) vanishes on the leading edge", lambda: sig28.subs({x0_f: x, y0_f: y})),
        ])


@claim("exact.travelling_edge", equations=["29", "30", "35"], section="3.1",
       title="Travelling edge of the exact theory",
       statement="The steady-state characteristic through (x, s) left the leading edge at "
                 "s_0 = s - Sigma(x) (26c); it exists iff s_0 > 0, so P^- = {gamma_Sigma < 0} (30) and "
                 "P^+ = {gamma_Sigma >= 0} (35) with gamma_Sigma = Sigma(x) - s (29).",
       paper_tex=r"\gamma_{\Sigma}(\boldsymbol{x},s) \triangleq \Sigma(\boldsymbol{x}) - s")
def _travelling_edge():
    s_entry = s - Sig_f  # (26c) with varsigma = Sigma(x)
    gam = Sig_f - s
    return ClaimBody(
        paper=sp.Eq(sp.Symbol("gamma_Sigma"), gam), derived=sp.Eq(sp.Symbol("gamma_Sigma"), -s_entry),
        steps=[("entry distance s_0 = rho_1 = s - varsigma (26c)", sp.Eq(s0, s_entry))],
        tie=lambda P: [ExactEqual("gamma_Sigma = -s_0(rho(x, s)) (29)", -s_entry, P.rhs)],
        checks=[
                ExactSign("in P^- (gamma_Sigma < 0) the entry distance is positive",
                          lambda: s_entry.subs(s, Sig_f + sp.Symbol("epsilon", positive=True)), "positive")])


def x0_transient(v=X, dist=s):
    """(34): x_0(x, s) = R_gamma^{-1}(s)(x - x_C) + x_C."""
    return M.rotation_camber(dist, pg).inv() * (v - x_C()) + x_C()


U0x, U0y = sp.Function("u_x0", real=True), sp.Function("u_y0", real=True)


def u_plus_paper(dist=s):
    """(33): u^+ = R_psi(s)[u_t0(x_0(x, s)) - tilde u(x_0(x, s))] + tilde u(x)."""
    x0 = x0_transient(X, dist)
    u0 = sp.Matrix([U0x(x0[0], x0[1]), U0y(x0[0], x0[1])])
    return M.rotation_turn(dist, pp) * (u0 - u_tilde(x0)) + u_tilde(X)


@claim("exact.transient", equations=["33", "34", "11", "15"], section="3.2",
       title="Transient solution of the exact theory, constant slips",
       statement="Inverting (20b) with s_0 = 0, x_0 = rho gives (34); (20c) with zeta_0 = u_t0(rho) gives "
                 "(33), which solves (15) for any IC u_t0 and equals u_t0 at s = 0 (11).",
       paper_tex=r"\boldsymbol{u}_{\boldsymbol{t}}^{+}(\boldsymbol{x},s) = \mathbf{R}_{\varphi_{\psi}}(s)"
                 r" \Big[\boldsymbol{u}_{\boldsymbol{t}0}\big(\boldsymbol{x}_{0}(\boldsymbol{x},s)\big) - "
                 r"\tilde{\boldsymbol{u}}_{\boldsymbol{t}0}(\boldsymbol{x},s) \Big] + \tilde{\boldsymbol{u}}"
                 r"_{\boldsymbol{t}}(\boldsymbol{x}), \quad \boldsymbol{x}_{0}(\boldsymbol{x},s) = "
                 r"\mathbf{R}_{\varphi_{\gamma}}^{-1}(s) \big(\boldsymbol{x} - \boldsymbol{x}_{C_{\gamma}}"
                 r"\big) + \boldsymbol{x}_{C_{\gamma}}")
def _transient():
    rho = sp.Matrix([S.rho1, S.rho2])
    eqs = list(x_char(rho, s) - X)
    inv = sp.solve(eqs, [S.rho1, S.rho2], dict=True)[0]
    derived_x0 = rho.subs(inv).applyfunc(sp.simplify)
    x0 = x0_transient()
    u0d = sp.Matrix([U0x(derived_x0[0], derived_x0[1]), U0y(derived_x0[0], derived_x0[1])])
    derived = zeta_char(u0d, derived_x0, s, end=X)
    paper = u_plus_paper()
    return ClaimBody(
        paper=paper, derived=derived,
        tie=lambda P: [
            ExactEqual("(20c) with zeta_0 = u_t0(x_0(x, s)) equals (33)", derived, P,
                       strategies=(("trigonometric polynomial reduction", trig_reduce),)),
            ExactZero("(33) solves the PDE (15)", lambda: exact_residual(P),
                      strategies=(("trigonometric polynomial reduction", trig_reduce),)),
            ExactZero("(33) meets the IC (11) at s = 0",
                      lambda: P.subs(s, 0) - sp.Matrix([U0x(x, y), U0y(x, y)]))],
        steps=[("Inverse of (20b) at varsigma = s", derived_x0),
               ("zeta from (20c) with zeta_0 = u_t0(x_0)", derived)],
        checks=[
            ExactZero("derived inverse equals (34)", lambda: (derived_x0 - x0).applyfunc(sp.trigsimp)),

            ExactZero("x_0(x, s) of (34) is transported: d/ds x_0 + (v . grad) x_0 = 0",
                      lambda: x0.diff(s) + M.velocity_field(X, pg)[0] * x0.diff(x)
                      + M.velocity_field(X, pg)[1] * x0.diff(y)),
        ])


@claim("exact.transient_general", equations=["31", "32"], section="3.2",
       title="The general transient solution reduces to (33)-(34) for constant slips",
       statement="With constant slips and spins, (32) equals (34) and (31) equals (33).",
       paper_tex=r"\boldsymbol{u}_{\boldsymbol{t}}^{+}(\boldsymbol{x},s) = \boldsymbol{\Phi}_{\varphi_{\psi}}"
                 r"(s,0)\boldsymbol{u}_{\boldsymbol{t}0}\big(\boldsymbol{x}_{0}(\boldsymbol{x},s)\big) + "
                 r"\int_{0}^{s} \boldsymbol{\Phi}_{\varphi_{\psi}}\big(s,s'\big) \Big[\boldsymbol{\sigma}"
                 r"\big(s'\big) + \boldsymbol{A}_{\varphi}\big(s'\big)\boldsymbol{x}\big(\boldsymbol{\rho},"
                 r"s'\big)\Big] \,\mathrm{d}s', \quad \boldsymbol{x}_{0}(\boldsymbol{x},s) = "
                 r"\boldsymbol{\Phi}_{\varphi_{\gamma}}(0,s) \left[\boldsymbol{x} + \int_{0}^{s} "
                 r"\boldsymbol{\Phi}_{\varphi_{\gamma}}(s,s') \begin{bmatrix} 1\\ 0 \end{bmatrix} "
                 r"\mathrm{d}s' \right]")
def _transient_general():
    Rg, Rp = (lambda v: M.rotation_camber(v, pg)), (lambda v: M.rotation_turn(v, pp))

    def integ(vec):
        return vec.applyfunc(lambda e: sp.integrate(sp.expand(sp.expand_trig(e)), (_t, 0, s),
                                                    conds="none"))

    # constant spins: Phi(s, s') = R(s - s'), Phi(0, s) = R(-s)
    x32 = lambda: Rg(-s) * (X + integ(Rg(s - _t) * EX))  # noqa: E731
    x0 = x0_transient()
    u0 = sp.Matrix([U0x(x0[0], x0[1]), U0y(x0[0], x0[1])])
    x31 = lambda: Rp(s) * u0 + integ(Rp(s - _t) * (S.sigma + M.spin_tensor(pg + pp) * x_char(x0, _t)))  # noqa: E731
    return ClaimBody(
        paper=None, derived=None,
        notes="Generic antiderivatives (phi_psi != +-phi_gamma); the excluded cases follow by continuity.",
        checks=[ExactZero("(32) with constant phi_gamma equals (34)",
                          lambda: (x32() - x0).applyfunc(lambda e: sp.trigsimp(sp.expand(e)))),
                ExactZero("(31) with constant slips equals (33)", lambda: x31() - u_plus_paper())])


@claim("exact.continuity", equations=["36", "11"], section="3.2",
       title="The global solution is continuous on the travelling edge",
       statement="On the travelling edge s = Sigma(x) the point x_0(x, s) of (34) is the entry point "
                 "of the steady-state characteristic, and u^+(x, Sigma(x)) - u^-(x) = R_psi(Sigma) "
                 "u_t0(x_0), which vanishes because the IC vanishes on the leading edge (11): (36) is C0.",
       paper_tex=r"\boldsymbol{u}_{\boldsymbol{t}}^{+}(\boldsymbol{x}, \Sigma(\boldsymbol{x})) \equiv "
                 r"\boldsymbol{u}_{\boldsymbol{t}}^{-}(\boldsymbol{x})")
def _continuity():
    entry = x0_transient(X, Sigma)  # the characteristic run back by Sigma
    jump = u_plus_paper(Sigma) - u_minus_paper(Sigma, entry)
    u0 = sp.Matrix([U0x(entry[0], entry[1]), U0y(entry[0], entry[1])])
    return ClaimBody(
        paper=None, derived=jump, extra={"jump": jump},
        steps=[("entry point of the characteristic through x", entry), ("u^+ - u^- at s = Sigma", jump)],
        checks=[ExactEqual("u^+(x, Sigma) - u^-(x) = R_psi(Sigma) u_t0(x_0)", jump,
                           M.rotation_turn(Sigma, pp) * u0),
                ExactZero("u^+ = u^- on the travelling edge given u_t0 = 0 on L_0", jump,
                          given=[(U0x(entry[0], entry[1]), 0), (U0y(entry[0], entry[1]), 0)])])


# --------------------------------------------------------------------------
# a form of (27) and (33) without the 1/phi_psi, 1/phi_gamma singularities
# --------------------------------------------------------------------------
def E_closed(z):
    """E(z) = (exp(i z) - 1)/(i z) = int_0^1 exp(i z t) dt."""
    return (sp.exp(sp.I * z) - 1) / (sp.I * z)


def Ediv_closed(p, q):
    """First divided difference of E: (E(p) - E(q))/(p - q)."""
    return (E_closed(p) - E_closed(q)) / (p - q)


def regular_K(dist, v=X, ediv=None, sinc=sp.sinc, phi=None, phi_psi=None):
    """K(x, d) with u = d K(x, d): the deflection accumulated over a distance
    ``dist`` along the characteristic ending at ``v`` from zero deflection,

    .. math::
        \\boldsymbol K = \\operatorname{sinc}(q/2)\\,\\mathbf R_{\\varphi_\\psi}(q/2)\\boldsymbol\\sigma
        + \\varphi\\operatorname{sinc}(p/2)\\,\\mathbf R_{\\varphi}(p/2)\\,\\mathbf J\\boldsymbol x
        + \\varphi\\, d\\, [\\operatorname{Re} D, \\operatorname{Im} D]^\\mathrm{T},

    with p = phi d, q = phi_psi d, J the rotation by pi/2 and D = Ediv(p, q).
    ``ediv(p, q)`` returns (Re D, Im D); by default from the closed form.  ``phi`` and
    ``phi_psi`` default to phi_gamma + phi_psi and phi_psi."""
    phi = pg + pp if phi is None else phi
    phi_psi = pp if phi_psi is None else phi_psi
    p, q = phi * dist, phi_psi * dist
    if ediv is None:
        D = Ediv_closed(p, q)
        Dc = D.subs(sp.I, -sp.I)
        ediv = lambda p_, q_: ((D + Dc) / 2, (D - Dc) / (2 * sp.I))  # noqa: E731
    re_d, im_d = ediv(p, q)
    c, sn = sp.cos, sp.sin
    return (sinc(q / 2) * sp.Matrix([c(q / 2) * sx - sn(q / 2) * sy, sn(q / 2) * sx + c(q / 2) * sy])
            + phi * sinc(p / 2) * sp.Matrix([-v[1] * c(p / 2) - v[0] * sn(p / 2),
                                             v[0] * c(p / 2) - v[1] * sn(p / 2)])
            + phi * dist * sp.Matrix([re_d, im_d]))


def regular_x0(dist, v=X, sinc=sp.sinc, phi_gamma=None):
    """(34) without 1/phi_gamma: x_0 = R(alpha) x + d sinc(alpha/2) [cos(alpha/2), sin(alpha/2)],
    alpha = phi_gamma d, R(alpha) the rotation by +alpha."""
    al = (pg if phi_gamma is None else phi_gamma) * dist
    c, sn = sp.cos, sp.sin
    return (sp.Matrix([[c(al), -sn(al)], [sn(al), c(al)]]) * v
            + dist * sinc(al / 2) * sp.Matrix([c(al / 2), sn(al / 2)]))


def exp_to_powers(expr, dist):
    """Rewrite sin, cos, sinc as exponentials and every exp(i (m phi_gamma + n phi_psi) d/2) as
    e_gamma**m * e_psi**n, so that the identity becomes one of rational functions."""
    eg, ep = sp.symbols("e_gamma e_psi")

    def to_pow(arg):
        arg = sp.expand(arg)
        const = arg.subs({pg: 0, pp: 0})
        r = sp.expand((arg - const) / (sp.I * dist))
        cg, cp = r.coeff(pg), r.coeff(pp)
        if sp.expand(r - cg * pg - cp * pp) != 0:
            return sp.exp(arg)
        return sp.exp(const) * eg ** (2 * cg) * ep ** (2 * cp)

    e = sp.sympify(expr).replace(sp.sinc, lambda z: sp.sin(z) / z)
    e = e.rewrite(sp.sin, sp.exp).rewrite(sp.cos, sp.exp)
    return sp.cancel(sp.together(e.replace(sp.exp, to_pow)))


@claim("exact.regular_form", equations=["27", "33", "34", "25"], section="3.2",
       title="A form of (27), (33), (34) regular at zero spin, camber and turn",
       statement="With x_0 = R_gamma^{-1}(d)(x - x_C) + x_C the start of the characteristic that reaches "
                 "x after a distance d, R_psi(d)(-tilde u(x_0)) + tilde u(x) = d K(x, d), where K is "
                 "built from sinc and the divided difference of E(z) = (e^{iz} - 1)/(iz) only, and "
                 "x_0 = R(phi_gamma d) x + d sinc(phi_gamma d/2)[cos, sin](phi_gamma d/2). Hence "
                 "u^- = Sigma K(x, Sigma) and u^+ = R_psi(s) u_t0(x_0(x, s)) + s K(x, s), with no "
                 "division by phi, phi_gamma or phi_psi.",
       paper_tex=r"\mathbf{R}_{\varphi_{\psi}}(d)\big(-\tilde{\boldsymbol u}_t(\boldsymbol x_0)\big) + "
                 r"\tilde{\boldsymbol u}_t(\boldsymbol x) = d\,\boldsymbol K(\boldsymbol x, d)")
def _regular_form():
    d = sp.Symbol("d", real=True)
    entry = x0_transient(X, d)
    lhs = M.rotation_turn(d, pp) * (-u_tilde(entry)) + u_tilde(X)
    K = regular_K(d)
    return ClaimBody(
        paper=lhs, derived=d * K, extra={"K": K},
        steps=[("K(x, d)", K), ("x_0(x, d), regular", regular_x0(d))],
        notes="Proved for nonzero spins (the identity of rational functions of e^{i phi_gamma d/2}, "
              "e^{i phi_psi d/2}); the right-hand side is entire in phi_gamma, phi_psi and d, so it is "
              "the continuous extension of the paper's form to zero spin, camber or turn.",
        tie=lambda P: [ExactZero("R_psi(d)(-tilde u(x_0)) + tilde u(x) - d K(x, d) = 0",
                                 lambda: (P - d * K).applyfunc(lambda e: exp_to_powers(e, d)))],
        checks=[
            ExactZero("regular x_0 equals (34)",
                      lambda: (regular_x0(d) - entry).applyfunc(lambda e: exp_to_powers(e, d))),
        ])
