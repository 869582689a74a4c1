"""Appendix A — steady state of the exact theory on the rectangle and the ellipse.

The steady-state deflection (27) needs the entry point x_0(rho_2(x)) of the
characteristic through x: the intersection of its circle (26a) about the
cambering centre with the leading edge.  Under the conditions (54a)/(54b)
(every point of the patch on the same side of the centre, i.e.
b abs(phi_gamma) < 1) the circles are graphs over x and the bristles travel in
-x.

*Rectangle* (55).  Three straight leading edges (56): the front edge x = a and
the halves of the lateral edges that the circles cross inwards.  Intersecting
the circle with each edge and keeping the root on the patch side gives
Sigma_i, Psi_i and hence (62)-(64); the regions (57) are the sets of points
whose characteristic enters through each edge.

*Ellipse* (65).  The circle and the ellipse meet where a quadratic in y_0
vanishes; the root on the patch side is (69).  The leading edge is the whole
front half (neutral points (0, +-b) only) iff a^2 <= b(b + 1/abs(phi_gamma))
(Sect. 3.3).

Checks are made for both signs of phi_gamma: phi_gamma = sgn g with g > 0 and
the points written so that (54) holds, y sgn = 1/g - d with d > 0.
"""

from functools import cache

import sympy as sp

from brushsym.symbolic import model as M
from brushsym.symbolic import special as SF
from brushsym.symbolic import symbols as S
from brushsym.verification.checks import (
    Counterexample,
    Domain,
    ExactEqual,
    ExactSign,
    ExactZero,
    NumericCompare,
    NumericZero,
)
from brushsym.verification.claims import ClaimBody, claim, definition, kernel
from brushsym.codegen.spec import Arg, Callback, Condition, KernelSpec, Output, Value
from brushsym.derivations import _kernels
from brushsym.derivations.sect3_exact import (Ediv_closed, Gamma, regular_K, regular_x0, sigma_paper,
                                              u_tilde)
from brushsym.derivations.sect4_1_classic import kernel_args, kernel_conditions
from brushsym.symbolic.patches import EQ, PATCHES, inside

x, y = S.x, S.y
a, b = S.a, S.b
pg, pp = S.phi_gamma, S.phi_psi
sx, sy = S.sigma_x, S.sigma_y
X = sp.Matrix([x, y])
g = sp.Symbol("g", positive=True)  # |phi_gamma|
d = sp.Symbol("d", positive=True)  # 1/g - y sgn: distance of the point from the centre line, > 0 by (54)
y0s = sp.Symbol("y_0", real=True)
x0s = sp.Symbol("x_0", real=True)
SIGNS = (1, -1)

definition(["54a", "54b"], section="A", title="Every point of the patch on the near side of the "
           "cambering centre: y sgn(phi_gamma) < 1/|phi_gamma|",
           where="brushsym.derivations.appA_exact_patches (checks for both signs)")
definition(["58"], section="A.1", title="Gamma(x) = x^2 + (y - 1/phi_gamma)^2",
           where="brushsym.derivations.sect3_exact.Gamma", obj=Gamma)
definition(["60a", "60b", "60c", "60d", "60e"], section="A.1", title="Circles C0-C4",
           where="brushsym.derivations.appA_exact_patches.paper_rectangle")
definition(["61a", "61b", "61c"], section="A.1", title="Steady and transient parts of P1, P2, P3",
           where="brushsym.derivations.sect3_exact (travelling edge, (29)-(30))")
definition(["67"], section="A.2", title="Radii R1, R2 of the ellipse",
           where="brushsym.derivations.appA_exact_patches.paper_ellipse")
definition(["68a", "68b"], section="A.2", title="Circles C1, C2 tangent to the ellipse at the neutral points",
           where="brushsym.derivations.appA_exact_patches.paper_ellipse")


# --------------------------------------------------------------------------
# the paper's forms, as transcribed
# --------------------------------------------------------------------------
def paper_rectangle(sgn=None):
    """(59), (63), (64), (62): radii, Sigma_i, Psi_i and u_i^- (sgn = sgn phi_gamma)."""
    sgn = sp.sign(pg) if sgn is None else sgn
    G = Gamma()
    R0 = a
    R1 = b * sgn - 1 / pg
    R2 = sp.sqrt(R1 ** 2 + R0 ** 2)
    R3 = b * sgn + 1 / pg
    R4 = sp.sqrt(R3 ** 2 + R0 ** 2)
    th = sp.atan(x / (y - 1 / pg))
    Sig = [(th + sp.atan(R0 / sp.sqrt(G - R0 ** 2)) * sgn) / pg,
           (th - sp.atan(sp.sqrt(G - R1 ** 2) / R1)) / pg,
           (th - sp.atan(sp.sqrt(G - R3 ** 2) / R3)) / pg]
    Psi = [sp.Matrix([sy / pp + a, (1 - sx) / pp - sp.sqrt(G - R0 ** 2) * sgn + 1 / pg]),
           sp.Matrix([sy / pp + sp.sqrt(G - R1 ** 2), (1 - sx) / pp + b * sgn]),
           sp.Matrix([sy / pp - sp.sqrt(G - R3 ** 2), (1 - sx) / pp - b * sgn])]
    u = [M.rotation_turn(Sig[i], pp) * Psi[i] + u_tilde(X) for i in range(3)]
    return dict(R=(R0, R1, R2, R3, R4), Sigma=Sig, Psi=Psi, u=u, Gamma=G)


