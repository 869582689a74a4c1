"""Appendix B.2-B.4: the certificate check can fail, the lemma claims pass and their deliberately
wrong variants fail, the errata are refuted, the Assumption 4.2 validator raises clear errors, the
lemmata hold on random admissible inputs, and the figure agrees with its independent computation."""

import re

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from brushsym.symbolic import symbols as S
from brushsym.verification.checks import Certificate, Counterexample, Hypothesis, Method
from brushsym.verification.claims import REGISTRY
from brushsym.errors import InputError
from brushsym.symbolic.pressure import Pressure
from brushsym.verification.verify import run_claims

REGISTRY.load()
import brushsym.derivations.appB_lemmas as B  # noqa: E402

xi, s, ds, k, mu, a, qs, phi = B.xi, B.s, B.ds, B.k, B.mu, B.a, B.qs, B.phi


# ---------------------------------------------------------------------------
# the Certificate check kind
# ---------------------------------------------------------------------------
def _b1_pieces():
    kap = sp.Symbol("kappa", nonnegative=True)
    cond = Hypothesis("slope", mu * B.dq(xi) - kap)
    tang = Hypothesis("T(xi, 0)", B.tangent(xi, 0), strict=True)
    return kap, cond, tang


def test_certificate_proves_step_77():
    kap, cond, tang = _b1_pieces()
    r = Certificate("77", mu * B.q(xi) - kap * xi, [cond, tang], {"slope": xi, "T(xi, 0)": mu},
                    given=B.BOUNDARY).run()
    assert r.ok and r.status == "proved" and r.method is Method.EXACT
    assert "strict by hypothesis 'T(xi, 0)'" in r.detail and "given q_z(0) = 0" in r.detail


def test_certificate_fails_on_a_wrong_statement():
    kap, cond, tang = _b1_pieces()
    # q_y < mu q_z with twice the stress: the remainder -kappa xi has no decided sign
    r = Certificate("wrong 77", mu * B.q(xi) - 2 * kap * xi, [cond, tang], {"slope": xi, "T(xi, 0)": mu},
                    given=B.BOUNDARY).run()
    assert not r.ok and "remainder" in r.detail and "undecided" in r.detail


def test_certificate_fails_without_the_boundary_condition():
    kap, cond, tang = _b1_pieces()
    r = Certificate("77 without q(0) = 0", mu * B.q(xi) - kap * xi, [cond, tang],
                    {"slope": xi, "T(xi, 0)": mu}).run()
    assert not r.ok


def test_certificate_fails_on_a_negative_multiplier():
    kap, cond, tang = _b1_pieces()
    r = Certificate("negative multiplier", mu * B.q(xi) - kap * xi - 2 * xi * cond.expr, [cond, tang],
                    {"slope": -xi, "T(xi, 0)": mu}, given=B.BOUNDARY).run()
    assert not r.ok and "multiplier of 'slope'" in r.detail


def test_certificate_does_not_prove_strict_from_non_strict_hypotheses():
    kap, cond, _ = _b1_pieces()
    weak = Hypothesis("T(xi, 0)", B.tangent(xi, 0), strict=False)
    gap = mu * B.q(xi) - kap * xi
    r = Certificate("strict from concave", gap, [cond, weak], {"slope": xi, "T(xi, 0)": mu},
                    given=B.BOUNDARY).run()
    assert not r.ok and "not gap > 0" in r.detail
    assert Certificate("non-strict", gap, [cond, weak], {"slope": xi, "T(xi, 0)": mu}, strict=False,
                       given=B.BOUNDARY).run().ok


def test_certificate_with_an_unknown_hypothesis_is_an_error():
    kap, cond, tang = _b1_pieces()
    r = Certificate("typo", kap, [cond], {"slop": xi}).run()
    assert r.status == "ERROR"


