"""Support functions of the generated code: the special functions of
:mod:`brushsym.special`, and ``Min``, ``Max`` and ``sign`` in C.

Each helper has a NumPy source (a module-level function of the generated
module, needing only NumPy) and a C99 source (a ``static inline`` function of
``brushsym_numeric.c``, needing ``<math.h>`` and, for :class:`Ediv`,
``<complex.h>``).  A helper is emitted only when a kernel uses it
(:func:`used_helpers`), after the helpers it calls, so that files whose
kernels use none of them do not change.  NumPy and C perform the same
floating-point operations in the same order, so the two backends agree to the
last bit but for the ``fma`` path of ``EllipseDepth``, which gives the same
exact products, and for the kernels' ``sin`` and ``cos``, which C evaluates by
polynomials at small arguments (below) and NumPy by its float64 ``sin``/``cos``
(the C library's): within an ulp or two of each other.

The algorithms (``u = 2**-53``; the accuracies are measured against 50-digit
mpmath on 10**5 seeded points per function, NumPy and C, by
``tests/test_special.py``):

``Sinc(z)``
    ``sin(z)/z``, 1 at ``z = 0``: away from 0 the quotient of an accurately
    rounded sine (the C library reduces the argument exactly) is accurate, so
    only 0 itself needs a branch.  Worst relative error measured: ``2.0e-16``.
    In the kernels it is lowered to ``SinOver(z, sin(z))``
    (:func:`brushsym.codegen.printing.rewrite_sinc`), whose helper divides a sine
    computed by the kernel, shared with the kernel's own ``sin(z)``: the same
    operations, one ``sin`` fewer.

``Atan2c(p, n, d)``
    with ``r = n/d`` and ``t = p*r``: for ``d > 0`` and ``|t| <= 1e-4``,
    ``r*(1 - t**2/3 + t**4/5 - t**6/7)`` (the series of ``atan(t)/t``, truncated
    below ``1.2e-33``); otherwise ``atan2(n, d/|p|)/|p|`` (= ``atan2(p*n, d)/p``,
    ``atan2`` being odd in its first argument), which never forms ``p*n``, so
    that nothing underflows when ``p`` is tiny.  ``p = 0`` takes the series
    when ``d > 0`` (``n/d``), and gives a non-finite value when ``d <= 0``,
    where the function is undefined.  Worst relative error measured: ``3.0e-16``
    (at ``p = 1e-300``, where ``atan2(p*n, d)/p`` is 0 or inaccurate, too).

``Ediv(p, q)``
    let ``P``, ``Q`` be ``p``, ``q`` ordered so that ``|P| >= |Q|``.

    * ``|P| < 2``: the power series of
      :func:`brushsym.special.ediv_series_coefficients` (24 terms, first
      omitted term below ``1.1e-18``; 16 terms for ``|P| < 1/2``, first omitted
      term below ``4.1e-20`` there), by parity as ``Re = (p + q) A[u, v]``,
      ``Im = B(v) + p (p + q) B[u, v]`` (``u = p**2``, ``v = q**2``), each
      polynomial split again by parity, ``F(x) = Fe(x**2) + x Fo(x**2)``, so
      that ``F[u, v] = (u + v) (Fe[U, V] + u Fo[U, V]) + Fo(V)``
      (``U = u**2``, ``V = v**2``), and each divided difference of a
      polynomial by the synthetic-division Horner scheme (independent chains
      of at most 5 steps, which the processor overlaps, rather than two chains
      of 12): no cancellation at ``p = q``, ``p = -q`` or 0, and no division.
    * ``|P| >= 2``: with ``r = Q`` and ``delta = P - r``, the exact identity
      ``Ediv = (exp(i r) E(delta) - E(r))/P``: ``exp(i r) E(delta)`` is the
      divided difference of ``exp(i z)`` between ``r`` and ``P``, written so
      that every phase is an input or the exactly known ``delta``, never the
      rounded ``(P + Q)/2``, whose rounding error ``u |P + Q|`` costs up to
      ``10**3`` ulps at ``|P| ~ 10**3``.  ``delta`` is exact when ``P`` and
      ``r`` are within a factor 2 of each other (Sterbenz); otherwise its
      rounding error ``delta_lo`` (TwoSum) is added to first order,
      ``E(delta) += delta_lo E'(delta)``.  When ``P`` and ``Q`` have opposite
      signs and ``|Q| >= |P|/2`` (``Q`` near ``-P``), the reflection
      ``E(-z) = conj(E(z))`` gives, with ``r = -Q`` and the exact
      ``delta = P + Q``,
      ``Ediv(P, Q) = (delta Ediv(P, r) + 2 i Im E(r))/(P - Q)``, which keeps
      ``E(P) - E(Q)`` from cancelling there.  ``E(x) = exp(i x/2) sinc(x/2)``
      and ``exp(i x)`` come from one ``sin``/``cos`` pair of ``x/2``: two pairs
      per point.

    This is the formula ``(exp(i (P+Q)/2) sinc((P-Q)/2) - exp(i Q/2)
    sinc(Q/2))/P`` with the phase ``(P+Q)/2`` split, plus the reflection and
    a wider series disk (at ``|P| = 1/4`` the formula cancels 8-fold).
    Worst normwise relative error measured: ``8.1e-16`` (the formula with the
    rounded phase: ``1e-10`` at ``|P| ~ 300``).  Close to the isolated zeros
    ``(2 pi j, 2 pi k)``, ``j != k``, ``j, k != 0``, of ``Ediv`` (at
    ``|p|, |q| >= 2 pi``), ``Ediv`` is much smaller than the terms
    ``E(p)/(p - q)``, ``E(q)/(p - q)`` it is the difference of, and the relative
    error can exceed ``1e-15`` (up to about ``2e-15`` within distance 0.2 of a
    zero, in 10**5 points of ``|p|, |q| <= 1e3``): the function is
    ill-conditioned there, and doing better would need the sines in more than
    double precision.  The error stays below
    ``1e-15 (|E(p)| + |E(q)|)/|p - q|`` (measured: ``4.4e-16`` times that, within
    distance 1 of the zeros).

``EllipseDepth(x, y, a, b)``
    ``(a**2 b**2 - b**2 x**2 - a**2 y**2)/(a**2 b**2)`` with each of the three
    squares ``(a b)**2``, ``(b x)**2``, ``(a y)**2`` formed as a double-double
    (two error-free products, TwoProduct: ``fma`` in C where it is a hardware
    instruction (``FP_FAST_FMA``), else Dekker's product with Veltkamp's
    splitting, as in NumPy, which has no ``fma``), their difference summed in
    double-double (TwoSum) and rounded once, then one division (with the low
    part of ``a**2 b**2`` applied as a correction).  The arguments are first
    scaled by powers of two (exact) so that ``a``, ``b`` lie in ``[1/2, 1)``
    (in C only when ``a``, ``b`` are outside ``[1e-60, 1e60]`` or ``|x|``,
    ``|y|`` above ``1e60``; the result is the same), so no product underflows
    or overflows unless ``x/a`` or ``y/b`` does.  Worst relative error
    measured: ``3.1e-16``, also within ``1e-12`` (relative) of the ellipse, where
    the naive formula, with an absolute error of ``~1e-16``, is off by ``2e-4``.

``sin``, ``cos`` (C)
    ``brushsym_sin_``/``brushsym_cos_``, and ``brushsym_sincos_`` for a
    ``sin(z)`` and ``cos(z)`` of the same ``z`` in one function of a kernel (so
    that beyond the polynomials' range the compiler still makes the C library's
    two calls one ``sincos``): for ``|z| <= 1/2`` the Taylor
    polynomials ``z + z w P(w)`` and ``1 + w Q(w)`` (``w = z**2``) of
    :data:`brushsym.special.SIN_SERIES`, :data:`~brushsym.special.COS_SERIES`
    to ``z**15`` and ``z**16`` (the first omitted terms below ``2.2e-20`` and
    ``6e-22`` there), by Horner's scheme: no argument reduction and no call,
    where the kernels of the exact theory spend most of their trigonometry
    (half angles ``phi Sigma/2`` of a patch a few centimetres long); the C
    library's ``sin``/``cos`` elsewhere.  Worst relative error measured on
    ``10**4`` points of ``|z| <= 1/2`` and around it: ``1.1e-16`` (sin) and
    ``8e-17`` (cos).

``Min``, ``Max`` (C)
    ``brushsym_min_``/``brushsym_max_``, NaN if an argument is NaN, as NumPy's
    ``numpy.minimum``/``numpy.maximum`` (C99's ``fmin``/``fmax`` would return
    the other argument, hiding a NaN from the finiteness checks).

``sign`` (C)
    ``brushsym_sign_``: a double, -1, 0 (of the argument's sign) or 1, NaN for
    NaN, as ``numpy.sign`` (C's comparison arithmetic would give an ``int``).

Evaluated with masks (NumPy) or a branch (C), every branch of a helper is
computed only on its points, except for the cheap ``Atan2c``, whose NumPy
helper computes both forms and selects (floating-point warnings of the form
not taken are silenced).
"""

