"""Numeric kinematics: the report's closed forms, FK/IK identities, Jacobians, batches, limits."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from scara_course import InputTypeError, InputValueError, JointLimitError, Scara, UnreachableError
from scara_course.arm.kinematics import COS_CLIP, joint_difference, wrap_angle

ARMS = {
    "report": Scara(),  # a1 = a2: the annulus is a disc, the base axis its only hole
    "unequal": Scara(a1=0.6, a2=0.4, d1=0.35),  # a true annulus 0.2 <= r <= 1
}
FAST = settings(max_examples=150, deadline=None)


def report_fk(arm: Scara, q) -> np.ndarray:
    """§1.1 of the report: X2, Y2, Z2 and X3, Y3, Z3 as printed there."""
    t1, t2, d3 = q
    o2 = [arm.a1 * math.cos(t1), arm.a1 * math.sin(t1), arm.d1]
    o3 = [
        arm.a1 * math.cos(t1) + arm.a2 * math.cos(t1 + t2),
        arm.a1 * math.sin(t1) + arm.a2 * math.sin(t1 + t2),
        arm.d1 - d3,
    ]
    return np.array([o2, o3])


def assert_angles_equal(actual, expected, atol):
    """Configurations equal with the revolute joints compared modulo 2 pi."""
    np.testing.assert_allclose(joint_difference(actual, expected), 0.0, rtol=0, atol=atol)


# --- forward kinematics ----------------------------------------------------------------------
@pytest.mark.parametrize("name", ARMS)
def test_fk_equals_the_report_closed_form(name):
    arm = ARMS[name]
    rng = np.random.default_rng(0)
    for q in np.column_stack([rng.uniform(-4, 4, 20), rng.uniform(-4, 4, 20), rng.uniform(0, arm.d1, 20)]):
        origins = arm.origins(q)
        np.testing.assert_array_equal(origins[0], 0.0)
        np.testing.assert_array_equal(origins[1], 0.0)
        np.testing.assert_allclose(origins[2:], report_fk(arm, q), rtol=0, atol=1e-15)
        np.testing.assert_array_equal(arm.end_effector(q), origins[3])


def test_body_points_are_the_four_segments():
    arm = ARMS["unequal"]
    q = np.array([0.3, -1.1, 0.2])
    o = arm.origins(q)
    expected = [[0, 0, 0], [0, 0, arm.d1], o[2], [o[3, 0], o[3, 1], arm.d1], o[3]]
    np.testing.assert_allclose(arm.body_points(q), expected, rtol=0, atol=1e-15)


# --- inverse kinematics ------------------------------------------------------------------------
def reachable_point(arm: Scara):
    inner, outer = arm.reach
    return st.tuples(
        st.floats(max(inner, 1e-3), outer),
        st.floats(-math.pi, math.pi),
        st.floats(0.0, arm.d1),
    ).map(lambda rpz: np.array([rpz[0] * math.cos(rpz[1]), rpz[0] * math.sin(rpz[1]), rpz[2]]))


@pytest.mark.parametrize("name", ARMS)
@pytest.mark.parametrize("elbow", ["down", "up"])
def test_fk_of_ik_is_the_identity(name, elbow):
    arm = ARMS[name]

    @FAST
    @given(reachable_point(arm))
    def check(p):
        q = arm.ik(p, elbow)
        np.testing.assert_allclose(arm.end_effector(q), p, rtol=0, atol=1e-9)
        if elbow == "down":
            assert 0.0 <= q[1] <= math.pi
        else:
            assert -math.pi <= q[1] <= 0.0
        assert -math.pi <= q[0] < math.pi

    check()


@pytest.mark.parametrize("name", ARMS)
@pytest.mark.parametrize("elbow", ["down", "up"])
def test_ik_of_fk_is_the_identity_on_each_branch(name, elbow):
    arm = ARMS[name]
    sign = 1.0 if elbow == "down" else -1.0

    @FAST
    @given(st.floats(-math.pi, math.pi), st.floats(0.01, math.pi - 0.01), st.floats(0.0, arm.d1))
    def check(theta1, theta2, d3):
        q = np.array([theta1, sign * theta2, d3])
        assert_angles_equal(arm.ik(arm.end_effector(q), elbow), q, atol=1e-9)

    check()


@pytest.mark.parametrize("elbow", ["down", "up"])
@pytest.mark.parametrize(("x", "y"), [(0.6, 0.5), (-0.6, 0.5), (-0.6, -0.5), (0.6, -0.5)])
def test_ik_in_every_quadrant(elbow, x, y):
    """The report's tan^-1(Y/X) is wrong in two of these; atan2 is right in all four."""
    arm = Scara()
    p = np.array([x, y, 0.12])
    q = arm.ik(p, elbow)
    np.testing.assert_allclose(arm.end_effector(q), p, rtol=0, atol=1e-12)
    np.testing.assert_allclose(q[2], arm.d1 - p[2], rtol=0, atol=1e-15)  # d3 = d1 - Z (notebooks/report_and_errata.md)


