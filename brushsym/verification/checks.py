"""The kinds of check a claim can carry.

Each check states how it shows what it shows (:class:`Method`):

``exact symbolic``
    a residual that SymPy reduces to the exact zero (never ``Expr.equals``,
    which may decide by random numerical evaluation);
``high-precision numeric``
    a residual evaluated with mpmath at ``dps`` digits on ``n`` seeded random
    points; the result reports ``n``, the precision and the worst residual.
    It is evidence, not a proof, and is never reported as one;
``counterexample``
    a point at which a stated identity or inequality fails, evaluated exactly
    (rational point) and at high precision, after the point has been shown,
    exactly, to satisfy the premises of the statement it refutes (a point
    outside the hypotheses refutes nothing: the check fails).

A case analysis is shown complete by :class:`CasesCover` (exact symbolic): the
hypothesis implies the union of the cases' conditions.

Inequalities that follow from hypotheses are shown by a *certificate*
(:class:`Certificate`, exact symbolic): the gap of the conclusion equals a
combination of the hypotheses with multipliers whose signs SymPy decides,
plus a remainder of decided sign, identically.

Every kind has a test feeding it a deliberately wrong formula and seeing it
fail (``tests/verification/test_checks.py``).
"""

from __future__ import annotations

import dataclasses
import enum
import time
from typing import Any, Callable

import mpmath
import numpy as np
import sympy as sp

from brushsym.symbolic import special


class Method(str, enum.Enum):
    EXACT = "exact symbolic"
    NUMERIC = "high-precision numeric"
    COUNTEREXAMPLE = "counterexample"


@dataclasses.dataclass
class CheckResult:
    name: str
    method: Method
    ok: bool
    status: str  # "proved" | "confirmed numerically" | "refuted" | "FAILED" | "ERROR"
    detail: str
    seconds: float = 0.0
    data: dict = dataclasses.field(default_factory=dict)

    def as_dict(self):
        d = dataclasses.asdict(self)
        d["method"] = self.method.value
        return d


def _resolve(value):
    return value() if callable(value) and not isinstance(value, sp.Basic) else value


def _entries(expr):
    expr = sp.sympify(expr) if not isinstance(expr, sp.MatrixBase) else expr
    if isinstance(expr, sp.MatrixBase):
        return list(expr)
    return [expr]


_STRATEGIES = (
    ("as is", lambda e: e),
    ("expand", sp.expand),
    ("cancel", lambda e: sp.cancel(sp.together(e))),
    ("trigsimp", lambda e: sp.trigsimp(sp.expand(e))),
    ("simplify", sp.simplify),
)


def reduce_to_zero(expr, extra_strategies=(), strategies=None, doit=True):
    """Try to reduce ``expr`` to the exact zero.

    Returns ``(True, strategy_name)`` or ``(False, remaining_expression)``.
    Only structural zero counts: a strategy succeeds when its result *is*
    ``sympy.S.Zero``; a strategy whose result is a nonzero number (``sympy.Number``)
    refutes the residual at once, without trying the costlier strategies after it (a
    mutated identity must fail, not run for minutes).  ``strategies`` replaces the default list (name,
    function) pairs; ``extra_strategies`` are tried after them.  ``doit=False``
    keeps unevaluated integrals as they are (SymPy would otherwise try to
    integrate integrands holding arbitrary functions).
    """
    e = sp.sympify(expr)
    e = e.doit() if doit else e
    last = e
    base = _STRATEGIES if strategies is None else strategies
    for name, f in tuple(base) + tuple(extra_strategies):
        r = f(e)
        if r == 0:
            return True, name
        if isinstance(r, sp.Number):
            # an equivalent form that is a nonzero number: the residual is refuted, and the
            # remaining (costlier) strategies cannot change that
            return False, r
        last = r
    return False, last


