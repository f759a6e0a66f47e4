r"""Graph-based geodesic distances (course notes §15.2).

The distance on the surface is approximated by shortest paths in a graph whose
nodes lie on the mesh and whose arcs are straight segments on the surface,
weighted by their length (§15.2.6–15.2.7):

``"edges"``
    the mesh vertices and edges (cheap, inaccurate: paths zig-zag along edges);
``"dual"``
    the face centroids and the face adjacencies (dual edges);
``"primal_dual"``
    the mesh edges plus, for every interior edge :math:`(u, w)` with opposite
    vertices :math:`a, b`, the arc :math:`a b` through the two triangles
    unfolded into a plane (kept only where the unfolded segment crosses the
    edge, i.e. where it is a path on the surface);
``"steiner"``
    ``k`` Steiner points per edge; inside every triangle all pairs of its
    boundary nodes that do not lie on a common edge are joined (mutually
    visible), and consecutive nodes along each edge.

Three shortest-path algorithms work on any of these graphs: Bellman–Ford-like
relaxation sweeps (§15.2.3), Dijkstra's algorithm (§15.2.4) with a binary
heap or a vectorised frontier, and the SLF-LLL label-correcting heuristic
(§15.2.5).  Sources are vertex indices or :class:`~geomlab.meshpoint.MeshPoint`
objects; a mesh point is joined to every node of its face(s) by straight
segments.  Unreachable nodes get ``inf`` (never NaN).
"""
from __future__ import annotations

import heapq
import numbers
from collections import deque
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from .._validate import as_choice, as_field, as_indices, as_nonnegative_int, check_mesh
from ..meshpoint import as_mesh_points
from ._support import edge_incidence, face_pairs

__all__ = [
    "GRAPH_KINDS", "GeodesicGraph", "geodesic_graph", "graph_sources",
    "graph_relaxation", "dijkstra_graph", "slf_lll_graph", "shortest_path",
    "dijkstra", "slf_lll", "relaxation",
]

GRAPH_KINDS = ("edges", "dual", "primal_dual", "steiner")


@dataclass(frozen=True, eq=False)
class GeodesicGraph:
    """A graph embedded in a mesh for graph-based geodesics.

    Attributes
    ----------
    kind : str
        One of :data:`GRAPH_KINDS`.
    graph : (N, N) scipy.sparse.csr_matrix
        ``graph[i, j]`` is the length of the arc ``i -> j`` (symmetric except
        for the ``"dual"`` kind's vertex sinks).
    positions : (N, 3) ndarray of float
        3D position of every node.
    vertex_nodes : (n,) ndarray of int64
        Node of every mesh vertex: distances per vertex are ``dist[vertex_nodes]``.
    face_nodes : (m, K) ndarray of int64
        The nodes lying on each face (a mesh point source in that face is
        joined to them).
    V, F : the mesh.

    Notes
    -----
    ``"dual"`` graphs have the ``m`` face centroids as nodes ``0..m-1`` and the
    ``n`` vertices as *sink* nodes ``m..m+n-1``: arcs go from each centroid
    to the three corners of its face (length ``|c_f - v|``) but never out of a
    vertex node, so a vertex's distance is
    :math:`\\min_{f \\ni v} d(c_f) + \\|c_f - v\\|` and paths never shortcut
    through vertices.
    """

    kind: str
    graph: sp.csr_matrix
    positions: np.ndarray
    vertex_nodes: np.ndarray
    face_nodes: np.ndarray
    V: np.ndarray
    F: np.ndarray

    @property
    def n_nodes(self) -> int:
        """Number of nodes N."""
        return self.graph.shape[0]

    @property
    def n_arcs(self) -> int:
        """Number of (directed) arcs."""
        return self.graph.nnz


def _edge_csr(V, F):
    """The edge graph's CSR matrix ``|V[i] - V[j]|`` (symmetric, sorted rows, no duplicates).

    With numba: :func:`_edge_csr_kernel` (bucket the half-edges by vertex, sort and deduplicate
    each row).  Without: one sort of the keys ``i * n + j`` of the half-edges taken both ways,
    which are then the arcs in CSR (row-major) order.  The same matrix either way, bit for bit
    (``|V[i] - V[j]|`` summed in the same order; it is also ``|V[j] - V[i]|``).
    """
    n = V.shape[0]
    if _numba_available():
        indptr = np.empty(n + 1, dtype=np.int64)
        nbr = np.empty(6 * F.shape[0], dtype=np.int64)
        w = np.empty(6 * F.shape[0])
        nnz = _compiled(_edge_csr_kernel)(V, F, indptr, nbr, w)
        return sp.csr_matrix((w[:nnz], nbr[:nnz], indptr), shape=(n, n))
    a, b = F.ravel(), F[:, [1, 2, 0]].ravel()
    key = np.sort(np.concatenate([a * n + b, b * n + a]))
    key = key[np.concatenate([[True], key[1:] != key[:-1]])]      # np.unique, 10x faster (numpy 2.4)
    i = key // n
    j = key - i * n
    w = np.linalg.norm(V[i] - V[j], axis=1)
    indptr = np.searchsorted(i, np.arange(n + 1))
    return sp.csr_matrix((w, j, indptr), shape=(n, n))


