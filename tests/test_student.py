"""Carrying a student's answers forward: my_scara.py written by passing checks, read back only if it still passes."""

from __future__ import annotations

import runpy
import textwrap

import numpy as np
import pytest

import scara_course as sc
from scara_course import checks, student
from scara_course.planning import fields

OBSTACLES = sc.seed_obstacles().obstacles

# A student's notebook, as a script run as __main__ (so its functions are "__main__" ones, like a kernel's)
NOTEBOOK = '''
import numpy as np
import scara_course as sc

arm = sc.Scara()
GAINS = (3.0, 2.5)


def attractive_force(o, o_goal, zeta):
    return -zeta * (np.asarray(o, dtype=float) - np.asarray(o_goal, dtype=float))


def offset(o, b):
    return np.asarray(o, dtype=float) - np.asarray(b, dtype=float)


def repulsive_force(o, b, eta, rho0):
    d = offset(o, b)
    rho = np.linalg.norm(d)
    if rho > rho0:
        return np.zeros(3)
    return eta * (1 / rho - 1 / rho0) / rho**2 * d / rho


def total_torque(q, goal, obstacles):
    here, there = arm.origins(q), arm.origins(goal)
    tau = np.zeros(3)
    for i, zeta in zip((2, 3), GAINS):
        force = attractive_force(here[i], there[i], zeta)
        for b in obstacles:
            force = force + repulsive_force(here[i], b, 0.5, 0.2)
        tau += arm.jacobian(q, i).T @ force
    return tau


def descent_step(q, tau, alpha):
    return np.asarray(q, dtype=float) + alpha * np.asarray(tau, dtype=float) / np.linalg.norm(tau)


def wrong_step(q, tau, alpha):
    return np.asarray(q, dtype=float) + alpha * np.asarray(tau, dtype=float)
'''


@pytest.fixture
def here(tmp_path, monkeypatch):
    monkeypatch.setenv(student.ENV, str(tmp_path))
    script = tmp_path / "notebook.py"
    script.write_text(NOTEBOOK)
    return tmp_path, runpy.run_path(str(script), run_name="__main__")


def saved(tmp_path):
    return (tmp_path / "my_scara.py").read_text()


def test_a_passing_check_saves_the_answer_with_the_imports(here, capsys):
    tmp_path, nb = here
    assert checks.check_attractive_force(nb["attractive_force"])
    text = saved(tmp_path)
    assert text.startswith('"""') and "import math\n" in text and "import numpy as np\n" in text
    assert "def attractive_force(o, o_goal, zeta):" in text
    capsys.readouterr()
    assert student.function("attractive_force", fields.attractive_force) is not fields.attractive_force
    assert capsys.readouterr().out == "using your attractive_force from my_scara.py\n"


def test_a_failing_check_saves_nothing(here, capsys):
    tmp_path, nb = here
    assert not checks.check_descent_step(nb["wrong_step"])
    assert not (tmp_path / "my_scara.py").exists()
    fallback = nb["descent_step"]
    assert student.function("descent_step", fallback) is fallback
    assert capsys.readouterr().out.endswith("using the library's descent_step (yours: not saved yet)\n")


def test_recording_again_replaces_that_answer_and_keeps_the_others(here):
    tmp_path, nb = here
    student.record("descent_step", nb["wrong_step"])
    student.record("attractive_force", nb["attractive_force"])
    student.record("descent_step", nb["descent_step"])
    text = saved(tmp_path)
    assert "def wrong_step" not in text and text.count("# --- answer: descent_step") == 1
    assert "def attractive_force" in text and "def descent_step" in text
    assert student.saved_names() == ["descent_step", "attractive_force"]
    assert not list(tmp_path.glob(".my_scara-*"))  # the atomic write leaves no temporary file


def test_an_answer_saved_under_another_name_is_found_by_that_name(here, capsys):
    tmp_path, nb = here
    assert checks.check_torque(nb["total_torque"], obstacles=OBSTACLES)
    text = saved(tmp_path)
    # the globals it uses come with it: the arm, the gains, the helper; the other answers by their names
    assert "torque = total_torque" in text and "arm = sc.Scara()" in text and "GAINS = (3.0, 2.5)" in text
    assert checks.check_repulsive_force(nb["repulsive_force"]) and "def offset(o, b)" in saved(tmp_path)
    assert checks.check_attractive_force(nb["attractive_force"])
    capsys.readouterr()
    mine = student.function("torque", fields.torque)
    assert mine is not fields.torque and mine.__name__ == "total_torque"
    assert capsys.readouterr().out == "using your torque from my_scara.py\n"
    q, goal, obstacles = np.array([0.3, 1.2, 0.1]), np.array([1.5, 2.0, 0.3]), OBSTACLES
    assert np.allclose(mine(q, goal, obstacles), fields.torque(q, goal, obstacles))


