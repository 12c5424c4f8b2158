"""Rule derive_masks: head, mouth, eye and background masks on the reference frame (figure 5-1)."""

from speechmorph.artifacts import SyntheticTruth
from speechmorph.atomic import write_json
from speechmorph.logs import start_job
from speechmorph.masks import stage
from speechmorph.report.masks_figure import plot_masks

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
ref = stage.read_reference(sm.input.reference)
metrics = stage.masks_of_corpus(ref, sm.input.utterances, sm.input.aligned, cfg=sm.params.masks,
                                truth=SyntheticTruth.among(sm.input.truth), out=sm.output.masks, threads=sm.threads)
write_json(sm.output.metrics, metrics)
plot_masks(sm.output.masks, sm.output.figure, f"{sm.params.corpus_name}: masks on {ref['id']} frame {ref['frame']}")
