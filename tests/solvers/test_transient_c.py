"""The C99 transient step (brushsym_transient.c) against the Python step of brushsym.solvers.transient.

One strict build per session (shared with tests/solvers/test_friction_c.py through
brushsym.codegen.friction_c.shared_library) and one of a deliberately wrong variant. Over manoeuvres
with time-varying slips, spin, camber ratio, load and contact length, the C state agrees with the
Python state on the same grid to 1e-12: forces relative to the force magnitude, the deflection field
relative to its largest value (a tolerance, never bit equality). The sliding fraction agrees to 1e-12
plus the weight of the nodes whose pressure vanishes to rounding (the leading and trailing edges,
where sliding or adhesion of an unloaded bristle is decided by the last bit of q_z = 0).
"""

import math
import re
import shutil

import numpy as np
import pytest

from brushsym.codegen import friction_c as fc
from brushsym.solvers import transient as tr

TYRE = dict(a=0.075, b=0.05, Fz=3000.0, mu=1.0)  # Figs. 1-2
K_ISO = 4.52e7
K_ANISO = (4.52e7, 6.0e6, 2.9e7)
TOL = 1e-12
CASES = [("classic", "rectangle", "parabolic"), ("classic", "ellipse", "paraboloid"),
         ("classic", "ellipse", "biparabolic"), ("exact", "rectangle", "parabolic"),
         ("exact", "ellipse", "paraboloid"), ("exact", "rectangle", "biparabolic")]


@pytest.fixture(scope="session")
def lib(tmp_path_factory):
    return fc.shared_library(lambda: tmp_path_factory.mktemp("friction_c"))


def _variant(tmp_path_factory, label, old, new):
    """The library built from the generated sources with the text ``old`` of the transient step replaced by
    ``new`` (a deliberately wrong variant); ``old`` must occur in the source."""
    files = fc.render()
    src = files[fc.T_SOURCE]
    assert old in src
    files[fc.T_SOURCE] = src.replace(old, new)
    return fc.shared_library(lambda: tmp_path_factory.mktemp(label), files=files)


@pytest.fixture(scope="session")
def wrong_lib(tmp_path_factory):
    """A deliberately wrong variant: the second BDF2 coefficient 1 + 2.1 w instead of 1 + 2 w."""
    return _variant(tmp_path_factory, "transient_c_wrong", "al2 = w * w / (1.0 + 2.0 * w)",
                    "al2 = w * w / (1.0 + 2.1 * w)")


def _K(k):
    return k if not isinstance(k, tuple) else np.array([[k[0], k[1]], [k[1], k[2]]])


def manoeuvre(nsteps, n, a=TYRE["a"], seed=1, vary_patch=True):
    """Steps (ds, inputs) with slips, spin, camber ratio, load and semilength varying."""
    rng = np.random.default_rng(seed)
    out = []
    for j in range(nsteps):
        ds = 0.3 * a / n * (1 + 0.5 * rng.random())
        inp = dict(sigma_x=0.12 * math.sin(j / 5), sigma_y=0.05 + 0.04 * math.cos(j / 3), phi=3.0 * math.sin(j / 7),
                   chi_gamma=0.8 - 0.3 * math.sin(j / 11))
        if vary_patch:
            inp.update(Fz=3000.0 * (1 + 0.2 * math.sin(j / 9)), a=a * (1 + 0.1 * math.sin(j / 9)))
        out.append((ds, inp))
    return out


def _edge_weight(model, st):
    """Weight fraction of the nodes whose pressure vanishes to rounding."""
    w = model.weights(st.a)
    q = model.q0
    return float(np.sum(w * (q <= 1e-9 * q.max())) / np.sum(w))


def run_both(lib, theory, patch, pressure, k, grid, steps, tyre=TYRE, state=None, grid_spin=0.0):
    """Worst differences (forces, field, sliding fraction beyond the edge tolerance) over the steps."""
    model = tr.TransientModel(theory, patch, k=_K(k), pressure=pressure, grid=grid, grid_spin=grid_spin, **tyre)
    st = model.state() if state is None else state
    C = fc.TransientC(lib, theory, patch, pressure, k=k, grid=grid, grid_spin=grid_spin, **tyre)
    if state is not None:
        C.set_state(st.ux, st.uy, st.s, st.a, st.Fz)
    worst_F = worst_u = worst_sf = 0.0
    for ds, inp in steps:
        st = tr.step(model, st, ds, inp)
        C.step(ds, inp["sigma_x"], inp["sigma_y"], inp["phi"], inp["chi_gamma"], inp.get("Fz"), inp.get("a"))
        p, c = tr.forces(model, st), C.forces()
        F = max(math.hypot(p[0], p[1]), 1e-300)
        worst_F = max(worst_F, math.hypot(c[0] - p[0], c[1] - p[1]) / F,
                      abs(c[2] - p[2]) / max(abs(p[2]), tyre["a"] * F))
        ux, uy = C.field()
        worst_u = max(worst_u, float(np.max(np.hypot(ux - st.ux, uy - st.uy)) / np.max(np.hypot(st.ux, st.uy))))
        worst_sf = max(worst_sf, abs(c[3] - p[3]) - _edge_weight(model, st))
    return worst_F, worst_u, worst_sf, st, C


