"""Backend-neutral lowering of a :class:`~brushsym.codegen.spec.KernelSpec`.

The NumPy and C printers share this intermediate representation, so that
both backends evaluate exactly the same expressions, in the same order, with
the same temporaries:

* the argument symbols are replaced by plain (assumption-free) symbols named
  after the arguments, since the generated code takes any double;
* square roots of sums of squares become :class:`~brushsym.codegen.printing.Hypot`
  (:func:`~brushsym.codegen.printing.rewrite_hypot`), before :func:`sympy.cse`
  could split the squares into temporaries; ``sympy.sinc`` becomes
  :class:`brushsym.symbolic.special.Sinc`, and every ``Sinc(z)``
  :class:`~brushsym.codegen.printing.SinOver` ``(z, sin(z))``
  (:func:`~brushsym.codegen.printing.rewrite_sinc`), so that :func:`sympy.cse`
  shares the sine with a ``sin(z)`` of the expressions;
* the outputs and conditions must be real: a complex value (of
  :class:`brushsym.symbolic.special.Ediv`) may only be combined by the operations of
  :func:`~brushsym.codegen.printing.complex_misuse` and must end under ``re``,
  ``im`` or ``Abs``; :func:`sympy.cse` then keeps an application of ``Ediv``
  used twice (``re`` and ``im`` of it) as one complex temporary;
* every distinct application ``f(e1, ..., ek)`` of a callback function is an
  :class:`App`; its value is a result symbol (``_ic0_0``, ``_ic0_1``, ...);
* a :class:`~brushsym.codegen.spec.Value` of the spec that is a ``Piecewise`` is
  computed once per point, before the outputs, into ``_v<i>`` (its branches fill
  its slot), and the outputs use that symbol (other values are substituted);
* every condition and the outputs become :class:`Block` objects: a list of
  statements (:class:`Temp` from :func:`sympy.cse`, :class:`Call` of a
  callback, :class:`Branch` of a ``Piecewise``) and the result expressions.

``Piecewise`` expressions are folded to the top (:func:`sympy.piecewise_fold`)
and split into a two-way :class:`Branch` per condition: the first branch is
evaluated where its condition holds, the rest (recursively) on the remaining
points only.  An expression that already is a ``Piecewise`` is not folded
further: a ``Piecewise`` inside one of its branches becomes a branch nested in
that branch, so that its conditions are evaluated on the points of the
enclosing branch only (folding would join them to the enclosing condition, to
be evaluated, by NumPy, on every point, also where they are undefined).  Outputs sharing the same first condition share the branch.
Callback applications appearing in a branch are evaluated inside it, so on
its points only; applications appearing in conditions, or already computed
in an enclosing scope, are computed once and passed down.
"""

from __future__ import annotations

import dataclasses
import keyword

import sympy as sp
from sympy.core.function import AppliedUndef

from brushsym.symbolic import special

from . import dag
from .printing import complex_misuse, is_complex, rewrite_hypot, rewrite_sinc
from .spec import Condition, KernelSpec


class GeneratorError(Exception):
    """The spec cannot be turned into code (bad names, unknown symbols, ...)."""


# names the generated code uses itself (C wrapper locals, Python helpers)
RESERVED = {"n", "i", "t", "at", "bad", "rc", "msg", "err", "numpy", "math", "InputError"}  # and the printers' locals
C_KEYWORDS = set("""auto break case char const continue default do double else enum extern
float for goto if inline int long register restrict return short signed sizeof static struct
switch typedef union unsigned void volatile while _Bool _Complex _Imaginary
I complex imaginary""".split())  # and the macros of <complex.h>


