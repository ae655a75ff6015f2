r"""Checks for the course's exercises: is a student's answer right, and if not, what is wrong?

Each ``check_*`` function takes a student's answer (a function, or a value for
:func:`check_value`), compares it with the library on several inputs and **prints** what is
right or, for the first input that fails, the input, the expected and the obtained answer and
a hint (for example "sign: your force points away from the goal"). Known mistakes, several
of them the seed report's own (see ERRATA), are recognised by name.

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

The answer functions' signatures are given in each check's docstring; the arm is the
report's (``Scara()``: a1 = a2 = 0.5, d1 = 0.3) unless an ``arm`` is passed.
"""

from __future__ import annotations

import contextlib
import contextvars
import copy
import functools
import math
import numbers
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from . import _guard, fields, student
from ._guard import Question
from .errors import LibraryAnswerError
from .geometry import closest_on_segment
from .kinematics import REVOLUTE, Scara, joint_difference, wrap_angle
from .trajectory import cycloidal

__all__ = [
    "ANSWERS",
    "TRAP_GOAL",
    "TRAP_START",
    "CheckResult",
    "check_attractive_force",
    "check_cycloidal",
    "check_descent_step",
    "check_forward_kinematics",
    "check_inverse_kinematics",
    "check_jacobian",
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
              _S + "origin", _S + "origins", _S + "cumulative_transforms"),
             "write x3, y3, z3 from the DH table yourself (cos, sin of theta1 and theta1 + theta2)",
             ("scara_course.kinematics:wrap_angle",)),
    Question("inverse_kinematics", (_K + "ik",),
             "write the closed form yourself: cos(theta2) from x^2 + y^2, then atan2 for the angles",
             (_K + "end_effector", _K + "origins", "scara_course.kinematics:wrap_angle",
              "scara_course.kinematics:joint_difference")),
    Question("jacobian",
             (_K + "jacobian", _K + "link_point_jacobian", *(f"{_G}jacobian_{i}_array" for i in range(4)),
              *(f"{_G}link_point_jacobian_{link}_array" for link in ("column", "link1", "link2", "quill")),
              _S + "jacobian", _S + "geometric_jacobian", _S + "link_point_jacobian"),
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
    Question("segment_distance", ("scara_course.geometry:closest_on_segment", "scara_course.geometry:body_distances"),
             "write s = (p - a).(b - a) / ||b - a||^2, clip it to [0, 1] and measure to a + s (b - a) yourself"),
    Question("link_point_jacobian",
             (_K + "link_point_jacobian", _K + "jacobian", _S + "link_point_jacobian", _S + "jacobian",
              _S + "geometric_jacobian",
              *(f"{_G}link_point_jacobian_{link}_array" for link in ("column", "link1", "link2", "quill")),
              *(f"{_G}jacobian_{i}_array" for i in range(4))),
             "differentiate the point a + s (b - a) of the link by theta1, theta2, d3 yourself",
             (_K + "origins", _K + "body_points", _S + "link_point")),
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


def _as_answer(got, shape: tuple[int, ...]) -> np.ndarray:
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
            extra = (f" (right number of entries: return a flat array of shape {shape})" if len(shape) == 1
                     else f" (right number of entries, wrongly arranged: np.reshape it to {shape})")
        raise _AnswerError(f"your answer has shape {arr.shape}, expected {shape}{extra}")
    if not np.all(np.isfinite(arr)):
        raise _AnswerError(f"your answer contains NaN or inf: {_fmt(arr)}")
    return arr


def _close(a, b) -> bool:
    return bool(np.allclose(a, b, rtol=RTOL, atol=ATOL))


def _generic_hint(got: np.ndarray, expected: np.ndarray, names: tuple[str, ...] | None = None) -> str:
    """A hint from the shape of the error alone, when no known mistake matched."""
    if _close(got, -expected):
        return "sign: your answer is the negative of the expected one"
    if got.ndim == 2 and got.shape[0] == got.shape[1] and _close(got.T, expected):
        return "your matrix is the transpose of the expected one"
    e_norm, g_norm = np.linalg.norm(expected), np.linalg.norm(got)
    if e_norm > 0 and g_norm > 0:
        cosine = float(np.vdot(got, expected) / (e_norm * g_norm))
        if cosine > 1 - 1e-9:
            return f"right direction, wrong size: yours is {g_norm / e_norm:.4g} times the expected one"
        if cosine < -1 + 1e-9:
            return f"opposite direction (sign), and {g_norm / e_norm:.4g} times the expected size"
    wrong = np.argwhere(~np.isclose(got, expected, rtol=RTOL, atol=ATOL))
    if expected.ndim == 1:
        names = names or (("x", "y", "z") if expected.size == 3 else tuple(map(str, range(expected.size))))
        return "entries that differ: " + ", ".join(names[i] for (i,) in wrong)
    if expected.ndim == 2:
        return "entries that differ (row, column): " + ", ".join(f"({i}, {j})" for i, j in wrong)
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
         question: Question | None = None) -> CheckResult:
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
    passed, first = 0, None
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
            got = _as_answer(raw, shape(case) if callable(shape) else shape)
        except _AnswerError as failure:
            first = first or (case, None, str(failure))
            continue
        ok = accept(case, got) if accept is not None else _close(got, case.expected)
        if ok:
            passed += 1
            continue
        if first is None:
            hint = next((text for text, wrong in mistakes if _matches(wrong, case, got, same)), "")
            hint = hint or next((text for text, test in detectors if _detects(test, case, got)), "")
            first = (case, got, hint or _generic_hint(got, case.expected, names))
    total = len(cases)
    if first is None:
        result = _report(name, CORRECT, passed, total, [f"{name}: correct on all {total} inputs."])
        if exercise and not _QUIET.get():
            student.record(exercise, func)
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
    frames = [tb.tb_frame.f_code for tb in _walk(exc.__traceback__)]
    frames = [code for code in frames if code is not _guard._INVOKE and code is not _run.__code__]
    if not frames or frames[-1] is own:
        return None
    if own is not None and own.co_name == "<lambda>" and len(frames) == 2 and frames[0] is own:
        return None
    return frames[-1].co_name


