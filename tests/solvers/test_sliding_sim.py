"""The bristle-by-bristle simulator with limited friction (brushsym.solvers.sliding): the friction
limit, its limits, its accuracy as stated in its module docstring (exact on the grid without
re-adhesion, second order on the grid with re-adhesion against an exact solution and with a
time-varying slip against itself, first order when interpolated across a kink), bad input."""

import numpy as np
import pytest

from brushsym.errors import InputError
from brushsym.solvers.bristles import simulate_line
from brushsym.solvers.sliding import friction_limit, parabola, simulate_thin_tyre

A, K, MU, QS = 0.075, 4.52e7, 1.0, 3e5
Q = parabola(QS, A)
PCR = 2 * MU * QS / (K * A * A)


def bound(xi):
    return MU * np.maximum(Q(xi), 0.0) / K


def test_friction_limit_projects_onto_the_disc():
    lim = friction_limit(lambda xi: np.full_like(xi, 2.0), mu=0.5, k=1.0, x_leading=1.0)
    x = np.zeros(4)
    ux = np.array([0.3, 2.0, 0.0, -3.0])
    uy = np.array([0.4, 0.0, 0.0, 4.0])
    vx, vy = lim(x, 0.0, ux, uy, 0.0)
    # inside the disc of radius mu q / k = 1: unchanged; outside: radial return onto it
    assert np.allclose([vx[0], vy[0]], [0.3, 0.4]) and vx[2] == 0 and vy[2] == 0
    assert np.allclose(np.hypot(vx[[1, 3]], vy[[1, 3]]), 1.0)
    assert np.allclose(vx[3] / vy[3], -3 / 4)  # the direction is kept
    assert np.all(np.hypot(vx, vy) <= 1.0 + 1e-15)


def test_unlimited_friction_is_the_adhesion_solution():
    """With a friction bound never reached (pure spin below phi_cr = 2.36e6 1/m at mu = 1e6) the
    simulator is the classic simulation and its steady state (42a)."""
    sn = simulate_thin_tyre(0.0, 1.0, Q, 1e6, K, A, 2 * A / 60, [A / 2, 3 * A])
    st = sn[-1]
    assert np.allclose(st.uy, 1.0 * st.xi * (2 * A - st.xi) / 2, rtol=0, atol=1e-15)
    assert not st.sliding[:-1].any()  # the last bristle, at xi = 2a where q_z = 0, may be limited by rounding
    # in the transient the classic simulation (no limit) agrees except next to the trailing
    # edge, where q_z -> 0 and the transient deflection phi s (s - 2a)/2 != 0 must slide
    ref = simulate_line("rectangle", 0.0, 0.0, 0.0, 1.0, 2 * A / 60, [A / 2], a=A, b=A)[0]
    o = np.argsort(ref.xi)
    assert np.allclose(ref.xi[o], sn[0].xi)
    assert np.array_equal(ref.uy[o][:50], sn[0].uy[:50]) and not np.allclose(ref.uy[o][-1:], 0)


def supercritical_exact(phi):
    """Steady state for phi > phi_cr (claim sliding.supercritical_steady)."""
    xc = A + A * np.sqrt(2 * PCR / (phi + PCR))

    def u(z):
        return np.where(z < A, bound(z), np.where(z < xc, bound(A) - phi * (z - A) ** 2 / 2, -bound(z)))
    return u, xc



def test_convergence_order_against_the_supercritical_steady_state():
    """Re-adhesion at xi = a off the grid (odd numbers of bristles): second order in the step."""
    phi = 1.5 * PCR
    u, _ = supercritical_exact(phi)
    ns = [51, 101, 201, 401]
    errs = []
    for n in ns:
        sn = simulate_thin_tyre(0.0, phi, Q, MU, K, A, 2 * A / n, [2.5 * A])[0]
        errs.append(np.max(np.abs(sn.uy - u(sn.xi))) / bound(A))
    slope = np.polyfit(np.log(2 * A / np.asarray(ns, float)), np.log(errs), 1)[0]
    assert 1.8 < slope < 2.2, (slope, errs)
    assert errs[-1] < 1e-4


def test_convergence_order_time_varying_slip():
    """Self-convergence with sigma_y(s) = 0.02 sin(40 s), spin and a partly sliding IC."""
    def sig(s):
        return 0.02 * np.sin(40 * s)

    def ic(z):
        return -0.5 * bound(z)
    ref = simulate_thin_tyre(sig, 0.3 * PCR, Q, MU, K, A, 2 * A / 3072, [A], ic)[0]
    ns = [48, 96, 192]
    errs = [np.max(np.abs(sn.uy - ref.at(sn.xi))) for sn in
            (simulate_thin_tyre(sig, 0.3 * PCR, Q, MU, K, A, 2 * A / n, [A], ic)[0] for n in ns)]
    slope = np.polyfit(np.log(2 * A / np.asarray(ns, float)), np.log(errs), 1)[0]
    assert 1.8 < slope < 2.2, (slope, errs)


def test_exact_on_the_grid_first_order_between_across_the_sliding_edge():
    """Steady lateral slip (no re-adhesion): the bristle values are the closed form min(sigma xi,
    mu q_z/k) to rounding; the linear interpolation ``at`` across the sliding edge, where the slope
    jumps, converges at first order (the slip puts the edge mid-way between two bristles, where the
    interpolation error is largest, J h / 4 for a slope jump J)."""
    ns = [50, 100, 200, 400]
    errs = []
    for n in ns:
        h = 2 * A / n
        edge = (round(0.7 * n) + 0.5) * h
        sig = QS * (2 * A - edge) / (K * A * A)  # sigma xi meets the bound at xi = edge

        def exact(z):
            return np.minimum(sig * z, bound(z))
        st = simulate_thin_tyre(sig, 0.0, Q, MU, K, A, h, [3 * A])[0]
        assert np.max(np.abs(st.uy - exact(st.xi))) <= 1e-12 * bound(A)
        z = np.linspace(edge - h / 2, edge + h / 2, 2001)
        jump = sig - MU * QS * (2 * A - 2 * edge) / (K * A * A)  # the slope jumps by J at the edge
        errs.append(np.max(np.abs(st.at(z) - exact(z))) / jump)
    slope = np.polyfit(np.log(2 * A / np.asarray(ns, float)), np.log(errs), 1)[0]
    assert 0.9 < slope < 1.1, (slope, errs)


def test_sliding_flags_and_the_bound():
    """After a large slip the rear slides on the bound, the front adheres."""
    st = simulate_thin_tyre(0.05, 0.0, Q, MU, K, A, 2 * A / 100, [3 * A])[0]
    assert np.all(np.abs(st.uy) <= bound(st.xi) * (1 + 1e-12) + 1e-18)
    sl = st.sliding
    assert sl[-10:-1].all() and not sl[:5].any()
    assert np.allclose(st.uy[sl], bound(st.xi[sl]))
    # the sliding edge of the steady state: k sigma_y = mu dq/dxi... where sigma_y xi meets the bound
    xs = 2 * A - 0.05 * K * A * A / (MU * QS)
    assert abs(st.xi[np.argmax(sl)] - xs) <= 2 * A / 100 + 1e-12


def test_inadmissible_initial_condition_is_refused():
    with pytest.raises(InputError, match=r"\(48\)"):
        simulate_thin_tyre(0.01, 0.0, Q, MU, K, A, 2 * A / 50, [A], ic=lambda z: 1.5 * bound(z))
    with pytest.raises(InputError, match="semilength"):
        simulate_thin_tyre(0.01, 0.0, Q, MU, K, -A, 2 * A / 50, [A])
