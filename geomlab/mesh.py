"""Mesh topology: edges, boundary, components, manifoldness, orientation, Euler characteristic (§2.1).

Everything here works on the face array ``F`` alone (connectivity, §2.1.3)
and is vectorized: edges are found by sorting/``np.unique`` on integer keys,
components with :func:`scipy.sparse.csgraph.connected_components`.  Every
function runs in :math:`O(m \\log m)` for ``m`` faces.

Edge indexing (used by :mod:`geomlab.adjacency` and :mod:`geomlab.halfedge`)
---------------------------------------------------------------------------
``edges(F)`` lists the unique undirected edges as rows ``(i, j)`` with
``i < j``, sorted lexicographically.  Edge ``k`` of the mesh is row ``k``.
Face ``f`` has the edges ``(F[f,0], F[f,1])``, ``(F[f,1], F[f,2])``,
``(F[f,2], F[f,0])``; :func:`face_edges` gives their indices.

Vertices that no face references (unreferenced vertices) are ignored by the
topological counts: :func:`euler_characteristic` counts only the vertices
that ``F`` uses.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components as _cc

from ._validate import as_faces, check_mesh
from .accel import compiled, numba_available

#: appended to every message refusing a non-manifold mesh
_REPAIR = "repair it with geomlab.mesh.make_manifold(V, F)"

__all__ = [
    "edges", "face_edges", "edge_face_counts", "boundary_edges", "boundary_vertices", "boundary_loops",
    "connected_components", "nonmanifold_edges", "nonmanifold_vertices",
    "is_edge_manifold", "is_vertex_manifold", "check_manifold", "inconsistent_edges",
    "is_oriented", "is_orientable",
    "orient", "euler_characteristic", "genus", "topology", "make_manifold", "split_components",
]


# ----------------------------------------------------------------------------- edges

def _faces(F) -> np.ndarray:
    return as_faces(F)


def edge_map(F: np.ndarray):
    """Unique edges ``E`` (e, 2) and per-face edge ids ``fe`` (m, 3) of a validated ``F`` (§2.1.3).

    :func:`edges` and :func:`face_edges` in one pass (``fe[f, k]`` is the edge
    ``(F[f, k], F[f, k+1])``).  The ``*_from_edge_map`` functions take its output, so a
    caller that needs several of them (:mod:`geomlab.halfedge`, :mod:`geomlab.parametrization`)
    sorts the edges once.  ``F`` must already be validated (:func:`geomlab._validate.as_faces`).
    """
    m = F.shape[0]
    n = int(F.max()) + 1
    a = F.ravel()                                   # corner k of face f: F[f, k]
    b = F[:, [1, 2, 0]].ravel()                     # next corner
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    keys = lo * n + hi
    # np.unique(keys, return_inverse=True) as one argsort + mask (the same arrays; several times
    # faster); equal keys get one id, so the sort need not be stable (quicksort: 1.6x on the bunny)
    order = np.argsort(keys)
    ks = keys[order]
    new = np.empty(ks.size, dtype=bool)
    new[:1] = True
    np.not_equal(ks[1:], ks[:-1], out=new[1:])
    uniq = ks[new]
    inv = np.empty(ks.size, dtype=np.intp)
    inv[order] = np.cumsum(new) - 1
    E = np.stack([uniq // n, uniq % n], axis=1)
    return E, inv.reshape(m, 3)


def edges(F) -> np.ndarray:
    """Unique undirected edges of a triangle mesh (§2.1.3).

    Parameters
    ----------
    F : (m, 3) array_like of int
        Triangles.

    Returns
    -------
    E : (e, 2) ndarray of int64
        Rows ``(i, j)`` with ``i < j``, sorted lexicographically (a
        deterministic order shared by the whole library).

    Raises
    ------
    ValueError
        If ``F`` is not a valid (m, 3) integer face array.

    Notes
    -----
    :math:`E = \\{\\{i, j\\} : i, j \\text{ consecutive in some face}\\}`;
    found by sorting the :math:`3m` integer keys :math:`\\min(i,j)\\,n + \\max(i,j)`.

    References
    ----------
    M. Botsch et al., *Polygon Mesh Processing*, AK Peters 2010, §2.1.

    Examples
    --------
    >>> edges([[0, 1, 2], [0, 2, 3]]).tolist()
    [[0, 1], [0, 2], [0, 3], [1, 2], [2, 3]]
    """
    return edge_map(_faces(F))[0]


def face_edges(F) -> np.ndarray:
    """Edge indices of every face (FE relation, §2.3.3).

    Parameters
    ----------
    F : (m, 3) array_like of int

    Returns
    -------
    FE : (m, 3) ndarray of int64
        ``FE[f, k]`` is the row of :func:`edges` joining ``F[f, k]`` and ``F[f, (k+1) % 3]``.

    Examples
    --------
    >>> face_edges([[0, 1, 2], [0, 2, 3]]).tolist()
    [[0, 3, 1], [1, 4, 2]]
    """
    return edge_map(_faces(F))[1]


def edge_face_counts(F) -> np.ndarray:
    """Number of faces incident to each edge of :func:`edges`, shape (e,).

    Examples
    --------
    >>> edge_face_counts([[0, 1, 2], [0, 2, 3]]).tolist()
    [1, 2, 1, 1, 1]
    """
    F = _faces(F)
    E, fe = edge_map(F)
    return np.bincount(fe.ravel(), minlength=E.shape[0])


def boundary_edges(F) -> np.ndarray:
    """Edges with exactly one incident face (§2.1.2).

    Parameters
    ----------
    F : (m, 3) array_like of int

    Returns
    -------
    B : (b, 2) ndarray of int64
        Boundary edges, sorted rows ``i < j`` in the order of :func:`edges`.
        Empty (0, 2) for a closed (watertight) mesh.

    Notes
    -----
    :math:`\\partial M = \\{e \\in E : |\\{f \\ni e\\}| = 1\\}`.

    Examples
    --------
    >>> boundary_edges([[0, 1, 2], [0, 2, 3]]).tolist()
    [[0, 1], [0, 3], [1, 2], [2, 3]]
    """
    F = _faces(F)
    E, fe = edge_map(F)
    cnt = np.bincount(fe.ravel(), minlength=E.shape[0])
    return E[cnt == 1]


def boundary_vertices(F, *, n_vertices: int | None = None) -> np.ndarray:
    """Boolean mask of the vertices on a boundary edge (§2.1.2).

    Parameters
    ----------
    F : (m, 3) array_like of int
    n_vertices : int, optional
        Length of the mask (default ``F.max() + 1``).

    Returns
    -------
    mask : (n,) ndarray of bool
        ``True`` at the endpoints of :func:`boundary_edges`; use
        ``np.flatnonzero(mask)`` for indices.

    Examples
    --------
    >>> boundary_vertices([[0, 1, 2], [1, 3, 2], [0, 2, 4]], n_vertices=6).tolist()
    [True, True, True, True, True, False]
    """
    F = _faces(F)
    n = int(F.max()) + 1 if n_vertices is None else int(n_vertices)
    if n < int(F.max()) + 1:
        raise ValueError(f"n_vertices: {n} is smaller than the largest vertex index + 1 ({int(F.max()) + 1})")
    mask = np.zeros(n, dtype=bool)
    mask[boundary_edges(F).ravel()] = True
    return mask


def directed_boundary(F: np.ndarray):
    """Boundary half-edges ``(a, b)`` (two (k,) int64 arrays) as traversed by their face, of a validated ``F``."""
    return directed_boundary_from_edge_map(F, *edge_map(F))


def directed_boundary_from_edge_map(F, E, fe):
    """:func:`directed_boundary` ``(F)`` from the output ``E, fe`` of :func:`edge_map`."""
    cnt = np.bincount(fe.ravel(), minlength=E.shape[0])
    mask = (cnt == 1)[fe.ravel()]
    a = F.ravel()[mask]
    b = F[:, [1, 2, 0]].ravel()[mask]
    return a, b


def boundary_loops(F) -> list[np.ndarray]:
    """Boundary loops as ordered vertex cycles, oriented like the faces (§2.1.8).

    Parameters
    ----------
    F : (m, 3) array_like of int

    Returns
    -------
    loops : list of (k_i,) ndarray of int64
        One array per boundary loop; consecutive entries (and last -> first)
        are boundary edges.  If the faces are consistently oriented, each
        loop is traversed in the direction of its face's half-edges (the
        surface lies to the left, seen from outside).  Loops start at their
        smallest vertex and are sorted by it (loops through the same pinched
        vertex in the order of its fans).  Empty list for a closed mesh.
        A loop passes through a pinched boundary vertex once per fan it
        leaves there, so a vertex may appear in two loops (two holes touching
        at it) or twice in one loop.

    Raises
    ------
    ValueError
        If an edge has more than two faces (named; repair with
        :func:`make_manifold`).

    Notes
    -----
    In a manifold, consistently oriented mesh every boundary vertex has
    exactly one outgoing and one incoming boundary half-edge, so
    ``succ[a] = b`` is a permutation of the boundary vertices; its cycles are
    the loops.  At a *pinched* boundary vertex (two holes touching at it, as
    on a textured scan whose seams are split) several boundary half-edges
    leave the vertex; the successor of ``a -> b`` is then the one reached by
    rotating around ``b`` through the faces of the same fan, which is the
    boundary half-edge leaving ``b``'s copy in :func:`make_manifold` (the
    loops are computed on the fan-split mesh and mapped back).  Positions
    along each cycle are found by pointer doubling (:math:`O(b \\log b)`, no
    Python loop).  For inconsistently oriented input (e.g. a Möbius strip)
    the loops are walked along the undirected boundary graph instead.

    The number of loops is the ``b`` of :func:`topology`; the vertices on
    them are :func:`boundary_vertices`.

    Examples
    --------
    >>> [l.tolist() for l in boundary_loops([[0, 1, 2], [0, 2, 3]])]
    [[0, 1, 2, 3]]
    >>> [l.tolist() for l in boundary_loops([[0, 1, 2], [0, 3, 4]])]    # bow tie: two loops
    [[0, 1, 2], [0, 3, 4]]
    """
    F = _faces(F)
    return boundary_loops_from_edge_map(F, *edge_map(F))


def boundary_loops_from_edge_map(F, E, fe) -> list[np.ndarray]:
    """:func:`boundary_loops` ``(F)`` from the output ``E, fe`` of :func:`edge_map` (same loops and messages)."""
    cnt = np.bincount(fe.ravel(), minlength=E.shape[0])
    if np.any(cnt > 2):
        bad = E[cnt > 2]
        raise ValueError(f"F: non-manifold edge(s) {bad[:5].tolist()} have more than two faces; "
                         "boundary loops need an edge-manifold mesh; " + _REPAIR)
    side = (cnt == 1)[fe.ravel()]                       # boundary sides (face half-edges)
    if not side.any():
        return []
    n = int(F.max()) + 1
    a, b = F.ravel()[side], F[:, [1, 2, 0]].ravel()[side]
    deg = np.bincount(np.concatenate([a, b]), minlength=n)
    if np.any(deg > 2):                                 # pinched boundary vertex: follow the fans
        s, t, fwd = _glued_sides(F, fe, cnt)
        F2, parent = _split_by_fans(F, _fan_labels(F, s, t, fwd), n)
        a, b = F2.ravel()[side], F2[:, [1, 2, 0]].ravel()[side]
    else:
        parent = np.arange(n, dtype=np.int64)
    n2 = parent.size
    out_deg = np.bincount(a, minlength=n2)
    if np.any(out_deg > 1):                          # inconsistent orientation: walk undirected
        return [parent[x] for x in _walk_undirected(a, b)]
    key = parent * n2 + np.arange(n2)                # smallest original vertex, then copy
    succ = np.arange(n2)
    succ[a] = b
    starts = a[np.argsort(key[a])]                   # every loop starts at its smallest key
    walk = compiled(_trace_cycles) if numba_available() else _trace_cycles
    flat, cuts = walk(succ, starts)
    return [np.ascontiguousarray(parent[flat[cuts[k]:cuts[k + 1]]]) for k in range(cuts.size - 1)]


def _trace_cycles(succ, starts):
    """The cycles of the permutation ``succ`` through ``starts``, each from its first vertex in
    ``starts``, in that order: ``flat[cuts[k]:cuts[k + 1]]`` is cycle k.  Plain Python, compiled
    by :func:`geomlab.accel.compiled` when numba is there (one step per boundary vertex)."""
    seen = np.zeros(succ.size, dtype=np.bool_)
    flat = np.empty(starts.size, dtype=np.int64)
    cuts = np.empty(starts.size + 1, dtype=np.int64)
    k = 0
    c = 0
    for s in starts:
        if seen[s]:
            continue
        cuts[c] = k
        c += 1
        v = s
        while not seen[v] and k < flat.size:
            seen[v] = True
            flat[k] = v
            k += 1
            v = succ[v]
    cuts[c] = k
    return flat[:k], cuts[:c + 1]


def _count_boundary_loops(F, E, fe) -> int:
    """Number of boundary loops = components of the boundary graph (manifold input)."""
    cnt = np.bincount(fe.ravel(), minlength=E.shape[0])
    B = E[cnt == 1]
    if B.shape[0] == 0:
        return 0
    verts, inv = np.unique(B, return_inverse=True)
    inv = inv.reshape(-1, 2)
    G = sp.csr_matrix((np.ones(B.shape[0]), (inv[:, 0], inv[:, 1])), shape=(verts.size,) * 2)
    return int(_cc(G, directed=False)[0])


def _walk_undirected(a, b) -> list[np.ndarray]:
    nbrs: dict[int, list[int]] = {}
    for x, y in zip(a.tolist(), b.tolist()):
        nbrs.setdefault(x, []).append(y)
        nbrs.setdefault(y, []).append(x)
    seen: set[int] = set()
    loops = []
    for s in sorted(nbrs):
        if s in seen:
            continue
        loop, prev, cur = [s], -1, s
        seen.add(s)
        for _ in range(len(nbrs)):
            n0, n1 = nbrs[cur]
            nxt = n0 if n0 != prev else n1
            if nxt == s:
                break
            loop.append(nxt)
            seen.add(nxt)
            prev, cur = cur, nxt
        loops.append(np.array(loop, dtype=np.int64))
    return loops


# ----------------------------------------------------------------------------- components

def _face_edge_graph(fe: np.ndarray, n_edges: int) -> sp.csr_matrix:
    """The faces and edges as one graph (faces 0..m-1, edge e as node m + e), an arc from every
    face to its three edges: two faces are in one weak component iff a chain of shared edges joins
    them (all the faces of a non-manifold edge too).  Built as CSR directly (no sort)."""
    m = fe.shape[0]
    indptr = np.concatenate([np.arange(0, 3 * m + 1, 3), np.full(n_edges, 3 * m)])
    return sp.csr_matrix((np.ones(3 * m), m + fe.ravel(), indptr), shape=(m + n_edges,) * 2)


def connected_components(F):
    """Connected components of the faces (through shared edges) (§2.1.8, c).

    Parameters
    ----------
    F : (m, 3) array_like of int

    Returns
    -------
    count : int
        Number of components ``c``.
    labels : (m,) ndarray of int64
        Component of every face, numbered in order of first appearance.

    Notes
    -----
    Faces that touch only at a vertex are in different components (they are
    connected through a non-manifold vertex, which :func:`nonmanifold_vertices`
    reports).  Uses :func:`scipy.sparse.csgraph.connected_components` on the
    face-edge incidence graph (faces joined through their edges).

    Examples
    --------
    >>> c, lab = connected_components([[0, 1, 2], [3, 4, 5], [0, 2, 6]])
    >>> c, lab.tolist()
    (2, [0, 1, 0])
    """
    F = _faces(F)
    E, fe = edge_map(F)
    return components_from_edge_map(F, fe, E.shape[0])


def components_from_edge_map(F, fe, n_edges):
    """:func:`connected_components` ``(F)`` from the face edge ids ``fe`` of :func:`edge_map`."""
    if numba_available():                            # union-find over the faces of every edge
        c, lab = compiled(_face_components)(np.ascontiguousarray(fe, dtype=np.int64), int(n_edges))
        return int(c), lab
    c, lab = _cc(_face_edge_graph(fe, n_edges), directed=True, connection="weak")
    lab = lab[:fe.shape[0]]                          # the faces' labels (every edge joins a face)
    if c == 1:                                       # one component: every label is 0 (no renumbering)
        return 1, np.zeros(lab.size, dtype=np.int64)
    # renumber in order of first appearance (deterministic, independent of scipy internals)
    _, first = np.unique(lab, return_index=True)
    rank = np.empty(c, dtype=np.int64)
    rank[np.argsort(first)] = np.arange(c)
    return int(c), rank[lab].astype(np.int64)



def _face_components(fe, n_edges):
    """``(c, labels)`` of :func:`components_from_edge_map` by union-find (the compiled twin of its
    scipy path, which a test compares with it): faces sharing an edge are joined, and the
    components are numbered in order of first appearance."""
    m = fe.shape[0]
    root = np.arange(m)
    first = np.full(n_edges, -1, dtype=np.int64)      # the first face met on every edge
    for f in range(m):
        for k in range(3):
            e = fe[f, k]
            g = first[e]
            if g < 0:
                first[e] = f
                continue
            a = f                                      # find both roots (path halving), join them
            while root[a] != a:
                root[a] = root[root[a]]
                a = root[a]
            while root[g] != g:
                root[g] = root[root[g]]
                g = root[g]
            if a < g:
                root[g] = a
            elif g < a:
                root[a] = g
    rank = np.full(m, -1, dtype=np.int64)
    labels = np.empty(m, dtype=np.int64)
    c = 0
    for f in range(m):
        r = f
        while root[r] != r:
            r = root[r]
        if rank[r] < 0:
            rank[r] = c
            c += 1
        labels[f] = rank[r]
    return c, labels


def split_components(V, F):
    """The connected components of a mesh as separate, compacted meshes (§2.1.8).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int

    Returns
    -------
    parts : list of tuples ``(Vi, Fi, vertices, faces)``
        One per component of :func:`connected_components`, in its order:
        ``Vi`` (n_i, 3) float64 the positions ``V[vertices]``, ``Fi``
        (m_i, 3) int64 the faces ``F[faces]`` re-indexed into ``Vi``
        (``vertices[Fi] == F[faces]``), ``vertices`` (n_i,) int64 the
        original indices (increasing), ``faces`` (m_i,) int64 the original
        face indices (increasing).  Unreferenced vertices belong to no part.

    Raises
    ------
    ValueError
        If ``V`` or ``F`` is not a valid mesh.

    Notes
    -----
    Components are edge-connected (faces touching only at a vertex are in
    different parts; such a vertex is copied into each part).  Vectorized:
    one sort of the (component, vertex) pairs of all corners.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.arange(18.0).reshape(6, 3)
    >>> [(Fi.tolist(), vi.tolist(), fi.tolist()) for _, Fi, vi, fi in split_components(V, [[3, 4, 5], [0, 1, 2]])]
    [([[0, 1, 2]], [3, 4, 5], [0]), ([[0, 1, 2]], [0, 1, 2], [1])]
    """
    V, F = check_mesh(V, F)
    n, m = V.shape[0], F.shape[0]
    E, fe = edge_map(F)
    c, lab = components_from_edge_map(F, fe, E.shape[0])
    key = np.unique(np.repeat(lab, 3) * n + F.ravel())     # (component, vertex), sorted
    comp_of_key, vert_of_key = np.divmod(key, n)
    vstart = np.searchsorted(comp_of_key, np.arange(c + 1))
    local = np.searchsorted(key, np.repeat(lab, 3) * n + F.ravel()) - vstart[np.repeat(lab, 3)]
    Floc = local.reshape(m, 3)
    forder = np.argsort(lab, kind="stable")
    fstart = np.searchsorted(lab[forder], np.arange(c + 1))
    parts = []
    for k in range(c):
        faces = forder[fstart[k]:fstart[k + 1]]
        verts = vert_of_key[vstart[k]:vstart[k + 1]]
        parts.append((V[verts], np.ascontiguousarray(Floc[faces]), verts.astype(np.int64), faces.astype(np.int64)))
    return parts

# ----------------------------------------------------------------------------- manifoldness

def nonmanifold_edges(F) -> np.ndarray:
    """Edges shared by more than two faces (§2.1.4).

    Parameters
    ----------
    F : (m, 3) array_like of int

    Returns
    -------
    E_bad : (k, 2) ndarray of int64
        Offending edges (sorted rows), empty (0, 2) for an edge-manifold mesh.

    Examples
    --------
    >>> nonmanifold_edges([[0, 2, 1], [0, 3, 1], [1, 4, 0]]).tolist()
    [[0, 1]]
    """
    F = _faces(F)
    E, fe = edge_map(F)
    cnt = np.bincount(fe.ravel(), minlength=E.shape[0])
    return E[cnt > 2]


def _fans_per_vertex(F: np.ndarray, fe: np.ndarray, n_edges: int) -> np.ndarray:
    """Number of edge-connected fans of faces around each vertex, shape (n,).

    Fans are the components of the corner graph of :func:`_glued_sides` (the
    faces of an edge with more than two faces are glued in pairs there; such
    vertices are reported by the edge test anyway).
    """
    n = int(F.max()) + 1
    cnt = np.bincount(fe.ravel(), minlength=n_edges)
    lab = _fan_labels(F, *_glued_sides(F, fe, cnt))
    fan_v = np.empty(int(lab.max()) + 1, dtype=np.int64)
    fan_v[lab] = F.ravel()                       # all corners of a fan sit at the same vertex
    return np.bincount(fan_v, minlength=n)


def nonmanifold_vertices(F) -> np.ndarray:
    """Vertices whose link is not a single path or cycle (§2.1.4).

    Parameters
    ----------
    F : (m, 3) array_like of int

    Returns
    -------
    idx : (k,) ndarray of int64
        Sorted indices of the offending vertices: pinched vertices (their
        faces form two or more fans) and endpoints of non-manifold edges.
        Unreferenced vertices are not reported.

    Notes
    -----
    A vertex is manifold iff the faces around it form one fan (closed: a
    disk; open: a half-disk on the boundary).  Fans are the connected
    components of the *corner graph* (corners at the vertex, joined when their
    faces share an edge at it), computed for all vertices at once.

    Examples
    --------
    >>> nonmanifold_vertices([[0, 1, 2], [0, 3, 4]]).tolist()   # two triangles touching at 0
    [0]
    """
    F = _faces(F)
    E, fe = edge_map(F)
    cnt = np.bincount(fe.ravel(), minlength=E.shape[0])
    fans = _fans_per_vertex(F, fe, E.shape[0])
    bad = fans > 1
    bad[E[cnt > 2].ravel()] = True
    return np.flatnonzero(bad).astype(np.int64)


def is_edge_manifold(F) -> bool:
    """True iff every edge has one or two incident faces (§2.1.4).

    Examples
    --------
    >>> is_edge_manifold([[0, 2, 1], [0, 3, 1], [1, 4, 0]])
    False
    """
    return nonmanifold_edges(F).shape[0] == 0


def is_vertex_manifold(F) -> bool:
    """True iff every referenced vertex has a single fan of faces (§2.1.4).

    Examples
    --------
    >>> is_vertex_manifold([[0, 1, 2], [0, 3, 4]])
    False
    """
    return nonmanifold_vertices(F).size == 0


def check_manifold(F, *, name: str = "F") -> np.ndarray:
    """Validate that ``F`` is a manifold triangle mesh (possibly with boundary).

    Parameters
    ----------
    F : (m, 3) array_like of int
    name : str
        Argument name used in the error message.

    Returns
    -------
    F : (m, 3) ndarray of int64
        The validated faces.

    Raises
    ------
    ValueError
        Naming the non-manifold edges (more than two faces) or the
        non-manifold vertices (pinched: several fans), at most 10 of each,
        and the repair, :func:`make_manifold`.  Other modules call this
        function, so its message is the one users see.

    Examples
    --------
    >>> check_manifold([[0, 1, 2], [0, 3, 4]])
    Traceback (most recent call last):
        ...
    ValueError: F: non-manifold vertex/vertices [0] (faces around them form more than one fan); expected a manifold mesh; repair it with geomlab.mesh.make_manifold(V, F)
    """
    F = as_faces(F, name=name)
    check_manifold_from_edge_map(F, *edge_map(F), name=name)
    return F


def check_manifold_from_edge_map(F, E, fe, *, name: str = "F") -> None:
    """:func:`check_manifold` ``(F)`` from the output ``E, fe`` of :func:`edge_map` (same messages)."""
    cnt = np.bincount(fe.ravel(), minlength=E.shape[0])
    if np.any(cnt > 2):
        bad = E[cnt > 2]
        raise ValueError(f"{name}: non-manifold edge(s) {bad[:10].tolist()} "
                         f"(with {cnt[cnt > 2][:10].tolist()} faces); expected at most 2 faces per edge; "
                         + _REPAIR)
    fans = _fans_per_vertex(F, fe, E.shape[0])
    if np.any(fans > 1):
        bad = np.flatnonzero(fans > 1)
        raise ValueError(f"{name}: non-manifold vertex/vertices {bad[:10].tolist()} "
                         "(faces around them form more than one fan); expected a manifold mesh; " + _REPAIR)


# ----------------------------------------------------------------------------- repair


def _glued_sides(F: np.ndarray, fe: np.ndarray, cnt: np.ndarray, cut=None):
    """Pairs ``(s, t)`` of face sides (side ``3 f + k`` = edge ``k`` of face ``f``) that stay glued.

    An edge with two faces glues them; an edge with more faces glues the
    ``r``-th face traversing it low -> high to the ``r``-th face traversing it
    high -> low (in face order); edges flagged in ``cut`` glue nothing.
    """
    side = np.arange(3 * F.shape[0])
    ed = fe.ravel()
    fwd = (F.ravel() < F[:, [1, 2, 0]].ravel()).astype(np.int64)
    c = cnt[ed]
    # edges with two faces: glue (whatever the orientation); their sides are the first and last one
    first = np.full(cnt.size, side.size, dtype=np.int64)
    last = np.full(cnt.size, -1, dtype=np.int64)
    np.minimum.at(first, ed, side)
    np.maximum.at(last, ed, side)
    two = np.flatnonzero((cnt == 2) if cut is None else (cnt == 2) & ~cut)
    s2, t2 = first[two], last[two]
    # edges with more faces: r-th forward with r-th backward
    many = np.flatnonzero((c > 2) if cut is None else (c > 2) & ~cut[ed])
    order = many[np.lexsort((many, fwd[many], ed[many]))]         # by edge, direction, face
    grp = ed[order] * 2 + fwd[order]
    start = np.r_[0, np.flatnonzero(np.diff(grp)) + 1]
    rank = np.arange(order.size) - np.repeat(start, np.diff(np.r_[start, order.size]))
    o2 = np.lexsort((fwd[order], rank, ed[order]))                  # by edge, rank, direction
    so, se, sr = order[o2], ed[order][o2], rank[o2]
    pair = np.flatnonzero((se[1:] == se[:-1]) & (sr[1:] == sr[:-1]))
    s = np.concatenate([s2, so[pair]])
    t = np.concatenate([t2, so[pair + 1]])
    return s, t, fwd


def _fan_labels(F: np.ndarray, s: np.ndarray, t: np.ndarray, fwd: np.ndarray):
    """Fan label of every corner (3 m,): components of the corner graph of the glued sides."""
    m = F.shape[0]
    nxt = np.array([1, 2, 0])
    f_s, k_s = np.divmod(s, 3)
    f_t, k_t = np.divmod(t, 3)
    # corner of a side at the low / high end of its edge
    lo_s = 3 * f_s + np.where(fwd[s] == 1, k_s, nxt[k_s])
    hi_s = 3 * f_s + np.where(fwd[s] == 1, nxt[k_s], k_s)
    lo_t = 3 * f_t + np.where(fwd[t] == 1, k_t, nxt[k_t])
    hi_t = 3 * f_t + np.where(fwd[t] == 1, nxt[k_t], k_t)
    r = np.concatenate([lo_s, hi_s])
    c = np.concatenate([lo_t, hi_t])
    G = sp.csr_matrix((np.ones(r.size, dtype=np.int8), (r, c)), shape=(3 * m, 3 * m))
    return _cc(G, directed=False)[1]


def _split_by_fans(F: np.ndarray, lab: np.ndarray, n: int):
    """One vertex per fan: ``(F2, parent)``; the fan with the smallest corner keeps the vertex index.

    ``lab`` labels the corners with consecutive integers (connected components).
    """
    corner_v = F.ravel()
    k = int(lab.max()) + 1
    first = np.full(k, corner_v.size, dtype=np.int64)
    np.minimum.at(first, lab, np.arange(corner_v.size))      # first corner of every fan
    fan_v = corner_v[first]
    multi = np.flatnonzero(np.bincount(fan_v, minlength=n)[fan_v] > 1)
    if multi.size == 0:
        return F.copy(), np.arange(n, dtype=np.int64)
    order = multi[np.lexsort((first[multi], fan_v[multi]))]  # fans of split vertices, by vertex then corner
    sv = fan_v[order]
    keep = np.r_[True, sv[1:] != sv[:-1]]
    fan_id = fan_v.copy()
    fan_id[order] = np.where(keep, sv, n + np.cumsum(~keep) - 1)
    F2 = fan_id[lab].reshape(F.shape)
    parent = np.concatenate([np.arange(n, dtype=np.int64), sv[~keep]])
    return F2, parent


def _make_manifold_faces(F: np.ndarray, n: int):
    """``(F2, parent)`` of :func:`make_manifold` for validated faces and ``n`` vertices."""
    E, fe = edge_map(F)
    cnt = np.bincount(fe.ravel(), minlength=E.shape[0])
    s, t, fwd = _glued_sides(F, fe, cnt)
    F2, parent = _split_by_fans(F, _fan_labels(F, s, t, fwd), n)
    if np.any(cnt > 2):
        # A fan may come back to a cut edge along another route (e.g. two closed
        # surfaces sharing an edge, paired across): the paired copies still share
        # both endpoints.  Such edges are cut completely (no gluing); then every
        # fan holds at most two of their faces, at its two ends.
        E2, fe2 = edge_map(F2)
        cnt2 = np.bincount(fe2.ravel(), minlength=E2.shape[0])
        still = np.zeros(E.shape[0], dtype=bool)
        still[fe.ravel()[(cnt2 > 2)[fe2.ravel()]]] = True
        if still.any():
            s, t, fwd = _glued_sides(F, fe, cnt, cut=still)
            F2, parent = _split_by_fans(F, _fan_labels(F, s, t, fwd), n)
    return F2, parent


def make_manifold(V, F):
    """Cut non-manifold edges and split non-manifold vertices (§2.1.4).

    Parameters
    ----------
    V : (n, 3) array_like of float
        Vertex positions.
    F : (m, 3) array_like of int
        Triangles.

    Returns
    -------
    V2 : (n2, 3) ndarray of float64
        ``V[parent]``: the original vertices (same indices, unreferenced ones
        included), then the new copies.
    F2 : (m, 3) ndarray of int64
        The same faces in the same order, re-indexed to the copies;
        ``parent[F2] == F``.  :func:`nonmanifold_edges` and
        :func:`nonmanifold_vertices` of ``F2`` are empty.
    parent : (n2,) ndarray of int64
        Original vertex of every vertex of ``V2``: ``parent[:n] = arange(n)``
        and ``parent[n:]`` the vertices that were split (one entry per extra
        copy, sorted by vertex).  A manifold mesh is returned unchanged
        (``parent = arange(n)``).

    Raises
    ------
    ValueError
        If ``V`` or ``F`` is not a valid mesh (shape, dtype, indices).

    Notes
    -----
    Two steps, both on the *face-corner graph* (a node per corner ``(f, k)``):

    1. **Edges with more than two faces are cut.**  The faces of such an edge
       are glued in consistently oriented pairs: the ``r``-th face traversing
       it as ``i -> j`` with the ``r``-th face traversing it as ``j -> i`` (in
       face order), which is what OpenMesh and PMP do when they add the faces
       one by one.  Every further face (a fin, a duplicated face) gets its own
       copy of the edge.  An edge with two faces always glues them.
    2. **Vertices are split per fan.**  Two corners at a vertex are joined when
       their faces are glued along an edge at that vertex; every connected
       component (a *fan*: a disk or a half-disk) gets its own copy of the
       vertex.  This splits pinched vertices (two cones touching at a tip, two
       holes touching at a vertex, a closed surface touching another one) and
       the endpoints of the cut edges.  The fan with the smallest corner keeps
       the original index.

    Cutting can only make the mesh more manifold: no face is removed or
    reoriented, each output edge has one or two faces and each output vertex a
    single fan.  If a fan reaches a cut edge twice (two surfaces sharing an
    edge whose pairs cross), that edge is cut completely.  The topology
    changes as intended: splitting a pinched vertex with ``k`` fans raises
    :math:`\\chi` by ``k - 1``.  Coincident positions are kept (``V2 =
    V[parent]``); to undo texture seams use
    :func:`geomlab.io.merge_duplicate_vertices` instead.  Vectorized with
    sorting and :func:`scipy.sparse.csgraph.connected_components`,
    :math:`O(m \\log m)`.

    References
    ----------
    A. Guéziec, G. Taubin, F. Lazarus, B. Horn, "Cutting and stitching:
    converting sets of polygons to manifold surfaces", *IEEE TVCG* 7(2), 2001.
    OpenMesh ``PolyConnectivity::add_face`` and PMP ``SurfaceMesh::add_face``
    (complex edges/vertices are duplicated, faces glued in opposite pairs).
    M. Botsch et al., *Polygon Mesh Processing*, AK Peters 2010, §2.1.

    Examples
    --------
    Two triangles touching at vertex 0 (a bow-tie) and a fin on edge (0, 1):

    >>> import numpy as np
    >>> V = np.zeros((5, 3))
    >>> V2, F2, parent = make_manifold(V, [[0, 1, 2], [0, 3, 4]])
    >>> F2.tolist(), parent.tolist()
    ([[0, 1, 2], [5, 3, 4]], [0, 1, 2, 3, 4, 0])
    >>> V2, F2, parent = make_manifold(V, [[0, 2, 1], [0, 3, 1], [1, 4, 0]])
    >>> F2.tolist(), parent.tolist()
    ([[0, 2, 1], [5, 3, 6], [1, 4, 0]], [0, 1, 2, 3, 4, 0, 1])
    >>> nonmanifold_edges(F2).shape, nonmanifold_vertices(F2).tolist()
    ((0, 2), [])
    """
    V, F = check_mesh(V, F)
    F2, parent = _make_manifold_faces(F, V.shape[0])
    return V[parent], F2, parent


# ----------------------------------------------------------------------------- orientation

def _orientation_cover(F: np.ndarray, name: str = "F", em=None):
    """Labels of the orientation double cover: (plus_label (m,), minus_label (m,), fe, E)."""
    E, fe = edge_map(F) if em is None else em
    cnt = np.bincount(fe.ravel(), minlength=E.shape[0])
    if np.any(cnt > 2):
        raise ValueError(f"{name}: non-manifold edge(s) {E[cnt > 2][:10].tolist()}; "
                         "orientation is defined for edge-manifold meshes (<= 2 faces per edge); " + _REPAIR)
    m = F.shape[0]
    face = np.repeat(np.arange(m), 3)
    forward = (F.ravel() < F[:, [1, 2, 0]].ravel())          # traverses edge as (lo, hi)?
    order = np.argsort(fe.ravel(), kind="stable")
    es, fs, ds = fe.ravel()[order], face[order], forward[order]
    pair = np.flatnonzero(es[1:] == es[:-1])
    f, g = fs[pair], fs[pair + 1]
    consistent = ds[pair] != ds[pair + 1]                      # opposite directions: consistent
    # nodes: f (face kept) and f + m (face flipped)
    r = np.concatenate([np.where(consistent, f, f), np.where(consistent, f + m, f + m)])
    c = np.concatenate([np.where(consistent, g, g + m), np.where(consistent, g + m, g)])
    G = sp.csr_matrix((np.ones(r.size), (r, c)), shape=(2 * m, 2 * m))
    _, lab = _cc(G, directed=False)
    return lab[:m], lab[m:], fe, E


def inconsistent_edges(F) -> np.ndarray:
    """Interior edges traversed in the *same* direction by both of their faces (§2.1.6).

    Parameters
    ----------
    F : (m, 3) array_like of int

    Returns
    -------
    E_bad : (k, 2) ndarray of int64
        Sorted rows; empty iff the mesh is consistently oriented (edges with
        more than two faces are not considered, see :func:`nonmanifold_edges`).

    Examples
    --------
    >>> inconsistent_edges([[0, 1, 2], [0, 1, 3]]).tolist()
    [[0, 1]]
    """
    F = _faces(F)
    return inconsistent_edges_from_edge_map(F, *edge_map(F))


def inconsistent_edges_from_edge_map(F, E, fe):
    """:func:`inconsistent_edges` ``(F)`` from the output ``E, fe`` of :func:`edge_map`."""
    cnt = np.bincount(fe.ravel(), minlength=E.shape[0])
    forward = (F.ravel() < F[:, [1, 2, 0]].ravel()).astype(np.int64)
    n_fwd = np.bincount(fe.ravel(), weights=forward, minlength=E.shape[0])
    bad = (cnt == 2) & (n_fwd != 1)
    return E[bad]


def is_oriented(F) -> bool:
    """True iff every interior edge is traversed in opposite directions by its two faces (§2.1.6).

    Examples
    --------
    >>> is_oriented([[0, 1, 2], [1, 0, 3]]), is_oriented([[0, 1, 2], [0, 1, 3]])
    (True, False)
    """
    return inconsistent_edges(F).shape[0] == 0


def is_orientable(F) -> bool:
    """True iff the faces can be oriented consistently (§2.1.6).

    Parameters
    ----------
    F : (m, 3) array_like of int

    Returns
    -------
    bool

    Raises
    ------
    ValueError
        For a non-edge-manifold mesh (names the edges).

    Notes
    -----
    Two faces sharing an edge are consistently oriented iff they traverse the
    edge in opposite directions.  The mesh is orientable iff, in the
    orientation double cover (two copies per face, "kept" and "flipped"),
    no face is connected to its own flipped copy.

    Examples
    --------
    >>> is_orientable([[0, 1, 2], [0, 1, 3]])      # inconsistent but orientable
    True
    """
    F = _faces(F)
    plus, minus, _, _ = _orientation_cover(F)
    return bool(np.all(plus != minus))


def orient(F) -> np.ndarray:
    """Consistently oriented copy of ``F`` (§2.1.6).

    Parameters
    ----------
    F : (m, 3) array_like of int

    Returns
    -------
    F_oriented : (m, 3) ndarray of int64
        Faces flipped (two corners swapped) where needed so that every
        interior edge is traversed in opposite directions by its two faces.
        In each connected component the first face keeps its orientation.

    Raises
    ------
    ValueError
        If a component is non-orientable (names a witness face) or an edge
        has more than two faces.

    Notes
    -----
    Equivalent to a breadth-first search over the faces flipping each
    neighbour that is inconsistent with the face it was reached from;
    computed at once with connected components of the orientation double
    cover.  The orientation of closed components is *not* made outward;
    that needs geometry (e.g. the sign of the enclosed volume).

    Examples
    --------
    >>> orient([[0, 1, 2], [0, 1, 3]]).tolist()
    [[0, 1, 2], [0, 3, 1]]
    """
    F = _faces(F)
    cover = _orientation_cover(F)
    plus, minus = cover[0], cover[1]
    if np.any(plus == minus):
        f = int(np.flatnonzero(plus == minus)[0])
        c, lab = components_from_edge_map(F, cover[2], cover[3].shape[0])
        raise ValueError(f"F: component {int(lab[f])} is not orientable (e.g. face {f} = {F[f].tolist()} "
                         "is reached with both orientations around a closed path, as on a Möbius strip); "
                         "expected an orientable mesh")
    plus, minus, fe, E = cover
    _, lab = components_from_edge_map(F, fe, E.shape[0])
    _, first = np.unique(lab, return_index=True)
    keep_label = plus[first][lab]                   # cover component of the root's "kept" copy
    flip = plus != keep_label
    out = F.copy()
    out[flip] = out[flip][:, [0, 2, 1]]
    return out


# ----------------------------------------------------------------------------- Euler

def euler_characteristic(F) -> int:
    """Euler characteristic :math:`\\chi = v - e + f` (§2.1.8).

    Parameters
    ----------
    F : (m, 3) array_like of int

    Returns
    -------
    chi : int
        With ``v`` the number of vertices referenced by ``F`` (unreferenced
        vertices are ignored), ``e`` the number of unique edges, ``f = m``.

    Notes
    -----
    Euler–Poincaré: for an orientable manifold mesh
    :math:`\\chi = 2(c - g) - b`.

    References
    ----------
    M. Botsch et al., *Polygon Mesh Processing*, §1.3.

    Examples
    --------
    >>> euler_characteristic([[0, 1, 2], [0, 2, 3]])
    1
    """
    F = _faces(F)
    E, _ = edge_map(F)
    v = np.count_nonzero(np.bincount(F.ravel()))        # referenced vertices only
    return int(v - E.shape[0] + F.shape[0])


def topology(F) -> dict:
    """Summary ``{v, e, f, chi, c, b, manifold, orientable, genus}`` of a mesh (§2.1.7–2.1.8).

    ``genus`` is None when it is undefined (non-manifold or non-orientable);
    ``b`` (:func:`boundary_loops`, following the face fans at pinched
    vertices) is None only when an edge has more than two faces.

    Examples
    --------
    >>> t = topology([[0, 1, 2], [0, 2, 3]])
    >>> t["chi"], t["b"], t["genus"]
    (1, 1, 0)
    """
    F = _faces(F)
    E, fe = edge_map(F)
    cnt = np.bincount(fe.ravel(), minlength=E.shape[0])
    v, e, f = int(np.unique(F).size), int(E.shape[0]), int(F.shape[0])
    c, _ = connected_components(F)
    manifold = bool(np.all(cnt <= 2) and np.all(_fans_per_vertex(F, fe, E.shape[0]) <= 1))
    orientable = bool(is_orientable(F)) if np.all(cnt <= 2) else False
    b = len(boundary_loops(F)) if np.all(cnt <= 2) else None          # loops follow the fans
    chi = v - e + f
    g = (2 * c - b - chi) // 2 if (manifold and orientable) else None     # chi = 2(c - g) - b
    return dict(v=v, e=e, f=f, chi=chi, c=c, b=b, manifold=manifold,
                orientable=orientable, genus=g)


def genus(F) -> int:
    """Genus ``g`` from Euler–Poincaré :math:`\\chi = 2(c - g) - b` (§2.1.7–2.1.8).

    Parameters
    ----------
    F : (m, 3) array_like of int

    Returns
    -------
    g : int
        Total genus (sum over the components): :math:`g = (2c - b - \\chi)/2`.

    Raises
    ------
    ValueError
        If the mesh is non-manifold (names the elements) or non-orientable
        (the formula holds for orientable surfaces only).

    Notes
    -----
    ``c`` connected components, ``b`` boundary loops.  A torus has
    :math:`\\chi = 0, c = 1, b = 0 \\Rightarrow g = 1`.

    References
    ----------
    M. Botsch et al., *Polygon Mesh Processing*, §1.3, eq. (1.2).

    Examples
    --------
    >>> genus([[0, 1, 2], [0, 2, 3]])
    0
    """
    F = _faces(F)
    em = edge_map(F)
    check_manifold_from_edge_map(F, *em)
    plus, minus, fe, E = _orientation_cover(F, em=em)
    if np.any(plus == minus):
        f = int(np.flatnonzero(plus == minus)[0])
        raise ValueError(f"F: the mesh is non-orientable (witness face {f}); the genus formula "
                         "chi = 2(c - g) - b holds for orientable meshes only")
    chi = int(np.count_nonzero(np.bincount(F.ravel())) - E.shape[0] + F.shape[0])
    c, _ = components_from_edge_map(F, fe, E.shape[0])
    b = _count_boundary_loops(F, E, fe)
    twice = 2 * c - b - chi
    return int(twice // 2)
