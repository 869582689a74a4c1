"""The generated NumPy evaluators (``brushsym codegen``).

* the committed files under numeric/ are up to date, and ``--check`` notices
  a modified or missing file;
* (every kernel against its SymPy expression at 50 digits, both backends: test_codegen_kernels.py);
* bad inputs raise InputError naming the condition, its equation and the
  first offending point; no NaN is returned silently;
* Piecewise branches and callbacks are evaluated only where they apply;
  callbacks get copies of their arguments; non-numeric arguments are refused;
* square roots of sums of squares are printed as hypot (no overflow of the
  squares);
* the documentation's numeric-api directive warns about stale generated files;
* the generator is general: a synthetic spec (nested Piecewise, atan2,
  trigonometric functions, a callback in a branch condition) gives the
  same values as its SymPy expression.

Shared data (points, initial conditions, bad inputs) lives in support.py.
"""

from __future__ import annotations

import dataclasses
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from brushsym.symbolic import symbols as S
from brushsym.verification.claims import REGISTRY
from brushsym.codegen import generate
from brushsym.codegen.reference import reference_values
from brushsym.codegen.spec import Condition
from brushsym.errors import InputError
from brushsym.numeric import brushsym_numeric as bn
from support import sphinx_build
from support import (BAD, BAD_INDEX, REL_TOL, SEED, SYN_F, SYN_F_SYMPY, _base, _ids, _nan_at_point3, bad_case,
                     call_args, ic_numpy, import_generated, normwise_error, numpy_call, patch_of, sample,
                     synthetic_spec, synthetic_values, x_leading)




@pytest.fixture(scope="module")
def specs():
    return {s.name: s for s in REGISTRY.kernel_specs()}


# ---------------------------------------------------------------------------
# points, initial conditions
# ---------------------------------------------------------------------------

# ---------------------------------------------------------------------------
# the committed files
# ---------------------------------------------------------------------------
def test_committed_files_are_up_to_date(capsys):
    assert generate.main(check=True) == 0, capsys.readouterr().err


def test_check_detects_modified_and_missing_files(tmp_path, capsys, monkeypatch):
    kernels = generate.load_kernels()
    # the printed files of the run (render_all of these kernels, printed once per run and kept in
    # the run's disk cache; byte-stable: see test_generation_is_byte_stable_and_headed)
    files = generate.render_cached(kernels)
    monkeypatch.setattr(generate, "render_all", lambda ks=None: dict(files))
    assert generate.main(check=False, outdir=str(tmp_path), kernels=kernels) == 0
    assert generate.main(check=True, outdir=str(tmp_path), kernels=kernels) == 0
    py = tmp_path / generate.PY_MODULE
    py.write_text(py.read_text() + "# edited\n")
    capsys.readouterr()
    assert generate.main(check=True, outdir=str(tmp_path), kernels=kernels) == 1
    assert generate.PY_MODULE in capsys.readouterr().err
    assert generate.main(check=False, outdir=str(tmp_path), kernels=kernels) == 0
    (tmp_path / generate.C_HEADER).unlink()
    assert generate.main(check=True, outdir=str(tmp_path), kernels=kernels) == 1
    err = capsys.readouterr().err
    assert generate.C_HEADER in err and "missing" in err
    assert generate.compare(generate.render_all(kernels), tmp_path) == [
        f"{generate.C_HEADER} (missing)"]
    # the C reference code of the solvers is part of the same check
    assert generate.main(check=False, outdir=str(tmp_path), kernels=kernels) == 0
    transient = tmp_path / "brushsym_transient.c"
    transient.write_text(transient.read_text().replace("{", "{ ", 1))
    capsys.readouterr()
    assert generate.main(check=True, outdir=str(tmp_path), kernels=kernels) == 1
    assert "brushsym_transient.c" in capsys.readouterr().err


