r"""C99 reference code of the steady state with limited friction (:mod:`brushsym.solvers.friction`).

:func:`render` assembles ``brushsym_friction.h`` / ``brushsym_friction.c``: the runtime sources
``backends/c/runtime/friction_steady.h`` / ``.c`` (the characteristic grids, the march with its
return map, the quadrature and the self-checks of
:func:`brushsym.solvers.friction.check_result`), into which the closed-form building blocks are
printed by the project's C printer (:class:`brushsym.codegen.backends.c.printer.BrushsymCPrinter`)
from SymPy expressions derived here from the model:

* the pressures at a node: the shape of each built-in distribution with its peak derived by exact
  integration over the patch, :math:`q^* = F_z / \int(\text{shape})\,dA` (rectangle (55),
  ellipse (65); the parabolic law of Eq. (49) along each line :math:`y = \eta`);
* the adhesion update of the BDF2 step: the solution of
  :math:`(\mathbf I - c\chi_\psi\mathbf A_\varphi)\boldsymbol u = \boldsymbol T` with the spin tensor
  :math:`\mathbf A_\varphi` of Eq. (2b) (:func:`brushsym.symbolic.model.spin_tensor`), i.e. the
  discretised ODE (16c) in adhesion (4a);
* the deflection on the friction bound (14), :math:`\boldsymbol u = \mathbf K_t^{-1}\mu q_z\hat{\boldsymbol s}`
  (:func:`brushsym.symbolic.model.sliding_deflection`), for the anisotropic stiffness (8);
* the shear stress (7) :math:`\boldsymbol q_t = \mathbf K_t\boldsymbol u_t`
  (:func:`brushsym.symbolic.model.shear_stress`) and the moment density :math:`x q_y - y q_x`.

The return map on the bound (the closed form for an isotropic :math:`\mathbf K_t`, the bisection of
``_slide_aniso`` otherwise) and the loops are runtime C.  :func:`write` writes the two files
(all or none, :func:`brushsym.outputs.write_files`), :func:`stale` regenerates them in memory and
names those that differ on disk; :func:`compile_library` and :class:`FrictionLibrary` build and call
the library with :mod:`ctypes` (tests, benchmarks).

From C (the caller owns all memory; every function returns a ``brushsym_status`` and fills
``brushsym_error``)::

    #include "brushsym_friction.h"
    #include "brushsym_transient.h"

    size_t nd;
    brushsym_error err;
    brushsym_friction ws;
    double out[4];
    brushsym_friction_size(BRUSHSYM_EXACT, BRUSHSYM_ELLIPSE, 64, 16, &nd, &err);
    double *buf = malloc(nd * sizeof(double));
    if (brushsym_friction_init(&ws, buf, nd, BRUSHSYM_EXACT, BRUSHSYM_ELLIPSE, BRUSHSYM_PARABOLOID,
                               0.075, 0.05, 3000.0, 1.0, 4.52e7, 0.0, 4.52e7, 64, 16, &err)
        || brushsym_steady_forces(&ws, 0.05, 0.03, 3.33, 0.9, out, &err))
        fprintf(stderr, "%s\n", err.message);   /* out = Fx, Fy, Mz, sliding fraction */
    /* the same point extrapolated in the step count (n a multiple of 4):
       F(n) + (F(n) - F(n / 2)) / 3, as steady_state(..., extrapolate=True) */
    brushsym_steady_forces_extrapolated(&ws, 0.05, 0.03, 3.33, 0.9, out, &err);

    brushsym_transient st;                      /* the transient step: state in the caller's memory */
    brushsym_transient_size(BRUSHSYM_CLASSIC, BRUSHSYM_RECTANGLE, 64, 16, &nd, &err);
    double *mem = malloc(nd * sizeof(double));
    brushsym_transient_init(&st, mem, nd, BRUSHSYM_CLASSIC, BRUSHSYM_RECTANGLE, BRUSHSYM_PARABOLIC,
                            0.075, 0.05, 3000.0, 1.0, 4.52e7, 0.0, 4.52e7, 64, 16, 0.0, &err);  /* grid_spin 0 */
    brushsym_transient_step(&st, 1e-3, 0.05, 0.03, 3.33, 1.0, 3000.0, 0.075, &err);  /* ds, inputs, Fz, a */
    brushsym_transient_forces(&st, out, &err);
"""

