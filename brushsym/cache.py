"""Former location of :mod:`brushsym.verification.cache` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.verification import cache as _module

_warnings.warn("brushsym.cache is deprecated; use brushsym.verification.cache", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
