# GRID speaker 1 fetched from its official source (Zenodo record 3625687: the
# speaker's video archive s1.zip and alignments.zip), reduced to the same
# 300-utterance subset and checked file by file against configs/grid_s1.sha256.
# Needs network access:
#   snakemake all --cores all --configfile configs/grid_s1_fetch.yaml
corpus:
  name: grid_s1
  kind: grid
  path: data/grid_s1
  ids: configs/grid_s1.sha256
  fps: 25
  fetch:
    enabled: true
    source: https://zenodo.org/records/3625687/files
    archives: [s1.zip, alignments.zip]
    checksums: configs/grid_s1.sha256
