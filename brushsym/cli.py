"""The ``brushsym`` command line.

``brushsym verify``   run the claims, print a table, optionally write JSON;
``brushsym codegen``  (re)generate the NumPy and C evaluators under numeric/;
``brushsym coverage`` list the paper's equations with what covers them;
``brushsym forces``   steady-state forces and moment with limited friction;
``brushsym transient`` forces and moment over a manoeuvre read from a CSV file (transient, limited friction);
``brushsym figures``  regenerate every figure of the documentation into a folder.
"""

from __future__ import annotations

import argparse
import math
import sys


def _verify(args):
    from .verification.claims import REGISTRY
    from .verification.coverage import format_coverage
    from .errors import InputError
    from .outputs import check_file
    from .verification.verify import (
        console_progress,
        default_jobs,
        format_profile,
        format_table,
        run_claims,
        set_jobs,
        write_json,
    )

    from .verification import cache

    if args.clear_cache:
        if args.only or args.json is not None or args.coverage or args.profile or args.no_cache:
            raise InputError("verify --clear-cache is given alone (it empties the cache and runs "
                             "no claim)", detail="drop the other options, or --clear-cache")
        where = cache.default_dir()
        n = cache.clear()
        print(f"cache emptied: {n} file(s) removed from {where}")
        return 0
    if args.coverage:
        if args.only or args.json is not None:
            raise InputError("verify --coverage is given alone (it lists the coverage and runs no "
                             "claim)", detail="drop --only / --json, or --coverage")
        print(format_coverage())
        return 0
    # everything that can be wrong with the arguments is found before the first claim runs
    if args.json is not None:
        check_file(args.json, "the JSON report verify --json FILE")
    if args.only:
        unmatched = [p for p in args.only if not REGISTRY.select([p])]
        if unmatched:
            raise InputError("every --only pattern matches a claim (a claim id, a glob pattern of "
                             "ids, or an equation number such as 42a or (42))",
                             detail="no claim matches " + ", ".join(repr(p) for p in unmatched))
    was, jobs = cache.enabled(), set_jobs(args.jobs if args.jobs is not None else default_jobs())
    cache.set_enabled(was and not args.no_cache)
    try:
        results = run_claims(args.only or None, progress=None if args.quiet else console_progress())
    finally:
        cache.set_enabled(was)
        set_jobs(jobs)
    if not results:
        raise InputError("the registry holds claims", detail="no claim registered")
    print(format_table(results))
    if args.profile:
        print()
        print(format_profile(results))
    failed = [r for r in results if not r.ok]
    for r in failed:
        for c in r.checks:
            if not c.ok:
                print(f"FAILED {r.id}: {c.name}: {c.detail}", file=sys.stderr)
    if args.json is not None:
        try:
            write_json(results, args.json)
        except OSError as exc:  # checked before, but the disk can still fill up
            print(f"error: writing the JSON report {args.json!r} failed: {exc}", file=sys.stderr)
            return 2
    total = sum(r.seconds for r in results)
    cpu = sum(r.cpu for r in results)
    cached = sum(r.cached for r in results)
    note = f"; {cached} read from the cache, with the seconds they took when computed" if cached else ""
    print(f"{len(results) - len(failed)} passed, {len(failed)} failed ({total:.1f} s, "
          f"{cpu:.1f} s CPU{note})")
    return 1 if failed else 0


def _codegen(args):
    from .codegen.generate import main as codegen_main

    return codegen_main(check=args.check, outdir=args.outdir)


def _coverage(args):
    from .verification.coverage import format_coverage

    print(format_coverage())
    return 0