from __future__ import annotations

import ctypes
import shutil
import subprocess
from pathlib import Path

import sympy as sp

import brushsym

from .backends.c.printer import BrushsymCPrinter
from .cbuild import STRICT_FLAGS

__all__ = ["HEADER", "SOURCE", "T_HEADER", "T_SOURCE", "FILES", "COMMAND", "MARKER", "peaks", "building_blocks",
           "normalised_shape", "render", "write", "stale", "default_outdir", "compile_library", "shared_library",
           "FrictionLibrary", "TransientC", "CError", "THEORIES", "PATCHES", "PRESSURES"]

HEADER = "brushsym_friction.h"
SOURCE = "brushsym_friction.c"
COMMAND = "brushsym codegen"
MARKER = "/* @BRUSHSYM_GENERATED_BLOCKS@ */"
MARKER_H = "/* @BRUSHSYM_COMMON_DECLARATIONS@ */"
T_HEADER = "brushsym_transient.h"
T_SOURCE = "brushsym_transient.c"
#: generated header, source, their runtime sources (with friction_common.h / .c) and what they are
FILES = ((HEADER, SOURCE, "friction_steady.h", "friction_steady.c", "C99 steady state with limited friction"),
         (T_HEADER, T_SOURCE, "transient_step.h", "transient_step.c",
          "C99 transient step with limited friction"))
RUNTIME = Path(__file__).resolve().parent / "backends" / "c" / "runtime"

THEORIES = {"classic": 0, "exact": 1}
PATCHES = {"rectangle": 0, "ellipse": 1}
PRESSURES = {"parabolic": 0, "biparabolic": 1, "paraboloid": 2}


def default_outdir() -> Path:
    """The ``numeric/`` folder of the source tree."""
    return Path(brushsym.__file__).resolve().parent.parent / "numeric"


# ---------------------------------------------------------------------------
# building blocks from the model
# ---------------------------------------------------------------------------
_x, _y, _xl = sp.symbols("x y xl", real=True)
_a, _b, _Fz = sp.symbols("a b Fz", positive=True)


def _shape(patch, pressure, x=_x, y=_y, xl=None):
    """The unnormalised pressure shape (``xl`` the half-length of the line y, Eq. (49))."""
    if pressure == "paraboloid":
        return 1 - x ** 2 / _a ** 2 - y ** 2 / _b ** 2
    xl = xl if xl is not None else (_a if patch == "rectangle" else _a * sp.sqrt(1 - y ** 2 / _b ** 2))
    s = 1 - x ** 2 / xl ** 2
    if pressure == "biparabolic":
        s = s * (1 - y ** 2 / _b ** 2)
    return s


def _integral(patch, pressure):
    """Exact integral of the shape over the patch (positive inside, zero on the boundary)."""
    t = sp.Symbol("t", real=True)
    if pressure == "paraboloid":  # x = a r cos th, y = b r sin th, dA = a b r dr dth
        r, th = sp.symbols("r theta", nonnegative=True)
        f = _shape(patch, pressure, _a * r * sp.cos(th), _b * r * sp.sin(th))
        return sp.simplify(sp.integrate(sp.integrate(sp.expand(sp.trigsimp(f)) * _a * _b * r, (r, 0, 1)),
                                        (th, 0, 2 * sp.pi)))
    xl = _a if patch == "rectangle" else _a * sp.sqrt(1 - t ** 2)
    inner = sp.integrate(_shape(patch, pressure, _x, _b * t, xl), (_x, -xl, xl))
    return sp.simplify(sp.integrate(sp.simplify(inner) * _b, (t, -1, 1)))


