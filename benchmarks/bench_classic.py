"""Throughput of the generated evaluators of the classic theory (Sect. 4.1).

Run from the repository root::

    .venv/bin/python benchmarks/bench_classic.py [--points N] [--repeat R] [--no-verify]

For each kernel it times, on N points (default 10^6; x, y, s are arrays, the
slips, spin and semi-axes scalars), the generated NumPy function, the
generated C function (compiled here with gcc -O2 and called with ctypes; its
inputs are arrays of N doubles, materialised before timing) and
``sympy.lambdify(..., modules="numpy")`` of the same SymPy expression, and
prints points per second and the ratio lambdify time / generated time
(> 1: the generated code is faster).  The generated code validates its
inputs, the lambdified expression does not.

The global (transient) kernel needs the initial condition: a simple
U0 = c (a - x)(1 + y), vanishing on the leading edge.  NumPy and lambdify get
it as a vectorised Python function; C gets it as a C function compiled from a
small snippet (and, on a second line, as a ctypes Python callback, which costs
one Python call per point).

Finally it runs ``brushsym verify`` on the claims of Sect. 4.1 in a fresh
interpreter and prints the wall time against the 20 s target.

Best of R runs (default 5).  It only prints; nothing is asserted.
"""

from __future__ import annotations

import argparse
import ctypes
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import sympy as sp

from brushsym.verification.claims import REGISTRY
from brushsym.codegen.cbuild import CLibrary, callback_type, compile_library, compile_snippet
from brushsym.numeric import brushsym_numeric as bn

C_IC = 0.0125  # amplitude of the initial condition (m per m)
VERIFY_TARGET = 20.0  # s

IC_SNIPPET = r"""
/* U0 = c (a - x) (1 + y), 0: ctx points to {a, c} */
void bench_ic(double x, double y, double *out, void *ctx)
{
    const double *p = (const double *)ctx;
    out[0] = p[1] * (p[0] - x) * (1 + y);
    out[1] = 0.0;
}
"""


def best(fn, repeat):
    fn()  # warm up
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def lambdified(spec, ic=None):
    """sympy.lambdify (numpy) of the spec's outputs, the IC given as functions."""
    syms = [a.symbol for a in spec.args]
    mods = ["numpy"]
    if spec.callbacks:
        fx, fy = spec.callbacks[0].functions
        mods = [{fx.__name__: lambda X, Y: ic(X, Y)[0], fy.__name__: lambda X, Y: ic(X, Y)[1]},
                "numpy"]
    return sp.lambdify(syms, [o.expr for o in spec.outputs], modules=mods)


def inputs(name, n, rng):
    a, b = 0.1, 0.05
    v = dict(sigma_x=0.05, sigma_y=-0.1, phi=3.0, a=a, b=b)
    if name.endswith("ellipse"):
        r, t = 0.999 * np.sqrt(rng.uniform(0, 1, n)), rng.uniform(0, 2 * np.pi, n)
        v["x"], v["y"] = a * r * np.cos(t), b * r * np.sin(t)
    else:
        v["x"], v["y"] = a * rng.uniform(-1, 1, n), b * rng.uniform(-1, 1, n)
    v["s"] = rng.uniform(0, 2 * a, n)  # about half of the points in each branch
    return v


def row(label, n, t, t_ref=None):
    rate = n / t
    ratio = f"{t_ref / t:6.2f}x" if t_ref is not None else "       "
    print(f"  {label:<44} {t * 1e3:9.2f} ms  {rate:12.3e} points/s  {ratio}")