def test_a_saved_answer_that_fails_now_is_not_used_and_the_reason_is_given(here, capsys):
    tmp_path, nb = here
    student.record("descent_step", nb["descent_step"])
    file = tmp_path / "my_scara.py"
    file.write_text(saved(tmp_path).replace("/ np.linalg.norm(tau)", ""))  # the student edits it, wrongly
    fallback = nb["descent_step"]
    assert student.function("descent_step", fallback) is fallback
    out = capsys.readouterr().out
    assert out.startswith("using the library's descent_step (yours fails its check: normalise")
    file.write_text(saved(tmp_path) + "\ndef broken(:\n")
    assert student.function("descent_step", fallback) is fallback
    assert "my_scara.py does not run: SyntaxError" in capsys.readouterr().out


def test_the_quiet_recheck_prints_nothing_and_does_not_rewrite_the_file(here, capsys):
    tmp_path, nb = here
    assert checks.check_descent_step(nb["descent_step"])
    before = saved(tmp_path)
    (tmp_path / "my_scara.py").write_text(before + "\n# my own note\n")
    capsys.readouterr()
    student.function("descent_step", None)
    assert capsys.readouterr().out == "using your descent_step from my_scara.py\n"
    assert saved(tmp_path) == before + "\n# my own note\n"
    student.function("descent_step", None, verbose=False)
    assert capsys.readouterr().out == ""


def test_a_lambda_is_not_saved_and_says_so(here, capsys):
    tmp_path, _ = here
    assert student.record("descent_step", lambda q, tau, alpha: q) is None
    assert "not saved" in capsys.readouterr().out and not (tmp_path / "my_scara.py").exists()


def test_only_answers_for_the_reports_arm_are_saved(here):
    tmp_path, _ = here
    code = textwrap.dedent('''
        import math
        import numpy as np
        def fk(q, a1=0.7, a2=0.4, d1=0.5):
            t1, t2, d3 = q
            return np.array([a1 * math.cos(t1) + a2 * math.cos(t1 + t2),
                             a1 * math.sin(t1) + a2 * math.sin(t1 + t2), d1 - d3])
    ''')
    (tmp_path / "other.py").write_text(code)
    fk = runpy.run_path(str(tmp_path / "other.py"), run_name="__main__")["fk"]
    assert checks.check_forward_kinematics(fk, arm=sc.Scara(a1=0.7, a2=0.4, d1=0.5))
    assert not (tmp_path / "my_scara.py").exists()


def test_the_directory_comes_from_the_environment(tmp_path, monkeypatch):
    monkeypatch.setenv(student.ENV, str(tmp_path / "deep" / "er"))
    assert student.path() == tmp_path / "deep" / "er" / "my_scara.py"
    monkeypatch.delenv(student.ENV)
    monkeypatch.chdir(tmp_path)
    assert student.path() == tmp_path / "my_scara.py"


def test_an_unknown_name_is_refused():
    with pytest.raises(ValueError, match="name must be one of"):
        student.function("forward_kinematic", None)
    with pytest.raises(ValueError, match="identifier"):
        student.record("not a name", print)


def test_every_exercise_name_of_the_course_is_registered():
    names = {"forward_kinematics", "inverse_kinematics", "jacobian", "cycloidal", "attractive_force",
             "repulsive_force", "torque", "descent_step", "segment_distance"}
    assert names <= set(student.EXERCISES)
    for name in student.EXERCISES:
        assert name in student.__doc__


def test_a_directory_that_cannot_be_written_is_a_note_not_a_crash(here, monkeypatch, capsys):
    tmp_path, nb = here
    monkeypatch.setenv(student.ENV, str(tmp_path / "notebook.py"))  # a file, not a directory
    assert checks.check_descent_step(nb["descent_step"])
    assert "descent_step not saved" in capsys.readouterr().out


def test_an_answer_that_calls_an_unsaved_answer_brings_it_along(here, capsys):
    tmp_path, nb = here
    assert checks.check_torque(nb["total_torque"], obstacles=OBSTACLES)  # its forces were never checked
    text = saved(tmp_path)
    assert "def attractive_force" in text and "def repulsive_force" in text
    capsys.readouterr()
    assert student.function("torque", fields.torque) is not fields.torque
    assert capsys.readouterr().out == "using your torque from my_scara.py\n"