_PEAKS = {}
_X2, _Y2 = sp.symbols("X2 Y2", nonnegative=True)


def normalised_shape(pressure):
    r"""The shape clipped at zero as printed, in ``X2`` = :math:`(x/x_\mathscr{L})^2` (``(x/a)^2`` for the
    paraboloid) and ``Y2`` = :math:`(y/b)^2`, each difference in the order the solver evaluates it
    (``(1 - X2) - Y2``), so that the sign at the edges, where the pressure vanishes, is the solver's."""
    if pressure == "paraboloid":
        return sp.Max(0, sp.Add(sp.UnevaluatedExpr(1 - _X2), -_Y2))
    s = sp.Max(0, 1 - _X2)
    if pressure == "biparabolic":
        s = s * sp.Max(0, 1 - _Y2)
    return s


def peaks() -> dict:
    """``{(patch, pressure): q*}``: the peak of each built-in distribution, :math:`F_z` over the exact
    integral of its shape over the patch (SymPy expressions in ``a``, ``b``, ``Fz``)."""
    if not _PEAKS:
        for patch in ("rectangle", "ellipse"):
            for pressure in ("parabolic", "biparabolic", "paraboloid"):
                if (patch, pressure) == ("rectangle", "paraboloid"):
                    continue  # negative at the corners (Assumption 4.2)
                _PEAKS[(patch, pressure)] = sp.simplify(_Fz / _integral(patch, pressure))
    return dict(_PEAKS)


def _cfunc(printer, name, args, outs, doc):
    """A static C function: ``args`` (names, symbols), ``outs`` (names, expressions); one output is
    returned, several are written through pointers."""
    params = ", ".join(f"double {n}" for n, _ in args)
    lines = [f"/* {doc} */"]
    used = set().union(*(sp.sympify(e).free_symbols for _, e in outs))
    unused = [n for n, s in args if s not in used]
    if len(outs) == 1:
        lines.append(f"static double {name}({params})")
        lines.append("{")
        lines.extend(f"    (void){n};" for n in unused)
        lines.append(f"    return {printer.doprint(outs[0][1])};")
    else:
        params += ", " + ", ".join(f"double *{n}" for n, _ in outs)
        lines.append(f"static void {name}({params})")
        lines.append("{")
        lines.extend(f"    (void){n};" for n in unused)
        for n, e in outs:
            lines.append(f"    *{n} = {printer.doprint(e)};")
    lines.append("}")
    return "\n".join(lines) + "\n"


