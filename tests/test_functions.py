"""Tests of geomlab.functions: barycentric coordinates, PL functions, hat functions, harmonic solves."""
import numpy as np
import pytest

from geomlab import meshgen
from geomlab.functions import (barycentric_coordinates, dirichlet_energy, face_gradient, harmonic, hat_function,
                               hat_gradients, interpolate, solve_poisson)
from geomlab.laplacian import cotan_laplacian
from geomlab.meshpoint import MeshPoint

RNG = np.random.default_rng(42)


def random_mesh_points(F, k, seed=0):
    rng = np.random.default_rng(seed)
    faces = rng.integers(0, len(F), k)
    b = rng.dirichlet(np.ones(3), k)
    return [MeshPoint(int(f), tuple(w)) for f, w in zip(faces, b)], faces, b


def irregular_disk(seed=0):
    V, F = meshgen.disk(6, 24)
    r = np.linalg.norm(V[:, :2], axis=1)
    inner = r < 1 - 1e-9
    rng = np.random.default_rng(seed)
    E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    h = np.full(len(V), np.inf)                                   # shortest incident edge
    np.minimum.at(h, E.ravel(), np.repeat(np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1), 2))
    V = V.copy()
    V[inner, :2] += 0.25 * h[inner, None] * rng.uniform(-1, 1, (inner.sum(), 2))
    N = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    assert N[:, 2].min() > 0                                      # no flipped triangle
    return V, F, np.flatnonzero(~inner)


def test_barycentric_reconstructs_points_and_sums_to_one():
    A, B, C = RNG.standard_normal((3, 50, 3))
    W0 = RNG.dirichlet(np.ones(3), 50)
    P = W0[:, :1] * A + W0[:, 1:2] * B + W0[:, 2:] * C
    W = barycentric_coordinates(P, A, B, C)
    np.testing.assert_allclose(W, W0, atol=1e-9)
    np.testing.assert_allclose(W.sum(1), 1)


def test_barycentric_projects_off_plane_points_and_outside():
    A, B, C = np.array([[0., 0, 0]]), np.array([[1., 0, 0]]), np.array([[0., 1, 0]])
    W = barycentric_coordinates([[0.2, 0.3, 5.0]], A, B, C)
    np.testing.assert_allclose(W, [[0.5, 0.2, 0.3]])
    W = barycentric_coordinates([[2.0, 0.0, 0.0]], A, B, C)     # outside: a negative coordinate
    np.testing.assert_allclose(W, [[-1.0, 2.0, 0.0]])


@pytest.mark.parametrize("args, msg", [
    (([[0., 0, 0]], [[0., 0, 0]], [[1., 0, 0]], [[2., 0, 0]]), "degenerate"),
    (([[0., 0, 0]], [[0., 0, 0]], [[1., 0, 0]], [[0., 1, 0], [0, 2, 0]]), "rows"),
    (([[np.nan, 0, 0]], [[0., 0, 0]], [[1., 0, 0]], [[0., 1, 0]]), "NaN"),
    (([[0., 0]], [[0., 0, 0]], [[1., 0, 0]], [[0., 1, 0]]), "shape"),
])
def test_barycentric_bad_input(args, msg):
    with pytest.raises(ValueError, match=msg):
        barycentric_coordinates(*args)


def test_interpolation_of_linear_function_is_exact():
    V, F = meshgen.torus(n_major=12, n_minor=6)
    pts, faces, b = random_mesh_points(F, 40)
    a = np.array([0.3, -1.2, 2.0])
    got = interpolate(V, F, V @ a + 1.0, pts)
    P = np.einsum("kc,kcx->kx", b, V[F[faces]])
    np.testing.assert_allclose(got, P @ a + 1.0, atol=1e-12)
    np.testing.assert_allclose(interpolate(V, F, V, pts), P, atol=1e-12)       # (n, d) values
    assert interpolate(V, F, V[:, 0], [5])[0] == V[5, 0]                       # a vertex


def test_hat_functions_partition_of_unity():
    V, F = meshgen.icosphere(1)
    pts, faces, b = random_mesh_points(F, 20, seed=1)
    total = sum(hat_function(V, F, i, pts) for i in range(len(V)))
    np.testing.assert_allclose(total, 1.0)
    assert hat_function(V, F, 3, 3)[0] == 1.0 and hat_function(V, F, 3, 4)[0] == 0.0


def test_hat_gradients_properties_and_finite_differences():
    V, F = meshgen.icosphere(1)
    V = V * (1 + 0.1 * RNG.standard_normal((len(V), 1)))
    G = hat_gradients(V, F)
    np.testing.assert_allclose(G.sum(axis=1), 0, atol=1e-12)          # sum of gradients is zero
    N = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    assert abs(np.einsum("fcx,fx->fc", G, N)).max() < 1e-10          # tangent to the face
    for c in range(3):                                               # B_c(v_c) - B_c(v_d) = 1
        d = (c + 1) % 3
        e = V[F[:, c]] - V[F[:, d]]
        np.testing.assert_allclose(np.einsum("fx,fx->f", G[:, c], e), 1.0, atol=1e-10)
        # |grad B| = 1 / height over the opposite edge
        opp = V[F[:, (c + 2) % 3]] - V[F[:, (c + 1) % 3]]
        h = np.linalg.norm(N, axis=1) / np.linalg.norm(opp, axis=1)
        np.testing.assert_allclose(np.linalg.norm(G[:, c], axis=1), 1 / h, rtol=1e-10)