def _walk(tb):
    while tb is not None:
        yield tb
        tb = tb.tb_next


def _matches(wrong: Callable, case: _Case, got: np.ndarray, same: Callable = _close) -> bool:
    """True when got equals the known wrong answer for this case (and that differs from right)."""
    try:
        value = np.asarray(wrong(case), dtype=float)
    except (ArithmeticError, ValueError):
        return False
    return value.shape == got.shape and same(got, value) and not same(value, case.expected)


def _detects(test: Callable, case: _Case, got: np.ndarray) -> bool:
    try:
        return bool(test(case, got))
    except (ArithmeticError, ValueError, IndexError):
        return False


def _configurations(seed: int, n: int) -> list[np.ndarray]:
    """n seeded configurations covering all four quadrants of theta1 and both elbows."""
    rng = np.random.default_rng(seed)
    quadrants = np.array([0.4, 1.9, -2.5, -0.9])
    qs = []
    for k in range(n):
        theta1 = quadrants[k % 4] + rng.uniform(-0.3, 0.3)
        theta2 = rng.uniform(0.3, 2.8) * (1 if k % 2 == 0 else -1)
        qs.append(np.array([theta1, theta2, rng.uniform(0.0, 0.3)]))
    return qs


def _label_q(q) -> str:
    return f"q = {_fmt(np.asarray(q))}"


