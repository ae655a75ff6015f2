"""What a planner returns: :class:`PlanResult`, the shared shape, and :class:`Plan`, the descent's.

Every planner of the course (:func:`scara_course.plan`, :func:`~scara_course.planning.navigation.wavefront`,
:func:`~scara_course.planning.sampling.plan_sampling`) returns a :class:`PlanResult`: the path, a status,
the field it was measured in, its settings, the time it took, and the clearances measured along it.
The descent's :class:`Plan` adds what only the descent has: its escape walks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import ClassVar

import numpy as np

from ..arm._generated import body_points_array
from ..arm.geometry import body_distances
from ..arm.kinematics import joint_difference
from .fields import Field

__all__ = ["DESCENT_STATUSES", "Plan", "PlanResult", "path_length"]

DESCENT_STATUSES = ("converged", "local_minimum", "goal_in_influence", "max_iterations")
_DISTANCE_CACHE_ENTRIES = 2_000_000  # PlanResult.distances() of the whole path is kept up to this size


def path_length(path) -> float:
    """Joint-space length of a path: the sum of its steps (angles compared modulo 2 pi).

    Parameters
    ----------
    path : array_like, shape (K, 3)
    """
    path = np.asarray(path, dtype=float)
    if len(path) < 2:
        return 0.0
    return float(np.linalg.norm(joint_difference(path[1:], path[:-1]), axis=1).sum())


@dataclass(frozen=True, eq=False)
class PlanResult:
    """What every planner returns: a path, its status, and the clearances measured along it.

    Attributes
    ----------
    path : ndarray, shape (K + 1, 3)
        Configurations from the start (row 0) to the last one reached.
    status : str
        The planner's outcome: one of its module's statuses (:data:`DESCENT_STATUSES`,
        :data:`~scara_course.planning.navigation.WAVEFRONT_STATUSES`,
        :data:`~scara_course.planning.sampling.SAMPLING_STATUSES`); ``"converged"`` is always success.
    field : Field
        The validated goal, obstacles and gains (the clearances are measured to its obstacles).
    settings : dict
        The settings the planner ran with, by name (a plain mapping, saved by :meth:`to_dict`).
    elapsed : float
        Wall-clock seconds spent planning (clearances not included).
    goal_in_influence : tuple of str
        Which control points lie inside an obstacle's influence at the goal (empty if none).
    backend : str
        The machinery that ran: ``"python"`` or ``"numba"`` (the descent loop), ``"numpy"``
        (the wavefront), ``"ompl"`` (sampling).
    """

    path: np.ndarray
    status: str
    field: Field
    settings: dict
    elapsed: float
    goal_in_influence: tuple[str, ...] = ()
    backend: str = "python"
    _cache: dict = field(default_factory=dict, repr=False)
    # the scalar fields a subclass adds that its to_dict reports too (a class attribute, not a field)
    _SUMMARY_FIELDS: ClassVar[tuple[str, ...]] = ()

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
    def length(self) -> float:
        """The path's joint-space length (:func:`path_length`: its steps summed, angles modulo 2 pi)."""
        return path_length(self.path)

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
            return _path_distances(self.arm, self.path[np.asarray(rows)], self.obstacles, self.field.radii)
        # the whole path is asked for repeatedly by plots; keep it when it is not huge (read-only)
        cached = self._cache.get("distances")
        if cached is None:
            cached = _path_distances(self.arm, self.path, self.obstacles, self.field.radii)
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
        With sizes these are surface distances: the centre distances less each obstacle's
        radius and the body's ``link_radius`` (:attr:`Field.radii`); negative means overlap.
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
            cached.update(_nearest_rows(self.arm, self.path, self.obstacles, missing, self.field.radii))
        return {key: cached[key] for key in keys}

    @property
    def min_body_clearance(self) -> float:
        """Smallest distance between the body and any obstacle along the path (inf if none)."""
        body = self.nearest_rows(("body",))["body"][1]
        return float(body.min()) if body.size else math.inf

    def _outcome(self) -> str:
        return f"{self.status}: {self.iterations:,} steps"

    def summary(self) -> str:
        """One line: status, steps and clearance, for status lines and the CLI."""
        text = self._outcome()
        if len(self.obstacles):
            text += f", min body clearance {self.min_body_clearance:.3f} m"
        return text

    def to_dict(self) -> dict:
        """A JSON-friendly summary (the path itself is left out; it can be long), with a subclass's own figures."""
        return {
            "status": self.status,
            "converged": self.converged,
            "iterations": self.iterations,
            "start": self.start.tolist(),
            "goal": self.goal.tolist(),
            "final": self.final.tolist(),
            "clearance": {k: v.tolist() for k, v in self.clearance.items()},
            "goal_in_influence": list(self.goal_in_influence),
            "elapsed": self.elapsed,
            "settings": dict(self.settings),
            **{name: getattr(self, name) for name in self._SUMMARY_FIELDS},
        }


