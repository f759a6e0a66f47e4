r"""The discrete geodesic graph (DGG) of Wang, Fang, Wu, Xin & He (§15.2.7).

The last graph of §15.2.7: its nodes are the mesh vertices and its arcs a
*subset of the total graph* (one arc per pair of vertices) chosen so that

* every arc :math:`pq` is a **direct geodesic**: a straight line from ``p``
  to ``q`` in an unfolding of a strip of faces, passing through no vertex;
  its weight is that line's length (an exact local geodesic distance);
* every direct geodesic :math:`pq` of the candidate set is approximated by
  a graph path within the factor :math:`1 + \varepsilon`.

Two stages:

1. **Local propagation** (from every vertex ``p``): a window propagation
   that keeps only *direct* windows -- cones of straight lines from ``p``
   through a strip of unfolded faces.  A window is split at the vertex
   opposite its edge and never restarted from a vertex, so lines stop at
   saddle vertices (no pseudo-sources, unlike MMP §15.3.4); every vertex a
   window reaches is a candidate neighbour of ``p``, at the distance
   :math:`|C|` of its unfolded position.  The paper stops the propagation
   at a radius of order :math:`h/\varepsilon` (``radius="adaptive"``,
   see :class:`DiscreteGeodesicGraph`).
2. **Pruning**: a candidate arc :math:`pq` of length :math:`w` is dropped if
   the graph already holds a path from ``p`` to ``q`` of length
   :math:`\le (1+\varepsilon)\,w`.

Distances from sources are then Dijkstra distances on this graph
(:func:`geomlab.geodesics.graphs.dijkstra_graph`).

The two loops (window propagation, incremental Dijkstra) are plain Python
written for numba: with numba installed they are compiled (``method="auto"``),
without it the same code runs in pure Python (small meshes only).
"""
from __future__ import annotations

import heapq
import math

import numpy as np
import scipy.sparse as sp

from .._validate import as_choice, as_nonnegative_int, as_positive
from ._support import prepare_mesh
from .graphs import GeodesicGraph, dijkstra_graph, graph_sources

__all__ = ["DiscreteGeodesicGraph", "dgg_distance"]

_TOL = 1e-12


# ---------------------------------------------------------------------------------------------
# kernels (plain Python, numba-compilable)

def _seg_dist(ax, ay, bx, by):
    """Distance from the origin to the segment [A, B]."""
    dx, dy = bx - ax, by - ay
    ll = dx * dx + dy * dy
    t = 0.0
    if ll > 0.0:
        t = -(ax * dx + ay * dy) / ll
        t = min(max(t, 0.0), 1.0)
    x, y = ax + t * dx, ay + t * dy
    return math.sqrt(x * x + y * y)


def _ray_param(px, py, qx, qy, rx, ry):
    """Parameter t in [0, 1] where the ray from the origin through P meets the segment Q -> R."""
    den = px * (ry - qy) - py * (rx - qx)
    if den == 0.0:
        return 0.0
    t = -(px * qy - py * qx) / den
    return min(max(t, 0.0), 1.0)


