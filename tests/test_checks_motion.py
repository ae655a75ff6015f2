"""The motion checks (notebooks 12 and 13): a hand-written answer passes, every mutant fails with its hint,
and the library function that is the answer is refused by name."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from scara_course import checks
from scara_course.motion.timing import cycloid_timing


def segment_time(dq, v_max, a_max):
    d = np.abs(dq)
    return float(np.max(np.maximum(2 * d / v_max, np.sqrt(2 * math.pi * d / a_max))))


def computed_torque(M, h, e, edot, qdd_ref, kp, kd):
    return M @ (qdd_ref + kd * edot + kp * e) + h


SEGMENT_MUTANTS = {
    "velocity limit binds": lambda dq, v, a: float(np.max(np.sqrt(2 * math.pi * np.abs(dq) / a))),
    "acceleration limit binds": lambda dq, v, a: float(np.max(2 * np.abs(dq) / v)),
    "peak velocity is 2 dq / T": lambda dq, v, a: float(
        np.max(np.maximum(np.abs(dq) / v, np.sqrt(2 * math.pi * np.abs(dq) / a)))
    ),
    "peak acceleration is 2 pi dq": lambda dq, v, a: float(
        np.max(np.maximum(2 * np.abs(dq) / v, np.sqrt(np.abs(dq) / a)))
    ),
    "max, not min": lambda dq, v, a: float(
        np.min(np.maximum(2 * np.abs(dq) / v, np.sqrt(2 * math.pi * np.abs(dq) / a)))
    ),
    "": lambda dq, v, a: float(np.max(np.maximum(2 * dq / v, np.sqrt(2 * math.pi * np.abs(dq) / a)))),  # no abs
}
TORQUE_MUTANTS = {
    "add h = C qd + g": lambda M, h, e, ed, qdd, kp, kd: M @ (qdd + kd * ed + kp * e),
    "h is added, not subtracted": lambda M, h, e, ed, qdd, kp, kd: M @ (qdd + kd * ed + kp * e) - h,
    "reference acceleration": lambda M, h, e, ed, qdd, kp, kd: M @ (kd * ed + kp * e) + h,
    "kp multiplies the position error": lambda M, h, e, ed, qdd, kp, kd: M @ (qdd + kp * ed + kd * e) + h,
    "feedback goes through M": lambda M, h, e, ed, qdd, kp, kd: M @ qdd + kd * ed + kp * e + h,
    "do not subtract them": lambda M, h, e, ed, qdd, kp, kd: M @ (qdd - kd * ed - kp * e) + h,
    "not element-wise": lambda M, h, e, ed, qdd, kp, kd: np.diag(M) * (qdd + kd * ed + kp * e) + h,
    " ": lambda M, h, e, ed, qdd, kp, kd: M @ (qdd + kd * ed) + h,  # no kp term: the generic hint
}


def test_hand_written_answers_pass(capsys):
    assert checks.check_cycloid_segment_time(segment_time)
    assert checks.check_computed_torque(computed_torque)


@pytest.mark.parametrize("hint", list(SEGMENT_MUTANTS))
def test_segment_time_mutants_fail_with_their_hint(hint, capsys):
    result = checks.check_cycloid_segment_time(SEGMENT_MUTANTS[hint])
    assert not result
    assert hint in capsys.readouterr().out


@pytest.mark.parametrize("hint", list(TORQUE_MUTANTS))
def test_computed_torque_mutants_fail_with_their_hint(hint, capsys):
    result = checks.check_computed_torque(TORQUE_MUTANTS[hint])
    assert not result
    assert hint.strip() in capsys.readouterr().out


def test_the_library_is_refused_by_name(capsys):
    def via_library(dq, v, a):
        return cycloid_timing(np.array([np.zeros(3), dq]), v, a).duration

    assert not checks.check_cycloid_segment_time(via_library)
    assert "cycloid_timing" in capsys.readouterr().out
    # and the library's value is right: the refusal is not a wrong answer in disguise
    dq = np.array([0.4, -0.2, 0.1])
    assert via_library(dq, np.array([3.0, 4.0, 1.0]), np.array([10.0, 15.0, 5.0])) == pytest.approx(
        segment_time(dq, np.array([3.0, 4.0, 1.0]), np.array([10.0, 15.0, 5.0]))
    )


def cycloid_duration(waypoints, v_max, a_max):
    return sum(segment_time(b - a, v_max, a_max) for a, b in itertools.pairwise(waypoints))


def holding_force(p):
    return -p.m3 * p.g0


@pytest.mark.parametrize(
    ("mutant", "hint"),
    [
        (lambda w, v, a: max(segment_time(w[k + 1] - w[k], v, a) for k in range(len(w) - 1)), "sum, not the longest"),
        (lambda w, v, a: segment_time(w[-1] - w[0], v, a), "K - 1 segments"),
        (lambda w, v, a: cycloid_duration(w, v, a) / (len(w) - 1), ""),
    ],
)
def test_cycloid_duration_mutants_fail_with_their_hint(mutant, hint, capsys):
    assert checks.check_cycloid_duration(cycloid_duration)
    capsys.readouterr()
    assert not checks.check_cycloid_duration(mutant)
    assert hint in capsys.readouterr().out


@pytest.mark.parametrize(
    ("mutant", "hint"),
    [
        (lambda p: p.m3 * p.g0, "along -d3"),
        (lambda p: -(p.m1 + p.m2 + p.m3) * p.g0, "not the links' weight"),
        (lambda p: -p.m3, "m3 times g0"),
        (lambda p: -p.m3 * 9.81, ""),  # g0 differs between the inputs
    ],
)
def test_holding_force_mutants_fail_with_their_hint(mutant, hint, capsys):
    assert checks.check_holding_force(holding_force)
    capsys.readouterr()
    assert not checks.check_holding_force(mutant)
    assert hint in capsys.readouterr().out


def test_holding_force_refuses_the_library_by_name(capsys):
    from scara_course import Scara

    assert not checks.check_holding_force(lambda p: Scara(link_parameters=p).gravity([0.0, 0.0, 0.0])[2])
    assert "gravity" in capsys.readouterr().out
