"""Traversals of SymPy expressions as DAGs: each distinct subexpression is visited once.

The expressions of the larger kernels share their subexpressions heavily (the force density
of the exact rectangle has a few hundred distinct nodes and hundreds of thousands of nodes as a
tree); SymPy's ``xreplace``, ``has`` and ``preorder_traversal`` walk the tree.  These do the
same work on the DAG: :func:`xreplace` builds exactly what :meth:`sympy.Basic.xreplace` builds
(``node.func(*new_args)`` for every changed node), each distinct node once.
"""

from __future__ import annotations

import sympy as sp


def nodes(expr):
    """The distinct subexpressions of ``expr`` (itself included), each once, depth first,
    a node after the parent through which it was first reached."""
    seen, out, stack = set(), [], [expr]
    while stack:
        node = stack.pop()
        if node in seen:
            continue
        seen.add(node)
        out.append(node)
        stack.extend(reversed(getattr(node, "args", ())))
    return out


def has(expr, *types):
    """Whether a subexpression of ``expr`` is an instance of one of ``types`` or equal to
    one of the non-type arguments (:meth:`sympy.Basic.has` on the DAG, for types and atoms)."""
    kinds = tuple(t for t in types if isinstance(t, type))
    atoms = [t for t in types if not isinstance(t, type)]
    return any((kinds and isinstance(n, kinds)) or any(n == a for a in atoms) for n in nodes(expr))


def transform(expr, rule):
    """Bottom-up rebuild of ``expr``: each distinct node's arguments are rebuilt first, the node
    is rebuilt with ``node.func(*args)`` when one of them changed, then ``rule`` (a function of
    the rebuilt node returning it or its replacement) is applied; results are memoised."""
    memo = {}

    def go(node):
        try:
            return memo[node]
        except KeyError:
            pass
        args = getattr(node, "args", ())
        new = node
        if args and isinstance(node, sp.Basic):
            new_args = [go(a) for a in args]
            if any(n is not o for n, o in zip(new_args, args)):
                new = node.func(*new_args)
        out = rule(new)
        memo[node] = out
        return out

    return go(expr)


def xreplace(expr, mapping):
    """:meth:`sympy.Basic.xreplace` of ``expr`` with ``mapping``, each distinct node once."""
    if not mapping:
        return expr
    memo = {}

    def go(node):
        try:
            return memo[node]
        except KeyError:
            pass
        if node in mapping:
            out = mapping[node]
        else:
            out = node
            args = getattr(node, "args", ())
            if args and isinstance(node, sp.Basic):
                new_args = [go(a) for a in args]
                if any(n is not o for n, o in zip(new_args, args)):
                    out = node.func(*new_args)
        memo[node] = out
        return out

    return go(expr)
