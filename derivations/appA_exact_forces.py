"""Appendix A — full-adhesion forces of the exact theory on the rectangle and the ellipse.

With vanishing sliding and an isotropic stiffness k the tangential stresses are
q_t = k u_t^- (7); the forces and the moment about the contact centre are

.. math::
    F_x = \\int_\\mathscr{P} q_x \\,\\mathrm dA, \\quad F_y = \\int_\\mathscr{P} q_y \\,\\mathrm dA,
    \\quad M_z = \\int_\\mathscr{P} (x q_y - y q_x) \\,\\mathrm dA.

The steady state u_t^- (27) is explicit along a characteristic: a bristle that
entered the patch at x_0 has, after travelling varsigma, moved to
X(x_0, varsigma) = R_gamma(varsigma)(x_0 - x_C) + x_C (20b) and deflected by
u = varsigma K(X, varsigma) (claim exact.regular_form).  So the integrals are
written in *characteristic coordinates*: a parameter lambda of a transversal
curve c(lambda) (an edge of the patch) and the distance varsigma travelled
from it.  Because the velocity field is solenoidal (footnote 13) the flow map
preserves area, and the Jacobian of (lambda, varsigma) -> X is the flux of the
bristles through the transversal, det[c'(lambda), v_t(c(lambda))], constant
along each characteristic (claim exact.characteristic_jacobian).

The circles of the exact theory are symmetric about x = 0, and so are both
patches: a bristle entering at (x_0, y_0) leaves at (-x_0, y_0) unless it
leaves through the edge y = -b sgn(phi_gamma) first.  The rectangle splits
into four families of characteristics (claim exact.rectangle.char_pieces), the
ellipse is one family.  On each the integrand is analytic in (lambda, varsigma),
so a tensor Gauss-Legendre rule converges exponentially; the generated
evaluators use a fixed order (claims exact.rectangle.forces,
exact.ellipse.forces).

As :math:`b|\\varphi_\\gamma| \\to 1` the cambering centre approaches the patch at
(0, b s_g) and the integrand of three families gets a branch point close to an
end of the transversal range, at a distance delta computed in closed form
(g = abs(phi_gamma)): on the top edge T = 2 atan2(g x_0, 1 - g b)/g is singular
at x_0 = +-i (1 - g b)/g; on the ellipse T is singular at
lambda = s_g (pi/2 +- i delta), delta ~ (1 - g b)/(g a); on the family from the
front edge out through y = -b the entry w_0(x_e) has a square root vanishing at
a distance of the order of (1/g - b)^2/c from x_e = c (the circle tangent to the
front edge just above the corner).  Uniform Gauss-Legendre nodes resolve such an
integrand only to about 1e-6 at b g = 0.99.  There the transversal integral is
taken with the geometric map
lambda = start + (end - start) ((1 + kappa)^u - 1)/kappa, u = (1 + nu)/2,
kappa = 1 + abs(end - start)/delta, which in the variable s = u log(1 + kappa)
moves the branch point a distance of order one from the interval (to -infinity
for a real one at distance delta), on the quarter of the range next to the
singular end (the ellipse and the front-edge family) or on the whole range (the
top edge), the rest of the range keeping the linear map.  The map is a change of
variables of the same integral (claim checks: its ends and weight exactly, and
the result against the original integral, linear in lambda on a graded
subdivision, at 30 digits near the limit).
"""

from functools import cache
from pathlib import Path

import mpmath
import numpy as np
import sympy as sp

from brushsym.verification import golden
from brushsym.symbolic import model as M
from brushsym.symbolic import special as SF
from brushsym.symbolic import symbols as S
from brushsym.verification.checks import Domain, ExactEqual, ExactZero, NumericAgree, NumericZero
from brushsym.verification.claims import ClaimBody, claim, kernel
from brushsym.codegen.quadrature import quadrature
from brushsym.codegen.spec import Arg, Condition, KernelSpec, Output
from brushsym.derivations import _kernels
from brushsym.derivations._regular_forms import _ediv_special, regular_branches
from brushsym.derivations.appA_exact_patches import exact_kernel_conditions
from brushsym.derivations.sect3_exact import exp_to_powers, regular_K, x_C
from brushsym.derivations.sect4_1_classic import forces as classic_forces
from brushsym.symbolic.patches import EQ, NAMES

x, y = S.x, S.y
a, b, k = S.a, S.b, S.k
phi, cg = S.phi, S.chi_gamma
pg, pp = S.phi_gamma, S.phi_psi
sx, sy = S.sigma_x, S.sigma_y
vs = S.varsigma
lam = sp.Symbol("lambda", real=True)
t, tau = sp.symbols("nu tau", real=True)  # Gauss-Legendre variables in [-1, 1]
X = sp.Matrix([x, y])


# --------------------------------------------------------------------------
# the flow map and its Jacobian
# --------------------------------------------------------------------------
def flow(entry, dist, phi_gamma=pg):
    """(20b): the point reached after ``dist`` from ``entry``, R_gamma(d)(x_0 - x_C) + x_C."""
    return M.rotation_camber(dist, phi_gamma) * (entry - x_C().subs(pg, phi_gamma)) + x_C().subs(pg, phi_gamma)


def flow_regular(entry, dist, phi_gamma=pg, sinc=sp.sinc):
    """(20b) without 1/phi_gamma: R_gamma(d) x_0 + d sinc(alpha/2) [-cos(alpha/2), sin(alpha/2)],
    alpha = phi_gamma d."""
    al = phi_gamma * dist
    return (M.rotation_camber(dist, phi_gamma) * entry
            + dist * sinc(al / 2) * sp.Matrix([-sp.cos(al / 2), sp.sin(al / 2)]))


c1, c2 = sp.Function("c_1", real=True), sp.Function("c_2", real=True)


@claim("exact.characteristic_jacobian", equations=["20b", "26a", "2a"], section="A",
       title="Characteristic coordinates: the Jacobian is the flux through the transversal",
       statement="For any curve c(lambda) and the flow (20b), X(lambda, varsigma) = R_gamma(varsigma)"
                 "(c(lambda) - x_C) + x_C, det[dX/dlambda, dX/dvarsigma] = det[c'(lambda), v_t(c(lambda))] "
                 "for every varsigma: the flux of the bristles through the curve, because v_t is "
                 "solenoidal (footnote 13) and the flow preserves area. The flow written as "
                 "R_gamma(d) x_0 + d sinc(alpha/2)[-cos(alpha/2), sin(alpha/2)] (alpha = phi_gamma d) "
                 "equals (20b) and is regular at phi_gamma = 0.",
       paper_tex=r"\mathrm{d}A = \left|\det\left[\boldsymbol c'(\lambda),\ \bar{\boldsymbol v}_t"
                 r"(\boldsymbol c(\lambda))\right]\right| \mathrm{d}\lambda\, \mathrm{d}\varsigma")
