"""Student versions of the assignments: no solution or hidden test survives, the checks stay."""

from __future__ import annotations

import json
import pathlib
import re
import sys

import nbformat
import pytest

from scara_course import InputValueError
from scara_course.course.assignments import count_calls, make_assignments, student_version

ROOT = pathlib.Path(__file__).resolve().parents[1]
SOURCE = ROOT / "assignments" / "source"
NOTEBOOKS = sorted(SOURCE.glob("*/*.ipynb"))
MARKERS = ("BEGIN SOLUTION", "END SOLUTION", "BEGIN HIDDEN TESTS", "END HIDDEN TESTS")
UNCHECKED = ("04_minima", "06_capstone", "07_motion")  # assignments whose test cells call no course check


def meta(cell) -> dict:
    return cell.metadata.get("nbgrader", {})


def split(cell) -> tuple[list[str], list[str]]:
    """(hidden, visible) stripped lines of a cell: hidden are solution and hidden-test lines."""
    if meta(cell).get("solution") and not any(m in cell.source for m in MARKERS):
        return [line.strip() for line in cell.source.splitlines()], []  # a whole-cell (written) answer
    hidden, visible, inside = [], [], False
    for line in cell.source.splitlines():
        if "### BEGIN " in line:
            inside = True
        elif "### END " in line:
            inside = False
        else:
            (hidden if inside else visible).append(line.strip())
    return hidden, visible


def secret_lines(nb) -> set[str]:
    """Solution and hidden-test lines of an instructor notebook that appear nowhere else in it."""
    hidden, visible = set(), set()
    for cell in nb.cells:
        h, v = split(cell)
        hidden.update(h)
        visible.update(v)
    return hidden - visible - {""}


@pytest.fixture(scope="module")
def students(tmp_path_factory):
    dest = tmp_path_factory.mktemp("release")
    written = make_assignments(SOURCE, dest)
    return {p.name: nbformat.read(str(p), as_version=4) for p in written}


def test_one_student_version_per_source_notebook(students):
    assert sorted(students) == [p.name for p in NOTEBOOKS] and len(students) >= 3


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_source_notebooks_carry_nbgrader_metadata(path):
    nb = nbformat.read(str(path), as_version=4)
    ids, solutions, tests = [], 0, 0
    for cell in nb.cells:
        m = meta(cell)
        assert m.get("schema_version") == 3, cell.source[:60]
        ids.append(m["grade_id"])
        if any(marker in cell.source for marker in MARKERS[:2]):
            assert m["solution"] and not m["grade"], cell.source[:60]
        if any(marker in cell.source for marker in MARKERS[2:]):
            assert m["grade"] and not m["solution"] and m["points"] > 0, cell.source[:60]
        solutions += bool(m.get("solution"))
        tests += bool(m.get("grade")) and cell.cell_type == "code"
    assert len(ids) == len(set(ids))  # grade ids are unique
    assert solutions >= 3 and tests >= 2
    from nbgrader.nbgraderformat import MetadataValidator

    MetadataValidator().validate_nb(nb)  # nbgrader's own schema check


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_no_solution_or_hidden_test_survives(path, students):
    source = nbformat.read(str(path), as_version=4)
    secrets = secret_lines(source)
    assert len(secrets) >= 5  # the test below has something to look for
    text = nbformat.writes(students[path.name])
    for marker in MARKERS:
        assert marker not in text
    for line in secrets:
        assert line not in text, line


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_check_cells_and_stubs_are_in_place(path, students):
    source = nbformat.read(str(path), as_version=4)
    student = students[path.name]
    assert [meta(c)["grade_id"] for c in student.cells] == [meta(c)["grade_id"] for c in source.cells]
    for before, after in zip(source.cells, student.cells, strict=True):
        m = meta(before)
        if m.get("grade") and before.cell_type == "code":  # a test cell: its visible part is kept verbatim
            visible = re.sub(r"### BEGIN HIDDEN TESTS.*?### END HIDDEN TESTS\n?", "", before.source, flags=re.S)
            assert after.source.strip() == visible.strip()
            hidden_only = after.source.startswith("# hidden: ") and "\n" not in after.source.strip()
            assert "check_" in after.source or "assert" in after.source.lower() or hidden_only, after.source
        elif m.get("solution"):
            stub = "raise NotImplementedError()" if before.cell_type == "code" else "YOUR ANSWER HERE"
            assert stub in after.source
        else:
            assert after.source == before.source
    checks = [c for c in student.cells if meta(c).get("grade") and "check_" in c.source]
    # 04's questions (stuck test, walk, floating points), 07's (rest-to-rest time, mass matrix, limits) and the
    # capstone have no check in the course's notebooks: their test cells assert against the library's own numbers
    assert len(checks) >= (0 if path.stem in UNCHECKED else 2)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_student_versions_are_clean_and_fail_their_tests(path, students, capsys):
    """No outputs; run in order, each unanswered test cell reports and fails (an assert), never crashes."""
    student = students[path.name]
    namespace: dict = {}
    failed = 0
    for cell in student.cells:
        if cell.cell_type != "code":
            continue
        assert cell.outputs == [] and cell.execution_count is None
        try:
            exec(compile(cell.source, path.name, "exec"), namespace)
        except (AssertionError, NotImplementedError, NameError):
            failed += meta(cell).get("grade", False)
    # every test cell with visible tests fails; one whose tests are all hidden is a comment in the release
    tests = sum(
        1
        for c in student.cells
        if c.cell_type == "code" and meta(c).get("grade") and not c.source.startswith("# hidden: ")
    )
    assert failed == tests
    if path.stem not in UNCHECKED:  # those without a course check (see above)
        assert "not attempted yet" in capsys.readouterr().out