class Check:
    """Base class: subclasses implement :meth:`_run` returning ``(ok, status, detail, data)``."""

    method: Method = Method.EXACT

    def __init__(self, name: str, note: str = ""):
        self.name = name
        self.note = note

    def run(self) -> CheckResult:
        t0 = time.perf_counter()
        try:
            ok, status, detail, data = self._run()
        except Exception as exc:  # a check that crashes has not shown anything
            ok, status, detail, data = False, "ERROR", f"{type(exc).__name__}: {exc}", {}
        return CheckResult(self.name, self.method, ok, status, detail,
                           time.perf_counter() - t0, data)

    def _run(self):  # pragma: no cover - abstract
        raise NotImplementedError


class ExactZero(Check):
    """The residual (an expression or a matrix, or a callable returning one)
    reduces to the exact zero.  ``given`` is a list of ``(old, new)``
    substitutions stating hypotheses (e.g. the IC vanishing on the leading
    edge), applied before reducing and named in the report."""

    method = Method.EXACT

    def __init__(self, name, residual, given=(), note="", extra_strategies=(), strategies=None,
                 doit=True):
        super().__init__(name, note)
        self.residual = residual
        self.given = tuple(given)
        self.extra_strategies = tuple(extra_strategies)
        self.strategies = strategies
        self.doit = doit

    def _run(self):
        res = _resolve(self.residual)
        used = set()
        for i, e in enumerate(_entries(res)):
            for old, new in self.given:
                e = e.subs(old, new)
            ok, how = reduce_to_zero(e, self.extra_strategies, self.strategies, self.doit)
            if not ok:
                return (False, "FAILED",
                        f"entry {i} of the residual does not reduce to 0: {sp.sstr(how)[:400]}",
                        {"residual": sp.sstr(how)})
            used.add(how)
        hyp = ""
        if self.given:
            hyp = "; given " + ", ".join(f"{sp.sstr(o)} = {sp.sstr(n)}" for o, n in self.given)
        return True, "proved", "residual reduces to 0 (" + ", ".join(sorted(used)) + ")" + hyp, {}


class ExactEqual(ExactZero):
    """``lhs - rhs`` reduces to the exact zero."""

    def __init__(self, name, lhs, rhs, given=(), note="", extra_strategies=(), strategies=None):
        super().__init__(name, lambda: _resolve(lhs) - _resolve(rhs), given, note,
                         extra_strategies, strategies)


class ExactLimit(Check):
    """``limit(expr, var, point, dir) == expected`` exactly."""

    method = Method.EXACT

    def __init__(self, name, expr, var, point, expected, dir="+-", note=""):
        super().__init__(name, note)
        self.expr, self.var, self.point, self.expected, self.dir = expr, var, point, expected, dir

    def _run(self):
        expr = _resolve(self.expr)
        expected = _resolve(self.expected)
        if isinstance(expr, sp.MatrixBase):
            lim = expr.applyfunc(lambda e: sp.limit(e, self.var, self.point, self.dir))
        else:
            lim = sp.limit(expr, self.var, self.point, self.dir)
        for i, e in enumerate(_entries(lim - expected)):
            ok, how = reduce_to_zero(e)
            if not ok:
                return (False, "FAILED",
                        f"limit {self.var} -> {self.point}: entry {i} differs by {sp.sstr(how)[:300]}",
                        {})
        return True, "proved", f"limit {self.var} -> {self.point} equals the expected value", {}