def _direct_kernel(F, nbr, L, vptr, vface, vcorner, eps, radius, adaptive, max_windows):
    """Direct geodesics from every vertex (stage 1).

    Returns ``(src, dst, w, truncated)``: candidate arcs (one per source and
    reached vertex, ``w`` the shortest direct line found) and the number of
    sources whose propagation hit ``max_windows``.
    """
    n = vptr.shape[0] - 1
    dist = np.full(n, np.inf)
    touched = np.empty(n, dtype=np.int64)
    out_s, out_d, out_w = [0], [0], [0.0]
    truncated = 0
    # window store: per window (face entered, endpoint ids u, w, positions U, W, interval t0..t1)
    wg, wu, ww = [0], [0], [0]
    wux, wuy, wwx, wwy, wt0, wt1 = [0.0], [0.0], [0.0], [0.0], [0.0], [0.0]
    for p in range(n):
        nt = 0
        dist[p] = 0.0
        touched[nt] = p
        nt += 1
        wg.clear(); wu.clear(); ww.clear()
        wux.clear(); wuy.clear(); wwx.clear(); wwy.clear(); wt0.clear(); wt1.clear()
        heap = [(0.0, -1)]
        heap.pop()
        for a in range(vptr[p], vptr[p + 1]):          # the faces around p: their opposite edges
            f, i = vface[a], vcorner[a]
            u, w = F[f, (i + 1) % 3], F[f, (i + 2) % 3]
            lu, lw, luw = L[f, (i + 2) % 3], L[f, (i + 1) % 3], L[f, i]
            if lu <= 0.0 or lw <= 0.0:
                continue
            c = (lu * lu + lw * lw - luw * luw) / (2.0 * lu * lw)
            c = min(max(c, -1.0), 1.0)
            s = math.sqrt(max(1.0 - c * c, 0.0))
            if lu < dist[u]:
                if dist[u] == np.inf:
                    touched[nt] = u
                    nt += 1
                dist[u] = lu
            if lw < dist[w]:
                if dist[w] == np.inf:
                    touched[nt] = w
                    nt += 1
                dist[w] = lw
            g = nbr[f, i]
            if g < 0 or s <= 0.0:
                continue
            wg.append(g); wu.append(u); ww.append(w)
            wux.append(lu); wuy.append(0.0); wwx.append(lw * c); wwy.append(lw * s)
            wt0.append(0.0); wt1.append(1.0)
            heapq.heappush(heap, (_seg_dist(lu, 0.0, lw * c, lw * s), len(wg) - 1))
        dmax = np.inf
        popped = 0
        while len(heap) > 0:
            D, k = heapq.heappop(heap)
            if D > radius:
                break
            g, u, w = wg[k], wu[k], ww[k]
            Ux, Uy, Wx, Wy, t0, t1 = wux[k], wuy[k], wwx[k], wwy[k], wt0[k], wt1[k]
            ex, ey = Wx - Ux, Wy - Uy
            le = math.sqrt(ex * ex + ey * ey)
            if adaptive and D > 0.5 * le:                 # the paper's stopping radius
                half = 0.5 * le
                dmax = min(dmax, half * half / (2.0 * eps * (D - half)) + half)
                if D > dmax:
                    break
            P0x, P0y = Ux + t0 * ex, Uy + t0 * ey
            P1x, P1y = Ux + t1 * ex, Uy + t1 * ey
            r0, r1 = math.sqrt(P0x * P0x + P0y * P0y), math.sqrt(P1x * P1x + P1y * P1y)
            # dominated windows (Xin & Wang's filter): if the far end of the window is reached by a
            # shorter path through an end point of the edge, so is every point of it (|X| is
            # 1-Lipschitz along the edge): its lines are not shortest paths
            if dist[u] + t1 * le < r1 * (1.0 - _TOL) or dist[w] + (1.0 - t0) * le < r0 * (1.0 - _TOL):
                continue
            popped += 1
            if popped > max_windows:
                truncated += 1
                break
            # the corner c of g opposite the edge (u, w), unfolded beyond the edge
            ju, jw, jc = -1, -1, -1
            for j in range(3):
                if F[g, j] == u:
                    ju = j
                elif F[g, j] == w:
                    jw = j
                else:
                    jc = j
            if ju < 0 or jw < 0 or jc < 0:
                continue
            c = F[g, jc]
            lcu, lcw = L[g, jw], L[g, ju]             # |c u| is opposite w's corner, |c w| opposite u's
            x = (lcu * lcu - lcw * lcw + le * le) / (2.0 * le)
            y = math.sqrt(max(lcu * lcu - x * x, 0.0))
            e1x, e1y = ex / le, ey / le
            nx, ny = -e1y, e1x
            if nx * Ux + ny * Uy < 0.0:              # the normal must point away from the origin
                nx, ny = -nx, -ny
            Cx, Cy = Ux + x * e1x + y * nx, Uy + x * e1y + y * ny
            sg = 1.0 if Ux * Wy - Uy * Wx > 0.0 else -1.0
            rc = math.sqrt(Cx * Cx + Cy * Cy)
            tol = _TOL * rc * (r0 + r1)
            c0 = sg * (P0x * Cy - P0y * Cx)            # > 0: C after the left boundary ray
            c1 = sg * (Cx * P1y - Cy * P1x)            # > 0: C before the right boundary ray
            if c0 >= -tol and c1 >= -tol and rc < dist[c]:
                if dist[c] == np.inf:
                    touched[nt] = c
                    nt += 1
                dist[c] = rc
            # child on the edge (u, c): lines between P0 and min(P1, C)
            if c0 > tol:
                h = nbr[g, jw]
                if h >= 0:
                    s0 = _ray_param(P0x, P0y, Ux, Uy, Cx, Cy)
                    s1 = 1.0 if c1 >= -tol else _ray_param(P1x, P1y, Ux, Uy, Cx, Cy)
                    if s1 - s0 > _TOL:
                        dx, dy = Cx - Ux, Cy - Uy
                        Dn = _seg_dist(Ux + s0 * dx, Uy + s0 * dy, Ux + s1 * dx, Uy + s1 * dy)
                        if Dn <= radius:
                            wg.append(h); wu.append(u); ww.append(c)
                            wux.append(Ux); wuy.append(Uy); wwx.append(Cx); wwy.append(Cy)
                            wt0.append(s0); wt1.append(s1)
                            heapq.heappush(heap, (Dn, len(wg) - 1))
            # child on the edge (c, w): lines between max(P0, C) and P1
            if c1 > tol:
                h = nbr[g, ju]
                if h >= 0:
                    s0 = 0.0 if c0 >= -tol else _ray_param(P0x, P0y, Cx, Cy, Wx, Wy)
                    s1 = _ray_param(P1x, P1y, Cx, Cy, Wx, Wy)
                    if s1 - s0 > _TOL:
                        dx, dy = Wx - Cx, Wy - Cy
                        Dn = _seg_dist(Cx + s0 * dx, Cy + s0 * dy, Cx + s1 * dx, Cy + s1 * dy)
                        if Dn <= radius:
                            wg.append(h); wu.append(c); ww.append(w)
                            wux.append(Cx); wuy.append(Cy); wwx.append(Wx); wwy.append(Wy)
                            wt0.append(s0); wt1.append(s1)
                            heapq.heappush(heap, (Dn, len(wg) - 1))
        for a in range(nt):
            v = touched[a]
            if v != p:
                out_s.append(p); out_d.append(v); out_w.append(dist[v])
            dist[v] = np.inf
    return (np.array(out_s[1:], dtype=np.int64), np.array(out_d[1:], dtype=np.int64),
            np.array(out_w[1:], dtype=np.float64), truncated)


