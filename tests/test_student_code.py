"""The student's own code is carried forward: notebook 06 plans with the functions saved in my_scara.py.

Notebook 06 is run top to bottom (nbclient, a fresh kernel) in a temporary folder that holds a
hand-written ``my_scara.py``: once with right answers, once with wrong ones. The cell that plans the
report's scene with ``scara_course.student.function`` must say whose functions ran, and the plan it
prints must follow: the student's right functions plan the scene like the library (3,479 steps at
alpha = 1e-3, up to rounding); wrong ones are refused and the library's run instead, giving the
library's count exactly.
"""

from __future__ import annotations

import pathlib
import re
import textwrap

import nbformat
import pytest
from nbclient import NotebookClient

import scara_course as sc

NOTEBOOK = pathlib.Path(__file__).resolve().parents[1] / "notebooks" / "06_gradient_descent.ipynb"

HEADER = '''"""Answers saved when they passed their checks (written by hand for this test)."""

import math

import numpy as np
'''

# the report's arm and gains, every formula written out as a student would (no scara_course)
RIGHT = {
    "forward_kinematics": """
def forward_kinematics(q):
    theta1, theta2, d3 = q
    return np.array([0.5 * math.cos(theta1) + 0.5 * math.cos(theta1 + theta2),
                     0.5 * math.sin(theta1) + 0.5 * math.sin(theta1 + theta2),
                     0.3 - d3])
""",
    "torque": """
def torque(q, goal, obstacles):
    def origins(q):
        theta1, theta2, d3 = q
        o2 = np.array([0.5 * math.cos(theta1), 0.5 * math.sin(theta1), 0.3])
        o3 = o2 + np.array([0.5 * math.cos(theta1 + theta2), 0.5 * math.sin(theta1 + theta2), -d3])
        return o2, o3

    def jacobians(q):
        theta1, theta2, _ = q
        s1, c1 = math.sin(theta1), math.cos(theta1)
        s12, c12 = math.sin(theta1 + theta2), math.cos(theta1 + theta2)
        j2 = np.array([[-0.5 * s1, 0.0, 0.0], [0.5 * c1, 0.0, 0.0], [0.0, 0.0, 0.0]])
        j3 = np.array([[-0.5 * s1 - 0.5 * s12, -0.5 * s12, 0.0], [0.5 * c1 + 0.5 * c12, 0.5 * c12, 0.0],
                       [0.0, 0.0, -1.0]])
        return j2, j3

    tau = np.zeros(3)
    for o, o_goal, j, zeta in zip(origins(q), origins(goal), jacobians(q), (3.0, 2.5)):
        force = -zeta * (o - o_goal)
        for b in np.asarray(obstacles, dtype=float).reshape(-1, 3):
            rho = np.linalg.norm(o - b)
            if rho <= 0.2:
                force = force + 0.5 * (1 / rho - 1 / 0.2) / rho**2 * (o - b) / rho
        tau = tau + j.T @ force
    return tau
""",
    "descent_step": """
def descent_step(q, tau, alpha):
    q, tau = np.asarray(q, dtype=float), np.asarray(tau, dtype=float)
    return q + alpha * tau / np.linalg.norm(tau)
""",
}

# typical mistakes: each fails its check, so the library's function must run instead
WRONG = {
    "forward_kinematics": RIGHT["forward_kinematics"].replace("0.3 - d3", "0.3 + d3"),
    "torque": RIGHT["torque"].replace("tau = tau + j.T @ force", "tau = tau + j @ force"),
    "descent_step": RIGHT["descent_step"].replace("alpha * tau / np.linalg.norm(tau)", "alpha * tau"),
}


def _my_scara(answers: dict[str, str]) -> str:
    blocks = [
        f"# --- answer: {name}\n{textwrap.dedent(source).strip()}\n# --- end: {name}\n"
        for name, source in answers.items()
    ]
    return HEADER + "".join(f"\n\n{block}" for block in blocks)


def _run_notebook_06(folder: pathlib.Path, monkeypatch) -> str:
    """Execute notebook 06 with folder as working directory and student folder; the student cells' text."""
    monkeypatch.setenv("SCARA_COURSE_STUDENT_DIR", str(folder))
    nb = nbformat.read(NOTEBOOK, as_version=4)
    # the whole notebook runs in tests/test_notebooks.py; here only what the student-code cells need: the
    # imports, the scene, and the cells that take the saved functions (no figures, no animation)
    code = [c for c in nb.cells if c.cell_type == "code"]
    nb.cells = code[:2] + [
        c
        for c in code[2:]
        if "scene = sc.seed_obstacles()" in c.source or "student.function" in c.source or "my_plan(" in c.source
    ]
    assert len(nb.cells) == 5, "notebook 06 changed: pick the cells this test needs again"
    NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(folder)}}).execute()
    text = []
    for cell in nb.cells:
        if cell.cell_type == "code" and ("student.function" in cell.source or "my_plan(" in cell.source):
            text += [output.get("text", "") for output in cell.outputs if output.get("output_type") == "stream"]
    return "".join(text)


@pytest.fixture(scope="module")
def library_steps() -> int:
    """The library's plan of the report's scene with alpha = 1e-3, the step the notebook's loop takes."""
    return sc.seed_obstacles().plan(alpha=1e-3).iterations


def _steps(text: str) -> tuple[int, int]:
    found = re.search(r"your planner: ([\d,]+) steps; the library's: ([\d,]+)", text)
    assert found, f"no step count printed:\n{text}"
    return int(found[1].replace(",", "")), int(found[2].replace(",", ""))


def test_right_answers_plan_the_report_scene(tmp_path, monkeypatch, library_steps):
    (tmp_path / "my_scara.py").write_text(_my_scara(RIGHT), encoding="utf-8")
    text = _run_notebook_06(tmp_path, monkeypatch)
    for name in RIGHT:
        assert f"using your {name} from my_scara.py" in text, text
    assert "using the library's" not in text, text
    mine, library = _steps(text)
    assert library == library_steps
    assert abs(mine - library_steps) <= 5, text  # the student's numpy rounds differently, a few steps at most


def test_wrong_answers_are_refused_and_the_library_runs(tmp_path, monkeypatch, library_steps):
    (tmp_path / "my_scara.py").write_text(_my_scara(WRONG), encoding="utf-8")
    text = _run_notebook_06(tmp_path, monkeypatch)
    for name in WRONG:
        assert f"using the library's {name} (yours fails its check" in text, text
        assert f"using your {name}" not in text, text
    mine, library = _steps(text)
    assert library == library_steps
    assert mine == library_steps, text  # the library's functions: the library's plan, exactly
