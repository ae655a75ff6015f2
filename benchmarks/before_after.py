#!/usr/bin/env python
"""Before and after a change, side by side in one process: plan() on both backends and the explorer.

    python benchmarks/before_after.py REV [--repeats N]

``REV`` is any git revision (for example ``main`` or a commit): its ``scara_course`` is
exported to a temporary folder as the package ``scara_before`` and imported next to the
working tree's ``scara_course``. Each measurement alternates the two (before, after, before,
...) so that a busy minute of a shared machine hurts both alike, checks that both give the same
path, and prints the medians of CPU time and their ratio. Nothing is written.
"""

from __future__ import annotations

import argparse
import importlib
import pathlib
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]


def export(revision: str, folder: pathlib.Path) -> None:
    """The revision's scara_course, as folder/scara_before (its imports are relative)."""
    archive = subprocess.run(
        ["git", "-C", str(ROOT), "archive", revision, "scara_course"], check=True, capture_output=True
    ).stdout
    subprocess.run(["tar", "-x", "-C", str(folder)], input=archive, check=True)
    shutil.move(folder / "scara_course", folder / "scara_before")


def alternate(before, after, repeats: int):
    times = ([], [])
    results = [None, None]
    for _ in range(repeats):
        for k, func in enumerate((before, after)):
            began = time.process_time()
            results[k] = func()
            times[k].append(time.process_time() - began)
    return statistics.median(times[0]), statistics.median(times[1]), results


def explorer_updates(package):
    import matplotlib

    matplotlib.use("Agg")
    widgets = importlib.import_module(f"{package.__name__}.widgets")
    app = widgets.obstacle_explorer()
    slider = app.obstacle_sliders[0][0]
    values = iter([slider.value + d for d in (0.01, -0.01, 0.02, -0.02, 0.0)] * 1000)
    return lambda: setattr(slider, "value", next(values))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("revision")
    parser.add_argument("--repeats", type=int, default=15)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        export(args.revision, pathlib.Path(tmp))
        sys.path[:0] = [tmp, str(ROOT)]
        old = importlib.import_module("scara_before")
        new = importlib.import_module("scara_course")
        numba = all(importlib.import_module(f"{p.__name__}._fast").available() for p in (old, new))
        for p in (old, new):
            if numba:
                importlib.import_module(f"{p.__name__}._fast").kernel()
        print(f"before: {args.revision}; after: the working tree; medians of CPU time, {args.repeats} alternations")
        print("| measurement | before | after | after / before |\n|---|---:|---:|---:|")
        cases = [("seed_obstacles", {}), ("seed_free", {}), ("seed_obstacles", {"control_points": "links"})]
        for name, keywords in cases:
            for backend in ("numba", "python") if numba else ("python",):
                a, b = (getattr(p, name)() for p in (old, new))
                repeats = args.repeats if backend == "numba" else max(3, args.repeats // 3)
                t_old, t_new, (p_old, p_new) = alternate(
                    lambda s=a, b=backend, k=keywords: s.plan(backend=b, **k),
                    lambda s=b, b=backend, k=keywords: s.plan(backend=b, **k),
                    repeats,
                )
                same = p_old.path.shape == p_new.path.shape and (p_old.path == p_new.path).all()
                label = f"{name}{' (links)' if keywords else ''}, {backend}, {p_new.iterations:,} steps"
                print(
                    f"| {label}{'' if same else ' (PATHS DIFFER)'} | {1000 * t_old:.2f} ms | {1000 * t_new:.2f} ms "
                    f"| {t_new / t_old:.2f} |"
                )
        t_old, t_new, _ = alternate(explorer_updates(old), explorer_updates(new), args.repeats)
        print(
            f"| explorer, one slider change{', numba' if numba else ''} | {1000 * t_old:.1f} ms | "
            f"{1000 * t_new:.1f} ms | {t_new / t_old:.2f} |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
