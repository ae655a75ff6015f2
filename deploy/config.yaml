# Zero to JupyterHub (the jupyterhub Helm chart, 4.x) for a class of scara-course: deploy/README.md.
#   helm upgrade --install scara jupyterhub/jupyterhub --namespace scara --create-namespace \
#     --version <chart version> --values deploy/config.yaml
# NOT run here: this machine has no Kubernetes. The values follow the chart's documented schema and
# the figures measured on the single-machine hub (benchmarks/classroom.py, table in deploy/README.md).

hub:
  config:
    JupyterHub:
      # replace with your institution's login (GitHub, GitLab, LTI, generic OAuth: oauthenticator)
      authenticator_class: shared-password
    SharedPasswordAuthenticator:
      user_password: "change me: at least 8 characters, given out in class"
    Authenticator:
      allow_all: true

singleuser:
  # built from this repository by repo2docker (environment.yml + postBuild: the course's Jupyter
  # settings installed and numba's cache warmed), with the repository outside the home folder:
  #   jupyter-repo2docker --no-run --target-repo-dir /srv/scara-course \
  #     --image-name registry.example.edu/scara-course:<git sha> .
  image:
    name: registry.example.edu/scara-course
    tag: "set-to-the-built-tag"
  cmd: jupyterhub-singleuser
  defaultUrl: /lab
  extraEnv:
    # the image's numba cache was warmed for a generic x86-64 CPU: any node can load it
    NUMBA_CPU_NAME: generic
    # nbgitpuller clones into ~/scara-course; the installed package stays in /srv/scara-course
    NBGITPULLER_APP: lab
  # measured: 390-410 MiB after a plan and an explorer update, 585 MiB peak (notebook 08),
  # all nine notebooks open 1.4 GiB
  memory:
    guarantee: 600M
    limit: 1.5G
  cpu:
    guarantee: 0.1
    limit: 1
  storage:
    capacity: 1Gi
  # kernel culling inside each server (MappingKernelManager.cull_idle_timeout 1200 s) and Voila
  # without a preheated pool come with the image (deploy/jupyter/, copied by postBuild)
  startTimeout: 300

# stop servers idle for an hour; their homes (persistent volumes) stay
cull:
  enabled: true
  timeout: 3600
  every: 300

# pull the image onto every node before class, and keep new nodes ready
prePuller:
  hook:
    enabled: true
  continuous:
    enabled: true

scheduling:
  userScheduler:
    enabled: true
  podPriority:
    enabled: true
  userPlaceholder:
    enabled: true
    replicas: 4
