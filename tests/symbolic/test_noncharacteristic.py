"""Appendix B.1: det J of (19) for the BC and the IC, the classification of the boundary (9) and the
area element. Each kind of check is shown failing on a deliberately wrong formula."""

import re

import mpmath
import numpy as np
import pytest
import sympy as sp

from brushsym.sphinx.plots import appB_noncharacteristic as P
from brushsym.symbolic import symbols as S
from brushsym.verification.checks import (
    Counterexample,
    Domain,
    ExactEqual,
    ExactSign,
    ExactZero,
    NumericCompare,
)
from brushsym.verification.claims import REGISTRY
from brushsym.errors import InputError
from brushsym.verification.verify import run_claims

REGISTRY.load()
import brushsym.derivations.appB_noncharacteristic as N  # noqa: E402
from brushsym.derivations.appA_exact_patches import g, on_side  # noqa: E402

r1, r2, vs = S.rho1, S.rho2, S.varsigma
x, y, a, b, pg = S.x, S.y, S.a, S.b, S.phi_gamma


# --------------------------------------------------------------------------
# exact: (70)-(75) for arbitrary data and fields
# --------------------------------------------------------------------------
def test_det_J0_is_the_flux_71_and_a_wrong_normal_fails():
    det = N.J0(sp.Matrix([N.X0f, N.Y0f]), r1, N.general_velocity).det()
    assert ExactEqual("(71)", det, N.flux_paper()).run().ok
    # nu_L with the wrong sign (the outward normal of a counter-clockwise edge) gives -det
    v = N.general_velocity(N.X0f, N.Y0f, r1)
    wrong = ((v - N.v_L()).T * (-N.nu_L()))[0]
    r = ExactEqual("(71) with -nu_L", det, wrong).run()
    assert not r.ok and "does not reduce to 0" in r.detail
    # forgetting the edge velocity v_L of (72a) fails too
    r = ExactEqual("(71) without v_L", det, (v.T * N.nu_L())[0]).run()
    assert not r.ok


def test_taylor_remainder_does_not_enter_J0():
    """J(rho, 0) depends on the data and on v(x_0, s_0) only: the arbitrary remainder R drops out."""
    J0 = N.J0(sp.Matrix([N.X0f, N.Y0f]), r1, N.general_velocity)
    names = {f.func.__name__ for f in J0.atoms(sp.core.function.AppliedUndef)}
    assert names == {"x_0", "y_0", "vbar_x", "vbar_y"}
    assert J0[2, :] == sp.Matrix([[1, 0, 1]])


def test_ic_det_is_one_and_wrong_data_fail():
    J0 = N.J0(sp.Matrix([r1, r2]), sp.Integer(0), N.general_velocity)
    assert ExactEqual("(75)", J0.det(), 1).run().ok
    # the data x_0 = (rho_1, 2 rho_2) (a stretched IC curve) has det J_0 = 2
    J2 = N.J0(sp.Matrix([r1, 2 * r2]), sp.Integer(0), N.general_velocity)
    assert not ExactEqual("stretched", J2.det(), 1).run().ok
    # s_0 = rho_1 with x_0 = rho (a BC-like parametrisation of a 2D data set) is characteristic-free too,
    # but its determinant is not 1
    J3 = N.J0(sp.Matrix([r1, r2]), r1, N.general_velocity)
    assert not ExactEqual("s_0 = rho_1", J3.det(), 1).run().ok


def test_boundary_velocity_tangential_part_drops_out_but_normal_part_does_not():
    det = N.J0(sp.Matrix([N.X0f, N.Y0f]), r1, N.general_velocity).det()
    lam = sp.Function("lambda", real=True)(r1, r2)
    normal_shift = det.subs({N.X0f.diff(r1): N.X0f.diff(r1) - lam * N.Y0f.diff(r2),
                             N.Y0f.diff(r1): N.Y0f.diff(r1) + lam * N.X0f.diff(r2)}, simultaneous=True)
    assert not ExactEqual("normal shift", normal_shift, det).run().ok


