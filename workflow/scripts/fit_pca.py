"""Rule fit_pca: EM-PCA of the training frames' region images, every frame projected."""

from pathlib import Path

from speechmorph.mmm.stage import fit_pca
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
validation = fit_pca(Path(sm.input.region), sm.params.pca, sm.params.seed, Path(sm.output.pca))
log.info("EM-PCA validation: %s", validation)
