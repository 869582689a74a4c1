"""Steady state with limited friction (brushsym.solvers.friction): full adhesion against the generated
closed forms, the closed-form brush model with parabolic pressure, full sliding, the sliding
direction against an independent bristle simulation, the exact theory tending to the classic one,
re-adhesion, bad input."""

import dataclasses
import math

import numpy as np
import pytest

from brushsym.solvers import friction as fr
from brushsym.errors import InputError
from brushsym.numeric import brushsym_numeric as bn
from brushsym.sphinx.plots.sect3_friction import PAPER, _line_check, brush_closed_form

A, B, K, FZ, MU = PAPER["a"], PAPER["b"], PAPER["k"], PAPER["Fz"], PAPER["mu"]
KW = dict(k=K, Fz=FZ, a=A, b=B)


@pytest.mark.parametrize("patch", ["rectangle", "ellipse"])
@pytest.mark.parametrize("theory,pg", [("classic", 0.0), ("exact", 3.0), ("exact", -3.0)])
def test_quadrature_area(theory, patch, pg):
    g = fr.characteristics(theory, patch, A, B, pg)
    area = 4 * A * B if patch == "rectangle" else math.pi * A * B
    assert g.area == pytest.approx(area, rel=1e-10)


@pytest.mark.parametrize("patch", ["rectangle", "ellipse"])
def test_full_adhesion_classic_equals_closed_form(patch):
    rng = np.random.default_rng(5)
    sx, sy, ph = rng.uniform(-0.05, 0.05, 6), rng.uniform(-0.05, 0.05, 6), rng.uniform(-4, 4, 6)
    r = fr.steady_state("classic", patch, sx, sy, ph, mu=np.inf, pressure="biparabolic", **KW)
    cf = getattr(bn, f"classic_forces_{patch}")(sx, sy, ph, K, A, B)
    scale = np.max(np.abs(cf.Fy)) + np.max(np.abs(cf.Fx))
    for got, want in ((r.Fx, cf.Fx), (r.Fy, cf.Fy)):
        assert np.max(np.abs(got - want)) < 1e-9 * scale
    assert np.max(np.abs(r.Mz - cf.Mz)) < 1e-9 * scale * A
    assert not r.sliding.any()


@pytest.mark.parametrize("patch", ["rectangle", "ellipse"])
@pytest.mark.parametrize("phi", [3.33, -3.33])
def test_full_adhesion_exact_equals_generated_field(patch, phi):
    r = fr.steady_state("exact", patch, 0.02, -0.03, phi, 0.9, mu=np.inf, **KW)
    g = r.grid
    ex = getattr(bn, f"exact_u_steady_{patch}")(g.x * (1 - 1e-12), g.y * (1 - 1e-12), 0.02, -0.03, phi, 0.9, A, B)
    scale = np.max(np.hypot(ex.ux, ex.uy))
    assert np.max(np.abs(ex.ux - r.ux[0])) < 1e-4 * scale
    assert np.max(np.abs(ex.uy - r.uy[0])) < 1e-4 * scale


def test_pure_and_combined_slip_equal_brush_closed_form():
    rng = np.random.default_rng(7)
    s = rng.uniform(0, 0.3, 12)
    ang = rng.uniform(0, 2 * np.pi, 12)
    sx, sy = s * np.cos(ang), s * np.sin(ang)
    r = fr.steady_state("classic", "rectangle", sx, sy, 0.0, mu=MU, pressure="parabolic", **KW)
    cx, cy, cm = brush_closed_form(sx, sy, MU, K, FZ, A, B)
    assert np.max(np.hypot(r.Fx - cx, r.Fy - cy)) < 1e-3 * FZ
    # the moment of pure lateral slip
    sy = np.array([0.02, 0.06, 0.1, 0.15])
    r = fr.steady_state("classic", "rectangle", 0.0, sy, 0.0, mu=MU, pressure="parabolic", **KW)
    _, _, cm = brush_closed_form(0 * sy, sy, MU, K, FZ, A, B)
    assert np.max(np.abs(r.Mz - cm)) < 2e-3 * np.max(np.abs(cm))


def test_brush_closed_form_fails_with_wrong_constant():
    # the same comparison with theta off by 10 % must fail: the test above can be false
    sy = np.array([0.05, 0.1])
    r = fr.steady_state("classic", "rectangle", 0.0, sy, 0.0, mu=MU, pressure="parabolic", **KW)
    _, cy, _ = brush_closed_form(0 * sy, sy, MU, 1.1 * K, FZ, A, B)
    assert np.max(np.abs(r.Fy - cy)) > 1e-2 * FZ


@pytest.mark.parametrize("theory,patch", [("classic", "rectangle"), ("exact", "rectangle"),
                                          ("classic", "ellipse"), ("exact", "ellipse")])
def test_full_sliding_along_the_slip(theory, patch):
    pr = "parabolic" if patch == "rectangle" else "paraboloid"
    ang = np.deg2rad([20.0, 135.0, -80.0])
    s = 30.0
    r = fr.steady_state(theory, patch, s * np.cos(ang), s * np.sin(ang), 3.33, 0.9, mu=MU, pressure=pr, **KW)
    F = np.hypot(r.Fx, r.Fy)
    assert np.all(np.abs(F / (MU * FZ) - 1) < 1e-3)
    assert np.all(np.abs(np.angle(np.exp(1j * (np.arctan2(r.Fy, r.Fx) - ang)))) < 1e-3)
    assert r.sliding[:, :, 1:-1].mean() > 0.99


def test_sliding_direction_against_bristle_simulation():
    worst, _ = _line_check(cases=((0.05, 0.03, 3.33), (-0.1, 0.05, -2.0)))
    assert worst < 1e-3


@pytest.mark.parametrize("patch,case", [("rectangle", (0.05, 0.03, 3.33)), ("ellipse", (0.0, 0.0, -3.33))])
def test_exact_theory_against_adaptive_integration_of_the_law(patch, case):
    from brushsym.sphinx.plots.sect3_friction import _arc_check

    worst, prof = _arc_check(patch, cases=(case,), n=256, every=20, m=64 if patch == "rectangle" else 16)
    assert worst < 1e-3
    assert prof[-1].any() and not prof[-1].all()  # the compared arc has adhesion and sliding