def test_check_lowers_nothing_unchanged_and_again_what_changed(tmp_path, monkeypatch):
    """``codegen --check`` is fast because lowered kernels are kept in the disk cache; a changed
    spec (a stale kernel) or changed lowering code is lowered again, never read back.  (The
    printed files are always compared byte for byte: see the test above.)"""
    from brushsym.verification import cache

    monkeypatch.setenv(cache.ENV, str(tmp_path))
    spec = next(s for s in REGISTRY.kernel_specs() if s.name == "classic_u_steady_rectangle")
    monkeypatch.setattr(generate, "_LOWERED", {})
    (k1,) = generate.load_kernels([spec])
    lowered = []
    real = generate.lower

    def counting(sp_, module=None):
        lowered.append(sp_.name)
        return real(sp_, module=module)

    monkeypatch.setattr(generate, "lower", counting)
    monkeypatch.setattr(generate, "_LOWERED", {})
    (k2,) = generate.load_kernels([spec])  # read back from the folder
    assert lowered == [] and k2.name == k1.name
    first = spec.outputs[0]
    stale = dataclasses.replace(spec, outputs=[dataclasses.replace(first, expr=2 * first.expr)]
                                + list(spec.outputs[1:]))
    monkeypatch.setattr(generate, "_LOWERED", {})
    (k3,) = generate.load_kernels([stale])
    assert lowered == [spec.name] and k3 != k2
    monkeypatch.setattr(generate, "lowering_deps", lambda: "0" * 64)  # the lowering code edited
    monkeypatch.setattr(generate, "_LOWERED", {})
    generate.load_kernels([spec])
    assert lowered == [spec.name, spec.name]


def test_check_with_cached_printing_still_fails_on_a_hand_edit_and_a_stale_kernel(
        tmp_path, monkeypatch, capsys):
    """``codegen --check`` reads the printed files back from the disk cache when nothing
    changed, and still compares them byte for byte with the files on disk."""
    from brushsym.verification import cache

    monkeypatch.setenv(cache.ENV, str(tmp_path / "cache"))
    out = tmp_path / "out"
    out.mkdir()
    spec = next(s for s in REGISTRY.kernel_specs() if s.name == "classic_u_steady_rectangle")
    kernels = generate.load_kernels([spec])
    printed = []
    real = generate.render_all
    monkeypatch.setattr(generate, "render_all", lambda ks=None: printed.append(1) or real(ks))
    files = generate.render_cached(kernels)
    generate.write(files, out)
    generate.write(generate.render_solvers(), out)  # the solvers' C code, checked with them
    assert printed == [1]
    assert generate.render_cached(kernels) == files and printed == [1]  # read back
    assert generate.main(check=True, outdir=str(out), kernels=kernels) == 0 and printed == [1]
    py = out / generate.PY_MODULE
    py.write_text(py.read_text().replace("def ", "def  ", 1))  # a hand edit
    capsys.readouterr()
    assert generate.main(check=True, outdir=str(out), kernels=kernels) == 1
    assert generate.PY_MODULE in capsys.readouterr().err and printed == [1]
    generate.write(files, out)
    first = spec.outputs[0]
    stale = dataclasses.replace(spec, outputs=[dataclasses.replace(first, expr=2 * first.expr)]
                                + list(spec.outputs[1:]))
    assert generate.main(check=True, outdir=str(out), kernels=generate.load_kernels([stale])) == 1
    assert printed == [1, 1]  # printed afresh


def test_the_spec_digest_tells_specs_apart_and_is_the_same_in_every_process():
    x, y = sp.Symbol("x"), sp.Symbol("y")
    xp = sp.Symbol("x", positive=True)
    d = generate.spec_digest
    assert d((x + 1, "f")) == d((x + 1, "f"))
    different = [(x + 1,), (xp + 1,), (sp.sin(x),), (sp.cos(x),), (x ** 2,), (2 ** x,), (x - y,),
                 (y - x,), (sp.Function("f")(x),), (sp.Function("g")(x),), (sp.Rational(1, 3),),
                 (sp.Float("0.3333333333333333"),), (x + 1, "f"), (x + 1, "g"), (x + 1, None)]
    assert len({d(k) for k in different}) == len(different)
    # a shared subexpression is digested once, and as if it were printed in full
    e = sp.sin(x) + 1
    assert d((e * e,)) == d(((sp.sin(x) + 1) ** 2,))
    code = ("import sympy as sp; from brushsym.codegen.generate import spec_digest as d; "
            "x = sp.Symbol('x'); print(d((sp.sin(x) + 1, 'f', (sp.Rational(1, 3),))))")
    import os
    import subprocess

    outs = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                           env=dict(os.environ, PYTHONHASHSEED=str(seed))).stdout.strip()
            for seed in (1, 2)}
    assert outs == {d((sp.sin(x) + 1, "f", (sp.Rational(1, 3),)))}


