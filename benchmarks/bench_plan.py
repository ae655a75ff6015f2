#!/usr/bin/env python
"""How fast does scara-course plan? Timings against a plain numpy implementation, in one run.

Run from the repository root (after ``pip install -e '.[fast]'``)::

    python benchmarks/bench_plan.py            # about three minutes on two cores
    python benchmarks/bench_plan.py --quick    # one repeat of everything, fewer problems

It prints a markdown table of medians, ratios and targets (PASS/FAIL) with the machine it
ran on, and writes the same to ``benchmarks/RESULTS.md`` (``--output`` to change).

How it measures
    Contenders of one comparison run in the same process, interleaved round-robin
    (A, B, C, A, B, C, ...), and the medians are compared, so a slow minute of a shared
    machine hurts them alike. Times are CPU seconds of this process (``time.process_time``;
    ``--clock wall`` for wall-clock), which other processes on a shared machine do not inflate.
    "First call" rows start a fresh interpreter per repeat (``subprocess``) and time its
    first plan() (CPython specialises the loop's bytecode while it runs: first calls can be
    slower than warm ones).

The numpy baseline
    :func:`numpy_plan` is the straightforward numpy implementation of the same maths: the
    modified-DH transforms of the report multiplied each step, origins read off them,
    geometric Jacobians (:math:`z_j \\times (p - O_j)`), forces with ``np.linalg.norm``,
    normalised step, projection on the limits; the same stopping tests. It takes the same
    number of steps as plan() (printed in the table). :func:`numpy_plan_closed_form` is a leaner
    variant typing the report's closed-form origins and Jacobians as arrays; it is shown for
    information. roboticstoolbox-python's DHRobot (``fkine_all``/``jacob0``) is timed when it is
    installed; the script never installs it.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import pathlib
import platform
import statistics
import subprocess
import sys
import tempfile
import textwrap
import time
import warnings

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from limit_loop import limit_plan, limit_plan_numba  # noqa: E402  (benchmarks/, next to this file)

from scara_course import CollisionError, seed_free, seed_obstacles  # noqa: E402
from scara_course.planning import _fast  # noqa: E402
from scara_course.planning._engine import validate_collision  # noqa: E402
from scara_course.planning.fields import make_field  # noqa: E402
from scara_course.planning.planner import plan_many  # noqa: E402

CLOCKS = {"cpu": time.process_time, "wall": time.perf_counter}
LIMIT_NUMBA = None
clock = time.process_time


# -- the baselines ---------------------------------------------------------------------------
REVOLUTE = np.array([True, True, False])


def _wrapped(diff):
    return np.where(REVOLUTE, (diff + np.pi) % (2 * np.pi) - np.pi, diff)


def _stalled(path, q, k, window, progress, alpha):
    """The stuck test: every window steps, net progress below progress x the distance walked."""
    if k < window or k % window:
        return False
    return np.linalg.norm(_wrapped(q - path[k - window])) < progress * window * alpha


def _numpy_repulsive(point, obstacles, gain, rho0):
    """The repulsive force on one point, obstacle by obstacle (shared by the per-step baselines)."""
    force = np.zeros(3)
    for b in obstacles:
        diff = point - b
        rho = np.linalg.norm(diff)
        if 0.0 < rho <= rho0:
            force += gain * (1.0 / rho - 1.0 / rho0) / rho**2 * diff / rho
    return force


def numpy_plan(
    start,
    goal,
    obstacles,
    *,
    a1=0.5,
    a2=0.5,
    d1=0.3,
    zeta=(3.0, 2.5),
    eta=(0.5, 0.5),
    rho0=0.2,
    alpha=1e-4,
    eps=2e-4,
    max_iters=200_000,
    window=200,
    progress=0.1,
    links=False,
    eta_body=0.5,
    lower=(-np.inf, -np.inf, 0.0),
    upper=(np.inf, np.inf, 0.3),
):
    """Normalised gradient descent with numpy arrays each step: DH transforms, geometric Jacobians.

    Returns the path, shape (K + 1, 3).
    """
    obstacles = np.asarray(obstacles, dtype=float).reshape(-1, 3)
    lower, upper = np.array(lower), np.array(upper)

    def dh(a, twist, d, theta):  # modified DH: Rx(twist) Dx(a) Rz(theta) Dz(d)
        ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(twist), np.sin(twist)
        return np.array(
            [[ct, -st, 0.0, a], [st * ca, ct * ca, -sa, -sa * d], [st * sa, ct * sa, ca, ca * d], [0.0, 0.0, 0.0, 1.0]]
        )

    def frames(q):
        t1 = dh(0.0, 0.0, 0.0, q[0])
        t2 = t1 @ dh(a1, 0.0, d1, q[1])
        return t1, t2, t2 @ dh(a2, np.pi, q[2], 0.0)

    def jacobian(T, joints, point):
        """Geometric Jacobian of a point moved by the first ``joints`` joints: z_j x (p - O_j) or z_j."""
        J = np.zeros((3, 3))
        for j, kind in enumerate("RRP"[:joints]):
            z, o = T[j][:3, 2], T[j][:3, 3]
            J[:, j] = np.cross(z, point - o) if kind == "R" else z
        return J

    def repulsive(point, gain):
        diff = point - obstacles
        rho = np.linalg.norm(diff, axis=1)
        inside = (rho > 0.0) & (rho <= rho0)
        safe = np.where(inside, rho, 1.0)
        return np.where(inside, gain * (1.0 / safe - 1.0 / rho0) / safe**2 / safe, 0.0) @ diff

    q = np.array(start, dtype=float)
    goal = np.array(goal, dtype=float)
    goal_frames = frames(goal)
    g2, g3 = goal_frames[1][:3, 3], goal_frames[2][:3, 3]
    path = [q]
    k = 0
    while np.linalg.norm(_wrapped(q - goal)) >= eps and k < max_iters:
        if _stalled(path, q, k, window, progress, alpha):
            break
        T = frames(q)
        o2, o3 = T[1][:3, 3], T[2][:3, 3]
        f2 = -zeta[0] * (o2 - g2) + repulsive(o2, eta[0])
        f3 = -zeta[1] * (o3 - g3) + repulsive(o3, eta[1])
        tau = jacobian(T, 2, o2).T @ f2 + jacobian(T, 3, o3).T @ f3
        if links:  # floating control points: the nearest point of link 1, link 2 and the quill
            ends = (np.array([0.0, 0.0, d1]), o2, np.array([o3[0], o3[1], d1]), o3)
            for segment in range(3):
                a, b = ends[segment], ends[segment + 1]
                d = b - a
                dd = d @ d
                for p in obstacles:
                    s = float(np.clip((p - a) @ d / dd, 0.0, 1.0)) if dd > 0 else 0.0
                    diff = a + s * d - p
                    rho = np.linalg.norm(diff)
                    if 0.0 < rho <= rho0:
                        J = jacobian(T, segment + 1, a + s * d)
                        J[:, 2] *= s  # the quill's point moves with the fraction s of d3
                        tau = tau + J.T @ (eta_body * (1.0 / rho - 1.0 / rho0) / rho**2 * diff / rho)
        q = np.clip(q + alpha * tau / np.linalg.norm(tau), lower, upper)
        path.append(q)
        k += 1
    return np.array(path)


def numpy_plan_closed_form(
    start,
    goal,
    obstacles,
    *,
    a1=0.5,
    a2=0.5,
    d1=0.3,
    zeta=(3.0, 2.5),
    eta=(0.5, 0.5),
    rho0=0.2,
    alpha=1e-4,
    eps=2e-4,
    max_iters=200_000,
    window=200,
    progress=0.1,
    lower=(-np.inf, -np.inf, 0.0),
    upper=(np.inf, np.inf, 0.3),
):
    """The same descent (origins only) with the report's closed-form O2, O3, J2, J3 typed as arrays."""
    obstacles = np.asarray(obstacles, dtype=float).reshape(-1, 3)
    lower, upper = np.array(lower), np.array(upper)

    def origins(q):
        t1, t2, d3 = q
        return (
            np.array([a1 * np.cos(t1), a1 * np.sin(t1), d1]),
            np.array([a1 * np.cos(t1) + a2 * np.cos(t1 + t2), a1 * np.sin(t1) + a2 * np.sin(t1 + t2), d1 - d3]),
        )

    def jacobians(q):
        t1, t2, _ = q
        s1, c1, s12, c12 = np.sin(t1), np.cos(t1), np.sin(t1 + t2), np.cos(t1 + t2)
        return (
            np.array([[-a1 * s1, 0.0, 0.0], [a1 * c1, 0.0, 0.0], [0.0, 0.0, 0.0]]),
            np.array([[-a1 * s1 - a2 * s12, -a2 * s12, 0.0], [a1 * c1 + a2 * c12, a2 * c12, 0.0], [0.0, 0.0, -1.0]]),
        )

    q = np.array(start, dtype=float)
    goal = np.array(goal, dtype=float)
    g2, g3 = origins(goal)
    path = [q]
    k = 0
    while np.linalg.norm(_wrapped(q - goal)) >= eps and k < max_iters:
        if _stalled(path, q, k, window, progress, alpha):
            break
        o2, o3 = origins(q)
        j2, j3 = jacobians(q)
        f2 = -zeta[0] * (o2 - g2) + _numpy_repulsive(o2, obstacles, eta[0], rho0)
        f3 = -zeta[1] * (o3 - g3) + _numpy_repulsive(o3, obstacles, eta[1], rho0)
        tau = j2.T @ f2 + j3.T @ f3
        q = np.clip(q + alpha * tau / np.linalg.norm(tau), lower, upper)
        path.append(q)
        k += 1
    return np.array(path)