from __future__ import annotations

import dataclasses

import sympy as sp

from brushsym import special

from . import dag
from .printing import SinOver, float_literal


@dataclasses.dataclass(frozen=True)
class Helper:
    name: str
    numpy: str  # source of the NumPy function(s), "" if the printer needs none
    c: str  # source of the C function(s), "" if none
    requires: tuple = ()  # helpers called by this one
    complex_h: bool = False  # the C source needs <complex.h>


def _lit(v):
    """A rational as the literal of its correctly rounded double."""
    v = sp.Rational(v)
    return float_literal(int(v.p) / int(v.q))  # int / int is correctly rounded


def _horner(coefs, var):
    """``c0 + var*(c1 + var*(...))`` (the same text in Python and C)."""
    text = _lit(coefs[-1])
    for c in reversed(coefs[:-1]):
        text = f"{_lit(c)} + {var} * ({text})"
    return text


# ---------------------------------------------------------------------------
# Sinc
# ---------------------------------------------------------------------------
SINC_PY = '''
def _brushsym_sinc(z):
    """sin(z)/z, 1 at z = 0 (brushsym.special.Sinc)."""
    z = numpy.asarray(z, dtype=numpy.float64)
    nonzero = z != 0
    zs = numpy.where(nonzero, z, 1.0)
    return numpy.where(nonzero, numpy.sin(zs) / zs, 1.0)
'''