@dataclasses.dataclass
class App:
    """A distinct application of a callback: ``callback(*args)``."""

    number: int  # kernel-wide, names the results: _<callback><number>_<j>
    cb_index: int
    callback: object  # spec.Callback
    args: tuple  # expressions (plain symbols; inner applications replaced)
    results: tuple  # one symbol per function of the callback
    text: str  # e.g. "ic(s + x, y)"
    func_texts: tuple  # e.g. ("U_x0(s + x, y)", "U_y0(s + x, y)")
    arg_texts: tuple = ()  # e.g. ("s + x", "y"): the arguments, in the kernel's names

    @property
    def name(self):
        return f"_{self.callback.name}{self.number}"


@dataclasses.dataclass
class Temp:
    symbol: sp.Symbol
    expr: sp.Basic


@dataclasses.dataclass
class Call:
    app: App


@dataclasses.dataclass
class Branch:
    """``slots`` of the enclosing block take ``then.results`` where ``cond``
    holds and ``other.results`` elsewhere."""

    number: int  # kernel-wide (names the mask _m<number>)
    cond: sp.Basic
    text: str  # the condition as written in the spec
    then: "Block"
    other: "Block"
    slots: list


@dataclasses.dataclass
class Block:
    number: int  # kernel-wide (names the Python helper)
    stmts: list
    results: list  # per slot: an expression, or None when a Branch fills it
    params: list = dataclasses.field(default_factory=list)  # symbols used from outside
    callbacks: list = dataclasses.field(default_factory=list)  # cb indices called inside

    @property
    def has_branch(self):
        return any(isinstance(s, Branch) for s in self.stmts)

    def calls(self):
        """Every application called in this block or below."""
        out = []
        for st in self.stmts:
            if isinstance(st, Call):
                out.append(st.app)
            elif isinstance(st, Branch):
                out += st.then.calls() + st.other.calls()
        return out


@dataclasses.dataclass
class Check:
    """A validated condition: ``block.results[0]`` must be true everywhere."""

    index: int
    text: str
    equation: str | None
    block: Block
    values: list  # (label, symbol) shown in error messages
    implied: bool = False  # added from a symbol assumption


@dataclasses.dataclass
class ArgInfo:
    symbol: sp.Symbol  # plain symbol named after the argument
    name: str
    doc: str
    unit: str
    original: sp.Symbol


@dataclasses.dataclass
class OutInfo:
    name: str
    doc: str
    unit: str
    expr: sp.Basic  # plain symbols, Piecewise folded, callbacks as applications


@dataclasses.dataclass
class Kernel:
    spec: KernelSpec
    name: str
    claim_id: str | None
    module: str | None
    args: list
    outputs: list
    callbacks: list  # spec.Callback
    checks: list  # Check, in order
    apps: list  # every App, kernel-wide
    exprs: list = dataclasses.field(default_factory=list)  # outputs and conditions, as lowered
    values: list = dataclasses.field(default_factory=list)  # (plain symbol _v<i>, expr), in order

    def lower_outputs(self, available):
        """The values and the outputs as a Block (its results: one slot per value, filled by
        its branches, then one per output); ``available`` maps application keys already
        computed in the enclosing scope to their App (NumPy: those computed by the checks;
        C: none, the checks run in separate loops)."""
        low = self._lowerer
        low.ntemp, low.nblock, low.nbranch = self._counters  # same names in both backends
        return low.block([e for _, e in self.values] + [o.expr for o in self.outputs], dict(available),
                         defined_here={s for s, _ in self.values})

    def check_apps(self):
        """Apps computed by the checks, in order (key -> App)."""
        out = {}
        for c in self.checks:
            for app in c.block.calls():
                out[_key(app)] = app
        return out


def _key(app):
    return (app.cb_index, app.args)


def is_true(expr):
    return expr is True or expr == sp.true


