"""Rule stabilize_utterance: warp, eye paste and crop of one utterance's frames."""

import numpy as np

from speechmorph.atomic import read_json
from speechmorph.logs import start_job
from speechmorph.stabilize.stage import stabilize_utterance

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
cfg = sm.params.stabilize
record = stabilize_utterance(sm.input.utterance, sm.input.motion, dict(np.load(sm.input.masks)),
                             out_dir=sm.output.stable, margin=read_json(sm.input.crop)["margin_px"],
                             backend=cfg["flow_backend"], every=cfg["metric_every"])
log.info("%s: %s", sm.wildcards.uid, record.get("reason") or f"{record['frames']} frames in {record['seconds']} s")