def _jacobian():
    c = sp.Matrix([c1(lam), c2(lam)])
    Xf = flow(c, vs)
    Jm = sp.Matrix.hstack(Xf.diff(lam), Xf.diff(vs))
    v = M.velocity_field(c, pg)
    flux = sp.Matrix.hstack(c.diff(lam), v).det()
    div = lambda: sp.diff(M.velocity_field()[0], x) + sp.diff(M.velocity_field()[1], y)  # noqa: E731
    dist = sp.Symbol("d", real=True)
    return ClaimBody(
        paper=None, derived=sp.simplify(Jm.det()),
        steps=[("flow map X(lambda, varsigma), (20b)", Xf),
               ("Jacobian matrix [dX/dlambda, dX/dvarsigma]", Jm),
               ("flux through the transversal det[c', v_t(c)]", flux)],
        checks=[
            ExactZero("v_t is solenoidal (footnote 13)", div),
            ExactZero("dX/dvarsigma = v_t(X): (20b) is the flow of (16b)",
                      lambda: Xf.diff(vs) - M.velocity_field(Xf, pg)),
            ExactZero("det[dX/dlambda, dX/dvarsigma] = det[c', v_t(c)] for every varsigma",
                      lambda: sp.trigsimp(sp.expand(Jm.det() - flux))),
            ExactZero("the regular flow equals (20b)",
                      lambda: (flow_regular(X, dist) - flow(X, dist)).applyfunc(
                          lambda e: exp_to_powers(e.subs(pp, 0), dist))),
        ])


# --------------------------------------------------------------------------
# families of characteristics
# --------------------------------------------------------------------------
# g = |phi_gamma|; s_g = sgn(phi_gamma) with s_g = 1 at phi_gamma = 0 (either choice holds
# there); w = s_g y is the lateral coordinate towards the cambering centre, so that
# g w = phi_gamma y.  Each family: the parameter range [lo, hi] of its transversal, the
# Jacobian J(lambda) >= 0, the travel distance T(lambda) through the patch and its arcs'
# entry points (two arcs for the characteristics that leave through y = -b s_g and come back).
def _sign_one(v):
    """sgn(v) with the value 1 at v = 0 (branch-free)."""
    return sp.sign(v) + 1 - sp.Abs(sp.sign(v))


#: Families whose integrand has a branch point at a distance delta (of the order of 1 - b |phi_gamma|,
#: or its square) from the end ``start`` of their range carry ``start`` and ``inv_delta`` = 1/delta
#: (regular at phi_gamma = 0).  Their transversal integral is taken with the clustering map
#: lambda = start + (end - start) ((1 + kappa)^u - 1)/kappa, u = (1 + nu)/2,
#: kappa = 1 + CLUSTER |end - start|/delta (:func:`cluster_map`); with ``split`` = s, only on the
#: fraction s of the range next to ``start``, the rest being a second piece with the linear map.
CLUSTER = 1
SPLIT = sp.Rational(1, 4)


def rectangle_families(pg_=pg, atan2c=None, minf=sp.Min, maxf=sp.Max):
    """The four families of the rectangle (claim exact.rectangle.char_pieces)."""
    G = sp.Abs(pg_)
    sg = _sign_one(pg_)

    def at(gg, n, d):
        return atan2c(gg, n, d) if atan2c is not None else sp.atan2(gg * n, d) / gg

    gb = G * b
    # front edge x = a, characteristics crossing x = 0 inside: entry (a, s_g w_0),
    # w_0 in [w_lo, b]; w_lo: the entry of the circle tangent to y = -b s_g (radius R3)
    w_star = -b + G * a ** 2 / ((1 + gb) + sp.sqrt(maxf(0, (1 + gb) ** 2 - G ** 2 * a ** 2)))
    w_lo = minf(b, w_star)
    # g_s = max(g, 4b/a^2): the circles through the top edge cross x = 0 inside for
    # x_0 < 2 sqrt(b/g) (radius below R3); c = sqrt(max(0, a^2 - 4b/g)) the exit abscissa of
    # the circle through the corner (a, b s_g)
    gs = maxf(G, 4 * b / a ** 2)
    x_top = sp.sqrt(4 * b / gs)
    cc = sp.sqrt(maxf(0, a ** 2 - 4 * b / gs))
    fam = []
    w0 = lam
    fam.append(dict(name="front edge, through x = 0", lo=w_lo, hi=b, J=1 - G * w0,
                    T=2 * at(G, a, 1 - G * w0), entries=[sp.Matrix([a, sg * w0])],
                    transversal=sp.Matrix([a, sg * lam])))
    x0 = lam
    # T has branch points at x_0 = +-i (1 - g b)/g: close to x_0 = 0 as b g -> 1
    fam.append(dict(name="top edge, through x = 0", lo=0, hi=x_top, J=G * x0,
                    T=2 * at(G, x0, 1 - gb), entries=[sp.Matrix([x0, sg * b])],
                    transversal=sp.Matrix([lam, sg * b]),
                    start=0, inv_delta=G / (1 - gb)))
    xe = lam  # exit abscissa on y = -b s_g
    x0e = sp.sqrt(xe ** 2 + 4 * b / gs)
    N3 = 4 * b * (1 + gb) / (gs * (x0e + xe)) + 2 * gb * xe
    D3 = (1 - gb) * (1 + gb) + G ** 2 * x0e * xe
    fam.append(dict(name="top edge, out through y = -b and back", lo=0, hi=cc, J=G * xe,
                    T=at(G, N3, D3), entries=[sp.Matrix([x0e, sg * b]), sp.Matrix([-xe, -sg * b])],
                    transversal=sp.Matrix([lam, -sg * b]), first=sp.Matrix([x0e, sg * b])))
    dl = (a ** 2 - xe ** 2) / ((1 + gb) + sp.sqrt((1 + gb) ** 2 - G ** 2 * (a ** 2 - xe ** 2)))
    w0e = -b + G * dl
    N4 = dl * ((2 + gb - G * w0e) * (1 + gb) / (a + xe) + G ** 2 * xe)
    D4 = (1 - G * w0e) * (1 + gb) + G ** 2 * a * xe
    # the square root of dl vanishes at x_e^2 = B = a^2 - (1/g + b)^2 (the circle tangent to the
    # front edge): at the distance delta_4 = (c^2 - B)/max(sqrt(c^2 - B), c + sqrt(max(B, 0))) from
    # x_e = c (real and just below c for c >> 1/g - b, when the corner is close to the centre);
    # in units 1/g: Bh = g^2 B, Eh = g^2 (c^2 - B) >= (1 - g b)^2
    Bh = G ** 2 * a ** 2 - (1 + gb) ** 2
    Eh = G ** 2 * cc ** 2 - Bh
    inv_delta4 = G * maxf(sp.sqrt(Eh), G * cc + sp.sqrt(maxf(Bh, 0))) / Eh
    fam.append(dict(name="front edge, out through y = -b and back", lo=cc, hi=a, J=G * xe,
                    T=at(G, N4, D4), entries=[sp.Matrix([a, sg * w0e]), sp.Matrix([-xe, -sg * b])],
                    transversal=sp.Matrix([lam, -sg * b]), first=sp.Matrix([a, sg * w0e]),
                    start=cc, inv_delta=inv_delta4, split=SPLIT))
    return fam