def test_counterexample_of_a_strict_inequality():
    z = sp.Symbol("z", real=True)
    assert Counterexample("z^2 - 1 < 0 at z = 1", z ** 2 - 1, {z: 1}, [], inequality="strict").run().ok
    r = Counterexample("z^2 - 1 < 0 at z = 0", z ** 2 - 1, {z: 0}, [], inequality="strict").run()
    assert not r.ok and r.status == "FAILED"


# ---------------------------------------------------------------------------
# the claims
# ---------------------------------------------------------------------------
LEMMAS = ["lemma.B1", "lemma.B2", "remark.B1", "remark.B2", "lemma.B3", "lemma.B4", "lemma.B5",
          "lemma.B6", "lemma.B7"]
NECESSITY = ["lemma.B1.concavity", "lemma.B3.sharp", "lemma.B5.front_half"]
ERRATA = ["lemma.B2.hypotheses", "lemma.B7.ic", "remark.B2.nonstrict"]


@pytest.fixture(scope="module")
def results():
    return {r.id: r for r in run_claims(["lemma.*", "remark.*"], cache=True)}


def test_every_lemma_is_proved_exactly(results):
    for cid in LEMMAS:
        r = results[cid]
        assert r.ok and r.status == "proved" and r.method == "exact symbolic", (cid, r.status)
        assert len(r.checks) >= 4


def test_necessity_claims_and_errata(results):
    for cid in NECESSITY:
        assert results[cid].status in ("proved by counterexample", "proved, with counterexamples"), cid
    for cid in ERRATA:
        assert REGISTRY.get(cid).erratum and results[cid].status == "refuted (erratum)", cid


def test_every_equation_of_the_appendix_is_keyed():
    eqs = {e for c in REGISTRY.select(["lemma.*", "remark.*"]) for e in c.equations}
    assert {str(n) for n in range(76, 88)} <= eqs


def test_lemma_b1_checks_every_case_and_step():
    checks, _ = B.lemma_b1_checks(strict=True)
    names = " ".join(c.name for c in checks)
    for lab in ("76a", "76b", "76c", "76d"):
        assert names.count(f"({lab})") == 6
    for eq in ("77", "78", "79", "80"):
        assert f"({eq}) step 1" in names and f"({eq}) step 2" in names


def test_lemma_b1_fails_with_the_condition_reversed():
    """(76a) with the condition k|sigma| >= mu q' instead of <=: the certificate cannot be built."""
    cond = Hypothesis("reversed", k * B.sig_0 - mu * B.dq(xi))
    tang = Hypothesis("T(xi, 0)", B.tangent(xi, 0), strict=True)
    for lam in (xi, -xi):
        r = Certificate("wrong (76a)", B._gap(B.qy_lateral(B.sig_0, "steady"), "upper"), [cond, tang],
                        {"reversed": lam, "T(xi, 0)": mu}, given=B.BOUNDARY).run()
        assert not r.ok


def test_lemma_b3_fails_on_the_rear_half():
    """(84) on s <= xi <= 2a instead of [s, a]: the multiplier s(2a - 2xi + s) has no sign."""
    cr = B._crit(1, False)
    ic = B._par_ic("upper", xi - s)
    gap = B._gap(B.qy_combined(0, "transient"), "upper").subs(B.q(xi), B.qz_par(xi))
    D = s * (2 * a - 2 * xi + s)
    r = Certificate("wrong (84)", gap, [cr, ic], {cr.label: k * D / 2, ic.label: 1}, strict=False,
                    given=[(xi, s + B.v), (a, (s + B.v + B.w) / 2)]).run()
    assert not r.ok and "multiplier" in r.detail
    ok = Certificate("(84)", gap, [cr, ic], {cr.label: k * D / 2, ic.label: 1}, strict=False,
                     given=[(xi, s + B.v), (a, s + B.v + B.w)]).run()
    assert ok.ok


def test_lemma_b4_cannot_be_strict():
    ic = B._par_ic("upper", xi - s)
    gap = B._gap(B.qy_combined(0, "transient"), "upper").subs(B.q(xi), B.qz_par(xi))
    r = Certificate("(85a) strict", gap, [ic], {ic.label: 1}, strict=True, given=[(phi, B.PHI_CR)]).run()
    assert not r.ok and "not gap > 0" in r.detail