def rtb_plan(
    start,
    goal,
    obstacles,
    *,
    a1=0.5,
    a2=0.5,
    d1=0.3,
    zeta=(3.0, 2.5),
    eta=(0.5, 0.5),
    rho0=0.2,
    alpha=1e-4,
    eps=2e-4,
    max_iters=200_000,
    window=200,
    progress=0.1,
):
    """The same descent (origins only) with roboticstoolbox-python's DHRobot fkine_all / jacob0."""
    import roboticstoolbox as rtb

    links = [
        rtb.RevoluteMDH(a=0.0, alpha=0.0, d=0.0),
        rtb.RevoluteMDH(a=a1, alpha=0.0, d=d1),
        rtb.PrismaticMDH(a=a2, alpha=np.pi, theta=0.0, qlim=[0.0, d1]),
    ]
    robot, upper_arm = rtb.DHRobot(links), rtb.DHRobot(links[:2])
    obstacles = np.asarray(obstacles, dtype=float).reshape(-1, 3)

    def origins(q):
        frames = robot.fkine_all(q)
        return frames[2].t, frames[3].t  # fkine_all lists the base frame first

    q = np.array(start, dtype=float)
    goal = np.array(goal, dtype=float)
    g2, g3 = origins(goal)
    path = [q]
    k = 0
    while np.linalg.norm(_wrapped(q - goal)) >= eps and k < max_iters:
        if _stalled(path, q, k, window, progress, alpha):
            break
        o2, o3 = origins(q)
        j2 = np.zeros((3, 3))
        j2[:, :2] = upper_arm.jacob0(q[:2])[:3]
        j3 = robot.jacob0(q)[:3]
        f2 = -zeta[0] * (o2 - g2) + _numpy_repulsive(o2, obstacles, eta[0], rho0)
        f3 = -zeta[1] * (o3 - g3) + _numpy_repulsive(o3, obstacles, eta[1], rho0)
        tau = j2.T @ f2 + j3.T @ f3
        q = np.clip(q + alpha * tau / np.linalg.norm(tau), (-np.inf, -np.inf, 0.0), (np.inf, np.inf, d1))
        path.append(q)
        k += 1
    return np.array(path)


