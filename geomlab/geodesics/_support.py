"""The mesh topology shared by the geodesic methods (chapters 14-16), built once per mesh.

:class:`MeshTopology` (edges and the faces on each side, face neighbours, fans,
components, the translation of ``sources`` -- vertex indices or
:class:`~geomlab.meshpoint.MeshPoint` -- into arrays); :func:`prepare_mesh`, the
validation every solver starts with; :func:`edge_incidence` and :func:`face_pairs`
for the graph builders.  The public home of the class is
:mod:`geomlab.geodesics.polyhedral` (and :mod:`geomlab.geodesics`).
"""
from __future__ import annotations

import numbers
from functools import cached_property

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

from .._validate import as_faces, as_index, as_nonnegative_int, check_mesh
from ..mesh import check_manifold, make_manifold
from ..meshpoint import MeshPoint

__all__ = ["MeshTopology", "prepare_mesh", "edge_incidence", "face_pairs"]

#: :func:`edge_incidence` sorts packed ``key * 3m + half-edge`` values below this bound (int64 range).
_UNIQUE_KEY_LIMIT = 2.0 ** 62


def edge_incidence(F, n):
    """Undirected edges of a mesh and the faces on them, for any triangle mesh.

    Returns ``E`` (ne, 2) (``E[:, 0] < E[:, 1]``, sorted), ``FE`` (m, 3) (edge
    opposite each corner), ``count`` (ne,) faces per edge, and ``faces``
    (3m,), ``start`` (ne,): the faces of edge ``e`` are
    ``faces[start[e]:start[e] + count[e]]`` in increasing order.
    """
    m = F.shape[0]
    a = np.roll(F, -1, axis=1).ravel()
    b = np.roll(F, -2, axis=1).ravel()
    keys = np.minimum(a, b) * n + np.maximum(a, b)
    # one stable sort gives the unique keys, their counts, the inverse and the faces of each
    # edge in increasing order (what np.unique + a second argsort of the inverse gave); while
    # it fits in int64, sorting key * 3m + half-edge (distinct values, so any sort is stable)
    # is that sort, and a plain np.sort is about twice as fast as a stable argsort
    if float(n) * n * max(3 * m, 1) < _UNIQUE_KEY_LIMIT:
        packed = np.sort(keys * (3 * m) + np.arange(3 * m))
        sk, order = np.divmod(packed, 3 * m)
    else:
        order = np.argsort(keys, kind="stable")
        sk = keys[order]
    new = np.empty(sk.size, dtype=bool)
    new[:1] = True
    np.not_equal(sk[1:], sk[:-1], out=new[1:])
    start = np.flatnonzero(new)
    count = np.diff(np.append(start, sk.size))
    inv = np.empty(sk.size, dtype=np.intp)
    inv[order] = np.cumsum(new) - 1
    uniq = sk[start]
    E = np.stack([uniq // n, uniq % n], axis=1)
    return E, inv.reshape(m, 3), count, order // 3, start.astype(np.int64)


def face_pairs(count, faces, start):
    """Every unordered pair of faces sharing an edge: ``(edge (p,), f (p,), g (p,))``.

    One pair per interior edge of a manifold; ``k (k - 1) / 2`` pairs on an
    edge with ``k`` faces (a fin, duplicated faces), none on boundary edges.
    """
    two = np.flatnonzero(count == 2)
    e, f, g = [two], [faces[start[two]]], [faces[start[two] + 1]]
    for k in np.unique(count[count > 2]):
        many = np.flatnonzero(count == k)
        i, j = np.triu_indices(int(k), 1)
        e.append(np.repeat(many, i.size))
        f.append(faces[(start[many][:, None] + i[None, :]).ravel()])
        g.append(faces[(start[many][:, None] + j[None, :]).ravel()])
    return np.concatenate(e), np.concatenate(f), np.concatenate(g)


class MeshTopology:
    """The topology of a triangle mesh that the geodesic methods use, built once (chapters 14-16).

    Edges and the faces on them, the face across each edge, boundary vertices,
    connected components, one face at each vertex, and the ordered fan of faces
    around a vertex.  Tracing, the graphs, the exact, fast-marching and heat
    solvers and chapter 16's canvas all read this one object.

    Parameters
    ----------
    F : (m, 3) array_like of int
        Triangles (validated: indices in ``[0, n_vertices)``).
    n_vertices : int
    manifold : bool, keyword-only
        True (default): refuse a non-manifold mesh (the message, from
        :func:`geomlab.mesh.check_manifold`, names the offending edges or vertices
        and the repair :func:`geomlab.mesh.make_manifold`).  False: accept any
        triangle mesh; on an edge with more than two faces ``edge_faces`` holds the
        first two (callers that walk across edges check ``count``).
    V : (n, 3) ndarray of float, optional, keyword-only
        The vertex positions; only for ``h``.

    Attributes
    ----------
    F : (m, 3) int64
    n, m : int
        Numbers of vertices and faces.
    edges : (e, 2) int64
        Unique undirected edges, rows sorted (``edges[:, 0] < edges[:, 1]``), in
        lexicographic order (the order of :func:`geomlab.mesh.edges`).
    face_edges : (m, 3) int64
        ``face_edges[f, i]`` is the edge opposite corner ``i`` of face ``f``,
        i.e. the edge ``(F[f, i+1], F[f, i+2])``.
    count : (e,) int64
        Faces per edge.
    edge_faces : (e, 2) int64
        The (first two) faces of each edge in increasing order; ``-1`` for none (computed on
        first use, like ``neighbors``: the heat method reads neither).
    neighbors : (m, 3) int64
        ``neighbors[f, i]`` is the face across the edge opposite corner ``i``
        (``-1`` at a boundary edge).
    boundary : (n,) bool
        Vertices on a boundary edge (an edge with one face).
    vertex_face, vertex_corner : (n,) int64
        The first face containing each vertex and the vertex's corner in it
        (``-1`` and 0 for unreferenced vertices).
    labels : (n,) int64
        Connected component of each vertex through the edges (computed on first use).
    corner_ptr, corner_face, corner_index : (n + 1,), (3m,), (3m,) int64
        The corners at each vertex as a CSR list (computed on first use): the corners of
        vertex ``v`` are ``corner_face[k], corner_index[k]`` for ``k`` in
        ``range(corner_ptr[v], corner_ptr[v + 1])``, faces in increasing order.
    h : float or None
        Mean edge length when ``V`` was given (the solvers' length scale).

    Notes
    -----
    ``E``, ``FE``, ``EF`` and ``boundary_vertex`` are the short names the solvers'
    formulas use for ``edges``, ``face_edges``, ``edge_faces`` and ``boundary``
    (the same arrays).

    Raises
    ------
    ValueError
        Bad ``F`` / ``n_vertices``; with ``manifold=True`` non-manifold input.
    """

    @classmethod
    def of_any_mesh(cls, V, F):
        """``(topology, V2, F2, parent)``: the topology of ``(V, F)``, or of its manifold repair.

        A manifold mesh is used as it is (``V2, F2 = V, F``, ``parent = None``); otherwise the
        topology is built on :func:`geomlab.mesh.make_manifold`'s split (same faces in the same
        order, ``parent`` mapping the vertices back).  Used by tracing and chapter 16.
        """
        try:
            return cls(F, V.shape[0]), V, F, None
        except ValueError:                               # non-manifold: work on the split mesh
            V2, F2, parent = make_manifold(V, F)
            return cls(F2, V2.shape[0]), V2, F2, parent

    def __init__(self, F, n_vertices, *, manifold: bool = True, V=None):
        n = as_nonnegative_int(n_vertices, name="n_vertices", minimum=1)
        F = as_faces(F, n_vertices=n)
        if manifold:
            check_manifold(F)
        m = F.shape[0]
        self.F, self.n, self.m = F, n, m
        E, FE, count, faces, start = edge_incidence(F, n)
        self.edges, self.face_edges, self.count = E, FE, count
        self._edge_face_lists = faces, start                # for edge_faces, built on first use
        bnd = np.zeros(n, dtype=bool)
        bnd[E[count == 1].ravel()] = True
        self.boundary = bnd
        first = np.full(n, -3, dtype=np.int64)             # -3: divmod gives face -1, corner 0
        first[F.ravel()[::-1]] = np.arange(3 * m - 1, -1, -1)   # reversed so the first corner wins
        self.vertex_face, self.vertex_corner = np.divmod(first, 3)
        if V is None:
            self.h = None
        elif len(E):                                         # |V[j] - V[i]|, coordinate by coordinate
            Vt = np.ascontiguousarray(V.T)
            d = np.take(Vt, E[:, 1], axis=1) - np.take(Vt, E[:, 0], axis=1)      # (3x faster than Vt[:, idx])
            self.h = float(np.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).mean())
        else:
            self.h = 0.0
        self._fans = {}

    # the solvers' short names
    E = property(lambda self: self.edges, doc="``edges``")
    FE = property(lambda self: self.face_edges, doc="``face_edges``")
    EF = property(lambda self: self.edge_faces, doc="``edge_faces``")
    boundary_vertex = property(lambda self: self.boundary, doc="``boundary``")

    @cached_property
    def edge_faces(self) -> np.ndarray:
        """The (first two) faces (e, 2) of each edge in increasing order, ``-1`` for none (on first use)."""
        faces, start = self._edge_face_lists
        EF = np.full((self.edges.shape[0], 2), -1, dtype=np.int64)
        EF[:, 0] = faces[start]
        two = self.count >= 2
        EF[two, 1] = faces[start[two] + 1]
        return EF

    @cached_property
    def neighbors(self) -> np.ndarray:
        """The face (m, 3) across the edge opposite each corner, ``-1`` at a boundary edge (on first use)."""
        EF, FE = self.edge_faces, self.face_edges
        # the other of the edge's (first) two faces
        return np.where(EF[FE, 0] == np.arange(self.m)[:, None], EF[FE, 1], EF[FE, 0])

    @cached_property
    def labels(self) -> np.ndarray:
        """Connected component (n,) of each vertex through the edges (scipy's numbering)."""
        E, n = self.edges, self.n
        # the edges (sorted, i < j) are the upper triangle of the adjacency matrix in CSR order;
        # an undirected search needs no more (scipy adds the transpose)
        ptr = np.zeros(n + 1, dtype=np.int64)
        np.cumsum(np.bincount(E[:, 0], minlength=n), out=ptr[1:])
        A = sp.csr_matrix((np.ones(len(E)), E[:, 1], ptr), shape=(n, n))
        return connected_components(A, directed=False)[1]

    @cached_property
    def _corners(self):
        order = np.argsort(self.F.ravel(), kind="stable")
        ptr = np.concatenate([[0], np.cumsum(np.bincount(self.F.ravel(), minlength=self.n))]).astype(np.int64)
        return ptr, (order // 3).astype(np.int64), (order % 3).astype(np.int64)

    corner_ptr = property(lambda self: self._corners[0], doc="CSR pointers of the corners at each vertex")
    corner_face = property(lambda self: self._corners[1], doc="the face of each corner, vertex by vertex")
    corner_index = property(lambda self: self._corners[2], doc="the corner (0, 1, 2) within that face")

    def vertex_faces(self, v) -> np.ndarray:
        """The faces (k,) containing vertex ``v``, in increasing order."""
        v = as_index(v, self.n, name="v")
        return self.corner_face[self.corner_ptr[v]:self.corner_ptr[v + 1]]

    def fan(self, v):
        """Ordered faces around vertex ``v`` (a manifold vertex).

        Returns
        -------
        fan : list of (face, first, second)
            Consecutive entries share the edge ``(v, second)`` = ``(v, next first)``;
            ``first``/``second`` are the other two vertices of the face, so the
            wedge of the face at ``v`` goes from edge ``(v, first)`` to edge
            ``(v, second)``.  For a boundary vertex the fan starts and ends at
            the boundary edges.
        closed : bool
            False for a boundary vertex.
        """
        v = as_index(v, self.n, name="v")
        if v in self._fans:
            return self._fans[v]
        F = self.F
        f0 = int(self.vertex_face[v])
        if f0 < 0:
            raise ValueError(f"v: vertex {v} is not referenced by any face; expected a vertex of the mesh")
        closed = not self.boundary[v]
        if not closed:  # rotate backwards to the boundary face
            f, c = f0, int(np.flatnonzero(F[f0] == v)[0])
            first = int(F[f, (c + 1) % 3])
            for _ in range(F.shape[0] + 1):
                # face across edge (v, first) is opposite the third vertex
                third_corner = int(np.flatnonzero((F[f] != v) & (F[f] != first))[0])
                g = int(self.neighbors[f, third_corner])
                if g < 0:
                    break
                f = g
                first = int(F[g][(F[g] != v) & (F[g] != first)][0])
            # f now has a boundary edge (v, first): its wedge starts there
            f0 = f
            start_first = first
        else:
            c = int(np.flatnonzero(F[f0] == v)[0])
            start_first = int(F[f0, (c + 1) % 3])
        fan = []
        f, first = f0, start_first
        for _ in range(F.shape[0] + 1):
            second = int(F[f][(F[f] != v) & (F[f] != first)][0])
            fan.append((f, first, second))
            third_corner = int(np.flatnonzero(F[f] == first)[0])   # corner opposite edge (v, second)
            g = int(self.neighbors[f, third_corner])
            if g < 0 or g == f0:
                break
            f, first = g, second
        self._fans[v] = (fan, closed)
        return fan, closed

    def sources(self, sources, V, F, *, name: str = "sources"):
        """Sources as ``(faces (k,), bary (k, 3), positions (k, 3))``.

        ``sources``: a vertex index, a MeshPoint or a sequence of them.
        Raises ValueError for an out-of-range vertex or face, a vertex not in
        any face, or an empty list.  (MeshPoint itself rejects barycentric
        coordinates that are negative or do not sum to one.)
        """
        if isinstance(sources, (MeshPoint, numbers.Integral, np.integer)):
            sources = [sources]
        elif isinstance(sources, np.ndarray):
            if sources.dtype.kind not in "iu":
                raise ValueError(f"{name}: expected vertex indices (integers) or MeshPoints, "
                                 f"got an array of dtype {sources.dtype}")
            sources = sources.ravel().tolist()
        else:
            try:
                sources = list(sources)
            except TypeError:
                raise ValueError(f"{name}: expected a vertex index, a MeshPoint or a sequence of them, "
                                 f"got {type(sources).__name__}") from None
        if not sources:
            raise ValueError(f"{name}: is empty; expected at least one vertex index or MeshPoint")
        faces = np.empty(len(sources), dtype=np.int64)
        bary = np.zeros((len(sources), 3))
        for k, s in enumerate(sources):
            if isinstance(s, MeshPoint):
                faces[k] = as_index(s.face, self.m, name=f"{name}: MeshPoint.face")
                bary[k] = s.bary
            else:
                v = as_index(s, self.n, name=f"{name}: vertex")
                if self.vertex_face[v] < 0:
                    raise ValueError(f"{name}: vertex {v} is not referenced by any face")
                faces[k] = self.vertex_face[v]
                bary[k, self.vertex_corner[v]] = 1.0
        pos = np.einsum("ki,kij->kj", bary, V[F[faces]])
        return faces, bary, pos


def prepare_mesh(V, F, *, name: str = "F", vertex_manifold: bool = False, edge_manifold: bool = True):
    """Validate ``(V, F)``, reject non-manifold input and return ``(V, F, MeshTopology)``.

    With ``edge_manifold=True`` (default) edges shared by more than two faces
    are rejected (the message names :func:`geomlab.mesh.make_manifold`);
    ``edge_manifold=False`` accepts any triangle mesh (per-face algorithms:
    heat, fast marching).  With ``vertex_manifold=True`` pinched vertices are
    rejected too (via :func:`geomlab.mesh.check_manifold`).
    """
    V, F = check_mesh(V, F)
    topo = MeshTopology(F, V.shape[0], manifold=False, V=V)
    bad = topo.edges[topo.count > 2] if edge_manifold else topo.edges[:0]
    if len(bad):
        raise ValueError(f"{name}: non-manifold edge(s) {bad[:10].tolist()} (with "
                         f"{topo.count[topo.count > 2][:10].tolist()} faces); expected a manifold "
                         "triangle mesh with at most 2 faces per edge (repair it with "
                         "geomlab.mesh.make_manifold)")
    if vertex_manifold:
        check_manifold(F, name=name)
    return V, F, topo
