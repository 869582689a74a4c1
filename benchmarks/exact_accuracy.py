"""Accuracy and throughput of the generated evaluators of the exact theory (Sect. 3, App. A).

Run from the repository root::

    .venv/bin/python benchmarks/exact_accuracy.py [--points N] [--repeat R]

Accuracy: N seeded points per patch (default 10^5) of the steady state u^- -- points of the
patch, slips in [-0.3, 0.3], spins in [-20, 20] 1/m with b |phi_gamma| < 0.99, and one point in
six each with phi = 0, chi_gamma = 0, chi_gamma = 1, phi ~ 1e-9 -- evaluated by the generated
NumPy and C functions and by mpmath at 50 digits from the same (proved-equal) regular form with
the arbitrary-precision special functions.  It prints the worst normwise error
||u - u_ref|| / ||u_ref|| and counts NaN/Inf (target: <= 1e-12, none).

Throughput: on 10^6 points of the rectangle, the generated C function (gcc -O2, one core),
the generated NumPy function and sympy.lambdify (numpy) of the paper's form (62)-(64) over the
regions (57) at phi = 3.33 1/m, chi_gamma = 0.9 (nonzero spins: the paper's form is singular
otherwise), as points per second and the ratio to lambdify (targets: C >= 1e7 points/s,
NumPy >= 3x lambdify).  It only prints; nothing is asserted.
"""

from __future__ import annotations

import argparse
import tempfile
import time
import warnings

import mpmath
import numpy as np
import sympy as sp

from brushsym import symbols as S
from brushsym.claims import REGISTRY
from brushsym.codegen.cbuild import CLibrary, compile_library
from brushsym.numeric import brushsym_numeric as bn
from brushsym.special import MPMATH_NAMESPACE

SYMS = [S.x, S.y, S.sigma_x, S.sigma_y, S.phi, S.chi_gamma, S.a, S.b]


def sample(patch, n, seed=20221213):
    from brushsym.derivations.appA_exact_patches import physical_sample
    return physical_sample(patch, n, seed)


def reference(patch):
    import brushsym.derivations.appA_exact_patches as A
    _, u = A.regular_solution(patch, special=True, params="paper")
    return sp.lambdify(SYMS, [u[0], u[1]], modules=[MPMATH_NAMESPACE, "mpmath"])


def accuracy(patch, n, lib):
    args = sample(patch, n)
    fn = getattr(bn, f"exact_u_steady_{patch}")
    r = fn(*args)
    un = np.stack([r.ux, r.uy], axis=1)
    uc = np.empty((n, 2))
    cres = lib.call(f"exact_u_steady_{patch}", *args)
    uc[:, 0], uc[:, 1] = cres[0], cres[1]
    f = reference(patch)
    worst_n = worst_c = 0.0
    t0 = time.perf_counter()
    with mpmath.workdps(50):
        for i in range(n):
            ref = f(*[mpmath.mpf(float(v[i])) for v in args])
            ref = np.array([float(ref[0]), float(ref[1])])
            nr = np.linalg.norm(ref)
            if nr == 0:
                en = np.linalg.norm(un[i]); ec = np.linalg.norm(uc[i])
            else:
                en = np.linalg.norm(un[i] - ref) / nr; ec = np.linalg.norm(uc[i] - ref) / nr
            worst_n, worst_c = max(worst_n, en), max(worst_c, ec)
    bad = int((~np.isfinite(un)).sum() + (~np.isfinite(uc)).sum())
    print(f"{patch:9s}: {n} points, worst normwise error NumPy {worst_n:.2e}, C {worst_c:.2e} "
          f"(target 1e-12), non-finite values: {bad}; reference in {time.perf_counter() - t0:.0f} s")


def best(fn, repeat):
    fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def throughput(n, repeat, lib):
    import brushsym.derivations.appA_exact_patches as A
    rng = np.random.default_rng(7)
    a, b = 0.075, 0.05
    x, y = rng.uniform(-a, a, n), rng.uniform(-b, b, n)
    sc = dict(sigma_x=0.05, sigma_y=-0.04, phi=3.33, chi_gamma=0.9)
    paper = A.paper_solution("rectangle").subs({S.phi_gamma: S.chi_gamma * S.phi,
                                                S.phi_psi: (1 - S.chi_gamma) * S.phi})
    lam = sp.lambdify(SYMS, [paper[0], paper[1]], modules="numpy")
    full = [np.full(n, v) for v in (sc["sigma_x"], sc["sigma_y"], sc["phi"], sc["chi_gamma"], a, b)]

    def run_lam():
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            return lam(x, y, *full)

    t_lam = best(run_lam, repeat)
    t_np = best(lambda: bn.exact_u_steady_rectangle(x, y, *full), repeat)
    t_c = best(lambda: lib.call("exact_u_steady_rectangle", x, y, *full), repeat)
    # agreement of the three on these points
    ref = np.array(run_lam())
    got = bn.exact_u_steady_rectangle(x, y, *full)
    dev = np.max(np.abs(np.stack([got.ux, got.uy]) - ref)) / np.max(np.abs(ref))
    print(f"rectangle u^-, {n} points (best of {repeat}); max deviation NumPy vs paper form {dev:.1e}")
    for name, t in (("sympy.lambdify (paper's form)", t_lam), ("generated NumPy", t_np), ("generated C", t_c)):
        print(f"  {name:30s} {n / t:12.3e} points/s   {t_lam / t:6.2f} x lambdify")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=100_000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--throughput-points", type=int, default=1_000_000)
    args = ap.parse_args(argv)
    REGISTRY.load()
    with tempfile.TemporaryDirectory() as tmp:
        lib = CLibrary(compile_library(tmp))
        throughput(args.throughput_points, args.repeat, lib)
        for patch in ("rectangle", "ellipse"):
            accuracy(patch, args.points, lib)


if __name__ == "__main__":
    main()