def building_blocks() -> list:
    """``(name, args, outs, doc)`` of every printed building block (SymPy expressions)."""
    from brushsym.symbolic import model

    blocks = []
    for (patch, pressure), peak in sorted(peaks().items()):
        q = peak * normalised_shape(pressure)
        args = [("X2", _X2)] + ([("Y2", _Y2)] if pressure != "parabolic" else []) + [("a", _a), ("b", _b), ("Fz", _Fz)]
        blocks.append((f"bsf_qz_{patch}_{pressure}", args, [("q", q)],
                       f"pressure q_z ({pressure}, {patch}) of X2 = (x/{'a' if pressure == 'paraboloid' else 'x_L'})^2"
                       ", "
                       f"Y2 = (y/b)^2; peak Fz / (integral of its shape over the patch) = {sp.sstr(peak)}"))
    Tx, Ty, c, chi, phi = sp.symbols("Tx Ty c chi_psi phi", real=True)
    M = sp.eye(2) - c * chi * model.spin_tensor(phi)
    u = M.LUsolve(sp.Matrix([Tx, Ty]))
    u = [sp.factor(sp.simplify(v)) for v in u]
    blocks.append(("bsf_adhesion", [("Tx", Tx), ("Ty", Ty), ("c", c), ("chi_psi", chi), ("phi", phi)],
                   [("ux", u[0]), ("uy", u[1])],
                   "adhesion update of the BDF2 step: (I - c chi_psi A_phi) u = T, A_phi of Eq. (2b)"))
    # the same update as a matrix, u = B T with B = dU/dT (U is linear in T): the same for every node
    # of a step or a characteristic, computed once there
    B = sp.Matrix(u).jacobian(sp.Matrix([Tx, Ty]))
    B = [sp.factor(sp.simplify(v)) for v in B]
    blocks.append(("bsf_adhesion_matrix", [("c", c), ("chi_psi", chi), ("phi", phi)],
                   [("b11", B[0]), ("b12", B[1]), ("b21", B[2]), ("b22", B[3])],
                   "the adhesion update of the BDF2 step as u = B T: B = (I - c chi_psi A_phi)^-1 (row major), the "
                   "Jacobian in T of the solution of (I - c chi_psi A_phi) u = T, A_phi of Eq. (2b)"))
    kxx, kxy, kyy, ux, uy, qx, qy, mq, shx, shy = sp.symbols("kxx kxy kyy ux uy qx qy mq shx shy", real=True)
    K = sp.Matrix([[kxx, kxy], [kxy, kyy]])
    qt = model.shear_stress(sp.Matrix([ux, uy]), K)
    blocks.append(("bsf_shear_stress", [("ux", ux), ("uy", uy), ("kxx", kxx), ("kxy", kxy), ("kyy", kyy)],
                   [("qx", qt[0]), ("qy", qt[1])], "shear stress q_t = K_t u_t, Eq. (7)"))
    mu1 = sp.Symbol("mu_", positive=True)
    us = model.sliding_deflection(mq / mu1, sp.Matrix([shx, shy]), K, mu=mu1)
    us = [sp.simplify(v) for v in us]
    blocks.append(("bsf_sliding_deflection", [("mq", mq), ("shx", shx), ("shy", shy), ("kxx", kxx),
                                              ("kxy", kxy), ("kyy", kyy)],
                   [("ux", us[0]), ("uy", us[1])],
                   "deflection on the friction bound u = K_t^-1 mu q_z s, Eq. (14) (mq = mu q_z)"))
    r = sp.Matrix([_x, _y, 0]).cross(sp.Matrix([qx, qy, 0]))
    blocks.append(("bsf_moment_density", [("x", _x), ("y", _y), ("qx", qx), ("qy", qy)], [("mz", r[2])],
                   "moment density (x, y) x q_t (z component)"))
    return blocks


#: building blocks the C code uses through a block derived from them, not printed themselves: the
#: adhesion update u(T) is printed as its matrix B = du/dT (u = B T, B computed once a step or a
#: characteristic; tests: B T = u and (I - c chi_psi A_phi) B = I)
DERIVATION_ONLY = frozenset({"bsf_adhesion"})


def _generated_c() -> str:
    printer = BrushsymCPrinter()
    parts = ["/* ---- printed from the model (brushsym.codegen.friction_c.building_blocks) ---- */\n",
             (RUNTIME / "minmax.c").read_text().rstrip() + "\n"]
    for name, args, outs, doc in building_blocks():
        if name not in DERIVATION_ONLY:
            parts.append(_cfunc(printer, name, args, outs, doc))
    parts.append("/* ---- end of the printed building blocks ---- */")
    return "\n".join(parts)


def _banner(what, hfile, cfile) -> str:
    lines = [f"{what} -- GENERATED FILE, DO NOT EDIT.",
             f"Generated by brushsym {brushsym.__version__} with SymPy {sp.__version__}.",
             f"Regenerate with: {COMMAND}   (check with: {COMMAND} --check)",
             "Sources: brushsym.codegen.friction_c (building blocks printed from brushsym.symbolic.model",
             "  and the pressures' peaks integrated over the patch), runtime",
             f"  brushsym/codegen/backends/c/runtime/friction_common.h, friction_common.c, {hfile}, {cfile}."]
    return "/*\n" + "".join(f" * {ln}".rstrip() + "\n" for ln in lines) + " */\n\n"


