"""Former location of :mod:`brushsym.verification.golden` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.verification import golden as _module

_warnings.warn("brushsym.golden is deprecated; use brushsym.verification.golden", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
