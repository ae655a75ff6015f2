"""The grading processes forked from a clean *zygote*: one per grading run, that only imported what they import.

A grading process (:mod:`._child`) spends about 0.3 CPU-s importing numpy and the library before its
first cell; ``nbgrader autograde`` starts one per submitted notebook. So the first grading job of a
process (an ``nbgrader autograde`` run) starts a zygote, ``python -m
scara_course.course.grading._forkserver SOCKET``, which sets the grading process's limits, hides numba
as the grading process does, imports what :mod:`._child` imports (and nothing else), never runs a cell,
and forks one grading process per job. Each child is still a process no submission ever ran in: the
zygote ran none, and what one child changes (a rebound ``numpy.linalg.norm``, a module's state) lives in
that child's memory only. Before the job runs, the child takes its own session and process group, the
job's working directory, environment and standard streams, and fresh seeds for numpy's and Python's
global generators (a fresh process's draw; the hidden tests' inputs come from ``grading_rng``, seeded
by the secret, not from these); the cell time limit is the child's own timer, as in a plain process.

The zygote dies with the process that started it: its standard input is a pipe from that process, and
when the pipe closes (the grading run ended, or was killed) it kills the children left and exits. A
child whose client went away is killed. Where there is no ``fork`` (Windows), the zygote cannot start,
the job asks for another interpreter or for an environment the zygote's imports would read otherwise
(:data:`IMPORT_TIME`), :mod:`._runner` starts a plain ``python`` process instead, with the same result.
"""

from __future__ import annotations

import atexit
import json
import os
import selectors
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time
import traceback

HEADER = struct.Struct("!I")
# the variables a job may set otherwise than the zygote's environment: read while the job runs, not at import
PER_JOB = frozenset({"SCARA_COURSE_STUDENT_DIR", "SCARA_COURSE_GRADING_SECRET"})


def _fingerprint(env: dict) -> tuple:
    return tuple(sorted((k, v) for k, v in env.items() if k not in PER_JOB))


# --- the client side (in the grading run's process, :mod:`._runner`)


