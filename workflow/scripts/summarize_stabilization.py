"""Rule summarize_stabilization: residual motion, speed, (synthetic) homography error, and the figure."""

from speechmorph.artifacts import CorpusMasks, SyntheticTruth
from speechmorph.atomic import read_json, write_json
from speechmorph.logs import start_job
from speechmorph.report.stabilization_figure import plot_summary
from speechmorph.stabilize.stage import summarize_corpus

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
i = sm.input
metrics, images = summarize_corpus(i.motion, i.stable, i.utterances, CorpusMasks(i.masks).arrays(), read_json(i.crop),
                                   read_json(i.reference), SyntheticTruth.among(i.truth), cfg=sm.params.stabilize)
write_json(sm.output.metrics, metrics)
plot_summary(images, metrics["residual_motion_px"], out=sm.output.figure, corpus_name=sm.params.corpus_name)
