"""The pages about the paper as a whole: equation coverage (``brushsym-coverage``), errata
(``brushsym-errata``) and definitions (``brushsym-definitions``)."""

from __future__ import annotations

from docutils import nodes
from docutils.parsers.rst import directives

from .common import (FAIL, BrushsymDirective, _cached_note, _equations, _registry, _result, claim_ref,
                     fail, logger, make_table, math_nodes, py_ref, status_class, status_node)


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


