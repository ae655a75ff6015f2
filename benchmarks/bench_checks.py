"""What the answer guard costs: per library call inside a check, per check, and nothing outside.

    python benchmarks/bench_checks.py

Ratios are measured side by side in one run (median of interleaved repeats, CPU time).
"""

from __future__ import annotations

import statistics
import sys
import time

import numpy as np

import scara_course as sc
from scara_course import checks
from scara_course.course import _guard
from scara_course.course.checks import _harness, _refusals

sys.path.insert(0, "tests")
import reference_answers as ref

ARM = sc.Scara()
Q = np.array([0.4, 1.1, 0.1])
REPEATS = 7


def cpu(func, number: int) -> float:
    start = time.process_time()
    for _ in range(number):
        func()
    return (time.process_time() - start) / number


def interleaved(named: dict, number: int) -> dict:
    samples = {name: [] for name in named}
    for _ in range(REPEATS):
        for name, func in named.items():
            samples[name].append(cpu(func, number))
    return {name: statistics.median(values) for name, values in samples.items()}


def main() -> None:
    question = _refusals._QUESTIONS["torque"]  # origins is allowed there: the call runs, under the hook

    def origins_under_the_hook():
        _guard.call_answer(question, lambda: [ARM.origins(Q) for _ in range(100)])

    def origins_plain():
        _guard._invoke(lambda: [ARM.origins(Q) for _ in range(100)], (), {})

    calls = interleaved({"plain": origins_plain, "hook": origins_under_the_hook}, 20)
    print("| measurement | median | ratio |\n|---|---:|---:|")
    print(f"| Scara.origins, outside a check | {calls['plain'] / 100 * 1e6:.2f} us | |")
    print(
        f"| Scara.origins, inside an answer (the hook installed) | {calls['hook'] / 100 * 1e6:.2f} us "
        f"| {calls['hook'] / calls['plain']:.2f} |"
    )

    obstacles = sc.seed_obstacles().obstacles
    guarded = _guard.call_answer

    def unguarded(question, func, *args, **kwargs):
        return func(*args, **kwargs)

    def timed(check):
        def with_guard():
            check()

        def without_guard():
            _guard.call_answer = unguarded
            try:
                check()
            finally:
                _guard.call_answer = guarded

        return with_guard, without_guard

    subjects = {
        "check_torque (seed obstacles)": lambda: checks.check_torque(ref.torque, obstacles=obstacles),
        "check_forward_kinematics": lambda: checks.check_forward_kinematics(ref.forward_kinematics),
        "check_descent_step": lambda: checks.check_descent_step(ref.descent_step),
    }
    with _harness._quietly():
        for name, check in subjects.items():
            with_guard, without_guard = timed(check)
            run = interleaved({"with": with_guard, "without": without_guard}, 3)
            print(
                f"| {name}, a hand-written answer, guard on | {run['with'] * 1e3:.1f} ms "
                f"| {run['with'] / run['without']:.2f} of guard off ({run['without'] * 1e3:.1f} ms) |"
            )

    scene = sc.seed_obstacles()
    plans = interleaved({"plan": lambda: scene.plan(backend="python")}, 1)
    print(f"| seed_obstacles().plan(), pure Python (no hook exists outside a check) | {plans['plan'] * 1e3:.0f} ms | |")
    assert sys.getprofile() is None


if __name__ == "__main__":
    main()
