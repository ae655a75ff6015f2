"""Student versions of the course's assignments, made with nbgrader's preprocessors.

The instructor's notebooks (``assignments/source/*.ipynb``) hold the solutions between
``### BEGIN SOLUTION`` / ``### END SOLUTION`` and tests nobody should see between
``### BEGIN HIDDEN TESTS`` / ``### END HIDDEN TESTS``, in cells carrying nbgrader's metadata
(``solution``, ``grade``, ``grade_id``, ``points``, ``schema_version`` 3). They run cleanly
as they are, solutions included (the test suite runs them under nbval).

:func:`make_assignments` writes what students get: every solution region replaced by
nbgrader's stub (``# YOUR CODE HERE`` / ``raise NotImplementedError()``, or
``YOUR ANSWER HERE`` in a written answer), every hidden-test region removed, outputs and
execution counts cleared. The visible test cells, which call :mod:`scara_course.checks`,
stay. From the command line: ``scara-course make-assignments SRC DEST``.

nbgrader is an optional dependency (the ``instructor`` extra); it is imported only here,
when the function runs.
"""

from __future__ import annotations

import os
import pathlib
import tempfile

from .errors import InputTypeError, InputValueError

__all__ = ["INSTRUCTOR_EXTRA", "make_assignments", "student_version"]

INSTRUCTOR_EXTRA = "pip install 'scara-course[instructor]'"


def _preprocessors():
    """nbgrader's metadata check and the three preprocessors, in the order they run."""
    try:
        from nbgrader.preprocessors import CheckCellMetadata, ClearHiddenTests, ClearOutput, ClearSolutions
    except ImportError as exc:
        raise ImportError(f"making student versions needs nbgrader, which is not installed ({exc}); "
                          f"install the instructor extra: {INSTRUCTOR_EXTRA}") from exc
    return [CheckCellMetadata(), ClearSolutions(), ClearHiddenTests(), ClearOutput()]


def student_version(notebook):
    """The student version of one instructor notebook (a new notebook; the input is unchanged).

    Parameters
    ----------
    notebook : nbformat.NotebookNode
        An instructor notebook with nbgrader's markers and cell metadata.

    Returns
    -------
    nbformat.NotebookNode

    Raises
    ------
    ImportError
        nbgrader is not installed (the ``instructor`` extra).
    InputValueError
        The notebook's nbgrader metadata or markers are malformed (for example a solution
        region in a cell not marked as a solution cell); the message says which.
    """
    import copy

    steps = _preprocessors()
    nb = copy.deepcopy(notebook)
    resources: dict = {}
    for step in steps:
        try:
            nb, resources = step.preprocess(nb, resources)
        except Exception as exc:  # nbgrader raises RuntimeError / ValidationError with a useful message
            raise InputValueError(f"nbgrader's {type(step).__name__} rejected the notebook: {exc}") from None
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.execution_count = None
        cell.metadata.pop("execution", None)
    nb.metadata.pop("widgets", None)  # widget state belongs to a run, not to the assignment
    return nb


def make_assignments(src, dest) -> list[pathlib.Path]:
    """Write the student version of every notebook in ``src`` to ``dest``.

    Parameters
    ----------
    src : str or os.PathLike
        The instructor folder (``assignments/source``) or one ``.ipynb`` file.
    dest : str or os.PathLike
        The folder to write to; created if missing. It must not be ``src`` itself, so the
        solutions cannot be overwritten by their own student versions.

    Returns
    -------
    list of pathlib.Path
        The notebooks written, in name order.

    Raises
    ------
    ImportError
        nbgrader is not installed (the ``instructor`` extra).
    InputValueError
        ``src`` does not exist or holds no notebook, ``dest`` is ``src`` or a file, or a
        notebook is malformed. Nothing is written for a malformed notebook: each file is
        written to a temporary name and renamed when complete.
    """
    import nbformat

    for value, name in ((src, "src"), (dest, "dest")):
        if not isinstance(value, (str, os.PathLike)):
            raise InputTypeError(f"{name} must be a path, got {type(value).__name__} {value!r}")
    source = pathlib.Path(src)
    target = pathlib.Path(dest)
    if not source.exists():
        raise InputValueError(f"src {str(source)!r} does not exist")
    notebooks = [source] if source.is_file() else sorted(
        p for p in source.glob("*.ipynb") if not p.name.startswith("."))
    if not notebooks or notebooks[0].suffix != ".ipynb":
        raise InputValueError(f"src {str(source)!r} holds no notebook (*.ipynb)")
    folder = source.parent if source.is_file() else source
    if target.exists() and not target.is_dir():
        raise InputValueError(f"dest {str(target)!r} is a file; expected a folder")
    if target.exists() and target.resolve() == folder.resolve():
        raise InputValueError(f"dest {str(target)!r} is the source folder: the solutions would be overwritten")
    _preprocessors()  # fail early, before creating anything, when nbgrader is missing
    students = []
    for path in notebooks:
        try:
            nb = nbformat.read(str(path), as_version=4)
        except Exception as exc:
            raise InputValueError(f"src notebook {str(path)!r} cannot be read: {exc}") from None
        try:
            students.append((path.name, student_version(nb)))
        except InputValueError as exc:
            raise InputValueError(f"src notebook {str(path)!r}: {exc}") from None
    target.mkdir(parents=True, exist_ok=True)
    written = []
    for name, nb in students:
        out = target / name
        fd, tmp = tempfile.mkstemp(dir=target, prefix=f".{name}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as handle:
                nbformat.write(nb, handle)
            os.replace(tmp, out)
        except BaseException:
            pathlib.Path(tmp).unlink(missing_ok=True)
            raise
        written.append(out)
    return written
