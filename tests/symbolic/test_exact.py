"""The exact theory (Sect. 3, App. A): checks that can fail, generated evaluators against mpmath
at 50 digits and against the independent integration of the characteristics, bad input."""

import mpmath
import numpy as np
import pytest
import sympy as sp

from brushsym.symbolic import model as M
from brushsym.symbolic import symbols as S
from brushsym.symbolic.calculus import merge_integrals, trig_reduce
from brushsym.verification.checks import ExactZero
from brushsym.verification.claims import REGISTRY
from brushsym.errors import InputError
from brushsym.numeric import brushsym_numeric as bn
from brushsym.solvers.mp_reference import MPReference
from brushsym.symbolic import arb as arb_ref
from brushsym.symbolic.special import MPMATH_NAMESPACE

REGISTRY.load()
import brushsym.derivations.appA_exact_patches as A  # noqa: E402
import brushsym.derivations.sect3_exact as E  # noqa: E402

SYMS = [S.x, S.y, S.sigma_x, S.sigma_y, S.phi, S.chi_gamma, S.a, S.b]


@pytest.fixture(scope="module")
def clib(tmp_path_factory):
    from brushsym.codegen.cbuild import CLibrary, compile_library
    return CLibrary(compile_library(tmp_path_factory.mktemp("clib_exact")))


def test_trig_reduce_decides():
    t, u = sp.symbols("t u", real=True)
    assert trig_reduce(sp.sin(t + u) - sp.sin(t) * sp.cos(u) - sp.cos(t) * sp.sin(u)) == 0
    assert trig_reduce(sp.sin(t) ** 2 + sp.cos(t) ** 2 - 1) == 0
    assert trig_reduce(sp.sin(t + u) - sp.sin(t) * sp.cos(u)) != 0
    f = sp.Function("f")
    assert trig_reduce(f(sp.cos(t) ** 2) - f(1 - sp.sin(t) ** 2)) == 0


def test_integral_solution_check_fails_on_a_wrong_formula():
    """(17c) with the sign of the source flipped must not pass."""
    xs, zs, traj = E.integral_solution()
    s_of = S.varsigma + E.s0
    wrong = (M.turn_tensor(E._phipsi_f(s_of)) * zs - sp.Matrix([E.sx_f(s_of), E.sy_f(s_of)])
             + M.spin_tensor(E.phi_f(s_of)) * traj.subs(E._t, S.varsigma))
    merge = (("merge", lambda e: merge_integrals(e, simplify_integrand=trig_reduce)),)
    r = ExactZero("wrong", lambda: zs.diff(S.varsigma) - wrong, strategies=merge, doit=False).run()
    assert not r.ok


def test_transient_pde_check_fails_on_a_wrong_formula():
    wrong = E.u_plus_paper() + sp.Matrix([S.s * S.x, 0])
    r = ExactZero("wrong", lambda: E.exact_residual(wrong),
                  strategies=(("trig", trig_reduce),)).run()
    assert not r.ok


