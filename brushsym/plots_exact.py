"""Former location of :mod:`brushsym.sphinx.plots.sect3_exact` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.sphinx.plots import sect3_exact as _module

_warnings.warn("brushsym.plots_exact is deprecated; use brushsym.sphinx.plots.sect3_exact", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
