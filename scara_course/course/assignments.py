"""Student versions of the course's assignments, and the grading's two extra nbgrader steps.

The instructor's notebooks live in nbgrader's layout, ``assignments/source/<id>/<id>.ipynb``,
and hold the solutions between ``### BEGIN SOLUTION`` / ``### END SOLUTION`` and tests nobody
should see between ``### BEGIN HIDDEN TESTS`` / ``### END HIDDEN TESTS``, in cells carrying
nbgrader's metadata (``solution``, ``grade``, ``grade_id``, ``points``, ``schema_version`` 3).
They run cleanly as they are, solutions included (the test suite runs them under nbval).
``assignments/`` is an nbgrader course directory (``assignments/nbgrader_config.py``);
``assignments/README.md`` is the instructor guide.

:func:`make_assignments` writes what students get without a gradebook: the notebooks
``nbgrader generate_assignment`` would release (the same preprocessors in the same order, minus
the one that saves the cells to the gradebook): solutions replaced by nbgrader's stub, hidden
tests removed, outputs cleared, cells locked, checksums computed, files with mode 0644. From the
command line: ``scara-course make-assignments SRC DEST``.

:class:`LimitOutputSize` and :class:`SaveAutoGradesWrittenByHand` (autograde), and
:class:`HideHiddenTestTracebacks` and :class:`ClearHiddenTests` (feedback) are nbgrader
preprocessors named in ``assignments/nbgrader_config.py``.

nbgrader is an optional dependency (the ``instructor`` extra); it is imported only when a
function here runs or one of the two preprocessors is first looked up.
"""

from __future__ import annotations

import contextlib
import copy
import functools
import os
import pathlib
import tempfile

from ..errors import InputTypeError, InputValueError

# the four nbgrader preprocessors (_LAZY, below) are public too, but built on first lookup
__all__ = ["INSTRUCTOR_EXTRA", "count_calls", "make_assignments", "student_version"]

INSTRUCTOR_EXTRA = "pip install 'scara-course[instructor]'"
# the release steps that need a gradebook (they store the instructor's cells in it)
_GRADEBOOK_STEPS = ("SaveCells",)


def _nbgrader():
    """nbgrader's package, or an ImportError naming the extra that installs it."""
    try:
        import nbgrader.converters
        import nbgrader.preprocessors
    except ImportError as exc:
        raise ImportError(
            f"making student versions needs nbgrader, which is not installed ({exc}); "
            f"install the instructor extra: {INSTRUCTOR_EXTRA}"
        ) from exc
    return nbgrader


def _preprocessors():
    """``nbgrader generate_assignment``'s preprocessors, in its order, without the gradebook step."""
    nbgrader = _nbgrader()
    steps = nbgrader.converters.GenerateAssignment.class_traits()["preprocessors"].default()
    return [step() for step in steps if step.__name__ not in _GRADEBOOK_STEPS]


def student_version(notebook, path=None):
    """The student version of one instructor notebook (a new notebook; the input is unchanged).

    Parameters
    ----------
    notebook : nbformat.NotebookNode
        An instructor notebook with nbgrader's markers and cell metadata.
    path : str or os.PathLike, optional
        The notebook's folder (where nbgrader looks for an ``autotests.yml``); the current
        folder when omitted.

    Returns
    -------
    nbformat.NotebookNode
        What ``nbgrader generate_assignment`` releases: locked cells (``editable``/``deletable``
        false), nbgrader checksums, no solutions, no hidden tests, no outputs.

    Raises
    ------
    ImportError
        nbgrader is not installed (the ``instructor`` extra).
    InputValueError
        The notebook's nbgrader metadata or markers are malformed (for example a solution
        region in a cell not marked as a solution cell); the message says which.
    """
    steps = _preprocessors()
    nb = copy.deepcopy(notebook)
    resources: dict = {"metadata": {"path": os.fspath(path) if path is not None else os.getcwd()}}
    for step in steps:
        try:
            nb, resources = step.preprocess(nb, resources)
        except Exception as exc:  # nbgrader raises RuntimeError / ValidationError with a useful message
            raise InputValueError(f"nbgrader's {type(step).__name__} rejected the notebook: {exc}") from None
    return nb


def _sources(source: pathlib.Path) -> list[pathlib.Path]:
    """The notebooks under a source folder: nbgrader's ``<id>/<id>.ipynb`` and any at the top."""
    found = [*source.glob("*.ipynb"), *source.glob("*/*.ipynb")]
    return sorted(p for p in found if not any(part.startswith(".") for part in p.relative_to(source).parts))


