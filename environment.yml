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
      - ompl>=2.0  # notebook 11's sampling-based planner (the plan extra)
      - -e .
