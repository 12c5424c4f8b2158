"""Rule extract_texture_bank: the training frames' regions resampled once from the camera frames with Lanczos-4."""

from speechmorph.artifacts import CorpusMasks
from speechmorph.logs import start_job
from speechmorph.render.texture import write_bank

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
i = sm.input
count = write_bank(i.region, i.utterances, i.motion, CorpusMasks(i.masks).arrays(), sm.output.bank)
log.info("texture bank: %d training frames", count)
