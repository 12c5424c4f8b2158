"""Rule render_heldout: the held-out utterances rendered by one articulation method from their own
alignment onto their own real frames (re-synthesis), each compared with the real video in the MMM region."""

from speechmorph import timing
from speechmorph.logs import start_job
from speechmorph.render.stage import Renderer, render_heldout_set

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
i, p = sm.input, sm.params
renderer = Renderer.from_rule(i, p, sm.wildcards.method, fps=None)
results = render_heldout_set(renderer, list(p.ids), i.utterances, i.aligned, i.motion, i.region,
                             out_dir=sm.output.renders)
timing.write(sm.output.timing, {"frames": sum(r["frames"] for r in results.values()),
                                "seconds": round(sum(r["seconds"] for r in results.values()), 3)})
