"""Shared fixtures (the report's three plans, computed once per session; a figure-leak guard), the
test run's distribution over processes, and numba's cache warmed once at the start of a run.

The README's test command runs the suite on every core (pytest-xdist, ``-n auto``) with
``--dist loadgroup`` (pyproject's addopts): a group runs whole in one worker. Every test gets a group
here (`pytest_collection_modifyitems`): a notebook's cells one group per notebook (nbval's cells share
one kernel; the course notebook's cell tests share one execution), any other test its module's group,
so that a module's fixtures (a site build, a Jupyter server) are made once, and the two modules that
read one graded course (`GRADED_COURSE`) one group between them. The groups known to be long go
first, so that no worker is left with a long one at the end.
"""

from __future__ import annotations

import contextlib
import importlib.util
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import matplotlib.pyplot as plt
import pytest
from nbval.plugin import IPyNbCell

from scara_course import seed_free, seed_obstacles

ROOT = pathlib.Path(__file__).resolve().parents[1]


def pytest_configure(config):
    """A grading secret for the test run (the hidden tests draw their inputs from it), unless one is set;
    bytecode written by every process of the run (`_write_bytecode`); and, in a run over several workers,
    numba's cache warmed in the background (`_warm_numba`).

    Set in the environment, so that nbval's kernels (started by this process) see it too.
    """
    os.environ.setdefault("SCARA_COURSE_GRADING_SECRET", "scara-course test suite: not a real secret")
    _warm_nbval_kernels()
    if not hasattr(config, "workerinput"):  # the controller, or the one process of a run without xdist
        _write_bytecode()
        if config.getoption("numprocesses", None):
            config.stash[_WARMING] = _warm_numba()


def _warm_nbval_kernels() -> None:
    """nbval's kernels forked from this process's warm one (tests/warm_kernels.py), as the course runs' are.

    nbval starts each notebook's kernel with the ``KernelManager`` its module imported from jupyter_client
    (nbval has no option for another class): that name is pointed at the subclass whose only change is the
    command it launches. Any other nbval leaves it alone.
    """
    import nbval.kernel
    from jupyter_client.manager import KernelManager
    from warm_kernels import WarmKernelManager

    if getattr(nbval.kernel, "KernelManager", None) is KernelManager:
        nbval.kernel.KernelManager = WarmKernelManager


def _write_bytecode() -> None:
    """Every process of the run writes the ``.pyc`` of each module it imports, where none is written yet.

    The README's test command installs without ``--compile-bytecode``: compiling all of site-packages
    (12,185 files of the test extra) cost uv 59 CPU-s, about a minute of a fresh clone's run, for the
    fraction of it the suite imports. With ``PYTHONDONTWRITEBYTECODE`` set, as on CI's machine, nothing
    would write them instead, and each of the few hundred processes the run starts (workers, kernels,
    grading processes, servers, command lines) would compile every module it imports from source. So the
    variable is dropped here, in the first process, before any other starts: the first process to import
    a module compiles it once and writes its ``.pyc`` atomically (CPython writes a temporary file and
    renames it), and every later one reads it. That is the venv's own ``__pycache__``, and the
    repository's (``.gitignore``).
    """
    os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
    sys.dont_write_bytecode = False


@pytest.hookimpl(wrapper=True)
def pytest_collection(session):
    """On a fresh clone the first worker collects alone; the others then collect from its bytecode.

    pytest rewrites the asserts of every test module it imports and caches the result as a ``.pyc``
    beside it (written now that `_write_bytecode` dropped ``PYTHONDONTWRITEBYTECODE``; without the cache
    each xdist worker, and each inner pytest a test starts, parsed, rewrote and compiled all the test
    modules again: 4.5 of the 11 CPU-s that collecting the suite cost a process, measured with and
    without it, 2026-12-21). Rather than all writing it at once, the other workers wait for the first
    (`_after_the_first_worker`): it collects while the other core compiles numba's loop (`_warm_numba`),
    then the others collect together from the cache.
    """
    with _after_the_first_worker(session.config):
        return (yield)


@contextlib.contextmanager
def _after_the_first_worker(config, wait: float = 60.0):
    """gw0 collects, then says so in a file of this run; the other workers wait for that file (a minute at most)."""
    workerinput = getattr(config, "workerinput", None)
    if workerinput is None:  # no xdist: nothing to wait for
        yield
        return
    done = pathlib.Path(tempfile.gettempdir()) / f"scara-course-collected-{workerinput['testrunuid']}"
    if workerinput["workerid"] == "gw0":
        config.stash[_COLLECTED] = done
        try:
            yield
        finally:
            done.touch()
        return
    deadline = time.monotonic() + wait
    while not done.exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    yield


def pytest_unconfigure(config):
    collected = config.stash.get(_COLLECTED, None)
    if collected is not None:
        collected.unlink(missing_ok=True)
    warming = config.stash.get(_WARMING, None)
    if warming is not None:
        try:
            warming.wait(timeout=120)
        except subprocess.TimeoutExpired:
            warming.kill()
            warming.wait()


