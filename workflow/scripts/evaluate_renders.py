"""Rule evaluate_renders: the held-out re-synthesis table (PSNR, SSIM, lip-opening correlation),
render speed, the side-by-side figure and figure 8-2."""

from pathlib import Path

import numpy as np

from speechmorph import media
from speechmorph.atomic import write_json, write_text
from speechmorph.report.render_figures import plot_compositing, plot_side_by_side
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
parts = [np.load(p) for p in sm.input.comparisons]
if not parts:
    raise ValueError("render: no held-out utterance to evaluate (the corpus has fewer utterances than "
                     "mmm.holdout_every; set it smaller)")
rows = [{"utterance": str(p["id"]), "frames": int(p["frames"]), "psnr_db": float(np.mean(p["psnr_db"])),
         "ssim": float(np.mean(p["ssim"])), "lip_opening_correlation": float(p["lip_correlation"])} for p in parts]
frames = sum(r["frames"] for r in rows)
seconds = float(sum(float(p["seconds"]) for p in parts))
lip = np.array([r["lip_opening_correlation"] for r in rows])
summary = {"utterances": len(rows), "frames": frames,
           "psnr_db_mean": round(float(np.concatenate([p["psnr_db"] for p in parts]).mean()), 3),
           "ssim_mean": round(float(np.concatenate([p["ssim"] for p in parts]).mean()), 4),
           "lip_opening_correlation_mean": round(float(np.nanmean(lip)), 4),
           "lip_opening_correlation_median": round(float(np.nanmedian(lip)), 4),
           "render_frames_per_second_one_core": round(frames / seconds, 2),
           "render_includes": "trajectory, MMM synthesis, noise, compositing, H.264 + AAC encoding"}
write_json(sm.output.metrics, summary | {"per_utterance": rows})
lines = ["| utterance | frames | PSNR (dB) | SSIM | lip-opening r |", "|---|---:|---:|---:|---:|"]
lines += [f"| {r['utterance']} | {r['frames']} | {r['psnr_db']:.2f} | {r['ssim']:.4f} | "
          f"{r['lip_opening_correlation']:.3f} |" for r in rows]
lines.append(f"| **all** | {frames} | {summary['psnr_db_mean']:.2f} | {summary['ssim_mean']:.4f} | "
             f"{summary['lip_opening_correlation_mean']:.3f} (mean) |")
write_text(sm.output.table, "\n".join(lines) + "\n")
name = sm.params.corpus_name
plot_side_by_side([p["real_example"] for p in parts][:6], [p["synthetic_example"] for p in parts][:6],
                  [str(p["id"]) for p in parts][:6], sm.output.frames,
                  f"{name}: held-out frames, real (top) and re-synthesised from the alignment (bottom); "
                  f"PSNR {summary['psnr_db_mean']:.1f} dB, SSIM {summary['ssim_mean']:.3f}")
first = parts[0]
video = next(p for p in sm.input.videos if Path(p).stem == str(first["id"]))
mid = len(first["psnr_db"]) // 2
composite = next(f for i, f in enumerate(media.iter_frames(video)) if i == mid)
plot_compositing(first["background"], first["synthetic_example"], composite, sm.output.compositing,
                 f"{name}: {first['id']} frame {mid}: background, synthetic mouth, composite")
log.info("renders: %s", summary)
