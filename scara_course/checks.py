r"""Checks for the course's exercises: is a student's answer right, and if not, what is wrong?

Each ``check_*`` function takes a student's answer (a function, or a value for
:func:`check_value`), compares it with the library on several inputs and **prints** what is
right or, for the first input that fails, the input, the expected and the obtained answer and
a hint (for example "sign: your force points away from the goal"). Known mistakes, several
of them the seed report's own (see the course's page ``notebooks/report_and_errata.md``), are
recognised by name.

The convention of every exercise cell
-------------------------------------
An exercise is a stub followed by its check::

    def attractive_force(o, o_goal, zeta):
        # your answer here
        raise NotImplementedError

    check_attractive_force(attractive_force)

* Until the student answers, the stub raises :class:`NotImplementedError` (a value is left as
  ``...``). The check then prints "not attempted yet" and returns a falsy result, so a course
  notebook runs top to bottom, under nbval too, before anything is filled in. nbgrader's
  student versions of the assignments use the same stub (``raise NotImplementedError()``).
* A wrong answer never crashes the notebook: an exception raised by the answer, ``None``,
  a wrong shape, NaN, a string - each is reported as a failed input, with the reason.
* The result is a :class:`CheckResult`: true only when every input passed, so an assignment's
  test cell can ``assert check_...(answer)``.
* An answer that calls another exercise's unfinished stub is "calls a stub", not "not
  attempted": the message names the stub.
* While the answer runs, the library functions that *are* its answer refuse to run
  (:mod:`scara_course._guard`): status "calls the library", and the message names the call.
  Each check's docstring ends with what its question refuses and what it allows.
* The inputs make every term of the answer matter (``tests/test_mutations.py`` proves it), and
  a known mistake is named only when it explains the answer on every input, so that its hint,
  followed literally, makes the answer pass. A passing function is saved for later notebooks
  (:mod:`scara_course.student`).

The answer functions' signatures are given in each check's docstring; the arm is the
report's (``Scara()``: a1 = a2 = 0.5, d1 = 0.3) unless an ``arm`` is passed.
"""

from __future__ import annotations

import contextlib
import contextvars
import copy
import functools
import inspect
import math
import numbers
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from . import _answers, _guard, fields
from ._guard import Question
from ._validation import _in_package, validate_obstacles
from .errors import InputValueError, LibraryAnswerError
from .geometry import closest_on_segment
from .kinematics import REVOLUTE, Scara, joint_difference, wrap_angle
from .planner import goal_influence, plan
from .scenarios import seed_free, seed_obstacles
from .trajectory import cycloidal

__all__ = [
    "LOOP_GOAL",
    "LOOP_OBSTACLES",
    "LOOP_START",
    "TRAP_GOAL",
    "TRAP_START",
    "CheckResult",
    "check_attractive_force",
    "check_cycloidal",
    "check_descent_step",
    "check_forward_kinematics",
    "check_inverse_kinematics",
    "check_jacobian",
    "check_link_point_jacobian",
    "check_plan_path",
    "check_repulsive_force",
    "check_segment_distance",
    "check_torque",
    "check_value",
    "trap_obstacle",
]

# set only by student.function, around its quiet re-check: nothing printed, nothing recorded
_QUIET = contextvars.ContextVar("scara_course_checks_quiet", default=False)

RTOL = 1e-6
ATOL = 1e-9
CORRECT, WRONG, NOT_ATTEMPTED = "correct", "wrong", "not attempted"
CALLS_STUB, CALLS_LIBRARY = "calls a stub", "calls the library"
STATUSES = (CORRECT, WRONG, NOT_ATTEMPTED, CALLS_STUB, CALLS_LIBRARY)
JOINT_NAMES = ("theta1", "theta2", "d3")
# the course's page on the report and its errata; hints point to its sections
_ERRATA = "notebooks/report_and_errata.md"
_MATRIX_NAMES = (("x", "y", "z"), JOINT_NAMES)  # rows: the point's coordinates; columns: the joints


# -- what each question refuses while the answer runs (see scara_course._guard) ----------------
_K, _G = "scara_course.kinematics:Scara.", "scara_course._generated:"
_F, _S = "scara_course.fields:", "scara_course.symbolic:"
_PLANNERS = ("scara_course.planner:plan", "scara_course.scenarios:Scenario.plan", "scara_course.batch:plan_many",
             "scara_course._descent:descend", "scara_course._descent:descend_many")
_TORQUES = (_F + "torque", _F + "Field.torque", _F + "potential", _F + "Field.potential",
            _G + "origins_torque_scalar", _G + "origins_torque_trig_scalar")
_QUESTIONS = {q.exercise: q for q in (
    Question("forward_kinematics",
             (_K + "origins", _K + "end_effector", _K + "body_points", _G + "origins_array", _G + "body_points_array",
              _G + "body_points_scalar", _G + "origins_trig_scalar", _G + "body_trig_scalar",
              _S + "origin", _S + "origins", _S + "cumulative_transforms", _S + "link_transforms", _S + "wrist_top",
              _S + "body_segments", _S + "link_point", "scara_course.maps:frame_transforms"),
             "write x3, y3, z3 from the DH table yourself (cos, sin of theta1 and theta1 + theta2)",
             ("scara_course.kinematics:wrap_angle",)),
    Question("inverse_kinematics", (_K + "ik",),
             "write the closed form yourself: cos(theta2) from x^2 + y^2, then atan2 for the angles",
             (_K + "end_effector", _K + "origins", "scara_course.kinematics:wrap_angle",
              "scara_course.kinematics:joint_difference")),
    Question("jacobian",
             (_K + "jacobian", _K + "link_point_jacobian", *(f"{_G}jacobian_{i}_array" for i in range(4)),
              *(f"{_G}link_point_jacobian_{link}_array" for link in ("column", "link1", "link2", "quill")),
              _S + "jacobian", _S + "geometric_jacobian", _S + "link_point_jacobian", *_TORQUES),
             "differentiate x, y, z of the origin by theta1, theta2, d3 yourself (one column per joint)",
             (_K + "origins", _K + "end_effector")),
    Question("cycloidal", ("scara_course.trajectory:cycloidal",),
             "write q0 + (q1 - q0) (tau - sin(2 pi tau) / (2 pi)) yourself, tau = np.linspace(0, 1, n)"),
    Question("attractive_force", (_F + "attractive_force", _F + "attractive_gain", _F + "attractive_potential"),
             "write -zeta (o - o_goal) yourself"),
    Question("repulsive_force", (_F + "repulsive_force", _F + "repulsive_magnitude", _F + "repulsive_potential",
                                 _F + "repulsive_energy"),
             "write eta (1/rho - 1/rho0) / rho^2 times the unit vector (o - b) / rho yourself, 0 beyond rho0"),
    Question("torque", _TORQUES, "write the sum of J^T F over O2 and O3 yourself",
             (_K + "origins", _K + "jacobian", _F + "attractive_force", _F + "repulsive_force", _F + "make_field")),
    Question("descent_step", _PLANNERS, "write q + alpha tau / ||tau|| yourself"),
    Question("plan_path", _PLANNERS, "write the loop yourself: step, clip, stop within eps of the goal",
             (_F + "make_field", _F + "Field.torque", _K + "clip", "scara_course.kinematics:joint_difference")),
    Question("segment_distance", ("scara_course.geometry:closest_on_segment", "scara_course.geometry:body_distances"),
             "write s = (p - a).(b - a) / ||b - a||^2, clip it to [0, 1] and measure to a + s (b - a) yourself"),
    Question("link_point_jacobian",
             (_K + "link_point_jacobian", _K + "jacobian", _S + "link_point_jacobian", _S + "jacobian",
              _S + "geometric_jacobian",
              *(f"{_G}link_point_jacobian_{link}_array" for link in ("column", "link1", "link2", "quill")),
              *(f"{_G}jacobian_{i}_array" for i in range(4))),
             "differentiate the point a + s (b - a) of the link by theta1, theta2, d3 yourself",
             (_K + "origins", _K + "body_points", _S + "link_point")),
    # notebooks 10 and 11
    Question("wave", ("scara_course.navigation:wave", "scara_course.navigation:wavefront"),
             "write the breadth-first wave yourself: a queue from the goal, 0 there, +1 per step to a free node"),
    Question("descend", ("scara_course.navigation:wave", "scara_course.navigation:wavefront",
                         "scara_course.navigation:_descend"),
             "write the descent yourself: from the start, step to a neighbour whose wave value is one less"),
    Question("goal_in_influence", ("scara_course.planner:goal_influence", *_PLANNERS),
             "measure the distances from O2 and O3 at the goal to every obstacle yourself",
             (_K + "origins",)),
    Question("rho0_limit", ("scara_course.planner:goal_influence", *_PLANNERS),
             "measure the distances from O2 and O3 at the goal to every obstacle yourself",
             (_K + "origins",)),
    Question("goal_aware_force",
             (_F + "_goal_aware_force", _G + "goal_aware_force_scalar", _G + "goal_aware_force_array",
              _G + "goal_aware_energy_array", _S + "goal_aware_force", _S + "goal_aware_potential", *_TORQUES),
             "write |e|^n F_classic - (n/2) eta (1/rho - 1/rho0)^2 |e|^(n-2) e yourself, e = o - o_goal",
             (_F + "repulsive_force", _F + "repulsive_energy")),
)}


@dataclass(frozen=True)
class CheckResult:
    """What a check found. Truthy only when the answer is correct on every input.

    Attributes
    ----------
    name : str
        What was checked (the exercise).
    status : {"correct", "wrong", "not attempted", "calls a stub", "calls the library"}
        "calls a stub": the answer is written but calls a function that still raises
        NotImplementedError; "calls the library": it calls the library function that is the
        answer (see each check's *Refuses*).
    passed, total : int
        Inputs that passed, inputs tried (an input that raised counts as failed).
    message : str
        The text the check printed.
    hint : str
        The hint for the first failure ("" if none).
    """

    name: str
    status: str
    passed: int
    total: int
    message: str
    hint: str = ""

    def __bool__(self) -> bool:
        return self.status == CORRECT

    def __repr__(self) -> str:
        return f"CheckResult({self.name!r}: {self.status}, {self.passed}/{self.total} inputs)"


@dataclass
class _Case:
    """One input: a label for the message, the arguments, the expected answer."""

    label: str
    args: tuple
    expected: np.ndarray
    kwargs: dict = field(default_factory=dict)
    extra: dict = field(default_factory=dict)  # data the mistake detectors need


class _AnswerError(Exception):
    """An answer that could not be compared (raised, None, wrong shape...), with the reason."""


def _fmt(value, precision: int = 4) -> str:
    """Short text for an array or number in a message, with ``precision`` digits."""
    if isinstance(value, np.ndarray):
        return np.array2string(value, precision=precision, suppress_small=True, separator=", ").replace("\n", "")
    if isinstance(value, float):
        return f"{value:.{max(precision, 6)}g}"
    if isinstance(value, tuple):
        return "(" + ", ".join(_fmt(v, precision) for v in value) + ")"
    return repr(value)


def _fmt_pair(expected, got) -> tuple[str, str]:
    """expected and got as text, with enough digits that two different values print differently.

    A small step (alpha = 1e-4) on a configuration of order one changes only the fifth digit:
    with four digits a wrong answer would print exactly like the right one.
    """
    for precision in (4, 6, 8, 10, 12, 15, 17):
        e_text, g_text = _fmt(expected, precision), _fmt(got, precision)
        if e_text != g_text:
            break
    return e_text, g_text


def _is_complex(arr: np.ndarray) -> bool:
    """True for a complex array, or an object array (SymPy, Python numbers) holding a non-real entry."""
    if arr.dtype.kind == "c":
        return True
    if arr.dtype.kind != "O":
        return False
    for item in arr.flat:
        if isinstance(item, numbers.Real):
            continue
        try:
            if complex(item).imag != 0:
                return True
        except Exception:  # a symbol, a string...: not a number at all, reported as such later
            continue
    return False


def _arrangement_hint(arr: np.ndarray, shape: tuple[int, ...], expected: np.ndarray | None) -> str:
    """How to rearrange entries that are all there: only a fix that gives the expected answer is named."""
    if len(shape) == 1:
        return f" (right number of entries: return a flat array of shape {shape}, e.g. np.ravel(...))"
    fixes = [("its transpose, .T (rows and columns exchanged)", lambda a: a.T),
             (f"np.reshape(..., {shape})", lambda a: a.reshape(shape)),
             (f"np.reshape(..., {shape[::-1]}).T", lambda a: a.reshape(shape[::-1]).T)]
    if expected is not None and np.all(np.isfinite(arr)):
        for text, fix in fixes:
            try:
                fixed = fix(arr)
            except ValueError:
                continue
            if fixed.shape == shape and _close(fixed, expected):
                return f" (the right entries, wrongly arranged: return {text})"
    return " (the right number of entries, wrongly arranged: rows are the x, y, z or the time steps)"


