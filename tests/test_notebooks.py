"""The committed notebooks: clean (no outputs, counts, widget state), numbered, and run.

The course notebooks run here, once each per test run, one test per code cell (as nbval reports them):
each is executed top to bottom in a fresh kernel into the jupyter-cache the site's build reads
(``site/execution_cache.py``), so ``sphinx-build`` shows those very outputs instead of executing the
notebooks a second time. The solutions and assignments run under nbval (the README's test command).
This file also checks how the notebooks are committed, and that the explorer notebook still runs when
ipympl cannot be imported (static inline figures).
"""

from __future__ import annotations

import os
import pathlib
import re
import subprocess
import sys
import types

import nbformat
import numpy as np
import pytest
from course_runs import executed

ROOT = pathlib.Path(__file__).resolve().parents[1]
COURSE = sorted((ROOT / "notebooks").glob("*.ipynb"))
SOLUTIONS = sorted((ROOT / "solutions").glob("*.ipynb"))
ASSIGNMENTS = sorted((ROOT / "assignments" / "source").glob("*/*.ipynb"))  # nbgrader: source/<id>/<id>.ipynb
ALL = COURSE + SOLUTIONS + ASSIGNMENTS
START = "00_start_here"  # the map of the course: no exercises, no figures
EXPECTED = [
    START,
    "01_forward_kinematics",
    "02_inverse_kinematics",
    "03_jacobians",
    "04_attractive_field",
    "05_repulsive_field",
    "06_gradient_descent",
    "07_local_minima",
    "08_links_not_origins",
    "09_explorer",
    "10_goal_aware_repulsion",
    "11_navigation_and_sampling",
    "12_timing",
    "13_dynamics_and_control",
]
IGNORE = "# NBVAL_IGNORE_OUTPUT"
# a cell whose output is a widget, an animation or a measured time must not be compared by nbval
# (use_interactive_backend prints which backend it chose, unless verbose=False)
UNSTABLE = re.compile(
    r"obstacle_explorer|FuncAnimation|to_jshtml|plotting\.animate|save_gif"
    r"|use_interactive_backend\((?!verbose=False\))|ipywidgets\.|widgets\.[A-Z]\w*\(|interactive_output"
    r"|perf_counter|timeit\.|%time|%%time"
)
EXPLORER = "09_explorer"
STAGES = [p for p in COURSE if p.stem != START]
PAGES = sorted((ROOT / "notebooks").glob("*.md"))
# the first code cell of every notebook: inline figures, and the package installed where it is missing
FIRST_CELL = (
    "%matplotlib inline\n"
    "# On Colab, or wherever the course's package is missing, this installs it; elsewhere it does nothing.\n"
    "import importlib.util\n"
    "\n"
    'if importlib.util.find_spec("scara_course") is None:\n'
    '    %pip install --quiet "scara-course{extras} @ git+{url}"'
)
# what a notebook imports beyond the package's dependencies, installed with it where it is missing (Colab):
# OMPL (plan), TOPP-RA and Ruckig (motion), MuJoCo's cross-check (sim)
EXTRAS = {"11_navigation_and_sampling": "[plan]", "12_timing": "[motion]", "13_dynamics_and_control": "[motion,sim]"}
# an exercise not yet answered: a stub that raises, or a value left as ...
STUB = re.compile(r"raise NotImplementedError|^\w+ = \.\.\.(\s*#.*)?$", re.M)
REPORT_SECTIONS = [
    "The DH table",
    "T03 typo",
    "Inverse kinematics: atan2",
    "Attractive force sign",
    "Repulsive force square",
    "Notation",
    "Stopping rule",
    "Three joints: R, R, P",
    "Collision-free claim",
]


def ids(paths):
    return [f"{p.parent.name}/{p.name}" for p in paths]


def read(path):
    return nbformat.read(str(path), as_version=4)


def code_cells(nb):
    return [c for c in nb.cells if c.cell_type == "code"]


# -- the course notebooks run, once (tests/course_runs.py: shared with the site's build) ---------------
CELLS = [(path, k) for path in COURSE for k in range(len(code_cells(read(path))))]


