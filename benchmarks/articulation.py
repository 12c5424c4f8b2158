"""Where the default articulation method loses against the real video: variants measured on the
held-out re-synthesis, without encoding; prints one line per variant.

    .venv/bin/python benchmarks/articulation.py [--configfile configs/grid_s1.yaml] [--utterances 10]
        [--variant NAME ...] [--no-footage]

Needs a finished run under ``--results`` (default: ``results/<corpus.name>`` of params.yaml
with the ``--configfile`` overlays, whose ``articulation`` block is the default measured here):
analysis, alignment, PCA, lip-sync landmarks of the real clips, the noise model. For each
variant, the default articulator is fitted on the training utterances at the optimum of the
run's sweep (the context models of a run whose default is the window regression at their own:
:func:`context_setting`), every held-out utterance (the first
``--utterances``) is synthesised, noise added, colour-matched and composited onto its own
frames as the render stage does, and measured: mouth-region PSNR and SSIM against the real
frames, and by dlib landmarks against the real clip the opening correlation, LMD, amplitude
ratio and best lag (:mod:`speechmorph.lipsync.measures`). Variants: the default; the variance
compensation at strength 0, 1, 2; the space with a perfect trajectory (``oracle``: the
utterance's own analysed coordinates, so only the space and the choice of β lose); the
analysed α, β themselves (the MMM's reconstruction: what no trajectory can beat); which of the
oracle's two parts loses (the analysed α with the oracle's β, the oracle's α with the analysed β;
α from the shape dimensions of the utterance's own coordinates, i.e. its own mean instead of its
session's, at 6 and 15 dimensions, with the analysed β); the default
without noise; the default without the session normalisation; the default with β smoothed
over 1.5 frames (as the context models had it); the context-dependent Gaussians with 7.6
(``articulation.model: context``, the default before the window regression of
:mod:`speechmorph.trajectory.window`), with and without the variance compensation; the window
regression with other settings (``window_frames``, ``window_ridge``, ``states``, ``min_frames``);
trajectory-guided sample selection (:mod:`speechmorph.render.selection`: real training frames
chosen along the default's trajectory, warped to its shape, no noise added), along the default's
trajectory and along the oracle's. On the
synthetic corpus (where
``corpus/truth`` exists) each line also gives the held-out articulation RMS against the truth
(:mod:`speechmorph.trajectory.articulation`, every held-out utterance).

A second table composites the default's render of each held-out utterance onto other footage
(its own frames, reversed in time, one frame held; the background sequence renders from audio
use; its first frame held) and gives the landmark figures of each.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402
from speechmorph import config, media  # noqa: E402
from speechmorph.lipsync import measures  # noqa: E402
from speechmorph.lipsync import stage as lipsync_stage  # noqa: E402
from speechmorph.lipsync.landmarks import LandmarkDetector  # noqa: E402
from speechmorph.artifacts import (Alignment, Analysis, Background, Flows, IngestedUtterance, Motion, Pca,  # noqa: E402
                                   Region, SweepOptimum, SyntheticTruth)
from speechmorph.render.novel import ping_pong  # noqa: E402
from speechmorph.render import selection  # noqa: E402
from speechmorph.render.renderer import MouthModel, colour_matched, compare, composited, positive_beta  # noqa: E402
from speechmorph.trajectory import articulation, articulator, data  # noqa: E402
from speechmorph.trajectory.stage import read_sweep_rows  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
VARIANTS = {"default": {}, "variance compensation 0": {"global_variance": 0.0},
            "variance compensation 1": {"global_variance": 1.0}, "variance compensation 2": {"global_variance": 2.0},
            "oracle trajectory": {"oracle": True}, "analysed alpha, beta (MMM reconstruction)": {"analysed": True},
            "own alpha, beta from the space": {"own_alpha": True},
            "alpha from the space, own beta": {"own_beta": True},
            "alpha on 6 shape dims, own offset, own beta": {"projected": True},
            "alpha on 15 shape dims, own offset, own beta": {"projected": True, "shape_dims": 15},
            "default without noise": {"noise": False}, "no session normalisation": {"session_normalise": False},
            "beta smoothed over 1.5 frames": {"beta_smooth_frames": 1.5},
            "context models + 7.6, compensation 2": {"model": "context", "global_variance": 2.0,
                                                     "beta_smooth_frames": 1.5},
            "context models + 7.6, compensation 0": {"model": "context", "global_variance": 0.0,
                                                     "beta_smooth_frames": 1.5},
            "window of 2 frames": {"window_frames": 2}, "window of 5 frames": {"window_frames": 5},
            "window ridge 0.3": {"window_ridge": 0.3}, "window ridge 10": {"window_ridge": 10.0},
            "5 sub-phone states": {"states": 5}, "labels backed off below 100 frames": {"min_frames": 100},
            "sample selection (Wang et al. 2010)": {"selection": True},
            "sample selection, oracle trajectory": {"selection": True, "oracle": True}}


def parameters(art, u, how: dict):
    """α, β (T, N) of held-out utterance ``u`` for the variant ``how`` (see the module text)."""
    if how.get("analysed"):
        return u.alpha, u.beta
    if not {"projected", "oracle", "own_alpha", "own_beta"} & set(how):
        return art.parameters(u.phones, u.id)
    x = art.space.coordinates(u.alpha, u.coeffs)
    if how.get("projected"):                        # the space's α of the utterance's own coordinates
        return art.space.alpha(x), u.beta
    alpha, beta = art.parameters_of(art.space.normalised(x), u.id)
    return (u.alpha if how.get("own_alpha") else alpha), (u.beta if how.get("own_beta") else beta)


def selected(art, u, how: dict, selector: selection.Selector) -> np.ndarray:
    """Regions (T, h, w, 3) of held-out ``u`` by trajectory-guided sample selection along the
    default's trajectory (``oracle``: the utterance's own coordinates), in the session its
    re-synthesis takes."""
    if how.get("oracle"):
        return selector.along(art, art.space.normalised(art.space.coordinates(u.alpha, u.coeffs)), u.id)
    return selector.mouths(art, u.phones, u.id)


def composited_lips(u, syn: np.ndarray, footage: tuple, mouth: MouthModel, real_lm: dict, detector) -> tuple:
    """Synthetic regions ``syn`` (T, h, w, 3) colour-matched and composited onto ``footage``
    (frames (>= T, H, W, 3), homographies) as the render stage does; returns the regions as
    shown and the landmark comparison with the real clip of ``u``."""
    backgrounds, homs = footage
    shown = colour_matched(syn, backgrounds, homs, mouth)
    lm = detector.clip(composited(shown, backgrounds, homs, mouth))
    canonical = measures.canonical_rigid(real_lm[u.id])
    return shown, measures.compare(measures.normalise(real_lm[u.id], canonical),
                                   measures.normalise(measures.fit_length(lm, len(real_lm[u.id])), canonical))


def synthesised(mouth: MouthModel, alpha: np.ndarray, beta: np.ndarray, top_k: int, noise: bool) -> np.ndarray:
    """MMM regions (T, h, w, 3) of α, β (T, N), with the render's temporal contrast and noise (seed 0)
    when ``noise``."""
    syn = np.stack([mouth.mmm.synthesize(alpha[t], positive_beta(beta[t]), top_k) for t in range(len(alpha))])
    return mouth.noise.add_to_clip(syn, np.random.default_rng(0)) if noise else syn


def own_footage(r: Path, uid: str) -> tuple[np.ndarray, np.ndarray]:
    return media.read_frames(IngestedUtterance.of(r, uid=uid).frames), np.load(Motion.of(r, uid=uid).homographies)


def measure(r: Path, art, test, how: dict, mouth: MouthModel, real_lm: dict, detector, top_k: int) -> dict:
    frames, index = Region.of(r).frames(), Region.of(r).index()
    selector = (selection.Selector(selection.SampleBank.of(art, index, Analysis.of(r).alpha()), frames, mouth.mmm,
                                   selection.Costs()) if how.get("selection") else None)
    out = []
    for u in test:
        real = np.asarray(frames[np.flatnonzero(index["utterance"] == u.id)], np.float32) / 255
        syn = (selected(art, u, how, selector) if selector is not None
               else synthesised(mouth, *parameters(art, u, how), top_k, how.get("noise", True)))
        shown, lips = composited_lips(u, syn, own_footage(r, u.id), mouth, real_lm, detector)
        image = compare(real, shown, mouth.masks["mouth"])
        out.append([np.mean(image["psnr_db"]), np.mean(image["ssim"]), lips["opening_r"], lips["lmd"],
                    lips["amplitude_ratio"], lips["best_lag"]])
    m = np.array(out)
    return {"psnr_db": m[:, 0].mean(), "ssim": m[:, 1].mean(), "opening_r": m[:, 2].mean(), "lmd": m[:, 3].mean(),
            "amplitude_ratio": m[:, 4].mean(), "best_lag_median": float(np.median(m[:, 5]))}


def footage_table(r: Path, art, test, mouth: MouthModel, real_lm: dict, detector, top_k: int) -> None:
    """The default render of each held-out utterance (from its alignment) composited onto other
    footage: what the footage around the mouth does to the landmark figures."""
    background = Background.of(r).utterance()
    bg_frames, bg_homs = own_footage(r, background)
    print(f"\nfootage around the synthetic mouth (default; background {background})")
    print(f"{'footage':48s} {'open r':>7s} {'LMD':>5s} {'ampl.':>6s}")
    rows: dict[str, list] = {}
    for u in test:
        frames, homs = own_footage(r, u.id)
        n = len(u.phones)
        held, back, order = np.zeros(n, int), np.arange(n)[::-1], ping_pong(len(bg_frames), n)
        cases = {"own frames, own session (the held-out render)": ((frames, homs), u.id),
                 "own frames, the background's session": ((frames, homs), background),
                 "own frames reversed in time": ((frames[back], homs[back]), u.id),
                 "own first frame held": ((frames[held], homs[held]), u.id),
                 "the background sequence (as renders from audio)": ((bg_frames[order], bg_homs[order]), background),
                 "the background's first frame held": ((bg_frames[held], bg_homs[held]), background)}
        for name, (footage, session) in cases.items():
            syn = synthesised(mouth, *art.parameters(u.phones, session), top_k, True)
            lips = composited_lips(u, syn, footage, mouth, real_lm, detector)[1]
            rows.setdefault(name, []).append([lips["opening_r"], lips["lmd"], lips["amplitude_ratio"]])
    for name, values in rows.items():
        m = np.mean(values, 0)
        print(f"{name:48s} {m[0]:7.3f} {m[1]:5.2f} {m[2]:6.2f}", flush=True)


def context_setting(r: Path) -> tuple[float, int]:
    """(λ, order) of the sweep's lowest cross-validated error of the context-label Gaussians
    (``shape_untrained``): the context models' setting when the run's default is the window
    regression, whose own error does not depend on (λ, order)."""
    rows = read_sweep_rows(r / "metrics" / "trajectory_sweep.csv")
    best = min(rows, key=lambda row: float(row["shape_untrained"]))
    return float(best["lambda"]), int(best["order"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--configfile", action="append", default=[], help="overlays on params.yaml, as for snakemake")
    ap.add_argument("--results", type=Path, default=None, help="the run's folder (default: results/<corpus.name>)")
    ap.add_argument("--utterances", type=int, default=10)
    ap.add_argument("--variant", action="append", choices=list(VARIANTS),
                    help="a variant to measure (repeat; default: all)")
    ap.add_argument("--no-footage", action="store_true", help="skip the footage table")
    args = ap.parse_args()
    cv2.setNumThreads(1)
    params = config.load([REPO / "params.yaml", *args.configfile], root=REPO)
    r = args.results or REPO / "results" / params["corpus"]["name"]
    utts = data.load(Region.of(r), Analysis.of(r), Alignment.every(r), pca_dir=Pca.of(r))
    train, heldout, _ = data.split_usable(utts)
    test = sorted(heldout, key=lambda u: u.id)[: args.utterances]
    flows = Flows.of(r).arrays()["flows"]
    best = SweepOptimum.of(r).read()["default"]
    mouth = MouthModel.of_run(r, params["render"])
    real_lm = lipsync_stage.load(r / "lipsync" / "landmarks" / "real.npz")
    detector = LandmarkDetector()
    traj = params["trajectory"]
    model = params["articulation"]["model"]
    setting = (best["lambda"], best["order"]) if model == "context" else context_setting(r)
    print(f"{len(test)} held-out utterances of {r.name}; default: articulation.model {model}, compensation "
          f"{params['articulation']['global_variance']:g}; context models at lambda {setting[0]:g}, order {setting[1]}")
    known = SyntheticTruth.of(r)
    truth = ({u.id: known.of_utterance(u.id)["articulation"] for u in train + heldout}
             if known.path.is_dir() else None)
    print(f"{'variant':44s} {'PSNR dB':>8s} {'SSIM':>6s} {'open r':>7s} {'LMD':>5s} {'ampl.':>6s} {'lag':>4s}"
          + ("  articulation RMS" if truth else ""))
    chosen = {n: VARIANTS[n] for n in args.variant} if args.variant else VARIANTS
    for name, how in chosen.items():
        cfg = params["articulation"] | {k: v for k, v in how.items() if k in params["articulation"]}
        art = articulator.fit(train, flows, cfg=cfg, lam=setting[0], order=setting[1],   # the window ignores them
                              learning_rate=traj["learning_rate"],
                              iterations=traj["iterations"], every=train + heldout)
        m = measure(r, art, test, how, mouth, real_lm, detector, params["synthesis"]["top_k_beta"])
        line = (f"{name:44s} {m['psnr_db']:8.2f} {m['ssim']:6.3f} {m['opening_r']:7.3f} {m['lmd']:5.2f} "
                f"{m['amplitude_ratio']:6.2f} {m['best_lag_median'] + 0.0:+4.0f}")
        if truth and how.get("selection"):
            line += f"  {'(as default)':>16s}"
        elif truth:
            synth = {u.id: {name: dict(zip(("alpha", "beta"), parameters(art, u, how)))} for u in heldout}
            line += f"  {articulation.heldout_errors(train, heldout, synth, truth)[name]:16.4f}"
        print(line, flush=True)
        if name == "default":
            default = art
    if not args.no_footage:
        if "default" not in chosen:
            raise SystemExit("the footage table renders the default: name it in --variant or pass --no-footage")
        footage_table(r, default, test, mouth, real_lm, detector, params["synthesis"]["top_k_beta"])


if __name__ == "__main__":
    main()