class _Lowerer:
    def __init__(self, kernel: Kernel, funcs):
        self.k = kernel
        self.funcs = funcs  # undefined function class -> (cb_index, j)
        self.apps = {}  # key -> App
        self.ntemp = 0
        self.nblock = 0
        self.nbranch = 0
        self.argsyms = [a.symbol for a in kernel.args]

    # -- callback applications ------------------------------------------------
    def replace_apps(self, expr, local, available, _memo=None):
        """Replace callback applications (innermost first) by result symbols;
        applications not in ``available`` are appended to ``local``.  Each distinct
        subexpression is visited once (``_memo``, for one ``local`` and ``available``)."""
        memo = {} if _memo is None else _memo
        try:
            return memo[expr]
        except (KeyError, TypeError):
            pass
        out = self._replace_apps(expr, local, available, memo)
        memo[expr] = out
        return out

    def _replace_apps(self, expr, local, available, memo):
        if isinstance(expr, AppliedUndef) and expr.func in self.funcs:
            args = tuple(self.replace_apps(a, local, available, memo) for a in expr.args)
            cbi, j = self.funcs[expr.func]
            cb = self.k.callbacks[cbi]
            if len(args) != len(cb.params):
                raise GeneratorError(f"{self.k.name}: {expr} applies callback {cb.name!r} to "
                                     f"{len(args)} arguments, it takes {len(cb.params)}")
            key = (cbi, args)
            app = self.apps.get(key)
            if app is None:
                number = len([a for a in self.apps.values() if a.cb_index == cbi])
                name = f"_{cb.name}{number}"
                results = tuple(sp.Symbol(f"{name}_{i}") for i in range(len(cb.functions)))
                # texts from the arguments as written (inner applications included)
                arg_texts = tuple(sp.sstr(a) for a in expr.args)
                argtext = ", ".join(arg_texts)
                app = App(number, cbi, cb, args, results, f"{cb.name}({argtext})",
                          tuple(f"{f.__name__}({argtext})" for f in cb.functions), arg_texts)
                self.apps[key] = app
                self.k.apps.append(app)
            if key not in available and all(_key(a) != key for a in local):
                local.append(app)
            return app.results[j]
        if isinstance(expr, AppliedUndef):
            raise GeneratorError(f"{self.k.name}: {expr} applies an undefined function that is "
                                 f"not a callback of the kernel")
        if not expr.args:
            return expr
        new = [self.replace_apps(a, local, available, memo) for a in expr.args]
        if all(n is o for n, o in zip(new, expr.args)):
            return expr
        return expr.func(*new)

    # -- common subexpressions and scheduling ---------------------------------
    def cse(self, exprs):
        if not exprs:
            return [], []
        gen = sp.numbered_symbols("_t", start=self.ntemp)
        repl, reduced = sp.cse(list(exprs), symbols=gen, order="canonical")
        for sym, _ in repl:
            self.ntemp = max(self.ntemp, int(sym.name[2:]) + 1)
        return repl, reduced

    def block(self, targets, available, defined_here=()):
        """Lower ``targets`` (expressions of the args) evaluated on one point set;
        ``defined_here``: symbols of values that branches of this block assign."""
        number = self.nblock
        self.nblock += 1
        direct, groups = _split_targets(targets)
        local = []
        d_red = {i: self.replace_apps(e, local, available) for i, e in direct.items()}
        conds = list(groups)
        c_red = [self.replace_apps(c, local, available) for c in conds]
        # applications first (their arguments), then conditions, then direct results
        app_args = [a for app in local for a in app.args]
        items = app_args + c_red + [d_red[i] for i in sorted(d_red)]
        repl, reduced = self.cse(items)
        na, nc = len(app_args), len(c_red)
        red_app_args, red_conds, red_direct = reduced[:na], reduced[na:na + nc], reduced[na + nc:]
        stmts, need = _scheduler(repl, local, red_app_args)
        # every application of this level is called even if cse made its use disappear
        for app in local:
            need(app.results[0])
        here = dict(available)
        for app in local:
            here[_key(app)] = app
        results = [None] * len(targets)
        for c, cr in zip(conds, red_conds):
            need(cr)
            stmts.append(self.branch(c, cr, groups[c], here))
        for i, r in zip(sorted(d_red), red_direct):
            need(r)
            results[i] = r
        blk = Block(number, stmts, results)
        self.set_params(blk, defined_here)
        return blk

    def branch(self, cond, reduced_cond, members, here) -> Branch:
        """The branch on ``cond`` of the targets ``members`` (index, then, otherwise)."""
        num = self.nbranch
        self.nbranch += 1
        then = self.block([e for _, e, _ in members], here)
        other = self.block([o for _, _, o in members], here)
        return Branch(num, reduced_cond, sp.sstr(cond), then, other, [i for i, _, _ in members])

    def set_params(self, blk, defined_here):
        """Set ``blk.params`` (the symbols used in the block or below and not defined there:
        arguments, then callback results) and ``blk.callbacks``."""
        defined, used = set(), set()
        cbs = set()
        for st in blk.stmts:
            if isinstance(st, Temp):
                used |= st.expr.free_symbols
                defined.add(st.symbol)
            elif isinstance(st, Call):
                for a in st.app.args:
                    used |= a.free_symbols
                defined |= set(st.app.results)
                cbs.add(st.app.cb_index)
            else:
                used |= st.cond.free_symbols
                used |= set(st.then.params) | set(st.other.params)
                cbs |= set(st.then.callbacks) | set(st.other.callbacks)
        for r in blk.results:
            if r is not None:
                used |= r.free_symbols
        free = used - defined - set(defined_here)
        argset = {s: i for i, s in enumerate(self.argsyms)}
        appsyms = {r: (a.number, a.cb_index, j) for a in self.apps.values()
                   for j, r in enumerate(a.results)}
        unknown = [s for s in free if s not in argset and s not in appsyms]
        if unknown:
            raise GeneratorError(f"{self.k.name}: symbols {sorted(map(str, unknown))} are not "
                                 f"arguments of the kernel")
        blk.params = sorted(free, key=lambda s: (0, argset[s]) if s in argset
                            else (1,) + appsyms[s][1::-1] + (appsyms[s][2],))
        blk.callbacks = sorted(cbs)


