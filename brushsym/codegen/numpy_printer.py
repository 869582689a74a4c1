"""Old import path of the NumPy backend, :mod:`brushsym.codegen.backends.numpy.printer`."""

from .backends.numpy.printer import *  # noqa: F401,F403
from .backends.numpy.printer import (RUNTIME, BrushsymNumPyPrinter,  # noqa: F401
                                     NumPyKernelPrinter, _docstring, _literal, _metadata,
                                     _output_text, _result_class, _tuple, call_lines, pyexpr,
                                     render_module)
from .messages import callback_text as _callback_text  # noqa: F401
