"""Sect. 3 and 4.1 — the classic theory as the limit of small spins of the exact theory.

The exact steady state u_t^- (27) on a fixed patch is expanded for small spins,
phi_gamma = epsilon c, phi_psi = epsilon c' (so phi = epsilon (c + c')), the slips
sigma and the point x fixed.  For epsilon small enough every interior point of
the rectangle is in P1 (its characteristic enters through x = a), so the
expansion uses (62a); on the ellipse the series of Sigma is solved from the
equation defining it (the entry point lies on the ellipse) and checked against the
closed form (69).  Writing xi = x_L(y) - x (37), on both patches and for both signs
of phi_gamma:

* the order epsilon^0 is sigma xi, and the classic solution (42a) is
  sigma xi + epsilon (c + c') xi [-y, x_L - xi/2]: the classic theory holds the
  spin term of order epsilon exactly;
* the exact solution differs from (42a) at order epsilon by
  D_1 = Sigma_1 sigma + (c'/2) xi^2 J sigma, linear in the slips (Sigma_1 is the
  first-order correction of the travelled distance, J the rotation by pi/2): the
  camber lengthens the path (v_t is not -e_x) and the turn spin rotates the
  deflection (chi_psi is not 0);
* so u^- - (42a) = O(epsilon) with slips of order one, and O(epsilon^2) when
  the slips vanish or are themselves of order epsilon (the regime of the classic
  linear theory); the coefficient of epsilon^2 does not vanish in general.
"""

from functools import cache

import mpmath
import sympy as sp

from brushsym.symbolic import symbols as S
from brushsym.verification.checks import Counterexample, ExactEqual, ExactZero, NumericAgree
from brushsym.verification.claims import ClaimBody, claim
from brushsym.derivations.appA_exact_patches import regular_branches
from brushsym.derivations.sect4_1_classic import paper_u_minus, to_local
from brushsym.symbolic.patches import PATCHES

x, y = S.x, S.y
a, b = S.a, S.b
pg, pp = S.phi_gamma, S.phi_psi
sx, sy = S.sigma_x, S.sigma_y
eps = sp.Symbol("epsilon", positive=True)
cc, cp = sp.symbols("c c'", real=True)
cpos = sp.Symbol("c_g", positive=True)  # |c|: the camber spin is epsilon * sgn * c_g


def _series_form(e, sgn):
    """``e`` with phi_gamma = sgn c_g epsilon, phi_psi = c' epsilon, |phi_gamma| = c_g epsilon, and
    atan2(n, d) = atan(n/d) (d > 0 in (28a) written as one atan2, by (54))."""
    e = sp.sympify(e).subs({pg: sgn * cpos * eps, pp: cp * eps})
    e = e.replace(sp.Abs, lambda z: sp.Abs(sp.factor(z)))
    return e.replace(sp.atan2, lambda n, d: sp.atan(n / d))


def _exact_u(patch):
    """The regular u^- (claim exact.<patch>.regular) in closed form (no special functions), in
    (phi_gamma, phi_psi): P1 for the rectangle (the last branch), the ellipse's formula."""
    br = regular_branches(patch, special=False, params="spins")
    return br[-1][1]


def _trunc(e, n=3):
    """The Taylor polynomial of degree n - 1 in epsilon of ``e`` (analytic at 0)."""
    e = sp.sympify(e).replace(sp.sinc, lambda z: sp.sin(z) / z)
    e = sp.expand(sp.series(e, eps, 0, n).removeO()) if e.has(eps) else sp.expand(e)
    return sum(e.coeff(eps, i) * eps ** i for i in range(n))


