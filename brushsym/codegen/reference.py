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



_MP_FUNCTIONS: dict = {}


def _lenient(fn):
    """``fn``, giving NaN where it refuses its arguments (a complex value): the common
    subexpressions are computed before the ``Piecewise`` that selects the branch, so those of a
    branch that does not apply are computed too; a NaN that reaches an output fails the test."""
    import mpmath

    def g(*args):
        try:
            return fn(*args)
        except ValueError:
            return mpmath.nan

    return g


#: the mpmath callbacks of the point being evaluated (callback function name -> function)
_CURRENT: dict = {}


def _mp_function(spec):
    """The outputs of ``spec`` as one mpmath function of its args (the values substituted, each
    callback function calling the one of :data:`_CURRENT`), lambdified once per spec object in
    a process (tens of seconds for the largest kernels)."""
    from brushsym.symbolic import special as SF

    hit = _MP_FUNCTIONS.get(id(spec))
    if hit is None or hit[0] is not spec:
        exprs = []
        for o in spec.outputs:
            e = sp.sympify(o.expr)
            for v in reversed(spec.values):
                e = e.xreplace({v.symbol: v.expr})
            exprs.append(e)
        names = {}
        for cb in spec.callbacks:
            for j, f in enumerate(cb.functions):
                names[f.__name__] = (lambda name: lambda *p: _CURRENT[name](*p))(f.__name__)
        f = sp.lambdify([a.symbol for a in spec.args], exprs,
                        modules=[names, SF.MPMATH_NAMESPACE, "mpmath"], cse=True)
        # the implementations lambdify takes from the functions themselves (``_imp_``) win
        # over ``modules``: replaced in the function's namespace
        f.__globals__.update({k: _lenient(g) for k, g in SF.MPMATH_NAMESPACE.items()})
        hit = _MP_FUNCTIONS[id(spec)] = (spec, f)  # the spec is kept: its id is not reused
    return hit[1]


def _flat(spec, values):
    arrays = np.broadcast_arrays(*(np.asarray(values[a.name], dtype=np.float64) for a in spec.args))
    return [a.ravel() for a in arrays]


def mp_reference_values(spec, values, callbacks=None, dps=50):
    """As :func:`reference_values`, for the large kernels (the exact theory, where ``evalf`` of
    the whole tree is too slow, or meets the complex values of a branch that does not apply):
    the expressions lambdified for mpmath (common subexpressions shared, ``Piecewise`` decided
    at ``dps`` digits, only the branch that applies evaluated), evaluated at the exact values
    of the doubles at ``dps`` digits; ``callbacks``: callback name -> function of mpmath numbers
    returning the tuple of its functions' values."""
    import mpmath

    f = _mp_function(spec)
    flat = _flat(spec, values)
    out = np.empty((len(spec.outputs), flat[0].size))
    _CURRENT.clear()
    for cb in spec.callbacks:
        fn = (callbacks or {})[cb.name]
        for j, g in enumerate(cb.functions):
            _CURRENT[g.__name__] = (lambda fn, j: lambda *p: fn(*p)[j])(fn, j)
    with mpmath.workdps(dps):
        for i in range(flat[0].size):
            out[:, i] = [float(r) for r in f(*(mpmath.mpf(float(v[i])) for v in flat))]
    return out


def driver_reference(spec, density_spec, values, dps=50):
    """Outputs of the quadrature driver ``spec`` (``spec.driver``, a
    :class:`~brushsym.codegen.spec.GaussLegendre` rule) of ``density_spec`` at the points
    ``values`` (arg name -> array), as :func:`reference_values` gives them: the density's
    SymPy expressions evaluated by mpmath at ``dps`` digits on the nodes of the rule computed
    at ``dps + 10`` digits, summed at that precision, rounded to floats."""
    import mpmath

    from .quadrature import gauss_legendre

    m, n = spec.driver.orders
    f = _mp_function(density_spec)
    flat = _flat(spec, values)
    out = np.empty((len(density_spec.outputs), flat[0].size))
    with mpmath.workdps(dps):
        xs, ws = gauss_legendre(m, dps=dps + 10)
        ys, vs = (xs, ws) if n == m else gauss_legendre(n, dps=dps + 10)
        for i in range(flat[0].size):
            params = [mpmath.mpf(float(v[i])) for v in flat]
            tot = [mpmath.mpf(0)] * len(density_spec.outputs)
            for x, w in zip(xs, ws):
                for y, v in zip(ys, vs):
                    tot = [t + w * v * r for t, r in zip(tot, f(x, y, *params))]
            out[:, i] = [float(t) for t in tot]
    return out
