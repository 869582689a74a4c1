"""The C99 steady state with limited friction (brushsym_friction.c) against brushsym.solvers.friction.

One strict build of the library per session (and one of a deliberately wrong variant, which the
comparison must catch); the forces agree with the NumPy solver on the same grid to 1e-12 (relative to
the force magnitude; a tolerance, never bit equality), bad input gives a status code and a message,
not NaN, and the generated files in numeric/ are up to date.
"""

import itertools
import math
import shutil
import subprocess

import numpy as np
import pytest
import sympy as sp

from brushsym.codegen import friction_c as fc
from brushsym.errors import InputError
from brushsym.solvers import friction as fr

#: the tyre of Figs. 1-2 (Sect. 3.3)
PAPER = dict(a=0.075, b=0.05, Fz=3000.0, mu=1.0)
K_ISO = 4.52e7
K_ANISO = (4.52e7, 6.0e6, 2.9e7)
TOL = 1e-12

#: operating points (sigma_x, sigma_y, phi, chi_gamma): adhesion-dominated, combined slip with the
#: spin of Figs. 1-2, large slips (mostly sliding), negative spin, pure spin, zero slip
POINTS = [(0.01, 0.01, 3.33, 0.9), (-0.2, 0.03, 3.33, 0.9), (0.1, 0.06, 3.33, 0.9), (0.25, 0.12, 3.33, 0.9),
          (-0.05, -0.03, -6.0, 0.5), (0.0, 0.0, 9.0, 0.7), (0.0, 0.0, 0.0, 1.0), (0.3, -0.12, 1.0, 0.2)]

COMBOS = [(t, p, q) for t, p, q in itertools.product(("classic", "exact"), ("rectangle", "ellipse"),
                                                     ("parabolic", "biparabolic", "paraboloid"))
          if not (p == "rectangle" and q == "paraboloid")]


@pytest.fixture(scope="session")
def lib(tmp_path_factory):
    return fc.shared_library(lambda: tmp_path_factory.mktemp("friction_c"))


def _wrong_files():
    """A deliberately wrong variant: the shear stress q_y with 0.1 % too much k_yy, and the peak of the
    parabolic pressure on the rectangle 3/7 instead of 3/8."""
    files = fc.render()
    src = files[fc.SOURCE]
    a = "*qy = kxy*ux + kyy*uy;"
    b = "return (3.0/8.0)*Fz*"
    assert a in src and b in src
    files[fc.SOURCE] = src.replace(a, "*qy = kxy*ux + 1.001*kyy*uy;").replace(b, "return (3.0/7.0)*Fz*")
    return files


@pytest.fixture(scope="session")
def wrong_lib(tmp_path_factory):
    d = tmp_path_factory.mktemp("friction_c_wrong")
    return fc.FrictionLibrary(fc.compile_library(d, files=_wrong_files()))


def _K(k):
    return k if not isinstance(k, tuple) else np.array([[k[0], k[1]], [k[1], k[2]]])


def worst_difference(lib, theory, patch, pressure, k, points, n, m, tyre=PAPER):
    """Largest difference of the C forces to steady_state's on the same grid: |dF|/|F|,
    |dMz|/max(|Mz|, a |F|), |d sliding fraction|."""
    work = lib.workspace(theory, patch, pressure, k=k, n=n, m=m, **tyre)
    worst = 0.0
    for sx, sy, ph, cg in points:
        r = fr.steady_state(theory, patch, sx, sy, ph, cg, k=_K(k), pressure=pressure, n=n, m=m,
                            estimate=False, **tyre)
        Fx, Fy, Mz, frac = lib.forces(work, sx, sy, ph, cg)
        F = math.hypot(float(r.Fx), float(r.Fy))
        scale = max(F, 1e-300)
        dF = math.hypot(Fx - float(r.Fx), Fy - float(r.Fy)) / scale
        dM = abs(Mz - float(r.Mz)) / max(abs(float(r.Mz)), tyre["a"] * scale)
        worst = max(worst, dF, dM, abs(frac - float(r.sliding_fraction)))
    return worst


@pytest.mark.parametrize("theory,patch,pressure", COMBOS)
@pytest.mark.parametrize("k", [K_ISO, K_ANISO], ids=["iso", "aniso"])
def test_agrees_with_numpy_solver(lib, theory, patch, pressure, k):
    pts = [p for p in POINTS if not (p[0] == p[1] == p[2] == 0.0)]  # |F| = 0: no relative scale
    assert worst_difference(lib, theory, patch, pressure, k, pts, n=40, m=14) <= TOL


