"""The generated NumPy evaluators under hostile input: every call returns finite float64
arrays of the broadcast shape or raises InputError naming the condition, never another
exception, NaN or a hang."""

from __future__ import annotations

import math
import signal

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from brushsym.errors import InputError
from brushsym.numeric import brushsym_numeric as bn

#: a generous bound per call (a loaded machine): only a hang exceeds it
CALL_SECONDS = 120

NAMES = sorted(bn.KERNELS)

#: plausible ranges of the arguments by name (so that many calls pass the checks and compute)
RANGES = {"x": (-0.1, 0.1), "y": (-0.06, 0.06), "s": (0.0, 0.5), "sigma_x": (-1.0, 1.0),
          "sigma_y": (-1.0, 1.0), "phi": (-20.0, 20.0), "chi_gamma": (0.0, 1.0), "k": (1e6, 1e8),
          "a": (0.02, 0.2), "b": (0.01, 0.1), "xi": (0.0, 0.3), "mu": (0.2, 1.5),
          "qz_star": (1e4, 1e6), "nu": (-1.0, 1.0), "tau": (-1.0, 1.0)}

HOSTILE = [math.nan, math.inf, -math.inf, 0.0, -0.0, -1.0, 1e308, -1e308, 5e-324, 1e-300, "0.1", b"1",
           None, 1 + 2j, True, np.bool_(False), np.array([0.1, None], dtype=object), [[0.1], [0.2, 0.3]],
           10 ** 400, np.zeros((2, 3)), np.zeros((7,)), np.array([], dtype=float), object(),
           np.array([0.1, 0.2], dtype=np.complex128), np.array(["a", "b"]), np.float32(0.05),
           np.array(0.05), np.full((1, 2), 0.05)]


def _plausible(name):
    lo, hi = RANGES.get(name, (-1.0, 1.0))
    scalar = st.floats(lo, hi, allow_nan=False, allow_infinity=False)
    shapes = st.sampled_from([(), (3,), (2, 1), (1, 3)])
    return st.one_of(scalar, shapes.flatmap(
        lambda shp: st.lists(scalar, min_size=int(np.prod(shp)), max_size=int(np.prod(shp))).map(
            lambda v: np.array(v, dtype=float).reshape(shp))))


def _argument(name):
    return st.one_of(_plausible(name), _plausible(name), st.sampled_from(HOSTILE))


def _good_callback(nres):
    if nres == 1:
        return lambda *p: 0.0 * np.asarray(p[0])
    return lambda *p: tuple(0.0 * np.asarray(p[0]) for _ in range(nres))


def _raises(*p):
    raise RuntimeError("callback failed")


BAD_CALLBACKS = [
    None, "lambda x: 0", 3.0, _raises,
    lambda *p: "0.0", lambda *p: None, lambda *p: (np.nan * np.asarray(p[0]),) * 2,
    lambda *p: np.full(np.shape(p[0]), np.nan), lambda *p: (1j * np.asarray(p[0]),) * 2,
    lambda *p: (np.zeros(11), np.zeros(11)), lambda *p: (0.0 * np.asarray(p[0]),) * 3,
    lambda *p: np.zeros(np.shape(p[0]) + (2,)), lambda *p: (np.inf,) * 2,
    lambda *p: (1.0 + 0.0 * np.asarray(p[0]),) * 2,  # not vanishing on the leading edge / inadmissible
]


@st.composite
def calls(draw):
    name = draw(st.sampled_from(NAMES))
    meta = bn.KERNELS[name]
    args = [draw(_argument(a)) for a in meta["args"]]
    cbs = []
    for _cname, _npar, nres in meta["callbacks"]:
        cbs.append(draw(st.one_of(st.just(_good_callback(nres)), st.sampled_from(BAD_CALLBACKS))))
    return name, args, cbs


class _Hang(Exception):
    pass


def _alarm(signum, frame):
    raise _Hang(f"a call took more than {CALL_SECONDS} s")


@settings(max_examples=250, deadline=None, suppress_health_check=[HealthCheck.too_slow],
          derandomize=True)
@given(call=calls())
def test_generated_numpy_evaluators_answer_or_raise_input_error(call):
    name, args, cbs = call
    fn = getattr(bn, name)
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(CALL_SECONDS)
    try:
        with np.errstate(all="ignore"):  # an overflow must end as an InputError or a finite value
            res = fn(*args, *cbs)
    except InputError as exc:
        assert "violated" in str(exc) and exc.condition
        return
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    outs = list(res)
    assert len(outs) == len(bn.KERNELS[name]["outputs"])
    shapes = [np.shape(a) for a in args]
    shape = np.broadcast_shapes(*shapes)
    for o in outs:
        o = np.asarray(o)
        assert o.dtype == np.float64 and o.shape == shape and np.all(np.isfinite(o)), (name, o)


def test_too_many_points_are_refused_before_work():
    big = np.broadcast_to(np.float64(0.0), (bn.MAX_POINTS + 1,))
    with pytest.raises(InputError, match=f"at most {bn.MAX_POINTS} points"):
        bn.classic_u_steady_rectangle(big, 0.0, 0.1, 0.0, 0.0, 0.075, 0.05)
    quad = np.broadcast_to(np.float64(0.1), (bn.MAX_POINTS // 100,))
    with pytest.raises(InputError, match="operating points in one call"):
        bn.exact_forces_rectangle(quad, 0.0, 1.0, 0.5, 4.52e7, 0.075, 0.05)


@pytest.mark.parametrize("bad, match", [
    ("0.1", "real numbers"), (None, "real numbers"), (1 + 2j, "real numbers"),
    ([[0.1], [0.2, 0.3]], "not an array of numbers"), (10 ** 400, "range of a double"),
    (math.nan, "finite"), (math.inf, "finite"), (np.ones((2, 2)), "broadcastable"),
])
def test_each_hostile_class_names_its_condition(bad, match):
    with pytest.raises(InputError, match=match):
        bn.classic_u_steady_rectangle(np.zeros(3), 0.0, 0.1, 0.0, 0.0, bad, 0.05)
