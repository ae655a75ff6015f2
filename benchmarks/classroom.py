"""A class on one hub, measured: ``python benchmarks/classroom.py --students N [--json]``.

Everything runs on 127.0.0.1 and is torn down by PID before the script ends, also on failure:

1. ``deploy/jupyterhub_config.py`` in its trial mode (shared password, SimpleLocalProcessSpawner),
   with a benchmark service allowed to manage users; configurable-http-proxy from npm.
2. N students created and their servers started at once through the REST API (``server_start_s``).
3. Each student logs in with the password and opens the link that ``scara-course link`` prints; the
   course's repository URL is redirected by git's ``insteadOf`` to a bare clone of this checkout, so
   nothing leaves the machine. The pull goes through nbgitpuller's own API, as its page's script does.
4. Each student, at the same time, runs a course notebook (``--notebook``, by default
   ``notebooks/06_gradient_descent.ipynb``) cell by cell on their
   own kernel through the kernel websocket (KernelChannel, the protocol a browser tab speaks), then one explorer update
   (``kernel_start_s``, ``notebook_s``, ``explorer_update_s``; ``peak_rss_mib`` of server and kernel).
5. Nothing lost: a student's edit to the notebook survives a restart of their server and of the hub,
   and pulling the course again, after the instructor pushed a change, keeps it (and brings the change).
6. Voila, as ``deploy/README.md`` runs it (``deploy/jupyter/voila.json``: culling on, no preheating,
   here with a short cull timeout), probed with 1, 4 and 8 sessions rendering the explorer at once;
   each session's tab connects to its kernel and closes, and every kernel must then be freed.

Every process started here carries ``SCARA_CLASSROOM_RUN=<run id>`` in its environment; afterwards
psutil looks for any that is left (``leftover``). ``--json`` prints one object.
"""

from __future__ import annotations

import argparse
import contextlib
import datetime
import json
import os
import pathlib
import random
import re
import secrets
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import urllib.parse
import uuid
from concurrent.futures import ThreadPoolExecutor

import psutil
import requests

ROOT = pathlib.Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from scara_course.course.links import repository_url  # noqa: E402

NOTEBOOK = "notebooks/06_gradient_descent.ipynb"
EXPLORER = "notebooks/09_explorer.ipynb"
DEPLOY = ROOT / "deploy"
MARKER = "SCARA_CLASSROOM_RUN"
MAX_STUDENTS = 8
VOILA_SESSIONS = (1, 4, 8)
VOILA_CULL_S = 6  # the probe's cull timeout; deploy/jupyter/voila.json says 300 s for a class
HTTP_TIMEOUT = 30

EXPLORER_UPDATE = """
import json as _json, time as _time
from scara_course.views.widgets import obstacle_explorer as _obstacle_explorer
_explorer = _obstacle_explorer()
_before = (_explorer.updates, _explorer.renders)
_slider = _explorer.obstacle_sliders[1][0]
_t = _time.perf_counter()
_slider.value = round(_slider.value + 0.05, 3)
_elapsed = _time.perf_counter() - _t
assert (_explorer.updates, _explorer.renders) == (_before[0] + 1, _before[1] + 1), (_before, _explorer.updates)
assert _explorer.error is None, _explorer.error
print(_json.dumps({"explorer_update_s": _elapsed, "status": _explorer.plan.status}))
"""


#: Server extensions that come with the instructor extra (nbgrader's, and Notebook 7 that nbgrader requires),
#: not with the extras a class installs (``lab``, ``hub``): turned off in the students' servers, so that a
#: machine with everything installed (a developer's, CI's) starts the servers a class has.
INSTRUCTOR_EXTENSIONS = (
    "notebook",
    "nbgrader.server_extensions.formgrader",
    "nbgrader.server_extensions.validate_assignment",
    "nbgrader.server_extensions.assignment_list",
    "nbgrader.server_extensions.course_list",
)
CLASS_EXTENSIONS_ONLY = f"--ServerApp.jpserver_extensions={dict.fromkeys(INSTRUCTOR_EXTENSIONS, False)!r}"


class ClassroomError(RuntimeError):
    """A step of the load test failed; the message says which and why."""


def chromium() -> str | None:
    """Debian's Chromium (never a downloaded browser)."""
    return shutil.which("chromium") or ("/usr/bin/chromium" if os.access("/usr/bin/chromium", os.X_OK) else None)


def ephemeral_ports() -> range:
    """The ports the kernel hands out when a process binds port 0 or connects (Linux's range)."""
    try:
        low, high = map(int, pathlib.Path("/proc/sys/net/ipv4/ip_local_port_range").read_text().split())
    except (OSError, ValueError):
        low, high = 32768, 60999
    return range(low, high + 1)


_TAKEN: set[int] = set()


def free_port() -> int:
    """A free loopback port outside the kernel's ephemeral range, never handed out twice by this process.

    The hub keeps its three ports over its restart, a minute or two later. A port from the ephemeral
    range (what binding port 0 gives) can meanwhile become the local end of any connection or a Jupyter
    kernel's socket anywhere on the machine (CI runs other tests beside this one), and the restarted
    hub then fails to bind it and exits with status 1. Below the range a port is only ever taken on
    request, so the check here (a bind, then close) stays true.
    """
    ephemeral = ephemeral_ports()
    candidates = [p for p in range(20_000, 32_768) if p not in ephemeral and p not in _TAKEN]
    random.SystemRandom().shuffle(candidates)
    for port in candidates[:500]:
        with socket.socket() as sock:
            try:
                sock.bind(("127.0.0.1", port))
            except OSError:
                continue
        _TAKEN.add(port)
        return port
    raise ClassroomError("no free loopback port between 20000 and the ephemeral range")


