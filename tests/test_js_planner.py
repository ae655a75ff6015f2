"""The planner in JavaScript (``views/static/planner.mjs``) agrees with the Python one (issue 26).

One Node process plans a seeded set of scenarios (JSON in, JSON out) that Python plans too:
the report's two, origins and links, classic and goal-aware repulsion, obstacles in and out
of influence, traps, goals inside an obstacle's influence, joint limits, wrapped angles, the
conic well. Every scenario must end with the same status; the step counts must be equal, or
within 1 where the two languages' ``sin``/``cos`` differ in the last bit, and the report's
31,111 and 34,793 exactly; the paths must stay close. The printed kinematics
(``kinematics.mjs``) must be current and equal Python's generated ones; bad inputs must
throw (``tests/js/planner.test.mjs``, run with ``node --test``).

Python plans with ``backend="auto"``: the numba loop where it is installed (the same loop,
compiled; bit-identical to the Python one, see test_fast.py), else the Python loop.
"""

from __future__ import annotations

import base64
import json
import math
import shutil
import subprocess
import warnings
from pathlib import Path

import numpy as np
import pytest

from scara_course import Scara, plan
from scara_course.arm import _codegen_js
from scara_course.arm import _generated as gen
from scara_course.arm.geometry import body_distances
from scara_course.planning.scenarios import REPORT_GOAL, REPORT_OBSTACLES, REPORT_START
from scara_course.planning.settings import DescentSettings, Gains

NODE = shutil.which("node")
HERE = Path(__file__).parent
pytestmark = pytest.mark.skipif(NODE is None, reason="Node is not installed (Debian: apt-get install nodejs)")

# the trap of test_planner: the stretched arm raises its quill beside an obstacle in its plane of symmetry
TRAP = dict(start=[0.0, 0.0, 0.3], goal=[0.0, 0.0, 0.0], obstacles=[[1.03, 0.0, 0.15]], rho0=0.1)
CONTACT = DescentSettings().contact
# How far the two languages' paths may drift apart, in joint space. Last-bit differences of sin and
# cos stay at the rounding level along most paths (the report's two: 0 and 2e-15 rad) but grow where
# the descent is unstable: in a stuck plan's oscillation, or sliding past an obstacle, to at most
# about one step (measured over the set: 0.74 alpha, in a local minimum).
DRIFT_TOLERANCE = 1.0  # in steps of alpha
REPORT_DRIFT_TOLERANCE = 1e-12  # rad, for the report's two plans


def _o3(goal):
    return Scara().origins(np.asarray(goal, dtype=float))[3]


