"""The DAG traversals of brushsym.codegen.dag agree with SymPy's tree traversals."""

import random

import sympy as sp

from brushsym.codegen import dag

x, y, z = sp.symbols("x y z", positive=True)
X, Y, Z = sp.symbols("x y z")


def _random_expr(rng, depth):
    if depth == 0:
        return rng.choice([x, y, z, sp.Integer(rng.randint(-3, 3)), sp.Rational(1, rng.randint(2, 5))])
    op = rng.choice(["add", "mul", "pow", "min", "max", "sin", "sqrt", "pw"])
    a, b = _random_expr(rng, depth - 1), _random_expr(rng, depth - 1)
    if op == "add":
        return a + b
    if op == "mul":
        return a * b
    if op == "pow":
        return a ** rng.randint(1, 3)
    if op == "min":
        return sp.Min(a, b, x)
    if op == "max":
        return sp.Max(a, b, y)
    if op == "sin":
        return sp.sin(a)
    if op == "sqrt":
        return sp.sqrt(a ** 2 + b ** 2)
    return sp.Piecewise((a, x > y), (b, True))


def test_xreplace_builds_what_sympy_builds():
    rng = random.Random(7)
    mapping = {x: X, y: Y, z: Z}
    for _ in range(60):
        e = _random_expr(rng, 4)
        e = e + e.subs(x, 2 * x)  # shared subtrees
        assert dag.xreplace(e, mapping) == e.xreplace(mapping)
        assert dag.xreplace(e, {}) is e


def test_xreplace_differs_when_the_mapping_does():
    e = sp.Min(x, y) + sp.sin(x)
    assert dag.xreplace(e, {x: X}) != e.xreplace({x: Y})


def test_nodes_are_the_distinct_subexpressions_parents_first():
    rng = random.Random(3)
    for _ in range(40):
        e = _random_expr(rng, 4)
        got = dag.nodes(e)
        assert len(got) == len(set(got))
        assert set(got) == set(sp.preorder_traversal(e))
        assert got[0] is e
        pos = {n: i for i, n in enumerate(got)}
        for n in got:  # each node after some parent of it
            if n is not e:
                assert any(n in p.args and pos[p] < pos[n] for p in got)


def test_has_and_transform():
    e = sp.Piecewise((sp.sin(x) ** 2, x > 1), (sp.Min(x, y), True))
    assert dag.has(e, sp.Min) and dag.has(e, sp.sin(x)) and dag.has(e, sp.Piecewise)
    assert not dag.has(e, sp.cos) and not dag.has(e, sp.sin(y))
    rule = lambda n: sp.cos(n.args[0]) if isinstance(n, sp.sin) else n  # noqa: E731
    assert dag.transform(e, rule) == e.replace(sp.sin, sp.cos)


def test_a_shared_dag_is_visited_once():
    e = x
    for _ in range(60):  # 2**60 nodes as a tree
        e = sp.sin(e + 1) * (e + y)
    assert len(dag.nodes(e)) < 300
    assert dag.has(e, sp.sin) and not dag.has(e, sp.cos)
    assert dag.has(dag.xreplace(e, {y: Y}), Y) and not dag.has(dag.xreplace(e, {y: Y}), y)
