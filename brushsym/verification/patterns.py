"""Claim-body patterns that recur across the derivations, as one helper each.

:func:`solution_tie`: the checks tying a solution derived by the method of characteristics to
the paper's printed form ``P``: the derived solution equals it, it satisfies the PDE (the
residual vanishes) and its boundary or initial condition.  Use it as the ``tie`` of a
:class:`~brushsym.verification.claims.ClaimBody`::

    tie=solution_tie(sol.u, "42a", pde="39", residual=M.classic_pde_residual_xi,
                     side=("the BC (40) at xi = 0", lambda P: P.subs(xi, 0)))
"""

from __future__ import annotations

from .checks import ExactEqual, ExactZero


def solution_tie(derived, eq, *, pde, residual, side):
    """``tie(P)`` giving three exact checks: ``derived`` equals the paper's ``P`` (Eq. ``eq``),
    ``residual(P)`` (the PDE ``pde``) vanishes, and ``side = (text, f)``: ``f(P)`` vanishes
    (the boundary or initial condition named by ``text``)."""
    text, cond = side

    def tie(P):
        return [ExactEqual(f"derived solution equals the paper's ({eq})", derived, P),
                ExactZero(f"({eq}) satisfies the PDE ({pde})", lambda: residual(P)),
                ExactZero(f"({eq}) satisfies {text}", lambda: cond(P))]

    return tie
