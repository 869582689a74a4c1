"""The disk cache shared by the processes of one run (brushsym.verification.cache)."""

from __future__ import annotations

import json
import os
import pickle
import stat
import warnings
from pathlib import Path

import pytest
import sympy as sp

from brushsym.verification import cache, verify
from brushsym import cli
from brushsym.verification.checks import CheckResult, ExactEqual, Method
from brushsym.verification.claims import REGISTRY, Claim, ClaimBody
from brushsym.codegen import generate


@pytest.fixture(autouse=True)
def private_key(tmp_path_factory, monkeypatch):
    """Each test's cache key in a state folder of its own (outside its cache folder)."""
    state = tmp_path_factory.mktemp("state")
    monkeypatch.setenv("XDG_STATE_HOME", str(state))
    monkeypatch.setattr(cache, "_WARNED", set())
    return state / "brushsym" / "cache.key"


class Marker:
    """A pickle that, when unpickled, creates the file ``path`` (as hostile code would run)."""

    def __init__(self, path):
        self.path = str(path)

    def __reduce__(self):
        return (open, (self.path, "w"))


#: the bound of a wait for another thread: it only catches a hang
HANG = 600


def _entry(kind, key, deps=None):
    p = cache._path(kind, key, deps)
    assert p is not None
    return p


