"""Fixtures of the documentation tests: the docs are built once per session
(``sphinx-build -W``, in a subprocess, into a temporary folder) and the build
is shared by ``test_docs.py`` and ``test_docs_browser.py``.

The session's processes (the tests, with pytest-xdist its workers, and the
documentation builds and README commands they start) share one disk cache of
claim results and lowered kernels (:mod:`brushsym.cache`): a fresh folder per
session, set here before any worker or subprocess starts, removed at exit.
``BRUSHSYM_CACHE_DIR`` set beforehand is kept (and not removed).  Its entries are authenticated
with the user's cache key (:func:`brushsym.cache.key_path`, outside the folder), which the
processes of the session share."""

from __future__ import annotations

import atexit
import dataclasses
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"

if not os.environ.get("BRUSHSYM_CACHE_DIR"):
    _cache = tempfile.mkdtemp(prefix="brushsym-test-cache-")
    os.environ["BRUSHSYM_CACHE_DIR"] = _cache
    atexit.register(shutil.rmtree, _cache, ignore_errors=True)


# Wall-clock bounds of the subprocesses the tests start.  They are there to catch a hang, never to
# judge speed: a test's verdict must not depend on an idle machine.  A documentation build (or the
# README's main command) with a cold cache runs every claim, about 800 CPU-seconds on one core, plus
# the pages and figures; on a 2-core machine shared by the other test worker and other jobs it can
# take several times its idle wall time, so the bound is hours, not the minutes it takes idle.
HANG_TIMEOUT = 4 * 3600
# a short subprocess (an example of the docs, a compiled C example): seconds idle, minutes loaded
SHORT_TIMEOUT = 1800


@dataclasses.dataclass
class DocsBuild:
    srcdir: Path
    outdir: Path
    seconds: float
    output: str


def sphinx_build(srcdir, outdir, *extra, timeout=HANG_TIMEOUT):
    """Run ``sphinx-build -W --keep-going -b html`` in a subprocess (``timeout``: a bound that
    only catches a hang, :data:`HANG_TIMEOUT`)."""
    cmd = [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-b", "html", *extra,
           str(srcdir), str(outdir)]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=timeout)
    return proc, time.perf_counter() - t0


@pytest.fixture(scope="session")
def docs_build(tmp_path_factory) -> DocsBuild:
    """The documentation of this checkout, built once per session."""
    outdir = tmp_path_factory.mktemp("docs") / "html"
    proc, seconds = sphinx_build(DOCS, outdir)
    output = proc.stdout + proc.stderr
    if proc.returncode != 0:
        pytest.fail(f"sphinx-build -W failed (exit {proc.returncode}) after {seconds:.0f} s:\n"
                    f"{proc.stderr[-8000:]}\n--- stdout (end) ---\n{proc.stdout[-3000:]}",
                    pytrace=False)
    return DocsBuild(DOCS, outdir, seconds, output)


# Tests that run every claim, build the documentation or run the README's main command: one
# pytest-xdist group, so that they run in one worker, in this order, and each after the first
# reads the claim results and kernels back from the cache instead of computing them again.
# Every other test module is a group of its own (its module fixtures are computed once).
CLAIMS_GROUP = ("test_docs.py", "test_docs_browser.py", "test_tasks.py", "test_verify.py")


# The tests of test_claims.py, one per claim, are no group: the workers share them (and their
# results, through the cache) in the reverse order of the group's.
SHARED = ("test_claims.py",)


def pytest_collection_modifyitems(config, items):
    for item in items:
        name = Path(str(item.fspath)).name
        if name in SHARED:
            continue
        group = "claims" if name in CLAIMS_GROUP else name
        item.add_marker(pytest.mark.xdist_group(group))
