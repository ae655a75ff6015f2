"""What the fresh grading process costs: ``nbgrader autograde`` of a class, without and with it.

Usage (from a clone, with ``pip install -e '.[test]'``)::

    python benchmarks/bench_autograde.py --students 30     # the whole class: three assignments each

Builds a temporary course directory from ``assignments/`` (``generate_assignment``), hands in the
instructor's solutions for every student (the slowest submissions: every check and hidden test
runs to the end), and autogrades the class twice with the repository's ``nbgrader_config.py``: once
with ``GradeInFreshProcess`` taken out of ``Autograde.autograde_preprocessors`` (before issue 23)
and once as configured. Prints wall time and the CPU time of nbgrader and everything it started,
and the ratio of the two runs (the target: at most 2x).
"""

from __future__ import annotations

import argparse
import copy
import os
import pathlib
import re
import resource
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


def nbgrader(course: pathlib.Path, *args: str) -> None:
    env = dict(os.environ, JUPYTER_PREFER_ENV_PATH="1", SCARA_COURSE_GRADING_SECRET="benchmark")
    done = subprocess.run(
        [sys.executable, "-m", "nbgrader", *args], cwd=course, env=env, capture_output=True, text=True
    )
    if done.returncode:
        raise SystemExit(f"nbgrader {' '.join(args)} failed:\n{done.stderr[-3000:]}")


def make_course(folder: pathlib.Path, students: int, fresh: bool) -> pathlib.Path:
    course = folder / ("after" if fresh else "before")
    course.mkdir()
    config = (COURSE / "nbgrader_config.py").read_text()
    if STEP not in config:
        raise SystemExit("assignments/nbgrader_config.py does not list GradeInFreshProcess")
    (course / "nbgrader_config.py").write_text(config if fresh else config.replace(STEP, ""))
    shutil.copytree(COURSE / "source", course / "source", ignore=shutil.ignore_patterns("my_scara.py", ".*"))
    nbgrader(course, "generate_assignment", "*")
    for source_path in sorted((course / "source").glob("*/*.ipynb")):
        assignment = source_path.parent.name
        source = nbformat.read(str(source_path), as_version=4)
        release = nbformat.read(str(course / "release" / assignment / source_path.name), as_version=4)
        solutions = {
            c.metadata["nbgrader"]["grade_id"]: MARKER.sub("", c.source)
            for c in source.cells
            if c.metadata.get("nbgrader", {}).get("solution")
        }
        handed_in = nbformat.from_dict(copy.deepcopy(release))
        for cell in handed_in.cells:
            cell.source = solutions.get(cell.metadata.get("nbgrader", {}).get("grade_id"), cell.source)
        for k in range(students):
            target = course / "submitted" / f"student{k:02d}" / assignment
            target.mkdir(parents=True)
            nbformat.write(handed_in, str(target / source_path.name))
    return course


def autograde(course: pathlib.Path) -> tuple[float, float]:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    nbgrader(course, "autograde", "*")
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=30)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-autograde-") as folder:
        folder = pathlib.Path(folder)
        courses = {fresh: make_course(folder, args.students, fresh) for fresh in (False, True)}
        results = {fresh: autograde(courses[fresh]) for fresh in (False, True)}
    notebooks = 3 * args.students
    print(f"nbgrader autograde, {args.students} students x 3 assignments ({notebooks} notebooks, the solutions):")
    print("| run | wall | CPU (nbgrader and its children) | wall per notebook |")
    print("|---|---:|---:|---:|")
    for fresh, label in ((False, "Execute only (before)"), (True, "Execute + GradeInFreshProcess (after)")):
        wall, cpu = results[fresh]
        print(f"| {label} | {wall:.0f} s | {cpu:.0f} s | {wall / notebooks:.1f} s |")
    print(
        f"| ratio after / before | {results[True][0] / results[False][0]:.2f}x | "
        f"{results[True][1] / results[False][1]:.2f}x | |"
    )


if __name__ == "__main__":
    main()
