"""Fixed-order Gauss-Legendre quadrature drivers of generated density kernels.

Some results are integrals with no closed form (the forces of the exact
theory).  Their derivation writes the integrand as a kernel on the square
``[-1, 1]^2`` (a *density* kernel: its first two arguments are the node
coordinates, the rest the parameters; every weight and change of variables is
part of its verified expression).  A :class:`QuadratureSpec`, declared next to
the claim with :func:`quadrature`, names that kernel and an order ``m``; this
module prints, into the same generated files, a driver

    ``name(params...) = sum_{i,j} w_i v_j density(t_i, s_j, params...)``

with the ``m`` Gauss-Legendre nodes ``t_i`` and weights ``w_i`` (and ``p``
nodes ``s_j``, weights ``v_j`` in the second variable, ``p = m`` unless given)
computed by mpmath at 40 digits and printed as double literals.

NumPy: the driver validates every point by evaluating the density at the
first node (its conditions and error messages are the density kernel's, with
the index of the point), then sums over the nodes in chunks of points.
C: ``int brushsym_<name>(size_t n, const double *param..., double *out...,
brushsym_error *err)``; the conditions are checked by evaluating the density at
the first node on chunks of 64 points (so when different points
violate different conditions, the one reported is the first violated in the
first chunk holding a violation), then each point sums the density over the
``m * p`` nodes.

The drivers are printed by each backend (``quadrature.py`` of
:mod:`brushsym.codegen.backends.numpy` and :mod:`brushsym.codegen.backends.c`) with the
kernels, into the same files.
"""

from __future__ import annotations

import dataclasses

import mpmath



@dataclasses.dataclass
class QuadratureSpec:
    name: str
    density: str  # the density kernel
    order: int  # nodes in the first variable
    doc: str
    claim_id: str
    order_second: int | None = None  # nodes in the second variable (default: order)
    #: output name -> what the driver returns (the density's outputs are integrands)
    output_docs: dict | None = None

    @property
    def orders(self):
        return self.order, self.order if self.order_second is None else self.order_second

    @property
    def rule_text(self):
        m, n = self.orders
        return f"{m} x {n}"


#: name -> QuadratureSpec, filled by :func:`quadrature`
QUADRATURES: dict = {}


def quadrature(name, *, density, order, claim, doc, outputs=None):
    """Register a driver ``name`` summing kernel ``density`` on the ``order x order`` rule, or
    with ``order = (m, n)`` on the rule of m nodes in the first variable and n in the second;
    ``outputs`` maps each output of the density to the description of the driver's (the
    integrated quantity), which its docs and error messages use."""
    if name in QUADRATURES:
        raise ValueError(f"quadrature {name!r} registered twice")
    m, n = (order, None) if isinstance(order, int) else order
    QUADRATURES[name] = QuadratureSpec(name, density, m, doc, claim, n, dict(outputs) if outputs else None)
    return QUADRATURES[name]


def driver_outputs(q, dk):
    """The outputs of driver ``q`` of density kernel ``dk``: the density's, described as
    ``q.output_docs`` says (an integral, not the integrand)."""
    docs = q.output_docs or {}
    unknown = set(docs) - {o.name for o in dk.outputs}
    if unknown:
        raise ValueError(f"quadrature {q.name}: no output {sorted(unknown)} in {dk.name}")
    return [dataclasses.replace(o, doc=docs.get(o.name, o.doc)) for o in dk.outputs]


def gauss_legendre(order, dps=40):
    """Nodes and weights of the ``order``-point Gauss-Legendre rule on [-1, 1] (mpmath)."""
    with mpmath.workdps(dps):
        xs, ws = [], []
        for i in range(1, order + 1):
            z = mpmath.cos(mpmath.pi * (i - mpmath.mpf(1) / 4) / (order + mpmath.mpf(1) / 2))
            for _ in range(100):
                p0, p1 = mpmath.mpf(1), z
                for n in range(2, order + 1):
                    p0, p1 = p1, ((2 * n - 1) * z * p1 - (n - 1) * p0) / n
                dp = order * (z * p1 - p0) / (z * z - 1)
                dz = p1 / dp
                z -= dz
                if abs(dz) < mpmath.mpf(10) ** (-dps + 2):
                    break
            p0, p1 = mpmath.mpf(1), z
            for n in range(2, order + 1):
                p0, p1 = p1, ((2 * n - 1) * z * p1 - (n - 1) * p0) / n
            dp = order * (z * p1 - p0) / (z * z - 1)
            xs.append(z)
            ws.append(2 / ((1 - z * z) * dp * dp))
        return xs[::-1], ws[::-1]


def rule_name(orders) -> str:
    """The name of the ``m x n`` rule in the generated code: ``gauss_legendre_<m>x<n>``."""
    return f"gauss_legendre_{orders[0]}x{orders[1]}"


def rules(kernels):
    """``(orders, nodes)`` of every rule the active drivers use, once each (in order of
    ``orders``); ``nodes``: ``(t_i, s_j, w_i v_j)`` for i, j over the rule."""
    out = []
    for orders in sorted({q.orders for q, _ in active(kernels)}):
        m, n = orders
        xs, ws = gauss_legendre(m)
        ys, vs = (xs, ws) if n == m else gauss_legendre(n)
        out.append((orders, [(xs[i], ys[j], ws[i] * vs[j]) for i in range(m) for j in range(n)]))
    return out


def _result_class(name):
    return "".join(p.capitalize() for p in name.split("_")) + "Result"


def active(kernels):
    """The registered drivers whose density kernel is among ``kernels`` (name order)."""
    names = {k.name: k for k in kernels}
    return [(q, names[q.density]) for _, q in sorted(QUADRATURES.items()) if q.density in names]


def _params(dk):
    return dk.args[2:]


def __getattr__(name):
    """The printers of the drivers, now in the backends (old names kept)."""
    if name == "render_numpy":
        from .backends.numpy.quadrature import render_numpy
        return render_numpy
    if name == "render_c":
        from .backends.c.quadrature import render_c
        return render_c
    if name == "C_CHUNK":
        from .backends.c.quadrature import C_CHUNK
        return C_CHUNK
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
