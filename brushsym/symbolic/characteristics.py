"""The method of characteristics for the linear transport systems of the paper.

Both the exact theory (15) and the classic theory (39) are systems

.. math::
    \\partial_s \\boldsymbol u + (\\bar{\\boldsymbol v}(\\boldsymbol x)\\cdot\\nabla)\\boldsymbol u
    = \\mathbf M \\boldsymbol u + \\boldsymbol g(\\boldsymbol x, s),

whose characteristics (16) are the ODEs

.. math::
    \\frac{ds}{d\\varsigma} = 1,\\qquad \\frac{d\\boldsymbol x}{d\\varsigma} = \\bar{\\boldsymbol v}(\\boldsymbol x),\\qquad
    \\frac{d\\boldsymbol\\zeta}{d\\varsigma} = \\mathbf M\\boldsymbol\\zeta + \\boldsymbol g(\\boldsymbol x, s).

:class:`TransportSystem` solves them with :func:`sympy.dsolve` from data on a
noncharacteristic manifold (the leading edge for the BC, the patch at
:math:`s = 0` for the IC) and inverts the map :math:`(\\boldsymbol\\rho,\\varsigma)\\mapsto(\\boldsymbol x, s)`.
"""

from __future__ import annotations

import dataclasses

import sympy as sp

from . import symbols as S


@dataclasses.dataclass
class CharacteristicSolution:
    """The solution along characteristics and, once inverted, in (x, s)."""

    s_of: sp.Expr  # s(rho, varsigma)
    x_of: sp.Matrix  # x(rho, varsigma)
    u_of: sp.Matrix  # zeta(rho, varsigma)
    inverse: dict | None = None  # {rho_i: ..., varsigma: ...} in terms of (x, s)
    u: sp.Matrix | None = None  # u(x, s)


@dataclasses.dataclass
class TransportSystem:
    """A linear transport system in the coordinates ``coords``.

    ``velocity`` (a column of the same length as ``coords``) may depend on the
    coordinates; ``M`` is constant; ``g`` depends on the coordinates and on
    ``s``.  Coordinates along which nothing is transported (a zero velocity
    component) are parameters of the characteristics.
    """

    coords: tuple
    velocity: sp.Matrix
    M: sp.Matrix
    g: sp.Matrix
    s: sp.Symbol = S.s

    def residual(self, u):
        """PDE residual :math:`\\partial_s u + (v\\cdot\\nabla)u - Mu - g` of a candidate ``u``."""
        out = u.diff(self.s)
        for vi, xi in zip(self.velocity, self.coords):
            out += vi * u.diff(xi)
        return out - self.M * u - self.g

    def characteristic_odes(self, varsigma=S.varsigma):
        """The characteristic ODE system (16) as a list of :class:`sympy.Eq`."""
        n, m = len(self.coords), self.M.shape[0]
        X = [sp.Function(f"X{i}")(varsigma) for i in range(n)]
        Z = [sp.Function(f"Z{j}")(varsigma) for j in range(m)]
        Sv = sp.Function("S")(varsigma)
        sub = dict(zip(self.coords, X))
        sub[self.s] = Sv
        eqs = [sp.Eq(Sv.diff(varsigma), 1)]
        eqs += [sp.Eq(X[i].diff(varsigma), self.velocity[i].subs(sub)) for i in range(n)]
        rhs = self.M * sp.Matrix(Z) + self.g.subs(sub)
        eqs += [sp.Eq(Z[j].diff(varsigma), rhs[j]) for j in range(m)]
        return eqs, Sv, X, Z

    def solve(self, x0, s0, u0, varsigma=S.varsigma):
        """Integrate the characteristics from ``x(0) = x0``, ``s(0) = s0``,
        ``zeta(0) = u0`` (expressions in the manifold parameters)."""
        x0, u0 = sp.Matrix(x0), sp.Matrix(u0)
        eqs, Sv, X, Z = self.characteristic_odes(varsigma)
        # (16a): s = varsigma + s0
        s_sol = sp.dsolve(eqs[0], Sv, ics={Sv.subs(varsigma, 0): s0}).rhs
        # (16b): the trajectory
        n = len(self.coords)
        moving = [i for i in range(n) if self.velocity[i] != 0]
        x_sol = [None] * n
        for i in range(n):
            if i not in moving:
                x_sol[i] = x0[i]
        if moving:
            sub_fixed = {X[i]: x_sol[i] for i in range(n) if i not in moving}
            sub_fixed[Sv] = s_sol
            sys_x = [eqs[1 + i].subs(sub_fixed) for i in moving]
            ics = {X[i].subs(varsigma, 0): x0[i] for i in moving}
            sols = sp.dsolve(sys_x if len(sys_x) > 1 else sys_x[0],
                             [X[i] for i in moving] if len(sys_x) > 1 else X[moving[0]], ics=ics)
            sols = sols if isinstance(sols, list) else [sols]
            for sol in sols:
                x_sol[X.index(sol.lhs)] = sp.simplify(sol.rhs)
        x_sol = sp.Matrix(x_sol)
        # (16c): the deflection along the trajectory
        sub = {X[i]: x_sol[i] for i in range(n)}
        sub[Sv] = s_sol
        sys_z = [e.subs(sub) for e in eqs[1 + n:]]
        ics = {Z[j].subs(varsigma, 0): u0[j] for j in range(len(Z))}
        zs = sp.dsolve(sys_z, Z, ics=ics)
        zs = zs if isinstance(zs, list) else [zs]
        z_sol = [None] * len(Z)
        for sol in zs:
            z_sol[Z.index(sol.lhs)] = sp.expand(sol.rhs)
        return CharacteristicSolution(s_of=s_sol, x_of=x_sol, u_of=sp.Matrix(z_sol))

    def invert(self, sol: CharacteristicSolution, params, varsigma=S.varsigma, pick=None):
        """Invert ``x = x(rho, varsigma), s = s(rho, varsigma)`` for the
        manifold parameters ``params`` and ``varsigma``; return ``u(x, s)``.

        ``pick`` selects among several inverse branches (default: the only one).
        """
        unknowns = list(params) + [varsigma]
        eqs = [sp.Eq(sol.s_of, self.s)] + [sp.Eq(sol.x_of[i], self.coords[i])
                                          for i in range(len(self.coords))
                                          if sol.x_of[i].has(*unknowns)]
        branches = sp.solve(eqs, unknowns, dict=True)
        if not branches:
            raise ValueError("characteristic map could not be inverted")
        if pick is None:
            if len(branches) != 1:
                raise ValueError(f"{len(branches)} inverse branches; give pick=")
            inv = branches[0]
        else:
            inv = pick(branches)
        sol.inverse = inv
        sol.u = sol.u_of.subs(inv, simultaneous=True).applyfunc(sp.expand)
        return sol.u
