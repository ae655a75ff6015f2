"""Goal-aware repulsion (Ge and Cui 2000): the GNRON case of the report's scenario, tau = -grad U."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import scara_course as sc
from scara_course.errors import InputValueError
from scara_course.planning import _fast, fields

GNRON_OBSTACLES = [(0.898, 0.397, 0.248), (0.58, 0.8, 0.2), (-0.55, 0.37, 0.0)]  # b3 moved next to the goal


def _gnron():
    return sc.seed_obstacles().replace(obstacles=GNRON_OBSTACLES, name="gnron")


def test_classic_repulsion_cannot_reach_a_goal_inside_an_influence_and_goal_aware_can():
    scenario = _gnron()
    with pytest.warns(sc.GoalInfluenceWarning):
        classic = scenario.plan()
    assert classic.status == "goal_in_influence"
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the goal is a minimum again: nothing to warn about
        goal_aware = scenario.plan(repulsion="goal-aware")
    assert goal_aware.converged and goal_aware.goal_in_influence == ()
    gap = np.linalg.norm(sc.arm.kinematics.joint_difference(goal_aware.final, scenario.goal))
    assert gap < goal_aware.settings["eps"]


@pytest.mark.skipif(not _fast.available(), reason="no numba")
def test_goal_aware_paths_are_identical_on_both_backends():
    scenario = _gnron()
    python = scenario.plan(backend="python", repulsion="goal-aware", goal_power=3.0)
    numba = scenario.plan(backend="numba", repulsion="goal-aware", goal_power=3.0)
    assert python.status == numba.status
    np.testing.assert_array_equal(python.path, numba.path)


@pytest.mark.parametrize("control_points", ["origins", "links"])
@pytest.mark.parametrize("goal_power", [1.5, 2.0, 3.0])
def test_goal_aware_torque_is_minus_the_gradient_of_its_potential(control_points, goal_power):
    scenario = _gnron()
    keywords = dict(
        obstacles=scenario.obstacles, repulsion="goal-aware", goal_power=goal_power, control_points=control_points
    )
    rng = np.random.default_rng(3)
    # configurations near the goal: O3 inside b3's influence, where the goal-aware term acts
    q = scenario.goal + rng.uniform(-0.15, 0.15, (12, 3)) * [1.0, 1.0, 0.3]
    q[:, 2] = np.clip(q[:, 2], 0.01, 0.29)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        tau = fields.torque(q, scenario.goal, **keywords)
        h = 1e-6
        gradient = np.stack(
            [
                (
                    fields.potential(q + h * e, scenario.goal, **keywords)
                    - fields.potential(q - h * e, scenario.goal, **keywords)
                )
                / (2 * h)
                for e in np.eye(3)
            ],
            axis=-1,
        )
    np.testing.assert_allclose(tau, -gradient, rtol=1e-5, atol=1e-6)
    # and the goal-aware term really acted somewhere
    classic = fields.torque(q, scenario.goal, obstacles=scenario.obstacles, control_points=control_points)
    assert np.abs(tau - classic).max() > 1e-3


def test_goal_aware_potential_is_the_classic_one_times_the_goal_distance_to_the_power():
    # one obstacle, a point of O3 inside its influence: U_rep = eta/2 (1/rho - 1/rho0)^2 |O3 - O3_goal|^n
    arm = sc.Scara()
    goal = np.array([1.0, 1.2, 0.1])
    q = np.array([1.1, 1.25, 0.12])
    o2, o3 = arm.origins(q)[2:]
    g2, g3 = arm.origins(goal)[2:]
    obstacle = o3 + np.array([0.05, -0.03, 0.02])
    rho, n, eta, rho0 = np.linalg.norm(o3 - obstacle), 2.5, 0.5, 0.2
    assert rho < rho0 and np.linalg.norm(o2 - obstacle) > rho0  # only O3 feels it
    expected = 0.5 * 3.0 * np.sum((o2 - g2) ** 2) + 0.5 * 2.5 * np.sum((o3 - g3) ** 2)  # the attractive wells
    expected += 0.5 * eta * (1 / rho - 1 / rho0) ** 2 * np.linalg.norm(o3 - g3) ** n
    got = fields.potential(q, goal, [obstacle], repulsion="goal-aware", goal_power=n)
    assert got == pytest.approx(expected, rel=1e-12)
    assert fields.potential(goal, goal, [obstacle], repulsion="goal-aware", goal_power=n) == 0.0


def test_the_default_is_classic_and_the_report_numbers_stay(obstacle_plan):
    assert obstacle_plan.field.repulsion == "classic" and obstacle_plan.iterations == 34_793


@pytest.mark.parametrize(("key", "value"), [("repulsion", "goal"), ("goal_power", 1.0), ("goal_power", "2")])
def test_bad_goal_aware_settings_are_refused_by_name(key, value):
    with pytest.raises((InputValueError, TypeError), match=key):
        sc.plan(sc.seed_obstacles().start, sc.seed_obstacles().goal, **{key: value})


def test_the_explorer_switches_to_goal_aware_repulsion_and_arrives():
    import matplotlib

    matplotlib.use("Agg")
    from scara_course.views.widgets import obstacle_explorer

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        app = obstacle_explorer(_gnron().replace(alpha=1e-3))
        assert app.plan.status == "goal_in_influence"
        app.repulsion.value = "goal-aware"
    assert app.plan.converged and app.plan.field.repulsion == "goal-aware"
    assert "scara-repulsion" in app.repulsion._dom_classes
    app.figure.clear()
