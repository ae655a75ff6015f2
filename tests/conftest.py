"""Shared fixtures: the report's three plans, computed once per test session (~0.2 s each)."""

from __future__ import annotations

import pytest

from scara_course import seed_free, seed_obstacles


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
