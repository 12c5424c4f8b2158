"""Rule estimate_head_motion_<shard>: a homography per frame of each of the shard's utterances, onto the reference."""

import numpy as np

from speechmorph.logs import start_job
from speechmorph.stabilize.stage import estimate_motion

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
masks = dict(np.load(sm.input.masks))
for uid, utterance, out_dir in zip(sm.params.ids, sm.input.utterances, sm.output.motion):
    record = estimate_motion(utterance, masks, cfg=sm.params.stabilize, out_dir=out_dir)
    log.info("%s: %s", uid, record.get("reason") or f"{record['frames']} frames in {record['seconds']} s")
