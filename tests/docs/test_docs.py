"""The Sphinx documentation: built once per session with ``-W`` (tests/conftest.py),
then its HTML is checked against the registry and the results of the claims."""

from __future__ import annotations

import html
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow  # builds the documentation
import sympy as sp

from brushsym.verification.claims import REGISTRY
from brushsym.verification.coverage import coverage
from brushsym.verification.verify import run_claims

from support import DOCS as DOCS_SRC
from support import SHORT_TIMEOUT, sphinx_build
from support import PNG_HELPER, conf

PAGES = ["index", "methods", "sect2", "sect3", "appA", "sect4_1", "sect4_2", "sect_friction",
         "appB_noncharacteristic", "appB_lemmas", "transient", "coverage", "errata", "numeric", "api"]
FIGURES = ["figure_transient_lateral_slip", "figure_transient_spin"]
EXACT_FIGURES = {"sect3": ["figure_exact_circles", "figure_exact_travelling_edge"],
                 "appA": ["figure_exact_regions", "figure_exact_steady_field", "figure_exact_forces"],
                 "appB_noncharacteristic": ["figure_noncharacteristic_boundary"]}


def page(build, name):
    return (build.outdir / f"{name}.html").read_text(encoding="utf-8")


def text_of(fragment):
    """Visible text of an HTML fragment (tags dropped, entities decoded)."""
    return html.unescape(re.sub(r"<[^>]+>", "", fragment))


def claim_fragment(build, claim_id):
    """(page, HTML of the claim's section up to the next claim or section)."""
    anchor = f'id="claim-{claim_id}"'
    for name in PAGES:
        doc = page(build, name)
        i = doc.find(anchor)
        if i >= 0:
            j = doc.find("<section", i + len(anchor))
            return name, doc[i:j if j >= 0 else len(doc)]
    raise AssertionError(f"no page has the anchor of claim {claim_id}")


@pytest.fixture(scope="module")
def results():
    return {r.id: r for r in run_claims(cache=True)}


def test_build_passes_with_warnings_as_errors(docs_build):
    assert (docs_build.outdir / "index.html").is_file()
    for name in PAGES:
        assert (docs_build.outdir / f"{name}.html").is_file(), name
    assert "build succeeded" in docs_build.output
    assert "WARNING" not in docs_build.output and "ERROR" not in docs_build.output


def test_every_claim_appears_with_its_status_and_checks(docs_build, results):
    claims = REGISTRY.select()
    assert claims
    for c in claims:
        name, frag = claim_fragment(docs_build, c.id)
        r = results[c.id]
        m = re.search(r'<span class="bs-status bs-status-claim ([\w-]+)">([^<]*)</span>', frag)
        assert m, f"{c.id}: no status on page {name}"
        assert html.unescape(m.group(2)) == r.status, (c.id, m.group(2), r.status)
        assert m.group(1) == ("bs-fail" if not r.ok else "bs-erratum" if c.erratum else "bs-pass")
        text = text_of(frag)
        assert c.title in text and c.statement in text, c.id
        for e in c.equations:
            assert f"({e})" in text, (c.id, e)
        for chk in r.checks:
            assert chk.name in text, (c.id, chk.name)
            assert getattr(chk.method, "value", chk.method) in text


def test_each_claim_is_on_the_page_of_its_section(docs_build):
    for c in REGISTRY.select():
        name, _ = claim_fragment(docs_build, c.id)
        module = c.module.rsplit(".", 1)[-1]
        assert name == {"sect2_model": "sect2", "sect3_exact": "sect3", "appA_exact_patches": "appA",
                        "appB_noncharacteristic": "appB_noncharacteristic", "sect4_2_sliding": "sect4_2",
                        "sect3_friction": "sect_friction",
                        "sect4_1_classic": "sect4_1", "appB_lemmas": "appB_lemmas"}.get(module, name), c.id


def _math_texts(frag):
    return [html.unescape(m) for m in re.findall(r'<div class="math[^"]*">(.*?)</div>', frag, re.S)]


def _strip(t):
    t = t.strip()
    for a, b in ((r"\[", r"\]"), (r"\begin{split}", r"\end{split}")):
        if t.startswith(a) and t.endswith(b):
            t = t[len(a):-len(b)].strip()
    return t


