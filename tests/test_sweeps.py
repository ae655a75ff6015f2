"""Obstacle sweeps: every cell is what plan() says for that obstacle position."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from scara_course import GoalInfluenceWarning, InputTypeError, InputValueError, seed_free, seed_obstacles
from scara_course.planning.sweeps import COLLISION, ObstacleSweep, min_body_clearance, obstacle_sweep

REPORT = seed_obstacles()


@pytest.fixture(scope="module")
def sweep():
    # b2 over a coarse grid: one cell on the base column (a collision), others clear or trapping
    xs = np.array([-0.6, 0.0, 0.553, 0.9])
    ys = np.array([0.0, 0.226, 0.8])
    return obstacle_sweep(REPORT, 1, xs, ys, progress=False, max_iters=40_000)


def test_grid_shapes_follow_ys_then_xs(sweep):
    assert isinstance(sweep, ObstacleSweep)
    assert sweep.shape == (3, 4) == sweep.iterations.shape == sweep.min_body_clearance.shape == sweep.escapes.shape
    assert sweep.z == REPORT.obstacles[1, 2]
    np.testing.assert_array_equal(sweep.obstacles_at(2, 0)[1], [-0.6, 0.8, 0.2])
    assert sweep.extent == (-0.6, 0.9, 0.0, 0.8)


@pytest.mark.parametrize("cell", [(0, 0), (0, 3), (1, 2), (2, 0), (2, 2), (2, 3)])
def test_each_cell_is_what_plan_gives(sweep, cell):
    i, j = cell
    assert sweep.status[i, j] != COLLISION
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GoalInfluenceWarning)
        result = sweep.scenario_at(i, j).plan(**sweep.plan_keywords)
    assert sweep.status[i, j] == result.status
    assert sweep.iterations[i, j] == result.iterations
    assert sweep.escapes[i, j] == result.escapes
    assert sweep.min_body_clearance[i, j] == result.min_body_clearance


def test_cells_on_the_arm_are_collisions_and_not_planned(sweep):
    # (0, 0, 0.2) is on the base column, at the start and at the goal
    assert sweep.status[0, 1] == COLLISION
    assert sweep.iterations[0, 1] == -1 and math.isnan(sweep.min_body_clearance[0, 1])
    counts = sweep.counts()
    assert sum(counts.values()) == sweep.status.size
    assert counts[COLLISION] == np.count_nonzero(sweep.status == COLLISION) >= 1
    planned = sweep.status != COLLISION
    assert sweep.success_rate() == sweep.converged[planned].mean()


def test_the_sweep_sees_success_and_failure(sweep):
    # the report's own b2 position converges; the trap at (0.553, 0.226) does not
    assert sweep.status[2, 2] == "converged"
    assert sweep.status[1, 2] == "local_minimum"


def test_min_body_clearance_equals_the_full_path_measure(obstacle_plan, links_plan):
    from scara_course.arm.geometry import body_distances

    plans = [
        obstacle_plan,
        links_plan,
        REPORT.replace(obstacles=[[0.898, 0.397, 0.248], [0.553, 0.226, 0.2], [-0.58, 0.4, 0.0]]).plan(
            escape=True, max_escapes=2, max_iters=40_000
        ),
        REPORT.plan(max_iters=10),
    ]
    assert plans[2].escapes == 2  # random walks: steps far longer than alpha
    for result in plans:
        every_row = body_distances(result.arm.body_points(result.path), result.obstacles).min()
        assert min_body_clearance(result) == every_row
    assert min_body_clearance(seed_free().plan(max_iters=100)) == math.inf


def test_adding_an_obstacle():
    result = obstacle_sweep(seed_free(), 0, [0.3, 0.5], [0.7], z=0.1, progress=False, max_iters=2_000)
    assert result.shape == (1, 2)
    assert len(result.scenario.obstacles) == 1
    np.testing.assert_array_equal(result.obstacles_at(0, 1), [[0.5, 0.7, 0.1]])


def test_plan_keywords_reach_the_planner():
    result = obstacle_sweep(REPORT, 2, [-0.58], [0.4], progress=False, max_iters=123)
    assert result.iterations[0, 0] == 123 and result.status[0, 0] == "max_iterations"
    assert result.plan_keywords["max_iters"] == 123


def test_a_progress_bar_can_be_shown(capsys):
    obstacle_sweep(REPORT, 2, [-0.58, -0.5], [0.4], progress=True, max_iters=10)
    assert "sweeping obstacle 2" in capsys.readouterr().err


def test_bad_arguments_are_named():
    with pytest.raises(InputTypeError, match="scenario"):
        obstacle_sweep("seed", 0, [0.0], [0.0])
    with pytest.raises(InputValueError, match="index"):
        obstacle_sweep(REPORT, 4, [0.0], [0.0])
    with pytest.raises(InputValueError, match="xs"):
        obstacle_sweep(REPORT, 0, [], [0.0])
    with pytest.raises(InputValueError, match="ys"):
        obstacle_sweep(REPORT, 0, [0.0], [[0.0, 1.0]])
    with pytest.raises(InputValueError, match="obstacles"):
        obstacle_sweep(REPORT, 0, [0.0], [0.0], obstacles=[])
    with pytest.raises(InputTypeError, match="progress"):
        obstacle_sweep(REPORT, 0, [0.0], [0.0], progress="yes")