@cache
def sigma_series(patch, sgn):
    """Sigma to O(epsilon^3) and, on the rectangle, r = N/D.

    Rectangle: Sigma of the regular form, atan2(g N, D)/g = r f(g^2 r^2) with r = N/D and
    f(w) = atan(sqrt w)/sqrt w = 1 - w/3 + O(w^2) (D > 0 by (54)).  Ellipse: from the
    equation that defines Sigma, not from its closed form (69) (whose nested roots SymPy
    does not expand in reasonable time): :func:`sigma_series_implicit`."""
    if patch == "ellipse":
        return sigma_series_implicit(sgn)[0], None
    Sig = regular_branches(patch, special=False, params="spins")[-1][0]
    Sig = sp.sympify(Sig).subs({pg: sgn * cpos * eps, pp: cp * eps})
    Sig = Sig.replace(sp.Abs, lambda z: sp.Abs(sp.factor(z)))
    (at,) = Sig.atoms(sp.atan2)
    gg = cpos * eps
    if sp.simplify(Sig - at / gg) != 0:
        raise ValueError("Sigma is not atan2(g N, D)/g")
    n_, d_ = at.args
    r = _trunc(n_ / (gg * d_))
    return _trunc(r - gg ** 2 * r ** 3 / 3), r


def sigma_series_implicit(sgn):
    """:func:`sigma_series_implicit_c` with c = sgn c_g (c_g > 0)."""
    ser, res = sigma_series_implicit_c()
    sub = {cc: sgn * cpos}
    return ser.subs(sub), [r_.subs(sub) for r_ in res]


@cache
def sigma_series_implicit_c():
    """Sigma = Sigma_0 + epsilon Sigma_1 + epsilon^2 Sigma_2 + O(epsilon^3) on the ellipse, from
    its definition: the point reached backwards along the characteristic (20b) after Sigma,
    X_0(Sigma, epsilon), is on the boundary, F = X_0^2/a^2 + Y_0^2/b^2 - 1 = 0.  Order by order:
    F_0(Sigma_0) = 0 gives Sigma_0 = x_L(y) - x (the front half, the classic distance xi), and
    each Sigma_k solves the equation of order k, linear in it (F_Sigma = 2 x_L/a^2 > 0 inside).
    No absolute value enters (unlike the closed form), so the series holds for phi_gamma = c
    epsilon of either sign.  Returns (the series, [the residuals of the orders 0, 1, 2, each
    zero])."""
    from brushsym.derivations.appA_exact_forces import flow_regular

    d_ = sp.Symbol("d", positive=True)
    back = flow_regular(sp.Matrix([x, y]), -d_, phi_gamma=cc * eps)
    F = back[0] ** 2 / a ** 2 + back[1] ** 2 / b ** 2 - 1
    s0 = PATCHES["ellipse"]["xL"] - x
    s1, s2 = sp.symbols("Sigma_1 Sigma_2")
    # the series of F in epsilon at a symbolic distance, then composed with the series of Sigma
    # (:func:`compose2`): the same coefficients as the series of F(Sigma(epsilon)), cheaper
    f0, f1, f2 = (c[0] for c in compose2(sp.Matrix([_trunc(F)]), d_, s0 + eps * s1 + eps ** 2 * s2))
    (S1,) = sp.solve(f1, s1)
    S1 = sp.simplify(S1)
    (S2,) = sp.solve(f2.subs(s1, S1), s2)
    S2 = sp.simplify(S2)
    residuals = [f0, f1.subs(s1, S1), f2.subs({s1: S1, s2: S2})]
    return s0 + eps * S1 + eps ** 2 * S2, residuals


def _sigma_ratio_check(sgn):
    """log2 of err(epsilon)/err(epsilon/2), err = |Sigma(69) - series|, at 40 digits: 3 when the
    series of :func:`sigma_series_implicit` is that of the closed form to O(epsilon^3)."""
    Sig = regular_branches("ellipse", special=False, params="spins")[-1][0]
    ser = sigma_series_implicit(sgn)[0]
    args = (x, y, a, b, cpos, cp, eps)
    f_closed = sp.lambdify(args, Sig.subs({pg: sgn * cpos * eps, pp: cp * eps}), modules="mpmath")
    f_ser = sp.lambdify(args, ser, modules="mpmath")

    def ratio(p):
        vals = [p[x], p[y], p[a], p[b], abs(p[cc]), p[cp]]
        errs = [abs(f_closed(*vals, e) - f_ser(*vals, e)) for e in (mpmath.mpf("1e-3"), mpmath.mpf("5e-4"))]
        return [mpmath.log(errs[0] / errs[1], 2)]

    return ratio


