"""The render stage's jobs on the earlier stages' outputs: held-out re-synthesis measured against
the real video, renders from audio + transcript and of new inputs onto the background sequence,
and the held-out evaluation with its figures."""

from __future__ import annotations

import logging
from pathlib import Path

import cv2
import numpy as np

from .. import media
from ..artifacts import Alignment, Analysis, IngestedUtterance, Motion, Region, TextureBank
from .. import timing
from ..atomic import atomic_dir, write_json, write_npz, write_text
from ..logs import Progress
from ..errors import InputError
from ..align.stage import load_aligner
from ..trajectory import articulator
from ..trajectory.data import read_frame_phones
from . import selection, texture
from .bank import FrameBank
from .composite import corner_of
from .evaluation import markdown, summarize
from .jaw import Jaw, footage_alpha
from .novel import phones_from_audio, phones_of, ping_pong
from .real_clip import audio_of
from .renderer import MouthModel, compare, render

log = logging.getLogger(__name__)


#: The kernels of the compositing warp (``render.compositing``), by name.
KERNELS = {"linear": cv2.INTER_LINEAR, "lanczos": cv2.INTER_LANCZOS4}


class Renderer:
    """An articulation method's articulator and mouth model (the MMM stages' ``region``,
    ``flows``, the fitted ``noise``), with the render settings ``fps``, ``top_k``, ``seed``; the
    default method's mouths by ``synthesis`` "mmm", "selection" or "samples" (the ``render``
    params ``synthesis``, ``selection`` and ``samples``; both need the ``analysis``, samples the
    ``texture`` bank too), composited with the ``compositing`` kernel, with its camera noise at
    ``noise_level`` times the fitted level and the ``temporal_contrast``, the backgrounds' chins
    following the mouth by ``jaw_gain`` (:mod:`.jaw`; it needs the ``analysis``). The thesis-exact
    method is always MMM synthesis composited bilinearly, with the thesis' independent noise, and
    the chin kept."""

    def __init__(self, region: Path, flows: Path, noise: Path, articulator_path: Path, method: str, *, fps: float,
                 top_k: int, seed: int, analysis: Path | None = None, synthesis: str = "mmm",
                 selection_costs: dict | None = None, samples: dict | None = None, texture_bank: Path | None = None,
                 compositing: str = "linear", noise_level: float = 1.0, temporal_contrast: float = 0.0,
                 jaw_gain: float = 0.0):
        self.mouth = MouthModel.load(Path(region), Path(flows), Path(noise), method=method, level=noise_level,
                                     contrast=temporal_contrast)
        self.articulator = articulator.load(articulator_path)
        self.method, self.fps, self.top_k, self.seed = method, fps, top_k, seed
        self.selector = self.texturer = None
        if synthesis not in ("mmm", "selection", "samples"):
            raise ValueError(f"render.synthesis {synthesis!r}: expected mmm, selection or samples")
        if compositing not in KERNELS:
            raise ValueError(f"render.compositing {compositing!r}: expected one of {', '.join(KERNELS)}")
        self.interpolation = KERNELS[compositing] if method == "default" else cv2.INTER_LINEAR
        self.jaw = self.analysed = None
        if method == "default" and jaw_gain > 0:
            self.jaw = Jaw.of(self.mouth.masks["mouth"], corner_of(self.mouth.box), jaw_gain)
            self.analysed = Region(region).index(), Analysis(analysis).alpha()
        if method == "default" and synthesis != "mmm":
            mouth_region = Region(region)
            bank = selection.SampleBank.of(self.articulator, mouth_region.index(), Analysis(analysis).alpha())
            if synthesis == "selection":
                self.selector = selection.Selector(bank, mouth_region.frames(), self.mouth.mmm,
                                                   selection.Costs(**(selection_costs or {})))
            else:
                self.texturer = texture.Texturer(bank, FrameBank(TextureBank(texture_bank)), self.mouth.mmm,
                                                 texture.TextureSettings(**(samples or {})))

    @classmethod
    def from_rule(cls, inputs, params, method: str, *, fps: float | None) -> "Renderer":
        """The renderer of a render rule's ``inputs`` (region, flows, noise, articulator, analysis,
        texture) and ``params`` (top_k, seed, synthesis, selection, samples, compositing, noise_level,
        temporal_contrast, jaw_gain)."""
        bank = list(inputs.get("texture") or [])                # one file, or none (another synthesis)
        return cls(inputs.region, inputs.flows, inputs.noise, inputs.articulator, method, fps=fps, top_k=params.top_k,
                   seed=params.seed, analysis=inputs.analysis, synthesis=params.synthesis,
                   selection_costs=dict(params.selection), samples=dict(params.samples),
                   texture_bank=bank[0] if bank else None, compositing=params.compositing,
                   noise_level=params.noise_level, temporal_contrast=params.temporal_contrast, jaw_gain=params.jaw_gain)

    def onto(self, phones: list[str], backgrounds: np.ndarray, homographies: np.ndarray, out: Path, *,
             audio: tuple | None, session: str, fps: float | None = None, own_footage: bool = False) -> dict:
        """:func:`.stage.render` of ``phones`` onto frames of ``session`` (ping-ponged to length),
        at ``fps`` (default: the renderer's). ``own_footage``: the frames are those of the utterance
        being re-synthesised, whose chin already moves with this speech (it is then kept)."""
        order = ping_pong(len(backgrounds), len(phones))
        own = None if own_footage else self.background_alpha(session, len(backgrounds))
        return render(phones, self.articulator, self.mouth, backgrounds[order], homographies[order], out=Path(out),
                      fps=fps or self.fps, top_k=self.top_k, seed=self.seed, audio=audio, session=session,
                      selector=self.selector or self.texturer, interpolation=self.interpolation, jaw=self.jaw,
                      background_alpha=None if own is None else own[order])

    def background_alpha(self, session: str, frames: int) -> np.ndarray | None:
        """:func:`.jaw.footage_alpha` of corpus utterance ``session``'s first ``frames`` frames, or
        None without the chin's model."""
        return None if self.jaw is None else footage_alpha(*self.analysed, session, frames)

    def onto_utterance(self, phones: list[str], ingest_dir: Path, motion_dir: Path, out: Path, *,
                       audio: tuple | None) -> dict:
        """Render onto the frames (and head motion) of an ingested corpus utterance."""
        ingest = IngestedUtterance(ingest_dir)
        return self.onto(phones, media.read_frames(ingest.frames), np.load(Motion(motion_dir).homographies), out,
                         audio=audio, session=ingest.name)