def paper_ellipse(sgn=None):
    """(67), (69) and the resulting u^- of (27)."""
    sgn = sp.sign(pg) if sgn is None else sgn
    G = Gamma()
    c = 1 - a ** 2 / b ** 2
    y0 = (1 / pg - sp.sqrt(1 / pg ** 2 - c * (1 / pg ** 2 + a ** 2 - G)) * sgn) / c
    x0 = a * sp.sqrt(1 - y0 ** 2 / b ** 2)
    entry = sp.Matrix([x0, y0])
    Sig = sigma_paper(X, entry)
    return dict(R=(b * sgn - 1 / pg, b * sgn + 1 / pg), y0=y0, x0=x0, Sigma=Sig,
                Psi=-u_tilde(entry), u=M.rotation_turn(Sig, pp) * (-u_tilde(entry)) + u_tilde(X))


hb = sp.Symbol("h_b", positive=True)  # 1/|phi_gamma| - b > 0: (54) on the whole patch


def on_side(expr, sgn):
    """``expr`` with phi_gamma = sgn g and y = sgn (1/g - d): a point satisfying (54)."""
    return sp.sympify(expr).subs(y, sgn * (1 / g - d)).subs(pg, sgn * g)


# --------------------------------------------------------------------------
# derivation of the entry points
# --------------------------------------------------------------------------
@cache
def rectangle_entries(sgn):
    """Entry points on the three leading edges (56), from Gamma(x_0) = Gamma(x)."""
    G = Gamma()
    out = []
    # the two roots differ by the sign of one square root: tell them apart by that sign
    def sign_at(e):
        e = sp.expand(on_side(e, sgn))
        return -1 if e.could_extract_minus_sign() else 1

    # L1: x_0 = a; two roots y_0 = 1/phi_gamma +- sqrt(Gamma - a^2): keep the near side (54)
    roots = sp.solve(sp.Eq(Gamma(sp.Matrix([a, y0s])), G), y0s)
    keep = [r for r in roots if sign_at((r - 1 / pg) * sgn) < 0]
    out.append(dict(edge="56a", entry=sp.Matrix([a, keep[0]]), roots=roots))
    # L2: y_0 = b sgn, x_0 in (0, a): the positive root;  L3: y_0 = -b sgn, x_0 in (-a, 0)
    for edge, yb, want in (("56b", b * sgn, 1), ("56c", -b * sgn, -1)):
        roots = sp.solve(sp.Eq(Gamma(sp.Matrix([x0s, yb])), G), x0s)
        r = [q for q in roots if sign_at(q) == want]
        out.append(dict(edge=edge, entry=sp.Matrix([r[0], yb]), roots=roots))
    return out


def _derived_rectangle(sgn):
    ent = rectangle_entries(sgn)
    Sig = [sigma_paper(X, e["entry"]) for e in ent]
    Psi = [-u_tilde(e["entry"]) for e in ent]
    return Sig, Psi, ent


@claim("exact.rectangle.solution", equations=["56a", "56b", "56c", "59", "62a", "62b", "62c", "63a", "63b",
                                              "63c", "64a", "64b", "64c", "64d", "64e", "64f", "54a", "54b"],
       section="A.1", title="Steady state of the exact theory on the rectangle",
       statement="Intersecting the circle (26a) through x with each leading edge (56) and keeping the root "
                 "on the patch side of the cambering centre (54) gives the entry points; (28) then gives "
                 "Sigma_i (63) and Psi_i (64), for both signs of phi_gamma. Each entry point is constant "
                 "along the characteristics (a function of Gamma alone), so each u_i^- (62) solves (15) "
                 "(claim exact.steady_state) and vanishes on its own edge.",
       paper_tex=r"\Sigma_1(\boldsymbol{x}) \triangleq \frac{1}{\varphi_{\gamma}} \left[\arctan\left("
                 r"\frac{x}{y - 1/\varphi_{\gamma}}\right) + \arctan\left(\frac{R_0}{\sqrt{\Gamma(\boldsymbol"
                 r"{x}) - R_0^2}}\right) \operatorname{sgn} \varphi_{\gamma} \right], \ \ldots, \quad "
                 r"\Psi_{1y}(\boldsymbol{x}) \triangleq \frac{1}{\varphi_{\psi}}(1 - \sigma_{x}) - "
                 r"\sqrt{\Gamma(\boldsymbol{x}) - R_{0}^{2}} \operatorname{sgn} \varphi_{\gamma} + "
                 r"\frac{1}{\varphi_{\gamma}}, \ \ldots")
