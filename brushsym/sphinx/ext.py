"""Sphinx extension rendering brushsym's claims, checks and figures.

Every directive computes what it shows during the documentation build: the
claims are run (:func:`brushsym.verification.verify.result_for`) in the process that reads
the page, so a page always shows the status of the code it documents.

Directives
----------
``.. brushsym-section:: MODULE``
    The docstring of ``brushsym.derivations.MODULE`` (without its summary
    line; option ``:no-docstring:`` omits it), then every claim of that
    module: title and equations, statement, the paper's form, the form derived
    by brushsym, the derivation steps and the table of checks with their
    status.  Each claim gets the HTML anchor ``claim-<id>`` (also a
    ``:ref:`` label).
``.. brushsym-coverage::``
    The equations (1)–(87) of the paper with what covers them.
``.. brushsym-errata::``
    The claims recording a discrepancy with the paper, with their evidence.
``.. brushsym-definitions::``
    The numbered equations that define quantities (option ``:sections:``,
    a space-separated list of section prefixes, restricts the table).
``.. brushsym-figure:: NAME``
    Calls ``brushsym.sphinx.plots.sect4_1.NAME(path)`` (the module is the config value
    ``brushsym_plots_module``), which writes a PNG and returns a text
    describing its validation; shows the image, the caption (the directive's
    content) and that text.  A dotted ``NAME`` such as
    ``brushsym.sphinx.plots.sect3_exact.figure_exact_circles`` names the module itself
    (everything before the last dot).  A missing module or function fails the
    build.
``.. brushsym-verification-summary::``
    Every claim with its status, method and time in this build (no build
    date: rebuilding the same sources gives the same page but for the
    measured durations).
``.. brushsym-kernels::``
    The generated evaluators registered next to the claims, each with the
    status in this build of the claim it is generated from.
``.. brushsym-numeric-api::``
    Autodoc of ``brushsym.numeric.brushsym_numeric`` and the generated C
    headers, when they have been generated.  The committed files are compared
    with what ``brushsym codegen`` would write now
    (:func:`brushsym.codegen.generate.render_all`): stale or missing files are
    named in a build warning (fatal with ``-W``) and on the page.

Configuration
-------------
``brushsym_plots_module`` (default ``"brushsym.sphinx.plots.sect4_1"``)
    Module holding the figure functions.
``brushsym_claim_failure`` (``"warning"`` or ``"ignore"``, default ``"warning"``)
    Whether a failing claim emits a build warning (fatal with ``-W``); the
    page shows the failure in red either way.
``brushsym_require_all_claims`` (default ``True``)
    Warn about registered claims that no ``brushsym-section`` shows.
"""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import os
from pathlib import Path

from docutils import nodes
from docutils.parsers.rst import directives
from docutils.statemachine import StringList
from sphinx import addnodes
from sphinx.errors import SphinxError
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective
from sphinx.util.nodes import nested_parse_with_titles

from ..verification.display import display as _display, latex_blocks, tex  # noqa: F401

logger = logging.getLogger(__name__)

#: CSS classes of the statuses (docs/_static/brushsym.css styles them)
PASS, FAIL, ERRATUM = "bs-pass", "bs-fail", "bs-erratum"

DERIVATIONS = "brushsym.derivations"


class BrushsymDocsError(SphinxError):
    """A brushsym directive cannot produce what the page asks for."""

    category = "brushsym documentation error"


def fail(message, location=None, cause=None):
    """Stop the build: log ``message`` where it happened, then raise (the build fails with or
    without ``-W``)."""
    logger.error(message, location=location, type="brushsym", subtype="fatal")
    raise BrushsymDocsError(message) from cause


# ---------------------------------------------------------------------------
# LaTeX
# ---------------------------------------------------------------------------
def _math(blocks, docname) -> list[nodes.Node]:
    return [nodes.math_block(t, t, nowrap=False, number=None, label=None, docname=docname)
            for t in blocks]


def math_nodes(obj, docname) -> list[nodes.Node]:
    return [nodes.math_block(t, t, nowrap=False, number=None, label=None, docname=docname)
            for t in latex_blocks(obj)]


# ---------------------------------------------------------------------------
# small node helpers
# ---------------------------------------------------------------------------
def _cell(content) -> nodes.entry:
    entry = nodes.entry()
    if content is None:
        content = ""
    if isinstance(content, str):
        entry += nodes.paragraph(text=content)
    elif isinstance(content, nodes.Node) and not isinstance(content, nodes.Inline):
        entry += content
    elif isinstance(content, (list, tuple)):
        para = nodes.paragraph()
        for c in content:
            if isinstance(c, str):
                para += nodes.Text(c)
            elif isinstance(c, (nodes.Inline, nodes.Text)):
                para += c
            else:
                if len(para):
                    entry += para
                    para = nodes.paragraph()
                entry += c
        if len(para):
            entry += para
    else:
        entry += nodes.paragraph("", "", content)
    return entry


