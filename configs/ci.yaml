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
