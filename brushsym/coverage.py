"""Former location of :mod:`brushsym.verification.coverage` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.verification import coverage as _module

_warnings.warn("brushsym.coverage is deprecated; use brushsym.verification.coverage", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