def _prune_kernel(cptr, cidx, cw, eps):
    """Greedy pruning (stage 2) of a symmetric candidate CSR whose rows are sorted by weight.

    For each source ``p`` one Dijkstra on the arcs kept so far is advanced
    candidate by candidate (label-correcting when an arc of ``p`` is added):
    the candidate ``pq`` of weight ``w`` is kept iff the kept graph has no path
    of length ``<= (1 + eps) w``.  Returns a mask over the candidate arcs.
    """
    n = cptr.shape[0] - 1
    kcnt = np.zeros(n, dtype=np.int64)
    kidx = np.empty(cidx.shape[0], dtype=np.int64)
    kw = np.empty(cidx.shape[0], dtype=np.float64)
    keep = np.zeros(cidx.shape[0], dtype=np.bool_)
    d = np.full(n, np.inf)
    touched = np.empty(n, dtype=np.int64)
    for p in range(n):
        if cptr[p + 1] == cptr[p]:
            continue
        heap = [(0.0, p)]
        d[p] = 0.0
        touched[0] = p
        nt = 1
        for a in range(cptr[p], cptr[p + 1]):
            q, w = cidx[a], cw[a]
            bound = (1.0 + eps) * w
            while len(heap) > 0 and heap[0][0] <= bound:
                du, u = heapq.heappop(heap)
                if du > d[u]:
                    continue                     # stale entry
                for b in range(cptr[u], cptr[u] + kcnt[u]):
                    v = kidx[b]
                    nd = du + kw[b]
                    if nd < d[v]:
                        if d[v] == np.inf:
                            touched[nt] = v
                            nt += 1
                        d[v] = nd
                        heapq.heappush(heap, (nd, v))
            if d[q] <= bound:
                continue                         # a kept path is within (1 + eps) w: prune
            keep[a] = True
            kidx[cptr[p] + kcnt[p]] = q
            kw[cptr[p] + kcnt[p]] = w
            kcnt[p] += 1
            kidx[cptr[q] + kcnt[q]] = p
            kw[cptr[q] + kcnt[q]] = w
            kcnt[q] += 1
            if d[q] == np.inf:
                touched[nt] = q
                nt += 1
            d[q] = w
            heapq.heappush(heap, (w, q))
        for a in range(nt):
            d[touched[a]] = np.inf
    return keep


_COMPILED = {}


def _kernel(name, method):
    if method == "python":
        return globals()[name]
    if name not in _COMPILED:
        import numba
        jit = numba.njit(cache=True, nogil=True)
        g = globals()
        for helper in ("_seg_dist", "_ray_param"):
            if not hasattr(g[helper], "py_func"):
                g[helper] = jit(g[helper])
        _COMPILED[name] = jit(g[name])
    return _COMPILED[name]


# bound at module level so that a test can monkeypatch this module's view of it
from ..accel import numba_available as _numba_available  # noqa: E402


