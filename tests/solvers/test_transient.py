"""The transient solver with limited friction (brushsym.solvers.transient) against every closed form
it contains: the classic transient (36), (42) and the exact transient (31)-(36) in full adhesion,
the one-dimensional sliding solutions (43)-(53), the steady state with limited friction of
brushsym.solvers.friction, the bristle simulation with a time-varying slip; its convergence order;
its self-checks and input validation; wrong variants of the solver that these tests catch."""

import dataclasses
import json
import math

import numpy as np
import pytest

from brushsym.errors import InputError
from brushsym.numeric import brushsym_numeric as bn
from brushsym.solvers import friction as fr
from brushsym.solvers import transient as tr
from brushsym.solvers.sliding import parabola, simulate_thin_tyre

A, B, FZ, KK, MU = 0.075, 0.05, 3000.0, 4.52e7, 1.0
QS = 3 * FZ / (8 * A * B)  # peak of the parabolic pressure on the rectangle, on the row y = 0
PCR = 2 * MU * QS / (KK * A * A)


def _ic_rect(a, b):
    """An admissible IC vanishing on the whole boundary (so on the leading edge of either theory)."""
    return lambda x, y: (2e-5 * (a * a - x * x) * (b * b - y * y) / (a * b) ** 2,
                         1e-4 * (a * a - x * x) * (b * b - y * y) / (a * b) ** 2)


def _ic_ell(a, b):
    return lambda x, y: (2e-5 * np.clip(1 - (x / a) ** 2 - (y / b) ** 2, 0, None),
                         1e-4 * np.clip(1 - (x / a) ** 2 - (y / b) ** 2, 0, None))


INP = dict(sigma_x=0.02, sigma_y=-0.03, phi=3.0, chi_gamma=0.5)


def _run(model, nsteps, ds, inp, state=None):
    st = model.state() if state is None else state
    for _ in range(nsteps):
        st = tr.step(model, st, ds, inp)
    return st


# ------------------------------------------------------------------ full adhesion, classic
def test_classic_adhesion_exact_on_the_rectangle_and_extinction_of_the_ic():
    """dx = ds on the rectangle: the transient (36), (42b) at the nodes to rounding, inside the IC
    region (s < 2a) and after its extinction (s > 2a, the steady state (42a))."""
    a, b, n = 0.05, 0.04, 40
    ic = _ic_rect(a, b)
    M = tr.TransientModel("classic", "rectangle", mu=np.inf, k=2e7, a=a, b=b, Fz=FZ, grid=(n, 6))
    st = M.state(*ic(M.x0, M.y0))
    ds = 2 * a / n
    st = _run(M, 30, ds, INP, st)
    ux, uy = bn.classic_u_rectangle(M.x0, M.y0, st.s, 0.02, -0.03, 3.0, a, b, ic)
    scale = float(np.max(np.abs(uy)))
    assert np.max(np.abs(st.ux - ux)) < 1e-12 * scale and np.max(np.abs(st.uy - uy)) < 1e-12 * scale
    # the IC is still present at s = 30 ds < 2a: it matters
    st0 = _run(M, 30, ds, INP)
    assert np.max(np.abs(st0.uy - st.uy)) > 1e-3 * scale
    st = _run(M, 12, ds, INP, st)  # s = 42 ds > 2a
    ux, uy = bn.classic_u_steady_rectangle(M.x0, M.y0, 0.02, -0.03, 3.0, a, b)
    assert np.max(np.abs(st.ux - ux)) < 1e-12 * scale and np.max(np.abs(st.uy - uy)) < 1e-12 * scale
    Fx, Fy, Mz, sf = tr.forces(M, st)
    ref = bn.classic_forces_rectangle(0.02, -0.03, 3.0, 2e7, a, b)
    assert abs(Fx - ref.Fx) < 1e-9 * abs(ref.Fx) and abs(Fy - ref.Fy) < 1e-9 * abs(ref.Fy)
    assert abs(Mz - ref.Mz) < 1e-9 * abs(ref.Mz) and sf == 0.0