def _rect_solution():
    checks, steps = [], []
    v = M.velocity_field(X, pg)
    for sgn in SIGNS:
        Sig, Psi, ent = _derived_rectangle(sgn)
        P = paper_rectangle(sgn)
        lab = "phi_gamma > 0" if sgn > 0 else "phi_gamma < 0"
        for i in range(3):
            checks.append(ExactEqual(f"{lab}: derived Psi_{i + 1} equals (64)", on_side(Psi[i], sgn),
                                     on_side(P["Psi"][i], sgn)))
            e = ent[i]["entry"]
            checks.append(ExactZero(f"{lab}: entry point of u_{i + 1} is transported (v . grad x_0 = 0)",
                                    (e.diff(x) * v[0] + e.diff(y) * v[1]).applyfunc(sp.simplify)))
        # each solution vanishes on its own edge (56)
        checks.append(ExactZero(f"{lab}: Sigma_1 = 0 and Psi_1 = -tilde u on x = a (56a)",
                                lambda P=P, sgn=sgn: on_side(sp.Matrix([P["Sigma"][0], *(P["u"][0])]).subs(x, a),
                                                             sgn)))
        checks.append(ExactZero(f"{lab}: u_2 = 0 on y = b sgn (56b), 0 < x < a",
                                lambda P=P, sgn=sgn: P["u"][1].subs(y, b * sgn).subs(pg, sgn * g).subs(
                                    x, sp.Symbol("xp", positive=True))))
        checks.append(ExactZero(f"{lab}: u_3 = 0 on y = -b sgn (56c), -a < x < 0",
                                lambda P=P, sgn=sgn: P["u"][2].subs(y, -b * sgn).subs(pg, sgn * g).subs(
                                    x, -sp.Symbol("xp", positive=True))))
        steps += [(f"{lab}: entry point on ({e['edge']})", e["entry"]) for e in ent]
    R0, R1, R2, R3, R4 = paper_rectangle()["R"]
    def tie(Pm):
        out = []
        for sgn in SIGNS:
            Sig = _derived_rectangle(sgn)[0]
            lab = "phi_gamma > 0" if sgn > 0 else "phi_gamma < 0"
            out += [ExactEqual(f"{lab}: derived Sigma_{i + 1} equals (63{'abc'[i]}) as printed",
                               on_side(Sig[i], sgn), on_side(Pm[i], sgn)) for i in range(3)]
        return out

    return ClaimBody(paper=sp.Matrix(paper_rectangle()["Sigma"]), derived=None, steps=steps, checks=checks,
                     tie=tie,
                     notes="On L2 the entry abscissa is sqrt(Gamma - R1^2) in (0, a), i.e. "
                           "R1^2 < Gamma < R1^2 + R0^2 = R2^2 (57b); on L3 it is -sqrt(Gamma - R3^2) in "
                           "(-a, 0), i.e. R3^2 < Gamma < R4^2 (57c).")


@claim("exact.rectangle.regions", equations=["57a", "57b", "57c", "59"], section="A.1",
       title="The regions P1, P2, P3 of the rectangle",
       statement="A point enters through L2 iff its entry abscissa sqrt(Gamma - R1^2) lies in (0, a), i.e. "
                 "R1^2 < Gamma < R2^2, and through L3 iff R3^2 < Gamma < R4^2 and x < 0 (57), with the radii "
                 "(59).",
       paper_tex=r"\mathscr{P}_2 \triangleq \left\{ \boldsymbol{x} \in \mathscr{P} \mid R_1^2 < \Gamma("
                 r"\boldsymbol{x}) < R_2^2 \right\}, \quad \mathscr{P}_3 \triangleq \Big\{ \boldsymbol{x} "
                 r"\in \mathscr{P} \ \Big| \ R_3^2 < \Gamma(\boldsymbol{x}) < R_4^2, \ x < 0 \Big\}")
def _rect_regions():
    checks = []
    for sgn in SIGNS:
        P = paper_rectangle(sgn)
        R0, R1, R2, R3, R4 = P["R"]
        lab = "phi_gamma > 0" if sgn > 0 else "phi_gamma < 0"
        for edge_y, Rr, Rhi, name in ((b * sgn, R1, R2, "L2"), (-b * sgn, R3, R4, "L3")):
            for xe, bound in ((0, Rr), (a, Rhi)):
                checks.append(ExactEqual(f"{lab}: Gamma at the end x_0 = {xe} of {name} equals the radius "
                                         f"{'R1' if bound is R1 else 'R2' if bound is R2 else 'R3' if bound is R3 else 'R4'}^2 (59)",
                                         Gamma(sp.Matrix([xe if name == 'L2' else -xe, edge_y])), bound ** 2))
    return ClaimBody(paper=None, derived=None, checks=checks)


@claim("exact.rectangle.overlap", equations=["57b", "57c"], section="A.1",
       title="P2 and P3 overlap when a^2 > 4b/|phi_gamma|",
       statement="The sets (57b) and (57c) are not disjoint when a^2 > 4b/|phi_gamma| (possible for "
                 "a > 2b, since b|phi_gamma| < 1): at a point of both, (62b) and (62c) differ, and the "
                 "characteristic through it enters through L3, so (62c) holds there and P2 must exclude P3.",
       erratum=True,
       erratum_text="(57b) and (57c) overlap when a^2 > 4b/|phi_gamma|: on the overlap the solution is "
                    "(62c), so P2 should read {R1^2 < Gamma < R2^2} minus P3. This does not occur for the "
                    "patches of Figs. 1 and 2 (a = 0.075 m, b = 0.05 m), where 4b/|phi_gamma| >= 4b^2 > a^2.")
