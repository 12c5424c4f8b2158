"""Rule merge_analysis: the analysis shards as alpha.npy, beta.npy (S, N) and analysis.json."""

import json
from pathlib import Path

from speechmorph.mmm.stage import merge_analysis
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
total = json.loads((Path(sm.input.region) / "region.json").read_text())["frames"]
info = merge_analysis([Path(p) for p in sm.input.shards], total, Path(sm.output.analysis))
log.info("analysis: %s", info)
