"""The default articulation method: flow-shape space, context labels, variance compensation,
β from the shape, the temporal noise model, and the phone R² diagnostic, against known answers."""

import numpy as np
import pytest

from speechmorph.render import noise
from speechmorph.trajectory import articulator, context, diagnostics, space, training
from speechmorph.trajectory.data import Utterance


def _flows(rng, n=6, shape=(2, 5, 7)):
    return rng.normal(size=(n, *shape)).astype(np.float32)


def test_shape_space_keeps_the_flow_and_drops_directions_that_do_not_change_it():
    rng = np.random.default_rng(0)
    flows = _flows(rng)
    flows[5] = flows[3] + flows[4]                                 # collinear: alpha is not unique
    alpha = rng.normal(size=(200, 6))
    full = space.fit(flows, alpha, 6)
    back = full.decode(full.encode(alpha))
    f = flows.reshape(6, -1).astype(np.float64)
    assert np.allclose(back @ f, alpha @ f, atol=1e-8)              # the same flow
    assert np.linalg.norm(back, axis=1).mean() < np.linalg.norm(alpha, axis=1).mean()   # minimum norm
    u = full.encode(alpha)
    assert np.allclose(u.std(0, ddof=1)[:5], 1) and full.explained(alpha) == pytest.approx(1)
    two = space.fit(flows, alpha, 2)
    assert 0.3 < two.explained(alpha) < 1


def test_phone_r2_of_known_groups():
    labels = np.array(["a"] * 50 + ["b"] * 50)
    values = np.r_[np.zeros(50), np.ones(50)][:, None] + np.random.default_rng(1).normal(0, 0.5, (100, 1))
    means = np.array([values[:50].mean(), values[50:].mean()])
    between = 50 * ((means - values.mean()) ** 2).sum()
    expected = between / (between + 50 * (values[:50].var() + values[50:].var()))
    assert diagnostics.phone_r2(values, labels) == pytest.approx(expected, rel=1e-9)
    assert diagnostics.phone_r2(values, np.array(["a"] * 100)) == pytest.approx(0)


def test_context_labels_back_off_where_data_is_thin():
    phones = ["sil"] * 3 + ["b"] * 3 + ["aa"] * 6 + ["sil"] * 3
    cands = context.candidates(phones, 3)
    assert cands[3] == ("sil-b+aa/0", "b+aa/0", "sil-b/0", "b/0", "b") and cands[11][0] == "b-aa+sil/2"
    lab = context.ContextLabeller(3, 2).fit([phones, phones])
    assert lab.labels(phones)[3] == "sil-b+aa/0"
    assert lab.labels(["sil", "b", "b", "b", "m"])[1] == "sil-b/0"  # unseen right context: the left one
    assert lab.labels(["m", "b", "b", "b", "m"])[1] == "b/0"        # no context seen: the state of the phone
    assert lab.labels(["zh"]) == ["zh"]                            # unseen phone: left to the pooled back-off


def test_variance_compensation_restores_the_targets_spread():
    z = [np.sin(np.linspace(0, 6, 40))[:, None] * 2.0]
    models = training.fit_sample([(["a"] * 20 + ["b"] * 20, z[0])])
    pairs = [(["a"] * 20 + ["b"] * 20, z[0])]
    gain = articulator.gv_gain(models, pairs, lam=100.0, order=2)
    y = articulator.compensate(models.trajectory(pairs[0][0], 100.0, 2), gain)
    assert gain[0] > 1 and y.var(0)[0] == pytest.approx(z[0].var(0)[0], rel=1e-9)


def _utterances(rng, flows, n=12):
    out = []
    for i in range(n):
        phones = (["sil"] * 4 + ["aa"] * 6 + ["m"] * 5 + ["sil"] * 4)
        shape = np.array([1.0 if p == "aa" else -1.0 if p == "m" else 0.0 for p in phones])
        alpha = np.outer(shape, [0, 1, 0.5, 0, 0, 0]) + rng.normal(0, 0.05, (len(phones), 6))
        beta = np.tile(np.eye(6)[0], (len(phones), 1))
        beta[np.array(phones) == "aa"] = np.eye(6)[2]
        session = 5.0 * (i % 3)                                    # three sessions of another lighting
        coeffs = np.c_[session + shape, rng.normal(0, 1, (len(phones), 2))]
        out.append(Utterance(f"u{i}", phones, alpha, beta, False, True, coeffs))
    return out


