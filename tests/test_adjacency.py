"""Tests for geomlab.adjacency: the nine relations against brute force and identities."""
import numpy as np
import pytest

from geomlab import mesh, meshgen
from geomlab.adjacency import RELATIONS, Adjacency


def brute(F, n):
    E = mesh.edges(F)
    eid = {tuple(e): k for k, e in enumerate(E.tolist())}
    R = {r: {} for r in RELATIONS}
    for i in range(n):
        R["vv"][i] = sorted({int(x) for f in F if i in f for x in f if x != i})
        R["ve"][i] = sorted(k for k, e in enumerate(E.tolist()) if i in e)
        R["vf"][i] = sorted(f for f, row in enumerate(F.tolist()) if i in row)
    for k, (a, b) in enumerate(E.tolist()):
        R["ev"][k] = [a, b]
        R["ee"][k] = sorted(j for j, e in enumerate(E.tolist()) if j != k and (a in e or b in e))
        R["ef"][k] = sorted(f for f, row in enumerate(F.tolist()) if a in row and b in row)
    for f, row in enumerate(F.tolist()):
        R["fv"][f] = row
        R["fe"][f] = [eid[tuple(sorted((row[k], row[(k + 1) % 3])))] for k in range(3)]
        R["ff"][f] = sorted(g for g, r2 in enumerate(F.tolist()) if g != f and len(set(row) & set(r2)) == 2)
    return R


MESHES = {"disk": lambda: meshgen.disk(2, 8), "icosphere": lambda: meshgen.icosphere(1),
          "nonmanifold_edge": meshgen.defect_nonmanifold_edge,
          "mobius": lambda: meshgen.mobius(8, 2)}


@pytest.mark.parametrize("name", list(MESHES))
def test_all_nine_against_brute_force(name):
    V, F = MESHES[name]()
    adj = Adjacency(F, n_vertices=V.shape[0])
    R = brute(F, V.shape[0])
    for rel in RELATIONS:
        size = {"v": adj.n_vertices, "e": adj.n_edges, "f": adj.n_faces}[rel[0]]
        for i in range(size):
            got = getattr(adj, rel)(i)
            assert got.dtype == np.int64
            assert got.tolist() == R[rel][i], (rel, i)


def test_matrices_identities():
    V, F = meshgen.torus(n_major=10, n_minor=6)
    adj = Adjacency(F)
    for rel in RELATIONS:
        M = adj.matrix(rel)
        rows = {"v": adj.n_vertices, "e": adj.n_edges, "f": adj.n_faces}
        assert M.shape == (rows[rel[0]], rows[rel[1]])
    assert (adj.matrix("ve") - adj.matrix("ev").T).nnz == 0
    assert (adj.matrix("vf") - adj.matrix("fv").T).nnz == 0
    assert (adj.matrix("ef") - adj.matrix("fe").T).nnz == 0
    assert (adj.matrix("vv") - adj.matrix("vv").T).nnz == 0
    # closed mesh: every face has 3 neighbours, every edge 2 faces, average degree 6 (§2.1.9)
    assert np.all(np.diff(adj.matrix("ff").indptr) == 3)
    assert np.all(np.diff(adj.matrix("ef").indptr) == 2)
    assert adj.degree().mean() == pytest.approx(6.0)
    # degree sum = 2 e (handshake)
    assert adj.degree().sum() == 2 * adj.n_edges


def test_edge_indexing_shared_with_mesh_and_halfedge():
    from geomlab.halfedge import HalfEdgeMesh
    V, F = meshgen.disk(3, 10)
    adj = Adjacency(F)
    hm = HalfEdgeMesh.from_faces(F, V)
    assert np.array_equal(adj.E, mesh.edges(F))
    assert np.array_equal(hm.edges(), adj.E)
    for k in (0, 7, adj.n_edges - 1):
        a, b = adj.E[k]
        assert adj.edge_index(a, b) == k == hm.edge_index(b, a)


def test_unreferenced_vertices_have_empty_neighbourhoods():
    adj = Adjacency([[0, 1, 2]], n_vertices=5)
    assert adj.vv(4).size == 0 and adj.vf(3).size == 0
    assert adj.matrix("vv").shape == (5, 5)


def test_bad_input():
    adj = Adjacency([[0, 1, 2]])
    with pytest.raises(ValueError, match="out of range"):
        adj.vv(3)
    with pytest.raises(ValueError, match="integer"):
        adj.ff(0.5)
    with pytest.raises(ValueError, match="relation"):
        adj.query("vx", 0)
    with pytest.raises(ValueError, match="n_vertices"):
        Adjacency([[0, 1, 2]], n_vertices=2)
    with pytest.raises(ValueError, match="shape"):
        Adjacency([[0, 1]])
    with pytest.raises(ValueError, match="not joined"):
        adj.edge_index(0, 0)


def test_build_time_100k():
    import time
    V, F = meshgen.torus(n_major=250, n_minor=200)
    t = time.perf_counter()
    adj = Adjacency(F)
    assert time.perf_counter() - t < 3.0
    t = time.perf_counter()
    for i in range(1000):
        adj.vv(i)
    assert time.perf_counter() - t < 0.5
