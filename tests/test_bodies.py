"""Bodies with size (issue 27): spheres for obstacles, capsules for the links, joint limits on the angles.

The clearances are checked by an independent distance test: the body's segments written here from
the DH table by hand and sampled densely, against the spheres' centres, with numpy; not the
package's distance functions.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

import scara_course as sc
from scara_course.arm.geometry import body_distances, closest_on_segment, closest_on_segment_scalar
from scara_course.errors import CollisionError, InputValueError, JointLimitError, ScenarioError
from scara_course.planning import _fast
from scara_course.planning.fields import make_field, potential, torque
from scara_course.planning.navigation import wavefront
from scara_course.planning.sampling import available as ompl_available
from scara_course.planning.sampling import plan_sampling

REPORT = sc.seed_obstacles()
# the report's scene with sizes: three spheres and a body 2 cm thick; rho0 0.12 keeps the goal out of
# every influence (with rho0 0.2 the spheres put the goal inside b3's)
SPHERES = np.column_stack([REPORT.obstacles, [0.03, 0.05, 0.04]])
THICK = sc.Scara(link_radius=0.02)
RHO0 = 0.12
# samples per segment: the sampled distance is within half a sample spacing of the true one (a descent's
# long paths get fewer: their clearances are centimetres, not the millimetres the grid planners keep)
SAMPLES, LONG_PATH_SAMPLES = 400, 20


def _body_by_hand(arm: sc.Scara, path: np.ndarray) -> np.ndarray:
    """The body polyline (base, column top, elbow, wrist, tool) from the DH table, shape (n, 5, 3)."""
    t1, t2, d3 = path.T
    c1, s1, c12, s12 = np.cos(t1), np.sin(t1), np.cos(t1 + t2), np.sin(t1 + t2)
    zero, top = np.zeros_like(t1), np.full_like(t1, arm.d1)
    elbow = np.stack([arm.a1 * c1, arm.a1 * s1, top], axis=-1)
    wrist = np.stack([arm.a1 * c1 + arm.a2 * c12, arm.a1 * s1 + arm.a2 * s12, top], axis=-1)
    tool = wrist - np.stack([zero, zero, d3], axis=-1)
    return np.stack(
        [np.stack([zero, zero, zero], axis=-1), np.stack([zero, zero, top], axis=-1), elbow, wrist, tool], 1
    )


def sampled_gap(arm: sc.Scara, path, spheres) -> tuple[np.ndarray, float]:
    """Per obstacle, the least surface distance from the sampled capsule axes to the spheres along the
    path, and the sampling's worst error (half the longest sample spacing)."""
    path = np.atleast_2d(np.asarray(path, dtype=float))
    spheres = np.asarray(spheres, dtype=float)
    centres, radii = spheres[:, :3], spheres[:, 3] + arm.link_radius
    samples = SAMPLES if len(path) <= 2_000 else LONG_PATH_SAMPLES
    u = np.linspace(0.0, 1.0, samples)[:, None]
    least = np.full(len(centres), np.inf)
    for lo in range(0, len(path), 500):
        body = _body_by_hand(arm, path[lo : lo + 500])
        ends = body[:, :-1], body[:, 1:]  # (n, 4, 3)
        points = ends[0][:, :, None] + u * (ends[1] - ends[0])[:, :, None]  # (n, 4, S, 3)
        for m, centre in enumerate(centres):
            least[m] = min(least[m], np.sqrt(((points - centre) ** 2).sum(-1)).min())
    spacing = max(arm.a1, arm.a2, arm.d1) / (samples - 1)
    return least - radii, spacing / 2


def assert_keeps(plan, clearance: float) -> None:
    """The plan's path keeps ``clearance`` from every sphere's surface to the capsules' (independently
    measured), and the plan's own clearance says the same within the sampling's error."""
    gap, error = sampled_gap(plan.arm, plan.path, plan.field.spheres)
    assert np.all(gap - error >= clearance), (gap, clearance)
    np.testing.assert_allclose(plan.clearance["body"], gap, atol=error)


