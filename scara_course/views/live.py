"""The live explorer: the browser draws and handles the pointer, the kernel plans and sends numbers.

``live_explorer()`` returns a :class:`LiveExplorer`, an `anywidget <https://anywidget.dev>`_
widget. Its front end (``static/scara-course.js``, bundled with esbuild from ``js/``) draws, on a
2D canvas in perspective, the arm, the obstacles with their :math:`\\rho_0` spheres, the path of :math:`O_3` and
the body's clearance along the path; an obstacle is dragged in the scene itself (on the
horizontal plane at its height; Shift-drag or its handle for the height; arrow keys and
PageUp/PageDown move the selected one), and the sliders and number boxes beside the scene set
exact values.

Who plans: during a drag (and right after each key press or control change) the front end plans
in the browser with ``static/planner.mjs``, the same algorithm as the kernel's planner
(``tests/test_js_planner.py`` holds the two to the same status and step count), and draws the path
in the next frame; a kernel round trip per pointer move would not keep up with a hand. When the
hand lets go (the pointer is released; keys and controls rest for 300 ms) the scene comes here, the
kernel plans it (with the random-walk escape, which only the kernel has) and its numbers replace
the browser's. The status line says which planner drew the frame.

The kernel side sends only numbers, as float64 bytes: the path decimated to at most
:data:`MAX_POINTS` rows (start and end kept) and the body's clearance to each obstacle at those
rows; and in ``result`` the exact minimum clearances of :attr:`scara_course.Plan.clearance`
(``"body"``), the status and the step count (the front end computes the body points it draws).

Everything a test or a notebook asserts is on this side: :attr:`LiveExplorer.plan` is the
:class:`~scara_course.Plan` behind the picture, :attr:`LiveExplorer.verdict` the word the status
line shows. Setting :attr:`LiveExplorer.obstacles` or :meth:`LiveExplorer.set` replans at once,
as a drag does.

Where the front end cannot load (a notebook server without anywidget's extension, say), the
matplotlib explorer :func:`scara_course.views.widgets.obstacle_explorer` draws the same plan as a picture.
"""

from __future__ import annotations

import html
import json
import math
import shutil
import time
import warnings
from pathlib import Path

import anywidget
import numpy as np
import traitlets

from .._validation import validate_obstacles
from ..errors import INPUT_ERRORS, InputTypeError, InputValueError
from ..planning.planner import plan as run_plan
from ..planning.scenarios import Scenario
from ..planning.settings import CONTROL_POINTS, REPULSIONS
from ._front_end import BUNDLE, STATIC, widget_module
from ._scenes import explorer_scenario

__all__ = [
    "CLEARANCE_THRESHOLD",
    "MAX_POINTS",
    "SETTING_KEYS",
    "LiveExplorer",
    "decimate_rows",
    "live_explorer",
    "static_html",
    "write_static_page",
]

#: Most path rows the kernel sends (start and end always among them).
MAX_POINTS = 400

#: A converged plan whose body comes closer than this to an obstacle is shown as touching it (m).
CLEARANCE_THRESHOLD = 0.01

#: The settings the front end's controls set, as :attr:`LiveExplorer.settings` holds them.
SETTING_KEYS = ("zeta2", "zeta3", "eta", "rho0", "alpha", "control_points", "repulsion", "escape")

#: The verdicts of :attr:`LiveExplorer.verdict`.
VERDICTS = ("safe", "touching", "stopped", "rejected")


def decimate_rows(count: int, points: int = MAX_POINTS) -> np.ndarray:
    """Indices of at most ``points`` rows spread evenly over ``count`` rows, first and last included.

    Parameters
    ----------
    count : int
        Rows of the path (iterations + 1), >= 1.
    points : int
        Most rows kept, >= 2.

    Returns
    -------
    ndarray of int, shape (min(count, points),)
        Increasing, starting at 0 and ending at ``count - 1``.
    """
    if count <= points:
        return np.arange(count)
    return np.unique(np.linspace(0, count - 1, points).round().astype(np.int64))