def wait_for(predicate, timeout: float, what: str, interval: float = 0.25):
    """predicate()'s first truthy value within timeout seconds, else ClassroomError naming what."""
    deadline = time.monotonic() + timeout
    last = None
    while time.monotonic() < deadline:
        try:
            value = predicate()
        except (requests.RequestException, OSError) as exc:
            value, last = None, exc
        if value:
            return value
        time.sleep(interval)
    raise ClassroomError(
        f"timed out after {timeout:.0f} s waiting for {what}" + (f" (last error: {last})" if last else "")
    )


def run_git(*args, cwd=None) -> str:
    done = subprocess.run(
        ["git", "-c", "user.name=instructor", "-c", "user.email=instructor@127.0.0.1", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=120,
    )
    if done.returncode:
        raise ClassroomError(f"git {' '.join(args)} failed: {done.stderr.strip()}")
    return done.stdout


# -- processes ---------------------------------------------------------------------------------
def marked_processes(run_id: str) -> list[psutil.Process]:
    """Every process whose environment carries this run's marker."""
    found = []
    for proc in psutil.process_iter(["pid"]):
        with contextlib.suppress(psutil.Error, OSError):
            if proc.environ().get(MARKER) == run_id:
                found.append(proc)
    return found


def describe(procs) -> list[str]:
    out = []
    for proc in procs:
        with contextlib.suppress(psutil.Error):
            out.append(f"{proc.pid} {' '.join(proc.cmdline())[:120]}")
    return out


def stop_process(proc: subprocess.Popen, timeout: float, group: bool = True) -> None:
    """SIGTERM (the process, or its process group), wait, then SIGKILL."""
    if proc.poll() is not None:
        return
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGTERM) if group else proc.terminate()
    try:
        proc.wait(timeout)
    except subprocess.TimeoutExpired:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(10)


def kill_all(procs: list[psutil.Process]) -> None:
    for proc in procs:
        with contextlib.suppress(psutil.Error):
            proc.terminate()
    _, alive = psutil.wait_procs(procs, timeout=10)
    for proc in alive:
        with contextlib.suppress(psutil.Error):
            proc.kill()
    psutil.wait_procs(alive, timeout=10)


def tree_rss(proc: psutil.Process) -> int:
    total = 0
    with contextlib.suppress(psutil.Error):
        for p in [proc, *proc.children(recursive=True)]:
            with contextlib.suppress(psutil.Error):
                total += p.memory_info().rss
    return total


class PeakRss:
    """The largest RSS of a process and its descendants, sampled every 0.2 s in a thread."""

    def __init__(self, proc: psutil.Process):
        self.proc, self.peak, self._stop = proc, 0, threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        while not self._stop.is_set():
            self.peak = max(self.peak, tree_rss(self.proc))
            self._stop.wait(0.2)

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._thread.join(5)
        self.peak = max(self.peak, tree_rss(self.proc))


