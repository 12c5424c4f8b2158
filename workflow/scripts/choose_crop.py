"""Rule choose_crop: the crop margin, from the largest measured head motion of the corpus."""

import json
from pathlib import Path

import numpy as np

from speechmorph.atomic import write_json
from speechmorph.stabilize.stage import choose_crop
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
records = [json.loads((Path(d) / "record.json").read_text()) for d in sm.input.motion]
frame_size = np.load(sm.input.masks)["head"].shape
crop = choose_crop(records, sm.params.margin, frame_size)
write_json(sm.output.crop, crop)
log.info("crop: %s", crop)
