"""The exercise checks: right answers pass, known mistakes get their hint, nothing ever raises."""

from __future__ import annotations

import math

import numpy as np
import pytest
import reference_answers as ref
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import scara_course as sc
from scara_course import checks, fields

ARM = sc.Scara()


def stub(*args, **kwargs):
    raise NotImplementedError


# -- right answers: hand-written (the checks refuse the library's own functions as answers) ---------
fk = ref.forward_kinematics
ik = ref.inverse_kinematics
jacobian3 = ref.jacobian3
attractive = ref.attractive_force
repulsive = ref.repulsive_force
torque_attractive = ref.attractive_torque
torque_full = ref.torque
step = ref.descent_step
segment = ref.segment_distance


OBSTACLES = sc.seed_obstacles().obstacles
RIGHT = [
    (checks.check_forward_kinematics, fk, ()),
    (checks.check_inverse_kinematics, ik, ()),
    (checks.check_jacobian, jacobian3, ()),
    (checks.check_cycloidal, ref.cycloidal, ()),
    (checks.check_attractive_force, attractive, ()),
    (checks.check_repulsive_force, repulsive, ()),
    (checks.check_torque, torque_attractive, ()),
    (checks.check_torque, torque_full, (OBSTACLES,)),
    (checks.check_descent_step, step, ()),
    (checks.check_segment_distance, segment, ()),
]
IDS = [f"{c.__name__}-{f.__name__}" for c, f, _ in RIGHT]


@pytest.mark.parametrize(("check", "answer", "extra"), RIGHT, ids=IDS)
def test_a_right_answer_passes(check, answer, extra, capsys):
    result = check(answer, *extra)
    assert result and result.status == "correct" and result.passed == result.total >= 4
    assert "correct" in capsys.readouterr().out


@pytest.mark.parametrize(("check", "answer", "extra"), RIGHT, ids=IDS)
def test_a_stub_is_not_attempted(check, answer, extra, capsys):
    result = check(stub, *extra)
    assert not result and result.status == "not attempted"
    assert "not attempted yet" in capsys.readouterr().out


@pytest.mark.parametrize(("check", "answer", "extra"), RIGHT, ids=IDS)
@pytest.mark.parametrize("bad", [
    lambda *a: None,
    lambda *a: "forty-two",
    lambda *a: np.full(7, 1.0),
    lambda *a: [math.nan] * 3,
    lambda *a: 1 / 0,
    lambda *a: {"x": 1},
], ids=["None", "string", "shape", "nan", "raises", "dict"])
def test_a_broken_answer_is_reported_not_raised(check, answer, extra, bad, capsys):
    result = check(bad, *extra)
    assert not result and result.status == "wrong" and result.passed == 0
    out = capsys.readouterr().out
    assert "First failure" in out and "input:" in out and result.hint


def test_a_value_instead_of_a_function_is_explained(capsys):
    result = checks.check_forward_kinematics(fk(np.zeros(3)))  # called it instead of passing it
    assert not result and "parentheses" in result.hint
    assert not checks.check_forward_kinematics(...) and checks.check_forward_kinematics(...).status == "not attempted"


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(value=st.one_of(st.none(), st.text(max_size=5), st.floats(), st.integers(),
                 st.lists(st.floats(allow_nan=True), max_size=6), st.booleans()))
def test_any_return_value_gives_a_verdict(value, capsys):
    result = checks.check_forward_kinematics(lambda q: value)
    assert isinstance(result, checks.CheckResult) and result.status == "wrong"
    capsys.readouterr()


# -- known mistakes get their hint -------------------------------------------------------------
def report_fk(q):
    t1, t2, d3 = q
    return [0.5 * math.cos(t1) + 0.5 * math.cos(t1 + t2), 0.5 * math.sin(t1) + 0.5 + math.sin(t1 + t2), 0.3 - d3]


def fk_z_up(q):
    p = fk(q)
    return [p[0], p[1], 0.3 + q[2]]


def ik_with_atan(p, elbow):
    q = ik(p, elbow)
    if p[0] < 0:
        q = q + np.array([math.pi, 0.0, 0.0])  # what atan(y / x) does in the left half-plane
    return q


def ik_other_elbow(p, elbow):
    return ik(p, "up" if elbow == "down" else "down")


def ik_report_theta2(p, elbow):
    x, y, z = p
    c2 = (x * x + y * y - 0.5) / 0.5
    s2 = math.sqrt(max(0.0, 1 - c2 * c2)) * (1 if elbow == "down" else -1)
    t2 = math.atan(s2 / c2)
    return [math.atan2(y, x) - math.atan2(0.5 * s2, 0.5 + 0.5 * c2), t2, 0.3 - z]