def test_lemma_b5_fails_in_the_front_half():
    cr = B._crit(1, True)
    now, later = B.qy_combined(0, "steady"), B.qy_combined(0, "steady", at=(xi + ds, s + ds))
    start = Hypothesis("start", now - mu * B.qz_par(xi))
    Dm = ds * (2 * xi + ds - 2 * a)
    r = Certificate("(B.5) at xi = a - v", later - mu * B.qz_par(xi + ds), [start, cr],
                    {"start": 1, cr.label: (k * Dm / 2).subs(xi, a - B.v)}, given=[(xi, a - B.v)]).run()
    assert not r.ok


def test_lemma_b6_fails_with_the_wrong_spin_sign():
    """(86a) with phi_cr + phi instead of phi_cr - phi in the condition."""
    cond = Hypothesis("wrong", (B.PHI_CR + phi) * (a - xi) - B.sig_p)
    cr = B._crit(1, True)
    gap = B._gap(B.qy_combined(B.sig_p, "steady"), "upper").subs(B.q(xi), B.qz_par(xi))
    r = Certificate("wrong (86a)", gap, [cond, cr], {"wrong": k * xi, cr.label: k * xi ** 2 / 2}).run()
    assert not r.ok


def test_lemma_b7_fails_without_the_lemma_b6_step():
    cr = B._crit(1, True)
    now = B.qy_combined(B.sig_p, "transient")
    later = B.qy_combined(B.sig_p, "transient", at=(xi + ds, s + ds))
    start = Hypothesis("start", now - mu * B.qz_par(xi))
    r = Certificate("(87a) without (86a)", later - mu * B.qz_par(xi + ds), [start, cr],
                    {"start": 1, cr.label: k * ds ** 2 / 2}).run()
    assert not r.ok


# ---------------------------------------------------------------------------
# the lemmata on random admissible inputs (numbers, no certificate)
# ---------------------------------------------------------------------------
def _qz(x, a_=1.0, q_=1.0):
    return q_ * x * (2 * a_ - x) / a_ ** 2


@settings(max_examples=200, deadline=None)
@given(sig=st.floats(-0.8, 0.8).filter(lambda t: abs(t) > 1e-3), theta=st.floats(-0.99, 0.99),
       c1=st.floats(-1, 1), c2=st.floats(-1, 1), xi_=st.floats(1e-3, 2.0), s_=st.floats(1e-3, 3.0))
def test_lemma_b6_on_random_admissible_inputs(sig, theta, c1, c2, xi_, s_):
    """k = 2, mu = q* = a = 1 (phi_cr = 1); IC q_y0 = mu q_z r with |r| <= 1 (48)."""
    phi_ = theta
    r = lambda t: (c1 * np.cos(3 * t) + c2 * np.sin(5 * t)) / 2  # noqa: E731
    if xi_ < s_:
        qy = 2 * (sig * xi_ + phi_ * xi_ * (2 - xi_) / 2)
    else:
        qy = 2 * (sig * s_ + phi_ * s_ * (2 - 2 * xi_ + s_) / 2) + _qz(xi_ - s_) * r(xi_ - s_)
    sg = abs(phi_) * np.sign(sig * phi_)  # |phi| sgn(sigma_y phi)
    bound = _qz(xi_)
    if abs(sig) <= (1 - sg) * (1 - xi_):  # (86a)/(86c): the concordant bound is not reached
        assert (qy < bound) if sig > 0 else (qy > -bound)
    if abs(sig) >= (1 + sg) * (xi_ - 1):  # (86b)/(86d)
        assert (qy > -bound) if sig > 0 else (qy < bound)


# ---------------------------------------------------------------------------
# the Assumption 4.2 validator
# ---------------------------------------------------------------------------
def test_parabola_satisfies_assumption_4_2_exactly():
    rep = Pressure.parabola(0.075, 5.085e5).check()
    assert rep.exact and len(rep.rows) == 4