def render_corpus_utterance(renderer: Renderer, ingest_dir: Path, aligned_dir: Path, background_dir: Path,
                            background_motion: Path, *, video: Path) -> dict:
    """A corpus utterance's alignment and audio rendered onto the background sequence."""
    return renderer.onto_utterance(read_frame_phones(Alignment(aligned_dir).frame_phones), background_dir,
                                   background_motion, video, audio=audio_of(ingest_dir))


def render_input(renderer: Renderer, sources: list[Path], *, name: str, background_dir: Path, background_motion: Path,
                 video: Path, dictionary_extra: str | None) -> dict:
    """A new input (``sources``: its ``<name>.TextGrid``, or ``<name>.wav`` + ``<name>.txt``; see
    :mod:`.novel`) rendered onto the background sequence."""
    phones, audio = phones_of(Path(sources[0]).parent, name=name, fps=renderer.fps, dictionary_extra=dictionary_extra)
    return renderer.onto_utterance(phones, background_dir, background_motion, video, audio=audio)


def render_heldout(renderer: Renderer, ingest_dir: Path, aligned_dir: Path, motion_dir: Path, region: Region,
                   index: dict, *, video: Path, comparison: Path) -> dict:
    """A held-out utterance re-synthesised from its own alignment onto its own frames, written to
    ``video``, and compared with the real frames in the MMM ``region`` (its ``index()``: ``index``)
    (``comparison``, .npz)."""
    ingest = IngestedUtterance(ingest_dir)
    rows = np.flatnonzero(index["utterance"] == ingest.name)
    if not rows.size:
        raise ValueError(f"{ingest.path}: utterance {ingest.name} was not stabilized (skipped), it cannot be rendered")
    backgrounds = media.read_frames(ingest.frames)
    result = renderer.onto(read_frame_phones(Alignment(aligned_dir).frame_phones), backgrounds,
                           np.load(Motion(motion_dir).homographies), video, audio=audio_of(ingest.path),
                           session=ingest.name, fps=ingest.record["fps"], own_footage=True)
    real = np.asarray(region.frames()[rows], np.float32) / 255
    cmp = compare(real, result["regions"], renderer.mouth.masks["mouth"])
    mid = len(real) // 2
    write_npz(comparison, id=ingest.name, psnr_db=cmp["psnr_db"], ssim=cmp["ssim"], lip_real=cmp["lip_opening_real"],
              lip_synthetic=cmp["lip_opening_synthetic"], lip_correlation=cmp["lip_opening_correlation"],
              frames=result["frames"], real_example=real[mid],
              synthetic_example=result["regions"][mid], background=backgrounds[mid],
              synthetic_regions=np.clip(np.round(result["regions"] * 255), 0, 255).astype(np.uint8))
    return {"frames": result["frames"], "seconds": result["seconds"], "psnr_db": float(np.mean(cmp["psnr_db"])),
            "ssim": float(np.mean(cmp["ssim"])), "lip_correlation": cmp["lip_opening_correlation"]}


