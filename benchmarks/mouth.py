"""The default method's mouth texture, measured on a validation split of the training utterances
(or on the held-out ones), one line per variant: landmark lip sync and mouth appearance.

    .venv/bin/python benchmarks/mouth.py --configfile configs/grid_s1.yaml [--split validation|heldout]
        [--utterances 27] [--variant NAME ...] [--onto own|background] [--background UID ...]

Needs a finished run under ``--results`` (default ``results/<corpus.name>``). ``--split
validation`` (the default, where settings are chosen): every 10th training utterance is a
validation utterance; the default articulator is fitted on the other training utterances at the
run's optimum, and its sample bank and texture bank hold only their frames. ``--split heldout``:
the articulator is fitted on every training utterance and the held-out utterances are measured
(for the record, never to choose a setting). Each evaluated utterance is re-synthesised from its
own alignment onto its own frames as the render stage does (colour matched, composited; not
encoded), or with ``--onto background`` onto the run's background utterance (``--background``:
others, one line per background and variant), ping-ponged and in its session, as renders from audio
are; and measured against its real clip: by dlib landmarks the opening correlation and LMD
(:mod:`speechmorph.lipsync.measures`), by :mod:`speechmorph.lipsync.appearance` teeth recall and
precision, the teeth share, sharpness and frame-to-frame change as ratios to the real clip's,
lip ΔE; mouth-region PSNR / SSIM against the real (stabilized) region (onto its own frames only);
and the objective observer of the Turing stage (its viewer features, 5 folds, the mean over
``turing.observer_fold_seeds`` fold assignments) telling the renders from the real clips.
Landmarks, appearance and observer are measured, as the stages measure them, on clips through the
renders' H.264 encoder (the real ones too: the ceiling's clips).
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from dataclasses import replace  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from speechmorph import config, media  # noqa: E402
from speechmorph.artifacts import (Alignment, Analysis, Background, CorpusMasks, Flows, IngestedUtterance,  # noqa: E402
                                   Motion, Pca, Region, SweepOptimum)
from speechmorph.lipsync import appearance, measures  # noqa: E402
from speechmorph.lipsync import stage as lipsync_stage  # noqa: E402
from speechmorph.lipsync.landmarks import LandmarkDetector  # noqa: E402
from speechmorph.render import texture  # noqa: E402
from speechmorph.render.composite import corner_of  # noqa: E402
from speechmorph.render.encode import write_mp4  # noqa: E402
from speechmorph.render.jaw import Jaw, follow, footage_alpha  # noqa: E402
from speechmorph.render.novel import ping_pong  # noqa: E402
from speechmorph.render.selection import SampleBank  # noqa: E402
from speechmorph.render.renderer import MouthModel, colour_matched, compare, composited, positive_beta  # noqa: E402
from speechmorph.turing import analysis  # noqa: E402
from speechmorph.trajectory import articulator, data  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
LANCZOS = cv2.INTER_LANCZOS4
SAMPLES = texture.TextureSettings()                 # the render.samples defaults


def samples(compensation: float | None = None, jaw: float | None = None, **changes) -> tuple:
    """A variant of the default's texture: the render.samples defaults with ``changes``."""
    return "samples", "lanczos", replace(SAMPLES, **changes), LANCZOS, compensation, jaw


