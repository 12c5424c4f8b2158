"""EM-PCA: streamed fit against exact PCA on the same data."""

import numpy as np
import pytest

from speechmorph.mmm import empca


def _low_rank_images(n=400, d=300, rank=6, seed=0):
    rng = np.random.default_rng(seed)
    basis = np.linalg.qr(rng.standard_normal((d, rank)))[0].T
    scales = np.geomspace(40, 4, rank)
    rows = 120 + (rng.standard_normal((n, rank)) * scales) @ basis + rng.normal(0, 0.5, (n, d))
    return np.clip(rows, 0, 255).astype(np.uint8)


def test_em_pca_spans_the_exact_principal_subspace():
    data = _low_rank_images()
    pca = empca.fit(empca.chunks_of(data, 64), components=6, iterations=10, seed=0)
    exact = empca.exact(data.astype(np.float32) / 255, 6)
    angles = empca.principal_angles_deg(pca.components, exact.components)
    assert angles.max() < 1.0
    assert np.allclose(pca.variances, exact.variances, rtol=0.02)
    assert np.all(np.diff(pca.variances) <= 0)
    assert np.allclose(pca.components @ pca.components.T, np.eye(6), atol=1e-5)


@pytest.mark.parametrize("shape", [(40, 300), (300, 40)])
def test_exact_pca_equals_the_svd_of_the_centred_rows(shape):
    """Both ways of :func:`empca.exact` (Gram matrix when rows are fewer than columns, covariance
    otherwise) against numpy's SVD: the same components up to sign and the same variances."""
    rows = np.random.default_rng(4).standard_normal(shape) * np.linspace(3, 1, shape[1])
    pca = empca.exact(rows, 5)
    centred = rows - rows.mean(0)
    _, s, vt = np.linalg.svd(centred, full_matrices=False)
    assert np.allclose(np.abs((pca.components * vt[:5]).sum(1)), 1, atol=1e-5)
    assert np.allclose(pca.variances, s[:5] ** 2 / shape[0], rtol=1e-6)
    assert np.allclose(pca.mean, rows.mean(0), atol=1e-6)


def test_em_pca_does_not_depend_on_the_chunk_size():
    data = _low_rank_images(seed=1)
    a = empca.fit(empca.chunks_of(data, 50), components=4, iterations=10, seed=3)
    b = empca.fit(empca.chunks_of(data, 400), components=4, iterations=10, seed=3)
    assert empca.principal_angles_deg(a.components, b.components).max() < 0.01


def test_one_iteration_is_not_converged_on_hard_data():
    """The test above could not pass with a method that ignores the data: a single iteration from
    a random start is visibly off on data with close eigenvalues."""
    rng = np.random.default_rng(2)
    data = np.clip(120 + rng.normal(0, 10, (300, 200)) * np.linspace(1.2, 1, 200), 0, 255).astype(np.uint8)
    one = empca.fit(empca.chunks_of(data, 100), components=5, iterations=1, seed=0)
    exact = empca.exact(data.astype(np.float32) / 255, 5)
    assert empca.principal_angles_deg(one.components, exact.components).max() > 5


def test_too_many_components_is_an_error():
    with pytest.raises(ValueError, match="20 components asked for 10 images"):
        empca.fit(empca.chunks_of(np.zeros((10, 30), np.uint8), 5), components=20, iterations=2, seed=0)
