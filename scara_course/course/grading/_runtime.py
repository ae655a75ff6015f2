"""The policy's judgement of real objects: library allowances, numpy's denied corners, guarded reads.

Shared by the static policy (:mod:`._policy`, which judges what the notebook's setup binds) and by
the rewritten answer in the grading process (:func:`attribute`, which judges what is only known
when it runs, such as the object ``make_field(...)`` returns).
"""

from __future__ import annotations

import copy as _copy
import importlib
import types
from dataclasses import dataclass, field

import numpy as np

PACKAGE = "scara_course"
ALLOWED_MODULES = frozenset(
    {"math", "numpy", "numpy.linalg", "numpy.random", "numpy.fft", "numpy.polynomial", "numpy.emath"}
    # the standard library's containers and search helpers (a wave needs a queue), and warnings (to quiet one)
    | {"collections", "heapq", "itertools", "bisect", "warnings"}
)
# where those helpers are implemented (deque.__module__ is "collections", heappush's is "_heapq")
_ALLOWED_IMPLEMENTATIONS = ALLOWED_MODULES | {"_collections", "_heapq", "_bisect"}
# numpy names that read or write files, reach C memory, print sources or install callbacks
DENIED_NUMPY = frozenset(
    """load loadtxt save savez savez_compressed savetxt genfromtxt fromfile fromregex memmap DataSource
    frombuffer ctypeslib lib testing f2py distutils core ma rec char strings info source lookfor who
    show_config show_runtime get_include seterrcall add_docstring add_newdoc setbufsize
    set_string_function""".split()
)
DENIED_ATTRIBUTES = {
    "ctypes": "it reaches C memory",
    "tofile": "it writes files",
    "dump": "it writes files",
    "dumps": "it pickles objects",
}
_FRAME_TYPES = (
    types.FrameType,
    types.TracebackType,
    types.CodeType,
    types.GeneratorType,
    types.CoroutineType,
    types.AsyncGeneratorType,
)
_FUNCTION_TYPES = (types.FunctionType, types.MethodType, types.BuiltinFunctionType, types.LambdaType)


class AnswerRefused(BaseException):
    """An answer reached something the policy refuses while it ran (not an Exception: not caught by mistake)."""


def import_module(name: str):
    return importlib.import_module(name)


def _canonical(value) -> str | None:
    module, qualname = getattr(value, "__module__", None), getattr(value, "__qualname__", None)
    if isinstance(value, types.ModuleType):
        return value.__name__
    if isinstance(module, str) and isinstance(qualname, str) and not isinstance(value, np.ufunc):
        return f"{module}.{qualname}"
    return None


def in_package(value) -> bool:
    """Whether a value belongs to scara_course: one of its modules, functions, classes or instances."""
    if isinstance(value, types.ModuleType):
        return value.__name__ == PACKAGE or value.__name__.startswith(PACKAGE + ".")
    owners = [value] if isinstance(value, (type, *_FUNCTION_TYPES)) else [type(value)]
    if isinstance(value, types.MethodType):
        owners.append(value.__func__)
    for owner in owners:
        module = getattr(owner, "__module__", None) or ""
        if module == PACKAGE or module.startswith(PACKAGE + "."):
            return True
    return False


def _class_has(cls: type, attr: str) -> bool:
    """Whether instances of cls have attr: on the class, or declared (a dataclass field, an annotation, a slot)."""
    if hasattr(cls, attr):
        return True
    return any(
        attr in getattr(klass, "__annotations__", {}) or attr in getattr(klass, "__slots__", ())
        for klass in cls.__mro__
    )


