r"""Geodesic segments (course notes §16.2.1): the shortest geodesic between two mesh points.

The planar segment :math:`p + \alpha(q - p)` becomes the shortest geodesic
from :math:`p` to :math:`q`.  It is found in three steps: Dijkstra on the
canvas' Steiner graph gives a near-shortest path and hence a *strip* of
faces; :class:`geomlab.geodesics.strip.StripGeodesics` unfolds it, runs the
funnel algorithm and straightens the path at vertices (§15.5); finally the
strip is tried on the other side of the cone vertices the path passes close
to, since the graph path may go around one on the longer side.
"""
from __future__ import annotations

import numpy as np

from .._validate import as_nonnegative_int
from ..meshpoint import MeshPoint
from .base import CanvasBase
from .mesh_points import MeshCurve

__all__ = ["geodesic_segment", "segment", "midpoint"]


def segment(cv: CanvasBase, p, q, *, max_flips: int | None = None) -> MeshCurve:
    r"""Shortest geodesic from ``p`` to ``q`` as a polyline of mesh points (§16.2.1).

    Parameters
    ----------
    cv : CanvasBase
        The mesh (a :class:`~geomlab.vector_graphics.SurfaceCanvas`).
    p, q : int or MeshPoint
    max_flips : int, optional, keyword-only
        Bound on the vertex re-routings (default ``10 * strip length + 100``).

    Returns
    -------
    MeshCurve
        Open curve from ``p`` to ``q`` (edge crossings and the saddle or
        boundary vertices it bends around).

    Raises
    ------
    ValueError
        Bad points, points on different connected components, negative ``max_flips``.

    Notes
    -----
    1. Dijkstra on a Steiner graph gives a near-shortest path and hence a
       *strip* of faces, consecutive faces sharing an edge (a *portal*).
    2. The strip is unfolded into the plane; in the unfolding the shortest
       path is computed by the funnel algorithm (Lee–Preparata): it is
       straight except at strip vertices where it wraps around a reflex
       corner.
    3. At such a vertex :math:`v` the angle :math:`\theta` on the strip side
       is :math:`\ge\pi`; if the angle on the other side
       :math:`\Theta_v - \theta` is :math:`< \pi` the path is shortened by
       re-routing the strip around the other side of :math:`v` and step 2
       is repeated (each flip strictly shortens the path, so it stops).
       Steps 2–3 are :func:`geomlab.geodesics.strip.straighten_path`.
    4. The funnel gives the shortest path *in the homotopy class of the
       strip*: for the (at most three) cone vertices (:math:`\Theta_v < 2\pi`)
       the path passes within half an edge of, the strip through their other
       side is straightened too, and the shorter path kept.

    The result is a locally shortest path (a geodesic of the polyhedral
    surface: straight in every unfolding, with angles :math:`\ge\pi` on
    both sides at every vertex).

    References
    ----------
    Lee & Preparata (1984); Sharp & Crane (2020); Mitchell, Mount &
    Papadimitriou, SIAM J. Comput. 16 (1987).
    """
    p, q = cv.as_point(p, name="p"), cv.as_point(q, name="q")
    Pp, Pq = cv.position(p), cv.position(q)
    if np.linalg.norm(Pp - Pq) <= 1e-14 * max(cv.mean_edge_length, 1e-300):
        return MeshCurve([p, q], np.array([Pp, Pq]), np.array([p.face], dtype=np.int64), False,
                         np.array([cv.vertex_of(p), cv.vertex_of(q)]))
    if max_flips is not None:
        max_flips = as_nonnegative_int(max_flips, name="max_flips")
    nodes = cv.graph_path(p, q)
    if nodes is None:
        raise ValueError("p, q: lie on different connected components; no geodesic joins them")
    # faces along the node path
    seq = []
    first = cv.faces_with(cv.support(p))
    cand = [f for f in first if nodes and f in cv.node_faces(nodes[0])]
    seq.append(int(cand[0] if cand else first[0]))
    for a, b in zip(nodes[:-1], nodes[1:]):
        common = cv.node_faces(a) & cv.node_faces(b)
        if common:
            seq.append(min(common, key=lambda f: (f != seq[-1], f)))
    last = cv.faces_with(cv.support(q))
    cand = [f for f in last if f in cv.node_faces(nodes[-1])]
    seq.append(int(cand[0] if cand else last[0]))
    strip = [seq[0]]
    for f in seq[1:]:
        strip += _connect(cv, strip[-1], f) + [f]
    path = cv.strips.straighten(strip, p, q, max_flips=max_flips)   # p, q lie on the end faces
    limit = 10 * len(path.faces) + 100 if max_flips is None else max_flips
    # the funnel gives the shortest path *in the homotopy class of the strip*; the graph path may
    # pass a vertex on the slightly longer side: try the other side of the nearest vertices
    for _ in range(limit):
        better = None
        S = path.faces.tolist()
        for v, i, j, w in _side_candidates(cv, S, path):
            walk = cv.strips.walk_around(v, S[i], S[j], w)
            if walk is None:
                continue
            p2 = cv.strips.straighten(S[:i + 1] + walk + S[j:], p, q, max_flips=limit)
            if p2.length < path.length * (1 - 1e-12):
                better = p2
                break
        if better is None:
            break
        path = better
    return MeshCurve(path.points, path.positions, path.piece_faces, False, path.vertices)


