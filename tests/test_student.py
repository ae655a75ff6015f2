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
NOTEBOOK = """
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


T = np.eye(4)  # notebook 04 has a transform T and an array origins: attributes of the same names are not them
origins = np.zeros((4, 3))


def attractive_torque(q, goal):
    here, there = arm.origins(q), arm.origins(goal)
    tau = np.zeros(3)
    for i, zeta in zip((2, 3), GAINS):
        J = arm.jacobian(q, i)
        tau = tau + J.T @ attractive_force(here[i], there[i], zeta)
    return tau
"""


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


def test_a_syntax_error_elsewhere_in_the_file_is_named_and_the_other_answers_still_load(here, capsys):
    tmp_path, nb = here
    assert checks.check_descent_step(nb["descent_step"]) and checks.check_attractive_force(nb["attractive_force"])
    file = tmp_path / "my_scara.py"
    text = saved(tmp_path)
    file.write_text(text + "\ndef broken(:\n")  # a typo below the answers
    line = text.count("\n") + 2
    capsys.readouterr()
    mine = student.function("descent_step", nb["wrong_step"])
    assert mine is not nb["wrong_step"] and mine.__name__ == "descent_step"
    out = capsys.readouterr().out
    assert f"my_scara.py: line {line} does not run (SyntaxError: " in out and "the other answers still load" in out
    assert out.endswith("using your descent_step from my_scara.py\n")
    # a typo inside one answer's block: that answer falls back, named with its line; the others load
    broken = text.replace("def attractive_force(o, o_goal, zeta):", "def attractive_force(o, o_goal, zeta)")
    file.write_text(broken)
    line = broken[: broken.index("def attractive_force(")].count("\n") + 1
    assert student.function("attractive_force", fields.attractive_force) is fields.attractive_force
    out = capsys.readouterr().out
    assert "using the library's attractive_force (yours in my_scara.py does not run: SyntaxError: " in out
    assert f"(line {line})" in out
    assert student.function("descent_step", nb["wrong_step"]) is not nb["wrong_step"]
    assert "your attractive_force does not run" in capsys.readouterr().out


def test_a_wrong_answer_after_a_passing_one_says_the_saved_one_stays_in_use(here, capsys):
    tmp_path, nb = here
    assert checks.check_descent_step(nb["descent_step"])
    capsys.readouterr()
    result = checks.check_descent_step(nb["wrong_step"])
    assert not result
    note = "my_scara.py still holds your earlier passing descent_step: later notebooks use that one until"
    assert note in result.message and note in capsys.readouterr().out
    assert "def descent_step" in saved(tmp_path) and "wrong_step" not in saved(tmp_path)
    assert checks.check_attractive_force(lambda o, g, z: z * (np.asarray(o) - g)) is not None
    assert "still holds" not in capsys.readouterr().out  # nothing saved for it: no note


def test_a_saved_answer_failing_through_another_saved_answer_names_that_one(here, capsys):
    tmp_path, nb = here
    assert checks.check_attractive_force(nb["attractive_force"]) and checks.check_repulsive_force(nb["repulsive_force"])
    assert checks.check_torque(nb["total_torque"], obstacles=OBSTACLES)  # notebook 05: uses the saved force
    file = tmp_path / "my_scara.py"
    file.write_text(saved(tmp_path).replace("return -zeta *", "return zeta *"))  # the force broken afterwards
    capsys.readouterr()
    assert student.function("torque", fields.torque) is fields.torque
    out = capsys.readouterr().out
    assert "yours fails its check: it calls your saved attractive_force, which fails its own check (sign:" in out
    assert "fix attractive_force in my_scara.py or answer it again (notebook 04)" in out


def test_attributes_are_not_globals_to_save(here, capsys):
    """04 ex. 2: J.T and arm.origins(q) read no global T or origins, though the notebook has both."""
    tmp_path, nb = here
    assert "T" in nb and "origins" in nb
    assert checks.check_torque(nb["attractive_torque"])
    text, out = saved(tmp_path), capsys.readouterr().out
    assert "not saved" not in out and "T = " not in text and "origins = " not in text
    assert "arm = sc.Scara()" in text and "def attractive_torque(q, goal):" in text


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
    code = textwrap.dedent("""
        import math
        import numpy as np
        def fk(q, a1=0.7, a2=0.4, d1=0.5):
            t1, t2, d3 = q
            return np.array([a1 * math.cos(t1) + a2 * math.cos(t1 + t2),
                             a1 * math.sin(t1) + a2 * math.sin(t1 + t2), d1 - d3])
    """)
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
    names = {
        "forward_kinematics",
        "inverse_kinematics",
        "jacobian",
        "cycloidal",
        "attractive_force",
        "repulsive_force",
        "torque",
        "descent_step",
        "segment_distance",
    }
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


def test_notebook_10s_passing_answers_are_saved_and_carried_forward(here, capsys):
    """00 says every passing answer is saved: notebook 10's three are too."""
    tmp_path, _ = here
    script = tmp_path / "notebook10.py"
    script.write_text(
        textwrap.dedent("""
        import numpy as np
        import scara_course as sc

        def goal_in_influence(goal, obstacles, rho0):
            o = sc.Scara().origins(goal)[2:]
            return bool((np.linalg.norm(o[:, None] - np.asarray(obstacles)[None], axis=-1) <= rho0).any())

        def rho0_limit(goal, obstacles):
            o = sc.Scara().origins(goal)[2:]
            return float(np.linalg.norm(o[:, None] - np.asarray(obstacles)[None], axis=-1).min())
    """)
    )
    nb = runpy.run_path(str(script), run_name="__main__")
    assert checks.check_goal_in_influence(nb["goal_in_influence"]) and checks.check_rho0_limit(nb["rho0_limit"])
    assert {"goal_in_influence", "rho0_limit"} <= set(student.saved_names())
    capsys.readouterr()
    mine = student.function("rho0_limit", lambda goal, obstacles: 0.0)
    assert capsys.readouterr().out == "using your rho0_limit from my_scara.py\n"
    assert np.isclose(mine(sc.seed_obstacles().goal, OBSTACLES), nb["rho0_limit"](sc.seed_obstacles().goal, OBSTACLES))
    assert "goal_aware_force" in student.EXERCISES and student.EXERCISES["goal_aware_force"].notebook == "10"
