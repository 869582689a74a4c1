"""Former location of :mod:`brushsym.sphinx.plots.appB_lemmas` (deprecated: import that instead).

This name is the same module object, so old imports keep working."""

import sys as _sys
import warnings as _warnings

from brushsym.sphinx.plots import appB_lemmas as _module

_warnings.warn("brushsym.plots_lemmas is deprecated; use brushsym.sphinx.plots.appB_lemmas", DeprecationWarning, stacklevel=2)
_sys.modules[__name__] = _module