@pytest.mark.parametrize("patch", ["rectangle", "ellipse"])
def test_generated_steady_state_against_mpmath_50_digits(patch, clib):
    """Normwise error <= 1e-12 (NumPy and C) at seeded points including zero and tiny spins,
    chi_gamma = 0 and 1; no NaN or Inf (the full 10^5-point run: benchmarks/exact_accuracy.py).
    The references: the regular form evaluated in arb ball arithmetic, each component
    certified by interval arithmetic to 50 digits (relative radius below 2**-169, the
    branches of the Piecewise decided only on non-overlapping balls); on a seeded subset they
    agree with the mpmath evaluation at 50 digits."""
    args = A.physical_sample(patch, 600, 11)
    got = getattr(bn, f"exact_u_steady_{patch}")(*args)
    cgot = clib.call(f"exact_u_steady_{patch}", *args)
    _, u = A.regular_solution(patch, special=True, params="paper")
    g = arb_ref.lambdify(SYMS, [u[0], u[1]])
    bits = arb_ref.bits_for_digits(50)
    worst = 0.0
    for i in range(len(args[0])):
        ref = np.array(arb_ref.evaluate(g, [float(c[i]) for c in args], bits)[0])
        for ux, uy in ((got.ux[i], got.uy[i]), (cgot[0][i], cgot[1][i])):
            assert np.isfinite(ux) and np.isfinite(uy)
            worst = max(worst, np.hypot(ux - ref[0], uy - ref[1]) / max(np.hypot(*ref), 1e-300))
    assert worst <= 1e-12, worst
    # the certified references are the mpmath ones (50 digits) on a seeded subset
    f = sp.lambdify(SYMS, [u[0], u[1]], modules=[MPMATH_NAMESPACE, "mpmath"])
    for i in np.random.default_rng(12).choice(len(args[0]), 25, replace=False):
        point = [float(c[i]) for c in args]
        have = arb_ref.evaluate(g, point, bits, balls=True)[0]
        with mpmath.workdps(60):
            want = f(*[mpmath.mpf(v) for v in point])
            for ball, w in zip(have, want):
                man, ex = ball.mid().man_exp()
                mid = mpmath.mpf((int(man), int(ex)))  # exact
                assert abs(mid - w) <= mpmath.mpf(10) ** -45 * abs(w) + 1e-300, (point, ball, w)


def test_certified_references_can_fail():
    """The arb reference of the steady state at a perturbed point misses the generated value by
    far more than 1e-12; a branch that no precision decides, or a ball that never narrows,
    is refused."""
    patch = "rectangle"
    args = A.physical_sample(patch, 40, 11)
    _, u = A.regular_solution(patch, special=True, params="paper")
    g = arb_ref.lambdify(SYMS, [u[0], u[1]])
    got = bn.exact_u_steady_rectangle(*args)
    worst = 0.0
    for i in range(len(args[0])):
        point = [float(c[i]) for c in args]
        point[2] *= 1 + 2.0 ** -30  # sigma_x moved
        ref = arb_ref.evaluate(g, point, 169)[0]
        worst = max(worst, np.hypot(got.ux[i] - ref[0], got.uy[i] - ref[1]) / max(np.hypot(*ref), 1e-300))
    assert worst > 1e-9
    t = sp.Symbol("t", real=True)
    never = arb_ref.lambdify([t], [sp.Piecewise((1, sp.sin(t) ** 2 + sp.cos(t) ** 2 - 1 > 0), (2, True))])
    with pytest.raises(arb_ref.CertificationError, match="not certified"):
        arb_ref.evaluate(never, [0.3], 169)
    decided = arb_ref.lambdify([t], [sp.Piecewise((1, t ** 2 - sp.Rational(9, 100) > 0), (2, True))])
    assert arb_ref.evaluate(decided, [0.3], 169)[0] == [2.0]  # the double 0.3 is below 3/10
    assert arb_ref.evaluate(decided, [float(np.nextafter(0.3, 1))], 169)[0] == [1.0]
    narrowed = arb_ref.lambdify([t], [(sp.sin(t) + 1) - sp.sin(t) * sp.cos(t) / sp.cos(t)])
    assert arb_ref.evaluate(narrowed, [0.3], 169)[0] == [1.0]  # a wide ball at first
    with pytest.raises(InputError, match="finite"):
        arb_ref.evaluate(decided, [float("inf")], 169)
    cancel = arb_ref.lambdify([t], [sp.sin(t) ** 2 + sp.cos(t) ** 2 - 1])
    with pytest.raises(arb_ref.CertificationError, match="not certified"):
        arb_ref.evaluate(cancel, [0.3], 169)


