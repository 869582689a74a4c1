"""The C99 backend: ``brushsym_numeric.h`` and ``brushsym_numeric.c``.

Each kernel becomes::

    int brushsym_<name>(size_t n, const double *arg1, ..., const double *argN,
                        brushsym_callback<P> cb, void *cb_ctx, ...,
                        double *out1, ..., brushsym_error *err);

All inputs are arrays of ``n`` doubles.  The function checks, in this order
and each over all the points (so the reported point is the same as the NumPy
evaluator's): the pointers, every argument finite, each condition of the
spec; then evaluates the outputs point by point (``Piecewise`` as
``if``/``else``, callbacks called inside the branch that uses them), checking
that callback values and outputs are finite.  Each callback's result array is
set to ``NAN`` before the call, so a value the callback does not write is
reported as non-finite rather than read from stale memory.

The finiteness of the arguments and each run of consecutive conditions that
call no callback are checked in a single pass: a static function gives, for
one point, the number of the first of these tests failing there (in the
documented order); the least such number over all the points is the first
test that fails somewhere, and the first point where it is reached is the
first point where that test fails, as the NumPy evaluator, which checks one
condition at a time over all the points, reports it.  A condition calling a
callback has a loop of its own, in its place in the order.

A kernel without callbacks evaluates the points in blocks of
``BRUSHSYM_BLOCK_`` (256), each block in passes of short loops (why:
``benchmarks/README.md``): the tests of the block, then, when the kernel has
values (``Piecewise`` computed once per point), ``<name>_values_``, then
``<name>_point_`` (the outputs from the values), then the finiteness of the
outputs.  Where a test fails, ``<name>_validate_`` (the passes described
above over all the points) reports the first failing test as documented; an
output that is not finite is reported only after every test has passed at
every point.  Kernels with callbacks check every test first, then evaluate
point by point.

The kernels' ``sin`` and ``cos`` are ``brushsym_sin_``/``brushsym_cos_``
(``runtime/sincos.c.in`` of this package: polynomials for small arguments, the C
library's elsewhere); a ``sin(z)`` and ``cos(z)`` of the same ``z`` among the
statements of one block are one call of ``brushsym_sincos_`` before the first
statement using them (:class:`SinCos`), so that the compiler can still make
the C library's two calls one ``sincos``.

The function returns ``BRUSHSYM_OK`` (0) or a nonzero code, and fills
``*err`` (if not ``NULL``) with the code, the index of the offending point and
a static message naming the condition and its equation, worded as
:class:`brushsym.errors.InputError`.

The special functions of :mod:`brushsym.symbolic.special`, ``Min``, ``Max`` and
``sign`` are ``static inline`` helpers (``runtime/*.c`` of this package),
written only when a kernel uses them.  ``Ediv`` is a C99 ``double _Complex``
(``<complex.h>``, included only then): its temporaries are declared
``double _Complex`` and the kernels take ``creal``/``cimag`` of them (the
complex type, rather than a struct of two doubles, lets SymPy's complex
arithmetic print as written; the helper itself computes in real arithmetic
and returns once per point).

Only ``<math.h>`` and ``<stddef.h>`` are used (link with ``-lm``), and
``<complex.h>`` for ``Ediv``; ``pi`` is the literal ``BRUSHSYM_PI`` (``M_PI``
is not C99).  Do not compile with ``-ffast-math``: it removes the finiteness
checks (and breaks the error-free transformations of the helpers).
"""

from __future__ import annotations

import dataclasses

import sympy as sp
from sympy.printing.c import C99CodePrinter

from ...ir import Block, Branch, Call, GeneratorError, Kernel, Temp
from ...messages import callback_text as _callback_text
from ...messages import message
from ...messages import output_text as _output_text
from ...printing import PrinterMixin, float_literal, is_complex, wrap
from ...runtime import needs_complex_h, used_helpers
from . import support

STATUS = [
    ("BRUSHSYM_OK", 0, "success"),
    ("BRUSHSYM_E_NONFINITE_INPUT", 1, "an argument is NaN or infinite"),
    ("BRUSHSYM_E_CONDITION", 2, "an argument violates a condition of the model or of the paper"),
    ("BRUSHSYM_E_CALLBACK", 3, "a callback returned a NaN or infinite value"),
    ("BRUSHSYM_E_NONFINITE_OUTPUT", 4, "an output is NaN or infinite"),
    ("BRUSHSYM_E_NULL", 5, "a NULL pointer was passed for an array or a callback"),
]
PI_LITERAL = "3.14159265358979323846264338327950288"


@dataclasses.dataclass
class SinCos:
    """``s, c = sin(z), cos(z)`` in one call (``brushsym_sincos_``)."""

    z: sp.Basic
    s: sp.Symbol
    c: sp.Symbol


