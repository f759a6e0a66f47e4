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


def test_angle_defect_equals_ddg_on_every_mesh():
    """One angle defect in geomlab: the polyhedral one is ddg's (flat angle from edge face counts)."""
    from geomlab import ddg
    from geomlab.mesh import euler_characteristic
    from geomlab.meshgen import defect_nonmanifold_vertex
    # two closed tetrahedra glued along the edge (0, 1), which has 4 faces: chi = 6 - 11 + 8 = 3
    V = np.array([[0., 0, 0], [0, 0, 1], [1, 0, 0.5], [0, 1, 0.5], [-1, 0, 0.5], [0, -1, 0.5]])
    tet = np.array([[0, 2, 1], [0, 3, 2], [0, 1, 3], [1, 2, 3]])
    F = np.vstack([tet, np.where(tet == 2, 4, np.where(tet == 3, 5, tet))[:, ::-1]])
    d = angle_defect(V, F)
    np.testing.assert_array_equal(d, ddg.angle_defect(V, F))
    assert euler_characteristic(F) == 3
    assert d.sum() == pytest.approx(6 * np.pi, abs=1e-12)                    # exact Gauss-Bonnet
    # the old 2 pi rule gives the two vertices of the 4-face edge pi too little each (sum 4 pi, not 6 pi)
    old = 2 * np.pi - total_angle(V, F)
    np.testing.assert_allclose(d[:2] - old[:2], np.pi, atol=1e-12)
    np.testing.assert_allclose(d[2:], old[2:], atol=1e-12)
    for V, F in (defect_nonmanifold_edge(), defect_nonmanifold_vertex(6), grid(), icosphere(1), torus()):
        np.testing.assert_array_equal(angle_defect(V, F), ddg.angle_defect(V, F))
        cls = vertex_classes(V, F)
        inner = cls != BOUNDARY
        np.testing.assert_array_equal(cls[inner] == ELLIPTIC, angle_defect(V, F)[inner] > 1e-8)


def test_mesh_topology_refusals_name_the_repair():
    V, F = defect_nonmanifold_edge()
    with pytest.raises(ValueError, match="make_manifold"):
        MeshTopology(F, len(V))
    Vi, Fi = icosphere(0)
    for bad, match in (((Fi, 11), "out of range"), ((Fi, True), "n_vertices"), ((Fi, "12"), "n_vertices"),
                       ((Fi.astype(float), 12), "integer")):
        with pytest.raises(ValueError, match=match):
            MeshTopology(*bad)
    T = MeshTopology(Fi, 12)
    for v in (12, -1, 1.5, "0", True):
        with pytest.raises(ValueError, match="v"):
            T.fan(v)


def test_unfold_one_ring_on_nonmanifold_meshes():
    from geomlab.geodesics.polyhedral import unfold_one_ring
    from geomlab.meshgen import defect_nonmanifold_vertex
    # a manifold vertex of a mesh with a pinched vertex elsewhere: unfolded as on the manifold part
    V, F = defect_nonmanifold_vertex(6)
    top = 13                                            # the centre of the upper base (a manifold vertex)
    assert V[top].tolist() == [0.0, 0.0, 1.0]
    ring, P = unfold_one_ring(V, F, top)
    assert ring[0] == ring[-1] and len(ring) == 7 and set(ring[:-1].tolist()) <= set(range(1, 7))
    np.testing.assert_allclose(np.linalg.norm(P, axis=1), np.linalg.norm(V[ring] - V[top], axis=1), atol=1e-12)
    # the pinched vertex itself has no one-ring: the refusal names it and the repair
    with pytest.raises(ValueError, match=r"vertex 0 is non-manifold.*make_manifold"):
        unfold_one_ring(V, F, 0)
    # a non-manifold edge: its end points are refused, the far vertices are boundary vertices with one face
    V, F = defect_nonmanifold_edge()
    with pytest.raises(ValueError, match=r"vertex 1 is non-manifold.*make_manifold"):
        unfold_one_ring(V, F, 1)
    ring, P = unfold_one_ring(V, F, 2)
    assert sorted(ring.tolist()) == [0, 1]