def test_elbows_are_mirror_images():
    arm = ARMS["unequal"]
    p = np.array([0.3, 0.55, 0.1])
    down, up = arm.ik(p, "down"), arm.ik(p, "up")
    np.testing.assert_allclose(up[1], -down[1], rtol=0, atol=1e-12)
    np.testing.assert_allclose(up[2], down[2], rtol=0, atol=0)
    # O2 of the two branches is mirrored in the line from the base to p
    unit = p[:2] / np.linalg.norm(p[:2])
    o2_down, o2_up = arm.origins(down)[2, :2], arm.origins(up)[2, :2]
    reflected = 2 * np.dot(o2_down, unit) * unit - o2_down
    np.testing.assert_allclose(o2_up, reflected, rtol=0, atol=1e-12)


def _stretch_overshoot_point(arm: Scara, overshoot: float) -> np.ndarray:
    """A point at full stretch whose cos(theta2), computed as the report does, is 1 + overshoot."""
    for phi in np.linspace(-3.0, 3.0, 4001):
        p = np.array([(arm.a1 + arm.a2) * math.cos(phi), (arm.a1 + arm.a2) * math.sin(phi), 0.1])
        cos2 = (p[0] ** 2 + p[1] ** 2 - arm.a1**2 - arm.a2**2) / (2 * arm.a1 * arm.a2)
        if cos2 - 1.0 == overshoot:
            return p
    raise AssertionError(f"no point with overshoot {overshoot} found")


@pytest.mark.parametrize(("a1", "a2", "overshoot"), [(0.3, 0.7, 2**-52), (0.5, 0.5, 2**-51)])
def test_full_stretch_rounding_overshoot_is_clipped(a1, a2, overshoot):
    arm = Scara(a1=a1, a2=a2)
    p = _stretch_overshoot_point(arm, overshoot)  # cos(theta2) = 1 + 2.2e-16 (resp. 4.4e-16)
    for elbow in ("down", "up"):
        q = arm.ik(p, elbow)
        assert np.all(np.isfinite(q))
        assert q[1] == 0.0
        np.testing.assert_allclose(arm.end_effector(q), p, rtol=0, atol=1e-12)


def test_overshoot_up_to_cos_clip_is_clipped_beyond_it_unreachable():
    arm = Scara()
    # for a1 = a2 = 0.5, cos(theta2) = 2 r^2 - 1, so r = sqrt(1 + c / 2) overshoots by c
    just = np.array([math.sqrt(1 + 0.5 * COS_CLIP / 2), 0.0, 0.1])
    np.testing.assert_allclose(arm.end_effector(arm.ik(just)), just, rtol=0, atol=1e-9)
    beyond = np.array([math.sqrt(1 + 2 * COS_CLIP / 2), 0.0, 0.1])
    with pytest.raises(UnreachableError):
        arm.ik(beyond)


@pytest.mark.parametrize("name", ARMS)
def test_unreachable_names_the_point_and_the_annulus(name):
    arm = ARMS[name]
    inner, outer = arm.reach
    targets = [[1.2 * outer, 0.0, 0.1]]
    if inner > 0:  # with a1 != a2 the base axis and a circle round it are outside the annulus
        targets += [[0.5 * inner, 0.0, 0.1], [0.0, 0.0, 0.1]]
    for p in targets:
        with pytest.raises(UnreachableError) as info:
            arm.ik(p)
        message = str(info.value)
        assert str(p) in message
        assert f"{inner:g} <= r <= {outer:g}" in message
        assert isinstance(info.value, ValueError)


@pytest.mark.parametrize("elbow", ["down", "up"])
@pytest.mark.parametrize("z", [0.0, 0.1, 0.3])
def test_the_base_axis_is_reached_with_the_elbow_folded_when_a1_equals_a2(elbow, z):
    """x = y = 0 with a1 = a2: theta2 = +-pi (link 2 folded back onto link 1), theta1 free, chosen 0."""
    arm = Scara()
    p = np.array([0.0, 0.0, z])
    q = arm.ik(p, elbow)
    assert q[0] == 0.0 and q[1] == (math.pi if elbow == "down" else -math.pi)
    assert q[2] == pytest.approx(arm.d1 - z, abs=1e-15)
    np.testing.assert_allclose(arm.end_effector(q), p, rtol=0, atol=1e-15)  # FK(IK(p)) = p
    # every theta1 is as good: the folded arm puts O3 on the axis whatever theta1 is
    for theta1 in (-2.0, 1.0, 3.0):
        np.testing.assert_allclose(arm.end_effector([theta1, q[1], q[2]]), p, rtol=0, atol=1e-15)
    batch = arm.ik([[0.0, 0.0, z], [0.4, 0.3, z]], elbow)  # the same choice inside a batch
    np.testing.assert_array_equal(batch[0], q)
    np.testing.assert_allclose(arm.end_effector(batch), [[0.0, 0.0, z], [0.4, 0.3, z]], rtol=0, atol=1e-12)