def jacobian_transposed(q):
    return jacobian3(q).T


def jacobian_stroke_up(q):
    j = jacobian3(q).copy()
    j[2, 2] = 1.0
    return j


def report_attractive(o, g, zeta):
    return zeta * (np.asarray(o) - np.asarray(g))


def report_repulsive(o, b, eta, rho0):
    offset = np.asarray(o) - np.asarray(b)
    rho = np.linalg.norm(offset)
    return np.zeros(3) if rho > rho0 else eta * (1 / rho - 1 / rho0) ** 2 / rho**2 * offset / rho


def repulsive_no_cutoff(o, b, eta, rho0):
    offset = np.asarray(o) - np.asarray(b)
    rho = np.linalg.norm(offset)
    return eta * (1 / rho - 1 / rho0) / rho**2 * offset / rho


def torque_jf(q, goal):
    return (ref.jacobian2(q) @ attractive(ref.elbow_position(q), ref.elbow_position(goal), 3.0)
            + jacobian3(q) @ attractive(fk(q), fk(goal), 2.5))


def step_uphill(q, tau, alpha):
    return np.asarray(q) - alpha * np.asarray(tau) / np.linalg.norm(tau)


def step_unnormalised(q, tau, alpha):
    return np.asarray(q) + alpha * np.asarray(tau)


def linear_profile(q0, q1, n):
    return np.asarray(q0) + (np.asarray(q1) - np.asarray(q0)) * np.linspace(0, 1, n)[:, None]


def segment_to_line(p, a, b):
    d = b - a
    return float(np.linalg.norm(np.cross(p - a, d)) / np.linalg.norm(d))


MISTAKES = [
    (checks.check_forward_kinematics, report_fk, (), "typo"),
    (checks.check_forward_kinematics, fk_z_up, (), "d1 - d3"),
    (checks.check_inverse_kinematics, ik_with_atan, (), "atan2"),
    (checks.check_inverse_kinematics, ik_other_elbow, (), "elbow"),
    (checks.check_inverse_kinematics, ik_report_theta2, (), "off by pi"),
    (checks.check_jacobian, jacobian_transposed, (), "transpose"),
    (checks.check_jacobian, jacobian_stroke_up, (), "-1"),
    (checks.check_cycloidal, linear_profile, (), "straight line"),
    (checks.check_attractive_force, report_attractive, (), "away from the goal"),
    (checks.check_repulsive_force, report_repulsive, (), "squared the bracket"),
    (checks.check_repulsive_force, repulsive_no_cutoff, (), "beyond the radius of influence"),
    (checks.check_torque, torque_jf, (), "J^T F"),
    (checks.check_descent_step, step_uphill, (), "downhill"),
    (checks.check_descent_step, step_unnormalised, (), "normalise"),
    (checks.check_segment_distance, segment_to_line, (), "clip s"),
]


@pytest.mark.parametrize(("check", "answer", "extra", "words"), MISTAKES, ids=[m[1].__name__ for m in MISTAKES])
def test_a_known_mistake_gets_its_hint(check, answer, extra, words, capsys):
    result = check(answer, *extra)
    assert not result and result.status == "wrong"
    assert words in result.hint
    out = capsys.readouterr().out
    assert "expected:" in out and "got:" in out and words in out


def test_inverse_kinematics_accepts_extra_turns():
    turns = np.array([2 * math.pi, -2 * math.pi, 0.0])
    assert checks.check_inverse_kinematics(lambda p, elbow: ik(p, elbow) + turns)


def test_checks_respect_another_arm():
    other = sc.Scara(a1=0.7, a2=0.4, d1=0.5)
    assert checks.check_forward_kinematics(lambda q: fk(q, 0.7, 0.4, 0.5), arm=other)
    assert not checks.check_forward_kinematics(fk, arm=other)
    assert checks.check_inverse_kinematics(lambda p, elbow: ik(p, elbow, 0.7, 0.4, 0.5), arm=other)
    assert checks.check_jacobian(lambda q: ref.jacobian2(q, 0.7), origin=2, arm=other)


# -- values ----------------------------------------------------------------------------------
def test_check_value_right_wrong_and_open(capsys):
    free = sc.seed_free().plan().iterations
    assert checks.check_value("free_steps", free)
    wrong = checks.check_value("free_steps", free - 1000)
    assert not wrong and wrong.status == "wrong"
    out = capsys.readouterr().out
    assert "not within tolerance" in out and wrong.hint
    assert f"{free}" not in wrong.message and f"{free:,}" not in wrong.message  # the answer is not given away
    assert checks.check_value("free_steps", ...).status == "not attempted"


