"""Potential fields: every force is minus the gradient of its potential, and tau = -grad_q U."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from scara_course import Scara
from scara_course.planning import fields
from scara_course.planning.scenarios import REPORT_GOAL, REPORT_OBSTACLES

H = 1e-6


def gradient(func, x, h=H):
    """Central finite-difference gradient of a scalar function of a 3-vector."""
    x = np.asarray(x, dtype=float)
    return np.array([(func(x + h * e) - func(x - h * e)) / (2 * h) for e in np.eye(3)])


def assert_close(actual, expected, rel=1e-6, abs_=1e-7):
    scale = max(1.0, float(np.max(np.abs(expected))))
    np.testing.assert_allclose(actual, expected, rtol=0, atol=abs_ + rel * scale)


# --- workspace forces ------------------------------------------------------------------------
@pytest.mark.parametrize("switch_distance", [None, 0.3])
def test_attractive_force_is_minus_the_gradient(switch_distance):
    rng = np.random.default_rng(0)
    goal = np.array([0.2, -0.4, 0.1])
    points = goal + rng.normal(scale=0.4, size=(30, 3))
    if switch_distance is not None:  # both wells are exercised
        rho = np.linalg.norm(points - goal, axis=1)
        assert (rho < switch_distance).any() and (rho > switch_distance).any()
    for p in points:
        grad = gradient(lambda x: fields.attractive_potential(x, goal, 2.5, switch_distance), p)
        assert_close(fields.attractive_force(p, goal, 2.5, switch_distance), -grad)


def test_parabolic_well_is_the_report_formula_with_the_errata_sign():
    o, goal = np.array([0.3, 0.2, 0.1]), np.array([-0.1, 0.4, 0.3])
    np.testing.assert_allclose(fields.attractive_potential(o, goal, 3.0), 0.5 * 3.0 * np.sum((o - goal) ** 2))
    np.testing.assert_allclose(fields.attractive_force(o, goal, 3.0), -3.0 * (o - goal))  # towards the goal


def test_conic_well_is_continuous_at_the_switch_distance():
    goal, d, zeta = np.zeros(3), 0.25, 2.0
    unit = np.array([0.6, 0.0, 0.8])
    inside, outside = goal + (d - 1e-9) * unit, goal + (d + 1e-9) * unit
    np.testing.assert_allclose(
        fields.attractive_potential(outside, goal, zeta, d),
        fields.attractive_potential(inside, goal, zeta, d),
        atol=1e-8,
    )
    np.testing.assert_allclose(
        fields.attractive_force(outside, goal, zeta, d), fields.attractive_force(inside, goal, zeta, d), atol=1e-8
    )
    # beyond d the pull has constant magnitude zeta * d
    far = goal + 3.0 * unit
    np.testing.assert_allclose(np.linalg.norm(fields.attractive_force(far, goal, zeta, d)), zeta * d)


@pytest.fixture(scope="module")
def obstacle_set():
    rng = np.random.default_rng(1)
    return rng.uniform(-0.3, 0.3, size=(6, 3))


@pytest.mark.parametrize("per_obstacle", [False, True])
def test_repulsive_force_is_minus_the_gradient(obstacle_set, per_obstacle):
    rng = np.random.default_rng(2)
    rho0 = rng.uniform(0.15, 0.35, len(obstacle_set)) if per_obstacle else 0.25
    checked_inside = 0
    for p in rng.uniform(-0.4, 0.4, size=(60, 3)):
        rho = np.linalg.norm(p - obstacle_set, axis=1)
        if rho.min() < 0.03:  # too close for finite differences of 1/rho^2
            continue
        checked_inside += bool((rho <= rho0).any())
        grad = gradient(lambda x: fields.repulsive_potential(x, obstacle_set, 0.5, rho0), p)
        assert_close(fields.repulsive_force(p, obstacle_set, 0.5, rho0), -grad, rel=1e-5)
    assert checked_inside >= 20


def test_repulsive_force_is_not_squared():
    """eta (1/rho - 1/rho0) / rho^2 along grad rho; the report squares the bracket (notebooks/report_and_errata.md)."""
    b, eta, rho0 = np.array([0.1, 0.2, 0.3]), 0.5, 0.2
    unit = np.array([2.0, -1.0, 2.0]) / 3.0
    rho = 0.08
    expected = eta * (1 / rho - 1 / rho0) / rho**2 * unit
    np.testing.assert_allclose(fields.repulsive_force(b + rho * unit, [b], eta, rho0), expected, rtol=1e-12)
    np.testing.assert_allclose(
        fields.repulsive_potential(b + rho * unit, [b], eta, rho0), 0.5 * eta * (1 / rho - 1 / rho0) ** 2, rtol=1e-12
    )
    # beyond the radius of influence: nothing
    assert fields.repulsive_potential(b + 0.21 * unit, [b], eta, rho0) == 0.0
    np.testing.assert_array_equal(fields.repulsive_force(b + 0.21 * unit, [b], eta, rho0), 0.0)


def test_per_obstacle_radius_is_the_sum_of_single_obstacles(obstacle_set):
    rng = np.random.default_rng(3)
    rho0 = rng.uniform(0.1, 0.4, len(obstacle_set))
    points = rng.uniform(-0.4, 0.4, size=(20, 3))
    together = fields.repulsive_potential(points, obstacle_set, 0.5, rho0)
    single = sum(fields.repulsive_potential(points, [b], 0.5, r) for b, r in zip(obstacle_set, rho0, strict=True))
    np.testing.assert_allclose(together, single, rtol=1e-12)
    force = fields.repulsive_force(points, obstacle_set, 0.5, rho0)
    single = sum(fields.repulsive_force(points, [b], 0.5, r) for b, r in zip(obstacle_set, rho0, strict=True))
    np.testing.assert_allclose(force, single, rtol=1e-12)


# --- joint torques -----------------------------------------------------------------------------------
ARM = Scara(a1=0.55, a2=0.4, d1=0.35)
GAINS = {"zeta": (2.0, 1.3), "eta": (0.7, 0.4)}  # unequal, so swapping O2 and O3 would show


def configurations(n, seed):
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(-3, 3, n), rng.uniform(-3, 3, n), rng.uniform(0.02, 0.33, n)])


def obstacles_near(q, seed):
    """Obstacles inside the influence of O2, O3 and the middle of link 2 and the quill at q."""
    rng = np.random.default_rng(seed)
    body = ARM.body_points(q)
    anchors = [body[2], body[4], 0.5 * (body[2] + body[3]), 0.5 * (body[3] + body[4])]
    return np.array(
        [
            a + rng.uniform(0.06, 0.12) * v / np.linalg.norm(v)
            for a, v in zip(anchors, rng.normal(size=(4, 3)), strict=True)
        ]
    )


@pytest.mark.parametrize("control_points", ["origins", "links"])
@pytest.mark.parametrize("switch_distance", [None, 0.4])
@pytest.mark.parametrize("rho0", [0.2, (0.15, 0.25, 0.2, 0.18)])
def test_torque_is_minus_the_gradient_of_the_potential(control_points, switch_distance, rho0):
    goal = np.array([0.4, 1.1, 0.2])
    kwargs = dict(arm=ARM, rho0=rho0, switch_distance=switch_distance, control_points=control_points, **GAINS)
    for k, q in enumerate(configurations(8, seed=4)):
        obstacles = obstacles_near(q, seed=k)
        tau = fields.torque(q, goal, obstacles, **kwargs)
        grad = gradient(lambda x, obstacles=obstacles: fields.potential(x, goal, obstacles, **kwargs), q)
        assert_close(tau, -grad, rel=1e-5)
        # the obstacles do push: the test would notice a repulsion that is silently zero
        assert np.linalg.norm(tau - fields.torque(q, goal, (), **{**kwargs, "rho0": 0.2})) > 1e-3


def test_links_mode_adds_the_floating_control_points():
    q = np.array([0.3, 1.2, 0.33])
    body = ARM.body_points(q)
    b = 0.5 * (body[3] + body[4]) + np.array([0.05, 0.0, 0.0])  # beside the middle of the quill
    goal = np.array([0.4, 1.1, 0.2])
    kwargs = dict(arm=ARM, rho0=0.1)
    assert np.linalg.norm(body[2:] - b, axis=1).min() > 0.1  # O2, the quill's top and O3 are out of reach
    origins_only = fields.potential(q, goal, [b], **kwargs)
    links = fields.potential(q, goal, [b], control_points="links", eta_body=0.3, **kwargs)
    np.testing.assert_allclose(links - origins_only, 0.5 * 0.3 * (1 / 0.05 - 1 / 0.1) ** 2, rtol=1e-9)
    # the push on the quill is horizontal: the quill's own joint d3 feels nothing, theta1 does
    tau = fields.torque(q, goal, [b], control_points="links", eta_body=0.3, **kwargs)
    tau0 = fields.torque(q, goal, [b], **kwargs)
    np.testing.assert_allclose(tau[2], tau0[2], atol=1e-12)
    assert abs(tau[0] - tau0[0]) > 1.0


def test_potential_is_the_report_sum_for_one_obstacle_near_o2():
    q, goal = np.array([0.2, 0.9, 0.1]), np.array([1.0, 0.5, 0.25])
    o, og = ARM.origins(q), ARM.origins(goal)
    b = o[2] + np.array([0.0, 0.1, 0.0])
    assert np.linalg.norm(o[3] - b) > 0.2
    expected = (
        0.5 * 2.0 * np.sum((o[2] - og[2]) ** 2)
        + 0.5 * 1.3 * np.sum((o[3] - og[3]) ** 2)
        + 0.5 * 0.7 * (1 / 0.1 - 1 / 0.2) ** 2
    )
    np.testing.assert_allclose(fields.potential(q, goal, [b], arm=ARM, rho0=0.2, **GAINS), expected, rtol=1e-12)
    # tau = J2^T F2 + J3^T F3 with the corrected signs
    f2 = -2.0 * (o[2] - og[2]) + 0.7 * (1 / 0.1 - 1 / 0.2) / 0.1**2 * np.array([0.0, -1.0, 0.0])
    f3 = -1.3 * (o[3] - og[3])
    np.testing.assert_allclose(
        fields.torque(q, goal, [b], arm=ARM, rho0=0.2, **GAINS),
        ARM.jacobian(q, 2).T @ f2 + ARM.jacobian(q, 3).T @ f3,
        rtol=1e-10,
    )


# --- batches and shapes -------------------------------------------------------------------------------
@pytest.mark.parametrize("control_points", ["origins", "links"])
def test_batch_equals_a_loop(control_points):
    qs = configurations(7, seed=5)
    obstacles = np.vstack([obstacles_near(q, seed=9) for q in qs[:2]] + [np.array(REPORT_OBSTACLES)])
    kwargs = dict(arm=ARM, control_points=control_points, rho0=0.25, **GAINS)
    potential = fields.potential(qs, REPORT_GOAL, obstacles, **kwargs)
    torque = fields.torque(qs, REPORT_GOAL, obstacles, **kwargs)
    assert potential.shape == (7,)
    assert torque.shape == (7, 3)
    singles = [fields.potential(q, REPORT_GOAL, obstacles, **kwargs) for q in qs]
    assert all(np.shape(u) == () for u in singles)
    np.testing.assert_allclose(potential, singles, rtol=1e-13)
    singles = [fields.torque(q, REPORT_GOAL, obstacles, **kwargs) for q in qs]
    assert all(np.shape(t) == (3,) for t in singles)
    np.testing.assert_allclose(torque, singles, rtol=1e-13, atol=1e-13)


# --- rho = 0, no obstacles, many obstacles -------------------------------------------------------------
@pytest.mark.parametrize("control_points", ["origins", "links"])
@pytest.mark.parametrize("where", [2, 3])
def test_obstacle_exactly_on_an_origin_is_finite_and_silent(control_points, where):
    q = np.array([0.4, 1.0, 0.12])
    b = ARM.origins(q)[where]
    kwargs = dict(arm=ARM, control_points=control_points, **GAINS)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        u = fields.potential(q, REPORT_GOAL, [b], **kwargs)
        tau = fields.torque(q, REPORT_GOAL, [b], **kwargs)
        force = fields.repulsive_force(b, [b], 0.5, 0.2)
        energy = fields.repulsive_potential(b, [b], 0.5, 0.2)
    assert np.isfinite(u) and u > 1e20  # floored at RHO_FLOOR: huge but finite
    np.testing.assert_allclose(energy, 0.5 * 0.5 * (1 / fields.RHO_FLOOR - 1 / 0.2) ** 2)
    assert np.all(np.isfinite(tau))
    np.testing.assert_array_equal(force, 0.0)  # no direction at rho = 0, so no force


def test_no_obstacles_leaves_only_the_attractive_wells():
    qs = configurations(5, seed=6)
    og = ARM.origins(REPORT_GOAL)
    o = ARM.origins(qs)
    expected = 0.5 * 2.0 * np.sum((o[:, 2] - og[2]) ** 2, axis=1) + 0.5 * 1.3 * np.sum((o[:, 3] - og[3]) ** 2, axis=1)
    for empty in ((), [], np.zeros((0, 3))):
        np.testing.assert_allclose(fields.potential(qs, REPORT_GOAL, empty, arm=ARM, **GAINS), expected, rtol=1e-13)
        for control_points in fields.CONTROL_POINTS:
            tau = fields.torque(qs, REPORT_GOAL, empty, arm=ARM, control_points=control_points, **GAINS)
            f2, f3 = -2.0 * (o[:, 2] - og[2]), -1.3 * (o[:, 3] - og[3])
            expected_tau = np.einsum("nij,ni->nj", ARM.jacobian(qs, 2), f2) + np.einsum(
                "nij,ni->nj", ARM.jacobian(qs, 3), f3
            )
            np.testing.assert_allclose(tau, expected_tau, rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("control_points", ["origins", "links"])
def test_hundreds_of_obstacles_add_up(control_points):
    rng = np.random.default_rng(8)
    obstacles = np.column_stack([rng.uniform(-1, 1, 400), rng.uniform(-1, 1, 400), rng.uniform(0, 0.3, 400)])
    first, second = obstacles[:250], obstacles[250:]
    qs = configurations(4, seed=10)
    kwargs = dict(arm=ARM, control_points=control_points, **GAINS)
    for func in (fields.potential, fields.torque):
        bare = func(qs, REPORT_GOAL, (), **kwargs)
        both = func(qs, REPORT_GOAL, obstacles, **kwargs)
        parts = func(qs, REPORT_GOAL, first, **kwargs) + func(qs, REPORT_GOAL, second, **kwargs) - bare
        assert np.all(np.isfinite(both))
        np.testing.assert_allclose(both, parts, rtol=1e-9, atol=1e-9)
        assert not np.allclose(both, bare)  # some of the 400 are within reach


def test_make_field_defaults_are_the_report():
    field = fields.make_field(REPORT_GOAL, REPORT_OBSTACLES)
    assert field.zeta == (3.0, 2.5)
    assert field.eta == (0.5, 0.5)
    np.testing.assert_array_equal(field.rho0, [0.2, 0.2, 0.2])
    assert field.control_points == "origins"
    assert field.arm == Scara()
    np.testing.assert_allclose(field.goal_origins, Scara().origins(REPORT_GOAL)[2:])
    assert math.isclose(field.potential(np.array(REPORT_GOAL)), 0.0, abs_tol=1e-15)  # goal outside every rho0