def ellipse_families(pg_=pg, atan2c=None):
    """One family: the front half, entry (a cos lambda, b sin lambda), |lambda| <= pi/2."""
    G = sp.Abs(pg_)

    def at(gg, n, d):
        return atan2c(gg, n, d) if atan2c is not None else sp.atan2(gg * n, d) / gg

    e = sp.Matrix([a * sp.cos(lam), b * sp.sin(lam)])
    # T has branch points at lambda = s_g (pi/2 +- i delta), delta = 2 (1 - g b)/(g a + sqrt(g^2 a^2
    # + 2 g b (1 - g b))) to first order: close to the vertex (0, b s_g) as b g -> 1
    sg = _sign_one(pg_)
    gb = G * b
    return [dict(name="front half", lo=-sp.pi / 2, hi=sp.pi / 2,
                 J=sp.cos(lam) * (b + pg_ * (a ** 2 - b ** 2) * sp.sin(lam)),
                 T=2 * at(G, a * sp.cos(lam), 1 - pg_ * b * sp.sin(lam)), entries=[e], transversal=e,
                 start=sg * sp.pi / 2,
                 inv_delta=(G * a + sp.sqrt(G ** 2 * a ** 2 + 2 * gb * (1 - gb))) / (2 * (1 - gb)),
                 split=SPLIT)]


def families(patch, **kw):
    return rectangle_families(**kw) if patch == "rectangle" else ellipse_families(
        **{k_: v for k_, v in kw.items() if k_ == "pg_" or k_ == "atan2c"})


# --------------------------------------------------------------------------
# the integrand in characteristic coordinates
# --------------------------------------------------------------------------
def arc_density(entry, dist, special=True):
    """k (u_x, u_y, X_x u_y - X_y u_x) at distance ``dist`` along the characteristic from
    ``entry`` (zero deflection there, BC 10), in (phi, chi_gamma)."""
    pg_, pp_ = cg * phi, (1 - cg) * phi
    kw = dict(ediv=_ediv_special, sinc=SF.Sinc) if special else {}
    Xp = flow_regular(entry, dist, phi_gamma=pg_, sinc=SF.Sinc if special else sp.sinc)
    u = dist * regular_K(dist, v=Xp, phi=phi, phi_psi=pp_, **kw)
    q = k * u
    return sp.Matrix([q[0], q[1], Xp[0] * q[1] - Xp[1] * q[0]])


def cluster_map(start, end, kappa, nu=t):
    """lambda(nu) = start + (end - start) ((1 + kappa)^u - 1)/kappa, u = (1 + nu)/2, and
    |d lambda/d nu|: for kappa >= 1 a smooth monotone map of [-1, 1] onto the interval between
    ``start`` and ``end`` with nodes clustered at ``start`` (geometrically, ratio 1 + kappa
    over the interval)."""
    u = (1 + nu) / 2
    p = (1 + kappa) ** u
    return start + (end - start) * (p - 1) / kappa, sp.Abs(end - start) * p * sp.log(1 + kappa) / (2 * kappa)


def pieces(fams):
    """The pieces of the transversal integrals of the families ``fams``: (family, start, end,
    kappa), kappa None for the linear map; a family with ``split`` gives the clustered piece next
    to its ``start`` and a linear one on the rest of its range."""
    out = []
    for f in fams:
        if "start" not in f:
            out.append((f, f["lo"], f["hi"], None))
            continue
        start, end = f["start"], f["lo"] + f["hi"] - f["start"]
        s_ = f.get("split")
        mid = end if s_ is None else start + s_ * (end - start)
        out.append((f, start, mid, 1 + CLUSTER * sp.Abs(mid - start) * f["inv_delta"]))
        if s_ is not None:
            out.append((f, mid, end, None))
    return out


def transversal_map(start, end, kappa, nu=t):
    """The map of the Gauss variable nu onto the interval between ``start`` and ``end`` and
    |d lambda/d nu|: linear (kappa None) or :func:`cluster_map`."""
    if kappa is None:
        return start + (end - start) * (1 + nu) / 2, sp.Abs(end - start) / 2
    return cluster_map(start, end, kappa, nu)


def gauss_density(patch, special=True):
    """The weighted integrand on [-1, 1]^2: the sum over the pieces of the families
    (:func:`pieces`) and their arcs of |d lambda/d nu| * J * T/2 * density, at lambda(nu) of
    :func:`transversal_map` (linear or clustered), varsigma = T (1 + tau)/2."""
    kw = dict(pg_=cg * phi, atan2c=SF.Atan2c if special else None)
    total = sp.zeros(3, 1)
    for f, st, en, kp in pieces(families(patch, **kw)):
        lv, dlv = transversal_map(st, en, kp)
        T = f["T"].subs(lam, lv)
        dist = T * (1 + tau) / 2
        w = dlv * f["J"].subs(lam, lv) * T / 2
        for e in f["entries"]:
            total += w * arc_density(e.subs(lam, lv), dist, special)
    return total


