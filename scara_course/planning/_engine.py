"""The planning core shared by :func:`scara_course.plan` and :func:`scara_course.plan_many`.

:class:`Plan`, the start and goal checks (joint limits, collision, the goal's influence),
the choice of backend, the escape walks and :func:`run`, which drives the descent kernel of
:mod:`scara_course.planning._descent` over a batch of problems. ``planner`` and ``batch`` both build
on this module and it imports neither (private modules import downwards only).
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from . import _descent
from ..arm._generated import body_points_array
from .._validation import _caller_stacklevel
from ..errors import CollisionError, InputValueError
from .fields import Field
from ..arm.geometry import SEGMENT_LABELS, body_distances
from .settings import DescentSettings

__all__ = ["STATUSES", "Plan", "goal_influence", "run", "validate_collision"]

STATUSES = ("converged", "local_minimum", "goal_in_influence", "max_iterations")
GROUP = 64  # problems per compiled call: bounds the path buffers (and paces a progress bar)
_STUCK = (_descent.STUCK, _descent.NO_TORQUE)
_DISTANCE_CACHE_ENTRIES = 2_000_000  # Plan.distances() of the whole path is kept up to this size


@dataclass(frozen=True, eq=False)
class Plan:
    """The result of :func:`plan`.

    Attributes
    ----------
    path : ndarray, shape (K + 1, 3)
        Configurations from the start (row 0) to the last one reached.
    status : str
        One of :data:`STATUSES` (see the module docstring).
    escapes : int
        Number of random walks made.
    escape_rows : tuple of int
        Path rows at which each random walk began.
    field : Field
        The validated goal, obstacles and gains the plan descended.
    settings : dict
        alpha, eps, max_iters, control_points, escape, seed and the other descent settings.
    elapsed : float
        Wall-clock seconds spent planning (clearances not included).
    goal_in_influence : tuple of str
        Which control points lie inside an obstacle's influence at the goal (empty if none).
    backend : {"python", "numba"}
        Which descent loop ran.
    """

    path: np.ndarray
    status: str
    escapes: int
    escape_rows: tuple[int, ...]
    field: Field
    settings: dict
    elapsed: float
    goal_in_influence: tuple[str, ...] = ()
    backend: str = "python"
    _cache: dict = field(default_factory=dict, repr=False)

    @property
    def converged(self) -> bool:
        """True when the plan reached the goal."""
        return self.status == "converged"

    @property
    def iterations(self) -> int:
        """Number of steps taken, K (the path has K + 1 rows)."""
        return len(self.path) - 1

    @property
    def final(self) -> np.ndarray:
        """The last configuration reached, shape (3,)."""
        return self.path[-1]

    @property
    def start(self) -> np.ndarray:
        """The start configuration, shape (3,)."""
        return self.path[0]

    @property
    def goal(self) -> np.ndarray:
        """The goal configuration, shape (3,)."""
        return self.field.goal

    @property
    def obstacles(self) -> np.ndarray:
        """The obstacles, shape (M, 3)."""
        return self.field.obstacles

    @property
    def arm(self):
        """The :class:`~scara_course.Scara` planned for."""
        return self.field.arm

    def distances(self, rows=None) -> dict[str, np.ndarray]:
        """Distances from each obstacle to O2, O3 and the body at path rows.

        Parameters
        ----------
        rows : array_like of int, optional
            Which path rows; default all.

        Returns
        -------
        dict
            ``"O2"``, ``"O3"``, ``"body"``: arrays of shape (len(rows), M);
            ``"segment"``: index (0 column, 1 link 1, 2 link 2, 3 quill) of the nearest segment.
        """
        if rows is not None:
            return _path_distances(self.arm, self.path[np.asarray(rows)], self.obstacles)
        # the whole path is asked for repeatedly by plots; keep it when it is not huge (read-only)
        cached = self._cache.get("distances")
        if cached is None:
            cached = _path_distances(self.arm, self.path, self.obstacles)
            for array in cached.values():
                array.flags.writeable = False
            if cached["body"].size <= _DISTANCE_CACHE_ENTRIES:
                self._cache["distances"] = cached
        return cached

    @cached_property
    def clearance(self) -> dict[str, np.ndarray]:
        """Minimum distance along the path from each obstacle to O2, to O3 and to the body.

        A mapping with keys ``"O2"``, ``"O3"``, ``"body"``, each of shape (M,). The body is
        four segments: base column, link 1, link 2 and the quill. Found without measuring
        every row (see :meth:`nearest_rows`), with the same values as the full measure.
        """
        return {key: distance for key, (_, distance) in self.nearest_rows().items()}

    def nearest_rows(self, keys=("O2", "O3", "body")) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        r"""For O2, O3 and the body: the first path row where each obstacle is nearest, and that distance.

        From row r to row r + 1 no point of the arm moves further than
        :math:`(a_1 + a_2)|\Delta\theta_1| + a_2|\Delta\theta_2| + |\Delta d_3|` (O2 no further than
        :math:`a_1|\Delta\theta_1|`), so between two measured rows with distances :math:`d_i, d_j`
        a distance can dip no lower than :math:`(d_i + d_j - D)/2`, D the sum of those bounds
        over the steps between. A first pass measures every 64th row, then every 16th, 4th and
        every row, each only in the stretches whose bound is below the best distance found.
        The result is that of measuring every row (tested).

        Parameters
        ----------
        keys : tuple of {"O2", "O3", "body"}
            Which to find (each is found once per plan and kept).

        Returns
        -------
        dict
            For each key: (rows, distances), each of shape (M,).
        """
        cached = self._cache.setdefault("nearest", {})
        missing = tuple(key for key in keys if key not in cached)
        if missing:
            cached.update(_nearest_rows(self.arm, self.path, self.obstacles, missing))
        return {key: cached[key] for key in keys}

    @property
    def min_body_clearance(self) -> float:
        """Smallest distance between the body and any obstacle along the path (inf if none)."""
        body = self.nearest_rows(("body",))["body"][1]
        return float(body.min()) if body.size else math.inf

    def summary(self) -> str:
        """One line: status, steps, escapes and clearance, for status lines and the CLI."""
        text = f"{self.status}: {self.iterations:,} steps"
        if self.escapes:
            text += f", {self.escapes} escape{'s' if self.escapes != 1 else ''}"
        if len(self.obstacles):
            text += f", min body clearance {self.min_body_clearance:.3f} m"
        return text

    def to_dict(self) -> dict:
        """A JSON-friendly summary (the path itself is left out; it can be long)."""
        return {
            "status": self.status,
            "converged": self.converged,
            "iterations": self.iterations,
            "escapes": self.escapes,
            "start": self.start.tolist(),
            "goal": self.goal.tolist(),
            "final": self.final.tolist(),
            "clearance": {k: v.tolist() for k, v in self.clearance.items()},
            "goal_in_influence": list(self.goal_in_influence),
            "elapsed": self.elapsed,
            "settings": dict(self.settings),
        }


_COARSE = 64  # rows between the samples of nearest_rows' first pass


def _nearest_rows(arm, path, obstacles, keys) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Plan.nearest_rows of a path: coarse samples, then the stretches that could hold a nearer row."""
    m = len(obstacles)
    if not m:
        return {key: (np.zeros(0, dtype=int), np.zeros(0)) for key in keys}

    def measure(rows):  # (n, len(keys) M): the keys' distances side by side
        d = _path_distances(arm, path[rows], obstacles)
        return np.concatenate([d[key] for key in keys], axis=1)

    last = len(path) - 1
    # how far any point can move between rows r and r': the sum over the steps between of
    # (a1 + a2)|d theta1| + a2 |d theta2| + |d d3| (the radii of the joints' motions; O2 moves with
    # theta1 alone, a1 |d theta1|), a running sum, so a stretch's bound is a difference of two
    steps = np.abs(np.diff(path, axis=0))
    reach = np.concatenate([[0.0], np.cumsum((arm.a1 + arm.a2) * steps[:, 0] + arm.a2 * steps[:, 1] + steps[:, 2])])
    reach_o2 = np.concatenate([[0.0], np.cumsum(arm.a1 * steps[:, 0])])
    columns = np.repeat([key == "O2" for key in keys], m)
    rows = np.unique(np.append(np.arange(0, last + 1, _COARSE), last))
    values = measure(rows)
    # refine: every 16th, 4th, then every row of the stretches that could still hold a nearer row
    # (a stretch ruled out stays ruled out: the best distance only falls)
    for stride in (16, 4, 1):
        order = np.argsort(rows)
        rows, values = rows[order], values[order]
        best = values.min(axis=0)
        gap = np.diff(rows)
        moved = np.where(columns, (reach_o2[rows[1:]] - reach_o2[rows[:-1]])[:, None],
                         (reach[rows[1:]] - reach[rows[:-1]])[:, None]) * (1.0 + 1e-9)  # 1e-9: the sums' rounding
        floor = (values[:-1] + values[1:] - moved) / 2.0
        open_ = np.flatnonzero((floor < best + 1e-9 * (1.0 + best)).any(axis=1) & (gap > 1))  # 1e-9: rounding
        fine = [np.arange(rows[i] + stride, rows[i + 1], stride) for i in open_]
        fine = np.concatenate(fine) if fine else np.zeros(0, dtype=int)
        if fine.size:
            rows = np.concatenate([rows, fine])
            values = np.concatenate([values, measure(fine)])
    order = np.argsort(rows, kind="stable")
    rows, values = rows[order], values[order]
    first = values.argmin(axis=0)  # the first row of the smallest distance, as a full argmin finds
    nearest_rows, distances = rows[first], values[first, np.arange(values.shape[1])]
    return {key: (nearest_rows[k * m:(k + 1) * m], distances[k * m:(k + 1) * m]) for k, key in enumerate(keys)}


