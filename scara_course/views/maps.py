r"""The numbers behind the pictures: potential grids, grid minima, frames, closest approaches.

:mod:`scara_course.views.plotting` draws; this module computes what it draws, so every plot
can be checked by a test without looking at pixels. Nothing here types a formula of its
own: potentials come from :mod:`scara_course.planning.fields`, frames from
:func:`scara_course.arm.symbolic.cumulative_transforms`, distances from
:mod:`scara_course.arm.geometry` and :meth:`scara_course.Plan.distances`.

* :func:`cspace_grid` -- the total potential :math:`U(\theta_1, \theta_2, d_3)` over a
  :math:`(\theta_1, \theta_2)` grid at a fixed quill stroke :math:`d_3`;
* :func:`grid_minima` -- the grid points lower than all eight neighbours;
* :func:`workspace_grid` -- the repulsive potential of a point at :math:`(x, y, z)` on a
  horizontal plane :math:`z = \text{const}`;
* :func:`frame_transforms` -- the numeric DH frames :math:`T_0^i(q)` for frame triads;
* :func:`closest_approach` -- where along a plan the body comes nearest each obstacle.
"""

from __future__ import annotations

import dataclasses
import math
import weakref
from dataclasses import dataclass

import numpy as np

from .._validation import validate_configuration, validate_int, validate_scalar
from ..arm import _generated as gen
from ..arm.geometry import body_distances, closest_on_segment
from ..arm.kinematics import Scara, wrap_angle
from ..errors import InputTypeError, InputValueError
from ..planning.fields import Field, repulsive_potential

__all__ = [
    "Approach",
    "CSpaceGrid",
    "WorkspaceGrid",
    "closest_approach",
    "confirm_minimum",
    "cspace_grid",
    "default_slice_height",
    "field_of",
    "frame_transforms",
    "grid_minima",
    "split_wrapped",
    "workspace_grid",
]

FULL_TURN = (-math.pi, math.pi)
_CHUNK = 20_000  # grid points per field evaluation: bounds the (N, M, 3) temporaries


def field_of(source) -> Field:
    """The validated :class:`~scara_course.planning.fields.Field` of a plan, a scenario or a field.

    Parameters
    ----------
    source : Plan, Scenario or Field

    Returns
    -------
    Field
    """
    if isinstance(source, Field):
        return source
    # a Plan's field, or a Scenario's (maps sits below both, so it asks rather than imports them)
    field_ = getattr(source, "field", None)
    if isinstance(field_, Field):
        return field_
    raise InputTypeError(f"source must be a Plan, a Scenario or a Field, got {type(source).__name__}")


def _range(value, name: str) -> tuple[float, float]:
    try:
        low, high = value
    except (TypeError, ValueError):
        raise InputValueError(f"{name} must be a pair (low, high), got {value!r}") from None
    low = validate_scalar(low, f"{name}[0]")
    high = validate_scalar(high, f"{name}[1]")
    if not low < high:
        raise InputValueError(f"{name} must satisfy low < high, got ({low:g}, {high:g})")
    return low, high


def _axis(span: tuple[float, float], n: int, periodic: bool) -> np.ndarray:
    # a periodic axis leaves out its end point, which is its first point again
    return np.linspace(span[0], span[1], n, endpoint=not periodic)