def _rect_overlap():
    pt = {a: sp.Rational(1, 5), b: sp.Rational(1, 20), pg: 10, pp: sp.Rational(10, 9),
          sx: sp.Rational(1, 10), sy: sp.Rational(1, 20), x: -sp.Rational(1, 10), y: -sp.Rational(9, 200)}
    P = paper_rectangle(1)
    R0, R1, R2, R3, R4 = P["R"]
    G = P["Gamma"]
    return ClaimBody(
        paper=None, derived=None,
        steps=[("point", sp.Matrix([pt[x], pt[y]])), ("Gamma - R3^2, R2^2 - Gamma", sp.Matrix(
            [(G - R3 ** 2).subs(pt), (R2 ** 2 - G).subs(pt)]))],
        notes="The independent integration of the characteristics (claim exact.rectangle.validation) "
              "confirms (62c) at this point.",
        checks=[
            ExactSign("the point is in (57c): Gamma > R3^2", lambda: (G - R3 ** 2).subs(pt), "positive"),
            ExactSign("and in (57b): Gamma < R2^2", lambda: (R2 ** 2 - G).subs(pt), "positive"),
            Counterexample("(62b) and (62c) agree on P2 and P3", lambda: P["u"][1] - P["u"][2], pt,
                           [("the point is in (57c): Gamma > R3^2", sp.Gt(G, R3 ** 2)),
                            ("and in (57b): Gamma < R2^2", sp.Lt(G, R2 ** 2)),
                            ("and in the patch: |x| <= a, |y| <= b",
                             sp.And(sp.Le(sp.Abs(x), a), sp.Le(sp.Abs(y), b)))]),
            ExactEqual("P2 and P3 can overlap iff R3^2 < R2^2, i.e. a^2 > 4b/phi_gamma (phi_gamma > 0)",
                       lambda: sp.expand(R2 ** 2 - R3 ** 2), a ** 2 - 4 * b / pg),
        ])


@claim("exact.rectangle.continuity", equations=["60c", "60d", "62a", "62b", "62c"], section="A.1",
       title="Continuous across C2, discontinuous across C3",
       statement="On C2 (Gamma = R2^2) both (62a) and (62b) have the corner (a, b sgn phi_gamma) as entry "
                 "point, so the solution is continuous between P1 and P2; across C3 (Gamma = R3^2, x < 0) "
                 "(62b) and (62c) differ: the steady state is not C0 on the rectangle (Appendix A.1).",
       paper_tex=r"\text{the continuity of the solution is not preserved on } \mathcal{C}_3(\boldsymbol{x})")
def _rect_continuity():
    checks = []
    for sgn in SIGNS:
        P = paper_rectangle(sgn)
        ent = rectangle_entries(sgn)
        R0, R1, R2, R3, R4 = P["R"]
        lab = "phi_gamma > 0" if sgn > 0 else "phi_gamma < 0"
        # on C2: Gamma = R2^2
        onC2 = lambda e, R1=R1: e.subs(x ** 2, R1 ** 2 + a ** 2 - (y - 1 / pg) ** 2)  # noqa: E731
        checks.append(ExactZero(f"{lab}: on C2 the entry point of (62a) is the corner (a, b sgn)",
                                lambda ent=ent, sgn=sgn, onC2=onC2:
                                on_side(onC2(sp.expand(ent[0]["entry"] - sp.Matrix([a, b * sgn]))), sgn).subs(
                                    d, 1 / g - b).subs(g, 1 / (b + hb))))
        checks.append(ExactZero(f"{lab}: on C2 the entry point of (62b) is the corner (a, b sgn)",
                                lambda ent=ent, sgn=sgn, onC2=onC2:
                                on_side(onC2(sp.expand(ent[1]["entry"] - sp.Matrix([a, b * sgn]))), sgn)))
    pt = {a: sp.Rational(3, 40), b: sp.Rational(1, 20), pg: 3, pp: sp.Rational(1, 3),
          sx: sp.Rational(1, 10), sy: sp.Rational(1, 20), x: -sp.Rational(1, 50)}
    P = paper_rectangle(1)
    R3 = P["R"][3]
    yC3 = 1 / pg - sp.sqrt(R3 ** 2 - x ** 2)  # the point of C3 with abscissa x
    jump = (P["u"][1] - P["u"][2]).subs(y, yC3)
    checks.append(Counterexample("(62b) = (62c) on C3 (continuity across C3)", jump, pt,
                                 [("phi_gamma > 0 (the sign of paper_rectangle(1))", sp.Gt(pg, 0)),
                                  ("C3 is in the rectangle there: x < 0, |x| <= a, |y_C3| <= b",
                                   sp.And(sp.Lt(x, 0), sp.Le(sp.Abs(x), a), sp.Le(sp.Abs(yC3), b))),
                                  ("the point of C3 is real: R3^2 >= x^2", sp.Ge(R3 ** 2, x ** 2))],
                                 note="the paper's statement that continuity is lost on C3 holds"))
    return ClaimBody(paper=None, derived=jump, checks=checks)


# --------------------------------------------------------------------------
# ellipse
# --------------------------------------------------------------------------
@cache
def ellipse_entry():
    """Roots y_0 of Gamma(x_L(y_0), y_0) = Gamma(x) (66a) (the same quadratic for both signs of
    phi_gamma)."""
    q = Gamma(sp.Matrix([sp.sqrt(a ** 2 * (1 - y0s ** 2 / b ** 2)), y0s])) - Gamma()
    roots = sp.solve(q, y0s)
    return roots, q


