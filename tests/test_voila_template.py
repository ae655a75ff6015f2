"""The course's Voila template serves pages offline (issue 25); the browser tests check the real pages.

These are the fast checks beside them: Voila finds the template through ``voila_config.configure``,
and the links the template removes are every outside link Voila's own lab template writes, so that a
Voila release that changes them fails here, by name, rather than quietly sending requests again.
"""

import os
import re
from pathlib import Path

import pytest
from installed import require
from traitlets.config import Config

from scara_course.views import voila_config

require("voila", reason="Voila is in the lab extra")

TEMPLATE = voila_config.DATA_DIR / "voila" / "templates" / voila_config.TEMPLATE
OUTSIDE = re.compile(r"""(?:href|src)=["'](https?://[^"']+)""")


@pytest.fixture
def clean_jupyter_path(monkeypatch):
    monkeypatch.delenv("JUPYTER_PATH", raising=False)


def voila_paths():
    from voila import paths  # here, not at collection (tests/installed.py)

    return paths


def test_configure_selects_the_template_and_voila_finds_it(clean_jupyter_path):
    c = Config()
    voila_config.configure(c)
    voila_config.configure(c)  # twice: the data path gains the folder once
    assert c.VoilaConfiguration.template == "scara-course"
    assert os.environ["JUPYTER_PATH"].split(os.pathsep).count(str(voila_config.DATA_DIR)) == 1
    paths = voila_paths().collect_template_paths(["voila", "nbconvert"], "scara-course", prune=True)
    assert paths[0] == str(TEMPLATE)
    assert any(Path(p).parts[-2:] == ("templates", "lab") for p in paths), "it extends Voila's lab template"


def test_a_template_chosen_in_the_same_file_stays(clean_jupyter_path):
    c = Config()
    c.VoilaConfiguration.template = "lab"
    voila_config.configure(c)
    assert c.VoilaConfiguration.template == "lab"


def test_the_template_removes_every_outside_link_of_voilas_lab_template(clean_jupyter_path):
    voila_config.configure(Config())
    lab = next(
        Path(p) / "index.html.j2"
        for p in voila_paths().collect_template_paths(["voila"], "lab", prune=True)
        if Path(p).name == "lab" and (Path(p) / "index.html.j2").is_file()
    )
    links = {tag for tag in re.findall(r"<link [^>]*>", lab.read_text()) if OUTSIDE.search(tag)}
    ours = (TEMPLATE / "index.html.j2").read_text()
    assert links, "Voila's lab template has no outside link any more: the template's replace() can go"
    missing = sorted(tag for tag in links if f"replace('{tag}', '')" not in ours)
    assert missing == [], f"Voila's lab template links outside in tags the course's template keeps: {missing}"


def test_the_page_config_names_no_mathjax_url(clean_jupyter_path):
    """With no URL Voila's front end typesets with its bundled MathJax 3 rather than MathJax 2 from cdnjs."""
    c = Config()
    voila_config.configure(c)
    page = {"fullMathjaxUrl": "https://cdnjs.cloudflare.com/ajax/libs/mathjax/3.2.2/es5/latest.min.js", "x": 1}
    assert c.VoilaConfiguration.page_config_hook(page, base_url="/", notebook_path="n.ipynb") == {
        "fullMathjaxUrl": None,
        "mathjaxConfig": None,
        "x": 1,
    }