def _path_distances(arm, path, obstacles, *, reduce=False, chunk=4096):
    """Per-row (or, with reduce, minimum) distances of O2, O3 and the body to each obstacle."""
    m = len(obstacles)
    parts = {"O2": [], "O3": [], "body": [], "segment": []}
    for lo in range(0, len(path), chunk):
        body = arm._eval(body_points_array, path[lo:lo + chunk])  # (n, 5, 3): O2 is row 2, O3 row 4
        d2 = np.linalg.norm(body[:, None, 2, :] - obstacles, axis=-1)
        d3 = np.linalg.norm(body[:, None, 4, :] - obstacles, axis=-1)
        seg = body_distances(body, obstacles) if m else np.zeros((len(body), 4, 0))
        parts["O2"].append(d2.min(axis=0) if reduce else d2)
        parts["O3"].append(d3.min(axis=0) if reduce else d3)
        parts["body"].append(seg.min(axis=1).min(axis=0) if reduce else seg.min(axis=1))
        if not reduce:
            parts["segment"].append(seg.argmin(axis=1))
    if reduce:
        return {k: (np.min(parts[k], axis=0) if m else np.zeros(0)) for k in ("O2", "O3", "body")}
    return {k: np.concatenate(v) for k, v in parts.items()}


# -- checks shared with plan_many ------------------------------------------------------------
def validate_collision(field_: Field, q: np.ndarray, name: str, contact: float) -> None:
    """Raise :class:`CollisionError` if the body at q is within ``contact`` of an obstacle."""
    if not len(field_.obstacles):
        return
    seg = body_distances(field_.arm._eval(body_points_array, q), field_.obstacles)  # (4, M)
    near = seg.min(axis=0)
    hit = np.flatnonzero(near <= contact)
    if hit.size:
        b = int(hit[np.argmin(near[hit])])
        part = SEGMENT_LABELS[int(seg[:, b].argmin())]
        raise CollisionError(
            f"{name} puts the arm's {part} at {near[b]:.3g} m from obstacle b{b + 1} at "
            f"{field_.obstacles[b].tolist()} (contact distance {contact:g} m): {name} is in collision")


