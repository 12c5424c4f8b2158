"""Rule render_utterance: a corpus utterance's alignment rendered onto the background sequence by
the chosen articulation method."""

from speechmorph.logs import start_job
from speechmorph.render.stage import Renderer, render_corpus_utterance

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
i, p = sm.input, sm.params
renderer = Renderer.from_rule(i, p, p.method, fps=p.fps)
result = render_corpus_utterance(renderer, i.utterance, i.aligned, i.background[0], i.background_motion[0],
                                 video=sm.output.video)
log.info("utterance %s: %d frames in %.2f s", sm.wildcards.uid, result["frames"], result["seconds"])
