"""The planner: the report's numbers, the descent rule, stuck detection, escape, statuses.

Argument validation, collisions at the start or goal and joint-limit errors are the rows of
issue 8's table and live in ``test_bad_input.py``.
"""

from __future__ import annotations

import math
import re
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from scara_course import CollisionError, GoalInfluenceWarning, Scara, plan, seed_free, seed_obstacles
from scara_course.arm.geometry import body_distances
from scara_course.arm.kinematics import joint_difference
from scara_course.planning import fields
from scara_course.planning.planner import DESCENT_STATUSES
from scara_course.planning.scenarios import REPORT_GOAL, REPORT_OBSTACLES, REPORT_START

# A symmetric trap: the arm stretched along x (theta1 = theta2 = 0) raises its quill from the floor;
# the obstacle sits beside that straight vertical path, in the arm's plane of symmetry y = 0.
# Every force then lies in that plane, where J^T maps it onto d3 alone (the stretched arm is
# singular), so the descent stays on the line and stalls below the obstacle.
TRAP = dict(start=[0.0, 0.0, 0.3], goal=[0.0, 0.0, 0.0], obstacles=[[1.03, 0.0, 0.15]], rho0=0.1)


def trap_plan(**kwargs):
    args = dict(TRAP)
    return plan(args.pop("start"), args.pop("goal"), args.pop("obstacles"), **args, **kwargs)


def point_segment_distance(p, a, b):
    """Distance from points p (M, 3) to the segments ab, a and b (K, 3): result (K, M)."""
    d = b - a
    length2 = np.sum(d * d, axis=1)[:, None]
    t = np.einsum("kmi,ki->km", p[None, :, :] - a[:, None, :], d)
    t = np.clip(np.where(length2 > 0, t / np.where(length2 > 0, length2, 1), 0.0), 0, 1)
    nearest = a[:, None, :] + t[..., None] * d[:, None, :]
    return np.linalg.norm(nearest - p[None], axis=-1)


def brute_force_clearance(result):
    """Minimum distances along the whole path, recomputed from the origins and the four segments."""
    arm, obstacles, path = result.arm, result.obstacles, result.path
    o = arm.origins(path)
    o2, o3 = o[:, 2], o[:, 3]
    base = np.zeros_like(o2)
    column_top = base + np.array([0.0, 0.0, arm.d1])
    quill_top = np.column_stack([o3[:, 0], o3[:, 1], np.full(len(o3), arm.d1)])
    segments = [(base, column_top), (column_top, o2), (o2, quill_top), (quill_top, o3)]
    body = np.min([point_segment_distance(obstacles, a, b).min(axis=0) for a, b in segments], axis=0)
    return {
        "O2": np.linalg.norm(o2[:, None] - obstacles, axis=-1).min(axis=0),
        "O3": np.linalg.norm(o3[:, None] - obstacles, axis=-1).min(axis=0),
        "body": body,
    }


# --- the report's numbers ------------------------------------------------------------------------
def test_report_without_obstacles_converges_in_31111_steps(free_plan):
    assert free_plan.status == "converged"
    assert free_plan.converged
    assert free_plan.iterations == 31_111


def test_report_with_obstacles_converges_in_34793_steps_clear_of_o2_and_o3(obstacle_plan):
    assert obstacle_plan.status == "converged"
    assert obstacle_plan.iterations == 34_793
    assert np.all(obstacle_plan.clearance["O2"] > 0.19)
    assert np.all(obstacle_plan.clearance["O3"] > 0.19)


def test_origins_only_lets_the_quill_pass_4_mm_from_b2(obstacle_plan):
    """Only the origins are kept out of the influence, not the body (notebooks/report_and_errata.md)."""
    body = obstacle_plan.clearance["body"]
    assert body[1] < 0.006
    assert body[0] < 0.02  # and 15 mm from b1
    nearest = obstacle_plan.distances()
    row = int(np.argmin(nearest["body"][:, 1]))
    assert nearest["segment"][row, 1] == 3  # it is the quill


def test_links_mode_keeps_the_body_clear(links_plan):
    assert links_plan.status == "converged"
    assert np.all(links_plan.clearance["body"] >= 0.15)
    assert links_plan.min_body_clearance >= 0.15


