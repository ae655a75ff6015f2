"""Sphinx configuration of the course's website: the notebooks executed, as pages, with nothing fetched.

Build it from the repository's root (the README's site line)::

    sphinx-build -b html -c site . _build/html

The source folder is the repository itself, so the notebooks, the course pages in ``notebooks/``,
and the instructor guide are read where their owners keep them; ``include_patterns``
says which files are pages. ``scara_site`` (next to this file) adds the table of contents, the
landing page, the Binder and Colab links (built by :mod:`scara_course.course.links`) and a still of each
widget. MathJax is served from the site (``sphinx-mathjax-offline``); the theme's fonts, icons and
scripts ship in its wheel.
"""

from __future__ import annotations

import os
import pathlib
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path[:0] = [str(HERE), str(ROOT)]

from execution_cache import execution_cache_path  # noqa: E402

from scara_course.course import links  # noqa: E402

project = "scara-course"
author = "scara-course developers"
copyright = "scara-course developers, MIT licence"

extensions = ["myst_nb", "sphinx-mathjax-offline", "scara_site"]

# the README is the root document (it holds the table of contents); index.html opens the landing page.
# solutions/ is left out: the exercises' answers stay one deliberate step away (in the repository, where
# a link to them leads), and executing them would double the build's time
root_doc = "README"
include_patterns = [
    "README.md",
    "notebooks/*.ipynb",
    "notebooks/*.md",
    "assignments/README.md",
    "deploy/README.md",
]
exclude_patterns = ["_build", ".venv", "venv", "**/.ipynb_checkpoints"]
templates_path = [str(HERE / "_templates")]
html_static_path = [str(HERE / "_static")]
html_css_files = ["scara.css"]  # wide equations scroll inside the column; widget stills fit it

# -- MyST and notebook execution --------------------------------------------------------------------
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence"]
myst_heading_anchors = 3  # links such as report_and_errata.md#attractive-force-sign resolve
nb_execution_mode = "cache"  # executed once, again only when a notebook's code or the package changes
# one cache, named after the package's source, shared with the test run (execution_cache.py)
nb_execution_cache_path = str(execution_cache_path(ROOT, prune=True))
nb_execution_raise_on_error = True  # a cell that raises fails the build
nb_execution_timeout = 300
nb_execution_show_tb = True  # the failing cell's traceback goes to the build log
nb_merge_streams = True
# no widget manager from a CDN: scara_site replaces each widget by a still of it and a launch link
nb_ipywidgets_js = {}
# a student's passing answers are saved by scara_course.student; the build's go to a throw-away folder
os.environ.setdefault("SCARA_COURSE_STUDENT_DIR", tempfile.mkdtemp(prefix="scara-site-student-"))
os.environ.setdefault("MPLBACKEND", "Agg")

# -- HTML -------------------------------------------------------------------------------------------
html_theme = "sphinx_book_theme"
html_title = "scara-course"
html_theme_options = {
    "repository_url": links.repository_url(),
    "repository_branch": links.DEFAULT_BRANCH,
    "use_repository_button": True,
    "use_download_button": True,
    "home_page_in_toc": True,
    "show_toc_level": 2,
    # the launch buttons come from scara_site, built by scara_course.course.links (one setting for every link)
    "launch_buttons": {},
}
