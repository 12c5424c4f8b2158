"""Analysis of visual Turing test responses (Table 10.1) and an objective observer.

Responses are jsPsych CSV files (one per subject and paradigm) with the columns the experiment
writes: ``paradigm``, ``subject``, ``participant`` (a recruitment id, or empty), ``task``
(consent, media_check, practice, response, attention), ``trial``, ``stimuli``, ``response`` and,
on attention checks, ``expected``. Only ``response`` rows are scored, with the answer key, each
correct or not; subjects failing more attention checks than the exclusion rule allows are left
out (:func:`excluded`). Per paradigm the table gives the number of subjects, the mean % correct,
and a two-sided one-sample t-test of the subjects' % correct against 50% (``t``, ``p``), as in
Table 10.1.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
from scipy import stats

KEYS = {"single": {"r": "real", "s": "synthetic"}, "fast": {"r": "real", "s": "synthetic"},
        "double": {"1": 1, "2": 2}}


def read_key(path: Path) -> dict[str, dict]:
    """The answer key: clip name -> {utterance, kind, sound}."""
    with open(path, newline="") as fh:
        return {r["clip"]: {"utterance": r["utterance"], "kind": r["kind"], "sound": r.get("sound", "sound")}
                for r in csv.DictReader(fh)}


def score_trial(paradigm: str, *, stimuli: list[str], response: str, key: dict) -> bool:
    """Whether a response names the real clip (or the right kind) correctly."""
    answer = KEYS[paradigm].get(str(response).strip().lower())
    if paradigm == "double":
        real_at = 1 + [key[s]["kind"] for s in stimuli].index("real")
        return answer == real_at
    return answer == key[stimuli[0]]["kind"]


def read_rows(paths: list[Path]) -> list[dict]:
    """Every row of the jsPsych CSVs the experiment saved (a file of an older export without a
    ``task`` column has answer rows only)."""
    rows = []
    for p in paths:
        with open(p, newline="") as fh:
            rows += [{"task": "response", **r} if "task" not in r else r for r in csv.DictReader(fh)]
    return rows


def read_responses(paths: list[Path]) -> list[dict]:
    """The answer rows (``task`` response, a stimulus and a response) of jsPsych CSVs."""
    return answers(read_rows(paths))


def answers(rows: list[dict]) -> list[dict]:
    """The test trials' answers among ``rows`` (not practice, checks or consent)."""
    return [r for r in rows if r.get("task") == "response" and r.get("stimuli")
            and r.get("response") not in (None, "", "null")]


def subject_of(row: dict) -> tuple[str, str, str]:
    """Who answered a row: (paradigm, trial list number, recruitment id or "")."""
    return row["paradigm"], row["subject"], row.get("participant") or ""


def attention_failures(rows: list[dict]) -> dict[tuple[str, str, str], int]:
    """Failed attention checks per subject (:func:`subject_of`): a check row's ``response`` is not
    its ``expected`` key (no key pressed counts as failed). Subjects without checks are 0."""
    failed = {subject_of(r): 0 for r in rows}
    for r in rows:
        if r.get("task") == "attention":
            failed[subject_of(r)] += str(r.get("response", "")).strip().lower() != str(r.get("expected", "")).lower()
    return failed


def excluded(rows: list[dict], max_failures: int) -> set[tuple[str, str, str]]:
    """The exclusion rule: subjects who failed more than ``max_failures`` attention checks."""
    return {s for s, n in attention_failures(rows).items() if n > max_failures}


def table(rows: list[dict], key: dict) -> list[dict]:
    """Table 10.1 rows (paradigm, subjects, percent_correct, t, p) from scored answers."""
    per = {}
    for r in rows:
        if r["paradigm"] not in KEYS:
            continue
        ok = score_trial(r["paradigm"], stimuli=r["stimuli"].split("|"), response=r["response"], key=key)
        per.setdefault(r["paradigm"], {}).setdefault(subject_of(r), []).append(ok)
    out = []
    for paradigm in ("single", "fast", "double"):
        if paradigm not in per:
            continue
        scores = np.array([100 * np.mean(v) for v in per[paradigm].values()])
        t, p = stats.ttest_1samp(scores, 50.0) if len(scores) > 1 and scores.std() > 0 else (float("nan"),) * 2
        out.append({"paradigm": paradigm, "subjects": len(scores), "percent_correct": round(float(scores.mean()), 2),
                    "sd": round(float(scores.std(ddof=1)), 2) if len(scores) > 1 else None,
                    "trials": round(float(np.mean([len(v) for v in per[paradigm].values()])), 2),
                    "t": round(float(t), 3), "p": round(float(p), 4)})
    return out


