"""Rule lipsync_landmarks: dlib 68-point landmarks and the mouth appearance of every clip of one set of renders."""

from speechmorph.lipsync import stage
from speechmorph.lipsync.landmarks import LandmarkDetector
from speechmorph.logs import Progress, start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
paths = stage.clip_paths(sm.input.videos)
found, looks = stage.landmarks_of_videos(paths, LandmarkDetector(),
                                         Progress(log, f"landmarks of {sm.wildcards.clips}", len(paths)))
stage.save_measured(sm.output.landmarks, sm.output.appearance, found, looks)