# --------------------------------------------------------------------------
# kernels: the density on [-1, 1]^2 and its fixed-order Gauss-Legendre quadrature
# --------------------------------------------------------------------------
#: orders of the Gauss-Legendre rule of the generated evaluators: in the transversal variable nu
#: and in the variable tau along the characteristics (where the integrand is entire)
GAUSS_ORDER, GAUSS_ORDER_TAU = 24, 16


def _force_args():
    return [Arg(sx, "sigma_x", "theoretical longitudinal slip", "-"),
            Arg(sy, "sigma_y", "theoretical lateral slip", "-"),
            Arg(phi, "phi", "spin phi = phi_gamma + phi_psi", "1/m"),
            Arg(cg, "chi_gamma", "camber ratio chi_gamma = phi_gamma/phi (chi_psi = 1 - chi_gamma)", "-"),
            Arg(k, "k", "bristle stiffness per unit area", "N/m^3"),
            Arg(a, "a", "semilength of the patch", "m"),
            Arg(b, "b", "semiwidth of the patch", "m")]


def force_conditions(patch):
    """The conditions of the steady-state kernels that do not involve the point, and k > 0."""
    c = [Condition(sp.Gt(k, 0, evaluate=False), "k > 0 (bristle stiffness, K_t positive definite)", "8")]
    c += [cd for cd in exact_kernel_conditions(patch) if not (cd.expr.free_symbols & {x, y})]
    return c


def _density_kernel(patch):
    @kernel(f"exact_forces_{patch}_density", claim=f"exact.{patch}.forces")
    def _k():
        D = gauss_density(patch)
        conds = force_conditions(patch) + [
            Condition(sp.And(sp.Abs(t) <= 1, sp.Abs(tau) <= 1), "|nu| <= 1, |tau| <= 1 (Gauss variables)")]
        return KernelSpec(
            doc=f"Integrand of the full-adhesion forces of the exact theory on the {patch} patch in "
                f"characteristic coordinates, mapped to the square [-1, 1]^2 (nu: the transversal "
                f"parameter, tau: the distance along the characteristic), Jacobian and ranges "
                f"included: its integral over the square is (Fx, Fy, Mz).",
            args=[Arg(t, "nu", "Gauss variable of the transversal parameter", "-"),
                  Arg(tau, "tau", "Gauss variable of the distance along the characteristic", "-")]
            + _force_args(),
            conditions=conds, domain=_kernels.exact_forces(patch, density=True),
            outputs=[Output("Fx", D[0], "integrand of the longitudinal force", "N"),
                     Output("Fy", D[1], "integrand of the lateral force", "N"),
                     Output("Mz", D[2], "integrand of the moment about the contact centre", "N m")])


for _p in NAMES:
    _density_kernel(_p)
    quadrature(f"exact_forces_{_p}", density=f"exact_forces_{_p}_density",
               order=(GAUSS_ORDER, GAUSS_ORDER_TAU),
               claim=f"exact.{_p}.forces", domain=_kernels.exact_forces(_p),
               outputs={"Fx": "longitudinal force Fx (the integral over the patch)",
                        "Fy": "lateral force Fy (the integral over the patch)",
                        "Mz": "moment Mz about the contact centre (the integral over the patch)"},
               doc=f"Full-adhesion steady-state forces and moment of the exact theory (Sect. 3) on the "
                   f"{_p} patch (Eq. {EQ[_p]}), isotropic stiffness k: "
                   f"Fx, Fy and Mz = int(x q_y - y q_x) dA about the contact centre, by quadrature in "
                   f"characteristic coordinates. Accurate at zero spin, chi_gamma = 0 and chi_gamma = 1, and as "
                   f"b abs(phi_gamma) -> 1 (transversal parameter mapped towards the singular ends).")


# --------------------------------------------------------------------------
# arbitrary-precision evaluations: the characteristic quadrature and the direct one
# --------------------------------------------------------------------------
PARAMS = (sx, sy, phi, cg, k, a, b)


@cache
def _gauss_legendre(order, dps):
    """Nodes and weights of :func:`brushsym.codegen.quadrature.gauss_legendre`, computed once per
    (order, digits) in a process (the same values: mpf numbers are immutable)."""
    from brushsym.codegen.quadrature import gauss_legendre

    xs, ws = gauss_legendre(order, dps=dps)
    return tuple(xs), tuple(ws)


def _nested_lambdify(outer, inner, exprs, modules):
    """``exprs`` as two functions for a nested quadrature (inner variable ``inner`` inside the
    loop of the variables ``outer``): ``first(*outer)`` returns the common subexpressions that do
    not involve ``inner``, ``second(inner, *outer, *first(*outer))`` the values of ``exprs``.

    The subexpressions are those of :func:`sympy.cse` as ``lambdify(..., cse=True)`` finds them
    and are evaluated in the same order with the same operations, so the values are the same
    numbers as those of ``lambdify(outer[:1] + (inner,) + outer[1:], exprs, cse=True)``, bit for
    bit; only the work that does not depend on ``inner`` is done once per outer node instead of
    once per node of the inner rule."""
    cses, reduced = sp.cse(exprs, list=False)
    inner_dep = {inner}
    once, each = [], []
    for sym, e in cses:
        if e.free_symbols & inner_dep:
            each.append((sym, e))
            inner_dep.add(sym)
        else:
            once.append((sym, e))
    kept = [sym for sym, _ in once]
    first = sp.lambdify(tuple(outer), kept, modules=modules, cse=lambda e: (once, e))
    second = sp.lambdify((inner,) + tuple(outer) + tuple(kept), reduced, modules=modules,
                         cse=lambda e: (each, e))
    return first, second


@cache
def _mp_density(patch):
    """The characteristic integrand in mpmath, nested (:func:`_nested_lambdify`): the part that
    depends on nu only once per node of nu, the rest per node of tau."""
    return _nested_lambdify((t,) + PARAMS, tau, list(gauss_density(patch)),
                            [SF.MPMATH_NAMESPACE, "mpmath"])


def mp_char_forces(patch, order):
    """(Fx, Fy, Mz) by the order x order Gauss-Legendre rule on the characteristic integrand,
    in mpmath at the working precision; ``point`` maps the symbols of PARAMS to numbers."""
    def ref(p):
        xs, ws = _gauss_legendre(order, mpmath.mp.dps + 10)
        first, second = _mp_density(patch)
        vals = [p[z] for z in PARAMS]
        tot = [mpmath.mpf(0)] * 3
        for xi, wi in zip(xs, ws):
            common = first(xi, *vals)
            for xj, wj in zip(xs, ws):
                r = second(xj, xi, *vals, *common)
                tot = [tt + wi * wj * rr for tt, rr in zip(tot, r)]
        return tot

    return ref


