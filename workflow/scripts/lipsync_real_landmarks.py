"""Rule lipsync_real_landmarks: landmarks and mouth appearance of the real held-out clips (and the
background utterance's), and of their clips through the renders' encoder (the ceiling)."""

from speechmorph.lipsync import stage
from speechmorph.lipsync.landmarks import LandmarkDetector
from speechmorph.logs import Progress, start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
paths = stage.real_clip_paths(sm.input.videos)
real, reencoded = stage.real_and_reencoded_landmarks(paths, sm.input.reencoded, detector=LandmarkDetector(),
                                                     progress=Progress(log, "clips (real, re-encoded)", 2 * len(paths)))
o = sm.output
stage.save_measured(o.landmarks, o.appearance, *real)
stage.save_measured(o.reencoded, o.reencoded_appearance, *reencoded)
