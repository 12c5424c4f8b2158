"""Rule evaluate_renders: the held-out re-synthesis table of both articulation methods (PSNR,
SSIM, lip-opening correlation), render speed, the side-by-side figure and figure 8-2."""

from speechmorph.logs import start_job
from speechmorph.render.stage import evaluate_heldout
from speechmorph.report.render_figures import plot_heldout

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
o = sm.output
result = evaluate_heldout(sm.input.renders, sm.input.timings, method=sm.params.method, metrics=o.metrics,
                          table=o.table, timing_out=o.timing)
plot_heldout(result, sm.params.method, frames_out=o.frames, compositing_out=o.compositing, corpus_name=sm.params.corpus_name)
