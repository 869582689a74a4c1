"""The independent characteristic solver and the bristle simulation against the
closed forms of Sect. 3 and Sect. 4.1.

The closed forms are lambdified HERE, from
:func:`brushsym.derivations.sect4_1_classic.patch_solution`; the solvers never
see them.  For the exact theory (Sect. 3) the test writes the transient
closed form (33)-(34) directly in NumPy and also checks the PDE (15) by finite
differences.
"""

from functools import cache

import numpy as np
import pytest
import sympy as sp

from brushsym.symbolic import symbols as S
from brushsym.derivations.sect4_1_classic import patch_solution
from brushsym.errors import InputError
from brushsym.solvers import characteristics as C
from brushsym.solvers.bristles import simulate_line

A, B = 0.075, 0.05
SX, SY, PHI = 0.03, 0.05, 3.33
PATCHES = ["rectangle", "ellipse"]
# the solver integrates to rtol 1e-11; the observed error is ~1e-15 m on
# deflections of ~1e-2 m
TOL = 1e-11  # m


# --------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------
def leading_edge(patch):
    if patch == "rectangle":
        return lambda y: np.full_like(np.asarray(y, float), A)
    return lambda y: A * np.sqrt(np.clip(1 - (np.asarray(y, float) / B) ** 2, 0, None))


def make_ic(patch):
    """A smooth, non-polynomial IC in patch coordinates vanishing on the leading edge (11)."""
    xL = leading_edge(patch)

    def ic(x, y):
        xi = xL(y) - np.asarray(x, float)
        return 0.002 * xi * (1 + y / B), 0.003 * np.sin(np.pi * xi / (2 * A)) * np.cos(y / B)

    return ic


@cache
def _lambdified(patch, which, flip_spin=False, shift_sign=1):
    """Lambdify u (36), u_minus (42a) or u_plus (42b) in patch coordinates.

    ``flip_spin`` and ``shift_sign`` build deliberately wrong closed forms."""
    d = patch_solution(patch)
    expr = d[which]
    if flip_spin:
        expr = expr.subs(S.phi, -S.phi)
    if shift_sign != 1:
        U0x, U0y = d["U0"]
        expr = expr.subs({U0x(S.s + S.x, S.y): U0x(S.x - S.s, S.y),
                          U0y(S.s + S.x, S.y): U0y(S.x - S.s, S.y)})
    args = (S.x, S.y, S.s, S.sigma_x, S.sigma_y, S.phi, S.a, S.b, "U_x0", "U_y0")
    return sp.lambdify(args, list(expr), modules="numpy")


def closed_form(patch, x, y, s, ic, which="u", **wrong):
    f = _lambdified(patch, which, **wrong)
    ux, uy = f(x, y, s, SX, SY, PHI, A, B, lambda X, Y: ic(X, Y)[0], lambda X, Y: ic(X, Y)[1])
    shape = np.broadcast(x, y, s).shape
    return np.broadcast_to(ux, shape) * 1.0, np.broadcast_to(uy, shape) * 1.0


def random_points(patch, n, seed, shrink=1.0):
    rng = np.random.default_rng(seed)
    if patch == "rectangle":
        return rng.uniform(-A, A, n) * shrink, rng.uniform(-B, B, n) * shrink
    r = np.sqrt(rng.uniform(0, 1, n)) * shrink
    th = rng.uniform(0, 2 * np.pi, n)
    return A * r * np.cos(th), B * r * np.sin(th)


def maxdiff(u, v):
    return max(float(np.max(np.abs(u[0] - v[0]))), float(np.max(np.abs(u[1] - v[1]))))


# --------------------------------------------------------------------------
# classic theory (Sect. 4.1) against (42)
# --------------------------------------------------------------------------
@pytest.mark.parametrize("patch", PATCHES)
def test_classic_transient_matches_closed_form(patch):
    x, y = random_points(patch, 120, seed=1)
    s = np.random.default_rng(2).uniform(0, 2.4 * A, x.size)  # both P- and P+, and s > 2a
    ic = make_ic(patch)
    res = C.classic_u(patch, x, y, s, SX, SY, PHI, A, B, ic=ic, full_output=True)
    ref = closed_form(patch, x, y, s, ic)
    assert maxdiff((res.ux, res.uy), ref) < TOL
    # both regions of (36) are exercised, and the solver's split is the travelling edge xi = s
    xi = leading_edge(patch)(y) - x
    assert 10 < res.from_leading_edge.sum() < x.size - 10
    assert np.array_equal(res.from_leading_edge, xi < s)
    assert np.max(res.closure) < 1e-12


