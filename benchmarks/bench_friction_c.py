"""Speed of the C steady state with limited friction (numeric/brushsym_friction.c).

For each theory and patch (the tyre of Figs. 1-2, the pressure of the figures: parabolic on the
rectangle, paraboloid on the ellipse, isotropic k), on a Gough family of 4 x 21 operating points:
the error of the forces against a converged solution (the same code at n = 1280 steps and
m = 192 characteristics), largest over the family of |F - F_ref| / |F_ref| (strict: relative to each
point's force) and of |F - F_ref| / (mu Fz) (relative to the friction limit), for a range of grids
(n, m); for each, the cheapest grid (fewest nodes) with an error <= 1e-3 and its time per operating
point, measured by a C driver compiled with -O2 (the loop in C, no Python in the timing; CPU time by clock()), and through
ctypes. Target: <= 50 microseconds per point at 1e-3. Each in two modes: plain
(brushsym_steady_forces) and Richardson (brushsym_steady_forces_extrapolated: F(n) + (F(n) - F(n/2)) / 3,
the march on the n steps and on their even nodes). Then the accuracy of each chosen grid over 120
seeded operating points per theory and patch (|sigma| log-uniform in [1e-3, 1], |phi| <= 20 1/m,
chi_gamma in [0, 1]; largest and median |F - F_ref| / |F_ref|, largest over mu Fz). Then (not with ``--steady``;
alone with ``--transient``) the transient
step: steps per second against the grid (target: >= 20 000 at the grid of 1e-3), with the NumPy step's rate, at one
column spacing per step (ds = 2a/n); then (``--transient-ds`` alone) with ds chosen apart from the grid: the error of
the step and that of the grid measured apart, the cheapest grids whose error and whose sum of the two parts are within
1e-3 at five operating points, the fastest of them against the one-spacing grid in the same process. Prints figures,
asserts nothing (the timings depend on the load of the machine).

    .venv/bin/python benchmarks/bench_friction_c.py [--steady | --transient | --transient-ds [--only T,P,R]]
"""

import math
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from brushsym.codegen import friction_c as fc
from brushsym.codegen.cbuild import STRICT_FLAGS
from brushsym.sphinx.plots import sect3_friction as pf

DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "brushsym_friction.c"

