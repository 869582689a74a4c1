"""The generated C99 library: it compiles cleanly (gcc -std=c99 -Wall -Wextra
-Werror -pedantic), and through ctypes it gives the NumPy evaluator's values
(to ~1e-14) and the 50-digit SymPy values, and the same errors (code, index of
the offending point, message naming the condition and its equation).  A callback
that leaves a value unwritten, or a Python callback that raises, is an error,
not a silently wrong result."""

from __future__ import annotations

import ctypes
import math
import shutil
import subprocess

import numpy as np
import pytest

from support import (BAD, BAD_INDEX, REL_TOL, SEED, SYN_F, SYN_F_SYMPY, _ids,
                          bad_case, call_args, ic_numpy, ic_scalar, import_generated,
                          normwise_error, numpy_call, patch_of, sample, synthetic_spec,
                          synthetic_values)

from brushsym.verification.claims import REGISTRY
from brushsym.codegen import c_printer, generate
from brushsym.codegen.cbuild import (STRICT_FLAGS, CError, CLibrary, callback_type,
                                     compile_library, compile_snippet, source_dir)
from brushsym.codegen.reference import reference_values
from brushsym.errors import InputError
from brushsym.numeric import brushsym_numeric as bn

GCC = shutil.which("gcc")


@pytest.fixture(autouse=True)
def _gcc_is_required():
    """The generated C is part of the product: no compiler is a failure, not a skip."""
    if GCC is None:
        pytest.fail("gcc not found: install it ('apt-get install gcc libc6-dev'; "
                    "python3 tasks.py test does so)")
C_VS_NUMPY = 1e-14


@pytest.fixture(scope="module")
def specs():
    return {s.name: s for s in REGISTRY.kernel_specs()}


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    return CLibrary(compile_library(tmp_path_factory.mktemp("clib")))


def c_ic(lib, patch, a, b, nan_at=None):
    f = ic_scalar(patch, a, b)
    if nan_at is not None:
        g = f
        f = lambda X, Y: (math.nan, 0.0) if X == nan_at else g(X, Y)  # noqa: E731
    return lib.callback(f)


