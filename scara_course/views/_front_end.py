"""The front end's one bundle (``static/scara-course.js``, built from ``js/`` with esbuild) and its widget modules.

The bundle is a classic script defining the global ``scaraCourse`` = ``{explorer, replay}``: a page
loads it with ``<script src>`` (from ``file://`` too, where module scripts are refused) and it mounts
the page's static explorers and replays. anywidget wants an ES module with the widget as its default
export and nothing fetched at run time: the same text with one line appended is that module (the
script's top-level ``var`` is module-scoped there), so the front end ships once.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

STATIC = Path(__file__).with_name("static")

#: The bundle's file name in :data:`STATIC` (and in a static page's or the site's folder).
BUNDLE = "scara-course.js"


@cache
def widget_module(name: str) -> str:
    """The anywidget ``_esm`` of the bundle's widget ``name`` (``"explorer"`` or ``"replay"``)."""
    text = (STATIC / BUNDLE).read_text(encoding="utf-8")
    return f"{text}\nexport default scaraCourse.{name};\n"
