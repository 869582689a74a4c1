"""Core model objects of Sect. 2 of the paper.

Each function returns a SymPy object and names the equation it implements.
They are the single definitions used by the derivations, the checks, the
generated code and the documentation.

Each function implementing a numbered equation is marked with
:func:`brushsym.verification.claims.implements`: calling it while a claim is built or
checked records that the claim *exercises* that equation (the coverage
listing shows it), as opposed to merely citing it.
"""

import sympy as sp

from . import symbols as S
from ..verification.claims import REGISTRY, implements, note_use

E_X = sp.Matrix([1, 0])


@implements("2b")
def spin_tensor(phi=S.phi):
    """Spin tensor :math:`\\mathbf{A}_\\varphi`, Eq. (2b)."""
    return sp.Matrix([[0, -phi], [phi, 0]])


@implements("2c")
def camber_tensor(phi_gamma=S.phi_gamma):
    """Camber tensor :math:`\\mathbf{A}_{\\varphi_\\gamma}`, Eq. (2c)."""
    return sp.Matrix([[0, phi_gamma], [-phi_gamma, 0]])


def turn_tensor(phi_psi=S.phi_psi):
    """Turning tensor :math:`\\mathbf{A}_{\\varphi_\\psi} = \\chi_\\psi \\mathbf{A}_\\varphi`
    (text after Eq. 16), written with :math:`\\varphi_\\psi = \\chi_\\psi\\varphi`."""
    return spin_tensor(phi_psi)


@implements("2a")
def velocity_field(xv=None, phi_gamma=S.phi_gamma):
    """Nondimensional tangential velocity field of the bristles, Eq. (2a):
    :math:`\\bar{\\boldsymbol v}_t = -\\hat{\\boldsymbol e}_x + \\mathbf{A}_{\\varphi_\\gamma}\\boldsymbol x`."""
    if xv is None:
        xv = sp.Matrix([S.x, S.y])
    return -E_X + camber_tensor(phi_gamma) * xv


def classic_velocity_field():
    """Velocity field of the classic theory (Sect. 4.1): :math:`\\bar{\\boldsymbol v}_t \\simeq -\\hat{\\boldsymbol e}_x`."""
    return -E_X


@implements("21a")
def rotation_camber(varsigma=S.varsigma, phi_gamma=S.phi_gamma):
    """Camber rotation matrix :math:`\\mathbf{R}_{\\varphi_\\gamma}(\\varsigma)`, Eq. (21a)."""
    c, sn = sp.cos(phi_gamma * varsigma), sp.sin(phi_gamma * varsigma)
    return sp.Matrix([[c, sn], [-sn, c]])


@implements("21b")
def rotation_turn(varsigma=S.varsigma, phi_psi=S.phi_psi):
    """Turning rotation matrix :math:`\\mathbf{R}_{\\varphi_\\psi}(\\varsigma)`, Eq. (21b)."""
    c, sn = sp.cos(phi_psi * varsigma), sp.sin(phi_psi * varsigma)
    return sp.Matrix([[c, -sn], [sn, c]])


@implements("18a")
def transition_camber(phi_gamma_of_s, varsigma, varsigma_tilde, s0, dummy=None):
    """Transition matrix :math:`\\boldsymbol\\Phi_{\\varphi_\\gamma}(\\varsigma,\\tilde\\varsigma)`, Eq. (18a),
    for a camber spin given as a function of the travelled distance."""
    t = dummy or sp.Dummy("t")
    ang = sp.Integral(phi_gamma_of_s(t + s0), (t, varsigma_tilde, varsigma))
    return sp.Matrix([[sp.cos(ang), sp.sin(ang)], [-sp.sin(ang), sp.cos(ang)]])


@implements("18b")
def transition_turn(phi_psi_of_s, varsigma, varsigma_tilde, s0, dummy=None):
    """Transition matrix :math:`\\boldsymbol\\Phi_{\\varphi_\\psi}(\\varsigma,\\tilde\\varsigma)`, Eq. (18b)."""
    t = dummy or sp.Dummy("t")
    ang = sp.Integral(phi_psi_of_s(t + s0), (t, varsigma_tilde, varsigma))
    return sp.Matrix([[sp.cos(ang), -sp.sin(ang)], [sp.sin(ang), sp.cos(ang)]])


def stiffness_matrix(isotropic=False):
    """Tangential stiffness matrix :math:`\\mathbf K_t`, Eq. (8); ``isotropic`` gives
    :math:`k\\mathbf I` (Sect. 4)."""
    if isotropic:  # the special case of Sect. 4: it cannot tell k_xy from k_yx, so (8) is not exercised
        return S.k * sp.eye(2)
    note_use(("8",))
    return sp.Matrix([[S.kxx, S.kxy], [S.kyx, S.kyy]])


