"""The registry, `brushsym verify` and the coverage listing."""

import json

import pytest
import sympy as sp

from brushsym import cli
from brushsym.verification.checks import Counterexample, ExactEqual
from brushsym.verification.claims import REGISTRY, ClaimBody
from brushsym.verification.coverage import EQUATIONS, coverage
from brushsym.verification.verify import format_table, run_claims


def test_every_registered_claim_passes():
    results = run_claims()
    assert results, "no claims registered"
    failed = [(r.id, [(c.name, c.detail) for c in r.checks if not c.ok]) for r in results if not r.ok]
    assert not failed, failed


def test_sect_4_1_claims_are_exact_where_the_issue_says_verify():
    results = {r.id: r for r in run_claims(["classic.*"])}
    for cid in ["classic.steady_state", "classic.transient", "classic.travelling_edge",
                "classic.rectangle.solution", "classic.ellipse.solution", "classic.extinction"]:
        assert results[cid].method == "exact symbolic" and results[cid].status == "proved", cid


def test_select_by_equation_number():
    ids = {c.id for c in REGISTRY.select(["42a"])}
    assert {"classic.steady_state", "classic.rectangle.forces"} <= ids
    assert "classic.transient" not in ids
    assert {c.id for c in REGISTRY.select(["(42)"])} >= {"classic.steady_state", "classic.transient"}


@pytest.fixture
def temporary_claims():
    added = []

    def add(cid, build, **kw):
        REGISTRY.claim(cid, equations=["99"], section="test", title=cid, statement="test", **kw)(build)
        added.append(cid)

    yield add
    for cid in added:
        REGISTRY.claims.pop(cid)


def test_verify_exits_nonzero_on_a_failing_claim(temporary_claims, capsys):
    x = sp.Symbol("x")
    temporary_claims("test.wrong", lambda: ClaimBody(checks=[ExactEqual("x = 2x", x, 2 * x)]))
    assert cli.main(["verify", "--only", "test.wrong", "--quiet"]) == 1
    out = capsys.readouterr()
    assert "FAILED" in out.out and "x = 2x" in out.err


def test_erratum_claim_needs_a_counterexample(temporary_claims):
    x = sp.Symbol("x", real=True)
    temporary_claims("test.erratum_without_evidence",
                     lambda: ClaimBody(checks=[ExactEqual("x = x", x, x)]), erratum=True)
    temporary_claims("test.erratum_with_evidence",
                     lambda: ClaimBody(checks=[Counterexample("sqrt(x^2) = x", sp.sqrt(x ** 2) - x,
                                                              {x: -1}, [])]), erratum=True)
    r1, r2 = run_claims(["test.erratum_*"])
    assert not r1.ok
    assert r2.ok and r2.status == "refuted (erratum)" and r2.method == "counterexample"


def test_claim_without_checks_fails(temporary_claims):
    temporary_claims("test.empty", lambda: ClaimBody(checks=[]))
    (r,) = run_claims(["test.empty"])
    assert not r.ok


def test_verify_json_and_table(tmp_path, capsys):
    path = tmp_path / "v.json"
    assert cli.main(["verify", "--only", "classic.steady_state", "classic.transient",
                     "--json", str(path)]) == 0
    data = json.loads(path.read_text())
    assert data["passed"] == 2 and data["failed"] == 0
    c = data["claims"][0]
    assert c["id"] == "classic.steady_state" and c["equations"][0] == "42a"
    assert all({"name", "method", "status", "seconds", "detail"} <= set(k) for k in c["checks"])
    out = capsys.readouterr()
    assert "classic.steady_state" in out.out and "exact symbolic" in out.out
    assert "[1/2]" in out.err  # progress display


def test_verify_unknown_pattern_is_an_error(capsys):
    assert cli.main(["verify", "--only", "no.such.claim"]) == 2