def _edge_csr_kernel(V, F, indptr, nbr, w):
    """Edge graph CSR in place (``indptr`` (n+1,), ``nbr``/``w`` (6m,)); returns the number of arcs.

    Plain Python for numba: the two half-edges of every face side go to the buckets of their
    ends, each bucket is sorted (insertion sort; ``np.sort`` for a long one) and its repeats
    dropped, the rows are packed to the front and ``w = sqrt(dx*dx + dy*dy + dz*dz)``.
    """
    n, m = V.shape[0], F.shape[0]
    start = np.zeros(n + 1, dtype=np.int64)
    for f in range(m):
        for k in range(3):
            start[F[f, k] + 1] += 2                   # each corner ends two sides of its face
    for v in range(n):
        start[v + 1] += start[v]
    fill = start[:n].copy()
    for f in range(m):
        for k in range(3):
            a, b = F[f, k], F[f, (k + 1) % 3]
            nbr[fill[a]] = b
            fill[a] += 1
            nbr[fill[b]] = a
            fill[b] += 1
    out = 0
    for v in range(n):
        lo, hi = start[v], start[v + 1]
        if hi - lo > 32:
            nbr[lo:hi] = np.sort(nbr[lo:hi])
        else:
            for t in range(lo + 1, hi):
                x = nbr[t]
                u = t - 1
                while u >= lo and nbr[u] > x:
                    nbr[u + 1] = nbr[u]
                    u -= 1
                nbr[u + 1] = x
        indptr[v] = out
        for t in range(lo, hi):
            x = nbr[t]
            if out == indptr[v] or nbr[out - 1] != x:
                nbr[out] = x
                dx, dy, dz = V[v, 0] - V[x, 0], V[v, 1] - V[x, 1], V[v, 2] - V[x, 2]
                w[out] = np.sqrt(dx * dx + dy * dy + dz * dz)
                out += 1
    indptr[n] = out
    return out


