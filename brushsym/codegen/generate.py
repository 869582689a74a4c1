"""``brushsym codegen``: write (or check) the generated evaluators under ``numeric/``.

The kernel specs come from the claim registry
(:meth:`brushsym.verification.claims.Registry.kernel_specs`); each is lowered once
(:func:`brushsym.codegen.ir.lower`) and printed by both backends:

* ``numeric/brushsym_numeric.py``: NumPy functions
  (:mod:`brushsym.codegen.numpy_printer`), importable as
  ``brushsym.numeric.brushsym_numeric`` and re-exported by
  :mod:`brushsym.evaluators`;
* ``numeric/brushsym_numeric.h`` / ``.c``: a C99 library needing libm only
  (:mod:`brushsym.codegen.c_printer`);
* ``numeric/__init__.py``.

Every file starts with a do-not-edit header naming its sources (kernel, claim,
derivation module), the brushsym and SymPy versions and the command that
regenerates it.  There is no timestamp: regenerating is byte-stable, which
``brushsym codegen --check`` relies on.
"""

from __future__ import annotations

import sys
from pathlib import Path

import sympy as sp

import brushsym

from . import backends
from .ir import lower
from .quadrature import DriverKernel

COMMAND = "brushsym codegen"
PY_MODULE = backends.numpy.MODULE
C_HEADER = backends.c.HEADER
C_SOURCE = backends.c.SOURCE
INIT = "__init__.py"


def default_outdir() -> Path:
    """The ``numeric/`` folder of the source tree."""
    return Path(brushsym.__file__).resolve().parent.parent / "numeric"


_LOWERED = {}


def _spec_key(spec, module):
    """Everything lowering reads from a spec (SymPy expressions compare structurally)."""
    return (spec.name, spec.claim_id, module, spec.doc,
            tuple((a.symbol, a.name, a.doc, a.unit) for a in spec.args),
            tuple((o.name, o.expr, o.doc, o.unit) for o in spec.outputs),
            tuple((c.expr, c.text, c.equation) for c in spec.conditions),
            tuple((cb.name, tuple(cb.functions), tuple(cb.params), cb.doc) for cb in spec.callbacks),
            tuple((v.symbol, v.expr) for v in spec.values),
            None if spec.driver is None else (spec.driver.kind, spec.driver.density,
                                              tuple(spec.driver.orders)))


def spec_digest(key) -> str:
    """A digest of :func:`_spec_key` that is the same in every process: SymPy expressions are
    walked as the trees :func:`sympy.srepr` prints (each node's class and arguments, each atom
    by its ``srepr``, assumptions included), but a subexpression shared in the expression graph
    is digested once, so that the work grows with the graph, not with the printed tree (the
    printed keys of the exact kernels run to megabytes)."""
    import hashlib

    memo = {}

    def dig(obj) -> bytes:
        if isinstance(obj, sp.Basic):
            oid = id(obj)
            hit = memo.get(oid)
            if hit is not None:
                return hit[0]
            if not obj.args:
                text = b"A" + sp.srepr(obj).encode()
            else:
                func = obj.func
                name = f"{getattr(func, '__module__', '')}.{getattr(func, '__name__', repr(func))}"
                text = b"N" + name.encode() + b"(" + b",".join(dig(a) for a in obj.args) + b")"
            d = hashlib.sha256(text).digest()
            memo[oid] = (d, obj)  # the object is kept so that its id is not reused meanwhile
            return d
        if isinstance(obj, (tuple, list)):
            return hashlib.sha256(b"T" + type(obj).__name__.encode() + b"("
                                  + b",".join(dig(a) for a in obj) + b")").digest()
        if obj is None or isinstance(obj, (str, int, float, bool)):
            return hashlib.sha256(b"P" + repr(obj).encode()).digest()
        return hashlib.sha256(b"S" + sp.srepr(obj).encode()).digest()  # a matrix, say

    return dig(key).hex()


def lowering_deps() -> str:
    """Digest of what lowering a spec depends on besides the spec itself: the sources of
    :mod:`brushsym.codegen.ir` and of the brushsym modules it imports, and the package versions
    (:func:`brushsym.verification.cache.deps_digest`)."""
    from brushsym.verification import cache as disk

    return disk.deps_digest("brushsym.codegen.ir")


