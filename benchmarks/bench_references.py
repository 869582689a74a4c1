"""High-precision references of the special functions: mpmath versus arb balls.

Run from the repository root::

    .venv/bin/python benchmarks/bench_references.py [--points N] [--dps D]

On the same N seeded points per function (default 2000; the point sets of
tests/test_special.py), the references the accuracy tests compare with, as double-doubles:
by the mpmath implementations of :mod:`brushsym.symbolic.special` at D digits (default 50), and
by :func:`brushsym.symbolic.arb.references` (python-flint's arb balls, each certified by interval
arithmetic to a relative radius below 10**-D).  It prints, for each function, the CPU time of
each (process time, in this one process, one after the other: on a shared machine the ratio is
the figure to read), their ratio, and the worst disagreement of the two references relative to
the value.  It only prints; nothing is asserted.
"""

from __future__ import annotations

import argparse
import pathlib
import sys
import time

import mpmath
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from test_special import MP, SEED, _dd, sample_points  # noqa: E402

from brushsym.symbolic import arb as arb_ref  # noqa: E402


def mp_references(name, args, dps):
    cols = [[] for _ in range(4)]
    with mpmath.workdps(dps):
        for vals in zip(*(np.asarray(a).tolist() for a in args)):
            v = MP[name](*vals)
            for c, w in zip(cols, _dd(mpmath.re(v)) + _dd(mpmath.im(v))):
                c.append(w)
    return np.array(cols)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=2000)
    ap.add_argument("--dps", type=int, default=50)
    opts = ap.parse_args(argv)
    pts = sample_points(np.random.default_rng(SEED), opts.points)
    print(f"{opts.points} seeded points per function, {opts.dps} digits "
          f"(arb: relative radius below 2**-{arb_ref.bits_for_digits(opts.dps)})")
    print(f"{'function':10s} {'mpmath CPU s':>13s} {'arb CPU s':>10s} {'ratio':>7s} "
          f"{'worst rel. disagreement':>24s}")
    tot_mp = tot_arb = 0.0
    for name, args in pts.items():
        t0 = time.process_time()
        old = mp_references(name, args, opts.dps)
        t1 = time.process_time()
        new = arb_ref.references(name, args, dps=opts.dps)
        t2 = time.process_time()
        worst = 0.0
        for h in (0, 2):
            diff = np.abs((old[h] - new[h]) + (old[h + 1] - new[h + 1]))
            with np.errstate(divide="ignore", invalid="ignore"):
                rel = np.where(diff <= 1e-323, 0.0, diff / np.abs(old[h]))
            worst = max(worst, float(np.nanmax(rel)))
        tot_mp, tot_arb = tot_mp + t1 - t0, tot_arb + t2 - t1
        print(f"{name:10s} {t1 - t0:13.3f} {t2 - t1:10.3f} {(t1 - t0) / (t2 - t1):7.1f} {worst:24.3g}")
    print(f"{'all':10s} {tot_mp:13.3f} {tot_arb:10.3f} {tot_mp / tot_arb:7.1f}")


if __name__ == "__main__":
    main()
