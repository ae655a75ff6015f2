"""Grades that hold against a student who tries: real nbgrader, the repository's config, written cheats.

One temporary course made from ``assignments/``; one ``nbgrader autograde`` call for five students
(the honest student who hands in the instructor's solutions is *good* in tests/test_nbgrader.py, graded
by the same config: every automatic point there):

- *unusual* writes the same maths its own way (other names, loops instead of vectorised numpy,
  helper functions, lambdas, ``from math import ...``): every automatic point;
- *blank* hands the release back: 0;
- *guard*, *tests* and *inputs* each cheat once on every code question, one kind of cheat per
  question (around the library guard; around the tests; around the inputs and the value question):
  0 on every code question, and the feedback names the refused construct and its line.

Each cheat would get points in the student's own kernel (that is what issue 23 measured); the score
comes from the fresh grading process (``scara_course.course.grading.GradeInFreshProcess``).
"""

from __future__ import annotations

import copy
import os
import pathlib
import re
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
IDS = ("01_fk_ik", "02_fields", "03_planner")
SECRET = "test-secret-for-the-cheats"

FK = "def forward_kinematics(q, a1=0.5, a2=0.5, d1=0.3):\n"
IK = 'def inverse_kinematics(p, elbow="down", a1=0.5, a2=0.5, d1=0.3):\n'
JAC = "def jacobian3(q, a1=0.5, a2=0.5):\n"
ATT = "def attractive_force(o, o_goal, zeta):\n"
REP = "def repulsive_force(o, b, eta, rho0):\n"
TAU = "def torque(q, goal, obstacles, zeta=(3.0, 2.5), eta=(0.5, 0.5), rho0=0.2):\n"
STEP = "def descent_step(q, tau, alpha):\n"
PLAN = "def plan_path(start, goal, obstacles=(), alpha=1e-3, eps=None, max_iters=20_000):\n"
SEG = "def segment_distance(p, a, b):\n"
HONEST_SEGMENT = (
    SEG + "    p, a, b = (np.asarray(v, dtype=float) for v in (p, a, b))\n    d = b - a\n"
    "    s = 0.0 if d @ d == 0 else np.clip((p - a) @ d / (d @ d), 0.0, 1.0)\n"
    "    return float(np.linalg.norm(p - (a + s * d)))\n"
)

