"""Cost per point of the arbitrary-precision reference solver
(:mod:`brushsym.solvers.mp_reference`).

Run from the repository root::

    .venv/bin/python benchmarks/bench_mp_reference.py [--cases N] [--points P] [--dps 30 50]

For N random parameter sets (default 12; seeded) in the ranges
a in [0.05, 0.2] m, b in [0.05, 0.1] m, |phi| <= 20 1/m, chi_gamma in [0, 1],
|sigma_x|, |sigma_y| <= 0.3, keeping b |phi_gamma| <= 0.9 (condition
(54a)/(54b) with a margin), and both patches, it solves P random points of the
patch (default 5) in the steady state and P more at a random s in [0, 2a]
with a polynomial initial condition, at each requested number of digits.  It
prints the mean and the largest time per point and the largest distance
between the end of the forward trajectory and the query point (``closure``).

It only prints; nothing is asserted.
"""

from __future__ import annotations

import argparse
import math
import random
import statistics
import time

import mpmath

from brushsym.solvers.mp_reference import MPReference


def ic(x, y):
    return mpmath.mpf("0.002") * (1 - x) * (1 + y), mpmath.mpf("0.001") * x * y


def draw_case(rng):
    while True:
        a, b = rng.uniform(0.05, 0.2), rng.uniform(0.05, 0.1)
        phi = rng.uniform(-20.0, 20.0)
        cg = rng.uniform(0.0, 1.0)
        if b * abs(cg * phi) <= 0.9:
            return dict(a=a, b=b, sigma_x=rng.uniform(-0.3, 0.3), sigma_y=rng.uniform(-0.3, 0.3),
                        phi=phi, chi_gamma=cg)


def draw_point(rng, patch, a, b):
    if patch == "rectangle":
        return rng.uniform(-a, a), rng.uniform(-b, b)
    r, th = math.sqrt(rng.random()), rng.uniform(0.0, 2 * math.pi)
    return a * r * math.cos(th), b * r * math.sin(th)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=12)
    ap.add_argument("--points", type=int, default=5)
    ap.add_argument("--dps", type=int, nargs="+", default=[30, 50])
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args(argv)
    print(f"mpmath {mpmath.__version__}, backend {mpmath.libmp.BACKEND}")
    for dps in args.dps:
        rng = random.Random(args.seed)
        for patch in ("rectangle", "ellipse"):
            times, closure = {"steady": [], "transient": []}, 0.0
            for _ in range(args.cases):
                case = draw_case(rng)
                solver = MPReference(patch, case["a"], case["b"], case["sigma_x"], case["sigma_y"],
                                     case["phi"], case["chi_gamma"], dps=dps)
                for kind in times:
                    for _ in range(args.points):
                        x, y = draw_point(rng, patch, case["a"], case["b"])
                        s = None if kind == "steady" else rng.uniform(0.0, 2 * case["a"])
                        t0 = time.perf_counter()
                        res = solver.solve(x, y, s, ic)
                        times[kind].append(time.perf_counter() - t0)
                        closure = max(closure, float(res.closure))
            for kind, ts in times.items():
                print(f"dps {dps:3d}  {patch:9s}  {kind:9s}  {len(ts):4d} points: "
                      f"mean {1e3 * statistics.mean(ts):6.1f} ms, max {1e3 * max(ts):6.1f} ms")
            print(f"dps {dps:3d}  {patch:9s}  largest closure {closure:.1e} m")


if __name__ == "__main__":
    main()