# -- every planner keeps clearance + radii ------------------------------------------------------
@pytest.fixture(scope="module")
def thick_links_plan():
    return sc.plan(REPORT.start, REPORT.goal, SPHERES, arm=THICK, rho0=RHO0, control_points="links")


def test_the_descent_keeps_the_spheres_off_the_capsules(thick_links_plan):
    assert thick_links_plan.converged
    assert_keeps(thick_links_plan, 0.0)
    # the radii make a difference: the same scene of points and lines is another path
    points = sc.plan(REPORT.start, REPORT.goal, REPORT.obstacles, rho0=RHO0, control_points="links")
    assert points.iterations != thick_links_plan.iterations
    # the origins alone do not protect the capsules (the course's lesson, with sizes): the quill goes into b2
    origins = sc.plan(REPORT.start, REPORT.goal, SPHERES, arm=THICK, rho0=RHO0, max_iters=60_000)
    gap, error = sampled_gap(THICK, origins.path, SPHERES)
    assert gap[1] + error < 0 and origins.clearance["body"][1] < 0


def test_the_timed_motion_keeps_the_surfaces_apart(thick_links_plan):
    # shortcut, smoothing and timing (motion.timing) measure between surfaces too: the timed motion,
    # sampled every millisecond, keeps the clearance it was built for, by the independent sampled distance
    trajectory = sc.timed_plan(thick_links_plan, v_max=[3.0, 3.0, 0.5], a_max=[15.0, 15.0, 2.0])
    q, _, _ = trajectory.sample(np.arange(0.0, trajectory.duration, 1e-3))
    gap, error = sampled_gap(THICK, q, SPHERES)
    assert trajectory.clearance > 0 and np.all(gap + error >= trajectory.clearance), (gap, trajectory.clearance)
    # measured between centres the same motion would be allowed to come far closer: the radii count
    assert trajectory.clearance < thick_links_plan.clearance["body"].min() + 1e-12


def test_python_and_numba_agree_bit_for_bit_with_radii(thick_links_plan):
    if not _fast.available():
        pytest.skip(f"numba is not available: {_fast.unavailable_reason()}")
    for control_points in ("origins", "links"):
        kwargs = dict(arm=THICK, rho0=RHO0, control_points=control_points, max_iters=3_000)
        python = sc.plan(REPORT.start, REPORT.goal, SPHERES, backend="python", **kwargs)
        numba = sc.plan(REPORT.start, REPORT.goal, SPHERES, backend="numba", **kwargs)
        np.testing.assert_array_equal(python.path, numba.path)


@pytest.mark.filterwarnings("ignore::scara_course.errors.GoalInfluenceWarning")
def test_the_loop_steps_along_the_numpy_torque_with_radii():
    # the descent loop's first steps against Field.torque (the numpy code): each step is alpha tau / |tau|
    start = np.array([0.6, 0.9, 0.15])  # inside the influence of b1 and b2 with these sizes
    for control_points in ("origins", "links"):
        field_ = make_field(REPORT.goal, SPHERES, arm=THICK, rho0=0.3, control_points=control_points)
        plan = sc.plan(start, REPORT.goal, SPHERES, arm=THICK, rho0=0.3, control_points=control_points, max_iters=3)
        for k in range(3):
            tau = field_.torque(plan.path[k])
            assert np.linalg.norm(tau) > 0
            np.testing.assert_allclose(plan.path[k + 1] - plan.path[k], 1e-4 * tau / np.linalg.norm(tau), atol=1e-15)


def test_plan_many_equals_plan_with_radii(thick_links_plan):
    sets = [SPHERES, SPHERES[:2], REPORT.obstacles]
    kwargs = dict(arm=THICK, rho0=RHO0, control_points="links")
    many = sc.plan_many(REPORT.start, REPORT.goal, sets, **kwargs)
    np.testing.assert_array_equal(many[0].path, thick_links_plan.path)
    for result, obstacles in zip(many[1:], sets[1:], strict=True):
        np.testing.assert_array_equal(result.path, sc.plan(REPORT.start, REPORT.goal, obstacles, **kwargs).path)
        assert result.clearance["body"].min() > 0.1


