r"""Appendix B.2-B.4 — the lemmata of the transient sliding solutions.

Lemmata B.1-B.7 state where the adhesion shear stress
:math:`q_y^{(a)} = k u_y^{(a)}` of the full-adhesion solutions (46), (51), (53)
may exceed the friction bounds :math:`\pm\mu q_z(\xi)`, and that a bristle which
reaches a bound keeps sliding until it leaves the patch.  They make the sliding
solutions (44), (50), (52) and the sets (47) well posed.  brushsym checks every
step of every proof, including those of B.4-B.7 that the paper omits.

**How an inequality is proved.** Every step "A ≤ B" or "A < B" is shown by a
*certificate* (:class:`brushsym.verification.checks.Certificate`): the gap :math:`B - A` is
written as :math:`\sum_i \lambda_i h_i + r`, where the :math:`h_i \ge 0` (or
:math:`> 0`) are the hypotheses of the step, the identity holds exactly, and the
signs of the multipliers :math:`\lambda_i` and of the remainder :math:`r` are
decided by SymPy's assumptions.  Where a sign depends on where :math:`\xi` lies,
the interval is written with non-negative slack variables (for
:math:`s \le \xi \le a`: :math:`\xi = s + v`, :math:`a = s + v + w`,
:math:`v, w \ge 0`), so that the decision covers the whole interval.  Each
lemma is proved case by case, on the steady-state part :math:`\xi < s` and on the
transient part :math:`\xi \ge s` of the solution, for both signs of the slip.

**Concavity (B.1, B.2) as the tangent-line inequality.** For a general pressure
:math:`q_z(\xi)` (one :math:`\eta` at a time), Assumption 4.2 enters only through

.. math::
    T(x, y) \triangleq q_z(x) + q_z'(x)(y - x) - q_z(y) > 0 \quad (y \neq x),
    \qquad q_z(0) = q_z(\xi_\mathscr{T}) = 0,

the tangent-line inequality of a strictly concave :math:`C^1` function (:math:`\ge 0`
for a concave one, Remark B.1).  The proofs use it at the three points
:math:`y = 0`, :math:`y = \xi - s` and :math:`y = \xi + \delta s`.  The pressure
:math:`q_z` and the initial condition :math:`u_{y0}` remain arbitrary functions.

**The parabola (B.3-B.7).** With (49), :math:`q_z = q_z^*\xi(2a-\xi)/a^2`, and the
critical spin :math:`\varphi^\mathrm{cr} = 2\mu q_z^*/(k a^2)` (text before Eq. 50),
the friction bound and the adhesion solution are polynomials and every step is
a polynomial identity with multipliers of decided sign.

**What does not hold as stated.** Lemma B.2 fails on the leading edge
:math:`\xi = 0`, where :math:`q_y^{(a)} = \mu q_z = 0` satisfies its hypothesis
trivially; Lemmata B.2 and B.7 do not restate the admissibility (48) of the
initial condition, which their proofs use through B.1 and B.6, and fail without
it; the last sentence of Remark B.2 holds only in the non-strict form of Remark
B.1.  Each is an erratum claim below with an exact counterexample, listed
with the other errata.  Under the extra hypotheses the lemmata are proved.
"""


import sympy as sp

from brushsym.symbolic import symbols as S
from brushsym.verification.checks import (
    CasesCover,
    Certificate,
    Counterexample,
    ExactEqual,
    ExactLimit,
    ExactSign,
    ExactZero,
    Hypothesis,
)
from brushsym.verification.claims import ClaimBody, claim

# ξ > 0 and s > 0: Lemmata B.1-B.7 hold for (ξ, s) ∈ (0, ξ_T] × R_{>0}
xi = sp.Symbol("xi", positive=True)
s = sp.Symbol("s", positive=True)
ds = sp.Symbol("delta_s", positive=True)  # the increment δs of the travelled distance
v, w = sp.symbols("v w", nonnegative=True)  # slack variables of the intervals
k, mu, a, qs = S.k, S.mu, S.a, S.qz_star
phi = S.phi
q = S.q_z  # the restriction q_z^(η)(ξ) for one fixed η: an arbitrary function
u0 = S.u_y0  # the initial condition u_y0 (one fixed η): an arbitrary function
sig_p = sp.Symbol("sigma_y", positive=True)  # σ_y > 0
sig_n = sp.Symbol("sigma_y", negative=True)  # σ_y < 0
sig_0 = sp.Symbol("sigma_y", nonnegative=True)  # σ_y ≥ 0 (Lemmata B.1, B.2)
#: for display: the adhesion stress q_y^(a)(xi, s), the tangent-line gap T(x, y)
QY = sp.Function("q_y^{(a)}")
TF = sp.Function("T")


def _lt(lhs, rhs):
    return sp.StrictLessThan(lhs, rhs, evaluate=False)


def _le(lhs, rhs):
    return sp.LessThan(lhs, rhs, evaluate=False)


def _gt(lhs, rhs):
    return sp.StrictGreaterThan(lhs, rhs, evaluate=False)


def _ge(lhs, rhs):
    return sp.GreaterThan(lhs, rhs, evaluate=False)


# --------------------------------------------------------------------------
# reading the printed implications: the proved cases are built from them
# --------------------------------------------------------------------------
def rel_gap(rel):
    """A relation as ``(h, strict)``: ``h > 0`` (strict) or ``h >= 0`` says the same."""
    if isinstance(rel, (sp.GreaterThan, sp.StrictGreaterThan)):
        return rel.lhs - rel.rhs, isinstance(rel, sp.StrictGreaterThan)
    if isinstance(rel, (sp.LessThan, sp.StrictLessThan)):
        return rel.rhs - rel.lhs, isinstance(rel, sp.StrictLessThan)
    raise ValueError(f"not an inequality: {sp.sstr(rel)}")


def split_premise(premise, sigma=None):
    """The premise of a printed implication as (sign relations of sigma_y, the other relations)."""
    sigma = S.sigma_y if sigma is None else sigma
    parts = list(premise.args) if isinstance(premise, sp.And) else [premise]
    sign = [r for r in parts if r.free_symbols == {sigma}]
    return sign, [r for r in parts if r not in sign]


def sign_symbol(signs, candidates, sigma=None):
    """The symbol of ``candidates`` (sigma_y with a sign assumption) whose assumption decides
    every printed sign relation of sigma_y true; a printed case matches one or fails."""
    sigma = S.sigma_y if sigma is None else sigma
    if len(signs) != 1:
        raise ValueError(f"a printed case needs one sign condition on {sigma}, got {signs}")
    for c in candidates:
        if signs[0].subs(sigma, c) is sp.true:
            return c
    raise ValueError(f"the sign condition {sp.sstr(signs[0])} matches none of {candidates}")


def bound_of(gap, stress):
    """'upper' when ``gap >= 0`` bounds ``stress`` from above (stress enters with -1), 'lower' (+1)."""
    c = sp.expand(gap).coeff(stress)
    if c == -1:
        return "upper"
    if c == 1:
        return "lower"
    raise ValueError(f"{sp.sstr(gap)} >= 0 is not a bound on {stress}")


def with_forms(expr, qy=None, qz=None, ic=None):
    """``expr`` with the abstract q_y^(a)(X, S), q_z(X), u_y0(X) replaced by the given
    callables (applied to their printed arguments)."""
    e = expr
    if qy is not None:
        e = e.replace(QY, qy)
    if qz is not None:
        e = e.replace(q, qz)
    if ic is not None:
        e = e.replace(u0, ic)
    return e


# --------------------------------------------------------------------------
# a general pressure: Assumption 4.2 as the tangent-line inequality
# --------------------------------------------------------------------------
def dq(x):
    """q_z'(x) for an argument x (a symbol or an expression)."""
    t = sp.Dummy("t")
    return sp.Subs(sp.Derivative(q(t), t), t, x) if x != xi else sp.Derivative(q(xi), xi)


def tangent(x, y):
    """T(x, y) = q_z(x) + q_z'(x)(y - x) - q_z(y): > 0 for y != x under strict concavity."""
    return q(x) + dq(x) * (y - x) - q(y)


#: Assumption 4.2: q_z = 0 on the boundary (the leading edge xi = 0 is the one the proofs use)
BOUNDARY = [(q(0), 0)]


def qy_lateral(sig, region, at=None):
    """q_y^(a) = k u_y^(a) of (46) on the steady part (xi < s) or the transient part (xi >= s);
    ``at = (X, Sd)`` evaluates at (X, Sd), the bristle that is at xi at s being at xi + δs at s + δs."""
    X, Sd = at if at is not None else (xi, s)
    if region == "steady":
        return k * sig * X
    return k * sig * Sd + k * u0(X - Sd)


def _tangent_hyps(strict):
    return {"T(xi, 0)": Hypothesis("T(xi, 0)", tangent(xi, 0), strict),
            "T(xi, xi - s)": Hypothesis("T(xi, xi - s)", tangent(xi, xi - s), strict),
            "T(xi, xi + delta_s)": Hypothesis("T(xi, xi + delta_s)", tangent(xi, xi + ds), strict)}


#: the four implications of (76): (label, sign of sigma_y, bound, condition on the slope)
B1_CASES = [("76a", 1, "upper", "slope"), ("76b", 1, "lower", "minus slope"),
            ("76c", -1, "lower", "slope"), ("76d", -1, "upper", "minus slope")]


def _b1_condition(kappa, which):
    """(76): k|sigma_y| <= mu q_z'(xi) ('slope') or k|sigma_y| >= -mu q_z'(xi) ('minus slope'), as h >= 0."""
    return mu * dq(xi) - kappa if which == "slope" else kappa + mu * dq(xi)


def _gap(qy, bound, X=xi):
    """Gap of the friction bound: mu q_z - q_y ('upper', q_y < mu q_z) or mu q_z + q_y ('lower')."""
    return mu * q(X) - qy if bound == "upper" else mu * q(X) + qy


def _ic_hyp(bound, X, qz_of=None, strict=False):
    """(48) at X, on the side the bound needs: mu q_z(X) -+ k u_y0(X) >= 0."""
    Q = q(X) if qz_of is None else qz_of(X)
    sgn = 1 if bound == "upper" else -1
    return Hypothesis("IC (48)", mu * Q - sgn * k * u0(X), strict)


