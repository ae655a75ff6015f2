"""Scores that hold: hidden inputs from the instructor's secret, answers graded in a fresh process."""

from scara_course.course.grading._secret import grading_rng, read_secret

__all__ = ["grading_rng", "read_secret"]