int main(int argc, char **argv)
{
    int theory = atoi(argv[1]), patch = atoi(argv[2]), pressure = atoi(argv[3]);
    int n = atoi(argv[4]), m = atoi(argv[5]), reps = atoi(argv[6]), np_ = 0, r, i;
    double a = atof(argv[7]), b = atof(argv[8]), Fz = atof(argv[9]), mu = atof(argv[10]), k = atof(argv[11]);
    int extrapolate = argc > 12 && atoi(argv[12]);
    static double pts[4096][4];
    size_t nd;
    double *buf, out[4], sink = 0.0;
    brushsym_friction ws;
    brushsym_error err;
    clock_t t0;
    while (np_ < 4096 && scanf("%lf %lf %lf %lf", &pts[np_][0], &pts[np_][1], &pts[np_][2], &pts[np_][3]) == 4)
        np_++;
    if (brushsym_friction_size(theory, patch, n, m, &nd, &err))
        return 2;
    buf = malloc(nd * sizeof(double));
    if (!buf || brushsym_friction_init(&ws, buf, nd, theory, patch, pressure, a, b, Fz, mu, k, 0.0, k, n, m, &err)) {
        fprintf(stderr, "%s\n", err.message);
        return 3;
    }
    t0 = clock();
    for (r = 0; r < reps; r++)
        for (i = 0; i < np_; i++) {
            if ((extrapolate ? brushsym_steady_forces_extrapolated : brushsym_steady_forces)(
                    &ws, pts[i][0], pts[i][1], pts[i][2], pts[i][3], out, &err)) {
                fprintf(stderr, "%s\n", err.message);
                return 4;
            }
            sink += out[0];
        }
    printf("%.6f %g\n", 1e6 * (double)(clock() - t0) / CLOCKS_PER_SEC / ((double)reps * np_), sink);
    free(buf);
    return 0;
}
"""

TDRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "brushsym_transient.c"

int main(int argc, char **argv)
{
    int theory = atoi(argv[1]), patch = atoi(argv[2]), pressure = atoi(argv[3]);
    int n = atoi(argv[4]), m = atoi(argv[5]), steps = atoi(argv[6]), i;
    double a = atof(argv[7]), b = atof(argv[8]), Fz = atof(argv[9]), mu = atof(argv[10]), k = atof(argv[11]);
    double sx = atof(argv[12]), sy = atof(argv[13]), phi = atof(argv[14]), cg = atof(argv[15]), ds = atof(argv[16]);
    /* fresh: the geometry kept in the state and the key of the last step forgotten before every step, so
       that every step computes its own in scratch memory, as in a run whose ds or spins change at every
       step (the baseline) */
    int fresh = argc > 18 && atoi(argv[18]);
    double gs = atof(argv[17]); /* the camber spin the rows follow (grid_spin) */
    size_t nd;
    double *buf, out[4];
    brushsym_transient st;
    brushsym_error err;
    clock_t t0;
    if (brushsym_transient_size(theory, patch, n, m, &nd, &err))
        return 2;
    buf = malloc(nd * sizeof(double));
    if (!buf || brushsym_transient_init(&st, buf, nd, theory, patch, pressure, a, b, Fz, mu, k, 0.0, k, n, m, gs, &err)) {
        fprintf(stderr, "%s\n", err.message);
        return 3;
    }
    t0 = clock();
    for (i = 0; i < steps; i++) {
        if (fresh)
            st.geo_ok = st.has_last = 0;
        if (brushsym_transient_step(&st, ds, sx, sy, phi, cg, Fz, a, &err)) {
            fprintf(stderr, "%s\n", err.message);
            return 4;
        }
    }
    printf("%.3f ", (double)steps / ((double)(clock() - t0) / CLOCKS_PER_SEC));
    brushsym_transient_forces(&st, out, &err);
    printf("%.17g %.17g %.17g\n", out[0], out[1], out[2]);
    free(buf);
    return 0;
}
"""

TGRIDS = [(8, 4), (16, 8), (32, 8), (32, 16), (48, 12), (48, 16), (64, 12), (64, 16), (64, 24), (64, 32), (96, 24), (96, 32),
          (128, 32)]
#: the grids of that scan for the rows along the arcs on the rectangle (four rows in each family at least)
RECT_ARC_TGRIDS = [(n, m) for n in (16, 24, 32, 48, 64, 96, 128) for m in (16, 24, 32, 48)]


