"""The claim registry.

A *claim* is one result of the paper, entered once, keyed by its equation
numbers.  It carries

* ``paper``: the paper's form, transcribed as a SymPy object;
* ``derived``: the same result derived by brushsym (method of characteristics,
  integration, ...), independently of the transcription;
* ``checks``: what is verified about them (:mod:`brushsym.verification.checks`), each of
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

import contextlib
import contextvars
import dataclasses
import fnmatch
import functools
import importlib
import pkgutil
import time
import types
from typing import Any, Callable


# -- the content: packages that register themselves ------------------------------------
#: the entry point group under which a distribution names its content packages, e.g. in its
#: ``pyproject.toml``: ``[project.entry-points."brushsym.content"] paper = "brushsym.derivations"``
CONTENT_GROUP = "brushsym.content"


class NoContentError(LookupError):
    """No content package is registered: the registry has nothing to load."""


def content_packages() -> list[str]:
    """The names of the packages registered in the entry point group :data:`CONTENT_GROUP`,
    sorted (duplicates once); :class:`NoContentError` when there is none.  The library never
    names the content itself: a package of claims enters by registering itself here."""
    from importlib.metadata import entry_points

    names = sorted({ep.module for ep in entry_points(group=CONTENT_GROUP)})
    if not names:
        raise NoContentError(
            f"no content package is registered in the entry point group {CONTENT_GROUP!r}: install "
            f"the package that provides the claims (for this checkout: pip install -e .), whose "
            f"pyproject.toml declares [project.entry-points.\"{CONTENT_GROUP}\"]")
    return names


# -- which equations a claim exercises ------------------------------------------
#: the set collecting, while a claim is built or its checks run, the labels of the
#: equations whose implementing functions were called (``None``: nothing records)
_USES: contextvars.ContextVar = contextvars.ContextVar("brushsym_uses", default=None)


def note_use(labels):
    """Record that the equations ``labels`` were used, in the claim being built or checked."""
    rec = _USES.get()
    if rec is not None:
        rec.update(labels)


@contextlib.contextmanager
def recording():
    """Collect the labels noted (:func:`note_use`) inside the block into a fresh set, which is
    yielded; on leaving, they are also noted in the enclosing recording (a claim built from
    another claim's body exercises what that body used)."""
    rec: set = set()
    token = _USES.set(rec)
    try:
        yield rec
    finally:
        _USES.reset(token)
        note_use(rec)


def implements(*labels):
    """Decorator for a function implementing the numbered equations ``labels``: each call
    records them in the claim being built or checked (:func:`recording`), and the function is
    listed as their implementation (:attr:`Registry.implementations`).  This is how the
    coverage tells the claims that *exercise* an equation from those that only cite it."""

    def deco(fn):
        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            note_use(labels)
            return fn(*args, **kwargs)

        wrapper.equations = tuple(labels)
        for lab in labels:
            REGISTRY.implementations.setdefault(lab, []).append(f"{fn.__module__}.{fn.__qualname__}")
        return wrapper

    return deco


def _replaying(fn):
    """Wrap a memoised function (``functools.cache``) so that a call answered from its memo
    records again the equations the first call used (otherwise only the first claim to call it
    would be seen to exercise them)."""
    seen: dict = {}

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        key = (args, tuple(sorted(kwargs.items())))
        if key in seen:
            note_use(seen[key])
            return fn(*args, **kwargs)
        with recording() as rec:
            out = fn(*args, **kwargs)
        seen[key] = frozenset(rec)
        return out

    wrapper.cache_info = fn.cache_info
    wrapper.cache_clear = lambda: (seen.clear(), fn.cache_clear())
    wrapper._brushsym_replaying = True
    return wrapper


def _record_through_caches(modules):
    """Replace the memoised functions of ``modules`` (and every reference to them in these
    modules) by :func:`_replaying` wrappers."""
    wrapped: dict = {}
    for mod in modules:
        for name, obj in list(vars(mod).items()):
            if getattr(obj, "_brushsym_replaying", False) or not callable(obj):
                continue
            if hasattr(obj, "cache_info") and hasattr(obj, "cache_clear") and hasattr(obj, "__wrapped__"):
                if id(obj) not in wrapped:
                    obj.cache_clear()  # nothing computed before the wrapping escapes the record
                    wrapped[id(obj)] = (obj, _replaying(obj))
                setattr(mod, name, wrapped[id(obj)][1])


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
    #: a test (tests/verification/test_printed_forms.py) calls ``tie`` on mutated copies of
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
    #: labels of the equations whose implementing functions (:func:`implements`) the build used
    _build_uses: frozenset = dataclasses.field(default=frozenset(), repr=False)
    #: ... and those the checks used when they ran (``None``: the checks have not run here)
    _check_uses: set | None = dataclasses.field(default=None, repr=False)

    def body(self) -> ClaimBody:
        """Build (once) and return the claim's body.

        The build is recorded (:func:`recording`): the equations whose implementing functions
        it calls are the ones it exercises; so are those used by its checks when they run."""
        if self._body is None:
            t0 = time.perf_counter()
            with recording() as rec:
                body = self.build()
            self.build_seconds = time.perf_counter() - t0
            if not isinstance(body, ClaimBody):
                raise TypeError(f"claim {self.id}: builder must return a ClaimBody")
            self._build_uses = frozenset(rec)
            for chk in body.checks:
                self._record_check(chk)
            self._body = body
        else:  # a claim built from this body exercises what the body used
            note_use(self._build_uses)
        return self._body

    def _record_check(self, chk):
        run = getattr(chk, "run", None)
        if run is None or getattr(run, "_brushsym_recorded", False):
            return

        @functools.wraps(run)
        def recorded_run(*args, **kwargs):
            with recording() as rec:
                out = run(*args, **kwargs)
            self._check_uses = (self._check_uses or set()) | rec
            return out

        recorded_run._brushsym_recorded = True
        try:
            object.__setattr__(chk, "run", recorded_run)
        except (AttributeError, TypeError):  # a check that cannot be wrapped records nothing
            pass

    @property
    def exercised(self) -> frozenset:
        """Labels of the equations this claim exercises: those whose implementing functions its
        build used (the body is built if need be), those its checks used if they have run in
        this process, and the claim's own printed form (the labels sharing the number of its
        first equation) when ``body().paper`` is one of the operands its checks compare."""
        body = self.body()
        out = set(self._build_uses) | set(self._check_uses or ())
        if body.paper is not None and self.equations and _compares_paper(body):
            first = _number(self.equations[0])
            out |= {e for e in self.equations if _number(e) == first}
        return frozenset(out)

    @property
    def equation_label(self) -> str:
        return ", ".join(f"({e})" for e in self.equations)


def _number(label):
    digits = ""
    for ch in str(label):
        if not ch.isdigit():
            break
        digits += ch
    return digits


def _operands(obj, depth=0, seen=None):
    """The SymPy objects a check holds: its attributes, through lists, dicts and the variables
    captured by its callables (``ExactEqual`` keeps ``lhs - rhs`` as a closure)."""
    import sympy as sp

    seen = set() if seen is None else seen
    if depth > 6 or id(obj) in seen:
        return
    seen.add(id(obj))
    if isinstance(obj, (sp.Basic, sp.MatrixBase)):
        yield obj
    elif isinstance(obj, (list, tuple, set, frozenset)):
        for o in obj:
            yield from _operands(o, depth + 1, seen)
    elif isinstance(obj, dict):
        for o in obj.values():
            yield from _operands(o, depth + 1, seen)
    elif callable(obj) and hasattr(obj, "__code__"):
        for cell in obj.__closure__ or ():
            try:
                yield from _operands(cell.cell_contents, depth + 1, seen)
            except ValueError:  # empty cell
                pass
        for o in obj.__defaults__ or ():
            yield from _operands(o, depth + 1, seen)
    elif hasattr(obj, "__dict__") and not isinstance(obj, (type, types.ModuleType)):
        for name, o in vars(obj).items():
            if name != "run":
                yield from _operands(o, depth + 1, seen)


def _compares_paper(body) -> bool:
    """Whether a check of ``body`` compares the printed form ``body.paper`` (or one of its items)
    itself: one of the checks' operands is that very object or structurally equal to it."""
    paper = body.paper
    items = list(paper) if isinstance(paper, (list, tuple)) else [paper]
    # a bare number (0, 1) as the printed form would match any check holding that number
    items = [p for p in items if p is not None and not getattr(p, "is_Number", False)]
    if not items:
        return False
    for chk in body.checks:
        for op in _operands(chk):
            for p in items:
                try:
                    if op is p or (type(op) is type(p) and op == p):
                        return True
                except Exception:  # noqa: BLE001 - an uncomparable operand is not the paper form
                    continue
    return False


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
        #: equation label -> the functions implementing it (:func:`implements`), whose calls
        #: during a claim's build or checks make the claim *exercise* the equation
        self.implementations: dict[str, list] = {}
        #: claims whose build alone takes minutes: the coverage listing does not build them to
        #: find what they exercise (it says so), unless they were built in this process already
        self.costly_builds: set = {"exact.ellipse.classic_limit"}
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
        """Import every module of the registered content packages (:func:`content_packages`),
        package by package and module by module in sorted order; importing them registers the
        claims, definitions and kernels."""
        if self._loaded:
            return self
        modules = []
        for name in content_packages():
            package = importlib.import_module(name)
            modules += [importlib.import_module(f"{package.__name__}.{mod.name}")
                        for mod in sorted(pkgutil.iter_modules(package.__path__), key=lambda m: m.name)]
        _record_through_caches(modules)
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