def family_integrands(patch, special=True):
    """Per family: (lo, hi, start or None) and the integrand of the original characteristic
    integral, int_lo^hi d lambda int_{-1}^{1} d tau J(lambda) T(lambda)/2 sum_arcs density, in
    (lambda, tau): no map of lambda."""
    kw = dict(pg_=cg * phi, atan2c=SF.Atan2c if special else None)
    out = []
    for f in families(patch, **kw):
        T = f["T"]
        dist = T * (1 + tau) / 2
        w = f["J"] * T / 2
        tot = sp.zeros(3, 1)
        for e in f["entries"]:
            tot += w * arc_density(e, dist, special)
        out.append(((f["lo"], f["hi"], f.get("start")), tot))
    return out


@cache
def _mp_families(patch):
    mods = [SF.MPMATH_NAMESPACE, "mpmath"]
    res = []
    for (lo, hi, st), D in family_integrands(patch):
        ends = sp.lambdify(PARAMS, [lo, hi, lo if st is None else st], modules=mods)
        res.append((st is not None, ends, _nested_lambdify((lam,) + PARAMS, tau, list(D), mods)))
    return res


def mp_original_forces(patch, order, levels=16, ratio=4, uniform=8):
    """(Fx, Fy, Mz) from the characteristic integral with the linear parameter lambda of each
    family (no clustering map): Gauss-Legendre of ``order`` points in lambda on each piece of the
    range cut into ``uniform`` equal pieces and, for the families with an end ``start`` (the one
    nearest the cambering centre), also geometrically towards it (break points start +
    (end - start) ratio^-j, j = 1 .. levels), and of order + 8 points in tau, in mpmath at the
    working precision."""
    def ref(p):
        xs, ws = _gauss_legendre(order, mpmath.mp.dps + 10)
        xt, wt = _gauss_legendre(order + 8, mpmath.mp.dps + 10)
        vals = [p[z] for z in PARAMS]
        tot = [mpmath.mpf(0)] * 3
        for graded, ends, (first, second) in _mp_families(patch):
            lo, hi, st = (mpmath.mpf(v) for v in ends(*vals))
            if hi <= lo:
                continue
            end = lo + hi - st
            br = {st + (end - st) * mpmath.mpf(j) / uniform for j in range(uniform + 1)}
            if graded:
                br |= {st + (end - st) * mpmath.mpf(ratio) ** (-j) for j in range(levels, 0, -1)}
            br = sorted(br)
            for l0, l1 in zip(br[:-1], br[1:]):
                h, c = (l1 - l0) / 2, (l1 + l0) / 2
                for xi, wi in zip(xs, ws):
                    li = c + h * xi
                    common = first(li, *vals)
                    for xj, wj in zip(xt, wt):
                        r = second(xj, li, *vals, *common)
                        tot = [tt + abs(h) * wi * wj * rr for tt, rr in zip(tot, r)]
        return tot

    return ref


@cache
def _mp_u(patch):
    """u^- of the generated kernels (claim exact.<patch>.regular) in mpmath, region by region:
    the first branch whose condition holds is evaluated (its own lambdified function)."""
    args = (x, y, sx, sy, phi, cg, a, b)
    mods = [SF.MPMATH_NAMESPACE, "mpmath"]
    br = [(sp.lambdify(args, [sp.sympify(c)], modules=mods),
           sp.lambdify(args, list(ub), modules=mods, cse=True))
          for _, ub, c in regular_branches(patch, special=True, params="paper")]

    def u(*vals):
        for cond, f in br:
            if cond(*vals)[0]:
                return f(*vals)
        raise ValueError("no branch holds")

    return u


def _smooth_segment(lo, hi, xs, ws, times=2):
    """Nodes and weights on [lo, hi] after ``times`` changes of variable
    v = (1 - cos(pi u))/2 on [0, 1]: a square-root behaviour at either end (also a
    point singularity at a corner of the piece) is smoothed out."""
    out = []
    for z, w in zip(xs, ws):
        uu, jac = (z + 1) / 2, w / 2
        for _ in range(times):
            jac *= mpmath.pi / 2 * mpmath.sin(mpmath.pi * uu)
            uu = (1 - mpmath.cos(mpmath.pi * uu)) / 2
        out.append((lo + (hi - lo) * uu, jac * (hi - lo)))
    return out


def mp_direct_forces(patch, order):
    """(Fx, Fy, Mz) by a direct 2-D quadrature of k u^- (the closed form of claim
    exact.<patch>.regular) over the patch, in Cartesian coordinates for the rectangle (split
    where the regions of (57) meet: the circles C2, C3 and the lines they cross) and in
    (x/x_L(y), y = b sin theta) for the ellipse; Gauss-Legendre of the given order on each
    piece after a change of variables regularising square-root ends."""
    def ref(p):
        A, B, K = p[a], p[b], p[k]
        xs, ws = _gauss_legendre(order, mpmath.mp.dps + 10)
        uf = _mp_u(patch)
        rest = (p[sx], p[sy], p[phi], p[cg], A, B)
        tot = [mpmath.mpf(0)] * 3

        def add(X_, Y_, w):
            ux, uy = uf(X_, Y_, *rest)
            qx, qy = K * ux, K * uy
            for i, v in enumerate((qx, qy, X_ * qy - Y_ * qx)):
                tot[i] += w * v

        if patch == "ellipse":
            for th, wt in _smooth_segment(-mpmath.pi / 2, mpmath.pi / 2, xs, ws, times=1):
                Y_, XL = B * mpmath.sin(th), A * mpmath.cos(th)
                for tt, wx in zip(xs, ws):
                    add(XL * tt, Y_, wt * wx * XL * B * mpmath.cos(th))
            return tot
        PG = p[cg] * p[phi]
        radii2 = []
        if PG != 0:
            G = abs(PG)
            radii2 = [A ** 2 + (1 / G - B) ** 2, (1 / G + B) ** 2]  # C2, C3 (59)
        ybr = {-B, B}
        for R2 in radii2:
            for off in (R2, R2 - A ** 2):
                if off > 0:
                    for sgn in (1, -1):
                        yy = 1 / PG + sgn * mpmath.sqrt(off)
                        if -B < yy < B:
                            ybr.add(yy)
        ybr = sorted(ybr)
        for ylo, yhi in zip(ybr[:-1], ybr[1:]):
            for Y_, wy in _smooth_segment(ylo, yhi, xs, ws):
                xbr = {-A, mpmath.mpf(0), A}  # x = 0: the neutral points (0, +-b)
                for R2 in radii2:
                    X2 = R2 - (Y_ - 1 / PG) ** 2
                    if 0 < X2 < A ** 2:
                        xbr |= {mpmath.sqrt(X2), -mpmath.sqrt(X2)}
                xbr = sorted(xbr)
                for xlo, xhi in zip(xbr[:-1], xbr[1:]):
                    for X_, wx in _smooth_segment(xlo, xhi, xs, ws):
                        add(X_, Y_, wy * wx)
        return tot

    return ref