SINC_C = '''
/* sin(z)/z, 1 at z = 0 (brushsym.special.Sinc) */
static inline double brushsym_sinc_(double z)
{
    return z != 0.0 ? sin(z) / z : 1.0;
}
'''

SIN_OVER_PY = '''
def _brushsym_sin_over(z, s):
    """s/z, 1 at z = 0, with s = sin(z): Sinc(z) from a sine the kernel computes anyway
    (brushsym.special.Sinc, as lowered by brushsym.codegen.printing.rewrite_sinc)."""
    z = numpy.asarray(z, dtype=numpy.float64)
    nonzero = z != 0
    return numpy.where(nonzero, s / numpy.where(nonzero, z, 1.0), 1.0)
'''

SIN_OVER_C = '''
/* s/z, 1 at z = 0, with s = sin(z): Sinc(z) from a sine the kernel computes anyway
   (brushsym.special.Sinc, as lowered by brushsym.codegen.printing.rewrite_sinc) */
static inline double brushsym_sin_over_(double z, double s)
{
    return z != 0.0 ? s / z : 1.0;
}
'''

# ---------------------------------------------------------------------------
# Atan2c
# ---------------------------------------------------------------------------
_ATAN_TAIL = _horner(special.ATAN_SERIES[1:], "t2")
_ATAN_BOUND = _lit(special.ATAN2C_SERIES_BOUND)

ATAN2C_PY = f'''
def _brushsym_atan2c(p, n, d):
    """atan2(p*n, d)/p, n/d at p = 0 for d > 0 (brushsym.special.Atan2c): the
    series of atan(t)/t, t = p*n/d, where d > 0 and |t| <= {_ATAN_BOUND}, else
    atan2(n, d/|p|)/|p|, which does not underflow where p*n would."""
    p, n, d = (numpy.asarray(v, dtype=numpy.float64) for v in (p, n, d))
    with numpy.errstate(divide="ignore", invalid="ignore", over="ignore"):
        r = n / d
        t = p * r
        t2 = t * t
        series = r * (1.0 + t2 * ({_ATAN_TAIL}))
        ap = numpy.abs(p)
        general = numpy.arctan2(n, d / ap) / ap
    return numpy.where((d > 0) & (numpy.abs(t) <= {_ATAN_BOUND}), series, general)
'''

