"""The flat module paths of the 0.1 layout, kept for one term: ``scara_course.fields`` is
``scara_course.planning.fields`` (the same module object), with a :class:`DeprecationWarning`.

A finder at the end of :data:`sys.meta_path` answers only for names no file answers to, so a
module that still lives at its old path is imported as usual.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
import warnings

# old name (below scara_course) -> new name; one line per module that moved in the 0.2 layout
MOVED = {
    **{name: f"arm.{name}" for name in ("symbolic", "_codegen", "_generated", "kinematics", "geometry")},
    **{
        name: f"planning.{name}"
        for name in (
            "settings",
            "fields",
            "_descent",
            "_fast",
            "_engine",
            "planner",
            "batch",
            "scenarios",
            "navigation",
            "sampling",
            "compare",
            "sweeps",
            "_paths",
        )
    },
    **{name: f"views.{name}" for name in ("plotting", "maps", "widgets")},
    **{name: f"course.{name}" for name in ("assignments", "notebook", "links", "_guard", "_answers")},
    "trajectory": "motion.trajectory",
}


def _stacklevel() -> int:
    """The ``stacklevel`` of the line that imported the old name.

    :func:`warnings.warn` skips the import machinery's frames itself; this module's are counted.
    """
    frame, level = sys._getframe(1), 1
    while frame is not None and frame.f_globals.get("__name__") == __name__:
        frame, level = frame.f_back, level + 1
    return level


class _Alias(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def find_spec(self, fullname, path=None, target=None):
        package, _, old = fullname.partition(".")
        if package != "scara_course" or old not in MOVED:
            return None
        return importlib.machinery.ModuleSpec(fullname, self)

    def create_module(self, spec):
        new = "scara_course." + MOVED[spec.name.partition(".")[2]]
        warnings.warn(
            f"{spec.name} moved to {new}; the old path goes after one term",
            DeprecationWarning,
            stacklevel=_stacklevel(),
        )
        module = importlib.import_module(new)
        spec.loader_state = module.__spec__
        return module

    def exec_module(self, module):
        # module_from_spec stamped the alias's spec on the real module: give it back its own
        module.__spec__ = module.__spec__.loader_state


def install() -> None:
    if not any(isinstance(finder, _Alias) for finder in sys.meta_path):
        sys.meta_path.append(_Alias())
