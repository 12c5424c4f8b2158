"""Rule render_from_audio: every held-out utterance rendered by one articulation method from its
audio and transcript alone (force-aligned as a new input is), onto the background sequence."""

from speechmorph.logs import start_job
from speechmorph.render.stage import Renderer, render_from_audio

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
i, p = sm.input, sm.params
renderer = Renderer.from_rule(i, p, sm.wildcards.method, fps=p.fps)
info = render_from_audio(renderer, i.utterances, i.background[0], i.background_motion[0], out_dir=sm.output.renders,
                         dictionary_extra=p.dictionary_extra)
log.info("%d rendered, %d failed alignment", len(info["rendered"]), len(info["alignment_failed"]))