def test_default_articulator_learns_shape_and_appearance_and_survives_a_round_trip(tmp_path):
    rng = np.random.default_rng(2)
    flows = _flows(rng)
    utts = _utterances(rng, flows)
    cfg = {"shape_dims": 2, "appearance_dims": 1, "session_normalise": True, "model": "context", "states": 2,
           "min_frames": 5, "global_variance": 1.0, "beta_neighbours": 3, "beta_smooth_frames": 0.0}
    art = articulator.fit(utts, flows, cfg=cfg, lam=10.0, order=2, learning_rate=1e-5, iterations=2)
    z = art.space.normalised(art.space.coordinates(utts[0].alpha, utts[0].coeffs))
    assert np.abs(z.mean(0)).max() < 1e-9                           # the session's mean removed
    x = art.space.place(art.trajectory(utts[0].phones), "u1")
    assert np.abs(x[:, 2].mean() - utts[1].coeffs[:, 0].mean() / art.space.appearance_scale[0]) < 0.1
    alpha, beta = art.parameters(utts[0].phones, "u0")
    f = flows.reshape(6, -1).astype(np.float64)
    flow_err = np.linalg.norm((alpha - utts[0].alpha) @ f, axis=1).mean()
    assert flow_err < 0.3 * np.linalg.norm((utts[0].alpha - utts[0].alpha.mean(0)) @ f, axis=1).mean()
    assert np.allclose(beta.sum(1), 1) and (beta >= 0).all()
    assert beta[7, 2] > 0.9 and beta[1, 0] > 0.9                   # /aa/ frames take the /aa/ appearance
    plain = articulator.fit(utts, flows, cfg=cfg | {"session_normalise": False}, lam=10.0, order=2, learning_rate=1e-5,
                            iterations=2)
    z0 = plain.trajectory(utts[0].phones)
    assert np.allclose(plain.space.place(z0, "u1"), plain.space.place(z0, None))   # no sessions
    assert abs(plain.space.normalised(plain.space.coordinates(utts[0].alpha, utts[0].coeffs))[:, 2].mean()) > 0.5
    articulator.save(tmp_path / "a.npz", art)
    again = articulator.load(tmp_path / "a.npz")
    a2, b2 = again.parameters(utts[0].phones, "u0")
    assert np.allclose(a2, alpha) and np.allclose(b2, beta, atol=1e-6)
    window = articulator.fit(utts, flows, cfg=cfg | {"model": "window", "window_frames": 2, "window_ridge": 1e-3},
                             lam=10.0, order=2, learning_rate=1e-5, iterations=2)
    wa, wb = window.parameters(utts[0].phones, "u0")
    assert window.models is None and np.linalg.norm((wa - utts[0].alpha) @ f, axis=1).mean() < flow_err
    assert wb[7, 2] > 0.9 and wb[1, 0] > 0.9
    articulator.save(tmp_path / "w.npz", window)
    wa2, wb2 = articulator.load(tmp_path / "w.npz").parameters(utts[0].phones, "u0")
    assert np.allclose(wa2, wa) and np.allclose(wb2, wb, atol=1e-6)


def test_temporal_contrast_scales_each_pixels_deviation_from_its_clip_mean(tmp_path):
    std = np.full((4, 5, 3), 1e-9, np.float32)                    # noise too weak to matter
    model = noise.NoiseModel(np.zeros_like(std), std, np.zeros_like(std), std, scale=1.0, rho=0.5, contrast=0.5)
    t = np.linspace(0, 1, 20, dtype=np.float32)[:, None, None, None]
    clip = 0.4 + 0.2 * np.sin(6 * t) * np.linspace(0.2, 1, 5, dtype=np.float32)[None, None, :, None] + 0 * std
    out = model.add_to_clip(clip, np.random.default_rng(0))
    mean = clip.mean(0)
    assert np.allclose(out.mean(0), mean, atol=1e-6)              # the clip's mean image is kept
    assert np.allclose(out - mean, 1.5 * (clip - mean), atol=1e-6)
    plain = model.temporal(model.scale, model.rho)                 # contrast 0: the clip as it was
    assert np.allclose(plain.add_to_clip(clip, np.random.default_rng(0)), clip, atol=1e-6)
    noise.save(tmp_path / "noise.npz", model)
    assert noise.load(tmp_path / "noise.npz").contrast == 0.5


def test_temporal_noise_reduces_to_the_thesis_noise_and_recovers_known_statistics():
    rng = np.random.default_rng(3)
    mouth = np.zeros((30, 40), bool)
    mouth[12:18, 12:28] = True
    std = np.full((30, 40, 3), 0.02, np.float32)
    model = noise.NoiseModel(np.zeros_like(std), std, np.zeros_like(std), std)
    images = np.full((5, 30, 40, 3), 0.5, np.float32)
    one = np.stack([model.add(i, np.random.default_rng(7)) for i in images[:1]])
    seq = model.add_sequence(images[:1], np.random.default_rng(7))
    assert np.array_equal(one, seq)                                # scale 1, rho 0: the thesis' noise
    truth = model.temporal(0.5, 0.8)
    clean = [np.full((400, 30, 40, 3), 0.5, np.float32) for _ in range(2)]
    real = [truth.add_sequence(c, rng) for c in clean]
    scale, rho = noise.fit_temporal(model, real, clean, mouth)
    assert scale == pytest.approx(0.5, rel=0.05) and rho == pytest.approx(0.8, abs=0.03)


@pytest.mark.parametrize("model", ["window", "context"])
def test_the_sweep_s_shared_fold_articulators_give_what_fresh_ones_do(model):
    """evaluate_shape_setting with ``fitted`` kept across (λ, order) gives exactly the errors of
    fits made anew; the window model's fold articulators are fitted once for every setting, the
    context model's (which λ and order change) once per setting."""
    from speechmorph.trajectory import crossval

    rng = np.random.default_rng(4)
    flows = _flows(rng)
    utts = _utterances(rng, flows)
    cfg = {"shape_dims": 2, "appearance_dims": 1, "session_normalise": True, "model": model, "states": 2,
           "min_frames": 5, "global_variance": 1.0, "beta_neighbours": 3, "beta_smooth_frames": 0.0,
           "window_frames": 2, "window_ridge": 1e-3}
    folds = [{"u0", "u1", "u2"}, {"u3", "u4", "u5"}]
    fitted = {}
    for lam, order in ((10.0, 2), (1000.0, 1)):
        kept = crossval.evaluate_shape_setting(utts, folds, flows, cfg=cfg, lam=lam, order=order, learning_rate=1e-5,
                                               iterations=2, fitted=fitted)
        fresh = crossval.evaluate_shape_setting(utts, folds, flows, cfg=cfg, lam=lam, order=order, learning_rate=1e-5,
                                                iterations=2)
        assert kept == fresh
    assert len(fitted) == (2 if model == "window" else 4)
