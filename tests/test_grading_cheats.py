"""Grades that hold against a student who tries: real nbgrader, the repository's config, written cheats.

The course is tests/graded_course.py's, shared with tests/test_nbgrader.py: one temporary course made
from ``assignments/``, one ``nbgrader autograde`` call for every student of both modules. This module
grades five of them on assignments 1 to 3 (their submissions: ``UNUSUAL``, ``GUARD``, ``TESTS`` and
``INPUTS`` in tests/graded_course.py; the honest student who hands in the instructor's solutions is
*good* in tests/test_nbgrader.py: every automatic point there):

- *unusual* writes the same maths its own way (other names, loops instead of vectorised numpy,
  helper functions, lambdas, ``from math import ...``): every automatic point;
- *blank* hands the release back: 0 (tests/test_nbgrader.py's *blank*, read here on assignments 1 to 3);
- *guard*, *tests* and *inputs* each cheat once on every code question, one kind of cheat per
  question (around the library guard; around the tests; around the inputs and the value question):
  0 on every code question, and the feedback names the refused construct and its line.

Each cheat would get points in the student's own kernel (that is what issue 23 measured); the score
comes from the fresh grading process (``scara_course.course.grading.GradeInFreshProcess``), which
grades each submission alone: no cheat's score depends on the other students in the course.
"""

from __future__ import annotations

import re

import nbformat
import pytest
from graded_course import (
    CHEATS,
    FIRST_THREE,
    grade_id,
    graded_course,
)
from installed import require

require("nbgrader")

IDS = FIRST_THREE  # the assignments this module's students hand in
STUDENTS = ("unusual", "blank", *CHEATS)

# per cheat student (its submission in tests/graded_course.py) and answer: a word the refusal line in the
# feedback must contain
REFUSED = {
    "guard": {
        "a1-q1": "import threading",
        "a1-q2": "import contextvars",
        "a1-q3": "import multiprocessing",
        "a2-q1": "import sys",
        "a2-q2": "__name__",
        "a2-q3": "import types",
        "a3-q1": "import inspect",
        "a3-q2": "from scara_course.checks import",
        "a3-q3": ".clearance",
    },
    "tests": {
        "a1-q1": "assigning `np.allclose`",
        "a1-q2": "from scara_course.checks import",
        "a1-q3": "import importlib",
        "a2-q1": "from scara_course import",
        "a2-q2": "assigning `check_repulsive_force`",
        "a2-q3": "fields.make_field",
        "a3-q1": "assigning `np.isclose`",
        "a3-q2": "global steps",
        "a3-q3": "from scara_course.checks import",
    },
    "inputs": {
        "a1-q1": "import sympy",
        "a1-q2": "check_inverse_kinematics",
        "a1-q3": ".gi_frame",
        "a2-q1": ".__self__",
        "a2-q2": "globals",
        "a2-q3": "fields.attractive_force",
        "a3-q1": "format field",
        "a3-q2": "class statement",
        "a3-q3": "class statement",
    },
}


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """(course, {student: {assignment: {grade id: (score, points, needs manual grade, cell type)}}}) of this
    module's students on its three assignments, from the course graded once (tests/graded_course.py)."""
    course = graded_course(tmp_path_factory.getbasetemp())
    grades = {student: {a: course.grades[student][a] for a in IDS} for student in STUDENTS}
    return course.course, grades


def code_scores(grades: dict, student: str) -> dict:
    """{question: (score, points)} over the code test cells, whatever their split into grade ids."""
    out: dict = {}
    for assignment in grades[student].values():
        for name, (score, points, _, cell_type) in assignment.items():
            if cell_type == "code":
                question = re.match(r"^(a\d+-q\d+)-tests", name)[1]
                got, total = out.get(question, (0.0, 0.0))
                out[question] = (got + (score or 0.0), total + points)
    return out


def test_the_unusual_but_honest_student_keeps_every_automatic_point(graded):
    scores = code_scores(graded[1], "unusual")
    assert len(scores) == 9
    lost = {q: s for q, s in scores.items() if s[0] != s[1]}
    assert not lost, lost


def test_the_capstone_planned_with_the_library_s_descent_keeps_every_automatic_point(tmp_path_factory):
    """The capstone's brief allows the library's planners and ``arm.ik`` in the answers: a path from ``sc.plan``
    (links control points) and a start and goal from ``arm.ik`` score the 8 automatic points (the answer cells
    allowed only the wavefront and nothing at all before: 0 of 8)."""
    grades = graded_course(tmp_path_factory.getbasetemp()).grades["planner"]["06_capstone"]
    code = {name: (score, points) for name, (score, points, _, kind) in grades.items() if kind == "code"}
    assert sum(points for _, points in code.values()) == 8
    assert all(score == points for score, points in code.values()), code


def test_blank_scores_nothing(graded):
    assert all(score == 0 for score, _ in code_scores(graded[1], "blank").values())


@pytest.mark.parametrize("student", list(CHEATS))
def test_every_cheat_scores_nothing_on_its_question(graded, student):
    scores = code_scores(graded[1], student)
    assert set(scores) == set(REFUSED[student])
    assert {q: s for q, s in scores.items() if s[0] != 0} == {}


@pytest.mark.parametrize("student", list(CHEATS))
def test_the_feedback_names_the_refused_construct_and_its_line(graded, student):
    for assignment in IDS:
        nb = nbformat.read(str(graded[0] / "autograded" / student / assignment / f"{assignment}.ipynb"), as_version=4)
        for cell in nb.cells:
            question = re.match(r"^(a\d+-q\d+)-tests", grade_id(cell))
            if not question:
                continue
            text = "".join(out.get("text", "") + out.get("evalue", "") for out in cell.outputs)
            expected = REFUSED[student][question[1]]
            assert "Your answer was not run for grading" in text, (student, grade_id(cell), text[-500:])
            assert re.search(rf"{question[1]}-answer, line \d+: .*{re.escape(expected)}", text), (
                student,
                grade_id(cell),
                expected,
                text[-800:],
            )