def test_generation_is_byte_stable_and_headed():
    """Rendering is byte-stable; so is lowering afresh in this process (two kernels here; the
    test above compares every kernel lowered in this process with the committed files, which
    another process wrote).  The files printed here are compared with those printed earlier in
    the run (render_cached: the run's disk cache, printed once per run by whichever process
    asked first, the committed-files check of this module if no other), so rendering is printed
    twice and compared without printing every kernel a third time."""
    kernels = generate.load_kernels()
    first = generate.render_all(kernels)
    assert generate.render_cached(kernels) == first
    some = [s for s in REGISTRY.kernel_specs()
            if s.name in ("classic_u_steady_rectangle", "exact_u_steady_rectangle")]
    again = generate.load_kernels(some, cache=False)
    cached = [k for k in kernels if k.name in {s.name for s in some}]
    assert len(again) == 2 and all(a is not b for a, b in zip(again, cached))
    assert generate.render_all(again) == generate.render_all(cached)
    # the in-process cache returns the kernels of equal specs, and only those
    assert all(a is b for a, b in zip(generate.load_kernels(), kernels))
    spec = next(s for s in REGISTRY.kernel_specs() if s.name == "classic_u_steady_rectangle")
    (same,) = generate.load_kernels([spec])
    assert same is next(k for k in kernels if k.name == spec.name)
    spec.outputs[0] = dataclasses.replace(spec.outputs[0], expr=spec.outputs[0].expr + 1)
    (changed,) = generate.load_kernels([spec])
    assert changed is not same
    assert set(first) == {"__init__.py", "brushsym_numeric.py", "brushsym_numeric.h",
                          "brushsym_numeric.c"}
    for name, text in first.items():
        head = "\n".join(text.splitlines()[:5 + len(kernels)])
        assert "DO NOT EDIT" in head and "brushsym codegen" in head
        assert f"SymPy {sp.__version__}" in head
        for k in kernels:
            assert k.name in head and k.claim_id in head and k.module in head


# ---------------------------------------------------------------------------
# values
# ---------------------------------------------------------------------------
def test_transient_is_continuous_across_the_travelling_edge(specs):
    """Just either side of xi = s the two branches give the same values."""
    rng = np.random.default_rng(SEED)
    for name in ("classic_u_rectangle", "classic_u_ellipse"):
        patch = patch_of(name)
        a, b = 0.08, 0.05
        y = b * rng.uniform(-0.9, 0.9, 50)
        xl = x_leading(patch, y, a, b)
        s = rng.uniform(0.1, 0.9, 50) * (xl + x_leading(patch, y, a, b))  # 0 < s < xi_T
        x = xl - s
        ic = ic_numpy(patch, a, b)
        common = (0.1, -0.05, 3.0, a, b)
        before = np.array(getattr(bn, name)(x, y, s * (1 + 1e-12), *common, ic))
        after = np.array(getattr(bn, name)(x, y, s * (1 - 1e-12), *common, ic))
        assert np.max(np.abs(before - after)) < 1e-13


def test_callback_is_called_once_per_application_and_only_where_needed(specs):
    rng = np.random.default_rng(SEED + 1)
    spec = specs["classic_u_rectangle"]
    v = sample("classic_u_rectangle", rng, 40)
    calls = []
    ic0 = ic_numpy("rectangle", v["a"], v["b"])

    def ic(X, Y):
        calls.append((X.copy(), Y.copy()))
        return ic0(X, Y)

    numpy_call(spec, v, ic)
    assert len(calls) == 2
    (X0, _), (X1, Y1) = calls
    assert np.all(X0 == v["a"])  # the leading-edge check: U0(a, y)
    transient = (v["a"] - v["x"]) >= v["s"]
    assert X1.shape == (transient.sum(),)  # the transient branch only
    np.testing.assert_array_equal(X1, (v["s"] + v["x"])[transient])
    np.testing.assert_array_equal(Y1, v["y"][transient])


