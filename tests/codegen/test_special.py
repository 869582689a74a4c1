"""The special functions of :mod:`brushsym.symbolic.special` and their generated code.

* exact: each rewrite is the definition; the series coefficients and the
  identities the double-precision algorithms rest on are those of SymPy's
  series and reduce to zero (a wrong identity does not);
* the mpmath implementations agree with the closed forms evaluated at far
  higher precision (an independent path), and are what ``evalf``,
  ``lambdify(..., modules="mpmath")`` and :mod:`brushsym.verification.checks` use;
* accuracy: one kernel applying the four functions, generated (through the
  normal generator) to NumPy and to C, compiled with the strict flags without
  and with ``fma``, on 10**5 seeded points per function (0, 1e-300, 1e-30,
  1e-8, 1e-4 scales, moderate and large arguments up to 1e3, the removable
  singularities, points within 1e-12 .. 1e-3 of the ellipse), against references
  certified by interval arithmetic (python-flint's arb balls, relative radius below
  1e-50; they agree with the mpmath implementations at 50 digits on a seeded sample
  and on the hard cases, and a perturbed or too wide reference is caught): worst relative error <= 1e-15 (normwise for Ediv, which near
  its isolated zeros is held to the absolute bound 1e-15 (|E(p)| + |E(q)|)/|p - q|);
  the naive formulas fail that tolerance on the same points;
* ``atan2``, ``sin``, ``cos``, ``sign``, ``Abs``, ``Min`` and ``Max`` print
  correctly in both backends (and Min/Max propagate NaN in both);
* complex values are refused where the generated code cannot hold them; the
  helpers are written only when a kernel uses them, warning-free in C.
"""

from __future__ import annotations

import math
import shutil
import subprocess
import warnings
from fractions import Fraction

import flint
import mpmath
import numpy as np
import pytest
import sympy as sp

from support import import_generated

from brushsym.symbolic import arb as arb_ref
from brushsym.symbolic import special
from brushsym.verification.checks import Domain, NumericZero, _evaluator, reduce_to_zero
from brushsym.codegen import c_printer, generate, helpers, quadrature
from brushsym.codegen.cbuild import STRICT_FLAGS, CLibrary, compile_library
from brushsym.codegen.ir import GeneratorError, lower
from brushsym.codegen.reference import reference_values
from brushsym.codegen.spec import Arg, Condition, KernelSpec, Output
from brushsym.errors import InputError
from brushsym.symbolic.special import Atan2c, Ediv, EllipseDepth, Sinc, expand_special

TOL = 1e-15
N = 100_000  # points per function
SEED = 20220611
DPS = 50

z, p, q, n, d, x, y = sp.symbols("z p q n d x y", real=True)
p2 = sp.Symbol("p2", real=True)
a, b = sp.symbols("a b", positive=True)


# ---------------------------------------------------------------------------
# exact
# ---------------------------------------------------------------------------
def test_rewrites_are_the_definitions():
    assert Sinc(z).rewrite(sp.sin) == sp.sin(z) / z
    assert Sinc(z).rewrite("elementary") == sp.sin(z) / z
    assert Sinc(0) == 1 and Sinc(-z) == Sinc(z)
    assert sp.limit(Sinc(z).rewrite(sp.sin), z, 0) == 1
    assert Atan2c(p, n, d).rewrite(sp.atan2) == sp.atan2(p * n, d) / p
    assert Atan2c(p, n, a).rewrite(sp.atan) == sp.atan(p * n / a) / p
    assert Atan2c(0, n, a) == n / a and Atan2c(0, n, -a) is sp.nan
    assert sp.limit(Atan2c(p, n, a).rewrite(sp.atan2), p, 0) == n / a
    E = special._E
    assert E(z) == (sp.exp(sp.I * z) - 1) / (sp.I * z) and E(sp.S.Zero) == 1
    assert Ediv(p, q).rewrite(sp.exp) == (E(p) - E(q)) / (p - q)
    assert Ediv(q, p) == Ediv(p, q) and Ediv(0, 0) == sp.I / 2
    assert Ediv(p, p).rewrite(sp.exp) == (sp.exp(sp.I * p) - E(p)) / p
    assert Ediv(p, 0).rewrite(sp.exp) == (1 - E(p)) / (0 - p)
    assert sp.simplify(sp.limit(Ediv(p, q).rewrite(sp.exp), q, p) - Ediv(p, p).rewrite(sp.exp)) == 0
    assert sp.limit(Ediv(p, p).rewrite(sp.exp), p, 0) == sp.I / 2
    for e in (Ediv(p, q), Ediv(p, p)):  # real and imaginary parts in sines and cosines
        assert reduce_to_zero((e.rewrite(sp.sin) - e.rewrite(sp.exp)).rewrite(sp.exp))[0]
    assert EllipseDepth(x, y, a, b).rewrite("elementary") == 1 - x ** 2 / a ** 2 - y ** 2 / b ** 2
    assert EllipseDepth(-x, y, a, -b) == EllipseDepth(x, y, a, b)
    # derivatives where they are elementary, equal to those of the definitions
    for f, args in ((EllipseDepth(x, y, a, b), (x, y, a, b)), (Atan2c(p, n, d), (n, d))):
        for v in args:
            assert sp.simplify(sp.diff(f, v) - sp.diff(expand_special(f), v)) == 0
    # expand_special: every function, innermost first
    e = sp.re(Ediv(p, q)) + Sinc(Atan2c(p, n, a)) * EllipseDepth(x, y, a, b)
    assert not special.has_special(expand_special(e)) and special.has_special(e)
    assert expand_special(e) == (sp.re(Ediv(p, q).rewrite(sp.exp))
                                 + sp.sin(sp.atan2(p * n, a) / p) / (sp.atan2(p * n, a) / p)
                                 * (1 - x ** 2 / a ** 2 - y ** 2 / b ** 2))
    assert sp.series(Sinc(z), z, 0, 6) == sp.series(sp.sin(z) / z, z, 0, 6)


def test_identities_of_the_algorithms_are_exact():
    """E(z) = exp(i z/2) sinc(z/2); the two-phase formula of the large branch;
    the reflection for q near -p.  A deliberately wrong reflection fails."""
    E = special._E
    P, Q = sp.symbols("P Q", real=True)
    assert reduce_to_zero((E(z) - sp.exp(sp.I * z / 2) * expand_special(Sinc(z / 2)))
                          .rewrite(sp.exp))[0]
    assert reduce_to_zero(expand_special(Ediv(P, Q))
                          - (sp.exp(sp.I * Q) * E(P - Q) - E(Q)) / P)[0]

    def reflection(two):
        im_E = (1 - sp.cos(-Q)) / (-Q)  # Im E(r), r = -Q
        return expand_special(Ediv(P, Q)) - ((P + Q) * expand_special(Ediv(P, -Q))
                                             + two * sp.I * im_E) / (P - Q)

    assert reduce_to_zero(sp.expand(reflection(2).rewrite(sp.exp)))[0]
    assert not reduce_to_zero(sp.expand(reflection(3).rewrite(sp.exp)))[0]


