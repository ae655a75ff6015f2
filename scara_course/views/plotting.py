r"""Pictures of the arm, its plans and its potential fields (matplotlib only).

Every function draws into an axes you pass or, without one, into a new pyplot figure,
and returns the figure (``plot_*``, :func:`potential_map`) or the artists it made
(``draw_*``, :func:`cspace_map`, :func:`workspace_slice`). Nothing here calls
``plt.show()`` or closes a figure it did not open, so the same calls work on Agg (scripts,
tests, the command line), with ``%matplotlib inline`` and with ipympl. The numbers behind
the pictures (grids, minima, frames, closest approaches) come from :mod:`scara_course.views.maps`.

Units: lengths in metres, angles in radians.

* :func:`draw_arm` -- one configuration in 3D: column, links, quill, joints, origins, DH frames;
* :func:`draw_trajectory`, :func:`plot_cycloidal` -- the arm along a joint-space trajectory
  (the report's forward-kinematics figure and its inverse-kinematics twin);
* :func:`plot_plan` -- start, ghosted goal, snapshots, traces of O2 and O3, obstacles with
  their spheres of influence, the body's closest approach to each obstacle;
* :func:`plot_joints`, :func:`plot_clearance` -- joint values and distances against step;
* :func:`potential_map` (:func:`cspace_map`, :func:`workspace_slice`) -- the potential over
  the (theta1, theta2) plane and the repulsive field on a horizontal plane of the workspace;
* :func:`animate`, :func:`save_gif` -- a frame-bounded animation and its GIF (Pillow, no ffmpeg).
"""

from __future__ import annotations

import math
import pathlib

import matplotlib.pyplot as plt
import numpy as np
from matplotlib import colors as mcolors
from matplotlib.animation import FuncAnimation, PillowWriter
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.ticker import MaxNLocator

from .._validation import validate_choice, validate_configuration, validate_int
from ..arm.geometry import SEGMENT_LABELS, SEGMENTS
from ..arm.kinematics import Scara, joint_difference
from ..errors import InputTypeError, InputValueError
from ..motion.trajectory import cycloidal
from ..planning.plans import PlanResult
from ..planning.scenarios import REPORT_GOAL, REPORT_START, Scenario
from . import maps

__all__ = [
    "animate",
    "animation_rows",
    "cspace_map",
    "draw_arm",
    "draw_obstacles",
    "draw_trajectory",
    "plot_clearance",
    "plot_cycloidal",
    "plot_joints",
    "plot_plan",
    "potential_map",
    "save_gif",
    "workspace_slice",
]

START_COLOR = "C0"
FINAL_COLOR = "C9"
GHOST_COLOR = "0.35"
O2_COLOR = "C4"
O3_COLOR = "C2"
FRAME_ARM_COLOR = "0.25"
FRAME_COLORS = ("tab:red", "tab:green", "tab:blue")  # x, y, z
CLOSEST_COLOR = "#e7298a"  # magenta: no obstacle, trace or snapshot uses it
OBSTACLE_COLORS = ("C3", "C1", "C5", "C6", "C8", "C7")
_SUBSCRIPTS = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
_MAX_LINE_POINTS = 4000  # a 60,000-step path drawn as a line needs no more points than this


# -- helpers ---------------------------------------------------------------------------------
def _validate_plan(plan, name: str = "plan"):
    if not isinstance(plan, PlanResult):
        raise InputTypeError(
            f"{name} must be a plan (a scara_course.Plan from plan() or Scenario.plan(), or "
            f"another planner's PlanResult), "
            f"got {type(plan).__name__}"
        )
    return plan


def _artists_dict(artists) -> dict:
    if not isinstance(artists, dict):
        raise InputTypeError(f"artists must be a dict to fill with the drawn artists, got {type(artists).__name__}")
    return artists


def _root(ax) -> Figure:
    fig = ax.figure
    return fig if isinstance(fig, Figure) else fig.figure


def _axes(ax, *, projection=None, figsize=(7.0, 5.5)):
    """(figure, axes): the given axes, or a new pyplot figure with one axes."""
    if ax is not None:
        if projection == "3d" and getattr(ax, "name", "") != "3d":
            raise InputValueError("ax must be a 3D axes: fig.add_subplot(projection='3d')")
        return _root(ax), ax
    fig = plt.figure(figsize=figsize, layout="constrained")
    return fig, fig.add_subplot(projection=projection)


def _rows(n_rows: int, max_points: int = _MAX_LINE_POINTS) -> np.ndarray:
    """Evenly spaced row indices 0 .. n_rows - 1, at most max_points, both ends included."""
    if n_rows <= max_points:
        return np.arange(n_rows)
    return np.unique(np.linspace(0, n_rows - 1, max_points).round().astype(int))


def _obstacle_color(b: int) -> str:
    return OBSTACLE_COLORS[b % len(OBSTACLE_COLORS)]


def _mm(distance: float) -> str:
    return f"{1000 * distance:.1f} mm" if distance < 0.1 else f"{1000 * distance:.0f} mm"


def _fit_3d(ax, points, *, margin=0.05) -> None:
    """Limits around points with equal scale on x, y, z (spheres look round), floor at z <= 0."""
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    low = pts.min(axis=0) - margin
    high = pts.max(axis=0) + margin
    low[2] = min(low[2], 0.0)
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_zlim(low[2], high[2])
    # equal scale on the three axes makes the arm look flat; zoom in to use the space
    ax.set_box_aspect(tuple(high - low), zoom=1.05)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(4))  # fewer ticks: readable, and 3D text is slow to draw
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")