def ellipse_y0_stable():
    """(69) without cancellation or 0/0 at phi_gamma = 0 or a = b:
    y_0 = C / (1 + sqrt(1 - (1 - a^2/b^2) phi_gamma C)),
    C = 2y + phi_gamma (a^2 - x^2 - y^2)."""
    c = 1 - a ** 2 / b ** 2
    C = 2 * y + pg * (a ** 2 - x ** 2 - y ** 2)
    return C / (1 + sp.sqrt(1 - c * pg * C))


def ellipse_flux():
    """v_t . grad(x^2/a^2 + y^2/b^2 - 1) on the boundary, as (2x/a^2) times a bracket."""
    v = M.velocity_field(X, pg)
    F = PATCHES["ellipse"]["boundary"]
    return (v[0] * F.diff(x) + v[1] * F.diff(y))


@claim("exact.ellipse.solution", equations=["65", "66a", "67", "69", "54a", "54b"], section="A.2",
       title="Entry point on the ellipse",
       statement="Intersecting the circle (26a) through x with the leading edge (66a) gives a quadratic in "
                 "y_0 whose root on the patch side is (69), for both signs of phi_gamma; written as "
                 "y_0 = C/(1 + sqrt(1 - (1 - a^2/b^2) phi_gamma C)), C = 2y + phi_gamma(a^2 - x^2 - y^2), it "
                 "has no 0/0 at a = b and tends to y as phi_gamma -> 0.",
       paper_tex=r"y_0(\boldsymbol{\rho}(\boldsymbol{x})) = \frac{\frac{1}{\varphi_{\gamma}} - \sqrt{"
                 r"\frac{1}{\varphi_{\gamma}^2} - \left(1 - \frac{a^2}{b^2}\right)\left(\frac{1}{"
                 r"\varphi_{\gamma}^2} + a^2 - \Gamma(\boldsymbol{x})\right)}\operatorname{sgn}\varphi_{"
                 r"\gamma}}{\left(1 - \frac{a^2}{b^2}\right)}")
def _ellipse_solution():
    checks = []
    stable = ellipse_y0_stable()
    checks.append(ExactEqual("the stable form tends to y as phi_gamma -> 0",
                             lambda: stable.subs(pg, 0), y))
    checks.append(ExactEqual("the stable form at a = b (circular patch) is finite: C/2",
                             lambda: stable.subs(a, b), (2 * y + pg * (b ** 2 - x ** 2 - y ** 2)) / 2))
    def tie(P0):
        out = []
        q = ellipse_entry()[1]
        for sgn in SIGNS:
            lab = "phi_gamma > 0" if sgn > 0 else "phi_gamma < 0"
            Y0 = P0.subs(sp.sign(pg), sgn)  # (69) as printed, on the side sgn phi_gamma = sgn
            out.append(ExactZero(f"{lab}: (69) as printed is a root of the intersection condition",
                                 lambda Y0=Y0: sp.expand(q.subs(y0s, Y0))))
            out.append(ExactZero(f"{lab}: the stable form equals (69) as printed",
                                 lambda Y0=Y0, sgn=sgn: on_side(sp.radsimp(sp.together(stable - Y0)), sgn),
                                 extra_strategies=(("rationalised", lambda e: sp.simplify(sp.radsimp(e))),)))
        return out

    return ClaimBody(paper=paper_ellipse()["y0"], derived=stable, checks=checks, tie=tie,
                     steps=[("intersection condition Gamma(x_L(y_0), y_0) - Gamma(x)", ellipse_entry()[1]),
                            ("its roots", sp.Matrix(ellipse_entry()[0]))])


@claim("exact.ellipse.condition", equations=["65", "9a", "9b", "9c"], section="3.3",
       title="When the front half of the ellipse is the whole leading edge",
       statement="On the ellipse the bristle flux (9) is (2x/a^2)(-1 + phi_gamma y (1 - a^2/b^2)). If "
                 "a^2 <= b(b + 1/|phi_gamma|) (and b|phi_gamma| < 1) the bracket is negative on the whole "
                 "boundary, so the leading edge is the front half with the neutral points (0, +-b) only and "
                 "one steady-state solution holds on the whole patch (Sect. 3.3). If the condition fails, "
                 "part of the front half (near y = -b sgn phi_gamma) is a trailing edge and part of the rear "
                 "half is leading: bristles enter there and (69) no longer describes the whole patch.",
       paper_tex=r"a^2 \leq b(b+1/|\varphi_{\gamma}|)")
