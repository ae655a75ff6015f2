"""The suite's warm kernels (tests/warm_kernels.py) are kernels as jupyter_client starts them, only cheaper."""

from __future__ import annotations

import os
import sys
import threading
import time

import pytest
from jupyter_client.manager import KernelManager
from warm_kernels import CLIENT, WarmKernelManager

pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="the zygote forks (POSIX)")

PROBE = (
    "import hashlib, os, sys, numpy, scara_course as sc\n"
    "plan = sc.seed_obstacles().plan()\n"
    "print(repr((os.getcwd(), sys.argv[0], sys.path, os.environ.get('SCARA_WARM_PROBE'), "
    "plan.backend, plan.iterations, hashlib.sha256(plan.path.tobytes()).hexdigest(), "
    "os.environ.get('JPY_PARENT_PID'), os.getppid() == int(os.environ['JPY_PARENT_PID']), "
    "float(numpy.random.random()), os.getpid())))"
)


def _start(cls, tmp_path, **env):
    manager = cls(kernel_name="python3")
    manager.start_kernel(cwd=str(tmp_path), env={**os.environ, **env})
    client = manager.client()
    client.start_channels()
    client.wait_for_ready(timeout=60)
    return manager, client


def _run(client, code: str, timeout: float = 60):
    out = []
    reply = client.execute_interactive(
        code,
        timeout=timeout,
        output_hook=lambda m: out.append(m["content"]["text"]) if m["msg_type"] == "stream" else None,
    )
    return reply["content"], "".join(out)


def _probe(cls, tmp_path, **env):
    manager, client = _start(cls, tmp_path, **env)
    try:
        content, out = _run(client, PROBE)
        assert content["status"] == "ok", content
        return eval(out), manager  # a repr of plain values, printed by the probe above
    finally:
        client.stop_channels()
        manager.shutdown_kernel(now=False)


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as stat:
            return stat.read().split()[2] != "Z"
    except FileNotFoundError:
        return False


def test_a_warm_kernel_sees_what_a_cold_one_sees(tmp_path):
    cold, cold_manager = _probe(KernelManager, tmp_path, SCARA_WARM_PROBE="x")
    warm, warm_manager = _probe(WarmKernelManager, tmp_path, SCARA_WARM_PROBE="x")
    again, _ = _probe(WarmKernelManager, tmp_path, SCARA_WARM_PROBE="y")
    # the cold one ran ipykernel's own command, the warm ones the client's
    assert cold_manager.format_kernel_cmd()[1:3] == ["-m", "ipykernel_launcher"]
    assert warm_manager.format_kernel_cmd()[1:3] == ["-S", str(CLIENT)]
    # working directory, the launcher's path, sys.path and the environment, as a fresh kernel has them
    assert warm[:4] == cold[:4]
    assert again[3] == "y"
    # the report's plan on the compiled loop (numba was imported by the zygote), the cold kernel's bit for bit
    assert warm[4:7] == cold[4:7] and cold[4:6] == ("numba", 34_793)
    # a child of the zygote, not of the process that asked (the client's parent is)
    assert cold[8] and not warm[8]
    # numpy's legacy generator drawn afresh in each kernel, as each fresh import draws it
    assert warm[9] != again[9]
    assert not _alive(warm[10]) and not _alive(again[10])  # shut down with their clients


def test_an_interrupt_reaches_the_kernel_and_a_killed_client_takes_its_kernel(tmp_path):
    manager, client = _start(WarmKernelManager, tmp_path)
    try:
        threading.Timer(1.0, manager.interrupt_kernel).start()
        content, out = _run(client, "import os\nprint(os.getpid())\nwhile True:\n    pass", timeout=30)
        assert content["status"] == "error" and content["ename"] == "KeyboardInterrupt"
        pid = int(out)
        assert _run(client, "1 + 1")[0]["status"] == "ok"  # still running after the interrupt
    finally:
        client.stop_channels()
        manager.shutdown_kernel(now=True)  # SIGKILL to the client's process group: the kernel is not in it
    deadline = time.monotonic() + 10
    while _alive(pid) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not _alive(pid)


def test_another_environment_for_the_preloaded_libraries_gets_a_cold_kernel(tmp_path):
    # MPLBACKEND is read when matplotlib is imported, which the zygote did under its own environment
    probe = "import os, sys\nprint(os.getppid() == int(os.environ['JPY_PARENT_PID']))"
    manager, client = _start(WarmKernelManager, tmp_path, MPLBACKEND="svg")
    try:
        assert _run(client, probe)[1].strip() == "True"  # the client became the kernel itself
        assert _run(client, "import matplotlib\nprint(matplotlib.get_backend())")[1].strip() == "svg"
    finally:
        client.stop_channels()
        manager.shutdown_kernel(now=False)
