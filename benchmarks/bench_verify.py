"""CPU time of the claims of ``brushsym verify``, claim by claim (prints figures, asserts nothing).

Runs the claims in this process through the library API (:func:`brushsym.verification.verify.run_claim`,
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

``--targets`` measures instead the figures of the speed targets, each in a child process with
a fresh cache folder of its own (``BRUSHSYM_CACHE_DIR`` in a temporary folder): ``brushsym
verify -j N`` cold, the same again (warm), after a one-line edit of one derivations module
(``--edit``, restored afterwards: only the claims depending on it are recomputed), ``brushsym
codegen --check`` cold and warm (and that it fails on a hand-edited copy of ``numeric/``), and
with ``--fresh-main`` / ``--suite`` the README's two commands in a fresh clone of ``HEAD`` (with
empty cache and state folders).  Each figure is printed with its target and the ratio.

    python benchmarks/bench_verify.py --targets                       # about 4 minutes on 2 cores
    python benchmarks/bench_verify.py --targets --fresh-main --suite  # and the two commands
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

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
    ap.add_argument("--targets", action="store_true",
                    help="measure the speed targets (cold, warm, one module edited, codegen --check)")
    ap.add_argument("--edit", default="derivations/sect4_2_sliding.py",
                    help="the module edited for the one-module-changed figure (with --targets)")
    ap.add_argument("-j", type=int, default=os.cpu_count() or 1, help="verify -j (with --targets)")
    ap.add_argument("--fresh-main", action="store_true", help="with --targets: tasks.py main in a fresh clone")
    ap.add_argument("--suite", action="store_true", help="with --targets: tasks.py test in a fresh clone")
    args = ap.parse_args(argv)
    if args.targets:
        return targets(args)

    os.environ.pop("BRUSHSYM_CACHE_DIR", None)  # measure the computation, not a cache
    import mpmath.libmp

    from brushsym.verification.claims import REGISTRY
    from brushsym.verification.verify import run_claim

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


def _timed(cmd, env, cwd=ROOT, log=None):
    """(exit status, wall seconds, CPU seconds of the children) of running ``cmd``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    out = open(log, "w", encoding="utf-8") if log else subprocess.DEVNULL
    try:
        rc = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, stdout=out,
                            stderr=subprocess.STDOUT).returncode
    finally:
        if log:
            out.close()
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return rc, wall, cpu


def _row(what, wall, target, note=""):
    """Print and return one figure; ``target`` None: shown for reference."""
    if target is None:
        print(f"{what:58} {wall:9.1f} s  (no target)  {note}", flush=True)
        return {"figure": what, "seconds": wall, "target": None, "met": None, "note": note}
    mark = "met" if wall <= target else "NOT met"
    print(f"{what:58} {wall:9.1f} s  target {target:6.0f} s  ratio {wall / target:5.2f}  {mark}  "
          f"{note}", flush=True)
    return {"figure": what, "seconds": wall, "target": target, "met": wall <= target, "note": note}


