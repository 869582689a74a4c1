"""Former location of :mod:`brushsym.sphinx.plots.sect3_friction` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.sphinx.plots import sect3_friction as _module

_warnings.warn("brushsym.plots_friction is deprecated; use brushsym.sphinx.plots.sect3_friction", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