# -- kinematics ------------------------------------------------------------------------------
def check_forward_kinematics(func, arm: Scara | None = None) -> CheckResult:
    """Check ``func(q) -> O3``: the tool point, shape (3,), for q = (theta1, theta2, d3).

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
    a1, a2, d1 = arm.params
    cases = [_Case(_label_q(q), (q,), arm.end_effector(q), extra={"q": q})
             for q in [np.array([0.0, 0.0, 0.0]), *_configurations(1, 7)]]

    def variant(x, y, z):
        return lambda c: np.array([x(*c.extra["q"]), y(*c.extra["q"]), z(*c.extra["q"])])

    c1, s1 = math.cos, math.sin
    mistakes = [
        ("the quill moves down as d3 grows: z3 = d1 - d3",
         variant(lambda t1, t2, d: a1 * c1(t1) + a2 * c1(t1 + t2), lambda t1, t2, d: a1 * s1(t1) + a2 * s1(t1 + t2),
                 lambda t1, t2, d: d1 + d)),
        ("angles add along the chain: link 2 points along theta1 + theta2, not theta2",
         variant(lambda t1, t2, d: a1 * c1(t1) + a2 * c1(t2), lambda t1, t2, d: a1 * s1(t1) + a2 * s1(t2),
                 lambda t1, t2, d: d1 - d)),
        ("the report's typo in T_0^3: the y entry is a1 sin(theta1) + a2 sin(theta1 + theta2), not a2 + sin(...)",
         variant(lambda t1, t2, d: a1 * c1(t1) + a2 * c1(t1 + t2), lambda t1, t2, d: a1 * s1(t1) + a2 + s1(t1 + t2),
                 lambda t1, t2, d: d1 - d)),
        ("x uses cosines and y uses sines: yours are swapped",
         variant(lambda t1, t2, d: a1 * s1(t1) + a2 * s1(t1 + t2), lambda t1, t2, d: a1 * c1(t1) + a2 * c1(t1 + t2),
                 lambda t1, t2, d: d1 - d)),
        ("that is O2, the elbow; the exercise asks for O3, the tool point",
         lambda c: arm.origins(c.extra["q"])[2]),
    ]
    return _run("forward kinematics", func, cases, (3,), mistakes, exercise=default and "forward_kinematics",
                question=_QUESTIONS["forward_kinematics"])


def check_inverse_kinematics(func, arm: Scara | None = None) -> CheckResult:
    """Check ``func(p, elbow) -> q``: a configuration putting O3 at p, on the requested elbow.

    Right means: the forward kinematics of the answer is p, and theta2 has the sign of the
    branch (``"down"``: sin theta2 >= 0, ``"up"``: <= 0). Angles may differ by multiples of 2 pi.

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
    for k, q in enumerate(_configurations(2, 8)):
        p = arm.end_effector(q)
        elbow = "down" if k % 2 == 0 else "up"
        cases.append(_Case(f"p = {_fmt(p)}, elbow = {elbow!r}", (p, elbow), arm.ik(p, elbow), extra={"p": p}))

    def accept(case, got):
        elbow = case.args[1]
        branch_ok = math.sin(got[1]) >= -1e-9 if elbow == "down" else math.sin(got[1]) <= 1e-9
        wrapped = np.where(REVOLUTE, wrap_angle(got), got)  # extra turns are right, and not degrees
        return branch_ok and _close(arm.end_effector(wrapped), case.extra["p"])

    def atan_quadrant(case):
        q = case.expected.copy()
        p = case.extra["p"]
        if p[0] >= 0:
            raise ValueError  # atan(y/x) agrees with atan2 here: not this mistake
        return np.array([q[0] + math.pi, q[1], q[2]])  # atan(y/x) is off by pi when x < 0

    def other_elbow(case):
        return arm.ik(case.extra["p"], "up" if case.args[1] == "down" else "down")

    mistakes = [
        ("use atan2(y, x): atan(y / x) puts theta1 in the wrong half-plane when x < 0", atan_quadrant),
        ("wrong elbow: 'down' has sin(theta2) = +sqrt(1 - cos^2), 'up' has -sqrt(...) "
         "(the report keeps only the + branch)", other_elbow),
        ("the stroke: z3 = d1 - d3, so d3 = d1 - z (the report leaves d3 out)",
         lambda c: np.array([c.expected[0], c.expected[1], c.extra["p"][2]])),
        ("the stroke: z3 = d1 - d3, so d3 = d1 - z",
         lambda c: np.array([c.expected[0], c.expected[1], c.extra["p"][2] - arm.d1])),
    ]
    def theta2_off_by_pi(case, got):  # atan(s / c) instead of atan2(s, c)
        return any(abs(wrap_angle(got[1] - sign * case.expected[1] + math.pi)) < 1e-6 for sign in (1, -1))

    detectors = [("theta2 is off by pi: atan(sin / cos) loses the sign of cos(theta2); "
                  "use atan2(sin(theta2), cos(theta2))", theta2_off_by_pi)]
    return _run("inverse kinematics", func, cases, (3,), mistakes, accept=accept, same=_same_modulo_turns,
                detectors=detectors, names=JOINT_NAMES, exercise=default and "inverse_kinematics",
                question=_QUESTIONS["inverse_kinematics"])


def _same_modulo_turns(a, b) -> bool:
    """Configurations equal with the revolute joints compared modulo 2 pi."""
    return _close(joint_difference(a, b), 0.0)