def lemma_b1_checks(strict=True, chain=True):
    """The certificates of (77)-(80) for the four implications (76), both parts of the solution
    (with ``chain=False`` only the steps: the chains come from the printed form, :func:`b1_tied`)."""
    T = _tangent_hyps(strict)
    checks, steps = [], []
    for lab, sg, bound, which in B1_CASES:
        sig = sig_0 if sg > 0 else sig_n
        kappa = k * sp.Abs(sig)
        cond = Hypothesis(f"condition of ({lab})", _b1_condition(kappa, which))
        rel = ("<" if strict else "<=") if bound == "upper" else (">" if strict else ">=")
        eqs = ("77", "78") if which == "slope" else ("79", "80")
        # steady part, xi < s: (77)/(79)
        qy = qy_lateral(sig, "steady")
        bnd = mu * q(xi) if bound == "upper" else -mu * q(xi)
        f = sg if which == "slope" else -sg  # the slope bound: k|sigma_y| xi <= +-mu q_z'(xi) xi
        mid = f * mu * dq(xi) * xi
        sgn = 1 if bound == "upper" else -1
        checks.append(Certificate(
            f"({lab}), xi in (0, s), ({eqs[0]}) step 1: q_y = {'' if sg > 0 else '-'}k|sigma_y| xi "
            f"{'<=' if bound == 'upper' else '>='} {'' if f > 0 else '-'}mu q_z'(xi) xi, by the condition",
            sgn * (mid - qy), [cond], {cond.label: xi}, strict=False))
        checks.append(Certificate(
            f"({lab}), xi in (0, s), ({eqs[0]}) step 2: {'' if f > 0 else '-'}mu q_z'(xi) xi {rel} "
            f"{'' if bound == 'upper' else '-'}mu q_z(xi), by T(xi, 0) and q_z(0) = 0",
            sgn * (bnd - mid), [T["T(xi, 0)"]], {"T(xi, 0)": mu}, strict=strict, given=BOUNDARY))
        if chain:
            checks.append(Certificate(
                f"({lab}), xi in (0, s): q_y {rel} {'' if bound == 'upper' else '-'}mu q_z (chain of ({eqs[0]}))",
                _gap(qy, bound), [cond, T["T(xi, 0)"]], {cond.label: xi, "T(xi, 0)": mu}, strict=strict,
                given=BOUNDARY))
        steps.append((f"({lab}), steady part xi < s ({eqs[0]})",
                      [_le(qy, mid) if bound == "upper" else _ge(qy, mid),
                       (_lt if strict else _le)(mid, bnd) if bound == "upper" else (_gt if strict else _ge)(mid, bnd)]))
        # transient part, s <= xi: (78)/(80)
        qy = qy_lateral(sig, "transient")
        ic = _ic_hyp(bound, xi - s)
        mid = f * mu * dq(xi) * s + sgn * mu * q(xi - s)
        checks.append(Certificate(
            f"({lab}), xi in [s, xi_T], ({eqs[1]}) step 1: by the condition and the IC (48)",
            sgn * (mid - qy), [cond, ic], {cond.label: s, ic.label: 1}, strict=False))
        checks.append(Certificate(
            f"({lab}), xi in [s, xi_T], ({eqs[1]}) step 2: by T(xi, xi - s)",
            sgn * (bnd - mid), [T["T(xi, xi - s)"]], {"T(xi, xi - s)": mu}, strict=strict))
        if chain:
            checks.append(Certificate(
                f"({lab}), xi in [s, xi_T]: q_y {rel} {'' if bound == 'upper' else '-'}mu q_z (chain of ({eqs[1]}))",
                _gap(qy, bound), [cond, ic, T["T(xi, xi - s)"]],
                {cond.label: s, ic.label: 1, "T(xi, xi - s)": mu}, strict=strict))
        steps.append((f"({lab}), transient part xi >= s ({eqs[1]})",
                      [_le(qy, mid) if bound == "upper" else _ge(qy, mid),
                       (_lt if strict else _le)(mid, bnd) if bound == "upper" else (_gt if strict else _ge)(mid, bnd)]))
    return checks, steps


def _paper_76():
    """(76a)-(76d) as printed: (sign of sigma_y and the condition) imply the bound."""
    sy = S.sigma_y
    kap = k * sp.Abs(sy)
    qy = QY(xi, s)
    return [sp.Implies(sp.And(_ge(sy, 0), _le(kap, mu * dq(xi))), _lt(qy, mu * q(xi))),
            sp.Implies(sp.And(_ge(sy, 0), _ge(kap, -mu * dq(xi))), _gt(qy, -mu * q(xi))),
            sp.Implies(sp.And(_lt(sy, 0), _le(kap, mu * dq(xi))), _gt(qy, -mu * q(xi))),
            sp.Implies(sp.And(_lt(sy, 0), _ge(kap, -mu * dq(xi))), _lt(qy, mu * q(xi)))]


B1_LABELS = ("76a", "76b", "76c", "76d")


def b1_tied(paper, strict=True):
    """The proof of (76) built from the printed implications ``paper`` (four, in the order
    (76a)-(76d)): the sign condition of each chooses sigma_y >= 0 or < 0, its other premise is
    the certificate's hypothesis, its conclusion (relation and strictness) is the gap proved, on
    the steady part (by the condition and T(xi, 0)) and on the transient part (by the condition,
    the IC (48) and T(xi, xi - s)).  A printed case whose conclusion does not follow fails."""
    T = _tangent_hyps(strict)
    if len(paper) != len(B1_LABELS):
        raise ValueError(f"(76) has {len(B1_LABELS)} implications, the transcription {len(paper)}")
    checks = [CasesCover("the steady and the transient part cover every (xi, s): xi < s or xi >= s",
                         sp.true, [("steady", _lt(xi, s)), ("transient", _ge(xi, s))])]
    table = {row[0]: row for row in B1_CASES}
    for lab, impl in zip(B1_LABELS, paper):
        checks.append(_b1_steps_tied(lab, impl, table.get(lab)))
        signs, rest = split_premise(impl.args[0])
        sig = sign_symbol(signs, (sig_0, sig_n))
        if len(rest) != 1:
            raise ValueError(f"({lab}) as printed has one condition besides the sign, got {rest}")
        h, hs = rel_gap(rest[0].subs(S.sigma_y, sig))
        cond = Hypothesis(f"condition of ({lab}) as printed", h, hs)
        gap, strict_c = rel_gap(impl.args[1])
        bound = bound_of(gap, QY(xi, s))
        rel = sp.sstr(impl.args[1])
        for region in ("steady", "transient"):
            g = with_forms(gap.subs(S.sigma_y, sig), qy=lambda X, Sd, r=region: qy_lateral(sig, r, at=(X, Sd)))
            if region == "steady":
                hyps, mults = [cond, T["T(xi, 0)"]], {cond.label: xi, "T(xi, 0)": mu}
                where = "xi in (0, s)"
            else:
                ic = _ic_hyp(bound, xi - s)
                hyps = [cond, ic, T["T(xi, xi - s)"]]
                mults = {cond.label: s, ic.label: 1, "T(xi, xi - s)": mu}
                where = "xi in [s, xi_T]"
            checks.append(Certificate(f"({lab}) as printed, {where}: {rel} (sigma_y "
                                      f"{'>= 0' if sig is sig_0 else '< 0'})", g, hyps, mults,
                                      strict=strict_c, given=BOUNDARY))
    return checks


def _b1_steps_tied(lab, impl, row):
    """The case ``row`` of the table of steps (77)-(80) (:data:`B1_CASES`) is the printed
    implication ``impl``: the same sign of sigma_y, condition and conclusion (on the steady part).
    A printed case without steps, or with the steps of another case, fails."""
    name = f"({lab}) as printed: the steps (77)-(80) shown are its steps"
    if row is None:
        return ExactZero(name + " (the table of steps has no such case)", sp.S.One)
    _, sg, bound, which = row
    signs, rest = split_premise(impl.args[0])
    sig = sign_symbol(signs, (sig_0, sig_n))
    sig_t = sig_0 if sg > 0 else sig_n
    h, _ = rel_gap(rest[0].subs(S.sigma_y, sig))
    gap, _ = rel_gap(impl.args[1])
    g = with_forms(gap.subs(S.sigma_y, sig), qy=lambda X, Sd: qy_lateral(sig, "steady", at=(X, Sd)))
    return ExactEqual(name, sp.Matrix([_b1_condition(k * sp.Abs(sig_t), which),
                                       _gap(qy_lateral(sig_t, "steady"), bound)]), sp.Matrix([h, g]))


@claim("lemma.B1", equations=["76", "77", "78", "79", "80"], section="B.2",
       title="Lemma B.1: where the adhesion stress of pure lateral slip may exceed the bounds",
       statement="For a pressure satisfying Assumption 4.2 (encoded as the tangent-line inequality "
                 "T(x, y) > 0 and q_z(0) = 0) and an admissible IC (48), the adhesion stress q_y of (46) "
                 "stays strictly inside the concordant bound where k|sigma_y| <= mu dq_z/dxi and inside the "
                 "discordant bound where k|sigma_y| >= -mu dq_z/dxi, for every xi in (0, xi_T] and s > 0, "
                 "both signs of sigma_y (76a)-(76d): every step of (77)-(80) holds, with q_z and u_y0 "
                 "arbitrary functions.",
       paper_tex=r"\sigma_y \ge 0 \implies q_y^{(a)}(\boldsymbol{\xi}, s) < \mu q_z(\boldsymbol{\xi}), \quad "
                 r"k |\sigma_y| \le \mu \frac{\partial q_z(\boldsymbol{\xi})}{\partial \xi} \qquad (76a)")