@pytest.mark.parametrize("patch", PATCHES)
def test_classic_steady_state_matches_closed_form(patch):
    x, y = random_points(patch, 100, seed=3)
    ic = make_ic(patch)
    num = C.classic_u_steady(patch, x, y, SX, SY, PHI, A, B)
    assert maxdiff(num, closed_form(patch, x, y, 0.0, ic, which="u_minus")) < TOL
    # the transient has extinguished at s = 2a (text after Eq. 42)
    after = C.classic_u(patch, x, y, 2 * A, SX, SY, PHI, A, B, ic=ic)
    assert maxdiff(after, num) < TOL


@pytest.mark.parametrize("patch", PATCHES)
def test_classic_at_s0_is_the_ic_and_vanishes_on_leading_edge(patch):
    ic = make_ic(patch)
    x, y = random_points(patch, 20, seed=4)
    assert maxdiff(C.classic_u(patch, x, y, 0.0, SX, SY, PHI, A, B, ic=ic), ic(x, y)) == 0.0
    yl = np.linspace(-0.95 * B, 0.95 * B, 9)
    ul = C.classic_u(patch, leading_edge(patch)(yl), yl, 0.05, SX, SY, PHI, A, B, ic=ic)
    assert maxdiff(ul, (0.0, 0.0)) < 1e-14


@pytest.mark.parametrize("method", [{}, dict(method="rk4", h=0.01)], ids=["DOP853", "rk4"])
@pytest.mark.parametrize("patch", PATCHES)
def test_classic_on_the_boundary(patch, method):
    """Corners, leading/trailing edges, the neutral lateral edges of the rectangle and the
    neutral points (0, +-b) of the ellipse (9b), where the backward trajectory runs along or
    touches the boundary."""
    if patch == "rectangle":
        x = np.array([A, A, A, -A, -A, 0.0, 0.0, 0.03, -0.04, A])
        y = np.array([0.0, B, -B, B, 0.0, B, -B, B, -B, 0.02])
        tol = TOL
    else:
        th = np.linspace(0, 2 * np.pi, 13)
        x, y = A * np.cos(th), B * np.sin(th)
        tol = 1e-9  # tangential exit at the neutral points: error ~ sqrt(rounding)
    ic = make_ic(patch)
    for s in (0.02, 0.2):
        num = C.classic_u(patch, x, y, s, SX, SY, PHI, A, B, ic=ic, **method)
        assert maxdiff(num, closed_form(patch, x, y, s, ic)) < tol


@pytest.mark.parametrize("patch", PATCHES)
def test_classic_rk4_is_exact(patch):
    """Straight characteristics and a rate linear in varsigma: RK4 is exact up to rounding,
    however coarse the step."""
    x, y = random_points(patch, 60, seed=5)
    s = np.random.default_rng(6).uniform(0, 2.2 * A, x.size)
    ic = make_ic(patch)
    num = C.classic_u(patch, x, y, s, SX, SY, PHI, A, B, ic=ic, method="rk4", h=0.04)
    assert maxdiff(num, closed_form(patch, x, y, s, ic)) < TOL


def test_classic_time_varying_slip():
    """sigma_y(s) = c sin(omega s): u_y = int_{s0}^{s} sigma_y, s0 = max(0, s - xi) (16c)."""
    c, om = 0.05, 40.0
    x, y = random_points("rectangle", 50, seed=7)
    s = np.random.default_rng(8).uniform(0, 0.3, x.size)
    s0 = np.maximum(0.0, s - (A - x))
    ref = c / om * (np.cos(om * s0) - np.cos(om * s))
    ux, uy = C.classic_u("rectangle", x, y, s, 0.0, lambda t: c * np.sin(om * t), 0.0, A, B)
    assert np.max(np.abs(uy - ref)) < TOL and np.max(np.abs(ux)) == 0.0