class BrushsymCPrinter(PrinterMixin, C99CodePrinter):
    """C99 printer: expanded small powers, full-precision literals, ``BRUSHSYM_PI``,
    callback results printed as array elements."""

    _one = "1.0"
    _sqrt = "sqrt"
    _and, _or, _not = "&&", "||", "!"
    _true, _false = "1", "0"
    _helper_names = support.NAMES

    def __init__(self, names=None):
        super().__init__({"strict": True})
        self.names = names or {}
        self.complex_symbols = set()  # the complex temporaries printed so far

    def _complex(self, expr):
        return is_complex(expr, self.complex_symbols)

    def _print_re(self, expr):
        arg = expr.args[0]
        return f"creal({self._print(arg)})" if self._complex(arg) else self._print(arg)

    def _print_im(self, expr):
        return f"cimag({self._print(expr.args[0])})" if self._complex(expr.args[0]) else "0.0"

    def _print_Abs(self, expr):
        arg = expr.args[0]
        return f"{'cabs' if self._complex(arg) else 'fabs'}({self._print(arg)})"

    def _print_conjugate(self, expr):
        arg = expr.args[0]
        return f"conj({self._print(arg)})" if self._complex(arg) else self._print(arg)

    def _print_ImaginaryUnit(self, expr):
        return "I"

    def _print_Min(self, expr):
        return self._nested(support.NAMES[sp.Min], expr.args)

    def _print_Max(self, expr):
        return self._nested(support.NAMES[sp.Max], expr.args)

    def _print_sin(self, expr):
        return f"{support.NAMES[sp.sin]}({self._print(expr.args[0])})"

    def _print_cos(self, expr):
        return f"{support.NAMES[sp.cos]}({self._print(expr.args[0])})"

    def _print_sign(self, expr):
        return f"{support.NAMES[sp.sign]}({self._print(expr.args[0])})"

    def _pow_fallback(self, expr):
        if self._complex(expr.base):  # an integer power (complex_misuse refuses others)
            return f"cpow({self._print(expr.base)}, {self._print(expr.exp)})"
        return C99CodePrinter._print_Pow(self, expr)

    def _print_Symbol(self, expr):
        return self.names.get(expr, expr.name)

    def _print_Pi(self, expr):
        return "BRUSHSYM_PI"

    def _print_Exp1(self, expr):
        return float_literal(sp.E.evalf(30))

    def _print_NumberSymbol(self, expr):
        return float_literal(expr.evalf(30))

    def _print_Integer(self, expr):
        if abs(int(expr)) < 2 ** 31:
            return str(int(expr))
        if float(int(expr)) != int(expr):
            raise GeneratorError(f"integer {expr} is not exactly representable as a double")
        return float_literal(int(expr))

    def _print_Rational(self, expr):
        return f"{self._print_Integer(sp.Integer(expr.p))}.0/{self._print_Integer(sp.Integer(expr.q))}.0" \
            if abs(expr.p) < 2 ** 31 and expr.q < 2 ** 31 else float_literal(expr)

    def _print_Relational(self, expr):
        return PrinterMixin._print_Relational(self, expr)


def c_string(text: str) -> str:
    """A C string literal (non-ASCII as octal escapes of the UTF-8 bytes)."""
    out = []
    for byte in text.encode("utf-8"):
        ch = chr(byte)
        if ch in '"\\':
            out.append("\\" + ch)
        elif 32 <= byte < 127 and ch != "?":  # '?' avoids trigraphs
            out.append(ch)
        else:
            out.append(f"\\{byte:03o}")
    return '"' + "".join(out) + '"'


def _comment(text):
    return text.replace("*/", "* /")


def _wrap(text, prefix, hang=0):
    """Comment lines of ``text``, each starting with ``prefix`` (continuation
    lines indented ``hang`` more)."""
    return wrap(text, prefix, prefix + " " * hang, width=96)


def _params_lines(head, params, tail, ind="", width=99, sep=","):
    lines, cur = [], ind + head
    pad = " " * len(cur)
    for i, p in enumerate(params):
        piece = p + (sep if i < len(params) - 1 else tail)
        if len(cur) + 1 + len(piece) > width and not cur.endswith("("):
            lines.append(cur.rstrip())
            cur = pad + piece
        else:
            cur += ("" if cur.endswith("(") else " ") + piece
    lines.append(cur)
    return lines