def _lemma_b1(paper=None):
    checks, steps = lemma_b1_checks(strict=True, chain=False)
    # the parabola (49) satisfies the encoding: T(x, y) = q_z^* (y - x)^2 / a^2 > 0 for y != x
    X, Y = sp.symbols("x y", real=True)
    par = qs * X * (2 * a - X) / a ** 2
    T_par = par + par.diff(X) * (Y - X) - par.subs(X, Y)
    checks.append(ExactEqual("the parabola (49) satisfies the tangent-line inequality: "
                             "T(x, y) = q_z^* (y - x)^2 / a^2", T_par, qs * (Y - X) ** 2 / a ** 2))
    return ClaimBody(
        paper=_paper_76() if paper is None else paper, tie=b1_tied,
        derived=[sp.Eq(TF(X, Y), tangent(X, Y))],
        steps=[("Assumption 4.2 encoded: T(x, y) > 0 for y != x; q_z(0) = 0", sp.Eq(TF(X, Y),
                                                                                 tangent(X, Y))),
               ("Adhesion stress (46): steady part, transient part",
                [sp.Eq(sp.Symbol("q_y^-"), qy_lateral(S.sigma_y, "steady")),
                 sp.Eq(sp.Symbol("q_y^+"), qy_lateral(S.sigma_y, "transient"))])] + steps,
        notes="sigma_y >= 0 in (76a), (76b) and sigma_y < 0 in (76c), (76d); k|sigma_y| is written with "
              "the sign of the symbol. The certificates of (76a)-(76d) themselves are built from the "
              "printed implications (their sign, condition and conclusion); each step names the "
              "hypotheses its certificate combines.",
        checks=checks)


@claim("lemma.B1.concavity", equations=["76", "47"], section="B.2",
       title="Lemma B.1 needs the concavity of Assumption 4.2",
       statement="For the non-concave pressure q_z = 4 q_z^* xi^2 (L - xi)/L^3 (zero at both ends, "
                 "positive inside), the implication (76a) fails: with k sigma_y = mu dq_z/dxi at xi = L/4 the "
                 "steady-state stress exceeds the bound, q_y > mu q_z.")
def _lemma_b1_concavity():
    L = sp.Symbol("L", positive=True)
    X = sp.Symbol("xi", positive=True)
    qq = 4 * qs * X ** 2 * (L - X) / L ** 3
    kap = mu * qq.diff(X)  # the condition of (76a) with equality
    resid = kap * X - mu * qq  # q_y - mu q_z on the steady part; (76a) says < 0
    pt = {X: sp.Rational(1, 4), L: 1, mu: 1, qs: 1, s: 1}
    # (76a): k sigma_y = kap >= 0, the condition k|sigma_y| <= mu q_z'(xi) (with equality), the
    # steady part xi < s, xi in (0, L]
    premises = [("sigma_y >= 0 (k sigma_y = mu q_z'(xi))", _ge(kap, 0)),
                ("condition of (76a): k|sigma_y| <= mu q_z'(xi)", _le(sp.Abs(kap), mu * qq.diff(X))),
                ("steady part xi < s", _lt(X, s)), ("xi in (0, L]", _le(X, L))]

    return ClaimBody(
        paper=None, derived=sp.Eq((QY(X, s) - mu * q(X)), sp.factor(resid)),
        steps=[("pressure", sp.Eq(q(X), qq)), ("second derivative", sp.Eq(sp.Derivative(q(X), X, 2), sp.factor(qq.diff(X, 2)))),
               ("q_y - mu q_z at k sigma_y = mu q_z'(xi), steady part", sp.factor(resid))],
        checks=[
            ExactSign("the pressure is convex near the leading edge: q_z''(L/4) > 0",
                      lambda: qq.diff(X, 2).subs(X, L / 4), "positive"),
            Counterexample("(76a) for the non-concave pressure: q_y - mu q_z < 0", resid, pt, premises,
                           inequality=True, note="the concavity hypothesis cannot be dropped"),
        ])


# --------------------------------------------------------------------------
# Lemma B.2 and Remark B.1
# --------------------------------------------------------------------------
#: the four implications of (81): (label, sign of sigma_y, bound reached at (xi, s))
B2_CASES = [("81a", 1, "upper"), ("81b", 1, "lower"), ("81c", -1, "upper"), ("81d", -1, "lower")]


def b1_sliding_condition(sig, bound):
    """What the contrapositive of Lemma B.1 gives where q_y^(a) of (46) has reached ``bound``
    ('upper': q_y >= mu q_z, 'lower': q_y <= -mu q_z) at xi > 0, as ``h`` with h > 0 (h >= 0 for a
    concave pressure, Remark B.1): k|sigma_y| - mu q_z'(xi) on the bound concordant with the slip
    (contrapositive of (76a)/(76d)), -(k|sigma_y| + mu q_z'(xi)) on the discordant one ((76b)/(76c)).
    The sign of ``sig`` (a symbol with a sign assumption) chooses the case."""
    kappa = k * sp.Abs(sig)
    concordant = bool(sig.is_nonnegative) == (bound == "upper")
    return kappa - mu * dq(xi) if concordant else -(kappa + mu * dq(xi))


def lemma_b2_checks(strict=True, certificates=True):
    """(82), (83) for the four implications (81), both parts of the solution, for xi > 0 under (48)
    (with ``certificates=False`` only the step identities: the certificates come from the
    printed form, :func:`b2_tied`)."""
    T = _tangent_hyps(strict)["T(xi, xi + delta_s)"]
    checks, steps = [], []
    for lab, sg, bound in B2_CASES:
        sig = sig_0 if sg > 0 else sig_n
        b1 = Hypothesis(f"contrapositive of ({_b1_source(sig, bound)})", b1_sliding_condition(sig, bound), strict)
        sgn = 1 if bound == "upper" else -1
        for region in ("steady", "transient"):
            now = qy_lateral(sig, region)
            later = qy_lateral(sig, region, at=(xi + ds, s + ds))
            start = Hypothesis(f"q_y(xi, s) {'>=' if bound == 'upper' else '<='} "
                               f"{'' if bound == 'upper' else '-'}mu q_z(xi)", sgn * now - mu * q(xi))
            checks.append(ExactEqual(f"({lab}), {region} part: q_y(xi + delta_s, s + delta_s) = q_y(xi, s) "
                                     f"+ k sigma_y delta_s", later, now + k * sig * ds))
            eq = "82" if bound == "upper" else "83"
            rel = (">" if strict else ">=") if bound == "upper" else ("<" if strict else "<=")
            if certificates:
                checks.append(Certificate(
                    f"({lab}), {region} part ({eq}): q_y(xi + delta_s, s + delta_s) "
                    f"{rel} {'' if bound == 'upper' else '-'}mu q_z(xi + delta_s), "
                    f"by the start, Lemma B.1 and T(xi, xi + delta_s)",
                    sgn * later - mu * q(xi + ds), [start, b1, T],
                    {start.label: 1, b1.label: ds, T.label: mu}, strict=strict))
        mid = sgn * mu * dq(xi) * ds + sgn * mu * q(xi)
        steps.append((f"({lab}) ({'82' if bound == 'upper' else '83'}), by {b1.label}: "
                      f"{b1.text()}",
                      [sp.Eq(QY(xi + ds, s + ds),
                             QY(xi, s) + k * sig * ds),
                       (_gt if bound == "upper" else _lt)(QY(xi + ds, s + ds), mid),
                       (_gt if bound == "upper" else _lt)(mid, sgn * mu * q(xi + ds))]))
    return checks, steps


def _b1_source(sig, bound):
    """The implication of (76) whose contrapositive gives the condition where ``bound`` is reached."""
    concordant = bool(sig.is_nonnegative) == (bound == "upper")
    return ("76a" if sig.is_nonnegative else "76d") if concordant else ("76b" if sig.is_nonnegative else "76c")


def _paper_81():
    """(81a)-(81d) as printed: (sign of sigma_y and the bound reached at (xi, s)) imply the bound
    strictly exceeded at (xi + delta_s, s + delta_s)."""
    sy = S.sigma_y
    qy, qyd = QY(xi, s), QY(xi + ds, s + ds)
    up = (_ge(qy, mu * q(xi)), _gt(qyd, mu * q(xi + ds)))
    lo = (_le(qy, -mu * q(xi)), _lt(qyd, -mu * q(xi + ds)))
    return [sp.Implies(sp.And(_ge(sy, 0), up[0]), up[1]), sp.Implies(sp.And(_ge(sy, 0), lo[0]), lo[1]),
            sp.Implies(sp.And(_lt(sy, 0), up[0]), up[1]), sp.Implies(sp.And(_lt(sy, 0), lo[0]), lo[1])]


B2_LABELS = ("81a", "81b", "81c", "81d")


def b2_cases_cover(paper):
    """The printed cases of (81) cover the lemma's hypothesis: whatever the sign of sigma_y, a
    bound reached at (xi, s) (q_y >= mu q_z or q_y <= -mu q_z) is the premise of a case."""
    qy = QY(xi, s)
    return CasesCover("(81a)-(81d) as printed cover every sign of sigma_y and both bounds",
                      sp.Or(_ge(qy, mu * q(xi)), _le(qy, -mu * q(xi))),
                      [(lab, impl.args[0]) for lab, impl in zip(B2_LABELS, paper)])


def _b2_steps_tied(lab, impl, row):
    """The case ``row`` of the table of steps (82), (83) (:data:`B2_CASES`) is the printed
    implication ``impl``: the same sign of sigma_y and the same bound reached (the same premise
    and the same contrapositive of Lemma B.1).  A printed case without steps fails."""
    name = f"({lab}) as printed: the steps (82), (83) shown are its steps"
    if row is None:
        return ExactZero(name + " (the table of steps has no such case)", sp.S.One)
    _, sg, bound_t = row
    signs, rest = split_premise(impl.args[0])
    sig = sign_symbol(signs, (sig_0, sig_n))
    sig_t = sig_0 if sg > 0 else sig_n
    h0, _ = rel_gap(rest[0])
    bound = {"lower": "upper", "upper": "lower"}[bound_of(h0, QY(xi, s))]
    start = with_forms(h0.subs(S.sigma_y, sig), qy=lambda X, Sd: qy_lateral(sig, "steady", at=(X, Sd)))
    sgn = 1 if bound_t == "upper" else -1
    return ExactEqual(name, sp.Matrix([b1_sliding_condition(sig_t, bound_t),
                                       sgn * qy_lateral(sig_t, "steady") - mu * q(xi)]),
                      sp.Matrix([b1_sliding_condition(sig, bound), start]))


