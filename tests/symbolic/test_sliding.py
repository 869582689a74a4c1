"""Transient sliding (Sect. 4.2): the claims, checks failing on wrong formulas, the generated
evaluators against mpmath (50 digits), across NumPy and C (Python and tabulated initial
conditions), against the bristle simulator, bad input, and property-based agreement of the
closed forms with the simulator inside the lemmas' hypotheses (and disagreement outside)."""

import functools

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from brushsym.symbolic import symbols as S
from brushsym.verification.checks import Counterexample, ExactEqual, ExactSign
from brushsym.verification.claims import REGISTRY
from brushsym.sphinx.plots.sect4_2 import closed_form
from brushsym.codegen.cbuild import CError
from brushsym.errors import InputError
from brushsym.numeric import brushsym_numeric as bn
from brushsym.solvers.sliding import parabola, simulate_thin_tyre
from brushsym.verification.verify import run_claim

REGISTRY.load()
import brushsym.derivations.sect4_2_sliding as D  # noqa: E402

A, K, MU, QS = 0.075, 4.52e7, 1.0, 3e5
Q = parabola(QS, A)
PCR = 2 * MU * QS / (K * A * A)
UB = MU * QS / K  # the largest deflection allowed, m
SETTINGS = settings(max_examples=12, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])


@pytest.fixture(scope="module")
def clib(tmp_path_factory):
    from brushsym.codegen.cbuild import CLibrary, compile_library
    return CLibrary(compile_library(tmp_path_factory.mktemp("clib_sliding")))


# --------------------------------------------------------------------------- claims
SLIDING = [c.id for c in REGISTRY.select(["sliding.*"])]


@pytest.mark.parametrize("cid", SLIDING)
def test_claim_passes(cid):
    r = run_claim(REGISTRY.get(cid))
    assert r.ok, [(c.name, c.detail) for c in r.checks if not c.ok]
    assert r.status == ("refuted (erratum)" if REGISTRY.get(cid).erratum else "proved")


def test_every_equation_of_sect_4_2_is_covered():
    eqs = {e for cid in SLIDING for e in REGISTRY.get(cid).equations}
    for e in ["43", "44a", "44b", "45", "46", "47a", "47b", "50a", "50b", "51", "52a", "52b", "53"]:
        assert e in eqs, e


# ------------------------------------------------------ each kind of check fails when wrong
def test_margin_check_fails_on_a_wrong_condition():
    """(44a) with the derivative's sign flipped (k|sigma| > -mu dq/dxi) must not pass."""
    der, _ = D.sliding_margin("lateral", 1, 1)
    wrong = S.k * S.sigma_y + S.mu * sp.Derivative(S.q_z(S.xi, S.eta), S.xi)
    assert not ExactEqual("wrong", der, wrong.subs(S.sigma_y, D.p_pos)).run().ok
    # and the right one passes
    assert ExactEqual("right", der, D.paper_margin("lateral", 1, 1)).run().ok


def test_spin_margin_check_fails_with_a_wrong_critical_spin():
    der, _ = D.sliding_margin("spin", 1, 1)
    wrong = S.k * (S.phi - S.mu * S.qz_star / (S.k * S.a ** 2)) * (S.a - S.xi)  # phi_cr / 2
    assert not ExactEqual("wrong", der, wrong.subs(S.phi, D.r_pos)).run().ok


def test_sign_check_fails_on_a_wrong_statement():
    """'the supercritical adhesion stretch stays inside the bound at the trailing edge' is false."""
    ua, _, _ = D.supercritical_steady()
    d = sp.Symbol("delta", positive=True)
    assert not ExactSign("wrong", ua.subs(S.xi, 2 * S.a).subs(D.r_pos, D.phi_cr() + d),
                         "nonnegative").run().ok


def test_adhesion_region_check_fails_on_a_wrong_printed_form():
    """The (47a) checks of the global claims compare whole piecewise forms inside the bound: a
    form with the wrong region (k|u| <= mu q_z / 2) or the wrong adhesion branch (2 u) fails."""
    k, mu = S.k, S.mu

    def narrow(ua, q, slip):
        return sp.Piecewise((ua, k * sp.Abs(ua) <= mu * q / 2), (mu / k * q * sp.sign(slip), slip * ua >= 0),
                            (-mu / k * q * sp.sign(slip), True))

    def doubled(ua, q, slip):
        return sp.Piecewise((2 * ua, k * sp.Abs(ua) <= mu * q), (mu / k * q * sp.sign(slip), slip * ua >= 0),
                            (-mu / k * q * sp.sign(slip), True))

    def region(checks):
        return [c.run().ok for c in checks if c.name.startswith("(47a)") and "printed" in c.name]

    right = region(D._sign_case_checks("sigma_y"))
    assert len(right) == 4 and all(right)
    for wrong in (narrow, doubled):
        assert not any(region(D._sign_case_checks("sigma_y", wrong)))


