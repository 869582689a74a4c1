"""The persistent disk cache of claim results, lowered kernels and figures.

Verifying every claim and lowering every kernel take minutes; a rerun after an edit should
cost only what the edit changed.  :func:`brushsym.verification.verify.run_claims` (for the claims of
``derivations/``), :func:`brushsym.codegen.generate.load_kernels` and the documentation's
figures keep their results in a per-user folder, and later processes read them back instead
of computing them again.  The folder (:func:`default_dir`) is ``$XDG_CACHE_HOME/brushsym``
(``~/.cache/brushsym`` by default), or the folder named by ``BRUSHSYM_CACHE_DIR`` (the test
suite sets a fresh one for each session, ``tests/conftest.py``).  ``brushsym verify
--no-cache`` reads and writes nothing there (:func:`set_enabled`); ``brushsym verify
--clear-cache`` empties it (:func:`clear`).

Keys
    An entry is named by :func:`entry_name` (``kind``, ``key`` and a dependency
    digest), the one place an entry's name is made.  A claim's digest
    (:func:`brushsym.verification.verify.claim_deps`) is :func:`deps_digest` of its module: the
    sources of the brushsym modules it imports, transitively (its static import
    graph, read with :mod:`ast`, :func:`module_deps`; the generated ``numeric/``
    module where it reads it), the data files beside them, and the versions of
    Python, SymPy, mpmath and NumPy; editing one derivations module changes the
    digest of the claims that depend on it only.  A module that imports another by
    a computed name depends on every source (:func:`source_digest`).  A lowered
    kernel is keyed on its whole spec and the digest of the lowering code
    (:func:`brushsym.codegen.generate.lowering_deps`); a figure on
    :func:`source_digest`.

The cache is no way in
    * Nothing read from the folder is trusted before it is authenticated: every
      entry carries an HMAC-SHA256 tag of its kind, its name and its content under
      a per-user key (:func:`key_path`, 32 random bytes in a private per-user state
      folder outside the cache folder, created with mode 0600).  An entry whose tag
      does not verify (forged, altered, written under another key, truncated) is
      ignored and recomputed, never decoded.
    * Entries that can be JSON are JSON (claim results: ``encode``/``decode`` of
      :func:`get_or_compute`); only what cannot be (the lowered kernels, the
      documentation's figures) is pickled, and a pickle is unpickled only after its
      tag has been verified.
    * A cache folder (or one of its entry folders) that is not a directory, is
      owned by another user or is writable by its group or by others is refused:
      a :class:`CacheWarning` says why and nothing is cached.  Missing folders are
      created with mode 0700.  Lock and entry files are opened with ``O_NOFOLLOW``
      (a symbolic link is never followed; an entry or lock that is one is not
      used) and created with mode 0600.
"""

from __future__ import annotations

import contextlib
import errno
import functools
import hashlib
import hmac
import importlib
import json
import os
import pickle
import platform
import re
import stat
import tempfile
import warnings
from pathlib import Path

ENV = "BRUSHSYM_CACHE_DIR"
_DIGEST = None
KEY_BYTES = 32
_MAGIC = b"brushsym-cache-1\n"
_O_NOFOLLOW = getattr(os, "O_NOFOLLOW", 0)
_O_CLOEXEC = getattr(os, "O_CLOEXEC", 0)


class CacheWarning(UserWarning):
    """The cache folder or the cache key cannot be used safely: nothing is cached."""


_WARNED: set = set()


def _refuse(what: str) -> None:
    """Warn (once per process and message) that the cache is not used, and why."""
    if what not in _WARNED:
        _WARNED.add(what)
        warnings.warn(f"brushsym cache not used: {what}", CacheWarning, stacklevel=3)