def b2_tied(paper, strict=True):
    """The proof of (81) built from the printed implications ``paper``: the cases are shown to
    cover the hypothesis (:func:`b2_cases_cover`), and each printed case is proved as printed on
    both parts of the solution: its sign condition chooses sigma_y, its premise is the start
    hypothesis, the bound it reaches chooses the contrapositive of Lemma B.1, its conclusion is
    the gap certified (with T(xi, xi + delta_s))."""
    T = _tangent_hyps(strict)["T(xi, xi + delta_s)"]
    if len(paper) != len(B2_LABELS):
        raise ValueError(f"(81) has {len(B2_LABELS)} implications, the transcription {len(paper)}")
    checks = [b2_cases_cover(paper)]
    table = {row[0]: row for row in B2_CASES}
    for lab, impl in zip(B2_LABELS, paper):
        checks.append(_b2_steps_tied(lab, impl, table.get(lab)))
        signs, rest = split_premise(impl.args[0])
        sig = sign_symbol(signs, (sig_0, sig_n))
        if len(rest) != 1:
            raise ValueError(f"({lab}) as printed has one premise besides the sign, got {rest}")
        h0, hs0 = rel_gap(rest[0])
        # the premise q_y >= mu q_z (q_y bounded from below) says that the upper bound is reached
        bound = {"lower": "upper", "upper": "lower"}[bound_of(h0, QY(xi, s))]
        b1 = Hypothesis(f"contrapositive of ({_b1_source(sig, bound)})", b1_sliding_condition(sig, bound),
                        strict)
        gap, strict_c = rel_gap(impl.args[1])
        for region in ("steady", "transient"):
            form = lambda X, Sd, r=region: qy_lateral(sig, r, at=(X, Sd))  # noqa: E731
            start = Hypothesis(f"({lab}) premise as printed", with_forms(h0.subs(S.sigma_y, sig), qy=form),
                               hs0)
            checks.append(Certificate(
                f"({lab}) as printed, {region} part: {sp.sstr(impl.args[1])} (sigma_y "
                f"{'>= 0' if sig is sig_0 else '< 0'}), by the premise, {b1.label} and T(xi, xi + delta_s)",
                with_forms(gap.subs(S.sigma_y, sig), qy=form), [start, b1, T],
                {start.label: 1, b1.label: ds, T.label: mu}, strict=strict_c))
    return checks


@claim("lemma.B2", equations=["81", "82", "83"], section="B.2",
       title="Lemma B.2: a sliding bristle keeps sliding (pure lateral slip)",
       statement="Under Assumption 4.2 and an admissible IC (48), for xi in (0, xi_T], s > 0 and "
                 "delta_s > 0: if the adhesion stress of (46) has reached a friction bound at (xi, s), it is "
                 "strictly beyond it at (xi + delta_s, s + delta_s), both bounds and both signs of sigma_y "
                 "(81a)-(81d). Along the bristle q_y grows by k sigma_y delta_s, and (82), (83) follow from "
                 "Lemma B.1 and the tangent-line inequality. The lemma as printed (xi = 0 allowed, (48) "
                 "not restated) is refuted in claim lemma.B2.hypotheses.",
       paper_tex=r"\sigma_y \ge 0,\ q_y^{(a)}(\boldsymbol{\xi}, s) \ge \mu q_z(\boldsymbol{\xi}) \implies "
                 r"q_y^{(a)}(\xi + \delta s, \eta, s + \delta s) > \mu q_z(\xi + \delta s, \eta) \qquad (81a)")
def _lemma_b2(paper=None):
    checks, steps = lemma_b2_checks(strict=True, certificates=False)
    return ClaimBody(paper=_paper_81() if paper is None else paper, tie=b2_tied,
                     derived=sp.Eq(QY(xi + ds, s + ds) - QY(xi, s), k * S.sigma_y * ds),
                     steps=steps, checks=checks,
                     notes="The four cases are built from the printed implications and shown to cover every "
                           "sign of sigma_y and both bounds. The contrapositive of Lemma B.1 is used where the "
                           "paper writes 'owing to (76a)' ('(76b)'): it holds for xi > 0 and needs the "
                           "admissible IC (48), which B.1 assumes.")


def _parabola(X):
    return qs * X * (2 * a - X) / a ** 2


def _b2_refuted(lab, impl, point, region, ic=None, at_leading_edge=False):
    """A counterexample to the printed implication ``impl`` of (81) for the parabola (49): its
    premise (sign of sigma_y, bound reached) and the domain of the lemma are decided at the
    point, and its conclusion is refuted there.  ``at_leading_edge`` puts xi = 0 (the printed
    lemma allows xi in the patch, the symbol xi is positive)."""
    sub = {xi: 0} if at_leading_edge else {}
    form = lambda X, Sd: qy_lateral(S.sigma_y, region, at=(X, Sd))  # noqa: E731

    def conc(e):
        return with_forms(e, qy=form, qz=_parabola, ic=ic).subs(sub)

    premise = conc(impl.args[0])
    gap, strict = rel_gap(impl.args[1])
    X = sp.S.Zero if at_leading_edge else xi
    domain = [("xi in the patch [0, 2a]", sp.And(_ge(X, 0), _le(X, 2 * a))),
              ("xi + delta_s in (0, 2a]", _le(X + ds, 2 * a)),
              (f"the {region} part", _lt(X, s) if region == "steady" else _ge(X, s))]
    return Counterexample(f"({lab}) as printed{' at xi = 0' if at_leading_edge else ' inside the patch'}: "
                          f"{sp.sstr(impl.args[1])} fails", -conc(gap), point,
                          premises=[(f"premise of ({lab}) as printed", premise)] + domain,
                          inequality="strict" if strict else True)


def _lemma_b2_hypotheses_tie(ic_scale=1):
    def tie(paper):
        par = _parabola
        cases = dict(zip(B2_LABELS, paper))
        p0 = {k: 1, S.sigma_y: sp.Rational(1, 10), mu: 1, qs: 1, a: 1, ds: sp.Rational(1, 10), s: 1}
        # inside, with an IC violating (48): transient part, q_y(xi, s) = mu q_z(xi) exactly,
        # u_y0(xi - s) = (mu q_z(xi) - k sigma s)/k (a constant IC)
        u_bad = ic_scale * (mu * par(xi) - k * S.sigma_y * s) / k
        p1 = {k: 1, S.sigma_y: sp.Rational(1, 10), mu: 1, qs: 1, a: 1, xi: sp.Rational(1, 5),
              s: sp.Rational(1, 10), ds: sp.Rational(1, 10)}
        return [_b2_refuted("81a", cases["81a"], p0, "steady", at_leading_edge=True),
                _b2_refuted("81b", cases["81b"], p0, "steady", at_leading_edge=True),
                _b2_refuted("81a", cases["81a"], p1, "transient", ic=sp.Lambda(sp.Dummy("t"), u_bad))]
    return tie


@claim("lemma.B2.hypotheses", equations=["81"], section="B.2",
       title="Lemma B.2 needs xi > 0 and the admissible IC (48)",
       statement="As printed, Lemma B.2 allows xi = 0 and does not assume (48). On the leading edge "
                 "q_y(0, s) = mu q_z(0) = 0 satisfies both hypotheses of (81a), (81b), and for the parabola (49) "
                 "(81a) fails for k sigma_y < 2 mu q_z^*/a - mu q_z^* delta_s/a^2 while (81b) fails for every "
                 "sigma_y >= 0. Inside the patch, an IC violating (48) puts q_y(xi, s) on the bound where "
                 "k|sigma_y| < mu dq_z/dxi, and (81a) fails again. The counterexamples are built from the "
                 "printed implications, and each point is shown to satisfy the printed premise.",
       erratum=True,
       erratum_text="Lemma B.2 (and the non-strict (81) of Remark B.1) holds for xi in (0, xi_T] and an initial "
                    "condition satisfying (48), as its proof (through Lemma B.1) requires; as printed it allows "
                    "xi = 0, where q_y = mu q_z = 0 satisfies the hypotheses of (81a) and (81b) trivially and "
                    "the conclusions fail, and it does not restate (48), without which (81a) fails inside the "
                    "patch. Sect. 4.2 requires (48) of every IC with limited friction, so the second condition "
                    "is a standing assumption made explicit.")
def _lemma_b2_hypotheses(paper=None, ic_scale=1):
    par = _parabola
    later0 = k * sig_0 * ds
    X0 = xi - s
    u_bad = ic_scale * (mu * par(xi) - k * sig_0 * s) / k
    p1 = {k: 1, sig_0: sp.Rational(1, 10), mu: 1, qs: 1, a: 1, xi: sp.Rational(1, 5), s: sp.Rational(1, 10),
          ds: sp.Rational(1, 10)}
    return ClaimBody(
        paper=_paper_81() if paper is None else paper, derived=None, tie=_lemma_b2_hypotheses_tie(ic_scale),
        steps=[("on the leading edge: q_y(0, s) = k sigma_y 0 = 0 = mu q_z(0)", sp.Eq(qy_lateral(sig_0, "steady").subs(xi, 0), 0)),
               ("after delta_s: q_y(delta_s, s + delta_s) - mu q_z(delta_s) (parabola 49)",
                sp.factor(later0 - mu * par(ds))),
               ("inside: IC with q_y(xi, s) = mu q_z(xi), i.e. k u_y0(xi - s) = mu q_z(xi) - k sigma_y s", sp.Eq(k * u0(X0), k * u_bad)),
               ("(48) fails for it: k u_y0(xi - s) - mu q_z(xi - s)", sp.factor(k * u_bad - mu * par(X0)))],
        checks=[
            ExactZero("on the leading edge q_y(0, s) - mu q_z(0) = 0: the hypothesis of (81a) and (81b) holds",
                      lambda: qy_lateral(sig_0, "steady").subs(xi, 0) - mu * par(sp.S.Zero)),
            ExactSign("(81b) at xi = 0 fails for every sigma_y >= 0: q_y(delta_s, s + delta_s) + mu q_z(delta_s) > 0",
                      lambda: (later0 + mu * par(ds)).subs(a, ds + w), "positive"),
            ExactSign("the IC of the second counterexample violates (48) at xi - s = 1/10",
                      lambda: (k * u_bad - mu * par(X0)).subs(p1), "positive"),
        ])


