"""The contract every planner beyond the potential field keeps (issue 15, item 4), checked independently.

Not a test module: ``test_navigation``, ``test_sampling`` and ``test_compare`` import it.
"""

from __future__ import annotations

import numpy as np

from scara_course.arm.kinematics import joint_difference

# not the course's trap (scara_course.seed_trap): an obstacle on the elbow's circle at theta1 = 0, so link 1
# cannot pass it for any theta2 and the only way is round the back, through theta1 = +-pi
WALL = ((-0.8, 0.6, 0.15), (0.8, 0.6, 0.15), [(0.5, 0.0, 0.3)])


def assert_plan_contract(plan, start, goal, clearance: float, max_step: float = 0.02) -> None:
    """Dense, from start to goal, within the limits, and clear of every obstacle by ``clearance`` at every row."""
    path = plan.path
    assert plan.status == "converged" and plan.converged
    assert path.ndim == 2 and path.shape[1] == 3 and len(path) >= 2
    np.testing.assert_array_equal(path[0], np.asarray(start, dtype=float))
    np.testing.assert_allclose(joint_difference(path[-1], goal), 0.0, atol=1e-12)
    steps = np.abs(joint_difference(path[1:], path[:-1]))
    assert steps.max() <= max_step, f"a step of {steps.max():.4f} in some joint"
    assert np.all(plan.arm.within_limits(path))
    # the planner module's own distance code (Plan.clearance), not the code that built the path
    assert plan.min_body_clearance >= clearance, f"body clearance {plan.min_body_clearance:.4f} < {clearance}"