@pytest.mark.parametrize("theory,patch", [("classic", "rectangle"), ("exact", "rectangle"), ("exact", "ellipse")])
def test_agrees_at_default_grid_and_mu_inf(lib, theory, patch):
    """The default characteristics (m = None), and full adhesion (mu = inf)."""
    pr = "parabolic"
    pts = POINTS[:4]
    assert worst_difference(lib, theory, patch, pr, K_ISO, pts, n=64, m=None) <= TOL
    tyre = dict(PAPER, mu=math.inf)
    assert worst_difference(lib, theory, patch, pr, K_ANISO, pts[:2], n=32, m=10, tyre=tyre) <= TOL


def test_zero_slip_gives_zero_force(lib):
    work = lib.workspace("exact", "ellipse", "paraboloid", k=K_ISO, n=32, m=12, **PAPER)
    assert lib.forces(work, 0.0, 0.0, 0.0, 1.0) == (0.0, 0.0, 0.0, 0.0)


def test_grid_rebuilt_for_each_phi_gamma(lib):
    """The exact grid depends on phi_gamma: alternating spins in one workspace give the results of
    fresh workspaces."""
    work = lib.workspace("exact", "rectangle", "parabolic", k=K_ISO, n=24, m=12, **PAPER)
    a1 = lib.forces(work, 0.05, 0.02, 3.33, 0.9)
    a2 = lib.forces(work, 0.05, 0.02, -5.0, 0.9)
    b1 = lib.forces(lib.workspace("exact", "rectangle", "parabolic", k=K_ISO, n=24, m=12, **PAPER),
                    0.05, 0.02, 3.33, 0.9)
    assert lib.forces(work, 0.05, 0.02, 3.33, 0.9) == a1 == b1
    assert a1 != a2


def test_wrong_variant_is_caught(wrong_lib):
    # the wrong shear stress: in full adhesion (no bound to check) the comparison with the NumPy solver fails
    assert worst_difference(wrong_lib, "classic", "ellipse", "parabolic", K_ISO, POINTS[:3], n=32, m=12,
                            tyre=dict(PAPER, mu=math.inf)) > 1e-5
    # with limited friction the friction-bound self-check refuses it at the first sliding node
    with pytest.raises(fc.CError) as e:
        worst_difference(wrong_lib, "classic", "ellipse", "parabolic", K_ISO, POINTS[:3], n=32, m=12)
    assert e.value.code == 2 and "self-check 'friction bound'" in e.value.message
    # the wrong pressure peak: the load self-check refuses the grid
    with pytest.raises(fc.CError) as e:
        wrong_lib.workspace("classic", "rectangle", "parabolic", k=K_ISO, n=32, m=12, **PAPER)
    assert e.value.code == 2 and "self-check 'load'" in e.value.message


def _status(lib, **kw):
    args = dict(theory="classic", patch="rectangle", pressure="parabolic", k=K_ISO, n=16, m=8, **PAPER)
    args.update(kw)
    th, pa, pr = args.pop("theory"), args.pop("patch"), args.pop("pressure")
    with pytest.raises(fc.CError) as e:
        lib.workspace(th, pa, pr, **args)
    return e.value


@pytest.mark.parametrize("kw,code,words", [
    (dict(mu=0.0), 2, "mu > 0"),
    (dict(mu=-1.0), 2, "mu > 0"),
    (dict(mu=math.nan), 1, "NaN"),
    (dict(a=-0.1), 2, "semilength"),
    (dict(b=0.0), 2, "semiwidth"),
    (dict(a=math.inf), 1, "NaN or infinite"),
    (dict(Fz=0.0), 2, "Fz"),
    (dict(k=(1e7, 2e7, 1e7)), 2, "positive definite"),
    (dict(k=-1.0), 2, "positive definite"),
    (dict(n=15), 2, "even"),
    (dict(n=0), 2, "even"),
    (dict(m=1), 2, "characteristics m"),
    (dict(m=5000), 2, "characteristics m"),
    (dict(pressure="paraboloid"), 2, "Assumption 4.2"),
    (dict(pressure="flat"), 2, "pressure is"),
    (dict(theory="lagrangian"), 2, "theory is"),
    (dict(patch="square"), 2, "patch is"),
])
def test_bad_parameters(lib, kw, code, words):
    e = _status(lib, **kw)
    assert e.code == code and words in e.message


