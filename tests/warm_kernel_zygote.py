"""The zygote of tests/warm_kernels.py: import what kernels import, then fork one kernel per request.

``python warm_kernel_zygote.py SOCKET``: listens on the Unix socket SOCKET (it appears once the zygote
listens), forks a kernel for each client (tests/warm_kernel_client.py), reports each kernel's pid and
exit status to its client, kills a kernel whose client went away, and when its stdin closes (the
process that started it has ended) kills the kernels left and exits.
"""

from __future__ import annotations

import importlib
import json
import os
import selectors
import signal
import socket
import struct
import sys
import traceback

# what a course notebook's kernel imports before its first cell does any work: ipykernel, and what
# `%matplotlib inline` and `import numpy as np` bring; and numba, whose first use in a process (its
# import and its compiler's set-up, `_warm_numba`) costs 1.2 of the 1.3 CPU-s of a kernel's first plan
PRELOAD = (
    "ipykernel.kernelapp",
    "ipykernel.ipkernel",
    "ipykernel.zmqshell",
    "numpy",
    "matplotlib",
    "matplotlib.pyplot",
    "matplotlib_inline.backend_inline",
    "numba",
)
# variables those imports (or Python's start) read: a kernel asked for with other values is started cold
SENSITIVE = (
    "PYTHONPATH",
    "PYTHONHOME",
    "PYTHONHASHSEED",
    "PYTHONWARNINGS",
    "PYTHONNOUSERSITE",
    "PYTHONSAFEPATH",
    "PYTHONDONTWRITEBYTECODE",
    "PYTHONUTF8",
    "PYTHONIOENCODING",
    "PYTHONOPTIMIZE",
    "MPLBACKEND",
    "MPLCONFIGDIR",
    "OPENBLAS_NUM_THREADS",
    "OMP_NUM_THREADS",
    "MKL_NUM_THREADS",
    "NUMEXPR_NUM_THREADS",
    "VIRTUAL_ENV",
    "HOME",
    "TMPDIR",
    "LANG",
    "LC_ALL",
    "LC_CTYPE",
)
SENSITIVE_PREFIXES = ("NUMBA_",)  # numba reads its whole configuration from these when imported
HEADER = struct.Struct("!I")
# IPKernelApp's traits whose defaults ipykernel reads from the environment at import
TRAIT_VARIABLES = (("parent_handle", "JPY_PARENT_PID"), ("interrupt", "JPY_INTERRUPT_EVENT"))


def _request(conn: socket.socket):
    """(the request, its three file descriptors) read from a client."""
    data, fds, _, _ = socket.recv_fds(conn, 1 << 20, 3)
    while len(data) < HEADER.size or len(data) < HEADER.size + HEADER.unpack_from(data)[0]:
        more = conn.recv(1 << 20)
        if not more:
            raise ConnectionError("the client closed before its request ended")
        data += more
    (length,) = HEADER.unpack_from(data)
    return json.loads(data[HEADER.size : HEADER.size + length]), fds


def _kernel(request: dict, fds: list[int]) -> None:
    """In the forked child: become the kernel the client asked for (never returns)."""
    code = 1
    try:
        for signum in (signal.SIGCHLD, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT):
            signal.signal(signum, signal.SIG_DFL)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        os.setsid()  # a process group of its own, as the client has one
        for target, fd in enumerate(fds):
            os.dup2(fd, target)
        for fd in fds:
            if fd > 2:
                os.close(fd)
        os.chdir(request["cwd"])
        os.environ.clear()
        os.environ.update(request["env"])
        import ipykernel_launcher

        # as `python -m ipykernel_launcher` has them: the launcher's path first; the script's folder (there,
        # the working directory) out of sys.path, which the kernel puts back as ''
        sys.argv = [ipykernel_launcher.__file__, *request["args"]]
        del sys.path[0]
        # ipykernel read these from the environment when the zygote imported it (class defaults)
        handles = [
            f"--IPKernelApp.{name}={os.environ[variable]}"
            for name, variable in TRAIT_VARIABLES
            if variable in os.environ
        ]
        sys.argv[1:1] = handles
        import numpy

        numpy.random.seed()  # noqa: NPY002 (the legacy global generator from fresh entropy, as a fresh import seeds it)
        from ipykernel import kernelapp

        kernelapp.launch_new_instance()
        code = 0
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    except BaseException:
        traceback.print_exc()
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(code)


def _sensitive(env) -> dict:
    """The values of the variables the preloaded libraries read (absent ones as None)."""
    found = {name: env.get(name) for name in SENSITIVE}
    found.update({name: value for name, value in env.items() if name.startswith(SENSITIVE_PREFIXES)})
    return found


def _warm_numba() -> None:
    """Set up numba's compiler once (its registries and LLVM): a trivial function compiled, not cached.

    A kernel's first plan then only loads the descent loop from numba's cache (0.1 CPU-s, not 1.3).
    Nothing of the course's is compiled or loaded here: the loop, and the canary that checks it
    (`scara_course.planning._fast`), run in the kernel as in any fresh process.
    """
    numba = sys.modules.get("numba")
    if numba is not None:
        numba.njit(lambda x: x + 1)(1)


