"""The exceptions and warnings of scara-course.

Every error the library raises on bad input is a subclass of :class:`ValueError` or
:class:`TypeError`, so ``except ValueError`` keeps working, while a course can catch the
precise kind (an unreachable target is not the same mistake as a typo in a gain).
"""

from __future__ import annotations

__all__ = [
    "CollisionError",
    "CompiledKernelWarning",
    "DegreesWarning",
    "GoalInfluenceWarning",
    "GradingSecretError",
    "InputTypeError",
    "InputValueError",
    "JointLimitError",
    "LibraryAnswerError",
    "ScenarioError",
    "UnreachableError",
]


class InputValueError(ValueError):
    """An argument has the right type but a wrong shape or value (NaN, inf, out of range)."""


class InputTypeError(TypeError):
    """An argument has a type that cannot be read as numbers (a string, a complex number, None)."""


class UnreachableError(InputValueError):
    """An inverse-kinematics target lies outside the reachable annulus of the arm."""


class JointLimitError(InputValueError):
    """A configuration (or an IK answer) lies beyond the arm's joint limits."""


class LibraryAnswerError(InputValueError):
    """While a student's answer runs inside a check, it called the library function that is the answer."""


class CollisionError(InputValueError):
    """A configuration puts the arm's body on an obstacle."""


class ScenarioError(InputValueError):
    """A scenario (a JSON file or a mapping) is malformed; the message names the field."""


class GradingSecretError(RuntimeError):
    """The instructor's grading secret (for hidden tests' inputs) is not set: a setup mistake, not bad input."""


# what a caller catches to tell a user's mistake from a bug: the package's own input errors only
INPUT_ERRORS = (InputValueError, InputTypeError)


class DegreesWarning(UserWarning):
    """An angle larger than 2*pi in magnitude: probably degrees where radians were expected."""


class GoalInfluenceWarning(UserWarning):
    """The goal lies inside an obstacle's radius of influence, so it is no longer a minimum."""


class CompiledKernelWarning(UserWarning):
    """numba's cache held a compiled descent loop that disagrees with the Python loop; it was dropped."""
