"""Forces of the exact theory (characteristic-coordinate quadrature) and the classic limit:
checks failing on wrong formulas, generated NumPy and C drivers against each other, against
a high-order rule and against mpmath, limits, bad input."""

import mpmath
import numpy as np
import pytest
import sympy as sp

from brushsym.symbolic import model as M
from brushsym.symbolic import symbols as S
from brushsym.verification.checks import ExactEqual, NumericAgree, NumericZero
from brushsym.verification.claims import REGISTRY
from brushsym.errors import InputError
from brushsym.numeric import brushsym_numeric as bn

REGISTRY.load()
import brushsym.derivations.appA_exact_forces as F  # noqa: E402
import brushsym.derivations.sect3_classic_limit as L  # noqa: E402
from brushsym.derivations.appA_exact_patches import physical_sample  # noqa: E402

PATCHES = ("rectangle", "ellipse")


@pytest.fixture(scope="module")
def clib(tmp_path_factory):
    from brushsym.codegen.cbuild import CLibrary, compile_library
    return CLibrary(compile_library(tmp_path_factory.mktemp("clib_forces")))


def _sample(patch, n, seed, moderate=True):
    """Force-kernel inputs (sigma_x, sigma_y, phi, chi_gamma, k, a, b) from the seeded sampler
    of the steady-state kernels; ``moderate``: b |phi_gamma| <= 0.7 and, for the ellipse,
    |phi_gamma| (a^2 - b^2) <= 0.7 b (where the fixed rule reaches 1e-10)."""
    _, _, sx, sy, ph, cg, a, b = physical_sample(patch, n, seed)
    if moderate:
        g = np.abs(cg * ph)
        f = np.ones_like(g)
        f = np.minimum(f, np.where(b * g > 0.7, 0.7 / np.maximum(b * g, 1e-300), 1.0))
        if patch == "ellipse":
            q = g * (a * a - b * b) / b
            f = np.minimum(f, np.where(q > 0.7, 0.7 / np.maximum(q, 1e-300), 1.0))
        ph = ph * f
    return sx, sy, ph, cg, np.full_like(a, 2e6), a, b


def _high_order(patch, args, order=48, order_tau=None):
    """The density kernel summed on an order x order_tau (default order) Gauss-Legendre rule (NumPy)."""
    xs, ws = np.polynomial.legendre.leggauss(order)
    ys, vs = np.polynomial.legendre.leggauss(order if order_tau is None else order_tau)
    T, U = (v.ravel() for v in np.meshgrid(xs, ys, indexing="ij"))
    W = np.outer(ws, vs).ravel()
    dens = getattr(bn, f"exact_forces_{patch}_density")
    out = np.empty((3, len(args[0])))
    for i in range(len(args[0])):
        r = dens(T, U, *[v[i] for v in args])
        out[:, i] = [c @ W for c in r]
    return out


def _norm_err(got, ref):
    got, ref = np.asarray(got), np.asarray(ref)
    return np.max(np.abs(got - ref), axis=0) / np.max(np.abs(ref), axis=0)


# --------------------------------------------------------------------------
# the checks fail on wrong formulas
# --------------------------------------------------------------------------
def test_jacobian_check_fails_on_a_wrong_formula():
    g = sp.Symbol("g", positive=True)
    f = F.rectangle_families(pg_=g)[0]
    c = f["transversal"]
    v = M.velocity_field(sp.Matrix([S.x, S.y]), g)
    flux = sp.Matrix.hstack(c.diff(F.lam), v.subs({S.x: c[0], S.y: c[1]}, simultaneous=True)).det()
    assert ExactEqual("right", f["J"], flux).run().ok
    assert not ExactEqual("wrong", 1 + g * F.lam, flux).run().ok


def test_exit_check_fails_on_a_wrong_travel_distance():
    name, r, f = F._exit_residual("ellipse")[0]
    dom = F._exit_domain("ellipse", f)
    assert NumericZero("right", r, dom, n=4, dps=30, tol=sp.Float("1e-25")).run().ok
    e0 = f["entries"][0]
    wrong = F.flow_regular(e0, f["T"] * sp.Rational(101, 100), phi_gamma=S.phi_gamma) - sp.Matrix([-e0[0], e0[1]])
    assert not NumericZero("wrong", wrong, dom, n=4, dps=30, tol=sp.Float("1e-25")).run().ok


