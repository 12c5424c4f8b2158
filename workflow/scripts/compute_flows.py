"""Rule compute_flows: corpus graph, Dijkstra tree from I_1, concatenated flows of every frame."""

from speechmorph import timing
from speechmorph.logs import start_job
from speechmorph.mmm.stage import compute_flows

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
info = compute_flows(sm.input.region, sm.input.pca, sm.input.prototypes, out_dir=sm.output.flows,
                     correspondences=sm.output.correspondences, cfg=sm.params.flows, workers=sm.threads)
log.info("flows: %s", info)
timing.write(sm.output.timing, {"graph_s": info["seconds"]["graph"], "flows_s": info["seconds"]["flows"],
                                 "flows_per_s_one_core": info["flows_per_second"], "frames": info["frames"]})
