"""What the directives of the Sphinx extension share: the build error, node helpers (tables,
statuses, links to claims), the registry and the claims' results as the build sees them, and
the base class of the directives."""

from __future__ import annotations

from docutils import nodes
from sphinx import addnodes
from sphinx.errors import SphinxError
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective

from ..verification.display import latex_blocks

logger = logging.getLogger("brushsym.sphinx.ext")

#: CSS classes of the statuses (docs/_static/brushsym.css styles them)
PASS, FAIL, ERRATUM = "bs-pass", "bs-fail", "bs-erratum"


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
def math_blocks(blocks, docname) -> list[nodes.Node]:
    """Display-math nodes of the LaTeX strings ``blocks``."""
    return [nodes.math_block(t, t, nowrap=False, number=None, label=None, docname=docname)
            for t in blocks]


def math_nodes(obj, docname) -> list[nodes.Node]:
    """Display-math nodes of a SymPy object (:func:`brushsym.verification.display.latex_blocks`)."""
    return math_blocks(latex_blocks(obj), docname)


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



def _cached_note(result, before="", after="") -> str:
    """``before + "cached, computed <UTC time>" + after`` for a result read back from the disk
    cache (:func:`brushsym.verification.verify.cached_mark`), ``""`` for one computed during this build."""
    from brushsym.verification.verify import cached_mark

    mark = cached_mark(result)
    return f"{before}{mark}{after}" if mark else ""
