"""High-precision reference values of a kernel, straight from its SymPy expressions.

:func:`reference_values` evaluates the outputs of a
:class:`~brushsym.codegen.spec.KernelSpec` at given points with mpmath
(``evalf`` at ``dps`` digits): each double input is turned into the exact
rational it represents, the values of the spec are substituted, the callback
functions are replaced by SymPy expressions, and ``Piecewise`` is decided exactly.  The generated evaluators
are tested against these values.
"""

from __future__ import annotations

import numpy as np
import sympy as sp


def reference_values(spec, values, callbacks=None, dps=50):
    """Outputs of ``spec`` at the points ``values`` (arg name -> array), as an
    array of shape ``(len(spec.outputs), npoints)`` of floats rounded from
    ``dps``-digit values.

    ``callbacks``: callback name -> function returning, for SymPy arguments,
    the tuple of SymPy expressions of its functions (e.g.
    ``lambda X, Y: (c*(a - X)*(1 + Y), 0)``)."""
    callbacks = callbacks or {}
    arrays = np.broadcast_arrays(*(np.asarray(values[a.name], dtype=np.float64)
                                   for a in spec.args))
    n = arrays[0].size
    flat = [a.ravel() for a in arrays]
    exprs = []
    for o in spec.outputs:
        e = sp.sympify(o.expr)
        for v in reversed(getattr(spec, "values", [])):  # the values' expressions (later ones may
            e = e.xreplace({v.symbol: v.expr})            # use earlier ones)
        for cb in spec.callbacks:
            fn = callbacks[cb.name]
            for j, f in enumerate(cb.functions):
                e = e.replace(f, sp.Lambda(_params(len(cb.params)),
                                           sp.sympify(fn(*_params(len(cb.params)))[j])))
        exprs.append(e)
    out = np.empty((len(exprs), n))
    for i in range(n):
        subs = {a.symbol: sp.Rational(float(v[i])) for a, v in zip(spec.args, flat)}
        for j, e in enumerate(exprs):
            val = e.xreplace(subs)
            out[j, i] = float(sp.N(val, dps))
    return out


def _params(n):
    return sp.symbols(f"_p0:{n}", real=True)
