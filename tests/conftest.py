"""Shared fixtures: the report's three plans (computed once per session) and a figure-leak guard."""

from __future__ import annotations

import os

import matplotlib.pyplot as plt
import pytest

from scara_course import seed_free, seed_obstacles


def pytest_configure(config):
    """A grading secret for the test run (the hidden tests draw their inputs from it), unless one is set.

    Set in the environment, so that nbval's kernels (started by this process) see it too.
    """
    os.environ.setdefault("SCARA_COURSE_GRADING_SECRET", "scara-course test suite: not a real secret")


@pytest.fixture(scope="session")
def free_plan():
    """The report's obstacle-free run (section 4.1)."""
    return seed_free().plan()


@pytest.fixture(scope="session")
def obstacle_plan():
    """The report's run among the three obstacles of Table 4 (section 4.2), origins only."""
    return seed_obstacles().plan()


@pytest.fixture(scope="session")
def links_plan():
    """The same scenario with floating repulsive control points on the body."""
    return seed_obstacles().plan(control_points="links")


@pytest.fixture
def no_figure_leak(monkeypatch):
    """Agg for anything the test starts; every pyplot figure the test opens, it must close."""
    monkeypatch.setenv("MPLBACKEND", "Agg")
    before = set(plt.get_fignums())
    yield
    leaked = set(plt.get_fignums()) - before
    plt.close("all")
    assert not leaked, f"figures left open: {sorted(leaked)}"


@pytest.fixture(scope="session", autouse=True)
def _student_answers_in_tmp(tmp_path_factory):
    """A check that passes saves the answer in my_scara.py: in a temporary directory, not the repo."""
    old = os.environ.get("SCARA_COURSE_STUDENT_DIR")
    os.environ["SCARA_COURSE_STUDENT_DIR"] = str(tmp_path_factory.mktemp("student"))
    yield
    if old is None:
        os.environ.pop("SCARA_COURSE_STUDENT_DIR", None)
    else:
        os.environ["SCARA_COURSE_STUDENT_DIR"] = old
