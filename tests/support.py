"""Helpers shared by the test modules (no test module imports another; they import from here).

* paths and subprocess bounds: :data:`ROOT`, :data:`DOCS`, :data:`HANG_TIMEOUT`,
  :data:`SHORT_TIMEOUT`, :func:`sphinx_build` (a documentation build in a subprocess);
* scratch Sphinx projects with figures: :data:`PNG_HELPER`, :func:`conf`;
* the generated evaluators: sampled points inside the patches, initial conditions in NumPy, scalar
  and SymPy form, the bad inputs and their expected errors, a synthetic spec exercising the
  generator, and importing a generated module from a folder.
"""

from __future__ import annotations

import dataclasses
import importlib.util
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import sympy as sp

from brushsym.codegen import generate
from brushsym.codegen.spec import Arg, Callback, Condition, KernelSpec, Output
from brushsym.numeric import brushsym_numeric as bn
from brushsym.symbolic import symbols as S

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"


# Wall-clock bounds of the subprocesses the tests start.  They are there to catch a hang, never to
# judge speed: a test's verdict must not depend on an idle machine.  A documentation build (or the
# README's main command) with a cold cache runs every claim, about 800 CPU-seconds on one core, plus
# the pages and figures; on a 2-core machine shared by the other test worker and other jobs it can
# take several times its idle wall time, so the bound is hours, not the minutes it takes idle.
HANG_TIMEOUT = 4 * 3600
# a short subprocess (an example of the docs, a compiled C example): seconds idle, minutes loaded
SHORT_TIMEOUT = 1800


@dataclasses.dataclass
class DocsBuild:
    srcdir: Path
    outdir: Path
    seconds: float
    output: str


def sphinx_build(srcdir, outdir, *extra, timeout=HANG_TIMEOUT):
    """Run ``sphinx-build -W --keep-going -b html`` in a subprocess (``timeout``: a bound that
    only catches a hang, :data:`HANG_TIMEOUT`)."""
    cmd = [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-b", "html", *extra,
           str(srcdir), str(outdir)]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=timeout)
    return proc, time.perf_counter() - t0


# ---------------------------------------------------------------------------
# figures
# ---------------------------------------------------------------------------
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def check_png(path):
    """``path`` is a drawn PNG figure (not an empty canvas) of more than 600 x 400 pixels."""
    data = path.read_bytes()
    assert data[:8] == PNG_MAGIC
    assert len(data) > 20_000
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert width > 600 and height > 400


# ---------------------------------------------------------------------------
# scratch Sphinx projects with figures
# ---------------------------------------------------------------------------
PNG_HELPER = '''
import struct, zlib

from brushsym.sphinx.registry import figure


def _png(path):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    raw = b"".join(b"\\x00" + bytes([255, 0, 0] * 4) for _ in range(4))
    with open(path, "wb") as f:
        f.write(b"\\x89PNG\\r\\n\\x1a\\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 4, 4, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))

'''


def conf(plots_dir, module, require_all_figures=True) -> str:
    """The ``conf.py`` of a scratch project using the brushsym extension, with the figure module
    ``module`` (a file in ``plots_dir``) and no claim required on its pages."""
    return (f"import sys\nsys.path.insert(0, {str(plots_dir)!r})\n"
            f'extensions = ["sphinx.ext.mathjax", "brushsym.sphinx.ext"]\n'
            f'brushsym_figure_modules = ["{module}"]\n'
            f"brushsym_require_all_figures = {bool(require_all_figures)}\n"
            f"brushsym_require_all_claims = False\n"
            f'exclude_patterns = ["_build"]\n')


# ---------------------------------------------------------------------------
# the generated evaluators
# ---------------------------------------------------------------------------
REL_TOL = 1e-13  # normwise, NumPy (double) vs 50-digit reference
SEED = 20220165


C1, C2 = 0.0125, -0.0075  # initial-condition amplitudes (m per m)


def patch_of(name):
    return "ellipse" if name.endswith("ellipse") else "rectangle"


