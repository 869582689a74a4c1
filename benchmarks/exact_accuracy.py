"""Accuracy and throughput of the generated evaluators of the exact theory (Sect. 3, App. A).

Run from the repository root::

    .venv/bin/python benchmarks/exact_accuracy.py [--points N] [--repeat R] [--cache DIR]
        [--only throughput|accuracy]

Accuracy: N seeded points per patch (default 10^5) of the steady state u^- -- points of the
patch, slips in [-0.3, 0.3], spins in [-20, 20] 1/m with b |phi_gamma| < 0.99, and one point in
six each with phi = 0, chi_gamma = 0, chi_gamma = 1, phi ~ 1e-9 -- evaluated by the generated
NumPy and C functions and by mpmath at 50 digits from the same (proved-equal) regular form with
the arbitrary-precision special functions.  It prints the worst normwise error
||u - u_ref|| / ||u_ref|| of each backend, with the point where it occurs, and counts NaN/Inf
(target: <= 1e-12, none).  ``--cache DIR`` keeps the reference values (about 7 ms a point) for
later runs on the same points.

Throughput: on 10^6 points of the rectangle, the generated C function (gcc -O2, one core),
the generated NumPy function and sympy.lambdify (numpy) of the paper's form (62)-(64) over the
regions (57) at phi = 3.33 1/m, chi_gamma = 0.9 (nonzero spins: the paper's form is singular
otherwise), as points per second and the ratio to lambdify (targets: C >= 1e7 points/s,
NumPy >= 3x lambdify), from the wall time and from the CPU time of the calling thread (the same
on an idle machine; on a shared one the CPU time is the cost on one core).  It only prints;
nothing is asserted.
"""

from __future__ import annotations

import argparse
import tempfile
import time
import warnings

import mpmath
import numpy as np
import sympy as sp

from brushsym.symbolic import symbols as S
from brushsym.verification.claims import REGISTRY
from brushsym.codegen.cbuild import CLibrary, compile_library
from brushsym.numeric import brushsym_numeric as bn
from brushsym.symbolic.special import MPMATH_NAMESPACE

SYMS = [S.x, S.y, S.sigma_x, S.sigma_y, S.phi, S.chi_gamma, S.a, S.b]
NAMES = ["x", "y", "sigma_x", "sigma_y", "phi", "chi_gamma", "a", "b"]


def sample(patch, n, seed=20221213):
    from brushsym.derivations.appA_exact_patches import physical_sample
    return physical_sample(patch, n, seed)


def reference(patch):
    import brushsym.derivations.appA_exact_patches as A
    _, u = A.regular_solution(patch, special=True, params="paper")
    return sp.lambdify(SYMS, [u[0], u[1]], modules=[MPMATH_NAMESPACE, "mpmath"])


def reference_values(patch, args, cache=None):
    """(n, 2) array of u^- at 50 digits, rounded; cached in ``cache`` (a folder) if given, keyed
    by the patch and a hash of the inputs (the reference does not depend on the evaluators)."""
    import hashlib
    from pathlib import Path

    key = hashlib.sha256(b"".join(np.ascontiguousarray(v, dtype=np.float64).tobytes() for v in args))
    path = Path(cache) / f"exact_ref_{patch}_{key.hexdigest()[:16]}.npy" if cache else None
    if path is not None and path.exists():
        return np.load(path), 0.0
    f = reference(patch)
    n = len(args[0])
    out = np.empty((n, 2))
    t0 = time.perf_counter()
    with mpmath.workdps(50):
        for i in range(n):
            ref = f(*[mpmath.mpf(float(v[i])) for v in args])
            out[i] = float(ref[0]), float(ref[1])
    elapsed = time.perf_counter() - t0
    if path is not None:
        path.parent.mkdir(parents=True, exist_ok=True)
        np.save(path, out)
    return out, elapsed


def accuracy(patch, n, lib, cache=None):
    args = sample(patch, n)
    fn = getattr(bn, f"exact_u_steady_{patch}")
    r = fn(*args)
    un = np.stack([r.ux, r.uy], axis=1)
    cres = lib.call(f"exact_u_steady_{patch}", *args)
    uc = np.stack([cres[0], cres[1]], axis=1)
    ref, elapsed = reference_values(patch, args, cache)
    nr = np.linalg.norm(ref, axis=1)
    bad = int((~np.isfinite(un)).sum() + (~np.isfinite(uc)).sum())
    phi, cg = args[4], args[5]
    kinds = (f"phi = 0: {np.count_nonzero(phi == 0)}, |phi| <= 1e-8: "
             f"{np.count_nonzero((phi != 0) & (np.abs(phi) <= 1e-8))}, chi_gamma = 0: "
             f"{np.count_nonzero(cg == 0)}, chi_gamma = 1: {np.count_nonzero(cg == 1)}")
    line = [f"{patch:9s}: {n} points ({kinds})"]
    for name, u in (("NumPy", un), ("C", uc)):
        err = np.where(nr == 0, np.linalg.norm(u, axis=1),
                       np.linalg.norm(u - ref, axis=1) / np.where(nr == 0, 1.0, nr))
        err = np.where(np.isfinite(err), err, np.inf)
        i = int(np.argmax(err))
        line.append(f"  worst normwise error {name:5s} {err[i]:.2e} (target 1e-12) at point {i}: "
                    + ", ".join(f"{nm} = {float(v[i]):.17g}" for nm, v in zip(NAMES, args)))
    line.append(f"  non-finite values: {bad}; reference "
                + (f"computed in {elapsed:.0f} s" if elapsed else "read from the cache"))
    print("\n".join(line))


def best(fn, repeat):
    """Best of ``repeat`` runs: (wall time, CPU time of this thread).  On a shared machine the
    CPU time is the cost on one core; the wall time also counts the time other processes held it."""
    fn()
    walls, cpus = [], []
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.thread_time()
        fn()
        cpus.append(time.thread_time() - c0)
        walls.append(time.perf_counter() - t0)
    return min(walls), min(cpus)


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
    print(f"  {'':30s} {'wall time':>24s}   {'CPU time (one core)':>24s}")
    for name, t in (("sympy.lambdify (paper's form)", t_lam), ("generated NumPy", t_np), ("generated C", t_c)):
        print(f"  {name:30s} {n / t[0]:10.3e} points/s {t_lam[0] / t[0]:5.2f} x   "
              f"{n / t[1]:10.3e} points/s {t_lam[1] / t[1]:5.2f} x lambdify")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=100_000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--throughput-points", type=int, default=1_000_000)
    ap.add_argument("--cache", default=None,
                    help="folder keeping the 50-digit reference values between runs (default: none)")
    ap.add_argument("--only", choices=("throughput", "accuracy"), default=None)
    args = ap.parse_args(argv)
    REGISTRY.load()
    with tempfile.TemporaryDirectory() as tmp:
        lib = CLibrary(compile_library(tmp))
        if args.only != "accuracy":
            throughput(args.throughput_points, args.repeat, lib)
        if args.only != "throughput":
            for patch in ("rectangle", "ellipse"):
                accuracy(patch, args.points, lib, args.cache)


if __name__ == "__main__":
    main()