def test_the_wavefront_keeps_clearance_plus_radii():
    plan = wavefront(REPORT.start, REPORT.goal, SPHERES, arm=THICK, clearance=0.05, cells=(48, 48, 6))
    assert plan.converged
    assert_keeps(plan, 0.05)
    # the same grid with points and lines passes nearer than the sizes allow: the radii are used
    points = wavefront(REPORT.start, REPORT.goal, REPORT.obstacles, clearance=0.05, cells=(48, 48, 6))
    gap, error = sampled_gap(THICK, points.path, SPHERES)
    assert gap.min() + error < 0.05


@pytest.mark.skipif(not ompl_available(), reason="OMPL is not installed (the plan extra)")
def test_ompl_keeps_clearance_plus_radii():
    plan = plan_sampling(REPORT.start, REPORT.goal, SPHERES, arm=THICK, clearance=0.05, seed=0, time_limit=5.0)
    assert plan.converged
    assert_keeps(plan, 0.05)


def test_a_sphere_is_a_point_with_its_radius_taken_off_the_distance():
    # the field of a sphere of radius r (and links of radius l) at distance d is a point's at d - r - l:
    # the repulsive potential by the formula, at O3 alone (goal = q: no attraction; O2's eta is 0)
    q = np.array([0.2, 0.4, 0.1])
    o3 = THICK.end_effector(q)
    centre = o3 + np.array([0.0, 0.09, 0.0])
    r, eta, rho0 = 0.03, 0.5, 0.2
    expected = 0.5 * eta * (1 / (0.09 - r - THICK.link_radius) - 1 / rho0) ** 2
    total = potential(q, q, [(*centre, r)], arm=THICK, eta=(0.0, eta), rho0=rho0)
    assert total == pytest.approx(expected, rel=1e-12)


def test_torque_is_minus_the_gradient_with_radii():
    rng = np.random.default_rng(0)
    for control_points in ("origins", "links"):
        field_ = make_field(REPORT.goal, SPHERES, arm=THICK, rho0=0.3, control_points=control_points)
        for q in rng.uniform([-0.5, 0.3, 0.0], [1.5, 2.0, 0.3], (5, 3)):
            grad = [(field_.potential(q + h) - field_.potential(q - h)) / 2e-7 for h in np.eye(3) * 1e-7]
            np.testing.assert_allclose(field_.torque(q), -np.array(grad), rtol=1e-5, atol=1e-6)


# -- radii 0 are the point model, bit for bit ----------------------------------------------------
def test_zero_radii_are_the_point_model_bit_for_bit():
    explicit = np.column_stack([REPORT.obstacles, np.zeros(3)])
    for control_points in ("origins", "links"):
        kwargs = dict(control_points=control_points, max_iters=5_000)
        points = sc.plan(REPORT.start, REPORT.goal, REPORT.obstacles, **kwargs)
        spheres = sc.plan(REPORT.start, REPORT.goal, explicit, arm=sc.Scara(link_radius=0.0), **kwargs)
        np.testing.assert_array_equal(points.path, spheres.path)
        np.testing.assert_array_equal(points.clearance["body"], spheres.clearance["body"])
    assert REPORT.to_dict()["obstacles"] == [list(row) for row in REPORT.obstacles.tolist()]
    assert "link_radius" not in REPORT.arm.to_dict()  # the report's files are unchanged


