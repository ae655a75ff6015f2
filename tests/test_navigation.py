"""The wavefront planner: a BFS wave is a navigation function; its plans keep the path contract."""

from __future__ import annotations

import itertools
import math
from collections import deque

import numpy as np
import pytest
from plan_contract import WALL, assert_plan_contract

from scara_course import CollisionError, InputValueError, JointLimitError, Scara, seed_obstacles
from scara_course.planning._paths import body_clearance, densify
from scara_course.planning.navigation import wave, wavefront
from scara_course.planning.plans import path_length


@pytest.fixture(scope="module")
def trap_plan():
    start, goal, obstacles = WALL
    return wavefront(start, goal, obstacles, clearance=0.05)


def test_wavefront_solves_the_trap(trap_plan):
    start, goal, _ = WALL
    assert_plan_contract(trap_plan, start, goal, 0.05)
    # link 1 sweeps over the obstacle at theta1 = 0: the only way is round the back, through theta1 = pi
    theta1 = trap_plan.path[:, 0]
    assert theta1.min() < -math.pi + 0.2 or theta1.max() > math.pi - 0.2


def test_wavefront_solves_the_report_scenario():
    scenario = seed_obstacles()
    plan = wavefront(scenario.start, scenario.goal, scenario.obstacles, clearance=0.05)
    assert_plan_contract(plan, scenario.start, scenario.goal, 0.05)


def test_wavefront_reports_build_and_query_times(trap_plan):
    assert trap_plan.build_time > 0 and trap_plan.query_time > 0
    assert trap_plan.elapsed == pytest.approx(trap_plan.build_time + trap_plan.query_time)
    summary = trap_plan.to_dict()
    assert summary["build_time"] == trap_plan.build_time and summary["status"] == "converged"


def test_the_wave_has_no_local_minimum(trap_plan):
    """Every node the wave reached, except the goal's, has a neighbour one step nearer: descent always arrives."""
    steps = trap_plan.wave
    reached = np.argwhere(steps > 0)
    shape = np.array(steps.shape)
    offsets = np.array([o for o in np.ndindex(3, 3, 3) if o != (1, 1, 1)]) - 1
    around = reached[:, None, :] + offsets[None]
    around[..., :2] %= shape[:2]  # theta1, theta2 wrap round
    inside = (around[..., 2] >= 0) & (around[..., 2] < shape[2])
    around[..., 2] = np.clip(around[..., 2], 0, shape[2] - 1)
    values = np.where(inside, steps[around[..., 0], around[..., 1], around[..., 2]], -1)
    lower = np.where(values >= 0, values, np.iinfo(values.dtype).max).min(axis=1)
    np.testing.assert_array_equal(lower, steps[tuple(reached.T)] - 1)
    assert np.count_nonzero(steps == 0) == 1


def _deque_wave(free, goal, periodic):
    """A plain breadth-first search, one node at a time: the reference for the vectorised wave."""
    shape = free.shape
    steps = np.full(shape, -1)
    steps[goal] = 0
    queue = deque([goal])
    moves = [m for m in np.ndindex(*(3,) * free.ndim) if any(v != 1 for v in m)]
    while queue:
        node = queue.popleft()
        for move in moves:
            nxt = []
            for axis, (v, m) in enumerate(zip(node, move, strict=True)):
                w = v + m - 1
                if periodic[axis]:
                    w %= shape[axis]
                elif not 0 <= w < shape[axis]:
                    break
                nxt.append(w)
            else:
                nxt = tuple(nxt)
                if free[nxt] and steps[nxt] < 0:
                    steps[nxt] = steps[node] + 1
                    queue.append(nxt)
    return steps


@pytest.mark.parametrize("periodic", [(True, False), (False, False), (True, True)])
def test_wave_equals_a_plain_breadth_first_search(periodic):
    rng = np.random.default_rng(0)
    free = rng.random((23, 17)) > 0.35
    free[4, 5] = True
    np.testing.assert_array_equal(wave(free, (4, 5), periodic), _deque_wave(free, (4, 5), periodic))


def test_wave_equals_a_plain_breadth_first_search_on_the_planners_grid():
    """3-D, theta1 and theta2 wrapping round and d3 not, as the wavefront spreads it."""
    rng = np.random.default_rng(1)
    free = rng.random((9, 8, 5)) > 0.3
    free[2, 3, 1] = True
    periodic = (True, True, False)
    np.testing.assert_array_equal(wave(free, (2, 3, 1), periodic), _deque_wave(free, (2, 3, 1), periodic))


def test_wave_refuses_a_blocked_goal_and_a_wrong_periodic():
    free = np.ones((5, 5), dtype=bool)
    free[2, 2] = False
    with pytest.raises(InputValueError, match="goal"):
        wave(free, (2, 2))
    with pytest.raises(InputValueError, match="periodic"):
        wave(free, (0, 0), (True,))


def test_no_path_is_a_status_not_an_exception():
    """theta1 limited to (-1.5, 1.5): link 1 cannot pass the obstacle on the x axis, and cannot go round."""
    start, goal, obstacles = WALL
    arm = Scara(theta1_limits=(-1.5, 1.5))
    plan = wavefront(start, goal, obstacles, arm=arm, clearance=0.05, cells=(64, 64, 4))
    assert plan.status == "no_path" and not plan.converged
    np.testing.assert_array_equal(plan.path, [start])