def x_leading(patch, y, a, b):
    return a * np.sqrt(1 - (y * y) / (b * b)) if patch == "ellipse" else a + 0 * y


def ic_numpy(patch, a, b):
    """Initial deflection vanishing on the leading edge of the patch, for arrays."""
    if patch == "rectangle":
        return lambda X, Y: (C1 * (a - X) * (1 + Y / b), C2 * (a - X) * (X + Y))
    return lambda X, Y: (C1 * (a * np.sqrt(1 - (Y * Y) / (b * b)) - X) * (1 + Y / b),
                         C2 * (a * np.sqrt(1 - (Y * Y) / (b * b)) - X) * (X + Y))


def ic_scalar(patch, a, b):
    """The same, for floats (C callbacks)."""
    import math

    if patch == "rectangle":
        return lambda X, Y: (C1 * (a - X) * (1 + Y / b), C2 * (a - X) * (X + Y))
    return lambda X, Y: (C1 * (a * math.sqrt(1 - (Y * Y) / (b * b)) - X) * (1 + Y / b),
                         C2 * (a * math.sqrt(1 - (Y * Y) / (b * b)) - X) * (X + Y))


def ic_sympy(patch, a, b):
    """The same as exact SymPy expressions (a, b: the doubles, as rationals)."""
    a, b = sp.Rational(a), sp.Rational(b)
    c1, c2 = sp.Rational(C1), sp.Rational(C2)
    if patch == "rectangle":
        xl = lambda Y: a  # noqa: E731
    else:
        xl = lambda Y: a * sp.sqrt(1 - Y ** 2 / b ** 2)  # noqa: E731
    return lambda X, Y: (c1 * (xl(Y) - X) * (1 + Y / b), c2 * (xl(Y) - X) * (X + Y))


def sample(name, rng, n):
    """Seeded random inputs of kernel ``name``: points strictly inside the patch,
    s spread so that both sides of the travelling edge xi = s are hit; the
    patch semi-axes are scalars (the initial condition depends on them)."""
    patch = patch_of(name)
    a, b = float(rng.uniform(0.05, 0.15)), float(rng.uniform(0.03, 0.10))
    v = dict(sigma_x=rng.uniform(-0.3, 0.3, n), sigma_y=rng.uniform(-0.3, 0.3, n),
             phi=rng.uniform(-8, 8, n), a=a, b=b)
    if "forces" in name:
        v.update(k=rng.uniform(1e6, 1e8, n), a=rng.uniform(0.05, 0.15, n),
                 b=rng.uniform(0.03, 0.10, n))
        return v
    if patch == "rectangle":
        v["x"], v["y"] = a * rng.uniform(-0.999, 0.999, n), b * rng.uniform(-0.999, 0.999, n)
    else:
        r, t = 0.999 * np.sqrt(rng.uniform(0, 1, n)), rng.uniform(0, 2 * np.pi, n)
        v["x"], v["y"] = a * r * np.cos(t), b * r * np.sin(t)
    if name.startswith("classic_u_") and "steady" not in name:
        xi = x_leading(patch, v["y"], a, b) - v["x"]
        v["s"] = np.where(np.arange(n) % 2 == 0, xi * rng.uniform(0.0, 0.95, n),
                          xi + rng.uniform(0.01, 1.5, n) * a)
        assert np.any(xi < v["s"]) and np.any(xi >= v["s"])
    return v


def call_args(spec, values):
    return [values[a.name] for a in spec.args]


def numpy_call(spec, values, ic=None):
    fn = getattr(bn, spec.name)
    cbs = [ic] if spec.callbacks else []
    return np.array(fn(*call_args(spec, values), *cbs))


def normwise_error(num, ref):
    num, ref = np.atleast_2d(num), np.atleast_2d(ref)
    return max(np.linalg.norm(u - r) / np.linalg.norm(r) for u, r in zip(num, ref))


BAD_INDEX = 3


