"""brushsym: symbolic verification, reference code and documentation for the
transient brush tyre models of Romano, Timpone, Bruzelius and Jacobson,
*Analytical results in transient brush tyre models: theory for large camber
angles and classic solutions with limited friction*, Meccanica 57, 165-191
(2022), with its errata.

The package is organised as the paper is:

* :mod:`brushsym.symbols` and :mod:`brushsym.model` hold the symbols and the
  model objects of Sect. 2 (spin and camber tensors, rotation and transition
  matrices, velocity field, micro-sliding velocity, constitutive law);
* :mod:`brushsym.claims` and :mod:`brushsym.checks` hold the claim registry
  and the kinds of check a claim can carry;
* ``brushsym.derivations`` holds the content, one module per part of the
  paper, each registering its claims;
* :mod:`brushsym.codegen` turns verified expressions into NumPy and C code
  (committed under ``numeric/``);
* :mod:`brushsym.solvers` holds computations that do not use the closed forms
  (numerical integration along characteristics, quadrature), used to validate
  them.
"""

__version__ = "0.1.0"

from .errors import InputError  # noqa: F401
