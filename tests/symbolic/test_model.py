"""Model objects of Sect. 2 and the symbolic method of characteristics."""

import pytest
import sympy as sp

from brushsym.symbolic import model as M
from brushsym.symbolic import symbols as S
from brushsym.symbolic.characteristics import TransportSystem
from brushsym.errors import InputError, require


def test_tensors_and_velocity_field():
    assert M.spin_tensor() == sp.Matrix([[0, -S.phi], [S.phi, 0]])
    assert M.camber_tensor() == sp.Matrix([[0, S.phi_gamma], [-S.phi_gamma, 0]])
    v = M.velocity_field()
    # the field vanishes at the cambering centre (0, 1/phi_gamma), Eq. (22)
    assert v.subs({S.x: 0, S.y: 1 / S.phi_gamma}) == sp.zeros(2, 1)
    # solenoidal (footnote 13)
    assert sp.simplify(v[0].diff(S.x) + v[1].diff(S.y)) == 0


def test_rotation_matrices_are_orthogonal_and_compose():
    R = M.rotation_camber
    t1, t2 = sp.symbols("t1 t2", real=True)
    assert sp.simplify(R(t1) * R(t1).T) == sp.eye(2)
    assert sp.simplify(R(t1) * R(t2) - R(t1 + t2)) == sp.zeros(2)


def test_transition_matrix_reduces_to_rotation_for_constant_spin():
    Phi = M.transition_camber(lambda _s: S.phi_gamma, S.varsigma, 0, S.rho1).doit()
    assert sp.simplify(Phi - M.rotation_camber()) == sp.zeros(2)


def test_micro_sliding_velocity_of_undeformed_bristles_is_the_rigid_slip():
    # u = 0: v_s = -sigma - A_phi x, Eq. (1)
    vs = M.micro_sliding_velocity(sp.zeros(2, 1))
    xv = sp.Matrix([S.x, S.y])
    assert sp.expand(vs - (-S.sigma - M.spin_tensor() * xv)) == sp.zeros(2, 1)
    # u_y = c (a - x) solves the classic PDE for sigma_y = c, phi = 0, and not for -c
    c = sp.Symbol("c", real=True)
    u = sp.Matrix([0, c * (S.a - S.x)])
    assert M.classic_pde_residual_x(u, sigma=sp.Matrix([0, c]), phi=0) == sp.zeros(2, 1)
    assert M.classic_pde_residual_x(u, sigma=sp.Matrix([0, -c]), phi=0) != sp.zeros(2, 1)


def test_transport_system_solution_satisfies_its_pde():
    # a small system with non-zero M and g: u_s + u_xi = M u + g
    xi, eta, s = S.xi, S.eta, S.s
    c = sp.Symbol("c", real=True, nonzero=True)
    system = TransportSystem(coords=(xi, eta), velocity=sp.Matrix([1, 0]),
                             M=sp.Matrix([[0, -c], [c, 0]]), g=sp.Matrix([xi, eta]))
    sol = system.solve([0, S.rho2], S.rho1, [0, 0])
    u = system.invert(sol, [S.rho1, S.rho2])
    assert system.residual(u).applyfunc(lambda e: sp.simplify(sp.expand_trig(e))) == sp.zeros(2, 1)
    assert sp.simplify(u.subs(xi, 0)) == sp.zeros(2, 1)


def test_require_names_condition_and_equation():
    with pytest.raises(InputError, match=r"condition a > 0 violated, Eq\. \(55\): a = -1"):
        require(False, "a > 0", "55", "a = -1")
    require(True, "a > 0", "55")


# --- the constitutive law (7) with a general stiffness matrix (8) -----------------------------------
def _fresh(claim_id):
    """The registered claim, to be built afresh (its body is not shared with the registry's)."""
    import dataclasses

    from brushsym.verification.claims import REGISTRY
    return dataclasses.replace(REGISTRY.get(claim_id), _body=None, _check_uses=None)


def test_shear_stress_with_a_general_stiffness_matrix():
    u = sp.Matrix([S.x, S.y])
    q = M.shear_stress(u)
    assert sp.expand(q[0] - (S.kxx * S.x + S.kxy * S.y)) == 0
    assert sp.expand(q[1] - (S.kyx * S.x + S.kyy * S.y)) == 0
    assert M.stiffness_matrix() != M.stiffness_matrix().T  # k_xy and k_yx are independent symbols


def test_constitutive_law_claim_is_proved():
    from brushsym.verification.verify import run_claim
    r = run_claim(_fresh("model.constitutive_law"))
    assert r.ok and r.status == "proved", [(c.name, c.detail) for c in r.checks if not c.ok]


@pytest.mark.parametrize("claim_id", ["model.constitutive_law", "model.sliding_indicator"])
def test_transposed_stiffness_in_the_constitutive_law_fails_the_claim(monkeypatch, claim_id):
    """K u replaced by K^T u in (7): the claims checking (7)-(8) with a general K_t must fail."""
    from brushsym.verification.verify import run_claim

    def transposed(u, K=None):
        K = M.stiffness_matrix() if K is None else K
        return K.T * u

    monkeypatch.setattr(M, "shear_stress", transposed)
    r = run_claim(_fresh(claim_id))
    assert not r.ok and r.status == "FAILED"
    assert any("(7)" in c.name or "(8)" in c.name for c in r.checks if not c.ok)


def test_swapped_off_diagonal_entries_of_8_fail_the_claim(monkeypatch):
    from brushsym.verification.verify import run_claim

    def swapped(isotropic=False):
        return S.k * sp.eye(2) if isotropic else sp.Matrix([[S.kxx, S.kyx], [S.kxy, S.kyy]])

    monkeypatch.setattr(M, "stiffness_matrix", swapped)
    r = run_claim(_fresh("model.constitutive_law"))
    assert not r.ok
    assert any("unit deflections" in c.name for c in r.checks if not c.ok)


def test_the_transposed_law_would_pass_with_a_symmetric_stiffness():
    """Why a general K_t is needed: with k_xy = k_yx the transposed law is indistinguishable."""
    u = sp.Matrix([S.x, S.y])
    sym = {S.kyx: S.kxy}
    K = M.stiffness_matrix()
    assert (K * u - K.T * u).subs(sym) == sp.zeros(2, 1)
    assert (K * u - K.T * u) != sp.zeros(2, 1)


def test_exact_pde_claim_fails_with_a_wrong_camber_ratio(monkeypatch):
    """chi_gamma = 1 + chi_psi instead of 1 - chi_psi in the default velocity field of (1)."""
    from brushsym.verification.verify import run_claim
    assert run_claim(_fresh("model.exact_pde")).ok
    monkeypatch.setattr(M, "exact_pde_residual", lambda u: M.micro_sliding_velocity(
        u, vbar=M.velocity_field(None, (1 + S.chi_psi) * S.phi)))
    r = run_claim(_fresh("model.exact_pde"))
    assert not r.ok and "(15)" in r.checks[0].name
