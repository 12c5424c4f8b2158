"""Rule choose_reference: the neutral, closed-mouth frame the corpus is stabilized to."""

from speechmorph.atomic import write_json
from speechmorph.logs import start_job
from speechmorph.masks.reference import choose_corpus_reference

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
reference = choose_corpus_reference(sm.input.utterances, sm.input.aligned)
write_json(sm.output.reference, reference)
log.info("reference frame: %s frame %d", reference["id"], reference["frame"])