def _sphere(center, radius, n=18):
    u = np.linspace(0.0, 2.0 * np.pi, n)
    v = np.linspace(0.0, np.pi, n // 2 + 1)
    return (
        center[0] + radius * np.outer(np.cos(u), np.sin(v)),
        center[1] + radius * np.outer(np.sin(u), np.sin(v)),
        center[2] + radius * np.outer(np.ones_like(u), np.cos(v)),
    )


# -- the arm -------------------------------------------------------------------------------
def draw_arm(
    ax,
    arm,
    q,
    *,
    frames=False,
    labels=True,
    color=None,
    alpha=1.0,
    linewidth=3.0,
    label=None,
    linestyle="-",
    frame_length=0.12,
) -> dict:
    """Draw the arm at one configuration on a 3D axes.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.Axes3D
    arm : Scara
    q : array_like, shape (3,)
        Configuration (theta1, theta2, d3).
    frames : bool
        Draw the DH frame triads (x red, y green, z blue) of frames 0..3, computed from
        :func:`scara_course.arm.symbolic.cumulative_transforms` (:func:`scara_course.views.maps.frame_transforms`).
    labels : bool
        Label the origins O0 = O1 (base), O2 and O3 (tool).
    color : color, optional
        Colour of the moving links; default ``"C0"``, or neutral dark grey when ``frames``
        is set (the red, green and blue triads must stand out). The base column is dark grey.
    alpha : float
        Opacity (a ghost arm uses about 0.3).
    linewidth : float
        Width of the links; the column is drawn twice as wide, the quill at two thirds.
    label : str, optional
        Legend label (put on link 1).
    linestyle : str
    frame_length : float
        Length of the frame axes, metres.

    Returns
    -------
    dict
        ``"column"``, ``"link1"``, ``"link2"``, ``"quill"``, ``"joints"`` (Line3D each),
        ``"labels"`` (list of Text: O0 = O1, O2, O3), ``"frames"`` (list of Line3D, three per
        frame), ``"frame_labels"`` (list of Text: the axis names and the joint at the top of
        the column).

    Notes
    -----
    An axes without axis labels gets "x (m)", "y (m)", "z (m)".
    """
    if not isinstance(arm, Scara):
        raise InputTypeError(f"arm must be a scara_course.Scara, got {type(arm).__name__}")
    pts = arm.body_points(validate_configuration(q, "q", allow_batch=False))  # (5, 3)
    if color is None:
        color = FRAME_ARM_COLOR if frames else START_COLOR
    style = dict(alpha=alpha, linestyle=linestyle, solid_capstyle="round")
    out = {
        "column": ax.plot(*pts[0:2].T, color="0.3", linewidth=2 * linewidth, **style)[0],
        "link1": ax.plot(*pts[1:3].T, color=color, linewidth=linewidth, label=label, **style)[0],
        "link2": ax.plot(*pts[2:4].T, color=color, linewidth=linewidth, **style)[0],
        "quill": ax.plot(*pts[3:5].T, color=color, linewidth=2 * linewidth / 3, **style)[0],
        "joints": ax.plot(
            *pts[[1, 2, 3]].T,
            linestyle="none",
            marker="o",
            markersize=1.6 * linewidth,
            markerfacecolor="white",
            markeredgecolor=color,
            alpha=alpha,
        )[0],
        "labels": [],
        "frames": [],
        "frame_labels": [],
    }
    if not (ax.get_xlabel() or ax.get_ylabel()):
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_zlabel("z (m)")
    if labels:
        for text, p in (("$O_0 = O_1$", pts[0]), ("$O_2$", pts[2]), ("$O_3$", pts[4])):
            out["labels"].append(
                ax.text(p[0] - 0.02, p[1], p[2] + 0.02, text, fontsize=9, alpha=alpha, zorder=10, ha="right")
            )
    if frames:
        transforms = maps.frame_transforms(arm, q)
        for i, T in enumerate(transforms):
            origin = T[:3, 3]
            # frames 0 and 1 share the base origin: draw frame 1 a little shorter to tell them apart
            length = frame_length * (0.6 if i == 1 else 1.0)
            for axis, (name, axis_color) in enumerate(zip("xyz", FRAME_COLORS, strict=True)):
                tip = origin + length * T[:3, axis]
                out["frames"].append(
                    ax.plot(
                        *np.stack([origin, tip]).T, color=axis_color, linewidth=2.0, alpha=alpha, solid_capstyle="round"
                    )[0]
                )
                if i == 1 and axis == 2:
                    continue  # z1 lies on z0
                end = origin + 1.15 * length * T[:3, axis]
                out["frame_labels"].append(
                    ax.text(
                        *end,
                        f"${name}_{i}$",
                        fontsize=8,
                        color=axis_color,
                        fontweight="bold",
                        alpha=alpha,
                        ha="center",
                        va="center",
                        zorder=12,
                    )
                )
        top = pts[1]
        out["frame_labels"].append(
            ax.text(
                top[0] + 0.03,
                top[1],
                top[2] + 0.03,
                r"joint 1 ($\theta_1$)",
                fontsize=8,
                color="0.15",
                alpha=alpha,
                zorder=12,
            )
        )
    return out


def draw_trajectory(ax, arm, path, *, snapshots=8, cmap="viridis", traces=True, labels=True, linewidth=2.5) -> dict:
    """Draw the arm at evenly spaced configurations along a path, coloured by time.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.Axes3D
    arm : Scara
    path : array_like, shape (K, 3)
        Configurations in time order.
    snapshots : int
        How many configurations to draw (>= 2; the first and the last included).
    cmap : str or Colormap
        Colours from the start (0) to the end (1) of the path.
    traces : bool
        Draw the traces of O2 and O3 along the whole path.
    labels : bool
        Label the origins of the first configuration.
    linewidth : float

    Returns
    -------
    dict
        ``"arms"`` (list of :func:`draw_arm` dicts), ``"O2"``, ``"O3"`` (trace lines, if drawn),
        ``"rows"`` (the path rows drawn).
    """
    path = validate_configuration(path, "path")
    if path.ndim != 2 or len(path) < 2:
        raise InputValueError(f"path has shape {path.shape}; expected (K, 3) with K >= 2")
    snapshots = validate_int(snapshots, "snapshots", low=2)
    rows = np.unique(np.linspace(0, len(path) - 1, snapshots).round().astype(int))
    colormap = plt.get_cmap(cmap)
    out = {"arms": [], "rows": rows}
    for k, row in enumerate(rows):
        out["arms"].append(
            draw_arm(
                ax,
                arm,
                path[row],
                color=colormap(k / max(len(rows) - 1, 1)),
                labels=labels and k == 0,
                linewidth=linewidth,
                alpha=0.9,
            )
        )
    if traces:
        origins = arm.origins(path[_rows(len(path))])
        out["O2"] = ax.plot(*origins[:, 2].T, color=O2_COLOR, linewidth=1.2, linestyle="--", label="trace of $O_2$")[0]
        out["O3"] = ax.plot(*origins[:, 3].T, color=O3_COLOR, linewidth=1.5, label="trace of $O_3$")[0]
    return out


def plot_cycloidal(method="fk", *, arm=None, q0=None, q1=None, n=100, snapshots=9, ax=None) -> Figure:
    r"""The report's figures 2 and 3: the arm along the cycloidal trajectory from q0 to q1.

    With ``method="fk"`` the configurations are the cycloidal samples themselves
    (:func:`scara_course.motion.trajectory.cycloidal`), drawn by forward kinematics. With
    ``method="ik"`` the tool positions :math:`O_3(q)` of those samples are fed to
    :meth:`Scara.ik` (elbow down) and the arm is drawn from the recomputed joints; the
    largest joint difference is printed on the figure (it is at rounding level).

    Parameters
    ----------
    method : {"fk", "ik"}
    arm : Scara, optional
        Default ``Scara()``.
    q0, q1 : array_like, shape (3,), optional
        Default the report's Table 3: (0, 0.0873, 0.01) to (pi/2, 2pi/3, 0.3).
    n : int
        Samples along the trajectory (>= 2).
    snapshots : int
        Configurations drawn.
    ax : Axes3D, optional

    Returns
    -------
    Figure
    """
    validate_choice(method, "method", ("fk", "ik"))
    arm = Scara() if arm is None else arm
    q = cycloidal(REPORT_START if q0 is None else q0, REPORT_GOAL if q1 is None else q1, n)
    error_ax = None
    if ax is None and method == "ik":
        # the IK figure's own lesson: how far the recomputed joints are from the sampled ones
        fig = plt.figure(figsize=(12.0, 5.5), layout="constrained")
        cells = fig.add_gridspec(1, 2, width_ratios=(1.5, 1.0))
        ax = fig.add_subplot(cells[0], projection="3d")
        error_ax = fig.add_subplot(cells[1])
    else:
        fig, ax = _axes(ax, projection="3d")
    if method == "ik":
        q_ik = arm.ik(arm.end_effector(q), elbow="down")
        per_sample = np.abs(joint_difference(q_ik, q))  # (n, 3)
        error = float(per_sample.max())
        if error_ax is not None:
            _plot_ik_error(error_ax, per_sample)
        drawn = q_ik
        title = "The cycloidal motion recomputed by inverse kinematics"
        units = ("rad", "rad", "m")
        ax.text2D(
            0.98,
            0.92,
            f"max |q_IK - q| = {error:.1e}",
            transform=ax.transAxes,
            fontsize=9,
            ha="right",
            bbox=dict(boxstyle="round", facecolor="white", alpha=0.8),
        )
    else:
        drawn = q
        title = "Forward kinematics along the cycloidal trajectory"
    units = ("rad", "rad", "m")
    artists = draw_trajectory(ax, arm, drawn, snapshots=snapshots)
    points = np.concatenate([arm.body_points(drawn[artists["rows"]]).reshape(-1, 3), [[0, 0, 0]]])
    _fit_3d(ax, points)

    def joints(values):
        return ", ".join(f"{v:.3g} {u}" for v, u in zip(values, units, strict=True))

    ax.set_title(
        f"{title}\n$q_0$ = ({joints(drawn[0])}) to $q_1$ = ({joints(drawn[-1])}), {len(q)} samples", fontsize=10
    )
    handles = [
        Line2D([], [], color=plt.get_cmap("viridis")(0.0), linewidth=2.5, label="arm at the start"),
        Line2D([], [], color=plt.get_cmap("viridis")(1.0), linewidth=2.5, label="arm at the end"),
        artists["O2"],
        artists["O3"],
    ]
    ax.legend(handles=handles, loc="upper left", fontsize=8)
    ax.view_init(elev=28, azim=-55)
    return fig


def _plot_ik_error(ax, per_sample) -> None:
    """Per-sample |q_IK - q| of each joint on a log scale (exact zeros drawn at the floor)."""
    floor = 1e-18
    samples = np.arange(len(per_sample))
    for j, (name, unit, color) in enumerate(
        ((r"$\theta_1$", "rad", "C0"), (r"$\theta_2$", "rad", "C1"), ("$d_3$", "m", "C2"))
    ):
        ax.semilogy(
            samples,
            np.maximum(per_sample[:, j], floor),
            marker="o",
            markersize=3,
            linewidth=1,
            color=color,
            label=f"{name} ({unit})",
        )
    eps = np.finfo(float).eps
    ax.axhline(eps, color="k", linestyle="--", linewidth=1, label=f"machine epsilon {eps:.1e}")
    ax.set_ylim(floor / 3, 1e-10)
    ax.set_xlabel("sample along the trajectory")
    ax.set_ylabel("|q_IK - q| (rad for the angles, m for the stroke)")
    ax.set_title(f"Inverse kinematics error per sample (zeros drawn at {floor:g})", fontsize=10)
    ax.legend(fontsize=8, loc="upper right")
    ax.grid(True, which="both", alpha=0.3)


def draw_obstacles(ax, obstacles, rho0, *, spheres=True, labels=True, resolution=18) -> dict:
    """Point obstacles on a 3D axes, each with its translucent sphere of influence.

    Parameters
    ----------
    ax : Axes3D
    obstacles : array_like, shape (M, 3)
    rho0 : array_like, shape (M,)
        Radii of influence.
    spheres, labels : bool
        Draw the spheres; label the obstacles b1..bM (as in the report).
    resolution : int
        Points around each sphere (>= 4; fewer draw faster).

    Returns
    -------
    dict
        ``"points"`` (Line3D), ``"spheres"`` (list of Poly3DCollection), ``"labels"`` (list of Text).
    """
    obstacles = np.asarray(obstacles, dtype=float).reshape(-1, 3)
    rho0 = np.broadcast_to(np.asarray(rho0, dtype=float), (len(obstacles),))
    resolution = validate_int(resolution, "resolution", low=4)
    out = {"points": None, "spheres": [], "labels": []}
    if not len(obstacles):
        return out
    for b, (p, r) in enumerate(zip(obstacles, rho0, strict=True)):
        c = _obstacle_color(b)
        if spheres:
            out["spheres"].append(
                ax.plot_surface(*_sphere(p, r, resolution), color=c, alpha=0.12, linewidth=0, shade=False)
            )
        if labels:
            out["labels"].append(
                ax.text(
                    p[0] + 0.03,
                    p[1],
                    p[2] + 0.05,
                    f"$b_{{{b + 1}}}$",
                    color=c,
                    fontsize=10,
                    fontweight="bold",
                    zorder=10,
                )
            )
    # a ring: a closest-approach X a few millimetres away stays visible inside it, and the ring around it
    out["points"] = ax.plot(
        *obstacles.T,
        linestyle="none",
        marker="o",
        markersize=11,
        color="k",
        markerfacecolor="none",
        markeredgewidth=1.8,
        label=r"obstacles ($\rho_0$ spheres)",
    )[0]
    return out


# -- plans -------------------------------------------------------------------------------
def plot_plan(
    plan,
    *,
    ax=None,
    snapshots=4,
    title=None,
    frames=False,
    closest=True,
    legend=True,
    elev=24.0,
    azim=-62.0,
    distance_labels=True,
    sphere_resolution=18,
    cmap="viridis",
    artists=None,
) -> Figure:
    """A plan in 3D: start, ghosted goal, snapshots, traces of O2 and O3, obstacles, closest approaches.

    The arm is also drawn, highlighted, at the step where the body comes closest to the
    obstacle it passes nearest (legend ``"closest approach (step k)"``).

    Parameters
    ----------
    plan : Plan
    ax : Axes3D, optional
        Draw here; default a new figure.
    snapshots : int
        Intermediate configurations drawn thinly, coloured by progress along the path (>= 0).
    title : str, optional
        Default: the obstacle count, control-point mode and :meth:`Plan.summary`.
    frames : bool
        DH frame triads on the start configuration.
    closest : bool
        Mark, for each obstacle, the body point that comes closest along the path, and draw
        the arm at the nearest of these approaches.
    legend : bool
        Draw the legend.
    elev, azim : float
        View angles, degrees.
    distance_labels : bool
        Label each closest approach with its distance (offset, with a leader line). The
        explorer leaves them out: its clearance panel carries them.
    sphere_resolution : int
        Points around each sphere of influence (fewer draw faster).
    cmap : str or Colormap
        Colours of the snapshots, from the start (0) to the goal (1).
    artists : dict, optional
        Filled with the artists by role, for :func:`update_plan_in_place` (the explorer's).

    Returns
    -------
    Figure
    """
    _validate_plan(plan)
    snapshots = validate_int(snapshots, "snapshots", low=0)
    fig, ax = _axes(ax, projection="3d", figsize=(9.0, 6.5))
    ax.set_autoscale_on(False)  # _fit_3d sets the limits; rescaling after every 3D line is slow
    arm, path = plan.arm, plan.path
    content = [arm.body_points(plan.start), arm.body_points(plan.goal), arm.body_points(plan.final)]
    colormap = plt.get_cmap(cmap)
    last = max(len(path) - 1, 1)
    snapshot_rows = np.linspace(0, len(path) - 1, snapshots + 2)[1:-1].round().astype(int)
    handles = _artists_dict({} if artists is None else artists)
    handles.update(snapshots=[], approaches=[])
    handles.update(
        snapshots=[],
        approaches=[],
        converged=plan.converged,
        obstacles=plan.obstacles.copy(),
        rho0=plan.field.rho0.copy(),
        cmap=colormap,
        count=snapshots,
    )
    for row in snapshot_rows:
        handles["snapshots"].append(
            draw_arm(ax, arm, path[row], color=colormap(0.1 + 0.8 * row / last), alpha=0.6, linewidth=1.6, labels=False)
        )
        content.append(arm.body_points(path[row]))
    draw_arm(ax, arm, plan.goal, color=GHOST_COLOR, alpha=0.35, linewidth=4.0, labels=False, label="goal (ghost)")
    if not plan.converged:
        handles["final"] = draw_arm(
            ax, arm, plan.final, color=FINAL_COLOR, labels=False, label=f"final ({plan.status})"
        )
    draw_arm(ax, arm, plan.start, color=None if frames else START_COLOR, frames=frames, label="start")
    origins = arm.origins(path[_rows(len(path))])
    handles["traces"] = (
        ax.plot(*origins[:, 2].T, color=O2_COLOR, linewidth=1.3, linestyle="--", label="trace of $O_2$")[0],
        ax.plot(*origins[:, 3].T, color=O3_COLOR, linewidth=1.8, label="trace of $O_3$")[0],
    )
    content.append(origins[:, 3])
    obstacles, rho0 = plan.obstacles, plan.field.rho0
    if closest and len(obstacles):
        approaches = maps.closest_approach(plan)
        worst = min(approaches, key=lambda a: a.distance)
        handles["worst"] = draw_arm(
            ax,
            arm,
            path[worst.row],
            color=CLOSEST_COLOR,
            alpha=0.95,
            linewidth=2.6,
            labels=False,
            label=f"closest approach (step {worst.row:,})",
        )
        for approach in approaches:
            b, p = approach.obstacle, approach.point
            c = _obstacle_color(b)
            leader = ax.plot(*np.stack([obstacles[b], p]).T, color=c, linewidth=1.5, linestyle=":")[0]
            # small, so the obstacle's own marker stays visible around it
            marker = ax.plot(
                *p,
                marker="X",
                markersize=6,
                color=c,
                markeredgecolor="k",
                markeredgewidth=0.6,
                linestyle="none",
                label="closest approach of the body" if b == 0 else None,
            )[0]
            handles["approaches"].append((leader, marker))
            if distance_labels:
                content.append(_label_candidates(obstacles[b], rho0[b]))
    handles["obstacle_artists"] = draw_obstacles(ax, obstacles, rho0, resolution=sphere_resolution)
    handles["resolution"] = sphere_resolution
    if len(obstacles):
        content.append(obstacles - rho0[:, None])
        content.append(obstacles + rho0[:, None])
    _fit_3d(ax, np.concatenate([np.reshape(c, (-1, 3)) for c in content]))
    ax.view_init(elev=elev, azim=azim)
    if closest and distance_labels and len(obstacles):
        # labels go where the picture is emptiest: away from the obstacles, the start arm and each other
        busy = [obstacles, arm.body_points(plan.start), arm.body_points(path[worst.row])]
        for approach in approaches:
            b, p = approach.obstacle, approach.point
            c = _obstacle_color(b)
            candidates = _label_candidates(obstacles[b], rho0[b])
            anchor = candidates[np.argmax(_screen_gap(ax, candidates, np.concatenate(busy)))]
            busy.append(np.repeat(anchor[None], 3, axis=0))  # weigh placed labels more
            ax.plot(*np.stack([p, anchor]).T, color=c, linewidth=0.8)
            text = f"{_mm(approach.distance)} ({SEGMENT_LABELS[approach.segment]})"
            ax.text(
                *anchor,
                text,
                color=c,
                fontsize=8,
                fontweight="bold",
                ha="center",
                va="center",
                zorder=11,
                bbox=dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor=c, linewidth=0.5, alpha=0.85),
            )
    if title is None:
        what = "Path without obstacles" if not len(obstacles) else f"Path among {len(obstacles)} obstacles"
        mode = "control points: " + plan.settings.get("control_points", "origins")
        title = f"{what} ({mode})\n{plan.summary()}"
    ax.set_title(title, fontsize=10)
    if legend:
        handles, _ = ax.get_legend_handles_labels()
        if len(snapshot_rows):
            handles.append(
                Line2D(
                    [],
                    [],
                    color=colormap(0.5),
                    linewidth=1.6,
                    label=f"{len(snapshot_rows)} snapshots (dark to light: start to goal)",
                )
            )
        ax.legend(handles=handles, loc="upper left", fontsize=8, framealpha=0.85)
    return fig


