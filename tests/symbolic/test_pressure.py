"""The Assumption 4.2 validator (brushsym.symbolic.pressure): safe, exact input handling and a check
that refuses what it cannot judge."""

import fractions

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from brushsym.symbolic import symbols as S
from brushsym.errors import InputError
from brushsym.symbolic.pressure import N_MAX_CALLABLE, N_MAX_EXPR, N_MIN, Pressure

X = S.xi


# ---------------------------------------------------------------------------
# no string is evaluated
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("where", ["length", "q", "parabola_a", "parabola_q"])
def test_a_malicious_string_does_not_run(tmp_path, where):
    marker = tmp_path / "ran"
    evil = f"__import__('os').system('touch {marker}')"
    calls = {
        "length": lambda: Pressure(X * (1 - X), evil),
        "q": lambda: Pressure(evil, 1),
        "parabola_a": lambda: Pressure.parabola(evil, 1),
        "parabola_q": lambda: Pressure.parabola(0.075, evil),
    }
    with pytest.raises(InputError, match="string"):
        calls[where]()
    assert not marker.exists()


@pytest.mark.parametrize("bad", ["0.075", b"1", None, True, 1 + 2j, np.array([1.0, 2.0]), [1.0], object(),
                                 float("nan"), float("inf"), -float("inf"), np.float64("nan"), sp.nan, sp.oo,
                                 sp.zoo, sp.I, X])
def test_bad_lengths_are_input_errors(bad):
    with pytest.raises(InputError, match="xi_T") as exc:
        Pressure(X * (1 - X), bad)
    assert exc.value.assumption == "4.2"
    with pytest.raises(InputError):
        Pressure.parabola(bad, 1.0)


@pytest.mark.parametrize("bad", [0, -1, -0.5, 0.0, -1e-300, sp.Rational(-1, 3), fractions.Fraction(0)])
def test_zero_and_negative_lengths(bad):
    with pytest.raises(InputError, match=r"xi_T > 0.*Eq\. \(37\)"):
        Pressure(X * (1 - X), bad)
    with pytest.raises(InputError, match=r"a > 0"):
        Pressure.parabola(bad, 1.0)


@pytest.mark.parametrize("good", [1, np.int64(2), np.float32(0.5), np.float64(0.25), fractions.Fraction(3, 7),
                                  sp.Rational(1, 3), sp.sqrt(2), sp.Float(0.3), np.array(0.75)])
def test_number_types_are_accepted(good):
    p = Pressure.parabola(good, 1)
    assert p.length == 2 * p.length / 2 and p.length.is_positive
    p.check()


# ---------------------------------------------------------------------------
# floats converted exactly
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("L", [0.1414213562373095, 0.1, 0.3, 1e-300, 1e300, 5e-324, 2.0 ** -1074 * 3])
def test_floats_are_converted_exactly(L):
    p = Pressure(X * (L - X), L)
    assert p.length == sp.Rational(*L.as_integer_ratio()) and p.length > 0
    rep = p.check()
    assert rep.exact  # the same float on both sides: the end value is an exact zero
    q = Pressure.parabola(L, 5.085e5)
    assert q.length == 2 * sp.Rational(*L.as_integer_ratio())
    assert q.check().exact


def test_float_coefficients_are_not_guessed_as_surds():
    """nsimplify would turn 0.1414213562373095 into sqrt(2)/10 and 1e-300 into 0."""
    p = Pressure(X * (0.1414213562373095 - X), 0.1414213562373095)
    assert not p.expr.has(sp.sqrt(2)) and p.check().exact
    tiny = Pressure(1e-300 * X * (1 - X), 1)
    assert tiny.expr != 0 and tiny.check().exact
    zero = Pressure(0.0 * X, 1)
    with pytest.raises(InputError, match="linear in xi"):
        zero.check()


def test_a_float_end_value_that_is_not_zero_is_reported():
    # 0.1 + 0.2 != 0.3 in binary: an exact check sees the difference and says so
    with pytest.raises(InputError, match="q_z = 0 on the boundary"):
        Pressure(X * ((0.1 + 0.2) - X), 0.3).check()