def render_heldout_set(renderer: Renderer, ids: list[str], ingest_dirs: list[Path], aligned_dirs: list[Path],
                       motion_dirs: list[Path], region_dir: Path, *, out_dir: Path) -> dict[str, dict]:
    """:func:`render_heldout` of each utterance of ``ids`` (the three folder lists in its order)
    into ``out_dir`` (``<id>.mp4``, ``<id>.npz``; written whole or not at all); returns each one's figures."""
    results, region = {}, Region(region_dir)
    index = region.index()                                  # read once: 0.08 s on GRID
    progress = Progress(log, f"held-out renders ({renderer.method})", len(ids))
    with atomic_dir(out_dir) as tmp:
        for uid, ingest, aligned, motion in zip(ids, ingest_dirs, aligned_dirs, motion_dirs, strict=True):
            results[uid] = render_heldout(renderer, ingest, aligned, motion, region, index, video=tmp / f"{uid}.mp4",
                                          comparison=tmp / f"{uid}.npz")
            log.info("%s (%s): %s", uid, renderer.method, results[uid])
            progress.step()
    return results


def render_from_audio(renderer: Renderer, ingest_dirs: list[Path], background_dir: Path, background_motion: Path, *,
                      out_dir: Path, dictionary_extra: str | None) -> dict:
    """Every utterance of ``ingest_dirs`` rendered from its audio and transcript alone (force-aligned
    as a new input is) onto the background utterance; ``out_dir`` gets ``<id>.mp4`` and ``renders.json``."""
    background = IngestedUtterance(background_dir)
    frames, homs = media.read_frames(background.frames), np.load(Motion(background_motion).homographies)
    aligner = load_aligner(dictionary_extra)
    rendered, failed = [], {}
    progress = Progress(log, f"renders from audio ({renderer.method})", len(ingest_dirs))
    with atomic_dir(Path(out_dir)) as tmp:
        for ingest in map(IngestedUtterance, ingest_dirs):
            try:
                phones = phones_from_audio(ingest.audio_16k, transcript=ingest.record["transcript"], fps=renderer.fps,
                                           aligner=aligner)
            except InputError as err:                     # the aligner failed, or the audio is unusable
                failed[ingest.name] = str(err)
                log.warning("%s: the aligner failed (%s); not rendered", ingest.path, err)
                continue
            renderer.onto(phones, frames, homs, tmp / f"{ingest.name}.mp4", audio=audio_of(ingest.path),
                          session=background.name)
            rendered.append(ingest.name)
            progress.step()
        info = {"method": renderer.method, "background": background.name, "rendered": rendered,
                "alignment_failed": failed}
        write_json(tmp / "renders.json", info)
    return info


def evaluate_heldout(folders: list[Path], timings: list[Path], *, method: str, metrics: Path, table: Path,
                     timing_out: Path) -> dict:
    """The held-out table of every method (the render folders ``folders``, each named by its method,
    of :func:`render_heldout_set`) and ``metrics/render.json`` (the chosen ``method``'s figures);
    the render speed of each method from the render jobs' timing files ``timings`` (``<method>.json``,
    frames and seconds) to ``timing_out``; returns {"summaries", "parts", "video"}: the chosen
    method's comparisons and the video of its first for the figures."""
    by_method = {}
    for folder in map(Path, folders):
        for path in sorted(folder.glob("*.npz")):
            by_method.setdefault(folder.name, []).append(np.load(path))
    if not by_method:
        raise ValueError("render: no held-out utterance to evaluate (the corpus has fewer utterances than "
                         "mmm.holdout_every; set it smaller)")
    summaries = {m: summarize(parts) for m, parts in by_method.items()}
    write_json(metrics, summaries[method] | {"method": method, "methods": summaries})
    write_text(table, markdown(summaries))
    spent = {}
    for path, figures in zip(map(Path, timings), timing.read(timings)):
        kind = path.stem.split("_", 1)[0]
        frames, seconds = spent.get(kind, (0, 0.0))
        spent[kind] = (frames + figures["frames"], seconds + figures["seconds"])
    timing.write(timing_out, {"render_frames_per_s_one_core": {m: round(f / max(t, 1e-9), 2)
                                                               for m, (f, t) in sorted(spent.items())},
                              "method": method})
    parts = by_method[method]
    video = next(Path(f) for f in folders if Path(f).name == method) / f"{parts[0]['id']}.mp4"
    return {"summaries": summaries, "parts": parts, "video": video}