def test_agreement_check_fails_on_a_wrong_formula():
    """The zero-spin comparison with the classic closed form, and the same with a 1% error."""
    pts = [{**F.CHECK_POINTS["rectangle"][2]}]
    right = F._classic_at("rectangle")
    chk = NumericAgree("right", F.mp_char_forces("rectangle", 4), right, points=pts, dps=30, rel=True,
                       tol=sp.Float("1e-25")).run()
    assert chk.ok, chk.detail
    wrong = lambda p: [v * mpmath.mpf("1.01") for v in right(p)]  # noqa: E731
    assert not NumericAgree("wrong", F.mp_char_forces("rectangle", 4), wrong, points=pts, dps=30,
                            rel=True, tol=sp.Float("1e-25")).run().ok


def test_agreement_check_fails_on_a_wrong_jacobian(monkeypatch):
    """The Jacobian of the front family 1% too large: the zero-spin comparison fails."""
    orig = F.rectangle_families

    def wrong(**kw):
        fams = orig(**kw)
        fams[0]["J"] = fams[0]["J"] * sp.Rational(101, 100)
        return fams

    pts = [{**F.CHECK_POINTS["rectangle"][2]}]
    monkeypatch.setattr(F, "rectangle_families", wrong)
    F._mp_density.cache_clear()
    try:
        chk = NumericAgree("wrong J", F.mp_char_forces("rectangle", 4), F._classic_at("rectangle"),
                           points=pts, dps=30, rel=True, tol=sp.Float("1e-25")).run()
    finally:
        F._mp_density.cache_clear()
    assert not chk.ok


# --------------------------------------------------------------------------
# generated drivers
# --------------------------------------------------------------------------
def _near_limit(patch, n, seed):
    """Force-kernel inputs with b |phi_gamma| in [0.9, 0.999] (camber ratio lowered, or the spin
    raised, to get there), for the ellipse a reduced to the condition of Sect. 3.3 when needed."""
    sx, sy, ph, cg, k, a, b = _sample(patch, n, seed, moderate=False)
    rng = np.random.default_rng(seed + 1)
    g = rng.uniform(0.9, 0.999, n) / b
    s = np.where(rng.uniform(size=n) < 0.5, -1.0, 1.0)
    # chi_gamma = 1, or in [g/20, 1] so that |phi| <= 20 1/m when |phi_gamma| < 20 1/m
    cg = np.where(rng.uniform(size=n) < 0.5, 1.0, rng.uniform(np.minimum(g / 20, 1.0), 1.0))
    ph = s * g / cg
    if patch == "ellipse":
        bad = g * (a * a - b * b) > b
        a = np.where(bad, np.sqrt(b * (b + 1 / g)) * 0.999, a)
    return sx, sy, ph, cg, k, a, b


@pytest.mark.parametrize("patch", PATCHES)
def test_fixed_rule_against_a_high_order_rule(patch):
    """The whole domain, and b |phi_gamma| in [0.9, 0.999]."""
    for args in (_sample(patch, 30, 11, moderate=False), _near_limit(patch, 30, 12)):
        got = getattr(bn, f"exact_forces_{patch}")(*args)
        ref = _high_order(patch, args)
        err = _norm_err(np.array(got), ref)
        assert np.all(np.isfinite(got))
        # measured: below 1e-13
        assert err.max() < 1e-12, err.max()


@pytest.mark.parametrize("patch", PATCHES)
def test_driver_sums_the_density_on_its_rule(patch):
    """The driver is the density summed on the GAUSS_ORDER x GAUSS_ORDER_TAU rule (nodes and weights
    from numpy.polynomial.legendre)."""
    args = _sample(patch, 6, 21, moderate=False)
    got = np.array(getattr(bn, f"exact_forces_{patch}")(*args))
    m, n = F.GAUSS_ORDER, F.GAUSS_ORDER_TAU
    assert m != n
    assert np.max(_norm_err(got, _high_order(patch, args, m, n))) < 1e-14


