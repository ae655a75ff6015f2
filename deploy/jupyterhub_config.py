"""JupyterHub for a class of scara-course on one machine (see deploy/README.md).

Run it as is::

    SCARA_HUB_PASSWORD='a class password' jupyterhub -f deploy/jupyterhub_config.py

or drop it into The Littlest JupyterHub as ``/opt/tljh/config/jupyterhub_config.d/scara-course.py``
(TLJH then keeps its own proxy, spawner, authenticator and idle culler; this file adds the course's
settings). Settings come from environment variables, so the file itself never needs editing:

``SCARA_HUB_MODE``
    ``trial`` (default): every student is the hub's own Unix account (SimpleLocalProcessSpawner, homes
    under ``SCARA_HUB_HOMES``) with one shared password, on 127.0.0.1 only. No isolation between
    students: for trying the course out and for the load test, not for a class.
    ``class``: real Unix accounts (LocalProcessSpawner, PAM passwords), on ``SCARA_HUB_IP``.
``SCARA_HUB_IP``, ``SCARA_HUB_PORT``
    Where the hub listens (default 127.0.0.1 and 8000). Put TLS in front (``c.JupyterHub.ssl_cert``
    or a reverse proxy) before listening on anything but loopback.
``SCARA_HUB_STATE``
    Folder for the database, the cookie secret and the PID files (default: the current folder).
``SCARA_HUB_PASSWORD``, ``SCARA_HUB_USERS``
    The shared password (at least 8 characters) and, optionally, a file with the allowed user names,
    one a line (trial mode; without the file anyone with the password can log in under any name).
``SCARA_HUB_IDLE_TIMEOUT``
    Seconds after which an idle student's server is stopped (default 3600).
"""

import importlib.util
import os
import pathlib
import sys

c = get_config()  # noqa: F821 (JupyterHub's config loader provides it)

HERE = pathlib.Path(__file__).resolve().parent
# kernel culling, Voila without preheating, JupyterLab's news prompt off: deploy/jupyter/ (README)
COURSE_JUPYTER_CONFIG = HERE / "jupyter"
UNDER_TLJH = importlib.util.find_spec("tljh") is not None

# -- what every student's server gets ---------------------------------------------------------
c.Spawner.default_url = "/lab"
# measured here: 390-410 MiB after a plan and an explorer update, 585 MiB peak (notebook 08),
# all nine notebooks open 1.4 GiB; enforced by TLJH's systemd spawner and by Kubernetes, not here
c.Spawner.mem_guarantee = "600M"
c.Spawner.mem_limit = "1.5G"
c.Spawner.start_timeout = 120
c.Spawner.http_timeout = 90
if COURSE_JUPYTER_CONFIG.is_dir():  # under TLJH, copy deploy/jupyter/ into /opt/tljh/user/etc/jupyter instead
    c.Spawner.environment = {"JUPYTER_CONFIG_PATH": str(COURSE_JUPYTER_CONFIG)}

if not UNDER_TLJH:
    mode = os.environ.get("SCARA_HUB_MODE", "trial")
    if mode not in ("trial", "class"):
        raise ValueError(f"SCARA_HUB_MODE must be 'trial' or 'class', got {mode!r}")
    state = pathlib.Path(os.environ.get("SCARA_HUB_STATE", ".")).resolve()
    state.mkdir(parents=True, exist_ok=True)

    ip = os.environ.get("SCARA_HUB_IP", "127.0.0.1")
    if mode == "trial" and ip != "127.0.0.1":
        raise ValueError("trial mode gives every student the same Unix account: it listens on 127.0.0.1 only")
    c.JupyterHub.bind_url = f"http://{ip}:{int(os.environ.get('SCARA_HUB_PORT', '8000'))}"
    c.JupyterHub.hub_bind_url = "http://127.0.0.1:8081"
    c.ConfigurableHTTPProxy.api_url = "http://127.0.0.1:8001"
    c.ConfigurableHTTPProxy.pid_file = str(state / "jupyterhub-proxy.pid")
    c.JupyterHub.pid_file = str(state / "jupyterhub.pid")
    c.JupyterHub.db_url = f"sqlite:///{state / 'jupyterhub.sqlite'}"
    c.JupyterHub.cookie_secret_file = str(state / "jupyterhub_cookie_secret")

    # the servers run in the hub's own Python environment, where scara-course[hub] is installed
    c.Spawner.cmd = [str(pathlib.Path(sys.executable).with_name("jupyterhub-singleuser"))]
    c.Spawner.ip = "127.0.0.1"
    c.Spawner.env_keep = ["PATH", "PYTHONPATH", "LANG", "LC_ALL", "JUPYTERHUB_SINGLEUSER_APP"]

    if mode == "trial":
        c.JupyterHub.spawner_class = "jupyterhub.spawner.SimpleLocalProcessSpawner"
        c.SimpleLocalProcessSpawner.home_dir_template = os.environ.get(
            "SCARA_HUB_HOMES", str(state / "homes" / "{username}")
        )
        c.JupyterHub.authenticator_class = "shared-password"
        password = os.environ.get("SCARA_HUB_PASSWORD", "")
        if len(password) < 8:
            raise ValueError("set SCARA_HUB_PASSWORD to the class password (at least 8 characters)")
        c.SharedPasswordAuthenticator.user_password = password
        roster = os.environ.get("SCARA_HUB_USERS")
        if roster:
            c.Authenticator.allowed_users = {
                line.strip()
                for line in pathlib.Path(roster).read_text().splitlines()
                if line.strip() and not line.startswith("#")
            }
        else:
            c.Authenticator.allow_all = True
        if os.geteuid() == 0:  # a container or a throw-away VM; every server runs as this account
            c.Spawner.args = ["--ServerApp.allow_root=True"]
    else:
        c.JupyterHub.spawner_class = "jupyterhub.spawner.LocalProcessSpawner"
        c.JupyterHub.authenticator_class = "pam"
        c.Authenticator.allow_existing_users = True

    # stop the servers of students who left; their files stay in their homes
    c.JupyterHub.services = [
        {
            "name": "idle-culler",
            "command": [
                sys.executable,
                "-m",
                "jupyterhub_idle_culler",
                f"--timeout={int(os.environ.get('SCARA_HUB_IDLE_TIMEOUT', '3600'))}",
                "--cull-every=300",
            ],
        }
    ]
    c.JupyterHub.load_roles = [
        {
            "name": "idle-culler",
            "scopes": ["list:users", "read:users:activity", "read:servers", "delete:servers"],
            "services": ["idle-culler"],
        }
    ]