def _as_answer(got, shape: tuple[int, ...], expected: np.ndarray | None = None) -> np.ndarray:
    """The student's return value as a float array of the expected shape, or a _AnswerError.

    The value comes from student code: converting it may raise anything (a SymPy symbol, an
    object whose ``__float__`` fails...), and every such failure becomes a reason, never a
    crash. A vector returned as a column or a row (a SymPy ``Matrix``, an ``np.matrix``: shape
    (3, 1) or (1, 3)) is accepted where a flat vector is expected, a 1-entry array where a
    number is. Complex numbers are refused (converting them would drop the imaginary part).
    """
    if got is None:
        raise _AnswerError("your function returned None: did you forget the `return` line?")
    if got is Ellipsis:
        raise _AnswerError("your function returned `...`: replace it with your answer")
    if isinstance(got, (str, bytes)):
        raise _AnswerError(f"your function returned a string ({got!r}); expected numbers, shape {shape}")
    try:
        raw = np.asarray(got)
        complex_ = _is_complex(raw)
        arr = None if complex_ else raw.astype(float)
    except Exception as exc:  # the answer is student code: any failure to convert is a finding
        raise _AnswerError(f"your answer could not be read as numbers ({type(exc).__name__}: {exc}); "
                           f"expected shape {shape}") from None
    if complex_:
        raise _AnswerError("your answer contains complex numbers; expected real numbers, shape "
                           f"{shape} (a square root of a negative number? cmath and ** 0.5 give complex ones)")
    if arr.shape != shape and len(shape) <= 1 and arr.size == math.prod(shape) and arr.squeeze().shape == shape:
        arr = arr.reshape(shape)  # a column or a row (SymPy Matrix, np.matrix), or a 1-entry array
    if arr.shape != shape:
        extra = ""
        if arr.ndim == 0:
            extra = " (a single number: a potential or a norm, where a vector was expected?)"
        elif arr.size == math.prod(shape):
            extra = _arrangement_hint(arr, shape, expected)
        raise _AnswerError(f"your answer has shape {arr.shape}, expected {shape}{extra}")
    if not np.all(np.isfinite(arr)):
        raise _AnswerError(f"your answer contains NaN or inf: {_fmt(arr)}")
    return arr


def _close(a, b) -> bool:
    return bool(np.allclose(a, b, rtol=RTOL, atol=ATOL))


def _size_words(ratio: float) -> str:
    """'2.5 times the expected size' or, near 1, '0.02 % longer than expected' (never '1 times')."""
    if 0.5 <= ratio <= 2.0:
        percent = abs(ratio - 1.0) * 100
        return f"{percent:.2g} % {'longer' if ratio > 1 else 'shorter'} than the expected one"
    return f"{ratio:.3g} times the size of the expected one"


def _entry_labels(wrong: np.ndarray, names) -> list[str]:
    if wrong.shape[1] == 1:
        return [names[i] if i < len(names) else f"entry {i}" for (i,) in wrong]
    rows, columns = names
    return [f"row {rows(i) if callable(rows) else rows[i]}, column {columns[j]}" for i, j in wrong]


def _generic_hint(got: np.ndarray, expected: np.ndarray, names=None, directional: bool = False) -> str:
    """A hint from the shape of the error alone, when no known mistake matched.

    ``directional``: the answer is a force, a torque or a step, so its size and direction
    mean something; a position's or a configuration's do not (q + a wrong step points almost
    the same way as q + the right one).
    """
    if _close(got, -expected):
        return "sign: your answer is the negative of the expected one"
    if got.ndim == 2 and got.shape[0] == got.shape[1] and _close(got.T, expected):
        return "your matrix is the transpose of the expected one (rows and columns exchanged)"
    with np.errstate(all="ignore"):  # an answer of 1e308s: the norms overflow, the hint stays readable
        e_norm, g_norm = np.linalg.norm(expected), np.linalg.norm(got)
    if directional and e_norm > 0 and g_norm > 0:
        cosine = float(np.vdot(got, expected) / (e_norm * g_norm))
        if cosine > 1 - 1e-9:
            return f"right direction, wrong size: yours is {_size_words(g_norm / e_norm)}"
        if cosine < -1 + 1e-9:
            return f"opposite direction (sign), and {_size_words(g_norm / e_norm)}"
    if directional and e_norm == 0 and g_norm > 0:
        return "the expected answer is zero here (nothing acts at this input)"
    wrong = np.argwhere(~np.isclose(got, expected, rtol=RTOL, atol=ATOL))
    if expected.ndim == 1:
        names = names or (("x", "y", "z") if expected.size == 3 else tuple(map(str, range(expected.size))))
        return "entries that differ: " + ", ".join(_entry_labels(wrong, names))
    if expected.ndim == 2:
        names = names or ((lambda i: str(i)), tuple(map(str, range(expected.shape[1]))))
        labels = _entry_labels(wrong, names)
        more = f" and {len(labels) - 6} more" if len(labels) > 6 else ""
        return "entries that differ: " + "; ".join(labels[:6]) + more
    return ""


@contextlib.contextmanager
def _quietly():
    """Checks inside print nothing and record nothing (student.function's re-check)."""
    token = _QUIET.set(True)
    try:
        yield
    finally:
        _QUIET.reset(token)


def _report(name: str, status: str, passed: int, total: int, lines: list[str], hint: str = "") -> CheckResult:
    message = "\n".join(lines)
    if not _QUIET.get():
        print(message)
    return CheckResult(name, status, passed, total, message, hint)


def _not_attempted(name: str, total: int, what: str) -> CheckResult:
    return _report(name, NOT_ATTEMPTED, 0, total,
                   [f"{name}: not attempted yet ({what}). Write your answer and run the cell again."])


def _run(name: str, func, cases: list[_Case], shape: tuple[int, ...] | Callable,
         mistakes: list[tuple[str, Callable]] = (), accept: Callable | None = None,
         same: Callable = _close, detectors: list[tuple[str, Callable]] = (),
         names: tuple[str, ...] | None = None, exercise: str | bool | None = None,
         question: Question | None = None, directional: bool = False) -> CheckResult:
    """Call func on every case, compare, and print the verdict with a hint for the first failure.

    ``mistakes`` are (hint, wrong_answer(case)) pairs: when the student's answer equals a known
    wrong answer, that hint is shown. ``accept(case, got)`` replaces the plain comparison
    (for answers that are right in more than one form, such as angles modulo 2 pi);
    ``same(a, b)`` is how a known wrong answer is recognised; ``shape`` may depend on the case.
    ``detectors`` are (hint, predicate(case, got)) pairs for mistakes easier to test than to
    reproduce; ``names`` label the entries of a vector answer in the generic hint.
    A passing answer is saved under ``exercise`` (:func:`scara_course.student.record`).
    While the answer runs, the library functions ``question`` refuses refuse to run
    (:mod:`scara_course._guard`); calling one ends the check with its name.
    """
    if not callable(func):
        if func is Ellipsis or func is None:
            return _not_attempted(name, len(cases), "the answer is still a placeholder")
        return _report(name, WRONG, 0, len(cases),
                       [f"{name}: expected a function, got {type(func).__name__} {func!r}"],
                       "pass the function itself (no parentheses after its name)")
    passed, first, answered = 0, None, []
    for case in cases:
        try:
            try:
                # copies: an answer that changes q in place must change neither the case nor its hints
                args, kwargs = copy.deepcopy(case.args), copy.deepcopy(case.kwargs)
                raw = (_guard.call_answer(question, func, *args, **kwargs) if question is not None
                       else func(*args, **kwargs))
            except LibraryAnswerError as refusal:
                return _report(name, CALLS_LIBRARY, 0, len(cases), [f"{name}: {refusal}"], str(refusal))
            except NotImplementedError as exc:
                stub = _stub_called(func, exc)
                if stub is not None:
                    return _report(name, CALLS_STUB, 0, len(cases),
                                   [f"{name}: your function calls {stub}, which is still the stub (it raises "
                                    f"NotImplementedError): answer that exercise first, then run this cell again."],
                                   f"{stub} is still the stub: answer it first")
                if passed == 0 and first is None:
                    return _not_attempted(name, len(cases), "the function still raises NotImplementedError")
                raise _AnswerError("your function raised NotImplementedError on this input") from None
            except Exception as exc:  # the answer is student code: any exception is a finding
                raise _AnswerError(f"your function raised {type(exc).__name__}: {exc}") from None
            got = _as_answer(raw, shape(case) if callable(shape) else shape, case.expected)
        except _AnswerError as failure:
            why = case.extra.get("on_error")  # what about this input makes answers fail
            first = first or (case, None, f"{failure}; {why}" if why else str(failure))
            continue
        ok = accept(case, got) if accept is not None else _close(got, case.expected)
        answered.append((case, got, ok))
        if ok:
            passed += 1
            continue
        if first is None:
            first = (case, got, "")
    total = len(cases)
    if first is not None and first[1] is not None:
        first = (first[0], first[1], _hint(answered, mistakes, detectors, same)
                 or _generic_hint(first[1], first[0].expected, names, directional))
    if first is None:
        result = _report(name, CORRECT, passed, total, [f"{name}: correct on all {total} inputs."])
        # a lambda is skipped without a note: the assignments' hidden tests wrap answers in lambdas
        if exercise and not _QUIET.get() and getattr(getattr(func, "__code__", None), "co_name", "") != "<lambda>":
            try:
                _answers.record(exercise, func)
            except OSError as exc:  # a read-only directory must not turn a right answer into a crash
                print(f"my_scara.py: {exercise} not saved ({exc.strerror or exc})")
        return result
    case, got, hint = first
    expected_text, got_text = _fmt_pair(case.expected, got) if got is not None else (_fmt(case.expected), "")
    lines = [f"{name}: {passed} of {total} inputs right. First failure:",
             f"  input:    {case.label}",
             f"  expected: {expected_text}"]
    if got is not None:
        lines.append(f"  got:      {got_text}")
    if hint:
        lines.append(f"  hint:     {hint}")
    return _report(name, WRONG, passed, total, lines, hint)


def _own_code(func):
    """The code object of the answer itself (through bound methods, partials and wrappers), or None."""
    seen = 0
    while seen < 10:
        seen += 1
        if isinstance(func, functools.partial):
            func = func.func
        elif hasattr(func, "__func__"):
            func = func.__func__
        elif hasattr(func, "__wrapped__"):
            func = func.__wrapped__
        else:
            break
    code = getattr(func, "__code__", None)
    if code is None:  # an object with a __call__ method
        code = getattr(type(func).__dict__.get("__call__"), "__code__", None)
    return code


def _stub_called(func, exc: BaseException) -> str | None:
    """The name of the function that raised NotImplementedError, if it is not the answer itself.

    The answer's own stub (or a lambda around a stub, as the assignments' hidden tests wrap
    answers) is "not attempted"; an answer that calls another exercise's unfinished stub is
    written, and told which one.
    """
    own = _own_code(func)
    frames = [tb.tb_frame for tb in _walk(exc.__traceback__)]
    frames = [frame.f_code for frame in frames if not _in_package(frame)]  # the check's own frames left out
    if not frames or frames[-1] is own:
        return None
    if own is not None and own.co_name == "<lambda>" and len(frames) == 2 and frames[0] is own:
        return None
    return frames[-1].co_name


def _walk(tb):
    while tb is not None:
        yield tb
        tb = tb.tb_next


def _hint(answered: list, mistakes, detectors, same: Callable) -> str:
    """The hint of the known mistake that explains the answer on every input, or "".

    A mistake is named only if it reproduces every answer (where it is defined) and at least
    one wrong one; a detector only if it fires on every wrong answer. Judging on the first
    failure alone would name a part of the mistake: an answer without any repulsion looks,
    where only O2 is near an obstacle, like one without the repulsion on O2.
    """
    failing = [(case, got) for case, got, ok in answered if not ok]
    for text, wrong in mistakes:
        explained = 0
        for case, got, ok in answered:
            try:
                value = np.asarray(wrong(case), dtype=float)
            except (ArithmeticError, ValueError, IndexError):
                continue
            if value.shape != got.shape or not same(got, value):
                break
            explained += not ok
        else:
            if explained:
                return text
    for text, test in detectors:
        if failing and all(_detects(test, case, got) for case, got in failing):
            return text
    return ""


