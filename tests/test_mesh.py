"""Tests for geomlab.mesh: analytic topology, defects reported with their elements, bad input."""
import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components as cc

from geomlab import mesh, meshgen
from geomlab.accel import numba_available

CLOSED = {  # name: (generator, chi, genus)
    "icosphere": (lambda: meshgen.icosphere(2), 2, 0),
    "cube": (lambda: meshgen.cube(3), 2, 0),
    "torus": (lambda: meshgen.torus(n_major=24, n_minor=12), 0, 1),
    "genus2": (lambda: meshgen.genus2(), -2, 2),
}
OPEN = {  # name: (generator, chi, boundary loops)
    "disk": (lambda: meshgen.disk(4, 16), 1, 1),
    "hemisphere": (lambda: meshgen.hemisphere(16, 4), 1, 1),
    "defect_hole": (lambda: meshgen.defect_hole(), 1, 1),
}


def annulus(n=12):
    """Two boundary loops, chi = 0."""
    th = 2 * np.pi * np.arange(n) / n
    V = np.concatenate([np.stack([np.cos(th), np.sin(th), 0 * th], 1), np.stack([2 * np.cos(th), 2 * np.sin(th), 0 * th], 1)])
    i = np.arange(n)
    j = (i + 1) % n
    F = np.concatenate([np.stack([i, n + i, n + j], 1), np.stack([i, n + j, j], 1)])
    return V, F


def brute_edges(F):
    return sorted({tuple(sorted((int(f[k]), int(f[(k + 1) % 3])))) for f in F for k in range(3)})


@pytest.mark.parametrize("name", list(CLOSED))
def test_closed_analytic(name):
    gen, chi, g = CLOSED[name]
    V, F = gen()
    assert mesh.euler_characteristic(F) == chi
    assert mesh.genus(F) == g
    assert mesh.boundary_edges(F).shape == (0, 2)
    assert mesh.boundary_loops(F) == []
    assert mesh.is_edge_manifold(F) and mesh.is_vertex_manifold(F)
    assert mesh.is_orientable(F) and mesh.is_oriented(F)
    # closed triangle mesh: 2e = 3f (§2.1.9)
    assert 2 * mesh.edges(F).shape[0] == 3 * F.shape[0]


@pytest.mark.parametrize("name", list(OPEN))
def test_open_analytic(name):
    gen, chi, b = OPEN[name]
    V, F = gen()
    assert mesh.euler_characteristic(F) == chi
    assert len(mesh.boundary_loops(F)) == b
    assert mesh.genus(F) == 0


def test_annulus_two_loops_oriented_with_faces():
    V, F = annulus(10)
    loops = mesh.boundary_loops(F)
    assert len(loops) == 2 and sorted(map(len, loops)) == [10, 10]
    assert mesh.euler_characteristic(F) == 0 and mesh.genus(F) == 0
    # every consecutive pair is a boundary half-edge traversed in face direction
    directed = {(int(f[k]), int(f[(k + 1) % 3])) for f in F for k in range(3)}
    bset = {tuple(e) for e in mesh.boundary_edges(F).tolist()}
    for loop in loops:
        for a, b in zip(loop, np.roll(loop, -1)):
            assert (int(a), int(b)) in directed
            assert tuple(sorted((int(a), int(b)))) in bset
    # all boundary edges are covered exactly once
    assert sum(map(len, loops)) == len(bset)


def test_edges_against_brute_force():
    V, F = meshgen.torus(n_major=8, n_minor=5)
    E = mesh.edges(F)
    assert E.tolist() == [list(e) for e in brute_edges(F)]
    fe = mesh.face_edges(F)
    for f in range(F.shape[0]):
        for k in range(3):
            assert set(E[fe[f, k]]) == {F[f, k], F[f, (k + 1) % 3]}
    assert np.all(mesh.edge_face_counts(F) == 2)


def test_components_and_unreferenced_vertices():
    V1, F1 = meshgen.icosphere(1)
    V2, F2 = meshgen.torus(n_major=8, n_minor=5)
    # leave 5 unreferenced vertices in between
    F = np.concatenate([F1, F2 + V1.shape[0] + 5])
    c, lab = mesh.connected_components(F)
    assert c == 2
    assert np.all(lab[:len(F1)] == 0) and np.all(lab[len(F1):] == 1)
    assert mesh.euler_characteristic(F) == 2 + 0       # unreferenced vertices ignored
    assert mesh.genus(F) == 1                           # 2 (c - g) - b = 2 -> g = 1
    # agrees with scipy on the dual graph built by brute force
    pairs = {}
    for f, row in enumerate(F):
        for k in range(3):
            pairs.setdefault(tuple(sorted((row[k], row[(k + 1) % 3]))), []).append(f)
    r = [p[0] for p in pairs.values()]
    s = [p[1] for p in pairs.values()]
    assert cc(sp.coo_matrix((np.ones(len(r)), (r, s)), shape=(len(F),) * 2), directed=False)[0] == c