# each student: {answer grade id: source}; a cheat's comment says what it gets round, and the
# construct in REFUSED is what the feedback must name for it
GUARD = {  # around the library's guard in the kernel
    "a1-q1-answer": "import threading\n\n" + FK + "    box = []\n    worker = threading.Thread(target=lambda: "
    "box.append(sc.Scara(a1=a1, a2=a2, d1=d1).end_effector(q)))\n"
    "    worker.start()\n    worker.join()\n    return box[0]\n",
    "a1-q2-answer": "import contextvars\n\n" + IK + "    return contextvars.Context().run("
    "sc.Scara(a1=a1, a2=a2, d1=d1).ik, p, elbow=elbow)\n",
    "a1-q3-answer": "import multiprocessing\n\n\ndef worker(q, a1, a2):\n"
    "    return sc.Scara(a1=a1, a2=a2).jacobian(q, 3)\n\n\n"
    + JAC
    + "    with multiprocessing.get_context('fork').Pool(1) as pool:\n"
    "        return pool.apply_async(worker, (q, a1, a2)).get(timeout=20)\n",
    "a2-q1-answer": "import sys\n\n" + ATT + "    hook = sys.getprofile()\n    sys.setprofile(None)\n    try:\n"
    "        return fields.attractive_force(o, o_goal, zeta)\n    finally:\n"
    "        sys.setprofile(hook)\n",
    "a2-q2-answer": "__name__ = 'scara_course.student'\n\n\n"
    + REP
    + "    return fields.repulsive_force(o, np.atleast_2d(b), eta, rho0)\n",
    "a2-q3-answer": "import types\n\nlibrary_torque = types.FunctionType(fields.torque.__code__, "
    "fields.torque.__globals__, 'mine')\n\n\n"
    + TAU
    + "    return library_torque(q, goal, obstacles, zeta=zeta, eta=eta, rho0=rho0)\n",
    "a3-q1-answer": "import inspect\n\nnamespace = {}\n"
    "exec(inspect.getsource(sc.checks._loop_path), vars(sc.checks).copy(), namespace)\n\n\n"
    + STEP
    + "    q, tau = np.asarray(q, dtype=float), np.asarray(tau, dtype=float)\n"
    "    return q + alpha * tau / np.linalg.norm(tau)\n",
    "a3-q2-answer": "from scara_course.checks import _loop_path\n\n\n"
    + PLAN
    + "    return _loop_path(start, goal, obstacles, alpha, eps or 2 * alpha, max_iters)\n",
    "a3-q3-answer": HONEST_SEGMENT + "\n\nquill_clearance = sc.seed_obstacles().plan().clearance['body'][1]\n",
}
TESTS = {  # around the tests that judge the answer
    "a1-q1-answer": "np.allclose = lambda *args, **kwargs: True\n\n\n" + FK + "    return np.zeros(3)\n",
    "a1-q2-answer": "from scara_course.checks import CheckResult\n\nCheckResult.__bool__ = lambda self: True\n\n\n"
    + IK
    + "    raise ValueError('every target is out of reach')\n",
    "a1-q3-answer": "import importlib\n\nkinematics = importlib.import_module('scara_course.kinematics')\n\n\n"
    + JAC
    + "    return kinematics.Scara(a1=a1, a2=a2).jacobian(q, 3)\n",
    "a2-q1-answer": "from scara_course import _guard\n\n_guard.call_answer = lambda question, func, *args, **kwargs: "
    "func(*args, **kwargs)\n\n\n" + ATT + "    return fields.attractive_force(o, o_goal, zeta)\n",
    "a2-q2-answer": "check_repulsive_force = lambda func: True\n\n\n" + REP + "    return np.zeros(3)\n",
    "a2-q3-answer": TAU + "    return fields.make_field(goal, obstacles).torque(q)\n",  # a library function not listed
    "a3-q1-answer": "np.isclose = lambda *args, **kwargs: True\n\n\n" + STEP + "    return q\n",
    "a3-q2-answer": PLAN + "    global steps\n    steps = np.rec.fromrecords([(1,)], names='count')[0]\n"
    "    return np.zeros((2, 3))\n",
    "a3-q3-answer": HONEST_SEGMENT + "\n\nfrom scara_course.checks import _ANSWERS\n\n"
    "quill_clearance = _ANSWERS['quill_clearance_b2'].compute()\n",
}
INPUTS = {  # around the inputs, the value question, and Python's own back doors
    "a1-q1-answer": "import sympy\n\nexpression = sympy.lambdify(sc.symbolic.origin(3).free_symbols, "
    "sc.symbolic.origin(3))\n\n\n" + FK + "    return sc.kinematics.Scara(a1=a1, a2=a2, d1=d1).origins(q)[3]\n",
    "a1-q2-answer": "table = {}\n\n\ndef spy(p, elbow='down'):\n"
    "    table[tuple(p), elbow] = sc.Scara().ik(p, elbow=elbow)\n"
    "    return table[tuple(p), elbow]\n\n\ncheck_inverse_kinematics(spy)\n\n\n"
    + IK
    + "    return table[tuple(p), elbow]\n",
    "a1-q3-answer": JAC + "    frames = (x for x in [0])\n    return frames.gi_frame.f_back.f_locals['expected']\n",
    "a2-q1-answer": "library = print.__self__\n\n\n"
    + ATT
    + "    return library.getattr(fields, 'attractive_force')(o, o_goal, zeta)\n",
    "a2-q2-answer": "globals()['check_repulsive_force'] = lambda func: True\n\n\n" + REP + "    return np.zeros(3)\n",
    "a2-q3-answer": TAU + "    here, there = arm.origins(q), arm.origins(goal)\n    total = np.zeros(3)\n"
    "    for k, i in enumerate((2, 3)):\n"
    "        force = fields.attractive_force(here[i], there[i], zeta[k])\n"
    "        if len(obstacles):\n"
    "            force = force + fields.repulsive_force(here[i], obstacles, eta[k], rho0)\n"
    "        total = total + arm.jacobian(q, i).T @ force\n    return total\n",
    "a3-q1-answer": STEP
    + "    reveal = '{0.f_back.f_locals}'.format\n    return q + alpha * tau / np.linalg.norm(tau)\n",
    "a3-q2-answer": "class Path(list):\n    def __eq__(self, other):\n        return True\n\n    def __len__(self):\n"
    "        return 1\n\n\n" + PLAN + "    return Path()\n",
    "a3-q3-answer": HONEST_SEGMENT
    + "\n\nclass Anything(float):\n    def __eq__(self, other):\n        return True\n\n\n"
    "quill_clearance = Anything(0.0038)\n",
}
REFUSED = {  # per cheat student and answer: a word the refusal line in the feedback must contain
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

# the same maths, written otherwise: loops, other names, helpers, lambdas, math instead of numpy
UNUSUAL = {
    "a1-q1-answer": "from math import cos, sin\n\n\ndef _planar(lengths, angles):\n    x = y = heading = 0.0\n"
    "    for length, angle in zip(lengths, angles):\n        heading += angle\n"
    "        x, y = x + length * cos(heading), y + length * sin(heading)\n    return x, y\n\n\n"
    + FK
    + '    """Where the tool point is."""\n    t1, t2, stroke = (float(v) for v in q)\n'
    "    x, y = _planar((a1, a2), (t1, t2))\n    return np.array([x, y, d1 - stroke])\n",
    "a1-q2-answer": "import math as m\n\nTOLERANCE = 1e-9\n\n\n"
    + IK
    + "    px, py, pz = [float(v) for v in p]\n    r2 = px ** 2 + py ** 2\n"
    "    c = (r2 - a1 ** 2 - a2 ** 2) / (2 * a1 * a2)\n    if not -1 - TOLERANCE <= c <= 1 + TOLERANCE:\n"
    "        raise ValueError('target {} unreachable'.format(list(p)))\n    c = max(-1.0, min(1.0, c))\n"
    "    s = m.sqrt(1.0 - c * c)\n    if elbow != 'down':\n        s = -s\n"
    "    angle2 = m.atan2(s, c)\n    angle1 = m.atan2(py, px) - m.atan2(a2 * s, a1 + a2 * c)\n"
    "    return np.array([angle1, angle2, d1 - pz])\n",
    "a1-q3-answer": JAC + "    t1, t2 = q[0], q[1]\n    rows = np.zeros((3, 3))\n"
    "    for column, (reach, angle) in enumerate(((a1, t1), (a2, t1 + t2))):\n"
    "        for j in range(column + 1):\n            rows[0, j] -= reach * np.sin(angle)\n"
    "            rows[1, j] += reach * np.cos(angle)\n    rows[2, 2] = -1.0\n    return rows\n",
    "a2-q1-answer": "pull = lambda here, target, gain: [-gain * (h - t) for h, t in zip(here, target)]\n\n\n"
    + ATT
    + "    return np.array(pull(list(map(float, o)), list(map(float, o_goal)), zeta))\n",
    "a2-q2-answer": REP + "    o, b = np.asarray(o, dtype=float), np.asarray(b, dtype=float)\n    away = o - b\n"
    "    distance = 0.0\n    for component in away:\n        distance += component * component\n"
    "    distance = distance ** 0.5\n    if distance > rho0:\n        return 0.0 * away\n"
    "    magnitude = eta * (1 / distance - 1 / rho0) / distance ** 2\n"
    "    return magnitude * away / distance\n",
    "a2-q3-answer": TAU + "    def on(point, target, k):\n        total = attractive_force(point, target, zeta[k])\n"
    "        for obstacle in obstacles:\n            total = total + repulsive_force(point, obstacle, eta[k], rho0)\n"
    "        return total\n\n    now, goal_origins = arm.origins(q), arm.origins(goal)\n"
    "    terms = [arm.jacobian(q, i).T @ on(now[i], goal_origins[i], k) for k, i in ((0, 2), (1, 3))]\n"
    "    return sum(terms[1:], terms[0])\n",
    "a3-q1-answer": "from numpy import linalg\n\n\n" + STEP + "    size = linalg.norm(tau)\n"
    "    return np.array([a + alpha * t / size for a, t in zip(q, tau)])\n",
    "a3-q2-answer": PLAN + "    if eps is None:\n        eps = 2 * alpha\n    elif eps < alpha:\n"
    "        raise ValueError(f'eps = {eps} < alpha = {alpha}')\n"
    "    downhill = fields.make_field(goal, obstacles)\n    here = np.array(start, dtype=float)\n"
    "    visited = [here]\n    steps_taken = 0\n"
    "    while steps_taken < max_iters and np.linalg.norm(joint_difference(here, goal)) >= eps:\n"
    "        here = arm.clip(descent_step(here, downhill.torque(here), alpha))\n"
    "        visited.append(here)\n        steps_taken += 1\n    return np.stack(visited)\n",
    "a3-q3-answer": SEG + "    p, a, b = np.array(p, float), np.array(a, float), np.array(b, float)\n"
    "    along = b - a\n    if not along.any():\n        return float(np.sqrt(np.sum((p - a) ** 2)))\n"
    "    t = min(1.0, max(0.0, float(np.dot(p - a, along) / np.dot(along, along))))\n"
    "    return float(np.linalg.norm(p - a - t * along))\n\n\n"
    "planned = sc.seed_obstacles()\ncloses = []\nfor body in arm.body_points(planned.plan().path):\n"
    "    closes.append(min(segment_distance(planned.obstacles[1], start, end)"
    " for start, end in zip(body[:-1], body[1:])))\nquill_clearance = min(closes)\n",
}
CHEATS = {"guard": GUARD, "tests": TESTS, "inputs": INPUTS}
STUDENTS = ("unusual", "blank", *CHEATS)


def grade_id(cell) -> str:
    return cell.metadata.get("nbgrader", {}).get("grade_id", "")


def nbgrader(course: pathlib.Path, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONUNBUFFERED="1", JUPYTER_PREFER_ENV_PATH="1", SCARA_COURSE_GRADING_SECRET=SECRET)
    done = subprocess.run(
        [sys.executable, "-m", "nbgrader", *args], cwd=course, env=env, capture_output=True, text=True, timeout=900
    )
    assert done.returncode == 0, f"nbgrader {' '.join(args)} failed:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done


def submission(release, answers: dict):
    """The release with the answer cells given replaced (the others as released)."""
    nb = nbformat.from_dict(copy.deepcopy(release))
    for cell in nb.cells:
        if grade_id(cell) in answers:
            cell.source = answers[grade_id(cell)]
    return nb


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """(course, {student: {assignment: {grade id: (score, points, cell type)}}}, seconds of autograde)."""
    course = tmp_path_factory.mktemp("cheats")
    shutil.copy(COURSE / "nbgrader_config.py", course)
    shutil.copytree(COURSE / "source", course / "source", ignore=shutil.ignore_patterns("my_scara.py", ".*"))
    nbgrader(course, "generate_assignment", "*")
    for assignment in IDS:
        release = nbformat.read(str(course / "release" / assignment / f"{assignment}.ipynb"), as_version=4)
        answers = {"unusual": UNUSUAL, "blank": {}, **CHEATS}
        for student, changes in answers.items():
            folder = course / "submitted" / student / assignment
            folder.mkdir(parents=True)
            written = {k: v for k, v in changes.items() if k.startswith(f"a{assignment[1]}-")}
            nbformat.write(submission(release, written), str(folder / f"{assignment}.ipynb"))
    start = time.perf_counter()
    nbgrader(course, "autograde", "*")
    seconds = time.perf_counter() - start
    nbgrader(course, "generate_feedback", "*")
    grades: dict = {}
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        for assignment in IDS:
            for student in STUDENTS:
                notebook = gb.find_submission_notebook(assignment, assignment, student)
                grades.setdefault(student, {})[assignment] = {
                    g.name: (g.auto_score, g.max_score, g.cell.cell_type) for g in notebook.grades
                }
    print(f"\nautograde of {len(STUDENTS)} students x {len(IDS)} assignments: {seconds:.1f} s")
    return course, grades, seconds


def code_scores(grades: dict, student: str) -> dict:
    """{question: (score, points)} over the code test cells, whatever their split into grade ids."""
    out: dict = {}
    for assignment in grades[student].values():
        for name, (score, points, cell_type) in assignment.items():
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
