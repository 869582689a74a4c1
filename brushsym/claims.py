"""The claim registry.

A *claim* is one result of the paper, entered once, keyed by its equation
numbers.  It carries

* ``paper``: the paper's form, transcribed as a SymPy object;
* ``derived``: the same result derived by brushsym (method of characteristics,
  integration, ...), independently of the transcription;
* ``checks``: what is verified about them (:mod:`brushsym.checks`), each of
  which reports how it was shown (exact symbolic, high-precision numeric or
  counterexample);
* ``steps``: the derivation, step by step, for the documentation.

The body of a claim is built lazily (symbolic work never runs at import) and
cached, so that ``brushsym verify``, the code generator and the documentation
all read the very same objects.

*Kernels* are numeric evaluators to be generated from the expression of a
claim; they are registered here too, next to the claim they come from.
"""

from __future__ import annotations

import dataclasses
import fnmatch
import importlib
import pkgutil
import time
from typing import Any, Callable


@dataclasses.dataclass
class ClaimBody:
    """What a claim's builder returns."""

    checks: list
    paper: Any = None
    derived: Any = None
    steps: list = dataclasses.field(default_factory=list)
    notes: str = ""
    #: extra named expressions the documentation or kernels may show/use
    extra: dict = dataclasses.field(default_factory=dict)
    #: ``tie(paper) -> list of checks``: the checks built from the paper's form, given
    #: as the argument (never read from elsewhere).  The body runs ``tie(paper)``
    #: first, so that what the claim proves is what it shows as the paper's form;
    #: a test (tests/test_printed_forms.py) calls ``tie`` on mutated copies of
    #: ``paper`` and requires a check to fail on every one.  A body with a
    #: ``paper`` must have a ``tie``.
    tie: Callable[[Any], list] | None = None
    #: the checks ``tie(paper)`` returned (also the first entries of ``checks``)
    tied: list = dataclasses.field(default_factory=list, repr=False)

    def __post_init__(self):
        if self.tie is not None:
            if self.paper is None:
                raise ValueError("a tie needs the paper's form")
            self.tied = list(self.tie(self.paper))
            if not self.tied:
                raise ValueError("the tie built no check from the paper's form")
            self.checks = self.tied + list(self.checks)


@dataclasses.dataclass
class Claim:
    """One result of the paper."""

    id: str
    equations: tuple
    section: str
    title: str
    statement: str
    build: Callable[[], ClaimBody]
    module: str
    #: ``True`` when the claim records a discrepancy: its checks are expected
    #: to refute the paper's statement (counterexamples), and it is listed on
    #: the errata page.
    erratum: bool = False
    erratum_text: str = ""
    #: the paper's equation as printed (LaTeX copied from the paper), shown in
    #: the documentation beside its SymPy transcription ``body().paper``
    paper_tex: str = ""
    order: int = 0

    _body: ClaimBody | None = dataclasses.field(default=None, repr=False)
    build_seconds: float = 0.0

    def body(self) -> ClaimBody:
        """Build (once) and return the claim's body."""
        if self._body is None:
            t0 = time.perf_counter()
            body = self.build()
            self.build_seconds = time.perf_counter() - t0
            if not isinstance(body, ClaimBody):
                raise TypeError(f"claim {self.id}: builder must return a ClaimBody")
            self._body = body
        return self._body

    @property
    def equation_label(self) -> str:
        return ", ".join(f"({e})" for e in self.equations)


@dataclasses.dataclass
class Definition:
    """A numbered equation that defines a quantity rather than states a result.

    ``obj`` builds the SymPy object the definition denotes (as used throughout
    brushsym), ``where`` names the function that implements it.
    """

    equations: tuple
    section: str
    title: str
    where: str
    obj: Callable[[], Any] | None = None


class Registry:
    """Holds every claim, definition and kernel, in registration order."""

    def __init__(self):
        self.claims: dict[str, Claim] = {}
        self.definitions: list[Definition] = []
        self.kernels: dict[str, Any] = {}
        self._loaded = False

    # -- registration ---------------------------------------------------------
    def claim(self, id, *, equations, section, title, statement, erratum=False,
              erratum_text="", paper_tex=""):
        """Decorator registering a claim whose body is built by the function."""

        def deco(fn):
            if id in self.claims:
                raise ValueError(f"claim {id!r} registered twice")
            self.claims[id] = Claim(
                id=id, equations=tuple(str(e) for e in equations), section=section,
                title=title, statement=statement, build=fn, module=fn.__module__,
                erratum=erratum, erratum_text=erratum_text, paper_tex=paper_tex,
                order=len(self.claims))
            return fn

        return deco

    def definition(self, equations, *, section, title, where, obj=None):
        self.definitions.append(Definition(tuple(str(e) for e in equations), section,
                                           title, where, obj))

    def kernel(self, name, *, claim):
        """Decorator registering a kernel (generated evaluator) built from ``claim``.

        The function returns a :class:`brushsym.codegen.spec.KernelSpec`.
        """

        def deco(fn):
            if name in self.kernels:
                raise ValueError(f"kernel {name!r} registered twice")
            self.kernels[name] = (claim, fn)
            return fn

        return deco

    # -- access ---------------------------------------------------------------
    def load(self):
        """Import every module of ``brushsym.derivations`` (which registers the claims)."""
        if self._loaded:
            return self
        from . import derivations  # noqa: F401  (package maps to derivations/)

        for mod in sorted(pkgutil.iter_modules(derivations.__path__), key=lambda m: m.name):
            importlib.import_module(f"{derivations.__name__}.{mod.name}")
        self._loaded = True
        return self

    def select(self, patterns=None):
        """Claims whose id matches a glob pattern, or whose equations include a
        pattern given as ``(42a)``, ``42a`` or ``42``."""
        self.load()
        claims = sorted(self.claims.values(), key=lambda c: c.order)
        if not patterns:
            return claims
        out = []
        for c in claims:
            for p in patterns:
                q = p.strip().strip("()")
                if fnmatch.fnmatchcase(c.id, p) or any(
                        e == q or e.rstrip("abcdefgh") == q for e in c.equations):
                    out.append(c)
                    break
        return out

    def get(self, id) -> Claim:
        self.load()
        return self.claims[id]

    def kernel_specs(self):
        """Build every registered kernel spec (name order)."""
        self.load()
        specs = []
        for name in sorted(self.kernels):
            claim_id, fn = self.kernels[name]
            spec = fn()
            spec.name = name
            spec.claim_id = claim_id
            specs.append(spec)
        return specs


#: The registry every part of brushsym reads.
REGISTRY = Registry()
claim = REGISTRY.claim
definition = REGISTRY.definition
kernel = REGISTRY.kernel