@pytest.mark.parametrize("theory,patch,pressure", CASES)
@pytest.mark.parametrize("k", [K_ISO, K_ANISO], ids=["iso", "aniso"])
def test_step_agrees_with_python(lib, theory, patch, pressure, k):
    wF, wu, wsf, _, _ = run_both(lib, theory, patch, pressure, k, (16, 8), manoeuvre(30, 16))
    assert wF <= TOL and wu <= TOL and wsf <= TOL


@pytest.mark.parametrize("theory,patch", [("classic", "rectangle"), ("exact", "ellipse")])
def test_full_adhesion_and_constant_patch(lib, theory, patch):
    pr = "parabolic"
    tyre = dict(TYRE, mu=math.inf)
    wF, wu, wsf, _, _ = run_both(lib, theory, patch, pr, K_ANISO, (12, 6), manoeuvre(20, 12, vary_patch=False),
                                 tyre=tyre)
    assert wF <= TOL and wu <= TOL and wsf <= TOL


@pytest.mark.parametrize("patch,pressure", [("rectangle", "parabolic"), ("ellipse", "paraboloid")])
@pytest.mark.parametrize("k", [K_ISO, K_ANISO], ids=["iso", "aniso"])
def test_single_row(lib, patch, pressure, k):
    """m = 1: the row y = 0 of unit width (the thin tyre of Sect. 4.2), forces per unit width."""
    wF, wu, wsf, _, C = run_both(lib, "classic", patch, pressure, k, (16, 1), manoeuvre(30, 16))
    assert wF <= TOL and wu <= TOL and wsf <= TOL
    assert C.st.line == 1


def test_exact_theory_needs_three_rows(lib):
    with pytest.raises(fc.CError) as e:
        fc.TransientC(lib, "exact", "rectangle", "parabolic", k=K_ISO, grid=(16, 2), **TYRE)
    assert e.value.code == 2 and "rows m" in e.value.message


def test_restart_from_a_saved_state(lib):
    """A state restored with brushsym_transient_set_state (the step before forgotten, as a Python state
    restored without prev) continues as the Python run from the same state."""
    model = tr.TransientModel("exact", "rectangle", k=K_ISO, grid=(16, 8), **TYRE)
    st = model.state()
    for ds, inp in manoeuvre(12, 16, seed=3):
        st = tr.step(model, st, ds, inp)
    saved = tr.TransientState(st.ux.copy(), st.uy.copy(), st.sliding.copy(), st.s, st.a, st.Fz, None, None)
    wF, wu, wsf, _, C = run_both(lib, "exact", "rectangle", "parabolic", K_ISO, (16, 8),
                                 manoeuvre(10, 16, seed=4, vary_patch=False), state=saved)
    assert wF <= TOL and wu <= TOL and wsf <= TOL
    assert C.st.s > saved.s


def test_wrong_variant_is_caught(wrong_lib):
    wF, wu, _, _, _ = run_both(wrong_lib, "classic", "rectangle", "parabolic", K_ISO, (16, 8), manoeuvre(12, 16))
    assert max(wF, wu) > 1e-6


def test_bad_step_inputs_leave_the_state_unchanged(lib):
    C = fc.TransientC(lib, "exact", "ellipse", "paraboloid", k=K_ISO, grid=(16, 8), **TYRE)
    C.step(0.005, 0.05, 0.02, 3.0, 0.9)
    before = C.field(), C.forces(), C.st.s
    for args, code, words in [((0.0, 0.05, 0.02, 3.0, 0.9), 2, "ds"), ((-1e-3, 0.05, 0.02, 3.0, 0.9), 2, "ds"),
                              ((0.005, math.nan, 0.02, 3.0, 0.9), 1, "finite"),
                              ((0.005, 0.05, math.inf, 3.0, 0.9), 1, "finite"),
                              ((0.005, 0.05, 0.02, 30.0, 0.9), 2, "54a/54b"),
                              ((0.005, 0.05, 0.02, 3.0, 0.9, -1.0), 2, "Fz"),
                              ((0.005, 0.05, 0.02, 3.0, 0.9, 3000.0, 0.0), 2, "semilength"),
                              ((0.005, 0.05, 0.02, 3.0, 0.9, 3000.0, 0.06), 2, "9a")]:
        rc, msg = C.raw_step(*args)
        assert rc == code and words in msg
        after = C.field(), C.forces(), C.st.s
        assert np.array_equal(after[0][0], before[0][0]) and after[1] == before[1] and after[2] == before[2]


