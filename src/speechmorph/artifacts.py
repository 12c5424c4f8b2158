"""What the stages hand each other: one class per stage output, naming its files once.

Every class wraps one path (a folder or a file) and knows

- ``PATTERN``: where the output lives under a run's results folder (``results/<corpus>``),
  with Snakemake wildcards such as ``{uid}``; :meth:`Artifact.pattern` gives the full pattern
  that the rules files declare as ``output:`` and ``input:``;
- its files, as properties returning paths (``Motion(d).homographies`` is
  ``d / HOMOGRAPHIES``); writing code wraps its temporary folder the same way;
- for per-utterance folders, its ``record.json``: :attr:`Recorded.record`, :attr:`Recorded.ok`,
  :attr:`Recorded.skip_reason`, and :meth:`Recorded.write_record`.

Stage functions, rule scripts and benchmarks open stage outputs only through these classes.
"""

from __future__ import annotations

import csv
import json
import os
import re
from functools import cached_property
from pathlib import Path

import numpy as np

#: The stabilized frames of an utterance cut to the MMM region, lossless (FFV1 in Matroska).
REGION_VIDEO = "region.mkv"
#: The record of a per-utterance stage folder (``status``: ``ok`` or ``skipped`` with a ``reason``).
RECORD = "record.json"
#: Homographies (T, 3, 3) float64, reference -> frame.
HOMOGRAPHIES = "homographies.npy"
#: The corpus' own alignment (ingest) or the one used downstream (align).
ALIGNMENT_TEXTGRID = "alignment.TextGrid"


def _file(name: str, doc: str) -> property:
    return property(lambda self: self.path / name, doc=f"``{name}``: {doc}")


class Artifact:
    """One stage output at ``path``."""

    PATTERN = ""

    def __init__(self, path):
        self.path = Path(path)

    @classmethod
    def pattern(cls, results: str) -> str:
        """The output's path pattern under ``results`` (with its wildcards)."""
        return f"{results}/{cls.PATTERN}"

    @classmethod
    def of(cls, results, **wildcards) -> "Artifact":
        """The output of the run at ``results`` for these wildcard values."""
        return cls(cls.pattern(str(results)).format(**wildcards))

    @classmethod
    def every(cls, results) -> list["Artifact"]:
        """Every output of this kind under ``results`` (wildcards matched by a glob), sorted;
        for tools outside the workflow (benchmarks) that look at a finished run."""
        glob = re.sub(r"{[^}]+}", "*", cls.PATTERN)
        return [cls(p) for p in sorted(Path(results).glob(glob))]

    @property
    def name(self) -> str:
        """The folder's (or file's) name: the utterance id for per-utterance outputs."""
        return self.path.name

    def __fspath__(self) -> str:
        return str(self.path)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({str(self.path)!r})"


class Recorded(Artifact):
    """A per-utterance folder with a ``record.json``."""

    record_path = _file(RECORD, "the folder's record")

    @cached_property
    def record(self) -> dict:
        """The record (``id``, ``status``, and the stage's figures or the skip ``reason``)."""
        try:
            return json.loads(self.record_path.read_text())
        except FileNotFoundError:
            raise FileNotFoundError(f"{self.record_path}: missing: {self.path} is not a complete stage output") from None

    @property
    def ok(self) -> bool:
        return self.record["status"] == "ok"

    @property
    def skip_reason(self) -> str | None:
        """Why the utterance was skipped (``None`` when it was not)."""
        return None if self.ok else self.record.get("reason")

    def write_record(self, record: dict) -> dict:
        """Write ``record`` as this folder's record (into a temporary folder being built); returns it."""
        from .atomic import write_json
        write_json(self.record_path, record)
        self.__dict__["record"] = record
        return record


def path_from(folder, target) -> str:
    """``target``'s path relative to ``folder``, lexically (symbolic links are not followed), so that
    it stays valid from any working directory and when the two are moved together."""
    return os.path.relpath(os.path.abspath(target), os.path.abspath(folder))


def resolve_from(folder, relative: str) -> Path:
    """The inverse of :func:`path_from`: ``relative`` (to ``folder``) as a normalised absolute path."""
    return Path(os.path.normpath(os.path.join(os.path.abspath(folder), relative)))


class IngestedUtterance(Recorded):
    """An utterance checked by the corpus stage; its frames are read from the corpus' own video."""

    PATTERN = "corpus/utterances/{uid}"
    audio_16k = _file("audio_16k.wav", "16 kHz mono 16-bit PCM, for the aligner")
    audio_orig = _file("audio_orig.wav", "the original audio (its rate and channels), for export")
    alignment = _file(ALIGNMENT_TEXTGRID, "the corpus' own alignment, when it ships one")

    @property
    def frames(self) -> Path:
        """The source video, whose frames every stage decodes where it needs them (the record's
        ``video``, a path relative to this folder; ``source_sha256`` is its content's digest)."""
        return resolve_from(self.path, self.record["video"])


