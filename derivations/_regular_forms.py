"""The steady state of the exact theory (Appendix A) in a form regular at phi -> 0,
chi_psi = 0 and chi_gamma = 0, written for floating point: the float-stability rewrites of
Sigma(x) (every difference as a product with the distance from the edge) and the branches
u^- = Sigma K(x, Sigma) the generated kernels evaluate.  The claims of
:mod:`brushsym.derivations.appA_exact_patches` prove these forms equal to the paper's."""

from __future__ import annotations

import sympy as sp

from brushsym.symbolic import special as SF
from brushsym.symbolic import symbols as S
from brushsym.derivations.sect3_exact import regular_K

x, y = S.x, S.y
a, b = S.a, S.b
pg = S.phi_gamma


# --------------------------------------------------------------------------
# the steady state in a form regular at phi -> 0, chi_psi = 0, chi_gamma = 0
# --------------------------------------------------------------------------
# With g = |phi_gamma| and g w = phi_gamma y (w = y sgn phi_gamma, the lateral coordinate towards the
# cambering centre), the arc of the circle from the entry point (x_0, w_0) to x subtends the angle
# g Sigma = atan2(g N, D), N = (x_0 - x)(1 - g w) + g x (w_0 - w), D = (1 - g w)(1 - g w_0) + g^2 x x_0
# (the arctan difference of (28a) written as one atan2; exact claim in the tests of the kernels).
# Every difference x_0 - x, w_0 - w is written as a product with the distance from the edge, so the
# result keeps its relative accuracy near the leading edge and as g -> 0; the distances from the
# lateral edges, b -+ w, are differences of the inputs (w = y sgn phi_gamma), formed before any product.
def _atan_ratio(gg, N, D, atan2c=None):
    if atan2c is not None:
        return atan2c(gg, N, D)
    return sp.atan2(gg * N, D) / gg


def rectangle_regular(atan2c=None):
    """Sigma on the rectangle, region by region (Piecewise: P3, then P2, else P1)."""
    G_ = sp.Abs(pg)
    GW = pg * y  # g w
    GB = G_ * b  # g b
    W = sp.sign(pg) * y  # w
    # g (b - w) and g (b + w), the distances from the edges y = +-b sgn written as differences of the
    # inputs (b - w rounded once, exactly near the edge): g b - g w would lose their digits there
    GBmW, GBpW = G_ * (b - W), G_ * (b + W)
    q = 1 - GW
    # P1: entry (a, w_0) on x = a (56a); 1 - g w_0 = sqrt(Q)
    Q = q ** 2 - pg ** 2 * (a - x) * (a + x)
    rq = sp.sqrt(Q)
    N1 = (a - x) * (q + pg ** 2 * x * (a + x) / (q + rq))
    D1 = q * rq + pg ** 2 * a * x
    # P2: entry (x_0, b) on the edge towards the centre (56b)
    A2 = GBmW * (2 - GW - GB)  # g^2 (x_0^2 - x^2)
    x02 = sp.sqrt(x ** 2 + A2 / pg ** 2)
    dx2p, dx2n = A2 / (pg ** 2 * (x02 + x)), x02 - x  # x > 0: no cancellation; x <= 0: none either
    N2p, N2n = dx2p * q + x * GBmW, dx2n * q + x * GBmW
    D2 = q * (1 - GB) + pg ** 2 * x * x02
    # P3: entry (x_0, -b) on the far edge (56c), x < 0
    A3 = GBpW * (2 + GB - GW)  # g^2 (x^2 - x_0^2)
    x03 = -sp.sqrt(x ** 2 - A3 / pg ** 2)
    dx3 = A3 / (pg ** 2 * (-x - x03))
    N3 = dx3 * q - x * GBpW
    D3 = q * (1 + GB) + pg ** 2 * x * x03
    in3 = sp.And(x < 0, pg ** 2 * x ** 2 > A3)
    in2 = A2 < pg ** 2 * (a - x) * (a + x)
    branches = [(_atan_ratio(G_, N3, D3, atan2c), in3),
                (_atan_ratio(G_, N2p, D2, atan2c), sp.And(in2, x > 0)),
                (_atan_ratio(G_, N2n, D2, atan2c), in2),
                (_atan_ratio(G_, N1, D1, atan2c), True)]
    return dict(Sigma=sp.Piecewise(*branches), branches=branches)