@pytest.mark.parametrize("patch", PATCHES)
def test_numpy_and_c_agree(patch, clib):
    args = _sample(patch, 60, 5, moderate=False)
    a = np.array(getattr(bn, f"exact_forces_{patch}")(*args))
    c = np.array(clib.call(f"exact_forces_{patch}", *args))
    assert np.max(_norm_err(c, a)) < 1e-13


@pytest.mark.parametrize("patch", PATCHES)
def test_zero_and_tiny_spins(patch, clib):
    """phi = 0 gives the classic forces; phi = 1e-9 differs from it by O(1e-9); chi_gamma = 0 and 1
    and either sign of phi are finite and continuous."""
    sx, sy, k, a, b = 0.08, -0.05, 2e6, 0.09, 0.05
    f = getattr(bn, f"exact_forces_{patch}")
    cl = np.array(getattr(bn, f"classic_forces_{patch}")(sx, sy, 0.0, k, a, b))
    for cg in (0.0, 0.4, 1.0):
        z = np.array(f(sx, sy, 0.0, cg, k, a, b))
        assert np.max(np.abs(z - cl)) <= 1e-13 * np.max(np.abs(cl))
        for ph in (1e-9, -1e-9, 1e-300):
            t = np.array(f(sx, sy, ph, cg, k, a, b))
            assert np.max(np.abs(t - cl)) <= 1e-8 * np.max(np.abs(cl))
    zc = np.array(clib.call(f"exact_forces_{patch}", sx, sy, 0.0, 1.0, k, a, b))
    assert np.max(np.abs(zc.ravel() - cl)) <= 1e-13 * np.max(np.abs(cl))


def test_spin_stiffness_matches_the_classic_one():
    """d/dphi at phi = 0, sigma = 0 (central differences): the classic C_Fphi, C_Mphi."""
    k, a, b = 1e6, 0.1, 0.05
    h = 1e-3
    for patch in PATCHES:
        f = getattr(bn, f"exact_forces_{patch}")
        cl = getattr(bn, f"classic_forces_{patch}")
        for cg in (0.0, 0.5, 1.0):
            d = (np.array(f(0, 0, h, cg, k, a, b)) - np.array(f(0, 0, -h, cg, k, a, b))) / (2 * h)
            dc = (np.array(cl(0, 0, h, k, a, b)) - np.array(cl(0, 0, -h, k, a, b))) / (2 * h)
            assert np.max(np.abs(d - dc)) < 1e-4 * np.max(np.abs(dc))


# --------------------------------------------------------------------------
# bad input
# --------------------------------------------------------------------------
@pytest.mark.parametrize("patch", PATCHES)
def test_bad_input(patch, clib):
    f = getattr(bn, f"exact_forces_{patch}")
    with pytest.raises(InputError, match="54a/54b"):
        f([0.1, 0.1], 0.0, [1.0, 30.0], 1.0, 1e6, 0.1, 0.05)
    with pytest.raises(InputError, match=r"k > 0"):
        f(0.1, 0.0, 1.0, 1.0, -1.0, 0.1, 0.05)
    with pytest.raises(InputError, match="finite"):
        f(np.nan, 0.0, 1.0, 1.0, 1e6, 0.1, 0.05)
    try:
        f([0.1, 0.1, 0.1], 0.0, [1.0, 1.0, 30.0], 1.0, 1e6, 0.1, 0.05)
    except InputError as e:
        assert "index 2" in str(e)
    from brushsym.codegen.cbuild import CError
    with pytest.raises(CError) as ei:
        clib.call(f"exact_forces_{patch}", [0.1, 0.1, 0.1], 0.0, [1.0, 1.0, 30.0], 1.0, 1e6, 0.1, 0.05)
    assert ei.value.code == 2 and ei.value.index == 2 and "54a/54b" in ei.value.message
    if patch == "ellipse":
        with pytest.raises(InputError, match="Sect. 3.3"):
            f(0.1, 0.0, 10.0, 1.0, 1e6, 0.3, 0.05)


