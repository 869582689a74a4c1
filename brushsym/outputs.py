"""Output paths of the command line, checked before any work starts, and atomic writes.

``brushsym verify --json FILE``, ``brushsym figures DIR`` and ``brushsym codegen --outdir DIR``
check their output path first (:func:`check_file`, :func:`check_dir`) and raise
:class:`~brushsym.errors.InputError` naming what is wrong, rather than failing after minutes of
work.  :func:`write_files` writes a set of files all or none.
"""

from __future__ import annotations

import contextlib
import os
import secrets
import shutil
import stat as _st
import tempfile
from pathlib import Path

from .errors import InputError

__all__ = ["check_file", "check_dir", "write_files"]


def _path(path, what) -> Path:
    if not isinstance(path, (str, os.PathLike)):
        raise InputError(f"{what} is a path", detail=f"got {type(path).__name__}")
    text = os.fspath(path)
    if isinstance(text, bytes):
        raise InputError(f"{what} is a path given as text", detail=f"got bytes {text!r}")
    if text == "" or not text.strip():
        raise InputError(f"{what} is a non-empty path", detail=f"got {text!r}")
    if "\0" in text:
        raise InputError(f"{what} is a path without NUL characters", detail=f"got {text!r}")
    return Path(text)


def _stat(p: Path, what):
    """``os.stat(p)``, None when it does not exist; other errors (a symbolic link to nothing
    among them) are InputError."""
    try:
        return os.stat(p)
    except FileNotFoundError:
        if os.path.lexists(p):
            raise InputError(f"{what} is not a dangling symbolic link",
                             detail=f"{str(p)!r} links to {os.readlink(p)!r}, which does not exist") from None
        return None
    except NotADirectoryError:
        raise InputError(f"{what} lies in a folder", detail=f"a part of {str(p)!r} is a file, not a folder") \
            from None
    except (OSError, ValueError) as exc:
        shown = str(p) if len(str(p)) <= 200 else str(p)[:200] + "..."
        raise InputError(f"{what} can be examined", detail=f"{shown!r}: {exc.strerror or exc}") from None


def _writable_dir(d: Path, what, p: Path):
    st = _stat(d, what)
    if st is None:
        raise InputError(f"the folder of {what} exists", detail=f"no folder {str(d)!r} for {str(p)!r}")
    if not _st.S_ISDIR(st.st_mode):
        raise InputError(f"{what} lies in a folder", detail=f"{str(d)!r} is not a folder")
    if not os.access(d, os.W_OK | os.X_OK):
        raise InputError(f"the folder of {what} is writable", detail=f"cannot write in {str(d)!r}")


def check_file(path, what="the output file") -> Path:
    """``path`` as a :class:`~pathlib.Path` if a file can be written there: a non-empty path,
    not a folder, an existing file that is writable or a new one in an existing writable folder
    (InputError otherwise).  Nothing is created."""
    p = _path(path, what)
    if os.fspath(path).endswith(("/", os.sep)):
        raise InputError(f"{what} is a file, not a folder", detail=f"{os.fspath(path)!r} names a folder")
    st = _stat(p, what)
    if st is not None:
        if _st.S_ISDIR(st.st_mode):
            raise InputError(f"{what} is a file, not a folder", detail=f"{str(p)!r} is a folder")
        if not os.access(p, os.W_OK):
            raise InputError(f"{what} is writable", detail=f"cannot write {str(p)!r}")
        return p
    if p.name in ("", ".", ".."):
        raise InputError(f"{what} is a file, not a folder", detail=f"{str(p)!r} names a folder")
    _writable_dir(p.parent, what, p)
    return p


def check_dir(path, what="the output folder", exist=False, write=True) -> Path:
    """``path`` as a :class:`~pathlib.Path` if files can be written into it: an existing
    writable folder, or (unless ``exist``) a folder that can be created, whose nearest existing
    parent is a writable folder (InputError otherwise).  With ``write=False`` (and ``exist``):
    an existing folder that can be read.  Nothing is created."""
    p = _path(path, what)
    st = _stat(p, what)
    if st is not None:
        if not _st.S_ISDIR(st.st_mode):
            raise InputError(f"{what} is a folder", detail=f"{str(p)!r} exists and is not a folder")
        if not os.access(p, (os.W_OK if write else os.R_OK) | os.X_OK):
            raise InputError(f"{what} is {'writable' if write else 'readable'}",
                             detail=f"cannot {'write in' if write else 'read'} {str(p)!r}")
        return p
    if exist:
        raise InputError(f"{what} exists", detail=f"no folder {str(p)!r}")
    parent = p.absolute().parent
    while _stat(parent, what) is None and parent != parent.parent:
        parent = parent.parent
    _writable_dir(parent, what, p)
    # the folders to create: the system only reports a name too long once it exists
    try:
        name_max = os.pathconf(parent, "PC_NAME_MAX")
        path_max = os.pathconf(parent, "PC_PATH_MAX")
    except (OSError, ValueError, AttributeError):  # pragma: no cover - not POSIX
        name_max, path_max = 255, 4096
    for part in p.absolute().relative_to(parent).parts:
        if len(os.fsencode(part)) > name_max:
            raise InputError(f"{what} has names of at most {name_max} bytes",
                             detail=f"{part[:40]!r}... has {len(os.fsencode(part))}")
    if len(os.fsencode(str(p.absolute()))) >= path_max:
        raise InputError(f"{what} is a path of fewer than {path_max} bytes",
                         detail=f"{str(p)[:40]!r}... has {len(os.fsencode(str(p.absolute())))}")
    return p


def write_files(files: dict, outdir) -> list:
    """Write ``{name: bytes}`` into ``outdir``, all or none; returns the names written.

    Every file is first written whole to a temporary file in ``outdir`` (same file system), then
    the temporaries are renamed over the targets.  If anything fails, the temporaries are
    removed and the targets already renamed are put back from a hard link to their old content
    (or removed, if they were new): the folder holds the old files or the new ones, never a
    mix.  A new file gets the mode of the file it replaces (else 0666 less the umask)."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    umask = os.umask(0)
    os.umask(umask)
    temps, backups, done = {}, {}, []
    try:
        for name, data in files.items():
            target = outdir / name
            fd, tmp = tempfile.mkstemp(dir=outdir, prefix=f".{name}.", suffix=".new")
            temps[name] = tmp
            with os.fdopen(fd, "wb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
            try:
                mode = os.stat(target).st_mode & 0o7777
            except FileNotFoundError:
                mode = 0o666 & ~umask
            os.chmod(tmp, mode)
        for name in files:
            target = outdir / name
            if target.exists():
                bak = str(outdir / f".{name}.{secrets.token_hex(8)}.old")
                try:
                    os.link(target, bak)  # never replaces an existing file
                except OSError:  # no hard links here: a copy
                    shutil.copy2(target, bak)
                backups[name] = bak
        for name in files:
            os.replace(temps[name], outdir / name)
            del temps[name]
            done.append(name)
    except BaseException:
        for name in reversed(done):
            with contextlib.suppress(OSError):
                if name in backups:
                    os.replace(backups.pop(name), outdir / name)
                else:
                    os.unlink(outdir / name)
        raise
    finally:
        for tmp in list(temps.values()) + list(backups.values()):
            with contextlib.suppress(OSError):
                os.unlink(tmp)
    return done