def _split_targets(targets):
    """``(direct, groups)``: the targets that are not ``Piecewise`` (index -> expression) and
    the ``Piecewise`` ones grouped by their first condition (condition -> list of (index,
    expression where it holds, expression otherwise))."""
    direct, groups = {}, {}
    for i, t in enumerate(targets):
        if t.has(sp.Piecewise) and not isinstance(t, sp.Piecewise):
            t = sp.piecewise_fold(t)
        if isinstance(t, sp.Piecewise):
            e0, c0 = t.args[0]
            rest = t.args[1:]
            if not rest:
                other = sp.nan  # undefined outside: caught by the finiteness checks
            else:
                other = sp.Piecewise(*rest) if not is_true(rest[0].cond) else rest[0].expr
            groups.setdefault(c0, []).append((i, e0, other))
        else:
            direct[i] = t
    return direct, groups


def _scheduler(repl, local, red_app_args):
    """``(stmts, need)``: the statement list of a block and the function appending to it, in
    dependency order, the temporaries (``repl``, from cse) and calls (of the applications
    ``local``, with their reduced arguments) an expression needs, each once."""
    temps = dict(repl)
    order = {sym: i for i, (sym, _) in enumerate(repl)}
    app_of = {}
    pos = 0
    local_args = {}
    for app in local:
        local_args[app.name] = red_app_args[pos:pos + len(app.args)]
        pos += len(app.args)
        for r in app.results:
            app_of[r] = app
    stmts, done = [], set()

    def need(expr):
        syms = sorted(expr.free_symbols, key=lambda s: (order.get(s, -1), s.name))
        for sym in syms:
            if sym in done:
                continue
            if sym in temps:
                need(temps[sym])
                done.add(sym)
                stmts.append(Temp(sym, temps[sym]))
            elif sym in app_of:
                app = app_of[sym]
                for a in local_args[app.name]:
                    need(a)
                for r in app.results:
                    done.add(r)
                stmts.append(Call(dataclasses.replace(app, args=tuple(local_args[app.name]))))

    return stmts, need