# --------------------------------------------------------------------------
# slow: the claims, and mpmath
# --------------------------------------------------------------------------
@pytest.mark.slow
@pytest.mark.parametrize("patch", PATCHES)
def test_generated_forces_against_mpmath(patch):
    args = _sample(patch, 2, 3)
    got = np.array(getattr(bn, f"exact_forces_{patch}")(*args))
    with mpmath.workdps(30):
        for i in range(2):
            p = {z: mpmath.mpf(float(v[i])) for z, v in zip(F.PARAMS, args)}
            ref = np.array([float(v) for v in F.mp_char_forces(patch, 36)(p)])
            assert np.max(np.abs(got[:, i] - ref)) / np.max(np.abs(ref)) < 1e-10


#: stated accuracy of the generated evaluators near the limit b |phi_gamma| -> 1: at each point the
#: largest difference of (Fx, Fy, Mz) relative to the largest of |Fx|, |Fy|, |Mz| (_norm_err)
ACCURACY = 1e-12


@pytest.fixture(scope="module")
def limit_reference():
    """(points, mpmath reference) at b |phi_gamma| = 0.99 and 0.999, both spin signs, per patch: the
    characteristic integral with linear lambda on a subdivision graded towards the cambering
    centre (30 digits), which does not use the map of the generated integrand; read from the
    golden data, which test_golden_original_forces_are_reproduced recomputes."""
    out = {}
    with mpmath.workdps(30):
        for patch in PATCHES:
            pts = F.LIMIT_POINTS[patch]
            ref = F.golden_original_forces(patch)
            out[patch] = (pts, np.array([[float(v) for v in ref({z: mpmath.mpf(p[z]) for z in F.PARAMS})]
                                         for p in pts]).T)
    return out


# --------------------------------------------------------------------------
# the nested evaluation of the mpmath integrands (what does not depend on tau, once per node)
# --------------------------------------------------------------------------
def test_nested_integrand_gives_the_numbers_of_the_plain_one():
    """The integrand split for the nested quadrature (F._nested_lambdify) returns the numbers of
    lambdify(..., cse=True) of the whole expression, bit for bit, at seeded points of every
    family of the original integral (both patches) and of a synthetic expression whose inner
    variable is used before and after common subexpressions of the outer one."""
    import random

    from brushsym.symbolic import special as SF

    mods = [SF.MPMATH_NAMESPACE, "mpmath"]
    rnd = random.Random(20220165)
    u, v, w = sp.symbols("u v w", real=True)
    syn = [sp.sin(u * w) ** 2 * sp.exp(v * sp.sin(u * w)) + sp.cos(u + w) / (1 + v ** 2),
           sp.sqrt(1 + sp.sin(u * w) ** 2) * v + sp.log(2 + sp.cos(u + w))]
    cases = [((u, w), v, syn, [lambda: [mpmath.mpf(rnd.uniform(-1, 1)) for _ in range(2)]])]
    for patch in PATCHES:
        pts = F.original_points(patch)
        for (_, D) in F.family_integrands(patch):
            cases.append(((F.lam,) + F.PARAMS, F.tau, list(D),
                          [lambda p=p: [mpmath.mpf(rnd.uniform(0.1, 1.4))] + [mpmath.mpf(p[z]) for z in F.PARAMS]
                           for p in pts[:3]]))
    with mpmath.workdps(30):
        for outer, inner, exprs, draws in cases:
            first, second = F._nested_lambdify(outer, inner, exprs, mods)
            plain = sp.lambdify(outer[:1] + (inner,) + outer[1:], exprs, modules=mods, cse=True)
            n = 0
            for draw in draws:
                o = draw()
                common = first(*o)
                for _ in range(3):
                    z = mpmath.mpf(rnd.uniform(-1, 1))
                    try:
                        want = plain(o[0], z, *o[1:])
                    except ValueError:  # a parameter outside the family's range: not a point of it
                        continue
                    got = second(z, *o, *common)
                    assert len(got) == len(want) and all(g == x for g, x in zip(got, want)), (exprs, o, z)
                    n += 1
            assert n > 0