# ---------------------------------------------------------------------------------------------

class DiscreteGeodesicGraph:
    r"""The discrete geodesic graph (DGG) of a triangle mesh (§15.2.7), kept for repeated queries.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        A triangle mesh (boundaries allowed; windows stop at boundary and
        non-manifold edges).
    eps : float, keyword-only
        Accuracy parameter :math:`\varepsilon > 0` (default 0.01).
    radius : "adaptive", float or None, keyword-only
        Extent of the local propagation from each vertex.  ``"adaptive"``
        (default): the paper's rule -- a window at distance :math:`D` on an
        edge of half-length :math:`e < D` caps the radius at
        :math:`e^2 / (2\varepsilon(D - e)) + e` (of order :math:`h/\varepsilon`).
        ``None``: no cap (every direct geodesic that can be part of a
        shortest path is a candidate; needed for the strict bound below).
        A float: a fixed radius (in the units of ``V``).
    method : {"auto", "compiled", "python"}, keyword-only
        ``"compiled"``: the kernels compiled with numba; ``"python"``: the same
        code interpreted (small meshes only); ``"auto"``: compiled if numba is
        installed.
    max_windows : int, keyword-only
        Windows processed per source before its propagation stops (counted
        in :attr:`truncated`; never a hang).

    Attributes
    ----------
    graph : GeodesicGraph
        ``kind="dgg"``, nodes = vertices, symmetric CSR arc lengths.
    eps : float
    n_candidates : int
        Undirected candidate arcs (direct geodesics found) before pruning.
    n_edges : int
        Undirected arcs kept.
    edges_per_vertex : float
        Average degree ``2 n_edges / n`` (the paper's measure of graph size).
    truncated : int
        Sources whose propagation reached ``max_windows``.

    Notes
    -----
    Every arc is a path on the surface, so graph distances are **upper
    bounds** of the polyhedral distance :math:`d` and form a metric.  The
    pruning keeps arc :math:`pq` (weight :math:`w_{pq}`) iff the arcs kept so
    far have no path of length :math:`\le (1+\varepsilon)w_{pq}`; since arcs
    are only added, afterwards :math:`d_G(p,q) \le (1+\varepsilon)w_{pq}` for
    **every** candidate.  A shortest path on a polyhedral surface is straight
    in the unfolding between consecutive vertices it touches (it bends only at
    saddle or boundary vertices, Mitchell-Mount-Papadimitriou), so it is a
    chain of direct geodesics; if all of them are candidates (``radius=None``),
    summing gives

    .. math:: d(s, v) \le d_G(s, v) \le (1+\varepsilon)\, d(s, v).

    With the paper's adaptive radius a long direct geodesic is not itself a
    candidate; it passes within half an edge of a vertex, which gives the
    paper's bound :math:`O(\varepsilon)` (assuming vertices uniformly
    distributed, a manifold mesh) and errors well below :math:`\varepsilon`
    in practice.  The paper prunes all candidates against the unpruned
    candidate graph in one pass; we prune greedily against the kept graph
    (shortest candidates of each vertex first), so the factor
    :math:`1+\varepsilon` does not compound.  The graph has
    :math:`O(n/\sqrt\varepsilon)` arcs: an arc of length :math:`L` survives
    only if no vertex lies in the ellipse with foci :math:`p, q` and axes
    :math:`(1+\varepsilon)L`, :math:`L\sqrt{2\varepsilon}`.

    References
    ----------
    X. Wang, Z. Fang, J. Wu, S.-Q. Xin, Y. He, "Discrete geodesic graph (DGG)
    for computing geodesic distances on polyhedral surfaces", Computer Aided
    Geometric Design 52-53 (2017) 262-284.  I. Althöfer, G. Das, D. Dobkin,
    D. Joseph, J. Soares, "On sparse spanners of weighted graphs", Discrete
    Comput. Geom. 9 (1993) (the greedy spanner).  Course notes §15.2.7.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.meshgen import icosphere
    >>> from geomlab.geodesics import exact_distance
    >>> V, F = icosphere(2)
    >>> G = DiscreteGeodesicGraph(V, F, eps=0.01)
    >>> d, ex = G.distance(0), exact_distance(V, F, 0)
    >>> bool(np.all(d >= ex - 1e-12) and np.all(d <= 1.01 * ex + 1e-12))
    True
    """

    def __init__(self, V, F, *, eps: float = 0.01, radius="adaptive", method: str = "auto",
                 max_windows: int = 1_000_000):
        V, F, topo = prepare_mesh(V, F, edge_manifold=False)
        eps = as_positive(eps, name="eps")
        if eps >= 1:
            raise ValueError(f"eps: got {eps}; expected an accuracy parameter 0 < eps < 1")
        if isinstance(radius, str):
            as_choice(radius, ("adaptive",), name="radius")
            adaptive, R = True, np.inf
        elif radius is None:
            adaptive, R = False, np.inf
        else:
            adaptive, R = False, as_positive(radius, name="radius")
        as_choice(method, ("auto", "compiled", "python"), name="method")
        if method == "compiled" and not _numba_available():
            raise ValueError("method: 'compiled' needs numba (not installed); expected 'auto' or 'python'")
        if method == "auto":
            method = "compiled" if _numba_available() else "python"
        max_windows = as_nonnegative_int(max_windows, name="max_windows", minimum=1)
        n = V.shape[0]
        self.V, self.F, self.eps, self.method = V, F, eps, method
        L = np.stack([np.linalg.norm(V[F[:, (i + 2) % 3]] - V[F[:, (i + 1) % 3]], axis=1)
                      for i in range(3)], axis=1)
        # the face across each edge; -1 on a boundary or non-manifold edge (the windows stop there)
        nbr = np.where(topo.count[topo.face_edges] == 2, topo.neighbors, -1)
        src, dst, w, trunc = _kernel("_direct_kernel", method)(
            F, nbr, L, topo.corner_ptr, topo.corner_face, topo.corner_index, eps, float(R), adaptive, max_windows)
        self.truncated = int(trunc)
        # symmetric candidates (the shorter of the two directions), rows sorted by weight
        a, b, ww = np.r_[src, dst], np.r_[dst, src], np.r_[w, w]
        key = a * n + b
        order = np.lexsort((ww, key))
        key, ww = key[order], ww[order]
        first = np.r_[True, key[1:] != key[:-1]]
        key, ww = key[first], ww[first]                  # per ordered pair, the shorter direction
        rows, cidx = key // n, key % n
        order = np.lexsort((ww, rows))                   # rows sorted by weight
        rows, cidx, cw = rows[order], cidx[order].astype(np.int64), ww[order].astype(np.float64)
        cptr = np.concatenate([[0], np.cumsum(np.bincount(rows, minlength=n))]).astype(np.int64)
        keep = _kernel("_prune_kernel", method)(cptr, cidx, cw, eps)
        i, j, wk = rows[keep], cidx[keep], cw[keep]
        A = sp.coo_matrix((np.r_[wk, wk], (np.r_[i, j], np.r_[j, i])), shape=(n, n)).tocsr()
        A.sum_duplicates()
        self.n_candidates = int(len(cidx) // 2)
        self.n_edges = int(A.nnz // 2)
        self.edges_per_vertex = 2.0 * self.n_edges / n
        self.graph = GeodesicGraph("dgg", A, V, np.arange(n), F.copy(), V, F)

    def distance(self, sources) -> np.ndarray:
        """DGG distance from ``sources`` (vertex indices and/or MeshPoints) at every vertex, shape (n,).

        A MeshPoint is joined to the corners of its face(s) by straight
        segments; ``inf`` on vertices not reached.
        """
        nodes, d0 = graph_sources(self.graph, sources)
        return dijkstra_graph(self.graph.graph, nodes, d0)


def dgg_distance(V, F, sources, *, eps: float = 0.01, radius="adaptive") -> np.ndarray:
    r"""Geodesic distance from ``sources`` by Dijkstra on the discrete geodesic graph (§15.2.7).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    sources : int, MeshPoint or sequence of them
    eps : float, keyword-only
        Accuracy parameter (see :class:`DiscreteGeodesicGraph`).
    radius : "adaptive", float or None, keyword-only

    Returns
    -------
    d : (n,) ndarray of float
        Upper bound of the polyhedral distance, within the factor
        :math:`1+\varepsilon` under the assumptions of
        :class:`DiscreteGeodesicGraph`; ``inf`` where unreachable.

    References
    ----------
    Wang, Fang, Wu, Xin & He, CAGD 52-53 (2017).

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.meshgen import disk
    >>> V, F = disk(4, 12)
    >>> d = dgg_distance(V, F, 0, eps=0.01)         # a planar disk: distance = |x|
    >>> bool(np.all(np.abs(d - np.linalg.norm(V, axis=1)) <= 0.01 * np.linalg.norm(V, axis=1) + 1e-12))
    True
    """
    return DiscreteGeodesicGraph(V, F, eps=eps, radius=radius).distance(sources)
