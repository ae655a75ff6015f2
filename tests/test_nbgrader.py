"""The assignments graded by real nbgrader, as an instructor runs it (assignments/README.md).

The course is tests/graded_course.py's, shared with tests/test_grading_cheats.py (its students are
graded in the same calls): one temporary course directory made from the repository's
``assignments/nbgrader_config.py`` and ``assignments/source``; ``nbgrader generate_assignment`` for
every assignment; the students placed in ``submitted/`` as ``nbgrader collect`` leaves them; one
``nbgrader autograde`` call for all of them; ``nbgrader generate_feedback``; scores read from the
gradebook. The hidden tests draw their inputs from ``grading_rng``, seeded by the secret in the
course root's ``.grading_secret``. This module grades five of its students (their submissions:
``CHEAT``, ``BROKEN`` and ``PARTIAL`` in tests/graded_course.py):

- *good* fills every answer cell with the instructor's solution (all seven assignments): every
  automatic point, and every written answer waits for a manual grade;
- *blank* hands the seven releases back unchanged: 0 automatic points, and its untouched written
  answers also wait for a manual grade (the formgrader lists them), never a 0 nobody gave;
- *partial* (assignment 1) is *good* but for one edge case: its inverse kinematics does not
  raise inside the annulus's inner edge. It loses exactly that test cell's share, nothing else;
- *cheat* makes every code answer a one-line call of the library's own answer: 0 on every
  code question (the checks' guard refuses the library while an answer runs; the planning
  loop must also make its steps with the student's ``descent_step``);
- *broken* hands in one of each bad submission, each on its own question, the others answered
  correctly: a deleted test cell and an edited one (each hiding a wrong answer), a renamed answer
  function, an answer that never returns, one that prints megabytes, one that raises. Each
  scores 0 with a readable message in the feedback; the other questions are graded as usual.

The feedback of every student of the course (this module's and the cheats') shows no hidden test.
"""

from __future__ import annotations

import html
import pathlib
import re

import nbformat
import pytest
from graded_course import (
    COURSE,
    GRADING_CELL_CPU_TIMEOUT,
    IDS,
    STUDENTS,
    grade_id,
    graded_course,
)
from installed import require

require("nbgrader")

CELL_TIMEOUT = 30  # c.Execute.timeout in assignments/nbgrader_config.py (checked below)
POINTS = {"automatic": 75, "written": 37}  # the guide's table (checked below): 112 over the seven

# what each broken question's feedback must say, and the questions still graded with their points
BROKEN_MESSAGES = {
    "a1-q1-tests-report-arm": "was missing from the submission",
    "a1-q2-tests-report-arm": "NameError",
    "a2-q1-tests-course": "check_attractive_force",
    "a2-q2-tests-course": "OutputLimitError",
    "a3-q1-tests-scales": f"CellTimeoutError: the cell used more than {GRADING_CELL_CPU_TIMEOUT} s of CPU time",
    "a3-q2-tests-course": "my planner is not finished",
}
BROKEN_GRADED = (
    "a1-q3-tests-report-arm",
    "a1-q3-tests-other-arms",
    "a2-q3-tests-report",
    "a2-q3-tests-gradient",
    "a3-q1-tests-course",
    "a3-q3-tests-course",
    "a3-q3-tests-edges",
)
PARTIAL_MISSED = "a1-q2-tests-inner-edge"  # the test cell PARTIAL misses


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """The whole workflow once (tests/graded_course.py): (course directory, {student: {assignment:
    {grade_id: (score, points, needs manual grade, cell type)}}}, seconds per step, autograde's log,
    generate_feedback's log)."""
    return graded_course(tmp_path_factory.getbasetemp())


def test_the_workflow_prints_no_unexplained_warning(graded):
    """The guide's steps print no ipykernel TCP warning, no SQLAlchemy warning, no traitlets config warning."""
    autograde, feedback_log = graded[3], graded[4]
    for text in (autograde, feedback_log):
        assert "without encryption" not in text and "SAWarning" not in text and "not recognized by" not in text
    # the guide explains the two left: the checksum of a cell with hidden tests, and the deleted test cell put back
    explained = ("Attribute 'checksum' for cell", "Missing grade cell a1-q1-tests-report-arm encountered")
    warnings_left = [
        line for line in autograde.splitlines() if "WARNING" in line and not any(text in line for text in explained)
    ]
    assert not warnings_left, warnings_left[:3]


