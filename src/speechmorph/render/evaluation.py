"""The held-out re-synthesis table: per articulation method and utterance, PSNR and SSIM of the
mouth region against the real video, and the lip-opening correlation (see :mod:`.stage`)."""

from __future__ import annotations

import numpy as np


def summarize(parts: list) -> dict:
    """Summary of one method's comparisons (the ``render_heldout`` .npz files, loaded)."""
    rows = [{"utterance": str(p["id"]), "frames": int(p["frames"]), "psnr_db": float(np.mean(p["psnr_db"])),
             "ssim": float(np.mean(p["ssim"])), "lip_opening_correlation": float(p["lip_correlation"])} for p in parts]
    frames = sum(r["frames"] for r in rows)
    lip = np.array([r["lip_opening_correlation"] for r in rows])
    return {"utterances": len(rows), "frames": frames,
            "psnr_db_mean": round(float(np.concatenate([p["psnr_db"] for p in parts]).mean()), 3),
            "ssim_mean": round(float(np.concatenate([p["ssim"] for p in parts]).mean()), 4),
            "lip_opening_correlation_mean": round(float(np.nanmean(lip)), 4),
            "lip_opening_correlation_median": round(float(np.nanmedian(lip)), 4),
            "per_utterance": rows}


def markdown(summaries: dict[str, dict]) -> str:
    """Per method a block of utterance rows and an "all" row."""
    lines = ["| method | utterance | frames | PSNR (dB) | SSIM | lip-opening r |", "|---|---|---:|---:|---:|---:|"]
    for method, s in summaries.items():
        lines += [f"| {method} | {r['utterance']} | {r['frames']} | {r['psnr_db']:.2f} | {r['ssim']:.4f} | "
                  f"{r['lip_opening_correlation']:.3f} |" for r in s["per_utterance"]]
        lines.append(f"| {method} | **all** | {s['frames']} | {s['psnr_db_mean']:.2f} | {s['ssim_mean']:.4f} | "
                     f"{s['lip_opening_correlation_mean']:.3f} (mean) |")
    return "\n".join(lines) + "\n"
