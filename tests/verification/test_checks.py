"""Every kind of check must be able to fail: each is fed a correct and a
deliberately wrong formula (flipped sign, wrong factor) and must tell them apart."""

import mpmath
import pytest
import sympy as sp

from brushsym.symbolic import model as M
from brushsym.symbolic import symbols as S
from brushsym.verification.checks import (
    CasesCover,
    Counterexample,
    Domain,
    ExactEqual,
    ExactLimit,
    ExactSign,
    ExactZero,
    Method,
    NumericCompare,
    NumericZero,
    reduce_to_zero,
)
from brushsym.derivations import sect4_1_classic as C

xi, eta, s, phi = S.xi, S.eta, S.s, S.phi


def wrong_u_minus_sign():
    """(42a) with the sign of the spin term flipped."""
    return S.sigma * xi - M.spin_tensor(phi) * xi * sp.Matrix([S.x_L(eta) - xi / 2, eta])


def wrong_u_minus_factor():
    """(42a) with xi/2 replaced by xi (a wrong factor)."""
    return S.sigma * xi + M.spin_tensor(phi) * xi * sp.Matrix([S.x_L(eta) - xi, eta])


def test_exact_equal_passes_on_the_paper_form():
    r = ExactEqual("ok", C.steady_state_derivation().u, C.paper_u_minus()).run()
    assert r.ok and r.status == "proved" and r.method is Method.EXACT


@pytest.mark.parametrize("wrong", [wrong_u_minus_sign, wrong_u_minus_factor])
def test_exact_equal_fails_on_a_wrong_formula(wrong):
    r = ExactEqual("derived equals a wrong (42a)", C.steady_state_derivation().u, wrong()).run()
    assert not r.ok and r.status == "FAILED"
    assert "does not reduce to 0" in r.detail


@pytest.mark.parametrize("wrong", [wrong_u_minus_sign, wrong_u_minus_factor])
def test_pde_residual_check_fails_on_a_wrong_formula(wrong):
    r = ExactZero("wrong (42a) in (39)", lambda: M.classic_pde_residual_xi(wrong())).run()
    assert not r.ok


def test_exact_zero_given_hypothesis_is_needed():
    jump = C.paper_u_plus().subs(xi, s) - C.paper_u_minus().subs(xi, s)
    assert not ExactZero("without the IC condition", jump).run().ok
    given = [(S.u_x0(0, eta), 0), (S.u_y0(0, eta), 0)]
    r = ExactZero("with it", jump, given=given).run()
    assert r.ok and "given" in r.detail


def test_exact_zero_does_not_decide_by_numerics():
    # a tiny non-zero constant must not be taken for zero
    ok, rest = reduce_to_zero(sp.Rational(1, 10 ** 40))
    assert not ok


def test_exact_limit_passes_and_fails():
    z = sp.Symbol("z", real=True)
    assert ExactLimit("sin z / z -> 1", sp.sin(z) / z, z, 0, 1).run().ok
    r = ExactLimit("sin z / z -> 2 (wrong)", sp.sin(z) / z, z, 0, 2).run()
    assert not r.ok and r.status == "FAILED"


def _pde_numeric_domain():
    return Domain({xi: (0, 0.3), eta: (-0.1, 0.1), S.sigma_x: (-1, 1), S.sigma_y: (-1, 1),
                   phi: (-5, 5), S.a: (0.05, 0.2)})


def _concrete(expr):
    return expr.subs(S.x_L(eta), S.a).doit()


def test_numeric_zero_passes_and_reports_points_and_worst():
    res = _concrete(M.classic_pde_residual_xi(C.paper_u_minus(S.a)))
    r = NumericZero("(42a) in (39)", res, _pde_numeric_domain(), n=20, dps=35).run()
    assert r.ok and r.status == "confirmed numerically" and r.method is Method.NUMERIC
    assert r.data["points"] == 20 and r.data["dps"] == 35 and "worst residual" in r.detail


@pytest.mark.parametrize("wrong", [wrong_u_minus_sign, wrong_u_minus_factor])
def test_numeric_zero_fails_on_a_wrong_formula(wrong):
    res = _concrete(M.classic_pde_residual_xi(wrong().subs(S.x_L(eta), S.a)))
    r = NumericZero("wrong (42a) in (39)", res, _pde_numeric_domain(), n=10, dps=35).run()
    assert not r.ok and r.status == "FAILED"


def test_numeric_checks_require_high_precision():
    with pytest.raises(ValueError):
        NumericZero("low precision", S.x, Domain({S.x: (0, 1)}), dps=15)


