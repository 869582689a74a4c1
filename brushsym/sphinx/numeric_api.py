"""The generated evaluators (``brushsym-kernels``) and the page of the numeric API
(``brushsym-numeric-api``)."""

from __future__ import annotations

import importlib
import importlib.util
from pathlib import Path

from docutils import nodes
from docutils.statemachine import StringList
from sphinx.util.nodes import nested_parse_with_titles

from .common import (FAIL, PASS, BrushsymDirective, _cached_note, _registry, _result, claim_ref, logger,
                     make_table, status_node)


# ---------------------------------------------------------------------------
# brushsym-kernels and brushsym-numeric-api
# ---------------------------------------------------------------------------
def quadrature_drivers(specs):
    """``[(name, driver, density spec, arguments, outputs), ...]`` of the quadrature drivers among
    ``specs`` (name -> spec; the kernels of the registry with a ``driver``,
    :mod:`brushsym.codegen.quadrature`) whose density kernel is among them too, in name order."""
    from brushsym.codegen import quadrature

    drivers = sorted((q for q in specs.values() if q.driver is not None), key=lambda q: q.name)
    return [(q.name, q, specs[q.density], quadrature._params(specs[q.density]),
             quadrature.driver_outputs(q, specs[q.density]))
            for q in drivers if q.density in specs]


class KernelsDirective(BrushsymDirective):
    """Every generated evaluator: the kernels of the registry, then the quadrature drivers
    built on their density kernels (:mod:`brushsym.codegen.quadrature`), each with its claim
    and that claim's status in this build, its arguments, outputs and input conditions."""

    def run(self):
        self.note_dynamic()
        registry = _registry()
        specs = registry.kernel_specs()
        by_name = {sp_.name: sp_ for sp_ in specs}
        out = []
        for spec in (s for s in specs if s.driver is None):
            section = self._section(registry, spec.name, spec.claim_id, spec.doc)
            section += self._tables(spec, spec.args)
            out.append(section)
        for name, q, density, params, outputs in quadrature_drivers(by_name):
            section = self._section(registry, name, q.claim_id, q.doc)
            p = nodes.paragraph()
            m, n = q.orders
            p += nodes.Text(f"A fixed Gauss-Legendre rule of {m} x {n} nodes applied, in both backends, to "
                            f"the density kernel ")
            p += nodes.reference("", "", nodes.literal(q.density, q.density), refid=nodes.make_id(f"kernel-{q.density}"))
            p += nodes.Text(" (the integrand in characteristic coordinates on [-1, 1]^2); its conditions "
                            "are checked on every point.")
            section += p
            section += self._tables(density, params, callbacks=False, outputs=outputs)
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


