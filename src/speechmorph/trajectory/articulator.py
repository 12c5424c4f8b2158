"""The default articulation method: a model of context-dependent phone labels in a session-normalised
space of mouth shape and appearance, with global-variance compensation and β chosen by the
synthesised coordinates.

From a frame phone stream (T,) and the session (the utterance whose footage it is rendered onto):

1. frame labels by :class:`.context.ContextLabeller` (left/right context and sub-phone state,
   backed off where training data is thin);
2. the trajectory z (T, d) in the session-normalised space of :mod:`.joint`: by the window
   regression of :mod:`.window` over the labels of frames t - w .. t + w (``model: window``, the
   default), or by 7.6 with the trained Gaussians of the labels (``model: context``);
3. global-variance compensation (Toda & Tokuda 2007, in its simplest form): per dimension,
   deviations from the utterance's mean are scaled by ``gv_gain`` = 1 + s (g - 1), g =
   sqrt(within-utterance variance of the analysed training trajectories / that of their
   syntheses) and s the ``global_variance`` strength: s = 1 undoes the over-smoothing of the
   per-label means, s = 0 leaves it, s > 1 goes further (the MMM's own reconstructions of
   analysed frames open the mouth less than the real one: README "Articulation");
4. x = the session's mean + z * scale; α (T, N) = the minimum-norm α of its shape part;
5. β (T, N): the mean β of the ``neighbours`` training frames nearest to x(t) (in units of
   ``scale``; frames of the same session and mouth state come first), smoothed over time by a
   Gaussian of ``beta_smooth_frames`` when it is above 0 (a mean of simplex points stays on the
   simplex).

The thesis-exact method (Gaussians of the plain phones on α and on β, 7.6, nothing else) is
:class:`ThesisArticulator`; both offer ``parameters(phones, session) -> (alpha, beta)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import gaussian_filter1d

from . import context, joint, training
from ..atomic import write_npz
from . import window as window_regression

@dataclass
class ThesisArticulator:
    """The thesis' phone models on α and on β (:mod:`.training`) at (λ, order)."""

    alpha: training.PhoneModels
    beta: training.PhoneModels
    lam: float
    order: int

    def parameters(self, phones, session: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """α and β (T, N) of 7.6 (the thesis' models know no session)."""
        return (self.alpha.trajectory(phones, self.lam, self.order),
                self.beta.trajectory(phones, self.lam, self.order))


@dataclass
class ShapeArticulator:
    """See the module text. ``bank_x`` (M, d) (in units of ``space.scale``) and ``bank_beta``
    (M, N): the training frames. The trajectory comes from the context labels of ``labeller``
    through ``models`` (Gaussians, 7.6), or through ``window`` when given (then ``models`` is None)."""

    space: joint.JointSpace
    labeller: context.ContextLabeller
    models: training.PhoneModels | None
    lam: float
    order: int
    gv_gain: np.ndarray
    bank_x: np.ndarray
    bank_beta: np.ndarray
    neighbours: int
    beta_smooth_frames: float
    window: window_regression.WindowRegression | None = None

    def describe(self) -> str:
        """What makes the trajectory, for tables and figures."""
        if self.window is not None:
            return f"window regression over the context labels (w = {self.window.half_width})"
        return f"context Gaussians, 7.6 at λ = {self.lam:g}, order {self.order}"

    def smooth_trajectory(self, phones) -> np.ndarray:
        """z (T, d) of the context labels before the variance compensation: 7.6, or the window
        regression."""
        if self.window is not None:
            return self.window.trajectory(self.labeller.labels(phones))
        return self.models.trajectory(self.labeller.labels(phones), self.lam, self.order)

    def trajectory(self, phones) -> np.ndarray:
        """z (T, d) with the global-variance compensation."""
        return compensate(self.smooth_trajectory(phones), self.gv_gain)

    def beta_for(self, x: np.ndarray) -> np.ndarray:
        """β (T, N) of coordinates x (T, d) (step 5 of the module text)."""
        q = x / self.space.scale
        d2 = (q ** 2).sum(1)[:, None] - 2 * q @ self.bank_x.T + (self.bank_x ** 2).sum(1)[None]
        k = min(self.neighbours, len(self.bank_x))
        near = np.argpartition(d2, k - 1, axis=1)[:, :k]
        beta = self.bank_beta[near].mean(1)
        if self.beta_smooth_frames > 0 and len(beta) > 1:
            beta = gaussian_filter1d(beta, self.beta_smooth_frames, axis=0, mode="nearest")
        return beta / beta.sum(1, keepdims=True)

    def parameters(self, phones, session: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """α and β (T, N) for ``phones`` rendered onto footage of utterance ``session``."""
        return self.parameters_of(self.trajectory(phones), session)

    def parameters_of(self, z: np.ndarray, session: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """α and β (T, N) of a trajectory z (T, d) in the space, put into ``session`` (steps 4-5)."""
        x = self.space.place(z, session)
        return self.space.alpha(x), self.beta_for(x)


def compensate(u: np.ndarray, gain: np.ndarray) -> np.ndarray:
    """Deviations of ``u`` (T, dims) from its own mean scaled by ``gain`` (dims,)."""
    mean = u.mean(0)
    return mean + (u - mean) * gain


def gv_gain(models: training.PhoneModels, labelled: list[tuple[list[str], np.ndarray]], *, lam: float,
            order: int) -> np.ndarray:
    """sqrt(Σ within-utterance variance of the targets / Σ that of their syntheses) per dimension,
    over (labels, u) training pairs."""
    return variance_ratio([z for _, z in labelled], [models.trajectory(p, lam, order) for p, _ in labelled])


def variance_ratio(targets: list[np.ndarray], syntheses: list[np.ndarray]) -> np.ndarray:
    """sqrt(Σ within-utterance variance of the targets / Σ that of the syntheses) per dimension,
    each utterance's (T, d) variances weighted by its frames."""
    target = sum(z.var(0) * len(z) for z in targets)
    synth = sum(y.var(0) * len(z) for z, y in zip(targets, syntheses))
    return np.sqrt(target / np.maximum(synth, 1e-12))


def fit(utterances, flows: np.ndarray, *, cfg: dict, lam: float, order: int, learning_rate: float,
        iterations: int, every=None) -> ShapeArticulator:
    """The default articulator from training :class:`~.data.Utterance` s and the prototype
    ``flows`` (N, 2, H, W); ``cfg`` is the ``articulation`` params block; ``every``: the
    utterances whose sessions renders may use (default: the training ones)."""
    space = joint.fit(flows, utterances, every or utterances, shape_dims=cfg["shape_dims"],
                      appearance_dims=cfg["appearance_dims"],
                      per_utterance=cfg["session_normalise"])
    xs = [space.coordinates(u.alpha, u.coeffs) for u in utterances]
    labeller = context.ContextLabeller(cfg["states"], cfg["min_frames"]).fit([u.phones for u in utterances])
    pairs = [(labeller.labels(u.phones), space.normalised(x)) for u, x in zip(utterances, xs)]
    models = window = None
    if cfg["model"] == "window":
        window = window_regression.fit(pairs, half_width=cfg["window_frames"], ridge=cfg["window_ridge"])
        ratio = variance_ratio([z for _, z in pairs], [window.trajectory(p) for p, _ in pairs])
    else:
        start = training.fit_sample(pairs)
        models, _ = training.train(start, pairs, lam=lam, order=order, learning_rate=learning_rate,
                                   iterations=iterations)
        ratio = gv_gain(models, pairs, lam=lam, order=order)
    gain = 1 + cfg["global_variance"] * (ratio - 1)
    return ShapeArticulator(space, labeller, models, lam, order, gain, np.concatenate(xs) / space.scale,
                            np.concatenate([u.beta for u in utterances]), cfg["beta_neighbours"],
                            cfg["beta_smooth_frames"], window)


def save(path, art: ShapeArticulator) -> None:
    """Write a :class:`ShapeArticulator` as .npz (``method`` = "default")."""
    model = art.window.to_arrays("window_") if art.window is not None else art.models.to_arrays("models_")
    write_npz(path, method="default", lam=art.lam, order=art.order, gv_gain=art.gv_gain, bank_x=art.bank_x,
             bank_beta=art.bank_beta.astype(np.float32), neighbours=art.neighbours,
             beta_smooth_frames=art.beta_smooth_frames, states=art.labeller.states,
             min_frames=art.labeller.min_frames, kept=np.array(sorted(art.labeller.kept)),
             **art.space.save("space_"), **model)


def load(path) -> ThesisArticulator | ShapeArticulator:
    """The articulator in ``path``: a default one written by :func:`save`, or the thesis' phone
    models of ``models.npz`` (:mod:`.final`)."""
    z = np.load(path)
    if "method" not in z.files:
        (alpha, lam, order), (beta, _, _) = training.load_models(path, "alpha"), training.load_models(path, "beta")
        return ThesisArticulator(alpha, beta, lam, order)
    labeller = context.ContextLabeller(int(z["states"]), int(z["min_frames"]), {str(k) for k in z["kept"]})
    if "window_weights" in z.files:
        models, window = None, window_regression.WindowRegression.from_arrays(z, "window_")
    else:
        models, window = training.PhoneModels.from_arrays(z, "models_"), None
    return ShapeArticulator(joint.JointSpace.load(z, "space_"), labeller, models, float(z["lam"]), int(z["order"]),
                            z["gv_gain"], z["bank_x"], z["bank_beta"].astype(np.float64), int(z["neighbours"]),
                            float(z["beta_smooth_frames"]), window)