def transient(tmp, cc, lib):
    """Steps per second of brushsym_transient_step against the grid (C driver, constant inputs of
    Figs. 1-2 with sigma = (0.05, 0.03), ds = 2a/n, after 4a of travel), the error of the forces
    against the converged steady state (the C steady forces at n = 1280, m = 192) there and the
    largest error over that point and the four of OTHER_POINTS (which picks the grid), and the NumPy
    step's rate (brushsym.solvers.transient) where that module is installed.  The exact theory twice on
    each patch: straight rows, and rows along the arcs of the camber spin of the run (grid_spin; on the
    rectangle at least 16 rows, the four families of transient.ArcRows)."""
    p = pf.PAPER
    (tmp / "tdriver.c").write_text(TDRIVER)
    exe = tmp / "tdriver"
    subprocess.run([cc, "-std=c99", "-O2", "-I", str(tmp), "-o", str(exe), str(tmp / "tdriver.c"), "-lm"], check=True)
    try:
        from brushsym.solvers import transient as tr
    except ImportError:
        tr = None
    sx, sy = 0.05, 0.03
    print()
    print("transient step: steps/s against the grid (n columns x m rows), 1 kHz real time needs 1000")
    print("steps/s C: the step as it runs (the geometry of a step read from the state when ds, the spins and the")
    print("patch are those of the steps before); computed: the same run with that geometry forgotten before every")
    print("step, so that every step computes its own, as when ds or the spins change at every step (the baseline, in")
    print("the same process); ratio = steps/s C / computed")
    print("rows: straight (y = eta) or arcs (the rows along the arcs of the run's camber spin, grid_spin = chi_gamma phi)")
    print(f"err |F|: at sigma = ({sx}, {sy}); worst: the largest error there and at sigma = {OTHER_POINTS}")
    print(f"{'theory':8s} {'patch':10s} {'rows':8s} {'n':>5s} {'m':>4s} {'err |F|':>9s} {'worst':>9s} {'steps/s C':>11s} "
          f"{'computed':>10s} {'ratio':>6s} {'steps/s NumPy':>14s}")
    best = []
    for theory, patch, rows in (("classic", "rectangle", "straight"), ("classic", "ellipse", "straight"),
                                ("exact", "rectangle", "straight"), ("exact", "rectangle", "arcs"),
                                ("exact", "ellipse", "straight"), ("exact", "ellipse", "arcs")):
        gs = p["phi"] * p["chi_gamma"] if rows == "arcs" else 0.0
        pr = pf.PRESSURE_OF_PATCH[patch]
        tyre = dict(a=p["a"], b=p["b"], Fz=p["Fz"], mu=p["mu"])
        grids = RECT_ARC_TGRIDS if (patch, rows) == ("rectangle", "arcs") else TGRIDS
        ref_ws = lib.workspace(theory, patch, pr, k=p["k"], n=1280, m=192, **tyre)
        ref = lib.forces(ref_ws, sx, sy, p["phi"], p["chi_gamma"])
        refs = [lib.forces(ref_ws, qx, qy, p["phi"], p["chi_gamma"]) for qx, qy in OTHER_POINTS]
        found = None
        for n, m in grids:
            if theory == "exact" and m < 8:
                continue
            ds = 2 * p["a"] / n
            steps = int(round(4 * p["a"] / ds))
            reps = max(1, int(2e6 // (n * m * steps)))
            args = [str(exe), str(fc.THEORIES[theory]), str(fc.PATCHES[patch]), str(fc.PRESSURES[pr]), str(n), str(m),
                    str(steps * reps)] + [repr(float(v)) for v in (p["a"], p["b"], p["Fz"], p["mu"], p["k"], sx, sy,
                                                                   p["phi"], p["chi_gamma"], ds, gs)]
            proc = subprocess.run(args, capture_output=True, text=True)
            if proc.returncode != 0:
                print(f"{theory:8s} {patch:10s} {rows:8s} {n:5d} {m:4d} refused: {proc.stderr.strip()}")
                continue
            rate, Fx, Fy, _ = (float(v) for v in proc.stdout.split())
            base = subprocess.run(args + ["1"], capture_output=True, text=True)
            rate0 = float(base.stdout.split()[0]) if base.returncode == 0 else float("nan")
            err = math.hypot(Fx - ref[0], Fy - ref[1]) / math.hypot(ref[0], ref[1])
            worst = err
            for (qx, qy), rq in zip(OTHER_POINTS, refs):
                aq = args[:6] + [str(steps)] + args[7:12] + [repr(float(qx)), repr(float(qy))] + args[14:]
                out = subprocess.run(aq, capture_output=True, text=True, check=True).stdout.split()
                worst = max(worst, math.hypot(float(out[1]) - rq[0], float(out[2]) - rq[1]) / math.hypot(rq[0], rq[1]))
            rate_np = float("nan")
            if tr is not None:
                model = tr.TransientModel(theory, patch, k=p["k"], pressure=pr, grid=(n, m), grid_spin=gs, **tyre)
                st = model.state()
                inp = dict(sigma_x=sx, sigma_y=sy, phi=p["phi"], chi_gamma=p["chi_gamma"])
                k = max(3, min(steps, 50))
                t0 = time.perf_counter()
                for _ in range(k):
                    st = tr.step(model, st, ds, inp)
                rate_np = k / (time.perf_counter() - t0)
            print(f"{theory:8s} {patch:10s} {rows:8s} {n:5d} {m:4d} {err:9.2e} {worst:9.2e} {rate:11.0f} {rate0:10.0f} "
                  f"{rate / rate0:6.2f} {rate_np:14.0f}")
            if worst <= 1e-3 and (found is None or n * m < found[0] * found[1]):
                found = (n, m, err, worst, rate)
        best.append((theory, patch, rows, found))
    print()
    print("cheapest grid of the scan within 1e-3 |F| at all five operating points (target: >= 20 000 steps/s there)")
    for theory, patch, rows, found in best:
        if found is None:
            print(f"{theory:8s} {patch:10s} {rows:8s} none of the scan")
            continue
        n, m, err, worst, rate = found
        print(f"{theory:8s} {patch:10s} {rows:8s} {n:5d} x {m:3d} {err:9.2e} worst {worst:9.2e} {rate:11.0f} steps/s")


#: the steps ds = 2a / N of the scan with the step chosen apart from the grid, the grids of that scan, the
#: fine grid that isolates the error of the step and the small step that isolates the error of the grid
DS_STEPS = (64, 96, 128)
DS_GRIDS = [(n, m) for n in (16, 24, 32, 48, 64) for m in (8, 12, 16, 24, 32)] + [(n, 48) for n in (24, 32, 48)]
RECT_ARC_GRIDS = [(n, m) for n in (16, 24, 32, 48, 64) for m in (16, 20, 24, 28, 32, 40)]
FINE_GRID = (128, 48)
SMALL_STEP = 384


def transient_ds(tmp, cc, lib, only=None):
    """The transient step with ds chosen apart from the grid. The error of the forces after a run with
    constant inputs (4a of travel) against the converged steady state has two parts: that of the step ds
    (the BDF2 and the return map in time), measured on the fine grid FINE_GRID as the difference of its
    forces at ds and at the small step 2a/SMALL_STEP, and that of the grid (the columns, the rows and the
    reads between the nodes), measured against the converged steady state at the small step (so that the
    two parts add up to the error: F(ds, grid) - F_ref = [F(ds, grid) - F(small, grid)] + [F(small, grid) -
    F_ref], the first bracket taken on the fine grid);
    they can have opposite signs, so that a coarse grid may look more accurate than a finer one at the
    same ds. A (ds, grid) is taken only where the measured error AND the sum of the two parts' magnitudes
    are within 1e-3 of |F| at each of the five operating points (no reliance on their cancellation).
    For each ds, among the three cheapest such grids (nodes), the fastest by the C driver; its rate
    against that of the grid of one column spacing per step of the first table (the same process)."""
    p = pf.PAPER
    exe = tmp / "tdriver"
    if not exe.exists():
        (tmp / "tdriver.c").write_text(TDRIVER)
        subprocess.run([cc, "-std=c99", "-O2", "-I", str(tmp), "-o", str(exe), str(tmp / "tdriver.c"), "-lm"],
                       check=True)
    tyre = dict(a=p["a"], b=p["b"], Fz=p["Fz"], mu=p["mu"])
    points = ((0.05, 0.03),) + OTHER_POINTS
    print()
    print("transient step with ds apart from the grid: ds = 2a/N (the speed it stands for at 1 kHz in parentheses);")
    print(f"error of the step: on the grid {FINE_GRID[0]} x {FINE_GRID[1]}, against the same grid at ds = 2a/{SMALL_STEP}; "
          f"error of the grid: at ds = 2a/{SMALL_STEP};")
    print("a (ds, grid) is taken where its error and the sum of the two parts are within 1e-3 |F| at all five points")
    print(f"{'theory':8s} {'patch':10s} {'rows':8s} {'ds':>14s} {'err step':>9s} {'grid':>8s} {'err grid':>9s} "
          f"{'error':>9s} {'bound':>9s} {'steps/s C':>10s} {'one-spacing grid':>17s} {'its steps/s':>12s} {'ratio':>6s}")

    def run(theory, patch, pr, gs, n, m, nd):
        """(Fx, Fy) at the five points after 4a of travel at ds = 2a/nd, or None where the C step refuses."""
        ds = 2 * p["a"] / nd
        out = []
        for qx, qy in points:
            try:
                C = fc.TransientC(lib, theory, patch, pr, k=p["k"], grid=(n, m), grid_spin=gs, **tyre)
                for _ in range(2 * nd):
                    C.step(ds, qx, qy, p["phi"], p["chi_gamma"])
            except fc.CError:
                return None
            out.append(C.forces()[:2])
        return out

    def errors(theory, patch, pr, gs, n, m, nd, refs, against=None):
        """|F - F_against| / |F_ref| at the five points (against: the converged steady state, or given forces)."""
        got = run(theory, patch, pr, gs, n, m, nd)
        if got is None:
            return None
        against = refs if against is None else against
        return np.array([math.hypot(F[0] - A[0], F[1] - A[1]) / math.hypot(R[0], R[1])
                         for F, A, R in zip(got, against, refs)])

    def rate(theory, patch, pr, gs, n, m, nd):
        ds = 2 * p["a"] / nd
        steps = 2 * nd
        reps = max(1, int(4e6 // (n * m * steps)))
        args = [str(exe), str(fc.THEORIES[theory]), str(fc.PATCHES[patch]), str(fc.PRESSURES[pr]), str(n), str(m),
                str(steps * reps)] + [repr(float(v)) for v in (p["a"], p["b"], p["Fz"], p["mu"], p["k"], 0.05, 0.03,
                                                               p["phi"], p["chi_gamma"], ds, gs)]
        return max(float(subprocess.run(args, capture_output=True, text=True, check=True).stdout.split()[0])
                   for _ in range(3))

    for theory, patch, rows, base in (("classic", "rectangle", "straight", (64, 16)),
                                      ("classic", "ellipse", "straight", (64, 24)),
                                      ("exact", "rectangle", "straight", (96, 32)),
                                      ("exact", "rectangle", "arcs", (64, 32)),
                                      ("exact", "ellipse", "straight", (96, 32)),
                                      ("exact", "ellipse", "arcs", (64, 16))):
        if only and (theory, patch, rows) != only:
            continue
        gs = p["phi"] * p["chi_gamma"] if rows == "arcs" else 0.0
        pr = pf.PRESSURE_OF_PATCH[patch]
        ref_ws = lib.workspace(theory, patch, pr, k=p["k"], n=1280, m=192, **tyre)
        refs = [lib.forces(ref_ws, qx, qy, p["phi"], p["chi_gamma"]) for qx, qy in points]
        if patch == "rectangle" and rows == "arcs":  # four rows in each of the four families at least
            grids = RECT_ARC_GRIDS
        else:
            grids = [g for g in DS_GRIDS if not (theory == "exact" and g[1] < 8)]
        e_grid = {g: errors(theory, patch, pr, gs, *g, SMALL_STEP, refs) for g in grids}
        # the step's part: the fine grid at ds against the fine grid at the small step (not against the
        # converged solution, which would count the fine grid's own error as the step's)
        fine_small = run(theory, patch, pr, gs, *FINE_GRID, SMALL_STEP)
        for nd in DS_STEPS:
            e_step = errors(theory, patch, pr, gs, *FINE_GRID, nd, refs, against=fine_small)
            ok = []
            for g in sorted(grids, key=lambda g: ((g[0] + 1) * g[1], g)):
                if e_grid[g] is None:
                    continue
                bound = e_step + e_grid[g]
                if np.max(bound) > 1e-3:
                    continue
                err = errors(theory, patch, pr, gs, *g, nd, refs)
                if err is not None and np.max(err) <= 1e-3:
                    ok.append((g, err, bound))
                if len(ok) == 3:
                    break
            ds_txt = f"2a/{nd} ({2 * p['a'] / nd * 1e3:.2f} m/s)"
            if not ok:
                print(f"{theory:8s} {patch:10s} {rows:8s} {ds_txt:>14s} {np.max(e_step):9.2e} none of the scan")
                continue
            rated = [(rate(theory, patch, pr, gs, *g, nd), g, err, bound) for g, err, bound in ok]
            r, g, err, bound = max(rated, key=lambda t: t[0])
            r0 = rate(theory, patch, pr, gs, base[0], base[1], base[0])
            print(f"{theory:8s} {patch:10s} {rows:8s} {ds_txt:>14s} {np.max(e_step):9.2e} {g[0]:>3d} x {g[1]:<3d} "
                  f"{np.max(e_grid[g]):9.2e} {np.max(err):9.2e} {np.max(bound):9.2e} {r:10.0f} "
                  f"{f'{base[0]} x {base[1]} (2a/{base[0]})':>17s} {r0:12.0f} {r / r0:6.2f}")


#: operating points (sigma_x, sigma_y) of the Figs. 1-2 tyre at which the chosen transient grids are checked too
OTHER_POINTS = ((0.02, 0.01), (0.1, 0.06), (-0.05, 0.03), (0.2, 0.12))


GRIDS = [(n, m) for n in (8, 12, 16, 24, 32, 48, 64, 128) for m in (4, 6, 8, 12, 16, 24, 32, 48, 64, 96)]
MODES = (("plain", False), ("Richardson", True))  # name, extrapolate


def seeded_points(theory, patch, count, seed=2022):
    """Operating points for the accuracy sweep: |sigma| log-uniform in [1e-3, 1] in a uniform direction,
    phi uniform in [-20, 20] 1/m, chi_gamma uniform in [0, 1]; in the exact theory redrawn until the
    patch is admissible (b |phi_gamma| < 1, on the ellipse (a^2 - b^2) |phi_gamma| <= b)."""
    p = pf.PAPER
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < count:
        r = 10.0 ** rng.uniform(-3.0, 0.0)
        t = rng.uniform(0.0, 2.0 * math.pi)
        ph, cg = rng.uniform(-20.0, 20.0), rng.uniform(0.0, 1.0)
        pg = abs(cg * ph)
        if theory == "exact" and not (p["b"] * pg < 0.999 and (patch == "rectangle"
                                                                or (p["a"] ** 2 - p["b"] ** 2) * pg <= p["b"])):
            continue
        out.append((r * math.cos(t), r * math.sin(t), ph, cg))
    return out


def sweep(lib, chosen, count=120):
    """Accuracy of the chosen grids (plain and extrapolated) over seeded operating points against the
    converged solution (n = 1280, m = 192)."""
    p = pf.PAPER
    tyre = dict(a=p["a"], b=p["b"], Fz=p["Fz"], mu=p["mu"])
    print()
    print(f"accuracy over {count} seeded operating points per theory and patch (|sigma| log-uniform 1e-3..1, "
          "|phi| <= 20 1/m, chi_gamma in [0, 1]), against n = 1280, m = 192")
    print(f"{'theory':8s} {'patch':10s} {'mode':>10s} {'n':>5s} {'m':>4s} {'max dF/|F|':>11s} {'median':>9s} "
          f"{'max dF/muFz':>12s}")
    for (theory, patch, mode), (n, m) in chosen.items():
        pr = pf.PRESSURE_OF_PATCH[patch]
        ex = mode == "Richardson"
        pts = seeded_points(theory, patch, count)
        ref_ws = lib.workspace(theory, patch, pr, k=p["k"], n=1280, m=192, **tyre)
        ws = lib.workspace(theory, patch, pr, k=p["k"], n=n, m=m, **tyre)
        rel, lim = [], []
        for q in pts:
            ref = lib.forces(ref_ws, *q)
            F = lib.forces(ws, *q, extrapolate=ex)
            d = math.hypot(F[0] - ref[0], F[1] - ref[1])
            rel.append(d / math.hypot(ref[0], ref[1]))
            lim.append(d / (p["mu"] * p["Fz"]))
        print(f"{theory:8s} {patch:10s} {mode:>10s} {n:5d} {m:4d} {max(rel):11.2e} {float(np.median(rel)):9.2e} "
              f"{max(lim):12.2e}")


def main(argv=None):
    import sys

    argv = sys.argv[1:] if argv is None else argv
    only_transient = "--transient" in argv or "--transient-ds" in argv
    p = pf.PAPER
    sx = np.linspace(*pf.SIGMA_X_RANGE, 21)
    pts = [(float(x), float(y), float(p["phi"]), float(p["chi_gamma"])) for y in pf.SIGMA_Y_FAMILY for x in sx]
    tmp = Path(tempfile.mkdtemp(prefix="bench_friction_c_"))
    files = fc.render()
    lib = fc.FrictionLibrary(fc.compile_library(tmp, files=files))
    cc = shutil.which("gcc") or shutil.which("cc")
    (tmp / "driver.c").write_text(DRIVER)
    exe = tmp / "driver"
    subprocess.run([cc, "-std=c99", "-O2", "-I", str(tmp), "-o", str(exe), str(tmp / "driver.c"), "-lm"], check=True)
    stdin = "".join(f"{a!r} {b!r} {c!r} {d!r}\n" for a, b, c, d in pts)
    tyre = dict(a=p["a"], b=p["b"], Fz=p["Fz"], mu=p["mu"])
    chosen = {}
    print(f"Gough family of {len(pts)} points, tyre of Figs. 1-2; strict flags {' '.join(STRICT_FLAGS)} -O2")
    print("mode: plain (brushsym_steady_forces) or Richardson (brushsym_steady_forces_extrapolated, "
          "F(n) + (F(n) - F(n/2)) / 3: 1.5 marches)")
    print(f"{'theory':8s} {'patch':10s} {'mode':>10s} {'error of':>6s} {'n':>5s} {'m':>4s} {'error':>9s} "
          f"{'us/point C':>11s} {'us/point ctypes':>15s} {'target':>7s}")
    for theory in ("classic", "exact") if not only_transient else ():
        for patch in ("rectangle", "ellipse"):
            pr = pf.PRESSURE_OF_PATCH[patch]
            ref_ws = lib.workspace(theory, patch, pr, k=p["k"], n=1280, m=192, **tyre)
            ref = np.array([lib.forces(ref_ws, *q)[:2] for q in pts])
            Fref = np.hypot(ref[:, 0], ref[:, 1])
            cache = {}

            def error(n, m, ex, scale):
                if (n, m, ex) not in cache:
                    try:
                        ws = lib.workspace(theory, patch, pr, k=p["k"], n=n, m=m, **tyre)
                        F = np.array([lib.forces(ws, *q, extrapolate=ex)[:2] for q in pts])
                    except fc.CError:  # a grid too coarse for the self-checks (area, load)
                        cache[(n, m, ex)] = (None, math.inf * np.ones(len(pts)))
                    else:
                        cache[(n, m, ex)] = (ws, np.hypot(*(F - ref).T))
                ws, d = cache[(n, m, ex)]
                return ws, float(np.max(d / scale))

            for mode, ex in MODES:
                grids = [g for g in GRIDS if not ex or g[0] % 4 == 0]
                for label, scale in (("|F|", Fref), ("mu Fz", p["mu"] * p["Fz"])):
                    best = None
                    for n, m in sorted(grids, key=lambda g: (g[0] * g[1], g)):
                        ws, err = error(n, m, ex, scale)
                        if err <= 1e-3:
                            best = (n, m, err, ws)
                            break
                    if best is None:
                        print(f"{theory:8s} {patch:10s} {mode:>10s} no grid of the scan reaches 1e-3 of {label}")
                        continue
                    n, m, err, ws = best
                    if label == "|F|":
                        chosen[(theory, patch, mode)] = (n, m)
                    args = [str(exe), str(fc.THEORIES[theory]), str(fc.PATCHES[patch]), str(fc.PRESSURES[pr]), str(n),
                            str(m), "200"] + [repr(float(v)) for v in (p["a"], p["b"], p["Fz"], p["mu"], p["k"])] \
                        + [str(int(ex))]
                    out = subprocess.run(args, input=stdin, capture_output=True, text=True, check=True).stdout.split()
                    us_c = float(out[0])
                    t0 = time.perf_counter()
                    for _ in range(20):
                        for q in pts:
                            lib.forces(ws, *q, extrapolate=ex)
                    us_py = 1e6 * (time.perf_counter() - t0) / (20 * len(pts))
                    print(f"{theory:8s} {patch:10s} {mode:>10s} {label:>6s} {n:5d} {m:4d} {err:9.2e} {us_c:11.2f} "
                          f"{us_py:15.2f} {'<= 50':>7s}")
    if chosen:
        sweep(lib, chosen)
    if "--steady" not in argv and "--transient-ds" not in argv:
        transient(tmp, cc, lib)
    if "--steady" not in argv:
        # --only theory,patch,rows: that one pair of the ds table (e.g. exact,rectangle,arcs)
        only = next((tuple(argv[i + 1].split(",")) for i, v in enumerate(argv[:-1]) if v == "--only"), None)
        transient_ds(tmp, cc, lib, only)
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