def make_table(headers, rows, widths=None, classes=()) -> nodes.table:
    """A docutils table; a cell is a string, an inline node, a body node or a list."""
    table = nodes.table(classes=["brushsym-table", "colwidths-given", *classes])
    table["support_smartquotes"] = False  # names and details are shown verbatim
    tgroup = nodes.tgroup(cols=len(headers))
    table += tgroup
    widths = widths or [1] * len(headers)
    for w in widths:
        tgroup += nodes.colspec(colwidth=w)
    thead = nodes.thead()
    tgroup += thead
    hrow = nodes.row()
    for h in headers:
        hrow += _cell(h)
    thead += hrow
    tbody = nodes.tbody()
    tgroup += tbody
    for r in rows:
        row = nodes.row()
        for c in r:
            row += _cell(c)
        tbody += row
    return table


def status_class(ok: bool, erratum: bool = False) -> str:
    if not ok:
        return FAIL
    return ERRATUM if erratum else PASS


def status_node(text, ok, erratum=False, kind="check") -> nodes.inline:
    return nodes.inline(text, text, classes=["bs-status", f"bs-status-{kind}",
                                             status_class(ok, erratum)])


def claim_label(claim_id: str) -> str:
    """The claim's HTML anchor ``claim-<id>`` (case kept)."""
    return f"claim-{claim_id}"


def claim_target(claim_id: str) -> str:
    """The claim's reference label: lower case, as the ``:ref:`` role looks it up, so that
    ``:ref:`claim-lemma.B1``` resolves."""
    return claim_label(claim_id).lower()


def claim_ref(claim_id: str) -> addnodes.pending_xref:
    """A link to the claim's anchor (a ``std:ref`` to its label)."""
    ref = addnodes.pending_xref("", refdomain="std", reftype="ref", reftarget=claim_target(claim_id),
                                refexplicit=True, refwarn=True)
    ref += nodes.literal(claim_id, claim_id)
    return ref


def py_ref(target: str) -> nodes.Node:
    """A link to a documented Python object when it is documented, else literal text."""
    ref = addnodes.pending_xref("", refdomain="py", reftype="obj", reftarget=target.split(" ")[0],
                                refexplicit=True, refwarn=False)
    ref += nodes.literal(target, target)
    return ref


def _equations(eqs) -> str:
    return ", ".join(f"({e})" for e in eqs)


# ---------------------------------------------------------------------------
# results (computed in the process that reads the page)
# ---------------------------------------------------------------------------
def _registry():
    from brushsym.verification.claims import REGISTRY

    return REGISTRY.load()


def _result(claim_id):
    from brushsym.verification.verify import result_for

    return result_for(claim_id)


class BrushsymDirective(SphinxDirective):
    """Base: marks the page as dynamic (re-read on every build)."""

    def note_dynamic(self):
        docs = getattr(self.env, "brushsym_dynamic_docs", None)
        if docs is None:
            docs = self.env.brushsym_dynamic_docs = set()
        docs.add(self.env.docname)

    def report_failure(self, result):
        if not result.ok and self.config.brushsym_claim_failure == "warning":
            bad = "; ".join(f"{c.name}: {c.status} ({c.detail[:200]})" for c in result.checks if not c.ok)
            logger.warning("claim %s %s: %s", result.id, result.status, bad,
                           location=self.get_location(), type="brushsym", subtype="claim")


# ---------------------------------------------------------------------------
# brushsym-section
# ---------------------------------------------------------------------------
def _docstring_body(doc: str) -> tuple[str, int]:
    """The docstring without its summary line (the page has its own title),
    and the number of lines removed."""
    lines = inspect.cleandoc(doc).splitlines()
    if len(lines) > 1 and lines[0].strip() and not lines[1].strip():
        return "\n".join(lines[2:]), 2
    return "\n".join(lines), 0


