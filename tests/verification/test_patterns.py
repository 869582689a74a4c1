"""The claim-body patterns (brushsym.verification.patterns) pass on a right solution and fail
on a wrong one."""

from __future__ import annotations

import sympy as sp

from brushsym.verification.patterns import solution_tie

x, s = sp.symbols("x s", real=True)


def _residual(P):
    return P.diff(s) + P.diff(x) - 1  # u_s + u_x = 1


def _tie():
    return solution_tie(x, "1", pde="2", residual=_residual, side=("u = 0 at x = 0", lambda P: P.subs(x, 0)))


def test_solution_tie_passes_on_the_solution():
    checks = _tie()(x)
    assert [c.run().ok for c in checks] == [True, True, True]
    assert [c.name for c in checks] == ["derived solution equals the paper's (1)", "(1) satisfies the PDE (2)",
                                        "(1) satisfies u = 0 at x = 0"]


def test_solution_tie_fails_on_a_wrong_paper_form():
    checks = _tie()(x + 1)  # equal PDE, wrong boundary value, not the derived form
    assert [c.run().ok for c in checks] == [False, True, False]
    checks = _tie()(2 * x)  # wrong PDE too
    assert [c.run().ok for c in checks] == [False, False, True]