# -- the hub -----------------------------------------------------------------------------------
class Hub:
    """deploy/jupyterhub_config.py on free loopback ports, with a service token that manages users."""

    def __init__(self, workdir: pathlib.Path, run_id: str, bare: pathlib.Path):
        self.workdir, self.run_id = workdir, run_id
        self.state = workdir / "state"
        self.state.mkdir()
        self.port, hub_port, api_port = free_port(), free_port(), free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.token = secrets.token_hex(32)
        self.password = secrets.token_urlsafe(12)
        self.proc: subprocess.Popen | None = None
        self.starts = 0
        git_rewrite = {
            "GIT_CONFIG_COUNT": "1",
            "GIT_CONFIG_KEY_0": f"url.{bare.as_uri()}.insteadOf",
            "GIT_CONFIG_VALUE_0": repository_url(),
        }
        self.config = workdir / "jupyterhub_config_test.py"
        self.config.write_text(f"""\
c = get_config()  # noqa
load_subconfig({str(DEPLOY / "jupyterhub_config.py")!r})
c.JupyterHub.hub_bind_url = "http://127.0.0.1:{hub_port}"
c.ConfigurableHTTPProxy.api_url = "http://127.0.0.1:{api_port}"
# the course's repository URL points at a bare clone of this checkout: nothing leaves the machine
env = dict(c.Spawner.environment)
env.update({{{MARKER!r}: {run_id!r}, **{git_rewrite!r}}})
c.Spawner.environment = env
for service in c.JupyterHub.services:
    service.setdefault("environment", {{}})[{MARKER!r}] = {run_id!r}
c.JupyterHub.services.append({{"name": "classroom-benchmark", "api_token": {self.token!r}}})
c.JupyterHub.load_roles.append({{"name": "admin", "services": ["classroom-benchmark"]}})
# a class's servers have the extensions of scara-course[lab,hub]: the instructor extra's (nbgrader, Notebook 7)
# stay off where it is installed too (about a CPU-second each server start)
c.Spawner.args = [*(c.Spawner.args if isinstance(c.Spawner.args, list) else []), {CLASS_EXTENSIONS_ONLY!r}]
""")

    def start(self) -> float:
        env = dict(
            os.environ,
            **{
                MARKER: self.run_id,
                "SCARA_HUB_MODE": "trial",
                "SCARA_HUB_PORT": str(self.port),
                "SCARA_HUB_STATE": str(self.state),
                "SCARA_HUB_PASSWORD": self.password,
            },
        )
        env.pop("SCARA_HUB_USERS", None)
        env.pop("SCARA_HUB_IP", None)
        self.starts += 1
        log = open(self.workdir / f"hub-{self.starts}.log", "wb")
        t0 = time.perf_counter()
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "jupyterhub", "-f", str(self.config)],
            cwd=self.state,
            env=env,
            stdout=log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        log.close()

        def up():
            if self.proc.poll() is not None:
                raise ClassroomError(f"the hub exited with status {self.proc.returncode}: {self.log_tail()}")
            return self.api("GET", "/").ok

        wait_for(up, 90, "the hub to answer through its proxy")
        return time.perf_counter() - t0

    def log_tail(self, lines: int = 15) -> str:
        """The hub log's critical and error lines and exception lines first (the cause), then its last lines."""
        text = (self.workdir / f"hub-{self.starts}.log").read_text(errors="replace").splitlines()
        causes = [line for line in text if re.match(r"\[[CE] |\w*(Error|Exception)\b|Traceback", line)]
        return " | ".join([*causes[-8:], "... last lines:", *text[-lines:]])

    def stop(self) -> None:
        """SIGTERM the hub alone: it stops the servers and the proxy itself (as in a real restart)."""
        if self.proc is not None:
            stop_process(self.proc, 60, group=False)
            if self.proc.poll() is None:
                stop_process(self.proc, 10)

    def api(self, method: str, path: str, **kwargs) -> requests.Response:
        headers = {"Authorization": f"token {self.token}"}
        return requests.request(method, f"{self.url}/hub/api{path}", headers=headers, timeout=HTTP_TIMEOUT, **kwargs)

    def checked(self, method: str, path: str, ok=(200, 201, 202, 204), **kwargs) -> requests.Response:
        response = self.api(method, path, **kwargs)
        if response.status_code not in ok:
            raise ClassroomError(f"{method} /hub/api{path}: {response.status_code} {response.text[:200]}")
        return response

    def start_server(self, name: str) -> float:
        t0 = time.perf_counter()
        self.checked("POST", f"/users/{name}/server", ok=(201, 202, 400))  # 400: already running

        def ready():
            server = self.checked("GET", f"/users/{name}").json()["servers"].get("", {})
            return server.get("ready")

        wait_for(ready, 120, f"{name}'s server to be ready")
        return time.perf_counter() - t0

    def stop_server(self, name: str) -> None:
        self.checked("DELETE", f"/users/{name}/server")
        wait_for(
            lambda: "" not in self.checked("GET", f"/users/{name}").json()["servers"], 60, f"{name}'s server to stop"
        )


