"""The library is not the student's answer: while an answer runs inside a check, what it asks for refuses.

A check declares a :class:`Question`: the library functions that *are* its answer (by dotted
name: public ones, their methods, and the private generated kinematics that compute the same
thing) and the advice to give. :func:`call_answer` runs the student's function with a profile
hook (:func:`sys.setprofile`) installed for that call only, and a context variable naming the
question. When a refused function starts and its caller is outside the package (the student's
code, or the check handing the library function itself in as the answer), it raises
:class:`~scara_course.errors.LibraryAnswerError` naming it; the refusal is remembered, so an
answer that catches the error is still rejected.

Why a profile hook and not wrappers around the library functions: the hook exists only while a
student's answer runs, so the library costs nothing more anywhere else (the planner's hot loop in
:mod:`scara_course._descent` included), functions are recognised by their code objects (an alias
such as ``from scara_course.planning.fields import torque as t`` is the same code), and generated code
needs no decoration. A function behind :func:`functools.cache` answers a repeated call without
running any Python code: its cache's hit count, compared before and after, catches that. Nothing
switches it off: there is no flag, the hook and the context variable
are set by :func:`call_answer` and reset in its ``finally``. An answer that removes the hook
itself (``sys.setprofile(None)``) is rejected for it.

The refused functions of a module that is not imported yet (SymPy's derivation, whose import costs
half a second, in a notebook or a grading process that never asks for it) are looked up when the
module appears: an answer cannot call a function of a module nobody has imported, so the hook
resolves them at the first call into the package after ``sys.modules`` has grown, before it
decides on that call (each such name is defined in the module it names: tests/test_checks.py).
"""

from __future__ import annotations

import contextvars
import functools
import importlib
import inspect
import sys
import types
from dataclasses import dataclass, field

from .._validation import _in_package
from ..errors import LibraryAnswerError

__all__ = ["Question", "call_answer"]


@dataclass
class _Running:
    """The answer that is running: its question, the codes refused, the first refusal.

    ``pending`` names the refused functions of modules not imported when the answer started;
    ``modules`` is how many modules were imported when they were last looked for.
    """

    question: Question
    codes: dict
    refused: str | None = None
    pending: tuple = ()
    modules: int = 0

    def resolve_pending(self) -> None:
        """Add the codes of the pending names whose module is now imported (and done importing)."""
        self.modules = len(sys.modules)
        left = []
        for dotted in self.pending:
            module = sys.modules.get(dotted.partition(":")[0])
            spec = getattr(module, "__spec__", None)
            if module is None or getattr(spec, "_initializing", False):
                left.append(dotted)  # not imported, or half-way through its import: look again later
                continue
            code = _code_or_none(dotted)
            if code is not None:
                self.codes[code] = _label(dotted)
        self.pending = tuple(left)


# the question whose answer is running now; None everywhere else (set only by call_answer)
_RUNNING: contextvars.ContextVar[_Running | None] = contextvars.ContextVar("scara_course_answer", default=None)


def _resolve(dotted: str):
    """The library object given as ``module:attribute[.attribute]``."""
    module_name, _, rest = dotted.partition(":")
    value = importlib.import_module(module_name)
    for part in rest.split("."):
        value = getattr(value, part) if not isinstance(value, type) else value.__dict__[part]
    if isinstance(value, property):
        value = value.fget
    if isinstance(value, (staticmethod, classmethod)):
        value = value.__func__
    return value


@functools.cache
def _code(dotted: str) -> types.CodeType:
    """The code object of a library function given as ``module:attribute[.attribute]``."""
    return inspect.unwrap(_resolve(dotted)).__code__


def _code_or_none(dotted: str) -> types.CodeType | None:
    # a function renamed in a refactoring must not make every check crash in a student's notebook;
    # tests/test_checks.py resolves every name strictly, so the rename is caught there
    try:
        return _code(dotted)
    except (ImportError, AttributeError, KeyError):
        return None


def _imported(dotted: str) -> bool:
    return dotted.partition(":")[0] in sys.modules


def _hits(cached: dict) -> dict:
    return {label: wrapper.cache_info().hits for label, wrapper in cached.items()}


