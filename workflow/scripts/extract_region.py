"""Checkpoint extract_region: every stabilized frame of the usable utterances cut to the MMM region."""

import numpy as np

from speechmorph.atomic import read_json
from speechmorph.logs import start_job
from speechmorph.mmm.stage import extract_region
from speechmorph.split import holdout_ids

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
held = holdout_ids(list(sm.params.ids), sm.params.mmm["holdout_every"])
extract_region(sm.input.stable, sm.input.aligned, dict(np.load(sm.input.masks)), sm.output.region,
               margin=read_json(sm.input.crop)["margin_px"], cfg=sm.params.mmm, holdout=held,
               seed=sm.params.seed, keep=[read_json(f)["id"] for f in sm.input.reference] + [sm.params.background])