class SectionDirective(BrushsymDirective):
    required_arguments = 1
    has_content = False
    option_spec = {"no-docstring": directives.flag}

    def run(self):
        self.note_dynamic()
        name = self.arguments[0].strip()
        modname = name if name.startswith(DERIVATIONS + ".") else f"{DERIVATIONS}.{name}"
        registry = _registry()
        try:
            module = importlib.import_module(modname)
        except Exception as exc:
            fail(f"brushsym-section: cannot import {modname} ({type(exc).__name__}: {exc})",
                 self.get_location(), exc)
        out: list[nodes.Node] = []
        if "no-docstring" not in self.options and module.__doc__:
            text, skipped = _docstring_body(module.__doc__)
            out.extend(self._parse_rst(text, module, skipped))
        claims = [c for c in registry.select() if c.module == modname]
        if not claims:
            logger.warning("brushsym-section: module %s registers no claim", modname,
                           location=self.get_location(), type="brushsym", subtype="section")
        for c in claims:
            out.append(self._claim_section(c))
        return out

    def _parse_rst(self, text, module, offset=0):
        source = getattr(module, "__file__", None) or module.__name__
        container = nodes.section()
        container.document = self.state.document
        lines = StringList()
        for i, line in enumerate(text.splitlines()):
            lines.append(line, f"{source}:docstring of {module.__name__}", i + offset)
        nested_parse_with_titles(self.state, lines, container)
        return container.children

    def _claim_section(self, claim):
        docname = self.env.docname
        result = _result(claim.id)
        self.report_failure(result)
        seen = self.env.brushsym_claims if hasattr(self.env, "brushsym_claims") else {}
        self.env.brushsym_claims = seen
        seen[claim.id] = docname

        label = claim_label(claim.id)
        section = nodes.section(ids=[label], names=[claim_target(claim.id)],
                                classes=["brushsym-claim", status_class(result.ok, claim.erratum)])
        section["support_smartquotes"] = False  # titles, statements, names shown verbatim
        title_text = f"{claim.title} — {_equations(claim.equations)}"
        section += nodes.title(title_text, title_text)
        self.state.document.note_explicit_target(section, section)

        meta = nodes.paragraph(classes=["brushsym-claim-meta"])
        meta += nodes.Text("Claim ")
        meta += nodes.literal(claim.id, claim.id, classes=["brushsym-claim-id"])
        meta += nodes.Text(f", Sect. {claim.section} of the paper. Status in this build: ")
        meta += status_node(result.status, result.ok, claim.erratum, kind="claim")
        meta += nodes.Text(f" ({result.method}; {len(result.checks)} checks, {result.seconds:.2f} s"
                           f"{_cached_note(result, '; ')}).")
        section += meta
        section += nodes.paragraph(claim.statement, claim.statement, classes=["brushsym-statement"])

        if claim.erratum:
            adm = nodes.admonition(classes=["brushsym-erratum"])
            adm += nodes.title("Erratum", "Erratum")
            adm += nodes.paragraph(claim.erratum_text, claim.erratum_text)
            section += adm

        shown = _display(claim)
        if "error" in shown:  # reported by the checks table as well
            section += nodes.paragraph(text=f"The claim could not be built: {shown['error']}",
                                       classes=[FAIL])
            section += self._checks_table(result)
            return section

        if claim.paper_tex:
            rubric = f"The paper's equation, as printed (Eq. ({claim.equations[0]}))"
            section += nodes.rubric(rubric, rubric, classes=["brushsym-paper"])
            section += nodes.math_block(claim.paper_tex, claim.paper_tex, nowrap=False,
                                        number=None, label=None, docname=docname)
            rubric = "The paper's form, transcribed into SymPy"
        else:
            rubric = f"Paper's form (Eq. ({claim.equations[0]}))"
        section += nodes.rubric(rubric, rubric, classes=["brushsym-paper"])
        paper = _math(shown["paper"], docname)
        if paper:
            section += paper
        else:
            section += nodes.paragraph(text="The paper gives no closed form.", classes=["brushsym-none"])

        rubric = "Derived by brushsym"
        section += nodes.rubric(rubric, rubric, classes=["brushsym-derived"])
        derived = _math(shown["derived"], docname)
        section += derived or [nodes.paragraph(text="(nothing derived)", classes=["brushsym-none"])]

        if shown["steps"]:
            rubric = "Derivation"
            section += nodes.rubric(rubric, rubric, classes=["brushsym-steps"])
            lst = nodes.enumerated_list(enumtype="arabic", prefix="", suffix=".",
                                        classes=["brushsym-steps"])
            for text, blocks in shown["steps"]:
                item = nodes.list_item()
                item += nodes.paragraph(text, text)
                item += _math(blocks, docname)
                lst += item
            section += lst

        if shown["extra"]:
            rubric = "Further expressions"
            section += nodes.rubric(rubric, rubric)
            dl = nodes.definition_list(classes=["brushsym-extra"])
            for key, blocks, text in shown["extra"]:
                item = nodes.definition_list_item()
                item += nodes.term(key, "", nodes.literal(key, key))
                definition = nodes.definition()
                definition += _math(blocks, docname) or [nodes.paragraph(text=text)]
                item += definition
                dl += item
            section += dl

        if shown["notes"]:
            section += nodes.paragraph(shown["notes"], shown["notes"], classes=["brushsym-notes"])

        rubric = "Checks (run during this build)"
        section += nodes.rubric(rubric, rubric, classes=["brushsym-checks"])
        section += self._checks_table(result)
        return section

    def _checks_table(self, result):
        rows = []
        for c in result.checks:
            method = getattr(c.method, "value", c.method)
            rows.append([c.name, method, status_node(c.status, c.ok), c.detail, f"{c.seconds:.2f}"])
        rows.append([nodes.strong("claim", "claim"), result.method,
                     status_node(result.status, result.ok, result.erratum, kind="claim"),
                     _cached_note(result), f"{result.seconds:.2f}"])
        return make_table(["check", "method", "status", "detail", "seconds"], rows,
                          widths=[27, 12, 15, 37, 9], classes=["brushsym-checks"])


