"""Running the claims: ``brushsym verify``.

:func:`run_claims` builds each selected claim and runs its checks, timing
both; the same results feed the console table, the JSON report and the
documentation (which runs them during its build).
"""

from __future__ import annotations

import dataclasses
import datetime
import json
import sys
import time

from .checks import CheckResult, Method
from .claims import REGISTRY, Claim

_METHOD_RANK = {Method.EXACT: 0, Method.NUMERIC: 1, Method.COUNTEREXAMPLE: 2}


@dataclasses.dataclass
class ClaimResult:
    id: str
    equations: tuple
    section: str
    title: str
    statement: str
    erratum: bool
    ok: bool
    status: str
    method: str
    seconds: float
    checks: list  # of CheckResult
    #: when the result was computed (UTC, ISO 8601, e.g. ``2026-12-16T18:30:05Z``)
    computed: str = ""
    #: whether it was read back from the disk cache (:mod:`brushsym.cache`) rather than computed
    #: by this process
    cached: bool = False

    def as_dict(self):
        d = dataclasses.asdict(self)
        d["checks"] = [c.as_dict() for c in self.checks]
        d["equations"] = list(self.equations)
        return d

    @classmethod
    def from_dict(cls, d) -> ClaimResult:
        """The result :meth:`as_dict` made ``d`` from: ``from_dict(r.as_dict()) == r``, also after
        a JSON round trip.  A field of the wrong type raises ``ValueError``."""
        fields = {f.name: f for f in dataclasses.fields(cls)}
        if not isinstance(d, dict) or set(d) != set(fields):
            raise ValueError("not a claim result: wrong fields")
        _typed(d, {"id": str, "section": str, "title": str, "statement": str, "erratum": bool,
                   "ok": bool, "status": str, "method": str, "seconds": float, "computed": str,
                   "cached": bool, "equations": list, "checks": list})
        if not all(isinstance(e, str) for e in d["equations"]):
            raise ValueError("not a claim result: equations")
        kw = dict(d, equations=tuple(d["equations"]), checks=[_check_from_dict(c) for c in d["checks"]])
        return cls(**kw)


def _typed(d, types):
    for name, t in types.items():
        v = d[name]
        ok = isinstance(v, (int, float)) and not isinstance(v, bool) if t is float else \
            type(v) is t
        if not ok:
            raise ValueError(f"not a result: field {name} is {type(v).__name__}, not {t.__name__}")


def _check_from_dict(d) -> CheckResult:
    """The :class:`~brushsym.checks.CheckResult` whose ``as_dict()`` is ``d``."""
    names = {f.name for f in dataclasses.fields(CheckResult)}
    if not isinstance(d, dict) or set(d) != names:
        raise ValueError("not a check result: wrong fields")
    _typed(d, {"name": str, "method": str, "ok": bool, "status": str, "detail": str,
               "seconds": float, "data": dict})
    return CheckResult(**dict(d, method=Method(d["method"]), seconds=float(d["seconds"])))


def summarize(claim: Claim, results: list[CheckResult], seconds: float) -> ClaimResult:
    """Combine check results into the claim's status.

    A claim is *verified* when every check passes.  Its method is the weakest
    one used (exact < numeric).  A claim shown by a counterexample is either an
    erratum (the paper's statement is *refuted*) or a necessity statement of
    brushsym's own ("this hypothesis cannot be dropped"), which the exactly
    evaluated counterexample proves: *proved by counterexample* when every check
    is one, *proved, with counterexamples* when exact proofs of the statement
    stand beside them."""
    ok = bool(results) and all(r.ok for r in results)
    methods = sorted({r.method for r in results}, key=_METHOD_RANK.get)
    if any(r.method == Method.COUNTEREXAMPLE for r in results):
        method = Method.COUNTEREXAMPLE.value
    elif methods:
        method = methods[-1].value
    else:
        method = "none"
    if not results:
        status = "FAILED (no checks)"
    elif not ok:
        status = "FAILED"
    elif claim.erratum:
        status = "refuted (erratum)"
    elif method == Method.COUNTEREXAMPLE.value:
        exact = all(r.method != Method.NUMERIC and r.data.get("exact", True) for r in results)
        if not exact:
            status = "confirmed numerically"
        elif all(r.method == Method.COUNTEREXAMPLE for r in results):
            status = "proved by counterexample"
        else:  # exact proofs, and counterexamples for the hypotheses that cannot be dropped
            status = "proved, with counterexamples"
    elif method == Method.EXACT.value:
        status = "proved"
    else:
        status = "confirmed numerically"
    return ClaimResult(claim.id, claim.equations, claim.section, claim.title, claim.statement,
                       claim.erratum, ok, status, method, seconds, results, computed=_now())


def _now() -> str:
    return datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def run_claim(claim: Claim) -> ClaimResult:
    t0 = time.perf_counter()
    try:
        body = claim.body()
    except Exception as exc:
        err = CheckResult("build the claim", Method.EXACT, False, "ERROR",
                          f"{type(exc).__name__}: {exc}", time.perf_counter() - t0)
        return summarize(claim, [err], time.perf_counter() - t0)
    results = [chk.run() for chk in body.checks]
    if claim.erratum and not any(r.method == Method.COUNTEREXAMPLE for r in results):
        results.append(CheckResult("erratum has a counterexample", Method.COUNTEREXAMPLE, False,
                                   "FAILED", "an erratum claim must carry a counterexample check"))
    return summarize(claim, results, time.perf_counter() - t0)


