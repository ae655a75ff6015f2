r"""Gradient-descent planning in configuration space, with local-minimum escape.

The report's algorithm, with the ERRATA applied:

.. math:: q_{k+1} = q_k + \alpha\,\frac{\tau(q_k)}{\lVert\tau(q_k)\rVert}
          \quad\text{until}\quad \lVert q_k - q_f\rVert < \varepsilon,

where :math:`\tau = -\nabla_q U` (:func:`scara_course.fields.torque`) and the revolute
joints are compared modulo :math:`2\pi`. Because every step has length :math:`\alpha`,
the tolerance must satisfy :math:`\varepsilon \ge \alpha`; the default is :math:`2\alpha`.

**Joint limits** are enforced by projection (projected gradient descent): at a joint that
sits on a limit, the component of :math:`\tau` pushing into the limit is dropped before the
step is normalised, and after each step every joint is clipped to its limits (the quill
stops at the floor). The path never leaves the box, and an arm pressed against a limit
slides along it at full step length instead of creeping.

**Stuck detection** (Spong et al.): every ``stuck_window`` steps the planner compares the
configuration with the one ``stuck_window`` steps earlier; when the net progress is below
``stuck_progress`` (as a fraction of the distance walked, ``stuck_window * alpha``) the
descent is oscillating in a local minimum and stops with ``status="local_minimum"``.

**Escape** (``escape=True``): a random walk in the style of Barraquand and Latombe,
seeded by ``seed`` so it is reproducible: ``walk_steps`` steps, each joint moved by a
uniform random amount in ``[-walk_size, walk_size]``; a step that leaves the joint limits
or brings the body within ``contact`` of an obstacle is redrawn. Then descent resumes.
At most ``max_escapes`` walks are made.

Statuses
--------
``"converged"``
    Reached the goal within ``eps``.
``"local_minimum"``
    Stuck away from the goal (after ``max_escapes`` walks, if escaping).
``"goal_in_influence"``
    Stuck, and the goal lies inside some obstacle's radius of influence: the goal is not a
    minimum of the potential, so descent cannot arrive (a :class:`GoalInfluenceWarning` is
    also issued when planning starts).
``"max_iterations"``
    ``max_iters`` steps taken without either of the above.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from . import _descent
from ._checks import _caller_stacklevel, check_configuration, check_int, check_scalar
from .errors import CollisionError, GoalInfluenceWarning, InputTypeError, InputValueError
from .fields import Field, make_field
from .geometry import body_distances
from .kinematics import joint_difference

__all__ = ["STATUSES", "Plan", "plan", "plan_many"]

STATUSES = ("converged", "local_minimum", "goal_in_influence", "max_iterations")
SEGMENT_NAMES = ("column", "link 1", "link 2", "quill")
BACKENDS = ("auto", "python", "numba")
MAX_ITERS = 10_000_000  # the path buffer is allocated up front: 10 million steps is 240 MB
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
        four segments: base column, link 1, link 2 and the quill.
        """
        cached = self._cache.get("distances")
        if cached is not None and len(self.obstacles):
            return {key: cached[key].min(axis=0) for key in ("O2", "O3", "body")}
        return _path_distances(self.arm, self.path, self.obstacles, reduce=True)

    @property
    def min_body_clearance(self) -> float:
        """Smallest distance between the body and any obstacle along the path (inf if none)."""
        body = self.clearance["body"]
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


def _path_distances(arm, path, obstacles, *, reduce=False, chunk=4096):
    """Per-row (or, with reduce, minimum) distances of O2, O3 and the body to each obstacle."""
    m = len(obstacles)
    parts = {"O2": [], "O3": [], "body": [], "segment": []}
    for lo in range(0, len(path), chunk):
        body = arm._eval(_body_points, path[lo:lo + chunk])  # (n, 5, 3): O2 is row 2, O3 row 4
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


def _body_points(*args):
    from ._generated import body_points_array

    return body_points_array(*args)


# -- checks shared with plan_many ------------------------------------------------------------
def check_collision(field_: Field, q: np.ndarray, name: str, contact: float) -> None:
    """Raise :class:`CollisionError` if the body at q is within ``contact`` of an obstacle."""
    if not len(field_.obstacles):
        return
    seg = body_distances(field_.arm._eval(_body_points, q), field_.obstacles)  # (4, M)
    near = seg.min(axis=0)
    hit = np.flatnonzero(near <= contact)
    if hit.size:
        b = int(hit[np.argmin(near[hit])])
        part = SEGMENT_NAMES[int(seg[:, b].argmin())]
        raise CollisionError(
            f"{name} puts the arm's {part} at {near[b]:.3g} m from obstacle b{b + 1} at "
            f"{field_.obstacles[b].tolist()} (contact distance {contact:g} m): {name} is in collision")