class CKernelPrinter:
    def __init__(self, k: Kernel):
        self.k = k
        names = {}
        for app in k.apps:
            for j, r in enumerate(app.results):
                names[r] = f"{app.name}[{j}]"
        self.printer = BrushsymCPrinter(names)
        self.functions = []  # static helpers, in order
        self._pairs, self._nsc = {}, 0  # see _paired

    def cx(self, expr):
        return self.printer.doprint(expr)

    def cb_type(self, cb):
        return f"brushsym_callback{len(cb.params)}"

    def cb_params(self, cb_indices):
        out = []
        for i in cb_indices:
            cb = self.k.callbacks[i]
            out += [f"{self.cb_type(cb)} {cb.name}", f"void *{cb.name}_ctx"]
        return out

    def cb_args(self, cb_indices):
        out = []
        for i in cb_indices:
            cb = self.k.callbacks[i]
            out += [cb.name, f"{cb.name}_ctx"]
        return out

    # -- statements ----------------------------------------------------------
    def _paired(self, blk: Block):
        """The statements and results of ``blk`` with each ``sin(z)``, ``cos(z)`` of the same
        ``z`` among its own statements (not those of its branches) computed together by one
        ``brushsym_sincos_`` (a :class:`SinCos` before the first statement using them), so that
        beyond the polynomials' range the C library's pair is one call; computed once per block."""
        got = self._pairs.get(id(blk))
        if got is not None:
            return got[1:]
        exprs = [st.expr for st in blk.stmts if isinstance(st, Temp)]
        exprs += [r for r in blk.results if r is not None]
        sins, coss = set(), set()
        for e in exprs:
            sins |= {f.args[0] for f in e.atoms(sp.sin)}
            coss |= {f.args[0] for f in e.atoms(sp.cos)}
        both = sorted(sins & coss, key=sp.default_sort_key)
        stmts, results = list(blk.stmts), list(blk.results)
        if both:
            repl = {}
            pairs = []
            for z in both:
                n = self._nsc
                self._nsc += 1
                sc = SinCos(z, sp.Symbol(f"_sin{n}"), sp.Symbol(f"_cos{n}"))
                pairs.append(sc)
                repl[sp.sin(z)], repl[sp.cos(z)] = sc.s, sc.c
            stmts = []
            placed = set()
            for st in blk.stmts:
                if isinstance(st, Temp):
                    for sc in pairs:
                        if sc.z not in placed and st.expr.has(sp.sin(sc.z), sp.cos(sc.z)):
                            stmts.append(sc)
                            placed.add(sc.z)
                    st = Temp(st.symbol, st.expr.xreplace(repl))
                stmts.append(st)
            rest = [sc for sc in pairs if sc.z not in placed]
            stmts += rest
            results = [r.xreplace(repl) if r is not None else None for r in blk.results]
        self._pairs[id(blk)] = (blk, stmts, results)  # blk kept alive: its id stays unique
        return stmts, results

    def stmts(self, blk: Block, dests, ind):
        L = []
        for st in self._paired(blk)[0]:
            if isinstance(st, SinCos):
                L.append(f"{ind}double {st.s.name}, {st.c.name};")
                L.append(f"{ind}brushsym_sincos_({self.cx(st.z)}, &{st.s.name}, &{st.c.name});")
            elif isinstance(st, Temp):
                kind = "double"
                if is_complex(st.expr, self.printer.complex_symbols):
                    kind = "double _Complex"
                    self.printer.complex_symbols.add(st.symbol)
                L.append(f"{ind}const {kind} {st.symbol.name} = {self.cx(st.expr)};")
            elif isinstance(st, Call):
                app, cb = st.app, st.app.callback
                nres = len(app.results)
                # NaN until the callback writes them: a callback that leaves a value unset
                # fails the finiteness check below instead of passing stale memory on
                L.append(f"{ind}double {app.name}[{nres}] = {{{', '.join(['NAN'] * nres)}}};")
                args = [self.cx(a) for a in app.args] + [app.name, f"{cb.name}_ctx"]
                L += _params_lines(f"{cb.name}(", args, ");", ind)
                fin = " && ".join(f"isfinite({app.name}[{j}])" for j in range(nres))
                L.append(f"{ind}if (!({fin})) {{")
                L.append(f"{ind}    *msg = {c_string(message(_callback_text(cb)))};")
                L.append(f"{ind}    return BRUSHSYM_E_CALLBACK;")
                L.append(f"{ind}}}")
            elif isinstance(st, Branch):
                sub = [dests[s] for s in st.slots]
                L.append(f"{ind}if ({self.cx(st.cond)}) {{")
                L += self.stmts(st.then, sub, ind + "    ")
                L += self.results(st.then, sub, ind + "    ")
                L.append(f"{ind}}} else {{")
                L += self.stmts(st.other, sub, ind + "    ")
                L += self.results(st.other, sub, ind + "    ")
                L.append(f"{ind}}}")
            else:
                raise TypeError(st)
        return L

    def results(self, blk, dests, ind):
        return [f"{ind}{dests[i]} = {self.cx(r)};" for i, r in enumerate(self._paired(blk)[1])
                if r is not None]

    # -- static helpers ---------------------------------------------------------
    def check_function(self, c):
        k = self.k
        name = f"{k.name}_check{c.index}_"
        blk = c.block
        if blk.has_branch:
            raise GeneratorError(f"{k.name}: condition {c.text!r} contains a Piecewise")
        calls = bool(blk.calls())
        params = [f"double {p.name}" for p in blk.params] + self.cb_params(blk.callbacks)
        eq = f", Eq. ({c.equation})" if c.equation else ""
        L = [f"/* {_comment(c.text)}{eq} */"]
        if calls:
            params.append("const char **msg")
            L += _params_lines(f"static int {name}(", params, ")")
            L.append("{")
            L += self.stmts(blk, [], "    ")
            L.append(f"    if (!({self.cx(blk.results[0])})) {{")
            L.append(f"        *msg = {c_string(message(c.text, c.equation))};")
            L.append("        return BRUSHSYM_E_CONDITION;")
            L.append("    }")
            L.append("    return BRUSHSYM_OK;")
        else:
            L += _params_lines(f"static int {name}(", params or ["void"], ")")
            L.append("{")
            L += self.stmts(blk, [], "    ")
            L.append(f"    return {self.cx(blk.results[0])};")
        L.append("}")
        self.functions.append("\n".join(L))
        return name, blk, calls

    def tests_function(self, number, tests):
        """A static function returning, for one point, the number (1-based, in the
        documented order) of the first of ``tests`` that fails, 0 if none, and
        the table of the messages of the tests.  ``tests``: (C test on the
        parameters, status code, message, symbols used), the finiteness tests
        first.  Returns (function name, parameters, description, C expression of
        the status code of test ``bad``)."""
        k = self.k
        name = f"{k.name}_tests{number}_"
        used = set().union(*(set(syms) for *_, syms in tests))
        params = [a.symbol for a in k.args if a.symbol in used]
        nfinite = sum(t[1] == "BRUSHSYM_E_NONFINITE_INPUT" for t in tests)
        conds = len(tests) - nfinite
        parts = (["every argument finite"] if nfinite else []) + (
            [f"{conds} condition{'s' if conds > 1 else ''} calling no callback"] if conds else [])
        texts = " and ".join(parts)
        if not nfinite:
            code = "BRUSHSYM_E_CONDITION"
        elif not conds:
            code = "BRUSHSYM_E_NONFINITE_INPUT"
        else:
            code = f"bad <= {nfinite} ? BRUSHSYM_E_NONFINITE_INPUT : BRUSHSYM_E_CONDITION"
        L = [f"/* {k.name}: the message of each test of {name}, in order */",
             f"static const char *const {name}message[] = {{"]
        for j, t in enumerate(tests):
            L.append(f"    {c_string(t[2])}{',' if j < len(tests) - 1 else ''}")
        L.append("};")
        L.append("")
        L += wrap(f"{k.name} at one point, {texts}: the number (1-based) of the first failing "
                  f"test, or 0", "/* ", "   ", width=96)
        L[-1] += " */"
        L += _params_lines(f"static int {name}(", [f"double {p.name}" for p in params] or ["void"],
                           ")")
        L.append("{")
        for j, t in enumerate(tests, start=1):
            L.append(f"    if (!{t[0]})")
            L.append(f"        return {j};")
        L.append("    return 0;")
        L.append("}")
        self.functions.append("\n".join(L))
        return name, params, texts, code

    def split_values(self, blk):
        """The statements of the outputs block split after the branches computing the values:
        ``(prefix, suffix)``, the suffix preceded by the temporaries of the prefix it uses (computed
        again, the same expressions), or ``None`` when the block does not split so (no values,
        callbacks, or a branch also filling an output)."""
        k = self.k
        nv = len(k.values)
        if not nv or blk.calls():
            return None
        last = max((j for j, st in enumerate(blk.stmts) if isinstance(st, Branch)), default=None)
        if last is None:
            return None
        prefix, suffix = blk.stmts[:last + 1], blk.stmts[last + 1:]
        if any(isinstance(st, Branch) and any(sl >= nv for sl in st.slots) for st in prefix) or \
                any(not isinstance(st, Temp) for st in suffix):
            return None
        temps = {st.symbol: st for st in prefix if isinstance(st, Temp)}
        used = set()
        todo = [e for e in [st.expr for st in suffix] + [r for r in blk.results[nv:]] if e is not None]
        while todo:
            for sym in todo.pop().free_symbols:
                if sym in temps and sym not in used:
                    used.add(sym)
                    todo.append(temps[sym].expr)
        again = [st for st in prefix if isinstance(st, Temp) and st.symbol in used]
        return prefix, again + suffix

    def point_function(self, blk, split=None):
        """The static function evaluating the outputs at one point; with ``split`` (from
        :meth:`split_values`) two: ``<name>_values_`` (the values, into ``_v[]``) and
        ``<name>_point_`` (the outputs, taking the values as arguments).  Returns (name of the
        point function, whether it calls callbacks, its parameters, name of the values
        function or None, its parameters)."""
        k = self.k
        name = f"{k.name}_point_"
        calls = bool(blk.calls())
        vsyms = [v for v, _ in k.values]
        dests = [v.name for v in vsyms] + [f"*{o.name}" for o in k.outputs]
        init = [f"    double {v.name} = NAN; /* set by the branches below */" for v in vsyms]
        if split is None:
            params = list(blk.params)
            L = [f"/* {k.name} at one point */"]
            decl = [f"double {p.name}" for p in params] + self.cb_params(blk.callbacks)
            decl += [f"double *{o.name}" for o in k.outputs]
            if calls:
                decl.append("const char **msg")
            L += _params_lines(f"static {'int' if calls else 'void'} {name}(", decl, ")")
            L.append("{")
            L += init
            L += self.stmts(blk, dests, "    ")
            L += self.results(blk, dests, "    ")
            if calls:
                L.append("    return BRUSHSYM_OK;")
            L.append("}")
            self.functions.append("\n".join(L))
            return name, calls, params, None, []
        prefix, suffix = split
        nv = len(vsyms)
        first = Block(blk.number, prefix, [None] * nv)
        second = Block(blk.number, suffix, list(blk.results[nv:]))
        argsyms = [a.symbol for a in k.args]
        vname = f"{k.name}_values_"
        in_prefix = set()
        for st in prefix:
            in_prefix |= (st.cond.free_symbols | set(st.then.params) | set(st.other.params)
                          if isinstance(st, Branch) else st.expr.free_symbols)
        vparams = [a for a in argsyms if a in in_prefix]
        L = [f"/* {k.name} at one point: the values {', '.join(v.name for v in vsyms)} into "
             f"_v[0 .. {nv - 1}] */"]
        L += _params_lines(f"static void {vname}(", [f"double {p.name}" for p in vparams]
                           + ["double *_v"], ")")
        L.append("{")
        L += init
        L += self.stmts(first, dests, "    ")
        L += [f"    _v[{j}] = {v.name};" for j, v in enumerate(vsyms)]
        L.append("}")
        self.functions.append("\n".join(L))
        used = set()
        for st in suffix:
            used |= st.expr.free_symbols
        for r in second.results:
            used |= r.free_symbols
        params = [a for a in argsyms if a in used] + [v for v in vsyms if v in used]
        L = [f"/* {k.name} at one point, from the values */"]
        L += _params_lines(f"static void {name}(", [f"double {p.name}" for p in params]
                           + [f"double *{o.name}" for o in k.outputs], ")")
        L.append("{")
        odests = [f"*{o.name}" for o in k.outputs]
        L += self.stmts(second, odests, "    ")
        L += self.results(second, odests, "    ")
        L.append("}")
        self.functions.append("\n".join(L))
        return name, False, params, vname, vparams

    # -- the public function ----------------------------------------------------
    def signature(self, ind=""):
        k = self.k
        params = ["size_t n"] + [f"const double *{a.name}" for a in k.args]
        params += self.cb_params(range(len(k.callbacks)))
        params += [f"double *{o.name}" for o in k.outputs] + ["brushsym_error *err"]
        return _params_lines(f"int brushsym_{k.name}(", params, ")", ind)

    def doc(self):
        k = self.k
        L = ["/**"]
        L += _wrap(f"@brief {k.spec.doc}", " * ")
        L.append(" *")
        src = f"Generated from claim {k.claim_id}" + (f" ({k.module})" if k.module else "")
        L += _wrap(src + "; same as the NumPy function " f"brushsym_numeric.{k.name}.", " * ")
        L.append(" *")
        L.append(" * @param n        number of points (length of every array)")
        for a in k.args:
            L += _wrap(f"@param {a.name:<8} [n] {a.doc} [{a.unit}]", " * ", hang=16)
        for i, cb in enumerate(k.callbacks):
            funcs = ", ".join(f"out[{j}] = {f.__name__}" for j, f in enumerate(cb.functions))
            params = ", ".join(cb.params)
            apps = ", ".join(app.text for app in k.apps if app.cb_index == i)
            L += _wrap(f"@param {cb.name:<8} callback: {cb.doc}; called as {cb.name}({params}, out, "
                       f"{cb.name}_ctx), writing {funcs} (out[] holds NaN on entry: a value "
                       f"left unwritten is reported as BRUSHSYM_E_CALLBACK); must not be NULL.  "
                       f"Applications, each called once per point where it is needed: {apps}",
                       " * ", hang=16)
            L += _wrap(f"@param {cb.name + '_ctx':<8} user pointer passed to {cb.name}", " * ",
                       hang=16)
        for o in k.outputs:
            L += _wrap(f"@param {o.name:<8} [n] output: {o.doc} [{o.unit}]", " * ", hang=16)
        L.append(" * @param err      on failure: code, index of the offending point and message (may be NULL)")
        L.append(" * @return BRUSHSYM_OK (0), or a nonzero code (see brushsym_strerror); on failure the")
        L.append(" *         outputs are unspecified.")
        L.append(" *")
        L.append(" * Checked in this order, each over all the points (the first offending point is reported):")
        L.append(" *  - the array pointers (if n > 0) and the callbacks are not NULL (BRUSHSYM_E_NULL);")
        L.append(" *  - every argument is finite (BRUSHSYM_E_NONFINITE_INPUT);")
        for c in k.checks:
            eq = f", Eq. ({c.equation})" if c.equation else ""
            L += _wrap(f" - {_comment(c.text)}{eq} (BRUSHSYM_E_CONDITION);", " * ", hang=3)
        if k.callbacks:
            L.append(" *  - the callback values are finite (BRUSHSYM_E_CALLBACK);")
        L.append(" *  - the outputs are finite (BRUSHSYM_E_NONFINITE_OUTPUT).")
        L.append(" */")
        return L

    def render(self):
        """The C functions of the kernel (its static helpers, then the public function)."""
        k = self.k
        checks = [self.check_function(c) for c in k.checks]
        out_block = k.lower_outputs({})
        blocked = not k.callbacks
        split = self.split_values(out_block) if blocked else None
        point, point_calls, pparams, values_fn, vparams = self.point_function(out_block, split)
        steps = self.test_steps(checks)
        vdecl, V = self.validation(steps)
        vname = f"{k.name}_validate_"
        if blocked:
            self.validate_function(vname, vdecl, V)
        L = [f"/* {k.name}: see brushsym_numeric.h */"]
        L += self.signature()
        L.append("{")
        if blocked:
            L.append("    size_t i, _i0;")
            if point_calls:
                raise GeneratorError(f"{k.name}: a point function calling callbacks in a kernel "
                                     f"without callbacks")
        else:
            L += ["    " + d for d in vdecl]
            if point_calls and "int rc;" not in vdecl:
                L += ["    int rc;", '    const char *msg = "";']
        L += self.prologue()
        if not blocked:
            L += V
            L += self.pointwise_outputs(out_block, point, point_calls)
        else:
            tests = [step for kind, step in steps if kind == "run"]
            L += self.blocked_outputs(out_block, point, pparams, values_fn, vparams, tests, vname)
        L.append("    return BRUSHSYM_OK;")
        L.append("}")
        return "\n\n".join(self.functions + ["\n".join(L)])

    def test_steps(self, checks):
        """The tests in the documented order: every argument finite, then the conditions; those
        calling no callback grouped in runs (``("run", tests function)``), each checked in one
        pass over the points, the others ``("calls", (condition, function, block))``."""
        k = self.k
        argsyms = {a.symbol for a in k.args}
        run = [(f"isfinite({a.name})", "BRUSHSYM_E_NONFINITE_INPUT", message(f"{a.name} finite"),
                [a.symbol]) for a in k.args]
        steps = []
        for c, (fname, blk, calls) in zip(k.checks, checks):
            if any(p not in argsyms for p in blk.params):
                raise GeneratorError(f"{k.name}: condition {c.text!r} uses callback values computed "
                                     f"by an earlier condition, which the C backend cannot share")
            if calls:
                if run:
                    steps.append(("run", self.tests_function(len(steps), run)))
                    run = []
                steps.append(("calls", (c, fname, blk)))
            else:
                test = f"{fname}({', '.join(p.name for p in blk.params)})"
                run.append((test, "BRUSHSYM_E_CONDITION", message(c.text, c.equation), blk.params))
        if run:
            steps.append(("run", self.tests_function(len(steps), run)))
        return steps

    def validation(self, steps):
        """``(declarations, lines)`` of the validation of every point, in the documented order."""
        V = []
        vdecl = ["size_t i;"]
        if any(kind == "run" for kind, _ in steps):
            vdecl += ["size_t at = 0;", "int bad;"]
        if any(kind == "calls" for kind, _ in steps):
            vdecl += ["int rc;", 'const char *msg = "";']
        for kind, step in steps:
            if kind == "run":
                fname, params, texts, code = step
                V += wrap(f"{texts}, in this order, in one pass: the first test failing at some "
                          f"point (the least of the first failing tests of the points), at the "
                          f"first point where it fails", "    /* ", "       ", width=96)
                V[-1] += " */"
                V.append("    bad = 0;")
                V.append("    for (i = 0; i < n; ++i) {")
                V += _params_lines(f"const int t = {fname}(", [f"{p.name}[i]" for p in params],
                                   ");", "        ")
                V.append("        if (t && (!bad || t < bad)) {")
                V.append("            bad = t;")
                V.append("            at = i;")
                V.append("            if (t == 1)")
                V.append("                break;")
                V.append("        }")
                V.append("    }")
                V.append("    if (bad)")
                V.append(f"        return brushsym_fail_(err, {code}, at,")
                V.append(f"                              {fname}message[bad - 1]);")
            else:
                c, fname, blk = step
                eq = f", Eq. ({c.equation})" if c.equation else ""
                V.append(f"    /* {_comment(c.text)}{eq} */")
                args = [f"{p.name}[i]" for p in blk.params] + self.cb_args(blk.callbacks)
                V.append("    for (i = 0; i < n; ++i) {")
                V += _params_lines(f"rc = {fname}(", args + ["&msg"], ");", "        ")
                V.append("        if (rc)")
                V.append("            return brushsym_fail_(err, rc, i, msg);")
                V.append("    }")
        return vdecl, V

    def validate_function(self, vname, vdecl, V):
        """Add the static function running the validation over all the points."""
        k = self.k
        F = [f"/* {k.name}: the tests of the arguments over all the points, in the documented "
             f"order: BRUSHSYM_OK, or the code of the first failing test (filling *err) */"]
        F += _params_lines(f"static int {vname}(", ["size_t n"] + [
            f"const double *{a.name}" for a in k.args] + ["brushsym_error *err"], ")")
        F.append("{")
        F += ["    " + d for d in vdecl]
        F += V
        F.append("    return BRUSHSYM_OK;")
        F.append("}")
        self.functions.append("\n".join(F))

    def prologue(self):
        """The lines clearing ``*err`` and refusing NULL arrays and callbacks."""
        k = self.k
        L = ["    if (err) {", "        err->code = BRUSHSYM_OK;", "        err->index = 0;",
             '        err->message = "";', "    }"]
        ptrs = [a.name for a in k.args] + [o.name for o in k.outputs]
        L += _params_lines("    if (n > 0 && (", [f"!{p}" for p in ptrs], "))", sep=" ||")
        L.append(f"        return brushsym_fail_(err, BRUSHSYM_E_NULL, 0, "
                 f"{c_string('null pointer passed for an array')});")
        for cb in k.callbacks:
            L.append(f"    if (!{cb.name})")
            L.append(f"        return brushsym_fail_(err, BRUSHSYM_E_NULL, 0, "
                     f"{c_string(f'null pointer passed for the callback {cb.name}')});")
        return L

    def pointwise_outputs(self, out_block, point, point_calls):
        """The outputs point by point, each checked finite (kernels with callbacks)."""
        k = self.k
        L = ["    /* outputs */", "    for (i = 0; i < n; ++i) {"]
        args = [f"{p.name}[i]" for p in out_block.params] + self.cb_args(out_block.callbacks)
        args += [f"&{o.name}[i]" for o in k.outputs]
        if point_calls:
            L += _params_lines(f"rc = {point}(", args + ["&msg"], ");", "        ")
            L.append("        if (rc)")
            L.append("            return brushsym_fail_(err, rc, i, msg);")
        else:
            L += _params_lines(f"{point}(", args, ");", "        ")
        for o in k.outputs:
            L.append(f"        if (!isfinite({o.name}[i]))")
            L.append(f"            return brushsym_fail_(err, BRUSHSYM_E_NONFINITE_OUTPUT, i,")
            L.append(f"                                  {c_string(message(_output_text(o)))});")
        L.append("    }")
        return L

    def blocked_outputs(self, out_block, point, pparams, values_fn, vparams, tests, vname):
        """The points in blocks of ``BRUSHSYM_BLOCK_`` (kernels without callbacks): the tests,
        the values, the outputs, their finiteness, each a pass over the block."""
        k = self.k
        argsyms = {a.symbol for a in k.args}
        nv = len(k.values)
        L = wrap("the points in blocks of BRUSHSYM_BLOCK_, in order, each in passes of simple "
                 "loops (which the processor overlaps): the tests, "
                 + ("the values, " if values_fn else "") + "the outputs, their finiteness.  "
                 f"Where a test fails in a block, {vname} over all the points reports the "
                 "first failing test as documented; an output that is not finite is reported "
                 "only if every test passes at every point", "    /* ", "       ", width=96)
        L[-1] += " */"
        L.append("    for (_i0 = 0; _i0 < n; _i0 += BRUSHSYM_BLOCK_) {")
        L.append("        const size_t _i1 = n - _i0 < BRUSHSYM_BLOCK_ ? n : _i0 + BRUSHSYM_BLOCK_;")
        if values_fn:
            L.append(f"        double _v[BRUSHSYM_BLOCK_][{nv}];")
        if tests:
            fname, params, _, _ = tests[0]
            L.append("        int _bad = 0;")
            L.append("        for (i = _i0; i < _i1; ++i)")
            L += _params_lines(f"_bad |= {fname}(", [f"{p.name}[i]" for p in params], ");",
                               "            ")
            L.append("        if (_bad)")
            L += _params_lines(f"return {vname}(", ["n"] + [a.name for a in k.args] + ["err"],
                               ");", "            ")
        if values_fn:
            L.append("        for (i = _i0; i < _i1; ++i)")
            L += _params_lines(f"{values_fn}(", [f"{p.name}[i]" for p in vparams]
                               + ["_v[i - _i0]"], ");", "            ")
            vsyms = {v: j for j, (v, _) in enumerate(k.values)}
            args = [f"{p.name}[i]" if p in argsyms else f"_v[i - _i0][{vsyms[p]}]"
                    for p in pparams]
        else:
            args = [f"{p.name}[i]" for p in out_block.params if p in argsyms]
        args += [f"&{o.name}[i]" for o in k.outputs]
        L.append("        for (i = _i0; i < _i1; ++i)")
        L += _params_lines(f"{point}(", args, ");", "            ")
        M = [f"/* {k.name}: the message of each output's finiteness test, in order */",
             f"static const char *const {k.name}_output_message[] = {{"]
        for j, o in enumerate(k.outputs):
            M.append(f"    {c_string(message(_output_text(o)))}"
                     f"{',' if j < len(k.outputs) - 1 else ''}")
        M.append("};")
        self.functions.append("\n".join(M))
        L.append("        for (i = _i0; i < _i1; ++i) {")
        L += _params_lines("const int _o =", [f"!isfinite({o.name}[i]) ? {j + 1} :" for j, o
                                              in enumerate(k.outputs)] + ["0;"], "",
                           "            ", sep="")
        L.append("            if (_o) {")
        L += _params_lines(f"const int _rc = {vname}(", ["n"] + [a.name for a in k.args]
                           + ["err"], ");", "                ")
        L.append("                return _rc ? _rc : brushsym_fail_(err, BRUSHSYM_E_NONFINITE_OUTPUT, i,")
        L.append(f"                                                  {k.name}_output_message[_o - 1]);")
        L.append("            }")
        L.append("        }")
        L.append("    }")
        return L


