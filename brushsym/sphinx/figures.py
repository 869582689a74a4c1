"""Regenerate every figure of the documentation outside Sphinx.

The figures shown in the docs are the ``.. brushsym-figure:: NAME`` directives
of ``docs/*.rst`` (:mod:`brushsym.sphinx.ext`).  :func:`figure_names` collects
them by scanning the pages, resolving ``NAME`` exactly as the directive does (a
dotted name is ``module.function``, a bare name lives in the configured figure
module ``brushsym_plots_module`` of ``docs/conf.py``, default
``brushsym.sphinx.plots.sect4_1``); :func:`regenerate` calls each function with
``DIR/NAME.png`` and writes its validation text next to it (``NAME.txt``).
"""

from __future__ import annotations

import fnmatch
import importlib
import os
import re
import sys
import time
from pathlib import Path

from ..errors import InputError

__all__ = ["docs_dir", "figure_names", "regenerate", "select"]

_DIRECTIVE = re.compile(r"^\s*\.\.\s+brushsym-figure::\s*(\S+)\s*$", re.M)
_CONF_MODULE = re.compile(r"^\s*brushsym_plots_module\s*=\s*['\"]([\w.]+)['\"]", re.M)


def docs_dir():
    """The ``docs`` folder of the source tree this package belongs to."""
    return Path(__file__).resolve().parents[2] / "docs"


def figure_names(docs=None):
    """``[(name, module, function, page), ...]`` for every figure directive of ``docs/*.rst``, in page order."""
    docs = Path(docs) if docs else docs_dir()
    if not docs.is_dir():
        raise InputError("the documentation folder exists (run from a source checkout)",
                         detail=f"no folder {docs}")
    default = "brushsym.sphinx.plots.sect4_1"
    conf = docs / "conf.py"
    if conf.is_file():
        m = _CONF_MODULE.search(conf.read_text(encoding="utf-8"))
        if m:
            default = m.group(1)
    out, seen = [], set()
    for page in sorted(docs.glob("*.rst")):
        for name in _DIRECTIVE.findall(page.read_text(encoding="utf-8")):
            if name in seen:
                continue
            seen.add(name)
            modname, func = name.rsplit(".", 1) if "." in name else (default, name)
            out.append((name, modname, func, page.name))
    return out


def _matches(t, pattern):
    return fnmatch.fnmatchcase(t[0], pattern) or fnmatch.fnmatchcase(t[2], pattern)


def select(names, only=None):
    """The entries of ``names`` (:func:`figure_names`) matching a glob pattern of ``only`` (all
    when it is empty); :class:`~brushsym.errors.InputError` naming every pattern that matches
    none."""
    if not only:
        return list(names)
    if isinstance(only, str) or not all(isinstance(p, str) for p in only):
        raise InputError("figures --only takes a list of text patterns", detail=f"got {only!r}")
    unmatched = [p for p in only if not any(_matches(t, p) for t in names)]
    if unmatched:
        raise InputError("every --only pattern matches a figure",
                         detail="no figure matches " + ", ".join(repr(p) for p in unmatched)
                         + " (the names are those of the brushsym-figure directives of docs/*.rst: "
                           "module.function, or a function of the figure module)")
    return [t for t in names if any(_matches(t, p) for p in only)]


def regenerate(outdir, only=None, progress=True, docs=None, stream=None):
    """Write every figure of the docs into ``outdir``; returns the names that failed.

    ``only``: glob patterns restricting the names (a name matches by its full
    name or its function name); ``progress``: print one line per figure
    (``[i/N] name (page) ... seconds``) to ``stream`` (stdout).

    Before any figure is made, :class:`~brushsym.errors.InputError` is raised if
    ``outdir`` cannot be created or written (:func:`brushsym.outputs.check_dir`),
    if a pattern of ``only`` matches no figure (each such pattern is named, also
    when others match) or if there is no documentation folder.
    """
    from ..outputs import check_dir

    stream = stream or sys.stdout
    outdir = check_dir(outdir, "the figures folder DIR")
    names = select(figure_names(docs), only)
    os.environ.setdefault("MPLBACKEND", "Agg")
    outdir.mkdir(parents=True, exist_ok=True)
    failed = []
    total = time.perf_counter()
    for i, (name, modname, func, page) in enumerate(names, 1):
        if progress:
            print(f"[{i}/{len(names)}] {name} ({page}) ...", end=" ", file=stream, flush=True)
        t0 = time.perf_counter()
        png = outdir / f"{name}.png"
        try:
            fn = getattr(importlib.import_module(modname), func)
            text = fn(str(png))
            if not png.is_file() or png.stat().st_size == 0:
                raise RuntimeError(f"{modname}.{func} wrote no image")
            (outdir / f"{name}.txt").write_text(str(text).strip() + "\n", encoding="utf-8")
        except Exception as exc:  # report and go on with the others
            failed.append(name)
            if progress:
                print(f"FAILED ({type(exc).__name__}: {exc})", file=stream, flush=True)
            continue
        if progress:
            print(f"{time.perf_counter() - t0:.1f} s", file=stream, flush=True)
    if progress:
        print(f"{len(names) - len(failed)} of {len(names)} figures written to {outdir} "
              f"({time.perf_counter() - total:.1f} s)", file=stream, flush=True)
    return failed
