"""Issue 8, the library rows: every bad input gets its exact exception and a message naming it.

Rows tested in the module's own file (one home per idea):

* IK target at full stretch (cos theta2 = 1 + 2e-16): ``test_kinematics.py::test_full_stretch_*``;
* obstacle exactly on O2 or O3 in the *fields* (finite, no warning): ``test_fields.py::test_obstacle_exactly_*``;
* goal inside an obstacle's influence, start == goal, the symmetric trap with and without
  escape: ``test_planner.py``;
* scenario JSON errors and atomic ``to_json``: ``test_scenarios.py``.
"""

from __future__ import annotations

import inspect
import math
import warnings

import numpy as np
import pytest

import scara_course
from scara_course import (
    CollisionError,
    DegreesWarning,
    InputTypeError,
    InputValueError,
    JointLimitError,
    Scara,
    UnreachableError,
    errors,
    plan,
    seed_obstacles,
)
from scara_course.arm.geometry import body_distances
from scara_course.motion.trajectory import cycloidal
from scara_course.planning import fields
from scara_course.planning.planner import DESCENT_STATUSES
from scara_course.planning.scenarios import REPORT_GOAL, REPORT_OBSTACLES, REPORT_START

ARM = Scara()

# every public entry point that takes a configuration or a point, and the name it reports
ENTRY_POINTS = {
    "origins": (lambda v: ARM.origins(v), "q"),
    "jacobian": (lambda v: ARM.jacobian(v, 3), "q"),
    "body_points": (lambda v: ARM.body_points(v), "q"),
    "link_point_jacobian": (lambda v: ARM.link_point_jacobian(v, "quill", 0.5), "q"),
    "ik": (lambda v: ARM.ik(v), "p"),
    "potential q": (lambda v: fields.potential(v, REPORT_GOAL), "q"),
    "torque q": (lambda v: fields.torque(v, REPORT_GOAL), "q"),
    "potential goal": (lambda v: fields.potential(REPORT_START, v), "goal"),
    "plan start": (lambda v: plan(v, REPORT_GOAL, max_iters=5), "start"),
    "plan goal": (lambda v: plan(REPORT_START, v, max_iters=5), "goal"),
    "cycloidal": (lambda v: cycloidal(v, REPORT_GOAL, 5), "q0"),
}
SINGLE_ONLY = {"potential goal", "plan start", "plan goal", "cycloidal"}

BAD_SHAPES = {
    "too short": ([0.1, 0.2], InputValueError),
    "too long": ([0.1, 0.2, 0.1, 0.0], InputValueError),
    "a matrix of wrong width": (np.zeros((4, 2)), InputValueError),
    "three dimensions": (np.zeros((2, 2, 3)), InputValueError),
    "a scalar": (0.5, InputValueError),
    "ragged": ([[0.1, 0.2, 0.1], [0.3]], InputValueError),
    "a string": ("0.1, 0.2, 0.1", InputTypeError),
    "a list with a string": ([0.1, "0.2", 0.1], InputTypeError),
    "complex": ([0.1 + 1j, 0.2, 0.1], InputTypeError),
    "None": (None, InputTypeError),
    "a list with None": ([0.1, None, 0.1], InputTypeError),
    "a dict": ({"theta1": 0.1}, InputTypeError),
}


def _expected_shape_message(entry: str) -> str:
    return "shape (3,)" if entry in SINGLE_ONLY else "shape (3,) or (N, 3)"


# --- q of wrong length or shape, a string, a complex number, None ----------------------------------
@pytest.mark.parametrize("entry", ENTRY_POINTS)
@pytest.mark.parametrize("case", BAD_SHAPES)
def test_bad_shape_or_type_states_the_expected_shape(entry, case):
    func, name = ENTRY_POINTS[entry]
    value, error = BAD_SHAPES[case]
    with pytest.raises(error) as info:
        func(value)
    assert type(info.value) is error
    message = str(info.value)
    assert message.startswith(f"{name} "), message
    assert _expected_shape_message(entry) in message, message