# --------------------------------------------------------------------------
# claims
# --------------------------------------------------------------------------
def _pt(*vals):
    return dict(zip(PARAMS, vals))


#: parameter points (sigma_x, sigma_y, phi, chi_gamma, k, a, b) of the checks: both spin signs,
#: zero spin, pure camber (chi_gamma = 1), pure turning (chi_gamma = 0); for the rectangle one
#: with a^2 > 4b/|phi_gamma| (P2 and P3 overlap, claim exact.rectangle.overlap)
CHECK_POINTS = {
    "rectangle": [_pt(0.1, 0.05, 12.0, 0.8, 1e6, 0.2, 0.05), _pt(0.1, -0.05, -6.0, 0.5, 1e6, 0.1, 0.06),
                  _pt(-0.07, 0.12, 0.0, 0.3, 1e6, 0.08, 0.05), _pt(0.05, 0.1, 5.0, 1.0, 1e6, 0.075, 0.05),
                  _pt(0.05, -0.1, -9.0, 0.0, 1e6, 0.075, 0.05)],
    "ellipse": [_pt(0.1, 0.05, 10.0, 0.8, 1e6, 0.1, 0.06), _pt(0.1, -0.05, -6.0, 0.5, 1e6, 0.1, 0.06),
                _pt(-0.07, 0.12, 0.0, 0.3, 1e6, 0.08, 0.05), _pt(0.05, 0.1, 5.0, 1.0, 1e6, 0.075, 0.05),
                _pt(0.05, -0.1, -9.0, 0.0, 1e6, 0.075, 0.05)],
}
CHAR_ORDER, DIRECT_ORDER = 20, 28

#: near the limit b |phi_gamma| -> 1 of (54): b |phi_gamma| = 0.99 and 0.999, both spin signs; for the
#: rectangle a^2 > 4b/|phi_gamma| and a^2 = 4b/|phi_gamma| (the families out through y = -b s_g), for
#: the ellipse |phi_gamma| (a^2 - b^2) close to b (Sect. 3.3) and a circle
LIMIT_POINTS = {
    "rectangle": [_pt(0.1, 0.05, 19.8, 1.0, 1e6, 0.1, 0.05), _pt(0.1, -0.05, -19.98, 1.0, 1e6, 0.19, 0.05),
                  _pt(-0.2, 0.1, 11.1, 0.9, 1e6, 0.2, 0.1), _pt(0.15, 0.05, -19.8, 0.5, 1e6, 0.08, 0.1)],
    "ellipse": [_pt(0.1, 0.05, 19.8, 1.0, 1e6, 0.07, 0.05), _pt(0.1, -0.05, -19.98, 1.0, 1e6, 0.0705, 0.05),
                _pt(-0.2, 0.1, -11.1, 0.9, 1e6, 0.1, 0.1), _pt(0.15, 0.05, 19.8, 0.5, 1e6, 0.08, 0.1)],
}
#: orders of the comparison of the clustered rule with the original integral
MAP_ORDER, ORIGINAL_ORDER = 40, 16
#: the subdivision of the original integral (:func:`mp_original_forces`) and its precision
ORIGINAL_LEVELS, ORIGINAL_RATIO, ORIGINAL_UNIFORM, ORIGINAL_DPS = 16, 4, 8, 30


def original_points(patch):
    """The points of the comparison of the clustered rule with the original integral: the
    near-limit points, zero spin and chi_gamma = 0."""
    return LIMIT_POINTS[patch] + [{**CHECK_POINTS[patch][2]}, {**CHECK_POINTS[patch][4]}]


# --------------------------------------------------------------------------
# golden data: the original integral at the points of the comparison
# --------------------------------------------------------------------------
#: the original characteristic integral (:func:`mp_original_forces`) at :func:`original_points`,
#: computed once at ORIGINAL_DPS digits and kept in a JSON file (decimal strings);
#: ``python -m brushsym.verification.golden exact_forces_original`` regenerates it, ``--check`` and the test
#: suite (tests/symbolic/test_exact_forces.py) recompute it and compare
GOLDEN = "exact_forces_original"
GOLDEN_PATH = Path(__file__).resolve().parent / "golden" / "exact_forces_original.json"
#: largest relative difference of a recomputation from the committed golden values (they are
#: written with 40 digits of the 30-digit results: a recomputation gives the same numbers)
GOLDEN_REPRODUCTION_TOL = mpmath.mpf("1e-25")


def _golden_method():
    return {"function": "mp_original_forces", "order": ORIGINAL_ORDER, "order_tau": ORIGINAL_ORDER + 8,
            "levels": ORIGINAL_LEVELS, "ratio": ORIGINAL_RATIO, "uniform": ORIGINAL_UNIFORM,
            "dps": ORIGINAL_DPS, "params": [str(z) for z in PARAMS]}


def _point_strings(p):
    """The coordinates of a point as the shortest decimals of their binary values (exact)."""
    return [repr(float(p[z])) for z in PARAMS]


def _golden_compute():
    out = {"method": _golden_method(), "patches": {}}
    with mpmath.workdps(ORIGINAL_DPS):
        for patch in ("rectangle", "ellipse"):
            ref = mp_original_forces(patch, ORIGINAL_ORDER, ORIGINAL_LEVELS, ORIGINAL_RATIO, ORIGINAL_UNIFORM)
            rows = []
            for p in original_points(patch):
                vals = ref({z: mpmath.mpf(p[z]) for z in PARAMS})
                rows.append({"point": _point_strings(p), "forces": [mpmath.nstr(v, 40) for v in vals]})
            out["patches"][patch] = rows
    return out


