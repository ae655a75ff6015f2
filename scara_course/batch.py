"""Batched planning: many problems through one descent kernel.

:func:`plan_many` plans a batch of problems that share the arm, the gains and the descent
settings but each have their own start, goal and obstacles (any number of obstacles per
problem). It returns one :class:`~scara_course.Plan` per problem, identical to what
:func:`~scara_course.planner.plan` returns for that problem: same path, bit for bit, same
status and escapes (tested). It is what sweeps over obstacle positions
(:mod:`scara_course.sweeps`) are built on.

The batch is vectorised across problems in the compiled kernel: with the ``fast`` extra,
one call of the numba-compiled :func:`scara_course._descent.descend_many` runs a whole group
of problems (the obstacles of the group packed end to end, one path buffer per problem), so
Python is entered once per group instead of once per step or per problem. Only the escape
walks, which draw random numbers, return to Python. Without numba the same loop runs in
Python, one problem at a time: correct, with the speed of :func:`plan`.

:func:`plan` itself goes through :func:`run` with a batch of one, so the two cannot drift.
"""

from __future__ import annotations

import numbers
import time
import warnings

import numpy as np

from . import _descent
from ._checks import _caller_stacklevel, check_configuration, check_obstacles, check_rho0
from .errors import GoalInfluenceWarning, InputTypeError, InputValueError
from .fields import Field, make_field
from .planner import (
    Plan,
    _kernel,
    _kernel_arguments,
    _random_walk,
    check_collision,
    check_settings,
    goal_influence,
)

__all__ = ["plan_many"]

GROUP = 64  # problems per compiled call: bounds the path buffers (and paces a progress bar)
_STUCK = (_descent.STUCK, _descent.NO_TORQUE)
# the per-problem constants of descend_many, in _kernel_arguments' names
_PER_PROBLEM = ("gx2", "gy2", "gz2", "gx3", "gy3", "gz3", "refresh", "margin")
_SHARED = ("a1", "a2", "d1", "lo1", "hi1", "lo2", "hi2", "lo3", "hi3", "zeta2", "zeta3", "switch", "eta2", "eta3",
           "eta_body", "links", "alpha", "eps")  # then max_steps, window, min_progress


def _batched(value, name: str, n: int | None) -> np.ndarray:
    """Configurations, shape (n, 3), from one (3,) (shared) or a batch (n, 3)."""
    arr = check_configuration(value, name)
    if arr.ndim == 1:
        return arr[None, :] if n is None else np.broadcast_to(arr, (n, 3))
    if n is not None and len(arr) != n:
        raise InputValueError(f"{name} has {len(arr)} rows; expected {n}, one per problem")
    return arr


def _obstacle_sets(obstacle_sets, n: int | None) -> list[np.ndarray]:
    if obstacle_sets is None:
        return [np.zeros((0, 3))] * (1 if n is None else n)
    if isinstance(obstacle_sets, (str, bytes)) or not hasattr(obstacle_sets, "__len__"):
        raise InputTypeError(f"obstacle_sets must be a sequence of obstacle arrays, one per problem, "
                             f"got {type(obstacle_sets).__name__}")
    sets = [check_obstacles(obs, f"obstacle_sets[{i}]") for i, obs in enumerate(obstacle_sets)]
    if n is not None and len(sets) != n:
        raise InputValueError(f"obstacle_sets has {len(sets)} entries; expected {n}, one per problem")
    return sets


def _rho0_sets(rho0, sets: list[np.ndarray]) -> list:
    """rho0 for each problem: one value for all, or one entry (value or per-obstacle array) per problem."""
    if isinstance(rho0, (numbers.Real, np.number)) or (isinstance(rho0, np.ndarray) and rho0.ndim == 0):
        return [rho0] * len(sets)  # make_field checks it
    if isinstance(rho0, (str, bytes)) or not hasattr(rho0, "__len__") or len(rho0) != len(sets):
        raise InputValueError(f"rho0 must be one number, or a sequence of {len(sets)} entries (one per problem, "
                              f"each a number or one value per obstacle), got {rho0!r}")
    return [check_rho0(r, len(obs), f"rho0[{i}]") for i, (r, obs) in enumerate(zip(rho0, sets, strict=True))]


