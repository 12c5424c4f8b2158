"""Rule stabilize_utterance: warp, eye paste and crop of one utterance's frames."""

import json
from pathlib import Path

import cv2
import numpy as np

from speechmorph.stabilize.stage import stabilize_utterance
from speechmorph.workflow_tools.logs import log_to

cv2.setNumThreads(1)  # one job, one core: the figures in the metrics are per core
sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
masks = dict(np.load(sm.input.masks))
cfg = sm.params.stabilize
margin = json.loads(Path(sm.input.crop).read_text())["margin_px"]
record = stabilize_utterance(Path(sm.input.utterance), Path(sm.input.motion), masks, margin, cfg["flow_backend"],
                             cfg["metric_every"], Path(sm.output.stable))
log.info("%s: %s", sm.wildcards.uid, record.get("reason") or f"{record['frames']} frames in {record['seconds']} s")
