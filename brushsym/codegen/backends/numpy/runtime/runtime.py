import collections
import numbers

import numpy

try:
    from brushsym.errors import InputError
except ImportError:  # this file copied alone: an identical exception
    class InputError(ValueError):
        """Raised when an input violates a condition of the model or of the paper."""

        def __init__(self, condition, equation=None, detail=""):
            self.condition = condition
            self.equation = equation
            where = f", Eq. ({equation})" if equation else ""
            msg = f"condition {condition} violated{where}"
            if detail:
                msg += f": {detail}"
            super().__init__(msg)


class InputTypeError(InputError, TypeError):
    """An argument, a callback or a callback's value of the wrong kind (a string, None, a
    complex number, ...): an InputError that is also a TypeError."""


# ---------------------------------------------------------------------------
# runtime support
# ---------------------------------------------------------------------------
class _Points:
    """The points of ``parent`` (a shape, or another _Points) where ``mask`` holds."""

    __slots__ = ("parent", "mask")

    def __init__(self, parent, mask):
        self.parent = parent
        self.mask = mask


def _level_shape(at):
    return at if isinstance(at, tuple) else (int(numpy.count_nonzero(at.mask)),)


def _position(at, j):
    """Index, in the broadcast inputs, of point ``j`` (flat) of the point set ``at``."""
    while isinstance(at, _Points):
        j = int(numpy.flatnonzero(at.mask)[j])
        at = at.parent
    idx = tuple(int(i) for i in numpy.unravel_index(j, at)) if at else ()
    return idx[0] if len(idx) == 1 else idx


def _fmt(v):
    return repr(float(v))


def _first_bad(ok, at):
    shape = _level_shape(at)
    bad = ~numpy.broadcast_to(ok, shape)
    nbad = int(numpy.count_nonzero(bad))
    j = int(numpy.flatnonzero(bad)[0])
    return shape, j, nbad


def _values(shape, j, values):
    return ", ".join(f"{label} = {_fmt(numpy.broadcast_to(v, shape).flat[j])}"
                     for label, v in values)


def _is_real_number(e):
    return isinstance(e, numbers.Real) and not isinstance(e, (bool, numpy.bool_))


def _real_array(v, what):
    """``v`` as a float64 array: ``v`` must hold real numbers (int, float, or an
    object array of numbers.Real); strings, bools, complex numbers and other
    objects raise InputTypeError naming ``what``."""
    try:
        a = numpy.asarray(v)
    except (ValueError, TypeError, OverflowError) as exc:  # e.g. a ragged list
        raise InputTypeError(f"{what} real numbers (int or float)", None,
                             f"got {type(v).__name__} that is not an array of numbers ({exc})") from None
    kind = a.dtype.kind
    if kind == "O" and all(_is_real_number(e) for e in a.flat):
        kind = "f"
    if kind not in "fiu":
        got = ("complex" if kind == "c" else "boolean" if kind == "b"
               else "string" if kind in "US" else f"{a.dtype}")
        example = next(iter(a.flat), None) if kind == "O" else None
        if example is not None:
            got += f" ({type(example).__name__})"
        raise InputTypeError(f"{what} real numbers (int or float)", None,
                             f"got {type(v).__name__} of {got} values")
    try:
        return numpy.asarray(a, dtype=numpy.float64)
    except (OverflowError, ValueError, TypeError) as exc:  # an int beyond the range of a double
        raise InputError(f"{what} real numbers within the range of a double", None,
                         f"{exc}") from None


#: most points (size of the broadcast arguments) of one call: more would exhaust the memory of
#: a small machine (each point takes a few float64 temporaries); split larger grids into calls
MAX_POINTS = 2 ** 25


def _prepare(names, values):
    """Broadcast shape and float64 arrays of the arguments; each must be real and finite."""
    arrays = [_real_array(v, f"argument {name}") for name, v in zip(names, values)]
    try:
        shape = numpy.broadcast_shapes(*(a.shape for a in arrays))
    except ValueError:
        shapes = ", ".join(f"{n}: {a.shape}" for n, a in zip(names, arrays))
        raise InputError("arguments broadcastable together", None, shapes) from None
    size = 1
    for d in shape:
        size *= int(d)
    if size > MAX_POINTS:
        raise InputError(f"at most {MAX_POINTS} points in one call (memory)", None,
                         f"the arguments broadcast to shape {shape}, {size} points: split them into "
                         f"several calls")
    for name, a in zip(names, arrays):
        ok = numpy.isfinite(a)
        if not ok.all():
            shape_, j, nbad = _first_bad(ok, shape)
            raise InputError(f"{name} finite", None,
                             f"{nbad} of {max(1, int(numpy.prod(shape)))} points, the first at "
                             f"index {_position(shape, j)}: {_values(shape_, j, ((name, a),))}")
    return shape, arrays


def _callable(fn, name):
    if not callable(fn):
        raise InputTypeError(f"callback {name} callable", None, f"got {type(fn).__name__}")