class ExactSign(Check):
    """SymPy's assumptions decide the sign of every entry of ``expr``:
    ``expr.is_<sign>`` is ``True`` for ``sign`` in ``positive``, ``negative``,
    ``nonnegative``, ``nonpositive``, ``zero``, ``nonzero``.  Undecided counts as
    failed: only a decision is a proof."""

    method = Method.EXACT
    SIGNS = ("positive", "negative", "nonnegative", "nonpositive", "zero", "nonzero")

    def __init__(self, name, expr, sign, note=""):
        super().__init__(name, note)
        if sign not in self.SIGNS:
            raise ValueError(f"sign must be one of {self.SIGNS}")
        self.expr, self.sign = expr, sign

    #: sign of a quotient from the signs of numerator n and denominator d
    _QUOTIENT = {"positive": (("positive", "positive"), ("negative", "negative")),
                 "negative": (("negative", "positive"), ("positive", "negative")),
                 "nonnegative": (("nonnegative", "positive"), ("nonpositive", "negative")),
                 "nonpositive": (("nonpositive", "positive"), ("nonnegative", "negative"))}

    def _decide(self, e):
        """``True``/``False``/``None``: the sign of ``e`` as written, simplified,
        expanded, or from the expanded numerator and denominator."""
        e = sp.sympify(e).doit()
        for form in (e, sp.simplify(e), sp.expand(e)):
            v = getattr(form, f"is_{self.sign}")
            if v is not None:
                return v, form
        n, d = sp.fraction(sp.together(e))
        n, d = sp.expand(n), sp.expand(d)
        for sn, sd in self._QUOTIENT.get(self.sign, ()):
            if getattr(n, f"is_{sn}") is True and getattr(d, f"is_{sd}") is True:
                return True, n / d
        return None, e

    def _run(self):
        for i, e in enumerate(_entries(_resolve(self.expr))):
            decided, form = self._decide(e)
            if decided is not True:
                what = "undecided" if decided is None else "false"
                return (False, "FAILED", f"entry {i}: {sp.sstr(form)[:300]} is {self.sign}: {what}",
                        {})
        return True, "proved", f"{self.sign}, decided by SymPy's assumptions", {}


def decide_sign(e, sign):
    """``(True/False/None, form)``: the sign of ``e`` decided by SymPy's assumptions
    as written, simplified, expanded, or from its expanded numerator and denominator
    (the decision procedure of :class:`ExactSign`)."""
    return ExactSign("", 0, sign)._decide(e)


@dataclasses.dataclass
class Hypothesis:
    """A hypothesis ``expr > 0`` (``strict``) or ``expr >= 0`` of a :class:`Certificate`."""

    label: str
    expr: Any
    strict: bool = False

    def text(self):
        return f"{sp.sstr(self.expr)} {'>' if self.strict else '>='} 0"


class Certificate(Check):
    """An implication by a linear certificate (exact symbolic).

    The conclusion ``gap > 0`` (``strict=True``) or ``gap >= 0`` follows from the
    hypotheses ``h_i > 0`` / ``h_i >= 0`` (:class:`Hypothesis`) because

    .. math:: \\text{gap} = \\sum_i \\lambda_i h_i + r

    holds identically (the difference reduces to the exact zero), every
    multiplier :math:`\\lambda_i` is decided ``nonnegative`` by SymPy's
    assumptions, and the remainder :math:`r` (computed, not given) is decided
    ``nonnegative``.  The conclusion is strict when :math:`r` is decided
    ``positive`` or a strict hypothesis has a multiplier decided ``positive``.
    ``given`` substitutions (e.g. :math:`q_z(0) = 0`) are applied to the gap,
    the hypotheses and the multipliers first and are named in the report.
    Undecided signs fail: only a decision is a proof.
    """

    method = Method.EXACT

    def __init__(self, name, gap, hypotheses, multipliers, strict=True, given=(), note=""):
        super().__init__(name, note)
        self.gap, self.hypotheses, self.multipliers = gap, list(hypotheses), dict(multipliers)
        self.strict, self.given = strict, tuple(given)

    def _sub(self, e):
        e = sp.sympify(_resolve(e))
        for old, new in self.given:
            e = e.subs(old, new)
        return e

    def _run(self):
        hyps = {h.label: h for h in self.hypotheses}
        unknown = set(self.multipliers) - set(hyps)
        if unknown:
            raise ValueError(f"multipliers for unknown hypotheses {sorted(unknown)}")
        gap = self._sub(self.gap)
        combo = sum((self._sub(lam) * self._sub(hyps[lab].expr) for lab, lam in self.multipliers.items()),
                    sp.S.Zero)
        r = sp.expand(gap - combo)
        if r != 0:
            r = sp.factor(sp.cancel(sp.together(r)))
        parts, strict_by = [], None
        for lab, lam in self.multipliers.items():
            lam = self._sub(lam)
            ok, form = decide_sign(lam, "nonnegative")
            if ok is not True:
                what = "undecided" if ok is None else "false"
                return (False, "FAILED", f"multiplier of {lab!r}: {sp.sstr(form)[:200]} >= 0 is {what}",
                        {})
            if hyps[lab].strict and strict_by is None and decide_sign(lam, "positive")[0] is True:
                strict_by = f"hypothesis {lab!r} with positive multiplier"
            parts.append(f"({sp.sstr(lam)})*[{lab}]")
        if r != 0:
            ok, form = decide_sign(r, "nonnegative")
            if ok is not True:
                what = "undecided" if ok is None else "false"
                return (False, "FAILED", f"remainder {sp.sstr(form)[:300]} >= 0 is {what}",
                        {"remainder": sp.sstr(r)})
            if strict_by is None and decide_sign(r, "positive")[0] is True:
                strict_by = "positive remainder"
            parts.append(f"remainder {sp.sstr(r)}")
        if self.strict and strict_by is None:
            return (False, "FAILED", "the certificate proves gap >= 0 but not gap > 0: no strict "
                    "hypothesis with a positive multiplier and no positive remainder", {})
        rel = "> 0" if self.strict else ">= 0"
        detail = f"gap {rel}: gap = " + " + ".join(parts or ["0"]) + " identically; signs decided by SymPy's assumptions"
        if self.strict:
            detail += f"; strict by {strict_by}"
        if self.given:
            detail += "; given " + ", ".join(f"{sp.sstr(o)} = {sp.sstr(n)}" for o, n in self.given)
        return True, "proved", detail, {"remainder": sp.sstr(r)}


