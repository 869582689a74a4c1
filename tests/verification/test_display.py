"""What the documentation shows of a derivation is kept beside the claim's result."""

import dataclasses

import pytest

from brushsym.verification import cache, display, verify
from brushsym.verification.claims import REGISTRY

CLAIM = "model.exact_pde"  # a cheap claim with a paper form and a derived form


@pytest.fixture
def private_cache(tmp_path, tmp_path_factory, monkeypatch):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path_factory.mktemp("state")))
    monkeypatch.setenv(cache.ENV, str(tmp_path / "cache"))
    monkeypatch.setattr(cache, "_WARNED", set())
    return tmp_path / "cache"


def _fresh(claim):
    """A copy of ``claim`` with no body built."""
    return dataclasses.replace(claim, _body=None)


def _no_build(claim):
    raise AssertionError("the derivation was built again")


def test_verify_keeps_the_display_and_the_docs_read_it_without_building(private_cache, monkeypatch):
    claim = _fresh(REGISTRY.get(CLAIM))
    expected = display.display_of(_fresh(claim))
    assert expected["paper"] and expected["derived"]
    deps = verify.claim_deps(claim)
    assert cache.load("display", claim.id, display._decode_display, deps=deps) is None
    r = verify._run_shared(claim)
    assert r.ok and not r.cached
    assert cache.load("display", claim.id, display._decode_display, deps=deps) == expected
    monkeypatch.setattr(display, "display_of", _no_build)
    assert display.display(_fresh(claim)) == expected  # read back: nothing built
    # a missing entry (here: another claim) is built, which this test forbids: the check can fail
    with pytest.raises(AssertionError, match="built again"):
        display.display(_fresh(REGISTRY.get("model.constitutive_law")))


def test_a_display_read_back_is_checked_and_a_failed_build_never_kept(private_cache):
    claim = REGISTRY.get(CLAIM)
    with pytest.raises(ValueError):
        display._decode_display({"paper": [1], "derived": [], "steps": [], "extra": [], "notes": ""})
    with pytest.raises(ValueError):
        display._decode_display({"error": "x"})

    def fails():
        raise RuntimeError("cannot build")

    broken = dataclasses.replace(claim, _body=None, build=fails)
    assert display.display_of(broken) == {"error": "RuntimeError: cannot build"}
    display.keep_display(broken)  # no body: nothing kept
    assert cache.load("display", claim.id, display._decode_display,
                      deps=verify.claim_deps(claim)) is None
    assert display._decode_display(display.display_of(_fresh(claim)))  # a good one decodes
