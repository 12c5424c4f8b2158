"""Rule choose_prototypes: Mahalanobis k-means, the nearest real frames, the reference I_1."""

import json
from pathlib import Path

from speechmorph.mmm.stage import choose_prototypes
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
reference = json.loads(Path(sm.input.reference).read_text())
info = choose_prototypes(Path(sm.input.region), Path(sm.input.pca), reference, sm.params.prototype_count, sm.params.seed,
                         Path(sm.output.prototypes))
log.info("%d prototypes; I_1 = %s frame %d", info["count"], info["prototypes"][0]["utterance"],
         info["prototypes"][0]["frame"])