def plan_many(starts, goals, obstacle_sets=None, *, arm=None, zeta=(3.0, 2.5), eta=(0.5, 0.5), rho0=0.2, alpha=1e-4,
              eps=None, max_iters=200_000, control_points="origins", escape=False, seed=0, switch_distance=None,
              eta_body=0.5, max_escapes=10, walk_steps=100, walk_size=0.02, stuck_window=200, stuck_progress=0.1,
              contact=1e-3, backend="auto", progress=False) -> list[Plan]:
    """Plan a batch of problems at once: one :class:`Plan` per problem, identical to :func:`plan`'s.

    Parameters
    ----------
    starts, goals : array_like, shape (P, 3) or (3,)
        Start and goal of each problem; a single configuration is shared by all problems.
    obstacle_sets : sequence of array_like, each of shape (M_p, 3), optional
        The obstacles of each problem (``()`` for none; the counts may differ); default none
        for all. The number of problems P is the length of whichever of starts, goals and
        obstacle_sets is batched (they must agree).
    rho0 : float, or sequence of P entries
        Radius of influence: one for all, or per problem a number or one value per obstacle.
    arm, zeta, eta, alpha, eps, max_iters, control_points, switch_distance, eta_body
        As in :func:`scara_course.planner.plan`, shared by all problems.
    escape, seed, max_escapes, walk_steps, walk_size, stuck_window, stuck_progress, contact, backend
        As in :func:`scara_course.planner.plan`, shared by all problems (each problem's
        escape walks draw from its own generator seeded with ``seed``, as plan() would).
    progress : bool or callable
        True shows a tqdm progress bar; a callable is called with the number of problems
        finished after each group.

    Returns
    -------
    list of Plan
        In the order of the problems. ``Plan.elapsed`` is the batch's wall-clock time
        divided by P. Each plan holds its path (24 bytes a step, about 1 MB for the report's
        scenario): for thousands of problems where only the outcome matters, plan them in
        chunks and keep what you need, as :func:`scara_course.sweeps.obstacle_sweep` does.

    Raises
    ------
    InputValueError, InputTypeError
        A bad argument, or batched arguments of different lengths; the message names it.
    JointLimitError, CollisionError
        A start or goal beyond the joint limits or in collision (the message names which,
        e.g. ``starts[3]``).

    Warns
    -----
    GoalInfluenceWarning
        Once, naming the problems whose goal lies inside an obstacle's influence.
    """
    settings = check_settings(alpha, eps, max_iters, escape, seed, max_escapes, walk_steps, walk_size,
                              stuck_window, stuck_progress, contact, backend)
    settings["control_points"] = control_points
    sizes = [len(a) for a in (np.asarray(starts, dtype=object), np.asarray(goals, dtype=object))
             if np.ndim(a) == 2]
    if obstacle_sets is not None and hasattr(obstacle_sets, "__len__"):
        sizes.append(len(obstacle_sets))
    n = sizes[0] if sizes else None
    if any(size != n for size in sizes):
        raise InputValueError(f"starts, goals and obstacle_sets describe different numbers of problems: {sizes}")
    starts = _batched(starts, "starts", n)
    goals = _batched(goals, "goals", len(starts))
    sets = _obstacle_sets(obstacle_sets, len(starts))
    radii = _rho0_sets(rho0, sets)
    fields, influences = [], []
    for i, (goal, obstacles, r) in enumerate(zip(goals, sets, radii, strict=True)):
        field_ = make_field(goal, obstacles, arm=arm, zeta=zeta, eta=eta, rho0=r, switch_distance=switch_distance,
                            control_points=control_points, eta_body=eta_body)
        arm = field_.arm  # validated once, then shared
        arm.check_limits(starts[i], f"starts[{i}]")
        arm.check_limits(field_.goal, f"goals[{i}]")
        check_collision(field_, starts[i], f"starts[{i}]", settings["contact"])
        check_collision(field_, field_.goal, f"goals[{i}]", settings["contact"])
        fields.append(field_)
        influences.append(goal_influence(field_))
    hit = [i for i, found in enumerate(influences) if found]
    if hit:
        listed = ", ".join(map(str, hit[:10])) + (", ..." if len(hit) > 10 else "")
        warnings.warn(f"the goal of problem{'s' if len(hit) > 1 else ''} {listed} lies inside an obstacle's radius "
                      f"of influence: it is no longer a minimum of the potential, so descent cannot arrive there "
                      f"(see Plan.goal_in_influence)", GoalInfluenceWarning, stacklevel=_caller_stacklevel())
    bar = None
    if progress is True:
        from tqdm.auto import tqdm

        bar = tqdm(total=len(fields), desc="planning", unit="problem")
        progress = bar.update
    try:
        return run(fields, settings, list(starts), influences, progress=progress or None)
    finally:
        if bar is not None:
            bar.close()