#: the source's support code (``runtime/support.c``)
C_SUPPORT = support.support()
#: the tabulated callback of one parameter (e.g. an initial condition given on a grid),
#: declared in the header and defined in the source when a kernel takes a 1-parameter callback
TABLE1_DECL = support.table1_declaration()
TABLE1_SOURCE = support.table1_source()


def render_library(kernels, header: str, hname: str, drivers=("", "")):
    """(header text, source text) of the C library; ``drivers``: the (header, source) texts
    of the quadrature drivers (:mod:`brushsym.codegen.backends.c.quadrature`), declared after
    the kernels and defined after them."""
    guard = hname.upper().replace(".", "_")
    nparams = sorted({len(cb.params) for k in kernels for cb in k.callbacks})
    H = [header.rstrip("\n"), "", f"#ifndef {guard}", f"#define {guard}", "",
         "/*",
         " * IEEE 754 semantics required: the library checks its inputs and outputs for NaN and",
         " * infinities (isfinite), which -ffast-math and -ffinite-math-only let the compiler",
         " * remove; brushsym_numeric.c therefore refuses to compile with them (#error on",
         " * __FAST_MATH__ and __FINITE_MATH_ONLY__). Code calling the library may use any flags.",
         " */", "",
         "#include <stddef.h>", "", "#ifdef __cplusplus", 'extern "C" {', "#endif", "",
         "/** Status codes returned by every function (0: success). */", "enum brushsym_status {"]
    for i, (name, code, text) in enumerate(STATUS):
        H.append(f"    {name} = {code}{',' if i < len(STATUS) - 1 else ''} /**< {text} */")
    H += ["};", "",
          "/** Details of a failure, filled by every function when its err argument is not NULL. */",
          "typedef struct brushsym_error {",
          "    int code;            /**< a brushsym_status code */",
          "    size_t index;        /**< index of the offending point */",
          "    const char *message; /**< static string naming the condition and its equation */",
          "} brushsym_error;", "",
          "/** A static description of a status code (\"unknown status code\" otherwise). */",
          "const char *brushsym_strerror(int code);", ""]
    for p in nparams:
        ps = ", ".join(f"double p{j}" for j in range(p))
        H += ["/**"] + _wrap(f"A user function of {p} parameter{'s' if p > 1 else ''}, writing its "
                             f"results to out[] (as many as the kernel documents; out[] holds NaN "
                             f"on entry, and every value must be written and finite); ctx is "
                             f"the user pointer given with it.", " * ") + [" */",
              f"typedef void (*brushsym_callback{p})({ps}, double *out, void *ctx);", ""]
    if 1 in nparams:
        H += TABLE1_DECL
    used = used_helpers([e for k in kernels for e in k.exprs])
    includes = ["#include <math.h>", "#include <stddef.h>"]
    if needs_complex_h(used):
        includes.insert(0, "#include <complex.h>")
    C = [header.rstrip("\n"), "", f'#include "{hname}"', "", *includes,
         "", "#ifndef NAN", '#error "brushsym_numeric.c needs the C99 NAN of <math.h> (quiet NaNs)"',
         "#endif",
         "#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)",
         '#error "brushsym_numeric.c needs IEEE NaN and infinities: do not compile it with -ffast-math or '
         '-ffinite-math-only (they remove its checks of non-finite values)"',
         "#endif", "", f"#define BRUSHSYM_PI {PI_LITERAL}", C_SUPPORT.strip("\n"), ""]
    if used:
        C += ["/* " + "-" * 72 + " */", "/* special functions (brushsym.symbolic.special) */",
              "/* " + "-" * 72 + " */", "", support.source(used), ""]
    C += ["const char *brushsym_strerror(int code)", "{", "    switch (code) {"]
    for name, code, text in STATUS:
        C += [f"    case {name}:", f"        return {c_string(text)};"]
    C += ["    default:", '        return "unknown status code";', "    }", "}"]
    if 1 in nparams:
        C += [""] + TABLE1_SOURCE
    for k in kernels:
        kp = CKernelPrinter(k)
        body = kp.render()
        H += kp.doc()
        H += [ln if i < len(kp.signature()) - 1 else ln + ";" for i, ln in enumerate(kp.signature())]
        H.append("")
        C += ["", "/* " + "-" * 72 + " */", f"/* {k.name} */", "/* " + "-" * 72 + " */", "", body]
    if drivers[0]:
        H += drivers[0][:-1].split("\n")
    H += ["#ifdef __cplusplus", "}", "#endif", "", f"#endif /* {guard} */"]
    return "\n".join(H) + "\n", "\n".join(C) + "\n" + drivers[1]
