# A tiny synthetic corpus for the workflow tests (seconds, not minutes).
corpus:
  name: ci
  synthetic:
    n_utterances: 3
    height: 120
    width: 100
    blink_rate_hz: 1.0
report:
  contact_sheet:
    utterances: 3
    frames_per_utterance: 3
mmm:
  holdout_every: 3          # one of the three utterances is held out
pca:
  components: 6
  validation_frames: 100
prototypes:
  count: 8
flows:
  neighbours: 6
analysis:
  shards: 2
  evaluate_every: 2
  solver_check_frames: 5
trajectory:
  sweep:
    lambdas: [10, 1000]
    orders: [1, 4]
    folds: 2
