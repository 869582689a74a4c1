"""Numerical solvers that do not use the closed forms of the paper.

* :mod:`brushsym.solvers.characteristics` integrates the characteristic ODEs
  (16) of the transport PDEs (15) and (39) backward to the leading edge or to
  the initial condition and forward again (exact and classic theory).
* :mod:`brushsym.solvers.mp_reference` integrates the same characteristics of
  the exact theory with constant slips in arbitrary precision (mpmath, 30
  digits by default): the reference of the high-precision numeric checks.
* :mod:`brushsym.solvers.bristles` follows the bristles one by one through
  the patch (Lagrangian simulation of the classic theory along a line
  y = const); :mod:`brushsym.solvers.sliding` adds the friction limit (4),
  projecting each deflection onto the friction disc after every step
  (Moreau's catching-up scheme), for the transient sliding problems of Sect. 4.2.
* :mod:`brushsym.solvers.friction_ivp` integrates one characteristic with
  limited friction adaptively (the continuous sliding law), to check
  :mod:`brushsym.solvers.friction`; :mod:`brushsym.solvers.friction_bristles` follows
  the bristles through the whole patch with the friction projection, for the
  steady forces of Figs. 1-2.

* :mod:`brushsym.solvers.friction` computes the steady state with limited friction (Figs. 1-2)
  and :mod:`brushsym.solvers.transient` the transient response with limited friction and inputs
  varying with the travelled distance (a semi-Lagrangian step on a grid over the patch).

They are used to validate the derivations and the generated evaluators.
"""

from ..symbolic.patches import EllipsePatch, RectanglePatch, make_patch  # noqa: F401
from .characteristics import (  # noqa: F401
    CharacteristicResult,
    TransportModel,
    classic_u,
    classic_u_steady,
    solve,
    steady_deflection,
    steady_state,
)
