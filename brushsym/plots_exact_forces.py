"""Former location of :mod:`brushsym.sphinx.plots.appA_forces` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.sphinx.plots import appA_forces as _module

_warnings.warn("brushsym.plots_exact_forces is deprecated; use brushsym.sphinx.plots.appA_forces", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
