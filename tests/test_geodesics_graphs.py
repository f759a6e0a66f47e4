"""Tests of geomlab.geodesics.graphs: graphs of §15.2.7 and their shortest paths."""
import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra as scipy_dijkstra

from geomlab.geodesics.cut_locus import cut_locus, face_gradients
from geomlab.geodesics.graphs import (GRAPH_KINDS, dijkstra, dijkstra_graph, geodesic_graph,
                                      graph_relaxation, graph_sources, relaxation, shortest_path,
                                      slf_lll, slf_lll_graph)
from geomlab.meshgen import bumpy_sphere, defect_nonmanifold_edge, disk, icosphere
from geomlab.geodesics import graphs as graphs_module
from geomlab.meshpoint import MeshPoint

HAVE_NUMBA = graphs_module._numba_available()
compiled = pytest.param("compiled", marks=pytest.mark.skipif(not HAVE_NUMBA, reason="numba not installed"))


def great_circle(V, i):
    U = V / np.linalg.norm(V, axis=1, keepdims=True)
    return np.arccos(np.clip(U @ U[i], -1.0, 1.0))


@pytest.fixture(scope="module")
def bumpy():
    return bumpy_sphere(3)


@pytest.mark.parametrize("method", ["heap", "frontier", compiled])
def test_dijkstra_equals_scipy(bumpy, method):
    V, F = bumpy
    G = geodesic_graph(V, F, "edges")
    for src in ([0], [5, 77, 300]):
        ref = scipy_dijkstra(G.graph, indices=src, min_only=True)
        d, pred = dijkstra_graph(G.graph, src, return_predecessors=True, method=method)
        np.testing.assert_allclose(d, ref, rtol=0, atol=1e-12)
        # back-tracked paths have the right length
        for t in (11, 200, len(V) - 1):
            path = shortest_path(pred, t)
            assert path[0] in src and path[-1] == t
            assert np.linalg.norm(np.diff(V[path], axis=0), axis=1).sum() == pytest.approx(d[t], abs=1e-12)


@pytest.mark.parametrize("kind", GRAPH_KINDS)
def test_slf_lll_and_relaxation_equal_dijkstra(bumpy, kind):
    V, F = bumpy
    G = geodesic_graph(V, F, kind, steiner_points=2)
    nodes, dists = graph_sources(G, [3, MeshPoint(40, (0.2, 0.5, 0.3))])
    ref = scipy_dijkstra(G.graph, indices=0)          # sanity: graph is usable by scipy
    assert np.isfinite(ref[G.vertex_nodes]).all() or kind == "dual"
    d = dijkstra_graph(G.graph, nodes, dists, method="heap")
    np.testing.assert_allclose(dijkstra_graph(G.graph, nodes, dists, method="frontier"), d, atol=1e-12)
    for method in ("deque", "batch") + (("compiled",) if HAVE_NUMBA else ()):
        np.testing.assert_allclose(slf_lll_graph(G.graph, nodes, dists, method=method), d, atol=1e-12)
    if HAVE_NUMBA:
        np.testing.assert_allclose(dijkstra_graph(G.graph, nodes, dists, method="compiled"), d, atol=1e-12)
    np.testing.assert_allclose(graph_relaxation(G.graph, nodes, dists), d, atol=1e-12)
    dv = dijkstra(V, F, [3, MeshPoint(40, (0.2, 0.5, 0.3))], graph=G)
    np.testing.assert_allclose(dv, d[G.vertex_nodes], atol=0)
    np.testing.assert_allclose(slf_lll(V, F, [3, MeshPoint(40, (0.2, 0.5, 0.3))], graph=G), dv, atol=1e-12)
    np.testing.assert_allclose(relaxation(V, F, [3, MeshPoint(40, (0.2, 0.5, 0.3))], graph=G), dv, atol=1e-12)


