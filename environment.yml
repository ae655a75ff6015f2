# conda / mamba / Binder: conda env create -f environment.yml && conda activate scara-course
name: scara-course
channels:
  - conda-forge
dependencies:
  - python=3.11
  - numpy
  - sympy
  - matplotlib
  - ipywidgets>=8
  - pillow
  - tqdm
  - numba
  - jupyterlab>=4
  - ipympl
  - voila
  - nbgitpuller
  - pip
  - pip:
      # the package with what notebooks 11-13 import: OMPL (plan), TOPP-RA and Ruckig (motion), MuJoCo (sim)
      - -e .[plan,motion,sim]
