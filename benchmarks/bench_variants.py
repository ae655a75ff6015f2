#!/usr/bin/env python
"""Cloned variants or a runtime flag? The compiled descent loop both ways, in one process.

The package compiles the goal-aware loop apart from the classic one: the same code with the
global ``_descent.GOAL_AWARE`` set, which numba folds as a constant (``_fast``'s docstring).
The alternative is one kernel that reads the choice at run time. This script builds that
alternative from the package's own source (``if GOAL_AWARE:`` becomes ``if goal_aware:``, the
flag passed at the end of ``gains``), compiles both with numba in this process, checks that
they give the same paths bit for bit, and times each on the same problems, interleaved
round-robin (folded, flag, folded, flag, ...), CPU seconds of this process, medians.

Run from the repository root (after ``pip install -e '.[fast]'``)::

    python benchmarks/bench_variants.py            # about a minute (two compiles, then timings)
    python benchmarks/bench_variants.py --repeats 5
"""

from __future__ import annotations

import argparse
import inspect
import pathlib
import platform
import statistics
import sys
import time
import types

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from scara_course import _descent, _fast, seed_obstacles  # noqa: E402
from scara_course.fields import make_field  # noqa: E402
from scara_course.settings import DescentSettings  # noqa: E402

GNRON = [(0.898, 0.397, 0.248), (0.58, 0.8, 0.2), (-0.55, 0.37, 0.0)]  # notebook 10's goal in an influence


def flag_kernel():
    """descend_many compiled once, the repulsion chosen by a flag read at run time."""
    source = inspect.getsource(_descent.descend)
    if source.count("if GOAL_AWARE:") != 2 or "links, goal_power = gains" not in source:
        raise SystemExit("descend no longer reads GOAL_AWARE as this script expects: update flag_kernel()")
    source = source.replace("if GOAL_AWARE:", "if goal_aware:").replace(
        "links, goal_power = gains", "links, goal_power, goal_aware = gains"
    )
    namespace = dict(vars(_descent))
    exec(compile(source, _descent.__file__, "exec"), namespace)  # the package's own source, edited above
    root = types.FunctionType(_descent.descend_many.__code__, namespace, "descend_many")
    many, _ = _fast._build(_fast._import_numba(), _fast._tree(root, {}), "flag", False)
    return many


def cases():
    s = seed_obstacles()
    return {
        "classic, origins (the report)": (s.start, make_field(s.goal, s.obstacles), 40_000, False),
        "classic, links": (s.start, make_field(s.goal, s.obstacles, control_points="links"), 70_000, False),
        "goal-aware, origins (GNRON)": (s.start, make_field(s.goal, GNRON, repulsion="goal-aware"), 40_000, True),
        "goal-aware, links (GNRON)": (
            s.start,
            make_field(s.goal, GNRON, repulsion="goal-aware", control_points="links"),
            40_000,
            True,
        ),
    }


def call(many, start, field_, max_iters, goal_aware, flag):
    """(CPU seconds, steps, code, path) of one kernel call on one problem."""
    settings = DescentSettings(alpha=1e-4, max_iters=max_iters)
    inputs = _descent.kernel_inputs([field_], settings, True)
    if flag:
        inputs = inputs._replace(gains=(*inputs.gains, goal_aware))
    paths = np.zeros((1, 3 * (max_iters + 1)))
    paths[0, :3] = start
    ks, codes = np.zeros(1, np.int64), np.zeros(1, np.int64)
    began = time.process_time()
    many(np.zeros(1, np.int64), ks, codes, paths, *inputs)
    elapsed = time.process_time() - began
    return elapsed, int(ks[0]), int(codes[0]), paths[0, : 3 * (int(ks[0]) + 1)].copy()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=15)
    args = parser.parse_args()
    if not _fast.available():
        raise SystemExit(f"numba is needed: {_fast.unavailable_reason()}")
    folded = {goal_aware: _fast.kernel(goal_aware) for goal_aware in (False, True)}
    flag = flag_kernel()
    print(
        f"numba A/B, {platform.processor() or platform.machine()}, Python {platform.python_version()}, "
        f"numba {_fast._import_numba().__version__}; CPU ms per plan, medians of {args.repeats}, interleaved\n"
    )
    print("| problem | steps | cloned (constant) | runtime flag | flag / cloned |")
    print("|---|---:|---:|---:|---:|")
    for name, (start, field_, max_iters, goal_aware) in cases().items():
        a = call(folded[goal_aware], start, field_, max_iters, goal_aware, False)
        b = call(flag, start, field_, max_iters, goal_aware, True)
        if a[1:3] != b[1:3] or not np.array_equal(a[3], b[3]):
            raise SystemExit(f"{name}: the two kernels disagree, the comparison is void")
        times = {"folded": [], "flag": []}
        for _ in range(args.repeats):
            times["folded"].append(call(folded[goal_aware], start, field_, max_iters, goal_aware, False)[0])
            times["flag"].append(call(flag, start, field_, max_iters, goal_aware, True)[0])
        med = {k: statistics.median(v) for k, v in times.items()}
        print(
            f"| {name} | {a[1]:,} | {med['folded'] * 1e3:.2f} | {med['flag'] * 1e3:.2f} | "
            f"{med['flag'] / med['folded']:.2f} |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
