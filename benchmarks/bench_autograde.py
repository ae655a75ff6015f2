"""What the fresh grading process costs: ``nbgrader autograde`` of a class, without and with it.

Usage (from a clone, with ``pip install -e '.[test]'``)::

    nice -n 10 python benchmarks/bench_autograde.py --students 30     # the whole class, all the assignments

Builds two temporary course directories from ``assignments/`` (``generate_assignment``) that differ
only in ``nbgrader_config.py``: *after* is the repository's config as it stands (``ExecuteAnswers``,
nbgrader's ``Execute`` without the test cells, then ``GradeInFreshProcess``); *before* has nbgrader's
``Execute`` back and ``GradeInFreshProcess`` taken out (Execute + SaveAutoGrades, as before issue 23).
Both get the same class: a mix of submissions like a real one, each student's notebook a little
different from the others' (a comment and a written answer of their own):

- 6 in 10 hand in the instructor's solutions (every check and hidden test runs to the end: the
  slowest honest submissions);
- 2 in 10 write the same maths their own way (``UNUSUAL`` of tests/graded_course.py: other
  names, loops, helpers) for assignments 1 to 3, the solutions for 4 to 6;
- 1 in 10 misses one edge case (``PARTIAL`` of tests/graded_course.py: assignment 1's inverse
  kinematics), the solutions elsewhere;
- 1 in 10 hands the releases back untouched.

The ungraded work cells (``aN-qK-work``, a student's own computation for a written answer) are
left as released in every submission: they would cost ``Execute`` the same time in both runs and
the fresh process does not run them, so leaving them out makes the ratio an upper bound.

Then, assignment by assignment, it autogrades the class with both configs *at the same time*
(two ``nbgrader autograde`` processes side by side, so the machine's load is the same for both)
and prints one row per assignment as soon as both are done: wall time and the CPU time of nbgrader
and everything it started (``os.wait4``: the process tree's own, not the machine's), the ratios
after / before, and the seconds ``GradeInFreshProcess`` logged per notebook. The target: after at
most 2x before.
"""

from __future__ import annotations

import argparse
import copy
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

import nbformat

ROOT = pathlib.Path(__file__).resolve().parents[1]
COURSE = ROOT / "assignments"
MARKER = re.compile(r"^[ \t]*### (BEGIN|END) SOLUTION[ \t]*(\n|$)", re.M)
STEP = '    "scara_course.course.grading.GradeInFreshProcess",\n'
EXECUTE = ('"scara_course.course.grading.ExecuteAnswers"', '"nbgrader.preprocessors.Execute"')
FRESH_LOG = re.compile(r"Graded (\S+) in a fresh process in ([0-9.]+) s")
sys.path.insert(0, str(ROOT / "tests"))


