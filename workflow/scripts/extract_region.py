"""Rule extract_region: every stabilised frame cut to the MMM region (mouth box by default)."""

import json
from pathlib import Path

import numpy as np

from speechmorph.mmm.region import holdout_ids
from speechmorph.mmm.stage import extract_region
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
masks = dict(np.load(sm.input.masks))
margin = json.loads(Path(sm.input.crop).read_text())["margin_px"]
cfg = sm.params.mmm
held = holdout_ids(list(sm.params.ids), cfg["holdout_every"])
box = extract_region([Path(d) for d in sm.input.stable], masks, margin, cfg, held, Path(sm.output.region))
log.info("region %s; %d utterances held out", box, len(held))