def _detects(test: Callable, case: _Case, got: np.ndarray) -> bool:
    try:
        return bool(test(case, got))
    except (ArithmeticError, ValueError, IndexError):
        return False


def _configurations(seed: int, n: int, d1: float = 0.3) -> list[np.ndarray]:
    """n seeded configurations: all four quadrants of theta1, both elbows, the quill at both ends too."""
    rng = np.random.default_rng(seed)
    quadrants = np.array([0.4, 1.9, -2.5, -0.9])
    qs = []
    for k in range(n):
        theta1 = quadrants[k % 4] + rng.uniform(-0.3, 0.3)
        theta2 = rng.uniform(0.3, 2.8) * (1 if k % 2 == 0 else -1)
        d3 = rng.uniform(0.0, d1)
        d3 = {1: 0.0, 2: d1}.get(k % 4, d3)  # the quill at the top (d3 = 0) and at the floor (d3 = d1)
        qs.append(np.array([theta1, theta2, d3]))
    return qs


def _label_q(q) -> str:
    return f"q = {_fmt(np.asarray(q))}"


_OTHER_ARM = {"a1": 0.7, "a2": 0.4, "d1": 0.5}


def _arms(func, arm: Scara, default: bool) -> list[tuple[Scara, dict]]:
    """(arm, keyword arguments) the inputs use: the arm, and another one when the answer takes them.

    An answer whose signature has ``a1``, ``a2`` or ``d1`` parameters (the notebooks' stubs
    do) is also called with another arm's lengths, so that a1 and a2 cannot be confused on
    the report's arm, where both are 0.5.
    """
    if not default:
        return [(arm, {})]
    try:
        parameters = inspect.signature(func).parameters
    except (TypeError, ValueError):  # a builtin or an object without a signature
        return [(arm, {})]
    kinds = (inspect.Parameter.POSITIONAL_OR_KEYWORD, inspect.Parameter.KEYWORD_ONLY)
    given = {k: v for k, v in _OTHER_ARM.items() if k in parameters and parameters[k].kind in kinds}
    return [(arm, {})] + ([(Scara(**given), given)] if given else [])


def _ignores_arm(expected_for_default: Callable):
    """Detector: on another arm's input the answer equals the report's arm's answer."""
    def test(case, got):
        if not case.kwargs:
            return False
        return _close(got, expected_for_default(case)) and not _close(got, case.expected)
    return test


def _ignores_arm_hint(case_kwargs_names: str) -> str:
    return (f"your function ignores its {case_kwargs_names} arguments: use them in place of the report's "
            "numbers (0.5, 0.5, 0.3)")


# -- kinematics ------------------------------------------------------------------------------
def check_forward_kinematics(func, arm: Scara | None = None) -> CheckResult:
    """Check ``func(q) -> O3``: the tool point, shape (3,), for q = (theta1, theta2, d3).

    If ``func`` takes ``a1``, ``a2``, ``d1`` keyword arguments (as the notebooks' stubs do),
    some inputs pass another arm's lengths through them.

    Parameters
    ----------
    func : callable
        The student's forward kinematics, for the arm's parameters.
    arm : Scara, optional
        Default ``Scara()``.

    Returns
    -------
    CheckResult
    """
    default = arm is None  # only answers for the report's arm are saved for later notebooks
    arm = arm or Scara()
    cases = []
    for which, (this, kwargs) in enumerate(_arms(func, arm, default)):
        qs = [np.array([0.0, 0.0, 0.0]), *_configurations(1 + which, 7, this.d1)]
        cases += [_Case(_label_q(q) + (f", {_fmt_kwargs(kwargs)}" if kwargs else ""), (q,), this.end_effector(q),
                        kwargs, extra={"q": q, "arm": this}) for q in (qs if not kwargs else qs[1:5])]

    def variant(x, y, z):
        def wrong(c):
            a1, a2, d1 = c.extra["arm"].params
            t1, t2, d = c.extra["q"]
            return np.array([x(a1, a2, d1, t1, t2, d), y(a1, a2, d1, t1, t2, d), z(a1, a2, d1, t1, t2, d)])
        return wrong

    c, s = math.cos, math.sin
    x3 = lambda a1, a2, d1, t1, t2, d: a1 * c(t1) + a2 * c(t1 + t2)  # noqa: E731 - a table of formulas
    y3 = lambda a1, a2, d1, t1, t2, d: a1 * s(t1) + a2 * s(t1 + t2)  # noqa: E731
    z3 = lambda a1, a2, d1, t1, t2, d: d1 - d  # noqa: E731
    deg = math.degrees
    mistakes = [
        (f"the quill moves down as d3 grows: z3 = d1 - d3 (see {_ERRATA}#the-dh-table)",
         variant(x3, y3, lambda a1, a2, d1, t1, t2, d: d1 + d)),
        ("angles add along the chain: link 2 points along theta1 + theta2, not theta2",
         variant(lambda a1, a2, d1, t1, t2, d: a1 * c(t1) + a2 * c(t2),
                 lambda a1, a2, d1, t1, t2, d: a1 * s(t1) + a2 * s(t2), z3)),
        ("the report's typo in T_0^3 (see "
         f"{_ERRATA}#t03-typo): the y entry is a1 sin(theta1) + a2 sin(theta1 + theta2), not a2 + sin(...)",
         variant(x3, lambda a1, a2, d1, t1, t2, d: a1 * s(t1) + a2 + s(t1 + t2), z3)),
        ("x uses cosines and y uses sines: yours are swapped",
         variant(lambda *a: y3(*a), lambda *a: x3(*a), z3)),
        ("a1 and a2 are swapped: link 1 (length a1) turns with theta1, link 2 (length a2) with theta1 + theta2",
         variant(lambda a1, a2, d1, t1, t2, d: a2 * c(t1) + a1 * c(t1 + t2),
                 lambda a1, a2, d1, t1, t2, d: a2 * s(t1) + a1 * s(t1 + t2), z3)),
        ("the angles are in radians: math.cos and np.cos take radians, so do not convert them to degrees",
         variant(lambda a1, a2, d1, t1, t2, d: x3(a1, a2, d1, deg(t1), deg(t2), d),
                 lambda a1, a2, d1, t1, t2, d: y3(a1, a2, d1, deg(t1), deg(t2), d), z3)),
        ("that is O2, the elbow; the exercise asks for O3, the tool point",
         lambda c: c.extra["arm"].origins(c.extra["q"])[2]),
    ]
    detectors = [(_ignores_arm_hint("a1, a2, d1"), _ignores_arm(lambda c: arm.end_effector(c.extra["q"])))]
    return _run("forward kinematics", func, cases, (3,), mistakes, detectors=detectors,
                exercise=default and "forward_kinematics", question=_QUESTIONS["forward_kinematics"])


def _fmt_kwargs(kwargs: dict) -> str:
    return ", ".join(f"{k} = {v:g}" for k, v in kwargs.items())


def check_inverse_kinematics(func, arm: Scara | None = None) -> CheckResult:
    """Check ``func(p, elbow) -> q``: a configuration putting O3 at p, on the requested elbow.

    Right means: the forward kinematics of the answer is p, and theta2 has the sign of the
    branch (``"down"``: sin theta2 >= 0, ``"up"``: <= 0). Angles may differ by multiples of 2 pi.
    The targets cover all four quadrants, both elbows, the quill at both ends of its stroke
    and the arm at full stretch with a rounding overshoot (cos theta2 a hair above 1). If
    ``func`` takes ``a1``, ``a2``, ``d1`` keywords, some targets are for another arm.

    Parameters
    ----------
    func : callable
        ``func(p, elbow)`` with p of shape (3,) and elbow ``"down"`` or ``"up"``.
    arm : Scara, optional
        Default ``Scara()``.

    Returns
    -------
    CheckResult
    """
    default = arm is None  # only answers for the report's arm are saved for later notebooks
    arm = arm or Scara()
    cases = []
    for which, (this, kwargs) in enumerate(_arms(func, arm, default)):
        qs = _configurations(2 + which, 8, this.d1)
        targets = [this.end_effector(q) for q in qs]
        stretch = (this.a1 + this.a2) * (1 + 1e-12)  # full stretch, a rounding overshoot beyond it
        targets.append(np.array([stretch * math.cos(2.0), stretch * math.sin(2.0), 0.5 * this.d1]))
        if this.a1 != this.a2:  # folded: the inner radius, a rounding overshoot inside it
            inner = abs(this.a1 - this.a2) * (1 - 1e-12)
            targets.append(np.array([inner * math.cos(-2.8), inner * math.sin(-2.8), this.d1]))
        edges = len(targets) - 8
        if kwargs:
            targets = targets[:4] + targets[8:]
        for k, p in enumerate(targets):
            elbow = "down" if k % 2 == 0 else "up"
            label = f"p = {_fmt(p)}, elbow = {elbow!r}" + (f", {_fmt_kwargs(kwargs)}" if kwargs else "")
            extra = {"p": p, "arm": this}
            if k >= len(targets) - edges:
                extra["on_error"] = ("at full stretch (or folded) rounding puts cos(theta2) a hair beyond +-1: "
                                     "clip it to [-1, 1] before the square root")
            cases.append(_Case(label, (p, elbow), this.ik(p, elbow), kwargs, extra=extra))

    def accept(case, got):
        elbow = case.args[1]
        branch_ok = math.sin(got[1]) >= -1e-9 if elbow == "down" else math.sin(got[1]) <= 1e-9
        wrapped = np.where(REVOLUTE, wrap_angle(got), got)  # extra turns are right, and not degrees
        return branch_ok and bool(np.allclose(case.extra["arm"].end_effector(wrapped), case.extra["p"],
                                              rtol=RTOL, atol=1e-7))

    def atan_quadrant(case):
        q = case.expected.copy()
        p = case.extra["p"]
        if p[0] >= 0:
            raise ValueError  # atan(y/x) agrees with atan2 here: not this mistake
        return np.array([q[0] + math.pi, q[1], q[2]])  # atan(y/x) is off by pi when x < 0

    def atan2_xy(case):  # atan2(x, y) for the direction of p: pi/2 - the right angle
        q = case.expected.copy()
        p = case.extra["p"]
        q[0] = q[0] - math.atan2(p[1], p[0]) + math.atan2(p[0], p[1])
        return q

    def other_elbow(case):
        return case.extra["arm"].ik(case.extra["p"], "up" if case.args[1] == "down" else "down")

    def degrees(case):
        q = case.expected.copy()
        return np.array([math.degrees(q[0]), math.degrees(q[1]), q[2]])

    mistakes = [
        ("use atan2(y, x): atan(y / x) puts theta1 in the wrong half-plane when x < 0 (see "
         f"{_ERRATA}#inverse-kinematics-atan2)", atan_quadrant),
        ("atan2 takes y first: the direction of p is atan2(y, x), not atan2(x, y)", atan2_xy),
        ("wrong elbow: 'down' has sin(theta2) = +sqrt(1 - cos^2), 'up' has -sqrt(...) "
         "(the report keeps only the + branch)", other_elbow),
        ("wrong elbow: yours always gives the 'down' branch (the report keeps only sin(theta2) = +sqrt(1 - cos^2)); "
         "for elbow = 'up' use sin(theta2) = -sqrt(1 - cos^2)",
         lambda c: c.extra["arm"].ik(c.extra["p"], "down")),
        ("the angles are in radians: math.atan2 gives radians, so do not convert them to degrees", degrees),
        ("the stroke: z3 = d1 - d3, so d3 = d1 - z (the report leaves d3 out)",
         lambda c: np.array([c.expected[0], c.expected[1], c.extra["p"][2]])),
        ("the stroke: z3 = d1 - d3, so d3 = d1 - z",
         lambda c: np.array([c.expected[0], c.expected[1], c.extra["p"][2] - c.extra["arm"].d1])),
    ]

    def ignores_arm(case, got):  # on another arm's target, the report's arm's angles and stroke
        if not case.kwargs:
            return False
        wrapped = np.where(REVOLUTE, wrap_angle(got), got)
        return bool(np.allclose(arm.end_effector(wrapped)[:2], case.extra["p"][:2], rtol=RTOL, atol=1e-7)
                    or np.isclose(got[2], arm.d1 - case.extra["p"][2]))

    def theta2_off_by_pi(case, got):  # atan(s / c) instead of atan2(s, c)
        return any(abs(wrap_angle(got[1] - sign * case.expected[1] + math.pi)) < 1e-6 for sign in (1, -1))

    detectors = [("theta2 is off by pi: atan(sin / cos) loses the sign of cos(theta2); "
                  "use atan2(sin(theta2), cos(theta2))", theta2_off_by_pi),
                 (_ignores_arm_hint("a1, a2, d1"), ignores_arm)]
    return _run("inverse kinematics", func, cases, (3,), mistakes, accept=accept, same=_same_modulo_turns,
                detectors=detectors, names=JOINT_NAMES, exercise=default and "inverse_kinematics",
                question=_QUESTIONS["inverse_kinematics"])


