r"""A wavefront planner: a navigation function on a grid over (theta1, theta2, d3).

Rimon and Koditschek call a potential a *navigation function* when its only minimum is the goal:
descent on it then arrives from every start that is connected to the goal. The attractive plus
repulsive field of the report is not one (notebook 07 builds a trap). On a grid one is easy to
build: block the cells where the arm's body comes closer than ``clearance`` to an obstacle, and
let a breadth-first *wave* spread from the goal through the free cells, numbering each cell by
the steps it takes to reach the goal (Barraquand and Latombe's "wavefront expansion"). Every
numbered cell except the goal has a neighbour numbered one less, so steepest descent on the wave
cannot get stuck::

    from scara_course import seed_obstacles
    from scara_course.planning.navigation import wavefront

    scenario = seed_obstacles()
    plan = wavefront(scenario.start, scenario.goal, scenario.obstacles, clearance=0.05)
    plan.status, plan.build_time, plan.query_time   # ('converged', ~0.5 s, ~0.05 s)

The grid has ``cells = (n1, n2, n3)`` nodes; theta1 and theta2 are periodic (node 0 and node
n - 1 are neighbours) unless the arm limits them to less than a turn; d3 runs from its lower to its
upper limit. Neighbours are the 26 nodes around a node. The path is the start, the chain of
nodes found by descent, the goal, cut into steps of at most 0.02 in every joint; every row is
measured, and a stretch between two nodes that comes closer than ``clearance`` (a grid is only
sampled at its nodes) blocks the worse of its two nodes, and the wave is spread again. Complete
*on the grid*: when a verified path through the nodes exists it is found; finer cells find
narrower passages.

Statuses: ``"converged"`` (the path reaches the goal) or ``"no_path"`` (no path on this grid, or
none that survived 200 repairs).
"""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from .._validation import validate_int
from ..arm.kinematics import joint_difference
from ..errors import InputTypeError, InputValueError
from ._paths import body_clearance, densify, prepare
from .plans import PlanResult

__all__ = ["DEFAULT_CELLS", "WAVEFRONT_STATUSES", "WavefrontPlan", "wave", "wavefront"]

WAVEFRONT_STATUSES = ("converged", "no_path")
DEFAULT_CELLS = (128, 128, 7)  # 1 m arm: a step of 2 pi / 128 moves the tool <= 5 cm; d3 every 5 cm
_MAX_REPAIRS = 200
_CHUNK = 32_768  # configurations per body-clearance batch (bounds the temporaries)


@dataclass(frozen=True, eq=False)
class WavefrontPlan(PlanResult):
    """The wavefront's :class:`~scara_course.planning.plans.PlanResult`: the grid, the wave on it, two timings.

    ``status`` is ``"converged"`` or ``"no_path"`` (:data:`WAVEFRONT_STATUSES`) and ``backend`` is
    ``"numpy"``; the other attributes a plan has are documented there.

    Attributes
    ----------
    build_time : float
        Seconds spent measuring the grid and spreading the wave (the navigation function).
    query_time : float
        Seconds spent descending the wave, densifying and verifying the path.
    axes : tuple of ndarray
        Node coordinates along theta1, theta2 and d3.
    wave : ndarray of int, shape cells
        Steps from each node to the goal's node; -1 where blocked or not connected.
    blocked : ndarray of bool, shape cells
        Nodes where the body is closer than ``clearance`` to an obstacle (and nodes blocked by repairs).
    repairs : int
        How many times a stretch between nodes came too close and the wave was spread again.
    """

    build_time: float = 0.0
    query_time: float = 0.0
    axes: tuple = ()
    wave: np.ndarray | None = None
    blocked: np.ndarray | None = None
    repairs: int = 0
    _SUMMARY_FIELDS: ClassVar[tuple[str, ...]] = ("build_time", "query_time", "repairs")


def _offsets(ndim: int) -> np.ndarray:
    """The 3**ndim - 1 neighbour offsets of a grid node."""
    return np.array([o for o in itertools.product((-1, 0, 1), repeat=ndim) if any(o)])


def _neighbour_table(shape, periodic, offsets) -> np.ndarray:
    """Flat indices of every node's neighbours, shape (len(offsets), nodes); -1 beyond a non-periodic edge.

    Column j lists node j's neighbours in the order of ``offsets``. Built offset by offset from
    each axis's shifted indices (broadcast over the grid), once per grid: the wave and the descent
    then only gather from it, however many times the wave is spread again.
    """
    shape = tuple(int(n) for n in shape)
    size = math.prod(shape)
    dtype = np.int32 if size < 2**31 else np.int64
    strides = [math.prod(shape[axis + 1 :]) for axis in range(len(shape))]
    shifted = []  # per axis: {offset: the neighbour's index along the axis, or -1}
    for axis, (n, wraps) in enumerate(zip(shape, periodic, strict=True)):
        index = np.arange(n)
        view = [1] * len(shape)
        view[axis] = n
        moved = {}
        for o in (-1, 0, 1):
            j = (index + o) % n if wraps else np.where((index + o >= 0) & (index + o < n), index + o, -1)
            moved[o] = j.reshape(view)
        shifted.append(moved)
    table = np.empty((len(offsets), size), dtype=dtype)
    for row, offset in enumerate(offsets):
        flat = np.zeros((1,) * len(shape), dtype=dtype)
        outside = np.zeros((1,) * len(shape), dtype=bool)
        for axis, o in enumerate(offset):
            j = shifted[axis][int(o)]
            flat = flat + (j * strides[axis]).astype(dtype)
            outside = outside | (j < 0)
        table[row] = np.where(outside, -1, flat).ravel()
    return table


