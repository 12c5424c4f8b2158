"""Rule trajectory_baselines: the Cohen-Massaro and constant baselines on the sweep's folds."""

from pathlib import Path

from speechmorph.atomic import write_json
from speechmorph.trajectory import crossval, data
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
cfg = sm.params.trajectory
train, _, _ = data.split_usable(data.load(Path(sm.input.region), Path(sm.input.analysis), Path(sm.params.align_dir)))
folds = data.folds([u.id for u in train], cfg["sweep"]["folds"], sm.params.seed)
write_json(sm.output.baseline, crossval.evaluate_baselines(train, folds))
log.info("baselines on %d folds", len(folds))
