"""Rule fit_noise: the camera-noise model of 8.1 and figure 8-1."""

from speechmorph.logs import start_job
from speechmorph.render import noise
from speechmorph.render.renderer import fit_noise_of_corpus
from speechmorph.report.render_figures import plot_noise

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
p = sm.params
model = fit_noise_of_corpus(sm.input.region, sm.input.flows, sm.input.analysis, count=p.noise_images,
                            clips=p.noise_clips, top_k=p.top_k, seed=p.seed)
noise.save(sm.output.noise, model)
plot_noise(model, sm.output.figure, f"{p.corpus_name}: camera noise from {p.noise_images} frames (original - "
                                    "synthetic), before and after the mouth replacement")