#: name -> (mouths: mmm | samples | oracle (samples along the utterance's own analysed coordinates), texture bank:
#: region | lanczos, the texture settings, the compositing kernel, articulation.global_variance, render.jaw_gain
#: (None: the run's params), applied onto other footage only, as the pipeline does)
VARIANTS = {
    "MMM synthesis (the default before)": ("mmm", None, None, cv2.INTER_LINEAR, None, 0.0),
    "MMM synthesis, Lanczos compositing": ("mmm", None, None, LANCZOS, None, 0.0),
    "samples (render.samples defaults)": samples(),
    "samples, region bank, bilinear compositing": ("samples", "region", SAMPLES, cv2.INTER_LINEAR, None, None),
    "samples, oracle trajectory": ("oracle", "lanczos", SAMPLES, LANCZOS, None, None),
    "samples, oracle trajectory, no jaw": ("oracle", "lanczos", SAMPLES, LANCZOS, None, 0.0),
    "samples, oracle trajectory, jaw 1": ("oracle", "lanczos", SAMPLES, LANCZOS, None, 1.0),
    "samples, no jaw": samples(jaw=0.0),
    "samples, jaw 1": samples(jaw=1.0),
    "samples, jaw 1.5": samples(jaw=1.5),
    "samples, jaw 2": samples(jaw=2.0),
    "samples, jaw 0.5": samples(jaw=0.5),
    "samples, no warp smoothing": samples(warp_smoothing=0.0),
    "samples, warp smoothing 1.5": samples(warp_smoothing=1.5),
    "samples, warp smoothing 3": samples(warp_smoothing=3.0),
    "samples, warp smoothing 4": samples(warp_smoothing=4.0),
    "samples, no rigid opening": samples(rigid_below=0.0),
    "samples, rigid below 0.3": samples(rigid_below=0.3),
    "samples, rigid below 0.7": samples(rigid_below=0.7),
    "samples, no rigid opening, no warp smoothing": samples(rigid_below=0.0, warp_smoothing=0.0),
    "samples, no window": samples(window=0),
    "samples, window 3": samples(window=3),
    "samples, query gain 1": samples(query_gain=1.0),
    "samples, query gain 1.5": samples(query_gain=1.5),
    "samples, query gain 2.5": samples(query_gain=2.5),
    "samples, 2 candidates": samples(candidates=2),
    "samples, 8 candidates, no window, query gain 1": samples(candidates=8, window=0, query_gain=1.0),
    "samples, compensation 2": samples(2.0),
    "samples, compensation 1": samples(1.0),
    "samples, compensation 0.75": samples(0.75),
    "samples, compensation 0.5": samples(0.5),
}


def encoded(frames: list[np.ndarray], fps: float) -> np.ndarray:
    """``frames`` (H, W, 3) uint8 through the renders' H.264 encoder and back: (T, H, W, 3) uint8."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "clip.mp4"
        write_mp4(path, frames, fps=fps, size=frames[0].shape[:2])
        return media.read_frames(path)


def viewed(frames: np.ndarray, landmarks: np.ndarray) -> tuple[dict, np.ndarray]:
    """The mouth appearance and the observer's viewer features of an encoded clip."""
    look = appearance.clip_measures(list(frames), landmarks)
    return look, analysis.viewer_features(frames, landmarks, look)


