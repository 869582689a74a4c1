"""Former location of :mod:`brushsym.sphinx.ext` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.sphinx import ext as _module

_warnings.warn("brushsym.sphinxext is deprecated; use brushsym.sphinx.ext", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