def _sliding_directions(sx, sy, ph, eta=0.02, n=800):
    """On the line y = eta: at the sliding nodes (away from the edges, neighbours sliding too) the
    direction s = K u/|K u| of the field, the micro-sliding velocity v_s = du/dvarsigma - f (1) from
    central differences of the computed field, and the angle of s to the slip."""
    g = fr.line("rectangle", A, B, eta, n=n)
    r = fr.steady_state("classic", "rectangle", sx, sy, ph, mu=MU, grid=g, **KW)
    ux, uy, sl, x, h = r.ux[0, 0], r.uy[0, 0], r.sliding[0, 0], g.x[0], g.h[0]
    xi = A - x
    inner = np.zeros_like(sl)
    inner[1:-1] = sl[1:-1] & sl[:-2] & sl[2:] & (xi[1:-1] > 0.05 * A) & (xi[1:-1] < 1.9 * A)
    j = np.nonzero(inner)[0]
    du = np.array([(ux[j + 1] - ux[j - 1]) / (2 * h), (uy[j + 1] - uy[j - 1]) / (2 * h)])
    f = np.array([sx - ph * eta + 0 * x[j], sy + ph * x[j]])
    vs = du - f
    s = np.array([ux[j], uy[j]]) / np.hypot(ux[j], uy[j])
    ang_slip = np.abs(np.angle(np.exp(1j * (np.arctan2(s[1], s[0]) - math.atan2(sy, sx)))))
    return j, s, vs, ang_slip


def test_spin_sliding_direction_is_not_the_slip_direction():
    # with spin the bristles slide along (5), v_s = -lambda s, and s turns away from the slip
    j, s, vs, ang = _sliding_directions(0.05, 0.03, 3.33)
    assert j.size > 50
    lam = -np.sum(vs * s, axis=0)
    cross = s[0] * vs[1] - s[1] * vs[0]
    assert np.all(lam > 0)  # sliding against s: lambda = |v_s| > 0
    assert np.max(np.abs(cross) / np.hypot(*vs)) < 1e-2  # v_s antiparallel to s (5)
    assert np.max(ang) > np.deg2rad(20.0)  # the sliding direction is not the slip direction
    # without spin it is: s = sigma/|sigma| at every sliding node
    j0, s0, vs0, ang0 = _sliding_directions(0.05, 0.03, 0.0)
    assert j0.size > 50 and np.max(ang0) < 1e-9


def test_subcritical_pure_spin_adheres_on_the_centre_line():
    # thin tyre (Sect. 4.2.2): |phi| <= phi_cr = 2 mu q*/(k a^2) gives full adhesion on y = 0;
    # above it the front half slides, the rear half re-adheres, and the bristle slides again, with
    # the opposite sign (50b), past xi - a = a sqrt(2 phi_cr/(phi + phi_cr)) (this adhesion solution
    # from u_y(a) = mu q*/k leaves the negative bound there)
    q = 3 * FZ / (8 * A * B)
    phi_cr = 2 * MU * q / (K * A * A)
    g = fr.line("rectangle", A, B, 0.0, n=400)
    r = fr.steady_state("classic", "rectangle", 0.0, 0.0, 0.9 * phi_cr, mu=MU, grid=g, **KW)
    assert not r.sliding[0, 0, 1:-1].any()
    r = fr.steady_state("classic", "rectangle", 0.0, 0.0, 1.3 * phi_cr, mu=MU, grid=g, **KW)
    xi = A - g.x[0]
    sl = r.sliding[0, 0]
    assert sl[(xi > 0.02 * A) & (xi < 0.98 * A)].all()
    t = A * math.sqrt(2 * phi_cr / (2.3 * phi_cr))
    assert not sl[(xi > 1.02 * A) & (xi < A + t - 0.02 * A)].any()  # re-adhesion
    back = (xi > A + t + 0.02 * A) & (xi < 1.99 * A)
    assert sl[back].all() and np.all(r.uy[0, 0][back] < 0)


def test_exact_tends_to_classic():
    d = []
    for ph in (1e-2, 1e-3):
        c = fr.steady_state("classic", "rectangle", 0.05, 0.05, ph, mu=MU, **KW)
        e = fr.steady_state("exact", "rectangle", 0.05, 0.05, ph, 0.9, mu=MU, **KW)
        d.append(float(np.hypot(e.Fx - c.Fx, e.Fy - c.Fy)))
    assert d[1] < 1e-4 * FZ and d[1] < 0.2 * d[0]


def test_anisotropic_stiffness_matches_isotropic_limit_and_differs_otherwise():
    r1 = fr.steady_state("classic", "rectangle", 0.05, 0.1, 2.0, mu=MU, **KW)
    Kiso = np.array([[K, 0.0], [0.0, K * (1 + 1e-12)]])
    r2 = fr.steady_state("classic", "rectangle", 0.05, 0.1, 2.0, mu=MU, k=Kiso, Fz=FZ, a=A, b=B)
    assert abs(r1.Fx - r2.Fx) < 1e-6 * FZ and abs(r1.Fy - r2.Fy) < 1e-6 * FZ
    r3 = fr.steady_state("classic", "rectangle", 0.05, 0.1, 2.0, mu=MU, k=np.diag([2 * K, K]), Fz=FZ, a=A, b=B)
    assert abs(r3.Fx - r1.Fx) > 10.0
    # on the bound everywhere the bristle slides
    sl = r3.sliding[0]
    q = np.hypot(r3.qx[0][sl], r3.qy[0][sl])
    assert np.allclose(q, MU * r3.qz[sl], rtol=1e-9, atol=1e-6)


def test_custom_pressure_is_normalised():
    def bump(x, y):
        return (1 - (x / A) ** 2) ** 2 * (1 - (y / B) ** 2)

    r = fr.steady_state("classic", "rectangle", 5.0, 0.0, 0.0, mu=MU, pressure=bump, **KW)
    assert r.Fx == pytest.approx(MU * FZ, rel=1e-3)


