"""Generate the synthetic corpus: one face per corpus, then each utterance with its ground truth.

Per utterance ``<id>`` the source folder (``folder`` corpus layout) gets
``<id>.mkv`` (lossless FFV1 video with 16-bit PCM audio), ``<id>.txt`` (the
transcript) and ``<id>.TextGrid`` (``words`` and ``phones`` tiers), and the truth
folder gets ``<id>.npz`` with

- ``articulation`` (T, 3) float64: jaw, width, protrusion per frame;
- ``homographies`` (T, 3, 3) float64: head motion, reference -> frame;
- ``blink`` (T,) float64: eyelid closure in [0, 1];
- ``displacement`` (T, 2, H, W) float32: the true mouth field of each frame
  relative to the neutral face, in reference coordinates (flow convention of the
  package: neutral pixel p moves to p + d(p));
- ``phones`` (T,) str: the phone covering each frame's centre.

The corpus-level ``face.npz`` holds ``neutral`` (H, W, 3), ``background``,
``layer_alpha`` and the reference masks ``mask_head``, ``mask_mouth``,
``mask_eyes``, ``mask_background`` (H, W) bool.
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np

from .. import media
from ..alignment import write_textgrid
from ..atomic import write_npz, write_text
from . import articulation, audio, face as face_mod, motion, script
from .ids import utterance_index

log = logging.getLogger(__name__)

#: Stream tags that keep the random streams of the face and of each utterance apart.
FACE_STREAM = 0xFACE
UTTERANCE_STREAM = 0x5EED


def make_face(cfg: dict, seed: int) -> face_mod.Face:
    """The corpus' face, deterministic from ``seed`` and the image size in ``cfg``."""
    return face_mod.make_face(cfg["height"], cfg["width"], np.random.default_rng([seed, FACE_STREAM]))


def save_face(face: face_mod.Face, path: str | Path) -> None:
    arrays = {"neutral": face.neutral, "background": face.background, "layer_alpha": face.layer_alpha}
    arrays.update({f"mask_{k}": v for k, v in face.masks.items()})
    write_npz(path, compressed=True, **arrays)


def render_frames(face: face_mod.Face, params: np.ndarray, blink: np.ndarray, homographies: np.ndarray,
                  *, noise_sigma: float, rng: np.random.Generator):
    """Yield (frame uint8 (H, W, 3), true field (2, H, W) float32) per frame."""
    for t in range(len(params)):
        layer = face_mod.articulate_face(face, params[t], float(blink[t]))
        img = face_mod.composite(face, layer, homographies[t])
        img = img + rng.normal(0.0, noise_sigma, img.shape).astype(np.float32)
        yield np.clip(np.round(img * 255), 0, 255).astype(np.uint8), face_mod.true_field(face, params[t])


def generate_utterance(uid: str, *, cfg: dict, fps: float, seed: int, face: face_mod.Face,
                       source_dir: str | Path, truth_dir: str | Path) -> dict:
    """Write one synthetic utterance (video, transcript, TextGrid) and its ground truth.

    ``cfg`` is ``corpus.synthetic`` of the params. Returns a small summary dict.
    """
    index = utterance_index(uid)
    rng = np.random.default_rng([seed, UTTERANCE_STREAM, index])
    text = script.choose_text(rng, cfg["mix"])
    words, phones = script.time_phones(text, rng)
    n_frames = int(np.ceil(phones[-1].end * fps))
    duration = n_frames / fps
    centres = (np.arange(n_frames) + 0.5) / fps
    params = articulation.articulate(phones, centres)
    g = face.geometry
    homs = motion.head_homographies(rng, centres, (g.cx, g.head_cy), translation_px=cfg["head_motion_px"])
    blink = motion.blinks(rng, centres, cfg["blink_rate_hz"])
    sound = audio.synthesize(phones, duration=duration, rate=cfg["audio_rate"], rng=rng)
    frames, fields = [], []
    for img, field in render_frames(face, params, blink, homs, noise_sigma=cfg["noise_sigma"], rng=rng):
        frames.append(img)
        fields.append(field)
    source_dir, truth_dir = Path(source_dir), Path(truth_dir)
    media.write_video(source_dir / f"{uid}.mkv", frames, fps=fps, size=(g.height, g.width),
                      audio=sound[None], audio_rate=cfg["audio_rate"])
    write_text(source_dir / f"{uid}.txt", text + "\n")
    write_textgrid(source_dir / f"{uid}.TextGrid", {"words": words, "phones": phones}, duration)
    write_npz(truth_dir / f"{uid}.npz", compressed=True, articulation=params, homographies=homs, blink=blink,
              displacement=np.stack(fields), phones=np.array(script.phone_at(phones, centres)))
    log.info("%s: %r, %d frames (%.2f s)", uid, text, n_frames, duration)
    return {"id": uid, "text": text, "frames": n_frames}