class Student:
    """One student: a login session (cookies), an API token for their server, their own kernel."""

    def __init__(self, hub: Hub, name: str):
        self.hub, self.name = hub, name
        self.base = f"{hub.url}/user/{name}"
        self.token = hub.checked(
            "POST", f"/users/{name}/tokens", json={"note": "classroom benchmark", "expires_in": 7200}
        ).json()["token"]
        self.session = requests.Session()

    @property
    def headers(self) -> dict:
        return {"Authorization": f"token {self.token}"}

    def get(self, path: str, **kwargs) -> requests.Response:
        return requests.get(f"{self.base}{path}", headers=self.headers, timeout=HTTP_TIMEOUT, **kwargs)

    def login(self) -> None:
        page = self.session.get(f"{self.hub.url}/hub/login", timeout=HTTP_TIMEOUT)
        xsrf = re.search(r'name="_xsrf"\s+value="([^"]+)"', page.text)
        form = {"username": self.name, "password": self.hub.password}
        if xsrf:
            form["_xsrf"] = xsrf.group(1)
        done = self.session.post(f"{self.hub.url}/hub/login", data=form, timeout=HTTP_TIMEOUT)
        if done.status_code != 200 or "/hub/login" in done.url:
            raise ClassroomError(f"{self.name} could not log in: {done.status_code} at {done.url}")

    def follow_link(self, link: str) -> dict:
        """Open the link as a browser would: log in, nbgitpuller's page, its pull, then the notebook."""
        page = self.session.get(link, timeout=HTTP_TIMEOUT)
        parsed = urllib.parse.urlsplit(page.url)
        if page.status_code != 200 or not parsed.path.startswith(f"/user/{self.name}/git-pull"):
            raise ClassroomError(f"{self.name}: the link led to {page.status_code} {page.url}")
        query = dict(urllib.parse.parse_qsl(parsed.query))
        # what nbgitpuller's page script sends to its API (static/js/gitsync.js): repo, branch, targetpath
        target = query.get("targetpath", query["repo"].rstrip("/").split("/")[-1])
        pull = self.pull(
            {"repo": query["repo"], "branch": query.get("branch"), "targetpath": target}, session=self.session
        )
        opened = self.session.get(f"{self.hub.url}/user/{self.name}/{query['urlpath']}", timeout=(HTTP_TIMEOUT, 240))
        if opened.status_code != 200:
            raise ClassroomError(f"{self.name}: {query['urlpath']} answered {opened.status_code}")
        return {"pull_s": pull, "target": target, "urlpath": query["urlpath"], "page": opened.text}

    def follow_link_in_browser(self, link: str) -> dict:
        """The same, in headless Chromium: the login form, nbgitpuller's page and its script, JupyterLab."""
        from playwright.sync_api import sync_playwright

        t0 = time.perf_counter()
        with sync_playwright() as pw:
            browser = pw.chromium.launch(
                executable_path=chromium(),
                headless=True,
                args=["--no-sandbox", "--disable-gpu", "--disable-background-networking"],
            )
            try:
                page = browser.new_page()
                page.set_default_timeout(180_000)
                page.goto(link)
                page.fill("input[name=username]", self.name)
                page.fill("input[name=password]", self.hub.password)
                page.click("[type=submit]")
                urlpath = dict(urllib.parse.parse_qsl(urllib.parse.urlsplit(link).query))["urlpath"]
                page.wait_for_url(re.compile(re.escape(f"/user/{self.name}/{urlpath}")))
                title = pathlib.PurePosixPath(urlpath).name
                page.locator(".jp-NotebookPanel-notebook").first.wait_for(state="visible")
                page.locator(".lm-TabBar-tabLabel", has_text=title).first.wait_for(state="visible")
                elapsed = time.perf_counter() - t0
                page.wait_for_timeout(5000)  # JupyterLab asks about news a moment after it starts
                news = page.get_by_text(re.compile("Jupyter news", re.I)).count()
            finally:
                browser.close()
        return {"browser_s": elapsed, "news_prompts": news, "target": urlpath.split("/")[2]}

    def pull(self, params: dict, session=None) -> float:
        """nbgitpuller's API: an event stream that ends in phase "finished" (or "error")."""
        params = {k: v for k, v in params.items() if v is not None}
        t0 = time.perf_counter()
        getter = session.get if session is not None else requests.get
        with getter(
            f"{self.base}/git-pull/api",
            params=params,
            headers=None if session else self.headers,
            stream=True,
            timeout=(HTTP_TIMEOUT, 180),
        ) as response:
            if response.status_code != 200:
                raise ClassroomError(f"{self.name}: git-pull/api answered {response.status_code}")
            phase, last = None, None
            for line in response.iter_lines(decode_unicode=True):
                if line and line.startswith("data:"):
                    event = json.loads(line[5:])
                    phase, last = event.get("phase"), event
                    if phase in ("finished", "error"):
                        break
        if phase != "finished":
            raise ClassroomError(f"{self.name}: the pull ended in {phase!r}: {(last or {}).get('message')}")
        return time.perf_counter() - t0

    def contents(self, path: str) -> dict:
        response = self.get(f"/api/contents/{urllib.parse.quote(path)}")
        if response.status_code != 200:
            raise ClassroomError(f"{self.name}: contents of {path}: {response.status_code}")
        return response.json()

    def save_notebook(self, path: str, notebook: dict) -> None:
        response = requests.put(
            f"{self.base}/api/contents/{urllib.parse.quote(path)}",
            headers=self.headers,
            json={"type": "notebook", "format": "json", "content": notebook},
            timeout=HTTP_TIMEOUT,
        )
        if response.status_code not in (200, 201):
            raise ClassroomError(f"{self.name}: saving {path}: {response.status_code} {response.text[:200]}")

    def server_process(self) -> psutil.Process:
        for proc in marked_processes(self.hub.run_id):
            with contextlib.suppress(psutil.Error):
                if proc.environ().get("JUPYTERHUB_USER") == self.name and "singleuser" in " ".join(proc.cmdline()):
                    return proc
        raise ClassroomError(f"{self.name}'s server process was not found")

    def run_notebook(self, course: str, path: str = NOTEBOOK) -> dict:
        """The notebook at ``path`` (in the course) cell by cell, then one explorer update, on a kernel of
        this student's own."""
        notebook = self.contents(f"{course}/{path}")["content"]
        folder = f"{course}/{pathlib.PurePosixPath(path).parent}"
        result = {}
        with PeakRss(self.server_process()) as rss:
            t0 = time.perf_counter()
            kernel = requests.post(
                f"{self.base}/api/kernels", headers=self.headers, timeout=120, json={"name": "python3", "path": folder}
            )
            kernel.raise_for_status()
            kernel_id = kernel.json()["id"]
            # JupyterHub 5+ refuses a ?token= websocket: the token goes in the Authorization header
            client = KernelChannel(self.base, kernel_id, self.headers)
            try:
                first = client.execute("import os; print(os.getcwd())", timeout=120)
                result["kernel_start_s"] = time.perf_counter() - t0
                if first["status"] != "ok" or not first["outputs"][0]["text"].strip().endswith(folder):
                    raise ClassroomError(f"{self.name}: the kernel did not start in {folder}: {first}")
                t0 = time.perf_counter()
                for index, cell in enumerate(notebook["cells"]):
                    if cell["cell_type"] != "code":
                        continue
                    source = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
                    reply = client.execute(source, timeout=180)
                    expected_error = "raises-exception" in cell.get("metadata", {}).get("tags", [])
                    if reply["status"] != "ok" and not expected_error:
                        errors = [o for o in reply["outputs"] if o.get("output_type") == "error"]
                        detail = f"{errors[0]['ename']}: {errors[0]['evalue']}" if errors else reply["status"]
                        raise ClassroomError(f"{self.name}: {path} cell {index} failed: {detail}")
                result["notebook_s"] = time.perf_counter() - t0
                reply = client.execute(EXPLORER_UPDATE, timeout=120)
                if reply["status"] != "ok":
                    errors = [o for o in reply["outputs"] if o.get("output_type") == "error"]
                    raise ClassroomError(
                        f"{self.name}: the explorer update failed: "
                        + (f"{errors[0]['ename']}: {errors[0]['evalue']}" if errors else "")
                    )
                text = "".join(o.get("text", "") for o in reply["outputs"] if o.get("name") == "stdout")
                result["explorer_update_s"] = json.loads(text.strip().splitlines()[-1])["explorer_update_s"]
            finally:
                client.close()
                requests.delete(f"{self.base}/api/kernels/{kernel_id}", headers=self.headers, timeout=60)
        result["peak_rss_mib"] = rss.peak / 2**20
        return result