# --------------------------------------------------------------------------
# exact theory (Sect. 3)
# --------------------------------------------------------------------------
SXE, SYE, PHIE, CHIG = 0.03, 0.05, 8.0, 0.7


def exact_transient(x, y, s, ic):
    """Eqs. (33), (34), (25) with constant slips, written here in NumPy."""
    pg, pp = CHIG * PHIE, (1 - CHIG) * PHIE
    yc = 1 / pg  # cambering centre (22)
    c, sn = np.cos(pg * s), np.sin(pg * s)
    x0 = c * x - sn * (y - yc)  # (34): R_gamma^{-1}(s) (x - x_C) + x_C
    y0 = sn * x + c * (y - yc) + yc

    def ut(X, Y):  # (25): -A_psi^{-1} sigma - x + x_Cpsi, x_Cpsi = (0, -1/phi_psi)
        return -SYE / pp - X, SXE / pp - Y - 1 / pp

    u0x, u0y = ic(x0, y0)
    tx0, ty0 = ut(x0, y0)
    dx, dy = u0x - tx0, u0y - ty0
    c, sn = np.cos(pp * s), np.sin(pp * s)  # R_psi(s), (21b)
    tx, ty = ut(x, y)
    return c * dx - sn * dy + tx, sn * dx + c * dy + ty


def exact_model():
    return C.TransportModel.exact(SXE, SYE, PHIE, CHIG)


@pytest.mark.parametrize("patch", PATCHES)
def test_exact_transient_matches_eq33(patch):
    x, y = random_points(patch, 120, seed=9)
    s = np.random.default_rng(10).uniform(0, 0.09, x.size)
    P = C.make_patch(patch, A, B)
    ic = make_ic(patch)
    res = C.solve(x, y, s, P, exact_model(), ic, full_output=True)
    plus = ~res.from_leading_edge  # (33) holds in P+ only
    assert plus.sum() > 30
    ref = exact_transient(x[plus], y[plus], s[plus], ic)
    assert maxdiff((res.ux[plus], res.uy[plus]), ref) < TOL


@pytest.mark.parametrize("patch", PATCHES)
@pytest.mark.parametrize("s", [np.inf, 0.06])
def test_exact_solution_satisfies_pde15(patch, s):
    """Central differences of the numerical solution satisfy (15) with the velocity (2a)."""
    x, y = random_points(patch, 12, seed=11, shrink=0.7)
    P = C.make_patch(patch, A, B)
    m = exact_model()
    ic = make_ic(patch) if np.isfinite(s) else None
    d = 1e-5

    def U(xx, yy, ss):
        return np.array(C.solve(xx, yy, ss, P, m, ic))

    u = U(x, y, s)
    du_dx = (U(x + d, y, s) - U(x - d, y, s)) / (2 * d)
    du_dy = (U(x, y + d, s) - U(x, y - d, s)) / (2 * d)
    du_ds = (U(x, y, s + d) - U(x, y, s - d)) / (2 * d) if np.isfinite(s) else 0.0
    pg, pp = CHIG * PHIE, (1 - CHIG) * PHIE
    vx, vy = -1 + pg * y, -pg * x
    lhs = du_ds + vx * du_dx + vy * du_dy
    rhs = np.array([SXE - PHIE * y - pp * u[1], SYE + PHIE * x + pp * u[0]])
    assert np.max(np.abs(lhs - rhs)) < 1e-6  # rates of order 0.1-0.5


# --------------------------------------------------------------------------
# convergence order of the fixed-step integrator
# --------------------------------------------------------------------------
HS = np.array([0.04, 0.02, 0.01, 0.005])


def _order(errs):
    return np.polyfit(np.log(HS), np.log(errs), 1)[0]