# -- measuring -------------------------------------------------------------------------------
def timed(func):
    begin = clock()
    out = func()
    return clock() - begin, out


class Measured(dict):
    """What a contender returns when it timed itself (in a subprocess): its "seconds" count."""


def fresh_first_call(backend: str = "python") -> Measured:
    """plan() on seed_obstacles, first call in a new interpreter (import not included)."""
    run = fresh_process(FIRST_CALL.format(clock=clock.__name__, backend=backend), 1)[0]
    return Measured(run, seconds=run["first"])


def interleaved(contenders: dict, repeats: int) -> tuple[dict, dict]:
    """Round-robin repeats of each contender; (median seconds, last result) per name."""
    times = {name: [] for name in contenders}
    results = {}
    for _ in range(repeats):
        for name, func in contenders.items():
            seconds, results[name] = timed(func)
            if isinstance(results[name], Measured):
                seconds = results[name]["seconds"]
            times[name].append(seconds)
    return {name: statistics.median(t) for name, t in times.items()}, results


def fresh_process(code: str, repeats: int, env=None) -> list[dict]:
    """Run code in new interpreters; each prints one JSON object."""
    out = []
    for _ in range(repeats):
        done = subprocess.run(
            [sys.executable, "-c", textwrap.dedent(code)],
            capture_output=True,
            text=True,
            cwd=ROOT,
            env={**os.environ, **(env or {})},
            check=False,
        )
        if done.returncode:
            raise RuntimeError(f"subprocess failed:\n{done.stderr}")
        out.append(json.loads(done.stdout.strip().splitlines()[-1]))
    return out