@pytest.mark.parametrize("opt", ["-O0", "-O2"])
def test_compiles_cleanly(tmp_path, opt):
    for name in ("brushsym_numeric.c",):
        cmd = [GCC, *STRICT_FLAGS, opt, "-c", str(source_dir() / name), "-o",
               str(tmp_path / "x.o")]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        assert proc.returncode == 0 and not proc.stderr, proc.stderr
    # the header alone is valid C99 (and C++-safe)
    (tmp_path / "h.c").write_text('#include "brushsym_numeric.h"\nint brushsym_dummy_;\n')
    proc = subprocess.run([GCC, *STRICT_FLAGS, "-I", str(source_dir()), "-c", str(tmp_path / "h.c"),
                           "-o", str(tmp_path / "h.o")], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    # libm only: no other undefined symbol than those of libc/libm
    so = compile_library(tmp_path)
    nm = shutil.which("nm")
    if nm:
        out = subprocess.run([nm, "-D", "--undefined-only", str(so)], capture_output=True,
                             text=True).stdout
        undefined = {ln.split()[-1].split("@")[0] for ln in out.splitlines() if ln.strip()}
        # C99 <math.h> only (sincos: gcc merges sin and cos of one argument into the libm call)
        allowed = {"sqrt", "hypot", "fabs", "pow", "exp", "atan2", "sin", "cos", "atan", "log",
                   "frexp", "ldexp", "sincos", "fma", "fmax", "cexp", "cpow",
                   "__cxa_finalize", "_ITM_registerTMCloneTable", "_ITM_deregisterTMCloneTable",
                   "__gmon_start__"}
        assert undefined <= allowed, undefined - allowed


def test_c_callback_compiled_from_c(tmp_path, lib, specs):
    """A callback written in C, with its parameters passed through ctx."""
    so = compile_snippet(r"""
void ic_rect(double x, double y, double *out, void *ctx)
{
    const double *c = (const double *)ctx; /* a, b, C1, C2 */
    out[0] = c[2] * (c[0] - x) * (1 + y / c[1]);
    out[1] = c[3] * (c[0] - x) * (x + y);
}
""", tmp_path, "icrect")
    from support import C1, C2

    rng = np.random.default_rng(SEED + 3)
    v = sample("classic_u_rectangle", rng, 64)
    params = (ctypes.c_double * 4)(v["a"], v["b"], C1, C2)
    cb = ctypes.cast(so.ic_rect, callback_type(2))
    spec = specs["classic_u_rectangle"]
    c = np.array(lib.call("classic_u_rectangle", *call_args(spec, v), callbacks=[cb],
                          contexts=[ctypes.cast(params, ctypes.c_void_p)]))
    num = numpy_call(spec, v, ic_numpy("rectangle", v["a"], v["b"]))
    assert normwise_error(c, num) < C_VS_NUMPY


def test_strerror_and_null_pointers(lib):
    assert lib.strerror(0) == "success"
    assert "condition" in lib.strerror(2)
    assert lib.strerror(12345) == "unknown status code"
    f = lib.lib.brushsym_classic_u_steady_rectangle
    err = __import__("brushsym.codegen.cbuild", fromlist=["BrushsymError"]).BrushsymError()
    out = (ctypes.c_double * 1)()
    rc = f(1, None, None, None, None, None, None, None, out, out, ctypes.byref(err))
    assert rc == 5 and err.code == 5 and b"null pointer" in err.message
    # n = 0: nothing to do, pointers unused
    assert f(0, *([None] * 9), ctypes.byref(err)) == 0 and err.code == 0
    rc, err, _ = lib.call("classic_u_rectangle", 0.0, 0.0, 0.01, 0.1, 0.0, 0.0, 0.1, 0.05,
                          callbacks=[callback_type(2)()], raw=True)
    assert rc == 5 and b"callback ic" in err.message


def _c_bad_callback(lib, name, cb):
    from support import _base

    v, _ = _base(name)
    patch = patch_of(name)
    if cb == "nan":
        return c_ic(lib, patch, 0.1, 0.05, nan_at=v["s"][BAD_INDEX] + v["x"][BAD_INDEX])
    if cb == "not_vanishing":
        from support import Y3

        f = ic_scalar(patch, 0.1, 0.05)
        return lib.callback(lambda X, Y: (f(X, Y)[0] + (1e-4 if Y == Y3 else 0.0), f(X, Y)[1]))
    return c_ic(lib, patch, 0.1, 0.05)


@pytest.mark.parametrize("case", BAD, ids=[_ids(c) for c in BAD])
def test_bad_input_gives_code_index_and_message(lib, specs, case):
    spec, args, ic, text, eq = bad_case(specs, case)
    cbs = [_c_bad_callback(lib, spec.name, case[2])] if spec.callbacks else []
    rc, err, _ = lib.call(spec.name, *args, callbacks=cbs, raw=True)
    assert rc != 0 and err.code == rc
    assert err.index == BAD_INDEX
    msg = err.message.decode()
    where = f", Eq. ({eq})" if eq else ""
    assert msg.startswith(f"condition {text}") and msg.endswith(f"violated{where}"), msg
    # the same message as the NumPy evaluator's, without the detail
    with pytest.raises(InputError) as exc:
        getattr(bn, spec.name)(*args, *([ic] if spec.callbacks else []))
    assert str(exc.value).startswith(msg + ": ")
    expected = (3 if case[2] == "nan"  # BRUSHSYM_E_CALLBACK
                else 1 if text.endswith(" finite")  # BRUSHSYM_E_NONFINITE_INPUT
                else 2)  # BRUSHSYM_E_CONDITION
    assert rc == expected
    with pytest.raises(CError):
        lib.call(spec.name, *args, callbacks=cbs)


def test_nonfinite_output_is_an_error(lib):
    rc, err, _ = lib.call("classic_forces_rectangle", 0.0, 1e300, 0.0, 1e300, 1.0, 1.0, raw=True)
    assert rc == 4 and b"finite output Fy" in err.message


def test_synthetic_spec_in_c(tmp_path):
    from brushsym.codegen.ir import lower

    k = lower(synthetic_spec(), module="tests.test_codegen")
    mod = import_generated(tmp_path, [k], "syn_numeric_c")
    h, c = c_printer.render_library([k], generate.header([k], "test", "c"), "brushsym_numeric.h")
    (tmp_path / "brushsym_numeric.h").write_text(h)
    (tmp_path / "brushsym_numeric.c").write_text(c)
    lib = CLibrary(compile_library(tmp_path, srcdir=tmp_path), kernels=mod.KERNELS)
    v = synthetic_values(np.random.default_rng(SEED + 8))
    cb = lib.callback(lambda X, Y: (0.5 + math.sin(3 * X) * Y, X - Y * Y))
    out = np.array(lib.call("synthetic", v["x"], v["y"], v["a"], callbacks=[cb]))
    num = np.array(mod.synthetic(v["x"], v["y"], v["a"], lambda X, Y: (SYN_F[0](X, Y),
                                                                      SYN_F[1](X, Y))))
    assert normwise_error(out, num) < C_VS_NUMPY
    ref = reference_values(synthetic_spec(), v, {"cb": SYN_F_SYMPY})
    assert normwise_error(out, ref) < REL_TOL


CALLBACK_KERNELS = ["classic_u_rectangle", "classic_u_ellipse"]
CALLBACK_MESSAGE = "condition finite values of the callback ic violated"


def _valid_args(specs, name):
    from support import _base

    v, _ = _base(name)
    return v, call_args(specs[name], v)


@pytest.mark.parametrize("name", CALLBACK_KERNELS)
def test_c_callback_that_does_not_write_its_results_is_an_error(tmp_path, lib, specs, name):
    """out[] starts as NaN: a value the callback leaves unwritten is not finite."""
    so = compile_snippet(r"""
void ic_writes_nothing(double x, double y, double *out, void *ctx)
{
    (void)x; (void)y; (void)out; (void)ctx;
}

void ic_writes_out0(double x, double y, double *out, void *ctx)
{
    (void)y; (void)ctx;
    out[0] = 0.0 * x;
}
""", tmp_path, "icforget")
    _, args = _valid_args(specs, name)
    for fn in (so.ic_writes_nothing, so.ic_writes_out0):
        cb = ctypes.cast(fn, callback_type(2))
        # dirty the stack with finite values first (what an uninitialised out[] would read)
        lib.call(name, *args, callbacks=[c_ic(lib, patch_of(name), 0.1, 0.05)])
        rc, err, _ = lib.call(name, *args, callbacks=[cb], raw=True)
        assert rc == 3 and err.code == 3 and err.index == 0, (rc, err.index)
        assert err.message.decode() == CALLBACK_MESSAGE


@pytest.mark.parametrize("name", CALLBACK_KERNELS)
def test_python_callback_that_raises_is_an_error(lib, specs, name):
    class NoIC(Exception):
        pass

    v, args = _valid_args(specs, name)
    good = ic_scalar(patch_of(name), 0.1, 0.05)
    X3 = v["s"][BAD_INDEX] + v["x"][BAD_INDEX]

    def raises_everywhere(X, Y):
        raise NoIC("no initial condition here")

    def raises_at_point3(X, Y):  # in the transient branch only: ic(s + x, y) at point 3
        if X == X3:
            raise NoIC(f"no initial condition at x = {X}")
        return good(X, Y)

    for fn, index in ((raises_everywhere, 0), (raises_at_point3, BAD_INDEX)):
        cb = lib.callback(fn)
        rc, err, _ = lib.call(name, *args, callbacks=[cb], raw=True)
        assert rc == 3 and err.index == index and err.message.decode() == CALLBACK_MESSAGE
        assert isinstance(err.callback_exception, NoIC)
        with pytest.raises(CError) as exc:
            lib.call(name, *args, callbacks=[cb])
        assert exc.value.code == 3 and exc.value.index == index
        assert isinstance(exc.value.__cause__, NoIC)
    # a wrong number of results is an error too
    rc, err, _ = lib.call(name, *args, callbacks=[lib.callback(lambda X, Y: (0.0,))], raw=True)
    assert rc == 3 and isinstance(err.callback_exception, IndexError)
    # the exceptions of one call are not reported by the next
    cb = lib.callback(lambda X, Y: good(X, Y) if X != X3 else 1 / 0)
    assert lib.call(name, *args, callbacks=[cb], raw=True)[0] == 3
    X3 = np.nan  # now never raises
    rc, err, _ = lib.call(name, *args, callbacks=[cb], raw=True)
    assert rc == 0 and err.callback_exception is None
    # KeyboardInterrupt (or SystemExit) is re-raised as it is

    def interrupted(X, Y):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        lib.call(name, *args, callbacks=[lib.callback(interrupted)], raw=True)


def test_c_sliding_indicator_does_not_overflow_where_the_result_is_finite(lib):
    ux = np.array([1e100, 3e100, -1e-160, 0.0])
    uy = np.array([-1e100, 4e100, 0.0, 2e100])
    k = np.array([1e100, 1e100, 1e-100, 1e100])
    (g,) = lib.call("sliding_indicator", ux, uy, 0.0, k, 0.5)
    np.testing.assert_allclose(g, [np.sqrt(2) * 1e200, 5e200, 1e-260, 2e200], rtol=4e-16, atol=0)
    assert "hypot(" in (source_dir() / "brushsym_numeric.c").read_text()


def test_ctypes_wrapper_refuses_non_numeric_arguments(lib):
    with pytest.raises(TypeError, match="argument a must be real numbers"):
        lib.call("classic_u_steady_rectangle", 0.0, 0.0, 0.1, 0.0, 0.0, "0.1", 0.05)


# ---------------------------------------------------------------------------
# the kernels without callbacks evaluate the points in blocks (c_printer)
# ---------------------------------------------------------------------------
BLOCK = 256  # BRUSHSYM_BLOCK_ of the generated source


def test_block_size_is_that_of_the_generated_source():
    assert f"#define BRUSHSYM_BLOCK_ {BLOCK}\n" in (source_dir() / "brushsym_numeric.c").read_text()


def _rectangle_points(n, seed=SEED + 21):
    rng = np.random.default_rng(seed)
    a, b = 0.1, 0.05
    return [rng.uniform(-a, a, n), rng.uniform(-b, b, n), rng.uniform(-0.3, 0.3, n),
            rng.uniform(-0.3, 0.3, n), rng.uniform(-8, 8, n), rng.uniform(0, 1, n),
            np.full(n, a), np.full(n, b)]


@pytest.mark.parametrize("n", [0, 1, BLOCK - 1, BLOCK, BLOCK + 1, 3 * BLOCK + 17])
def test_blocked_kernel_matches_numpy_on_every_point(lib, n):
    args = _rectangle_points(n)
    args[4][::7] = 0.0  # zero spin, and chi_gamma = 0, 1 on some points of every block
    args[5][1::5], args[5][2::5] = 0.0, 1.0
    out = np.array(lib.call("exact_u_steady_rectangle", *args))
    num = np.array(bn.exact_u_steady_rectangle(*args))
    assert out.shape == (3, n) and np.all(np.isfinite(out))
    if n:
        assert normwise_error(out, num) < C_VS_NUMPY
        # each point as if alone: the block a point falls in changes nothing
        for i in (0, n // 2, n - 1):
            one = np.array(lib.call("exact_u_steady_rectangle", *[a[i:i + 1] for a in args]))
            assert np.array_equal(one[:, 0], out[:, i])


# (test, index) of faults put in several blocks, and the error the documented order gives:
# the least failing test over all the points, at the first point where it fails
FAULTS = [
    ([("outside", 10), ("nan_x", 3 * BLOCK + 4)], 1, 3 * BLOCK + 4, "condition x finite"),
    ([("spin", 5), ("outside", 2 * BLOCK + 1)], 2, 2 * BLOCK + 1,
     "condition point inside the rectangular patch"),
    ([("outside", 2 * BLOCK + 1), ("spin", 5), ("outside", 3 * BLOCK)], 2, 2 * BLOCK + 1,
     "condition point inside the rectangular patch"),
    ([("spin", BLOCK + 3)], 2, BLOCK + 3, "condition b |chi_gamma phi| < 1"),
]


@pytest.mark.parametrize("faults,code,index,text", FAULTS)
def test_blocked_kernel_reports_the_first_failing_test_over_all_blocks(lib, faults, code, index,
                                                                       text):
    args = _rectangle_points(4 * BLOCK)
    for kind, i in faults:
        if kind == "outside":
            args[0][i] = 0.1000001
        elif kind == "nan_x":
            args[0][i] = math.nan
        else:  # b |chi_gamma phi| >= 1
            args[4][i], args[5][i] = 25.0, 1.0
    rc, err, _ = lib.call("exact_u_steady_rectangle", *args, raw=True)
    assert (rc, err.code, err.index) == (code, code, index)
    assert err.message.decode().startswith(text)


def test_nonfinite_output_is_reported_only_if_every_test_passes(lib):
    # an output overflowing in the first block, an argument violating a condition in the last
    n = 3 * BLOCK
    args = [np.full(n, v) for v in (0.01, 0.02, 0.0, 0.03, 0.1, 0.05)]
    args[1][2], args[3][2] = 1e300, 1e300
    rc, err, _ = lib.call("classic_forces_rectangle", *args, raw=True)
    assert rc == 4 and err.index == 2 and b"finite output Fy" in err.message
    args[4][n - 1] = -0.1
    rc, err, _ = lib.call("classic_forces_rectangle", *args, raw=True)
    assert (rc, err.index) == (2, n - 1) and err.message.startswith(b"condition a > 0")


# ---------------------------------------------------------------------------
# hostile builds and tables
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("flag", ["-ffast-math", "-ffinite-math-only", "-Ofast"])
def test_fast_math_builds_are_refused_at_compile_time(tmp_path, flag):
    """Those flags let the compiler drop the isfinite checks: the source refuses them."""
    proc = subprocess.run([GCC, "-std=c99", flag, "-c", str(source_dir() / "brushsym_numeric.c"),
                           "-o", str(tmp_path / "x.o")], capture_output=True, text=True)
    assert proc.returncode != 0 and "#error" in proc.stderr and "-ffast-math" in proc.stderr, proc.stderr
    # the same command without the flag compiles: the refusal is the flag's
    ok = subprocess.run([GCC, "-std=c99", "-c", str(source_dir() / "brushsym_numeric.c"),
                         "-o", str(tmp_path / "y.o")], capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    header = (source_dir() / "brushsym_numeric.h").read_text()
    assert "-ffast-math" in header and "__FINITE_MATH_ONLY__" in header


def _table_eval(lib, x0, dx, n, values, p0):
    from brushsym.codegen.cbuild import BrushsymTable1

    vals = (ctypes.c_double * max(1, len(values)))(*values)
    t = BrushsymTable1(x0, dx, n, ctypes.cast(vals, ctypes.POINTER(ctypes.c_double)))
    out = (ctypes.c_double * 1)(math.nan)
    fn = lib.lib.brushsym_table1_eval
    fn.argtypes = [ctypes.c_double, ctypes.POINTER(ctypes.c_double), ctypes.c_void_p]
    fn.restype = None
    fn(p0, out, ctypes.cast(ctypes.pointer(t), ctypes.c_void_p))
    return out[0]


@pytest.mark.parametrize("x0, dx, n", [(0.0, math.inf, 3), (0.0, math.nan, 3), (0.0, 0.0, 3), (0.0, -0.1, 3),
                                       (math.nan, 0.1, 3), (math.inf, 0.1, 3), (-math.inf, 0.1, 3),
                                       (0.0, 0.1, 1), (0.0, 0.1, 0)])
def test_malformed_tables_give_nan_not_a_value(lib, x0, dx, n):
    assert math.isnan(_table_eval(lib, x0, dx, n, [1.0, 2.0, 3.0], 0.05))


def test_tables_interpolate_and_refuse_points_outside(lib):
    assert _table_eval(lib, 0.0, 0.1, 3, [1.0, 2.0, 4.0], 0.15) == pytest.approx(3.0, rel=1e-15)
    assert _table_eval(lib, 0.0, 0.1, 3, [1.0, 2.0, 4.0], 0.2 * (1 + 1e-13)) == pytest.approx(4.0)
    for p0 in (-0.01, 0.21, math.nan, math.inf):
        assert math.isnan(_table_eval(lib, 0.0, 0.1, 3, [1.0, 2.0, 4.0], p0))
