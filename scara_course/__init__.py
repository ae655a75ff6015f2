"""scara-course: path planning for a SCARA arm (R, R, P) with artificial potential fields.

The pieces, in the order the data flows:

* :mod:`scara_course.symbolic` - SymPy: DH table, transforms, origins, Jacobians;
* :mod:`scara_course.kinematics` - :class:`Scara`, numeric FK/IK/Jacobians generated from it;
* :mod:`scara_course.fields` - attractive and repulsive potentials, forces, joint torques;
* :mod:`scara_course.planner` - :func:`plan`, normalised gradient descent with escape;
* :mod:`scara_course.scenarios` - the report's scenarios and JSON files;
* :mod:`scara_course.arm.dynamics`, :mod:`scara_course.motion` - dynamics, timing, tracking;
* :mod:`scara_course.plotting`, :mod:`scara_course.widgets` - pictures and the explorer.
"""

from .arm.dynamics import LinkParameters
from .errors import (
    CollisionError,
    DegreesWarning,
    GoalInfluenceWarning,
    InputTypeError,
    InputValueError,
    JointLimitError,
    LibraryAnswerError,
    ScenarioError,
    UnreachableError,
)
from .kinematics import Scara
from .motion.timing import Trajectory, time_parameterize, timed_plan
from .planner import Plan, plan
from .scenarios import Scenario, seed_free, seed_obstacles

__all__ = [
    "CollisionError",
    "DegreesWarning",
    "GoalInfluenceWarning",
    "InputTypeError",
    "InputValueError",
    "JointLimitError",
    "LibraryAnswerError",
    "LinkParameters",
    "Plan",
    "Scara",
    "Scenario",
    "ScenarioError",
    "Trajectory",
    "UnreachableError",
    "plan",
    "seed_free",
    "seed_obstacles",
    "time_parameterize",
    "timed_plan",
]

__version__ = "0.1.0"
