"""Checks of notebook 11: the breadth-first wave on a small grid and the descent on it
(against :func:`scara_course.navigation.wave`). The exercise grids are 2-D and not periodic: a
step goes to any of the 8 nodes around.
"""

from __future__ import annotations

import numpy as np

from ._harness import CheckResult, _Case, _close, _run

__all__ = ["check_descend", "check_wave"]


_GRID_MOVES_8 = tuple((a, b) for a in (-1, 0, 1) for b in (-1, 0, 1) if (a, b) != (0, 0))


_GRID_MOVES_4 = ((-1, 0), (1, 0), (0, -1), (0, 1))


def _grid_wave(free: np.ndarray, goal: tuple[int, int], moves) -> np.ndarray:
    """A one-node-at-a-time breadth-first wave (the known wrong answers are built with it)."""
    from collections import deque

    steps = np.full(free.shape, -1)
    steps[goal] = 0
    queue = deque([goal])
    while queue:
        i, j = queue.popleft()
        for di, dj in moves:
            a, b = i + di, j + dj
            if 0 <= a < free.shape[0] and 0 <= b < free.shape[1] and free[a, b] and steps[a, b] < 0:
                steps[a, b] = steps[i, j] + 1
                queue.append((a, b))
    return steps


def _wave_grids() -> list[tuple[str, np.ndarray, tuple[int, int]]]:
    """Grids where every rule of the wave matters: a wall to go round, diagonals, a walled-off pocket."""
    wall = np.ones((7, 9), dtype=bool)
    wall[1:6, 4] = False  # a wall with gaps at both ends: the wave must go round it
    pocket = np.ones((6, 6), dtype=bool)
    pocket[3, 3:] = False
    pocket[3:, 3] = False  # the corner (4..5, 4..5) is walled off: -1 there
    rng = np.random.default_rng(11)
    scattered = rng.random((8, 11)) > 0.3
    scattered[0, 0] = True
    return [
        ("a 7 x 9 grid with a wall in the middle, goal (3, 0)", wall, (3, 0)),
        ("a 6 x 6 grid with a walled-off corner, goal (0, 0)", pocket, (0, 0)),
        ("a seeded 8 x 11 grid, 30 % blocked, goal (0, 0)", scattered, (0, 0)),
    ]


def check_wave(func) -> CheckResult:
    """Check ``func(free, goal) -> steps``: the breadth-first wave from goal through the free nodes.

    ``free`` is a 2-D array of bool (True where a node may be crossed), ``goal`` a pair (i, j);
    a step goes to any of the 8 nodes around (not periodic). The answer has the shape of
    ``free``: 0 at the goal, k at a node k steps away, -1 at blocked nodes and at free nodes the
    wave never reaches.

    Parameters
    ----------
    func : callable
        ``free`` a 2-D boolean grid, ``goal`` a pair (i, j); returns an int grid of the same shape.

    Returns
    -------
    CheckResult
        Truthy when every free node holds its breadth-first distance to goal, and -1 where unreachable.

    Notes
    -----
    Refuses (while the answer runs): scara_course.planning.navigation.wave,
    scara_course.planning.navigation.wavefront, scara_course.planning.navigation._spread.
    Allows: anything else.
    """
    from ...planning.navigation import wave

    cases = [
        _Case(label, (free.copy(), goal), wave(free, goal).astype(float), extra={"free": free, "goal": goal})
        for label, free, goal in _wave_grids()
    ]

    def unreachable_not_minus_one(case, got):
        reached = case.expected >= 0
        return _close(got[reached], case.expected[reached]) and not _close(got, case.expected)

    mistakes = [
        (
            "a step may go to any of the 8 nodes around a node, the diagonals too",
            lambda case: _grid_wave(case.extra["free"], case.extra["goal"], _GRID_MOVES_4),
        ),
        (
            "the wave may only pass through free nodes: skip a neighbour where free is False",
            lambda case: _grid_wave(np.ones_like(case.extra["free"]), case.extra["goal"], _GRID_MOVES_8),
        ),
        (
            "the goal itself is 0 steps away (start the wave at 0, not 1)",
            lambda case: np.where(case.expected >= 0, case.expected + 1, -1),
        ),
    ]
    detectors = [("blocked nodes and nodes the wave never reaches must be -1", unreachable_not_minus_one)]
    return _run("wave", func, cases, None, mistakes=mistakes, detectors=detectors, question="wave")


def check_descend(func) -> CheckResult:
    """Check ``func(steps, start) -> nodes``: steepest descent on a wave, from start to the goal.

    ``steps`` is a wave (as :func:`check_wave`'s answer: 0 at the goal, -1 where not reached),
    ``start`` a pair (i, j) the wave reached. The answer is the list of nodes (i, j) from the
    start to the goal, each one of the 8 nodes around the one before and one step nearer the
    goal: any such chain is right (there are often several), so its length is ``steps[start] + 1``.

    Parameters
    ----------
    func : callable
        ``steps`` a wave (as the wave exercise returns), ``start`` a pair (i, j); returns the nodes, shape (K, 2).

    Returns
    -------
    CheckResult
        Truthy when the nodes run from start to the goal, each one step lower on the wave.

    Notes
    -----
    Refuses (while the answer runs): scara_course.planning.navigation.wave,
    scara_course.planning.navigation.wavefront, scara_course.planning.navigation._descend,
    scara_course.planning.navigation._spread. Allows: anything else.
    """
    from ...planning.navigation import wave

    cases = []
    for label, free, goal in _wave_grids():
        steps = wave(free, goal)
        start = tuple(int(v) for v in np.unravel_index(np.argmax(steps), steps.shape))  # the farthest node
        # one right answer, for the message: from each node to its first neighbour one step nearer
        chain, node = [start], start
        while steps[node] > 0:
            node = next(
                (node[0] + a, node[1] + b)
                for a, b in _GRID_MOVES_8
                if 0 <= node[0] + a < steps.shape[0]
                and 0 <= node[1] + b < steps.shape[1]
                and steps[node[0] + a, node[1] + b] == steps[node] - 1
            )
            chain.append(node)
        cases.append(
            _Case(
                f"the wave of {label}, start {start}",
                (steps.copy(), start),
                np.array(chain, dtype=float),
                extra={"steps": steps, "start": start},
            )
        )

    def is_descent(case, got):
        steps, nodes = case.extra["steps"], got.astype(int)
        if not np.array_equal(got, nodes) or tuple(nodes[0]) != case.extra["start"]:
            return False
        values = steps[nodes[:, 0], nodes[:, 1]]
        hops = np.abs(np.diff(nodes, axis=0)).max(axis=1)
        return bool(np.all(hops == 1) and np.all(np.diff(values) == -1) and values[-1] == 0)

    detectors = [
        (
            "start at the start: the first node is start, the last the goal (yours runs backwards?)",
            lambda case, got: is_descent(case, got[::-1]) or tuple(got[-1].astype(int)) == case.extra["start"],
        ),
        (
            "each step moves to one of the 8 nodes around the current one",
            lambda case, got: np.abs(np.diff(got, axis=0)).max() > 1,
        ),
        ("move to a neighbour whose wave value is one less than the current node's", lambda case, got: True),
    ]
    return _run("descend", func, cases, None, accept=is_descent, detectors=detectors, question="descend")
