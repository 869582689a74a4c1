"""Every printed statement a claim shows is the one its checks prove (or refute).

A claim that carries the paper's form (``body().paper``) must build the checks that
concern it from that very object: ``ClaimBody.tie(paper)`` returns them, and the body
runs ``tie(paper)`` first.  A declaration alone cannot satisfy this test: it calls
``tie`` on deliberately wrong copies of the paper's form (a relation replaced by its
complement, an expression or a matrix entry scaled by 3/2, an equation's right-hand
side scaled) and requires a check to fail on each, while the same checks pass on the
printed form.  For an erratum (the printed statement is refuted) a wrong copy is
refuted too; there the test requires that turning the printed statement into a true
one (the complement of a refuted relation, the derived value in place of a printed
number) makes a counterexample fail.

The three expensive claims (exact.rectangle.forces, exact.ellipse.classic_limit,
exact.ellipse.forces) are not built here; their tie is checked structurally: the
source of their builders passes no paper form to ``ClaimBody`` (or passes a ``tie``
with it), read with :mod:`ast`.
"""

import ast
import inspect
import textwrap

import pytest
import sympy as sp

from brushsym.verification.checks import Counterexample
from brushsym.verification.claims import REGISTRY, ClaimBody

REGISTRY.load()

EXPENSIVE = ("exact.rectangle.forces", "exact.ellipse.classic_limit", "exact.ellipse.forces")
CHEAP = [c.id for c in REGISTRY.select() if c.id not in EXPENSIVE]

_COMPLEMENT = {sp.StrictLessThan: sp.GreaterThan, sp.LessThan: sp.StrictGreaterThan,
               sp.StrictGreaterThan: sp.LessThan, sp.GreaterThan: sp.StrictLessThan}


def _scaled(e):
    return sp.Rational(3, 2) * e if e != 0 else e + 1


def mutants(paper):
    """``(description, wrong copy)`` of a paper form: each a single deliberate error."""
    if isinstance(paper, (list, tuple)):
        out = []
        for i, p in enumerate(paper):
            for d, m in mutants(p):
                cp = list(paper)
                cp[i] = m
                out.append((f"[{i}] {d}", type(paper)(cp) if isinstance(paper, tuple) else cp))
        return out
    if isinstance(paper, sp.Implies):
        return [(f"conclusion {d}", sp.Implies(paper.args[0], m)) for d, m in mutants(paper.args[1])]
    if type(paper) in _COMPLEMENT:
        return [("complemented", _COMPLEMENT[type(paper)](paper.lhs, paper.rhs, evaluate=False))]
    if isinstance(paper, sp.Equality):
        return [("rhs scaled by 3/2", sp.Eq(paper.lhs, _scaled(paper.rhs), evaluate=False))]
    if isinstance(paper, sp.MatrixBase):
        # the first and the last non-zero entry (every entry would multiply the cost of the test;
        # each column of a printed matrix is one formula, and these two reach the first and last)
        nz = [i for i in range(len(paper)) if paper[i] != 0]
        out = []
        for i in sorted({nz[0], nz[-1]}) if nz else []:
            m = sp.Matrix(paper)
            m[i] = _scaled(m[i])
            out.append((f"entry {i} scaled by 3/2", m))
        return out
    if isinstance(paper, sp.Expr):
        return [("scaled by 3/2", _scaled(paper))]
    raise TypeError(f"no mutation for a paper form of type {type(paper).__name__}")


def truthful(paper, derived):
    """For an erratum: copies of the printed statement made true, on which a counterexample
    must fail (the complement of a printed relation, a derived value for a printed number)."""
    if isinstance(paper, (list, tuple)):
        out = []
        for i, p in enumerate(paper):
            for d, m in truthful(p, derived):
                cp = list(paper)
                cp[i] = m
                out.append((f"[{i}] {d}", cp))
        return out
    if isinstance(paper, sp.Implies):
        return [(f"conclusion {d}", sp.Implies(paper.args[0], m)) for d, m in truthful(paper.args[1], derived)]
    if type(paper) in _COMPLEMENT:
        return mutants(paper)
    if isinstance(paper, sp.Number) and derived is not None:
        vals = list(derived) if isinstance(derived, sp.MatrixBase) else [derived]
        return [(f"the derived value {v}", sp.Float(v, 15)) for v in vals]
    raise TypeError(f"no true copy of a paper form of type {type(paper).__name__}")


def _failing(checks):
    return [c.name for c in checks if not c.run().ok]


def _build(cid):
    return REGISTRY.get(cid).body()


@pytest.fixture(scope="module")
def with_paper():
    return [cid for cid in CHEAP if _build(cid).paper is not None]