@pytest.mark.timeout(600)
@pytest.mark.parametrize(("path", "k"), CELLS, ids=[f"{p.stem}::Cell {k}" for p, k in CELLS])
def test_course_notebook_cell_runs(path, k):
    cell = code_cells(executed(path))[k]
    errors = [o for o in cell.outputs if o.output_type == "error"]
    assert not errors, re.sub(r"\x1b\[[0-9;]*m", "", "\n".join(errors[0].traceback))
    assert cell.execution_count is not None, "not executed"


def test_course_notebooks_are_numbered_from_00():
    assert [p.stem for p in COURSE] == EXPECTED
    numbers = [int(p.name[:2]) for p in COURSE]
    assert numbers == list(range(len(COURSE)))


def test_there_are_assignments_for_kinematics_fields_and_planner():
    names = [p.stem for p in ASSIGNMENTS]
    assert len(names) >= 3
    for topic in ("fk_ik", "fields", "planner"):
        assert any(topic in name for name in names), topic


@pytest.mark.parametrize("path", ALL, ids=ids(ALL))
def test_committed_without_outputs_counts_or_widget_state(path):
    raw = path.read_text(encoding="utf-8")
    nbformat.validate(nbformat.reads(raw, as_version=4))
    nb = read(path)
    assert "widgets" not in nb.metadata
    assert "application/vnd.jupyter.widget" not in raw
    for cell in code_cells(nb):
        assert cell.outputs == [], cell.source[:60]
        assert cell.execution_count is None, cell.source[:60]
        assert "execution" not in cell.metadata
        assert "collapsed" not in cell.metadata and "scrolled" not in cell.metadata


@pytest.mark.parametrize("path", COURSE, ids=ids(COURSE))
def test_first_code_cell_selects_inline_figures(path):
    assert code_cells(read(path))[0].source.splitlines()[0] == "%matplotlib inline"


@pytest.mark.parametrize("path", ALL, ids=ids(ALL))
def test_widget_animation_and_timing_cells_are_ignored_by_nbval(path):
    for cell in code_cells(read(path)):
        if UNSTABLE.search(cell.source):
            assert cell.source.startswith(IGNORE + "\n"), cell.source[:80]
        assert "NBVAL_CHECK_OUTPUT" not in cell.source  # asserts do the checking, not stored outputs


@pytest.mark.parametrize("path", STAGES, ids=ids(STAGES))
def test_each_notebook_has_goals_asserts_and_exercises(path):
    nb = read(path)
    markdown = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    code = "\n".join(c.source for c in code_cells(nb))
    assert "Learning goals" in markdown and "$$" in markdown
    assert len(re.findall(r"^### Exercise \d", markdown, flags=re.M)) >= 2
    assert re.search(r"^assert ", code, flags=re.M)
    assert len(re.findall(r"check_\w+\(", code)) >= 2
    if path.stem != EXPLORER:  # the explorer draws into an ipywidgets.Image, not with pyplot
        assert "plt.show()" in code


def test_the_explorer_notebook_shows_one_explorer_and_tests_another():
    """09 is a voila app: one live explorer on the page (browser tests find it by CSS class).

    The cells that drive the explorer from code use other instances, which must never be the value
    of a cell (they would be displayed too); they change the scene several times.
    """
    nb = read(ROOT / "notebooks" / f"{EXPLORER}.ipynb")
    cells = code_cells(nb)
    made = r"^(\w+) = (?:live_explorer|LiveExplorer)\("
    instances = {m.group(1) for c in cells for m in re.finditer(made, c.source, re.M)}
    assert len(instances) >= 2
    last_lines = [c.source.rstrip().splitlines()[-1].strip() for c in cells]
    shown = [line for line in last_lines if line in instances or re.match(r"display\(", line)]
    assert shown == ["explorer"]
    code = "\n".join(c.source for c in cells)
    assert "print(" not in cells[0].source
    changes = len(re.findall(r"^\s*probe\.(obstacles = |set\()", code, flags=re.M))
    assert "probe" in instances and changes >= 4  # several changes of the scene, each a replan


