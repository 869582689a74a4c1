"""Read the backends' runtime sources (real ``.py`` / ``.c`` / ``.h`` files shipped in the
package, see ``brushsym/codegen/backends/*/runtime/``) and fill the templates among them.

A template (``*.in``) marks each computed piece (series coefficients, literals) with a
placeholder ``@NAME@``; :func:`fill` replaces them all and refuses a missing or an unknown
one, so that a template and the code filling it cannot drift apart silently::

    text = fill(read("brushsym.codegen.backends.c", "runtime/sincos.c.in"), BOUND="0.5", ...)
"""

from __future__ import annotations

import hashlib
import re
from importlib import resources

_PLACEHOLDER = re.compile(r"@([A-Z][A-Z0-9_]*)@")


def read(package: str, name: str) -> str:
    """The text of resource ``name`` (a path relative to ``package``), without its leading and
    trailing blank lines plus one final newline."""
    text = resources.files(package).joinpath(name).read_text(encoding="utf-8")
    return text.strip("\n") + "\n"


def fill(template: str, **values) -> str:
    """``template`` with every ``@NAME@`` replaced by ``values[NAME]`` (all of them used)."""
    wanted = set(_PLACEHOLDER.findall(template))
    if wanted != set(values):
        raise ValueError(f"template placeholders {sorted(wanted)} but values given for "
                         f"{sorted(values)}")
    return _PLACEHOLDER.sub(lambda m: str(values[m.group(1)]), template)


def digest(package: str) -> str:
    """A digest of every runtime file of ``package`` (its ``runtime/`` folder): part of the key
    of the cached generated files, so that an edited runtime source prints afresh."""
    h = hashlib.sha256()
    folder = resources.files(package).joinpath("runtime")
    for entry in sorted(folder.iterdir(), key=lambda e: e.name):
        if entry.is_file():
            h.update(entry.name.encode() + b"\0" + entry.read_bytes() + b"\0")
    return h.hexdigest()