def test_counterexample_check_fails_where_the_statement_holds():
    """The elliptical paraboloid at k = 4.522e7 does round to 4.00: no counterexample there."""
    c = D.pressure_candidates()["ellipse, elliptical paraboloid"]
    pt = {**D.FIG_PARAMS, S.k: sp.Rational(4522, 1000) * 10 ** 7}
    r = Counterexample("rounds to 4.00", sp.Abs(c["phi_cr"] - 4) - sp.Rational(1, 200), pt, [],
                       inequality=True).run()
    assert not r.ok and r.status == "FAILED"


def test_critical_spin_values():
    vals = {n: float(c["phi_cr"].subs(D.FIG_PARAMS)) for n, c in D.pressure_candidates().items()}
    assert abs(vals["rectangle, parabolic in x, uniform in y"] - 2.3599) < 1e-4
    assert abs(vals["rectangle, bi-parabolic"] - 3.5398) < 1e-4
    assert abs(vals["ellipse, elliptical paraboloid"] - 4.00626) < 1e-5
    assert abs(vals["rectangle, uniform (mean pressure taken as peak)"] - 1.5733) < 1e-4
    assert abs(vals["ellipse, Hertzian (semi-ellipsoid)"] - 3.0047) < 1e-4
    # the candidates the erratum names: none on the rectangle rounds to 4.00
    assert all(abs(v - 4) > 0.005 for n, v in vals.items() if n.startswith("rectangle"))
    assert abs(PCR - vals["rectangle, parabolic in x, uniform in y"]) < 1e-12  # q* = 3e5 = 3Fz/(8ab)


# ----------------------------------------------------------- evaluators against mpmath
def _mp_reference(case, c0, om):
    """The claim's expression (global_solution) evaluated with mpmath at 50 digits, IC
    u0 = c0 (mu/k) q_z(xi) cos(om xi)."""
    u, _, _ = D.global_solution(case)
    if case == "lateral":
        u = u.subs(S.u_y0(S.xi - S.s, S.eta), S.u_y0(S.xi - S.s)).subs(S.q_z(S.xi, S.eta), D.parabola())
    xi_, s_ = S.xi, S.s
    f = sp.lambdify([xi_, s_, S.sigma_y, S.phi, S.a, S.k, S.mu, S.qz_star], u, modules=[
        {"u_y0": lambda z: c0 * mpmath.mpf(MU) / K * QS / A ** 2 * z * (2 * A - z) * mpmath.cos(om * z)},
        "mpmath"])
    return f


def _one(ic):
    """The NumPy evaluators' callbacks return a tuple (one array per function)."""
    return lambda z: (ic(z),)


def _ic(c0, om):
    return lambda z: c0 * MU * Q(z) / K * np.cos(om * z)


def _sample(n, seed, case):
    rng = np.random.default_rng(seed)
    xi = rng.uniform(0, 2 * A, n)
    s = rng.uniform(0, 3 * A, n)
    xi[:4] = [0.0, 2 * A, 0.3 * A, A]
    s[:4] = [0.0, 0.5 * A, 0.3 * A, A]  # edges, the travelling edge xi = s
    sy = rng.uniform(-0.05, 0.05, n) if case != "spin" else np.zeros(n)
    lim = 1.0 if case == "spin" else 0.999
    ph = rng.uniform(-lim, lim, n) * PCR if case != "lateral" else np.zeros(n)
    if case == "spin":
        ph[4:6] = [PCR, -PCR]  # critical spin (Lemma B.4)
    return xi, s, sy, ph


def _kernel_args(case, xi, s, sy, ph):
    args = [xi, s]
    if case in ("lateral", "combined"):
        args.append(sy)
    if case in ("spin", "combined"):
        args.append(ph)
    return args + [A, K, MU, QS]


