"""Rule render_say: a render.say sentence's speech rendered as the talker saying it."""

from speechmorph.logs import start_job
from speechmorph.render.stage import Renderer
from speechmorph.say.stage import render_speech

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
i, p = sm.input, sm.params
renderer = Renderer.from_rule(i, p, p.method, fps=p.fps)
result = render_speech(renderer, i.wav, i.text, i.dictionary, i.background[0], i.background_motion[0],
                       video=sm.output.video)
log.info("%s: %d frames in %.2f s (%.1f frames/s)", sm.wildcards.name, result["frames"], result["seconds"],
         result["frames"] / max(result["seconds"], 1e-9))
