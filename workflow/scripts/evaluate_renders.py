"""Rule evaluate_renders: the held-out re-synthesis table of both articulation methods (PSNR,
SSIM, lip-opening correlation), render speed, the side-by-side figure and figure 8-2."""

from pathlib import Path

import numpy as np

from speechmorph import media
from speechmorph.atomic import write_json, write_text
from speechmorph.render.evaluation import markdown, summarize
from speechmorph.report.render_figures import plot_compositing, plot_side_by_side
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
by_method = {}
for path in map(Path, sm.input.comparisons):
    by_method.setdefault(path.parent.name, []).append(np.load(path))
if not by_method:
    raise ValueError("render: no held-out utterance to evaluate (the corpus has fewer utterances than "
                     "mmm.holdout_every; set it smaller)")
summaries = {m: summarize(parts) for m, parts in by_method.items()}
chosen = sm.params.method
write_json(sm.output.metrics, summaries[chosen] | {"method": chosen, "methods": summaries})
write_text(sm.output.table, markdown(summaries))
parts = by_method[chosen]
name = sm.params.corpus_name
s = summaries[chosen]
plot_side_by_side([p["real_example"] for p in parts][:6], [p["synthetic_example"] for p in parts][:6],
                  [str(p["id"]) for p in parts][:6], sm.output.frames,
                  f"{name}: held-out frames, real (top) and re-synthesised from the alignment by the {chosen} method "
                  f"(bottom); PSNR {s['psnr_db_mean']:.1f} dB, SSIM {s['ssim_mean']:.3f}")
first = parts[0]
video = next(p for p in sm.input.videos if Path(p).stem == str(first["id"]))
mid = len(first["psnr_db"]) // 2
composite = next(f for i, f in enumerate(media.iter_frames(video)) if i == mid)
plot_compositing(first["background"], first["synthetic_example"], composite, sm.output.compositing,
                 f"{name}: {first['id']} frame {mid}: background, synthetic mouth, composite")
log.info("renders: %s", {m: {k: v for k, v in x.items() if k != "per_utterance"} for m, x in summaries.items()})
