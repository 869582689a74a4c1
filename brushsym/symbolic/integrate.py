"""Exact integration helpers for the patch integrals.

Over the elliptical patch the force integrands, once integrated in ``x``,
are polynomials in ``t = y/b`` and ``r = sqrt(1 - t^2)``.  SymPy's generic
``integrate`` handles such terms slowly; here every monomial is integrated
with the Beta integral

.. math:: \\int_{-1}^{1} t^m (1-t^2)^{p/2}\\,dt = \\frac{1 + (-1)^m}{2}\\,
          B\\!\\left(\\tfrac{m+1}{2}, \\tfrac{p}{2}+1\\right),

which is exact.  The results are validated against quadrature by the force
claims.
"""

import sympy as sp


def beta_moment(m, p):
    """:math:`\\int_{-1}^1 t^m (1-t^2)^{p/2} dt` for integers m >= 0, p >= 0."""
    if m % 2:
        return sp.Integer(0)
    A, B = sp.Rational(m + 1, 2), sp.Rational(p, 2) + 1
    return sp.gamma(A) * sp.gamma(B) / sp.gamma(A + B)


def _to_r(expr, t, r):
    return expr.replace(lambda z: z.is_Pow and sp.expand(z.base - (1 - t ** 2)) == 0,
                        lambda z: r ** (2 * z.exp))


def integrate_t_r(expr, t, r):
    """Integrate over ``t`` in [-1, 1] a polynomial in ``t`` and ``r``, where
    ``r`` stands for ``sqrt(1 - t^2)``."""
    poly = sp.Poly(sp.expand(expr), t, r)
    total = sp.Integer(0)
    for (m, p), c in poly.terms():
        total += c * beta_moment(m, p)
    return sp.simplify(total)


def integrate_ellipse(f, x, y, a, b):
    """Exact integral of ``f(x, y)`` over the ellipse x^2/a^2 + y^2/b^2 <= 1
    (Eq. 65), for ``f`` polynomial in x, y and sqrt(1 - y^2/b^2).

    With y = b t the patch is ``|x| <= a r``, ``r = sqrt(1 - t^2)``: the x integral is
    polynomial, the t integral a sum of Beta integrals."""
    t = sp.Dummy("t", real=True)
    r = sp.Dummy("r", positive=True)
    g = _to_r(sp.expand(f.subs(y, b * t)), t, r)
    if g.has(t) and any(p.is_Pow and p.base.has(t) and not p.exp.is_integer
                        for p in sp.preorder_traversal(g) if isinstance(p, sp.Basic)):
        raise ValueError("integrand is not polynomial in t and sqrt(1 - t^2)")
    inner = sp.integrate(sp.expand(g), (x, -a * r, a * r))
    return integrate_t_r(b * inner, t, r)