ATAN2C_C = f'''
/* atan2(p*n, d)/p, n/d at p = 0 for d > 0 (brushsym.special.Atan2c): the series of
   atan(t)/t, t = p*n/d, where d > 0 and |t| <= {_ATAN_BOUND}, else atan2(n, d/|p|)/|p|,
   which does not underflow where p*n would */
static inline double brushsym_atan2c_(double p, double n, double d)
{{
    const double r = n / d, t = p * r;
    if (d > 0.0 && fabs(t) <= {_ATAN_BOUND}) {{
        const double t2 = t * t;
        return r * (1.0 + t2 * ({_ATAN_TAIL}));
    }}
    return atan2(n, d / fabs(p)) / fabs(p);
}}
'''


# ---------------------------------------------------------------------------
# Ediv
# ---------------------------------------------------------------------------
def _ediv_series_sources(terms=special.EDIV_SERIES_TERMS, tier="series",
                         radius=special.EDIV_SERIES_RADIUS):
    alpha, beta = special.ediv_series_coefficients(terms)
    a = [_lit(c) for c in alpha]  # alpha_1 .. alpha_M
    b = [_lit(c) for c in beta]  # beta_0 .. beta_{M-1}
    M = len(a)
    # A(x) = sum_{m>=1} alpha_m x^m and B(x) = sum_{m>=0} beta_m x^m split again by parity,
    # F(x) = Fe(x^2) + x Fo(x^2): F[u, v] = (u + v) (Fe[U, V] + u Fo[U, V]) + Fo(V), U = u^2,
    # V = v^2 (chains of half the length, which run in parallel)
    cA = ["0.0"] + a
    parts = dict(ae=cA[0::2], ao=cA[1::2], be=b[0::2], bo=b[1::2])

    def table(name, values):
        rows = [", ".join(values[i:i + 4]) + "," for i in range(0, len(values), 4)]
        return [f"{name} = ("] + [f"    {r}" for r in rows] + [")"]

    def dd_lines(name, cs, end=";"):
        """F[U, V] of F = sum cs[j] X^j (synthetic division, Horner's scheme)."""
        out = [f"{name}b = {name}d = {cs[-1]}" if end == "" else
               f"double {name}b = {cs[-1]}, {name}d = {name}b;"]
        for c in cs[-2:0:-1]:
            out += [f"{name}b = {c} + U * {name}b{end}", f"{name}d = {name}b + V * {name}d{end}"]
        return out

    def horner_lines(name, cs, end=";"):
        out = [f"{name} = {cs[-1]}" if end == "" else f"double {name} = {cs[-1]};"]
        for c in cs[-2::-1]:
            out.append(f"{name} = {c} + V * {name}{end}")
        return out

    combine = ["ad = w * (aed + u * aod) + aov", "bd = w * (bed + u * bod) + bov",
               "bv = bev + v * bov"]
    doc = [f"Ediv(p, q) for max(|p|, |q|) < {radius}: its power series ({terms} terms), by parity:",
           "Re = (p + q) A[u, v], Im = B(v) + p (p + q) B[u, v] (u = p*p, v = q*q; F[u, v] the",
           "divided difference),",
           "each F split again by parity, F(x) = Fe(x^2) + x Fo(x^2):",
           "F[u, v] = (u + v) (Fe[U, V] + u Fo[U, V]) + Fo(V), U = u*u, V = v*v"]
    tables = [f"#: Ediv's series: alpha_1 .. alpha_{M}, beta_0 .. beta_{M - 1} (brushsym.special)",
              *table("_BRUSHSYM_EDIV_ALPHA", a), *table("_BRUSHSYM_EDIV_BETA", b), "", ""]
    py = ["", *(tables if tier == "series" else []),
          f"def _brushsym_ediv_{tier}(p, q):",
          f'    """{doc[0]}', *[f"    {d}" for d in doc[1:-1]], f'    {doc[-1]}."""',
          "    u, v, s = p * p, q * q, p + q",
          "    U, V, w = u * u, v * v, u + v"]
    c = ["", "/* " + doc[0], *[f"   {d}" for d in doc[1:]] + [
         "   (synthetic division and Horner's scheme) */"],
         f"static inline void brushsym_ediv_{tier}_(double p, double q, double *re, double *im)",
         "{",
         "    const double u = p * p, v = q * q, s = p + q;",
         "    const double U = u * u, V = v * v, w = u + v;"]
    for nm in ("ae", "ao", "be", "bo"):
        py += ["    " + ln for ln in dd_lines(nm, parts[nm], end="")]
        c += ["    " + ln for ln in dd_lines(nm, parts[nm])]
    for nm, cs in (("aov", parts["ao"]), ("bov", parts["bo"]), ("bev", parts["be"])):
        py += ["    " + ln for ln in horner_lines(nm, cs, end="")]
        c += ["    " + ln for ln in horner_lines(nm, cs)]
    py += ["    " + ln for ln in combine] + ["    return s * ad, bv + p * s * bd"]
    c += ["    {", *[f"        const double {ln};" for ln in combine],
          "        *re = s * ad;", "        *im = bv + p * s * bd;", "    }", "}"]
    return "\n".join(py) + "\n", "\n".join(c) + "\n"


