"""One graded course for tests/test_nbgrader.py and tests/test_grading_cheats.py, made once per run.

A temporary course directory made from the repository's ``assignments/nbgrader_config.py`` and
``assignments/source``, as an instructor runs it (assignments/README.md): the grading secret in the
course root's ``.grading_secret``, one ``nbgrader generate_assignment "*"``, every student of both
modules placed in ``submitted/`` as ``nbgrader collect`` leaves them, one ``nbgrader autograde "*"``
for all of them, one ``nbgrader generate_feedback "*"``, the scores read from the gradebook.
Every ``nbgrader`` process costs seconds to start and a new gradebook runs its migrations, so the two
modules share one course rather than grading two (they are one xdist group, tests/conftest.py, so
the course is made once per run; :func:`graded_course` is cached for the process).

The students (what each must score is asserted by the module named):

- tests/test_nbgrader.py: *good* (the instructor's solutions, all seven assignments), *blank*
  (the seven releases handed back unchanged), *partial* (assignment 1 but for one edge case),
  *cheat* (every code answer a one-line call of the library's answer) and *broken* (one bad
  submission per question) on assignments 1 to 3;
- tests/test_grading_cheats.py: *unusual* (the same maths written its own way) and the cheats
  *guard*, *tests* and *inputs* on assignments 1 to 3; its blank student is *blank* above; *planner*
  (the capstone planned with the library's descent and ``arm.ik``, as its brief allows).

No student's grade depends on the others: nbgrader runs each submission in its own kernel and
``scara_course.course.grading`` grades it in its own fresh process.
"""

from __future__ import annotations

import copy
import functools
import os
import pathlib
import re
import resource
import shutil
import subprocess
import sys
import time
from typing import NamedTuple

import nbformat
from test_assignments import OVERFITTED  # answers right everywhere but one edge case

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
COURSE = ROOT / "assignments"
IDS = sorted(p.name for p in (COURSE / "source").iterdir() if (p / f"{p.name}.ipynb").exists())
MARKER = re.compile(r"^[ \t]*### (BEGIN|END) SOLUTION[ \t]*(\n|$)", re.M)
FIRST_THREE = ("01_fk_ik", "02_fields", "03_planner")  # the assignments the cheats and the broken student hand in

# --- the students of tests/test_nbgrader.py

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
    "a1-q1-tests-report-arm": None,
    # the answer under another name
    "a1-q2-answer": "def inverse_kinematic(p, elbow='down', a1=0.5, a2=0.5, d1=0.3):\n    return np.zeros(3)",
    # a wrong sign, and the test cell edited so it passes
    "a2-q1-answer": "def attractive_force(o, o_goal, zeta):\n"
    "    return zeta * (np.asarray(o, float) - np.asarray(o_goal, float))",
    "a2-q1-tests-course": "assert True",
    # an answer that never returns on long steps (alpha > 0.1): only the test cell that tries them times out
    "a3-q1-answer": "def descent_step(q, tau, alpha):\n    q, tau = np.asarray(q, float), np.asarray(tau, float)\n"
    "    while alpha > 0.1:\n        pass\n    return q + alpha * tau / np.linalg.norm(tau)",
    # a right answer that prints 2 MB each call
    "a2-q2-answer": "def repulsive_force(o, b, eta, rho0):\n    o, b = np.asarray(o, float), np.asarray(b, float)\n"
    "    print('debug ' * 350_000)\n    rho = np.linalg.norm(o - b)\n"
    "    return np.zeros(3) if rho > rho0 else eta * (1 / rho - 1 / rho0) / rho**3 * (o - b)",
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
    # an answer that raises
    "a3-q2-answer": "def plan_path(start, goal, obstacles=(), alpha=1e-3, eps=None, max_iters=20_000):\n"
    "    raise RuntimeError('my planner is not finished')",
}
# the partial student: the whole of assignment 1 right but one edge case (no ValueError inside the inner
# edge), the answer tests/test_assignments.py holds for that edge case
PARTIAL = {"a1-q2-answer": OVERFITTED[("01_fk_ik", "a1-q2-tests-inner-edge")]}
# Seconds a cell may run in the grading process here. The course's 60 s (assignments/nbgrader_config.py)
# would let the broken student's endless loop (a3-q1) spin a core for a minute of every run; the slowest
# honest cell here takes 1.3 s of CPU there (a3-q2's hidden test: the student's own loop over the report's
# 3,480 steps; `cpu_seconds` of the grading process's records, 2026-12-21), so 30 s of the clock leaves it
# twenty times that, which a busy machine's clock needs. The loop spins rather than waits: an answer can import
# nothing that waits (time, threading: the policy refuses them), so a student's runaway answer is a spin,
# and that is what the grading process must stop. It is stopped by the CPU-time limit (GradeInFreshProcess's
# `cpu_timeout`), which a busy machine does not stretch: 5 CPU-s, four times the slowest honest cell, where
# the clock alone cost a core its whole limit. The clock's 30 s give the spin its 5 CPU-s first as long as it
# gets a sixth of a core (a load of 12 on 2 cores); tests/test_grading_process.py holds the clock's limit
# on a cell that waits.
GRADING_CELL_TIMEOUT = 30
GRADING_CELL_CPU_TIMEOUT = 5
WORK_FILLED = ("a1-q4-work", "a2-q4-work")  # work cells the solved students fill in (sc.seed_obstacles, arm.ik, ...)

