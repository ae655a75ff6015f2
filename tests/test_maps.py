"""The numbers behind the pictures: potential grids, grid minima, frames, closest approaches."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import scara_course as sc
from scara_course.errors import InputTypeError, InputValueError
from scara_course.planning import fields
from scara_course.views import maps


def test_field_of_accepts_plan_scenario_and_field(obstacle_plan):
    scenario = sc.seed_obstacles()
    q = np.array([[0.3, 0.4, 0.1], [1.0, -2.0, 0.25]])
    expected = fields.potential(q, scenario.goal, scenario.obstacles)
    for source in (scenario, obstacle_plan, obstacle_plan.field):
        np.testing.assert_allclose(maps.field_of(source).potential(q), expected)
    with pytest.raises(InputTypeError, match="source"):
        maps.field_of("seed-obstacles")


def _report_potential(scenario, q):
    """U(q) of the report's field written out from its formulas (section 4): parabolic wells on O2 and O3,
    0.5 eta (1/rho - 1/rho0)^2 inside each obstacle's influence; the origins from the arm's kinematics."""
    o = scenario.arm.origins(q)[2:]
    o_goal = scenario.arm.origins(scenario.goal)[2:]
    u = sum(0.5 * z * np.sum((o[i] - o_goal[i]) ** 2) for i, z in enumerate(scenario.zeta))
    for b in scenario.obstacles:
        for i, e in enumerate(scenario.eta):
            rho = np.linalg.norm(o[i] - b)
            if rho <= scenario.rho0:
                u += 0.5 * e * (1.0 / rho - 1.0 / scenario.rho0) ** 2
    return u


def test_cspace_grid_is_the_report_potential_at_its_nodes():
    scenario = sc.seed_obstacles()
    grid = maps.cspace_grid(scenario, n=24)
    assert grid.potential.shape == (24, 24)
    assert grid.d3 == scenario.goal[2]  # default: the goal's stroke
    assert grid.periodic == (True, True)
    rng = np.random.default_rng(0)
    for i, j in rng.integers(0, 24, size=(10, 2)):
        q = np.array([grid.theta1[j], grid.theta2[i], grid.d3])
        assert grid.potential[i, j] == pytest.approx(_report_potential(scenario, q), rel=1e-12)


def test_cspace_grid_at_another_stroke_and_range():
    grid = maps.cspace_grid(sc.seed_free(), d3=0.1, n=11, theta1=(0.0, 1.0), theta2=(-1.0, 1.0))
    assert grid.d3 == 0.1
    assert grid.periodic == (False, False)
    np.testing.assert_allclose(grid.theta1[[0, -1]], [0.0, 1.0])  # a non-periodic axis keeps its end point


@pytest.mark.parametrize(
    "kwargs, word",
    [({"n": 2}, "n"), ({"theta1": (1.0, 0.0)}, "theta1"), ({"theta2": 3.0}, "theta2"), ({"d3": float("nan")}, "d3")],
)
def test_cspace_grid_rejects_bad_arguments(kwargs, word):
    with pytest.raises(InputValueError, match=word):
        maps.cspace_grid(sc.seed_free(), **kwargs)


def test_the_only_minimum_without_obstacles_is_the_goal():
    scenario = sc.seed_free()
    minima = maps.cspace_grid(scenario, n=120).minima()
    assert minima.shape == (1, 3)
    np.testing.assert_allclose(minima[0], scenario.goal, atol=1e-3)


def test_confirmation_removes_valley_artefacts_and_keeps_the_goal():
    # with floating control points the rim of b1's influence makes a narrow valley that the
    # coarse grid reports as a chain of minima
    grid = maps.cspace_grid(sc.seed_obstacles().replace(control_points="links"), n=200)
    raw = grid.minima(confirm=False)
    kept = grid.minima()
    assert len(raw) > len(kept) >= 1
    goal = sc.seed_obstacles().goal
    assert np.min(np.linalg.norm(kept - goal, axis=1)) < 1e-3
    # a confirmed minimum is where the torque (minus the gradient) vanishes in the slice
    torque = grid.field.torque(kept)[:, :2]
    assert np.all(np.linalg.norm(torque, axis=1) < 1e-2)


def _minima_by_loops(u, periodic):
    rows, cols = u.shape
    found = []
    for i in range(rows):
        for j in range(cols):
            ok = True
            for di in (-1, 0, 1):
                for dj in (-1, 0, 1):
                    if not (di or dj):
                        continue
                    a, b = i + di, j + dj
                    if periodic[0]:
                        a %= rows
                    if periodic[1]:
                        b %= cols
                    if 0 <= a < rows and 0 <= b < cols and not u[i, j] < u[a, b]:
                        ok = False
            if ok:
                found.append((i, j))
    return np.array(found, dtype=int).reshape(-1, 2)


@settings(max_examples=40, deadline=None)
@given(
    seed=st.integers(0, 10_000),
    rows=st.integers(3, 9),
    cols=st.integers(3, 9),
    periodic=st.tuples(st.booleans(), st.booleans()),
)
def test_grid_minima_matches_a_loop(seed, rows, cols, periodic):
    u = np.random.default_rng(seed).integers(0, 6, size=(rows, cols)).astype(float)  # ties included
    np.testing.assert_array_equal(maps.grid_minima(u, periodic=periodic), _minima_by_loops(u, periodic))


def test_grid_minima_wraps_periodic_edges():
    u = np.ones((5, 5))
    u[2, 0] = 0.5
    u[2, 4] = 0.2  # the true minimum, a neighbour of column 0 across the seam
    assert maps.grid_minima(u, periodic=(False, False)).tolist() == [[2, 0], [2, 4]]
    assert maps.grid_minima(u, periodic=(False, True)).tolist() == [[2, 4]]
    with pytest.raises(InputValueError, match="values"):
        maps.grid_minima(np.ones((2, 5)))


def test_split_wrapped_breaks_the_line_at_the_seam():
    angles = np.column_stack([np.linspace(2.5, 4.0, 50), np.linspace(0.0, 0.5, 50)])
    line = maps.split_wrapped(angles)
    gaps = np.flatnonzero(np.isnan(line[:, 0]))
    assert len(gaps) == 1
    finite = line[~np.isnan(line[:, 0])]
    assert np.all((finite >= -math.pi) & (finite < math.pi))
    np.testing.assert_allclose(np.unwrap(finite[:, 0]), angles[:, 0])  # nothing lost but the wrap


def test_workspace_grid_is_the_repulsive_potential_on_a_plane():
    scenario = sc.seed_obstacles()
    grid = maps.workspace_grid(scenario, n=41)
    assert grid.z == pytest.approx(np.mean(scenario.obstacles[:, 2]))  # default height
    assert grid.potential.shape == (41, 41)
    i, j = 30, 12
    point = np.array([grid.x[j], grid.y[i], grid.z])
    assert grid.potential[i, j] == pytest.approx(
        fields.repulsive_potential(point, scenario.obstacles, scenario.eta[1], scenario.rho0)
    )
    # zero wherever the plane point is farther than rho0 from every obstacle
    X, Y = np.meshgrid(grid.x, grid.y)
    pts = np.stack([X, Y, np.full_like(X, grid.z)], axis=-1)
    far = np.linalg.norm(pts[..., None, :] - scenario.obstacles, axis=-1).min(axis=-1) > scenario.rho0
    assert far.any() and np.all(grid.potential[far] == 0.0)
    assert np.all(grid.potential[~far] >= 0.0) and grid.potential.max() > 0


def test_workspace_grid_without_obstacles_is_zero():
    grid = maps.workspace_grid(sc.seed_free(), n=5)
    assert grid.z == pytest.approx(0.5 * sc.Scara().d1)
    assert np.all(grid.potential == 0.0)


def test_frame_transforms_agree_with_the_generated_kinematics():
    arm = sc.Scara()
    rng = np.random.default_rng(1)
    for q in rng.uniform([-3, -3, 0], [3, 3, 0.3], size=(5, 3)):
        frames = maps.frame_transforms(arm, q)
        assert frames.shape == (4, 4, 4)
        np.testing.assert_allclose(frames[:, :3, 3], arm.origins(q), atol=1e-12)
        for T in frames:
            R = T[:3, :3]
            np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
            assert np.linalg.det(R) == pytest.approx(1.0)
        np.testing.assert_allclose(frames[3, :3, 2], [0, 0, -1], atol=1e-12)  # alpha_2 = pi: z3 points down
    with pytest.raises(InputTypeError, match="arm"):
        maps.frame_transforms("arm", [0, 0, 0])


def test_closest_approach_is_the_body_clearance(obstacle_plan):
    approaches = maps.closest_approach(obstacle_plan)
    assert [a.obstacle for a in approaches] == [0, 1, 2]
    np.testing.assert_allclose([a.distance for a in approaches], obstacle_plan.clearance["body"])
    for a in approaches:
        body = obstacle_plan.arm.body_points(obstacle_plan.path[a.row])
        start, end = body[a.segment], body[a.segment + 1]
        # the point lies on that segment, at the stated distance from the obstacle
        cross = np.linalg.norm(np.cross(a.point - start, end - start))
        assert cross == pytest.approx(0.0, abs=1e-12)
        assert np.linalg.norm(a.point - obstacle_plan.obstacles[a.obstacle]) == pytest.approx(a.distance)
    assert approaches[1].segment == 3  # the report's plan: the quill grazes b2
    assert maps.closest_approach(sc.seed_free().plan(alpha=1e-3)) == []
