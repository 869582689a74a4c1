"""The C drivers of the fixed-order quadratures (:mod:`brushsym.codegen.quadrature`): the
conditions are checked by evaluating the density at the first node on chunks of
:data:`C_CHUNK` points, then each point sums the density over the nodes."""

from __future__ import annotations

from ...messages import message
from ...messages import output_text as _output_text
from ...printing import float_literal
from ...quadrature import _pairs, _params, active, driver_outputs
from .printer import _params_lines, _wrap, c_string

C_CHUNK = 64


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
