"""Former location of :mod:`brushsym.symbolic.model` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.symbolic import model as _module

_warnings.warn("brushsym.model is deprecated; use brushsym.symbolic.model", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