def test_numeric_compare_fails_on_a_wrong_factor():
    F = C.forces("rectangle")
    ref = C._quad_forces("rectangle")
    assert NumericCompare("right", F, ref, C.FORCE_DOMAIN, n=3, dps=30, rel=True).run().ok
    wrong = sp.Matrix([F[0] * sp.Rational(3, 4), F[1], F[2]])
    r = NumericCompare("wrong Fx", wrong, ref, C.FORCE_DOMAIN, n=3, dps=30, rel=True).run()
    assert not r.ok and "worst relative difference" in r.detail


def test_numeric_compare_fails_on_a_flipped_moment_sign():
    F = C.forces("ellipse")
    wrong = sp.Matrix([F[0], F[1], -F[2]])
    r = NumericCompare("wrong Mz", wrong, C._quad_forces("ellipse"), C.FORCE_DOMAIN, n=2,
                       dps=30, rel=True).run()
    assert not r.ok


def test_counterexample_confirms_a_false_identity_and_fails_on_a_true_one():
    z = sp.Symbol("z", real=True)
    false_identity = sp.sqrt(z ** 2) - z  # false for z < 0
    r = Counterexample("sqrt(z^2) = z", false_identity, {z: -2}, []).run()
    assert r.ok and r.status == "refuted" and r.method is Method.COUNTEREXAMPLE
    r = Counterexample("sqrt(z^2) = z at z = 3 (no counterexample)", false_identity, {z: 3}, []).run()
    assert not r.ok and r.status == "FAILED"


def test_counterexample_inequality():
    z = sp.Symbol("z", real=True)
    # claim: z^2 - 1 <= 0 on the reals; refuted at z = 2, not at z = 1/2
    assert Counterexample("z^2 <= 1", z ** 2 - 1, {z: 2}, [], inequality=True).run().ok
    assert not Counterexample("z^2 <= 1", z ** 2 - 1, {z: sp.Rational(1, 2)}, [],
                              inequality=True).run().ok


def test_a_crashing_check_is_an_error_not_a_pass():
    def boom():
        raise RuntimeError("derivation broke")

    r = ExactZero("crash", boom).run()
    assert not r.ok and r.status == "ERROR" and "derivation broke" in r.detail


def test_domain_sampling_is_seeded_and_respects_constraints():
    d = Domain({S.x: (-1, 1), S.y: (-1, 1)}, constraint=lambda p: p[S.x] ** 2 + p[S.y] ** 2 <= 1)
    p1, p2 = d.sample(50, 7), d.sample(50, 7)
    assert p1 == p2 and len(p1) == 50
    assert all(p[S.x] ** 2 + p[S.y] ** 2 <= 1 for p in p1)


def test_numeric_checks_restore_the_working_precision():
    before = mpmath.mp.dps
    NumericZero("x - x", S.x - S.x, Domain({S.x: (0, 1)}), n=2, dps=40).run()
    assert mpmath.mp.dps == before


def test_counterexample_is_decided_exactly_not_by_rounding():
    z = sp.Symbol("z", positive=True)
    # sqrt(z)^2 - z is exactly 0: no counterexample, whatever the rounding of sqrt(2)
    r = Counterexample("sqrt(z)^2 = z", sp.sqrt(z) ** 2 - z, {z: 2}, []).run()
    assert not r.ok
    # a residual of 10^-45 is tiny but exactly non-zero: an exact counterexample
    r = Counterexample("z = z + 10^-45", sp.Rational(1, 10 ** 45) + 0 * z, {z: 1}, []).run()
    assert r.ok and "decided exactly" in r.detail


def test_counterexample_needs_every_symbol_fixed():
    z, w = sp.symbols("z w", real=True)
    r = Counterexample("z = w", z - w, {z: 1}, []).run()
    assert r.status == "ERROR"


def test_exact_sign_passes_and_fails():
    w = sp.Symbol("w", nonnegative=True)
    a = S.a
    assert ExactSign("-2w/a <= 0", -2 * w / a, "nonpositive").run().ok
    r = ExactSign("2w/a <= 0 (wrong sign)", 2 * w / a + 1, "nonpositive").run()
    assert not r.ok and "false" in r.detail
    z = sp.Symbol("z", real=True)
    r = ExactSign("z <= 0 (undecided)", z, "nonpositive").run()
    assert not r.ok and "undecided" in r.detail


def test_global_solution_check_catches_swapped_branches():
    sol = C.patch_solution("rectangle")
    um, up, xi_xy = sol["u_minus"], sol["u_plus"], sol["xi"]
    eps = sp.Symbol("epsilon", positive=True)
    swapped = sp.Matrix([sp.Piecewise((up[i], xi_xy < s), (um[i], True)) for i in range(2)])
    assert ExactEqual("right", sol["u"].subs(s, xi_xy + eps), um).run().ok
    assert not ExactEqual("swapped", swapped.subs(s, xi_xy + eps), um).run().ok


