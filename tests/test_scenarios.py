"""Scenarios: the report's two, JSON round trips, bad files, atomic writes, Scenario.plan."""

from __future__ import annotations

import json
import math
import os
import pathlib
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from scara_course import Scara, Scenario, ScenarioError, plan, seed_free, seed_obstacles
from scara_course.planning.scenarios import REPORT_GOAL, REPORT_START

TABLE_3_START = [0.0, 0.0873, 0.01]
TABLE_3_GOAL = [math.pi / 2, 2 * math.pi / 3, 0.3]
TABLE_4 = [[0.898, 0.397, 0.248], [0.58, 0.8, 0.2], [-0.58, 0.4, 0.0]]


# --- the report's scenarios ----------------------------------------------------------------------
@pytest.mark.parametrize("make", [seed_free, seed_obstacles])
def test_report_scenarios_are_tables_2_to_4(make):
    scenario = make()
    assert (scenario.arm.a1, scenario.arm.a2, scenario.arm.d1) == (0.5, 0.5, 0.3)  # Table 2
    np.testing.assert_array_equal(scenario.start, TABLE_3_START)  # Table 3
    np.testing.assert_array_equal(scenario.goal, TABLE_3_GOAL)
    assert scenario.zeta == (3.0, 2.5)  # zeta2 = 3, zeta3 = 2.5 (§4.1)
    assert scenario.alpha == 1e-4
    assert scenario.eps is None  # 2 alpha
    assert scenario.control_points == "origins"
    assert scenario.escape is False


def test_seed_free_has_no_obstacles_and_seed_obstacles_table_4():
    assert seed_free().obstacles.shape == (0, 3)
    scenario = seed_obstacles()
    np.testing.assert_array_equal(scenario.obstacles, TABLE_4)
    assert scenario.eta == (0.5, 0.5)  # §4.2
    assert scenario.rho0 == 0.2


# --- JSON round trips ------------------------------------------------------------------------------
@pytest.mark.parametrize("make", [seed_free, seed_obstacles])
def test_report_scenarios_round_trip(make, tmp_path):
    scenario = make()
    text = scenario.to_json()
    assert json.loads(text)["name"] == scenario.name
    scenario.to_json(tmp_path / "s.json")
    for source in (text, tmp_path / "s.json", str(tmp_path / "s.json")):
        again = Scenario.from_json(source)
        assert again.to_dict() == scenario.to_dict()
        assert again.to_json() == text
    assert (tmp_path / "s.json").read_text(encoding="utf-8") == text


def _scenarios():
    finite = dict(allow_nan=False, allow_infinity=False)
    positive = st.floats(0.05, 2.0, **finite)

    @st.composite
    def build(draw):
        d1 = draw(st.floats(0.1, 0.6))
        limits = draw(st.one_of(st.none(), st.tuples(st.floats(-3.0, -0.5), st.floats(0.5, 3.0))))
        arm = Scara(a1=draw(positive), a2=draw(positive), d1=d1, theta1_limits=limits)
        low, high = arm.limits[0]
        angle = st.floats(max(low, -2 * math.pi), min(high, 2 * math.pi))
        configuration = st.tuples(angle, st.floats(-2 * math.pi, 2 * math.pi), st.floats(0.0, d1))
        m = draw(st.integers(0, 5))
        obstacles = draw(st.lists(st.tuples(*[st.floats(-2, 2, **finite)] * 3), min_size=m, max_size=m))
        alpha = draw(st.floats(1e-6, 0.1))
        return Scenario(
            start=draw(configuration),
            goal=draw(configuration),
            obstacles=obstacles or (),
            arm=arm,
            name=draw(st.text(max_size=12)),
            description=draw(st.text(max_size=30)),
            zeta=draw(st.tuples(st.floats(0, 10), st.floats(0, 10))),
            eta=draw(st.tuples(st.floats(0, 10), st.floats(0, 10))),
            rho0=draw(st.one_of(positive, st.lists(positive, min_size=m, max_size=m).map(tuple))),
            alpha=alpha,
            eps=draw(st.one_of(st.none(), st.floats(alpha, 1.0))),
            max_iters=draw(st.integers(1, 10**6)),
            control_points=draw(st.sampled_from(["origins", "links"])),
            escape=draw(st.booleans()),
            seed=draw(st.integers(0, 2**32)),
            switch_distance=draw(st.one_of(st.none(), positive)),
            eta_body=draw(st.floats(0, 10)),
        )

    return build()


@settings(max_examples=120, deadline=None)
@given(_scenarios())
def test_json_round_trip_is_exact(scenario):
    text = scenario.to_json()
    again = Scenario.from_json(text)
    assert again.to_json() == text
    assert again.to_dict() == scenario.to_dict()
    for key in ("start", "goal", "obstacles"):
        np.testing.assert_array_equal(getattr(again, key), getattr(scenario, key))
    assert again.arm == scenario.arm
    assert again.plan_keywords() == scenario.plan_keywords()