def _private_dir(d: Path, what: str) -> str | None:
    """Create ``d`` (mode 0700) if missing; the reason it is unsafe, or None when it is fine:
    a directory owned by this user, not writable by its group or by others."""
    try:
        if not d.exists() and not d.is_symlink():
            d.mkdir(mode=0o700, parents=True, exist_ok=True)
            os.chmod(d, 0o700)
        st = os.stat(d)
    except (OSError, ValueError) as exc:
        return f"{what} {d} cannot be created or read ({exc})"
    if not stat.S_ISDIR(st.st_mode):
        return f"{what} {d} is not a directory"
    if hasattr(os, "getuid") and st.st_uid != os.getuid():
        return f"{what} {d} is owned by another user (uid {st.st_uid})"
    if st.st_mode & (stat.S_IWGRP | stat.S_IWOTH):
        return (f"{what} {d} is writable by its group or by others "
                f"(mode {stat.S_IMODE(st.st_mode):04o}; it must be private, e.g. 0700)")
    return None


_ENABLED = True


def set_enabled(on: bool) -> None:
    """Switch the disk cache on or off for this process (``brushsym verify --no-cache`` reads
    nothing from it; the worker processes of a run inherit the setting)."""
    global _ENABLED
    _ENABLED = bool(on)


def enabled() -> bool:
    """Whether results may be read from the disk cache in this process."""
    return _ENABLED


def default_dir() -> Path | None:
    """The cache folder: ``BRUSHSYM_CACHE_DIR`` when set, else ``$XDG_CACHE_HOME/brushsym``
    (``~/.cache/brushsym`` by default); None when there is no home folder to put it in."""
    d = os.environ.get(ENV)
    if d:
        return Path(d)
    base = os.environ.get("XDG_CACHE_HOME") or ""
    if os.path.isabs(base):
        return Path(base) / "brushsym"
    try:
        return Path.home() / ".cache" / "brushsym"
    except (RuntimeError, KeyError, OSError):
        return None


def cache_dir() -> Path | None:
    """The cache folder (:func:`default_dir`), or None (no caching: switched off, or no home).

    The folder is created (mode 0700) when missing; one that is not a private directory of
    this user (:func:`check_dir`) is refused with a :class:`CacheWarning` (None)."""
    if not _ENABLED:
        return None
    d = default_dir()
    if d is None:
        _refuse("no folder for the cache (no home folder and no BRUSHSYM_CACHE_DIR)")
        return None
    why = check_dir(d)
    if why:
        _refuse(f"{ENV if os.environ.get(ENV) else 'the cache folder'}: {why}")
        return None
    return d


def clear() -> int:
    """Empty the cache folder (:func:`default_dir`): remove the entry, lock and temporary files
    brushsym made in its entry folders, never following a symbolic link; the number of files
    removed.  A folder that is not a private directory of this user is refused
    (:class:`~brushsym.errors.InputError`, nothing removed)."""
    from ..errors import InputError

    d = default_dir()
    if d is None:
        raise InputError("the cache folder is known (a home folder or BRUSHSYM_CACHE_DIR)",
                         detail="no home folder and BRUSHSYM_CACHE_DIR unset")
    if not d.exists() and not d.is_symlink():
        return 0
    why = check_dir(d)
    if why:
        raise InputError("the cache folder to clear is a private folder of this user", detail=why)
    removed = 0
    for sub in sorted(d.iterdir()):
        if sub.is_symlink() or not sub.is_dir():
            continue
        if _private_dir(sub, "cache folder"):
            continue  # not ours to empty
        for f in sorted(sub.iterdir()):
            if f.suffix in (".entry", ".lock", ".tmp") and (f.is_symlink() or f.is_file()):
                with contextlib.suppress(FileNotFoundError):
                    f.unlink()  # unlinks a symbolic link itself, never its target
                    removed += 1
        with contextlib.suppress(OSError):
            sub.rmdir()  # only if now empty
    return removed


def check_dir(d: Path) -> str | None:
    """Why the cache folder ``d`` cannot be used (None when it can); creates it if missing."""
    return _private_dir(Path(d), "cache folder")


def key_path() -> Path:
    """The file of the per-user cache key: ``$XDG_STATE_HOME/brushsym/cache.key``
    (``~/.local/state/brushsym/cache.key`` by default), outside any cache folder."""
    base = os.environ.get("XDG_STATE_HOME") or ""
    base = Path(base) if os.path.isabs(base) else Path.home() / ".local" / "state"
    return base / "brushsym" / "cache.key"