def _has_float(expr):
    return any(isinstance(a, sp.Float) for a in sp.sympify(expr).atoms(sp.Number))


def _evaluator(expr, symbols):
    """An mpmath evaluator of ``expr`` keeping full precision.

    ``lambdify`` would silently round SymPy Floats to double (SymPy issues
    8818, 16464), so expressions holding Floats are evaluated by ``evalf``.
    The special functions of :mod:`brushsym.symbolic.special` evaluate through their
    mpmath implementations in both cases (``evalf``; the namespace
    :data:`~brushsym.symbolic.special.MPMATH_NAMESPACE` of ``lambdify``), at the
    working precision, removable singularities included."""
    if isinstance(expr, sp.MatrixBase):
        entries = list(expr)
    else:
        entries = [sp.sympify(expr)]
    if any(_has_float(e) for e in entries):
        def ev(vals, dps):
            subs = {s: sp.Float(mpmath.nstr(v, dps + 5), dps + 5) for s, v in zip(symbols, vals)}
            return [mpmath.mpf(sp.N(e.subs(subs), dps)) for e in entries]
        return ev
    f = sp.lambdify(symbols, entries, modules=[special.MPMATH_NAMESPACE, "mpmath"])

    def ev(vals, dps):
        return f(*vals)

    return ev


@dataclasses.dataclass
class Domain:
    """Where numeric checks sample: an independent uniform range ``(lo, hi)``
    per symbol, and an optional ``constraint(point) -> bool`` (rejection
    sampling, e.g. for a point inside an ellipse)."""

    ranges: dict
    constraint: Callable[[dict], bool] | None = None

    def sample(self, n, seed):
        rng = np.random.default_rng(seed)
        pts, tries = [], 0
        while len(pts) < n:
            tries += 1
            if tries > 1000 * n:
                raise RuntimeError("domain constraint rejects almost every sample")
            p = {sym: float(rng.uniform(float(lo), float(hi))) for sym, (lo, hi) in self.ranges.items()}
            if self.constraint is None or self.constraint(p):
                pts.append(p)
        return pts


