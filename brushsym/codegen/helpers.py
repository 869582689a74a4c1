"""Old import path of the support functions of the generated code: the helper table is
:mod:`brushsym.codegen.runtime`, the sources are files of each backend
(:mod:`brushsym.codegen.backends.numpy.support`, :mod:`brushsym.codegen.backends.c.support`).
The names below are kept for existing users."""

from __future__ import annotations

from .backends.c import support as _c
from .backends.numpy import support as _np
from .runtime import (_ATAN_BOUND, _ATAN_TAIL, FUNCTION_HELPERS, HELPERS, Helper,  # noqa: F401
                      _horner, _lit, needs_complex_h, used_helpers)

NUMPY_NAMES = _np.NAMES
C_NAMES = _c.NAMES

SINC_PY, SINC_C = _np.helper_source("sinc"), _c.helper_source("sinc")
SIN_OVER_PY, SIN_OVER_C = _np.helper_source("sin_over"), _c.helper_source("sin_over")
ATAN2C_PY, ATAN2C_C = _np.helper_source("atan2c"), _c.helper_source("atan2c")
EDIV_SERIES_PY, EDIV_SERIES_C = _np.helper_source("ediv_series"), _c.helper_source("ediv_series")
EDIV_NEAR_PY, EDIV_NEAR_C = _np.helper_source("ediv_near"), _c.helper_source("ediv_near")
EDIV_PY, EDIV_C = _np.helper_source("ediv"), _c.helper_source("ediv")
DD_PY, DD_C = _np.helper_source("double_double"), _c.helper_source("double_double")
ELLIPSE_PY, ELLIPSE_C = _np.helper_source("ellipse_depth"), _c.helper_source("ellipse_depth")
SINCOS_C = _c.helper_source("sincos")
MINMAX_C = _c.helper_source("minmax")
SIGN_C = _c.helper_source("sign")


def _sincos_c():
    """The C ``sincos`` helper, computed afresh from :mod:`brushsym.symbolic.special`."""
    return _c.sincos()


def numpy_source(names) -> str:
    return _np.source(names)


def c_source(names) -> str:
    return _c.source(names)
