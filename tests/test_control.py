"""Tracking the timed report path: computed torque holds the tool within 1 mm, plain PD does not.

The torque limits are the course's stated motor ratings, TAU_MAX; the computed-torque commands
never need clipping. The simulated motion is replayed in MuJoCo in ``tests/test_mujoco.py``.
"""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest

from scara_course import InputValueError, LinkParameters, Scara, timed_plan
from scara_course.motion.control import track

# found, not imported: every test process collects this module, and importing toppra costs a second
pytestmark = pytest.mark.skipif(
    importlib.util.find_spec("toppra") is None, reason="the motion extra (toppra) is not installed"
)

V_MAX = np.array([3.0, 4.0, 1.0])
A_MAX = np.array([10.0, 15.0, 5.0])
TAU_MAX = np.array([200.0, 80.0, 60.0])  # N m, N m, N


@pytest.fixture(scope="module")
def runs(obstacle_plan):
    trajectory = timed_plan(obstacle_plan, V_MAX, A_MAX)
    arm = obstacle_plan.arm
    return trajectory, {c: track(arm, trajectory, TAU_MAX, controller=c) for c in ("computed_torque", "pd")}


def test_computed_torque_keeps_the_tool_within_1_mm_inside_the_torque_limits(runs):
    _, results = runs
    ct = results["computed_torque"]
    assert ct.max_end_effector_error < 1e-3, ct.max_end_effector_error
    assert np.all(np.abs(ct.tau) <= TAU_MAX)
    assert ct.saturated == 0.0  # the commands were inside the limits, not clipped into them


def test_plain_pd_does_not(runs):
    _, results = runs
    pd = results["pd"]
    assert np.all(np.abs(pd.tau) <= TAU_MAX)
    assert pd.max_end_effector_error > 1e-3, pd.max_end_effector_error


def test_computed_torque_applies_the_plans_inverse_dynamics(runs, obstacle_plan):
    # near the plan the feedback terms are small (they correct the 1 ms hold's lag): the torques are
    # M qdd + C qd + g of the trajectory within 5 % of each limit
    trajectory, results = runs
    ct = results["computed_torque"]
    q, qd, qdd = trajectory.sample(ct.t)
    feedforward = obstacle_plan.arm.inverse_dynamics(q, qd, qdd)
    assert np.all(np.abs(ct.tau - feedforward).max(axis=0) < 0.05 * TAU_MAX)
    # and the field's tau = J^T F is not it: the motors need far more on joint 1 than any descent step
    assert np.abs(feedforward[:, 0]).max() > 10.0


def test_a_payload_the_model_ignores_costs_accuracy(runs, obstacle_plan):
    trajectory, results = runs
    heavy = Scara(link_parameters=LinkParameters(m3=LinkParameters().m3 + 1.0))  # 1 kg the controller does not know
    off = track(obstacle_plan.arm, trajectory, TAU_MAX, plant=heavy)
    assert off.max_end_effector_error > results["computed_torque"].max_end_effector_error * 10


def test_bad_tracking_inputs_are_named(runs, obstacle_plan):
    trajectory, _ = runs
    with pytest.raises(InputValueError, match="controller"):
        track(obstacle_plan.arm, trajectory, TAU_MAX, controller="pid")
    with pytest.raises(InputValueError, match="tau_max"):
        track(obstacle_plan.arm, trajectory, [1.0, -2.0, 3.0])
