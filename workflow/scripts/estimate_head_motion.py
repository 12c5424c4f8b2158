"""Rule estimate_head_motion: a homography per frame of one utterance, onto the reference."""

import numpy as np

from speechmorph.logs import start_job
from speechmorph.stabilize.stage import estimate_motion

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
record = estimate_motion(sm.input.utterance, dict(np.load(sm.input.masks)), cfg=sm.params.stabilize,
                         out_dir=sm.output.motion)
log.info("%s: %s", sm.wildcards.uid, record.get("reason") or f"{record['frames']} frames in {record['seconds']} s")