def test_steady_state_shows_the_papers_and_the_derived_equation(docs_build):
    c = REGISTRY.get("classic.steady_state")
    body = c.body()
    name, frag = claim_fragment(docs_build, c.id)
    assert name == "sect4_1"
    paper_tex = sp.latex(body.paper, mat_str="bmatrix", mat_delim="")
    derived_tex = sp.latex(body.derived, mat_str="bmatrix", mat_delim="")
    assert paper_tex != derived_tex  # the two forms differ textually: both must be shown
    i_printed = frag.replace("’", "'").find("The paper's equation, as printed (Eq. (42a))")
    assert i_printed >= 0, "the paper's equation as printed is missing"
    i_paper = frag.replace("’", "'").find("The paper's form, transcribed into SymPy")
    assert i_printed < i_paper
    i_derived = frag.find("Derived by brushsym")
    assert 0 <= i_paper < i_derived, "rubrics missing or out of order"
    maths_paper = [_strip(t) for t in _math_texts(frag[i_paper:i_derived])]
    maths_derived = [_strip(t) for t in _math_texts(frag[i_derived:])]
    assert maths_paper == [paper_tex]
    assert maths_derived and maths_derived[0] == derived_tex


def test_claim_without_closed_form_says_so(docs_build):
    _, frag = claim_fragment(docs_build, "classic.rectangle.forces")
    assert "The paper gives no closed form." in text_of(frag)


def test_coverage_lists_equations_1_to_87(docs_build):
    doc = page(docs_build, "coverage")
    found = [int(n) for n in re.findall(r'<span class="bs-eqno">\((\d+)\)</span>', doc)]
    assert found == list(range(1, 88))
    rows = coverage()
    states = re.findall(r'<span class="bs-state [\w-]+">([^<]*)</span>', doc)
    assert states == [r[4] for r in rows]
    # claims are linked to their anchors
    for n, _, claims, _, _ in rows:
        for c in claims:
            assert re.search(rf'href="(sect[\w.]*|app[\w.]*)\.html#claim-{re.escape(c.id)}"', doc), (n, c.id)
    n_claim = sum(r[4] == "claim" for r in rows)
    assert f"{n_claim} are covered by claims" in text_of(doc)


def test_figures_are_built(docs_build):
    doc = page(docs_build, "sect4_1")
    for name in FIGURES:
        png = docs_build.outdir / "_images" / f"{name}.png"
        assert png.is_file(), png
        data = png.read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000, name
        assert f'src="_images/{name}.png"' in doc
    assert text_of(doc).count("Validation (this build):") == len(FIGURES)


def test_exact_figures_are_built(docs_build):
    for name, figures in EXACT_FIGURES.items():
        doc = page(docs_build, name)
        for fig in figures:
            png = docs_build.outdir / "_images" / f"{fig}.png"
            assert png.is_file(), png
            assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
            assert f'src="_images/{fig}.png"' in doc
        text = text_of(doc)
        assert text.count("Validation (this build):") == len(figures)
        assert text.count("largest difference between closed form and independent computation") >= 1


def test_every_figure_directive_is_built_with_its_validation(docs_build):
    from brushsym.sphinx.figures import figure_names

    by_page = {}
    for name, _, _, rst in figure_names(DOCS_SRC):
        by_page.setdefault(rst[:-len(".rst")], []).append(name)
    assert len(by_page) >= 6, by_page
    for name, figures in by_page.items():
        doc = page(docs_build, name)
        for fig in figures:
            png = docs_build.outdir / "_images" / f"{fig}.png"
            assert png.is_file() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", png
            assert f'src="_images/{fig}.png"' in doc, (name, fig)
        assert text_of(doc).count("Validation (this build):") == len(figures), name


def test_sliding_figures_are_built(docs_build):
    doc = page(docs_build, "sect4_2")
    for name in ["figure_sliding_fig3", "figure_sliding_fig4", "figure_sliding_fig5",
                 "figure_sliding_hypotheses"]:
        assert f'src="_images/{name}.png"' in doc, name
    text = text_of(doc)
    assert "B at xi/(2a) =" in text and "largest difference between closed form and simulation" in text


