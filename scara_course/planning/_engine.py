"""The planning core shared by :func:`scara_course.plan` and :func:`scara_course.plan_many`.

The start and goal checks (joint limits, collision, the goal's influence),
the choice of backend, the escape walks and :func:`run`, which drives the descent kernel of
:mod:`scara_course.planning._descent` over a batch of problems. ``planner`` and ``batch`` both build
on this module and it imports neither (private modules import downwards only).
"""

from __future__ import annotations

import time
import warnings

import numpy as np

from .._validation import _caller_stacklevel
from ..arm._generated import body_points_array
from ..arm.geometry import SEGMENT_LABELS, body_clearance_scalar, body_distances
from ..errors import CollisionError, InputValueError
from . import _descent
from .fields import Field
from .plans import Plan
from .settings import DescentSettings

__all__ = ["goal_influence", "run", "validate_collision"]

GROUP = 64  # problems per compiled call: bounds the path buffers (and paces a progress bar)
_STUCK = (_descent.STUCK, _descent.NO_TORQUE)


# -- checks shared with plan_many ------------------------------------------------------------
def validate_collision(field_: Field, q: np.ndarray, name: str, contact: float) -> None:
    """Raise :class:`CollisionError` if the body at q is within ``contact`` of an obstacle.

    Distances are surface distances (:attr:`Field.radii` taken off): with sizes, a body that
    overlaps a sphere (a negative distance) is in collision whatever ``contact`` is.
    """
    if not len(field_.obstacles):
        return
    seg = body_distances(field_.arm._eval(body_points_array, q), field_.obstacles) - field_.radii  # (4, M)
    near = seg.min(axis=0)
    hit = np.flatnonzero(near <= contact)
    if hit.size:
        b = int(hit[np.argmin(near[hit])])
        part = SEGMENT_LABELS[int(seg[:, b].argmin())]
        what = f"at {field_.obstacles[b].tolist()}"
        if field_.sized:
            what += (
                f" (surface distance: obstacle radius {field_.obstacle_radii[b]:g} m, "
                f"link_radius {field_.arm.link_radius:g} m)"
            )
        raise CollisionError(
            f"{name} puts the arm's {part} at {near[b]:.3g} m from obstacle b{b + 1} {what} "
            f"(contact distance {contact:g} m): {name} is in collision"
        )


def goal_influence(field_: Field) -> tuple[str, ...]:
    """Control points that lie inside an obstacle's influence at the goal, with a description."""
    obstacles, rho0, radii = field_.obstacles, field_.rho0, field_.radii
    if not len(obstacles):
        return ()
    found = []
    # goal-aware repulsion vanishes at the goal (with its gradient): O2 and O3 there leave it a minimum
    origins = (
        () if field_.repulsion == "goal-aware" else (("O2", field_.goal_origins[0]), ("O3", field_.goal_origins[1]))
    )
    for label, point in origins:
        dist = np.linalg.norm(point - obstacles, axis=-1) - radii
        for b in np.flatnonzero(dist <= rho0):
            found.append(f"{label} is {dist[b]:.3f} m from b{b + 1} (rho0 = {rho0[b]:g} m)")
    if field_.control_points == "links":
        seg = body_distances(field_.arm._eval(body_points_array, field_.goal), obstacles)[1:] - radii  # moving links
        for b in np.flatnonzero((seg <= rho0).any(axis=0)):
            part = SEGMENT_LABELS[1 + int(seg[:, b].argmin())]
            found.append(f"the {part} is {seg[:, b].min():.3f} m from b{b + 1} (rho0 = {rho0[b]:g} m)")
    return tuple(found)


def _kernel(backend: str, goal_aware: bool = False):
    """(name, descend_many) of a backend: the compiled kernel for "numba" (and "auto" when it can)."""
    if backend in ("auto", "numba"):
        from . import _fast

        if _fast.available():
            try:
                return "numba", _fast.kernel(goal_aware)
            except Exception:
                if backend == "numba":
                    raise
                # "auto" promises a plan: a numba that cannot compile the loop is a numba not there
                warnings.warn(
                    f"{_fast.unavailable_reason()}; planning in pure Python instead",
                    UserWarning,
                    stacklevel=_caller_stacklevel(),
                )
        if backend == "numba":
            raise InputValueError(
                f"backend='numba' needs numba, which is not available here "
                f"({_fast.unavailable_reason()}): pip install 'scara-course[fast]'"
            )
    return "python", _descent.variant(goal_aware)


