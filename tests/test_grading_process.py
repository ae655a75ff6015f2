"""The grading process on its own (no nbgrader run): what it runs, what it skips, what it says.

tests/test_nbgrader.py and tests/test_grading_cheats.py grade whole classes with real nbgrader;
these tests hold the parts of the step that a whole class would take minutes to show.
"""

from __future__ import annotations

import copy
import json
import os
import pathlib
import re
import sys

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


def _isolation_notebooks():
    """Two submissions graded one after the other: the first changes numpy and a module's state, the second looks."""
    setup = cell("setup", "a9-setup", "import os\nimport sys\n\nimport numpy as np")
    first = new_notebook(
        cells=[
            setup,
            cell(
                "test",
                "a9-q1-tests",
                "np.linalg.norm = lambda *args, **kwargs: 42.0\nsys.modules['json'].left_behind = True\n"
                "assert np.linalg.norm([3.0, 4.0]) == 42.0\nprint(os.getpid(), os.getppid(), os.getpgid(0))",
            ),
        ]
    )
    second = new_notebook(
        cells=[
            setup,
            cell(
                "test",
                "a9-q1-tests",
                "assert np.linalg.norm([3.0, 4.0]) == 5.0\nassert not hasattr(sys.modules['json'], 'left_behind')\n"
                "print(os.getpid(), os.getppid(), os.getpgid(0))",
            ),
        ]
    )
    return first, second


def test_a_forked_grading_process_sees_nothing_a_previous_one_changed():
    """Two grading processes forked from one zygote (:mod:`._forkserver`): the second sees a genuine
    ``numpy.linalg.norm`` and no state the first left, and each has its own process group."""
    from scara_course.course.grading import _forkserver

    first, second = _isolation_notebooks()
    seen = []
    for nb in (first, second):
        outcome = _runner.run(_runner.build_job(nb, nb, timeout=30, max_output=1000), extra_env=ENV)
        record = outcome.tests["a9-q1-tests"]
        assert outcome.stopped is None and record["error"] is None, record["error"]
        seen.append([int(n) for n in record["stdout"].split()])
    (a_pid, a_parent, a_group), (b_pid, b_parent, b_group) = seen
    zygotes = {server.process.pid for server in _forkserver._SERVERS.values()}
    assert a_parent == b_parent and a_parent in zygotes  # both forked from this process's zygote
    assert a_pid != b_pid and (a_group, b_group) == (a_pid, b_pid)  # each its own process group


def test_without_fork_the_grading_process_is_a_new_python_with_the_same_results():
    first, second = _isolation_notebooks()
    for nb in (first, second):
        outcome = _runner.run(_runner.build_job(nb, nb, timeout=30, max_output=1000), extra_env=ENV, fork=False)
        record = outcome.tests["a9-q1-tests"]
        assert outcome.stopped is None and record["error"] is None, record["error"]
        pid, parent, group = (int(n) for n in record["stdout"].split())
        assert parent == os.getpid() and group == pid


def test_a_forked_grading_process_that_outlives_its_budget_is_stopped_with_what_it_finished():
    """A test cell that swallows the cell time limit (``except BaseException``, waiting: it costs no CPU) is
    stopped at the process's budget (the start-up allowance plus the cells' limits: its process group
    killed); the cell before keeps its result."""
    source = new_notebook(
        cells=[
            cell("test", "a9-q1-tests", "print('done')"),
            cell(
                "test",
                "a9-q2-tests",
                "import time\n\nwhile True:\n    try:\n        time.sleep(10)\n    except BaseException:\n        pass",
            ),
        ]
    )
    job = _runner.build_job(source, source, timeout=0.25, max_output=1000)
    outcome = _runner.run(job, extra_env=ENV, startup_timeout=1)
    assert outcome.stopped == "the grading process ran longer than 1.5 s and was stopped", outcome.stopped
    assert outcome.tests["a9-q1-tests"]["stdout"] == "done\n"
    assert "a9-q2-tests" not in outcome.tests


def test_the_grading_zygote_ends_with_the_process_that_started_it_and_takes_its_children(tmp_path):
    """The zygote's standard input is a pipe from the grading run: closed (the run ended or was killed), the
    zygote kills the grading process it forked, still in its cell, and exits."""
    import threading
    import time

    from scara_course.course.grading import _forkserver

    env = dict(os.environ, **ENV)
    server = _forkserver.ForkServer(sys.executable, env)
    job = {"cells": [{"kind": "test", "id": "a9-q1-tests", "source": "import time\n\ntime.sleep(60)"}]}
    (tmp_path / "job.json").write_text(json.dumps(dict(job, timeout=60, max_output=1000)))
    args, codes = [str(tmp_path / "job.json"), str(tmp_path / "results.jsonl")], []
    with open(os.devnull, "wb") as sink:

        def grade():
            codes.append(
                server.run(args, cwd=str(tmp_path), env=env, stdout=sink.fileno(), stderr=sink.fileno(), timeout=60)
            )

        worker = threading.Thread(target=grade)
        worker.start()
        time.sleep(0.5)  # the child waits in its cell
        started = time.monotonic()
        server.close()
        worker.join(timeout=20)
    assert codes == [-9] and time.monotonic() - started < 15  # SIGKILL, long before the cell's 60 s
    assert server.process.returncode == 0


def test_a_cell_is_stopped_by_its_cpu_time_limit_when_it_spins_and_by_the_clock_when_it_waits():
    """``cpu_timeout`` stops a spinning cell after that much CPU time, however busy the machine; a cell that
    waits uses none, and the clock's ``timeout`` stops it; the next cell runs either way."""
    source = new_notebook(
        cells=[
            cell("test", "a9-q1-tests", "while True:\n    pass"),
            cell("test", "a9-q2-tests", "import time\n\ntime.sleep(30)"),
            cell("test", "a9-q3-tests", "print('still graded')"),
        ]
    )
    # the clock's 3 s leave the spin its 0.3 CPU-s on a machine at load 9 on 2 cores (a fifth of a core each)
    job = _runner.build_job(source, source, timeout=3, max_output=1000, cpu_timeout=0.3)
    outcome = _runner.run(job, extra_env=ENV)
    spin, wait, last = (outcome.tests[f"a9-q{k}-tests"] for k in (1, 2, 3))
    assert spin["error"]["evalue"] == "the cell used more than 0.3 s of CPU time and was stopped", spin["error"]
    # stopped at about its limit, not at the clock's: the kernel's CPU timer and time.process_time() differ by
    # a few per cent on a busy machine (0.279 s measured for the timer's 0.3 at load 8)
    assert 0.2 <= spin["cpu_seconds"] < 0.9
    assert wait["error"]["evalue"] == "the cell ran longer than 3 s and was stopped", wait["error"]
    assert wait["cpu_seconds"] < 0.3 and last["stdout"] == "still graded\n" and last["error"] is None