def test_nested_integrand_sees_a_wrong_common_part():
    """The comparison above is not vacuous: common subexpressions of another outer node (a stale
    part reused across the outer loop) give other numbers."""
    from brushsym.symbolic import special as SF

    u, v = sp.symbols("u v", real=True)
    exprs = [sp.sin(u) ** 2 * sp.exp(v * sp.sin(u)) + sp.cos(u) * v]
    first, second = F._nested_lambdify((u,), v, exprs, [SF.MPMATH_NAMESPACE, "mpmath"])
    plain = sp.lambdify((u, v), exprs, modules="mpmath", cse=True)
    with mpmath.workdps(30):
        a, b, z = mpmath.mpf("0.3"), mpmath.mpf("0.7"), mpmath.mpf("0.5")
        assert second(z, a, *first(a)) == plain(a, z)
        assert second(z, a, *first(b)) != plain(a, z)


# --------------------------------------------------------------------------
# golden data: the original integral at the points of the near-limit comparison
# --------------------------------------------------------------------------
@pytest.mark.slow
def test_golden_original_forces_are_reproduced():
    """The committed golden data is what mp_original_forces computes now (every point, both
    patches, 30 digits): the reference of the claims' near-limit check is not stale."""
    from brushsym.verification import golden

    ok, detail = golden.check(F.GOLDEN)
    assert ok, detail


def test_golden_data_holds_the_claims_points_and_method():
    from brushsym.verification import golden

    data = golden.load(F.GOLDEN)
    assert data["method"] == F._golden_method()
    for patch in PATCHES:
        rows = data["patches"][patch]
        assert [r["point"] for r in rows] == [F._point_strings(p) for p in F.original_points(patch)]
        assert all(len(r["forces"]) == 3 and all(isinstance(v, str) for v in r["forces"]) for r in rows)


def _perturbed(data, patch, i, j, factor):
    import copy

    d = copy.deepcopy(data)
    with mpmath.workdps(40):
        f = mpmath.mpf(factor)
        d["patches"][patch][i]["forces"][j] = mpmath.nstr(mpmath.mpf(d["patches"][patch][i]["forces"][j]) * f, 40)
    return d


def test_golden_reproduction_fails_on_changed_data():
    """The comparison of committed and fresh data sees a relative change of 1e-20, a moved
    point and another method."""
    from brushsym.verification import golden

    data = golden.load(F.GOLDEN)
    gs = golden.SETS[F.GOLDEN]
    assert gs.compare(data, data)[0]
    assert not gs.compare(_perturbed(data, "ellipse", 1, 1, "1.00000000000000000001"), data)[0]
    moved = _perturbed(data, "rectangle", 0, 0, 1)
    moved["patches"]["rectangle"][0]["point"][2] = "19.7"
    assert not gs.compare(moved, data)[0]
    other = {**data, "method": {**data["method"], "levels": 12}}
    assert not gs.compare(other, data)[0]


def test_golden_reference_check_fails_on_a_wrong_value(monkeypatch):
    """The claims' near-limit check reads its reference from the golden data: against the
    committed values it passes, with one value changed by a relative 1e-12 it fails, at a
    point without golden data or with data of another method it errors."""
    from brushsym.verification import golden

    data = golden.load(F.GOLDEN)
    patch = "rectangle"
    pts = F.original_points(patch)
    with mpmath.workdps(30):
        committed = {tuple(F._point_strings(p)): [mpmath.mpf(v) for v in r["forces"]]
                     for p, r in zip(pts, data["patches"][patch])}
    lhs = lambda p: committed[tuple(F._point_strings(p))]  # noqa: E731

    def run(d, points=pts):
        monkeypatch.setattr(golden, "load", lambda name: d)
        return NumericAgree("near limit", lhs, F.golden_original_forces(patch), points=points, dps=30,
                            rel=True, tol=sp.Float("1e-16")).run()

    assert run(data).ok
    bad = run(_perturbed(data, patch, 2, 1, "1.000000000001"))
    assert not bad.ok and bad.status == "FAILED"
    stray = [{**pts[0], S.sigma_x: 0.11}]
    committed[tuple(F._point_strings(stray[0]))] = committed[tuple(F._point_strings(pts[0]))]
    assert run(data, stray).status == "ERROR"
    assert run({**data, "method": {**data["method"], "order": 12}}).status == "ERROR"


