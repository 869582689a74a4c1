"""Fixed-order Gauss-Legendre quadrature drivers of generated density kernels.

Some results are integrals with no closed form (the forces of the exact
theory).  Their derivation writes the integrand as a kernel on the square
``[-1, 1]^2`` (a *density* kernel: its first two arguments are the node
coordinates, the rest the parameters; every weight and change of variables is
part of its verified expression).  A :class:`QuadratureSpec`, declared next to
the claim with :func:`quadrature`, names that kernel and an order ``m``; this
module prints, into the same generated files, a driver

    ``name(params...) = sum_{i,j} w_i v_j density(t_i, s_j, params...)``

with the ``m`` Gauss-Legendre nodes ``t_i`` and weights ``w_i`` (and ``p``
nodes ``s_j``, weights ``v_j`` in the second variable, ``p = m`` unless given)
computed by mpmath at 40 digits and printed as double literals.

NumPy: the driver validates every point by evaluating the density at the
first node (its conditions and error messages are the density kernel's, with
the index of the point), then sums over the nodes in chunks of points.
C: ``int brushsym_<name>(size_t n, const double *param..., double *out...,
brushsym_error *err)``; the conditions are checked by evaluating the density at
the first node on chunks of :data:`C_CHUNK` points (so when different points
violate different conditions, the one reported is the first violated in the
first chunk holding a violation), then each point sums the density over the
``m * p`` nodes.
"""

from __future__ import annotations

import dataclasses

import mpmath

from .c_printer import _params_lines, _wrap, c_string, message
from .numpy_printer import _output_text, call_lines
from .printing import float_literal

C_CHUNK = 64


@dataclasses.dataclass
class QuadratureSpec:
    name: str
    density: str  # the density kernel
    order: int  # nodes in the first variable
    doc: str
    claim_id: str
    order_second: int | None = None  # nodes in the second variable (default: order)
    #: output name -> what the driver returns (the density's outputs are integrands)
    output_docs: dict | None = None

    @property
    def orders(self):
        return self.order, self.order if self.order_second is None else self.order_second

    @property
    def rule_text(self):
        m, n = self.orders
        return f"{m} x {n}"


#: name -> QuadratureSpec, filled by :func:`quadrature`
QUADRATURES: dict = {}


def quadrature(name, *, density, order, claim, doc, outputs=None):
    """Register a driver ``name`` summing kernel ``density`` on the ``order x order`` rule, or
    with ``order = (m, n)`` on the rule of m nodes in the first variable and n in the second;
    ``outputs`` maps each output of the density to the description of the driver's (the
    integrated quantity), which its docs and error messages use."""
    if name in QUADRATURES:
        raise ValueError(f"quadrature {name!r} registered twice")
    m, n = (order, None) if isinstance(order, int) else order
    QUADRATURES[name] = QuadratureSpec(name, density, m, doc, claim, n, dict(outputs) if outputs else None)
    return QUADRATURES[name]


def driver_outputs(q, dk):
    """The outputs of driver ``q`` of density kernel ``dk``: the density's, described as
    ``q.output_docs`` says (an integral, not the integrand)."""
    docs = q.output_docs or {}
    unknown = set(docs) - {o.name for o in dk.outputs}
    if unknown:
        raise ValueError(f"quadrature {q.name}: no output {sorted(unknown)} in {dk.name}")
    return [dataclasses.replace(o, doc=docs.get(o.name, o.doc)) for o in dk.outputs]


