"""The backends of the code generator: each a package ``backends/<name>/`` with its printer,
its runtime sources (real files under ``runtime/``, read with :mod:`importlib.resources`) and
a function ``render(kernels, header) -> {file name: text}``.

:data:`BACKENDS` maps each backend's name to its package; ``brushsym codegen``
(:func:`brushsym.codegen.generate.render_all`) prints every kernel with each of them, in this
order.  A new backend is one folder and one entry here.  A backend imports the shared lowering
and printing code of :mod:`brushsym.codegen` (``ir``, ``printing``, ``messages``, ``runtime``,
``sources``), never another backend's modules.
"""

from __future__ import annotations

from . import c, numpy
from ..sources import digest

#: backend name -> its package
BACKENDS = {
    "numpy": numpy,
    "c": c,
}


def runtime_digest() -> str:
    """A digest of every backend's runtime files (a key of the cached generated files)."""
    return "".join(digest(pkg.__name__) for pkg in BACKENDS.values())


def render(kernels, header) -> dict:
    """File name -> text of every backend's files (backends in :data:`BACKENDS` order)."""
    files = {}
    for name in BACKENDS:
        out = BACKENDS[name].render(kernels, header)
        clash = set(out) & set(files)
        if clash:
            raise ValueError(f"backend {name} writes {sorted(clash)}, written by another backend")
        files.update(out)
    return files
