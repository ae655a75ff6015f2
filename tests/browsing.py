"""What the browser tests share: Debian's Chromium, launched hermetically, and the web servers they start.

``test_browser`` (the matplotlib explorer in Voila and JupyterLab), ``test_live`` (the live explorer)
and ``test_site`` (the built site) drive pages in headless Chromium through Playwright. The browser
is never downloaded: Playwright starts Debian's ``chromium`` by its path, and a test skips (saying
why) where it or Playwright is missing. Every server runs in its own process group on a free
loopback port and is ended, kernels and all, whatever the test did.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]

#: Debian's Chromium (the /usr/bin launcher script sets up the real binary's flags and libraries).
CHROMIUM = shutil.which("chromium") or ("/usr/bin/chromium" if os.access("/usr/bin/chromium", os.X_OK) else None)

#: A quiet, hermetic headless run: no GPU, no sandbox (CI runs as root), no first-run or background
#: traffic; every host name except loopback fails to resolve at once, and every connection that is not
#: to loopback goes to a proxy on a closed loopback port (so it fails at once, an IP address too: Chromium
#: never proxies loopback), so the page never reaches outside this machine (the course's pages ask for
#: nothing outside: the tests record every request, ``only_requests_to``).
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-dev-shm-usage",
    # WebGL without a GPU, by Chromium's software renderer: the latency benchmark's WebGL floor and the older
    # three.js front ends it measures (--bundle); the explorer itself draws on a 2D canvas
    "--enable-unsafe-swiftshader",
    "--use-angle=swiftshader",
    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
    "--proxy-server=http://127.0.0.1:1",
]


def class_extensions_only() -> str:
    """The server option that turns the instructor extra's server extensions off, as a class's servers run.

    Its one home is ``benchmarks/classroom.py`` (a standalone script, loaded here from its file when asked):
    nbgrader's extensions and Notebook 7 are not in a class's environment and no browser test opens them.
    """
    import importlib.util

    spec = importlib.util.spec_from_file_location("_classroom_benchmark", REPO / "benchmarks" / "classroom.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.CLASS_EXTENSIONS_ONLY


#: How often a ``page.wait_for_function`` predicate is evaluated, in ms. Playwright's default polls on every
#: animation frame, which makes headless Chromium draw 60 frames a second for the whole wait (about 0.09
#: CPU-s a second of waiting, against 0.01 at this interval); the waits are for plans of seconds.
POLL_MS = 100

#: Where the browser tests keep their pictures of pages that passed (``SCARA_COURSE_SCREENSHOTS``, a
#: folder): none unless asked, since a full-page screenshot costs Chromium about a CPU-second in software
#: rendering. A failed page's picture is always saved (in pytest's temporary folder otherwise).
SCREENSHOTS = os.environ.get("SCARA_COURSE_SCREENSHOTS") or None


def screenshot_folder(tmp_path_factory, name: str) -> Path:
    """``SCARA_COURSE_SCREENSHOTS/<name>`` when set, else a temporary folder (for failures' pictures)."""
    if SCREENSHOTS is None:
        return tmp_path_factory.mktemp(name)
    folder = Path(SCREENSHOTS) / name
    folder.mkdir(parents=True, exist_ok=True)
    return folder


#: How long a server may take to answer HTTP on a busy 2-core machine.
SERVER_TIMEOUT_S = 60


def venv_tool(name):
    """Path of a console script next to the running interpreter (the servers run the tests' environment)."""
    path = Path(sys.executable).parent / name
    if not path.exists():
        pytest.skip(f"{name} is not installed next to {sys.executable}; pip install -e '.[lab]'")
    return str(path)


def free_port():
    """A loopback TCP port that was free a moment ago (the kernel picks it when we bind port 0)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def jupyter_env(home):
    """Environment with fresh temporary user-level Jupyter folders under ``home``.

    ``JUPYTER_CONFIG_DIR``/``JUPYTER_DATA_DIR``/``JUPYTER_RUNTIME_DIR`` replace only the *user*
    folders; the environment's ``share/jupyter`` (lab extensions of ipywidgets and ipympl, the
    kernel spec) and ``etc/jupyter`` (enabled server extensions) stay on the search path.
    """
    env = dict(os.environ)
    for var, sub in (
        ("JUPYTER_CONFIG_DIR", "config"),
        ("JUPYTER_DATA_DIR", "data"),
        ("JUPYTER_RUNTIME_DIR", "runtime"),
    ):
        (home / sub).mkdir(parents=True, exist_ok=True)
        env[var] = str(home / sub)
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    env["PYTHONUNBUFFERED"] = "1"
    env.pop("DISPLAY", None)  # a kernel must never try to open a window
    return env


def log_tail(path, n=40):
    """The last ``n`` lines of a server log, for failure messages."""
    try:
        return "\n".join(Path(path).read_text(errors="replace").splitlines()[-n:])
    except OSError:
        return "(no log)"


class Server:
    """A web server in its own process group, logged to a file, ended with its kernels by :meth:`stop`.

    Parameters
    ----------
    argv : list of str
        The command; ``{port}`` in an item is replaced by a free loopback port.
    cwd : pathlib.Path
        Its working folder.
    env : dict
        Its environment.
    log_path : pathlib.Path
        Where its stdout and stderr go.
    probe : str
        URL path that answers once the server is ready.
    """

    def __init__(self, argv, cwd, env, log_path, probe="/"):
        self.argv, self.cwd, self.env, self.log_path, self.probe = list(argv), cwd, env, Path(log_path), probe
        self.proc = None
        self.port = None

    @property
    def url(self):
        return f"http://127.0.0.1:{self.port}"

    def start(self, attempts=3):
        """Start and wait until it answers HTTP; a server that dies first gets another port.

        A port found free can be taken before the server binds it, hence the few attempts.
        """
        for _ in range(attempts):
            self.port = free_port()
            argv = [a.replace("{port}", str(self.port)) for a in self.argv]
            with open(self.log_path, "ab") as log:
                log.write(f"\n$ {' '.join(argv)}\n".encode())
                log.flush()
                self.proc = subprocess.Popen(
                    argv,
                    cwd=self.cwd,
                    env=self.env,
                    stdin=subprocess.DEVNULL,
                    stdout=log,
                    stderr=subprocess.STDOUT,
                    start_new_session=True,  # own process group: its kernels are ended with it
                )
            if self._answers():
                return self
            self.stop()
        raise RuntimeError(f"{self.argv[0]} did not answer on {self.url}{self.probe}:\n{log_tail(self.log_path)}")

    def _answers(self):
        deadline = time.monotonic() + SERVER_TIMEOUT_S
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                return False
            try:
                with urllib.request.urlopen(self.url + self.probe, timeout=5) as response:
                    return response.status < 500
            except urllib.error.HTTPError as err:
                return err.code < 500
            except OSError:
                time.sleep(0.3)
        return False

    def stop(self):
        """SIGTERM to the whole group, SIGKILL to whatever is left after 10 s."""
        if self.proc is None:
            return
        with contextlib.suppress(ProcessLookupError):
            os.killpg(self.proc.pid, signal.SIGTERM)
        with contextlib.suppress(subprocess.TimeoutExpired):
            self.proc.wait(timeout=10)
        # the server may be gone while a kernel of its group lingers: kill the group regardless
        with contextlib.suppress(ProcessLookupError):
            os.killpg(self.proc.pid, signal.SIGKILL)
        with contextlib.suppress(subprocess.TimeoutExpired):
            self.proc.wait(timeout=5)
        self.proc = None


@contextlib.contextmanager
def sync_playwright():
    """Playwright's synchronous API, started; the test is skipped, saying why, without Chromium or Playwright."""
    if CHROMIUM is None:
        pytest.skip("Chromium is not installed (Debian: apt-get install chromium); the browser tests need it")
    sync_api = pytest.importorskip(
        "playwright.sync_api", reason="playwright is not installed: pip install -e '.[test]'"
    )
    with sync_api.sync_playwright() as pw:
        yield pw


