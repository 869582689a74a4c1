"""Forces of the exact theory: accuracy of the fixed Gauss-Legendre rule of the generated
evaluators and their throughput (NumPy and C), measured in the same run.

Prints, and asserts nothing:

* the worst normwise error of ``exact_forces_<patch>`` (fixed rule) against the same density
  summed on a 48 x 48 rule, over seeded parameter points of the steady-state kernels' domain
  (``physical_sample``: spins up to 20 1/m, b |phi_gamma| up to 0.99, one point in six each with
  phi = 0, chi_gamma = 0, chi_gamma = 1, phi ~ 1e-9), overall and for b |phi_gamma| <= 0.7;
* the time per point of the NumPy and C drivers, and the ratio C/NumPy.

Run: ``.venv/bin/python benchmarks/bench_exact_forces.py [--points N]``.
"""

import argparse
import tempfile
import time

import numpy as np

from brushsym.codegen.cbuild import CLibrary, compile_library
from brushsym.derivations.appA_exact_patches import physical_sample
from brushsym.numeric import brushsym_numeric as bn


def high_order(patch, args, order=48):
    xs, ws = np.polynomial.legendre.leggauss(order)
    T, U = (v.ravel() for v in np.meshgrid(xs, xs, indexing="ij"))
    W = np.outer(ws, ws).ravel()
    dens = getattr(bn, f"exact_forces_{patch}_density")
    out = np.empty((3, len(args[0])))
    for i in range(len(args[0])):
        out[:, i] = [c @ W for c in dens(T, U, *[v[i] for v in args])]
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=300)
    n = ap.parse_args().points
    with tempfile.TemporaryDirectory() as tmp:
        lib = CLibrary(compile_library(tmp))
        for patch in ("rectangle", "ellipse"):
            _, _, sx, sy, ph, cg, a, b = physical_sample(patch, n, 20240601)
            args = (sx, sy, ph, cg, np.full(n, 1e6), a, b)
            t0 = time.perf_counter()
            got = np.array(getattr(bn, f"exact_forces_{patch}")(*args))
            t_np = time.perf_counter() - t0
            t0 = time.perf_counter()
            gc = np.array(lib.call(f"exact_forces_{patch}", *args))
            t_c = time.perf_counter() - t0
            ref = high_order(patch, args)
            err = np.max(np.abs(got - ref), axis=0) / np.max(np.abs(ref), axis=0)
            mod = b * np.abs(cg * ph) <= 0.7
            print(f"{patch}: {n} points; worst normwise error vs 48x48 rule {err.max():.2e} "
                  f"(b|phi_gamma| <= 0.7: {err[mod].max():.2e} on {mod.sum()} points); "
                  f"C - NumPy {np.max(np.abs(gc - got) / np.max(np.abs(got), axis=0)):.1e}")
            print(f"    NumPy {t_np / n * 1e6:.0f} us/point, C {t_c / n * 1e6:.0f} us/point, "
                  f"NumPy/C time ratio {t_np / t_c:.1f}")


if __name__ == "__main__":
    main()
