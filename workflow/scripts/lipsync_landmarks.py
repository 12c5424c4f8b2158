"""Rule lipsync_landmarks: dlib 68-point landmarks of every clip of one clip set."""

from pathlib import Path

from speechmorph.atomic import atomic_file
from speechmorph.lipsync import stage
from speechmorph.lipsync.landmarks import LandmarkDetector
from speechmorph.workflow_tools.logs import Progress, log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
clips = sm.wildcards.get("clips", "real")
videos = [Path(p) for p in sm.input.videos]
if clips.startswith("from_audio_"):
    videos = sorted(videos[0].glob("*.mp4"))
if "reencoded" in sm.output.keys():             # the corpus' ingested utterance folders
    videos = [p / "frames.mkv" for p in videos]
paths = {(p.parent.name if p.name == "frames.mkv" else p.stem): p for p in videos}
detector = LandmarkDetector()
progress = Progress(log, f"landmarks of {clips}", len(paths) * (2 if "reencoded" in sm.output.keys() else 1))
found = stage.landmarks_of_videos(paths, detector, progress)
with atomic_file(sm.output.landmarks) as tmp:
    stage.save(tmp, found)
if "reencoded" in sm.output.keys():
    with atomic_file(sm.output.reencoded) as tmp:
        stage.save(tmp, stage.reencoded_landmarks(paths, sm.params.fps, detector, progress))
log.info("%s: %d clips", clips, len(found))
