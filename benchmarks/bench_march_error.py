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

``--across`` prints instead the error across the characteristics alone against m (at 640 steps, against
192 characteristics) at three operating points for the four theory and patch pairs, and the feet
:math:`\eta / b` between which a characteristic of the 192 has an adhesion zone after its entry node
(where that starts or stops, the line force is not smooth in :math:`\eta`: a kink of the integrand
across the characteristics that falls inside a panel of the Gauss-Legendre rule).

    python benchmarks/bench_march_error.py [--across]
"""

import math
import sys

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


ACROSS_M = (12, 16, 24, 32, 48, 64)
ACROSS_STEPS = 640


def _feet(r):
    """Feet eta of the characteristics of a result's grid (one per characteristic; split arcs share it)."""
    g = r.grid
    if g.theory == "exact":
        eta, _ = fr.arc_coordinates(g.x[:, 0], g.y[:, 0], abs(g.phi_gamma), -1.0 if g.phi_gamma < 0 else 1.0)
    else:
        eta = g.y[:, 0]
    return np.asarray(eta, dtype=float)


def _adhesion_intervals(r):
    """Intervals of the feet eta (between neighbouring characteristics) where a characteristic has an
    adhesion zone after its entry node, merged over the split halves of an arc."""
    lines = r.grid.w.shape[0]
    sl = r.sliding.reshape(lines, -1)
    stuck = (~sl[:, 1:]).any(axis=1)
    eta = np.round(_feet(r), 13)
    feet = np.unique(eta)
    has = np.array([stuck[eta == e].any() for e in feet])
    out, start = [], None
    for i, h in enumerate(has):
        if h and start is None:
            start = feet[i] if i == 0 else 0.5 * (feet[i - 1] + feet[i])
        if not h and start is not None:
            out.append((start, 0.5 * (feet[i - 1] + feet[i])))
            start = None
    if start is not None:
        out.append((start, feet[-1]))
    return out


def across():
    p = pf.PAPER
    print(f"error of |F| across the characteristics: m against 192, both at {ACROSS_STEPS} steps (relative to |F|)")
    print(f"{'theory':8s} {'patch':10s} {'sigma':>12s} " + " ".join(f"{f'm={m}':>8s}" for m in ACROSS_M)
          + "   feet eta / b of the characteristics with an adhesion zone (of 192)")
    for theory, patch in (("classic", "rectangle"), ("classic", "ellipse"), ("exact", "rectangle"),
                          ("exact", "ellipse")):
        kw = dict(mu=p["mu"], k=p["k"], Fz=p["Fz"], a=p["a"], b=p["b"], pressure=pf.PRESSURE_OF_PATCH[patch],
                  estimate=False)
        for sx, sy in ((0.03, 0.01), (0.09, 0.01), (0.05, 0.03)):
            point = (sx, sy, p["phi"], p["chi_gamma"])
            ref = fr.steady_state(theory, patch, *point, n=ACROSS_STEPS, m=192, **kw)
            nrm = math.hypot(float(ref.Fx), float(ref.Fy))
            errs = []
            for m in ACROSS_M:
                r = fr.steady_state(theory, patch, *point, n=ACROSS_STEPS, m=m, **kw)
                errs.append(math.hypot(float(r.Fx - ref.Fx), float(r.Fy - ref.Fy)) / nrm)
            zones = ", ".join(f"[{lo / p['b']:+.3f}, {hi / p['b']:+.3f}]" for lo, hi in _adhesion_intervals(ref))
            print(f"{theory:8s} {patch:10s} {f'({sx:g}, {sy:g})':>12s} " + " ".join(f"{e:8.1e}" for e in errs)
                  + f"   {zones or 'none'}", flush=True)


def main():
    p = pf.PAPER
    steps = (16, 32, 64)
    print(f"error of |F| at n steps on m characteristics, split (relative to |F|; reference {FINE} x 192)")
    print(f"{'theory':8s} {'patch':10s} {'sigma':>14s} {'m':>3s} {'across m':>9s} {'n':>4s} {'total n':>9s} "
          f"{'quadrature':>11s} {'march adh.':>11s} {'march slid.':>12s} {'last tenth':>11s}")
    for theory, patch, m in (("classic", "rectangle", 24), ("classic", "ellipse", 24), ("exact", "rectangle", 24),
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
    if sys.argv[1:] == ["--across"]:
        across()
    elif sys.argv[1:]:
        sys.exit("usage: python benchmarks/bench_march_error.py [--across]")
    else:
        main()