def _env() -> dict:
    # nbgrader runs alembic (the gradebook's migrations) by name: this interpreter's scripts first on PATH
    path = str(pathlib.Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", "")
    return dict(
        os.environ,
        PATH=path,
        PYTHONUNBUFFERED="1",
        JUPYTER_PREFER_ENV_PATH="1",
        SCARA_COURSE_GRADING_SECRET="benchmark",
    )


def nbgrader(course: pathlib.Path, *args: str) -> None:
    done = subprocess.run(
        [sys.executable, "-m", "nbgrader", *args], cwd=course, env=_env(), capture_output=True, text=True
    )
    if done.returncode:
        raise SystemExit(f"nbgrader {' '.join(args)} failed:\n{done.stderr[-3000:]}")


def grade_id(cell) -> str:
    return cell.metadata.get("nbgrader", {}).get("grade_id", "")


def kind_of(k: int) -> str:
    return ("good", "unusual", "good", "partial", "good", "blank", "good", "unusual", "good", "good")[k % 10]


def submission(release, source, kind: str, k: int):
    """Student k's notebook: the release with the answers of their kind, and a touch of their own."""
    from graded_course import PARTIAL, UNUSUAL

    nb = nbformat.from_dict(copy.deepcopy(release))
    if kind == "blank":
        return nb
    answers = {
        grade_id(c): MARKER.sub("", c.source)
        for c in source.cells
        if c.metadata.get("nbgrader", {}).get("solution") and not grade_id(c).endswith("-work")
    }
    answers.update({"unusual": UNUSUAL, "partial": PARTIAL}.get(kind, {}))
    for cell in nb.cells:
        if grade_id(cell) in answers:
            own = f"# student{k:02d}\n" if cell.cell_type == "code" else f"(student{k:02d}) "
            cell.source = own + answers[grade_id(cell)]
    return nb


def make_course(folder: pathlib.Path, students: int, fresh: bool) -> pathlib.Path:
    course = folder / ("after" if fresh else "before")
    course.mkdir()
    config = (COURSE / "nbgrader_config.py").read_text()
    if STEP not in config or EXECUTE[0] not in config:
        raise SystemExit("assignments/nbgrader_config.py does not list ExecuteAnswers and GradeInFreshProcess")
    before = config.replace(STEP, "").replace(*EXECUTE)  # nbgrader's Execute, then SaveAutoGrades
    (course / "nbgrader_config.py").write_text(config if fresh else before)
    shutil.copytree(COURSE / "source", course / "source", ignore=shutil.ignore_patterns("my_scara.py", ".*"))
    nbgrader(course, "generate_assignment", "*")
    for source_path in sorted((course / "source").glob("*/*.ipynb")):
        assignment = source_path.parent.name
        source = nbformat.read(str(source_path), as_version=4)
        release = nbformat.read(str(course / "release" / assignment / source_path.name), as_version=4)
        for k in range(students):
            target = course / "submitted" / f"student{k:02d}" / assignment
            target.mkdir(parents=True)
            nbformat.write(submission(release, source, kind_of(k), k), str(target / source_path.name))
    return course


def autograde_side_by_side(courses: dict, assignment: str) -> dict:
    """Both configs' ``nbgrader autograde ASSIGNMENT`` at once: {fresh: (wall, cpu, fresh-process seconds)}."""
    logs, procs, started = {}, {}, {}
    for fresh, course in courses.items():
        logs[fresh] = open(course / f"autograde-{assignment}.log", "w+")
        started[fresh] = time.perf_counter()
        procs[fresh] = subprocess.Popen(
            [sys.executable, "-m", "nbgrader", "autograde", assignment],
            cwd=course,
            env=_env(),
            stdout=logs[fresh],
            stderr=subprocess.STDOUT,
        )
    out, pending = {}, dict(procs)
    while pending:
        pid, status, usage = os.wait4(-1, 0)  # the child's rusage includes the kernels and processes it waited for
        fresh = next((f for f, p in pending.items() if p.pid == pid), None)
        if fresh is None:
            continue
        wall = time.perf_counter() - started[fresh]
        procs[fresh].returncode = os.waitstatus_to_exitcode(status)
        del pending[fresh]
        logs[fresh].seek(0)
        text = logs[fresh].read()
        logs[fresh].close()
        if procs[fresh].returncode:
            raise SystemExit(
                f"nbgrader autograde {assignment} ({'after' if fresh else 'before'}) failed:\n{text[-3000:]}"
            )
        seconds = [float(s) for _, s in FRESH_LOG.findall(text)]
        out[fresh] = (wall, usage.ru_utime + usage.ru_stime, seconds)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=30)
    parser.add_argument("--assignments", nargs="*", help="assignment ids (default: all in assignments/source)")
    args = parser.parse_args()
    ids = args.assignments or sorted(p.name for p in (COURSE / "source").iterdir() if (p / f"{p.name}.ipynb").exists())
    mix = {
        kind: sum(kind_of(k) == kind for k in range(args.students)) for kind in ("good", "unusual", "partial", "blank")
    }
    load = os.getloadavg()
    print(
        f"nbgrader autograde, {args.students} students x {len(ids)} assignments "
        f"({args.students * len(ids)} notebooks per run; students: "
        + ", ".join(f"{n} {kind}" for kind, n in mix.items())
        + f"); {os.cpu_count()} cores, load average at the start {load[0]:.1f} {load[1]:.1f} {load[2]:.1f}",
        flush=True,
    )
    totals = {False: [0.0, 0.0], True: [0.0, 0.0]}
    fresh_seconds: list[float] = []
    with tempfile.TemporaryDirectory(prefix="bench-autograde-") as folder:
        folder = pathlib.Path(folder)
        courses = {fresh: make_course(folder, args.students, fresh) for fresh in (False, True)}
        print(
            "| assignment | wall before | wall after | ratio | CPU before | CPU after | ratio | "
            "fresh process per notebook (mean, max) | load (1 min) |"
        )
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|", flush=True)
        for assignment in ids:
            result = autograde_side_by_side(courses, assignment)
            (wb, cb, _), (wa, ca, seconds) = result[False], result[True]
            for fresh in (False, True):
                totals[fresh][0] += result[fresh][0]
                totals[fresh][1] += result[fresh][1]
            fresh_seconds += seconds
            mean = sum(seconds) / len(seconds) if seconds else float("nan")
            print(
                f"| `{assignment}` | {wb:.0f} s | {wa:.0f} s | {wa / wb:.2f}x | {cb:.0f} s | {ca:.0f} s | "
                f"{ca / cb:.2f}x | {mean:.1f} s, {max(seconds, default=float('nan')):.1f} s | "
                f"{os.getloadavg()[0]:.1f} |",
                flush=True,
            )
    (wb, cb), (wa, ca) = totals[False], totals[True]
    mean = sum(fresh_seconds) / len(fresh_seconds) if fresh_seconds else float("nan")
    print(
        f"| **all {len(ids)}** | {wb:.0f} s | {wa:.0f} s | {wa / wb:.2f}x | {cb:.0f} s | {ca:.0f} s | "
        f"{ca / cb:.2f}x | {mean:.1f} s, {max(fresh_seconds, default=float('nan')):.1f} s | |"
    )
    print(
        f"load average at the end {' '.join(f'{x:.1f}' for x in os.getloadavg())}; "
        f"the fresh process logged {sum(fresh_seconds):.0f} s of wall over {len(fresh_seconds)} notebooks"
    )


if __name__ == "__main__":
    main()