def test_relaxation_predecessors(bumpy):
    V, F = bumpy
    G = geodesic_graph(V, F).graph
    d, pred = graph_relaxation(G, 7, return_predecessors=True)
    path = shortest_path(pred, 123)
    assert path[0] == 7 and np.linalg.norm(np.diff(V[path], axis=0), axis=1).sum() == pytest.approx(d[123])


def test_steiner_converges_to_great_circle():
    V, F = icosphere(3)
    exact = great_circle(V, 0)
    errs = []
    for k in (0, 1, 3, 7):
        d = dijkstra(V, F, 0, graph="steiner", steiner_points=k)
        errs.append(np.mean(np.abs(d[1:] - exact[1:]) / exact[1:]))
    assert all(a > b for a, b in zip(errs, errs[1:])), errs
    assert errs[-1] < 2e-3 and errs[0] > 0.05


def test_graph_sizes_and_bounds():
    V, F = icosphere(2)
    n, m, e = len(V), len(F), len(F) * 3 // 2
    chord = np.linalg.norm(V - V[0], axis=1)
    sizes = {"edges": n, "dual": m + n, "primal_dual": n, "steiner": n + 3 * e}
    dist = {}
    for kind in GRAPH_KINDS:
        G = geodesic_graph(V, F, kind, steiner_points=3)
        assert G.n_nodes == sizes[kind] and G.positions.shape == (G.n_nodes, 3)
        dist[kind] = dijkstra(V, F, 0, graph=G)
        assert np.all(dist[kind] >= chord - 1e-12) and dist[kind][0] == 0
    assert np.all(dist["primal_dual"] <= dist["edges"] + 1e-12)
    assert np.all(dist["steiner"] <= dist["edges"] + 1e-12)
    assert geodesic_graph(V, F, "primal_dual").n_arcs == 2 * (e + e)   # convex quads: every diagonal kept


def test_flat_mesh_point_source_and_concave_quads():
    V, F = disk(6, 24)
    src = MeshPoint(30, (0.2, 0.3, 0.5))
    p = src.position(V, F)
    d = dijkstra(V, F, src, graph="steiner", steiner_points=6)
    eu = np.linalg.norm(V - p, axis=1)
    assert np.all(d >= eu - 1e-12) and np.mean(d - eu) < 0.02 * np.mean(eu)
    # a dent: the primal-dual arc of a non-convex quad would be shorter than the surface path
    V2 = np.array([[0, 0, 0], [1, 0, 0], [-0.5, 0.1, 0], [0.1, -1, 0.0]])
    F2 = np.array([[0, 1, 2], [1, 0, 3]])
    G = geodesic_graph(V2, F2, "primal_dual")
    assert G.graph[2, 3] == 0                          # segment 2-3 leaves the quad: no arc
    V2[2] = [0.1, 0.1, 0]
    assert geodesic_graph(V2, F2, "primal_dual").graph[2, 3] == pytest.approx(1.1)


def test_disconnected_mesh_gives_inf_never_nan():
    V1, F1 = icosphere(1)
    V = np.vstack([V1, V1 + 5.0])
    F = np.vstack([F1, F1 + len(V1)])
    for kind in GRAPH_KINDS:
        for fn in (dijkstra, slf_lll, relaxation):
            d = fn(V, F, 0, graph=kind)
            assert not np.isnan(d).any()
            assert np.isinf(d[len(V1):]).all() and np.isfinite(d[:len(V1)]).all()
    extra = ("compiled",) if HAVE_NUMBA else ()
    for method in ("heap", "frontier") + extra:
        G = geodesic_graph(V, F).graph
        assert np.isinf(dijkstra_graph(G, 0, method=method)[len(V1):]).all()
    for method in ("deque", "batch") + extra:
        assert np.isinf(slf_lll_graph(G, 0, method=method)[len(V1):]).all()