def load_kernels(specs=None, cache=True):
    """Lowered kernels of the registry (or of ``specs``), in name order; a quadrature driver
    (a spec with a ``driver``) is a :class:`~brushsym.codegen.quadrature.DriverKernel`.

    Lowering a large kernel takes seconds (:func:`sympy.cse`), so a kernel lowered once in
    the process is reused for an equal spec (same name, arguments, expressions, conditions,
    callbacks and values), and kept in the disk cache (:mod:`brushsym.verification.cache`), read back by
    later processes: the entry's key is the whole spec (:func:`_spec_key`, digested by
    :func:`spec_digest`) and its dependency digest that of the lowering code
    (:func:`lowering_deps`), so that a changed derivation (a changed spec) or a changed
    lowering misses; ``cache=False`` lowers afresh.  The printers always run: ``codegen
    --check`` compares the files they print with those on disk, byte for byte."""
    from brushsym.verification import cache as disk
    from brushsym.verification.claims import REGISTRY

    if specs is None:
        specs = REGISTRY.kernel_specs()
    out = []
    for spec in specs:
        module = None
        if spec.claim_id and spec.claim_id in REGISTRY.claims:
            module = REGISTRY.claims[spec.claim_id].module
        key = _spec_key(spec, module) if cache else None
        if spec.driver is not None:  # a quadrature of another kernel: nothing to lower
            kernel = _LOWERED.get(key) if cache else None
            if kernel is None:
                kernel = DriverKernel(spec, spec.name, spec.claim_id, module)
            if cache:
                _LOWERED[key] = kernel
            out.append(kernel)
            continue
        kernel = _LOWERED.get(key) if cache else None
        if kernel is None:
            if cache and disk.cache_dir() is not None:
                kernel = disk.get_or_compute("kernels", spec_digest(key),
                                             lambda: lower(spec, module=module),
                                             deps=lowering_deps())
            else:
                kernel = lower(spec, module=module)
        if cache:
            _LOWERED[key] = kernel
        out.append(kernel)
    return out


def _header_lines(kernels, what):
    lines = [f"{what} -- GENERATED FILE, DO NOT EDIT.",
             f"Generated by brushsym {brushsym.__version__} with SymPy {sp.__version__}.",
             f"Regenerate with: {COMMAND}   (check with: {COMMAND} --check)",
             "Sources (kernel: claim, derivation module):"]
    for k in kernels:
        lines.append(f"  {k.name}: {k.claim_id} ({k.module})")
    return lines


def header(kernels, what, style):
    """The do-not-edit header as comment lines (``style``: ``"py"`` or ``"c"``)."""
    lines = _header_lines(kernels, what)
    if style == "py":
        return "".join(f"# {ln}".rstrip() + "\n" for ln in lines)
    body = "".join(f" * {ln}".rstrip() + "\n" for ln in lines)
    return "/*\n" + body + " */\n"


def render_all(kernels=None) -> dict:
    """File name -> content of every generated file."""
    if kernels is None:
        kernels = load_kernels()
    files = {}
    files[INIT] = (header(kernels, "brushsym.numeric package", "py")
                   + '"""Generated evaluators of brushsym: the functions of the NumPy module\n'
                     ':mod:`brushsym.numeric.brushsym_numeric`, re-exported here\n'
                     '(``from brushsym import numeric; numeric.classic_u_rectangle(...)``),\n'
                     'and the C99 library ``brushsym_numeric.h`` / ``brushsym_numeric.c``.\n'
                     '"""\n\n'
                     'from .brushsym_numeric import *  # noqa: F401,F403\n'
                     'from .brushsym_numeric import __all__  # noqa: F401\n')
    files.update(backends.render(kernels, lambda what, style: header(kernels, what, style)))
    return files


def _decode_files(d):
    if not isinstance(d, dict) or not all(isinstance(k, str) and isinstance(v, str)
                                          for k, v in d.items()):
        raise ValueError("not a set of generated files")
    return dict(d)


def render_cached(kernels) -> dict:
    """:func:`render_all` of ``kernels``, kept in the disk cache (:mod:`brushsym.verification.cache`, as
    authenticated JSON): printing every kernel takes most of ``codegen --check``.  The entry
    is keyed on the digest of each kernel's spec (:func:`spec_digest`; a changed derivation is
    a changed spec), on the lowering code (:func:`lowering_deps`) and on the sources of this
    module and of the printers it imports, transitively, with the package versions, and on the
    backends' runtime files, so that a stale kernel, a changed printer or runtime source prints
    afresh.  The texts it returns are compared byte for
    byte with the files on disk (:func:`compare`): a hand edit of ``numeric/`` never passes."""
    import hashlib

    from brushsym.verification import cache as disk

    if disk.cache_dir() is None:
        return render_all(kernels)
    h = hashlib.sha256(b"render-2\0" + lowering_deps().encode() + b"\0"
                       + backends.runtime_digest().encode() + b"\0")
    for k in kernels:
        h.update(spec_digest(_spec_key(k.spec, k.module)).encode() + b"\0")
    return disk.get_or_compute("generated-files", h.hexdigest(), lambda: render_all(kernels),
                               valid=lambda v: isinstance(v, dict) and bool(v),
                               encode=dict, decode=_decode_files,
                               deps=disk.deps_digest(__name__))


