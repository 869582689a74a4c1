"""The transient figures: they are written, and the closed form (generated
evaluator) and the independent characteristic solver agree on them."""

import re

import pytest

from support import check_png as _check_png
from brushsym.sphinx.plots import sect4_1 as plots

TOL = 1e-8  # m


def _reported_maxdiff(text):
    m = re.search(r"maximum absolute difference .*? is ([0-9.eE+-]+) m\.", text)
    assert m, text
    return float(m.group(1))


@pytest.mark.parametrize("name, call", [
    ("lateral", lambda p: plots.figure_transient_lateral_slip(p)),
    ("lateral_cattaneo", lambda p: plots.figure_transient_lateral_slip(p, initial="cattaneo")),
    ("spin", lambda p: plots.figure_transient_spin(p)),
])
def test_figure(tmp_path, name, call):
    path = tmp_path / f"{name}.png"
    text = call(path)
    _check_png(path)
    assert "a = 0.075 m" in text and "b = 0.05 m" in text
    assert ("sigma_y = 0.05" in text) if name.startswith("lateral") else ("phi = 3.33" in text)
    assert _reported_maxdiff(text) < TOL


def test_bad_initial_condition(tmp_path):
    with pytest.raises(ValueError, match="initial"):
        plots.figure_transient_lateral_slip(tmp_path / "x.png", initial="nope")
