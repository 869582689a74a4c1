"""The layout of the code generator: the backend registry, the runtime sources read from files
(templates whose placeholders must all be filled), the cache key that follows those files, and
the rule that a backend never imports another backend's modules."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from brushsym.codegen import backends, generate, helpers, sources
from brushsym.codegen.backends.c import support as c_support
from brushsym.codegen.backends.numpy import support as np_support

BACKENDS_DIR = Path(backends.__file__).resolve().parent


def test_fill_replaces_every_placeholder():
    assert sources.fill("x = @A@ + @B_2@ * @A@", A="1.0", B_2="t") == "x = 1.0 + t * 1.0"


@pytest.mark.parametrize("values", [{"A": "1"}, {"A": "1", "B": "2", "C": "3"}, {}])
def test_fill_refuses_a_missing_or_an_unknown_placeholder(values):
    with pytest.raises(ValueError, match="placeholders"):
        sources.fill("@A@ @B@", **values)


def test_every_template_is_filled_completely():
    """No ``@NAME@`` is left in a helper's source (a template and its values agree)."""
    for name in helpers.HELPERS:
        for text in (np_support.helper_source(name), c_support.helper_source(name)):
            assert "@" not in text.replace("@brief", "").replace("@param", ""), (name, text[:200])


def test_runtime_sources_are_the_packaged_files():
    text = (BACKENDS_DIR / "c" / "runtime" / "ediv.c").read_text()
    assert c_support.helper_source("ediv").strip("\n") == text.strip("\n")
    assert "static inline double _Complex brushsym_ediv_" in text
    assert np_support.support().startswith("import collections")


def test_the_runtime_digest_follows_the_runtime_files(tmp_path, monkeypatch):
    """An edited runtime file changes the key of the cached generated files."""
    pkg = tmp_path / "fakebackend"
    (pkg / "runtime").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "runtime" / "a.c").write_text("int a;\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    before = sources.digest("fakebackend")
    (pkg / "runtime" / "a.c").write_text("int b;\n")
    assert sources.digest("fakebackend") != before
    (pkg / "runtime" / "a.c").write_text("int a;\n")
    assert sources.digest("fakebackend") == before
    (pkg / "runtime" / "b.h").write_text("\n")
    assert sources.digest("fakebackend") != before


def test_the_registry_names_every_backend_and_their_files_do_not_clash(monkeypatch):
    assert list(backends.BACKENDS) == ["numpy", "c"]

    class Twin:
        @staticmethod
        def render(kernels, header):
            return {generate.C_SOURCE: ""}

    monkeypatch.setitem(backends.BACKENDS, "twin", Twin)
    with pytest.raises(ValueError, match="written by another backend"):
        backends.render([], lambda what, style: generate.header([], what, style))


def _imports(path):
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            yield node.level, node.module or ""
        elif isinstance(node, ast.Import):
            for a in node.names:
                yield 0, a.name


def _imported_backends(path, own):
    """The other backends a module of backend ``own`` imports (absolute or relative)."""
    out = set()
    for level, mod in _imports(path):
        if level == 0 and mod.startswith("brushsym.codegen.backends."):
            name = mod.split(".")[3]
        elif level == 2 and mod:  # from ..<backend> import ...
            name = mod.split(".")[0]
        else:
            continue
        if name != own:
            out.add(name)
    return out


def test_backends_do_not_import_each_other():
    found = {}
    for name in backends.BACKENDS:
        for path in (BACKENDS_DIR / name).glob("*.py"):
            other = _imported_backends(path, name)
            if other:
                found[str(path)] = other
    assert not found, found


def test_the_import_check_sees_an_import_of_another_backend(tmp_path):
    p = tmp_path / "printer.py"
    p.write_text("from ..numpy.printer import call_lines\nfrom . import support\n")
    assert _imported_backends(p, "c") == {"numpy"}
    p.write_text("from brushsym.codegen.backends.c.printer import c_string\n")
    assert _imported_backends(p, "numpy") == {"c"}
    assert _imported_backends(p, "c") == set()


def test_old_import_paths_still_work():
    from brushsym.codegen import c_printer, numpy_printer, quadrature

    assert c_printer.render_library is backends.c.printer.render_library
    assert numpy_printer.render_module is backends.numpy.printer.render_module
    assert quadrature.render_c is backends.c.quadrature.render_c
    assert quadrature.C_CHUNK == 64
    assert helpers.SINCOS_C == c_support.helper_source("sincos")
