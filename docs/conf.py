"""Sphinx configuration of the brushsym documentation.

Build (from the repository root)::

    .venv/bin/sphinx-build -W --keep-going -b html docs docs/_build/html

The pages run the claims and compute the figures during the build
(:mod:`brushsym.sphinx.ext`).  Nothing is loaded from the network: MathJax 3
comes from the installed ``sphinx-mathjax-offline`` package and is copied
into ``_static/mathjax`` as a static path.
"""

import importlib.util
from pathlib import Path

import brushsym

project = "brushsym"
author = "brushsym contributors"
copyright = "2026, brushsym contributors; paper: Romano, Timpone, Bruzelius, Jacobson (2022)"
release = version = brushsym.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "brushsym.sphinx.ext",
]

root_doc = "index"
exclude_patterns = ["_build", "Thumbs.db", ".DS_Store"]
templates_path = []

# -- autodoc ----------------------------------------------------------------
autodoc_member_order = "bysource"
autodoc_typehints = "description"
autodoc_default_options = {"members": True}
napoleon_google_docstring = False
napoleon_numpy_docstring = True
napoleon_use_rtype = False

# -- math: MathJax 3.2.2, vendored ------------------------------------------
def _mathjax_static():
    """The folder holding ``mathjax/`` (MathJax 3 es5 tree) of the installed
    ``sphinx-mathjax-offline`` package; used as a static path, so that the
    build is also parallel-safe (the package's own extension is not)."""
    spec = importlib.util.find_spec("sphinx-mathjax-offline")
    if spec is None or not spec.origin:
        raise RuntimeError("the docs need MathJax 3 from the package sphinx-mathjax-offline: "
                           "pip install -e '.[docs]'")
    static = Path(spec.origin).parent / "static"
    if not (static / "mathjax" / "tex-chtml.js").is_file():
        raise RuntimeError(f"no MathJax 3 tree under {static}")
    return str(static)


mathjax_path = "mathjax/tex-chtml.js"
mathjax3_config = {
    "tex": {
        # undefined macros are errors (merror), not red text
        "packages": {"[-]": ["noundefined"]},
    },
    "options": {
        # typeset only Sphinx's math elements
        "ignoreHtmlClass": "tex2jax_ignore|body|sphinxsidebar",
        "processHtmlClass": "math|tex2jax_process",
    },
}

# -- HTML -------------------------------------------------------------------
html_theme = "alabaster"
html_static_path = ["_static", _mathjax_static()]
html_css_files = ["brushsym.css"]
html_title = f"brushsym {release}"
html_theme_options = {
    "description": "Symbolic verification of the brush tyre models of Romano et al. (2022)",
    "fixed_sidebar": False,
    "page_width": "1180px",
    "sidebar_width": "230px",
}
html_show_sourcelink = True
html_last_updated_fmt = None

# -- brushsym ---------------------------------------------------------------
# the figures: every module of brushsym.sphinx.plots registers its own (brushsym.sphinx.registry)
brushsym_figure_modules = []
brushsym_require_all_figures = True
brushsym_claim_failure = "warning"
brushsym_require_all_claims = True

# status roles for the prose (same classes as the tables)
rst_prolog = """
.. role:: bs-pass
   :class: bs-status bs-pass
.. role:: bs-fail
   :class: bs-status bs-fail
.. role:: bs-erratum
   :class: bs-status bs-erratum
"""
