"""Rule render_heldout: a held-out utterance rendered by one articulation method from its own
alignment onto its own real frames (re-synthesis), and compared with the real video in the MMM region."""

import json
from pathlib import Path

import cv2
import numpy as np

from speechmorph import media
from speechmorph.atomic import atomic_file
from speechmorph.mmm import region
from speechmorph.render.stage import MouthModel, audio_of, compare, render
from speechmorph.trajectory import articulator
from speechmorph.trajectory.data import read_frame_phones
from speechmorph.workflow_tools.logs import log_to

cv2.setNumThreads(1)
sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
uid = sm.wildcards.uid
region_dir = Path(sm.input.region)
index = region.read_index(region_dir / "index.tsv")
rows = np.flatnonzero(index["utterance"] == uid)
if not rows.size:
    raise ValueError(f"{sm.input.utterance}: utterance {uid} was not stabilised (skipped), it cannot be rendered")
mouth = MouthModel.load(region_dir, Path(sm.input.flows), Path(sm.input.noise), sm.wildcards.method)
phones = read_frame_phones(Path(sm.input.aligned) / "frame_phones.tsv")
backgrounds = media.read_frames(Path(sm.input.utterance) / "frames.mkv")
homs = np.load(Path(sm.input.motion) / "homographies.npy")
fps = json.loads((Path(sm.input.utterance) / "record.json").read_text())["fps"]
result = render(phones, articulator.load(sm.input.articulator), mouth, backgrounds, homs, Path(sm.output.video),
                fps=fps, top_k=sm.params.top_k, seed=sm.params.seed, audio=audio_of(Path(sm.input.utterance)), session=uid)
frames = np.load(region_dir / "frames.npy", mmap_mode="r")
real = np.asarray(frames[rows], np.float32) / 255
cmp = compare(real, result["regions"], mouth.masks["mouth"])
with atomic_file(sm.output.comparison) as tmp:
    np.savez(tmp, id=uid, psnr_db=cmp["psnr_db"], ssim=cmp["ssim"], lip_real=cmp["lip_opening_real"],
             lip_synthetic=cmp["lip_opening_synthetic"], lip_correlation=cmp["lip_opening_correlation"],
             frames=result["frames"], seconds=result["seconds"], real_example=real[len(real) // 2],
             synthetic_example=result["regions"][len(real) // 2], background=backgrounds[len(real) // 2],
             synthetic_regions=np.clip(np.round(result["regions"] * 255), 0, 255).astype(np.uint8))
log.info("%s (%s): %d frames in %.2f s; PSNR %.2f dB, SSIM %.3f, lip-opening r = %.3f", uid, sm.wildcards.method,
         result["frames"], result["seconds"], np.mean(cmp["psnr_db"]), np.mean(cmp["ssim"]),
         cmp["lip_opening_correlation"])