@pytest.mark.parametrize("entry", sorted(SINGLE_ONLY))
def test_a_batch_where_one_configuration_is_expected(entry):
    func, name = ENTRY_POINTS[entry]
    with pytest.raises(InputValueError, match=rf"^{name} has shape \(2, 3\); expected shape \(3,\)$"):
        func(np.zeros((2, 3)))


# --- NaN or inf in q, a target point, an obstacle, a gain --------------------------------------------
@pytest.mark.parametrize("entry", ENTRY_POINTS)
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_nan_or_inf_names_the_argument(entry, bad):
    func, name = ENTRY_POINTS[entry]
    with pytest.raises(InputValueError, match=rf"^{name} contains NaN or inf") as info:
        func([0.1, bad, 0.1])
    assert type(info.value) is InputValueError


@pytest.mark.parametrize(
    "call",
    [
        lambda obstacles: plan(REPORT_START, REPORT_GOAL, obstacles),
        lambda obstacles: fields.potential(REPORT_START, REPORT_GOAL, obstacles),
        lambda obstacles: fields.torque(REPORT_START, REPORT_GOAL, obstacles, control_points="links"),
        lambda obstacles: seed_obstacles().replace(obstacles=obstacles),
    ],
)
def test_nan_in_an_obstacle_names_the_obstacle(call):
    obstacles = [list(b) for b in REPORT_OBSTACLES]
    obstacles[1][2] = math.nan
    with pytest.raises(InputValueError, match=r"^obstacles\[1\] contains NaN or inf") as info:
        call(obstacles)
    assert type(info.value) is InputValueError


NON_FINITE = [
    ("zeta", (math.nan, 2.5), r"zeta\[0\]"),
    ("zeta", (3.0, math.inf), r"zeta\[1\]"),
    ("eta", (0.5, -math.inf), r"eta\[1\]"),
    ("eta", math.nan, r"eta\[0\]"),
    ("rho0", math.nan, "rho0"),
    ("rho0", [0.2, math.inf, 0.2], "rho0"),
    ("eta_body", math.inf, "eta_body"),
    ("switch_distance", math.nan, "switch_distance"),
    ("alpha", math.nan, "alpha"),
    ("eps", math.inf, "eps"),
]


@pytest.mark.parametrize(
    ("target", "keyword", "value", "name"),
    [("plan", *case) for case in NON_FINITE]
    + [("potential", *case) for case in NON_FINITE if case[0] not in ("alpha", "eps")],
)
def test_nan_or_inf_in_a_gain_or_setting_names_it(target, keyword, value, name):
    func = plan if target == "plan" else fields.potential
    with pytest.raises(InputValueError, match=rf"^{name} ") as info:
        func(REPORT_START, REPORT_GOAL, REPORT_OBSTACLES, **{keyword: value})
    assert type(info.value) is InputValueError


# --- integer joint values and float32 give float64's results -------------------------------------------
def _as_float64(value):
    return np.asarray(value).astype(np.float64)


@pytest.mark.parametrize(
    "value",
    [
        [0, 1, 0],
        np.array([1, 2, 0], dtype=np.int32),
        np.array([0.3, 2.0, 0.1], dtype=np.float32),
        np.array([[0.3, 2.0, 0.1], [-1.0, 0.5, 0.2]], dtype=np.float32),
    ],
)
def test_integers_and_float32_give_the_float64_results(value):
    reference = _as_float64(value)
    for method in (ARM.origins, ARM.body_points, lambda q: ARM.jacobian(q, 3), ARM.end_effector):
        result = method(value)
        assert result.dtype == np.float64
        np.testing.assert_array_equal(result, method(reference))
    for func in (fields.potential, fields.torque):
        np.testing.assert_array_equal(
            func(value, REPORT_GOAL, REPORT_OBSTACLES), func(reference, REPORT_GOAL, REPORT_OBSTACLES)
        )


