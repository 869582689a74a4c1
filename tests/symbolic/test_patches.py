"""The one home of the patch geometry: the symbolic, float and mpmath versions of the rectangle
(55) and the ellipse (65) agree with each other, and the old import paths give the same objects."""

import mpmath
import numpy as np
import pytest
import sympy as sp

from brushsym.symbolic import symbols as S
from brushsym.errors import InputError
from brushsym.symbolic.pressure import PatchPressure, Pressure
from brushsym.symbolic import patches as P

A, B = 0.075, 0.05


def _points(n=400, seed=3):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1.3 * A, 1.3 * A, n), rng.uniform(-1.3 * B, 1.3 * B, n)


@pytest.mark.parametrize("patch", P.NAMES)
def test_leading_and_trailing_edges_agree_in_every_arithmetic(patch):
    xL, xT = P.leading_edge(patch), P.trailing_edge(patch)
    assert sp.simplify(xL + xT) == 0  # x_T = -x_L
    f = sp.lambdify((S.y, S.a, S.b), xL, "mpmath")
    ys = np.linspace(-B, B, 41)
    flo = P.half_length(patch, A, B, ys)
    assert flo.shape == ys.shape
    with mpmath.workdps(30):
        for yy, v in zip(ys, flo):
            ref = f(mpmath.mpf(yy), mpmath.mpf(A), mpmath.mpf(B))
            assert abs(v - float(ref)) <= 1e-15
            got = P.mp_half_length(patch, mpmath.mpf(A), mpmath.mpf(B), mpmath.mpf(yy))
            assert abs(got - ref) < mpmath.mpf(10) ** -25
    # the edges bound the patch: points just inside the edge are in it, points just beyond are not
    inner = P.inside(patch, 0.999 * flo[1:-1], ys[1:-1], A, B)
    outer = P.inside(patch, 1.001 * flo[1:-1], ys[1:-1], A, B)
    assert inner.all() and not outer.any()


@pytest.mark.parametrize("patch", P.NAMES)
def test_inside_tests_agree(patch):
    X, Y = _points()
    flo = P.inside(patch, X, Y, A, B)
    assert 0 < flo.sum() < flo.size  # the sample has points inside and outside
    cond = sp.lambdify((S.x, S.y, S.a, S.b), P.PATCHES[patch]["closed"], "numpy")
    assert np.array_equal(flo, np.asarray(cond(X, Y, A, B), bool))
    obj = P.make_patch(patch, A, B)
    assert np.array_equal(flo, obj.inside(X, Y, tol=0.0))
    assert np.array_equal(flo, P.gauge(patch, X, Y, A, B) <= 1.0)
    mp = P.make_mp_patch(patch, mpmath.mpf(A), mpmath.mpf(B))
    for xx, yy, v in zip(X[:60], Y[:60], flo[:60]):
        assert mp.contains(mpmath.mpf(xx), mpmath.mpf(yy), 0) == bool(v)
        assert P.inside(patch, mpmath.mpf(xx), mpmath.mpf(yy), mpmath.mpf(A), mpmath.mpf(B)) == bool(v)
    # a shrunken open patch holds fewer points, all of them inside
    small = P.inside(patch, X, Y, A, B, shrink=0.9, strict=True)
    assert small.sum() < flo.sum() and not (small & ~flo).any()


def test_inside_on_the_boundary():
    assert P.inside("rectangle", A, 0.0, A, B) and not P.inside("rectangle", A, 0.0, A, B, strict=True)
    assert P.inside("ellipse", 0.0, B, A, B) and not P.inside("ellipse", 0.0, B, A, B, strict=True)
    assert not P.inside("ellipse", 0.9 * A, 0.9 * B, A, B)  # in the rectangle, not in the ellipse
    assert P.inside("rectangle", 0.9 * A, 0.9 * B, A, B)


def test_area_and_kernel_conditions():
    assert P.area("rectangle", A, B) == 4 * A * B
    assert P.area("ellipse", A, B) == pytest.approx(np.pi * A * B, rel=1e-15)
    for patch in P.NAMES:
        conds = P.input_conditions(patch)
        assert [eq for _, _, eq in conds] == [P.EQ[patch]] * 3
        assert len(P.input_conditions(patch, with_s=True)) == 4
        assert conds[2][0] == P.PATCHES[patch]["inside"]


@pytest.mark.parametrize("bad", ["square", None, 3])
def test_unknown_patch_is_refused(bad):
    with pytest.raises(InputError, match="'rectangle' \\(55\\) or 'ellipse' \\(65\\)"):
        P.check_name(bad)
    with pytest.raises(InputError):
        P.make_mp_patch(bad, mpmath.mpf(1), mpmath.mpf(1))


def test_old_import_paths_give_the_same_objects():
    from brushsym.solvers import friction
    from brushsym.derivations import sect4_1_classic
    from brushsym.solvers import characteristics, mp_reference

    assert characteristics.RectanglePatch is P.RectanglePatch and characteristics.EllipsePatch is P.EllipsePatch
    assert characteristics.make_patch is P.make_patch and characteristics.BOUNDARY_TOL == P.BOUNDARY_TOL
    assert mp_reference.MPRectangle is P.MPRectangle and mp_reference.MPEllipse is P.MPEllipse
    assert sect4_1_classic.PATCHES is P.PATCHES
    assert friction.Pressure is PatchPressure
    assert characteristics.steady_state is characteristics.steady_deflection


def test_patch_pressure_on_a_line_is_a_pressure_of_xi():
    from brushsym.solvers.friction import make_pressure

    pr = make_pressure("parabolic", "ellipse", A, B, 3000.0)
    line = pr.line(0.5 * B)
    assert isinstance(line, Pressure)
    xl = float(P.half_length("ellipse", A, B, np.array([0.5 * B]))[0])
    assert float(line.length) == pytest.approx(2 * xl, rel=1e-15)
    xi = np.linspace(0.0, 2 * xl, 7)
    assert np.allclose(line(xi), pr(xl - xi, np.full_like(xi, 0.5 * B)), rtol=0, atol=0)
    assert line.check(n=201).rows  # parabolic along the line: concave, zero at both ends
    # zero on the boundary and non-negative, but convex near the ends: refused by Assumption 4.2
    quartic = make_pressure(lambda x, y: (1 - (x / A) ** 2) ** 2 + 0 * y, "rectangle", A, B, 3000.0)
    with pytest.raises(InputError, match="concave"):
        quartic.line(0.0).check(n=201)
    with pytest.raises(InputError, match="built for a patch"):
        PatchPressure("no patch", lambda x, y: x, None, 1.0).line(0.0)
    with pytest.raises(InputError):  # the line y = 2b misses the ellipse: xi_T = 0
        pr.line(2 * B)
    for bad in ("0.01", float("nan"), None):
        with pytest.raises(InputError, match="eta"):
            pr.line(bad)
