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

import os as _os
import sys as _sys
import warnings as _warnings

#: SymPy's integer and rational arithmetic: gmpy2, as every claim was verified with. SymPy 1.14
#: would pick python-flint (installed for the certified references of :mod:`brushsym.symbolic.arb`)
#: when it is there; its flint ground types are not what the claims were verified with, and they
#: have crashed SymPy's ordering of Max arguments here. Set before SymPy is imported (processes
#: started from this one inherit it); ``SYMPY_GROUND_TYPES`` set beforehand is kept.
GROUND_TYPES = "gmpy"
_os.environ.setdefault("SYMPY_GROUND_TYPES", GROUND_TYPES)


def check_ground_types():
    """Warn when SymPy was imported before brushsym and chose other ground types."""
    gmpy = _sys.modules.get("sympy.external.gmpy")
    chosen = getattr(gmpy, "GROUND_TYPES", None)
    if chosen is not None and chosen != GROUND_TYPES:
        _warnings.warn(f"SymPy uses the {chosen!r} ground types (imported before brushsym?); the claims "
                       f"were verified with {GROUND_TYPES!r}: set SYMPY_GROUND_TYPES={GROUND_TYPES}",
                       RuntimeWarning, stacklevel=2)


check_ground_types()

from .errors import InputError  # noqa: E402,F401