def test_vectorised_equals_one_by_one():
    sx = np.array([-0.1, 0.0, 0.07])
    r = fr.steady_state("exact", "ellipse", sx, 0.03, 3.33, 0.9, mu=MU, pressure="paraboloid", **KW)
    for i, v in enumerate(sx):
        one = fr.steady_state("exact", "ellipse", v, 0.03, 3.33, 0.9, mu=MU, pressure="paraboloid", **KW)
        assert one.Fy == pytest.approx(r.Fy[i], rel=1e-12)


# bad input ---------------------------------------------------------------------------------
@pytest.mark.parametrize("mu", [0.0, -1.0, float("nan")])
def test_bad_mu(mu):
    with pytest.raises(InputError, match=r"mu > 0|mu \(friction coefficient\) finite \(no NaN"):
        fr.steady_state("classic", "rectangle", 0.1, 0.0, 0.0, mu=mu, **KW)


@pytest.mark.parametrize("k", [np.array([[1e7, 2e7], [2e7, 1e7]]), -1e7, np.array([[0.0, 0.0], [0.0, 1e7]])])
def test_bad_stiffness(k):
    with pytest.raises(InputError, match="positive definite"):
        fr.steady_state("classic", "rectangle", 0.1, 0.0, 0.0, mu=MU, k=k, Fz=FZ, a=A, b=B)


@pytest.mark.parametrize("name,value", [("sigma_x", np.nan), ("sigma_y", np.inf), ("phi", -np.inf),
                                        ("chi_gamma", np.nan)])
def test_bad_slips(name, value):
    args = dict(sigma_x=0.1, sigma_y=0.0, phi=1.0, chi_gamma=0.9)
    args[name] = [0.0, value]
    with pytest.raises(InputError, match=f"{name} is finite"):
        fr.steady_state("exact", "rectangle", mu=MU, **args, **KW)


def test_bad_pressures():
    with pytest.raises(InputError, match="q_z >= 0"):
        fr.steady_state("classic", "rectangle", 0.1, 0, 0, mu=MU, pressure=lambda x, y: (x / A) ** 2 - 0.5 + 0 * y,
                        **KW)
    with pytest.raises(InputError, match="q_z = 0 on the boundary"):
        fr.steady_state("classic", "ellipse", 0.1, 0, 0, mu=MU, pressure=lambda x, y: 1.0 + 0 * x * y, **KW)
    with pytest.raises(InputError, match="q_z = 0 on the boundary"):
        fr.steady_state("classic", "rectangle", 0.1, 0, 0, mu=MU, pressure=lambda x, y: 1.1 - (x / A) ** 2 + 0 * y,
                        **KW)
    with pytest.raises(InputError, match="zero on the boundary"):
        fr.steady_state("classic", "rectangle", 0.1, 0, 0, mu=MU, pressure="paraboloid", **KW)
    # parabolic in x (49) as a callable: zero at x = +-a, not on y = +-b, which Assumption 4.2 allows
    r = fr.steady_state("classic", "rectangle", 0.1, 0.02, 1.0, mu=MU, pressure=lambda x, y: 1 - (x / A) ** 2 + 0 * y,
                        **KW)
    r2 = fr.steady_state("classic", "rectangle", 0.1, 0.02, 1.0, mu=MU, pressure="parabolic", **KW)
    assert r.Fx == pytest.approx(r2.Fx, rel=1e-9) and r.Mz == pytest.approx(r2.Mz, rel=1e-9)
    with pytest.raises(InputError, match="pressure is"):
        fr.steady_state("classic", "rectangle", 0.1, 0, 0, mu=MU, pressure="flat", **KW)


def test_bad_geometry_of_the_exact_theory():
    with pytest.raises(InputError, match="cambering centre"):
        fr.steady_state("exact", "rectangle", 0.1, 0, 30.0, 0.9, mu=MU, **KW)
    with pytest.raises(InputError, match=r"a\^2 <= b"):
        fr.steady_state("exact", "ellipse", 0.1, 0, 12.0, 0.9, mu=MU, k=K, Fz=FZ, a=0.2, b=0.05,
                        pressure="paraboloid")
    with pytest.raises(InputError, match="phi_gamma = chi_gamma phi equal"):
        fr.steady_state("exact", "rectangle", 0.1, 0, [1.0, 2.0], 0.9, mu=MU, **KW)


# claims of derivations/sect3_friction.py ----------------------------------------------------
def test_friction_claims_pass_and_a_wrong_law_fails():
    import sympy as sp

    from brushsym.verification.checks import ExactEqual
    from brushsym.verification.claims import REGISTRY

    REGISTRY.load()
    import brushsym.derivations.sect3_friction as D

    for cid in ("friction.sliding_law", "friction.brush_parabolic"):
        body = REGISTRY.get(cid).build()
        assert all(ch.run().ok for ch in body.checks), cid
    body = REGISTRY.get("friction.sliding_law").build()
    lam_derived = body.derived[0]
    s = sp.Matrix([sp.cos(D.theta), sp.sin(D.theta)])
    K = sp.Matrix([[D.kxx, D.kxy], [D.kxy, D.kyy]])
    f = sp.Matrix([D.fx, D.fy])
    wrong = (s.T * K * f)[0] / (s.T * K * s)[0]  # slip-parallel thinking: forgets the rise of the bound
    assert not ExactEqual("wrong lambda", lam_derived, wrong, strategies=D._TRIG).run().ok


# huge inputs: no overflow to silent zeros or NaN --------------------------------------------
@pytest.mark.parametrize("k", [K, np.diag([K, 2e7])])
@pytest.mark.parametrize("s", [1e200, 1e300])
def test_huge_slip_slides_everywhere_with_mu_Fz(k, s):
    ang = np.deg2rad([0.0, 40.0, -120.0])
    r = fr.steady_state("classic", "rectangle", s * np.cos(ang), s * np.sin(ang), 0.0, mu=MU, k=k, Fz=FZ, a=A, b=B)
    assert np.all(np.isfinite(r.Fx)) and np.all(np.isfinite(r.Fy))
    assert np.allclose(np.hypot(r.Fx, r.Fy), MU * FZ, rtol=1e-3)
    assert np.allclose(np.angle(np.exp(1j * (np.arctan2(r.Fy, r.Fx) - ang))), 0.0, atol=1e-3)


