"""The course as a website: launch links from one setting, the notebooks' first cell, the built site in a browser.

* The README's Binder and Colab links are the ones :mod:`scara_course.course.links` builds from
  ``[project.urls] Repository``, for files that exist.
* Every notebook's first code cell is the install cell of the first-cell rule, with that URL; run in a
  kernel it does nothing where the package is importable and asks ``%pip`` for exactly that URL where
  it is not (the ``%pip`` call is recorded, never run: nothing is downloaded).
* The browser tests build the site with the README's own site line, serve ``_build/html`` on a
  loopback port and visit every page in headless Debian Chromium, with every request that is not
  to that port recorded (none can leave the machine: ``tests/browsing.py``): internal links resolve
  (anchors too), notebook pages have their figures, typeset maths and launch links, every widget a
  still with its picture, no page shows a traceback, a table as raw Markdown, a path of the machine
  that built it or an equation wider than its column, and nothing leaves the site.
  With ``SCARA_COURSE_SCREENSHOTS`` set to a folder, screenshots of a few pages go there. A second test opens the
  built files without a server (``file://``, as from a USB stick).
"""

from __future__ import annotations

import ast
import contextlib
import functools
import http.server
import os
import re
import subprocess
import sys
import threading
import time
import urllib.parse
from pathlib import Path

import nbformat
import pytest
from browsing import SCREENSHOTS, only_requests_to, persistent_chromium, screenshot_folder, sync_playwright
from course_runs import executed, kernel

from scara_course import InputTypeError, InputValueError
from scara_course.course import links

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
SITE = ROOT / "_build" / "html"
COURSE = sorted((ROOT / "notebooks").glob("*.ipynb"))  # the site's notebook pages
NOTEBOOKS = COURSE + sorted((ROOT / "solutions").glob("*.ipynb"))


def first_code_cell(path):
    return next(c for c in nbformat.read(str(path), as_version=4).cells if c.cell_type == "code")


# --------------------------------------------------------------------------------------------------
# launch links
# --------------------------------------------------------------------------------------------------


def test_links_follow_the_repository_setting(monkeypatch):
    """A fork's URL gives the fork's links (the expected strings are Binder's and Colab's URL schemes)."""
    monkeypatch.setattr(links, "repository_url", lambda: "https://github.com/a-teacher/scara-fork")
    assert links.github_owner_and_name() == ("a-teacher", "scara-fork")
    assert (
        links.binder_url("notebooks/04_attractive_field.ipynb")
        == "https://mybinder.org/v2/gh/a-teacher/scara-fork/HEAD?labpath=notebooks%2F04_attractive_field.ipynb"
    )
    assert (
        links.binder_url(Path("notebooks") / "09_explorer.ipynb", voila=True)
        == "https://mybinder.org/v2/gh/a-teacher/scara-fork/HEAD?urlpath=voila%2Frender%2Fnotebooks%2F09_explorer.ipynb"
    )
    assert (
        links.colab_url("notebooks/01 intro.ipynb", branch="spring-2027")
        == "https://colab.research.google.com/github/a-teacher/scara-fork/blob/spring-2027/notebooks/01%20intro.ipynb"
    )


@pytest.mark.parametrize("bad", ["/etc/passwd", "../x.ipynb", "notebooks//x.ipynb", "notebooks\\x.ipynb", ""])
def test_links_refuse_a_path_outside_the_repository(bad):
    with pytest.raises(InputValueError, match="path"):
        links.binder_url(bad)


def test_links_refuse_bad_arguments(monkeypatch):
    with pytest.raises(InputTypeError, match="path"):
        links.binder_url(3)
    with pytest.raises(InputValueError, match="notebook"):
        links.colab_url("README.md")
    with pytest.raises(InputValueError, match="branch"):
        links.colab_url("notebooks/01_forward_kinematics.ipynb", branch="main; rm")
    monkeypatch.setattr(links, "repository_url", lambda: "https://gitlab.com/someone/scara")
    with pytest.raises(InputValueError, match="GitHub"):
        links.binder_url("notebooks/01_forward_kinematics.ipynb")


def readme_launch_links():
    return re.findall(r"https://(?:mybinder\.org|colab\.research\.google\.com)/[^\s)>\]`\"']+", README.read_text())


