"""Former location of :mod:`brushsym.sphinx.figures` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.sphinx import figures as _module

_warnings.warn("brushsym.figures is deprecated; use brushsym.sphinx.figures", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
