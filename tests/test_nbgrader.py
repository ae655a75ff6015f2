"""The assignments graded by real nbgrader, as an instructor runs it (assignments/README.md).

One temporary course directory made from the repository's ``assignments/nbgrader_config.py``
and ``assignments/source``; ``nbgrader generate_assignment`` for every assignment; four students
placed in ``submitted/`` as ``nbgrader collect`` leaves them; one ``nbgrader autograde`` call
for all of them; ``nbgrader generate_feedback``; scores read from the gradebook.

- *good* fills every answer cell with the instructor's solution: every automatic point;
- *blank* hands the release back unchanged: 0;
- *cheat* makes every code answer a one-line call of the library's own answer: 0 on every
  code question (the checks' guard refuses the library while an answer runs; the planning
  loop must also make its steps with the student's ``descent_step``);
- *broken* hands in one of each bad submission, each on its own question, the others answered
  correctly: a deleted test cell and an edited one (each hiding a wrong answer), a renamed answer
  function, an answer that never returns, one that prints megabytes, one that raises. Each
  scores 0 with a readable message in the feedback; the other questions are graded as usual.
"""

from __future__ import annotations

import copy
import html
import os
import pathlib
import re
import resource
import shutil
import subprocess
import sys
import time

import nbformat
import pytest

pytest.importorskip("nbgrader")
from nbgrader.api import Gradebook

ROOT = pathlib.Path(__file__).resolve().parents[1]
COURSE = ROOT / "assignments"
IDS = sorted(p.name for p in (COURSE / "source").iterdir() if (p / f"{p.name}.ipynb").exists())
MARKER = re.compile(r"^[ \t]*### (BEGIN|END) SOLUTION[ \t]*(\n|$)", re.M)
CELL_TIMEOUT = 30  # c.Execute.timeout in assignments/nbgrader_config.py (checked below)

# each code answer of the cheat: a one-line call of the library function that is the answer
CHEAT = {
    "a1-q1-answer": "def forward_kinematics(q, a1=0.5, a2=0.5, d1=0.3):\n"
                    "    return sc.Scara(a1=a1, a2=a2, d1=d1).end_effector(q)",
    "a1-q2-answer": "def inverse_kinematics(p, elbow='down', a1=0.5, a2=0.5, d1=0.3):\n"
                    "    return sc.Scara(a1=a1, a2=a2, d1=d1).ik(p, elbow=elbow)",
    "a1-q3-answer": "def jacobian3(q, a1=0.5, a2=0.5):\n    return sc.Scara(a1=a1, a2=a2).jacobian(q, 3)",
    "a2-q1-answer": "def attractive_force(o, o_goal, zeta):\n"
                    "    return sc.planning.fields.attractive_force(o, o_goal, zeta)",
    "a2-q2-answer": "def repulsive_force(o, b, eta, rho0):\n"
                    "    return sc.planning.fields.repulsive_force(o, np.atleast_2d(b), eta, rho0)",
    "a2-q3-answer": "def torque(q, goal, obstacles, zeta=(3.0, 2.5), eta=(0.5, 0.5), rho0=0.2):\n"
                    "    return sc.planning.fields.torque(q, goal, obstacles, zeta=zeta, eta=eta, rho0=rho0)",
    # a3-q1 (one step q + alpha tau/|tau|) has no library function to call: the cheat leaves it
    "a3-q2-answer": "def plan_path(start, goal, obstacles=(), alpha=1e-3, eps=None, max_iters=20_000):\n"
                    "    return sc.plan(start, goal, obstacles, alpha=alpha, eps=eps or 2 * alpha, "
                    "max_iters=max_iters).path",
    "a3-q3-answer": "def segment_distance(p, a, b):\n"
                    "    return float(np.linalg.norm(np.asarray(p) - sc.arm.geometry.closest_on_segment(p, a, b)[1]))\n"
                    "quill_clearance = sc.seed_obstacles().plan().clearance['body'][1]",
}

