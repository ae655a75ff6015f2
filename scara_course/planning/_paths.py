"""What every planner beyond the potential field shares: the clearance test, dense paths, checks.

:mod:`scara_course.planning.navigation` (the wavefront) and :mod:`scara_course.planning.sampling` (OMPL) both
return a :class:`~scara_course.Plan` whose path is *dense*: no two consecutive configurations
more than :data:`MAX_STEP` apart in any joint (the revolute joints compared modulo 2 pi), with the
body (the four segments of :meth:`Scara.body_points`) at least ``clearance`` from every obstacle
at every row. This module holds that contract once: the clearance of one configuration or of a
batch, densification, verification and the start/goal checks.
"""

from __future__ import annotations

import math

import numpy as np

from .._validation import validate_configuration, validate_scalar
from ..arm.geometry import body_clearance_scalar, body_distances
from ..arm.kinematics import REVOLUTE, Scara, joint_difference
from ..errors import InputTypeError
from ._engine import validate_collision
from .fields import Field, make_field

__all__ = ["MAX_STEP", "body_clearance", "densify", "prepare"]

MAX_STEP = 0.02  # the contract: the largest change of any joint between two consecutive rows
_DENSIFY_STEP = 0.019  # what densify aims at, so that rounding never pushes a step past MAX_STEP


def body_clearance(arm: Scara, q, obstacles: np.ndarray, radii=0.0) -> np.ndarray:
    """Smallest distance from the body to any obstacle, for configurations already checked.

    The test both planners here keep (the wavefront's grid and OMPL's validity checker).

    Parameters
    ----------
    arm : Scara
    q : ndarray, shape (3,) or (N, 3)
    obstacles : ndarray, shape (M, 3)
        The obstacles' centres.
    radii : float or ndarray, shape (M,)
        Taken off each obstacle's distance: its radius plus the body's (:attr:`Field.radii`),
        so that the result is the surface distance; 0 for points and lines.

    Returns
    -------
    ndarray, shape () or (N,)
        inf without obstacles.
    """
    q = np.asarray(q, dtype=float)
    if not len(obstacles):
        return np.full(q.shape[:-1], math.inf)
    if q.ndim == 1:
        # one configuration (a sampling planner's validity test, thousands of calls): plain floats
        return np.float64(body_clearance_scalar(q, arm.params, obstacles, radii))
    return (body_distances(arm.body_points(q), obstacles) - radii).min(axis=(-2, -1))


def densify(waypoints, max_step: float = _DENSIFY_STEP, *, periodic=None, return_segments: bool = False):
    """Straight joint-space segments between waypoints, cut so that no joint moves more than max_step.

    The periodic joints (default: the revolute ones) take the short way round
    (:func:`joint_difference`) and the result is continuous (unwrapped): row 0 is
    ``waypoints[0]`` exactly and the last row equals the last waypoint modulo 2 pi.

    Parameters
    ----------
    waypoints : ndarray, shape (K, 3)
    max_step : float
    periodic : array_like of bool, shape (3,), optional
        Which joints wrap round; default the revolute ones (a joint limited to less than a
        turn does not: it goes straight, within its limits).
    return_segments : bool
        Also return, for each row, the index k of the segment (waypoint k to k + 1) it lies on.

    Returns
    -------
    path : ndarray, shape (L, 3), L >= K
    segments : ndarray of int, shape (L,)
        Only with ``return_segments``; row 0 belongs to segment 0.
    """
    waypoints = np.asarray(waypoints, dtype=float)
    periodic = REVOLUTE if periodic is None else np.asarray(periodic, dtype=bool)
    raw = waypoints[1:] - waypoints[:-1]
    steps = np.where(periodic, joint_difference(waypoints[1:], waypoints[:-1]), raw)  # (K - 1, 3)
    counts = np.maximum(1, np.ceil(np.abs(steps).max(axis=1, initial=0.0) / max_step)).astype(int)
    rows = [waypoints[:1]]
    position = waypoints[0]
    for step, count in zip(steps, counts, strict=True):
        fractions = np.arange(1, count + 1)[:, None] / count
        rows.append(position + fractions * step)
        position = position + step
    path = np.concatenate(rows)
    # the last row is the goal itself on the prismatic joint, and the goal's angles plus whole turns
    path[-1] = np.where(periodic, path[-1] - joint_difference(path[-1], waypoints[-1]), waypoints[-1])
    if return_segments:
        return path, np.concatenate([[0], np.repeat(np.arange(len(counts)), counts)])
    return path


def prepare(start, goal, obstacles, arm, clearance) -> tuple[np.ndarray, Field, float]:
    """Check a planning problem; return the start, a :class:`Field` (goal, obstacles, arm) and the clearance.

    Raises JointLimitError for a start or goal beyond the limits and CollisionError for one whose
    body is within ``clearance`` of an obstacle (such a problem has no path, whatever the planner).
    """
    if arm is not None and not isinstance(arm, Scara):
        raise InputTypeError(f"arm must be a scara_course.Scara, got {type(arm).__name__}")
    field_ = make_field(goal, obstacles, arm=arm)
    clearance = validate_scalar(clearance, "clearance", low=0.0)
    start = validate_configuration(start, "start", allow_batch=False)
    field_.arm.validate_limits(start, "start")
    field_.arm.validate_limits(field_.goal, "goal")
    # strictly inside the clearance is in collision for these planners (the test below is "<")
    contact = math.nextafter(clearance, -math.inf) if clearance > 0 else 0.0
    validate_collision(field_, start, "start", contact)
    validate_collision(field_, field_.goal, "goal", contact)
    return start, field_, clearance
