"""Rule choose_crop: the crop margin, from the largest measured head motion of the corpus."""

import numpy as np

from speechmorph.artifacts import Motion
from speechmorph.atomic import write_json
from speechmorph.logs import start_job
from speechmorph.stabilize.stage import choose_crop

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
crop = choose_crop([Motion(d).record for d in sm.input.motion], sm.params.margin, np.load(sm.input.masks)["head"].shape)
write_json(sm.output.crop, crop)
log.info("crop: %s", crop)
