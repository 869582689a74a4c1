"""Speed and accuracy of the NumPy transient solver (brushsym.solvers.transient).

Prints, for each theory on the Figs. 1-2 tyre (rectangle, parabolic pressure, mu = 1,
phi = 3.33 1/m, chi_gamma = 0.9, sigma = (-0.1, 0.05)), the steps per second of the NumPy step
against the grid size (ds = 2a/n), and the relative error of the steady force vector reached by a
run against the converged solution (brushsym.solvers.friction.steady_state at 512 steps): the
grid needed for 1e-3 |F|.  Prints only; asserts nothing (the machine may be loaded).
Run: python benchmarks/bench_transient.py
"""

import math
import time

import numpy as np

from brushsym.solvers import friction as fr
from brushsym.solvers import transient as tr

P = dict(Fz=3000.0, a=0.075, b=0.05, mu=1.0, k=4.52e7)
SX, SY, PHI, CG = -0.1, 0.05, 3.33, 0.9
GRIDS = ((16, 8), (32, 8), (32, 16), (64, 16), (64, 32), (128, 32))


def main():
    print(f"{'theory':8s} {'grid n x m':>11s} {'nodes':>6s} {'steps/s':>9s} {'|dF|/|F|':>10s}")
    for theory in ("classic", "exact"):
        ref = fr.steady_forces(theory, "rectangle", SX, SY, PHI, CG, pressure="parabolic", n=512, **P)
        F = math.hypot(ref[0], ref[1])
        for n, m in GRIDS:
            M = tr.TransientModel(theory, "rectangle", grid=(n, m), **P)
            steps = (n + 4) if theory == "classic" else int(2.6 * n)
            s = np.arange(steps + 1) * (2 * P["a"] / n)
            t0 = time.perf_counter()
            r = tr.simulate(M, s, SX, SY, PHI, CG)
            dt = time.perf_counter() - t0
            err = math.hypot(r.Fx[-1] - ref[0], r.Fy[-1] - ref[1]) / F
            print(f"{theory:8s} {n:5d} x {m:3d} {(n + 1) * m:6d} {steps / dt:9.1f} {err:10.2e}")


if __name__ == "__main__":
    main()
