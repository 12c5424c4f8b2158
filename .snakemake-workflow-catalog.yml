# The Snakemake Workflow Catalog's usage instructions for this workflow (standardized usage).
usage:
  mandatory-flags:
    desc: >
      Run from the repository (it reads params.yaml and src/); the workflow profile sets the
      jobs' resources. The built-in synthetic corpus needs no data; GRID speaker 1 is read from
      ../shared/corpora/grid_s1 (configs/grid_s1.yaml, corpus.path); a corpus of your own is a
      config file of the same form (config/README.md lists every setting).
    flags: --cores all --workflow-profile profiles/default
  software-stack-deployment:
    conda: true
    apptainer: false
    apptainer+conda: false
  report: true