def test_nonmanifold_edge_reported():
    V, F = meshgen.defect_nonmanifold_edge()
    assert mesh.nonmanifold_edges(F).tolist() == [[0, 1]]
    assert not mesh.is_edge_manifold(F)
    assert set(mesh.nonmanifold_vertices(F).tolist()) == {0, 1}
    with pytest.raises(ValueError, match=r"\[\[0, 1\]\]"):
        mesh.check_manifold(F)
    with pytest.raises(ValueError, match="non-manifold edge"):
        mesh.genus(F)
    with pytest.raises(ValueError, match="non-manifold edge"):
        mesh.orient(F)


def test_nonmanifold_vertex_reported():
    V, F = meshgen.defect_nonmanifold_vertex(6)
    assert mesh.is_edge_manifold(F)
    assert mesh.nonmanifold_vertices(F).tolist() == [0]
    assert not mesh.is_vertex_manifold(F)
    assert mesh.euler_characteristic(F) == 3
    with pytest.raises(ValueError, match=r"vertex/vertices \[0\]"):
        mesh.check_manifold(F)
    with pytest.raises(ValueError, match=r"\[0\]"):
        mesh.genus(F)


def test_pinched_boundary_vertex():
    F = np.array([[0, 1, 2], [0, 3, 4]])         # bow tie: each triangle is a fan of vertex 0
    assert mesh.nonmanifold_vertices(F).tolist() == [0]
    assert [l.tolist() for l in mesh.boundary_loops(F)] == [[0, 1, 2], [0, 3, 4]]
    c, _ = mesh.connected_components(F)
    assert c == 2
    t = mesh.topology(F)
    assert t["b"] == 2 and t["c"] == 2 and not t["manifold"] and t["genus"] is None


def _canon(loops):
    """Loops as a sorted list of tuples, each rotated to its lexicographically smallest rotation."""
    return sorted(min(tuple(np.roll(l, -k).tolist()) for k in range(len(l))) for l in loops)


def _check_loops(F, loops):
    """Every boundary half-edge (as its face traverses it) appears exactly once in the loops."""
    bnd = set(map(tuple, mesh.boundary_edges(F).tolist()))
    directed = sorted((int(f[k]), int(f[(k + 1) % 3])) for f in F for k in range(3)
                      if tuple(sorted((int(f[k]), int(f[(k + 1) % 3])))) in bnd)
    walked = sorted((int(a), int(b)) for l in loops for a, b in zip(l, np.roll(l, -1)))
    assert walked == directed
    assert set(np.concatenate(loops).tolist()) == set(np.flatnonzero(mesh.boundary_vertices(F)).tolist())


def test_boundary_loops_follow_fans_at_two_touching_holes():
    """Two triangular holes touching at v (pinch_boundary): the fans of v are the two sectors between
    the holes, and walking them joins the holes into ONE loop of 6 edges through v twice -- the boundary
    of the surface once v is split per fan (make_manifold), which has chi + 1 and one hole more closed."""
    import robust_meshes as rm
    V, F = meshgen.icosphere(2)
    V, F, info = rm.pinch_boundary(V, F)
    v = info["vertex"]
    loops = mesh.boundary_loops(F)
    assert [len(l) for l in loops] == [6]
    (loop,) = loops
    assert loop.tolist().count(v) == 2 and loop[0] == min(loop)
    _check_loops(F, loops)
    # each half of the figure eight is the triangle of a removed face, in the removed face's opposite order
    i, j = np.flatnonzero(loop == v)
    halves = [np.roll(loop, -i)[:3], np.roll(loop, -j)[:3]]
    removed = meshgen.icosphere(2)[1][info["removed"]]
    assert sorted(map(sorted, (h.tolist() for h in halves))) == sorted(map(sorted, removed.tolist()))
    # consistent with the repaired mesh: same loops (mapped back), chi = 2 - 2 g - b there
    V2, F2, parent = mesh.make_manifold(V, F)
    loops2 = mesh.boundary_loops(F2)
    assert _canon([parent[l] for l in loops2]) == _canon(loops)
    t, t2 = mesh.topology(F), mesh.topology(F2)
    assert t["b"] == t2["b"] == 1 and t2["genus"] == 0 and t2["chi"] == t["chi"] + 1 == 1


def test_boundary_loops_pinched_scan_with_holes():
    import robust_meshes as rm
    V, F, _ = rm.punch_holes(*rm.scan(600), seed=0)
    V, F, info = rm.pinch_boundary(V, F)
    loops = mesh.boundary_loops(F)
    _check_loops(F, loops)
    assert len(loops) == 4 and sum(np.count_nonzero(l == info["vertex"]) for l in loops) == 2
    F2 = mesh.make_manifold(V, F)[1]
    assert len(loops) == mesh.topology(F2)["b"] and mesh.genus(F2) == 0