@claim("remark.B1", equations=["76", "81"], section="B.2",
       title="Remark B.1: concave, not strictly concave pressure",
       statement="If q_z is only concave (T(x, y) >= 0), the implications (76) hold with non-strict "
                 "conclusions for every (xi, s) in P x R>0 (at xi = 0 both sides vanish), and so do (81) for "
                 "xi > 0 under (48): the contrapositive of (76) stays strict there, because the condition "
                 "enters (77)-(80) with the positive multipliers xi and s.")
def _remark_b1():
    checks, steps = lemma_b1_checks(strict=False)
    c2, st2 = lemma_b2_checks(strict=False)
    # the contrapositive used by (81) under mere concavity: a strict condition gives a strict (76)
    T = _tangent_hyps(False)
    for lab, sg, bound, which in B1_CASES:
        sig = sig_0 if sg > 0 else sig_n
        kappa = k * sp.Abs(sig)
        cond = Hypothesis(f"strict condition of ({lab})", _b1_condition(kappa, which), strict=True)
        ic = _ic_hyp(bound, xi - s)
        checks.append(Certificate(f"({lab}) with a strict condition stays strict, xi in (0, s), concave q_z",
                                  _gap(qy_lateral(sig, "steady"), bound), [cond, T["T(xi, 0)"]],
                                  {cond.label: xi, "T(xi, 0)": mu}, strict=True, given=BOUNDARY))
        checks.append(Certificate(f"({lab}) with a strict condition stays strict, xi in [s, xi_T], concave q_z",
                                  _gap(qy_lateral(sig, "transient"), bound), [cond, ic, T["T(xi, xi - s)"]],
                                  {cond.label: s, ic.label: 1, "T(xi, xi - s)": mu}, strict=True))
    for sig in (sig_0, sig_n):
        checks.append(ExactZero(f"at xi = 0 (sigma_y {'>= 0' if sig is sig_0 else '< 0'}): q_y = mu q_z = 0, "
                                f"the non-strict (76) hold with equality",
                                lambda sig=sig: qy_lateral(sig, "steady").subs(xi, 0) - mu * q(0), given=BOUNDARY))
    X, Y = sp.symbols("x y", real=True)
    return ClaimBody(paper=None, derived=_ge(TF(X, Y), 0), steps=steps + st2, checks=checks + c2)


def _semicircle(X):
    """A pressure C^1 only in the interior: q_z = q_z^* sqrt(xi (2a - xi))/a (a semi-ellipse)."""
    return qs * sp.sqrt(X * (2 * a - X)) / a


@claim("remark.B2", equations=["76"], section="B.2",
       title="Remark B.2: pressure C^1 only in the interior",
       statement="For a pressure C^1 only in the interior, e.g. q_z = q_z^* sqrt(xi (2a - xi))/a, the "
                 "conditions of (76) are not defined on the boundary (dq_z/dxi is unbounded there), while the "
                 "proof of Lemma B.1 only uses the tangent line at the interior point xi, which this pressure "
                 "satisfies strictly: Lemma B.1 holds on the interior.")
def _remark_b2():
    X, Y = sp.symbols("x y", real=True)
    U, V = sp.symbols("u v", real=True)  # u = x - a, v = y - a, |u|, |v| <= a
    fx, fy = sp.sqrt(a ** 2 - U ** 2), sp.sqrt(a ** 2 - V ** 2)
    # f T(x, y) = a^2 - u v - f(x) f(y) for f = sqrt(a^2 - (xi - a)^2) (q_z = q_z^* f / a):
    fT = fx ** 2 + fx * (-U / fx) * (V - U) - fx * fy

    return ClaimBody(
        paper=None, derived=sp.Eq(q(xi), _semicircle(xi)),
        steps=[("f T(x, y) with f = sqrt(a^2 - u^2), u = x - a, v = y - a", sp.Eq(sp.Function("f")(X) * TF(X, Y), sp.expand(fT))),
               ("(a^2 - u v)^2 - f(x)^2 f(y)^2", sp.factor(sp.expand((a ** 2 - U * V) ** 2 - fx ** 2 * fy ** 2)))],
        checks=[
            ExactLimit("dq_z/dxi is unbounded at the leading edge: 1/(dq_z/dxi) -> 0 as xi -> 0+",
                       lambda: 1 / _semicircle(xi).diff(xi), xi, 0, 0, dir="+"),
            ExactSign("dq_z/dxi > 0 on the front half (a = xi + w, w > 0)",
                      lambda: _semicircle(xi).diff(xi).subs(a, xi + sp.Symbol("w", positive=True)), "positive"),
            ExactEqual("f(x) T(x, y) = a^2 - u v - f(x) f(y)", lambda: sp.expand(fT), a ** 2 - U * V - fx * fy),
            ExactEqual("(a^2 - u v)^2 - (a^2 - u^2)(a^2 - v^2) = a^2 (u - v)^2: positive for y != x",
                       lambda: sp.expand((a ** 2 - U * V) ** 2 - fx ** 2 * fy ** 2), a ** 2 * (U - V) ** 2),
            ExactEqual("2(a^2 - u v) = (a^2 - u^2) + (a^2 - v^2) + (u - v)^2 >= 0, so f T >= 0 follows from the square",
                       2 * (a ** 2 - U * V), (a ** 2 - U ** 2) + (a ** 2 - V ** 2) + (U - V) ** 2),
        ])


@claim("remark.B2.nonstrict", equations=["76"], section="B.2",
       title="Remark B.2 for a concave, not strictly concave pressure",
       statement="The last sentence of Remark B.2 extends 'Lemma B.1 holds in the interior' to a concave, "
                 "not strictly concave pressure. For the trapezoid q_z = min(c xi, h, c(xi_T - xi)) the strict "
                 "(76a) fails at interior points of the ramp: with k sigma_y = mu c, q_y = mu q_z for "
                 "0 < xi < min(s, h/c). What holds is the non-strict form of Remark B.1, on all of (0, xi_T].",
       erratum=True,
       erratum_text="Remark B.2, last sentence: for a concave but not strictly concave pressure Lemma B.1 does "
                    "not hold in the interior as stated (strictly); the trapezoid pressure with k sigma_y = mu c "
                    "has q_y = mu q_z at interior points of its ramp. The non-strict implications of Remark B.1 "
                    "hold, and on the whole of (0, xi_T], not only in the interior.")
def _remark_b2_nonstrict():
    c, h = sp.symbols("c h", positive=True)
    ramp = c * xi  # the trapezoid on its first ramp 0 <= xi <= h/c
    qy = k * sig_0 * xi
    resid = qy - mu * ramp  # (76a) strict says < 0
    pt = {k: 1, sig_0: sp.Rational(1, 10), mu: 1, c: sp.Rational(1, 10), xi: sp.Rational(1, 20),
          h: sp.Rational(1, 100), s: 1}
    premises = [("condition of (76a): k sigma_y <= mu q_z'(xi) = mu c", _le(k * sig_0, mu * c)),
                ("xi on the ramp: xi <= h/c", _le(xi, h / c)), ("steady part xi < s", _lt(xi, s))]
    return ClaimBody(
        paper=None, derived=sp.Eq((QY(xi, s) - mu * q(xi)), resid.subs(sig_0, mu * c / k)),
        steps=[("trapezoid on its ramp", sp.Eq(q(xi), ramp)),
               ("condition of (76a) with equality", sp.Eq(k * sig_0, mu * c))],
        checks=[
            ExactZero("with k sigma_y = mu c: q_y - mu q_z = 0 on the ramp (xi < s)", lambda: resid.subs(sig_0, mu * c / k)),
            Counterexample("(76a) strictly, q_y - mu q_z < 0, at an interior point of the ramp", resid, pt,
                           premises, inequality="strict"),
        ])


# --------------------------------------------------------------------------
# the parabola (49): Lemmata B.3-B.7
# --------------------------------------------------------------------------
def qz_par(X):
    """(49)."""
    return _parabola(X)


#: critical spin (text before Eq. 50)
PHI_CR = 2 * mu * qs / (k * a ** 2)
phicr = sp.Symbol("varphi^cr", positive=True)


def qy_combined(sig, region, at=None):
    """q_y^(a) = k u_y^(a) of (53) ((51) for sigma_y = 0)."""
    X, Sd = at if at is not None else (xi, s)
    if region == "steady":
        return k * (sig * X + phi * X * (2 * a - X) / 2)
    return k * (sig * Sd + phi * Sd * (2 * a - 2 * X + Sd) / 2 + u0(X - Sd))


def _par_ic(bound, X, strict=False):
    return _ic_hyp(bound, X, qz_of=qz_par, strict=strict)


def _crit(sign, strict):
    """|phi| <= phi_cr (|phi| < phi_cr when strict) as phi_cr - phi >= 0 (sign=+1), phi_cr + phi >= 0."""
    return Hypothesis(f"phi_cr {'-' if sign > 0 else '+'} phi {'>' if strict else '>='} 0",
                      PHI_CR - sign * phi, strict)


def _paper_b3():
    """Lemma B.3 as printed: |phi| <= phi_cr gives |q_y| <= mu q_z on [0, a]; |phi| < phi_cr gives
    |q_y| < mu q_z on (0, a]."""
    qy = QY(xi, s)
    return [sp.Implies(_le(sp.Abs(phi), phicr), _le(sp.Abs(qy), mu * q(xi))),
            sp.Implies(_lt(sp.Abs(phi), phicr), _lt(sp.Abs(qy), mu * q(xi)))]


def abs_bound(rel):
    """``|E| <= B`` (``<``) as the two gaps ``{'upper': B - E, 'lower': B + E}`` and its strictness."""
    gap, strict = rel_gap(rel)
    absval = [t for t in sp.Add.make_args(sp.expand(gap)) if t.has(sp.Abs) and sp.expand(-t).func is sp.Abs]
    if len(absval) != 1:
        raise ValueError(f"{sp.sstr(rel)} is not a bound |E| <= B")
    E = absval[0].args[0] if absval[0].func is sp.Abs else sp.expand(-absval[0]).args[0]
    B_ = sp.expand(gap - absval[0])
    return {"upper": B_ - E, "lower": B_ + E}, strict


