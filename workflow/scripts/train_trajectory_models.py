"""Rule train_trajectory_models: both methods' final models, held-out errors, tables, figure 7-2's examples."""

from speechmorph.artifacts import SyntheticTruth
from speechmorph.atomic import read_json
from speechmorph.logs import start_job
from speechmorph.trajectory import stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
i, o = sm.input, sm.output
trained = stage.train_final(i.region, i.analysis, i.aligned, i.pca, i.flows, optimum=read_json(i.optimum),
                            sweep_rows=stage.read_sweep_rows(i.table), truth=SyntheticTruth.among(i.truth),
                            cfg=sm.params.trajectory, articulation_cfg=sm.params.articulation)
stage.save_final(trained, models=o.models, articulator_path=o.articulator, ablation=o.ablation, metrics=o.metrics,
                 examples=o.examples, timing_out=o.timing)