def run(fields: list[Field], settings: dict, starts: list, influences: list, *, progress=None) -> list[Plan]:
    """Descend (and escape) from checked starts; the common core of plan() and plan_many().

    Parameters
    ----------
    fields : list of Field
        One per problem, all with the same arm, gains and control points.
    settings : dict
        From :func:`~scara_course.planner.check_settings`, plus ``control_points``.
    starts : list of ndarray, shape (3,)
    influences : list of tuple of str
        :func:`~scara_course.planner.goal_influence` of each field.
    progress : callable, optional
        Called with the number of problems finished after each group.
    """
    began = time.perf_counter()
    name, many = _kernel(settings["backend"])
    compiled = name == "numba"
    constants = [_kernel_arguments(f, settings) for f in fields]
    max_steps = settings["max_iters"]
    shared = ([constants[0][key] for key in _SHARED] + [max_steps, constants[0]["window"], constants[0]["min_progress"]]
              if constants else [])
    width = 3 * (max_steps + 1)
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
        per = {key: [constants[i][key] for i in members] for key in _PER_PROBLEM}
        goal = [[float(fields[i].goal[c]) for i in members] for c in range(3)]
        obstacles = [fields[i].obstacles for i in members]
        counts = [len(o) for o in obstacles]
        obs_start = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        packed = np.concatenate(obstacles) if count else np.zeros((0, 3))
        radii = np.concatenate([fields[i].rho0 for i in members]) if count else np.zeros(0)
        columns = [packed[:, 0], packed[:, 1], packed[:, 2], radii]
        if compiled:
            ints, floats = (lambda v: np.asarray(v, dtype=np.int64)), (lambda v: np.asarray(v, dtype=float))
            columns = [np.ascontiguousarray(c) for c in columns]
            active = np.zeros(max(max(counts, default=0), 1), dtype=np.int64)
        else:
            ints = floats = list
            columns = [c.tolist() for c in columns]
            obs_start = obs_start.tolist()
            active = [0] * max(max(counts, default=0), 1)
        ks, codes = ints([0] * count), ints([0] * count)
        gx2, gy2, gz2, gx3, gy3, gz3 = (floats(per[key]) for key in _PER_PROBLEM[:6])
        refresh, margin = ints(per["refresh"]), floats(per["margin"])
        goal = [floats(g) for g in goal]
        escapes = [0] * count
        escape_rows: list[list[int]] = [[] for _ in range(count)]
        rngs: list = [None] * count
        which = list(range(count))
        while which:
            many(ints(which), ks, codes, paths, *goal, gx2, gy2, gz2, gx3, gy3, gz3, obs_start, *columns,
                 refresh, margin, active, *shared)
            again = []
            for p in which:
                k = int(ks[p])
                if not (int(codes[p]) in _STUCK and settings["escape"] and escapes[p] < settings["max_escapes"]
                        and k < max_steps):
                    continue
                if rngs[p] is None:  # each problem walks with its own generator, seeded as plan() seeds it
                    rngs[p] = np.random.default_rng(settings["seed"])
                here = np.array([paths[p][3 * k], paths[p][3 * k + 1], paths[p][3 * k + 2]])
                walk = _random_walk(fields[members[p]], here, settings, rngs[p], max_steps - k)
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
    for i, field_ in enumerate(fields):
        code, escapes_made, made_at = outcome[i]
        if code == _descent.CONVERGED:
            status = "converged"
        elif code == _descent.MAX_STEPS:
            status = "max_iterations"
        else:
            status = "goal_in_influence" if influences[i] else "local_minimum"
        plans.append(Plan(rows[i], status, escapes_made, made_at, field_, dict(settings), elapsed, influences[i],
                          name))
    return plans