# ---------------------------------------------------------------------------
# brushsym-coverage
# ---------------------------------------------------------------------------
STATE_CLASS = {"claim": "bs-covered", "partial claim": "bs-partial-claim",
               "definition": "bs-definition", "partial definition": "bs-partial-definition",
               "not yet covered": "bs-uncovered"}


class CoverageDirective(BrushsymDirective):
    def run(self):
        self.note_dynamic()
        from brushsym.verification.coverage import coverage

        rows = coverage()
        table_rows = []
        for n, what, claims, defs, state in rows:
            who: list = []
            for i, c in enumerate(claims):
                if i:
                    who.append(", ")
                who.append(claim_ref(c.id))
            if not claims:
                for i, d in enumerate(defs):
                    if i:
                        who.append("; ")
                    who.append(f"{d.title} (")
                    who.append(py_ref(d.where))
                    who.append(")")
            table_rows.append([nodes.inline(f"({n})", f"({n})", classes=["bs-eqno"]), what,
                               nodes.inline(state, state, classes=["bs-state", STATE_CLASS[state]]),
                               who or ""])
        count = {state: sum(r[4] == state for r in rows) for state in STATE_CLASS}
        summary = nodes.paragraph(classes=["brushsym-coverage-summary"])
        summary += nodes.Text(f"Of the {len(rows)} numbered equations, {count['claim']} are covered by "
                              f"claims ({count['partial claim']} more in part), "
                              f"{count['definition']} are recorded as definitions "
                              f"({count['partial definition']} more in part) and "
                              f"{count['not yet covered']} are not yet covered.")
        table = make_table(["Eq.", "what", "state", "covered by"], table_rows,
                           widths=[6, 31, 15, 48], classes=["brushsym-coverage"])
        return [summary, table]


# ---------------------------------------------------------------------------
# brushsym-errata
# ---------------------------------------------------------------------------
class ErrataDirective(BrushsymDirective):
    def run(self):
        self.note_dynamic()
        from brushsym.verification.checks import Method

        claims = _registry().select()
        results = [_result(c.id) for c in claims]
        for r in results:
            self.report_failure(r)
        errata = [(c, r) for c, r in zip(claims, results) if c.erratum]
        passed = sum(r.ok for r in results)
        if not errata:
            text = (f"No discrepancy with the paper has been found in the claims verified so far: "
                    f"{len(results)} claims were checked in this build ({passed} passed, "
                    f"{len(results) - passed} failed), and none of them records an erratum.")
            return [nodes.paragraph(text, text, classes=["brushsym-no-errata"])]
        out = [nodes.paragraph(text=f"{len(errata)} of the {len(results)} claims checked in this build "
                                    f"record a discrepancy with the paper.")]
        for c, r in errata:
            adm = nodes.admonition(classes=["brushsym-erratum", status_class(r.ok, True)])
            adm["support_smartquotes"] = False
            title = f"{c.title} — {_equations(c.equations)}"
            adm += nodes.title(title, title)
            p = nodes.paragraph()
            p += nodes.Text("Claim ")
            p += claim_ref(c.id)
            p += nodes.Text(", status in this build: ")
            p += status_node(r.status, r.ok, True, kind="claim")
            p += nodes.Text(f"{_cached_note(r, ' (', ')')}.")
            adm += p
            adm += nodes.paragraph(c.erratum_text, c.erratum_text)
            evidence = [ch for ch in r.checks if getattr(ch, "method", None) == Method.COUNTEREXAMPLE]
            if evidence:
                adm += nodes.paragraph(text="Evidence (counterexamples evaluated during this build):")
                bl = nodes.bullet_list()
                for ch in evidence:
                    item = nodes.list_item()
                    para = nodes.paragraph()
                    para += nodes.strong(ch.name, ch.name)
                    para += nodes.Text(": ")
                    para += status_node(ch.status, ch.ok)
                    para += nodes.Text(f" — {ch.detail}")
                    item += para
                    bl += item
                adm += bl
            else:
                adm += nodes.paragraph(text="No counterexample check: the erratum is not substantiated.",
                                       classes=[FAIL])
            out.append(adm)
        return out


