"""Rule fit_noise: the camera-noise model of 8.1 and figure 8-1."""

from pathlib import Path

import numpy as np

from speechmorph.atomic import atomic_file
from speechmorph.mmm import region
from speechmorph.mmm.stage import load_model
from speechmorph.render import noise
from speechmorph.render.stage import fit_noise
from speechmorph.report.render_figures import plot_noise
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
region_dir = Path(sm.input.region)
frames = np.load(region_dir / "frames.npy", mmap_mode="r")
index = region.read_index(region_dir / "index.tsv")
masks = dict(np.load(region_dir / "masks.npz"))
alpha = np.load(Path(sm.input.analysis) / "alpha.npy")
beta = np.load(Path(sm.input.analysis) / "beta.npy")
model = fit_noise(frames, index, load_model(Path(sm.input.flows)), alpha, beta, masks, count=sm.params.noise_images,
                  clips=sm.params.noise_clips, top_k=sm.params.top_k, seed=sm.params.seed)
with atomic_file(sm.output.noise) as tmp:
    noise.save(tmp, model)
plot_noise(model, sm.output.figure, f"{sm.params.corpus_name}: camera noise from {sm.params.noise_images} frames "
                                    "(original - synthetic), before and after the mouth replacement")
log.info("noise std (mean over the region): raw %.4f, final %.4f; temporal model: scale %.3f, rho %.3f",
         model.raw_std.mean(), model.std.mean(), model.scale, model.rho)