def _assemble(hname, hfile, cfile, what):
    common_h = (RUNTIME / "friction_common.h").read_text()
    common_c = (RUNTIME / "friction_common.c").read_text()
    h = (RUNTIME / hfile).read_text()
    if MARKER_H not in h or MARKER not in common_c:
        raise RuntimeError(f"{hfile} or friction_common.c lacks its marker")
    h = h.replace(MARKER_H, common_h.rstrip())
    c = common_c.replace("@BRUSHSYM_HEADER@", hname).replace(MARKER, _generated_c())
    c = c.rstrip() + "\n\n" + (RUNTIME / cfile).read_text()
    return _banner(f"{what} (header)", hfile, cfile) + h, _banner(what, hfile, cfile) + c


def render() -> dict:
    """File name -> content of ``brushsym_friction.h`` / ``.c`` and ``brushsym_transient.h`` / ``.c``."""
    out = {}
    for hname, cname, hfile, cfile, what in FILES:
        out[hname], out[cname] = _assemble(hname, hfile, cfile, what)
    return out


def stale(outdir=None, files=None) -> list:
    """Names of the generated files missing or differing in ``outdir`` (default ``numeric/``) from a
    regeneration in memory (byte for byte)."""
    outdir = Path(outdir) if outdir is not None else default_outdir()
    files = render() if files is None else files
    out = []
    for name, text in files.items():
        p = outdir / name
        if not p.is_file():
            out.append(f"{name} (missing)")
        elif p.read_bytes() != text.encode("utf-8"):
            out.append(f"{name} (differs)")
    return out


def write(outdir=None) -> list:
    """Write the files that changed into ``outdir`` (default ``numeric/``), all or none; returns
    their names."""
    from brushsym.outputs import check_dir, write_files

    outdir = check_dir(outdir if outdir is not None else default_outdir(), "the folder of the C friction code",
                       exist=False, write=True)
    files = render()
    changed = {n: t.encode("utf-8") for n, t in files.items()
               if not (Path(outdir) / n).is_file() or (Path(outdir) / n).read_bytes() != t.encode("utf-8")}
    write_files(changed, outdir)
    return sorted(changed)


# ---------------------------------------------------------------------------
# building and calling (tests, benchmarks)
# ---------------------------------------------------------------------------
def compile_library(dest_dir, *, srcdir=None, cc=None, opt="-O2", files=None, extra=()) -> Path:
    """Build ``libbrushsym_friction.so`` (the steady state and the transient step) in ``dest_dir``
    with the strict C99 flags, from the files in
    ``srcdir`` (default ``numeric/``) or from ``files`` (name -> text, written to ``dest_dir``)."""
    cc = cc or shutil.which("gcc") or shutil.which("cc")
    if not cc:
        raise RuntimeError("no C compiler (gcc or cc) found")
    dest_dir = Path(dest_dir)
    if files is not None:
        for n, t in files.items():
            (dest_dir / n).write_text(t)
        srcdir = dest_dir
    srcs = [str(Path(srcdir or default_outdir()) / name) for name in (SOURCE, T_SOURCE)]
    out = dest_dir / "libbrushsym_friction.so"
    cmd = [cc, *STRICT_FLAGS, opt, "-fPIC", "-shared", "-o", str(out), *srcs, "-lm", *extra]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stderr}")
    return out


_BUILT = {}


def shared_library(dest_dir_factory, files=None):
    """A :class:`FrictionLibrary` built once per process for the same sources (``files``, default
    :func:`render`): ``dest_dir_factory()`` gives the folder of the first build (tests share one
    strict build per session)."""
    import hashlib

    files = render() if files is None else files
    key = hashlib.sha256("\0".join(f"{n}\0{t}" for n, t in sorted(files.items())).encode()).hexdigest()
    if key not in _BUILT:
        _BUILT[key] = FrictionLibrary(compile_library(dest_dir_factory(), files=files))
    return _BUILT[key]


