"""Fixed-order Gauss-Legendre quadrature drivers of generated density kernels.

Some results are integrals with no closed form (the forces of the exact theory).  Their
derivation writes the integrand as a kernel on the square ``[-1, 1]^2`` (a *density* kernel:
its first two arguments are the node coordinates, the rest the parameters; every weight and
change of variables is part of its verified expression).  :func:`quadrature`, called next to
the claim, registers in the one kernel registry a kernel whose spec has a
:class:`~brushsym.codegen.spec.GaussLegendre` driver naming that density and an order; each
backend prints it, with the other kernels, as

    ``name(params...) = sum_{i,j} w_i v_j density(t_i, s_j, params...)``

on the nodes ``t_i``, ``s_j`` and weights ``w_i``, ``v_j`` of the rule (computed by mpmath
at 40 digits, printed as double literals; one table per rule, one generic driver per
backend: ``quadrature.py`` of :mod:`brushsym.codegen.backends.numpy` and
:mod:`brushsym.codegen.backends.c`).  The driver checks the density's conditions on every
point (by evaluating it at the first node) and reports them with the index of the point.
"""

from __future__ import annotations

import dataclasses
import warnings
from collections.abc import Mapping

import mpmath

from .spec import GaussLegendre, KernelSpec, Output


def _params(dk):
    """The parameters of density kernel (or spec) ``dk``: its arguments after the two nodes."""
    return dk.args[2:]


def driver_spec(density_spec, driver, *, doc, outputs=None, domain=None) -> KernelSpec:
    """The spec of the quadrature ``driver`` of ``density_spec``: the density's parameters as
    arguments, its outputs described as ``outputs`` says (output name -> the integrated
    quantity), its conditions that do not involve the nodes."""
    docs = dict(outputs or {})
    unknown = set(docs) - {o.name for o in density_spec.outputs}
    if unknown:
        raise ValueError(f"quadrature of {driver.density}: no output {sorted(unknown)}")
    nodes = {a.symbol for a in density_spec.args[:2]}
    return KernelSpec(
        doc=doc, args=list(_params(density_spec)),
        outputs=[Output(o.name, None, docs.get(o.name, o.doc), o.unit) for o in density_spec.outputs],
        conditions=[c for c in density_spec.conditions if not (c.expr.free_symbols & nodes)],
        driver=driver, domain=domain)


def quadrature(name, *, density, order, claim, doc, outputs=None, domain=None):
    """Register kernel ``name``, the Gauss-Legendre quadrature of kernel ``density`` on the
    ``order x order`` rule, or with ``order = (m, n)`` on the rule of m nodes in the first
    variable and n in the second; ``outputs`` maps each output of the density to the
    description of the driver's (the integrated quantity), which its docs and error messages
    use; ``domain``: where the tests sample it (:class:`~brushsym.codegen.spec.Domain`)."""
    from brushsym.verification.claims import REGISTRY

    m, n = (order, order) if isinstance(order, int) else order
    driver = GaussLegendre(density, (int(m), int(n)))

    def build():
        _, density_fn = REGISTRY.kernels[density]
        return driver_spec(density_fn(), driver, doc=doc, outputs=outputs, domain=domain)

    build.driver = driver
    REGISTRY.kernel(name, claim=claim)(build)
    return driver


@dataclasses.dataclass
class DriverKernel:
    """A quadrature driver as :func:`brushsym.codegen.generate.load_kernels` gives it to the
    backends, beside the lowered kernels (:class:`brushsym.codegen.ir.Kernel`): nothing to
    lower, the density kernel is lowered on its own."""

    spec: KernelSpec
    name: str
    claim_id: str | None
    module: str | None

    @property
    def driver(self):
        return self.spec.driver

    @property
    def density(self):
        return self.spec.driver.density

    @property
    def orders(self):
        return self.spec.driver.orders

    @property
    def rule_text(self):
        return self.spec.driver.rule_text

    @property
    def doc(self):
        return self.spec.doc

    @property
    def args(self):
        return self.spec.args

    @property
    def outputs(self):
        return self.spec.outputs

    callbacks = ()
    exprs = ()


def is_driver(kernel) -> bool:
    """Whether a kernel (spec or lowered) is a quadrature driver."""
    spec = getattr(kernel, "spec", kernel)
    return getattr(spec, "driver", None) is not None


def plain(kernels):
    """The kernels that are not drivers (those the printers print expression by expression)."""
    return [k for k in kernels if not is_driver(k)]


def driver_outputs(q, dk):
    """The outputs of driver ``q`` (a driver kernel, spec or :data:`QUADRATURES` entry) of
    density kernel ``dk``: the density's, described as integrals, not integrands."""
    outs = list(q.outputs)
    if [o.name for o in outs] != [o.name for o in dk.outputs]:
        raise ValueError(f"quadrature {q.name}: its outputs are not those of {dk.name}")
    return outs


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
    """``(driver, density kernel)`` of every driver among ``kernels`` (name order); a driver
    whose density kernel is not among them is an error."""
    names = {k.name: k for k in kernels}
    out = []
    for q in sorted((k for k in kernels if is_driver(k)), key=lambda k: k.name):
        if q.density not in names:
            raise ValueError(f"quadrature {q.name}: its density kernel {q.density} is not generated")
        out.append((q, names[q.density]))
    return out


@dataclasses.dataclass(frozen=True)
class QuadratureSpec:
    """A driver as the deprecated :data:`QUADRATURES` view shows it."""

    name: str
    density: str
    orders: tuple
    doc: str
    claim_id: str
    outputs: tuple

    @property
    def rule_text(self):
        return f"{self.orders[0]} x {self.orders[1]}"


class _QuadraturesView(Mapping):
    """Deprecated read-only view: driver name -> :class:`QuadratureSpec`, read from the kernel
    registry (the drivers are kernels of it, with a ``driver``)."""

    def _items(self):
        from brushsym.verification.claims import REGISTRY

        REGISTRY.load()
        out = {}
        for name in sorted(REGISTRY.kernels):
            claim_id, fn = REGISTRY.kernels[name]
            if getattr(fn, "driver", None) is None:
                continue
            spec = fn()
            out[name] = QuadratureSpec(name, spec.driver.density, spec.driver.orders, spec.doc,
                                       claim_id, tuple(spec.outputs))
        return out

    def __getitem__(self, key):
        return self._items()[key]

    def __iter__(self):
        return iter(self._items())

    def __len__(self):
        return len(self._items())


_VIEW = _QuadraturesView()


def __getattr__(name):
    """The deprecated names: :data:`QUADRATURES` (a read-only view of the drivers of the kernel
    registry) and the printers of the drivers, now in the backends."""
    if name == "QUADRATURES":
        warnings.warn("brushsym.codegen.quadrature.QUADRATURES is deprecated: the drivers are "
                      "kernels of the registry (KernelSpec.driver)", DeprecationWarning, stacklevel=2)
        return _VIEW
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