class ForkServer:
    """One zygote of this process, for one interpreter and one environment (but :data:`PER_JOB`)."""

    def __init__(self, python: str, env: dict, *, startup_timeout: float = 60):
        self.python, self.fingerprint = python, _fingerprint(env)
        self.folder = tempfile.mkdtemp(prefix="scara-grading-zygote-")
        self.path = os.path.join(self.folder, "socket")
        self.process = subprocess.Popen(
            [python, "-m", "scara_course.course.grading._forkserver", self.path],
            env={k: v for k, v in env.items() if k not in PER_JOB},
            cwd=self.folder,
            stdin=subprocess.PIPE,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        deadline = time.monotonic() + startup_timeout
        while not os.path.exists(self.path):
            if self.process.poll() is not None or time.monotonic() > deadline:
                self.close()
                raise OSError("the grading zygote did not start")
            time.sleep(0.01)

    def alive(self) -> bool:
        return self.process.poll() is None

    def close(self) -> None:
        """Close the zygote's standard input: it kills its children left and exits."""
        try:
            if self.process.stdin is not None:
                self.process.stdin.close()
            self.process.wait(timeout=10)
        except Exception:
            self.process.kill()
            self.process.wait()
        for name in ("socket", "socket.new"):
            try:
                os.unlink(os.path.join(self.folder, name))
            except OSError:
                pass
        try:
            os.rmdir(self.folder)
        except OSError:
            pass

    def run(self, args: list[str], *, cwd: str, env: dict, stdout: int, stderr: int, timeout: float) -> int | None:
        """Run ``_child.main(*args)`` in a forked child: its exit code, or None when stopped after ``timeout`` s.

        Raises OSError when the zygote cannot take the job (then nothing ran).
        """
        conn = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        try:
            conn.settimeout(10)
            conn.connect(self.path)
            payload = json.dumps({"args": args, "cwd": cwd, "env": env}).encode()
            with open(os.devnull, "rb") as devnull:
                socket.send_fds(conn, [HEADER.pack(len(payload)) + payload], [devnull.fileno(), stdout, stderr])
            reply = _line(conn)
            if not reply.startswith(b"pid "):
                raise OSError("the grading zygote did not fork")
            pid = int(reply.split()[1])
        except BaseException:
            conn.close()
            raise
        try:  # from here on the child runs: no error may let the job run twice
            conn.settimeout(max(timeout, 0.001))
            try:
                line = _line(conn)  # "exit N" once the zygote has reaped the child
            except TimeoutError:
                _kill(pid)  # its own process group: the child and anything it started
                conn.settimeout(10)
                try:
                    _line(conn)
                except OSError:
                    pass
                return None
            except OSError:
                _kill(pid)
                return 1
            return int(line.split()[1]) if line.startswith(b"exit ") else 1
        finally:
            conn.close()


def _line(conn: socket.socket) -> bytes:
    data = b""
    while not data.endswith(b"\n"):
        more = conn.recv(256)
        if not more:
            break
        data += more
    return data


_SERVERS: dict = {}  # (pid, python, environment) -> ForkServer: this process's zygotes


def server_for(python: str, env: dict) -> ForkServer | None:
    """This process's zygote for ``python`` and ``env``, started on first use; None where there can be none."""
    if not hasattr(os, "fork") or not hasattr(socket, "send_fds") or not hasattr(socket, "AF_UNIX"):
        return None
    key = (os.getpid(), python, _fingerprint(env))
    server = _SERVERS.get(key)
    if server is not None and server.alive():
        return server
    try:
        server = ForkServer(python, env)
    except OSError:
        return None
    _SERVERS[key] = server
    atexit.register(server.close)
    return server


# --- the zygote (``python -m scara_course.course.grading._forkserver SOCKET``)


def _request(conn: socket.socket):
    data, fds, _, _ = socket.recv_fds(conn, 1 << 20, 3)
    while len(data) < HEADER.size or len(data) < HEADER.size + HEADER.unpack_from(data)[0]:
        more = conn.recv(1 << 20)
        if not more:
            raise ConnectionError("the client closed before its request ended")
        data += more
    (length,) = HEADER.unpack_from(data)
    return json.loads(data[HEADER.size : HEADER.size + length]), fds


def _kill(pid: int) -> None:
    try:
        os.killpg(pid, signal.SIGKILL)
    except OSError:
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass


def _grade(request: dict, fds: list[int]) -> None:
    """In the forked child: become the grading process the client asked for (never returns)."""
    code = 1
    try:
        for signum in (signal.SIGCHLD, signal.SIGTERM, signal.SIGHUP, signal.SIGINT, signal.SIGPIPE):
            signal.signal(signum, signal.SIG_DFL)
        os.setsid()  # a session and process group of its own: killed as a group on a timeout
        for target, fd in enumerate(fds):
            os.dup2(fd, target)
        for fd in fds:
            if fd > 2:
                os.close(fd)
        os.chdir(request["cwd"])
        os.environ.clear()
        os.environ.update(request["env"])
        import random

        import numpy

        random.seed()  # as a fresh process draws them (CPython reseeds random at fork; said here all the same)
        numpy.random.seed()  # noqa: NPY002 (the legacy global generator from fresh entropy, as a fresh import seeds it)
        from scara_course.course.grading import _child

        sys.argv = [_child.__file__, *request["args"]]
        _child.main(*request["args"])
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


def serve(path: str) -> None:
    from scara_course.course.grading import _child

    _child.prepare()  # the grading process's limits, numba hidden, then its imports: inherited by every child
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # a Ctrl-C at the terminal is for the grading run
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(path + ".new")
    listener.listen(16)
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
    children: dict[int, socket.socket] = {}

    def reap() -> None:
        while True:
            try:
                pid, status = os.waitpid(-1, os.WNOHANG)
            except ChildProcessError:
                return
            if pid == 0:
                return
            conn = children.pop(pid, None)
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
                    if len(fds) != 3:
                        conn.close()
                        continue
                    sys.stdout.flush()
                    sys.stderr.flush()
                    pid = os.fork()
                    if pid == 0:
                        signal.set_wakeup_fd(-1)
                        selector.close()
                        listener.close()
                        for other in children.values():
                            other.close()
                        conn.close()
                        os.close(wake_r)
                        os.close(wake_w)
                        _grade(request, fds)
                    conn.settimeout(None)
                    conn.sendall(f"pid {pid}\n".encode())
                    children[pid] = conn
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
                if not os.read(sys.stdin.fileno(), 4096):  # the grading run has ended: so do its children
                    for pid in list(children):
                        _kill(pid)
                    for pid, conn in children.items():
                        try:
                            _, status = os.waitpid(pid, 0)
                            conn.sendall(f"exit {os.waitstatus_to_exitcode(status)}\n".encode())
                        except OSError:
                            pass
                    return
            else:  # a client's socket, readable only once the client has gone: so goes its child
                pid = key.data
                if not key.fileobj.recv(4096) and pid in children:
                    _kill(pid)
                    selector.unregister(key.fileobj)
                    key.fileobj.close()
                    children.pop(pid)  # reaped later, with nobody to tell


if __name__ == "__main__":
    serve(sys.argv[1])