@pytest.mark.parametrize("case", ["lateral", "spin", "combined"])
def test_evaluators_against_mpmath_and_across_backends(case, clib):
    c0, om = -0.9, 37.0
    xi, s, sy, ph = _sample(120, 5, case)
    f = _mp_reference(case, c0, om)
    ic = _ic(c0, om)
    args = _kernel_args(case, xi, s, sy, ph)
    got = getattr(bn, f"sliding_u_{case}")(*args, _one(ic)).uy
    cb = clib.callback(lambda z: (float(ic(z)),), nparams=1, nresults=1)
    cgot = clib.call(f"sliding_u_{case}", *args, callbacks=[cb])[0]
    worst = 0.0
    with mpmath.workdps(50):
        for i in range(len(xi)):
            ref = float(f(mpmath.mpf(float(xi[i])), mpmath.mpf(float(s[i])), mpmath.mpf(float(sy[i])),
                          mpmath.mpf(float(ph[i])), mpmath.mpf(A), mpmath.mpf(K), mpmath.mpf(MU),
                          mpmath.mpf(QS)))
            worst = max(worst, abs(got[i] - ref), abs(cgot[i] - ref))
    assert worst <= 1e-15 * UB * 10, worst
    assert np.all(np.abs(got) <= MU * np.maximum(Q(xi), 0) / K * (1 + 1e-12) + 1e-18)


@pytest.mark.parametrize("case", ["lateral", "spin", "combined"])
def test_tabulated_initial_condition_in_c(case, clib):
    """The IC as a table on a uniform grid, interpolated linearly in C (brushsym_table1_eval):
    equal to NumPy with the same piecewise-linear IC, and within the interpolation error of the
    smooth IC."""
    c0, om = 0.8, 20.0
    ic = _ic(c0, om)
    grid = np.linspace(0, 2 * A, 401)
    table = ic(grid)
    xi, s, sy, ph = _sample(200, 9, case)
    args = _kernel_args(case, xi, s, sy, ph)
    cb, ctx = clib.table1(table, 0.0, grid[1] - grid[0])
    ctab = clib.call(f"sliding_u_{case}", *args, callbacks=[cb], contexts=[ctx])[0]
    lin = getattr(bn, f"sliding_u_{case}")(*args, _one(lambda z: np.interp(z, grid, table))).uy
    smooth = getattr(bn, f"sliding_u_{case}")(*args, _one(ic)).uy
    assert np.max(np.abs(ctab - lin)) <= 1e-15 * 10 * UB
    h = grid[1] - grid[0]
    # |u0''| <= c0 (mu/k) (q'' + 2 |q'| om + q om^2) ; linear interpolation error h^2/8 |u0''|
    bound2 = c0 * MU / K * (2 * QS / A ** 2 + 2 * 2 * QS / A * om + QS * om ** 2)
    assert np.max(np.abs(ctab - smooth)) <= h ** 2 / 8 * bound2
    assert np.max(np.abs(ctab - smooth)) > 0  # the table is an approximation


def test_table_outside_its_range_is_a_callback_error(clib):
    cb, ctx = clib.table1([0.0, 1e-5], 0.0, A)  # covers only [0, a]
    with pytest.raises(CError, match="callback"):
        clib.call("sliding_u_lateral", 2 * A, 0.0, 0.01, A, K, MU, QS, callbacks=[cb], contexts=[ctx])
    # inside the range: linear interpolation of the two nodes
    out = clib.call("sliding_u_lateral", 0.5 * A, 0.0, 0.01, A, K, MU, QS, callbacks=[cb],
                    contexts=[ctx])[0]
    assert abs(out[()] - 0.5e-5) < 1e-20


def test_malformed_table_is_a_callback_error(clib):
    for values, dx in (([1e-6], A), ([0.0, 1e-6], 0.0), ([0.0, 1e-6], -A)):
        cb, ctx = clib.table1(values, 0.0, dx)
        with pytest.raises(CError, match="callback"):
            clib.call("sliding_u_lateral", 0.5 * A, 0.0, 0.01, A, K, MU, QS, callbacks=[cb],
                      contexts=[ctx])


# ------------------------------------------------------------------------- bad input
def test_inadmissible_ic_is_refused():
    bad = _ic(1.5, 0.0)  # |k u0| = 1.5 mu q_z violates (48)
    with pytest.raises(InputError, match=r"admissible initial condition.*\(48\)"):
        bn.sliding_u_lateral(1.2 * A, 0.1 * A, 0.01, A, K, MU, QS, _one(bad))


def test_inadmissible_ic_is_refused_in_c(clib):
    bad = _ic(1.5, 0.0)
    cb = clib.callback(lambda z: (float(bad(z)),), nparams=1, nresults=1)
    with pytest.raises(CError, match=r"admissible initial condition.*\(48\)"):
        clib.call("sliding_u_spin", 1.2 * A, 0.1 * A, 0.5 * PCR, A, K, MU, QS, callbacks=[cb])