def _golden_compare(committed, fresh):
    if committed.get("method") != fresh["method"]:
        return False, (f"the committed data was computed by {committed.get('method')}, the claim's method "
                       f"is {fresh['method']}")
    worst = mpmath.mpf(0)
    with mpmath.workdps(ORIGINAL_DPS):
        for patch, rows in fresh["patches"].items():
            old = committed.get("patches", {}).get(patch, [])
            if [r["point"] for r in old] != [r["point"] for r in rows]:
                return False, f"{patch}: the committed points are not the claim's points"
            for r_old, r_new in zip(old, rows):
                worst = max(worst, golden.rel_difference(r_old["forces"], r_new["forces"]))
    ok = worst <= GOLDEN_REPRODUCTION_TOL
    return ok, (f"{sum(len(r) for r in fresh['patches'].values())} points, {ORIGINAL_DPS} digits: worst relative "
                f"difference {mpmath.nstr(worst, 3)} (tolerance {mpmath.nstr(GOLDEN_REPRODUCTION_TOL, 2)})")


golden.register(GOLDEN, path=GOLDEN_PATH, compute=_golden_compute, compare=_golden_compare,
                about="(Fx, Fy, Mz) of the full-adhesion exact theory (Appendix A) by the characteristic "
                      "integral with linear transversal parameter on a graded subdivision "
                      "(brushsym.derivations.appA_exact_forces.mp_original_forces), at the points of the "
                      "near-limit comparison of the claims exact.<patch>.forces; points in the order "
                      "of 'params', numbers as decimal strings")


def golden_original_forces(patch):
    """The reference of the near-limit comparison read from the golden data: at a point of
    :func:`original_points`, the committed values of :func:`mp_original_forces` (an error at any
    other point, or when the data was computed by another method or at fewer digits)."""
    table = {}

    def ref(p):
        if not table:
            data = golden.load(GOLDEN)
            if data.get("method") != _golden_method():
                raise ValueError(f"golden data {GOLDEN_PATH.name} was computed by {data.get('method')}, "
                                 f"not by {_golden_method()}: regenerate it (python -m brushsym.verification.golden)")
            for row in data["patches"][patch]:
                table[tuple(float(v) for v in row["point"])] = row["forces"]
        if mpmath.mp.dps > ORIGINAL_DPS:
            raise ValueError(f"golden data at {ORIGINAL_DPS} digits, asked for {mpmath.mp.dps}")
        key = tuple(float(p[z]) for z in PARAMS)
        if key not in table:
            raise ValueError(f"no golden value of the original integral at {key}")
        return [mpmath.mpf(v) for v in table[key]]

    return ref


def _classic_at(patch):
    """The classic closed form (claim classic.<patch>.forces) as a callable of a point."""
    Fc = classic_forces(patch)
    f = sp.lambdify((sx, sy, S.phi, k, a, b), list(Fc), modules="mpmath")
    return lambda p: f(p[sx], p[sy], p[phi], p[k], p[a], p[b])


def _exit_residual(patch):
    """Where each family's characteristics leave after T(lambda): the mirror image of the entry
    (-x_0, y_0), or for the families out through y = -b s_g the point (lambda, -b s_g)."""
    res = []
    for f in families(patch, pg_=pg, atan2c=SF.Atan2c):
        e0 = f.get("first", f["entries"][0])
        end = flow_regular(e0, f["T"], phi_gamma=pg, sinc=SF.Sinc)
        target = f["transversal"] if "first" in f else sp.Matrix([-e0[0], e0[1]])
        res.append((f["name"], end - target, f))
    return res


def _exit_domain(patch, f):
    lo, hi = sp.sympify(f["lo"]), sp.sympify(f["hi"])
    # the family's range at a sample, evaluated at 30 digits and rounded to double (the same
    # decisions as SymPy's evalf, which took most of the claim's time in the rejection sampling)
    ends = sp.lambdify((pg, a, b), [lo, hi], modules=[SF.MPMATH_NAMESPACE, "mpmath"])

    def ok(p):
        G = abs(p[pg])
        if p[b] * G >= 0.9 or (patch == "ellipse" and G * (p[a] ** 2 - p[b] ** 2) > 0.9 * p[b]):
            return False
        with mpmath.workdps(30):
            lo_v, hi_v = (float(v) for v in ends(p[pg], p[a], p[b]))
        return lo_v < p[lam] < hi_v

    return Domain({pg: (-12, 12), a: (0.05, 0.2), b: (0.03, 0.1), lam: (-1.6, 1.6) if patch == "ellipse"
                   else (-0.1, 0.2)}, ok)


