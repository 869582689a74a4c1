"""The ``brushsym forces`` and ``brushsym figures`` commands."""

import json

import numpy as np
import pytest

from brushsym import cli
from brushsym.solvers import friction as fr
from brushsym.sphinx import figures as F


def run(capsys, *argv):
    rc = cli.main(list(argv))
    out = capsys.readouterr()
    return rc, out.out, out.err


def test_forces_json_equals_api(capsys):
    rc, out, _ = run(capsys, "forces", "--theory", "exact", "--patch", "ellipse", "--pressure", "paraboloid",
                     "--sigma-x", "0.05", "--sigma-y", "0.03", "--phi", "3.33", "--chi-gamma", "0.9", "--json")
    assert rc == 0
    d = json.loads(out)
    r = fr.steady_state("exact", "ellipse", 0.05, 0.03, 3.33, 0.9, mu=1.0, k=4.52e7, Fz=3000.0, a=0.075, b=0.05,
                        pressure="paraboloid")
    assert d["Fx"] == pytest.approx(float(r.Fx), rel=1e-12)
    assert d["Fy"] == pytest.approx(float(r.Fy), rel=1e-12)
    assert d["Mz"] == pytest.approx(float(r.Mz), rel=1e-12)
    assert 0 < d["sliding_fraction"] < 1


def test_forces_text_and_large_slip(capsys):
    rc, out, _ = run(capsys, "forces", "--sigma-x", "50", "--mu", "0.8")
    assert rc == 0
    fx = float(out.split("Fx = ")[1].split()[0])
    assert fx == pytest.approx(0.8 * 3000.0, rel=1e-3)
    assert "Mz = " in out


def test_forces_anisotropic(capsys):
    rc, out, _ = run(capsys, "forces", "--sigma-y", "0.05", "--kyy", "2e7", "--json")
    assert rc == 0
    d = json.loads(out)
    r = fr.steady_state("classic", "rectangle", 0.0, 0.05, 0.0, mu=1.0, k=np.diag([4.52e7, 2e7]), Fz=3000.0,
                        a=0.075, b=0.05)
    assert d["Fy"] == pytest.approx(float(r.Fy), rel=1e-12)


@pytest.mark.parametrize("argv,msg", [
    (("--mu", "0"), "mu > 0"),
    (("--mu", "-2"), "mu > 0"),
    (("--sigma-x", "nan"), "sigma_x is finite"),
    (("--phi", "inf"), "phi is finite"),
    (("--kxy", "5e7"), "positive definite"),
    (("--pressure", "paraboloid"), "zero on the boundary"),
])
def test_forces_bad_input(capsys, argv, msg):
    rc, out, err = run(capsys, "forces", *argv)
    assert rc == 2
    assert msg in err and out == ""


@pytest.mark.parametrize("opt", ["--steps", "--lines"])
@pytest.mark.parametrize("value", ["0", "-4", "2.5", "x"])
def test_forces_rejects_non_positive_or_non_integer_discretisation(capsys, opt, value):
    with pytest.raises(SystemExit) as exc:
        cli.main(["forces", opt, value])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert opt in err and "positive integer" in err


def test_forces_steps_and_lines_are_used(capsys):
    rc, out, _ = run(capsys, "forces", "--sigma-y", "0.05", "--phi", "2", "--steps", "8", "--lines", "3", "--json")
    assert rc == 0
    d = json.loads(out)
    assert d["steps"] == 8 and d["lines"] == 3
    r = fr.steady_state("classic", "rectangle", 0.0, 0.05, 2.0, mu=1.0, k=4.52e7, Fz=3000.0, a=0.075, b=0.05, n=8, m=3)
    assert d["Fy"] == pytest.approx(float(r.Fy), rel=1e-12)
    # differs from the defaults (so the options are not ignored)
    assert abs(d["Fy"] - float(fr.steady_state("classic", "rectangle", 0.0, 0.05, 2.0, mu=1.0, k=4.52e7, Fz=3000.0,
                                                a=0.075, b=0.05).Fy)) > 1e-3
    rc, out, err = run(capsys, "forces", "--steps", "7")
    assert rc == 2 and "even" in err


def test_forces_json_is_valid_for_infinite_mu_and_reports_the_stiffness(capsys):
    rc, out, _ = run(capsys, "forces", "--mu", "inf", "--sigma-y", "0.02", "--kyy", "3e7", "--kxy", "1e6", "--json")
    assert rc == 0
    assert "Infinity" not in out and "NaN" not in out
    d = json.loads(out, parse_constant=lambda c: pytest.fail(f"non-standard JSON constant {c}"))
    assert d["mu"] == "inf"
    assert (d["kxx"], d["kyy"], d["kxy"]) == (4.52e7, 3e7, 1e6)
    assert d["sliding_fraction"] == 0.0


