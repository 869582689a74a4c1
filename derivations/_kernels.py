"""Where the generated kernels are sampled by the tests (their
:class:`brushsym.codegen.spec.Domain`): the ranges of the paper's figures, points inside
the patch, spins the exact theory admits, initial conditions within its hypotheses.  Codegen
plumbing, kept out of the narrative of the derivations that declare the kernels."""

from __future__ import annotations

from brushsym.codegen.spec import Domain

SLIPS = {"sigma_x": (-0.3, 0.3), "sigma_y": (-0.3, 0.3)}
#: one patch for all the points (the initial condition depends on its semi-axes)
SEMI_AXES = {"a": (0.05, 0.15, "scalar"), "b": (0.03, 0.10, "scalar")}
#: a patch per point
SEMI_AXES_EACH = {"a": (0.05, 0.15), "b": (0.03, 0.10)}
STIFFNESS = (1e6, 1e8)
#: the accuracy stated for the evaluators of the exact theory (normwise, relative)
EXACT_TOL = 1e-12
#: the density of the exact forces pointwise (measured up to about 1e-11 at nodes where
#: b |phi_gamma| nears 0.9; the driver's sum is within EXACT_TOL)
DENSITY_TOL = 1e-10


def classic_u(patch, transient=False):
    """The deflection of the classic theory: points inside the patch, and for the transient
    one ``s`` on both sides of the travelling edge with an initial condition vanishing on the
    leading edge."""
    r = {**SEMI_AXES, "x": "inside", "y": "inside", **SLIPS, "phi": (-8.0, 8.0)}
    if not transient:
        return Domain.of(r, patch=patch, points=24, batches=2)
    return Domain.of({**r, "s": "travelling_edge"}, patch=patch,
                     callbacks={"ic": "leading_edge_ic"}, points=24, batches=2)


def classic_forces(patch):
    return Domain.of({**SLIPS, "phi": (-8.0, 8.0), "k": STIFFNESS, **SEMI_AXES_EACH},
                     patch=patch, points=24, batches=2)


def exact_u(patch, transient=False, points=8):
    """The deflection of the exact theory: points inside the patch, ``(chi_gamma, phi)`` within
    the bounds of Sect. 3.3."""
    r = {**SEMI_AXES, "x": "inside", "y": "inside", **SLIPS, "chi_gamma": "camber_spin",
         "phi": "camber_spin"}
    if not transient:
        return Domain.of(r, patch=patch, points=points, reference="mpmath", rel_tol=EXACT_TOL)
    return Domain.of({**r, "s": "travelling_edge"}, patch=patch,
                     callbacks={"ic": "leading_edge_ic"}, points=points, reference="mpmath",
                     rel_tol=EXACT_TOL)


def exact_forces(patch, density=False):
    """The forces of the exact theory: the density at a few nodes of [-1, 1]^2, the driver (a
    sum of the density over 384 nodes at 50 digits, some ten seconds) at one point."""
    r = {**SLIPS, "k": STIFFNESS, **SEMI_AXES_EACH, "chi_gamma": "camber_spin", "phi": "camber_spin"}
    if density:
        return Domain.of({"nu": (-1.0, 1.0), "tau": (-1.0, 1.0), **r}, patch=patch, points=4,
                         reference="mpmath", rel_tol=DENSITY_TOL)
    return Domain.of(r, patch=patch, points=1, rel_tol=EXACT_TOL)


SLIDING_INDICATOR = Domain.of({"ux": (-0.02, 0.02), "uy": (-0.02, 0.02), "qz": (0.0, 1e6),
                               "k": STIFFNESS, "mu": (0.3, 1.2)}, points=24)


def sliding_u(case):
    """The one-dimensional sliding solutions (Sect. 4.2): xi in [0, 2a], sub-critical spin, an
    initial condition within the friction bound (48)."""
    r = {"a": (0.05, 0.15, "scalar"), "k": (1e7, 1e8, "scalar"), "mu": (0.5, 1.2, "scalar"),
         "qz_star": (1e5, 1e6, "scalar"), "xi": "xi", "s": (0.0, 0.3)}
    if case != "spin":
        r["sigma_y"] = (-0.2, 0.2)
    if case != "lateral":
        r["phi"] = "subcritical_spin"
    return Domain.of(r, callbacks={"ic": "admissible_lateral_ic"}, points=24)
