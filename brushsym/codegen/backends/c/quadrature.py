"""The C drivers of the fixed-order quadratures (:mod:`brushsym.codegen.quadrature`): one node
table per rule and one generic driver (``runtime/quadrature.c``), which checks the conditions
by evaluating the density at the first node on chunks of :data:`C_CHUNK` points, then sums the
density over the nodes point by point; each density has an adapter taking its parameters and
outputs as arrays of pointers, each driver passes its arrays to the generic one."""

from __future__ import annotations

from ...messages import message
from ...messages import output_text as _output_text
from ...printing import float_literal
from ...quadrature import _params, active, driver_outputs, rule_name, rules
from ...sources import read
from .printer import _params_lines, _wrap, c_string

C_CHUNK = 64


def _c_signature(q, dk):
    params = ["size_t n"] + [f"const double *{a.name}" for a in _params(dk)]
    params += [f"double *{o.name}" for o in dk.outputs] + ["brushsym_error *err"]
    return _params_lines(f"int brushsym_{q.name}(", params, ")")


def _header(q, dk):
    H = ["/**"] + _wrap(f"@brief {q.doc}", " * ") + [" *"]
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
    return H + sig[:-1] + [sig[-1] + ";", ""]


def _common(drivers, kernels):
    """The sizes of the generic driver's arrays, the driver itself, the node table of each
    rule and the adapter of each density."""
    table = rules(kernels)
    nodes = max(len(ns) for _, ns in table)
    C = ["", "/* " + "-" * 72 + " */", "/* Gauss-Legendre quadratures of density kernels */",
         "/* " + "-" * 72 + " */", "",
         "/* the largest rule, parameter and output counts of the drivers below */",
         f"#define BRUSHSYM_QUAD_NODES_ {nodes}",
         f"#define BRUSHSYM_QUAD_PARAMS_ {max(len(_params(dk)) for _, dk in drivers)}",
         f"#define BRUSHSYM_QUAD_OUTPUTS_ {max(len(dk.outputs) for _, dk in drivers)}",
         f"#define BRUSHSYM_QUAD_CHUNK_ {C_CHUNK}",
         f"#define BRUSHSYM_QUAD_LEN_ {max(nodes, C_CHUNK)}", "",
         read(__package__, "runtime/quadrature.c").rstrip("\n")]
    for orders, ns in table:
        C += ["", f"/* nodes t_i, s_j and weights w_i v_j of the {orders[0]} x {orders[1]} "
                  f"Gauss-Legendre rule on [-1, 1]^2 */",
              f"static const double brushsym_{rule_name(orders)}_[{len(ns)}][3] = {{"]
        C += [f"    {{{float_literal(a)}, {float_literal(b_)}, {float_literal(w)}}}," for a, b_, w in ns]
        C[-1] = C[-1].rstrip(",")
        C += ["};"]
    seen = set()
    for q, dk in drivers:
        if dk.name in seen:
            continue
        seen.add(dk.name)
        np_, no = len(_params(dk)), len(dk.outputs)
        C += ["", f"/* brushsym_{dk.name} with its parameters and outputs as arrays of pointers */"]
        C += _params_lines(f"static int brushsym_{dk.name}_packed_(",
                           ["size_t n", "const double *t", "const double *u",
                            "const double *const *param", "double *const *out",
                            "brushsym_error *err"], ")")
        C += ["{"]
        C += _params_lines(f"return brushsym_{dk.name}(",
                           ["n", "t", "u"] + [f"param[{i}]" for i in range(np_)]
                           + [f"out[{i}]" for i in range(no)] + ["err"], ");", "    ")
        C += ["}"]
    return C


def _driver(q, dk):
    ps = [a.name for a in _params(dk)]
    os_ = [o.name for o in dk.outputs]
    outs = driver_outputs(q, dk)
    C = ["", "/* " + "-" * 72 + " */", f"/* {q.name}: Gauss-Legendre quadrature of {q.density} */",
         "/* " + "-" * 72 + " */", "",
         f"static const char *const brushsym_{q.name}_output_message_[{len(os_)}] = {{"]
    C += [f"    {c_string(message(_output_text(o)))}," for o in outs]
    C[-1] = C[-1].rstrip(",")
    C += ["};", ""]
    C += _c_signature(q, dk) + ["{"]
    for head, items in ((f"const double *const param_[{len(ps)}] = {{", ps),
                        (f"double *const out_[{len(os_)}] = {{", os_)):
        lines = _params_lines(head, items, "};", "    ")
        C += [lines[0].replace("{ ", "{", 1)] + lines[1:]
    C += _params_lines("return brushsym_gauss_legendre_sum_(",
                       [f"brushsym_{dk.name}_packed_", str(q.orders[0] * q.orders[1]),
                        f"brushsym_{rule_name(q.orders)}_", str(len(ps)), "param_", str(len(os_)),
                        "out_", f"brushsym_{q.name}_output_message_", "n", "err"], ");", "    ")
    C += ["}"]
    return C


def render_c(kernels):
    """(header text, source text) of the C drivers, ('', '') if none."""
    drivers = active(kernels)
    if not drivers:
        return "", ""
    H, C = [], _common(drivers, kernels)
    for q, dk in drivers:
        H += _header(q, dk)
        C += _driver(q, dk)
    return "\n".join(H) + "\n", "\n".join(C) + "\n"
