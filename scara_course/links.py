"""Where the course lives: the repository URL, set once, and the launch links built from it.

The one setting is ``[project.urls] Repository`` in ``pyproject.toml``. Installed, it is read from
the package's metadata; in a source checkout that is not installed, from ``pyproject.toml``.
"""

from __future__ import annotations

import functools
import importlib.metadata
import pathlib
import posixpath
import re
import urllib.parse

from .errors import InputTypeError, InputValueError

__all__ = ["nbgitpuller_url", "repository_url"]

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


#: where an nbgitpuller link opens the notebook: JupyterLab or the notebook as a Voila web app
NBGITPULLER_TARGETS = {"lab": "lab/tree", "voila": "voila/render"}


def nbgitpuller_url(hub_url: str, notebook: str = "notebooks/00_start_here.ipynb", *, to: str = "lab",
                    branch: str | None = None) -> str:
    """An nbgitpuller link: log in to the hub, pull the course into the home, open one notebook.

    The link is ``<hub>/hub/user-redirect/git-pull?repo=...&urlpath=...`` for the course's
    :func:`repository_url`; nbgitpuller clones it into ``~/<repository name>`` on the first
    click and merges on later ones, keeping the student's edits.

    Parameters
    ----------
    hub_url : str
        The hub's public address, ``http(s)://host[:port][/base_url]`` (no ``/hub/...`` part).
    notebook : str
        The notebook's path inside the repository, e.g. ``notebooks/06_gradient_descent.ipynb``.
    to : {"lab", "voila"}
        Open it in JupyterLab or render it as a Voila web app.
    branch : str, optional
        The branch to pull; default the repository's default branch.

    Returns
    -------
    str
        The link, every query value percent-encoded.
    """
    if not isinstance(hub_url, str):
        raise InputTypeError(f"hub_url must be a string, got {type(hub_url).__name__}")
    if to not in NBGITPULLER_TARGETS:
        raise InputValueError(f"to must be one of {sorted(NBGITPULLER_TARGETS)}, got {to!r}")
    if not isinstance(notebook, str) or not notebook.endswith(".ipynb"):
        raise InputValueError(f"notebook must be the path of an .ipynb file in the repository, got {notebook!r}")
    parts = notebook.split("/")
    if notebook.startswith("/") or any(part in ("", ".", "..") for part in parts) or any(c.isspace() for c in notebook):
        raise InputValueError(f"notebook must be a plain relative path inside the repository, got {notebook!r}")
    if branch is not None and (not isinstance(branch, str) or not re.fullmatch(r"[A-Za-z0-9._/-]+", branch)):
        raise InputValueError(f"branch must be a git branch name, got {branch!r}")
    hub = _hub_base(hub_url)
    repository = repository_url()
    folder = posixpath.basename(urllib.parse.urlsplit(repository).path)  # where nbgitpuller clones it
    query = {"repo": repository}
    if branch is not None:
        query["branch"] = branch
    query["urlpath"] = f"{NBGITPULLER_TARGETS[to]}/{folder}/{notebook}"
    return f"{hub}/hub/user-redirect/git-pull?{urllib.parse.urlencode(query, quote_via=urllib.parse.quote)}"


def _hub_base(hub_url: str) -> str:
    """hub_url checked and without its trailing slash, or an InputValueError naming it."""
    text = hub_url.strip()
    try:
        split = urllib.parse.urlsplit(text)
        split.port  # noqa: B018 (raises ValueError on a port that is not a number in range)
    except ValueError as exc:
        raise InputValueError(f"hub_url {hub_url!r} is not a valid URL: {exc}") from None
    if split.scheme not in ("http", "https") or not split.hostname:
        raise InputValueError(f"hub_url must be an http:// or https:// address with a host, got {hub_url!r}")
    if any(c.isspace() for c in text) or split.query or split.fragment or split.username or split.password:
        raise InputValueError(f"hub_url must be the hub's address alone (no spaces, query, fragment or login), "
                              f"got {hub_url!r}")
    path = split.path.rstrip("/")
    if re.search(r"/(hub|user|user-redirect)(/|$)", path + "/"):
        raise InputValueError(f"hub_url must be the hub's base address, without /hub/... or /user/..., got {hub_url!r}")
    return f"{split.scheme}://{split.netloc}{path}"
