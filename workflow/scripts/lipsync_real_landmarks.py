"""Rule lipsync_real_landmarks: dlib 68-point landmarks of the real held-out clips, and of the same
frames through the renders' encoder (the ceiling)."""

from pathlib import Path

from speechmorph.atomic import atomic_file
from speechmorph.lipsync import stage
from speechmorph.lipsync.landmarks import LandmarkDetector
from speechmorph.workflow_tools.logs import Progress, log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
paths = {Path(p).name: Path(p) / "frames.mkv" for p in sm.input.videos}
real, reencoded = stage.real_and_reencoded_landmarks(paths, sm.params.fps, LandmarkDetector(),
                                                     Progress(log, "landmarks of the real clips", len(paths)))
for out, found in ((sm.output.landmarks, real), (sm.output.reencoded, reencoded)):
    with atomic_file(out) as tmp:
        stage.save(tmp, found)
log.info("real: %d clips", len(real))