def render_solvers(cached: bool = False) -> dict:
    """The C reference code of the solvers (:mod:`brushsym.codegen.friction_c`: the steady state
    with limited friction and the transient step), file name -> text; with ``cached``, kept in the
    disk cache keyed on the sources of that module (transitively: the model whose expressions
    it prints) and on its runtime C files."""
    import hashlib

    from brushsym.verification import cache as disk

    from . import friction_c

    if not cached or disk.cache_dir() is None:
        return friction_c.render()
    h = hashlib.sha256(b"solvers-1\0")
    for f in sorted(friction_c.RUNTIME.iterdir()):
        if f.is_file():
            h.update(f.name.encode() + b"\0" + f.read_bytes() + b"\0")
    return disk.get_or_compute("generated-solver-files", h.hexdigest(), friction_c.render,
                               valid=lambda v: isinstance(v, dict) and bool(v),
                               encode=dict, decode=_decode_files,
                               deps=disk.deps_digest(friction_c.__name__))


def compare(files: dict, outdir) -> list:
    """Names of the files that are missing or differ in ``outdir``."""
    outdir = Path(outdir)
    stale = []
    for name, text in files.items():
        p = outdir / name
        if not p.is_file():
            stale.append(f"{name} (missing)")
        elif p.read_bytes() != text.encode("utf-8"):
            stale.append(f"{name} (differs)")
    return stale


def write(files: dict, outdir) -> list:
    """Write the files that changed, all or none (:func:`brushsym.outputs.write_files`: each
    to a temporary file in ``outdir``, then renamed; a failure midway leaves the old files);
    returns the names of those that changed."""
    from brushsym.outputs import write_files

    outdir = Path(outdir)
    changed = {}
    for name, text in files.items():
        p = outdir / name
        data = text.encode("utf-8")
        if not p.is_file() or p.read_bytes() != data:
            changed[name] = data
    write_files(changed, outdir)
    return list(changed)


def unverified(kernels) -> list:
    """``(kernel, claim, status)`` for every kernel whose claim does not pass
    ``brushsym verify``: code is generated only from verified expressions."""
    from brushsym.verification.claims import REGISTRY
    from brushsym.verification.verify import result_for

    bad = []
    for k in kernels:
        if k.claim_id not in REGISTRY.claims:
            bad.append((k.name, k.claim_id, "no such claim"))
            continue
        r = result_for(k.claim_id)
        if not r.ok:
            bad.append((k.name, k.claim_id, r.status))
    return bad


def main(check: bool = False, outdir: str | None = None, kernels=None) -> int:
    """Generate (or with ``check`` compare) the files in ``outdir``; exit code.

    Generation first runs the claims the kernels come from and refuses to
    write anything if one of them fails.  ``outdir`` is checked first
    (:func:`brushsym.outputs.check_dir`: an existing folder for ``check``, a writable or
    creatable one otherwise; :class:`~brushsym.errors.InputError` if not), before the
    minutes of lowering and verifying."""
    from brushsym.outputs import check_dir

    if outdir is None:
        outdir = default_outdir()
    outdir = check_dir(outdir, "the folder of codegen --check" if check else "codegen --outdir",
                       exist=bool(check), write=not check)
    kernels = load_kernels() if kernels is None else kernels
    if not check:
        bad = unverified(kernels)
        if bad:
            print("refusing to generate code from unverified claims:", file=sys.stderr)
            for name, cid, status in bad:
                print(f"  kernel {name}: claim {cid}: {status}", file=sys.stderr)
            return 1
    files = render_cached(kernels) if check else render_all(kernels)
    files.update(render_solvers(cached=check))
    if check:
        stale = compare(files, outdir)
        if stale:
            print(f"{len(stale)} generated file(s) in {outdir} are stale; run `{COMMAND}`:",
                  file=sys.stderr)
            for s in stale:
                print(f"  {s}", file=sys.stderr)
            return 1
        print(f"{len(files)} generated files in {outdir} are up to date "
              f"({len(kernels)} kernels)")
        return 0
    changed = write(files, outdir)
    print(f"{len(kernels)} kernels -> {len(files)} files in {outdir} "
          f"({len(changed)} written, {len(files) - len(changed)} unchanged)")
    for name in changed:
        print(f"  wrote {name}")
    return 0