def _same_modulo_turns(a, b) -> bool:
    """Configurations equal with the revolute joints compared modulo 2 pi."""
    return _close(joint_difference(a, b), 0.0)


def check_jacobian(func, origin: int = 3, arm: Scara | None = None) -> CheckResult:
    r"""Check ``func(q) -> J``: the linear-velocity Jacobian :math:`\partial O_i/\partial q`, shape (3, 3).

    Rows are x, y, z of the origin, columns the joints theta1, theta2, d3. If ``func`` takes
    ``a1``, ``a2`` keywords (as the notebooks' stubs do), some inputs pass another arm's lengths.

    Parameters
    ----------
    func : callable
        The student's Jacobian of origin ``origin``.
    origin : int
        Which origin (2 or 3 in the course; 0..3 allowed).
    arm : Scara, optional
        Default ``Scara()``.

    Returns
    -------
    CheckResult
    """
    default = arm is None  # only answers for the report's arm are saved for later notebooks
    arm = arm or Scara()
    cases = []
    for which, (this, kwargs) in enumerate(_arms(func, arm, default)):
        qs = [np.array([0.3, 0.0, 0.1]), *_configurations(3 + which, 6, this.d1)]
        cases += [_Case(_label_q(q) + (f", {_fmt_kwargs(kwargs)}" if kwargs else ""), (q,), this.jacobian(q, origin),
                        kwargs, extra={"q": q, "arm": this}) for q in (qs if not kwargs else qs[1:5])]

    def flip_stroke(case):
        j = case.expected.copy()
        if j[2, 2] == 0:
            raise ValueError
        j[2, 2] = -j[2, 2]
        return j

    def column_one_link1_only(case):  # d(O3)/d(theta1) written as if only link 1 turned
        j = case.expected.copy()
        t1 = case.extra["q"][0]
        a1 = case.extra["arm"].a1
        j[:, 0] = [-a1 * math.sin(t1), a1 * math.cos(t1), 0.0]
        return j

    def columns_swapped(case):
        return case.expected[:, [1, 0, 2]]

    mistakes = [
        ("the quill moves O3 down: the entry in row z, column d3 is -1", flip_stroke),
        ("rows are the x, y, z of the point, columns the joints: yours is transposed (use .T)",
         lambda c: c.expected.T),
        ("theta1 turns both links: column theta1 has a1 and a2 terms", column_one_link1_only),
        ("columns theta1 and theta2 are swapped: column j is dO/d(q_j), in the order theta1, theta2, d3",
         columns_swapped),
    ]
    detectors = [(_ignores_arm_hint("a1, a2"), _ignores_arm(lambda c: arm.jacobian(c.extra["q"], origin)))]
    return _run(f"Jacobian of O{origin}", func, cases, (3, 3), mistakes, detectors=detectors, names=_MATRIX_NAMES,
                exercise=default and {3: "jacobian", 2: "jacobian2"}.get(origin), question=_QUESTIONS["jacobian"])


LINKS = ("column", "link1", "link2", "quill")


def check_link_point_jacobian(func, link: str = "link2", arm: Scara | None = None) -> CheckResult:
    r"""Check ``func(q, s) -> J``: the Jacobian of the point at fraction s along a body segment, shape (3, 3).

    The point is :math:`P(s) = (1 - s)A + sB` between the segment's ends A and B (see
    :meth:`Scara.body_points`: column base - column top - O2 - quill top - O3), and
    :math:`J = \partial P/\partial q`, the matrix a floating repulsive control point needs
    (``Scara.link_point_jacobian``; ``symbolic.link_point_jacobian`` derives it). The inputs
    include both ends, s = 0 and s = 1, and the quill at both ends of its stroke.

    Parameters
    ----------
    func : callable
        ``func(q, s)``, q of shape (3,), s a float in [0, 1]; for example a function made by
        ``sympy.lambdify((q, s), ...)`` (its result is converted to a float array).
    link : {"column", "link1", "link2", "quill"}
        Which segment.
    arm : Scara, optional
        Default ``Scara()``.

    Returns
    -------
    CheckResult
    """
    if link not in LINKS:
        raise InputValueError(f"link must be one of {', '.join(map(repr, LINKS))}; got {link!r}")
    default = arm is None  # only answers for the report's arm are saved for later notebooks
    arm = arm or Scara()
    qs = [np.array([0.4, 1.1, 0.0]), np.array([-2.2, -0.7, arm.d1]), *_configurations(11, 6)]
    fractions = [0.0, 1.0, 0.3, 0.75, 0.5, 1.0, 0.0, 0.9]
    cases = [_Case(f"{_label_q(q)}, s = {s:g}", (q, s), arm.link_point_jacobian(q, link, s), extra={"q": q, "s": s})
             for q, s in zip(qs, fractions, strict=True)]

    def at_end(case):  # s left out: the Jacobian of the far end B
        return arm.link_point_jacobian(case.extra["q"], link, 1.0)

    def scaled(case):  # s times the Jacobian of B: forgets that A moves too
        return case.extra["s"] * arm.link_point_jacobian(case.extra["q"], link, 1.0)

    mistakes = [
        ("rows are the x, y, z of the point, columns the joints: yours is transposed", lambda c: c.expected.T),
        ("s is missing: that is the Jacobian of the segment's far end; P(s) = (1 - s) A + s B", at_end),
        ("the first end A moves too: J = (1 - s) dA/dq + s dB/dq, not s dB/dq", scaled),
    ]
    return _run(f"Jacobian of the point at s along {link}", func, cases, (3, 3), mistakes,
                names=_MATRIX_NAMES, exercise=default and f"link_point_jacobian_{link}",
                question=_QUESTIONS["link_point_jacobian"])


def check_cycloidal(func) -> CheckResult:
    r"""Check ``func(q0, q1, n) -> q``: n samples of the cycloidal trajectory, shape (n, 3).

    .. math:: q(\tau) = q_0 + (q_1 - q_0)\left(\tau - \frac{\sin 2\pi\tau}{2\pi}\right),
              \quad \tau = 0, \tfrac{1}{n-1}, \ldots, 1.

    Parameters
    ----------
    func : callable
        q0 and q1 have shape (3,), n is an int >= 2.

    Returns
    -------
    CheckResult
    """
    rng = np.random.default_rng(9)
    cases = []
    for n in (2, 5, 11, 50):
        q0, q1 = rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3)
        cases.append(_Case(f"q0 = {_fmt(q0)}, q1 = {_fmt(q1)}, n = {n}", (q0, q1, n), cycloidal(q0, q1, n),
                           extra={"n": n}))

    def profile(case, shape):
        q0, q1, n = case.args
        tau = np.linspace(0.0, 1.0, n)[:, None]
        return q0 + (q1 - q0) * shape(tau)

    mistakes = [
        ("the sine term is divided by 2 pi: s(tau) = tau - sin(2 pi tau) / (2 pi)",
         lambda c: profile(c, lambda t: t - np.sin(2 * np.pi * t))),
        ("sign of the sine term: s(tau) = tau - sin(2 pi tau) / (2 pi), which starts slowly",
         lambda c: profile(c, lambda t: t + np.sin(2 * np.pi * t) / (2 * np.pi))),
        ("that is a straight line in time (constant speed): the cycloid adds - sin(2 pi tau) / (2 pi)",
         lambda c: profile(c, lambda t: t)),
        ("tau runs from 0 to 1 with both ends included: np.linspace(0, 1, n)",
         lambda c: profile(c, lambda t: np.linspace(0.0, 1.0, c.extra["n"] + 1)[:-1, None]
                           - np.sin(2 * np.pi * np.linspace(0.0, 1.0, c.extra["n"] + 1)[:-1, None]) / (2 * np.pi))),
    ]
    return _run("cycloidal trajectory", func, cases, lambda case: (case.extra["n"], 3), mistakes, exercise="cycloidal",
                question=_QUESTIONS["cycloidal"])


# -- fields ----------------------------------------------------------------------------------
def _points(seed: int, n: int) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    return [rng.uniform(-1.0, 1.0, 3) for _ in range(n)]


def check_attractive_force(func) -> CheckResult:
    r"""Check ``func(o, o_goal, zeta) -> F``: the parabolic well's force :math:`-\zeta(o - o_f)`, shape (3,).

    Parameters
    ----------
    func : callable
        o and o_goal have shape (3,), zeta is a float.

    Returns
    -------
    CheckResult
    """
    pts, goals = _points(4, 6), _points(5, 6)
    zetas = (3.0, 2.5, 1.0, 0.7, 4.0, 2.0)
    goals[3] = pts[3].copy()  # at the goal: no pull at all
    cases = [_Case(f"o = {_fmt(o)}, o_goal = {_fmt(g)}, zeta = {z}", (o, g, z), fields.attractive_force(o, g, z))
             for o, g, z in zip(pts, goals, zetas, strict=True)]
    mistakes = [
        ("sign: your force points away from the goal (the report's sign error, see "
         f"{_ERRATA}#attractive-force-sign): "
         "F = -zeta (O - O_f), so the descent runs downhill", lambda c: -c.expected),
        ("zeta is missing: the force is zeta times the offset", lambda c: c.expected / c.args[2]),
        ("no 1/2 in the force: d/dx of (1/2) zeta x^2 is zeta x", lambda c: 0.5 * c.expected),
        ("zeta appears once: F = -zeta (O - O_f), not -zeta^2 (O - O_f)", lambda c: c.expected * c.args[2]),
    ]
    return _run("attractive force", func, cases, (3,), mistakes, exercise="attractive_force",
                question=_QUESTIONS["attractive_force"], directional=True)


# dividing the bracket by rho instead of rho^2 and forgetting the unit vector give the same numbers
_ONE_RHO_MISSING = ("a factor 1/rho is missing: F = eta (1/rho - 1/rho0) / rho^2 times the unit vector "
                    "grad rho = (o - b) / rho (the chain rule gives the 1/rho^2; divide the offset by rho)")


def check_repulsive_force(func) -> CheckResult:
    r"""Check ``func(o, b, eta, rho0) -> F``: the repulsive force of one point obstacle b on o.

    .. math:: F = \eta\left(\frac1\rho - \frac1{\rho_0}\right)\frac1{\rho^2}\,\frac{o - b}{\rho}
              \ (\rho \le \rho_0), \qquad 0 \ (\rho > \rho_0),\qquad \rho = \lVert o - b\rVert.

    Parameters
    ----------
    func : callable
        o and b have shape (3,); eta and rho0 are floats. Returns shape (3,).

    Returns
    -------
    CheckResult
    """
    rng = np.random.default_rng(6)
    cases = []
    for rho, eta, rho0 in [(0.05, 0.5, 0.2), (0.12, 0.5, 0.2), (0.19, 0.5, 0.2), (0.3, 1.0, 0.5),
                           (0.02, 0.3, 0.1), (0.25, 0.5, 0.2), (0.6, 0.5, 0.2)]:
        b = rng.uniform(-0.8, 0.8, 3)
        direction = rng.normal(size=3)
        o = b + rho * direction / np.linalg.norm(direction)
        expected = fields.repulsive_force(o, b[None, :], eta, rho0)
        cases.append(_Case(f"o = {_fmt(o)}, b = {_fmt(b)}, eta = {eta}, rho0 = {rho0} (rho = {rho})",
                           (o, b, eta, rho0), expected, extra={"rho": rho}))
    # exactly on the edge of the influence, rho = rho0 (the offset is exact in floating point): no force
    edge = (np.array([0.0, 0.2, 0.0]), np.zeros(3), 0.5, 0.2)
    cases.insert(3, _Case(f"o = {_fmt(edge[0])}, b = {_fmt(edge[1])}, eta = 0.5, rho0 = 0.2 (rho = rho0 = 0.2)",
                          edge, fields.repulsive_force(edge[0], edge[1][None, :], 0.5, 0.2), extra={"rho": 0.2}))

    def squared(case):
        o, b, eta, rho0 = case.args
        rho = case.extra["rho"]
        if rho > rho0:
            raise ValueError
        return eta * (1 / rho - 1 / rho0) ** 2 / rho**2 * (o - b) / rho

    def no_cutoff(case):
        o, b, eta, rho0 = case.args
        rho = case.extra["rho"]
        if rho <= rho0:
            raise ValueError
        return eta * (1 / rho - 1 / rho0) / rho**2 * (o - b) / rho

    def unnormalised(case):  # (o - b) used instead of the unit vector grad rho
        o, b, eta, rho0 = case.args
        rho = case.extra["rho"]
        if rho > rho0:
            raise ValueError
        return eta * (1 / rho - 1 / rho0) / rho**2 * (o - b)

    def one_rho(case):  # 1/rho where the chain rule gives 1/rho^2
        o, b, eta, rho0 = case.args
        rho = case.extra["rho"]
        if rho >= rho0:
            raise ValueError
        return eta * (1 / rho - 1 / rho0) / rho * (o - b) / rho

    mistakes = [
        ("you squared the bracket (the report's mistake in section 2.2, see "
         f"{_ERRATA}#repulsive-force-square): the force is the gradient of "
         "(1/2) eta (1/rho - 1/rho0)^2, so the bracket appears once", squared),
        (_ONE_RHO_MISSING, one_rho),
        ("sign: your force pulls o towards the obstacle; grad rho = (o - b)/rho points away from b",
         lambda c: -c.expected),
        ("beyond the radius of influence (rho > rho0) the force is zero", no_cutoff),
        (_ONE_RHO_MISSING, unnormalised),
    ]
    return _run("repulsive force", func, cases, (3,), mistakes, exercise="repulsive_force",
                question=_QUESTIONS["repulsive_force"], directional=True)