@pytest.mark.parametrize("kw,words", [(dict(mu=0.0), "mu > 0"), (dict(k=(1e7, 2e7, 1e7)), "positive definite"),
                                      (dict(grid=(15, 8)), "even"), (dict(grid=(16, 0)), "rows m"),
                                      (dict(a=-1.0), "semilength"), (dict(Fz=0.0), "Fz"),
                                      (dict(grid_spin=2.0), "only in the exact theory")])
def test_bad_model(lib, kw, words):
    args = dict(TYRE, k=K_ISO, grid=(16, 8))
    args.update(kw)
    with pytest.raises(fc.CError) as e:
        fc.TransientC(lib, "classic", "rectangle", "parabolic", **args)
    assert e.value.code == 2 and words in e.value.message


def test_inadmissible_initial_state_refused(lib):
    C = fc.TransientC(lib, "classic", "rectangle", "parabolic", k=K_ISO, grid=(8, 4), **TYRE)
    big = np.full((4, 9), 1.0)  # k |u| = 4.5e7 Pa, far beyond mu q_z
    with pytest.raises(fc.CError) as e:
        C.set_state(big, 0 * big)
    assert e.value.code == 2 and "admissible" in e.value.message
    with pytest.raises(fc.CError) as e:
        C.set_state(np.full((4, 9), np.nan), 0 * big)
    assert e.value.code == 1


def test_no_allocation_in_the_library():
    """libm only, and no allocation anywhere (the caller provides all memory)."""
    for name in (fc.SOURCE, fc.T_SOURCE):
        src = fc.render()[name]
        assert not re.search(r"\b(malloc|calloc|realloc|free|alloca)\s*\(", src)
        assert set(re.findall(r'#include\s*[<"]([^>"]+)[>"]', src)) <= {"math.h", "stddef.h", fc.HEADER, fc.T_HEADER}


def _docs_example():
    """The C example program of docs/transient.rst (the code block named transient-c-example)."""
    from pathlib import Path

    text = (Path(__file__).resolve().parents[2] / "docs" / "transient.rst").read_text()
    m = re.search(r"^\.\. code-block:: c\n   :name: transient-c-example\n\n((?:   .*\n|\n)+)", text, re.M)
    assert m, "the C example block of docs/transient.rst"
    return "\n".join(line[3:] for line in m.group(1).splitlines()) + "\n"


