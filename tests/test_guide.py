"""The instructor guide's commands, taken from assignments/README.md and run as written (so the two cannot drift).

Sections 2 (the secret), 3 (generate), 5 (the exchange: its config lines, ``release_assignment``, the
students' ``fetch_assignment`` and ``submit`` with ``--course`` and ``--student``), 6 (the ``collect``
loop), 7 (autograde), 9 (feedback) and 10 (export) are read out of the guide's code blocks and inline
commands and run by ``bash`` in a temporary course folder, with two students: *good* types the
instructor's solutions into the fetched notebook, *blank* hands it back untouched. Only what the guide
leaves to the reader is filled in: the exchange folder (a temporary one: "any path works"), each
student's id and home folder. To cost little, the course holds two assignments: ``01_fk_ik``, released
and handed in, and ``02_fields``, which nobody submits; the guide's ``"*"`` and its loop over the
course's assignments run as written, and the loop collects the one and prints the guide's "No
submissions" line for the other. What it checks: every command
succeeds, ``grades.csv`` has the good student's every automatic point and the blank one's 0, and every
warning printed on the way is one the guide explains.
"""

from __future__ import annotations

import csv
import os
import pathlib
import re
import shutil
import subprocess
import sys

import nbformat
from installed import require
from warm_commands import warm_programs

require("nbgrader")

ROOT = pathlib.Path(__file__).resolve().parents[1]
GUIDE = ROOT / "assignments" / "README.md"
ASSIGNMENT = "01_fk_ik"
UNSUBMITTED = "02_fields"  # in the course (generated), never released, handed in by nobody
MARKER = re.compile(r"^[ \t]*### (BEGIN|END) SOLUTION[ \t]*(\n|$)", re.M)
SECRET = "the guide test's grading secret"
# the warnings the guide explains, each quoted there as it is printed
EXPLAINED = ("Attribute 'checksum' for cell", "claims to be submitted by", "cheating attempt?", "No submissions of")


def sections() -> dict[str, str]:
    """{"2": text of "## 2. ...", ...}: the guide's numbered sections."""
    parts = re.split(r"^## (\d+)\. .*$", GUIDE.read_text(encoding="utf-8"), flags=re.M)
    return dict(zip(parts[1::2], parts[2::2], strict=True))


def blocks(text: str, language: str) -> list[str]:
    return re.findall(rf"^[ \t]*```{language}\n(.*?)^[ \t]*```", text, flags=re.M | re.S)


def dedent_block(block: str) -> str:
    lines = block.splitlines()
    indent = min(len(line) - len(line.lstrip()) for line in lines if line.strip())
    return "\n".join(line[indent:] for line in lines) + "\n"


def guide_commands() -> dict[str, str]:
    """The commands each step runs, as the guide spells them."""
    s = sections()
    exchange = s["5"].split("- **An nbgitpuller link**")[0]
    (student,) = [dedent_block(b) for b in blocks(exchange, "bash")]
    (config,) = [dedent_block(b) for b in blocks(exchange, "python")]
    inline = re.findall(r"`([^`\n]+)`", re.sub(r"```.*?```", "", exchange, flags=re.S))
    admin = next(c for c in inline if c.startswith("mkdir -p "))
    release = next(c for c in inline if c.startswith("nbgrader release_assignment "))
    (collect,) = [dedent_block(b) for b in blocks(s["6"], "bash")]
    return {
        "secret": dedent_block(blocks(s["2"], "bash")[0]),
        "generate": dedent_block(blocks(s["3"], "bash")[0]),
        "admin": admin,
        "config": config,
        "release": release,
        "fetch": next(line for line in student.splitlines() if "fetch_assignment" in line),
        "submit": next(line for line in student.splitlines() if "nbgrader submit" in line),
        "collect": collect,
        "autograde": dedent_block(blocks(s["7"], "bash")[0]),
        "feedback": dedent_block(blocks(s["9"], "bash")[0]),
        "export": dedent_block(blocks(s["10"], "bash")[0]),
    }


def test_the_guide_explains_every_warning_this_test_accepts():
    text = GUIDE.read_text(encoding="utf-8")
    assert all(warning in text for warning in EXPLAINED)


def test_the_guide_followed_as_written_reaches_grades_csv(tmp_path):
    commands = guide_commands()
    course = tmp_path / "scara-course" / "assignments"
    course.mkdir(parents=True)
    shutil.copy(ROOT / "assignments" / "nbgrader_config.py", course)
    for assignment in (ASSIGNMENT, UNSUBMITTED):
        shutil.copytree(ROOT / "assignments" / "source" / assignment, course / "source" / assignment)
    exchange = tmp_path / "exchange"
    base = {k: v for k, v in os.environ.items() if not k.startswith(("JUPYTER_", "SCARA_COURSE_"))}
    base.update(PATH=str(pathlib.Path(sys.executable).parent) + os.pathsep + base.get("PATH", ""), PYTHONUNBUFFERED="1")
    instructor = tmp_path / "instructor"
    instructor.mkdir()
    # each `nbgrader ...` forked from a process that has imported nbgrader (tests/warm_commands.py): the
    # command line as written, read by bash, in its folder and environment; 2 CPU-s of imports once, not 13 times
    with warm_programs(dict(base, HOME=str(instructor))) as base:
        _follow_the_guide(commands, course, exchange, base, instructor, tmp_path)