def test_huge_slip_in_the_exact_theory():
    r = fr.steady_state("exact", "rectangle", 1e250, 1e250, 3.33, 0.9, mu=MU, **KW)
    assert r.Fx == pytest.approx(MU * FZ / math.sqrt(2), rel=1e-3)
    assert r.Fy == pytest.approx(MU * FZ / math.sqrt(2), rel=1e-3)


def test_huge_spin_slides_around_the_centre():
    # |phi| -> inf, sigma = 0: f = phi (-y, x), every bristle slides along it, so F = 0 and
    # Mz = mu int q_z r dA (independent Gauss quadrature)
    r = fr.steady_state("classic", "rectangle", 0.0, 0.0, 1e300, mu=MU, **KW)
    pr = fr.make_pressure("parabolic", "rectangle", A, B, FZ)
    t, w = np.polynomial.legendre.leggauss(200)
    X, Y = np.meshgrid(A * t, B * t, indexing="ij")
    Mz = MU * np.sum(np.outer(w, w) * A * B * pr(X, Y) * np.hypot(X, Y))
    assert abs(r.Fx) < 1e-3 * FZ and abs(r.Fy) < 1e-3 * FZ
    assert r.Mz == pytest.approx(Mz, rel=2e-3)


def test_huge_spin_with_turning_coupling():
    # exact theory, chi_gamma = 0 (chi_psi = 1: coupling phi u in f, e = c phi in the step): phi = 1e300
    # gives the same saturated state as phi = 1e6, where nothing overflows
    r = fr.steady_state("exact", "rectangle", 0.0, 0.0, [1e6, 1e300], 0.0, mu=MU, **KW)
    assert np.all(np.isfinite(r.Mz)) and abs(r.Mz[0]) > 50.0
    assert r.Mz[1] == pytest.approx(r.Mz[0], rel=1e-4)
    assert r.Fx[1] == pytest.approx(r.Fx[0], abs=1e-3 * FZ) and r.Fy[1] == pytest.approx(r.Fy[0], abs=1e-3 * FZ)


def test_unrepresentable_forces_are_an_error():
    # full adhesion at sigma = 1e303: the shear stress k u overflows
    with pytest.raises(InputError, match="forces and moment finite"):
        fr.steady_state("classic", "rectangle", 1e303, 0.0, 0.0, mu=np.inf, **KW)


def test_asymmetric_stiffness_is_rejected():
    # positive definite (symmetric part 4.52e7 I) but not symmetric: the law on the bound is derived
    # for symmetric K_t only
    k = np.array([[4.52e7, 3e7], [-3e7, 4.52e7]])
    with pytest.raises(InputError, match=r"K_t symmetric.*Eq\. \(8\)"):
        fr.steady_state("classic", "rectangle", 0.1, 0.0, 0.0, mu=MU, k=k, Fz=FZ, a=A, b=B)


@pytest.mark.parametrize("change,msg", [
    (dict(a=0.08), "grid"), (dict(b=0.04), "grid"), (dict(patch="ellipse", pressure="paraboloid"), "grid"),
    (dict(theory="exact", chi_gamma=0.9), "theory and of phi_gamma"),
])
def test_grid_must_match_the_call(change, msg):
    g = fr.line("rectangle", A, B, 0.02, n=64)
    args = dict(theory="classic", patch="rectangle", sigma_x=0.05, sigma_y=0.02, phi=2.0, chi_gamma=1.0,
                mu=MU, k=K, Fz=FZ, a=A, b=B, grid=g)
    fr.steady_state(**args)  # the matching call runs
    args.update(change)
    with pytest.raises(InputError, match=msg):
        fr.steady_state(**args)


def test_exact_grid_must_match_phi_gamma():
    g = fr.characteristics("exact", "rectangle", A, B, 0.9 * 3.33, n=32, m=8)
    fr.steady_state("exact", "rectangle", 0.05, 0.02, 3.33, 0.9, mu=MU, grid=g, **KW)
    with pytest.raises(InputError, match="phi_gamma"):
        fr.steady_state("exact", "rectangle", 0.05, 0.02, 2.0, 0.9, mu=MU, grid=g, **KW)
    with pytest.raises(InputError, match="phi_gamma"):
        fr.steady_state("classic", "rectangle", 0.05, 0.02, 3.33, mu=MU, grid=g, **KW)


@pytest.mark.parametrize("change,msg", [(dict(a=0.08), "pressure is built"), (dict(Fz=2000.0), "load Fz")])
def test_pressure_object_must_match_the_call(change, msg):
    pr = fr.make_pressure("parabolic", "rectangle", A, B, FZ)
    args = dict(mu=MU, k=K, Fz=FZ, a=A, b=B, pressure=pr)
    fr.steady_state("classic", "rectangle", 0.05, 0.02, 2.0, **args)
    args.update(change)
    with pytest.raises(InputError, match=msg):
        fr.steady_state("classic", "rectangle", 0.05, 0.02, 2.0, **args)


@pytest.mark.parametrize("nm,msg", [(dict(n=2.5), "steps n an integer"), (dict(n=0), "steps n an integer"),
                                    (dict(m=1), "characteristics m an integer"), (dict(m=3.5), "characteristics m")])
def test_bad_discretisation(nm, msg):
    with pytest.raises(InputError, match=msg):
        fr.steady_state("classic", "rectangle", 0.1, 0.0, 0.0, mu=MU, **nm, **KW)


def test_large_finite_mu_differs_from_infinite_mu_by_the_clamped_edge_nodes():
    # finite mu keeps mu q_z = 0 at the trailing edge (u = 0 there); mu = inf does not: the gap at
    # fixed n is a discretisation error of order 1/n, not a difference of the limits
    gaps = []
    for n in (32, 128, 512):
        f = fr.steady_state("classic", "rectangle", 0.02, 0.01, 1.0, mu=1e9, n=n, **KW)
        i = fr.steady_state("classic", "rectangle", 0.02, 0.01, 1.0, mu=np.inf, n=n, **KW)
        assert f.sliding[0][:, -1].all() and not f.sliding[0][:, 1:-1].any()
        gaps.append(abs(float(f.Fx - i.Fx)))
    assert gaps[0] > 1.0 and gaps[2] < 0.1 * gaps[0]
    assert gaps[0] / gaps[1] == pytest.approx(4.0, rel=0.05)


