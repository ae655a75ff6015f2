#!/usr/bin/env python
"""How fast does the JavaScript planner plan? planner.mjs in Node beside plan() in Python, in one run.

Run from the repository root (Node on the PATH; numba for the compiled column)::

    python benchmarks/bench_js_planner.py             # about half a minute on two cores
    python benchmarks/bench_js_planner.py --rounds 2  # quicker

It prints a markdown table: for each of the report's scenarios (origins and links control
points, classic and goal-aware repulsion), the steps each planner took and the median time of a
plan in Node (planner.mjs, warm), in Python with numba, and in pure Python, with the ratios.
The static explorer replans with planner.mjs on every move of an obstacle (issue 26: the frame
must follow the input within 30 ms, drawing included), so Node's column is the one that counts.

How it measures
    Times are CPU milliseconds of the planning process (Node's ``process.cpuUsage``, Python's
    ``time.process_time``), which other processes on a shared machine do not inflate. Each
    round runs every contender once per scenario in turn (Node, numba, Python, Node, ...), and
    the medians over rounds are compared. Node's warm time is the median over ``--repeats``
    plans in one process after a first plan; its first plan (the interpreter, then the optimising
    compiler's work while the loop runs) is shown apart, measured in a fresh process each time.
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import platform
import shutil
import statistics
import subprocess
import sys
import time
import warnings

ROOT = pathlib.Path(__file__).resolve().parents[1]
PLANNER = ROOT / "scara_course" / "views" / "static" / "planner.mjs"

NODE_SCRIPT = """
import { plan } from %s;
const { scenarios, repeats } = JSON.parse(process.argv[1]);
const cpu = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; };
const out = scenarios.map((options) => {
  let began = cpu();
  const first = plan(options);
  const firstMs = cpu() - began;
  const times = [];
  for (let i = 0; i < repeats; i++) {
    began = cpu();
    plan(options);
    times.push(cpu() - began);
  }
  times.sort((a, b) => a - b);
  return { status: first.status, iterations: first.iterations, firstMs, warmMs: times[times.length >> 1] };
});
process.stdout.write(JSON.stringify(out));
"""


def scenarios():
    from scara_course.planning.scenarios import REPORT_GOAL, REPORT_OBSTACLES, REPORT_START

    report = dict(start=list(REPORT_START), goal=list(REPORT_GOAL))
    obstacles = [list(b) for b in REPORT_OBSTACLES]
    return [
        ("report, no obstacles", dict(report)),
        ("report, three obstacles", dict(report, obstacles=obstacles)),
        ("report, links", dict(report, obstacles=obstacles, controlPoints="links")),
        ("report, goal-aware", dict(report, obstacles=obstacles, repulsion="goal-aware")),
    ]


def node_round(node: str, options: list[dict], repeats: int) -> list[dict]:
    script = NODE_SCRIPT % json.dumps(PLANNER.as_uri())
    payload = json.dumps({"scenarios": options, "repeats": repeats})
    done = subprocess.run(
        [node, "--input-type=module", "-e", script, payload], capture_output=True, text=True, check=True
    )
    return json.loads(done.stdout)


def python_time(options: dict, backend: str) -> tuple[float, object]:
    import scara_course as sc

    kwargs = {
        "control_points": options.get("controlPoints", "origins"),
        "repulsion": options.get("repulsion", "classic"),
    }
    began = time.process_time()
    result = sc.plan(options["start"], options["goal"], options.get("obstacles", ()), backend=backend, **kwargs)
    return (time.process_time() - began) * 1000.0, result


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=5, help="rounds of every contender (default 5)")
    parser.add_argument("--repeats", type=int, default=20, help="warm Node plans per round (default 20)")
    parser.add_argument("--no-python", action="store_true", help="leave out the pure-Python column")
    args = parser.parse_args()
    node = shutil.which("node")
    if node is None:
        print("Node is not on the PATH (Debian: apt-get install nodejs)", file=sys.stderr)
        return 1
    from scara_course.planning import _fast

    backends = (["numba"] if _fast.available() else []) + ([] if args.no_python else ["python"])
    named = scenarios()
    options = [o for _, o in named]
    if "numba" in backends:
        for o in options:  # compile (or load) both kernels before timing
            python_time(o, "numba")
    node_first, node_warm = [[] for _ in named], [[] for _ in named]
    python = {b: [[] for _ in named] for b in backends}
    steps = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for _ in range(args.rounds):
            for i, result in enumerate(node_round(node, options, args.repeats)):
                node_warm[i].append(result["warmMs"])
                steps.setdefault((i, "node"), (result["status"], result["iterations"]))
            for i, o in enumerate(options):  # a fresh process for each first plan
                node_first[i].append(node_round(node, [o], 0)[0]["firstMs"])
            for backend in backends:
                for i, o in enumerate(options):
                    ms, plan = python_time(o, backend)
                    python[backend][i].append(ms)
                    steps.setdefault((i, backend), (plan.status, plan.iterations))
    load = os.getloadavg() if hasattr(os, "getloadavg") else ("?",) * 3
    version = subprocess.run([node, "--version"], capture_output=True, text=True, check=True).stdout.strip()
    print(
        f"planner.mjs in Node {version} beside plan() in Python {platform.python_version()}, "
        f"{os.cpu_count()} cores, load average {load[0]:.2f} at the end; CPU ms, medians of {args.rounds} rounds "
        f"({args.repeats} warm Node plans each)\n"
    )
    header = "| scenario | steps (Node / Python) | Node first plan | Node warm |"
    rule = "|---|---|---|---|"
    for backend in backends:
        header += f" {backend} | {backend} / Node |"
        rule += "---|---|"
    print(header)
    print(rule)
    for i, (name, _) in enumerate(named):
        js = steps[(i, "node")]
        py = steps[(i, backends[0])] if backends else ("", "")
        warm = statistics.median(node_warm[i])
        row = (
            f"| {name} | {js[0]} {js[1]:,} / {py[0]} {py[1]:,} | {statistics.median(node_first[i]):.1f} | {warm:.2f} |"
        )
        for backend in backends:
            t = statistics.median(python[backend][i])
            row += f" {t:.2f} | {t / warm:.1f} |"
        print(row)
    agree = all(steps[(i, "node")] == steps[(i, b)] for i in range(len(named)) for b in backends)
    print(f"\nsame status and steps in every column: {agree}")
    return 0 if agree else 1


if __name__ == "__main__":
    sys.exit(main())
