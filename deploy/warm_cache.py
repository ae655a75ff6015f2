"""Warm numba's on-disk cache of the compiled descent loop at image build time (``postBuild``).

Without it every student's first ``plan(backend="numba")`` compiles the loop (10-11 s each for
four students at once, measured here, against 1.0-1.2 s with the cache on disk). numba keys its
cache by the CPU it compiled for, so the image is warmed twice: for the build machine's CPU and
with ``NUMBA_CPU_NAME=generic``, which Kubernetes nodes of any x86-64 CPU can load
(``deploy/config.yaml`` sets it for the students' servers).

Run: ``python deploy/warm_cache.py`` (exit status 1 when no cache directory is writable).
"""

import os
import subprocess
import sys
import time


def warm() -> int:
    from scara_course import _fast, seed_obstacles

    if not _fast.available():
        print(f"numba is not installed, nothing to warm: {_fast.unavailable_reason()}")
        return 0
    t0 = time.perf_counter()
    plan = seed_obstacles().plan(backend="numba")
    _fast.kernel(goal_aware=True)  # the goal-aware loop is a kernel of its own (notebooks 10 and 11)
    if not _fast.cache_enabled():
        print("numba found no writable cache directory: every student will compile the loop", file=sys.stderr)
        return 1
    cpu = os.environ.get("NUMBA_CPU_NAME", "this machine's CPU")
    print(f"numba cache warmed for {cpu} in {time.perf_counter() - t0:.1f} s ({plan.status}, {plan.iterations} steps)")
    return 0


def main() -> int:
    if "--one" in sys.argv:
        return warm()
    # numba reads NUMBA_CPU_NAME when it is imported: one process per CPU target
    status = 0
    for cpu in (None, "generic"):
        env = dict(os.environ)
        env.pop("NUMBA_CPU_NAME", None)
        if cpu:
            env["NUMBA_CPU_NAME"] = cpu
        status |= subprocess.run([sys.executable, __file__, "--one"], env=env, check=False).returncode
    return status


if __name__ == "__main__":
    sys.exit(main())