def lanczos_bank(r: Path, index: dict, ids: set[str], masks: dict, box: dict) -> np.ndarray:
    """(S, h, w, 3) uint8 in the region's row order: the Lanczos texture regions of utterances ``ids``
    (zeros elsewhere)."""
    bank = np.zeros((len(index["utterance"]), box["height"], box["width"], 3), np.uint8)
    for uid in sorted(ids):
        rows = np.flatnonzero(index["utterance"] == uid)
        frames = media.read_frames(IngestedUtterance.of(r, uid=uid).frames)[: len(rows)]
        bank[rows] = texture.texture_regions(frames, np.load(Motion.of(r, uid=uid).homographies), masks, box)
    return bank


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--configfile", action="append", default=[], help="overlays on params.yaml, as for snakemake")
    ap.add_argument("--results", type=Path, default=None)
    ap.add_argument("--split", choices=("validation", "heldout"), default="validation")
    ap.add_argument("--utterances", type=int, default=27)
    ap.add_argument("--variant", action="append", choices=list(VARIANTS))
    ap.add_argument("--onto", choices=("own", "background"), default="own",
                    help="composite onto the utterance's own frames, or onto the background as renders from audio are")
    ap.add_argument("--background", action="append", help="--onto background: this utterance (default: the run's)")
    ap.add_argument("--features", type=Path, default=None,
                    help="also write the observer's viewer features of every clip to this .npz (keys <variant>|<uid>; "
                         "the real clips' under real|<uid>)")
    args = ap.parse_args()
    cv2.setNumThreads(1)
    params = config.load([REPO / "params.yaml", *args.configfile], root=REPO)
    r = args.results or REPO / "results" / params["corpus"]["name"]
    region = Region.of(r)
    index, box = dict(region.index()), region.box()
    utts = data.load(region, Analysis.of(r), Alignment.every(r), pca_dir=Pca.of(r))
    train, heldout, _ = data.split_usable(utts)
    if args.split == "validation":
        test = sorted(train, key=lambda u: u.id)[::10][: args.utterances]
        fit = [u for u in train if u not in test]
        index["holdout"] = index["holdout"] | np.isin(index["utterance"], [u.id for u in test])
    else:
        test, fit = sorted(heldout, key=lambda u: u.id)[: args.utterances], train
    best = SweepOptimum.of(r).read()["default"]
    traj = params["trajectory"]
    flows = Flows.of(r).arrays()["flows"]
    arts = {}

    def art_of(gv: float | None):
        """The default articulator fitted on ``fit`` (``gv``: another articulation.global_variance)."""
        key = params["articulation"]["global_variance"] if gv is None else gv
        if key not in arts:
            arts[key] = articulator.fit(fit, flows, cfg=params["articulation"] | {"global_variance": key},
                                        lam=best["lambda"], order=best["order"], learning_rate=traj["learning_rate"],
                                        iterations=traj["iterations"], every=train + heldout)
        return arts[key]

    art = art_of(None)
    mouth = MouthModel.of_run(r, params["render"])
    bank = SampleBank.of(art, index, Analysis.of(r).alpha())
    t0 = time.perf_counter()
    banks = {"region": region.frames(), "lanczos": lanczos_bank(r, index, {u.id for u in fit}, CorpusMasks.of(r).arrays(),
                                                                 box)}
    print(f"{args.split}: {len(test)} utterances, articulator on {len(fit)}; Lanczos bank of "
          f"{len(bank.rows)} frames in {time.perf_counter() - t0:.0f} s", flush=True)
    real_lm = lipsync_stage.load(r / "lipsync" / "landmarks" / "real.npz") if args.split == "heldout" else {}
    detector, frames, fps = LandmarkDetector(), region.frames(), params["corpus"]["fps"]
    real_of, real_seen = {}, {}
    backgrounds = (args.background or [Background.of(r).utterance()]) if args.onto == "background" else [None]
    alpha_all = Analysis.of(r).alpha()

    def footage(uid: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A background utterance's frames, homographies and analysed α (:func:`footage_alpha`)."""
        video = media.read_frames(IngestedUtterance.of(r, uid=uid).frames)
        return video, np.load(Motion.of(r, uid=uid).homographies), footage_alpha(index, alpha_all, uid, len(video))

    footage_of = {b: footage(b) for b in backgrounds if b is not None}
    for u in test:
        video = media.read_frames(IngestedUtterance.of(r, uid=u.id).frames)
        lm = real_lm.get(u.id)
        lm = detector.clip(video) if lm is None else lm
        real_of[u.id] = (video, np.load(Motion.of(r, uid=u.id).homographies), lm,
                         appearance.clip_measures(list(video), lm))
        clip = encoded(list(video), fps)
        real_seen[u.id] = viewed(clip, detector.clip(clip))[1]
    print(f"{'variant':48s} {'PSNR':>6s} {'SSIM':>6s} {'r':>6s} {'LMD':>5s} {'ampl.':>5s} {'recall':>6s} {'prec.':>6s} "
          f"{'teeth':>6s} {'sharp':>6s} {'change':>6s} {'ΔE':>5s} {'obs.':>5s} {'fps':>5s}")
    dumped = {f"real|{u}": f for u, f in real_seen.items()}
    for onto, name in [(b, v) for b in backgrounds for v in args.variant or VARIANTS]:
        kind, which, settings, kernel, gv, jaw_gain = VARIANTS[name]
        jaw_gain = params["render"]["jaw_gain"] if jaw_gain is None else jaw_gain
        follows = Jaw.of(mouth.masks["mouth"], corner_of(mouth.box), jaw_gain) if jaw_gain else None
        art = art_of(gv)
        rows, lips, images, seen, spent, count = [], [], [], {}, 0.0, 0
        for u in test:
            video, homs, lm, real_look = real_of[u.id]
            z = (art.space.normalised(art.space.coordinates(u.alpha, u.coeffs)) if kind == "oracle"
                 else art.trajectory(u.phones))
            footage = u.id if onto is None else onto
            if onto is not None:
                frames_of, homs_of, alpha_of = footage_of[onto]
                order = ping_pong(min(len(frames_of), len(homs_of), len(alpha_of)), len(z))
                video, homs, own_alpha = frames_of[order], homs_of[order], alpha_of[order]
            else:
                own_alpha = u.alpha
            alpha, beta = art.parameters_of(z, footage)
            t1 = time.perf_counter()
            if kind == "mmm":
                syn = np.stack([mouth.mmm.synthesize(alpha[t], positive_beta(beta[t]), params["synthesis"]["top_k_beta"])
                                for t in range(len(alpha))])
                syn = mouth.noise.add_to_clip(syn, np.random.default_rng(0))
            else:
                session = art.space.place(np.zeros((1, z.shape[1])), footage)[0] / art.space.scale
                syn = texture.textures(bank, banks[which], mouth.mmm, z, alpha, session, settings)
            shown = colour_matched(syn, video, homs, mouth)
            moved = follow(follows, mouth.mmm, video, homs, alpha, own_alpha) if follows and onto else video
            out = list(composited(shown, moved, homs, mouth, kernel))
            spent, count = spent + time.perf_counter() - t1, count + len(out)
            out = encoded(out, fps)
            got = detector.clip(out)
            canonical = measures.canonical_rigid(lm)
            lips.append(measures.compare(measures.normalise(lm, canonical),
                                         measures.normalise(measures.fit_length(got, len(lm)), canonical)))
            look, seen[u.id] = viewed(out, got)
            rows.append(appearance.compare(real_look, look))
            if onto is None:
                real = np.asarray(frames[np.flatnonzero(region.index()["utterance"] == u.id)], np.float32) / 255
                image = compare(real, shown, mouth.masks["mouth"])
                images.append((np.mean(image["psnr_db"]), np.mean(image["ssim"])))
            else:
                images.append((np.nan, np.nan))
        s = appearance.summary(rows)
        observer = analysis.observe_features({u: (real_seen[u], seen[u]) for u in seen}, analysis.VIEWER_FEATURES,
                                             folds=min(5, len(seen)), seed=params["seed"],
                                             fold_seeds=params["turing"]["observer_fold_seeds"])
        label = name if onto is None else f"{name}, onto {onto}"
        print(f"{label:48s} {np.mean([i[0] for i in images]):6.2f} {np.mean([i[1] for i in images]):6.3f} "
              f"{np.nanmean([x['opening_r'] for x in lips]):6.3f} {np.nanmean([x['lmd'] for x in lips]):5.2f} "
              f"{np.nanmean([x['amplitude_ratio'] for x in lips]):5.2f} "
              f"{s['teeth_recall']:6.2f} {s['teeth_precision']:6.2f} {s['teeth_ratio']:6.2f} {s['sharpness_ratio']:6.2f} "
              f"{s['change_ratio']:6.2f} {s['lip_delta_e']:5.1f} "
              f"{100 * observer['accuracy_over_fold_seeds']['mean']:5.1f} {count / spent:5.0f}", flush=True)
        dumped |= {f"{label}|{u}": f for u, f in seen.items()}
        if args.features:
            np.savez(args.features, names=np.array(analysis.VIEWER_FEATURES), **dumped)


if __name__ == "__main__":
    main()
