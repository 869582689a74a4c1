"""The registry of the documentation's figures.

A figure is a function ``f(path) -> text`` that writes a PNG to ``path`` and returns a text
describing its validation (what it was compared with, the largest difference measured in that
call).  It enters the registry with the decorator :func:`figure`::

    @figure("figure_transient_spin", page="sect4_1", claims=("classic.transient_spin",))
    def figure_transient_spin(path):
        ...

``page`` is the documentation page (``docs/<page>.rst``) that shows it with
``.. brushsym-figure:: NAME``; ``claims`` the ids of the claims whose closed forms it plots (may
be empty).  The Sphinx directive (:mod:`brushsym.sphinx.figure_directive`) and ``brushsym
figures`` (:mod:`brushsym.sphinx.figures`) both look figures up here; a build fails on a page
naming an unregistered figure and on a registered figure that no page shows.
"""

from __future__ import annotations

import dataclasses
import importlib
import pkgutil
from typing import Callable

__all__ = ["Figure", "FIGURES", "PLOTS_PACKAGE", "figure", "load", "lookup"]

#: the package whose modules hold the figures of brushsym's documentation
PLOTS_PACKAGE = "brushsym.sphinx.plots"


@dataclasses.dataclass(frozen=True)
class Figure:
    """One registered figure."""

    name: str
    function: Callable[[str], str]
    page: str
    claims: tuple = ()

    @property
    def module(self) -> str:
        return self.function.__module__

    @property
    def dotted(self) -> str:
        """``module.function``: the name the pages used before the registry (still accepted)."""
        return f"{self.module}.{self.function.__name__}"


#: name -> :class:`Figure`, in the order of registration
FIGURES: dict[str, Figure] = {}


def figure(name: str, *, page: str, claims=()):
    """Decorator registering ``fn(path) -> validation text`` as the figure ``name`` shown on the
    page ``page`` (``docs/<page>.rst``); ``claims``: the ids of the claims it plots."""
    if not isinstance(name, str) or not name or "." in name:
        raise ValueError(f"a figure name is a non-empty name without dots, got {name!r}")

    def deco(fn):
        old = FIGURES.get(name)
        if old is not None and old.dotted != f"{fn.__module__}.{fn.__name__}":
            raise ValueError(f"figure {name!r} registered twice: by {old.dotted} and by "
                             f"{fn.__module__}.{fn.__name__}")
        FIGURES[name] = Figure(name, fn, page, tuple(claims))  # a reloaded module replaces its own
        return fn

    return deco


def _modules_of(package: str) -> list[str]:
    pkg = importlib.import_module(package)
    return [f"{package}.{m.name}" for m in sorted(pkgutil.iter_modules(pkg.__path__), key=lambda m: m.name)]


def load(modules=None) -> list[Figure]:
    """Import the figure modules ``modules`` (default: every module of :data:`PLOTS_PACKAGE`,
    in sorted order) and return the figures they register, in the order of registration;
    :class:`ImportError` naming a module that cannot be imported."""
    names = list(modules) if modules else _modules_of(PLOTS_PACKAGE)
    for m in names:
        try:
            importlib.import_module(m)
        except Exception as exc:
            raise ImportError(f"cannot import the figure module {m} ({type(exc).__name__}: {exc})") from exc
    return [f for f in FIGURES.values() if f.module in names]


def lookup(name: str) -> Figure:
    """The figure registered as ``name`` (or whose ``module.function`` is ``name``, the former
    spelling of the pages); :class:`KeyError` naming it otherwise."""
    if name in FIGURES:
        return FIGURES[name]
    for f in FIGURES.values():
        if f.dotted == name:
            return f
    raise KeyError(name)
