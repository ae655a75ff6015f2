"""The fast paths change no result: the descent loop, its compiled twin, the generated trig
functions and the vectorised potential all equal a plain reference, bit for bit (or to
rounding, for the potential).

Timings are not asserted here; ``benchmarks/bench_plan.py`` measures them.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import textwrap
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from scara_course import InputValueError, Scara, plan, seed_free, seed_obstacles
from scara_course.arm import _generated
from scara_course.arm.geometry import closest_on_segment
from scara_course.planning import _fast
from scara_course.planning.fields import (
    attractive_gain,
    attractive_potential,
    make_field,
    repulsive_energy,
    repulsive_magnitude,
    repulsive_potential,
)

needs_numba = pytest.mark.skipif(not _fast.available(), reason="numba is not installed")
REPORT = {
    "free": (seed_free, {}),
    "obstacles": (seed_obstacles, {}),
    "links": (seed_obstacles, {"control_points": "links"}),
}
REPORT_STEPS = {"free": 31_111, "obstacles": 34_793, "links": 62_103}


# -- a reference: the descent written as plainly as possible ---------------------------------
def _wrap(e):
    # the loop's own wrap, applied only beyond +-pi (wrapping 0.1 would round it)
    return (e + math.pi) % (2 * math.pi) - math.pi if e > math.pi or e < -math.pi else e


def _distance(q, ref):
    """Joint-space distance, angles wrapped (written as the loop writes it: same rounding)."""
    e1, e2, e3 = _wrap(q[0] - ref[0]), _wrap(q[1] - ref[1]), q[2] - ref[2]
    return math.sqrt(e1 * e1 + e2 * e2 + e3 * e3)


def _push(a, b, p):
    """Fraction, distance and offset of segment ab's point nearest p (plain floats)."""
    d = [b[i] - a[i] for i in range(3)]
    dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
    s = 0.0
    if dd > 0.0:
        s = min(1.0, max(0.0, ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1] + (p[2] - a[2]) * d[2]) / dd))
    o = [a[i] + s * d[i] - p[i] for i in range(3)]
    return s, math.sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]), o


def reference_path(
    start,
    goal,
    obstacles=(),
    *,
    arm=None,
    zeta=(3.0, 2.5),
    eta=(0.5, 0.5),
    rho0=0.2,
    alpha=1e-4,
    eps=None,
    max_iters=200_000,
    control_points="origins",
    switch_distance=None,
    eta_body=0.5,
    stuck_window=200,
    stuck_progress=0.1,
):
    """Every obstacle and every test at every step, with the plain generated *_scalar functions."""
    arm = arm or Scara()
    a1, a2, d1 = arm.params
    lims = arm.limits
    eps = 2 * alpha if eps is None else eps
    switch = math.inf if switch_distance is None else switch_distance
    obstacles = np.asarray(obstacles, dtype=float).reshape(-1, 3).tolist()
    radii = np.broadcast_to(np.asarray(rho0, dtype=float), (len(obstacles),)).tolist()
    goal_points = _generated.origins_array(*goal, a1, a2, d1)[2:].tolist()
    q = [float(v) for v in start]
    path = [list(q)]
    while True:
        k = len(path) - 1
        if _distance(q, goal) < eps:
            return np.array(path), "converged"
        if k >= max_iters:
            return np.array(path), "max_iterations"
        if (
            k >= stuck_window
            and k % stuck_window == 0
            and _distance(q, path[k - stuck_window]) < stuck_progress * stuck_window * alpha
        ):
            return np.array(path), "stuck"
        pts = _generated.body_points_scalar(*q, a1, a2, d1)
        top, o2, wrist, o3 = pts[0:3], pts[3:6], pts[6:9], pts[9:12]
        forces = []
        for o, g, z in ((o2, goal_points[0], zeta[0]), (o3, goal_points[1], zeta[1])):
            d = [o[i] - g[i] for i in range(3)]
            gain = attractive_gain(math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), z, switch)
            forces.append([-gain * d[i] for i in range(3)])
        link_tau = [0.0, 0.0, 0.0]
        for b, r0 in zip(obstacles, radii, strict=True):
            for o, f, e in ((o2, forces[0], eta[0]), (o3, forces[1], eta[1])):
                d = [o[i] - b[i] for i in range(3)]
                rho = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
                if 0.0 < rho <= r0:
                    c = repulsive_magnitude(rho, e, r0) / rho
                    for i in range(3):
                        f[i] += c * d[i]
            if control_points == "links":
                for (a, e), torque in (
                    ((top, o2), _generated.link_torque_link1_scalar),
                    ((o2, wrist), _generated.link_torque_link2_scalar),
                    ((wrist, o3), _generated.link_torque_quill_scalar),
                ):
                    s, rho, d = _push(a, e, b)
                    if 0.0 < rho <= r0:
                        c = repulsive_magnitude(rho, eta_body, r0) / rho
                        u = torque(*q, s, a1, a2, d1, c * d[0], c * d[1], c * d[2])
                        link_tau = [link_tau[i] + u[i] for i in range(3)]
        tau = list(_generated.origins_torque_scalar(*q, a1, a2, d1, *forces[0], *forces[1]))
        if control_points == "links":
            tau = [tau[i] + link_tau[i] for i in range(3)]
        # projected gradient: no push into a limit the joint already sits on
        tau = [
            0.0 if (q[i] >= lims[i, 1] and tau[i] > 0) or (q[i] <= lims[i, 0] and tau[i] < 0) else tau[i]
            for i in range(3)
        ]
        norm = math.sqrt(tau[0] * tau[0] + tau[1] * tau[1] + tau[2] * tau[2])
        if norm == 0.0:
            return np.array(path), "stuck"
        step = alpha / norm
        q = [min(lims[i, 1], max(lims[i, 0], q[i] + step * tau[i])) for i in range(3)]
        path.append(list(q))