def test_docs_example_compiles_runs_and_agrees(lib, tmp_path):
    """The example of the page, compiled with the strict C99 flags against the session's build of the
    library (its headers beside it), prints the steady forces of the Python march and the forces of
    the Python transient run on the same grids, and a refused step."""
    import subprocess

    from brushsym.codegen.cbuild import STRICT_FLAGS
    from brushsym.solvers import friction as fr

    src = tmp_path / "example.c"
    src.write_text(_docs_example())
    cc = shutil.which("gcc") or shutil.which("cc")
    exe = tmp_path / "example"
    inc = lib.path.parent
    proc = subprocess.run([cc, *STRICT_FLAGS, "-O2", "-I", str(inc), "-o", str(exe), str(src), str(lib.path),
                           f"-Wl,-rpath,{inc}", "-lm"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    lines = [ln.split(maxsplit=4) if ln.startswith("refused") else ln.split() for ln in run.stdout.splitlines()]
    tyre = dict(TYRE, k=K_ISO)
    sx, sy, phi, cg = 0.05, 0.03, 3.33, 0.9

    steady = [ln for ln in lines if ln[0] == "steady"]
    assert len(steady) == 1
    c = [float(v) for v in steady[0][1:]]
    p = fr.steady_forces("exact", "ellipse", sx, sy, phi, cg, pressure="paraboloid", n=64, m=16, **tyre)
    F = math.hypot(p[0], p[1])
    assert F > 100.0
    assert math.hypot(c[0] - p[0], c[1] - p[1]) <= TOL * F and abs(c[2] - p[2]) <= TOL * TYRE["a"] * F

    trans = [[float(v) for v in ln[1:]] for ln in lines if ln[0] == "transient"]
    assert len(trans) == 3
    model = tr.TransientModel("classic", "rectangle", k=K_ISO, pressure="parabolic", grid=(64, 16), **TYRE)
    st = model.state()
    inp = dict(sigma_x=sx, sigma_y=sy, phi=phi, chi_gamma=cg)
    got = []
    for i in range(1, 301):
        st = tr.step(model, st, 1e-3, inp)
        if i % 100 == 0:
            got.append((st.s, *tr.forces(model, st)))
    for cr, pr in zip(trans, got):
        F = math.hypot(pr[1], pr[2])
        assert abs(cr[0] - pr[0]) <= 1e-12
        assert math.hypot(cr[1] - pr[1], cr[2] - pr[2]) <= TOL * F and abs(cr[3] - pr[3]) <= TOL * TYRE["a"] * F
        assert abs(cr[4] - pr[4]) <= TOL + _edge_weight(model, st)
    # after 2a the classic run is close to the steady state of the march on a fine grid (the page says so)
    ref = fr.steady_forces("classic", "rectangle", sx, sy, phi, cg, pressure="parabolic", n=512, **tyre)
    Fr = math.hypot(ref[0], ref[1])
    assert math.hypot(trans[-1][1] - ref[0], trans[-1][2] - ref[1]) <= 5e-3 * Fr

    refused = [ln for ln in lines if ln[0] == "refused"]
    assert len(refused) == 1
    assert refused[0][1:3] == ["2", "1"] and "ds" in refused[0][3] + " " + refused[0][4]


def on_node_steps(nsteps, n, a=TYRE["a"], spin_camber=0.0):
    """Steps of one or two column spacings 2a/n (the feet of the classic rectangle on nodes), the patch
    constant; slips and spin varying (the camber spin chi_gamma phi is 0 unless spin_camber)."""
    out = []
    for j in range(nsteps):
        ds = (2 if j % 5 == 3 else 1) * 2 * a / n
        phi = 3.0 * math.sin(j / 7)
        out.append((ds, dict(sigma_x=0.12 * math.sin(j / 5), sigma_y=0.05 + 0.04 * math.cos(j / 3), phi=phi,
                             chi_gamma=spin_camber)))
    return out


@pytest.mark.parametrize("theory,patch,pressure", [("classic", "rectangle", "parabolic"),
                                                   ("exact", "rectangle", "biparabolic"),
                                                   ("classic", "ellipse", "paraboloid")])
@pytest.mark.parametrize("k", [K_ISO, K_ANISO], ids=["iso", "aniso"])
def test_feet_on_nodes_agree_with_python(lib, theory, patch, pressure, k):
    """Straight paths (classic theory, or the exact theory with chi_gamma = 0: the turning coupling
    alone) with ds a whole number of column spacings: the feet are read from the nodes, as the
    Python interpolation with the weights 1 and 0 does."""
    wF, wu, wsf, _, _ = run_both(lib, theory, patch, pressure, k, (16, 8), on_node_steps(40, 16))
    assert wF <= TOL and wu <= TOL and wsf <= TOL


def test_wrong_on_node_foot_is_caught(tmp_path_factory):
    """A deliberately wrong read of the node upstream (one column too far downstream)."""
    bad = _variant(tmp_path_factory, "transient_c_wrong_node", "bst_node_read(k - P, g);",
                   "bst_node_read(k - P + 1, g);")
    wF, wu, _, _, _ = run_both(bad, "classic", "rectangle", "parabolic", K_ISO, (16, 8), on_node_steps(20, 16))
    assert max(wF, wu) > 1e-6


@pytest.mark.parametrize("old,new", [
    # the reads of the nodes near the ends of the rows (the general loop)
    ("(cf = i - pr1)", "(cf = i - 1.01 * pr1)"),
    # the row run's weights along the row (the nodes whose two feet are inside the row)
    ("bst_row_weights(c1 - i1, w1);", "bst_row_weights(1.01 * (c1 - i1), w1);"),
    ("bst_row_weights(c2 - i2, w2);", "bst_row_weights(1.01 * (c2 - i2), w2);"),
], ids=["ends", "row-run", "row-run-prev"])
def test_wrong_row_shift_is_caught(tmp_path_factory, old, new):
    """A deliberately wrong fraction of a spacing for the feet on their rows (straight paths, the
    patch constant, ds not a whole number of spacings): the classic ellipse run departs from Python."""
    bad = _variant(tmp_path_factory, "transient_c_wrong_shift", old, new)
    steps = [(ds * 0.7, inp) for ds, inp in on_node_steps(20, 16)]
    wF, wu, _, _, _ = run_both(bad, "classic", "ellipse", "paraboloid", K_ISO, (16, 8), steps)
    assert max(wF, wu) > 1e-6
    wF, wu, wsf, _, _ = run_both(fc.shared_library(lambda: tmp_path_factory.mktemp("transient_c_right")), "classic",
                                 "ellipse", "paraboloid", K_ISO, (16, 8), steps)
    assert wF <= TOL and wu <= TOL and wsf <= TOL


@pytest.mark.parametrize("k", [K_ISO, K_ANISO], ids=["iso", "aniso"])
def test_row_run_takes_the_inner_nodes(lib, k):
    """The row run (the nodes whose two feet are inside their row, read with weights constant along the
    row, no geometry stored) takes exactly the nodes it may: on the classic rectangle with steps of one
    spacing the columns 2..n of every row from the second step on, none at the first step (no step
    before); at a change of the semilength the stretched run takes the inner nodes (the feet at
    columns linear in the column); on the classic ellipse and on the arcs of the exact ellipse
    (fractions of a spacing) the inner columns of the rows; the results are those of the Python step
    either way (a wrong fraction of the row run is caught by test_wrong_row_shift_is_caught)."""
    n, m = 16, 8
    ds = 2 * TYRE["a"] / n
    inp = dict(sigma_x=0.08, sigma_y=0.05, phi=3.0, chi_gamma=0.0)
    steps = [(ds, inp)] * 4 + [(ds, dict(inp, a=1.02 * TYRE["a"], Fz=3100.0))] + [(ds, dict(inp, a=1.02 * TYRE["a"],
                                                                                     Fz=3100.0))] * 3
    wF, wu, wsf, _, C = run_both(lib, "classic", "rectangle", "parabolic", k, (n, m), steps)
    assert wF <= TOL and wu <= TOL and wsf <= TOL
    # steps 2, 3, 4 on the first patch; the change (step 5) and the step after it (the step before on the
    # old patch) by the stretched run; steps 7, 8 on the new patch (steps of 2a/n at a = 1.02 a0: not
    # whole spacings)
    per_step = m * (n - 1)
    assert C.st.row_run_nodes > 3 * per_step
    C2 = fc.TransientC(lib, "classic", "rectangle", "parabolic", k=k, grid=(n, m), **TYRE)
    for ds_, q in steps[:4]:
        C2.step(ds_, q["sigma_x"], q["sigma_y"], q["phi"], q["chi_gamma"])
    assert C2.st.row_run_nodes == 3 * per_step
    for ds_, q in steps[4:6]:
        C2.step(ds_, q["sigma_x"], q["sigma_y"], q["phi"], q["chi_gamma"], q["Fz"], q["a"])
    assert 3 * per_step + m * (n - 6) <= C2.st.row_run_nodes <= 5 * per_step
    for theory, patch, gs in (("classic", "ellipse", 0.0), ("exact", "ellipse", PG)):
        steps = _mirror(reuse_steps(10, n, theory), 1.0) if theory == "exact" else [(0.7 * ds, inp)] * 10
        wF, wu, wsf, _, C = run_both(lib, theory, patch, "paraboloid", k, (n, m), steps, grid_spin=gs)
        assert wF <= TOL and wu <= TOL and wsf <= TOL
        assert 0.4 * 9 * C.st.nodes < C.st.row_run_nodes < 9 * C.st.nodes


@pytest.mark.parametrize("patch,pressure", [("rectangle", "parabolic"), ("ellipse", "paraboloid")])
@pytest.mark.parametrize("k", [K_ISO, K_ANISO], ids=["iso", "aniso"])
def test_stretched_row_run_follows_python(lib, tmp_path_factory, patch, pressure, k):
    """The classic theory with the load and the semilength changing at every step (and ds too): the
    feet stay on their rows at columns linear in the column (the rows stretched), and the stretched row
    run takes the inner nodes of the rows; the results are those of the Python step. A deliberately
    wrong variant (the foot over the step before located on the rows of the old semilength instead of
    the one before it) departs from it."""
    steps = manoeuvre(30, 16)
    wF, wu, wsf, _, C = run_both(lib, "classic", patch, pressure, k, (16, 8), steps)
    assert wF <= TOL and wu <= TOL and wsf <= TOL
    assert C.st.row_run_nodes > 0.5 * (len(steps) - 1) * C.st.nodes
    bad = _variant(tmp_path_factory, "transient_c_wrong_stretch", "hs[1] = 0.5 * n / xlp;", "hs[1] = 0.5 * n / xlo;")
    wF, wu, _, _, _ = run_both(bad, "classic", patch, pressure, k, (16, 8), steps)
    assert max(wF, wu) > 1e-6


def reuse_steps(nsteps, n, theory, a=TYRE["a"]):
    """Steps of 0.7 column spacings with the patch constant and the slips varying; the spin varies in the
    classic theory (the geometry of a step does not depend on it there) and is constant in the exact
    theory (its camber spin sets the paths): the geometry of every step from the third on is that of the
    step before."""
    ds = 0.7 * 2 * a / n
    out = []
    for j in range(nsteps):
        phi = 3.0 * math.sin(j / 7) if theory == "classic" else 3.33
        out.append((ds, dict(sigma_x=0.12 * math.sin(j / 5), sigma_y=0.05 + 0.04 * math.cos(j / 3), phi=phi,
                             chi_gamma=0.9)))
    return out


@pytest.mark.parametrize("theory,patch,pressure", CASES)
def test_reused_geometry_agrees_with_python(lib, theory, patch, pressure):
    """When two steps in a row have the same ds, spins, semilengths and step before, the second stores
    its geometry (feet, entry times, increments) in the state and the next ones read it (counted by
    geo_reused); the results are those of the Python step; a change of ds, of the camber ratio or of the
    load and semilength makes the steps after it compute their geometry again."""
    steps = reuse_steps(12, 16, theory)
    ds0 = steps[0][0]
    changed = [(0.8 * ds0, steps[0][1]), (ds0, dict(steps[1][1], chi_gamma=0.5)),
               (ds0, dict(steps[2][1], chi_gamma=0.5)), (ds0, dict(steps[3][1], chi_gamma=0.5, Fz=3300.0, a=0.08)),
               (ds0, dict(steps[4][1], chi_gamma=0.5, Fz=3300.0, a=0.08)),
               (ds0, dict(steps[5][1], chi_gamma=0.5, Fz=3300.0, a=0.08))]
    wF, wu, wsf, _, C = run_both(lib, theory, patch, pressure, K_ISO, (16, 8), steps)
    assert wF <= TOL and wu <= TOL and wsf <= TOL
    assert C.st.geo_reused == len(steps) - 3 and C.st.geo_ok == 1
    wF, wu, wsf, _, C = run_both(lib, theory, patch, pressure, K_ANISO, (16, 8), steps + changed + steps[:4])
    assert wF <= TOL and wu <= TOL and wsf <= TOL
    # reused: steps 4..12 of the first run (step 3 stores); each change (ds, then ds back with the camber
    # ratio, then the semilength, which is then a_old and then a_prev) makes the steps after it compute
    # their own, except that in the classic theory the third changed step (ds back, the camber ratio
    # irrelevant) is the stored one again (reused); back at the first camber ratio the classic theory's
    # paths are those of the step before (that step stores, 3 more reused), the exact theory's camber
    # spin changed (2 steps computed, one stores, one reused)
    expect = (len(steps) - 3) + (1 if theory == "exact" else 1 + 3)
    assert C.st.geo_reused == expect


def test_stale_geometry_is_caught(lib, tmp_path_factory):
    """A deliberately wrong variant that reuses the stored geometry whatever the new step's ds and
    inputs: a manoeuvre after a few constant steps (which store their geometry) departs from the Python
    step; the right code follows it."""
    bad = _variant(tmp_path_factory, "transient_c_stale", "if (st->geo_key[k] != key[k])\n            cached = 0;",
                   "if (st->geo_key[k] != key[k] && k == 5)\n            cached = 0;")
    steps = reuse_steps(6, 16, "exact") + manoeuvre(20, 16)
    wF, wu, _, _, C = run_both(bad, "exact", "ellipse", "paraboloid", K_ISO, (16, 8), steps)
    assert max(wF, wu) > 1e-6
    wF, wu, wsf, _, C = run_both(lib, "exact", "ellipse", "paraboloid", K_ISO, (16, 8), steps)
    assert wF <= TOL and wu <= TOL and wsf <= TOL and C.st.geo_reused == 3


#: a run per field of the geometry's key (ds, phi_gamma, phi_psi, a_old, a_new, has_prev, ds_prev,
#: pg_prev, a_prev) after which a step's key differs from the stored one in that field alone
KEY_FIELDS = {"ds": 0, "phi_gamma": 1, "phi_psi": 2, "a_old": 3, "a_new": 4, "ds_prev": 6, "pg_prev": 7,
              "a_prev": 8}


def one_field_steps(field, n=16, a=TYRE["a"]):
    """Exact theory, constant steps (which store their geometry), then steps whose last one has the key of
    the stored geometry except in ``field``."""
    ds = 0.7 * 2 * a / n
    base = dict(sigma_x=0.08, sigma_y=0.05, phi=3.33, chi_gamma=0.9)
    pg, pp = 0.9 * 3.33, 0.1 * 3.33
    only_pg = dict(base, phi=pg + 1.0 + pp, chi_gamma=(pg + 1.0) / (pg + 1.0 + pp))  # pg changed, pp kept
    only_pp = dict(base, phi=pg + pp + 1.0, chi_gamma=pg / (pg + pp + 1.0))  # pp changed, pg kept
    a1 = 1.05 * a
    steps = [(ds, base)] * 5
    tail = {"ds": [(0.8 * ds, base)], "phi_gamma": [(ds, only_pg)], "phi_psi": [(ds, only_pp)],
            "a_new": [(ds, dict(base, a=a1))], "a_old": [(ds, dict(base, a=a1)), (ds, dict(base, a=a))],
            "ds_prev": [(0.8 * ds, base), (ds, base)], "pg_prev": [(ds, only_pg), (ds, base)],
            "a_prev": [(ds, dict(base, a=a1)), (ds, dict(base, a=a)), (ds, dict(base, a=a))]}[field]
    return steps + tail


@pytest.fixture(scope="module")
def key_lib_prepared(tmp_path_factory):
    files = fc.render()
    src = files[fc.T_SOURCE]
    old = "if (st->geo_key[k] != key[k])\n            cached = 0;"
    assert old in src
    src = src.replace(old, "if (st->geo_key[k] != key[k] && (int)k != bst_ignored_field)\n            cached = 0;")
    anchor = "int brushsym_transient_step("
    assert anchor in src
    files[fc.T_SOURCE] = src.replace(anchor, "int bst_ignored_field = -1;\n\n" + anchor, 1)
    return fc.shared_library(lambda: tmp_path_factory.mktemp("transient_c_key"), files=files)


@pytest.mark.parametrize("field", sorted(KEY_FIELDS))
def test_every_field_of_the_key_matters(lib, key_lib_prepared, field):
    """For each field of the geometry's key, a deliberately wrong variant that ignores that field alone
    reuses the stored geometry at a step that differs from it in that field only, and departs from the
    Python step; the right code follows the same run."""
    import ctypes

    steps = one_field_steps(field)
    wF, wu, wsf, _, C = run_both(lib, "exact", "ellipse", "paraboloid", K_ISO, (16, 8), steps)
    assert wF <= TOL and wu <= TOL and wsf <= TOL and C.st.geo_reused == 2  # steps 4 and 5
    ignored = ctypes.c_int.in_dll(key_lib_prepared.lib, "bst_ignored_field")
    ignored.value = KEY_FIELDS[field]
    try:
        wF, wu, _, _, C = run_both(key_lib_prepared, "exact", "ellipse", "paraboloid", K_ISO, (16, 8), steps)
    finally:
        ignored.value = -1
    assert C.st.geo_reused == 3 and max(wF, wu) > 1e-6


# ------------------------------------------------------------------ rows along the arcs (grid_spin)
PG = 3.33 * 0.9


def _mirror(steps, sgn):
    return [(ds, dict(inp, phi=sgn * inp["phi"], sigma_y=sgn * inp["sigma_y"])) for ds, inp in steps]


@pytest.mark.parametrize("sgn", [1.0, -1.0], ids=["pos", "neg"])
@pytest.mark.parametrize("k", [K_ISO, K_ANISO], ids=["iso", "aniso"])
def test_rows_along_the_arcs_agree_with_python(lib, sgn, k):
    """grid_spin != 0 (exact theory, ellipse): over the manoeuvre (spins, load and semilength varying: the
    feet located on the arcs and interpolated across them) and over steps at the camber spin of the rows
    with the patch constant (the feet shifted along their rows, the geometry kept in the state) the C
    state agrees with the Python state."""
    wF, wu, wsf, _, _ = run_both(lib, "exact", "ellipse", "paraboloid", k, (16, 8), _mirror(manoeuvre(30, 16), sgn),
                                 grid_spin=sgn * 2.7)
    assert wF <= TOL and wu <= TOL and wsf <= TOL
    steps = _mirror(reuse_steps(14, 16, "exact"), sgn)
    wF, wu, wsf, _, C = run_both(lib, "exact", "ellipse", "paraboloid", k, (16, 8), steps, grid_spin=sgn * PG)
    assert wF <= TOL and wu <= TOL and wsf <= TOL
    assert C.st.geo_reused == len(steps) - 3


@pytest.mark.parametrize("sgn", [1.0, -1.0], ids=["pos", "neg"])
@pytest.mark.parametrize("k", [K_ISO, K_ANISO], ids=["iso", "aniso"])
def test_rectangle_rows_along_the_arcs_agree_with_python(lib, sgn, k):
    """grid_spin != 0 on the rectangle (the four families of transient.ArcRows): over the manoeuvre (the
    feet located on the arcs, read within their families) and over steps at the camber spin of the rows
    with the patch constant (the feet shifted along their rows: the row run, the entry time in closed
    form, the geometry kept in the state) the C state agrees with the Python state."""
    wF, wu, wsf, _, C = run_both(lib, "exact", "rectangle", "parabolic", k, (16, 16), _mirror(manoeuvre(30, 16), sgn),
                                 grid_spin=sgn * 2.7)
    assert wF <= TOL and wu <= TOL and wsf <= TOL
    assert C.st.row_run_nodes == 0
    steps = _mirror(reuse_steps(14, 16, "exact"), sgn)
    wF, wu, wsf, _, C = run_both(lib, "exact", "rectangle", "parabolic", k, (16, 16), steps, grid_spin=sgn * PG)
    assert wF <= TOL and wu <= TOL and wsf <= TOL
    assert C.st.geo_reused == len(steps) - 3 and C.st.row_run_nodes > 0.4 * (len(steps) - 1) * 16 * 17


@pytest.mark.parametrize("old,new,steps", [
    # the fast path: a wrong travel of the rows (the shift along the arc 1 % off)
    ("double xlo = st->rfam ? 0.5 * (st->rst[row]", "double xlo = st->rfam ? 1.01 * 0.5 * (st->rst[row]", "reuse"),
    # the entry time in closed form 1 % off
    ("T = since < ds ? since : ds;", "T = 1.01 * since < ds ? 1.01 * since : ds;", "reuse"),
    # the reads across all the rows instead of the foot's family
    ("hint, st->franges[f], st->franges[f + 1],", "hint, 0, st->m,", "manoeuvre"),
    # the row coordinate of the smooth step's feet the fraction of the family's range (no inverse map)
    ("return 0.5 - sin(BSF_PI / 6 - (2.0 / 3.0) * asin(sqrt(r)));", "return r;", "manoeuvre"),
], ids=["row-travel", "entry", "family", "t-of"])
def test_wrong_rectangle_arc_rows_are_caught(tmp_path_factory, old, new, steps):
    bad = _variant(tmp_path_factory, "transient_c_wrong_rect_arcs", old, new)
    st = reuse_steps(14, 16, "exact") if steps == "reuse" else manoeuvre(30, 16)
    wF, wu, _, _, _ = run_both(bad, "exact", "rectangle", "parabolic", K_ISO, (16, 16), st,
                               grid_spin=PG if steps == "reuse" else 2.7)
    assert max(wF, wu) > 1e-6


def test_bad_rectangle_grid_spin(lib):
    """The rectangle's conditions of grid_spin, as TransientModel's: m >= 16 rows, eta_2 > -b."""
    with pytest.raises(fc.CError) as e:
        fc.TransientC(lib, "exact", "rectangle", "parabolic", k=K_ISO, grid=(16, 15), grid_spin=PG, **TYRE)
    assert "rows m >= 16" in e.value.message
    with pytest.raises(fc.CError) as e:
        fc.TransientC(lib, "exact", "rectangle", "parabolic", k=K_ISO, grid=(16, 16), grid_spin=10.0,
                      **dict(TYRE, a=0.2))
    assert "eta_2 > -b" in e.value.message


@pytest.mark.parametrize("old,new,steps,gs", [
    # the fast path: a wrong travel of the rows (the shift along the arc 1 % off)
    ("? bsf_ellipse_reach(st->rows[row]", "? 1.01 * bsf_ellipse_reach(st->rows[row]", "reuse", PG),
    # the located foot: the grid's stretch with the semilength forgotten
    ("bsf_arc_coordinates(xf * (st->a0 / a), yf", "bsf_arc_coordinates(xf, yf", "manoeuvre", 2.7),
], ids=["row-travel", "stretch"])
def test_wrong_arc_rows_are_caught(tmp_path_factory, old, new, steps, gs):
    bad = _variant(tmp_path_factory, "transient_c_wrong_arcs", old, new)
    st = reuse_steps(14, 16, "exact") if steps == "reuse" else manoeuvre(30, 16)
    wF, wu, _, _, _ = run_both(bad, "exact", "ellipse", "paraboloid", K_ISO, (16, 8), st, grid_spin=gs)
    assert max(wF, wu) > 1e-6


@pytest.mark.parametrize("gs,words", [(25.0, "b |grid_spin| < 1"), (math.nan, "grid_spin finite")])
def test_bad_grid_spin(lib, gs, words):
    with pytest.raises(fc.CError) as e:
        fc.TransientC(lib, "exact", "ellipse", "paraboloid", k=K_ISO, grid=(16, 8), grid_spin=gs, **TYRE)
    assert words in e.value.message
    with pytest.raises(fc.CError) as e:
        fc.TransientC(lib, "exact", "ellipse", "paraboloid", k=K_ISO, grid=(16, 8), grid_spin=1.0,
                      **dict(TYRE, a=0.3))
    assert "outside the ellipse" in e.value.message


@pytest.mark.parametrize("old,new,words", [
    # the coupled return onto a radius 1 % beyond the bound: the fused bound check refuses the step
    ("bsf_coupled_return(Tx, Ty, bound / mt->kxx, e, &vx, &vy);",
     "bsf_coupled_return(Tx, Ty, 1.01 * bound / mt->kxx, e, &vx, &vy);", "'friction bound'"),
    # a deflection made NaN at the node with the largest pressure (its bound is the largest, big): the
    # finiteness check refuses it
    ("    nx[k] = vx;\n    ny[k] = vy;\n    sliding[k] = over ? 1.0 : 0.0;",
     "    nx[k] = bound == big ? NAN : vx;\n    ny[k] = vy;\n    sliding[k] = over ? 1.0 : 0.0;", "'finite'"),
], ids=["bound", "finite"])
def test_the_step_self_checks_catch_a_wrong_step(tmp_path_factory, old, new, words):
    """The self-checks of the step (fused into its loop) refuse a step that a deliberately wrong variant
    leaves beyond the friction bound or not finite, with the state unchanged; the right library passes
    the same steps."""
    bad = _variant(tmp_path_factory, "transient_c_wrong_check", old, new)
    steps = _mirror(reuse_steps(6, 16, "exact"), 1.0)
    C = fc.TransientC(bad, "exact", "ellipse", "paraboloid", k=K_ISO, grid=(16, 8), **TYRE)
    codes = [C.raw_step(ds, inp["sigma_x"], inp["sigma_y"], inp["phi"], inp["chi_gamma"]) for ds, inp in steps]
    failed = [(rc, msg) for rc, msg in codes if rc]
    assert failed and all(words in msg for _, msg in failed)
    assert C.st.s < sum(ds for ds, _ in steps)
    wF, wu, wsf, _, _ = run_both(fc.shared_library(lambda: tmp_path_factory.mktemp("transient_c_right2")), "exact",
                                 "ellipse", "paraboloid", K_ISO, (16, 8), steps)
    assert wF <= TOL and wu <= TOL and wsf <= TOL
