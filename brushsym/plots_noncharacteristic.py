"""Former location of :mod:`brushsym.sphinx.plots.appB_noncharacteristic` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.sphinx.plots import appB_noncharacteristic as _module

_warnings.warn("brushsym.plots_noncharacteristic is deprecated; use brushsym.sphinx.plots.appB_noncharacteristic", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
