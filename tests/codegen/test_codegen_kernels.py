"""Every generated kernel of the registry, in both backends, against its 50-digit reference.

The points are drawn inside the sampling domain each kernel's spec declares
(:class:`brushsym.codegen.spec.Domain`, :mod:`brushsym.codegen.sampling`), seeded; the
reference is the kernel's SymPy expressions evaluated by mpmath at 50 digits
(:mod:`brushsym.codegen.reference`; for a quadrature driver, its density summed on the rule at
50 digits).  A kernel without a domain fails.  NumPy: normwise relative error below the
domain's ``rel_tol`` per output (``REL_TOL`` = 1e-13 unless declared: 1e-12 for the exact
theory, as stated for it, 1e-10 for the density of its forces pointwise), no floating-point
warning; C (the session's single build): within ``C_VS_NUMPY`` (1e-14) of NumPy and within
``rel_tol`` of the reference.
"""

from __future__ import annotations

import dataclasses
import warnings

import numpy as np
import pytest
import sympy as sp

from brushsym.codegen import sampling
from brushsym.codegen.cbuild import CLibrary, compile_library
from brushsym.codegen.reference import driver_reference, mp_reference_values, reference_values
from brushsym.codegen.spec import Arg, Domain, KernelSpec, Output
from brushsym.numeric import brushsym_numeric as bn
from brushsym.verification.claims import REGISTRY

REL_TOL = 1e-13  # normwise, double vs 50-digit reference (both backends)
C_VS_NUMPY = 1e-14
SEED = 20220165
NAMES = sorted(REGISTRY.load().kernels)


@pytest.fixture(scope="module")
def specs():
    return {s.name: s for s in REGISTRY.kernel_specs()}


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    return CLibrary(compile_library(tmp_path_factory.mktemp("clib")))


def normwise_error(num, ref):
    num, ref = np.atleast_2d(num), np.atleast_2d(ref)
    return max(np.linalg.norm(u - r) / np.linalg.norm(r) for u, r in zip(num, ref))


def reference(spec, specs, v, cbs):
    dom = spec.domain
    if spec.driver is not None:
        return driver_reference(spec, specs[spec.driver.density], v)
    if dom.reference == "mpmath":
        return mp_reference_values(spec, v, {n: c.mpmath for n, c in cbs.items()})
    return reference_values(spec, v, {n: c.sympy for n, c in cbs.items()}, dps=50)


def c_callbacks(lib, spec, cbs):
    return [lib.callback(cbs[cb.name].scalar, nparams=len(cb.params), nresults=len(cb.functions))
            for cb in spec.callbacks]


def test_the_default_tolerance_is_the_stated_one():
    assert Domain.of({}).rel_tol == REL_TOL


def test_every_kernel_of_the_registry_is_sampled():
    """The parametrised test below runs over the registry itself, drivers included."""
    assert "exact_forces_rectangle" in NAMES and "classic_u_rectangle" in NAMES
    assert set(NAMES) == set(bn.KERNELS)


@pytest.mark.parametrize("name", NAMES)
def test_kernel_matches_its_50_digit_reference_in_both_backends(specs, lib, name):
    spec = specs[name]
    dom = sampling.domain_of(spec)  # fails (DomainError) for a kernel without a domain
    rng = np.random.default_rng([SEED, NAMES.index(name)])
    for _ in range(dom.batches):
        v = sampling.sample(spec, rng)
        cbs = sampling.callbacks(spec, v)
        args = [v[a.name] for a in spec.args]
        ref = reference(spec, specs, v, cbs)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            num = np.array(getattr(bn, name)(*args, *(cbs[cb.name].numpy for cb in spec.callbacks)))
        assert num.shape == ref.shape
        assert normwise_error(num, ref) < dom.rel_tol, name
        c = np.array(lib.call(name, *args, callbacks=c_callbacks(lib, spec, cbs)))
        assert normwise_error(c, num) < C_VS_NUMPY, name
        assert normwise_error(c, ref) < dom.rel_tol, name


def test_the_comparison_sees_a_wrong_kernel(specs):
    """The same comparison fails for a kernel off by 1e-11 relative (a deliberately wrong
    reference), so the test above can fail."""
    spec = specs["classic_forces_rectangle"]
    wrong = dataclasses.replace(spec, outputs=[dataclasses.replace(o, expr=o.expr * (1 + sp.Rational(1, 10**11)))
                                               for o in spec.outputs])
    v = sampling.sample(spec, np.random.default_rng(SEED))
    num = np.array(bn.classic_forces_rectangle(*(v[a.name] for a in spec.args)))
    assert normwise_error(num, reference_values(spec, v)) < REL_TOL
    assert normwise_error(num, reference_values(wrong, v)) > REL_TOL