def test_supercritical_spin_is_refused():
    ok = _one(_ic(0.0, 0.0))
    with pytest.raises(InputError, match=r"non-supercritical spin \|phi\| <= phi_cr.*\(50\)"):
        bn.sliding_u_spin(A, 0.1, 1.01 * PCR, A, K, MU, QS, ok)
    # critical spin is inside the hypotheses of pure spin (Lemma B.4)...
    bn.sliding_u_spin(A, 0.1, PCR, A, K, MU, QS, ok)
    # ... but not of combined slips (Lemmata B.6, B.7: |phi| < phi_cr)
    with pytest.raises(InputError, match=r"subcritical spin \|phi\| < phi_cr.*\(52\)"):
        bn.sliding_u_combined(A, 0.1, 0.01, -PCR, A, K, MU, QS, ok)


def test_supercritical_spin_is_refused_in_c(clib):
    cb = clib.callback(lambda z: (0.0,), nparams=1, nresults=1)
    with pytest.raises(CError, match=r"supercritical.*\(50\)"):
        clib.call("sliding_u_spin", A, 0.1, -1.2 * PCR, A, K, MU, QS, callbacks=[cb])


def test_point_outside_the_patch_is_refused():
    with pytest.raises(InputError, match=r"0 <= xi <= 2a.*\(49\)"):
        bn.sliding_u_lateral(2.1 * A, 0.1, 0.01, A, K, MU, QS, _one(_ic(0.0, 0.0)))


# ------------------------------------------------------- against the bristle simulator
def _sim_vs_closed(case, sy, ph, ic, n, s_list, qz_fn=None):
    q = Q if qz_fn is None else qz_fn
    worst = 0.0
    for sn in simulate_thin_tyre(sy, ph, q, MU, K, A, 2 * A / n, s_list, ic):
        if qz_fn is None:
            cf = getattr(bn, f"sliding_u_{case}")(*_kernel_args(case, sn.xi, sn.s, sy, ph), _one(ic)).uy
        else:
            cf = closed_form("lateral", ic, qz_fn)(sn.xi, sn.s, sy, 0.0, A, K, MU, QS)
        worst = max(worst, np.max(np.abs(cf - sn.uy)))
    return worst / UB


@st.composite
def concave_pressures(draw):
    """Random strictly concave pressures on [0, 2a] vanishing at both ends (Assumption 4.2):
    a positive mix of the parabola, the sine arch and a skewed cubic (|c| < 2/3)."""
    w = [draw(st.floats(0.0, 1.0)) for _ in range(3)]
    w[0] += 0.05
    c = draw(st.floats(-0.6, 0.6))
    L = 2 * A

    def q(z):
        z = np.asarray(z, float)
        g = z * (L - z) / A ** 2
        return QS * (w[0] * g + w[1] * np.sin(np.pi * z / L) + w[2] * g * (1 + c * (z / L - 0.5)))
    return q


@st.composite
def admissible_ics(draw, q=None):
    """Random ICs with |k u0| <= mu q_z (48): a fraction of the bound, oscillating, or the
    bounded steady state of an earlier slip (a Cattaneo-like distribution)."""
    kind = draw(st.sampled_from(["oscillating", "cattaneo"]))
    c0 = draw(st.floats(-1.0, 1.0))
    if kind == "oscillating":
        om, th = draw(st.floats(0.0, 120.0)), draw(st.floats(0.0, 6.3))
        return lambda z, q: c0 * MU * q(z) / K * np.cos(om * np.asarray(z) + th)
    s0 = draw(st.floats(0.002, 0.2))
    return lambda z, q: np.clip(c0 * s0 * np.asarray(z), -MU * q(z) / K, MU * q(z) / K)


@SETTINGS
@given(q=concave_pressures(), icf=admissible_ics(), sy=st.floats(0.001, 0.1),
       sign=st.sampled_from([1, -1]), n=st.sampled_from([40, 61, 90]))
def test_property_lateral_slip_any_concave_pressure(q, icf, sy, sign, n):
    """Lemmata B.1-B.2: for every strictly concave pressure and admissible IC the closed form (45)
    is the simulated solution (the simulator is exact on its grid when no bristle re-adheres)."""
    err = _sim_vs_closed("lateral", sign * sy, 0.0, lambda z: icf(z, q), n, [0.4 * A, A, 2.2 * A], qz_fn=q)
    assert err <= 1e-9


@SETTINGS
@given(icf=admissible_ics(), ratio=st.floats(-1.0, 1.0), n=st.sampled_from([40, 61, 90]))
def test_property_pure_spin_non_supercritical(icf, ratio, n):
    """Lemmata B.3-B.5, |phi| <= phi_cr (generated evaluator, parabola 49)."""
    err = _sim_vs_closed("spin", 0.0, ratio * PCR, lambda z: icf(z, Q), n, [0.4 * A, A, 2.2 * A])
    assert err <= 1e-9


