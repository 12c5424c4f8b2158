"""Rule compute_flows: corpus graph, Dijkstra tree from I_1, concatenated flows of every frame."""

from pathlib import Path

import cv2

from speechmorph.mmm.stage import compute_flows
from speechmorph.workflow_tools.logs import log_to

cv2.setNumThreads(1)  # one job, one core: the figures in the metrics are per core
sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
info = compute_flows(Path(sm.input.region), Path(sm.input.pca), Path(sm.input.prototypes), sm.params.flows,
                     Path(sm.output.flows))
log.info("flows: %s", info)