EDIV_SERIES_PY, EDIV_SERIES_C = _ediv_series_sources()
EDIV_NEAR_PY, EDIV_NEAR_C = _ediv_series_sources(special.EDIV_NEAR_TERMS, "near",
                                                 special.EDIV_NEAR_RADIUS)

EDIV_PY = '''
def _brushsym_ediv_far(P, Q):
    """Ediv(P, Q) for |P| >= max(2, |Q|): (exp(i r) E(delta) - E(r))/P with r = Q,
    delta = P - r (its rounding error added to first order), or for Q near -P the
    reflection (delta Ediv(P, r) + 2 i Im E(r))/(P - Q) with r = -Q, delta = P + Q."""
    reflect = ((P < 0) != (Q < 0)) & (Q != 0) & (2.0 * numpy.abs(Q) >= numpy.abs(P))
    r = numpy.where(reflect, -Q, Q)
    d = P - r
    t = d - P
    dlo = (P - (d - t)) + (-r - t)
    hr = 0.5 * r
    cr, sr = numpy.cos(hr), numpy.sin(hr)
    nzr = r != 0
    gr = numpy.where(nzr, sr / numpy.where(nzr, hr, 1.0), 1.0)
    er_re, er_im = cr * cr - sr * sr, 2.0 * cr * sr
    Er_re, Er_im = cr * gr, sr * gr
    hd = 0.5 * d
    cd, sd = numpy.cos(hd), numpy.sin(hd)
    nzd = d != 0
    gd = numpy.where(nzd, sd / numpy.where(nzd, hd, 1.0), 1.0)
    Ed_re, Ed_im = cd * gd, sd * gd
    f = numpy.where(nzd, dlo / numpy.where(nzd, d, 1.0), 0.0)
    Ed_re, Ed_im = Ed_re + f * (1.0 - d * Ed_im - Ed_re), Ed_im + f * (d * Ed_re - Ed_im)
    W_re = er_re * Ed_re - er_im * Ed_im - Er_re
    W_im = er_re * Ed_im + er_im * Ed_re - Er_im
    g, h = d / P, numpy.where(reflect, P - Q, 1.0)
    return (numpy.where(reflect, (g * W_re) / h, W_re / P),
            numpy.where(reflect, (g * W_im + 2.0 * Er_im) / h, W_im / P))


def _brushsym_ediv(p, q):
    """The divided difference (E(p) - E(q))/(p - q) of E(z) = (exp(i z) - 1)/(i z),
    E'(p) at p = q (brushsym.special.Ediv), as a complex128 array."""
    p, q = numpy.broadcast_arrays(numpy.asarray(p, dtype=numpy.float64),
                                  numpy.asarray(q, dtype=numpy.float64))
    shape = p.shape
    p, q = p.ravel(), q.ravel()
    swap = (numpy.abs(q) > numpy.abs(p)) | ((numpy.abs(q) == numpy.abs(p)) & (q > p))
    P, Q = numpy.where(swap, q, p), numpy.where(swap, p, q)
    out = numpy.empty(p.shape, dtype=numpy.complex128)
    near = ~(numpy.abs(P) >= 0.5)
    series = ~(numpy.abs(P) >= 2.0) & ~near
    far = ~near & ~series
    for mask, fn in ((near, _brushsym_ediv_near), (series, _brushsym_ediv_series),
                     (far, _brushsym_ediv_far)):
        if mask.any():
            out.real[mask], out.imag[mask] = fn(P[mask], Q[mask])
    return out.reshape(shape)
'''