def test_broadcasting_shapes_and_scalars():
    x = np.linspace(-0.09, 0.09, 7)[:, None]
    y = np.linspace(-0.04, 0.04, 5)[None, :]
    ux, uy = bn.classic_u_steady_rectangle(x, y, 0.1, -0.05, 2.0, 0.1, 0.05)
    assert ux.shape == uy.shape == (7, 5) and ux.dtype == np.float64
    r = bn.classic_u_steady_rectangle(0.01, 0.02, 0.1, -0.05, 2.0, 0.1, 0.05)
    assert isinstance(r.ux, float) and np.isfinite(r.uy)
    assert r._fields == ("ux", "uy")
    F = bn.classic_forces_rectangle(0.1, 0.0, 0.0, 1e7, 0.1, 0.05)
    assert F.Fx == pytest.approx(4 * 0.1 ** 2 * 0.05 * 1e7 * 0.1, rel=1e-15)
    ic = ic_numpy("rectangle", 0.1, 0.05)
    ux, uy = bn.classic_u_rectangle(x, y, np.linspace(0, 0.3, 3)[:, None, None],
                                    0.1, -0.05, 2.0, 0.1, 0.05, ic)
    assert ux.shape == (3, 7, 5)


def test_outputs_are_fresh_arrays():
    x = np.array([0.01, 0.02])
    r = bn.classic_u_steady_rectangle(x, 0.0, 0.1, 0.0, 0.0, 0.1, 0.05)
    r.ux[:] = 1.0
    assert x[0] == 0.01


# ---------------------------------------------------------------------------
# bad inputs
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("case", BAD, ids=[_ids(c) for c in BAD])
def test_bad_input_raises_input_error(specs, case):
    spec, args, ic, text, eq = bad_case(specs, case)
    fn = getattr(bn, spec.name)
    cbs = [ic] if spec.callbacks else []
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(InputError) as exc:
            fn(*args, *cbs)
    msg = str(exc.value)
    assert msg.startswith(f"condition {text}"), msg
    assert (f"Eq. ({eq})" in msg) if eq else ("Eq." not in msg), msg
    assert exc.value.equation == eq
    assert f"the first at index {BAD_INDEX}:" in msg, msg
    # the message lists the offending values
    assert " = " in msg.split("index")[-1]


def test_first_violated_condition_in_order_is_reported():
    # a <= 0 and a point outside: the condition on a comes first
    with pytest.raises(InputError, match=r"a > 0"):
        bn.classic_u_steady_rectangle([0.5, 0.0], 0.0, 0.1, 0.0, 0.0, [0.1, -0.1], 0.05)
    # NaN and a <= 0: finiteness comes first
    with pytest.raises(InputError, match=r"condition b finite"):
        bn.classic_u_steady_rectangle(0.0, 0.0, 0.1, 0.0, 0.0, -0.1, np.nan)


def test_no_silent_nan_on_overflow():
    with np.errstate(over="ignore"):
        with pytest.raises(InputError, match=r"finite output Fy"):
            bn.classic_forces_rectangle(0.0, 1e300, 0.0, 1e300, 1.0, 1.0)


def test_callback_misuse_is_reported():
    v, ic = _base("classic_u_rectangle")
    spec_args = [v[n] for n in ("x", "y", "s", "sigma_x", "sigma_y", "phi", "a", "b")]
    with pytest.raises(InputError, match="callable") as exc:
        bn.classic_u_rectangle(*spec_args, None)
    assert isinstance(exc.value, TypeError)  # InputTypeError: both
    with pytest.raises(InputError, match="returning 2 values .*it returned 1") as exc:
        bn.classic_u_rectangle(*spec_args, lambda X, Y: (0 * X,))
    assert isinstance(exc.value, TypeError)
    with pytest.raises(InputError, match=r"callback ic\(a, y\) evaluable.*ZeroDivisionError"):
        bn.classic_u_rectangle(*spec_args, lambda X, Y: 1 / 0)
    with pytest.raises(InputError, match="returning a sequence of 2 arrays"):
        bn.classic_u_rectangle(*spec_args, lambda X, Y: 3.0)
    with pytest.raises(InputError, match="of the shape of its arguments"):
        bn.classic_u_rectangle(*spec_args, lambda X, Y: (np.zeros((2,) + X.shape), np.zeros((2,) + X.shape)))
    # a shape that does not broadcast with the arguments at all (vs. one that broadcasts to a larger one)
    with pytest.raises(InputError, match="of the shape of its arguments"):
        bn.classic_u_rectangle(*spec_args, lambda X, Y: (np.zeros(X.size + 1), np.zeros(X.size + 1)))
    with pytest.raises(TypeError):
        bn.classic_u_rectangle(*spec_args)  # the callback is required
    assert np.isfinite(bn.classic_u_rectangle(*spec_args, ic).ux).all()