class NumericZero(Check):
    """The residual vanishes to ``tol`` at ``n`` seeded random points of
    ``domain``, evaluated with mpmath at ``dps`` digits.  ``scale`` (optional
    expression) makes the test relative: ``|residual| <= tol * max(1, |scale|)``."""

    method = Method.NUMERIC

    def __init__(self, name, residual, domain: Domain, n=48, dps=40, tol=None, seed=20220101,
                 scale=None, note=""):
        super().__init__(name, note)
        if dps < 30:
            raise ValueError("high-precision numeric checks use at least 30 digits")
        self.residual, self.domain, self.n, self.dps = residual, domain, n, dps
        self.tol = tol if tol is not None else mpmath.mpf(10) ** (-(dps - 12))
        self.seed, self.scale = seed, scale

    def _run(self):
        res = _resolve(self.residual)
        pts = self.domain.sample(self.n, self.seed)
        syms = sorted(set().union(*[_free(e) for e in _entries(res)]), key=lambda z: z.name)
        missing = [z for z in syms if z not in pts[0]]
        if missing:
            raise ValueError(f"domain does not cover {missing}")
        ev = _evaluator(res, syms)
        scale_ev = _evaluator(_resolve(self.scale), syms) if self.scale is not None else None
        worst, worst_pt = mpmath.mpf(0), None
        with mpmath.workdps(self.dps):
            for p in pts:
                vals = [mpmath.mpf(p[z]) for z in syms]
                r = max(abs(mpmath.mpmathify(v)) for v in ev(vals, self.dps))
                if scale_ev is not None:
                    r = r / max(mpmath.mpf(1), max(abs(mpmath.mpmathify(v)) for v in scale_ev(vals, self.dps)))
                if not mpmath.isfinite(r):
                    return False, "FAILED", f"residual not finite at {p}", {}
                if r > worst:
                    worst, worst_pt = r, p
        ok = worst <= self.tol
        detail = (f"{len(pts)} seeded points (seed {self.seed}), {self.dps} digits: "
                  f"worst residual {mpmath.nstr(worst, 3)} (tolerance {mpmath.nstr(self.tol, 2)})")
        data = {"points": len(pts), "dps": self.dps, "worst": float(worst), "seed": self.seed}
        if not ok:
            detail += f" at {worst_pt}"
        return ok, ("confirmed numerically" if ok else "FAILED"), detail, data


def _free(e):
    return {z for z in sp.sympify(e).free_symbols}


_ASSUMPTIONS = ("positive", "negative", "nonnegative", "nonpositive", "nonzero", "zero", "integer", "real")


def _exact_point(point):
    """The point with exact coordinates: floats at their exact binary value (nsimplify
    would guess surds), everything else as a SymPy number (never a string)."""
    out = {}
    for k, v in point.items():
        if isinstance(v, str):
            raise TypeError(f"the coordinate of {k} is a string; give a number or a SymPy expression")
        out[k] = sp.Rational(v) if isinstance(v, float) else sp.sympify(v)
    return out


def decide_premises(premises, point):
    """Decide, exactly, that ``point`` satisfies ``premises`` and the assumptions of the
    symbols it fixes (a ``positive`` symbol must get a positive value, ...).

    ``premises`` is a list of SymPy relations or Booleans (``x > 0``, ``And(...)``,
    ``Or(...)``), or ``(label, relation)`` pairs.  Returns ``(True, text)`` or
    ``(False, what failed)``: a premise that SymPy cannot decide at the point (free
    symbols left, an undecided sign) fails like a false one."""
    shown = []
    for sym, val in point.items():
        if not isinstance(sym, sp.Symbol):
            continue
        for asm in _ASSUMPTIONS:
            if getattr(sym, f"is_{asm}") is True and getattr(val, f"is_{asm}") is not True:
                return False, f"{sym} = {sp.sstr(val)} violates the assumption that {sym} is {asm}"
    for i, prem in enumerate(premises):
        label, rel = prem if isinstance(prem, tuple) else (None, prem)
        name = label or sp.sstr(rel)
        if isinstance(rel, bool):
            rel = sp.true if rel else sp.false
        if not isinstance(rel, (sp.logic.boolalg.Boolean, sp.core.relational.Relational)):
            raise TypeError(f"premise {i} ({name}) is not a relation or a Boolean")
        val = rel.subs(point).doit() if rel.free_symbols else rel
        if isinstance(val, sp.core.relational.Relational) and not val.free_symbols:
            # decide the sign of lhs - rhs exactly (error-controlled evaluation)
            diff = sp.simplify(val.lhs - val.rhs)
            if diff.is_comparable:
                val = val.func(diff, 0)
        if val is not sp.true:
            what = "false" if val is sp.false else f"undecided ({sp.sstr(val)[:200]})"
            return False, f"{name if label else 'premise ' + name} is {what} at the point"
        shown.append(name)
    return True, "premises hold exactly" + (": " + "; ".join(shown) if shown else " (none beyond the "
                                            "symbols' assumptions)")