def _label(dotted: str) -> str:
    """``scara_course.kinematics:Scara.jacobian`` -> ``scara_course.Scara.jacobian`` (as a student calls it)."""
    module_name, _, rest = dotted.partition(":")
    if rest.startswith("Scara."):
        return f"scara_course.{rest}"
    return f"{module_name}.{rest}"


@dataclass(frozen=True)
class Question:
    """What an exercise refuses while its answer runs, and what it says then.

    Attributes
    ----------
    exercise : str
        Its name (as in :mod:`scara_course.course.student`).
    refuses : tuple of str
        Library functions that are the answer, as ``"module:attribute.path"``.
    advice : str
        What to write instead ("write the sum of J^T F yourself").
    allows : tuple of str
        Library functions the answer may use, in the same form (documented and tested:
        none of them is refused).
    """

    exercise: str
    refuses: tuple[str, ...]
    advice: str
    allows: tuple[str, ...] = field(default=())

    def codes(self, imported_only: bool = False) -> dict[types.CodeType, str]:
        """Refused code objects -> the name the message shows.

        With ``imported_only``, only those of modules already imported (nothing is imported).
        """
        names = [d for d in self.refuses if not imported_only or _imported(d)]
        codes = {_code_or_none(dotted): _label(dotted) for dotted in names}
        codes.pop(None, None)
        return codes

    def cached(self) -> dict[str, object]:
        """Refused functions behind functools.cache: a cache hit runs no Python code, so it is counted.

        Only those of modules already imported: one that is not has never run, so it has no hit to
        serve before its first call, which the hook sees.
        """
        found = {
            _label(dotted): dotted for dotted in self.refuses if _imported(dotted) and _code_or_none(dotted) is not None
        }
        return {
            label: value
            for label, value in ((k, _resolve(d)) for k, d in found.items())
            if hasattr(value, "cache_info")
        }

    def message(self, label: str) -> str:
        return f"your answer calls {label}: {self.advice}"


def _invoke(func, args, kwargs):
    # a call whose caller is this frame comes from the check itself handing in a library function
    return func(*args, **kwargs)


_INVOKE = _invoke.__code__


def _profile(frame, event, arg):
    if event != "call":
        return
    running = _RUNNING.get()
    if running is None:
        return
    label = running.codes.get(frame.f_code)
    if label is None and running.pending and len(sys.modules) != running.modules and _in_package(frame):
        running.resolve_pending()  # a module of refused functions may have been imported meanwhile
        label = running.codes.get(frame.f_code)
    if label is None:
        return
    caller = frame.f_back
    if caller is not None and caller.f_code is not _INVOKE and _in_package(caller):
        return  # the library calling itself: never refused
    running.refused = running.refused or label
    raise LibraryAnswerError(running.question.message(label))


def call_answer(question: Question, func, *args, **kwargs):
    """``func(*args, **kwargs)`` with the question's refused library functions refusing to run.

    Raises
    ------
    LibraryAnswerError
        The answer called one of them (even if it caught the error), or removed the hook.
    """
    running = _Running(
        question,
        question.codes(imported_only=True),
        pending=tuple(d for d in question.refuses if not _imported(d)),
        modules=len(sys.modules),
    )
    cached = question.cached()
    hits = _hits(cached)
    token = _RUNNING.set(running)
    previous = sys.getprofile()
    sys.setprofile(_profile)
    removed = False
    try:
        result = _invoke(func, args, kwargs)
    except BaseException:
        if running.refused is not None:
            raise LibraryAnswerError(question.message(running.refused)) from None
        raise
    finally:
        # after a refusal the interpreter has already dropped the hook; otherwise it must still be ours
        removed = running.refused is None and sys.getprofile() is not _profile
        sys.setprofile(previous)
        _RUNNING.reset(token)
    if running.refused is None:  # a cached library answer served without running: counted by its cache
        running.refused = next((label for label, n in _hits(cached).items() if n != hits[label]), None)
    if running.refused is not None:
        raise LibraryAnswerError(question.message(running.refused))
    if removed:
        raise LibraryAnswerError(
            "your answer switched off the check's guard (sys.setprofile): "
            "leave the profiler alone and write the answer yourself"
        )
    return result