def gauss_legendre(order, dps=40):
    """Nodes and weights of the ``order``-point Gauss-Legendre rule on [-1, 1] (mpmath)."""
    with mpmath.workdps(dps):
        xs, ws = [], []
        for i in range(1, order + 1):
            z = mpmath.cos(mpmath.pi * (i - mpmath.mpf(1) / 4) / (order + mpmath.mpf(1) / 2))
            for _ in range(100):
                p0, p1 = mpmath.mpf(1), z
                for n in range(2, order + 1):
                    p0, p1 = p1, ((2 * n - 1) * z * p1 - (n - 1) * p0) / n
                dp = order * (z * p1 - p0) / (z * z - 1)
                dz = p1 / dp
                z -= dz
                if abs(dz) < mpmath.mpf(10) ** (-dps + 2):
                    break
            p0, p1 = mpmath.mpf(1), z
            for n in range(2, order + 1):
                p0, p1 = p1, ((2 * n - 1) * z * p1 - (n - 1) * p0) / n
            dp = order * (z * p1 - p0) / (z * z - 1)
            xs.append(z)
            ws.append(2 / ((1 - z * z) * dp * dp))
        return xs[::-1], ws[::-1]


def _pairs(q):
    m, n = q.orders
    xs, ws = gauss_legendre(m)
    ys, vs = (xs, ws) if n == m else gauss_legendre(n)
    nodes = [(xs[i], ys[j], ws[i] * vs[j]) for i in range(m) for j in range(n)]
    return xs, ws, nodes


def _result_class(name):
    return "".join(p.capitalize() for p in name.split("_")) + "Result"


def active(kernels):
    """The registered drivers whose density kernel is among ``kernels`` (name order)."""
    names = {k.name: k for k in kernels}
    return [(q, names[q.density]) for _, q in sorted(QUADRATURES.items()) if q.density in names]


def _params(dk):
    return dk.args[2:]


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


def _c_signature(q, dk):
    params = ["size_t n"] + [f"const double *{a.name}" for a in _params(dk)]
    params += [f"double *{o.name}" for o in dk.outputs] + ["brushsym_error *err"]
    return _params_lines(f"int brushsym_{q.name}(", params, ")")


