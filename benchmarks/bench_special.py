"""Throughput of generated kernels using the special functions of brushsym.symbolic.special.

Run from the repository root::

    .venv/bin/python benchmarks/bench_special.py [--points N] [--repeat R]

Kernels (generated through the normal path: spec, lowering, both printers; C
compiled here with gcc -O2 and called with ctypes):

* ``ediv``: the real and imaginary parts of ``Ediv(k p, k q)`` times ``exp(-s)``
  (one Ediv per point: two sin/cos pairs or the series, plus an exp);
* ``mixed``: ``Sinc``, ``Atan2c`` and ``EllipseDepth`` with ``sqrt`` and ``cos``
  (a handful of libm calls);
* ``naive_ediv``: the same as ``ediv`` written with the definition (for
  comparison; it is not accurate at p ~ q).

Arguments are spread over the branches: |p|, |q| up to 50, half of the points
with q close to p.  Prints points per second, best of R runs (default 5) on N
points (default 10^6).  It only prints; nothing is asserted.
"""

from __future__ import annotations

import argparse
import importlib.util
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import sympy as sp

from brushsym.codegen import c_printer, generate, numpy_printer
from brushsym.codegen.cbuild import CLibrary, compile_library
from brushsym.codegen.ir import lower
from brushsym.codegen.spec import Arg, KernelSpec, Output
from brushsym.symbolic.special import Atan2c, Ediv, EllipseDepth, Sinc, expand_special


def specs():
    p, q, s, k, x, y = sp.symbols("p q s k x y", real=True)
    a, b = sp.symbols("a b", positive=True)
    e = Ediv(k * p, k * q)
    args = [Arg(p, "p", "p", "-"), Arg(q, "q", "q", "-"), Arg(s, "s", "s", "-"),
            Arg(k, "k", "k", "-")]
    outs = [Output("re", sp.exp(-s) * sp.re(e), "re", "-"),
            Output("im", sp.exp(-s) * sp.im(e), "im", "-")]
    mixed = KernelSpec(
        doc="Sinc, Atan2c, EllipseDepth", claim_id="bench.mixed", name="mixed", conditions=[],
        args=[Arg(x, "x", "x", "-"), Arg(y, "y", "y", "-"), Arg(a, "a", "a", "-"),
              Arg(b, "b", "b", "-")],
        outputs=[Output("u", Sinc(x * y) * sp.sqrt(a * b) + sp.cos(x) * Atan2c(y, x, a),
                        "u", "-"),
                 Output("w", EllipseDepth(x, y, a, b), "w", "-")])
    return [KernelSpec(doc="Ediv", args=args, outputs=outs, conditions=[], name="ediv",
                       claim_id="bench.ediv"),
            mixed,
            KernelSpec(doc="Ediv, naive", args=args, conditions=[], name="naive_ediv",
                       claim_id="bench.naive",
                       outputs=[Output(o.name, expand_special(o.expr), o.doc, o.unit)
                                for o in outs])]


def best(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--points", type=int, default=10 ** 6)
    ap.add_argument("--repeat", type=int, default=5)
    opts = ap.parse_args(argv)
    kernels = [lower(s, module="benchmarks.bench_special") for s in specs()]
    tmp = Path(tempfile.mkdtemp(prefix="bench_special_"))
    (tmp / "bench_numeric.py").write_text(
        numpy_printer.render_module(kernels, generate.header(kernels, "bench", "py")))
    h, c = c_printer.render_library(kernels, generate.header(kernels, "bench", "c"),
                                    "brushsym_numeric.h")
    (tmp / "brushsym_numeric.h").write_text(h)
    (tmp / "brushsym_numeric.c").write_text(c)
    spec = importlib.util.spec_from_file_location("bench_numeric", tmp / "bench_numeric.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules["bench_numeric"] = mod
    spec.loader.exec_module(mod)
    lib = CLibrary(compile_library(tmp, srcdir=tmp), kernels=mod.KERNELS)
    rng = np.random.default_rng(1)
    n = opts.points
    pv = rng.uniform(-50, 50, n)
    qv = np.where(rng.uniform(0, 1, n) < 0.5, pv * (1 + rng.uniform(-1e-6, 1e-6, n)),
                  rng.uniform(-50, 50, n))
    data = {"ediv": [pv, qv, rng.uniform(0, 1, n), rng.uniform(0.01, 1, n)],
            "mixed": [rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(1, 2, n),
                      rng.uniform(1, 2, n)]}
    data["naive_ediv"] = data["ediv"]
    print(f"{n} points, best of {opts.repeat}")
    print(f"{'kernel':12s} {'C (Mpts/s)':>12s} {'NumPy (Mpts/s)':>15s}")
    for k in kernels:
        args = data[k.name]
        tc = best(lambda: lib.call(k.name, *args), opts.repeat)
        with np.errstate(all="ignore"):
            tn = best(lambda: getattr(mod, k.name)(*args), opts.repeat)
        print(f"{k.name:12s} {n / tc / 1e6:12.1f} {n / tn / 1e6:15.1f}")


if __name__ == "__main__":
    main()