# ---------------------------------------------------------------------------
# check(): its own options
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("kw, match", [
    (dict(n=N_MIN - 1), f"n >= {N_MIN}"),
    (dict(n=3), "could let a pressure that is not concave pass"),
    (dict(n=0), f"n >= {N_MIN}"),
    (dict(n=-5), f"n >= {N_MIN}"),
    (dict(n=2001.0), "n an integer"),
    (dict(n="2001"), "n an integer"),
    (dict(n=None), "n an integer"),
    (dict(n=True), "n an integer"),
    (dict(n=N_MAX_CALLABLE + 1), "exhaust memory or time"),
    (dict(n=10 ** 30), "exhaust memory or time"),
    (dict(dps=10), "dps"),
    (dict(dps=10 ** 6), "dps"),
    (dict(dps=30.5), "dps"),
    (dict(tol=float("nan")), "tol"),
    (dict(tol=float("inf")), "tol"),
    (dict(tol=-1e-12), "tol"),
    (dict(tol=0.5), "tol"),
    (dict(tol="1e-12"), "tol"),
    (dict(strict="yes"), "strict True or False"),
    (dict(closed_c1=None), "closed_c1 True or False"),
    (dict(equation=47), "equation a string"),
])
@pytest.mark.parametrize("kind", ["poly", "expr", "callable"])
def test_check_options_are_validated_before_work(kw, match, kind):
    q = {"poly": X * (1 - X), "expr": sp.sin(sp.pi * X), "callable": lambda x: np.sin(np.pi * x)}[kind]
    with pytest.raises(InputError, match=match):
        Pressure(q, 1).check(**kw)


def test_expression_cap_is_lower_than_the_callable_cap():
    with pytest.raises(InputError, match=f"n <= {N_MAX_EXPR}"):
        Pressure(sp.sin(sp.pi * X), 1).check(n=N_MAX_EXPR + 1)


def test_a_coarse_grid_cannot_make_a_bimodal_pressure_pass():
    """On 5 points (0, 1/4, 1/2, 3/4, 1) this pressure with four bumps equals sin(pi xi), whose
    second differences are negative: the minimum grid must refuse to look that coarsely."""
    bimodal = lambda x: np.sin(np.pi * x) + 0.5 * np.sin(4 * np.pi * x) ** 2  # noqa: E731
    xs = np.linspace(0, 1, 5)
    assert np.all(np.diff(bimodal(xs), 2) < 0)  # the coarse grid would be fooled
    with pytest.raises(InputError, match="n >= "):
        Pressure(bimodal, 1).check(n=5)
    with pytest.raises(InputError, match="strictly concave.*second difference"):
        Pressure(bimodal, 1).check(n=N_MIN)


# ---------------------------------------------------------------------------
# check(): the interval test of non-polynomial expressions
# ---------------------------------------------------------------------------
def test_interval_arithmetic_proves_concavity_of_a_non_polynomial():
    rep = Pressure(X * (2 - X) * sp.exp(X / 10), 2).check(n=N_MIN)
    assert rep.rigorous and not rep.exact and "interval arithmetic" in str(rep)


def test_interval_arithmetic_finds_a_violation_between_grid_points():
    """q'' > 0 on a narrow band that falls strictly between the points of the grid: the
    pointwise samples miss it, the interval enclosure of the piece does not."""
    n = N_MIN
    # grid points of the sampled check are i / (n + 1); centre a bump between two of them
    c = sp.Rational(2 * 50 + 1, 2 * (n + 1))
    w = sp.Rational(1, 40 * (n + 1))
    bump = sp.Rational(1, 10 ** 6) * sp.exp(-((X - c) / w) ** 2)
    q = X * (1 - X) + bump - bump.subs(X, 0) * (1 - X) - bump.subs(X, 1) * X
    grid = [sp.Rational(i, n + 1) for i in range(1, n + 1)]
    d2 = sp.lambdify(X, sp.diff(q, X, 2), "mpmath")
    assert all(d2(t) < 0 for t in grid)  # the samples alone would pass it
    with pytest.raises(InputError, match="interval arithmetic") as exc:
        Pressure(q, 1).check(n=n)
    assert "strictly concave" in str(exc.value) and "> 0 for every xi in [0.49" in str(exc.value)


def test_not_coverable_expressions_are_reported_as_sampled():
    q = sp.Piecewise((X * (1 - X), X < sp.Rational(1, 2)), (X * (1 - X) * (1 + (X - sp.Rational(1, 2)) ** 3), True))
    rep = Pressure(q, 1).check(n=N_MIN)
    assert not rep.rigorous and "evidence, not a proof" in str(rep) and "no interval test" in str(rep)


