"""The classroom: nbgitpuller links, the deploy/ configs, and a hub with two students (marked ``hub``)."""

from __future__ import annotations

import contextlib
import json
import os
import pathlib
import shutil
import subprocess
import sys
import urllib.parse
import uuid

import psutil
import pytest

from scara_course import InputTypeError, InputValueError
from scara_course.cli import main
from scara_course.course.links import nbgitpuller_url, repository_url

ROOT = pathlib.Path(__file__).resolve().parents[1]
DEPLOY = ROOT / "deploy"


def query_of(link: str) -> dict:
    parsed = urllib.parse.urlsplit(link)
    return dict(urllib.parse.parse_qsl(parsed.query, strict_parsing=True))


# -- the link --------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("hub", "base"),
    [
        ("https://hub.example.edu", "https://hub.example.edu"),
        ("https://hub.example.edu/", "https://hub.example.edu"),
        ("http://127.0.0.1:8000/course/", "http://127.0.0.1:8000/course"),
    ],
)
def test_link_goes_to_the_hubs_user_redirect(hub, base):
    link = nbgitpuller_url(hub, "notebooks/06_gradient_descent.ipynb")
    assert link.startswith(f"{base}/hub/user-redirect/git-pull?")


@pytest.mark.parametrize(("to", "prefix"), [("lab", "lab/tree"), ("voila", "voila/render")])
def test_link_query_decodes_to_the_repository_and_the_notebook(to, prefix):
    notebook = "notebooks/09_explorer.ipynb"
    query = query_of(nbgitpuller_url("https://hub.example.edu", notebook, to=to))
    folder = urllib.parse.urlsplit(repository_url()).path.rstrip("/").split("/")[-1]
    assert query == {"repo": repository_url(), "urlpath": f"{prefix}/{folder}/{notebook}"}


def test_link_encodes_every_reserved_character_of_its_values():
    link = nbgitpuller_url("https://hub.example.edu", "notebooks/a+b&c=d_e.ipynb", branch="fix/a")
    raw = urllib.parse.urlsplit(link).query
    # one '&' per parameter and no raw '/', ':', '+' or '=' inside a value
    pairs = raw.split("&")
    assert [p.split("=", 1)[0] for p in pairs] == ["repo", "branch", "urlpath"]
    assert all(c not in p.split("=", 1)[1] for p in pairs for c in "/:+=&")
    assert query_of(link)["urlpath"].endswith("notebooks/a+b&c=d_e.ipynb")
    assert query_of(link)["branch"] == "fix/a"


@pytest.mark.parametrize(
    "bad",
    [
        "hub.example.edu",
        "ftp://hub.example.edu",
        "https://",
        "https://hub.example.edu/hub/",
        "https://hub.example.edu/user/alice",
        "https://h.edu?x=1",
        "https://h.edu#top",
        "http://h.edu:99999",
        "https://a b.edu",
        "https://u:p@h.edu",
        "",
    ],
)
def test_a_bad_hub_url_is_an_error_naming_it(bad):
    with pytest.raises(InputValueError, match="hub_url"):
        nbgitpuller_url(bad)


def test_bad_arguments_are_errors_naming_them():
    with pytest.raises(InputTypeError, match="hub_url"):
        nbgitpuller_url(None)
    for notebook in ("../secret.ipynb", "/etc/x.ipynb", "notebooks/06", "notebooks//06.ipynb"):
        with pytest.raises(InputValueError, match="notebook"):
            nbgitpuller_url("https://h.edu", notebook)
    with pytest.raises(InputValueError, match="to must be"):
        nbgitpuller_url("https://h.edu", to="classic")
    with pytest.raises(InputValueError, match="branch"):
        nbgitpuller_url("https://h.edu", branch="a b")


def test_link_command_prints_the_link(capsys):
    assert main(["link", "https://hub.example.edu", "--to", "voila"]) == 0
    out = capsys.readouterr().out.strip()
    assert out == nbgitpuller_url("https://hub.example.edu", "notebooks/09_explorer.ipynb", to="voila")
    assert main(["link", "https://hub.example.edu", "--notebook", "notebooks/03_jacobians.ipynb"]) == 0
    assert query_of(capsys.readouterr().out.strip())["urlpath"].endswith("/notebooks/03_jacobians.ipynb")