def check_jacobian(func, origin: int = 3, arm: Scara | None = None) -> CheckResult:
    r"""Check ``func(q) -> J``: the linear-velocity Jacobian :math:`\partial O_i/\partial q`, shape (3, 3).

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
    cases = [_Case(_label_q(q), (q,), arm.jacobian(q, origin), extra={"q": q})
             for q in [np.array([0.3, 0.0, 0.1]), *_configurations(3, 6)]]

    def flip_stroke(case):
        j = case.expected.copy()
        if j[2, 2] == 0:
            raise ValueError
        j[2, 2] = -j[2, 2]
        return j

    def column_one_link1_only(case):  # d(O3)/d(theta1) written as if only link 1 turned
        j = case.expected.copy()
        t1 = case.extra["q"][0]
        j[:, 0] = [-arm.a1 * math.sin(t1), arm.a1 * math.cos(t1), 0.0]
        return j

    mistakes = [
        ("the quill moves O3 down: the (z, d3) entry is -1", flip_stroke),
        ("rows are the x, y, z of the point, columns the joints: yours is transposed", lambda c: c.expected.T),
        ("theta1 turns both links: column 1 has a1 and a2 terms", column_one_link1_only),
    ]
    return _run(f"Jacobian of O{origin}", func, cases, (3, 3), mistakes,
                exercise=default and {3: "jacobian", 2: "jacobian2"}.get(origin),
                question=_QUESTIONS["jacobian"])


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
    cases = [_Case(f"o = {_fmt(o)}, o_goal = {_fmt(g)}, zeta = {z}", (o, g, z), fields.attractive_force(o, g, z))
             for o, g, z in zip(pts, goals, zetas, strict=True)]
    mistakes = [
        ("sign: your force points away from the goal (the report's sign error, ERRATA): "
         "F = -zeta (O - O_f), so the descent runs downhill", lambda c: -c.expected),
        ("zeta is missing: the force is zeta times the offset", lambda c: c.expected / c.args[2]),
        ("no 1/2 in the force: d/dx of (1/2) zeta x^2 is zeta x", lambda c: 0.5 * c.expected),
    ]
    return _run("attractive force", func, cases, (3,), mistakes, exercise="attractive_force",
                question=_QUESTIONS["attractive_force"])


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

    mistakes = [
        ("you squared the bracket (the report's mistake in section 2.2): the force is the gradient of "
         "(1/2) eta (1/rho - 1/rho0)^2, so the bracket appears once", squared),
        ("sign: your force pulls o towards the obstacle; grad rho = (o - b)/rho points away from b",
         lambda c: -c.expected),
        ("beyond the radius of influence (rho > rho0) the force is zero", no_cutoff),
        ("grad rho is the unit vector (o - b)/rho: divide the offset by rho", unnormalised),
    ]
    return _run("repulsive force", func, cases, (3,), mistakes, exercise="repulsive_force",
                question=_QUESTIONS["repulsive_force"])


def check_torque(func, obstacles=None, arm: Scara | None = None) -> CheckResult:
    r"""Check a joint-torque function, :math:`\tau = \sum_i J_i^T F_i` over O2 and O3, shape (3,).

    Without ``obstacles`` the answer is ``func(q, goal)`` and only the attractive forces count
    (with the report's gains zeta = (3, 2.5)); with them it is ``func(q, goal, obstacles)``
    and the repulsive forces (eta = (0.5, 0.5), rho0 = 0.2) count too.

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
    goal = np.array([math.pi / 2, 2 * math.pi / 3, 0.3])
    obs = np.zeros((0, 3)) if obstacles is None else np.asarray(obstacles, dtype=float).reshape(-1, 3)
    qs = _configurations(7, 6)
    if len(obs):  # put some inputs inside an obstacle's influence so the repulsion matters
        for k in range(min(3, len(obs))):
            p = obs[k] * np.array([0.92, 0.92, 1.0])  # a little towards the base axis
            try:
                qs.append(arm.ik(p))
            except ValueError:
                pass
    field_ = fields.make_field(goal, obs, arm=arm)
    cases = []
    for q in qs:
        args = (q, goal) if obstacles is None else (q, goal, obs)
        cases.append(_Case(_label_q(q) + f", goal = {_fmt(goal)}", args, field_.torque(q), extra={"q": q}))

    def jf(case):  # J F instead of J^T F
        q = case.extra["q"]
        o = arm.origins(q)
        total = np.zeros(3)
        for k, i in enumerate((2, 3)):
            force = fields.attractive_force(o[i], field_.goal_origins[k], field_.zeta[k])
            force = force + fields.repulsive_force(o[i], obs, field_.eta[k], field_.rho0)
            total += arm.jacobian(q, i) @ force
        return total

    def only_o3(case):
        q = case.extra["q"]
        o = arm.origins(q)[3]
        force = fields.attractive_force(o, field_.goal_origins[1], field_.zeta[1])
        force = force + fields.repulsive_force(o, obs, field_.eta[1], field_.rho0)
        return arm.jacobian(q, 3).T @ force

    mistakes = [
        ("transpose: a workspace force maps to joint torques through J^T F, not J F", jf),
        ("sign: the torque is J^T F with F = -grad U; yours points uphill (check the attractive force's sign)",
         lambda c: -c.expected),
        ("O2 counts too: tau = J2^T F2 + J3^T F3", only_o3),
    ]
    return _run("joint torque", func, cases, (3,), mistakes, names=("tau1", "tau2", "tau3"),
                exercise=default and ("attractive_torque" if obstacles is None else "torque"),
                question=_QUESTIONS["torque"])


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
    mistakes = [
        ("tau = -grad U already points downhill: step along +tau, not -tau",
         lambda c: c.args[0] - c.args[2] * c.args[1] / np.linalg.norm(c.args[1])),
        ("normalise: divide tau by its norm, so every step has length alpha",
         lambda c: c.args[0] + c.args[2] * c.args[1]),
        ("you returned the step, not the new configuration: add it to q",
         lambda c: c.args[2] * c.args[1] / np.linalg.norm(c.args[1])),
    ]
    return _run("descent step", func, cases, (3,), mistakes, names=JOINT_NAMES, exercise="descent_step",
                question=_QUESTIONS["descent_step"])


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
    from .scenarios import seed_obstacles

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
    from .scenarios import seed_obstacles

    scenario = seed_obstacles()
    goal_origins = scenario.arm.origins(scenario.goal)[2:]
    return float(np.linalg.norm(goal_origins[:, None, :] - scenario.obstacles[None, :, :], axis=-1).min())


def _b2_low() -> np.ndarray:
    from .scenarios import seed_obstacles

    obstacles = seed_obstacles().obstacles.copy()
    obstacles[1, 2] = 0.05
    return obstacles


def _scenario_plan(kind: str, **overrides):
    from .scenarios import seed_free, seed_obstacles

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


def _trap_free_height() -> float:
    """Lowest lamp height (to 1e-4) at which the trap's plan converges without escape."""
    from .planner import plan

    trapped, free = 0.1, 0.2  # checked: stuck at 0.1, no influence on O2 at all at rho0 = 0.2
    while free - trapped > 1e-4:
        mid = 0.5 * (trapped + free)
        if plan(TRAP_START, TRAP_GOAL, trap_obstacle(mid)).converged:
            free = mid
        else:
            trapped = mid
    return free


ANSWERS: dict[str, _Answer] = {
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
    "free_steps_coarse": _Answer("steps of the obstacle-free plan with alpha = 1e-3",
                                 lambda: _scenario_plan("free", alpha=1e-3).iterations, tolerance=5.5,
                                 hints=((lambda got, exp: abs(got - 10 * exp) < 100,
                                         "that is about the count for alpha = 1e-4: use alpha = 1e-3"),),
                                 concept="count the steps of your loop from the start until "
                                         "||q - q_f|| < eps = 2 alpha, with alpha = 1e-3 and the clip at the limits"),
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
        concept="the smallest distance between b2 and any segment of the body (column, links, quill) along the path"),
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
    """Check a value an exercise asks for, by name (see :data:`ANSWERS` for the names).

    Parameters
    ----------
    name : str
        Which question, a key of :data:`ANSWERS`.
    value : float or int
        The student's answer; ``...`` means not attempted yet.

    Returns
    -------
    CheckResult
    """
    answer = ANSWERS.get(name)
    if answer is None:
        return _report(str(name), WRONG, 0, 1, [f"check_value: no question named {name!r}; "
                                                f"the names are {', '.join(sorted(ANSWERS))}"])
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
                            (check_descent_step, "descent_step"), (check_segment_distance, "segment_distance")):
        text = textwrap.fill(_QUESTIONS[exercise].describe(), 96, initial_indent="    ", subsequent_indent="    ")
        check.__doc__ = check.__doc__.rstrip() + "\n\n    Notes\n    -----\n" + text + "\n"


_document_refusals()
