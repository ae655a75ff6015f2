"""The descent loop: normalised gradient descent on scalars, one step at a time.

This is the hot loop of the planner, written on plain floats so that CPython runs it fast
and numba (the optional ``fast`` extra, :mod:`scara_course._fast`) compiles the very same
source. Kinematics and torques come from :mod:`scara_course._generated` (printed from the
symbolic derivation), the force formulas from :mod:`scara_course.fields`; nothing here
re-types a formula. The Python driver is :func:`scara_course.planner.plan`.

Buffers are passed in (a list or a numpy array, whichever the caller runs with):
``path`` holds x, y, z triples, flattened; ``active`` holds obstacle indices.

Obstacles are kept in a neighbour list (as in molecular dynamics): every ``refresh`` steps
the loop keeps only the obstacles within ``rho0 + margin`` of the arm, where ``margin``
bounds how far any point of the arm can move in ``refresh`` steps. The result is exact
and the cost per step does not grow with far-away obstacles.
"""

from __future__ import annotations

import math

from ._generated import (
    body_points_scalar,
    link_torque_link1_scalar,
    link_torque_link2_scalar,
    link_torque_quill_scalar,
    origins_torque_scalar,
)
from .fields import attractive_gain, repulsive_magnitude

CONVERGED = 0
STUCK = 1
MAX_STEPS = 2
NO_TORQUE = 3

PI = math.pi
TWO_PI = 2.0 * math.pi


def _segment_push(ax, ay, az, bx, by, bz, px, py, pz):
    """Fraction s, distance and offset (point - p) of segment ab's point nearest to p."""
    dx = bx - ax
    dy = by - ay
    dz = bz - az
    dd = dx * dx + dy * dy + dz * dz
    s = 0.0
    if dd > 0.0:
        s = ((px - ax) * dx + (py - ay) * dy + (pz - az) * dz) / dd
        if s < 0.0:
            s = 0.0
        elif s > 1.0:
            s = 1.0
    ox = ax + s * dx - px
    oy = ay + s * dy - py
    oz = az + s * dz - pz
    return s, math.sqrt(ox * ox + oy * oy + oz * oz), ox, oy, oz