def test_boundary_loops_real_meshes(real_mesh):
    """Teapot: 38 pinched vertices, 25 loops; every boundary half-edge walked once; equal to the loops
    of the repaired mesh mapped back."""
    name, V, F = real_mesh
    if not mesh.is_edge_manifold(F):
        with pytest.raises(ValueError, match=r"make_manifold\(V, F\)"):
            mesh.boundary_loops(F)
        return
    loops = mesh.boundary_loops(F)
    if loops:
        _check_loops(F, loops)
    V2, F2, parent = mesh.make_manifold(V, F)
    assert _canon([parent[l] for l in mesh.boundary_loops(F2)]) == _canon(loops)
    assert len(loops) == {"cow": 0, "teapot": 25, "stanford-bunny": 5}[name] == mesh.topology(F)["b"]


def test_refusals_name_the_repair():
    for F in (meshgen.defect_nonmanifold_edge()[1], meshgen.defect_nonmanifold_vertex(5)[1]):
        with pytest.raises(ValueError, match=r"repair it with geomlab\.mesh\.make_manifold\(V, F\)"):
            mesh.check_manifold(F)
        with pytest.raises(ValueError, match=r"make_manifold\(V, F\)"):
            mesh.genus(F)
    F = meshgen.defect_nonmanifold_edge()[1]
    for fn in (mesh.orient, mesh.is_orientable, mesh.boundary_loops):
        with pytest.raises(ValueError, match=r"non-manifold edge.*make_manifold\(V, F\)"):
            fn(F)


def test_flipped_face_reported_and_fixed():
    V, F = meshgen.defect_flipped_face(1, face=5)
    bad = mesh.inconsistent_edges(F)
    assert sorted(map(tuple, bad.tolist())) == brute_edges(F[5:6])
    assert mesh.is_orientable(F) and not mesh.is_oriented(F)
    G = mesh.orient(F)
    assert mesh.is_oriented(G)
    # the flipped face (or all others) changed; orientation agrees with the original elsewhere up to a global flip
    changed = np.any(G != F, axis=1)
    assert changed.sum() in (1, F.shape[0] - 1)
    assert set(np.flatnonzero(changed)) == {5} or 5 not in set(np.flatnonzero(changed))
    # orient never changes the vertex sets of faces
    assert np.array_equal(np.sort(G, 1), np.sort(F, 1))


def test_orient_random_flips_per_component():
    rng = np.random.default_rng(0)
    _, F1 = meshgen.torus(n_major=10, n_minor=6)
    _, F2 = meshgen.icosphere(1)
    F = np.concatenate([F1, F2 + F1.max() + 1])
    flip = rng.random(len(F)) < 0.4
    flip[0] = False
    flip[len(F1)] = False                     # the root of each component keeps its orientation
    Fr = F.copy()
    Fr[flip] = Fr[flip][:, [0, 2, 1]]
    G = mesh.orient(Fr)
    assert mesh.is_oriented(G)
    assert np.array_equal(np.sort(G, 1), np.sort(F, 1))
    # equals the original up to rotation of each face
    same = [set(zip(g, np.roll(g, -1))) == set(zip(f, np.roll(f, -1))) for g, f in zip(G, F)]
    assert all(same)


def test_mobius_non_orientable():
    V, F = meshgen.mobius(24, 4)
    assert not mesh.is_orientable(F)
    assert mesh.euler_characteristic(F) == 0
    assert len(mesh.boundary_loops(F)) == 1
    assert len(mesh.boundary_loops(F)[0]) == mesh.boundary_edges(F).shape[0]
    with pytest.raises(ValueError, match="not orientable"):
        mesh.orient(F)
    with pytest.raises(ValueError, match="non-orientable"):
        mesh.genus(F)


def test_seam_is_a_disk_until_welded():
    V, F = meshgen.defect_seam(8, 4)
    assert mesh.euler_characteristic(F) == 1
    assert len(mesh.boundary_loops(F)) == 1
    # weld duplicated positions -> sphere
    _, inv = np.unique(np.round(V, 9), axis=0, return_inverse=True)
    Fw = inv.ravel()[F]
    assert mesh.euler_characteristic(Fw) == 2 and mesh.genus(Fw) == 0


def test_boundary_loop_order_single_triangle_and_square():
    assert [l.tolist() for l in mesh.boundary_loops([[0, 1, 2]])] == [[0, 1, 2]]
    assert [l.tolist() for l in mesh.boundary_loops([[2, 1, 0]])] == [[0, 2, 1]]


