r"""Rigid-body dynamics of the SCARA arm, derived with :mod:`sympy.physics.mechanics`.

Pure SymPy, like :mod:`scara_course.symbolic`: the numeric functions are printed from these
expressions into :mod:`scara_course.arm._generated_dynamics` by
:mod:`scara_course.arm._codegen_dynamics`.

The model: link 1 turns about the vertical axis through the base by :math:`\theta_1`, link 2
about the vertical axis through :math:`O_2` by :math:`\theta_2`, and the quill slides down by
:math:`d_3` at the end of link 2 and turns with it. Each body has a mass :math:`m_i`, a centre of
mass on its link (at fraction :math:`c_1` of :math:`a_1`, :math:`c_2` of :math:`a_2`; the quill's
on its own axis) and a moment of inertia :math:`I_i` about the vertical axis through that centre.
Lagrange's method gives

.. math:: M(q)\,\ddot q + C(q, \dot q)\,\dot q + g(q) = \tau,

with :math:`C` from the Christoffel symbols of :math:`M` (so that :math:`\dot M - 2C` is skew)
and :math:`g = \partial V / \partial q`. Gravity acts along :math:`-z`; the links move in
horizontal planes, so only the quill's weight appears in :math:`g`.
"""

from __future__ import annotations

from functools import cache

import sympy as sp
from sympy.physics import mechanics as me

from . import symbolic as sym

__all__ = [
    "DYNAMIC_PARAMETERS",
    "coriolis_matrix",
    "gravity_vector",
    "kinetic_energy",
    "lagranges_method",
    "mass_matrix",
    "potential_energy",
    "qd",
    "qdd",
]

m1, m2, m3 = sp.symbols("m1 m2 m3", positive=True)
c1, c2 = sp.symbols("c1 c2", nonnegative=True)
I1, I2, I3 = sp.symbols("I1 I2 I3", nonnegative=True)
g0 = sp.Symbol("g0", nonnegative=True)  # gravitational acceleration
DYNAMIC_PARAMETERS = (m1, m2, m3, c1, c2, I1, I2, I3, g0)

theta1_dot, theta2_dot, d3_dot = sp.symbols("theta1_dot theta2_dot d3_dot", real=True)
theta1_ddot, theta2_ddot, d3_ddot = sp.symbols("theta1_ddot theta2_ddot d3_ddot", real=True)
qd = sp.Matrix([theta1_dot, theta2_dot, d3_dot])
qdd = sp.Matrix([theta1_ddot, theta2_ddot, d3_ddot])


@cache
def _model():
    """The bodies and the Lagrangian in ``dynamicsymbols``, and the map back to plain symbols."""
    t = me.dynamicsymbols._t
    q_t = me.dynamicsymbols("theta1 theta2 d3")
    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (q_t[0], N.z))  # link 1
    B = A.orientnew("B", "Axis", (q_t[1], A.z))  # link 2 and the quill
    O = me.Point("O")
    O.set_vel(N, 0)
    P1 = O.locatenew("P1", c1 * sym.a1 * A.x + sym.d1 * N.z)
    O2 = O.locatenew("O2", sym.a1 * A.x + sym.d1 * N.z)
    P2 = O2.locatenew("P2", c2 * sym.a2 * B.x)
    P3 = O2.locatenew("P3", sym.a2 * B.x - q_t[2] * N.z)  # O3, the quill's tip
    for point in (P1, O2, P2, P3):
        point.set_vel(N, point.pos_from(O).dt(N))
    bodies = []
    for name, frame, point, mass, izz in (
        ("link1", A, P1, m1, I1),
        ("link2", B, P2, m2, I2),
        ("quill", B, P3, m3, I3),
    ):
        body = me.RigidBody(name, point, frame, mass, (me.inertia(frame, 0, 0, izz), point))
        body.potential_energy = mass * g0 * point.pos_from(O).dot(N.z)
        bodies.append(body)
    lagrangian = me.Lagrangian(N, *bodies)
    plain = {}
    for k, qk in enumerate(q_t):
        plain[qk.diff(t, 2)] = qdd[k]
        plain[qk.diff(t)] = qd[k]
    for k, qk in enumerate(q_t):
        plain[qk] = sym.q[k]
    return q_t, N, bodies, lagrangian, plain


def _plain(expr):
    """Replace the time functions theta1(t), theta1'(t), ... by the plain symbols."""
    plain = _model()[4]
    return sp.sympify(expr).subs(plain)  # derivatives come first in the dict: subs in order


@cache
def kinetic_energy() -> sp.Expr:
    r""":math:`T = \tfrac12 \dot q^\top M(q) \dot q`, summed over the three bodies."""
    _, N, bodies, _, _ = _model()
    return sp.simplify(_plain(sum(b.kinetic_energy(N) for b in bodies)))


@cache
def potential_energy() -> sp.Expr:
    """V = sum m_i g0 z_i over the bodies' centres of mass."""
    _, _, bodies, _, _ = _model()
    return sp.simplify(_plain(sum(b.potential_energy for b in bodies)))


@cache
def lagranges_method() -> tuple[sp.Matrix, sp.Matrix]:
    """Lagrange's equations as SymPy's :class:`~sympy.physics.mechanics.LagrangesMethod` forms them.

    Returns
    -------
    (mass_matrix, forcing) : sympy.Matrix, shapes (3, 3) and (3, 1)
        :math:`M \\ddot q = \\text{forcing}` in free motion; forcing is :math:`-(C\\dot q + g)`.
    """
    q_t, _, _, lagrangian, _ = _model()
    method = me.LagrangesMethod(lagrangian, q_t)
    method.form_lagranges_equations()
    return sp.simplify(_plain(method.mass_matrix)), sp.simplify(_plain(method.forcing))


@cache
def mass_matrix() -> sp.Matrix:
    r"""The joint-space inertia :math:`M(q) = \partial^2 T / \partial \dot q^2`, shape (3, 3)."""
    return sp.simplify(sp.hessian(kinetic_energy(), list(qd)))


@cache
def coriolis_matrix() -> sp.Matrix:
    r"""Coriolis and centrifugal matrix from the Christoffel symbols of M, shape (3, 3).

    .. math:: C_{ij} = \sum_k \tfrac12\left(\frac{\partial M_{ij}}{\partial q_k}
              + \frac{\partial M_{ik}}{\partial q_j} - \frac{\partial M_{jk}}{\partial q_i}\right)\dot q_k
    """
    M = mass_matrix()
    n = len(sym.q)
    C = sp.zeros(n, n)
    for i in range(n):
        for j in range(n):
            C[i, j] = sum(
                sp.Rational(1, 2) * (M[i, j].diff(sym.q[k]) + M[i, k].diff(sym.q[j]) - M[j, k].diff(sym.q[i])) * qd[k]
                for k in range(n)
            )
    return sp.simplify(C)


@cache
def gravity_vector() -> sp.Matrix:
    r""":math:`g(q) = \partial V / \partial q`, shape (3, 1)."""
    return sp.simplify(sp.Matrix([potential_energy()]).jacobian(sym.q).T)