def live_explorer(scenario=None, **kwargs) -> LiveExplorer:
    """The live explorer, ready to display (see the module's docstring).

    Parameters
    ----------
    scenario : Scenario, optional
        Start, goal, obstacles and settings to begin with; default
        :func:`scara_course.seed_obstacles` (the report's three obstacles).
    **kwargs
        Passed to :class:`LiveExplorer` (``threshold``, ``max_points``).

    Returns
    -------
    LiveExplorer
    """
    return LiveExplorer(scenario, **kwargs)


def _settings_of(scenario: Scenario) -> dict:
    rho0 = scenario.rho0
    return {
        "zeta2": float(scenario.zeta[0]),
        "zeta3": float(scenario.zeta[1]),
        "eta": float(scenario.eta[0]),
        "rho0": float(np.min(rho0)) if np.ndim(rho0) else float(rho0),
        "alpha": float(scenario.alpha),
        "control_points": scenario.control_points,
        "repulsion": scenario.repulsion,
        "escape": bool(scenario.escape),
    }


def _number(settings, key) -> float:
    value = settings[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputValueError(f"settings[{key!r}] must be a finite number, got {value!r}")
    return float(value)


class LiveExplorer(anywidget.AnyWidget):
    """The live obstacle explorer (see the module's docstring).

    Parameters
    ----------
    scenario : Scenario, optional
        Default :func:`scara_course.seed_obstacles`.
    threshold : float
        The clearance threshold (m): a converged plan whose body comes closer than this is
        "converged, but touching"; default :data:`CLEARANCE_THRESHOLD`.
    max_points : int
        Most path rows sent to the front end; default :data:`MAX_POINTS`.

    Attributes
    ----------
    plan : Plan or None
        The plan the front end shows (None until the first accepted one).
    rows : ndarray of int
        The path rows sent (``plan.path[rows]`` is what the front end draws).
    error : str or None
        Why the last request was rejected (None after an accepted one).
    updates : int
        Plans made (accepted or not).
    """

    _esm = widget_module("explorer")

    #: what the front end shows and edits: obstacles (M, 3), the controls' settings, and the id of
    #: the front end's request (answered in ``result["request"]``)
    scene = traitlets.Dict().tag(sync=True)
    #: the fixed part: start, goal, the arm's dimensions and joint limits, the threshold
    setup = traitlets.Dict().tag(sync=True)
    #: status, iterations, clearance (M,), escapes, elapsed, error, request answered, counts, kernel_ms (the update)
    result = traitlets.Dict().tag(sync=True)
    #: float64 bytes: decimated path (n, 3), body clearance at those rows (n, M)
    path = traitlets.Bytes(b"").tag(sync=True)
    curve = traitlets.Bytes(b"").tag(sync=True)

    def __init__(self, scenario=None, *, threshold: float = CLEARANCE_THRESHOLD, max_points: int = MAX_POINTS):
        scenario = explorer_scenario(scenario, "the live explorer", "its browser planner, planner.mjs, has no sizes")
        if isinstance(threshold, bool) or not isinstance(threshold, (int, float)) or not threshold >= 0:
            raise InputValueError(f"threshold must be a number >= 0 (metres), got {threshold!r}")
        if isinstance(max_points, bool) or not isinstance(max_points, int) or max_points < 2:
            raise InputValueError(f"max_points must be an integer >= 2, got {max_points!r}")
        self.scenario = scenario
        self.threshold = float(threshold)
        self.max_points = max_points
        self.plan = None
        self.rows = np.zeros(0, dtype=np.int64)
        self.error = None
        self.updates = 0
        arm = scenario.arm
        limits = [list(map(float, lim)) for lim in (arm.theta1_limits, arm.theta2_limits, arm.d3_limits)]
        super().__init__(
            setup={
                "start": scenario.start.tolist(),
                "goal": scenario.goal.tolist(),
                "startBody": arm.body_points(scenario.start).tolist(),
                "goalBody": arm.body_points(scenario.goal).tolist(),
                "arm": {
                    "a1": arm.a1,
                    "a2": arm.a2,
                    "d1": arm.d1,
                    "limits": [[v if math.isfinite(v) else None for v in lim] for lim in limits],
                },
                "threshold": self.threshold,
                "maxPoints": max_points,
                # what planner.mjs needs besides the controls to plan as the kernel does (static site)
                "epsRatio": None if scenario.eps is None else scenario.eps / scenario.alpha,
                "planner": {
                    "maxIters": scenario.max_iters,
                    "switchDistance": scenario.switch_distance,
                    "goalPower": scenario.goal_power,
                    "stuckWindow": scenario.stuck_window,
                    "stuckProgress": scenario.stuck_progress,
                    "contact": scenario.contact,
                },
                "controlPoints": list(CONTROL_POINTS),
                "repulsions": list(REPULSIONS),
            },
            scene={"obstacles": scenario.obstacles.tolist(), "settings": _settings_of(scenario), "request": 0},
        )
        self.observe(self._on_scene, names="scene")
        self.update()

    # -- the Python side's view of the scene ---------------------------------------------------
    @property
    def obstacles(self) -> np.ndarray:
        """The obstacles as the scene has them, shape (M, 3); setting them replans."""
        return np.array(self.scene.get("obstacles", []), dtype=float).reshape(-1, 3)

    @obstacles.setter
    def obstacles(self, points) -> None:
        points = validate_obstacles(points, "obstacles")
        self.scene = {**self.scene, "obstacles": points.tolist()}

    @property
    def settings(self) -> dict:
        """The controls' settings (a copy): the keys of :data:`SETTING_KEYS`."""
        return dict(self.scene.get("settings", {}))

    def set(self, **settings) -> None:
        """Change settings (keys of :data:`SETTING_KEYS`) and replan once.

        Parameters
        ----------
        **settings
            For example ``rho0=0.3, control_points="links"``.
        """
        unknown = sorted(set(settings) - set(SETTING_KEYS))
        if unknown:
            raise InputValueError(f"unknown setting(s) {unknown}; the explorer's settings are {list(SETTING_KEYS)}")
        self.scene = {**self.scene, "settings": {**self.settings, **settings}}

    def planner_keywords(self) -> dict:
        """The keywords of :func:`scara_course.plan` the scene's settings make (the scenario's for the rest).

        One :math:`\\eta` for O2, O3 and the links alike; :math:`\\varepsilon = 2\\alpha` unless the
        scenario sets its own ratio.
        """
        s = self.settings
        missing = [key for key in SETTING_KEYS if key not in s]
        if missing:
            raise InputValueError(f"settings lack {missing}")
        descent = self.scenario.descent
        alpha = _number(s, "alpha")
        eps = None if descent.eps is None else descent.eps * alpha / descent.alpha
        gains = self.scenario.gains.replace(
            zeta=(_number(s, "zeta2"), _number(s, "zeta3")),
            eta=(_number(s, "eta"),) * 2,
            eta_body=_number(s, "eta"),
            rho0=_number(s, "rho0"),
            control_points=s["control_points"],
            repulsion=s["repulsion"],
        )
        if not isinstance(s["escape"], bool):
            raise InputTypeError(f"settings['escape'] must be True or False, got {s['escape']!r}")
        descent = descent.replace(alpha=alpha, eps=eps, escape=s["escape"])
        return {"arm": self.scenario.arm, **gains.keywords(), **descent.keywords()}

    @property
    def verdict(self) -> str:
        """What the status line says, in one word: ``"safe"``, ``"touching"``, ``"stopped"`` or ``"rejected"``.

        ``"safe"``: converged with the body at least :attr:`threshold` from every obstacle;
        ``"touching"``: converged, but closer than that; ``"stopped"``: not converged.
        """
        if self.error is not None or self.plan is None:
            return "rejected"
        if not self.plan.converged:
            return "stopped"
        return "safe" if self._min_body() >= self.threshold else "touching"

    def _min_body(self) -> float:
        body = self.plan.nearest_rows(("body",))["body"][1]
        return float(body.min()) if body.size else math.inf

    # -- planning --------------------------------------------------------------------------------
    def _on_scene(self, change) -> None:
        self.update()

    def update(self) -> None:
        """Plan the scene and send the numbers; a rejected input goes to ``result["error"]``, never raised."""
        self.updates += 1
        began = time.perf_counter()
        request = self.scene.get("request", 0)
        try:
            obstacles = validate_obstacles(self.scene.get("obstacles", []), "obstacles")
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                plan = run_plan(self.scenario.start, self.scenario.goal, obstacles, **self.planner_keywords())
        except INPUT_ERRORS as exc:
            self._reject(f"{exc}", request)
            return
        except Exception as exc:  # a bug: show it rather than lose it in the kernel log
            self._reject(f"internal error (please report it): {type(exc).__name__}: {exc}", request)
            return
        self.plan, self.error = plan, None
        self.rows = decimate_rows(len(plan.path), self.max_points)
        nearest_rows, clearance = plan.nearest_rows(("body",))["body"]
        curve = plan.distances(self.rows)["body"] if len(obstacles) else np.zeros((len(self.rows), 0))
        closest = int(nearest_rows[np.argmin(clearance)]) if clearance.size else None
        arm = self.scenario.arm
        result = {
            "status": plan.status,
            "iterations": int(plan.iterations),
            "converged": bool(plan.converged),
            "escapes": int(plan.escapes),
            "clearance": clearance.tolist(),
            "elapsed": plan.elapsed,
            "verdict": self.verdict,
            "rows": len(self.rows),
            "request": request,
            "error": None,
            "warnings": [str(w.message) for w in caught],
            "updates": self.updates,
            "closest": None
            if closest is None
            else {
                "row": closest,
                "q": plan.path[closest].tolist(),
                "body": arm.body_points(plan.path[closest]).tolist(),
            },
        }
        result["kernel_ms"] = 1000 * (time.perf_counter() - began)  # plan, clearances and the numbers, before sending
        with self.hold_sync():
            self.path = np.ascontiguousarray(plan.path[self.rows], dtype="<f8").tobytes()
            self.curve = np.ascontiguousarray(curve, dtype="<f8").tobytes()
            self.result = result

    def _reject(self, message: str, request) -> None:
        self.error = message
        self.result = {
            **self.result,
            "error": message,
            "verdict": "rejected",
            "request": request,
            "updates": self.updates,
        }

    # -- decoding what was sent (for tests and notebooks) -----------------------------------------
    def sent(self) -> dict:
        """The numbers last sent to the front end, decoded: ``path`` (n, 3), ``curve`` (n, M)."""
        n = int(self.result.get("rows", 0))
        m = len(self.result.get("clearance", []))
        return {
            "path": np.frombuffer(self.path, dtype="<f8").reshape(n, 3),
            "curve": np.frombuffer(self.curve, dtype="<f8").reshape(n, m),
        }


# -- the same explorer without a kernel ---------------------------------------------------------------

#: The site's bundle: the explorer's view with planner.mjs and kinematics.mjs, as one classic script
#: (the same file the widgets' modules are made of).
SITE_BUNDLE = BUNDLE


def static_html(explorer: LiveExplorer) -> str:
    """HTML of the explorer for a page without a kernel: a ``div`` holding its start, goal and scene as JSON.

    The page must load :data:`SITE_BUNDLE` (``static/scara-course.js``), which plans in the browser with
    ``planner.mjs`` from these numbers.

    Parameters
    ----------
    explorer : LiveExplorer

    Returns
    -------
    str
    """
    if not isinstance(explorer, LiveExplorer):
        raise InputTypeError(f"explorer must be a LiveExplorer, got {type(explorer).__name__}")
    data = json.dumps({"setup": explorer.setup, "scene": explorer.scene}, separators=(",", ":"))
    # "</" cannot end the script element early once escaped
    return (
        '<div class="scara-live-static"><script type="application/json">'
        + data.replace("</", "<\\/")
        + "</script></div>"
    )


def write_static_page(folder, scenario=None) -> Path:
    """Write a page with the explorer that runs from ``file://`` with nothing fetched (``index.html`` + the bundle).

    Parameters
    ----------
    folder : str or Path
        Created if missing.
    scenario : Scenario, optional
        Default :func:`scara_course.seed_obstacles`.

    Returns
    -------
    Path
        The page.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    explorer = LiveExplorer(scenario)
    shutil.copyfile(STATIC / SITE_BUNDLE, folder / SITE_BUNDLE)
    page = folder / "index.html"
    title = html.escape(f"The live explorer: {explorer.scenario.name}")
    page.write_text(
        f'<!doctype html>\n<html lang="en"><head><meta charset="utf-8"><title>{title}</title>'
        '<meta name="viewport" content="width=device-width, initial-scale=1"></head>\n'
        f'<body style="margin:16px">{static_html(explorer)}\n<script src="{SITE_BUNDLE}"></script></body></html>\n',
        encoding="utf-8",
    )
    return page