@dataclass(frozen=True)
class CSpaceGrid:
    """The total potential on a (theta1, theta2) grid at fixed d3 (see :func:`cspace_grid`).

    Attributes
    ----------
    theta1 : ndarray, shape (n,)
        Grid of theta1 (columns of ``potential``), radians.
    theta2 : ndarray, shape (n,)
        Grid of theta2 (rows of ``potential``), radians.
    d3 : float
        The fixed quill stroke.
    potential : ndarray, shape (n, n)
        ``potential[i, j] = U(theta1[j], theta2[i], d3)`` (rows theta2, as ``imshow`` wants).
    periodic : (bool, bool)
        Whether the theta1 and theta2 axes each span a full turn (their ends are neighbours).
    field : Field
        The field evaluated (used to confirm grid minima by zooming in).
    """

    theta1: np.ndarray
    theta2: np.ndarray
    d3: float
    potential: np.ndarray
    periodic: tuple[bool, bool]
    field: Field = dataclasses.field(repr=False, compare=False, default=None)

    @property
    def spacing(self) -> tuple[float, float]:
        """Grid steps (h1, h2) in theta1 and theta2, radians."""
        return (float(self.theta1[1] - self.theta1[0]), float(self.theta2[1] - self.theta2[0]))

    def minima(self, *, confirm: bool = True) -> np.ndarray:
        """The slice's local minima, shape (K, 3): (theta1, theta2, d3) rows.

        Parameters
        ----------
        confirm : bool
            Keep only grid minima that survive :func:`confirm_minimum` (zooming in on finer
            grids), and return their refined position. Without it, every grid point lower than
            its eight neighbours is returned; along a narrow curved valley (the rim of a
            radius of influence) the coarse grid reports chains of such points that are not
            minima at all.
        """
        rows_cols = grid_minima(self.potential, periodic=(self.periodic[1], self.periodic[0]))
        found = np.column_stack(
            [self.theta1[rows_cols[:, 1]], self.theta2[rows_cols[:, 0]], np.full(len(rows_cols), self.d3)]
        )
        if not confirm:
            return found
        kept = [confirm_minimum(self.field, q, self.spacing) for q in found]
        return np.array([q for q in kept if q is not None]).reshape(-1, 3)


def cspace_grid(source, *, d3=None, n: int = 200, theta1=FULL_TURN, theta2=FULL_TURN) -> CSpaceGrid:
    r"""Total potential :math:`U(\theta_1, \theta_2, d_3)` over a grid of the two angles.

    Parameters
    ----------
    source : Plan, Scenario or Field
        Goal, obstacles and gains (see :func:`field_of`).
    d3 : float, optional
        The fixed quill stroke; default the goal's.
    n : int
        Grid points per angle (>= 3).
    theta1, theta2 : (float, float)
        Angle ranges in radians; default a full turn each, :math:`[-\pi, \pi)`.

    Returns
    -------
    CSpaceGrid
        ``potential`` has shape (n, n), rows theta2, columns theta1.
    """
    field = field_of(source)
    n = validate_int(n, "n", low=3)
    span1, span2 = _range(theta1, "theta1"), _range(theta2, "theta2")
    d3 = float(field.goal[2]) if d3 is None else validate_scalar(d3, "d3")
    periodic = tuple(math.isclose(s[1] - s[0], 2 * math.pi) for s in (span1, span2))
    t1 = _axis(span1, n, periodic[0])
    t2 = _axis(span2, n, periodic[1])
    T1, T2 = np.meshgrid(t1, t2)  # (n, n), rows theta2
    q = np.column_stack([T1.ravel(), T2.ravel(), np.full(T1.size, d3)])
    validate_configuration(q, "grid")
    values = np.concatenate([field.potential(q[lo : lo + _CHUNK]) for lo in range(0, len(q), _CHUNK)])
    return CSpaceGrid(t1, t2, d3, values.reshape(T1.shape), periodic, field)


def confirm_minimum(field: Field, q, spacing, *, levels: int = 6, points: int = 11):
    """Refine a grid minimum of the (theta1, theta2) slice, or reject it.

    Evaluates the potential on a ``points`` x ``points`` patch spanning one grid step either
    side of q, moves to the patch's lowest point and zooms in (each level the patch shrinks
    to four fine steps), ``levels`` times. A true minimum stays strictly inside every patch;
    a point on a sloping valley floor soon finds its patch's lowest point on the border.

    Parameters
    ----------
    field : Field
    q : array_like, shape (3,)
        The grid minimum; d3 stays fixed.
    spacing : (float, float)
        The grid steps in theta1 and theta2.
    levels, points : int

    Returns
    -------
    ndarray, shape (3,), or None
        The refined minimum, or None if q is not one.
    """
    q = np.asarray(q, dtype=float)
    centre = q[:2].copy()
    half = np.asarray(spacing, dtype=float)
    offsets = np.linspace(-1.0, 1.0, points)
    for _ in range(levels):
        A, B = np.meshgrid(centre[0] + offsets * half[0], centre[1] + offsets * half[1])
        patch = np.column_stack([A.ravel(), B.ravel(), np.full(A.size, q[2])])
        i, j = np.unravel_index(np.argmin(field.potential(patch)), A.shape)
        if not (0 < i < points - 1 and 0 < j < points - 1):
            return None
        centre = np.array([A[i, j], B[i, j]])
        half = half * 4.0 / (points - 1)
    return np.array([centre[0], centre[1], q[2]])