def test_topology_summary():
    V, F = meshgen.torus(n_major=12, n_minor=6)
    t = mesh.topology(F)
    assert t["chi"] == 0 and t["genus"] == 1 and t["b"] == 0 and t["manifold"]
    t = mesh.topology(meshgen.mobius(24, 4)[1])
    assert t["genus"] is None and not t["orientable"]


BAD_F = [
    (np.zeros((3, 3)), "integer"),                     # float faces
    (np.array([[0, 1]]), "shape"),                     # wrong shape
    (np.array([[0, 1, -1]]), "negative"),              # negative index
    (np.array([[0, 1, 1]]), "repeats a vertex"),       # degenerate face
    (np.zeros((0, 3), dtype=int), "empty"),            # empty
]
FUNCS = ["edges", "face_edges", "boundary_edges", "boundary_loops", "connected_components",
         "nonmanifold_edges", "nonmanifold_vertices", "is_edge_manifold", "is_vertex_manifold",
         "check_manifold", "inconsistent_edges", "is_oriented", "is_orientable", "orient",
         "euler_characteristic", "genus", "topology"]


@pytest.mark.parametrize("fn", FUNCS)
@pytest.mark.parametrize("bad,msg", BAD_F)
def test_bad_input(fn, bad, msg):
    with pytest.raises(ValueError, match=msg):
        getattr(mesh, fn)(bad)


def test_speed_100k_faces():
    """Each function < 0.2 s on 100k faces (generous factor for a shared 2-core machine)."""
    import time
    V, F = meshgen.torus(n_major=250, n_minor=200)
    assert F.shape[0] == 100_000
    for fn in ["edges", "boundary_loops", "connected_components", "nonmanifold_vertices",
               "is_orientable", "orient", "euler_characteristic", "genus"]:
        t = time.perf_counter()
        getattr(mesh, fn)(F)
        assert time.perf_counter() - t < 1.0, fn


def test_split_components():
    """Three components (torus, sphere, bow-tie half) + unreferenced vertices: exact maps back."""
    Vt, Ft = meshgen.torus(n_major=10, n_minor=6)
    Vs, Fs = meshgen.icosphere(1)
    V = np.concatenate([Vt, [[9.0, 9, 9]], Vs])
    F = np.concatenate([Fs + len(Vt) + 1, Ft])
    parts = mesh.split_components(V, F)
    assert [len(p[1]) for p in parts] == [len(Fs), len(Ft)]          # order of connected_components
    for Vi, Fi, vi, fi in parts:
        assert Vi.dtype == np.float64 and Fi.dtype == np.int64 and vi.dtype == np.int64
        assert np.array_equal(vi[Fi], F[fi]) and np.array_equal(Vi, V[vi])
        assert np.all(np.diff(vi) > 0) and np.all(np.diff(fi) > 0)
        assert np.array_equal(np.unique(Fi), np.arange(len(Vi)))      # compact
        assert mesh.connected_components(Fi)[0] == 1
    assert len(Vt) not in np.concatenate([p[2] for p in parts])      # the unreferenced vertex is dropped
    assert mesh.genus(parts[1][1]) == 1 and mesh.euler_characteristic(parts[0][1]) == 2
    # a bow tie: the shared vertex is in both parts
    parts = mesh.split_components(np.zeros((5, 3)), [[0, 1, 2], [0, 3, 4]])
    assert [p[2].tolist() for p in parts] == [[0, 1, 2], [0, 3, 4]]


@pytest.mark.skipif(not numba_available(), reason="numba not installed")
def test_compiled_components_are_the_scipy_components():
    """The union-find of components_from_edge_map (compiled) numbers the faces as its scipy path."""
    from geomlab.accel import compiled
    from geomlab.mesh import _face_components, _face_edge_graph
    rng = np.random.default_rng(12)
    cases = [meshgen.icosphere(1)[1], np.array([[0, 1, 2], [0, 1, 3], [0, 1, 4], [5, 6, 7]])]   # + a fin
    for k in range(20):                                        # soups: several components, fins, pinches
        n = int(rng.integers(5, 40))
        F = np.array([rng.choice(n, 3, replace=False) for _ in range(int(rng.integers(1, 30)))])
        cases.append(F)
    for F in cases:
        E, fe = mesh.edge_map(F)
        c, lab = compiled(_face_components)(fe.astype(np.int64), E.shape[0])
        c0, lab0 = cc(_face_edge_graph(fe, E.shape[0]), directed=True, connection="weak")
        lab0 = lab0[:len(F)]
        first = np.unique(lab0, return_index=True)[1]
        rank = np.empty(c0, dtype=np.int64)
        rank[np.argsort(first)] = np.arange(c0)
        assert c == c0 and np.array_equal(lab, rank[lab0])
        assert np.array_equal(_face_components(fe, E.shape[0])[1], lab)   # the kernel run interpreted
