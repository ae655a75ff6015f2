"""Where a student's passing answers are kept: ``my_scara.py`` (see :mod:`scara_course.course.student`).

The checks record here, and :mod:`scara_course.course.student` reads from here; this module imports
neither, so the two need not import each other.
"""

from __future__ import annotations

import builtins
import dis
import inspect
import math
import os
import pathlib
import re
import tempfile
import textwrap
import types

import numpy as np

from ..arm.kinematics import Scara

__all__ = ["ENV", "FILENAME", "path", "record", "saved_names"]

FILENAME = "my_scara.py"
ENV = "SCARA_COURSE_STUDENT_DIR"
HEADER = (
    '"""Your answers to the scara-course exercises, saved when they passed their checks.\n\n'
    "Edit freely: a later notebook uses an answer only if it still passes its check.\n"
    '"""\n\nimport math\n\nimport numpy as np\n\nimport scara_course as sc\nfrom scara_course.planning import fields\n'
)
_BLOCK = re.compile(
    r"^# --- answer: (?P<name>[A-Za-z_][A-Za-z0-9_]*)\n.*?^# --- end: (?P=name)\n", re.MULTILINE | re.DOTALL
)
_HEADER_NAMES = {"math": math, "np": np}


def path() -> pathlib.Path:
    """Where answers are saved: ``$SCARA_COURSE_STUDENT_DIR/my_scara.py``, else ``./my_scara.py``."""
    return pathlib.Path(os.environ.get(ENV) or os.getcwd()) / FILENAME


def _blocks(text: str) -> dict[str, str]:
    return {m["name"]: m[0] for m in _BLOCK.finditer(text)}


def saved_names() -> list[str]:
    """The names that have an answer in ``my_scara.py``, in file order (empty if there is none)."""
    file = path()
    return list(_blocks(file.read_text(encoding="utf-8"))) if file.exists() else []


def _note(text: str) -> None:
    print(f"my_scara.py: {text}")


def _source(func) -> str | None:
    try:
        return textwrap.dedent(inspect.getsource(func))
    except (OSError, TypeError):
        return None


def _global_names(code: types.CodeType) -> set[str]:
    """The global names code reads (not attributes: ``J.T`` and ``arm.origins(q)`` read no ``T``, no ``origins``)."""
    names = {ins.argval for ins in dis.get_instructions(code) if ins.opname in ("LOAD_GLOBAL", "LOAD_NAME")}
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            names |= _global_names(const)
    return names


def _literal(value) -> str | None:
    """Python source that rebuilds a plain value exactly, or None."""
    if value is None or isinstance(value, (bool, int, str)):
        return repr(value)
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else f"float({str(value)!r})"
    if isinstance(value, (np.floating, np.integer)):
        return _literal(value.item())
    if isinstance(value, (tuple, list)):
        items = [_literal(v) for v in value]
        if None in items and any(v is not None for v in value):
            return None
        inner = ", ".join(i for i in items)
        return (
            f"({inner},)"
            if isinstance(value, tuple) and len(items) == 1
            else (f"({inner})" if isinstance(value, tuple) else f"[{inner}]")
        )
    if isinstance(value, np.ndarray) and value.size <= 1000 and value.dtype.kind in "biuf":
        return f"np.array({value.tolist()!r})"
    return None


def _importable(value, alias: str) -> str | None:
    """``import`` / ``from ... import`` line that gives ``value`` under ``alias``, or None."""
    if isinstance(value, types.ModuleType):
        name = value.__name__
        if "." in name:
            parent, _, leaf = name.rpartition(".")
            return f"from {parent} import {leaf}" + ("" if leaf == alias else f" as {alias}")
        return f"import {name}" + ("" if name == alias else f" as {alias}")
    module, qualname = getattr(value, "__module__", None), getattr(value, "__name__", None)
    if module is None and isinstance(value, np.ufunc):
        module = "numpy"
    if not module or not qualname or module in ("__main__", "builtins"):
        return None
    try:
        import importlib

        if getattr(importlib.import_module(module), qualname, None) is not value:
            if getattr(np, qualname, None) is value:
                module = "numpy"
            else:
                return None
    except Exception:  # a module that cannot be imported by that name: not a library value
        return None
    return f"from {module} import {qualname}" + ("" if qualname == alias else f" as {alias}")


