"""The nbgrader step that makes the automatic score: each notebook's tests re-run in a fresh process."""

from __future__ import annotations

import os
import sys

import nbformat
from nbformat.v4 import new_output
from nbgrader.coursedir import CourseDirectory
from nbgrader.preprocessors import Execute, NbGraderPreprocessor
from nbgrader.utils import is_grade, is_solution
from traitlets import Bool, Float, Integer, Unicode

from scara_course.course.grading import _runner

REFUSED = "AnswerRefused"


NOT_RUN = "ScoredInFreshProcess"


class ExecuteAnswers(Execute):
    """nbgrader's ``Execute`` for the student's kernel, except the test cells: the fresh process runs those.

    With :class:`GradeInFreshProcess` after it, a test cell's run in the student's kernel decides
    nothing (its outputs are replaced by the grading process's), so running the tests there twice
    over costs time for no grade. Each test cell is left with one error output saying it was not
    run here, so that a configuration that forgets ``GradeInFreshProcess`` scores every test cell 0,
    never full marks for tests nobody ran. Every other cell (setup, answers, the ungraded work
    cells whose figures the grader reads) runs as in ``Execute``. The ``c.Execute`` options apply.
    """

    def preprocess_cell(self, cell, resources, index):
        if cell.cell_type == "code" and is_grade(cell) and not is_solution(cell):
            why = "this test cell is scored in a fresh process (GradeInFreshProcess), not in the student's kernel"
            cell.outputs = [new_output("error", ename=NOT_RUN, evalue=why, traceback=[f"{NOT_RUN}: {why}"])]
            cell.execution_count = None
            return cell, resources
        return super().preprocess_cell(cell, resources, index)


class GradeInFreshProcess(NbGraderPreprocessor):
    """Autograde step (after ``Execute``, before ``SaveAutoGrades``): a test cell's points need a clean pass.

    For each notebook, one new ``python`` process runs, in the source notebook's order, its locked
    setup cells, the submission's answer cells that :mod:`._policy` accepts (read as source, never
    run in the student's kernel) and its test cells as the source notebook has them. Each test
    cell's outputs are then replaced by that run's: what it printed, and an error when it failed
    there, so nbgrader's own rule (an error output scores 0) makes the score. A question whose
    answer the policy refused gets, in each of its test cells, the line naming the construct and the
    line number.
    """

    timeout = Integer(30, help="seconds a cell may run in the grading process").tag(config=True)
    cpu_timeout = Float(
        0,
        help="CPU seconds a cell may use in the grading process, however busy the machine (0: no such limit; "
        "``timeout`` applies either way)",
    ).tag(config=True)
    startup_timeout = Integer(60, help="seconds allowed, beyond the cells' own, to start the process").tag(config=True)
    max_output = Integer(200_000, help="characters of a cell's printed output kept").tag(config=True)
    python = Unicode(sys.executable, help="the Python that runs the grading process").tag(config=True)
    fork = Bool(
        True,
        help="fork each grading process from a zygote that imported the library once (per autograde run); "
        "False: a new python process each",
    ).tag(config=True)

    def preprocess(self, nb, resources):
        coursedir = CourseDirectory(config=self.config)
        assignment, notebook = resources["nbgrader"]["assignment"], resources["nbgrader"]["notebook"]
        path = os.path.join(coursedir.format_path(coursedir.source_directory, ".", assignment), f"{notebook}.ipynb")
        source = nbformat.read(path, as_version=4)
        job = _runner.build_job(
            source, nb, timeout=self.timeout, max_output=self.max_output, cpu_timeout=self.cpu_timeout
        )
        outcome = _runner.run(
            job,
            python=self.python,
            course_root=coursedir.root,
            startup_timeout=self.startup_timeout,
            fork=self.fork,
        )
        self.log.info("Graded %s/%s in a fresh process in %.1f s", assignment, notebook, outcome.seconds)
        refused = {}
        for grade_id, record in outcome.answers.items():
            if record.get("refusals"):
                refused.setdefault(_runner.question_of(grade_id) or grade_id, []).extend(record["refusals"])
        for cell in nb.cells:
            if cell.cell_type != "code" or not is_grade(cell) or is_solution(cell):
                continue
            grade_id = cell.metadata["nbgrader"]["grade_id"]
            cell.outputs = self._outputs(cell, outcome, refused.get(_runner.question_of(grade_id), []))
        return nb, resources

    @staticmethod
    def _outputs(cell, outcome, refusals: list) -> list:
        grade_id = cell.metadata["nbgrader"]["grade_id"]
        record = outcome.tests.get(grade_id)
        outputs = []
        if record is not None and record["stdout"]:
            outputs.append(new_output("stream", name="stdout", text=record["stdout"]))
        if record is not None and record["stderr"]:
            outputs.append(new_output("stream", name="stderr", text=record["stderr"]))
        refusals = [*refusals, *(record or {}).get("refusals", [])]
        if refusals:
            lines = [f"Your answer was not run for grading: {line}" for line in dict.fromkeys(refusals)]
            outputs.append(new_output("stream", name="stdout", text="\n".join(lines) + "\n"))
            outputs.append(new_output("error", ename=REFUSED, evalue=lines[0], traceback=lines))
        elif record is None:
            why = outcome.stopped or "the grading process did not run this cell"
            outputs.append(new_output("error", ename="GradingProcessError", evalue=why, traceback=[why]))
        elif record["error"] is not None:
            error = record["error"]
            outputs.append(
                new_output("error", ename=error["ename"], evalue=error["evalue"], traceback=error["traceback"])
            )
        elif record.get("result") is not None:
            outputs.append(
                new_output(
                    "execute_result", data={"text/plain": record["result"]}, execution_count=cell.get("execution_count")
                )
            )
        return outputs
