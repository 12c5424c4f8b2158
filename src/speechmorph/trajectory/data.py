"""Analysed trajectories per utterance: the phone of every frame with its α and β.

Joins the MMM analysis (``alpha.npy``, ``beta.npy`` (S, N), rows as in the region's
``index.tsv``) with the align stage's ``frame_phones.tsv`` of each utterance.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..artifacts import Alignment, Analysis, Pca, Region


@dataclass
class Utterance:
    """``phones`` (T,) str, ``alpha`` and ``beta`` (T, N) float64, ``holdout``: kept out of the MMM;
    ``valid``: no blank frame (see :mod:`speechmorph.mmm.region`); ``coeffs`` (T, D): the
    frames' EM-PCA coefficients of the region, when loaded."""

    id: str
    phones: list[str]
    alpha: np.ndarray
    beta: np.ndarray
    holdout: bool
    valid: bool
    coeffs: np.ndarray | None = None

    def params(self, kind: str) -> np.ndarray:
        return self.alpha if kind == "alpha" else self.beta


#: The two trajectories of the thesis' phone models: shape α and appearance β.
KINDS = ("alpha", "beta")


def pairs(utts: list[Utterance], kind: str) -> list[tuple[list[str], np.ndarray]]:
    """(phones, trajectory of ``kind``) of each utterance: what the phone models are trained on."""
    return [(u.phones, u.params(kind)) for u in utts]


def read_frame_phones(path: Path) -> list[str]:
    with open(path, newline="") as fh:
        return [row["phone"] for row in csv.DictReader(fh, delimiter="\t")]


def load(region_dir: Path, analysis_dir: Path, align_dirs: list[Path], *,
         pca_dir: Path | None = None) -> list[Utterance]:
    """Every analysed utterance, in the row order of the region frames, with its phones from the
    per-utterance alignment folders ``align_dirs`` (and the PCA coefficients of ``pca_dir`` when given)."""
    index = Region(region_dir).index()
    analysis = Analysis(analysis_dir)
    alpha, beta = analysis.alpha(), analysis.beta()
    coeffs = Pca(pca_dir).coefficients().astype(np.float64) if pca_dir else None
    alignments = {d.name: d for d in map(Alignment, align_dirs)}
    out = []
    ids, starts = np.unique(index["utterance"], return_index=True)
    for uid, start in sorted(zip(ids, starts), key=lambda t: t[1]):
        rows = np.flatnonzero(index["utterance"] == uid)
        path = alignments[str(uid)].frame_phones
        phones = read_frame_phones(path)
        if len(phones) != len(rows):
            raise ValueError(f"{path}: {len(phones)} frame phones for {len(rows)} analysed frames")
        out.append(Utterance(str(uid), phones, alpha[rows], beta[rows], bool(index["holdout"][rows[0]]),
                             bool(index["valid"][rows].all()), None if coeffs is None else coeffs[rows]))
    return out


def folds(ids: list[str], k: int, seed: int) -> list[set[str]]:
    """``k`` disjoint test sets covering ``ids`` (a seeded shuffle dealt round-robin)."""
    order = np.random.default_rng(seed).permutation(sorted(ids))
    return [set(order[i::k].tolist()) for i in range(k)]


def split_usable(utts: list[Utterance]) -> tuple[list[Utterance], list[Utterance], list[str]]:
    """(training utterances, held-out utterances, ids left out for a blank frame). The training
    utterances are those the MMM was built from; the held-out ones are never trained on."""
    bad = [u.id for u in utts if not u.valid]
    good = [u for u in utts if u.valid]
    return [u for u in good if not u.holdout], [u for u in good if u.holdout], bad