def _forces_claim(patch):
    eq = "55" if patch == "rectangle" else "65"

    @claim(f"exact.{patch}.forces", equations=[eq, "27", "7", "20b", "26a"],
           section="A.1" if patch == "rectangle" else "A.2",
           title=f"Full-adhesion forces of the exact theory on the {patch}",
           statement=f"With q_t = k u_t^-, Fx, Fy and Mz = int(x q_y - y q_x) dA over the {patch} are "
                     f"integrals in characteristic coordinates (transversal parameter, distance along "
                     f"the characteristic) with the flux as Jacobian (claim "
                     f"exact.characteristic_jacobian), over "
                     f"{'four families of characteristics' if patch == 'rectangle' else 'the characteristics from the front half'}; "
                     f"the integrand is analytic on each, and its Gauss-Legendre quadrature equals the "
                     f"direct quadrature of the closed form u_t^- over the patch. Where the integrand has "
                     f"a branch point close to an end of the transversal range (b |phi_gamma| -> 1), the "
                     f"transversal parameter is mapped geometrically towards that end, a change of "
                     f"variables of the same integral. At zero spin they are "
                     f"the classic forces (claim classic.{patch}.forces).")
    def _body():
        checks = []
        fams = families(patch, pg_=pg, atan2c=SF.Atan2c)
        if patch == "rectangle":
            G = sp.Symbol("g", positive=True)
            xe = sp.Symbol("x_e", positive=True)
            fam = rectangle_families(pg_=G)
            v = M.velocity_field(X, G)
            for i in (0, 1):
                f = fam[i]
                c = f["transversal"]
                fl = sp.Matrix.hstack(c.diff(lam), v.subs({x: c[0], y: c[1]}, simultaneous=True)).det()
                checks.append(ExactEqual(f"{f['name']}: Jacobian J = |det[c', v_t(c)]| (phi_gamma > 0)",
                                         f["J"], fl if i == 0 else -fl))
            for i in (2, 3):
                f = fam[i]
                e = f["first"].subs(lam, xe)
                fl = sp.Matrix.hstack(e.diff(xe), v.subs({x: e[0], y: e[1]}, simultaneous=True)).det()
                checks.append(ExactZero(f"{f['name']}: flux at the entry per unit x_e equals g x_e, the "
                                        f"flux through y = -b at the exit (phi_gamma > 0)",
                                        lambda fl=fl, f=f: sp.simplify(sp.expand(fl ** 2 - (f["J"].subs(lam, xe)) ** 2)),
                                        given=[]))
        else:
            c = fams[0]["transversal"]
            v = M.velocity_field(c, pg)
            checks.append(ExactEqual("Jacobian J = det[c', v_t(c)] = cos(lambda)(b + phi_gamma (a^2 - b^2) "
                                     "sin(lambda)), nonnegative iff |phi_gamma| |a^2 - b^2| <= b (for a > b "
                                     "the condition of Sect. 3.3)",
                                     fams[0]["J"], sp.Matrix.hstack(c.diff(lam), v).det()))
        for name, r, f in _exit_residual(patch):
            checks.append(NumericZero(f"{name}: after T(lambda) the characteristic is on its exit edge",
                                      r, _exit_domain(patch, f), n=12, dps=30, tol=sp.Float("1e-25")))
        st, en, kp = sp.symbols("s_0 s_1 kappa", real=True)
        lv_, dlv_ = cluster_map(st, en, kp)
        checks.append(ExactZero(
            "the clustering map lambda(nu) = start + (end - start)((1 + kappa)^u - 1)/kappa, u = (1 + nu)/2: "
            "lambda(-1) = start, lambda(1) = end, and its weight is |d lambda/d nu| (the change of variables "
            "of the transversal integral; the weight is positive for kappa > 0, so the map is monotone)",
            lambda: sp.Matrix([lv_.subs(t, -1) - st, lv_.subs(t, 1) - en,
                               sp.expand(sp.diff(lv_, t) * (en - st) - dlv_ * sp.Abs(en - st))])))
        checks.append(NumericAgree(
            f"the clustered rule ({MAP_ORDER} x {MAP_ORDER} Gauss-Legendre on the generated integrand) = the "
            f"characteristic integral with linear lambda (Gauss-Legendre {ORIGINAL_ORDER} on "
            f"{ORIGINAL_UNIFORM} equal pieces of each range and a geometric subdivision, ratio "
            f"{ORIGINAL_RATIO}, {ORIGINAL_LEVELS} levels, towards each family's end nearest the cambering "
            f"centre), near the limit b |phi_gamma| -> 1 and at zero spin and chi_gamma = 0; the "
            f"reference is read from golden data (derivations/golden/{GOLDEN_PATH.name}, computed once at "
            f"{ORIGINAL_DPS} digits, recomputed and compared by the test suite and by "
            f"python -m brushsym.verification.golden --check)",
            mp_char_forces(patch, MAP_ORDER), golden_original_forces(patch),
            points=original_points(patch), dps=ORIGINAL_DPS, rel=True, tol=sp.Float("1e-16")))
        pts = CHECK_POINTS[patch]
        checks.append(NumericAgree(
            f"Gauss-Legendre {CHAR_ORDER} x {CHAR_ORDER} in characteristic coordinates = direct 2-D "
            f"quadrature (order {DIRECT_ORDER} per piece) of the closed-form u_t^- over the patch",
            mp_char_forces(patch, CHAR_ORDER), mp_direct_forces(patch, DIRECT_ORDER), points=pts,
            dps=30, rel=True, tol=sp.Float("1e-9")))
        zero = [{**p_, phi: 0.0} for p_ in pts[:3]]
        checks.append(NumericAgree("at zero spin the characteristic quadrature equals the classic "
                                   "closed form (claim classic." + patch + ".forces)",
                                   mp_char_forces(patch, 4 if patch == "rectangle" else CHAR_ORDER),
                                   _classic_at(patch), points=zero, dps=30,
                                   rel=True, tol=sp.Float("1e-25")))
        return ClaimBody(
            paper=None, derived=None,
            steps=[(f"family '{f['name']}': range, Jacobian, travel distance",
                    sp.Matrix([f["lo"], f["hi"], f["J"], f["T"]])) for f in fams]
            + [("weighted integrand on [-1, 1]^2 (first component)", None)],
            notes="The generated evaluators apply a fixed Gauss-Legendre rule of order "
                  f"{GAUSS_ORDER} in the transversal variable and {GAUSS_ORDER_TAU} along the "
                  f"characteristics to the same integrand (kernel "
                  f"exact_forces_{patch}_density), the transversal parameter of "
                  + ("the top-edge family (whole range) and of the front-edge family out through "
                     "y = -b (the quarter next to x_e = c)" if patch == "rectangle" else
                     "the quarter of the range next to the vertex (0, b s_g)")
                  + " mapped geometrically towards the branch point of its integrand; measured "
                  "accuracy in benchmarks/README.md. What is computed how: the clustered rule, the "
                  "20 x 20 rule, the direct quadrature and the classic closed form are evaluated by "
                  "mpmath at 30 digits at every run (with gmpy2 as mpmath's integer backend: the same "
                  "digits, faster); the reference of the near-limit comparison, the original integral "
                  f"with linear lambda on its graded subdivision ({ORIGINAL_UNIFORM} equal pieces and "
                  f"{ORIGINAL_LEVELS} geometric levels, order {ORIGINAL_ORDER} x {ORIGINAL_ORDER + 8}), "
                  "is computed once at the same points and 30 digits and read from golden data "
                  f"(derivations/golden/{GOLDEN_PATH.name}); the test suite recomputes it and requires "
                  f"agreement to a relative {mpmath.nstr(GOLDEN_REPRODUCTION_TOL, 1)} "
                  "(python -m brushsym.verification.golden --check does the same, python -m brushsym.verification.golden "
                  "regenerates it). All these checks are high-precision numeric evidence at the "
                  "stated points, not proofs.",
            checks=checks)

    return _body


for _p in ("rectangle", "ellipse"):
    _forces_claim(_p)
