"""Running the claims: ``brushsym verify``.

:func:`run_claims` builds each selected claim and runs its checks, timing
both; the same results feed the console table, the JSON report and the
documentation (which runs them during its build).
"""

from __future__ import annotations

import dataclasses
import datetime
import json
import os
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
    #: whether it was read back from the disk cache (:mod:`brushsym.verification.cache`) rather than computed
    #: by this process
    cached: bool = False
    #: CPU time of the computation (process time of the process that ran it: building the claim
    #: and running its checks), in seconds; ``seconds`` is its wall time
    cpu: float = 0.0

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
                   "cached": bool, "cpu": float, "equations": list, "checks": list})
        if not all(isinstance(e, str) for e in d["equations"]):
            raise ValueError("not a claim result: equations")
        kw = dict(d, equations=tuple(d["equations"]), checks=[_check_from_dict(c) for c in d["checks"]],
                  seconds=float(d["seconds"]), cpu=float(d["cpu"]))
        return cls(**kw)


def _typed(d, types):
    for name, t in types.items():
        v = d[name]
        ok = isinstance(v, (int, float)) and not isinstance(v, bool) if t is float else \
            type(v) is t
        if not ok:
            raise ValueError(f"not a result: field {name} is {type(v).__name__}, not {t.__name__}")


def _check_from_dict(d) -> CheckResult:
    """The :class:`~brushsym.verification.checks.CheckResult` whose ``as_dict()`` is ``d``."""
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
    """Build ``claim`` and run its checks in this process: its result, with the wall time
    (``seconds``) and the CPU time of this process (``cpu``) they took."""
    t0, c0 = time.perf_counter(), time.process_time()
    try:
        body = claim.body()
    except Exception as exc:
        err = CheckResult("build the claim", Method.EXACT, False, "ERROR",
                          f"{type(exc).__name__}: {exc}", time.perf_counter() - t0)
        r = summarize(claim, [err], time.perf_counter() - t0)
        return dataclasses.replace(r, cpu=time.process_time() - c0)
    results = [chk.run() for chk in body.checks]
    if claim.erratum and not any(r.method == Method.COUNTEREXAMPLE for r in results):
        results.append(CheckResult("erratum has a counterexample", Method.COUNTEREXAMPLE, False,
                                   "FAILED", "an erratum claim must carry a counterexample check"))
    r = summarize(claim, results, time.perf_counter() - t0)
    return dataclasses.replace(r, cpu=time.process_time() - c0)


_CACHE: dict[str, ClaimResult] = {}


