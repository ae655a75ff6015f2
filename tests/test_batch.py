"""plan_many: one Plan per problem, identical to plan() on each, whatever the mix of outcomes."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from scara_course import (
    CollisionError,
    GoalInfluenceWarning,
    InputTypeError,
    InputValueError,
    JointLimitError,
    plan,
    seed_obstacles,
)
from scara_course.planning import _fast
from scara_course.planning.planner import plan_many

REPORT = seed_obstacles()
B2_TRAP = (0.553, 0.226, 0.2)  # b2 moved here: the report's descent stalls in a local minimum
B2_IN_GOAL = (0.022, 0.506, 0.2)  # b2 moved here: the goal lies inside its influence


def _with_b2(position, *, keep=3):
    obstacles = REPORT.obstacles.copy()
    obstacles[1] = position
    return obstacles[:keep] if keep >= 2 else obstacles[[1]]


def _mix():
    """(obstacles, max_iters) of problems that converge, stall, escape and run out of steps."""
    return [
        (REPORT.obstacles, 40_000),  # converges (34,793 steps)
        (_with_b2(B2_TRAP), 40_000),  # local minimum, or escapes
        (np.zeros((0, 3)), 40_000),  # no obstacle at all: converges (31,111 steps)
        (_with_b2(B2_IN_GOAL, keep=1), 40_000),  # one obstacle, the goal in its influence
        (REPORT.obstacles[:2], 5_000),  # two obstacles, out of steps
        (np.vstack([REPORT.obstacles, [[0.9, -0.7, 0.2], [-0.3, -0.9, 0.1]]]), 40_000),  # five obstacles
    ]


def _same(a, b):
    assert a.status == b.status
    assert (a.escapes, a.escape_rows, a.goal_in_influence) == (b.escapes, b.escape_rows, b.goal_in_influence)
    assert a.backend == b.backend
    np.testing.assert_array_equal(a.path, b.path)
    np.testing.assert_array_equal(a.obstacles, b.obstacles)
    assert a.settings == b.settings


# the compiled batch packs a group of problems into one kernel call, the single plan is a group of one: two
# code paths. (On the python backend both are the same loop, one problem at a time: no test there; the
# python loop is held to an independent reference below and in test_fast.py.)
@pytest.mark.skipif(not _fast.available(), reason="no numba")
@pytest.mark.parametrize("escape", [False, True])
def test_plan_many_equals_plan_on_each_problem(escape):
    mix = _mix()
    kwargs = {"backend": "numba", "escape": escape, "max_escapes": 2, "stuck_window": 150}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GoalInfluenceWarning)
        singles = [plan(REPORT.start, REPORT.goal, obstacles, max_iters=steps, **kwargs) for obstacles, steps in mix]
        # max_iters is shared by a batch: plan each step budget as its own batch
        batched = []
        for steps in sorted({s for _, s in mix}):
            chosen = [i for i, (_, s) in enumerate(mix) if s == steps]
            got = plan_many(REPORT.start, REPORT.goal, [mix[i][0] for i in chosen], max_iters=steps, **kwargs)
            batched += list(zip(chosen, got, strict=True))
    batched = [result for _, result in sorted(batched, key=lambda pair: pair[0])]
    for single, many in zip(singles, batched, strict=True):
        _same(many, single)
    statuses = {result.status for result in singles}
    assert {"converged", "max_iterations", "goal_in_influence"} <= statuses
    assert "local_minimum" in statuses or escape
    assert any(result.escapes for result in singles) == escape


def test_plan_many_on_python_follows_the_plain_reference_loop():
    from test_fast import reference_path  # the descent written as plainly as possible

    problems = [REPORT.obstacles, _with_b2(B2_TRAP), np.zeros((0, 3))]
    got = plan_many(REPORT.start, REPORT.goal, problems, max_iters=3000, stuck_window=150, backend="python")
    for obstacles, result in zip(problems, got, strict=True):
        expected, status = reference_path(REPORT.start, REPORT.goal, obstacles, max_iters=3000, stuck_window=150)
        np.testing.assert_array_equal(result.path, expected)
        assert result.status == {"stuck": "local_minimum"}.get(status, status)


@pytest.mark.skipif(not _fast.available(), reason="no numba")
def test_a_batch_larger_than_a_group_keeps_every_problem_in_its_place():
    from scara_course.planning import _engine as batch

    rng = np.random.default_rng(11)
    starts = REPORT.start + np.column_stack([rng.uniform(-0.3, 0.3, (batch.GROUP + 9, 2)), np.zeros(batch.GROUP + 9)])
    results = plan_many(starts, REPORT.goal, None, max_iters=300)
    assert len(results) == batch.GROUP + 9
    for i in (0, batch.GROUP - 1, batch.GROUP, batch.GROUP + 8):
        _same(results[i], plan(starts[i], REPORT.goal, (), max_iters=300))


def test_starts_goals_and_rho0_per_problem():
    starts = [REPORT.start, REPORT.start + np.array([0.1, 0.0, 0.0])]
    goals = [REPORT.goal, REPORT.goal - np.array([0.0, 0.1, 0.0])]
    sets = [REPORT.obstacles, REPORT.obstacles[:1]]
    radii = [(0.2, 0.15, 0.18), 0.1]
    results = plan_many(starts, goals, sets, rho0=radii, max_iters=500, backend="python")
    for i in range(2):
        _same(results[i], plan(starts[i], goals[i], sets[i], rho0=radii[i], max_iters=500, backend="python"))
        np.testing.assert_array_equal(results[i].field.rho0, np.broadcast_to(radii[i], (len(sets[i]),)))


def test_an_empty_batch_is_an_empty_list():
    assert plan_many(np.zeros((0, 3)), REPORT.goal, []) == []


def test_progress_reports_every_problem():
    seen = []
    plan_many(REPORT.start, REPORT.goal, [REPORT.obstacles] * 3, max_iters=50, progress=seen.append, backend="python")
    assert sum(seen) == 3


def test_the_goal_influence_warning_names_the_problems_once():
    sets = [REPORT.obstacles, _with_b2(B2_IN_GOAL), _with_b2(B2_IN_GOAL)]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        results = plan_many(REPORT.start, REPORT.goal, sets, max_iters=10)
    influence = [w for w in caught if issubclass(w.category, GoalInfluenceWarning)]
    assert len(influence) == 1
    assert "problems 1, 2" in str(influence[0].message)
    assert [bool(r.goal_in_influence) for r in results] == [False, True, True]


def test_mismatched_batch_sizes_are_refused():
    with pytest.raises(InputValueError, match="different numbers of problems"):
        plan_many(np.tile(REPORT.start, (3, 1)), REPORT.goal, [REPORT.obstacles] * 2)
    with pytest.raises(InputValueError, match="rho0"):
        plan_many(REPORT.start, REPORT.goal, [REPORT.obstacles] * 2, rho0=[0.2, 0.2, 0.2])


def test_bad_entries_are_named():
    with pytest.raises(InputValueError, match=r"obstacle_sets\[1\]"):
        plan_many(REPORT.start, REPORT.goal, [REPORT.obstacles, [[0.0, 1.0]]])
    with pytest.raises(InputTypeError, match="obstacle_sets"):
        plan_many(REPORT.start, REPORT.goal, 3)
    with pytest.raises(InputValueError, match="starts"):
        plan_many([[0.0, 0.1]], REPORT.goal, None)
    with pytest.raises(CollisionError, match=r"starts\[1\]"):
        start_on_b1 = REPORT.arm.ik(REPORT.obstacles[1])
        plan_many([REPORT.start, start_on_b1], REPORT.goal, [REPORT.obstacles] * 2)
    with pytest.raises(JointLimitError, match=r"goals\[0\]"):
        plan_many(REPORT.start, [[0.0, 0.0, 0.5]], None)
    with pytest.raises(InputValueError, match="alpha"):
        plan_many(REPORT.start, REPORT.goal, None, alpha=-1.0)