@cache
def deflection_integral():
    """G(x, d) = int_0^d R_psi(s) [sigma + A_phi x(-s)] ds, the deflection after a distance d
    from zero deflection along the characteristic ending at x ((17c) with constant slips,
    claim exact.constant_slips), as a polynomial of degree 2 in epsilon, phi_gamma = c epsilon."""
    from brushsym.symbolic import model as M
    from brushsym.derivations.appA_exact_forces import flow_regular

    s_ = sp.Symbol("s_b", positive=True)
    d_ = sp.Symbol("d", positive=True)
    back = flow_regular(sp.Matrix([x, y]), -s_, phi_gamma=cc * eps)
    integrand = M.rotation_turn(s_, cp * eps) * (S.sigma + M.spin_tensor((cc + cp) * eps) * back)
    G = integrand.applyfunc(lambda e: sp.integrate(_trunc(e), (s_, 0, d_)))
    return G.applyfunc(sp.expand), d_


def compose2(G, d_, ser):
    """The coefficients of epsilon^0, epsilon^1, epsilon^2 of G(epsilon, Sigma(epsilon)), G a
    polynomial in epsilon and d_ (entry by entry), Sigma = s_0 + epsilon s_1 + epsilon^2 s_2 + ...:
    the Taylor composition u_0 = G_0(s_0), u_1 = G_1(s_0) + G_0'(s_0) s_1,
    u_2 = G_2(s_0) + G_1'(s_0) s_1 + G_0'(s_0) s_2 + G_0''(s_0) s_1^2/2, G_j the coefficient of
    epsilon^j (exact: the same coefficients as the series of the substituted expression)."""
    ser = sp.expand(ser)
    s0, s1, s2 = (ser.coeff(eps, i) for i in range(3))
    G = G.applyfunc(sp.expand)
    Gj = [G.applyfunc(lambda e: e.coeff(eps, j)) for j in range(3)]

    def at(M_, n=0):
        return M_.applyfunc(lambda e: sp.diff(e, d_, n).subs(d_, s0) if n else e.subs(d_, s0))

    return [at(Gj[0]),
            at(Gj[1]) + at(Gj[0], 1) * s1,
            at(Gj[2]) + at(Gj[1], 1) * s1 + at(Gj[0], 1) * s2 + at(Gj[0], 2) * s1 ** 2 / 2]


@cache
def expansion(patch, sgn):
    """Coefficients of epsilon^0, epsilon^1, epsilon^2 of u^- = G(x, Sigma(x)) with
    phi_gamma = sgn c_g epsilon, phi_psi = c' epsilon (:func:`compose2`: G is a polynomial in
    epsilon and the distance)."""
    G, d_ = deflection_integral()
    Sig, _ = sigma_series(patch, sgn)
    co = compose2(G.subs(cc, sgn * cpos), d_, Sig)
    return [c.applyfunc(sp.simplify) for c in co]


def classic(patch, sgn):
    """(42a) on the patch with phi = epsilon (c + c'), as coefficients of epsilon^0, epsilon^1."""
    u = paper_u_minus(PATCHES[patch]["xL"]).subs(to_local(patch), simultaneous=True)
    u = u.subs(S.phi, eps * (sgn * cpos + cp))
    return [u.applyfunc(lambda e: sp.expand(e).coeff(eps, i)) for i in range(2)]


