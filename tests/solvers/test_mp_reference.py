"""The arbitrary-precision reference solver of the exact theory
(:mod:`brushsym.solvers.mp_reference`).

It is checked against the classic closed form (42a) in its classic limit, against
the double-precision characteristic solver, against the transient closed form
(33) written here in mpmath, against the geometry of its own trajectories, and
against itself at a higher precision.  The closed forms live in this file only;
the solver never sees them.
"""

import math

import mpmath
import numpy as np
import pytest
from mpmath import mpf

from brushsym.errors import InputError
from brushsym.solvers import characteristics as C
from brushsym.solvers.mp_reference import MPReference, mp_solve

A, B = "0.075", "0.05"
SX, SY = "0.03", "0.05"
PATCHES = ["rectangle", "ellipse"]
TIGHT = mpf("1e-25")  # m, the reference at 30 digits
DOUBLE = 1e-9  # m, against the double-precision solver (observed ~1e-12)


# --------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------
def random_points(patch, n, seed, a=float(A), b=float(B), shrink=1.0):
    rng = np.random.default_rng(seed)
    if patch == "rectangle":
        return list(zip(rng.uniform(-a, a, n) * shrink, rng.uniform(-b, b, n) * shrink))
    r = np.sqrt(rng.uniform(0, 1, n)) * shrink
    th = rng.uniform(0, 2 * np.pi, n)
    return list(zip(a * r * np.cos(th), b * r * np.sin(th)))


def ic_mp(x, y):
    """A polynomial IC (arithmetic only: the same function serves mpf and NumPy)."""
    return 0.002 * (0.075 - x) * (1 + 20 * y), 0.003 * (0.075 - x) * (0.075 + x) * 40 * (y + 0.05)


def udiff(res, ux, uy):
    return max(abs(res.ux - ux), abs(res.uy - uy))


def classic_42a(patch, x, y, sx, sy, phi, a, b):
    """Eq. (42a): u = sigma xi + A_phi [x_L(y) - xi/2, y] xi, xi = x_L(y) - x."""
    xL = a if patch == "rectangle" else a * mpmath.sqrt(max(mpf(0), 1 - (y / b) ** 2))
    xi = xL - x
    return sx * xi - phi * y * xi, sy * xi + phi * (xL - xi / 2) * xi


# --------------------------------------------------------------------------
# (1) the classic limit against (42a)
# --------------------------------------------------------------------------
@pytest.mark.parametrize("patch", PATCHES)
@pytest.mark.parametrize("phi", ["3.33", "-12.5", "0"])
def test_classic_limit_matches_42a(patch, phi):
    ref = MPReference(patch, A, B, SX, SY, phi, classic=True)
    assert ref.phi_gamma == 0 and ref.phi_psi == 0
    with mpmath.workdps(40):
        a, b, sx, sy, ph = (mpf(v) for v in (A, B, SX, SY, phi))
        pts = [(mpf(x), mpf(y)) for x, y in random_points(patch, 12, seed=1)]
        if patch == "rectangle":  # corners, edges, the neutral lateral edges y = +-b (9b)
            pts += [(a, 0), (a, b), (a, -b), (-a, b), (-a, -b), (0, b), (0, -b), (mpf("0.03"), -b), (-a, 0)]
        else:  # the neutral points (0, +-b), the leading and the trailing edge
            pts += [(0, b), (0, -b), (a, 0), (-a, 0)]
            pts += [(sg * a * mpmath.sqrt(1 - mpf(k) ** 2 / 16), mpf(k) / 4 * b)
                    for k in (-3, 1, 2) for sg in (1, -1)]
        for x, y in pts:
            res = ref.solve(x, y)
            assert res.from_leading_edge
            assert udiff(res, *classic_42a(patch, x, y, sx, sy, ph, a, b)) <= TIGHT, (x, y)


def test_classic_lateral_edge_runs_along_it():
    """With a straight velocity field the trajectory along y = b stays in the closed patch
    and enters through x = a after a - x."""
    res = mp_solve("rectangle", "-0.05", B, a=A, b=B, sigma_x=SX, sigma_y=SY, phi="3.33", classic=True)
    with mpmath.workdps(40):
        assert res.edge == "x=a" and res.y0 == mpf(B)
        assert abs(res.elapsed - mpf("0.125")) < TIGHT


# --------------------------------------------------------------------------
# (2) agreement with the double-precision solver
# --------------------------------------------------------------------------
def double(patch, x, y, s, phi, chi_gamma, a=float(A), b=float(B), ic=None):
    P = C.make_patch(patch, a, b)
    m = C.TransportModel.exact(float(SX), float(SY), phi, chi_gamma)
    return C.solve(x, y, s, P, m, ic, full_output=True)


