"""Former location of :mod:`brushsym.symbolic.symbols` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.symbolic import symbols as _module

_warnings.warn("brushsym.symbols is deprecated; use brushsym.symbolic.symbols", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