@dataclass
class Allowances:
    """The library names one question allows, by dotted name, as written and canonical."""

    written: tuple = ()
    names: frozenset = field(default_factory=frozenset)

    @classmethod
    def resolve(cls, written) -> Allowances:
        """Resolve ``["scara_course.Scara.origins", ...]``; raises ValueError naming an entry that names nothing."""
        names = set()
        for entry in written:
            if not isinstance(entry, str) or not (entry == PACKAGE or entry.startswith(PACKAGE + ".")):
                raise ValueError(f"allow entry {entry!r}: expected a dotted name under {PACKAGE}")
            parts = entry.split(".")
            value, used = import_module(PACKAGE), 1
            while used < len(parts):
                try:
                    value = getattr(value, parts[used])
                except AttributeError:
                    try:
                        value = import_module(".".join(parts[: used + 1]))
                    except ImportError:
                        break
                used += 1
            rest = parts[used:]
            if len(rest) > 1 or (rest and not (isinstance(value, type) and _class_has(value, rest[0]))):
                raise ValueError(f"allow entry {entry!r}: {'.'.join(parts[:used])} has no {rest[0]!r}")
            names.add(entry)
            canonical = _canonical(value) if not rest else f"{_canonical(value)}.{rest[0]}"
            if canonical:
                names.add(canonical)
        return cls(tuple(written), frozenset(names))

    def allows(self, value, path: str | None = None) -> bool:
        if path is not None and path in self.names:
            return True
        canonical = _canonical(value)
        if isinstance(value, types.MethodType):
            canonical = _canonical(value.__func__)
        return canonical is not None and canonical in self.names

    def allows_attribute(self, owner, attr: str) -> bool:
        classes = owner.__mro__ if isinstance(owner, type) else type(owner).__mro__
        return any(f"{_canonical(klass)}.{attr}" in self.names for klass in classes)

    def listed(self) -> str:
        return ", ".join(self.written) if self.written else "no library names"


def module_attribute_verdict(module: types.ModuleType, attr: str) -> str | None:
    """Why ``module.attr`` is refused for an allowed module (numpy, math), or None."""
    if attr.startswith("_"):
        return "private attributes are not part of what you may use"
    if module.__name__.startswith("numpy") and attr in DENIED_NUMPY:
        return (
            f"numpy.{attr} is outside the part of numpy an answer may use (files, C memory, masked and record "
            "arrays, numpy's own machinery)"
        )
    value = getattr(module, attr, None)
    if isinstance(value, types.ModuleType) and value.__name__ not in ALLOWED_MODULES:
        return f"{value.__name__} is not one of the modules an answer may use"
    return None


def _library_attribute_verdict(owner, attr: str, allow: Allowances) -> tuple[str | None, object]:
    """(why refused or None, the value) for ``owner.attr`` where owner is part of scara_course."""
    if isinstance(owner, types.ModuleType):
        try:
            value = getattr(owner, attr)
        except AttributeError:
            return None, None  # let the AttributeError happen where it is read
        if isinstance(value, types.ModuleType) and in_package(value):
            return None, value  # a module of the package does nothing by itself: what is taken from it counts
        if allow.allows(value, f"{owner.__name__}.{attr}"):
            return None, value
        return (f"{owner.__name__}.{attr} is the library's, and this question allows {allow.listed()}", value)
    if allow.allows_attribute(owner, attr):
        return None, None
    name = _canonical(owner if isinstance(owner, type) else type(owner)) or type(owner).__name__
    return f"{name}.{attr} is the library's, and this question allows {allow.listed()}", None


def name_verdict(name: str, value, allow: Allowances) -> str | None:
    """Why an answer may not use the setup's name ``name`` bound to ``value``, or None."""
    if isinstance(value, types.ModuleType):
        if value.__name__ in ALLOWED_MODULES or in_package(value):
            return None
        return f"{value.__name__} is not one of the modules an answer may use"
    if in_package(value):
        if not callable(value) or (isinstance(value, type) and allow.allows(value)):
            return None  # an instance (the notebook's arm): what is read from it is judged
        if allow.allows(value):
            return None
        what = "the notebook's check" if name.startswith("check_") else "the library's"
        return f"{name} is {what} ({_canonical(value)}), and this question allows {allow.listed()}"
    if isinstance(value, (*_FUNCTION_TYPES, type)) and getattr(value, "__module__", "") not in ("numpy", "math"):
        module = getattr(value, "__module__", "") or ""
        if not module.startswith("numpy") and module not in _ALLOWED_IMPLEMENTATIONS:
            return f"{name} ({_canonical(value)}) is not something an answer may use"
    return None