def test_readme_launch_links_are_the_ones_links_builds():
    text = README.read_text()
    assert "<owner>" not in text and "<repo>" not in text
    found = readme_launch_links()
    assert any("mybinder.org" in u for u in found) and any("colab.research" in u for u in found), found
    for url in found:
        parsed = urllib.parse.urlsplit(url)
        if parsed.netloc == "mybinder.org":
            query = dict(urllib.parse.parse_qsl(parsed.query))
            voila = "urlpath" in query
            path = query["urlpath"].removeprefix("voila/render/") if voila else query["labpath"]
            expected = links.binder_url(path, voila=voila)
        else:
            path = parsed.path.split("/blob/", 1)[1].split("/", 1)[1]
            expected = links.colab_url(path)
        assert (ROOT / path).is_file(), f"the README links to {path}, which does not exist"
        assert url == expected, f"the README's link {url} is not what scara_course.course.links builds: {expected}"


# --------------------------------------------------------------------------------------------------
# the first cell
# --------------------------------------------------------------------------------------------------


# (that every notebook starts with this cell is tests/test_notebooks.py's; here: what the cell does)


#: Run in the kernel before the install cell: ``%pip`` is recorded instead of run, and optionally
#: ``find_spec`` says that the package is missing (as on Colab).
RECORD_PIP = """import importlib.util
_ip = get_ipython()
_magic = _ip.run_line_magic
pip_calls = []
def _recording(name, line, *args, **kwargs):
    if name == "pip":
        pip_calls.append(line)
        return None
    return _magic(name, line, *args, **kwargs)
_ip.run_line_magic = _recording
found_here = importlib.util.find_spec("scara_course") is not None
if {missing}:
    _find_spec = importlib.util.find_spec
    importlib.util.find_spec = lambda name, *a, **k: None if name == "scara_course" else _find_spec(name, *a, **k)"""


def run_install_cell(tmp_path, missing):
    """Execute (a copy of) the first notebook's install cell after ``RECORD_PIP``; the kernel's answers."""
    from nbclient import NotebookClient

    source = first_code_cell(NOTEBOOKS[0]).source  # the same in every notebook (tests/test_notebooks.py)
    nb = nbformat.v4.new_notebook(
        cells=[
            nbformat.v4.new_code_cell(RECORD_PIP.format(missing=missing)),
            nbformat.v4.new_code_cell(source),
            nbformat.v4.new_code_cell("print(repr(pip_calls), found_here)"),
        ]
    )
    with kernel(nb) as manager:  # its client polls in slices (tests/course_runs.py says why)
        NotebookClient(nb, km=manager, timeout=120, resources={"metadata": {"path": str(tmp_path)}}).execute()
    calls, found_here = nb.cells[2].outputs[0]["text"].strip().rsplit(" ", 1)
    return ast.literal_eval(calls), found_here == "True", nb.cells[1].outputs


@pytest.mark.timeout(180)
def test_install_cell_does_nothing_where_the_package_is_installed(tmp_path):
    calls, found_here, outputs = run_install_cell(tmp_path, missing=False)
    assert found_here, "the kernel cannot import scara_course, so this test shows nothing"
    assert calls == [] and outputs == []


@pytest.mark.timeout(180)
def test_install_cell_installs_from_the_repository_where_the_package_is_missing(tmp_path):
    calls, _, outputs = run_install_cell(tmp_path, missing=True)
    assert calls == [f'install --quiet "scara-course @ git+{links.repository_url()}"'], calls
    assert outputs == []


# --------------------------------------------------------------------------------------------------
# the build: landing page, failing cells
# --------------------------------------------------------------------------------------------------


def needs_the_site_extra():
    for module in ("sphinx", "myst_nb", "sphinx_book_theme"):
        pytest.importorskip(module, reason=f"{module} is not installed: pip install -e '.[site]' (or '.[test]')")


