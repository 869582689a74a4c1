"""The figure registry (brushsym.sphinx.registry): the figures of the documentation are the
functions decorated with ``@figure``; a page naming an unregistered figure and a registered
figure that no page shows both fail the build."""

from __future__ import annotations

import re
import textwrap
from pathlib import Path

import pytest

from brushsym.sphinx import figures, registry

from support import DOCS, sphinx_build
from support import PNG_HELPER, conf

PLOTS = PNG_HELPER + '''
@figure("shown", page="index")
def shown(path):
    _png(path)
    return "validated against itself"


@figure("elsewhere", page="other")
def elsewhere(path):
    _png(path)
    return "validated against itself too"
'''

def project(tmp_path, index, other=None):
    src = tmp_path / "src"
    src.mkdir()
    (tmp_path / "registry_plots.py").write_text(PLOTS)
    (src / "conf.py").write_text(conf(tmp_path, "registry_plots"))
    toc = "\n.. toctree::\n\n   other\n" if other is not None else ""
    (src / "index.rst").write_text("Scratch\n=======\n\n" + textwrap.dedent(index) + toc)
    if other is not None:
        (src / "other.rst").write_text("Other\n=====\n\n" + textwrap.dedent(other))
    return src


def test_every_registered_figure_on_its_page_builds(tmp_path):
    src = project(tmp_path, ".. brushsym-figure:: shown\n", ".. brushsym-figure:: elsewhere\n")
    proc, _ = sphinx_build(src, tmp_path / "out")
    assert proc.returncode == 0, proc.stderr
    assert 'src="_images/elsewhere.png"' in (tmp_path / "out" / "other.html").read_text()


def test_a_registered_figure_shown_on_no_page_fails_the_build(tmp_path):
    src = project(tmp_path, ".. brushsym-figure:: shown\n")
    proc, _ = sphinx_build(src, tmp_path / "out")
    assert proc.returncode != 0
    assert "figure elsewhere (registry_plots.elsewhere) is shown on no page" in proc.stderr, proc.stderr
    assert "figure shown " not in proc.stderr


def test_a_figure_on_another_page_than_its_own_fails_the_build(tmp_path):
    src = project(tmp_path, ".. brushsym-figure:: shown\n\n.. brushsym-figure:: elsewhere\n", "Nothing.\n")
    proc, _ = sphinx_build(src, tmp_path / "out")
    assert proc.returncode != 0
    assert "figure elsewhere is registered for the page other but shown on the page index" in proc.stderr


def test_a_page_naming_an_unregistered_figure_fails_the_build(tmp_path):
    src = project(tmp_path, ".. brushsym-figure:: shown\n\n.. brushsym-figure:: nowhere\n",
                  ".. brushsym-figure:: elsewhere\n")
    proc, _ = sphinx_build(src, tmp_path / "out")
    assert proc.returncode != 0
    assert "brushsym-figure nowhere: no figure nowhere is registered" in proc.stderr, proc.stderr


# --------------------------------------------------------------------------- the registry itself
def test_a_name_registered_twice_is_refused(monkeypatch):
    monkeypatch.setattr(registry, "FIGURES", {})

    @registry.figure("twice", page="p")
    def first(path):
        return ""

    with pytest.raises(ValueError, match="figure 'twice' registered twice"):
        @registry.figure("twice", page="p")
        def second(path):
            return ""

    with pytest.raises(ValueError, match="without dots"):
        registry.figure("a.b", page="p")


def test_lookup_by_name_and_by_the_former_dotted_name(monkeypatch):
    monkeypatch.setattr(registry, "FIGURES", {})

    @registry.figure("fig_x", page="p", claims=("c.1",))
    def fig_function(path):
        return ""

    f = registry.lookup("fig_x")
    assert f.function is fig_function and f.page == "p" and f.claims == ("c.1",)
    assert registry.lookup(f"{__name__}.fig_function") is f
    with pytest.raises(KeyError):
        registry.lookup("fig_function")


def test_a_figure_module_that_cannot_be_imported_is_named():
    with pytest.raises(ImportError, match="cannot import the figure module no_such_figure_module"):
        registry.load(["no_such_figure_module"])


# --------------------------------------------------------------------------- brushsym's figures
_DIRECTIVE = re.compile(r"^\s*\.\.\s+brushsym-figure::\s*(\S+)\s*$", re.M)


def test_the_pages_show_exactly_the_registered_figures_each_on_its_page():
    on_pages = {name: page.stem for page in sorted(Path(DOCS).glob("*.rst"))
                for name in _DIRECTIVE.findall(page.read_text(encoding="utf-8"))}
    registered = {f.name: f.page for f in registry.load()}
    assert len(registered) >= 25  # the figures of the paper's parts and of the transient page
    assert on_pages == registered


def test_the_registered_claims_of_the_figures_exist():
    from brushsym.verification.claims import REGISTRY

    named = [c for f in registry.load() for c in f.claims]
    assert named
    assert all(c in REGISTRY.load().claims for c in named), named


def test_figure_names_come_from_the_registry():
    names = figures.figure_names()
    assert [n for n, *_ in names] == [f.name for f in registry.load()]
    assert ("figure_transient_spin", "brushsym.sphinx.plots.sect4_1", "figure_transient_spin",
            "sect4_1.rst") in names


def test_figure_names_refuse_a_page_missing_from_the_docs(tmp_path):
    from brushsym.errors import InputError

    (tmp_path / "sect4_1.rst").write_text("")
    with pytest.raises(InputError, match="names the page .*\\.rst"):
        figures.figure_names(tmp_path)


# --------------------------------------------------------------------------- brushsym figures DIR
def test_figures_command_writes_the_registered_figures_with_progress(tmp_path):
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "brushsym", "figures", str(tmp_path), "--only",
                          "*gough_ellipse", "figure_transient_spin"], capture_output=True, text=True,
                         timeout=1800)
    assert out.returncode == 0, out.stderr
    assert "[1/2]" in out.stdout and "[2/2]" in out.stdout and "2 of 2 figures" in out.stdout
    assert "(sect_friction.rst)" in out.stdout and "(sect4_1.rst)" in out.stdout
    for name in ("figure_friction_gough_ellipse", "figure_transient_spin"):
        assert (tmp_path / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert (tmp_path / f"{name}.txt").read_text().strip()


def _failing_figure(path):
    raise RuntimeError("deliberately broken")


def test_figures_reports_a_failing_figure_and_goes_on(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(figures, "figure_names", lambda docs=None: [
        ("broken", __name__, "_failing_figure", "p.rst")])
    failed = figures.regenerate(tmp_path / "out")
    assert failed == ["broken"]
    out = capsys.readouterr().out
    assert "FAILED (RuntimeError: deliberately broken)" in out and "0 of 1 figures" in out
