"""The exercise checks: right answers pass, known mistakes get their hint, nothing ever raises."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
import reference_answers as ref
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import scara_course as sc
import scara_course.planning.navigation
from scara_course import checks
from scara_course.arm.geometry import SEGMENTS
from scara_course.course.checks import _harness, _refusals, values
from scara_course.planning import fields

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
@pytest.mark.parametrize(
    "bad",
    [
        lambda *a: None,
        lambda *a: "forty-two",
        lambda *a: np.full(7, 1.0),
        lambda *a: [math.nan] * 3,
        lambda *a: 1 / 0,
        lambda *a: {"x": 1},
    ],
    ids=["None", "string", "shape", "nan", "raises", "dict"],
)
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
@given(
    value=st.one_of(
        st.none(),
        st.text(max_size=5),
        st.floats(),
        st.integers(),
        st.lists(st.floats(allow_nan=True), max_size=6),
        st.booleans(),
    )
)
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
    return ref.jacobian2(q) @ attractive(ref.elbow_position(q), ref.elbow_position(goal), 3.0) + jacobian3(
        q
    ) @ attractive(fk(q), fk(goal), 2.5)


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
    assert not nearest and "np.argmin" in nearest.hint
    assert checks.check_value("nearest_obstacle_body", 1)
    assert checks.check_value("quill_clearance_b2", sc.seed_obstacles().plan().clearance["body"][1])
    assert checks.check_value("rank_singular", 2) and not checks.check_value("rank_singular", 3)
    assert checks.check_value("reach_outer", np.float32(1.0)) and checks.check_value("reach_inner", 0)
    text = checks.check_value("reach_outer", "1.0")
    assert not text and "one number" in text.message
    unknown = checks.check_value("no_such_question", 1.0)
    assert not unknown and "free_steps" in unknown.message
    capsys.readouterr()


def test_answers_have_questions():
    for name, answer in values._ANSWERS.items():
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
    low, high = (
        checks.check_value("reach_outer", expected * factor),
        checks.check_value("reach_outer", expected / factor),
    )
    assert not low and not high
    assert without_got(low, expected * factor) == without_got(high, expected / factor)
    for result in (low, high):
        text = result.message.lower()
        assert "not within tolerance" in text and result.hint == values._ANSWERS["reach_outer"].concept
        assert "%" not in text and "large" not in text and "small" not in text and "off by" not in text
        assert _harness._fmt(float(expected)) not in result.message.split("got:")[0]
    capsys.readouterr()


def test_check_value_explorer_answers(capsys):
    """The numbers notebook 09 asks to read off the explorer, against the explorer itself and closed forms.

    Nothing here asks the questions' own ``compute``: eta's answer is the slider's notch where the
    explorer's min body clearance first drops below 0.15 m (found notch by notch once: 10^-1.95,
    and the notch above it, 10^-1.90, still clears it; both re-measured here on the explorer), and
    the goal's influence radius comes from the DH formulas of O2 and O3 written out by hand.
    """
    from scara_course.views.widgets import obstacle_explorer

    explorer = obstacle_explorer(figsize=(2, 1), dpi=20)
    explorer.obstacle_sliders[1][2].value = 0.05
    assert checks.check_value("explorer_b2_low_steps", explorer.plan.iterations)
    above, below = 10**-1.90, 10**-1.95  # two neighbouring notches of the log slider (step 0.05)
    with explorer.hold_updates():
        explorer.obstacle_sliders[1][2].value = float(OBSTACLES[1, 2])
        explorer.control_points.value = "links"
        explorer.eta.value = above
    assert explorer.plan.min_body_clearance >= 0.15
    explorer.eta.value = below
    assert explorer.plan.min_body_clearance < 0.15
    for notch in (above, below):  # reading either side of the crossing is right
        assert checks.check_value("explorer_eta_links_15cm", notch)
    for far in (10**-2.05, 10**-1.75):  # two notches further either way is not
        assert not checks.check_value("explorer_eta_links_15cm", far)
    goal = sc.seed_obstacles().goal
    goal_points = [ref.elbow_position(goal), ref.forward_kinematics(goal)]  # O2 and O3, no scara_course inside
    radius = min(float(np.linalg.norm(o - b)) for o in goal_points for b in OBSTACLES)
    assert 0.2 < radius < 0.21 + 0.005  # the report's rho0 = 0.2 leaves the goal outside, one notch more not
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
@pytest.mark.parametrize(
    "answer",
    [
        lambda q: fk(q).astype(complex),
        lambda q: fk(q) + 1e-3j,
        lambda q: [complex(x, 1.0) for x in fk(q)],
        lambda q: [__import__("sympy").I, 0, 0],
    ],
    ids=["complex-dtype", "imaginary-part", "python-complex", "sympy-I"],
)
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


@pytest.mark.parametrize(
    "value",
    [
        ArrayRaises(),
        [FloatRaises()] * 3,
        [__import__("sympy").Symbol("x"), 0, 0],
    ],
    ids=["__array__-raises", "__float__-raises", "sympy-symbol"],
)
def test_an_answer_that_cannot_be_converted_is_reported_not_raised(value, capsys):
    result = checks.check_forward_kinematics(lambda q: value)
    symbolic = isinstance(value, list) and hasattr(value[0], "free_symbols")  # a SymPy symbol left in (03 ex. 4)
    reason = "still contains the symbols x: substitute numbers" if symbolic else "could not be read as numbers"
    assert not result and result.status == "wrong" and reason in result.hint
    capsys.readouterr()


# -- (e) expected and got never print alike -----------------------------------------------------
def printed(result, key):
    return next(
        line.split(":", 1)[1].strip() for line in result.message.splitlines() if line.strip().startswith(key + ":")
    )


@pytest.mark.parametrize(
    "answer",
    [step_uphill, step_unnormalised, lambda q, tau, alpha: np.asarray(q) + 1e-5],
    ids=["uphill", "unnormalised", "tiny-offset"],
)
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


def test_every_public_check_is_exported_once_from_its_module():
    """One __all__ per module, the package's assembled from them: nothing public is left out."""
    import importlib
    import pkgutil

    found = {}
    for info in pkgutil.iter_modules(checks.__path__):
        module = importlib.import_module(f"{checks.__name__}.{info.name}")
        defined = {
            name
            for name, obj in vars(module).items()
            if not name.startswith("_") and getattr(obj, "__module__", None) == module.__name__
        }
        if info.name.startswith("_"):
            assert not {n for n in defined if n.startswith("check_")}, info.name  # no check in a private module
        else:
            assert defined <= set(module.__all__) | {"annotations"}, (info.name, defined - set(module.__all__))
        for name in module.__all__:
            assert name not in found, (name, found.get(name), info.name)  # one home per name
            found[name] = info.name
            assert getattr(checks, name) is getattr(module, name)
    assert sorted(found) == checks.__all__
    checks_defined = {n for n in found if n.startswith("check_")}
    assert (
        len(checks_defined) == 21
        and {"check_wave", "check_descend", "check_goal_in_influence", "check_rho0_limit", "check_goal_aware_force"}
        <= checks_defined
    )


def test_each_checks_docstring_states_its_questions_refusals():
    """The Notes are written in the docstrings (nothing rewrites __doc__) and equal the registry's.

    Read as text, they name every function the question refuses and no other: a set several
    questions refuse is named in the Notes and listed once, in the package's docstring.
    """
    import re
    import textwrap

    from scara_course.course._guard import _label

    asking = {name for name in checks.__all__ if name.startswith("check_")} - {"check_value"}
    assert set(_refusals.CHECKS) == asking
    section = checks.__doc__.split("What several checks refuse\n--------------------------\n")[1].split("\n\n")[0]
    listed = dict(re.findall(r"^\* (.+?): (.+?)\.$", re.sub(r"\n  ", " ", section), flags=re.M))
    assert set(listed) == set(_refusals.GROUPS)
    stated_by = {}
    for name, exercise in _refusals.CHECKS.items():
        text = textwrap.fill(_refusals.notes(name), 96, initial_indent="    ", subsequent_indent="    ")
        doc = getattr(checks, name).__doc__
        assert doc.rstrip().endswith("    Notes\n    -----\n" + text), f"{name}'s Notes should read:\n{text}"
        assert doc.count("Notes") == 1, name
        notes = " ".join(doc.split("    Notes\n    -----\n")[1].split())
        same = re.fullmatch(r"Refuses and allows what :func:`(\w+)` refuses and allows \(the same question\)\.", notes)
        if same:  # an earlier check's question, asked again
            assert _refusals.CHECKS[same[1]] == exercise and same[1] in stated_by, name
            stated_by[name] = stated_by[same[1]]
            continue
        refused = notes.removeprefix("Refuses (while the answer runs): ").split(". Allows: ")[0]
        sets, _, rest = refused.rpartition(" (as :mod:`scara_course.checks` lists them)")
        named = [listed[group] for group in re.split(r", | and ", sets)] if sets else []
        stated = {label for labels in named for label in labels.split(", ")} | set(rest.strip(", ").split(", ")) - {""}
        assert stated == {_label(d) for d in _refusals._QUESTIONS[exercise].refuses}, name
        stated_by[name] = stated
    assert "Refuses" not in checks.check_value.__doc__


