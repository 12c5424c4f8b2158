"""Rule analyze_shard: alpha (6.9) and beta (QP 6.11) of one block of corpus frames."""

from pathlib import Path

from speechmorph.mmm.stage import analyze_shard
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
info = analyze_shard(Path(sm.input.region), Path(sm.input.flows), int(sm.wildcards.shard), sm.params.shards,
                     sm.params.solver, Path(sm.output.shard))
log.info("shard %s: %s", sm.wildcards.shard, info)