def _near(point: np.ndarray, rho: float, rng: np.random.Generator) -> np.ndarray:
    """A point at distance rho from point, in a seeded random direction."""
    direction = rng.normal(size=3)
    return point + rho * direction / np.linalg.norm(direction)


def _torque_inputs(arm: Scara, obstacles: np.ndarray, rho0: float) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """(q, goal, obstacles) triples on which every term of the torque matters.

    Configurations in all four quadrants of theta1, both elbows, the quill at both ends of its
    stroke; several goals. With obstacles: the caller's (with inputs near them), and obstacle
    sets the check places itself, so that O2 and O3 are each inside rho0 of an obstacle on
    several inputs (alone and together, one obstacle and two at once), with an obstacle just
    beyond rho0 too (where the force must be zero).
    """
    rng = np.random.default_rng(17)
    goals = [np.array([math.pi / 2, 2 * math.pi / 3, 0.3]), np.array([-2.4, -1.3, 0.05]), np.array([0.6, 2.2, 0.15])]
    qs = _configurations(7, 6)
    qs[1][2], qs[2][2] = 0.0, arm.d1  # the quill at the top and at the floor
    if obstacles is None:
        return [(q, goals[k % len(goals)], None) for k, q in enumerate(qs)]
    triples = [(q, goals[k % len(goals)], obstacles) for k, q in enumerate(qs[:3])]
    for b in obstacles[:3]:  # near the caller's obstacles
        try:
            q = arm.ik(b * np.array([0.92, 0.92, 1.0]))
        except ValueError:
            continue
        triples.append((q, goals[0], obstacles))
    for k, q in enumerate(qs):
        o2, o3 = arm.origins(q)[2:]
        far = _near(o3, 2.0, rng)  # out of everything's reach
        near_o2, near_o3 = _near(o2, rho0 * rng.uniform(0.35, 0.8), rng), _near(o3, rho0 * rng.uniform(0.35, 0.8), rng)
        if np.linalg.norm(near_o2 - o3) <= rho0 or np.linalg.norm(near_o3 - o2) <= rho0:
            near_o2, near_o3 = _near(o2, 0.5 * rho0, rng), _near(o3, 0.5 * rho0, rng)
        sets = (
            [near_o2, far],  # O2 alone inside
            [near_o3, _near(o3, 1.3 * rho0, rng)],  # O3 inside one, just beyond rho0 of the other
            [near_o2, near_o3, _near(o2, 0.7 * rho0, rng)],  # both, and two obstacles on O2
        )
        chosen = np.array(sets[k % 3])
        triples.append((q, goals[k % len(goals)], chosen))
    return triples


def check_torque(func, obstacles=None, arm: Scara | None = None) -> CheckResult:
    r"""Check a joint-torque function, :math:`\tau = \sum_i J_i^T F_i` over O2 and O3, shape (3,).

    Without ``obstacles`` the answer is ``func(q, goal)`` and only the attractive forces count
    (with the report's gains zeta = (3, 2.5)); with them it is ``func(q, goal, obstacles)``
    and the repulsive forces (eta = (0.5, 0.5), rho0 = 0.2) count too. Besides ``obstacles``,
    the check passes obstacle sets of its own, placed so that O2 and O3 are each inside the
    radius of influence on several inputs.

    Parameters
    ----------
    func : callable
    obstacles : array_like, shape (M, 3), optional
    arm : Scara, optional
        Default ``Scara()``.

    Returns
    -------
    CheckResult
    """
    default = arm is None  # only answers for the report's arm are saved for later notebooks
    arm = arm or Scara()
    zeta, eta, rho0 = (3.0, 2.5), (0.5, 0.5), 0.2
    obs = None if obstacles is None else validate_obstacles(obstacles)
    cases = []
    for q, goal, these in _torque_inputs(arm, obs, rho0):
        field_ = fields.make_field(goal, () if these is None else these, arm=arm, zeta=zeta, eta=eta, rho0=rho0)
        args = (q, goal) if these is None else (q, goal, these)
        label = _label_q(q) + f", goal = {_fmt(goal)}" + ("" if these is None else f", obstacles = {_fmt(these)}")
        cases.append(_Case(label, args, field_.torque(q), extra={"q": q, "goal": goal, "field": field_}))

    def forces(case, *, gains=zeta, squared=False, repel=(True, True), cutoff=True):
        """The forces on O2 and O3 for this case, with one mistake or none."""
        f = case.extra["field"]
        o = arm.origins(case.extra["q"])
        out = []
        for k, i in enumerate((2, 3)):
            force = fields.attractive_force(o[i], f.goal_origins[k], gains[k])
            for b in f.obstacles if repel[k] else ():
                offset = o[i] - b
                rho = float(np.linalg.norm(offset))
                if rho <= rho0 or not cutoff:
                    bracket = 1 / rho - 1 / rho0
                    force = force + eta[k] * (bracket**2 if squared else bracket) / rho**2 * offset / rho
            out.append(force)
        return out

    def total(case, jacobians=(2, 3), transpose=True, **kw):
        q = case.extra["q"]
        tau = np.zeros(3)
        for force, i in zip(forces(case, **kw), jacobians, strict=True):
            if i is None:
                continue
            j = arm.jacobian(q, i)
            tau = tau + (j.T @ force if transpose else j @ force)
        return tau

    repulsion = obstacles is not None
    mistakes = [
        ("transpose: a workspace force maps to joint torques through J^T F, not J F",
         lambda c: total(c, transpose=False)),
        ("sign: the torque is J^T F with F = -grad U; yours points uphill (check the attractive force's sign)",
         lambda c: -c.expected),
        ("O2 counts too: tau = J2^T F2 + J3^T F3 (yours has only the O3 term)", lambda c: total(c, (None, 3))),
        ("O3 counts too: tau = J2^T F2 + J3^T F3 (yours has only the O2 term)", lambda c: total(c, (2, None))),
        ("J2 and J3 are swapped: the force on O2 goes through J2^T, the force on O3 through J3^T",
         lambda c: total(c, (3, 2))),
        ("the gains are swapped: zeta2 = 3 pulls O2, zeta3 = 2.5 pulls O3", lambda c: total(c, gains=zeta[::-1])),
    ]
    if repulsion:
        mistakes += [
            ("the repulsive forces are missing: add each obstacle's repulsive force on O2 and on O3",
             lambda c: total(c, repel=(False, False))),
            ("the obstacles push O2 too: add each obstacle's repulsive force on O2 (yours repels only O3)",
             lambda c: total(c, repel=(False, True))),
            ("the obstacles push O3 too: add each obstacle's repulsive force on O3 (yours repels only O2)",
             lambda c: total(c, repel=(True, False))),
            ("you squared the bracket in the repulsive force (the report's mistake, see "
             f"{_ERRATA}#repulsive-force-square): eta (1/rho - 1/rho0) / rho^2 times the unit vector",
             lambda c: total(c, squared=True)),
            ("beyond the radius of influence (rho > rho0 = 0.2) an obstacle's force is zero",
             lambda c: total(c, cutoff=False)),
        ]
    return _run("joint torque", func, cases, (3,), mistakes, names=("tau1", "tau2", "tau3"),
                exercise=default and ("attractive_torque" if obstacles is None else "torque"),
                question=_QUESTIONS["torque"], directional=True)


def check_descent_step(func) -> CheckResult:
    r"""Check ``func(q, tau, alpha) -> q_next``: one normalised step, :math:`q + \alpha\,\tau/\lVert\tau\rVert`.

    Parameters
    ----------
    func : callable
        q and tau have shape (3,), alpha is a float. Returns shape (3,).

    Returns
    -------
    CheckResult
    """
    rng = np.random.default_rng(8)
    cases = []
    for alpha in (1e-4, 1e-3, 0.01, 0.05, 0.1):
        q = rng.uniform(-1, 1, 3)
        tau = rng.normal(size=3) * rng.uniform(0.1, 5.0)
        cases.append(_Case(f"q = {_fmt(q)}, tau = {_fmt(tau)}, alpha = {alpha}", (q, tau, alpha),
                           q + alpha * tau / np.linalg.norm(tau)))
    def along(c, scale):
        q, tau, alpha = c.args
        return q + alpha * tau * scale(tau)

    mistakes = [
        ("tau = -grad U already points downhill: step along +tau, not -tau",
         lambda c: along(c, lambda t: -1 / np.linalg.norm(t))),
        ("normalise: divide tau by its norm, so every step has length alpha",
         lambda c: along(c, lambda t: 1.0)),
        ("divide tau by its norm ||tau||, not by its square: every step has length alpha",
         lambda c: along(c, lambda t: 1 / np.linalg.norm(t) ** 2)),
        ("the norm is the Euclidean one, np.linalg.norm(tau) = sqrt(tau1^2 + tau2^2 + tau3^2), "
         "not the sum of |tau_i|", lambda c: along(c, lambda t: 1 / np.abs(t).sum())),
        ("the norm is the Euclidean one, np.linalg.norm(tau), not the largest |tau_i|",
         lambda c: along(c, lambda t: 1 / np.abs(t).max())),
        ("you returned the step, not the new configuration: add it to q",
         lambda c: c.args[2] * c.args[1] / np.linalg.norm(c.args[1])),
    ]

    def step_size(case, got):  # the step points along tau but is not alpha long
        q, tau, alpha = case.args
        step = got - q
        length = float(np.linalg.norm(step))
        cosine = float(np.dot(step, tau) / (length * np.linalg.norm(tau))) if length > 0 else 0.0
        return cosine > 1 - 1e-9 and not math.isclose(length, alpha, rel_tol=1e-6)

    detectors = [("your step q_next - q points along tau but its length is not alpha: "
                  "q_next = q + alpha tau / ||tau||", step_size)]
    return _run("descent step", func, cases, (3,), mistakes, names=JOINT_NAMES, exercise="descent_step",
                question=_QUESTIONS["descent_step"], detectors=detectors)


def _loop_path(start, goal, obstacles, alpha: float, eps: float, max_iters: int) -> np.ndarray:
    """The planning loop as the exercise states it: normalised steps, clipped after each one."""
    arm = Scara()
    field_ = fields.make_field(goal, obstacles)
    path = [np.asarray(start, dtype=float)]
    while len(path) <= max_iters and np.linalg.norm(joint_difference(path[-1], goal)) >= eps:
        tau = field_.torque(path[-1])
        path.append(arm.clip(path[-1] + alpha * tau / np.linalg.norm(tau)))
    return np.array(path)