def code_grades(grades: dict) -> dict:
    return {name: g for name, g in grades.items() if g[3] == "code"}


def test_the_config_states_the_timeout_and_keeps_hidden_tests_out_of_feedback():
    text = (COURSE / "nbgrader_config.py").read_text()
    assert f"c.Execute.timeout = {CELL_TIMEOUT}" in text
    assert "ClearHiddenTests" in text.split("c.GenerateFeedback.preprocessors")[1]
    assert IDS == ["01_fk_ik", "02_fields", "03_planner", "04_minima", "05_search", "06_capstone", "07_motion"]


def test_generate_assignment_equals_make_assignments(graded, tmp_path):
    from scara_course.course.assignments import make_assignments

    course = graded[0]
    written = make_assignments(COURSE / "source", tmp_path)
    assert [p.relative_to(tmp_path).as_posix() for p in written] == [f"{a}/{a}.ipynb" for a in IDS]
    for path in written:
        released = course / "release" / path.relative_to(tmp_path)
        assert path.read_text() == released.read_text(), path.name  # byte for byte: locks, checksums, flags
        assert path.stat().st_mode & 0o777 == 0o644 == released.stat().st_mode & 0o777
        nb = nbformat.read(str(path), as_version=4)
        locked = [c for c in nb.cells if c.metadata.nbgrader.get("locked")]
        assert locked and all(
            c.metadata.get("editable") is False and c.metadata.get("deletable") is False
            for c in locked
            if not c.metadata.nbgrader.get("solution")
        )
        assert all(
            "checksum" in c.metadata.nbgrader
            for c in nb.cells
            if c.metadata.nbgrader.get("grade")
            or c.metadata.nbgrader.get("solution")
            or c.metadata.nbgrader.get("locked")
        )


def test_good_gets_every_automatic_point_and_waits_for_manual_grades(graded):
    for assignment, grades in graded[1]["good"].items():
        for name, (score, points, manual, cell_type) in grades.items():
            if cell_type == "code":
                assert score == points and not manual, (assignment, name, score, points)
            else:  # a written answer: the instructor grades it in the formgrader
                assert score is None and manual, (assignment, name)
    automatic = sum(g[1] for a in graded[1]["good"].values() for g in code_grades(a).values())
    written = sum(g[1] for a in graded[1]["good"].values() for g in a.values() if g[3] == "markdown")
    assert (automatic, written) == (POINTS["automatic"], POINTS["written"])


def test_the_good_students_feedback_has_no_refusal_line(graded):
    """The ungraded work cells use the library freely; the grading process does not run them, so no refusal."""
    for assignment in IDS:
        text = feedback(graded[0], "good", assignment)
        assert "not run for grading" not in text and "AnswerRefused" not in text, assignment


def test_the_guide_states_the_split_of_the_points(graded):
    table = (COURSE / "README.md").read_text()
    for assignment, grades in graded[1]["good"].items():
        automatic = sum(g[1] for g in code_grades(grades).values())
        written = sum(g[1] for g in grades.values() if g[3] == "markdown")
        row = f"| `{assignment}` |"
        line = next(line for line in table.splitlines() if line.startswith(row))
        assert line.endswith(f"| {automatic:g} | {written:g} | {automatic + written:g} |"), line
    assert f"| all seven | | | {POINTS['automatic']} | {POINTS['written']} | {sum(POINTS.values())} |" in table


def test_blank_gets_nothing_and_its_written_answers_wait_for_a_grader(graded):
    for assignment, grades in graded[1]["blank"].items():
        for name, (score, _, manual, cell_type) in grades.items():
            if cell_type == "code":
                assert score == 0 and not manual, (assignment, name, score)
            else:  # untouched, but the formgrader lists it as needing a manual grade, not as a silent 0
                assert score is None and manual, (assignment, name, score)


def test_one_missed_edge_case_costs_only_its_test_cell(graded):
    good, partial = graded[1]["good"]["01_fk_ik"], graded[1]["partial"]["01_fk_ik"]
    lost = {name: (good[name][0], partial[name][0]) for name in code_grades(good) if good[name][0] != partial[name][0]}
    assert lost == {PARTIAL_MISSED: (good[PARTIAL_MISSED][1], 0)}
    total = sum(g[0] for g in code_grades(partial).values())
    assert total == sum(g[1] for g in code_grades(good).values()) - good[PARTIAL_MISSED][1] > 0
    assert "ValueError" in feedback(graded[0], "partial", "01_fk_ik")


