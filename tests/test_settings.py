"""Settings have one home: every entry point takes its defaults and checks from scara_course.planning.settings."""

from __future__ import annotations

import inspect
import warnings

import matplotlib
import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import scara_course as sc
from scara_course.errors import CollisionError, InputTypeError, InputValueError
from scara_course.planning import batch, fields, planner
from scara_course.planning.settings import DESCENT_KEYS, GAIN_KEYS, SCENARIO_KEYS, DescentSettings, Gains

matplotlib.use("Agg")

TRAP = dict(
    start=(-0.8, 0.6, 0.15),
    goal=(0.8, 0.6, 0.15),
    obstacles=[(0.5, 0.0, 0.3)],
    alpha=1e-3,
    escape=True,
    max_escapes=3,
    walk_steps=37,
    stuck_window=150,
    seed=4,
    name="trap",
)


def _explorer(scenario):
    from scara_course.views.widgets import obstacle_explorer

    return obstacle_explorer(scenario)


def _same_plan(a, b):
    assert a.status == b.status
    assert a.escapes == b.escapes and a.escape_rows == b.escape_rows
    np.testing.assert_array_equal(a.path, b.path)


def test_the_explorer_on_the_trap_shows_exactly_what_the_scenario_plans():
    scenario = sc.Scenario(**TRAP)
    expected = scenario.plan()
    # the trap: escape on, a stuck test of 150 steps, three walks of 37 steps allowed
    assert expected.status == "local_minimum" and expected.escapes == 3
    app = _explorer(scenario)
    _same_plan(app.plan, expected)
    assert f"{expected.iterations:,} steps" in app.status.value and "3 random walks" in app.status.value


def test_the_explorer_keeps_every_setting_a_control_does_not_own():
    scenario = sc.Scenario(
        **TRAP,
        contact=2e-3,
        walk_size=0.03,
        stuck_progress=0.2,
        eta_body=0.7,
        eta=(0.4, 0.6),
        rho0=0.25,
        switch_distance=0.4,
    )
    app = _explorer(scenario)
    keywords = app.planner_keywords()
    for key in SCENARIO_KEYS:
        assert keywords[key] == getattr(scenario, key), key
    app.zeta2.value = 4.0  # a control changes its own setting and nothing else
    keywords = app.planner_keywords()
    assert keywords["zeta"] == (4.0, scenario.zeta[1])
    assert all(keywords[k] == getattr(scenario, k) for k in SCENARIO_KEYS if k != "zeta")


_coordinate = st.floats(-0.9, 0.9, allow_nan=False)
_obstacle = st.tuples(_coordinate, _coordinate, st.floats(0.0, 0.3))


@st.composite
def scenarios(draw):
    count = draw(st.integers(0, 3))
    obstacles = [draw(_obstacle) for _ in range(count)]
    per_obstacle = count and draw(st.booleans())
    rho0 = tuple(draw(st.floats(0.05, 0.3)) for _ in range(count)) if per_obstacle else draw(st.floats(0.05, 0.3))
    alpha = draw(st.sampled_from([1e-3, 2e-3, 4e-3]))
    angle = st.floats(-3.0, 3.0)
    return sc.Scenario(
        start=(draw(angle), draw(angle), draw(st.floats(0.0, 0.3))),
        goal=(draw(angle), draw(angle), draw(st.floats(0.0, 0.3))),
        obstacles=obstacles,
        rho0=rho0,
        alpha=alpha,
        eps=draw(st.one_of(st.none(), st.floats(1.0, 5.0).map(lambda r: r * alpha))),
        zeta=(draw(st.floats(0.5, 5.0)), draw(st.floats(0.5, 5.0))),
        eta=(draw(st.floats(0.1, 1.0)), draw(st.floats(0.1, 1.0))),
        eta_body=draw(st.floats(0.1, 1.0)),
        switch_distance=draw(st.one_of(st.none(), st.floats(0.1, 1.0))),
        control_points=draw(st.sampled_from(["origins", "links"])),
        max_iters=draw(st.integers(1, 3000)),
        escape=draw(st.booleans()),
        seed=draw(st.integers(0, 20)),
        max_escapes=draw(st.integers(0, 3)),
        walk_steps=draw(st.integers(1, 60)),
        walk_size=draw(st.floats(0.005, 0.05)),
        stuck_window=draw(st.integers(20, 300)),
        stuck_progress=draw(st.floats(0.0, 0.5)),
        contact=draw(st.floats(0.0, 0.01)),
        repulsion=draw(st.sampled_from(["classic", "goal-aware"])),
        goal_power=draw(st.floats(1.5, 3.0)),
    )


@given(scenarios())
# ten drawn scenarios (each builds an explorer and plans twice): 25 took over 2 minutes on a loaded CI machine
@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
def test_for_any_scenario_the_explorers_first_plan_is_scenario_plan(scenario):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            expected = scenario.plan()
        except CollisionError:
            assume(False)
    app = _explorer(scenario)
    assert app.error is None
    _same_plan(app.plan, expected)
    app.figure.clear()


