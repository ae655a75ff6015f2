r"""Gradient-descent planning in configuration space, with local-minimum escape.

The report's algorithm, with its errata applied (notebooks/report_and_errata.md):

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
    minimum of the potential (the minimum moves off it), so descent arrives only while that
    minimum stays within about ``eps`` of the goal (a :class:`GoalInfluenceWarning` is also
    issued when planning starts).
``"max_iterations"``
    ``max_iters`` steps taken without either of the above.
"""

from __future__ import annotations

import warnings

import numpy as np

from ._engine import STATUSES, Plan, goal_influence, run, validate_collision
from ._validation import _caller_stacklevel, validate_configuration
from .batch import plan_many
from .errors import GoalInfluenceWarning
from .fields import field_from_gains
from .kinematics import joint_difference
from .settings import DescentSettings, Gains

__all__ = ["STATUSES", "Plan", "plan", "plan_many"]

_G, _D = Gains, DescentSettings  # every default below is read from these (settings' one home)


def plan(start, goal, obstacles=(), *, arm=None, zeta=_G.zeta, eta=_G.eta, rho0=_G.rho0, alpha=_D.alpha,
         eps=_D.eps, max_iters=_D.max_iters, control_points=_G.control_points, escape=_D.escape, seed=_D.seed,
         switch_distance=_G.switch_distance, eta_body=_G.eta_body, max_escapes=_D.max_escapes,
         walk_steps=_D.walk_steps, walk_size=_D.walk_size, stuck_window=_D.stuck_window,
         stuck_progress=_D.stuck_progress, contact=_D.contact, backend=_D.backend, repulsion=_G.repulsion,
         goal_power=_G.goal_power) -> Plan:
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
    repulsion : {"classic", "goal-aware"}
        ``"goal-aware"``: O2's and O3's repulsive potentials times their distance to the goal
        position to the power ``goal_power`` (Ge and Cui 2000): the goal stays the minimum even
        inside an obstacle's influence. The floating control points stay classic.
    goal_power : float
        The power of the goal-aware factor (> 1).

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
    gains = Gains(zeta=zeta, eta=eta, rho0=rho0, switch_distance=switch_distance, control_points=control_points,
                  eta_body=eta_body, repulsion=repulsion, goal_power=goal_power)
    settings = DescentSettings(alpha=alpha, eps=eps, max_iters=max_iters, escape=escape, seed=seed,
                               max_escapes=max_escapes, walk_steps=walk_steps, walk_size=walk_size,
                               stuck_window=stuck_window, stuck_progress=stuck_progress, contact=contact,
                               backend=backend)
    return plan_with(start, goal, obstacles, arm=arm, gains=gains, settings=settings)


def plan_with(start, goal, obstacles=(), *, arm=None, gains: Gains | None = None,
              settings: DescentSettings | None = None) -> Plan:
    """:func:`plan` with its settings as objects: ``gains`` and ``settings`` (defaults: the report's).

    Parameters
    ----------
    start, goal, obstacles, arm
        As in :func:`plan`.
    gains : Gains, optional
    settings : DescentSettings, optional
    """
    field_ = field_from_gains(goal, obstacles, arm, Gains() if gains is None else gains)
    settings = DescentSettings() if settings is None else settings
    start = validate_configuration(start, "start", allow_batch=False)
    field_.arm.validate_limits(start, "start")
    field_.arm.validate_limits(field_.goal, "goal")
    validate_collision(field_, start, "start", settings.contact)
    validate_collision(field_, field_.goal, "goal", settings.contact)
    influence = goal_influence(field_)
    if influence:
        warnings.warn(
            "the goal lies inside an obstacle's radius of influence (" + "; ".join(influence)
            + "): it is no longer a minimum of the potential, so descent arrives only if the minimum, "
            "moved off the goal, stays within about eps of it",
            GoalInfluenceWarning, stacklevel=_caller_stacklevel())
    return run([field_], settings, [start], [influence])[0]


def distance_to_goal(plan_: Plan) -> float:
    """Joint-space distance from the plan's last configuration to its goal (angles wrapped)."""
    return float(np.linalg.norm(joint_difference(plan_.final, plan_.goal)))