def designed_scenarios() -> list[dict]:
    """Scenarios chosen for what they exercise, as plan() options of planner.mjs."""
    report = dict(start=list(REPORT_START), goal=list(REPORT_GOAL))
    obstacles = [list(b) for b in REPORT_OBSTACLES]
    out = [dict(report, name="report-free"), dict(report, obstacles=obstacles, name="report-obstacles")]
    for control_points in ("origins", "links"):
        for repulsion in ("classic", "goal-aware"):
            if (control_points, repulsion) != ("origins", "classic"):
                out.append(
                    dict(
                        report,
                        obstacles=obstacles,
                        controlPoints=control_points,
                        repulsion=repulsion,
                        name=f"report-{control_points}-{repulsion}",
                    )
                )
            out.append(
                dict(TRAP, controlPoints=control_points, repulsion=repulsion, name=f"trap-{control_points}-{repulsion}")
            )
    # an obstacle 0.1 m from O3 at the goal: inside its influence (classic: the goal is no minimum)
    under_o3 = (_o3([0.5, 0.5, 0.0]) - np.array([0.0, 0.0, 0.15])).tolist()
    near_goal = (_o3(REPORT_GOAL) + np.array([0.1, 0.0, 0.0])).tolist()
    for control_points in ("origins", "links"):
        for repulsion in ("classic", "goal-aware"):
            out.append(
                dict(
                    report,
                    obstacles=[near_goal],
                    controlPoints=control_points,
                    repulsion=repulsion,
                    alpha=4e-4,
                    name=f"goal-in-influence-{control_points}-{repulsion}",
                )
            )
    out += [
        # far from every path: the obstacles never act (the neighbour list stays empty)
        dict(report, obstacles=[[-0.9, -0.9, 0.1], [0.0, -1.2, 0.2]], alpha=4e-4, name="out-of-influence"),
        dict(report, obstacles=obstacles, maxIters=5000, name="max-iterations"),
        dict(report, obstacles=obstacles, rho0=[0.15, 0.2, 0.25], alpha=4e-4, name="rho0-per-obstacle"),
        dict(report, obstacles=obstacles, switchDistance=0.1, alpha=4e-4, name="conic-well"),
        dict(report, obstacles=obstacles, zeta=[0.0, 3.0, 2.5], eta=[1.0, 0.3, 0.7], alpha=4e-4, name="gains-o1-o2-o3"),
        dict(
            report,
            obstacles=obstacles,
            zeta=2.0,
            eta=0.8,
            etaBody=0.3,
            goalPower=3.0,
            controlPoints="links",
            repulsion="goal-aware",
            alpha=4e-4,
            name="scalar-gains",
        ),
        dict(report, obstacles=obstacles, alpha=1e-3, eps=5e-3, stuckWindow=50, stuckProgress=0.3, name="coarse-steps"),
        # across theta1 = +-pi: the goal test wraps the angles
        dict(start=[3.0, 0.5, 0.1], goal=[-3.0, 0.4, 0.2], alpha=2e-4, name="wrap"),
        dict(
            start=[-3.1, -0.5, 0.0],
            goal=[3.1, -0.7, 0.25],
            obstacles=[[-1.0, 0.0, 0.1]],
            controlPoints="links",
            alpha=2e-4,
            name="wrap-links",
        ),
        # joint limits: the short way is beyond theta1's limit (projected steps, clipped angles)
        dict(
            start=[3.0, 0.5, 0.1],
            goal=[-3.0, 0.4, 0.2],
            alpha=5e-4,
            maxIters=30_000,
            arm=dict(theta1Limits=[-math.pi, math.pi], theta2Limits=[-2.5, 2.5]),
            name="limits-theta1",
        ),
        dict(
            start=[0.2, 2.3, 0.0],
            goal=[1.2, -2.2, 0.3],
            alpha=5e-4,
            maxIters=30_000,
            obstacles=[[0.1, 0.7, 0.1]],
            arm=dict(theta2Limits=[-2.4, 2.4], d3Limits=[0.0, 0.3]),
            name="limits-theta2",
        ),
        # an obstacle under O3's way lifts the quill against its top stop: the push into it is dropped
        dict(start=[0.0, 0.5, 0.0], goal=[1.0, 0.5, 0.0], obstacles=[under_o3], alpha=5e-4, name="quill-at-its-stop"),
        dict(
            start=[0.0, 0.5, 0.05],
            goal=[1.0, 0.5, 0.2],
            obstacles=[under_o3],
            alpha=5e-4,
            arm=dict(d3Limits=[0.05, 0.2]),
            name="quill-limits",
        ),
        # the goal on theta1's limit: the steps that overshoot it are projected back
        dict(
            start=[0.0, 0.5, 0.1],
            goal=[1.5, 0.5, 0.1],
            alpha=5e-4,
            arm=dict(theta1Limits=[-0.2, 1.5]),
            name="goal-on-a-limit",
        ),
        dict(
            start=[0.0, 1.0, 0.05],
            goal=[1.0, 0.5, 0.05],
            alpha=5e-4,
            arm=dict(a1=0.4, a2=0.35, d1=0.25),
            obstacles=[[0.3, 0.45, 0.05]],
            controlPoints="links",
            name="other-arm",
        ),
    ]
    return out