def _move_arm(handles: dict, arm, q, color=None) -> None:
    """Move an arm drawn by :func:`draw_arm` to configuration q (and recolour it), in place."""
    pts = arm.body_points(q)
    for key, rows in (
        ("column", [0, 1]),
        ("link1", [1, 2]),
        ("link2", [2, 3]),
        ("quill", [3, 4]),
        ("joints", [1, 2, 3]),
    ):
        handles[key].set_data_3d(*pts[rows].T)
    if color is not None:
        for key in SEGMENTS[1:]:  # the moving segments
            handles[key].set_color(color)
        handles["joints"].set_markeredgecolor(color)


def update_plan_in_place(ax, handles: dict, plan, title: str) -> bool:
    """Redraw a plan on an axes :func:`plot_plan` drew (with ``artists``) by moving them.

    What stays (the start and goal arms, obstacles that did not move) is left alone; an
    obstacle's sphere is rebuilt only where the obstacle moved. Returns False, changing
    nothing, when the picture's structure differs (another number of obstacles, another
    radius of influence, a plan that converges where the last did not, or the reverse):
    then draw afresh with :func:`plot_plan`.

    Parameters
    ----------
    ax : Axes3D
    handles : dict
        What :func:`plot_plan` put in its ``artists``.
    plan : Plan
    title : str
    """
    obstacles, rho0 = plan.obstacles, plan.field.rho0
    if (
        plan.converged != handles["converged"]
        or obstacles.shape != handles["obstacles"].shape
        or not np.array_equal(rho0, handles["rho0"])
        or not len(obstacles)
    ):
        return False
    arm, path = plan.arm, plan.path
    last = max(len(path) - 1, 1)
    rows = np.linspace(0, len(path) - 1, handles["count"] + 2)[1:-1].round().astype(int)
    for arm_handles, row in zip(handles["snapshots"], rows, strict=True):
        _move_arm(arm_handles, arm, path[row], color=handles["cmap"](0.1 + 0.8 * row / last))
    if "final" in handles:
        _move_arm(handles["final"], arm, plan.final)
        handles["final"]["link1"].set_label(f"final ({plan.status})")
    origins = arm.origins(path[_rows(len(path))])
    handles["traces"][0].set_data_3d(*origins[:, 2].T)
    handles["traces"][1].set_data_3d(*origins[:, 3].T)
    approaches = maps.closest_approach(plan)
    worst = min(approaches, key=lambda a: a.distance)
    _move_arm(handles["worst"], arm, path[worst.row])
    handles["worst"]["link1"].set_label(f"closest approach (step {worst.row:,})")
    for (leader, marker), approach in zip(handles["approaches"], approaches, strict=True):
        leader.set_data_3d(*np.stack([obstacles[approach.obstacle], approach.point]).T)
        marker.set_data_3d(*approach.point[:, None])
    content = [
        arm.body_points(plan.start),
        arm.body_points(plan.goal),
        arm.body_points(plan.final),
        *(arm.body_points(path[row]) for row in rows),
        origins[:, 3],
        obstacles - rho0[:, None],
        obstacles + rho0[:, None],
    ]
    _fit_3d(ax, np.concatenate([np.reshape(c, (-1, 3)) for c in content]))
    drawn = handles["obstacle_artists"]
    moved = np.flatnonzero((obstacles != handles["obstacles"]).any(axis=1))
    for b in moved:
        p, c = obstacles[b], _obstacle_color(int(b))
        drawn["spheres"][b].remove()
        drawn["spheres"][b] = ax.plot_surface(
            *_sphere(p, rho0[b], handles["resolution"]), color=c, alpha=0.12, linewidth=0, shade=False
        )
        drawn["labels"][b].set_position_3d((p[0] + 0.03, p[1], p[2] + 0.05))
    if moved.size:
        drawn["points"].set_data_3d(*obstacles.T)
        handles["obstacles"] = obstacles.copy()
    ax.title.set_text(title)  # in place: its font and padding stay
    return True