def test_one_mesh_topology_for_the_solvers_tracing_and_chapter_16():
    """prepare_mesh (exact, fast marching, heat, DGG) and tracing build the same MeshTopology class."""
    from geomlab import mesh
    from geomlab.geodesics._support import prepare_mesh
    V, F = grid(5)
    _, _, solver_topo = prepare_mesh(V, F, edge_manifold=False)
    T = MeshTopology(F, len(V))
    assert type(solver_topo) is MeshTopology
    for name in ("edges", "face_edges", "count", "edge_faces", "neighbors", "boundary", "vertex_face",
                 "vertex_corner", "labels"):
        np.testing.assert_array_equal(getattr(solver_topo, name), getattr(T, name))
    np.testing.assert_array_equal(T.edges, mesh.edges(F))              # the library's one edge order
    np.testing.assert_array_equal(T.boundary, mesh.boundary_vertices(F, n_vertices=len(V)))
    assert T.E is T.edges and T.EF is T.edge_faces and T.FE is T.face_edges and T.boundary_vertex is T.boundary
    L = np.linalg.norm(V[T.edges[:, 1]] - V[T.edges[:, 0]], axis=1)
    assert T.h is None and solver_topo.h == pytest.approx(L.mean(), rel=1e-15)
    f, i = np.nonzero(T.neighbors >= 0)                                  # the neighbour shares that edge
    g = T.neighbors[f, i]
    assert np.all((T.face_edges[f, i][:, None] == T.face_edges[g]).sum(axis=1) == 1) and np.all(f != g)
    for v in (0, 7, len(V) - 1):                                         # corners at each vertex (CSR)
        k = slice(T.corner_ptr[v], T.corner_ptr[v + 1])
        np.testing.assert_array_equal(T.vertex_faces(v), np.flatnonzero((F == v).any(axis=1)))
        assert np.all(F[T.corner_face[k], T.corner_index[k]] == v)
    # any mesh with manifold=False: the first two faces of a fin edge, its face count
    Vn, Fn = defect_nonmanifold_edge()
    Tn = MeshTopology(Fn, len(Vn), manifold=False)
    assert Tn.count.max() == 3 and np.all(Tn.edge_faces[Tn.count == 3] >= 0)


@pytest.mark.parametrize("sort", ["packed keys", "stable argsort"])
@pytest.mark.parametrize("mesh", ["disk", "nonmanifold", "shuffled torus"])
def test_edge_incidence_against_a_plain_construction(mesh, sort, monkeypatch):
    """Edges, face-edge table, counts and the faces of each edge (increasing) against a dictionary
    built face by face; a fin (3 faces on an edge), a boundary and shuffled faces included; both
    sorts (packed ``key * 3m + half-edge`` values, the stable argsort beyond int64)."""
    from geomlab.geodesics import _support
    from geomlab.geodesics._support import edge_incidence
    if sort == "stable argsort":
        monkeypatch.setattr(_support, "_UNIQUE_KEY_LIMIT", 0.0)
    if mesh == "disk":
        V, F = disk(3, 8)
    elif mesh == "nonmanifold":
        V, F = defect_nonmanifold_edge()
    else:
        V, F = torus(8, 6)
        F = F[np.random.default_rng(1).permutation(len(F))]
    F = np.asarray(F, dtype=np.int64)
    E, FE, count, faces, start = edge_incidence(F, len(V))
    table = {}
    for f, tri in enumerate(F.tolist()):
        for i in range(3):
            a, b = tri[(i + 1) % 3], tri[(i + 2) % 3]
            table.setdefault((min(a, b), max(a, b)), []).append(f)
    keys = sorted(table)
    assert E.tolist() == [list(k) for k in keys]
    assert count.tolist() == [len(table[k]) for k in keys]
    assert [faces[s:s + c].tolist() for s, c in zip(start, count)] == [sorted(table[k]) for k in keys]
    for f, tri in enumerate(F.tolist()):
        for i in range(3):
            a, b = tri[(i + 1) % 3], tri[(i + 2) % 3]
            assert tuple(E[FE[f, i]]) == (min(a, b), max(a, b))
    assert (mesh != "nonmanifold") or count.max() > 2


def test_topology_arrays_against_plain_constructions():
    """Components, first face and corner of each vertex, mean edge length and the lazily built
    edge faces / face neighbours, against direct constructions, on two components (one shuffled,
    with boundary) and an unreferenced vertex."""
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components
    V1, F1 = disk(3, 8)
    V2, F2 = torus(8, 6)
    F2 = F2[np.random.default_rng(2).permutation(len(F2))]
    V = np.r_[V2, [[5.0, 5.0, 5.0]], V1 + 3.0]
    F = np.r_[F2, F1 + len(V2) + 1].astype(np.int64)
    n = len(V)
    T = MeshTopology(F, n, manifold=False, V=V)
    E = np.unique(np.sort(np.r_[F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]], axis=1), axis=0)
    A = sp.coo_matrix((np.ones(2 * len(E)), (np.r_[E[:, 0], E[:, 1]], np.r_[E[:, 1], E[:, 0]])), shape=(n, n))
    np.testing.assert_array_equal(T.labels, connected_components(A, directed=False)[1])
    assert T.labels.max() == 2                                          # torus, lone vertex, disk
    for v in range(n):
        f, c = np.nonzero(F == v)
        want = (f[0], c[0]) if len(f) else (-1, 0)                     # f is sorted (row-major)
        assert (T.vertex_face[v], T.vertex_corner[v]) == want
    assert T.h == pytest.approx(np.linalg.norm(V[E[:, 1]] - V[E[:, 0]], axis=1).mean(), rel=1e-15)
    assert "neighbors" not in vars(T) and "edge_faces" not in vars(T)  # built on first use
    for e, (a, b) in enumerate(T.edges):
        on = np.flatnonzero(((F == a) | (F == b)).sum(axis=1) == 2)
        assert T.edge_faces[e].tolist() == (on.tolist() + [-1])[:2]
    for f in range(len(F)):
        for i in range(3):
            a, b = F[f, (i + 1) % 3], F[f, (i + 2) % 3]
            on = [g for g in np.flatnonzero(((F == a) | (F == b)).sum(axis=1) == 2) if g != f]
            assert T.neighbors[f, i] == (on[0] if on else -1)