def test_bad_operating_points(lib):
    work = lib.workspace("exact", "ellipse", "paraboloid", k=K_ISO, n=16, m=8, **PAPER)
    for args, code, words in [((math.nan, 0.0, 1.0, 0.9), 1, "finite"), ((0.0, math.inf, 1.0, 0.9), 1, "finite"),
                              ((0.0, 0.0, 30.0, 0.9), 2, "54a/54b"), ((0.0, 0.0, 1.0, math.nan), 1, "finite")]:
        rc, out, msg = lib.raw_forces(work, *args)
        assert rc == code and words in msg
        assert all(math.isnan(v) for v in out)  # out[] is NaN with an error code, never a silent NaN result
    # the ellipse condition of Sect. 3.3: a^2 <= b (b + 1/|phi_gamma|)
    w2 = lib.workspace("exact", "ellipse", "paraboloid", k=K_ISO, n=16, m=8, a=0.2, b=0.05, Fz=3000.0, mu=1.0)
    rc, out, msg = lib.raw_forces(w2, 0.0, 0.0, 15.0, 1.0)
    assert rc == 2 and "leading edge" in msg
    # and the NumPy solver refuses the same operating points
    for args in [(0.0, 0.0, 30.0, 0.9)]:
        with pytest.raises(InputError):
            fr.steady_state("exact", "ellipse", *args, k=K_ISO, pressure="paraboloid", n=16, m=8, **PAPER)


def test_overflow_is_an_error_not_nan(lib):
    work = lib.workspace("classic", "rectangle", "parabolic", k=K_ISO, n=16, m=8, **dict(PAPER, mu=math.inf))
    rc, out, msg = lib.raw_forces(work, 1e306, 1e306, 0.0, 1.0)
    assert rc == 4 and "finite" in msg and all(math.isnan(v) for v in out)
    with pytest.raises(InputError):
        fr.steady_state("classic", "rectangle", 1e306, 1e306, 0.0, k=K_ISO, n=16, m=8, estimate=False,
                        **dict(PAPER, mu=math.inf))


def test_small_buffer_refused(lib):
    import ctypes

    ws = fc._Work()
    err = fc._Error()
    buf = (ctypes.c_double * 10)()
    rc = lib.lib.brushsym_friction_init(ctypes.byref(ws), ctypes.cast(buf, fc._PD), 10, 0, 0, 0, 0.075, 0.05,
                                        3000.0, 1.0, K_ISO, 0.0, K_ISO, 16, 8, ctypes.byref(err))
    assert rc == 2 and b"nbuf" in err.message
    out = (ctypes.c_double * 4)()
    rc = lib.lib.brushsym_steady_forces(ctypes.byref(fc._Work()), 0.0, 0.0, 0.0, 1.0, out, ctypes.byref(err))
    assert rc == 2 and b"brushsym_friction_init" in err.message


def test_peaks_derived_equal_solver_pressures():
    """The peaks printed into the C code (Fz over the exact integral of the shape) are those of
    brushsym.solvers.friction.make_pressure."""
    a, b, Fz = 0.075, 0.05, 3000.0
    for (patch, pressure), peak in fc.peaks().items():
        val = float(peak.subs({fc._a: a, fc._b: b, fc._Fz: Fz}))
        assert val == pytest.approx(fr.make_pressure(pressure, patch, a, b, Fz).peak, rel=1e-14)
    assert set(fc.peaks()) == {(p, q) for _, p, q in COMBOS}


def test_adhesion_block_solves_the_step():
    """The printed adhesion update u solves (I - c chi_psi A_phi) u = T exactly, and a wrong one does not."""
    from brushsym.symbolic import model

    blk = {name: (args, outs) for name, args, outs, _ in fc.building_blocks()}
    args, outs = blk["bsf_adhesion"]
    Tx, Ty, c, chi, phi = [s for _, s in args]
    u = sp.Matrix([e for _, e in outs])
    M = sp.eye(2) - c * chi * model.spin_tensor(phi)
    assert sp.simplify(M * u - sp.Matrix([Tx, Ty])) == sp.zeros(2, 1)
    wrong = sp.Matrix([u[0], -u[1]])
    assert sp.simplify(M * wrong - sp.Matrix([Tx, Ty])) != sp.zeros(2, 1)


