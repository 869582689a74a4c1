"""Former location of :mod:`brushsym.symbolic.pressure` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.symbolic import pressure as _module

_warnings.warn("brushsym.pressure is deprecated; use brushsym.symbolic.pressure", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