def _python_plan(scenario, **kwargs):
    return scenario.plan(backend="python", **kwargs)


@pytest.fixture(scope="module")
def report_plans():
    """The report's three plans on the pure-Python loop."""
    return {name: _python_plan(make(), **kw) for name, (make, kw) in REPORT.items()}


@pytest.mark.parametrize("name", list(REPORT))
def test_python_loop_equals_the_plain_reference_on_the_report(name, report_plans):
    make, kwargs = REPORT[name]
    scenario = make()
    expected, status = reference_path(scenario.start, scenario.goal, scenario.obstacles, **kwargs)
    result = report_plans[name]
    assert status == "converged" == result.status
    assert result.iterations == REPORT_STEPS[name]
    np.testing.assert_array_equal(result.path, expected)


def _random_problems(count: int, seed: int):
    """Short, varied problems: obstacles near the arm, limits, per-obstacle rho0, conic wells, links."""
    rng = np.random.default_rng(seed)
    scenario = seed_obstacles()
    problems = []
    while len(problems) < count:
        n = int(rng.integers(0, 5))
        near = scenario.arm.body_points(scenario.start)[rng.integers(1, 5, n)]
        obstacles = near + rng.normal(0.0, 0.15, (n, 3))
        kwargs = {
            "rho0": rng.uniform(0.1, 0.3, n) if n and rng.random() < 0.5 else 0.2,
            "control_points": "links" if rng.random() < 0.5 else "origins",
            "switch_distance": 0.3 if rng.random() < 0.3 else None,
            "max_iters": int(rng.integers(500, 3000)),
            "stuck_window": int(rng.integers(20, 200)),
        }
        if rng.random() < 0.3:
            kwargs["arm"] = Scara(theta1_limits=(-0.1, 0.9), theta2_limits=(0.0, 1.2))
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                plan(
                    scenario.start,
                    scenario.goal,
                    obstacles,
                    max_iters=1,
                    backend="python",
                    **{k: v for k, v in kwargs.items() if k != "max_iters"},
                )
        except (ValueError, TypeError):  # a start or goal in collision, or beyond the limits
            continue
        problems.append((scenario.start, scenario.goal, obstacles, kwargs))
    return problems


MIXED = _random_problems(16, seed=7)


@pytest.mark.parametrize("start, goal, obstacles, kwargs", MIXED)
def test_python_loop_equals_the_plain_reference_on_random_problems(start, goal, obstacles, kwargs):
    expected, status = reference_path(start, goal, obstacles, **kwargs)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = plan(start, goal, obstacles, backend="python", **kwargs)
    np.testing.assert_array_equal(result.path, expected)
    # the reference says "stuck" for both statuses a stalled descent can end with
    assert result.status in {"stuck": ("local_minimum", "goal_in_influence")}.get(status, (status,))


# -- the generated trig variants ---------------------------------------------------------------
angles = st.floats(-10.0, 10.0, allow_nan=False)
values = st.floats(-100.0, 100.0, allow_nan=False)