def test_every_entry_point_reads_its_keywords_and_defaults_from_the_settings():
    defaults = {**Gains().keywords(), **DescentSettings().keywords()}
    for entry, expected in (
        (planner.plan, defaults),
        (sc.Scenario, {k: defaults[k] for k in SCENARIO_KEYS}),
        (fields.make_field, Gains().keywords()),
        (fields.potential, Gains().keywords()),
        (fields.torque, Gains().keywords()),
    ):
        parameters = inspect.signature(entry).parameters
        assert {k: parameters[k].default for k in expected} == expected, entry.__name__
        assert all(parameters[k].kind is inspect.Parameter.KEYWORD_ONLY for k in expected), entry.__name__
        assert inspect.getdoc(entry).count("\nzeta : ") == 1 and "{settings}" not in inspect.getdoc(entry)
    parameters = inspect.signature(batch.plan_many).parameters
    assert {k: parameters[k].default for k in defaults if k != "rho0"} == {
        k: v for k, v in defaults.items() if k != "rho0"
    }
    assert parameters["rho0"].default is None  # per problem, or the gains' own
    scenario = sc.Scenario(start=(0, 0, 0), goal=(1, 1, 0.1))
    assert scenario.plan_keywords() == {k: v for k, v in defaults.items() if k != "backend"}


def test_plan_many_takes_rho0_from_its_gains_unless_given():
    start, goal, obstacles = (0.0, 0.0873, 0.01), (1.5, 2.0, 0.3), [(0.9, 0.4, 0.25)]
    one = batch.plan_many([start], [goal], [obstacles], gains=Gains(rho0=0.3), max_iters=5)[0]
    assert one.field.rho0.tolist() == [0.3]
    other = batch.plan_many([start], [goal], [obstacles], gains=Gains(rho0=0.3), rho0=0.25, max_iters=5)[0]
    assert other.field.rho0.tolist() == [0.25]


@pytest.mark.parametrize(
    "entry",
    [
        lambda **k: sc.plan((0, 0, 0), (1, 1, 0.1), **k),
        lambda **k: sc.plan_many([(0, 0, 0)], [(1, 1, 0.1)], **k),
        lambda **k: sc.Scenario((0, 0, 0), (1, 1, 0.1), **k),
        lambda **k: fields.torque((0, 0, 0), (1, 1, 0.1), **k),
    ],
)
def test_a_keyword_that_is_no_setting_is_refused_by_name(entry):
    with pytest.raises(InputTypeError, match="'alhpa'"):
        entry(alhpa=1e-3)
    with pytest.raises(InputTypeError, match="gains must be a Gains"):
        entry(gains={"zeta": 1.0})


def test_objects_and_keywords_combine_and_a_keyword_wins():
    descent = DescentSettings(alpha=1e-3, max_iters=50)
    a = sc.plan((0, 0, 0), (1, 1, 0.1), descent=descent, max_iters=20)
    assert a.iterations == 20 and a.settings["alpha"] == 1e-3
    scenario = sc.Scenario((0, 0, 0), (1, 1, 0.1), gains=Gains(zeta=2.0), alpha=1e-3)
    assert scenario.gains.zeta == (2.0, 2.0) and scenario.descent.alpha == 1e-3 and scenario.zeta == (2.0, 2.0)
    assert scenario.replace(zeta=1.0).gains.zeta == (1.0, 1.0) and scenario.replace(zeta=1.0).alpha == 1e-3


def test_the_settings_are_the_report_defaults():
    # section 4 of the report: zeta = (3, 2.5), eta = 0.5, rho0 = 0.2, alpha = 1e-4, eps = 2 alpha
    assert Gains().zeta == (3.0, 2.5) and Gains().eta == (0.5, 0.5) and Gains().rho0 == 0.2
    assert DescentSettings().alpha == 1e-4 and DescentSettings().tolerance == 2e-4


@pytest.mark.parametrize(
    ("cls", "key", "value", "error"),
    [
        (Gains, "zeta", (1.0, -1.0), InputValueError),
        (Gains, "eta", "big", InputTypeError),
        (Gains, "rho0", 0.0, InputValueError),
        (Gains, "rho0", [[0.1, 0.2]], InputValueError),
        (Gains, "rho0", [0.1, [0.2, 0.3]], InputValueError),
        (Gains, "control_points", "body", InputValueError),
        (Gains, "switch_distance", -1.0, InputValueError),
        (DescentSettings, "alpha", 0.0, InputValueError),
        (DescentSettings, "eps", 1e-5, InputValueError),
        (DescentSettings, "max_iters", 2.5, InputTypeError),
        (DescentSettings, "escape", "yes", InputTypeError),
        (DescentSettings, "stuck_progress", 2.0, InputValueError),
        (DescentSettings, "backend", "gpu", InputValueError),
    ],
)
def test_a_bad_setting_is_refused_by_name(cls, key, value, error):
    with pytest.raises(error, match=key):
        cls(**{key: value})
    with pytest.raises(error, match=key):  # and the same way by replace
        cls().replace(**{key: value})


def test_settings_are_frozen_and_keyword_names_are_plans():
    with pytest.raises(AttributeError):
        Gains().zeta = (1.0, 1.0)
    assert set(GAIN_KEYS) | set(DESCENT_KEYS) == set(inspect.signature(planner.plan).parameters) - {
        "start",
        "goal",
        "obstacles",
        "arm",
        "gains",
        "descent",
    }
