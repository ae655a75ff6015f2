"""Skip a test module whose optional dependency is missing, without importing that dependency.

Every pytest-xdist worker collects every module, so a module-level ``pytest.importorskip("nbgrader")``
imports nbgrader (1.3 s of CPU) in each worker, also in those that never run the module's tests.
:func:`require` asks only whether the package can be found; the tests import it when they run.
"""

from __future__ import annotations

import importlib.util

import pytest


def require(name: str, reason: str | None = None) -> None:
    """Skip the calling module unless ``name`` (a module, dotted or not) is installed."""
    try:
        found = importlib.util.find_spec(name) is not None
    except ModuleNotFoundError:  # a dotted name whose parent package is missing
        found = False
    if not found:
        pytest.skip(reason or f"could not import {name!r}", allow_module_level=True)
