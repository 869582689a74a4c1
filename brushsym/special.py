"""Special functions that keep the generated evaluators accurate at removable singularities.

The closed forms of the exact theory hold quotients that are 0/0 at zero spin,
zero camber or zero turn spin (sin(z)/z, atan2(p n, d)/p, divided differences).
The derivations write them with the functions below; each has

* an exact closed form (:meth:`closed`, and :func:`expand_special` for a whole
  expression), through which the claims prove a reformulation equal to the
  paper's form;
* an arbitrary-precision evaluation (:data:`MPMATH`, used by the high-precision
  numeric checks through :func:`sympy.lambdify`), which takes the limit at the
  removable singularity;
* a NumPy and a C99 implementation, emitted into the generated code
  (:data:`NUMPY_RUNTIME`, :data:`C_RUNTIME`), accurate to a few units in the last
  place over the whole real domain (tested against mpmath at 50 digits in
  ``tests/test_special.py``).

``Sinc(z)``
    sin(z)/z, 1 at z = 0.  sin(z)/z has no cancellation, so only z = 0 needs care.
``Atan2c(p, n, d)``
    atan2(p n, d)/p, n/d at p = 0 (the limit for d > 0).  When |p n| is tiny
    against d the series of atan(t)/t is used, so the value keeps its relative
    accuracy even when p n underflows.
``EdivRe(p, q)``, ``EdivIm(p, q)``
    real and imaginary parts of the divided difference (E(p) - E(q))/(p - q) of
    E(z) = (e^{iz} - 1)/(iz) = e^{iz/2} sinc(z/2) (E'(p) at p = q).  For
    max(|p|, |q|) < 1/4 a power series (14 terms, truncation below 1e-17);
    otherwise, with |P| >= |Q| the pair ordered by modulus,
    (e^{i(P+Q)/2} sinc((P-Q)/2) - e^{iQ/2} sinc(Q/2))/P, whose numerator has no
    harmful cancellation and whose denominator is at least 1/4.
``EllipseDepth(x, y, a, b)``
    1 - x^2/a^2 - y^2/b^2 with a small *relative* error also near the ellipse,
    where it is tiny: (a^2 b^2 - b^2 x^2 - a^2 y^2)/(a^2 b^2) with the products and
    the sum in double-double arithmetic (error-free transformations).
"""

from __future__ import annotations

import mpmath
import sympy as sp

#: terms of the power series of Ediv
EDIV_TERMS = 14
#: below this max(|p|, |q|) Ediv is summed as a series
EDIV_SERIES = 0.25


class _Special(sp.Function):
    """Common part: real-valued for real arguments, evalf through mpmath."""

    is_real = True

    def _eval_evalf(self, prec):
        dps = mpmath.libmp.prec_to_dps(prec)
        with mpmath.workdps(dps + 10):
            args = [mpmath.mpf(sp.N(a_, dps + 10)) for a_ in self.args]
            val = MPMATH[type(self).__name__](*args)
        return sp.Float(val, dps)

    def closed(self):  # pragma: no cover - abstract
        raise NotImplementedError


class Sinc(_Special):
    """sin(z)/z, continuous at z = 0."""

    nargs = 1

    @classmethod
    def eval(cls, z):
        if z.is_zero:
            return sp.S.One

    def closed(self):
        z = self.args[0]
        return sp.sin(z) / z

    def _eval_rewrite_as_sin(self, z, **kwargs):
        return sp.sin(z) / z


class Atan2c(_Special):
    """atan2(p n, d)/p, continuous at p = 0 where d > 0."""

    nargs = 3

    def closed(self):
        p, n, d = self.args
        return sp.atan2(p * n, d) / p


class _Ediv(_Special):
    nargs = 2

    def complex_closed(self):
        p, q = self.args
        E = lambda z: (sp.exp(sp.I * z) - 1) / (sp.I * z)  # noqa: E731
        return (E(p) - E(q)) / (p - q)


class EdivRe(_Ediv):
    """Re of (E(p) - E(q))/(p - q), E(z) = (exp(iz) - 1)/(iz)."""

    def closed(self):
        D = self.complex_closed()
        return (D + D.subs(sp.I, -sp.I)) / 2


class EdivIm(_Ediv):
    """Im of (E(p) - E(q))/(p - q), E(z) = (exp(iz) - 1)/(iz)."""

    def closed(self):
        D = self.complex_closed()
        return (D - D.subs(sp.I, -sp.I)) / (2 * sp.I)