def test_old_module_paths_are_the_new_modules():
    """The notebooks' names work unchanged and quietly; the private old paths warn."""
    import importlib
    import subprocess
    import sys

    import scara_course.checks as old_checks
    import scara_course.student as old_student
    from scara_course.checks import check_torque
    from scara_course.course import checks as new_checks
    from scara_course.course import student as new_student

    assert old_checks is new_checks and old_student is new_student and check_torque is new_checks.check_torque
    assert old_student.checks is new_checks and importlib.import_module("scara_course.checks") is new_checks
    code = (
        "import warnings; warnings.simplefilter('error')\n"
        "import scara_course.checks, scara_course.student\n"
        "from scara_course import checks, student\n"
        "from scara_course.checks import check_value, TRAP_START\n"
        "try:\n    import scara_course._guard\nexcept DeprecationWarning as w:\n    print(w)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert "scara_course._guard moved to scara_course.course._guard" in out


# -- the library is not the student's answer (scara_course.course._guard) ------------------------------
OTHER = sc.Scara(a1=0.7, a2=0.4, d1=0.5)
LIBRARY_ANSWERS = [  # (check, the library as the answer, extra, the name the check must say)
    (checks.check_forward_kinematics, ARM.end_effector, {}, "scara_course.Scara.end_effector"),
    (
        checks.check_forward_kinematics,
        lambda q: sc.Scara(a1=0.5, a2=0.5, d1=0.3).end_effector(q),
        {},
        "scara_course.Scara.end_effector",
    ),
    (checks.check_forward_kinematics, lambda q: ARM.origins(q)[3], {}, "scara_course.Scara.origins"),
    (checks.check_forward_kinematics, lambda q: ARM.body_points(q)[4], {}, "scara_course.Scara.body_points"),
    (checks.check_forward_kinematics, OTHER.end_effector, {"arm": OTHER}, "scara_course.Scara.end_effector"),
    (checks.check_inverse_kinematics, ARM.ik, {}, "scara_course.Scara.ik"),
    (checks.check_inverse_kinematics, lambda p, elbow: sc.Scara().ik(p, elbow=elbow), {}, "scara_course.Scara.ik"),
    (checks.check_jacobian, lambda q: ARM.jacobian(q, 3), {}, "scara_course.Scara.jacobian"),
    (checks.check_jacobian, lambda q: ARM.jacobian(q, 2), {"origin": 2}, "scara_course.Scara.jacobian"),
    (
        checks.check_jacobian,
        lambda q: ARM.link_point_jacobian(q, "quill", 1.0),
        {},
        "scara_course.Scara.link_point_jacobian",
    ),
    (checks.check_cycloidal, sc.motion.trajectory.cycloidal, {}, "scara_course.motion.trajectory.cycloidal"),
    (checks.check_attractive_force, fields.attractive_force, {}, "scara_course.planning.fields.attractive_force"),
    (
        checks.check_attractive_force,
        lambda o, g, z: -z * (fields.attractive_potential(o, g, 2.0) * 0 + (o - g)) * 1,
        {},
        "scara_course.planning.fields.attractive_potential",
    ),
    (
        checks.check_repulsive_force,
        lambda o, b, eta, rho0: fields.repulsive_force(o, [b], eta, rho0),
        {},
        "scara_course.planning.fields.repulsive_force",
    ),
    (checks.check_torque, lambda q, goal: fields.torque(q, goal, []), {}, "scara_course.planning.fields.torque"),
    (checks.check_torque, fields.torque, {"obstacles": OBSTACLES}, "scara_course.planning.fields.torque"),
    (
        checks.check_torque,
        lambda q, goal, obstacles: fields.make_field(goal, obstacles).torque(q),
        {"obstacles": OBSTACLES},
        "scara_course.planning.fields.Field.torque",
    ),
    (
        checks.check_descent_step,
        lambda q, tau, alpha: sc.plan(q, q + tau, alpha=alpha, max_iters=1).path[1],
        {},
        "scara_course.planning.planner.plan",
    ),
    (
        checks.check_segment_distance,
        lambda p, a, b: float(np.linalg.norm(p - sc.arm.geometry.closest_on_segment(p, a, b)[1])),
        {},
        "scara_course.arm.geometry.closest_on_segment",
    ),
    (
        checks.check_segment_distance,
        lambda p, a, b: float(sc.arm.geometry.body_distances([a, b], [p]).min()),
        {},
        "scara_course.arm.geometry.body_distances",
    ),
    (
        checks.check_plan_path,
        lambda start, goal, obstacles=(), alpha=1e-3, eps=None, max_iters=20_000: (
            sc.plan(start, goal, obstacles, alpha=alpha, eps=eps, max_iters=max_iters).path
        ),
        {},
        "scara_course.planning.planner.plan",
    ),
    # notebooks 10 and 11
    (
        checks.check_wave,
        lambda free, goal: sc.planning.navigation.wave(free, goal),
        {},
        "scara_course.planning.navigation.wave",
    ),
    (
        checks.check_descend,
        lambda steps, start: (sc.planning.navigation.wave(steps >= 0, start), [start])[1],
        {},
        "scara_course.planning.navigation.wave",
    ),
    (
        checks.check_goal_in_influence,
        lambda goal, obstacles, rho0: bool(
            sc.planning.planner.goal_influence(fields.make_field(goal, obstacles, rho0=rho0))
        ),
        {},
        "scara_course.planning.planner.goal_influence",
    ),
    (
        checks.check_rho0_limit,
        lambda goal, obstacles: 0.2 if sc.planning.planner.goal_influence(fields.make_field(goal, obstacles)) else 1.0,
        {},
        "scara_course.planning.planner.goal_influence",
    ),
    (
        checks.check_goal_aware_force,
        lambda o, o_goal, b, eta, rho0, n: fields._goal_aware_force(o, o_goal, b[None], eta, rho0, n),
        {},
        "scara_course.planning.fields._goal_aware_force",
    ),
    (
        checks.check_goal_aware_force,
        lambda o, o_goal, b, eta, rho0, n: np.array(
            sc.arm._generated.goal_aware_force_scalar(*(o - b), *(o - o_goal), eta, rho0, n)
        ),
        {},
        "scara_course.arm._generated.goal_aware_force_scalar",
    ),
    (
        checks.check_cycloid_segment_time,
        lambda dq, v, a: sc.motion.timing.cycloid_timing(np.array([np.zeros(3), dq]), v, a).duration,
        {},
        "scara_course.motion.timing.cycloid_timing",
    ),
    (
        checks.check_cycloid_duration,
        lambda w, v, a: sc.motion.timing.cycloid_timing(np.asarray(w, dtype=float), v, a).duration,
        {},
        "scara_course.motion.timing.cycloid_timing",
    ),
    (
        checks.check_holding_force,
        lambda p: sc.Scara(link_parameters=p).gravity([0.0, 0.0, 0.0])[2],
        {},
        "scara_course.Scara.gravity",
    ),
]


@pytest.mark.parametrize(
    ("check", "answer", "extra", "name"),
    LIBRARY_ANSWERS,
    ids=[f"{c.__name__}-{n.rsplit('.', 1)[1]}-{k}" for k, (c, _, _, n) in enumerate(LIBRARY_ANSWERS)],
)
def test_the_library_as_the_answer_is_refused_by_name(check, answer, extra, name, capsys):
    result = check(answer, **extra)
    assert not result and result.status == "calls the library" and result.passed == 0
    assert f"your answer calls {name}: " in result.hint and "yourself" in result.hint
    assert name in capsys.readouterr().out


def test_every_check_refuses_the_library_function_itself():
    covered = {check for check, *_ in LIBRARY_ANSWERS}
    assert covered == {getattr(checks, name) for name in checks.__all__ if name.startswith("check_")} - {
        checks.check_value,
        checks.check_link_point_jacobian,
        checks.check_computed_torque,  # its answer takes M and h: no library function has that signature
    }
    for link in ("link1", "quill"):
        result = checks.check_link_point_jacobian(
            lambda q, s, link=link: ARM.link_point_jacobian(q, link, s), link=link
        )
        assert result.status == "calls the library" and "scara_course.Scara.link_point_jacobian" in result.hint


# the guard looks up the refused functions of a module not yet imported when the module appears
IMPORTED_LATE = """
import sys

import numpy as np

import scara_course as sc
from scara_course import checks


def honest(q):
    t1, t2, d3 = q
    return np.array([0.5 * np.cos(t1) + 0.5 * np.cos(t1 + t2), 0.5 * np.sin(t1) + 0.5 * np.sin(t1 + t2), 0.3 - d3])


def symbolic_inside(q):  # imports SymPy's derivation inside the answer, then calls it
    from scara_course.arm import symbolic

    values = {symbolic.theta1: q[0], symbolic.theta2: q[1], symbolic.d3: q[2]}
    return np.array(symbolic.origin(3).subs(values).evalf(), dtype=float).ravel()


passed = bool(checks.check_forward_kinematics(honest))
print("honest", passed, "sympy" in sys.modules)
# one call, so that the module is imported and called inside the same run of the guard
from scara_course.course import _guard
from scara_course.course.checks import _refusals

try:
    _guard.call_answer(_refusals._QUESTIONS["forward_kinematics"], symbolic_inside, np.zeros(3))
except sc.LibraryAnswerError as error:
    print("one call refused |", error)
result = checks.check_forward_kinematics(symbolic_inside)
print("late", result.status, "|", result.hint)
"""


def test_a_module_imported_inside_the_answer_is_still_refused_and_nothing_is_imported_before():
    """In a fresh process: a check imports nothing for the guard (no SymPy for an honest answer), and an
    answer that imports the symbolic module itself and calls it is refused by name all the same."""
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-c", IMPORTED_LATE], capture_output=True, text=True, check=True).stdout
    assert "honest True False" in out  # passed, and sympy never imported
    assert "one call refused | your answer calls scara_course.arm.symbolic.origin: " in out, out
    assert "late calls the library | your answer calls scara_course.arm.symbolic.origin: " in out, out


def test_a_module_the_guard_imports_late_defines_every_function_it_refuses():
    """The late lookup goes by the module a call runs in: each refused name of a module that
    ``import scara_course`` does not import must be defined in the module it names."""
    import importlib
    import inspect
    import subprocess
    import sys

    code = "import sys, scara_course, scara_course.checks; print(' '.join(sorted(sys.modules)))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    loaded = set(done.stdout.split())
    late = [d for q in _refusals._QUESTIONS.values() for d in q.refuses if d.partition(":")[0] not in loaded]
    assert any(d.startswith("scara_course.arm.symbolic:") for d in late)  # what the late lookup is for
    for dotted in late:
        module = importlib.import_module(dotted.partition(":")[0])
        function = inspect.unwrap(sc.course._guard._resolve(dotted))
        assert function.__code__.co_filename == module.__file__, dotted


def test_an_alias_or_a_partial_of_the_library_is_still_the_library():
    import functools

    from scara_course.planning.fields import torque as my_torque  # bound under another name before the check

    assert checks.check_torque(my_torque, obstacles=OBSTACLES).status == "calls the library"
    partial = functools.partial(ARM.jacobian, i=3)
    assert "Scara.jacobian" in checks.check_jacobian(partial).hint
    vectorised = checks.check_forward_kinematics(lambda q: np.apply_along_axis(ARM.end_effector, 0, q))
    assert "Scara.end_effector" in vectorised.hint


def test_the_private_generated_kinematics_are_refused_too():
    from scara_course.arm import _generated as gen

    result = checks.check_forward_kinematics(lambda q: gen.origins_array(*q, 0.5, 0.5, 0.3)[3])
    assert "scara_course.arm._generated.origins_array" in result.hint
    result = checks.check_jacobian(lambda q: gen.jacobian_3_array(*q, 0.5, 0.5, 0.3))
    assert "scara_course.arm._generated.jacobian_3_array" in result.hint

    def torque(q, goal, obstacles):  # the generated J^T F with the library's own forces
        o = ARM.origins(q)
        forces = [fields.attractive_force(o[i], ARM.origins(goal)[i], z) for i, z in ((2, 3.0), (3, 2.5))]
        return np.array(gen.origins_torque_scalar(*q, 0.5, 0.5, 0.3, *forces[0], *forces[1]))

    assert "origins_torque_scalar" in checks.check_torque(torque, obstacles=OBSTACLES).hint


def test_an_answer_that_catches_the_refusal_or_removes_the_guard_is_still_refused():
    import sys

    def catches(q, goal):
        try:
            return fields.torque(q, goal)
        except Exception:
            return torque_attractive(q, goal)

    def switches_off(q, goal):
        sys.setprofile(None)
        return fields.torque(q, goal)

    assert "scara_course.planning.fields.torque" in checks.check_torque(catches).hint
    assert "switched off" in checks.check_torque(switches_off).hint
    assert sys.getprofile() is None  # and the check put back what was there before


def test_what_a_question_allows_is_allowed(capsys):
    """The torque question allows the arm's origins and Jacobians and the library's forces."""

    def torque(q, goal, obstacles):
        here, there = ARM.origins(q), ARM.origins(goal)
        tau = np.zeros(3)
        for i, zeta in ((2, 3.0), (3, 2.5)):
            force = fields.attractive_force(here[i], there[i], zeta) + fields.repulsive_force(
                here[i], obstacles, 0.5, 0.2
            )
            tau += ARM.jacobian(q, i).T @ force
        return tau

    assert checks.check_torque(torque, obstacles=OBSTACLES)
    assert checks.check_inverse_kinematics(lambda p, elbow: sc.arm.kinematics.wrap_angle(ik(p, elbow)))
    for question in _refusals._QUESTIONS.values():
        refused = question.codes()
        assert len(refused) == len(set(map(sc.course._guard._code, question.refuses))), question.exercise  # all resolve
        for dotted in question.allows:
            assert sc.course._guard._code(dotted) not in refused, (question.exercise, dotted)
    capsys.readouterr()


def test_the_library_calling_itself_is_never_refused():
    """Scara.end_effector calls Scara.origins; fields.torque calls the Jacobians: allowed inside."""

    def ik_checked_by_fk(p, elbow):  # the IK question allows FK; end_effector calls origins internally
        q = ik(p, elbow)
        assert np.allclose(ARM.end_effector(q), p)
        return q

    assert checks.check_inverse_kinematics(ik_checked_by_fk)


def test_outside_a_check_nothing_is_refused():
    import sys

    before = sys.getprofile()
    checks.check_forward_kinematics(ARM.end_effector)
    assert sys.getprofile() is before and sc.course._guard._RUNNING.get() is None
    assert np.allclose(ARM.end_effector([0.0, 0.0, 0.0]), [1.0, 0.0, 0.3])


def test_a_check_inside_an_answer_guards_its_own_question_only(capsys):
    """student.function inside an answer runs another check; the outer question holds after it."""

    def descent_step(q, tau, alpha):
        checks.check_attractive_force(fields.attractive_force)  # refused in there, not here
        return step(q, tau, alpha)

    assert checks.check_descent_step(descent_step)
    out = capsys.readouterr().out
    assert "your answer calls scara_course.planning.fields.attractive_force" in out


def test_the_value_answers_are_not_public():
    assert not hasattr(checks, "ANSWERS") and "ANSWERS" not in checks.__all__


def test_the_planner_loop_does_not_go_through_the_public_functions():
    """The guard costs nothing outside checks; and plan() calls no public per-step function either."""
    import sys

    watched = {
        fields.torque.__code__,
        fields.Field.torque.__code__,
        sc.Scara.jacobian.__code__,
        sc.Scara.origins.__code__,
        fields.attractive_force.__code__,
        fields.repulsive_force.__code__,
    }
    counts = []
    for max_iters in (10, 2000):
        calls = [0]

        def profile(frame, event, arg, calls=calls):
            if event == "call" and frame.f_code in watched:
                calls[0] += 1

        sys.setprofile(profile)
        try:
            sc.seed_obstacles().plan(max_iters=max_iters, backend="python")
        finally:
            sys.setprofile(None)
        counts.append(calls[0])
    assert counts[0] == counts[1]  # a constant number of setup calls, none per step


# -- every named hint, followed literally, makes the answer pass ---------------------------------------
def _c(x):
    return math.cos(x)


def _s(x):
    return math.sin(x)


def fk_from(x, y, z):
    return lambda q: np.array([x(*q), y(*q), z(*q)])


X3 = lambda t1, t2, d: 0.5 * _c(t1) + 0.5 * _c(t1 + t2)  # noqa: E731
Y3 = lambda t1, t2, d: 0.5 * _s(t1) + 0.5 * _s(t1 + t2)  # noqa: E731
Z3 = lambda t1, t2, d: 0.3 - d  # noqa: E731


def fk_ignoring_arm(q, a1=0.5, a2=0.5, d1=0.3):
    return fk(q)


def fk_degrees(q):
    t1, t2, d = q
    return fk([math.degrees(t1), math.degrees(t2), d])


def ik_atan(p, elbow="down", a1=0.5, a2=0.5, d1=0.3):
    x, y, _ = p
    q = ik(p, elbow, a1, a2, d1)
    q[0] += math.atan(y / x) - math.atan2(y, x)
    return q


def ik_atan2_xy(p, elbow="down", a1=0.5, a2=0.5, d1=0.3):
    x, y, _ = p
    q = ik(p, elbow, a1, a2, d1)
    q[0] += math.atan2(x, y) - math.atan2(y, x)
    return q


def ik_theta2_atan(p, elbow="down", a1=0.5, a2=0.5, d1=0.3):
    q = ik(p, elbow, a1, a2, d1)
    q[1] = math.atan(math.sin(q[1]) / math.cos(q[1]))
    return q


def ik_one_elbow(p, elbow="down", a1=0.5, a2=0.5, d1=0.3):
    return ik(p, "down", a1, a2, d1)


def ik_degrees(p, elbow="down", a1=0.5, a2=0.5, d1=0.3):
    q = ik(p, elbow, a1, a2, d1)
    return np.array([math.degrees(q[0]), math.degrees(q[1]), q[2]])


def ik_stroke_z(p, elbow="down", a1=0.5, a2=0.5, d1=0.3):
    q = ik(p, elbow, a1, a2, d1)
    return np.array([q[0], q[1], p[2]])


def ik_stroke_minus(p, elbow="down", a1=0.5, a2=0.5, d1=0.3):
    q = ik(p, elbow, a1, a2, d1)
    return np.array([q[0], q[1], p[2] - d1])


def ik_unclipped(p, elbow="down", a1=0.5, a2=0.5, d1=0.3):
    x, y, z = p
    c2 = (x * x + y * y - a1 * a1 - a2 * a2) / (2 * a1 * a2)
    s2 = math.sqrt(1 - c2 * c2) * (1 if elbow == "down" else -1)
    return np.array([math.atan2(y, x) - math.atan2(a2 * s2, a1 + a2 * c2), math.atan2(s2, c2), d1 - z])


def ik_ignoring_arm(p, elbow="down", a1=0.5, a2=0.5, d1=0.3):
    return ik(p, elbow)


def j3_stroke_up(q, a1=0.5, a2=0.5):
    j = jacobian3(q, a1, a2)
    j[2, 2] = 1.0
    return j


def j3_link1_only(q, a1=0.5, a2=0.5):
    j = jacobian3(q, a1, a2)
    j[:, 0] = [-a1 * _s(q[0]), a1 * _c(q[0]), 0.0]
    return j


def j3_columns_swapped(q, a1=0.5, a2=0.5):
    return jacobian3(q, a1, a2)[:, [1, 0, 2]]


def j3_ignoring_arm(q, a1=0.5, a2=0.5):
    return jacobian3(q)


def cycloid_with(shape, samples=lambda n: np.linspace(0.0, 1.0, n)):
    def answer(q0, q1, n):
        tau = samples(n)
        return np.asarray(q0) + np.outer(shape(tau), np.asarray(q1) - np.asarray(q0))

    return answer


def right_shape(t):
    return t - np.sin(2 * np.pi * t) / (2 * np.pi)


def rep_with(bracket_power=1, rho_power=2, unit=True, cutoff=True):
    def answer(o, b, eta, rho0):
        offset = np.asarray(o, dtype=float) - np.asarray(b, dtype=float)
        rho = np.linalg.norm(offset)
        if cutoff and rho > rho0:
            return np.zeros(3)
        return eta * (1 / rho - 1 / rho0) ** bracket_power / rho**rho_power * (offset / rho if unit else offset)

    return answer


def torque_with(jacobians=("2", "3"), transpose=True, gains=(3.0, 2.5), repel=(True, True), squared=False, cutoff=True):
    def answer(q, goal, obstacles=()):
        o = {"2": ref.elbow_position(q), "3": fk(q)}
        target = {"2": ref.elbow_position(goal), "3": fk(goal)}
        jac = {"2": ref.jacobian2(q), "3": jacobian3(q)}
        tau = np.zeros(3)
        for k, (origin, through) in enumerate(zip(("2", "3"), jacobians, strict=True)):
            if through is None:
                continue
            force = attractive(o[origin], target[origin], gains[k])
            for b in obstacles if repel[k] else ():
                force = force + rep_with(2 if squared else 1, cutoff=cutoff)(o[origin], b, 0.5, 0.2)
            tau += jac[through].T @ force if transpose else jac[through] @ force
        return tau

    return answer


def step_with(scale):
    return lambda q, tau, alpha: np.asarray(q) + alpha * np.asarray(tau) * scale(np.asarray(tau))


def link2_with(s_factor=lambda s: s, a_moves=True):
    def answer(q, s):
        t1, t2, _ = q
        a = np.array([[-0.5 * _s(t1), 0, 0], [0.5 * _c(t1), 0, 0], [0, 0, 0]]) if a_moves else np.zeros((3, 3))
        b_minus_a = np.array([[-0.5 * _s(t1 + t2)] * 2 + [0], [0.5 * _c(t1 + t2)] * 2 + [0], [0, 0, 0]])
        return a + s_factor(s) * b_minus_a

    return answer


TORQUE_OBSTACLES = {"obstacles": OBSTACLES}


# -- the student run's mistakes (issue 25): each wrong answer as written, and its fix ----------------
def segment_unguarded(p, a, b):  # divides by ||b - a||^2 even when a == b (the quill at d3 = 0)
    p, a, b = (np.asarray(v, dtype=float) for v in (p, a, b))
    d = b - a
    with np.errstate(invalid="ignore"):
        s = np.clip(np.dot(p - a, d) / np.dot(d, d), 0.0, 1.0)
    return float(np.linalg.norm(p - (a + s * d)))


def segment_over_length(p, a, b):  # s = (p - a).(b - a) / ||b - a||: a length, not a fraction
    p, a, b = (np.asarray(v, dtype=float) for v in (p, a, b))
    d = b - a
    if not np.any(d):
        return float(np.linalg.norm(p - a))
    s = min(1.0, max(0.0, np.dot(p - a, d) / np.linalg.norm(d)))
    return float(np.linalg.norm(p - (a + s * d)))


def ik_plain_atan(p, elbow="down", a1=0.5, a2=0.5, d1=0.3):  # the report's tan^-1, as printed, for both angles
    x, y, z = p
    c2 = min(1.0, max(-1.0, (x * x + y * y - a1 * a1 - a2 * a2) / (2 * a1 * a2)))
    s2 = math.sqrt(1 - c2 * c2) * (1 if elbow == "down" else -1)
    return np.array([math.atan(y / x) - math.atan(a2 * s2 / (a1 + a2 * c2)), math.atan(s2 / c2), d1 - z])


def fk_converting(convert, first=True, second=True):
    def answer(q):
        theta1, theta2, d3 = q
        t1, t2 = (convert(theta1) if first else theta1), (convert(theta2) if second else theta2)
        return np.array(
            [0.5 * math.cos(t1) + 0.5 * math.cos(t1 + t2), 0.5 * math.sin(t1) + 0.5 * math.sin(t1 + t2), 0.3 - d3]
        )

    return answer


def torque_looping(which=slice(None), library_sum=False, both=False):
    """05 ex. 2 with the obstacle loop written wrongly: a slice of the obstacles, or the library's sum per obstacle."""

    def answer(q, goal, obstacles):
        o = (ref.elbow_position(q), fk(q))
        target = (ref.elbow_position(goal), fk(goal))
        tau = np.zeros(3)
        for k, jac in enumerate((ref.jacobian2(q), jacobian3(q))):
            force = attractive(o[k], target[k], (3.0, 2.5)[k])
            for b in np.asarray(obstacles)[which]:
                force = force + (
                    fields.repulsive_force(o[k], obstacles, 0.5, 0.2) if library_sum else repulsive(o[k], b, 0.5, 0.2)
                )
            if both:  # the library's sum added to the loop's
                force = force + fields.repulsive_force(o[k], obstacles, 0.5, 0.2)
            tau += jac.T @ force
        return tau

    return answer


def goal_points(goal, every_origin=False):
    """O2 and O3 at the goal from the DH formulas by hand (and O0 = O1, the base, if asked)."""
    points = [ref.elbow_position(goal), fk(goal)]
    return [np.zeros(3), np.zeros(3), *points] if every_origin else points


def influence_with(every_origin=False, every=False):
    def answer(goal, obstacles, rho0):
        inside = [np.linalg.norm(o - b) <= rho0 for o in goal_points(goal, every_origin) for b in obstacles]
        return all(inside) if every else any(inside)

    return answer


def rho0_limit_with(every_origin=False, largest=False):
    def answer(goal, obstacles):
        distances = [np.linalg.norm(o - b) for o in goal_points(goal, every_origin) for b in obstacles]
        return max(distances) if largest else min(distances)

    return answer


def link2_symbolic(substitute=False, lambdified=False):
    """03 ex. 4 with SymPy: the Jacobian of P(s) on link 2, its lengths substituted or not.

    Derived at the answer's first call, not when the module is imported: every test process imports
    this module to collect the tests, and the derivation costs seconds of SymPy.
    """

    @functools.cache
    def derived():
        import sympy as sp

        from scara_course.arm import symbolic as sym

        jac = sym.link_point("link2").jacobian(sym.q)
        if substitute:  # the hint, literally: expr.subs({a1: 0.5, a2: 0.5})
            jac = jac.subs({sym.a1: 0.5, sym.a2: 0.5})
        if lambdified:
            return sp.lambdify((sym.q, sym.s), jac, "numpy")
        return lambda q, s: jac.subs({sym.theta1: q[0], sym.theta2: q[1], sym.d3: q[2], sym.s: s})

    return lambda q, s: derived()(q, s)


# (check, its keywords, the wrong answer, words of its hint, the answer with the hint followed literally)
HINTS = [
    (
        checks.check_forward_kinematics,
        {},
        fk_from(X3, Y3, lambda t1, t2, d: 0.3 + d),
        "z3 = d1 - d3",
        fk_from(X3, Y3, Z3),
    ),
    (
        checks.check_forward_kinematics,
        {},
        fk_from(lambda t1, t2, d: 0.5 * _c(t1) + 0.5 * _c(t2), lambda t1, t2, d: 0.5 * _s(t1) + 0.5 * _s(t2), Z3),
        "theta1 + theta2, not theta2",
        fk_from(X3, Y3, Z3),
    ),
    (
        checks.check_forward_kinematics,
        {},
        fk_from(X3, lambda t1, t2, d: 0.5 * _s(t1) + 0.5 + _s(t1 + t2), Z3),
        "#t03-typo",
        fk_from(X3, Y3, Z3),
    ),
    (checks.check_forward_kinematics, {}, fk_from(Y3, X3, Z3), "yours are swapped", fk_from(X3, Y3, Z3)),
    (
        checks.check_forward_kinematics,
        {},
        lambda q, a1=0.5, a2=0.5, d1=0.3: fk(q, a2, a1, d1),
        "a1 and a2 are swapped",
        lambda q, a1=0.5, a2=0.5, d1=0.3: fk(q, a1, a2, d1),
    ),
    (checks.check_forward_kinematics, {}, fk_degrees, "do not convert them to degrees", fk),
    (checks.check_forward_kinematics, {}, ref.elbow_position, "that is O2", fk),
    (checks.check_forward_kinematics, {}, fk_ignoring_arm, "ignores its a1, a2, d1", fk),
    (checks.check_inverse_kinematics, {}, ik_atan, "use atan2(y, x)", ik),
    (checks.check_inverse_kinematics, {}, ik_atan2_xy, "atan2(y, x), not atan2(x, y)", ik),
    (checks.check_inverse_kinematics, {}, ik_theta2_atan, "theta2 is off by pi", ik),
    (checks.check_inverse_kinematics, {}, ik_one_elbow, "always gives the 'down' branch", ik),
    (checks.check_inverse_kinematics, {}, ik_degrees, "do not convert them to degrees", ik),
    (checks.check_inverse_kinematics, {}, ik_stroke_z, "the report leaves d3 out", ik),
    (checks.check_inverse_kinematics, {}, ik_stroke_minus, "d3 = d1 - z", ik),
    (checks.check_inverse_kinematics, {}, ik_ignoring_arm, "ignores its a1, a2, d1", ik),
    (checks.check_inverse_kinematics, {}, ik_unclipped, "clip it to [-1, 1] before the square root", ik),
    (checks.check_jacobian, {}, j3_stroke_up, "row z, column d3 is -1", jacobian3),
    (
        checks.check_jacobian,
        {},
        lambda q, a1=0.5, a2=0.5: jacobian3(q, a1, a2).T,
        "(use .T)",
        lambda q, a1=0.5, a2=0.5: jacobian3(q, a1, a2).T.T,
    ),
    (checks.check_jacobian, {}, j3_link1_only, "column theta1 has a1 and a2 terms", jacobian3),
    (checks.check_jacobian, {}, j3_columns_swapped, "columns theta1 and theta2 are swapped", jacobian3),
    (checks.check_jacobian, {}, j3_ignoring_arm, "ignores its a1, a2", jacobian3),
    (
        checks.check_jacobian,
        {},
        lambda q: jacobian3(q).ravel(),
        "np.reshape(..., (3, 3))",
        lambda q: np.reshape(jacobian3(q).ravel(), (3, 3)),
    ),
    (
        checks.check_jacobian,
        {},
        lambda q: jacobian3(q).T.ravel(),
        "np.reshape(..., (3, 3)).T",
        lambda q: np.reshape(jacobian3(q).T.ravel(), (3, 3)).T,
    ),
    (
        checks.check_cycloidal,
        {},
        cycloid_with(lambda t: t - np.sin(2 * np.pi * t)),
        "divided by 2 pi",
        cycloid_with(right_shape),
    ),
    (
        checks.check_cycloidal,
        {},
        cycloid_with(lambda t: t + np.sin(2 * np.pi * t) / (2 * np.pi)),
        "sign of the sine term",
        cycloid_with(right_shape),
    ),
    (checks.check_cycloidal, {}, cycloid_with(lambda t: t), "straight line in time", cycloid_with(right_shape)),
    (
        checks.check_cycloidal,
        {},
        cycloid_with(right_shape, lambda n: np.linspace(0, 1, n + 1)[:-1]),
        "np.linspace(0, 1, n)",
        cycloid_with(right_shape, lambda n: np.linspace(0, 1, n)),
    ),
    (
        checks.check_cycloidal,
        {},
        lambda q0, q1, n: ref.cycloidal(q0, q1, n).T,
        "return its transpose, .T",
        lambda q0, q1, n: ref.cycloidal(q0, q1, n).T.T,
    ),
    (
        checks.check_attractive_force,
        {},
        lambda o, g, z: z * (np.asarray(o) - g),
        "#attractive-force-sign",
        lambda o, g, z: -z * (np.asarray(o) - g),
    ),
    (
        checks.check_attractive_force,
        {},
        lambda o, g, z: -(np.asarray(o) - g),
        "zeta is missing",
        lambda o, g, z: -z * (np.asarray(o) - g),
    ),
    (
        checks.check_attractive_force,
        {},
        lambda o, g, z: -0.5 * z * (np.asarray(o) - g),
        "no 1/2",
        lambda o, g, z: -z * (np.asarray(o) - g),
    ),
    (
        checks.check_attractive_force,
        {},
        lambda o, g, z: -(z**2) * (np.asarray(o) - g),
        "zeta appears once",
        lambda o, g, z: -z * (np.asarray(o) - g),
    ),
    (checks.check_repulsive_force, {}, rep_with(bracket_power=2), "#repulsive-force-square", rep_with()),
    (checks.check_repulsive_force, {}, rep_with(rho_power=1), "a factor 1/rho is missing", rep_with()),
    (
        checks.check_repulsive_force,
        {},
        lambda *a: -rep_with()(*a),
        "grad rho = (o - b)/rho points away",
        lambda *a: rep_with()(*a),
    ),
    (checks.check_repulsive_force, {}, rep_with(cutoff=False), "the force is zero", rep_with()),
    (checks.check_repulsive_force, {}, rep_with(unit=False), "a factor 1/rho is missing", rep_with()),
    (checks.check_torque, {}, torque_with(transpose=False), "J^T F, not J F", torque_with()),
    (checks.check_torque, {}, lambda *a: -torque_with()(*a), "yours points uphill", torque_with()),
    (checks.check_torque, {}, torque_with(("2", None)), "only the O2 term", torque_with()),
    (checks.check_torque, {}, torque_with((None, "3")), "only the O3 term", torque_with()),
    (checks.check_torque, {}, torque_with(("3", "2")), "J2 and J3 are swapped", torque_with()),
    (checks.check_torque, {}, torque_with(gains=(2.5, 3.0)), "the gains are swapped", torque_with()),
    (
        checks.check_torque,
        TORQUE_OBSTACLES,
        torque_with(repel=(False, False)),
        "repulsive forces are missing",
        torque_with(),
    ),
    (checks.check_torque, TORQUE_OBSTACLES, torque_with(repel=(False, True)), "push O2 too", torque_with()),
    (checks.check_torque, TORQUE_OBSTACLES, torque_with(repel=(True, False)), "push O3 too", torque_with()),
    (checks.check_torque, TORQUE_OBSTACLES, torque_with(squared=True), "squared the bracket", torque_with()),
    (checks.check_torque, TORQUE_OBSTACLES, torque_with(cutoff=False), "an obstacle's force is zero", torque_with()),
    (
        checks.check_descent_step,
        {},
        step_with(lambda t: -1 / np.linalg.norm(t)),
        "step along +tau",
        step_with(lambda t: 1 / np.linalg.norm(t)),
    ),
    (
        checks.check_descent_step,
        {},
        step_with(lambda t: 1.0),
        "divide tau by its norm, so",
        step_with(lambda t: 1 / np.linalg.norm(t)),
    ),
    (
        checks.check_descent_step,
        {},
        step_with(lambda t: 1 / np.linalg.norm(t) ** 2),
        "not by its square",
        step_with(lambda t: 1 / np.linalg.norm(t)),
    ),
    (
        checks.check_descent_step,
        {},
        step_with(lambda t: 1 / np.abs(t).sum()),
        "not the sum of |tau_i|",
        step_with(lambda t: 1 / np.linalg.norm(t)),
    ),
    (
        checks.check_descent_step,
        {},
        step_with(lambda t: 1 / np.abs(t).max()),
        "not the largest |tau_i|",
        step_with(lambda t: 1 / np.linalg.norm(t)),
    ),
    (
        checks.check_descent_step,
        {},
        lambda q, tau, alpha: alpha * np.asarray(tau) / np.linalg.norm(tau),
        "add it to q",
        lambda q, tau, alpha: q + alpha * np.asarray(tau) / np.linalg.norm(tau),
    ),
    (
        checks.check_descent_step,
        {},
        step_with(lambda t: 2 / np.linalg.norm(t)),
        "its length is not alpha",
        step_with(lambda t: 1 / np.linalg.norm(t)),
    ),
    (checks.check_segment_distance, {}, segment_to_line, "clip s to [0, 1]", segment),
    (
        checks.check_segment_distance,
        {},
        lambda p, a, b: min(np.linalg.norm(p - a), np.linalg.norm(p - b)),
        "foot of the perpendicular",
        segment,
    ),
    (
        checks.check_segment_distance,
        {},
        lambda p, a, b: segment(p, a, b) ** 2,
        "take its square root",
        lambda p, a, b: math.sqrt(segment(p, a, b) ** 2),
    ),
    (
        checks.check_link_point_jacobian,
        {},
        lambda q, s: link2_with()(q, s).T,
        "transposed",
        lambda q, s: link2_with()(q, s).T.T,
    ),
    (checks.check_link_point_jacobian, {}, link2_with(lambda s: 1.0), "s is missing", link2_with()),
    (
        checks.check_link_point_jacobian,
        {},
        lambda q, s: s * link2_with()(q, 1.0),
        "the first end A moves too",
        link2_with(),
    ),
    (
        checks.check_inverse_kinematics,
        {},
        lambda p, elbow="down", a1=0.5, a2=0.5, d1=0.3: ik(p, {"down": "up", "up": "down"}[elbow], a1, a2, d1),
        "wrong elbow",
        ik,
    ),
    (
        checks.check_forward_kinematics,
        {},
        lambda q: -fk(q),
        "the negative of the expected one",
        lambda q: -1 * (-fk(q)),
    ),
    (checks.check_forward_kinematics, {}, lambda q: None, "forget the `return`", fk),
    (checks.check_forward_kinematics, {}, fk(np.zeros(3)), "no parentheses after its name", fk),
    # issue 25, the student run: 01 ex. 1 degrees, 02 ex. 1 atan, 05 ex. 2 the obstacle loop, 08 ex. 1, 03 ex. 4
    (checks.check_forward_kinematics, {}, fk_converting(math.radians), "q is in radians already", fk),
    (checks.check_forward_kinematics, {}, fk_converting(math.radians, second=False), "q is in radians already", fk),
    (
        checks.check_forward_kinematics,
        {},
        fk_converting(math.degrees, first=False),
        "do not convert them to degrees",
        fk,
    ),
    (checks.check_inverse_kinematics, {}, ik_plain_atan, "use atan2 for every angle", ik),
    (
        checks.check_torque,
        TORQUE_OBSTACLES,
        torque_looping(slice(None, -1)),
        "leaves out the last one",
        torque_looping(),
    ),
    (
        checks.check_torque,
        TORQUE_OBSTACLES,
        torque_looping(slice(0, 1)),
        "only the first obstacle repels",
        torque_looping(),
    ),
    (
        checks.check_torque,
        TORQUE_OBSTACLES,
        torque_looping(library_sum=True),
        "call it once, outside any loop",
        torque_looping(slice(0, 0), both=True),
    ),  # no loop over the obstacles: the library's sum, once
    (checks.check_torque, TORQUE_OBSTACLES, torque_looping(both=True), "counted twice", torque_looping()),
    (checks.check_segment_distance, {}, segment_unguarded, "guard the division", segment),
    (checks.check_segment_distance, {}, segment_over_length, "not by the length ||b - a||", segment),
    (
        checks.check_link_point_jacobian,
        {},
        link2_symbolic(),
        "still contains the symbols a1: substitute",
        link2_symbolic(substitute=True),
    ),
    (
        checks.check_link_point_jacobian,
        {},
        link2_symbolic(lambdified=True),
        "still contains the symbols a1: substitute",
        link2_symbolic(substitute=True, lambdified=True),
    ),
    # notebook 10
    (
        checks.check_goal_in_influence,
        {},
        influence_with(every_origin=True),
        "only O2 and O3 are control points",
        influence_with(),
    ),
    (checks.check_goal_in_influence, {}, influence_with(every=True), "not all(...)", influence_with()),
    (
        checks.check_rho0_limit,
        {},
        rho0_limit_with(every_origin=True),
        "only O2 and O3 are control points",
        rho0_limit_with(),
    ),
    (checks.check_rho0_limit, {}, rho0_limit_with(largest=True), "min(...), not the largest", rho0_limit_with()),
]


@pytest.mark.parametrize(
    ("check", "extra", "wrong", "words", "fixed"), HINTS, ids=[f"{h[0].__name__}-{h[3][:24]}" for h in HINTS]
)
def test_a_named_hint_followed_literally_makes_the_answer_pass(check, extra, wrong, words, fixed, capsys):
    before = check(wrong, **extra)
    assert not before and words in before.hint, before.hint
    assert check(fixed, **extra), f"following {before.hint!r} does not make the answer pass"
    capsys.readouterr()


def test_every_hint_a_check_can_give_is_followed_by_a_test(monkeypatch):
    """The hints of every check's mistakes and detectors: each one is in the table above."""
    seen = []

    def record(name, func, cases, shape, mistakes=(), accept=None, same=None, detectors=(), **kw):
        seen.extend(text for text, _ in [*mistakes, *detectors])
        return checks.CheckResult(name, "correct", 0, 0, "")

    for module in (checks.kinematics, checks.links, checks.fields, checks.planner):
        monkeypatch.setattr(module, "_run", record)  # each subject's module calls the harness's _run
    for check, extra, *_ in HINTS:
        check(stub, **extra)
    for link in SEGMENTS:
        checks.check_link_point_jacobian(stub, link=link)
    tested = [words for *_, words, _ in HINTS]
    untested = sorted({text for text in seen if not any(words in text for words in tested)})
    assert not untested, "hints no test follows:\n" + "\n".join(untested)


def test_no_hint_says_one_times(capsys):
    """The issue's three: a forward-difference Jacobian, a step over ||tau||^2, a step with the L1 norm."""

    def forward_difference(q):
        h = 1e-4
        return np.column_stack([(fk(q + h * e) - fk(q)) / h for e in np.eye(3)])

    for result in (
        checks.check_jacobian(forward_difference),
        checks.check_descent_step(step_with(lambda t: 1 / np.linalg.norm(t) ** 2)),
        checks.check_descent_step(step_with(lambda t: 1 / np.abs(t).sum())),
        checks.check_torque(lambda q, goal: 1.0001 * torque_attractive(q, goal)),
    ):
        assert not result and "1 times" not in result.message and result.hint
    assert "% longer than the expected one" in result.hint
    capsys.readouterr()


# -- regressions: the four problems of issue 17 ---------------------------------------------------------
def test_regression_a_torque_without_the_repulsion_on_o2_fails(capsys):
    """It was "correct on all 9 inputs": no input had O2 within rho0 of an obstacle."""
    result = checks.check_torque(torque_with(repel=(False, True)), obstacles=OBSTACLES)
    assert not result and "push O2 too" in result.hint
    capsys.readouterr()


def test_regression_a_transposed_cycloid_is_told_to_transpose_not_to_reshape(capsys):
    """It said "np.reshape it to (2, 3)" for a (3, n) answer; reshaping still fails, .T is the fix."""
    result = checks.check_cycloidal(lambda q0, q1, n: ref.cycloidal(q0, q1, n).T)
    assert not result and "return its transpose, .T" in result.hint and "np.reshape" not in result.hint
    assert checks.check_cycloidal(lambda q0, q1, n: ref.cycloidal(q0, q1, n).T.T)
    capsys.readouterr()


def test_regression_an_answer_calling_an_unfinished_stub_is_not_called_unattempted(capsys):
    def attractive_force(o, o_goal, zeta):
        raise NotImplementedError

    def attractive_torque(q, goal):  # written, but it calls the stub of the exercise before
        f2 = attractive_force(ref.elbow_position(q), ref.elbow_position(goal), 3.0)
        f3 = attractive_force(fk(q), fk(goal), 2.5)
        return ref.jacobian2(q).T @ f2 + jacobian3(q).T @ f3

    result = checks.check_torque(attractive_torque)
    assert not result and result.status == "calls a stub" and "attractive_force" in result.message
    assert "not attempted" not in result.message
    assert checks.check_torque(stub).status == "not attempted"  # the answer's own stub still is
    assert checks.check_forward_kinematics(lambda q: stub(q)).status == "not attempted"  # a lambda around it too
    capsys.readouterr()


# -- value checks: exact counts, and inputs that expose the clip and the wrap -----------------------------
def students_loop(start, goal, obstacles=(), clip=True, wrap=True, alpha=1e-3, max_steps=5000):
    """Notebook 06's exercise 2 written as a student would, with the hand-written step."""
    from scara_course.arm.kinematics import joint_difference

    field = fields.make_field(goal, obstacles)
    q, steps = np.array(start, dtype=float), 0
    while steps < max_steps:
        offset = joint_difference(q, goal) if wrap else q - np.asarray(goal)
        if np.linalg.norm(offset) < 2 * alpha:
            break
        q = step(q, field.torque(q), alpha)
        q = ARM.clip(q) if clip else q
        steps += 1
    return steps


def test_the_loop_question_sees_the_clip_and_the_wrap(capsys):
    start, goal, obstacles = checks.LOOP_START, checks.LOOP_GOAL, checks.LOOP_OBSTACLES
    right = _loop()
    assert checks.check_value("loop_steps_clip_wrap", right)
    assert not checks.check_value("loop_steps_clip_wrap", right + 1)  # a count is exact
    no_clip = checks.check_value("loop_steps_clip_wrap", _loop(clip=False))
    assert not no_clip and "arm.clip" in no_clip.hint
    no_wrap = checks.check_value("loop_steps_clip_wrap", _loop(wrap=False))
    assert not no_wrap and "modulo 2 pi" in no_wrap.hint
    library = sc.plan(start, goal, obstacles, alpha=1e-3, max_iters=5000).iterations
    assert library != right and "projects" in checks.check_value("loop_steps_clip_wrap", library).hint
    capsys.readouterr()


# the two oracles below are computed once per process: the hints' table asks for each of them several times
@functools.cache
def _clearance():
    return sc.seed_obstacles().plan().clearance  # what notebook 08 prints: the origins-only plan's


@functools.cache
def _loop(**kw):
    """The student's loop (above) on the loop question's scenario: its step count."""
    return students_loop(checks.LOOP_START, checks.LOOP_GOAL, checks.LOOP_OBSTACLES, **kw)


# (question, a wrong answer as a student gave it, words of its hint, the answer with the hint followed literally)
VALUE_HINTS = [
    ("loop_steps_clip_wrap", lambda: _loop() + 1, "off by one", lambda: _loop()),  # 06 ex. 2: the start counted
    ("loop_steps_clip_wrap", lambda: _loop() - 1, "off by one", lambda: _loop()),
    (
        "nearest_obstacle_body",
        lambda: 2,
        "numbered from 0 (b1 is 0, b2 is 1, b3 is 2), and obstacle 2",
        lambda: int(np.argmin(_clearance()["body"])),
    ),
    ("nearest_obstacle_body", lambda: 0, "nearest to O3", lambda: int(np.argmin(_clearance()["body"]))),
    ("nearest_obstacle_body", lambda: 3, "numbered from 0", lambda: int(np.argmin(_clearance()["body"]))),
    ("closest_body_clearance", lambda: 4, "divide by 1000", lambda: 4 / 1000),  # "4 mm", as the course says
    (
        "closest_body_clearance",
        lambda: 1000 * _clearance()["body"].min(),
        "divide by 1000",
        lambda: 1000 * _clearance()["body"].min() / 1000,
    ),
    (
        "closest_body_clearance",
        lambda: _clearance()["O3"][1],
        "measure to its segments: clearance['body'].min()",
        lambda: _clearance()["body"].min(),
    ),
    (
        "closest_body_clearance",
        lambda: _clearance()["body"][0],
        "passes closer to another obstacle",
        lambda: _clearance()["body"].min(),
    ),
    ("quill_clearance_b2", lambda: _clearance()["O3"][1], "clearance['body'][1]", lambda: _clearance()["body"][1]),
]


@pytest.mark.parametrize(
    ("name", "wrong", "words", "fixed"), VALUE_HINTS, ids=[f"{row[0]}-{row[2][:20]}" for row in VALUE_HINTS]
)
def test_a_value_hint_followed_literally_makes_the_answer_pass(name, wrong, words, fixed, capsys):
    before = checks.check_value(name, wrong())
    assert not before and words in before.hint, before.hint
    assert checks.check_value(name, fixed()), f"following {before.hint!r} does not make the answer pass"
    capsys.readouterr()


def test_notebook_08s_values_are_right_as_printed_and_the_label_gives_nothing_away(capsys):
    """0.004 m is what notebook 08 prints (4 mm); the question's name and text say neither b2 nor the quill."""
    right = checks.check_value("closest_body_clearance", 0.004)
    assert right and "b2" not in right.message and "quill" not in right.message
    assert not checks.check_value("closest_body_clearance", 0.0045 + 1e-4)  # another millimetre is not
    for hint in (checks.check_value("closest_body_clearance", v).hint for v in (0.05, 0.19, 0.3)):
        assert "O2/O3" not in hint and "O3" not in hint  # above 0.19 is no longer "the clearance of O2/O3"
    capsys.readouterr()


# answers the checks used to accept (issue 25), each now rejected, and what the message says
ONCE_ACCEPTED = [
    (checks.check_segment_distance, segment_unguarded, "a zero-length segment"),  # 08 ex. 1: NaN on the quill
    (checks.check_goal_in_influence, influence_with(every_origin=True), "only O2 and O3"),  # 10 ex. 1: O0/O1
    (checks.check_rho0_limit, rho0_limit_with(every_origin=True), "only O2 and O3"),
]


@pytest.mark.parametrize(("check", "answer", "words"), ONCE_ACCEPTED, ids=[row[2] for row in ONCE_ACCEPTED])
def test_an_answer_once_accepted_is_now_rejected_by_name(check, answer, words, tmp_path, monkeypatch, capsys):
    from scara_course import student

    monkeypatch.setenv(student.ENV, str(tmp_path))
    result = check(answer)
    assert not result and words in result.message
    assert not (tmp_path / "my_scara.py").exists()  # and it is not saved for later notebooks
    capsys.readouterr()


def test_a_check_cell_shows_its_verdict_once_and_a_yes_no_answer_as_words(tmp_path, monkeypatch, capsys):
    """Notebooks 10 and 11: a cell ending with a check printed CheckResult(...) after the message; 1. for True."""
    from IPython.core.formatters import DisplayFormatter

    from scara_course import student

    monkeypatch.setenv(student.ENV, str(tmp_path))  # no earlier answer saved: the message is the verdict alone
    result = checks.check_goal_in_influence(influence_with(every=True))
    printed = capsys.readouterr().out
    assert DisplayFormatter().format(result) == ({}, {})  # IPython shows nothing more than the printed line
    assert printed.count("goal_in_influence:") == 1 and "CheckResult" not in printed
    assert "expected: True" in printed and "got:      False" in printed and "1." not in printed
    with _harness._quietly():
        quiet = checks.check_goal_in_influence(influence_with())
    formats, _ = DisplayFormatter().format(quiet)
    assert quiet and formats == {} and capsys.readouterr().out == quiet.message + "\n"  # not printed: shown once


def test_the_cycloids_hints_speak_of_u_as_notebook_01_does():
    import inspect as inspect_

    source = inspect_.getsource(checks.kinematics.check_cycloidal) + _refusals._QUESTIONS["cycloidal"].advice
    assert "tau" not in source and "u - sin(2 pi u) / (2 pi)" in source


def test_the_free_loop_count_is_exact(capsys):
    scenario = sc.seed_free()
    right = students_loop(scenario.start, scenario.goal)
    assert checks.check_value("free_steps_coarse", right)
    assert not checks.check_value("free_steps_coarse", right + 1)
    capsys.readouterr()


def plan_path(start, goal, obstacles=(), alpha=1e-3, eps=None, max_iters=20_000):
    """Assignment 3's loop, written by hand (the field's torque is allowed)."""
    from scara_course.arm.kinematics import joint_difference

    eps = 2 * alpha if eps is None else eps
    field = fields.make_field(goal, obstacles)
    path = [np.asarray(start, dtype=float)]
    while len(path) <= max_iters and np.linalg.norm(joint_difference(path[-1], goal)) >= eps:
        path.append(ARM.clip(step(path[-1], field.torque(path[-1]), alpha)))
    return np.array(path)


def test_the_planning_loop_check(capsys):
    assert checks.check_plan_path(plan_path)

    def without_clip(start, goal, obstacles=(), alpha=1e-3, eps=None, max_iters=20_000):
        from scara_course.arm.kinematics import joint_difference

        field = fields.make_field(goal, obstacles)
        path = [np.asarray(start, dtype=float)]
        while len(path) <= max_iters and np.linalg.norm(joint_difference(path[-1], goal)) >= eps:
            path.append(step(path[-1], field.torque(path[-1]), alpha))
        return np.array(path)

    result = checks.check_plan_path(without_clip)
    assert not result and result.passed == 2 and "clip after every step" in result.hint

    def without_max_iters(start, goal, obstacles=(), alpha=1e-3, eps=None, max_iters=20_000):
        return plan_path(start, goal, obstacles, alpha, eps, 20_000)

    result = checks.check_plan_path(without_max_iters)
    assert not result and result.passed == 2 and "max_iters + 1 rows" in result.hint
    capsys.readouterr()


# -- hints point to the course's own page on the report -------------------------------------------------
ANCHORS = {
    "the-dh-table",
    "t03-typo",
    "inverse-kinematics-atan2",
    "attractive-force-sign",
    "repulsive-force-square",
    "notation",
    "stopping-rule",
    "three-joints-r-r-p",
    "collision-free-claim",
}


def _hint_texts():
    import inspect as inspect_
    import pathlib as pathlib_

    return "\n".join(
        path.read_text(encoding="utf-8") for path in sorted(pathlib_.Path(inspect_.getfile(checks)).parent.glob("*.py"))
    )


def test_hints_point_to_the_course_page_not_to_a_missing_errata():
    import re
    from pathlib import Path

    source = _hint_texts()
    assert "ERRATA" not in source.replace("_ERRATA", "")
    used = set(re.findall(r"\{_ERRATA\}#([a-z0-9-]+)", source))
    assert used and used <= ANCHORS, used - ANCHORS
    page = Path(__file__).resolve().parents[1] / _harness._ERRATA
    if not page.exists():
        pytest.skip(f"{_harness._ERRATA} is written by the content team; its anchors are checked once it exists")
    slugs = {
        re.sub(r"[^a-z0-9 -]", "", line.lstrip("#").strip().lower()).replace(" ", "-")
        for line in page.read_text().splitlines()
        if line.startswith("#")
    }
    explicit = set(re.findall(r'id="([a-z0-9-]+)"', page.read_text()))
    assert used <= slugs | explicit, f"anchors the page lacks: {sorted(used - slugs - explicit)}"


def test_a_cached_symbolic_answer_is_refused_even_from_the_cache():
    import sympy

    from scara_course.arm import symbolic as sym

    sym.jacobian(3)  # in the cache already: calling it again runs no Python code

    def answer(q):
        expr = sym.substitute(sym.jacobian(3), 0.5, 0.5, 0.3)
        return np.array(sympy.lambdify(tuple(sym.q), expr)(*q), dtype=float)

    result = checks.check_jacobian(answer)
    assert result.status == "calls the library" and "scara_course.arm.symbolic.jacobian" in result.hint