def test_every_claim_with_a_paper_form_has_a_tie(with_paper):
    assert len(with_paper) >= 30  # the count of this build; it only grows
    missing = [cid for cid in with_paper if _build(cid).tie is None]
    assert not missing, f"claims showing a paper form that no check is built from: {missing}"
    for cid in with_paper:
        body = _build(cid)
        assert body.tied and body.checks[:len(body.tied)] == body.tied, cid


#: claims whose tied checks take ten seconds or more per mutation on a loaded 2-core machine: run by
#: CI and by ``python3 tasks.py test``, left out by ``-m "not slow"``
SLOW = {"exact.constant_slips", "exact.ellipse.solution", "exact.ellipse.regular", "exact.steady_state",
        "exact.transient", "exact.rectangle.regular", "exact.regular_form", "exact.rectangle.solution"}


@pytest.mark.parametrize("cid", [pytest.param(c, marks=pytest.mark.slow) if c in SLOW else c for c in CHEAP])
def test_the_paper_form_is_what_the_checks_prove(cid):
    claim = REGISTRY.get(cid)
    body = claim.body()
    if body.paper is None:
        assert body.tie is None, f"{cid}: a tie without a paper form"
        return
    assert body.tie is not None, f"{cid}: shows a paper form that no check is built from"
    fresh = body.tie(body.paper)
    assert not _failing(fresh), f"{cid}: the tied checks fail on the printed form"
    if claim.erratum:
        assert any(isinstance(c, Counterexample) for c in fresh), cid
        survivors = []
        for what, m in truthful(body.paper, body.derived):
            try:
                if not _failing(body.tie(m)):
                    survivors.append(what)
            except (ValueError, TypeError):
                pass  # the wrong form cannot even be read as the statement: rejected
        copies = truthful(body.paper, body.derived)
        assert len(survivors) < len(copies), (
            f"{cid}: the erratum refutes the printed statement made true too ({survivors})")
        return
    survivors = []
    for what, m in mutants(body.paper):
        try:
            if not _failing(body.tie(m)):
                survivors.append(what)
        except (ValueError, TypeError):
            pass  # the wrong form cannot even be read as the statement: rejected
    assert not survivors, f"{cid}: the checks still pass with the paper form mutated: {survivors}"


def _claimbody_calls(fn):
    """The ``ClaimBody(...)`` calls in the source of ``fn`` (nested functions included)."""
    tree = ast.parse(textwrap.dedent(inspect.getsource(fn)))
    return [n for n in ast.walk(tree) if isinstance(n, ast.Call) and getattr(n.func, "id", "") == "ClaimBody"]


@pytest.mark.parametrize("cid", EXPENSIVE)
def test_expensive_claims_are_tied_structurally(cid):
    """Without building the claim: every ClaimBody its builder makes either has no paper form
    (no ``paper=`` or ``paper=None``) or has a ``tie``."""
    calls = _claimbody_calls(REGISTRY.get(cid).build)
    assert calls, cid
    for call in calls:
        kw = {k.arg: k.value for k in call.keywords}
        paper = kw.get("paper")
        no_paper = paper is None or (isinstance(paper, ast.Constant) and paper.value is None)
        assert no_paper or "tie" in kw, f"{cid}: a paper form without a tie"


def test_the_structural_reading_sees_a_paper_without_tie():
    def builder():
        return ClaimBody(paper=sp.Integer(2), checks=[])

    call = _claimbody_calls(builder)[0]
    kw = {k.arg for k in call.keywords}
    assert "paper" in kw and "tie" not in kw


def test_a_tie_that_ignores_its_argument_is_caught():
    """The mutation test itself: a body whose check compares a fixed copy of the paper form
    (a declaration, not a tie) survives every mutation."""
    from brushsym.verification.checks import ExactEqual

    x = sp.Symbol("x")
    paper = sp.Matrix([x ** 2 - 1, 2 * x])
    body = ClaimBody(paper=paper, tie=lambda P: [ExactEqual("fixed", (x - 1) * (x + 1), paper[0])],
                     checks=[])
    survivors = [w for w, m in mutants(body.paper) if not _failing(body.tie(m))]
    assert survivors  # what the registry-wide test rejects
    honest = ClaimBody(paper=paper, tie=lambda P: [ExactEqual("tied", sp.Matrix([(x - 1) * (x + 1), 2 * x]), P)],
                       checks=[])
    assert not [w for w, m in mutants(honest.paper) if not _failing(honest.tie(m))]


def test_a_body_with_a_tie_and_no_paper_or_no_check_is_refused():
    with pytest.raises(ValueError):
        ClaimBody(paper=None, tie=lambda P: [], checks=[])
    with pytest.raises(ValueError):
        ClaimBody(paper=sp.Integer(1), tie=lambda P: [], checks=[])