def default_jobs() -> int:
    """The number of worker processes of ``brushsym verify``: the cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


_JOBS = 1


def set_jobs(n: int) -> int:
    """Set the number of worker processes :func:`run_claims` uses when not told (1 at first:
    in this process; ``brushsym verify -j N`` sets it for its run); the previous number."""
    global _JOBS
    old, _JOBS = _JOBS, max(1, int(n))
    return old


def run_claims(patterns=None, progress=None, cache=False, jobs=None):
    """Run the claims matching ``patterns`` (all by default); their results in registry order.

    ``progress(i, n, claim, result_or_None)`` is called before and after each
    claim (``i``: its index in the registry order).  With ``cache=True`` results computed earlier
    in this process are reused (the documentation build asks for each claim several times).
    Results of the claims of ``derivations/`` are kept in the disk cache (:mod:`brushsym.verification.cache`)
    and read back by later processes, keyed on what each claim depends on
    (:func:`claim_deps`).

    ``jobs`` (default: :func:`set_jobs`, 1 unless set): with more than one, the claims to
    compute run in that many worker processes (:func:`_run_parallel`), longest first by the
    CPU time recorded at their last computation; a claim whose worker dies is a FAILED result."""
    from . import cache as disk

    jobs = _JOBS if jobs is None else jobs

    claims = REGISTRY.select(patterns)
    out = [None] * len(claims)
    if jobs > 1 and len(claims) > 1:
        out = _run_parallel(claims, progress, cache, jobs)
        _record_cpu(out)
        return out
    # a claim another process is computing now (its cache entry locked) is taken up after
    # the others, so that processes running the claims at the same time share the work
    later = []
    for second in (False, True):
        for i, c in (later if second else enumerate(claims)):
            if not second and not (cache and c.id in _CACHE) and _shared(c) and \
                    disk.busy("claims", claim_key(c), deps=claim_deps(c)):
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
    _record_cpu(out)
    return out


# --- worker processes -------------------------------------------------------------------
def _mp_context():
    """``fork`` where the system has it (the workers start at once with the registry loaded, the
    claims a caller added included); ``spawn`` elsewhere."""
    import multiprocessing

    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("fork" if "fork" in methods else "spawn")


def _worker(conn, enabled):
    """A worker process: runs the claims whose ids it receives, sends back their results
    (:meth:`ClaimResult.as_dict`) until it receives None."""
    from . import cache as disk

    disk.set_enabled(enabled)
    REGISTRY.load()
    while True:
        try:
            cid = conn.recv()
        except EOFError:
            return
        if cid is None:
            return
        claim = REGISTRY.get(cid)
        try:
            r = _run_shared(claim)
        except BaseException as exc:  # noqa: BLE001 - reported as the claim's failure
            err = CheckResult("run the claim", Method.EXACT, False, "ERROR",
                              f"{type(exc).__name__}: {exc}")
            r = summarize(claim, [err], 0.0)
        conn.send(r.as_dict())


def _died(claim: Claim, proc) -> ClaimResult:
    code = proc.exitcode
    how = f"killed by signal {-code}" if code is not None and code < 0 else f"exit status {code}"
    err = CheckResult("run the claim in a worker process", Method.EXACT, False, "ERROR",
                      f"the worker process running the claim died ({how}) before returning a result")
    return summarize(claim, [err], 0.0)


def _run_parallel(claims, progress, cache, jobs):
    """:func:`run_claims` with worker processes: results already known (this process, or the
    disk cache) are taken at once; the others are computed by ``jobs`` worker processes, the
    longest first (:func:`recorded_cpu`; a claim never timed goes first), each result
    reported (``progress``) as it arrives and stored in registry order."""
    from multiprocessing.connection import wait

    from . import cache as disk

    n = len(claims)
    out = [None] * n
    todo = []
    for i, c in enumerate(claims):
        r = _CACHE.get(c.id) if cache else None
        if r is None and _shared(c):
            r = _load_cached(c)
        if r is None:
            todo.append(i)
            continue
        out[i] = _CACHE[c.id] = r
        if progress:
            progress(i, n, c, None)
            progress(i, n, c, r)
    todo = schedule(claims, todo, recorded_cpu())
    if len(todo) < 2:  # nothing to share out
        for i in todo:
            if progress:
                progress(i, n, claims[i], None)
            out[i] = _CACHE[claims[i].id] = _run_shared(claims[i])
            if progress:
                progress(i, n, claims[i], out[i])
        return out
    ctx = _mp_context()
    enabled = disk.enabled()
    workers = {}  # connection -> [process, index of the claim it runs or None]

    def start():
        parent, child = ctx.Pipe()
        proc = ctx.Process(target=_worker, args=(child, enabled))
        proc.start()
        child.close()
        workers[parent] = [proc, None]
        return parent

    def give(conn):
        if todo:
            i = todo.pop(0)
            try:
                conn.send(claims[i].id)
            except OSError:  # the worker is gone: the claim waits for another one
                todo.insert(0, i)
                workers[conn][1] = None
                return
            workers[conn][1] = i
        else:
            workers[conn][1] = None
            with _suppress():
                conn.send(None)
            workers.pop(conn)[0].join()
            conn.close()

    def done(i, r):  # progress of a claim is shown whole when its result arrives
        out[i] = _CACHE[claims[i].id] = r
        if progress:
            progress(i, n, claims[i], None)
            progress(i, n, claims[i], r)

    try:
        for _ in range(min(jobs, len(todo))):
            give(start())
        while workers:
            ready = wait(list(workers) + [w[0].sentinel for w in workers.values()])
            for conn in [c for c in list(workers) if c in ready or workers[c][0].sentinel in ready]:
                proc, i = workers[conn]
                d = None
                try:
                    if conn.poll():
                        d = conn.recv()
                except (EOFError, OSError):
                    d = None
                if d is not None and i is not None:
                    try:
                        r = ClaimResult.from_dict(d)
                    except ValueError as exc:
                        r = summarize(claims[i], [CheckResult(
                            "run the claim in a worker process", Method.EXACT, False, "ERROR",
                            f"the worker returned no readable result ({exc})")], 0.0)
                    done(i, r)
                    give(conn)
                    continue
                if proc.is_alive():
                    continue
                # the worker died without a result: the claim it ran failed; a new one goes on
                workers.pop(conn)
                conn.close()
                proc.join()
                if i is not None:
                    done(i, _died(claims[i], proc))
                if todo:
                    give(start())
    finally:
        for conn, (proc, _) in list(workers.items()):
            proc.kill()
            proc.join()
            conn.close()
    return out


def schedule(claims, indices, known) -> list:
    """The order in which the claims ``claims[i]`` (``i`` in ``indices``) are given to the
    workers: longest first by ``known`` (claim id -> recorded CPU seconds), a claim never
    timed before every timed one (it may be long), ties in registry order."""
    return sorted(indices, key=lambda i: (-known.get(claims[i].id, float("inf")), i))


class _suppress:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return exc[0] is not None and issubclass(exc[0], (OSError, EOFError, ValueError))


# --- recorded CPU times (scheduling) ----------------------------------------------------
def _decode_times(d):
    if not isinstance(d, dict) or not all(isinstance(k, str) and isinstance(v, (int, float))
                                          and not isinstance(v, bool) for k, v in d.items()):
        raise ValueError("not a table of CPU times")
    return {k: float(v) for k, v in d.items()}


def recorded_cpu() -> dict:
    """Claim id -> the CPU time of its last computation, as recorded in the disk cache (empty
    without one)."""
    from . import cache as disk

    return disk.load("timings", "cpu", decode=_decode_times, deps="") or {}


def _record_cpu(results) -> None:
    """Record the CPU times of the results computed (not read back) in the disk cache."""
    from . import cache as disk

    new = {r.id: r.cpu for r in results if r is not None and not r.cached and r.cpu > 0}
    if not new or disk.cache_dir() is None:
        return
    times = dict(recorded_cpu(), **new)
    disk.store("timings", "cpu", times, encode=dict, decode=_decode_times, deps="")


def _shared(claim: Claim) -> bool:
    """Whether the result of ``claim`` is kept in the disk cache: a claim built by a function
    of ``derivations/``, whose sources the cache key covers (a claim defined elsewhere, say
    by a test, is always run)."""
    from . import cache

    return cache.cache_dir() is not None and cache.covers(claim.build)


def _decode_for(claim: Claim):
    def valid(r):
        return isinstance(r, ClaimResult) and r.id == claim.id
    return valid


def _load_cached(claim: Claim) -> ClaimResult | None:
    """The result of ``claim`` read back from the disk cache (marked cached), or None."""
    from . import cache

    r = cache.load("claims", claim_key(claim), ClaimResult.from_dict, deps=claim_deps(claim))
    return dataclasses.replace(r, cached=True) if _decode_for(claim)(r) else None


def _run_shared(claim: Claim) -> ClaimResult:
    """``run_claim``, through the disk cache of :mod:`brushsym.verification.cache` (:func:`_shared`)."""
    from . import cache

    if not _shared(claim):
        return run_claim(claim)
    def compute():
        from .display import keep_display

        r = run_claim(claim)
        keep_display(claim)  # the body is built: what the docs show of it, kept beside the result
        return r

    return cache.get_or_compute("claims", claim_key(claim), compute,
                                valid=_decode_for(claim),
                                encode=ClaimResult.as_dict, decode=ClaimResult.from_dict,
                                deps=claim_deps(claim),
                                loaded=lambda r: dataclasses.replace(r, cached=True))


def claim_key(claim: Claim) -> str:
    """The disk-cache key of a claim's result (its id; the entry's name also holds the digest
    of what the claim depends on, :func:`claim_deps`, see :func:`brushsym.verification.cache.entry_name`)."""
    return claim.id


def claim_deps(claim: Claim) -> str:
    """Digest of what the result of ``claim`` depends on (:func:`brushsym.verification.cache.deps_digest`):
    the sources of the module defining it and of every brushsym module it imports,
    transitively (the derivations it builds on, the model, the checks, the generated module
    where it reads it, this module), the data files beside them, and the package versions.
    Editing one derivations module changes the digest of the claims depending on it only."""
    from . import cache

    mod = getattr(claim.build, "__module__", None) or claim.module
    return cache.deps_digest(*sorted({claim.module, mod, __name__}))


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


def format_profile(results) -> str:
    """``brushsym verify --profile``: each claim's CPU time (the process time of the process that
    computed it, for a cached result that of its computation), most first, with its share of the
    total, its wall time and whether it was read from the cache."""
    total = sum(r.cpu for r in results) or 1.0
    rows = [("claim", "cpu s", "share", "wall s", "")]
    for r in sorted(results, key=lambda r: (-r.cpu, r.id)):
        rows.append((r.id, f"{r.cpu:.2f}", f"{100 * r.cpu / total:.1f} %", f"{r.seconds:.2f}",
                     "cached" if r.cached else ""))
    widths = [max(len(row[i]) for row in rows) for i in range(5)]
    lines = ["CPU time per claim (process time of the worker that computed it), most first:"]
    for j, row in enumerate(rows):
        lines.append("  ".join(c.ljust(w) if i in (0, 4) else c.rjust(w)
                               for i, (c, w) in enumerate(zip(row, widths))).rstrip())
        if j == 0:
            lines.append("  ".join("-" * w for w in widths).rstrip())
    lines.append(f"total CPU time {sum(r.cpu for r in results):.1f} s")
    return "\n".join(lines)


def report(results) -> str:
    """The JSON report (each claim with ``cached``, ``computed``, ``seconds`` (wall) and ``cpu``
    (CPU time of its computation)), as text."""
    data = {"claims": [r.as_dict() for r in results],
            "passed": sum(r.ok for r in results), "failed": sum(not r.ok for r in results),
            "cached": sum(r.cached for r in results),
            "cpu": sum(r.cpu for r in results)}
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
