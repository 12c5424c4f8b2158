"""Rule choose_prototypes: Mahalanobis k-means, the nearest real frames, the reference I_1."""

from speechmorph.atomic import read_json
from speechmorph.logs import start_job
from speechmorph.mmm.stage import choose_prototypes

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
info = choose_prototypes(sm.input.region, sm.input.pca, read_json(sm.input.reference), out_dir=sm.output.prototypes,
                         count=sm.params.prototype_count, seed=sm.params.seed)
log.info("%d prototypes; I_1 = %s frame %d", info["count"], info["prototypes"][0]["utterance"],
         info["prototypes"][0]["frame"])
