"""Closed-form transient sliding solutions (Sect. 4.2) against the bristle simulator, at equal
accuracy.

Run from the repository root::

    .venv/bin/python benchmarks/bench_sliding.py [--points N] [--repeat R] [--tol T] [--ref-points M]

The task: the lateral deflection u_y of the thin tyre (parabola 49, the parameters of
brushsym.sphinx.plots.sect4_2) at N random points xi of the patch at one travelled distance s = 2a/3,
after a step to (a) pure lateral slip, (b) pure spin, (c) combined slip and spin, from an
admissible oscillating initial condition.  The reference is the claim's SymPy expression
evaluated with mpmath at 30 digits on a subset of the points.

* closed form: the generated NumPy function ``sliding_u_<case>`` and the generated C function
  (ctypes; the IC as a C table on 4001 nodes interpolated linearly, ``brushsym_table1_eval``,
  and the NumPy IC as the same piecewise-linear table, so that both evaluate the same problem);
* simulator: :func:`brushsym.solvers.sliding.simulate_thin_tyre` with the bristle spacing halved
  until its linear interpolation at the N points is within ``--tol`` (relative to mu q_z^*/k) of
  the reference, then timed at that spacing.

It prints the time of each, the accuracy each reached, and the ratio simulator / closed form
(> 1: the closed form is faster), measured in the same run.  It only prints; nothing is asserted.
"""

from __future__ import annotations

import argparse
import tempfile
import time

import mpmath
import numpy as np
import sympy as sp

from brushsym.symbolic import symbols as S
from brushsym.verification.claims import REGISTRY
from brushsym.codegen.cbuild import CLibrary, compile_library
from brushsym.numeric import brushsym_numeric as bn
from brushsym.sphinx.plots.sect4_2 import A, K, MU, QZ_STAR
from brushsym.solvers.sliding import parabola, simulate_thin_tyre

REGISTRY.load()
import brushsym.derivations.sect4_2_sliding as D  # noqa: E402

Q = parabola(QZ_STAR, A)
PCR = 2 * MU * QZ_STAR / (K * A * A)
UB = MU * QZ_STAR / K
CASES = {"lateral": (0.04, 0.0), "spin": (0.0, 0.8 * PCR), "combined": (0.02, -0.6 * PCR)}
GRID = np.linspace(0, 2 * A, 4001)


def ic_smooth(z):
    return -0.7 * MU * Q(z) / K * np.cos(25 * np.asarray(z, float))


TABLE = ic_smooth(GRID)


def ic_table(z):
    return np.interp(z, GRID, TABLE)


def best(fn, repeat):
    t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        t.append(time.perf_counter() - t0)
    return min(t)


def reference(case, xi, s, sy, ph):
    u, _, _ = D.global_solution(case)
    if case == "lateral":
        u = u.subs(S.u_y0(S.xi - S.s, S.eta), S.u_y0(S.xi - S.s)).subs(S.q_z(S.xi, S.eta), D.parabola())
    # the IC of the closed forms is the linear table: evaluate it exactly (in double, exact nodes)
    f = sp.lambdify([S.xi, S.s, S.sigma_y, S.phi, S.a, S.k, S.mu, S.qz_star], u,
                    modules=[{"u_y0": lambda z: mpmath.mpf(float(ic_table(float(z))))}, "mpmath"])
    with mpmath.workdps(30):
        return np.array([float(f(*(mpmath.mpf(float(v)) for v in (x, s, sy, ph, A, K, MU, QZ_STAR))))
                         for x in xi])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--tol", type=float, default=1e-4)
    ap.add_argument("--ref-points", type=int, default=200)
    args = ap.parse_args()
    rng = np.random.default_rng(3)
    xi = np.sort(rng.uniform(0, 2 * A, args.points))
    s = 2 * A / 3
    lib = CLibrary(compile_library(tempfile.mkdtemp()))
    cb, ctx = lib.table1(TABLE, 0.0, GRID[1] - GRID[0])
    print(f"u_y at {args.points} random points, s = 2a/3, a = {A} m, k = {K:g}, mu = {MU:g}, "
          f"q_z^* = {QZ_STAR:.0f} Pa (phi_cr = {PCR:.4f} 1/m); errors relative to mu q_z^*/k on "
          f"{args.ref_points} of the points (mpmath, 30 digits); best of {args.repeat}")
    print(f"{'case':9s} {'method':34s} {'time (ms)':>10s} {'rel. error':>11s} {'sim/this':>9s}")
    sub = np.linspace(0, args.points - 1, args.ref_points).astype(int)
    for case, (sy, ph) in CASES.items():
        kargs = [xi, s] + ([sy] if case != "spin" else []) + ([ph] if case != "lateral" else [])
        kargs += [A, K, MU, QZ_STAR]
        ref = reference(case, xi[sub], s, sy, ph)
        fn = getattr(bn, f"sliding_u_{case}")
        t_np = best(lambda: fn(*kargs, lambda z: (ic_table(z),)), args.repeat)
        e_np = np.max(np.abs(fn(*kargs, lambda z: (ic_table(z),)).uy[sub] - ref)) / UB
        t_c = best(lambda: lib.call(f"sliding_u_{case}", *kargs, callbacks=[cb], contexts=[ctx]),
                   args.repeat)
        e_c = np.max(np.abs(lib.call(f"sliding_u_{case}", *kargs, callbacks=[cb],
                                     contexts=[ctx])[0][sub] - ref)) / UB
        # simulator: halve the spacing until the interpolated field meets the tolerance
        n = 16
        while True:
            sn = simulate_thin_tyre(sy, ph, Q, MU, K, A, 2 * A / n, [s], ic_table)[0]
            e_sim = np.max(np.abs(sn.at(xi[sub]) - ref)) / UB
            if e_sim <= args.tol or n > 2 ** 15:
                break
            n *= 2
        t_sim = best(lambda: simulate_thin_tyre(sy, ph, Q, MU, K, A, 2 * A / n, [s], ic_table)[0].at(xi),
                     args.repeat)
        for name, t, e in ((f"closed form, NumPy", t_np, e_np), ("closed form, C (table IC)", t_c, e_c),
                           (f"simulator, {n} bristles", t_sim, e_sim)):
            print(f"{case:9s} {name:34s} {1e3 * t:10.3f} {e:11.2e} {t_sim / t:9.1f}")


if __name__ == "__main__":
    main()