# ---------------------------------------------------------------------------
# brushsym-definitions
# ---------------------------------------------------------------------------
class DefinitionsDirective(BrushsymDirective):
    option_spec = {"sections": directives.unchanged}

    def run(self):
        self.note_dynamic()
        registry = _registry()
        wanted = (self.options.get("sections") or "").split()
        rows = []
        for d in registry.definitions:
            if wanted and not any(d.section == w or d.section.startswith(w + ".") for w in wanted):
                continue
            obj = None
            if d.obj is not None:
                try:
                    obj = math_nodes(d.obj(), self.env.docname)
                except Exception as exc:
                    fail(f"brushsym-definitions: building the object of definition "
                         f"{_equations(d.equations)} failed: {type(exc).__name__}: {exc}",
                         self.get_location(), exc)
            rows.append([_equations(d.equations), d.section, d.title, [py_ref(d.where)],
                         obj[0] if obj else ""])
        if not rows:
            logger.warning("brushsym-definitions: no definition in sections %s", wanted,
                           location=self.get_location(), type="brushsym", subtype="definitions")
        return [make_table(["Eq.", "Sect.", "definition", "implemented by", "object"], rows,
                           widths=[7, 6, 24, 25, 38], classes=["brushsym-definitions"])]


# ---------------------------------------------------------------------------
# brushsym-figure
# ---------------------------------------------------------------------------
def _cached_note(result, before="", after="") -> str:
    """``before + "cached, computed <UTC time>" + after`` for a result read back from the disk
    cache (:func:`brushsym.verification.verify.cached_mark`), ``""`` for one computed during this build."""
    from brushsym.verification.verify import cached_mark

    mark = cached_mark(result)
    return f"{before}{mark}{after}" if mark else ""


def _figure(name, fn, png):
    """``fn(png)``: its text, the image written to ``png``.  With a disk cache
    (:mod:`brushsym.verification.cache`, set for the processes of a test session) and ``fn`` in the sources
    its key covers, the image and text are kept there, so that a later build of the same
    sources (the README's main command run by the tests) reads them back."""
    from brushsym.verification import cache

    if cache.cache_dir() is None or not cache.covers(fn):
        return fn(str(png))

    def compute():
        text = fn(str(png))
        return (png.read_bytes() if png.is_file() else b"", text)

    data, text = cache.get_or_compute("figures", f"{fn.__module__}.{fn.__qualname__}", compute)
    png.write_bytes(data)
    return text