FIRST_CALL = """
    import json, time, warnings
    clock = time.{clock}
    begin = clock()
    from scara_course import seed_obstacles
    imported = clock() - begin
    scenario = seed_obstacles()
    begin = clock()
    result = scenario.plan(backend={backend!r})
    first = clock() - begin
    begin = clock()
    scenario.plan(backend={backend!r})
    second = clock() - begin
    print(json.dumps({{"import": imported, "first": first, "second": second, "steps": result.iterations,
                      "backend": result.backend}}))
"""


# -- the table -------------------------------------------------------------------------------
class Table:
    def __init__(self):
        self.rows = []
        self.failures = 0

    def section(self, title: str):
        self.rows.append(f"| **{title}** | | | | |")

    def add(self, what: str, value: str, ratio: str = "", target: str = "", ok=None):
        verdict = "" if ok is None else ("PASS" if ok else "**FAIL**")
        if ok is False:
            self.failures += 1
        self.rows.append(f"| {what} | {value} | {ratio} | {target} | {verdict} |")

    def markdown(self) -> str:
        head = "| measurement | median | ratio | target | |\n|---|---:|---:|---|---|"
        return "\n".join([head, *self.rows])


def ms(seconds: float) -> str:
    return f"{seconds * 1e3:,.1f} ms" if seconds < 10 else f"{seconds:,.2f} s"


def per_step(seconds: float, steps: int) -> str:
    return f"{seconds / steps * 1e9:,.0f} ns/step"


def machine() -> dict:
    cpu = platform.processor() or "unknown"
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    info = {
        "CPU": cpu,
        "cores": str(os.cpu_count()),
        "OS": platform.platform(),
        "Python": platform.python_version(),
        "numpy": np.__version__,
    }
    try:
        import numba

        info["numba"] = numba.__version__
    except ImportError:
        info["numba"] = "not installed"
    return info


