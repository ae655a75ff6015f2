"""The course notebooks executed once per test run, shared by the notebook tests and the site's build.

Each course notebook is executed top to bottom in a fresh kernel into the jupyter-cache the site's
build reads (``site/execution_cache.py``): ``tests/test_notebooks.py`` reports its cells one by one,
``tests/test_site.py`` fills the cache before ``sphinx-build`` so that the build executes nothing.
Under pytest-xdist the two may ask for one notebook at the same time from two workers: a lock file
per notebook in the cache's folder makes the second wait for the first's execution and read it
from the cache, so a notebook is executed once whichever worker comes first.
"""

from __future__ import annotations

import contextlib
import functools
import os
import pathlib
import queue
import sys
import tempfile
import time

import nbformat
from jupyter_client.asynchronous import AsyncKernelClient
from jupyter_client.channels import AsyncZMQSocketChannel
from traitlets import Type
from warm_kernels import WarmKernelManager

ROOT = pathlib.Path(__file__).resolve().parents[1]
COURSE = sorted((ROOT / "notebooks").glob("*.ipynb"))

try:  # POSIX; on Windows no lock (two workers may then execute one notebook twice: slower, not wrong)
    import fcntl
except ImportError:  # pragma: no cover
    fcntl = None


def read(path) -> nbformat.NotebookNode:
    return nbformat.read(str(path), as_version=4)


def code_cells(nb):
    return [c for c in nb.cells if c.cell_type == "code"]


def execution_cache_path() -> pathlib.Path:
    sys.path.insert(0, str(ROOT / "site"))
    try:
        from execution_cache import execution_cache_path
    finally:
        sys.path.remove(str(ROOT / "site"))
    return execution_cache_path(ROOT)


@contextlib.contextmanager
def _only_one_process(lock_path: pathlib.Path):
    """Hold an exclusive lock on ``lock_path`` (other test processes wait for it)."""
    if fcntl is None:  # pragma: no cover
        yield
        return
    lock_path.parent.mkdir(parents=True, exist_ok=True)
    with open(lock_path, "w") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


class _SlicedChannel(AsyncZMQSocketChannel):
    """A channel whose ``get_msg`` polls in slices of at most half a second until its timeout.

    nbclient waits for a cell's reply with one ``poll`` of the whole cell timeout (300 s here). With
    several workers busy, such an asyncio poll on a ZeroMQ socket sometimes misses its wake-up (ZeroMQ's
    descriptor is edge-triggered): the kernel had replied and sat idle, the reply lay in the socket, and
    the poll saw it only when its timeout expired, so a course notebook took five minutes instead of ten
    seconds. A new poll looks at the socket first, so slices bound such a wait to half a second.
    """

    async def get_msg(self, timeout=None):
        deadline = None if timeout is None else time.monotonic() + timeout
        while True:
            left = 0.5 if deadline is None else min(0.5, max(0.0, deadline - time.monotonic()))
            if await self.socket.poll(int(left * 1000)):
                return await self._recv()
            if deadline is not None and time.monotonic() >= deadline:
                raise queue.Empty


class _SlicedClient(AsyncKernelClient):
    shell_channel_class = Type(_SlicedChannel)
    iopub_channel_class = Type(_SlicedChannel)


@contextlib.contextmanager
def kernel(nb):
    """A kernel manager for ``nb``'s kernel whose client polls in slices (`_SlicedChannel`); the kernel
    is shut down on leaving (nbclient shuts down only the kernels it starts itself). It is forked from
    this process's warm one (tests/warm_kernels.py)."""
    manager = WarmKernelManager(kernel_name=nb.metadata.get("kernelspec", {}).get("name", "python3"))
    manager.client_factory = _SlicedClient
    try:
        yield manager
    finally:
        if manager.has_kernel:
            manager.shutdown_kernel(now=True)


@functools.cache
def executed(path: pathlib.Path) -> nbformat.NotebookNode:
    """``path`` executed top to bottom in a fresh kernel, an error kept in its cell's outputs.

    Taken from the shared cache when the site's build, another worker or an earlier run executed the
    same code against the same package; a run without errors is cached for the site's build.
    """
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn
    from jupyter_cache.executors.utils import single_nb_execution

    folder = execution_cache_path()
    with _only_one_process(folder / "locks" / f"{path.stem}.lock"):
        nb = read(path)
        cache = get_cache(str(folder))
        with contextlib.suppress(KeyError):
            cache.match_cache_notebook(nb)
            return cache.merge_match_into_notebook(nb)[1]
        # as the site's build does (site/conf.py): a student's passing answers go to a throw-away folder
        saved = os.environ.get("SCARA_COURSE_STUDENT_DIR")
        os.environ["SCARA_COURSE_STUDENT_DIR"] = tempfile.mkdtemp(prefix="scara-notebooks-student-")
        try:
            with kernel(nb) as manager:
                result = single_nb_execution(nb, cwd=str(path.parent), timeout=300, allow_errors=True, km=manager)
        finally:
            if saved is None:
                del os.environ["SCARA_COURSE_STUDENT_DIR"]
            else:
                os.environ["SCARA_COURSE_STUDENT_DIR"] = saved
        failed = result.err or any(o.output_type == "error" for c in code_cells(nb) for o in c.outputs)
        if not failed:
            cache.cache_notebook_bundle(CacheBundleIn(nb, str(path)), check_validity=False, overwrite=True)
        return nb
