"""Model objects of Sect. 2 and the symbolic method of characteristics."""

import pytest
import sympy as sp

from brushsym import model as M
from brushsym import symbols as S
from brushsym.characteristics import TransportSystem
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
