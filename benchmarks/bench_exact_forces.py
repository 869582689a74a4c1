"""Forces of the exact theory: accuracy of the fixed Gauss-Legendre rule of the generated
evaluators and their throughput (NumPy and C), measured in the same run.

Prints, and asserts nothing:

* the worst normwise error of ``exact_forces_<patch>`` (per point: the largest difference of
  Fx, Fy, Mz over the largest of |Fx|, |Fy|, |Mz|) against a reference that does not use the
  evaluators' map of the transversal parameter: the characteristic integral with the linear
  parameter of each family (the integrands of ``family_integrands``, lambdified in NumPy),
  Gauss-Legendre of order 24 on 8 equal pieces of each range and a geometric subdivision
  (ratio 4, 16 levels) towards each family's end nearest the cambering centre, and of order 32
  along the characteristics;
  over seeded points of the kernels' whole domain (``physical_sample``: spins up to 20 1/m,
  b |phi_gamma| up to 0.99, one point in six each with phi = 0, chi_gamma = 0, chi_gamma = 1,
  phi ~ 1e-9) and over as many points with b |phi_gamma| uniform in [0.9, 0.999] (both spin
  signs, chi_gamma = 1 or in [|phi_gamma|/20, 1] so that |phi| <= max(20 1/m, |phi_gamma|), for the
  ellipse a reduced to a^2 <= b (b + 1/|phi_gamma|));
  worst overall, for b |phi_gamma| <= 0.7 and for b |phi_gamma| >= 0.9;
* the C - NumPy difference, the time per point of the NumPy and C drivers and the ratio;
* the error at three turn spins beyond the sampled ones (|phi| = 20, 40, 80 1/m, a = 0.2 m).

Run: ``.venv/bin/python benchmarks/bench_exact_forces.py [--points N]``.
"""

import argparse
import tempfile
import time

import numpy as np
import sympy as sp

from brushsym.symbolic import special as SF
from brushsym.verification.claims import REGISTRY
from brushsym.codegen.cbuild import CLibrary, compile_library
from brushsym.numeric import brushsym_numeric as bn

REGISTRY.load()
import brushsym.derivations.appA_exact_forces as F  # noqa: E402
from brushsym.derivations.appA_exact_patches import physical_sample  # noqa: E402

_NS = {"np_sinc": lambda z: np.where(z == 0, 1.0, np.sin(z) / np.where(z == 0, 1.0, z)),
       "np_atan2c": bn._brushsym_atan2c, "np_ediv": bn._brushsym_ediv}


def original_rule(patch, order=24, order_tau=32, levels=16, ratio=4.0, uniform=8):
    """The reference: a callable of one point's arguments returning (Fx, Fy, Mz)."""
    rep = {SF.Sinc: sp.Function("np_sinc"), SF.Atan2c: sp.Function("np_atan2c"),
           SF.Ediv: sp.Function("np_ediv")}
    fams = []
    for (lo, hi, st), D in F.family_integrands(patch):
        D = D.replace(SF.Sinc, rep[SF.Sinc]).replace(SF.Atan2c, rep[SF.Atan2c]).replace(SF.Ediv, rep[SF.Ediv])
        ends = sp.lambdify(F.PARAMS, [lo, hi, lo if st is None else st], modules=[_NS, "numpy"])
        fams.append((st is not None, ends, sp.lambdify((F.lam, F.tau) + F.PARAMS, list(D),
                                                       modules=[_NS, "numpy"], cse=True)))
    xs, ws = np.polynomial.legendre.leggauss(order)
    xt, wt = np.polynomial.legendre.leggauss(order_tau)

    def ref(args):
        tot = np.zeros(3)
        for graded, ends, f in fams:
            lo, hi, st = (float(v) for v in ends(*args))
            if hi <= lo:
                continue
            end = lo + hi - st
            br = {st + (end - st) * j / uniform for j in range(uniform + 1)}
            if graded:
                br |= {st + (end - st) * ratio ** (-j) for j in range(levels, 0, -1)}
            br = np.array(sorted(br))
            c, h = (br[1:] + br[:-1]) / 2, np.abs(br[1:] - br[:-1]) / 2
            L = (c[:, None] + h[:, None] * xs[None, :]).ravel()
            WL = (h[:, None] * ws[None, :]).ravel()
            LL, TT = (v.ravel() for v in np.meshgrid(L, xt, indexing="ij"))
            W = np.outer(WL, wt).ravel()
            with np.errstate(all="ignore"):
                r = f(LL, TT, *args)
            tot += [np.broadcast_to(v, LL.shape) @ W for v in r]
        return tot

    return ref