def _forces(args):
    import json
    import math

    import numpy as np

    from .errors import InputError
    from .solvers.friction import MAX_LINES, MAX_STEPS, steady_state

    def fail(msg):
        print(f"error: {msg}", file=sys.stderr)
        return 2

    kxx = args.k
    kyy = args.kyy if args.kyy is not None else args.k
    kxy = args.kxy if args.kxy is not None else 0.0
    k = args.k if args.kxy is None and args.kyy is None else np.array([[kxx, kxy], [kxy, kyy]])
    extra = {}
    if args.steps is not None:
        if args.steps > MAX_STEPS:
            return fail(f"--steps {args.steps}: at most {MAX_STEPS} steps (cap on memory and time)")
        extra["n"] = args.steps
    if args.lines is not None:
        if args.lines > MAX_LINES:
            return fail(f"--lines {args.lines}: at most {MAX_LINES} characteristics (cap on memory and time)")
        extra["m"] = args.lines
    try:
        with np.errstate(all="ignore"):
            r = steady_state(args.theory, args.patch, args.sigma_x, args.sigma_y, args.phi, args.chi_gamma,
                             mu=args.mu, k=k, Fz=args.Fz, a=args.a, b=args.b, pressure=args.pressure, **extra)
    except InputError as exc:
        return fail(str(exc))
    except (MemoryError, OverflowError, FloatingPointError, ValueError, ZeroDivisionError) as exc:
        # not expected (the solver checks its input and itself); never a traceback
        return fail(f"the computation failed ({type(exc).__name__}: {exc}); please report these arguments")
    err_F = None if r.err_F is None else float(r.err_F.reshape(-1)[0])
    err_M = None if r.err_Mz is None else float(r.err_Mz.reshape(-1)[0])
    out = {"theory": args.theory, "patch": args.patch, "pressure": args.pressure,
           "sigma_x": args.sigma_x, "sigma_y": args.sigma_y, "phi": args.phi, "chi_gamma": args.chi_gamma,
           # JSON has no infinity: mu = inf (full adhesion) is written as the string "inf"
           "mu": args.mu if np.isfinite(args.mu) else "inf",
           "kxx": kxx, "kyy": kyy, "kxy": kxy, "Fz": args.Fz, "a": args.a, "b": args.b,
           "steps": r.grid.n, "lines": r.grid.m,
           "Fx": float(r.Fx.reshape(-1)[0]), "Fy": float(r.Fy.reshape(-1)[0]), "Mz": float(r.Mz.reshape(-1)[0]),
           "sliding_fraction": float(r.sliding_fraction.reshape(-1)[0]),
           # error estimate: difference to a run at half the steps and half the characteristics
           "err_F": err_F, "err_Mz": err_M,
           "err_half_resolution": None if r.half is None else {"steps": r.half[0], "lines": r.half[1]}}
    finite = all(math.isfinite(v) for v in (out["Fx"], out["Fy"], out["Mz"], out["sliding_fraction"])
                 if isinstance(v, float)) and all(v is None or math.isfinite(v) for v in (err_F, err_M))
    if not finite:  # the self-checks of steady_state make this unreachable; never print NaN
        return fail("the forces are not finite; please report these arguments")
    if args.json:
        print(json.dumps(out, indent=2, allow_nan=False))
    else:
        print(f"{args.theory} theory, {args.patch}, pressure {args.pressure}: "
              f"sigma_x = {args.sigma_x:g}, sigma_y = {args.sigma_y:g}, phi = {args.phi:g} 1/m, "
              f"chi_gamma = {args.chi_gamma:g}, mu = {args.mu:g}")
        print(f"Fx = {out['Fx']:.6g} N")
        print(f"Fy = {out['Fy']:.6g} N")
        print(f"Mz = {out['Mz']:.6g} N m")
        print(f"sliding area fraction = {out['sliding_fraction']:.4f}")
        if err_F is None:
            print("error estimate: not available (steps or lines below 4)")
        else:
            print(f"error estimate: {err_F:.2g} N in (Fx, Fy), {err_M:.2g} N m in Mz (differences to runs with "
                  f"{r.half[0]} steps and with {r.half[1]} lines; this run {r.grid.n} steps, {r.grid.m} lines)")
    return 0


#: columns of the input file of ``brushsym transient`` (required, then optional)
TRANSIENT_COLUMNS = ("s", "sigma_x", "sigma_y", "phi", "chi_gamma")
TRANSIENT_OPTIONAL = ("Fz", "a")
#: largest input file read by ``brushsym transient`` (bytes)
TRANSIENT_MAX_BYTES = 200_000_000