def test_check_value_hints_and_bad_input(capsys):
    nearest = checks.check_value("nearest_obstacle_body", 2)
    assert not nearest and "quill" in nearest.hint
    assert checks.check_value("nearest_obstacle_body", 1)
    assert checks.check_value("quill_clearance_b2", sc.seed_obstacles().plan().clearance["body"][1])
    assert checks.check_value("rank_singular", 2) and not checks.check_value("rank_singular", 3)
    assert checks.check_value("reach_outer", np.float32(1.0)) and checks.check_value("reach_inner", 0)
    text = checks.check_value("reach_outer", "1.0")
    assert not text and "one number" in text.message
    unknown = checks.check_value("no_such_question", 1.0)
    assert not unknown and "free_steps" in unknown.message
    capsys.readouterr()


def test_coarse_step_count_allows_a_students_own_loop():
    """A plain numpy loop (the notebook-06 exercise) lands within the tolerance of the library count."""
    scenario = sc.seed_free()
    field = fields.make_field(scenario.goal)
    q = scenario.start.copy()
    steps = 0
    from scara_course.kinematics import joint_difference

    while np.linalg.norm(joint_difference(q, scenario.goal)) >= 2e-3 and steps < 5000:
        tau = field.torque(q)
        q = ARM.clip(q + 1e-3 * tau / np.linalg.norm(tau))
        steps += 1
    assert checks.check_value("free_steps_coarse", steps)


def test_answers_have_questions():
    for name, answer in checks.ANSWERS.items():
        assert answer.question and answer.tolerance >= 0 and answer.rtol >= 0, name
        assert answer.concept, name  # a wrong answer always gets a hint that does not give it away


# -- (a) check_value gives nothing away ---------------------------------------------------------
def without_got(result, got):
    return [line for line in result.message.splitlines() if "got:" not in line], result.hint


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(factor=st.floats(0.05, 0.95))
def test_check_value_says_neither_direction_nor_size_of_the_error(factor, capsys):
    """Too small and too large by any amount: the same words, no expected value, no percentage."""
    expected = sc.Scara().reach[1]
    low, high = checks.check_value("reach_outer", expected * factor), checks.check_value("reach_outer",
                                                                                         expected / factor)
    assert not low and not high
    assert without_got(low, expected * factor) == without_got(high, expected / factor)
    for result in (low, high):
        text = result.message.lower()
        assert "not within tolerance" in text and result.hint == checks.ANSWERS["reach_outer"].concept
        assert "%" not in text and "large" not in text and "small" not in text and "off by" not in text
        assert checks._fmt(float(expected)) not in result.message.split("got:")[0]
    capsys.readouterr()


def test_check_value_explorer_answers(capsys):
    """The numbers notebook 07 asks to read off the explorer: the explorer's own plans give them."""
    from scara_course.widgets import obstacle_explorer

    explorer = obstacle_explorer(figsize=(2, 1), dpi=20)
    explorer.obstacle_sliders[1][2].value = 0.05
    assert checks.check_value("explorer_b2_low_steps", explorer.plan.iterations)
    eta = checks.ANSWERS["explorer_eta_links_15cm"].compute()
    with explorer.hold_updates():
        explorer.obstacle_sliders[1][2].value = float(OBSTACLES[1, 2])
        explorer.control_points.value = "links"
        explorer.eta.value = eta * 1.03
    assert explorer.plan.min_body_clearance >= 0.15
    explorer.eta.value = eta / 1.03
    assert explorer.plan.min_body_clearance < 0.15
    notch = 10**-0.05  # one notch of the log slider
    assert checks.check_value("explorer_eta_links_15cm", eta * notch)
    assert not checks.check_value("explorer_eta_links_15cm", eta * notch**3)
    radius = checks.ANSWERS["explorer_rho0_goal_influence"].compute()
    with explorer.hold_updates():
        explorer.control_points.value = "origins"
        explorer.eta.value = 0.5
        explorer.rho0.value = radius + 0.005
    assert explorer.plan.status == "goal_in_influence"
    assert checks.check_value("explorer_rho0_goal_influence", round(radius + 0.005, 2))
    assert not checks.check_value("explorer_rho0_goal_influence", 0.2)
    capsys.readouterr()


# -- (b) the inputs an answer gets are copies ------------------------------------------------------
def step_uphill_in_place(q, tau, alpha):
    q -= alpha * tau / np.linalg.norm(tau)  # changes the caller's array
    return q


def step_in_place(q, tau, alpha):
    q += alpha * tau / np.linalg.norm(tau)
    tau *= 0.0  # and spoils tau too
    return q


