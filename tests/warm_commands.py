"""A command line (``nbgrader ...``) run as written, in a process forked from one that has imported the program.

tests/test_guide.py runs the instructor guide's commands with ``bash``, as the guide writes them; thirteen
of them are ``nbgrader ...``, and each spent about 2.1 of its 2.3 CPU-s importing nbgrader (Jupyter's
applications, nbconvert, SQLAlchemy: 1,250 modules; measured 2026-12-21). :func:`warm_programs` starts a
*zygote* that imports the program's module once and puts a folder first on the command's ``PATH`` whose
``nbgrader`` is a small client (``python -S`` this file ``run ...``: the standard library only). Bash
still reads and splits the command line and finds ``nbgrader`` on ``PATH``; the client hands the zygote
its arguments, working directory, environment and standard streams, forwards every signal it gets, and
exits with the command's status. The zygote forks a child that takes all of those, as the console script
would have them (``sys.argv``, ``sys.path[0]`` the script's folder), runs the script's ``main()``, then
what an interpreter runs at exit (the threads joined, the ``atexit`` functions). Nothing ran in the zygote
but the imports (:data:`PROGRAMS`).

What was imported was imported under the zygote's environment: a command whose environment differs in
anything but :data:`PER_COMMAND` (the home folder, which Jupyter reads when the application starts, and
what bash itself sets), or that names another interpreter, runs the ordinary way (the client ``exec``\\ s
the console script), as it does when the zygote cannot be reached.
"""

from __future__ import annotations

import contextlib
import json
import os
import pathlib
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
# console script -> (the module its main() is in, what the zygote imports)
PROGRAMS = {"nbgrader": ("nbgrader.apps.nbgraderapp", ("nbgrader.apps.nbgraderapp",))}
PER_COMMAND = frozenset({"HOME", "PWD", "OLDPWD", "SHLVL", "_"})


def _same(env: dict) -> dict:
    return {k: v for k, v in env.items() if k not in PER_COMMAND}


@contextlib.contextmanager
def warm_programs(env: dict, names=("nbgrader",)):
    """``env`` with a folder first on its ``PATH`` where each of ``names`` runs in a fork of a zygote
    started with that environment (a command run with it, its home folder aside, is served warm).
    ``SCARA_COURSE_TEST_COLD_COMMANDS=1``: ``env`` as it is (every command started the ordinary way)."""
    if sys.platform == "win32" or os.environ.get("SCARA_COURSE_TEST_COLD_COMMANDS"):
        yield env
        return
    folder = pathlib.Path(tempfile.mkdtemp(prefix="scara-warm-commands-"))
    path = str(folder / "socket")
    bin_dir = folder / "bin"
    bin_dir.mkdir()
    env = dict(env, PATH=os.pathsep.join(filter(None, [str(bin_dir), env.get("PATH")])))
    program_dir = pathlib.Path(sys.executable).parent
    processes = []
    for name in names:
        program = program_dir / name
        sock = f"{path}-{name}"
        zygote = f'exec "{sys.executable}" "{HERE / "warm_commands.py"}" serve "{sock}" "{program}"'
        processes.append(
            subprocess.Popen(
                ["bash", "-c", zygote],  # started as the commands are: its environment is theirs, as bash passes it
                env=env,
                stdin=subprocess.PIPE,
                stdout=subprocess.DEVNULL,
                stderr=None,
            )
        )
        shim = bin_dir / name
        shim.write_text(
            f'#!/bin/sh\nexec "{sys.executable}" -S "{HERE / "warm_commands.py"}" run "{sock}" "{program}" "$@"\n'
        )
        shim.chmod(0o755)
    try:
        yield env
    finally:
        for process in processes:
            try:
                process.stdin.close()  # the zygote kills the commands left and exits
                process.wait(timeout=10)
            except Exception:
                process.kill()
                process.wait()
        shutil.rmtree(folder, ignore_errors=True)


# --- the zygote


def _command(program: str, module: str):
    def become(request: dict, fds: list[int]) -> None:
        """In the forked child: the console script ``program`` run with the client's arguments (never returns)."""
        code = 1
        try:
            for signum in (signal.SIGCHLD, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGPIPE):
                signal.signal(signum, signal.SIG_DFL)
            signal.signal(signal.SIGINT, signal.default_int_handler)
            os.setsid()  # a process group of its own (the client forwards signals to it)
            for target, fd in enumerate(fds):
                os.dup2(fd, target)
            for fd in fds:
                if fd > 2:
                    os.close(fd)
            os.chdir(request["cwd"])
            os.environ.clear()
            os.environ.update(request["env"])
            sys.argv = [program, *request["args"]]
            import importlib

            result = importlib.import_module(module).main()
            code = 0 if result is None else (result if isinstance(result, int) else 1)
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
            if exc.code is not None and not isinstance(exc.code, int):
                print(exc.code, file=sys.stderr)
        except BaseException:
            import traceback

            traceback.print_exc()
        finally:
            try:
                import atexit
                import threading

                threading._shutdown()  # what the interpreter does at exit: non-daemon threads joined,
                atexit._run_exitfuncs()  # then the atexit functions
                sys.stdout.flush()
                sys.stderr.flush()
            finally:
                os._exit(code)

    return become


def serve(path: str, program: str) -> None:
    import importlib

    from warm_kernel_zygote import serve as serve_forks

    module, preload = PROGRAMS[pathlib.Path(program).name]
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # a Ctrl-C at the terminal is for the test run
    sys.path[0] = os.path.dirname(
        program
    )  # as the console script has it (this file's folder only for the import above)
    for name in preload:
        importlib.import_module(name)
    baseline = _same(os.environ)
    serve_forks(path, lambda request: _same(request["env"]) == baseline, _command(program, module))


# --- the client (``python -S warm_commands.py run SOCKET PROGRAM ARGS...``: the standard library only)


def _line(conn):
    data = b""
    while not data.endswith(b"\n"):
        more = conn.recv(256)
        if not more:
            break
        data += more
    return data


def run(path: str, program: str, args: list[str]) -> None:
    def cold():
        os.execv(program, [program, *args])

    conn = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    deadline = time.monotonic() + 60  # the zygote's imports, on a busy machine
    while True:
        try:
            conn.connect(path)
            break
        except (FileNotFoundError, ConnectionRefusedError):
            if time.monotonic() > deadline:
                cold()
            time.sleep(0.01)
        except OSError:
            cold()
    request = {"args": args, "cwd": os.getcwd(), "env": dict(os.environ), "executable": sys.executable}
    payload = json.dumps(request).encode()
    try:
        socket.send_fds(conn, [struct.pack("!I", len(payload)) + payload], [0, 1, 2])
        reply = _line(conn)
    except OSError:
        reply = b""
    if not reply.startswith(b"pid "):
        conn.close()
        cold()
    pid = int(reply.split()[1])

    def forward(signum, frame):
        try:
            os.kill(pid, signum)
        except ProcessLookupError:
            pass

    for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGUSR1, signal.SIGUSR2):
        signal.signal(signum, forward)
    line = _line(conn)  # "exit N" when the command has ended
    code = int(line.split()[1]) if line.startswith(b"exit ") else 1
    os._exit(code if code >= 0 else 128 - code)


if __name__ == "__main__":
    if sys.argv[1] == "serve":
        serve(sys.argv[2], sys.argv[3])
    else:
        run(sys.argv[2], sys.argv[3], sys.argv[4:])
