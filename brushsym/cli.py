"""The ``brushsym`` command line.

``brushsym verify``   run the claims, print a table, optionally write JSON;
``brushsym codegen``  (re)generate the NumPy and C evaluators under numeric/;
``brushsym coverage`` list the paper's equations with what covers them.
"""

from __future__ import annotations

import argparse
import sys


def _verify(args):
    from .coverage import format_coverage
    from .verify import console_progress, format_table, run_claims, write_json

    if args.coverage:
        print(format_coverage())
        return 0
    results = run_claims(args.only or None, progress=None if args.quiet else console_progress())
    if not results:
        print(f"no claim matches {args.only}", file=sys.stderr)
        return 2
    print(format_table(results))
    failed = [r for r in results if not r.ok]
    for r in failed:
        for c in r.checks:
            if not c.ok:
                print(f"FAILED {r.id}: {c.name}: {c.detail}", file=sys.stderr)
    if args.json:
        write_json(results, args.json)
    total = sum(r.seconds for r in results)
    print(f"{len(results) - len(failed)} passed, {len(failed)} failed ({total:.1f} s)")
    return 1 if failed else 0


def _codegen(args):
    from .codegen.generate import main as codegen_main

    return codegen_main(check=args.check, outdir=args.outdir)


def _coverage(args):
    from .coverage import format_coverage

    print(format_coverage())
    return 0


def build_parser():
    p = argparse.ArgumentParser(prog="brushsym", description="Verify the claims of Romano et al. (2022), generate their evaluators, list the coverage of the paper.")
    sub = p.add_subparsers(dest="cmd", required=True)
    v = sub.add_parser("verify", help="run the claims")
    v.add_argument("--only", nargs="+", metavar="PATTERN",
                   help="claim ids (glob patterns) or equation numbers such as 42a or (42)")
    v.add_argument("--json", metavar="FILE", help="write the results as JSON")
    v.add_argument("--coverage", action="store_true",
                   help="list equations (1)-(87) with the claims covering them")
    v.add_argument("--quiet", action="store_true", help="no progress display")
    v.set_defaults(fn=_verify)
    c = sub.add_parser("codegen", help="generate the NumPy and C evaluators into numeric/")
    c.add_argument("--check", action="store_true",
                   help="exit non-zero if the committed files are stale (write nothing)")
    c.add_argument("--outdir", default=None, help="output folder (default: the numeric/ folder)")
    c.set_defaults(fn=_codegen)
    cv = sub.add_parser("coverage", help="equations (1)-(87) and what covers them")
    cv.set_defaults(fn=_coverage)
    return p


def main(argv=None):
    args = build_parser().parse_args(argv)
    return args.fn(args)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