def _base(name, n=8):
    """Valid inputs of ``name`` (arrays of n points) and a valid IC; point 3 is
    in the transient region of the global kernels."""
    patch = patch_of(name)
    a, b = 0.1, 0.05
    y = np.linspace(-0.03, 0.03, n)
    x = np.linspace(-0.05, 0.05, n)
    v = dict(x=x, y=y, sigma_x=np.full(n, 0.1), sigma_y=np.full(n, -0.05), phi=np.full(n, 2.0),
             a=np.full(n, a), b=np.full(n, b), k=np.full(n, 1e7), s=np.full(n, 0.02),
             ux=np.linspace(-1e-3, 1e-3, n), uy=np.full(n, 2e-4), qz=np.full(n, 2e5),
             mu=np.full(n, 0.9))
    return v, ic_numpy(patch, a, b)


def _nan_at_point3(name):
    v, ic = _base(name)
    X3 = v["s"][BAD_INDEX] + v["x"][BAD_INDEX]

    def bad(X, Y):
        ux0, uy0 = ic(X, Y)
        return np.where(X == X3, np.nan, ux0), uy0
    return bad


def _ic_not_vanishing(name):
    _, ic = _base(name)
    return lambda X, Y: (ic(X, Y)[0] + np.where(Y == Y3, 1e-4, 0.0), ic(X, Y)[1])


Y3 = np.linspace(-0.03, 0.03, 8)[BAD_INDEX]

#: (kernel, argument changes at point 3, callback or None, condition text, equation)
BAD = [
    ("classic_u_steady_rectangle", {"a": 0.0}, None, "a > 0 (semilength of the patch)", "55"),
    ("classic_u_steady_rectangle", {"a": -0.1}, None, "a > 0 (semilength of the patch)", "55"),
    ("classic_u_rectangle", {"b": 0.0}, None, "b > 0 (semiwidth of the patch)", "55"),
    ("classic_u_steady_ellipse", {"a": -0.1}, None, "a > 0 (semilength of the patch)", "65"),
    ("classic_u_ellipse", {"b": -1e-3}, None, "b > 0 (semiwidth of the patch)", "65"),
    ("classic_forces_rectangle", {"k": 0.0}, None, "k > 0 (bristle stiffness", "8"),
    ("classic_forces_ellipse", {"k": -1e7}, None, "k > 0 (bristle stiffness", "8"),
    ("classic_forces_ellipse", {"b": 0.0}, None, "b > 0 (semiwidth of the patch)", "65"),
    ("classic_u_steady_rectangle", {"x": 0.1000001}, None,
     "point inside the rectangular patch |x| <= a, |y| <= b", "55"),
    ("classic_u_rectangle", {"y": -0.06}, None,
     "point inside the rectangular patch |x| <= a, |y| <= b", "55"),
    ("classic_u_steady_ellipse", {"x": 0.09, "y": 0.03}, None,
     "point inside the elliptical patch", "65"),
    ("classic_u_ellipse", {"x": -0.1, "y": 1e-3}, None,
     "point inside the elliptical patch", "65"),
    ("classic_u_rectangle", {"s": -1e-9}, None, "s >= 0 (travelled distance)", "11"),
    ("classic_u_ellipse", {"s": -0.5}, None, "s >= 0 (travelled distance)", "11"),
    ("classic_u_steady_rectangle", {"x": np.nan}, None, "x finite", None),
    ("classic_u_rectangle", {"phi": np.inf}, None, "phi finite", None),
    ("classic_u_ellipse", {"s": -np.inf}, None, "s finite", None),
    ("classic_forces_rectangle", {"sigma_y": np.nan}, None, "sigma_y finite", None),
    ("sliding_indicator", {"mu": 0.0}, None, "mu > 0 (friction coefficient)", "4"),
    ("sliding_indicator", {"mu": -1.0}, None, "mu > 0 (friction coefficient)", "4"),
    ("sliding_indicator", {"k": 0.0}, None, "k > 0 (bristle stiffness", "8"),
    ("sliding_indicator", {"qz": -1.0}, None, "q_z >= 0 (contact pressure)", "4"),
    ("sliding_indicator", {"uy": np.nan}, None, "uy finite", None),
    ("classic_u_rectangle", {}, "not_vanishing",
     "initial condition u_t0 = 0 on the leading edge", "11"),
    ("classic_u_ellipse", {}, "not_vanishing",
     "initial condition u_t0 = 0 on the leading edge", "11"),
    ("classic_u_rectangle", {}, "nan", "finite values of the callback ic", None),
    ("classic_u_ellipse", {}, "nan", "finite values of the callback ic", None),
]