def grid_minima(values, *, periodic=(False, False)) -> np.ndarray:
    """Indices of the grid points strictly lower than all eight neighbours.

    On a non-periodic edge a missing neighbour does not count against a point, so a
    minimum on the border of the grid is reported (it may be a minimum of the cut only).

    Parameters
    ----------
    values : array_like, shape (R, C)
    periodic : (bool, bool)
        Whether rows (axis 0) and columns (axis 1) wrap around.

    Returns
    -------
    ndarray of int, shape (K, 2)
        (row, column) of each minimum, in row-major order.
    """
    u = np.asarray(values, dtype=float)
    if u.ndim != 2 or min(u.shape) < 3:
        raise InputValueError(f"values has shape {u.shape}; expected a 2-D grid of at least 3 x 3")
    pad = np.pad(u, 1, mode="constant", constant_values=np.inf)
    if periodic[0]:
        pad[0, 1:-1], pad[-1, 1:-1] = u[-1], u[0]
    if periodic[1]:
        pad[1:-1, 0], pad[1:-1, -1] = u[:, -1], u[:, 0]
    if periodic[0] and periodic[1]:
        pad[0, 0], pad[0, -1], pad[-1, 0], pad[-1, -1] = u[-1, -1], u[-1, 0], u[0, -1], u[0, 0]
    rows, cols = u.shape
    lower = np.ones(u.shape, dtype=bool)
    for dr in (-1, 0, 1):
        for dc in (-1, 0, 1):
            if dr or dc:
                lower &= u < pad[1 + dr : 1 + dr + rows, 1 + dc : 1 + dc + cols]
    return np.argwhere(lower)


def split_wrapped(angles, span=FULL_TURN) -> np.ndarray:
    """Wrap a path of angle pairs into ``span`` and break it (NaN row) where it wraps around.

    Parameters
    ----------
    angles : array_like, shape (K, 2)
        (theta1, theta2) along a path, radians, unwrapped.
    span : (float, float)
        A full turn, default :math:`[-\\pi, \\pi)`.

    Returns
    -------
    ndarray, shape (K + J, 2)
        The wrapped path with a NaN row at each of its J jumps, ready for ``ax.plot``.
    """
    a = np.asarray(angles, dtype=float)
    wrapped = wrap_angle(a - span[0] - math.pi) + span[0] + math.pi
    jumps = np.flatnonzero(np.any(np.abs(np.diff(wrapped, axis=0)) > math.pi, axis=1)) + 1
    return np.insert(wrapped, jumps, np.nan, axis=0)


def default_slice_height(field: Field) -> float:
    """The z of the default workspace slice: the obstacles' mean height, else half of d1.

    For the report's obstacles (z = 0.248, 0.2, 0) this is 0.149, a plane that cuts all three
    spheres of influence.

    Parameters
    ----------
    field : Field

    Returns
    -------
    float
    """
    if len(field.obstacles):
        return float(field.obstacles[:, 2].mean())
    return 0.5 * field.arm.d1


@dataclass(frozen=True)
class WorkspaceGrid:
    """The repulsive potential on a horizontal plane (see :func:`workspace_grid`).

    Attributes
    ----------
    x, y : ndarray, shape (n,)
        Grid coordinates (columns and rows of ``potential``).
    z : float
        Height of the plane.
    potential : ndarray, shape (n, n)
        ``potential[i, j] = U_rep(x[j], y[i], z)``.
    eta : float
        The repulsive gain used.
    """

    x: np.ndarray
    y: np.ndarray
    z: float
    potential: np.ndarray
    eta: float