@pytest.mark.parametrize("q, L, condition, where", [
    (S.xi ** 2 * (1 - S.xi), 1, "strictly concave", "q_z''(1/6) = 1 > 0"),
    (S.xi * (1 - S.xi) ** 3, 1, "strictly concave", "> 0 at xi = 3/4"),
    (S.xi * (1 - S.xi) + sp.Rational(1, 10), 1, "q_z = 0 on the boundary", "q_z(0) = 1/10"),
    (-S.xi * (1 - S.xi), 1, "q_z >= 0", "q_z(1/2) = -1/4 < 0"),
    (S.xi - S.xi, 1, "strictly concave", "linear in xi"),
])
def test_validator_names_the_condition_assumption_and_equation(q, L, condition, where):
    with pytest.raises(InputError) as exc:
        Pressure(q, L).check()
    msg = str(exc.value)
    assert condition in msg and "Assumption 4.2" in msg and "Eq. (47)" in msg and where in msg, msg
    assert exc.value.assumption == "4.2" and exc.value.equation == "47"


def test_validator_accepts_concave_polynomials_with_flat_curvature_points():
    Pressure(S.xi * (1 - S.xi) * (1 + S.xi), 1).check()  # q'' = -6 xi vanishes at the end only
    Pressure(1 - (S.xi - 1) ** 4, 2).check()  # q'' = -12 (xi - 1)^2 vanishes at the centre
    with pytest.raises(InputError, match="strictly concave"):  # q'' > 0 near both ends
        Pressure(S.xi * (2 - S.xi) * (3 - (S.xi - 1) ** 2), 2).check()


def test_validator_equation_is_the_callers():
    with pytest.raises(InputError, match=r"Assumption 4.2, Eq. \(44\)"):
        Pressure(S.xi ** 2 * (1 - S.xi), 1).check(equation="44")


def test_validator_on_callables_is_numeric_and_catches_a_bimodal_pressure():
    rep = Pressure(lambda x: np.sin(np.pi * x), 1).check()
    assert not rep.exact and "evidence, not a proof" in str(rep)
    with pytest.raises(InputError, match="strictly concave.*Assumption 4.2.*second difference"):
        Pressure(lambda x: np.sin(2 * np.pi * x) ** 2, 1).check()


def test_validator_strict_and_non_strict_concavity():
    trapezoid = lambda x: np.minimum(np.minimum(x, 1 - x), 0.2)  # noqa: E731
    with pytest.raises(InputError, match="strictly concave"):
        Pressure(trapezoid, 1).check()
    rep = Pressure(trapezoid, 1).check(strict=False)
    assert "Remark B.1" in str(rep)
    ramp = sp.Piecewise((S.xi, S.xi < sp.Rational(3, 10)), (sp.Rational(3, 10), S.xi < sp.Rational(7, 10)),
                        (1 - S.xi, True))
    with pytest.raises(InputError, match="linear between them"):
        Pressure(ramp, 1).check(closed_c1=False, n=101)
    rep = Pressure(sp.sin(sp.pi * S.xi), 1).check(n=101)
    assert not rep.exact and "30 digits" in str(rep)


def test_validator_c1_on_the_closed_interval():
    semi = sp.sqrt(S.xi * (2 - S.xi))
    with pytest.raises(InputError, match=r"C\^1.*Assumption 4.2.*-> oo as xi -> 0"):
        Pressure(semi, 2).check()
    Pressure(semi, 2).check(closed_c1=False, n=201)


def test_validator_bad_input():
    with pytest.raises(InputError, match="free symbols"):
        Pressure(S.a * S.xi * (1 - S.xi), 1)
    with pytest.raises(InputError, match=r"xi_T > 0.*Assumption 4\.2, Eq\. \(37\)"):
        Pressure(S.xi * (1 - S.xi), -1)
    with pytest.raises(InputError, match="finite"):
        Pressure(lambda x: np.where(x > 0.5, np.nan, x * (1 - x)), 1).check()
    with pytest.raises(InputError, match="SymPy expression or a callable"):
        Pressure("x (1 - x)", 1)


