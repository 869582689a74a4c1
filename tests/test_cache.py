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