class Counterexample(Check):
    """Refutes the statement "``premises`` imply ``residual == 0``" (or ``residual <= 0``
    with ``inequality=True``, or the strict ``residual < 0`` with
    ``inequality="strict"``, refuted by ``residual >= 0``) by exhibiting a point.

    The point is given with exact (rational) coordinates.  First the point is shown,
    exactly, to satisfy the premises of the statement it refutes
    (:func:`decide_premises`: every premise decided ``True`` at the point, and the
    value of every symbol compatible with its assumptions); a point outside the
    statement's hypotheses refutes nothing and the check FAILS.  ``premises`` is
    required: an empty list says that the statement is claimed for every value of
    its symbols (within their assumptions).  Then the residual is evaluated exactly
    when SymPy can, and at ``dps`` digits in every case.  The check *passes* when the
    counterexample is confirmed (the premises hold and the statement is false at the
    point)."""

    method = Method.COUNTEREXAMPLE

    def __init__(self, name, residual, point: dict, premises, inequality=False, dps=40, tol=None,
                 note=""):
        super().__init__(name, note)
        if premises is None or isinstance(premises, (str, sp.Basic, bool)):
            raise TypeError("premises must be a list of relations (an empty list: no premises)")
        self.residual, self.point, self.inequality, self.dps = residual, point, inequality, dps
        self.premises = premises
        self.tol = tol if tol is not None else mpmath.mpf(10) ** (-(dps - 12))

    def _run(self):
        point = _exact_point(self.point)
        pt = ", ".join(f"{k} = {v}" for k, v in point.items())
        premises = list(_resolve(self.premises))
        held, why = decide_premises(premises, point)
        if not held:
            return (False, "FAILED", f"at {pt}: not a counterexample, the point is outside the statement's "
                    f"hypotheses: {why}", {})
        res = _resolve(self.residual)
        best, best_exact, exact_all = None, None, True
        for e in _entries(res):
            ex = sp.simplify(sp.sympify(e).subs(point).doit())
            if ex.free_symbols or ex.atoms(sp.core.function.AppliedUndef):
                raise ValueError(f"the point does not fix every symbol: {sp.sstr(ex)}")
            v = sp.N(ex, self.dps)
            if not v.is_real:
                raise ValueError(f"residual {sp.sstr(ex)} is not real at the point")
            val = mpmath.mpf(str(v))
            # exact decision where SymPy can decide the sign; else high precision
            if self.inequality == "strict":
                decided = (ex >= 0) if ex.is_comparable else None
                refutes = bool(decided) if decided in (sp.true, sp.false) else val > self.tol
                score = val
            elif self.inequality:
                decided = (ex > 0) if ex.is_comparable else None
                refutes = bool(decided) if decided in (sp.true, sp.false) else val > self.tol
                score = val
            else:
                refutes = (ex.is_zero is False) if ex.is_zero is not None else abs(val) > self.tol
                score = abs(val)
            exact_all &= (ex.is_zero is not None) if not self.inequality else ex.is_comparable
            if refutes and (best is None or score > best):
                best, best_exact = score, ex
        if best is not None:
            if not exact_all:
                how = f"at {self.dps} digits"
            elif self.inequality:
                how = "by SymPy's error-controlled sign evaluation"
            else:
                how = "exactly"
            rel = ">= 0" if self.inequality == "strict" else "> 0" if self.inequality else "!= 0"
            return True, "refuted", (f"at {pt}: {why}; residual = {sp.sstr(best_exact)} "
                                     f"= {mpmath.nstr(best, 6)} {rel} (decided {how})"), {
                "value": float(best), "exact": exact_all, "premises": len(premises)}
        return False, "FAILED", f"no counterexample at {pt}: the statement holds there", {}