@pytest.mark.parametrize("theory,patch,point", [("classic", "rectangle", (1, 0.1)), ("exact", "ellipse", (2, -0.05))])
def test_bristle_simulation_agrees_with_steady_state(theory, patch, point):
    """The markers of Figs. 1-2: the bristle-by-bristle simulation (no code of brushsym.solvers.friction)
    agrees with the steady solver at an operating point of the figures, and a wrong friction
    coefficient in the simulation (5 % larger) is detected."""
    from brushsym.sphinx.plots.sect3_friction import overlay_check

    res = dict(steps=800, paths=400)
    _, _, sim, st = overlay_check(theory, patch, points=(point,), **res)
    dF = float(np.hypot(sim[0] - st[0], sim[1] - st[1])[0]) / FZ
    dM = float(abs(sim[2] - st[2])[0])
    assert dF < 1e-3 and dM < 0.1, (dF, dM)
    _, _, bad, _ = overlay_check(theory, patch, points=(point,), mu=1.05 * MU, **res)
    dF_bad = float(np.hypot(bad[0] - st[0], bad[1] - st[1])[0]) / FZ
    assert dF_bad > 1e-2, dF_bad


def test_bristle_simulation_full_sliding_and_bad_input():
    """At a very large slip every bristle slides against the slip: |F| -> mu Fz along it; the
    simulation refuses a cambering centre inside the patch (circles (26a) closed in the patch)."""
    from brushsym.solvers.friction_bristles import bristle_steady_forces

    kw = dict(mu=MU, k=K, Fz=FZ, a=A, b=B, steps=400, paths=200)
    fx, fy, _ = bristle_steady_forces("exact", "ellipse", 20 * math.cos(0.6), 20 * math.sin(0.6), 3.33, 0.9,
                                      pressure="paraboloid", **kw)
    assert float(np.hypot(fx, fy)) == pytest.approx(MU * FZ, rel=2e-3)
    assert float(np.arctan2(fy, fx)) == pytest.approx(0.6, abs=2e-3)
    with pytest.raises(InputError, match="26a"):
        bristle_steady_forces("exact", "rectangle", 0.0, 0.05, 30.0, 0.9, pressure="parabolic", **kw)


# small spin: continuity into the straight-line limit ------------------------------------------
SWEEP = np.concatenate([[0.0], np.geomspace(1e-300, 1e2, 41)])


@pytest.mark.parametrize("patch,pr", [("rectangle", "parabolic"), ("ellipse", "paraboloid")])
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_exact_theory_is_continuous_down_to_zero_spin(patch, pr, sign):
    """phi from 1e-300 to 1e2 1/m (chi_gamma = 0.1: phi_gamma up to 10 1/m): the forces tend to
    those at phi = 0 (the straight-line member of the grid), within 1e-6 relative wherever the
    spin changes them by less, and nowhere jump (Lipschitz in phi along the sweep)."""
    F = []
    for ph in sign * SWEEP:
        r = fr.steady_state("exact", patch, 0.02, 0.1, ph, 0.1, mu=MU, pressure=pr, estimate=False, **KW)
        assert np.isfinite(r.sliding_fraction).all()
        F.append((float(r.Fx), float(r.Fy), float(r.Mz)))
    F = np.array(F)
    F0 = F[0]
    scale = np.hypot(F0[0], F0[1])
    dF = np.hypot(F[:, 0] - F0[0], F[:, 1] - F0[1]) / scale
    small = SWEEP <= 1e-8
    assert np.max(dF[small]) < 1e-6, dF[small]
    # no jump anywhere: |F(phi_i) - F(phi_j)| <= L |phi_i - phi_j| with L of the order of Fz a
    L = 10 * FZ * A
    step = np.hypot(np.diff(F[:, 0]), np.diff(F[:, 1]))
    assert np.all(step <= L * np.abs(np.diff(SWEEP)) + 1e-9 * scale), np.max(step / np.abs(np.diff(SWEEP)))


@pytest.mark.parametrize("phi", [1e-15, -1e-15, 1e-14, -1e-14, 1e-300, -1e-300])
@pytest.mark.parametrize("patch,pr", [("rectangle", "parabolic"), ("ellipse", "paraboloid")])
def test_exact_theory_at_tiny_spin_equals_the_classic_limit(phi, patch, pr):
    # the cases of the defect: exact theory, sigma_y = 0.1, tiny phi (chi_gamma = 1: phi_gamma = phi)
    c = fr.steady_state("classic", patch, 0.0, 0.1, 0.0, mu=MU, pressure=pr, **KW)
    e = fr.steady_state("exact", patch, 0.0, 0.1, phi, 1.0, mu=MU, pressure=pr, **KW)
    assert float(c.Fy) > 2000.0
    # two discretisations of the same limit: within their error estimates
    tol = float(c.err_F + e.err_F)
    assert abs(float(e.Fy - c.Fy)) <= tol and tol < 1e-3 * FZ
    assert 0 < float(e.sliding_fraction) < 1


def test_exact_grid_is_regular_at_zero_curvature():
    for patch in ("rectangle", "ellipse"):
        g0 = fr.characteristics("exact", patch, A, B, 0.0)
        g1 = fr.characteristics("exact", patch, A, B, 1e-300)
        assert np.array_equal(g0.x, g1.x) and np.array_equal(g0.w, g1.w)
        assert np.all(g0.y == g0.y[:, :1])  # the straight lines y = eta


# self-checks: each fails on a deliberately wrong input ----------------------------------------
def _result():
    return fr.steady_state("exact", "rectangle", 0.05, 0.03, 3.33, 0.9, mu=MU, n=32, m=16, estimate=False, **KW)


def test_self_check_grid_area_fails_on_a_grid_that_lost_area():
    g = fr.characteristics("exact", "rectangle", A, B, 0.9 * 3.33, n=32, m=16)
    fr.check_grid(g)
    bad = dataclasses.replace(g, w=g.w * 0.98)
    with pytest.raises(InputError, match="self-check 'grid area'"):
        fr.check_grid(bad)
    with pytest.raises(InputError, match="self-check 'grid area'"):
        fr.steady_state("exact", "rectangle", 0.05, 0.03, 3.33, 0.9, mu=MU, grid=bad, **KW)