def _label_candidates(obstacle, radius) -> np.ndarray:
    """Places for an obstacle's distance label, shape (16, 3): just outside its sphere, above or below."""
    angles = np.linspace(0.0, 2.0 * np.pi, 8, endpoint=False)
    ring = np.column_stack([np.cos(angles), np.sin(angles), np.zeros(8)]) * 1.1 * radius
    return np.concatenate([obstacle + ring + [0.0, 0.0, dz * radius] for dz in (-0.8, 0.8)])


def _screen_gap(ax, points, busy) -> np.ndarray:
    """For each point, its smallest on-screen distance (display units) to the busy points."""
    from mpl_toolkits.mplot3d import proj3d

    def screen(xyz):
        x, y, _ = proj3d.proj_transform(*np.asarray(xyz, dtype=float).T, ax.get_proj())
        return ax.transData.transform(np.column_stack([x, y]))

    a, b = screen(points), screen(busy)
    return np.linalg.norm(a[:, None] - b[None], axis=-1).min(axis=1)


def plot_joints(plan, *, axes=None) -> Figure:
    r"""Joint values against step: theta1 and theta2 (rad) above, d3 (m) below, goals dashed.

    A goal angle is drawn at its copy (modulo :math:`2\pi`) nearest the path's last value.

    Parameters
    ----------
    plan : Plan
    axes : (Axes, Axes), optional
        Angle axes and stroke axes; default a new figure with two rows.

    Returns
    -------
    Figure
    """
    _validate_plan(plan)
    if axes is None:
        fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7.0, 5.0), layout="constrained")
    else:
        fig = _root(axes[0])
    top, bottom = axes
    rows = _rows(len(plan.path))
    q = plan.path[rows]
    # angles are compared modulo 2 pi: draw the goal's copy nearest to where the path ended
    goal = plan.final - joint_difference(plan.final, plan.goal)
    for j, (name, color) in enumerate(((r"$\theta_1$", "C0"), (r"$\theta_2$", "C1"))):
        top.plot(rows, q[:, j], color=color, label=name)
        top.axhline(goal[j], color=color, linestyle="--", linewidth=1, label=f"goal {name}")
    bottom.plot(rows, q[:, 2], color="C2", label="$d_3$")
    bottom.axhline(plan.goal[2], color="C2", linestyle="--", linewidth=1, label="goal $d_3$")
    for k, row in enumerate(getattr(plan, "escape_rows", ())):  # a descent's Plan only
        for a in axes:
            a.axvline(row, color="0.5", linestyle=":", linewidth=1, label="random walk" if k == 0 else None)
    top.set_ylabel("angle (rad)")
    bottom.set_ylabel("quill stroke $d_3$ (m)")
    bottom.set_xlabel("step")
    top.set_title(f"Joint values along the path: {plan.summary()}", fontsize=10)
    top.legend(fontsize=8, ncol=2)
    bottom.legend(fontsize=8)
    for a in axes:
        a.grid(True, alpha=0.3)
    return fig


