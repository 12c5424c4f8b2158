"""Rule trajectory_sweep_point: one (lambda, order) of the sweep, every cross-validation fold."""

from speechmorph import timing
from speechmorph.atomic import write_json
from speechmorph.logs import start_job
from speechmorph.trajectory.stage import sweep_point

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
i, lam, order = sm.input, float(sm.wildcards.lam), int(sm.wildcards.order)
result = sweep_point(i.region, i.analysis, i.aligned, i.pca, i.flows, lam=lam, order=order, cfg=sm.params.trajectory,
                     articulation_cfg=sm.params.articulation, seed=sm.params.seed)
write_json(sm.output.point, timing.untimed(result))
timing.write(sm.output.timing, {"seconds": result["seconds"]})
log.info("lambda %g order %d: %d folds in %.1f s", lam, order, len(result["folds"]), result["seconds"])