def test_self_check_grid_nodes_in_the_patch():
    g = fr.characteristics("classic", "ellipse", A, B, n=16, m=8)
    with pytest.raises(InputError, match="self-check 'grid in the patch'"):
        fr.check_grid(dataclasses.replace(g, x=g.x * 1.01))
    with pytest.raises(InputError, match="self-check 'grid finite'"):
        fr.check_grid(dataclasses.replace(g, y=np.where(g.y > 0, np.nan, g.y)))
    with pytest.raises(InputError, match="self-check 'grid weights'"):
        fr.check_grid(dataclasses.replace(g, w=-g.w))


def test_self_check_load_fails_on_a_pressure_not_normalised_to_Fz():
    good = fr.make_pressure("parabolic", "rectangle", A, B, FZ)
    wrong = fr.Pressure("twice", lambda x, y: 2 * good(x, y), None, FZ, "rectangle", A, B)
    fr.steady_state("classic", "rectangle", 0.05, 0.03, 1.0, mu=MU, pressure=good, **KW)
    with pytest.raises(InputError, match="self-check 'load'"):
        fr.steady_state("classic", "rectangle", 0.05, 0.03, 1.0, mu=MU, pressure=wrong, **KW)


def test_self_check_load_refuses_a_grid_too_coarse_for_the_load():
    # the exact theory at phi_gamma = 19.9 1/m on 6 lines of 6 steps: the area is within 1e-3, the load
    # 10 % off
    with pytest.raises(InputError, match="self-check 'load'"):
        fr.steady_state("exact", "rectangle", 0.05, 0.03, 19.9, 1.0, mu=MU, n=6, m=6, **KW)
    fr.steady_state("exact", "rectangle", 0.05, 0.03, 19.9, 1.0, mu=MU, **KW)  # the defaults pass


def test_self_check_friction_bound_and_force_bound_and_finite():
    r = _result()
    fr.check_result(r)
    with pytest.raises(InputError, match="self-check 'friction bound'"):
        fr.check_result(dataclasses.replace(r, qx=r.qx * 1.01, qy=r.qy * 1.01))
    big = MU * FZ * 1.01
    with pytest.raises(InputError, match="self-check 'force bound'"):
        fr.check_result(dataclasses.replace(r, Fx=np.array([big])))
    with pytest.raises(InputError, match="self-check 'force bound'"):
        fr.check_result(dataclasses.replace(r, Mz=np.array([1e4])))
    with pytest.raises(InputError, match="self-check 'finite'"):
        fr.check_result(dataclasses.replace(r, Fy=np.array([np.nan])))


def test_the_march_is_checked_before_a_result_is_returned(monkeypatch):
    real = fr._march

    def too_far(*args):
        ux, uy, sl = real(*args)
        return 1.5 * ux, 1.5 * uy, sl

    monkeypatch.setattr(fr, "_march", too_far)
    with pytest.raises(InputError, match="self-check 'friction bound'"):
        fr.steady_state("classic", "rectangle", 0.05, 0.03, 1.0, mu=MU, **KW)


# error estimate ------------------------------------------------------------------------------
@pytest.mark.parametrize("patch,pr,phi,cg", [("ellipse", "paraboloid", 12.0, 1.0), ("ellipse", "parabolic", -15.0, 1.0),
                                             ("rectangle", "biparabolic", 18.0, 1.0), ("rectangle", "parabolic", 8.0, 0.3)])