def test_a_limited_joint_is_not_wrapped():
    """With theta1 limited to (-3, 3) the way from -2.9 to 2.9 is the long one, inside the limits."""
    arm = Scara(theta1_limits=(-3.0, 3.0))
    start, goal = (-2.9, 0.5, 0.1), (2.9, 0.5, 0.1)
    plan = wavefront(start, goal, [], arm=arm, clearance=0.05, cells=(64, 16, 4))
    assert_plan_contract(plan, start, goal, 0.05)
    assert plan.path[:, 0].max() <= 3.0 and path_length(plan.path) > 5.8


def test_start_or_goal_in_collision_is_an_error():
    start, goal, obstacles = WALL
    touching = (0.0, 0.6, 0.15)  # link 1 lies on the obstacle
    with pytest.raises(CollisionError, match="start"):
        wavefront(touching, goal, obstacles)
    with pytest.raises(CollisionError, match="goal"):
        wavefront(start, touching, obstacles)
    # 0.3 m from the obstacle is fine at clearance 0.05 and in collision at clearance 0.5
    with pytest.raises(CollisionError, match="start"):
        wavefront(start, goal, obstacles, clearance=0.5)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"cells": (64, 64)}, "cells"),
        ({"cells": (64, 64, 1)}, r"cells\[2\]"),
        ({"cells": "big"}, "cells"),
        ({"clearance": -0.1}, "clearance"),
        ({"clearance": math.nan}, "clearance"),
    ],
)
def test_bad_arguments_are_named(kwargs, name):
    start, goal, obstacles = WALL
    with pytest.raises(InputValueError, match=name):
        wavefront(start, goal, obstacles, **kwargs)


def test_a_start_beyond_the_limits_is_a_joint_limit_error():
    with pytest.raises(JointLimitError, match="start"):
        wavefront((0.0, 0.5, 0.5), (1.0, 0.5, 0.1), [])


def test_densify_takes_the_short_way_round_and_keeps_the_ends():
    waypoints = np.array([[3.1, 0.0, 0.0], [-3.1, 0.2, 0.1]])
    path = densify(waypoints)
    assert path_length(path) == pytest.approx(math.hypot(2 * math.pi - 6.2, 0.2, 0.1))
    np.testing.assert_array_equal(path[0], waypoints[0])
    assert path[-1, 0] == pytest.approx(-3.1 + 2 * math.pi)  # continuous: the same angle, one turn on
    assert np.abs(np.diff(path, axis=0)).max() <= 0.02


def test_the_clearance_of_one_configuration_equals_the_batchs():
    """The scalar path (OMPL's validity test) against the batch buffers: radii, a retracted quill, NaN."""
    arm = Scara(a1=0.45, a2=0.35, d1=0.4)
    rng = np.random.default_rng(4)
    q = np.column_stack([rng.uniform(-4, 4, (300, 2)), rng.uniform(0, 0.3, 300)])
    q[:20, 2] = 0.0  # the quill's segment degenerates to a point
    obstacles = rng.uniform(-0.8, 0.8, (6, 3))
    radii = rng.uniform(0.0, 0.05, 6)
    batch = body_clearance(arm, q, obstacles, radii)
    one = np.array([body_clearance(arm, row, obstacles, radii) for row in q])
    np.testing.assert_allclose(one, batch, rtol=0, atol=1e-12)
    assert body_clearance(arm, q[0], obstacles, 0.0) == pytest.approx(
        body_clearance(arm, q[:1], obstacles)[0], abs=1e-12
    )
    assert np.isnan(body_clearance(arm, np.array([np.nan, 0.0, 0.1]), obstacles))
    assert body_clearance(arm, q[0], np.zeros((0, 3))) == math.inf


def test_every_plan_s_length_is_its_steps_summed_the_short_way_round():
    """PlanResult.length on the descent's and the wavefront's plans, against the steps summed by hand:
    each revolute step taken the short way round (a step across +-pi is 2 pi less its raw size)."""

    def by_hand(path):
        total = 0.0
        for a, b in itertools.pairwise(path):
            d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]]
            for j in (0, 1):
                while d[j] > math.pi:
                    d[j] -= 2 * math.pi
                while d[j] < -math.pi:
                    d[j] += 2 * math.pi
            total += math.sqrt(d[0] ** 2 + d[1] ** 2 + d[2] ** 2)
        return total

    scenario = seed_obstacles()
    descent = scenario.plan(max_iters=2_000)  # 2,000 steps of length alpha = 1e-4 (the loop's rule)
    assert descent.length == pytest.approx(by_hand(descent.path), rel=1e-12)
    assert descent.length == pytest.approx(2_000 * 1e-4, rel=1e-9)
    grid = wavefront((3.0, 0.5, 0.1), (-3.0, 0.5, 0.1), [], cells=(64, 64, 4))  # across theta1 = +-pi
    assert grid.length == pytest.approx(by_hand(grid.path), rel=1e-12)
    assert grid.length < 1.0  # the short way round, not 6 rad