def test_store_and_load_round_trip_and_key_on_the_sources(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    assert cache.load("things", "k") is None
    cache.store("things", "k", {"a": [1, 2]})
    assert cache.load("things", "k") == {"a": [1, 2]}
    assert cache.load("things", "other") is None
    # another source digest (a changed source file) misses
    monkeypatch.setattr(cache, "_DIGEST", "0" * 64)
    assert cache.load("things", "k") is None
    # switched off (verify --no-cache): nothing stored, nothing read
    monkeypatch.setattr(cache, "_ENABLED", False)
    assert cache.cache_dir() is None and cache.load("things", "k") is None
    assert cache.store("things", "k2", 1) is False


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
    assert started.wait(HANG)  # bounds that only catch a hang (a loaded machine may be slow)
    got = cache.get_or_compute("things", "k", fast)  # blocks on the lock, then reads 42
    t.join(HANG)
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
        release.wait(HANG)
        return verify.run_claim(busy_claim)

    deps = {c.id: verify.claim_deps(c) for c in REGISTRY.select([busy_id, other_id])}
    t = threading.Thread(target=cache.get_or_compute, args=("claims", busy_id, elsewhere),
                         kwargs={"valid": lambda r: r is not None, "deps": deps[busy_id]})
    t.start()
    assert started.wait(HANG)
    assert cache.busy("claims", busy_id, deps=deps[busy_id])
    assert not cache.busy("claims", other_id, deps=deps[other_id])

    def progress(i, n, claim, result):
        order.append((claim.id, result is not None))
        if claim.id == other_id and result is not None:
            release.set()  # the other process finishes once this one has done the rest

    results = verify.run_claims([busy_id, other_id], progress=progress, cache=True)
    t.join(HANG)
    assert [r.id for r in results] == [busy_id, other_id] and all(r.ok for r in results)
    assert order == [(other_id, False), (other_id, True), (busy_id, False), (busy_id, True)]
    assert not cache.busy("claims", busy_id, deps=deps[busy_id])


def test_a_figure_is_computed_once_per_set_of_sources(tmp_path, monkeypatch):
    """The docs' figures (brushsym.sphinx.ext): a second build of the same sources in the same
    test session reads the image and the validation text back; without a cache folder, or for
    a plot function outside the sources the key covers, each build computes them."""
    from brushsym.sphinx import ext as sphinxext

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
    monkeypatch.setattr(cache, "_ENABLED", False)
    assert sphinxext._figure("f", plot, second) == "validated 4"


def test_a_forged_pickle_in_the_folder_is_never_unpickled(tmp_path, monkeypatch, private_key):
    monkeypatch.setenv(cache.ENV, str(tmp_path / "cache"))
    marker = tmp_path / "ran"
    p = _entry("kernels", "k")
    payload = pickle.dumps(Marker(marker))
    other_key = os.urandom(cache.KEY_BYTES)
    forgeries = [
        payload,  # a bare pickle
        b"0" * 64 + b"\npickle\n" + payload,  # the entry format with a made-up tag
        # a well-formed entry authenticated under another key (another user's, or a guess)
        cache._tag(other_key, "kernels", p.stem, b"pickle", payload) + b"\npickle\n" + payload,
    ]
    for forged in forgeries:
        p.write_bytes(forged)
        assert cache.load("kernels", "k") is None
        assert cache.get_or_compute("kernels", "k", lambda: "recomputed") == "recomputed"
        assert not marker.exists()
        assert cache.load("kernels", "k") == "recomputed"  # the recomputed entry replaced it
    # the same pickle, authenticated under this user's key, is live: the forgeries were refused
    # for their tag, not because the pickle was harmless
    assert cache.store("kernels", "k", Marker(marker))
    cache.load("kernels", "k")
    assert marker.exists()


def test_an_altered_entry_is_recomputed(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    assert cache.store("things", "k", [1, 2, 3])
    p = _entry("things", "k")
    data = p.read_bytes()
    assert cache.load("things", "k") == [1, 2, 3]
    p.write_bytes(data[:-1] + bytes([data[-1] ^ 1]))  # one bit of the payload
    assert cache.load("things", "k") is None
    p.write_bytes(data.replace(b"pickle", b"json", 1))  # the format line
    assert cache.load("things", "k") is None
    p.write_bytes(data)
    assert cache.load("things", "k") == [1, 2, 3]
    # an entry moved to the name of another key does not verify either
    assert cache.store("things", "other", [4])
    _entry("things", "other").write_bytes(data)
    assert cache.load("things", "other") is None


def _runs(monkeypatch):
    calls = []
    real = verify.run_claim

    def counting(claim):
        calls.append(claim.id)
        return real(claim)

    monkeypatch.setattr(verify, "run_claim", counting)
    monkeypatch.setattr(verify, "_CACHE", {})
    return calls


def test_a_tampered_json_result_is_recomputed(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    cid = "model.sliding_indicator"
    calls = _runs(monkeypatch)
    (first,) = verify.run_claims([cid])
    assert calls == [cid] and not first.cached
    p = _entry("claims", verify.claim_key(first), verify.claim_deps(REGISTRY.get(cid)))
    tag, fmt, payload = p.read_bytes().split(b"\n", 2)
    assert fmt == b"json" and json.loads(payload)["id"] == cid  # a result is stored as JSON
    (again,) = verify.run_claims([cid])
    assert calls == [cid] and again.cached  # read back
    # a result edited in place (here: a claim made to look failed, then forged "proved")
    for old, new in ((b'"ok": true', b'"ok": false'), (b'"status": "proved"', b'"status": "proved!"')):
        assert old in payload
        p.write_bytes(tag + b"\n" + fmt + b"\n" + payload.replace(old, new))
        monkeypatch.setattr(verify, "_CACHE", {})
        (r,) = verify.run_claims([cid])
        assert not r.cached and r.ok and r.status == "proved"
    assert calls == [cid] * 3


def test_claim_results_round_trip_exactly_through_json():
    (real,) = verify.run_claims(["model.sliding_indicator"], cache=True)
    checks = [CheckResult("numeric", Method.NUMERIC, True, "confirmed numerically", "16 points",
                          0.125, {"points": 16, "dps": 30, "worst": 1.2345678901234567e-31, "seed": 7}),
              CheckResult("cx", Method.COUNTEREXAMPLE, True, "refuted", "at x = 2", 1e-3,
                          {"value": 2.0, "exact": True})]
    made = verify.ClaimResult("t.x", ("42a", "7"), "4.1", "t", "s", True, True, "refuted (erratum)",
                              "counterexample", 0.1 + 0.2, checks, "2026-12-16T18:30:05Z", False)
    for r in (real, made):
        back = verify.ClaimResult.from_dict(json.loads(json.dumps(r.as_dict())))
        assert back == r and back.checks[0].method is r.checks[0].method
        assert type(back.equations) is tuple
    # anything else is refused, not taken as a result
    d = made.as_dict()
    for bad in (dict(d, seconds="0.3"), dict(d, ok=1), {k: v for k, v in d.items() if k != "status"},
                dict(d, extra=1), dict(d, checks=[dict(d["checks"][0], method="proof by intimidation")]),
                dict(d, equations=[42])):
        with pytest.raises(ValueError):
            verify.ClaimResult.from_dict(bad)


def test_a_json_entry_is_stored_only_if_it_reads_back_equal(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    enc, dec = (lambda v: v), (lambda d: d)
    assert cache.store("things", "list", [1, 2.5, "x"], enc, dec)
    assert cache.load("things", "list", dec) == [1, 2.5, "x"]
    assert not cache.store("things", "tuple", (1, 2), enc, dec)  # JSON makes it a list
    assert not cache.store("things", "nan", [float("nan")], enc, dec)  # not JSON
    assert cache.load("things", "tuple", dec) is None and cache.load("things", "nan", dec) is None
    # a pickle entry is not decoded as JSON and vice versa
    assert cache.store("things", "p", [1])
    assert cache.load("things", "p", dec) is None and cache.load("things", "list") is None


@pytest.mark.parametrize("mode", [0o777, 0o770, 0o702])
def test_a_folder_others_can_write_is_refused(tmp_path, monkeypatch, mode):
    d = tmp_path / "shared"
    d.mkdir()
    os.chmod(d, mode)
    monkeypatch.setenv(cache.ENV, str(d))
    with pytest.warns(cache.CacheWarning, match="writable by its group or by others"):
        assert cache.cache_dir() is None
    calls = []
    assert cache.get_or_compute("things", "k", lambda: calls.append(1) or len(calls)) == 1
    assert cache.get_or_compute("things", "k", lambda: calls.append(1) or len(calls)) == 2
    assert list(d.iterdir()) == []  # nothing written there
    os.chmod(d, 0o700)
    assert cache.cache_dir() == d


def test_a_folder_of_another_user_is_refused(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    uid = os.stat(tmp_path).st_uid
    monkeypatch.setattr(cache.os, "getuid", lambda: uid + 1)
    with pytest.warns(cache.CacheWarning, match="owned by another user"):
        assert cache.cache_dir() is None
    monkeypatch.setattr(cache.os, "getuid", lambda: uid)
    assert cache.cache_dir() == tmp_path


def test_a_file_named_as_the_folder_is_refused(tmp_path, monkeypatch):
    (tmp_path / "f").write_text("")
    monkeypatch.setenv(cache.ENV, str(tmp_path / "f"))
    with pytest.warns(cache.CacheWarning, match="not a directory"):
        assert cache.cache_dir() is None


def test_folders_and_key_are_created_private(tmp_path, monkeypatch, private_key):
    d = tmp_path / "new" / "cache"
    monkeypatch.setenv(cache.ENV, str(d))
    old = os.umask(0)
    try:
        assert cache.store("things", "k", 1)
    finally:
        os.umask(old)
    for f in (d, d / "things", private_key.parent):
        assert stat.S_IMODE(os.stat(f).st_mode) == 0o700, f
    assert stat.S_IMODE(os.stat(private_key).st_mode) == 0o600
    assert private_key.stat().st_size == cache.KEY_BYTES and d not in private_key.parents
    for p in (d / "things").iterdir():
        assert stat.S_IMODE(os.stat(p).st_mode) == 0o600, p
    # the key is made once and kept
    key = private_key.read_bytes()
    assert cache.cache_key() == key


def test_a_key_others_can_read_is_refused(tmp_path, monkeypatch, private_key):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    assert cache.store("things", "k", 1) and cache.load("things", "k") == 1
    os.chmod(private_key, 0o644)
    with pytest.warns(cache.CacheWarning, match="readable or writable by others"):
        assert cache.load("things", "k") is None
    assert not cache.store("things", "k2", 2)
    # a key that is a symbolic link is not followed either
    os.chmod(private_key, 0o600)
    real = private_key.with_name("real.key")
    private_key.rename(real)
    private_key.symlink_to(real)
    monkeypatch.setattr(cache, "_WARNED", set())
    with pytest.warns(cache.CacheWarning, match="cache key"):
        assert cache.load("things", "k") is None


def test_a_symlinked_lock_file_is_not_followed(tmp_path, monkeypatch):
    d = tmp_path / "cache"
    monkeypatch.setenv(cache.ENV, str(d))
    p = _entry("things", "k")
    target = tmp_path / "victim"
    p.with_suffix(".lock").symlink_to(target)
    with pytest.warns(cache.CacheWarning, match="symbolic link"):
        assert cache.get_or_compute("things", "k", lambda: 5) == 5
    assert not target.exists() and not p.exists()  # not created through the link; not stored
    # a lock file that is a symbolic link to an existing file: not opened, the file unchanged
    target.write_text("precious")
    assert cache.get_or_compute("things", "k", lambda: 6) == 6
    assert target.read_text() == "precious" and not p.exists()
    # an entry that is a symbolic link (to a valid entry) is not read
    assert cache.store("things", "other", 7)
    p.with_suffix(".lock").unlink()
    p.symlink_to(_entry("things", "other"))
    assert cache.load("things", "k") is None


def test_a_cached_result_says_so_in_the_table_and_the_json(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv(cache.ENV, str(tmp_path / "cache"))
    monkeypatch.setattr(verify, "_CACHE", {})
    cid = "model.sliding_indicator"
    argv = ["verify", "--only", cid, "--quiet", "--json"]
    assert cli.main(argv + [str(tmp_path / "1.json")]) == 0
    out1 = capsys.readouterr().out
    monkeypatch.setattr(verify, "_CACHE", {})
    assert cli.main(argv + [str(tmp_path / "2.json")]) == 0
    out2 = capsys.readouterr().out
    (c1,) = json.loads((tmp_path / "1.json").read_text())["claims"]
    data2 = json.loads((tmp_path / "2.json").read_text())
    (c2,) = data2["claims"]
    assert c1["cached"] is False and c2["cached"] is True and data2["cached"] == 1
    assert c1["computed"] == c2["computed"] and c2["computed"].endswith("Z")
    assert "cached" not in out1.splitlines()[0].split()
    header, _, row = out2.splitlines()[:3]
    assert header.split()[-1] == "cached"
    when = c2["computed"].replace("T", " ").replace("Z", " UTC")
    assert row.endswith(f"cached, computed {when}") and "1 read from the cache" in out2


def test_a_full_disk_leaves_the_result_uncached(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    _entry("things", "k")  # the folders exist

    def full(src, dst):
        raise OSError(28, "No space left on device")

    real = os.replace
    monkeypatch.setattr(cache.os, "replace", full)
    with pytest.warns(cache.CacheWarning, match="No space"):
        assert cache.get_or_compute("things", "k", lambda: 9) == 9
    monkeypatch.setattr(cache.os, "replace", real)
    assert cache.load("things", "k") is None
    assert [p.suffix for p in (tmp_path / "things").iterdir()] == [".lock"]  # no temporary left


# ---------------------------------------------------------------------------
# the persistent cache: location, per-claim keys, --no-cache, --clear-cache
# ---------------------------------------------------------------------------
def test_the_default_folder_is_the_users_xdg_cache_folder(tmp_path, monkeypatch):
    monkeypatch.delenv(cache.ENV)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache.default_dir() == tmp_path / "xdg" / "brushsym"
    assert cache.cache_dir() == tmp_path / "xdg" / "brushsym"
    assert stat.S_IMODE(os.stat(tmp_path / "xdg" / "brushsym").st_mode) == 0o700
    monkeypatch.setenv("XDG_CACHE_HOME", "relative/ignored")  # the XDG rule: absolute paths only
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert cache.default_dir() == tmp_path / "home" / ".cache" / "brushsym"
    monkeypatch.setenv(cache.ENV, str(tmp_path / "override"))
    assert cache.default_dir() == tmp_path / "override"


def test_the_import_graph_of_a_module(tmp_path, monkeypatch):
    """Static imports (nested in functions too, relative, ``from pkg import module``, a literal
    ``import_module``) are followed; an import by a computed name makes the module depend on
    every source."""
    files = {cache._rel(f) for f in cache.module_deps("brushsym.derivations.sect4_1_classic")}
    assert {"brushsym.derivations:sect4_1_classic.py", "brushsym:symbolic/model.py",
            "brushsym:verification/checks.py", "brushsym:symbolic/characteristics.py",
            "brushsym:symbolic/integrate.py"} <= files
    assert "brushsym.derivations:appB_lemmas.py" not in files
    assert "brushsym:sphinx/plots/sect4_1.py" not in files
    # appA_exact_patches imports brushsym.solvers.mp_reference inside a function
    files = {cache._rel(f) for f in cache.module_deps("brushsym.derivations.appA_exact_patches")}
    assert "brushsym:solvers/mp_reference.py" in files
    # plots.py reads the generated module through importlib.import_module("...literal...")
    files = {cache._rel(f) for f in cache.module_deps("brushsym.sphinx.plots.sect4_1")}
    assert "brushsym.numeric:brushsym_numeric.py" in files
    f = tmp_path / "m.py"
    f.write_text("import importlib\n\ndef g(name):\n    return importlib.import_module(name)\n")
    assert cache._imports("brushsym.m", f) == (set(), True)
    f.write_text("def g():\n    from .derivations import sect2_model\n"
                 "    import importlib\n    return importlib.import_module('brushsym.symbolic.model')\n")
    found, dynamic = cache._imports("brushsym.m", f)
    assert not dynamic and {"brushsym.derivations.sect2_model", "brushsym.symbolic.model"} <= found
    # a module whose graph cannot be known: the digest of every source
    monkeypatch.setitem(cache._GRAPH, "brushsym.fake", (f, {"brushsym"}, True))
    assert cache.module_deps("brushsym.fake") is None
    assert cache.deps_digest("brushsym.fake") == cache.source_digest()


def _edited(monkeypatch, name, text=b"\n# edited\n"):
    """As if the source file ``name`` (a path ending) had been edited: its content as seen by
    the digests gets ``text`` appended."""
    original = cache._source_bytes

    def read(f):
        data = original(f)
        return data + text if f.as_posix().endswith(name) else data

    monkeypatch.setattr(cache, "_source_bytes", read)
    monkeypatch.setattr(cache, "_DEPS_DIGESTS", {})


def test_editing_one_module_reruns_only_the_claims_depending_on_it(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    monkeypatch.setattr(verify, "_CACHE", {})
    ids = ["classic.travelling_edge", "model.rotation_matrices"]  # sect4_1_classic, sect2_model
    first = verify.run_claims(ids)
    assert all(r.ok and not r.cached for r in first)
    ran = []
    real = verify.run_claim

    def counting(claim):
        ran.append(claim.id)
        return real(claim)

    monkeypatch.setattr(verify, "run_claim", counting)
    monkeypatch.setattr(verify, "_CACHE", {})
    again = verify.run_claims(ids)
    assert ran == [] and all(r.cached for r in again)
    _edited(monkeypatch, "derivations/sect2_model.py")
    monkeypatch.setattr(verify, "_CACHE", {})
    third = verify.run_claims(ids)
    assert ran == ["model.rotation_matrices"]
    assert [r.cached for r in third] == [True, False]
    # a module both depend on (the checks): both rerun
    _edited(monkeypatch, "brushsym/verification/checks.py")
    monkeypatch.setattr(verify, "_CACHE", {})
    ran.clear()
    verify.run_claims(ids)
    assert sorted(ran) == sorted(ids)
    # a module neither imports (a plot): nothing reruns
    _edited(monkeypatch, "brushsym/sphinx/plots/sect4_1.py")
    monkeypatch.setattr(verify, "_CACHE", {})
    ran.clear()
    assert all(r.cached for r in verify.run_claims(ids)) and ran == []


def test_a_changed_package_version_misses(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    claim = REGISTRY.get("classic.travelling_edge")
    before = verify.claim_deps(claim)
    monkeypatch.setattr(sp, "__version__", sp.__version__ + ".edited")
    monkeypatch.setattr(cache, "_DEPS_DIGESTS", {})
    assert verify.claim_deps(claim) != before


def test_no_cache_recomputes_and_clear_cache_empties(tmp_path, monkeypatch, capsys):
    d = tmp_path / "cache"
    monkeypatch.setenv(cache.ENV, str(d))
    monkeypatch.setattr(verify, "_CACHE", {})
    only = ["verify", "--only", "classic.travelling_edge", "--quiet", "-j", "1"]
    assert cli.main(only) == 0
    entries = list((d / "claims").glob("*.entry"))
    assert len(entries) == 1
    capsys.readouterr()
    monkeypatch.setattr(verify, "_CACHE", {})
    assert cli.main(only) == 0
    assert "cached, computed" in capsys.readouterr().out
    ran = []
    real = verify.run_claim
    monkeypatch.setattr(verify, "run_claim", lambda c: ran.append(c.id) or real(c))
    monkeypatch.setattr(verify, "_CACHE", {})
    assert cli.main(only + ["--no-cache"]) == 0
    assert ran == ["classic.travelling_edge"] and "cached" not in capsys.readouterr().out
    assert cache.enabled()  # switched on again after the command
    # --clear-cache: every entry removed; a symbolic link in the folder is removed, not followed
    outside = tmp_path / "outside.entry"
    outside.write_text("keep")
    (d / "claims" / "link.entry").symlink_to(outside)
    assert cli.main(["verify", "--clear-cache"]) == 0
    assert "removed" in capsys.readouterr().out
    assert not list(d.rglob("*.entry")) and outside.read_text() == "keep"
    monkeypatch.setattr(verify, "_CACHE", {})
    ran.clear()
    assert cli.main(only) == 0 and ran == ["classic.travelling_edge"]
    # given with other options it is refused before any work
    assert cli.main(["verify", "--clear-cache", "--only", "classic.*"]) == 2
    assert "--clear-cache is given alone" in capsys.readouterr().err


def test_clear_cache_refuses_a_folder_others_can_write(tmp_path, monkeypatch, capsys):
    d = tmp_path / "c"
    d.mkdir()
    (d / "claims").mkdir()
    (d / "claims" / "x.entry").write_text("x")
    os.chmod(d, 0o777)
    monkeypatch.setenv(cache.ENV, str(d))
    assert cli.main(["verify", "--clear-cache"]) == 2
    assert "writable by its group or by others" in capsys.readouterr().err
    assert (d / "claims" / "x.entry").exists()


def test_recorded_cpu_times_are_authenticated_json(tmp_path, monkeypatch):
    monkeypatch.setenv(cache.ENV, str(tmp_path))
    monkeypatch.setattr(verify, "_CACHE", {})
    (r,) = verify.run_claims(["classic.travelling_edge"])
    assert r.cpu > 0 and verify.recorded_cpu() == {"classic.travelling_edge": r.cpu}
    (entry,) = (tmp_path / "timings").glob("*.entry")
    tag, fmt, payload = entry.read_bytes().split(b"\n", 2)
    assert fmt == b"json"
    entry.write_bytes(tag + b"\n" + fmt + b"\n" + payload.replace(b"classic", b"forged"))
    assert verify.recorded_cpu() == {}


def test_the_docs_mark_a_cached_result(tmp_path, monkeypatch):
    """The pages that show a claim's status say when it was read from the cache, and when it was
    computed (brushsym.sphinx.ext)."""
    import dataclasses

    from brushsym.sphinx import ext as sphinxext

    monkeypatch.setenv(cache.ENV, str(tmp_path))
    monkeypatch.setattr(verify, "_CACHE", {})
    (r,) = verify.run_claims(["classic.travelling_edge"])
    assert sphinxext._cached_note(r) == "" and sphinxext._cached_note(r, "; ") == ""
    c = dataclasses.replace(r, cached=True)
    when = r.computed.replace("T", " ").replace("Z", " UTC")
    assert sphinxext._cached_note(c) == f"cached, computed {when}"
    assert sphinxext._cached_note(c, " (", ")") == f" (cached, computed {when})"