def first_correction(patch, sgn):
    """D_1 = Sigma_1 sigma + (c'/2) xi^2 J sigma."""
    xi = PATCHES[patch]["xL"] - x
    ser, _ = sigma_series(patch, sgn)
    S0, S1 = sp.simplify(ser.coeff(eps, 0)), sp.simplify(ser.coeff(eps, 1))
    D1 = S1 * S.sigma + cp / 2 * xi ** 2 * sp.Matrix([-sy, sx])
    return S0, S1, D1


def _interior(patch):
    """A rational interior point (of P1 for small epsilon) and slips."""
    if patch == "rectangle":
        return {a: sp.Rational(3, 40), b: sp.Rational(1, 20), x: sp.Rational(1, 50), y: -sp.Rational(1, 100)}
    return {a: sp.Rational(3, 40), b: sp.Rational(1, 20), x: sp.Rational(1, 50), y: -sp.Rational(1, 100)}


def _ratio_check(patch, slips_scale):
    """log2 of err(epsilon)/err(epsilon/2), err = |u^- - (42a)|, at 40 digits."""
    from brushsym.derivations.appA_exact_forces import _mp_u

    def ratio(p):
        uf = _mp_u(patch)
        out = []
        for e0 in (mpmath.mpf("1e-3"),):
            errs = []
            for e in (e0, e0 / 2):
                phi_v = e * (p[cc] + p[cp])
                sig = [p[sx] * (e if slips_scale else 1), p[sy] * (e if slips_scale else 1)]
                A, B, X_, Y_ = p[a], p[b], p[x], p[y]
                ux, uy = uf(X_, Y_, sig[0], sig[1], phi_v, e * p[cc] / phi_v, A, B)
                xl = A if patch == "rectangle" else A * mpmath.sqrt(1 - Y_ ** 2 / B ** 2)
                xi = xl - X_
                cx = sig[0] * xi - phi_v * xi * Y_
                cy = sig[1] * xi + phi_v * xi * (xl - xi / 2)
                errs.append(mpmath.sqrt((ux - cx) ** 2 + (uy - cy) ** 2))
            out.append(mpmath.log(errs[0] / errs[1], 2))
        return out

    return ratio