@functools.lru_cache(maxsize=1)
def _plan_path_cases() -> tuple:
    """The planning loop's inputs and paths (computed once: a few hundred steps each).

    Steps large enough that a check stays fast; max_iters a few times the steps needed, so
    that a loop that never stops (angles compared without the wrap) ends soon.
    """

    free = seed_free()
    inputs = [(free.start, free.goal, (), 1e-2, 2e-2, 1000,
               "the path ends at the first configuration within eps of the goal, the start is its row 0"),
              (LOOP_START, LOOP_GOAL, LOOP_OBSTACLES, 1e-2, 2e-2, 1000,
               "on this path the quill reaches the floor and theta1 passes pi: clip after every step "
               "(arm.clip) and compare the angles modulo 2 pi (joint_difference)"),
              (free.start, free.goal, (), 1e-3, 2e-3, 50,
               "after max_iters steps the loop stops: the path then has max_iters + 1 rows")]
    cases = []
    for start, goal, obstacles, alpha, eps, max_iters, why in inputs:
        args = (np.array(start), np.array(goal), np.array(obstacles, dtype=float).reshape(-1, 3))
        kwargs = {"alpha": alpha, "eps": eps, "max_iters": max_iters}
        label = (f"start = {_fmt(args[0])}, goal = {_fmt(args[1])}, obstacles = {_fmt(args[2])}, "
                 f"alpha = {alpha:g}, eps = {eps:g}, max_iters = {max_iters}")
        cases.append((label, args, _loop_path(*args, alpha, eps, max_iters), kwargs, why))
    return tuple(cases)


def check_plan_path(func) -> CheckResult:
    r"""Check ``func(start, goal, obstacles, alpha, eps, max_iters) -> path``: the planning loop, shape (K + 1, 3).

    The path runs from the start to the first configuration within ``eps`` of the goal (angles
    compared modulo 2 pi), each step :math:`q + \alpha\tau/\lVert\tau\rVert` with
    :math:`\tau` = ``fields.make_field(goal, obstacles).torque(q)``, clipped to the joint limits
    after the step; at most ``max_iters`` steps. The inputs include a path on which the clip
    and the angle wrap matter (:data:`LOOP_START` ...), and one stopped by ``max_iters``.

    Parameters
    ----------
    func : callable
        Called with keyword arguments ``alpha``, ``eps`` and ``max_iters``.

    Returns
    -------
    CheckResult
    """
    cases = [_Case(label, args, expected.copy(), dict(kwargs), extra={"on_error": why})
             for label, args, expected, kwargs, why in _plan_path_cases()]

    def shape(case):
        return case.expected.shape

    return _run("planning loop", func, cases, shape, question=_QUESTIONS["plan_path"],
                names=((lambda i: f"step {i}"), JOINT_NAMES), exercise="plan_path")


def check_segment_distance(func) -> CheckResult:
    r"""Check ``func(p, a, b) -> distance``: from the point p to the segment ab, a float.

    .. math:: s^* = \operatorname{clip}\left(\frac{(p - a)\cdot(b - a)}{\lVert b - a\rVert^2}, 0, 1\right),
              \qquad \rho = \lVert p - (a + s^*(b - a))\rVert.

    Parameters
    ----------
    func : callable
        p, a and b have shape (3,). Returns a number (shape ()).

    Returns
    -------
    CheckResult
    """
    rng = np.random.default_rng(10)
    cases = []
    for where in (0.5, 0.1, -0.6, 1.7, 0.9, 2.5):  # the foot of the perpendicular: inside and beyond both ends
        a, b = rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3)
        side = np.cross(b - a, rng.normal(size=3))
        p = a + where * (b - a) + 0.3 * side / np.linalg.norm(side)
        _, nearest = closest_on_segment(p, a, b)
        cases.append(_Case(f"p = {_fmt(p)}, a = {_fmt(a)}, b = {_fmt(b)}", (p, a, b),
                           np.asarray(np.linalg.norm(p - nearest))))

    def to_line(case):  # the perpendicular distance to the infinite line through a and b
        p, a, b = case.args
        d = b - a
        return np.linalg.norm(np.cross(p - a, d)) / np.linalg.norm(d)

    def nearest_end(case):
        p, a, b = case.args
        return min(np.linalg.norm(p - a), np.linalg.norm(p - b))

    mistakes = [
        ("clip s to [0, 1]: beyond an end of the segment the nearest point is that end, not a point of the line",
         to_line),
        ("inside the segment the nearest point is the foot of the perpendicular, not an end", nearest_end),
        ("that is the squared distance: take its square root (np.linalg.norm of p minus the nearest point)",
         lambda c: c.expected**2),
    ]
    return _run("distance to a segment", func, cases, (), mistakes, exercise="segment_distance",
                question=_QUESTIONS["segment_distance"])


# -- values ----------------------------------------------------------------------------------
@dataclass(frozen=True)
class _Answer:
    """A named value an exercise asks for: how to compute it, how close is close, hints.

    ``concept`` is the hint shown for a wrong answer that no specific hint recognises: it says
    where the number comes from, never which way the answer lies or how far off it is.
    """

    question: str
    compute: Callable[[], float]
    tolerance: float = 1e-6  # absolute
    hints: tuple[tuple[Callable[[float, float], bool], str], ...] = ()
    concept: str = ""
    rtol: float = 0.0  # relative tolerance, for values read off a log slider


def _explorer_plan(obstacles=None, **overrides):
    """A plan with the explorer's keywords (notebook 09): eta drives O2, O3 and the links alike."""

    scenario = seed_obstacles()
    if obstacles is not None:
        scenario = scenario.replace(obstacles=obstacles)
    eta = overrides.pop("eta", None)
    if eta is not None:
        overrides.update(eta=(eta, eta), eta_body=eta)
    return scenario.plan(**overrides)


@functools.lru_cache(maxsize=1)
def _explorer_links_eta(clearance: float = 0.15) -> float:
    """The eta below which, in links mode, the body comes within ``clearance`` of an obstacle.

    Bisection in log10(eta) on the explorer's range [1e-3, 0.5]; the smallest body clearance
    grows with eta there (checked on the slider's notches).
    """
    low, high = -3.0, math.log10(0.5)  # clearance < 0.15 at 1e-3, > 0.15 at 0.5
    while high - low > 1e-4:
        mid = 0.5 * (low + high)
        if _explorer_plan(eta=10**mid, control_points="links").min_body_clearance < clearance:
            low = mid
        else:
            high = mid
    return 10 ** (0.5 * (low + high))


def _goal_influence_radius() -> float:
    """Smallest distance between a goal origin (O2 or O3 at q_f) and an obstacle, report's scene."""

    scenario = seed_obstacles()
    goal_origins = scenario.arm.origins(scenario.goal)[2:]
    return float(np.linalg.norm(goal_origins[:, None, :] - scenario.obstacles[None, :, :], axis=-1).min())


def _b2_low() -> np.ndarray:

    obstacles = seed_obstacles().obstacles.copy()
    obstacles[1, 2] = 0.05
    return obstacles


def _scenario_plan(kind: str, **overrides):

    return (seed_free() if kind == "free" else seed_obstacles()).plan(**overrides)


def _jacobian_rank_at(theta2: float) -> float:
    return float(np.linalg.matrix_rank(Scara().jacobian([0.4, theta2, 0.1], 3)))


# notebook 07's trap: a point obstacle ("lamp") a height h above the circle O2 moves on
TRAP_START = (-0.8, 0.9, 0.1)
TRAP_GOAL = (0.8, 0.9, 0.1)


def trap_obstacle(h: float, angle: float = 0.0, arm: Scara | None = None) -> np.ndarray:
    """The trap of notebook 07: a point obstacle h above the circle O2 moves on.

    Parameters
    ----------
    h : float
        Height above the links' plane z = d1, metres.
    angle : float
        Where on the circle (the theta1 of O2 below it), radians.
    arm : Scara, optional
        Default ``Scara()``.

    Returns
    -------
    ndarray, shape (1, 3)
        ``(a1 cos(angle), a1 sin(angle), d1 + h)``, ready to pass as ``obstacles``.
    """
    arm = arm or Scara()
    return np.array([[arm.a1 * math.cos(angle), arm.a1 * math.sin(angle), arm.d1 + h]])


# notebook 06, exercise 2: a loop whose count depends on the clip (the quill reaches the floor under
# the obstacle) and on the angle wrap (theta1 goes from -2.84 down through -pi to the goal's 2.74)
LOOP_START = (-2.84, 1.2, 0.2)
LOOP_GOAL = (2.74, 2.0, 0.3)
LOOP_OBSTACLES = ((-0.65315, -0.46313, 0.14),)


@functools.lru_cache(maxsize=8)
def _exercise_loop(clip: bool = True, wrap: bool = True, library: bool = False) -> int:
    """Steps of the exercise's loop (or, ``library``, of plan()) on LOOP_*: alpha = 1e-3, at most 5,000."""

    if library:
        return plan(LOOP_START, LOOP_GOAL, LOOP_OBSTACLES, alpha=1e-3, max_iters=5000, backend="python").iterations
    arm = Scara()
    field_ = fields.make_field(LOOP_GOAL, LOOP_OBSTACLES)
    q, goal, steps = np.array(LOOP_START), np.array(LOOP_GOAL), 0
    while steps < 5000:
        offset = joint_difference(q, goal) if wrap else q - goal
        if np.linalg.norm(offset) < 2e-3:
            break
        tau = field_.torque(q)
        q = q + 1e-3 * tau / np.linalg.norm(tau)
        q = arm.clip(q) if clip else q
        steps += 1
    return steps


def _trap_free_height() -> float:
    """Lowest lamp height (to 1e-4) at which the trap's plan converges without escape."""

    trapped, free = 0.1, 0.2  # checked: stuck at 0.1, no influence on O2 at all at rho0 = 0.2
    while free - trapped > 1e-4:
        mid = 0.5 * (trapped + free)
        if plan(TRAP_START, TRAP_GOAL, trap_obstacle(mid)).converged:
            free = mid
        else:
            trapped = mid
    return free