def _ellipse_condition():
    flux = ellipse_flux()
    bracket = sp.Symbol("B")
    br = -1 + pg * y * (1 - a ** 2 / b ** 2)
    h = sp.Symbol("h", nonnegative=True)  # a^2 = b (b + 1/g)/(1 + h): the condition holds
    k_ = sp.Symbol("k", positive=True)  # g b = 1/(1 + k) < 1
    gb = {g: 1 / (b * (1 + k_))}
    checks = [
        ExactZero("flux = (2x/a^2)(-1 + phi_gamma y (1 - a^2/b^2))", sp.expand(flux - 2 * x / a ** 2 * br)),
        # the bracket is linear in y: its maximum over |y| <= b is -1 + g b |1 - a^2/b^2|
        ExactSign("a <= b: -1 + g b (1 - a^2/b^2) < 0 since g b < 1",
                  lambda: (-1 + g * b * (1 - a ** 2 / b ** 2)).subs(a, b / sp.sqrt(1 + h)).subs(gb), "negative"),
    ]
    # a failing case: a = 3/20, b = 1/20, phi_gamma = 10 (b phi_gamma = 1/2 < 1): a^2 > b(b + 1/phi_gamma)
    pt = {a: sp.Rational(3, 20), b: sp.Rational(1, 20), pg: 10, x: sp.Rational(9, 100), y: -sp.Rational(1, 25)}
    checks.append(ExactSign("the example violates a^2 <= b(b + 1/phi_gamma)",
                            lambda: (a ** 2 - b * (b + 1 / pg)).subs(pt), "positive"))
    checks.append(ExactZero("its point (9/100, -1/25) is on the front half of the boundary",
                            lambda: PATCHES["ellipse"]["boundary"].subs(pt)))
    checks.append(Counterexample("the front half is leading (flux <= 0) when the condition fails",
                                 lambda: flux, pt,
                                 [("b |phi_gamma| < 1", sp.Lt(b * sp.Abs(pg), 1)),
                                  ("the point is on the boundary", sp.Eq(x ** 2 / a ** 2 + y ** 2 / b ** 2, 1)),
                                  ("of the front half", sp.Ge(x, 0))], inequality=True,
                                 note="the flux is positive there: a trailing part of the front half"))
    def tie(P):
        """The printed condition a^2 <= B (B = b(b + 1/|phi_gamma|)) as a^2 = B/(1 + h), h >= 0 (a
        condition a^2 >= B would be a^2 = B (1 + h)): then the bracket is <= 0."""
        if P.lhs != a ** 2:
            raise ValueError(f"the condition is not a bound on a^2: {sp.sstr(P)}")
        B_ = P.rhs.subs(sp.Abs(pg), g)
        if isinstance(P, (sp.LessThan, sp.StrictLessThan)):
            A = sp.sqrt(B_ / (1 + h))
        elif isinstance(P, (sp.GreaterThan, sp.StrictGreaterThan)):
            A = sp.sqrt(B_ * (1 + h))
        else:
            raise ValueError(f"not an inequality: {sp.sstr(P)}")
        return [ExactSign(f"a > b and {sp.sstr(P)} as printed: -1 + g b (a^2/b^2 - 1) <= 0",
                          lambda: sp.expand((-1 + g * b * (a ** 2 / b ** 2 - 1)).subs(a, A)), "nonpositive")]

    return ClaimBody(paper=sp.Le(a ** 2, b * (b + 1 / sp.Abs(pg))), derived=sp.Eq(bracket, br), checks=checks,
                     tie=tie)


# --------------------------------------------------------------------------
# the steady state in a form regular at phi -> 0, chi_psi = 0, chi_gamma = 0 (written for
# floating point in brushsym.derivations._regular_forms); claims on it, and its kernels
# --------------------------------------------------------------------------
from brushsym.derivations._regular_forms import (  # noqa: E402,F401  (used by the claims below)
    _atan_ratio, _ediv_special, _sin_over, cg, ellipse_regular, phi_, rectangle_regular,
    regular_branches, regular_solution)


#: the distance Sigma(x) as a symbol: the kernels compute it region by region, then u^- from it
SIGMA = sp.Symbol("Sigma", real=True)


def regular_in_sigma(patch, params="paper"):
    """(Sigma region by region, u^- = Sigma K(x, Sigma) as one expression in :data:`SIGMA`): the
    form the kernels evaluate (the regions select Sigma only, u^- is computed once from it);
    with Sigma substituted and the Piecewise folded it is :func:`regular_solution`."""
    branches = regular_branches(patch, special=True, params=params)
    Sig = sp.Piecewise(*[(sg, c) for sg, _, c in branches])
    kw = dict(ediv=_ediv_special, sinc=SF.Sinc)
    if params == "paper":
        kw.update(phi=phi_, phi_psi=(1 - cg) * phi_)
    return Sig, SIGMA * regular_K(SIGMA, **kw)


def _in_sigma_residual(patch):
    """Region by region, u^- of :func:`regular_in_sigma` at Sigma_i minus the branch u_i of
    :func:`regular_solution`, and 1 if the regions differ: the two forms agree iff all vanish."""
    Sig, uS = regular_in_sigma(patch, params="spins")
    _, u = regular_solution(patch, special=True, params="spins")
    regions = [c for _, c in Sig.args]
    same = all([c for _, c in ui.args] == regions for ui in u)
    res = [uS[j].subs(SIGMA, sg) - u[j].args[i].expr for i, (sg, _) in enumerate(Sig.args)
           for j in range(2)] if same else []
    return sp.Matrix(res + [0 if same else 1])


def paper_solution(patch):
    """The paper's steady state on the patch, in (phi_gamma, phi_psi): the Piecewise of
    (62) over the regions (57) for the rectangle, (27) with (69) for the ellipse."""
    if patch == "ellipse":
        return paper_ellipse()["u"]
    P = paper_rectangle()
    R0, R1, R2, R3, R4 = P["R"]
    G = P["Gamma"]
    in3 = sp.And(x < 0, G > R3 ** 2, G < R4 ** 2)
    in2 = sp.And(G > R1 ** 2, G < R2 ** 2)
    return sp.Matrix([sp.Piecewise((P["u"][2][i], in3), (P["u"][1][i], in2), (P["u"][0][i], True))
                      for i in range(2)])