def midpoint(cv: CanvasBase, p, q) -> MeshPoint:
    """Geodesic midpoint of ``p`` and ``q``: the point at half the length of :func:`segment`."""
    return segment(cv, p, q).point_at(0.5, cv.V, cv.F)


def _connect(cv: CanvasBase, fa, fb):
    """Faces strictly between fa and fb forming an edge-adjacent chain (fa, fb share a vertex)."""
    if fa == fb:
        return []
    common = np.intersect1d(cv.F[fa], cv.F[fb])
    if len(common) >= 2:
        return []
    if len(common) == 1:
        walks = cv.fan_walk(int(common[0]), fa, fb)
        if walks:
            return min(walks, key=len)
    # fallback: breadth-first search in the dual graph
    nb = cv.topology.neighbors
    prev = {fa: -1}
    frontier = [fa]
    while frontier and fb not in prev:
        nxt = []
        for f in frontier:
            for g in nb[f]:
                g = int(g)
                if g >= 0 and g not in prev:
                    prev[g] = f
                    nxt.append(g)
        frontier = nxt
    if fb not in prev:
        raise ValueError("p, q: lie on different connected components; no geodesic joins them")
    chain = []
    f = prev[fb]
    while f != fa:
        chain.append(f)
        f = prev[f]
    return chain[::-1]


def _side_candidates(cv: CanvasBase, strip, path, *, max_candidates: int = 3):
    """Cone vertices (defect > 0) the path passes within h/2 of without touching: [(v, i, j, w)].

    Only positively curved vertices can have a straight path on *each* side; around a
    flat or saddle vertex the other side's shortest path wraps around the vertex.
    """
    X, ids = path.crossings, path.portals
    F = cv.F
    out = []
    T = len(ids)
    for side in (0, 1):
        t = 0
        while t < T:
            v = int(ids[t, side])
            j = t
            while j + 1 < T and v in ids[j + 1]:
                j += 1
            if j > t and cv.angle_defect[v] > 1e-9 and not cv.topology.boundary[v] \
                    and v not in path.vertices:
                dist = float(np.min(np.linalg.norm(X[t:j + 1] - cv.V[v], axis=1)))
                fi, fn = strip[t], strip[t + 1]
                x = [u for u in F[fi] if u != v and u in F[fn]]
                if dist < 0.5 * cv.mean_edge_length and x:
                    w = int([u for u in F[fi] if u != v and u != x[0]][0])
                    out.append((dist, (v, t, j + 1, w)))
            t = j + 1
    out.sort(key=lambda a_: a_[0])
    return [c for _, c in out[:max_candidates]]


def geodesic_segment(V, F, p, q, *, steiner_points: int = 2) -> MeshCurve:
    r"""The shortest geodesic between two mesh points (§16.2.1).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        A manifold, consistently oriented triangle mesh.
    p, q : int or MeshPoint
        End points (vertex indices or mesh points).
    steiner_points : int, keyword-only
        Steiner points per edge of the initial graph path.

    Returns
    -------
    MeshCurve
        ``points`` (list of MeshPoint: p, every edge crossing and vertex
        passed, q), ``positions`` (k, 3), ``faces`` (k - 1,), ``length``.

    Raises
    ------
    ValueError
        Invalid or non-manifold mesh, bad point (out-of-range index, bary not
        summing to one), points on different components.

    Notes
    -----
    The planar segment :math:`p + \alpha(q - p)` is the curve of length
    :math:`|q - p|`; on a surface it becomes the *shortest geodesic*
    :math:`\gamma` with :math:`\gamma(0) = p`, :math:`\gamma(1) = q`,
    :math:`L(\gamma) = d_M(p, q)` (assumed unique, as the notes do).  On a
    polyhedral surface it is a polyline, straight in every unfolding of the
    faces it crosses.  See :func:`segment` for the algorithm
    (Steiner-graph Dijkstra, strip unfolding + funnel, vertex flips).

    References
    ----------
    Lee & Preparata, Networks 14 (1984); Sharp & Crane, ACM TOG 39(6) (2020);
    Mitchell, Mount & Papadimitriou, SIAM J. Comput. 16 (1987).

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]); F = np.array([[0, 1, 2], [0, 2, 3]])
    >>> s = geodesic_segment(V, F, MeshPoint(0, (0.1, 0.8, 0.1)), MeshPoint(1, (0.1, 0.1, 0.8)))
    >>> np.round(s.positions, 3).tolist()
    [[0.9, 0.1, 0.0], [0.5, 0.5, 0.0], [0.1, 0.9, 0.0]]
    """
    return segment(CanvasBase(V, F, steiner_points=steiner_points), p, q)
