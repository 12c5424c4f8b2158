"""Rule compute_flows: corpus graph, Dijkstra tree from I_1, concatenated flows of every frame."""

from speechmorph.logs import start_job
from speechmorph.mmm.stage import compute_flows

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
info = compute_flows(sm.input.region, sm.input.pca, sm.input.prototypes, out_dir=sm.output.flows,
                     correspondences=sm.output.correspondences, cfg=sm.params.flows, workers=sm.threads)
log.info("flows: %s", info)
