"""Timing the report's planned path: shortcut, smoothed, TOPP-RA under joint limits, against the cycloid.

The clearance is measured by a point-to-segment distance typed here (not the module's geometry
code); the limits are checked at 1 kHz on a grid offset from any the module used.
"""

from __future__ import annotations

import importlib.util
import itertools
import math

import numpy as np
import pytest

from scara_course import InputValueError, Scara, time_parameterize, timed_plan
from scara_course.motion.timing import cycloid_timing, shortcut
from scara_course.motion.trajectory import cycloidal

# found, not imported: every test process collects this module, and importing toppra costs a second
pytestmark = pytest.mark.skipif(
    importlib.util.find_spec("toppra") is None, reason="the motion extra (toppra) is not installed"
)

V_MAX = np.array([3.0, 4.0, 1.0])  # rad/s, rad/s, m/s
A_MAX = np.array([10.0, 15.0, 5.0])  # rad/s^2, rad/s^2, m/s^2


def _clearance(arm, q, obstacles):
    """Smallest distance from any obstacle to the body's four segments, by hand: shape (N,)."""
    pts = arm.body_points(q)  # (N, 5, 3)
    best = np.full(len(q), np.inf)
    for j in range(4):
        a, b = pts[:, j, None, :], pts[:, j + 1, None, :]
        d = b - a
        for p in np.asarray(obstacles):
            dd = (d * d).sum(-1)
            t = np.where(dd > 0, ((p - a) * d).sum(-1) / np.where(dd > 0, dd, 1.0), 0.0).clip(0.0, 1.0)
            dist = np.linalg.norm(a + t[..., None] * d - p, axis=-1)[:, 0]
            best = np.minimum(best, dist)
    return best


@pytest.fixture(scope="module")
def timed(obstacle_plan):
    return timed_plan(obstacle_plan, V_MAX, A_MAX)


def _one_khz(trajectory):
    t = np.arange(0.0, trajectory.duration, 1e-3) + 0.37e-3  # offset from the module's own check grid
    return t[t <= trajectory.duration]


def test_timed_report_path_respects_the_limits_at_1khz(obstacle_plan, timed):
    assert len(obstacle_plan.path) - 1 == 34_793
    _, qd, qdd = timed.sample(_one_khz(timed))
    assert np.all(np.abs(qd) <= V_MAX), (np.abs(qd).max(0), V_MAX)
    assert np.all(np.abs(qdd) <= A_MAX), (np.abs(qdd).max(0), A_MAX)
    # time-optimal: some limit is reached (not a timing that is merely slow)
    assert max((np.abs(qd) / V_MAX).max(), (np.abs(qdd) / A_MAX).max()) > 0.99


def test_timed_report_path_starts_and_ends_at_rest_at_the_plans_ends(obstacle_plan, timed):
    for t, q_end in ((0.0, obstacle_plan.path[0]), (timed.duration, obstacle_plan.path[-1])):
        q, qd, _ = timed.sample(t)
        np.testing.assert_allclose(q, q_end, atol=1e-9)
        np.testing.assert_allclose(qd, 0.0, atol=1e-9)


def test_timed_report_path_keeps_the_plans_body_clearance(obstacle_plan, timed):
    q, _, _ = timed.sample(np.linspace(0.0, timed.duration, 20_001))
    step = np.linalg.norm(np.diff(q, axis=0), axis=1).max() * Scara().speed_bound
    planned = _clearance(obstacle_plan.arm, obstacle_plan.path, obstacle_plan.obstacles).min()
    assert planned == pytest.approx(obstacle_plan.min_body_clearance, abs=1e-12)
    # between samples a body point moves at most `step`: the true minimum is above sampled - step / 2
    assert _clearance(obstacle_plan.arm, q, obstacle_plan.obstacles).min() - step / 2 >= planned


def test_timed_report_path_is_faster_than_the_per_segment_cycloid(timed):
    cycloid = cycloid_timing(timed.waypoints, V_MAX, A_MAX)
    assert timed.duration < cycloid.duration
    print(f"TOPP-RA {timed.duration:.3f} s, per-segment cycloid {cycloid.duration:.3f} s")