def test_face_gradient_and_energy_of_linear_function():
    V, F = meshgen.disk(4, 16)
    g = face_gradient(V, F, 2 * V[:, 0] - V[:, 1])
    np.testing.assert_allclose(g, np.tile([2, -1, 0], (len(F), 1)), atol=1e-10)
    area = 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1).sum()
    assert dirichlet_energy(V, F, 2 * V[:, 0] - V[:, 1]) == pytest.approx(0.5 * 5 * area)


def test_harmonic_reproduces_linear_function_cotan_not_uniform():
    V, F, rim = irregular_disk()
    f = 0.7 * V[:, 0] - 0.2 * V[:, 1] + 0.1
    x = harmonic(V, F, rim, f[rim])
    np.testing.assert_allclose(x, f, atol=1e-10)                     # linear precision of cotan
    xu = harmonic(V, F, rim, f[rim], laplacian="uniform")
    assert abs(xu - f).max() > 1e-3                                  # uniform: not on irregular meshes
    X = harmonic(V, F, rim, V[rim])                                  # (k, 3) values
    np.testing.assert_allclose(X, V, atol=1e-10)
    assert np.array_equal(x[rim], f[rim])


def test_harmonic_minimises_dirichlet_energy():
    V, F, rim = irregular_disk(1)
    g = np.cos(3 * np.arctan2(V[:, 1], V[:, 0]))
    x = harmonic(V, F, rim, g[rim])
    inner = np.setdiff1d(np.arange(len(V)), rim)
    assert abs((cotan_laplacian(V, F) @ x)[inner]).max() < 1e-10
    y = x.copy()
    y[inner] += 0.01 * RNG.standard_normal(len(inner))
    assert dirichlet_energy(V, F, y) > dirichlet_energy(V, F, x)


def test_poisson_quadratic_on_disk_converges():
    errs = []
    for rings in (4, 8, 16):
        V, F = meshgen.disk(rings, 4 * rings)
        rim = np.flatnonzero(np.isclose(np.linalg.norm(V[:, :2], axis=1), 1))
        u = (V[:, :2] ** 2).sum(1)                                   # Laplacian 4, boundary value 1
        x = solve_poisson(V, F, np.full(len(V), 4.0), rim, np.ones(len(rim)))
        errs.append(abs(x - u).max())
    assert errs[-1] < 0.01 and errs[-1] < errs[0] / 4


@pytest.mark.parametrize("kwargs, msg", [
    (dict(fixed=[0, 0], values=[1.0, 1.0]), "repeated"),
    (dict(fixed=[0, 1], values=[1.0]), "one value per fixed"),
    (dict(fixed=[999], values=[1.0]), "out of range"),
    (dict(fixed=[], values=[]), "empty"),
    (dict(fixed=[0], values=[np.nan]), "NaN"),
])
def test_harmonic_bad_constraints(kwargs, msg):
    V, F = meshgen.disk(3, 12)
    with pytest.raises(ValueError, match=msg):
        harmonic(V, F, kwargs["fixed"], kwargs["values"])


def test_component_without_constraint_raises():
    V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [5, 0, 0], [6, 0, 0], [5, 1, 0]])
    F = np.array([[0, 1, 2], [3, 4, 5]])
    with pytest.raises(ValueError, match="component"):
        harmonic(V, F, [0], [1.0])
    with pytest.raises(ValueError, match="laplacian"):
        harmonic(V, F, [0, 3], [1.0, 2.0], laplacian="graph")


def test_poisson_bad_b():
    V, F = meshgen.disk(3, 12)
    with pytest.raises(ValueError, match="b"):
        solve_poisson(V, F, np.zeros(3), [0], [1.0])
    with pytest.raises(ValueError, match="columns"):
        solve_poisson(V, F, np.zeros((len(V), 2)), [0], [1.0])


@pytest.mark.parametrize("func, extra", [
    (interpolate, (np.zeros(3), [0])), (face_gradient, (np.zeros(3),)), (dirichlet_energy, (np.zeros(3),)),
    (hat_gradients, ()), (hat_function, (0, [0])),
])
def test_bad_mesh_for_function_api(func, extra):
    V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]])
    for badV, badF, msg in [(V[:, :2], [[0, 1, 2]], "shape"), (V, [[0, 1, 3]], "out of range"),
                            (V * np.nan, [[0, 1, 2]], "NaN")]:
        with pytest.raises(ValueError, match=msg):
            func(badV, np.array(badF), *extra)


def test_bad_field_and_points():
    V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]])
    F = np.array([[0, 1, 2]])
    with pytest.raises(ValueError, match="u"):
        interpolate(V, F, np.zeros(4), [0])
    with pytest.raises(ValueError, match="MeshPoint.face"):
        interpolate(V, F, np.zeros(3), [MeshPoint(3, (1, 0, 0))])
    with pytest.raises(ValueError, match="empty"):
        interpolate(V, F, np.zeros(3), [])
    with pytest.raises(ValueError, match="i"):
        hat_function(V, F, 7, [0])
    with pytest.raises(ValueError, match="u"):
        face_gradient(V, F, [0, 1, np.inf])


def test_degenerate_face_gradient_is_zero_not_nan():
    V = np.array([[0., 0, 0], [1, 0, 0], [2, 0, 0], [1, 1, 0]])
    F = np.array([[0, 1, 2], [0, 2, 3]])
    G = hat_gradients(V, F)
    assert np.all(np.isfinite(G)) and abs(G[0]).max() == 0
    assert np.isfinite(dirichlet_energy(V, F, V[:, 0]))