def _dependencies(func, own_name: str, seen: set[str], saved: set[str] = frozenset()) -> tuple[list, list, list]:
    """Lines that define the globals func uses: (imports, definitions, notes)."""

    imports, definitions, notes = [], [], []
    globals_ = getattr(func, "__globals__", {})
    for name in sorted(_global_names(func.__code__)):
        if name in seen or name not in globals_ or name in saved or name == own_name:
            continue  # another saved answer is found in the file itself, by its name
        seen.add(name)
        value = globals_[name]
        if name in _HEADER_NAMES and value is _HEADER_NAMES[name]:
            continue
        if getattr(builtins, name, object()) is value:
            continue
        line = _importable(value, name)
        if line is not None and not (isinstance(value, types.FunctionType) and value.__module__ == "__main__"):
            imports.append(line)
        elif isinstance(value, Scara):
            default = Scara(a1=value.a1, a2=value.a2, d1=value.d1)
            keywords = [
                f"{key}={getattr(value, key)!r}"
                for key in ("a1", "a2", "d1")
                if getattr(value, key) != getattr(Scara(), key)
            ]
            keywords += [
                f"{key}={_literal(getattr(value, key))}"
                for key in ("theta1_limits", "theta2_limits", "d3_limits")
                if getattr(value, key) != getattr(default, key)
            ]
            definitions.append(f"{name} = sc.Scara({', '.join(keywords)})")
        elif isinstance(value, types.FunctionType) and value.__code__.co_name != "<lambda>" and _source(value):
            sub_imports, sub_definitions, sub_notes = _dependencies(value, name, seen, saved)
            imports += sub_imports
            definitions += sub_definitions
            notes += sub_notes
            definitions.append(
                _source(value).rstrip("\n") + ("" if value.__name__ == name else f"\n{name} = {value.__name__}")
            )
        elif (text := _literal(value)) is not None:
            definitions.append(f"{name} = {text}")
        else:
            notes.append(f"{name} (a {type(value).__name__}) is not saved: define it in the cell that uses it")
    return imports, definitions, notes


def _write(file: pathlib.Path, text: str) -> None:
    """Replace file by text atomically: a reader sees the old file or the new one, never half."""
    file.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=".my_scara-", suffix=".py", dir=file.parent)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as out:
            out.write(text)
        os.chmod(temporary, 0o644)
        os.replace(temporary, file)
    except BaseException:
        pathlib.Path(temporary).unlink(missing_ok=True)
        raise


def record(name: str, func) -> pathlib.Path | None:
    """Save func's source in ``my_scara.py`` under ``name``, replacing an earlier answer of that name.

    Parameters
    ----------
    name : str
        The exercise (a key of :data:`scara_course.course.student.EXERCISES`, or any identifier).
    func : callable
        The student's function. A lambda, or a function whose source cannot be read, is
        skipped with a one-line note.

    Returns
    -------
    pathlib.Path or None
        The file written, or None when nothing was saved.
    """
    if not isinstance(name, str) or not name.isidentifier():
        raise ValueError(f"name must be a Python identifier, got {name!r}")
    code = getattr(func, "__code__", None)
    if code is None or code.co_name == "<lambda>":
        _note(f"{name} not saved (a lambda or a callable without source: write it with def to carry it forward)")
        return None
    source = _source(func)
    if source is None:
        _note(f"{name} not saved (its source cannot be read)")
        return None
    file = path()
    old = file.read_text(encoding="utf-8") if file.exists() else ""
    blocks = _blocks(old)
    # another exercise's answer it calls comes from its own block when saved, else with this one
    imports, definitions, notes = _dependencies(func, name, set(), set(blocks) - {name})
    parts = [*dict.fromkeys(imports), *definitions, source.rstrip("\n")]
    if func.__name__ != name:
        parts.append(f"{name} = {func.__name__}")
    block = f"# --- answer: {name}\n" + "\n\n".join(parts) + f"\n# --- end: {name}\n"
    blocks[name] = block
    _write(file, HEADER + "".join(f"\n\n{text}" for text in blocks.values()))
    for text in notes:
        _note(f"{name}: {text}")
    return file


def _pieces(text: str) -> list[tuple[str | None, int, str]]:
    """my_scara.py cut at its answers' blocks: (block name, or None between blocks; first line index; text)."""
    pieces, position = [], 0
    for match in _BLOCK.finditer(text):
        if text[position : match.start()].strip():
            pieces.append((None, text.count("\n", 0, position), text[position : match.start()]))
        pieces.append((match["name"], text.count("\n", 0, match.start()), match[0]))
        position = match.end()
    if text[position:].strip():
        pieces.append((None, text.count("\n", 0, position), text[position:]))
    return pieces


def _failure(exc: BaseException, file: str) -> tuple[int | None, str]:
    """The line of my_scara.py an error comes from, and the error in one line."""
    if isinstance(exc, SyntaxError):
        return exc.lineno, f"{type(exc).__name__}: {exc.msg}"
    line, tb = None, exc.__traceback__
    while tb is not None:
        if tb.tb_frame.f_code.co_filename == file:
            line = tb.tb_lineno
        tb = tb.tb_next
    return line, f"{type(exc).__name__}: {exc}"


def _load(file: pathlib.Path) -> tuple[dict, dict[str, str]]:
    """Run my_scara.py in a fresh namespace (so an edit is seen at once): the namespace, and what does not run.

    The file runs piece by piece (the imports, each answer's block, anything between): a piece
    that does not run is reported under its answer's name (or as ``line N`` outside the blocks)
    and the others still load, so one typo does not take every saved answer with it.
    """
    namespace = {"__name__": "my_scara", "__file__": str(file), "__builtins__": builtins}
    text, name = file.read_text(encoding="utf-8"), str(file)
    broken = {}
    for block, first, piece in _pieces(text):
        try:
            # the student's own file; padded with newlines so that errors give the file's own line numbers
            exec(compile("\n" * first + piece, name, "exec"), namespace)
        except Exception as exc:  # the student's file: any failure is reported, the rest still loads
            line, what = _failure(exc, name)
            where = f"line {line}" if line is not None else "my_scara.py"
            broken[block or where] = f"{what} ({where})" if block else what
    return namespace, broken
