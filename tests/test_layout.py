"""The dependency rules of the layout: the library never imports the content; the tests are
by level and no test module imports another.

The content (the package ``brushsym.derivations``, folder ``derivations/``) registers itself
into the library through the entry point group ``brushsym.content``; no module of the folder
``brushsym/`` may import it, by an ``import`` statement (absolute or relative) or by
``importlib.import_module`` / ``__import__`` of a literal name.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from brushsym.verification import claims

LIBRARY = Path(__file__).resolve().parents[1] / "brushsym"
CONTENT = ("brushsym.derivations", "derivations")


def _is_content(name: str) -> bool:
    return any(name == c or name.startswith(c + ".") for c in CONTENT)


def _module_name(path: Path, root: Path) -> str:
    rel = path.relative_to(root.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def content_imports(path: Path, root: Path = LIBRARY) -> list[str]:
    """``"line: what"`` for every import of the content in the source file ``path`` (a module
    of the package folder ``root``)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    name = _module_name(path, root)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = []
    for node in ast.walk(tree):
        targets = []
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            targets = [mod] + [f"{mod}.{a.name}" for a in node.names]
        elif isinstance(node, ast.Call):
            fn = node.func
            called = fn.attr if isinstance(fn, ast.Attribute) else getattr(fn, "id", "")
            if called in ("import_module", "__import__") and node.args \
                    and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str):
                targets = [node.args[0].value]
        hits = [t for t in targets if _is_content(t)]
        if hits:
            found.append(f"{node.lineno}: {hits[0]}")
    return found


def library_modules(root: Path = LIBRARY) -> list[Path]:
    return sorted(p for p in root.rglob("*.py") if "__pycache__" not in p.parts)


def test_the_library_never_imports_the_content():
    modules = library_modules()
    assert len(modules) > 40  # the scan sees the whole library
    bad = {str(p.relative_to(LIBRARY.parent)): hits for p in modules if (hits := content_imports(p))}
    assert not bad, f"modules of brushsym/ importing the content: {bad}"


@pytest.mark.parametrize("source", [
    "import brushsym.derivations.sect4_2_sliding\n",
    "from brushsym.derivations import sect4_2_sliding\n",
    "from brushsym import derivations\n",
    "import derivations\n",
    "def f():\n    from ...derivations.sect4_2_sliding import closed_form_numpy\n",
    "def f():\n    from ... import derivations\n",
    "import importlib\nm = importlib.import_module('brushsym.derivations.appB_lemmas')\n",
    "m = __import__('brushsym.derivations')\n",
])
def test_the_scan_catches_an_import_of_the_content(tmp_path, source):
    root = tmp_path / "brushsym"
    (root / "sphinx" / "plots").mkdir(parents=True)
    for d in (root, root / "sphinx", root / "sphinx" / "plots"):
        (d / "__init__.py").write_text("")
    f = root / "sphinx" / "plots" / "bad.py"
    f.write_text(source)
    assert content_imports(f, root), source
    assert f in library_modules(root)


@pytest.mark.parametrize("source", [
    "from ..verification.claims import REGISTRY\n",
    "from . import derivations_of_mine\n",  # a module of the library with a similar name
    "import importlib\nm = importlib.import_module('brushsym.numeric')\n",
])
def test_the_scan_passes_imports_of_the_library(tmp_path, source):
    root = tmp_path / "brushsym"
    (root / "sphinx").mkdir(parents=True)
    f = root / "sphinx" / "ok.py"
    f.write_text(source)
    assert content_imports(f, root) == []


def test_the_content_is_registered_by_its_entry_point():
    assert claims.content_packages() == ["brushsym.derivations"]


def test_no_registered_content_is_a_clear_error(monkeypatch):
    import importlib.metadata

    monkeypatch.setattr(importlib.metadata, "entry_points", lambda group=None: [])
    registry = claims.Registry()
    with pytest.raises(claims.NoContentError, match="no content package is registered.*brushsym.content"):
        registry.load()
    assert not registry.claims


def test_the_cache_covers_the_registered_content():
    from brushsym.verification import cache

    assert cache._root_packages() == ("brushsym", *claims.content_packages(), "brushsym.numeric")
    content = cache._roots()[1]
    assert (content / "sect4_2_sliding.py").is_file()
    deps = cache.module_deps("brushsym.derivations.sect4_2_sliding")
    assert content / "sect4_2_sliding.py" in deps


# ---------------------------------------------------------------------------
# the tests: by level, no test module importing another
# ---------------------------------------------------------------------------
TESTS = Path(__file__).resolve().parent
LEVELS = ("symbolic", "verification", "codegen", "solvers", "docs", "cli")


def test_imports(path: Path) -> list[str]:
    """``"line: module"`` for every import in ``path`` of a test module or of ``conftest`` (the
    shared helpers are imported from ``support``)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    found = []
    for node in ast.walk(tree):
        names = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and not node.level:
            names = [node.module or ""]
        for n in names:
            head = n.split(".")[0]
            if head.startswith("test_") or head in ("conftest", "tests"):
                found.append(f"{node.lineno}: {n}")
    return found


test_imports.__test__ = False  # a helper, not a test


def test_no_test_module_imports_another():
    modules = sorted(TESTS.rglob("test_*.py"))
    assert len(modules) > 30
    bad = {str(p.relative_to(TESTS)): test_imports(p) for p in modules}
    assert {k: v for k, v in bad.items() if v} == {}


@pytest.mark.parametrize("source", ["from test_codegen import sample\n", "import conftest\n",
                                    "def f():\n    from tests.support import ROOT\n"])
def test_the_test_scan_catches_an_import_of_a_test_module(tmp_path, source):
    f = tmp_path / "test_x.py"
    f.write_text(source)
    assert test_imports(f)
    f.write_text("from support import ROOT\nimport numpy\n")
    assert test_imports(f) == []


def test_the_tests_are_organised_by_level():
    """Every test module lives in the folder of its level (this module, of the whole layout,
    excepted)."""
    stray = [p.name for p in TESTS.glob("test_*.py") if p.name != Path(__file__).name]
    assert stray == []
    for level in LEVELS:
        assert list((TESTS / level).glob("test_*.py")), level
    others = {p.parent.name for p in TESTS.rglob("test_*.py")} - set(LEVELS) - {TESTS.name}
    assert others == set()