def test_exact_sign_of_a_quotient_and_its_wrong_sign():
    d, w = sp.symbols("d w", nonnegative=True)
    eps = sp.Symbol("epsilon", positive=True)
    e = (2 * S.a - (d + 1) * (2 * S.a + eps + w)) / (d + 1)  # negative, but not as written
    assert ExactSign("negative", e, "negative").run().ok
    assert not ExactSign("positive (wrong)", e, "positive").run().ok
    assert not ExactSign("nonnegative (wrong)", e, "nonnegative").run().ok


# ---------------------------------------------------------------------------
# a counterexample checks, exactly, that its point satisfies the premises
# ---------------------------------------------------------------------------
def test_counterexample_requires_its_premises():
    z = sp.Symbol("z", real=True)
    with pytest.raises(TypeError):
        Counterexample("no premises given", z ** 2 - 1, {z: 2})  # noqa: the argument is required
    with pytest.raises(TypeError):
        Counterexample("premises not a list", z ** 2 - 1, {z: 2}, sp.Gt(z, 0))


def test_counterexample_fails_when_a_premise_is_false():
    z = sp.Symbol("z", real=True)
    # "z > 0 implies z^2 <= 1": refuted at z = 2, but z = -2 is outside the premise
    assert Counterexample("z > 0 => z^2 <= 1", z ** 2 - 1, {z: 2}, [sp.Gt(z, 0)], inequality=True).run().ok
    r = Counterexample("z > 0 => z^2 <= 1", z ** 2 - 1, {z: -2}, [("z > 0", sp.Gt(z, 0))],
                       inequality=True).run()
    assert not r.ok and r.status == "FAILED" and "z > 0 is false" in r.detail, r.detail


def test_counterexample_premise_decided_exactly_not_by_rounding():
    z = sp.Symbol("z", real=True)
    # z > sqrt(2) at z = 1.4142135623730951 (the double just above sqrt(2)): true, exactly
    assert Counterexample("z > sqrt 2 => z <= 1", z - 1, {z: 1.4142135623730951}, [sp.Gt(z, sp.sqrt(2))],
                          inequality=True).run().ok
    # and false just below it, although both round to 1.41421356237310
    r = Counterexample("z > sqrt 2 => z <= 1", z - 1, {z: 1.4142135623730949}, [sp.Gt(z, sp.sqrt(2))],
                       inequality=True).run()
    assert not r.ok and "false" in r.detail


def test_counterexample_premise_with_free_symbols_is_undecided():
    z, w = sp.symbols("z w", real=True)
    r = Counterexample("w > 0 => z <= 1", z - 1, {z: 2}, [sp.Gt(w, 0)], inequality=True).run()
    assert not r.ok and "undecided" in r.detail


def test_counterexample_point_respects_the_symbols_assumptions():
    z = sp.Symbol("z", positive=True)
    r = Counterexample("z^2 <= 1 for z > 0", z ** 2 - 1, {z: -2}, [], inequality=True).run()
    assert not r.ok and "assumption that z is positive" in r.detail


# ---------------------------------------------------------------------------
# CasesCover: a case analysis is complete
# ---------------------------------------------------------------------------
def test_cases_cover_proves_a_complete_split_and_fails_on_a_lost_case():
    x, y = sp.symbols("x y", real=True)
    hyp = sp.Or(sp.Ge(y, 1), sp.Le(y, -1))
    cases = [("a", sp.And(sp.Ge(x, 0), sp.Ge(y, 1))), ("b", sp.And(sp.Ge(x, 0), sp.Le(y, -1))),
             ("c", sp.And(sp.Lt(x, 0), sp.Ge(y, 1))), ("d", sp.And(sp.Lt(x, 0), sp.Le(y, -1)))]
    r = CasesCover("four cases", hyp, cases).run()
    assert r.ok and r.status == "proved" and r.method is Method.EXACT
    lost = cases[:2] + [("c = a", cases[0][1])] + cases[3:]
    r = CasesCover("case c replaced by a copy of a", hyp, lost).run()
    assert not r.ok and "uncovered" in r.detail


def test_cases_cover_knows_strict_and_non_strict_complements():
    x = sp.Symbol("x", real=True)
    assert CasesCover("x < 0 or x >= 0", sp.true, [("n", sp.Lt(x, 0)), ("p", sp.Ge(x, 0))]).run().ok
    assert CasesCover("x <= 0 or 0 <= x", sp.true, [("n", sp.Le(x, 0)), ("p", sp.Ge(x, 0))]).run().ok
    # x < 0 or x > 0 misses x = 0 (unless the hypothesis excludes it)
    assert not CasesCover("x < 0 or x > 0", sp.true, [("n", sp.Lt(x, 0)), ("p", sp.Gt(x, 0))]).run().ok
    assert CasesCover("x != 0: x < 0 or x > 0", sp.Ne(x, 0), [("n", sp.Lt(x, 0)), ("p", sp.Gt(x, 0))]).run().ok
    assert not CasesCover("no cases", sp.true, []).run().ok
