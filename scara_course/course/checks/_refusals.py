"""What each exercise refuses while its answer runs (the library functions that *are* its answer).

One :class:`~scara_course.course._guard.Question` per exercise, by name; :data:`CHECKS` says which
check asks which question. The sets several questions refuse are named once (:data:`GROUPS`) and
listed once, in :mod:`scara_course.course.checks`' docstring; each check's docstring states its
question's refusals in its Notes as :func:`notes` words them (``tests/test_checks.py`` holds the
docstrings equal to the registry).
"""

from __future__ import annotations

from ...arm.geometry import SEGMENTS
from .._guard import Question, _label

__all__ = []

# -- what each question refuses while the answer runs (see scara_course.course._guard) ----------------
_K, _G = "scara_course.arm.kinematics:Scara.", "scara_course.arm._generated:"

_F, _S = "scara_course.planning.fields:", "scara_course.arm.symbolic:"

_PLANNERS = (
    "scara_course.planning.planner:plan",
    "scara_course.planning.scenarios:Scenario.plan",
    "scara_course.planning.batch:plan_many",
    "scara_course.planning._descent:descend",
    "scara_course.planning._descent:descend_many",
)

_TORQUES = (
    _F + "torque",
    _F + "Field.torque",
    _F + "potential",
    _F + "Field.potential",
    _G + "origins_torque_scalar",
    _G + "origins_torque_trig_scalar",
)

# every Jacobian the library derives or prints: an origin's, a body point's, the geometric one
_JACOBIANS = (
    _K + "jacobian",
    _K + "link_point_jacobian",
    *(f"{_G}jacobian_{i}_array" for i in range(4)),
    *(f"{_G}link_point_jacobian_{link}_array" for link in SEGMENTS),
    _S + "jacobian",
    _S + "geometric_jacobian",
    _S + "link_point_jacobian",
)

# the sets several questions refuse, by the name the checks' Notes give them
GROUPS = {"the Jacobians": _JACOBIANS, "the torques": _TORQUES, "the planners": _PLANNERS}

_QUESTIONS = {
    q.exercise: q
    for q in (
        Question(
            "forward_kinematics",
            (
                _K + "origins",
                _K + "end_effector",
                _K + "body_points",
                _G + "origins_array",
                _G + "body_points_array",
                _G + "body_points_scalar",
                _G + "origins_trig_scalar",
                _G + "body_trig_scalar",
                _S + "origin",
                _S + "origins",
                _S + "cumulative_transforms",
                _S + "link_transforms",
                _S + "wrist_top",
                _S + "body_segments",
                _S + "link_point",
                "scara_course.views.maps:frame_transforms",
            ),
            "write x3, y3, z3 from the DH table yourself (cos, sin of theta1 and theta1 + theta2)",
            ("scara_course.arm.kinematics:wrap_angle",),
        ),
        Question(
            "inverse_kinematics",
            (_K + "ik",),
            "write the closed form yourself: cos(theta2) from x^2 + y^2, then atan2 for the angles",
            (
                _K + "end_effector",
                _K + "origins",
                "scara_course.arm.kinematics:wrap_angle",
                "scara_course.arm.kinematics:joint_difference",
            ),
        ),
        Question(
            "jacobian",
            (*_JACOBIANS, *_TORQUES),
            "differentiate x, y, z of the origin by theta1, theta2, d3 yourself (one column per joint)",
            (_K + "origins", _K + "end_effector"),
        ),
        Question(
            "cycloidal",
            ("scara_course.motion.trajectory:cycloidal",),
            "write q0 + (q1 - q0) (u - sin(2 pi u) / (2 pi)) yourself, u = np.linspace(0, 1, n)",
        ),
        Question(
            "attractive_force",
            (_F + "attractive_force", _F + "attractive_gain", _F + "attractive_potential"),
            "write -zeta (o - o_goal) yourself",
        ),
        Question(
            "repulsive_force",
            (_F + "repulsive_force", _F + "repulsive_magnitude", _F + "repulsive_potential", _F + "repulsive_energy"),
            "write eta (1/rho - 1/rho0) / rho^2 times the unit vector (o - b) / rho yourself, 0 beyond rho0",
        ),
        Question(
            "torque",
            _TORQUES,
            "write the sum of J^T F over O2 and O3 yourself",
            (_K + "origins", _K + "jacobian", _F + "attractive_force", _F + "repulsive_force", _F + "make_field"),
        ),
        Question("descent_step", _PLANNERS, "write q + alpha tau / ||tau|| yourself"),
        Question(
            "plan_path",
            _PLANNERS,
            "write the loop yourself: step, clip, stop within eps of the goal",
            (_F + "make_field", _F + "Field.torque", _K + "clip", "scara_course.arm.kinematics:joint_difference"),
        ),
        Question(
            "segment_distance",
            ("scara_course.arm.geometry:closest_on_segment", "scara_course.arm.geometry:body_distances"),
            "write s = (p - a).(b - a) / ||b - a||^2, clip it to [0, 1] and measure to a + s (b - a) yourself",
        ),
        Question(
            "link_point_jacobian",
            _JACOBIANS,
            "differentiate the point a + s (b - a) of the link by theta1, theta2, d3 yourself",
            (_K + "origins", _K + "body_points", _S + "link_point"),
        ),
        # notebooks 10 and 11
        Question(
            "wave",
            (
                "scara_course.planning.navigation:wave",
                "scara_course.planning.navigation:wavefront",
                "scara_course.planning.navigation:_spread",
            ),
            "write the breadth-first wave yourself: a queue from the goal, 0 there, +1 per step to a free node",
        ),
        Question(
            "descend",
            (
                "scara_course.planning.navigation:wave",
                "scara_course.planning.navigation:wavefront",
                "scara_course.planning.navigation:_descend",
                "scara_course.planning.navigation:_spread",
            ),
            "write the descent yourself: from the start, step to a neighbour whose wave value is one less",
        ),
        Question(  # asked twice: is the goal inside an influence (check_goal_in_influence), up to what rho0
            "goal_in_influence",
            ("scara_course.planning.planner:goal_influence", *_PLANNERS),
            "measure the distances from O2 and O3 at the goal to every obstacle yourself",
            (_K + "origins",),
        ),
        Question(
            "goal_aware_force",
            (
                _F + "_goal_aware_force",
                _G + "goal_aware_force_scalar",
                _G + "goal_aware_force_array",
                _G + "goal_aware_energy_array",
                _S + "goal_aware_force",
                _S + "goal_aware_potential",
                *_TORQUES,
            ),
            "write |e|^n F_classic - (n/2) eta (1/rho - 1/rho0)^2 |e|^(n-2) e yourself, e = o - o_goal",
            (_F + "repulsive_force", _F + "repulsive_energy"),
        ),
        Question(
            "cycloid_segment_time",
            ("scara_course.motion.timing:cycloid_timing",),
            "write max over the joints of max(2 |dq| / v_max, sqrt(2 pi |dq| / a_max)) yourself",
        ),
        Question(
            "cycloid_duration",
            ("scara_course.motion.timing:cycloid_timing",),
            "add your segment time over consecutive waypoints yourself",
        ),
        Question(
            "computed_torque",
            (
                "scara_course.motion.control:track",
                _K + "inverse_dynamics",
                "scara_course.arm.dynamics:inverse_dynamics",
            ),
            "write M (qdd_ref + kd edot + kp e) + h yourself",
        ),
        Question(
            "holding_force",
            (
                _K + "gravity",
                _K + "inverse_dynamics",
                "scara_course.arm.dynamics:gravity",
                "scara_course.arm.dynamics:inverse_dynamics",
            ),
            "write the quill's weight from m3 and g0 yourself",
        ),
    )
}