# --- bad files: the message names the key, nothing is written ---------------------------------------
def _report_dict():
    return json.loads(seed_obstacles().to_json())


def _with(**changes):
    data = _report_dict()
    data.update(changes)
    return json.dumps(data)


def _without(key):
    data = _report_dict()
    del data[key]
    return json.dumps(data)


BAD_FILES = {
    "not JSON": ("{not json", "not valid JSON"),
    "truncated": (_report_dict().__repr__()[:40], "not valid JSON"),
    "a list": ("[1, 2, 3]", "JSON object"),
    "missing start": (_without("start"), "'start'"),
    "missing goal": (_without("goal"), "'goal'"),
    "missing obstacles": (_without("obstacles"), "'obstacles'"),
    "unknown key": (_with(speed=3), "'speed'"),
    "alpha a string": (_with(alpha="fast"), "'alpha'"),
    "alpha a boolean": (_with(alpha=True), "'alpha'"),
    "max_iters a float": (_with(max_iters=10.5), "'max_iters'"),
    "escape a number": (_with(escape=1), "'escape'"),
    "zeta too short": (_with(zeta=[1.0]), "'zeta'"),
    "eta with a string": (_with(eta=[0.5, "x"]), "'eta'"),
    "start with a string": (_with(start=[0, "a", 0.1]), "'start'"),
    "goal a string": (_with(goal="home"), "'goal'"),
    "goal beyond the stroke": (_with(goal=[0.0, 1.0, 0.5]), "'goal'"),
    "obstacles not N x 3": (_with(obstacles=[[0.5, 0.5]]), "'obstacles'"),
    "obstacles ragged": (_with(obstacles=[[0.5, 0.5, 0.1], [0.2]]), "'obstacles'"),
    "obstacle NaN": (_with(obstacles=[[0.5, float("nan"), 0.1]]), "'obstacles'"),
    "rho0 per obstacle, wrong count": (_with(rho0=[0.2, 0.2]), "'rho0'"),
    "rho0 zero": (_with(rho0=0), "'rho0'"),
    "eps below alpha": (_with(eps=1e-5), "'eps'"),
    "control_points unknown": (_with(control_points="everywhere"), "'control_points'"),
    "name a number": (_with(name=3), "'name'"),
    "arm not an object": (_with(arm=[0.5, 0.5, 0.3]), "'arm'"),
    "arm unknown key": (_with(arm={"a1": 0.5, "a3": 0.2}), "a3"),
    "arm length a string": (_with(arm={"a1": "long"}), "arm.a1"),
    "arm negative length": (_with(arm={"a1": -0.5}), "'arm'"),
    "arm limits not a pair": (_with(arm={"d3_limits": [0.0]}), "arm.d3_limits"),
}


@pytest.mark.parametrize("case", BAD_FILES)
def test_bad_scenario_text_names_the_key(case):
    text, fragment = BAD_FILES[case]
    with pytest.raises(ScenarioError) as info:
        Scenario.from_json(text)
    assert fragment in str(info.value)
    assert isinstance(info.value, ValueError)


@pytest.mark.parametrize("case", ["not JSON", "missing start", "unknown key", "obstacles not N x 3"])
def test_bad_scenario_file_names_the_key_and_nothing_is_written(case, tmp_path):
    text, fragment = BAD_FILES[case]
    path = tmp_path / "broken.json"
    path.write_text(text, encoding="utf-8")
    before = sorted(os.listdir(tmp_path))
    with pytest.raises(ScenarioError, match=fragment.replace("'", "'")):
        Scenario.from_json(path)
    assert sorted(os.listdir(tmp_path)) == before
    assert path.read_text(encoding="utf-8") == text


def test_missing_file_and_other_sources(tmp_path):
    with pytest.raises(ScenarioError, match="does not exist"):
        Scenario.from_json(tmp_path / "nowhere.json")
    with pytest.raises(ScenarioError, match="does not exist"):
        Scenario.from_json(str(tmp_path / "nowhere.json"))
    with pytest.raises(ScenarioError, match="JSON text or a path"):
        Scenario.from_json(42)
    with pytest.raises(ScenarioError, match="cannot be read"):
        Scenario.from_json(tmp_path)  # a folder


# --- atomic writes --------------------------------------------------------------------------------------
def _leftovers(folder: pathlib.Path, keep: str):
    return sorted(name for name in os.listdir(folder) if name != keep)


def test_to_json_writes_a_new_file_and_returns_the_text(tmp_path):
    path = tmp_path / "new.json"
    text = seed_free().to_json(path)
    assert path.read_text(encoding="utf-8") == text == seed_free().to_json()
    assert _leftovers(tmp_path, "new.json") == []


def test_to_json_replaces_an_existing_file(tmp_path):
    path = tmp_path / "scenario.json"
    seed_free().to_json(path)
    seed_obstacles().to_json(path)
    assert Scenario.from_json(path).name == "seed-obstacles"
    assert _leftovers(tmp_path, "scenario.json") == []


