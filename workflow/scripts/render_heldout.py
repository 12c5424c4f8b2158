"""Rule render_heldout: a held-out utterance rendered by one articulation method from its own
alignment onto its own real frames (re-synthesis), compared with the real video in the MMM region."""

from speechmorph import timing
from speechmorph.logs import start_job
from speechmorph.render.stage import Renderer, render_heldout

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
i, p = sm.input, sm.params
renderer = Renderer.from_rule(i, p, sm.wildcards.method, fps=None)
result = render_heldout(renderer, i.utterance, i.aligned, i.motion, i.region, video=sm.output.video,
                        comparison=sm.output.comparison)
log.info("%s (%s): %s", sm.wildcards.uid, sm.wildcards.method, result)
timing.write(sm.output.timing, {"frames": result["frames"], "seconds": round(result["seconds"], 3)})
