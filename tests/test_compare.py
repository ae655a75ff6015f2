"""Head to head: the scenarios, the rows, the registry and ``scara-course compare``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from scara_course import GoalInfluenceWarning, InputValueError, seed_obstacles, seed_trap
from scara_course.cli import main
from scara_course.planning import compare as comparison
from scara_course.planning._paths import body_clearance

pytest.importorskip("ompl", reason="the plan extra (OMPL) is not installed")


@pytest.fixture(scope="module")
def result():
    return comparison.compare(3)


def test_the_scenarios_are_the_report_the_trap_then_seeded_placements():
    found = comparison.scenarios(6, seed=0)
    report = seed_obstacles()
    np.testing.assert_array_equal(found[0].obstacles, report.obstacles)
    np.testing.assert_array_equal(found[1].start, seed_trap().start)
    np.testing.assert_array_equal(found[1].obstacles, seed_trap().obstacles)
    for scenario in found[2:]:
        moved = np.flatnonzero(np.any(scenario.obstacles != report.obstacles, axis=1))
        assert len(moved) == 1  # one obstacle moved, at its own height, inside the square
        np.testing.assert_array_equal(scenario.obstacles[moved, 2], report.obstacles[moved, 2])
        assert np.all(np.abs(scenario.obstacles[moved, :2]) <= 1.0)
        assert body_clearance(scenario.arm, np.array([scenario.start, scenario.goal]), scenario.obstacles).min() >= 0.05
    again = comparison.scenarios(6, seed=0)
    assert all(np.array_equal(a.obstacles, b.obstacles) for a, b in zip(found, again, strict=True))
    other = comparison.scenarios(6, seed=1)
    assert not np.array_equal(other[2].obstacles, found[2].obstacles)


def test_rows_summarise_the_runs(result):
    assert [row["planner"] for row in result.rows] == list(comparison.PLANNERS)
    for row in result.rows:
        runs = [r for r in result.runs if r["planner"] == row["planner"]]
        assert row["runs"] == len(runs) == result.n == 3
        won = [r for r in runs if r["status"] == "converged"]
        assert row["success_rate"] == len(won) / len(runs)
        if won:
            assert row["min_body_clearance"] == min(r["min_body_clearance"] for r in won)


def test_the_trap_stops_the_field_and_not_the_planners_that_search(result):
    trap = {r["planner"]: r["status"] for r in result.runs if r["scenario"] == "trap"}
    assert trap["potential field, origins"] == "local_minimum"
    assert trap["wavefront"] == "converged" and trap["OMPL RRT-Connect"] == "converged"
    rows = {row["planner"]: row for row in result.rows}
    assert rows["wavefront"]["success_rate"] == 1.0 and rows["wavefront"]["min_body_clearance"] >= 0.05
    # the report's finding, in the table: origins alone let the quill pass 4 mm from b2
    assert rows["potential field, origins"]["min_body_clearance"] < 0.005


def test_the_goal_aware_row_reaches_a_goal_inside_an_influence_and_not_the_trap(result):
    report = seed_obstacles()
    moved = report.obstacles.copy()
    moved[2] = (-0.55, 0.37, 0.0)  # b3 near the goal: O3 is 0.168 m from it there, rho0 = 0.2
    gnron = report.replace(obstacles=moved, name="b3 near the goal")
    goal_aware = comparison.PLANNERS["potential field, origins + goal-aware"]
    with pytest.warns(GoalInfluenceWarning):
        classic = comparison.PLANNERS["potential field, origins"](gnron, 0, 0.05)
    aware = goal_aware(gnron, 0, 0.05)
    assert classic.status == "goal_in_influence"
    assert aware.converged and aware.field.repulsion == "goal-aware" and aware.settings["control_points"] == "origins"
    trap = {r["planner"]: r["status"] for r in result.runs if r["scenario"] == "trap"}
    assert trap["potential field, origins + goal-aware"] == "local_minimum"  # a goal-aware field has minima too


def test_the_table_has_a_line_per_planner(result):
    lines = result.table().splitlines()
    assert len(lines) == 2 + len(comparison.PLANNERS)
    assert "wavefront" in lines[-2] and "100.0 %" in lines[-2]


def test_a_registered_planner_joins_the_comparison(monkeypatch):
    from scara_course.planning.navigation import wavefront

    monkeypatch.setattr(comparison, "PLANNERS", {})
    comparison.register(
        "coarse wavefront", lambda s, seed, c: wavefront(s.start, s.goal, s.obstacles, clearance=c, cells=(48, 48, 4))
    )
    rows = comparison.compare(2).rows
    assert [row["planner"] for row in rows] == ["coarse wavefront"]


def test_unknown_planners_are_named():
    with pytest.raises(InputValueError, match="planners"):
        comparison.compare(2, planners=["A*"])


def test_cli_json_prints_one_row_per_planner(capsys, monkeypatch):
    fast = {name: comparison.PLANNERS[name] for name in ("potential field, origins", "potential field, links")}
    monkeypatch.setattr(comparison, "PLANNERS", fast)
    assert main(["compare", "--n", "2", "--json", "--quiet"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [row["planner"] for row in rows] == list(fast)
    # the report's scenario converges and the trap does not: one in two
    assert [row["success_rate"] for row in rows] == [0.5, 0.5]


def test_cli_refuses_n_zero(capsys):
    assert main(["compare", "--n", "0"]) == 2
    assert "--n" in capsys.readouterr().err


def test_cli_compare_has_help(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["compare", "--help"])
    assert exit_.value.code == 0
    assert "usage: scara-course compare" in capsys.readouterr().out
