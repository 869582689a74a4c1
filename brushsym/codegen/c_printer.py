"""Old import path of the C99 backend, :mod:`brushsym.codegen.backends.c.printer`."""

from .backends.c.printer import *  # noqa: F401,F403
from .backends.c.printer import (C_SUPPORT, PI_LITERAL, STATUS, TABLE1_DECL,  # noqa: F401
                                 TABLE1_SOURCE, BrushsymCPrinter, CKernelPrinter, SinCos,
                                 _comment, _params_lines, _wrap, c_string, message,
                                 render_library)