@given(angles, angles, st.floats(0.0, 0.3), st.floats(0.0, 1.0), st.lists(values, min_size=6, max_size=6))
@settings(max_examples=200, deadline=None)
def test_trig_variants_equal_the_plain_generated_functions_bit_for_bit(t1, t2, d3, s, forces):
    a1, a2, d1 = 0.5, 0.45, 0.3
    *origins, c1, s1, c12, s12 = _generated.origins_trig_scalar(t1, t2, d3, a1, a2, d1)
    body = _generated.body_trig_scalar(t1, t2, d3, a1, a2, d1)
    plain = _generated.body_points_scalar(t1, t2, d3, a1, a2, d1)
    assert body[:12] == plain
    assert tuple(origins) == plain[3:6] + plain[9:12]
    assert (c1, s1, c12, s12) == (math.cos(t1), math.sin(t1), math.cos(t1 + t2), math.sin(t1 + t2)) == body[12:]
    trig = (c1, s1, c12, s12)
    assert _generated.origins_torque_trig_scalar(*trig, a1, a2, d1, *forces) == _generated.origins_torque_scalar(
        t1, t2, d3, a1, a2, d1, *forces
    )
    for link in ("link1", "link2", "quill"):
        given_trig = getattr(_generated, f"link_torque_{link}_trig_scalar")(*trig, s, a1, a2, d1, *forces[:3])
        assert given_trig == getattr(_generated, f"link_torque_{link}_scalar")(t1, t2, d3, s, a1, a2, d1, *forces[:3])


# -- the compiled loop -----------------------------------------------------------------------
@needs_numba
@pytest.mark.parametrize("name", list(REPORT))
def test_numba_loop_gives_the_python_loop_paths(name, report_plans):
    make, kwargs = REPORT[name]
    result = make().plan(backend="numba", **kwargs)
    assert result.backend == "numba" and report_plans[name].backend == "python"
    np.testing.assert_array_equal(result.path, report_plans[name].path)
    assert result.status == report_plans[name].status


@needs_numba
@pytest.mark.parametrize("start, goal, obstacles, kwargs", MIXED)
def test_numba_loop_gives_the_python_loop_paths_on_random_problems(start, goal, obstacles, kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        python = plan(start, goal, obstacles, backend="python", **kwargs)
        compiled = plan(start, goal, obstacles, backend="numba", **kwargs)
    np.testing.assert_array_equal(compiled.path, python.path)
    assert (compiled.status, compiled.escapes) == (python.status, python.escapes)


@needs_numba
def test_numba_escapes_like_python():
    scenario = seed_obstacles().replace(obstacles=[[0.898, 0.397, 0.248], [0.553, 0.226, 0.2], [-0.58, 0.4, 0.0]])
    python = scenario.plan(backend="python", escape=True, max_escapes=3, max_iters=40_000)
    compiled = scenario.plan(backend="numba", escape=True, max_escapes=3, max_iters=40_000)
    assert python.escapes == 3
    assert compiled.escape_rows == python.escape_rows
    np.testing.assert_array_equal(compiled.path, python.path)


@needs_numba
def test_auto_backend_uses_numba_when_available():
    assert seed_free().plan(max_iters=10).backend == "numba"
    assert seed_free().plan(max_iters=10, backend="python").backend == "python"


def _run_python(code: str, env=None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)],
        capture_output=True,
        text=True,
        env={**os.environ, **(env or {})},
        timeout=300,
        check=False,
    )


def test_the_package_works_without_numba():
    # sys.modules["numba"] = None makes every "import numba" fail, as on a machine without it
    out = _run_python("""
        import sys
        sys.modules["numba"] = None
        import scara_course
        from scara_course import InputValueError, seed_obstacles
        from scara_course.planning import _fast
        assert not _fast.available(), "numba should look absent"
        result = seed_obstacles().plan(max_iters=2000)
        assert result.backend == "python", result.backend
        try:
            seed_obstacles().plan(max_iters=10, backend="numba")
        except InputValueError as exc:
            assert "numba" in str(exc) and "pip install" in str(exc), exc
        else:
            raise AssertionError("backend='numba' without numba did not raise")
        print("ok", result.iterations)
    """)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["ok", "2000"]


@needs_numba
def test_a_second_process_loads_the_compiled_kernel_from_the_cache():
    _fast.kernel()  # compiles now if the cache was stale, and writes it
    assert _fast.cache_enabled()
    out = _run_python("""
        from scara_course.planning import _fast
        kernel = _fast.kernel()
        stats = kernel.stats
        print(sum(stats.cache_hits.values()), sum(stats.cache_misses.values()))
    """)
    assert out.returncode == 0, out.stderr
    hits, misses = map(int, out.stdout.split())
    assert (hits, misses) == (1, 0), "the kernel was compiled again instead of loaded from numba's cache"