@pytest.mark.parametrize("name", ["classic_u_rectangle", "classic_u_ellipse"])
def test_callback_modifying_its_arguments_changes_nothing(specs, name):
    """The callback gets copies: writing into them corrupts neither the caller's
    arrays nor the kernel's values."""
    spec = specs[name]
    v, ic = _base(name)
    args = call_args(spec, v)
    before = [a.copy() for a in args]
    expected = np.array(getattr(bn, name)(*args, ic))
    seen = []

    def in_place(X, Y):
        res = ic(X, Y)
        seen.append(X.flags.writeable and Y.flags.writeable)
        X += 1.0
        Y[...] = np.nan
        return res

    got = np.array(getattr(bn, name)(*args, in_place))
    assert seen and all(seen)
    for a, b in zip(args, before):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(got, expected)
    assert "fresh copies: the callback may modify them" in getattr(bn, name).__doc__


def test_callback_error_labels_the_arguments_in_the_kernels_names():
    """The values shown are those of the application ic(s + x, y): labelled
    ``s + x`` and ``y``, not with the callback's own parameter names."""
    name = "classic_u_rectangle"
    v, _ = _base(name)
    args = [v[n] for n in ("x", "y", "s", "sigma_x", "sigma_y", "phi", "a", "b")]
    with pytest.raises(InputError) as exc:
        bn.classic_u_rectangle(*args, _nan_at_point3(name))
    msg = str(exc.value)
    X3, Y3_ = float(v["s"][BAD_INDEX] + v["x"][BAD_INDEX]), float(v["y"][BAD_INDEX])
    assert msg.endswith(f"the first at index {BAD_INDEX}: U_x0(s + x, y) = nan, "
                        f"s + x = {X3!r}, y = {Y3_!r}"), msg


@pytest.mark.parametrize("bad", ["0.01", b"0.01", True, np.bool_(False), np.array([True, False]),
                                 None, object(), ["0.1", "0.2"], 1 + 2j,
                                 np.array([0.1, None], dtype=object)],
                         ids=["str", "bytes", "bool", "numpy-bool", "bool-array", "None",
                              "object", "str-list", "complex", "object-array"])
def test_non_numeric_arguments_are_refused(bad):
    with pytest.raises(InputError, match=r"^condition argument a real numbers \(int or float\) violated"):
        bn.classic_u_steady_rectangle(0.0, 0.0, 0.1, 0.0, 0.0, bad, 0.05)


def test_real_numbers_of_any_type_are_accepted():
    from fractions import Fraction

    ref = bn.classic_u_steady_rectangle(0.01, 0.02, 0.1, -0.05, 2.0, 0.125, 1.0)
    for a in (np.float32(0.125), Fraction(1, 8), sp.Rational(1, 8), sp.Float(0.125),
              np.array([Fraction(1, 8)], dtype=object)):
        for b in (1, np.int64(1), np.uint8(1)):
            r = bn.classic_u_steady_rectangle(0.01, 0.02, 0.1, -0.05, 2.0, a, b)
            assert np.all(np.asarray(r) == np.asarray(ref).reshape(np.asarray(r).shape)), (a, b)


def test_callback_values_must_be_real_numbers():
    v, ic = _base("classic_u_rectangle")
    args = [v[n] for n in ("x", "y", "s", "sigma_x", "sigma_y", "phi", "a", "b")]
    with pytest.raises(TypeError, match=r"U_x0\(a, y\) returned by the callback ic\(a, y\) "
                                        r"real numbers"):
        bn.classic_u_rectangle(*args, lambda X, Y: (X > 1, 0 * Y))