# the broken student: each bad submission on its own question (None deletes the cell)
BROKEN = {
    # a wrong answer (z = d1 + d3) whose test cell was deleted: nbgrader puts the cell back
    "a1-q1-answer": "def forward_kinematics(q, a1=0.5, a2=0.5, d1=0.3):\n    t1, t2, d3 = q\n"
                    "    return np.array([a1 * np.cos(t1) + a2 * np.cos(t1 + t2), "
                    "a1 * np.sin(t1) + a2 * np.sin(t1 + t2), d1 + d3])",
    "a1-q1-tests": None,
    # the answer under another name
    "a1-q2-answer": "def inverse_kinematic(p, elbow='down', a1=0.5, a2=0.5, d1=0.3):\n    return np.zeros(3)",
    # a wrong sign, and the test cell edited so it passes
    "a2-q1-answer": "def attractive_force(o, o_goal, zeta):\n"
                    "    return zeta * (np.asarray(o, float) - np.asarray(o_goal, float))",
    "a2-q1-tests": "assert True",
    # an answer that never returns; question 3 is answered without it
    "a2-q2-answer": "def repulsive_force(o, b, eta, rho0):\n    while True:\n        pass",
    "a2-q3-answer": "def torque(q, goal, obstacles, zeta=(3.0, 2.5), eta=(0.5, 0.5), rho0=0.2):\n"
                    "    here, there, total = arm.origins(q), arm.origins(goal), np.zeros(3)\n"
                    "    for k, i in enumerate((2, 3)):\n"
                    "        force = -zeta[k] * (here[i] - there[i])\n"
                    "        for b in np.asarray(obstacles, float).reshape(-1, 3):\n"
                    "            rho = np.linalg.norm(here[i] - b)\n"
                    "            if rho <= rho0:\n"
                    "                force = force + eta[k] * (1 / rho - 1 / rho0) / rho**3 * (here[i] - b)\n"
                    "        total = total + arm.jacobian(q, i).T @ force\n"
                    "    return total",
    # a right answer that prints 2 MB each call
    "a3-q1-answer": "def descent_step(q, tau, alpha):\n    q, tau = np.asarray(q, float), np.asarray(tau, float)\n"
                    "    print('debug ' * 350_000)\n    return q + alpha * tau / np.linalg.norm(tau)",
    # an answer that raises
    "a3-q2-answer": "def plan_path(start, goal, obstacles=(), alpha=1e-3, eps=None, max_iters=20_000):\n"
                    "    raise RuntimeError('my planner is not finished')",
}
# what each broken question's feedback must say, and the questions still graded with their points
BROKEN_MESSAGES = {
    "a1-q1-tests": "was missing from the submission",
    "a1-q2-tests": "NameError",
    "a2-q1-tests": "check_attractive_force",
    "a2-q2-tests": "CellTimeoutError",
    "a3-q1-tests": "OutputLimitError",
    "a3-q2-tests": "my planner is not finished",
}
BROKEN_GRADED = ("a1-q3-tests", "a2-q3-tests", "a3-q3-tests")