EDIV_C = '''
/* Ediv(p, q) = (E(p) - E(q))/(p - q), E(z) = (exp(i z) - 1)/(i z), E'(p) at p = q
   (brushsym.special.Ediv).  With |P| >= |Q|: the series for |P| < 2 (16 terms for
   |P| < 1/2, 24 else); else
   (exp(i r) E(delta) - E(r))/P with r = Q, delta = P - r (its rounding error added to
   first order), or for Q near -P the reflection (delta Ediv(P, r) + 2 i Im E(r))/(P - Q)
   with r = -Q, delta = P + Q (exact) */
static inline double _Complex brushsym_ediv_(double p, double q)
{
    const int swap = fabs(q) > fabs(p) || (fabs(q) == fabs(p) && q > p);
    const double P = swap ? q : p, Q = swap ? p : q;
    double re, im;
    if (!(fabs(P) >= 0.5)) {
        brushsym_ediv_near_(P, Q, &re, &im);
    } else if (!(fabs(P) >= 2.0)) {
        brushsym_ediv_series_(P, Q, &re, &im);
    } else {
        const int reflect = (P < 0.0) != (Q < 0.0) && Q != 0.0 && 2.0 * fabs(Q) >= fabs(P);
        const double r = reflect ? -Q : Q;
        const double d = P - r, t = d - P, dlo = (P - (d - t)) + (-r - t);
        const double hr = 0.5 * r, cr = cos(hr), sr = sin(hr);
        const double gr = r != 0.0 ? sr / hr : 1.0;
        const double er_re = cr * cr - sr * sr, er_im = 2.0 * cr * sr;
        const double Er_re = cr * gr, Er_im = sr * gr;
        const double hd = 0.5 * d, cd = cos(hd), sd = sin(hd);
        const double gd = d != 0.0 ? sd / hd : 1.0;
        const double f = d != 0.0 ? dlo / d : 0.0;
        const double Ed0_re = cd * gd, Ed0_im = sd * gd;
        const double Ed_re = Ed0_re + f * (1.0 - d * Ed0_im - Ed0_re);
        const double Ed_im = Ed0_im + f * (d * Ed0_re - Ed0_im);
        const double W_re = er_re * Ed_re - er_im * Ed_im - Er_re;
        const double W_im = er_re * Ed_im + er_im * Ed_re - Er_im;
        if (reflect) {
            const double g = d / P, h = P - Q;
            re = (g * W_re) / h;
            im = (g * W_im + 2.0 * Er_im) / h;
        } else {
            re = W_re / P;
            im = W_im / P;
        }
    }
    return re + im * I;
}
'''

# ---------------------------------------------------------------------------
# EllipseDepth
# ---------------------------------------------------------------------------
DD_PY = '''
def _brushsym_two_prod(a, b):
    """(p, e) with p + e = a*b exactly (Dekker's product, Veltkamp's splitting: NumPy has
    no fma); |a|, |b| < 2**995."""
    p = a * b
    sa, sb = 134217729.0 * a, 134217729.0 * b
    ah, bh = sa - (sa - a), sb - (sb - b)
    al, bl = a - ah, b - bh
    return p, ((ah * bh - p) + ah * bl + al * bh) + al * bl


def _brushsym_dd_square(a, b):
    """(a*b)**2 as hi + lo, with a relative error of a few 2**-106."""
    h, l = _brushsym_two_prod(a, b)
    hh, e = _brushsym_two_prod(h, h)
    return hh, e + l * (2.0 * h + l)
'''

DD_C = '''
/* p = a*b rounded, *err = a*b - p exactly (TwoProduct: fma where it is a hardware
   instruction, else Dekker's product with Veltkamp's splitting, |a|, |b| < 2^995) */
static inline double brushsym_two_prod_(double a, double b, double *err)
{
    const double p = a * b;
#ifdef FP_FAST_FMA
    *err = fma(a, b, -p);
#else
    const double sa = 134217729.0 * a, sb = 134217729.0 * b;
    const double ah = sa - (sa - a), bh = sb - (sb - b);
    const double al = a - ah, bl = b - bh;
    *err = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
#endif
    return p;
}

/* (a*b)^2 as hi + *lo, with a relative error of a few 2^-106 */
static inline double brushsym_dd_square_(double a, double b, double *lo)
{
    double l, e;
    const double h = brushsym_two_prod_(a, b, &l);
    const double hh = brushsym_two_prod_(h, h, &e);
    *lo = e + l * (2.0 * h + l);
    return hh;
}
'''

