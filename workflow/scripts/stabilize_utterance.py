"""Rule stabilize_utterance_<shard>: warp, eye paste and crop of the shard's utterances' frames."""

import numpy as np

from speechmorph.atomic import read_json
from speechmorph.logs import start_job
from speechmorph.stabilize.stage import stabilize_utterance

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
cfg, masks, margin = sm.params.stabilize, dict(np.load(sm.input.masks)), read_json(sm.input.crop)["margin_px"]
for uid, utterance, motion, out_dir in zip(sm.params.ids, sm.input.utterances, sm.input.motion, sm.output.stable):
    record = stabilize_utterance(utterance, motion, masks, out_dir=out_dir, margin=margin,
                                 backend=cfg["flow_backend"], every=cfg["metric_every"])
    log.info("%s: %s", uid, record.get("reason") or f"{record['frames']} frames in {record['seconds']} s")
