"""Tests of geomlab.meshgen: sizes, topology (chi, boundary, orientation, manifoldness), geometry."""
import numpy as np
import pytest

from geomlab import meshgen as g
from reference_topology import topology


# --------------------------------------------------------------------------- local topology helper
# (independent of geomlab.mesh, which is written elsewhere)

def areas(V, F):
    return 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)


def signed_volume(V, F):
    return np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6


# --------------------------------------------------------------------------- expected topology table

CASES = {
    "icosphere": (lambda: g.icosphere(2), dict(chi=2, boundary_loops=0, consistent=True, orientable=True)),
    "uv_sphere": (lambda: g.uv_sphere(12, 6), dict(chi=2, boundary_loops=0, consistent=True, orientable=True)),
    "torus": (lambda: g.torus(n_major=12, n_minor=6), dict(chi=0, boundary_loops=0, consistent=True, orientable=True)),
    "genus2": (lambda: g.genus2(6), dict(chi=-2, boundary_loops=0, consistent=True, orientable=True)),
    "cube": (lambda: g.cube(3), dict(chi=2, boundary_loops=0, consistent=True, orientable=True)),
    "disk": (lambda: g.disk(3, 10), dict(chi=1, boundary_loops=1, consistent=True, orientable=True)),
    "hemisphere": (lambda: g.hemisphere(10, 3), dict(chi=1, boundary_loops=1, consistent=True, orientable=True)),
    "mobius": (lambda: g.mobius(20, 4), dict(chi=0, boundary_loops=1, consistent=False, orientable=False)),
    "bumpy_sphere": (lambda: g.bumpy_sphere(2), dict(chi=2, boundary_loops=0, consistent=True, orientable=True)),
    "scan_closed": (lambda: g.noisy_scan(600, hole=False, seed=3),
                    dict(chi=2, boundary_loops=0, consistent=True, orientable=True)),
    "scan_hole": (lambda: g.noisy_scan(600, hole=True, seed=3),
                  dict(chi=1, boundary_loops=1, consistent=True, orientable=True)),
    "defect_hole": (lambda: g.defect_hole(1), dict(chi=1, boundary_loops=1, consistent=True, orientable=True)),
    "defect_seam": (lambda: g.defect_seam(8, 5), dict(chi=1, boundary_loops=1, consistent=True, orientable=True)),
    "defect_flipped_face": (lambda: g.defect_flipped_face(1, face=7),
                            dict(chi=2, boundary_loops=0, consistent=False, orientable=True)),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_topology(name):
    gen, want = CASES[name]
    V, F = gen()
    assert V.dtype == np.float64 and V.ndim == 2 and V.shape[1] == 3
    assert F.dtype == np.int64 and F.ndim == 2 and F.shape[1] == 3
    assert F.min() >= 0 and F.max() < len(V)
    assert np.all(areas(V, F) > 0), "degenerate triangle"
    t = topology(V, F)
    for key, val in want.items():
        assert t[key] == val, (key, t)
    assert t["max_faces_per_edge"] == 2
    assert t["bad_vertices"] == []
    assert len(np.unique(F.ravel())) == len(V), "unreferenced vertices"


@pytest.mark.parametrize("name", ["icosphere", "uv_sphere", "torus", "genus2", "cube", "bumpy_sphere", "scan_closed"])
def test_closed_meshes_are_outward(name):
    V, F = CASES[name][0]()
    assert signed_volume(V, F) > 0


def test_determinism():
    for gen in (lambda: g.noisy_scan(300, seed=5), lambda: g.genus2(6), lambda: g.scan_points(50, seed=2)):
        a, b = gen(), gen()
        assert all(np.array_equal(x, y) for x, y in zip(a, b))
    assert not np.array_equal(g.noisy_scan(300, seed=5)[0], g.noisy_scan(300, seed=6)[0])


def test_sizes_match_docstrings():
    assert [a.shape[0] for a in g.icosphere(3)] == [642, 1280]
    assert [a.shape[0] for a in g.uv_sphere(8, 4)] == [26, 48]
    assert [a.shape[0] for a in g.torus(n_major=8, n_minor=4)] == [32, 64]
    assert [a.shape[0] for a in g.cube(5)] == [6 * 25 + 2, 12 * 25]
    assert [a.shape[0] for a in g.disk(2, 6)] == [13, 18]
    assert [a.shape[0] for a in g.hemisphere(8, 2)] == [17, 24]
    assert [a.shape[0] for a in g.mobius(8, 3)] == [24, 32]


def test_geometry():
    V, _ = g.icosphere(3, radius=2.5)
    assert np.allclose(np.linalg.norm(V, axis=1), 2.5, atol=1e-14)
    V, _ = g.uv_sphere(10, 5, radius=0.5)
    assert np.allclose(np.linalg.norm(V, axis=1), 0.5, atol=1e-15)
    V, _ = g.torus(2.0, 0.5, n_major=10, n_minor=7)
    assert np.allclose(np.hypot(np.hypot(V[:, 0], V[:, 1]) - 2.0, V[:, 2]), 0.5)
    V, F = g.cube(3, size=2.0)
    assert np.allclose(np.abs(V).max(axis=1), 1.0) and np.isclose(areas(V, F).sum(), 24.0)
    assert np.isclose(signed_volume(V, F), 8.0)
    V, F = g.disk(20, 64)
    assert np.all(V[:, 2] == 0) and abs(areas(V, F).sum() - np.pi) < 0.01
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    assert np.all(n[:, 2] > 0), "disk faces must be CCW seen from +z"
    V, F = g.hemisphere(16, 4)
    assert np.all(V[:, 2] >= -1e-15) and np.allclose(np.linalg.norm(V, axis=1), 1.0)
    # the uv sphere volume converges to 4/3 pi
    V, F = g.uv_sphere(128, 64)
    assert abs(signed_volume(V, F) - 4 / 3 * np.pi) < 0.01


def test_genus2_lies_on_its_level_set_and_has_good_triangles():
    V, F = g.genus2(6)
    assert np.abs(g._double_torus_sdf(V)).max() < 1e-9
    e = [np.linalg.norm(V[F[:, (i + 1) % 3]] - V[F[:, i]], axis=1) for i in range(3)]
    q = 4 * np.sqrt(3) * areas(V, F) / (e[0] ** 2 + e[1] ** 2 + e[2] ** 2)
    assert q.min() > 0.2            # equilateral = 1; marching-tet slivers were removed


def test_scan_is_scan_like():
    V, F = g.noisy_scan(3000, noise=0.0, hole=False, seed=0)
    P, N = g.scan_surface(V)
    assert np.allclose(P, V, atol=1e-12)            # noise 0: exactly on the surface
    A = areas(V, F)
    assert A.max() / A.min() > 50                    # irregular triangle sizes
    V2, _ = g.noisy_scan(3000, noise=0.01, hole=False, seed=0)
    off = np.einsum("ij,ij->i", V2 - V, N)
    assert 0.008 < off.std() < 0.012 and np.allclose(V2 - V, off[:, None] * N)   # noise along the normal


def test_scan_surface_normals_are_normal():
    rng = np.random.default_rng(0)
    D = rng.normal(size=(200, 3))
    P, N = g.scan_surface(D)
    # tangent directions from nearby directions are orthogonal to N
    E = np.cross(D, rng.normal(size=(200, 3)))
    P2, _ = g.scan_surface(D / np.linalg.norm(D, axis=1, keepdims=True) + 1e-6 * E / np.linalg.norm(E, axis=1, keepdims=True))
    T = (P2 - P) / np.linalg.norm(P2 - P, axis=1, keepdims=True)
    assert np.abs(np.einsum("ij,ij->i", T, N)).max() < 1e-4
    assert np.allclose(np.linalg.norm(N, axis=1), 1.0)
    assert np.all(np.einsum("ij,ij->i", N, P) > 0)


def test_scan_points():
    P, N = g.scan_points(400, noise=0.0, seed=1)
    P0, N0 = g.scan_surface(P)
    assert np.allclose(P0, P) and np.allclose(N0, N)
    P1, N1 = g.scan_points(400, noise=0.02, seed=1)
    assert np.array_equal(N1, N) and 0.015 < np.std(P1 - P) < 0.025


def test_defect_nonmanifold_edge():
    V, F = g.defect_nonmanifold_edge()
    t = topology(V, F)
    assert t["nonmanifold_edges"] == [(0, 1)] and t["max_faces_per_edge"] == 3 and t["chi"] == 1


def test_defect_nonmanifold_vertex():
    V, F = g.defect_nonmanifold_vertex(6)
    t = topology(V, F)
    assert t["bad_vertices"] == [0] and t["max_faces_per_edge"] == 2 and t["chi"] == 3
    assert t["boundary_loops"] == 0 and t["consistent"]
    assert signed_volume(V, F) > 0


def test_defect_flipped_face_differs_only_in_that_face():
    V, F = g.defect_flipped_face(1, face=7)
    V0, F0 = g.icosphere(1)
    assert np.array_equal(V, V0)
    diff = np.flatnonzero(np.any(F != F0, axis=1))
    assert diff.tolist() == [7] and np.array_equal(F[7], F0[7, [0, 2, 1]])


def test_defect_seam_merges_to_sphere():
    V, F = g.defect_seam(8, 5)
    _, first, inv = np.unique(V, axis=0, return_index=True, return_inverse=True)
    F2 = first[inv.ravel()][F]
    assert len(V) - len(first) == 4
    keep = np.unique(F2)
    t = topology(V[keep], np.searchsorted(keep, F2))
    assert t["chi"] == 2 and t["boundary_loops"] == 0 and t["consistent"]


@pytest.mark.parametrize("call", [
    lambda: g.icosphere(-1), lambda: g.icosphere(2.5), lambda: g.icosphere(2, radius=0),
    lambda: g.uv_sphere(2, 4), lambda: g.uv_sphere(8, 1), lambda: g.uv_sphere(8, 4, radius=np.nan),
    lambda: g.torus(1.0, 1.5), lambda: g.torus(-1.0, 0.2), lambda: g.torus(n_major=2),
    lambda: g.genus2(3), lambda: g.genus2(8, smooth_iterations=-1), lambda: g.genus2("8"),
    lambda: g.cube(0), lambda: g.cube(2, size=-1), lambda: g.cube(True),
    lambda: g.disk(0), lambda: g.disk(2, 2), lambda: g.disk(2, 8, radius=0),
    lambda: g.hemisphere(2), lambda: g.hemisphere(8, 0), lambda: g.hemisphere(8, 2, radius=-2),
    lambda: g.mobius(2), lambda: g.mobius(8, 1), lambda: g.mobius(width=1.5),
    lambda: g.bumpy_sphere(2, amplitude=1.0), lambda: g.bumpy_sphere(2, frequency=0),
    lambda: g.bumpy_sphere(2, amplitude=-0.1),
    lambda: g.noisy_scan(10), lambda: g.noisy_scan(500, noise=-1), lambda: g.noisy_scan(500, seed=-1),
    lambda: g.scan_points(0), lambda: g.scan_points(10, noise=np.inf), lambda: g.scan_points(10, seed=1.5),
    lambda: g.scan_surface([[0.0, 0.0, 0.0]]), lambda: g.scan_surface([[1.0, 0.0]]),
    lambda: g.scan_surface([[np.nan, 0.0, 1.0]]),
    lambda: g.defect_flipped_face(1, face=80), lambda: g.defect_hole(0), lambda: g.defect_hole(1, vertex=-1),
    lambda: g.defect_seam(2, 4), lambda: g.defect_seam(8, 2), lambda: g.defect_nonmanifold_vertex(2),
])
def test_bad_input(call):
    with pytest.raises(ValueError):
        call()