def _domain(patch, spins):
    """Seeded points: patch points, slips, spins with b |phi_gamma| < 1 and, for the paper's
    regions to be unambiguous, a^2 <= 4 b/|phi_gamma|; for the ellipse a^2 <= b(b + 1/|phi_gamma|)."""
    def ok(p):
        A, B, G_ = p[a], p[b], abs(p[pg])
        if not inside(patch, p[x], p[y], A, B) or B * G_ >= 0.98 or G_ < 1e-3 or abs(p[pp]) < 1e-3:
            return False
        if patch == "rectangle":
            return A * A * G_ <= 4 * B
        return A * A <= B * (B + 1 / G_)

    return Domain({x: (-0.2, 0.2), y: (-0.1, 0.1), a: (0.04, 0.2), b: (0.03, 0.1),
                   pg: (-spins, spins), pp: (-spins, spins), sx: (-0.3, 0.3), sy: (-0.3, 0.3)}, ok)


def _mp_reference(patch):
    """The independent reference: integration of the characteristic ODEs at 30 digits."""
    from brushsym.solvers.mp_reference import MPReference

    def ref(p):
        phi_v = p[pg] + p[pp]
        r = MPReference(patch, p[a], p[b], sigma_x=p[sx], sigma_y=p[sy], phi=phi_v,
                        chi_gamma=p[pg] / phi_v, dps=30).solve(p[x], p[y])
        return [r.ux, r.uy]

    return ref


def _regular_claim(patch):
    eq = EQ[patch]
    eqs = ["62a", "62b", "62c", "63a", "63b", "63c", "64a", "64b", "64c", "64d", "64e", "64f", "57a", "57b",
           "57c"] if patch == "rectangle" else ["69", "27", "28a"]

    @claim(f"exact.{patch}.regular", equations=eqs + [eq], section="A.1" if patch == "rectangle" else "A.2",
           title=f"The {patch}'s steady state in regular form, validated by integrating the characteristics",
           statement=f"On the {patch} (Eq. {eq}), Sigma written as atan2(g N, D)/g with cancellation-free N "
                     f"and D, and u^- = Sigma K(x, Sigma) (claim exact.regular_form), equal the paper's "
                     f"steady state; both agree with the independent integration of the characteristic "
                     f"ODEs (16) back to the leading edge and forward again, for both signs of phi_gamma.")
    def _body():
        Sig, u = regular_solution(patch, special=True, params="spins")
        _, u_c = regular_solution(patch, special=False, params="spins", keep_ediv=True)
        paper = paper_solution(patch)
        dp, dq = sp.symbols("p q", real=True)

        def partial_expand(e):
            return e.replace(lambda f: isinstance(f, (SF.Sinc, SF.Atan2c, SF.EllipseDepth)),
                             lambda f: f._elementary(*f.args))

        checks = [
            ExactZero("Sinc, Atan2c, EllipseDepth replaced by their definitions give the regular form",
                      lambda: partial_expand(u) - u_c, strategies=(("as is", lambda e: e),)),
            ExactZero("Ediv(p, q) is the divided difference of E used by claim exact.regular_form",
                      lambda: sp.simplify(SF.expand_special(SF.Ediv(dp, dq)) - Ediv_closed(dp, dq))),
            ExactZero("the kernels' form, Sigma region by region and u^- = Sigma K(x, Sigma) once, "
                      "is the regular form in every region", lambda: _in_sigma_residual(patch)),
            NumericCompare("regular form vs the characteristic ODEs integrated at 30 digits", u,
                           _mp_reference(patch), _domain(patch, 12), n=12, dps=30, rel=True,
                           tol=sp.Float("1e-20")),
        ]
        def tie(P):
            return [NumericZero("regular form - paper's form (40 digits)", lambda: u - P,
                                _domain(patch, 15), n=64, dps=40, tol=sp.Float("1e-25"),
                                scale=sp.sqrt(sx ** 2 + sy ** 2) * a + (pg.__abs__() + pp.__abs__()) * a ** 2)]

        return ClaimBody(paper=paper, derived=u, extra={"Sigma": Sig}, checks=checks, tie=tie,
                         steps=[("Sigma, regular", Sig)])

    return _body


for _p in EQ:
    _regular_claim(_p)


def exact_kernel_args(with_s=False):
    """The arguments of the classic kernels (Sect. 4.1) and the camber ratio after the spin."""
    out = kernel_args(with_s)
    i = [o.name for o in out].index("phi") + 1
    out[i - 1] = Arg(phi_, "phi", "spin phi = phi_gamma + phi_psi", "1/m")
    out.insert(i, Arg(cg, "chi_gamma", "camber ratio chi_gamma = phi_gamma/phi (chi_psi = 1 - chi_gamma)", "-"))
    return out


def exact_kernel_conditions(patch, with_s=False):
    """The conditions of the classic kernels (patch, s >= 0) and those of the exact theory."""
    c = kernel_conditions(patch)
    c.append(Condition(sp.Lt(b * sp.Abs(cg * phi_), 1),
                       "b |chi_gamma phi| < 1: every point of the patch on the near side of the cambering "
                       "centre, y sgn(phi_gamma) < 1/|phi_gamma|", "54a/54b"))
    if patch == "ellipse":
        c.append(Condition(sp.Le(sp.Abs(cg * phi_) * (a ** 2 - b ** 2), b),
                           "a^2 <= b (b + 1/|phi_gamma|): the whole front half is the leading edge "
                           "(stated in the text of Sect. 3.3)", None))
    if with_s:
        c += kernel_conditions(patch, with_s=True)[len(kernel_conditions(patch)):]
    return c


