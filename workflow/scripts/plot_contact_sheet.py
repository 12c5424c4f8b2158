"""Rule plot_contact_sheet: a few frames per utterance, with ground truth for the synthetic corpus."""

from speechmorph.artifacts import SyntheticTruth
from speechmorph.logs import start_job
from speechmorph.report.contact_sheet import plot_contact_sheet

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
sheet = sm.params.sheet
plot_contact_sheet(sm.input.manifest, sm.input.utterances, out=sm.output.figure, corpus_name=sm.params.corpus_name,
                   n_utterances=sheet["utterances"], frames_per_utterance=sheet["frames_per_utterance"],
                   truth=SyntheticTruth.among(sm.input.truth))