@pytest.mark.parametrize("path", COURSE, ids=ids(COURSE))
def test_figures_are_shown_at_the_end_of_their_cell(path):
    for cell in code_cells(read(path)):
        if re.search(r"plt\.(subplots|figure)\(|plotting\.(plot_|potential_map)", cell.source):
            # a slider's figure is closed at once and shown by its draw function, inside the widget
            drawn_by_widget = "interactive_output" in cell.source and re.search(r"plt\.close\(\w+\)", cell.source)
            assert "plt.show()" in cell.source or "to_jshtml" in cell.source or drawn_by_widget, cell.source[:80]


@pytest.mark.parametrize("path", COURSE + SOLUTIONS, ids=ids(COURSE + SOLUTIONS))
def test_first_code_cell_installs_the_package_where_it_is_missing(path):
    from scara_course.course.links import repository_url

    assert set(EXTRAS) <= set(EXPECTED)
    extras = EXTRAS.get(path.stem, "")
    assert code_cells(read(path))[0].source == FIRST_CELL.format(url=repository_url(), extras=extras)


@pytest.mark.parametrize("path", ALL, ids=ids(ALL))
def test_no_cell_but_the_first_installs_a_package(path):
    """Installing mid-notebook fails offline (the site's build) and changes a student's environment under them."""
    later = [
        k
        for k, c in enumerate(code_cells(read(path)))
        if k and re.search(r"^\s*[%!]\s*(pip|conda|uv)\b", c.source, re.M)
    ]
    assert later == []


@pytest.mark.parametrize("path", COURSE, ids=ids(COURSE))
def test_each_notebook_ends_with_a_summary_and_a_link_to_the_next(path):
    last = read(path).cells[-1]
    assert last.cell_type == "markdown"
    if path.stem != START:
        assert "## Summary" in last.source
    k = COURSE.index(path)
    if k + 1 < len(COURSE):
        assert f"]({COURSE[k + 1].name})" in last.source, f"no link to {COURSE[k + 1].name}"


@pytest.mark.parametrize("path", ALL, ids=ids(ALL))
def test_no_notebook_has_a_section_twice(path):
    """A heading repeated is a section met twice: notebook 09 once carried a stale copy of "What the explorer
    computes" from a cell-by-cell merge, contradicting the section above it."""
    headings = [
        line.strip()
        for cell in read(path).cells
        if cell.cell_type == "markdown"
        for line in cell.source.splitlines()
        if line.startswith("#")
    ]
    assert headings, "no heading at all"
    assert not {h for h in headings if headings.count(h) > 1}


#: the private modules a notebook may import: 01 and 03 show the generated code, which is their lesson
SHOWN_PRIVATE = {"01_forward_kinematics": {"_generated"}, "03_jacobians": {"_codegen", "_generated"}}


@pytest.mark.parametrize("path", ALL, ids=ids(ALL))
def test_no_notebook_imports_a_private_module(path):
    """A student's notebook uses the library's public names (notebook 11 once imported planning._paths)."""
    private = set()
    for cell in code_cells(read(path)):
        for line in cell.source.splitlines():
            if m := re.match(r"\s*from\s+(scara_course[\w.]*)\s+import\s+(.+)", line):
                names = {n.strip().split(" as ")[0] for n in m[2].strip("()").split(",")}
                private |= {p for p in m[1].split(".") if p.startswith("_")} | {n for n in names if n.startswith("_")}
            elif m := re.match(r"\s*import\s+(scara_course[\w.]*)", line):
                private |= {p for p in m[1].split(".") if p.startswith("_")}
    assert private <= SHOWN_PRIVATE.get(path.stem, set())


def _exercise_cells(nb):
    return [c for c in code_cells(nb) if STUB.search(c.source)]


def test_every_notebook_with_exercises_has_a_solution():
    with_exercises = [p.name for p in STAGES if _exercise_cells(read(p))]
    assert [p.name for p in SOLUTIONS] == with_exercises


@pytest.mark.parametrize("path", SOLUTIONS, ids=ids(SOLUTIONS))
def test_a_solution_answers_every_exercise_and_asserts_each_check(path):
    nb = read(path)
    assert not _exercise_cells(nb), "a stub is left"
    calls = [line.strip() for c in code_cells(nb) for line in c.source.splitlines() if re.search(r"check_\w+\(", line)]
    loose = [line for line in calls if not re.match(r"(assert |result = |first = |second = )", line)]
    assert not loose, f"checks whose verdict is not asserted: {loose}"
    course = read(ROOT / "notebooks" / path.name)
    asked = [m for c in _exercise_cells(course) for m in re.findall(r"(check_\w+)\(", c.source)]
    answered = [m for line in calls for m in re.findall(r"^assert (check_\w+)\(", line)]
    assert len(answered) >= len(asked) and set(asked) <= set(answered), (asked, answered)