# ---------------------------------------------------------------------------
# the figure
# ---------------------------------------------------------------------------
def test_figure_lemma_b6_onset(tmp_path):
    from brushsym.sphinx.plots import appB_lemmas as plots_lemmas

    path = tmp_path / "b6.png"
    text = plots_lemmas.figure_lemma_b6_onset(path, n_s=5)
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
    m = re.search(r"closed form and independent computation in this call \(worst-case onsets\) is "
                  r"([0-9.eE+-]+) m", text)
    assert m and float(m.group(1)) < 1e-10, text
    margins = re.search(r"margin onset - bound is ([0-9.eE+-]+) m \(concordant\) and ([0-9.eE+-]+) m", text)
    assert margins and all(float(g) >= 0 for g in margins.groups()), text
    assert f"q_z^* = {plots_lemmas.QZ_STAR:g} N/m^2" in text and "q_z^* = 3e5" in text, text


def test_figure_parameters_are_stated():
    """phi_cr = 4 1/m of the B.6 figure comes from q_z^* = 5.085e5 Pa; the figure text and the
    caption of docs/appB_lemmas.rst state it (the Sect. 4.2 figures use 3e5 Pa)."""
    from pathlib import Path

    from brushsym.sphinx.plots import appB_lemmas as P

    assert abs(2 * P.MU * P.QZ_STAR / (P.K * P.A ** 2) - P.PHI_CR) < 1e-12
    assert abs(P.QZ_STAR - 5.085e5) < 1e-6
    rst = (Path(__file__).resolve().parents[2] / "docs" / "appB_lemmas.rst").read_text(encoding="utf-8")
    assert r"q_z^* = 5.085\cdot 10^5" in rst and r"q_z^* = 3\cdot 10^5" in rst


def test_worst_onset_tends_to_the_lemma_bound():
    from brushsym.sphinx.plots import appB_lemmas as P

    xb = P.A - P.SIGMA_Y / (P.PHI_CR - P.PHI)
    near = P.worst_onset_numeric(1e-4, 1)
    assert xb <= near <= xb + 1e-4  # the bound of Lemma B.6 is sharp as s -> 0+


@settings(max_examples=30, deadline=None)
@given(c=st.lists(st.floats(0, 1), min_size=3, max_size=3), sig=st.floats(-2, 2).filter(lambda t: abs(t) > 1e-3),
       r1=st.floats(-1, 1), r2=st.floats(-1, 1), xi_=st.floats(1e-3, 1.0), s_=st.floats(1e-3, 1.5))
def test_lemma_b1_on_random_strictly_concave_pressures(c, sig, r1, r2, xi_, s_):
    """q_z = xi (1 - xi)(c0 + c1 xi + c2 (1 - xi)) + ... accepted by the validator; k = mu = 1; a
    random admissible IC q_y0 = q_z r, |r| <= 1; (76) checked numerically at (xi, s)."""
    X = S.xi
    c0, c1, c2 = (sp.Rational(round(v * 100), 100) for v in c)
    expr = X * (1 - X) * (1 + c0 + c1 * X ** 2 + c2 * (1 - X) ** 2)
    try:
        Pressure(expr, 1).check()
    except InputError:
        return  # not strictly concave: outside the lemma's hypotheses
    f = sp.lambdify(X, expr)
    fp = sp.lambdify(X, expr.diff(X))
    r = lambda t: (r1 * np.cos(4 * t) + r2 * np.sin(7 * t)) / 2  # noqa: E731
    qy = sig * xi_ if xi_ < s_ else sig * s_ + f(xi_ - s_) * r(xi_ - s_)
    kap, slope, bound = abs(sig), fp(xi_), f(xi_)
    if kap <= slope:  # (76a)/(76c)
        assert (qy < bound) if sig > 0 else (qy > -bound)
    if kap >= -slope:  # (76b)/(76d)
        assert (qy > -bound) if sig > 0 else (qy < bound)


