"""The arm's dynamics: identities of M, C, g, energy in free motion, and the generated module.

Independent values only: the textbook's two-link M typed by hand, Lagrange's equations as SymPy's
``LagrangesMethod`` forms them (a second derivation path), finite differences for Mdot, and the
total energy by a hand-typed formula. MuJoCo's side is in ``tests/test_mujoco.py``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from scara_course import Scara
from scara_course.arm import _codegen_dynamics
from scara_course.arm import symbolic_dynamics as dyn
from scara_course.arm.dynamics import LinkParameters
from scara_course.errors import InputTypeError, InputValueError

RNG = np.random.default_rng(27)
N = 200
Q = np.column_stack([RNG.uniform(-math.pi, math.pi, (N, 2)), RNG.uniform(0.0, 0.3, N)])
QD = RNG.normal(0.0, 2.0, (N, 3))
OTHER = Scara(a1=0.4, a2=0.3, d1=0.25, link_parameters=LinkParameters(7.0, 5.0, 2.0, 0.3, 0.7, 0.11, 0.07, 0.004, 9.7))


def test_mass_matrix_is_the_textbooks_two_link_form():
    # Spong, Hutchinson & Vidyasagar's planar elbow arm with the quill's mass at the tip, typed by hand
    m1, m2, m3, c1, c2, I1, I2, I3, _ = dyn.DYNAMIC_PARAMETERS
    a1, a2, t2 = dyn.sym.a1, dyn.sym.a2, dyn.sym.theta2
    lc1, lc2 = c1 * a1, c2 * a2
    m11 = (
        m1 * lc1**2
        + m2 * (a1**2 + lc2**2 + 2 * a1 * lc2 * sp.cos(t2))
        + m3 * (a1**2 + a2**2 + 2 * a1 * a2 * sp.cos(t2))
    )
    m11 += I1 + I2 + I3
    m12 = m2 * (lc2**2 + a1 * lc2 * sp.cos(t2)) + m3 * (a2**2 + a1 * a2 * sp.cos(t2)) + I2 + I3
    m22 = m2 * lc2**2 + m3 * a2**2 + I2 + I3
    hand = sp.Matrix([[m11, m12, 0], [m12, m22, 0], [0, 0, m3]])
    assert sp.simplify(dyn.mass_matrix() - hand) == sp.zeros(3, 3)


def test_lagranges_method_agrees_and_the_generated_module_is_current():
    M, forcing = dyn.lagranges_method()
    assert sp.simplify(M - dyn.mass_matrix()) == sp.zeros(3, 3)
    assert sp.simplify(forcing + dyn.coriolis_matrix() * dyn.qd + dyn.gravity_vector()) == sp.zeros(3, 1)
    committed = _codegen_dynamics.TARGET.read_text()
    assert committed == _codegen_dynamics.render(), "run python -m scara_course.arm._codegen_dynamics and commit"


@pytest.mark.parametrize("arm", [Scara(), OTHER], ids=["default", "other"])
def test_mass_matrix_symmetric_positive_definite(arm):
    M = arm.mass_matrix(Q)
    assert M.shape == (N, 3, 3)
    np.testing.assert_allclose(M, np.swapaxes(M, 1, 2), rtol=0, atol=1e-14)
    assert np.linalg.eigvalsh(M).min() > 0
    # batch = loop
    np.testing.assert_allclose(M[7], arm.mass_matrix(Q[7]), rtol=1e-15)


@pytest.mark.parametrize("arm", [Scara(), OTHER], ids=["default", "other"])
def test_mdot_minus_two_c_is_skew(arm):
    h = 1e-6
    Mdot = (arm.mass_matrix(Q + h * QD) - arm.mass_matrix(Q - h * QD)) / (2 * h)  # dM/dt along qd
    S = Mdot - 2 * arm.coriolis_matrix(Q, QD)
    scale = np.abs(Mdot).max() + 1.0
    np.testing.assert_allclose(S + np.swapaxes(S, 1, 2), 0.0, atol=1e-7 * scale)
    # and C is not skew-free by accident: without the factor 2 the identity fails
    S1 = Mdot - arm.coriolis_matrix(Q, QD)
    assert np.abs(S1 + np.swapaxes(S1, 1, 2)).max() > 1e-2


@pytest.mark.parametrize("arm", [Scara(), OTHER], ids=["default", "other"])
def test_inverse_dynamics_is_m_qdd_plus_c_qd_plus_g(arm):
    qdd = RNG.normal(0.0, 3.0, (N, 3))
    tau = arm.inverse_dynamics(Q, QD, qdd)
    by_parts = (arm.mass_matrix(Q) @ qdd[..., None])[..., 0] + (arm.coriolis_matrix(Q, QD) @ QD[..., None])[..., 0]
    by_parts += arm.gravity(Q)
    np.testing.assert_allclose(tau, by_parts, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(arm.forward_dynamics(Q, QD, tau), qdd, rtol=1e-9, atol=1e-9)
    # gravity acts on the quill only, and pulls it down (+d3): holding it takes an upward force m3 g0
    p = arm.link_parameters
    np.testing.assert_array_equal(arm.gravity(Q)[:, :2], 0.0)
    np.testing.assert_allclose(arm.gravity(Q)[:, 2], -p.m3 * p.g0)


@pytest.mark.parametrize("arm", [Scara(), OTHER], ids=["default", "other"])
def test_energy_is_conserved_in_free_motion(arm):
    p = arm.link_parameters

    def energy(x):
        q, qd = x[:3], x[3:]
        height = arm.d1 - q[2]  # the quill's centre of mass; the links move in horizontal planes
        return 0.5 * qd @ arm.mass_matrix(q) @ qd + p.m3 * p.g0 * height

    def rhs(_t, x):
        return np.concatenate([x[3:], arm.forward_dynamics(x[:3], x[3:], np.zeros(3))])

    x0 = np.array([0.3, -1.1, 0.05, 2.0, -3.0, 0.2])
    from scipy.integrate import solve_ivp  # here: scipy.integrate costs a second at collection in every worker

    sol = solve_ivp(rhs, (0.0, 2.0), x0, method="DOP853", rtol=1e-11, atol=1e-12, dense_output=True)
    assert sol.success
    e = np.array([energy(x) for x in sol.y.T])
    assert np.ptp(e) < 1e-7 * abs(e[0])
    # the motion is not trivial: the elbow's speed changes by a lot (centrifugal coupling)
    assert np.ptp(sol.y[4]) > 1.0


def test_bad_link_parameters_and_shapes_are_named():
    with pytest.raises(InputTypeError, match="link_parameters"):
        Scara(link_parameters=(1, 2, 3))
    with pytest.raises(InputValueError, match=r"link_parameters\.m2"):
        LinkParameters(m2=0.0)
    with pytest.raises(InputValueError, match=r"link_parameters\.c1"):
        LinkParameters(c1=1.5)
    with pytest.raises(InputValueError, match="qd"):
        Scara().inverse_dynamics(Q, QD[:5], QD)
    with pytest.raises(InputValueError, match="qdd"):
        Scara().inverse_dynamics(Q[0], QD[0], [1.0, float("nan"), 0.0])


def test_default_link_parameters_are_the_stated_scaling_of_the_reference_scara():
    # the docstring's figures, typed here: 60 kg and 0.8 m reach scaled to 1 m by length cubed
    from scara_course.arm import dynamics

    p = LinkParameters()
    scaled = 60.0 * (1.0 / 0.8) ** 3
    assert math.isclose(scaled, 117.1875)
    assert math.isclose(dynamics.SCALED_MASS, scaled)
    base = 0.80 * scaled
    assert math.isclose(base + p.m1 + p.m2, scaled, abs_tol=0.01)  # the split adds up to the scaled mass
    assert (p.m1, p.m2) == (12.89, 10.55)
    assert math.isclose(p.m3, 2.0 * (1.0 / 0.8) ** 3, abs_tol=0.005)  # the scaled rated payload, 3.91 kg
    assert math.isclose(p.I1, p.m1 * 0.5**2 / 12.0) and math.isclose(p.I2, p.m2 * 0.5**2 / 12.0)
    assert math.isclose(p.I3, p.m3 * 0.02**2 / 2.0)
    assert math.isclose(Scara().a1 + Scara().a2, 0.8 * dynamics.SCALE)
