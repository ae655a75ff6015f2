"""The live explorer and the replay: the kernel's numbers, the bundles, and the front end in Chromium.

* The numbers the kernel sends equal those of :func:`scara_course.plan` run here with the report's
  values typed out (not through the explorer's own keywords): the decimated path keeps the start and
  the end, the clearances are ``plan.clearance["body"]`` exactly, the curve is ``plan.distances``.
* The committed bundles are what ``js/`` builds (``npm ci`` from the lock, then esbuild in memory).
* The static page, opened from ``file://`` with every other request aborted, plans in the browser
  with ``planner.mjs`` and shows the same status and step count as the Python explorer.
* In Voilà, dragging an obstacle of the explorer (notebook 09's cell) with the mouse gives new paths during the
  drag, planned in the browser; on release the kernel's plan of the same scene replaces them, with the same
  status and step count.
"""

from __future__ import annotations

import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from browsing import POLL_MS, only_requests_to

import scara_course as sc
from scara_course.errors import InputTypeError, InputValueError
from scara_course.views.live import CLEARANCE_THRESHOLD, LiveExplorer, decimate_rows, write_static_page
from scara_course.views.replay import replay

REPO = Path(__file__).resolve().parents[1]
REPORT_OBSTACLES = [[0.898, 0.397, 0.248], [0.58, 0.8, 0.2], [-0.58, 0.4, 0.0]]
REPORT = {"zeta": (3.0, 2.5), "eta": (0.5, 0.5), "eta_body": 0.5, "rho0": 0.2, "alpha": 1e-4}


def assert_sent_equals(explorer, plan):
    """What the explorer sent is plan's numbers: rows, path, curve, clearance, status (no body points)."""
    sent = explorer.sent()
    rows = explorer.rows
    assert rows[0] == 0 and rows[-1] == plan.iterations  # decimation keeps the start and the end
    assert len(rows) <= explorer.max_points and np.all(np.diff(rows) > 0)
    np.testing.assert_array_equal(sent["path"], plan.path[rows])
    np.testing.assert_array_equal(sent["path"][0], plan.path[0])
    np.testing.assert_array_equal(sent["path"][-1], plan.path[-1])
    assert set(sent) == {"path", "curve"} and "body" not in explorer.trait_names(sync=True)
    np.testing.assert_array_equal(sent["curve"], plan.distances(rows)["body"])
    assert explorer.result["clearance"] == plan.clearance["body"].tolist()
    assert explorer.result["status"] == plan.status and explorer.result["iterations"] == plan.iterations


def test_kernel_numbers_equal_sc_plan():
    start, goal = sc.seed_obstacles().start, sc.seed_obstacles().goal
    explorer = LiveExplorer()
    expected = sc.plan(start, goal, REPORT_OBSTACLES, **REPORT)
    assert expected.iterations == 34_793  # the report's number
    assert_sent_equals(explorer, expected)
    # the report's plan converges, but its quill passes 3.8 mm from b2: not a safe arrival
    assert expected.clearance["body"][1] < CLEARANCE_THRESHOLD
    assert explorer.verdict == "touching" and explorer.result["verdict"] == "touching"

    moved = np.array(REPORT_OBSTACLES)
    moved[1, 0] = 0.50
    explorer.obstacles = moved
    explorer.set(control_points="links", eta=0.2)
    expected = sc.plan(start, goal, moved, **{**REPORT, "eta": (0.2, 0.2), "eta_body": 0.2}, control_points="links")
    assert_sent_equals(explorer, expected)
    assert explorer.verdict == "safe" and min(expected.clearance["body"]) >= CLEARANCE_THRESHOLD


def test_verdicts_stopped_and_rejected():
    explorer = LiveExplorer()
    explorer.set(rho0=0.4)
    assert explorer.plan.status == "goal_in_influence" and explorer.verdict == "stopped"
    accepted, sent = explorer.plan, explorer.path
    explorer.obstacles = [[0.5, 0.0, 0.3]]  # on the elbow at the start
    assert explorer.verdict == "rejected" and "start" in explorer.error
    assert explorer.result["error"] == explorer.error
    assert explorer.plan is accepted and explorer.path == sent  # the last accepted numbers stay