def _canonical_atom(rel):
    """A real relation as a literal over canonical atoms: ``('ge', c)`` for ``c >= 0``,
    ``('le', c)`` for ``c <= 0``, negated for the strict relations; ``c`` is the expanded
    difference, of a fixed sign convention, so that ``x < 0`` and ``x >= 0`` share an atom."""
    if isinstance(rel, (sp.Ge, sp.Gt)):
        g = rel.lhs - rel.rhs
    elif isinstance(rel, (sp.Le, sp.Lt)):
        g = rel.rhs - rel.lhs
    else:
        return None
    g = sp.expand(g)
    c = g if sp.default_sort_key(g) <= sp.default_sort_key(sp.expand(-g)) else sp.expand(-g)
    flipped = c != g  # the relation is about -c
    strict = isinstance(rel, (sp.Gt, sp.Lt))
    if not strict:
        return ("le" if flipped else "ge", c, False)
    # g > 0: c > 0 is not (c <= 0); -c > 0 is not (c >= 0)
    return ("ge" if flipped else "le", c, True)


class CasesCover(Check):
    """A case analysis is complete: the hypothesis implies the union of the cases'
    conditions (exact symbolic).

    ``hypothesis`` and every case condition are SymPy Booleans built from real
    relations (``And``, ``Or``, ``Not``, ``<``, ``<=``, ``>``, ``>=``, ``Eq``).  Each
    relation is abstracted to a propositional atom about a canonical difference ``c``
    (``c >= 0`` or ``c <= 0``; a strict relation is the negation of the opposite
    non-strict one), the axiom ``c >= 0 or c <= 0`` is added for every ``c``, and
    ``hypothesis and not (case_1 or ... or case_n)`` is shown unsatisfiable by
    SymPy's SAT solver.  The abstraction only forgets facts, so an unsatisfiable
    abstraction proves the implication over the reals; a satisfiable one fails the
    check and names an uncovered assignment (which may also be a gap of the
    abstraction: the check never passes on a guess)."""

    method = Method.EXACT

    def __init__(self, name, hypothesis, cases, note=""):
        super().__init__(name, note)
        self.hypothesis, self.cases = hypothesis, cases

    def _run(self):
        hyp = _resolve(self.hypothesis)
        cases = [(lab, _resolve(c)) for lab, c in _resolve(self.cases)]
        if not cases:
            return False, "FAILED", "no cases", {}
        atoms, axioms = {}, []

        def lit(rel):
            if isinstance(rel, sp.Eq):
                return sp.And(lit(sp.Ge(rel.lhs, rel.rhs, evaluate=False)),
                              lit(sp.Le(rel.lhs, rel.rhs, evaluate=False)))
            if isinstance(rel, sp.Ne):
                return sp.Not(lit(sp.Eq(rel.lhs, rel.rhs, evaluate=False)))
            kind, c, neg = _canonical_atom(rel)
            if c not in atoms:
                atoms[c] = (sp.Dummy(f"ge{len(atoms)}"), sp.Dummy(f"le{len(atoms)}"))
                axioms.append(sp.Or(*atoms[c]))
            a = atoms[c][0 if kind == "ge" else 1]
            return sp.Not(a) if neg else a

        def abstract(b):
            if b in (sp.true, sp.false) or isinstance(b, bool):
                return sp.true if b in (True, sp.true) else sp.false
            if isinstance(b, sp.core.relational.Relational):
                return lit(b)
            if isinstance(b, (sp.And, sp.Or, sp.Not, sp.Implies)):
                return b.func(*[abstract(x) for x in b.args])
            raise TypeError(f"not a Boolean of relations: {sp.sstr(b)[:200]}")

        h = abstract(hyp)
        cs = [abstract(c) for _, c in cases]
        model = sp.satisfiable(sp.And(*axioms, h, sp.Not(sp.Or(*cs))))
        if model is False:
            return True, "proved", (f"the {len(cases)} cases ({', '.join(lab for lab, _ in cases)}) cover the "
                                    f"hypothesis {sp.sstr(hyp)[:200]}: its conjunction with the negation of "
                                    f"their union is unsatisfiable (SAT over {len(atoms)} sign atoms)"), {}
        inv = {}
        for c, (ge, le) in atoms.items():
            inv[ge], inv[le] = f"{sp.sstr(c)} >= 0", f"{sp.sstr(c)} <= 0"
        where = ", ".join(f"{inv[k]}: {v}" for k, v in model.items() if k in inv)
        return False, "FAILED", f"the cases do not cover the hypothesis: uncovered at {where}", {}


