"""What a student sees: from a pointer (or key) event to the frame that shows the new path.

In headless Debian Chromium (Playwright with ``executable_path``, WebGL by SwiftShader), two ways:

* **voila**: the live explorer served by Voilà (the README's explorer install, ``.[lab,fast]``): the
  kernel plans, the browser draws;
* **static**: the page :func:`scara_course.views.live.write_static_page` writes, opened from
  ``file://``: ``planner.mjs`` plans in the page.

For each, the mouse grabs b2 in the scene and drags it in ``--moves`` small steps, one every
``--interval`` ms, as a hand does; then the same number of arrow-key presses. The explorer's front end
logs each input event (its ``timeStamp``) with the request it made and each frame drawn with the
request it shows; an input's latency is the time to the first frame showing its request or a later
one (a plan in flight makes newer inputs wait, and only the newest is planned). Updates per second
are the frames drawn during the drag over its duration. The machine's load (``os.getloadavg``) is
printed before and after each run: the machine is shared, so read the figures with it.

    python benchmarks/live_latency.py [--moves 40] [--interval 20] [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests"))

from test_browser import CHROMIUM, CHROMIUM_ARGS, Server, jupyter_env, venv_tool  # noqa: E402

from scara_course.views.live import write_static_page  # noqa: E402

APP = """from scara_course.views.live import live_explorer

explorer = live_explorer()
explorer"""

LATENCY_JS = """(since) => { const a = document.querySelector('.scara-live').__scara;
  const inputs = a.inputs.filter(i => i.request > since), frames = a.frames;
  const lat = [];
  for (const inp of inputs) { const f = frames.find(f => f.request >= inp.request); if (f) lat.push(f.t - inp.t); }
  return {latencies: lat, inputs: inputs.length, last: a.inputs.length ? a.inputs[a.inputs.length - 1].request : 0,
          frames: frames.filter(f => f.request > since).map(f => f.t)}; }"""


def load():
    return "load average {:.2f} {:.2f} {:.2f}".format(*os.getloadavg())


def summary(values):
    values = sorted(values)
    if not values:
        return {"n": 0}
    return {
        "n": len(values),
        "median_ms": statistics.median(values),
        "p90_ms": values[int(0.9 * (len(values) - 1))],
        "max_ms": values[-1],
    }


def measure(page, moves, interval):
    page.wait_for_selector(".scara-live-status[data-status]", timeout=180_000)
    page.wait_for_timeout(1000)
    out = {}
    # the drag: b2 grabbed in the scene, moved a few pixels at a time
    since = page.evaluate("() => document.querySelector('.scara-live').__scara.inputs.length")
    at = page.evaluate("() => document.querySelector('.scara-live').__scara.obstacleScreen(1)")
    page.mouse.move(at["x"], at["y"])
    page.mouse.down()
    start = page.evaluate("() => performance.now()")
    for i in range(1, moves + 1):
        page.mouse.move(at["x"] - 2.0 * i, at["y"] + 0.7 * i)
        page.wait_for_timeout(interval)
    end = page.evaluate("() => performance.now()")
    page.wait_for_timeout(1500)  # the last answers, the mouse still down
    page.mouse.up()
    drag = page.evaluate(LATENCY_JS, since)
    during = [t for t in drag["frames"] if start <= t <= end]
    out["drag"] = {
        **summary(drag["latencies"]),
        "inputs": drag["inputs"],
        "updates_per_s": len(during) / ((end - start) / 1000),
    }
    page.wait_for_timeout(1500)
    # keys: b2 selected (by the drag), arrow presses
    since = page.evaluate("() => document.querySelector('.scara-live').__scara.inputs.length")
    page.locator(".scara-live").focus()
    for _ in range(moves):
        page.keyboard.press("ArrowLeft")
        page.wait_for_timeout(interval)
    page.wait_for_timeout(1500)
    keys = page.evaluate(LATENCY_JS, since)
    out["keys"] = {**summary(keys["latencies"]), "inputs": keys["inputs"]}
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--moves", type=int, default=40, help="pointer moves (and key presses) per run, >= 30")
    parser.add_argument("--interval", type=int, default=20, help="ms between two moves")
    parser.add_argument("--only", choices=("voila", "static"), help="one of the two runs")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if CHROMIUM is None:
        sys.exit("Chromium is not installed (Debian: apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    results = {"chromium_args": CHROMIUM_ARGS, "moves": args.moves, "interval_ms": args.interval}
    with tempfile.TemporaryDirectory() as tmp, sync_playwright() as pw:
        tmp = Path(tmp)
        browser = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        if args.only in (None, "static"):
            page = browser.new_page(viewport={"width": 1280, "height": 1100})
            page.route(
                "**/*", lambda route: route.continue_() if route.request.url.startswith("file://") else route.abort()
            )
            results["static_load_before"] = load()
            page.goto(write_static_page(tmp / "static").as_uri())
            results["static"] = measure(page, args.moves, args.interval)
            results["static_load_after"] = load()
            page.close()
        if args.only in (None, "voila"):
            import nbformat

            app = tmp / "explorer.ipynb"
            notebook = nbformat.v4.new_notebook()
            notebook.cells = [nbformat.v4.new_code_cell(APP)]
            notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
            nbformat.write(notebook, app)
            server = Server(
                [
                    venv_tool("voila"),
                    str(app),
                    "--no-browser",
                    "--port={port}",
                    "--Voila.ip=127.0.0.1",
                    "--Voila.port_retries=0",
                ],
                cwd=tmp,
                env=jupyter_env(tmp / "home"),
                log_path=tmp / "voila.log",
            )
            server.start()
            try:
                page = browser.new_page(viewport={"width": 1280, "height": 1100})
                results["voila_load_before"] = load()
                page.goto(server.url + "/", wait_until="domcontentloaded", timeout=180_000)
                results["voila"] = measure(page, args.moves, args.interval)
                results["voila_load_after"] = load()
                page.close()
            finally:
                server.stop()
        browser.close()
    if args.json:
        print(json.dumps(results, indent=1))
        return
    print(
        f"{args.moves} moves and {args.moves} key presses, one every {args.interval} ms; Chromium headless, SwiftShader"
    )
    for name in ("voila", "static"):
        if name not in results:
            continue
        d, k = results[name]["drag"], results[name]["keys"]
        print(
            f"{name:>7}: drag input->frame median {d['median_ms']:.0f} ms (p90 {d['p90_ms']:.0f},"
            f" max {d['max_ms']:.0f}, n {d['n']}), {d['updates_per_s']:.1f} updates/s; keys median"
            f" {k['median_ms']:.0f} ms (p90 {k['p90_ms']:.0f}, n {k['n']})"
            f" | {results[name + '_load_before']} -> {results[name + '_load_after']}"
        )


if __name__ == "__main__":
    main()
