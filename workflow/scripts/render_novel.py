"""Rule render_novel: a new input (TextGrid, or audio + transcript) rendered onto the background
sequence by the chosen articulation method."""

from speechmorph.logs import start_job
from speechmorph.render.stage import Renderer, render_input

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
i, p = sm.input, sm.params
renderer = Renderer.from_rule(i, p, p.method, fps=p.fps)
result = render_input(renderer, i.sources, name=sm.wildcards.name, background_dir=i.background[0],
                      background_motion=i.background_motion[0],
                      video=sm.output.video, dictionary_extra=p.dictionary_extra)
log.info("input %s: %d frames in %.2f s", sm.wildcards.name, result["frames"], result["seconds"])