class EllipseDepth(_Special):
    """1 - x^2/a^2 - y^2/b^2, with small relative error near the ellipse."""

    nargs = 4

    def closed(self):
        x, y, a, b = self.args
        return 1 - x ** 2 / a ** 2 - y ** 2 / b ** 2


SPECIAL = (Sinc, Atan2c, EdivRe, EdivIm, EllipseDepth)


def expand_special(expr):
    """``expr`` with every special function replaced by its closed form."""
    return sp.sympify(expr).replace(lambda e: isinstance(e, _Special), lambda e: e.closed())


# ---------------------------------------------------------------------------
# arbitrary precision
# ---------------------------------------------------------------------------
def _mp_sinc(z):
    return mpmath.mpf(1) if z == 0 else mpmath.sin(z) / z


def _mp_atan2c(p, n, d):
    if p == 0:
        return n / d
    return mpmath.atan2(p * n, d) / p


def _mp_E(z):
    return mpmath.mpf(1) if z == 0 else (mpmath.expj(z) - 1) / (1j * z)


def _mp_ediv(p, q):
    """(E(p) - E(q))/(p - q) at the working precision: the integral
    i int_0^1 int_0^1 t exp(i t ((1-u) q + u p)) du dt is entire; it is evaluated
    from the closed form at doubled precision, or by the series near 0 and on
    the diagonal (where the closed form is 0/0)."""
    dps = mpmath.mp.dps
    with mpmath.workdps(2 * dps + 20):
        p, q = mpmath.mpf(p), mpmath.mpf(q)
        if max(abs(p), abs(q)) < mpmath.mpf(10) ** (-dps // 3) or p == q:
            # series: sum_{n>=1} i^n H_{n-1}(p, q)/(n+1)!, H = complete homogeneous polynomial
            total, n = mpmath.mpc(0), 1
            while True:
                H = sum(p ** j * q ** (n - 1 - j) for j in range(n))
                term = (1j) ** n * H / mpmath.factorial(n + 1)
                total += term
                if n > 4 and abs(term) < mpmath.mpf(10) ** (-(2 * dps + 10)) * max(1, abs(total)):
                    break
                n += 1
                if n > 400:  # large |p| on the diagonal: E'(p) in closed form
                    total = (mpmath.expj(p) - _mp_E(p)) / p
                    break
            return total
        if p == 0 or q == 0:
            z = p if q == 0 else q
            return (_mp_E(z) - 1) / z
        return (_mp_E(p) - _mp_E(q)) / (p - q)


def _mp_ediv_re(p, q):
    return mpmath.re(_mp_ediv(p, q))


def _mp_ediv_im(p, q):
    return mpmath.im(_mp_ediv(p, q))


def _mp_depth(x, y, a, b):
    with mpmath.workdps(mpmath.mp.dps + 20):
        return 1 - (x / a) ** 2 - (y / b) ** 2


#: name -> mpmath implementation (a namespace for :func:`sympy.lambdify`)
MPMATH = {"Sinc": _mp_sinc, "Atan2c": _mp_atan2c, "EdivRe": _mp_ediv_re, "EdivIm": _mp_ediv_im,
          "EllipseDepth": _mp_depth}


# ---------------------------------------------------------------------------
# NumPy and C99 implementations, emitted into the generated code
# ---------------------------------------------------------------------------
_FACT = [1.0]
for _n in range(1, EDIV_TERMS + 3):
    _FACT.append(_FACT[-1] * _n)

NUMPY_RUNTIME = r'''
def _bs_sinc(z):
    """sin(z)/z, 1 at z = 0."""
    z = numpy.asarray(z, dtype=float)
    zero = z == 0
    with numpy.errstate(invalid="ignore", divide="ignore"):
        out = numpy.sin(z) / z
    return numpy.where(zero, 1.0, out)


def _bs_atan2c(p, n, d):
    """atan2(p n, d)/p, n/d at p = 0 (d > 0); series of atan(t)/t where |p n| < 1e-4 d."""
    p, n, d = numpy.broadcast_arrays(numpy.asarray(p, float), numpy.asarray(n, float),
                                     numpy.asarray(d, float))
    small = (d > 0) & (numpy.abs(p) * numpy.abs(n) < 1e-4 * d)
    with numpy.errstate(invalid="ignore", divide="ignore", under="ignore"):
        out = numpy.arctan2(p * n, d) / p
        r = n / d
        t = p * r
        t2 = t * t
        ser = r * (1.0 - t2 * (1.0 / 3.0 - t2 * (1.0 / 5.0 - t2 / 7.0)))
    return numpy.where(small, ser, out)


def _bs_ediv(p, q):
    """(Re, Im) of (E(p) - E(q))/(p - q), E(z) = (exp(iz) - 1)/(iz)."""
    p, q = numpy.broadcast_arrays(numpy.asarray(p, float), numpy.asarray(q, float))
    swap = numpy.abs(q) > numpy.abs(p)
    P = numpy.where(swap, q, p)
    Q = numpy.where(swap, p, q)
    with numpy.errstate(invalid="ignore", divide="ignore"):
        m = 0.5 * (P + Q)
        h = 0.5 * (P - Q)
        k = 0.5 * Q
        sh = _bs_sinc(h)
        sk = _bs_sinc(k)
        re = (numpy.cos(m) * sh - numpy.cos(k) * sk) / P
        im = (numpy.sin(m) * sh - numpy.sin(k) * sk) / P
    small = numpy.maximum(numpy.abs(p), numpy.abs(q)) < EDIV_SERIES
    if small.any():
        ps, qs = p[small], q[small]
        sre = numpy.zeros_like(ps)
        sim = numpy.zeros_like(ps)
        H = numpy.ones_like(ps)  # H_0
        pp = numpy.ones_like(ps)  # p^n
        for n in range(1, EDIV_TERMS + 1):
            if n > 1:
                pp = pp * ps
                H = pp + qs * H  # H_{n-1} = p^{n-1} + q H_{n-2}
            c = H / FACT[n + 1]
            r = n % 4  # i^n = 1, i, -1, -i for n = 0, 1, 2, 3 mod 4
            if r == 1:
                sim = sim + c
            elif r == 2:
                sre = sre - c
            elif r == 3:
                sim = sim - c
            else:
                sre = sre + c
        re = numpy.array(re, copy=True)
        im = numpy.array(im, copy=True)
        re[small], im[small] = sre, sim
    return re, im


def _bs_ediv_re(p, q):
    return _bs_ediv(p, q)[0]


def _bs_ediv_im(p, q):
    return _bs_ediv(p, q)[1]


def _bs_two_prod(a, b):
    """a*b = p + e exactly (Veltkamp splitting; no fma in NumPy)."""
    p = a * b
    c = 134217729.0 * a
    ah = c - (c - a)
    al = a - ah
    c = 134217729.0 * b
    bh = c - (c - b)
    bl = b - bh
    e = ((ah * bh - p) + ah * bl + al * bh) + al * bl
    return p, e


def _bs_two_sum(a, b):
    s = a + b
    bb = s - a
    e = (a - (s - bb)) + (b - bb)
    return s, e


def _bs_depth(x, y, a, b):
    """1 - x^2/a^2 - y^2/b^2 in double-double: relative accuracy near the ellipse."""
    x, y, a, b = numpy.broadcast_arrays(*(numpy.asarray(v, float) for v in (x, y, a, b)))
    A, Ae = _bs_two_prod(a, b)  # a b
    X, Xe = _bs_two_prod(x, b)  # x b
    Y, Ye = _bs_two_prod(y, a)  # y a
    # (ab)^2 - (xb)^2 - (ya)^2 = (ab - xb)(ab + xb) - (ya)^2, each factor in double-double
    d1, d1e = _bs_two_sum(A, -X)
    d1e = d1e + (Ae - Xe)
    s1, s1e = _bs_two_sum(A, X)
    s1e = s1e + (Ae + Xe)
    p1, p1e = _bs_two_prod(d1, s1)
    p1e = p1e + d1 * s1e + d1e * s1
    p2, p2e = _bs_two_prod(Y, Y)
    p2e = p2e + 2.0 * Y * Ye
    t, te = _bs_two_sum(p1, -p2)
    te = te + (p1e - p2e)
    return (t + te) / (A * A + 2.0 * A * Ae)
'''.replace("EDIV_TERMS", str(EDIV_TERMS)).replace("EDIV_SERIES", repr(EDIV_SERIES)).replace(
    "FACT[n + 1]", "_BS_FACT[n + 1]")
NUMPY_RUNTIME = "_BS_FACT = " + repr(_FACT) + "\n" + NUMPY_RUNTIME

C_RUNTIME = r'''
/* special functions: accurate at their removable singularities (brushsym.special) */
static inline double brushsym_sinc(double z)
{
    return z == 0.0 ? 1.0 : sin(z) / z;
}

static inline double brushsym_atan2c(double p, double n, double d)
{
    /* atan2(p n, d)/p, n/d at p = 0 (d > 0); series of atan(t)/t where |p n| < 1e-4 d */
    if (d > 0.0 && fabs(p) * fabs(n) < 1e-4 * d) {
        const double r = n / d, t = p * r, t2 = t * t;
        return r * (1.0 - t2 * (1.0 / 3.0 - t2 * (1.0 / 5.0 - t2 / 7.0)));
    }
    return atan2(p * n, d) / p;
}

static inline void brushsym_ediv(double p, double q, double *re, double *im)
{
    /* (E(p) - E(q))/(p - q), E(z) = (exp(iz) - 1)/(iz) */
    if (fmax(fabs(p), fabs(q)) < EDIV_SERIES) {
        static const double fact[] = FACT_LIST;
        double sre = 0.0, sim = 0.0, H = 1.0, pn = 1.0;
        int n;
        for (n = 1; n <= EDIV_TERMS; ++n) {
            double c;
            if (n > 1) {
                pn *= p;
                H = pn + q * H;
            }
            c = H / fact[n + 1];
            switch (n % 4) {
            case 1: sim += c; break;
            case 2: sre -= c; break;
            case 3: sim -= c; break;
            default: sre += c; break;
            }
        }
        *re = sre;
        *im = sim;
        return;
    } else {
        const double P = fabs(q) > fabs(p) ? q : p, Q = fabs(q) > fabs(p) ? p : q;
        const double m = 0.5 * (P + Q), h = 0.5 * (P - Q), k = 0.5 * Q;
        const double sh = brushsym_sinc(h), sk = brushsym_sinc(k);
        *re = (cos(m) * sh - cos(k) * sk) / P;
        *im = (sin(m) * sh - sin(k) * sk) / P;
    }
}

static inline double brushsym_ediv_re(double p, double q)
{
    double re, im;
    brushsym_ediv(p, q, &re, &im);
    return re;
}

static inline double brushsym_ediv_im(double p, double q)
{
    double re, im;
    brushsym_ediv(p, q, &re, &im);
    return im;
}

static inline void brushsym_two_prod(double a, double b, double *p, double *e)
{
    *p = a * b;
    *e = fma(a, b, -*p);
}

static inline void brushsym_two_sum(double a, double b, double *s, double *e)
{
    double bb;
    *s = a + b;
    bb = *s - a;
    *e = (a - (*s - bb)) + (b - bb);
}

static inline double brushsym_depth(double x, double y, double a, double b)
{
    /* 1 - x^2/a^2 - y^2/b^2 in double-double: relative accuracy near the ellipse */
    double A, Ae, X, Xe, Y, Ye, d1, d1e, s1, s1e, p1, p1e, p2, p2e, t, te;
    brushsym_two_prod(a, b, &A, &Ae);
    brushsym_two_prod(x, b, &X, &Xe);
    brushsym_two_prod(y, a, &Y, &Ye);
    brushsym_two_sum(A, -X, &d1, &d1e);
    d1e += Ae - Xe;
    brushsym_two_sum(A, X, &s1, &s1e);
    s1e += Ae + Xe;
    brushsym_two_prod(d1, s1, &p1, &p1e);
    p1e += d1 * s1e + d1e * s1;
    brushsym_two_prod(Y, Y, &p2, &p2e);
    p2e += 2.0 * Y * Ye;
    brushsym_two_sum(p1, -p2, &t, &te);
    te += p1e - p2e;
    return (t + te) / (A * A + 2.0 * A * Ae);
}
'''.replace("EDIV_TERMS", str(EDIV_TERMS)).replace("EDIV_SERIES", repr(EDIV_SERIES)).replace(
    "FACT_LIST", "{" + ", ".join(repr(f) for f in _FACT) + "}")

#: printed names of the special functions in each backend
NUMPY_NAMES = {"Sinc": "_bs_sinc", "Atan2c": "_bs_atan2c", "EdivRe": "_bs_ediv_re",
               "EdivIm": "_bs_ediv_im", "EllipseDepth": "_bs_depth"}
C_NAMES = {"Sinc": "brushsym_sinc", "Atan2c": "brushsym_atan2c", "EdivRe": "brushsym_ediv_re",
           "EdivIm": "brushsym_ediv_im", "EllipseDepth": "brushsym_depth"}
