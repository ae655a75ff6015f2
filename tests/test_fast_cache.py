"""numba's on-disk cache keeps the classic and the goal-aware kernels apart across processes.

Both kernels are clones of one function; a process that loads the classic kernel from the cache and
then the goal-aware one must run the goal-aware descent, as the pure-Python backend does. (Before the
inner ``descend`` carried the variant in its name, the second library resolved it to the classic
one's, and goal-aware plans in a fresh process ended ``local_minimum`` where they converge.)
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

pytest.importorskip("numba", reason="numba is not installed: pip install -e '.[fast]'")

#: Plans the report's scenario with b3 moved next to the goal (notebook 10's GNRON case):
#: classic repulsion first, then goal-aware, each with the given backend; prints status and steps.
SCRIPT = """
import json, sys, warnings
warnings.simplefilter("ignore")
import numpy as np
import scara_course as sc

report = sc.seed_obstacles()
goal_tool = report.arm.end_effector(report.goal)
moved = np.array(report.obstacles, dtype=float)
moved[2] = goal_tool + np.array([0.0, 0.12, 0.0])   # b3 0.12 m from the goal's tool point: inside rho0
scene = report.replace(obstacles=moved)
backend = sys.argv[1]
out = [(p.status, p.iterations) for p in (scene.plan(backend=backend),
                                          scene.plan(repulsion="goal-aware", backend=backend))]
print(json.dumps(out))
"""


def run(backend, cache_dir):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache_dir))
    done = subprocess.run([sys.executable, "-c", SCRIPT, backend], capture_output=True, text=True, env=env,
                          timeout=600, check=True)
    return [tuple(x) for x in json.loads(done.stdout.strip().splitlines()[-1])]


@pytest.mark.timeout(900)
def test_the_goal_aware_kernel_loaded_from_the_cache_is_the_goal_aware_one(tmp_path):
    python = run("python", tmp_path)
    assert python[1][0] == "converged" and python[0][0] != "converged"   # the scene tells the two apart
    compiled = run("numba", tmp_path)   # compiles both and fills the cache
    loaded = run("numba", tmp_path)     # loads both from the cache, the classic one first
    assert compiled == python
    assert loaded == python