def goal_influence(field_: Field) -> tuple[str, ...]:
    """Control points that lie inside an obstacle's influence at the goal, with a description."""
    obstacles, rho0 = field_.obstacles, field_.rho0
    if not len(obstacles):
        return ()
    found = []
    for label, point in (("O2", field_.goal_origins[0]), ("O3", field_.goal_origins[1])):
        dist = np.linalg.norm(point - obstacles, axis=-1)
        for b in np.flatnonzero(dist <= rho0):
            found.append(f"{label} is {dist[b]:.3f} m from b{b + 1} (rho0 = {rho0[b]:g} m)")
    if field_.control_points == "links":
        seg = body_distances(field_.arm._eval(_body_points, field_.goal), obstacles)[1:]  # moving links
        for b in np.flatnonzero((seg <= rho0).any(axis=0)):
            part = SEGMENT_NAMES[1 + int(seg[:, b].argmin())]
            found.append(f"the {part} is {seg[:, b].min():.3f} m from b{b + 1} (rho0 = {rho0[b]:g} m)")
    return tuple(found)


def check_settings(alpha, eps, max_iters, escape, seed, max_escapes, walk_steps, walk_size, stuck_window,
                   stuck_progress, contact, backend) -> dict:
    """Validate the descent settings; return them as a dict of plain Python values."""
    alpha = check_scalar(alpha, "alpha", low=0.0, low_inclusive=False)
    eps = 2.0 * alpha if eps is None else check_scalar(eps, "eps", low=0.0, low_inclusive=False)
    if eps < alpha:
        raise InputValueError(
            f"eps = {eps:g} is smaller than alpha = {alpha:g}: with normalised steps of length alpha "
            f"the loop could step over the goal forever; use eps >= alpha (default 2 * alpha)")
    if not isinstance(escape, (bool, np.bool_)):
        raise InputTypeError(f"escape must be True or False, got {escape!r}")
    if backend not in BACKENDS:
        raise InputValueError(f"backend must be one of {', '.join(map(repr, BACKENDS))}; got {backend!r}")
    return {
        "alpha": alpha,
        "eps": eps,
        "max_iters": check_int(max_iters, "max_iters", low=1, high=MAX_ITERS),
        "escape": bool(escape),
        "seed": check_int(seed, "seed", low=0),
        "max_escapes": check_int(max_escapes, "max_escapes", low=0),
        "walk_steps": check_int(walk_steps, "walk_steps", low=1),
        "walk_size": check_scalar(walk_size, "walk_size", low=0.0, low_inclusive=False),
        "stuck_window": check_int(stuck_window, "stuck_window", low=2),
        "stuck_progress": check_scalar(stuck_progress, "stuck_progress", low=0.0, high=1.0),
        "contact": check_scalar(contact, "contact", low=0.0),
        "backend": backend,
    }


def _kernel(backend: str):
    """(name, descend_many) of a backend: the compiled kernel for "numba" (and "auto" when it can)."""
    if backend in ("auto", "numba"):
        from . import _fast

        if _fast.available():
            try:
                return "numba", _fast.kernel()
            except Exception:
                if backend == "numba":
                    raise
                # "auto" promises a plan: a numba that cannot compile the loop is a numba not there
                warnings.warn(f"{_fast.unavailable_reason()}; planning in pure Python instead", UserWarning,
                              stacklevel=_caller_stacklevel())
        if backend == "numba":
            raise InputValueError(f"backend='numba' needs numba, which is not available here "
                                  f"({_fast.unavailable_reason()}): pip install 'scara-course[fast]'")
    return "python", _descent.descend_many


def _kernel_arguments(field_: Field, settings: dict):
    """The constant arguments of :func:`_descent.descend` for a field, in order."""
    arm = field_.arm
    lims = arm.limits
    (gx2, gy2, gz2), (gx3, gy3, gz3) = field_.goal_origins
    switch = math.inf if field_.switch_distance is None else field_.switch_distance
    # how far any point of the arm can move in one step of joint-space length alpha
    speed = math.sqrt((arm.a1 + arm.a2) ** 2 + arm.a2**2 + 1.0)
    rho_min = float(field_.rho0.min()) if len(field_.obstacles) else 1.0
    # bounded, so that a tiny alpha cannot overflow the compiled loop's integers
    refresh = max(1, int(min(0.5 * rho_min / (settings["alpha"] * speed), MAX_ITERS)))
    margin = refresh * settings["alpha"] * speed
    return dict(
        a1=arm.a1, a2=arm.a2, d1=arm.d1,
        lo1=lims[0, 0], hi1=lims[0, 1], lo2=lims[1, 0], hi2=lims[1, 1], lo3=lims[2, 0], hi3=lims[2, 1],
        gx2=gx2, gy2=gy2, gz2=gz2, gx3=gx3, gy3=gy3, gz3=gz3,
        zeta2=field_.zeta[0], zeta3=field_.zeta[1], switch=switch,
        eta2=field_.eta[0], eta3=field_.eta[1], eta_body=field_.eta_body,
        links=field_.control_points == "links", refresh=refresh, margin=margin,
        alpha=settings["alpha"], eps=settings["eps"], window=settings["stuck_window"],
        min_progress=settings["stuck_progress"] * settings["stuck_window"] * settings["alpha"],
    )