def test_ik_batch_reports_the_first_unreachable_point():
    arm = Scara()
    with pytest.raises(UnreachableError, match=r"\[3\.0, 0\.0, 0\.1\]"):
        arm.ik([[0.5, 0.5, 0.1], [3.0, 0.0, 0.1], [4.0, 0.0, 0.1]])


@pytest.mark.parametrize("z", [-0.05, 0.31])
def test_height_outside_the_quill_stroke(z):
    arm = Scara()
    with pytest.raises(JointLimitError, match="d3") as info:
        arm.ik([0.5, 0.5, z])
    assert "stroke" in str(info.value)


# --- Jacobians -----------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ARMS)
@pytest.mark.parametrize("i", range(4))
def test_jacobian_equals_central_differences(name, i):
    arm, h = ARMS[name], 1e-6
    rng = np.random.default_rng(i)
    for q in np.column_stack([rng.uniform(-3, 3, 10), rng.uniform(-3, 3, 10), rng.uniform(0.01, 0.2, 10)]):
        columns = [(arm.origins(q + h * e)[i] - arm.origins(q - h * e)[i]) / (2 * h) for e in np.eye(3)]
        np.testing.assert_allclose(arm.jacobian(q, i), np.column_stack(columns), rtol=0, atol=1e-8)


@pytest.mark.parametrize("link", ["column", "link1", "link2", "quill"])
def test_link_point_jacobian_equals_central_differences(link):
    arm, h = ARMS["unequal"], 1e-6
    j = ["column", "link1", "link2", "quill"].index(link)
    rng = np.random.default_rng(7)

    def point(q, s):
        body = arm.body_points(q)
        return (1 - s) * body[j] + s * body[j + 1]

    for q, s in zip(
        np.column_stack([rng.uniform(-3, 3, 8), rng.uniform(-3, 3, 8), rng.uniform(0.01, 0.2, 8)]),
        rng.uniform(0, 1, 8),
        strict=True,
    ):
        columns = [(point(q + h * e, s) - point(q - h * e, s)) / (2 * h) for e in np.eye(3)]
        np.testing.assert_allclose(arm.link_point_jacobian(q, link, s), np.column_stack(columns), rtol=0, atol=1e-8)


# --- batches --------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def batch():
    rng = np.random.default_rng(3)
    return np.column_stack([rng.uniform(-3, 3, 6), rng.uniform(0.1, 3, 6), rng.uniform(0, 0.3, 6)])


METHODS = {
    "origins": (lambda arm, q: arm.origins(q), (4, 3)),
    "end_effector": (lambda arm, q: arm.end_effector(q), (3,)),
    "body_points": (lambda arm, q: arm.body_points(q), (5, 3)),
    "within_limits": (lambda arm, q: arm.within_limits(q), ()),
    "clip": (lambda arm, q: arm.clip(q), (3,)),
    **{f"jacobian_{i}": (lambda arm, q, i=i: arm.jacobian(q, i), (3, 3)) for i in range(4)},
    **{
        f"link_point_jacobian_{link}": (lambda arm, q, link=link: arm.link_point_jacobian(q, link, 0.3), (3, 3))
        for link in ("column", "link1", "link2", "quill")
    },
}


@pytest.mark.parametrize("method", METHODS)
def test_batch_equals_a_loop_of_single_calls(batch, method):
    func, shape = METHODS[method]
    arm = Scara()
    single = [func(arm, q) for q in batch]
    assert all(np.shape(r) == shape for r in single)
    together = func(arm, batch)
    assert together.shape == (len(batch), *shape)
    np.testing.assert_array_equal(together, np.array(single))


@pytest.mark.parametrize("elbow", ["down", "up"])
def test_ik_batch_equals_a_loop(batch, elbow):
    arm = Scara()
    points = arm.end_effector(batch)
    together = arm.ik(points, elbow)
    assert together.shape == (len(batch), 3)
    np.testing.assert_array_equal(together, np.array([arm.ik(p, elbow) for p in points]))


def test_link_point_jacobian_takes_one_fraction_per_row(batch):
    arm = Scara()
    s = np.linspace(0, 1, len(batch))
    together = arm.link_point_jacobian(batch, "link2", s)
    singles = [arm.link_point_jacobian(q, "link2", f) for q, f in zip(batch, s, strict=True)]
    np.testing.assert_array_equal(together, singles)