def random_scenarios(count: int, seed: int = 0) -> list[dict]:
    """Seeded random problems: start, goal, 0-3 obstacles, gains, control points, repulsion and limits drawn."""
    rng = np.random.default_rng(seed)
    arm = Scara()
    out = []
    while len(out) < count:
        # one in three on an arm whose angles stop at +-2.6 rad: the short way across +-pi is then barred
        limited = rng.uniform() < 1 / 3
        reach = 2.5 if limited else math.pi
        start, goal = (
            [rng.uniform(-reach, reach), rng.uniform(-reach, reach), rng.uniform(0.0, 0.3)] for _ in range(2)
        )
        m = int(rng.integers(0, 4))
        radius, angle = rng.uniform(0.25, 1.0, m), rng.uniform(-math.pi, math.pi, m)
        obstacles = np.column_stack([radius * np.cos(angle), radius * np.sin(angle), rng.uniform(0.0, 0.3, m)])
        rho0 = rng.uniform(0.08, 0.25, m).tolist() if m else 0.2
        options = dict(
            start=start,
            goal=goal,
            obstacles=obstacles.tolist(),
            rho0=rho0,
            alpha=5e-4,
            maxIters=12_000,
            controlPoints=str(rng.choice(["origins", "links"])),
            repulsion=str(rng.choice(["classic", "goal-aware"])),
            zeta=rng.uniform(1.5, 4.0, 2).tolist(),
            eta=rng.uniform(0.2, 1.0, 2).tolist(),
            etaBody=float(rng.uniform(0.2, 1.0)),
            goalPower=float(rng.uniform(1.5, 3.0)),
            name=f"random-{len(out)}",
        )
        if limited:
            options["arm"] = dict(theta1Limits=[-2.6, 2.6], theta2Limits=[-2.6, 2.6])
        if m and body_distances(arm.body_points(np.array([start, goal])), obstacles).min() <= CONTACT:
            continue  # a start or goal in collision is refused by both planners: draw again
        out.append(options)
    return out


KEYS = {
    "maxIters": "max_iters",
    "controlPoints": "control_points",
    "switchDistance": "switch_distance",
    "etaBody": "eta_body",
    "goalPower": "goal_power",
    "stuckWindow": "stuck_window",
    "stuckProgress": "stuck_progress",
}


def python_plan(options: dict, **override):
    """Python's plan() of a planner.mjs scenario (camelCase options translated)."""
    kwargs = {KEYS.get(k, k): v for k, v in options.items() if k not in ("name", "start", "goal", "obstacles", "arm")}
    for key in ("zeta", "eta"):  # [O1, O2, O3]: O1 never moves, Python's Gains has O2 and O3
        if isinstance(kwargs.get(key), list) and len(kwargs[key]) == 3:
            kwargs[key] = kwargs[key][1:]
    arm = options.get("arm")
    if arm is not None:
        arm = Scara(
            **{
                {"theta1Limits": "theta1_limits", "theta2Limits": "theta2_limits", "d3Limits": "d3_limits"}.get(k, k): v
                for k, v in arm.items()
            }
        )
    kwargs.update(override)
    return plan(options["start"], options["goal"], options.get("obstacles", ()), arm=arm, **kwargs)


def run_node(script: Path, payload: dict) -> dict:
    done = subprocess.run(
        [NODE, str(script)], input=json.dumps(payload), capture_output=True, text=True, timeout=300, check=False
    )
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


@pytest.fixture(scope="module")
def scenarios():
    return designed_scenarios() + random_scenarios(34)


@pytest.fixture(scope="module")
def kinematics_inputs():
    rng = np.random.default_rng(1)
    n = 400
    q = np.column_stack([rng.uniform(-7, 7, n), rng.uniform(-7, 7, n), rng.uniform(0, 0.3, n)])
    trig = np.column_stack([np.cos(q[:, 0]), np.sin(q[:, 0]), np.cos(q[:, 0] + q[:, 1]), np.sin(q[:, 0] + q[:, 1])])
    offsets = np.column_stack(
        [rng.uniform(-0.3, 0.3, (n, 6)), rng.uniform(0.1, 2, n), rng.uniform(0.1, 0.4, n), rng.uniform(1.1, 4, n)]
    )
    return dict(q=q, s=rng.uniform(0, 1, n), trig=trig, forces=rng.normal(size=(n, 6)), offsets=offsets)


@pytest.fixture(scope="module")
def node_output(scenarios, kinematics_inputs):
    payload = {
        "scenarios": [{k: v for k, v in s.items() if k != "name"} for s in scenarios],
        "kinematics": {k: np.asarray(v).tolist() for k, v in kinematics_inputs.items()},
    }
    return run_node(HERE / "js" / "agreement.mjs", payload)


@pytest.fixture(scope="module")
def pairs(scenarios, node_output):
    """(scenario, Python plan, Node's result with its path as an (K + 1, 3) array) for every scenario."""
    out = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # GoalInfluenceWarning, on purpose in some scenarios
        for options, js in zip(scenarios, node_output["plans"], strict=True):
            js = dict(js, path=np.frombuffer(base64.b64decode(js["path"]), dtype=np.float64).reshape(-1, 3))
            out.append((options, python_plan(options), js))
    return out


