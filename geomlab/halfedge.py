"""The half-edge data structure, array based (§2.3.4).

Every undirected edge ``k`` (row ``k`` of :func:`geomlab.mesh.edges`) is
split into two oriented half-edges: ``2k`` runs ``E[k, 0] -> E[k, 1]`` (low
to high index) and ``2k + 1`` runs back, so ``twin(h) = h ^ 1``.  Per
half-edge we store (as int64 arrays of length ``H = 2e``)

========  ================================================================
``to``    the vertex it points to
``face``  the face on its left (``-1`` for a boundary half-edge)
``next``  the next half-edge of the same face (or of the same boundary loop)
``prev``  the previous one
``twin``  the opposite half-edge
========  ================================================================

plus one outgoing half-edge per vertex (``vertex_halfedge``; a boundary
half-edge if the vertex is on the boundary, ``-1`` for an unreferenced
vertex) and one half-edge per face (``face_halfedge``, the one from
``F[f, 0]`` to ``F[f, 1]``).  Faces are CCW, so ``next`` runs CCW around
each face; boundary half-edges run around each hole with the hole on their
left.

The editing operators of §2.2 are methods returning a *new* mesh; they are
implemented in :mod:`geomlab.editing` (which uses only the arrays and queries of
the mesh it is given, so the dependency runs one way: this module imports it).
"""
from __future__ import annotations

import numpy as np

from . import editing
from ._validate import as_index, check_mesh
from .mesh import check_manifold_from_edge_map, edge_map, inconsistent_edges_from_edge_map

__all__ = ["HalfEdgeMesh"]