def _anchors(page: pathlib.Path) -> set[str]:
    """GitHub's anchors of a markdown page's headings: lower case, punctuation dropped, spaces to hyphens."""
    headings = re.findall(r"^#+ (.+)$", page.read_text(encoding="utf-8"), flags=re.M)
    return {re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-") for h in headings}


def _links(text: str):
    return re.findall(r"\]\((?!https?:)([^)#\s]+\.(?:md|ipynb))(?:#([\w-]+))?\)", text)


@pytest.mark.parametrize("path", COURSE + SOLUTIONS + PAGES, ids=ids(COURSE + SOLUTIONS + PAGES))
def test_links_to_course_pages_and_notebooks_resolve(path):
    if path.suffix == ".md":
        text = path.read_text(encoding="utf-8")
    else:
        text = "\n".join(c.source for c in read(path).cells if c.cell_type == "markdown")
    for target, anchor in _links(text):
        page = (path.parent / target).resolve()
        assert page.exists(), f"{target} does not exist"
        if anchor:
            assert anchor in _anchors(page), f"{target} has no section #{anchor}"


def test_the_report_page_has_the_sections_the_hints_link_to():
    page = ROOT / "notebooks" / "report_and_errata.md"
    assert re.findall(r"^## (.+)$", page.read_text(encoding="utf-8"), flags=re.M) == REPORT_SECTIONS
    cited = {
        m
        for f in (ROOT / "scara_course").rglob("*.py")
        for m in re.findall(r"report_and_errata\.md#([\w-]+)", f.read_text(encoding="utf-8"))
    }
    assert cited <= _anchors(page), f"hints cite sections the page lacks: {cited - _anchors(page)}"


def _right_forward_kinematics(q):
    t1, t2, d3 = q
    return np.array([0.5 * np.cos(t1) + 0.5 * np.cos(t1 + t2), 0.5 * np.sin(t1) + 0.5 * np.sin(t1 + t2), 0.3 - d3])


def _typo_forward_kinematics(q):  # the report's T03 typo: a2 + sin instead of a2 sin
    t1, t2, d3 = q
    return np.array([0.5 * np.cos(t1) + 0.5 * np.cos(t1 + t2), 0.5 * np.sin(t1) + 0.5 + np.sin(t1 + t2), 0.3 - d3])


@pytest.mark.timeout(300)
@pytest.mark.parametrize("saved", ["right", "wrong"])
def test_a_later_notebook_runs_the_students_saved_function_only_when_it_passes(saved, tmp_path, monkeypatch):
    """Notebook 02 verifies IK with the forward kinematics saved in my_scara.py, if that still passes."""
    from nbclient import NotebookClient

    from scara_course import student

    monkeypatch.setenv("SCARA_COURSE_STUDENT_DIR", str(tmp_path))

    student.record("forward_kinematics", _right_forward_kinematics if saved == "right" else _typo_forward_kinematics)
    nb = read(ROOT / "notebooks" / "02_inverse_kinematics.ipynb")
    used = next(k for k, c in enumerate(nb.cells) if 'student.function("forward_kinematics"' in c.source)
    nb.cells = nb.cells[: used + 1]  # up to the cell that verifies IK with the saved function (and asserts it)
    NotebookClient(nb, timeout=240, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    printed = "".join(o.get("text", "") for c in code_cells(nb) for o in c.outputs if o.get("name") == "stdout")
    if saved == "right":
        assert "using your forward_kinematics from my_scara.py" in printed
    else:
        assert "using the library's forward_kinematics (yours fails its check" in printed


# -- ipympl absent -------------------------------------------------------------------------------
class FakeShell:
    """Records the magics use_interactive_backend runs."""

    def __init__(self, fail_widget=False):
        self.calls = []
        self.fail_widget = fail_widget

    def run_line_magic(self, name, line):
        self.calls.append((name, line))
        if self.fail_widget and line == "widget":
            raise RuntimeError("no widget support here")


@pytest.fixture
def shell(monkeypatch):
    fake = FakeShell()
    import IPython

    monkeypatch.setattr(IPython, "get_ipython", lambda: fake)
    return fake


def test_backend_helper_uses_ipympl_when_it_imports(shell, monkeypatch, capsys):
    from scara_course.course.notebook import use_interactive_backend

    monkeypatch.setitem(sys.modules, "ipympl", types.ModuleType("ipympl"))
    assert use_interactive_backend() == "widget"
    assert shell.calls == [("matplotlib", "widget")]
    assert "widget" in capsys.readouterr().out


def test_backend_helper_falls_back_to_inline_without_ipympl(shell, monkeypatch, capsys):
    from scara_course.course.notebook import ipympl_available, use_interactive_backend

    monkeypatch.setitem(sys.modules, "ipympl", None)  # import ipympl now raises ImportError
    assert not ipympl_available()
    assert use_interactive_backend() == "inline"
    assert shell.calls == [("matplotlib", "inline")]
    assert "ipympl is not installed" in capsys.readouterr().out


def test_backend_helper_falls_back_when_the_widget_magic_fails(monkeypatch, capsys):
    import IPython

    from scara_course.course.notebook import use_interactive_backend

    fake = FakeShell(fail_widget=True)
    monkeypatch.setattr(IPython, "get_ipython", lambda: fake)
    monkeypatch.setitem(sys.modules, "ipympl", types.ModuleType("ipympl"))
    assert use_interactive_backend(verbose=False) == "inline"
    assert fake.calls == [("matplotlib", "widget"), ("matplotlib", "inline")]
    assert capsys.readouterr().out == ""


def test_backend_helper_outside_ipython(monkeypatch):
    import IPython

    from scara_course.course.notebook import use_interactive_backend

    monkeypatch.setattr(IPython, "get_ipython", lambda: None)
    assert use_interactive_backend() == "none"


@pytest.mark.timeout(300)
def test_explorer_notebook_passes_nbval_when_ipympl_cannot_be_imported(tmp_path):
    """The matplotlib explorer (the live explorer's fallback) under nbval, where ``import ipympl`` fails.

    A module ``ipympl.py`` that raises ImportError is put first on PYTHONPATH, so the kernel
    (and the pytest process running nbval) finds it before the installed package. The notebook is
    the fallback's cells (as notebook 09 once had them); its last cell asserts that the backend fell
    back to inline and the explorer planned.
    """
    blocker = tmp_path / "blocker"
    blocker.mkdir()
    (blocker / "ipympl.py").write_text('raise ImportError("ipympl blocked by the test")\n')
    nb = nbformat.v4.new_notebook(
        metadata={"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}}
    )
    nb.cells = [
        nbformat.v4.new_code_cell(source)
        for source in (
            "%matplotlib inline",
            "from scara_course.course.notebook import use_interactive_backend\n\n"
            "backend = use_interactive_backend(verbose=False)",
            "# NBVAL_IGNORE_OUTPUT\nfrom scara_course.views.widgets import obstacle_explorer\n\n"
            "explorer = obstacle_explorer()\nexplorer",
        )
    ]
    nb.cells.append(
        nbformat.v4.new_code_cell(
            "import matplotlib, sys\n"
            "assert backend == 'inline', backend\n"
            "assert 'inline' in matplotlib.get_backend(), matplotlib.get_backend()\n"
            "assert 'ipympl' not in sys.modules\n"
            "assert explorer.plan.converged and explorer.error is None"
        )
    )
    copy = tmp_path / "explorer_without_ipympl.ipynb"
    nbformat.write(nb, str(copy))
    env = dict(
        os.environ, PYTHONPATH=os.pathsep.join([str(blocker), os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    )
    env.pop("MPLBACKEND", None)
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            "--nbval-lax",
            "--nbval-current-env",
            "-p",
            "no:cacheprovider",
            "-q",
            str(copy),
        ],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=280,
    )
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-2000:]
    assert f"{len(code_cells(nb))} passed" in result.stdout