def test_link_command_bad_url_is_one_line_and_status_2(capsys):
    assert main(["link", "hub.example.edu"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "hub_url" in err and "Traceback" not in err


# -- the configs -----------------------------------------------------------------------------
def test_voila_config_culls_and_does_not_preheat():
    config = json.loads((DEPLOY / "jupyter" / "voila.json").read_text())
    assert config["VoilaConfiguration"]["preheat_kernel"] is False  # culling + a pool: 404 "Kernel does not exist"
    assert config["MappingKernelManager"]["cull_idle_timeout"] > 0
    assert config["MappingKernelManager"]["cull_interval"] > 0


def test_server_config_culls_kernels_and_lab_asks_for_no_news():
    server = json.loads((DEPLOY / "jupyter" / "jupyter_server_config.d" / "scara-course.json").read_text())
    assert server["MappingKernelManager"]["cull_idle_timeout"] > 0
    assert server["VoilaConfiguration"]["preheat_kernel"] is False
    lab = json.loads((DEPLOY / "jupyter" / "labconfig" / "default_setting_overrides.json").read_text())
    assert lab["@jupyterlab/apputils-extension:notification"]["fetchNews"] == "false"


def test_z2jh_config_has_the_measured_memory_culling_and_the_built_image():
    yaml = pytest.importorskip("yaml")
    config = yaml.safe_load((DEPLOY / "config.yaml").read_text())
    single = config["singleuser"]
    assert single["memory"] == {"guarantee": "600M", "limit": "1.5G"}
    assert config["cull"]["enabled"] is True and config["cull"]["timeout"] > 0
    assert single["image"]["name"] and single["defaultUrl"] == "/lab"
    assert single["extraEnv"]["NUMBA_CPU_NAME"] == "generic"  # the cache warmed at build must fit every node


def test_postbuild_warms_the_numba_cache_and_installs_the_course_config():
    postbuild = (ROOT / "postBuild").read_text()
    assert "warm_cache.py" in postbuild and "deploy/jupyter" in postbuild
    assert not (ROOT / "binder").exists()  # a binder/ folder would make repo2docker ignore environment.yml
    assert "nbgitpuller" in (ROOT / "environment.yml").read_text()


def load_hub_config(monkeypatch, tmp_path, **env):
    from traitlets.config.loader import PyFileConfigLoader

    for key in ("SCARA_HUB_MODE", "SCARA_HUB_IP", "SCARA_HUB_PORT", "SCARA_HUB_USERS", "SCARA_HUB_PASSWORD"):
        monkeypatch.delenv(key, raising=False)
    monkeypatch.setenv("SCARA_HUB_STATE", str(tmp_path))
    for key, value in env.items():
        monkeypatch.setenv(key, value)
    return PyFileConfigLoader("jupyterhub_config.py", str(DEPLOY)).load_config()


def test_hub_config_trial_mode_is_loopback_with_a_shared_password(monkeypatch, tmp_path):
    config = load_hub_config(monkeypatch, tmp_path, SCARA_HUB_PASSWORD="long enough", SCARA_HUB_PORT="8123")
    assert config.JupyterHub.bind_url == "http://127.0.0.1:8123"
    assert config.JupyterHub.spawner_class.endswith("SimpleLocalProcessSpawner")
    assert config.SharedPasswordAuthenticator.user_password == "long enough"
    assert config.Spawner.environment["JUPYTER_CONFIG_PATH"] == str(DEPLOY / "jupyter")
    assert str(tmp_path) in config.JupyterHub.db_url
    assert [s["name"] for s in config.JupyterHub.services] == ["idle-culler"]


@pytest.mark.parametrize(
    ("env", "message"),
    [
        ({"SCARA_HUB_IP": "0.0.0.0", "SCARA_HUB_PASSWORD": "long enough"}, "127.0.0.1 only"),
        ({"SCARA_HUB_PASSWORD": "short"}, "SCARA_HUB_PASSWORD"),
        ({"SCARA_HUB_MODE": "cloud"}, "SCARA_HUB_MODE"),
    ],
)
def test_hub_config_refuses_an_unsafe_or_unknown_setting(monkeypatch, tmp_path, env, message):
    with pytest.raises(ValueError, match=message):
        load_hub_config(monkeypatch, tmp_path, **env)


# -- a hub with two students -----------------------------------------------------------------
CLASS_NOTEBOOK = "notebooks/02_inverse_kinematics.ipynb"  # what each student runs in the hub test


@pytest.mark.hub
@pytest.mark.timeout(600)
def test_two_students_on_a_hub_lose_nothing_and_leave_nothing_running():
    if shutil.which("configurable-http-proxy") is None:
        if os.environ.get("CI"):
            pytest.fail("configurable-http-proxy is missing: .ci/run installs it from npm")
        pytest.skip("configurable-http-proxy is not installed (npm install -g configurable-http-proxy)")
    # with Debian's Chromium (.ci/run installs it) the first student clicks the link in a real browser
    browser = shutil.which("chromium") is not None or os.access("/usr/bin/chromium", os.X_OK)
    run_id = uuid.uuid4().hex
    try:
        done = subprocess.run(
            [
                sys.executable,
                str(ROOT / "benchmarks" / "classroom.py"),
                "--students",
                "2",
                "--voila",
                "2",
                # a lighter course notebook than the benchmark's 06 (9 CPU-s a student): the hub's part is the same
                "--notebook",
                CLASS_NOTEBOOK,
                "--json",
                "--run-id",
                run_id,
                *(["--browser"] if browser else []),
            ],
            capture_output=True,
            text=True,
            timeout=560,
            cwd=ROOT,
            env=dict(os.environ, PYTHONPATH=str(ROOT)),
        )
    finally:
        left = processes_of_run(run_id)
        for proc in left:  # after a timeout: tear down what the script could not
            with contextlib.suppress(psutil.Error):
                proc.kill()
    # independently of the script's own check: no process of the run is left
    assert left == [], [p.pid for p in left]
    assert done.stdout.strip(), done.stderr[-2000:]
    report = json.loads(done.stdout)
    assert report["errors"] == 0, report["error_messages"]
    assert report["notebook"] == CLASS_NOTEBOOK and CLASS_NOTEBOOK.rpartition("/")[2] in report["link"]
    assert report["persisted"] is True and report["pull_keeps_edits"] is True
    assert report["news_prompt_off"] is True
    for key in ("server_start_s", "kernel_start_s", "notebook_s", "explorer_update_s", "peak_rss_mib"):
        assert len(report[key]) == 2 and all(v > 0 for v in report[key]), key
    assert len(report["pull_s"]) == 2 - browser and all(v > 0 for v in report["pull_s"])
    if browser:  # the link opened the notebook in JupyterLab, and no news prompt came up
        assert report["browser_link_s"] > 0 and report["browser_news_prompts"] == 0
    # closing the Voila sessions freed their kernels
    [voila] = report["voila"]
    assert voila["sessions"] == 2 and voila["failed"] == 0
    assert voila["kernels_while_open"] == 2 and voila["kernels_after_close"] == 0
    assert report["run_id"] == run_id and report["leftover"] == []
    assert done.returncode == 0


def processes_of_run(run_id: str) -> list[psutil.Process]:
    found = []
    for proc in psutil.process_iter(["pid"]):
        with contextlib.suppress(psutil.Error, OSError):
            if proc.environ().get("SCARA_CLASSROOM_RUN") == run_id:
                found.append(proc)
    return found


def test_postbuild_copies_the_course_config_and_warms_both_caches(tmp_path):
    pytest.importorskip("numba")
    done = subprocess.run(
        ["bash", str(ROOT / "postBuild")],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
        env=dict(os.environ, NB_PYTHON_PREFIX=str(tmp_path), PYTHONPATH=str(ROOT)),
    )
    assert done.returncode == 0, done.stderr[-2000:]
    source = DEPLOY / "jupyter"
    for path in (p for p in source.rglob("*") if p.is_file()):
        assert (tmp_path / "etc" / "jupyter" / path.relative_to(source)).read_bytes() == path.read_bytes()
    assert "numba cache warmed for this machine's CPU" in done.stdout
    assert "numba cache warmed for generic" in done.stdout