def _read_key(p: Path) -> bytes:
    fd = os.open(p, os.O_RDONLY | _O_NOFOLLOW | _O_CLOEXEC)
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise OSError(f"{p} is not a regular file")
        if hasattr(os, "getuid") and st.st_uid != os.getuid():
            raise OSError(f"{p} is owned by another user (uid {st.st_uid})")
        if st.st_mode & 0o077:
            raise OSError(f"{p} is readable or writable by others "
                          f"(mode {stat.S_IMODE(st.st_mode):04o}; it must be 0600)")
        data = os.read(fd, KEY_BYTES + 1)
    finally:
        os.close(fd)
    if len(data) != KEY_BYTES:
        raise OSError(f"{p} does not hold a key of {KEY_BYTES} bytes")
    return data


def cache_key() -> bytes | None:
    """The per-user key authenticating the entries (created on first use), or None with a
    :class:`CacheWarning` when it cannot be created or read safely."""
    try:
        p = key_path()
    except (RuntimeError, KeyError, OSError) as exc:  # no home folder
        _refuse(f"no folder for the cache key ({exc})")
        return None
    why = _private_dir(p.parent, "cache key folder")
    if why:
        _refuse(why)
        return None
    try:
        return _read_key(p)
    except FileNotFoundError:
        pass
    except OSError as exc:
        _refuse(f"cache key: {exc}")
        return None
    try:  # a new key, written whole to a private temporary file, then linked into place
        fd, tmp = tempfile.mkstemp(dir=p.parent, prefix=".key-")
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(os.urandom(KEY_BYTES))
                f.flush()
                os.fsync(f.fileno())
            try:
                os.link(tmp, p)  # fails if another process made one meanwhile: that one is used
            except FileExistsError:
                pass
        finally:
            os.unlink(tmp)
        return _read_key(p)
    except OSError as exc:
        _refuse(f"cache key {p} cannot be created ({exc})")
        return None


def source_digest() -> str:
    """Digest of the sources of ``brushsym``, the registered content and ``numeric/`` and of the versions
    of the packages the results depend on (computed once per process)."""
    global _DIGEST
    if _DIGEST is None:
        h = hashlib.sha256(_versions())
        for root in _roots():
            for f in sorted(root.rglob("*.py")):
                h.update(str(f.relative_to(root)).encode() + b"\0")
                h.update(f.read_bytes() + b"\0")
        _DIGEST = h.hexdigest()
    return _DIGEST


def _versions() -> bytes:
    import mpmath
    import numpy
    import sympy
    from sympy.external.gmpy import GROUND_TYPES

    return b"".join(v.encode() + b"\0" for v in (platform.python_version(), sympy.__version__,
                                                 GROUND_TYPES, mpmath.__version__, numpy.__version__,
                                                 mpmath.libmp.BACKEND))


# --- what a module depends on: its static import graph within brushsym --------------------
#: modules whose imports by a non-literal name only load a registry (every derivation, every figure
#: module) or the root packages: they make no claim depend on every module
_LOADERS = {"brushsym.verification.claims", "brushsym.verification.cache", "brushsym.sphinx.registry"}
_GRAPH: dict = {}
_DEPS_DIGESTS: dict = {}


def _module_file(name: str) -> Path | None:
    """The source file of the module ``name`` within the roots (:func:`_root_packages`),
    or None (outside them, or no such module); found by path, without importing anything."""
    best = None
    for r, pkg in zip(_roots(), _root_packages()):
        if name == pkg or name.startswith(pkg + "."):
            if best is None or len(pkg) > len(best[1]):
                best = (r, pkg)
    if best is None:
        return None
    r, pkg = best
    rest = name[len(pkg):].lstrip(".").split(".") if name != pkg else []
    base = r.joinpath(*rest) if rest else r
    for f in (base / "__init__.py", base.with_suffix(".py") if rest else None):
        if f is not None and f.is_file():
            return f.resolve()
    return None


