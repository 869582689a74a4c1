"""The NumPy drivers of the fixed-order quadratures (:mod:`brushsym.codegen.quadrature`): one
node table per rule and one generic driver (``runtime/quadrature.py``), which validates every
point by evaluating the density at the first node, then sums the density over the nodes in
chunks of points; each driver prepares its arguments, calls it and checks its outputs."""

from __future__ import annotations

from ...messages import output_text
from ...printing import float_literal
from ...quadrature import _params, _result_class, active, driver_outputs, rule_name, rules
from ...sources import read
from .printer import call_lines


def _rule_lines(orders, nodes):
    return ([f"#: nodes t_i, s_j and weights w_i v_j of the {orders[0]} x {orders[1]} Gauss-Legendre "
             f"rule on [-1, 1]^2", f"_{rule_name(orders)} = numpy.array(["]
            + [f"    ({float_literal(a)}, {float_literal(b_)}, {float_literal(w)})," for a, b_, w in nodes]
            + ["])"])


def _common(kernels):
    """The generic driver and the node table of each rule."""
    parts = ["# " + "-" * 75 + "\n# Gauss-Legendre quadratures of density kernels\n# " + "-" * 75,
             read(__package__, "runtime/quadrature.py").rstrip("\n")]
    parts += ["\n".join(_rule_lines(orders, nodes)) for orders, nodes in rules(kernels)]
    return "\n\n\n".join(parts)


def _driver(q, dk):
    params = [a.name for a in _params(dk)]
    outs = [o.name for o in dk.outputs]
    L = ["# " + "-" * 75, f"# {q.name}: Gauss-Legendre quadrature of {q.density}", "# " + "-" * 75,
         "", "",
         f"{_result_class(q.name)} = collections.namedtuple({_result_class(q.name)!r}, "
         f"{tuple(outs)!r})",
         f"_{q.name}_args = {tuple(params)!r}",
         f"_{q.name}_outputs = {tuple(output_text(o) for o in driver_outputs(q, dk))!r}",
         "", ""]
    L += call_lines("", f"def {q.name}(", params, tail="):")
    doc = [f'    """{q.doc}', "",
           f"    Generated from claim ``{q.claim_id}`` by ``brushsym codegen``: the {q.rule_text}-point",
           f"    Gauss-Legendre rule applied to :func:`{q.density}` (the "
           f"integrand on [-1, 1]^2).", "",
           "    Parameters", "    ----------"]
    for a in _params(dk):
        doc += [f"    {a.name} : array_like", f"        {a.doc} [{a.unit}]"]
    doc += ["", "    Returns", "    -------", f"    {_result_class(q.name)}",
            "        Named tuple of float64 arrays of the broadcast shape of the arguments:", ""]
    doc += [f"        * ``{o.name}``: {o.doc} [{o.unit}]" for o in driver_outputs(q, dk)]
    doc += ["", "    Raises", "    ------", "    InputError",
            f"        The conditions of :func:`{q.density}` (checked on every point, the index",
            "        being that of the point), and finite outputs.", '    """']
    L += doc
    L += call_lines("    ", "_shape, _a = _prepare(", [f"_{q.name}_args", "(" + ", ".join(params) + ",)"])
    L += call_lines("    ", "_res = _gauss_legendre_sum(",
                    [q.density, repr(q.density), f"_{rule_name(q.orders)}", "_shape", "_a",
                     str(len(outs))])
    L += call_lines("    ", f"return {_result_class(q.name)}(*_finish(",
                    ["_shape", f"_{q.name}_outputs", "_res", f"_{q.name}_args", "_a"],
                    tail="))")
    meta = [f"KERNELS[{q.name!r}] = {{",
            f"    'args': {tuple(params)!r},", f"    'outputs': {tuple(outs)!r},",
            "    'callbacks': (),", f"    'claim': {q.claim_id!r},", f"    'module': {dk.module!r},",
            f"    'quadrature_of': {q.density!r},", "}",
            f"__all__ += [{q.name!r}, {_result_class(q.name)!r}]"]
    return "\n".join(L) + "\n\n\n" + "\n".join(meta)


def render_numpy(kernels) -> str:
    """The NumPy drivers (appended to the generated module), '' if none."""
    drivers = active(kernels)
    if not drivers:
        return ""
    out = [_common(kernels)] + [_driver(q, dk) for q, dk in drivers]
    return "\n\n\n" + "\n\n\n".join(out) + "\n"