def _spread(wanted, low, high, gap):
    """Positions near ``wanted`` (any order), at least ``gap`` apart, kept within [low, high] where possible."""
    wanted = np.asarray(wanted, dtype=float)
    order = np.argsort(wanted, kind="stable")
    placed = np.empty_like(wanted)
    previous = -np.inf
    for i in order:
        placed[i] = previous = max(wanted[i], previous + gap, low)
    overflow = placed.max(initial=low) - high
    if overflow > 0:  # shift the whole stack down, never below low
        placed = np.maximum(placed - overflow, low + gap * np.argsort(np.argsort(placed)))
    return placed


def plot_clearance(plan, *, ax=None, ylim_factor=2.5, artists=None, max_points=None) -> Figure:
    r"""Distance of O2 (dashed), O3 (dotted) and the body (solid) to each obstacle against step.

    The horizontal line is :math:`\rho_0`: below it a control point feels the obstacle. The
    y axis stops at ``ylim_factor`` times :math:`\rho_0` (the curves are clipped there, and the
    plot says so), so clearances of a few millimetres stay visible. The body's closest
    approach to each obstacle is marked, and labelled with its distance through a leader line;
    the labels keep a minimum vertical separation, so they never overlap.

    Parameters
    ----------
    plan : Plan
    ax : Axes, optional
    ylim_factor : float
        Top of the y axis in units of the largest :math:`\rho_0` (raised if a closest approach
        lies higher).
    artists : dict, optional
        Filled with the artists by role, for :func:`update_clearance_in_place` (the explorer's).
    max_points : int, optional
        Rows sampled for the curves (default 4,000; the explorer's narrow panel needs fewer).

    Returns
    -------
    Figure
    """
    _validate_plan(plan)
    fig, ax = _axes(ax, figsize=(7.0, 4.8))
    obstacles = plan.obstacles
    ax.set_xlabel("step")
    ax.set_ylabel("distance to obstacle (m)")
    if not len(obstacles):
        ax.text(0.5, 0.5, "no obstacles", transform=ax.transAxes, ha="center", va="center", fontsize=14)
        ax.set_title("Clearance: the plan has no obstacles", fontsize=10)
        return fig
    max_points = _MAX_LINE_POINTS if max_points is None else validate_int(max_points, "max_points", low=2)
    rows = _rows(len(plan.path), max_points)
    dist = plan.distances(rows)
    approaches = maps.closest_approach(plan)
    rho0 = np.unique(plan.field.rho0)
    nearest = np.array([a.distance for a in approaches])
    top = max(ylim_factor * float(rho0.max()), 1.25 * float(nearest.max()))
    last = max(len(plan.path) - 1, 1)
    handles = {} if artists is None else _artists_dict(artists)
    handles.update(
        curves=[], minima=[], labels=[], rho0=rho0, count=len(obstacles), ylim_factor=ylim_factor, max_points=max_points
    )
    for b in range(len(obstacles)):
        c = _obstacle_color(b)
        handles["curves"].append(
            (
                ax.plot(rows, dist["body"][:, b], color=c, linewidth=1.8)[0],
                ax.plot(rows, dist["O2"][:, b], color=c, linewidth=1.0, linestyle="--")[0],
                ax.plot(rows, dist["O3"][:, b], color=c, linewidth=1.0, linestyle=":")[0],
            )
        )
    for k, r in enumerate(rho0):
        ax.axhline(r, color="k", linestyle="-.", linewidth=1, label=r"$\rho_0$" if k == 0 else None)
    # the minima on top of the curves, their labels a fixed gap apart (axes fractions)
    for a, (ha, height) in zip(approaches, _minimum_labels(approaches, nearest, top, last), strict=True):
        b, c = a.obstacle, _obstacle_color(a.obstacle)
        handles["minima"].append(
            ax.plot(
                a.row, a.distance, marker="X", color=c, markeredgecolor="k", markersize=10, linestyle="none", zorder=6
            )[0]
        )
        handles["labels"].append(
            ax.annotate(
                _minimum_text(a),
                (a.row, a.distance),
                xytext=(a.row, height * top),
                textcoords="data",
                ha=ha,
                va="bottom",
                color=c,
                fontsize=8,
                fontweight="bold",
                zorder=7,
                annotation_clip=True,
                # patchA=None: the leader starts at the label's anchor, under its box, instead of being
                # clipped to the box by bisection at every draw (the box hides the difference)
                arrowprops=dict(arrowstyle="-", color=c, linewidth=1.0, shrinkA=0, shrinkB=5, patchA=None),
                bbox=dict(boxstyle="round,pad=0.2", facecolor="white", edgecolor=c, linewidth=0.6, alpha=0.9),
            )
        )
    clipped = any(float(np.nanmax(dist[k])) > top for k in ("O2", "O3", "body"))
    handles["clipped"] = ax.text(
        0.99,
        0.985,
        f"curves clipped at {top:.2g} m",
        transform=ax.transAxes,
        ha="right",
        va="top",
        fontsize=7,
        color="0.3",
        style="italic",
        visible=clipped,
        bbox=dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor="none", alpha=0.85),
    )
    # no entry per obstacle: the minima's labels name each obstacle in its colour
    handles = [
        Line2D([], [], color="0.3", linewidth=1.8, label="body"),
        Line2D([], [], color="0.3", linewidth=1.0, linestyle="--", label="$O_2$"),
        Line2D([], [], color="0.3", linewidth=1.0, linestyle=":", label="$O_3$"),
        Line2D([], [], color="k", linestyle="-.", linewidth=1, label=rf"$\rho_0$ = {rho0[0]:g} m"),
        Line2D(
            [], [], marker="X", color="0.5", markeredgecolor="k", linestyle="none", label="closest approach of the body"
        ),
    ]
    # below the axes: inside it would sit on the curves, which fill the clipped range
    ax.legend(
        handles=handles,
        fontsize=7,
        ncol=3,
        loc="upper center",
        bbox_to_anchor=(0.5, -0.13),
        frameon=False,
        columnspacing=1.2,
        handlelength=2.2,
    )
    ax.set_ylim(0.0, top)
    ax.set_xlim(-0.02 * last, 1.02 * last)
    ax.xaxis.set_major_locator(MaxNLocator(5, integer=True))
    ax.grid(True, alpha=0.3)
    ax.set_title(_clearance_title(plan), fontsize=10)
    return fig