def test_bad_input():
    V, F = icosphere(1)
    with pytest.raises(ValueError, match="out of range"):
        dijkstra(V, F, len(V))
    with pytest.raises(ValueError, match="sums to"):
        dijkstra(V, F, MeshPoint(0, (0.5, 0.6, 0.1)))
    with pytest.raises(ValueError, match="face"):
        dijkstra(V, F, MeshPoint(len(F), (0.5, 0.4, 0.1)))
    with pytest.raises(ValueError, match="kind"):
        geodesic_graph(V, F, "voronoi")
    with pytest.raises(ValueError, match="steiner_points"):
        geodesic_graph(V, F, "steiner", steiner_points=-1)
    Vn, Fn = defect_nonmanifold_edge()            # accepted (tests/test_nonmanifold.py)
    np.testing.assert_allclose(dijkstra(Vn, Fn, 0), np.linalg.norm(Vn - Vn[0], axis=1), atol=1e-15)
    G = sp.csr_matrix(([1.0, -1.0], ([0, 1], [1, 2])), shape=(3, 3))
    with pytest.raises(ValueError, match="non-negative"):
        dijkstra_graph(G, 0)
    with pytest.raises(ValueError, match="source_nodes"):
        slf_lll_graph(geodesic_graph(V, F).graph, 99)
    with pytest.raises(ValueError, match="cycle"):
        shortest_path([1, 0], 0)
    with pytest.raises(ValueError, match="method"):
        dijkstra(V, F, 0, method="fibonacci")
    with pytest.raises(ValueError, match="max_sweeps"):
        graph_relaxation(geodesic_graph(V, F).graph, 0, max_sweeps=1)


def test_cut_locus_two_sources_is_the_bisector():
    V, F = disk(12, 48)
    a, b = np.argmin(np.linalg.norm(V - [-0.5, 0, 0], axis=1)), np.argmin(np.linalg.norm(V - [0.5, 0, 0], axis=1))
    u = np.minimum(np.linalg.norm(V - V[a], axis=1), np.linalg.norm(V - V[b], axis=1))
    cl = cut_locus(V, F, u)
    mid = cl.segments.mean(axis=1)
    assert len(cl.edges) > 10 and np.abs(mid[:, 0] - (V[a, 0] + V[b, 0]) / 2).max() < 0.12
    # a single smooth front has no cut locus
    assert len(cut_locus(V, F, np.linalg.norm(V - [3.0, 0, 0], axis=1)).edges) == 0
    np.testing.assert_allclose(face_gradients(V, F, 2 * V[:, 0] + V[:, 1]), [[2, 1, 0]] * len(F), atol=1e-9)
    with pytest.raises(ValueError, match="threshold"):
        cut_locus(V, F, u, threshold=1.5)


def test_cut_locus_sphere_antipode():
    V, F = icosphere(3)
    cl = cut_locus(V, F, dijkstra(V, F, 0, graph="steiner", steiner_points=3))
    assert len(cl.edges) > 0 and np.all(cl.segments.mean(axis=1) @ V[0] < -0.8)


def test_kernels_in_pure_python():
    """The kernels behind method='compiled' are plain Python too: same results uncompiled."""
    V, F = icosphere(1)
    G = geodesic_graph(V, F, "steiner", steiner_points=1).graph
    ref = scipy_dijkstra(G, indices=[0, 9], min_only=True)
    for kernel, extra in ((graphs_module._dijkstra_kernel, ()), (graphs_module._slf_lll_kernel, (10 ** 6,))):
        d = np.full(G.shape[0], np.inf)
        d[[0, 9]] = 0.0
        pred = np.full(G.shape[0], -1, dtype=np.int64)
        out = kernel(G.indptr, G.indices, G.data, d, pred, *extra)
        assert out is None or out is True
        np.testing.assert_allclose(d, ref, atol=1e-12)
        path = shortest_path(pred, 30)
        assert path[0] in (0, 9) and path[-1] == 30


def test_without_numba_auto_falls_back(monkeypatch):
    monkeypatch.setattr(graphs_module, "_numba_available", lambda: False)
    V, F = icosphere(2)
    G = geodesic_graph(V, F).graph
    np.testing.assert_allclose(dijkstra_graph(G, 0), scipy_dijkstra(G, indices=0), atol=1e-12)
    np.testing.assert_allclose(slf_lll_graph(G, 0), scipy_dijkstra(G, indices=0), atol=1e-12)
    with pytest.raises(ValueError, match="numba"):
        dijkstra_graph(G, 0, method="compiled")