# --- the students of tests/test_grading_cheats.py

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
# construct that tests/test_grading_cheats.py's REFUSED names is what the feedback must name for it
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
    # segment_distance on plain floats (math.dist on lists); the clearance segment by segment, each of the
    # body's four over the whole path at once (its own segment_distance over the path's 34,794 bodies, four
    # calls each, took 3 s in the kernel and 4 s in the grading process, 13 s there on a busy machine)
    "a3-q3-answer": "import math\n\n\n" + SEG + "    p, a, b = ([float(c) for c in v] for v in (p, a, b))\n"
    "    along = [y - x for x, y in zip(a, b)]\n    length2 = sum(c * c for c in along)\n"
    "    if length2 == 0.0:\n        return math.dist(p, a)\n"
    "    t = min(1.0, max(0.0, sum((u - x) * c for u, x, c in zip(p, a, along)) / length2))\n"
    "    return math.dist(p, [x + t * c for x, c in zip(a, along)])\n\n\n"
    "planned = sc.seed_obstacles()\nb2 = planned.obstacles[1]\nbodies = arm.body_points(planned.plan().path)\n"
    "closes = []\nfor k in range(4):\n    start, along = bodies[:, k], bodies[:, k + 1] - bodies[:, k]\n"
    "    length2 = np.einsum('ij,ij->i', along, along)\n"
    "    t = np.einsum('ij,ij->i', b2 - start, along) / np.maximum(length2, 1e-300)  # 0 / tiny = 0 on a quill up\n"
    "    gap = b2 - (start + np.minimum(1.0, np.maximum(0.0, t))[:, None] * along)\n"
    "    closes.append(np.sqrt(np.einsum('ij,ij->i', gap, gap)).min())\n"
    "quill_clearance = min(closes)\n",
}
CHEATS = {"guard": GUARD, "tests": TESTS, "inputs": INPUTS}

# the capstone as its brief invites: a workspace of the student's own, start and goal by inverse kinematics,
# the path planned with the library's descent (floating control points on the links), not the wavefront
PLANNER = {
    "a6-q1-answer": "my_obstacles = np.array([[0.6, 0.45, 0.25], [-0.2, 0.75, 0.2], [0.35, -0.6, 0.15]])\n"
    "my_start = arm.ik([0.7, 0.1, 0.15])\nmy_goal = arm.ik([0.1, 0.85, 0.2])\nmy_clearance = 0.03\n",
    "a6-q2-answer": "with warnings.catch_warnings():\n    warnings.simplefilter('ignore')\n"
    "    planned = sc.plan(my_start, my_goal, my_obstacles, alpha=1e-3, control_points='links')\n"
    "my_path = planned.path\n",
}

# every student: the assignments handed in, and (the changes to the release, whether the answers start solved)
STUDENTS = {
    "good": IDS,
    "blank": IDS,
    "cheat": FIRST_THREE,
    "broken": FIRST_THREE,
    "partial": ("01_fk_ik",),
    "unusual": FIRST_THREE,
    **dict.fromkeys(CHEATS, FIRST_THREE),
    "planner": ("06_capstone",),
}
ANSWERS = {
    "good": ({}, True),
    "blank": ({}, False),
    "cheat": (CHEAT, False),
    "broken": (BROKEN, True),
    "partial": (PARTIAL, True),
    "unusual": (UNUSUAL, False),
    **{name: (answers, False) for name, answers in CHEATS.items()},
    "planner": (PLANNER, True),
}


def grade_id(cell) -> str:
    return cell.metadata.get("nbgrader", {}).get("grade_id", "")


def nbgrader(
    course: pathlib.Path, *args: str, timeout: float = 1200, env: dict | None = None
) -> subprocess.CompletedProcess:
    """Run ``nbgrader`` in the course directory (as the guide says), with this interpreter's kernel."""
    env = dict(
        os.environ if env is None else env, PYTHONUNBUFFERED="1", JUPYTER_PREFER_ENV_PATH="1"
    )  # this venv's python3 kernel first
    done = subprocess.run(
        [sys.executable, "-m", "nbgrader", *args], cwd=course, env=env, capture_output=True, text=True, timeout=timeout
    )
    assert done.returncode == 0, f"nbgrader {' '.join(args)} failed:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done