def _clearance_title(plan) -> str:
    return f"Clearance along the path: min body clearance {_mm(plan.min_body_clearance)}"


def _minimum_text(approach) -> str:
    # plain text with a Unicode subscript, not mathtext: a label whose number changes would be
    # parsed afresh at every redraw, which is most of an explorer update's text time
    subscript = str(approach.obstacle + 1).translate(_SUBSCRIPTS)
    return f"b{subscript}: {_mm(approach.distance)} ({SEGMENT_LABELS[approach.segment]})"


def _minimum_labels(approaches, nearest, top, last) -> list[tuple[str, float]]:
    """Alignment and height (axes fraction) of each minimum's label: a fixed gap apart."""
    heights = _spread(nearest / top + 0.16, 0.12, 0.80, 0.11)
    out = []
    for a, height in zip(approaches, heights, strict=True):
        across = a.row / last
        out.append(("left" if across < 0.25 else "right" if across > 0.75 else "center", height))
    return out


def update_clearance_in_place(ax, handles: dict, plan) -> bool:
    """Redraw :func:`plot_clearance` (drawn with ``artists``) for another plan by moving them.

    Returns False, changing nothing, when the structure differs (another number of
    obstacles or other radii of influence): then draw afresh.

    Parameters
    ----------
    ax : Axes
    handles : dict
        What :func:`plot_clearance` put in its ``artists``.
    plan : Plan
    """
    obstacles = plan.obstacles
    rho0 = np.unique(plan.field.rho0)
    if len(obstacles) != handles["count"] or not len(obstacles) or not np.array_equal(rho0, handles["rho0"]):
        return False
    rows = _rows(len(plan.path), handles["max_points"])
    dist = plan.distances(rows)
    approaches = maps.closest_approach(plan)
    nearest = np.array([a.distance for a in approaches])
    top = max(handles["ylim_factor"] * float(rho0.max()), 1.25 * float(nearest.max()))
    last = max(len(plan.path) - 1, 1)
    for b, lines in enumerate(handles["curves"]):
        for line, key in zip(lines, ("body", "O2", "O3"), strict=True):
            line.set_data(rows, dist[key][:, b])
    for a, marker, label, (ha, height) in zip(
        approaches, handles["minima"], handles["labels"], _minimum_labels(approaches, nearest, top, last), strict=True
    ):
        marker.set_data([a.row], [a.distance])
        label.set_text(_minimum_text(a))
        label.xy = (a.row, a.distance)
        label.set_position((a.row, height * top))
        label.set_horizontalalignment(ha)
    clipped = any(float(np.nanmax(dist[k])) > top for k in ("O2", "O3", "body"))
    handles["clipped"].set_visible(clipped)
    handles["clipped"].set_text(f"curves clipped at {top:.2g} m")
    ax.set_ylim(0.0, top)
    ax.set_xlim(-0.02 * last, 1.02 * last)
    ax.set_title(_clearance_title(plan), fontsize=ax.title.get_fontsize())
    return True


# -- potential maps ----------------------------------------------------------------------
def _log_norm(values, floor, cap=None):
    """A log colour scale from floor to the largest value (at most cap times the median)."""
    finite = values[np.isfinite(values) & (values > 0)]
    high = float(finite.max()) if finite.size else 1.0
    if cap is not None and finite.size:
        # repulsive spikes near the obstacles would squeeze the attractive well into one colour
        high = min(high, cap * float(np.median(finite)))
    return mcolors.LogNorm(vmin=min(floor, high / 10), vmax=max(high, floor * 10), clip=True)