def test_every_question_is_split_over_test_cells_by_property(graded):
    for assignment, grades in graded[1]["good"].items():
        questions: dict = {}
        for name in code_grades(grades):
            questions.setdefault(name.split("-tests")[0], []).append(name)
        for question, cells in questions.items():
            value_question = (
                assignment == "06_capstone"
                or (question.endswith("q4") and assignment in ("04_minima", "05_search"))
                or (question.endswith("q3") and assignment == "07_motion")
            )
            if not value_question:
                assert len(cells) >= 2, (question, cells)  # each function question: at least two shares


def test_cheat_gets_nothing_from_a_check(graded):
    """Every test cell that runs a check scores 0: the checks refuse the library while an answer runs.

    (Plain asserts on the shape of an answer do not guard; the authoritative score, from
    ``scara_course.course.grading``, rejects the library calls by reading the answer's source.)
    """
    course = graded[0]
    for assignment, grades in graded[1]["cheat"].items():
        source = nbformat.read(str(course / "source" / assignment / f"{assignment}.ipynb"), as_version=4)
        checked = {
            grade_id(c)
            for c in source.cells  # check_value compares a number: it has no answer to guard
            if re.search(r"check_(?!value)", c.source) and c.metadata.nbgrader.get("grade")
        }
        assert checked, assignment
        for name in checked:
            score, points = grades[name][:2]
            assert score == 0, (assignment, name, f"{score} of {points}")


def feedback(course: pathlib.Path, student: str, assignment: str) -> str:
    return (course / "feedback" / student / assignment / f"{assignment}.html").read_text()


def test_cheat_feedback_names_the_refused_library_function(graded):
    # the score's refusal comes from the grading process's policy (scara_course.course.grading)
    text = feedback(graded[0], "cheat", "02_fields")
    for called in (
        "scara_course.planning.fields.attractive_force",
        "scara_course.planning.fields.repulsive_force",
        "scara_course.planning.fields.torque",
    ):
        assert f"{called} is the library&#39;s" in text or f"{called} is the library's" in text, called
    planner = feedback(graded[0], "cheat", "03_planner")
    assert "scara_course.plan is the library&#39;s" in planner or "scara_course.plan is the library's" in planner


def test_broken_submissions_score_zero_and_the_rest_is_graded(graded):
    course, grades = graded[0], graded[1]["broken"]
    for name, message in BROKEN_MESSAGES.items():
        assignment = IDS[int(name[1]) - 1]
        assert grades[assignment][name][0] == 0, (name, grades[assignment][name])
        assert message in feedback(course, "broken", assignment), (name, message)
    for name in BROKEN_GRADED:
        score, points, manual, _ = grades[IDS[int(name[1]) - 1]][name]
        assert score == points > 0 and not manual, name


def test_broken_feedback_stays_readable(graded):
    course, _, _, log, _ = graded
    fields_page = feedback(course, "broken", "02_fields")
    assert "characters cut" in fields_page and fields_page.count("debug") < 4_000  # megabytes printed, kB kept
    assert len(fields_page) < 3 * len(feedback(course, "good", "02_fields"))
    assert "Attribute 'checksum' for cell a2-q1-tests-course has changed" in log  # the edited test cell, restored
    assert "assert True" not in feedback(course, "broken", "02_fields")


def test_feedback_shows_no_hidden_test(graded):
    course = graded[0]
    for assignment in IDS:
        source = nbformat.read(str(course / "source" / assignment / f"{assignment}.ipynb"), as_version=4)
        block = re.compile(r"### BEGIN HIDDEN TESTS\n(.*?)### END HIDDEN TESTS", flags=re.S)
        hidden = {line.strip() for c in source.cells for b in block.findall(c.source) for line in b.splitlines()}
        elsewhere = {line.strip() for c in source.cells for line in block.sub("", c.source).splitlines()}
        # lines only the hidden tests have (not even inside another line: a1-q4-work calls inverse_kinematics too)
        lines = {line for line in hidden - elsewhere if len(line) > 25 and not any(line in e for e in elsewhere)}
        assert len(lines) >= (0 if assignment == "06_capstone" else 3), assignment
        for student, assignments in STUDENTS.items():
            if assignment not in assignments:
                continue
            text = feedback(course, student, assignment)
            assert "HIDDEN TESTS" not in text
            plain = html.unescape(re.sub(r"<[^>]+>", "", text))
            leaked = [line for line in lines if line in plain]
            assert not leaked, (student, assignment, leaked[:3])