# -- the kernel client: a kernel's websocket, as a browser tab speaks it -------------------------
class KernelChannel:
    """``/api/kernels/<id>/channels``: the Jupyter messaging protocol (5.3) as JSON over one websocket.

    What JupyterLab and Voila speak from a browser tab, and the benchmark's only kernel client: a
    request goes out on the shell channel; its outputs come back on iopub, its reply on shell.
    """

    def __init__(self, base_url: str, kernel_id: str, headers: dict | None = None):
        import websocket

        self.session = uuid.uuid4().hex
        self.ws = websocket.create_connection(
            f"ws{base_url[4:]}/api/kernels/{kernel_id}/channels?session_id={self.session}",
            timeout=HTTP_TIMEOUT,
            header=[f"{key}: {value}" for key, value in (headers or {}).items()],
        )

    def send(self, msg_type: str, content: dict) -> str:
        msg_id = uuid.uuid4().hex
        self.ws.send(
            json.dumps(
                {
                    "header": {
                        "msg_id": msg_id,
                        "msg_type": msg_type,
                        "username": "student",
                        "session": self.session,
                        "date": datetime.datetime.now().isoformat(),
                        "version": "5.3",
                    },
                    "parent_header": {},
                    "metadata": {},
                    "content": content,
                    "channel": "shell",
                }
            )
        )
        return msg_id

    def _messages(self, msg_id: str, timeout: float):
        """The messages answering ``msg_id``, until ``timeout`` seconds have passed."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            message = self._decode(self.ws.recv())
            if message.get("parent_header", {}).get("msg_id") == msg_id:
                yield message
        raise ClassroomError(f"no answer to {msg_id} within {timeout:g} s")

    @staticmethod
    def _decode(frame) -> dict:
        """A text frame is the message's JSON; a binary one (a message with buffers, such as a widget's
        picture) is Jupyter's framing: a count n, n big-endian uint32 offsets, the JSON, the buffers."""
        if isinstance(frame, str):
            return json.loads(frame)
        count = int.from_bytes(frame[:4], "big")
        offsets = [int.from_bytes(frame[4 + 4 * i : 8 + 4 * i], "big") for i in range(count)]
        return json.loads(frame[offsets[0] : offsets[1] if count > 1 else len(frame)].decode("utf-8"))

    def kernel_info(self, timeout: float = HTTP_TIMEOUT) -> dict:
        msg_id = self.send("kernel_info_request", {})
        return next(m for m in self._messages(msg_id, timeout) if m.get("channel") == "shell")["content"]

    def execute(self, code: str, timeout: float) -> dict:
        """Run code: ``{"status": "ok" | "error" | ..., "outputs": [nbformat-like outputs]}``."""
        msg_id = self.send(
            "execute_request",
            {
                "code": code,
                "silent": False,
                "store_history": True,
                "user_expressions": {},
                "allow_stdin": False,
                "stop_on_error": True,
            },
        )
        outputs, status, idle = [], None, False
        for message in self._messages(msg_id, timeout):
            kind, content = message["header"]["msg_type"], message["content"]
            if message.get("channel") == "shell" and kind == "execute_reply":
                status = content["status"]
            elif kind == "status":
                idle = content["execution_state"] == "idle"
            elif kind == "stream":
                outputs.append({"output_type": "stream", "name": content["name"], "text": content["text"]})
            elif kind in ("display_data", "execute_result"):
                outputs.append({"output_type": kind, "data": content["data"]})
            elif kind == "error":
                outputs.append({"output_type": "error", "ename": content["ename"], "evalue": content["evalue"]})
            if status is not None and idle:
                return {"status": status, "outputs": outputs}
        raise AssertionError("unreachable")  # _messages raises on timeout

    def close(self) -> None:
        self.ws.close()


# -- Voila -------------------------------------------------------------------------------------
def voila_kernel_freed(url: str, kernel_id: str) -> bool:
    return requests.get(f"{url}/api/kernels/{kernel_id}", timeout=HTTP_TIMEOUT).status_code == 404


def open_tab(url: str, kernel_id: str) -> KernelChannel:
    """What a browser tab does once the page is in: connect to the kernel's websocket and ask for its info.

    Returns the open channel; closing it is closing the tab.
    """
    channel = KernelChannel(url, kernel_id)
    try:
        channel.kernel_info()
        return channel
    except BaseException:
        channel.close()
        raise


def session(url: str) -> tuple[float, str | None, str | None, object]:
    """One Voila session as a browser runs it: the page, then at once its tab's websocket (left open)."""
    elapsed, kernel, failure = render(url)
    ws = None
    if kernel and not failure:
        try:
            ws = open_tab(url, kernel)
        except Exception as exc:
            failure = f"tab: {exc}"
    return elapsed, kernel, failure, ws


