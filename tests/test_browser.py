"""End to end: the explorer in a real browser, as a student meets it.

Two ways in, both driven in headless Debian Chromium through Playwright, for the matplotlib explorer
(``scara_course.views.widgets``, the fallback where the live explorer's front end cannot load; notebook 09
teaches with the live one, tested in ``tests/test_live.py``), served from a small notebook that shows it:

* Voilà serves that notebook as a web app; the test moves an obstacle slider with
  the keyboard and drags the ρ0 slider with the mouse, and waits each time for the status line to
  report a new plan and for the plotted picture to change;
* JupyterLab opens the same notebook, runs all its cells and must show the explorer's widgets
  (no "Error displaying widget"), once with ``%matplotlib inline`` and once with ipympl;
* the Jupyter server's own Voilà route (``voila/render/...``, what Binder's ``urlpath`` opens)
  serves ``notebooks/09_explorer.ipynb`` as shipped, with the live explorer;
* in the same JupyterLab, the live explorer alone in a notebook: one mouse drag of an obstacle gives new
  paths during the drag (planned in the browser), then the kernel's plan of the scene on release.

The browser is never downloaded: Playwright starts Debian's ``chromium`` by its path, and the tests
skip (saying why) where it or Playwright is missing. Every server runs in its own process group on a
free loopback port and is ended, kernels and all, whatever the test did. Screenshots go to a
temporary folder whose paths are printed.
"""

from __future__ import annotations

import base64
import hashlib
import json
import re
import shutil
import time
from pathlib import Path

import pytest
from browsing import (
    POLL_MS,
    REPO,
    SCREENSHOTS,
    Server,
    class_extensions_only,
    jupyter_env,
    log_tail,
    persistent_chromium,
    screenshot_folder,
    sync_playwright,
    venv_tool,
    voila,
)

pytestmark = [pytest.mark.browser, pytest.mark.timeout(150)]

NOTEBOOKS = REPO / "notebooks"
EXPLORER = "09_explorer.ipynb"
#: The matplotlib explorer, alone in a notebook (written by the ``explorer_notebook`` fixture).
FALLBACK = "explorer_fallback.ipynb"
FALLBACK_CELLS = [
    "%matplotlib inline",
    "from scara_course.course.notebook import use_interactive_backend\n\n"
    "backend = use_interactive_backend(verbose=False)",
    "# NBVAL_IGNORE_OUTPUT\nfrom scara_course.views.widgets import obstacle_explorer\n\n"
    "explorer = obstacle_explorer()\nexplorer",
]

#: The explorer's status line (``scara_course.views.widgets``) after a finished plan: class ``scara-ok``
#: (converged) or ``scara-warn`` (stopped elsewhere), never ``scara-error`` (input rejected), and
#: "<status> · <n> steps · ... · planned in <time>". ``PLAN_REPORT_JS`` gives the status line without
#: its planning time (and the warnings after it): two plans differ when these reports differ,
#: however long each took.
IS_PLAN_JS = """(el) => !!el && (el.classList.contains('scara-ok') || el.classList.contains('scara-warn'))
                        && /[0-9][0-9,]* steps/.test(el.innerText)"""
PLAN_REPORT_JS = "(el) => el.innerText.replace(/\\s*·\\s*planned in[\\s\\S]*$/, '').trim()"
#: The slider the student moves with the keyboard (b1's x: 8 mm more changes the step count)
#: and the one dragged with the mouse (the radius of influence ρ0, to the left: still converges).
OBSTACLE_SLIDER = ".scara-obstacle-0-x"
RHO0_SLIDER = ".scara-rho0"
RHO0_DRAG_PX = -25

# --------------------------------------------------------------------------------------------------
# plumbing: pictures and pointer moves (Chromium and the servers: browsing.py)
# --------------------------------------------------------------------------------------------------

#: How long a page may take to show its widgets on a busy 2-core machine.
WIDGET_TIMEOUT_MS = 60_000


def image_digest(img):
    """SHA-256 of the bytes an ``<img>`` shows, whether its ``src`` is a data URL or a blob URL.

    The page fetches its own ``src`` (a blob URL exists only inside the page), so this compares what
    is drawn, not how the URL is spelled.
    """
    payload = img.evaluate(
        """async (img) => {
            const bytes = new Uint8Array(await (await fetch(img.src)).arrayBuffer());
            let text = "";
            for (let i = 0; i < bytes.length; i += 0x8000) {
                text += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
            }
            return btoa(text);
        }"""
    )
    return hashlib.sha256(base64.b64decode(payload)).hexdigest()


