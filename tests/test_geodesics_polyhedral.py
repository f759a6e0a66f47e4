"""Tests of geomlab.geodesics.polyhedral: total angles, vertex classes, fans."""
import numpy as np
import pytest

from geomlab.geodesics.polyhedral import (BOUNDARY, ELLIPTIC, EUCLIDEAN, HYPERBOLIC, MeshTopology,
                                          angle_defect, boundary_vertices, total_angle,
                                          vertex_classes)
from geomlab.meshgen import bumpy_sphere, defect_nonmanifold_edge, disk, icosphere, torus


def grid(n=6):
    g = np.linspace(0.0, 1.0, n)
    X, Y = np.meshgrid(g, g)
    V = np.c_[X.ravel(), Y.ravel(), np.zeros(n * n)]
    i, j = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    a = (i * n + j).ravel()
    return V, np.r_[np.c_[a, a + 1, a + n + 1], np.c_[a, a + n + 1, a + n]].astype(np.int64)


def star(z):
    """A vertex at the origin with a closed ring of len(z) neighbours at heights z (ring is boundary)."""
    k = len(z)
    t = 2 * np.pi * np.arange(k) / k
    V = np.vstack([[0, 0, 0], np.c_[np.cos(t), np.sin(t), z]])
    F = np.array([[0, 1 + i, 1 + (i + 1) % k] for i in range(k)])
    return V, F


def test_icosahedron_total_angle_is_five_thirds_pi():
    V, F = icosphere(0)
    np.testing.assert_allclose(total_angle(V, F), 5 * np.pi / 3, atol=1e-12)
    assert np.all(vertex_classes(V, F) == ELLIPTIC)


def test_flat_grid_interior_euclidean_and_boundary_flagged():
    V, F = grid(6)
    cls = vertex_classes(V, F)
    b = boundary_vertices(F)
    interior = ~b
    np.testing.assert_allclose(total_angle(V, F)[interior], 2 * np.pi, atol=1e-12)
    assert np.all(cls[interior] == EUCLIDEAN) and np.all(cls[b] == BOUNDARY)
    assert b.sum() == 20


def test_saddle_and_cone_vertices():
    V, F = star(0.5 * (-1.0) ** np.arange(6))          # zig-zag ring: a saddle (monkey-like)
    assert total_angle(V, F)[0] > 2 * np.pi and vertex_classes(V, F)[0] == HYPERBOLIC
    V, F = star(-0.5 * np.ones(6))                     # cone apex
    assert total_angle(V, F)[0] < 2 * np.pi and vertex_classes(V, F)[0] == ELLIPTIC


def test_classes_agree_with_angle_defect_sign():
    V, F = bumpy_sphere(3)
    Om = angle_defect(V, F)
    cls = vertex_classes(V, F, tol=1e-10)
    assert np.all((cls == ELLIPTIC) == (Om > 1e-10))
    assert np.all((cls == HYPERBOLIC) == (Om < -1e-10))
    assert (cls == HYPERBOLIC).any() and (cls == ELLIPTIC).any()


@pytest.mark.parametrize("mesh, chi", [(icosphere(2), 2), (torus(), 0), (disk(), 1)])
def test_gauss_bonnet(mesh, chi):
    V, F = mesh
    assert angle_defect(V, F).sum() == pytest.approx(2 * np.pi * chi, abs=1e-9)


def test_tolerance():
    V, F = grid(3)
    V = V.copy()
    V[4, 2] = 1e-6                                    # barely lifted centre: defect ~1e-12
    assert vertex_classes(V, F, tol=1e-8)[4] == EUCLIDEAN
    assert vertex_classes(V, F, tol=0.0)[4] == ELLIPTIC
    with pytest.raises(ValueError, match="tol"):
        vertex_classes(V, F, tol=-1.0)


def test_fans():
    V, F = icosphere(1)
    T = MeshTopology(F, len(V))
    fan, closed = T.fan(0)
    assert closed and sorted(f for f, _, _ in fan) == sorted(np.flatnonzero((F == 0).any(1)))
    for (f, a, b), (g, c, d) in zip(fan, fan[1:] + fan[:1]):
        assert b == c                                  # consecutive faces share the edge (0, b)
    V, F = grid(4)
    T = MeshTopology(F, len(V))
    fan, closed = T.fan(1)                            # boundary vertex, 3 faces
    assert not closed and len(fan) == 3
    assert T.neighbors[fan[0][0]].min() == -1


def test_nonmanifold_and_bad_input():
    V, F = defect_nonmanifold_edge()
    with pytest.raises(ValueError, match="non-manifold"):
        MeshTopology(np.asarray(F, dtype=np.int64), len(V))
    with pytest.raises(ValueError, match="F"):
        total_angle(np.zeros((3, 3)), [[0, 1, 3]])
    with pytest.raises(ValueError, match="V"):
        total_angle(np.full((3, 3), np.nan), [[0, 1, 2]])


def test_unfold_one_ring():
    from geomlab.geodesics.polyhedral import unfold_one_ring
    V, F = star(0.5 * (-1.0) ** np.arange(6))
    V = np.vstack([V, [[0, 0, -3.0]]])                 # close the ring below, so vertex 0 is interior
    F = np.vstack([F, [[7, 1 + (i + 1) % 6, 1 + i] for i in range(6)]])
    ring, P = unfold_one_ring(V, F, 0)
    Theta = total_angle(V, F)[0]
    assert ring[0] == ring[-1] and len(ring) == 7
    np.testing.assert_allclose(np.linalg.norm(P, axis=1), np.linalg.norm(V[ring] - V[0], axis=1), atol=1e-12)
    assert np.arctan2(P[-1, 1], P[-1, 0]) % (2 * np.pi) == pytest.approx(Theta - 2 * np.pi)   # overlap
    ring, Q = unfold_one_ring(V, F, 0, rescale=True)
    np.testing.assert_allclose(Q[-1], Q[0], atol=1e-12)                                 # closes up
    with pytest.raises(ValueError, match="v"):
        unfold_one_ring(V, F, 99)
