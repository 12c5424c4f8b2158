# The real GRID corpus, speaker 1: the 300-utterance subset shared beside the
# repository (../shared/corpora/grid_s1; see its README for the citation).
#   snakemake all --cores all --configfile configs/grid_s1.yaml
corpus:
  name: grid_s1
  kind: grid
  path: ../shared/corpora/grid_s1
  fps: 25
articulation:
  global_variance: 2.0      # GRID's mouths open to the real amplitude at 2 (README "Articulation")
stabilize:
  metric_phases: 3          # residual motion on a third of every 5th frame: 40 fewer flows per clip (README "Preprocessing")