def single_plans(table: Table, repeats: int, numba: bool) -> dict:
    """plan() against the numpy baselines on the report's scenarios; returns the pure-Python medians."""
    out = {}
    cases = [
        ("seed_obstacles (origins)", seed_obstacles(), {}),
        ("seed_free", seed_free(), {}),
        ('seed_obstacles, control_points="links"', seed_obstacles(), {"control_points": "links"}),
    ]
    try:
        import roboticstoolbox  # noqa: F401

        have_rtb = True
    except ImportError:
        have_rtb = False
    for title, scenario, kwargs in cases:
        links = kwargs.get("control_points") == "links"
        args = (scenario.start, scenario.goal, scenario.obstacles)
        contenders = {"numpy": lambda a=args, links=links: numpy_plan(*a, links=links)}
        if not links:
            contenders["closed"] = lambda a=args: numpy_plan_closed_form(*a)
            if have_rtb:
                contenders["rtb"] = lambda a=args: rtb_plan(*a)
        contenders["python"] = lambda s=scenario, k=kwargs: s.plan(backend="python", **k)
        if not links:  # the hand-written loop: the speed limit of the same descent
            contenders["limit"] = lambda a=args: limit_plan(*a, 0.2)
            if numba and LIMIT_NUMBA is not None:
                contenders["limit_numba"] = lambda a=args: LIMIT_NUMBA(*a, 0.2)
        if title.startswith("seed_obstacles ("):  # and a first call in a fresh interpreter, in the same rounds
            contenders["fresh"] = fresh_first_call
        if numba:
            contenders["numba"] = lambda s=scenario, k=kwargs: s.plan(backend="numba", **k)
        medians, results = interleaved(contenders, repeats)
        steps = results["python"].iterations
        main = title.startswith("seed_obstacles (")
        table.section(f"{title}: {steps:,} steps")
        table.add(
            f"numpy baseline (DH transforms, geometric Jacobians), {len(results['numpy']) - 1:,} steps",
            ms(medians["numpy"]),
        )
        if "closed" in medians:
            table.add(
                f"numpy with the closed-form origins and Jacobians (information), {len(results['closed']) - 1:,} steps",
                ms(medians["closed"]),
                f"{medians['closed'] / medians['python']:.1f}x slower than plan()",
            )
        if not links:
            if have_rtb:
                table.add(
                    "roboticstoolbox-python DHRobot (fkine_all, jacob0)",
                    ms(medians["rtb"]),
                    f"{medians['rtb'] / medians['python']:.0f}x slower than plan()",
                )
            else:
                table.add("roboticstoolbox-python DHRobot", "n/a (not installed)")
        ratio = medians["numpy"] / medians["python"]
        table.add(
            "plan(), pure Python, warm",
            f"{ms(medians['python'])} ({per_step(medians['python'], steps)})",
            f"{ratio:.0f}x faster than numpy",
            ">= 25x" if main else "",
            ratio >= 25 if main else None,
        )
        if "limit" in medians:
            limit_steps = len(results["limit"]) // 3 - 1
            ratio = medians["python"] / medians["limit"]
            table.add(
                f"hand-written scalar loop, pure Python (the limit), {limit_steps:,} steps",
                ms(medians["limit"]),
                f"plan() takes {ratio:.2f}x",
                "<= 1.3x",
                ratio <= 1.3,
            )
        if numba:
            speedup = medians["python"] / medians["numba"]
            # no target on this ratio any more: the pure-Python loop got faster (plain floats instead of
            # numpy scalars), the compiled one did not get slower (benchmarks/before_after.py)
            table.add(
                "plan(), numba, warm",
                f"{ms(medians['numba'])} ({per_step(medians['numba'], steps)})",
                f"{speedup:.0f}x faster than pure Python",
            )
            if "limit_numba" in medians:
                table.add(
                    "hand-written scalar loop, numba (the compiled limit; information)",
                    ms(medians["limit_numba"]),
                    f"plan() takes {medians['numba'] / medians['limit_numba']:.2f}x",
                )
        out[title] = (medians, steps, results.get("fresh"))
    # the link-aware planner per step against the origins-only one
    (origins, n_origins, _), (links, n_links, _) = out[cases[0][0]], out[cases[2][0]]
    ratio = (links["python"] / n_links) / (origins["python"] / n_origins)
    table.add('cost per step, "links" / "origins" (pure Python)', f"{ratio:.2f}", "", "<= 3", ratio <= 3)
    return out