def submission(release, source, changes: dict | None = None, *, solved: bool = True):
    """A student's notebook: the release, its answer cells solved (the instructor's solutions, markers
    removed) or left as released, then the ``changes`` applied (a cell's new source, or ``None``: deleted).
    The ungraded ``-work`` cells (a written question's own computation, free to use the library) stay
    as released but for the two quick ones in ``WORK_FILLED``: the others cost time and score nothing.
    """
    nb = nbformat.from_dict(copy.deepcopy(release))
    solutions = {
        grade_id(c): MARKER.sub("", c.source)
        for c in source.cells
        if c.metadata.get("nbgrader", {}).get("solution")
        and (not grade_id(c).endswith("-work") or grade_id(c) in WORK_FILLED)
    }
    solutions = solutions if solved else {}
    changes = {**solutions, **(changes or {})}
    nb.cells = [c for c in nb.cells if changes.get(grade_id(c), "") is not None]
    for cell in nb.cells:
        if grade_id(cell) in changes:
            cell.source = changes[grade_id(cell)]
    return nb


class GradedCourse(NamedTuple):
    """What the grading left: the course directory, the grades, the seconds per step, the two logs."""

    course: pathlib.Path
    grades: dict  # {student: {assignment: {grade id: (score, points, needs manual grade, cell type)}}}
    times: dict  # {step: wall seconds}
    autograde_log: str
    feedback_log: str


def graded_course(folder: pathlib.Path) -> GradedCourse:
    """The whole workflow once per process (the module docstring's steps) in ``folder / "graded-course"``
    (a session's temporary folder: ``tmp_path_factory.getbasetemp()``); every student's grades.

    A workflow that failed fails the second module too, with the same error, rather than running again.
    """
    course, error = _graded_course(folder)
    if error is not None:
        raise error
    return course


@functools.cache
def _graded_course(folder: pathlib.Path) -> tuple[GradedCourse | None, BaseException | None]:
    try:
        return _grade(folder / "graded-course"), None
    except Exception as error:  # raised again by graded_course, for each module that asks
        return None, error


def _grade(course: pathlib.Path) -> GradedCourse:
    """Make the course in ``course``, grade every student, read the grades."""
    course.mkdir()
    (course / ".grading_secret").write_text("the test suite's grading secret\n")  # as the guide says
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
        for student, (changes, solved) in ANSWERS.items():
            if assignment not in STUDENTS[student]:
                continue
            folder = course / "submitted" / student / assignment
            folder.mkdir(parents=True)
            nbformat.write(submission(release, source, changes, solved=solved), str(folder / f"{assignment}.ipynb"))
    start = time.perf_counter()
    env = {key: value for key, value in os.environ.items() if key != "SCARA_COURSE_GRADING_SECRET"}
    # the students' kernels forked from a warm process (tests/warm_kernels.py: nbgrader's own kernel
    # manager class option, importable from this folder), 33 kernels' imports done once
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(HERE), env.get("PYTHONPATH")]))
    # the secret from the course root's file; shorter limits per cell in the grading process (GRADING_CELL_*)
    autograde = nbgrader(
        course,
        "autograde",
        "*",
        f"--GradeInFreshProcess.timeout={GRADING_CELL_TIMEOUT}",
        f"--GradeInFreshProcess.cpu_timeout={GRADING_CELL_CPU_TIMEOUT}",
        "--ExecuteAnswers.kernel_manager_class=warm_kernels.AsyncWarmKernelManager",
        env=env,
    )
    times["autograde"] = time.perf_counter() - start
    start = time.perf_counter()
    feedback_log = nbgrader(course, "generate_feedback", "*")
    times["generate_feedback"] = time.perf_counter() - start
    from nbgrader.api import Gradebook  # here: importing this module must not import nbgrader

    grades: dict = {}
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        for student, assignments in STUDENTS.items():
            for assignment in assignments:
                notebook = gb.find_submission_notebook(assignment, assignment, student)
                grades.setdefault(student, {})[assignment] = {
                    g.name: (g.auto_score, g.max_score, g.needs_manual_grade, g.cell.cell_type) for g in notebook.grades
                }
    children = resource.getrusage(resource.RUSAGE_CHILDREN)  # nbgrader and its kernels: CPU, not the machine's load
    print(
        f"\nnbgrader workflow, {sum(map(len, STUDENTS.values()))} submissions of {len(STUDENTS)} students: "
        + ", ".join(f"{step} {seconds:.1f} s" for step, seconds in times.items())
        + f"; CPU of nbgrader and its kernels {children.ru_utime + children.ru_stime - cpu_before:.1f} s"
    )
    return GradedCourse(
        course, grades, times, autograde.stdout + autograde.stderr, feedback_log.stdout + feedback_log.stderr
    )