@pytest.mark.parametrize(
    "point",
    [
        [1, 0, 0],
        [0, -1, 0],
        np.array([0.6, -0.5, 0.1], dtype=np.float32),
        np.array([[0.6, -0.5, 0.1], [-0.2, 0.3, 0.25]], dtype=np.float32),
    ],
)
def test_integer_and_float32_ik_targets_give_the_float64_results(point):
    for elbow in ("down", "up"):
        result = ARM.ik(point, elbow)
        assert result.dtype == np.float64
        np.testing.assert_array_equal(result, ARM.ik(_as_float64(point), elbow))


def test_integer_and_float32_plans_equal_the_float64_plan():
    start32 = np.asarray(REPORT_START, dtype=np.float32)
    np.testing.assert_array_equal(
        plan(start32, REPORT_GOAL, REPORT_OBSTACLES, max_iters=500).path,
        plan(_as_float64(start32), REPORT_GOAL, REPORT_OBSTACLES, max_iters=500).path,
    )
    np.testing.assert_array_equal(
        plan([0, 1, 0], [2, 1, 0], alpha=1e-3).path, plan([0.0, 1.0, 0.0], [2.0, 1.0, 0.0], alpha=1e-3).path
    )
    integer_gains = plan(REPORT_START, REPORT_GOAL, REPORT_OBSTACLES, zeta=(3, 2), eta=1, max_iters=300)
    float_gains = plan(REPORT_START, REPORT_GOAL, REPORT_OBSTACLES, zeta=(3.0, 2.0), eta=1.0, max_iters=300)
    np.testing.assert_array_equal(integer_gains.path, float_gains.path)


# --- an angle beyond +-2 pi: degrees typed by mistake ----------------------------------------------------
@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: ARM.origins([90.0, 0.0, 0.1]), "q"),
        (lambda: ARM.jacobian([[0.0, 0.0, 0.1], [0.0, -120.0, 0.1]], 2), "q"),
        (lambda: fields.potential([0.0, 45.0, 0.1], REPORT_GOAL), "q"),
        (lambda: plan([0.0, 5.0, 0.01], [90.0, 120.0, 0.3], max_iters=3), "goal"),
        (lambda: cycloidal([0, 0, 0], [180, 0, 0], 3), "q1"),
    ],
)
def test_degrees_draw_a_warning_suggesting_radians(call, name):
    with pytest.warns(DegreesWarning) as record:
        call()
    assert issubclass(DegreesWarning, UserWarning)
    message = str(record[0].message)
    assert message.startswith(f"{name} has an angle of")
    assert "radians" in message and "degrees" in message
    assert record[0].filename == __file__  # points at the caller's line, not into the library


def test_angles_within_two_pi_draw_no_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ARM.origins([2 * math.pi, -2 * math.pi, 0.3])
        ARM.origins([3.0, -3.0, 100.0])  # d3 is a length, not an angle


# --- IK: outside the annulus, on the base axis, beyond the stroke ----------------------------------------
@pytest.mark.parametrize(
    ("arm", "p", "why"),
    [
        (Scara(), [1.5, 0.2, 0.1], "radius 1.51327"),
        (Scara(a1=0.6, a2=0.4), [0.1, -0.1, 0.1], "radius 0.141421"),
        (Scara(a1=0.6, a2=0.4), [0.0, 0.0, 0.1], "base axis"),
    ],
)
def test_ik_unreachable_states_the_radii(arm, p, why):
    inner, outer = arm.reach
    with pytest.raises(UnreachableError) as info:
        arm.ik(p)
    assert type(info.value) is UnreachableError
    message = str(info.value)
    assert message.startswith(f"p = {p}")
    assert why in message
    assert f"radii {inner:g} <= r <= {outer:g}" in message


@pytest.mark.parametrize("z", [0.35, -0.01])
def test_ik_height_outside_the_stroke(z):
    with pytest.raises(JointLimitError, match=r"d3 = .* outside its limits \[0, 0.3\] \(the quill's stroke") as info:
        ARM.ik([0.5, 0.5, z])
    assert type(info.value) is JointLimitError