REGISTRY.implementations.setdefault("8", []).append("brushsym.symbolic.model.stiffness_matrix")


@implements("7")
def shear_stress(u, K=None):
    """Constitutive law :math:`\\boldsymbol q_t = \\mathbf K_t \\boldsymbol u_t`, Eq. (7)."""
    if K is None:
        K = stiffness_matrix()
    return K * u


@implements("14")
def sliding_deflection(qz, s_hat, K=None, mu=S.mu):
    """Deflection on the friction bound, the BC (14) from adhesion to sliding:
    :math:`\\boldsymbol u_t^{(s)} = \\mathbf K_t^{-1}\\mu q_z \\hat{\\boldsymbol s}_t`."""
    if K is None:
        K = stiffness_matrix()
    return K.inv() * mu * qz * s_hat


@implements("1")
def micro_sliding_velocity(u, xv=None, s=S.s, sigma=S.sigma, phi=S.phi,
                           chi_psi=S.chi_psi, vbar=None):
    """Nondimensional micro-sliding velocity, Eq. (1):

    .. math::
        \\bar{\\boldsymbol v}_s = -\\boldsymbol\\sigma - \\mathbf A_\\varphi(\\boldsymbol x + \\chi_\\psi \\boldsymbol u_t)
        + \\partial_s \\boldsymbol u_t + (\\bar{\\boldsymbol v}_t\\cdot\\nabla_t)\\boldsymbol u_t .

    ``u`` is a 2-vector of expressions in ``x, y, s``; ``vbar`` defaults to the
    exact velocity field (2a) with :math:`\\varphi_\\gamma = \\chi_\\gamma\\varphi`,
    :math:`\\chi_\\gamma = 1-\\chi_\\psi`.
    """
    if xv is None:
        xv = sp.Matrix([S.x, S.y])
    if vbar is None:
        vbar = velocity_field(xv, (1 - chi_psi) * phi)
    transport = u.diff(s) + vbar[0] * u.diff(xv[0]) + vbar[1] * u.diff(xv[1])
    return -sigma - spin_tensor(phi) * (xv + chi_psi * u) + transport


@implements("15")
def exact_pde_residual(u, xv=None, s=S.s, sigma=S.sigma, phi=S.phi, chi_psi=S.chi_psi):
    """Residual of the exact-theory PDE (15), i.e. :math:`\\bar{\\boldsymbol v}_s` of (1)
    under vanishing sliding; zero iff ``u`` solves (15)."""
    return micro_sliding_velocity(u, xv, s, sigma, phi, chi_psi)


def classic_pde_residual_x(u, xv=None, s=S.s, sigma=S.sigma, phi=S.phi):
    """Residual of the classic PDE in patch coordinates: Eq. (1) with
    :math:`\\bar{\\boldsymbol v}_t=-\\hat{\\boldsymbol e}_x` and :math:`\\chi_\\psi = 0` (Sect. 4.1)."""
    return micro_sliding_velocity(u, xv, s, sigma, phi, 0, vbar=classic_velocity_field())


@implements("39")
def classic_pde_residual_xi(u, xi=S.xi, eta=S.eta, s=S.s, sigma=S.sigma, phi=S.phi, xL=None):
    """Residual of the classic PDE (39) in the local coordinates (37):

    .. math:: \\partial_s\\boldsymbol u_t + \\partial_\\xi \\boldsymbol u_t - \\boldsymbol\\sigma
        - \\mathbf A_\\varphi [x_\\mathscr{L}(\\eta)-\\xi,\\ \\eta]^\\mathrm{T}.
    """
    return u.diff(s) + u.diff(xi) - classic_rhs_xi(xi, eta, sigma, phi, xL)


@implements("39")
def classic_rhs_xi(xi=S.xi, eta=S.eta, sigma=S.sigma, phi=S.phi, xL=None):
    """Right-hand side of (39): :math:`\\boldsymbol\\sigma + \\mathbf A_\\varphi[x_\\mathscr{L}(\\eta)-\\xi,\\ \\eta]^\\mathrm{T}`."""
    if xL is None:
        xL = S.x_L(eta)
    return sigma + spin_tensor(phi) * sp.Matrix([xL - xi, eta])


@implements("12")
def sliding_indicator(u, qz, K=None, mu=S.mu):
    """Implicit sliding edge function :math:`\\gamma_\\mathscr{S} = \\|\\mathbf K_t\\boldsymbol u_t\\| - \\mu q_z`, Eq. (12)."""
    q = shear_stress(u, K)
    return sp.sqrt(q[0] ** 2 + q[1] ** 2) - mu * qz
