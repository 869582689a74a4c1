"""The NumPy backend: one module of vectorised evaluators.

Each kernel becomes a function ``name(arg1, ..., argN, callback1, ...)``:
the arguments must hold real numbers (strings, booleans, complex numbers and
other objects raise ``InputTypeError``, an ``InputError`` that is also a
``TypeError``, naming the argument); they are broadcast
together (float64), validated (finite, then the spec's conditions in order),
the outputs are computed and checked finite, and returned as a named tuple.
``Piecewise`` outputs are evaluated with masks, each branch in a helper
function called on its points only (so a branch is never evaluated where it
does not apply, and callbacks are only called where their values are used).
A callback receives fresh copies of its arguments, which it may modify
without affecting the kernel or the caller; an error about its values labels
its arguments with the application's expressions (``s + x``), not with the
callback's own parameter names.

The special functions of :mod:`brushsym.symbolic.special` are module-level helper
functions (``runtime/*.py`` of this package, :mod:`brushsym.codegen.runtime`), written
only when a kernel uses them; ``Ediv`` gives complex128 arrays, of which the kernels take
``numpy.real``/``numpy.imag``.  ``Min``/``Max`` are nested
``numpy.minimum``/``numpy.maximum`` (NaN if an argument is NaN).

The generated module needs NumPy only; it raises
:class:`brushsym.errors.InputError` when brushsym is importable and an
identical local class otherwise.
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.numpy import NumPyPrinter

from ...ir import Block, Branch, Call, GeneratorError, Kernel, Temp
from ...messages import output_text as _output_text
from ...printing import PrinterMixin, wrap
from ...runtime import used_helpers
from . import support


class BrushsymNumPyPrinter(PrinterMixin, NumPyPrinter):
    """NumPy printer with expanded small powers, full-precision floats and
    infix boolean operators (``&``, ``|``, ``~``) on arrays."""

    _one = "1"
    _sqrt = "numpy.sqrt"
    _hypot = "numpy.hypot"
    _true, _false = "True", "False"
    _helper_names = support.NAMES

    def __init__(self, settings=None):
        super().__init__(settings or {})

    def _print_Min(self, expr):
        return self._nested("numpy.minimum", expr.args)

    def _print_Max(self, expr):
        return self._nested("numpy.maximum", expr.args)

    def _pow_fallback(self, expr):
        return self._hprint_Pow(expr, rational=False, sqrt="numpy.sqrt")

    def _print_Abs(self, expr):
        return f"numpy.abs({self._print(expr.args[0])})"

    def _print_Rational(self, expr):
        return f"{expr.p}/{expr.q}"


_printer = BrushsymNumPyPrinter()


def pyexpr(expr) -> str:
    return _printer.doprint(expr)


#: the generated module's support code (``runtime/runtime.py``)
RUNTIME = support.support()


def call_lines(ind, head, items, tail=")", width=99):
    """``head`` + items joined by ", " + ``tail``, broken (aligned after ``head``)
    so that lines stay within ``width`` where the items allow it."""
    lines, cur = [], ind + head
    pad = " " * len(cur)
    for i, it in enumerate(items):
        piece = it + ("," if i < len(items) - 1 else tail)
        if cur.strip() and len(cur) + 1 + len(piece) > width and cur != ind + head:
            lines.append(cur.rstrip())
            cur = pad + piece
        else:
            cur += ("" if cur.endswith(("(", "[")) or cur == ind + head else " ") + piece
    lines.append(cur)
    return lines


def _tuple(items):
    return "(" + ", ".join(items) + ("," if len(items) == 1 else "") + ")"


def _result_class(k: Kernel):
    return "".join(p.capitalize() for p in k.name.split("_")) + "Result"


def _literal(text):
    """Condition texts hold ``|x|`` and the like, which reST would read as
    substitutions: print them as inline literals."""
    return f"``{text}``"


def _docstring(k: Kernel, out_block: Block) -> str:
    spec = k.spec
    L = []
    L += wrap(spec.doc, "")
    L.append("")
    src = f"Generated from claim ``{k.claim_id}``" + (f" (``{k.module}``)" if k.module else "")
    L += wrap(src + " by ``brushsym codegen``.", "")
    L.append("")
    L.append("Parameters")
    L.append("----------")
    for a in k.args:
        L.append(f"{a.name} : array_like")
        L += wrap(f"{a.doc} [{a.unit}]", "    ")
    for i, cb in enumerate(k.callbacks):
        params = ", ".join(cb.params)
        funcs = ", ".join(f.__name__ for f in cb.functions)
        apps = ", ".join(f"``{app.text}``" for app in k.apps if app.cb_index == i)
        L.append(f"{cb.name} : callable")
        L += wrap(f"``{cb.name}({params}) -> ({funcs})``: {cb.doc}. Called once per distinct "
                  f"argument tuple ({apps}), on the points that need it, with float64 "
                  f"arrays of equal shape (fresh copies: the callback may modify them); "
                  f"returns {len(cb.functions)} array_like broadcastable to that shape, "
                  f"finite.", "    ")
    L.append("")
    L.append("Returns")
    L.append("-------")
    L.append(f"{_result_class(k)}")
    L += wrap("Named tuple of float64 arrays of the broadcast shape of the arguments "
              "(scalars when all arguments are scalars):", "    ")
    L.append("")
    for o in k.outputs:
        L += wrap(f"``{o.name}``: {o.doc} [{o.unit}]", "    * ", "      ")
    L.append("")
    L.append("Raises")
    L.append("------")
    L.append("InputError")
    L += wrap("Naming the violated condition, its equation in the paper and the first "
              "offending point, when a condition below fails.", "    ")
    L.append("")
    L.append("Notes")
    L.append("-----")
    L.append("Conditions, checked in this order on every point:")
    L.append("")
    L.append("1. every argument is finite;")
    for i, c in enumerate(k.checks, start=2):
        eq = f", Eq. ({c.equation})" if c.equation else ""
        L += wrap(f"{i}. {_literal(c.text)}{eq};", "", "   ")
    n = len(k.checks) + 2
    if k.callbacks:
        L.append(f"{n}. the callback values are finite;")
        n += 1
    L.append(f"{n}. the outputs are finite.")
    branches = [st for st in out_block.stmts if isinstance(st, Branch)]
    if branches:
        L.append("")
        slot_names = [str(v.symbol) for v in k.spec.values if isinstance(sp.sympify(v.expr), sp.Piecewise)]
        slot_names += [o.name for o in k.outputs]
        for br in branches:
            names = ", ".join(slot_names[s] for s in br.slots)
            verb = "are" if len(br.slots) > 1 else "is"
            L += wrap(f"{names} {verb} piecewise: one expression where ``{br.text}``, "
                      f"another elsewhere; each is evaluated only on its points.", "")
        if k.values:
            used = ", ".join(str(v.symbol) for v in k.spec.values
                             if isinstance(sp.sympify(v.expr), sp.Piecewise))
            L += wrap(f"The outputs are one expression in {used}, computed first.", "")
    return "\n".join(L)


class NumPyKernelPrinter:
    def __init__(self, k: Kernel):
        self.k = k
        self.helpers = []  # rendered helper functions
        self.appsyms = {r: (app, j) for app in k.apps for j, r in enumerate(app.results)}

    # -- pieces -----------------------------------------------------------------
    def _label(self, sym):
        if sym in self.appsyms:
            app, j = self.appsyms[sym]
            return app.func_texts[j]
        return sym.name

    def _stmt_lines(self, st, at, shape, dests, ind):
        k = self.k
        if isinstance(st, Temp):
            return [f"{ind}{st.symbol.name} = {pyexpr(st.expr)}"]
        if isinstance(st, Call):
            app = st.app
            cb = app.callback
            res = ", ".join(r.name for r in app.results) + ("," if len(app.results) == 1 else "")
            items = [cb.name, repr(cb.name), repr(app.text),
                     _tuple([repr(t) for t in app.func_texts]),
                     _tuple([repr(t) for t in app.arg_texts]),
                     _tuple([pyexpr(a) for a in app.args]), at]
            return call_lines(ind, f"{res} = _call(", items)
        if isinstance(st, Branch):
            m = f"_m{st.number}"
            lines = [f"{ind}{m} = numpy.broadcast_to({pyexpr(st.cond)}, {shape})"]
            for s in st.slots:
                lines.append(f"{ind}{dests[s]} = numpy.empty({shape})")
            for which, blk, mask in (("then", st.then, m), ("else", st.other, f"~{m}")):
                mv = m if which == "then" else f"_not{m}"
                if which == "else":
                    lines.append(f"{ind}{mv} = ~{m}")
                helper = self._helper(blk, st, which)
                params = [f"*_take({mv}, {', '.join(p.name for p in blk.params)})"] if blk.params else []
                params += [k.callbacks[c].name for c in blk.callbacks]
                if blk.calls() or blk.has_branch:
                    params.append(f"_Points({at}, {mv})")
                lhs = ", ".join(f"{dests[s]}[{mv}]" for s in st.slots)
                if len(st.slots) == 1:
                    lhs += ","
                lines.append(f"{ind}if {mv}.any():")
                lines += call_lines(ind + "    ", f"{lhs} = {helper}(", params)
            return lines
        raise TypeError(st)

    def _helper(self, blk: Block, br: Branch, which):
        k = self.k
        name = f"_{k.name}_b{blk.number}"
        params = [p.name for p in blk.params] + [k.callbacks[c].name for c in blk.callbacks]
        needs_at = bool(blk.calls() or blk.has_branch)
        if needs_at:
            params.append("_at")
        where = f"``{br.text}`` holds" if which == "then" else f"``{br.text}`` does not hold"
        lines = call_lines("", f"def {name}(", params, tail="):") + [
                 f'    """{k.name}: the branch where {where}."""']
        if blk.has_branch:
            lines.append("    _shape = _level_shape(_at)")
        dests = {i: f"_r{blk.number}_{i}" for i in range(len(blk.results))}
        for st in blk.stmts:
            lines += self._stmt_lines(st, "_at", "_shape", dests, "    ")
        rets = [dests[i] if r is None else pyexpr(r) for i, r in enumerate(blk.results)]
        lines += call_lines("    ", "return (", rets, tail=",)" if len(rets) == 1 else ")")
        self.helpers.append("\n".join(lines))
        return name

    # -- the kernel ----------------------------------------------------------
    def render(self):
        k = self.k
        for c in k.checks:
            if c.block.has_branch:
                raise GeneratorError(f"{k.name}: condition {c.text!r} contains a Piecewise")
        out_block = k.lower_outputs(k.check_apps())
        params = [a.name for a in k.args] + [cb.name for cb in k.callbacks]
        L = call_lines("", f"def {k.name}(", params, tail="):")
        doc = _docstring(k, out_block)
        L.append('    """' + doc.replace("\\", "\\\\").replace("\n", "\n    ").replace("\n    \n", "\n\n")
                 + '\n    """')
        anames = [a.name for a in k.args]
        L += call_lines("    ", f"_shape, {_tuple(anames)} = _prepare(",
                        [f"_{k.name}_args", _tuple(anames)])
        for cb in k.callbacks:
            L.append(f"    _callable({cb.name}, {cb.name!r})")
        for c in k.checks:
            eq = f", Eq. ({c.equation})" if c.equation else ""
            L.append(f"    # {c.text}{eq}")
            for st in c.block.stmts:
                L += self._stmt_lines(st, "_shape", "_shape", {}, "    ")
            vals = [(nm, s.name) for nm, s in c.values]
            vals += [(self._label(p), p.name) for p in c.block.params if p in self.appsyms]
            for app in c.block.calls():
                vals += [(t, r.name) for t, r in zip(app.func_texts, app.results)]
            L += call_lines("    ", "_check(", [pyexpr(c.block.results[0]), repr(c.text),
                                                  repr(c.equation), "_shape",
                                                  *[f"({lab!r}, {nm})" for lab, nm in vals]])
        L.append("    # outputs")
        nv = len(k.values)
        dests = {i: v.name for i, (v, _) in enumerate(k.values)}
        dests.update({nv + i: o.name for i, o in enumerate(k.outputs)})
        body = []
        for st in out_block.stmts:
            body += self._stmt_lines(st, "_shape", "_shape", dests, "    ")
        for i, r in enumerate(out_block.results):
            if r is None or i < nv:
                continue
            o = k.outputs[i - nv]
            fresh = not (r.is_Symbol and not r.name.startswith("_t")) and not r.is_Number
            body.append(f"    {o.name} = {'_fit' if fresh else '_copy'}({pyexpr(r)}, _shape)")
        onames = _tuple([o.name for o in k.outputs])
        if k.callbacks:
            L += body
        else:  # in blocks of _CHUNK points (see _chunked)
            ev = f"_{k.name}_eval"
            E = call_lines("", f"def {ev}(", ["_shape"] + anames, tail="):")
            E.append(f'    """{k.name}: the outputs on points that passed the checks."""')
            E += body
            E.append(f"    return {onames}")
            self.helpers.append("\n".join(E))
            L += call_lines("    ", f"{onames[1:-1].rstrip(',')}{',' if len(k.outputs) == 1 else ''} = _chunked(",
                            [ev, "_shape", _tuple(anames)])
        L += call_lines("    ", f"return {_result_class(k)}(*_finish(",
                        ["_shape", f"_{k.name}_outputs", _tuple([o.name for o in k.outputs]),
                         f"_{k.name}_args", _tuple(anames)], tail="))")
        main = "\n".join(L)
        res = _tuple([repr(o.name) for o in k.outputs])
        head = "\n".join(
            [f"{_result_class(k)} = collections.namedtuple({_result_class(k)!r}, {res})",
             f"_{k.name}_args = {_tuple([repr(a.name) for a in k.args])}",
             f"_{k.name}_outputs = ("]
            + [f"    {_output_text(o)!r}," for o in k.outputs] + [")"])
        return "\n\n\n".join([head] + self.helpers + [main])