def test_liouville_and_a_wrong_divergence():
    assert ExactZero("Liouville", N.liouville_residual).run().ok
    # explicit non-solenoidal example: the flow of v = c x, x = exp(c varsigma) x_B(rho_2), div v = 2c
    c = sp.Symbol("c", positive=True)
    xB = sp.Matrix([sp.Function("x_0", real=True)(r2), sp.Function("y_0", real=True)(r2)])
    J = N.jacobian(sp.exp(c * vs) * xB, vs + r1)
    det = J.det()
    assert ExactZero("d det/d varsigma = 2c det", sp.diff(det, vs) - 2 * c * det).run().ok
    assert not ExactZero("d det/d varsigma = c det", sp.diff(det, vs) - c * det).run().ok
    assert not ExactZero("det J constant", sp.expand(det - det.subs(vs, 0))).run().ok


def test_fixed_s_area_element_and_a_wrong_chain_rule():
    assert ExactZero("fixed s", N.fixed_s_residual).run().ok
    Xf = [sp.Function(n, real=True)(r1, r2, vs) for n in ("X", "Y")]
    rr = sp.Symbol("r", real=True)
    Xs = [F.subs({r1: S.s - rr, vs: rr}, simultaneous=True) for F in Xf]
    M2 = sp.Matrix([[F.diff(r2), F.diff(rr)] for F in Xs])
    # the 2x2 Jacobian of (rho_2, varsigma) at fixed rho_1 instead of fixed s
    wrong = sp.Matrix([[F.diff(r2), F.diff(vs)] for F in Xf]).det()
    r = ExactZero("fixed rho_1", (M2.det() - wrong.subs({r1: S.s - rr, vs: rr}, simultaneous=True)).doit()).run()
    assert not r.ok


# --------------------------------------------------------------------------
# sign analysis on the patches
# --------------------------------------------------------------------------
def test_rectangle_dets_and_classification():
    dets = N.rectangle_det()
    assert sp.expand(dets["x = a"] - (1 - pg * y)) == 0
    assert sp.expand(dets["y = b"] - pg * x) == 0
    assert sp.expand(dets["x = -a"] - (-1 + pg * y)) == 0
    assert sp.expand(dets["y = -b"] + pg * x) == 0
    for sgn in (1, -1):
        assert ExactSign("front leading", on_side(dets["x = a"], sgn), "positive").run().ok
        # a wrong formula (the sign of the spin term flipped) is not decided positive under (54)
        wrong = on_side(1 + pg * y, sgn)
        assert not ExactSign("wrong front", wrong, "positive").run().ok
    # the classic lateral side is neutral, not leading
    classic = N.rectangle_det(N.classic_velocity)
    assert not ExactSign("classic lateral side leading", classic["y = b"], "positive").run().ok
    assert ExactSign("classic lateral side neutral", classic["y = b"], "zero").run().ok


def test_large_spin_counterexample_needs_large_spin():
    dets = N.rectangle_det()
    pt_big = {a: sp.Rational(3, 40), b: sp.Rational(1, 20), pg: 30, y: sp.Rational(1, 25)}
    assert Counterexample("front leading, b phi = 3/2", -dets["x = a"], pt_big, [], inequality=True).run().ok
    # under (54), b phi_gamma = 1/2, the statement holds: no counterexample at y = b
    pt_small = {a: sp.Rational(3, 40), b: sp.Rational(1, 20), pg: 10, y: sp.Rational(1, 20)}
    r = Counterexample("front leading, b phi = 1/2", -dets["x = a"], pt_small, [], inequality=True).run()
    assert not r.ok and r.status == "FAILED"


