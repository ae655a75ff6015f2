"""The grading process on its own (no nbgrader run): what it runs, what it skips, what it says.

tests/test_nbgrader.py and tests/test_grading_cheats.py grade whole classes with real nbgrader;
these tests hold the parts of the step that a whole class would take minutes to show.
"""

from __future__ import annotations

import copy
import pathlib
import re

import nbformat
from installed import require
from nbformat.v4 import new_code_cell, new_notebook

from scara_course.course.grading import _runner

require("nbgrader")

ROOT = pathlib.Path(__file__).resolve().parents[1]
SOURCE = ROOT / "assignments" / "source"
MARKER = re.compile(r"^[ \t]*### (BEGIN|END) SOLUTION[ \t]*(\n|$)", re.M)
ENV = {"SCARA_COURSE_GRADING_SECRET": "the grading process's test secret"}


def cell(kind: str, grade_id: str, source: str, points: float = 1):
    meta = {"grade_id": grade_id, "schema_version": 3, "locked": kind != "answer"}
    meta.update(
        {
            "setup": {"solution": False, "grade": False},
            "answer": {"solution": True, "grade": False},
            "work": {"solution": True, "grade": False},
            "test": {"solution": False, "grade": True, "points": points},
        }[kind]
    )
    return new_code_cell(source, metadata={"nbgrader": meta})


def solved(assignment: str):
    """The source notebook with its solution markers removed: the good student, work cells filled in too."""
    nb = nbformat.read(str(SOURCE / assignment / f"{assignment}.ipynb"), as_version=4)
    handed_in = copy.deepcopy(nb)
    for c in handed_in.cells:
        c.source = MARKER.sub("", c.source)
    return nb, handed_in


def test_every_work_cell_is_left_out_of_the_grading_run():
    """``aN-qK-work`` cells (the student's own computation for a written answer) are listed, never answers."""
    seen = 0
    for path in sorted(SOURCE.glob("*/*.ipynb")):
        source, handed_in = solved(path.parent.name)
        job = _runner.build_job(source, handed_in, timeout=30, max_output=1000)
        for entry in job["cells"]:
            if entry["id"].endswith("-work"):
                seen += 1
                assert entry["kind"] == "work", entry["id"]
            if entry["kind"] == "answer":
                assert entry["id"].endswith("-answer"), entry["id"]
    assert seen >= 6  # one per assignment at least (a1-q4-work ... a6-q3-work)


def test_a_work_cell_never_runs_and_an_answer_that_needs_it_is_told_why():
    source = new_notebook(
        cells=[
            cell("setup", "a9-setup", "import numpy as np\nimport scara_course as sc\narm = sc.Scara()"),
            cell("answer", "a9-q1-answer", "def double(x):\n    return 2 * np.asarray(x)"),
            cell("test", "a9-q1-tests", "assert np.allclose(double([1, 2]), [2, 4])\nassert 'flag' not in globals()"),
            # the library used freely, a setup name rebound: refused in an answer, fine in a work cell
            cell("work", "a9-q1-work", "flag = 1\nscene = sc.seed_obstacles()\narm = None\nprint(arm.origins)"),
            cell("answer", "a9-q2-answer", "def first_obstacle():\n    return scene.obstacles[0]"),
            cell("test", "a9-q2-tests", "assert first_obstacle().shape == (3,)"),
        ]
    )
    outcome = _runner.run(_runner.build_job(source, source, timeout=30, max_output=1000), extra_env=ENV)
    assert outcome.stopped is None
    assert "a9-q1-work" not in outcome.answers and "a9-q1-work" not in outcome.tests  # not run, no refusal
    assert outcome.tests["a9-q1-tests"]["error"] is None  # nothing the work cell binds exists
    (refusal,) = outcome.answers["a9-q2-answer"]["refusals"]
    assert refusal.startswith("a9-q2-answer, line 2: `scene` is not allowed: only an ungraded work cell"), refusal
    assert "define it in an answer cell" in refusal


def test_the_good_students_notebook_with_its_work_cell_is_graded_with_no_refusal():
    """Assignment 2 solved, its work cell (a2-q4-work: the library used freely) filled in: every test passes."""
    source, handed_in = solved("02_fields")
    assert any(c.metadata.get("nbgrader", {}).get("grade_id") == "a2-q4-work" for c in handed_in.cells)
    outcome = _runner.run(_runner.build_job(source, handed_in, timeout=60, max_output=10_000), extra_env=ENV)
    assert outcome.stopped is None
    assert not [r for r in outcome.answers.values() if r.get("refusals") or r["error"]]
    tests = {c.metadata.nbgrader["grade_id"] for c in source.cells if c.metadata.get("nbgrader", {}).get("grade")}
    tests = {t for t in tests if not t.endswith("-answer")}  # the written answers are graded by hand
    assert set(outcome.tests) == tests
    assert all(r["error"] is None and not r["refusals"] for r in outcome.tests.values())


def test_execute_answers_leaves_test_cells_scoring_zero_for_the_fresh_process():
    """Without GradeInFreshProcess after it, a test cell ExecuteAnswers skipped scores 0, never its points."""
    from nbgrader.utils import determine_grade

    from scara_course.course.grading import ExecuteAnswers

    test = cell("test", "a9-q1-tests", "assert True", points=3)
    out, _ = ExecuteAnswers().preprocess_cell(test, {}, 0)  # returns before any kernel is needed
    assert [o.output_type for o in out.outputs] == ["error"]
    assert "GradeInFreshProcess" in out.outputs[0].evalue
    assert determine_grade(out) == (0, 3)


def test_the_grading_process_plans_in_pure_python():
    """No numba in the grading process (importing it and loading its kernel cost 1.3 s of each): ``auto``
    runs the Python loop there, whose path tests/test_fast.py holds equal to the compiled kernel's, bit for bit."""
    source = new_notebook(
        cells=[
            cell("setup", "a9-setup", "import sys\n\nimport scara_course as sc"),
            cell(
                "test",
                "a9-q1-tests",
                "plan = sc.seed_obstacles().plan(alpha=1e-3)\n"
                "assert sys.modules.get('numba') is None and plan.backend == 'python', plan.backend\n"
                "print(plan.iterations, plan.path.tobytes().hex())",
            ),
        ]
    )
    outcome = _runner.run(_runner.build_job(source, source, timeout=30, max_output=10**6), extra_env=ENV)
    record = outcome.tests["a9-q1-tests"]
    assert record["error"] is None, record["error"]
    import scara_course as sc

    here = sc.seed_obstacles().plan(alpha=1e-3, backend="python")
    assert record["stdout"].split() == [str(here.iterations), here.path.tobytes().hex()]
