"""The disk cache shared by the processes of one run (brushsym.cache)."""

from __future__ import annotations

import pytest
import sympy as sp

from brushsym import cache, verify
from brushsym.checks import ExactEqual
from brushsym.claims import REGISTRY, Claim, ClaimBody
from brushsym.codegen import generate


def test_store_and_load_round_trip_and_key_on_the_sources(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    assert cache.load("things", "k") is None
    cache.store("things", "k", {"a": [1, 2]})
    assert cache.load("things", "k") == {"a": [1, 2]}
    assert cache.load("things", "other") is None
    # another source digest (a changed source file) misses
    monkeypatch.setattr(cache, "_DIGEST", "0" * 64)
    assert cache.load("things", "k") is None
    # no folder named: nothing stored, nothing read
    monkeypatch.delenv(cache.ENV)
    assert cache.cache_dir() is None and cache.load("things", "k") is None
    cache.store("things", "k2", 1)  # a no-op


def test_a_damaged_entry_is_recomputed(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    cache.store("things", "k", 3)
    (p,) = (tmp_path / "things").iterdir()
    p.write_bytes(b"not a pickle")
    assert cache.load("things", "k") is None


def test_the_digest_covers_the_derivations_and_the_library():
    some = REGISTRY.select(["classic.steady_state"])[0]
    assert some.module.startswith("brushsym.derivations.") and cache.covers(some.build)
    assert not cache.covers(test_the_digest_covers_the_derivations_and_the_library)
    assert not cache.covers(len)


def test_claim_results_are_read_back_and_test_claims_always_run(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    monkeypatch.setattr(verify, "_CACHE", {})
    (first,) = verify.run_claims(["classic.steady_state"])
    assert first.ok and list((tmp_path / "claims").iterdir())

    def no_run(claim):
        raise AssertionError(f"{claim.id} was run again")

    monkeypatch.setattr(verify, "run_claim", no_run)
    monkeypatch.setattr(verify, "_CACHE", {})
    (again,) = verify.run_claims(["classic.steady_state"])  # read from the folder
    assert again.status == first.status and [c.name for c in again.checks] == [c.name for c in first.checks]

    # a claim built by a function outside the sources of the digest is never cached
    x = sp.Symbol("x")
    claim = Claim(id="test.uncached", equations=("1",), section="2", title="t", statement="s",
                  build=lambda: ClaimBody(paper=x, derived=x, checks=[ExactEqual("x = x", x, x)]),
                  module="brushsym.derivations.sect2_model")
    with pytest.raises(AssertionError, match="test.uncached was run again"):
        verify._run_shared(claim)


def test_kernels_are_read_back(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    spec = next(s for s in REGISTRY.kernel_specs() if s.name == "classic_u_steady_rectangle")
    monkeypatch.setattr(generate, "_LOWERED", {})
    (k1,) = generate.load_kernels([spec])
    assert list((tmp_path / "kernels").iterdir())

    def no_lower(*a, **kw):
        raise AssertionError("lowered again")

    monkeypatch.setattr(generate, "lower", no_lower)
    monkeypatch.setattr(generate, "_LOWERED", {})
    (k2,) = generate.load_kernels([spec])
    assert k2 is not k1 and generate.render_all([k2]) == generate.render_all([k1])
    # cache=False lowers afresh, whatever the folder holds
    with pytest.raises(AssertionError, match="lowered again"):
        generate.load_kernels([spec], cache=False)


def test_a_second_process_waits_for_the_entry_being_computed(tmp_path, monkeypatch):
    """While one computes an entry, another asking for it waits and reads it back."""
    import threading
    import time

    monkeypatch.setenv(cache.ENV, str(tmp_path))
    started, calls = threading.Event(), []

    def slow():
        calls.append("slow")
        started.set()
        time.sleep(0.5)
        return 42

    def fast():
        calls.append("fast")
        return -1

    t = threading.Thread(target=lambda: calls.append(cache.get_or_compute("things", "k", slow)))
    t.start()
    started.wait(5)
    got = cache.get_or_compute("things", "k", fast)  # blocks on the lock, then reads 42
    t.join(5)
    assert got == 42 and calls == ["slow", 42]
    assert cache.get_or_compute("things", "k2", fast) == -1 and calls[-1] == "fast"


def test_run_claims_takes_up_a_claim_another_process_computes_last(tmp_path, monkeypatch):
    """Processes running the claims at the same time share the work: a claim whose entry is
    locked (being computed elsewhere) is run after the others, then read back."""
    import threading

    monkeypatch.setenv(cache.ENV, str(tmp_path))
    monkeypatch.setattr(verify, "_CACHE", {})
    busy_id, other_id = "classic.steady_state", "classic.travelling_edge"
    (busy_claim,) = REGISTRY.select([busy_id])
    started, release, order = threading.Event(), threading.Event(), []

    def elsewhere():
        started.set()
        release.wait(60)
        return verify.run_claim(busy_claim)

    t = threading.Thread(target=cache.get_or_compute, args=("claims", busy_id, elsewhere),
                         kwargs={"valid": lambda r: r is not None})
    t.start()
    started.wait(5)
    assert cache.busy("claims", busy_id) and not cache.busy("claims", other_id)

    def progress(i, n, claim, result):
        order.append((claim.id, result is not None))
        if claim.id == other_id and result is not None:
            release.set()  # the other process finishes once this one has done the rest

    results = verify.run_claims([busy_id, other_id], progress=progress, cache=True)
    t.join(60)
    assert [r.id for r in results] == [busy_id, other_id] and all(r.ok for r in results)
    assert order == [(other_id, False), (other_id, True), (busy_id, False), (busy_id, True)]
    assert not cache.busy("claims", busy_id)


def test_a_figure_is_computed_once_per_set_of_sources(tmp_path, monkeypatch):
    """The docs' figures (brushsym.sphinxext): a second build of the same sources in the same
    test session reads the image and the validation text back; without a cache folder, or for
    a plot function outside the sources the key covers, each build computes them."""
    from brushsym import sphinxext

    calls = []

    def plot(path):
        calls.append(path)
        Path(path).write_bytes(b"\x89PNG\r\n\x1a\n" + str(len(calls)).encode())
        return f"validated {len(calls)}"

    from pathlib import Path

    first, second = tmp_path / "a.png", tmp_path / "b.png"
    # a function of the tests: not covered, computed each time
    monkeypatch.setenv(cache.ENV, str(tmp_path / "cache"))
    assert sphinxext._figure("f", plot, first) == "validated 1"
    assert sphinxext._figure("f", plot, second) == "validated 2" and len(calls) == 2
    # as if it were in the sources: computed once
    monkeypatch.setattr(cache, "covers", lambda fn: True)
    assert sphinxext._figure("f", plot, first) == "validated 3"
    assert sphinxext._figure("f", plot, second) == "validated 3" and len(calls) == 3
    assert first.read_bytes() == second.read_bytes() == b"\x89PNG\r\n\x1a\n3"
    monkeypatch.delenv(cache.ENV)
    assert sphinxext._figure("f", plot, second) == "validated 4"