def render(url: str) -> tuple[float, str | None, str | None]:
    """(seconds, kernel id or None, failure or None) for one Voila session."""
    t0 = time.perf_counter()
    try:
        page = requests.get(f"{url}/", timeout=(HTTP_TIMEOUT, 240))
    except requests.RequestException as exc:
        return time.perf_counter() - t0, None, f"request failed: {exc}"
    elapsed = time.perf_counter() - t0
    kernel = re.search(r'"kernelId":\s*"([0-9a-f-]{36})"', page.text)
    if page.status_code != 200:
        return elapsed, kernel and kernel.group(1), f"status {page.status_code}"
    if "There was an error when executing cell" in page.text or "Traceback" in page.text:
        return elapsed, kernel and kernel.group(1), "a cell raised"
    if not kernel:
        return elapsed, None, "no kernel id in the page"
    return elapsed, kernel.group(1), None


def probe_voila(workdir: pathlib.Path, run_id: str, sessions: tuple[int, ...]) -> list[dict]:
    port = free_port()
    url = f"http://127.0.0.1:{port}"
    env = dict(os.environ, **{MARKER: run_id})
    log = open(workdir / "voila.log", "wb")
    # the documented command (deploy/README.md), with a short cull timeout so that the probe is quick
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "voila",
            "--no-browser",
            f"--port={port}",
            "--Voila.ip=127.0.0.1",
            f"--Voila.config_file_paths={DEPLOY / 'jupyter'}",
            f"--MappingKernelManager.cull_idle_timeout={VOILA_CULL_S}",
            "--MappingKernelManager.cull_interval=2",
            str(ROOT / EXPLORER),
        ],
        cwd=ROOT,
        env=env,
        stdout=log,
        stderr=subprocess.STDOUT,
        start_new_session=True,
    )
    log.close()
    results = []
    try:
        wait_for(
            lambda: proc.poll() is None and requests.get(f"{url}/voila/static/index.js", timeout=5).status_code < 500,
            60,
            "Voila to answer",
        )
        server = psutil.Process(proc.pid)
        for n in sessions:
            with ThreadPoolExecutor(n) as pool:
                rendered = list(pool.map(lambda _: session(url), range(n)))
            failures = [why for _, _, why, _ in rendered if why]
            kernels = [k for _, k, _, _ in rendered if k]
            # every tab still open: each kernel is connected, so culling must leave it alone
            kernels_running = len(server.children())
            kernel_rss = (tree_rss(server) - server.memory_info().rss) / max(kernels_running, 1) / 2**20
            if kernels_running != len(kernels):
                failures.append(f"{len(kernels)} tabs open but {kernels_running} kernels running")
            for _, _, _, ws in rendered:  # the students close their tabs
                if ws is not None:
                    ws.close()
            closed = time.perf_counter()
            try:
                wait_for(
                    lambda kernels=kernels: not server.children() and all(voila_kernel_freed(url, k) for k in kernels),
                    VOILA_CULL_S + 60,
                    f"Voila to free the kernels of {n} closed sessions",
                )
                freed_s = time.perf_counter() - closed
            except ClassroomError as exc:
                failures.append(str(exc))
                freed_s = None
            results.append(
                {
                    "sessions": n,
                    "time_to_render_s": [round(t, 2) for t, _, _, _ in rendered],
                    "failed": len(failures),
                    "failures": failures,
                    "kernels_while_open": kernels_running,
                    "rss_per_kernel_mib": round(kernel_rss),
                    "kernels_after_close": len(server.children()),
                    "freed_s": None if freed_s is None else round(freed_s, 1),
                }
            )
    finally:
        stop_process(proc, 20)
    return results


# -- the run -----------------------------------------------------------------------------------
def edit_mark(name: str, run_id: str) -> str:
    return f"My own notes ({name}, run {run_id}): alpha against eps, tried 0.002."