def _random_walk(field_: Field, q: np.ndarray, descent: DescentSettings, rng: np.random.Generator, steps_left: int):
    """A seeded random walk from q that stays within the limits and out of collision."""
    arm, obstacles, radii = field_.arm, field_.obstacles, field_.radii
    size, contact = descent.walk_size, descent.contact
    walk = []
    for _ in range(min(descent.walk_steps, steps_left)):
        for _attempt in range(20):
            candidate = q + rng.uniform(-size, size, 3)
            if not arm.within_limits(candidate):
                continue
            if len(obstacles) and body_clearance_scalar(candidate, arm.params, obstacles, radii) <= contact:
                continue
            q = candidate
            walk.append(q)
            break
    return walk


def run(fields: list[Field], descent: DescentSettings, starts: list, influences: list, *, progress=None) -> list[Plan]:
    """Descend (and escape) from checked starts; the common core of plan() and plan_many().

    Parameters
    ----------
    fields : list of Field
        One per problem, all with the same arm, gains and control points.
    descent : DescentSettings
    starts : list of ndarray, shape (3,)
    influences : list of tuple of str
        :func:`goal_influence` of each field.
    progress : callable, optional
        Called with the number of problems finished after each group.
    """
    began = time.perf_counter()
    name, many = _kernel(descent.backend, bool(fields) and fields[0].repulsion == "goal-aware")
    compiled = name == "numba"
    max_iters = descent.max_iters
    width = 3 * (max_iters + 1)
    group = GROUP if compiled else 1  # Python: one list buffer, reused
    rows: list = [None] * len(fields)
    outcome: list = [None] * len(fields)
    # one set of path buffers, reused group after group (its pages are faulted in once); each
    # plan gets a copy of its own rows, so no plan keeps the buffers alive
    if compiled:
        buffers = np.empty((min(group, len(fields)), width))
    else:
        buffers = [[0.0] * width]
    for lo in range(0, len(fields), group):
        members = range(lo, min(lo + group, len(fields)))
        count = len(members)
        paths = buffers
        for p, i in enumerate(members):
            paths[p][0], paths[p][1], paths[p][2] = (float(v) for v in starts[i])
        inputs = _descent.kernel_inputs([fields[i] for i in members], descent, compiled)
        ints = (lambda v: np.asarray(v, dtype=np.int64)) if compiled else list
        ks, codes = ints([0] * count), ints([0] * count)
        escapes = [0] * count
        escape_rows: list[list[int]] = [[] for _ in range(count)]
        rngs: list = [None] * count
        which = list(range(count))
        while which:
            many(ints(which), ks, codes, paths, *inputs)
            again = []
            for p in which:
                k = int(ks[p])
                if not (
                    int(codes[p]) in _STUCK and descent.escape and escapes[p] < descent.max_escapes and k < max_iters
                ):
                    continue
                if rngs[p] is None:  # each problem walks with its own generator, seeded as plan() seeds it
                    rngs[p] = np.random.default_rng(descent.seed)
                here = np.array([paths[p][3 * k], paths[p][3 * k + 1], paths[p][3 * k + 2]])
                walk = _random_walk(fields[members[p]], here, descent, rngs[p], max_iters - k)
                escapes[p] += 1
                escape_rows[p].append(k)
                for q in walk:
                    k += 1
                    paths[p][3 * k], paths[p][3 * k + 1], paths[p][3 * k + 2] = q.tolist()
                ks[p] = k
                again.append(p)
            which = again
        for p, i in enumerate(members):
            k = int(ks[p])
            if compiled:
                rows[i] = paths[p, : 3 * (k + 1)].reshape(-1, 3).copy()
            else:
                rows[i] = np.array(paths[p][: 3 * (k + 1)], dtype=float).reshape(-1, 3)
            outcome[i] = (int(codes[p]), escapes[p], tuple(escape_rows[p]))
        if progress is not None:
            progress(count)
    elapsed = (time.perf_counter() - began) / max(len(fields), 1)
    plans = []
    record = {**descent.keywords(), "eps": descent.tolerance}
    for i, field_ in enumerate(fields):
        code, escapes_made, made_at = outcome[i]
        if code == _descent.CONVERGED:
            status = "converged"
        elif code == _descent.MAX_ITERATIONS:
            status = "max_iterations"
        else:
            status = "goal_in_influence" if influences[i] else "local_minimum"
        plans.append(
            Plan(
                path=rows[i],
                status=status,
                field=field_,
                settings={**record, "control_points": field_.control_points},
                elapsed=elapsed,
                goal_in_influence=influences[i],
                backend=name,
                escapes=escapes_made,
                escape_rows=made_at,
            )
        )
    return plans