@pytest.mark.parametrize("patch", ["rectangle", "ellipse"])
@pytest.mark.parametrize("phi,chi", [(3.33, 0.9), (-8.0, 0.6), (12.0, 1.0), (-15.0, 0.0), (0.0, 0.5)])
def test_generated_steady_state_against_the_characteristic_odes(patch, phi, chi):
    a, b = 0.075, 0.05
    rng = np.random.default_rng(5)
    ref = MPReference(patch, a, b, sigma_x=0.05, sigma_y=-0.04, phi=phi, chi_gamma=chi, dps=20)
    for _ in range(6):
        t, w = rng.uniform(-0.95, 0.95, 2)
        if patch == "ellipse" and t * t + w * w > 0.9:
            t, w = t / 2, w / 2
        r = ref.solve(t * a, w * b)
        got = getattr(bn, f"exact_u_steady_{patch}")(t * a, w * b, 0.05, -0.04, phi, chi, a, b)
        assert abs(got.ux - float(r.ux)) + abs(got.uy - float(r.uy)) <= 1e-12
        assert abs(got.Sigma - float(r.Sigma)) <= 1e-12


def test_overlap_of_P2_and_P3_resolved_as_P3():
    """The erratum's point: the evaluator takes the entry through L3, as the ODEs do."""
    a, b, phi, chi = 0.2, 0.05, 10 / 0.9, 0.9
    r = MPReference("rectangle", a, b, sigma_x=0.1, sigma_y=0.05, phi=phi, chi_gamma=chi, dps=20).solve(
        -0.1, -0.045)
    got = bn.exact_u_steady_rectangle(-0.1, -0.045, 0.1, 0.05, phi, chi, a, b)
    assert abs(got.ux - float(r.ux)) + abs(got.uy - float(r.uy)) <= 1e-12


def test_limits_are_continuous():
    """phi -> 0, chi_gamma -> 0 and -> 1: the evaluator is continuous there (no 0/0)."""
    args = (0.03, 0.01, 0.05, -0.04)
    for (phi, chi), (phi0, chi0) in (((1e-12, 0.7), (0.0, 0.7)), ((3.0, 1e-13), (3.0, 0.0)),
                                     ((3.0, 1 - 1e-13), (3.0, 1.0))):
        u1 = bn.exact_u_steady_rectangle(*args, phi, chi, 0.075, 0.05)
        u0 = bn.exact_u_steady_rectangle(*args, phi0, chi0, 0.075, 0.05)
        assert abs(u1.ux - u0.ux) + abs(u1.uy - u0.uy) < 1e-11


def test_global_solution_initial_condition_and_steady_state():
    a, b = 0.075, 0.05
    x, y = np.array([0.02, -0.06, 0.07]), np.array([0.01, -0.03, 0.04])

    def ic(X, Y):
        return 1e-3 * (a - X) * (1 + Y), 0 * X

    at0 = bn.exact_u_rectangle(x, y, 0.0, 0.05, -0.04, 3.33, 0.9, a, b, ic)
    np.testing.assert_allclose(at0.ux, 1e-3 * (a - x) * (1 + y), rtol=1e-14)
    late = bn.exact_u_rectangle(x, y, 10 * a, 0.05, -0.04, 3.33, 0.9, a, b, ic)
    st = bn.exact_u_steady_rectangle(x, y, 0.05, -0.04, 3.33, 0.9, a, b)
    np.testing.assert_allclose(late.ux, st.ux, rtol=1e-14)
    # transient against the ODEs with the IC
    s = 0.05
    mid = bn.exact_u_rectangle(x, y, s, 0.05, -0.04, 3.33, 0.9, a, b, ic)
    ref = MPReference("rectangle", a, b, sigma_x=0.05, sigma_y=-0.04, phi=3.33, chi_gamma=0.9, dps=20)
    for i in range(3):
        r = ref.solve(x[i], y[i], s, ic=lambda X, Y: (mpmath.mpf("1e-3") * (a - X) * (1 + Y), mpmath.mpf(0)))
        assert abs(mid.ux[i] - float(r.ux)) + abs(mid.uy[i] - float(r.uy)) <= 1e-12