def test_errata_and_summary_report_this_builds_results(docs_build, results):
    errata = text_of(page(docs_build, "errata"))
    erratum_claims = [c for c in REGISTRY.select() if c.erratum]
    if erratum_claims:
        for c in erratum_claims:
            assert c.erratum_text in errata
    else:
        assert "No discrepancy with the paper has been found" in errata
        assert f"{len(results)} claims were checked in this build" in errata
    index = page(docs_build, "index")
    for cid, r in results.items():
        assert f'#claim-{cid}"' in index, cid
    n_ok = sum(r.ok for r in results.values())
    assert f"{len(results)} claims, {n_ok} passed" in text_of(index)


def test_definitions_name_their_implementation(docs_build):
    text = text_of(page(docs_build, "sect2") + page(docs_build, "sect4_1") + page(docs_build, "coverage"))
    for d in REGISTRY.definitions:
        assert d.where in text, d.where


def test_api_reference_documents_the_modules(docs_build):
    doc = page(docs_build, "api")
    for mod in ["brushsym", "brushsym.symbolic.model", "brushsym.symbolic.symbols", "brushsym.verification.claims", "brushsym.verification.checks",
                "brushsym.symbolic.characteristics", "brushsym.verification.verify", "brushsym.verification.coverage", "brushsym.errors",
                "brushsym.symbolic.integrate"]:
        assert f'id="module-{mod}"' in doc, mod
    assert 'id="brushsym.symbolic.model.spin_tensor"' in doc


def test_no_page_loads_anything_from_the_network(docs_build):
    for f in docs_build.outdir.rglob("*.html"):
        if "_static" in f.parts:
            continue
        doc = f.read_text(encoding="utf-8")
        for tag, attr in re.findall(r'<(script|link|img|iframe|source|video|audio)\b[^>]*?\b(src|href)="(?:https?:)?//',
                                    doc):
            raise AssertionError(f"{f.name}: <{tag} {attr}=...> loads from the network")
        assert "cdn.jsdelivr" not in doc and "googleapis" not in doc, f.name
    mj = docs_build.outdir / "_static" / "mathjax" / "tex-chtml.js"
    assert mj.is_file()
    assert 'src="_static/mathjax/tex-chtml.js' in page(docs_build, "sect4_1")


# ---------------------------------------------------------------------------
# the extension on scratch projects (a temporary figure module, failures)
# ---------------------------------------------------------------------------
PLOTS = PNG_HELPER + '''
@figure("good", page="index")
def good(path):
    _png(path)
    return "max difference 1.0e-15 between closed form and reference"

@figure("writes_nothing", page="index")
def writes_nothing(path):
    return "claims a validation but wrote no image"

@figure("returns_nothing", page="index")
def returns_nothing(path):
    _png(path)

def not_registered(path):
    _png(path)
    return "a function of the module, but no figure"
'''


def scratch_project(tmp_path, body):
    src = tmp_path / "src"
    src.mkdir()
    (tmp_path / "scratch_plots.py").write_text(PLOTS)
    (src / "conf.py").write_text(conf(tmp_path, "scratch_plots", require_all_figures=False))
    (src / "index.rst").write_text("Scratch\n=======\n\n" + textwrap.dedent(body))
    return src


def test_figure_directive_with_a_temporary_plot_function(tmp_path):
    src = scratch_project(tmp_path, """
        .. brushsym-figure:: good

           A caption with math :math:`u_y`.
        """)
    proc, _ = sphinx_build(src, tmp_path / "out")
    assert proc.returncode == 0, proc.stderr
    doc = (tmp_path / "out" / "index.html").read_text()
    assert 'src="_images/good.png"' in doc and (tmp_path / "out" / "_images" / "good.png").is_file()
    assert "A caption with math" in doc and "max difference 1.0e-15" in doc


