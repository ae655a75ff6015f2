"""The obstacle explorer: plain-Python update logic, rejected values, no figure leak."""

import ipywidgets as widgets
import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

import scara_course as sc
from scara_course.views import widgets as explorer_module
from scara_course.views.widgets import ObstacleExplorer, obstacle_explorer

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(autouse=True)
def _no_figure_leak(no_figure_leak):
    """Every test here runs on Agg and closes what it opens (see conftest)."""


@pytest.fixture
def quick():
    """The report's obstacles with alpha = 1e-3: about 3,500 steps a plan."""
    return obstacle_explorer(sc.seed_obstacles().replace(alpha=1e-3), dpi=50)


def classes(widget):
    """Every CSS class in a widget tree."""
    found = set(getattr(widget, "_dom_classes", ()))
    for child in getattr(widget, "children", ()):
        found |= classes(child)
    return found


def sliders(widget):
    if isinstance(widget, (widgets.FloatSlider, widgets.FloatLogSlider)):
        yield widget
    for child in getattr(widget, "children", ()):
        yield from sliders(child)


def test_default_explorer_plans_the_report_scenario():
    app = obstacle_explorer()
    assert isinstance(app, widgets.VBox)
    assert app.plan.iterations == 34_793 and app.plan.converged
    assert "converged" in app.status.value and "34,793 steps" in app.status.value
    assert "min body clearance 0.0038 m" in app.status.value and "planned in" in app.status.value
    assert bytes(app.image.value).startswith(PNG_SIGNATURE)
    np.testing.assert_allclose(app.obstacles, sc.seed_obstacles().obstacles)
    assert app.alpha.value == pytest.approx(1e-4)


def test_css_classes_and_slider_bounds(quick):
    expected = {
        "scara-explorer",
        "scara-status",
        "scara-plot",
        "scara-rho0",
        "scara-eta",
        "scara-zeta2",
        "scara-zeta3",
        "scara-alpha",
        "scara-add",
        "scara-remove",
        "scara-links",
        "scara-escape",
    }
    expected |= {f"scara-obstacle-{i}-{axis}" for i in range(3) for axis in "xyz"}
    assert expected <= classes(quick)
    arm = quick.scenario.arm
    for row in quick.obstacle_sliders:
        x, y, z = row
        for s in (x, y):
            assert s.min == -(arm.a1 + arm.a2) and s.max == arm.a1 + arm.a2
        assert z.min == 0.0 and arm.d1 <= z.max <= 1.5 * arm.d1
    assert isinstance(quick.alpha, widgets.FloatLogSlider)
    assert all(s.continuous_update is False for s in sliders(quick))


def test_setting_a_slider_replans(quick):
    before = quick.plan
    status = quick.status.value
    quick.obstacle_sliders[1][0].value = 0.45  # move b2
    assert quick.plan is not before
    assert quick.plan.obstacles[1, 0] == 0.45
    assert quick.status.value != status
    quick.zeta3.value = 4.0
    assert quick.plan.field.zeta == (quick.zeta2.value, 4.0)
    quick.eta.value = 1.0
    assert quick.plan.field.eta == (1.0, 1.0) and quick.plan.field.eta_body == 1.0
    quick.rho0.value = 0.15
    np.testing.assert_allclose(quick.plan.field.rho0, 0.15)
    quick.alpha.value = 2e-3
    assert quick.plan.settings["alpha"] == pytest.approx(2e-3)


def test_the_3d_panel_leaves_distances_to_the_clearance_panel(quick):
    left, right = quick.figure.axes
    assert not [t for t in left.texts if " mm (" in t.get_text()]
    assert any(line.get_label().startswith("closest approach (step") for line in left.get_lines())
    assert sorted(t.get_text().split(":")[0] for t in right.texts if " mm (" in t.get_text()) == ["b₁", "b₂", "b₃"]
    assert right.get_ylim()[1] <= 3 * quick.rho0.value
    # the 3D panel is the wider one
    assert left.get_position(original=True).width > 1.5 * right.get_position(original=True).width
    assert quick.escape.layout.width == "auto"  # its label is not cut off


def test_toggles_switch_mode_and_escape(quick):
    quick.control_points.value = "links"
    assert quick.plan.settings["control_points"] == "links"
    assert "(control points: links)" in quick.figure.axes[0].get_title()
    quick.escape.value = True
    assert quick.plan.settings["escape"] is True