def descend(t1, t2, d3, g1, g2, g3, a1, a2, d1, lo1, hi1, lo2, hi2, lo3, hi3,
            gx2, gy2, gz2, gx3, gy3, gz3, zeta2, zeta3, switch, eta2, eta3, eta_body, links,
            obs_x, obs_y, obs_z, obs_rho0, n_obs, active, refresh, margin,
            alpha, eps, k, max_steps, window, min_progress, path):
    """Descend from (t1, t2, d3), already stored at path row k, until a stop condition.

    Returns (k, status): the row of the last stored configuration and one of
    CONVERGED, STUCK (no net progress over ``window`` steps), MAX_STEPS, NO_TORQUE.
    """
    n_active = 0
    next_refresh = k
    progress_at = k + window
    while True:
        # the report's test, revolute joints compared modulo 2 pi
        e1 = t1 - g1
        if e1 > PI or e1 < -PI:
            e1 = (e1 + PI) % TWO_PI - PI
        e2 = t2 - g2
        if e2 > PI or e2 < -PI:
            e2 = (e2 + PI) % TWO_PI - PI
        e3 = d3 - g3
        if math.sqrt(e1 * e1 + e2 * e2 + e3 * e3) < eps:
            return k, CONVERGED
        if k >= max_steps:
            return k, MAX_STEPS
        if k >= progress_at:
            j = 3 * (k - window)
            e1 = t1 - path[j]
            if e1 > PI or e1 < -PI:
                e1 = (e1 + PI) % TWO_PI - PI
            e2 = t2 - path[j + 1]
            if e2 > PI or e2 < -PI:
                e2 = (e2 + PI) % TWO_PI - PI
            e3 = d3 - path[j + 2]
            if math.sqrt(e1 * e1 + e2 * e2 + e3 * e3) < min_progress:
                return k, STUCK
            progress_at = k + window

        xc, yc, zc, x2, y2, z2, xw, yw, zw, x3, y3, z3 = body_points_scalar(t1, t2, d3, a1, a2, d1)
        if k >= next_refresh:
            n_active = 0
            for m in range(n_obs):
                reach = obs_rho0[m] + margin
                bx = obs_x[m]
                by = obs_y[m]
                bz = obs_z[m]
                if links:
                    # the whole body: link 1, link 2 and the quill (the column never moves)
                    near = _segment_push(xc, yc, zc, x2, y2, z2, bx, by, bz)[1] <= reach
                    near = near or _segment_push(x2, y2, z2, xw, yw, zw, bx, by, bz)[1] <= reach
                    near = near or _segment_push(xw, yw, zw, x3, y3, z3, bx, by, bz)[1] <= reach
                else:
                    dx = x2 - bx
                    dy = y2 - by
                    dz = z2 - bz
                    near = dx * dx + dy * dy + dz * dz <= reach * reach
                    dx = x3 - bx
                    dy = y3 - by
                    dz = z3 - bz
                    near = near or dx * dx + dy * dy + dz * dz <= reach * reach
                if near:
                    active[n_active] = m
                    n_active += 1
            next_refresh = k + refresh

        # attractive forces on O2 and O3
        dx = x2 - gx2
        dy = y2 - gy2
        dz = z2 - gz2
        gain = attractive_gain(math.sqrt(dx * dx + dy * dy + dz * dz), zeta2, switch)
        f2x = -gain * dx
        f2y = -gain * dy
        f2z = -gain * dz
        dx = x3 - gx3
        dy = y3 - gy3
        dz = z3 - gz3
        gain = attractive_gain(math.sqrt(dx * dx + dy * dy + dz * dz), zeta3, switch)
        f3x = -gain * dx
        f3y = -gain * dy
        f3z = -gain * dz

        # repulsive forces on O2 and O3
        tl1 = 0.0
        tl2 = 0.0
        tl3 = 0.0
        for n in range(n_active):
            m = active[n]
            bx = obs_x[m]
            by = obs_y[m]
            bz = obs_z[m]
            r0 = obs_rho0[m]
            dx = x2 - bx
            dy = y2 - by
            dz = z2 - bz
            rho = math.sqrt(dx * dx + dy * dy + dz * dz)
            if 0.0 < rho <= r0:
                c = repulsive_magnitude(rho, eta2, r0) / rho
                f2x += c * dx
                f2y += c * dy
                f2z += c * dz
            dx = x3 - bx
            dy = y3 - by
            dz = z3 - bz
            rho = math.sqrt(dx * dx + dy * dy + dz * dz)
            if 0.0 < rho <= r0:
                c = repulsive_magnitude(rho, eta3, r0) / rho
                f3x += c * dx
                f3y += c * dy
                f3z += c * dz
            if links:
                # floating control points: the nearest point of each moving segment
                s, rho, dx, dy, dz = _segment_push(xc, yc, zc, x2, y2, z2, bx, by, bz)
                if 0.0 < rho <= r0:
                    c = repulsive_magnitude(rho, eta_body, r0) / rho
                    u1, u2, u3 = link_torque_link1_scalar(t1, t2, d3, s, a1, a2, d1, c * dx, c * dy, c * dz)
                    tl1 += u1
                    tl2 += u2
                    tl3 += u3
                s, rho, dx, dy, dz = _segment_push(x2, y2, z2, xw, yw, zw, bx, by, bz)
                if 0.0 < rho <= r0:
                    c = repulsive_magnitude(rho, eta_body, r0) / rho
                    u1, u2, u3 = link_torque_link2_scalar(t1, t2, d3, s, a1, a2, d1, c * dx, c * dy, c * dz)
                    tl1 += u1
                    tl2 += u2
                    tl3 += u3
                s, rho, dx, dy, dz = _segment_push(xw, yw, zw, x3, y3, z3, bx, by, bz)
                if 0.0 < rho <= r0:
                    c = repulsive_magnitude(rho, eta_body, r0) / rho
                    u1, u2, u3 = link_torque_quill_scalar(t1, t2, d3, s, a1, a2, d1, c * dx, c * dy, c * dz)
                    tl1 += u1
                    tl2 += u2
                    tl3 += u3

        tau1, tau2, tau3 = origins_torque_scalar(t1, t2, d3, a1, a2, d1, f2x, f2y, f2z, f3x, f3y, f3z)
        tau1 += tl1
        tau2 += tl2
        tau3 += tl3
        norm = math.sqrt(tau1 * tau1 + tau2 * tau2 + tau3 * tau3)
        if norm == 0.0:
            return k, NO_TORQUE
        step = alpha / norm
        t1 += step * tau1
        t2 += step * tau2
        d3 += step * tau3
        # joint limits: project onto the box
        if t1 < lo1:
            t1 = lo1
        elif t1 > hi1:
            t1 = hi1
        if t2 < lo2:
            t2 = lo2
        elif t2 > hi2:
            t2 = hi2
        if d3 < lo3:
            d3 = lo3
        elif d3 > hi3:
            d3 = hi3
        k += 1
        j = 3 * k
        path[j] = t1
        path[j + 1] = t2
        path[j + 2] = d3