def test_a_wrong_interval_result_would_be_caught():
    """The report cannot claim a proof for a pressure that is not concave: make the
    concavity fail on a whole piece and see a refusal, not an "interval" row."""
    q = X * (1 - X) * (1 + 3 * X ** 2) * sp.exp(X)  # q'' > 0 near xi = 1
    with pytest.raises(InputError, match="strictly concave"):
        Pressure(q, 1).check(n=N_MIN)


# ---------------------------------------------------------------------------
# callables: hostile return values
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("f, match", [
    (lambda x: "abc", "not real numbers|finite"),
    (lambda x: None, "not real numbers|finite"),
    (lambda x: x * (1 - x) * 1j + x * (1 - x), "complex"),
    (lambda x: np.ones(3), "shape"),
    (lambda x: 1 / 0, "ZeroDivisionError"),
    (lambda x: np.where(x > 0.5, np.inf, x * (1 - x)), "finite"),
    (lambda x: 1e308 * np.sin(np.pi * x) * 10, "finite"),
])
def test_callables_returning_garbage_are_input_errors(f, match):
    with pytest.raises(InputError, match=match):
        Pressure(f, 1).check(n=N_MIN)


def test_callable_on_tiny_and_huge_patches():
    # scaled pressures: no 1/h^2 to overflow or underflow
    Pressure(lambda x: np.sin(np.pi * x / 1e-150), 1e-150).check(n=N_MIN)
    Pressure(lambda x: np.sin(np.pi * x / 1e150), 1e150).check(n=N_MIN)
    with pytest.raises(InputError, match=r"xi_T / \(n - 1\)"):
        Pressure(lambda x: x, 1e-306).check(n=10 ** 4)


def test_q_types():
    with pytest.raises(InputError, match="SymPy expression or a callable"):
        Pressure(None, 1)
    with pytest.raises(InputError, match="SymPy expression or a callable"):
        Pressure([1, 2], 1)
    with pytest.raises(InputError, match="SymPy expression or a callable"):
        Pressure(sp.Eq(X, 1), 1)
    with pytest.raises(InputError, match=r"q_z\(0\) = 3 != 0"):
        Pressure(3, 1).check()
    with pytest.raises(InputError, match="finite coefficients"):
        Pressure(sp.Float("nan") * X, 1)


# ---------------------------------------------------------------------------
# property: any input, an answer or an InputError
# ---------------------------------------------------------------------------
_numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.integers(-10 ** 30, 10 ** 30),
    st.fractions(), st.text(max_size=8), st.none(), st.booleans(), st.complex_numbers(max_magnitude=1e3),
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(L=_numbers, c=st.lists(st.integers(-5, 5), min_size=3, max_size=3),
       kind=st.sampled_from(["poly", "callable", "parabola"]),
       n=st.one_of(st.integers(-10, 3000), st.just(N_MAX_CALLABLE + 1)),
       strict=st.booleans())
def test_pressure_property_answer_or_input_error(L, c, kind, n, strict):
    """Arbitrary lengths (hostile ones included), random cubic pressures and grids: either a
    report consistent with the exact sign of q'' or an InputError; nothing else."""
    coeffs = [sp.Integer(v) for v in c]
    try:
        if kind == "parabola":
            p = Pressure.parabola(L, c[0])
        else:
            Lx = sp.Rational(*L.as_integer_ratio()) if isinstance(L, float) and np.isfinite(L) else L
            if kind == "poly":
                q = X * (Lx - X) * (coeffs[0] + coeffs[1] * X + coeffs[2] * X ** 2) \
                    if isinstance(Lx, (sp.Rational, int)) and not isinstance(Lx, bool) else X
            else:
                q = lambda x: x * (float(Lx) - x)  # noqa: E731
            p = Pressure(q, L)
        rep = p.check(strict=strict, n=n)
    except InputError as exc:
        assert "violated" in str(exc)
        return
    # accepted: then it must be true (exactly decided for polynomials)
    assert p.length > 0 and N_MIN <= n <= N_MAX_CALLABLE
    if p.expr is not None and rep.exact:
        d2 = sp.Poly(sp.diff(p.expr, X, 2), X)
        for t in np.linspace(0, 1, 7):
            assert d2.eval(sp.Rational(t) * p.length) <= 0