def test_rk4_order_exact_transient():
    """Exact theory in P+ (no boundary crossing) against (33): slope ~4."""
    x, y = random_points("rectangle", 200, seed=12)
    s = np.random.default_rng(13).uniform(0.02, 0.09, x.size)
    P, m, ic = C.RectanglePatch(A, B), exact_model(), make_ic("rectangle")
    res = C.solve(x, y, s, P, m, ic, full_output=True)
    plus = ~res.from_leading_edge
    x, y, s = x[plus], y[plus], s[plus]
    ref = exact_transient(x, y, s, ic)
    errs = [maxdiff(C.solve(x, y, s, P, m, ic, method="rk4", h=h), ref) for h in HS]
    assert errs[-1] < 1e-9
    assert 3.7 < _order(errs) < 4.3


def test_rk4_order_exact_steady_state_with_exits():
    """Exact theory steady state: every trajectory crosses the boundary (event located on
    the RK4 step); reference is the tight adaptive solution; slope ~4."""
    x, y = random_points("ellipse", 25, seed=14, shrink=0.9)
    P, m = C.EllipsePatch(A, B), exact_model()
    ref = C.steady_deflection(x, y, P, m, rtol=1e-13, atol=1e-16)
    errs = [maxdiff(C.steady_deflection(x, y, P, m, method="rk4", h=h), ref) for h in HS]
    assert 3.6 < _order(errs) < 4.4


def test_rk4_order_classic_time_varying_slip():
    c, om = 0.05, 40.0
    x, y = random_points("rectangle", 40, seed=15)
    s = np.random.default_rng(16).uniform(0, 0.3, x.size)
    s0 = np.maximum(0.0, s - (A - x))
    ref = c / om * (np.cos(om * s0) - np.cos(om * s))
    errs = [np.max(np.abs(C.classic_u("rectangle", x, y, s, 0.0, lambda t: c * np.sin(om * t), 0.0,
                                      A, B, method="rk4", h=h)[1] - ref)) for h in HS]
    assert 3.7 < _order(errs) < 4.3


# --------------------------------------------------------------------------
# the comparison detects wrong closed forms
# --------------------------------------------------------------------------
@pytest.mark.parametrize("patch", PATCHES)
@pytest.mark.parametrize("wrong", [dict(flip_spin=True), dict(shift_sign=-1)],
                         ids=["spin-sign-flipped", "ic-shift-reversed"])
def test_comparison_detects_wrong_closed_form(patch, wrong):
    x, y = random_points(patch, 60, seed=17)
    s = np.random.default_rng(18).uniform(0, 2.2 * A, x.size)
    ic = make_ic(patch)
    num = C.classic_u(patch, x, y, s, SX, SY, PHI, A, B, ic=ic)
    assert maxdiff(num, closed_form(patch, x, y, s, ic)) < TOL
    assert maxdiff(num, closed_form(patch, x, y, s, ic, **wrong)) > 1e5 * TOL


# --------------------------------------------------------------------------
# the generated evaluators, once they exist
# --------------------------------------------------------------------------
@pytest.mark.parametrize("patch", PATCHES)
def test_generated_evaluator_matches_solver(patch):
    gen = pytest.importorskip("brushsym.numeric.brushsym_numeric")
    x, y = random_points(patch, 80, seed=19)
    s = np.random.default_rng(20).uniform(0, 2.2 * A, x.size)
    ic = make_ic(patch)
    num = C.classic_u(patch, x, y, s, SX, SY, PHI, A, B, ic=ic)
    out = getattr(gen, f"classic_u_{patch}")(x, y, s, SX, SY, PHI, A, B, ic)
    assert maxdiff(num, out) < TOL
    if patch == "rectangle" and hasattr(gen, "classic_u_steady_rectangle"):
        st = gen.classic_u_steady_rectangle(x, y, SX, SY, PHI, A, B)
        assert maxdiff(C.classic_u_steady(patch, x, y, SX, SY, PHI, A, B), st) < TOL