ELLIPSE_PY = '''
def _brushsym_ellipse_depth(x, y, a, b):
    """1 - x**2/a**2 - y**2/b**2 (brushsym.special.EllipseDepth) with a small relative
    error near the ellipse: (a2 b2 - b2 x2 - a2 y2)/(a2 b2) with the squares and
    their sum in double-double, the arguments scaled by powers of 2 (exactly)."""
    x, y, a, b = numpy.broadcast_arrays(*(numpy.asarray(v, dtype=numpy.float64)
                                          for v in (x, y, a, b)))
    ea, eb = numpy.frexp(a)[1], numpy.frexp(b)[1]
    x, a = numpy.ldexp(x, -ea), numpy.ldexp(a, -ea)
    y, b = numpy.ldexp(y, -eb), numpy.ldexp(b, -eb)
    h1, l1 = _brushsym_dd_square(a, b)
    h2, l2 = _brushsym_dd_square(b, x)
    h3, l3 = _brushsym_dd_square(a, y)
    s1 = h1 - h2
    t = s1 - h1
    e1 = (h1 - (s1 - t)) + (-h2 - t)
    s2 = s1 - h3
    t = s2 - s1
    e2 = (s1 - (s2 - t)) + (-h3 - t)
    with numpy.errstate(divide="ignore", invalid="ignore"):
        quot = (s2 + ((e1 + e2) + ((l1 - l2) - l3))) / h1
        return quot - quot * (l1 / h1)
'''

ELLIPSE_C = '''
/* 1 - x^2/a^2 - y^2/b^2 (brushsym.special.EllipseDepth) with a small relative error
   near the ellipse: (a2 b2 - b2 x2 - a2 y2)/(a2 b2) with the squares and their sum in
   double-double, the arguments scaled by powers of 2 (exactly) when they are large or
   small */
static inline double brushsym_ellipse_depth_(double x, double y, double a, double b)
{
    double l1, l2, l3;
    if (!(a >= 1e-60 && a <= 1e60 && b >= 1e-60 && b <= 1e60 && fabs(x) <= 1e60
          && fabs(y) <= 1e60)) {
        int ea, eb;
        (void)frexp(a, &ea);
        (void)frexp(b, &eb);
        x = ldexp(x, -ea);
        a = ldexp(a, -ea);
        y = ldexp(y, -eb);
        b = ldexp(b, -eb);
    }
    {
        const double h1 = brushsym_dd_square_(a, b, &l1);
        const double h2 = brushsym_dd_square_(b, x, &l2);
        const double h3 = brushsym_dd_square_(a, y, &l3);
        const double s1 = h1 - h2, t1 = s1 - h1, e1 = (h1 - (s1 - t1)) + (-h2 - t1);
        const double s2 = s1 - h3, t2 = s2 - s1, e2 = (s1 - (s2 - t2)) + (-h3 - t2);
        const double quot = (s2 + ((e1 + e2) + ((l1 - l2) - l3))) / h1;
        return quot - quot * (l1 / h1);
    }
}
'''

# ---------------------------------------------------------------------------
# sin, cos (C)
# ---------------------------------------------------------------------------
def _sincos_c():
    bound = _lit(special.SINCOS_SERIES_BOUND)

    def steps(cs):
        return "\n".join([f"    double h = {_lit(cs[-1])};"]
                         + [f"    h = {_lit(c)} + w * h;" for c in cs[-2::-1]])

    sin_rest, cos_rest = steps(special.SIN_SERIES[1:]), steps(special.COS_SERIES[1:])
    return f'''
/* sin z and cos z for |z| <= {bound}: their Taylor polynomials to z^15 and z^16 (the first
   omitted terms below 2.2e-20 and 6e-22 there; brushsym.special.SIN_SERIES, COS_SERIES),
   which need no argument reduction */
static inline double brushsym_sin_poly_(double z, double w)
{{
{sin_rest}
    return z + z * w * h;
}}

static inline double brushsym_cos_poly_(double w)
{{
{cos_rest}
    return 1.0 + w * h;
}}

/* sin z, cos z: the polynomials for |z| <= {bound}, the C library's elsewhere */
static inline double brushsym_sin_(double z)
{{
    return fabs(z) <= {bound} ? brushsym_sin_poly_(z, z * z) : sin(z);
}}

static inline double brushsym_cos_(double z)
{{
    return fabs(z) <= {bound} ? brushsym_cos_poly_(z * z) : cos(z);
}}

/* sin z and cos z together (the kernels' pairs of the same argument): beyond {bound} the C
   library's, which compilers compute in one call (sincos) */
static inline void brushsym_sincos_(double z, double *s, double *c)
{{
    if (fabs(z) <= {bound}) {{
        const double w = z * z;
        *s = brushsym_sin_poly_(z, w);
        *c = brushsym_cos_poly_(w);
        return;
    }}
    *s = sin(z);
    *c = cos(z);
}}
'''