def run(
    students: int,
    voila_sessions: tuple[int, ...],
    workdir: pathlib.Path,
    log,
    browser: bool = False,
    run_id: str | None = None,
    notebook: str = NOTEBOOK,
) -> dict:
    run_id = run_id or uuid.uuid4().hex
    names = [f"student-{i + 1}" for i in range(students)]
    report = {
        "students": students,
        "notebook": notebook,
        "run_id": run_id,
        "errors": 0,
        "error_messages": [],
        "server_start_s": [],
        "kernel_start_s": [],
        "notebook_s": [],
        "explorer_update_s": [],
        "peak_rss_mib": [],
        "pull_s": [],
        "persisted": False,
        "pull_keeps_edits": False,
        "news_prompt_off": False,
        "voila": [],
        "leftover": [],
        "hub_start_s": [],
    }
    t_all = time.perf_counter()
    current = [None, t_all]

    def phase(name):
        """Log a step and time the previous one (report["phases_s"])."""
        now = time.perf_counter()
        if current[0]:
            report["phases_s"][current[0]] = round(now - current[1], 1)
        current[:] = [name, now]
        if name:
            log(name)

    report["phases_s"] = {}
    bare = workdir / "course.git"
    run_git("clone", "--quiet", "--bare", str(ROOT), str(bare))
    hub = Hub(workdir, run_id, bare)
    try:
        phase("hub start, users, tokens")
        report["hub_start_s"].append(round(hub.start(), 2))
        hub.checked("POST", "/users", json={"usernames": names})
        class_ = [Student(hub, name) for name in names]
        phase("servers start")
        with ThreadPoolExecutor(students) as pool:
            report["server_start_s"] = [round(t, 2) for t in pool.map(lambda s: hub.start_server(s.name), class_)]

        # the link exactly as the command prints it, for the course's real repository URL
        link = subprocess.run(
            [sys.executable, "-m", "scara_course.cli", "link", hub.url, "--notebook", notebook],
            capture_output=True,
            text=True,
            timeout=60,
            check=True,
            cwd=ROOT,
            env=dict(os.environ, PYTHONPATH=str(ROOT)),
        ).stdout.strip()
        report["link"] = link
        phase("link: log in, pull, open")

        def follow(student):
            student.login()
            return student.follow_link(link)

        with ThreadPoolExecutor(students) as pool:
            opened = list(pool.map(follow, class_[1:] if browser else class_))
        if browser:  # the first student clicks the link in a real browser: nbgitpuller's own script pulls
            phase("link in Chromium: log in, pull, JupyterLab opens the notebook")
            clicked = class_[0].follow_link_in_browser(link)
            report["browser_link_s"] = round(clicked["browser_s"], 2)
            report["browser_news_prompts"] = clicked["news_prompts"]
            if clicked["news_prompts"]:
                raise ClassroomError("JupyterLab showed its news prompt in the browser")
            class_[0].login()
        report["pull_s"] = [round(o["pull_s"], 2) for o in opened]
        course = opened[0]["target"] if opened else clicked["target"]
        settings = class_[0].get("/lab/api/settings/@jupyterlab/apputils-extension:notification").json()
        properties = settings["schema"]["properties"]
        report["news_prompt_off"] = (
            properties["fetchNews"]["default"] == "false" and properties["checkForUpdates"]["default"] is False
        )

        phase(f"{notebook} and an explorer update")
        with ThreadPoolExecutor(students) as pool:
            ran = list(pool.map(lambda s: s.run_notebook(course, notebook), class_))
        for key in ("kernel_start_s", "notebook_s", "explorer_update_s", "peak_rss_mib"):
            report[key] = [round(r[key], 2 if key != "peak_rss_mib" else 0) for r in ran]

        # the explorer's link: Voila inside the student's own server on the hub
        phase("the explorer's link: Voila on the hub")
        voila_link = subprocess.run(
            [sys.executable, "-m", "scara_course.cli", "link", hub.url, "--to", "voila"],
            capture_output=True,
            text=True,
            timeout=60,
            check=True,
            cwd=ROOT,
            env=dict(os.environ, PYTHONPATH=str(ROOT)),
        ).stdout.strip()
        t0 = time.perf_counter()
        voila = class_[0].follow_link(voila_link)
        report["hub_voila_s"] = round(time.perf_counter() - t0, 2)
        phase("edit, restart the servers")
        if "There was an error when executing cell" in voila["page"] or "Traceback" in voila["page"]:
            raise ClassroomError(f"the explorer under Voila on the hub failed to render ({voila['urlpath']})")

        # nothing lost: each student edits the notebook ...
        path = f"{course}/{notebook}"
        for student in class_:
            notebook = student.contents(path)["content"]
            notebook["cells"].append(
                {
                    "id": uuid.uuid4().hex[:8],
                    "cell_type": "markdown",
                    "metadata": {},
                    "source": edit_mark(student.name, run_id),
                }
            )
            student.save_notebook(path, notebook)

        def has_edit(student) -> bool:
            text = json.dumps(student.contents(path)["content"])
            return edit_mark(student.name, run_id) in text

        with ThreadPoolExecutor(students) as pool:
            list(pool.map(lambda s: hub.stop_server(s.name), class_))
            list(pool.map(lambda s: hub.start_server(s.name), class_))
        after_server_restart = all(has_edit(s) for s in class_)

        # ... the instructor pushes a change to the course meanwhile ...
        upstream = workdir / "instructor"
        run_git("clone", "--quiet", str(bare), str(upstream))
        announcement = f"Announcement for run {run_id}: the deadline moved."
        (upstream / "notebooks" / "ANNOUNCEMENT.md").write_text(announcement + "\n")
        run_git("add", "notebooks/ANNOUNCEMENT.md", cwd=upstream)
        run_git("commit", "--quiet", "-m", "An announcement", cwd=upstream)
        run_git("push", "--quiet", "origin", "HEAD", cwd=upstream)

        phase("restart the hub and the servers")
        hub.stop()
        between = marked_processes(run_id)
        if between:
            report["error_messages"].append(f"left running after the hub stopped: {describe(between)}")
            kill_all(between)
        report["hub_start_s"].append(round(hub.start(), 2))
        with ThreadPoolExecutor(students) as pool:
            list(pool.map(lambda s: hub.start_server(s.name), class_))
        after_hub_restart = all(has_edit(s) for s in class_)
        report["persisted"] = after_server_restart and after_hub_restart
        if not report["persisted"]:
            report["error_messages"].append(
                f"edits lost: after the server restart {after_server_restart}, "
                f"after the hub restart {after_hub_restart}"
            )

        phase("pull again")
        query = dict(urllib.parse.parse_qsl(urllib.parse.urlsplit(link).query))
        for student in class_:
            student.pull({"repo": query["repo"], "branch": query.get("branch"), "targetpath": course})
        arrived = all(announcement in s.get(f"/files/{course}/notebooks/ANNOUNCEMENT.md").text for s in class_)
        kept = all(has_edit(s) for s in class_)
        report["pull_keeps_edits"] = kept and arrived
        if not report["pull_keeps_edits"]:
            report["error_messages"].append(
                f"the second pull: edits kept {kept}, the instructor's change arrived {arrived}"
            )
    except Exception as exc:
        report["error_messages"].append(f"{type(exc).__name__}: {exc}")
    finally:
        phase("hub stop")
        hub.stop()
    if voila_sessions and not report["error_messages"]:
        phase(f"Voila probes {', '.join(map(str, voila_sessions))}")
        try:
            report["voila"] = probe_voila(workdir, run_id, voila_sessions)
        except Exception as exc:
            report["error_messages"].append(f"Voila: {type(exc).__name__}: {exc}")
        for probe in report["voila"]:
            if probe["failed"]:
                report["error_messages"].append(f"Voila with {probe['sessions']} sessions: {probe['failures']}")
    phase(None)
    left = marked_processes(run_id)
    if left:
        report["leftover"] = describe(left)
        report["error_messages"].append(f"left running at the end: {report['leftover']}")
        kill_all(left)
    report["errors"] = len(report["error_messages"])
    report["wall_s"] = round(time.perf_counter() - t_all, 1)
    return report