# --------------------------------------------------------------------------
# bristle-by-bristle simulation
# --------------------------------------------------------------------------
@pytest.mark.parametrize("patch", PATCHES)
@pytest.mark.parametrize("eta_rel", [0.0, 0.6])
def test_bristles_reproduce_eq42(patch, eta_rel):
    eta = eta_rel * B
    ic = make_ic(patch)
    snaps = simulate_line(patch, eta, SX, SY, PHI, 2 * A / 240, [0.0, 0.03, 0.1, 0.2], ic, a=A, b=B)
    for sn in snaps:
        assert sn.xi[0] == 0.0 and sn.ux[0] == 0.0 and sn.uy[0] == 0.0  # BC (40)
        ref = closed_form(patch, sn.x, np.full_like(sn.x, eta), sn.s, ic)
        assert maxdiff((sn.ux, sn.uy), ref) < TOL


def test_bristles_agree_with_characteristics_for_time_varying_spin():
    """Midpoint rule in s: second order; both independent solvers agree."""
    ph = lambda t: 3.0 * np.cos(25.0 * t)  # noqa: E731
    sn = simulate_line("rectangle", 0.01, SX, SY, ph, 2 * A / 600, [0.12], None, a=A, b=B)[0]
    xs, uxs, uys = sn.x[::15], sn.ux[::15], sn.uy[::15]
    ux, uy = C.classic_u("rectangle", xs, np.full_like(xs, 0.01), sn.s, SX, SY, ph, A, B)
    assert maxdiff((uxs, uys), (ux, uy)) < 1e-7


# --------------------------------------------------------------------------
# input checking
# --------------------------------------------------------------------------
def test_input_errors():
    with pytest.raises(InputError, match="inside the rectangle"):
        C.classic_u("rectangle", 0.08, 0.0, 0.1, SX, SY, PHI, A, B)
    with pytest.raises(InputError, match="inside the ellipse"):
        C.classic_u("ellipse", 0.07, 0.04, 0.1, SX, SY, PHI, A, B)
    with pytest.raises(InputError, match="s >= 0"):
        C.classic_u("rectangle", 0.0, 0.0, -0.1, SX, SY, PHI, A, B)
    with pytest.raises(InputError, match="a > 0"):
        C.RectanglePatch(-1.0, B)
    with pytest.raises(InputError, match="constant inputs"):
        C.classic_u_steady("rectangle", 0.0, 0.0, SX, lambda t: t, PHI, A, B)
    with pytest.raises(InputError, match="h > 0"):
        C.classic_u("rectangle", 0.0, 0.0, 0.1, SX, SY, PHI, A, B, method="rk4")


def test_shapes_broadcast():
    x = np.linspace(-A, A, 7)[:, None]
    y = np.array([-B, 0.0, B])[None, :]
    ux, uy = C.classic_u("rectangle", x, y, 0.05, SX, SY, PHI, A, B)
    assert ux.shape == uy.shape == (7, 3)


@pytest.mark.parametrize("depth", [1e-4, 1e-6, 1e-8])
def test_backtrace_sees_a_shallow_dip_out_of_the_patch(depth):
    """A characteristic that leaves the rectangle through y = -b and comes back within one step
    of the integrator (its circle about the cambering centre dips below y = -b by ``depth``):
    the bristle re-enters there undeformed, as the closed form (62c, region P3) says; the exit
    event alone, evaluated at the ends of the steps, would trace it back to x = a."""
    import brushsym.solvers.characteristics as C
    from brushsym.numeric import brushsym_numeric as bn

    a, b, phi = 0.075, 0.05, 10.0  # pure camber, centre (0, 1/phi)
    R = 1 / phi + b + depth
    xq = -0.06
    yq = 1 / phi - np.sqrt(R ** 2 - xq ** 2)
    m = C.TransportModel.exact(sigma_x=0.05, sigma_y=0.1, phi=phi, chi_gamma=1.0)
    got = C.solve(np.array([xq]), np.array([yq]), np.inf, C.RectanglePatch(a, b), m, full_output=True)
    ref = bn.exact_u_steady_rectangle(np.array([xq]), np.array([yq]), 0.05, 0.1, phi, 1.0, a, b)
    assert abs(got.ux[0] - ref.ux[0]) < 1e-9 and abs(got.uy[0] - ref.uy[0]) < 1e-9
    # the entry point is on y = -b, near x = 0, not on the leading edge x = a
    assert abs(got.y0[0] + b) < 1e-9 and abs(got.x0[0]) < 2 * np.sqrt(2 * R * depth)