def _follow_the_guide(commands, course, exchange, base, instructor, tmp_path):
    printed = []

    def run(step: str, cwd: pathlib.Path, home: pathlib.Path, **fill: str) -> str:
        command = commands[step].replace("/srv/nbgrader/exchange", str(exchange))
        for placeholder, value in fill.items():
            command = command.replace(placeholder, value)
        done = subprocess.run(
            ["bash", "-e", "-c", command],
            cwd=cwd,
            env=dict(base, HOME=str(home)),
            capture_output=True,
            text=True,
            timeout=900,
        )
        assert done.returncode == 0, f"{command!r} failed:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
        printed.append((command, done.stdout + done.stderr))
        return done.stdout + done.stderr

    config = commands["config"].replace("/srv/nbgrader/exchange", str(exchange))
    run("secret", course, instructor)
    run("generate", course, instructor)
    run("admin", course, instructor)
    with open(course / "nbgrader_config.py", "a", encoding="utf-8") as handle:  # "add these two lines ... here"
        handle.write("\n" + config)
    run("release", course, instructor)
    source = nbformat.read(str(course / "source" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb"), as_version=4)
    solutions = {
        c.metadata["nbgrader"]["grade_id"]: MARKER.sub("", c.source)
        for c in source.cells
        if c.metadata.get("nbgrader", {}).get("solution") and not c.metadata["nbgrader"]["grade_id"].endswith("-work")
    }
    for student in ("good", "blank"):
        home = tmp_path / "students" / student
        (home / ".jupyter").mkdir(parents=True)
        (home / ".jupyter" / "nbgrader_config.py").write_text(config)  # "... and in each student's"
        work = home / "work"
        work.mkdir()
        run("fetch", work, home)
        path = work / ASSIGNMENT / f"{ASSIGNMENT}.ipynb"
        if student == "good":  # what the student types
            nb = nbformat.read(str(path), as_version=4)
            for cell in nb.cells:
                cell.source = solutions.get(cell.metadata.get("nbgrader", {}).get("grade_id"), cell.source)
            nbformat.write(nb, str(path))
        run("submit", work, home, **{"<their student id>": student})
    collected = run("collect", course, instructor)
    assert f"No submissions of '{UNSUBMITTED}'" in collected and collected.count("No submissions of") == 1
    run("autograde", course, instructor)
    run("feedback", course, instructor)
    run("export", course, instructor)
    assert (course / "feedback" / "good" / ASSIGNMENT / f"{ASSIGNMENT}.html").exists()

    with open(course / "grades.csv", newline="", encoding="utf-8") as handle:
        table = list(csv.DictReader(handle))
    # the export has a row per student and assignment: the one nobody submitted scores 0 for both
    assert {(row["assignment"], row["student_id"]) for row in table if row["assignment"] == UNSUBMITTED} <= {
        (UNSUBMITTED, "good"),
        (UNSUBMITTED, "blank"),
    }
    assert all(float(row["score"]) == 0 for row in table if row["assignment"] == UNSUBMITTED)
    rows = {row["student_id"]: row for row in table if row["assignment"] == ASSIGNMENT}
    automatic = sum(
        c.metadata["nbgrader"]["points"]
        for c in source.cells
        if c.cell_type == "code" and c.metadata.get("nbgrader", {}).get("grade")
    )
    written = sum(
        c.metadata["nbgrader"]["points"]
        for c in source.cells
        if c.cell_type == "markdown" and c.metadata.get("nbgrader", {}).get("grade")
    )
    assert set(rows) == {"good", "blank"}
    for student, score in (("good", automatic), ("blank", 0)):
        row = rows[student]
        assert row["assignment"] == ASSIGNMENT
        assert float(row["raw_score"]) == float(row["score"]) == score, row  # the written answers: not graded yet
        assert float(row["max_score"]) == automatic + written, row
    warnings = [  # one log record may span lines ("[CollectApp | WARNING] \n    ... claims to be submitted by")
        (command, record)
        for command, text in printed
        for record in re.split(r"\n(?=\[\w+ \| )", text)
        if re.search(r"\bWARNING\b|Warning:", record) and not any(w in record for w in EXPLAINED)
    ]
    assert not warnings, warnings[:5]