class _Error(ctypes.Structure):
    _fields_ = [("code", ctypes.c_int), ("index", ctypes.c_size_t), ("message", ctypes.c_char_p)]


_D = ctypes.c_double
_PD = ctypes.POINTER(ctypes.c_double)


class _Work(ctypes.Structure):
    _fields_ = ([(n, ctypes.c_int) for n in ("theory", "patch", "pressure", "n", "m")]
                + [(n, _D) for n in ("a", "b", "Fz", "mu", "kxx", "kxy", "kyy")]
                + [("iso", ctypes.c_int), ("kinv", _D * 4), ("npanel", ctypes.c_int), ("counts", ctypes.c_int * 3),
                   ("gt", _PD * 3), ("gw", _PD * 3), ("cap_lines", ctypes.c_size_t), ("lines", ctypes.c_size_t)]
                + [(n, _PD) for n in ("x", "y", "w", "qz", "h", "eta", "weta")]
                + [("have_grid", ctypes.c_int), ("phi_gamma", _D)]
                + [(n, _D) for n in ("area", "load", "qmax", "mload", "area_h", "load_h", "mload_h")])


class CError(Exception):
    """A failure of the C library: ``code``, ``index`` and the library's ``message``."""

    def __init__(self, code, index, message):
        self.code, self.index, self.message = code, index, message
        super().__init__(f"brushsym C error {code} (index {index}): {message}")


class FrictionLibrary:
    """The compiled library (``path``) called with :mod:`ctypes`."""

    def __init__(self, path):
        self.path = Path(path)
        self.lib = ctypes.CDLL(str(path))
        L = self.lib
        L.brushsym_friction_size.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_int,
                                             ctypes.POINTER(ctypes.c_size_t), ctypes.POINTER(_Error)]
        L.brushsym_friction_init.argtypes = [ctypes.POINTER(_Work), _PD, ctypes.c_size_t, ctypes.c_int,
                                             ctypes.c_int, ctypes.c_int] + [_D] * 7 \
            + [ctypes.c_int, ctypes.c_int, ctypes.POINTER(_Error)]
        L.brushsym_steady_forces.argtypes = [ctypes.POINTER(_Work), _D, _D, _D, _D, _PD, ctypes.POINTER(_Error)]
        L.brushsym_steady_forces_extrapolated.argtypes = L.brushsym_steady_forces.argtypes
        for f in (L.brushsym_friction_size, L.brushsym_friction_init, L.brushsym_steady_forces,
                  L.brushsym_steady_forces_extrapolated):
            f.restype = ctypes.c_int

    @staticmethod
    def _raise(rc, err):
        if rc:
            raise CError(rc, err.index, (err.message or b"").decode())

    def workspace(self, theory, patch, pressure="parabolic", *, a, b, Fz, mu, k, n=128, m=None):
        """A prepared workspace (an opaque tuple) for :meth:`forces`; ``k`` a number or ``(kxx, kxy, kyy)``."""
        kxx, kxy, kyy = (float(k), 0.0, float(k)) if not isinstance(k, (tuple, list)) else map(float, k)
        err = _Error()
        size = ctypes.c_size_t()
        code = lambda d, name: d.get(name, -1)  # noqa: E731 (unknown names are refused by the library)
        th, pa, pr = code(THEORIES, theory), code(PATCHES, patch), code(PRESSURES, pressure)
        mm = 0 if m is None else int(m)
        self._raise(self.lib.brushsym_friction_size(th, pa, int(n), mm, ctypes.byref(size), ctypes.byref(err)), err)
        buf = (_D * max(size.value, 1))()
        ws = _Work()
        rc = self.lib.brushsym_friction_init(ctypes.byref(ws), ctypes.cast(buf, _PD), size.value, th, pa, pr,
                                             float(a), float(b), float(Fz), float(mu), kxx, kxy, kyy, int(n), mm,
                                             ctypes.byref(err))
        self._raise(rc, err)
        return (ws, buf)

    def forces(self, work, sigma_x, sigma_y, phi, chi_gamma=1.0, extrapolate=False):
        """``(Fx, Fy, Mz, sliding_fraction)`` at one operating point (``extrapolate``:
        ``brushsym_steady_forces_extrapolated``, Richardson in the step count)."""
        ws, _buf = work
        out = (_D * 4)()
        err = _Error()
        fn = self.lib.brushsym_steady_forces_extrapolated if extrapolate else self.lib.brushsym_steady_forces
        rc = fn(ctypes.byref(ws), float(sigma_x), float(sigma_y), float(phi),
                float(chi_gamma), out, ctypes.byref(err))
        self._raise(rc, err)
        return tuple(out)

    def raw_forces(self, work, sigma_x, sigma_y, phi, chi_gamma=1.0, extrapolate=False):
        """``(status, out[4], message)`` without raising (out[] as the library left it)."""
        ws, _buf = work
        out = (_D * 4)()
        err = _Error()
        fn = self.lib.brushsym_steady_forces_extrapolated if extrapolate else self.lib.brushsym_steady_forces
        rc = fn(ctypes.byref(ws), float(sigma_x), float(sigma_y), float(phi),
                float(chi_gamma), out, ctypes.byref(err))
        return rc, tuple(out), (err.message or b"").decode()