@pytest.mark.parametrize("which", ["free_plan", "obstacle_plan", "links_plan"])
def test_clearance_equals_a_brute_force_recomputation(which, request):
    result = request.getfixturevalue(which)
    expected = brute_force_clearance(result) if len(result.obstacles) else dict.fromkeys(("O2", "O3", "body"), ())
    assert set(result.clearance) == {"O2", "O3", "body"}
    for key, value in expected.items():
        assert result.clearance[key].shape == (len(result.obstacles),)
        np.testing.assert_allclose(result.clearance[key], value, rtol=0, atol=1e-12)


def test_body_distances_equal_dense_sampling_of_the_segments():
    """geometry.body_distances, which the clearances use, against brute force on sampled segments."""
    rng = np.random.default_rng(5)
    arm = Scara(a1=0.6, a2=0.4)
    qs = np.column_stack([rng.uniform(-3, 3, 6), rng.uniform(-3, 3, 6), rng.uniform(0, 0.3, 6)])
    qs[0, 2] = 0.0  # the quill fully retracted: a segment of length zero
    obstacles = rng.uniform(-1, 1, size=(9, 3)) * [1, 1, 0.3]
    body = arm.body_points(qs)
    fractions = np.linspace(0, 1, 20001)[:, None]
    computed = body_distances(body, obstacles)
    assert computed.shape == (6, 4, 9)
    for n in range(len(qs)):
        for j in range(4):
            samples = body[n, j] + fractions * (body[n, j + 1] - body[n, j])  # spacing <= 1e-4 * 0.6
            sampled = np.linalg.norm(samples[:, None] - obstacles, axis=-1).min(axis=0)
            assert np.all(computed[n, j] <= sampled + 1e-15)
            assert np.all(sampled - computed[n, j] <= 5e-5)
    np.testing.assert_array_equal(body_distances(body[0], obstacles), computed[0])
    assert body_distances(body, np.zeros((0, 3))).shape == (6, 4, 0)


# --- the algorithm --------------------------------------------------------------------------------
def test_plan_fields(obstacle_plan):
    result = obstacle_plan
    assert result.path.shape == (result.iterations + 1, 3)
    np.testing.assert_array_equal(result.path[0], REPORT_START)
    assert result.status in DESCENT_STATUSES
    assert result.converged is True
    assert result.escapes == 0
    np.testing.assert_array_equal(result.goal, REPORT_GOAL)
    np.testing.assert_array_equal(result.obstacles, REPORT_OBSTACLES)
    assert result.settings["alpha"] == 1e-4
    assert result.summary().startswith("converged: 34,793 steps")
    summary = result.to_dict()
    assert summary["iterations"] == 34_793 and summary["status"] == "converged"
    assert set(summary["clearance"]) == {"O2", "O3", "body"}


@pytest.mark.parametrize("which", ["free_plan", "obstacle_plan", "links_plan"])
def test_stops_at_the_first_configuration_within_eps(which, request):
    result = request.getfixturevalue(which)
    eps = result.settings["eps"]
    assert eps == 2 * result.settings["alpha"]
    gap = np.linalg.norm(joint_difference(result.path, result.goal), axis=1)
    assert gap[-1] < eps
    assert np.all(gap[:-1] >= eps)


@pytest.mark.parametrize("which", ["free_plan", "obstacle_plan", "links_plan"])
def test_every_step_is_alpha_along_the_normalised_torque(which, request):
    """q_{k+1} = q_k + alpha tau / |tau|, checked against fields.torque at sampled rows."""
    result = request.getfixturevalue(which)
    path, alpha = result.path, result.settings["alpha"]
    steps = np.diff(path, axis=0)
    clipped = np.any(
        np.isclose(path[1:], result.arm.limits[:, 0]) | np.isclose(path[1:], result.arm.limits[:, 1]), axis=1
    )
    np.testing.assert_allclose(np.linalg.norm(steps[~clipped], axis=1), alpha, rtol=1e-9)
    rows = np.random.default_rng(0).choice(np.flatnonzero(~clipped), 40, replace=False)
    field = result.field
    tau = fields.torque(
        path[rows],
        field.goal,
        field.obstacles,
        arm=field.arm,
        zeta=field.zeta,
        eta=field.eta,
        rho0=field.rho0,
        control_points=field.control_points,
        eta_body=field.eta_body,
    )
    expected = alpha * tau / np.linalg.norm(tau, axis=1, keepdims=True)
    np.testing.assert_allclose(steps[rows], expected, rtol=0, atol=1e-12)