def bench_kernel(name, lib, specs, n, repeat, rng, tmp):
    spec = specs[name]
    v = inputs(name, n, rng)
    args = [v[a.name] for a in spec.args]
    c_args = [np.ascontiguousarray(np.broadcast_to(np.asarray(x, float), (n,))) for x in args]
    print(f"\n{name}  ({n:.0e} points; ratio = lambdify time / this time)")
    if spec.callbacks:
        a = v["a"]
        ic = lambda X, Y: (C_IC * (a - X) * (1 + Y), 0 * X)  # noqa: E731
        fn = getattr(bn, name)
        lam = lambdified(spec, ic)
        with np.errstate(all="ignore"):
            t_lam = best(lambda: lam(*args), repeat)
        t_np = best(lambda: fn(*args, ic), repeat)
        so = compile_snippet(IC_SNIPPET, tmp, "benchic")
        cb = ctypes.cast(so.bench_ic, callback_type(2))
        ctx = (ctypes.c_double * 2)(a, C_IC)
        ctxp = ctypes.cast(ctx, ctypes.c_void_p)
        t_c = best(lambda: lib.call(name, *c_args, callbacks=[cb], contexts=[ctxp]), repeat)
        pycb = lib.callback(lambda X, Y: (C_IC * (a - X) * (1 + Y), 0.0))
        t_cpy = best(lambda: lib.call(name, *c_args, callbacks=[pycb]), 1)
        # agreement (not timed)
        ref = np.array(fn(*args, ic))
        dc = np.max(np.abs(np.array(lib.call(name, *c_args, callbacks=[cb], contexts=[ctxp]))
                           - ref))
        with np.errstate(all="ignore"):
            dl = np.max(np.abs(np.array(lam(*args)) - ref))
        row("sympy.lambdify (numpy.select over branches)", n, t_lam, t_lam)
        row("generated NumPy (Python IC)", n, t_np, t_lam)
        row("generated C (IC: C function from a snippet)", n, t_c, t_lam)
        row("generated C (IC: ctypes Python callback)", n, t_cpy, t_lam)
    else:
        fn = getattr(bn, name)
        lam = lambdified(spec)
        t_lam = best(lambda: lam(*args), repeat)
        t_np = best(lambda: fn(*args), repeat)
        t_c = best(lambda: lib.call(name, *c_args), repeat)
        ref = np.array(fn(*args))
        dc = np.max(np.abs(np.array(lib.call(name, *c_args)) - ref))
        dl = np.max(np.abs(np.array(lam(*args)) - ref))
        row("sympy.lambdify", n, t_lam, t_lam)
        row("generated NumPy", n, t_np, t_lam)
        row("generated C", n, t_c, t_lam)
    print(f"  max |C - NumPy| = {dc:.1e} m, max |lambdify - NumPy| = {dl:.1e} m")


def bench_verify():
    code = ("from brushsym.verification.claims import REGISTRY\n"
            "from brushsym.verification.verify import run_claims\n"
            "ids = [c.id for c in REGISTRY.select() if c.section == '4.1']\n"
            "r = run_claims(ids)\n"
            "print(len(r), sum(x.ok for x in r), ' '.join(ids))\n")
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    wall = time.perf_counter() - t0
    print("\nbrushsym verify, Sect. 4.1 claims (fresh interpreter, run_claims)")
    if proc.returncode != 0:
        print(f"  FAILED to run (exit {proc.returncode}):\n{proc.stderr[-2000:]}")
        return
    nclaims, nok, ids = proc.stdout.strip().split(" ", 2)
    print(f"  {nok}/{nclaims} claims verified: {ids}")
    status = "within" if wall <= VERIFY_TARGET else "OVER"
    print(f"  wall time {wall:.1f} s (target {VERIFY_TARGET:.0f} s: {status})")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--points", type=int, default=10 ** 6)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--no-verify", action="store_true", help="skip the brushsym verify timing")
    args = p.parse_args(argv)
    rng = np.random.default_rng(2022)
    specs = {s.name: s for s in REGISTRY.kernel_specs()}
    import platform

    print(f"brushsym generated evaluators, {platform.python_implementation()} "
          f"{platform.python_version()}, NumPy {np.__version__}, SymPy {sp.__version__}, "
          f"{platform.machine()}")
    with tempfile.TemporaryDirectory() as tmp:
        lib = CLibrary(compile_library(tmp))
        print(f"C library: gcc -std=c99 -O2, {Path(tmp).name}/libbrushsym_numeric.so")
        for name in ("classic_u_steady_rectangle", "classic_u_steady_ellipse",
                     "classic_u_rectangle"):
            bench_kernel(name, lib, specs, args.points, args.repeat, rng, tmp)
    if not args.no_verify:
        bench_verify()


if __name__ == "__main__":
    main()