def near_limit(patch, n, seed):
    """Inputs with b |phi_gamma| uniform in [0.9, 0.999]; |phi| <= max(20 1/m, |phi_gamma|)."""
    _, _, sx, sy, _, _, a, b = physical_sample(patch, n, seed)
    rng = np.random.default_rng(seed + 1)
    g = rng.uniform(0.9, 0.999, n) / b
    # chi_gamma = 1, or in [g/20, 1] so that |phi| <= 20 1/m when |phi_gamma| < 20 1/m
    cg = np.where(rng.uniform(size=n) < 0.5, 1.0, rng.uniform(np.minimum(g / 20, 1.0), 1.0))
    ph = np.where(rng.uniform(size=n) < 0.5, -1.0, 1.0) * g / cg
    if patch == "ellipse":
        bad = g * (a * a - b * b) > b
        a = np.where(bad, np.sqrt(b * (b + 1 / g)) * 0.999, a)
    return sx, sy, ph, cg, a, b


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=300)
    n = ap.parse_args().points
    with tempfile.TemporaryDirectory() as tmp:
        lib = CLibrary(compile_library(tmp))
        for patch in ("rectangle", "ellipse"):
            _, _, sx, sy, ph, cg, a, b = physical_sample(patch, n, 20240601)
            sx2, sy2, ph2, cg2, a2, b2 = near_limit(patch, n, 20240602)
            cat = [np.concatenate(v) for v in ((sx, sx2), (sy, sy2), (ph, ph2), (cg, cg2), (a, a2), (b, b2))]
            sx, sy, ph, cg, a, b = cat
            args = (sx, sy, ph, cg, np.full(2 * n, 1e6), a, b)
            t0 = time.perf_counter()
            got = np.array(getattr(bn, f"exact_forces_{patch}")(*args))
            t_np = time.perf_counter() - t0
            t0 = time.perf_counter()
            gc = np.array(lib.call(f"exact_forces_{patch}", *args))
            t_c = time.perf_counter() - t0
            rule = original_rule(patch)
            ref = np.array([rule([v[i] for v in args]) for i in range(2 * n)]).T
            err = np.max(np.abs(got - ref), axis=0) / np.max(np.abs(ref), axis=0)
            bg = b * np.abs(cg * ph)
            mod, lim = bg <= 0.7, bg >= 0.9
            w = int(np.argmax(err))
            print(f"{patch}: {2 * n} points ({n} whole domain, {n} with b|phi_gamma| in [0.9, 0.999]); "
                  f"worst normwise error {err.max():.2e} (at b|phi_gamma| = {bg[w]:.4f}); "
                  f"b|phi_gamma| <= 0.7: {err[mod].max():.2e} on {mod.sum()} points; "
                  f"b|phi_gamma| >= 0.9: {err[lim].max():.2e} on {lim.sum()} points; "
                  f"C - NumPy {np.max(np.abs(gc - got) / np.max(np.abs(got), axis=0)):.1e}")
            print(f"    NumPy {t_np / (2 * n) * 1e6:.0f} us/point, C {t_c / (2 * n) * 1e6:.0f} us/point, "
                  f"NumPy/C time ratio {t_np / t_c:.1f}")
            # beyond the sampled spins: pure turn spin |phi| = 20, 40, 80 1/m on a = 0.2 m, b = 0.1 m
            big = [(0.1, 0.1, s_, 0.0, 1e6, 0.2, 0.1) for s_ in (20.0, 40.0, 80.0)]
            eb = []
            for pt in big:
                g1 = np.array(getattr(bn, f"exact_forces_{patch}")(*pt)).ravel()
                r1 = rule(pt)
                eb.append(np.max(np.abs(g1 - r1)) / np.max(np.abs(r1)))
            print("    beyond the sampled spins (chi_gamma = 0, a = 0.2 m, b = 0.1 m): |phi| = 20, 40, 80 1/m: "
                  + ", ".join(f"{v:.1e}" for v in eb))


if __name__ == "__main__":
    main()
