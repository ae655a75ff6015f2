"""Head to head: every planner of the course on the same scenarios (``scara-course compare``).

The scenarios: the report's (Table 3's start and goal, Table 4's obstacles), the course's
trap (:func:`~scara_course.planning.scenarios.seed_trap`: notebook 07's lamp above the elbow's circle), then
random placements as in :mod:`scara_course.planning.sweeps`: the report's scenario with one of its
obstacles moved to a random point of the square [-1, 1] x [-1, 1] at its own height (seeded;
a placement that puts the start or the goal within ``clearance`` of it is drawn again)::

    from scara_course.planning.compare import compare

    result = compare(12)
    print(result.table())        # success rate, median time, median path length, min clearance
    result.rows                  # one dict per planner, as ``scara-course compare --json`` prints

The planners are :data:`PLANNERS`, a mapping from a name to a function of a
:class:`~scara_course.Scenario` (and a seed) returning a :class:`~scara_course.planning.plans.PlanResult`: adding a
planner is adding an entry (:func:`register`). The potential-field planners run with the
scenario's own gains and settings (the report's; one row with goal-aware repulsion); the wavefront and OMPL
with ``clearance``.

*Success* is reaching the goal. The median planning time is over all runs, the median
joint-space path length over the successful ones, and the minimum body clearance is the
closest any successful path brings the body to an obstacle.
"""

from __future__ import annotations

import math
import statistics
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .._validation import validate_int, validate_scalar
from ..arm.kinematics import Scara
from ..errors import GoalInfluenceWarning, InputTypeError, InputValueError
from ._paths import body_clearance
from .plans import PlanResult
from .scenarios import Scenario, seed_obstacles, seed_trap
from .sweeps import min_body_clearance

__all__ = ["PLANNERS", "Comparison", "compare", "register", "scenarios"]

CLEARANCE = 0.05

PLANNERS: dict[str, Callable[[Scenario, int, float], PlanResult]] = {}


def register(name: str, run: Callable[[Scenario, int, float], PlanResult]) -> None:
    """Add a planner to :data:`PLANNERS` (or replace one of that name).

    Parameters
    ----------
    name : str
        Its row label.
    run : callable
        ``run(scenario, seed, clearance) -> PlanResult``; the plan's ``elapsed`` is its planning time.
    """
    if not isinstance(name, str) or not name:
        raise InputTypeError(f"name must be a non-empty string, got {name!r}")
    if not callable(run):
        raise InputTypeError(f"run must be callable, got {type(run).__name__}")
    PLANNERS[name] = run


def _wavefront(scenario: Scenario, seed: int, clearance: float) -> PlanResult:
    from .navigation import wavefront

    return wavefront(scenario.start, scenario.goal, scenario.obstacles, arm=scenario.arm, clearance=clearance)


def _ompl(scenario: Scenario, seed: int, clearance: float) -> PlanResult:
    from .sampling import plan_sampling

    return plan_sampling(
        scenario.start, scenario.goal, scenario.obstacles, arm=scenario.arm, clearance=clearance, seed=seed
    )


register("potential field, origins", lambda s, seed, c: s.plan(control_points="origins"))
register("potential field, links", lambda s, seed, c: s.plan(control_points="links"))
register("potential field, links + escape", lambda s, seed, c: s.plan(control_points="links", escape=True, seed=seed))
register(
    "potential field, origins + goal-aware", lambda s, seed, c: s.plan(control_points="origins", repulsion="goal-aware")
)
register("wavefront", _wavefront)
register("OMPL RRT-Connect", _ompl)


def scenarios(
    n: int, *, seed: int = 0, clearance: float = CLEARANCE, link_radius: float = 0.0, obstacle_radius: float = 0.0
) -> list[Scenario]:
    """The first n scenarios of the comparison: the report's, the trap, then seeded random placements.

    Parameters
    ----------
    n : int
        How many (>= 1).
    seed : int
        Seed of the random placements.
    clearance : float
        A placement within this distance of the body at the start or the goal is drawn again.
    link_radius, obstacle_radius : float
        Bodies with size: the arm's capsules and every obstacle's sphere (>= 0; default 0, the
        report's points and lines). The placements keep ``clearance`` between the surfaces.
    """
    n = validate_int(n, "n", low=1, high=100_000)
    seed = validate_int(seed, "seed", low=0)
    obstacle_radius = validate_scalar(obstacle_radius, "obstacle_radius", low=0.0)
    arm = Scara(link_radius=link_radius)  # checks link_radius

    def sized(scenario: Scenario) -> Scenario:
        if not (link_radius or obstacle_radius):
            return scenario
        centres = scenario.obstacles[:, :3]
        spheres = np.column_stack([centres, np.full(len(centres), obstacle_radius)])
        return scenario.replace(obstacles=spheres, arm=arm, name=f"{scenario.name}, sized")

    report = sized(seed_obstacles())
    found = [report, sized(seed_trap())]
    rng = np.random.default_rng(seed)
    k = 0
    while len(found) < n:
        index = int(rng.integers(len(report.obstacles)))
        moved = report.obstacles.copy()
        moved[index, :2] = rng.uniform(-1.0, 1.0, 2)
        radius = report.field.radii[index]
        ends = np.array([report.start, report.goal])
        near = body_clearance(report.arm, ends, moved[index : index + 1, :3], radius).min()
        if near >= clearance:
            k += 1
            found.append(
                report.replace(
                    obstacles=moved, name=f"random {k}: b{index + 1} at ({moved[index, 0]:.3f}, {moved[index, 1]:.3f})"
                )
            )
    return found[:n]


