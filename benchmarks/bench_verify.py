"""CPU time of the claims of ``brushsym verify``, claim by claim (prints figures, asserts nothing).

Runs the claims in this process through the library API (:func:`brushsym.verify.run_claim`,
no result cache: the disk cache of ``BRUSHSYM_CACHE_DIR`` is switched off for the run), in
registry order, and prints for each claim its status, CPU seconds (``time.process_time``)
and wall seconds, then the totals.  The CPU time of a fixed pure-Python calibration loop,
measured in the same process before and after the claims, is printed too, with each claim's
CPU time as a multiple of it: that ratio is about the same on a faster, slower or loaded
machine, so runs on different machines can be compared.

    python benchmarks/bench_verify.py                         # every claim (about 15 CPU-minutes before the hot claims were made cheap)
    python benchmarks/bench_verify.py --hot                   # the three formerly hot claims
    python benchmarks/bench_verify.py --only 'exact.*' --save run.json
    python benchmarks/bench_verify.py --hot --compare run.json   # ratio to an earlier run, claim by claim

``--save FILE`` writes the figures as JSON; ``--compare FILE`` prints, claim by claim, the
ratio of this run's CPU time to that of the earlier run (and of the calibrated figures).
The mpmath backend in use (``gmpy`` with gmpy2 installed, else ``python``;
``MPMATH_NOGMPY=1`` forces the latter) is printed.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time

HOT = ["exact.rectangle.forces", "exact.ellipse.classic_limit", "exact.ellipse.forces"]


def calibrate(n=2_000_000):
    """CPU seconds of a fixed pure-Python loop (integer and float arithmetic)."""
    t0 = time.process_time()
    acc, f = 0, 1.0
    for i in range(n):
        acc = (acc * 31 + i) % 1_000_003
        f = f * 1.0000001 + 1e-9
    time.process_time()
    return time.process_time() - t0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--only", nargs="+", metavar="PATTERN", help="claims to run (glob or equation)")
    ap.add_argument("--hot", action="store_true", help="the three formerly hot claims: " + ", ".join(HOT))
    ap.add_argument("--save", metavar="FILE", help="write the figures as JSON")
    ap.add_argument("--compare", metavar="FILE", help="a JSON file of an earlier run (--save)")
    args = ap.parse_args(argv)

    os.environ.pop("BRUSHSYM_CACHE_DIR", None)  # measure the computation, not a cache
    import mpmath.libmp

    from brushsym.claims import REGISTRY
    from brushsym.verify import run_claim

    patterns = (args.only or []) + (HOT if args.hot else [])
    claims = REGISTRY.select(patterns or None)
    if patterns and not claims:
        print(f"no claim matches {patterns}", file=sys.stderr)
        return 2
    base = None
    if args.compare:
        try:
            with open(args.compare, encoding="utf-8") as f:
                base = json.load(f)
            base["calibration"], base["claims"]
        except (OSError, ValueError, KeyError, TypeError) as exc:
            print(f"--compare {args.compare}: not a run saved by --save ({exc})", file=sys.stderr)
            return 2
    cal0 = calibrate()
    print(f"python {platform.python_version()}, mpmath {mpmath.__version__} (backend {mpmath.libmp.BACKEND}), "
          f"{os.cpu_count()} cores, load average {', '.join(f'{v:.2f}' for v in os.getloadavg())}")
    print(f"calibration loop: {cal0:.3f} CPU s")
    rows = []
    w = max(len(c.id) for c in claims)
    head = f"{'claim':{w}}  {'status':24}  {'CPU s':>8}  {'wall s':>8}  {'/cal':>8}"
    if base:
        head += f"  {'vs base':>8}  {'/cal vs base':>12}"
    print(head)
    print("-" * len(head))
    for c in claims:
        t0, w0 = time.process_time(), time.perf_counter()
        r = run_claim(c)
        cpu, wall = time.process_time() - t0, time.perf_counter() - w0
        rows.append({"id": c.id, "status": r.status, "ok": r.ok, "cpu": cpu, "wall": wall,
                     "checks": [{"name": ch.name[:120], "seconds": ch.seconds, "status": ch.status}
                                for ch in r.checks]})
        line = f"{c.id:{w}}  {r.status:24}  {cpu:8.2f}  {wall:8.2f}  {cpu / cal0:8.1f}"
        if base:
            old = {x["id"]: x for x in base["claims"]}.get(c.id)
            if old and old["cpu"] > 0:
                line += f"  {cpu / old['cpu']:8.3f}  {(cpu / cal0) / (old['cpu'] / base['calibration']):12.3f}"
            else:
                line += f"  {'-':>8}  {'-':>12}"
        print(line, flush=True)
    cal1 = calibrate()
    total_cpu = sum(r_["cpu"] for r_ in rows)
    total_wall = sum(r_["wall"] for r_ in rows)
    print("-" * len(head))
    line = f"{'total (' + str(len(rows)) + ' claims)':{w}}  {'':24}  {total_cpu:8.2f}  {total_wall:8.2f}  {total_cpu / cal0:8.1f}"
    if base:
        ids = {r_["id"] for r_ in rows}
        old_cpu = sum(x["cpu"] for x in base["claims"] if x["id"] in ids)
        if old_cpu > 0:
            line += f"  {total_cpu / old_cpu:8.3f}  {(total_cpu / cal0) / (old_cpu / base['calibration']):12.3f}"
    print(line)
    print(f"calibration loop after the claims: {cal1:.3f} CPU s; failed claims: "
          f"{sum(not r_['ok'] for r_ in rows)}")
    slow = sorted(rows, key=lambda r_: -r_["cpu"])[:3]
    for r_ in slow:
        top = sorted(r_["checks"], key=lambda ch: -ch["seconds"])[:2]
        print(f"  {r_['id']}: " + "; ".join(f"{ch['seconds']:.1f} s {ch['name'][:70]}" for ch in top))
    if args.save:
        with open(args.save, "w", encoding="utf-8") as f:
            json.dump({"backend": mpmath.libmp.BACKEND, "calibration": cal0, "claims": rows,
                       "total_cpu": total_cpu}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
