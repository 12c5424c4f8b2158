"""Rule analyze_shard: alpha (6.9) and beta (QP 6.11) of one block of corpus frames."""

from speechmorph.logs import start_job
from speechmorph.mmm.stage import analyze_shard

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
info = analyze_shard(sm.input.region, sm.input.flows, sm.input.correspondences, sm.output.shard,
                     shard=int(sm.wildcards.shard), shards=sm.params.shards, solver=sm.params.solver,
                     candidates=sm.params.candidates)
log.info("shard %s: %s", sm.wildcards.shard, info)