def build_small_site(folder, notebooks):
    """``sphinx-build`` with the site's configuration on a folder holding a README and ``notebooks``."""
    needs_the_site_extra()
    (folder / "notebooks").mkdir(parents=True)
    (folder / "README.md").write_text("# A small course\n\nThe README; [an assignment](assignments/a.ipynb).\n")
    (folder / "assignments").mkdir()
    nbformat.write(nbformat.v4.new_notebook(), str(folder / "assignments" / "a.ipynb"))  # a file, not a page
    for name, cells in notebooks.items():
        nb = nbformat.v4.new_notebook(
            cells=cells, metadata={"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}}
        )
        nbformat.write(nb, str(folder / "notebooks" / name))
    return subprocess.run(
        [
            sys.executable,
            "-m",
            "sphinx",
            "-b",
            "html",
            "-q",
            "-c",
            str(ROOT / "site"),
            str(folder),
            str(folder / "_build" / "html"),
        ],
        cwd=folder,
        capture_output=True,
        text=True,
        timeout=300,
    )


@pytest.mark.timeout(300)
def test_the_site_opens_at_start_here_and_lists_the_pages_that_exist(tmp_path):
    result = build_small_site(
        tmp_path,
        {
            "00_start_here.ipynb": [nbformat.v4.new_markdown_cell("# Start here"), nbformat.v4.new_code_cell("1 + 1")],
            "glossary.ipynb": [nbformat.v4.new_markdown_cell("# Glossary")],
        },
    )
    assert result.returncode == 0, result.stderr[-3000:]
    out = tmp_path / "_build" / "html"
    assert 'content="0; url=notebooks/00_start_here.html"' in (out / "index.html").read_text()
    start = (out / "notebooks" / "00_start_here.html").read_text()
    assert re.search(r"cell_output.*?<pre><span></span>2\n</pre>", start, re.S)  # executed: 1 + 1 shows 2
    assert 'href="glossary.html"' in start  # the toctree found the other page (the "Reference" section)
    # a link to a file of the repository that is not a page opens it in the repository
    assert f'href="{links.repository_url()}/blob/main/assignments/a.ipynb"' in (out / "README.html").read_text()


@pytest.mark.timeout(300)
def test_the_build_fails_on_a_cell_that_raises(tmp_path):
    result = build_small_site(
        tmp_path,
        {
            "01_broken.ipynb": [
                nbformat.v4.new_markdown_cell("# Broken"),
                nbformat.v4.new_code_cell("raise ValueError('broken on purpose')"),
            ]
        },
    )
    assert result.returncode != 0
    assert "broken on purpose" in result.stdout + result.stderr
    assert not (tmp_path / "_build" / "html" / "index.html").exists()


# --------------------------------------------------------------------------------------------------
# the built site in a browser
# --------------------------------------------------------------------------------------------------

PAGE_TIMEOUT_MS = 60_000
#: A page's HTML (embedded animations included) stays below this: a phone on a school's network loads it.
PAGE_BUDGET_BYTES = 4_000_000
#: Pages worth looking at (saved as screenshots when they exist and ``SCARA_COURSE_SCREENSHOTS`` asks).
SHOTS = (
    "README",
    "notebooks/00_start_here",
    "notebooks/01_forward_kinematics",
    "notebooks/05_repulsive_field",
    "notebooks/09_explorer",
)


def site_command():
    """The README's site line, without its ``pip install`` part (the test's environment has ``.[site]``)."""
    found = re.findall(r'^pip install -e "\.\[site\]" && (.+)$', README.read_text(), flags=re.M)
    assert len(found) == 1, 'the README has no (or more than one) line starting pip install -e ".[site]" && '
    return found[0]


@pytest.fixture(scope="module")
def built_site():
    """``_build/html``, built by the README's command, from the notebooks executed once for the test run.

    The course notebooks are executed first into the shared cache (``tests/course_runs.py``; those
    ``test_notebooks.py`` already ran, possibly on another worker, are read from it), so the build
    executes none of them again.
    """
    needs_the_site_extra()
    for path in COURSE:
        executed(path)
    env = dict(os.environ, PATH=str(Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", ""))
    start = time.monotonic()
    result = subprocess.run(
        ["bash", "-c", site_command()], cwd=ROOT, env=env, capture_output=True, text=True, timeout=900
    )
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-5000:]
    assert (SITE / "index.html").is_file()
    print(f"\n[site] built in {time.monotonic() - start:.0f} s")
    return SITE


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def site_url(built_site):
    """The built site, served on a free loopback port from a thread of this process."""
    server = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(QuietHandler, directory=str(built_site))
    )
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    """Headless Debian Chromium with a fresh profile (each test records the pages' requests: only_requests_to)."""
    with sync_playwright() as pw:
        context = persistent_chromium(pw, tmp_path_factory.mktemp("chromium-profile"), 900, PAGE_TIMEOUT_MS)
        try:
            yield context
        finally:
            context.close()


def notebook_pages():
    """Page name (``notebooks/01_forward_kinematics``) and repository path of every notebook page."""
    return {p.relative_to(ROOT).with_suffix("").as_posix(): p.relative_to(ROOT).as_posix() for p in COURSE}


def widget_cells_in(path):
    """Cells that display a kernel widget, shown as stills: the sliders' ``interactive_output`` and the
    matplotlib explorer (the live explorer and the replays run in the page itself, without a still)."""
    cells = nbformat.read(str(path), as_version=4).cells
    return sum(
        1
        for c in cells
        if c.cell_type == "code"
        and "live_explorer(" not in c.source
        and ("interactive_output(" in c.source or c.source.strip().splitlines()[-1:] == ["explorer"])
    )


#: Raw Markdown of a table (its rule line, ``| --- | ---: |``) in a page's text: a table printed, not rendered.
RAW_TABLE = re.compile(r"^\s*\|(\s*:?-{3,}:?\s*\|)+\s*$", re.M)


def build_paths():
    """Paths of this machine that a page must not show: the repository's folder and the temporary folder."""
    import tempfile

    return [str(ROOT), tempfile.gettempdir().rstrip("/") + "/", "scara-site-student"]


def figures_and_maths_in(path):
    """What a notebook's page must show at least: a figure per cell that calls ``plt.show()``, and a
    formula per ``$...$`` or ``$$...$$`` in its markdown (counted from the source, code spans left out)."""
    cells = nbformat.read(str(path), as_version=4).cells
    plots = sum(1 for c in cells if c.cell_type == "code" and "plt.show()" in c.source)
    markdown = "\n".join(c.source for c in cells if c.cell_type == "markdown")
    markdown = re.sub(r"```.*?```|`[^`\n]*`", "", markdown, flags=re.S)  # a $ in code is not maths
    formulas = len(re.findall(r"\$\$.+?\$\$|\$[^$\n]+?\$", markdown, flags=re.S))
    return plots, formulas


#: In the page: every link, every id, the images and the maths, after MathJax has typeset the page.
SURVEY_JS = """async () => {
    if (window.MathJax && MathJax.startup && MathJax.startup.promise) { await MathJax.startup.promise; }
    const imgs = Array.from(document.querySelectorAll('article img'));
    await Promise.all(imgs.map(i => i.complete ? null : new Promise(r => { i.onload = i.onerror = r; })));
    const maths = Array.from(document.querySelectorAll('article .math'));
    return {
        links: Array.from(document.querySelectorAll('a[href]')).map(a => a.href),
        ids: Array.from(document.querySelectorAll('[id]')).map(e => e.id),
        images: imgs.length,
        figures: Array.from(document.querySelectorAll('article .cell_output img'))
                      .filter(i => i.naturalWidth > 0).length,
        stills: Array.from(document.querySelectorAll('.scara-widget-still img')).filter(i => i.naturalWidth > 0).length,
        live: document.querySelectorAll('.scara-live-status[data-status]').length,
        replays: document.querySelectorAll('.scara-replay canvas').length,
        still_boxes: document.querySelectorAll('.scara-widget-still').length,
        text: (document.querySelector('article') || document.body).innerText,
        too_wide: (() => {
            const column = (document.querySelector('article') || document.body).getBoundingClientRect();
            return Array.from(document.querySelectorAll('article mjx-container[display="true"]'))
                        .filter(m => m.getBoundingClientRect().right > column.right + 1)
                        .map(m => (m.getAttribute('aria-label') || m.textContent).slice(0, 60));
        })(),
        broken_images: imgs.filter(i => !(i.naturalWidth > 0)).map(i => i.src.slice(0, 80)),
        maths: maths.length,
        typeset: maths.filter(m => m.querySelector('mjx-container')).length,
        math_errors: document.querySelectorAll('mjx-merror').length,
        tracebacks: Array.from(document.querySelectorAll('.output.traceback, .output.error'))
                         .map(e => e.innerText.slice(0, 300))
                         .concat(/Traceback \\(most recent call last\\)/.test(document.body.innerText)
                                 ? ['"Traceback (most recent call last)" in the text'] : []),
        mathjax_src: Array.from(document.querySelectorAll('script[src*="mathjax"]')).map(s => s.src),
    };
}"""


@pytest.mark.browser
@pytest.mark.timeout(1200)
def test_every_page_of_the_built_site_works_offline(browser, site_url, tmp_path_factory, capsys):
    # browser first: without Chromium the test skips before it spends a minute building the site
    shots = screenshot_folder(tmp_path_factory, "site-screenshots")
    failed = []
    outside = only_requests_to(browser, lambda url: url.startswith(site_url + "/") or url == site_url)
    page = browser.new_page()
    # (a browser's own favicon.ico probe is not a link of the site)
    page.on(
        "response",
        lambda r: (
            failed.append(f"{r.status} {r.url}") if r.status >= 400 and not r.url.endswith("/favicon.ico") else None
        ),
    )
    try:
        # the landing page: index.html opens the start-here notebook, else the README
        landing = "notebooks/00_start_here" if (ROOT / "notebooks" / "00_start_here.ipynb").exists() else "README"
        page.goto(site_url + "/index.html")
        page.wait_for_url(f"{site_url}/{landing}.html")

        todo, seen, surveys = [f"{landing}.html"], set(), {}
        while todo:
            name = todo.pop(0)
            if name in seen:
                continue
            seen.add(name)
            page.goto(f"{site_url}/{name}", wait_until="load")
            surveys[name] = survey = page.evaluate(SURVEY_JS)
            for href in survey["links"]:
                parts = urllib.parse.urlsplit(href)
                if f"{parts.scheme}://{parts.netloc}" != site_url:
                    continue
                target = parts.path.lstrip("/") or "index.html"
                if target.endswith(".html") and target not in seen:
                    todo.append(target)
            if SCREENSHOTS is not None and name.removesuffix(".html") in SHOTS:
                page.screenshot(
                    path=str(shots / (name.replace("/", "-").removesuffix(".html") + ".png")),
                    full_page=name != "notebooks/01_forward_kinematics.html",
                )

        # every internal link resolves: its file exists, and its anchor is an id on the target page
        broken = []
        for name, survey in surveys.items():
            for href in survey["links"]:
                parts = urllib.parse.urlsplit(href)
                if f"{parts.scheme}://{parts.netloc}" != site_url:
                    continue
                target = urllib.parse.unquote(parts.path.lstrip("/")) or "index.html"
                if not (SITE / target).is_file():
                    broken.append(f"{name} -> {href}")
                elif parts.fragment and target in surveys and parts.fragment not in surveys[target]["ids"]:
                    broken.append(f"{name} -> {href} (no such anchor)")
        assert not broken, "internal links that do not resolve:\n" + "\n".join(sorted(set(broken)))

        expected = {f"{n}.html" for n in notebook_pages()} | {"README.html"}
        assert expected <= set(surveys), f"pages not reachable from the landing page: {sorted(expected - set(surveys))}"
        for name, path in notebook_pages().items():
            survey, plots, formulas = surveys[f"{name}.html"], *figures_and_maths_in(ROOT / path)
            assert survey["figures"] >= plots, f"{name}: {survey['figures']} figures shown, {plots} cells draw one"
            assert survey["maths"] >= formulas, f"{name}: {survey['maths']} formulas on the page, {formulas} written"
            code = "\n".join(c.source for c in nbformat.read(str(ROOT / path), 4).cells if c.cell_type == "code")
            widgets = widget_cells_in(ROOT / path)  # every kernel widget without a kernel: a still with its picture
            assert survey["stills"] >= widgets, f"{name}: {survey['stills']} stills with a picture, {widgets} widgets"
            assert survey["still_boxes"] == survey["stills"], f"{name}: a widget's still has no picture"
            if widgets:
                assert links.binder_url(path, voila=True) in survey["links"], f"{name}: no link to run it live"
            if "obstacle_explorer(" in code:  # the matplotlib explorer without a kernel: its still
                assert survey["stills"] >= 1, f"{name}: no still of the explorer"
                assert links.binder_url(path, voila=True) in survey["links"], f"{name}: no link to the live explorer"
            if "live_explorer(" in code:  # the live explorer plans in the page (planner.mjs)
                assert survey["live"] >= 1, f"{name}: the live explorer did not plan in the page"
            if "replay(" in code:
                assert survey["replays"] >= 1, f"{name}: no replay in the page"
            assert links.binder_url(path) in survey["links"], f"{name}: no Binder link"
            assert links.colab_url(path) in survey["links"], f"{name}: no Colab link"
        for name, survey in surveys.items():
            size = (SITE / name).stat().st_size
            assert size <= PAGE_BUDGET_BYTES, f"{name} weighs {size / 1e6:.1f} MB (animations?), over the budget"
            assert survey["typeset"] == survey["maths"], f"{name}: {survey['typeset']} of {survey['maths']} typeset"
            assert not survey["broken_images"], f"{name}: images that do not load: {survey['broken_images']}"
            assert survey["math_errors"] == 0, f"{name}: {survey['math_errors']} MathJax errors"
            assert not survey["tracebacks"], f"{name} shows a traceback: {survey['tracebacks'][0]}"
            raw = RAW_TABLE.search(survey["text"])
            assert not raw, f"{name} shows a table as raw Markdown: {raw.group(0).strip()!r}"
            shown = [p for p in build_paths() if p in survey["text"]]
            assert not shown, f"{name} shows a path of the machine that built it: {shown}"
            assert not survey["too_wide"], f"{name}: equations wider than the text column: {survey['too_wide']}"
            assert all(src.startswith(site_url) for src in survey["mathjax_src"]), survey["mathjax_src"]
        assert not failed, "requests the site could not answer:\n" + "\n".join(failed)
        assert not outside, "requests that left the site:\n" + "\n".join(sorted(set(outside)))
        with capsys.disabled():
            print(
                f"\n[site] {len(surveys)} pages visited, {sum(s['figures'] for s in surveys.values())} figures, "
                f"{sum(s['typeset'] for s in surveys.values())} formulas typeset"
                + (f"; screenshots in {shots}" if SCREENSHOTS is not None else "")
            )
    finally:
        with contextlib.suppress(Exception):
            page.close()
        outside.stop()


@pytest.mark.browser
@pytest.mark.timeout(600)
def test_the_site_works_from_its_files_as_on_a_usb_stick(browser, built_site, tmp_path_factory):
    """``file://`` pages, no server: the landing page opens, the maths is typeset with MathJax's own fonts."""
    page = browser.new_page()
    outside = only_requests_to(page, lambda url: url.startswith("file://"))
    try:
        landing = "notebooks/00_start_here" if (ROOT / "notebooks" / "00_start_here.ipynb").exists() else "README"
        page.goto((built_site / "index.html").as_uri())
        page.wait_for_url((built_site / f"{landing}.html").as_uri())
        name, _ = next(iter(notebook_pages().items()))
        page.goto((built_site / f"{name}.html").as_uri(), wait_until="load")
        survey = page.evaluate(SURVEY_JS)
        assert survey["maths"] >= 1 and survey["typeset"] == survey["maths"], survey["typeset"]
        assert not survey["broken_images"], survey["broken_images"]
        fonts = page.evaluate("Array.from(document.fonts).filter(f => f.status == 'loaded').map(f => f.family)")
        assert any(f.startswith("MJX") for f in fonts), f"MathJax's fonts did not load from the files: {fonts}"
        assert not outside, outside
    finally:
        page.close()


def test_the_site_runs_the_explorer_and_a_replay_from_file(browser, built_site):
    """From ``file://``, no server and no kernel: notebook 09's live explorer plans the report's scene in
    the page (planner.mjs, in a worker) to the Python planner's status and step count, and notebook 06's
    replay plays the plan from its numbers, nothing loaded from outside the site's files."""
    import scara_course as sc
    from scara_course.views.live import SITE_BUNDLE

    assert (built_site / "_static" / SITE_BUNDLE).is_file()  # the front end, served from the site's files
    expected = sc.seed_obstacles().plan()  # Python's plan of the explorer's first scene (the report's)
    page = browser.new_page()
    errors = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    outside = only_requests_to(page, lambda url: url.startswith("file://"))
    try:
        page.goto((built_site / "notebooks" / "09_explorer.html").as_uri())
        status = page.locator(".scara-live-status[data-status]").first
        status.wait_for(timeout=60_000)
        assert status.get_attribute("data-status") == expected.status == "converged"
        assert status.get_attribute("data-iterations") == str(expected.iterations)
        # planned in a worker started from the bundle's text (a blob: URL): nothing fetched for it
        assert page.evaluate("() => document.querySelector('.scara-live').__scara.planner") == "worker"
        page.goto((built_site / "notebooks" / "06_gradient_descent.html").as_uri())
        clock = page.locator(".scara-replay-time").first
        clock.wait_for(timeout=30_000)
        assert f"of {expected.iterations:,}" in clock.inner_text()  # the replay of 06's plan, step by step
        assert errors == [] and outside == [], (errors, outside)
    finally:
        page.close()
