"""Run one submitted notebook's tests in a fresh ``python`` process: the job, the process, the results."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field

from scara_course.course.grading import _forkserver
from scara_course.course.grading._secret import SECRET_VARIABLE, read_secret
from scara_course.errors import GradingSecretError

TEST_ID = re.compile(r"^(?P<question>.+?)-tests(?:-.+)?$")
ANSWER_ID = re.compile(r"^(?P<question>.+?)-answer$")


def _nbgrader(cell) -> dict:
    return cell.get("metadata", {}).get("nbgrader", {}) or {}


def question_of(grade_id: str) -> str | None:
    """``a1-q2`` for ``a1-q2-tests``, ``a1-q2-tests-edges`` or ``a1-q2-answer``; None for other ids."""
    match = TEST_ID.match(grade_id) or ANSWER_ID.match(grade_id)
    return match["question"] if match else None


def build_job(source, submitted, *, timeout: float, max_output: int, cpu_timeout: float = 0) -> dict:
    """The cells the grading process runs, in the source notebook's order.

    Setup cells (locked code cells that are neither answers nor tests) and test cells come from
    the source notebook; each answer's source comes from the submission (found by grade id; a
    missing answer is empty), its allowances from the source notebook's answer cell. A solution
    cell whose grade id is not ``...-answer`` (``a2-q4-work``: the student's own computation for a
    written answer, where the library may be used freely, worth no points) is listed as ``work``:
    the grading process never runs it, and only reads which names it binds, to tell an answer that
    uses one of them where it came from.
    """
    answers = {}
    for cell in submitted.cells:
        meta = _nbgrader(cell)
        if cell.cell_type == "code" and meta.get("solution") and meta.get("grade_id"):
            answers[meta["grade_id"]] = cell.source
    cells = []
    for cell in source.cells:
        meta = _nbgrader(cell)
        if cell.cell_type != "code" or not meta:
            continue
        grade_id = meta.get("grade_id", "")
        if meta.get("solution") and not ANSWER_ID.match(grade_id):
            cells.append({"kind": "work", "id": grade_id, "source": answers.get(grade_id, "")})
        elif meta.get("solution"):
            allow = cell.get("metadata", {}).get("scara_course", {}).get("allow", [])
            cells.append({"kind": "answer", "id": grade_id, "source": answers.get(grade_id, ""), "allow": allow})
        elif meta.get("grade"):
            cells.append({"kind": "test", "id": grade_id, "source": cell.source})
        elif meta.get("locked"):
            cells.append({"kind": "setup", "id": grade_id, "source": cell.source})
    return {"cells": cells, "timeout": timeout, "max_output": max_output, "cpu_timeout": cpu_timeout}


@dataclass
class Outcome:
    """What the grading process said about one notebook: per test cell, per answer."""

    tests: dict = field(default_factory=dict)
    answers: dict = field(default_factory=dict)
    seconds: float = 0.0
    stopped: str | None = None


def run(
    job: dict,
    *,
    python: str = sys.executable,
    course_root=None,
    startup_timeout: float = 60,
    extra_env: dict | None = None,
    fork: bool = True,
) -> Outcome:
    """Run the job in a new process and read its results (cells it never finished are missing).

    The process is forked from this process's grading zygote (:mod:`._forkserver`) when ``fork`` and
    there can be one, else a plain ``python -m scara_course.course.grading._child``: the same job, the
    same results.
    """
    import time

    env = {k: v for k, v in os.environ.items() if k != SECRET_VARIABLE}
    try:
        env[SECRET_VARIABLE] = read_secret(course_root).decode()
    except GradingSecretError:
        pass  # the tests that need it fail with the message saying how to set one
    outcome = Outcome()
    with tempfile.TemporaryDirectory(prefix="scara-grading-") as folder:
        env.update(MPLBACKEND="Agg", SCARA_COURSE_STUDENT_DIR=folder, **(extra_env or {}))
        job_path, results_path = os.path.join(folder, "job.json"), os.path.join(folder, "results.jsonl")
        with open(job_path, "w", encoding="utf-8") as handle:
            json.dump(job, handle)
        budget = startup_timeout + job["timeout"] * max(1, len(job["cells"]))
        start = time.perf_counter()
        server = _forkserver.server_for(python, env) if fork else None
        returncode, stderr = _forked(server, [job_path, results_path], folder, env, budget) if server else (None, None)
        if stderr is None:  # no zygote, or it could not take the job: a plain process
            if os.path.exists(results_path):
                os.unlink(results_path)
            returncode, stderr = _plain(python, [job_path, results_path], folder, env, budget)
        if returncode is None:
            outcome.stopped = f"the grading process ran longer than {budget:g} s and was stopped"
        outcome.seconds = time.perf_counter() - start
        if returncode and outcome.stopped is None:
            tail = stderr.strip().splitlines()[-3:]
            outcome.stopped = f"the grading process ended with code {returncode}: " + " | ".join(tail)
        if os.path.exists(results_path):
            with open(results_path, encoding="utf-8") as handle:
                for line in handle:
                    record = json.loads(line)
                    (outcome.tests if record["kind"] == "test" else outcome.answers)[record["id"]] = record
    return outcome


def _plain(python: str, args: list, folder: str, env: dict, budget: float) -> tuple[int | None, str]:
    """(exit code or None when stopped after ``budget`` s, standard error) of a new ``python`` process."""
    process = subprocess.Popen(
        [python, "-m", "scara_course.course.grading._child", *args],
        cwd=folder,
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,  # a process group of its own, as a forked one has
    )
    try:
        _, stderr = process.communicate(timeout=budget)
    except subprocess.TimeoutExpired:
        _forkserver._kill(process.pid)  # the group: the process and anything it started
        _, stderr = process.communicate()
        return None, stderr
    return process.returncode, stderr


def _forked(server, args: list, folder: str, env: dict, budget: float) -> tuple[int | None, str | None]:
    """The same from the zygote; (None, None) when it could not take the job (nothing ran)."""
    out_path, err_path = os.path.join(folder, "stdout.txt"), os.path.join(folder, "stderr.txt")
    with open(out_path, "wb") as out, open(err_path, "wb") as err:
        try:
            returncode = server.run(args, cwd=folder, env=env, stdout=out.fileno(), stderr=err.fileno(), timeout=budget)
        except OSError:
            return None, None
    with open(err_path, encoding="utf-8", errors="replace") as handle:
        return returncode, handle.read()
