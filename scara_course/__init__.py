"""scara-course: path planning for a SCARA arm (R, R, P) with artificial potential fields.

The package, by the kind of code (the data flows down the list):

* :mod:`scara_course.arm` - the arm: SymPy derivation (``symbolic``), the code generated from it,
  :class:`Scara` (``kinematics``) and the body's segments (``geometry``);
* :mod:`scara_course.planning` - settings, potential fields, the descent loop, :func:`plan`,
  :func:`plan_many`, scenarios, the wavefront and sampling planners, comparisons and sweeps;
* :mod:`scara_course.views` - plots, configuration-space maps and the explorer;
* :mod:`scara_course.course` - the course machinery: checks, grading, links;
* :mod:`scara_course.motion` - from path to motion: timing, tracking control, simulation.

The names a notebook needs are re-exported here (``sc.plan``, ``sc.Scara``, ...).
"""

from . import _moved, arm, course, errors, motion, planning, views  # noqa: F401  (sc.planning.fields, ...)
from .arm.dynamics import LinkParameters
from .arm.kinematics import Scara
from .errors import *  # noqa: F403  the exceptions and warnings (errors.__all__)
from .motion.timing import Trajectory, time_parameterize, timed_plan
from .planning.planner import Plan, plan, plan_many
from .planning.scenarios import Scenario, seed_free, seed_obstacles, seed_trap

__all__ = [
    *errors.__all__,
    "LinkParameters",
    "Plan",
    "Scara",
    "Scenario",
    "Trajectory",
    "plan",
    "plan_many",
    "seed_free",
    "seed_obstacles",
    "seed_trap",
    "time_parameterize",
    "timed_plan",
]

__version__ = "0.1.0"

_moved.install()


def __getattr__(name: str):
    # sc.checks and sc.student without an import of their own, loaded on first use (they pull in SymPy);
    # sc.fields and the other old flat names through the finder that warns (scara_course._moved)
    if name in ("checks", "student") or name in _moved.MOVED:
        import importlib

        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