NAMES = {"single": "Single pres.", "fast": "Fast single pres.", "double": "Double pres."}


def markdown(rows: list[dict]) -> str:
    lines = ["| Experiment | # subjects | % correct | t | p |", "|---|---:|---:|---:|---:|"]
    lines += [f"| {NAMES[r['paradigm']]} | {r['subjects']} | {r['percent_correct']:.1f}% | {r['t']:.3f} | {r['p']:.3f} |"
              for r in rows]
    return "\n".join(lines) + "\n"


def clip_features(frames: np.ndarray, mouth: np.ndarray) -> np.ndarray:
    """Clip-level features of (T, h, w, 3) float mouth-region frames: temporal change (mean and
    std of frame-difference energy), sharpness (mean gradient energy), fine noise (std of the
    difference from a 3x3 box blur), and mouth motion: the standard deviation of the lip
    opening (:func:`speechmorph.render.renderer.lip_opening` in the mouth mask ``mouth`` (h, w))
    and its mean absolute frame-to-frame change (speed) — cues a synthetic mouth could give
    away, by its noise or by how it moves."""
    import cv2

    from ..render.renderer import lip_opening

    opening = np.array([lip_opening(f, mouth) for f in frames])
    speed = np.abs(np.diff(opening)).mean() if len(opening) > 1 else 0.0

    grey = frames.mean(3).astype(np.float32)
    diff = np.abs(np.diff(grey, axis=0)).mean((1, 2)) if len(grey) > 1 else np.zeros(1)
    gx, gy = np.gradient(grey, axis=(1, 2))
    blur = np.stack([cv2.blur(g, (3, 3)) for g in grey])
    return np.array([diff.mean(), diff.std(), (gx ** 2 + gy ** 2).mean(), (grey - blur).std(), opening.std(), speed])


FEATURES = ("frame_change_mean", "frame_change_std", "sharpness", "fine_noise", "opening_std", "opening_speed")


def viewer_features(frames: np.ndarray, landmarks: np.ndarray, looks: dict[str, np.ndarray]) -> np.ndarray:
    """Clip-level features of what a viewer sees of the mouth (:data:`VIEWER_FEATURES`): the encoded
    clip's frames (T, H, W, 3) uint8 with their landmarks (T, 68, 2) and mouth appearance
    (:func:`speechmorph.lipsync.appearance.clip_measures`). Over the clip's fixed mouth box (the
    landmarks' mouth boxes joined): the temporal change (mean and std of the frame difference),
    sharpness (gradient energy) and fine noise of the luminance, as :func:`clip_features` has them
    on the region; the landmark opening's std and speed (IOD units); the mean teeth share, the share
    of frames showing teeth, the lips' sharpness (Laplacian variance) and colourfulness (CIELAB
    chroma of the lip ring): the cues of teeth, blur and saturation a viewer sees first."""
    import cv2

    from ..lipsync import appearance, measures

    found = ~np.isnan(landmarks).any((1, 2))
    boxes = np.array([appearance.mouth_box(landmarks[t], frames.shape[1:3]) for t in np.flatnonzero(found)])
    x0, y0 = boxes[:, :2].min(0)
    x1, y1 = boxes[:, 2:].max(0)
    grey = np.stack([cv2.cvtColor(np.ascontiguousarray(f[y0:y1, x0:x1]), cv2.COLOR_RGB2GRAY) for f in frames])
    grey = grey.astype(np.float32) / 255
    diff = np.abs(np.diff(grey, axis=0)).mean((1, 2)) if len(grey) > 1 else np.zeros(1)
    gx, gy = np.gradient(grey, axis=(1, 2))
    blur = np.stack([cv2.blur(g, (3, 3)) for g in grey])
    opening = measures.opening(measures.normalise(landmarks[found], measures.canonical_rigid(landmarks)))
    speed = np.abs(np.diff(opening)).mean() if len(opening) > 1 else 0.0
    teeth = looks["teeth"][np.isfinite(looks["teeth"])]
    chroma = np.hypot(looks["lip_lab"][:, 1], looks["lip_lab"][:, 2])
    return np.array([diff.mean(), diff.std(), (gx ** 2 + gy ** 2).mean(), (grey - blur).std(), opening.std(), speed,
                     teeth.mean() if len(teeth) else 0.0, (teeth > appearance.SHOWS_TEETH).mean() if len(teeth) else 0.0,
                     float(np.nanmean(looks["sharpness"])), float(np.nanmean(chroma))])


