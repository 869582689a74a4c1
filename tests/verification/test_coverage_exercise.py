"""Which claims *exercise* an equation (their checks depend on its transcription), which only cite it."""

import functools

import sympy as sp

from brushsym.symbolic import model as M
from brushsym.symbolic import symbols as S
from brushsym.verification.checks import ExactEqual, ExactZero
from brushsym.verification.claims import (
    REGISTRY,
    Claim,
    ClaimBody,
    _replaying,
    implements,
    note_use,
    recording,
)
from brushsym.verification.coverage import EQUATIONS, exercise_rows, exercised, format_coverage
from brushsym.verification.verify import run_claim

U = sp.Matrix([S.x, S.y])


def _claim(id, equations, build):
    return Claim(id=id, equations=tuple(equations), section="2", title=id, statement=id, build=build,
                 module=__name__)


def _citing_only():
    # cites (7) but writes q = k u by hand: a change of brushsym.symbolic.model.shear_stress cannot reach it
    return ClaimBody(checks=[ExactEqual("k u - k u = 0", S.k * U, S.k * U)])


def _exercising():
    q = M.shear_stress(U, M.stiffness_matrix())
    return ClaimBody(checks=[ExactEqual("q_x", q[0], S.kxx * S.x + S.kxy * S.y)])


def test_a_claim_that_merely_cites_an_equation_is_listed_as_citing_only():
    cite, use = _claim("t.cite", ["7"], _citing_only), _claim("t.use", ["7", "8"], _exercising)
    assert "7" not in cite.exercised
    assert {"7", "8"} <= use.exercised
    rows = {r[0]: r for r in exercise_rows([cite, use])}
    n, by, only, unknown, other = rows[7]
    assert [c.id for c in by] == ["t.use"] and [c.id for c in only] == ["t.cite"] and not unknown
    assert [c.id for c in rows[8][1]] == ["t.use"]
    text = format_coverage(claims=[cite, use])
    line = next(ln for ln in text.splitlines() if ln.startswith("( 7)"))
    assert "exercised by: t.use" in line and "cites only: t.cite" in line
    assert "only cited" in text.splitlines()[-1]


def test_isotropic_stiffness_does_not_exercise_8():
    c = _claim("t.iso", ["7", "8"], lambda: ClaimBody(checks=[ExactEqual(
        "k u", M.shear_stress(U, M.stiffness_matrix(isotropic=True)), S.k * U)]))
    assert "7" in c.exercised and "8" not in c.exercised


def test_uses_in_a_check_that_runs_later_are_recorded():
    c = _claim("t.lazy", ["7"], lambda: ClaimBody(checks=[ExactZero(
        "lazy", lambda: M.shear_stress(U, S.k * sp.eye(2)) - S.k * U)]))
    assert "7" not in c.exercised  # built: the check's lambda has not run
    r = run_claim(c)
    assert r.ok and "7" in c.exercised


def test_a_claim_built_from_another_claims_body_exercises_what_that_body_used():
    inner = _claim("t.inner", ["12"], lambda: ClaimBody(
        checks=[], derived=M.sliding_indicator(U, S.q_z(S.x), K=S.k * sp.eye(2))))
    inner.body()  # built first, elsewhere: the outer build must still see what it used
    outer = _claim("t.outer", ["12"], lambda: ClaimBody(checks=[ExactEqual("same", inner.body().derived,
                                                                               inner.body().derived)]))
    assert {"12", "7"} <= outer.exercised


def test_printed_form_is_exercised_only_when_a_check_compares_it():
    paper = S.k * S.x

    def compared():
        return ClaimBody(paper=paper, checks=[ExactEqual("derived = printed", S.x * S.k, paper)])

    def shown_only():
        return ClaimBody(paper=paper, checks=[ExactEqual("something else", S.x, S.x)])

    assert _claim("t.cmp", ["42a", "7"], compared).exercised == {"42a"}
    assert _claim("t.show", ["42a", "7"], shown_only).exercised == frozenset()


def test_memoised_helpers_replay_what_they_used():
    @functools.cache
    def helper():
        return M.shear_stress(U, S.k * sp.eye(2))

    h = _replaying(helper)
    with recording() as first:
        h()
    with recording() as second:
        h()  # answered from the memo
    assert "7" in first and first == second
    with recording() as plain:
        helper()  # the bare memo would record nothing on a second call
    assert plain == set()


def test_implements_records_only_inside_a_recording():
    @implements("99z")
    def f():
        return 1

    assert f() == 1  # outside any claim: nothing to record into, no error
    with recording() as rec:
        f()
        note_use(("98",))
    assert rec == {"99z", "98"}
    assert REGISTRY.implementations["99z"][-1].endswith("f")


def test_registered_model_claims_exercise_7_and_8():
    ex = exercised([REGISTRY.get("model.constitutive_law"), REGISTRY.get("model.sliding_indicator")])
    assert {"7", "8", "14"} <= ex["model.constitutive_law"]
    assert {"7", "12"} <= ex["model.sliding_indicator"]
    assert "1" in REGISTRY.implementations and "7" in REGISTRY.implementations


def test_only_still_selects_by_citation():
    ids = [c.id for c in REGISTRY.select(["7"])]
    assert "model.constitutive_law" in ids and "classic.rectangle.forces" in ids
    assert [c.id for c in REGISTRY.select(["8"])] == ["model.constitutive_law"]


def test_costly_builds_are_reported_as_not_determined():
    c = _claim("t.costly", ["7"], _exercising)
    REGISTRY.costly_builds.add("t.costly")
    try:
        assert exercised([c]) == {"t.costly": None}
        rows = {r[0]: r for r in exercise_rows([c])}
        assert [x.id for x in rows[7][3]] == ["t.costly"] and not rows[7][1] and not rows[7][2]
        assert exercised([c], skip_costly=False)["t.costly"] >= {"7"}
    finally:
        REGISTRY.costly_builds.discard("t.costly")
    assert len(exercise_rows([c])) == len(EQUATIONS)