def test_square_roots_of_sums_of_squares_are_printed_as_hypot():
    from brushsym.codegen.c_printer import BrushsymCPrinter
    from brushsym.codegen.numpy_printer import pyexpr
    from brushsym.codegen.printing import Hypot, rewrite_hypot

    x, y, z, k = sp.symbols("x y z k")
    cx = BrushsymCPrinter().doprint

    def back(e):
        return e.replace(Hypot, lambda p, q: sp.sqrt(p ** 2 + q ** 2))

    for e in (sp.sqrt(k ** 2 * x ** 2 + k ** 2 * y ** 2), sp.sqrt(x ** 2 + 4 * y ** 2),
              1 / sp.sqrt((x + y) ** 2 + z ** 2 / 9), (x ** 2 + y ** 2 + z ** 2) ** sp.Rational(3, 2),
              sp.sin(sp.sqrt(x ** 4 + y ** -2)) + 1):
        r = rewrite_hypot(e)
        assert r.has(Hypot) and not any(p.exp.q == 2 for p in r.atoms(sp.Pow)), (e, r)
        assert back(r) == e, (e, r)
    # not sums of squares: unchanged
    for e in (sp.sqrt(1 - y ** 2), sp.sqrt(x ** 2 - y ** 2), sp.sqrt(x ** 3 + y ** 2),
              sp.sqrt(x ** 2 + y), sp.sqrt(x ** 2), sp.sqrt(x ** 2 + y ** 2) ** 2):
        assert rewrite_hypot(e) == e, e
    h = rewrite_hypot(sp.sqrt(k ** 2 * x ** 2 + k ** 2 * y ** 2))
    assert pyexpr(h) == "numpy.hypot(k*x, k*y)" and cx(h) == "hypot(k*x, k*y)"
    assert pyexpr(1 / h) == "1/numpy.hypot(k*x, k*y)" and cx(1 / h) == "1.0/hypot(k*x, k*y)"
    assert cx(rewrite_hypot((x ** 2 + y ** 2) ** sp.Rational(-3, 2))) == \
        "1.0/(hypot(x, y)*hypot(x, y)*hypot(x, y))"
    assert sp.sstr(h) == "sqrt(k**2*x**2 + k**2*y**2)"  # texts of conditions read as written


def test_sliding_indicator_does_not_overflow_where_the_result_is_finite():
    """gamma_S = k ||u|| - mu q_z with |k u| ~ 1e200 (k^2 u^2 would overflow) or
    ~ 1e-260 (would underflow to 0)."""
    ux = np.array([1e100, 3e100, -1e-160, 0.0])
    uy = np.array([-1e100, 4e100, 0.0, 2e100])
    k = np.array([1e100, 1e100, 1e-100, 1e100])
    expected = np.array([np.sqrt(2) * 1e200, 5e200, 1e-260, 2e200])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        g = bn.sliding_indicator(ux, uy, 0.0, k, 0.5).gamma_S
    np.testing.assert_allclose(g, expected, rtol=4e-16, atol=0)
    assert "numpy.hypot(" in open(bn.__file__).read()


def test_generated_module_works_copied_alone(tmp_path):
    """Without brushsym importable the module defines an identical InputError."""
    import shutil
    import subprocess

    shutil.copy(bn.__file__, tmp_path / "standalone.py")
    code = ("import sys; sys.modules['brushsym'] = None\n"
            "import standalone as m\n"
            "assert m.InputError.__module__ == 'standalone'\n"
            "print(m.classic_u_steady_rectangle(0.0, 0.0, 0.1, 0.0, 0.0, 0.1, 0.05).ux)\n"
            "try:\n"
            "    m.classic_u_steady_rectangle(0.0, 0.0, 0.1, 0.0, 0.0, -0.1, 0.05)\n"
            "except ValueError as e:\n"
            "    print(e)\n")
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True,
                          text=True)
    assert proc.returncode == 0, proc.stderr
    value, msg = proc.stdout.splitlines()
    assert float(value) == pytest.approx(0.01)
    assert msg.startswith("condition a > 0 (semilength of the patch) violated, Eq. (55): ")


# ---------------------------------------------------------------------------
# generality: a synthetic spec
# ---------------------------------------------------------------------------


def test_synthetic_spec(tmp_path):
    spec = synthetic_spec()
    from brushsym.codegen.ir import lower

    mod = import_generated(tmp_path, [lower(spec, module="tests.test_codegen")], "syn_numeric")
    rng = np.random.default_rng(SEED + 7)
    v = synthetic_values(rng)
    calls = []

    def cb(X, Y):
        calls.append(X.size)
        return SYN_F[0](X, Y), SYN_F[1](X, Y)

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        num = np.array(mod.synthetic(v["x"], v["y"], v["a"], cb))
    ref = reference_values(spec, v, {"cb": SYN_F_SYMPY})
    assert normwise_error(num, ref) < REL_TOL
    # the three branches are all exercised
    first = v["x"] < -v["a"] / 3
    second = ~first & (SYN_F[0](v["x"] + v["a"], v["y"]) < 1)
    assert first.any() and second.any() and (~first & ~second).any()
    # cb(x + a, y) on the points past the first branch, cb(x, y) on the second and third
    assert sorted(calls) == sorted([(~first).sum(), second.sum(), (~first & ~second).sum()])
    with pytest.raises(InputError, match=r"condition \|x\| <= a \(inside\) violated, Eq. \(2\)"):
        mod.synthetic(1.0, 0.0, 0.7, cb)
    with pytest.raises(InputError, match=r"condition y > -1 violated: "):
        mod.synthetic(0.0, -2.0, 0.7, cb)


