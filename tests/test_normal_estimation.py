"""Chapter 3: PCA normals and their orientation."""
import numpy as np
import pytest

from geomlab.normal_estimation import fit_plane, orient_normals, orient_towards, pca_normals, scatter_matrices


def sphere_points(n=3000, seed=0, noise=0.0):
    rng = np.random.default_rng(seed)
    X = rng.normal(size=(n, 3))
    X /= np.linalg.norm(X, axis=1, keepdims=True)
    return X * (1 + noise * rng.standard_normal((n, 1)))


def test_fit_plane_recovers_tilted_plane_and_centroid():
    rng = np.random.default_rng(1)
    n_true = np.array([1.0, -2.0, 2.0]) / 3.0
    u = np.cross(n_true, [1, 0, 0]); u /= np.linalg.norm(u); v = np.cross(n_true, u)
    c_true = np.array([0.3, -1.0, 2.0])
    X = c_true + rng.normal(size=(200, 1)) * u + rng.normal(size=(200, 1)) * v
    c, n, lam = fit_plane(X)
    assert abs(abs(n @ n_true) - 1) < 1e-12
    np.testing.assert_allclose(c, X.mean(axis=0))
    assert lam[0] < 1e-20 and lam[1] > 1.0
    # the centroid minimizes the SSD to the plane with normal n: shifting it along n increases it
    ssd = lambda cc: (((X - cc) @ n) ** 2).sum()
    assert ssd(c) < ssd(c + 0.01 * n) and ssd(c) < ssd(c - 0.01 * n)


def test_fit_plane_smallest_eigenvalue_is_residual():
    rng = np.random.default_rng(2)
    X = np.c_[rng.random((50, 2)), 0.01 * rng.standard_normal(50)]
    c, n, lam = fit_plane(X)
    assert np.isclose(lam[0], (((X - c) @ n) ** 2).sum())


def test_pca_normals_on_sphere_are_radial_and_variation_small():
    X = sphere_points()
    N, var = pca_normals(X, k=12)
    cos = np.abs(np.einsum("ij,ij->i", N, X))
    assert cos.min() > 0.99
    assert var.max() < 0.02
    N2, _ = pca_normals(X, k=None, radius=0.2)
    assert np.abs(np.einsum("ij,ij->i", N2, X)).min() > 0.98


def test_isotropic_noise_has_variation_near_one_third():
    X = np.random.default_rng(3).normal(size=(2000, 3))
    _, var = pca_normals(X, k=30)
    assert 0.15 < np.median(var) <= 1 / 3 + 1e-12


def test_2d_curve_normals():
    t = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    X = np.c_[np.cos(t), np.sin(t)]
    N, _ = pca_normals(X, k=5)
    assert np.abs(np.einsum("ij,ij->i", N, X)).min() > 0.999


def test_orientation_propagation_makes_sphere_normals_outward():
    X = sphere_points(4000, noise=0.01)
    N, _ = pca_normals(X, k=15)
    rng = np.random.default_rng(4)
    N = N * rng.choice([-1.0, 1.0], size=(len(N), 1))        # scramble the signs
    No = orient_normals(X, N, k=10)
    assert (np.einsum("ij,ij->i", No, X) > 0).mean() == 1.0
    np.testing.assert_array_equal(np.abs(No), np.abs(N))      # only signs change


def test_orientation_handles_several_components_and_root():
    A = sphere_points(800, seed=5)
    B = sphere_points(800, seed=6) + [10.0, 0, 0]
    X = np.vstack([A, B])
    N, _ = pca_normals(X, k=12)
    No = orient_normals(X, N, k=8)
    assert (np.einsum("ij,ij->i", No, X - np.repeat([[0, 0, 0], [10.0, 0, 0]], 800, axis=0)) > 0).all()
    inward = orient_normals(A, pca_normals(A, k=12)[0], root=0, root_direction=-A[0])
    assert (np.einsum("ij,ij->i", inward, A) < 0).all()