def test_bad_input_names_the_condition(clib):
    with pytest.raises(InputError, match="54a/54b"):
        bn.exact_u_steady_rectangle(0.0, 0.0, 0.0, 0.0, 30.0, 1.0, 0.075, 0.05)  # b phi_gamma = 1.5
    with pytest.raises(InputError, match="Sect. 3.3"):
        bn.exact_u_steady_ellipse(0.0, 0.0, 0.0, 0.0, 15.0, 1.0, 0.15, 0.05)  # a^2 > b(b + 1/phi_gamma)
    with pytest.raises(InputError, match="inside the rectangular patch"):
        bn.exact_u_steady_rectangle(0.08, 0.0, 0.0, 0.0, 3.0, 1.0, 0.075, 0.05)
    rc, err, _ = clib.call("exact_u_steady_rectangle", 0.0, 0.0, 0.0, 0.0, 30.0, 1.0, 0.075, 0.05, raw=True)
    assert rc != 0 and b"54a/54b" in err.message


@pytest.mark.parametrize("patch", ["rectangle", "ellipse"])
def test_global_solution_raises_no_floating_point_warning(patch, clib):
    """The global kernels on seeded points of the whole domain (zero and tiny spins, chi_gamma = 0
    and 1, both sides of the travelling edge) with every warning an error: no condition of a region
    is evaluated where it is undefined; NumPy and C agree."""
    import warnings

    x, y, sx, sy, phi, cg, a, b = A.physical_sample(patch, 400, 23)
    s = np.random.default_rng(3).uniform(0, 2.2 * a)

    def ic(X, Y):  # vanishes on the leading edge x = a of the rectangle, small elsewhere
        return 1e-3 * (a[0] - X) * (1 + Y), 2e-4 * (a[0] - X)

    if patch == "ellipse":
        def ic(X, Y):  # noqa: F811  zero on the ellipse's front half
            return 0 * X, 0 * Y
    a_ = np.full_like(a, a[0])
    b_ = np.full_like(b, b[0])
    scale = a_ / a
    args = (x * scale, y * b_ / b, s, sx, sy, phi, cg, a_, b_)
    ok = b_ * np.abs(cg * phi) < 0.99
    if patch == "ellipse":
        ok &= np.abs(cg * phi) * (a_ ** 2 - b_ ** 2) <= b_
    args = tuple(v[ok] for v in args)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = getattr(bn, f"exact_u_{patch}")(*args, ic)
    assert np.all(np.isfinite(got.ux)) and np.all(np.isfinite(got.uy))
    assert 0 < np.count_nonzero(got.Sigma <= args[2]) < len(args[2])  # both sides of the edge
    cb = clib.callback(lambda X, Y: tuple(float(v) for v in ic(np.float64(X), np.float64(Y))))
    cux, cuy, cS = clib.call(f"exact_u_{patch}", *args, callbacks=[cb])
    scale_u = np.max(np.hypot(got.ux, got.uy))
    assert np.max(np.hypot(cux - got.ux, cuy - got.uy)) <= 1e-13 * scale_u
    np.testing.assert_allclose(cS, got.Sigma, rtol=1e-13, atol=1e-18)


def test_kernel_form_check_fails_on_a_wrong_form(monkeypatch):
    """The check that the kernels' form (Sigma region by region, u^- computed once from it) is the
    regular form: it passes, and fails when u^- in Sigma is wrong or a region differs."""
    from brushsym.verification.checks import reduce_to_zero

    assert all(reduce_to_zero(e)[0] for e in A._in_sigma_residual("ellipse"))
    right = A.regular_in_sigma
    monkeypatch.setattr(A, "regular_in_sigma", lambda patch, params="paper": (
        right(patch, params)[0], right(patch, params)[1] + sp.Matrix([S.sigma_x, 0])))
    assert not reduce_to_zero(A._in_sigma_residual("ellipse")[0])[0]

    def other_region(patch, params="paper"):
        Sig, uS = right(patch, params)
        (e0, c0), rest = Sig.args[0], Sig.args[1:]
        return sp.Piecewise((e0, S.x >= 0), *rest), uS

    monkeypatch.setattr(A, "regular_in_sigma", other_region)
    assert not all(reduce_to_zero(e)[0] for e in A._in_sigma_residual("ellipse"))