VIEWER_FEATURES = (*FEATURES, "teeth_share", "teeth_frames", "lip_sharpness", "lip_chroma")


def observe(real: dict[str, np.ndarray], synthetic: dict[str, np.ndarray], mouth: np.ndarray, *, folds: int,
            seed: int, fold_seeds: int = 1) -> dict:
    """The objective observer on real and synthetic region clips (uid -> (T, h, w, 3) float), by
    :func:`clip_features`: :func:`observe_features`."""
    pairs = {uid: (clip_features(real[uid], mouth), clip_features(synthetic[uid], mouth)) for uid in sorted(synthetic)}
    return observe_features(pairs, FEATURES, folds=folds, seed=seed, fold_seeds=fold_seeds)


def observe_features(pairs: dict[str, tuple[np.ndarray, np.ndarray]], names: tuple[str, ...], *, folds: int, seed: int,
                     fold_seeds: int = 1) -> dict:
    """The objective observer on the features of each utterance's (real, synthetic) clips
    (``names`` naming them): its cross-validated accuracy with the folds of ``seed``, and the mean of
    every feature per kind of clip; with ``fold_seeds`` > 1 also the accuracy's mean, min and max over
    the fold assignments of seeds ``seed`` .. ``seed + fold_seeds - 1`` (``accuracy_over_fold_seeds``:
    on 32 clips one assignment's accuracy moves by a few clips from seed to seed)."""
    uids = sorted(pairs)
    features = np.array([f for uid in uids for f in pairs[uid]])
    labels = np.array([1, 0] * len(uids))
    groups = np.repeat(uids, 2)
    if len(uids) < 2:
        return {"clips": len(labels), "accuracy": None, "note": "needs at least 2 utterances"}
    out = observer_accuracy(features, labels, groups, folds=folds, seed=seed)
    if fold_seeds > 1:
        runs = [observer_accuracy(features, labels, groups, folds=folds, seed=seed + k)["accuracy"]
                for k in range(fold_seeds)]
        out["accuracy_over_fold_seeds"] = {"seeds": fold_seeds, "mean": round(float(np.mean(runs)), 4),
                                           "min": min(runs), "max": max(runs)}
    out["feature_means"] = {kind: {name: round(float(v), 6) for name, v in zip(names, features[labels == lab].mean(0))}
                            for kind, lab in (("real", 1), ("synthetic", 0))}
    return out


def observer_accuracy(features: np.ndarray, labels: np.ndarray, groups: np.ndarray, *, folds: int, seed: int) -> dict:
    """Cross-validated accuracy of a logistic-regression observer telling real (1) from synthetic
    (0) clips; folds split by utterance (``groups``) so a pair never straddles train and test."""
    rng = np.random.default_rng(seed)
    uniq = rng.permutation(np.unique(groups))
    fold_of = {g: i % folds for i, g in enumerate(uniq)}
    correct = 0
    for k in range(folds):
        test = np.array([fold_of[g] == k for g in groups])
        if not test.any() or test.all():
            continue
        mu, sd = features[~test].mean(0), features[~test].std(0) + 1e-12
        w = _logistic((features[~test] - mu) / sd, labels[~test])
        x = np.c_[(features[test] - mu) / sd, np.ones(test.sum())]
        correct += int(((x @ w > 0).astype(int) == labels[test]).sum())
    return {"clips": int(len(labels)), "folds": folds, "accuracy": round(correct / len(labels), 4)}


def _logistic(x: np.ndarray, y: np.ndarray, ridge: float = 1e-2, iters: int = 50) -> np.ndarray:
    """Newton's method for L2-regularised logistic regression; weights (d + 1,) with the bias last."""
    x = np.c_[x, np.ones(len(x))]
    w = np.zeros(x.shape[1])
    for _ in range(iters):
        p = 1 / (1 + np.exp(-x @ w))
        grad = x.T @ (p - y) + ridge * w
        hess = (x * (p * (1 - p))[:, None]).T @ x + ridge * np.eye(len(w))
        w -= np.linalg.solve(hess, grad)
    return w