def test_eps_defaults_to_twice_alpha():
    for alpha in (1e-3, 0.02):
        result = seed_free().plan(alpha=alpha)
        assert result.settings["eps"] == 2 * alpha
        assert result.converged
    assert seed_free().plan(alpha=1e-3, eps=1e-3).settings["eps"] == 1e-3


def test_larger_steps_take_fewer_iterations(free_plan):
    coarse = seed_free().plan(alpha=1e-3)
    assert coarse.converged
    assert coarse.iterations == pytest.approx(free_plan.iterations / 10, rel=0.02)


def test_start_equal_to_goal_is_a_one_point_path():
    for obstacles in ((), REPORT_OBSTACLES):
        result = plan(REPORT_GOAL, REPORT_GOAL, obstacles)
        assert result.status == "converged"
        assert result.iterations == 0
        assert result.path.shape == (1, 3)
        np.testing.assert_array_equal(result.path[0], REPORT_GOAL)
    # revolute joints are compared modulo 2 pi
    assert plan(np.add(REPORT_GOAL, [-2 * math.pi, -2 * math.pi, 0.0]), REPORT_GOAL).iterations == 0


def test_max_iterations_status():
    result = seed_obstacles().plan(max_iters=100)
    assert result.status == "max_iterations"
    assert not result.converged
    assert result.iterations == 100


# --- joint limits ------------------------------------------------------------------------------------
@pytest.mark.parametrize("which", ["free_plan", "obstacle_plan", "links_plan"])
def test_report_paths_respect_the_joint_limits(which, request):
    result = request.getfixturevalue(which)
    assert np.all(result.arm.within_limits(result.path))


def test_limits_are_enforced_by_projection(free_plan):
    """The free path overshoots theta1 = pi/2 on its way; a limit at 1.65 projects it back."""
    assert free_plan.path[:, 0].max() > 1.7
    arm = Scara(theta1_limits=(-0.1, 1.65))
    result = seed_free().plan(arm=arm)
    assert result.converged
    assert np.all(arm.within_limits(result.path))
    assert np.sum(result.path[:, 0] == 1.65) > 100  # the path slides along the limit


def test_an_arm_pressed_against_a_limit_slides_instead_of_creeping():
    """The part of tau pushing into a limit is dropped before normalising: full-length steps.

    Here the quill is driven to the floor on the way; with plain clipping of a normalised
    step the arm crept along the floor and the stuck test reported a false local minimum.
    """
    result = plan([-0.8, 0.9, 0.2], [0.8, 0.9, 0.2], [[0.811, 0.392, 0.13]], eta=(1.0, 1.0), rho0=0.25)
    assert result.converged, result.status
    on_floor = result.path[:, 2] == result.arm.d3_limits[1]
    assert on_floor.sum() > 100  # it did travel along the limit
    steps = np.linalg.norm(np.diff(result.path, axis=0), axis=1)
    assert np.all(steps[on_floor[1:] & on_floor[:-1]] > 0.99 * result.settings["alpha"])


# --- local minima and escape ---------------------------------------------------------------------------
def test_symmetric_trap_is_a_local_minimum_long_before_max_iters():
    result = trap_plan()
    assert result.status == "local_minimum"
    assert not result.converged
    assert result.iterations <= 2_000 < result.settings["max_iters"] // 50
    np.testing.assert_array_equal(result.path[:, :2], 0.0)  # symmetry holds exactly
    assert result.final[2] > 0.2  # stalled below the obstacle, far from the goal d3 = 0


def test_escape_is_reproducible_for_a_seed_and_differs_between_seeds():
    first = trap_plan(escape=True, seed=0)
    again = trap_plan(escape=True, seed=0)
    other = trap_plan(escape=True, seed=1)
    assert first.escapes >= 1 and other.escapes >= 1
    np.testing.assert_array_equal(first.path, again.path)
    assert first.escape_rows == again.escape_rows
    assert first.path.shape != other.path.shape or not np.array_equal(first.path, other.path)
    assert first.status == "converged"  # the walk breaks the symmetry and descent goes around