class FigureDirective(BrushsymDirective):
    required_arguments = 1
    has_content = True
    option_spec = {"width": directives.length_or_percentage_or_unitless,
                   "alt": directives.unchanged}

    def run(self):
        self.note_dynamic()
        name = self.arguments[0].strip()
        if "." in name:  # module.function
            modname, func = name.rsplit(".", 1)
        else:
            modname, func = self.config.brushsym_plots_module, name
        where = self.get_location()
        os.environ.setdefault("MPLBACKEND", "Agg")
        try:
            module = importlib.import_module(modname)
        except Exception as exc:
            fail(f"brushsym-figure {name}: cannot import the figure module {modname} "
                 f"({type(exc).__name__}: {exc}). The figures are computed at build time by "
                 f"{modname}.{func}(path); the documentation does not build without them.", where, exc)
        fn = getattr(module, func, None)
        if not callable(fn):
            fail(f"brushsym-figure {name}: {modname} has no function {func}", where)
        outdir = Path(self.env.doctreedir) / "brushsym-figures"
        outdir.mkdir(parents=True, exist_ok=True)
        png = outdir / f"{name}.png"
        if png.exists():
            png.unlink()
        try:
            text = _figure(name, fn, png)
        except Exception as exc:
            fail(f"brushsym-figure {name}: {modname}.{func} raised {type(exc).__name__}: {exc}",
                 where, exc)
        if not png.is_file() or png.stat().st_size == 0:
            fail(f"brushsym-figure {name}: {modname}.{func} wrote no image to {png}", where)
        with open(png, "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                fail(f"brushsym-figure {name}: {png} is not a PNG file", where)
        if not isinstance(text, str) or not text.strip():
            fail(f"brushsym-figure {name}: {modname}.{func} must return a text describing the "
                 f"validation, got {text!r}", where)

        uri = "/" + os.path.relpath(png, self.env.srcdir).replace(os.sep, "/")
        figure = nodes.figure(classes=["brushsym-figure"])
        figure["ids"] = [nodes.make_id(f"figure-{name}")]
        image = nodes.image(uri=uri, alt=self.options.get("alt", f"figure {name}"))
        if "width" in self.options:
            image["width"] = self.options["width"]
        figure += image
        parsed = self.parse_content_to_nodes() if self.content else []
        if parsed and isinstance(parsed[0], nodes.paragraph):
            first, rest = parsed[0], parsed[1:]
            figure += nodes.caption(first.rawsource, "", *first.children)
        else:
            cap = f"Computed by {modname}.{func} during this build."
            figure += nodes.caption(cap, cap)
            rest = parsed
        legend = nodes.legend()
        legend["support_smartquotes"] = False
        legend += rest
        validation = nodes.paragraph(classes=["brushsym-validation"])
        validation += nodes.strong("Validation (this build): ", "Validation (this build): ")
        validation += nodes.Text(text.strip())
        legend += validation
        figure += legend
        return [figure]


# ---------------------------------------------------------------------------
# brushsym-verification-summary
# ---------------------------------------------------------------------------
class SummaryDirective(BrushsymDirective):
    def run(self):
        self.note_dynamic()
        import mpmath
        import sympy

        claims = _registry().select()
        rows, total, passed, cached = [], 0.0, 0, 0
        for c in claims:
            r = _result(c.id)
            self.report_failure(r)
            total += r.seconds
            passed += r.ok
            cached += r.cached
            rows.append([claim_ref(c.id), _equations(c.equations), c.title,
                         status_node(r.status, r.ok, c.erratum, kind="claim"), r.method,
                         f"{r.seconds:.2f}" + ("; cached" if r.cached else "")])
        note = (f"; {cached} of them read from the disk cache (computed earlier for the same "
                f"sources, marked cached)" if cached else "")
        text = (f"{len(claims)} claims, {passed} passed, {len(claims) - passed} failed; "
                f"{total:.1f} s of checks, run during this build (SymPy {sympy.__version__}, "
                f"mpmath {mpmath.__version__}){note}.")
        summary = nodes.paragraph(text, text, classes=["brushsym-summary"])
        table = make_table(["claim", "equations", "title", "status", "method", "seconds"], rows,
                           widths=[22, 13, 27, 15, 14, 9], classes=["brushsym-summary"])
        return [summary, table]


# ---------------------------------------------------------------------------
# brushsym-kernels and brushsym-numeric-api
# ---------------------------------------------------------------------------
class KernelsDirective(BrushsymDirective):
    """Every generated evaluator: the kernels of the registry, then the quadrature drivers
    built on their density kernels (:mod:`brushsym.codegen.quadrature`), each with its claim
    and that claim's status in this build, its arguments, outputs and input conditions."""

    def run(self):
        from brushsym.codegen import quadrature

        self.note_dynamic()
        registry = _registry()
        specs = registry.kernel_specs()
        by_name = {sp_.name: sp_ for sp_ in specs}
        out = []
        for spec in specs:
            section = self._section(registry, spec.name, spec.claim_id, spec.doc)
            section += self._tables(spec, spec.args)
            out.append(section)
        for name, q in sorted(quadrature.QUADRATURES.items()):
            density = by_name.get(q.density)
            if density is None:
                continue
            section = self._section(registry, name, q.claim_id, q.doc)
            p = nodes.paragraph()
            m, n = q.orders
            p += nodes.Text(f"A fixed Gauss-Legendre rule of {m} x {n} nodes applied, in both backends, to "
                            f"the density kernel ")
            p += nodes.reference("", "", nodes.literal(q.density, q.density), refid=nodes.make_id(f"kernel-{q.density}"))
            p += nodes.Text(" (the integrand in characteristic coordinates on [-1, 1]^2); its conditions "
                            "are checked on every point.")
            section += p
            section += self._tables(density, quadrature._params(density), callbacks=False,
                                    outputs=quadrature.driver_outputs(q, density))
            out.append(section)
        return out

    def _section(self, registry, name, claim_id, doc):
        sec_id = nodes.make_id(f"kernel-{name}")
        section = nodes.section(ids=[sec_id], names=[f"kernel-{name}"])
        section += nodes.title(name, "", nodes.literal(name, name))
        self.state.document.note_explicit_target(section, section)
        p = nodes.paragraph()
        p += nodes.Text(doc + " Generated from claim ")
        p += claim_ref(claim_id)
        p += nodes.Text(", whose status in this build is ")
        if claim_id in registry.claims:
            result = _result(claim_id)
            erratum = registry.claims[claim_id].erratum
            p += status_node(result.status, result.ok, erratum, kind="kernel-claim")
            if result.cached:
                p += nodes.Text(f" ({_cached_note(result)})")
            if not result.ok and self.config.brushsym_claim_failure == "warning":
                logger.warning("brushsym-kernels: kernel %s is generated from claim %s, which "
                               "%s in this build", name, claim_id, result.status,
                               location=self.get_location(), type="brushsym", subtype="kernel")
        else:
            p += status_node("no such claim", False, kind="kernel-claim")
            logger.warning("brushsym-kernels: kernel %s names the claim %s, which is not "
                           "registered", name, claim_id,
                           location=self.get_location(), type="brushsym", subtype="kernel")
        p += nodes.Text(".")
        section += p
        return section

    def _tables(self, spec, args, callbacks=True, outputs=None):
        out = []
        rows = [[nodes.literal(a.name, a.name), a.unit, a.doc] for a in args]
        out.append(make_table(["argument", "unit", "meaning"], rows, widths=[16, 10, 74],
                              classes=["brushsym-kernel-args"]))
        for cb in (spec.callbacks if callbacks else ()):
            out.append(nodes.paragraph(text=f"Callback {cb.name}({', '.join(cb.params)}): {cb.doc}"))
        outs = [[nodes.literal(o.name, o.name), o.unit, o.doc]
                for o in (spec.outputs if outputs is None else outputs)]
        out.append(make_table(["output", "unit", "meaning"], outs, widths=[16, 10, 74],
                              classes=["brushsym-kernel-outputs"]))
        if spec.conditions:
            bl = nodes.bullet_list()
            for cnd in spec.conditions:
                eq = f", Eq. ({cnd.equation})" if cnd.equation else ""
                bl += nodes.list_item("", nodes.paragraph(text=f"{cnd.text}{eq}"))
            out.append(nodes.paragraph(text="Input conditions (checked; a violation raises "
                                            "InputError in Python, returns an error code in C):"))
            out.append(bl)
        return out


NUMERIC_MODULE = "brushsym.numeric.brushsym_numeric"


def numeric_dir() -> Path | None:
    """The folder of the ``brushsym.numeric`` package (the committed ``numeric/``), or None."""
    try:
        pkg = importlib.util.find_spec("brushsym.numeric")
    except ModuleNotFoundError:
        return None
    if pkg is None or not pkg.submodule_search_locations:
        return None
    return Path(list(pkg.submodule_search_locations)[0])


def stale_generated_files(directory) -> list[str]:
    """The generated files of ``directory`` that differ from, or are missing
    next to, what ``brushsym codegen`` writes from the current registry
    (``"name (differs)"``, ``"name (missing)"``)."""
    from brushsym.codegen import generate

    return generate.compare(generate.render_cached(generate.load_kernels()), directory)


class NumericApiDirective(BrushsymDirective):
    def run(self):
        self.note_dynamic()
        try:
            spec = importlib.util.find_spec(NUMERIC_MODULE)
        except ModuleNotFoundError:
            spec = None
        out: list[nodes.Node] = []
        folder = numeric_dir()
        if spec is not None and folder is not None:
            out.append(self._freshness(folder))
        if spec is None:
            text = (f"The generated module {NUMERIC_MODULE} is not present in this checkout: "
                    f"run 'brushsym codegen' to generate it.")
            logger.info("brushsym-numeric-api: %s", text)
            out.append(nodes.paragraph(text, text, classes=["brushsym-not-generated"]))
        else:
            # the module docstring and the kernels' functions (not the result classes, the
            # error class and the tables the module also defines)
            module = importlib.import_module(NUMERIC_MODULE)
            kernels = [n for n in sorted(_registry().kernels) if callable(getattr(module, n, None))]
            missing = sorted(set(_registry().kernels) - set(kernels))
            if missing:
                logger.warning("brushsym-numeric-api: %s has no function for the kernels %s: run "
                               "'brushsym codegen'", NUMERIC_MODULE, ", ".join(missing),
                               location=self.get_location(), type="brushsym", subtype="numeric")
            lines = StringList()
            src = f"{self.get_source_info()[0]}:brushsym-numeric-api"
            members = f"   :members: {', '.join(kernels)}" if kernels else "   :no-members:"
            for i, line in enumerate([f".. automodule:: {NUMERIC_MODULE}", members, ""]):
                lines.append(line, src, i)
            container = nodes.section()
            container.document = self.state.document
            nested_parse_with_titles(self.state, lines, container)
            out.extend(container.children)
        headers = sorted(folder.glob("*.h")) if folder is not None else []
        for h in headers:
            self.env.note_dependency(str(h))
            title = f"C header {h.name}"
            out.append(nodes.rubric(title, title))
            code = h.read_text(encoding="utf-8")
            block = nodes.literal_block(code, code, language="c", classes=["brushsym-c-header"])
            out.append(block)
        if not headers:
            text = "No generated C header is present in this checkout: run 'brushsym codegen'."
            out.append(nodes.paragraph(text, text, classes=["brushsym-not-generated"]))
        return out

    def _freshness(self, folder):
        """A paragraph saying whether the committed files are what ``brushsym codegen``
        writes now; a build warning naming the stale ones otherwise."""
        for f in sorted(folder.iterdir()):
            if f.suffix in (".py", ".c", ".h"):
                self.env.note_dependency(str(f))
        try:
            stale = stale_generated_files(folder)
        except Exception as exc:  # a kernel that cannot be lowered or printed
            stale = [f"all (the generator failed: {type(exc).__name__}: {exc})"]
        if stale:
            logger.warning("brushsym-numeric-api: the generated files in %s are stale: %s; run "
                           "'brushsym codegen'", folder, ", ".join(stale),
                           location=self.get_location(), type="brushsym", subtype="stale")
            text = (f"The committed generated files are stale: {', '.join(stale)}. They are not "
                    f"what 'brushsym codegen' writes from the claims and kernels of this build; "
                    f"the documentation below describes the committed files.")
            return nodes.paragraph(text, text, classes=["brushsym-stale", FAIL])
        text = ("The committed generated files are up to date: they are exactly what "
                "'brushsym codegen' writes from the claims and kernels of this build.")
        return nodes.paragraph(text, text, classes=["brushsym-up-to-date", PASS])


# ---------------------------------------------------------------------------
# environment bookkeeping (parallel-safe: merged from the reading processes)
# ---------------------------------------------------------------------------
def _purge(app, env, docname):
    for attr in ("brushsym_claims",):
        d = getattr(env, attr, None)
        if d:
            for k in [k for k, v in d.items() if v == docname]:
                del d[k]
    docs = getattr(env, "brushsym_dynamic_docs", None)
    if docs:
        docs.discard(docname)


def _merge(app, env, docnames, other):
    claims = getattr(env, "brushsym_claims", None)
    if claims is None:
        claims = env.brushsym_claims = {}
    claims.update(getattr(other, "brushsym_claims", {}) or {})
    docs = getattr(env, "brushsym_dynamic_docs", None)
    if docs is None:
        docs = env.brushsym_dynamic_docs = set()
    docs.update(getattr(other, "brushsym_dynamic_docs", set()) or set())


def _outdated(app, env, added, changed, removed):
    """Pages showing results are re-read on every build: the results are the build's."""
    docs = getattr(env, "brushsym_dynamic_docs", set()) or set()
    return [d for d in docs if d in env.found_docs and d not in added and d not in changed]


def _check_consistency(app, env):
    if not app.config.brushsym_require_all_claims:
        return
    shown = getattr(env, "brushsym_claims", {}) or {}
    for c in _registry().select():
        if c.id not in shown:
            short = c.module.removeprefix(DERIVATIONS + ".")
            logger.warning("claim %s (module %s) is shown on no page: add '.. brushsym-section:: %s' "
                           "to a page of the documentation", c.id, c.module, short,
                           type="brushsym", subtype="undocumented")


def setup(app):
    app.add_config_value("brushsym_plots_module", "brushsym.sphinx.plots.sect4_1", "env", types=frozenset({str}))
    app.add_config_value("brushsym_claim_failure", "warning", "env", types=frozenset({str}))
    app.add_config_value("brushsym_require_all_claims", True, "env", types=frozenset({bool}))
    app.add_directive("brushsym-section", SectionDirective)
    app.add_directive("brushsym-coverage", CoverageDirective)
    app.add_directive("brushsym-errata", ErrataDirective)
    app.add_directive("brushsym-definitions", DefinitionsDirective)
    app.add_directive("brushsym-figure", FigureDirective)
    app.add_directive("brushsym-verification-summary", SummaryDirective)
    app.add_directive("brushsym-kernels", KernelsDirective)
    app.add_directive("brushsym-numeric-api", NumericApiDirective)
    app.connect("env-purge-doc", _purge)
    app.connect("env-merge-info", _merge)
    app.connect("env-get-outdated", _outdated)
    app.connect("env-check-consistency", _check_consistency)
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True,
            "env_version": 1}