def _random_walk(field_: Field, q: np.ndarray, settings: dict, rng: np.random.Generator, steps_left: int):
    """A seeded random walk from q that stays within the limits and out of collision."""
    arm, obstacles = field_.arm, field_.obstacles
    size, contact = settings["walk_size"], settings["contact"]
    walk = []
    for _ in range(min(settings["walk_steps"], steps_left)):
        for _attempt in range(20):
            candidate = q + rng.uniform(-size, size, 3)
            if not arm.within_limits(candidate):
                continue
            if len(obstacles):
                body = arm._eval(_body_points, candidate)
                if body_distances(body, obstacles).min() <= contact:
                    continue
            q = candidate
            walk.append(q)
            break
    return walk


def plan(start, goal, obstacles=(), *, arm=None, zeta=(3.0, 2.5), eta=(0.5, 0.5), rho0=0.2, alpha=1e-4,
         eps=None, max_iters=200_000, control_points="origins", escape=False, seed=0, switch_distance=None,
         eta_body=0.5, max_escapes=10, walk_steps=100, walk_size=0.02, stuck_window=200, stuck_progress=0.1,
         contact=1e-3, backend="auto") -> Plan:
    r"""Plan a path from start to goal by normalised gradient descent on the potential.

    Parameters
    ----------
    start, goal : array_like, shape (3,)
        Configurations (theta1, theta2, d3); both must be within the arm's joint limits and
        out of collision.
    obstacles : array_like, shape (M, 3)
        Point obstacles; ``()`` for none.
    arm : Scara, optional
        Default ``Scara()``.
    zeta, eta : (float, float)
        Attractive and repulsive gains of O2 and O3.
    rho0 : float or array_like, shape (M,)
        Radius of influence.
    alpha : float
        Step length in joint space (> 0).
    eps : float, optional
        Stop when :math:`\lVert q - q_f\rVert < \varepsilon`; default ``2 * alpha``; must be >= alpha.
    max_iters : int
        Most steps taken (>= 1).
    control_points : {"origins", "links"}
        ``"links"`` adds floating repulsive control points on the body (Spong).
    escape : bool
        Escape local minima by seeded random walks.
    seed : int
        Seed of the random walks.
    switch_distance : float, optional
        Use Spong's combined parabolic/conic attractive well, switching at this distance.
    eta_body : float
        Repulsive gain of the floating control points.
    max_escapes, walk_steps, walk_size : int, int, float
        Bound on the number of walks, their length in steps and the size of a step.
    stuck_window, stuck_progress : int, float
        Stuck test: net progress over ``stuck_window`` steps below ``stuck_progress`` of the
        distance walked.
    contact : float
        Distance at which a point obstacle counts as touching the body.
    backend : {"auto", "python", "numba"}
        ``"auto"`` uses the compiled loop when numba is installed; both give identical paths.

    Returns
    -------
    Plan

    Raises
    ------
    InputValueError, InputTypeError
        A bad argument; the message names it.
    JointLimitError
        start or goal beyond the joint limits.
    CollisionError
        start or goal with the body on an obstacle.
    """
    field_ = make_field(goal, obstacles, arm=arm, zeta=zeta, eta=eta, rho0=rho0, switch_distance=switch_distance,
                        control_points=control_points, eta_body=eta_body)
    settings = check_settings(alpha, eps, max_iters, escape, seed, max_escapes, walk_steps, walk_size,
                              stuck_window, stuck_progress, contact, backend)
    settings["control_points"] = control_points
    start = check_configuration(start, "start", allow_batch=False)
    field_.arm.check_limits(start, "start")
    field_.arm.check_limits(field_.goal, "goal")
    check_collision(field_, start, "start", settings["contact"])
    check_collision(field_, field_.goal, "goal", settings["contact"])
    influence = goal_influence(field_)
    if influence:
        warnings.warn(
            "the goal lies inside an obstacle's radius of influence (" + "; ".join(influence)
            + "): it is no longer a minimum of the potential, so descent cannot arrive there",
            GoalInfluenceWarning, stacklevel=_caller_stacklevel())
    return _run(field_, settings, start, influence)


def _run(field_: Field, settings: dict, start: np.ndarray, influence: tuple[str, ...]) -> Plan:
    """Descend (and escape) from a checked start: a batch of one (see :func:`scara_course.batch.run`)."""
    from .batch import run

    return run([field_], settings, [start], [influence])[0]


def distance_to_goal(plan_: Plan) -> float:
    """Joint-space distance from the plan's last configuration to its goal (angles wrapped)."""
    return float(np.linalg.norm(joint_difference(plan_.final, plan_.goal)))


from .batch import plan_many  # noqa: E402  (batch builds on the definitions above)