SINCOS_C = _sincos_c()

# ---------------------------------------------------------------------------
# Min, Max, sign (C)
# ---------------------------------------------------------------------------
MINMAX_C = '''
/* the lesser / greater of a and b, NaN if either is NaN (as numpy.minimum, numpy.maximum) */
static inline double brushsym_min_(double a, double b)
{
    return (a < b || isnan(a)) ? a : b;
}

static inline double brushsym_max_(double a, double b)
{
    return (a > b || isnan(a)) ? a : b;
}
'''

SIGN_C = '''
/* the sign of x as a double: -1, 0 (x itself), 1, NaN for NaN (as numpy.sign) */
static inline double brushsym_sign_(double x)
{
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : x);
}
'''

HELPERS = {h.name: h for h in (
    Helper("sinc", SINC_PY, SINC_C),
    Helper("sin_over", SIN_OVER_PY, SIN_OVER_C),
    Helper("atan2c", ATAN2C_PY, ATAN2C_C),
    Helper("ediv_series", EDIV_SERIES_PY, EDIV_SERIES_C),
    Helper("ediv_near", EDIV_NEAR_PY, EDIV_NEAR_C),
    Helper("ediv", EDIV_PY, EDIV_C, ("ediv_series", "ediv_near"), complex_h=True),
    Helper("double_double", DD_PY, DD_C),
    Helper("ellipse_depth", ELLIPSE_PY, ELLIPSE_C, ("double_double",)),
    Helper("sincos", "", SINCOS_C),
    Helper("minmax", "", MINMAX_C),
    Helper("sign", "", SIGN_C),
)}

#: the expression type each helper implements
FUNCTION_HELPERS = {
    special.Sinc: "sinc",
    SinOver: "sin_over",
    special.Atan2c: "atan2c",
    special.Ediv: "ediv",
    special.EllipseDepth: "ellipse_depth",
    sp.sin: "sincos",  # C only
    sp.cos: "sincos",
    sp.Min: "minmax",
    sp.Max: "minmax",
    sp.sign: "sign",
}

#: names of the helper functions in the generated code
NUMPY_NAMES = {special.Sinc: "_brushsym_sinc", SinOver: "_brushsym_sin_over", special.Atan2c: "_brushsym_atan2c",
               special.Ediv: "_brushsym_ediv", special.EllipseDepth: "_brushsym_ellipse_depth"}
C_NAMES = {special.Sinc: "brushsym_sinc_", SinOver: "brushsym_sin_over_", special.Atan2c: "brushsym_atan2c_",
           special.Ediv: "brushsym_ediv_", special.EllipseDepth: "brushsym_ellipse_depth_",
           sp.Min: "brushsym_min_", sp.Max: "brushsym_max_", sp.sign: "brushsym_sign_",
           sp.sin: "brushsym_sin_", sp.cos: "brushsym_cos_"}


def used_helpers(exprs) -> list:
    """Names of the helpers the expressions need, each after those it calls, in
    a fixed order (that of :data:`HELPERS`)."""
    found = set()
    for e in exprs:
        for node in dag.nodes(e):
            name = FUNCTION_HELPERS.get(type(node))
            if name:
                found.add(name)
    out = []

    def add(name):
        if name in out:
            return
        for dep in HELPERS[name].requires:
            add(dep)
        out.append(name)

    for name in HELPERS:
        if name in found:
            add(name)
    return out


def numpy_source(names) -> str:
    return "\n\n\n".join(HELPERS[n].numpy.strip("\n") for n in names if HELPERS[n].numpy)


def c_source(names) -> str:
    return "\n\n".join(HELPERS[n].c.strip("\n") for n in names if HELPERS[n].c)


def needs_complex_h(names) -> bool:
    return any(HELPERS[n].complex_h for n in names)