def b3_tied(paper):
    """The proof of Lemma B.3 built from its printed statements: each premise |phi| <= phi_cr
    (or <) gives the hypotheses phi_cr -+ phi >= 0 (> 0), each conclusion |q_y| <= mu q_z (or <)
    the two gaps certified on the steady part (0 < xi < s, xi <= a) and on the transient part
    (s <= xi <= a, by (84))."""
    interval_tr = {xi: s + v, a: s + v + w}
    D = s * (2 * a - 2 * xi + s)
    checks = [CasesCover("the steady and the transient part cover [0, a]: xi < s or xi >= s",
                         sp.true, [("steady", _lt(xi, s)), ("transient", _ge(xi, s))])]
    for impl in paper:
        crs, cs = abs_bound(impl.args[0].subs(phicr, PHI_CR))
        gaps, strict = abs_bound(impl.args[1])
        tag = sp.sstr(impl.args[0])
        for bound in ("upper", "lower"):
            cr = Hypothesis(f"{tag}: {sp.sstr(crs[bound])} {'>' if cs else '>='} 0", crs[bound], cs)
            g = {r: with_forms(gaps[bound], qy=lambda X, Sd, r=r: qy_combined(0, r, at=(X, Sd)), qz=qz_par)
                 for r in ("steady", "transient")}
            rel = ("<" if strict else "<=") if bound == "upper" else (">" if strict else ">=")
            pm = "" if bound == "upper" else "-"
            checks.append(Certificate(
                f"as printed, {tag}: steady part 0 < xi < s, xi <= a: q_y {rel} {pm}mu q_z", g["steady"],
                [cr], {cr.label: (k * xi * (2 * a - xi) / 2).subs(a, xi + w)}, strict=strict,
                given=[(a, xi + w)]))
            ic = _par_ic(bound, xi - s)
            checks.append(Certificate(
                f"as printed, {tag}: transient part s <= xi <= a: q_y {rel} {pm}mu q_z (84)", g["transient"],
                [cr, ic], {cr.label: (k * D / 2), ic.label: 1}, strict=strict,
                given=list(interval_tr.items())))
    return checks


def _paper_85():
    qy = QY(xi, s)
    return [sp.Implies(sp.Eq(phi, phicr), _le(qy, mu * q(xi))),
            sp.Implies(sp.Eq(phi, -phicr), _ge(qy, -mu * q(xi)))]


def b4_tied(paper):
    """The proof of (85) built from the printed implications: the premise phi = +-phi_cr is
    substituted, the printed conclusion is certified on the steady part (no hypothesis: the gap
    vanishes) and on the transient part (the gap is the IC margin (48))."""
    checks = []
    for lab, impl in zip(("85a", "85b"), paper):
        prem = impl.args[0]
        if not isinstance(prem, sp.Eq) or prem.lhs != phi:
            raise ValueError(f"({lab}) as printed is not a value of phi: {sp.sstr(prem)}")
        at = [(phi, prem.rhs.subs(phicr, PHI_CR))]
        gap, strict = rel_gap(impl.args[1])
        bound = bound_of(gap, QY(xi, s))
        g = {r: with_forms(gap, qy=lambda X, Sd, r=r: qy_combined(0, r, at=(X, Sd)), qz=qz_par)
             for r in ("steady", "transient")}
        checks.append(Certificate(f"({lab}) as printed, steady part: {sp.sstr(impl.args[1])} at {sp.sstr(prem)}",
                                  g["steady"], [], {}, strict=strict, given=at))
        ic = _par_ic(bound, xi - s)
        checks.append(Certificate(f"({lab}) as printed, transient part, any xi in [s, 2a]: "
                                  f"{sp.sstr(impl.args[1])} at {sp.sstr(prem)}, by the IC (48)",
                                  g["transient"], [ic], {ic.label: 1}, strict=strict, given=at))
    return checks


@claim("lemma.B3", equations=["84", "49", "51"], section="B.3",
       title="Lemma B.3: no sliding in the front half under non-supercritical spin",
       statement="For the parabola (49), sigma = 0, |phi| <= phi_cr and an admissible IC, "
                 "|q_y| <= mu q_z on [0, a] for every s > 0; strictly on (0, a] when |phi| < phi_cr. The chain "
                 "(84) holds step by step: the sign of s(2a - 2xi + s) on [s, a], the bound |phi| <= phi_cr, the "
                 "IC and the polynomial identity mu q_z^*/a^2 s(2a - 2xi + s) + mu q_z(xi - s) = mu q_z(xi).",
       paper_tex=r"\left| q_{y}^{(a)}(\xi,s) \right| \leq \frac{1}{2} k |\varphi| \, s(2a - 2\xi + s) + "
                 r"k |u_{y0}(\xi - s)| \leq \mu \frac{q_{z}^{*}}{a^{2}} s(2a - 2\xi + s) + \mu q_{z}(\xi - s) "
                 r"= \mu q_{z}(\xi)")
def _lemma_b3(paper=None):
    checks = []
    # steady part xi < s: q_y = (k phi / 2) xi (2a - xi) = (phi / phi_cr) mu q_z
    interval_tr = {xi: s + v, a: s + v + w}  # s <= xi <= a
    D = s * (2 * a - 2 * xi + s)
    checks.append(ExactZero("xi = 0: q_y = mu q_z = 0, the non-strict bound holds with equality",
                            lambda: sp.Matrix([qy_combined(0, "steady").subs(xi, 0), qz_par(sp.S.Zero)])))
    checks.append(ExactEqual("steady part: q_y = (phi/phi_cr) mu q_z(xi)",
                             qy_combined(0, "steady"), phi / PHI_CR * mu * qz_par(xi)))
    checks.append(ExactSign("(84) step 1: s(2a - 2xi + s) > 0 on s <= xi <= a (xi = s + v, a = s + v + w)",
                            lambda: D.subs(interval_tr, simultaneous=True), "positive"))
    Ab = Hypothesis("|phi| <= phi_cr", PHI_CR - sp.Abs(phi))
    ic_abs = Hypothesis("IC (48): |q_y0| <= mu q_z", mu * qz_par(xi - s) - k * sp.Abs(u0(xi - s)))
    checks.append(Certificate("(84) step 3: (k|phi|/2) s(2a - 2xi + s) + k|u_y0| <= mu q_z^*/a^2 s(2a - 2xi + s) "
                              "+ mu q_z(xi - s), by |phi| <= phi_cr and (48)",
                              (mu * qs / a ** 2 * D + mu * qz_par(xi - s)) - (k * sp.Abs(phi) / 2 * D
                                                                              + k * sp.Abs(u0(xi - s))),
                              [Ab, ic_abs], {Ab.label: k * D / 2, ic_abs.label: 1},
                              strict=False, given=list(interval_tr.items())))
    checks.append(ExactEqual("(84) step 4, the polynomial identity: mu q_z^*/a^2 s(2a - 2xi + s) + mu q_z(xi - s) "
                             "= mu q_z(xi)", mu * qs / a ** 2 * D + mu * qz_par(xi - s), mu * qz_par(xi)))
    return ClaimBody(
        paper=_paper_b3() if paper is None else paper, tie=b3_tied,
        derived=sp.Eq(mu * qs / a ** 2 * D + mu * qz_par(xi - s), mu * qz_par(xi)),
        steps=[("pressure (49) and critical spin", [sp.Eq(q(xi), qz_par(xi)), sp.Eq(phicr, PHI_CR)]),
               ("adhesion stress (51), steady and transient parts",
                [sp.Eq(sp.Symbol("q_y^-"), qy_combined(0, "steady")),
                 sp.Eq(sp.Symbol("q_y^+"), qy_combined(0, "transient"))]),
               ("the interval s <= xi <= a written with slack variables v, w >= 0",
                [sp.Eq(xi, s + v), sp.Eq(a, s + v + w)]),
               ("then 2a - 2xi + s", sp.expand((2 * a - 2 * xi + s).subs(interval_tr, simultaneous=True)))],
        notes="The triangle inequality of step 1 needs s(2a - 2xi + s) >= 0, i.e. xi <= a + s/2: this is "
              "where xi <= a enters (claim lemma.B3.sharp shows the bound failing past a + s/2). The two "
              "signs of q_y are certified separately, which is the triangle inequality made explicit.",
        checks=checks)


@claim("lemma.B3.sharp", equations=["84", "50"], section="B.3",
       title="Beyond xi = a + s/2 the bound of Lemma B.3 fails, also at critical spin",
       statement="With the admissible IC q_y0 = -mu q_z sgn(phi) (the discordant bound), "
                 "q_y + mu q_z sgn(phi) = k (|phi| + phi_cr) s (2a - 2xi + s) sgn(phi)/2 on the transient part, "
                 "which has the discordant sign for xi > a + s/2, for every |phi| <= phi_cr: the restriction of "
                 "Lemma B.3 to the front half cannot be dropped, and at phi = phi_cr it is the discordant bound "
                 "that is exceeded, as (50b) and Lemma B.4 say.")