# ---------------------------------------------------------------------------
# the documentation of the generated code (brushsym.sphinx.ext)
# ---------------------------------------------------------------------------
def test_stale_generated_files_are_named(tmp_path):
    from brushsym.sphinx.ext import stale_generated_files

    files = generate.render_cached(generate.load_kernels())  # printed once per run
    generate.write(files, tmp_path)
    assert stale_generated_files(tmp_path) == []
    (tmp_path / generate.C_SOURCE).write_text(files[generate.C_SOURCE] + "/* edited */\n")
    (tmp_path / generate.C_HEADER).unlink()
    assert sorted(stale_generated_files(tmp_path)) == [f"{generate.C_SOURCE} (differs)",
                                                       f"{generate.C_HEADER} (missing)"]


SPHINX_CONF = """
extensions = ["sphinx.ext.autodoc", "sphinx.ext.napoleon", "brushsym.sphinx.ext"]
napoleon_google_docstring = False
brushsym_require_all_claims = False
brushsym_require_all_figures = False  # a scratch project shows none of the figures
suppress_warnings = ["ref.ref"]  # the claims' sections, linked to, are not on the page
exclude_patterns = ["_build"]
"""

#: appended to SPHINX_CONF: brushsym codegen would now write another header
STALE_HEADER = """
import brushsym.codegen.generate as _generate

_render_all = _generate.render_all


def _newer_render_all(kernels=None):
    files = _render_all(kernels)
    files["brushsym_numeric.h"] += "/* a newer header */\\n"
    return files


_generate.render_all = _newer_render_all
_render_cached = _generate.render_cached


def _newer_render_cached(kernels):  # what the numeric page reads (the cached printed files)
    files = dict(_render_cached(kernels))
    files["brushsym_numeric.h"] += "/* a newer header */\\n"
    return files


_generate.render_cached = _newer_render_cached
"""


def _scratch_docs(tmp_path, body, conf=SPHINX_CONF):
    src = tmp_path / "src"
    src.mkdir(exist_ok=True)
    (src / "conf.py").write_text(conf)
    (src / "index.rst").write_text("Scratch\n=======\n\n" + body)
    proc, _ = sphinx_build(src, tmp_path / "out")
    html = tmp_path / "out" / "index.html"
    return proc, html.read_text(encoding="utf-8") if html.is_file() else ""


def test_docs_show_kernel_claims_and_no_build_timestamp(tmp_path, specs):
    import re

    proc, doc = _scratch_docs(tmp_path, ".. brushsym-kernels::\n\n.. brushsym-numeric-api::\n\n"
                                        ".. brushsym-verification-summary::\n")
    assert proc.returncode == 0, proc.stderr
    assert "The committed generated files are up to date" in doc
    statuses = re.findall(r'<span class="bs-status bs-status-kernel-claim ([\w-]+)">([^<]*)</span>',
                          doc)
    drivers = [q for q in specs.values() if q.driver is not None]  # kernels of the one registry
    assert drivers, "no quadrature driver is registered"
    assert len(statuses) == len(specs) and all(cls == "bs-pass" for cls, _ in statuses), statuses
    for q in drivers:  # each driver: its own section, its claim, a link to its density kernel
        i = doc.index(f'id="kernel-{q.name.replace("_", "-")}"')
        sec = doc[i:doc.find("<section", i + 1)]
        assert f'href="#kernel-{q.driver.density.replace("_", "-")}"' in sec and q.claim_id in sec, sec[:2000]
    # no build timestamp: the only times on the page are those of results read back from the disk
    # cache, each in its "cached, computed <UTC time>" mark (brushsym.verification.verify.cached_mark)
    stamp = r"\d{4}-\d\d-\d\d \d\d:\d\d(:\d\d)?"
    unmarked = re.sub(r"cached, computed " + stamp + " UTC", "", doc)
    assert not re.search(stamp, unmarked), "a timestamp is in the page"