def test_ellipse_det_and_a_wrong_bracket():
    det = N.ellipse_det()
    th = N.theta
    assert ExactEqual("ellipse", det, sp.cos(th) * (b + pg * (a ** 2 - b ** 2) * sp.sin(th))).run().ok
    assert not ExactEqual("wrong", det, sp.cos(th) * (b + pg * (b ** 2 - a ** 2) * sp.sin(th))).run().ok
    classic = N.ellipse_det(N.classic_velocity)
    assert sp.simplify(classic - b * sp.cos(th)) == 0
    # the front half has a trailing part when a^2 > b(b + 1/phi_gamma), not when it holds
    bad = {a: sp.Rational(3, 20), b: sp.Rational(1, 20), pg: 10, th: sp.atan2(-4, 3)}
    assert Counterexample("front leading", -det, bad, [], inequality=True).run().ok
    good = {a: sp.Rational(3, 40), b: sp.Rational(1, 20), pg: 3, th: sp.atan2(-4, 3)}
    assert not Counterexample("front leading", -det, good, [], inequality=True).run().ok


# --------------------------------------------------------------------------
# numeric: finite differences of the integrated characteristic map
# --------------------------------------------------------------------------
def _fd_check(closed, n=1):
    return N._fd_compare("fd", closed, lambda p: N._rect_boundary_mp("x = a", p[a], p[b]),
                         {r2: (-0.04, 0.04), a: (0.06, 0.1), b: (0.05, 0.08), pg: (-30.0, 30.0)}, n=n)


def test_fd_det_matches_the_closed_form_and_rejects_a_wrong_one():
    closed = N.rectangle_det()["x = a"].subs(y, r2)
    r = _fd_check(closed).run()
    assert r.ok and r.data["worst"] < 1e-25, r.detail
    r = _fd_check(1 - 2 * pg * r2).run()  # wrong factor
    assert not r.ok and r.status == "FAILED"


def test_fd_det_classic_and_conservation_along_the_characteristic():
    with mpmath.workdps(30):
        one = N.fd_det_J(lambda r: (mpmath.mpf("0.075"), r), mpmath.mpf("0.01"), 0, mpmath.mpf("0.04"))
        assert abs(one - 1) < 1e-25
        # the determinant at two distances along the same characteristic agrees (solenoidal field)
        bd = lambda r: (mpmath.mpf("0.075") * mpmath.cos(r), mpmath.mpf("0.05") * mpmath.sin(r))  # noqa: E731
        d1 = N.fd_det_J(bd, mpmath.mpf("0.3"), 12, mpmath.mpf("0.01"))
        d2 = N.fd_det_J(bd, mpmath.mpf("0.3"), 12, mpmath.mpf("0.05"))
        assert abs(d1 - d2) < 1e-25 and abs(d1) > 1e-3


def test_area_factor_is_one_and_the_unit_element_is_wrong():
    with mpmath.workdps(30):
        args = ("ellipse", mpmath.mpf("0.075"), mpmath.mpf("0.05"), mpmath.mpf(8), mpmath.mpf("0.01"),
                mpmath.mpf("-0.02"))
        assert abs(N.mp_area_factor(*args) - 1) < 1e-15
        # d rho_2 d varsigma without det J_0 (the classic element) is not the area element here
        chk = NumericCompare("unit element", sp.Integer(1),
                             lambda p: [N.mp_area_factor(*args, det_J0=lambda e, x0, y0: 1)],
                             Domain({}), n=1, dps=30, tol=sp.Float("1e-12"))
        assert not chk.run().ok


def test_area_factor_refuses_a_stencil_across_two_regions():
    # a point on the circle C2 through the corner (a, b): the entry edge changes there
    A_, B_, G_ = mpmath.mpf("0.075"), mpmath.mpf("0.05"), mpmath.mpf(8)
    R2 = mpmath.sqrt((B_ - 1 / G_) ** 2 + A_ ** 2)
    px = mpmath.mpf("0.03")
    py = 1 / G_ - mpmath.sqrt(R2 ** 2 - px ** 2)
    with mpmath.workdps(30), pytest.raises(InputError, match=r"Eq\. \(57\)"):
        N.mp_area_factor("rectangle", A_, B_, G_, px, py, h=mpmath.mpf(10) ** -6)


def test_characteristic_integrals_recover_area_and_moment():
    with mpmath.workdps(30):
        A_, B_, G_ = mpmath.mpf("0.075"), mpmath.mpf("0.05"), mpmath.mpf(3)
        area, mom = N.characteristic_integrals("ellipse", A_, B_, G_)
        assert abs(area - mpmath.pi * A_ * B_) < 1e-28
        assert abs(mom - mpmath.pi * A_ ** 3 * B_ / 4) < 1e-30
        assert abs(mom - mpmath.pi * A_ * B_ ** 3 / 4) > 1e-6  # not the other moment


