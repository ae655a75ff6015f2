"""The kernel process a kernel manager sees, for tests/warm_kernels.py (run with ``python -S``: stdlib only).

``python -S warm_kernel_client.py SOCKET ARGS...``: asks the zygote listening on SOCKET for a kernel run
with ARGS (``-f connection.json ...``) in this process's working directory and environment, with this
process's standard streams; forwards every signal it gets to that kernel; exits with its status. Where
the zygote cannot serve, it becomes the kernel itself (``python -m ipykernel_launcher ARGS``).
"""

import json
import os
import signal
import socket
import struct
import sys
import time


def _cold(args):
    os.execv(sys.executable, [sys.executable, "-m", "ipykernel_launcher", *args])


def _line(conn):
    data = b""
    while not data.endswith(b"\n"):
        more = conn.recv(256)
        if not more:
            break
        data += more
    return data


def main():
    path, args = sys.argv[1], sys.argv[2:]
    conn = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    deadline = time.monotonic() + 60  # the zygote's imports, on a busy machine
    while True:
        try:
            conn.connect(path)
            break
        except (FileNotFoundError, ConnectionRefusedError):
            if time.monotonic() > deadline:
                _cold(args)
            time.sleep(0.01)
        except OSError:
            _cold(args)
    request = {"args": args, "cwd": os.getcwd(), "env": dict(os.environ), "executable": sys.executable}
    payload = json.dumps(request).encode()
    try:
        socket.send_fds(conn, [struct.pack("!I", len(payload)) + payload], [0, 1, 2])
        reply = _line(conn)
    except OSError:
        reply = b""
    if not reply.startswith(b"pid "):
        conn.close()
        _cold(args)
    pid = int(reply.split()[1])

    def forward(signum, frame):
        try:
            os.kill(pid, signum)
        except ProcessLookupError:
            pass

    for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGUSR1, signal.SIGUSR2):
        signal.signal(signum, forward)
    line = _line(conn)  # "exit N" when the kernel has ended (a signal handled meanwhile resumes the wait)
    code = int(line.split()[1]) if line.startswith(b"exit ") else 1
    os._exit(code if code >= 0 else 128 - code)


if __name__ == "__main__":
    main()