@pytest.mark.parametrize("patch", PATCHES)
@pytest.mark.parametrize("phi", [8.0, -8.0])
def test_agrees_with_double_solver_steady(patch, phi):
    ref = MPReference(patch, A, B, SX, SY, phi, 0.7)
    for x, y in random_points(patch, 10, seed=2):
        res, d = ref.solve(x, y), double(patch, x, y, np.inf, phi, 0.7)
        assert res.from_leading_edge and bool(d.from_leading_edge)
        assert udiff(res, float(d.ux), float(d.uy)) < DOUBLE
        assert abs(res.x0 - float(d.x0)) < 1e-9 and abs(res.y0 - float(d.y0)) < 1e-9
        assert abs(res.elapsed - float(d.elapsed)) < 1e-9


@pytest.mark.parametrize("patch", PATCHES)
@pytest.mark.parametrize("phi,chi_gamma", [(15.0, 1.0), (-15.0, 1.0), (6.0, 0.0), (-20.0, 0.5)])
def test_agrees_with_double_solver_transient(patch, phi, chi_gamma):
    """Strong camber (a = 0.2 m, b|phi_gamma| = 0.75), no camber (chi_gamma = 0), both
    regions P- and P+ of (36), with the IC."""
    a = 0.2
    ref = MPReference(patch, a, B, SX, SY, phi, chi_gamma)
    pts = random_points(patch, 10, seed=3, a=a)
    ss = np.random.default_rng(4).uniform(0, 2.4 * a, len(pts))
    flags = []
    for (x, y), s in zip(pts, ss):
        res, d = ref.solve(x, y, s, ic_mp), double(patch, x, y, s, phi, chi_gamma, a=a, ic=ic_mp)
        assert res.from_leading_edge == bool(d.from_leading_edge)
        assert udiff(res, float(d.ux), float(d.uy)) < DOUBLE
        flags.append(res.from_leading_edge)
    assert 0 < sum(flags) < len(flags)


# --------------------------------------------------------------------------
# (3) the IC and the transient closed form (33)
# --------------------------------------------------------------------------
@pytest.mark.parametrize("patch", PATCHES)
def test_s0_returns_the_ic(patch):
    ref = MPReference(patch, A, B, SX, SY, 8, "0.7")
    for x, y in random_points(patch, 5, seed=5) + [(float(A), 0.0)]:
        res = ref.solve(x, y, 0, ic_mp)
        with mpmath.workdps(ref.wdps):
            ux, uy = ic_mp(mpf(x), mpf(y))
        assert (res.ux, res.uy) == (ux, uy)
        assert not res.from_leading_edge and res.elapsed == 0 and (res.x0, res.y0) == (x, y)


def eq33(x, y, s, ic, sx, sy, phi, chi_gamma):
    """Eqs. (33), (34), (25) with constant slips, in mpmath."""
    pg, pp = chi_gamma * phi, (1 - chi_gamma) * phi
    yc = 1 / pg
    c, sn = mpmath.cos(pg * s), mpmath.sin(pg * s)
    x0, y0 = c * x - sn * (y - yc), sn * x + c * (y - yc) + yc

    def ut(X, Y):
        return -sy / pp - X, sx / pp - Y - 1 / pp

    u0x, u0y = ic(x0, y0)
    tx0, ty0 = ut(x0, y0)
    dx, dy = u0x - tx0, u0y - ty0
    c, sn = mpmath.cos(pp * s), mpmath.sin(pp * s)
    tx, ty = ut(x, y)
    return c * dx - sn * dy + tx, sn * dx + c * dy + ty


@pytest.mark.parametrize("patch", PATCHES)
@pytest.mark.parametrize("phi", ["8", "-8"])
def test_transient_matches_eq33(patch, phi):
    ref = MPReference(patch, A, B, SX, SY, phi, "0.7")
    pts = random_points(patch, 12, seed=6)
    ss = np.random.default_rng(7).uniform(0, 0.06, len(pts))
    n_plus = 0
    with mpmath.workdps(40):
        for (x, y), s in zip(pts, ss):
            res = ref.solve(x, y, s, ic_mp)
            if res.from_leading_edge:
                continue
            n_plus += 1
            ux, uy = eq33(mpf(x), mpf(y), mpf(s), ic_mp, mpf(SX), mpf(SY), mpf(phi), mpf("0.7"))
            assert udiff(res, ux, uy) <= TIGHT
    assert n_plus >= 5