_ANSWERS: dict[str, _Answer] = {
    "reach_outer": _Answer("outer radius of the reachable annulus of the report's arm", lambda: Scara().reach[1],
                           hints=((lambda got, exp: math.isclose(got, exp**2), "a radius, not its square"),),
                           concept="the farthest the tool gets from the base axis: both links in one line"),
    "reach_inner": _Answer("inner radius of the reachable annulus of the report's arm", lambda: Scara().reach[0],
                           hints=((lambda got, exp: got > 0, "with a1 = a2 the elbow can fold the tool back "
                                                              "onto the base axis"),),
                           concept="the nearest the tool gets to the base axis: the elbow folded as far as it goes"),
    "rank_singular": _Answer("rank of the O3 Jacobian when theta2 = 0", lambda: _jacobian_rank_at(0.0),
                             hints=((lambda got, exp: got == 3, "at theta2 = 0 the two arm columns of J are "
                                                                 "parallel: compare them"),),
                             concept="the rank is the number of linearly independent columns of J"),
    "free_steps": _Answer("steps of the report's obstacle-free plan", lambda: _scenario_plan("free").iterations,
                          tolerance=0.5, concept="plan.iterations of seed_free().plan(), alpha = 1e-4"),
    # a student's own loop (numpy torques) may round differently from the library's: allow a few steps
    # exact: a student's loop (field.torque, the normalised step, arm.clip, joint_difference) does the
    # library's arithmetic up to rounding, and its count equals plan(alpha=1e-3).iterations (measured: 3,110)
    "free_steps_coarse": _Answer("steps of the obstacle-free plan with alpha = 1e-3",
                                 lambda: _scenario_plan("free", alpha=1e-3).iterations, tolerance=0.5,
                                 hints=((lambda got, exp: abs(got - 10 * exp) < 100,
                                         "that is about the count for alpha = 1e-4: use alpha = 1e-3"),),
                                 concept="count the steps of your loop from the start until "
                                         "||q - q_f|| < eps = 2 alpha, with alpha = 1e-3 and the clip at the limits "
                                         f"(see {_ERRATA}#stopping-rule)"),
    # exact, like free_steps_coarse; on this path the quill is pushed against the floor and theta1 crosses pi
    "loop_steps_clip_wrap": _Answer(
        "steps of your loop from LOOP_START to LOOP_GOAL among LOOP_OBSTACLES, alpha = 1e-3, clipped after each step",
        lambda: _exercise_loop(), tolerance=0.5,
        hints=((lambda got, exp: got >= 5000, "your loop ran to its 5,000-step limit: "
                "compare the angles modulo 2 pi in the stopping test, np.linalg.norm(joint_difference(q, goal))"),
               (lambda got, exp: got == _exercise_loop(clip=False), "clip after every step, q = arm.clip(q): "
                "on this path the obstacle pushes the quill down against the floor (d3 = d1)"),
               (lambda got, exp: got == _exercise_loop(library=True), "that is the library's plan; the planner "
                "projects the torque at a limit, the exercise clips the configuration after the step")),
        concept="count the steps of your loop from LOOP_START until ||joint_difference(q, LOOP_GOAL)|| < 2e-3, "
                "with field = fields.make_field(LOOP_GOAL, LOOP_OBSTACLES), alpha = 1e-3 and arm.clip after each step"),
    "obstacle_steps": _Answer("steps of the report's plan among three obstacles",
                              lambda: _scenario_plan("obstacles").iterations, tolerance=0.5,
                              concept="plan.iterations of seed_obstacles().plan()"),
    "nearest_obstacle_body": _Answer(
        "index (0, 1 or 2) of the obstacle the arm's body passes closest to, origins-only plan",
        lambda: float(np.argmin(_scenario_plan("obstacles").clearance["body"])), tolerance=0.5,
        hints=((lambda got, exp: got == 2, "that is the closest one to O3; the body includes the quill"),
               (lambda got, exp: got == 3, "obstacles are numbered from 0: b1 is 0, b2 is 1, b3 is 2")),
        concept="plan.clearance['body'] has one entry per obstacle, numbered from 0"),
    "trap_free_height": _Answer("lowest height of the lamp above O2's circle at which the plan converges "
                                "without escape (metres)", _trap_free_height, tolerance=5e-3,
                                hints=((lambda got, exp: got >= 0.2 - 1e-9,
                                        "the trap disappears before O2 leaves the influence"),),
                                concept="re-plan for a few heights of the lamp: the answer is where the plan "
                                        "starts to converge"),
    "trap_barrier_width": _Answer("width in theta1 (rad) of the arc of O2's circle inside the lamp's influence, "
                                  "lamp 0.1 above the circle",
                                  # |O2 - lamp|^2 = h^2 + (2 a1 sin(dtheta / 2))^2 <= rho0^2 on both sides
                                  lambda: 4 * math.asin(math.sqrt(0.2**2 - 0.1**2) / (2 * 0.5)),
                                  tolerance=5e-3,  # the arc-length estimate 2 sqrt(rho0^2 - h^2) / a1 is fine too
                                  hints=((lambda got, exp: math.isclose(got, exp / 2, rel_tol=1e-2),
                                          "that is half of it: the arc runs on both sides of the lamp"),
                                         (lambda got, exp: math.isclose(got, exp / 4, rel_tol=1e-2),
                                          "an angle is arc length divided by the radius a1 = 0.5")),
                                  concept="O2 is inside the influence where its distance to the lamp, "
                                          "sqrt(h^2 + chord^2), is at most rho0"),
    "quill_clearance_b2": _Answer(
        "smallest distance between b2 and the arm's body along the origins-only plan (metres)",
        lambda: float(_scenario_plan("obstacles").clearance["body"][1]), tolerance=2e-4,
        hints=((lambda got, exp: got > 0.19, "that is the clearance of O2/O3; measure to the body's segments"),),
        concept="the smallest distance between b2 and any segment of the body (column, links, quill) along the path "
                f"(see {_ERRATA}#collision-free-claim)"),
    # notebook 09: numbers read off the explorer
    "explorer_b2_low_steps": _Answer(
        "steps of the explorer's plan with b2 moved down to z = 0.05 (all else at the defaults)",
        lambda: _explorer_plan(obstacles=_b2_low()).iterations, tolerance=0.5,
        hints=((lambda got, exp: got == 34_793, "that is the count with b2 where the report puts it (z = 0.2)"),),
        concept="move only b2's z slider, to 0.05, and read the steps off the status line"),
    "explorer_eta_links_15cm": _Answer(
        "eta below which the body comes within 0.15 m of an obstacle, control points on the links",
        _explorer_links_eta, tolerance=0.0, rtol=0.15,  # a notch of the log slider is a factor 1.12
        hints=((lambda got, exp: got >= 0.49, "the default eta = 0.5 keeps the body about 0.2 m away in links mode"),),
        concept="in links mode lower eta a notch at a time (all else at the defaults) and watch the status "
                "line's min body clearance: the answer is where it first drops below 0.150 m"),
    "explorer_rho0_goal_influence": _Answer(
        "smallest radius of influence rho0 (m) that puts the goal inside an obstacle's influence",
        # 0.21001: a notch of the rho0 slider either side (0.21, 0.22) is right, the report's 0.2 is not
        _goal_influence_radius, tolerance=0.01,
        hints=((lambda got, exp: got <= 0.2 + 1e-9, "at the report's rho0 = 0.2 the plan converges: the goal is "
                                                    "still a minimum"),),
        concept="the goal stops being a minimum as soon as an obstacle lies within rho0 of O2 or O3 at the goal: "
                "the status line's warning names the obstacle and the distance"),
}


def check_value(name: str, value) -> CheckResult:
    """Check a value an exercise asks for, by name (an unknown name is answered with the list of names).

    The expected values are computed when asked for, and neither they nor the direction or
    size of an error are printed; a count of steps is compared exactly, a value read off a
    slider or a plot within the tolerance its question states.

    Parameters
    ----------
    name : str
        Which question (for example ``"free_steps_coarse"``, ``"loop_steps_clip_wrap"``).
    value : float or int
        The student's answer; ``...`` means not attempted yet.

    Returns
    -------
    CheckResult
    """
    answer = _ANSWERS.get(name)
    if answer is None:
        return _report(str(name), WRONG, 0, 1, [f"check_value: no question named {name!r}; "
                                                f"the names are {', '.join(sorted(_ANSWERS))}"])
    label = f"{name} ({answer.question})"
    if value is Ellipsis or value is None:
        return _not_attempted(name, 1, "the answer is still `...`")
    if isinstance(value, np.ndarray) and value.size == 1 and value.dtype.kind in "iufc":
        value = value.item()
    if isinstance(value, (numbers.Complex, np.complexfloating)) and not isinstance(value, numbers.Real):
        return _report(name, WRONG, 0, 1, [f"{label}: expected one real number, got the complex number "
                                           f"{value!r}"], "a real number: drop the imaginary part only if it "
                                                          "is zero, otherwise look for a square root of a negative")
    if isinstance(value, bool) or not isinstance(value, (numbers.Real, np.integer, np.floating)):
        return _report(name, WRONG, 0, 1, [f"{label}: expected one number, got {type(value).__name__} "
                                           f"{value!r}"], "a single number")
    try:
        got = float(value)
    except Exception as exc:  # a numbers.Real subclass whose __float__ fails
        return _report(name, WRONG, 0, 1, [f"{label}: {value!r} could not be read as a number ({exc})"],
                       "a single number")
    expected = float(answer.compute())
    if math.isfinite(got) and abs(got - expected) <= max(answer.tolerance, answer.rtol * abs(expected)):
        return _report(name, CORRECT, 1, 1, [f"{label}: correct ({_fmt(expected)})."])
    # neither the expected value nor the direction or size of the error is printed: after a few
    # tries either would give the answer away without the exercise being done
    hint = next((text for test, text in answer.hints if test(got, expected)), "") or answer.concept
    how = "not within tolerance" if math.isfinite(got) else "not a finite number"
    lines = [f"{label}: not right.", f"  got:      {_fmt(got)} ({how})"]
    if hint:
        lines.append(f"  hint:     {hint}")
    return _report(name, WRONG, 0, 1, lines, hint)


def _document_refusals() -> None:
    """Each check's docstring ends with what its question refuses and allows (one source: _QUESTIONS)."""
    import textwrap

    for check, exercise in ((check_forward_kinematics, "forward_kinematics"),
                            (check_inverse_kinematics, "inverse_kinematics"), (check_jacobian, "jacobian"),
                            (check_cycloidal, "cycloidal"), (check_attractive_force, "attractive_force"),
                            (check_repulsive_force, "repulsive_force"), (check_torque, "torque"),
                            (check_descent_step, "descent_step"), (check_segment_distance, "segment_distance"),
                            (check_link_point_jacobian, "link_point_jacobian"), (check_plan_path, "plan_path"),
                            (check_wave, "wave"), (check_descend, "descend"),
                            (check_goal_in_influence, "goal_in_influence"), (check_rho0_limit, "rho0_limit"),
                            (check_goal_aware_force, "goal_aware_force")):
        text = textwrap.fill(_QUESTIONS[exercise].describe(), 96, initial_indent="    ", subsequent_indent="    ")
        check.__doc__ = check.__doc__.rstrip() + "\n\n    Notes\n    -----\n" + text + "\n"



# == notebook 11: navigation functions and the wavefront (beyond the report) ====================
# A separate block: the wave on a small grid and the descent on it, checked against
# scara_course.navigation.wave. The exercise grids are 2-D and not periodic: a step goes to any
# of the 8 nodes around.
__all__ += ["check_descend", "check_wave"]  # here, so that the top of the file (another owner) stays as it is
_GRID_MOVES_8 = tuple((a, b) for a in (-1, 0, 1) for b in (-1, 0, 1) if (a, b) != (0, 0))
_GRID_MOVES_4 = ((-1, 0), (1, 0), (0, -1), (0, 1))


def _grid_wave(free: np.ndarray, goal: tuple[int, int], moves) -> np.ndarray:
    """A one-node-at-a-time breadth-first wave (the known wrong answers are built with it)."""
    from collections import deque

    steps = np.full(free.shape, -1)
    steps[goal] = 0
    queue = deque([goal])
    while queue:
        i, j = queue.popleft()
        for di, dj in moves:
            a, b = i + di, j + dj
            if 0 <= a < free.shape[0] and 0 <= b < free.shape[1] and free[a, b] and steps[a, b] < 0:
                steps[a, b] = steps[i, j] + 1
                queue.append((a, b))
    return steps


def _wave_grids() -> list[tuple[str, np.ndarray, tuple[int, int]]]:
    """Grids where every rule of the wave matters: a wall to go round, diagonals, a walled-off pocket."""
    wall = np.ones((7, 9), dtype=bool)
    wall[1:6, 4] = False  # a wall with gaps at both ends: the wave must go round it
    pocket = np.ones((6, 6), dtype=bool)
    pocket[3, 3:] = False
    pocket[3:, 3] = False  # the corner (4..5, 4..5) is walled off: -1 there
    rng = np.random.default_rng(11)
    scattered = rng.random((8, 11)) > 0.3
    scattered[0, 0] = True
    return [("a 7 x 9 grid with a wall in the middle, goal (3, 0)", wall, (3, 0)),
            ("a 6 x 6 grid with a walled-off corner, goal (0, 0)", pocket, (0, 0)),
            ("a seeded 8 x 11 grid, 30 % blocked, goal (0, 0)", scattered, (0, 0))]


def check_wave(func) -> CheckResult:
    """Check ``func(free, goal) -> steps``: the breadth-first wave from goal through the free nodes.

    ``free`` is a 2-D array of bool (True where a node may be crossed), ``goal`` a pair (i, j);
    a step goes to any of the 8 nodes around (not periodic). The answer has the shape of
    ``free``: 0 at the goal, k at a node k steps away, -1 at blocked nodes and at free nodes the
    wave never reaches.

    Parameters
    ----------
    func : callable
        The student's function.
    """
    from .navigation import wave

    cases = [_Case(label, (free.copy(), goal), wave(free, goal).astype(float), extra={"free": free, "goal": goal})
             for label, free, goal in _wave_grids()]

    def unreachable_not_minus_one(case, got):
        reached = case.expected >= 0
        return _close(got[reached], case.expected[reached]) and not _close(got, case.expected)

    mistakes = [
        ("a step may go to any of the 8 nodes around a node, the diagonals too",
         lambda case: _grid_wave(case.extra["free"], case.extra["goal"], _GRID_MOVES_4)),
        ("the wave may only pass through free nodes: skip a neighbour where free is False",
         lambda case: _grid_wave(np.ones_like(case.extra["free"]), case.extra["goal"], _GRID_MOVES_8)),
        ("the goal itself is 0 steps away (start the wave at 0, not 1)",
         lambda case: np.where(case.expected >= 0, case.expected + 1, -1)),
    ]
    detectors = [("blocked nodes and nodes the wave never reaches must be -1", unreachable_not_minus_one)]
    return _run("wave", func, cases, lambda case: case.expected.shape, mistakes=mistakes, detectors=detectors,
                question=_QUESTIONS["wave"])