@pytest.mark.parametrize("name, message", [
    ("no_such_function", "no figure no_such_function is registered"),
    ("not_registered", "no figure not_registered is registered"),
    ("writes_nothing", "wrote no image"),
    ("returns_nothing", "must return a text describing the validation"),
    ("scratch_plots.no_such_function", "no figure scratch_plots.no_such_function is registered"),
])
def test_figure_directive_fails_the_build(tmp_path, name, message):
    src = scratch_project(tmp_path, f".. brushsym-figure:: {name}\n")
    proc, _ = sphinx_build(src, tmp_path / "out")
    assert proc.returncode != 0
    assert message in proc.stderr, proc.stderr


def test_figure_directive_accepts_the_former_dotted_name(tmp_path):
    src = scratch_project(tmp_path, """
        .. brushsym-figure:: scratch_plots.good

           A caption.
        """)
    proc, _ = sphinx_build(src, tmp_path / "out")
    assert proc.returncode == 0, proc.stderr
    doc = (tmp_path / "out" / "index.html").read_text()
    assert 'src="_images/good.png"' in doc and "max difference 1.0e-15" in doc


def test_figure_directive_fails_without_the_figure_module(tmp_path):
    src = scratch_project(tmp_path, ".. brushsym-figure:: good\n")
    (src / "conf.py").write_text((src / "conf.py").read_text().replace(
        '"scratch_plots"', '"scratch_plots_missing"'))
    proc, _ = sphinx_build(src, tmp_path / "out")
    assert proc.returncode != 0
    assert "cannot import the figure module scratch_plots_missing" in proc.stderr, proc.stderr


def test_a_claim_missing_from_the_pages_fails_the_build(tmp_path):
    src = scratch_project(tmp_path, ".. brushsym-section:: sect2_model\n")
    (src / "conf.py").write_text((src / "conf.py").read_text().replace(
        "brushsym_require_all_claims = False", "brushsym_require_all_claims = True"))
    proc, _ = sphinx_build(src, tmp_path / "out")
    assert proc.returncode != 0
    assert "is shown on no page" in proc.stderr and "brushsym-section:: sect4_1_classic" in proc.stderr


# ---------------------------------------------------------------------------
# the examples of docs/numeric.rst run as written
# ---------------------------------------------------------------------------
def code_blocks(rst_name, language):
    lines = (DOCS_SRC / rst_name).read_text(encoding="utf-8").splitlines()
    blocks, i = [], 0
    while i < len(lines):
        if lines[i].strip() == f".. code-block:: {language}":
            i += 1
            body = []
            while i < len(lines) and (not lines[i].strip() or lines[i].startswith("   ")):
                body.append(lines[i])
                i += 1
            blocks.append(textwrap.dedent("\n".join(body)).strip() + "\n")
        else:
            i += 1
    return blocks


def _numeric_dir():
    import importlib.util

    if importlib.util.find_spec("brushsym.numeric.brushsym_numeric") is None:
        pytest.fail("brushsym.numeric.brushsym_numeric has not been generated (brushsym codegen)")
    import brushsym.numeric

    return Path(list(brushsym.numeric.__path__)[0])


def test_python_example_of_the_numeric_page_runs():
    _numeric_dir()
    (code,) = code_blocks("numeric.rst", "python")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=SHORT_TIMEOUT)
    assert proc.returncode == 0, proc.stderr
    assert "Eq. (55)" in proc.stdout, proc.stdout