def table(report: dict) -> str:
    def span(values, unit=""):
        return f"{min(values):g}–{max(values):g}{unit}" if values else "–"

    lines = [
        f"students: {report['students']}, errors: {report['errors']}, wall {report['wall_s']} s",
        f"  hub start (first, after restart): {', '.join(f'{t:g} s' for t in report['hub_start_s'])}",
        f"  server start, all at once:  {span(report['server_start_s'], ' s')}",
        f"  nbgitpuller pull via the link: {span(report['pull_s'], ' s')}",
        f"  the link in Chromium, to the notebook open in JupyterLab: {report.get('browser_link_s', '–')} s "
        f"(news prompts: {report.get('browser_news_prompts', '–')})",
        f"  kernel start:               {span(report['kernel_start_s'], ' s')}",
        f"  {report['notebook']}:  {span(report['notebook_s'], ' s')}",
        f"  explorer update:            {span(report['explorer_update_s'], ' s')}",
        f"  the explorer's link, Voila on the hub: {report.get('hub_voila_s', '–')} s",
        f"  peak RSS, server + kernel:  {span(report['peak_rss_mib'], ' MiB')}",
        f"  persisted: {report['persisted']}, pull keeps edits: {report['pull_keeps_edits']}, "
        f"news prompt off: {report['news_prompt_off']}",
    ]
    for probe in report["voila"]:
        times = probe["time_to_render_s"]
        lines.append(
            f"  Voila, {probe['sessions']} at once: render {span(times, ' s')} (median "
            f"{statistics.median(times):g} s), failed {probe['failed']}, kernels while open "
            f"{probe['kernels_while_open']} ({probe['rss_per_kernel_mib']} MiB each), after close "
            f"{probe['kernels_after_close']} "
            f"(freed in {probe['freed_s']} s)"
        )
    lines += [f"  error: {m}" for m in report["error_messages"]]
    lines.append(f"  left running afterwards: {report['leftover'] or 'nothing'}")
    return "\n".join(lines)


def parse_sessions(text: str) -> tuple[int, ...]:
    try:
        values = tuple(int(v) for v in text.split(",") if v.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected numbers separated by commas, got {text!r}") from None
    if any(not 1 <= v <= MAX_STUDENTS for v in values):
        raise argparse.ArgumentTypeError(f"each number of Voila sessions must be 1..{MAX_STUDENTS}, got {text!r}")
    return values


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=4, help=f"students at once, 1..{MAX_STUDENTS} (default 4)")
    parser.add_argument(
        "--voila",
        type=parse_sessions,
        default=VOILA_SESSIONS,
        metavar="N,N,...",
        help="Voila sessions per probe (default 1,4,8; '' for none)",
    )
    parser.add_argument(
        "--browser",
        action="store_true",
        help="the first student follows the link in headless Chromium (Debian's chromium)",
    )
    parser.add_argument(
        "--notebook",
        default=NOTEBOOK,
        help=f"the course notebook each student runs, a path in the repository (default {NOTEBOOK})",
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--keep", action="store_true", help="keep the working folder (logs, homes) and print it")
    parser.add_argument(
        "--run-id",
        default=None,
        help="the marker value every process of the run carries "
        f"in {MARKER} (default: random), so that a caller can find them",
    )
    args = parser.parse_args(argv)
    if not 1 <= args.students <= MAX_STUDENTS:
        parser.error(f"--students must be 1..{MAX_STUDENTS}, got {args.students}")
    if args.browser and chromium() is None:
        parser.error("--browser needs Debian's chromium (apt-get install chromium)")
    if not (ROOT / args.notebook).is_file() or not args.notebook.endswith(".ipynb"):
        parser.error(f"--notebook must be a notebook of the repository, got {args.notebook!r}")
    if shutil.which("configurable-http-proxy") is None:
        parser.error("configurable-http-proxy is not installed (npm install -g configurable-http-proxy)")
    workdir = pathlib.Path(tempfile.mkdtemp(prefix="scara-classroom-"))
    quiet = args.json

    def log(message):
        if not quiet:
            print(f"[{time.strftime('%H:%M:%S')}] {message}", file=sys.stderr, flush=True)

    # SIGTERM (a timeout, a CI runner) ends the run through its finally blocks: nothing is left running
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    try:
        report = run(
            args.students, args.voila, workdir, log, browser=args.browser, run_id=args.run_id, notebook=args.notebook
        )
    finally:
        if args.keep:
            print(f"working folder kept: {workdir}", file=sys.stderr)
        else:
            shutil.rmtree(workdir, ignore_errors=True)
    print(json.dumps(report) if args.json else table(report))
    return 1 if report["errors"] else 0


if __name__ == "__main__":
    sys.exit(main())