def _point_args(pts):
    return tuple(np.array([float(p[z]) for p in pts]) for z in F.PARAMS)


def _accurate(got, ref):
    return bool(np.all(_norm_err(got, ref) <= ACCURACY))


@pytest.mark.slow
@pytest.mark.parametrize("patch", PATCHES)
def test_generated_forces_near_the_limit_against_mpmath(patch, limit_reference, clib):
    """b |phi_gamma| = 0.99 and 0.999, both signs of the spin: NumPy and C within ACCURACY of the
    mpmath reference; the same density summed on a 16 x 16 rule (a wrong rule) is not."""
    pts, ref = limit_reference[patch]
    bg = [float(p[S.b] * abs(p[S.chi_gamma] * p[S.phi])) for p in pts]
    assert {round(v, 3) for v in bg} == {0.99, 0.999}
    assert {np.sign(float(p[S.phi])) for p in pts} == {-1.0, 1.0}
    args = _point_args(pts)
    got = np.array(getattr(bn, f"exact_forces_{patch}")(*args))
    assert _accurate(got, ref), _norm_err(got, ref)
    gc = np.array(clib.call(f"exact_forces_{patch}", *args))
    assert _accurate(gc, ref), _norm_err(gc, ref)
    low = _high_order(patch, args, order=16)
    assert not _accurate(low, ref), _norm_err(low, ref)


@pytest.mark.slow
def test_rule_without_the_clustering_map_is_not_accurate_near_the_limit(limit_reference, monkeypatch):
    """The original fixed rule (linear lambda on every family, 24 x 24) misses ACCURACY at the
    near-limit points: the accuracy test detects a wrong rule."""
    orig = F.rectangle_families

    def linear(**kw):
        return [{k_: v for k_, v in f.items() if k_ not in ("start", "inv_delta", "split")} for f in orig(**kw)]

    pts, ref = limit_reference["rectangle"]
    monkeypatch.setattr(F, "rectangle_families", linear)
    F._mp_density.cache_clear()
    try:
        with mpmath.workdps(20):
            f = F.mp_char_forces("rectangle", 24)
            got = np.array([[float(v) for v in f({z: mpmath.mpf(p[z]) for z in F.PARAMS})] for p in pts]).T
    finally:
        F._mp_density.cache_clear()
    assert not _accurate(got, ref), _norm_err(got, ref)


@pytest.mark.slow
@pytest.mark.parametrize("cid", ["exact.characteristic_jacobian", "exact.rectangle.forces", "exact.ellipse.forces",
                                 "exact.rectangle.classic_limit", "exact.ellipse.classic_limit"])
def test_claims_pass(cid):
    from brushsym.verification.verify import run_claims

    (r,) = run_claims([cid], cache=True)  # shared with the docs build of the same run
    assert r.ok and r.checks, [(c.name, c.detail) for c in r.checks if not c.ok]


@pytest.mark.slow
def test_classic_limit_fails_on_a_wrong_correction():
    co = L.expansion("rectangle", 1)
    cl = L.classic("rectangle", 1)
    S0, S1, D1 = L.first_correction("rectangle", 1)
    assert ExactEqual("right", co[1], cl[1] + D1).run().ok
    assert not ExactEqual("wrong: no turn-spin term", co[1], cl[1] + S1 * S.sigma).run().ok