class HalfEdgeMesh:
    """Array-based half-edge mesh (§2.3.4).

    Build it with :meth:`from_faces`; the constructor takes the raw arrays
    and does not validate them (use :meth:`check`).

    Attributes
    ----------
    V : (n, 3) float64
        Vertex positions.
    to, face, next, prev, twin : (H,) int64
        Per half-edge connectivity (see the module docstring).
    vertex_halfedge : (n,) int64
        One outgoing half-edge per vertex (boundary if possible, -1 if isolated).
    face_halfedge : (m,) int64
        One half-edge per face.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.]])
    >>> hm = HalfEdgeMesh.from_faces([[0, 1, 2], [1, 3, 2]], V)
    >>> hm.n_vertices, hm.n_edges, hm.n_faces, hm.n_halfedges
    (4, 5, 2, 10)
    >>> hm.check()
    True
    >>> hm.one_ring(1).tolist()        # CCW, boundary vertex: starts after the hole
    [3, 2, 0]
    """

    def __init__(self, V, to, face, next, prev, twin, vertex_halfedge, face_halfedge):
        self.V = V
        self.to = to
        self.face = face
        self.next = next
        self.prev = prev
        self.twin = twin
        self.vertex_halfedge = vertex_halfedge
        self.face_halfedge = face_halfedge

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_faces(cls, F, V) -> "HalfEdgeMesh":
        """Build the half-edge structure of a manifold, consistently oriented mesh.

        Parameters
        ----------
        F : (m, 3) array_like of int
            CCW triangles.
        V : (n, 3) array_like of float
            Vertex positions; vertices no face references become isolated
            vertices (``vertex_halfedge = -1``).

        Returns
        -------
        HalfEdgeMesh

        Raises
        ------
        ValueError
            Bad arrays (shape, dtype, NaN, out-of-range indices); a
            non-manifold edge or vertex (named; the message names the
            repair, :func:`geomlab.mesh.make_manifold`); inconsistently
            oriented faces (the offending edges are named: fix with
            :func:`geomlab.mesh.orient`).

        Notes
        -----
        Vectorized, :math:`O(m \\log m)`: half-edge ids come from the edge
        map of :func:`geomlab.mesh.edges`, face half-edges get
        ``next = (k + 1) mod 3`` within their face, and a boundary half-edge
        ``a -> b`` gets as ``next`` the unique boundary half-edge leaving ``b``.

        References
        ----------
        M. Botsch et al., *Polygon Mesh Processing*, AK Peters 2010, §2.2.

        Examples
        --------
        >>> import numpy as np
        >>> hm = HalfEdgeMesh.from_faces([[0, 1, 2]], np.eye(3))
        >>> hm.face.tolist()
        [0, -1, -1, 0, 0, -1]
        """
        V, F = check_mesh(V, F)
        E, fe = edge_map(F)
        check_manifold_from_edge_map(F, E, fe)
        bad = inconsistent_edges_from_edge_map(F, E, fe)
        if bad.shape[0]:
            raise ValueError(f"F: edge(s) {bad[:10].tolist()} are traversed in the same direction by both "
                             "of their faces (inconsistent orientation); expected consistently oriented "
                             "faces; repair it with geomlab.mesh.orient(F)")
        n, m = V.shape[0], F.shape[0]
        H = 2 * E.shape[0]
        a = F.ravel()
        b = F[:, [1, 2, 0]].ravel()
        hf = (2 * fe.ravel() + (a > b)).reshape(m, 3)           # half-edge of corner k of face f
        to = np.empty(H, dtype=np.int64)
        to[0::2] = E[:, 1]
        to[1::2] = E[:, 0]
        twin = np.arange(H, dtype=np.int64) ^ 1
        face = np.full(H, -1, dtype=np.int64)
        face[hf] = np.arange(m)[:, None]
        nxt = np.full(H, -1, dtype=np.int64)
        nxt[hf] = hf[:, [1, 2, 0]]
        src = to[twin]
        bnd = np.flatnonzero(face < 0)
        out_b = np.full(n, -1, dtype=np.int64)
        out_b[src[bnd]] = bnd
        nxt[bnd] = out_b[to[bnd]]
        prv = np.empty(H, dtype=np.int64)
        prv[nxt] = np.arange(H)
        # one outgoing half-edge per vertex, a boundary one when there is one (deterministic)
        isb = (face < 0).astype(np.int64)
        order = np.lexsort((np.arange(H), isb, src))
        s_sorted = src[order]
        last = np.r_[np.flatnonzero(np.diff(s_sorted)), H - 1]
        vh = np.full(n, -1, dtype=np.int64)
        vh[s_sorted[last]] = order[last]
        return cls(V.copy(), to, face, nxt, prv, twin, vh, hf[:, 0].copy())

    def copy(self) -> "HalfEdgeMesh":
        """Deep copy."""
        return HalfEdgeMesh(*(np.array(x, copy=True) for x in (
            self.V, self.to, self.face, self.next, self.prev, self.twin,
            self.vertex_halfedge, self.face_halfedge)))

    # ------------------------------------------------------------------ sizes
    @property
    def n_vertices(self) -> int:
        """Number of vertices that belong to some face."""
        return int(np.count_nonzero(self.vertex_halfedge >= 0))

    @property
    def n_halfedges(self) -> int:
        return int(self.to.shape[0])

    @property
    def n_edges(self) -> int:
        return self.n_halfedges // 2

    @property
    def n_faces(self) -> int:
        return int(self.face_halfedge.shape[0])

    def euler_characteristic(self) -> int:
        """:math:`\\chi = v - e + f` (§2.1.8)."""
        return self.n_vertices - self.n_edges + self.n_faces

    @property
    def nbytes(self) -> int:
        """Bytes used by all arrays (positions included)."""
        return int(sum(x.nbytes for x in (self.V, self.to, self.face, self.next, self.prev,
                                          self.twin, self.vertex_halfedge, self.face_halfedge)))

    # ------------------------------------------------------------------ elementary queries
    def source(self, h=None):
        """Vertex a half-edge starts from: ``to[twin[h]]`` (all half-edges if ``h`` is None)."""
        if h is None:
            return self.to[self.twin]
        h = as_index(h, self.n_halfedges, name="h")
        return int(self.to[self.twin[h]])

    def edges(self) -> np.ndarray:
        """Edge list (e, 2), identical to :func:`geomlab.mesh.edges` of :meth:`to_faces`."""
        return np.stack([self.to[1::2], self.to[0::2]], axis=1)

    def is_boundary_halfedge(self, h) -> bool:
        h = as_index(h, self.n_halfedges, name="h")
        return bool(self.face[h] < 0)

    def is_boundary_edge(self, e) -> bool:
        e = as_index(e, self.n_edges, name="e")
        return bool(self.face[2 * e] < 0 or self.face[2 * e + 1] < 0)

    def is_boundary_vertex(self, v) -> bool:
        v = as_index(v, self.V.shape[0], name="v")
        h = self.vertex_halfedge[v]
        return bool(h >= 0 and self.face[h] < 0)

    def boundary_vertices(self) -> np.ndarray:
        """Sorted indices of the vertices on the boundary."""
        return np.unique(self.source()[self.face < 0])

    def halfedge(self, a, b) -> int:
        """Index of the half-edge from vertex ``a`` to vertex ``b`` (ValueError if absent)."""
        n = self.V.shape[0]
        a = as_index(a, n, name="a")
        b = as_index(b, n, name="b")
        E = self.edges()
        lo, hi = min(a, b), max(a, b)
        k = int(np.searchsorted(E[:, 0] * n + E[:, 1], lo * n + hi))
        if k >= E.shape[0] or E[k, 0] != lo or E[k, 1] != hi:
            raise ValueError(f"({a}, {b}): vertices {a} and {b} are not joined by an edge")
        return 2 * k + (a > b)

    def edge_index(self, a, b) -> int:
        """Index of the edge joining ``a`` and ``b`` (ValueError if absent)."""
        return self.halfedge(a, b) // 2

    def face_vertices(self, f) -> np.ndarray:
        """The three vertices of face ``f`` in CCW order, walking ``next`` (FV)."""
        f = as_index(f, self.n_faces, name="f")
        h = self.face_halfedge[f]
        return np.array([self.to[self.prev[h]], self.to[h], self.to[self.next[h]]], dtype=np.int64)

    def to_faces(self) -> np.ndarray:
        """Face array (m, 3) int64, CCW; equal to the ``F`` the mesh was built from.

        Examples
        --------
        >>> import numpy as np
        >>> HalfEdgeMesh.from_faces([[2, 0, 1]], np.eye(3)).to_faces().tolist()
        [[2, 0, 1]]
        """
        h0 = self.face_halfedge
        return np.stack([self.to[self.prev[h0]], self.to[h0], self.to[self.next[h0]]], axis=1)

    # ------------------------------------------------------------------ traversals
    def outgoing(self, v) -> np.ndarray:
        """Outgoing half-edges of ``v`` in CCW order (§2.3.4 one-ring traversal).

        For a boundary vertex the list starts with the interior half-edge
        following the hole and ends with the outgoing boundary half-edge.
        """
        v = as_index(v, self.V.shape[0], name="v")
        h0 = int(self.vertex_halfedge[v])
        if h0 < 0:
            return np.zeros(0, dtype=np.int64)
        if self.face[h0] < 0:
            h0 = int(self.twin[self.prev[h0]])
        out = [h0]
        h = int(self.twin[self.prev[h0]])                # CCW rotation: twin(prev(h))
        for _ in range(self.n_halfedges):
            if h == h0:
                break
            out.append(h)
            h = int(self.twin[self.prev[h]])
        return np.array(out, dtype=np.int64)

    def one_ring(self, v) -> np.ndarray:
        """Neighbours of ``v`` in CCW order (seen from outside), boundary aware.

        Parameters
        ----------
        v : int

        Returns
        -------
        ring : (k,) ndarray of int64
            For an interior vertex the cycle starts at ``to[vertex_halfedge[v]]``;
            for a boundary vertex it runs from one boundary neighbour to the other
            (the faces lie between consecutive entries).  Empty for an isolated vertex.

        Notes
        -----
        CCW rotation of an outgoing half-edge is :math:`h \\mapsto \\mathrm{twin}(\\mathrm{prev}(h))`;
        the inverse (CW) rotation is :math:`h \\mapsto \\mathrm{next}(\\mathrm{twin}(h))`.

        Examples
        --------
        >>> import numpy as np
        >>> V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0.]])
        >>> hm = HalfEdgeMesh.from_faces([[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]], V)
        >>> hm.one_ring(0).tolist()          # a cyclic CCW order
        [4, 1, 2, 3]
        """
        return self.to[self.outgoing(v)]

    def vertex_faces(self, v) -> np.ndarray:
        """Faces around ``v`` in CCW order (VF)."""
        f = self.face[self.outgoing(v)]
        return f[f >= 0]

    def face_neighbors(self, f) -> np.ndarray:
        """Faces across the three edges of ``f`` (-1 across a boundary edge) (FF)."""
        f = as_index(f, self.n_faces, name="f")
        h = self.face_halfedge[f]
        hs = np.array([h, self.next[h], self.prev[h]])
        return self.face[self.twin[hs]]

    # ------------------------------------------------------------------ invariants
    def check(self) -> bool:
        """Validate every invariant of the structure; True or ValueError naming the violation.

        Checked (vectorized): array shapes and ranges; ``twin(twin(h)) = h``
        and ``twin(h) != h``; ``next(prev(h)) = prev(next(h)) = h``;
        ``next^3 = id`` on face half-edges and ``face(next(h)) = face(h)``;
        ``source(next(h)) = to(h)``, no half-edge from a vertex to itself;
        boundary loops closed (``next`` of a boundary half-edge is a boundary
        half-edge); ``face(face_halfedge[f]) = f``; ``source(vertex_halfedge[v]) = v``,
        a boundary half-edge when ``v`` is on the boundary; the outgoing
        half-edges of every vertex form one CCW cycle (vertex-manifold);
        no two faces with the same three vertices.

        Examples
        --------
        >>> import numpy as np
        >>> hm = HalfEdgeMesh.from_faces([[0, 1, 2]], np.eye(3))
        >>> hm.next[0] = 0
        >>> hm.check()
        Traceback (most recent call last):
            ...
        ValueError: half-edge 4: next(prev(h)) = 0 != h; expected next and prev to be inverse
        """
        H, n, m = self.n_halfedges, self.V.shape[0], self.n_faces
        arrays = dict(to=self.to, face=self.face, next=self.next, prev=self.prev, twin=self.twin)
        for k, a in arrays.items():
            if a.shape != (H,):
                raise ValueError(f"{k}: shape {a.shape}; expected ({H},)")
        for k, a, lo, hi in (("to", self.to, 0, n), ("face", self.face, -1, m), ("next", self.next, 0, H),
                             ("prev", self.prev, 0, H), ("twin", self.twin, 0, H)):
            bad = np.flatnonzero((a < lo) | (a >= hi))
            if bad.size:
                raise ValueError(f"half-edge {bad[0]}: {k} = {a[bad[0]]} out of range [{lo}, {hi})")
        if self.V.shape != (n, 3) or not np.all(np.isfinite(self.V)):
            raise ValueError("V: expected finite (n, 3) positions")
        hs = np.arange(H)

        def fail(mask, msg):
            bad = np.flatnonzero(mask)
            if bad.size:
                h = int(bad[0])
                raise ValueError(msg(h))

        fail(self.twin[self.twin] != hs, lambda h: f"half-edge {h}: twin(twin(h)) = {self.twin[self.twin[h]]} != h")
        fail(self.twin == hs, lambda h: f"half-edge {h}: twin(h) = h")
        fail(self.next[self.prev] != hs, lambda h: f"half-edge {h}: next(prev(h)) = {self.next[self.prev[h]]} "
                                                   "!= h; expected next and prev to be inverse")
        fail(self.prev[self.next] != hs, lambda h: f"half-edge {h}: prev(next(h)) != h")
        fail(self.face[self.next] != self.face, lambda h: f"half-edge {h}: face(next(h)) = "
                                                          f"{self.face[self.next[h]]} != face(h) = {self.face[h]}")
        inner = self.face >= 0
        fail(inner & (self.next[self.next[self.next]] != hs),
             lambda h: f"half-edge {h} (face {self.face[h]}): next^3(h) != h; expected triangles")
        src = self.to[self.twin]
        fail(src[self.next] != self.to, lambda h: f"half-edge {h}: source(next(h)) = {src[self.next[h]]} "
                                                  f"!= to(h) = {self.to[h]}")
        fail(src == self.to, lambda h: f"half-edge {h}: starts and ends at vertex {self.to[h]}")
        fail(self.twin[self.twin] != hs, lambda h: "twin")
        both = (self.face < 0) & (self.face[self.twin] < 0)
        fail(both, lambda h: f"half-edge {h}: it and its twin are both boundary half-edges (dangling edge)")
        fh = self.face_halfedge
        if fh.shape != (m,) or np.any((fh < 0) | (fh >= H)):
            raise ValueError("face_halfedge: expected (m,) indices of half-edges")
        fail(self.face[fh] != np.arange(m), lambda f: f"face {f}: face(face_halfedge[f]) = "
                                                      f"{self.face[fh[f]]} != f")
        vh = self.vertex_halfedge
        if vh.shape != (n,) or np.any((vh < -1) | (vh >= H)):
            raise ValueError("vertex_halfedge: expected (n,) indices of half-edges or -1")
        used = vh >= 0
        fail(used & (src[np.maximum(vh, 0)] != np.arange(n)),
             lambda v: f"vertex {v}: vertex_halfedge[v] = {vh[v]} does not originate at v "
                       f"(it starts at {src[vh[v]]})")
        has = np.zeros(n, dtype=bool)
        has[src] = True
        fail(has != used, lambda v: f"vertex {v}: has outgoing half-edges but vertex_halfedge = -1"
             if has[v] else f"vertex {v}: vertex_halfedge set but no half-edge leaves v")
        on_bnd = np.zeros(n, dtype=bool)
        on_bnd[src[self.face < 0]] = True
        fail(on_bnd & used & (self.face[np.maximum(vh, 0)] >= 0),
             lambda v: f"vertex {v}: on the boundary but vertex_halfedge[v] = {vh[v]} is not a boundary half-edge")
        # one CCW cycle per vertex: orbit length of twin(prev) from vertex_halfedge = out-degree
        deg = np.bincount(src, minlength=n)
        cur = vh[used].copy()
        start = cur.copy()
        length = np.zeros(cur.size, dtype=np.int64)
        alive = np.ones(cur.size, dtype=bool)
        for _ in range(int(deg.max(initial=0)) + 1):
            if not alive.any():
                break
            cur[alive] = self.twin[self.prev[cur[alive]]]
            length[alive] += 1
            alive &= cur != start
        bad = np.flatnonzero(alive | (length != deg[used]))
        if bad.size:
            v = int(np.flatnonzero(used)[bad[0]])
            raise ValueError(f"vertex {v}: its {deg[v]} outgoing half-edges do not form one cycle "
                             "around it (non-manifold vertex); expected one fan per vertex; rebuild from "
                             "faces repaired with geomlab.mesh.make_manifold(V, F)")
        F = self.to_faces()
        key = np.sort(F, axis=1)
        _, idx, cnt = np.unique(key, axis=0, return_index=True, return_counts=True)
        if np.any(cnt > 1):
            raise ValueError(f"faces: face {int(idx[cnt > 1][0])} appears twice (same three vertices); "
                             "expected distinct faces; rebuild from faces repaired with "
                             "geomlab.mesh.make_manifold(V, F)")
        return True

    # ------------------------------------------------------------------ editing (§2.2)
    def triangle_split(self, f, point=None):
        """See :func:`geomlab.editing.triangle_split`."""
        return editing.triangle_split(self, f, point)

    def edge_split(self, e, point=None):
        """See :func:`geomlab.editing.edge_split`."""
        return editing.edge_split(self, e, point)

    def vertex_split(self, v, a, b, point=None):
        """See :func:`geomlab.editing.vertex_split`."""
        return editing.vertex_split(self, v, a, b, point)

    def edge_collapse(self, e, point=None):
        """See :func:`geomlab.editing.edge_collapse`."""
        return editing.edge_collapse(self, e, point)

    def edge_merge(self, v, *, diagonal=None):
        """See :func:`geomlab.editing.edge_merge`."""
        return editing.edge_merge(self, v, diagonal=diagonal)

    def delete_vertex(self, v):
        """See :func:`geomlab.editing.delete_vertex`."""
        return editing.delete_vertex(self, v)

    def edge_swap(self, e, *, check_convex=True):
        """See :func:`geomlab.editing.edge_swap`."""
        return editing.edge_swap(self, e, check_convex=check_convex)

    def __repr__(self) -> str:
        return (f"HalfEdgeMesh(v={self.n_vertices}, e={self.n_edges}, f={self.n_faces}, "
                f"chi={self.euler_characteristic()})")