def check_descend(func) -> CheckResult:
    """Check ``func(steps, start) -> nodes``: steepest descent on a wave, from start to the goal.

    ``steps`` is a wave (as :func:`check_wave`'s answer: 0 at the goal, -1 where not reached),
    ``start`` a pair (i, j) the wave reached. The answer is the list of nodes (i, j) from the
    start to the goal, each one of the 8 nodes around the one before and one step nearer the
    goal: any such chain is right (there are often several), so its length is ``steps[start] + 1``.

    Parameters
    ----------
    func : callable
        The student's function.
    """
    from .navigation import wave

    cases = []
    for label, free, goal in _wave_grids():
        steps = wave(free, goal)
        start = tuple(int(v) for v in np.unravel_index(np.argmax(steps), steps.shape))  # the farthest node
        # one right answer, for the message: from each node to its first neighbour one step nearer
        chain, node = [start], start
        while steps[node] > 0:
            node = next((node[0] + a, node[1] + b) for a, b in _GRID_MOVES_8
                        if 0 <= node[0] + a < steps.shape[0] and 0 <= node[1] + b < steps.shape[1]
                        and steps[node[0] + a, node[1] + b] == steps[node] - 1)
            chain.append(node)
        cases.append(_Case(f"the wave of {label}, start {start}", (steps.copy(), start),
                           np.array(chain, dtype=float), extra={"steps": steps, "start": start}))

    def is_descent(case, got):
        steps, nodes = case.extra["steps"], got.astype(int)
        if not np.array_equal(got, nodes) or tuple(nodes[0]) != case.extra["start"]:
            return False
        values = steps[nodes[:, 0], nodes[:, 1]]
        hops = np.abs(np.diff(nodes, axis=0)).max(axis=1)
        return bool(np.all(hops == 1) and np.all(np.diff(values) == -1) and values[-1] == 0)

    detectors = [
        ("start at the start: the first node is start, the last the goal (yours runs backwards?)",
         lambda case, got: is_descent(case, got[::-1]) or tuple(got[-1].astype(int)) == case.extra["start"]),
        ("each step moves to one of the 8 nodes around the current one",
         lambda case, got: np.abs(np.diff(got, axis=0)).max() > 1),
        ("move to a neighbour whose wave value is one less than the current node's",
         lambda case, got: True),
    ]
    return _run("descend", func, cases, lambda case: case.expected.shape, accept=is_descent, detectors=detectors,
                question=_QUESTIONS["descend"])


# == notebook 10: goals near obstacles (GNRON), the classic field ================================
__all__ += ["check_goal_in_influence", "check_rho0_limit"]


def _gnron_cases() -> list[tuple[str, np.ndarray, np.ndarray, float]]:
    """Goals and obstacles where O2 alone, O3 alone, neither, and a height difference decide."""

    report = seed_obstacles()
    moved = report.obstacles.copy()
    moved[2] = (-0.55, 0.37, 0.0)
    o2_goal = Scara().origins(report.goal)[2]
    near_o2 = (o2_goal + np.array([0.12, -0.05, 0.0]))[None]  # 0.13 m from O2, far from O3
    above_o3 = np.array([[-0.45, 0.26, 0.25]])  # over O3 in the plane, 0.25 m above it
    return [("the report's scenario, rho0 = 0.2", report.goal, report.obstacles, 0.2),
            ("b3 moved to (-0.55, 0.37, 0), rho0 = 0.2", report.goal, moved, 0.2),
            ("an obstacle 0.13 m from O2 at the goal, rho0 = 0.2", report.goal, near_o2, 0.2),
            ("an obstacle above O3 (0.25 m higher), rho0 = 0.2", report.goal, above_o3, 0.2),
            ("the report's scenario, rho0 = 0.3", report.goal, report.obstacles, 0.3)]


def _goal_distances(goal, obstacles, points=(2, 3), planar=False) -> np.ndarray:
    """Distances from the chosen origins at the goal to every obstacle (planar: x, y only)."""
    origins = Scara().origins(goal)[list(points)]
    gap = origins[:, None, :] - np.asarray(obstacles)[None]
    if planar:
        gap = gap[..., :2]
    return np.linalg.norm(gap, axis=-1)


def check_goal_in_influence(func) -> CheckResult:
    """Check ``func(goal, obstacles, rho0) -> bool``: does O2 or O3 at the goal lie within rho0 of an obstacle?

    ``goal`` is a configuration (theta1, theta2, d3) of the report's arm, ``obstacles`` shape
    (M, 3), ``rho0`` one radius for all. True exactly when the goal is no longer a minimum of the
    classic field with control points O2 and O3.

    Parameters
    ----------
    func : callable
        The student's function.
    """

    cases = [_Case(label, (goal.copy(), obstacles.copy(), rho0),
                   np.array(float(bool(goal_influence(fields.make_field(goal, obstacles, rho0=rho0))))),
                   extra={"goal": goal, "obstacles": obstacles, "rho0": rho0})
             for label, goal, obstacles, rho0 in _gnron_cases()]

    def inside(case, **kw) -> float:
        return float((_goal_distances(case.extra["goal"], case.extra["obstacles"], **kw) <= case.extra["rho0"]).any())

    mistakes = [
        ("look at O2 too: either control point inside an influence is enough",
         lambda case: inside(case, points=(3,))),
        ("look at O3 too: either control point inside an influence is enough",
         lambda case: inside(case, points=(2,))),
        ("the distance is in 3-D: the obstacles and the origins have heights (z) too",
         lambda case: inside(case, planar=True)),
    ]
    return _run("goal_in_influence", func, cases, (), mistakes=mistakes,
                question=_QUESTIONS["goal_in_influence"])


def check_rho0_limit(func) -> CheckResult:
    """Check ``func(goal, obstacles) -> float``: the largest rho0 for which the goal is still outside every influence.

    That is the smallest distance from O2 or O3 at the goal to an obstacle (the report's arm).

    Parameters
    ----------
    func : callable
        The student's function.
    """
    cases = [_Case(label.removesuffix(", rho0 = 0.2"), (goal.copy(), obstacles.copy()),
                   np.array(_goal_distances(goal, obstacles).min()), extra={"goal": goal, "obstacles": obstacles})
             for label, goal, obstacles, rho0 in _gnron_cases() if rho0 == 0.2]
    mistakes = [
        ("look at O2 too: the nearer of O2 and O3 decides",
         lambda case: _goal_distances(case.extra["goal"], case.extra["obstacles"], points=(3,)).min()),
        ("look at O3 too: the nearer of O2 and O3 decides",
         lambda case: _goal_distances(case.extra["goal"], case.extra["obstacles"], points=(2,)).min()),
        ("the distance is in 3-D: the obstacles and the origins have heights (z) too",
         lambda case: _goal_distances(case.extra["goal"], case.extra["obstacles"], planar=True).min()),
    ]
    return _run("rho0_limit", func, cases, (), mistakes=mistakes,
                question=_QUESTIONS["rho0_limit"])


# == notebook 10: goal-aware repulsion (Ge & Cui 2000) ===========================================
# The force of one obstacle on one control point, checked against the force SymPy derived
# (scara_course.symbolic.goal_aware_force, generated into scara_course._generated).
__all__ += ["check_goal_aware_force"]


def _goal_aware_cases() -> list[_Case]:
    """Points inside an influence at several distances from their goal and powers, one outside, one at the goal."""
    rng = np.random.default_rng(10)
    cases = []
    for rho, distance, n in [(0.08, 0.3, 2.0), (0.15, 0.05, 2.0), (0.12, 0.4, 3.0), (0.05, 0.2, 1.5),
                             (0.18, 0.6, 4.0), (0.3, 0.3, 2.0), (0.1, 0.0, 2.0)]:
        b = rng.uniform(-0.8, 0.8, 3)
        o = _near(b, rho, rng)
        o_goal = _near(o, distance, rng) if distance else o.copy()
        expected = fields._goal_aware_force(o, o_goal, b[None, :], 0.5, 0.2, n)
        where = "at its goal" if not distance else f"|o - o_goal| = {distance}"
        cases.append(_Case(f"o = {_fmt(o)}, o_goal = {_fmt(o_goal)}, b = {_fmt(b)}, eta = 0.5, rho0 = 0.2, "
                           f"goal_power = {n} (rho = {rho}, {where})",
                           (o, o_goal, b, 0.5, 0.2, n), expected, extra={"rho": rho}))
    return cases


def _goal_aware_parts(case) -> tuple[np.ndarray, np.ndarray, float, float, float]:
    """The classic force, the offset e = o - o_goal, its length, the classic energy and n; inside rho0 only."""
    o, o_goal, b, eta, rho0, n = case.args
    rho = case.extra["rho"]
    if rho > rho0:
        raise ValueError
    classic = eta * (1 / rho - 1 / rho0) / rho**2 * (o - b) / rho
    e = o - o_goal
    return classic, e, float(np.linalg.norm(e)), 0.5 * eta * (1 / rho - 1 / rho0) ** 2, n


def check_goal_aware_force(func) -> CheckResult:
    r"""Check ``func(o, o_goal, b, eta, rho0, goal_power) -> F``: goal-aware repulsion of one obstacle b on o.

    With :math:`e = o - o_f`, :math:`n` = ``goal_power`` and :math:`F_{rep}` the classic force,

    .. math:: F = \lVert e\rVert^n F_{rep} - \frac n2\,\eta\Big(\frac1\rho - \frac1{\rho_0}\Big)^2
              \lVert e\rVert^{n-2} e \ (\rho \le \rho_0), \qquad 0 \ (\rho > \rho_0),

    the force :math:`-\nabla_o U` of :math:`U = \tfrac12\eta(1/\rho - 1/\rho_0)^2\lVert e\rVert^n`.

    Parameters
    ----------
    func : callable
        o, o_goal and b have shape (3,); eta, rho0 and goal_power are floats. Returns shape (3,).

    Returns
    -------
    CheckResult
    """
    cases = _goal_aware_cases()

    def term(case, scale_power: float = 0.0, factor: float = 1.0, sign: float = 1.0):
        classic, e, length, energy, n = _goal_aware_parts(case)
        pull = (n / 2) * 2 * energy * (length ** (n - 2 + scale_power) if length else 0.0) * e
        return length**n * classic - sign * factor * pull

    def outside(case):
        o, o_goal, b, eta, rho0, n = case.args
        rho = case.extra["rho"]
        if rho <= rho0:
            raise ValueError
        e = o - o_goal
        classic = eta * (1 / rho - 1 / rho0) / rho**2 * (o - b) / rho
        energy = 0.5 * eta * (1 / rho - 1 / rho0) ** 2
        return np.linalg.norm(e) ** n * classic - n * energy * np.linalg.norm(e) ** (n - 2) * e

    mistakes = [
        ("the factor |o - o_goal|^n moves with o too: add minus its gradient times the classic energy, "
         "-(n/2) eta (1/rho - 1/rho0)^2 |e|^(n-2) e with e = o - o_goal",
         lambda c: _goal_aware_parts(c)[2] ** _goal_aware_parts(c)[4] * _goal_aware_parts(c)[0]),
        ("sign of the second term: it is minus the gradient of |e|^n, so it pulls o towards its goal "
         "(-(n/2) eta (1/rho - 1/rho0)^2 |e|^(n-2) e)", lambda c: term(c, sign=-1.0)),
        ("the gradient of |e|^n is n |e|^(n-2) e (e itself carries one power of |e|), not n |e|^(n-1) e",
         lambda c: term(c, scale_power=1.0)),
        ("the gradient of |e|^n is n |e|^(n-2) e (e itself carries one power of |e|), not n |e|^n e",
         lambda c: term(c, scale_power=2.0)),
        ("the second term is (n/2) eta (1/rho - 1/rho0)^2 |e|^(n-2) e: the energy's 1/2 stays",
         lambda c: term(c, factor=2.0)),
        ("multiply the classic force by |o - o_goal|^n: that factor is what makes the goal a minimum again",
         lambda c: _goal_aware_parts(c)[0]),
        ("beyond the radius of influence (rho > rho0) the force is zero", outside),
    ]
    return _run("goal-aware force", func, cases, (3,), mistakes, question=_QUESTIONS["goal_aware_force"],
                directional=True)


_document_refusals()

# the motion checks (notebooks 12, 13; issue 27) live in their own module
from .course.checks_motion import (  # noqa: E402
    check_computed_torque,
    check_cycloid_duration,
    check_cycloid_segment_time,
    check_holding_force,
)
__all__ += ["check_computed_torque", "check_cycloid_duration", "check_cycloid_segment_time", "check_holding_force"]