def _toy(domain):
    x = sp.Symbol("x", real=True)
    return KernelSpec(doc="toy", args=[Arg(x, "x", "x", "-")], outputs=[Output("y", x, "y", "-")],
                      conditions=[], name="toy", domain=domain)


@pytest.mark.parametrize("domain,text", [
    (None, "no sampling domain declared"),
    (Domain.of({}), "the domain draws []"),
    (Domain.of({"x": "nowhere"}), "unknown sampler 'nowhere'"),
    (Domain.of({"x": (1.0, 0.0)}), "not a range"),
])
def test_a_kernel_without_a_valid_domain_fails(domain, text):
    with pytest.raises(sampling.DomainError, match=text.replace("[", r"\[").replace("]", r"\]")):
        sampling.sample(_toy(domain), np.random.default_rng(0))


def test_a_callback_without_a_reference_fails(specs):
    spec = specs["classic_u_rectangle"]
    bad = dataclasses.replace(spec, domain=dataclasses.replace(spec.domain, callbacks=()))
    with pytest.raises(sampling.DomainError, match="callback ic has no reference function"):
        sampling.domain_of(bad)


@pytest.mark.parametrize("name", ["classic_u_rectangle", "classic_u_ellipse"])
def test_the_travelling_edge_sampler_hits_both_sides(specs, name):
    spec = specs[name]
    v = sampling.sample(spec, np.random.default_rng(SEED))
    xl = v["a"] * np.sqrt(1 - v["y"] ** 2 / v["b"] ** 2) if name.endswith("ellipse") else v["a"]
    xi = xl - v["x"]
    assert np.any(xi < v["s"]) and np.any(xi >= v["s"])


def test_plain_import_of_the_generated_module():
    from brushsym import numeric
    from brushsym.numeric import brushsym_numeric

    assert numeric.classic_u_steady_rectangle is brushsym_numeric.classic_u_steady_rectangle
    assert numeric.exact_forces_rectangle is brushsym_numeric.exact_forces_rectangle
    assert numeric.KERNELS is brushsym_numeric.KERNELS
    assert set(numeric.__all__) == set(brushsym_numeric.__all__)
    assert not hasattr(numeric, "_prepare")  # the module's private helpers stay private


def test_the_drivers_are_kernels_of_the_one_registry(specs):
    from brushsym.codegen import generate
    from brushsym.codegen.quadrature import DriverKernel, active

    drivers = [s for s in specs.values() if s.driver is not None]
    assert {d.name for d in drivers} == {"exact_forces_rectangle", "exact_forces_ellipse"}
    for d in drivers:
        density = specs[d.driver.density]
        assert [a.name for a in d.args] == [a.name for a in density.args[2:]]
        assert [o.name for o in d.outputs] == [o.name for o in density.outputs]
        assert all(o.expr is None for o in d.outputs)
        assert "integrand" not in " ".join(o.doc for o in d.outputs)
        assert not any(c.expr.free_symbols & {a.symbol for a in density.args[:2]} for c in d.conditions)
    (k,) = generate.load_kernels(specs=[drivers[0]])  # nothing to lower
    assert isinstance(k, DriverKernel) and k.orders == drivers[0].driver.orders
    with pytest.raises(ValueError, match="its density kernel .* is not generated"):
        active([k])


def test_the_deprecated_quadratures_view_reads_the_registry(specs):
    from brushsym.codegen import quadrature

    with pytest.warns(DeprecationWarning, match="QUADRATURES is deprecated"):
        view = quadrature.QUADRATURES
    drivers = {s.name: s for s in specs.values() if s.driver is not None}
    items = sorted(view.items())  # the expression the documentation's kernels directive uses
    assert [n for n, _ in items] == sorted(drivers)
    for name, q in items:
        density = specs[q.density]
        assert q.orders == drivers[name].driver.orders and q.claim_id == drivers[name].claim_id
        assert quadrature._params(density) == density.args[2:]
        assert [o.doc for o in quadrature.driver_outputs(q, density)] == [o.doc for o in drivers[name].outputs]
    with pytest.raises(TypeError):
        view["x"] = 1
    for name, q in ((s.name, s) for s in specs.values() if s.driver is not None):  # the registry itself
        density = specs[q.density]
        assert q.orders == view[name].orders and q.claim_id == view[name].claim_id
        assert quadrature.driver_outputs(q, density) == list(view[name].outputs)
    assert specs["classic_u_rectangle"].density is None and specs["classic_u_rectangle"].orders is None