# -- the collision cases and the bad inputs ------------------------------------------------------
def test_a_start_inside_a_sphere_is_a_collision_not_a_nan():
    start = np.array([0.3, 0.5, 0.1])
    elbow = sc.Scara().origins(start)[2]
    inside = [(*elbow, 0.05)]
    for planner in (sc.plan, wavefront):
        with pytest.raises(CollisionError, match=r"start.*b1.*radius 0\.05"):
            planner(start, REPORT.goal, inside)
    # the field there is finite: the floor keeps rho > 0, the force points out
    assert np.isfinite(potential(start, REPORT.goal, inside))
    assert np.all(np.isfinite(torque(start + 0.01, REPORT.goal, inside)))
    # a thick body touches what a thin one clears
    near = [(elbow[0], elbow[1], elbow[2] + 0.03, 0.0)]
    sc.plan(start, REPORT.goal, near, max_iters=1)
    with pytest.raises(CollisionError, match=r"link_radius 0\.04"):
        sc.plan(start, REPORT.goal, near, arm=sc.Scara(link_radius=0.04), max_iters=1)


@pytest.mark.parametrize(
    ("obstacles", "message"),
    [
        ([(0.5, 0.5, 0.1, -0.01)], r"obstacles\[0\] has radius -0.01"),
        ([(0.5, 0.5, 0.1, 0.0, 1.0)], r"obstacles has shape \(1, 5\).*\(M, 4\)"),
        ([(0.5, 0.5, 0.1, math.nan)], r"obstacles\[0\] contains NaN"),
    ],
)
def test_bad_spheres_are_named(obstacles, message):
    with pytest.raises(InputValueError, match=message):
        sc.plan(REPORT.start, REPORT.goal, obstacles)
    with pytest.raises(InputValueError, match=message.replace("obstacles", r"obstacle_sets\[1\]", 1)):
        sc.plan_many(REPORT.start, REPORT.goal, [(), obstacles])


def test_bad_link_radius_and_goal_aware_with_sizes_are_named():
    for bad in (-0.01, math.inf):
        with pytest.raises(InputValueError, match="link_radius"):
            sc.Scara(link_radius=bad)
    with pytest.raises(InputValueError, match=r"goal-aware.*repulsion='classic'"):
        sc.plan(REPORT.start, REPORT.goal, SPHERES, repulsion="goal-aware")


def test_a_scenario_carries_spheres_link_radius_and_joint_limits():
    arm = sc.Scara(link_radius=0.02, theta1_limits=(-0.5, 2.5), theta2_limits=(-2.5, 2.5))
    scenario = sc.Scenario(REPORT.start, REPORT.goal, SPHERES, arm, rho0=RHO0, control_points="links")
    again = sc.Scenario.from_json(scenario.to_json())
    np.testing.assert_array_equal(again.obstacles, SPHERES)
    assert again.arm == arm
    assert np.array_equal(again.plan(max_iters=2_000).path, scenario.plan(max_iters=2_000).path)
    with pytest.raises(ScenarioError, match="link_radius"):
        sc.Scenario.from_dict({**scenario.to_dict(), "arm": {**arm.to_dict(), "link_radius": -1}})


# -- joint limits on theta1 and theta2 ------------------------------------------------------------
LIMITED = sc.Scara(theta1_limits=(-0.2, 1.8), theta2_limits=(-4.5, 2.2))


def test_every_planner_keeps_the_angle_limits():
    plans = [
        sc.plan(REPORT.start, REPORT.goal, REPORT.obstacles, arm=LIMITED, control_points="links"),
        wavefront(REPORT.start, REPORT.goal, REPORT.obstacles, arm=LIMITED, clearance=0.05, cells=(48, 48, 6)),
    ]
    # (OMPL's state space is bounded by the same arm.limits: test_sampling's none-found test shows it, with
    # theta1 held to (-1.5, 1.5) OMPL cannot join the two halves of the free space; 9 s more here would not)
    for plan in plans:
        assert plan.converged, plan.summary()
        low, high = LIMITED.limits.T
        assert np.all(plan.path >= low) and np.all(plan.path <= high)  # the plain numbers, no wrapping
    # the limit binds: without it the descent swings theta1 past 1.8; with it, it slides along it
    free = sc.plan(REPORT.start, REPORT.goal, REPORT.obstacles, control_points="links")
    assert free.path[:, 0].max() > 2.5 and plans[0].path[:, 0].max() == 1.8
    # a limit can make a local minimum: held to theta2 >= 0 the descent stops against it
    held = sc.Scara(theta1_limits=(-0.2, 1.8), theta2_limits=(0.0, 2.2))
    stuck = sc.plan(REPORT.start, REPORT.goal, REPORT.obstacles, arm=held, control_points="links")
    assert stuck.status == "local_minimum" and stuck.path[:, 1].min() == 0.0
    # the wave's grid covers only the box: its first axis runs from -0.2 to 1.8
    assert plans[1].axes[0][0] == -0.2 and plans[1].axes[0][-1] == 1.8