_CACHE: dict[str, ClaimResult] = {}


def run_claims(patterns=None, progress=None, cache=False):
    """Run the claims matching ``patterns`` (all by default).

    ``progress(i, n, claim, result_or_None)`` is called before and after each
    claim.  With ``cache=True`` results computed earlier in this process are
    reused (the documentation build asks for each claim several times).  When
    ``BRUSHSYM_CACHE_DIR`` is set (:mod:`brushsym.cache`), results of the claims of
    ``derivations/`` are also kept there and read back by later processes for the
    same sources."""
    from . import cache as disk

    claims = REGISTRY.select(patterns)
    out = [None] * len(claims)
    # a claim another process is computing now (its cache entry locked) is taken up after
    # the others, so that processes running the claims at the same time share the work
    later = []
    for second in (False, True):
        for i, c in (later if second else enumerate(claims)):
            if not second and not (cache and c.id in _CACHE) and _shared(c) and \
                    disk.busy("claims", claim_key(c)):
                later.append((i, c))
                continue
            if progress:
                progress(i, len(claims), c, None)
            if cache and c.id in _CACHE:
                r = _CACHE[c.id]
            else:
                r = _run_shared(c)
                _CACHE[c.id] = r
            out[i] = r
            if progress:
                progress(i, len(claims), c, r)
    return out


def _shared(claim: Claim) -> bool:
    """Whether the result of ``claim`` is kept in the disk cache: a claim built by a function
    of ``derivations/``, whose sources the cache key covers (a claim defined elsewhere, say
    by a test, is always run)."""
    from . import cache

    return cache.cache_dir() is not None and cache.covers(claim.build)


def _run_shared(claim: Claim) -> ClaimResult:
    """``run_claim``, through the disk cache of :mod:`brushsym.cache` (:func:`_shared`)."""
    from . import cache

    if not _shared(claim):
        return run_claim(claim)
    return cache.get_or_compute("claims", claim_key(claim), lambda: run_claim(claim),
                                valid=lambda r: isinstance(r, ClaimResult) and r.id == claim.id,
                                encode=ClaimResult.as_dict, decode=ClaimResult.from_dict,
                                loaded=lambda r: dataclasses.replace(r, cached=True))


def claim_key(claim: Claim) -> str:
    """The disk-cache key of a claim's result (with the dependency digest of
    :func:`brushsym.cache.entry_name`, today the digest of all the sources)."""
    return claim.id


def result_for(claim_id) -> ClaimResult:
    """The result of one claim, computed once per process."""
    return _CACHE[claim_id] if claim_id in _CACHE else run_claims([claim_id], cache=True)[0]


def cached_mark(r: ClaimResult) -> str:
    """``cached, computed 2026-12-16 18:30:05 UTC`` for a result read from the disk cache, else ``""``."""
    if not r.cached:
        return ""
    when = r.computed.replace("T", " ").replace("Z", " UTC") if r.computed else "at an unknown time"
    return f"cached, computed {when}"


def format_table(results) -> str:
    """The console table: claim, equations, method, status, seconds (the time the computation
    took), and a column ``cached`` (when it was computed) if a result was read from the cache."""
    cached = any(r.cached for r in results)
    rows = [("claim", "equations", "method", "status", "seconds") + (("cached",) if cached else ())]
    for r in results:
        rows.append((r.id, ", ".join(r.equations), r.method, r.status, f"{r.seconds:.2f}")
                    + ((cached_mark(r),) if cached else ()))
    n = len(rows[0])
    widths = [max(len(row[i]) for row in rows) for i in range(n)]
    lines = []
    for j, row in enumerate(rows):
        lines.append("  ".join(cell.rjust(w) if i == 4 else cell.ljust(w)
                               for i, (cell, w) in enumerate(zip(row, widths))).rstrip())
        if j == 0:
            lines.append("  ".join("-" * w for w in widths))
    return "\n".join(lines)


def report(results) -> str:
    """The JSON report (each claim with ``cached`` and ``computed``), as text."""
    data = {"claims": [r.as_dict() for r in results],
            "passed": sum(r.ok for r in results), "failed": sum(not r.ok for r in results),
            "cached": sum(r.cached for r in results)}
    return json.dumps(data, indent=2)


def write_json(results, path):
    """Write :func:`report` to ``path`` (encoded in full before the file is opened)."""
    text = report(results)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text + "\n")


def console_progress(stream=None):
    stream = stream or sys.stderr
    tty = stream.isatty()

    def progress(i, n, claim, result):
        if result is None:
            msg = f"[{i + 1}/{n}] {claim.id} ..."
            if tty:
                stream.write("\r\033[K" + msg)
            else:
                stream.write(msg)
        else:
            msg = f" {result.status} ({result.seconds:.2f} s{', cached' if result.cached else ''})"
            stream.write(msg + ("\n" if not tty else ""))
            if tty and not result.ok:
                stream.write("\n")
        stream.flush()
        if tty and result is not None and i + 1 == n:
            stream.write("\r\033[K")

    return progress