@SETTINGS
@given(icf=admissible_ics(), ratio=st.floats(-0.999, 0.999), sy=st.floats(0.0005, 0.1),
       sign=st.sampled_from([1, -1]), n=st.sampled_from([40, 61, 90]))
def test_property_combined_subcritical(icf, ratio, sy, sign, n):
    """Lemmata B.6-B.7, |phi| < phi_cr."""
    err = _sim_vs_closed("combined", sign * sy, ratio * PCR, lambda z: icf(z, Q), n,
                         [0.4 * A, A, 2.2 * A])
    assert err <= 1e-9


@functools.cache
def _supercritical():
    """The derived supercritical steady state (adhesion stretch, xi_c) as NumPy functions."""
    ua, xc, _ = D.supercritical_steady()
    sub = {S.a: A, S.k: K, S.mu: MU, S.qz_star: QS}
    return (sp.lambdify((S.xi, D.r_pos), ua.subs(sub)), sp.lambdify(D.r_pos, xc.subs(sub)))


@settings(max_examples=6, deadline=None, derandomize=True)
@given(ratio=st.floats(1.1, 3.0), sign=st.sampled_from([1, -1]))
def test_property_supercritical_spin_breaks_the_closed_form(ratio, sign):
    """Dropping |phi| <= phi_cr: in the steady state (s > 2a) the rear re-adheres and then slides on
    the discordant bound. The simulation is the derived supercritical steady state (claim
    sliding.supercritical_steady); the formula (45) without the bound on the spin (the clipped
    adhesion solution) misses it by twice the bound on [xi_c, 2a], 2 (r - 1)/(r + 1) mu q_z^*/k at
    xi_c, r = |phi|/phi_cr."""
    phi = sign * ratio * PCR
    sn = simulate_thin_tyre(0.0, phi, Q, MU, K, A, 2 * A / 80, [2.5 * A])[0]
    f_ad, f_xc = _supercritical()
    xcn, z = float(f_xc(abs(phi))), sn.xi
    exact = sign * np.where(z < A, MU * Q(z) / K, np.where(z < xcn, f_ad(z, abs(phi)), -MU * Q(z) / K))
    assert np.max(np.abs(exact - sn.uy)) / UB < 1e-9
    cf = closed_form("spin", lambda z: 0 * z)(sn.xi, sn.s, 0.0, phi, A, K, MU, QS)
    rear = z >= xcn
    assert rear.sum() >= 1
    # on [xi_c, 2a] the closed form says +bound (concordant), the solution is -bound
    assert np.allclose(np.abs(cf - sn.uy)[rear], 2 * MU * np.maximum(Q(z[rear]), 0) / K, rtol=1e-9,
                       atol=1e-12 * UB)
    assert np.max(np.abs(cf - sn.uy)) / UB >= 0.99 * 2 * MU * Q(z[rear][0]) / K / UB
    assert 2 * (ratio - 1) / (ratio + 1) > 0.09  # twice the bound at xi_c: a finite miss


def test_non_concave_pressure_breaks_the_closed_form():
    """Dropping concavity (a pressure with a dip) makes sliding bristles re-adhere where the bound
    rises faster than k sigma_y / mu: the closed form (45) then differs from the simulation."""
    from brushsym.sphinx.plots.sect4_2 import dip_pressure
    q = dip_pressure(0.9)
    sy = 0.03
    sn = simulate_thin_tyre(sy, 0.0, q, MU, K, A, 2 * A / 100, [2.5 * A])[0]
    cf = closed_form("lateral", lambda z: 0 * z, q)(sn.xi, sn.s, sy, 0.0, A, K, MU, QS)
    assert np.max(np.abs(cf - sn.uy)) / UB > 0.05
    # and the same slip with the concave parabola agrees
    assert _sim_vs_closed("lateral", sy, 0.0, lambda z: 0 * z, 100, [2.5 * A], qz_fn=Q) < 1e-9


def test_lemma_b1_link_fails_on_the_wrong_branch():
    """sliding.lateral_sets identifies the condition of Lemma B.1 on a reached bound with the sliding
    condition of (44) for that branch: against the other branch's condition the check fails."""
    from brushsym.derivations import appB_lemmas as L
    h = L.b1_sliding_condition(L.sig_0, "upper").subs(L.xi, S.xi).subs(L.q(S.xi), S.q_z(S.xi, S.eta))
    h = h.subs(L.sig_0, D.p_pos)
    assert ExactEqual("right", h, D.paper_margin("lateral", 1, 1)).run().ok
    assert not ExactEqual("wrong", h, D.paper_margin("lateral", -1, 1)).run().ok
