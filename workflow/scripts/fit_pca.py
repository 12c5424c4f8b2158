"""Rule fit_pca: EM-PCA of the training frames' region images, every frame projected."""

from speechmorph import timing
from speechmorph.logs import start_job
from speechmorph.mmm.stage import fit_pca

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
validation = fit_pca(sm.input.region, sm.output.pca, cfg=sm.params.pca, seed=sm.params.seed)
log.info("EM-PCA validation: %s", validation)
timing.write(sm.output.timing, {"fit_s": validation["fit_seconds"], "training_frames": validation["training_frames"]})
