"""Where the course lives: the repository URL, set once, and the launch links built from it.

The one setting is ``[project.urls] Repository`` in ``pyproject.toml``. Installed, it is read from
the package's metadata; in a source checkout that is not installed, from ``pyproject.toml``.
"""

from __future__ import annotations

import functools
import importlib.metadata
import pathlib
import re

from .errors import InputValueError

__all__ = ["repository_url"]

_PYPROJECT = pathlib.Path(__file__).resolve().parents[1] / "pyproject.toml"


@functools.lru_cache(maxsize=1)
def repository_url() -> str:
    """The course's repository, ``https://github.com/<owner>/<name>``, without a trailing slash.

    Returns
    -------
    str
        The ``Repository`` entry of ``[project.urls]`` in ``pyproject.toml``.
    """
    if _PYPROJECT.is_file():  # a source checkout: the file itself is the setting, even before a reinstall
        # a regular expression, not tomllib: that is Python >= 3.11 and the package supports 3.10
        text = _PYPROJECT.read_text(encoding="utf-8")
        section = re.search(r"^\[project\.urls\]\s*$(.*?)(?=^\[|\Z)", text, re.M | re.S)
        found = re.findall(r'^Repository\s*=\s*"([^"]+)"', section.group(1) if section else "", re.M)
        if not found:
            raise InputValueError(f"{_PYPROJECT} names no Repository under [project.urls]")
        url = found[0]
    else:
        entries = importlib.metadata.metadata("scara-course").get_all("Project-URL") or []
        found = [entry.split(",", 1)[1].strip() for entry in entries if entry.split(",", 1)[0].strip() == "Repository"]
        if not found:
            raise InputValueError("the installed scara-course names no Repository URL in its metadata")
        url = found[0]
    return url.rstrip("/")