@dataclass(frozen=True, eq=False)
class Plan(PlanResult):
    """The result of :func:`scara_course.plan`: a descent, with the escape walks it made.

    A :class:`PlanResult` whose ``status`` is one of :data:`DESCENT_STATUSES` (see
    :mod:`scara_course.planning.planner`), its ``backend`` ``"python"`` or ``"numba"``; below are
    the attributes it adds.

    Attributes
    ----------
    escapes : int
        Number of random walks made.
    escape_rows : tuple of int
        Path rows at which each random walk began.
    """

    escapes: int = 0
    escape_rows: tuple[int, ...] = ()
    _SUMMARY_FIELDS: ClassVar[tuple[str, ...]] = ("escapes",)

    def _outcome(self) -> str:
        text = super()._outcome()
        if self.escapes:
            text += f", {self.escapes} escape{'s' if self.escapes != 1 else ''}"
        return text


_COARSE = 64  # rows between the samples of nearest_rows' first pass


def _nearest_rows(arm, path, obstacles, keys, radii=0.0) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Plan.nearest_rows of a path: coarse samples, then the stretches that could hold a nearer row."""
    m = len(obstacles)
    if not m:
        return {key: (np.zeros(0, dtype=int), np.zeros(0)) for key in keys}

    def measure(rows):  # (n, len(keys) M): the keys' distances side by side
        d = _path_distances(arm, path[rows], obstacles, radii)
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
        moved = np.where(
            columns, (reach_o2[rows[1:]] - reach_o2[rows[:-1]])[:, None], (reach[rows[1:]] - reach[rows[:-1]])[:, None]
        ) * (1.0 + 1e-9)  # 1e-9: the sums' rounding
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
    return {key: (nearest_rows[k * m : (k + 1) * m], distances[k * m : (k + 1) * m]) for k, key in enumerate(keys)}


def _path_distances(arm, path, obstacles, radii=0.0, *, reduce=False, chunk=4096):
    """Per-row (or, with reduce, minimum) distances of O2, O3 and the body to each obstacle.

    Surface distances: ``radii`` (each obstacle's radius plus the body's, :attr:`Field.radii`)
    taken off the centre distances.
    """
    m = len(obstacles)
    radii = np.broadcast_to(np.asarray(radii, dtype=float), (m,))
    parts = {"O2": [], "O3": [], "body": [], "segment": []}
    for lo in range(0, len(path), chunk):
        body = arm._eval(body_points_array, path[lo : lo + chunk])  # (n, 5, 3): O2 is row 2, O3 row 4
        d2 = np.linalg.norm(body[:, None, 2, :] - obstacles, axis=-1) - radii
        d3 = np.linalg.norm(body[:, None, 4, :] - obstacles, axis=-1) - radii
        seg = body_distances(body, obstacles) - radii if m else np.zeros((len(body), 4, 0))
        parts["O2"].append(d2.min(axis=0) if reduce else d2)
        parts["O3"].append(d3.min(axis=0) if reduce else d3)
        parts["body"].append(seg.min(axis=1).min(axis=0) if reduce else seg.min(axis=1))
        if not reduce:
            parts["segment"].append(seg.argmin(axis=1))
    if reduce:
        return {k: (np.min(parts[k], axis=0) if m else np.zeros(0)) for k in ("O2", "O3", "body")}
    return {k: np.concatenate(v) for k, v in parts.items()}