class Alignment(Recorded):
    """Words and phones of one utterance (align stage)."""

    PATTERN = "align/utterances/{uid}"
    textgrid = _file(ALIGNMENT_TEXTGRID, "words and phones tiers used downstream")
    pocketsphinx = _file("pocketsphinx.TextGrid", "what the aligner found")
    frame_phones = _file("frame_phones.tsv", "frame, time_s, phone per video frame")


class Motion(Recorded):
    """Head motion of one utterance (stabilize stage)."""

    PATTERN = "stabilize/motion/{uid}"
    homographies = _file(HOMOGRAPHIES, "(T, 3, 3) float64, reference -> frame")
    own_reference = _file("own_reference.npy", "the first non-blank frame warped onto the reference, grey uint8")


class StabilizedUtterance(Recorded):
    """Stabilized frames of one utterance cut to the MMM region (stabilize stage)."""

    PATTERN = "stabilize/utterances/{uid}"
    region = _file(REGION_VIDEO, "stabilized frames (reference eyes pasted, cropped) cut to the record's box")
    homographies = _file(HOMOGRAPHIES, "(T, 3, 3) float64 the frames were warped by")


class CorpusMasks(Artifact):
    """The masks on the reference frame (masks stage): one .npz (``reference`` (H, W, 3) uint8,
    ``head``, ``mouth``, ``eyes``, ``background`` (H, W) bool, and ``*_soft`` float feathered)."""

    PATTERN = "masks/masks.npz"

    def arrays(self) -> dict:
        return dict(np.load(self.path))


class Region(Artifact):
    """The corpus frames cut to the MMM region (mmm stage; see :mod:`speechmorph.mmm.region`)."""

    PATTERN = "mmm/region"
    frames_path = _file("frames.npy", "(S, height, width, 3) uint8 RGB")
    index_path = _file("index.tsv", "row, utterance, frame, holdout, valid")
    box_path = _file("region.json", "the box (x, y, width, height, margin_px) and counts")
    masks_path = _file("masks.npz", "the reference-frame masks cut to the region")

    def frames(self) -> np.ndarray:
        """The frames, memory-mapped (S, height, width, 3) uint8."""
        return np.load(self.frames_path, mmap_mode="r")

    def index(self) -> dict:
        """``index.tsv`` as arrays (:func:`read_index`)."""
        return read_index(self.index_path)

    def box(self) -> dict:
        return json.loads(self.box_path.read_text())

    def masks(self) -> dict:
        """Region masks by name ((height, width) bool, and ``*_soft`` float)."""
        return dict(np.load(self.masks_path))


class TextureBank(Artifact):
    """The default method's texture bank (render stage; :mod:`speechmorph.render.texture`): the
    region of every training frame resampled once from the camera frame with Lanczos-4. A folder:
    ``<uid>.mkv`` per training utterance, its frames' regions in row order, lossless (FFV1), and
    ``bank.json``; read it with :class:`speechmorph.render.bank.FrameBank`."""

    PATTERN = "render/texture_bank"
    index_path = _file("bank.json", "rows (the region's row count), height, width, and utterances: "
                                    "{uid: [region row of each frame of <uid>.mkv]}")

    def video(self, uid: str) -> Path:
        """The regions of utterance ``uid``'s training frames, (n, height, width, 3) uint8 RGB."""
        return self.path / f"{uid}.mkv"


class Pca(Artifact):
    """EM-PCA of the region frames (mmm stage)."""

    PATTERN = "mmm/pca"
    model_path = _file("pca.npz", "mean (d,), components (D, d), variances (D,)")
    coefficients_path = _file("coefficients.npy", "(S, D) float32 of every frame")
    validation_path = _file("validation.json", "EM-PCA against exact PCA")

    def model(self) -> dict:
        return dict(np.load(self.model_path))

    def coefficients(self) -> np.ndarray:
        return np.load(self.coefficients_path)

    def whitened(self) -> np.ndarray:
        """The coefficients divided by the square roots of the variances (S, D) float64, as
        :func:`speechmorph.mmm.prototypes.whiten` has it (not imported: nothing here reads a stage package)."""
        return np.asarray(self.coefficients(), np.float64) / np.sqrt(np.asarray(self.model()["variances"], np.float64))


class Prototypes(Artifact):
    """The MMM prototypes (mmm stage)."""

    PATTERN = "mmm/prototypes"
    arrays_path = _file("prototypes.npz", "rows (N,) into the region frames, I_1 first; centres (N, D)")
    info_path = _file("prototypes.json", "their utterance and frame, and the rule that chose I_1")

    def rows(self) -> np.ndarray:
        return np.load(self.arrays_path)["rows"]

    def info(self) -> dict:
        return json.loads(self.info_path.read_text())


class Flows(Artifact):
    """Corpus graph, Dijkstra tree and the MMM's prototype flows (mmm stage)."""

    PATTERN = "mmm/flows"
    model_path = _file("model.npz", "images (N, H, W, 3), flows and direct_flows (N, 2, H, W) float32")
    tree_path = _file("tree.npz", "parent, distance, depth, order")
    graph_path = _file("graph.json", "bridges, path lengths, timing")

    def arrays(self) -> dict:
        return dict(np.load(self.model_path))