# --------------------------------------------------------------------------
# figure
# --------------------------------------------------------------------------
@pytest.mark.slow  # draws six panels (about 8 s)
def test_figure_boundary(tmp_path):
    path = tmp_path / "nc.png"
    text = P.figure_noncharacteristic_boundary(path, n_markers=16)
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
    m = re.search(r"in this call is ([0-9.eE+-]+)", text)
    assert m and float(m.group(1)) < 1e-6, text
    assert "a = 0.075 m" in text and "b = 0.05 m" in text
    # classification reported per panel: the classic rectangle has neutral lateral sides, the strong
    # spins four neutral points
    assert re.search(r"rectangle, phi_gamma = 0 1/m: 100 of 400 boundary samples leading, 200 neutral", text)
    assert re.search(r"rectangle, phi_gamma = 30 1/m: .*?, 4 neutral points", text)
    assert re.search(r"ellipse, phi_gamma = 18 1/m: .*?, 4 neutral points", text)


def test_boundary_det_signs_match_the_paper_edges():
    pos, xs, ys, det = P.boundary_det("rectangle", 3.0)
    front = np.isclose(xs, P.A)
    assert np.all(det[front] > 0) and np.all(det[np.isclose(xs, -P.A)] < 0)
    top = np.isclose(ys, P.B)
    assert np.all(det[top & (xs > 0)] > 0) and np.all(det[top & (xs < 0)] < 0)
    pos, xs, ys, det = P.boundary_det("ellipse", 3.0)
    assert np.all((det > 0) == (xs > 0))


# --------------------------------------------------------------------------
# the claims
# --------------------------------------------------------------------------
@pytest.mark.slow
def test_claims_pass():
    results = run_claims(["noncharacteristic.*"])
    assert len(results) == 7
    for r in results:
        assert r.ok, (r.id, [(c.name, c.detail) for c in r.checks if not c.ok])
    erratum = [r for r in results if REGISTRY.get(r.id).erratum]
    assert not erratum


@pytest.mark.parametrize("A_, B_, G_", [("0.075", "0.05", "3"), ("0.2", "0.05", "10")])
def test_rectangle_characteristic_integrals(A_, B_, G_):
    """(0.2, 0.05, 10) has a^2 > 4b/phi_gamma: some characteristics entering through y = b leave
    through y = -b."""
    with mpmath.workdps(30):
        A_, B_, G_ = map(mpmath.mpf, (A_, B_, G_))
        area, mom = N.characteristic_integrals("rectangle", A_, B_, G_)
        assert abs(area - 4 * A_ * B_) < 1e-27 and abs(mom - 4 * A_ ** 3 * B_ / 3) < 1e-28


def test_rectangle_characteristic_integrals_with_a_wrong_exit(monkeypatch):
    """Taking the mirror image (-x_0, b) as the exit of every characteristic entering through y = b
    ignores those that dip below the patch: the area is then wrong."""
    exit_time = N._rectangle_exit_time

    def mirror_exit(xe, ye, A_, B_, G_):
        if ye == B_ and xe > 0:
            return 2 * mpmath.atan(xe / (1 / G_ - B_)) / G_
        return exit_time(xe, ye, A_, B_, G_)

    monkeypatch.setattr(N, "_rectangle_exit_time", mirror_exit)
    with mpmath.workdps(30):
        A_, B_, G_ = mpmath.mpf("0.2"), mpmath.mpf("0.05"), mpmath.mpf(10)
        assert abs(N.characteristic_integrals("rectangle", A_, B_, G_)[0] - 4 * A_ * B_) > 1e-6
        A_, G_ = mpmath.mpf("0.075"), mpmath.mpf(3)  # no dip: the mirror image is the exit
        assert abs(N.characteristic_integrals("rectangle", A_, B_, G_)[0] - 4 * A_ * B_) < 1e-27