# ---------------------------------------------------------------------------
# the former survivors of the mutation run: each mutation makes its claim fail
# ---------------------------------------------------------------------------
def _run_body(body):
    return [c.run() for c in body.checks]


def test_lemma_b1_fails_with_an_inequality_of_the_printed_76a_flipped():
    """(76a) as printed with its condition k|sigma_y| <= mu dq_z/dxi flipped to >=, and with its
    conclusion q_y < mu q_z flipped to q_y > mu q_z: the claim is built from that form and fails."""
    build = REGISTRY.get("lemma.B1").build
    assert all(r.ok for r in _run_body(build()))
    printed = B._paper_76()
    sign, cond = B.split_premise(printed[0].args[0])
    flipped_cond = B._ge(cond[0].lhs, cond[0].rhs)
    mutated = [sp.Implies(sp.And(sign[0], flipped_cond), printed[0].args[1])] + printed[1:]
    failed = [r.name for r in _run_body(build(paper=mutated)) if not r.ok]
    assert failed and all("(76a) as printed" in n for n in failed), failed
    concl = printed[0].args[1]
    mutated = [sp.Implies(printed[0].args[0], B._gt(concl.lhs, concl.rhs))] + printed[1:]
    assert not all(r.ok for r in _run_body(build(paper=mutated)))


def test_lemma_b2_fails_when_case_81c_is_a_copy_of_81a():
    build = REGISTRY.get("lemma.B2").build
    printed = B._paper_81()
    mutated = [printed[0], printed[1], printed[0], printed[3]]
    results = _run_body(build(paper=mutated))
    failed = [r for r in results if not r.ok]
    assert any("cover" in r.name and "uncovered" in r.detail for r in failed), [r.name for r in failed]
    # and a case whose printed conclusion is wrong fails its own certificate
    c = printed[2].args[1]
    mutated = printed[:2] + [sp.Implies(printed[2].args[0], B._lt(c.lhs, c.rhs))] + printed[3:]
    failed = [r.name for r in _run_body(build(paper=mutated)) if not r.ok]
    assert failed and all("(81c) as printed" in n for n in failed), failed


def test_lemma_b7_erratum_fails_when_its_ic_is_scaled_so_the_premise_is_false():
    build = REGISTRY.get("lemma.B7.ic").build
    ok = [r for r in _run_body(build()) if r.method is Method.COUNTEREXAMPLE]
    assert ok and all(r.ok and r.status == "refuted" for r in ok)
    for scale in (sp.Rational(1, 2), sp.Rational(9, 10)):
        cx = [r for r in _run_body(build(ic_scale=scale)) if r.method is Method.COUNTEREXAMPLE]
        assert cx and not any(r.ok for r in cx)
        assert "premise of (87a): q_y(xi, s) >= mu q_z(xi) is false" in cx[0].detail, cx[0].detail


def test_lemma_b7_erratum_is_not_reported_refuted_with_the_scaled_ic():
    from brushsym.verification.claims import Claim
    from brushsym.verification.verify import run_claim

    orig = REGISTRY.get("lemma.B7.ic")
    mutated = Claim(id="scratch.b7_ic_scaled", equations=orig.equations, section=orig.section, title=orig.title,
                    statement=orig.statement, build=lambda: orig.build(ic_scale=sp.Rational(1, 2)),
                    module=orig.module, erratum=True)
    r = run_claim(mutated)
    assert not r.ok and r.status == "FAILED"


def test_lemma_b2_erratum_counterexamples_check_the_printed_premises():
    """The inside-the-patch counterexample to (81a) with its IC scaled off the bound is no longer
    a counterexample: the printed premise q_y >= mu q_z fails."""
    build = REGISTRY.get("lemma.B2.hypotheses").build
    cx = [r for r in _run_body(build(ic_scale=sp.Rational(1, 2))) if r.method is Method.COUNTEREXAMPLE]
    assert [r.ok for r in cx] == [True, True, False]
    assert "premise of (81a) as printed is false" in cx[2].detail