def goal_influence(field_: Field) -> tuple[str, ...]:
    """Control points that lie inside an obstacle's influence at the goal, with a description."""
    obstacles, rho0 = field_.obstacles, field_.rho0
    if not len(obstacles):
        return ()
    found = []
    # goal-aware repulsion vanishes at the goal (with its gradient): O2 and O3 there leave it a minimum
    origins = () if field_.repulsion == "goal-aware" else (("O2", field_.goal_origins[0]),
                                                           ("O3", field_.goal_origins[1]))
    for label, point in origins:
        dist = np.linalg.norm(point - obstacles, axis=-1)
        for b in np.flatnonzero(dist <= rho0):
            found.append(f"{label} is {dist[b]:.3f} m from b{b + 1} (rho0 = {rho0[b]:g} m)")
    if field_.control_points == "links":
        seg = body_distances(field_.arm._eval(body_points_array, field_.goal), obstacles)[1:]  # moving links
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
                warnings.warn(f"{_fast.unavailable_reason()}; planning in pure Python instead", UserWarning,
                              stacklevel=_caller_stacklevel())
        if backend == "numba":
            raise InputValueError(f"backend='numba' needs numba, which is not available here "
                                  f"({_fast.unavailable_reason()}): pip install 'scara-course[fast]'")
    return "python", _descent.variant(goal_aware)