def targets(args):
    """The figures of the speed targets; prints them, asserts nothing."""
    bindir = Path(sys.executable).parent
    brushsym = bindir / "brushsym"
    print(f"python {platform.python_version()}, {os.cpu_count()} cores, load average "
          f"{', '.join(f'{v:.2f}' for v in os.getloadavg())}; verify -j {args.j}")
    cal = calibrate()
    print(f"calibration loop: {cal:.3f} CPU s")
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench-targets-") as tmp:
        tmp = Path(tmp)
        env = dict(os.environ, BRUSHSYM_CACHE_DIR=str(tmp / "cache"), XDG_STATE_HOME=str(tmp / "state"))
        js = tmp / "verify.json"
        verify = [brushsym, "verify", "-j", args.j, "--json", js]

        def summary():
            data = json.loads(js.read_text(encoding="utf-8"))
            claims = data["claims"]
            fresh = [c for c in claims if not c.get("cached")]
            return (len(claims), sum(not c["ok"] for c in claims), fresh,
                    sum(c.get("cpu", 0.0) for c in fresh))

        rc, wall, cpu = _timed(verify, env)
        n, bad, fresh, _ = summary()
        rows.append(_row("brushsym verify, all claims, cold (no cache)", wall, 150,
                         f"exit {rc}, {n} claims, {bad} failed, {cpu:.0f} CPU s on {args.j} workers"))
        rc, wall, cpu = _timed(verify, env)
        n, bad, fresh, _ = summary()
        rows.append(_row("brushsym verify again, nothing changed", wall, 10,
                         f"exit {rc}, {n - len(fresh)} of {n} read from the cache"))
        edited = ROOT / args.edit
        original = edited.read_bytes()
        try:
            edited.write_bytes(original + b"\n# an edit of the benchmark (removed when it ends)\n")
            rc, wall, cpu = _timed(verify, env)
        finally:
            edited.write_bytes(original)
        n, bad, fresh, fresh_cpu = summary()
        rows.append(_row(f"after editing {args.edit}: wall - their CPU time",
                         max(0.0, wall - fresh_cpu), 10,
                         f"exit {rc}, {len(fresh)} of {n} recomputed ({fresh_cpu:.1f} CPU s: "
                         f"{', '.join(c['id'] for c in fresh[:6])}{' ...' if len(fresh) > 6 else ''}), "
                         f"wall {wall:.1f} s"))
        check = [brushsym, "codegen", "--check"]
        rc, wall, cpu = _timed(check, env)
        rows.append(_row("brushsym codegen --check, cold (kernels lowered)", wall, None, f"exit {rc}"))
        rc, wall, cpu = _timed(check, env)
        rows.append(_row("brushsym codegen --check, nothing changed", wall, 30, f"exit {rc}"))
        copy = tmp / "numeric"
        shutil.copytree(ROOT / "numeric", copy, ignore=shutil.ignore_patterns("__pycache__"))
        c_file = copy / "brushsym_numeric.c"
        c_file.write_text(c_file.read_text(encoding="utf-8").replace("0.5", "0.50000001", 1),
                          encoding="utf-8")
        rc, wall, cpu = _timed(check + ["--outdir", copy], env)
        print(f"  codegen --check of a hand-edited copy of numeric/: exit {rc} "
              f"({'fails, as it must' if rc == 1 else 'DOES NOT FAIL'}), {wall:.1f} s")
        for flag, cmd, target, what in ((args.fresh_main, "main", 8 * 60, "python3 tasks.py main, fresh clone"),
                                        (args.suite, "test", 12 * 60, "python3 tasks.py test, fresh clone")):
            if not flag:
                continue
            clone = tmp / f"clone-{cmd}"
            subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
            fenv = {k: v for k, v in os.environ.items()
                    if not k.startswith(("BRUSHSYM_", "VIRTUAL_ENV", "PYTHON"))}
            fenv.update(XDG_CACHE_HOME=str(tmp / f"xdg-{cmd}" / "cache"),
                        XDG_STATE_HOME=str(tmp / f"xdg-{cmd}" / "state"))
            log = tmp / f"{cmd}.log"
            rc, wall, cpu = _timed(["python3", "tasks.py", cmd], fenv, cwd=clone, log=log)
            tail = log.read_text(encoding="utf-8", errors="replace").strip().splitlines()[-1:]
            kept = Path(tempfile.gettempdir()) / f"bench-targets-{cmd}.log"
            shutil.copyfile(log, kept)
            print(f"  the output of {what}: {kept}")
            rows.append(_row(what, wall, target, f"exit {rc}, {cpu:.0f} CPU s; {' '.join(tail)[:100]}"))
    print(f"calibration loop after: {calibrate():.3f} CPU s; load average "
          f"{', '.join(f'{v:.2f}' for v in os.getloadavg())}")
    if args.save:
        with open(args.save, "w", encoding="utf-8") as f:
            json.dump({"calibration": cal, "targets": rows}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
