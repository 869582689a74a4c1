"""Each former survivor of ``benchmarks/mutation_score.py`` is killed: the test applies that very
mutation (the benchmark's textual edit, in a temporary copy of the package, never in the checkout)
and runs the affected claims, which must fail.  The claims are cheap ones (seconds each)."""

import importlib.util
import sys
import time
from pathlib import Path

import pytest
import sympy as sp

from brushsym.verification.checks import ExactZero, reduce_to_zero

ROOT = Path(__file__).resolve().parents[2]


def _benchmark():
    path = ROOT / "benchmarks" / "mutation_score.py"
    spec = importlib.util.spec_from_file_location("mutation_score", path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod  # its dataclass looks its module up
    try:
        spec.loader.exec_module(mod)
    finally:
        del sys.modules[spec.name]
    return mod


BENCH = _benchmark()


def test_every_mutation_of_the_benchmark_applies_to_the_sources():
    assert len(BENCH.MUTATIONS) >= 40
    assert len({m.id for m in BENCH.MUTATIONS}) == len(BENCH.MUTATIONS)
    bad = {m.id: BENCH.applies(m) for m in BENCH.MUTATIONS if BENCH.applies(m)}
    assert not bad, bad
    assert {m.kind for m in BENCH.MUTATIONS} == {"sign", "factor", "swap", "drop", "flip"}
BY_ID = {m.id: m for m in BENCH.MUTATIONS}

#: the survivors of the first run of the benchmark (and the mutation that ran past its time limit),
#: and the copies of the case-table mutations in the printed tables
FORMER_SURVIVORS = [
    "lemmas.76a_printed_flip", "lemmas.81a_printed_flip", "lemmas.81c_copy_of_81a", "lemmas.76_drop_case",
    "lemmas.B7_ic_premise", "sliding.52_drop_case", "classic.travelling_edge_flip", "exact.26b_factor",
    "lemmas.76d_printed_drop", "lemmas.81c_steps_copy_of_81a",
]


def test_the_former_survivors_are_in_the_list():
    assert set(FORMER_SURVIVORS) <= set(BY_ID)


@pytest.mark.parametrize("mid", FORMER_SURVIVORS)
def test_former_survivor_is_killed(mid):
    m = BY_ID[mid]
    assert BENCH.applies(m) is None
    # generous: the claims take seconds; the limit only guards against a hang on a loaded machine
    r = BENCH.run_one(m, timeout=1200.0, python=sys.executable)
    assert r["outcome"] == "killed", r
    assert r["detail"].startswith("failed: ")


def test_unmutated_claims_of_the_former_survivors_pass():
    # the same run on an edit that changes nothing: every claim passes (the kill above is the mutation's)
    claims = sorted({c for mid in FORMER_SURVIVORS for c in BY_ID[mid].claims})
    m = BENCH.Mutation("identity", "sign", "derivations/appB_lemmas.py", "def _lemma_b7_ic(ic_scale=1):",
                       "def _lemma_b7_ic(ic_scale=1):", tuple(claims))
    r = BENCH.run_one(m, timeout=1200.0, python=sys.executable)
    assert r["outcome"] == "survived", r


def test_a_residual_reduced_to_a_nonzero_number_is_refuted_at_once():
    x = sp.Symbol("x", positive=True)
    e = sp.diff(sp.atan(x) / 2, x) * (1 + x ** 2) - 1  # cancels to -1/2
    calls = []

    def costly(expr):  # a later strategy: must not run once a strategy gave a nonzero number
        calls.append(expr)
        return expr

    ok, how = reduce_to_zero(e, extra_strategies=[("costly", costly)])
    assert not ok and how == sp.Rational(-1, 2) and not calls
    r = ExactZero("refuted", e).run()
    assert not r.ok and r.status == "FAILED" and "-1/2" in r.detail
    # the true identity is still proved
    assert ExactZero("proved", sp.diff(sp.atan(x), x) * (1 + x ** 2) - 1).run().ok


def test_the_unit_rate_of_26b_scaled_by_one_half_fails_fast():
    from brushsym.derivations import sect3_exact as E

    xs = E.x_char()
    half = (sp.atan(xs[0] / (xs[1] - 1 / E.pg)) - sp.atan(E.x0v[0] / (E.x0v[1] - 1 / E.pg))) / (2 * E.pg)
    t0 = time.perf_counter()
    r = ExactZero("d/d varsigma of (26b)/2 along (20b) is 1", lambda: sp.diff(half, E.vs) - 1).run()
    print(f"refuted in {time.perf_counter() - t0:.1f} s")  # a figure, not asserted
    assert not r.ok and r.status == "FAILED" and "-1/2" in r.detail