class Correspondences(Artifact):
    """The concatenated correspondences C^novel of every region frame from I_1, (S, 2, H, W) float32
    (mmm stage): a temporary file, deleted once the analysis (and, on the synthetic corpus, the
    evaluation against the true flows) has read it (1.3 GB on GRID; made again when needed)."""

    PATTERN = "mmm/correspondences.npy"

    def array(self) -> np.ndarray:
        """The correspondences, memory-mapped."""
        return np.load(self.path, mmap_mode="r")


class Analysis(Artifact):
    """α, β of every region frame (mmm stage)."""

    PATTERN = "mmm/analysis"
    alpha_path = _file("alpha.npy", "(S, N) float64")
    beta_path = _file("beta.npy", "(S, N) float64")
    info_path = _file("analysis.json", "frames, speed, beta sparsity")

    def alpha(self) -> np.ndarray:
        return np.load(self.alpha_path)

    def beta(self) -> np.ndarray:
        return np.load(self.beta_path)


def _sibling(suffix: str, doc: str) -> property:
    return property(lambda self: self.path.parent / (self.path.name + suffix), doc=f"``<name>{suffix}``: {doc}")


class SweepOptimum(Artifact):
    """The λ × smoothness order chosen by the cross-validated sweep (trajectory stage):
    ``trajectory/optimum.json`` (``lambda``, ``order``; ``default``: the default method's)."""

    PATTERN = "trajectory/optimum.json"

    def read(self) -> dict:
        return json.loads(self.path.read_text())


class PhoneModels(Artifact):
    """The thesis' trained phone models (trajectory stage; :mod:`speechmorph.trajectory.final`):
    ``trajectory/models.npz``."""

    PATTERN = "trajectory/models.npz"


class Articulator(Artifact):
    """The default method's trained articulator (trajectory stage;
    :mod:`speechmorph.trajectory.articulator`): ``trajectory/articulator.npz``."""

    PATTERN = "trajectory/articulator.npz"

    @classmethod
    def for_method(cls, results, method: str) -> Artifact:
        """What the articulator of ``method`` (``thesis`` or ``default``) loads: the phone models
        or the default's articulator."""
        return (PhoneModels if method == "thesis" else cls).of(results)


class NoiseModel(Artifact):
    """The camera-noise model (render stage; :mod:`speechmorph.render.noise`): ``render/noise.npz``."""

    PATTERN = "render/noise.npz"


class Background(Artifact):
    """The background utterance of new renders (render stage): ``render/background.json``
    (``id``, ``rule``)."""

    PATTERN = "render/background.json"

    def utterance(self) -> str:
        return json.loads(self.path.read_text())["id"]


class SaidSentence(Artifact):
    """A ``render.say`` sentence (render stage): files ``render/say/<name>.*`` sharing the stem."""

    PATTERN = "render/say/{name}"
    speech = _sibling(".wav", "the speech, 16 kHz mono 16-bit")
    text = _sibling(".txt", "what is said")
    dictionary = _sibling(".dict", "pronunciations the aligner loads for it")
    video = _sibling(".mp4", "the talker saying it, H.264 + AAC")

    @classmethod
    def file_pattern(cls, results: str, suffix: str) -> str:
        """The pattern of one of its files (``suffix``: ``.wav``, ``.txt``, ``.dict``, ``.mp4``)."""
        return cls.pattern(results) + suffix


class SyntheticTruth(Artifact):
    """The synthetic corpus' ground truth (corpus stage): folder ``corpus/truth``."""

    PATTERN = "corpus/truth"
    UTTERANCE = "corpus/truth/{uid}.npz"
    face_path = _file("face.npz", "the synthetic face and its reference masks")

    @classmethod
    def utterance_pattern(cls, results: str) -> str:
        return f"{results}/{cls.UTTERANCE}"

    @classmethod
    def among(cls, paths) -> "SyntheticTruth | None":
        """The truth folder of a rule's declared truth files (``None`` when there are none: a real corpus)."""
        paths = [Path(p) for p in paths]
        return cls(paths[0].parent) if paths else None

    def face(self) -> dict:
        return dict(np.load(self.face_path))

    def of_utterance(self, uid: str) -> dict:
        """One utterance's truth: ``homographies`` (T, 3, 3), ``displacement``, ``articulation``, ..."""
        return dict(np.load(self.path / f"{uid}.npz"))


def read_index(path: Path) -> dict:
    """A region's ``index.tsv`` as arrays: utterance (S,) str, frame (S,) int, holdout and valid (S,) bool."""
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh, delimiter="\t"))
    return {"utterance": np.array([r["utterance"] for r in rows]),
            "frame": np.array([int(r["frame"]) for r in rows]),
            "holdout": np.array([r["holdout"] == "1" for r in rows]),
            "valid": np.array([r["valid"] == "1" for r in rows])}