def _spread(free_flat: np.ndarray, goal: int, table: np.ndarray) -> np.ndarray:
    """The breadth-first wave on flat indices: steps from each node to ``goal``, -1 where not reached."""
    size = len(free_flat)
    steps = np.full(size, -1, dtype=np.int64)
    # open nodes: free and not yet numbered; the extra last entry (False) is where index -1 (outside) lands
    open_ = np.zeros(size + 1, dtype=bool)
    open_[:size] = free_flat
    slot = np.empty(size, dtype=np.int64)  # scratch: drops repeated nodes without sorting
    frontier = np.array([goal])
    steps[goal] = 0
    open_[goal] = False
    level = 0
    while len(frontier):
        level += 1
        flat = table[:, frontier].ravel()
        flat = flat[open_[flat]]
        order = np.arange(len(flat))
        slot[flat] = order
        flat = flat[slot[flat] == order]
        steps[flat] = level
        open_[flat] = False
        frontier = flat
    return steps


def wave(free, goal, periodic=None) -> np.ndarray:
    """Breadth-first wave from ``goal`` through the free nodes of a grid: steps to the goal.

    Parameters
    ----------
    free : array_like of bool, shape (n1, ..., nd)
        True where a node may be crossed.
    goal : tuple of int, length d
        The goal's node; it must be free.
    periodic : sequence of bool, length d, optional
        Which axes wrap round (the last node next to the first); default none.

    Returns
    -------
    ndarray of int, shape (n1, ..., nd)
        0 at the goal, k at a node k steps away (a step goes to any of the 3**d - 1 nodes
        around), -1 at blocked nodes and free nodes the wave does not reach.

    Raises
    ------
    InputValueError
        A goal outside the grid or on a blocked node, or ``periodic`` of the wrong length.
    """
    free = np.asarray(free)
    if free.dtype != bool:
        raise InputTypeError(f"free must be an array of bool, got dtype {free.dtype}")
    shape, ndim = free.shape, free.ndim
    periodic = (False,) * ndim if periodic is None else tuple(bool(p) for p in periodic)
    if len(periodic) != ndim:
        raise InputValueError(f"periodic must have one entry per axis ({ndim}), got {len(periodic)}")
    goal = tuple(int(g) for g in np.atleast_1d(goal))
    if len(goal) != ndim or not all(0 <= g < n for g, n in zip(goal, shape, strict=True)):
        raise InputValueError(f"goal must be a node of the grid of shape {shape}, got {goal}")
    if not free[goal]:
        raise InputValueError(f"goal {goal} is a blocked node")
    table = _neighbour_table(shape, periodic, _offsets(ndim))
    return _spread(free.ravel(), int(np.ravel_multi_index(goal, shape)), table).reshape(shape)


def _descend(steps: np.ndarray, start: int, goal_q: np.ndarray, nodes: np.ndarray, table: np.ndarray) -> list[int]:
    """Steepest descent on the wave from node ``start``: each step to a neighbour one step nearer the goal.

    Among several such neighbours the one nearest the goal in joint space is taken (a
    deterministic tie-break that keeps the path straight).
    """
    flat_steps = steps.ravel()
    chain = [start]
    current = start
    while flat_steps[current] > 0:
        around = table[:, current]
        around = around[around >= 0]
        lower = around[flat_steps[around] == flat_steps[current] - 1]
        gap = joint_difference(nodes[lower], goal_q)
        current = int(lower[np.argmin((gap**2).sum(axis=1))])
        chain.append(current)
    return chain


def _axes(arm, cells) -> tuple[tuple[np.ndarray, ...], tuple[bool, ...]]:
    """Node coordinates of each joint and which joints wrap round."""
    axes = [
        -math.pi + 2 * math.pi * np.arange(n) / n if wraps else np.linspace(low, high, n)
        for (low, high), n, wraps in zip(arm.limits, cells, arm.periodic, strict=True)
    ]
    return tuple(axes), arm.periodic


def _check_cells(cells) -> tuple[int, int, int]:
    if isinstance(cells, (str, bytes)) or not hasattr(cells, "__len__") or len(cells) != 3:
        raise InputValueError(f"cells must be three whole numbers (theta1, theta2, d3), got {cells!r}")
    return tuple(validate_int(n, f"cells[{k}]", low=2, high=2048) for k, n in enumerate(cells))


