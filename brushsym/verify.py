"""Running the claims: ``brushsym verify``.

:func:`run_claims` builds each selected claim and runs its checks, timing
both; the same results feed the console table, the JSON report and the
documentation (which runs them during its build).
"""

from __future__ import annotations

import dataclasses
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

    def as_dict(self):
        d = dataclasses.asdict(self)
        d["checks"] = [c.as_dict() for c in self.checks]
        d["equations"] = list(self.equations)
        return d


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
                       claim.erratum, ok, status, method, seconds, results)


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
                    disk.busy("claims", c.id):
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
    return cache.get_or_compute("claims", claim.id, lambda: run_claim(claim),
                                valid=lambda r: isinstance(r, ClaimResult) and r.id == claim.id)


def result_for(claim_id) -> ClaimResult:
    """The result of one claim, computed once per process."""
    return _CACHE[claim_id] if claim_id in _CACHE else run_claims([claim_id], cache=True)[0]


def format_table(results) -> str:
    rows = [("claim", "equations", "method", "status", "seconds")]
    for r in results:
        rows.append((r.id, ", ".join(r.equations), r.method, r.status, f"{r.seconds:.2f}"))
    widths = [max(len(row[i]) for row in rows) for i in range(5)]
    lines = []
    for j, row in enumerate(rows):
        lines.append("  ".join(cell.ljust(w) if i < 4 else cell.rjust(w)
                               for i, (cell, w) in enumerate(zip(row, widths))))
        if j == 0:
            lines.append("  ".join("-" * w for w in widths))
    return "\n".join(lines)


def write_json(results, path):
    data = {"claims": [r.as_dict() for r in results],
            "passed": sum(r.ok for r in results), "failed": sum(not r.ok for r in results)}
    with open(path, "w") as f:
        json.dump(data, f, indent=2)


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
            msg = f" {result.status} ({result.seconds:.2f} s)"
            stream.write(msg + ("\n" if not tty else ""))
            if tty and not result.ok:
                stream.write("\n")
        stream.flush()
        if tty and result is not None and i + 1 == n:
            stream.write("\r\033[K")

    return progress