def test_a_start_or_goal_beyond_an_angle_limit_is_a_joint_limit_error():
    outside = np.array([-0.5, 0.5, 0.1])
    for planner in (sc.plan, wavefront, plan_sampling):
        with pytest.raises(JointLimitError, match="start"):
            planner(outside, REPORT.goal, arm=LIMITED)
        with pytest.raises(JointLimitError, match="goal"):
            planner(REPORT.start, outside, arm=LIMITED)
    with pytest.raises(JointLimitError, match="start"):
        sc.Scenario(outside, REPORT.goal, arm=LIMITED)


# -- the closest-point maths has one home ---------------------------------------------------------
coordinate = st.floats(-2.0, 2.0, allow_nan=False)
point = st.tuples(coordinate, coordinate, coordinate)


@settings(max_examples=200, deadline=None)
@given(p=point, a=point, b=point)
# segments so short that d.d is subnormal: its reciprocal overflows (hypothesis found the first in CI)
@example(p=(0.0, 0.0, 0.0), a=(0.0, 0.0, 0.0), b=(0.0, 0.0, 4.594567324678974e-158))
@example(p=(1.0, -0.5, 0.25), a=(0.0, 0.0, 0.0), b=(1e-160, 0.0, 0.0))
def test_the_vectorised_closest_points_equal_the_scalar_kernel(p, a, b):
    s, dist, ox, oy, oz = closest_on_segment_scalar(*a, *b, *p)
    s_vec, nearest = closest_on_segment(p, a, b)
    assert s_vec == pytest.approx(s, abs=1e-12)
    np.testing.assert_allclose(nearest - np.asarray(p), [ox, oy, oz], atol=1e-12)
    assert body_distances([a, b], [p])[0, 0] == pytest.approx(dist, abs=1e-12)
    # and the kernel is the nearest point: no sampled point of the segment is nearer
    samples = np.asarray(a) + np.linspace(0, 1, 101)[:, None] * (np.asarray(b) - np.asarray(a))
    assert dist <= np.linalg.norm(samples - p, axis=1).min() + 1e-12


@settings(max_examples=30, deadline=None)
@given(
    q=st.tuples(st.floats(-math.pi, math.pi), st.floats(-math.pi, math.pi), st.floats(0.0, 0.3)),
    centre=point,
    r=st.floats(0.0, 0.2),
    link=st.floats(0.0, 0.05),
)
def test_plan_clearance_is_the_sampled_surface_distance(q, centre, r, link):
    arm = sc.Scara(link_radius=link)
    path = np.array([q])
    spheres = np.array([(*centre, r)])
    field_ = make_field(q, spheres, arm=arm)
    result = sc.planning.plans.PlanResult(path=path, status="converged", field=field_, settings={}, elapsed=0.0)
    gap, error = sampled_gap(arm, path, spheres)
    assert result.clearance["body"][0] == pytest.approx(gap[0], abs=error)
    assert result.clearance["body"][0] <= gap[0] + 1e-12  # the exact distance is no more than a sampled one


