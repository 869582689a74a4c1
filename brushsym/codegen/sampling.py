"""Seeded sample points of a kernel inside its declared domain, and its callbacks.

Every kernel spec declares where it may be sampled (:class:`brushsym.codegen.spec.Domain`):
per argument a range or the name of a sampler of :data:`SAMPLERS` (points inside the patch,
the travelled distance on both sides of the travelling edge, spins the exact theory admits,
...), and for each callback the name of a reference function of :data:`CALLBACKS`, given
several ways: for the NumPy evaluators (arrays), for the C callbacks (floats), as SymPy
expressions and as mpmath functions (the 50-digit references of
:mod:`brushsym.codegen.reference`).
Use::

    values = sample(spec, numpy.random.default_rng(seed))      # arg name -> array or float
    cbs = callbacks(spec, values)   # callback name -> Callbacks(numpy, scalar, sympy)
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import sympy as sp

from .spec import Domain


class DomainError(ValueError):
    """A kernel's declared domain is missing, names an unknown sampler or misses an argument."""


@dataclasses.dataclass
class Callbacks:
    """One reference callback in its three forms (see the module docstring)."""

    numpy: object
    scalar: object
    sympy: object
    mpmath: object = None


# ---------------------------------------------------------------------------
# samplers: each fills one or more arguments from the values drawn before it
# ---------------------------------------------------------------------------
def _x_leading(patch, y, a, b):
    return a * np.sqrt(1 - (y * y) / (b * b)) if patch == "ellipse" else a + 0 * y


def _inside(rng, n, v, dom):
    """(x, y) strictly inside the patch of semi-axes ``a``, ``b`` (0.999 of the way)."""
    a, b = v["a"], v["b"]
    if dom.patch == "rectangle":
        return {"x": a * rng.uniform(-0.999, 0.999, n), "y": b * rng.uniform(-0.999, 0.999, n)}
    if dom.patch == "ellipse":
        r, t = 0.999 * np.sqrt(rng.uniform(0, 1, n)), rng.uniform(0, 2 * np.pi, n)
        return {"x": a * r * np.cos(t), "y": b * r * np.sin(t)}
    raise DomainError(f"the sampler 'inside' needs the patch of the domain, got {dom.patch!r}")


def _travelling_edge(rng, n, v, dom):
    """``s`` on both sides of the travelling edge ``xi = s`` (``xi`` the distance of
    ``(x, y)`` from the leading edge): even points before it, odd points past it."""
    xi = _x_leading(dom.patch, v["y"], v["a"], v["b"]) - v["x"]
    s = np.where(np.arange(n) % 2 == 0, xi * rng.uniform(0.0, 0.95, n),
                 xi + rng.uniform(0.01, 1.5, n) * v["a"])
    return {"s": s}


def _xi(rng, n, v, dom):
    """``xi`` in ``[0, 2a]`` (a point of the one-dimensional patch, Eq. 49)."""
    return {"xi": 2 * v["a"] * rng.uniform(0.0, 1.0, n)}


def _subcritical_spin(rng, n, v, dom):
    """``|phi| < 0.95 phi_cr``, ``phi_cr = 2 mu q_z^* / (k a^2)`` (Eqs. 50, 52)."""
    pcr = 2 * v["mu"] * v["qz_star"] / (v["k"] * v["a"] ** 2)
    return {"phi": pcr * rng.uniform(-0.95, 0.95, n)}


def _camber_spin(rng, n, v, dom):
    """``chi_gamma`` in [0, 1] and ``phi`` with ``|phi_gamma| = |chi_gamma phi|`` below 0.9 of
    the bound of the exact theory: ``b |phi_gamma| < 1`` (54a/54b) and, on the ellipse,
    ``a^2 <= b (b + 1/|phi_gamma|)`` (Sect. 3.3); ``|phi| <= 12``."""
    a, b = np.broadcast_to(v["a"], (n,)), np.broadcast_to(v["b"], (n,))
    chi = rng.uniform(0.0, 1.0, n)
    bound = 1 / b
    if dom.patch == "ellipse":
        bound = np.where(a > b, np.minimum(bound, b / np.maximum(a * a - b * b, 1e-300)), bound)
    pg = 0.9 * bound * rng.uniform(-1.0, 1.0, n)
    phi = np.clip(pg / np.maximum(chi, 1e-3), -12.0, 12.0)
    return {"chi_gamma": chi, "phi": phi}


#: sampler name -> function ``(rng, n, values so far, domain) -> {arg name: array}``
SAMPLERS = {
    "inside": _inside,
    "travelling_edge": _travelling_edge,
    "xi": _xi,
    "subcritical_spin": _subcritical_spin,
    "camber_spin": _camber_spin,
}


# ---------------------------------------------------------------------------
# reference callbacks
# ---------------------------------------------------------------------------
C1, C2 = 0.0125, -0.0075  # amplitudes of the leading-edge initial condition (m per m)