def press_keys(page, handle, keys):
    """Focus a slider's handle, as a keyboard user tabbing to it would, and press ``keys`` in turn."""
    handle.scroll_into_view_if_needed()
    handle.focus()
    for key in keys:
        page.keyboard.press(key)
        page.wait_for_timeout(100)  # a person's pace: each step reaches the kernel


def drag_handle(page, handle, dx):
    """Drag a slider's handle ``dx`` pixels sideways with the mouse, in small steps like a hand."""
    handle.scroll_into_view_if_needed()
    box = handle.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + dx, y, steps=12)
    page.mouse.up()


def status_text(page, scope=""):
    return page.locator(f"{scope} .scara-status").first.inner_text().strip()


def plan_report(page, scope=""):
    """The status line without its planning time (see ``PLAN_REPORT_JS``)."""
    return page.locator(f"{scope} .scara-status").first.evaluate(PLAN_REPORT_JS)


def wait_for_plan(page, scope="", *, not_report=None, what="loading the page"):
    """Wait until the status line reports a finished plan whose report differs from ``not_report``."""
    try:
        page.wait_for_function(
            f"""([selector, old]) => {{
                const el = document.querySelector(selector);
                return ({IS_PLAN_JS})(el) && ({PLAN_REPORT_JS})(el) !== old;
            }}""",
            arg=[f"{scope} .scara-status".strip(), not_report],
            polling=POLL_MS,
            timeout=WIDGET_TIMEOUT_MS,
        )
    except Exception as err:
        shown = page.locator(f"{scope} .scara-status")
        text = shown.first.inner_text() if shown.count() else "(no status line)"
        raise AssertionError(f"after {what}, the status line says {text!r}, not a new plan") from err


def wait_until_settled(page, quiet_ms=1500, timeout_ms=WIDGET_TIMEOUT_MS):
    """Wait until the status line has not changed for ``quiet_ms`` (every queued replan is done).

    Each key press is one change of the slider and one replan in the kernel; the test compares
    pictures only once the last of them has arrived.
    """
    deadline = time.monotonic() + timeout_ms / 1000
    last, since = status_text(page), time.monotonic()
    while time.monotonic() < deadline:
        page.wait_for_timeout(250)
        now = status_text(page)
        if now != last:
            last, since = now, time.monotonic()
        elif (time.monotonic() - since) * 1000 >= quiet_ms:
            return last
    raise AssertionError(f"the status line kept changing for {timeout_ms / 1000:.0f} s")


def wait_for_new_picture(page, old_src, what):
    """Wait until the plot's ``src`` is replaced (each new PNG gets a new blob URL)."""
    try:
        page.wait_for_function(
            "old => { const img = document.querySelector('img.scara-plot');"
            " return !!img && !!img.src && img.src !== old; }",
            arg=old_src,
            polling=POLL_MS,
            timeout=WIDGET_TIMEOUT_MS,
        )
    except Exception as err:
        raise AssertionError(f"after {what}, the plot image was not replaced") from err


def shoot(page, folder, name, capsys, element=None, *, failure=False):
    """Save a screenshot of the page (or of one element) and print its path past pytest's capture: always
    for a ``failure``, else only when ``SCARA_COURSE_SCREENSHOTS`` asks for them (tests/browsing.py)."""
    if not failure and SCREENSHOTS is None:
        return None
    path = folder / name
    if element is None:
        page.screenshot(path=str(path), full_page=True)
    else:
        element.screenshot(path=str(path))
    with capsys.disabled():
        print(f"\n[screenshot] {path}")
    return path


def assert_no_widget_errors(page):
    """No widget failed to render and no cell raised (Lab's error outputs and Voilà's both count).

    ipywidgets says "Error displaying widget" when a view has no model, and draws an error widget
    (class ``jupyter-widgets-error-widget``) when a model or view class cannot be loaded.
    """
    widget_errors = page.get_by_text("Error displaying widget").or_(page.locator(".jupyter-widgets-error-widget"))
    if widget_errors.count():
        where = widget_errors.first.evaluate("e => (e.closest('.jp-OutputArea-output') || e.parentElement).innerText")
        raise AssertionError(f"{widget_errors.count()} widget(s) failed to render: {where[:500]!r}")
    tracebacks = page.locator("[data-mime-type='application/vnd.jupyter.error']")
    assert tracebacks.count() == 0, tracebacks.first.inner_text()[:2000]