def test_error_estimate_bounds_the_error_of_the_defaults(patch, pr, phi, cg):
    sx = np.array([-0.2, 0.0, 0.05, 0.3])
    r = fr.steady_state("exact", patch, sx, 0.04, phi, cg, mu=MU, pressure=pr, **KW)
    R = fr.steady_state("exact", patch, sx, 0.04, phi, cg, mu=MU, pressure=pr, n=1024, m=256, estimate=False, **KW)
    err = np.hypot(r.Fx - R.Fx, r.Fy - R.Fy)
    assert r.half == (fr.DEFAULT_STEPS // 2, fr.DEFAULT_LINES[("exact", patch)] // 2)
    assert np.all(err <= r.err_F), (err, r.err_F)
    assert np.all(np.abs(r.Mz - R.Mz) <= r.err_Mz), (np.abs(r.Mz - R.Mz), r.err_Mz)


def test_error_estimate_is_none_for_a_given_grid_or_a_tiny_one():
    g = fr.line("rectangle", A, B, 0.01, n=64)
    assert fr.steady_state("classic", "rectangle", 0.05, 0.03, 1.0, mu=MU, grid=g, **KW).err_F is None
    assert fr.steady_state("classic", "rectangle", 0.05, 0.03, 1.0, mu=MU, n=2, m=8, **KW).err_F is None
    r = fr.steady_state("classic", "rectangle", 0.05, 0.03, 1.0, mu=MU, n=8, m=4, **KW)
    assert r.half == (4, 2) and np.all(r.err_F > 0)


# bad input classes ---------------------------------------------------------------------------
GOOD = dict(theory="classic", patch="rectangle", sigma_x=0.05, sigma_y=0.02, phi=1.0, chi_gamma=1.0, mu=MU, k=K,
            Fz=FZ, a=A, b=B)


@pytest.mark.parametrize("name,value,msg", [
    ("sigma_x", "0.1", "sigma_x real numbers"), ("sigma_y", None, "sigma_y real numbers"),
    ("phi", 1 + 1j, "phi real numbers"), ("chi_gamma", True, "chi_gamma real numbers"),
    ("sigma_x", [0.1, "a"], "sigma_x real numbers"), ("sigma_x", [[0.1, 0.2], [0.3]], "sigma_x real numbers"),
    ("sigma_x", [], "at least one operating point"),
    ("mu", "1", "mu .*a real number"), ("mu", [1.0, 2.0], "mu .*a real number"), ("mu", None, "mu .*a real number"),
    ("k", "4e7", "K_t is a real number"), ("k", 4e7 + 0j, "K_t is a real number"), ("k", np.ones(3), "2x2"),
    ("Fz", np.array([3000.0, 1.0]), "Fz .*a real number"), ("Fz", 0.0, "Fz .*> 0"), ("Fz", np.inf, "Fz .*finite"),
    ("a", "0.075", "a .*a real number"), ("a", -0.075, "a .*> 0"), ("a", 1e300, r"a .*in \[1e-100, 1e\+100\]"),
    ("b", 0.0, "b .*> 0"), ("b", np.nan, "b .*finite"), ("b", 1e-200, "b .*in"),
    ("theory", "Exact", "theory is"), ("theory", None, "theory is"), ("patch", ["rectangle"], "patch is"),
    ("pressure", None, "pressure is"), ("pressure", lambda x, y: 1 / 0, "pressure callable q.*evaluates"),
    ("pressure", lambda x, y: np.ones(3), "shape of x and y"), ("pressure", lambda x, y: x * 1j, "real numbers"),
    ("n", "128", "steps n an integer"), ("n", 7, "even"), ("n", 10 ** 9, "cap on memory"), ("n", True, "integer"),
    ("m", 2.5, "characteristics m an integer"), ("m", 10 ** 6, "cap on memory"), ("m", 1, ">= 2"),
    ("grid", "lines", "grid a brushsym.solvers.friction.Characteristics"), ("estimate", "yes", "estimate True or False"),
])
def test_bad_input_is_refused_naming_the_condition(name, value, msg):
    args = dict(GOOD, **{name: value})
    with pytest.raises(InputError, match=msg):
        fr.steady_state(**args)


def test_slips_of_shapes_that_do_not_broadcast_are_refused():
    with pytest.raises(InputError, match="broadcastable"):
        fr.steady_state("classic", "rectangle", [0.1, 0.2, 0.3], [0.0, 0.1], 0.0, mu=MU, **KW)


def test_too_many_nodes_is_refused_before_any_work():
    sx = np.zeros(20000)
    with pytest.raises(InputError, match="cap on memory and time"):
        fr.steady_state("classic", "rectangle", sx, 0.02, 0.0, mu=MU, **KW)


@pytest.mark.parametrize("bad", [dict(a="1"), dict(n=3), dict(phi_gamma="0"), dict(patch=None), dict(m=0)])
def test_characteristics_refuses_bad_input(bad):
    args = dict(theory="exact", patch="rectangle", a=A, b=B, phi_gamma=1.0, n=16, m=8)
    args.update(bad)
    with pytest.raises(InputError):
        fr.characteristics(**args)


def test_steady_forces_refuses_and_answers():
    Fx, Fy, Mz = fr.steady_forces("classic", "rectangle", [0.01, 0.02], 0.0, 0.0, mu=MU, **KW)
    assert Fx.shape == (2,) and np.all(np.diff(Fx) > 0)
    with pytest.raises(InputError, match="sigma_x real numbers"):
        fr.steady_forces("classic", "rectangle", "0.01", 0.0, 0.0, mu=MU, **KW)


@pytest.mark.parametrize("theory", ["classic", "exact"])
def test_wide_and_tiny_patches_answer_with_checked_results(theory):
    # b > a (a wide rectangle): the same physics, checked against the bristle simulation
    from brushsym.solvers.friction_bristles import bristle_steady_forces

    r = fr.steady_state(theory, "rectangle", 0.05, 0.03, 3.0, 0.9, mu=MU, k=K, Fz=FZ, a=0.05, b=0.075)
    s = bristle_steady_forces(theory, "rectangle", 0.05, 0.03, 3.0, 0.9, mu=MU, k=K, Fz=FZ, a=0.05, b=0.075,
                              pressure="parabolic", steps=400, paths=200)
    assert float(np.hypot(s[0] - r.Fx, s[1] - r.Fy)) < 2e-3 * FZ
    # a patch a million times smaller with the spin scaled up: the same forces (similarity
    # x -> x/L, phi -> phi L, k -> k L^3 keeps the law (1) and the bound (4a) invariant)
    L = 1e-6
    t = fr.steady_state(theory, "rectangle", 0.05, 0.03, 3.0 / L, 0.9, mu=MU, k=K / L ** 3, Fz=FZ, a=0.075 * L,
                        b=0.05 * L, estimate=False)
    u = fr.steady_state(theory, "rectangle", 0.05, 0.03, 3.0, 0.9, mu=MU, k=K, Fz=FZ, a=0.075, b=0.05,
                        estimate=False)
    assert float(t.Fx) == pytest.approx(float(u.Fx), rel=1e-8, abs=1e-8 * FZ)
    assert float(t.Fy) == pytest.approx(float(u.Fy), rel=1e-8, abs=1e-8 * FZ)
    assert float(t.Mz) == pytest.approx(float(u.Mz) * L, rel=1e-6, abs=1e-8 * FZ * L)


# anisotropic stiffness (8) against the bristle simulation -----------------------------------------
@pytest.mark.parametrize("theory,patch,pr", [("exact", "rectangle", "parabolic"), ("exact", "ellipse", "paraboloid")])
def test_anisotropic_stiffness_against_bristle_simulation(theory, patch, pr):
    """General symmetric K_t with k_xy != 0: the solver's anisotropic path (bisection on the
    sliding law) against the bristle simulation (implicit projection onto the friction ellipse,
    no code shared); with k_xy of the other sign the simulation differs by far more."""
    from brushsym.solvers.friction_bristles import bristle_steady_forces

    Kt = np.array([[4.52e7, 1.2e7], [1.2e7, 2.6e7]])
    sx, sy = np.array([0.05, -0.1]), np.array([0.03, 0.05])
    kw = dict(mu=MU, Fz=FZ, a=A, b=B, pressure=pr)
    r = fr.steady_state(theory, patch, sx, sy, 3.33, 0.9, k=Kt, m=128 if patch == "rectangle" else 48, **kw)
    s = bristle_steady_forces(theory, patch, sx, sy, 3.33, 0.9, k=Kt, steps=400, paths=200, **kw)
    assert np.max(np.hypot(s[0] - r.Fx, s[1] - r.Fy)) < 1e-3 * FZ
    assert np.max(np.abs(s[2] - r.Mz)) < 0.15
    flipped = Kt * np.array([[1, -1], [-1, 1]])
    f = bristle_steady_forces(theory, patch, sx, sy, 3.33, 0.9, k=flipped, steps=400, paths=200, **kw)
    assert np.min(np.hypot(f[0] - r.Fx, f[1] - r.Fy)) > 3e-2 * FZ


def test_accuracy_study_of_the_defaults_and_their_estimate():
    """A small run of the docs' accuracy study over the whole domain: every case present, the
    errors of the defaults below 1 % of Fz and covered by the error estimate."""
    from brushsym.sphinx.plots.sect3_friction import accuracy_study

    rows = accuracy_study(seed=7, per_case=3, ref=(512, 128))
    assert {(r["theory"], r["patch"], r["pressure"]) for r in rows} == {
        (th, pt, pr) for th in ("classic", "exact") for pt, prs in
        (("rectangle", ("parabolic", "biparabolic")), ("ellipse", ("parabolic", "biparabolic", "paraboloid")))
        for pr in prs}
    assert max(abs(r["phi"]) for r in rows) > 10
    assert all(r["err"] < 1e-2 * FZ for r in rows)
    assert all(r["err"] <= r["est"] for r in rows), [(r["err"], r["est"]) for r in rows if r["err"] > r["est"]]


# extrapolation in the step count -----------------------------------------------------------
def test_extrapolate_default_off_and_is_richardson_of_two_runs():
    """Off by default (the run at n steps as it is); on, the forces are F(n) + (F(n) - F(n/2)) / 3 of
    two separate runs, the fields those of the n-step run."""
    sx = np.array([-0.2, 0.01, 0.1])
    kw = dict(mu=MU, pressure="paraboloid", n=32, m=12, estimate=False, **KW)
    plain = fr.steady_state("exact", "ellipse", sx, 0.03, 3.33, 0.9, **kw)
    assert not plain.extrapolated
    same = fr.steady_state("exact", "ellipse", sx, 0.03, 3.33, 0.9, extrapolate=False, **kw)
    assert np.array_equal(plain.Fx, same.Fx) and np.array_equal(plain.Mz, same.Mz)
    half = fr.steady_state("exact", "ellipse", sx, 0.03, 3.33, 0.9, **dict(kw, n=16))
    ex = fr.steady_state("exact", "ellipse", sx, 0.03, 3.33, 0.9, extrapolate=True, **kw)
    assert ex.extrapolated
    for f in ("Fx", "Fy", "Mz"):
        want = getattr(plain, f) + (getattr(plain, f) - getattr(half, f)) / 3
        np.testing.assert_allclose(getattr(ex, f), want, rtol=1e-13, atol=1e-12)
    np.testing.assert_array_equal(ex.sliding_fraction, plain.sliding_fraction)
    assert np.all(np.abs(ex.Fy - plain.Fy) > 1e-6)  # the correction is not zero


@pytest.mark.parametrize("theory,patch", [("classic", "rectangle"), ("exact", "ellipse")])
def test_extrapolate_is_closer_to_the_converged_forces(theory, patch):
    """At the same n the extrapolated forces are closer to a fine run (n = 512) than the plain ones
    (the march is second order in the step), at points with adhesion and sliding."""
    pr = "paraboloid" if patch == "ellipse" else "parabolic"
    sx = np.array([-0.15, 0.02, 0.08])
    kw = dict(mu=MU, pressure=pr, m=24, estimate=False, **KW)
    ref = fr.steady_state(theory, patch, sx, 0.03, 3.33, 0.9, n=512, **kw)
    plain = fr.steady_state(theory, patch, sx, 0.03, 3.33, 0.9, n=24, **kw)
    ex = fr.steady_state(theory, patch, sx, 0.03, 3.33, 0.9, n=24, extrapolate=True, **kw)
    e_plain = np.hypot(plain.Fx - ref.Fx, plain.Fy - ref.Fy)
    e_ex = np.hypot(ex.Fx - ref.Fx, ex.Fy - ref.Fy)
    assert np.max(e_ex) < 0.6 * np.max(e_plain)


@pytest.mark.parametrize("kw,words", [(dict(extrapolate="yes"), "extrapolate True or False"),
                                      (dict(extrapolate=True, n=42), "multiple of 4"),
                                      (dict(extrapolate=True, grid="g"), "not with a given grid")])
def test_bad_extrapolate(kw, words):
    if kw.get("grid") == "g":
        kw["grid"] = fr.characteristics("classic", "rectangle", A, B, 0.0, 16, 8)
    with pytest.raises(InputError, match=words):
        fr.steady_state("classic", "rectangle", 0.1, 0.0, 0.0, mu=MU, **dict(KW, **kw))


def test_exact_rectangle_feet_panels_converge_across_the_characteristics():
    # the three panels of the feet of the arcs on the rectangle, each with its change of variable
    # (friction._arcs): at the Figs. 1-2 point sigma = (0.03, 0.01) 24 feet are within 1e-3 of |F| of
    # 96 on the same steps (a smooth step on every panel with m/6, 2m/3, m/6 of the feet left 1.8e-3)
    assert [sum(fr.rectangle_arc_panels(m)) for m in (9, 16, 24, 64, 100)] == [9, 16, 24, 64, 100]
    kw = dict(mu=MU, n=160, estimate=False, **KW)
    ref = fr.steady_state("exact", "rectangle", 0.03, 0.01, 3.33, 0.9, m=96, **kw)
    r = fr.steady_state("exact", "rectangle", 0.03, 0.01, 3.33, 0.9, m=24, **kw)
    err = math.hypot(float(r.Fx - ref.Fx), float(r.Fy - ref.Fy)) / math.hypot(float(ref.Fx), float(ref.Fy))
    assert err < 1e-3, err
    # continuous in the camber spin where the middle panel's map leans towards the one-sided one
    f = [float(fr.steady_state("exact", "rectangle", 0.05, 0.03, ph, 1.0, m=24, **kw).Fy) for ph in (12.0, 12.0 + 1e-7)]
    assert abs(f[1] - f[0]) <= 1e-6 * abs(f[0])