def test_constant_jacobian_entries_broadcast(batch):
    """lambdify's pitfall: a constant entry comes back as a scalar, not one per row."""
    arm = Scara()
    j3 = arm.jacobian(batch, 3)
    assert j3.shape == (len(batch), 3, 3)
    np.testing.assert_array_equal(j3[:, 2, 2], -1.0)
    np.testing.assert_array_equal(j3[:, :2, 2], 0.0)
    np.testing.assert_array_equal(j3[:, 2, :2], 0.0)
    np.testing.assert_array_equal(arm.jacobian(batch, 0), np.zeros((len(batch), 3, 3)))
    np.testing.assert_array_equal(arm.link_point_jacobian(batch, "column", 0.5), np.zeros((len(batch), 3, 3)))
    np.testing.assert_array_equal(arm.origins(batch)[:, 2, 2], arm.d1)


def test_empty_batch():
    arm = Scara()
    assert arm.origins(np.zeros((0, 3))).shape == (0, 4, 3)
    assert arm.jacobian(np.zeros((0, 3)), 3).shape == (0, 3, 3)


# --- limits ----------------------------------------------------------------------------------------
def test_default_limits_free_revolute_quill_stops_at_the_floor():
    arm = Scara(d1=0.4)
    np.testing.assert_array_equal(arm.limits, [[-np.inf, np.inf], [-np.inf, np.inf], [0.0, 0.4]])
    assert arm.within_limits([100.0, -100.0, 0.4])
    assert not arm.within_limits([0.0, 0.0, 0.41])
    assert not arm.within_limits([0.0, 0.0, -0.01])


def test_configurable_limits():
    arm = Scara(theta1_limits=(-1.5, 1.5), theta2_limits=(0.0, 2.0), d3_limits=(0.05, 0.25))
    np.testing.assert_array_equal(arm.limits, [[-1.5, 1.5], [0, 2], [0.05, 0.25]])
    q = np.array([[0.5, 1.0, 0.1], [1.7, 1.0, 0.1], [0.5, -0.5, 0.1], [0.5, 1.0, 0.3]])
    np.testing.assert_array_equal(arm.within_limits(q), [True, False, False, False])
    np.testing.assert_array_equal(arm.clip(q), [[0.5, 1.0, 0.1], [1.5, 1.0, 0.1], [0.5, 0.0, 0.1], [0.5, 1.0, 0.25]])
    for bad, label in zip(q[1:], ("theta1", "theta2", "d3"), strict=True):
        with pytest.raises(JointLimitError, match=f"start has {label}"):
            arm.validate_limits(bad, "start")
    # ik answers are checked against the limits too: the "up" branch needs theta2 < 0
    p = arm.end_effector([0.2, 1.0, 0.1])
    arm.ik(p, "down")
    with pytest.raises(JointLimitError, match="theta2"):
        arm.ik(p, "up")
    with pytest.raises(JointLimitError, match="d3"):
        arm.ik([p[0], p[1], arm.d1 - 0.01])


@pytest.mark.parametrize(
    ("kwargs", "error", "name"),
    [
        ({"theta1_limits": (1.0, -1.0)}, InputValueError, "theta1_limits"),
        ({"theta2_limits": (0.0, 0.0)}, InputValueError, "theta2_limits"),
        ({"d3_limits": (0.0, math.nan)}, InputValueError, "d3_limits"),
        ({"d3_limits": (0.0, 0.1, 0.2)}, InputValueError, "d3_limits"),
        ({"theta1_limits": "ab"}, InputValueError, "theta1_limits"),
        ({"theta1_limits": (0.0, "x")}, InputTypeError, "theta1_limits"),
        ({"a1": -0.5}, InputValueError, "a1"),
        ({"a2": 0.0}, InputValueError, "a2"),
        ({"d1": "tall"}, InputTypeError, "d1"),
    ],
)
def test_bad_arm_parameters_name_the_argument(kwargs, error, name):
    with pytest.raises(error, match=name):
        Scara(**kwargs)


# --- angle helpers ----------------------------------------------------------------------------------
def test_wrap_angle_and_joint_difference():
    angles = np.array([0.0, math.pi, -math.pi, 3 * math.pi, 7.0, -7.0])
    wrapped = wrap_angle(angles)
    assert np.all((wrapped >= -math.pi) & (wrapped < math.pi))
    np.testing.assert_allclose(np.cos(wrapped), np.cos(angles), atol=1e-15)
    np.testing.assert_allclose(np.sin(wrapped), np.sin(angles), atol=1e-14)
    # revolute joints wrap, the prismatic one does not
    np.testing.assert_allclose(
        joint_difference([2 * math.pi + 0.1, -0.1, 7.0], [0.0, 2 * math.pi, 0.0]), [0.1, -0.1, 7.0], atol=1e-14
    )
