"""An opt-in disk cache shared by the processes of one run.

Verifying every claim and lowering every kernel take minutes, and a run of the
test suite does each several times, in several processes: the tests themselves,
the documentation build they start (which runs the claims and checks the
generated code) and the README's main command.  When the environment variable
``BRUSHSYM_CACHE_DIR`` names a folder, :func:`brushsym.verify.run_claims` (for the
claims of ``derivations/``) and :func:`brushsym.codegen.generate.load_kernels`
keep their results there and later processes read them back instead of computing
them again.  The test suite sets it to a fresh folder for each session
(``tests/conftest.py``); it is unset otherwise, and ``brushsym verify`` then
computes every result.

An entry is keyed by a digest of the source of the ``brushsym`` package, of
``derivations/`` and of the generated ``numeric/`` (every ``.py`` file, by path
and content) and by the versions of Python, SymPy, mpmath and NumPy, besides its
own key (the claim's id, the kernel's spec): a change of any source file, or of
those packages, misses.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import pickle
import platform
import tempfile
from pathlib import Path

ENV = "BRUSHSYM_CACHE_DIR"
_DIGEST = None


def cache_dir() -> Path | None:
    """The cache folder named by ``BRUSHSYM_CACHE_DIR``, or None (no caching)."""
    d = os.environ.get(ENV)
    return Path(d) if d else None


def source_digest() -> str:
    """Digest of the sources of ``brushsym``, ``derivations/`` and ``numeric/`` and of the versions
    of the packages the results depend on (computed once per process)."""
    global _DIGEST
    if _DIGEST is None:
        import mpmath
        import numpy
        import sympy

        h = hashlib.sha256()
        for v in (platform.python_version(), sympy.__version__, mpmath.__version__, numpy.__version__):
            h.update(v.encode() + b"\0")
        for root in _roots():
            for f in sorted(root.rglob("*.py")):
                h.update(str(f.relative_to(root)).encode() + b"\0")
                h.update(f.read_bytes() + b"\0")
        _DIGEST = h.hexdigest()
    return _DIGEST


def _roots():
    import brushsym
    import brushsym.derivations
    import brushsym.numeric

    return [Path(p.__file__).resolve().parent for p in (brushsym, brushsym.derivations, brushsym.numeric)]


def covers(fn) -> bool:
    """Whether the code of the function ``fn`` is in a source file the digest covers."""
    code = getattr(fn, "__code__", None)
    if code is None:
        return False
    f = Path(code.co_filename).resolve()
    return f.suffix == ".py" and f.is_file() and any(r in f.parents for r in _roots())


def _path(kind: str, key: str) -> Path | None:
    d = cache_dir()
    if d is None:
        return None
    name = hashlib.sha256((source_digest() + "\0" + key).encode()).hexdigest()
    return d / kind / f"{name}.pickle"


def load(kind: str, key: str):
    """The object stored under ``(kind, key)`` for these sources, or None."""
    p = _path(kind, key)
    if p is None or not p.is_file():
        return None
    try:
        with open(p, "rb") as f:
            return pickle.load(f)
    except Exception:  # a damaged entry is recomputed
        return None


def store(kind: str, key: str, obj) -> None:
    """Keep ``obj`` under ``(kind, key)`` (written to a temporary file, then renamed,
    so that a concurrent reader sees the whole entry or none)."""
    p = _path(kind, key)
    if p is None:
        return
    p.parent.mkdir(parents=True, exist_ok=True)
    try:
        data = pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)
    except Exception:  # not picklable: not cached
        return
    fd, tmp = tempfile.mkstemp(dir=p.parent, suffix=".tmp")
    with os.fdopen(fd, "wb") as f:
        f.write(data)
    os.replace(tmp, p)


@contextlib.contextmanager
def _locked(p: Path, wait=True):
    """An exclusive lock on ``p`` + ``.lock`` (POSIX ``flock``; no lock elsewhere): yields
    True once it holds it, or False at once if another process does and not ``wait``."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        yield True
        return
    p.parent.mkdir(parents=True, exist_ok=True)
    with open(p.with_suffix(".lock"), "a+") as f:
        try:
            fcntl.flock(f, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
        except BlockingIOError:
            yield False
            return
        try:
            yield True
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def busy(kind: str, key: str) -> bool:
    """Whether another process is computing the entry ``(kind, key)`` now (its lock held)."""
    p = _path(kind, key)
    if p is None or p.exists():
        return False
    with _locked(p, wait=False) as got:
        return not got


def get_or_compute(kind: str, key: str, compute, valid=lambda v: v is not None):
    """The entry ``(kind, key)``, computed by ``compute()`` and stored when missing.

    While one process computes an entry, the others asking for it wait for it (a lock
    per entry) instead of computing it again.  Without a cache folder: ``compute()``."""
    p = _path(kind, key)
    if p is None:
        return compute()
    v = load(kind, key)
    if valid(v):
        return v
    with _locked(p):
        v = load(kind, key)
        if valid(v):
            return v
        v = compute()
        store(kind, key, v)
        return v
