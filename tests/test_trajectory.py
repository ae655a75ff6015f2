"""The cycloidal joint-space trajectory of the report's forward-kinematics figure."""

from __future__ import annotations

import math

import numpy as np
import pytest

from scara_course import InputTypeError, InputValueError
from scara_course.motion.trajectory import cycloidal
from scara_course.planning.scenarios import REPORT_GOAL, REPORT_START


def test_ends_exactly_at_both_configurations():
    path = cycloidal(REPORT_START, REPORT_GOAL, 101)
    assert path.shape == (101, 3)
    np.testing.assert_array_equal(path[0], REPORT_START)
    np.testing.assert_allclose(path[-1], REPORT_GOAL, rtol=0, atol=1e-15)


def test_velocity_and_acceleration_follow_the_cycloid_and_vanish_at_the_ends():
    q0, q1 = np.array(REPORT_START), np.array(REPORT_GOAL)
    n = 2001
    path = cycloidal(q0, q1, n)
    tau = np.linspace(0, 1, n)
    velocity = np.gradient(path, tau, axis=0)
    expected = (q1 - q0) * (1 - np.cos(2 * math.pi * tau))[:, None]
    np.testing.assert_allclose(velocity[1:-1], expected[1:-1], rtol=0, atol=1e-5)
    np.testing.assert_array_equal(expected[[0, -1]], 0.0)
    # the first and last steps are O(h^3), far below the mean step (q1 - q0) h
    first, last, mean = path[1] - path[0], path[-1] - path[-2], (q1 - q0) / (n - 1)
    assert np.all(np.abs(first) < 1e-4 * np.abs(mean) + 1e-300)
    assert np.all(np.abs(last) < 1e-4 * np.abs(mean) + 1e-300)
    acceleration = np.gradient(velocity, tau, axis=0)
    np.testing.assert_allclose(acceleration[2], 0.0, atol=0.05 * np.abs(q1 - q0).max())


def test_monotone_and_symmetric_about_the_midpoint():
    q0, q1 = np.array([1.0, -2.0, 0.3]), np.array([-1.0, 2.0, 0.0])
    path = cycloidal(q0, q1, 51)
    steps = np.diff(path, axis=0)
    assert np.all(steps * np.sign(q1 - q0) >= 0)
    np.testing.assert_allclose(path[25], 0.5 * (q0 + q1), rtol=0, atol=1e-15)
    np.testing.assert_allclose(path + path[::-1], np.broadcast_to(q0 + q1, path.shape), rtol=0, atol=1e-14)


def test_standing_still():
    q = [0.3, 0.2, 0.1]
    np.testing.assert_array_equal(cycloidal(q, q, 5), np.tile(q, (5, 1)))


@pytest.mark.parametrize(
    ("args", "error", "name"),
    [
        (([0, 0], [0, 0, 0], 5), InputValueError, "q0"),
        (([0, 0, 0], "end", 5), InputTypeError, "q1"),
        (([0, 0, 0], [0, 0, math.nan], 5), InputValueError, "q1"),
        (([0, 0, 0], [1, 1, 0.1], 1), InputValueError, "n"),
        (([0, 0, 0], [1, 1, 0.1], 5.0), InputTypeError, "n"),
        (([[0, 0, 0]], [1, 1, 0.1], 5), InputValueError, "q0"),
    ],
)
def test_bad_arguments_name_themselves(args, error, name):
    with pytest.raises(error, match=rf"^{name}\b"):
        cycloidal(*args)
