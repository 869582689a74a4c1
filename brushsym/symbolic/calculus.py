"""Exact rewrites of expressions holding unevaluated integrals.

SymPy differentiates an :class:`~sympy.Integral` with variable limits by the
Leibniz rule, but it does not merge a linear combination of integrals over the
same range into one integral, nor move factors independent of the variable of
integration inside.  The residuals of the integral solution (17) of the
characteristic system (16) are such combinations; :func:`merge_integrals`
writes them as a single integral per range whose integrand can then be
simplified.  Both rewrites are identities (linearity of the integral), so a
residual that becomes zero after them is exactly zero.

:func:`integrals_to_antiderivative` replaces the integrals of the spins in the
transition matrices (18) by differences of an antiderivative (fundamental
theorem of calculus), which makes the composition property provable.
"""

from __future__ import annotations

import sympy as sp


def _split(term):
    """``(coefficient, Integral)`` when ``term`` is a product with exactly one
    single-variable Integral factor whose variable the coefficient does not hold."""
    factors = sp.Mul.make_args(term)
    ints = [f for f in factors if isinstance(f, sp.Integral)]
    if len(ints) != 1 or len(ints[0].limits) != 1:
        return None
    integral = ints[0]
    var = integral.limits[0][0]
    coeff = sp.Mul(*[f for f in factors if f is not integral])
    if var in coeff.free_symbols:
        return None
    return coeff, integral


def merge_integrals(expr, simplify_integrand=None):
    """``expr`` with the integrals over the same range merged into one.

    Every term ``c * Integral(f, (t, lo, hi))`` (``c`` free of ``t``) of the
    expanded expression is collected by ``(lo, hi)``: the terms become
    ``Integral(sum c_k f_k(t), (t, lo, hi))`` with a common dummy variable, and
    the integrand is simplified (``simplify_integrand``, default
    :func:`sympy.trigsimp` of the expanded integrand).  An integral whose
    integrand reduces to 0 vanishes.
    """
    simplify_integrand = simplify_integrand or (lambda e: sp.trigsimp(sp.expand(e)))
    expr = sp.expand(expr)
    groups, rest = {}, []
    for term in sp.Add.make_args(expr):
        split = _split(term)
        if split is None:
            rest.append(term)
            continue
        coeff, integral = split
        var, lo, hi = integral.limits[0]
        groups.setdefault((lo, hi), []).append((coeff, integral.function, var))
    out = sp.Add(*rest)
    for (lo, hi), members in groups.items():
        t = sp.Dummy("t", real=True)
        integrand = sp.Add(*[c * f.subs(v, t) for c, f, v in members])
        integrand = simplify_integrand(integrand)
        if integrand != 0:
            out += sp.Integral(integrand, (t, lo, hi))
    return out


def integrals_to_antiderivative(expr, func, antiderivative):
    """Replace ``Integral(func(t + c), (t, lo, hi))`` by ``G(hi + c) - G(lo + c)``
    for the antiderivative ``G`` of ``func`` (the fundamental theorem of
    calculus; ``antiderivative`` is an undefined function standing for ``G``)."""

    def repl(integral):
        if not isinstance(integral, sp.Integral) or len(integral.limits) != 1:
            return integral
        var, lo, hi = integral.limits[0]
        f = integral.function
        if isinstance(f, sp.core.function.AppliedUndef) and f.func == func and len(f.args) == 1:
            shift = sp.expand(f.args[0] - var)
            if var not in shift.free_symbols:
                return antiderivative(hi + shift) - antiderivative(lo + shift)
        return integral

    return expr.replace(lambda e: isinstance(e, sp.Integral), repl)


def _is_opaque(e):
    return isinstance(e, (sp.core.function.AppliedUndef, sp.Subs, sp.Derivative))


def trig_reduce(expr):
    """Decide trigonometric polynomial identities: expand sines and cosines of
    sums and multiples (:func:`sympy.expand_trig`), replace every remaining
    ``sin(t)``, ``cos(t)`` by symbols ``S_t``, ``C_t`` and reduce the numerator
    of the resulting rational function modulo ``S_t**2 + C_t**2 - 1`` (one
    relation per angle; relations in distinct variables form a Groebner basis,
    so the remainder is canonical).  The result is 0 iff the input vanishes
    identically as a function of the angles.

    Applications of undefined functions (and their derivatives, ``Subs``) are
    kept opaque: their arguments are brought to the same canonical form first,
    so that two applications to equal arguments written differently are
    recognised as the same.
    """
    e = sp.expand_trig(sp.sympify(expr))
    angles = []
    for a_ in sorted(e.atoms(sp.sin, sp.cos), key=sp.default_sort_key):
        if a_.args[0] not in angles:
            angles.append(a_.args[0])
    rep, rels, gens = {}, [], []
    for i, th in enumerate(angles):
        S_, C_ = sp.Dummy(f"S{i}"), sp.Dummy(f"C{i}")
        rep[sp.sin(th)], rep[sp.cos(th)] = S_, C_
        rels.append(S_ ** 2 + C_ ** 2 - 1)
        gens += [S_, C_]
    back = {v: k for k, v in rep.items()}

    def canon(sub):
        """Canonical form of ``sub`` (sines and cosines replaced)."""
        masks = {}

        def mask(node):
            key = node.func(*[canon_arg(a) for a in node.args])
            if key not in masks:
                masks[key] = sp.Dummy("F")
            return masks[key]

        sub = sub.replace(_is_opaque, mask) if sub.has(*[sp.core.function.AppliedUndef,
                                                          sp.Subs, sp.Derivative]) else sub
        num, den = sp.fraction(sp.cancel(sp.together(sub)))
        if num != 0 and gens and num.has(*gens):
            _, num = sp.reduced(sp.expand(num), rels, *gens)
            # a factor common to the reduced numerator and the denominator
            num, den = sp.fraction(sp.cancel(num / den))
        out = num / den
        return out.xreplace({v: k for k, v in masks.items()})

    def canon_arg(a_):
        if isinstance(a_, sp.Tuple):
            return sp.Tuple(*[canon_arg(b_) for b_ in a_])
        if a_.is_Atom:
            return a_
        return canon(a_)

    r = canon(e.xreplace(rep))
    return sp.S.Zero if r == 0 else r.xreplace(back)