def test_adhesion_matrix_block_is_the_update():
    """The printed matrix B of the adhesion update is (I - c chi_psi A_phi)^-1 and B T is the printed
    update; a wrong one (an entry's sign flipped) is not."""
    from brushsym.symbolic import model

    blk = {name: (args, outs) for name, args, outs, _ in fc.building_blocks()}
    (Tx, Ty, c, chi, phi), u = [s for _, s in blk["bsf_adhesion"][0]], sp.Matrix([e for _, e in blk["bsf_adhesion"][1]])
    args, outs = blk["bsf_adhesion_matrix"]
    assert [s for _, s in args] == [c, chi, phi]
    B = sp.Matrix(2, 2, [e for _, e in outs])
    M = sp.eye(2) - c * chi * model.spin_tensor(phi)
    assert sp.simplify(M * B - sp.eye(2)) == sp.zeros(2, 2)
    assert sp.simplify(B * sp.Matrix([Tx, Ty]) - u) == sp.zeros(2, 1)
    wrong = sp.Matrix([[B[0, 0], -B[0, 1]], [B[1, 0], B[1, 1]]])
    assert sp.simplify(M * wrong - sp.eye(2)) != sp.zeros(2, 2)


def test_generated_files_up_to_date_and_staleness_detected(tmp_path):
    assert fc.stale() == []  # numeric/brushsym_friction.h, .c regenerate byte for byte
    files = fc.render()
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    assert fc.stale(tmp_path, files) == []
    (tmp_path / fc.SOURCE).write_text(files[fc.SOURCE].replace("BSF_BOUND_TOL 1e-9", "BSF_BOUND_TOL 1e-3"))
    (tmp_path / fc.HEADER).unlink()
    assert sorted(fc.stale(tmp_path, files)) == [f"{fc.SOURCE} (differs)", f"{fc.HEADER} (missing)"]
    assert "GENERATED FILE, DO NOT EDIT" in files[fc.SOURCE].splitlines()[1]


def test_write_is_atomic_and_idempotent(tmp_path):
    assert fc.write(tmp_path) == sorted(fc.render())
    assert sorted(fc.render()) == sorted([fc.HEADER, fc.SOURCE, fc.T_HEADER, fc.T_SOURCE])
    assert fc.write(tmp_path) == []
    assert fc.stale(tmp_path) == []


def test_headers_together_with_the_numeric_library(tmp_path):
    """brushsym_numeric.h, brushsym_friction.h and brushsym_transient.h in one translation unit, with
    the strict flags: the shared status codes and error struct are declared once."""
    from brushsym.codegen.cbuild import STRICT_FLAGS

    files = fc.render()
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    shutil.copy(fc.default_outdir() / "brushsym_numeric.h", tmp_path / "brushsym_numeric.h")
    for order in (("brushsym_numeric.h", fc.HEADER, fc.T_HEADER), (fc.T_HEADER, fc.HEADER)):
        (tmp_path / "all.c").write_text("".join(f'#include "{h}"\n' for h in order)
                                        + "int main(void) { brushsym_error e; size_t n;\n"
                                          "  return brushsym_friction_size(BRUSHSYM_CLASSIC, BRUSHSYM_RECTANGLE, 16, 8,"
                                          " &n, &e)\n  + brushsym_transient_size(BRUSHSYM_EXACT, BRUSHSYM_ELLIPSE, 16, 8,"
                                          " &n, &e); }\n")
        cc = shutil.which("gcc") or shutil.which("cc")
        proc = subprocess.run([cc, *STRICT_FLAGS, "-fsyntax-only", "-I", str(tmp_path), str(tmp_path / "all.c")],
                              capture_output=True, text=True)
        assert proc.returncode == 0, proc.stderr


def worst_extrapolated_difference(lib, theory, patch, pressure, k, points, n, m, tyre=PAPER):
    """Largest difference of brushsym_steady_forces_extrapolated to steady_state(..., extrapolate=True)
    on the same grid: |dF|/|F|, |dMz|/max(|Mz|, a |F|)."""
    work = lib.workspace(theory, patch, pressure, k=k, n=n, m=m, **tyre)
    worst = 0.0
    for sx, sy, ph, cg in points:
        r = fr.steady_state(theory, patch, sx, sy, ph, cg, k=_K(k), pressure=pressure, n=n, m=m,
                            estimate=False, extrapolate=True, **tyre)
        assert r.extrapolated
        Fx, Fy, Mz, _ = lib.forces(work, sx, sy, ph, cg, extrapolate=True)
        scale = max(math.hypot(float(r.Fx), float(r.Fy)), 1e-300)
        dF = math.hypot(Fx - float(r.Fx), Fy - float(r.Fy)) / scale
        dM = abs(Mz - float(r.Mz)) / max(abs(float(r.Mz)), tyre["a"] * scale)
        worst = max(worst, dF, dM)
    return worst


NONZERO = [p for p in POINTS if not (p[0] == p[1] == p[2] == 0.0)]