# -- the head-to-head with sizes ------------------------------------------------------------------
@pytest.mark.filterwarnings("ignore::scara_course.errors.GoalInfluenceWarning")
def test_the_comparison_plans_spheres_and_capsules(monkeypatch):
    from scara_course.planning import compare as comparison

    sized = comparison.scenarios(4, seed=0, link_radius=0.02, obstacle_radius=0.03)
    for scenario in sized:
        assert scenario.arm.link_radius == 0.02 and np.all(scenario.field.obstacle_radii == 0.03)
        # the placements keep the comparison's 5 cm between the surfaces at the start and the goal
        gap, error = sampled_gap(scenario.arm, np.array([scenario.start, scenario.goal]), scenario.obstacles)
        assert gap.min() + error >= 0.05
    # the table's own planner functions plan them; goal-aware, derived for points, is left out with a warning
    wave = comparison.PLANNERS["wavefront"](sized[0], 0, 0.05)
    assert wave.converged
    assert_keeps(wave, 0.05)
    names = ("potential field, links", "potential field, origins + goal-aware")
    kept = {key: comparison.PLANNERS[key] for key in names}
    monkeypatch.setattr(comparison, "PLANNERS", kept)
    with pytest.warns(UserWarning, match="goal-aware row is left out"):
        result = comparison.compare(1, link_radius=0.02, obstacle_radius=0.03)
    assert [row["planner"] for row in result.rows] == ["potential field, links"]
    links = sized[0].plan(control_points="links")
    assert result.rows[0]["min_body_clearance"] == (links.min_body_clearance if links.converged else None)


def test_an_obstacle_sweep_moves_a_sphere_and_keeps_its_radius():
    from scara_course.planning.sweeps import COLLISION, obstacle_sweep

    sized = REPORT.replace(obstacles=SPHERES, arm=THICK, rho0=RHO0)
    start_elbow = THICK.origins(sized.start)[2]
    # b2 at its own place, and on the start's elbow (a collision: the sphere overlaps the capsule there)
    xs, ys = [0.58, start_elbow[0]], [0.8, start_elbow[1]]
    sweep = obstacle_sweep(sized, 1, xs=xs, ys=ys, z=0.3, progress=False, max_iters=3_000)
    moved = SPHERES.copy()
    moved[1, :3] = (0.58, 0.8, 0.3)
    assert sweep.iterations[0, 0] == sized.replace(obstacles=moved).plan(max_iters=3_000).iterations
    assert sweep.status[1, 1] == COLLISION


def test_the_explorers_refuse_sizes_by_name():
    from scara_course.views.live import LiveExplorer
    from scara_course.views.widgets import ObstacleExplorer

    sized = REPORT.replace(obstacles=SPHERES)
    for explorer, name in ((LiveExplorer, "live explorer"), (ObstacleExplorer, "explorer")):
        with pytest.raises(InputValueError, match=f"{name} plans point obstacles.*link_radius 0"):
            explorer(sized)
        with pytest.raises(InputValueError, match=name):
            explorer(REPORT.replace(arm=THICK))


@pytest.mark.filterwarnings("ignore::scara_course.errors.GoalInfluenceWarning")
@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_random_spheres_give_a_plan_or_a_collision_never_a_nan(seed):
    rng = np.random.default_rng(seed)
    spheres = np.column_stack([rng.uniform(-1, 1, (4, 2)), rng.uniform(0, 0.4, 4), rng.uniform(0, 0.15, 4)])
    arm = sc.Scara(link_radius=float(rng.uniform(0, 0.05)))
    start, goal = (rng.uniform([-math.pi, -math.pi, 0.0], [math.pi, math.pi, 0.3]) for _ in range(2))
    try:
        result = sc.plan(start, goal, spheres, arm=arm, control_points="links", max_iters=400)
    except CollisionError:
        gap, error = sampled_gap(arm, np.array([start, goal]), spheres)
        assert gap.min() - error <= 1e-3  # refused only where a capsule touches a sphere (contact 1 mm)
        return
    assert np.all(np.isfinite(result.path)) and result.status in sc.planning.plans.DESCENT_STATUSES
    gap, error = sampled_gap(arm, np.array([start, goal]), spheres)
    assert gap.min() + error > 1e-3  # the start and goal it accepted are clear
    assert np.all(np.isfinite(result.clearance["body"]))