_IMPORT_CALL = re.compile(rb"(?:import_module|__import__)\s*\(")
_LITERAL_IMPORT = re.compile(rb"""(?:import_module|__import__)\s*\(\s*(['"])([\w.]+)\1\s*\)""")


def _statements(body):
    """Every statement of ``body``, nested ones (in functions, classes, branches) included."""
    import ast

    todo = list(body)
    while todo:
        node = todo.pop()
        yield node
        for field in ("body", "orelse", "finalbody", "handlers", "cases"):
            sub = getattr(node, field, None)
            if isinstance(sub, list):
                todo.extend(n for n in sub if isinstance(n, ast.AST))


def _imports(name: str, f: Path) -> tuple[set, bool]:
    """Names of the brushsym modules ``name`` (file ``f``) imports anywhere in its code
    (``import``, ``from ... import``, ``importlib.import_module("literal")``), their parent
    packages included, and whether it also imports a module by a computed name."""
    import ast

    src = f.read_bytes()
    tree = ast.parse(src, filename=str(f))
    pkg = name if f.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in _statements(tree.body):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg.split(".")
                base = base[:len(base) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            found.add(mod)
            found.update(f"{mod}.{a.name}" for a in node.names)  # kept if a module
    calls = len(_IMPORT_CALL.findall(src))
    literal = [m.group(2).decode() for m in _LITERAL_IMPORT.finditer(src)]
    found.update(literal)
    dynamic = calls > len(literal)  # an import by a name computed at run time
    out = set()
    for m in found:
        parts = m.split(".")
        out.update(".".join(parts[:i]) for i in range(1, len(parts) + 1))
    roots = _root_packages()
    return ({m for m in out if any(m == r or m.startswith(r + ".") for r in roots)},
            dynamic and name not in _LOADERS)


def module_deps(*names: str) -> list | None:
    """The source files of the modules ``names`` and of every brushsym module they import,
    transitively (the static import graph, :mod:`ast`), sorted; None when one of them imports
    a module by a computed name (then it may depend on any source)."""
    files, todo, seen = {}, list(names), set()
    while todo:
        n = todo.pop()
        if n in seen:
            continue
        seen.add(n)
        if n not in _GRAPH:
            f = _module_file(n)
            _GRAPH[n] = None if f is None else (f, *_imports(n, f))
        entry = _GRAPH[n]
        if entry is None:
            continue
        f, imported, dynamic = entry
        if dynamic:
            return None
        files[n] = f
        todo.extend(imported - seen)
    return sorted(set(files.values()))


def _data_files(files) -> list:
    """The files other than Python sources in the folders (and their subfolders) of ``files``:
    data a module may read (golden references, the generated C next to the NumPy module)."""
    out = set()
    for d in {f.parent for f in files}:
        for g in d.rglob("*"):
            if g.is_file() and g.suffix not in (".py", ".pyc") and "__pycache__" not in g.parts \
                    and not any(p.startswith(".") for p in g.relative_to(d).parts):
                out.add(g)
    return sorted(out)


def _source_bytes(f: Path) -> bytes:
    """The content of a file a digest covers."""
    return f.read_bytes()


def _rel(f: Path) -> str:
    """``f`` relative to the root holding it, named by the root's package (the same for every
    checkout of the same sources)."""
    for r, name in zip(_roots(), _root_packages()):
        if r in f.parents:
            return f"{name}:{f.relative_to(r).as_posix()}"
    return f.as_posix()


def deps_digest(*names: str) -> str:
    """Digest of what the modules ``names`` depend on: the source files of their static import
    graph within brushsym (:func:`module_deps`), the data files in those files' folders, and
    the versions of Python, SymPy, mpmath and NumPy.  When the graph cannot be known (an
    import by a computed name) it is :func:`source_digest`, which covers every source."""
    key = tuple(sorted(names))
    if key in _DEPS_DIGESTS:
        return _DEPS_DIGESTS[key]
    files = module_deps(*names)
    if files is None:
        d = source_digest()
    else:
        h = hashlib.sha256(b"deps-1\0" + _versions())
        for f in files + _data_files(files):
            h.update(_rel(f).encode("utf-8", "surrogateescape") + b"\0")
            h.update(_source_bytes(f) + b"\0")
        d = h.hexdigest()
    _DEPS_DIGESTS[key] = d
    return d


@functools.cache
def _root_packages() -> tuple:
    """The packages whose sources the digests cover: brushsym itself, the content packages
    registered into it (:func:`brushsym.verification.claims.content_packages`, the same the
    registry loads) and the generated ``brushsym.numeric``."""
    from .claims import content_packages

    return ("brushsym", *content_packages(), "brushsym.numeric")


@functools.cache
def _roots() -> tuple:
    """The folders of :func:`_root_packages`, in the same order."""
    return tuple(Path(importlib.import_module(name).__file__).resolve().parent
                 for name in _root_packages())


def covers(fn) -> bool:
    """Whether the code of the function ``fn`` is in a source file the digest covers."""
    code = getattr(fn, "__code__", None)
    if code is None:
        return False
    f = Path(code.co_filename).resolve()
    return f.suffix == ".py" and f.is_file() and any(r in f.parents for r in _roots())


def entry_name(kind: str, key: str, deps: str | None = None) -> str:
    """The file name (without suffix) of the entry ``(kind, key)`` computed from sources whose
    digest is ``deps`` (default :func:`source_digest`): the one place an entry's key is made."""
    deps = source_digest() if deps is None else deps
    return hashlib.sha256("\0".join((deps, kind, key)).encode("utf-8", "surrogatepass")).hexdigest()


def _path(kind: str, key: str, deps: str | None = None) -> Path | None:
    d = cache_dir()
    if d is None:
        return None
    sub = d / kind
    why = _private_dir(sub, "cache folder")
    if why:
        _refuse(why)
        return None
    return sub / f"{entry_name(kind, key, deps)}.entry"


def _tag(key: bytes, kind: str, name: str, fmt: bytes, payload: bytes) -> bytes:
    msg = b"\0".join((_MAGIC, kind.encode(), name.encode(), fmt, payload))
    return hmac.new(key, msg, hashlib.sha256).hexdigest().encode()


def _read_nofollow(p: Path) -> bytes | None:
    try:
        fd = os.open(p, os.O_RDONLY | _O_NOFOLLOW | _O_CLOEXEC)
    except OSError:  # missing, or a symbolic link (ELOOP): not read
        return None
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            return None
        chunks = []
        while True:
            b = os.read(fd, 1 << 20)
            if not b:
                return b"".join(chunks)
            chunks.append(b)
    finally:
        os.close(fd)


def _authenticated(p: Path, kind: str) -> tuple[bytes, bytes] | None:
    """``(format, payload)`` of the entry file ``p`` if its tag verifies under the user's key."""
    data = _read_nofollow(p)
    key = cache_key() if data is not None else None
    if key is None:
        return None
    head, sep, rest = data.partition(b"\n")
    fmt, sep2, payload = rest.partition(b"\n")
    if not (sep and sep2) or fmt not in (b"json", b"pickle"):
        return None
    if not hmac.compare_digest(head, _tag(key, kind, p.stem, fmt, payload)):
        return None  # forged, altered or written under another key: never decoded
    return fmt, payload


def load(kind: str, key: str, decode=None, deps: str | None = None):
    """The object stored under ``(kind, key)`` for these sources, or None (missing, refused,
    unauthenticated or undecodable).  ``decode``: the function of a JSON entry's data (an entry
    stored with ``encode``); without it the entry is an authenticated pickle."""
    p = _path(kind, key, deps)
    if p is None:
        return None
    entry = _authenticated(p, kind)
    if entry is None:
        return None
    fmt, payload = entry
    try:
        if decode is not None:
            return decode(json.loads(payload.decode("utf-8"))) if fmt == b"json" else None
        return pickle.loads(payload) if fmt == b"pickle" else None
    except Exception:  # a damaged entry is recomputed
        return None


def store(kind: str, key: str, obj, encode=None, decode=None, deps: str | None = None) -> bool:
    """Keep ``obj`` under ``(kind, key)``; whether it was stored.

    With ``encode`` the entry is the JSON of ``encode(obj)``, stored only when ``decode`` reads
    it back equal to ``obj`` (an exact round trip); otherwise a pickle.  Either carries its
    HMAC tag.  The file is written to a private temporary file, then renamed, so that a
    concurrent reader sees the whole entry or none."""
    p = _path(kind, key, deps)
    if p is None:
        return False
    k = cache_key()
    if k is None:
        return False
    try:
        if encode is not None:
            text = json.dumps(encode(obj), allow_nan=False, sort_keys=True)
            if decode is not None and decode(json.loads(text)) != obj:
                return False  # the round trip is not exact: not cached
            fmt, payload = b"json", text.encode("utf-8")
        else:
            fmt, payload = b"pickle", pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)
    except Exception:  # not encodable: not cached
        return False
    data = _tag(k, kind, p.stem, fmt, payload) + b"\n" + fmt + b"\n" + payload
    try:
        fd, tmp = tempfile.mkstemp(dir=p.parent, suffix=".tmp")
    except OSError as exc:
        _refuse(f"cannot write in {p.parent} ({exc})")
        return False
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, p)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(exc, OSError):  # a full disk, say: the result stands, it is not cached
            _refuse(f"cannot write in {p.parent} ({exc})")
            return False
        raise
    return True


