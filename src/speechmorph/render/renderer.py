"""The renderer: the noise model, and utterances rendered from their phones onto a background
sequence, with held-out re-synthesis measured against the real video (the render stage's jobs
that use it: :mod:`.stage`).

Rendering one utterance (phones per frame, T frames): α and β trajectories from an
articulator (:mod:`speechmorph.trajectory.articulator`: the thesis' phone models and 7.6, or
the default method); each frame's mouth by MMM synthesis (6.7, top-K β of the positive
weights, renormalised); camera noise (8.1; independent per frame, or the temporal model);
composited onto the background frame through its stabilization homography (8.2); H.264 +
AAC mp4 with the utterance's audio. With ``render.synthesis: selection`` the default method's
mouths are real training frames chosen along its trajectory instead (:mod:`.selection`).

Lip opening (for the held-out comparison) is measured the same way on real and synthetic
region images: the darkness of the mouth's centre (1 - mean grey over the central third of
the mouth mask), which rises as the lips part and show the mouth cavity.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from ..artifacts import Analysis, Flows, NoiseModel, Region
from ..image_metrics import psnr, ssim
from ..mmm.model import MMM, load_model
from ..trajectory import METHODS
from . import composite, noise
from .jaw import Jaw, follow
from .encode import write_mp4


@dataclass
class MouthModel:
    """What rendering needs of the MMM stages: the ``mmm``, the region's ``masks`` (cut to the
    region: ``mouth``, ``mouth_soft``, ...), its ``box`` (region.json) and the ``noise`` model."""

    mmm: MMM
    masks: dict
    box: dict
    noise: noise.NoiseModel

    @classmethod
    def load(cls, region_dir: Path, flows_dir: Path, noise_path: Path, *, method: str, level: float = 1.0,
             contrast: float = 0.0) -> "MouthModel":
        """The MMM, masks and box of the MMM stages and the noise model of ``method``: the
        thesis' independent noise, or the default's temporal one, its fitted level times ``level``
        and with the temporal ``contrast`` (the ``render`` params ``noise_level`` and
        ``temporal_contrast``)."""
        if method not in METHODS:
            raise ValueError(f"articulation method {method!r}: expected one of {METHODS}")
        region = Region(region_dir)
        model = noise.load(noise_path)
        chosen = model.temporal(model.scale * level, model.rho, contrast) if method == "default" else \
            model.temporal(1.0, 0.0)
        return cls(load_model(Path(flows_dir)), region.masks(), region.box(), chosen)

    @classmethod
    def of_run(cls, results: Path, render: dict, method: str = "default") -> "MouthModel":
        """:meth:`load` on a finished run at ``results``, with its ``render`` params block."""
        return cls.load(Region.of(results).path, Flows.of(results).path, NoiseModel.of(results).path, method=method,
                        level=render["noise_level"], contrast=render["temporal_contrast"])


def positive_beta(beta: np.ndarray) -> np.ndarray:
    """A synthesised β row made a blend: negatives clipped to 0, renormalised (the largest
    weight alone if none is positive)."""
    b = np.maximum(beta, 0)
    if b.sum() <= 0:
        b = (beta == beta.max()).astype(float)
    return b / b.sum()


def lip_opening(region: np.ndarray, mouth: np.ndarray) -> float:
    """1 - mean grey (float [0, 1] RGB region) over the central third of the mouth mask's rows."""
    rows = np.flatnonzero(mouth.any(1))
    third = max(1, len(rows) // 3)
    centre = np.zeros_like(mouth)
    centre[rows[third]: rows[-third] + 1 if len(rows) > 2 else rows[-1] + 1] = True
    sel = mouth & centre
    return float(1 - region.mean(2)[sel].mean())


def fit_noise(frames: np.ndarray, index: dict, model: MMM, alpha: np.ndarray, beta: np.ndarray, masks: dict, *,
              count: int, clips: int, top_k: int, seed: int) -> noise.NoiseModel:
    """The noise model from ``count`` seeded valid training frames: original - reconstruction,
    the reconstruction first colour-matched to the original as compositing matches it to the
    background (otherwise the difference holds each session's lighting, not camera noise);
    then the temporal model's level and correlation (:func:`.noise.fit_temporal`) from
    ``clips`` seeded training utterances, real against their reconstructions. The level a render
    uses, and its temporal contrast, are the render's settings (:meth:`MouthModel.load`)."""
    rng = np.random.default_rng(seed)
    usable = index["valid"] & ~index["holdout"]
    valid_rows = np.flatnonzero(usable)
    rows = np.sort(rng.choice(valid_rows, min(count, len(valid_rows)), replace=False))
    ring = ring_of(masks["mouth"])

    def reconstructed(at: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Original frames ``at`` and their reconstructions, colour-matched as one sequence."""
        original = np.asarray(frames[at], np.float32) / 255
        synthetic = np.stack([model.synthesize(alpha[r], beta[r], top_k) for r in at])
        gain, offset = composite.colour_transform(synthetic, original, ring)
        return original, np.clip(synthetic * gain + offset, 0, 1)

    diffs = [np.subtract(*reconstructed(np.array([r])))[0] for r in rows]
    fitted = noise.fit(np.stack(diffs), masks["mouth"], masks["mouth_soft"])
    ids = sorted(set(index["utterance"][usable].tolist()))
    pairs = [reconstructed(np.flatnonzero(index["utterance"] == uid))
             for uid in rng.choice(ids, min(clips, len(ids)), replace=False)]
    scale, rho = noise.fit_temporal(fitted, [p[0] for p in pairs], [p[1] for p in pairs], masks["mouth"])
    return fitted.temporal(scale, rho)


def ring_of(mouth: np.ndarray) -> np.ndarray:
    """Region pixels outside the mouth mask grown by a few pixels: skin in both images."""
    return ~noise.grown_mouth(mouth)


def render(phones: list[str], articulator, mouth: MouthModel, backgrounds: np.ndarray, homographies: np.ndarray,
           *, out: Path, fps: float, top_k: int, seed: int, audio: tuple[np.ndarray, int] | None = None,
           session: str | None = None, selector=None, interpolation: int = cv2.INTER_LINEAR,
           jaw: Jaw | None = None, background_alpha: np.ndarray | None = None) -> dict:
    """Render ``phones`` (T,) onto ``backgrounds`` (at least T frames (H, W, 3) uint8) whose
    homographies (>= T, 3, 3) map reference -> frame; write ``out`` (mp4). ``articulator`` gives
    α, β (``parameters(phones, session)``; ``session``: the corpus utterance the backgrounds are
    from), the mouths made by MMM synthesis and the camera noise, or by ``selector`` when given
    (its ``mouths(articulator, phones, session)``: sample selection, :mod:`.selection`, or the
    texture of real frames, :mod:`.texture`, which keep the camera's own noise); composited with
    OpenCV's ``interpolation`` kernel. Returns the synthetic regions as composited ((T, h, w, 3)
    float32, colour matched to the background), the frame count and seconds."""
    if len(backgrounds) < len(phones):
        raise ValueError(f"{out}: {len(backgrounds)} background frames for {len(phones)} phone frames")
    t0 = time.perf_counter()
    alpha = None
    if selector is not None:
        mouths = selector.mouths(articulator, phones, session)
    else:
        alpha, beta = articulator.parameters(phones, session)
        clean = np.stack([mouth.mmm.synthesize(alpha[t], positive_beta(beta[t]), top_k)
                          for t in range(len(phones))])
        mouths = mouth.noise.add_to_clip(clean, np.random.default_rng(seed))
    shown = colour_matched(mouths, backgrounds, homographies, mouth)
    if jaw is not None and background_alpha is not None:
        alpha = articulator.parameters(phones, session)[0] if alpha is None else alpha
        backgrounds = follow(jaw, mouth.mmm, backgrounds, homographies, alpha, background_alpha)
    frames = composited(shown, backgrounds, homographies, mouth, interpolation)
    samples, rate = audio if audio is not None else (None, None)
    n = write_mp4(out, frames, fps=fps, size=backgrounds[0].shape[:2], audio=samples, audio_rate=rate)
    return {"regions": shown, "frames": n, "seconds": time.perf_counter() - t0}


def colour_matched(mouths: np.ndarray, backgrounds: np.ndarray, homographies: np.ndarray,
                   mouth: MouthModel) -> np.ndarray:
    """Synthetic regions (T, h, w, 3) float in [0, 1] matched in colour to the first T
    ``backgrounds``' own regions (one per-channel gain and offset for the clip, fitted on the
    skin around the mouth), clipped to [0, 1]: float32."""
    corner, shape = composite.corner_of(mouth.box), mouth.masks["mouth"].shape
    own = np.stack([composite.background_region(backgrounds[t], corner=corner, h=homographies[t], shape=shape)
                    for t in range(len(mouths))])
    gain, offset = composite.colour_transform(mouths, own, ring_of(mouth.masks["mouth"]))
    return np.clip(mouths * gain + offset, 0, 1).astype(np.float32)


def composited(shown: np.ndarray, backgrounds: np.ndarray, homographies: np.ndarray, mouth: MouthModel,
               interpolation: int = cv2.INTER_LINEAR):
    """The frames (H, W, 3) uint8, one per region of ``shown`` (T, h, w, 3), with the region
    blended into its background through the feathered mouth mask, warped with OpenCV's
    ``interpolation`` kernel (a generator)."""
    corner = composite.corner_of(mouth.box)
    return (composite.composite(backgrounds[t], shown[t], mouth.masks["mouth_soft"], corner=corner, h=homographies[t],
                                interpolation=interpolation)
            for t in range(len(shown)))


def compare(real: np.ndarray, synthetic: np.ndarray, mouth: np.ndarray) -> dict:
    """Per-frame PSNR and SSIM of synthetic against real regions (T, h, w, 3) float, and the
    correlation of their lip-opening trajectories."""
    p = [psnr(s, r) for s, r in zip(synthetic, real)]
    s_ = [ssim(s, r) for s, r in zip(synthetic, real)]
    lo_real = np.array([lip_opening(r, mouth) for r in real])
    lo_syn = np.array([lip_opening(s, mouth) for s in synthetic])
    corr = float(np.corrcoef(lo_real, lo_syn)[0, 1]) if lo_real.std() > 0 and lo_syn.std() > 0 else float("nan")
    return {"psnr_db": p, "ssim": s_, "lip_opening_real": lo_real.tolist(), "lip_opening_synthetic": lo_syn.tolist(),
            "lip_opening_correlation": corr}


def fit_noise_of_corpus(region_dir: Path, flows_dir: Path, analysis_dir: Path, *, count: int, clips: int, top_k: int,
                        seed: int) -> noise.NoiseModel:
    """:func:`fit_noise` on the outputs of the MMM stages."""
    region, analysis = Region(region_dir), Analysis(analysis_dir)
    return fit_noise(region.frames(), region.index(), load_model(Path(flows_dir)), analysis.alpha(), analysis.beta(),
                     region.masks(), count=count, clips=clips, top_k=top_k, seed=seed)
