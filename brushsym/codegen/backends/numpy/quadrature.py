"""The NumPy drivers of the fixed-order quadratures (:mod:`brushsym.codegen.quadrature`):
each validates every point by evaluating the density at the first node, then sums the density
over the nodes in chunks of points."""

from __future__ import annotations

from ...printing import float_literal
from ...quadrature import _pairs, _params, _result_class, active, driver_outputs
from .printer import call_lines


def render_numpy(kernels) -> str:
    """The NumPy drivers (appended to the generated module), '' if none."""
    out = []
    for q, dk in active(kernels):
        xs, ws, nodes = _pairs(q)
        params = [a.name for a in _params(dk)]
        outs = [o.name for o in dk.outputs]
        tname, uname = dk.args[0].name, dk.args[1].name
        L = ["# " + "-" * 75, f"# {q.name}: Gauss-Legendre quadrature of {q.density}", "# " + "-" * 75,
             "", "",
             f"{_result_class(q.name)} = collections.namedtuple({_result_class(q.name)!r}, "
             f"{tuple(outs)!r})",
             f"_{q.name}_args = {tuple(params)!r}",
             f"_{q.name}_outputs = {tuple(f'finite output {o.name} ({o.doc}, {o.unit})' for o in driver_outputs(q, dk))!r}",
             f"#: nodes {tname}, {uname} and weights of the {q.rule_text} Gauss-Legendre rule",
             f"_{q.name}_nodes = numpy.array(["]
        L += [f"    ({float_literal(a)}, {float_literal(b_)}, {float_literal(w)})," for a, b_, w in nodes]
        L += ["])", "", ""]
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
        L += call_lines("    ", f"_shape, _a = _prepare(", [f"_{q.name}_args", "(" + ", ".join(params) + ",)"])
        L.append(f"    _n = _{q.name}_nodes")
        L.append(f"    if int(numpy.prod(_shape)) > MAX_POINTS // {len(nodes)}:  # time: {len(nodes)} "
                 f"evaluations a point")
        L.append(f"        raise InputError(f'at most {{MAX_POINTS // {len(nodes)}}} operating points in one "
                 f"call (each takes {len(nodes)} evaluations of {q.density})', None,")
        L.append("                         f'the arguments broadcast to shape {_shape}: split them into "
                 "several calls')")
        L.append(f"    {q.density}(_n[0, 0], _n[0, 1], *_a)  # validates every point")
        L.append("    _flat = [numpy.broadcast_to(v, _shape).reshape(-1, 1) for v in _a]")
        L.append("    _size = _flat[0].shape[0]")
        L.append(f"    _res = [numpy.zeros(_size) for _ in range({len(outs)})]")
        L.append(f"    _step = max(1, 65536 // {len(nodes)})")
        L.append("    for _i in range(0, _size, _step):")
        L.append(f"        _r = {q.density}(_n[:, 0], _n[:, 1], *[v[_i:_i + _step] for v in _flat])")
        L.append(f"        for _j in range({len(outs)}):")
        L.append("            _res[_j][_i:_i + _step] = _r[_j] @ _n[:, 2]")
        L.append("    _res = [v.reshape(_shape) for v in _res]")
        L += call_lines("    ", f"return {_result_class(q.name)}(*_finish(",
                        ["_shape", f"_{q.name}_outputs", "tuple(_res)", f"_{q.name}_args", "_a"],
                        tail="))")
        meta = [f"KERNELS[{q.name!r}] = {{",
                f"    'args': {tuple(params)!r},", f"    'outputs': {tuple(outs)!r},",
                "    'callbacks': (),", f"    'claim': {q.claim_id!r},", f"    'module': {dk.module!r},",
                f"    'quadrature_of': {q.density!r},", "}",
                f"__all__ += [{q.name!r}, {_result_class(q.name)!r}]"]
        out.append("\n".join(L) + "\n\n\n" + "\n".join(meta))
    return ("\n\n\n" + "\n\n\n".join(out) + "\n") if out else ""