@needs_numba
def test_numba_cache_dir_is_respected_and_an_unwritable_cache_falls_back_silently(tmp_path):
    # a small function through the same _jit: cached in NUMBA_CACHE_DIR when it is set ...
    source = tmp_path / "kernels.py"
    source.write_text("def double(x):\n    return 2.0 * x\n")
    out = _run_python(
        f"""
        import sys
        sys.path.insert(0, {str(tmp_path)!r})
        import numba, kernels
        from scara_course.planning import _fast
        double, cached = _fast._jit(numba, kernels.double, True)
        assert double(2.0) == 4.0 and cached
    """,
        env={"NUMBA_CACHE_DIR": str(tmp_path / "cache")},
    )
    assert out.returncode == 0, out.stderr
    assert any(p.suffix == ".nbi" for p in (tmp_path / "cache").rglob("*")), "nothing cached in NUMBA_CACHE_DIR"
    # ... and compiled in memory, without a word, when no cache location is usable
    out = _run_python(
        f"""
        import sys, warnings
        warnings.simplefilter("error")
        sys.path.insert(0, {str(tmp_path)!r})
        import numba, kernels
        from numba.core import caching
        impl = getattr(caching, "CacheImpl", None) or caching._CacheImpl  # renamed in numba 0.59
        impl._locator_classes = []  # as if no directory were writable
        from scara_course.planning import _fast
        double, cached = _fast._jit(numba, kernels.double, True)
        assert double(2.0) == 4.0 and not cached
    """,
        env={"NUMBA_CACHE_DIR": ""},
    )
    assert out.returncode == 0, out.stderr
    assert out.stderr == ""


def test_auto_falls_back_to_python_when_numba_cannot_compile():
    # a numba that imports but fails to compile: "auto" warns and plans in Python, "numba" raises
    out = _run_python("""
        import warnings
        from scara_course.planning import _fast
        from scara_course import seed_obstacles

        def broken(*variant):
            raise RuntimeError("no LLVM today")

        _fast._compiled = broken
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            result = seed_obstacles().plan(max_iters=100)
        assert result.backend == "python", result.backend
        assert any("no LLVM today" in str(w.message) and w.filename == "<string>" for w in caught), caught
        assert not _fast.available() and "no LLVM today" in _fast.unavailable_reason()
        print("ok")
    """)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"


def test_unknown_backend_is_refused():
    with pytest.raises(InputValueError, match="backend"):
        seed_free().plan(backend="cuda")


# -- the vectorised potential --------------------------------------------------------------
def _potential_by_terms(field_, q):
    """The potential summed from the public formula functions, term by term."""
    origins = field_.arm.origins(q)
    total = 0.0
    for k, i in enumerate((2, 3)):
        total = total + attractive_potential(
            origins[..., i, :], field_.goal_origins[k], field_.zeta[k], field_.switch_distance
        )
        total = total + repulsive_potential(origins[..., i, :], field_.obstacles, field_.eta[k], field_.rho0)
    if field_.control_points == "links" and len(field_.obstacles):
        body = field_.arm.body_points(q)
        for j in range(4):
            _, nearest = closest_on_segment(field_.obstacles, body[..., j, None, :], body[..., j + 1, None, :])
            rho = np.maximum(np.linalg.norm(nearest - field_.obstacles, axis=-1), 1e-12)
            total = total + np.where(rho <= field_.rho0, repulsive_energy(rho, field_.eta_body, field_.rho0), 0.0).sum(
                axis=-1
            )
    return total * np.ones(np.shape(q)[:-1])


@pytest.mark.parametrize("control_points", ["origins", "links"])
@pytest.mark.parametrize("switch_distance", [None, 0.3])
def test_field_potential_equals_the_sum_of_its_terms(control_points, switch_distance):
    rng = np.random.default_rng(3)
    scenario = seed_obstacles()
    q = np.column_stack([rng.uniform(-4, 4, (20_000, 2)), rng.uniform(0, 0.3, 20_000)])
    q[:100, 2] = 0.0  # the quill retracted: a segment of length zero
    body = scenario.arm.body_points(q[:50])
    near_body = body[:, 3] + rng.normal(0.0, 0.05, (50, 3))  # obstacles the body passes close to
    beside_column = [[0.1, 0.05, 0.15], [0.0, 0.0, 0.35]]  # the column is the one segment that never moves
    for obstacles in (scenario.obstacles, near_body[:7], np.vstack([near_body[:2], beside_column]), np.zeros((0, 3))):
        field_ = make_field(
            scenario.goal, obstacles, control_points=control_points, switch_distance=switch_distance, rho0=0.3
        )
        expected = _potential_by_terms(field_, q)
        got = field_.potential(q)
        assert got.shape == expected.shape == (len(q),)
        np.testing.assert_allclose(got, expected, rtol=1e-12, atol=0)
        assert field_.potential(q[5]).shape == ()
        assert field_.potential(q[5]) == pytest.approx(expected[5], rel=1e-12)
