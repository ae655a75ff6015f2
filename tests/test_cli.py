"""The scara-course command line: its commands, their output and every error path."""

import json
import os
import pathlib
import subprocess
import sys
import types

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from PIL import Image

import scara_course as sc
from scara_course import cli

EXE = pathlib.Path(sys.executable).with_name("scara-course")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(autouse=True)
def _no_figure_leak(no_figure_leak):
    """Every test here runs on Agg and closes what it opens (see conftest)."""


def run(*args, timeout=120):
    """The installed entry point, as a user would run it."""
    command = [str(EXE)] if EXE.exists() else [sys.executable, "-m", "scara_course.cli"]
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run(command + list(args), capture_output=True, text=True, timeout=timeout, env=env)


def assert_one_line_error(stderr: str, *words):
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, f"expected one line on stderr, got: {stderr!r}"
    assert "Traceback" not in stderr
    for word in words:
        assert word in lines[0]


@pytest.fixture
def quick_scenario(tmp_path):
    """The report's obstacles with a 10x longer step: the same kind of plan in a tenth of the time."""
    path = tmp_path / "quick.json"
    sc.seed_obstacles().replace(alpha=1e-3, name="quick").to_json(path)
    return path


def assert_png(path: pathlib.Path):
    data = path.read_bytes()
    assert data.startswith(PNG_SIGNATURE), f"{path.name} is not a PNG"
    assert len(data) > 20_000, f"{path.name} is suspiciously small ({len(data)} bytes)"
    with Image.open(path) as image:
        image.verify()
    with Image.open(path) as image:
        assert min(image.size) > 300