def bad_case(specs, case):
    """(spec, argument list, NumPy callback, condition, equation) of a BAD entry."""
    name, changes, cb, text, eq = case
    spec = specs[name]
    v, ic = _base(name)
    for key, val in changes.items():
        v[key] = v[key].copy()
        v[key][BAD_INDEX] = val
    if cb == "nan":
        ic = _nan_at_point3(name)
    elif cb == "not_vanishing":
        ic = _ic_not_vanishing(name)
    return spec, call_args(spec, v), ic, text, eq


def _ids(case):
    return f"{case[0]}-{case[3].split(' (')[0]}-{','.join(case[1]) or case[2]}"


def synthetic_spec():
    """Nested Piecewise (3 branches), trigonometric functions, atan2, a large
    power, pi, a callback used in a branch condition and inside a branch, an
    output that is an argument and a constant branch."""
    x, y = S.x, S.y
    a = S.a
    F = sp.Function("F", real=True)
    G = sp.Function("G", real=True)
    u = sp.Piecewise((sp.sin(x) * sp.cos(y) / a ** 3 + sp.atan2(y, x + 2 * a), x < -a / 3),
                     (sp.sqrt(a ** 2 - x ** 2) * F(x, y) ** 2, F(x + a, y) < 1),
                     (sp.Rational(7, 3) + sp.pi * G(x, y) * x ** 5, True))
    w = sp.exp(-x ** 2 / a ** 2) + sp.Abs(y) ** sp.Rational(3, 2)
    # sums of squares under roots: printed as (nested) hypot
    h = sp.sqrt(a ** 2 * x ** 2 + 4 * y ** 2) + (x ** 2 + y ** 2 + a ** 2) ** sp.Rational(-3, 2)
    return KernelSpec(
        doc="A synthetic kernel exercising the generator.",
        args=[Arg(x, "x", "abscissa", "m"), Arg(y, "y", "ordinate", "m"),
              Arg(a, "a", "half width", "m")],
        outputs=[Output("u", u, "piecewise output", "-"), Output("w", w, "smooth output", "-"),
                 Output("yy", y, "copy of y", "m"), Output("h", h, "hypot output", "-")],
        conditions=[Condition(sp.Gt(a, 0, evaluate=False), "a > 0 (half width)", "1"),
                    Condition(sp.Abs(x) <= a, "|x| <= a (inside)", "2"),
                    Condition(y > -1, "y > -1", None)],
        callbacks=[Callback("cb", (F, G), ("x", "y"), "two user functions")],
        name="synthetic", claim_id="test.synthetic")


def import_generated(tmp_path, kernels, modname):
    from brushsym.codegen import numpy_printer

    path = tmp_path / f"{modname}.py"
    path.write_text(numpy_printer.render_module(kernels, generate.header(kernels, "test", "py")))
    spec = importlib.util.spec_from_file_location(modname, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[modname] = mod
    spec.loader.exec_module(mod)
    return mod


def synthetic_values(rng, n=60):
    a = 0.7
    return dict(x=a * rng.uniform(-1, 1, n), y=rng.uniform(-0.9, 1.5, n), a=np.full(n, a))


SYN_F = (lambda X, Y: 0.5 + np.sin(3 * X) * Y, lambda X, Y: X - Y * Y)
SYN_F_SYMPY = lambda X, Y: (sp.Rational(1, 2) + sp.sin(3 * X) * Y, X - Y ** 2)  # noqa: E731