def test_escape_walks_stay_within_the_limits_and_out_of_collision():
    arm = Scara(theta1_limits=(-0.04, 0.04), theta2_limits=(-0.04, 0.04))
    contact = 0.025  # the quill starts 0.03 beside the obstacle: walks are easily rejected
    for seed in range(3):
        result = trap_plan(escape=True, seed=seed, arm=arm, walk_size=0.03, contact=contact)
        assert result.escapes >= 1
        assert np.all(arm.within_limits(result.path))
        distances = result.distances()["body"]
        assert distances.min() > contact
        for row in result.escape_rows:
            walk = result.path[row : row + result.settings["walk_steps"] + 1]
            assert np.abs(np.diff(walk, axis=0)).max() <= 0.03  # a walk, not descent steps


def test_the_number_of_escapes_is_bounded():
    result = trap_plan(escape=True, max_escapes=0)
    assert result.escapes == 0
    assert result.status == "local_minimum"
    np.testing.assert_array_equal(result.path, trap_plan().path)


def test_goal_inside_an_obstacles_influence_is_reported():
    scenario = seed_obstacles()
    goal_o3 = Scara().origins(REPORT_GOAL)[3]
    obstacles = scenario.obstacles.copy()
    obstacles[2] = goal_o3 + 0.85 * (obstacles[2] - goal_o3)  # nudge b3 towards O3 at the goal
    assert np.linalg.norm(obstacles[2] - goal_o3) < 0.2
    with pytest.warns(GoalInfluenceWarning, match="b3") as record:
        result = scenario.replace(obstacles=obstacles).plan()
    assert issubclass(record[0].category, UserWarning)
    assert "O3" in str(record[0].message)
    assert result.status == "goal_in_influence"
    assert result.iterations < result.settings["max_iters"] // 4
    assert any(re.search(r"O3 is 0\.\d{3} m from b3 \(rho0 = 0\.2 m\)", text) for text in result.goal_in_influence)


# --- random obstacle sets ------------------------------------------------------------------------------
configuration = st.tuples(st.floats(-math.pi, math.pi), st.floats(-math.pi, math.pi), st.floats(0.0, 0.3))
obstacle = st.tuples(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0), st.floats(-0.05, 0.35))


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(
    start=configuration,
    goal=configuration,
    obstacles=st.lists(obstacle, max_size=12),
    control_points=st.sampled_from(["origins", "links"]),
    escape=st.booleans(),
    rho0=st.floats(0.05, 0.4),
)
def test_random_obstacles_never_give_nan_and_always_end_with_a_status(
    start, goal, obstacles, control_points, escape, rho0
):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GoalInfluenceWarning)
        warnings.simplefilter("error", RuntimeWarning)
        try:
            result = plan(
                start,
                goal,
                obstacles,
                rho0=rho0,
                alpha=0.01,
                max_iters=400,
                control_points=control_points,
                escape=escape,
                walk_steps=20,
                stuck_window=50,
            )
        except CollisionError:
            assume(False)
    assert np.all(np.isfinite(result.path))
    assert result.status in DESCENT_STATUSES
    assert result.iterations <= 400
    assert (result.status == "max_iterations") == (result.iterations == 400 and not result.converged)
    assert np.all(result.arm.within_limits(result.path))
    for value in result.clearance.values():
        assert value.shape == (len(obstacles),) and np.all(np.isfinite(value))


def test_nearest_rows_equal_a_measure_of_every_row(obstacle_plan, links_plan):
    from scara_course.planning import plans

    escaped = seed_obstacles().replace(obstacles=[[0.898, 0.397, 0.248], [0.553, 0.226, 0.2], [-0.58, 0.4, 0.0]])
    for result in (obstacle_plan, links_plan, escaped.plan(escape=True, max_escapes=2, max_iters=40_000)):
        full = plans._path_distances(result.arm, result.path, result.obstacles)  # every row
        for key, (rows, distances) in result.nearest_rows().items():
            np.testing.assert_array_equal(rows, full[key].argmin(axis=0))
            np.testing.assert_array_equal(distances, full[key].min(axis=0))