def test_a_front_end_request_is_answered_with_its_id():
    explorer = LiveExplorer()
    scene = explorer.scene
    scene = {**scene, "obstacles": [[0.898, 0.397, 0.248], [0.55, 0.8, 0.2], [-0.58, 0.4, 0.0]], "request": 7}
    explorer.set_state({"scene": scene})  # what a message from the browser does
    assert explorer.result["request"] == 7
    assert explorer.plan.obstacles[1, 0] == 0.55


def test_bad_input_is_reported_or_refused_by_name():
    explorer = LiveExplorer()
    explorer.set_state({"scene": {**explorer.scene, "obstacles": [[math.nan, 0.0, 0.1]], "request": 1}})
    assert explorer.verdict == "rejected" and "obstacles" in explorer.error
    explorer.set_state(
        {
            "scene": {
                **explorer.scene,
                "obstacles": REPORT_OBSTACLES,
                "settings": {**explorer.settings, "alpha": "big"},
                "request": 2,
            }
        }
    )
    assert explorer.verdict == "rejected" and "alpha" in explorer.error
    with pytest.raises(InputValueError, match="unknown setting"):
        explorer.set(gamma=1.0)
    with pytest.raises(InputValueError, match="threshold"):
        LiveExplorer(threshold=-0.1)
    with pytest.raises(InputValueError, match="max_points"):
        LiveExplorer(max_points=1)
    with pytest.raises(InputTypeError, match="scenario"):
        LiveExplorer("seed-obstacles")
    with pytest.raises(InputValueError, match="times"):
        replay(np.zeros((5, 3)), times=[0, 1, 1, 2, 3])


@pytest.mark.parametrize(
    "count, points", [(1, 2), (2, 2), (5, 400), (400, 400), (401, 400), (34_794, 400), (10_000, 3)]
)
def test_decimate_rows_keeps_start_and_end(count, points):
    rows = decimate_rows(count, points)
    assert rows[0] == 0 and rows[-1] == count - 1
    assert len(rows) == min(count, points) and np.all(np.diff(rows) > 0)


def test_replay_sends_the_body_points_of_the_plan():
    plan = sc.seed_obstacles().plan()
    widget = replay(plan, max_points=50)
    sent = widget.sent()
    assert widget.rows[0] == 0 and widget.rows[-1] == plan.iterations
    np.testing.assert_array_equal(sent["times"], widget.rows)
    np.testing.assert_array_equal(sent["body"], plan.arm.body_points(plan.path[widget.rows]))


# -- the bundles ------------------------------------------------------------------------------------------