def first_calls(table: Table, repeats: int, medians: dict, fresh: dict, numba: bool):
    """First calls in fresh interpreters; the pure-Python ones ran interleaved with the numpy baseline."""
    table.section("first call in a fresh process (seed_obstacles)")
    table.add("import scara_course", ms(fresh["import"]))
    ratio = medians["numpy"] / medians["fresh"]
    table.add(
        "plan(), pure Python, first call",
        ms(medians["fresh"]),
        f"{ratio:.0f}x faster than numpy",
        ">= 25x",
        ratio >= 25,
    )
    table.add(
        "plan(), pure Python, first call / second call in that process", f"{fresh['first'] / fresh['second']:.2f}"
    )
    if not numba:
        return
    with_cache = statistics.median(
        r["first"] for r in fresh_process(FIRST_CALL.format(clock=clock.__name__, backend="numba"), repeats)
    )
    cold = []
    for _ in range(max(1, repeats // 2)):
        with tempfile.TemporaryDirectory() as cache:  # an empty cache: the kernel compiles
            cold += fresh_process(
                FIRST_CALL.format(clock=clock.__name__, backend="numba"), 1, env={"NUMBA_CACHE_DIR": cache}
            )
    compile_first = statistics.median(r["first"] for r in cold)
    table.add("plan(), numba, first call, empty cache (compiles the kernel)", ms(compile_first))
    table.add(
        "plan(), numba, first call, cache on disk (imports numba, loads the kernel)",
        ms(with_cache),
        f"{with_cache / compile_first:.2f} of compiling",
        "<= 0.25",
        with_cache <= 0.25 * compile_first,
    )


def batches(table: Table, problems: int, repeats: int, numba: bool):
    """plan_many per problem-step against single plans, on the report's scenario with b2 moved."""
    scenario = seed_obstacles()
    rng = np.random.default_rng(0)
    sets = []
    while len(sets) < problems:
        obstacles = scenario.obstacles.copy()
        radius, angle = rng.uniform(0.2, 1.0), rng.uniform(-math.pi, math.pi)
        obstacles[1, :2] = radius * math.cos(angle), radius * math.sin(angle)
        moved = make_field(scenario.goal, obstacles)
        try:  # plan() refuses a start or goal on an obstacle
            validate_collision(moved, scenario.start, "start", 1e-3)
            validate_collision(moved, scenario.goal, "goal", 1e-3)
        except CollisionError:
            continue
        sets.append(obstacles)
    max_iters = 60_000
    sample = sets[:10]
    table.section(f"batches: the report's scenario with b2 at {problems:,} random places (max_iters {max_iters:,})")

    def singles(backend):
        return [scenario.plan(obstacles=o, max_iters=max_iters, backend=backend) for o in sample]

    def many(backend, chosen):
        return plan_many(scenario.start, scenario.goal, chosen, max_iters=max_iters, backend=backend)

    warnings.simplefilter("ignore")
    contenders = {"single python": lambda: singles("python"), "many python": lambda: many("python", sample)}
    if numba:
        contenders["single numba"] = lambda: singles("numba")
        contenders["many numba"] = lambda: many("numba", sets)
    medians, results = interleaved(contenders, repeats)
    steps = {name: sum(p.iterations for p in r) for name, r in results.items()}
    base = medians["single python"] / steps["single python"]
    table.add(
        f"plan(), pure Python, one problem at a time ({len(sample)} problems)",
        per_step(medians["single python"], steps["single python"]),
    )
    rel = medians["many python"] / steps["many python"] / base
    table.add(
        f"plan_many(), pure Python ({len(sample)} problems)",
        per_step(medians["many python"], steps["many python"]),
        f"{rel:.2f} of single pure Python",
    )
    if numba:
        rel = medians["single numba"] / steps["single numba"] / base
        table.add(
            f"plan(), numba, one problem at a time ({len(sample)} problems)",
            per_step(medians["single numba"], steps["single numba"]),
            f"{rel:.3f} of single pure Python",
        )
        rel = medians["many numba"] / steps["many numba"] / base
        statuses = {}
        for p in results["many numba"]:
            statuses[p.status] = statuses.get(p.status, 0) + 1
        mix = ", ".join(f"{n} {s}" for s, n in sorted(statuses.items()))
        table.add(
            f"plan_many(), numba, {problems:,} problems ({steps['many numba']:,} steps: {mix})",
            f"{per_step(medians['many numba'], steps['many numba'])} ({ms(medians['many numba'])} in all)",
            f"{rel:.3f} of single pure Python",
            "<= 0.15",
            rel <= 0.15,
        )
    else:
        table.add("plan_many(), numba", "n/a (numba not installed)")
    warnings.resetwarnings()


def potentials(table: Table, repeats: int):
    scenario = seed_obstacles()
    t1, t2 = np.meshgrid(np.linspace(-math.pi, math.pi, 200), np.linspace(-math.pi, math.pi, 200))
    q = np.column_stack([t1.ravel(), t2.ravel(), np.full(t1.size, scenario.goal[2])])
    table.section("potential on a 200 x 200 (theta1, theta2) grid at fixed d3 (seed_obstacles)")
    fields_ = {cp: make_field(scenario.goal, scenario.obstacles, control_points=cp) for cp in ("origins", "links")}
    contenders = {cp: (lambda f=f: f.potential(q)) for cp, f in fields_.items()}
    try:
        from scara_course.views.maps import cspace_grid

        contenders["map"] = lambda: cspace_grid(scenario, n=200)
    except ImportError:
        pass
    medians, _ = interleaved(contenders, max(repeats, 5))
    table.add("fields: Field.potential, origins", ms(medians["origins"]), "", "< 10 ms", medians["origins"] < 0.010)
    table.add('fields: Field.potential, control_points="links" (information)', ms(medians["links"]))
    if "map" in medians:
        table.add("maps.cspace_grid (checks, grid, potential; information)", ms(medians["map"]))


def explorer(table: Table, repeats: int, numba: bool):
    table.section("obstacle explorer: replan and redraw after one slider change (seed_obstacles)")
    try:
        import matplotlib

        matplotlib.use("Agg")
        from scara_course.views.widgets import obstacle_explorer
    except ImportError as exc:
        table.add("replan and redraw", f"n/a ({exc})")
        return
    app = obstacle_explorer()
    slider = app.obstacle_sliders[0][0]
    values = [slider.value + d for d in (0.01, -0.01, 0.02, -0.02, 0.0)] * max(1, repeats)

    def run(label, target):
        spent, planning = [], []
        for v in values:
            seconds, _ = timed(lambda v=v: setattr(slider, "value", v))
            spent.append(seconds)
            planning.append(app.plan.elapsed)
        median = statistics.median(spent)
        spread = f"{ms(min(spent))} to {ms(max(spent))}"
        table.add(
            f"replan and redraw, {label} (planning alone: {ms(statistics.median(planning))} wall; "
            f"{len(spent)} updates, {spread})",
            ms(median),
            "",
            "<= 60 ms" if target else "",
            median <= 0.060 if target else None,
        )

    if numba:
        run("numba", True)
    available = _fast.available
    _fast.available = lambda: False  # what a machine without the fast extra sees
    try:
        run("pure Python", False)
    finally:
        _fast.available = available


def main() -> int:
    global clock
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=3, help="interleaved repeats of each timing (default 3)")
    parser.add_argument("--problems", type=int, default=1000, help="problems in the plan_many batch (default 1000)")
    parser.add_argument("--quick", action="store_true", help="one repeat, 200 problems")
    parser.add_argument("--clock", choices=sorted(CLOCKS), default="cpu", help="CPU seconds (default) or wall-clock")
    parser.add_argument("--output", type=pathlib.Path, default=ROOT / "benchmarks" / "RESULTS.md")
    args = parser.parse_args()
    if args.quick:
        args.repeats, args.problems = 1, 200
    clock = CLOCKS[args.clock]
    global LIMIT_NUMBA
    numba = _fast.available()
    if numba:
        _fast.kernel()  # compile (or load) before anything is timed
        LIMIT_NUMBA = limit_plan_numba()
        if LIMIT_NUMBA is not None:
            LIMIT_NUMBA((0.0, 0.1, 0.0), (0.1, 0.2, 0.0), [(0.5, 0.5, 0.1)], 0.2, max_iters=2)  # compile

    table = Table()
    began = time.perf_counter()
    # first, while the process holds little: the other sections keep large results alive, whose
    # scanning by the garbage collector would be counted against every explorer update
    explorer(table, args.repeats, numba)
    single = single_plans(table, args.repeats, numba)
    origins, _, fresh = single["seed_obstacles (origins)"]
    first_calls(table, args.repeats, origins, fresh, numba)
    batches(table, args.problems, args.repeats, numba)
    potentials(table, args.repeats)

    info = machine()
    text = "\n".join(
        [
            "## Performance",
            "",
            "To measure it yourself, from a clone of the repository:",
            "",
            "```bash",
            "pip install -e '.[fast]'          # numba for the compiled loop (optional: without it those rows say n/a)",
            "python benchmarks/bench_plan.py   # a few minutes; --quick for a one-repeat run",
            "```",
            "",
            f"Measured by `python benchmarks/bench_plan.py{' ' + ' '.join(sys.argv[1:]) if sys.argv[1:] else ''}` "
            f"({args.repeats} interleaved repeat{'s' if args.repeats != 1 else ''}, medians of "
            f"{'CPU' if args.clock == 'cpu' else 'wall-clock'} time) on {time.strftime('%Y-%m-%d')}, "
            f"in {time.perf_counter() - began:.0f} s:",
            "",
            table.markdown(),
            "",
            "Machine: " + "; ".join(f"{k} {v}" for k, v in info.items()) + ".",
            "",
            "The numpy baseline is the plain per-step numpy implementation of the same maths in "
            "`benchmarks/bench_plan.py` (DH transforms multiplied each step, geometric Jacobians, `np.linalg.norm`); "
            "it takes the same number of steps as plan(). The leaner numpy variant with the report's closed-form "
            "origins and Jacobians is listed for information. plan() runs the descent loop of "
            "`scara_course/planning/_descent.py` in pure Python, or the same source compiled by numba "
            "(the `fast` extra); "
            "both give identical paths (tested). CPU time is used because it is what a shared machine does not "
            "inflate; `--clock wall` measures wall-clock time instead.",
            "",
        ]
    )
    print(text)
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(text, encoding="utf-8")
    print(f"written to {args.output}")
    return 1 if table.failures else 0


if __name__ == "__main__":
    sys.exit(main())
