"""Rule merge_analysis: the analysis shards as alpha.npy, beta.npy (S, N) and analysis.json."""

from speechmorph.artifacts import Region
from speechmorph import timing
from speechmorph.logs import start_job
from speechmorph.mmm.stage import merge_analysis

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
info = merge_analysis(sm.input.shards, Region(sm.input.region).box()["frames"], sm.output.analysis)
log.info("analysis: %s", info)
timing.write(sm.output.timing, {"frames": info["frames"], "frames_per_s_one_core": info["frames_per_second_one_core"]})