# --- start or goal beyond the joint limits -------------------------------------------------------------------
@pytest.mark.parametrize(
    ("arm", "start", "goal", "name", "joint"),
    [
        (Scara(), [0.0, 0.1, 0.31], REPORT_GOAL, "start", "d3"),
        (Scara(), REPORT_START, [1.0, 2.0, -0.01], "goal", "d3"),
        (Scara(theta1_limits=(-1.0, 1.0)), REPORT_START, REPORT_GOAL, "goal", "theta1"),
        (Scara(theta2_limits=(0.5, 3.0)), REPORT_START, REPORT_GOAL, "start", "theta2"),
    ],
)
def test_start_or_goal_beyond_the_limits(arm, start, goal, name, joint):
    with pytest.raises(JointLimitError, match=rf"^{name} has {joint} = ") as info:
        plan(start, goal, arm=arm)
    assert type(info.value) is JointLimitError


# --- collisions at the start or the goal -------------------------------------------------------------------
def _with_obstacle(b, index=1):
    obstacles = [list(o) for o in REPORT_OBSTACLES]
    obstacles.insert(index, list(b))
    return obstacles


@pytest.mark.parametrize("where", [2, 3])
def test_obstacle_exactly_on_o2_or_o3_is_a_collision_without_warnings(where):
    b = ARM.origins(REPORT_START)[where]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(CollisionError, match=r"^start puts the arm's .* at 0 m from obstacle b2 at") as info:
            plan(REPORT_START, REPORT_GOAL, _with_obstacle(b))
    assert type(info.value) is CollisionError


@pytest.mark.parametrize(("segment", "fraction", "part"), [(1, 0.5, "link 1"), (2, 0.3, "link 2"), (3, 0.6, "quill")])
def test_start_with_the_body_on_an_obstacle(segment, fraction, part):
    body = ARM.body_points(REPORT_START)
    b = (1 - fraction) * body[segment] + fraction * body[segment + 1] + [0.0, 0.0005, 0.0]  # within contact
    message = rf"^start puts the arm's {part} at 0.000[45]\d* m from obstacle b3 at "
    with pytest.raises(CollisionError, match=message) as info:
        plan(REPORT_START, REPORT_GOAL, _with_obstacle(b, index=2))
    assert "in collision" in str(info.value)


def test_goal_with_the_body_on_an_obstacle():
    body = ARM.body_points(REPORT_GOAL)
    b = 0.5 * (body[2] + body[3])
    message = r"^goal puts the arm's link 2 at [-+.e\d]+ m from obstacle b1 at "
    with pytest.raises(CollisionError, match=message) as info:
        plan(REPORT_START, REPORT_GOAL, [b])
    assert type(info.value) is CollisionError


# --- zero obstacles, 500 obstacles -------------------------------------------------------------------------
@pytest.mark.parametrize("empty", [(), [], np.zeros((0, 3))])
def test_zero_obstacles_plan(empty):
    result = plan(REPORT_START, REPORT_GOAL, empty, alpha=1e-3)
    assert result.converged
    assert result.obstacles.shape == (0, 3)
    assert all(v.shape == (0,) for v in result.clearance.values())


@pytest.mark.parametrize("control_points", ["origins", "links"])
def test_500_obstacles_plan_to_a_status(control_points):
    rng = np.random.default_rng(0)
    candidates = np.column_stack(
        [rng.uniform(-1.1, 1.1, 6000), rng.uniform(-1.1, 1.1, 6000), rng.uniform(0.0, 0.3, 6000)]
    )
    clear = [body_distances(ARM.body_points(q), candidates).min(axis=0) for q in (REPORT_START, REPORT_GOAL)]
    obstacles = candidates[np.minimum(*clear) > 0.25][:500]
    assert len(obstacles) == 500
    # 2,000 steps among 500 obstacles are what is to be shown: the loop, the clearances, no NaN
    result = plan(REPORT_START, REPORT_GOAL, obstacles, control_points=control_points, max_iters=2000)
    assert result.status in DESCENT_STATUSES and result.iterations <= 2000
    assert np.all(np.isfinite(result.path))
    assert result.clearance["body"].shape == (500,)