def test_sources_on_edges_and_dual_sinks():
    V, F = icosphere(1)
    G = geodesic_graph(V, F, "dual")
    assert G.graph[G.vertex_nodes].nnz == 0            # vertex nodes are sinks
    d = dijkstra(V, F, 4, graph=G)
    assert d[4] == 0 and np.all(d[np.arange(len(V)) != 4] > 0)
    nodes, dists = graph_sources(geodesic_graph(V, F), MeshPoint(0, (0.5, 0.5, 0.0)))
    assert len(nodes) == 4                             # both faces of the edge
    np.testing.assert_allclose(np.sort(dists)[:2], np.linalg.norm(V[F[0, 0]] - V[F[0, 1]]) / 2)


@pytest.mark.skipif(not HAVE_NUMBA, reason="numba not installed")
@pytest.mark.parametrize("mesh", ["bumpy", "nonmanifold", "unreferenced", "fan"])
def test_compiled_edge_graph_is_the_numpy_one(monkeypatch, bumpy, mesh):
    """The compiled edge-CSR builder gives the sorted-key one's matrix bit for bit (and scipy's edges)."""
    if mesh == "bumpy":
        V, F = bumpy
    elif mesh == "nonmanifold":
        V, F = defect_nonmanifold_edge()
    elif mesh == "unreferenced":
        V, F = icosphere(1)
        V, F = np.vstack([V, [[5.0, 5, 5]]]), F                  # a vertex no face uses: an empty row
    else:                                                      # one vertex of degree 80 (np.sort branch)
        t = np.linspace(0, 2 * np.pi, 81)[:-1]
        V = np.vstack([[0, 0, 0], np.column_stack([np.cos(t), np.sin(t), np.zeros(80)])])
        F = np.column_stack([np.zeros(80, int), 1 + np.arange(80), 1 + (np.arange(80) + 1) % 80])
    A = geodesic_graph(V, F).graph
    monkeypatch.setattr(graphs_module, "_numba_available", lambda: False)
    B = geodesic_graph(V, F).graph
    for x, y in [(A.indptr, B.indptr), (A.indices, B.indices), (A.data, B.data)]:
        assert np.array_equal(x, y)
    assert A.has_sorted_indices and (A != A.T).nnz == 0
    E = np.unique(np.sort(np.vstack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0)
    assert A.nnz == 2 * len(E)
    np.testing.assert_array_equal(A[E[:, 0], E[:, 1]].A1, np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1))


def test_one_shot_validates_once(monkeypatch):
    """dijkstra(V, F, s) checks the mesh once; the graph it builds is not checked again."""
    import geomlab.geodesics.graphs as g
    calls = {"mesh": 0, "graph": 0}
    check_mesh, check_graph = g.check_mesh, g._check_graph

    def counting_mesh(*a, **k):
        calls["mesh"] += 1
        return check_mesh(*a, **k)

    def counting_graph(*a, **k):
        calls["graph"] += 1
        return check_graph(*a, **k)
    monkeypatch.setattr(g, "check_mesh", counting_mesh)
    monkeypatch.setattr(g, "_check_graph", counting_graph)
    V, F = icosphere(2)
    d = dijkstra(V, F, [0, 7])
    assert calls == {"mesh": 1, "graph": 0}
    np.testing.assert_allclose(d, scipy_dijkstra(geodesic_graph(V, F).graph, indices=[0, 7], min_only=True),
                               atol=1e-12)
    with pytest.raises(ValueError, match="out of range"):
        dijkstra(V, F, len(V))
    with pytest.raises(ValueError, match="not referenced"):
        dijkstra(np.vstack([V, [[2.0, 0, 0]]]), F, len(V))
