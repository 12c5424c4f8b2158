# The real GRID corpus, speaker 1: the 300-utterance subset shared beside the
# repository (../shared/corpora/grid_s1; see its README for the citation).
#   snakemake all --cores all --configfile configs/grid_s1.yaml
corpus:
  name: grid_s1
  kind: grid
  path: ../shared/corpora/grid_s1
  fps: 25
  shard_size: 50            # 6 jobs per per-utterance step on its 300 utterances (12 at 25): fewer jobs to start (benchmarks/pipeline.py)
stabilize:
  metric_phases: 6          # the residual motion measured on every 30th frame of each utterance (751 frames of the
                            # corpus): half the flows of 3, the medians within 0.003 px (docs/preprocessing.md)
articulation:
  global_variance: 1.0      # chosen for the default mouths (render.synthesis: samples) on the validation split (benchmarks/mouth.py): at 2 they open 1.31x the real, at 1 1.15x with the best teeth recall; MMM synthesis wants 2
render:
  heldout_utterances: 30    # every held-out utterance re-synthesised: the lip-sync, appearance and observer figures on 30
  noise_level: 0.6          # the default's camera noise at 0.6 of its cheek-fitted level and its clips' temporal
  temporal_contrast: 0.2    # contrast raised by 0.2: fine noise and frame-change std as the real clips' (README "Articulation")
sweeps:
  corpus_size: [40, 75, 150, 270]   # nested training subsets, the same 30 held-out utterances at every size