def chain_verdict(value, base: str, chain: list[str], allow: Allowances) -> str | None:
    """Why ``base.chain[0].chain[1]...`` (base bound by the setup to value) is refused, or None."""
    for attr in chain:
        if isinstance(value, types.ModuleType) and not in_package(value):
            if value.__name__ not in ALLOWED_MODULES:
                return f"{value.__name__} is not one of the modules an answer may use"
            reason = module_attribute_verdict(value, attr)
            if reason:
                return reason
            value = getattr(value, attr, None)
        elif in_package(value):
            reason, value = _library_attribute_verdict(value, attr, allow)
            if reason:
                return reason
            if value is None:
                return None  # an allowed method or field of an instance: its result is judged at run time
        else:
            return None
    return None


@dataclass
class Site:
    """One answer cell in the grading process: its allowances and the refusals met while it ran."""

    cell: str
    allow: Allowances


class Guard:
    """The grading process's run-time half of the policy (one per process)."""

    def __init__(self):
        self.sites: list[Site] = []
        self.refused: list[str] = []
        # reads already judged fine: (module, attr) or (type, attr, site); the verdict depends only on these
        self._fine: set = set()

    def site(self, cell: str, allow: Allowances) -> int:
        self.sites.append(Site(cell, allow))
        return len(self.sites) - 1

    def refuse(self, site: int, line: int, construct: str, reason: str):
        message = f"{self.sites[site].cell}, line {line}: {construct} is not allowed: {reason}"
        self.refused.append(message)
        raise AnswerRefused(message)

    def attribute(self, value, attr: str, site: int, line: int):
        """``value.attr`` for a rewritten answer, refused where the policy says so."""
        key = (value, attr) if isinstance(value, types.ModuleType) else (type(value), attr, site)
        if key in self._fine:
            return getattr(value, attr)
        result = self._judge(value, attr, site, line)
        if not isinstance(value, (type, *_FUNCTION_TYPES)):  # these are judged one by one, not by type
            self._fine.add(key)
        return result

    def _judge(self, value, attr: str, site: int, line: int):
        if isinstance(value, _FRAME_TYPES):
            self.refuse(site, line, f"`.{attr}` of a {type(value).__name__}", "it reaches frames or code")
        if isinstance(value, _FUNCTION_TYPES) and not isinstance(value, types.MethodType) and not in_package(value):
            module = getattr(value, "__module__", "") or ""
            if not module.startswith("numpy"):
                self.refuse(site, line, f"`.{attr}` of a function", "a function's attributes reach its code")
        if isinstance(value, str) and attr in ("format", "format_map"):
            self.refuse(site, line, f"`.{attr}` on a computed string", "format fields can read attributes")
        if attr in DENIED_ATTRIBUTES and isinstance(value, (np.ndarray, np.generic)):
            self.refuse(site, line, f"`.{attr}`", DENIED_ATTRIBUTES[attr])
        if isinstance(value, types.ModuleType) and not in_package(value):
            if value.__name__ not in ALLOWED_MODULES:
                self.refuse(site, line, f"`{value.__name__}.{attr}`", "not one of the modules an answer may use")
            reason = module_attribute_verdict(value, attr)
            if reason:
                self.refuse(site, line, f"`{value.__name__}.{attr}`", reason)
        elif in_package(value):
            reason, _ = _library_attribute_verdict(value, attr, self.sites[site].allow)
            if reason:
                self.refuse(site, line, f"`.{attr}`", reason)
        return getattr(value, attr)


def copy_arguments(*values):
    """Copies of an answer's array, list, tuple, dict and set arguments (others as they are)."""
    out = []
    for value in values:
        kind = type(value)
        if kind is np.ndarray:
            value = value.copy()
        elif kind in (list, tuple, dict, set):
            value = _copy.deepcopy(value)
        out.append(value)
    return tuple(out)