# --- bad keywords -------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("keywords", "error", "pattern"),
    [
        ({"alpha": 0.0}, InputValueError, r"^alpha must be > 0"),
        ({"alpha": -1e-4}, InputValueError, r"^alpha must be > 0"),
        ({"alpha": "small"}, InputTypeError, r"^alpha must be a real number"),
        ({"eps": 5e-5}, InputValueError, r"^eps = 5e-05 is smaller than alpha = 0.0001"),
        ({"eps": 0.0}, InputValueError, r"^eps must be > 0"),
        ({"rho0": 0.0}, InputValueError, r"^rho0 must be > 0"),
        ({"rho0": -0.2}, InputValueError, r"^rho0 must be > 0"),
        ({"rho0": [0.2, 0.2]}, InputValueError, r"^rho0 has shape \(2,\); expected one number or shape \(3,\)"),
        ({"rho0": [0.2, 0.0, 0.2]}, InputValueError, r"^rho0 must be finite and > 0"),
        ({"zeta": (-3.0, 2.5)}, InputValueError, r"^zeta\[0\] must be >= 0"),
        ({"eta": (0.5, -0.5)}, InputValueError, r"^eta\[1\] must be >= 0"),
        ({"eta": -1}, InputValueError, r"^eta\[0\] must be >= 0"),
        ({"zeta": (3.0, 2.5, 1.0)}, InputValueError, r"^zeta must have 2 entries"),
        ({"zeta": "high"}, InputTypeError, r"^zeta must be 2 non-negative numbers"),
        ({"eta_body": -0.1}, InputValueError, r"^eta_body must be >= 0"),
        ({"switch_distance": 0.0}, InputValueError, r"^switch_distance must be > 0"),
        ({"max_iters": 0}, InputValueError, r"^max_iters must be >= 1"),
        ({"max_iters": -5}, InputValueError, r"^max_iters must be >= 1"),
        ({"max_iters": 1000.0}, InputTypeError, r"^max_iters must be an integer"),
        ({"control_points": "body"}, InputValueError, r"^control_points must be one of 'origins', 'links'; got 'body'"),
        ({"control_points": None}, InputValueError, r"^control_points must be one of"),
        ({"escape": "yes"}, InputTypeError, r"^escape must be True or False"),
        ({"seed": -1}, InputValueError, r"^seed must be >= 0"),
        ({"seed": 1.5}, InputTypeError, r"^seed must be an integer"),
        ({"max_escapes": -1}, InputValueError, r"^max_escapes must be >= 0"),
        ({"walk_size": 0.0}, InputValueError, r"^walk_size must be > 0"),
        ({"stuck_window": 1}, InputValueError, r"^stuck_window must be >= 2"),
        ({"stuck_progress": 1.5}, InputValueError, r"^stuck_progress must be <= 1"),
        ({"contact": -1e-3}, InputValueError, r"^contact must be >= 0"),
        ({"backend": "gpu"}, InputValueError, r"^backend must be one of"),
        ({"arm": "scara"}, InputTypeError, r"^arm must be a scara_course.Scara"),
    ],
)
def test_bad_keywords_are_named(keywords, error, pattern):
    with pytest.raises(error, match=pattern) as info:
        plan(REPORT_START, REPORT_GOAL, REPORT_OBSTACLES, **keywords)
    assert type(info.value) is error


@pytest.mark.parametrize(
    ("call", "error", "pattern"),
    [
        (lambda: ARM.jacobian(REPORT_START, 4), InputValueError, r"^i must be an origin index"),
        (lambda: ARM.jacobian(REPORT_START, 1.0), InputValueError, r"^i must be an origin index"),
        (lambda: ARM.link_point_jacobian(REPORT_START, "wrist", 0.5), InputValueError, r"^link must be one of"),
        (lambda: ARM.link_point_jacobian(REPORT_START, "quill", 1.5), InputValueError, r"^s must lie in \[0, 1\]"),
        (lambda: ARM.link_point_jacobian(REPORT_START, "quill", math.nan), InputValueError, r"^s must lie in \[0, 1\]"),
        (lambda: ARM.ik([0.5, 0.5, 0.1], elbow="left"), InputValueError, r"^elbow must be one of 'down', 'up'"),
        (lambda: cycloidal(REPORT_START, REPORT_GOAL, 1), InputValueError, r"^n must be >= 2"),
        (
            lambda: fields.potential(REPORT_START, REPORT_GOAL, [[0.5, 0.5]]),
            InputValueError,
            r"^obstacles has shape \(1, 2\)",
        ),
        (lambda: fields.potential(REPORT_START, REPORT_GOAL, None), InputTypeError, r"^obstacles is None"),
        (lambda: fields.potential(REPORT_START, REPORT_GOAL, "b1"), InputTypeError, r"^obstacles is a string"),
    ],
)
def test_other_bad_arguments_are_named(call, error, pattern):
    with pytest.raises(error, match=pattern) as info:
        call()
    assert type(info.value) is error