def physical_sample(patch, n, seed):
    """``n`` seeded inputs (x, y, sigma_x, sigma_y, phi, chi_gamma, a, b) of the steady-state kernels
    over their whole domain: points of the patch, slips in [-0.3, 0.3], spins in [-20, 20] 1/m and
    chi_gamma in [0, 1], one point in six each with phi = 0, chi_gamma = 0, chi_gamma = 1 and
    phi ~ 1e-9; spins scaled so that b |phi_gamma| < 0.99 (54), and for the ellipse a reduced
    so that a^2 <= b (b + 1/|phi_gamma|) (Sect. 3.3)."""
    import numpy as np
    rng = np.random.default_rng(seed)
    a_, b_ = rng.uniform(0.04, 0.2, n), rng.uniform(0.03, 0.1, n)
    if patch == "ellipse":
        r, th = np.sqrt(rng.uniform(0, 1, n)), rng.uniform(0, 2 * np.pi, n)
        t, w = r * np.cos(th), r * np.sin(th)
    else:
        t, w = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
    sx_, sy_ = rng.uniform(-0.3, 0.3, n), rng.uniform(-0.3, 0.3, n)
    phi_v, cg_v = rng.uniform(-20, 20, n), rng.uniform(0, 1, n)
    k_ = rng.integers(0, 6, n)
    phi_v[k_ == 0] = 0.0
    cg_v[k_ == 1] = 0.0
    cg_v[k_ == 2] = 1.0
    phi_v[k_ == 3] *= 1e-9
    g_ = np.abs(cg_v * phi_v)
    bad = b_ * g_ >= 0.99
    phi_v[bad] *= 0.9 / (b_[bad] * g_[bad])
    if patch == "ellipse":
        g_ = np.abs(cg_v * phi_v)
        bad = g_ * (a_ * a_ - b_ * b_) > b_
        a_[bad] = np.sqrt(b_[bad] * (b_[bad] + 1 / g_[bad])) * 0.999
    return t * a_, w * b_, sx_, sy_, phi_v, cg_v, a_, b_


def _steady_kernel(patch):
    @kernel(f"exact_u_steady_{patch}", claim=f"exact.{patch}.regular")
    def _k():
        Sig, u = regular_in_sigma(patch, params="paper")
        return KernelSpec(
            doc=f"Steady-state bristle deflection u_t^- of the exact theory (Sect. 3, Eq. 27) on the "
                f"{patch} patch (Eq. {EQ[patch]}), vanishing sliding, and the distance Sigma(x) "
                f"travelled by the bristle since it entered the patch (Eq. 28a). Accurate at zero spin, "
                f"chi_gamma = 0 and chi_gamma = 1.",
            args=exact_kernel_args(), conditions=exact_kernel_conditions(patch),
            values=[Value(SIGMA, Sig)], domain=_kernels.exact_u(patch),
            outputs=[Output("ux", u[0], "longitudinal deflection u_x^-", "m"),
                     Output("uy", u[1], "lateral deflection u_y^-", "m"),
                     Output("Sigma", SIGMA, "distance travelled since the leading edge, Sigma(x)", "m")])


def _global_kernel(patch):
    @kernel(f"exact_u_{patch}", claim=f"exact.{patch}.regular")
    def _k():
        branches = regular_branches(patch, special=True, params="paper")
        Sig = sp.Piecewise(*[(sg, c) for sg, _, c in branches])
        s = S.s
        U0x, U0y = sp.Function("U_x0", real=True), sp.Function("U_y0", real=True)
        kw = dict(ediv=_ediv_special, sinc=SF.Sinc, phi=phi_, phi_psi=(1 - cg) * phi_)
        x0 = regular_x0(s, sinc=SF.Sinc, phi_gamma=cg * phi_)
        trans = (M.rotation_turn(s, (1 - cg) * phi_) * sp.Matrix([U0x(x0[0], x0[1]), U0y(x0[0], x0[1])])
                 + s * regular_K(s, **kw))
        u = [sp.Piecewise(*[(sp.Piecewise((ub[i], sg <= s), (trans[i], True)), c) for sg, ub, c in branches])
             for i in range(2)]
        return KernelSpec(
            doc=f"Bristle deflection of the exact theory with vanishing sliding after a step in the slips "
                f"at s = 0, Eqs. (36), (27), (33), on the {patch} patch (Eq. {EQ[patch]}): u_t^- "
                f"where Sigma(x) <= s, u_t^+ elsewhere. The initial condition must vanish on the leading "
                f"edge (Eq. 11) for the result to be continuous across the travelling edge.",
            args=exact_kernel_args(with_s=True), conditions=exact_kernel_conditions(patch, with_s=True),
            domain=_kernels.exact_u(patch, transient=True),
            callbacks=[Callback("ic", (U0x, U0y), ("x", "y"),
                                "initial deflection u_t0 at patch coordinates (x, y), in m")],
            outputs=[Output("ux", u[0], "longitudinal deflection u_x", "m"),
                     Output("uy", u[1], "lateral deflection u_y", "m"),
                     Output("Sigma", Sig, "distance travelled since the leading edge, Sigma(x)", "m")])


for _p in EQ:
    _steady_kernel(_p)
    _global_kernel(_p)
