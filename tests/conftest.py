"""Fixtures of the documentation tests: the docs are built once per session
(``sphinx-build -W``, in a subprocess, into a temporary folder) and the build
is shared by ``test_docs.py`` and ``test_docs_browser.py``.

The session's processes (the tests, with pytest-xdist its workers, and the
documentation builds and README commands they start) share one disk cache of
claim results and lowered kernels (:mod:`brushsym.verification.cache`): a fresh folder per
session, set here before any worker or subprocess starts, removed at exit.
``BRUSHSYM_CACHE_DIR`` set beforehand is kept (and not removed).  Its entries are authenticated
with the user's cache key (:func:`brushsym.verification.cache.key_path`, outside the folder), which the
processes of the session share."""

from __future__ import annotations

import os

# SymPy's ground types as brushsym sets them, before any module imports SymPy (brushsym/__init__.py)
os.environ.setdefault("SYMPY_GROUND_TYPES", "gmpy")

import atexit  # noqa: E402
import shutil
import tempfile
from pathlib import Path

import pytest

from support import DOCS, DocsBuild, sphinx_build

if not os.environ.get("BRUSHSYM_CACHE_DIR"):
    _cache = tempfile.mkdtemp(prefix="brushsym-test-cache-")
    os.environ["BRUSHSYM_CACHE_DIR"] = _cache
    atexit.register(shutil.rmtree, _cache, ignore_errors=True)

# A scratch folder shared by the processes of the session (the pytest-xdist workers inherit it):
# the C library built once per session lives there.
_SESSION_ENV = "BRUSHSYM_TEST_SESSION_DIR"
if not os.environ.get(_SESSION_ENV):
    _session = tempfile.mkdtemp(prefix="brushsym-test-session-")
    os.environ[_SESSION_ENV] = _session
    atexit.register(shutil.rmtree, _session, ignore_errors=True)


def _share_the_c_build():
    """One C build per session: ``compile_library`` of the committed sources with the default
    compiler and flags (what the tests' library fixtures ask for) compiles once, into the
    session folder, under a lock shared by the workers, and each call gets a copy of that
    library in the folder it names (as if it had been built there).  A build from other sources
    (``srcdir``) or with other flags is done as asked.  The key holds the digest of the C source
    and header, so a change of them builds again."""
    import fcntl
    import hashlib

    from brushsym.codegen import cbuild

    original = cbuild.compile_library

    def compile_library(dest_dir, *, cc=None, opt="-O2", srcdir=None, extra=()):
        if cc is not None or opt != "-O2" or srcdir is not None or tuple(extra):
            return original(dest_dir, cc=cc, opt=opt, srcdir=srcdir, extra=extra)
        src = cbuild.source_dir()
        h = hashlib.sha256()
        for name in ("brushsym_numeric.c", "brushsym_numeric.h"):
            h.update((src / name).read_bytes() + b"\0")
        shared = Path(os.environ[_SESSION_ENV]) / f"clib-{h.hexdigest()[:16]}"
        shared.mkdir(mode=0o700, exist_ok=True)
        built = shared / "libbrushsym_numeric.so"
        with open(shared / "lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if not built.is_file():
                original(shared)
        out = Path(dest_dir) / built.name
        shutil.copyfile(built, out)
        return out

    compile_library.__doc__ = original.__doc__
    cbuild.compile_library = compile_library


_share_the_c_build()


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


# Tests that read the documentation build or run the README's main command (every test asking
# for the session fixture ``docs_build``; the main command updates a copy of it): one
# pytest-xdist group, so that they run in one worker and share one documentation build.  The
# other tests of these modules (scratch Sphinx projects, the examples of the pages, the usage of
# tasks.py) are no group: they do not wait behind the build and the browser.
DOCS_FIXTURE = "docs_build"

# Modules whose module-scoped fixtures are costly (high-precision references, lowered kernels):
# a group each, so that a fixture is computed once.
FIXTURE_GROUPS = ("test_codegen.py", "test_codegen_c.py", "test_exact_forces.py", "test_lemmas.py",
                  "test_special.py")

# (pytest-xdist takes the groups up largest first.  Taking the documentation group up first was
# slower in a run here: its build then computed nearly every claim alone, in one process, where
# otherwise the claims computed first by the other groups and tests are read back from the cache.)

# Every other test is no group: the two workers share them test by test (claim results, kernels
# and the C library through the session's cache, computed once whichever worker asks first).


def pytest_collection_modifyitems(config, items):
    for item in items:
        name = Path(str(item.fspath)).name
        if DOCS_FIXTURE in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.xdist_group("docs"))
        elif name in FIXTURE_GROUPS:
            item.add_marker(pytest.mark.xdist_group(name))