def _open_lock(p: Path) -> int | None:
    """The descriptor of the lock file ``p`` (created 0600), never through a symbolic link;
    None (with a warning) if it is one or cannot be opened."""
    try:
        fd = os.open(p, os.O_RDWR | os.O_CREAT | _O_NOFOLLOW | _O_CLOEXEC, 0o600)
    except OSError as exc:
        reason = "is a symbolic link (not followed)" if exc.errno == errno.ELOOP else f"({exc})"
        _refuse(f"lock file {p} {reason}")
        return None
    if not stat.S_ISREG(os.fstat(fd).st_mode):
        os.close(fd)
        _refuse(f"lock file {p} is not a regular file")
        return None
    return fd


@contextlib.contextmanager
def _locked(p: Path, wait=True):
    """An exclusive lock on ``p`` + ``.lock`` (POSIX ``flock``; no lock elsewhere): yields
    True once it holds it, False at once if another process does and not ``wait``, or None
    when the lock file cannot be used safely (then nothing is stored)."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        yield True
        return
    fd = _open_lock(p.with_suffix(".lock"))
    if fd is None:
        yield None
        return
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
        except BlockingIOError:
            yield False
            return
        except OSError as exc:  # no locks on this file system
            _refuse(f"cannot lock {p.with_suffix('.lock')} ({exc})")
            yield None
            return
        try:
            yield True
        finally:
            fcntl.flock(fd, fcntl.LOCK_UN)
    finally:
        os.close(fd)


def busy(kind: str, key: str, deps: str | None = None) -> bool:
    """Whether another process is computing the entry ``(kind, key)`` now (its lock held)."""
    p = _path(kind, key, deps)
    if p is None or p.exists():
        return False
    with _locked(p, wait=False) as got:
        return got is False


def get_or_compute(kind: str, key: str, compute, valid=lambda v: v is not None,
                   encode=None, decode=None, deps: str | None = None, loaded=None):
    """The entry ``(kind, key)``, computed by ``compute()`` and stored when missing.

    ``encode`` / ``decode``: store the entry as JSON (see :func:`store`); ``deps``: the digest
    of what the entry depends on (:func:`entry_name`); ``loaded(value)``: applied to a value
    read back from the folder (to mark it as cached).  While one process computes an entry,
    the others asking for it wait for it (a lock per entry) instead of computing it again.
    Without a cache folder (or a key): ``compute()``."""
    p = _path(kind, key, deps)
    if p is None:
        return compute()
    mark = loaded or (lambda v: v)
    v = load(kind, key, decode, deps)
    if valid(v):
        return mark(v)
    with _locked(p) as got:
        if got is None:  # no safe lock: computed, not stored
            return compute()
        v = load(kind, key, decode, deps)
        if valid(v):
            return mark(v)
        v = compute()
        store(kind, key, v, encode, decode, deps)
        return v
