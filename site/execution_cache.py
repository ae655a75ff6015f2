"""Where the executed notebooks are kept: one jupyter-cache for the site's build and the test run.

jupyter-cache keys a notebook on its code cells only; a change to the package must re-execute too,
so the cache lives in a folder named after the package's source. ``sphinx-build`` (``nb_execution_mode
= "cache"``) and ``tests/test_notebooks.py`` both read and fill it, so a test run executes each course
notebook once, whichever of the two comes first.
"""

from __future__ import annotations

import hashlib
import pathlib
import shutil

ROOT = pathlib.Path(__file__).resolve().parents[1]


def execution_cache_path(root: pathlib.Path = ROOT, *, prune: bool = False) -> pathlib.Path:
    """``_build/.jupyter_cache/<16 hex digits of the package's source>``; ``prune`` removes older ones."""
    digest = hashlib.sha256()
    for path in sorted((root / "scara_course").rglob("*.py")):
        digest.update(path.relative_to(root).as_posix().encode() + b"\0" + path.read_bytes())
    folder = root / "_build" / ".jupyter_cache" / digest.hexdigest()[:16]
    if prune:
        for old in (root / "_build" / ".jupyter_cache").glob("[0-9a-f]" * 16):
            if old != folder:
                shutil.rmtree(old, ignore_errors=True)
    return folder
