"""Hostile input for the steady state with limited friction: brushsym.solvers.friction.steady_state and
``brushsym forces`` (in-process) with arbitrary values of every argument answer with a finite
result or refuse with InputError (exit status 2 and ``error: ...`` on the command line), within a
generous time bound per call."""

import json
import math
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from brushsym import cli
from brushsym.solvers import friction as fr
from brushsym.errors import InputError

#: per call: generous for a loaded 2-core machine (a default call takes well under a second)
TIME_BOUND = 60.0

HOSTILE_FLOATS = st.sampled_from([0.0, -0.0, 1e-300, -1e-300, 5e-324, 1e-15, 1e300, -1e300, 1.7e308,
                                  math.inf, -math.inf, math.nan, 1.0, -1.0, 0.05, 3.33, 20.0, -20.0])
REAL = st.one_of(HOSTILE_FLOATS, st.floats(allow_nan=True, allow_infinity=True, width=64),
                 st.floats(-0.5, 0.5), st.integers(-3, 3))
WEIRD = st.sampled_from(["1", "abc", None, True, 1 + 2j, [1.0, 2.0], np.array([1.0, 2.0]), np.array([[1.0]]),
                         {}, object(), b"1", np.complex128(1.0)])
ANY = st.one_of(REAL, WEIRD)


def _sizes(v):
    return st.one_of(st.sampled_from([v, 0.0, -v, 1e-300, 1e-100, 1e100, 1e300, math.nan, math.inf]),
                     st.floats(1e-3, 1.0), WEIRD)


@st.composite
def calls(draw):
    kw = dict(
        theory=draw(st.one_of(st.sampled_from(["classic", "exact"]), st.sampled_from(["Exact", "", None, 3]))),
        patch=draw(st.one_of(st.sampled_from(["rectangle", "ellipse"]), st.sampled_from(["square", None, ["x"]]))),
        sigma_x=draw(st.one_of(REAL, st.lists(st.floats(-1, 1), max_size=3), WEIRD)),
        sigma_y=draw(st.one_of(REAL, WEIRD)),
        phi=draw(st.one_of(REAL, st.floats(-25, 25), WEIRD)),
        chi_gamma=draw(st.one_of(st.floats(0, 1), REAL, WEIRD)),
        mu=draw(st.one_of(st.sampled_from([1.0, 0.8, np.inf]), REAL, WEIRD)),
        k=draw(st.one_of(st.sampled_from([4.52e7, np.diag([4.52e7, 2e7]), np.array([[4e7, 1e7], [1e7, 3e7]])]),
                         REAL, WEIRD)),
        Fz=draw(_sizes(3000.0)),
        a=draw(_sizes(0.075)),
        b=draw(_sizes(0.05)),
        pressure=draw(st.one_of(st.sampled_from(["parabolic", "biparabolic", "paraboloid"]),
                                st.sampled_from(["flat", None, 3, lambda x, y: "q", lambda x, y: 1 / 0]))),
        n=draw(st.one_of(st.sampled_from([2, 4, 8, 32, 128, 7, 0, -2, 10 ** 9, 2.5, 64.0]), WEIRD)),
        m=draw(st.one_of(st.sampled_from([None, 2, 3, 8, 16, 1, 0, 10 ** 7, 3.5]), WEIRD)),
    )
    return kw


def _finite(*arrays):
    return all(np.all(np.isfinite(np.asarray(v, float))) for v in arrays)


@settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(calls())
def test_steady_state_answers_or_refuses(kw):
    t0 = time.perf_counter()
    try:
        r = fr.steady_state(kw.pop("theory"), kw.pop("patch"), kw.pop("sigma_x"), kw.pop("sigma_y"), kw.pop("phi"),
                            kw.pop("chi_gamma"), **kw)
    except InputError as exc:
        assert str(exc).startswith("condition ")
    else:
        assert _finite(r.Fx, r.Fy, r.Mz, r.ux, r.uy, r.sliding_fraction)
        assert r.err_F is None or _finite(r.err_F, r.err_Mz)
        if math.isfinite(float(kw["mu"])):
            assert np.all(np.hypot(r.Fx, r.Fy) <= float(kw["mu"]) * float(kw["Fz"]) * (1 + 2e-3))
    assert time.perf_counter() - t0 < TIME_BOUND


def _arg(v):
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else str(v)
    return str(v)


CLI_FLOATS = st.one_of(HOSTILE_FLOATS, st.floats(-1, 1), st.sampled_from(["x", "", "1e", "0x10", "1,5"]))


@st.composite
def cli_calls(draw):
    argv = ["forces"]
    for opt, vals in (("--theory", st.sampled_from(["classic", "exact", "both"])),
                      ("--patch", st.sampled_from(["rectangle", "ellipse", "circle"])),
                      ("--pressure", st.sampled_from(["parabolic", "biparabolic", "paraboloid"])),
                      ("--sigma-x", CLI_FLOATS), ("--sigma-y", CLI_FLOATS), ("--phi", CLI_FLOATS),
                      ("--chi-gamma", CLI_FLOATS), ("--mu", CLI_FLOATS), ("--k", CLI_FLOATS),
                      ("--kyy", CLI_FLOATS), ("--kxy", CLI_FLOATS), ("--Fz", CLI_FLOATS), ("--a", CLI_FLOATS),
                      ("--b", CLI_FLOATS),
                      ("--steps", st.sampled_from(["2", "8", "64", "7", "0", "-4", "999999999", "x"])),
                      ("--lines", st.sampled_from(["2", "3", "16", "1", "99999999", "2.5"]))):
        if draw(st.booleans()):
            argv += [opt, _arg(draw(vals))]
    if draw(st.booleans()):
        argv.append("--json")
    return argv


@settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(cli_calls())
def test_cli_forces_answers_or_exits_2(argv):
    import contextlib
    import io

    out, err = io.StringIO(), io.StringIO()
    t0 = time.perf_counter()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = cli.main(argv)
        except SystemExit as exc:  # argparse: unknown choice, not a number
            rc = exc.code
    assert time.perf_counter() - t0 < TIME_BOUND
    assert rc in (0, 2), (argv, rc, err.getvalue())
    if rc == 2:
        assert "error:" in err.getvalue() and "Traceback" not in err.getvalue()
        assert out.getvalue() == ""
        return
    text = out.getvalue()
    assert "nan" not in text.lower()
    if "--json" in argv:
        d = json.loads(text, parse_constant=lambda c: pytest.fail(f"non-standard JSON constant {c}"))
        assert all(math.isfinite(d[k]) for k in ("Fx", "Fy", "Mz", "sliding_fraction"))
        assert d["err_F"] is None or math.isfinite(d["err_F"])
    else:
        assert "Fx = " in text and "error estimate" in text