# --------------------------------------------------------------------------
# (4) self-consistency and the geometry of the trajectories
# --------------------------------------------------------------------------
@pytest.mark.parametrize("patch", PATCHES)
def test_more_digits_change_nothing(patch):
    kw = dict(a="0.2", b=B, sigma_x=SX, sigma_y="-0.2", phi="-15", chi_gamma="0.9")
    lo, hi = MPReference(patch, **kw, dps=30), MPReference(patch, **kw, dps=40)
    for (x, y), s in zip(random_points(patch, 4, seed=8, a=0.2), [None, None, 0.1, 0.3]):
        r30, r40 = lo.solve(x, y, s, ic_mp), hi.solve(x, y, s, ic_mp)
        assert udiff(r30, r40.ux, r40.uy) < TIGHT
        assert abs(r30.elapsed - r40.elapsed) < TIGHT


@pytest.mark.parametrize("patch", PATCHES)
@pytest.mark.parametrize("phi", ["15", "-15"])
def test_trajectory_conserves_gamma(patch, phi):
    """x^2 + (y - 1/phi_gamma)^2 is an invariant of (16b): it holds at every node of the
    backward trace, over several steps, to the working precision."""
    ref = MPReference(patch, "0.2", B, SX, SY, phi, 1, dps=40)
    sg = 1 if float(phi) > 0 else -1  # two points whose circles pass above the edge y = -b sgn(phi)
    pts = random_points(patch, 3, seed=9, a=0.2) + [(-0.1, sg * 0.03), (-0.12, sg * 0.035)]
    steps = 0
    with mpmath.workdps(ref.wdps):
        yc = 1 / ref.phi_gamma
        for x, y in pts:
            res = ref.solve(x, y)
            G = [px ** 2 + (py - yc) ** 2 for _, px, py in res.path]
            steps = max(steps, len(G) - 1)
            assert max(abs(g - G[0]) for g in G) < mpf("1e-45")
            assert res.closure < mpf("1e-45")
    assert steps >= 2


def expected_dip_entry(patch, a, b, c, R):
    """Where the circle x^2 + (y - c)^2 = R^2 (26a), c = 1/phi_gamma > 0, meets the bottom of
    the patch at x < 0 closest to x = 0."""
    if patch == "rectangle":
        return -mpmath.sqrt(R ** 2 - (b + c) ** 2), -b
    A2, B1, C0 = a ** 2 / b ** 2 - 1, 2 * c, R ** 2 - c ** 2 - a ** 2
    sq = mpmath.sqrt(B1 ** 2 - 4 * A2 * C0)
    y = min(((-B1 + sq) / (2 * A2), (-B1 - sq) / (2 * A2)), key=lambda v: abs(v + b))
    return -a * mpmath.sqrt(1 - (y / b) ** 2), y


@pytest.mark.parametrize("patch", PATCHES)
@pytest.mark.parametrize("sign", [1, -1])
@pytest.mark.parametrize("dip", ["1e-3", "1e-6", "1e-12", "-1e-12"])
def test_dip_below_edge_first_crossing(patch, sign, dip):
    """A cambered trajectory through x < 0 whose lowest point (x = 0) lies just beyond the
    bottom y = -b sgn(phi_gamma) of the patch (a = 0.2 m, b = 0.05 m, phi_gamma = 15/m; for
    the ellipse a^2 > b (b + 1/|phi_gamma|)): going backward it leaves there, at x0 < 0, and
    comes back further on; the entry point is the first crossing.  The expected point is
    computed here from the circle (26a).  A trajectory that passes just inside enters
    after x = 0 instead."""
    ref = MPReference(patch, "0.2", B, SX, SY, 15 * sign, 1, dps=40)
    with mpmath.workdps(ref.wdps):
        a, b, c = mpf("0.2"), mpf(B), abs(1 / ref.phi_gamma)
        R = c + b + mpf(dip)
        xq = mpf("-0.1")
        yq = sign * (c - mpmath.sqrt(R ** 2 - xq ** 2))
        res = ref.solve(xq, yq)
        if mpf(dip) > 0:
            x0, y0 = expected_dip_entry(patch, a, b, c, R)
            if patch == "rectangle":
                assert res.edge == ("y=-b" if sign > 0 else "y=b")
            assert abs(res.x0 - x0) < TIGHT and abs(res.y0 - sign * y0) < TIGHT
            assert res.x0 < 0
        else:
            assert res.x0 > 0


