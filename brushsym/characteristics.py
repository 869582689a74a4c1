"""Former location of :mod:`brushsym.symbolic.characteristics` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.symbolic import characteristics as _module

_warnings.warn("brushsym.characteristics is deprecated; use brushsym.symbolic.characteristics", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