@pytest.mark.slow
def test_ellipse_sigma_series_checks_fail_on_a_wrong_series(monkeypatch):
    """The series of Sigma on the ellipse: the boundary equation's residuals vanish, and the
    comparison with the closed form (69) sees order 3; a series wrong at order epsilon^2
    leaves a nonzero residual and shows order 2."""
    from brushsym.verification.checks import reduce_to_zero

    ser, res = L.sigma_series_implicit(1)
    assert all(reduce_to_zero(r)[0] for r in res)
    pt = {L.cc: 4.0, L.cp: 3.0, **{k: float(v) for k, v in L._interior("ellipse").items()}}
    (right,) = L._sigma_ratio_check(1)(pt)
    assert abs(right - 3) < 0.01
    wrong = ser + L.eps ** 2 * L.x / 10
    monkeypatch.setattr(L, "sigma_series_implicit", lambda sgn: (wrong, res))
    (order,) = L._sigma_ratio_check(1)(pt)
    assert abs(order - 2) < 0.05


def test_taylor_composition_equals_the_series():
    """compose2 (the classic limit's order-2 Taylor composition) gives the coefficients of the
    series of the substituted expression, for a generic polynomial G(epsilon, d) and a series of
    Sigma with symbolic coefficients; without the term G_0'' s_1^2/2 it would not."""
    e, d = L.eps, sp.Symbol("d")
    g = sp.symbols("g0:9")
    s0, s1, s2, s3 = sp.symbols("s0:4")
    G = sp.Matrix([sum(g[3 * i + j] * e ** i * d ** (j + 1) for i in range(3) for j in range(3)) + sp.sin(s0),
                   e ** 2 * d ** 4 + e * d ** 3])
    ser = s0 + e * s1 + e ** 2 * s2 + e ** 3 * s3
    got = L.compose2(G, d, ser)
    full = G.subs(d, ser).applyfunc(sp.expand)
    for i in range(3):
        assert (got[i] - full.applyfunc(lambda z: z.coeff(e, i))).applyfunc(sp.expand) == sp.zeros(2, 1)
    G0 = G.applyfunc(lambda z: sp.expand(z).coeff(e, 0))
    wrong = got[2] - G0.applyfunc(lambda z: sp.diff(z, d, 2).subs(d, s0)) * s1 ** 2 / 2
    assert (wrong - full.applyfunc(lambda z: z.coeff(e, 2))).applyfunc(sp.expand) != sp.zeros(2, 1)


@pytest.mark.slow
def test_classic_limit_composition_equals_the_series_on_the_rectangle():
    """On the rectangle the composed coefficients of u^- are those of the series of G(Sigma)
    (exactly, after cancelling)."""
    G, d_ = L.deflection_integral()
    Sig, _ = L.sigma_series("rectangle", 1)
    Gs = G.subs(L.cc, L.cpos)
    co = L.compose2(Gs, d_, Sig)
    u = Gs.subs(d_, Sig).applyfunc(L._trunc)
    for i in range(3):
        assert (co[i] - u.applyfunc(lambda z: z.coeff(L.eps, i))).applyfunc(sp.cancel) == sp.zeros(2, 1)


def test_exit_domain_samples_the_points_of_evalf():
    """The exit checks' domain decides a sample with the family's range lambdified at 30 digits:
    the same seeded points as with SymPy's evalf of the range."""
    from brushsym.verification.checks import Domain

    for patch, i in (("rectangle", 1), ("ellipse", 0)):
        name, r, f = F._exit_residual(patch)[i]
        new = F._exit_domain(patch, f)
        lo, hi = sp.sympify(f["lo"]), sp.sympify(f["hi"])

        def ok(p, patch=patch, lo=lo, hi=hi):
            if p[S.b] * abs(p[S.phi_gamma]) >= 0.9 or (
                    patch == "ellipse" and abs(p[S.phi_gamma]) * (p[S.a] ** 2 - p[S.b] ** 2) > 0.9 * p[S.b]):
                return False
            sub = {S.phi_gamma: p[S.phi_gamma], S.a: p[S.a], S.b: p[S.b]}
            return float(sp.N(lo.subs(sub))) < p[F.lam] < float(sp.N(hi.subs(sub)))

        assert new.sample(12, 20220101) == Domain(new.ranges, ok).sample(12, 20220101)


def test_golden_command_refuses_unknown_sets_and_options(capsys):
    from brushsym.verification import golden

    assert golden.main(["no_such_set"]) == 2
    assert "exact_forces_original" in capsys.readouterr().err
    assert golden.main(["--regenerate-all"]) == 2