@pytest.mark.parametrize("theory,patch,pressure", [("classic", "rectangle", "parabolic"),
                                                   ("classic", "ellipse", "biparabolic"),
                                                   ("exact", "rectangle", "parabolic"),
                                                   ("exact", "ellipse", "paraboloid")])
@pytest.mark.parametrize("k", [K_ISO, K_ANISO], ids=["iso", "aniso"])
def test_extrapolated_agrees_with_numpy_solver(lib, theory, patch, pressure, k):
    assert worst_extrapolated_difference(lib, theory, patch, pressure, k, NONZERO, n=40, m=14) <= TOL


def test_extrapolated_agrees_at_mu_inf(lib):
    tyre = dict(PAPER, mu=math.inf)
    assert worst_extrapolated_difference(lib, "exact", "rectangle", "parabolic", K_ANISO, NONZERO[:3], n=32, m=10,
                                         tyre=tyre) <= TOL


@pytest.mark.parametrize("theory,patch", [("classic", "ellipse"), ("exact", "rectangle")])
def test_extrapolated_is_richardson_of_two_independent_grids(lib, theory, patch):
    """The half-step run on the even nodes of the workspace equals a workspace built with n / 2 steps:
    the extrapolated forces are F(n) + (F(n) - F(n/2)) / 3 from two separate workspaces, and the
    sliding fraction is that of the n-step run."""
    fine = lib.workspace(theory, patch, "parabolic", k=K_ANISO, n=48, m=12, **PAPER)
    half = lib.workspace(theory, patch, "parabolic", k=K_ANISO, n=24, m=12, **PAPER)
    for q in NONZERO:
        e = lib.forces(fine, *q, extrapolate=True)
        f, h = lib.forces(fine, *q), lib.forces(half, *q)
        want = [f[i] + (f[i] - h[i]) / 3.0 for i in range(3)]
        scale = max(math.hypot(want[0], want[1]), 1e-300)
        assert math.hypot(e[0] - want[0], e[1] - want[1]) / scale <= TOL
        assert abs(e[2] - want[2]) <= TOL * max(abs(want[2]), PAPER["a"] * scale)
        assert e[3] == f[3]
        # the extrapolation changes the forces by the difference of the two runs, which is not zero
        assert math.hypot(f[0] - h[0], f[1] - h[1]) > 1e-9 * scale


def _wrong_extrapolation_files(a, b):
    files = fc.render()
    src = files[fc.SOURCE]
    assert src.count(a) == 1
    files[fc.SOURCE] = src.replace(a, b)
    return files


def test_wrong_extrapolation_is_caught(tmp_path):
    (tmp_path / "factor").mkdir()
    (tmp_path / "weights").mkdir()
    # the wrong Richardson factor (1/2 for the 1/3 of a second order method): the comparison fails
    wrong = fc.FrictionLibrary(fc.compile_library(tmp_path / "factor", files=_wrong_extrapolation_files(
        "out[i] = acc[i] + (acc[i] - hal[i]) / 3.0;", "out[i] = acc[i] + (acc[i] - hal[i]) / 2.0;")))
    assert worst_extrapolated_difference(wrong, "classic", "rectangle", "parabolic", K_ISO, NONZERO[:3],
                                         n=40, m=14) > 1e-6
    # the wrong Simpson weights of the half-step run (odd nodes 3 w instead of 4 w): its load self-check
    wrong = fc.FrictionLibrary(fc.compile_library(tmp_path / "weights", files=_wrong_extrapolation_files(
        "return (j % 2 == 1 && j != nh) ? 4.0 * w : 2.0 * w;", "return (j % 2 == 1 && j != nh) ? 3.0 * w : 2.0 * w;")))
    work = wrong.workspace("classic", "rectangle", "parabolic", k=K_ISO, n=40, m=14, **PAPER)
    wrong.forces(work, *NONZERO[0])  # the n-step run is untouched
    with pytest.raises(fc.CError) as e:
        wrong.forces(work, *NONZERO[0], extrapolate=True)
    assert e.value.code == 2 and "'grid area' of the run at n / 2 steps" in e.value.message


def test_extrapolated_needs_a_multiple_of_4(lib):
    work = lib.workspace("classic", "rectangle", "parabolic", k=K_ISO, n=42, m=8, **PAPER)
    lib.forces(work, 0.05, 0.02, 3.33, 0.9)
    rc, out, msg = lib.raw_forces(work, 0.05, 0.02, 3.33, 0.9, extrapolate=True)
    assert rc == 2 and "multiple of 4" in msg and all(math.isnan(v) for v in out)