def _warm_tracebacks() -> None:
    """Format one traceback as a kernel does (IPython's ``Context`` mode), of an error raised here, not in a cell.

    A kernel's first traceback cost 0.28 CPU-s, 0.25 of them filling caches that depend only on the
    imported modules: ``inspect.getmodule``'s map of every module's file (about a thousand modules with
    numba loaded, each path resolved), and the highlighter's set-up. Filled here once, every forked kernel
    finds them, and its first traceback costs 0.03 CPU-s; what a traceback says is read from the frames.
    (Nearly every graded submission's kernel prints one: an unsolved work cell raises NotImplementedError.)
    """
    try:
        from IPython.core.ultratb import AutoFormattedTB
    except ImportError:
        return
    try:
        exec(compile("raise ValueError('the zygote warms its traceback formatter')", "<zygote>", "exec"), {})
    except ValueError:
        AutoFormattedTB(mode="Context").structured_traceback(*sys.exc_info())


def _kill(pid: int) -> None:
    try:
        os.killpg(pid, signal.SIGKILL)
    except OSError:
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass


def main(path: str) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # a Ctrl-C at the terminal is for the test run
    for name in PRELOAD:
        try:
            importlib.import_module(name)
        except ImportError:
            pass
    _warm_numba()
    _warm_tracebacks()
    baseline = _sensitive(os.environ)
    serve(path, lambda request: _sensitive(request["env"]) == baseline, _kernel)


def serve(path: str, accepts, become) -> None:
    """Listen on ``path``; for each client whose request ``accepts(request)`` holds, fork a child that runs
    ``become(request, fds)`` (it never returns); answer the others "cold". Shared with tests/warm_commands.py."""
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(path + ".new")
    listener.listen(64)
    os.rename(path + ".new", path)  # the path appears once the zygote listens
    wake_r, wake_w = os.pipe()
    os.set_blocking(wake_r, False)
    os.set_blocking(wake_w, False)
    signal.set_wakeup_fd(wake_w)
    signal.signal(signal.SIGCHLD, lambda signum, frame: None)
    selector = selectors.DefaultSelector()
    selector.register(listener, selectors.EVENT_READ, "listen")
    selector.register(wake_r, selectors.EVENT_READ, "child")
    selector.register(sys.stdin.fileno(), selectors.EVENT_READ, "parent")
    kernels: dict[int, socket.socket] = {}

    def reap() -> None:
        while True:
            try:
                pid, status = os.waitpid(-1, os.WNOHANG)
            except ChildProcessError:
                return
            if pid == 0:
                return
            conn = kernels.pop(pid, None)
            if conn is not None:
                try:
                    conn.sendall(f"exit {os.waitstatus_to_exitcode(status)}\n".encode())
                except OSError:
                    pass
                selector.unregister(conn)
                conn.close()

    while True:
        for key, _ in selector.select():
            if key.data == "listen":
                conn, _ = listener.accept()
                fds: list[int] = []
                try:
                    conn.settimeout(10)
                    request, fds = _request(conn)
                    warm = len(fds) == 3 and request.get("executable") == sys.executable and accepts(request)
                    if not warm:
                        conn.sendall(b"cold\n")
                        conn.close()
                        continue
                    sys.stdout.flush()
                    sys.stderr.flush()
                    pid = os.fork()
                    if pid == 0:
                        signal.set_wakeup_fd(-1)
                        selector.close()
                        listener.close()
                        for other in kernels.values():
                            other.close()
                        conn.close()
                        os.close(wake_r)
                        os.close(wake_w)
                        become(request, fds)
                    conn.settimeout(None)
                    conn.sendall(f"pid {pid}\n".encode())
                    kernels[pid] = conn
                    selector.register(conn, selectors.EVENT_READ, pid)
                except Exception:
                    traceback.print_exc()
                    conn.close()
                finally:
                    for fd in fds:
                        os.close(fd)
            elif key.data == "child":
                try:
                    while os.read(wake_r, 4096):
                        pass
                except BlockingIOError:
                    pass
                reap()
            elif key.data == "parent":
                if not os.read(sys.stdin.fileno(), 4096):  # the process that started the zygote has ended
                    for pid in list(kernels):
                        _kill(pid)
                    for pid in list(kernels):
                        try:
                            os.waitpid(pid, 0)
                        except ChildProcessError:
                            pass
                    return
            else:  # a client's socket: readable only when the client has gone (killed): so goes its kernel
                pid = key.data
                if not key.fileobj.recv(4096) and pid in kernels:
                    _kill(pid)
                    selector.unregister(key.fileobj)
                    key.fileobj.close()
                    kernels.pop(pid)  # reaped later, with nobody to tell


if __name__ == "__main__":
    main(sys.argv[1])
