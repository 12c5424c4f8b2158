"""Rule trajectory_sweep_order: one smoothness order of the sweep, every lambda, every cross-validation fold."""

from speechmorph import timing
from speechmorph.logs import start_job
from speechmorph.trajectory.stage import sweep_order

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
i, p = sm.input, sm.params
results = sweep_order(i.region, i.analysis, i.aligned, i.pca, i.flows, lams=[float(v) for v in p.lambdas],
                      order=int(sm.wildcards.order), cfg=p.trajectory, articulation_cfg=p.articulation, seed=p.seed,
                      points=sm.output.points)
timing.write(sm.output.timing, {"seconds": round(sum(r["seconds"] for r in results), 2)})
