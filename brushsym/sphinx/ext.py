"""Sphinx extension rendering brushsym's claims, checks and figures (the entry point: ``setup``).

Every directive computes what it shows during the documentation build: the
claims are run (:func:`brushsym.verification.verify.result_for`) in the process that reads
the page, so a page always shows the status of the code it documents.

Each family of directives has its module: the claims' sections and the summary
(:mod:`brushsym.sphinx.sections`), coverage, errata and definitions
(:mod:`brushsym.sphinx.coverage`), the figures (:mod:`brushsym.sphinx.figure_directive`), the
generated evaluators and the numeric API (:mod:`brushsym.sphinx.numeric_api`); what they share
is in :mod:`brushsym.sphinx.common`.

Directives
----------
``.. brushsym-section:: MODULE``
    The docstring of the module ``MODULE`` of a registered content package
    (``brushsym.derivations.MODULE``: the content registers itself, see
    :func:`brushsym.verification.claims.content_packages`; without its summary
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
    Calls the figure registered as ``NAME`` (:mod:`brushsym.sphinx.registry`, the
    ``@figure`` decorator of the modules of ``brushsym.sphinx.plots``) with a path; it writes
    a PNG and returns a text describing its validation; shows the image, the caption (the
    directive's content) and that text.  The former spelling ``module.function`` of a
    registered figure is accepted.  A name that no figure is registered under, a figure module
    that cannot be imported and a registered figure that no page shows fail the build.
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
``brushsym_figure_modules`` (default ``[]``: every module of ``brushsym.sphinx.plots``)
    The modules whose import registers the figures.
``brushsym_require_all_figures`` (default ``True``)
    Warn about registered figures (of those modules) that no ``brushsym-figure`` shows, or that
    a page other than the one they name shows.
``brushsym_claim_failure`` (``"warning"`` or ``"ignore"``, default ``"warning"``)
    Whether a failing claim emits a build warning (fatal with ``-W``); the
    page shows the failure in red either way.
``brushsym_require_all_claims`` (default ``True``)
    Warn about registered claims that no ``brushsym-section`` shows.
"""


from __future__ import annotations

from .common import (ERRATUM, FAIL, PASS, BrushsymDirective, BrushsymDocsError, _cached_note,  # noqa: F401
                     _registry, _result, claim_label, claim_ref, claim_target, fail, logger,
                     make_table, math_nodes, py_ref, status_class, status_node)
from .coverage import CoverageDirective, DefinitionsDirective, ErrataDirective
from .figure_directive import FigureDirective, _figure, check_figures  # noqa: F401
from .numeric_api import (NUMERIC_MODULE, KernelsDirective, NumericApiDirective, numeric_dir,  # noqa: F401
                          stale_generated_files)
from .sections import SectionDirective, SummaryDirective, short_name


# ---------------------------------------------------------------------------
# environment bookkeeping (parallel-safe: merged from the reading processes)
# ---------------------------------------------------------------------------
#: what the pages show, name -> page: the claims (brushsym-section) and the figures (brushsym-figure)
_SHOWN = ("brushsym_claims", "brushsym_figures")


def _purge(app, env, docname):
    for attr in _SHOWN:
        d = getattr(env, attr, None)
        if d:
            for k in [k for k, v in d.items() if v == docname]:
                del d[k]
    docs = getattr(env, "brushsym_dynamic_docs", None)
    if docs:
        docs.discard(docname)


def _merge(app, env, docnames, other):
    for attr in _SHOWN:
        mine = getattr(env, attr, None)
        if mine is None:
            mine = {}
            setattr(env, attr, mine)
        mine.update(getattr(other, attr, {}) or {})
    docs = getattr(env, "brushsym_dynamic_docs", None)
    if docs is None:
        docs = env.brushsym_dynamic_docs = set()
    docs.update(getattr(other, "brushsym_dynamic_docs", set()) or set())


def _outdated(app, env, added, changed, removed):
    """Pages showing results are re-read on every build: the results are the build's."""
    docs = getattr(env, "brushsym_dynamic_docs", set()) or set()
    return [d for d in docs if d in env.found_docs and d not in added and d not in changed]


def _check_claims(app, env):
    if not app.config.brushsym_require_all_claims:
        return
    shown = getattr(env, "brushsym_claims", {}) or {}
    for c in _registry().select():
        if c.id not in shown:
            short = short_name(c.module)
            logger.warning("claim %s (module %s) is shown on no page: add '.. brushsym-section:: %s' "
                           "to a page of the documentation", c.id, c.module, short,
                           type="brushsym", subtype="undocumented")


def _check_consistency(app, env):
    _check_claims(app, env)
    check_figures(app, env)


def setup(app):
    app.add_config_value("brushsym_figure_modules", [], "env", types=frozenset({list, tuple}))
    app.add_config_value("brushsym_require_all_figures", True, "env", types=frozenset({bool}))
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
