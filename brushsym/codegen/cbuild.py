"""Compile the generated C library and call it from Python with :mod:`ctypes`.

Used by the tests and the benchmarks; also a worked example of the C API::

    from brushsym.codegen.cbuild import compile_library, CLibrary
    lib = CLibrary(compile_library(tmpdir))
    ux, uy = lib.call("classic_u_steady_rectangle", x, y, sx, sy, phi, a, b)
    ic = lib.callback(lambda x, y: (0.0, 0.0))          # a ctypes callback
    ux, uy = lib.call("classic_u_rectangle", x, y, s, sx, sy, phi, a, b, callbacks=[ic])

Errors come back as :class:`CError` (code, index, message); an exception
raised by a Python callback makes the kernel fail (its values become NaN) and
is chained to the CError.
"""

from __future__ import annotations

import ctypes
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np

#: the flags the generated code must compile cleanly with
STRICT_FLAGS = ("-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic")


def source_dir() -> Path:
    """Folder of ``brushsym_numeric.c`` / ``.h`` (the ``brushsym.numeric`` package)."""
    import brushsym.numeric

    return Path(brushsym.numeric.__file__).resolve().parent


def compile_library(dest_dir, *, cc=None, opt="-O2", srcdir=None, extra=()) -> Path:
    """Build ``libbrushsym_numeric.so`` in ``dest_dir`` (strict C99 flags, ``-lm``)."""
    cc = cc or shutil.which("gcc") or shutil.which("cc")
    if not cc:
        raise RuntimeError("no C compiler (gcc or cc) found")
    src = Path(srcdir or source_dir()) / "brushsym_numeric.c"
    out = Path(dest_dir) / "libbrushsym_numeric.so"
    cmd = [cc, *STRICT_FLAGS, opt, "-fPIC", "-shared", "-o", str(out), str(src), "-lm", *extra]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stderr}")
    return out


def compile_snippet(code: str, dest_dir, name="snippet", *, cc=None, opt="-O2") -> ctypes.CDLL:
    """Compile a small C source (e.g. a callback) into a shared object and load it."""
    cc = cc or shutil.which("gcc") or shutil.which("cc")
    src = Path(dest_dir) / f"{name}.c"
    out = Path(dest_dir) / f"lib{name}.so"
    src.write_text(code)
    cmd = [cc, *STRICT_FLAGS, opt, "-fPIC", "-shared", "-o", str(out), str(src), "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stderr}")
    return ctypes.CDLL(str(out))


class BrushsymError(ctypes.Structure):
    _fields_ = [("code", ctypes.c_int), ("index", ctypes.c_size_t), ("message", ctypes.c_char_p)]


class CError(Exception):
    """A nonzero status of a C function."""

    def __init__(self, code, index, message, strerror=""):
        self.code, self.index, self.message = code, index, message
        super().__init__(f"[{code}: {strerror}] at index {index}: {message}")


_DP = ctypes.POINTER(ctypes.c_double)


class BrushsymTable1(ctypes.Structure):
    """``brushsym_table1``: a function of one parameter tabulated on a uniform grid."""

    _fields_ = [("x0", ctypes.c_double), ("dx", ctypes.c_double), ("n", ctypes.c_size_t),
                ("values", _DP)]


def callback_type(nparams):
    """``typedef void (*brushsym_callback<P>)(double, ..., double *out, void *ctx)``."""
    return ctypes.CFUNCTYPE(None, *([ctypes.c_double] * nparams), _DP, ctypes.c_void_p)