def cspace_map(ax, source, *, d3=None, n=200, grid=None, path=True, minima=True, colorbar=True, cmap="viridis") -> dict:
    r"""The total potential over the :math:`(\theta_1, \theta_2)` plane at a fixed quill stroke.

    Colour is :math:`\log_{10}` of the potential; the plan's path (projected on the plane,
    its d3 varies) and the slice's local minima (:meth:`scara_course.views.maps.CSpaceGrid.minima`)
    are drawn on top.

    Parameters
    ----------
    ax : Axes
    source : Plan or Scenario
    d3 : float, optional
        The fixed stroke; default the goal's.
    n : int
        Grid points per angle.
    grid : CSpaceGrid, optional
        A grid already computed by :func:`scara_course.views.maps.cspace_grid` (then d3, n are ignored).
    path, minima, colorbar : bool
    cmap : str

    Returns
    -------
    dict
        ``"image"``, ``"contours"``, ``"path"`` (Line2D or None), ``"start"``, ``"goal"``,
        ``"minima"`` (Line2D or None), ``"grid"`` (the CSpaceGrid), ``"minima_q"`` (ndarray, shape (K, 3)).
    """
    field = maps.field_of(source)
    if grid is None:
        grid = maps.cspace_grid(field, d3=d3, n=n)
    u = grid.potential
    h1, h2 = grid.spacing
    extent = (grid.theta1[0] - h1 / 2, grid.theta1[-1] + h1 / 2, grid.theta2[0] - h2 / 2, grid.theta2[-1] + h2 / 2)
    norm = _log_norm(u, 1e-2, cap=100.0)
    out = {"grid": grid, "path": None, "minima": None}
    out["image"] = ax.imshow(
        np.minimum(u, norm.vmax),
        origin="lower",
        extent=extent,
        norm=norm,
        cmap=cmap,
        aspect="equal",
        interpolation="nearest",
    )
    levels = np.logspace(math.log10(norm.vmin), math.log10(norm.vmax), 12)
    out["contours"] = ax.contour(grid.theta1, grid.theta2, u, levels=levels, colors="white", linewidths=0.4, alpha=0.5)
    if colorbar:
        _root(ax).colorbar(
            out["image"], ax=ax, shrink=0.85, extend="max", label=f"potential U at $d_3$ = {grid.d3:.3g} m (log scale)"
        )
    span = (float(grid.theta1[0]), float(grid.theta1[0]) + 2 * math.pi)
    if path and isinstance(source, PlanResult):
        rows = _rows(len(source.path))
        line = maps.split_wrapped(source.path[rows, :2], span)
        out["path"] = ax.plot(line[:, 0], line[:, 1], color="white", linewidth=2.0, label="path (projected)")[0]
        start = source.start
    else:
        start = source.start if isinstance(source, Scenario) else None
    goal = maps.split_wrapped(field.goal[None, :2], span)[0]
    out["goal"] = ax.plot(
        *goal, marker="*", markersize=14, color="gold", markeredgecolor="k", linestyle="none", label="goal", zorder=5
    )[0]
    out["start"] = None
    if start is not None:
        s = maps.split_wrapped(np.asarray(start)[None, :2], span)[0]
        out["start"] = ax.plot(
            *s, marker="o", markersize=9, color="C0", markeredgecolor="white", linestyle="none", label="start"
        )[0]
    out["minima_q"] = grid.minima() if minima else np.zeros((0, 3))
    if minima and len(out["minima_q"]):
        m = maps.split_wrapped(out["minima_q"][:, :2], span)
        out["minima"] = ax.plot(
            m[:, 0],
            m[:, 1],
            marker="o",
            markersize=16,
            markerfacecolor="none",
            markeredgecolor="red",
            markeredgewidth=2,
            linestyle="none",
            zorder=4,
            label=_minima_label(out["minima_q"], field.goal, grid.spacing),
        )[0]
    ax.set_xlim(extent[:2])
    ax.set_ylim(extent[2:])
    ax.set_xlabel(r"$\theta_1$ (rad)")
    ax.set_ylabel(r"$\theta_2$ (rad)")
    ax.set_title(rf"Total potential over $(\theta_1, \theta_2)$ at $d_3$ = {grid.d3:.3g} m", fontsize=10)
    ax.legend(loc="lower left", fontsize=8, framealpha=0.85)
    return out


def _minima_label(minima, goal, spacing) -> str:
    """Name the slice's minima: which one is the goal, how many are spurious."""
    near = np.all(np.abs(joint_difference(minima, goal)[:, :2]) <= 2 * np.asarray(spacing), axis=1)
    spurious = int((~near).sum())
    if near.any() and not spurious:
        return (
            "1 local minimum: the goal (no spurious minimum)"
            if len(minima) == 1
            else f"{len(minima)} local minima, all at the goal"
        )
    what = "the goal and " if near.any() else ""
    return f"{len(minima)} local minima: {what}{spurious} spurious"


def workspace_slice(ax, source, *, z=None, n=200, path=True, colorbar=True, cmap="magma") -> dict:
    r"""The repulsive potential of a point on the horizontal plane z, seen from above.

    Obstacles are marked with the circle where their sphere of influence cuts the plane,
    the dashed circle is the arm's outer reach, and a plan's O2 and O3 traces are projected
    onto the plane.

    Parameters
    ----------
    ax : Axes
    source : Plan or Scenario
    z : float, optional
        Height of the plane; default :func:`scara_course.views.maps.default_slice_height`.
    n : int
        Grid points per axis.
    path, colorbar : bool
    cmap : str

    Returns
    -------
    dict
        ``"image"``, ``"obstacles"``, ``"circles"`` (list), ``"reach"``, ``"O2"``, ``"O3"``, ``"grid"``.
    """
    field = maps.field_of(source)
    grid = maps.workspace_grid(field, z=z, n=n)
    # the discs' rims are where U_rep falls to 0: bilinear smoothing would blur them into the mask
    u = np.ma.masked_less_equal(grid.potential, 0.0)
    h = grid.x[1] - grid.x[0]
    extent = (grid.x[0] - h / 2, grid.x[-1] + h / 2, grid.y[0] - h / 2, grid.y[-1] + h / 2)
    out = {"grid": grid, "circles": [], "O2": None, "O3": None, "obstacles": None}
    ax.set_facecolor("0.93")
    out["image"] = ax.imshow(
        u,
        origin="lower",
        extent=extent,
        norm=_log_norm(grid.potential, 1e-3),
        cmap=cmap,
        aspect="equal",
        interpolation="antialiased",
    )
    if colorbar:
        _root(ax).colorbar(
            out["image"], ax=ax, label=rf"repulsive potential ($\eta$ = {grid.eta:g}, log scale)", shrink=0.85
        )
    theta = np.linspace(0, 2 * np.pi, 200)
    outer = field.arm.reach[1]
    out["reach"] = ax.plot(
        outer * np.cos(theta),
        outer * np.sin(theta),
        color="0.4",
        linestyle="--",
        linewidth=1,
        label=f"outer reach {outer:g} m",
    )[0]
    obstacles, rho0 = field.obstacles, field.rho0
    for b, (p, r) in enumerate(zip(obstacles, rho0, strict=True)):
        dz = p[2] - grid.z
        c = _obstacle_color(b)
        if abs(dz) < r:
            cut = math.sqrt(r * r - dz * dz)
            out["circles"].append(
                ax.plot(p[0] + cut * np.cos(theta), p[1] + cut * np.sin(theta), color=c, linewidth=1.2)[0]
            )
        ax.annotate(
            f"$b_{{{b + 1}}}$ (z = {p[2]:.3g} m)",
            (p[0], p[1] - r),
            ha="center",
            va="top",
            color=c,
            fontsize=8,
            fontweight="bold",
            bbox=dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor="none", alpha=0.8),
        )
    if len(obstacles):
        out["obstacles"] = ax.plot(
            obstacles[:, 0],
            obstacles[:, 1],
            marker="o",
            linestyle="none",
            color="k",
            markerfacecolor="C3",
            label="obstacles",
        )[0]
    if path and isinstance(source, PlanResult):
        origins = field.arm.origins(source.path[_rows(len(source.path))])
        out["O2"] = ax.plot(
            *origins[:, 2, :2].T,
            color=O2_COLOR,
            linestyle="--",
            linewidth=1.3,
            label="trace of $O_2$ (at z = $d_1$, projected)",
        )[0]
        out["O3"] = ax.plot(*origins[:, 3, :2].T, color=O3_COLOR, linewidth=1.8, label="trace of $O_3$ (projected)")[0]
        body = field.arm.body_points(source.start)
        ax.plot(*body[1:4, :2].T, color=START_COLOR, linewidth=2.5, label="start arm (top view)")
    ax.set_xlim(extent[:2])
    ax.set_ylim(extent[2:])
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    where = "the obstacles' mean height" if z is None and len(obstacles) else "a horizontal plane"
    ax.set_title(
        f"Repulsive potential on z = {grid.z:.3g} m ({where})\ntop view, traces projected onto the plane", fontsize=10
    )
    handles, _ = ax.get_legend_handles_labels()
    handles.append(
        Patch(facecolor=ax.get_facecolor(), edgecolor="0.6", label=r"$U_{rep}$ = 0 (outside every $\rho_0$)")
    )
    ax.legend(handles=handles, loc="lower left", fontsize=7, framealpha=0.85)
    return out


