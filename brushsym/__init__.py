"""brushsym: symbolic verification, reference code and documentation for the
transient brush tyre models of Romano, Timpone, Bruzelius and Jacobson,
*Analytical results in transient brush tyre models: theory for large camber
angles and classic solutions with limited friction*, Meccanica 57, 165-191
(2022), with its errata.

The library is organised as the pipeline runs, one folder a room:

* :mod:`brushsym.symbolic`: symbols, model objects of Sect. 2, patches and
  pressures, the symbolic method of characteristics and the exact rewrites;
* :mod:`brushsym.verification`: the claim registry, the kinds of check, running
  them (``brushsym verify``), coverage of the paper's equations, the disk cache;
* :mod:`brushsym.codegen`: the IR, its lowering and the NumPy and C backends
  (the generated code is committed under ``numeric/``; its functions:
  ``from brushsym import numeric``);
* :mod:`brushsym.solvers`: numerical solvers that do not use the closed forms
  (characteristics, bristles, quadrature) and the steady state with friction;
* :mod:`brushsym.sphinx`: the Sphinx extension and the figures.

The content, ``brushsym.derivations`` (one module per part of the paper),
registers its claims into the library; the library never imports it.
"""

__version__ = "0.1.0"

from .errors import InputError  # noqa: F401
