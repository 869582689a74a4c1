"""Where the error of the steady march with limited friction comes from (brushsym.solvers.friction).

For the operating points of the Gough family of Figs. 1-2 (phi = 3.33 1/m, chi_gamma = 0.9, the
pressures of the figures) where the extrapolated 32-step grid is least accurate, and for each theory
and patch, the error of the force vector at n steps is split, on the same m characteristics, into

* quadrature: Simpson's rule of the converged nodal stresses (the run at 1280 steps, read at the
  nodes of the n-step grid, which are among its nodes) against the converged force on those m
  characteristics;
* march: the n-step run's Simpson sum against that same Simpson sum of the converged nodal
  stresses (the error of the nodal values), split into the nodes in adhesion and those sliding, and
  the part of it from the sliding nodes in the last tenth of each characteristic (towards the trailing
  edge, where the bound goes to zero);

and the error across the characteristics (m against 192 at 1280 steps).  All relative to |F| of the
converged solution (1280 steps, 192 characteristics).  Prints only; asserts nothing.

    python benchmarks/bench_march_error.py
"""

import math

import numpy as np

from brushsym.solvers import friction as fr
from brushsym.sphinx.plots import sect3_friction as pf

FINE = 1280


def _split(theory, patch, point, m, steps):
    p = pf.PAPER
    kw = dict(mu=p["mu"], k=p["k"], Fz=p["Fz"], a=p["a"], b=p["b"], pressure=pf.PRESSURE_OF_PATCH[patch],
              estimate=False)
    ref = fr.steady_state(theory, patch, *point, n=FINE, m=192, **kw)
    nrm = math.hypot(float(ref.Fx), float(ref.Fy))
    fine = fr.steady_state(theory, patch, *point, n=FINE, m=m, **kw)
    out = {"m": math.hypot(float(fine.Fx - ref.Fx), float(fine.Fy - ref.Fy)) / nrm}
    for n in steps:
        r = fr.steady_state(theory, patch, *point, n=n, m=m, **kw)
        lines = r.grid.w.shape[0]
        # the fine grid has the same characteristics (same m, same phi_gamma); its every (FINE / n)-th node
        # is a node of the n-step grid
        take = FINE // n
        w = r.grid.w
        qx, qy = r.qx.reshape(lines, n + 1), r.qy.reshape(lines, n + 1)
        sl = r.sliding.reshape(lines, n + 1)
        fx = fine.qx.reshape(lines, FINE + 1)[:, ::take]
        fy = fine.qy.reshape(lines, FINE + 1)[:, ::take]
        quad = math.hypot(float(np.sum(w * fx) - fine.Fx), float(np.sum(w * fy) - fine.Fy)) / nrm
        dx, dy = w * (qx - fx), w * (qy - fy)
        adh = math.hypot(float(dx[~sl].sum()), float(dy[~sl].sum())) / nrm
        sli = math.hypot(float(dx[sl].sum()), float(dy[sl].sum())) / nrm
        last = sl & (np.arange(n + 1)[None, :] >= 0.9 * n)
        tail = math.hypot(float(dx[last].sum()), float(dy[last].sum())) / nrm
        tot = math.hypot(float(r.Fx - fine.Fx), float(r.Fy - fine.Fy)) / nrm
        out[n] = (tot, quad, adh, sli, tail)
    return out


def main():
    p = pf.PAPER
    steps = (16, 32, 64)
    print(f"error of |F| at n steps on m characteristics, split (relative to |F|; reference {FINE} x 192)")
    print(f"{'theory':8s} {'patch':10s} {'sigma':>14s} {'m':>3s} {'across m':>9s} {'n':>4s} {'total n':>9s} "
          f"{'quadrature':>11s} {'march adh.':>11s} {'march slid.':>12s} {'last tenth':>11s}")
    for theory, patch, m in (("classic", "rectangle", 24), ("classic", "ellipse", 24), ("exact", "rectangle", 64),
                             ("exact", "ellipse", 24)):
        # the family's points least accurate with the extrapolated 32 x m grid (bench_friction_c.py): small
        # sigma_y, sigma_x near the peak of the force
        for sx, sy in ((0.03, 0.01), (0.09, 0.01)):
            point = (sx, sy, p["phi"], p["chi_gamma"])
            out = _split(theory, patch, point, m, steps)
            for n in steps:
                tot, quad, adh, sli, tail = out[n]
                print(f"{theory:8s} {patch:10s} {f'({sx:g}, {sy:g})':>14s} {m:3d} {out['m']:9.2e} {n:4d} {tot:9.2e} "
                      f"{quad:11.2e} {adh:11.2e} {sli:12.2e} {tail:11.2e}", flush=True)


if __name__ == "__main__":
    main()
