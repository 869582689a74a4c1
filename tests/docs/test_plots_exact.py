"""The figures of the exact theory: they are written, and the closed forms
(generated evaluators, circles, regions) agree with the independent
arbitrary-precision solver on them."""

import re

from support import check_png as _check_png
from brushsym.sphinx.plots import appA_exact, exact_common
from brushsym.sphinx.plots import sect3_exact as plots_exact

TOL = 1e-12  # m: closed form and independent solver at the same points
TOL_ROOTS = 1e-10  # m: roots located by Brent's method (xtol 1e-12) on both


def _reported(text):
    m = re.search(r"the largest difference between closed form and independent computation in "
                  r"this call[^.]*? is ([0-9.eE+-]+) m", text, re.IGNORECASE)
    assert m, text
    return float(m.group(1))


def _check_inputs(text):
    assert "a = 0.075 m" in text and "b = 0.05 m" in text and "chi_gamma = 0.9" in text


def test_figure_exact_circles(tmp_path):
    path = tmp_path / "circles.png"
    text = plots_exact.figure_exact_circles(path)
    _check_png(path)
    _check_inputs(text)
    assert "phi_gamma = 12 1/m" in text and "b*|phi_gamma| = 0.6" in text
    assert _reported(text) < TOL


def test_figure_exact_regions(tmp_path):
    path = tmp_path / "regions.png"
    text = appA_exact.figure_exact_regions(path)
    _check_png(path)
    _check_inputs(text)
    assert "phi = +-3.33 1/m" in text
    m = re.search(r"classifications disagree is ([0-9.]+) \((\d+) of (\d+)\)", text)
    assert m, text
    assert float(m.group(1)) == 0 and m.group(2) == "0" and int(m.group(3)) >= 500
    # every region is sampled for both signs of phi_gamma
    for sign in "+-":
        c = re.search(rf"phi_gamma = \{sign}2.997 1/m: (\d+)/(\d+)/(\d+) points in P1/P2/P3", text)
        assert c and all(int(v) > 0 for v in c.groups()), text
    s = re.search(r"largest difference of Sigma .*? is ([0-9.eE+-]+) m", text)
    assert s and float(s.group(1)) < TOL, text


def test_figure_exact_steady_field(tmp_path):
    path = tmp_path / "field.png"
    text = appA_exact.figure_exact_steady_field(path)
    _check_png(path)
    _check_inputs(text)
    assert "sigma_y = 0.05" in text and "phi = 3.33 1/m" in text and "phi = -3.33 1/m" in text
    assert _reported(text) < TOL


def test_figure_exact_travelling_edge(tmp_path):
    path = tmp_path / "edge.png"
    text = plots_exact.figure_exact_travelling_edge(path)
    _check_png(path)
    _check_inputs(text)
    assert "s = 0.25a, 0.5a, 1a, 1.5a, 2a" in text
    m = re.search(r"Roots found: (\d+) from the independent solver, (\d+) from the closed form, "
                  r"(\d+) unmatched", text)
    assert m, text
    assert m.group(1) == m.group(2) and int(m.group(1)) >= 30 and m.group(3) == "0"
    assert _reported(text) < TOL_ROOTS


def test_closed_form_regions_follow_the_edges_of_the_solver():
    """A few points of each region (57), for both signs of phi_gamma, classified by
    Gamma (58)-(59) and by the edge the independent solver crosses."""
    a, b = exact_common.A, exact_common.B
    for sg in (1, -1):
        phi = sg * exact_common.PHI
        pg = exact_common.CHI_GAMMA * phi
        ref = exact_common._reference("rectangle", 0.0, 0.0, phi, exact_common.CHI_GAMMA, a, b)
        for x, y, region in [(0.0, 0.0, 1), (0.0, 0.048 * sg, 2), (-0.07, -0.049 * sg, 3),
                             (-0.07, 0.049 * sg, 2), (0.07, -0.049 * sg, 1)]:
            assert exact_common._regions_closed_form(x, y, pg, a, b) == region, (sg, x, y)
            edge = ref.solve(x, y).edge
            assert exact_common._region_of_edge(edge, pg) == region, (sg, x, y, edge)


def test_the_former_home_still_names_the_appendix_figures():
    assert plots_exact.figure_exact_regions is appA_exact.figure_exact_regions
    assert plots_exact.figure_exact_steady_field is appA_exact.figure_exact_steady_field
    assert plots_exact.A == exact_common.A