# -- through the installed entry point -----------------------------------------------------
def test_entry_point_plan_json_is_one_object():
    result = run("plan", "--scenario", "seed-obstacles", "--json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)  # the whole of stdout is one JSON object
    assert data["status"] == "converged" and data["converged"] is True
    assert data["iterations"] == 34_793
    assert len(data["final"]) == 3
    assert set(data["clearance"]) >= {"O2", "O3", "body"}
    assert all(len(v) == 3 for v in data["clearance"].values())
    assert min(data["clearance"]["body"]) < 0.005  # the quill grazes b2


@pytest.mark.parametrize(
    "args, word",
    [
        (("plan", "--scenario", "seed-obstacles", "--frobnicate"), "--frobnicate"),
        (("plan", "--file", "no/such/scenario.json"), "does not exist"),
    ],
)
def test_entry_point_errors_are_one_line_exit_2(args, word):
    result = run(*args)
    assert result.returncode == 2
    assert_one_line_error(result.stderr, word)
    assert result.stdout == ""


def test_entry_point_demo_plans_writes_and_summarises(tmp_path):
    out = tmp_path / "figs"
    result = run("demo", "--out", str(out), timeout=60)
    assert result.returncode == 0, result.stderr
    text = result.stdout
    for words in ("31,111 steps", "34,793 steps", "62,103 steps", "min body clearance", "3.8 mm"):
        assert words in text
    for name in cli.FIGURES:
        assert_png(out / name)


def test_entry_point_help():
    result = run("--help")
    assert result.returncode == 0
    for command in ("figures", "plan", "demo", "make-assignments"):
        assert command in result.stdout


# -- in process ----------------------------------------------------------------------------
def test_figures_writes_every_png(tmp_path, capsys):
    out = tmp_path / "new" / "folder"  # created on demand
    assert cli.main(["figures", "--out", str(out), "--quiet"]) == 0
    printed = capsys.readouterr().out.split()
    assert sorted(pathlib.Path(p).name for p in printed) == sorted(cli.FIGURES)
    assert sorted(p.name for p in out.iterdir()) == sorted(cli.FIGURES)
    for name in cli.FIGURES:
        assert_png(out / name)


@pytest.mark.parametrize("command", [[], ["figures"], ["plan"], ["demo"], ["make-assignments"]])
def test_every_command_has_help(command, capsys):
    with pytest.raises(SystemExit) as exit_:
        cli.main([*command, "--help"])
    assert exit_.value.code == 0
    assert "usage: scara-course" in capsys.readouterr().out


def test_plan_from_a_file_with_overrides(quick_scenario, capsys):
    argv = ["plan", "--file", str(quick_scenario), "--control-points", "links", "--escape", "--seed", "7", "--json"]
    assert cli.main(argv) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["settings"]["control_points"] == "links"
    assert data["settings"]["escape"] is True and data["settings"]["seed"] == 7
    assert data["settings"]["alpha"] == 1e-3


def test_plan_text_summary_and_plot(quick_scenario, tmp_path, capsys):
    plot = tmp_path / "plan.png"
    assert cli.main(["plan", "--file", str(quick_scenario), "--plot", str(plot)]) == 0
    out = capsys.readouterr().out
    assert out.startswith("quick: converged")
    assert out.count("clearance O2") == 3
    assert "min body clearance 0.004 m" in out.splitlines()[0]  # Plan.summary() gives the unit
    assert_png(plot)


def test_plan_warnings_are_one_line_each(tmp_path, capsys):
    # an obstacle just beside the goal's tool point: the goal is no longer a minimum
    goal = sc.seed_obstacles().goal
    o3 = sc.Scara().end_effector(goal)
    path = tmp_path / "near_goal.json"
    sc.Scenario(
        start=sc.seed_obstacles().start, goal=goal, obstacles=[o3 + np.array([0.05, 0.0, 0.05])], alpha=1e-3
    ).to_json(path)
    assert cli.main(["plan", "--file", str(path), "--max-iters", "3000", "--json"]) == 0
    captured = capsys.readouterr()
    json.loads(captured.out)
    lines = captured.err.strip().splitlines()
    assert lines and all(line.startswith("scara-course: warning: ") for line in lines)
    assert "influence" in lines[0]


@pytest.mark.parametrize(
    "argv, words",
    [
        (["plan"], ["one of the arguments --scenario --file is required"]),
        (["plan", "--scenario", "seed-free", "--file", "x.json"], ["not allowed with"]),
        (["plan", "--scenario", "nowhere"], ["invalid choice", "nowhere"]),
        (["plan", "--scenario", "seed-free", "--seed", "-1"], ["--seed", ">= 0"]),
        (["plan", "--scenario", "seed-free", "--max-iters", "many"], ["--max-iters", "many"]),
        (["plan", "--scenario", "seed-free", "--control-points", "joints"], ["--control-points", "joints"]),
        (["launch"], ["invalid choice", "launch"]),
        ([], ["required", "COMMAND"]),
        (["figures"], ["--out"]),
    ],
)
def test_usage_errors_exit_2_with_one_line(argv, words, capsys):
    assert cli.main(argv) == 2
    captured = capsys.readouterr()
    assert_one_line_error(captured.err, *words)
    assert captured.out == ""


def test_bad_scenario_files_exit_2_naming_the_problem(tmp_path, capsys):
    missing = tmp_path / "missing.json"
    broken = tmp_path / "broken.json"
    broken.write_text("{not json", encoding="utf-8")
    no_goal = tmp_path / "no_goal.json"
    no_goal.write_text(json.dumps({"start": [0, 0, 0], "obstacles": []}), encoding="utf-8")
    extra = tmp_path / "extra.json"
    extra.write_text(
        json.dumps({"start": [0, 0.1, 0], "goal": [1, 1, 0.1], "obstacles": [], "speed": 3}), encoding="utf-8"
    )
    colliding = tmp_path / "colliding.json"
    colliding.write_text(
        json.dumps({"start": [0, 0.1, 0], "goal": [1, 1, 0.1], "obstacles": [[0.5, 0, 0.3]]}), encoding="utf-8"
    )
    for path, words in (
        (missing, ["does not exist"]),
        (broken, ["not valid JSON", str(broken)]),
        (no_goal, ["'goal'"]),
        (extra, ["'speed'"]),
        (colliding, ["start", "collision"]),
        (tmp_path, ["cannot be read"]),
    ):
        assert cli.main(["plan", "--file", str(path)]) == 2, path
        captured = capsys.readouterr()
        assert_one_line_error(captured.err, "scara-course plan: error:", *words)
        assert captured.out == ""


def test_output_errors_exit_2(tmp_path, capsys):
    a_file = tmp_path / "file.txt"
    a_file.write_text("x", encoding="utf-8")
    cases = (
        (["figures", "--out", str(a_file)], "not a directory"),
        (["demo", "--out", str(a_file)], "not a directory"),
        (["plan", "--scenario", "seed-free", "--plot", str(tmp_path / "plot.svg")], ".png"),
        (["plan", "--scenario", "seed-free", "--plot", str(tmp_path / "no" / "plot.png")], "does not exist"),
    )
    for argv, word in cases:
        assert cli.main(argv) == 2
        # the same prefix as every other error of the command
        assert_one_line_error(capsys.readouterr().err, f"scara-course {argv[0]}: error:", word)
    assert not (tmp_path / "plot.svg").exists()


def test_a_closed_stdout_ends_quietly():
    # the reader goes away before the JSON is written (as with `| head` on a long output)
    command = [
        sys.executable,
        "-m",
        "scara_course.cli",
        "plan",
        "--scenario",
        "seed-free",
        "--max-iters",
        "50",
        "--json",
    ]
    process = subprocess.Popen(
        command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env={**os.environ, "MPLBACKEND": "Agg"}
    )
    process.stdout.close()
    stderr = process.stderr.read()
    process.stderr.close()
    assert process.wait(timeout=120) == cli.EXIT_BROKEN_PIPE
    assert stderr == b""  # no traceback, no "Exception ignored" from the final flush


def test_progress_counts_tasks(monkeypatch):
    import tqdm

    made = {}

    class Recorder:
        def __init__(self, **kwargs):
            made.update(kwargs)

    monkeypatch.setattr(tqdm, "tqdm", Recorder)
    cli._progress(9, quiet=True, desc="figures")
    assert made["unit"] == "task" and made["total"] == 9


def test_make_assignments_without_nbgrader(monkeypatch, tmp_path, capsys):
    source = pathlib.Path(__file__).resolve().parents[1] / "assignments" / "source"
    for name in ("nbgrader", "nbgrader.preprocessors"):
        monkeypatch.setitem(sys.modules, name, None)  # as if the instructor extra were not installed
    assert cli.main(["make-assignments", str(source), str(tmp_path / "out")]) == 2
    assert_one_line_error(capsys.readouterr().err, "nbgrader", "instructor")
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


def test_make_assignments_calls_the_module(monkeypatch, tmp_path, capsys):
    calls = []
    fake = types.ModuleType("scara_course.course.assignments")

    def make_assignments(src, dest):
        calls.append((src, dest))
        if src.name == "bad":
            raise sc.InputValueError("src holds no assignment notebooks")
        return [dest / "a.ipynb"]

    fake.make_assignments = make_assignments
    monkeypatch.setitem(sys.modules, "scara_course.course.assignments", fake)
    import scara_course.course

    monkeypatch.setattr(scara_course.course, "assignments", fake, raising=False)
    assert cli.main(["make-assignments", str(tmp_path), str(tmp_path / "out")]) == 0
    assert calls == [(tmp_path, tmp_path / "out")]
    assert "a.ipynb" in capsys.readouterr().out
    bad = tmp_path / "bad"
    bad.mkdir()
    assert cli.main(["make-assignments", str(bad), str(tmp_path / "out")]) == 2
    assert_one_line_error(capsys.readouterr().err, "no assignment notebooks")
    assert cli.main(["make-assignments", str(tmp_path / "absent"), str(tmp_path / "out")]) == 2
    assert_one_line_error(capsys.readouterr().err, "SRC", "does not exist")


def test_an_internal_error_is_one_line_too(monkeypatch, capsys):
    def broken(args):
        raise RuntimeError("something\nunexpected")

    monkeypatch.setattr(cli, "_cmd_plan", broken)
    monkeypatch.delenv("SCARA_COURSE_DEBUG", raising=False)
    assert cli.main(["plan", "--scenario", "seed-free"]) == 1
    assert_one_line_error(capsys.readouterr().err, "internal error", "RuntimeError", "something unexpected")


def test_a_stray_option_before_the_command_is_named(capsys):
    assert cli.main(["--bogus"]) == 2
    assert_one_line_error(capsys.readouterr().err, "unrecognized arguments: --bogus")