def read_transient_csv(path):
    """The columns of a ``brushsym transient`` input file as float arrays (a dict), or InputError
    naming the row (the line of the file, the header is line 1) and the column.  The cells are
    parsed as numbers only (``float`` of the stripped text; never evaluated)."""
    import csv
    import math
    import os

    import numpy as np

    from .errors import InputError

    what = f"the input file {os.fspath(path)!r}"
    try:
        size = os.path.getsize(path)
    except OSError as exc:
        raise InputError(f"{what} exists and is readable", detail=exc.strerror or str(exc)) from None
    if size > TRANSIENT_MAX_BYTES:
        raise InputError(f"{what} at most {TRANSIENT_MAX_BYTES} bytes", detail=f"{size} bytes")
    try:
        with open(path, newline="", encoding="utf-8-sig") as fh:
            rows = list(csv.reader(fh))
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise InputError(f"{what} is a readable UTF-8 CSV file", detail=str(exc)) from None
    rows = [(i + 1, r) for i, r in enumerate(rows) if any(c.strip() for c in r)]  # skip blank lines
    if not rows:
        raise InputError(f"{what} has a header line", detail="the file is empty")
    hline, header = rows[0]
    names = [c.strip() for c in header]
    allowed = TRANSIENT_COLUMNS + TRANSIENT_OPTIONAL
    for j, nm in enumerate(names):
        if nm not in allowed:
            raise InputError(f"the header of {what} names only the columns {', '.join(allowed)}",
                             detail=f"line {hline}, column {j + 1}: {nm!r}")
        if names.count(nm) > 1:
            raise InputError(f"every column of {what} named once", detail=f"line {hline}: {nm!r} twice")
    missing = [c for c in TRANSIENT_COLUMNS if c not in names]
    if missing:
        raise InputError(f"the header of {what} has the columns {', '.join(TRANSIENT_COLUMNS)}",
                         detail=f"line {hline}: missing {', '.join(missing)}")
    data = {nm: [] for nm in names}
    for line, r in rows[1:]:
        if len(r) != len(names):
            raise InputError(f"every row of {what} has {len(names)} cells, as the header",
                             detail=f"line {line}: {len(r)} cells")
        for nm, cell in zip(names, r):
            text = cell.strip()
            try:
                v = float(text)
            except ValueError:
                raise InputError(f"every cell of {what} a number", detail=f"line {line}, column {nm}: "
                                 f"{text[:40]!r}") from None
            if not math.isfinite(v):
                raise InputError(f"every cell of {what} finite (no NaN or infinity)",
                                 detail=f"line {line}, column {nm}: {text[:40]!r}")
            data[nm].append(v)
    lines = [line for line, _ in rows[1:]]
    if len(lines) < 2:
        raise InputError(f"{what} has at least two rows of data (two travelled distances)",
                         detail=f"{len(lines)} row(s)")
    for i in range(1, len(lines)):
        if not data["s"][i] > data["s"][i - 1]:
            raise InputError(f"column s of {what} strictly increasing", detail=f"line {lines[i]}, column s: "
                             f"{data['s'][i]!r} after {data['s'][i - 1]!r}")
    for nm in ("Fz", "a"):
        if nm in data:
            for i, v in enumerate(data[nm]):
                if not v > 0:
                    raise InputError(f"column {nm} of {what} > 0", detail=f"line {lines[i]}, column {nm}: {v!r}")
    return {nm: np.asarray(v, float) for nm, v in data.items()}, lines