# the check that asks each question (its docstring's Notes state the question's refusals)
CHECKS = {
    "check_forward_kinematics": "forward_kinematics",
    "check_inverse_kinematics": "inverse_kinematics",
    "check_jacobian": "jacobian",
    "check_cycloidal": "cycloidal",
    "check_attractive_force": "attractive_force",
    "check_repulsive_force": "repulsive_force",
    "check_torque": "torque",
    "check_descent_step": "descent_step",
    "check_segment_distance": "segment_distance",
    "check_link_point_jacobian": "link_point_jacobian",
    "check_plan_path": "plan_path",
    "check_wave": "wave",
    "check_descend": "descend",
    "check_goal_in_influence": "goal_in_influence",
    "check_rho0_limit": "goal_in_influence",
    "check_goal_aware_force": "goal_aware_force",
    "check_cycloid_segment_time": "cycloid_segment_time",
    "check_cycloid_duration": "cycloid_duration",
    "check_computed_torque": "computed_torque",
    "check_holding_force": "holding_force",
}


def notes(check: str) -> str:
    """The paragraph ``check``'s docstring ends with: what its question refuses and what it allows.

    A set of :data:`GROUPS` the question refuses whole is named, not listed (the package's docstring
    lists it); the rest are listed as the student calls them. A check that asks the question of an
    earlier check names that check.
    """
    first = next(name for name, exercise in CHECKS.items() if exercise == CHECKS[check])
    if first != check:
        return f"Refuses and allows what :func:`{first}` refuses and allows (the same question)."
    question = _QUESTIONS[CHECKS[check]]
    rest = list(question.refuses)
    named = []
    for name, members in GROUPS.items():
        if set(members) <= set(rest):
            named.append(name)
            rest = [dotted for dotted in rest if dotted not in members]
    if named:
        sets = named[0] if len(named) == 1 else f"{', '.join(named[:-1])} and {named[-1]}"
        listed = f"{sets} (as :mod:`scara_course.checks` lists them)"
        refused = ", ".join([listed, *map(_label, rest)])
    else:
        refused = ", ".join(map(_label, rest))
    allowed = ", ".join(_label(d) for d in question.allows) or "anything else"
    return f"Refuses (while the answer runs): {refused}. Allows: {allowed}."


def group_listing() -> str:
    """The lines of the package docstring that list each of :data:`GROUPS`, as a student calls them."""
    return "\n".join(f"* {name}: {', '.join(map(_label, members))}." for name, members in GROUPS.items())
