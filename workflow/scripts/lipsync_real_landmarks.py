"""Rule lipsync_real_landmarks: dlib 68-point landmarks and mouth appearance of the real held-out clips
(and the background utterance's), and of the same frames through the renders' encoder (the ceiling)."""

from speechmorph.lipsync import stage
from speechmorph.lipsync.landmarks import LandmarkDetector
from speechmorph.logs import Progress, start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
paths = stage.real_clip_paths(sm.input.videos)
real, reencoded = stage.real_and_reencoded_landmarks(paths, fps=sm.params.fps, detector=LandmarkDetector(),
                                                     progress=Progress(log, "landmarks of the real clips", len(paths)))
for (landmarks, looks), lm_out, look_out in ((real, sm.output.landmarks, sm.output.appearance),
                                             (reencoded, sm.output.reencoded, sm.output.reencoded_appearance)):
    stage.save(lm_out, landmarks)
    stage.save_appearance(look_out, looks)
