"""Former location of :mod:`brushsym.verification.display` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.verification import display as _module

_warnings.warn("brushsym.display is deprecated; use brushsym.verification.display", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