def test_parity_split_of_the_divided_differences_is_exact():
    """The scheme of the printed series: F(x) = Fe(x^2) + x Fo(x^2) gives
    F[u, v] = (u + v) (Fe[U, V] + u Fo[U, V]) + Fo(V), U = u^2, V = v^2; a wrong
    combination fails."""
    uu, vv, t = sp.symbols("u v t")
    cs = sp.symbols("c0:9")
    F = sum(c * t ** k for k, c in enumerate(cs))
    Fe = sum(cs[k] * t ** (k // 2) for k in range(0, 9, 2))
    Fo = sum(cs[k] * t ** (k // 2) for k in range(1, 9, 2))

    def dd(f, a, b):
        return sp.cancel((f.subs(t, a) - f.subs(t, b)) / (a - b))

    U, V = uu ** 2, vv ** 2
    split = (uu + vv) * (dd(Fe, U, V) + uu * dd(Fo, U, V)) + Fo.subs(t, V)
    assert sp.expand(dd(F, uu, vv) - split) == 0
    assert sp.expand(dd(F, uu, vv) - (split - Fo.subs(t, V) + Fo.subs(t, U))) != 0


def test_series_coefficients_are_those_of_the_closed_forms():
    # atan(t)/t, and the truncation error (far) below 2**-53 relative for |t| <= 1e-4
    t = sp.Symbol("t")
    ser = sp.series(sp.atan(t) / t, t, 0, 2 * len(special.ATAN_SERIES)).removeO()
    assert [ser.coeff(t, 2 * k) for k in range(len(special.ATAN_SERIES))] == list(special.ATAN_SERIES)
    assert special.ATAN2C_SERIES_BOUND ** 8 / 9 < sp.Rational(1, 2 ** 53) / 10 ** 15
    # E(z) - 1 = sum (i z)^n/(n+1)!, and Ediv's series is its divided difference
    terms = special.EDIV_SERIES_TERMS
    F = (special._E(z) - 1).series(z, 0, terms + 1).removeO()
    c = [F.coeff(z, k) for k in range(terms + 1)]
    assert c == [0] + [sp.I ** k / sp.factorial(k + 1) for k in range(1, terms + 1)]
    alpha, beta = special.ediv_series_coefficients()
    u, v = p ** 2, q ** 2

    def dd(coefs, first):  # divided difference of sum coefs[m] x^(m + first) at u, v
        return sp.cancel(sum(cm * (u ** (m + first) - v ** (m + first))
                             for m, cm in enumerate(coefs)) / (u - v))

    re_part = (p + q) * dd(alpha, 1)
    im_part = sum(bm * v ** m for m, bm in enumerate(beta)) + p * (p + q) * dd(beta, 0)
    Fp, Fq = F.subs(z, p), F.subs(z, q)
    assert sp.expand(re_part + sp.I * im_part - sp.cancel(sp.expand(Fp - Fq) / (p - q))) == 0
    # the first omitted term, n = terms + 1, is below 1.1e-18 on the disk of radius 2,
    # where |Ediv| >= 0.35 (its minimum on the boundary, at p = -q = 2: 2 sin(1)^2/4)
    R, m = special.EDIV_SERIES_RADIUS, terms + 1
    assert m * R ** (m - 1) / sp.factorial(m + 1) < sp.Rational(11, 10 ** 19)
    assert abs(special.mp_ediv(2, -2)) > 0.35
    # the shorter series of the disk of radius 1/2: the same coefficients, its first omitted
    # term below 4.1e-20 there, where |Ediv| >= 0.48 (at p = -q = 1/2)
    near = special.ediv_series_coefficients(special.EDIV_NEAR_TERMS)
    assert all(list(f) == list(g[:len(f)]) for f, g in zip(near, (alpha, beta)))
    R, m = special.EDIV_NEAR_RADIUS, special.EDIV_NEAR_TERMS + 1
    assert m * R ** (m - 1) / sp.factorial(m + 1) < sp.Rational(41, 10 ** 21)
    assert abs(special.mp_ediv(0.5, -0.5)) > 0.48
    # sin and cos (C): Taylor polynomials to z^15, z^16; the remainders (Lagrange) are below
    # |z|^17/17! and |z|^18/18! (2.2e-20 and 6e-22 at |z| <= 1/2)
    ser_sin = sp.series(sp.sin(z), z, 0, 17).removeO()
    ser_cos = sp.series(sp.cos(z), z, 0, 18).removeO()
    assert [ser_sin.coeff(z, 2 * k + 1) for k in range(8)] == list(special.SIN_SERIES)
    assert [ser_cos.coeff(z, 2 * k) for k in range(9)] == list(special.COS_SERIES)
    B = special.SINCOS_SERIES_BOUND
    assert B ** 17 / sp.factorial(17) < sp.Rational(22, 10 ** 21)
    assert B ** 18 / sp.factorial(18) < sp.Rational(6, 10 ** 22)


# ---------------------------------------------------------------------------
# the mpmath implementations
# ---------------------------------------------------------------------------
def _closed_forms(dps):
    """The definitions, evaluated naively at ``dps`` digits (an independent path)."""
    def E(t):
        return mpmath.mpf(1) if t == 0 else (mpmath.expj(t) - 1) / (1j * t)

    def ediv(s, t):
        if s == t:
            return 0.5j if s == 0 else (mpmath.expj(s) - E(s)) / s
        return (E(s) - E(t)) / (s - t)

    return {"sinc": lambda t: mpmath.sin(t) / t if t else mpmath.mpf(1),
            "atan2c": lambda s, m, e: mpmath.atan2(s * m, e) / s if s else m / e,
            "ediv": ediv,
            "depth": lambda s, t, e, f: 1 - s ** 2 / e ** 2 - t ** 2 / f ** 2}


MP = {"sinc": special.mp_sinc, "atan2c": special.mp_atan2c, "ediv": special.mp_ediv,
      "depth": special.mp_ellipse_depth}


def test_mpmath_implementations_match_the_closed_forms_at_high_precision():
    pts = sample_points(np.random.default_rng([SEED, 1]), 700)
    ref = _closed_forms(2500)
    for name, args in pts.items():
        idx = np.random.default_rng([SEED, 2]).choice(len(args[0]), 70, replace=False)
        for i in idx:
            vals = [float(arg[i]) for arg in args]
            with mpmath.workdps(DPS):
                got = MP[name](*vals)
            with mpmath.workdps(2500):
                want = ref[name](*[mpmath.mpf(v) for v in vals])
                re_ok = abs(mpmath.re(got) - mpmath.re(want)) <= mpmath.mpf(10) ** (3 - DPS) * abs(
                    mpmath.re(want))
                im_ok = abs(mpmath.im(got) - mpmath.im(want)) <= mpmath.mpf(10) ** (3 - DPS) * abs(
                    mpmath.im(want))
            assert re_ok and im_ok, (name, vals, got, want)


def test_evalf_lambdify_and_checks_use_them():
    x0, y0 = sp.Rational(1, 10 ** 300), sp.Rational(3, 10 ** 300)
    with mpmath.workdps(40):
        want = special.mp_ediv(mpmath.mpf(x0), mpmath.mpf(y0))
    got = sp.N(Ediv(x0, y0), 40)
    assert abs(complex(got) - complex(want)) < 1e-30
    assert abs(sp.N(sp.re(Ediv(x0, y0)), 40) / sp.Rational(-2, 3 * 10 ** 300) - 1) < 1e-35
    assert abs(sp.N(Sinc(sp.Rational(1, 10 ** 400)), 30) - 1) < 1e-29
    assert abs(sp.N(Atan2c(sp.Rational(1, 10 ** 300), 3, 2), 30) - sp.Rational(3, 2)) < 1e-29
    assert sp.N(EllipseDepth(3, 4, 5, 4), 30) == sp.Rational(-9, 25).evalf(30)
    f = sp.lambdify([p, q], [sp.re(Ediv(p, q)), sp.im(Ediv(p, q)), Sinc(p), Atan2c(p, q, 2),
                             EllipseDepth(p, q, 1, 2)], modules="mpmath")
    with mpmath.workdps(30):
        vals = f(mpmath.mpf(0), mpmath.mpf(0))
    assert vals == [0, mpmath.mpf(0.5), 1, 0, 1]
    # brushsym.verification.checks: exact residuals of the special functions against their definitions,
    # evaluated at 40 digits, with and without SymPy Floats (the evalf path)
    dom = Domain({p: (-3, 3), q: (-3, 3)})
    res = sp.Matrix([sp.re(Ediv(p, q)) - sp.re(expand_special(Ediv(p, q))),
                     Sinc(p) - sp.sin(p) / p])
    assert NumericZero("special", res, dom, n=10).run().ok
    assert NumericZero("special floats", res * sp.Float("0.5", 40), dom, n=5).run().ok
    wrong = sp.re(Ediv(p, q)) - sp.re(expand_special(Ediv(p, q))) + sp.Rational(1, 10 ** 20)
    assert not NumericZero("wrong", wrong, dom, n=5).run().ok
    ev = _evaluator(sp.im(Ediv(p, q)), [p, q])
    with mpmath.workdps(40):
        assert ev([mpmath.mpf(0), mpmath.mpf(0)], 40)[0] == mpmath.mpf(0.5)


# ---------------------------------------------------------------------------
# seeded points
# ---------------------------------------------------------------------------
def _logu(rng, lo, hi, m, signed=True):
    v = 10.0 ** rng.uniform(lo, hi, m)
    return v * rng.choice([-1.0, 1.0], m) if signed else v


SCALES = [(-300, -290), (-31, -29), (-9, -7), (-5, -3), (-2, 0), (0, 1), (1, 3)]


def _scaled(rng, m):
    """``m`` values: exactly 0 and the scales of SCALES (1e-300 ... 1e3), mixed."""
    parts = [np.zeros(max(1, m // 50))]
    per = (m - len(parts[0])) // len(SCALES)
    for lo, hi in SCALES:
        parts.append(_logu(rng, lo, hi, per))
    out = np.concatenate(parts)
    return np.concatenate([out, _logu(rng, -1, 1, m - out.size)])


def sample_points(rng, m):
    """Seeded points for each function (``m`` each): name -> argument arrays."""
    # Sinc: all scales, and near the zeros k pi (the relative error of the sine)
    k = rng.integers(1, 300, m // 5)
    zs = np.concatenate([_scaled(rng, m - k.size), k * np.pi * (1 + _logu(rng, -15, -3, k.size))])
    # Atan2c: p of all scales (p*n underflowing for p ~ 1e-300), t = p n/d around the
    # series bound, d > 0 (also tiny) and d < 0 (not with a tiny p: atan2 ~ pi there)
    m1 = m // 4
    pa = _scaled(rng, m - m1)
    na = _logu(rng, -3, 3, m)
    da = _logu(rng, -3, 3, m, signed=False)
    t = _logu(rng, -5, -3, m1)
    pa = np.concatenate([pa, t * da[-m1:] / na[-m1:]])
    neg = (np.abs(pa) >= 1e-4) & (rng.uniform(0, 1, m) < 0.2)
    da = np.where(neg, -da, da)
    under = rng.uniform(0, 1, m) < 0.05  # p*n below the smallest normal double, or 0
    pa = np.where(under, _logu(rng, -300, -290, m), pa)
    na = np.where(under, _logu(rng, -30, -10, m), na)
    da = np.where(under, np.abs(na) * _logu(rng, -3, 3, m, signed=False), da)
    # Ediv: every kind of pair
    kinds = rng.integers(0, 9, m)
    pe = _scaled(rng, m)
    rng.shuffle(pe)
    other = _scaled(rng, m)
    rng.shuffle(other)
    eps = _logu(rng, -16, -1, m)
    qe = np.select([kinds == 0, kinds == 1, kinds == 2, kinds == 3, kinds == 4, kinds == 5,
                    kinds == 6, kinds == 7],
                   [pe, pe * (1 + eps), -pe, -pe * (1 + eps), other, 0.0 * pe,
                    pe * rng.uniform(-2, 2, m), rng.uniform(-2.2, 2.2, m)],
                   _logu(rng, 0.3, 3, m))
    pe = np.where(kinds == 7, rng.uniform(-2.2, 2.2, m), np.where(kinds == 8, _logu(rng, 0.3, 3, m), pe))
    # EllipseDepth: within 1e-12 .. 1e-3 (relative) of the ellipse, inside and outside,
    # anywhere inside, outside; semi-axes from 1e-3 to 1e3, a few of 1e-150 / 1e150
    ax = _logu(rng, -3, 3, m, signed=False)
    bx = _logu(rng, -3, 3, m, signed=False)
    ext = rng.uniform(0, 1, m) < 0.02
    ax = np.where(ext, _logu(rng, -150, 150, m, signed=False), ax)
    bx = np.where(ext, ax * _logu(rng, -3, 3, m, signed=False), bx)
    th = rng.uniform(0, 2 * np.pi, m)
    where = rng.uniform(0, 1, m)
    delta = _logu(rng, -12, -3, m)
    rho = np.where(where < 0.8, np.sqrt(1 - delta), np.where(where < 0.9, rng.uniform(0, 1, m),
                                                             rng.uniform(1, 10, m)))
    xs, ys = ax * rho * np.cos(th), bx * rho * np.sin(th)
    axis = rng.uniform(0, 1, m) < 0.01  # on the axis, at the vertex (depth exactly 0) or close
    xs = np.where(axis, ax * np.where(rng.uniform(0, 1, m) < 0.5, 1.0, 1 - delta), xs)
    ys = np.where(axis, 0.0, ys)
    return {"sinc": (zs,), "atan2c": (pa, na, da), "ediv": (pe, qe),
            "depth": (xs, ys, ax, bx)}


def _dd(v):
    """An mpmath real as the unevaluated sum hi + lo of two doubles."""
    hi = float(v)
    return hi, float(v - hi)


@pytest.fixture(scope="module")
def points():
    """The seeded points and their references: balls of python-flint's arb, each certified
    by interval arithmetic to a relative radius below 10**-DPS (at least as accurate as
    mpmath at DPS digits; :func:`test_arb_references_agree_with_mpmath` compares the two)."""
    pts = sample_points(np.random.default_rng(SEED), N)
    return pts, {name: arb_ref.references(name, args, dps=DPS) for name, args in pts.items()}


def _mp_references(name, args, dps=DPS):
    """The same references with the mpmath implementations (double-double columns)."""
    cols = [[] for _ in range(4)]
    with mpmath.workdps(dps):
        for vals in zip(*(np.asarray(arr).tolist() for arr in args)):
            v = MP[name](*vals)
            for c, w in zip(cols, _dd(mpmath.re(v)) + _dd(mpmath.im(v))):
                c.append(w)
    return np.array(cols)


def hard_points(rng, m):
    """The hard cases of the references (``m`` each, on top of a seeded sample): sines near
    their zeros, p*n underflowing, Ediv near its zeros (2 pi j, 2 pi k), at q = -p, p = q and
    q = -p (1 + eps), points within 2**-60 .. 2**-52 of the ellipse and at its vertex."""
    k = rng.integers(1, 10 ** 6, m).astype(float)
    zs = np.concatenate([np.nextafter(k * np.pi, np.inf), np.nextafter(k * np.pi, -np.inf),
                         k * np.pi * (1 + _logu(rng, -16, -12, m))])
    pa, na = _logu(rng, -310, -300, m), _logu(rng, -20, -10, m)
    da = np.abs(na) * _logu(rng, -3, 3, m, signed=False)
    j, kk = rng.integers(-20, 20, m), rng.integers(-20, 20, m)
    kk = np.where(kk == j, j + 1, kk)
    j, kk = np.where(j == 0, 3, j), np.where(kk == 0, -3, kk)
    pz = 2 * np.pi * j + _logu(rng, -14, -6, m)
    qz = 2 * np.pi * kk + _logu(rng, -14, -6, m)
    pr = _logu(rng, -300, 3, m)
    pe = np.concatenate([pz, pr, pr, pr, pr])
    qe = np.concatenate([qz, -pr, pr, -pr * (1 + _logu(rng, -16, -8, m)),
                         np.nextafter(pr, np.inf)])
    ax = _logu(rng, -3, 3, m, signed=False)
    bx = _logu(rng, -3, 3, m, signed=False)
    th = rng.uniform(0, 2 * np.pi, m)
    rho = np.sqrt(1 - 2.0 ** rng.uniform(-60, -52, m) * rng.choice([-1.0, 1.0], m))
    xs = np.concatenate([ax * rho * np.cos(th), ax])
    ys = np.concatenate([bx * rho * np.sin(th), 0 * ax])
    return {"sinc": (zs,), "atan2c": (pa, na, da), "ediv": (pe, qe),
            "depth": (xs, ys, np.concatenate([ax, ax]), np.concatenate([bx, bx]))}


def _dd_disagreement(ref, other):
    """Worst difference of two double-double references, relative to ref (per part),
    beyond an allowance of two subnormal units (the dd of a subnormal is one double)."""
    worst = 0.0
    for h in (0, 2):
        diff = np.abs((ref[h] - other[h]) + (ref[h + 1] - other[h + 1]))
        both_nan = np.isnan(ref[h]) & np.isnan(other[h])
        with np.errstate(divide="ignore", invalid="ignore"):
            rel = np.where(diff <= 2 * 5e-324, 0.0, diff / np.abs(ref[h]))
        rel = np.where(both_nan, 0.0, rel)
        worst = max(worst, float(np.max(np.where(np.isnan(rel), np.inf, rel))))
    return worst


def test_arb_references_agree_with_mpmath():
    """The certified arb references and the mpmath implementations agree to far below the
    double-double resolution (2**-100 relative per part) on a seeded sample of the points and
    on the hard cases; the dd's high part of arb is the correctly rounded double."""
    rng = np.random.default_rng([SEED, 7])
    sample = sample_points(rng, 2000)
    hard = hard_points(rng, 200)
    for pts in (sample, hard):
        for name, args in pts.items():
            new = arb_ref.references(name, args, dps=DPS)
            old = _mp_references(name, args)
            assert _dd_disagreement(old, new) <= 2.0 ** -100, name
    # the real part of Ediv at q = -p is exactly 0 in both
    pr = hard["ediv"][0][200:400]
    new = arb_ref.references("ediv", (pr, -pr), dps=DPS)
    assert np.all(new[0] == 0) and np.all(new[1] == 0) and np.all(new[2] != 0)
    # hi is the correctly rounded double of the midpoint, lo the rest
    with mpmath.workprec(400):
        for z0 in sample["sinc"][0][:50].tolist() + hard["sinc"][0][:50].tolist():
            hi, lo = arb_ref.references("sinc", (np.array([z0]),))[[0, 1], 0]
            want = mpmath.sin(mpmath.mpf(z0)) / z0 if z0 else mpmath.mpf(1)
            man, ex = want.man_exp  # unsigned mantissa
            exact = (-1 if want < 0 else 1) * Fraction(int(man)) * Fraction(2) ** int(ex)
            assert abs(Fraction(hi) + Fraction(lo) - exact) <= abs(exact) * Fraction(1, 2 ** 104)
            assert float(exact) == hi  # float(Fraction) rounds correctly


def test_a_wrong_arb_reference_is_caught(generated):
    """The arb references can fail: a perturbed argument gives references the accurate
    kernel misses by far more than the tolerance; a ball too wide is refused by the
    certification, at every precision up to the limit."""
    _, mod, _ = generated
    pts = sample_points(np.random.default_rng([SEED, 8]), 2000)
    good = {name: arb_ref.references(name, args, dps=DPS) for name, args in pts.items()}
    outs = _by_function(mod.special(*_kernel_args(pts)))
    worst = worst_errors(pts, good, outs)
    assert all(v[0] <= TOL for v in worst.values())
    for name, args in pts.items():
        moved = tuple(args[:-1]) + (args[-1] * (1 + 2.0 ** -40),)
        wrong = dict(good, **{name: arb_ref.references(name, moved, dps=DPS)})
        bad = worst_errors(pts, wrong, outs)
        assert bad[name][0] > 100 * TOL, name

    def too_wide(z0):  # the true value, in a ball of relative radius 2**-150 at any precision
        v = flint.arb(z0).sinc()
        return v + flint.arb(0, abs(float(v.mid())) * 2.0 ** -150), None

    with pytest.raises(arb_ref.CertificationError, match="not certified"):
        arb_ref.references("sinc", (np.array([0.5, 1.5]),), dps=DPS, evaluate=too_wide)
    with pytest.raises(InputError, match="finite"):
        arb_ref.references("sinc", (np.array([0.5, np.nan]),))
    with pytest.raises(InputError, match="function one of"):
        arb_ref.references("sin", (np.array([0.5]),))
    accepted = arb_ref.references("sinc", (np.array([0.5]),), dps=40, evaluate=too_wide)
    assert abs(accepted[0, 0] - math.sin(0.5) / 0.5) <= 1e-16  # 2**-150 is below 10**-40


def _rel_errors(name, got, ref):
    """Relative error of each point (normwise for Ediv): |got - ref|/|ref|, with ref
    as a double-double; 0 where got == ref == 0, inf where only ref is 0."""
    re_hi, re_lo, im_hi, im_lo = ref
    err_re = np.abs((got[0] - re_hi) - re_lo)
    err_im = np.abs((got[1] - im_hi) - im_lo) if name == "ediv" else 0.0
    err = np.hypot(err_re, err_im)
    mag = np.hypot(re_hi, im_hi)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(err == 0, 0.0, err / mag)


def ediv_zero_neighbourhood(p_, q_, radius=1.0):
    """Points within ``radius`` of a zero (2 pi j, 2 pi k), j != k, j, k != 0, of Ediv."""
    j, k = np.round(p_ / (2 * np.pi)), np.round(q_ / (2 * np.pi))
    dist = np.hypot(p_ - 2 * np.pi * j, q_ - 2 * np.pi * k)
    return (dist < radius) & (j != k) & (j != 0) & (k != 0)


def _E_abs(t):
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(t == 0, 1.0, np.abs(np.sin(t / 2) / (t / 2)))


def worst_errors(pts, ref, values):
    """name -> (worst relative error, where), and for Ediv near its zeros the worst
    error relative to (|E(p)| + |E(q)|)/|p - q|."""
    out = {}
    for name in pts:
        err = _rel_errors(name, values[name], ref[name])
        if name == "ediv":
            p_, q_ = pts[name]
            near = ediv_zero_neighbourhood(p_, q_)
            with np.errstate(divide="ignore", over="ignore"):
                scale = (_E_abs(p_) + _E_abs(q_)) / np.abs(p_ - q_)
            mag = np.hypot(ref[name][0], ref[name][2])
            out["ediv near zeros"] = (float(np.max(err[near] * mag[near] / scale[near])),
                                      f"{near.sum()} points")
            print(f"\nEdiv: worst relative error {err.max():.3g} at all points, "
                  f"{err[near].max():.3g} at the {near.sum()} near its zeros")
            err = np.where(near, 0.0, err)
        i = int(np.argmax(err))
        out[name] = (float(err[i]), tuple(float(arg[i]) for arg in pts[name]))
    return out


# ---------------------------------------------------------------------------
# the kernel
# ---------------------------------------------------------------------------
def special_spec(naive=False):
    """One kernel applying the four functions (``naive``: their definitions instead)."""
    f = expand_special if naive else (lambda e: e)
    e = Ediv(p2, q)
    return KernelSpec(
        doc="The special functions of brushsym.symbolic.special" + (" (naive)" if naive else ""),
        args=[Arg(z, "z", "argument of Sinc", "-"), Arg(p, "p", "Atan2c: factor", "-"),
              Arg(n, "nn", "Atan2c: numerator", "-"), Arg(d, "d", "Atan2c: denominator", "-"),
              Arg(p2, "p2", "Ediv: first argument", "-"), Arg(q, "q", "Ediv: second argument", "-"),
              Arg(x, "x", "abscissa", "m"), Arg(y, "y", "ordinate", "m"),
              Arg(a, "a", "semi-axis along x", "m"), Arg(b, "b", "semi-axis along y", "m")],
        outputs=[Output("sinc", f(Sinc(z)), "Sinc(z)", "-"),
                 Output("atan2c", f(Atan2c(p, n, d)), "Atan2c(p, nn, d)", "-"),
                 Output("ediv_re", f(sp.re(e)), "Re Ediv(p2, q)", "-"),
                 Output("ediv_im", f(sp.im(e)), "Im Ediv(p2, q)", "-"),
                 Output("depth", f(EllipseDepth(x, y, a, b)), "EllipseDepth(x, y, a, b)", "-")],
        conditions=[], name="special_naive" if naive else "special", claim_id="test.special")


def _kernel_args(pts):
    (zs,), (pa, na, da), (pe, qe), (xs, ys, ax, bx) = (pts[k] for k in ("sinc", "atan2c", "ediv",
                                                                           "depth"))
    return [zs, pa, na, da, pe, qe, xs, ys, ax, bx]


def _by_function(outs):
    sinc, atan2c, ediv_re, ediv_im, depth = outs
    zero = np.zeros_like(sinc)
    return {"sinc": (sinc, zero), "atan2c": (atan2c, zero), "ediv": (ediv_re, ediv_im),
            "depth": (depth, zero)}


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    """The NumPy module and the C source of the kernel, through the generator."""
    k = lower(special_spec(), module="tests.test_special")
    tmp = tmp_path_factory.mktemp("special")
    mod = import_generated(tmp, [k], "special_numeric")
    h, c = c_printer.render_library([k], generate.header([k], "test", "c"), "brushsym_numeric.h")
    (tmp / "brushsym_numeric.h").write_text(h)
    (tmp / "brushsym_numeric.c").write_text(c)
    return k, mod, tmp


def _assert_accurate(worst, label):
    print(f"\n{label}: " + "; ".join(f"{k} {v[0]:.3g}" for k, v in worst.items()))
    for name, (err, where) in worst.items():
        assert err <= TOL, f"{label}: {name}: error {err:.3g} at {where}"


def test_numpy_is_accurate(points, generated):
    pts, ref = points
    _, mod, _ = generated
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        outs = mod.special(*_kernel_args(pts))
    _assert_accurate(worst_errors(pts, ref, _by_function(outs)), "NumPy")


def _fma_supported():
    try:
        with open("/proc/cpuinfo") as fh:
            return " fma " in fh.read().replace("\n", " ")
    except OSError:
        return False


@pytest.mark.parametrize("flags", [(), ("-mfma",), ("-mfma", "-ffp-contract=fast", "-O3")],
                         ids=["plain", "fma", "fma-contract"])
def test_c_is_accurate(points, generated, tmp_path, flags):
    if flags and not _fma_supported():
        pytest.skip("this CPU has no FMA instructions")
    pts, ref = points
    k, mod, src = generated
    lib = CLibrary(compile_library(tmp_path, srcdir=src, extra=flags), kernels=mod.KERNELS)
    outs = lib.call("special", *_kernel_args(pts))
    _assert_accurate(worst_errors(pts, ref, _by_function(outs)), f"C {' '.join(flags)}")
    numpy_outs = np.array(mod.special(*_kernel_args(pts)))
    # contraction (-ffp-contract=fast) lets C fuse the depth's a*b + c: then it too is other code
    assert_cross_backend_agreement(pts, ref, outs, numpy_outs, f"C {' '.join(flags)} vs NumPy",
                                   same_arithmetic="-ffp-contract=fast" not in flags)


#: C calls glibc's sin, cos, exp, atan2, NumPy its own loops (CPU-specific SIMD code, e.g. SVML
#: under AVX-512): different implementations, each documented to a few ulps (glibc's
#: libm-test-ulps: 1 ulp or less for these functions on x86-64; NumPy: at most 4 ulps for its
#: float64 SIMD loops). An output of the kernel is a few such calls followed by correctly
#: rounded operations: Sinc and Atan2c one call, Ediv the sine and cosine of both arguments in a
#: divided difference, which 4 ulps per call move by up to about 23 ulps of its scale
#: (test_cross_backend_bound_holds_for_documented_libm_error_only measures it). So C and NumPy
#: must agree within CROSS_ULPS units of 2^-52 relative to the output's magnitude (Ediv
#: normwise; near its zeros relative to (|E(p)| + |E(q)|)/|p - q|, as its accuracy). Bit
#: equality is asserted only where both sides run the same code: the ellipse depth, +, -, *, /
#: only, correctly rounded everywhere (unless the compiler fuses a multiply and an add).
CROSS_ULPS = 32


def _cross_scales(pts, ref):
    """name -> the magnitude the C-NumPy difference is measured against, per point."""
    out = {}
    for name in ("sinc", "atan2c", "ediv", "depth"):
        mag = np.hypot(ref[name][0], ref[name][2])
        if name == "ediv":
            p_, q_ = pts[name]
            near = ediv_zero_neighbourhood(p_, q_)
            with np.errstate(divide="ignore", over="ignore"):
                mag = np.where(near, (_E_abs(p_) + _E_abs(q_)) / np.abs(p_ - q_), mag)
        out[name] = np.maximum(mag, np.finfo(float).tiny)
    return out


def cross_backend_excess(pts, ref, outs, other):
    """name -> the largest difference between two evaluations, in units of CROSS_ULPS * 2^-52
    of the scale (> 1: outside the bound)."""
    a, b = _by_function(outs), _by_function(other)
    scales = _cross_scales(pts, ref)
    res = {}
    for name, scale in scales.items():
        diff = np.hypot(a[name][0] - b[name][0], a[name][1] - b[name][1])
        res[name] = float(np.max(diff / (CROSS_ULPS * 2.0 ** -52 * scale)))
    return res


def assert_cross_backend_agreement(pts, ref, outs, other, label, same_arithmetic=True):
    excess = cross_backend_excess(pts, ref, outs, other)
    print(f"\n{label}: worst difference / ({CROSS_ULPS} ulp): " + "; ".join(f"{k} {v:.3g}" for k, v in excess.items()))
    for name, e in excess.items():
        assert e <= 1.0, f"{label}: {name} differs by {e:.3g} x {CROSS_ULPS} ulps"
    if same_arithmetic:  # the depth: the same correctly rounded operations on both sides
        np.testing.assert_array_equal(np.asarray(outs)[4], np.asarray(other)[4])


class _PerturbedNumpy:
    """``numpy`` with the results of its transcendental functions moved by up to ``ulps``
    units of 2^-52 (relative), at random: another implementation within that error."""

    FUNCS = ("sin", "cos", "exp", "arctan2", "arctan", "tan", "log", "expm1", "log1p")

    def __init__(self, ulps, seed):
        self._ulps, self._rng = ulps, np.random.default_rng(seed)

    def __getattr__(self, name):
        f = getattr(np, name)
        if name not in self.FUNCS:
            return f

        def moved(*args, **kw):
            r = f(*args, **kw)
            k = self._rng.integers(-self._ulps, self._ulps + 1, np.shape(r))
            return r * (1.0 + k * 2.0 ** -52)
        return moved


@pytest.mark.parametrize("ulps, agrees", [(4, True), (4096, False)])
def test_cross_backend_bound_holds_for_documented_libm_error_only(points, generated, monkeypatch, ulps,
                                                                  agrees):
    """The bound accepts another implementation of sin, cos, exp, atan2 within 4 ulps (NumPy's
    documented worst case), and it is a real test: 4096 ulps fail it."""
    pts, ref = points
    _, mod, _ = generated
    base = np.array(mod.special(*_kernel_args(pts)))
    monkeypatch.setattr(mod, "numpy", _PerturbedNumpy(ulps, SEED + ulps))
    moved = np.array(mod.special(*_kernel_args(pts)))
    excess = cross_backend_excess(pts, ref, moved, base)
    print(f"\n{ulps} ulps per call: " + "; ".join(f"{k} {v:.3g}" for k, v in excess.items()))
    assert (max(excess.values()) <= 1.0) is agrees, excess


def test_naive_formulas_fail_the_tolerance(points):
    """The definitions printed as they are (the same NumPy printer) are far off
    at the removable singularities and near the ellipse, where they are defined
    at all: the accuracy tests can fail."""
    from brushsym.codegen.numpy_printer import pyexpr

    pts, ref = points
    k = lower(special_spec(naive=True))
    arrays = dict(zip([a.name for a in k.args], _kernel_args(pts)))
    values = {}
    with np.errstate(all="ignore"):
        for o in k.outputs:
            values[o.name] = eval(pyexpr(o.expr), {"numpy": np}, dict(arrays))  # noqa: S307
    by = _by_function([values[o.name] for o in k.outputs])
    for name in pts:
        err = _rel_errors(name, by[name], ref[name])
        bad = ~(err <= TOL)  # NaN counts as a failure
        print(f"\nnaive {name}: {bad.sum()} of {bad.size} points fail, worst "
              f"{np.nanmax(np.where(np.isfinite(err), err, np.nan)):.3g}")
        assert bad.sum() > 100, name


def test_a_rounded_phase_fails_at_large_arguments(points):
    """(exp(i (P+Q)/2) sinc((P-Q)/2) - exp(i Q/2) sinc(Q/2))/P, whose phase (P+Q)/2
    is rounded, misses the tolerance at large arguments, where the generated Ediv
    meets it."""
    pts, ref = points
    p_, q_ = pts["ediv"]
    big = (np.maximum(np.abs(p_), np.abs(q_)) >= 100) & ~ediv_zero_neighbourhood(p_, q_)
    P = np.where(np.abs(p_) >= np.abs(q_), p_, q_)[big]
    Q = np.where(np.abs(p_) >= np.abs(q_), q_, p_)[big]

    def sinc(t):
        return np.where(t == 0, 1.0, np.sin(t) / np.where(t == 0, 1.0, t))

    v = (np.exp(0.5j * (P + Q)) * sinc((P - Q) / 2) - np.exp(0.5j * Q) * sinc(Q / 2)) / P
    err = _rel_errors("ediv", (v.real, v.imag), ref["ediv"][:, big])
    assert (err > TOL).sum() > 100 and err.max() > 1e-13


# ---------------------------------------------------------------------------
# the other functions of the printers
# ---------------------------------------------------------------------------
def elementary_spec():
    u = sp.Symbol("u", real=True)
    return KernelSpec(
        doc="atan2, sin, cos, sign, Abs, Min, Max",
        args=[Arg(x, "x", "first", "-"), Arg(y, "y", "second", "-"), Arg(u, "u", "third", "-")],
        outputs=[Output("trig", sp.atan2(y, x) + sp.sin(x) * sp.cos(y), "trig", "-"),
                 Output("sgn", sp.sign(x) * sp.Abs(y) + sp.sign(u) / 2 + sp.sign(x) / sp.sign(y),
                        "sign", "-"),
                 Output("lo", sp.Min(x, y, sp.Rational(1, 2)), "min", "-"),
                 Output("hi", sp.Max(x, y, u, -sp.Rational(1, 2)), "max", "-"),
                 Output("nan", sp.Min(sp.sqrt(u + 2), 3) + sp.Max(sp.sqrt(u + 2), -3), "NaN", "-")],
        conditions=[Condition(sp.Ne(y, 0), "y != 0")], name="elementary", claim_id="test.el")


def test_elementary_functions_print_correctly(tmp_path):
    spec = elementary_spec()
    k = lower(spec)
    mod = import_generated(tmp_path, [k], "elementary_numeric")
    h, c = c_printer.render_library([k], generate.header([k], "test", "c"), "brushsym_numeric.h")
    (tmp_path / "brushsym_numeric.h").write_text(h)
    (tmp_path / "brushsym_numeric.c").write_text(c)
    lib = CLibrary(compile_library(tmp_path, srcdir=tmp_path), kernels=mod.KERNELS)
    rng = np.random.default_rng(SEED + 5)
    m = 80
    v = {"x": rng.uniform(-3, 3, m), "y": rng.uniform(-3, 3, m), "u": rng.uniform(-1.5, 3, m)}
    v["x"][:4] = [0.0, -0.0, 1.0, -2.0]  # sign(0) = 0
    v["u"][4:6] = 0.0
    args = [v["x"], v["y"], v["u"]]
    ref = reference_values(spec, v, dps=DPS)
    num = np.array(mod.elementary(*args))
    cout = np.array(lib.call("elementary", *args))
    assert np.max(np.abs(num - ref) / np.maximum(1, np.abs(ref))) < 1e-15
    assert np.max(np.abs(cout - ref) / np.maximum(1, np.abs(ref))) < 1e-15
    assert "functools" not in open(mod.__file__).read()
    # a NaN inside Min / Max is not hidden (C99's fmin would return the other argument)
    bad = [np.array([0.5]), np.array([1.0]), np.array([-3.0])]
    with np.errstate(invalid="ignore"), pytest.raises(InputError, match="finite output nan"):
        mod.elementary(*bad)
    rc, err, _ = lib.call("elementary", *bad, raw=True)
    assert rc == 4 and b"finite output nan" in err.message


def test_printed_forms():
    from brushsym.codegen.c_printer import BrushsymCPrinter
    from brushsym.codegen.numpy_printer import pyexpr

    cx = BrushsymCPrinter().doprint
    assert pyexpr(sp.Min(x, y, z)) == "numpy.minimum(x, numpy.minimum(y, z))"
    assert cx(sp.Max(x, y)) == "brushsym_max_(x, y)"
    assert cx(sp.sign(x)) == "brushsym_sign_(x)" and pyexpr(sp.sign(x)) == "numpy.sign(x)"
    assert cx(sp.atan2(y, x)) == "atan2(y, x)" and pyexpr(sp.atan2(y, x)) == "numpy.arctan2(y, x)"
    assert cx(sp.Abs(x)) == "fabs(x)" and pyexpr(sp.Abs(x)) == "numpy.abs(x)"
    assert cx(Sinc(x)) == "brushsym_sinc_(x)" and pyexpr(Ediv(x, y)) == "_brushsym_ediv(x, y)"


# ---------------------------------------------------------------------------
# the generator
# ---------------------------------------------------------------------------
def _one_output(expr, name="bad"):
    return KernelSpec(doc="d", args=[Arg(p, "p", "p", "-"), Arg(q, "q", "q", "-")],
                      outputs=[Output("out", expr, "o", "-")], conditions=[], name=name,
                      claim_id="test.bad")


def test_complex_values_are_refused_where_the_code_cannot_hold_them(tmp_path):
    with pytest.raises(GeneratorError, match="complex-valued; take sympy.re"):
        lower(_one_output(Ediv(p, q) + 1))
    with pytest.raises(GeneratorError, match="applies atan to a complex value"):
        lower(_one_output(sp.re(sp.atan(Ediv(p, q)))))
    # SymPy writes re(exp(Ediv)) with re and im of it: that is fine
    lower(_one_output(sp.re(sp.exp(Ediv(p, q)))))
    with pytest.raises(GeneratorError, match="applies Sinc to a complex value"):
        lower(_one_output(Sinc(sp.re(Ediv(p, q)) + sp.I)))
    # re/im/Abs of products and powers are fine; the C temporaries are complex
    k = lower(_one_output(sp.re(Ediv(p, q) ** 2) + sp.Abs(Ediv(p, q)) * sp.im(Ediv(p, q))
                          + sp.im(sp.I * Ediv(p, q) ** 7 / (1 + Ediv(q, q))), "ok"))
    mod = import_generated(tmp_path, [k], "complex_numeric")
    h, c = c_printer.render_library([k], generate.header([k], "t", "c"), "brushsym_numeric.h")
    assert "const double _Complex _t0 = brushsym_ediv_(p, q);" in c
    assert "#include <complex.h>" in c and "cabs(_t0)" in c and "cpow(_t0, 7)" in c
    (tmp_path / "brushsym_numeric.h").write_text(h)
    (tmp_path / "brushsym_numeric.c").write_text(c)
    lib = CLibrary(compile_library(tmp_path, srcdir=tmp_path), kernels=mod.KERNELS)
    pv, qv = np.linspace(-5, 5, 23), np.linspace(3, -2, 23)
    e = np.array([complex(special.mp_ediv(s, t)) for s, t in zip(pv, qv)])
    e0 = np.array([complex(special.mp_ediv(t, t)) for t in qv])
    want = (e ** 2).real + np.abs(e) * e.imag + (1j * e ** 7 / (1 + e0)).imag
    for got in (mod.ok(pv, qv).out, lib.call("ok", pv, qv)[0]):
        np.testing.assert_allclose(got, want, rtol=1e-13, atol=1e-15)


def test_helpers_are_written_only_when_used(generated):
    # the project's kernels that use no Ediv get no Ediv helper and no <complex.h>; those that do,
    # get them
    kernels = generate.load_kernels()
    # (a quadrature driver goes with its density kernel)
    plain = [kk for kk in kernels
             if not quadrature.is_driver(kk) and "ediv" not in helpers.used_helpers(kk.exprs)]
    assert plain and len(plain) < len(kernels)
    for text in generate.render_all(plain).values():
        assert "brushsym_ediv" not in text and "complex.h" not in text
    c_all = generate.render_cached(kernels)["brushsym_numeric.c"]  # all kernels: printed once per run
    assert "brushsym_ediv" in c_all and "complex.h" in c_all
    k, mod, src = generated
    c = (src / "brushsym_numeric.c").read_text()
    assert c.count("static inline double _Complex brushsym_ediv_(") == 1
    # one Ediv per point, held in one complex temporary, of which re and im are taken
    assert c.count("brushsym_ediv_(p2, q)") == 1 and "creal(_t" in c and "cimag(_t" in c
    assert open(mod.__file__).read().count("_brushsym_ediv(p2, q)") == 1
    assert helpers.used_helpers(k.exprs) == ["sin_over", "atan2c", "ediv_series", "ediv_near",
                                             "ediv", "double_double", "ellipse_depth", "sincos"]
    # the NumPy module needs numpy only
    text = open(mod.__file__).read()
    imports = {ln.split()[1] for ln in text.splitlines() if ln.startswith(("import ", "from "))}
    assert imports <= {"collections", "numbers", "numpy", "brushsym.errors"}, imports


@pytest.mark.parametrize("opt", ["-O0", "-O2"])
def test_c_helpers_compile_cleanly(generated, tmp_path, opt):
    gcc = shutil.which("gcc")
    if gcc is None:
        pytest.fail("gcc not found")
    _, _, src = generated
    proc = subprocess.run([gcc, *STRICT_FLAGS, opt, "-c", str(src / "brushsym_numeric.c"), "-o",
                           str(tmp_path / "x.o")], capture_output=True, text=True)
    assert proc.returncode == 0 and not proc.stderr, proc.stderr


def test_math_is_used_as_in_the_docs(generated):
    """The threshold of Atan2c, the radius of Ediv's series and its coefficients
    (the correctly rounded doubles of the exact rationals), as printed."""

    _, mod, src = generated
    alpha, beta = special.ediv_series_coefficients()
    for printed, exact in ((mod._BRUSHSYM_EDIV_ALPHA, alpha), (mod._BRUSHSYM_EDIV_BETA, beta)):
        assert list(printed) == [float(Fraction(int(c.p), int(c.q))) for c in exact]
    c = (src / "brushsym_numeric.c").read_text()
    assert all(repr(v) in c for v in mod._BRUSHSYM_EDIV_ALPHA + mod._BRUSHSYM_EDIV_BETA)
    assert helpers._ATAN_BOUND == "0.0001"
    assert "abs(P) >= 2.0" in helpers.EDIV_PY and "fabs(P) >= 2.0" in helpers.EDIV_C
    assert "abs(P) >= 0.5" in helpers.EDIV_PY and "fabs(P) >= 0.5" in helpers.EDIV_C
    assert special.EDIV_NEAR_RADIUS == sp.Rational(1, 2)
    assert helpers.SINCOS_C.count("fabs(z) <= 0.5") == 3 and special.SINCOS_SERIES_BOUND == sp.Rational(1, 2)
    for cs in (special.SIN_SERIES, special.COS_SERIES):
        assert all(repr(float(Fraction(int(c.p), int(c.q)))) in helpers.SINCOS_C for c in cs[1:])
    assert special.EDIV_SERIES_RADIUS == 2 and math.isclose(float(special.ATAN2C_SERIES_BOUND), 1e-4)


def test_values_are_computed_once_and_blocks_give_one_evaluation(tmp_path):
    """A Value (a Piecewise computed once, used by the outputs), in NumPy and C; the NumPy
    evaluation in blocks of _CHUNK points equals one evaluation on every point, also for
    broadcast arguments; a Piecewise output using a value is refused."""
    from brushsym.codegen.spec import Value

    t = sp.Symbol("t", real=True)
    args = [Arg(p, "p", "p", "-"), Arg(q, "q", "q", "-")]
    spec = KernelSpec(doc="d", args=args, values=[Value(t, sp.Piecewise((p * q, p > 0), (q - p, True)))],
                      outputs=[Output("out", Sinc(t) + t * q, "o", "-"), Output("tt", t, "t", "-")],
                      conditions=[], name="vals", claim_id="test.vals")
    k = lower(spec)
    mod = import_generated(tmp_path, [k], "values_numeric")
    h, c = c_printer.render_library([k], generate.header([k], "t", "c"), "brushsym_numeric.h")
    # one value, declared once and set by each of the two branches
    assert sum(ln.strip().startswith("_v0 = ") for ln in c.splitlines()) == 2 and "double _v0 = NAN;" in c
    (tmp_path / "brushsym_numeric.h").write_text(h)
    (tmp_path / "brushsym_numeric.c").write_text(c)
    lib = CLibrary(compile_library(tmp_path, srcdir=tmp_path), kernels=mod.KERNELS)
    pv = np.linspace(-3, 3, 3 * mod._CHUNK + 17)
    qv = np.cos(7 * pv)
    tv = np.where(pv > 0, pv * qv, qv - pv)
    want = np.where(tv != 0, np.sin(tv) / np.where(tv != 0, tv, 1), 1.0) + tv * qv
    got = mod.vals(pv, qv)
    np.testing.assert_array_equal(got.tt, tv)
    np.testing.assert_allclose(got.out, want, rtol=1e-15, atol=1e-15)
    # C: the same but for the sine of Sinc, by its polynomial where |t| <= 1/2 (an ulp or two)
    np.testing.assert_allclose(lib.call("vals", pv, qv)[0], got.out, rtol=5e-16, atol=0)
    P, Q = pv[:300].reshape(300, 1), qv[:200].reshape(1, 200)  # 60000 points, broadcast
    blocks = mod.vals(P, Q)
    mod._CHUNK = 10 ** 9
    whole = mod.vals(P, Q)
    assert blocks.out.shape == (300, 200)
    np.testing.assert_array_equal(blocks.out, whole.out)
    np.testing.assert_array_equal(blocks.tt, whole.tt)
    bad = KernelSpec(doc="d", args=args, values=[Value(t, sp.Piecewise((p * q, p > 0), (q - p, True)))],
                     outputs=[Output("out", sp.Piecewise((t, q > 0), (0, True)), "o", "-")],
                     conditions=[], name="bad", claim_id="test.bad")
    with pytest.raises(GeneratorError, match="Piecewise using a value"):
        lower(bad)


def _sincos_kernel(tmp_path, name="trig"):
    k = lower(KernelSpec(doc="sin and cos", args=[Arg(z, "z", "argument", "-")],
                         outputs=[Output("s", sp.sin(z), "sin z", "-"),
                                  Output("c", sp.cos(z), "cos z", "-")],
                         conditions=[], name=name, claim_id="test.trig"))
    mod = import_generated(tmp_path, [k], f"{name}_numeric")
    h, c = c_printer.render_library([k], generate.header([k], "t", "c"), "brushsym_numeric.h")
    return k, mod, h, c


def _sincos_errors(lib, zs):
    s, c = lib.call("trig", zs)
    with mpmath.workdps(DPS):
        ref_s = np.array([float(mpmath.sin(mpmath.mpf(v))) for v in zs])
        ref_c = np.array([float(mpmath.cos(mpmath.mpf(v))) for v in zs])
        # relative to the 50-digit values: the rounded references are exact to 2^-53 relative
        es = np.abs([float((mpmath.mpf(g) - mpmath.sin(mpmath.mpf(v))) / mpmath.sin(mpmath.mpf(v)))
                     if v else float(g) for g, v in zip(s, zs)])
        ec = np.abs([float((mpmath.mpf(g) - mpmath.cos(mpmath.mpf(v))) / mpmath.cos(mpmath.mpf(v)))
                     for g, v in zip(c, zs)])
    return es, ec, ref_s, ref_c


def test_c_sin_and_cos_by_their_polynomials_are_accurate(tmp_path):
    """The kernels' sin and cos in C: polynomials for |z| <= 1/2 (10^4 seeded points there, all
    scales, exactly 0, either side of the bound), the C library's beyond; polynomials three terms
    shorter (to z^9, z^10) fail the tolerance."""
    rng = np.random.default_rng(SEED + 5)
    m = 10_000
    zs = np.concatenate([rng.uniform(-0.5, 0.5, m // 2), _logu(rng, -300, 0, m // 4) * 0.5,
                         0.5 * (1 + _logu(rng, -16, -2, m // 8)), 0.5 * (1 - _logu(rng, -16, -2, m // 8)),
                         [0.0, 0.5, -0.5, np.nextafter(0.5, 1), 0.6, -3.0, 100.0]])
    k, mod, h, c = _sincos_kernel(tmp_path)
    # sin z and cos z of one kernel: one call of the pair (one sincos beyond 1/2); a lone sin or
    # cos: its own helper
    assert "brushsym_sincos_(z, &_sin0, &_cos0);" in c and "brushsym_sin_(" not in c.split(
        "brushsym_strerror")[1]
    (tmp_path / "brushsym_numeric.h").write_text(h)
    (tmp_path / "brushsym_numeric.c").write_text(c)
    lib = CLibrary(compile_library(tmp_path, srcdir=tmp_path), kernels=mod.KERNELS)
    es, ec, ref_s, ref_c = _sincos_errors(lib, zs)
    print(f"\nC sin, cos: worst relative error {es.max():.3g}, {ec.max():.3g}")
    assert es.max() <= TOL and ec.max() <= TOL
    # beyond the bound, the C library's, as NumPy's
    far = np.abs(zs) > 0.5
    s, cc = lib.call("trig", zs)
    np.testing.assert_array_equal(s[far], np.sin(zs[far]))
    np.testing.assert_array_equal(cc[far], np.cos(zs[far]))
    # the same test fails on polynomials three terms shorter
    short = tmp_path / "short"
    short.mkdir()
    saved = special.SIN_SERIES, special.COS_SERIES
    try:
        special.SIN_SERIES, special.COS_SERIES = saved[0][:-3], saved[1][:-3]
        c_short = c.replace(helpers.SINCOS_C.strip("\n"), helpers._sincos_c().strip("\n"))
    finally:
        special.SIN_SERIES, special.COS_SERIES = saved
    assert c_short != c
    (short / "brushsym_numeric.h").write_text(h)
    (short / "brushsym_numeric.c").write_text(c_short)
    lib2 = CLibrary(compile_library(short, srcdir=short), kernels=mod.KERNELS)
    es2, ec2, _, _ = _sincos_errors(lib2, zs)
    assert es2.max() > TOL and ec2.max() > TOL