def test_format_table_has_all_columns():
    import dataclasses

    (r,) = run_claims(["classic.steady_state"])
    fresh = dataclasses.replace(r, cached=False)
    table = format_table([fresh])
    assert table.splitlines()[0].split() == ["claim", "equations", "method", "status", "seconds"]
    # a result read back from the disk cache adds the column, with the time it was computed
    cached = dataclasses.replace(r, cached=True, computed="2026-12-16T18:30:05Z")
    lines = format_table([fresh, cached]).splitlines()
    assert lines[0].split() == ["claim", "equations", "method", "status", "seconds", "cached"]
    assert lines[2].endswith(f"{fresh.seconds:.2f}")
    assert lines[3].endswith("cached, computed 2026-12-16 18:30:05 UTC")


def test_coverage_lists_every_equation():
    rows = coverage()
    assert [r[0] for r in rows] == list(range(1, 88)) == list(EQUATIONS)
    state = {r[0]: r[4] for r in rows}
    assert state[42] == "claim" and state[39] == "claim"
    assert state[8] == "claim"  # (8), the stiffness matrix, is cited by model.constitutive_law
    assert state[3] == "definition"  # (3) defines the camber and turn spins, no claim cites it
    assert state[2] == "partial claim"  # claims cite (2a), not (2b)-(2c)
    for n, _, claims, defs, st in rows:  # the state follows from what cites the equation
        assert (st in ("claim", "partial claim")) == bool(claims), n
        assert (st == "not yet covered") == (not claims and not defs), n


def test_coverage_counts_sub_equations():
    from brushsym.verification.coverage import _covered
    assert _covered(56, ["56a"]) == "partial"
    assert _covered(56, ["56a", "56b", "56c"]) == "full"
    assert _covered(42, ["42"]) == "full" and _covered(42, ["42a", "42b"]) == "full"
    assert _covered(55, ["55"]) == "full" and _covered(55, ["56a"]) is None


def test_coverage_cli(capsys):
    assert cli.main(["verify", "--coverage"]) == 0
    out = capsys.readouterr().out
    assert "(42)" in out and "(87)" in out and "not yet covered" in out


def test_necessity_claim_shown_by_counterexample_is_proved_not_erratum():
    (r,) = run_claims(["classic.ic_on_leading_edge"])
    assert r.ok and not r.erratum
    assert r.status == "proved by counterexample" and r.method == "counterexample"


def test_status_names_exact_proofs_beside_counterexamples():
    x = sp.Symbol("x")
    bodies = {
        "mixed": [ExactEqual("square", x**2 - 2 * x + 1, (x - 1)**2), Counterexample("x^2 = x", x**2 - x, {x: 2}, [])],
        "only": [Counterexample("x^2 = x", x**2 - x, {x: 2}, [])],
        # a wrong exact proof beside a good counterexample
        "wrong": [ExactEqual("square", x**2 - 2 * x, (x - 1)**2), Counterexample("x^2 = x", x**2 - x, {x: 2}, [])],
    }
    ids = [f"scratch.necessity_{name}" for name in bodies]
    try:
        for cid, checks in zip(ids, bodies.values()):
            REGISTRY.claim(cid, equations=["97"], section="9", title=cid,
                           statement="a necessity statement")(lambda checks=checks: ClaimBody(checks=checks))
        mixed, only, wrong = run_claims(ids)
        assert mixed.ok and mixed.status == "proved, with counterexamples"
        assert only.ok and only.status == "proved by counterexample"
        assert not wrong.ok and wrong.status == "FAILED"
    finally:
        for cid in ids:
            REGISTRY.claims.pop(cid, None)


# ---------------------------------------------------------------------------
# worker processes, scheduling, CPU times
# ---------------------------------------------------------------------------
def _dies(how):
    import os
    import signal

    def build():
        if how == "exit":
            os._exit(3)
        os.kill(os.getpid(), signal.SIGKILL)

    return build