def persistent_chromium(pw, profile, height: int, timeout_ms: int):
    """Headless Debian Chromium with a fresh profile in ``profile``, a 1280 x ``height`` viewport, one timeout."""
    context = pw.chromium.launch_persistent_context(
        str(profile),
        executable_path=CHROMIUM,
        headless=True,
        args=CHROMIUM_ARGS,
        viewport={"width": 1280, "height": height},
        timeout=timeout_ms,
    )
    context.set_default_timeout(timeout_ms)
    return context


class Requests(list):
    """URLs of the requests that ``only_requests_to`` found outside what is allowed; :meth:`stop` ends it."""

    stop = staticmethod(lambda: None)


#: Schemes that name no request on a network or a disk (Playwright's routes never see them either).
IN_PAGE = ("data:", "blob:", "about:")


def only_requests_to(target, allowed) -> Requests:
    """Record every request of ``target`` (a page or a browser context) whose URL is not ``allowed(url)``.

    Returns the list those URLs fill (``.stop()`` ends the recording). Such a request does not reach
    outside the machine: Chromium resolves no host name but loopback and connects only to loopback
    (``CHROMIUM_ARGS``). The requests are watched, not routed: a Playwright route sends every request
    through this process and turns the browser's cache off, which made Chromium fetch and parse every
    page's scripts, styles and fonts anew (about 15 CPU-s over the site's pages).
    """
    outside = Requests()

    def record(request):
        url = request.url
        if not url.startswith(IN_PAGE) and not allowed(url):
            outside.append(url)

    target.on("request", record)
    outside.stop = lambda: target.remove_listener("request", record)
    return outside


@contextlib.contextmanager
def voila(notebook, home):
    """``voila <notebook>`` as the README runs it, from the repository root, on a free loopback port.

    ``home`` holds its user-level Jupyter folders and its log (``voila.log``). Yields the started
    :class:`Server`; it is stopped, kernels and all, on leaving.
    """
    server = Server(
        [
            venv_tool("voila"),
            "--Voila.config_file_paths=scara_course/views/jupyter",  # the README's command
            str(notebook),
            "--no-browser",
            "--port={port}",
            "--Voila.ip=127.0.0.1",
            "--Voila.port_retries=0",
            "--show_tracebacks=True",
        ],
        cwd=REPO,
        env=jupyter_env(home),
        log_path=home / "voila.log",
    )
    try:
        yield server.start()
    finally:
        server.stop()
