"""numba's on-disk cache keeps the classic and the goal-aware kernels apart across processes.

Both kernels are clones of one function. When each was compiled first thing in its own process (the
site build runs every notebook in a kernel of its own), their inner ``descend`` got the same symbol
name; a later process that compiled or loaded the classic kernel and then loaded the goal-aware one
from the cache resolved that symbol to the classic one's, and ran classic descent under the
goal-aware name. The inner function now carries the variant in its name; the goal-aware plans must
equal the pure-Python backend's whichever process compiled them.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

pytest.importorskip("numba", reason="numba is not installed: pip install -e '.[fast]'")

#: Plans the report's scenario with b3 moved next to the goal (notebook 10's GNRON case) with the given
#: backend and repulsions, in that order; prints status and steps of each.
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
backend, repulsions = sys.argv[1], sys.argv[2:]
out = [(p.status, p.iterations) for p in (scene.plan(repulsion=r, backend=backend) for r in repulsions)]
print(json.dumps(out))
"""


def run(backend, cache_dir, *repulsions):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache_dir))
    done = subprocess.run([sys.executable, "-c", SCRIPT, backend, *repulsions], capture_output=True, text=True, env=env,
                          timeout=600, check=True)
    return [tuple(x) for x in json.loads(done.stdout.strip().splitlines()[-1])]


@pytest.mark.timeout(900)
def test_the_goal_aware_kernel_loaded_from_the_cache_is_the_goal_aware_one(tmp_path):
    python = run("python", tmp_path, "classic", "goal-aware")
    assert python[1][0] == "converged" and python[0][0] != "converged"   # the scene tells the two apart
    assert run("numba", tmp_path, "goal-aware") == python[1:]            # compiled alone, then cached
    assert run("numba", tmp_path, "classic", "goal-aware") == python     # classic compiled, goal-aware loaded
    assert run("numba", tmp_path, "classic", "goal-aware") == python     # both loaded from the cache