class _TState(ctypes.Structure):
    _fields_ = ([(n, ctypes.c_int) for n in ("theory", "patch", "pressure", "n", "m")]
                + [(n, _D) for n in ("a0", "b", "Fz0", "mu", "kxx", "kxy", "kyy")]
                + [("iso", ctypes.c_int), ("kinv", _D * 4), ("nodes", ctypes.c_size_t)]
                + [(n, _PD) for n in ("x0", "y0", "w0", "q0", "rows", "ux", "uy", "px", "py", "nx", "ny", "sliding",
                                      "gt")]
                + [(n, _D) for n in ("s", "a", "Fz")]
                + [("has_prev", ctypes.c_int)]
                + [(n, _D) for n in ("a_prev", "ds_prev", "pg_prev")]
                + [("line", ctypes.c_int), ("rinv", _PD), ("qmax", _D)]
                + [("geo", _PD), ("geo_ok", ctypes.c_int), ("geo_key", _D * 9), ("geo_reused", ctypes.c_size_t)]
                + [("has_last", ctypes.c_int), ("last_key", _D * 9)]
                + [(n, _D) for n in ("gspin", "gkap", "gsign")]
                + [("row_run_nodes", ctypes.c_size_t)]
                + [(n, _PD) for n in ("rfam", "rst", "ren")]
                + [(n, _D) for n in ("ge2", "ge4")]
                + [("franges", ctypes.c_int * 5), ("glam", _D * 4)])