def test_forces_huge_slip_is_mu_Fz_not_nan(capsys):
    rc, out, _ = run(capsys, "forces", "--sigma-x", "1e200", "--kyy", "2e7", "--json")
    assert rc == 0
    d = json.loads(out, parse_constant=lambda c: pytest.fail(f"non-standard JSON constant {c}"))
    assert d["Fx"] == pytest.approx(3000.0, rel=1e-3)


def test_forces_overflow_is_an_error(capsys):
    rc, out, err = run(capsys, "forces", "--sigma-x", "1e303", "--mu", "inf")
    assert rc == 2 and out == "" and "forces and moment finite" in err



def test_figures_command_quiet_still_reports_failure(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(F, "figure_names", lambda docs=None: [
        ("brushsym.sphinx.plots.sect3_friction.no_such_figure", "brushsym.sphinx.plots.sect3_friction", "no_such_figure", "p")])
    rc = cli.main(["figures", str(tmp_path), "--quiet"])
    out = capsys.readouterr()
    assert rc == 1 and out.out == ""
    assert "FAILED figure brushsym.sphinx.plots.sect3_friction.no_such_figure" in out.err


def test_forces_prints_the_error_estimate(capsys):
    rc, out, _ = run(capsys, "forces", "--theory", "exact", "--patch", "ellipse", "--pressure", "paraboloid",
                     "--sigma-y", "0.05", "--phi", "3.33", "--chi-gamma", "0.9", "--json")
    assert rc == 0
    d = json.loads(out)
    r = fr.steady_state("exact", "ellipse", 0.0, 0.05, 3.33, 0.9, mu=1.0, k=4.52e7, Fz=3000.0, a=0.075, b=0.05,
                        pressure="paraboloid")
    assert d["err_F"] == pytest.approx(float(r.err_F), rel=1e-12) and d["err_F"] > 0
    assert d["err_Mz"] == pytest.approx(float(r.err_Mz), rel=1e-12)
    assert d["err_half_resolution"] == {"steps": 64, "lines": fr.DEFAULT_LINES[("exact", "ellipse")] // 2}
    rc, out, _ = run(capsys, "forces", "--sigma-y", "0.05")
    assert rc == 0 and "error estimate: " in out and " N in (Fx, Fy)" in out
    rc, out, _ = run(capsys, "forces", "--sigma-y", "0.05", "--steps", "2", "--json")
    assert rc == 0 and json.loads(out)["err_F"] is None


@pytest.mark.parametrize("phi", ["1e-15", "-1e-15", "1e-14", "1e-300"])
@pytest.mark.parametrize("patch", ["rectangle", "ellipse"])
def test_forces_exact_theory_at_tiny_spin(capsys, phi, patch):
    extra = ["--pressure", "paraboloid"] if patch == "ellipse" else []
    rc, out, err = run(capsys, "forces", "--theory", "exact", "--patch", patch, "--phi", phi, "--sigma-y", "0.1",
                       "--json", *extra)
    assert rc == 0, err
    d = json.loads(out, parse_constant=lambda c: pytest.fail(f"non-standard JSON constant {c}"))
    rc, out0, _ = run(capsys, "forces", "--theory", "exact", "--patch", patch, "--phi", "0", "--sigma-y", "0.1",
                      "--json", *extra)
    d0 = json.loads(out0)
    assert d["Fy"] == pytest.approx(d0["Fy"], rel=1e-6) and d["Fy"] > 2000
    assert 0 < d["sliding_fraction"] < 1


@pytest.mark.parametrize("argv,msg", [
    (("--steps", "100000"), "at most 20000 steps"), (("--lines", "100000"), "at most 4000 characteristics"),
    (("--a", "1e300"), "in [1e-100, 1e+100]"), (("--b", "0"), "b (semiwidth, m) > 0"), (("--Fz", "inf"), "Fz"),
    (("--k", "nan"), "K_t finite"), (("--theory", "exact", "--phi", "1e2"), "cambering centre"),
    (("--theory", "exact", "--phi", "19.9", "--steps", "6", "--lines", "6"), "self-check 'load'"),
    (("--chi-gamma", "nan", "--theory", "exact"), "chi_gamma is finite"),
])
def test_forces_refusals_exit_2_naming_the_condition(capsys, argv, msg):
    rc, out, err = run(capsys, "forces", *argv)
    assert rc == 2 and out == "" and err.startswith("error: ") and msg in err, err
