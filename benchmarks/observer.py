"""What the objective observer sees: held-out re-synthesis of the default method with the camera
noise scaled, the clip's temporal contrast changed, the trajectory sharpened in time, β from
fewer neighbours, or the synthesised mouth's detail raised; prints one line per variant.

    .venv/bin/python benchmarks/observer.py --configfile configs/grid_s1.yaml [--utterances 16] [--offset 0]
        [--variants 0,3]

Needs a finished run (as ``benchmarks/articulation.py``, whose synthesis and compositing it
uses). The default articulator is fitted on the training utterances; each of the first
``--utterances`` held-out utterances after ``--offset`` (sorted by id; the Turing stage uses
the first 16) is synthesised from its alignment, noise added (seed 0), colour-matched and
composited onto its own frames. Per variant: the objective observer of the Turing stage (:func:`speechmorph.turing.
analysis.observe`, 5 folds over utterances) on the real against these regions, the mean
mouth-region PSNR / SSIM and the landmark figures, and the observer's feature means of the
synthetic clips (the real clips' are printed once). Variants, against the run's noise model
(``render/noise.npz``): the camera noise's level, as a factor on the level fitted on the cheeks
(``render.noise_level``; None: the model's; its temporal correlation kept),
the temporal contrast c (``render.temporal_contrast``; None: the model's), the trajectory
z sharpened as z + g (z - G_σ z), G_σ a Gaussian in time of σ frames (an unsharp mask against
the over-smoothing of the speed), β the mean of the k nearest training frames'
(``articulation.beta_neighbours``; fewer neighbours blend fewer mouths), and the synthesised
regions made I + d (I - S I) before the contrast and the noise (``detail`` d: S a Gaussian of
1 px in space, against the blur of the blend); or the mouths by trajectory-guided sample
selection (``render.synthesis: selection``, the params' costs; no noise added).
``--fold-seeds N`` also prints the observer's accuracy averaged over N assignments of the
utterances to its folds (seeds 0 .. N-1), and its range: one assignment's accuracy on 32 clips
moves by several clips from seed to seed.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import dataclasses  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402
from scipy.ndimage import gaussian_filter, gaussian_filter1d  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import articulation as bench  # noqa: E402
from speechmorph import config  # noqa: E402
from speechmorph.artifacts import Alignment, Analysis, Flows, Pca, Region  # noqa: E402
from speechmorph.lipsync import stage as lipsync_stage  # noqa: E402
from speechmorph.lipsync.landmarks import LandmarkDetector  # noqa: E402
from speechmorph.render import selection  # noqa: E402
from speechmorph.render.renderer import MouthModel, compare  # noqa: E402
from speechmorph.trajectory import articulator, data  # noqa: E402
from speechmorph.turing import analysis  # noqa: E402

REPO = Path(__file__).resolve().parents[1]


@dataclasses.dataclass(frozen=True)
class Variant:
    """Noise level on the cheek fit and temporal contrast c (None: the model's), trajectory
    sharpening gain g and σ (frames), β neighbours k (None: the params'), image detail d;
    ``selection``: the mouths by sample selection instead (the others then do not apply; see
    the module text)."""

    noise: float | None = None
    contrast: float | None = None
    gain: float = 0.0
    sigma: float = 2.0
    k: int | None = None
    detail: float = 0.0
    selection: bool = False


V = Variant
#: V(1.0, 0.0): the default's camera before render.noise_level and render.temporal_contrast
VARIANTS = [V(), V(contrast=0.0), V(1.0, 0.0), V(0.7, 0.3), V(contrast=0.3), V(0.5, 0.2), V(0.7, 0.2), V(gain=0.5),
            V(k=3), V(detail=0.5), V(gain=0.5, sigma=1.0), V(gain=1.0, sigma=1.0), V(contrast=0.3, gain=0.5, sigma=1.0),
            V(selection=True)]
SHOWN = ("fine_noise", "sharpness", "frame_change_mean", "frame_change_std", "opening_std", "opening_speed")


def sharpened(z: np.ndarray, gain: float, sigma: float) -> np.ndarray:
    """z (T, d) + gain (z - z smoothed by a Gaussian of ``sigma`` frames in time)."""
    return z + gain * (z - gaussian_filter1d(z, sigma, axis=0, mode="nearest")) if gain else z


def detailed(regions: np.ndarray, detail: float) -> np.ndarray:
    """Regions (T, h, w, 3) in [0, 1] with their spatial detail raised (module text), clipped."""
    if not detail:
        return regions
    out = regions + detail * (regions - gaussian_filter(regions, (0, 1, 1, 0), mode="nearest"))
    return np.clip(out, 0, 1).astype(np.float32)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--configfile", action="append", default=[], help="overlays on params.yaml, as for snakemake")
    ap.add_argument("--utterances", type=int, default=16)
    ap.add_argument("--offset", type=int, default=0, help="skip this many held-out utterances (sorted by id) first")
    ap.add_argument("--variants", help="comma-separated indices into VARIANTS (default: all)")
    ap.add_argument("--fold-seeds", type=int, default=0, help="also average the observer over this many fold seeds")
    args = ap.parse_args()
    cv2.setNumThreads(1)
    params = config.load([REPO / "params.yaml", *args.configfile], root=REPO)
    r = REPO / "results" / params["corpus"]["name"]
    region = Region.of(r)
    utterances = data.load(region, Analysis.of(r), Alignment.every(r), pca_dir=Pca.of(r))
    train, heldout, _ = data.split_usable(utterances)
    test = sorted(heldout, key=lambda u: u.id)[args.offset: args.offset + args.utterances]
    mouth = MouthModel.of_run(r, params["render"])
    real_lm, detector = lipsync_stage.load(r / "lipsync" / "landmarks" / "real.npz"), LandmarkDetector()
    traj, top_k = params["trajectory"], params["synthesis"]["top_k_beta"]
    cheek_scale = mouth.noise.scale / params["render"]["noise_level"]        # the level fitted on the cheeks
    art = articulator.fit(train, Flows.of(r).arrays()["flows"], cfg=params["articulation"], lam=1, order=1,
                          learning_rate=traj["learning_rate"], iterations=traj["iterations"], every=train + heldout)
    frames, index, mask = region.frames(), region.index(), region.masks()["mouth"]
    selector = selection.Selector(selection.SampleBank.of(art, index, Analysis.of(r).alpha()), frames, mouth.mmm,
                                  selection.Costs(**params["render"]["selection"]))
    real = {u.id: np.asarray(frames[np.flatnonzero(index["utterance"] == u.id)], np.float32) / 255 for u in test}
    print(f"{len(test)} held-out utterances of {r.name}; camera noise level {mouth.noise.scale:.2f}, "
          f"rho {mouth.noise.rho:.2f}")
    print(f"{'noise':>5s} {'c':>4s} {'g':>4s} {'σ':>4s} {'k':>2s} {'d':>4s} {'observer':>8s} {'PSNR':>6s} "
          f"{'SSIM':>6s} {'open r':>6s} {'LMD':>5s} {'ampl.':>5s}  " + " ".join(f"{name:>17s}" for name in SHOWN))
    chosen = [VARIANTS[int(i)] for i in args.variants.split(",")] if args.variants else VARIANTS
    for v in chosen:
        contrast = mouth.noise.contrast if v.contrast is None else v.contrast
        scale = mouth.noise.scale if v.noise is None else cheek_scale * v.noise
        camera = mouth.noise.temporal(scale, mouth.noise.rho, contrast)
        variant = dataclasses.replace(art, neighbours=v.k or art.neighbours)
        shown, rows = {}, []
        for u in test:
            if v.selection:
                mouths = selector.mouths(art, u.phones, u.id)
            else:
                alpha, beta = variant.parameters_of(sharpened(art.trajectory(u.phones), v.gain, v.sigma), u.id)
                clean = detailed(bench.synthesised(mouth, alpha, beta, top_k, False), v.detail)
                mouths = camera.add_to_clip(clean, np.random.default_rng(0))
            regions, lips = bench.composited_lips(u, mouths, bench.own_footage(r, u.id), mouth, real_lm, detector)
            shown[u.id] = np.round(regions * 255).astype(np.float32) / 255      # as the renders store them
            image = compare(real[u.id], regions, mask)
            rows.append([np.mean(image["psnr_db"]), np.mean(image["ssim"]), lips["opening_r"], lips["lmd"],
                         lips["amplitude_ratio"]])
        seen = analysis.observe(real, shown, mask, folds=5, seed=params["seed"])
        m = np.mean(rows, 0)
        features = " ".join(f"{seen['feature_means']['synthetic'][name]:17.4f}" for name in SHOWN)
        settings = ("sample selection".rjust(28) if v.selection else
                    f"{camera.scale:5.2f} {contrast:4.2f} {v.gain:4.1f} {v.sigma:4.1f} {variant.neighbours:2d} "
                    f"{v.detail:4.1f}")
        print(f"{settings} {seen['accuracy']:8.3f} {m[0]:6.2f} {m[1]:6.3f} {m[2]:6.3f} {m[3]:5.2f} {m[4]:5.2f}  "
              f"{features}", flush=True)
        if args.fold_seeds:
            over = analysis.observe(real, shown, mask, folds=5, seed=0,
                                    fold_seeds=args.fold_seeds)["accuracy_over_fold_seeds"]
            print(f"{'':28s} observer over {args.fold_seeds} fold seeds: mean {over['mean']:.3f}, "
                  f"range {over['min']:.3f}-{over['max']:.3f}", flush=True)
    print("real clips:" + " ".join(f" {name} {seen['feature_means']['real'][name]:.4f}" for name in SHOWN))


if __name__ == "__main__":
    main()