# --------------------------------------------------------------------------------------------------
# fixtures
# --------------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def playwright():
    with sync_playwright() as pw:
        yield pw


@pytest.fixture(scope="module")
def browser(playwright, tmp_path_factory):
    """Headless Debian Chromium with a fresh profile (one per module)."""
    context = persistent_chromium(playwright, tmp_path_factory.mktemp("chromium-profile"), 1000, WIDGET_TIMEOUT_MS)
    try:
        yield context
    finally:
        context.close()


@pytest.fixture
def page(browser):
    page = browser.new_page()
    try:
        yield page
    finally:
        page.close()


@pytest.fixture(scope="module")
def screenshots(tmp_path_factory):
    return screenshot_folder(tmp_path_factory, "screenshots")


@pytest.fixture(scope="module")
def explorer_notebook(tmp_path_factory):
    """The matplotlib explorer's notebook (FALLBACK_CELLS), in a folder of its own."""
    path = tmp_path_factory.mktemp("fallback") / FALLBACK
    cells = [
        {"cell_type": "code", "execution_count": None, "id": f"f{i}", "metadata": {}, "outputs": [], "source": source}
        for i, source in enumerate(FALLBACK_CELLS)
    ]
    kernel = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
    path.write_text(
        json.dumps({"cells": cells, "metadata": {"kernelspec": kernel}, "nbformat": 4, "nbformat_minor": 5}, indent=1)
    )
    return path


@pytest.fixture(scope="module")
def voila_server(playwright, explorer_notebook, tmp_path_factory):
    """``voila notebooks/09_explorer.ipynb`` on a free loopback port, run from the repository root."""
    with voila(explorer_notebook, tmp_path_factory.mktemp("voila-home")) as server:
        yield server


#: The two JupyterLab runs: the backend cell of notebook 07 is replaced by one that selects the
#: backend outright (the shipped cell picks ipympl whenever it is installed, as it is here).
BACKENDS = {"inline": "inline", "ipympl": "widget"}

#: Appended to the ipympl copy: one plain interactive figure, to see ipympl's own canvas render.
IPYMPL_PROBE = """import matplotlib.pyplot as plt

with plt.ioff():
    fig, ax = plt.subplots(figsize=(3, 2))
ax.plot([0, 1], [0, 1])
display(fig.canvas)"""


def notebook_variant(source, target, backend):
    """Copy notebook ``source`` to ``target`` with its backend cell set to ``%matplotlib <magic>``.

    Parameters
    ----------
    source, target : pathlib.Path
    backend : {"inline", "ipympl"}
        For ipympl a last cell shows a small interactive figure as well.
    """
    notebook = json.loads(source.read_text())
    magic = f"%matplotlib {BACKENDS[backend]}"
    chooser = [
        cell
        for cell in notebook["cells"]
        if cell["cell_type"] == "code" and "use_interactive_backend" in "".join(cell["source"])
    ]
    if not chooser:
        raise AssertionError(f"{source.name} has no use_interactive_backend cell to choose the backend in")
    for cell in notebook["cells"]:  # the first cell's %matplotlib inline (the install cell keeps the rest)
        if cell["cell_type"] == "code":
            cell["source"] = "".join(cell["source"]).replace("%matplotlib inline", magic, 1)
            break
    chooser[0]["source"] = f"{magic}\nbackend = {BACKENDS[backend]!r}"
    if backend == "ipympl":
        notebook["cells"].append(
            {"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": [], "source": IPYMPL_PROBE}
        )
    target.write_text(json.dumps(notebook, indent=1))


def variant_name(backend):
    return FALLBACK.replace(".ipynb", f"_{backend}.ipynb")