def _transient_run(args, data, tr, np):
    kyy = args.kyy if args.kyy is not None else args.k
    kxy = args.kxy if args.kxy is not None else 0.0
    k = args.k if args.kxy is None and args.kyy is None else np.array([[args.k, kxy], [kxy, kyy]])
    n, m = args.grid
    a0 = float(data["a"][0]) if "a" in data else args.a
    Fz0 = float(data["Fz"][0]) if "Fz" in data else args.Fz
    gs = args.grid_spin
    if gs == "auto":
        gs = tr.auto_grid_spin(args.theory, args.patch, a0, args.b, data["phi"], data["chi_gamma"], m=m)
    with np.errstate(all="ignore"):
        model = tr.TransientModel(args.theory, args.patch, mu=args.mu, k=k, a=a0, b=args.b, Fz=Fz0,
                                  pressure=args.pressure, grid=(n, m), grid_spin=gs)
        progress = None
        if not args.quiet and (args.json is not None or args.csv is not None):
            def progress(kk, total):
                print(f"\rstep {kk}/{total}", end="" if kk < total else "\n", file=sys.stderr, flush=True)
        r = tr.simulate(model, data["s"], data["sigma_x"], data["sigma_y"], data["phi"], data["chi_gamma"],
                        Fz=data.get("Fz"), a=data.get("a"), progress=progress)
    return r, Fz0, a0, kyy, kxy, gs


def _transient(args):
    import json

    import numpy as np

    from .errors import InputError
    from .outputs import check_file
    from .solvers import transient as tr

    # outputs checked before any work
    if args.json is not None:
        check_file(args.json, "the JSON output transient --json FILE")
    if args.csv is not None:
        check_file(args.csv, "the CSV output transient --csv FILE")
    data, lines = read_transient_csv(args.input)
    try:
        r, Fz0, a0, kyy, kxy, gs = _transient_run(args, data, tr, np)
    except InputError:
        raise
    except (MemoryError, OverflowError, FloatingPointError, ValueError, ZeroDivisionError) as exc:
        # not expected (the solver checks its input and itself); never a traceback
        print(f"error: the computation failed ({type(exc).__name__}: {exc}); please report this input",
              file=sys.stderr)
        return 2
    n, m = args.grid
    cols = ("s", "Fx", "Fy", "Mz", "sliding_fraction")
    arrs = [r.s, r.Fx, r.Fy, r.Mz, r.sliding_fraction]
    if not all(np.all(np.isfinite(v)) for v in arrs):  # the self-checks make this unreachable
        raise InputError("forces finite", detail="please report this input")
    if args.json is not None:
        out = {"theory": args.theory, "patch": args.patch, "pressure": args.pressure,
               "mu": args.mu if np.isfinite(args.mu) else "inf", "kxx": args.k, "kyy": kyy, "kxy": kxy,
               "Fz": Fz0, "a": a0, "b": args.b, "grid": [n, m], "grid_spin": gs, "rows": len(r.s)}
        out.update({c: v.tolist() for c, v in zip(cols, arrs)})
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(out, fh, indent=1, allow_nan=False)
    text = ",".join(cols) + "\n" + "".join(",".join(repr(float(v[i])) for v in arrs) + "\n"
                                           for i in range(len(r.s)))
    if args.csv is not None:
        with open(args.csv, "w", encoding="utf-8") as fh:
            fh.write(text)
    if args.json is None and args.csv is None:
        sys.stdout.write(text)
    return 0


def _grid_spin(text):
    """argparse type of --grid-spin: a real number (1/m) or 'auto'."""
    if text == "auto":
        return text
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number (1/m) or 'auto', got {text!r}") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"expected a finite number (1/m) or 'auto', got {text!r}")
    return v