@dataclass(frozen=True)
class Comparison:
    """The outcome of :func:`compare`.

    Attributes
    ----------
    rows : list of dict
        One per planner: ``planner``, ``success_rate``, ``successes``, ``runs``, ``median_time``
        (s), ``median_path_length`` (joint space), ``min_body_clearance`` (m; None where
        nothing succeeded).
    runs : list of dict
        One per planner and scenario: ``planner``, ``scenario``, ``status``, ``time``,
        ``path_length``, ``min_body_clearance``.
    n : int
        Number of scenarios.
    """

    rows: list
    runs: list
    n: int

    def table(self) -> str:
        """The rows as a Markdown table."""
        lines = [
            f"| planner (N = {self.n}) | success rate | median planning time | median path length "
            "| min body clearance |",
            "| --- | ---: | ---: | ---: | ---: |",
        ]
        for row in self.rows:
            length = "–" if row["median_path_length"] is None else f"{row['median_path_length']:.2f}"
            clear = "–" if row["min_body_clearance"] is None else f"{1000 * row['min_body_clearance']:.1f} mm"
            lines.append(
                f"| {row['planner']} | {100 * row['success_rate']:.1f} % | "
                f"{1000 * row['median_time']:.0f} ms | {length} | {clear} |"
            )
        return "\n".join(lines)


def _row(name: str, runs: list) -> dict:
    won = [r for r in runs if r["status"] == "converged"]
    return {
        "planner": name,
        "success_rate": len(won) / len(runs),
        "successes": len(won),
        "runs": len(runs),
        "median_time": statistics.median(r["time"] for r in runs),
        "median_path_length": statistics.median(r["path_length"] for r in won) if won else None,
        "min_body_clearance": min(r["min_body_clearance"] for r in won) if won else None,
    }


def compare(
    n: int = 12,
    *,
    seed: int = 0,
    planners=None,
    clearance: float = CLEARANCE,
    progress: bool = False,
    link_radius: float = 0.0,
    obstacle_radius: float = 0.0,
) -> Comparison:
    """Run planners on the first n :func:`scenarios`.

    Parameters
    ----------
    n : int
        Number of scenarios (>= 1).
    seed : int
        Seed of the random placements and of the planners that draw random numbers.
    planners : sequence of str, optional
        Names from :data:`PLANNERS`; default all (OMPL left out, with a warning, when it is not installed).
    clearance : float
        Clearance of the wavefront and OMPL, and of the placements.
    progress : bool
        A tqdm progress bar on stderr.
    link_radius, obstacle_radius : float
        Bodies with size (:func:`scenarios`); with either > 0 the goal-aware row, derived for points,
        is left out of the default planners, with a warning.

    Returns
    -------
    Comparison
    """
    clearance = validate_scalar(clearance, "clearance", low=0.0)
    if not isinstance(progress, (bool, np.bool_)):
        raise InputTypeError(f"progress must be True or False, got {progress!r}")
    if planners is None:
        from .sampling import available, unavailable_reason

        names = list(PLANNERS)
        if not available():
            warnings.warn(f"{unavailable_reason()}: the OMPL row is left out", UserWarning, stacklevel=2)
            names = [p for p in names if not p.startswith("OMPL")]
        if link_radius or obstacle_radius:
            warnings.warn("with sizes the goal-aware row is left out (derived for points)", UserWarning, stacklevel=2)
            names = [p for p in names if "goal-aware" not in p]
    else:
        names = list(planners)
        unknown = [p for p in names if p not in PLANNERS]
        if unknown or not names:
            raise InputValueError(f"planners must be names from {list(PLANNERS)}, got {planners!r}")
    problems = scenarios(n, seed=seed, clearance=clearance, link_radius=link_radius, obstacle_radius=obstacle_radius)
    bar = None
    if progress:
        import sys

        from tqdm.auto import tqdm

        bar = tqdm(total=len(problems) * len(names), desc="compare", unit="plan", file=sys.stderr)
    runs = []
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", GoalInfluenceWarning)
            warm_up = problems[0].replace(obstacles=np.zeros((0, 3)), name="warm-up")
            for name in names:  # a first plan outside the clock (numba's cache, OMPL's library), an easy one
                PLANNERS[name](warm_up, seed, clearance)
            for k, problem in enumerate(problems):
                for name in names:
                    result = PLANNERS[name](problem, seed + k, clearance)
                    won = result.status == "converged"
                    runs.append(
                        {
                            "planner": name,
                            "scenario": problem.name,
                            "status": result.status,
                            "time": float(result.elapsed),
                            "path_length": result.length if won else None,
                            "min_body_clearance": float(min_body_clearance(result)) if won else None,
                        }
                    )
                    if bar is not None:
                        bar.update()
    finally:
        if bar is not None:
            bar.close()
    rows = [_row(name, [r for r in runs if r["planner"] == name]) for name in names]
    for row in rows:  # JSON has no inf (a scenario without obstacles)
        if row["min_body_clearance"] is not None and math.isinf(row["min_body_clearance"]):
            row["min_body_clearance"] = None
    return Comparison(rows, runs, len(problems))
