"""Regenerate every figure of the documentation outside Sphinx.

The figures are those of the figure registry (:mod:`brushsym.sphinx.registry`: the functions
of ``brushsym.sphinx.plots`` decorated with ``@figure(NAME, page=...)``), the same the
``.. brushsym-figure:: NAME`` directives of ``docs/*.rst`` show (:mod:`brushsym.sphinx.ext`).
:func:`figure_names` lists them; :func:`regenerate` calls each function with
``DIR/NAME.png`` and writes its validation text next to it (``NAME.txt``).
"""

from __future__ import annotations

import fnmatch
import importlib
import os
import sys
import time
from pathlib import Path

from ..errors import InputError
from . import registry

__all__ = ["docs_dir", "figure_names", "regenerate", "select"]


def docs_dir():
    """The ``docs`` folder of the source tree this package belongs to."""
    return Path(__file__).resolve().parents[2] / "docs"


def figure_names(docs=None):
    """``[(name, module, function, page), ...]`` for every registered figure, in the order of
    registration (``page``: the file ``PAGE.rst`` of the documentation that shows it).
    :class:`~brushsym.errors.InputError` when there is no documentation folder or a figure's
    page is not in it."""
    docs = Path(docs) if docs else docs_dir()
    if not docs.is_dir():
        raise InputError("the documentation folder exists (run from a source checkout)",
                         detail=f"no folder {docs}")
    out = []
    for fig in registry.load():
        page = f"{fig.page}.rst"
        if not (docs / page).is_file():
            raise InputError("every registered figure names a page of the documentation",
                             detail=f"figure {fig.name} names the page {page}, not in {docs}")
        out.append((fig.name, fig.module, fig.function.__name__, page))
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
                         + " (the names are those of the figure registry, brushsym.sphinx.registry, "
                           "which the brushsym-figure directives of docs/*.rst show)")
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