def _leading_edge_ic(v, patch):
    """``u_t0(x, y)`` vanishing on the leading edge of the patch (Eq. 11), non-trivial inside."""
    a, b = float(v["a"]), float(v["b"])
    ar, br, c1, c2 = sp.Rational(a), sp.Rational(b), sp.Rational(C1), sp.Rational(C2)
    if patch == "rectangle":
        xl_np = xl_sc = lambda Y: a + 0 * Y  # noqa: E731
        xl_sp = lambda Y: ar  # noqa: E731
    else:
        xl_np = lambda Y: a * np.sqrt(1 - (Y * Y) / (b * b))  # noqa: E731
        xl_sc = lambda Y: a * math.sqrt(1 - (Y * Y) / (b * b))  # noqa: E731
        xl_sp = lambda Y: ar * sp.sqrt(1 - Y ** 2 / br ** 2)  # noqa: E731
    return Callbacks(
        numpy=lambda X, Y: (C1 * (xl_np(Y) - X) * (1 + Y / b), C2 * (xl_np(Y) - X) * (X + Y)),
        scalar=lambda X, Y: (C1 * (xl_sc(Y) - X) * (1 + Y / b), C2 * (xl_sc(Y) - X) * (X + Y)),
        sympy=lambda X, Y: (c1 * (xl_sp(Y) - X) * (1 + Y / br), c2 * (xl_sp(Y) - X) * (X + Y)),
        mpmath=lambda X, Y: _mp_leading_edge(X, Y, a, b, patch))


def _mp_leading_edge(X, Y, a, b, patch):
    import mpmath

    a, b = mpmath.mpf(a), mpmath.mpf(b)
    c1, c2 = mpmath.mpf(C1), mpmath.mpf(C2)
    xl = a if patch == "rectangle" else a * mpmath.sqrt(1 - Y * Y / (b * b))
    return (c1 * (xl - X) * (1 + Y / b), c2 * (xl - X) * (X + Y))


def _admissible_lateral_ic(v, patch):
    """``u_y0(z) = c0 mu q_z(z)/k cos(omega z)``, ``q_z`` the parabolic pressure of Eq. (49),
    ``c0 = 0.6``: within the friction bound (Eq. 48), non-trivial."""
    a, k, mu, qs = (float(v[n]) for n in ("a", "k", "mu", "qz_star"))
    c0, om = 0.6, 3.0 / a
    ar, kr, mur, qr = (sp.Rational(x) for x in (a, k, mu, qs))
    c0r, omr = sp.Rational(3, 5), 3 / ar
    return Callbacks(
        numpy=lambda z: (c0 * mu * qs / a ** 2 * z * (2 * a - z) / k * np.cos(om * z),),
        scalar=lambda z: (c0 * mu * qs / a ** 2 * z * (2 * a - z) / k * math.cos(om * z),),
        sympy=lambda z: (c0r * mur * qr / ar ** 2 * z * (2 * ar - z) / kr * sp.cos(omr * z),))


#: reference name -> function ``(values, patch) -> Callbacks`` (scalar parameters of ``values``)
CALLBACKS = {
    "leading_edge_ic": _leading_edge_ic,
    "admissible_lateral_ic": _admissible_lateral_ic,
}


# ---------------------------------------------------------------------------
def domain_of(spec) -> Domain:
    """The declared domain of ``spec``, checked: every argument drawn by exactly one entry, every
    sampler and callback reference known, every callback given a reference."""
    dom = spec.domain
    if dom is None:
        raise DomainError(f"kernel {spec.name}: no sampling domain declared (KernelSpec.domain)")
    names = [a.name for a in spec.args]
    given = [n for n, _ in dom.ranges]
    if sorted(given) != sorted(names):
        raise DomainError(f"kernel {spec.name}: the domain draws {sorted(given)}, the arguments are "
                          f"{sorted(names)}")
    for n, r in dom.ranges:
        if isinstance(r, str):
            if r not in SAMPLERS:
                raise DomainError(f"kernel {spec.name}: argument {n}: unknown sampler {r!r}")
        elif not (isinstance(r, tuple) and len(r) in (2, 3) and r[0] < r[1]):
            raise DomainError(f"kernel {spec.name}: argument {n}: not a range (lo, hi[, 'scalar']): {r!r}")
    refs = dict(dom.callbacks)
    for cb in spec.callbacks:
        if refs.get(cb.name) not in CALLBACKS:
            raise DomainError(f"kernel {spec.name}: callback {cb.name} has no reference function")
    return dom


def sample(spec, rng, n=None) -> dict:
    """Seeded values of every argument of ``spec`` inside its domain (arg name -> array of
    ``n`` points, default the domain's ``points``; a range ``(lo, hi, "scalar")`` gives one
    float for all the points)."""
    dom = domain_of(spec)
    n = dom.points if n is None else n
    v: dict = {}
    for name, r in dom.ranges:
        if name in v:
            continue
        if isinstance(r, str):
            v.update(SAMPLERS[r](rng, n, v, dom))
        elif len(r) == 3:
            v[name] = float(rng.uniform(r[0], r[1]))
        else:
            v[name] = rng.uniform(r[0], r[1], n)
    return v


def callbacks(spec, values) -> dict:
    """Callback name -> :class:`Callbacks` of ``spec`` at the scalar parameters of ``values``."""
    dom = domain_of(spec)
    refs = dict(dom.callbacks)
    return {cb.name: CALLBACKS[refs[cb.name]](values, dom.patch) for cb in spec.callbacks}
