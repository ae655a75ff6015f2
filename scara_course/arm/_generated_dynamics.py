"""Numeric dynamics generated from :mod:`scara_course.arm.symbolic_dynamics`. Do not edit.

Regenerate with ``python -m scara_course.arm._codegen_dynamics``; a test checks this file is current.
"""
# ruff: noqa
import numpy as np


PARAMETERS = ('m1', 'm2', 'm3', 'c1', 'c2', 'I1', 'I2', 'I3', 'g0')


def mass_matrix_array(theta1, theta2, d3, a1, a2, d1, m1, m2, m3, c1, c2, I1, I2, I3, g0):
    """M(q), shape batch + (3, 3)."""
    out = np.zeros(np.broadcast(theta1, theta2, d3, 0.0).shape + (3, 3))
    x0 = a1**2
    x1 = a2**2
    x2 = c2**2*x1
    x3 = a2*c2
    x4 = a1*np.cos(theta2)
    x5 = 2*x4
    x6 = I2 + I3
    x7 = a2*m3*(a2 + x4) + m2*x3*(x3 + x4) + x6
    out[..., 0, 0] = I1 + c1**2*m1*x0 + m2*(x0 + x2 + x3*x5) + m3*(a2*x5 + x0 + x1) + x6
    out[..., 0, 1] = x7
    out[..., 1, 0] = x7
    out[..., 1, 1] = m2*x2 + m3*x1 + x6
    out[..., 2, 2] = m3
    return out


def coriolis_matrix_array(theta1, theta2, d3, theta1_dot, theta2_dot, d3_dot, a1, a2, d1, m1, m2, m3, c1, c2, I1, I2, I3, g0):
    """C(q, qd), shape batch + (3, 3)."""
    out = np.zeros(np.broadcast(theta1, theta2, d3, theta1_dot, theta2_dot, d3_dot, 0.0).shape + (3, 3))
    x0 = a1*a2*(c2*m2 + m3)*np.sin(theta2)
    out[..., 0, 0] = -theta2_dot*x0
    out[..., 0, 1] = -x0*(theta1_dot + theta2_dot)
    out[..., 1, 0] = theta1_dot*x0
    return out


def gravity_array(theta1, theta2, d3, a1, a2, d1, m1, m2, m3, c1, c2, I1, I2, I3, g0):
    """g(q), shape batch + (3,)."""
    out = np.zeros(np.broadcast(theta1, theta2, d3, 0.0).shape + (3,))
    out[..., 2] = -g0*m3
    return out


def inverse_dynamics_array(theta1, theta2, d3, theta1_dot, theta2_dot, d3_dot, theta1_ddot, theta2_ddot, d3_ddot, a1, a2, d1, m1, m2, m3, c1, c2, I1, I2, I3, g0):
    """M qdd + C qd + g, shape batch + (3,)."""
    out = np.zeros(np.broadcast(theta1, theta2, d3, theta1_dot, theta2_dot, d3_dot, theta1_ddot, theta2_ddot, d3_ddot, 0.0).shape + (3,))
    x0 = a1*a2*(c2*m2 + m3)*np.sin(theta2)
    x1 = theta2_dot*x0
    x2 = a1*np.cos(theta2)
    x3 = a2*c2
    x4 = I2 + I3
    x5 = a2*m3*(a2 + x2) + m2*x3*(x2 + x3) + x4
    x6 = a1**2
    x7 = a2**2
    x8 = c2**2*x7
    x9 = 2*x2
    out[..., 0] = theta1_ddot*(I1 + c1**2*m1*x6 + m2*(x3*x9 + x6 + x8) + m3*(a2*x9 + x6 + x7) + x4) - theta1_dot*x1 + theta2_ddot*x5 - x1*(theta1_dot + theta2_dot)
    out[..., 1] = theta1_ddot*x5 + theta1_dot**2*x0 + theta2_ddot*(m2*x8 + m3*x7 + x4)
    out[..., 2] = m3*(d3_ddot - g0)
    return out