def test_orient_towards_viewpoint():
    X = np.c_[np.random.default_rng(7).random((30, 2)), np.zeros(30)]
    N = np.tile([0, 0, -1.0], (30, 1))
    assert (orient_towards(X, N, [0.5, 0.5, 5.0])[:, 2] == 1).all()


@pytest.mark.parametrize("call, match", [
    (lambda: fit_plane([[0, 0, 0], [1, 1, 1]]), "at least 3"),
    (lambda: fit_plane([[0, 0, np.nan]] * 4), "NaN"),
    (lambda: pca_normals(sphere_points(50), k=2), "k"),
    (lambda: pca_normals(sphere_points(50), k=100), "k"),
    (lambda: pca_normals(sphere_points(50), k=None, radius=1e-6), "increase radius"),
    (lambda: pca_normals(sphere_points(50), k=None, radius=-1.0), "radius"),
    (lambda: scatter_matrices(sphere_points(50), k=None, radius=None), "exactly one"),
    (lambda: orient_normals(sphere_points(50), np.ones((49, 3))), "one normal per point"),
    (lambda: orient_normals(sphere_points(50), np.ones((50, 2))), "shape"),
    (lambda: orient_normals(sphere_points(50), np.ones((50, 3)), root=50), "out of range"),
    (lambda: orient_towards(np.zeros((3, 3)), np.ones((3, 3)), [0, 0]), "shape"),
])
def test_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def _reference_pca(X, k=None, radius=None):
    """One neighbourhood at a time: fit_plane on the k nearest points / the ball (brute force)."""
    D = np.linalg.norm(X[:, None] - X[None], axis=2)
    N, var = np.empty_like(X), np.empty(len(X))
    for i in range(len(X)):
        nb = np.argsort(D[i], kind="stable")[:k] if k is not None else np.flatnonzero(D[i] <= radius)
        _, N[i], lam = fit_plane(X[nb])
        var[i] = lam[0] / lam.sum()
    return N, var


@pytest.mark.parametrize("kw", [dict(k=10), dict(k=None, radius=0.35)])
def test_pca_normals_match_the_per_point_reference(kw):
    X = sphere_points(400, seed=5, noise=0.02)                  # random, unordered: the spatial reordering matters
    N, var = pca_normals(X, **kw)
    N0, var0 = _reference_pca(X, kw["k"], kw.get("radius"))
    np.testing.assert_allclose(np.abs(np.einsum("ij,ij->i", N, N0)), 1.0, atol=1e-9)
    np.testing.assert_allclose(var, var0, atol=1e-12)
    m, S = scatter_matrices(X, **kw)
    assert m.shape == (400, 3) and S.shape == (400, 3, 3)
    np.testing.assert_allclose(m[17], X[np.argsort(np.linalg.norm(X - X[17], axis=1))[:10]].mean(axis=0)
                               if kw["k"] else X[np.linalg.norm(X - X[17], axis=1) <= 0.35].mean(axis=0))


@pytest.mark.parametrize("kw", [dict(k=16), dict(k=None, radius=0.3)])
def test_compiled_pca_kernel_matches_lapack(monkeypatch, kw):
    """The compiled pass (scatter + 3x3 Jacobi) gives LAPACK eigh's normals and variations to rounding."""
    pytest.importorskip("numba")
    import geomlab.normal_estimation as ne
    rng = np.random.default_rng(3)
    X = np.vstack([sphere_points(600, seed=7, noise=0.01),
                   np.c_[rng.random((200, 2)) + 3.0, np.zeros(200)],             # exactly planar: lambda_0 = 0
                   np.c_[np.linspace(5, 6, 50), np.zeros(50), np.zeros(50)] + rng.normal(0, 1e-3, (50, 3))])
    N, var = pca_normals(X, **kw)
    monkeypatch.setattr(ne, "_numba_available", lambda: False)
    N0, var0 = pca_normals(X, **kw)
    np.testing.assert_allclose(np.abs(np.einsum("ij,ij->i", N, N0)), 1.0, atol=1e-9)
    np.testing.assert_allclose(var, var0, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(N, axis=1), 1.0, atol=1e-14)
    assert np.abs(N[600:800, 2]).min() > 1 - 1e-12                              # the plane's normal is z