def ellipse_regular(atan2c=None, depth=None):
    """Sigma on the ellipse from the stable root of (69), with the depth
    e = 1 - x^2/a^2 - y^2/b^2 of the point in the patch as the small factor."""
    G_ = sp.Abs(pg)
    GW = pg * y
    q = 1 - GW
    c = 1 - a ** 2 / b ** 2
    e = depth(x, y, a, b) if depth is not None else 1 - x ** 2 / a ** 2 - y ** 2 / b ** 2
    gC = 2 * GW + pg ** 2 * (a ** 2 - x ** 2 - y ** 2)
    GW0 = gC / (1 + sp.sqrt(1 - c * gC))  # g w_0, the stable (69)
    gdw = pg ** 2 * a ** 2 * e / (2 - c * (GW0 + GW))  # g (w_0 - w)
    A0 = a ** 2 * e * (2 - (GW0 + GW)) / (2 - c * (GW0 + GW))  # x_0^2 - x^2
    x0 = sp.sqrt(x ** 2 + A0)
    D = q * (1 - GW0) + pg ** 2 * x * x0
    branches = [(_atan_ratio(G_, (A0 / (x0 + x)) * q + x * gdw, D, atan2c), x > 0),
                (_atan_ratio(G_, (x0 - x) * q + x * gdw, D, atan2c), True)]
    return dict(Sigma=sp.Piecewise(*branches), branches=branches, x0=x0, gw0=GW0)



cg, phi_ = S.chi_gamma, S.phi


def _ediv_special(p, q):
    D = SF.Ediv(p, q)
    return sp.re(D), sp.im(D)


def _sin_over(z):
    return sp.sin(z) / z


def regular_solution(patch, special=True, params="paper", keep_ediv=False):
    """u^- = Sigma K(x, Sigma) on a patch.  ``special``: written with the functions of
    :mod:`brushsym.symbolic.special` (as generated) or with their closed forms; ``params``:
    ``"paper"`` in (phi, chi_gamma) as the paper, ``"spins"`` in (phi_gamma, phi_psi)."""
    branches = regular_branches(patch, special, params, keep_ediv)
    Sig = sp.Piecewise(*[(sg, c) for sg, _, c in branches])
    u = sp.Matrix([sp.Piecewise(*[(ub[i], c) for _, ub, c in branches]) for i in range(2)])
    return Sig, u


def regular_branches(patch, special=True, params="paper", keep_ediv=False):
    """[(Sigma_i, u_i, condition_i)]: the regular steady state branch by branch (a Piecewise
    at the top, so that each output of a kernel is one branch per region)."""
    at = SF.Atan2c if special else None
    if patch == "rectangle":
        br = rectangle_regular(atan2c=at)["branches"]
    else:
        br = ellipse_regular(atan2c=at, depth=SF.EllipseDepth if special else None)["branches"]
    kw = dict(ediv=_ediv_special, sinc=SF.Sinc) if special else {}
    if keep_ediv:  # closed forms for all but Ediv (which has its own tests)
        kw = dict(ediv=_ediv_special, sinc=_sin_over)
    out = []
    for Sig, cond in br:
        if params == "paper":
            Sig, cond = Sig.subs(pg, cg * phi_), sp.sympify(cond).subs(pg, cg * phi_)
            K = regular_K(Sig, phi=phi_, phi_psi=(1 - cg) * phi_, **kw)
        else:
            K = regular_K(Sig, **kw)
        out.append((Sig, Sig * K, cond))
    return out
