"""High-precision references computed once and kept as golden data.

Some numeric checks compare a computation with a reference that is itself an
expensive high-precision computation (for instance an integral on a fine graded
subdivision at 30 digits).  Such a reference can be computed once and kept in the
repository as *golden data*, the way the generated code of ``numeric/`` is kept:

* a data file in a format that cannot execute: JSON, every number a decimal
  string (read with :func:`mpmath.mpf` at the working precision, never
  evaluated), every point given by the exact decimal representation of its
  binary coordinates;
* a regenerate command, ``python -m brushsym.verification.golden`` (``--check`` recomputes
  every set and exits non-zero when the committed data is not reproduced);
* a test of the suite that recomputes the data and compares
  (:func:`check`).

A set is registered by the module that uses it (:func:`register`) with the
function that computes it; the claim that reads it says so in its check's name.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import mpmath

__all__ = ["GoldenSet", "register", "load", "compute", "regenerate", "check", "SETS", "main"]


@dataclass(frozen=True)
class GoldenSet:
    """A golden data set: its file and the function computing its content.

    ``compute()`` returns a JSON-serialisable dict whose numbers are strings;
    ``compare(committed, fresh)`` returns ``(ok, detail)``."""

    name: str
    path: Path
    compute: Callable[[], dict]
    compare: Callable[[dict, dict], tuple]
    about: str


#: name -> GoldenSet
SETS: dict = {}


def register(name, *, path, compute, compare, about):
    """Register the golden set ``name`` kept in ``path`` (a re-registration with the same
    file replaces the set: a module reloaded by a test)."""
    prev = SETS.get(name)
    if prev is not None and Path(prev.path).resolve() != Path(path).resolve():
        raise ValueError(f"golden set {name!r} registered with two files")
    SETS[name] = GoldenSet(name, Path(path), compute, compare, about)
    return SETS[name]


def _get(name):
    if name not in SETS:
        from .claims import REGISTRY

        REGISTRY.load()
    if name not in SETS:
        raise KeyError(f"no golden set {name!r} (known: {', '.join(sorted(SETS)) or 'none'})")
    return SETS[name]


def load(name) -> dict:
    """The committed content of the golden set ``name`` (plain JSON: strings, lists, dicts)."""
    gs = _get(name)
    with open(gs.path, encoding="utf-8") as f:
        data = json.load(f)
    if not isinstance(data, dict) or data.get("name") != name:
        raise ValueError(f"{gs.path} is not the golden set {name!r}")
    return data


def compute(name) -> dict:
    """The content of the golden set ``name`` computed afresh."""
    gs = _get(name)
    data = gs.compute()
    return {"name": name, "about": gs.about, **data}


def _write(path: Path, data: dict):
    """Write atomically (a temporary file in the same folder, then renamed)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            json.dump(data, f, indent=1, sort_keys=False)
            f.write("\n")
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def regenerate(name) -> Path:
    """Recompute the golden set ``name`` and write its file."""
    data = compute(name)
    gs = _get(name)
    _write(gs.path, data)
    return gs.path


def check(name, fresh=None) -> tuple:
    """``(ok, detail)``: whether the committed data of ``name`` is reproduced by a fresh
    computation (``fresh``, computed here when not given)."""
    gs = _get(name)
    committed = load(name)
    fresh = compute(name) if fresh is None else fresh
    return gs.compare(committed, fresh)


def rel_difference(a, b) -> mpmath.mpf:
    """Normwise relative difference max|a_i - b_i| / max|b_i| of two lists of decimal strings,
    read at the working precision."""
    a = [mpmath.mpf(v) for v in a]
    b = [mpmath.mpf(v) for v in b]
    if len(a) != len(b):
        return mpmath.inf
    return max(abs(x - y) for x, y in zip(a, b)) / max(max(abs(y) for y in b), mpmath.mpf(10) ** -300)


def main(argv=None) -> int:
    """``python -m brushsym.verification.golden [--check] [NAME ...]``: regenerate (or check) the golden sets."""
    args = list(sys.argv[1:] if argv is None else argv)
    do_check = "--check" in args
    names = [a for a in args if a != "--check"]
    for a in names:
        if a.startswith("-"):
            print(f"unknown option {a!r} (usage: python -m brushsym.verification.golden [--check] [NAME ...])",
                  file=sys.stderr)
            return 2
    from brushsym.verification import golden as mod
    from brushsym.verification.claims import REGISTRY

    REGISTRY.load()
    SETS = mod.SETS
    names = names or sorted(SETS)
    unknown = [n for n in names if n not in SETS]
    if unknown:
        print(f"no golden set {', '.join(map(repr, unknown))} (known: {', '.join(sorted(SETS))})",
              file=sys.stderr)
        return 2
    status = 0
    for n in names:
        if do_check:
            ok, detail = mod.check(n)
            print(f"{n}: {'reproduced' if ok else 'NOT REPRODUCED'}: {detail}")
            status |= 0 if ok else 1
        else:
            print(f"{n}: wrote {mod.regenerate(n)}")
    return status


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