def _random_walk(field_: Field, q: np.ndarray, settings: DescentSettings, rng: np.random.Generator,
                 steps_left: int):
    """A seeded random walk from q that stays within the limits and out of collision."""
    arm, obstacles = field_.arm, field_.obstacles
    size, contact = settings.walk_size, settings.contact
    walk = []
    for _ in range(min(settings.walk_steps, steps_left)):
        for _attempt in range(20):
            candidate = q + rng.uniform(-size, size, 3)
            if not arm.within_limits(candidate):
                continue
            if len(obstacles):
                body = arm._eval(body_points_array, candidate)
                if body_distances(body, obstacles).min() <= contact:
                    continue
            q = candidate
            walk.append(q)
            break
    return walk


def run(fields: list[Field], settings: DescentSettings, starts: list, influences: list, *,
        progress=None) -> list[Plan]:
    """Descend (and escape) from checked starts; the common core of plan() and plan_many().

    Parameters
    ----------
    fields : list of Field
        One per problem, all with the same arm, gains and control points.
    settings : DescentSettings
    starts : list of ndarray, shape (3,)
    influences : list of tuple of str
        :func:`goal_influence` of each field.
    progress : callable, optional
        Called with the number of problems finished after each group.
    """
    began = time.perf_counter()
    name, many = _kernel(settings.backend, bool(fields) and fields[0].repulsion == "goal-aware")
    compiled = name == "numba"
    max_iters = settings.max_iters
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
        inputs = _descent.kernel_inputs([fields[i] for i in members], settings, compiled)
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
                if not (int(codes[p]) in _STUCK and settings.escape and escapes[p] < settings.max_escapes
                        and k < max_iters):
                    continue
                if rngs[p] is None:  # each problem walks with its own generator, seeded as plan() seeds it
                    rngs[p] = np.random.default_rng(settings.seed)
                here = np.array([paths[p][3 * k], paths[p][3 * k + 1], paths[p][3 * k + 2]])
                walk = _random_walk(fields[members[p]], here, settings, rngs[p], max_iters - k)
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
    record = {**settings.keywords(), "eps": settings.tolerance}
    for i, field_ in enumerate(fields):
        code, escapes_made, made_at = outcome[i]
        if code == _descent.CONVERGED:
            status = "converged"
        elif code == _descent.MAX_ITERATIONS:
            status = "max_iterations"
        else:
            status = "goal_in_influence" if influences[i] else "local_minimum"
        plans.append(Plan(rows[i], status, escapes_made, made_at, field_,
                          {**record, "control_points": field_.control_points}, elapsed, influences[i], name))
    return plans