def test_docs_build_fails_on_stale_generated_files(tmp_path):
    proc, doc = _scratch_docs(tmp_path, ".. brushsym-numeric-api::\n", SPHINX_CONF + STALE_HEADER)
    assert proc.returncode != 0
    assert "stale" in proc.stderr and f"{generate.C_HEADER} (differs)" in proc.stderr, proc.stderr
    assert generate.C_SOURCE not in proc.stderr.split("stale", 1)[1].split("\n")[0]


# ---------------------------------------------------------------------------
# texts of the conditions and outputs
# ---------------------------------------------------------------------------
def test_single_output_callback_may_return_the_array_itself():
    A, K, MU, QS = 0.075, 4.52e7, 1.0, 3e5
    PCR = 2 * MU * QS / (K * A * A)
    xi = np.linspace(0, 2 * A, 2000)
    plain = bn.sliding_u_spin(xi, 0.1, 0.5 * PCR, A, K, MU, QS, lambda z: 0.0 * z)
    one = bn.sliding_u_spin(xi, 0.1, 0.5 * PCR, A, K, MU, QS, lambda z: (0.0 * z,))
    np.testing.assert_array_equal(plain.uy, one.uy)
    assert np.all(np.isfinite(plain.uy)) and plain.uy.shape == xi.shape
    with pytest.raises(InputError, match="returning 1 values .*it returned 2"):
        bn.sliding_u_spin(xi, 0.1, 0.5 * PCR, A, K, MU, QS, lambda z: (0.0 * z, 0.0 * z))


def _float_texts(f):
    v = float(f)
    return {f"{v:g}", repr(v), f"{v:.0e}".replace("e-0", "e-").replace("e+0", "e+")}


def test_every_tolerance_of_a_condition_is_stated_in_its_text():
    """A condition accepting a margin (a Float in its expression) says so in its message."""
    missing = []
    for spec in REGISTRY.kernel_specs():
        for c in spec.conditions:
            for f in c.expr.atoms(sp.Float):
                if not any(t in c.text for t in _float_texts(f)):
                    missing.append((spec.name, c.text, float(f)))
    assert not missing, missing


def test_the_tolerance_check_sees_an_unstated_margin():
    c = Condition(sp.Le(S.x, S.a * (1 + sp.Float("1e-12"))), "x <= a", None)
    assert not any(t in c.text for t in _float_texts(next(iter(c.expr.atoms(sp.Float)))))


def test_sliding_spin_tolerance_is_in_the_message():
    A, K, MU, QS = 0.075, 4.52e7, 1.0, 3e5
    PCR = 2 * MU * QS / (K * A * A)
    bn.sliding_u_spin(A, 0.1, PCR * (1 + 5e-13), A, K, MU, QS, lambda z: 0.0 * z)  # within the margin
    with pytest.raises(InputError, match=r"accepted up to \|phi\| = phi_cr \(1 \+ 1e-12\)"):
        bn.sliding_u_spin(A, 0.1, PCR * (1 + 1e-11), A, K, MU, QS, lambda z: 0.0 * z)


def test_ellipse_leading_edge_condition_is_labelled_with_its_section():
    """The paper states a^2 <= b (b + 1/|phi_gamma|) in the text of Sect. 3.3, not as (69)."""
    seen = 0
    for spec in REGISTRY.kernel_specs():
        for c in spec.conditions:
            if c.text.startswith("a^2 <= b (b + 1/|phi_gamma|)"):
                assert c.equation is None and "Sect. 3.3" in c.text, (spec.name, c)
                seen += 1
    assert seen >= 2
    with pytest.raises(InputError) as exc:
        bn.exact_forces_ellipse(0.0, 0.1, 3.0, 1.0, 4.52e7, 0.5, 0.05)
    assert "Sect. 3.3" in str(exc.value) and "Eq. (69)" not in str(exc.value)


@pytest.mark.parametrize("name", ["exact_forces_rectangle", "exact_forces_ellipse"])
def test_quadrature_outputs_are_described_as_integrated_forces(name):
    doc = getattr(bn, name).__doc__
    returns = doc[doc.index("Returns"):doc.index("Raises")]
    assert "integrand of" not in returns and "longitudinal force Fx" in returns, returns
    h = (Path(bn.__file__).parent / "brushsym_numeric.h").read_text()
    block = h[h.index(f"int brushsym_{name}(") - 3000:h.index(f"int brushsym_{name}(")]
    assert "output: integrand" not in block.split("/**")[-1]