def test_shortcut_segments_keep_the_clearance(obstacle_plan):
    arm, obstacles = obstacle_plan.arm, obstacle_plan.obstacles
    required = 0.5 * obstacle_plan.min_body_clearance
    corners = shortcut(arm, obstacle_plan.path, obstacles, required)
    assert 2 <= len(corners) < len(obstacle_plan.path) // 100
    for a, b in itertools.pairwise(corners):
        q = a + np.linspace(0.0, 1.0, 4001)[:, None] * (b - a)
        step = np.linalg.norm(b - a) / 4000 * arm.speed_bound
        assert _clearance(arm, q, obstacles).min() - step / 2 >= required


def test_cycloid_segments_are_the_reports_cycloid_at_the_limit():
    waypoints = np.array([[0.0, 0.0, 0.0], [0.6, -0.2, 0.1], [0.2, 0.9, 0.25]])
    cycloid = cycloid_timing(waypoints, V_MAX, A_MAX)
    T = cycloid.durations[0]
    q, qd, qdd = cycloid.sample(np.linspace(0.0, T, 101))
    np.testing.assert_allclose(q, cycloidal(waypoints[0], waypoints[1], 101), atol=1e-12)
    # the shortest segment the limits allow: one joint is exactly at its velocity or acceleration limit
    ratio = max((np.abs(qd) / V_MAX).max(), (np.abs(qdd) / A_MAX).max())
    assert ratio == pytest.approx(1.0, abs=2e-3)


def test_time_parameterize_passes_through_its_waypoints_within_the_limits():
    waypoints = np.array([[0.0, 0.0, 0.0], [0.6, -0.2, 0.1], [0.2, 0.9, 0.25], [-0.4, 1.2, 0.05]])
    trajectory = time_parameterize(waypoints, V_MAX, A_MAX)
    t = _one_khz(trajectory)
    q, qd, qdd = trajectory.sample(t)
    assert np.all(np.abs(qd) <= V_MAX) and np.all(np.abs(qdd) <= A_MAX)
    dist = np.linalg.norm(q[:, None, :] - waypoints[None], axis=-1).min(axis=0)
    assert dist.max() < 0.02  # every waypoint is passed within a 1 kHz sample's travel
    # scalar t gives shape (3,), an array (N, 3); velocity is the derivative of position
    assert trajectory.sample(0.1)[0].shape == (3,)
    h = 1e-6
    fd = (trajectory.sample(0.2 + h)[0] - trajectory.sample(0.2 - h)[0]) / (2 * h)
    np.testing.assert_allclose(trajectory.sample(0.2)[1], fd, rtol=1e-5, atol=1e-7)


def test_bad_timing_inputs_are_named():
    waypoints = np.array([[0.0, 0.0, 0.0], [0.5, 0.5, 0.1]])
    with pytest.raises(InputValueError, match="v_max"):
        time_parameterize(waypoints, -1.0, A_MAX)
    with pytest.raises(InputValueError, match="a_max"):
        time_parameterize(waypoints, V_MAX, [1.0, 2.0])
    with pytest.raises(InputValueError, match="repeated"):
        time_parameterize(np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 0, 0]]), V_MAX, A_MAX)
    for timing in (time_parameterize, cycloid_timing):  # one check of the waypoints for every timed motion
        with pytest.raises(InputValueError, match="K >= 2"):
            timing(waypoints[:1], V_MAX, A_MAX)
        with pytest.raises(InputValueError, match="repeated"):
            timing(np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 0, 0]]), V_MAX, A_MAX)
    trajectory = time_parameterize(waypoints, V_MAX, A_MAX)
    with pytest.raises(InputValueError, match="duration"):
        trajectory.sample(trajectory.duration + 1.0)
    with pytest.raises(InputValueError, match="t must"):
        trajectory.sample(math.nan)