@pytest.fixture(scope="module")
def lab_server(playwright, explorer_notebook, tmp_path_factory):
    """JupyterLab on a free loopback port, serving a temporary copy of ``notebooks/`` and the two variants.

    No token or password (loopback only, and the folder is a throwaway copy); user settings turn off
    the news and update checks, whose pop-up would otherwise cover part of the screenshots.
    """
    home = tmp_path_factory.mktemp("lab-home")
    root = home / "notebooks"
    shutil.copytree(NOTEBOOKS, root, ignore=shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__"))
    for backend in BACKENDS:
        notebook_variant(explorer_notebook, root / variant_name(backend), backend)
    env = jupyter_env(home)
    # the course's Jupyter settings, as postBuild installs them on Binder (it copies deploy/jupyter/ into
    # the environment's config folder): among them, the voila/render route's pages ask nothing outside
    shutil.copytree(REPO / "deploy" / "jupyter", env["JUPYTER_CONFIG_DIR"], dirs_exist_ok=True)
    settings = Path(env["JUPYTER_CONFIG_DIR"]) / "lab" / "user-settings" / "@jupyterlab" / "apputils-extension"
    settings.mkdir(parents=True)
    (settings / "notification.jupyterlab-settings").write_text(
        json.dumps({"fetchNews": "false", "checkForUpdates": False})
    )
    # draw every cell: with the default windowing, cells scrolled off screen have no text to wait for
    tracker = settings.parent / "notebook-extension"
    tracker.mkdir(parents=True)
    (tracker / "tracker.jupyterlab-settings").write_text(json.dumps({"windowingMode": "none"}))
    server = Server(
        [
            venv_tool("jupyter"),
            "lab",
            "--no-browser",
            "--allow-root",  # CI runs as root
            "--port={port}",
            "--ServerApp.port_retries=0",
            "--ServerApp.ip=127.0.0.1",
            "--IdentityProvider.token=",
            "--ServerApp.password=",
            f"--ServerApp.root_dir={root}",
            # the instructor extra's server extensions (nbgrader's, Notebook 7's) are not what these tests open:
            # off, as in a class's environment (benchmarks/classroom.py), a CPU-second less at the start
            class_extensions_only(),
        ],
        cwd=root,
        env=env,
        log_path=home / "lab.log",
        probe="/api/status",
    )
    try:
        yield server.start()
    finally:
        server.stop()


# --------------------------------------------------------------------------------------------------
# tests
# --------------------------------------------------------------------------------------------------


def outside_requests(page):
    """A list that fills with the URL of every request the page makes to anything but this machine."""
    outside = []
    local = ("http://127.0.0.1:", "ws://127.0.0.1:", "data:", "blob:", "about:")
    page.on("request", lambda request: None if request.url.startswith(local) else outside.append(request.url))
    return outside


def test_voila_explorer_replans_when_a_person_moves_the_sliders(voila_server, page, screenshots, capsys):
    page.set_viewport_size({"width": 1280, "height": 1250})  # the whole app, controls included
    outside = outside_requests(page)
    page.goto(voila_server.url + "/", wait_until="domcontentloaded")
    try:
        wait_for_plan(page)
    except AssertionError:
        shoot(page, screenshots, "voila-failed.png", capsys, failure=True)
        assert_no_widget_errors(page)
        raise
    assert_no_widget_errors(page)
    plot = page.locator("img.scara-plot").first
    plot.wait_for(state="visible")
    shoot(page, screenshots, "voila-1-initial.png", capsys)
    reports = [plan_report(page)]
    src, digest = plot.get_attribute("src"), image_digest(plot)

    # keyboard: focus b1's x slider and step it right, three small steps and a big one
    what = f"moving {OBSTACLE_SLIDER} with the keyboard"
    press_keys(page, page.locator(f"{OBSTACLE_SLIDER} .noUi-handle").first, ["ArrowRight"] * 3 + ["PageUp"])
    wait_for_plan(page, not_report=reports[-1], what=what)
    wait_for_new_picture(page, src, what)
    wait_until_settled(page)
    reports.append(plan_report(page))
    src, new_digest = plot.get_attribute("src"), image_digest(plot)
    assert new_digest != digest, f"the picture is the same after {what}"
    digest = new_digest
    shoot(page, screenshots, "voila-2-obstacle-moved.png", capsys)

    # mouse: drag ρ0's handle to the left
    what = f"dragging {RHO0_SLIDER} with the mouse"
    drag_handle(page, page.locator(f"{RHO0_SLIDER} .noUi-handle").first, RHO0_DRAG_PX)
    wait_for_plan(page, not_report=reports[-1], what=what)
    wait_for_new_picture(page, src, what)
    wait_until_settled(page)
    reports.append(plan_report(page))
    assert image_digest(plot) != digest, f"the picture is the same after {what}"
    assert_no_widget_errors(page)
    shoot(page, screenshots, "voila-3-rho0-changed.png", capsys)
    with capsys.disabled():
        print("[plans] " + " -> ".join(map(repr, reports)))
    # Voila's own lab template links Font Awesome from a CDN; the course's template (the README's
    # --Voila.config_file_paths selects it: scara_course.views.voila_config) serves the page with nothing from outside
    assert outside == [], f"the Voila page asked outside the machine for {outside}"


@pytest.mark.parametrize("backend", list(BACKENDS))
def test_jupyterlab_runs_the_explorer_notebook(lab_server, page, screenshots, capsys, backend):
    # ?reset: start from an empty workspace, so the other run's notebook is not reopened
    page.goto(f"{lab_server.url}/lab/tree/{variant_name(backend)}?reset", wait_until="domcontentloaded")
    # the kernel is ready when the status bar says so (the toolbar's indicator says "idle" before a
    # kernel is even connected, and Run All would then run nothing)
    page.locator("#jp-main-statusbar", has_text=re.compile(r"Python 3[^\n]*\| Idle")).wait_for()

    # Run > Run All Cells, with the mouse as a person would
    page.locator(".lm-MenuBar-itemLabel", has_text=re.compile(r"^Run$")).click()
    page.locator("li[data-command='runmenu:run-all']").click()

    scope = ".jp-OutputArea"
    try:
        wait_for_plan(page, scope, what="Run All Cells")
        if backend == "ipympl":
            # ipympl's own canvas, with the figure drawn on it (some pixel is neither blank nor white)
            page.wait_for_function(
                """() => Array.from(document.querySelectorAll('.jupyter-matplotlib canvas')).some(c => {
                    if (!c.width || !c.height) return false;
                    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
                    for (let i = 0; i < d.length; i += 4) {
                        if (d[i + 3] > 0 && (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200)) return true;
                    }
                    return false;
                })""",
                polling=POLL_MS,
                timeout=WIDGET_TIMEOUT_MS,
            )
        # every code cell has run: its prompt shows an execution count, neither "[ ]" nor "[*]"
        page.wait_for_function(
            """() => Array.from(document.querySelectorAll('.jp-CodeCell .jp-InputPrompt'))
                          .every(p => /\\[\\d+\\]/.test(p.innerText))""",
            polling=POLL_MS,
            timeout=WIDGET_TIMEOUT_MS,
        )
    except Exception as err:
        shoot(page, screenshots, f"lab-{backend}-failed.png", capsys, failure=True)
        assert_no_widget_errors(page)
        raise AssertionError(f"the explorer did not render in JupyterLab:\n{log_tail(lab_server.log_path)}") from err
    assert_no_widget_errors(page)
    if backend == "inline":
        assert page.locator(".jupyter-matplotlib").count() == 0, "the inline copy still made ipympl figures"
    explorer = page.locator(".jp-OutputArea-output", has=page.locator(".scara-status")).first
    explorer.locator("img.scara-plot").first.wait_for(state="visible")
    explorer.scroll_into_view_if_needed()
    shoot(page, screenshots, f"lab-{backend}.png", capsys)
    shoot(page, screenshots, f"lab-{backend}-explorer.png", capsys, element=explorer)
    if backend == "ipympl":
        shoot(page, screenshots, "lab-ipympl-figure.png", capsys, element=page.locator(".jupyter-matplotlib").first)


@pytest.mark.timeout(300)
def test_voila_route_of_the_jupyter_server_serves_the_explorer(lab_server, page, screenshots, capsys):
    """Binder's ``?urlpath=voila/render/notebooks/09_explorer.ipynb``: Voilà as an extension of the server.

    Here the server's root is the copy of ``notebooks/``, so the notebook as shipped is at
    ``voila/render/09_explorer.ipynb``.
    """
    page.set_viewport_size({"width": 1280, "height": 1250})
    outside = outside_requests(page)
    page.goto(f"{lab_server.url}/voila/render/{EXPLORER}", wait_until="domcontentloaded")
    try:
        # Voila runs every cell of 09 before it shows the page: a minute or more on a busy machine
        page.locator(".scara-live-status[data-status]").wait_for(timeout=2 * WIDGET_TIMEOUT_MS)
    except Exception:
        shoot(page, screenshots, "voila-route-failed.png", capsys, failure=True)
        assert_no_widget_errors(page)
        raise
    assert page.locator(".scara-live-status").get_attribute("data-iterations") == "34793"
    assert_no_widget_errors(page)
    shoot(page, screenshots, "voila-route.png", capsys)
    assert outside == [], f"the voila/render page asked outside the machine for {outside}"


#: The live explorer alone in a notebook (``test_jupyterlab_drag_replans_the_live_explorer``).
LIVE = "live_drag.ipynb"
LIVE_CELLS = [
    "%matplotlib inline",
    "from scara_course.views.live import live_explorer\n\nexplorer = live_explorer()\nexplorer",
]


@pytest.mark.timeout(300)
def test_jupyterlab_drag_replans_the_live_explorer(lab_server, page, screenshots, capsys):
    """The live explorer in JupyterLab: a mouse drag of b2 gives new paths during the drag (planned in the
    browser), and on release the kernel's plan of the same scene, with the same status and step count."""
    cells = [
        {"cell_type": "code", "execution_count": None, "id": f"l{i}", "metadata": {}, "outputs": [], "source": s}
        for i, s in enumerate(LIVE_CELLS)
    ]
    kernel = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
    (Path(lab_server.cwd) / LIVE).write_text(
        json.dumps({"cells": cells, "metadata": {"kernelspec": kernel}, "nbformat": 4, "nbformat_minor": 5})
    )
    page.set_viewport_size({"width": 1280, "height": 1250})
    page.goto(f"{lab_server.url}/lab/tree/{LIVE}?reset", wait_until="domcontentloaded")
    page.locator("#jp-main-statusbar", has_text=re.compile(r"Python 3[^\n]*\| Idle")).wait_for()
    page.locator(".lm-MenuBar-itemLabel", has_text=re.compile(r"^Run$")).click()
    page.locator("li[data-command='runmenu:run-all']").click()
    status = page.locator(".scara-live-status[data-status]")
    try:
        status.wait_for(timeout=2 * WIDGET_TIMEOUT_MS)
    except Exception:
        shoot(page, screenshots, "lab-live-failed.png", capsys, failure=True)
        assert_no_widget_errors(page)
        raise
    assert status.get_attribute("data-iterations") == "34793" and status.get_attribute("data-source") == "kernel"
    page.locator(".scara-live canvas").first.scroll_into_view_if_needed()
    page.wait_for_timeout(1000)  # the widget's first browser plans (V8 compiles the loop)
    api = "document.querySelector('.scara-live').__scara"
    before = page.evaluate(f"() => {api}.frames.length")
    at = page.evaluate(f"() => {api}.obstacleScreen(1)")
    page.mouse.move(at["x"], at["y"])
    page.mouse.down()
    for i in range(1, 16):
        page.mouse.move(at["x"] - 3.0 * i, at["y"] + 1.0 * i)
        page.wait_for_timeout(40)
    page.wait_for_timeout(500)
    during = page.evaluate(
        f"() => ({{dragging: {api}.dragging, frames: {api}.frames.slice({before}).map(f => [f.request, f.source]),"
        f" last: {{request: {api}.last.request, status: {api}.last.status, iterations: {api}.last.iterations}}}})"
    )
    page.mouse.up()
    assert during["dragging"], "the drag ended early"
    assert len({r for r, _ in during["frames"]}) >= 2, f"fewer than two new paths during the drag: {during}"
    assert {s for _, s in during["frames"]} == {"browser"}
    assert during["last"]["iterations"] != 34793
    page.locator(".scara-live-status[data-source='kernel']").wait_for(timeout=WIDGET_TIMEOUT_MS)
    confirmed = page.evaluate(
        f"() => ({{request: {api}.last.request, status: {api}.last.status, iterations: {api}.last.iterations}})"
    )
    assert confirmed["request"] > during["last"]["request"] and confirmed["status"] == during["last"]["status"]
    assert abs(confirmed["iterations"] - during["last"]["iterations"]) <= 1, (during["last"], confirmed)
    assert_no_widget_errors(page)
    shoot(page, screenshots, "lab-live-after-drag.png", capsys)