def test_workers_give_results_in_registry_order_and_a_dead_worker_is_a_failure(temporary_claims):
    x = sp.Symbol("x")
    ok = lambda: ClaimBody(checks=[ExactEqual("x = x", x, x)])  # noqa: E731
    temporary_claims("test.par.a", ok)
    temporary_claims("test.par.exits", _dies("exit"))
    temporary_claims("test.par.b", ok)
    temporary_claims("test.par.killed", _dies("kill"))
    temporary_claims("test.par.c", ok)
    seen = []
    results = run_claims(["test.par.*"], jobs=2,
                         progress=lambda i, n, c, r: seen.append((i, c.id, r is None)))
    assert [r.id for r in results] == ["test.par.a", "test.par.exits", "test.par.b",
                                       "test.par.killed", "test.par.c"]
    by = {r.id: r for r in results}
    assert all(by[c].ok and by[c].status == "proved" for c in ("test.par.a", "test.par.b", "test.par.c"))
    assert not by["test.par.exits"].ok and "exit status 3" in by["test.par.exits"].checks[0].detail
    assert not by["test.par.killed"].ok and "killed by signal" in by["test.par.killed"].checks[0].detail
    # progress: each claim announced, then its result, with its registry index
    assert sorted(i for i, _, start in seen if start) == sorted(i for i, _, start in seen if not start) \
        == list(range(5))


def test_serial_and_parallel_runs_agree(temporary_claims):
    x = sp.Symbol("x")
    temporary_claims("test.agree.ok", lambda: ClaimBody(checks=[ExactEqual("x = x", x, x)]))
    temporary_claims("test.agree.wrong", lambda: ClaimBody(checks=[ExactEqual("x = 2x", x, 2 * x)]))
    one = run_claims(["test.agree.*"], jobs=1)
    two = run_claims(["test.agree.*"], jobs=2)
    assert [(r.id, r.ok, r.status) for r in one] == [(r.id, r.ok, r.status) for r in two] == [
        ("test.agree.ok", True, "proved"), ("test.agree.wrong", False, "FAILED")]


def test_longest_first_scheduling():
    from brushsym.verification.verify import schedule

    claims = REGISTRY.select(["classic.*"])[:4]
    ids = [c.id for c in claims]
    known = {ids[0]: 1.0, ids[1]: 9.0, ids[3]: 5.0}  # ids[2] never timed: first
    assert schedule(claims, [0, 1, 2, 3], known) == [2, 1, 3, 0]
    assert schedule(claims, [3, 0], {}) == [0, 3]  # nothing known: registry order


def test_profile_lists_cpu_times_and_the_json_has_them(tmp_path, capsys):
    path = tmp_path / "v.json"
    assert cli.main(["verify", "--only", "classic.travelling_edge", "classic.ic_on_leading_edge",
                     "--profile", "--quiet", "--no-cache", "--json", str(path)]) == 0
    out = capsys.readouterr().out
    assert "CPU time per claim" in out and "cpu s" in out and "total CPU time" in out
    data = json.loads(path.read_text())
    cpus = [c["cpu"] for c in data["claims"]]
    assert all(isinstance(v, float) and v > 0 for v in cpus)
    assert abs(data["cpu"] - sum(cpus)) < 1e-9
    # the profile is sorted, most first
    rows = [ln.split() for ln in out.split("CPU time per claim")[1].splitlines()
            if ln.startswith("classic.")]
    assert [float(r[1]) for r in rows] == sorted((float(r[1]) for r in rows), reverse=True)


def test_cpu_time_is_process_time_not_wall_time(temporary_claims):
    import time

    x = sp.Symbol("x")

    def sleepy():
        time.sleep(0.5)
        return ClaimBody(checks=[ExactEqual("x = x", x, x)])

    temporary_claims("test.sleepy", sleepy)
    (r,) = run_claims(["test.sleepy"])
    assert r.seconds >= 0.5 and r.cpu < r.seconds


def test_verify_j_sets_the_workers_for_its_run_only(monkeypatch, capsys):
    from brushsym.verification import verify

    seen = []
    monkeypatch.setattr(verify, "_run_parallel",
                        lambda claims, progress, cache, jobs: seen.append(jobs) or
                        [verify.run_claim(c) for c in claims])
    assert cli.main(["verify", "--only", "classic.travelling_edge", "classic.ic_on_leading_edge",
                     "-j", "3", "--quiet", "--no-cache"]) == 0
    assert seen == [3] and verify._JOBS == 1
    assert cli.main(["verify", "--only", "classic.travelling_edge", "classic.ic_on_leading_edge",
                     "-j", "1", "--quiet", "--no-cache"]) == 0
    assert seen == [3]  # -j 1: in this process
    with pytest.raises(SystemExit):
        cli.main(["verify", "-j", "0"])