@pytest.mark.parametrize("patch", PATCHES)
@pytest.mark.parametrize("phi", [8, -8])
def test_leading_edge_points_give_zero(patch, phi):
    """Points of the leading edge (9a), also the corners and the neutral point where the
    backward trajectory leaves at once: Sigma = 0, u = 0."""
    ref = MPReference(patch, A, B, SX, SY, phi, "0.7")
    sg = 1 if phi > 0 else -1
    with mpmath.workdps(ref.wdps):  # the points at the solver's precision
        a, b = mpf(A), mpf(B)
        if patch == "rectangle":
            pts = [(a, 0), (a, mpf("0.02")), (a, b), (a, -b), (mpf("0.03"), sg * b), (-mpf("0.03"), -sg * b),
                   (0, sg * b)]
        else:
            pts = [(a, 0), (0, sg * b)] + [(a * mpmath.cos(t), b * mpmath.sin(t)) for t in (0.4, -1.0)]
    for x, y in pts:
        res = ref.solve(x, y, None)
        assert res.from_leading_edge and res.elapsed < mpf("1e-38"), (x, y)
        assert abs(res.ux) < mpf("1e-38") and abs(res.uy) < mpf("1e-38")
        if patch == "rectangle":
            assert res.elapsed == 0 and res.ux == 0 and res.uy == 0
        assert ref.solve(x, y, "0.01", ic_mp).ux == res.ux  # also in a transient


def test_no_camber_and_no_spin():
    """phi = 0: u = sigma xi; chi_gamma = 0 or 1 exactly: phi_psi or phi_gamma vanish."""
    res = mp_solve("ellipse", "0.01", "0.03", a=A, b=B, sigma_x=SX, sigma_y=SY, phi=0)
    with mpmath.workdps(40):
        xi = mpf(A) * mpmath.sqrt(1 - (mpf("0.03") / mpf(B)) ** 2) - mpf("0.01")
        assert udiff(res, mpf(SX) * xi, mpf(SY) * xi) < TIGHT
    assert MPReference("rectangle", A, B, phi=5, chi_gamma=1).phi_psi == 0
    assert MPReference("rectangle", A, B, phi=5, chi_gamma=0).phi_gamma == 0
    lateral = mp_solve("rectangle", "0", B, a=A, b=B, sigma_x=SX, phi=5, chi_gamma=0)
    with mpmath.workdps(40):
        assert lateral.edge == "x=a" and lateral.y0 == mpf(B)


# --------------------------------------------------------------------------
# (5) input errors
# --------------------------------------------------------------------------
def test_input_errors():
    with pytest.raises(InputError, match=r"a > 0.*Eq\. \(55\)"):
        MPReference("rectangle", -1, B)
    with pytest.raises(InputError, match=r"b > 0.*Eq\. \(65\)"):
        MPReference("ellipse", A, 0)
    with pytest.raises(InputError, match=r"\(54a\)/\(54b\)"):
        MPReference("rectangle", A, B, phi=25, chi_gamma=0.9)  # b |phi_gamma| = 1.125
    with pytest.raises(InputError, match=r"\(54a\)/\(54b\)"):
        MPReference("ellipse", A, B, phi=-20, chi_gamma=1)  # b |phi_gamma| = 1 exactly
    MPReference("rectangle", A, B, phi=25, chi_gamma=0)  # no camber: any spin
    ref = MPReference("rectangle", A, B, SX, SY, 8, "0.7")
    with pytest.raises(InputError, match=r"inside the rectangle.*Eq\. \(55\)"):
        ref.solve("0.0751", 0)
    ref.solve(0.075 * (1 + 1e-13), 0)  # outside by rounding only
    with pytest.raises(InputError, match=r"inside the ellipse.*Eq\. \(65\)"):
        MPReference("ellipse", A, B).solve("0.07", "0.04")
    with pytest.raises(InputError, match=r"s >= 0.*Eq\. \(11\)"):
        ref.solve(0, 0, -0.1)
    with pytest.raises(InputError, match="finite"):
        ref.solve(math.nan, 0)
    with pytest.raises(InputError, match="classic"):
        MPReference("rectangle", A, B, phi=1, chi_gamma=0.5, classic=True)
    with pytest.raises(InputError, match="'rectangle'"):
        MPReference("square", A, B)


# --------------------------------------------------------------------------
# (6) the comparison with the double solver detects a wrong model
# --------------------------------------------------------------------------
class FlippedCamber(MPReference):
    """A deliberately wrong model: the sign of phi_gamma flipped in the velocity field."""

    def velocity(self, x, y, constant=True):
        vx = -self.phi_gamma * y
        if constant:
            vx -= 1
        return vx, self.phi_gamma * x


@pytest.mark.parametrize("patch", PATCHES)
def test_comparison_detects_wrong_model(patch):
    right, wrong = (cls(patch, A, B, SX, SY, 8, "0.7") for cls in (MPReference, FlippedCamber))
    worst_right = worst_wrong = 0
    for x, y in random_points(patch, 6, seed=10):
        d = double(patch, x, y, np.inf, 8.0, 0.7)
        worst_right = max(worst_right, udiff(right.solve(x, y), float(d.ux), float(d.uy)))
        worst_wrong = max(worst_wrong, udiff(wrong.solve(x, y), float(d.ux), float(d.uy)))
    assert worst_right < DOUBLE
    assert worst_wrong > 1e4 * DOUBLE
