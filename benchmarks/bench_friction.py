"""Speed of the steady state with limited friction (brushsym.solvers.friction).

Prints, for each theory and patch, the time per operating point at the default settings (a Gough
family of 4 x 61 points, parameters of Figs. 1-2), without and with the error estimate (two more
runs at half the steps and half the characteristics), the error of that run against a refined
solution (n = 1280, m = 192) and the largest error estimate, the time to regenerate Figs. 1-2 (computation and drawing), and the
ratio to a baseline measured in the same process: one numpy matrix product 200 x 200.
Targets: <= 1 ms/point classic, <= 5 ms/point exact, both figures <= 10 s.
"""

import os
import tempfile
import time

import numpy as np

os.environ.setdefault("MPLBACKEND", "Agg")

from brushsym.solvers import friction as fr  # noqa: F401
from brushsym.sphinx.plots import sect3_friction as pf  # noqa: F401


def best(fn, repeat=3):
    t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        t.append(time.perf_counter() - t0)
    return min(t)


def main():
    A = np.random.default_rng(0).standard_normal((200, 200))
    base = best(lambda: [A @ A for _ in range(10)]) / 10
    print(f"baseline: 200x200 matrix product {1e3 * base:.3f} ms")
    p = pf.PAPER
    sx = np.linspace(*pf.SIGMA_X_RANGE, 61)
    SX, SY = np.meshgrid(sx, pf.SIGMA_Y_FAMILY)
    npts = SX.size
    print(f"{'theory':8s} {'patch':10s} {'ms/point':>9s} {'+estimate':>9s} {'target':>7s} {'max err F/Fz':>13s} "
          f"{'max est/Fz':>11s} {'ratio':>8s}")
    for th, patch in (("classic", "rectangle"), ("classic", "ellipse"), ("exact", "rectangle"), ("exact", "ellipse")):
        kw = dict(mu=p["mu"], k=p["k"], Fz=p["Fz"], a=p["a"], b=p["b"], pressure=pf.PRESSURE_OF_PATCH[patch])
        args = (th, patch, SX, SY, p["phi"], p["chi_gamma"])
        t = best(lambda: fr.steady_state(*args, estimate=False, **kw))
        te = best(lambda: fr.steady_state(*args, **kw))
        r = fr.steady_state(*args, **kw)
        # the refined solution in chunks of 20 points (a call holds at most fr.MAX_NODES nodes)
        Rx, Ry = np.empty(SX.size), np.empty(SX.size)
        for i in range(0, SX.size, 20):
            R = fr.steady_state(th, patch, SX.reshape(-1)[i:i + 20], SY.reshape(-1)[i:i + 20], p["phi"],
                                p["chi_gamma"], n=1280, m=192, estimate=False, **kw)
            Rx[i:i + 20], Ry[i:i + 20] = R.Fx, R.Fy
        err = max(np.max(np.abs(r.Fx.reshape(-1) - Rx)), np.max(np.abs(r.Fy.reshape(-1) - Ry))) / p["Fz"]
        est = float(np.max(r.err_F)) / p["Fz"]
        target = 1.0 if th == "classic" else 5.0
        print(f"{th:8s} {patch:10s} {1e3 * t / npts:9.3f} {1e3 * te / npts:9.3f} {target:7.1f} {err:13.2e} "
              f"{est:11.2e} {t / npts / base:8.1f}")
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        pf.figure_friction_gough_rectangle(os.path.join(d, "f1.png"))
        t1 = time.perf_counter()
        pf.figure_friction_gough_ellipse(os.path.join(d, "f2.png"))
        t2 = time.perf_counter()
    print(f"Fig. 1 {t1 - t0:.2f} s, Fig. 2 {t2 - t1:.2f} s, both {t2 - t0:.2f} s (target 10 s), "
          f"ratio {(t2 - t0) / base:.0f}")
    if os.environ.get('BENCH_FRICTION_QUICK'):
        return
    # convergence orders (also shown on the docs page)
    for th, patch in (("classic", "rectangle"), ("exact", "rectangle"), ("classic", "ellipse"), ("exact", "ellipse")):
        n, en, m, em, on, om = pf.convergence_study(th, patch)
        print(f"convergence {th}/{patch}: steps {n.tolist()} err {[f'{e:.1e}' for e in en]} order {on:.2f}; "
              f"lines {m.tolist()} err {[f'{e:.1e}' for e in em]} order {om:.2f}")


if __name__ == "__main__":
    main()