def potential_map(plan_or_scenario, *, d3=None, n=200, z=None, figsize=(13.0, 5.5)) -> Figure:
    """Two panels: the C-space potential at fixed d3 (:func:`cspace_map`) and a workspace slice
    of the repulsive field (:func:`workspace_slice`).

    Parameters
    ----------
    plan_or_scenario : Plan or Scenario
    d3 : float, optional
        Stroke of the C-space slice; default the goal's.
    n : int
        Grid points per axis of the C-space panel; the workspace panel uses at least 500
        (it is cheap, and its discs come out round).
    z : float, optional
        Height of the workspace slice; default the obstacles' mean height.
    figsize : (float, float)

    Returns
    -------
    Figure
    """
    if not isinstance(plan_or_scenario, (PlanResult, Scenario)):
        raise InputTypeError(f"plan_or_scenario must be a Plan or a Scenario, got {type(plan_or_scenario).__name__}")
    fig, (left, right) = plt.subplots(1, 2, figsize=figsize, layout="constrained")
    cspace_map(left, plan_or_scenario, d3=d3, n=n)
    # the workspace grid is cheap (no kinematics): a finer one gives round discs
    workspace_slice(right, plan_or_scenario, z=z, n=max(n, 500))
    return fig


# -- animation ---------------------------------------------------------------------------
def animation_rows(n_rows: int, max_frames: int) -> np.ndarray:
    """The path rows an animation shows: at most max_frames, evenly spaced, both ends included.

    Parameters
    ----------
    n_rows : int
        Rows of the path (>= 1).
    max_frames : int
        Upper bound on the frame count (>= 2).

    Returns
    -------
    ndarray of int, shape (min(n_rows, max_frames),)
    """
    n_rows = validate_int(n_rows, "n_rows", low=1)
    max_frames = validate_int(max_frames, "max_frames", low=2)
    return np.unique(np.linspace(0, n_rows - 1, min(n_rows, max_frames)).round().astype(int))


def animate(
    plan, *, max_frames=120, interval=60, fig=None, figsize=(6.0, 4.8), dpi=72, elev=24.0, azim=-62.0
) -> FuncAnimation:
    """Animate a plan: the arm moving along the path, O3 leaving a trace.

    The path is subsampled to at most ``max_frames`` frames, so a 35,000-step plan embeds
    (``anim.to_jshtml()``) in a few megabytes, well under ``animation.embed_limit``.

    Parameters
    ----------
    plan : Plan
    max_frames : int
        Upper bound on the frame count (>= 2).
    interval : int
        Milliseconds between frames.
    fig : Figure, optional
        Draw in this (empty) figure, for example ``plt.figure()`` with ipympl to play it live.
        By default a figure outside pyplot is made, so nothing is left open and a notebook
        shows only the animation, not an extra still.
    figsize : (float, float)
    dpi : float
        Resolution of the default figure (it sets the size of each embedded frame).
    elev, azim : float

    Returns
    -------
    FuncAnimation
        With an extra attribute ``rows``, the path row of each frame.
    """
    _validate_plan(plan)
    rows = animation_rows(len(plan.path), max_frames)
    if fig is None:
        # no layout engine: it would measure the 3D axes again on every frame
        fig = Figure(figsize=figsize, dpi=dpi)
        FigureCanvasAgg(fig)
        fig.subplots_adjust(left=0.0, right=1.0, bottom=0.02, top=0.92)
    ax = fig.add_subplot(projection="3d")
    arm, path = plan.arm, plan.path
    draw_obstacles(ax, plan.obstacles, plan.field.rho0)
    draw_arm(ax, arm, plan.goal, color=GHOST_COLOR, alpha=0.35, linewidth=4.0, labels=False, label="goal (ghost)")
    arm_artists = draw_arm(ax, arm, plan.start, labels=False, label="arm")
    trace_rows = np.union1d(_rows(len(path)), rows)  # the trace finer than the frames
    tool = arm.end_effector(path[trace_rows])  # (T, 3)
    trace_end = np.searchsorted(trace_rows, rows) + 1  # frame f shows tool[:trace_end[f]]
    trace = ax.plot(*tool[:1].T, color=O3_COLOR, linewidth=1.8, label="trace of $O_3$")[0]
    body = arm.body_points(path[rows])  # (F, 5, 3)
    content = [tool, body.reshape(-1, 3)]
    if len(plan.obstacles):
        content += [plan.obstacles - plan.field.rho0[:, None], plan.obstacles + plan.field.rho0[:, None]]
    _fit_3d(ax, np.concatenate(content))
    ax.view_init(elev=elev, azim=azim)
    ax.legend(loc="upper left", fontsize=7)
    title = ax.set_title("", fontsize=9)
    segments = (("column", 0), ("link1", 1), ("link2", 2), ("quill", 3))

    def update(frame):
        pts = body[frame]
        for name, i in segments:
            arm_artists[name].set_data_3d(*pts[i : i + 2].T)
        arm_artists["joints"].set_data_3d(*pts[[1, 2, 3]].T)
        trace.set_data_3d(*tool[: trace_end[frame]].T)
        title.set_text(f"step {rows[frame]:,} of {len(path) - 1:,} ({plan.status})")
        return []

    anim = FuncAnimation(fig, update, frames=len(rows), interval=interval, blit=False, repeat=True)
    anim.rows = rows
    return anim


def save_gif(anim_or_plan, path, *, fps=15, max_frames=120, dpi=None) -> pathlib.Path:
    """Write an animation (or a plan, animated by :func:`animate`) to a GIF with Pillow.

    Parameters
    ----------
    anim_or_plan : matplotlib.animation.Animation or Plan
    path : str or os.PathLike
        Target file; its folder must exist.
    fps : int
        Frames per second.
    max_frames : int
        Frame bound when a plan is given.
    dpi : float, optional

    Returns
    -------
    pathlib.Path
    """
    from matplotlib.animation import Animation

    target = pathlib.Path(path)
    if not target.parent.is_dir():
        raise InputValueError(f"path {str(target)!r}: folder {str(target.parent)!r} does not exist")
    if isinstance(anim_or_plan, Animation):
        anim = anim_or_plan
    else:
        anim = animate(_validate_plan(anim_or_plan, "anim_or_plan"), max_frames=max_frames)
    anim.save(str(target), writer=PillowWriter(fps=validate_int(fps, "fps", low=1)), dpi=dpi)
    return target