def _lemma_b3_sharp():
    ph = sp.Symbol("varphi", positive=True)
    worst = k * (ph * s * (2 * a - 2 * xi + s) / 2) - mu * qz_par(xi - s)  # IC at the discordant bound
    sum_ = sp.factor(sp.expand(worst + mu * qz_par(xi)))
    pt = {k: 2, mu: 1, qs: 1, a: 1, ph: 1, s: sp.Rational(1, 2), xi: sp.Rational(3, 2)}  # phi = phi_cr = 1
    return ClaimBody(
        paper=None, derived=sp.Eq((QY(xi, s) + mu * q(xi)), sum_),
        steps=[("IC at the discordant bound, phi > 0", sp.Eq(k * u0(xi - s), -mu * qz_par(xi - s)))],
        checks=[
            ExactEqual("q_y + mu q_z = k (phi + phi_cr) s (2a - 2xi + s)/2", worst + mu * qz_par(xi),
                       k * (ph + PHI_CR) * s * (2 * a - 2 * xi + s) / 2),
            ExactSign("negative for xi = a + s/2 + v, v > 0", lambda: (worst + mu * qz_par(xi)).subs(
                xi, a + s / 2 + sp.Symbol("v", positive=True)), "negative"),
            ExactZero("the point is at critical spin: phi = phi_cr", lambda: (ph - PHI_CR).subs(pt)),
            Counterexample("|q_y| <= mu q_z at xi = 3a/2, s = a/2, phi = phi_cr: -(q_y + mu q_z) <= 0",
                           -(worst + mu * qz_par(xi)), pt,
                           [("|phi| <= phi_cr", _le(ph, PHI_CR)),
                            ("the IC k u_y0(xi - s) = -mu q_z(xi - s) is admissible (48)",
                             _le(sp.Abs(-mu * qz_par(xi - s)), mu * qz_par(xi - s))),
                            ("transient part s <= xi <= 2a", sp.And(_ge(xi, s), _le(xi, 2 * a)))],
                           inequality=True,
                           note="the discordant bound is exceeded past a + s/2"),
        ])


@claim("lemma.B4", equations=["85"], section="B.3",
       title="Lemma B.4: at critical spin only the discordant bound can be exceeded",
       statement="For the parabola (49), sigma = 0, phi = +-phi_cr and an admissible IC: q_y <= mu q_z for "
                 "phi = phi_cr (85a) and q_y >= -mu q_z for phi = -phi_cr (85b), for every xi in [0, 2a] and "
                 "s > 0 (the paper omits the proof). On the steady part q_y = +-mu q_z exactly; on the transient "
                 "part mu q_z - q_y = mu q_z(xi - s) - k u_y0(xi - s) by the identity of (84), with no condition "
                 "on xi.",
       paper_tex=r"\varphi = \varphi^{\rm cr} \implies q_y^{\rm (a)}(\xi, s) \le \mu q_z(\xi), \qquad "
                 r"\varphi = -\varphi^{\rm cr} \implies q_y^{\rm (a)}(\xi, s) \ge -\mu q_z(\xi)")
def _lemma_b4(paper=None):
    checks = []
    for lab, sg, bound in (("85a", 1, "upper"), ("85b", -1, "lower")):
        at = {phi: sg * PHI_CR}
        checks.append(ExactZero(f"({lab}) steady part: q_y = {'' if sg > 0 else '-'}mu q_z exactly (equality)",
                                lambda at=at, bound=bound: _gap(qy_combined(0, "steady"), bound).subs(
                                    q(xi), qz_par(xi)).subs(at)))
    return ClaimBody(paper=_paper_85() if paper is None else paper, tie=b4_tied,
                     derived=sp.Eq(mu * qz_par(xi) - qy_combined(0, "transient").subs(phi, PHI_CR),
                                   sp.expand(mu * qz_par(xi) - qy_combined(0, "transient").subs(phi, PHI_CR))),
                     notes="The paper's range '(xi, s) in [s, 2a] x R>0' is the transient part; the steady "
                           "part is covered too. The inequalities cannot be strict: equality on the steady part.",
                     checks=checks)


def _bristle_step(sig, region):
    """q_y at (xi + ds, s + ds) minus q_y at (xi, s), from (53)."""
    return sp.expand(qy_combined(sig, region, at=(xi + ds, s + ds)) - qy_combined(sig, region))


@claim("lemma.B5", equations=["50", "51"], section="B.3",
       title="Lemma B.5: a sliding bristle keeps sliding (pure spin)",
       statement="For the parabola (49), sigma = 0 and |phi| <= phi_cr: if |q_y(xi, s)| >= mu q_z(xi) at "
                 "xi in [a, 2a], then |q_y(xi + delta_s, s + delta_s)| >= mu q_z(xi + delta_s); strictly when "
                 "|phi| < phi_cr (the paper omits the proof). Along the bristle q_y changes by "
                 "(k phi/2) delta_s (2a - 2xi - delta_s) and the bound by (k phi_cr/2) delta_s (2a - 2xi - delta_s), "
                 "a negative factor for xi >= a; no condition on the IC is needed.")
def _lemma_b5():
    checks = []
    Dm = ds * (2 * xi + ds - 2 * a)  # = -delta_s (2a - 2xi - delta_s) >= 0 for xi >= a
    for region in ("steady", "transient"):
        checks.append(ExactEqual(f"{region} part: q_y(xi + delta_s, s + delta_s) - q_y(xi, s) = "
                                 f"(k phi/2) delta_s (2a - 2xi - delta_s)", _bristle_step(0, region),
                                 k * phi / 2 * ds * (2 * a - 2 * xi - ds)))
    checks.append(ExactEqual("mu q_z(xi + delta_s) - mu q_z(xi) = (k phi_cr/2) delta_s (2a - 2xi - delta_s)",
                             mu * qz_par(xi + ds) - mu * qz_par(xi), k * PHI_CR / 2 * ds * (2 * a - 2 * xi - ds)))
    checks.append(ExactSign("q_z >= 0 on [0, 2a] (with 2a = xi + w, w >= 0), so |q_y| >= mu q_z splits into "
                            "q_y >= mu q_z or q_y <= -mu q_z",
                            lambda: qz_par(xi).subs(a, (xi + w) / 2), "nonnegative"))
    for strict in (False, True):
        tag = "|phi| < phi_cr, strict" if strict else "|phi| <= phi_cr"
        for bound, sg in (("upper", 1), ("lower", -1)):
            cr = _crit(sg, strict)
            for region in ("steady", "transient"):
                now = qy_combined(0, region)
                later = qy_combined(0, region, at=(xi + ds, s + ds))
                start = Hypothesis(f"q_y(xi, s) {'>=' if sg > 0 else '<='} {'' if sg > 0 else '-'}mu q_z(xi)",
                                   sg * now - mu * qz_par(xi))
                checks.append(Certificate(
                    f"{tag}, {region} part, xi = a + v >= a: {'q_y >= mu q_z' if sg > 0 else 'q_y <= -mu q_z'} "
                    f"at (xi, s) gives it {'strictly ' if strict else ''}at (xi + delta_s, s + delta_s)",
                    sg * later - mu * qz_par(xi + ds), [start, cr],
                    {start.label: 1, cr.label: (k * Dm / 2).subs(xi, a + v)}, strict=strict,
                    given=[(xi, a + v)]))
    return ClaimBody(paper=None, derived=sp.Eq((QY(xi + ds, s + ds) - QY(xi, s)), k * phi / 2 * ds * (2 * a - 2 * xi - ds)),
                     steps=[("bristle at xi >= a: xi = a + v, v >= 0", sp.Eq(xi, a + v)),
                            ("then -(2a - 2xi - delta_s) delta_s", sp.expand(Dm.subs(xi, a + v)))],
                     notes="The statement has no equation number; it is keyed by the solutions (50), (51) it "
                           "concerns.",
                     checks=checks)


@claim("lemma.B5.front_half", equations=["50", "51"], section="B.3",
       title="Lemma B.5 needs xi >= a",
       statement="In the front half the conclusion of Lemma B.5 fails: on the leading edge q_y = mu q_z = 0 meets "
                 "the hypothesis |q_y| >= mu q_z, and one step later |q_y| = (|phi|/phi_cr) mu q_z < mu q_z for "
                 "|phi| < phi_cr.")
def _lemma_b5_front():
    # xi = 0 is put into the expressions (the symbol xi is positive; the weakened lemma allows 0)
    pt = {k: 2, mu: 1, qs: 1, a: 1, phi: sp.Rational(1, 2), s: 1, ds: sp.Rational(1, 10)}
    later0 = qy_combined(0, "steady", at=(xi + ds, s + ds))
    now0 = qy_combined(0, "steady").subs(xi, 0)
    premises = [("|phi| <= phi_cr", _le(sp.Abs(phi), PHI_CR)),
                ("|q_y(0, s)| >= mu q_z(0)", _ge(sp.Abs(now0), mu * qz_par(sp.S.Zero))),
                ("steady part: 0 < s, 0 + delta_s <= 2a", sp.And(_lt(0, s), _le(ds, 2 * a)))]
    return ClaimBody(
        paper=None, derived=sp.Eq(QY(ds, s + ds), sp.factor(later0.subs(xi, 0))),
        checks=[ExactZero("on the leading edge q_y(0, s) = mu q_z(0) = 0", lambda: qy_combined(0, "steady").subs(xi, 0)),
                Counterexample("from xi = 0, |q_y(delta_s, s + delta_s)| >= mu q_z(delta_s): "
                               "mu q_z(delta_s) - q_y(delta_s, s + delta_s) > 0 at phi = phi_cr/2",
                               -(later0 - mu * qz_par(xi + ds)).subs(xi, 0), pt, premises, inequality=True,
                               note="the restriction of Lemma B.5 to xi >= a cannot be dropped")])


#: (86): (label, sign of sigma_y, bound, the condition as h >= 0, the paper's condition (|sigma| ... ))
def _b6_cases():
    out = []
    for sig, sg in ((sig_p, 1), (sig_n, -1)):
        sgnphi = sp.Abs(phi) * sp.sign(sig * phi)
        conc = (PHI_CR - sgnphi) * (a - xi) - sp.Abs(sig)  # |sigma| <= (phi_cr - |phi| sgn(sigma phi))(a - xi)
        disc = sp.Abs(sig) - (PHI_CR + sgnphi) * (xi - a)  # |sigma| >= (phi_cr + |phi| sgn(sigma phi))(xi - a)
        if sg > 0:
            out += [("86a", sig, "upper", conc, (PHI_CR - phi) * (a - xi) - sig, 1),
                    ("86b", sig, "lower", disc, sig - (PHI_CR + phi) * (xi - a), -1)]
        else:
            out += [("86c", sig, "lower", conc, (PHI_CR + phi) * (a - xi) + sig, -1),
                    ("86d", sig, "upper", disc, -sig - (PHI_CR - phi) * (xi - a), 1)]
    return out