def workspace_grid(source, *, z=None, n: int = 200, half_width=None, eta=None) -> WorkspaceGrid:
    r"""Repulsive potential :math:`\sum_b \tfrac12\eta(1/\rho_b - 1/\rho_0)^2` of a point on the plane z.

    Parameters
    ----------
    source : Plan, Scenario or Field
    z : float, optional
        Height of the plane; default :func:`default_slice_height`.
    n : int
        Grid points per axis (>= 3).
    half_width : float, optional
        Half-width of the square grid; default 1.1 (a1 + a2), the reach plus a margin. (Across
        the package ``extent`` means matplotlib's (x min, x max, y min, y max), as in
        :attr:`scara_course.planning.sweeps.ObstacleSweep.extent`.)
    eta : float, optional
        Repulsive gain; default that of O3 (``field.eta[1]``).

    Returns
    -------
    WorkspaceGrid
    """
    field = field_of(source)
    n = validate_int(n, "n", low=3)
    z = default_slice_height(field) if z is None else validate_scalar(z, "z")
    if half_width is None:
        half = 1.1 * field.arm.reach[1]
    else:
        half = validate_scalar(half_width, "half_width", low=0.0, low_inclusive=False)
    eta = field.eta[1] if eta is None else validate_scalar(eta, "eta", low=0.0)
    x = np.linspace(-half, half, n)
    X, Y = np.meshgrid(x, x)
    points = np.stack([X, Y, np.full_like(X, z)], axis=-1)
    values = (
        repulsive_potential(points, field.obstacles, eta, field.rho0) if len(field.obstacles) else np.zeros(X.shape)
    )
    return WorkspaceGrid(x, x.copy(), z, values, eta)


def frame_transforms(arm: Scara, q) -> np.ndarray:
    """The DH frames of one configuration: homogeneous transforms :math:`T_0^0 \\ldots T_0^3`.

    Printed from :func:`scara_course.arm.symbolic.cumulative_transforms` into the generated
    kinematics, like every other formula (no SymPy at run time).

    Parameters
    ----------
    arm : Scara
    q : array_like, shape (3,)

    Returns
    -------
    ndarray, shape (4, 4, 4)
        ``[i]`` is :math:`T_0^i`: rotation ``[i, :3, :3]`` (columns are the frame's x, y, z
        axes in the base frame), origin ``[i, :3, 3]``.
    """
    if not isinstance(arm, Scara):
        raise InputTypeError(f"arm must be a scara_course.Scara, got {type(arm).__name__}")
    q = validate_configuration(q, "q", allow_batch=False)
    return arm._eval(gen.frames_array, q).reshape(4, 4, 4)


@dataclass(frozen=True)
class Approach:
    """Where the body comes closest to one obstacle along a plan.

    Attributes
    ----------
    obstacle : int
        Index of the obstacle.
    row : int
        Path row of the closest approach.
    segment : int
        Nearest body segment there (0 column, 1 link 1, 2 link 2, 3 quill).
    point : ndarray, shape (3,)
        The point of the body nearest the obstacle.
    distance : float
        Its distance to the obstacle (equals ``plan.clearance["body"][obstacle]``).
    """

    obstacle: int
    row: int
    segment: int
    point: np.ndarray
    distance: float


def closest_approach(plan) -> list[Approach]:
    """For each obstacle, the row, segment and body point of the plan's closest approach.

    Parameters
    ----------
    plan : Plan

    Returns
    -------
    list of Approach
        One per obstacle, in obstacle order (empty without obstacles).
    """
    obstacles = plan.obstacles
    if not len(obstacles):
        return []
    cached = _last_approach.get("plan")
    if cached is not None and cached() is plan:
        # a plan is immutable, and the explorer's two panels both ask for the same one
        return list(_last_approach["result"])
    rows, distances = plan.nearest_rows(("body",))["body"]
    out = []
    for b, row in enumerate(rows):
        body = plan.arm.body_points(plan.path[row])
        segment = int(body_distances(body, obstacles[b : b + 1])[:, 0].argmin())
        _, point = closest_on_segment(obstacles[b], body[segment], body[segment + 1])
        out.append(Approach(b, int(row), segment, point, float(distances[b])))
    _last_approach.update(plan=weakref.ref(plan), result=tuple(out))
    return out


_last_approach: dict = {}  # the last plan (a weak reference) and its approaches
