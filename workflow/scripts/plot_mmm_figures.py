"""Rule plot_mmm_figures: figures 6-1 (prototypes), 6-3 (original and synthetic), 6-4 (alpha, beta)."""

import json
from pathlib import Path

import numpy as np

from speechmorph.report import mmm_figures
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
model = np.load(Path(sm.input.flows) / "model.npz")
info = json.loads((Path(sm.input.prototypes) / "prototypes.json").read_text())
examples = np.load(sm.input.examples)
metrics = json.loads(Path(sm.input.metrics).read_text())
name = sm.params.corpus_name
mmm_figures.plot_prototypes(model["images"], info["prototypes"], sm.output.prototypes,
                            f"{name}: the {len(model['images'])} prototypes (I_1 first, outlined)")
mmm = metrics["reconstruction"]["mmm"]
mmm_figures.plot_reconstructions(examples["original"], examples["synthetic"], sm.output.reconstructions,
                                 f"{name}: held-out frames (top) and their MMM reconstructions (bottom); "
                                 f"PSNR {mmm['psnr_mean_db']:.1f} dB, SSIM {mmm['ssim_mean']:.3f} on "
                                 f"{metrics['evaluated_frames']} frames")
mmm_figures.plot_parameters(examples["alpha"][0], examples["beta"][0], sm.output.parameters,
                            f"{name}: analysed parameters of held-out frame (row {int(examples['rows'][0])})")
log.info("figures written")
