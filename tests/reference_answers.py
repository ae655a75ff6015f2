"""Hand-written right answers to every exercise, numpy only, written as a student would.

They are the "right answers" of the check tests (the library's own functions are refused by the
checks while an answer runs) and the originals that tests/test_mutations.py mutates: every term
is written out, so that dropping or changing any one of them is a mutant the check must reject.
Nothing here calls scara_course.
"""

from __future__ import annotations

import math

import numpy as np

A1, A2, D1 = 0.5, 0.5, 0.3
ZETA = (3.0, 2.5)
ETA = (0.5, 0.5)
RHO0 = 0.2


def forward_kinematics(q, a1=A1, a2=A2, d1=D1):
    theta1, theta2, d3 = q
    x = a1 * math.cos(theta1) + a2 * math.cos(theta1 + theta2)
    y = a1 * math.sin(theta1) + a2 * math.sin(theta1 + theta2)
    z = d1 - d3
    return np.array([x, y, z])


def elbow_position(q, a1=A1, d1=D1):
    theta1 = q[0]
    return np.array([a1 * math.cos(theta1), a1 * math.sin(theta1), d1])


def inverse_kinematics(p, elbow="down", a1=A1, a2=A2, d1=D1):
    x, y, z = p
    c2 = (x * x + y * y - a1 * a1 - a2 * a2) / (2 * a1 * a2)
    c2 = min(1.0, max(-1.0, c2))
    s2 = math.sqrt(1 - c2 * c2)
    if elbow == "up":
        s2 = -s2
    theta2 = math.atan2(s2, c2)
    theta1 = math.atan2(y, x) - math.atan2(a2 * s2, a1 + a2 * c2)
    d3 = d1 - z
    return np.array([theta1, theta2, d3])


def jacobian3(q, a1=A1, a2=A2):
    theta1, theta2, _ = q
    s1, c1 = math.sin(theta1), math.cos(theta1)
    s12, c12 = math.sin(theta1 + theta2), math.cos(theta1 + theta2)
    return np.array(
        [
            [-a1 * s1 - a2 * s12, -a2 * s12, 0.0],
            [a1 * c1 + a2 * c12, a2 * c12, 0.0],
            [0.0, 0.0, -1.0],
        ]
    )


def jacobian2(q, a1=A1):
    theta1 = q[0]
    return np.array(
        [
            [-a1 * math.sin(theta1), 0.0, 0.0],
            [a1 * math.cos(theta1), 0.0, 0.0],
            [0.0, 0.0, 0.0],
        ]
    )


def cycloidal(q0, q1, n):
    q0, q1 = np.asarray(q0, dtype=float), np.asarray(q1, dtype=float)
    tau = np.linspace(0.0, 1.0, n)
    shape = tau - np.sin(2 * math.pi * tau) / (2 * math.pi)
    return q0 + np.outer(shape, q1 - q0)


def attractive_force(o, o_goal, zeta):
    o, o_goal = np.asarray(o, dtype=float), np.asarray(o_goal, dtype=float)
    return -zeta * (o - o_goal)


def repulsive_force(o, b, eta, rho0):
    o, b = np.asarray(o, dtype=float), np.asarray(b, dtype=float)
    offset = o - b
    rho = np.linalg.norm(offset)
    if rho > rho0:
        return np.zeros(3)
    return eta * (1 / rho - 1 / rho0) / rho**2 * offset / rho


def attractive_torque(q, goal):
    o2, o3 = elbow_position(q), forward_kinematics(q)
    f2 = attractive_force(o2, elbow_position(goal), ZETA[0])
    f3 = attractive_force(o3, forward_kinematics(goal), ZETA[1])
    return jacobian2(q).T @ f2 + jacobian3(q).T @ f3


def torque(q, goal, obstacles):
    o2, o3 = elbow_position(q), forward_kinematics(q)
    f2 = attractive_force(o2, elbow_position(goal), ZETA[0])
    f3 = attractive_force(o3, forward_kinematics(goal), ZETA[1])
    for b in obstacles:
        f2 = f2 + repulsive_force(o2, b, ETA[0], RHO0)
        f3 = f3 + repulsive_force(o3, b, ETA[1], RHO0)
    return jacobian2(q).T @ f2 + jacobian3(q).T @ f3


def descent_step(q, tau, alpha):
    q, tau = np.asarray(q, dtype=float), np.asarray(tau, dtype=float)
    return q + alpha * tau / np.linalg.norm(tau)


def segment_distance(p, a, b):
    p, a, b = (np.asarray(v, dtype=float) for v in (p, a, b))
    d = b - a
    if not np.any(d):  # a zero-length segment (the quill at d3 = 0): its one point is the nearest
        return float(np.linalg.norm(p - a))
    s = np.dot(p - a, d) / np.dot(d, d)
    s = min(1.0, max(0.0, s))
    return float(np.linalg.norm(p - (a + s * d)))


# -- the Jacobian of the point at fraction s along each body segment -----------------------------
def link_point_jacobian_column(q, s, a1=A1, a2=A2, d1=D1):
    return np.zeros((3, 3))  # the column never moves


def link_point_jacobian_link1(q, s, a1=A1, a2=A2, d1=D1):
    theta1 = q[0]
    return np.array(
        [
            [-s * a1 * math.sin(theta1), 0.0, 0.0],
            [s * a1 * math.cos(theta1), 0.0, 0.0],
            [0.0, 0.0, 0.0],
        ]
    )


def link_point_jacobian_link2(q, s, a1=A1, a2=A2, d1=D1):
    theta1, theta2, _ = q
    s1, c1 = math.sin(theta1), math.cos(theta1)
    s12, c12 = math.sin(theta1 + theta2), math.cos(theta1 + theta2)
    return np.array(
        [
            [-a1 * s1 - s * a2 * s12, -s * a2 * s12, 0.0],
            [a1 * c1 + s * a2 * c12, s * a2 * c12, 0.0],
            [0.0, 0.0, 0.0],
        ]
    )


def link_point_jacobian_quill(q, s, a1=A1, a2=A2, d1=D1):
    theta1, theta2, _ = q
    s1, c1 = math.sin(theta1), math.cos(theta1)
    s12, c12 = math.sin(theta1 + theta2), math.cos(theta1 + theta2)
    return np.array(
        [
            [-a1 * s1 - a2 * s12, -a2 * s12, 0.0],
            [a1 * c1 + a2 * c12, a2 * c12, 0.0],
            [0.0, 0.0, -s],
        ]
    )


def torque_loop(q, goal, obstacles):
    """The same torque written as a loop over the two control points (as assignment 2's solution is)."""
    here = (elbow_position(q), forward_kinematics(q))
    there = (elbow_position(goal), forward_kinematics(goal))
    jacobians = (jacobian2(q), jacobian3(q))
    total = np.zeros(3)
    for k in range(2):
        force = attractive_force(here[k], there[k], ZETA[k])
        for b in obstacles:
            force = force + repulsive_force(here[k], b, ETA[k], RHO0)
        total = total + jacobians[k].T @ force
    return total
