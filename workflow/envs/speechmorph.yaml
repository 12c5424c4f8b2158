# Software environment of every rule (for --software-deployment-method conda).
# The versions are those of requirements.lock; `make all` installs them into .venv.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r ../../requirements.lock
      - -e ../..