class CLibrary:
    """The loaded library, with the signatures of :data:`KERNELS` set."""

    def __init__(self, path, kernels=None):
        if kernels is None:
            from brushsym.numeric.brushsym_numeric import KERNELS as kernels
        self.kernels = kernels
        self.lib = ctypes.CDLL(str(path))
        self.lib.brushsym_strerror.restype = ctypes.c_char_p
        self.lib.brushsym_strerror.argtypes = [ctypes.c_int]
        self._keep = []
        for name, meta in kernels.items():
            fn = getattr(self.lib, f"brushsym_{name}")
            argtypes = [ctypes.c_size_t] + [_DP] * len(meta["args"])
            for _, nparams, _ in meta["callbacks"]:
                argtypes += [callback_type(nparams), ctypes.c_void_p]
            argtypes += [_DP] * len(meta["outputs"]) + [ctypes.POINTER(BrushsymError)]
            fn.argtypes = argtypes
            fn.restype = ctypes.c_int

    def strerror(self, code):
        return self.lib.brushsym_strerror(code).decode()

    def callback(self, fn, nparams=2, nresults=2):
        """A C callback calling the Python ``fn(*params) -> sequence of nresults floats``.

        An exception cannot propagate through the C frames (ctypes would print
        and drop it): if ``fn`` raises, or returns something that is not a
        sequence of ``nresults`` numbers, the trampoline writes NaN to every
        ``out[j]``, so the kernel fails with ``BRUSHSYM_E_CALLBACK`` (callback
        values not finite), and keeps the exception; :meth:`call` raises
        :class:`CError` from it (``raw=True``: it is ``err.callback_exception``).
        """
        errors = []

        def tramp(*args):
            *params, out, _ctx = args
            try:
                res = fn(*params)
                for j in range(nresults):
                    out[j] = res[j]
            except BaseException as exc:  # kept: call() raises from it
                errors.append(exc)
                for j in range(nresults):
                    out[j] = math.nan

        cb = callback_type(nparams)(tramp)
        cb.errors = errors  # the exceptions fn raised during the current call()
        self._keep.append(cb)
        return cb

    def table1(self, values, x0, dx):
        """``(callback, ctx)`` interpolating ``values`` given at ``x0 + i dx`` linearly in C
        (``brushsym_table1_eval``), to pass as a 1-parameter callback of :meth:`call`."""
        vals = np.ascontiguousarray(np.asarray(values, dtype=np.float64).ravel())
        tab = BrushsymTable1(float(x0), float(dx), vals.size, vals.ctypes.data_as(_DP))
        tab._values = vals  # keep the array alive with the table
        self._keep.append(tab)
        fn = ctypes.cast(self.lib.brushsym_table1_eval, callback_type(1))
        return fn, ctypes.cast(ctypes.pointer(tab), ctypes.c_void_p)

    def call(self, name, *args, callbacks=(), contexts=None, raw=False):
        """Evaluate kernel ``name`` on the broadcast arguments (flattened).

        ``callbacks``: ctypes function pointers (see :meth:`callback`, or a C
        function cast with ``ctypes.cast(lib.f, callback_type(2))``);
        ``contexts``: their ``void *ctx`` (default NULL).  Returns the tuple of
        output arrays (shape of the broadcast inputs), or raises CError (from
        the exception of a Python callback, if one raised); with ``raw=True``
        returns ``(status, error, outputs)`` instead, ``error.callback_exception``
        being that exception or None."""
        meta = self.kernels[name]
        if len(args) != len(meta["args"]):
            raise TypeError(f"{name} takes {len(meta['args'])} arguments")
        for argname, a in zip(meta["args"], args):
            if np.asarray(a).dtype.kind not in "fiu":
                raise TypeError(f"argument {argname} must be real numbers, got "
                                f"{type(a).__name__} of dtype {np.asarray(a).dtype}")
        arrays = np.broadcast_arrays(*(np.asarray(a, dtype=np.float64) for a in args))
        shape = arrays[0].shape
        flat = [np.ascontiguousarray(a.ravel()) for a in arrays]
        n = flat[0].size if flat else 0
        outs = [np.empty(n) for _ in meta["outputs"]]
        cargs = [n] + [a.ctypes.data_as(_DP) for a in flat]
        contexts = list(contexts or [None] * len(meta["callbacks"]))
        if len(callbacks) != len(meta["callbacks"]):
            raise TypeError(f"{name} takes {len(meta['callbacks'])} callbacks")
        for cb, ctx in zip(callbacks, contexts):
            cargs += [cb, ctx]
        cargs += [o.ctypes.data_as(_DP) for o in outs]
        err = BrushsymError()
        cargs.append(ctypes.byref(err))
        for cb in callbacks:
            getattr(cb, "errors", []).clear()
        rc = getattr(self.lib, f"brushsym_{name}")(*cargs)
        raised = [e for cb in callbacks for e in getattr(cb, "errors", [])]
        err.callback_exception = raised[0] if raised else None
        outs = tuple(o.reshape(shape) for o in outs)
        if raised and (not isinstance(raised[0], Exception) or rc == 0):
            raise raised[0]  # KeyboardInterrupt, SystemExit, ...
        if raw:
            return rc, err, outs
        if rc != 0:
            raise CError(rc, err.index, (err.message or b"").decode(),
                         self.strerror(rc)) from err.callback_exception
        return outs