def test_the_set_has_50_scenarios_and_every_status(pairs):
    assert len(pairs) >= 50
    statuses = {py.status for _, py, _ in pairs}
    assert statuses == {"converged", "local_minimum", "goal_in_influence", "max_iterations"}
    assert {o.get("controlPoints", "origins") for o, _, _ in pairs} == {"origins", "links"}
    assert {o.get("repulsion", "classic") for o, _, _ in pairs} == {"classic", "goal-aware"}


def test_the_report_scenarios_take_31111_and_34793_steps_in_javascript(pairs):
    by_name = {o["name"]: js for o, _, js in pairs}
    assert (by_name["report-free"]["status"], by_name["report-free"]["iterations"]) == ("converged", 31_111)
    assert (by_name["report-obstacles"]["status"], by_name["report-obstacles"]["iterations"]) == ("converged", 34_793)


def test_every_scenario_ends_with_the_same_status_and_step_count(pairs):
    disagree = [
        (o["name"], py.status, js["status"], py.iterations, js["iterations"])
        for o, py, js in pairs
        if py.status != js["status"] or abs(py.iterations - js["iterations"]) > 1
    ]
    assert not disagree, disagree


def test_the_paths_stay_close(pairs):
    drift = {}
    for options, py, js in pairs:
        rows = min(len(py.path), len(js["path"]))
        assert np.array_equal(js["path"][0], py.path[0])  # the start, bit for bit
        drift[options["name"]] = float(np.abs(js["path"][:rows] - py.path[:rows]).max()) / py.settings["alpha"]
    worst = max(drift, key=drift.get)
    assert drift[worst] < DRIFT_TOLERANCE, (worst, drift[worst])
    alpha = DescentSettings().alpha
    assert drift["report-free"] * alpha < REPORT_DRIFT_TOLERANCE
    assert drift["report-obstacles"] * alpha < REPORT_DRIFT_TOLERANCE


def test_the_javascript_paths_keep_to_the_joint_limits(pairs):
    """The projection after each step: every row of every path within the arm's limits (no tolerance)."""
    reached = 0
    for options, py, js in pairs:
        limits = py.arm.limits
        assert np.all((js["path"] >= limits[:, 0]) & (js["path"] <= limits[:, 1])), options["name"]
        reached += bool(np.isin(js["path"], limits[:2].ravel()).any())  # rows on an angle's limit
    assert reached >= 2  # the set does press angles against their limits


def test_goal_in_influence_is_detected_alike(pairs):
    for options, py, js in pairs:
        assert len(js["goalInInfluence"]) == len(py.goal_in_influence), options["name"]


def test_clearance_is_the_body_distance_along_the_path(pairs):
    """clearance() of Node's path equals numpy's body distances along that path (each row, 4 segments).

    On the paths of up to 10,000 rows (numpy measures every row: the long ones would cost seconds).
    """
    checked = 0
    for options, py, js in pairs:
        if options.get("obstacles") and len(js["path"]) <= 10_000:
            checked += 1
            body = py.arm.body_points(js["path"])  # (K + 1, 5, 3)
            expected = body_distances(body, np.asarray(options["obstacles"])).min(axis=(0, 1))
            np.testing.assert_allclose(js["clearance"], expected, rtol=0, atol=1e-12, err_msg=options["name"])
    assert checked >= 30


def test_the_report_plans_clearance_equals_pythons(pairs):
    by_name = {o["name"]: (py, js) for o, py, js in pairs}
    py, js = by_name["report-obstacles"]
    np.testing.assert_allclose(js["clearance"], py.clearance["body"], rtol=0, atol=1e-12)
    assert js["clearance"][1] < 0.004  # the quill passes 3.8 mm from b2 (the report's erratum)


