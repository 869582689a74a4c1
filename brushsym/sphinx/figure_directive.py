"""The figures of the pages (``brushsym-figure``), looked up in the figure registry
(:mod:`brushsym.sphinx.registry`)."""

from __future__ import annotations

import os
from pathlib import Path

from docutils import nodes
from docutils.parsers.rst import directives

from . import registry
from .common import BrushsymDirective, fail, logger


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


def _load(config):
    """The registered figures of the configured modules (``brushsym_figure_modules``, default
    every module of ``brushsym.sphinx.plots``)."""
    return registry.load(list(config.brushsym_figure_modules) or None)


def _check_png(name, fig, png, text, where):
    """Fail unless ``fig`` wrote a PNG to ``png`` and returned a validation text."""
    if not png.is_file() or png.stat().st_size == 0:
        fail(f"brushsym-figure {name}: {fig.dotted} wrote no image to {png}", where)
    with open(png, "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            fail(f"brushsym-figure {name}: {png} is not a PNG file", where)
    if not isinstance(text, str) or not text.strip():
        fail(f"brushsym-figure {name}: {fig.dotted} must return a text describing the "
             f"validation, got {text!r}", where)


class FigureDirective(BrushsymDirective):
    required_arguments = 1
    has_content = True
    option_spec = {"width": directives.length_or_percentage_or_unitless,
                   "alt": directives.unchanged}

    def run(self):
        self.note_dynamic()
        name = self.arguments[0].strip()
        fig = self._lookup(name)
        shown = getattr(self.env, "brushsym_figures", None)
        if shown is None:
            shown = self.env.brushsym_figures = {}
        shown[fig.name] = self.env.docname
        png, text = self._compute(name, fig)
        return [self._node(fig, png, text)]

    def _lookup(self, name):
        """The registered figure ``name``: a build error if there is none."""
        where = self.get_location()
        os.environ.setdefault("MPLBACKEND", "Agg")
        try:
            figures = _load(self.config)
        except Exception as exc:
            fail(f"brushsym-figure {name}: {exc}. The figures are computed at build time; the "
                 f"documentation does not build without them.", where, exc)
        try:
            return registry.lookup(name)
        except KeyError:
            known = ", ".join(f.name for f in figures) or "none"
            fail(f"brushsym-figure {name}: no figure {name} is registered (register it with "
                 f"@figure({name!r}, page=...) of brushsym.sphinx.registry in a figure module; "
                 f"registered: {known})", where)

    def _compute(self, name, fig):
        """Call the figure: the PNG it wrote (in the doctree folder) and its validation text."""
        where = self.get_location()
        outdir = Path(self.env.doctreedir) / "brushsym-figures"
        outdir.mkdir(parents=True, exist_ok=True)
        png = outdir / f"{fig.name}.png"
        if png.exists():
            png.unlink()
        try:
            text = _figure(fig.name, fig.function, png)
        except Exception as exc:
            fail(f"brushsym-figure {name}: {fig.dotted} raised {type(exc).__name__}: {exc}",
                 where, exc)
        _check_png(name, fig, png, text, where)
        return png, text

    def _node(self, fig, png, text):
        """The figure node: image, caption (the first paragraph of the content), legend (the
        rest of the content) and the validation text."""
        uri = "/" + os.path.relpath(png, self.env.srcdir).replace(os.sep, "/")
        figure = nodes.figure(classes=["brushsym-figure"])
        figure["ids"] = [nodes.make_id(f"figure-{fig.name}")]
        image = nodes.image(uri=uri, alt=self.options.get("alt", f"figure {fig.name}"))
        if "width" in self.options:
            image["width"] = self.options["width"]
        figure += image
        parsed = self.parse_content_to_nodes() if self.content else []
        if parsed and isinstance(parsed[0], nodes.paragraph):
            first, rest = parsed[0], parsed[1:]
            figure += nodes.caption(first.rawsource, "", *first.children)
        else:
            cap = f"Computed by {fig.dotted} during this build."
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
        return figure


def check_figures(app, env):
    """Warn (fatal with ``-W``) about every registered figure of the configured modules that no
    page shows, or that a page other than the one it is registered for shows."""
    if not app.config.brushsym_require_all_figures:
        return
    shown = getattr(env, "brushsym_figures", {}) or {}
    for fig in _load(app.config):
        page = shown.get(fig.name)
        if page is None:
            logger.warning("figure %s (%s) is shown on no page: add '.. brushsym-figure:: %s' to "
                           "the page %s", fig.name, fig.dotted, fig.name, fig.page,
                           type="brushsym", subtype="undocumented")
        elif page != fig.page:
            logger.warning("figure %s is registered for the page %s but shown on the page %s",
                           fig.name, fig.page, page, type="brushsym", subtype="figure-page")
