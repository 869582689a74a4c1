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
the value.  Then the same for the references of the steady state of the exact theory
(tests/test_exact.py: the regular form with the special functions at 50 digits, by mpmath's
lambdify and by :func:`brushsym.symbolic.arb.lambdify` / :func:`brushsym.symbolic.arb.evaluate`)
on ``--steady`` seeded points per patch (default 200; 0 skips it).  It only prints; nothing is
asserted.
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
    ap.add_argument("--steady", type=int, default=200)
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
    if opts.steady:
        steady(opts.steady, opts.dps)


def steady(m, dps):
    import sympy as sp

    import brushsym.derivations.appA_exact_patches as A
    from brushsym.symbolic.special import MPMATH_NAMESPACE
    from test_exact import SYMS

    print(f"\nsteady state u of the exact theory, {m} seeded points per patch, {dps} digits "
          f"(evaluation only; the lambdify of each is printed apart)")
    print(f"{'patch':10s} {'mpmath CPU s':>13s} {'arb CPU s':>10s} {'ratio':>7s} "
          f"{'worst rel. disagreement':>24s}")
    bits = arb_ref.bits_for_digits(dps)
    for patch in ("rectangle", "ellipse"):
        args = A.physical_sample(patch, m, 11)
        _, u = A.regular_solution(patch, special=True, params="paper")
        t0 = time.process_time()
        f = sp.lambdify(SYMS, [u[0], u[1]], modules=[MPMATH_NAMESPACE, "mpmath"])
        t1 = time.process_time()
        g = arb_ref.lambdify(SYMS, [u[0], u[1]])
        t2 = time.process_time()
        points = [[float(c[i]) for c in args] for i in range(len(args[0]))]
        with mpmath.workdps(dps):
            old = [[float(v) for v in f(*[mpmath.mpf(v) for v in pt])] for pt in points]
        t3 = time.process_time()
        new = [arb_ref.evaluate(g, pt, bits)[0] for pt in points]
        t4 = time.process_time()
        worst = max(float(np.hypot(o[0] - n[0], o[1] - n[1]) / max(np.hypot(*o), 1e-300))
                    for o, n in zip(old, new))
        print(f"{patch:10s} {t3 - t2:13.3f} {t4 - t3:10.3f} {(t3 - t2) / (t4 - t3):7.1f} "
              f"{worst:24.3g}   (lambdify: mpmath {t1 - t0:.2f} s, arb {t2 - t1:.2f} s)")


if __name__ == "__main__":
    main()
