"""Rule plot_contact_sheet: a few frames per utterance, with ground truth for the synthetic corpus."""

from speechmorph.report.contact_sheet import plot_contact_sheet
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log_to(sm.log[0])
plot_contact_sheet(sm.input.manifest, sm.input.utterances, sm.output.figure, sm.params.corpus_name,
                   sm.params.sheet["utterances"], sm.params.sheet["frames_per_utterance"], sm.params.truth_dir)