@claim("lemma.B6", equations=["86"], section="B.4",
       title="Lemma B.6: where the stress of lateral slip and spin may exceed the bounds",
       statement="For the parabola (49), sigma_y != 0, |phi| < phi_cr and an admissible IC, the adhesion "
                 "stress (53) is strictly inside the concordant bound where |sigma_y| <= (phi_cr - |phi| "
                 "sgn(sigma_y phi))(a - xi) and strictly inside the discordant bound where |sigma_y| >= (phi_cr "
                 "+ |phi| sgn(sigma_y phi))(xi - a), for every (xi, s) in (0, 2a] x R>0 (86a)-(86d) (the paper "
                 "omits the proof). The gap is k xi (condition) + (k/2) xi^2 (phi_cr -+ phi) on the steady part "
                 "and k s (condition) + (k/2) s^2 (phi_cr -+ phi) + (IC margin) on the transient part.",
       paper_tex=r"\sigma_y > 0 \implies q_y^{(a)}(\xi, s) < \mu q_z(\xi), \quad \left| \sigma_y \right| \le "
                 r"\left(\varphi^{cr} - |\varphi| \operatorname{sgn}(\sigma_y \varphi) \right) (a - \xi) \qquad (86a)")
def _lemma_b6():
    checks, steps = [], []
    for lab, sig, bound, paper_cond, cond_expr, csign in _b6_cases():
        checks.append(ExactEqual(f"({lab}): the paper's condition, for sigma_y {'> 0' if sig is sig_p else '< 0'}",
                                 lambda pc=paper_cond: sp.simplify(pc), cond_expr))
        cond = Hypothesis(f"condition of ({lab})", cond_expr)
        # concordant bound (same sign as sigma): phi_cr - sgn(sigma) phi; discordant: phi_cr + sgn(sigma) phi
        sgs = 1 if sig is sig_p else -1
        concordant = (bound == "upper") == (sgs > 0)
        cr = _crit(sgs if concordant else -sgs, True)
        for region, mult in (("steady", xi), ("transient", s)):
            gap = _gap(qy_combined(sig, region), bound).subs(q(xi), qz_par(xi))
            hyps, mults = [cond, cr], {cond.label: k * mult, cr.label: k * mult ** 2 / 2}
            if region == "transient":
                ic = _par_ic(bound, xi - s)
                hyps.append(ic)
                mults[ic.label] = 1
            checks.append(Certificate(
                f"({lab}), {region} part: q_y {'<' if bound == 'upper' else '>'} "
                f"{'' if bound == 'upper' else '-'}mu q_z", gap, hyps, mults, strict=True))
        steps.append((f"({lab}), sigma_y {'> 0' if sig is sig_p else '< 0'}: condition as h >= 0",
                      _ge(cond_expr.subs(PHI_CR, phicr), 0)))
    sp_ = sp.Symbol("sigma_y", positive=True)
    gap86a = k * xi * ((phicr - phi) * (a - xi) - sp_) + k * xi ** 2 * (phicr - phi) / 2
    checks.append(ExactEqual("the gap of (86a) on the steady part, as shown", mu * qz_par(xi)
                             - qy_combined(sp_, "steady"), gap86a.subs(phicr, PHI_CR)))
    return ClaimBody(paper=None, derived=sp.Eq(mu * q(xi) - QY(xi, s), gap86a), steps=steps, checks=checks,
                     notes="The derived form is the gap of (86a) on the steady part. "
                           "phi_cr = 2 mu q_z^*/(k a^2) is substituted throughout; the multipliers k xi, k s, "
                           "k xi^2/2, k s^2/2 are positive for xi, s > 0, so no restriction on xi in (0, 2a] "
                           "is needed beyond the condition itself.")


def _b7_cases():
    """(87): (label, sigma, bound reached, the contrapositive of (86) it needs as h > 0, crit sign)."""
    return [("87a", sig_p, "upper", "86a", sig_p - (PHI_CR - phi) * (a - xi), 1),
            ("87b", sig_p, "lower", "86b", (PHI_CR + phi) * (xi - a) - sig_p, -1),
            ("87c", sig_n, "upper", "86d", sig_n + (PHI_CR - phi) * (xi - a), 1),
            ("87d", sig_n, "lower", "86c", -sig_n - (PHI_CR + phi) * (a - xi), -1)]


@claim("lemma.B7", equations=["87"], section="B.4",
       title="Lemma B.7: a sliding bristle keeps sliding (lateral slip and spin)",
       statement="For the parabola (49), sigma_y != 0, |phi| < phi_cr and an admissible IC (48), for (xi, s) "
                 "in (0, 2a] x R>0 and delta_s > 0: a bound reached at (xi, s) is strictly exceeded at "
                 "(xi + delta_s, s + delta_s) (87a)-(87d) (the paper omits the proof). Along the bristle q_y "
                 "changes by k sigma_y delta_s + (k phi/2) delta_s (2a - 2xi - delta_s); the contrapositive of "
                 "Lemma B.6 and |phi| < phi_cr close each case. The IC condition (48), used through B.6, is not "
                 "restated by the paper (claim lemma.B7.ic).")
def _lemma_b7():
    checks = []
    for region in ("steady", "transient"):
        checks.append(ExactEqual(f"{region} part: q_y(xi + delta_s, s + delta_s) - q_y(xi, s) = k sigma_y delta_s "
                                 f"+ (k phi/2) delta_s (2a - 2xi - delta_s)", _bristle_step(S.sigma_y, region),
                                 k * S.sigma_y * ds + k * phi / 2 * ds * (2 * a - 2 * xi - ds)))
    for lab, sig, bound, src, b6, crs in _b7_cases():
        sg = 1 if bound == "upper" else -1
        h6 = Hypothesis(f"contrapositive of ({src})", b6, strict=True)
        cr = _crit(crs, True)
        for region in ("steady", "transient"):
            now = qy_combined(sig, region)
            later = qy_combined(sig, region, at=(xi + ds, s + ds))
            start = Hypothesis(f"q_y(xi, s) {'>=' if sg > 0 else '<='} {'' if sg > 0 else '-'}mu q_z(xi)",
                               sg * now - mu * qz_par(xi))
            checks.append(Certificate(
                f"({lab}), {region} part: q_y(xi + delta_s, s + delta_s) {'>' if sg > 0 else '<'} "
                f"{'' if sg > 0 else '-'}mu q_z(xi + delta_s), by the start, ({src}) and |phi| < phi_cr",
                sg * later - mu * qz_par(xi + ds), [start, h6, cr],
                {start.label: 1, h6.label: k * ds, cr.label: k * ds ** 2 / 2}, strict=True))
    return ClaimBody(paper=None, checks=checks,
                     derived=sp.Eq(QY(xi + ds, s + ds) - QY(xi, s),
                                   k * S.sigma_y * ds + k * phi / 2 * ds * (2 * a - 2 * xi - ds)),
                     steps=[(f"({lab}): by the contrapositive of ({src}), valid for xi in (0, 2a] under (48)",
                             _gt(b6.subs(PHI_CR, phicr), 0)) for lab, sig, bound, src, b6, crs in _b7_cases()])


@claim("lemma.B7.ic", equations=["87"], section="B.4",
       title="Lemma B.7 needs the admissible IC (48)",
       statement="Lemma B.7 as printed does not assume (48). With an IC violating it, q_y(xi, s) = mu q_z(xi) at a "
                 "point where |sigma_y| < (phi_cr - |phi| sgn(sigma_y phi))(a - xi), and (87a) fails: the bristle "
                 "falls back inside the bound.",
       erratum=True,
       erratum_text="Lemma B.7 holds under the admissible IC (48), which its proof needs through Lemma B.6; as "
                    "printed it omits the condition, and an IC violating (48) refutes (87a). Sect. 4.2 requires (48) "
                    "of every IC with limited friction, so this is a standing assumption made explicit.")
def _lemma_b7_ic(ic_scale=1):
    # phi_cr = 1 (k = 2, mu = q* = a = 1), phi = 0, sigma = 1/10, s = 1/10, xi = 1/5: u_y0 puts q_y on the bound
    # (``ic_scale`` scales that IC: only 1 puts the point on the bound, as the premise of (87a) needs)
    u_bad = ic_scale * (mu * qz_par(xi) - k * (sig_p * s + phi * s * (2 * a - 2 * xi + s) / 2)) / k
    ic = sp.Lambda(sp.Dummy("t"), u_bad)  # a constant IC, u_y0(t) = u_bad for every t
    now = with_forms(qy_combined(sig_p, "transient"), ic=ic)
    later = with_forms(qy_combined(sig_p, "transient", at=(xi + ds, s + ds)), ic=ic)
    pt = {k: 2, mu: 1, qs: 1, a: 1, phi: 0, sig_p: sp.Rational(1, 10), s: sp.Rational(1, 10),
          xi: sp.Rational(1, 5), ds: sp.Rational(1, 10)}
    # the premises of (87a) as printed (Lemma B.7 does not assume (48)), at the point
    premises = [("sigma_y > 0", _gt(sig_p, 0)), ("|phi| < phi_cr", _lt(sp.Abs(phi), PHI_CR)),
                ("premise of (87a): q_y(xi, s) >= mu q_z(xi)", _ge(now, mu * qz_par(xi))),
                ("(xi, s) in (0, 2a] x R>0, xi + delta_s <= 2a", sp.And(_le(xi, 2 * a), _le(xi + ds, 2 * a))),
                ("the transient part xi >= s, whose q_y the residual uses", _ge(xi, s))]
    return ClaimBody(
        paper=None, derived=sp.Eq(k * u0(xi - s), k * u_bad),
        checks=[
            ExactSign("the IC violates (48): k u_y0(xi - s) - mu q_z(xi - s) > 0",
                      lambda: (k * u_bad - mu * qz_par(xi - s)).subs(pt), "positive"),
            ExactSign("the condition of (86a) holds there, (phi_cr - phi)(a - xi) - sigma_y > 0",
                      lambda: ((PHI_CR - phi) * (a - xi) - sig_p).subs(pt), "positive"),
            Counterexample("(87a): q_y(xi + delta_s, s + delta_s) - mu q_z(xi + delta_s) > 0",
                           -(later - mu * qz_par(xi + ds)), pt, premises, inequality="strict"),
        ])