def make_assignments(src, dest) -> list[pathlib.Path]:
    """Write the student version of every notebook in ``src`` to ``dest``.

    Parameters
    ----------
    src : str or os.PathLike
        The course's source folder (``assignments/source``, holding ``<id>/<id>.ipynb``),
        one assignment's folder, or one ``.ipynb`` file.
    dest : str or os.PathLike
        The folder to write to, created if missing; each notebook keeps its path relative to
        ``src`` (``dest/<id>/<id>.ipynb``, like nbgrader's ``release/<id>/``). It must not be
        ``src`` itself, so the solutions cannot be overwritten by their own student versions.

    Returns
    -------
    list of pathlib.Path
        The notebooks written (mode 0644), in path order.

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
    folder = source.parent if source.is_file() else source
    notebooks = [source] if source.is_file() else _sources(source)
    if not notebooks or notebooks[0].suffix != ".ipynb":
        raise InputValueError(f"src {str(source)!r} holds no notebook (*.ipynb, or <id>/<id>.ipynb)")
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
            students.append((path.relative_to(folder), student_version(nb, path.parent)))
        except InputValueError as exc:
            raise InputValueError(f"src notebook {str(path)!r}: {exc}") from None
    written = []
    for relative, nb in students:
        out = target / relative
        out.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=out.parent, prefix=f".{out.name}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as handle:
                nbformat.write(nb, handle)
            os.chmod(tmp, 0o644)  # what nbgrader gives a release: readable by the students' server
            os.replace(tmp, out)
        except BaseException:
            pathlib.Path(tmp).unlink(missing_ok=True)
            raise
        written.append(out)
    return written


class _Counter:
    """How many times the function :func:`count_calls` wraps has run so far."""

    def __init__(self):
        self.count = 0


@contextlib.contextmanager
def count_calls(namespace: dict, name: str):
    """Count the calls of ``namespace[name]`` while the block runs (an assignment's test cells).

    The planner question asks for a loop that makes every step with the student's own
    ``descent_step``: the test swaps it for a counting wrapper in the notebook's globals (the
    loop looks the name up there at each call) and puts the original back afterwards, also
    when the block raises.

    Parameters
    ----------
    namespace : dict
        Where the name is looked up; in a notebook, ``globals()``.
    name : str
        The function to count.

    Yields
    ------
    object
        Its ``count`` attribute is the number of calls so far.

    Raises
    ------
    InputValueError
        ``namespace`` has no callable ``name`` (the answer's function was renamed or deleted).
    """
    if not isinstance(namespace, dict):
        raise InputTypeError(f"namespace must be a dict such as globals(), got {type(namespace).__name__}")
    original = namespace.get(name)
    if not callable(original):
        raise InputValueError(f"name {name!r}: no function of that name is defined (was it renamed?)")
    counter = _Counter()

    @functools.wraps(original)
    def counted(*args, **kwargs):
        counter.count += 1
        return original(*args, **kwargs)

    namespace[name] = counted
    try:
        yield counter
    finally:
        namespace[name] = original


# -- nbgrader preprocessors named in assignments/nbgrader_config.py -------------------------
# They subclass nbgrader's base class, so they are built on first lookup (module __getattr__):
# importing this module must not need nbgrader.


def _limit_output_size():
    from nbformat.notebooknode import NotebookNode
    from nbgrader.preprocessors.base import NbGraderPreprocessor
    from traitlets import Integer

    class LimitOutputSize(NbGraderPreprocessor):
        """Autograde step: a test cell whose printed output is over ``max_bytes`` scores 0.

        nbgrader's ``LimitOutput`` keeps the first lines of a cell's output, but one long line
        can still be megabytes, which no grader (and no feedback page) can read. Such a cell's
        text is cut to its first and last ``keep`` characters and, in a test cell, an error output
        saying why is added, which is what makes nbgrader score the cell 0.
        """

        max_bytes = Integer(100_000, help="most characters of printed output a cell may have").tag(config=True)
        keep = Integer(1_000, help="characters kept from each end of a cut output").tag(config=True)

        def preprocess_cell(self, cell, resources, index):
            streams = [out for out in cell.get("outputs", []) if out.get("output_type") == "stream"]
            size = sum(len(out.text) for out in streams)
            if cell.cell_type != "code" or self.max_bytes < 0 or size <= self.max_bytes:
                return cell, resources
            text = "".join(out.text for out in streams)
            cut = NotebookNode(
                output_type="stream",
                name="stdout",
                text=f"{text[: self.keep]}\n... {size - 2 * self.keep:,} characters cut ...\n{text[-self.keep :]}",
            )
            message = (
                f"this cell printed {size:,} characters, more than the {self.max_bytes:,} allowed; "
                "remove the print calls from your answer"
            )
            error = NotebookNode(
                output_type="error",
                ename="OutputLimitError",
                evalue=message,
                traceback=[f"OutputLimitError: {message}"],
            )
            others = [out for out in cell.outputs if out.get("output_type") != "stream"]
            cell.outputs = [cut, *others, error] if self._grade(cell) else [cut, *others]
            return cell, resources

        @staticmethod
        def _grade(cell) -> bool:
            return bool(cell.metadata.get("nbgrader", {}).get("grade"))

    return LimitOutputSize


def _display_data_priority():
    """The trait nbconvert's HTML exporter configures on every preprocessor of generate_feedback.

    The exporter sets ``NbConvertBase.display_data_priority``; a preprocessor that does not
    declare it configurable makes traitlets warn "Config option `display_data_priority` not
    recognized" once per feedback run. nbgrader's preprocessors declare it without
    ``config=True``, so the feedback steps here declare it with.
    """
    from nbgrader.preprocessors.base import NbGraderPreprocessor
    from traitlets import List

    return List(
        NbGraderPreprocessor.class_traits()["display_data_priority"].default(),
        help="output types in order of preference (set by nbconvert's HTML exporter)",
    ).tag(config=True)


def _hide_hidden_test_tracebacks():
    from nbgrader.preprocessors.base import NbGraderPreprocessor

    class HideHiddenTestTracebacks(NbGraderPreprocessor):
        """Feedback step: the traceback of a test cell with hidden tests keeps only its last line.

        IPython's traceback quotes the source around the failing line, which in a cell with
        hidden tests is often a hidden test; nbgrader's ``ClearHiddenTests`` (next in the
        feedback's steps) removes the tests themselves. The last line (``AssertionError: ...``)
        and everything the checks printed stay: they say what is wrong.
        """

        display_data_priority = _display_data_priority()

        def preprocess_cell(self, cell, resources, index):
            if cell.cell_type == "code" and "BEGIN HIDDEN TESTS" in cell.source:
                for out in cell.outputs:
                    if out.get("output_type") == "error":
                        out.traceback = [f"{out.ename}: {out.evalue}" if out.evalue else out.ename]
            return cell, resources

    return HideHiddenTestTracebacks


def _clear_hidden_tests():
    from nbgrader.preprocessors import ClearHiddenTests as NbgraderClearHiddenTests

    class ClearHiddenTests(NbgraderClearHiddenTests):
        """Feedback step: nbgrader's ``ClearHiddenTests``, with ``display_data_priority`` configurable.

        Only that: nbgrader's own class makes traitlets warn "Config option
        `display_data_priority` not recognized by `ClearHiddenTests`" on every
        ``generate_feedback`` (the HTML exporter sets that option on every preprocessor).
        """

        display_data_priority = _display_data_priority()

    return ClearHiddenTests


def _save_auto_grades_written_by_hand():
    from nbgrader import utils
    from nbgrader.preprocessors import SaveAutoGrades

    class SaveAutoGradesWrittenByHand(SaveAutoGrades):
        """Autograde step: nbgrader's ``SaveAutoGrades``, except that a written answer is never scored 0 automatically.

        nbgrader scores an unchanged solution cell 0 with no manual grade needed; for a written
        (markdown) answer that hides it from the formgrader's *needs manual grade* list. Here an
        unchanged written answer needs a manual grade like any other (its comment still says
        "No response."); code answers and test cells are scored as nbgrader scores them.
        """

        def _add_score(self, cell, resources):
            super()._add_score(cell, resources)
            if cell.cell_type == "markdown" and utils.is_solution(cell):
                grade = self.gradebook.find_grade(
                    cell.metadata["nbgrader"]["grade_id"], self.notebook_id, self.assignment_id, self.student_id
                )
                if grade.manual_score is None:
                    grade.auto_score = None
                    grade.needs_manual_grade = True
                    self.gradebook.db.commit()

    return SaveAutoGradesWrittenByHand


_LAZY = {
    "LimitOutputSize": _limit_output_size,
    "HideHiddenTestTracebacks": _hide_hidden_test_tracebacks,
    "ClearHiddenTests": _clear_hidden_tests,
    "SaveAutoGradesWrittenByHand": _save_auto_grades_written_by_hand,
}


def __getattr__(name: str):
    if name in _LAZY:
        _nbgrader()
        value = globals()[name] = _LAZY[name]()
        value.__module__ = __name__
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
