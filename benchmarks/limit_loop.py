"""The speed limit of the descent: the same algorithm as plan(), hand-written as one scalar loop.

The SCARA's origins and Jacobians typed in closed form, forces written out, every obstacle
visited every step, the goal and stuck tests every step, the joint limits projected and the
path kept. Nothing is shared with the package, so it measures what a plain loop costs, in
CPython (``limit_plan``) and compiled by numba (``limit_plan_numba``). It takes the same number
of steps as plan() on the report's scenarios (checked by the benchmark).
"""

from __future__ import annotations

import math


def _arguments(start, goal, obstacles, rho0, a1, a2, d1, zeta, eta, alpha, eps, max_iters, window, progress, lims):
    scalars = (float(start[0]), float(start[1]), float(start[2]), float(goal[0]), float(goal[1]), float(goal[2]))
    constants = (
        a1,
        a2,
        d1,
        zeta[0],
        zeta[1],
        eta[0],
        eta[1],
        alpha,
        eps,
        max_iters,
        window,
        progress * window * alpha,
        lims[0],
        lims[1],
        float(rho0),
    )
    columns = [[float(o[c]) for o in obstacles] for c in range(3)]
    return scalars, columns, constants


def limit_plan(
    start,
    goal,
    obstacles,
    rho0,
    *,
    a1=0.5,
    a2=0.5,
    d1=0.3,
    zeta=(3.0, 2.5),
    eta=(0.5, 0.5),
    alpha=1e-4,
    eps=2e-4,
    max_iters=200_000,
    window=200,
    progress=0.1,
    lims=(0.0, 0.3),
):
    """Normalised descent from start to goal; returns the path, a flat list of (theta1, theta2, d3) triples."""
    scalars, columns, constants = _arguments(
        start, goal, obstacles, rho0, a1, a2, d1, zeta, eta, alpha, eps, max_iters, window, progress, lims
    )
    path = [0.0] * (3 * (max_iters + 1))
    k = _loop(scalars, columns[0], columns[1], columns[2], constants, path)
    return path[: 3 * (k + 1)]


def _loop(scalars, bx, by, bz, constants, path):
    t1, t2, d3, g1, g2, g3 = scalars
    a1, a2, d1, zeta2, zeta3, eta2, eta3, alpha, eps, max_iters, window, min_progress, lo3, hi3, r0 = constants
    pi = math.pi
    two_pi = 2.0 * math.pi
    sqrt = math.sqrt
    cos = math.cos
    sin = math.sin
    # the goal's O2 and O3
    gx2 = a1 * cos(g1)
    gy2 = a1 * sin(g1)
    gx3 = gx2 + a2 * cos(g1 + g2)
    gy3 = gy2 + a2 * sin(g1 + g2)
    gz3 = d1 - g3
    n = len(bx)
    inv_r0 = 1.0 / r0
    path[0] = t1
    path[1] = t2
    path[2] = d3
    k = 0
    j = 0
    while k < max_iters:
        e1 = t1 - g1
        if e1 > pi or e1 < -pi:
            e1 = (e1 + pi) % two_pi - pi
        e2 = t2 - g2
        if e2 > pi or e2 < -pi:
            e2 = (e2 + pi) % two_pi - pi
        e3 = d3 - g3
        if e1 * e1 + e2 * e2 + e3 * e3 < eps * eps:
            break
        if k >= window and k % window == 0:
            i = 3 * (k - window)
            e1 = (t1 - path[i] + pi) % two_pi - pi
            e2 = (t2 - path[i + 1] + pi) % two_pi - pi
            e3 = d3 - path[i + 2]
            if sqrt(e1 * e1 + e2 * e2 + e3 * e3) < min_progress:
                break
        c1 = cos(t1)
        s1 = sin(t1)
        c12 = cos(t1 + t2)
        s12 = sin(t1 + t2)
        x2 = a1 * c1
        y2 = a1 * s1
        x3 = x2 + a2 * c12
        y3 = y2 + a2 * s12
        z3 = d1 - d3
        f2x = -zeta2 * (x2 - gx2)
        f2y = -zeta2 * (y2 - gy2)
        f3x = -zeta3 * (x3 - gx3)
        f3y = -zeta3 * (y3 - gy3)
        f3z = -zeta3 * (z3 - gz3)
        for m in range(n):
            dx = x2 - bx[m]
            dy = y2 - by[m]
            dz = d1 - bz[m]
            rho = sqrt(dx * dx + dy * dy + dz * dz)
            if 0.0 < rho <= r0:
                c = eta2 * (1.0 / rho - inv_r0) / (rho * rho * rho)
                f2x += c * dx
                f2y += c * dy
            dx = x3 - bx[m]
            dy = y3 - by[m]
            dz = z3 - bz[m]
            rho = sqrt(dx * dx + dy * dy + dz * dz)
            if 0.0 < rho <= r0:
                c = eta3 * (1.0 / rho - inv_r0) / (rho * rho * rho)
                f3x += c * dx
                f3y += c * dy
                f3z += c * dz
        # tau = J2^T F2 + J3^T F3, typed from the closed forms (F2's z part meets a zero Jacobian row)
        tau1 = x2 * f2y - y2 * f2x + x3 * f3y - y3 * f3x
        tau2 = a2 * (c12 * f3y - s12 * f3x)
        tau3 = -f3z
        if (d3 >= hi3 and tau3 > 0.0) or (d3 <= lo3 and tau3 < 0.0):
            tau3 = 0.0
        norm = sqrt(tau1 * tau1 + tau2 * tau2 + tau3 * tau3)
        if norm == 0.0:
            break
        step = alpha / norm
        t1 += step * tau1
        t2 += step * tau2
        d3 += step * tau3
        if d3 < lo3:
            d3 = lo3
        elif d3 > hi3:
            d3 = hi3
        k += 1
        j += 3
        path[j] = t1
        path[j + 1] = t2
        path[j + 2] = d3
    return k


def limit_plan_numba():
    """limit_plan compiled by numba, with an array for the path (None without numba)."""
    try:
        import numba
        import numpy as np
    except ImportError:
        return None
    loop = numba.njit(_loop)

    def run(
        start,
        goal,
        obstacles,
        rho0,
        *,
        a1=0.5,
        a2=0.5,
        d1=0.3,
        zeta=(3.0, 2.5),
        eta=(0.5, 0.5),
        alpha=1e-4,
        eps=2e-4,
        max_iters=200_000,
        window=200,
        progress=0.1,
        lims=(0.0, 0.3),
    ):
        scalars, columns, constants = _arguments(
            start, goal, obstacles, rho0, a1, a2, d1, zeta, eta, alpha, eps, max_iters, window, progress, lims
        )
        path = np.empty(3 * (max_iters + 1))
        k = loop(scalars, *(np.array(c, dtype=float) for c in columns), constants, path)
        return path[: 3 * (k + 1)]

    return run