def test_an_answer_that_changes_its_inputs_in_place_is_judged_on_its_result(capsys):
    assert checks.check_descent_step(step_in_place)
    result = checks.check_descent_step(step_uphill_in_place)
    assert not result and "downhill" in result.hint
    again = checks.check_descent_step(step_uphill_in_place)  # the cases were not changed by the first run
    assert again.message == result.message
    capsys.readouterr()


# -- (c) complex results are refused, without a ComplexWarning ------------------------------------
@pytest.mark.parametrize("answer", [
    lambda q: fk(q).astype(complex),
    lambda q: fk(q) + 1e-3j,
    lambda q: [complex(x, 1.0) for x in fk(q)],
    lambda q: [__import__("sympy").I, 0, 0],
], ids=["complex-dtype", "imaginary-part", "python-complex", "sympy-I"])
def test_a_complex_answer_is_refused_clearly(answer, capsys):
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a ComplexWarning (dropped imaginary part) would fail here
        result = checks.check_forward_kinematics(answer)
    assert not result and result.passed == 0 and "complex" in result.hint
    assert "complex" in capsys.readouterr().out


def test_check_value_refuses_a_complex_number(capsys):
    for value in (1 + 0j, np.complex128(1.0), np.array([1.0 + 0j])):
        result = checks.check_value("reach_outer", value)
        assert not result and "complex" in result.message
    capsys.readouterr()


# -- (d) whatever converting the answer raises is reported ------------------------------------------
class ArrayRaises:
    def __array__(self, *args, **kwargs):
        raise RuntimeError("no array for you")


class FloatRaises:
    def __float__(self):
        raise ZeroDivisionError("float of nothing")


@pytest.mark.parametrize("value", [
    ArrayRaises(),
    [FloatRaises()] * 3,
    [__import__("sympy").Symbol("x"), 0, 0],
], ids=["__array__-raises", "__float__-raises", "sympy-symbol"])
def test_an_answer_that_cannot_be_converted_is_reported_not_raised(value, capsys):
    result = checks.check_forward_kinematics(lambda q: value)
    assert not result and result.status == "wrong" and "could not be read as numbers" in result.hint
    capsys.readouterr()


# -- (e) expected and got never print alike -----------------------------------------------------
def printed(result, key):
    return next(line.split(":", 1)[1].strip() for line in result.message.splitlines()
                if line.strip().startswith(key + ":"))


@pytest.mark.parametrize("answer", [step_uphill, step_unnormalised, lambda q, tau, alpha: np.asarray(q) + 1e-5],
                         ids=["uphill", "unnormalised", "tiny-offset"])
def test_a_descent_step_failure_prints_expected_and_got_differently(answer, capsys):
    result = checks.check_descent_step(answer)
    assert not result
    assert printed(result, "expected") != printed(result, "got")
    capsys.readouterr()


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(offset=st.floats(1e-5, 1.0), entry=st.integers(0, 2))
def test_any_wrong_vector_prints_differently_from_the_expected_one(offset, entry, capsys):
    def off(q):
        p = fk(q)
        p[entry] += offset
        return p

    result = checks.check_forward_kinematics(off)
    assert not result and printed(result, "expected") != printed(result, "got")
    capsys.readouterr()


# -- (f) a column or a row where a vector is expected ---------------------------------------------
@pytest.mark.filterwarnings("ignore::PendingDeprecationWarning")  # np.matrix, as a student may use it
def test_a_column_vector_is_accepted_where_a_vector_is_expected(capsys):
    import sympy

    assert checks.check_forward_kinematics(lambda q: sympy.Matrix(fk(q)))  # (3, 1)
    assert checks.check_forward_kinematics(lambda q: np.matrix(fk(q)).T)  # (3, 1)
    assert checks.check_forward_kinematics(lambda q: np.matrix(fk(q)))  # (1, 3)
    assert checks.check_torque(lambda q, goal: torque_attractive(q, goal).reshape(3, 1))
    assert checks.check_segment_distance(lambda p, a, b: [segment(p, a, b)])  # one entry for a number
    capsys.readouterr()


def test_a_wrongly_arranged_answer_is_told_its_shape(capsys):
    nine = checks.check_jacobian(lambda q: jacobian3(q).ravel())
    assert not nine and "(9,)" in nine.hint and "np.reshape" in nine.hint
    six = checks.check_forward_kinematics(lambda q: np.tile(fk(q), (2, 1)))
    assert not six and "(2, 3)" in six.hint
    capsys.readouterr()


def test_public_functions_are_documented():
    from numpydoc.docscrape import FunctionDoc

    for name in checks.__all__:
        obj = getattr(checks, name)
        if callable(obj) and name.startswith("check_"):
            doc = FunctionDoc(obj)
            documented = {p.name for p in doc["Parameters"]}
            import inspect

            assert set(inspect.signature(obj).parameters) <= documented, name