def _corner_nodes(q: np.ndarray, axes, periodic, shape, nodes: np.ndarray) -> np.ndarray:
    """Flat indices of the (up to 8) nodes at the corners of the grid cell holding q, nearest first."""
    choices = []
    for value, axis, wraps, n in zip(q, axes, periodic, shape, strict=True):
        if wraps:
            step = axis[1] - axis[0]
            below = math.floor((value - axis[0]) / step) % n
            choices.append((below, (below + 1) % n))
        else:
            below = int(np.clip(np.searchsorted(axis, value, side="right") - 1, 0, n - 2))
            choices.append((below, below + 1))
    corners = np.array(list(itertools.product(*choices)))
    flat = np.unique(np.ravel_multi_index(tuple(corners.T), shape))
    gap = joint_difference(nodes[flat], q)
    return flat[np.argsort((gap**2).sum(axis=1), kind="stable")]


def wavefront(start, goal, obstacles=(), *, arm=None, clearance: float = 0.05, cells=DEFAULT_CELLS) -> WavefrontPlan:
    r"""Plan from start to goal by descent on a breadth-first wave over a grid of configurations.

    Parameters
    ----------
    start, goal : array_like, shape (3,)
        Configurations (theta1, theta2, d3) within the joint limits, with the body at least
        ``clearance`` from every obstacle.
    obstacles : array_like, shape (M, 3) or (M, 4)
        Point obstacles, or spheres (x, y, z, radius); ``()`` for none.
    arm : Scara, optional
        Default ``Scara()``.
    clearance : float
        Least distance between the body and any obstacle, at every row of the path (>= 0); with
        sizes (spheres, ``arm.link_radius``) between their surfaces.
    cells : (int, int, int)
        Grid nodes along theta1, theta2 and d3 (each 2 to 2048); default :data:`DEFAULT_CELLS`.

    Returns
    -------
    WavefrontPlan
        ``status`` ``"converged"`` with a dense, verified path, or ``"no_path"`` (path: the start).

    Raises
    ------
    InputValueError, InputTypeError
        A bad argument; the message names it.
    JointLimitError
        start or goal beyond the joint limits.
    CollisionError
        start or goal with the body within ``clearance`` of an obstacle.
    """
    t0 = time.perf_counter()
    start, field_, clearance = prepare(start, goal, obstacles, arm, clearance)
    cells = _check_cells(cells)
    arm, obstacles, goal, radii = field_.arm, field_.obstacles, field_.goal, field_.radii
    axes, periodic = _axes(arm, cells)
    nodes = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    node_clearance = np.concatenate(
        [body_clearance(arm, nodes[lo : lo + _CHUNK], obstacles, radii) for lo in range(0, len(nodes), _CHUNK)]
    )
    blocked = node_clearance < clearance
    table = _neighbour_table(cells, periodic, _offsets(3))
    starts = _corner_nodes(start, axes, periodic, cells, nodes)
    goals = _corner_nodes(goal, axes, periodic, cells, nodes)
    build = time.perf_counter() - t0
    query = 0.0
    status, path, steps, repairs = "no_path", start[None], np.full(cells, -1), 0
    while repairs <= _MAX_REPAIRS:
        t1 = time.perf_counter()
        # the goal's corner node nearest the goal that is free: the wave starts there
        goal_nodes = goals[~blocked[goals]]
        start_nodes = starts[~blocked[starts]]
        if not len(goal_nodes) or not len(start_nodes):
            build += time.perf_counter() - t1
            break
        flat_steps = _spread(~blocked, int(goal_nodes[0]), table)
        steps = flat_steps.reshape(cells)
        reached = start_nodes[flat_steps[start_nodes] >= 0]
        t2 = time.perf_counter()
        build += t2 - t1
        if not len(reached):
            break
        chain = _descend(steps, int(reached[0]), nodes[goal_nodes[0]], nodes, table)
        waypoints = np.vstack([start, nodes[chain], goal])
        dense, segment = densify(waypoints, periodic=periodic, return_segments=True)
        near = body_clearance(arm, dense, obstacles, radii)
        bad = np.unique(segment[near < clearance])
        query += time.perf_counter() - t2
        if not len(bad):
            status, path = "converged", dense
            break
        # a stretch dipped below the clearance: block its worse node (every stretch has at least one
        # node at an end: the start and the goal are the only ends that are not nodes, never joined)
        labels = np.concatenate([[-1], chain, [-1]])
        for k in bad:
            ends = [n for n in (labels[k], labels[k + 1]) if n >= 0]
            blocked[min(ends, key=lambda n: node_clearance[n])] = True
        repairs += 1
    settings = {"planner": "wavefront", "clearance": clearance, "cells": cells}
    return WavefrontPlan(
        path=path,
        status=status,
        field=field_,
        settings=settings,
        elapsed=build + query,
        backend="numpy",
        build_time=build,
        query_time=query,
        axes=axes,
        wave=steps,
        blocked=blocked.reshape(cells),
        repairs=repairs,
    )
