"""Former location of :mod:`brushsym.sphinx.plots.sect4_2` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.sphinx.plots import sect4_2 as _module

_warnings.warn("brushsym.plots_sliding is deprecated; use brushsym.sphinx.plots.sect4_2", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
