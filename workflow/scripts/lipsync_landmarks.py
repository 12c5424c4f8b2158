"""Rule lipsync_landmarks: dlib 68-point landmarks of every clip of one set of renders."""

from pathlib import Path

from speechmorph.atomic import atomic_file
from speechmorph.lipsync import stage
from speechmorph.lipsync.landmarks import LandmarkDetector
from speechmorph.workflow_tools.logs import Progress, log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
clips = sm.wildcards.clips
videos = [Path(p) for p in sm.input.videos]
if clips.startswith("from_audio_"):                  # a folder of renders
    videos = sorted(videos[0].glob("*.mp4"))
paths = {p.stem: p for p in videos}
found = stage.landmarks_of_videos(paths, LandmarkDetector(), Progress(log, f"landmarks of {clips}", len(paths)))
with atomic_file(sm.output.landmarks) as tmp:
    stage.save(tmp, found)
log.info("%s: %d clips", clips, len(found))
