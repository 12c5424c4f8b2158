"""The default method's trajectory space: mouth shape and appearance, relative to the session.

A frame's coordinates x = [u, a]: u (``shape_dims``) its flow-shape coordinates
(:mod:`.space`, from α) and a (``appearance_dims``) its first EM-PCA coefficients of the
region, divided by their standard deviation over the training frames. GRID's speaker was
filmed in several sessions (lighting, zoom, pose), and most of the variance of x lies between
utterances, not between phones; so the phone models are trained on the *session-normalised*
coordinates

    z = (x - x̄_utterance) / scale

(x̄_utterance the utterance's mean, ``scale`` (d,) the standard deviation of x - x̄ over the
training frames), and a synthesised z is put back into a session by adding the mean x̄ of the
footage it is rendered onto (:meth:`JointSpace.place`). ``offsets`` holds x̄ of every training
utterance; footage from another analysed utterance (a held-out one, re-synthesised onto its
own frames) takes the offset of the training utterance whose mean appearance is nearest to its
own (``session_of``): its session, without its own sentence's mean mouth.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import space as shape_space


@dataclass
class JointSpace:
    """``shape`` (:class:`.space.ShapeSpace`), ``appearance_dims``, ``appearance_scale``
    (appearance_dims,), ``scale`` (d,) and per-utterance ``offsets`` {uid: (d,)}."""

    shape: shape_space.ShapeSpace
    appearance_dims: int
    appearance_scale: np.ndarray
    scale: np.ndarray
    offsets: dict[str, np.ndarray] = field(default_factory=dict)
    session_of: dict[str, str] = field(default_factory=dict)
    per_utterance: bool = True

    @property
    def dims(self) -> int:
        return len(self.scale)

    def coordinates(self, alpha: np.ndarray, coeffs: np.ndarray | None) -> np.ndarray:
        """x (T, d) of frames with α (T, N) and PCA coefficients (T, D)."""
        u = self.shape.encode(alpha)
        if not self.appearance_dims:
            return u
        return np.hstack([u, coeffs[:, :self.appearance_dims] / self.appearance_scale])

    def normalised(self, x: np.ndarray) -> np.ndarray:
        """z (T, d): ``x`` relative to its own mean (``per_utterance``; else to the mean of the
        training utterances), in units of ``scale``."""
        return (x - (x.mean(0) if self.per_utterance else self.offsets["__mean__"])) / self.scale

    def place(self, z: np.ndarray, session: str | None) -> np.ndarray:
        """x (T, d) of session-normalised ``z`` put into the session of utterance ``session``
        (None: the mean of all training utterances)."""
        session = self.session_of.get(session, session) if session is not None and self.per_utterance else "__mean__"
        if session not in self.offsets:
            raise KeyError(f"articulation: utterance {session} has no analysed frames to take its session from")
        return self.offsets[session] + z * self.scale

    def alpha(self, x: np.ndarray) -> np.ndarray:
        """The minimum-norm α (T, N) of the shape part of x."""
        return self.shape.decode(x[:, :self.shape.dims])

    def save(self, prefix: str) -> dict:
        ids, other = sorted(self.offsets), sorted(self.session_of)
        return {**self.shape.save(f"{prefix}shape_"), f"{prefix}appearance_dims": self.appearance_dims,
                f"{prefix}appearance_scale": self.appearance_scale, f"{prefix}scale": self.scale,
                f"{prefix}offset_ids": np.array(ids), f"{prefix}offsets": np.stack([self.offsets[i] for i in ids]),
                f"{prefix}other_ids": np.array(other, dtype=str),
                f"{prefix}other_sessions": np.array([self.session_of[i] for i in other], dtype=str),
                f"{prefix}per_utterance": self.per_utterance}

    @classmethod
    def load(cls, arrays, prefix: str) -> "JointSpace":
        offsets = dict(zip((str(i) for i in arrays[f"{prefix}offset_ids"]), arrays[f"{prefix}offsets"]))
        session_of = dict(zip((str(i) for i in arrays[f"{prefix}other_ids"]),
                              (str(i) for i in arrays[f"{prefix}other_sessions"])))
        return cls(shape_space.ShapeSpace.load(arrays, f"{prefix}shape_"), int(arrays[f"{prefix}appearance_dims"]),
                   np.asarray(arrays[f"{prefix}appearance_scale"]), np.asarray(arrays[f"{prefix}scale"]), offsets,
                   session_of, bool(arrays[f"{prefix}per_utterance"]))


def fit(flows: np.ndarray, train, every, *, shape_dims: int, appearance_dims: int,
        per_utterance: bool = True) -> JointSpace:
    """The space from the training :class:`~.data.Utterance` s (α, and ``coeffs`` when
    ``appearance_dims``), with the offsets of the training utterances and the session of
    every other utterance of ``every``; ``per_utterance`` False: no session normalisation
    (every utterance relative to the mean of all)."""
    shape = shape_space.fit(flows, np.concatenate([u.alpha for u in train]), shape_dims)
    app_scale = (np.concatenate([u.coeffs[:, :appearance_dims] for u in train]).std(0) if appearance_dims
                 else np.zeros(0))
    joint = JointSpace(shape, appearance_dims, np.maximum(app_scale, 1e-12), np.ones(shape.dims + appearance_dims),
                       per_utterance=per_utterance)
    xs = [joint.coordinates(u.alpha, u.coeffs) for u in train]
    mean = np.concatenate(xs).mean(0)
    joint.scale = np.maximum(np.concatenate([x - (x.mean(0) if per_utterance else mean) for x in xs]).std(0), 1e-12)
    joint.offsets = {u.id: x.mean(0) for u, x in zip(train, xs)}
    joint.offsets["__mean__"] = mean if not per_utterance else np.mean([x.mean(0) for x in xs], 0)
    ids = [u.id for u in train]
    part = slice(shape.dims, None) if appearance_dims else slice(None)   # the session shows in the appearance
    means = (np.stack([joint.offsets[i] for i in ids]) / joint.scale)[:, part]
    for u in every:
        if u.id not in joint.offsets:
            own = (joint.coordinates(u.alpha, u.coeffs).mean(0) / joint.scale)[part]
            joint.session_of[u.id] = ids[int(np.argmin(((means - own) ** 2).sum(1)))]
    return joint


def typical_session(space: JointSpace) -> str:
    """The training utterance whose mean coordinates (in units of ``scale``) are nearest to the
    mean of all training utterances: footage of the most typical session and mouth posture."""
    ids = [i for i in space.offsets if i != "__mean__"]
    d = [float((((space.offsets[i] - space.offsets["__mean__"]) / space.scale) ** 2).sum()) for i in ids]
    return ids[int(np.argmin(d))]


def background_choice(given: str | None, space: JointSpace) -> dict:
    """The background utterance of new renders (``render.background.json``: ``id``, ``rule``):
    ``given`` (the ``render.background`` param) or :func:`typical_session`."""
    if given is not None:
        return {"id": given, "rule": "render.background"}
    return {"id": typical_session(space), "rule": "the training utterance whose mean mouth shape and appearance "
                                                  "are nearest the corpus mean"}
