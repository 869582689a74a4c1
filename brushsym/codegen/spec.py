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


@dataclasses.dataclass
class KernelSpec:
    doc: str
    args: list
    outputs: list
    conditions: list
    callbacks: list = dataclasses.field(default_factory=list)
    name: str | None = None
    claim_id: str | None = None
    values: list = dataclasses.field(default_factory=list)  # Value, in order
