"""Rule trajectory_baselines: the Cohen-Massaro and constant baselines on the sweep's folds."""

from speechmorph.atomic import write_json
from speechmorph.logs import start_job
from speechmorph.trajectory.stage import baselines

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
write_json(sm.output.baseline, baselines(sm.input.region, sm.input.analysis, sm.input.aligned,
                                         folds=sm.params.trajectory["sweep"]["folds"], seed=sm.params.seed))
