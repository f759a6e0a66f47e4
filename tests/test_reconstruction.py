"""Chapter 4: implicit reconstruction from points and normals, explicit range-image meshing."""
import numpy as np
import pytest

from geomlab.mesh import euler_characteristic, is_edge_manifold
from geomlab.reconstruction import (MLSImplicit, RBFImplicit, TangentPlaneSDF, offset_constraints,
                                    range_image_mesh, reconstruct)


@pytest.fixture(scope="module")
def sphere_samples():
    rng = np.random.default_rng(0)
    X = rng.normal(size=(300, 3))
    X /= np.linalg.norm(X, axis=1, keepdims=True)
    return X


def _probe(seed=1, n=500):
    Y = np.random.default_rng(seed).normal(size=(n, 3))
    return Y / np.linalg.norm(Y, axis=1, keepdims=True)


def test_offset_constraints_layout(sphere_samples):
    C, d = offset_constraints(sphere_samples, sphere_samples, 0.1)
    np.testing.assert_allclose(C[0::3], sphere_samples)
    np.testing.assert_allclose(np.linalg.norm(C[1::3], axis=1), 1.1)
    np.testing.assert_allclose(d[:6], [0, 0.1, -0.1, 0, 0.1, -0.1])


def test_tangent_plane_sdf_sign_and_discontinuity(sphere_samples):
    f = TangentPlaneSDF(sphere_samples, sphere_samples)
    Y = _probe()
    assert np.all(f(0.5 * Y) < 0) and np.all(f(1.5 * Y) > 0)
    assert np.abs(f(Y)).max() > 1e-3                     # only exact at the samples
    np.testing.assert_allclose(f(sphere_samples), 0, atol=1e-15)


def test_rbf_interpolates_constraints_and_is_smooth(sphere_samples):
    f = RBFImplicit(sphere_samples, sphere_samples, epsilon=0.05)
    C, d = offset_constraints(sphere_samples, sphere_samples, 0.05)
    np.testing.assert_allclose(f(C), d, atol=1e-7)
    Y = _probe()
    assert np.abs(f(Y)).max() < 0.02
    assert np.all(f(0.5 * Y) < 0) and np.all(f(1.4 * Y) > 0)
    g = RBFImplicit(sphere_samples[:100], sphere_samples[:100], kernel="gaussian", width=0.5, epsilon=0.05)
    assert np.isfinite(g(Y)).all()


def test_mls_degree_improves_accuracy(sphere_samples):
    Y = _probe()
    err = [np.median(np.abs(MLSImplicit(sphere_samples, sphere_samples, degree=k)(Y))) for k in (0, 1, 2)]
    assert err[2] < err[1] and err[2] < 0.01
    f = MLSImplicit(sphere_samples, sphere_samples)
    assert np.all(f(0.7 * Y) < 0) and np.all(f(1.3 * Y) > 0)
    far = f(np.array([[50.0, 0, 0]]))                    # no data near: tangent-plane fallback, finite
    assert np.isfinite(far).all() and far[0] > 0


@pytest.mark.parametrize("method", ["mls", "rbf", "tangent_plane"])
def test_reconstruct_sphere(sphere_samples, method):
    V, F = reconstruct(sphere_samples, sphere_samples, method=method, resolution=24)
    assert euler_characteristic(F) == 2 and is_edge_manifold(F)
    err = np.abs(np.linalg.norm(V, axis=1) - 1)           # 300 samples: spacing ~0.2
    tol = {"mls": 0.08, "rbf": 0.03, "tangent_plane": 0.08}[method]
    assert err.max() < tol and np.median(err) < 0.02


def test_range_image_mesh_drops_jumps_and_holes():
    Z = np.zeros((10, 10))
    Z[:, 5:] = 5.0                                       # a step: two surfaces
    Z[2, 2] = np.nan                                     # a missing measurement
    V, F = range_image_mesh(Z)
    assert len(V) == 99
    V2, F2 = range_image_mesh(Z, max_edge=2.0)
    assert len(F2) < len(F)
    E = np.linalg.norm(V2[F2] - V2[np.roll(F2, 1, axis=1)], axis=2)
    assert E.max() <= 2.0


@pytest.mark.parametrize("call, match", [
    (lambda: TangentPlaneSDF(np.zeros((3, 3)), np.zeros((3, 3))), "zero"),
    (lambda: TangentPlaneSDF(np.eye(3), np.eye(3)[:2]), "one normal per point"),
    (lambda: RBFImplicit(np.eye(3), np.eye(3), kernel="cubic"), "kernel"),
    (lambda: RBFImplicit(np.eye(3), np.eye(3), epsilon=-1), "epsilon"),
    (lambda: MLSImplicit(np.eye(3), np.eye(3), degree=3), "degree"),
    (lambda: reconstruct(np.eye(3), np.eye(3), method="poisson"), "method"),
    (lambda: reconstruct(np.eye(3), np.eye(3), resolution=2), "resolution"),
    (lambda: range_image_mesh(np.zeros(5)), "image"),
    (lambda: range_image_mesh(np.zeros((3, 3)), max_edge=0), "max_edge"),
    (lambda: offset_constraints([[np.nan, 0, 0]], [[0, 0, 1]], 0.1), "NaN"),
])
def test_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()
