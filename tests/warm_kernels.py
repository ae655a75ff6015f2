"""Kernels for the test run, forked from a process that has already imported what every kernel imports.

A course notebook's kernel spends about 1.9 CPU-s before its first cell does any work: 0.7 to start
ipykernel (IPython, tornado, ZeroMQ) and 1.1 for ``%matplotlib inline`` (numpy and matplotlib, 185
modules; measured in a kernel with ``time.process_time``, 2026-12-21); its first plan costs 1.3 more,
1.2 of them numba's import and compiler set-up. The suite starts about seventy such kernels with
:class:`WarmKernelManager` (nbval's, tests/conftest.py; the course notebooks' executions,
``tests/course_runs.py``; every submission nbgrader grades, ``tests/graded_course.py``), so those
imports are done once per launching process, in a *zygote*, and each kernel is a fork of it.

The kernel is still a process of its own that no notebook ran in: the fork happens before any cell,
from a process that only imported libraries (no thread, no ZeroMQ context, no event loop yet), and the
child sets the environment, the working directory, ``sys.argv`` and its standard streams to what the
kernel manager asked for before ipykernel starts, as ``python -m ipykernel_launcher`` would. What the
zygote has imported was imported under its own environment, so a kernel asked for with a different
value of any variable those imports read (:data:`SENSITIVE`) is started the ordinary way.

The kernel manager sees an ordinary child process: :data:`CLIENT`, a stdlib-only script run with
``python -S``, hands its request and its standard streams to the zygote over a Unix socket, forwards
every signal it gets (interrupts, terminate) to the forked kernel, and exits with the kernel's status.
If it is killed, the zygote kills the kernel; if the process that started the zygote ends (its stdin
closes), the zygote kills the kernels left and exits. Without a zygote (or on any trouble reaching it)
the client becomes an ordinary kernel (``exec`` of ``python -m ipykernel_launcher``).
"""

from __future__ import annotations

import atexit
import os
import pathlib
import subprocess
import sys
import tempfile

from jupyter_client.manager import AsyncKernelManager, KernelManager

HERE = pathlib.Path(__file__).resolve().parent
CLIENT = HERE / "warm_kernel_client.py"
ZYGOTE = HERE / "warm_kernel_zygote.py"
SOCKET_VARIABLE = "SCARA_COURSE_TEST_KERNEL_ZYGOTE"

_zygote: dict = {}  # pid -> (process, socket path), the zygote of this process


def _socket() -> str | None:
    """The socket of this process's zygote, started on first use (None where there can be none)."""
    if sys.platform == "win32" or os.environ.get("SCARA_COURSE_TEST_COLD_KERNELS"):
        return None
    mine = _zygote.get(os.getpid())
    if mine is not None:
        process, path = mine
        return path if process.poll() is None else None
    path = os.path.join(tempfile.mkdtemp(prefix="scara-zygote-"), "socket")
    process = subprocess.Popen(
        [sys.executable, str(ZYGOTE), path], stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=None
    )
    _zygote[os.getpid()] = (process, path)
    atexit.register(_stop, process)
    return path


def _stop(process: subprocess.Popen) -> None:
    try:
        process.stdin.close()  # the zygote kills its kernels left and exits
        process.wait(timeout=10)
    except Exception:
        process.kill()


def warm_command(cmd: list[str]) -> list[str]:
    """ipykernel's own command (this interpreter, ``-m ipykernel_launcher``) as the client's; any other as it is."""
    if cmd[:3] != [sys.executable, "-m", "ipykernel_launcher"]:
        return cmd
    path = _socket()
    if path is None:
        return cmd
    return [sys.executable, "-S", str(CLIENT), path, *cmd[3:]]


class WarmKernelManager(KernelManager):
    """jupyter_client's KernelManager whose kernels are forked from this process's zygote."""

    def format_kernel_cmd(self, extra_arguments: list[str] | None = None) -> list[str]:
        return warm_command(super().format_kernel_cmd(extra_arguments))


class AsyncWarmKernelManager(AsyncKernelManager):
    """The same for nbclient (nbgrader's Execute): its kernel manager class is asynchronous."""

    def format_kernel_cmd(self, extra_arguments: list[str] | None = None) -> list[str]:
        return warm_command(super().format_kernel_cmd(extra_arguments))