def _csr(i, j, w, N, *, symmetric=True):
    if symmetric:
        i, j, w = np.concatenate([i, j]), np.concatenate([j, i]), np.concatenate([w, w])
    key = i.astype(np.int64) * N + j
    order = np.argsort(key, kind="stable")                  # drop duplicate arcs (keep the first)
    key = key[order]
    new = np.concatenate([[True], key[1:] != key[:-1]])
    key, first = key[new], order[new]
    return sp.csr_matrix((w[first], (key // N, key % N)), shape=(N, N))


def _steiner_local_pairs(k):
    """Local node pattern of a face with k Steiner points per edge.

    Local nodes: 0, 1, 2 the corners; ``3 + 3*... `` no: ``3 + i*k + j`` is the
    j-th Steiner point of the edge opposite corner i, counted from corner i+1
    to corner i+2.  Returns allowed pairs (a, b) (a < b).
    """
    K = 3 + 3 * k
    edge_of, param = [], []                     # per node: set of edges and parameter on each
    for c in range(3):
        edge_of.append({(c + 2) % 3: 0.0, (c + 1) % 3: 1.0})   # corner c starts edge c+2, ends edge c+1
        param.append(None)
    for i in range(3):
        for j in range(k):
            edge_of.append({i: (j + 1) / (k + 1)})
    pa, pb = [], []
    for a in range(K):
        for b in range(a + 1, K):
            common = set(edge_of[a]) & set(edge_of[b])
            if not common:
                pa.append(a), pb.append(b)
                continue
            e = common.pop()
            if abs(edge_of[a][e] - edge_of[b][e]) < 1.0 / (k + 1) + 1e-12:   # consecutive on the edge
                pa.append(a), pb.append(b)
    return np.array(pa), np.array(pb)


def geodesic_graph(V, F, kind: str = "edges", *, steiner_points: int = 2) -> GeodesicGraph:
    r"""Build the graph of §15.2.7 on a mesh.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Any triangle mesh (boundary, pinched vertices and edges with three
        or more faces allowed: every arc lies in one face, or joins two faces
        sharing an edge, for every such pair).
    kind : {"edges", "dual", "primal_dual", "steiner"}
    steiner_points : int, keyword-only
        Points per edge for ``kind="steiner"`` (0 gives the edge graph).

    Returns
    -------
    GeodesicGraph
        ``graph`` (N, N) CSR arc lengths, ``positions`` (N, 3),
        ``vertex_nodes`` (n,), ``face_nodes`` (m, K).

    Raises
    ------
    ValueError
        Invalid mesh, unknown kind, negative ``steiner_points``.

    Notes
    -----
    Node counts: edges :math:`n`; dual :math:`m + n` (centroids + vertex
    sinks); primal-dual :math:`n`; Steiner :math:`n + k\,e`.  Arc weights are
    Euclidean lengths of segments inside one face, except the primal-dual
    arcs :math:`ab` whose length is measured in the unfolding of the two
    triangles of the edge, :math:`\|a' - b'\|`.

    References
    ----------
    M. Lanthier, A. Maheshwari, J.-R. Sack, "Approximating shortest paths on
    weighted polyhedral surfaces", Algorithmica 30 (2001) (Steiner points);
    course notes §15.2.7.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(1)
    >>> G = geodesic_graph(V, F, "steiner", steiner_points=2)
    >>> G.n_nodes == len(V) + 2 * (len(F) * 3 // 2)
    True
    """
    V, F = check_mesh(V, F)
    as_choice(kind, GRAPH_KINDS, name="kind")
    k = as_nonnegative_int(steiner_points, name="steiner_points", maximum=64)
    n, m = V.shape[0], F.shape[0]
    if kind == "edges" or (kind == "steiner" and k == 0):
        return GeodesicGraph(kind, _edge_csr(V, F), V, np.arange(n), F.copy(), V, F)
    E, fe, count, efaces, estart = edge_incidence(F, n)
    if kind == "dual":
        C = V[F].mean(axis=1)
        _, f, g = face_pairs(count, efaces, estart)
        fi = np.repeat(np.arange(m), 3)
        vi = m + F.ravel()
        N = m + n
        i = np.concatenate([f, g, fi])
        j = np.concatenate([g, f, vi])
        w = np.concatenate([np.linalg.norm(C[f] - C[g], axis=1)] * 2
                           + [np.linalg.norm(C[fi] - V[F.ravel()], axis=1)])
        G = _csr(i, j, w, N, symmetric=False)
        fn = np.column_stack([np.arange(m), m + F])
        return GeodesicGraph(kind, G, np.vstack([C, V]), m + np.arange(n), fn, V, F)
    if kind == "primal_dual":
        w = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
        inner, f, g = face_pairs(count, efaces, estart)
        u, x = E[inner, 0], E[inner, 1]
        a = F[f][(F[f] != u[:, None]) & (F[f] != x[:, None])]
        b = F[g][(F[g] != u[:, None]) & (F[g] != x[:, None])]
        e = V[x] - V[u]
        L = np.linalg.norm(e, axis=1)
        eh = np.divide(e, L[:, None], out=np.zeros_like(e), where=L[:, None] > 0)   # zero-length edge: no arc
        xa, xb = np.einsum("ij,ij->i", V[a] - V[u], eh), np.einsum("ij,ij->i", V[b] - V[u], eh)
        ya = np.linalg.norm(np.cross(V[a] - V[u], eh), axis=1)
        yb = np.linalg.norm(np.cross(V[b] - V[u], eh), axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            xs = xa + (xb - xa) * ya / (ya + yb)              # where a'b' crosses the edge line
        ok = (ya + yb > 0) & (xs > 0) & (xs < L)
        wd = np.hypot(xa - xb, ya + yb)
        i = np.concatenate([E[:, 0], a[ok]])
        j = np.concatenate([E[:, 1], b[ok]])
        G = _csr(i, j, np.concatenate([w, wd[ok]]), n)
        return GeodesicGraph(kind, G, V, np.arange(n), F.copy(), V, F)
    # steiner
    ne = E.shape[0]
    t = np.arange(1, k + 1) / (k + 1)
    S = V[E[:, 0], None, :] + t[None, :, None] * (V[E[:, 1]] - V[E[:, 0]])[:, None, :]
    pos = np.vstack([V, S.reshape(-1, 3)])
    N = n + ne * k
    # per face, local Steiner node j of edge i runs from corner i+1 to corner i+2
    start = F[:, [1, 2, 0]]
    forward = E[fe, 0] == start                              # (m, 3) edge stored in that direction?
    jj = np.arange(k)
    local = np.where(forward[:, :, None], jj[None, None, :], k - 1 - jj[None, None, :])
    steiner_nodes = n + fe[:, :, None] * k + local           # (m, 3, k)
    fn = np.column_stack([F, steiner_nodes.reshape(m, 3 * k)])
    pa, pb = _steiner_local_pairs(k)
    i, j = fn[:, pa].ravel(), fn[:, pb].ravel()
    w = np.linalg.norm(pos[i] - pos[j], axis=1)
    return GeodesicGraph(kind, _csr(i, j, w, N), pos, np.arange(n), fn, V, F)


def _as_graph(V, F, graph, steiner_points):
    """``(GeodesicGraph, its checked CSR matrix)``: built here (valid by construction) or passed in (checked)."""
    if isinstance(graph, GeodesicGraph):
        V, F = check_mesh(V, F)
        if graph.V.shape != V.shape or graph.F.shape != F.shape:
            raise ValueError("graph: was built on a different mesh; expected a GeodesicGraph of (V, F)")
        return graph, _check_matrix(graph.graph)
    G = geodesic_graph(V, F, graph, steiner_points=steiner_points)
    return G, G.graph


def graph_sources(G: GeodesicGraph, sources):
    """Initial nodes and distances for sources on the mesh.

    Parameters
    ----------
    G : GeodesicGraph
    sources : int, MeshPoint or sequence of them

    Returns
    -------
    nodes : (s,) ndarray of int64
    dists : (s,) ndarray of float
        Euclidean distance from the source point to each node of the face(s)
        containing it (all faces around a vertex, both faces of an edge point).

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(1)
    >>> nodes, d = graph_sources(geodesic_graph(V, F), 0)
    >>> float(d[nodes == 0][0]), len(nodes)      # the vertex itself and its 5 neighbours
    (0.0, 6)
    """
    if not isinstance(G, GeodesicGraph):
        raise TypeError(f"G: expected a GeodesicGraph (from geodesic_graph), got {type(G).__name__}")
    V, F = G.V, G.F                                 # checked when G was built
    vertices = _vertex_sources(sources, V.shape[0])
    if vertices is None:
        faces, bary = as_mesh_points(sources, V, F)
    else:                                           # plain vertex indices: no mesh points needed
        faces, bary = np.full(vertices.size, -1), np.zeros((vertices.size, 3))
    nodes, dists = [], []
    for k, (f, b) in enumerate(zip(faces, bary)):
        if f < 0:
            v = vertices[k]
            p = V[v]
            fs = np.flatnonzero(np.any(F == v, axis=1))
            if fs.size == 0:
                raise ValueError(f"sources: vertex {v} is not referenced by any face")
            nd = np.unique(G.face_nodes[fs].ravel())
            nodes.append(nd)
            dists.append(np.linalg.norm(G.positions[nd] - p, axis=1))
            continue
        p = b @ V[F[f]]
        support = np.flatnonzero(b > 1e-12)
        if support.size == 1:                       # a vertex: every incident face
            fs = np.flatnonzero(np.any(F == F[f, support[0]], axis=1))
        elif support.size == 2:                     # an edge: both faces
            u, w = F[f, support]
            fs = np.flatnonzero(np.sum((F == u) | (F == w), axis=1) == 2)
        else:
            fs = np.array([f])
        nd = np.unique(G.face_nodes[fs].ravel())
        nodes.append(nd)
        dists.append(np.linalg.norm(G.positions[nd] - p, axis=1))
    return np.concatenate(nodes), np.concatenate(dists)


def _vertex_sources(sources, n):
    """``sources`` as checked vertex indices (k,) if it is an int or a sequence/array of ints, else None."""
    def is_int(x):
        return isinstance(x, (numbers.Integral, np.integer)) and not isinstance(x, (bool, np.bool_))
    if is_int(sources):
        sources = [sources]
    elif isinstance(sources, np.ndarray) and sources.dtype.kind in "iu" and sources.size:
        sources = sources.ravel()
    elif not (isinstance(sources, (list, tuple)) and sources and all(is_int(s) for s in sources)):
        return None
    try:
        idx = np.asarray(sources, dtype=np.int64)
    except OverflowError:
        return None                                  # as_mesh_points words the refusal
    return as_indices(idx, n, name="sources")


def _check_matrix(G):
    """A square sparse matrix of finite non-negative arc lengths, as CSR float64."""
    if not sp.issparse(G) or G.ndim != 2 or G.shape[0] != G.shape[1]:
        raise ValueError(f"G: expected a square scipy.sparse matrix of arc lengths, got {type(G).__name__}")
    G = sp.csr_matrix(G, dtype=np.float64)
    if G.nnz and (not np.all(np.isfinite(G.data)) or G.data.min() < 0):
        raise ValueError("G: arc lengths must be finite and non-negative")
    return G


def _check_graph(G, source_nodes, source_dists):
    """The checks of the public ``*_graph`` searches: ``(CSR float64, sources (s,) int64, dists (s,))``."""
    G = _check_matrix(G.graph if isinstance(G, GeodesicGraph) else G)
    N = G.shape[0]
    src = as_indices(source_nodes, N, name="source_nodes")
    if source_dists is None:
        sd = np.zeros(src.size)
    else:
        sd = as_field(np.atleast_1d(source_dists), src.size, name="source_dists")
        if sd.min() < 0:
            raise ValueError("source_dists: must be non-negative")
    return G, src, sd


def _init(N, src, sd):
    d = np.full(N, np.inf)
    np.minimum.at(d, src, sd)
    return d


class _Arcs:
    """Out-arcs of node batches: a padded (ELL) neighbour table when degrees are even, else CSR."""

    def __init__(self, G):
        N = G.shape[0]
        self.N = N
        deg = np.diff(G.indptr)
        D = int(deg.max()) if N and G.nnz else 0
        rows = np.repeat(np.arange(N), deg)
        self.ell = D > 0 and D * N <= 3 * G.nnz + N
        if self.ell:                    # padding points to a dummy node N with label -inf
            pos = np.arange(G.nnz) - G.indptr[rows]
            self.adj = np.full((N, D), N, dtype=np.intp)
            self.adj[rows, pos] = G.indices
            self.W = np.zeros((N, D))
            self.W[rows, pos] = G.data
        else:
            self.indptr = G.indptr.astype(np.intp)
            self.indices, self.data, self.rows = G.indices.astype(np.intp), G.data, rows

    def relax(self, S, d, pred):
        """Relax all out-arcs of the nodes S; returns the nodes whose label decreased (with repeats)."""
        if self.ell:
            tgt = self.adj[S]
            cand = d[S][:, None] + self.W[S]
            ok = cand < d[tgt]
            tgt, cand = tgt[ok], cand[ok]
            srcs = S.repeat(ok.shape[1])[ok.ravel()]
        else:
            starts = self.indptr[S]
            cnt = self.indptr[S + 1] - starts
            arcs = np.repeat(starts - np.cumsum(cnt) + cnt, cnt) + np.arange(int(cnt.sum()))
            tgt = self.indices[arcs]
            srcs = self.rows[arcs]
            cand = d[srcs] + self.data[arcs]
            ok = cand < d[tgt]
            tgt, cand, srcs = tgt[ok], cand[ok], srcs[ok]
        if tgt.size:
            np.minimum.at(d, tgt, cand)
            win = cand == d[tgt]
            pred[tgt[win]] = srcs[win]
        return tgt


def _enqueue(queue, flag, tgt):
    """Append the (deduplicated) nodes of tgt not yet flagged to the queue."""
    new = tgt[~flag[tgt]]
    if new.size == 0:
        return queue
    new = np.sort(new)
    new = new[np.concatenate([[True], new[1:] != new[:-1]])]
    flag[new] = True
    return np.concatenate([queue, new])


def graph_relaxation(G, source_nodes, source_dists=None, *, max_sweeps: int | None = None,
                     return_predecessors: bool = False):
    r"""Shortest-path distances by repeated relaxation of all arcs (§15.2.3).

    Parameters
    ----------
    G : (N, N) scipy.sparse matrix or GeodesicGraph
        Non-negative arc lengths, ``G[u, v]`` for the arc ``u -> v``.
    source_nodes : int or (s,) array_like of int
    source_dists : (s,) array_like of float, optional
        Initial distances of the sources (default 0).
    max_sweeps : int, keyword-only, optional
        Bound on the number of sweeps (default ``N``; Bellman–Ford needs at
        most ``N - 1``).
    return_predecessors : bool, keyword-only

    Returns
    -------
    dist : (N,) ndarray of float
        ``inf`` for unreachable nodes.
    pred : (N,) ndarray of int64, if ``return_predecessors``
        Predecessor on a shortest path, ``-1`` at sources and unreachable nodes.

    Raises
    ------
    ValueError
        If the distances have not converged after ``max_sweeps`` sweeps (the
        message names ``max_sweeps``), or on invalid ``G`` / sources.

    Notes
    -----
    One sweep relaxes every arc at once (a Jacobi sweep):
    :math:`d[v] \leftarrow \min(d[v], \min_{(u,v)} d[u] + w(u, v))`.  After
    sweep :math:`k` every node whose shortest path has :math:`\le k` arcs is
    exact; the iteration stops when a sweep changes nothing.

    References
    ----------
    T. H. Cormen et al., *Introduction to Algorithms*, §24.1 (Bellman–Ford).

    Examples
    --------
    >>> import scipy.sparse as sp
    >>> G = sp.csr_matrix(([1., 1, 3], ([0, 1, 0], [1, 2, 2])), shape=(3, 3))
    >>> graph_relaxation(G, 0).tolist()
    [0.0, 1.0, 2.0]
    """
    G, src, sd = _check_graph(G, source_nodes, source_dists)
    d, pred = _relaxation(G, src, sd, max_sweeps, return_predecessors)
    return (d, pred) if return_predecessors else d


def _relaxation(G, src, sd, max_sweeps, want_pred):
    """:func:`graph_relaxation` on checked input: ``(dist, pred or None)``."""
    N = G.shape[0]
    max_sweeps = N if max_sweeps is None else as_nonnegative_int(max_sweeps, name="max_sweeps", minimum=1)
    d0 = _init(N, src, sd)
    d = d0.copy()
    rows = np.repeat(np.arange(N), np.diff(G.indptr))
    cols, w = G.indices, G.data
    for _ in range(max_sweeps):
        new = d.copy()
        np.minimum.at(new, cols, d[rows] + w)
        if np.array_equal(new, d):
            break
        d = new
    else:
        raise ValueError(f"max_sweeps: the distances have not converged after {max_sweeps} sweeps; "
                         f"expected a larger bound (N - 1 = {N - 1} sweeps always suffice)")
    if not want_pred:
        return d, None
    pred = np.full(N, -1, dtype=np.int64)
    tight = (d[rows] + w == d[cols]) & (d[cols] < d0[cols])
    pred[cols[tight]] = rows[tight]
    return d, pred


def _dijkstra_heap(G, src, sd):
    """Textbook Dijkstra with a binary heap (heapq) and lazy deletion."""
    N = G.shape[0]
    d0 = _init(N, src, sd)
    dist = d0.tolist()
    pred = [-1] * N
    indptr, indices, data = G.indptr.tolist(), G.indices.tolist(), G.data.tolist()
    done = [False] * N
    heap = [(dist[s], s) for s in set(src.tolist())]
    heapq.heapify(heap)
    pop, push = heapq.heappop, heapq.heappush
    while heap:
        du, u = pop(heap)
        if done[u]:
            continue
        done[u] = True
        for a in range(indptr[u], indptr[u + 1]):
            v = indices[a]
            nd = du + data[a]
            if nd < dist[v]:
                dist[v] = nd
                pred[v] = u
                push(heap, (nd, v))
    return np.array(dist), np.array(pred, dtype=np.int64)


def _dijkstra_frontier(G, src, sd):
    """Dijkstra settling many nodes per step (Crauser et al.'s IN/OUT criteria), vectorised."""
    N = G.shape[0]
    arcs = _Arcs(G)
    d = np.append(_init(N, src, sd), -np.inf)          # d[N]: the padding dummy
    pred = np.full(N + 1, -1, dtype=np.int64)
    min_out = np.full(N, np.inf)
    has = np.diff(G.indptr) > 0
    if G.nnz:
        min_out[has] = np.minimum.reduceat(G.data, G.indptr[:-1][has])
    Gc = G.tocsc()
    min_in = np.full(N, np.inf)
    has = np.diff(Gc.indptr) > 0
    if Gc.nnz:
        min_in[has] = np.minimum.reduceat(Gc.data, Gc.indptr[:-1][has])
    in_front = np.zeros(N + 1, dtype=bool)
    in_front[N] = True
    front = np.unique(src)
    in_front[front] = True
    for _ in range(N + 1):
        if front.size == 0:
            break
        df = d[front]
        sel = (df <= (df + min_out[front]).min()) | (df - min_in[front] <= df.min())
        S = front[sel]
        front = front[~sel]
        # settled labels are final: a later candidate d[u] + w is never smaller
        front = _enqueue(front, in_front, arcs.relax(S, d, pred))
        in_front[S] = False
    return d[:N], pred[:N]


def _dijkstra_kernel(indptr, indices, data, d, pred):
    """Dijkstra with an array binary heap (lazy deletion) on CSR arrays, in place on ``d``/``pred``.

    Plain Python written for numba (``method="compiled"``): the heap holds
    (key, node) pairs in the arrays ``hk``, ``hv`` with ``hk[0]`` the smallest key.
    """
    N = d.shape[0]
    done = np.zeros(N, dtype=np.bool_)
    cap = indices.shape[0] + N + 1
    hk = np.empty(cap, dtype=np.float64)
    hv = np.empty(cap, dtype=np.int64)
    n = 0
    for s in range(N):                       # sources: labels already set (heap order holds: one sift-up each)
        if d[s] < np.inf:
            i = n
            while i > 0 and hk[(i - 1) >> 1] > d[s]:
                hk[i], hv[i] = hk[(i - 1) >> 1], hv[(i - 1) >> 1]
                i = (i - 1) >> 1
            hk[i], hv[i] = d[s], s
            n += 1
    while n > 0:
        du, u = hk[0], hv[0]
        n -= 1                               # pop: sift the last element down from the root
        key, val = hk[n], hv[n]
        i = 0
        while 2 * i + 1 < n:
            c = 2 * i + 1
            if c + 1 < n and hk[c + 1] < hk[c]:
                c += 1
            if hk[c] >= key:
                break
            hk[i], hv[i] = hk[c], hv[c]
            i = c
        hk[i], hv[i] = key, val
        if done[u]:
            continue                         # a stale entry (lazy deletion)
        done[u] = True
        for a in range(indptr[u], indptr[u + 1]):
            v = indices[a]
            nd = du + data[a]
            if nd < d[v]:
                d[v] = nd
                pred[v] = u
                i = n                        # push (nd, v): sift up
                while i > 0 and hk[(i - 1) >> 1] > nd:
                    hk[i], hv[i] = hk[(i - 1) >> 1], hv[(i - 1) >> 1]
                    i = (i - 1) >> 1
                hk[i], hv[i] = nd, v
                n += 1


def _slf_lll_kernel(indptr, indices, data, d, pred, budget):
    """SLF-LLL with a circular-buffer deque, in place; False if the budget is exceeded."""
    N = d.shape[0]
    cap = N + 1
    buf = np.empty(cap, dtype=np.int64)
    inq = np.zeros(N, dtype=np.bool_)
    head, size, total = 0, 0, 0.0
    for s in range(N):                           # the sources (initial order is irrelevant)
        if d[s] < np.inf:
            buf[size] = s
            size += 1
            inq[s] = True
            total += d[s]
    steps = 0
    while size > 0:
        steps += 1
        if steps > budget:
            return False
        mean = total / size
        for _ in range(size):                        # LLL: large labels to the back
            f = buf[head]
            if d[f] <= mean:
                break
            head = (head + 1) % cap
            buf[(head + size - 1) % cap] = f
        u = buf[head]
        head = (head + 1) % cap
        size -= 1
        inq[u] = False
        du = d[u]
        total -= du
        for a in range(indptr[u], indptr[u + 1]):
            v = indices[a]
            nd = du + data[a]
            if nd < d[v]:
                if inq[v]:
                    total += nd - d[v]
                    d[v] = nd
                else:
                    d[v] = nd
                    inq[v] = True
                    total += nd
                    if size > 0 and nd < d[buf[head]]:     # SLF: small labels to the front
                        head = head - 1 if head > 0 else cap - 1
                        buf[head] = v
                    else:
                        buf[(head + size) % cap] = v
                    size += 1
                pred[v] = u
        if size == 0:
            total = 0.0
    return True


# bound at module level so that a test can monkeypatch this module's view of it
from ..accel import compiled as _compiled, numba_available as _numba_available  # noqa: E402


def _run_kernel(kernel, G, src, sd, *extra):
    N = G.shape[0]
    d = _init(N, src, sd)
    pred = np.full(N, -1, dtype=np.int64)
    ok = _compiled(kernel)(G.indptr, G.indices, G.data, d, pred, *extra)
    if ok is False:
        raise RuntimeError("slf_lll: iteration budget exceeded")
    return d, pred


#: ``method="auto"`` without numba: the pure-Python kernel (``pure[0]``) below this many nodes,
#: the vectorised one (``pure[1]``) from here on.
VECTORISED_MIN_NODES = 3000


def _pick_method(method, pure, N=None):
    """Resolve ``method``: 'auto' -> 'compiled' whenever numba is installed (every size: the kernels are
    cached on disk), else ``pure[0]`` below VECTORISED_MIN_NODES nodes and ``pure[1]`` from there on."""
    as_choice(method, ("auto", "compiled") + pure, name="method")
    if method == "compiled" and not _numba_available():
        raise ValueError(f"method: 'compiled' needs numba (not installed); expected one of {pure}")
    if method == "auto":
        if _numba_available():
            return "compiled"
        method = pure[0] if N is not None and N < VECTORISED_MIN_NODES else pure[1]
    return method


def dijkstra_graph(G, source_nodes, source_dists=None, *, return_predecessors: bool = False,
                   method: str = "auto"):
    r"""Dijkstra's algorithm on a graph with non-negative arc lengths (§15.2.4).

    Parameters
    ----------
    G : (N, N) scipy.sparse matrix or GeodesicGraph
    source_nodes : int or (s,) array_like of int
    source_dists : (s,) array_like of float, optional
        Initial distances of the sources (default 0): multi-source distance
        :math:`\min_s (d_s + \delta(s, v))`.
    return_predecessors : bool, keyword-only
    method : {"auto", "heap", "frontier", "compiled"}, keyword-only
        ``"heap"``: the textbook algorithm with a binary heap (:mod:`heapq`,
        lazy deletion) in pure Python.  ``"compiled"``: the same algorithm
        (``_dijkstra_kernel``) compiled with numba (optional dependency).  ``"frontier"``: the same algorithm settling, at each
        step, every queued node that provably has its final label (Crauser et
        al.'s OUT criterion :math:`d[v] \le \min_{u \in Q} d[u] + w^{out}_{\min}(u)`
        and IN criterion :math:`d[v] - w^{in}_{\min}(v) \le \min_{u\in Q} d[u]`),
        with numpy over the whole batch.  ``"auto"``: compiled whenever numba is
        installed (at every size: the kernel is cached on disk, ``python -m
        geomlab.warmup``), else heap below 3000 nodes and frontier above.  All give
        the same distances.

    Returns
    -------
    dist : (N,) ndarray of float
        ``inf`` for unreachable nodes.
    pred : (N,) ndarray of int64, if ``return_predecessors``
        ``pred[v]`` the node before ``v`` on a shortest path; ``-1`` at
        sources and unreachable nodes.  See :func:`shortest_path`.

    Notes
    -----
    Nodes are *settled* in order of increasing distance; when ``u`` is settled
    :math:`d[u] = \delta(s, u)` and its out-arcs are relaxed,
    :math:`d[v] \leftarrow \min(d[v], d[u] + w(u, v))`, :math:`\pi[v] \leftarrow u`.
    :math:`O((N + A)\log N)` with a binary heap.

    References
    ----------
    E. W. Dijkstra, "A note on two problems in connexion with graphs",
    Numerische Mathematik 1 (1959).  A. Crauser, K. Mehlhorn, U. Meyer,
    P. Sanders, "A parallelization of Dijkstra's shortest path algorithm",
    MFCS 1998.

    Examples
    --------
    >>> import scipy.sparse as sp
    >>> G = sp.csr_matrix(([1., 1, 3], ([0, 1, 0], [1, 2, 2])), shape=(3, 3))
    >>> d, pred = dijkstra_graph(G, 0, return_predecessors=True)
    >>> d.tolist(), shortest_path(pred, 2).tolist()
    ([0.0, 1.0, 2.0], [0, 1, 2])
    """
    G, src, sd = _check_graph(G, source_nodes, source_dists)
    d, pred = _dijkstra(G, src, sd, method)
    return (d, pred) if return_predecessors else d


def _dijkstra(G, src, sd, method):
    """:func:`dijkstra_graph` on checked input (CSR float64, sources, their distances): ``(dist, pred)``."""
    method = _pick_method(method, ("heap", "frontier"), G.shape[0])
    if method == "compiled":
        return _run_kernel(_dijkstra_kernel, G, src, sd)
    return (_dijkstra_heap if method == "heap" else _dijkstra_frontier)(G, src, sd)


def _slf_lll_deque(G, src, sd):
    """Bertsekas' SLF-LLL label-correcting method with a double-ended queue."""
    N = G.shape[0]
    dist = _init(N, src, sd).tolist()
    pred = [-1] * N
    indptr, indices, data = G.indptr.tolist(), G.indices.tolist(), G.data.tolist()
    Q = deque(sorted(set(src.tolist()), key=lambda s: dist[s]))
    inq = [False] * N
    for s in Q:
        inq[s] = True
    total = sum(dist[s] for s in Q)
    budget = 50 * (N + len(data)) + 100                 # never a hang
    while Q:
        budget -= 1
        if budget < 0:
            raise RuntimeError("slf_lll: iteration budget exceeded")
        # LLL: move large labels from the front to the back
        mean = total / len(Q)
        for _ in range(len(Q)):
            if dist[Q[0]] <= mean:
                break
            Q.rotate(-1)
        u = Q.popleft()
        inq[u] = False
        du = dist[u]
        total -= du
        for a in range(indptr[u], indptr[u + 1]):
            v = indices[a]
            nd = du + data[a]
            if nd < dist[v]:
                if inq[v]:
                    total += nd - dist[v]
                    dist[v] = nd
                else:
                    dist[v] = nd
                    inq[v] = True
                    total += nd
                    # SLF: small labels to the front
                    if Q and nd < dist[Q[0]]:
                        Q.appendleft(v)
                    else:
                        Q.append(v)
                pred[v] = u
        if not Q:
            total = 0.0
    return np.array(dist), np.array(pred, dtype=np.int64)


def _slf_lll_batch(G, src, sd):
    """Vectorised LLL: every queued node with a label <= the queue mean is scanned at once."""
    N = G.shape[0]
    arcs = _Arcs(G)
    d = np.append(_init(N, src, sd), -np.inf)
    pred = np.full(N + 1, -1, dtype=np.int64)
    inq = np.zeros(N + 1, dtype=bool)
    inq[N] = True
    Q = np.unique(src)
    inq[Q] = True
    for _ in range(50 * N + 100):
        if Q.size == 0:
            break
        dq = d[Q]
        sel = dq <= dq.mean()
        S = Q[sel]
        Q = Q[~sel]
        inq[S] = False
        Q = _enqueue(Q, inq, arcs.relax(S, d, pred))
    else:
        raise RuntimeError("slf_lll: iteration budget exceeded")
    return d[:N], pred[:N]


def slf_lll_graph(G, source_nodes, source_dists=None, *, return_predecessors: bool = False,
                  method: str = "auto"):
    r"""Shortest paths with the SLF-LLL deque heuristic (§15.2.5).

    Parameters
    ----------
    G : (N, N) scipy.sparse matrix or GeodesicGraph
    source_nodes : int or (s,) array_like of int
    source_dists : (s,) array_like of float, optional
    return_predecessors : bool, keyword-only
    method : {"auto", "deque", "batch", "compiled"}, keyword-only
        ``"deque"``: Bertsekas' method with a :class:`collections.deque`:
        *Small Label First* — a node entering the queue goes to the front if
        its label is smaller than the front's, else to the back; *Large Label
        Last* — while the front's label exceeds the mean label in the queue it
        is moved to the back.  ``"batch"``: a vectorised variant that scans all
        queued nodes whose label is at most the queue mean at once (LLL as a
        threshold; the order inside a batch is irrelevant).  ``"compiled"``:
        the deque method on a circular buffer (``_slf_lll_kernel``) compiled
        with numba.  ``"auto"``: compiled whenever numba is installed, else
        deque below 3000 nodes and batch above.

    Returns
    -------
    dist : (N,) ndarray of float
    pred : (N,) ndarray of int64, if ``return_predecessors``

    Notes
    -----
    A label-correcting method: a node may be scanned several times, but
    every scan relaxes :math:`d[v] \leftarrow \min(d[v], d[u] + w(u,v))`, so
    at termination (empty queue) all labels equal the shortest distances,
    exactly as Dijkstra's.  Iterations are bounded (``RuntimeError`` otherwise).

    References
    ----------
    D. P. Bertsekas, "A simple and fast label correcting algorithm for
    shortest paths", Networks 23 (1993); D. P. Bertsekas, F. Guerriero,
    R. Musmanno, "Parallel asynchronous label-correcting methods for shortest
    paths", JOTA 88 (1996).

    Examples
    --------
    >>> import scipy.sparse as sp
    >>> G = sp.csr_matrix(([1., 1, 3], ([0, 1, 0], [1, 2, 2])), shape=(3, 3))
    >>> slf_lll_graph(G, 0).tolist()
    [0.0, 1.0, 2.0]
    """
    G, src, sd = _check_graph(G, source_nodes, source_dists)
    d, pred = _slf_lll(G, src, sd, method)
    return (d, pred) if return_predecessors else d


def _slf_lll(G, src, sd, method):
    """:func:`slf_lll_graph` on checked input: ``(dist, pred)``."""
    method = _pick_method(method, ("deque", "batch"), G.shape[0])
    if method == "compiled":
        return _run_kernel(_slf_lll_kernel, G, src, sd, 50 * (G.shape[0] + G.nnz) + 100)
    return (_slf_lll_deque if method == "deque" else _slf_lll_batch)(G, src, sd)


def shortest_path(pred, target) -> np.ndarray:
    """Back-track a shortest path from the predecessor array (§15.2.4).

    Parameters
    ----------
    pred : (N,) array_like of int
        Predecessors from :func:`dijkstra_graph` etc. (``-1`` at the roots).
    target : int
        The end node.

    Returns
    -------
    path : (k,) ndarray of int64
        Nodes from a source (root) to ``target``; just ``[target]`` if
        ``target`` is a source or unreachable (check its distance).

    Raises
    ------
    ValueError
        If ``target`` is out of range or ``pred`` contains a cycle.

    Examples
    --------
    >>> shortest_path([-1, 0, 1, 1], 3).tolist()
    [0, 1, 3]
    """
    pred = np.asarray(pred)
    if pred.ndim != 1 or not np.issubdtype(pred.dtype, np.integer):
        raise ValueError(f"pred: expected a 1-D integer array, got shape {pred.shape} dtype {pred.dtype}")
    from .._validate import as_index
    if pred.size and (pred.min() < -1 or pred.max() >= pred.size):
        i = int(np.flatnonzero((pred < -1) | (pred >= pred.size))[0])
        raise ValueError(f"pred: entry {i} is {int(pred[i])}; expected predecessors in [-1, {pred.size})")
    v = as_index(target, pred.size, name="target")
    path = [v]
    for _ in range(pred.size):
        v = int(pred[v])
        if v < 0:
            return np.array(path[::-1], dtype=np.int64)
        path.append(v)
    raise ValueError("pred: contains a cycle; expected a shortest-path tree")


def _vertex_distance(V, F, sources, graph, steiner_points, search, return_predecessors):
    """Validate once (mesh, graph, sources), then ``search(CSR, nodes, dists) -> (dist, pred)`` unchecked."""
    G, M = _as_graph(V, F, graph, steiner_points)
    nodes, dists = graph_sources(G, sources)
    d, pred = search(M, nodes, dists)
    return (d[G.vertex_nodes], pred) if return_predecessors else d[G.vertex_nodes]


def dijkstra(V, F, sources, *, graph="edges", steiner_points: int = 2,
             return_predecessors: bool = False, method: str = "auto"):
    r"""Approximate geodesic distance from sources by Dijkstra on a mesh graph (§15.2.4).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    sources : int, MeshPoint or sequence of them
    graph : str or GeodesicGraph, keyword-only
        A kind of :func:`geodesic_graph` or a prebuilt graph (to reuse it or to
        map predecessors to positions via ``graph.positions``).
    steiner_points : int, keyword-only
        For ``graph="steiner"``.
    return_predecessors : bool, keyword-only
    method : {"auto", "heap", "frontier", "compiled"}, keyword-only
        See :func:`dijkstra_graph`.

    Returns
    -------
    dist : (n,) ndarray of float
        Distance at every vertex (``inf`` if unreachable).  For the dual graph
        it is the distance to the vertex's sink node,
        :math:`\min_{f\ni v} d(c_f) + \|c_f - v\|`.
    pred : (N,) ndarray of int64, if ``return_predecessors``
        Predecessors over the *graph nodes* (for ``"edges"`` and
        ``"primal_dual"`` nodes are vertices); back-track with
        ``shortest_path(pred, G.vertex_nodes[v])``.

    Raises
    ------
    ValueError
        Invalid mesh, sources out of range or with bad
        barycentric coordinates, unknown graph kind.

    Notes
    -----
    The graph distance is an upper bound of the polyhedral geodesic distance
    (every graph path is a path on the surface); on the edge graph the error
    does not vanish under refinement, on Steiner graphs it decreases as
    :math:`k` grows.

    References
    ----------
    Course notes §15.2; E. W. Dijkstra (1959).

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> d = dijkstra(V, F, 0)
    >>> bool(d[0] == 0 and np.all(d >= np.linalg.norm(V - V[0], axis=1) - 1e-12))   # chords are shorter
    True
    """
    return _vertex_distance(V, F, sources, graph, steiner_points,
                            lambda M, s, d: _dijkstra(M, s, d, method), return_predecessors)


def slf_lll(V, F, sources, *, graph="edges", steiner_points: int = 2,
            return_predecessors: bool = False, method: str = "auto"):
    r"""Approximate geodesic distance by the SLF-LLL heuristic on a mesh graph (§15.2.5).

    Same parameters and results as :func:`dijkstra` (``method`` in
    ``{"auto", "deque", "batch", "compiled"}``, see :func:`slf_lll_graph`).

    References
    ----------
    D. P. Bertsekas, "A simple and fast label correcting algorithm for shortest paths", Networks 1993.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> bool(np.allclose(slf_lll(V, F, 0), dijkstra(V, F, 0)))
    True
    """
    return _vertex_distance(V, F, sources, graph, steiner_points,
                            lambda M, s, d: _slf_lll(M, s, d, method), return_predecessors)


def relaxation(V, F, sources, *, graph="edges", steiner_points: int = 2,
               return_predecessors: bool = False, max_sweeps: int | None = None):
    """Approximate geodesic distance by relaxation sweeps on a mesh graph (§15.2.3).

    Same parameters and results as :func:`dijkstra`, with ``max_sweeps`` of
    :func:`graph_relaxation`.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> bool(np.allclose(relaxation(V, F, 0), dijkstra(V, F, 0)))
    True
    """
    return _vertex_distance(V, F, sources, graph, steiner_points,
                            lambda M, s, d: _relaxation(M, s, d, max_sweeps, return_predecessors),
                            return_predecessors)
