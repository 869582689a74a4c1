"""Former location of :mod:`brushsym.solvers.friction` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.solvers import friction as _module

_warnings.warn("brushsym.friction is deprecated; use brushsym.solvers.friction", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
