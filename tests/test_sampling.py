"""Sampling-based planning with OMPL: the trap, the report's scenario, seeds, statuses and errors."""

from __future__ import annotations

import numpy as np
import pytest
from plan_contract import WALL, assert_plan_contract

import scara_course.planning.sampling as sampling
from scara_course import CollisionError, InputValueError, Scara, seed_obstacles
from scara_course.planning._paths import body_clearance

pytest.importorskip("ompl", reason="the plan extra (OMPL) is not installed")


@pytest.fixture(scope="module")
def trap_plan():
    start, goal, obstacles = WALL
    return sampling.plan_sampling(start, goal, obstacles, clearance=0.05, seed=0)


def test_rrt_connect_solves_the_trap(trap_plan):
    start, goal, _ = WALL
    assert_plan_contract(trap_plan, start, goal, 0.05)
    assert trap_plan.validity_checks > 0 and 0 < trap_plan.validity_time < trap_plan.elapsed


def test_rrt_connect_solves_the_report_scenario():
    scenario = seed_obstacles()
    plan = sampling.plan_sampling(scenario.start, scenario.goal, scenario.obstacles, clearance=0.05, seed=3)
    assert_plan_contract(plan, scenario.start, scenario.goal, 0.05)


def test_the_same_seed_gives_the_same_path_and_another_seed_another(trap_plan):
    start, goal, obstacles = WALL
    again = sampling.plan_sampling(start, goal, obstacles, clearance=0.05, seed=0)
    np.testing.assert_array_equal(again.path, trap_plan.path)
    other = sampling.plan_sampling(start, goal, obstacles, clearance=0.05, seed=1, simplify=False)
    first = sampling.plan_sampling(start, goal, obstacles, clearance=0.05, seed=0, simplify=False)
    assert not np.array_equal(other.waypoints, first.waypoints)


def test_waypoints_keep_the_spare_clearance_that_covers_unchecked_stretches(trap_plan):
    """OMPL checks motions every MOTION_RESOLUTION per joint; accepted states keep the body's possible travel spare."""
    assert trap_plan.settings["motion_resolution"] == sampling.MOTION_RESOLUTION  # the start has room to spare
    spare = trap_plan.arm.speed_bound * np.sqrt(3.0) * sampling.MOTION_RESOLUTION / 2.0
    inner = trap_plan.waypoints[1:-1]
    assert np.all(body_clearance(trap_plan.arm, inner, trap_plan.obstacles) >= 0.05 + spare)


def test_a_start_with_little_to_spare_gets_a_finer_resolution():
    """The report's start 52 mm from a moved b1: less than the spare, so motions are checked more finely."""
    scenario = seed_obstacles()
    obstacles = scenario.obstacles.copy()
    obstacles[0, :2] = (0.763, 0.021)
    assert 0.05 < body_clearance(scenario.arm, scenario.start, obstacles) < 0.0535
    plan = sampling.plan_sampling(scenario.start, scenario.goal, obstacles, clearance=0.05, seed=1)
    assert_plan_contract(plan, scenario.start, scenario.goal, 0.05)
    assert sampling.MIN_RESOLUTION <= plan.settings["motion_resolution"] < sampling.MOTION_RESOLUTION


@pytest.mark.parametrize("planner", ["RRT", "PRM"])
def test_other_planners_solve_the_trap(planner):
    start, goal, obstacles = WALL
    # the planner stops when solved; a loaded machine needed more than 0.5 s
    plan = sampling.plan_sampling(start, goal, obstacles, clearance=0.05, planner=planner, time_limit=5.0)
    assert_plan_contract(plan, start, goal, 0.05)
    assert plan.planner == planner and plan.to_dict()["planner"] == planner


def test_none_found_in_time_is_a_status_not_an_exception():
    """theta1 limited to (-1.5, 1.5): the free space has two halves, so no planner can join them."""
    start, goal, obstacles = WALL
    plan = sampling.plan_sampling(start, goal, obstacles, arm=Scara(theta1_limits=(-1.5, 1.5)), time_limit=0.2)
    assert plan.status == "not_found" and not plan.converged
    np.testing.assert_array_equal(plan.path, [start])


def test_start_in_collision_is_an_error():
    _, goal, obstacles = WALL
    with pytest.raises(CollisionError, match="start"):
        sampling.plan_sampling((0.0, 0.6, 0.15), goal, obstacles)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"planner": "AStar"}, "planner"),
        ({"time_limit": 0}, "time_limit"),
        ({"seed": -1}, "seed"),
    ],
)
def test_bad_arguments_are_named(kwargs, name):
    start, goal, obstacles = WALL
    with pytest.raises(InputValueError, match=name):
        sampling.plan_sampling(start, goal, obstacles, **kwargs)


def test_without_ompl_the_error_says_how_to_install(monkeypatch):
    monkeypatch.setattr(sampling, "unavailable_reason", lambda: "OMPL cannot be imported (ImportError: test)")
    start, goal, obstacles = WALL
    with pytest.raises(ImportError, match="plan_sampling needs OMPL"):
        sampling.plan_sampling(start, goal, obstacles)