def lower(spec: KernelSpec, module=None) -> Kernel:
    """Lower a spec: check names, map symbols, build the checks."""
    name = spec.name
    _check_names(spec)
    args = [ArgInfo(sp.Symbol(a.name), a.name, a.doc, a.unit, a.symbol) for a in spec.args]
    symmap = {a.original: a.symbol for a in args}
    if len(symmap) != len(args):
        raise GeneratorError(f"{name}: two arguments share a symbol")
    funcs = {}
    for i, cb in enumerate(spec.callbacks):
        for j, f in enumerate(cb.functions):
            funcs[f] = (i, j)
    plain = _Plain(name, symmap)
    values, vmap = _lower_values(spec, plain)
    outputs = _lower_outputs(spec, values, vmap, plain)
    k = Kernel(spec, name, spec.claim_id, module, args, outputs, list(spec.callbacks), [], [])
    k.values = values
    low = _Lowerer(k, funcs)
    k._lowerer = low
    stated = _stated_conditions(spec, plain)
    conds = _implied_conditions(args, stated) + stated
    k.exprs = [e for _, e in values] + [o.expr for o in outputs] + [e for e, *_ in conds]
    _build_checks(k, low, conds, symmap, args)
    k._counters = (low.ntemp, low.nblock, low.nbranch)
    return k


def _check_names(spec):
    """The kernel's name and those of its arguments, outputs and callbacks are identifiers,
    not reserved in either backend, used once."""
    name = spec.name
    if not name or not name.isidentifier() or keyword.iskeyword(name):
        raise GeneratorError(f"bad kernel name {name!r}")
    names = [a.name for a in spec.args] + [o.name for o in spec.outputs]
    names += [c.name for c in spec.callbacks] + [f"{c.name}_ctx" for c in spec.callbacks]
    for nm in names:
        if (not nm.isidentifier() or keyword.iskeyword(nm) or nm.startswith("_")
                or nm in RESERVED or nm in C_KEYWORDS):
            raise GeneratorError(f"{name}: {nm!r} cannot name an argument, output or callback")
    dup = {nm for nm in names if names.count(nm) > 1}
    if dup:
        raise GeneratorError(f"{name}: names {sorted(dup)} are used twice")


class _Plain:
    """An expression of the spec in the plain argument symbols, in the forms the printers
    know (boolean if-then-else as logic, sinc as :class:`special.Sinc`, hypot), refused if it
    misuses a complex value."""

    def __init__(self, name, symmap):
        self.name, self.symmap = name, symmap

    def __call__(self, e, what):
        name = self.name
        e = dag.xreplace(sp.sympify(e), self.symmap)
        if dag.has(e, sp.ITE):  # a boolean if-then-else (in conditions) as plain logic
            e = dag.transform(e, lambda n: sp.Or(sp.And(n.args[0], n.args[1]),
                                                 sp.And(sp.Not(n.args[0]), n.args[2]))
                              if isinstance(n, sp.ITE) else n)
        if dag.has(e, sp.sinc):
            e = e.replace(sp.sinc, special.Sinc)
        e = rewrite_hypot(e)
        bad = complex_misuse(e)
        if bad is not None:
            raise GeneratorError(f"{name}: {what} applies {type(bad).__name__} to a complex value "
                                 f"in {sp.sstr(bad)}; complex values (of Ediv) may only be added, "
                                 f"multiplied, raised to integer powers and taken re, im, Abs or "
                                 f"conjugate of")
        if is_complex(e):
            raise GeneratorError(f"{name}: {what} is complex-valued; take sympy.re or sympy.im "
                                 f"of the Ediv applications")
        return rewrite_sinc(e)