def test_updates_reuse_one_figure(quick):
    figures_before = len(plt.get_fignums())
    renders = quick.renders
    figure, axes = quick.figure, list(quick.figure.axes)
    rng = np.random.default_rng(0)
    slider = quick.obstacle_sliders[2][1]  # b3's y, far from the arm's start and goal
    for value in rng.uniform(0.3, 0.6, size=3):  # three: the second and third find the first's artists
        slider.value = float(np.round(value, 3))
        assert quick.error is None, quick.error
    assert quick.renders == renders + 3
    assert len(plt.get_fignums()) == figures_before
    assert quick.figure is figure  # the same Figure object throughout
    assert quick.figure.axes == axes  # and the same two axes, cleared, not rebuilt
    left, right = axes
    # nothing piles up: one update's worth of artists, the same count as the first time
    assert len(left.texts) == 4 + len(quick.plan.obstacles)  # O0 = O1, O2, O3, b1..b3 and the colour key
    assert len([t for t in right.texts if " mm (" in t.get_text()]) == len(quick.plan.obstacles)


def test_rejected_values_show_a_message_and_never_raise(quick):
    start_body = quick.scenario.arm.body_points(quick.scenario.start)  # link 1 lies along x at z = d1
    figures_before = len(plt.get_fignums())
    x, y, z = quick.obstacle_sliders[0]
    with quick.hold_updates():
        y.value, z.value = 0.0, float(start_body[1, 2])
    accepted, renders = quick.plan, quick.renders
    rng = np.random.default_rng(1)
    for value in rng.uniform(0.05, 0.45, size=200):  # always on link 1 of the start
        x.value = float(np.round(value, 3))
        assert "rejected" in quick.status.value
        assert "CollisionError" in quick.error and "start" in quick.error
    assert "scara-error" in quick.status._dom_classes
    assert "the last accepted plan" in quick.status.value
    assert quick.plan is accepted and quick.renders == renders  # nothing replaced, nothing redrawn
    assert len(plt.get_fignums()) == figures_before
    x.value = 0.898  # back to a valid place: accepted again
    assert quick.error is None and "scara-ok" in quick.status._dom_classes


def test_an_obstacle_on_the_goal_is_rejected(quick):
    goal_o3 = quick.scenario.arm.end_effector(quick.scenario.goal)
    quick.set_obstacles([goal_o3])
    assert "CollisionError" in quick.error and "goal" in quick.error


def test_add_and_remove_obstacles(quick):
    quick.add_button.click()
    assert len(quick.obstacle_sliders) == 4 and len(quick.plan.obstacles) == 4
    assert "scara-obstacle-3-z" in classes(quick)
    quick.add_obstacle([0.0, -0.5, 0.1])
    np.testing.assert_allclose(quick.plan.obstacles[-1], [0.0, -0.5, 0.1])
    for _ in range(5):
        quick.remove_button.click()
    assert quick.obstacle_sliders == [] and quick.remove_button.disabled
    assert quick.plan.converged and "no obstacles" in quick.status.value
    quick.remove_obstacle()  # nothing left: a no-op, not an error
    assert quick.error is None
    assert not any(c.startswith("scara-obstacle-") for c in classes(quick))


def test_hold_updates_replans_once(quick):
    updates = quick.updates
    with quick.hold_updates():
        quick.zeta2.value = 2.0
        quick.zeta3.value = 2.0
        quick.rho0.value = 0.25
    assert quick.updates == updates + 1
    assert quick.plan.field.zeta == (2.0, 2.0)


def test_an_unexpected_error_goes_to_the_status(quick, monkeypatch):
    def broken(*args, **kwargs):
        raise RuntimeError("the planner broke")

    monkeypatch.setattr(explorer_module, "run_plan", broken)
    quick.zeta2.value = 1.5  # must not raise
    assert "internal error" in quick.status.value and "the planner broke" in quick.status.value


def test_warnings_are_shown_in_the_status():
    goal = sc.seed_obstacles().goal
    near = sc.Scara().end_effector(goal) + np.array([0.05, 0.0, 0.05])
    app = ObstacleExplorer(
        sc.Scenario(start=sc.seed_obstacles().start, goal=goal, obstacles=[near], alpha=1e-3, max_iters=3000), dpi=40
    )
    assert "warning:" in app.status.value and "influence" in app.status.value
    assert "scara-warn" in app.status._dom_classes


def test_explorer_refuses_a_non_scenario():
    with pytest.raises(TypeError, match="scenario"):
        obstacle_explorer({"start": [0, 0, 0]})


def test_a_picture_drawn_in_place_shows_what_a_full_redraw_shows():
    import io

    import PIL.Image

    app = obstacle_explorer()
    slider = app.obstacle_sliders[0][0]
    for step in (0.01, 0.02, -0.01):  # drags: the artists are moved, only what changed is drawn
        slider.value = slider.value + step
    assert app.renders == 4
    moved = np.asarray(PIL.Image.open(io.BytesIO(app.image.value))).astype(float)
    app._handles, app._background_key, app._signatures = None, None, set()  # forget everything: draw afresh
    app._draw(app.plan)
    fresh = np.asarray(PIL.Image.open(io.BytesIO(app.image.value))).astype(float)
    assert moved.shape == fresh.shape
    # the same content; only where a line crosses a still one can the order of the two differ
    assert (np.abs(moved - fresh).max(axis=-1) > 25).mean() < 0.01
