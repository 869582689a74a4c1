"""The claims' sections of the pages (``brushsym-section``) and the verification summary
(``brushsym-verification-summary``)."""

from __future__ import annotations

import inspect
import sys

from docutils import nodes
from docutils.parsers.rst import directives
from docutils.statemachine import StringList
from sphinx.util.nodes import nested_parse_with_titles

from ..verification.claims import content_packages
from ..verification.display import display as _display
from .common import (FAIL, BrushsymDirective, _cached_note, _equations, _registry, _result, claim_label,
                     claim_ref, claim_target, fail, logger, make_table, math_blocks, status_class,
                     status_node)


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


def content_module(name: str):
    """The module ``name`` of a registered content package (a full name, or relative to its
    package as in ``.. brushsym-section:: sect4_2_sliding``), as the registry loaded it; None
    when there is none."""
    for pkg in content_packages():
        full = name if name == pkg or name.startswith(pkg + ".") else f"{pkg}.{name}"
        if full in sys.modules:
            return sys.modules[full]
    return None


def short_name(module: str) -> str:
    """The name of ``module`` relative to the content package holding it."""
    for pkg in content_packages():
        if module.startswith(pkg + "."):
            return module[len(pkg) + 1:]
    return module


class SectionDirective(BrushsymDirective):
    required_arguments = 1
    has_content = False
    option_spec = {"no-docstring": directives.flag}

    def run(self):
        self.note_dynamic()
        name = self.arguments[0].strip()
        registry = _registry()
        module = content_module(name)
        if module is None:
            fail(f"brushsym-section: no module {name} in the content packages registered "
                 f"({', '.join(content_packages())})", self.get_location())
        modname = module.__name__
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
        paper = math_blocks(shown["paper"], docname)
        if paper:
            section += paper
        else:
            section += nodes.paragraph(text="The paper gives no closed form.", classes=["brushsym-none"])

        rubric = "Derived by brushsym"
        section += nodes.rubric(rubric, rubric, classes=["brushsym-derived"])
        derived = math_blocks(shown["derived"], docname)
        section += derived or [nodes.paragraph(text="(nothing derived)", classes=["brushsym-none"])]

        if shown["steps"]:
            rubric = "Derivation"
            section += nodes.rubric(rubric, rubric, classes=["brushsym-steps"])
            lst = nodes.enumerated_list(enumtype="arabic", prefix="", suffix=".",
                                        classes=["brushsym-steps"])
            for text, blocks in shown["steps"]:
                item = nodes.list_item()
                item += nodes.paragraph(text, text)
                item += math_blocks(blocks, docname)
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
                definition += math_blocks(blocks, docname) or [nodes.paragraph(text=text)]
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