class TransientC:
    """The C transient state (``brushsym_transient``) of a :class:`FrictionLibrary`, through ctypes."""

    def __init__(self, flib, theory, patch, pressure="parabolic", *, a, b, Fz, mu, k, grid=(64, 16), grid_spin=0.0):
        L = flib.lib
        self.L = L
        L.brushsym_transient_size.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_int,
                                              ctypes.POINTER(ctypes.c_size_t), ctypes.POINTER(_Error)]
        L.brushsym_transient_init.argtypes = [ctypes.POINTER(_TState), _PD, ctypes.c_size_t, ctypes.c_int,
                                              ctypes.c_int, ctypes.c_int] + [_D] * 7 \
            + [ctypes.c_int, ctypes.c_int, _D, ctypes.POINTER(_Error)]
        L.brushsym_transient_set_state.argtypes = [ctypes.POINTER(_TState), _PD, _PD, _D, _D, _D,
                                                   ctypes.POINTER(_Error)]
        L.brushsym_transient_step.argtypes = [ctypes.POINTER(_TState)] + [_D] * 7 + [ctypes.POINTER(_Error)]
        L.brushsym_transient_forces.argtypes = [ctypes.POINTER(_TState), _PD, ctypes.POINTER(_Error)]
        for f in (L.brushsym_transient_size, L.brushsym_transient_init, L.brushsym_transient_set_state,
                  L.brushsym_transient_step, L.brushsym_transient_forces):
            f.restype = ctypes.c_int
        kxx, kxy, kyy = (float(k), 0.0, float(k)) if not isinstance(k, (tuple, list)) else map(float, k)
        n, m = (int(v) for v in grid)
        err = _Error()
        size = ctypes.c_size_t()
        th, pa, pr = THEORIES.get(theory, -1), PATCHES.get(patch, -1), PRESSURES.get(pressure, -1)
        FrictionLibrary._raise(L.brushsym_transient_size(th, pa, n, m, ctypes.byref(size), ctypes.byref(err)), err)
        self.buf = (_D * max(size.value, 1))()
        self.st = _TState()
        self.n, self.m = n, m
        rc = L.brushsym_transient_init(ctypes.byref(self.st), ctypes.cast(self.buf, _PD), size.value, th, pa, pr,
                                       float(a), float(b), float(Fz), float(mu), kxx, kxy, kyy, n, m,
                                       float(grid_spin), ctypes.byref(err))
        FrictionLibrary._raise(rc, err)

    def raw_step(self, ds, sigma_x, sigma_y, phi, chi_gamma=1.0, Fz=None, a=None):
        """``(status, message)`` of one step (``Fz``, ``a`` default to the state's)."""
        err = _Error()
        Fz = self.st.Fz if Fz is None else Fz
        a = self.st.a if a is None else a
        rc = self.L.brushsym_transient_step(ctypes.byref(self.st), float(ds), float(sigma_x), float(sigma_y),
                                            float(phi), float(chi_gamma), float(Fz), float(a), ctypes.byref(err))
        return rc, (err.message or b"").decode()

    def step(self, ds, sigma_x, sigma_y, phi, chi_gamma=1.0, Fz=None, a=None):
        rc, msg = self.raw_step(ds, sigma_x, sigma_y, phi, chi_gamma, Fz, a)
        if rc:
            raise CError(rc, 0, msg)

    def forces(self):
        """``(Fx, Fy, Mz, sliding_fraction)`` of the state."""
        out = (_D * 4)()
        err = _Error()
        FrictionLibrary._raise(self.L.brushsym_transient_forces(ctypes.byref(self.st), out, ctypes.byref(err)), err)
        return tuple(out)

    def field(self):
        """``(ux, uy)`` of the state, arrays ``(m, n + 1)`` (copies)."""
        import numpy as np

        N = self.st.nodes
        ux = np.ctypeslib.as_array(self.st.ux, shape=(N,)).copy().reshape(self.m, self.n + 1)
        uy = np.ctypeslib.as_array(self.st.uy, shape=(N,)).copy().reshape(self.m, self.n + 1)
        return ux, uy

    def set_state(self, ux, uy, s=0.0, a=None, Fz=None):
        import numpy as np

        ux = np.ascontiguousarray(ux, float).reshape(-1)
        uy = np.ascontiguousarray(uy, float).reshape(-1)
        err = _Error()
        rc = self.L.brushsym_transient_set_state(ctypes.byref(self.st), ux.ctypes.data_as(_PD),
                                                 uy.ctypes.data_as(_PD), float(s),
                                                 float(self.st.a if a is None else a),
                                                 float(self.st.Fz if Fz is None else Fz), ctypes.byref(err))
        FrictionLibrary._raise(rc, err)