def _check(ok, condition, equation, at, *values):
    """Raise InputError unless ``ok`` holds at every point."""
    if numpy.all(ok):
        return
    shape, j, nbad = _first_bad(ok, at)
    raise InputError(condition, equation,
                     f"{nbad} of {max(1, int(numpy.prod(shape)))} points, the first at index "
                     f"{_position(at, j)}: {_values(shape, j, values)}")


def _call(fn, name, text, labels, argtexts, args, at):
    """Call a callback once on the points ``at``; its results must be finite.

    The callback gets fresh copies of its arguments, so that one modifying them
    in place changes neither the kernel's arrays nor the caller's."""
    args = numpy.broadcast_arrays(*(numpy.asarray(a, dtype=numpy.float64) for a in args))
    shape = args[0].shape
    try:
        res = fn(*(numpy.array(a) for a in args))
    except Exception as exc:  # the callback is the caller's input: its failure is bad input
        raise InputError(f"callback {text} evaluable", None,
                         f"it raised {type(exc).__name__}: {exc}") from exc
    if len(labels) == 1 and not isinstance(res, (tuple, list)):
        res = (res,)  # one output: the array itself (or a sequence of one)
    try:
        res = tuple(res)
    except TypeError:
        raise InputTypeError(f"callback {text} returning a sequence of {len(labels)} arrays "
                             f"({', '.join(labels)})", None, f"got {type(res).__name__}") from None
    if len(res) != len(labels):
        raise InputTypeError(f"callback {text} returning {len(labels)} values ({', '.join(labels)})",
                             None, f"it returned {len(res)}")
    out = []
    for label, r in zip(labels, res):
        r = _real_array(r, f"the value {label} returned by the callback {text}")
        try:
            fits = numpy.broadcast_shapes(r.shape, shape) == shape
        except ValueError:  # a shape that does not broadcast with the arguments at all
            fits = False
        if not fits:
            raise InputError(f"callback {text} returning {label} of the shape of its arguments",
                             None, f"got shape {r.shape}, expected {shape}")
        out.append(r)
    for label, r in zip(labels, out):
        ok = numpy.isfinite(r)
        if not ok.all():
            lshape = _level_shape(at)
            bad = ~numpy.broadcast_to(ok, numpy.broadcast_shapes(shape, lshape))
            bad = numpy.broadcast_to(bad, lshape)
            j = int(numpy.flatnonzero(bad)[0])
            # the arguments labelled in the kernel's names (s + x), not the callback's
            vals = ((label, r),) + tuple(zip(argtexts, args))
            raise InputError(f"finite values of the callback {name}", None,
                             f"{int(numpy.count_nonzero(bad))} of {max(1, int(numpy.prod(lshape)))} "
                             f"points, the first at index {_position(at, j)}: "
                             f"{_values(lshape, j, vals)}")
    return out


#: points per block of the evaluation of a kernel without callbacks: the temporaries of a
#: block stay in the processor's cache
_CHUNK = 16384


def _chunked(fn, shape, args):
    """``fn(shape, *args)`` (the outputs, a tuple of arrays of ``shape``), evaluated on
    blocks of at most _CHUNK points of the flattened broadcast arguments (0-d arguments
    stay 0-d); elementwise, so the result is that of one evaluation on every point."""
    size = 1
    for d in shape:
        size *= d
    if size <= _CHUNK:
        return fn(shape, *args)
    flat = [a if a.ndim == 0 else numpy.broadcast_to(a, shape).reshape(-1) for a in args]
    outs = None
    for i in range(0, size, _CHUNK):
        j = min(size, i + _CHUNK)
        res = fn((j - i,), *[a if a.ndim == 0 else a[i:j] for a in flat])
        if outs is None:
            outs = [numpy.empty(size) for _ in res]
        for o, r in zip(outs, res):
            o[i:j] = r
    return tuple(o.reshape(shape) for o in outs)


def _take(mask, *values):
    """The ``values`` on the points where ``mask`` holds (scalars stay scalars)."""
    return [v if v.ndim == 0 else (v if v.shape == mask.shape else numpy.broadcast_to(v, mask.shape))[mask]
            for v in values]


def _fit(v, shape):
    """A fresh float64 array of ``shape`` holding the computed ``v``."""
    v = numpy.asarray(v, dtype=numpy.float64)
    return v if v.shape == shape and v.flags.writeable else numpy.array(numpy.broadcast_to(v, shape))


def _copy(v, shape):
    """A copy of ``v`` (an argument or a callback result) broadcast to ``shape``."""
    return numpy.array(numpy.broadcast_to(numpy.asarray(v, dtype=numpy.float64), shape))


def _finish(shape, texts, outputs, names, inputs):
    """Every output must be finite; 0-d results become scalars."""
    inputs = tuple(zip(names, inputs))
    for text, v in zip(texts, outputs):
        ok = numpy.isfinite(v)
        if not ok.all():
            _, j, nbad = _first_bad(ok, shape)
            raise InputError(text, None,
                             f"{nbad} of {max(1, int(numpy.prod(shape)))} points, the first at "
                             f"index {_position(shape, j)}: "
                             f"{_values(shape, j, (('value', v),) + tuple(inputs))}")
    return tuple(v[()] if v.ndim == 0 else v for v in outputs)