def test_bundles_are_built_from_js_sources():
    """``node build.mjs --check``: esbuild (from js/package-lock.json) builds each bundle in memory, equal bytes.

    The bundles are committed (pip needs no Node); this keeps them honest. ``npm ci`` installs the
    locked esbuild when ``js/node_modules`` is missing (a few seconds, from the npm registry).
    """
    node, npm = shutil.which("node"), shutil.which("npm")
    if node is None or npm is None:
        pytest.skip("Node and npm are needed to rebuild the bundles (Debian: apt-get install nodejs npm)")
    js = REPO / "js"
    if not (js / "node_modules" / "esbuild").exists():
        subprocess.run([npm, "ci", "--no-audit", "--no-fund"], cwd=js, check=True, capture_output=True, timeout=300)
    done = subprocess.run([node, "build.mjs", "--check"], cwd=js, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr + done.stdout


# -- in Chromium -------------------------------------------------------------------------------------------

browser = pytest.mark.browser


@pytest.fixture(scope="module")
def chromium():
    from browsing import CHROMIUM, CHROMIUM_ARGS, sync_playwright

    with sync_playwright() as pw:  # no GPU: the scene's 2D canvas is rasterised on the CPU (CHROMIUM_ARGS)
        context = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        try:
            yield context
        finally:
            context.close()


@pytest.fixture
def page(chromium):
    page = chromium.new_page(viewport={"width": 1280, "height": 1100})
    errors = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.errors = errors
    try:
        yield page
    finally:
        page.close()


STATUS = ".scara-live-status[data-status]"


def drag_obstacle(page, index, moves, dx=-3.0, dy=1.0, pause_ms=40):
    """Press on obstacle ``index`` in the scene and move the mouse ``moves`` times; returns the page's log."""
    at = page.evaluate(f"() => document.querySelector('.scara-live').__scara.obstacleScreen({index})")
    page.mouse.move(at["x"], at["y"])
    page.mouse.down()
    for i in range(1, moves + 1):
        page.mouse.move(at["x"] + dx * i, at["y"] + dy * i)
        page.wait_for_timeout(pause_ms)


LOG_JS = """() => { const a = document.querySelector('.scara-live').__scara;
  return {frames: a.frames.length, inputs: a.inputs.length, dragging: a.dragging,
          requests: a.frames.map(f => f.request), sources: a.frames.map(f => f.source),
          iterations: document.querySelector('.scara-live-status').dataset.iterations}; }"""


LAST_JS = """() => { const r = document.querySelector('.scara-live').__scara.last;
  return {request: r.request, source: r.source, status: r.status, iterations: r.iterations}; }"""


@browser
@pytest.mark.timeout(120)
def test_static_page_from_file_plans_offline_like_python(page, tmp_path):
    index = write_static_page(tmp_path / "site")
    outside = only_requests_to(page, lambda url: url.startswith("file://"))
    page.goto(index.as_uri())
    status = page.locator(STATUS)
    status.wait_for(timeout=60_000)
    python = LiveExplorer()
    assert status.get_attribute("data-status") == python.plan.status == "converged"
    assert int(status.get_attribute("data-iterations")) == python.plan.iterations == 34_793
    assert status.get_attribute("data-verdict") == python.verdict == "touching"
    assert "34,793 steps" in status.inner_text() and "b2" in status.inner_text()
    assert status.get_attribute("data-source") == "browser"
    # the page's clearances (planner.mjs's nearestRows, a few per cent of the rows measured) are Python's, and
    # the arm drawn at the closest approach is at Python's row
    shown = page.evaluate(
        "() => { const r = document.querySelector('.scara-live').__scara.last; "
        "return {clearance: r.clearance, row: r.closest.row}; }"
    )
    np.testing.assert_allclose(shown["clearance"], python.plan.clearance["body"], rtol=0, atol=1e-12)
    assert shown["row"] == python.result["closest"]["row"]
    # a drag replans in the page itself
    drag_obstacle(page, 1, 12)
    during = page.evaluate(LOG_JS)
    page.mouse.up()
    assert during["dragging"] and during["frames"] >= 3, during
    # the key names every obstacle there is, after one is added and two removed
    obstacle_entries = (
        "() => [...document.querySelectorAll('.scara-live-key-entry')]"
        ".filter(e => / obstacle, /.test(e.textContent)).length"
    )
    assert page.evaluate(obstacle_entries) == len(python.scenario.obstacles) == 3
    page.click(".scara-live-add")
    assert page.evaluate(obstacle_entries) == 4
    page.click(".scara-live-remove")
    page.click(".scara-live-remove")
    assert page.evaluate(obstacle_entries) == 2
    assert outside == [] and page.errors == []


#: The scene's picture as drawn now (its backdrop copied from the bitmap the explorer keeps, or, with
#: ``full``, painted with the rest) and how its pixels differ from the other way: bytes that differ, the
#: largest difference, pixels that are not white (the picture is not empty), times the backdrop was drawn.
COMPARE_DRAWS_JS = """() => { const a = document.querySelector('.scara-live').__scara;
  const pixels = () => { const c = a.canvas; return c.getContext('2d').getImageData(0, 0, c.width, c.height).data; };
  a.drawScene({cached: false});
  const full = pixels();
  a.drawScene();
  const cached = pixels();
  let differ = 0, worst = 0, inked = 0;
  for (let i = 0; i < full.length; i++) {
    const d = Math.abs(full[i] - cached[i]);
    if (d) { differ += 1; worst = Math.max(worst, d); }
  }
  for (let i = 0; i < full.length; i += 4) if (full[i] + full[i + 1] + full[i + 2] < 3 * 255) inked += 1;
  return {differ, worst, inked, backdrops: a.backdropDraws}; }"""


@browser
@pytest.mark.timeout(120)
def test_scene_with_its_backdrop_kept_as_a_bitmap_equals_the_scene_painted_whole(page, tmp_path):
    index = write_static_page(tmp_path / "site")
    page.goto(index.as_uri())
    page.locator(STATUS).wait_for(timeout=60_000)
    shown = page.evaluate(COMPARE_DRAWS_JS)
    assert shown["differ"] == 0 and shown["inked"] > 20_000, shown
    # a drag moves b2 and its path: the backdrop is not drawn again, and the pictures still agree
    drag_obstacle(page, 1, 8, pause_ms=60)
    page.mouse.up()
    page.wait_for_timeout(200)
    dragged = page.evaluate(COMPARE_DRAWS_JS)
    assert dragged["differ"] == 0 and dragged["backdrops"] == shown["backdrops"], (shown, dragged)
    # the camera turns: the backdrop is drawn again for the new view
    page.evaluate("() => { const a = document.querySelector('.scara-live').__scara; a.camera.orbit(40, -15); }")
    turned = page.evaluate(COMPARE_DRAWS_JS)
    assert turned["differ"] == 0 and turned["backdrops"] == dragged["backdrops"] + 1, (dragged, turned)
    assert page.errors == []


#: Each text drawn over the clearance curve (the legend, the rho0 and threshold labels): its text, the pixels
#: of its own colour in its box, and those of each other text's colour (a curve or a word of that colour
#: drawn across it; the box's white lets what lies under it show at 15 %, far from any colour).
CURVE_KEYS_JS = """() => { const a = document.querySelector('.scara-live').__scara, c = a.curveCanvas;
  const ratio = c.width / c.clientWidth, ctx = c.getContext('2d');
  const hex = (s) => [1, 3, 5].map((k) => parseInt(s.slice(k, k + 2), 16));
  const keys = a.curveKeys, colours = [...new Set(keys.map((k) => k.color))];
  return keys.map((k) => {
    const d = ctx.getImageData(Math.round((k.x + 1) * ratio), Math.round((k.y + 1) * ratio),
                               Math.round((k.w - 2) * ratio), Math.round((k.h - 2) * ratio)).data;
    const near = (i, rgb) => Math.max(...rgb.map((v, ch) => Math.abs(d[i + ch] - v))) < 24;
    const others = {};
    let own = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (near(i, hex(k.color))) own += 1;
      for (const o of colours) if (o !== k.color && near(i, hex(o))) others[o] = (others[o] || 0) + 1;
    }
    return {text: k.text, own, others};
  }); }"""


@browser
@pytest.mark.timeout(120)
def test_no_curve_crosses_a_word_of_the_clearance_curve(page, tmp_path):
    """The legend and the line labels are drawn after every curve, each on its box: on the report's scene the
    purple b2 curve crossed b1's legend entry and the teal b3 curve the rho0 label (41 pixels of purple in
    b1's entry when each entry was drawn right after its own curve)."""
    index = write_static_page(tmp_path / "site")
    page.goto(index.as_uri())
    page.locator(STATUS).wait_for(timeout=60_000)
    page.wait_for_timeout(100)  # the curve is drawn in the frame that takes the plan's picture
    keys = page.evaluate(CURVE_KEYS_JS)
    python = LiveExplorer().plan.clearance["body"]  # the Python planner's clearances, as the legend prints them
    assert [k["text"] for k in keys] == ["ρ0 0.20", "threshold 0.010"] + [
        f"b{j + 1}: min {c:.4f} m" for j, c in enumerate(python)
    ]
    for key in keys:
        assert key["own"] > 30 and key["others"] == {}, key
    # after a drag the curves move under the words; still none crosses one
    drag_obstacle(page, 1, 10, dx=-4.0, dy=2.0, pause_ms=60)
    page.mouse.up()
    page.wait_for_timeout(300)
    for key in page.evaluate(CURVE_KEYS_JS):
        assert key["own"] > 30 and key["others"] == {}, key
    assert page.errors == []


#: What a reader sees of the explorer at the page's width: the status line's text against its box, the
#: explorer's width, and whether each obstacle's ball is inside the scene's canvas.
FIT_JS = """() => { const root = document.querySelector('.scara-live'), a = root.__scara;
  const s = root.querySelector('.scara-live-status'), r = a.canvas.getBoundingClientRect();
  const inside = a.scene.obstacles.map((p, i) => { const q = a.obstacleScreen(i);
    return q.x >= r.left && q.x <= r.right && q.y >= r.top && q.y <= r.bottom; });
  return {text: s.scrollHeight, box: s.clientHeight, width: root.clientWidth, inside,
          focal: a.camera.focal, height: a.camera.height, fov: a.camera.fov}; }"""


@browser
@pytest.mark.timeout(120)
def test_the_status_line_and_every_obstacle_are_seen_whole_from_a_phone_to_a_laptop(page, tmp_path):
    """The status line is a box of fixed height (no layout from an update): at every width its whole text
    is in it, and the scene keeps every obstacle in view; at a laptop's width the view is the one of the
    vertical field of view (the picture the latency benchmark measures)."""
    index = write_static_page(tmp_path / "site")
    page.goto(index.as_uri())
    page.locator(STATUS).wait_for(timeout=60_000)
    for width in (360, 420, 500, 640, 700, 760, 820, 1000, 1280):
        page.set_viewport_size({"width": width, "height": 1100})
        page.wait_for_timeout(250)  # the ResizeObserver's callback, then a frame
        fit = page.evaluate(FIT_JS)
        assert fit["text"] <= fit["box"], (width, fit)
        assert all(fit["inside"]) and len(fit["inside"]) == 3, (width, fit)
    vertical = fit["height"] / 2 / np.tan(np.radians(fit["fov"]) / 2)
    assert fit["focal"] == pytest.approx(vertical, rel=1e-12)
    assert page.errors == []


#: The explorer's cell of notebook 09, alone: Voilà runs every cell before it shows the page, and 09's
#: probes and trap would add a minute on a busy machine.
EXPLORER_APP = """from scara_course.views.live import live_explorer

explorer = live_explorer()
explorer"""


@pytest.fixture(scope="module")
def voila_09(chromium, tmp_path_factory):
    import nbformat
    from browsing import voila

    home = tmp_path_factory.mktemp("voila-live")
    app = home / "explorer.ipynb"
    notebook = nbformat.v4.new_notebook()
    notebook.cells = [nbformat.v4.new_code_cell(EXPLORER_APP)]
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(notebook, app)
    with voila(app, home) as server:
        yield server


@browser
@pytest.mark.timeout(180)
def test_voila_drag_gives_new_paths_during_the_drag(voila_09, page):
    page.goto(voila_09.url + "/", wait_until="domcontentloaded", timeout=120_000)
    status = page.locator(STATUS)
    status.wait_for(timeout=120_000)
    assert status.get_attribute("data-iterations") == "34793"
    assert status.get_attribute("data-source") == "kernel"
    before = page.evaluate(LOG_JS)
    drag_obstacle(page, 1, 20)
    page.wait_for_timeout(600)  # the mouse is still down: later answers are still during the drag
    during = page.evaluate(LOG_JS)
    browser_plan = page.evaluate(LAST_JS)
    source_during, text_during = status.get_attribute("data-source"), status.inner_text()
    page.mouse.up()
    assert during["dragging"], "the drag ended early"
    new = during["requests"][before["frames"] :]
    assert len(set(new) - {0}) >= 2, f"fewer than two new paths during the drag: {during}"
    assert set(during["sources"][before["frames"] :]) == {"browser"}  # planner.mjs plans during the drag
    assert during["iterations"] != "34793" and source_during == "browser"
    assert "by the browser (planner.mjs)" in text_during and "follows when you let go" in text_during
    # on release the kernel plans the same scene: its frame replaces the browser's, same status and steps
    page.locator(".scara-live-status[data-source='kernel']").wait_for(timeout=60_000)
    kernel_plan = page.evaluate(LAST_JS)
    assert kernel_plan["request"] > browser_plan["request"]
    assert kernel_plan["status"] == browser_plan["status"]
    assert abs(kernel_plan["iterations"] - browser_plan["iterations"]) <= 1, (browser_plan, kernel_plan)
    assert "by the kernel" in status.inner_text()
    # arrow keys move the selected b2: the browser draws each press, the kernel plans once the keys rest
    page.locator(".scara-live").focus()
    for _ in range(3):
        page.keyboard.press("ArrowLeft")
    page.wait_for_function(
        "(id) => { const r = document.querySelector('.scara-live').__scara.last;"
        " return r.source === 'kernel' && r.request >= id; }",
        arg=kernel_plan["request"] + 3,
        polling=POLL_MS,
        timeout=60_000,
    )
    keys = page.evaluate(LOG_JS)
    assert "browser" in keys["sources"][during["frames"] :] and keys["sources"][-1] == "kernel", keys
    assert page.errors == []
