"""Rule trajectory_sweep_order: one smoothness order of the sweep, every lambda, every cross-validation fold."""

from speechmorph import timing
from speechmorph.atomic import write_json
from speechmorph.logs import start_job
from speechmorph.trajectory.stage import sweep_order

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
i, order = sm.input, int(sm.wildcards.order)
results = sweep_order(i.region, i.analysis, i.aligned, i.pca, i.flows, lams=[float(v) for v in sm.params.lambdas],
                      order=order, cfg=sm.params.trajectory, articulation_cfg=sm.params.articulation, seed=sm.params.seed)
for path, result in zip(sm.output.points, results, strict=True):
    write_json(path, timing.untimed(result))
    log.info("lambda %g order %d: %d folds in %.1f s", result["lambda"], order, len(result["folds"]), result["seconds"])
timing.write(sm.output.timing, {"seconds": round(sum(r["seconds"] for r in results), 2)})