class NumericCompare(Check):
    """A closed form agrees with an independent computation (quadrature,
    numerical integration of the characteristics, ...) at ``n`` seeded points
    of ``domain``, both evaluated at ``dps`` digits.

    ``reference(point)`` receives a ``{symbol: mpf}`` dict (inside
    ``mpmath.workdps(dps)``) and returns the values in the order of the
    closed form's entries.  With ``rel=True`` the error is normwise relative:
    ``max|closed - ref| / max|ref|``."""

    method = Method.NUMERIC

    def __init__(self, name, closed, reference, domain: Domain, n=16, dps=30, tol=None, rel=False,
                 seed=20220102, note=""):
        super().__init__(name, note)
        if dps < 30:
            raise ValueError("high-precision numeric checks use at least 30 digits")
        self.closed, self.reference, self.domain = closed, reference, domain
        self.n, self.dps, self.rel, self.seed = n, dps, rel, seed
        self.tol = tol if tol is not None else mpmath.mpf(10) ** (-(dps - 10))

    def _run(self):
        closed = _resolve(self.closed)
        pts = self.domain.sample(self.n, self.seed)
        syms = sorted(set().union(*[_free(e) for e in _entries(closed)]), key=lambda z: z.name)
        ev = _evaluator(closed, syms)
        return self._compare(pts, lambda mp: ev([mp[z] for z in syms], self.dps),
                             f"seeded points (seed {self.seed})", "closed form and reference")

    def _compare(self, pts, lhs, where, what):
        """Worst difference of ``lhs(point)`` and ``reference(point)`` over ``pts``."""
        worst, worst_pt = mpmath.mpf(0), None
        with mpmath.workdps(self.dps):
            for p in pts:
                mp = {z: mpmath.mpf(v) for z, v in p.items()}
                got = [mpmath.mpmathify(v) for v in lhs(mp)]
                ref = [mpmath.mpmathify(v) for v in self.reference(mp)]
                if len(got) != len(ref):
                    raise ValueError(f"{what} differ in length")
                err = max(abs(g - r) for g, r in zip(got, ref))
                if self.rel:
                    err = err / max(max(abs(r) for r in ref), mpmath.mpf(10) ** (-self.dps))
                if not mpmath.isfinite(err):
                    return False, "FAILED", f"non-finite value at {p}", {}
                if err > worst:
                    worst, worst_pt = err, p
        ok = worst <= self.tol
        kind = "relative" if self.rel else "absolute"
        detail = (f"{len(pts)} {where}, {self.dps} digits: worst {kind} difference "
                  f"{mpmath.nstr(worst, 3)} (tolerance {mpmath.nstr(self.tol, 2)})")
        if not ok:
            detail += f" at {worst_pt}"
        return ok, ("confirmed numerically" if ok else "FAILED"), detail, {
            "points": len(pts), "dps": self.dps, "worst": float(worst), "seed": self.seed}


class NumericAgree(NumericCompare):
    """Two independent computations agree (e.g. a quadrature in characteristic
    coordinates and a direct quadrature over the patch): ``lhs(point)`` and
    ``reference(point)`` are callables receiving a ``{symbol: mpf}`` dict inside
    ``mpmath.workdps(dps)``, evaluated at ``n`` seeded points of ``domain`` (or at
    the given list ``points``, when one is given).  Errors as in
    :class:`NumericCompare`."""

    def __init__(self, name, lhs, reference, domain: Domain | None = None, n=4, dps=30, tol=None,
                 rel=False, seed=20220103, points=None, note=""):
        super().__init__(name, None, reference, domain, n=n, dps=dps, tol=tol, rel=rel, seed=seed,
                         note=note)
        self.lhs, self.points = lhs, points

    def _run(self):
        pts = list(self.points) if self.points is not None else self.domain.sample(self.n, self.seed)
        where = "given points" if self.points is not None else f"seeded points (seed {self.seed})"
        return self._compare(pts, self.lhs, where, "the two computations")