_WARMING = pytest.StashKey[subprocess.Popen]()
_COLLECTED = pytest.StashKey[pathlib.Path]()  # gw0's file saying it has collected (`_after_the_first_worker`)


def _warm_numba() -> subprocess.Popen | None:
    """Compile the descent loop (both variants) into numba's on-disk cache while the workers collect.

    On a fresh clone the cache is empty, and the first processes to plan compile the loop at the
    same time: watching the cache's files during ``.ci/run`` (2026-12-21), the classic loop was
    compiled by three processes within 4 s and the goal-aware one by two, about 8 s of CPU each.
    Started here, once, before any test runs, the compile is done by the time the first test plans
    (the workers spend their first seconds collecting), and every process after loads the kernel.
    The script is the one the deployment runs (``deploy/warm_cache.py``); without numba it does nothing.
    """
    if importlib.util.find_spec("numba") is None:
        return None
    return subprocess.Popen(
        [sys.executable, str(ROOT / "deploy" / "warm_cache.py"), "--one"],
        cwd=ROOT,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )


# groups that take the longest (pytest -n 2 --durations=80 of .ci/run, 2026-12-20), started first,
# longest first; the rest follow in collection order
LONG_FIRST = (
    "graded-course",  # generate, autograde and feedback of a course: minutes (GRADED_COURSE)
    "tests/test_guide.py",  # the instructor guide's commands, run as written, on assignment 1
    "tests/test_classroom.py",  # a JupyterHub with two students
    "tests/test_site.py",  # the site's build (it executes the course notebooks first, tests/course_runs.py)
    "tests/test_fast_cache.py",  # numba compiles in separate processes (issue 21)
    "tests/test_assignments.py",
    "tests/test_browser.py",
    "tests/test_live.py",
    "tests/test_cli.py",
)


def pytest_xdist_auto_num_workers(config):
    """``-n auto``: one worker more than the cores this process may use.

    Much of the suite waits rather than computes: for a kernel or a server to start, a browser page to
    draw, a hub to answer. With one worker per core the cores sat idle about a third of a quiet run;
    a worker more fills those waits. Memory is no bound (a worker with a course build stays under 1 GiB).
    """
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return cores + 1


# the two modules that read one graded course (tests/graded_course.py): one group, so it is made once
GRADED_COURSE = ("tests/test_nbgrader.py", "tests/test_grading_cheats.py")


def _group(item) -> str:
    if isinstance(item, IPyNbCell):  # nbval: every cell of a notebook in the notebook's one kernel
        return item.path.relative_to(item.config.rootpath).as_posix()
    module = item.nodeid.split("::")[0]
    if module == "tests/test_notebooks.py" and item.originalname == "test_course_notebook_cell_runs":
        return f"notebooks/{item.callspec.params['path'].name}"  # one execution per course notebook
    return "graded-course" if module in GRADED_COURSE else module


def pytest_collection_modifyitems(config, items):
    """An xdist group for every test (see the module's docstring), and the long groups first."""
    groups = {}
    for item in items:
        mark = item.get_closest_marker("xdist_group")
        if mark is None:
            item.add_marker(pytest.mark.xdist_group(_group(item)))
            groups[item] = _group(item)
        else:  # a test that names its group itself (as xdist reads the mark)
            groups[item] = mark.args[0] if mark.args else mark.kwargs.get("name", "default")
    rank = {name: k for k, name in enumerate(LONG_FIRST)}
    first = {}  # group -> (its place among the long ones, else after them; its first test's place)
    for k, item in enumerate(items):
        first.setdefault(groups[item], (rank.get(groups[item], len(rank)), k))
    items.sort(key=lambda item: first[groups[item]])


@pytest.fixture(scope="session")
def free_plan():
    """The report's obstacle-free run (section 4.1)."""
    return seed_free().plan()


@pytest.fixture(scope="session")
def obstacle_plan():
    """The report's run among the three obstacles of Table 4 (section 4.2), origins only."""
    return seed_obstacles().plan()


@pytest.fixture(scope="session")
def links_plan():
    """The same scenario with floating repulsive control points on the body."""
    return seed_obstacles().plan(control_points="links")


@pytest.fixture
def no_figure_leak(monkeypatch):
    """Agg for anything the test starts; every pyplot figure the test opens, it must close."""
    monkeypatch.setenv("MPLBACKEND", "Agg")
    before = set(plt.get_fignums())
    yield
    leaked = set(plt.get_fignums()) - before
    plt.close("all")
    assert not leaked, f"figures left open: {sorted(leaked)}"


@pytest.fixture(scope="session", autouse=True)
def _student_answers_in_tmp(tmp_path_factory):
    """A check that passes saves the answer in my_scara.py: in a temporary directory, not the repo."""
    old = os.environ.get("SCARA_COURSE_STUDENT_DIR")
    os.environ["SCARA_COURSE_STUDENT_DIR"] = str(tmp_path_factory.mktemp("student"))
    yield
    if old is None:
        os.environ.pop("SCARA_COURSE_STUDENT_DIR", None)
    else:
        os.environ["SCARA_COURSE_STUDENT_DIR"] = old