def test_classic_adhesion_on_the_ellipse_converges():
    """Rows of different length: the foot is interpolated; the error (largest at the kink xi = s of
    the transient, first order there) falls with the grid, the forces to 1e-3."""
    a, b = 0.05, 0.04
    ic = _ic_ell(a, b)
    errs = []
    for n in (20, 40):
        M = tr.TransientModel("classic", "ellipse", mu=np.inf, k=2e7, a=a, b=b, Fz=FZ, grid=(n, 8))
        st = _run(M, 3 * n // 4, 2 * a / n, INP, M.state(*ic(M.x0, M.y0)))
        ux, uy = bn.classic_u_ellipse(M.x0, M.y0, st.s, 0.02, -0.03, 3.0, a, b, ic)
        errs.append(np.max(np.hypot(st.ux - ux, st.uy - uy)) / np.max(np.hypot(ux, uy)))
    assert errs[1] < 0.7 * errs[0] and errs[1] < 0.02
    st = _run(M, 2 * 40, 2 * a / 40, INP, st)
    ref = bn.classic_forces_ellipse(0.02, -0.03, 3.0, 2e7, a, b)
    Fx, Fy, Mz, _ = tr.forces(M, st)
    assert math.hypot(Fx - ref.Fx, Fy - ref.Fy) < 1e-3 * math.hypot(ref.Fx, ref.Fy)


# ------------------------------------------------------------------ full adhesion, exact
@pytest.mark.parametrize("patch", ["rectangle", "ellipse"])
def test_exact_adhesion_transient_and_steady(patch):
    """The exact transient (31)-(36) (generated evaluators) after a step in the inputs from an IC,
    and the steady forces of App. A once the IC has left the patch."""
    a, b = 0.05, 0.04
    ic = _ic_rect(a, b) if patch == "rectangle" else _ic_ell(a, b)
    M = tr.TransientModel("exact", patch, mu=np.inf, k=2e7, a=a, b=b, Fz=FZ, grid=(32, 16))
    ds = 2 * a / 32
    st = _run(M, 16, ds, INP, M.state(*ic(M.x0, M.y0)))
    f = bn.exact_u_rectangle if patch == "rectangle" else bn.exact_u_ellipse
    r = f(M.x0, M.y0, st.s, *INP.values(), a, b, ic)
    # the forces of the transient field (same quadrature) agree to 1 %
    qx, qy = 2e7 * r.ux, 2e7 * r.uy
    w = M.weights(a)
    Fref = np.array([np.sum(w * qx), np.sum(w * qy)])
    Fx, Fy, _, _ = tr.forces(M, st)
    assert np.hypot(Fx - Fref[0], Fy - Fref[1]) < 1e-2 * np.hypot(*Fref)
    st = _run(M, 56, ds, INP, st)
    g = bn.exact_forces_rectangle if patch == "rectangle" else bn.exact_forces_ellipse
    ref = g(*INP.values(), 2e7, a, b)
    Fx, Fy, Mz, _ = tr.forces(M, st)
    assert math.hypot(Fx - ref.Fx, Fy - ref.Fy) < 1e-2 * math.hypot(ref.Fx, ref.Fy)
    assert abs(Mz - ref.Mz) < 2e-2 * abs(ref.Mz)


def test_exact_adhesion_convergence_order_in_the_grid():
    """Error of the steady forces (exact ellipse, mu = inf) against the closed form as n and m
    double together (ds = 2a/n): observed order between 2 and 4.5 (the scheme: BDF2 in s, cubic
    interpolation, Simpson and Gauss-Lobatto quadrature; about 3.5 measured)."""
    a, b = 0.05, 0.04
    ref = bn.exact_forces_ellipse(*INP.values(), 2e7, a, b)
    errs = []
    for n, m in ((16, 8), (32, 16)):
        M = tr.TransientModel("exact", "ellipse", mu=np.inf, k=2e7, a=a, b=b, Fz=FZ, grid=(n, m))
        st = _run(M, int(2.2 * n), 2 * a / n, INP)
        Fx, Fy, _, _ = tr.forces(M, st)
        errs.append(math.hypot(Fx - ref.Fx, Fy - ref.Fy))
    order = math.log2(errs[0] / errs[1])
    assert 2.0 <= order <= 4.5, (errs, order)


# ------------------------------------------------------------------ one-dimensional sliding
def _line(n):
    return tr.TransientModel("classic", "rectangle", mu=MU, k=KK, a=A, b=B, Fz=FZ, grid=(n, 1))


def _sliding_cases():
    cat = lambda s0: (lambda z: np.clip(s0 * np.asarray(z, float), -MU * parabola(QS, A)(z) / KK,
                                        MU * parabola(QS, A)(z) / KK))
    return [("lateral", 0.03, 0.0, cat(0.12)),           # Fig. 4
            ("lateral", 0.15, 0.0, cat(-0.15)),          # Fig. 3
            ("spin", 0.0, 0.9 * PCR, lambda z: -0.6 * PCR * np.asarray(z) * (2 * A - np.asarray(z)) / 2),  # Fig. 5
            ("spin", 0.0, PCR, lambda z: 0 * np.asarray(z, float)),    # critical spin
            ("combined", 0.01, 0.5 * PCR, lambda z: 0 * np.asarray(z, float))]


def _closed(case, xi, s, sy, ph, ic):
    args = [xi, s] + ([sy] if case != "spin" else []) + ([ph] if case != "lateral" else [])
    return getattr(bn, f"sliding_u_{case}")(*args, A, KK, MU, QS, lambda z: (ic(z),)).uy


def _sliding_error(n=60, cases=None):
    worst = 0.0
    for case, sy, ph, ic in (cases or _sliding_cases()):
        M = _line(n)
        st = M.state(uy=lambda x, y: ic(A - x))
        s = np.arange(n + 1) * (2 * A / n)
        r = tr.simulate(M, s, 0.0, sy, ph, state=st, snapshots=[n // 3, 2 * n // 3, n])
        for sn in r.snapshots:
            cf = _closed(case, A - M.x0[0], sn.s, sy, ph, ic)
            worst = max(worst, float(np.max(np.abs(cf - sn.uy[0]))))
    return worst / (MU * QS / KK)


def test_one_dimensional_sliding_closed_forms_exact_on_the_grid():
    """Sect. 4.2 (45)-(53), Figs. 3-5 and the critical spin: the line solver reproduces the closed
    forms at its nodes to rounding (no re-adhesion: the return map is the closed form's value)."""
    assert _sliding_error() < 1e-12


def test_a_flipped_spin_sign_is_caught(monkeypatch):
    orig = tr._forcing
    monkeypatch.setattr(tr, "_forcing", lambda x, y, sx, sy, ph: orig(x, y, sx, sy, -ph))
    assert _sliding_error(cases=_sliding_cases()[2:3]) > 1e-2


def test_no_projection_is_caught_by_the_bound_self_check(monkeypatch):
    monkeypatch.setattr(tr, "_return_map", lambda vx, vy, Tx, Ty, e, c, bound, K: (vx, vy, np.zeros(vx.shape, bool)))
    M = _line(40)
    with pytest.raises(InputError, match="friction bound"):
        tr.simulate(M, np.arange(41) * (2 * A / 40), 0.0, 0.1, 0.0)


# ------------------------------------------------------------------ steady state with friction
@pytest.mark.parametrize("theory,patch,grid,sx,sy", [
    ("classic", "rectangle", (80, 32), -0.1, 0.05),
    ("exact", "ellipse", (40, 16), -0.1, 0.05),
])
def test_constant_inputs_converge_to_the_steady_state(theory, patch, grid, sx, sy):
    """Figs. 1-2 tyre (phi = 3.33 1/m, chi_gamma = 0.9): the transient run settles on the forces of
    brushsym.solvers.friction.steady_state within 1e-3 of |F|."""
    P = dict(Fz=FZ, a=A, b=B, mu=MU, k=KK)
    ref = fr.steady_forces(theory, patch, sx, sy, 3.33, 0.9, pressure="parabolic", n=256, **P)
    M = tr.TransientModel(theory, patch, grid=grid, pressure="parabolic", **P)
    n = grid[0]
    # the classic field is steady once every bristle has entered (two steps more for BDF2)
    s = np.arange((n + 4 if theory == "classic" else int(2.6 * n)) + 1) * (2 * A / n)
    r = tr.simulate(M, s, sx, sy, 3.33, 0.9)
    F = math.hypot(ref[0], ref[1])
    assert math.hypot(r.Fx[-1] - ref[0], r.Fy[-1] - ref[1]) < 1e-3 * F
    assert math.hypot(r.Fx[-1] - r.Fx[-2], r.Fy[-1] - r.Fy[-2]) < 1e-9 * F  # settled
    assert 0 < r.sliding_fraction[-1] < 1


def test_anisotropic_stiffness_matches_the_steady_march():
    K = np.array([[4.52e7, 0.0], [0.0, 2.5e7]])
    P = dict(Fz=FZ, a=A, b=B, mu=MU, k=K)
    ref = fr.steady_forces("classic", "rectangle", 0.02, 0.03, 3.33, 0.9, pressure="parabolic", n=256, **P)
    M = tr.TransientModel("classic", "rectangle", grid=(60, 16), pressure="parabolic", **P)
    r = tr.simulate(M, np.arange(65) * (2 * A / 60), 0.02, 0.03, 3.33)
    assert math.hypot(r.Fx[-1] - ref[0], r.Fy[-1] - ref[1]) < 3e-3 * math.hypot(ref[0], ref[1])


# ------------------------------------------------------------------ bristle simulation, varying slip
def test_time_varying_slip_against_the_bristle_simulation():
    """A sinusoidal lateral slip with limited friction (sliding and re-adhesion): the line solver
    and the bristle-by-bristle simulator (brushsym.solvers.sliding) agree within their
    discretisation error, which falls with the step."""
    sy = lambda s: 0.08 * np.sin(2 * np.pi * s / 0.4)
    diffs = []
    for n in (40, 80):
        ds = 2 * A / n
        s = np.arange(2 * n + 1) * ds
        M = _line(n)
        r = tr.simulate(M, s, 0.0, sy(s), 0.0, snapshots=[2 * n])
        sn = simulate_thin_tyre(lambda t: float(sy(t)), 0.0, parabola(QS, A), MU, KK, A, ds, [s[-1]])[0]
        u = np.interp(sn.xi, A - M.x0[0], r.snapshots[0].uy[0])
        diffs.append(np.max(np.abs(u - sn.uy)) / (MU * QS / KK))
    assert diffs[1] < 0.6 * diffs[0] and diffs[1] < 0.05, diffs


# ------------------------------------------------------------------ load step: a(s)
def test_load_step_settles_on_the_new_patch():
    """Fz and a step up (a -> 1.2 a): the leading edge moves, the bristles in front enter with
    u = 0; in full adhesion the forces settle on the classic closed form of the new patch."""
    a, b, n = 0.05, 0.04, 40
    M = tr.TransientModel("classic", "rectangle", mu=np.inf, k=2e7, a=a, b=b, Fz=FZ, grid=(n, 6))
    ds = 2 * a / n
    s = np.arange(5 * n + 1) * ds
    aa = np.where(s < 2.5 * a, a, 1.2 * a)
    r = tr.simulate(M, s, 0.02, -0.03, 3.0, a=aa, Fz=np.where(s < 2.5 * a, FZ, 1.44 * FZ))
    old = bn.classic_forces_rectangle(0.02, -0.03, 3.0, 2e7, a, b)
    new = bn.classic_forces_rectangle(0.02, -0.03, 3.0, 2e7, 1.2 * a, b)
    k0 = int(np.argmax(s >= 2.5 * a)) - 1
    assert abs(r.Fy[k0] - old.Fy) < 1e-9 * abs(old.Fy)
    assert abs(r.Fy[-1] - new.Fy) < 1e-3 * abs(new.Fy) and abs(r.Mz[-1] - new.Mz) < 2e-3 * abs(new.Mz)


# ------------------------------------------------------------------ state, self-checks, inputs
def test_restart_from_json_continues_bit_for_bit():
    M = tr.TransientModel("exact", "ellipse", mu=MU, k=KK, a=A, b=B, Fz=FZ, pressure="paraboloid", grid=(16, 12))
    s = np.arange(31) * (2 * A / 16)
    whole = tr.simulate(M, s, 0.05, 0.1, 2.0, 0.5)
    first = tr.simulate(M, s[:16], 0.05, 0.1, 2.0, 0.5)
    d = json.loads(json.dumps(first.state.to_dict()))
    st = tr.TransientState.from_dict(d, M)
    second = tr.simulate(M, s[15:], 0.05, 0.1, 2.0, 0.5, state=st)
    assert np.array_equal(second.Fy, whole.Fy[15:]) and np.array_equal(second.Mz, whole.Mz[15:])
    c = st.copy()
    c.ux[0, 0] = 1.0
    assert st.ux[0, 0] != 1.0
    # a saved state that violates the bound, or holds text, is refused
    bad = json.loads(json.dumps(d))
    bad["uy"][3][5] = 1.0
    with pytest.raises(InputError, match="friction bound"):
        tr.TransientState.from_dict(bad, M)
    bad["uy"][3][5] = "0.0"
    with pytest.raises(InputError, match="real numbers"):
        tr.TransientState.from_dict(bad, M)


def test_inadmissible_initial_state_is_refused():
    M = _line(20)
    with pytest.raises(InputError, match=r"friction bound.*Eq. \(11\)"):
        M.state(uy=lambda x, y: np.full_like(x, 1e-3))


@pytest.mark.parametrize("kw,match", [
    (dict(sigma_y=[0.0, np.nan, 0.0]), "sigma_y finite"),
    (dict(s=[0.0, 0.01, 0.01]), "s strictly increasing"),
    (dict(phi="3"), "phi real numbers"),
    (dict(a=[0.075, -1.0, 0.075]), "a > 0"),
])
def test_bad_inputs_are_refused_before_work(kw, match):
    M = _line(20)
    args = dict(s=[0.0, 0.01, 0.02], sigma_y=0.1, phi=0.0)
    args.update(kw)
    s = args.pop("s")
    with pytest.raises(InputError, match=match):
        tr.simulate(M, s, **args)


def test_bad_model_and_spin_beyond_the_cambering_centre():
    with pytest.raises(InputError, match="theory"):
        tr.TransientModel("exakt", "rectangle", mu=1, k=KK, a=A, b=B, Fz=FZ)
    with pytest.raises(InputError, match="columns n even"):
        tr.TransientModel("classic", "rectangle", mu=1, k=KK, a=A, b=B, Fz=FZ, grid=(15, 4))
    with pytest.raises(InputError, match="mu > 0"):
        tr.TransientModel("classic", "rectangle", mu=0, k=KK, a=A, b=B, Fz=FZ)
    M = tr.TransientModel("exact", "rectangle", mu=1, k=KK, a=A, b=B, Fz=FZ, grid=(8, 4))
    with pytest.raises(InputError, match="cambering centre"):
        tr.simulate(M, [0.0, 0.01], 0.0, 0.0, 25.0, 1.0)


def test_progress_is_reported():
    calls = []
    tr.simulate(_line(20), np.arange(41) * 0.0075, 0.0, 0.1, 0.0, progress=lambda k, n: calls.append((k, n)))
    assert calls and calls[-1] == (40, 40) and all(n == 40 for _, n in calls)


# ------------------------------------------------------------------ beyond the closed forms
def test_supercritical_spin_follows_the_bristle_simulation_and_its_steady_state():
    """phi = 2 phi_cr (the paper's closed form does not hold): the line solver agrees with the
    bristle simulator and settles on the steady state of claim sliding.supercritical_steady."""
    n, phi = 60, 2 * PCR
    ds = 2 * A / n
    r = tr.simulate(_line(n), np.arange(2 * n + 1) * ds, 0.0, 0.0, phi, snapshots=[n // 2, 2 * n])
    sims = simulate_thin_tyre(0.0, phi, parabola(QS, A), MU, KK, A, ds, [A, 4 * A])
    xi = A - _line(n).x0[0]
    B0 = MU * QS / KK
    for sn, sm in zip(r.snapshots, sims):
        assert np.max(np.abs(sn.uy[0] - np.interp(xi, sm.xi, sm.uy))) < 2e-3 * B0
    q = parabola(QS, A)(xi)
    xc = A + A * math.sqrt(2 * PCR / (phi + PCR))
    ust = np.where(xi <= A, MU * q / KK, np.where(xi <= xc, B0 - phi * (xi - A) ** 2 / 2, -MU * q / KK))
    assert np.max(np.abs(r.snapshots[-1].uy[0] - ust)) < 2e-3 * B0
    assert np.any(r.snapshots[-1].sliding[0][xi > xc])  # the rear slides on the discordant bound



def test_sinusoidal_slip_gain_and_phase():
    """sigma_y = A sin(2 pi s/lambda) in adhesion-dominated small amplitude: the force lags and is
    attenuated at short wavelengths, follows the quasi-steady force at long ones."""
    from brushsym.sphinx.plots.transient import sinusoid_response

    g, ph = sinusoid_response([0.2, 1.6], 0.005, n=16)
    assert 0.95 < g[1] < 1.02 and -20 < ph[1] < -5
    assert g[0] < 0.8 * g[1] and ph[0] < ph[1] - 30


def test_grid_self_check_refuses_a_grid_too_coarse_for_the_load():
    """Few Gauss-Lobatto rows on the ellipse: four miss its area by 3 %, six its load (the
    paraboloid) by 0.7 %: refused, naming the self-check; twelve rows pass both."""
    kw = dict(mu=MU, k=KK, a=A, b=B, Fz=FZ, pressure="paraboloid")
    with pytest.raises(InputError, match="self-check 'grid area'"):
        tr.TransientModel("exact", "ellipse", grid=(16, 4), **kw)
    with pytest.raises(InputError, match="self-check 'load'"):
        tr.TransientModel("exact", "ellipse", grid=(16, 6), **kw)
    M = tr.TransientModel("exact", "ellipse", grid=(16, 12), **kw)
    assert abs(np.sum(M.weights(A) * M.qz(A, FZ)) - FZ) < 1e-3 * FZ


def test_step_refuses_bad_inputs():
    M = _line(20)
    st = M.state()
    with pytest.raises(InputError, match="input sigma_y given"):
        tr.step(M, st, 0.0075, dict(sigma_x=0.0, phi=0.0))
    with pytest.raises(InputError, match="inputs named"):
        tr.step(M, st, 0.0075, dict(sigma_x=0.0, sigma_y=0.0, phi=0.0, speed=1.0))
    with pytest.raises(InputError, match="ds"):
        tr.step(M, st, -0.0075, dict(sigma_x=0.0, sigma_y=0.0, phi=0.0))
    with pytest.raises(InputError, match="recedes slower"):
        tr.step(M, st, 0.0075, dict(sigma_x=0.0, sigma_y=0.0, phi=0.0, a=A - 0.01))
    with pytest.raises(InputError, match="state a TransientState of the model's grid"):
        tr.step(M, _line(10).state(), 0.0075, dict(sigma_x=0.0, sigma_y=0.0, phi=0.0))
    new = tr.step(M, st, 0.0075, dict(sigma_x=0.0, sigma_y=0.1, phi=0.0))
    assert new.s == 0.0075 and st.s == 0.0 and np.all(st.uy == 0) and np.any(new.uy != 0)


@pytest.mark.parametrize("patch", ["rectangle", "ellipse"])
@pytest.mark.parametrize("pg", [4.0, -12.0])
def test_entry_time_on_the_circles(patch, pg):
    """The entry time of the exact theory (safeguarded Newton) against a 200-step bisection on the
    gauge along the same path, with the semilength moving over the step: the back-traced point at
    the entry time is on the moving edge."""
    from brushsym.symbolic.patches import gauge

    rng = np.random.default_rng(7)
    a_new, a_old, b, ds = 0.075, 0.07, 0.05, 0.01
    y = rng.uniform(-0.045, 0.045, 40)
    xl = tr.half_length(patch, a_new, b, y)
    x = xl - rng.uniform(0.0, 0.8 * ds, 40)  # near the leading edge: entered within the step
    xb, yb = tr._backtrace(x, y, ds, pg)
    out = gauge(patch, xb, yb, a_old, b) > 1.0
    assert out.sum() >= 20
    x, y = x[out], y[out]
    T = tr._entry_time(x, y, ds, pg, patch, a_new, a_old, b)
    lo, hi = np.zeros_like(x), np.full_like(x, ds)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        xm, ym = tr._backtrace(x, y, mid, pg)
        ins = gauge(patch, xm, ym, a_new + (a_old - a_new) * mid / ds, b) <= 1.0
        lo, hi = np.where(ins, mid, lo), np.where(ins, hi, mid)
    assert np.max(np.abs(T - lo)) <= 1e-12 * ds
    xe, ye = tr._backtrace(x, y, T, pg)
    assert np.max(np.abs(gauge(patch, xe, ye, a_new + (a_old - a_new) * T / ds, b) - 1.0)) <= 1e-12


# ------------------------------------------------------------------ rows along the arcs (grid_spin)
PG = 3.33 * 0.9  # the camber spin of the Figs. 1-2 tyre


@pytest.mark.parametrize("gs", [PG, -PG, 1e-7])
def test_rows_follow_the_arcs_of_the_grid_spin(gs):
    """Every node of row j lies on the arc (26a) with the foot eta_j about (0, 1/grid_spin): its foot
    (friction.arc_coordinates) is eta_j, its travel equally spaced from the leading edge to the
    trailing edge (friction.ellipse_reach); the ends are on the ellipse; the quadrature has the patch's
    area and load; rotating a node by grid_spin ds about the cambering centre keeps it on its row."""
    M = tr.TransientModel("exact", "ellipse", mu=MU, k=KK, a=A, b=B, Fz=FZ, pressure="paraboloid", grid=(32, 12),
                          grid_spin=gs)
    kap, S = abs(gs), math.copysign(1.0, gs)
    eta, vs = fr.arc_coordinates(M.x0, M.y0, kap, S)
    assert np.max(np.abs(eta - B * M.rows[:, None])) < 1e-15
    hi = fr.ellipse_reach(B * M.rows, A, B, kap)
    hi[0] = hi[-1] = 0.0  # the sides' rows are the single points (0, +-b)
    assert np.max(np.abs(vs - hi[:, None] * (1 - 2 * np.arange(33) / 32)[None, :])) < 1e-15
    assert np.ptp(M.x0[[0, -1]]) == 0 and np.max(np.abs(np.abs(M.y0[[0, -1]]) - B)) < 1e-17
    ends = M.x0[:, [0, -1]] ** 2 / A ** 2 + M.y0[:, [0, -1]] ** 2 / B ** 2
    assert np.max(np.abs(ends - 1)) < 1e-13
    assert abs(M.w0.sum() - math.pi * A * B) < 1e-5 * math.pi * A * B
    xf, yf = tr._backtrace(M.x0, M.y0, 0.004, gs)
    eta_f, _ = fr.arc_coordinates(xf, yf, kap, S)
    assert np.max(np.abs(eta_f - B * M.rows[:, None])) < 1e-15
    # the straight rows of grid_spin 0 as the limit: the nodes move by O(grid_spin a^2)
    if abs(gs) < 1e-6:
        M0 = tr.TransientModel("exact", "ellipse", mu=MU, k=KK, a=A, b=B, Fz=FZ, pressure="paraboloid", grid=(32, 12))
        d = max(np.max(np.abs(M.y0 - M0.y0)), np.max(np.abs(M.x0 - M0.x0)))
        assert 0 < d < abs(gs) * A * A


def test_arc_coordinates_invert_the_arcs_of_the_steady_march():
    """friction.arc_coordinates is the inverse of the parametrisation of friction._arcs (both signs,
    and kappa = 0)."""
    for phg in (PG, -PG, 0.0):
        x, y, _, _ = fr._arcs("ellipse", A, B, phg, 16, 8)
        eta, vs = fr.arc_coordinates(x, y, abs(phg), math.copysign(1.0, phg) if phg else 1.0)
        assert np.max(np.abs(eta - eta[:, :1])) < 1e-15  # one foot a row
        assert np.max(np.abs(np.diff(vs, 2, axis=1))) < 1e-15  # equally spaced travel
        assert np.max(np.abs(vs[:, 0] - fr.ellipse_reach(eta[:, 0], A, B, abs(phg)))) < 1e-15


def _steady_error(grid, gs, sx=0.05, sy=0.03, patch="ellipse", nd=None, ref=None):
    P = dict(Fz=FZ, a=A, b=B, mu=MU, k=KK)
    pr = "paraboloid" if patch == "ellipse" else "parabolic"
    if ref is None:
        ref = fr.steady_forces("exact", patch, sx, sy, 3.33, 0.9, pressure=pr, n=640, m=96, **P)
    M = tr.TransientModel("exact", patch, grid=grid, pressure=pr, grid_spin=gs, **P)
    nd = grid[0] if nd is None else nd
    r = tr.simulate(M, np.arange(2 * nd + 1) * (2 * A / nd), sx, sy, 3.33, 0.9)
    return math.hypot(r.Fx[-1] - ref[0], r.Fy[-1] - ref[1]) / math.hypot(ref[0], ref[1])


@pytest.mark.parametrize("gs", [PG, -PG])
def test_rectangle_rows_follow_the_arcs_in_their_families(gs):
    """The rectangle with grid_spin: four families of rows (ArcRows), each with increasing feet between
    its ends (eta_4, -b, eta_2, b: friction.rectangle_corner_feet); every node of row j lies on the arc with
    the foot eta_j, in the patch, equally spaced in the travel along the row's piece; the rows enter where
    their family says (the leading edge x = a for the split arcs' front pieces and the whole arcs, the side
    y_M = -b for the rear pieces, y_M = b for the arcs through the side); the quadrature has the patch's
    area; rotating a node by grid_spin ds about the cambering centre keeps it on its row, ds further on."""
    m = 24
    M = tr.TransientModel("exact", "rectangle", mu=MU, k=KK, a=A, b=B, Fz=FZ, pressure="parabolic", grid=(32, m),
                          grid_spin=gs)
    arcs = M.arcs
    kap, S = abs(gs), math.copysign(1.0, gs)
    e2, e4 = fr.rectangle_corner_feet(A, B, kap)
    assert -B < e2 < B and e4 < -B
    assert [r1 - r0 for r0, r1 in arcs.ranges] == tr.rectangle_arc_families(m) and arcs.ranges[-1][1] == m
    eta, vs = fr.arc_coordinates(M.x0, M.y0, kap, S)
    feet = eta[:, 0]
    assert np.max(np.abs(eta - feet[:, None])) < 1e-15  # one foot a row
    for f, (r0, r1) in enumerate(arcs.ranges):
        ends = ((e4, -B), (e4, -B), (-B, e2), (e2, B))[f]
        assert np.all(np.diff(feet[r0:r1]) > 0) and np.all(arcs.fam[r0:r1] == f)
        assert abs(feet[r0] - ends[0]) < 1e-15 and abs(feet[r1 - 1] - ends[1]) < 1e-15
        # the rows' coordinate: the variable of the family's map, 0 and 1 at its ends, its inverse at the feet
        assert M.rows[r0] == 0.0 and M.rows[r1 - 1] == 1.0 and np.all(np.diff(M.rows[r0:r1]) > 0)
        inner = slice(r0 + 1, r1 - 1)
        assert np.max(np.abs(arcs.t_of(feet[inner], arcs.fam[inner]) - M.rows[inner])) < 1e-12
    assert np.max(np.abs(np.diff(vs, 2, axis=1))) < 1e-15 and np.all(np.diff(vs, axis=1) <= 0)
    assert np.max(np.maximum(np.abs(M.x0) / A, np.abs(M.y0) / B)) <= 1 + 1e-15
    long = arcs.st - arcs.en > 0
    first = np.where(arcs.fam[long] == 1, S * M.y0[long, 0] / -B, np.where(arcs.fam[long] == 3, S * M.y0[long, 0] / B,
                                                                              M.x0[long, 0] / A))
    assert np.max(np.abs(first - 1)) < 1e-13
    assert abs(M.w0.sum() - 4 * A * B) < 1e-4 * 4 * A * B
    xf, yf = tr._backtrace(M.x0, M.y0, 0.004, gs)
    eta_f, vs_f = fr.arc_coordinates(xf, yf, kap, S)
    assert np.max(np.abs(eta_f - feet[:, None])) < 1e-15 and np.max(np.abs(vs_f - vs - 0.004)) < 1e-15


def _family_read_errors(M, rows=None, t_of=None):
    """Largest error in each family of the reads (transient._foot_value off the rows) of a smooth field
    given at the nodes, at 20000 seeded points of the rectangle."""
    f = lambda x, y: np.sin(20 * x) + np.cos(15 * y) + 100 * x * y
    rng = np.random.default_rng(7)
    xs, ys = rng.uniform(-A, A, 20000), rng.uniform(-B, B, 20000)
    arcs = M.arcs if t_of is None else dataclasses.replace(M.arcs)
    if t_of is not None:
        object.__setattr__(arcs, "t_of", t_of)
    fx, _, inside = tr._foot_value(f(M.x0, M.y0), 0 * M.x0, xs, ys, M.rows if rows is None else rows, None, A, B,
                                   "rectangle", None, arcs)
    assert np.all(inside)
    eta, vs = fr.arc_coordinates(xs, ys, arcs.kap, arcs.S)
    fam = arcs.family(eta, vs)
    err = np.abs(fx - f(xs, ys))
    return [float(err[fam == k].max()) for k in range(4)]


def test_rectangle_arc_reads_interpolate_in_the_families_variable():
    """Reads off the rows interpolate across the rows of the foot's family in the variable t of the family's
    map of its feet (ArcRows.t_of), in which the square roots of the piece's ends in eta are smooth: a smooth
    field is read to 2e-2 (the split arcs, four rows each), 1e-4 (the whole arcs), 3e-3 (the arcs through the
    side) on 32 rows; interpolating in eta instead is at least five times worse on the split arcs and the
    arcs through the side."""
    M = tr.TransientModel("exact", "rectangle", mu=MU, k=KK, a=A, b=B, Fz=FZ, pressure="parabolic", grid=(32, 32),
                          grid_spin=PG)
    good = _family_read_errors(M)
    assert good[0] < 2e-2 and good[1] < 2e-2 and good[2] < 1e-4 and good[3] < 3e-3
    # eta itself (as a fraction of the family's range) as the row coordinate
    arcs = M.arcs
    eta_rows, _ = fr.arc_coordinates(M.x0[:, 0], M.y0[:, 0], arcs.kap, arcs.S)
    def fraction(eta, fam):
        l0, l1 = arcs.bounds(fam)
        return np.clip((eta - l0) / (l1 - l0), 0.0, 1.0)

    frac = fraction(eta_rows, arcs.fam)
    frac[[r0 for r0, _ in arcs.ranges]], frac[[r1 - 1 for _, r1 in arcs.ranges]] = 0.0, 1.0
    bad = _family_read_errors(M, rows=frac, t_of=fraction)
    assert bad[0] > 5 * good[0] and bad[1] > 5 * good[1] and bad[3] > 5 * good[3]


def test_rectangle_rows_along_the_arcs_converge_to_the_steady_state():
    """Constant inputs of Figs. 1-2 (exact theory, rectangle): the settled forces on the rows along the arcs
    of the camber spin converge with the rows to within 1e-3 of |F| of the converged steady state on
    32 x 32; a run at another camber spin (the feet located on the arcs and read within their families)
    settles within 1e-3 too. (Against straight rows: benchmarks/bench_friction_c.py --transient-ds, which
    measures the errors of the step and of the grid apart.)"""
    P = dict(Fz=FZ, a=A, b=B, mu=MU, k=KK)
    ref = fr.steady_forces("exact", "rectangle", 0.05, 0.03, 3.33, 0.9, pressure="parabolic", n=640, m=96, **P)
    arcs = [_steady_error((32, m), PG, patch="rectangle", nd=128, ref=ref) for m in (16, 24, 32)]
    assert arcs[2] < 1e-3 and arcs[2] < 0.5 * arcs[1] < 0.1 * arcs[0]
    # another camber spin than the rows': the feet between the rows of their families
    assert _steady_error((32, 32), 2.0, patch="rectangle", nd=128, ref=ref) < 1e-3


def test_rows_along_the_arcs_remove_the_error_across_the_rows():
    """Constant inputs of Figs. 1-2 (exact theory, ellipse): with straight rows the error of the settled
    forces stops falling with the columns at 16 rows (the feet interpolated across the rows); with the
    rows along the arcs of the camber spin it keeps falling with the columns, and is within 1e-3 of |F|
    on 64 x 16 where the straight rows are not."""
    straight = [_steady_error((n, 16), 0.0) for n in (48, 96)]
    arcs = [_steady_error((n, 16), PG) for n in (48, 96)]
    assert straight[1] > 0.7 * straight[0] > 1e-3  # saturated
    assert arcs[1] < 0.5 * arcs[0]  # still converging in n
    assert arcs[1] < 0.4 * straight[1]
    assert _steady_error((64, 16), PG) < 1e-3 < _steady_error((64, 16), 0.0)


@pytest.mark.parametrize("gs", [0.0, -PG])
def test_mirrored_manoeuvre_mirrors_the_forces(gs):
    """y -> -y: the spin, the camber spin of the rows and sigma_y change sign, Fx stays, Fy, Mz change
    sign (to rounding), on straight rows and on arcs, through steps at other camber spins and loads."""
    out = []
    for sgn in (1.0, -1.0):
        M = tr.TransientModel("exact", "ellipse", mu=MU, k=KK, a=A, b=B, Fz=FZ, pressure="paraboloid",
                              grid=(24, 9), grid_spin=sgn * gs)
        s = np.arange(41) * 0.004
        r = tr.simulate(M, s, 0.05 * np.sin(s * 40), sgn * (0.03 + 0.02 * np.cos(s * 30)), sgn * 3.33,
                        0.9 - 0.3 * np.sin(s * 20), Fz=FZ * (1 + 0.1 * np.sin(s * 25)), a=A * (1 + 0.05 * np.sin(s * 25)))
        out.append(r)
    F = np.max(np.hypot(out[0].Fx, out[0].Fy))
    assert np.max(np.abs(out[0].Fx - out[1].Fx)) < 1e-11 * F
    assert np.max(np.abs(out[0].Fy + out[1].Fy)) < 1e-11 * F
    assert np.max(np.abs(out[0].Mz + out[1].Mz)) < 1e-11 * F * A


@pytest.mark.parametrize("kw,match", [
    (dict(theory="classic"), "only in the exact theory"),
    (dict(theory="classic", patch="rectangle", pressure="parabolic"), "only in the exact theory"),
    (dict(grid_spin=25.0), "b \\|grid_spin\\| < 1"),
    (dict(a=0.3, grid_spin=1.0), "outside the ellipse"),
    (dict(patch="rectangle", pressure="parabolic", a=0.2, grid=(16, 16), grid_spin=10.0), "eta_2 > -b"),
    (dict(patch="rectangle", pressure="parabolic", grid=(16, 15)), "rows m >= 16"),
    (dict(grid_spin=math.nan), "grid_spin"),
    (dict(grid_spin="3"), "grid_spin"),
])
def test_bad_grid_spin_is_refused(kw, match):
    args = dict(theory="exact", patch="ellipse", mu=MU, k=KK, a=A, b=B, Fz=FZ, pressure="paraboloid", grid=(16, 8),
                grid_spin=PG)
    args.update(kw)
    th, pa = args.pop("theory"), args.pop("patch")
    with pytest.raises(InputError, match=match):
        tr.TransientModel(th, pa, **args)


def test_auto_grid_spin():
    """The camber spin of the steps that occurs most often (the means of the ends, as simulate forms them),
    else their median; 0 outside the exact theory or where not admissible; bad inputs refused."""
    phi = np.array([3.33] * 5 + [1.0, 2.0])
    assert tr.auto_grid_spin("exact", "ellipse", A, B, phi, 0.9) == 0.9 * 3.33
    assert tr.auto_grid_spin("exact", "ellipse", A, B, [1.0, 2.0, 4.0], 1.0) == 2.25  # steps 1.5, 3: median
    assert tr.auto_grid_spin("exact", "rectangle", A, B, phi, 0.9) == 0.9 * 3.33
    assert tr.auto_grid_spin("exact", "rectangle", A, B, phi, 0.9, m=15) == 0.0  # fewer rows than its families
    assert tr.auto_grid_spin("exact", "rectangle", 0.2, B, 10.0, 1.0) == 0.0  # eta_2 <= -b
    assert tr.auto_grid_spin("classic", "ellipse", A, B, phi, 0.9) == 0.0
    assert tr.auto_grid_spin("exact", "ellipse", 0.3, B, 1.0, 1.0) == 0.0  # |pg| (a^2 - b^2) >= b
    assert tr.auto_grid_spin("exact", "ellipse", A, B, 3.0) == 3.0  # a number: that spin
    with pytest.raises(InputError, match="finite"):
        tr.auto_grid_spin("exact", "ellipse", A, B, [1.0, math.nan], 1.0)


def test_a_state_belongs_to_the_grid_of_its_grid_spin():
    """The deflections of a state are given on the rows of its model: a state of the straight rows is
    refused by a model on arcs (step, simulate, from_dict), saved and restored with its grid_spin (a saved
    state without it is on straight rows)."""
    kw = dict(mu=MU, k=KK, a=A, b=B, Fz=FZ, pressure="paraboloid", grid=(16, 8))
    M0 = tr.TransientModel("exact", "ellipse", **kw)
    M1 = tr.TransientModel("exact", "ellipse", grid_spin=PG, **kw)
    inp = dict(sigma_x=0.05, sigma_y=0.03, phi=3.33, chi_gamma=0.9)
    st0, st1 = tr.step(M0, M0.state(), 0.004, inp), tr.step(M1, M1.state(), 0.004, inp)
    assert st1.grid_spin == PG and st0.grid_spin == 0.0
    for bad_model, st in ((M1, st0), (M0, st1)):
        with pytest.raises(InputError, match="same grid_spin"):
            tr.step(bad_model, st, 0.004, inp)
        with pytest.raises(InputError, match="same grid_spin"):
            tr.simulate(bad_model, [0.0, 0.004], state=st)
        with pytest.raises(InputError, match="same grid_spin"):
            tr.TransientState.from_dict(json.loads(json.dumps(st.to_dict())), bad_model)
    back = tr.TransientState.from_dict(json.loads(json.dumps(st1.to_dict())), M1)
    assert back.grid_spin == PG and np.array_equal(tr.step(M1, back, 0.004, inp).ux, tr.step(M1, st1, 0.004, inp).ux)
    old = st0.to_dict()
    del old["grid_spin"]
    assert tr.TransientState.from_dict(old, M0).grid_spin == 0.0