@pytest.mark.parametrize("which", [0, 1], ids=["classic_u_rectangle", "sliding_table1"])
def test_c_example_of_the_numeric_page_compiles_and_runs(tmp_path, which):
    """Each C example of docs/numeric.rst (the kernel call, the tabulated initial condition)."""
    numeric = _numeric_dir()
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.fail("no C compiler (cc) to build the C example of docs/numeric.rst")
    sources = sorted(numeric.glob("*.c"))
    assert sources, "no generated C source"
    blocks = code_blocks("numeric.rst", "c")
    assert len(blocks) == 2, "docs/numeric.rst has two C examples"
    code = blocks[which]
    (tmp_path / "example.c").write_text(code)
    exe = tmp_path / "example"
    proc = subprocess.run([cc, "-std=c99", "-O2", "-Wall", "-I", str(numeric), str(tmp_path / "example.c"),
                           *map(str, sources), "-lm", "-o", str(exe)], capture_output=True, text=True,
                          timeout=SHORT_TIMEOUT)
    assert proc.returncode == 0, proc.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, timeout=SHORT_TIMEOUT)
    assert run.returncode == 0, run.stderr
    assert run.stdout.count("u_y =") == 3, run.stdout
    if which == 1:  # the tabulated IC: as the NumPy evaluator with the IC as a function
        import numpy as np

        from brushsym.numeric import brushsym_numeric as bn
        got = [float(line.split("u_y =")[1].split()[0]) for line in run.stdout.splitlines()]
        A, K, QS = 0.075, 4.52e7, 3e5
        ref = bn.sliding_u_lateral(np.array([0.03, 0.075, 0.12]), 0.05, 0.01, A, K, 1.0, QS,
                                   lambda z: (0.5 / K * QS * z * (2 * A - z) / A ** 2,))
        ref = np.asarray(ref[0] if isinstance(ref, tuple) else ref)
        assert np.allclose(got, ref, rtol=1e-5, atol=0) and np.all(np.abs(ref) > 0), (got, ref)


SCRATCH_CLAIMS = """
import sympy as _sp
from brushsym.verification.checks import Counterexample, ExactEqual
from brushsym.verification.claims import REGISTRY, ClaimBody

REGISTRY.load()
_x = _sp.Symbol("x", real=True)


def _wrong():
    return ClaimBody(paper=_x + 1, derived=_x + 2, checks=[ExactEqual("x + 1 equals x + 2", _x + 1, _x + 2)])


def _erratum():
    return ClaimBody(paper=_sp.Eq(_x ** 2, _x), derived=None,
                     checks=[Counterexample("x^2 = x fails at x = 2", _x ** 2 - _x, {_x: 2}, [])])


for _f in (_wrong, _erratum):
    _f.__module__ = "brushsym.derivations.sect2_model"
if "scratch.wrong" not in REGISTRY.claims:
    REGISTRY.claim("scratch.wrong", equations=["98"], section="9", title="A wrong claim",
                   statement="x + 1 = x + 2.")(_wrong)
    REGISTRY.claim("scratch.erratum", equations=["99"], section="9", title="A refuted statement",
                   statement="x^2 = x for every x.", erratum=True,
                   erratum_text="The paper's x^2 = x holds only at x = 0 and x = 1.")(_erratum)
"""


def test_a_failing_claim_fails_the_build_and_is_shown_in_red(tmp_path):
    # the errata list links every erratum claim, so their pages are part of the project
    modules = ["sect2_model"] + sorted({c.module.rsplit(".", 1)[-1] for c in REGISTRY.select()
                                        if c.erratum} - {"sect2_model"})
    src = scratch_project(tmp_path, "".join(f".. brushsym-section:: {m}\n\n" for m in modules)
                          + ".. brushsym-errata::\n")
    (src / "conf.py").write_text((src / "conf.py").read_text() + SCRATCH_CLAIMS)
    proc, _ = sphinx_build(src, tmp_path / "out")
    assert proc.returncode != 0
    assert "claim scratch.wrong FAILED" in proc.stderr, proc.stderr
    # shown in red when failures are not made fatal
    (src / "conf.py").write_text((src / "conf.py").read_text() + '\nbrushsym_claim_failure = "ignore"\n')
    proc, _ = sphinx_build(src, tmp_path / "out2")
    assert proc.returncode == 0, proc.stderr
    doc = (tmp_path / "out2" / "index.html").read_text()
    assert '<section class="brushsym-claim bs-fail" id="claim-scratch.wrong">' in doc
    assert '<span class="bs-status bs-status-claim bs-fail">FAILED</span>' in doc
    # the erratum: listed with its text and its counterexample
    assert '<span class="bs-status bs-status-claim bs-erratum">refuted (erratum)</span>' in doc
    errata = text_of(doc[doc.index("record a discrepancy"):])
    assert "The paper's x^2 = x holds only at x = 0 and x = 1." in errata
    assert "x^2 = x fails at x = 2" in errata
    assert ("at x = 2: premises hold exactly (none beyond the symbols' assumptions); "
            "residual = 2 = 2.0 != 0 (decided exactly)") in errata