def _lower_values(spec, plain):
    """The values: Piecewise ones are computed once (symbols ``_v<i>``, returned in order),
    others substituted (``vmap``: value symbol -> its symbol or expression)."""
    values, vmap = [], {}
    for v in spec.values:
        e = dag.xreplace(sp.sympify(v.expr), vmap)
        if isinstance(e, sp.Piecewise):
            sym = sp.Symbol(f"_v{len(values)}")
            values.append((sym, plain(e, f"value {v.symbol}")))
            vmap[v.symbol] = sym
        else:
            vmap[v.symbol] = e
    return values, vmap


def _lower_outputs(spec, values, vmap, plain):
    outputs = []
    for o in spec.outputs:
        if not o.name.isidentifier():
            raise GeneratorError(f"{spec.name}: bad output name {o.name!r}")
        e = dag.xreplace(sp.sympify(o.expr), vmap)
        if isinstance(e, sp.Piecewise) and e.free_symbols & {s for s, _ in values}:
            raise GeneratorError(f"{spec.name}: output {o.name} is a Piecewise using a value; write "
                                 f"it as one expression in the value")
        outputs.append(OutInfo(o.name, o.doc, o.unit, plain(e, f"output {o.name}")))
    return outputs


def _stated_conditions(spec, plain):
    """The spec's conditions, in order, as ``(expr, text, equation, implied=False)``."""
    conds = []
    for c in spec.conditions:
        e = c.expr
        if is_true(e) or e is False or e == sp.false:
            raise GeneratorError(
                f"{spec.name}: condition {c.text!r} evaluated to {e} (from the symbols' assumptions); "
                f"write it unevaluated, e.g. sympy.Gt(a, 0, evaluate=False), so that the "
                f"generated code checks it")
        e = plain(e, f"condition {c.text!r}")
        conds.append((e, c.text, c.equation, False))
    return conds


def _implied_conditions(args, stated):
    """The conditions the assumptions of the argument symbols imply and ``stated`` does not
    state (checked before the stated ones)."""
    exprs = {e for e, *_ in stated}
    implied = []
    for a in args:
        sym = a.symbol
        if a.original.is_positive:
            rel, txt = sp.Gt(sym, 0, evaluate=False), f"{a.name} > 0"
        elif a.original.is_nonnegative:
            rel, txt = sp.Ge(sym, 0, evaluate=False), f"{a.name} >= 0"
        else:
            continue
        covered = any(_implies_sign(e, sym, a.original) for e in exprs)
        if not covered:
            implied.append((rel, f"{txt} ({a.doc}; assumed by the derivation)", None, True))
    return implied


def _build_checks(k, low, conds, symmap, args):
    """One :class:`Check` a condition, in order; the callback applications a check computes
    are available to the later ones."""
    available = {}
    for idx, (e, text, eq, imp) in enumerate(conds):
        blk = low.block([e], available)
        for app in blk.calls():
            available[_key(app)] = app
        values = [(s.name, s) for s in sorted(
            (e.free_symbols & set(symmap.values())), key=[a.symbol for a in args].index)]
        k.checks.append(Check(idx, text, eq, blk, values, imp))


def _implies_sign(e, sym, original):
    """Whether condition ``e`` states the sign of ``sym`` (``sym > 0``, ``sym >= 0``...)."""
    rels = e.args if isinstance(e, sp.And) else (e,)
    for r in rels:
        if isinstance(r, sp.core.relational.Relational):
            lhs, rhs = r.lhs, r.rhs
            if isinstance(r, (sp.StrictGreaterThan, sp.GreaterThan)) and lhs == sym and rhs == 0:
                if isinstance(r, sp.StrictGreaterThan) or not original.is_positive:
                    return True
            if isinstance(r, (sp.StrictLessThan, sp.LessThan)) and rhs == sym and lhs == 0:
                if isinstance(r, sp.StrictLessThan) or not original.is_positive:
                    return True
    return False