def render_c(kernels):
    """(header text, source text) of the C drivers, ('', '') if none."""
    H, C = [], []
    for q, dk in active(kernels):
        xs, ws, nodes = _pairs(q)
        m = len(nodes)
        ps = [a.name for a in _params(dk)]
        os_ = [o.name for o in dk.outputs]
        H += ["/**"] + _wrap(f"@brief {q.doc}", " * ") + [" *"]
        H += _wrap(f"Generated from claim {q.claim_id}: the {q.rule_text}-point Gauss-Legendre "
                   f"rule applied to brushsym_{q.density} (the integrand on [-1, 1]^2); same as the "
                   f"NumPy function brushsym_numeric.{q.name}.", " * ")
        H += [" *", " * @param n        number of points (length of every array)"]
        for a in _params(dk):
            H += _wrap(f"@param {a.name:<8} [n] {a.doc} [{a.unit}]", " * ", hang=16)
        for o in driver_outputs(q, dk):
            H += _wrap(f"@param {o.name:<8} [n] output: {o.doc} [{o.unit}]", " * ", hang=16)
        H += [" * @param err      on failure: code, index of the offending point and message (may be NULL)",
              " * @return BRUSHSYM_OK (0), or a nonzero code (see brushsym_strerror), with the codes",
              f" *         and messages of brushsym_{q.density} (conditions checked by evaluating it at",
              f" *         the first node, on chunks of {C_CHUNK} points); on failure the outputs are",
              " *         unspecified.", " */"]
        sig = _c_signature(q, dk)
        H += sig[:-1] + [sig[-1] + ";", ""]
        C += ["", "/* " + "-" * 72 + " */", f"/* {q.name}: Gauss-Legendre quadrature of {q.density} */",
              "/* " + "-" * 72 + " */", ""]
        C.append(f"static const double brushsym_{q.name}_nodes_[{m}][3] = {{")
        C += [f"    {{{float_literal(a)}, {float_literal(b_)}, {float_literal(w)}}}," for a, b_, w in nodes]
        C[-1] = C[-1].rstrip(",")
        C += ["};", ""]
        C += sig + ["{"]
        C.append("    size_t i, j, i0, len;")
        C.append("    int rc;")
        C.append(f"    double t_[{max(m, C_CHUNK)}], u_[{max(m, C_CHUNK)}];")
        C.append(f"    double p_[{len(ps)}][{m}];")
        C.append(f"    double o_[{len(os_)}][{max(m, C_CHUNK)}];")
        C.append("    if (err) {")
        C.append("        err->code = BRUSHSYM_OK;")
        C.append("        err->index = 0;")
        C.append('        err->message = "";')
        C.append("    }")
        C += _params_lines("    if (n > 0 && (", [f"!{p}" for p in ps + os_], "))", sep=" ||")
        C.append("        return brushsym_fail_(err, BRUSHSYM_E_NULL, 0, \"null pointer passed for an array\");")
        C.append("    /* the conditions: the density at the first node, chunk by chunk */")
        C.append(f"    for (j = 0; j < {C_CHUNK}; ++j) {{")
        C.append(f"        t_[j] = brushsym_{q.name}_nodes_[0][0];")
        C.append(f"        u_[j] = brushsym_{q.name}_nodes_[0][1];")
        C.append("    }")
        C.append(f"    for (i0 = 0; i0 < n; i0 += {C_CHUNK}) {{")
        C.append(f"        len = n - i0 < {C_CHUNK} ? n - i0 : {C_CHUNK};")
        C += _params_lines(f"rc = brushsym_{q.density}(", ["len", "t_", "u_"] + [f"{p} + i0" for p in ps]
                           + [f"o_[{i}]" for i in range(len(os_))] + ["err"], ");", "        ")
        C.append("        if (rc) {")
        C.append("            if (err)")
        C.append("                err->index += i0;")
        C.append("            return rc;")
        C.append("        }")
        C.append("    }")
        C.append("    /* the sums over the nodes, point by point */")
        C.append(f"    for (j = 0; j < {m}; ++j) {{")
        C.append(f"        t_[j] = brushsym_{q.name}_nodes_[j][0];")
        C.append(f"        u_[j] = brushsym_{q.name}_nodes_[j][1];")
        C.append("    }")
        C.append("    for (i = 0; i < n; ++i) {")
        C.append(f"        for (j = 0; j < {m}; ++j) {{")
        for ip, p in enumerate(ps):
            C.append(f"            p_[{ip}][j] = {p}[i];")
        C.append("        }")
        C += _params_lines(f"rc = brushsym_{q.density}(", [str(m), "t_", "u_"] + [f"p_[{i}]" for i in range(len(ps))]
                           + [f"o_[{i}]" for i in range(len(os_))] + ["err"], ");", "        ")
        C.append("        if (rc) {")
        C.append("            if (err)")
        C.append("                err->index = i;")
        C.append("            return rc;")
        C.append("        }")
        for io, o in enumerate(os_):
            C.append(f"        {o}[i] = 0.0;")
        C.append(f"        for (j = 0; j < {m}; ++j) {{")
        for io, o in enumerate(os_):
            C.append(f"            {o}[i] += brushsym_{q.name}_nodes_[j][2] * o_[{io}][j];")
        C.append("        }")
        for io, o in enumerate(os_):
            C.append(f"        if (!isfinite({o}[i]))")
            C.append(f"            return brushsym_fail_(err, BRUSHSYM_E_NONFINITE_OUTPUT, i,")
            C.append(f"                                  {c_string(message(_output_text(driver_outputs(q, dk)[io])))});")
        C.append("    }")
        C.append("    return BRUSHSYM_OK;")
        C.append("}")
    return ("\n".join(H) + "\n") if H else "", ("\n".join(C) + "\n") if C else ""


FOOTER = "#ifdef __cplusplus\n}\n#endif\n"


def extend(files, kernels, py_name, h_name, c_name):
    """Append the drivers of the quadratures whose density is among ``kernels`` to the
    generated files (NumPy module; C header before its closing lines; C source)."""
    py = render_numpy(kernels)
    if not py:
        return files
    files[py_name] += py
    h, c = render_c(kernels)
    head = files[h_name]
    at = head.rindex(FOOTER)
    files[h_name] = head[:at] + h + head[at:]
    files[c_name] += c
    return files
