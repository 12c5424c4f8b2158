"""Rule plot_trajectory_figures: figure 7-1 (alpha_1 histograms per phone), 7-2 (trajectories)."""

from pathlib import Path

import numpy as np

from speechmorph.report import trajectory_figures
from speechmorph.trajectory import data
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
utts = data.load(Path(sm.input.region), Path(sm.input.analysis), Path(sm.params.align_dir))
train, _, _ = data.split_usable(utts)
phones = np.concatenate([u.phones for u in train])
alpha1 = np.concatenate([u.alpha[:, 1] if u.alpha.shape[1] > 1 else u.alpha[:, 0] for u in train])
chosen = trajectory_figures.nearest_phones(phones, ("w", "m", "aa", "ow"))
trajectory_figures.plot_histograms(alpha1, phones, chosen, sm.output.histograms,
                                   f"{sm.params.corpus_name}: alpha_2 (the first prototype after I_1) per phone")
trajectory_figures.plot_trajectories(np.load(sm.input.examples), sm.output.trajectories, sm.params.corpus_name)
log.info("figures written; phones shown: %s", chosen)