def _limit_claim(patch):
    @claim(f"exact.{patch}.classic_limit", equations=["42a", "27", "62a" if patch == "rectangle" else "69", "37"],
           section="4.1", title=f"The classic theory as the small-spin limit of the exact theory ({patch})",
           statement=(f"On the {patch}, with phi_gamma = epsilon c, phi_psi = epsilon c' and the slips and "
                      f"the point fixed, u^- = sigma xi + epsilon [(c + c') xi (-y, x_L - xi/2) + D_1] + "
                      f"O(epsilon^2), D_1 = Sigma_1 sigma + (c'/2) xi^2 J sigma: the classic (42a) is the "
                      f"leading term, its error is O(epsilon) and linear in the slips, and O(epsilon^2) "
                      f"for slips of order epsilon (then not smaller), for both signs of phi_gamma."
                      if patch == "rectangle" else
                      f"On the {patch}, with phi_gamma = epsilon c, phi_psi = epsilon c' and the slips and "
                      f"the point fixed, u^- = sigma xi + epsilon [(c + c') xi (-y, x_L - xi/2) + D_1] + "
                      f"O(epsilon^2), D_1 = Sigma_1 sigma + (c'/2) xi^2 J sigma, for both signs of "
                      f"phi_gamma: the classic (42a) is the leading term, its error is O(epsilon) and "
                      f"linear in the slips, and O(epsilon^2) for slips of order epsilon. The series of "
                      f"Sigma is derived from the equation that defines it (the entry point is on the "
                      f"ellipse) and agrees with the closed form (69) to O(epsilon^3)."))
    def _body():
        checks, steps = [], []
        pt = _interior(patch)
        for sgn in (1, -1):
            lab = "phi_gamma > 0" if sgn > 0 else "phi_gamma < 0"
            if patch == "ellipse":  # Sigma's series from its definition, and against (69)
                ser, res = sigma_series_implicit(sgn)
                for k_, r_ in enumerate(res):
                    checks.append(ExactZero(f"{lab}: the series of Sigma solves the boundary equation at "
                                            f"order epsilon^{k_}", r_))
                ps = {cc: 4.0 * sgn, cp: 3.0, **{k_: float(v) for k_, v in pt.items()}}
                checks.append(NumericAgree(f"{lab}: Sigma of (69) minus the series is O(epsilon^3) (log2 of the "
                                           f"ratio of the differences as epsilon halves from 1e-3)",
                                           _sigma_ratio_check(sgn), lambda p: [3], points=[ps], dps=40,
                                           tol=sp.Float("0.01")))
            co = expansion(patch, sgn)
            cl = classic(patch, sgn)
            S0, S1, D1 = first_correction(patch, sgn)
            xi = PATCHES[patch]["xL"] - x
            checks.append(ExactEqual(f"{lab}: Sigma = xi + O(epsilon)", S0, xi))
            checks.append(ExactEqual(f"{lab}: order epsilon^0 of u^- is that of (42a), sigma xi", co[0], cl[0]))
            checks.append(ExactEqual(f"{lab}: order epsilon^1 of u^- is that of (42a) plus D_1",
                                     co[1], cl[1] + D1))
            inside = PATCHES[patch]["closed"]
            checks.append(Counterexample(f"{lab}: the epsilon^2 coefficient vanishes for zero slips",
                                         lambda co=co: co[2].subs({sx: 0, sy: 0}),
                                         {**pt, cpos: 3, cp: 2},
                                         [("the point is in the patch", inside)]))
            steps += [(f"{lab}: Sigma_1", sp.Eq(sp.Symbol("Sigma_1"), S1)),
                      (f"{lab}: D_1", D1)]
        p0 = {sx: 0.1, sy: -0.05, cc: 4.0, cp: 3.0, **{k_: float(v) for k_, v in pt.items()}}
        pm = {**p0, cc: -4.0}
        checks.append(NumericAgree("slips of order one: err(epsilon)/err(epsilon/2) = 2^1 at epsilon = 1e-3 "
                                   "(log2 of the ratio, both signs of phi_gamma)", _ratio_check(patch, False),
                                   lambda p: [1], points=[p0, pm], dps=40, tol=sp.Float("0.01")))
        checks.append(NumericAgree("slips of order epsilon: err(epsilon)/err(epsilon/2) = 2^2 at epsilon = 1e-3",
                                   _ratio_check(patch, True), lambda p: [2], points=[p0, pm], dps=40,
                                   tol=sp.Float("0.01")))
        notes = ("What is computed how: G(x, d), the deflection after a distance d, is the integral of "
                 "the integrand's Taylor polynomial of degree 2 in epsilon (a polynomial in epsilon and d); "
                 "the coefficients of epsilon^0..2 of u^- = G(x, Sigma) are its exact Taylor composition "
                 "with the series of Sigma (u_1 = G_1 + G_0' Sigma_1, u_2 = G_2 + G_1' Sigma_1 + "
                 "G_0' Sigma_2 + G_0'' Sigma_1^2/2 at Sigma_0), the same coefficients as the series of "
                 "the substituted expression, without expanding it; "
                 + ("on the ellipse the boundary equation is expanded in epsilon at a symbolic distance and "
                    "composed with Sigma_0 + epsilon Sigma_1 + epsilon^2 Sigma_2 the same way. "
                    if patch == "ellipse" else "")
                 + "The identities are exact symbolic (residuals reduced to 0); the orders of the "
                 "error are high-precision numeric evidence (40 digits, the stated points), not proofs.")
        return ClaimBody(paper=None, derived=None, steps=steps, checks=checks, notes=notes)

    return _body


for _p in ("rectangle", "ellipse"):
    _limit_claim(_p)
