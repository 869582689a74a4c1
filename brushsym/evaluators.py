"""Numeric evaluators of the verified closed forms (generated code).

The functions here are those of the generated module
:mod:`brushsym.numeric.brushsym_numeric`, re-exported unchanged.  They are
written by ``brushsym codegen`` from the kernel specs declared next to the
claims (:mod:`brushsym.codegen`), so each one evaluates exactly the SymPy
expression its claim verifies; the docstring of each names the claim.

Every function takes its arguments positionally, in the order of the paper's
symbols (arrays or scalars, broadcast together, converted to float64),
followed by its callbacks (e.g. the initial condition
``ic(x, y) -> (ux0, uy0)`` of the transient solutions), and returns a named
tuple of arrays.  Inputs are validated: non-finite values, or a violated
condition of the model (patch semi-axes positive, point inside the patch,
``s >= 0``, initial condition vanishing on the leading edge, ...), raise
:class:`brushsym.errors.InputError` naming the condition, its equation and the
first offending point; a non-finite callback value or output raises too, so
no NaN is ever returned silently.

Example::

    from brushsym.evaluators import classic_u_rectangle
    ux, uy = classic_u_rectangle(x, y, s, sigma_x, sigma_y, phi, a, b,
                                 lambda x, y: (0 * x, 0 * y))

The same kernels exist in C99 (``brushsym_numeric.h`` / ``.c`` in the
``brushsym.numeric`` package, see :func:`c_source_dir`);
:mod:`brushsym.codegen.cbuild` compiles and calls them with ctypes.
"""

from pathlib import Path

from brushsym.numeric import brushsym_numeric as _generated
from brushsym.numeric.brushsym_numeric import *  # noqa: F401,F403  (the generated functions)

#: Signature (argument, output, callback names) and claim of every kernel.
KERNELS = _generated.KERNELS


def c_source_dir() -> Path:
    """Folder holding the generated ``brushsym_numeric.h`` and ``brushsym_numeric.c``
    (:func:`brushsym.codegen.cbuild.source_dir`)."""
    from brushsym.codegen.cbuild import source_dir

    return source_dir()


__all__ = list(_generated.__all__) + ["c_source_dir"]
