"""Specifications of generated kernels.

A kernel is declared in a derivation module, next to the claim whose verified
expression it evaluates (:meth:`brushsym.verification.claims.Registry.kernel`).  The spec
is pure data: the printers in :mod:`brushsym.codegen` turn it into NumPy and C.
"""

from __future__ import annotations

import dataclasses

import sympy as sp


@dataclasses.dataclass
class Arg:
    """An input: every input is an array (NumPy, broadcast) / a pointer (C)."""

    symbol: sp.Symbol
    name: str
    doc: str
    unit: str


@dataclasses.dataclass
class Output:
    name: str
    expr: sp.Expr
    doc: str
    unit: str


@dataclasses.dataclass
class Callback:
    """A user-supplied function (e.g. the initial condition) that the
    expressions apply, as ``functions[i](*params)``.

    NumPy: a Python callable ``f(*params) -> tuple(len(functions))`` of arrays.
    C: a function pointer ``void f(double p0, ..., double *out, void *ctx)``.
    """

    name: str
    functions: tuple
    params: tuple
    doc: str


@dataclasses.dataclass
class Condition:
    """A condition every input point must satisfy, else the evaluator raises
    (NumPy) / returns an error code (C) naming ``text`` and ``equation``.
    ``expr`` is a SymPy relational (or And/Or of relationals) in the args and
    callback applications.  Relations on symbols whose assumptions decide them
    (``a > 0`` for a positive ``a``) must be written unevaluated,
    ``sympy.Gt(a, 0, evaluate=False)``: the generator refuses a condition that
    has already become ``True``."""

    expr: sp.Basic
    text: str
    equation: str | None = None


@dataclasses.dataclass
class Value:
    """An intermediate value, a ``Piecewise`` in the args, computed once per point before the
    outputs, which use it through ``symbol`` (e.g. Sigma(x) region by region, and the outputs
    as one expression in Sigma: the regions select Sigma only, not the whole outputs).  An
    output using it must not itself be a ``Piecewise``."""

    symbol: sp.Symbol
    expr: sp.Expr


@dataclasses.dataclass(frozen=True)
class GaussLegendre:
    """The driver of a kernel that is a fixed-order Gauss-Legendre quadrature of a *density*
    kernel on ``[-1, 1]^2`` (its first two arguments the node coordinates, the rest the
    parameters): ``sum_{i,j} w_i v_j density(t_i, s_j, params...)`` on the rule of
    ``orders = (m, n)`` nodes (:mod:`brushsym.codegen.quadrature`)."""

    density: str  # the density kernel's name
    orders: tuple  # nodes in the first and in the second variable

    kind = "gauss_legendre"

    @property
    def rule_text(self):
        return f"{self.orders[0]} x {self.orders[1]}"


@dataclasses.dataclass(frozen=True)
class Domain:
    """Where the tests sample a kernel against its 50-digit reference
    (:mod:`brushsym.codegen.sampling`).

    ``ranges``: argument name -> ``(lo, hi)`` (uniform) or the name of a sampler of
    :data:`brushsym.codegen.sampling.SAMPLERS`, every argument named once; ``patch``: the
    patch (``"rectangle"`` or ``"ellipse"``) whose semi-axes are the arguments ``a`` and ``b``,
    for the samplers of points inside it; ``callbacks``: callback name -> the name of a
    reference function of :data:`brushsym.codegen.sampling.CALLBACKS`; ``points``: how many
    seeded points the test draws in each of ``batches`` draws (few for the expensive
    kernels); ``reference``: how the 50-digit values are computed, ``"evalf"`` (the exact
    tree, :func:`brushsym.codegen.reference.reference_values`) or ``"mpmath"`` (lambdified,
    :func:`brushsym.codegen.reference.mp_reference_values`, for the largest kernels);
    ``rel_tol``: the normwise relative error allowed against it (both backends)."""

    ranges: tuple  # ((arg name, (lo, hi) or sampler name), ...), in order of drawing
    patch: str | None = None
    callbacks: tuple = ()  # ((callback name, reference name), ...)
    points: int = 12
    batches: int = 1
    reference: str = "evalf"
    rel_tol: float = 1e-13

    @classmethod
    def of(cls, ranges: dict, *, patch=None, callbacks=None, points=12, batches=1, reference="evalf",
           rel_tol=1e-13):
        """A domain from dictionaries (kept as tuples: the spec is hashable data)."""
        return cls(tuple(ranges.items()), patch, tuple((callbacks or {}).items()), points, batches,
                   reference, rel_tol)


@dataclasses.dataclass
class KernelSpec:
    """A generated evaluator: arguments, outputs (verified SymPy expressions), the conditions
    of its inputs and its callbacks, or, with ``driver``, a quadrature of another kernel of the
    registry (outputs with ``expr=None``, the integrated quantities); ``domain``: where the
    tests sample it (:class:`Domain`)."""

    doc: str
    args: list
    outputs: list
    conditions: list
    callbacks: list = dataclasses.field(default_factory=list)
    name: str | None = None
    claim_id: str | None = None
    values: list = dataclasses.field(default_factory=list)  # Value, in order
    driver: GaussLegendre | None = None
    domain: Domain | None = None

    @property
    def density(self):
        """The density kernel's name of a quadrature driver (None for another kernel)."""
        return None if self.driver is None else self.driver.density

    @property
    def orders(self):
        """The ``(m, n)`` nodes of a quadrature driver's rule (None for another kernel)."""
        return None if self.driver is None else self.driver.orders