def _metadata(kernels):
    L = ["#: Signature of each kernel: argument, output and callback names (callback:",
         "#: name, number of parameters, number of results), and the claim it comes from.",
         "KERNELS = {"]
    for k in kernels:
        L.append(f"    {k.name!r}: {{")
        L.append(f"        'args': ({', '.join(repr(a.name) for a in k.args)},),")
        L.append(f"        'outputs': ({', '.join(repr(o.name) for o in k.outputs)},),")
        cbs = ", ".join(f"({cb.name!r}, {len(cb.params)}, {len(cb.functions)})" for cb in k.callbacks)
        L.append(f"        'callbacks': ({cbs}{',' if len(k.callbacks) == 1 else ''}),")
        L.append(f"        'claim': {k.claim_id!r},")
        L.append(f"        'module': {k.module!r},")
        L.append("    },")
    L.append("}")
    return "\n".join(L)


def render_module(kernels, header: str) -> str:
    """The whole generated NumPy module, as a string."""
    names = [k.name for k in kernels]
    doc = ['"""NumPy evaluators of the verified closed forms of brushsym.', "",
           "Generated by ``brushsym codegen`` from the kernel specs of the claims; see",
           ":mod:`brushsym.evaluators` for the public access and the C library",
           "``brushsym_numeric.c`` / ``.h`` next to this file for the same functions in C99.",
           "", "Kernels:", ""]
    for k in kernels:
        doc.append(f"* :func:`{k.name}` (claim ``{k.claim_id}``)")
    doc.append('"""')
    used = used_helpers([e for k in kernels for e in k.exprs])
    helper_text = support.source(used)
    parts = [header.rstrip("\n"), "\n".join(doc), RUNTIME.strip("\n")]
    if helper_text:
        parts.append("# " + "-" * 75 + "\n# special functions (brushsym.symbolic.special)\n# " + "-" * 75)
        parts.append(helper_text)
    parts += ["__all__ = [\n" + "".join(f"    {n!r},\n" for n in names + [_result_class(k) for k in kernels]
                                        + ["InputError", "InputTypeError", "KERNELS", "MAX_POINTS"]) + "]",
              _metadata(kernels)]
    for k in kernels:
        parts.append("# " + "-" * 75 + f"\n# {k.name}\n# " + "-" * 75)
        parts.append(NumPyKernelPrinter(k).render())
    return "\n\n\n".join(parts) + "\n"
