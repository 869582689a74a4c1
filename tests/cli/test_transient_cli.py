"""The ``brushsym transient`` command: a CSV written by hand in, the rows s, Fx, Fy, Mz,
sliding_fraction out (CSV or JSON) equal to the Python API; bad files are refused naming the line and
the column (exit 2, a message on stderr, no traceback); output paths checked before any work."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from brushsym import cli
from brushsym.solvers import transient as tr

HAND = """s, sigma_x, sigma_y, phi, chi_gamma
0, 0, 0.05, 0, 1
0.0025, 0, 0.05, 0, 1
0.005, 0.01, 0.05, 1.5, 1

0.0075, 0.01, 0.05, 1.5, 1
0.01, 0.01, -0.02, 1.5, 1
"""


def run(capsys, *argv):
    rc = cli.main([str(a) for a in argv])
    out = capsys.readouterr()
    return rc, out.out, out.err


def _write(tmp_path, text, name="in.csv"):
    p = tmp_path / name
    p.write_text(text)
    return p


def _api(theory="classic", patch="rectangle", grid=(16, 4), **kw):
    M = tr.TransientModel(theory, patch, mu=kw.get("mu", 1.0), k=4.52e7, a=kw.get("a", 0.075), b=0.05,
                          Fz=kw.get("Fz", 3000.0), grid=grid)
    s = np.array([0, 0.0025, 0.005, 0.0075, 0.01])
    return tr.simulate(M, s, [0, 0, 0.01, 0.01, 0.01], [0.05, 0.05, 0.05, 0.05, -0.02], [0, 0, 1.5, 1.5, 1.5],
                       1.0, Fz=kw.get("Fzs"), a=kw.get("As"))


def test_csv_to_stdout_equals_the_api(capsys, tmp_path):
    rc, out, err = run(capsys, "transient", _write(tmp_path, HAND), "--grid", "16,4")
    assert rc == 0, err
    lines = out.strip().splitlines()
    assert lines[0] == "s,Fx,Fy,Mz,sliding_fraction" and len(lines) == 6
    got = np.array([[float(c) for c in ln.split(",")] for ln in lines[1:]])
    r = _api()
    assert np.array_equal(got[:, 1], r.Fx) and np.array_equal(got[:, 2], r.Fy)
    assert np.array_equal(got[:, 3], r.Mz) and np.array_equal(got[:, 4], r.sliding_fraction)
    assert got[-1, 2] != 0


def test_json_output_with_load_and_length_columns(capsys, tmp_path):
    text = "s,sigma_x,sigma_y,phi,chi_gamma,Fz,a\n" + "".join(
        f"{0.0025 * i},0.0,0.05,0.0,1.0,{3000 + 100 * i},{0.075 + 0.001 * i}\n" for i in range(5))
    out = tmp_path / "o.json"
    rc, _, err = run(capsys, "transient", _write(tmp_path, text), "--json", out, "--grid", "16,4", "--quiet",
                     "--theory", "exact")
    assert rc == 0, err
    d = json.loads(out.read_text())
    M = tr.TransientModel("exact", "rectangle", mu=1.0, k=4.52e7, a=0.075, b=0.05, Fz=3000.0, grid=(16, 4))
    r = tr.simulate(M, 0.0025 * np.arange(5), 0.0, 0.05, 0.0, 1.0, Fz=3000 + 100 * np.arange(5),
                    a=0.075 + 0.001 * np.arange(5))
    assert d["Fy"] == r.Fy.tolist() and d["Mz"] == r.Mz.tolist() and d["grid"] == [16, 4]


def test_csv_file_output(capsys, tmp_path):
    out = tmp_path / "o.csv"
    rc, stdout, err = run(capsys, "transient", _write(tmp_path, HAND), "--csv", out, "--grid", "16,4", "--quiet")
    assert rc == 0, err
    assert stdout == "" and out.read_text().startswith("s,Fx,Fy,Mz,sliding_fraction\n")


@pytest.mark.parametrize("text,msg", [
    ("s,sigma_x,sigma_y,phi\n0,0,0,0\n1,0,0,0\n", "missing chi_gamma"),
    ("s,sigma_x,sigma_y,phi,chi_gamma,speed\n0,0,0,0,1,3\n", "line 1, column 6: 'speed'"),
    ("s,sigma_x,sigma_y,phi,chi_gamma\n0,0,0,0,1\n0.1,0,__import__('os'),0,1\n", "line 3, column sigma_y"),
    ("s,sigma_x,sigma_y,phi,chi_gamma\n0,0,0,0,1\n0.1,0,nan,0,1\n", "line 3, column sigma_y: 'nan'"),
    ("s,sigma_x,sigma_y,phi,chi_gamma\n0,0,0,0,1\n0.1,0,0,0,1\n0.1,0,0,0,1\n", "line 4, column s"),
    ("s,sigma_x,sigma_y,phi,chi_gamma\n0,0,0,0,1\n0.1,0,0,0\n", "line 3: 4 cells"),
    ("s,sigma_x,sigma_y,phi,chi_gamma\n0,0,0,0,1\n", "at least two rows"),
    ("s,sigma_x,sigma_y,phi,chi_gamma,a\n0,0,0,0,1,0.07\n0.1,0,0,0,1,-1\n", "line 3, column a"),
    ("", "header"),
])
def test_bad_files_name_line_and_column(capsys, tmp_path, text, msg):
    rc, out, err = run(capsys, "transient", _write(tmp_path, text))
    assert rc == 2 and out == ""
    assert msg in err and "Traceback" not in err


def test_bad_options_and_paths(capsys, tmp_path):
    inp = _write(tmp_path, HAND)
    rc, _, err = run(capsys, "transient", inp, "--mu", "0")
    assert rc == 2 and "mu > 0" in err
    rc, _, err = run(capsys, "transient", tmp_path / "nope.csv")
    assert rc == 2 and "exists and is readable" in err
    # the output folder does not exist: refused before reading the input
    rc, _, err = run(capsys, "transient", tmp_path / "nope.csv", "--json", tmp_path / "no" / "o.json")
    assert rc == 2 and "o.json" in err and "nope.csv" not in err
    with pytest.raises(SystemExit) as e:
        cli.main(["transient", str(inp), "--grid", "15,4"])
    assert e.value.code == 2


def test_the_command_runs_in_a_fresh_process(tmp_path):
    inp = _write(tmp_path, HAND)
    p = subprocess.run([sys.executable, "-m", "brushsym", "transient", str(inp), "--grid", "16,4"],
                       capture_output=True, text=True, timeout=600, env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    assert p.stdout.splitlines()[0] == "s,Fx,Fy,Mz,sliding_fraction"


def test_grid_spin_option(capsys, tmp_path):
    """--grid-spin X builds the model with the rows along the arcs of X; auto takes the camber spin of the
    steps (chi_gamma phi, the one that occurs most often) in the exact theory where admissible and 0 elsewhere; the JSON
    reports the one used; a bad value is refused before any work."""
    text = "s,sigma_x,sigma_y,phi,chi_gamma\n" + "".join(f"{0.0025 * i},0.05,0.03,3.33,0.9\n" for i in range(9))
    p = _write(tmp_path, text)
    M = tr.TransientModel("exact", "ellipse", mu=1.0, k=4.52e7, a=0.075, b=0.05, Fz=3000.0, pressure="paraboloid",
                          grid=(16, 8), grid_spin=3.33 * 0.9)
    r = tr.simulate(M, 0.0025 * np.arange(9), 0.05, 0.03, 3.33, 0.9)
    for value in ("auto", repr(3.33 * 0.9)):
        out = tmp_path / f"o_{value}.json"
        rc, _, err = run(capsys, "transient", p, "--theory", "exact", "--patch", "ellipse", "--pressure", "paraboloid",
                         "--grid", "16,8", "--grid-spin", value, "--json", out, "--quiet")
        assert rc == 0, err
        d = json.loads(out.read_text())
        assert d["grid_spin"] == 3.33 * 0.9
        assert np.array_equal(d["Fx"], r.Fx) and np.array_equal(d["Fy"], r.Fy) and np.array_equal(d["Mz"], r.Mz)
    # the exact rectangle: auto takes the spin from 16 rows on (the four families of its rows), 0 below;
    # the forces those of the model on those rows
    Mr = tr.TransientModel("exact", "rectangle", mu=1.0, k=4.52e7, a=0.075, b=0.05, Fz=3000.0, pressure="parabolic",
                           grid=(16, 16), grid_spin=3.33 * 0.9)
    rr = tr.simulate(Mr, 0.0025 * np.arange(9), 0.05, 0.03, 3.33, 0.9)
    for rows, expect in (("8", 0.0), ("16", 3.33 * 0.9)):
        out = tmp_path / f"rect{rows}.json"
        rc, _, err = run(capsys, "transient", p, "--theory", "exact", "--grid", "16," + rows, "--grid-spin", "auto",
                         "--json", out, "--quiet")
        assert rc == 0, err
        d = json.loads(out.read_text())
        assert d["grid_spin"] == expect
        if expect:
            assert np.array_equal(d["Fx"], rr.Fx) and np.array_equal(d["Fy"], rr.Fy) and np.array_equal(d["Mz"], rr.Mz)
    rc, _, err = run(capsys, "transient", p, "--theory", "exact", "--grid", "16,8", "--grid-spin", "3")
    assert rc == 2 and "rows m >= 16" in err and "Traceback" not in err
    for bad in ("nan", "x"):
        with pytest.raises(SystemExit) as e:
            cli.main(["transient", str(p), "--grid-spin", bad])
        assert e.value.code == 2 and "--grid-spin" in capsys.readouterr().err
    rc, _, err = run(capsys, "transient", p, "--grid-spin", "3")  # classic rectangle: refused, naming why
    assert rc == 2 and "only in the exact theory" in err and "Traceback" not in err
