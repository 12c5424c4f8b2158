"""Rule estimate_head_motion: a homography per frame of one utterance, onto the reference."""

from pathlib import Path

import cv2
import numpy as np

from speechmorph.stabilize.stage import estimate_motion
from speechmorph.workflow_tools.logs import log_to

cv2.setNumThreads(1)  # one job, one core: the figures in the metrics are per core
sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
masks = dict(np.load(sm.input.masks))
record = estimate_motion(Path(sm.input.utterance), masks, sm.params.stabilize, Path(sm.output.motion))
log.info("%s: %s", sm.wildcards.uid, record.get("reason") or f"{record['frames']} frames in {record['seconds']} s")