@pytest.mark.parametrize("failing", ["replace", "fsync"])
def test_to_json_failure_leaves_the_old_file_intact_and_no_temp_file(tmp_path, monkeypatch, failing):
    path = tmp_path / "scenario.json"
    old = seed_free().to_json(path)

    def broken(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(os, failing, broken)
    with pytest.raises(OSError, match="disk full"):
        seed_obstacles().to_json(path)
    monkeypatch.undo()
    assert path.read_text(encoding="utf-8") == old
    assert _leftovers(tmp_path, "scenario.json") == []


def test_to_json_goes_through_a_temporary_file_in_the_same_folder(tmp_path, monkeypatch):
    path = tmp_path / "scenario.json"
    seed_free().to_json(path)
    seen = []
    real_replace = os.replace

    def spy(src, dst):
        # at the moment of the rename the target still holds the old, complete scenario
        seen.append((pathlib.Path(src).parent, Scenario.from_json(dst).name, pathlib.Path(src).read_text()))
        real_replace(src, dst)

    monkeypatch.setattr(os, "replace", spy)
    text = seed_obstacles().to_json(path)
    ((folder, old_name, new_text),) = seen
    assert folder == tmp_path
    assert old_name == "seed-free"
    assert new_text == text


# --- Scenario.plan and replace ---------------------------------------------------------------------------
def test_scenario_plan_equals_plan_with_its_settings():
    scenario = seed_obstacles()
    direct = plan(scenario.start, scenario.goal, scenario.obstacles, max_iters=300)
    np.testing.assert_array_equal(scenario.plan(max_iters=300).path, direct.path)


def test_scenario_plan_overrides():
    scenario = seed_obstacles()
    result = scenario.plan(max_iters=50, control_points="links", alpha=1e-3)
    assert result.iterations == 50
    assert result.settings["control_points"] == "links"
    assert result.settings["alpha"] == 1e-3 and result.settings["eps"] == 2e-3
    arm = Scara(theta1_limits=(-0.5, 2.0))
    assert scenario.plan(arm=arm, max_iters=5).arm == arm
    assert len(scenario.plan(obstacles=(), max_iters=5).obstacles) == 0
    np.testing.assert_array_equal(scenario.plan(start=scenario.goal).path, [scenario.goal])
    assert scenario.max_iters == 200_000  # the scenario itself is unchanged


def test_replace_validates_again():
    scenario = seed_obstacles()
    moved = scenario.replace(obstacles=[[0.1, 0.9, 0.1]])
    assert moved.obstacles.shape == (1, 3)
    with pytest.raises(ValueError, match="obstacles"):
        scenario.replace(obstacles=[[0.1, 0.9]])


# --- found in review -------------------------------------------------------------------------------
def test_a_single_number_gain_is_used_for_both_origins():
    base = seed_obstacles()
    assert base.replace(eta=1.0).eta == (1.0, 1.0)
    loaded = Scenario.from_json(json.dumps({**base.to_dict(), "zeta": 3}))
    assert loaded.zeta == (3.0, 3.0)


def test_numpy_typed_settings_are_stored_as_plain_values_and_saved():
    s = seed_obstacles().replace(rho0=np.float32(0.25), max_iters=np.int64(100), escape=np.bool_(True))
    again = Scenario.from_json(s.to_json())
    assert (again.rho0, again.max_iters, again.escape) == (float(np.float32(0.25)), 100, True)
    assert type(s.max_iters) is int and type(s.escape) is bool


def test_escape_and_stuck_settings_round_trip_and_reach_the_planner():
    s = seed_obstacles().replace(walk_size=0.05, walk_steps=50, max_escapes=3, stuck_window=300, contact=0.002)
    again = Scenario.from_json(s.to_json())
    assert (again.walk_size, again.walk_steps, again.max_escapes, again.stuck_window, again.contact) == (
        0.05,
        50,
        3,
        300,
        0.002,
    )
    result = again.plan(max_iters=10)
    assert result.settings["walk_size"] == 0.05 and result.settings["stuck_window"] == 300


def test_arm_none_means_the_report_arm():
    assert Scenario(start=REPORT_START, goal=REPORT_GOAL, arm=None).arm == Scara()


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("", "not valid JSON"),
        ("null", "must be a JSON object"),
        ("5", "must be a JSON object"),
        ('"hello"', "must be a JSON object"),
        ("[" * 100_000, "nested too deeply"),
        (
            '{"start": [0, 0.1, 0.01], "goal": [1, 1, 0.2], "obstacles": [], "arm": {"d3_limits": ["a", 0.3]}}',
            "'arm.d3_limits'",
        ),
    ],
)
def test_odd_json_texts_get_a_scenario_error(text, words):
    with pytest.raises(ScenarioError, match=re.escape(words)):
        Scenario.from_json(text)
