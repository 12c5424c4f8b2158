"""Rule estimate_head_motion_<shard>: a homography per frame of each of the shard's utterances, onto the reference."""

import numpy as np

from speechmorph.logs import start_job
from speechmorph.stabilize.stage import each_utterance, estimate_motion

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
masks = dict(np.load(sm.input.masks))
each_utterance(lambda utterance, out_dir: estimate_motion(utterance, masks, cfg=sm.params.stabilize, out_dir=out_dir),
               sm.params.ids, sm.input.utterances, sm.output.motion, timing_out=sm.output.timing)