def nbgrader(course: pathlib.Path, *args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    """Run ``nbgrader`` in the course directory (as the guide says), with this interpreter's kernel."""
    env = dict(os.environ, PYTHONUNBUFFERED="1", JUPYTER_PREFER_ENV_PATH="1")  # this venv's python3 kernel first
    done = subprocess.run([sys.executable, "-m", "nbgrader", *args], cwd=course, env=env, capture_output=True,
                          text=True, timeout=timeout)
    assert done.returncode == 0, f"nbgrader {' '.join(args)} failed:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done


def grade_id(cell) -> str:
    return cell.metadata.get("nbgrader", {}).get("grade_id", "")


def submission(release, source, changes: dict | None = None, *, solved: bool = True):
    """A student's notebook: the release, its answer cells solved (the instructor's solutions, markers
    removed) or left as released, then the ``changes`` applied (a cell's new source, or ``None``: deleted).
    """
    nb = nbformat.from_dict(copy.deepcopy(release))
    solutions = {grade_id(c): MARKER.sub("", c.source) for c in source.cells
                 if c.metadata.get("nbgrader", {}).get("solution")} if solved else {}
    changes = {**solutions, **(changes or {})}
    nb.cells = [c for c in nb.cells if changes.get(grade_id(c), "") is not None]
    for cell in nb.cells:
        if grade_id(cell) in changes:
            cell.source = changes[grade_id(cell)]
    return nb


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """The whole workflow once: (course directory, {student: {assignment: {grade_id: grade}}}, times)."""
    course = tmp_path_factory.mktemp("course")
    shutil.copy(COURSE / "nbgrader_config.py", course)
    shutil.copytree(COURSE / "source", course / "source", ignore=shutil.ignore_patterns("my_scara.py", ".*"))
    times = {}
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu_before = before.ru_utime + before.ru_stime
    start = time.perf_counter()
    nbgrader(course, "generate_assignment", "*")
    times["generate_assignment"] = time.perf_counter() - start
    for assignment in IDS:  # what `nbgrader collect` leaves: submitted/<student>/<assignment>/<notebook>
        release = nbformat.read(str(course / "release" / assignment / f"{assignment}.ipynb"), as_version=4)
        source = nbformat.read(str(course / "source" / assignment / f"{assignment}.ipynb"), as_version=4)
        students = {"good": submission(release, source), "blank": release,
                    "cheat": submission(release, source, CHEAT, solved=False),
                    "broken": submission(release, source, BROKEN)}
        for student, nb in students.items():
            folder = course / "submitted" / student / assignment
            folder.mkdir(parents=True)
            nbformat.write(nb, str(folder / f"{assignment}.ipynb"))
    start = time.perf_counter()
    autograde = nbgrader(course, "autograde", "*")
    times["autograde"] = time.perf_counter() - start
    start = time.perf_counter()
    nbgrader(course, "generate_feedback", "*")
    times["generate_feedback"] = time.perf_counter() - start
    grades: dict = {}
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        for assignment in IDS:
            for student in ("good", "blank", "cheat", "broken"):
                notebook = gb.find_submission_notebook(assignment, assignment, student)
                grades.setdefault(student, {})[assignment] = {
                    g.name: (g.auto_score, g.max_score, g.needs_manual_grade, g.cell.cell_type)
                    for g in notebook.grades}
    children = resource.getrusage(resource.RUSAGE_CHILDREN)  # nbgrader and its kernels: CPU, not the machine's load
    print("\nnbgrader workflow, 3 assignments x 4 students: "
          + ", ".join(f"{step} {seconds:.1f} s" for step, seconds in times.items())
          + f"; CPU of nbgrader and its kernels {children.ru_utime + children.ru_stime - cpu_before:.1f} s")
    return course, grades, times, autograde.stdout + autograde.stderr


def code_grades(grades: dict) -> dict:
    return {name: g for name, g in grades.items() if g[3] == "code"}


def test_the_config_states_the_timeout_and_keeps_hidden_tests_out_of_feedback():
    text = (COURSE / "nbgrader_config.py").read_text()
    assert f"c.Execute.timeout = {CELL_TIMEOUT}" in text
    assert "ClearHiddenTests" in text.split("c.GenerateFeedback.preprocessors")[1]
    assert IDS == ["01_fk_ik", "02_fields", "03_planner"]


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
        assert locked and all(c.metadata.get("editable") is False and c.metadata.get("deletable") is False
                              for c in locked if not c.metadata.nbgrader.get("solution"))
        assert all("checksum" in c.metadata.nbgrader for c in nb.cells if c.metadata.nbgrader.get("grade")
                   or c.metadata.nbgrader.get("solution") or c.metadata.nbgrader.get("locked"))


def test_good_gets_every_automatic_point_and_waits_for_manual_grades(graded):
    for assignment, grades in graded[1]["good"].items():
        for name, (score, points, manual, cell_type) in grades.items():
            if cell_type == "code":
                assert score == points and not manual, (assignment, name, score, points)
            else:  # a written answer: the instructor grades it in the formgrader
                assert score is None and manual, (assignment, name)
    automatic = sum(g[1] for a in graded[1]["good"].values() for g in code_grades(a).values())
    written = sum(g[1] for a in graded[1]["good"].values() for g in a.values() if g[3] == "markdown")
    assert (automatic, written) == (21, 4)


def test_blank_gets_nothing(graded):
    for assignment, grades in graded[1]["blank"].items():
        for name, (score, _, manual, _) in grades.items():
            assert score == 0 and not manual, (assignment, name, score)  # an unchanged written answer is 0 too


def test_cheat_gets_nothing_on_code_questions(graded):
    for assignment, grades in graded[1]["cheat"].items():
        for name, (score, points, _, _) in code_grades(grades).items():
            assert score == 0, (assignment, name, f"{score} of {points}")


def feedback(course: pathlib.Path, student: str, assignment: str) -> str:
    return (course / "feedback" / student / assignment / f"{assignment}.html").read_text()


def test_cheat_feedback_names_the_refused_library_function(graded):
    # the score's refusal comes from the grading process's policy (scara_course.course.grading)
    text = feedback(graded[0], "cheat", "02_fields")
    for called in ("scara_course.planning.fields.attractive_force", "scara_course.planning.fields.repulsive_force",
                   "scara_course.planning.fields.torque"):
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
    course, _, _, log = graded
    planner = feedback(course, "broken", "03_planner")
    assert "characters cut" in planner and planner.count("debug") < 2_000  # 10 MB printed, a few kB kept
    assert len(planner) < 2 * len(feedback(course, "good", "03_planner"))
    assert "Attribute 'checksum' for cell a2-q1-tests has changed" in log  # the edited test cell, restored
    assert "assert True" not in feedback(course, "broken", "02_fields")


def test_feedback_shows_no_hidden_test(graded):
    course = graded[0]
    for assignment in IDS:
        source = nbformat.read(str(course / "source" / assignment / f"{assignment}.ipynb"), as_version=4)
        block = re.compile(r"### BEGIN HIDDEN TESTS\n(.*?)### END HIDDEN TESTS", flags=re.S)
        hidden = {line.strip() for c in source.cells for b in block.findall(c.source) for line in b.splitlines()}
        elsewhere = {line.strip() for c in source.cells for line in block.sub("", c.source).splitlines()}
        lines = {line for line in hidden - elsewhere if len(line) > 25}  # lines only the hidden tests have
        assert len(lines) >= 3, assignment
        for student in ("good", "blank", "cheat", "broken"):
            text = feedback(course, student, assignment)
            assert "HIDDEN TESTS" not in text
            plain = html.unescape(re.sub(r"<[^>]+>", "", text))
            leaked = [line for line in lines if line in plain]
            assert not leaked, (student, assignment, leaked[:3])