# --- the exception classes -------------------------------------------------------------------------------------
def test_every_exception_is_exported_and_a_value_or_type_error():
    assert set(errors.__all__) <= set(scara_course.__all__)
    classes = [getattr(errors, name) for name in errors.__all__]
    assert {c.__name__ for c in classes} == set(errors.__all__)
    for cls in classes:
        assert getattr(scara_course, cls.__name__) is cls
        assert inspect.getdoc(cls)
        if issubclass(cls, Warning):
            assert issubclass(cls, UserWarning)
        elif cls is errors.GradingSecretError:  # the instructor's setup, not bad input: a RuntimeError
            assert issubclass(cls, RuntimeError) and not issubclass(cls, (ValueError, TypeError))
        else:
            assert issubclass(cls, (ValueError, TypeError))
    for cls in (UnreachableError, JointLimitError, CollisionError, scara_course.ScenarioError):
        assert issubclass(cls, InputValueError) and issubclass(cls, ValueError)
    assert issubclass(InputTypeError, TypeError)


# --- found in review: rounding at a limit, runaway buffers, unchecked helpers ----------------------
def test_float32_copy_of_the_report_goal_on_the_quill_limit_plans_like_float64():
    """float32(0.3) is 0.30000001: rounding, not a joint-limit violation."""
    exact = plan(REPORT_START, REPORT_GOAL, REPORT_OBSTACLES, max_iters=2_000)
    single = plan(np.float32(REPORT_START), np.float32(REPORT_GOAL), REPORT_OBSTACLES, max_iters=2_000)
    assert single.status == exact.status
    np.testing.assert_allclose(single.path[-1], exact.path[-1], atol=1e-5)
    with pytest.raises(JointLimitError, match=r"goal has d3 = 0\.3000001"):
        plan(REPORT_START, [1.0, 1.0, 0.3 + 1e-7 + 1e-9])


def test_max_iters_beyond_the_buffer_cap_is_refused_by_name():
    with pytest.raises(InputValueError, match="max_iters must be <= 10,000,000"):
        plan([0, 0.1, 0.01], [1, 1, 0.2], max_iters=10**9)


def test_tiny_alpha_does_not_overflow_the_compiled_loop():
    result = plan([0, 0.1, 0.01], [1, 1, 0.2], [[0.9, 0.4, 0.2]], alpha=1e-300, eps=1.0, max_iters=5)
    assert result.status in ("converged", "max_iterations")


@pytest.mark.parametrize(
    ("call", "error", "words"),
    [
        (lambda: ARM.link_point_jacobian([0, 0, 0], "quill", "a"), InputTypeError, "s is a string"),
        (lambda: ARM.link_point_jacobian([0, 0, 0], "quill", [0.1, 0.2]), InputValueError, "s has shape (2,)"),
        (lambda: ARM.clip(None), InputTypeError, "q is None"),
        (lambda: ARM.within_limits("abc"), InputTypeError, "q is a string"),
        (lambda: ARM.validate_limits(np.zeros((3, 1))), InputValueError, "has shape (3, 1)"),
    ],
)
def test_small_entry_points_check_their_input(call, error, words):
    with pytest.raises(error) as info:
        call()
    assert type(info.value) is error
    assert words in str(info.value)
