"""A motion replayed in the browser from its numbers: the arm, the path of O3, a time slider.

``replay(plan)`` or ``replay(path, times=...)`` returns a :class:`Replay`, an anywidget whose front
end (``static/scara-course.js``, a 2D canvas in perspective) interpolates the arm's body points between samples, so the
motion is smooth and full size at any frame rate; the kernel sends only numbers (the body points of
at most ``max_points`` rows and their times, float64 bytes). On the course's website the same
front end plays the numbers saved in the page (the same file), with no kernel.
"""

from __future__ import annotations

import anywidget
import numpy as np
import traitlets

from .._validation import validate_configuration
from ..arm.kinematics import Scara
from ..errors import InputValueError
from ._front_end import widget_module
from .live import decimate_rows

__all__ = ["Replay", "replay"]

UNITS = ("s", "u", "step")


class Replay(anywidget.AnyWidget):
    """The replay widget (see :func:`replay`).

    Attributes
    ----------
    rows : ndarray of int
        The rows of the motion that were sent (first and last included).
    """

    _esm = widget_module("replay")
    setup = traitlets.Dict().tag(sync=True)
    body = traitlets.Bytes(b"").tag(sync=True)
    times = traitlets.Bytes(b"").tag(sync=True)

    def sent(self) -> dict:
        """The numbers sent, decoded: ``body`` (n, 5, 3) and ``times`` (n,)."""
        times = np.frombuffer(self.times, dtype="<f8")
        return {"body": np.frombuffer(self.body, dtype="<f8").reshape(len(times), 5, 3), "times": times}


def replay(
    motion,
    times=None,
    *,
    arm=None,
    title: str = "",
    unit: str | None = None,
    obstacles=None,
    rho0=None,
    max_points: int = 400,
) -> Replay:
    """Replay a motion: a :class:`~scara_course.Plan`, or joint configurations with their times.

    Parameters
    ----------
    motion : Plan or array_like, shape (N, 3)
        A plan (its path, obstacles and :math:`\\rho_0` are used) or configurations (theta1, theta2, d3).
    times : array_like, shape (N,), optional
        Increasing; default the step index (a plan) or 0..N-1.
    arm : Scara, optional
        Default the plan's arm, else ``Scara()``.
    title : str
        A line above the scene.
    unit : {"s", "u", "step"}, optional
        What the slider's clock shows; default ``"step"`` without ``times``, else ``"s"``.
    obstacles : array_like, shape (M, 3), optional
        Drawn as points (default the plan's).
    rho0 : float, optional
        Radius of the obstacles' spheres of influence (default the plan's).
    max_points : int
        Most samples sent (>= 2).

    Returns
    -------
    Replay
    """
    if hasattr(motion, "path") and hasattr(motion, "field"):  # a Plan
        path = motion.path
        arm = motion.arm if arm is None else arm
        if obstacles is None:
            obstacles = motion.obstacles
        if rho0 is None:
            rho0 = float(np.min(motion.field.rho0)) if len(motion.obstacles) else None
    else:
        path = validate_configuration(motion, "motion")
        if path.ndim != 2 or len(path) < 2:
            raise InputValueError(
                f"motion must be a Plan or configurations of shape (N, 3) with N >= 2, got {path.shape}"
            )
    arm = Scara() if arm is None else arm
    if isinstance(max_points, bool) or not isinstance(max_points, int) or max_points < 2:
        raise InputValueError(f"max_points must be an integer >= 2, got {max_points!r}")
    if times is None:
        times = np.arange(len(path), dtype=float)
        unit = "step" if unit is None else unit
    else:
        times = np.asarray(times, dtype=float)
        if times.shape != (len(path),) or not np.all(np.isfinite(times)) or np.any(np.diff(times) <= 0):
            raise InputValueError(f"times must be {len(path)} finite, increasing numbers, one per configuration")
    unit = "s" if unit is None else unit
    if unit not in UNITS:
        raise InputValueError(f"unit must be one of {UNITS}, got {unit!r}")
    rows = decimate_rows(len(path), max_points)
    widget = Replay(
        setup={
            "title": str(title),
            "unit": unit,
            "reach": arm.a1 + arm.a2,
            "obstacles": [] if obstacles is None else np.asarray(obstacles, dtype=float).reshape(-1, 3).tolist(),
            "rho0": None if rho0 is None else float(rho0),
        },
        body=np.ascontiguousarray(arm.body_points(path[rows]), dtype="<f8").tobytes(),
        times=np.ascontiguousarray(times[rows], dtype="<f8").tobytes(),
    )
    widget.rows = rows
    return widget
