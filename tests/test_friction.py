"""Steady state with limited friction (brushsym.friction): full adhesion against the generated
closed forms, the closed-form brush model with parabolic pressure, full sliding, the sliding
direction against an independent bristle simulation, the exact theory tending to the classic one,
re-adhesion, bad input."""

import math

import numpy as np
import pytest

from brushsym import friction as fr
from brushsym.errors import InputError
from brushsym.numeric import brushsym_numeric as bn
from brushsym.plots_friction import PAPER, _line_check, brush_closed_form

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
    from brushsym.plots_friction import _arc_check

    worst, prof = _arc_check(patch, cases=(case,), n=256, every=20)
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

    from brushsym.checks import ExactEqual
    from brushsym.claims import REGISTRY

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
    """The markers of Figs. 1-2: the bristle-by-bristle simulation (no code of brushsym.friction)
    agrees with the steady solver at an operating point of the figures, and a wrong friction
    coefficient in the simulation (5 % larger) is detected."""
    from brushsym.plots_friction import overlay_check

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
