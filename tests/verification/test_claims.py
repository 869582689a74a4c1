"""Each claim of ``derivations/`` passes, one test per claim.

The tests run in the reverse of the registry's order and, unlike the other modules, are
not one pytest-xdist group (tests/conftest.py): the workers share them, and the disk cache
(:mod:`brushsym.verification.cache`) passes their results to the tests that run every claim or build the
documentation, which run the claims in the registry's order, each taking up first the
claims nobody is computing (:func:`brushsym.verification.verify.run_claims`)."""

from __future__ import annotations

import pytest

from brushsym.verification import cache
from brushsym.verification.claims import REGISTRY
from brushsym.verification.verify import result_for

CLAIMS = [c.id for c in REGISTRY.select(None) if cache.covers(c.build)]


def test_every_claim_is_from_the_derivations():
    assert len(CLAIMS) == len(REGISTRY.select(None)) > 60


@pytest.mark.parametrize("claim_id", CLAIMS[::-1])
def test_claim_passes(claim_id):
    r = result_for(claim_id)
    failed = [(c.name, c.detail) for c in r.checks if not c.ok]
    assert r.ok and r.checks and not failed, failed