def _grid(text):
    """argparse type of --grid: 'N,M' (columns, rows), N even >= 4, M >= 1."""
    parts = text.split(",")
    try:
        n, m = (int(p) for p in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected N,M (two integers: columns, rows), got {text!r}") from None
    if n < 4 or n % 2 or m < 1:
        raise argparse.ArgumentTypeError(f"expected N,M with N even >= 4 and M >= 1, got {text!r}")
    return n, m


def _figures(args):
    from .sphinx.figures import regenerate

    failed = regenerate(args.outdir, only=args.only, progress=not args.quiet)  # InputError: exit 2
    for name in failed:
        print(f"FAILED figure {name}", file=sys.stderr)
    return 1 if failed else 0


def _positive_int(text):
    """argparse type: an integer >= 1."""
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return v


def build_parser():
    p = argparse.ArgumentParser(prog="brushsym", description="Verify the claims of Romano et al. (2022), generate their evaluators, list the coverage of the paper.")
    sub = p.add_subparsers(dest="cmd", required=True)
    v = sub.add_parser("verify", help="run the claims")
    v.add_argument("--only", nargs="+", metavar="PATTERN",
                   help="claim ids (glob patterns) or equation numbers such as 42a or (42)")
    v.add_argument("--json", metavar="FILE",
                   help="write the results as JSON (the path is checked before any claim runs)")
    v.add_argument("--coverage", action="store_true",
                   help="list equations (1)-(87) with the claims covering them")
    v.add_argument("--quiet", action="store_true", help="no progress display")
    v.add_argument("-j", "--jobs", type=_positive_int, default=None, metavar="N",
                   help="worker processes (default: the cores of the machine; 1: one after the "
                        "other in this process)")
    v.add_argument("--no-cache", action="store_true",
                   help="compute every result (read nothing from the disk cache, write nothing)")
    v.add_argument("--clear-cache", action="store_true",
                   help="empty the disk cache and exit (given alone)")
    v.add_argument("--profile", action="store_true",
                   help="also list each claim's CPU time (process time of its worker), most first")
    v.set_defaults(fn=_verify)
    c = sub.add_parser("codegen", help="generate the NumPy and C evaluators into numeric/")
    c.add_argument("--check", action="store_true",
                   help="exit non-zero if the committed files are stale (write nothing)")
    c.add_argument("--outdir", default=None,
                   help="output folder (default: the numeric/ folder); checked before any work, "
                        "written all or none")
    c.set_defaults(fn=_codegen)
    cv = sub.add_parser("coverage", help="equations (1)-(87) and what covers them")
    cv.set_defaults(fn=_coverage)
    f = sub.add_parser("forces", help="steady-state forces and moment with limited friction (Figs. 1-2)")
    f.add_argument("--theory", choices=("classic", "exact"), default="classic")
    f.add_argument("--patch", choices=("rectangle", "ellipse"), default="rectangle")
    f.add_argument("--pressure", choices=("parabolic", "biparabolic", "paraboloid"), default="parabolic",
                   help="parabolic in x (Eq. 49 on every line), bi-parabolic, elliptical paraboloid (ellipse)")
    f.add_argument("--sigma-x", type=float, default=0.0, help="longitudinal slip (-)")
    f.add_argument("--sigma-y", type=float, default=0.0, help="lateral slip (-)")
    f.add_argument("--phi", type=float, default=0.0, help="spin (1/m)")
    f.add_argument("--chi-gamma", type=float, default=1.0, help="camber ratio (-), exact theory")
    f.add_argument("--mu", type=float, default=1.0,
                   help="friction coefficient (-); inf: full adhesion (written as \"inf\" in the JSON)")
    f.add_argument("--k", type=float, default=4.52e7, help="bristle stiffness k_xx (N/m^3)")
    f.add_argument("--kyy", type=float, default=None, help="k_yy (N/m^3), default k")
    f.add_argument("--kxy", type=float, default=None, help="k_xy = k_yx (N/m^3), default 0")
    f.add_argument("--Fz", type=float, default=3000.0, help="vertical load (N)")
    f.add_argument("--a", type=float, default=0.075, help="semilength of the patch (m)")
    f.add_argument("--b", type=float, default=0.05, help="semiwidth of the patch (m)")
    f.add_argument("--steps", type=_positive_int, default=None,
                   help="steps along each characteristic (even, >= 2; default brushsym.solvers.friction.DEFAULT_STEPS)")
    f.add_argument("--lines", type=_positive_int, default=None,
                   help="number of characteristics (>= 2; default brushsym.solvers.friction.DEFAULT_LINES)")
    f.add_argument("--json", action="store_true",
                   help="print JSON (inputs incl. kxx, kyy, kxy, steps, lines; Fx, Fy, Mz, sliding_fraction)")
    # negative values in every float notation (-1e-15, -.5, -inf) are values, not options
    import re
    f._negative_number_matcher = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|infinity|nan)$", re.I)
    f._has_negative_number_optionals = []
    f.set_defaults(fn=_forces)
    t = sub.add_parser("transient", help="transient forces and moment over a manoeuvre (CSV of the inputs over s)")
    t.add_argument("input", metavar="INPUT.csv",
                   help="CSV with a header and the columns s, sigma_x, sigma_y, phi, chi_gamma (Fz, a optional)")
    out = t.add_mutually_exclusive_group()
    out.add_argument("--json", metavar="OUT", default=None, help="write the inputs and the output columns as JSON")
    out.add_argument("--csv", metavar="OUT", default=None,
                     help="write the rows s, Fx, Fy, Mz, sliding_fraction as CSV (default: to the standard output)")
    t.add_argument("--theory", choices=("classic", "exact"), default="classic")
    t.add_argument("--patch", choices=("rectangle", "ellipse"), default="rectangle")
    t.add_argument("--pressure", choices=("parabolic", "biparabolic", "paraboloid"), default="parabolic",
                   help="parabolic in x (Eq. 49 on every line), bi-parabolic, elliptical paraboloid (ellipse)")
    t.add_argument("--mu", type=float, default=1.0, help="friction coefficient (-); inf: full adhesion")
    t.add_argument("--k", type=float, default=4.52e7, help="bristle stiffness k_xx (N/m^3)")
    t.add_argument("--kyy", type=float, default=None, help="k_yy (N/m^3), default k")
    t.add_argument("--kxy", type=float, default=None, help="k_xy = k_yx (N/m^3), default 0")
    t.add_argument("--Fz", type=float, default=3000.0, help="vertical load (N), unless the file has a column Fz")
    t.add_argument("--a", type=float, default=0.075, help="semilength of the patch (m), unless the file has a column a")
    t.add_argument("--b", type=float, default=0.05, help="semiwidth of the patch (m)")
    t.add_argument("--grid", type=_grid, default=(64, 16), metavar="N,M",
                   help="columns along each row (even) and rows across the patch (default 64,16)")
    t.add_argument("--grid-spin", type=_grid_spin, default=0.0, metavar="X|auto",
                   help="exact theory: the camber spin chi_gamma phi (1/m) whose arcs the rows follow (steps at that "
                        "spin need no interpolation across the rows; on the rectangle at least 16 rows); auto: the "
                        "most frequent camber spin of the steps (0 where not admissible); default 0: straight rows")
    t.add_argument("--quiet", action="store_true", help="no progress display")
    t._negative_number_matcher = f._negative_number_matcher
    t._has_negative_number_optionals = []
    t.set_defaults(fn=_transient)
    g = sub.add_parser("figures", help="regenerate every figure of the documentation into a folder")
    g.add_argument("outdir", metavar="DIR", help="output folder (created; checked before any figure)")
    g.add_argument("--only", nargs="+", metavar="PATTERN", help="figure names (glob patterns)")
    g.add_argument("--quiet", action="store_true", help="no progress display")
    g.set_defaults(fn=_figures)
    return p


def main(argv=None):
    """Run the command of ``argv`` (default ``sys.argv[1:]``); its exit status.

    0: success; 1: a claim, a figure or the check of the generated code failed; 2: a bad
    argument, found before any long work starts: an :class:`~brushsym.errors.InputError`
    printed as ``error: ...`` naming the violated condition, or a usage error, which argparse
    prints (``brushsym CMD: error: ...``) before raising ``SystemExit(2)``."""
    import warnings

    from .verification.cache import CacheWarning
    from .errors import InputError

    args = build_parser().parse_args(argv)  # a usage error: argparse prints it, SystemExit(2)
    shown = warnings.showwarning

    def show(message, category, *rest, **kw):
        if issubclass(category, CacheWarning):
            print(f"warning: {message}; results are computed, not cached", file=sys.stderr)
        else:
            shown(message, category, *rest, **kw)

    warnings.showwarning = show
    try:
        return args.fn(args)
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    finally:
        warnings.showwarning = shown


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