def test_defaults_equal_pythons(node_output):
    defaults, gains, settings = node_output["defaults"], Gains(), DescentSettings()
    assert tuple(defaults["zeta"]) == gains.zeta and tuple(defaults["eta"]) == gains.eta
    assert defaults["rho0"] == gains.rho0 and defaults["etaBody"] == gains.eta_body
    assert defaults["controlPoints"] == gains.control_points and defaults["repulsion"] == gains.repulsion
    assert defaults["switchDistance"] == gains.switch_distance and defaults["goalPower"] == gains.goal_power
    assert defaults["alpha"] == settings.alpha and defaults["eps"] == settings.eps
    assert defaults["maxIters"] == settings.max_iters and defaults["contact"] == settings.contact
    assert defaults["stuckWindow"] == settings.stuck_window and defaults["stuckProgress"] == settings.stuck_progress
    arm = Scara()
    assert (node_output["arm"]["a1"], node_output["arm"]["a2"], node_output["arm"]["d1"]) == arm.params


# -- the printed kinematics -------------------------------------------------------------------
def test_committed_kinematics_module_is_a_fresh_print():
    assert _codegen_js.TARGET.read_text(encoding="utf-8") == _codegen_js.render(), (
        "kinematics.mjs is stale: run python -m scara_course.arm._codegen_js"
    )


def _python_kinematics(inputs) -> dict[str, np.ndarray]:
    q, s, trig, f, off = (np.asarray(inputs[k]) for k in ("q", "s", "trig", "forces", "offsets"))
    a = Scara().params
    t1, t2, d3 = q.T
    out = {
        "origins": gen.origins_array(t1, t2, d3, *a).reshape(len(q), -1),
        "body_points": gen.body_points_array(t1, t2, d3, *a).reshape(len(q), -1),
    }
    for j in range(4):
        out[f"jacobian_{j}"] = getattr(gen, f"jacobian_{j}_array")(t1, t2, d3, *a).reshape(len(q), -1)
    for link in gen.SEGMENTS:
        out[f"link_point_jacobian_{link}"] = getattr(gen, f"link_point_jacobian_{link}_array")(
            t1, t2, d3, s, *a
        ).reshape(len(q), -1)
    rows = {
        name: []
        for name in (
            "body_points_scalar",
            "origins_trig_scalar",
            "body_trig_scalar",
            "origins_torque_trig_scalar",
            "link_torque_link1_trig_scalar",
            "link_torque_link2_trig_scalar",
            "link_torque_quill_trig_scalar",
            "goal_aware_force_scalar",
        )
    }
    for i in range(len(q)):
        qi, ti, fi = q[i].tolist(), trig[i].tolist(), f[i].tolist()
        for name in ("body_points_scalar", "origins_trig_scalar", "body_trig_scalar"):
            rows[name].append(getattr(gen, name)(*qi, *a))
        rows["origins_torque_trig_scalar"].append(gen.origins_torque_trig_scalar(*ti, *a, *fi))
        for link in ("link1", "link2", "quill"):
            name = f"link_torque_{link}_trig_scalar"
            rows[name].append(getattr(gen, name)(*ti, float(s[i]), *a, *fi[:3]))
        rows["goal_aware_force_scalar"].append(gen.goal_aware_force_scalar(*off[i].tolist()))
    out.update({name: np.array(r) for name, r in rows.items()})
    return out


# functions with no sin, cos or pow of their own: the same operations in the same order, so the same bits
BIT_IDENTICAL = (
    "origins_torque_trig_scalar",
    "link_torque_link1_trig_scalar",
    "link_torque_link2_trig_scalar",
    "link_torque_quill_trig_scalar",
)


def test_printed_kinematics_equal_pythons(kinematics_inputs, node_output):
    expected = _python_kinematics(kinematics_inputs)
    got = {name: np.array(rows) for name, rows in node_output["kinematics"].items()}
    assert set(got) == set(expected)
    for name, value in expected.items():
        assert got[name].shape == value.shape, name
        if name in BIT_IDENTICAL:
            assert np.array_equal(got[name], value), name
        else:  # Math.sin, Math.cos and Math.pow may round differently from libm in the last bit
            np.testing.assert_allclose(got[name], value, rtol=4e-16, atol=4e-16, err_msg=name)


def test_node_unit_tests_pass():
    """tests/js/planner.test.mjs (node --test): bad inputs throw naming the argument, decimate, clearance."""
    done = subprocess.run(
        [NODE, "--test", str(HERE / "js" / "planner.test.mjs")],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert "# fail 0" in done.stdout and "# pass 0" not in done.stdout