def test_errors_name_the_argument(tmp_path):
    with pytest.raises(InputValueError, match="src"):
        make_assignments(tmp_path / "missing", tmp_path / "out")
    with pytest.raises(InputValueError, match="no notebook"):
        make_assignments(tmp_path, tmp_path / "out")
    with pytest.raises(InputValueError, match=r"dest .* source folder"):
        make_assignments(SOURCE, SOURCE)
    (tmp_path / "file").write_text("x")
    with pytest.raises(InputValueError, match=r"dest .* is a file"):
        make_assignments(SOURCE, tmp_path / "file")


def test_a_solution_outside_a_solution_cell_is_refused_and_nothing_written(tmp_path):
    nb = nbformat.read(str(NOTEBOOKS[0]), as_version=4)
    leaky = next(c for c in nb.cells if "### BEGIN SOLUTION" in c.source)
    leaky.metadata["nbgrader"]["solution"] = False
    src = tmp_path / "src"
    src.mkdir()
    nbformat.write(nb, str(src / "bad.ipynb"))
    with pytest.raises(InputValueError, match=r"bad\.ipynb"):
        make_assignments(src, tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_one_notebook_and_an_unchanged_source(tmp_path):
    before = NOTEBOOKS[0].read_bytes()
    written = make_assignments(NOTEBOOKS[0], tmp_path / "one")
    assert [p.name for p in written] == [NOTEBOOKS[0].name]
    assert NOTEBOOKS[0].read_bytes() == before
    nb = nbformat.read(str(NOTEBOOKS[0]), as_version=4)
    copy = student_version(nb)
    assert "BEGIN SOLUTION" in nbformat.writes(nb)  # the input notebook is not modified
    assert "BEGIN SOLUTION" not in nbformat.writes(copy)


def test_without_nbgrader_the_error_names_the_extra(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "nbgrader.preprocessors", None)  # import now raises ImportError
    with pytest.raises(ImportError, match=r"scara-course\[instructor\]"):
        make_assignments(SOURCE, tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_written_in_nbgraders_layout_with_mode_0644(tmp_path):
    written = make_assignments(SOURCE, tmp_path)
    assert [p.relative_to(tmp_path).as_posix() for p in written] == [
        p.relative_to(SOURCE).as_posix() for p in NOTEBOOKS
    ]
    assert all(p.parent.name == p.stem for p in written)  # release/<id>/<id>.ipynb
    assert {p.stat().st_mode & 0o777 for p in written} == {0o644}
    assert not list(tmp_path.rglob("*.tmp"))


def test_release_cells_are_locked_and_carry_checksums(students):
    from nbgrader.utils import compute_checksum

    for nb in students.values():
        for cell in nb.cells:
            m = meta(cell)
            if m.get("solution"):
                assert "editable" not in cell.metadata and cell.metadata.get("deletable") is False
            else:  # everything else is read-only in the student's notebook
                assert cell.metadata.get("editable") is False and cell.metadata.get("deletable") is False
                assert m["locked"]
            if m.get("grade") or m.get("solution") or m.get("locked"):
                assert m["checksum"] == compute_checksum(cell)  # the blank answer scores 0 automatically


def test_count_calls_counts_and_always_restores():
    def step(x):
        return x + 1

    namespace = {"step": step}

    def loop(n):
        for _ in range(n):
            namespace["step"](0)

    with count_calls(namespace, "step") as calls:
        loop(5)
    assert calls.count == 5 and namespace["step"] is step
    with pytest.raises(ZeroDivisionError), count_calls(namespace, "step"):
        loop(1 // 0)
    assert namespace["step"] is step
    with pytest.raises(InputValueError, match=r"'stepp'.*renamed"), count_calls(namespace, "stepp"):
        pass


def code_cell(source, outputs, grade=True):
    cell = nbformat.v4.new_code_cell(source)
    cell.metadata["nbgrader"] = {
        "grade": grade,
        "grade_id": "t",
        "points": 1,
        "solution": False,
        "locked": True,
        "schema_version": 3,
    }
    cell.outputs = [nbformat.from_dict(o) for o in outputs]
    return cell


def test_limit_output_size_cuts_and_scores_zero_only_when_over():
    from nbgrader.utils import determine_grade

    from scara_course.course.assignments import LimitOutputSize

    limit = LimitOutputSize(max_bytes=1000, keep=50)
    small = code_cell("print('hi')", [{"output_type": "stream", "name": "stdout", "text": "x" * 1000}])
    assert limit.preprocess_cell(small, {}, 0)[0].outputs[0].text == "x" * 1000
    assert determine_grade(small) == (1, 1)
    big = code_cell(
        "print(...)",
        [
            {"output_type": "stream", "name": "stdout", "text": "y" * 600},
            {"output_type": "stream", "name": "stdout", "text": "z" * 600},
        ],
    )
    big = limit.preprocess_cell(big, {}, 0)[0]
    assert big.outputs[0].text.startswith("y" * 50 + "\n... 1,100 characters cut ...\n")
    assert len(big.outputs[0].text) < 200
    assert big.outputs[-1].ename == "OutputLimitError" and "1,200 characters" in big.outputs[-1].evalue
    assert determine_grade(big) == (0, 1)
    answer = code_cell("def f(): ...", [{"output_type": "stream", "name": "stdout", "text": "w" * 2000}], grade=False)
    assert [o.output_type for o in limit.preprocess_cell(answer, {}, 0)[0].outputs] == ["stream"]  # cut, not failed


def test_hide_hidden_test_tracebacks_keeps_only_the_last_line():
    from scara_course.course.assignments import HideHiddenTestTracebacks

    error = {
        "output_type": "error",
        "ename": "AssertionError",
        "evalue": "wrong on the other arm",
        "traceback": ["Cell In[3], line 4", "----> 4 assert secret_check(other_arm)", "AssertionError: ..."],
    }
    hidden = code_cell(
        "assert visible()\n### BEGIN HIDDEN TESTS\nassert secret_check(other_arm)\n### END HIDDEN TESTS", [error]
    )
    step = HideHiddenTestTracebacks()
    assert step.preprocess_cell(hidden, {}, 0)[0].outputs[0].traceback == ["AssertionError: wrong on the other arm"]
    visible = code_cell("assert visible()", [error])
    assert len(step.preprocess_cell(visible, {}, 0)[0].outputs[0].traceback) == 3  # nothing to hide


# answers right everywhere but one edge case: that test cell fails (with its hidden tests), every other
# test cell of the question passes, so the student loses that cell's share only
OVERFITTED = {
    # no ValueError inside the inner edge of the annulus: the course arm (a1 = a2) has no hole
    ("01_fk_ik", "a1-q2-tests-inner-edge"): "def inverse_kinematics(p, elbow='down', a1=0.5, a2=0.5, d1=0.3):\n"
    "    x, y, z = p\n"
    "    if math.hypot(x, y) > a1 + a2 + 1e-9:\n"
    "        raise ValueError('outside the annulus')\n"
    "    cos2 = min(1.0, max(-1.0, (x * x + y * y - a1 * a1 - a2 * a2) / (2 * a1 * a2)))\n"
    "    sin2 = math.sqrt(1 - cos2 * cos2) * (1 if elbow == 'down' else -1)\n"
    "    theta1 = math.atan2(y, x) - math.atan2(a2 * sin2, a1 + a2 * cos2)\n"
    "    return np.array([theta1, math.atan2(sin2, cos2), d1 - z])",
    # the report's arm built inside the answer instead of the notebook's `arm`
    (
        "02_fields",
        "a2-q3-tests-other-arm",
    ): "def torque(q, goal, obstacles, zeta=(3.0, 2.5), eta=(0.5, 0.5), rho0=0.2):\n"
    "    course = sc.Scara()\n"
    "    here, there, total = course.origins(q), course.origins(goal), np.zeros(3)\n"
    "    for k, i in enumerate((2, 3)):\n"
    "        force = attractive_force(here[i], there[i], zeta[k])\n"
    "        for b in obstacles:\n"
    "            force = force + repulsive_force(here[i], b, eta[k], rho0)\n"
    "        total = total + course.jacobian(q, i).T @ force\n"
    "    return total",
    # a do-while loop: always one step, even with max_iters = 0 or at the goal already
    (
        "03_planner",
        "a3-q2-tests-edges",
    ): "def plan_path(start, goal, obstacles=(), alpha=1e-3, eps=None, max_iters=20_000):\n"
    "    eps = 2 * alpha if eps is None else eps\n"
    "    if eps < alpha:\n        raise ValueError('eps < alpha')\n"
    "    field = fields.make_field(goal, obstacles)\n"
    "    path = [np.asarray(start, dtype=float)]\n"
    "    while True:\n"
    "        path.append(arm.clip(descent_step(path[-1], field.torque(path[-1]), alpha)))\n"
    "        near = np.linalg.norm(joint_difference(path[-1], goal)) < eps\n"
    "        if len(path) > max_iters or near:\n"
    "            return np.array(path)",
    # the angles compared without the wrap: a full turn of theta1 counts as progress
    ("04_minima", "a4-q1-tests-edges"): "def is_stuck(path, window, progress, alpha):\n"
    "    path = np.asarray(path, dtype=float)\n"
    "    if len(path) < window + 1:\n        return False\n"
    "    return bool(np.linalg.norm(path[-1] - path[-1 - window]) < progress * window * alpha)",
    # s = (b - a) . (p - a) / |b - a|^2 with no guard: 0 / 0 on the quill at d3 = 0
    ("04_minima", "a4-q3-tests-edges"): "def floating_torque(q, obstacles, eta_body=0.5, rho0=0.2):\n"
    "    body, total = arm.body_points(q), np.zeros(3)\n"
    "    for j, segment in enumerate(('column', 'link1', 'link2', 'quill')):\n"
    "        a, d = body[j], body[j + 1] - body[j]\n"
    "        for b in np.asarray(obstacles, dtype=float).reshape(-1, 3):\n"
    "            with np.errstate(all='ignore'):\n"
    "                s = float(np.clip((b - a) @ d / (d @ d), 0.0, 1.0))\n"
    "            offset = a + s * d - b\n"
    "            rho = np.linalg.norm(offset)\n"
    "            if not rho > rho0:\n"
    "                force = eta_body * (1 / rho - 1 / rho0) / rho**3 * offset\n"
    "                total = total + arm.link_point_jacobian(q, segment, s).T @ force\n"
    "    return total",
    # the goal itself not special-cased: |e|^(n - 2) e is 0 at e = 0 for n = 2 (0 ** 0 = 1), NaN for n < 2
    ("05_search", "a5-q1-tests-edges"): "def goal_aware_force(o, o_goal, b, eta, rho0, goal_power):\n"
    "    o, o_goal, b = (np.asarray(v, dtype=float) for v in (o, o_goal, b))\n"
    "    offset, e = o - b, o - o_goal\n"
    "    rho, length = np.linalg.norm(offset), np.linalg.norm(e)\n"
    "    if rho > rho0:\n        return np.zeros(3)\n"
    "    bracket = 1 / rho - 1 / rho0\n"
    "    classic = eta * bracket / rho**3 * offset\n"
    "    pull = goal_power / 2 * eta * bracket**2 * length**(goal_power - 2) * e\n"
    "    return length**goal_power * classic - pull",
    # |dq| forgotten: a move backwards takes the square root of a negative number (NaN)
    ("07_motion", "a7-q1-tests-edges"): "def rest_to_rest_time(dq, v_max, a_max):\n"
    "    dq, v_max, a_max = (np.asarray(x, dtype=float) for x in (dq, v_max, a_max))\n"
    "    times = np.where(dq >= v_max**2 / a_max, dq / v_max + v_max / a_max, 2.0 * np.sqrt(dq / a_max))\n"
    "    return float(times.max())",
    # one configuration only: a batch q of shape (N, 3) is read as if it were one q
    ("07_motion", "a7-q2-tests-batch"): "def mass_matrix(q, a1, a2, p):\n"
    "    q = np.asarray(q, dtype=float)\n"
    "    c = math.cos(q.flat[1])\n"
    "    r1, r2 = p.c1 * a1, p.c2 * a2\n"
    "    m22 = p.I2 + p.I3 + p.m2 * r2**2 + p.m3 * a2**2\n"
    "    m12 = m22 + (p.m2 * r2 + p.m3 * a2) * a1 * c\n"
    "    m11 = p.I1 + p.m1 * r1**2 + (p.m2 + p.m3) * a1**2 + 2 * m12 - m22\n"
    "    return np.array([[m11, m12, 0.0], [m12, m22, 0.0], [0.0, 0.0, p.m3]])",
}


def _cells(assignment):
    nb = nbformat.read(str(SOURCE / assignment / f"{assignment}.ipynb"), as_version=4)
    return [c for c in nb.cells if c.cell_type == "code"]


@pytest.mark.parametrize("where", sorted(OVERFITTED), ids=[k[1] for k in sorted(OVERFITTED)])
def test_one_missed_edge_case_fails_only_its_test_cell(where, monkeypatch, tmp_path):
    assignment, missed = where
    question = missed.split("-tests")[0]
    namespace: dict = {}
    results = {}
    cells = _cells(assignment)
    # the notebook up to the question's last test cell, without the other questions' test cells
    # (nothing later can matter to the question, and a later answer may plan the report's scene)
    last = max(k for k, cell in enumerate(cells) if meta(cell)["grade_id"].startswith(f"{question}-tests"))
    for cell in cells[: last + 1]:
        gid = meta(cell)["grade_id"]
        if gid.endswith("-work") or ("-tests" in gid and not gid.startswith(f"{question}-tests")):
            continue
        source = OVERFITTED[where] if gid == f"{question}-answer" else cell.source
        if not gid.startswith(f"{question}-tests"):
            exec(compile(MARKERS_RE.sub("", source), gid, "exec"), namespace)
            continue
        visible = re.sub(r"### BEGIN HIDDEN TESTS.*?### END HIDDEN TESTS\n?", "", source, flags=re.S)
        if visible == source:  # no hidden tests: the cell is its visible part, run once (it must pass)
            exec(compile(source, gid, "exec"), namespace)
            results[gid] = True
            continue
        exec(compile(visible, gid, "exec"), namespace)  # every visible test passes...
        try:
            exec(compile(source, gid, "exec"), namespace)
            results[gid] = True
        except Exception:  # an AssertionError, or the library refusing a NaN: nbgrader scores the cell 0 either way
            results[gid] = False
    assert results.pop(missed) is False, f"{missed} should catch the missed edge case"
    assert results and all(results.values()), results  # ...and the question's other test cells all pass


MARKERS_RE = re.compile(r"^[ \t]*### (BEGIN|END) SOLUTION[ \t]*(\n|$)", re.M)


# -- the written questions' answers are nowhere in the public material ----------------------------
GUIDE = ROOT / "assignments" / "README.md"
PUBLIC = [
    ROOT / "README.md",
    *sorted((ROOT / "notebooks").glob("*.ipynb")),
    *sorted((ROOT / "notebooks").glob("*.md")),
    *sorted(
        p
        for p in (ROOT / "site").rglob("*")
        if p.is_file() and p.suffix in (".py", ".md", ".html", ".txt", ".rst", ".css", ".js")
    ),
]


def rubric_key_facts() -> dict[str, list[str]]:
    """{rubric title: its key facts}: the backticked items of each rubric's "Key facts:" line in the guide."""
    facts, title = {}, None
    for line in GUIDE.read_text(encoding="utf-8").splitlines():
        if line.startswith("**") and "points)**" in line:
            title = line.strip("*").split("**")[0]
        elif line.startswith("- Key facts:"):
            facts[title] = re.findall(r"`([^`]+)`", line)
    return facts


def test_every_rubric_names_key_facts():
    facts = rubric_key_facts()
    assert len(facts) == 7, sorted(facts)  # one written question per assignment (the capstone's parts together)
    assert all(len(items) >= 2 for items in facts.values()), facts


def test_no_rubric_key_fact_is_in_the_public_material():
    assert (ROOT / "notebooks" / "report_and_errata.md") in PUBLIC and len(PUBLIC) > 15
    texts = {path: path.read_text(encoding="utf-8") for path in PUBLIC}
    for title, items in rubric_key_facts().items():
        for fact in items:
            found = [path.relative_to(ROOT).as_posix() for path, text in texts.items() if fact in text]
            assert not found, f"{title}: the key fact {fact!r} is public, in {found}"


def test_no_rubric_key_fact_is_in_the_students_release(students):
    """What students are handed (the release: solutions and hidden tests taken out) gives no written answer away."""
    texts = {name: nbformat.writes(nb) for name, nb in students.items()}
    for title, items in rubric_key_facts().items():
        for fact in items:
            escaped = json.dumps(fact)[1:-1]
            found = [name for name, text in texts.items() if fact in text or escaped in text]
            assert not found, f"{title}: the key fact {fact!r} is in the release, in {found}"


def test_each_key_fact_is_in_its_reference_answer():
    """A key fact is a number the reference answer computes: it is in the source notebook, so the grep can fail."""
    sources = "\n".join(p.read_text(encoding="utf-8") for p in NOTEBOOKS)
    for title, items in rubric_key_facts().items():
        for fact in items:
            assert json.dumps(fact)[1:-1] in sources or fact in sources, (title, fact)
