"""The seven local editing operators of §2.2 on a :class:`~geomlab.halfedge.HalfEdgeMesh`.

Every operator takes a mesh and an element, checks that the operation is
legal (``ValueError`` explaining why not), and returns a **new** mesh; the
argument is never modified.  Elements are vertex indices, edge indices (rows
of :func:`geomlab.mesh.edges`, half-edges ``2e``/``2e+1``) or face indices.
New vertices get the index ``n`` (appended); a removed vertex is deleted and
the indices above it shift down by one.  New faces are appended, removed
faces deleted.

Change of ``(v, e, f)`` and of :math:`\\chi = v - e + f` (§2.2, boundary cases §2.2.4)

====================  ==================  ==================  ============
operator              interior            boundary            :math:`\\Delta\\chi`
====================  ==================  ==================  ============
triangle_split        (+1, +3, +2)        —                   0
edge_split            (+1, +3, +2)        (+1, +2, +1)        0
vertex_split          (+1, +3, +2)        (+1, +2, +1) [#]_   0
edge_collapse         (−1, −3, −2)        (−1, −2, −1)        0
edge_merge            (−1, −3, −2)        (−1, −2, −1)        0
delete_vertex         (−1, −3, −2)        (−1, −2, −1)        0
edge_swap             (0, 0, 0)           refused             0
====================  ==================  ==================  ============

.. [#] boundary vertex split with one of the two cut edges replaced by the
   boundary (``a`` or ``b`` None); inverse of a boundary edge collapse.

All operators preserve :math:`\\chi` (they are local and do not change the
topology); this is what the tests check on random sequences of edits.

Implementation: the legality test and the local change use the half-edge
queries (one-ring, twin, next); the new mesh is then assembled from the
edited face list with the vectorized :meth:`HalfEdgeMesh.from_faces`, which
re-validates it.  A persistent (copying) operator costs :math:`O(m \\log m)`
anyway, so this keeps every operator short and obviously correct; an in-place
implementation would rewrite only :math:`O(1)` pointers.

References
----------
M. Botsch, L. Kobbelt, M. Pauly, P. Alliez, B. Lévy, *Polygon Mesh
Processing*, AK Peters 2010, §2 and §7.
T. K. Dey, H. Edelsbrunner, S. Guha, D. V. Nekhayev, "Topology preserving
edge contraction", Publ. Inst. Math. (Beograd) 66 (1999) — the link condition.
H. Hoppe et al., "Mesh optimization", SIGGRAPH 1993 — edge collapse/split/swap.
"""
from __future__ import annotations

import numpy as np

from typing import TYPE_CHECKING

from ._validate import as_index, as_points

if TYPE_CHECKING:                       # for the annotations only: halfedge imports this module
    from .halfedge import HalfEdgeMesh

__all__ = ["OPERATORS", "DELTAS", "triangle_split", "edge_split", "vertex_split", "edge_collapse",
           "edge_merge", "delete_vertex", "edge_swap", "link_condition", "apply"]

#: element kind each operator acts on
OPERATORS = {"triangle_split": "face", "edge_split": "edge", "vertex_split": "vertex",
             "edge_collapse": "edge", "edge_merge": "vertex", "delete_vertex": "vertex",
             "edge_swap": "edge"}

#: (dv, de, df) for (interior, boundary) application; None: not applicable
DELTAS = {"triangle_split": ((1, 3, 2), None), "edge_split": ((1, 3, 2), (1, 2, 1)),
          "vertex_split": ((1, 3, 2), (1, 2, 1)), "edge_collapse": ((-1, -3, -2), (-1, -2, -1)),
          "edge_merge": ((-1, -3, -2), (-1, -2, -1)), "delete_vertex": ((-1, -3, -2), (-1, -2, -1)),
          "edge_swap": ((0, 0, 0), None)}


#: what the operators use of a mesh: the half-edge arrays, the queries and the rebuild
_HALFEDGE_API = ("V", "to", "twin", "next", "face", "vertex_halfedge", "one_ring", "to_faces", "from_faces")


def _mesh(hm) -> HalfEdgeMesh:
    """``hm`` if it is a :class:`~geomlab.halfedge.HalfEdgeMesh` (anything with its arrays and queries).

    Checked by the attributes used, not by class: :mod:`geomlab.halfedge` offers these
    operators as methods, so this module cannot import it (that would be an import cycle).
    """
    if not all(hasattr(hm, a) for a in _HALFEDGE_API):
        raise ValueError(f"hm: expected a HalfEdgeMesh, got {type(hm).__name__}")
    return hm


def _point(point, default, name="point") -> np.ndarray:
    if point is None:
        return np.asarray(default, dtype=float)
    p = np.asarray(point)
    if p.shape != (3,):
        raise ValueError(f"{name}: expected a 3D point of shape (3,), got shape {p.shape}")
    return as_points(p[None], name=name, dim=3)[0]


def _rebuild(hm, V, F, op: str) -> HalfEdgeMesh:
    """A new mesh of the class of ``hm`` from the edited faces (re-validated)."""
    try:
        return type(hm).from_faces(F, V)
    except ValueError as exc:                              # safety net: never return a broken mesh
        raise ValueError(f"{op}: the result would not be a valid manifold mesh ({exc})") from None


def _remove_vertex(V, F, w):
    return np.delete(V, w, axis=0), F - (F > w)


def _edge(hm, e, name="e") -> tuple[int, int, int]:
    e = as_index(e, hm.n_edges, name=name)
    h = 2 * e
    return e, h, h + 1


def _vertex(hm, v, name="v") -> int:
    v = as_index(v, hm.V.shape[0], name=name)
    if hm.vertex_halfedge[v] < 0:
        raise ValueError(f"{name}: vertex {v} is isolated (no incident face)")
    return v


# ----------------------------------------------------------------------------- refinement (§2.2.1)

def triangle_split(hm, f, point=None) -> HalfEdgeMesh:
    """Insert a vertex in face ``f`` and connect it to the three corners (§2.2.1).

    Parameters
    ----------
    hm : HalfEdgeMesh
    f : int
        Face index.
    point : (3,) array_like, optional
        Position of the new vertex (default: the centroid).

    Returns
    -------
    HalfEdgeMesh
        New vertex ``n``; face ``f`` becomes ``(a, b, n)``, faces ``(b, c, n)``
        and ``(c, a, n)`` are appended.  :math:`\\Delta(v,e,f) = (+1, +3, +2)`.

    Raises
    ------
    ValueError
        Bad face index or point.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.halfedge import HalfEdgeMesh
    >>> hm = HalfEdgeMesh.from_faces([[0, 1, 2]], np.eye(3))
    >>> hm.triangle_split(0).to_faces().tolist()
    [[0, 1, 3], [1, 2, 3], [2, 0, 3]]
    """
    hm = _mesh(hm)
    f = as_index(f, hm.n_faces, name="f")
    F = hm.to_faces()
    a, b, c = F[f]
    p = _point(point, hm.V[F[f]].mean(axis=0))
    n = hm.V.shape[0]
    F2 = np.concatenate([F, [[b, c, n], [c, a, n]]])
    F2[f] = [a, b, n]
    return _rebuild(hm, np.vstack([hm.V, p]), F2, "triangle_split")


def edge_split(hm, e, point=None) -> HalfEdgeMesh:
    """Insert a vertex on edge ``e`` and connect it to the opposite vertices (§2.2.1, §2.2.4).

    Parameters
    ----------
    hm : HalfEdgeMesh
    e : int
        Edge index (``E[e] = (u, w)``).
    point : (3,) array_like, optional
        Position of the new vertex (default: the edge midpoint).

    Returns
    -------
    HalfEdgeMesh
        Interior edge: the two faces ``(u, w, a)``, ``(w, u, b)`` become four,
        :math:`\\Delta = (+1, +3, +2)`; boundary edge: one face becomes two,
        :math:`\\Delta = (+1, +2, +1)`.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.halfedge import HalfEdgeMesh
    >>> hm = HalfEdgeMesh.from_faces([[0, 1, 2]], np.eye(3))
    >>> hm.edge_split(0).to_faces().tolist()
    [[3, 1, 2], [0, 3, 2]]
    """
    hm = _mesh(hm)
    e, h0, h1 = _edge(hm, e)
    u, w = int(hm.to[h1]), int(hm.to[h0])
    F = hm.to_faces()
    p = _point(point, 0.5 * (hm.V[u] + hm.V[w]))
    n = hm.V.shape[0]
    F2 = F.copy()
    new = []
    for h in (h0, h1):
        f = hm.face[h]
        if f < 0:
            continue
        s, t = hm.to[hm.twin[h]], hm.to[h]                  # half-edge s -> t in face f
        o = hm.to[hm.next[h]]                               # opposite vertex
        F2[f] = [n, t, o]
        new.append([s, n, o])
    F2 = np.concatenate([F2, np.asarray(new, dtype=np.int64).reshape(-1, 3)])
    return _rebuild(hm, np.vstack([hm.V, p]), F2, "edge_split")


def vertex_split(hm, v, a, b, point=None) -> HalfEdgeMesh:
    """Split vertex ``v`` along its edges to ``a`` and ``b`` into two vertices joined by a new edge (§2.2.1).

    Parameters
    ----------
    hm : HalfEdgeMesh
    v : int
        The vertex to split.
    a, b : int or None
        Two distinct neighbours of ``v``.  The faces around ``v`` from ``a``
        to ``b`` in CCW order move to the new vertex ``w``; two new faces
        ``(v, a, w)`` and ``(w, b, v)`` fill the cut.  For a boundary vertex
        ``a`` must precede ``b`` in :meth:`HalfEdgeMesh.one_ring` order, and
        one of them may be None: the cut then runs to the boundary (only one
        new face; inverse of a boundary edge collapse).
    point : (3,) array_like, optional
        Position of ``w`` (default: a quarter of the way from ``v`` towards
        the centroid of the moved neighbours).

    Returns
    -------
    HalfEdgeMesh
        :math:`\\Delta = (+1, +3, +2)`, or :math:`(+1, +2, +1)` with a None.

    Raises
    ------
    ValueError
        ``a``/``b`` not neighbours of ``v``, equal, both None, None at an
        interior vertex, or (boundary) the CCW range from ``a`` to ``b``
        crossing the hole.

    Notes
    -----
    Inverse of :func:`edge_collapse`: collapsing the new edge ``(v, w)``
    restores the mesh (up to vertex numbering).

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.halfedge import HalfEdgeMesh
    >>> V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0.]])
    >>> hm = HalfEdgeMesh.from_faces([[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]], V)
    >>> hm2 = hm.vertex_split(0, 1, 3)
    >>> hm2.n_vertices - hm.n_vertices, hm2.n_edges - hm.n_edges, hm2.n_faces - hm.n_faces
    (1, 3, 2)
    """
    hm = _mesh(hm)
    v = _vertex(hm, v)
    ring = hm.one_ring(v)
    faces = hm.vertex_faces(v)                             # face i lies between ring[i] and ring[i+1]
    bnd = hm.is_boundary_vertex(v)
    if a is None and b is None:
        raise ValueError("a, b: at most one of them may be None")
    if not bnd and (a is None or b is None):
        raise ValueError(f"a, b: vertex {v} is interior; None (cut to the boundary) needs a boundary vertex")

    def pos(x, name):
        x = as_index(x, hm.V.shape[0], name=name)
        hit = np.flatnonzero(ring == x)
        if hit.size == 0:
            raise ValueError(f"{name}: vertex {x} is not a neighbour of {v}; expected one of {ring.tolist()}")
        return x, int(hit[0])

    k = ring.size
    if a is not None:
        a, i = pos(a, "a")
    else:
        i = 0
    if b is not None:
        b, j = pos(b, "b")
    else:
        j = k - 1
    if a is not None and b is not None and a == b:
        raise ValueError(f"a, b: both are vertex {a}; expected two distinct neighbours of {v}")
    if bnd:
        if i >= j:
            raise ValueError(f"a, b: around boundary vertex {v} the neighbours in CCW order are "
                             f"{ring.tolist()}; a must come before b (the cut may not cross the hole)")
        moved = faces[i:j]
    else:
        moved = faces[(i + np.arange((j - i) % k)) % k]
    F = hm.to_faces()
    n = hm.V.shape[0]
    nb = ring[(i + np.arange(((j - i) % k) + 1)) % k] if not bnd else ring[i:j + 1]
    default = hm.V[v] + 0.25 * (hm.V[nb].mean(axis=0) - hm.V[v])
    p = _point(point, default)
    F2 = F.copy()
    sub = F2[moved]
    sub[sub == v] = n
    F2[moved] = sub
    new = []
    if a is not None:
        new.append([v, a, n])
    if b is not None:
        new.append([n, b, v])
    F2 = np.concatenate([F2, np.asarray(new, dtype=np.int64)])
    return _rebuild(hm, np.vstack([hm.V, p]), F2, "vertex_split")


# ----------------------------------------------------------------------------- simplification (§2.2.2)

def link_condition(hm, e) -> tuple[bool, str]:
    """Test whether collapsing edge ``e`` keeps the mesh a manifold (link condition).

    Parameters
    ----------
    hm : HalfEdgeMesh
    e : int

    Returns
    -------
    ok : bool
    reason : str
        Empty if ok, else why not.

    Notes
    -----
    Dey et al.: contracting :math:`uw` preserves the topology iff
    :math:`\\mathrm{Lk}(u) \\cap \\mathrm{Lk}(w) = \\mathrm{Lk}(uw)`, where
    boundaries are handled by coning them to a dummy vertex :math:`\\omega`.
    In practice: the common neighbours of ``u`` and ``w`` are exactly the
    vertices opposite the edge; there is no face ``(u, a, b)`` and
    ``(w, a, b)`` for the opposite vertices ``a, b`` (tetrahedron);
    an interior edge may not join two boundary vertices; and a boundary edge
    may not be the only interior-free side of an isolated triangle.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.halfedge import HalfEdgeMesh
    >>> V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.]])
    >>> tet = HalfEdgeMesh.from_faces([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]], V)
    >>> link_condition(tet, 0)[0]
    False
    """
    hm = _mesh(hm)
    e, h0, h1 = _edge(hm, e)
    u, w = int(hm.to[h1]), int(hm.to[h0])
    opp = [int(hm.to[hm.next[h]]) for h in (h0, h1) if hm.face[h] >= 0]
    common = np.intersect1d(hm.one_ring(u), hm.one_ring(w))
    extra = np.setdiff1d(common, opp)
    if extra.size:
        return False, (f"link condition fails: vertices {u} and {w} have the common neighbour(s) "
                       f"{extra.tolist()} besides the opposite vertices {opp}; the collapse would "
                       "create a non-manifold edge or fold")
    boundary_edge = len(opp) == 1
    if not boundary_edge and hm.is_boundary_vertex(u) and hm.is_boundary_vertex(w):
        return False, (f"link condition fails: interior edge ({u}, {w}) joins two boundary vertices; "
                       "collapsing it would pinch the surface into a non-manifold vertex")
    F = hm.to_faces()
    S = {tuple(sorted(r)) for r in F.tolist()}
    if len(opp) == 2:
        x, y = opp
        if tuple(sorted((u, x, y))) in S and tuple(sorted((w, x, y))) in S:
            return False, (f"link condition fails: faces ({u}, {x}, {y}) and ({w}, {x}, {y}) would "
                           "coincide (tetrahedron-like neighbourhood)")
    else:
        x = opp[0]
        if hm.is_boundary_edge(hm.edge_index(u, x)) and hm.is_boundary_edge(hm.edge_index(w, x)):
            return False, (f"link condition fails: face ({u}, {w}, {x}) is an isolated triangle; "
                           "collapsing its edge would leave a degenerate face")
    if hm.n_faces - len(opp) < 1:
        return False, "collapse would delete every face"
    return True, ""


def edge_collapse(hm, e, point=None) -> HalfEdgeMesh:
    """Collapse edge ``e = (u, w)`` into the single vertex ``u`` (§2.2.2; inverse of vertex split).

    Parameters
    ----------
    hm : HalfEdgeMesh
    e : int
        Edge index; ``E[e] = (u, w)`` with ``u < w``; ``w`` is removed.
    point : (3,) array_like, optional
        New position of ``u`` (default: the edge midpoint).

    Returns
    -------
    HalfEdgeMesh
        The faces of ``e`` disappear; :math:`\\Delta = (-1, -3, -2)` interior,
        :math:`(-1, -2, -1)` boundary edge.  Vertices above ``w`` shift down by one.

    Raises
    ------
    ValueError
        If the link condition fails (see :func:`link_condition`), naming the
        offending vertices.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.halfedge import HalfEdgeMesh
    >>> V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0.]])
    >>> hm = HalfEdgeMesh.from_faces([[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]], V)
    >>> hm.edge_collapse(hm.edge_index(0, 1)).to_faces().tolist()
    [[0, 1, 2], [0, 2, 3]]
    """
    hm = _mesh(hm)
    e, h0, h1 = _edge(hm, e)
    ok, why = link_condition(hm, e)
    if not ok:
        raise ValueError(f"edge_collapse: edge {e}: {why}")
    u, w = int(hm.to[h1]), int(hm.to[h0])
    p = _point(point, 0.5 * (hm.V[u] + hm.V[w]))
    F = hm.to_faces()
    gone = [int(hm.face[h]) for h in (h0, h1) if hm.face[h] >= 0]
    F2 = np.delete(F, gone, axis=0)
    F2[F2 == w] = u
    V2 = hm.V.copy()
    V2[u] = p
    V2, F2 = _remove_vertex(V2, F2, w)
    return _rebuild(hm, V2, F2, "edge_collapse")


def _check_new_edge(hm, x, y, op):
    try:
        hm.edge_index(x, y)
    except ValueError:
        return
    raise ValueError(f"{op}: the edge ({x}, {y}) already exists; the operation would create a duplicate edge")


def edge_merge(hm, v, *, diagonal=None) -> HalfEdgeMesh:
    """Remove a vertex of valence 4 and re-triangulate its quadrilateral (§2.2.2; inverse of edge split).

    Parameters
    ----------
    hm : HalfEdgeMesh
    v : int
        Interior vertex with 4 incident faces, or boundary vertex with 2
        incident faces (boundary case §2.2.4: the two faces become one).
    diagonal : (int, int), optional
        Interior case: two opposite neighbours of ``v`` joined by the new
        edge.  Default: the first diagonal (``ring[0]–ring[2]``, else
        ``ring[1]–ring[3]``) that is not already an edge.

    Returns
    -------
    HalfEdgeMesh
        :math:`\\Delta = (-1, -3, -2)` interior, :math:`(-1, -2, -1)` boundary.

    Raises
    ------
    ValueError
        Wrong valence, a diagonal that is not a pair of opposite neighbours,
        or a new edge that already exists.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.halfedge import HalfEdgeMesh
    >>> V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0.]])
    >>> hm = HalfEdgeMesh.from_faces([[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]], V)
    >>> hm.edge_merge(0).to_faces().tolist()
    [[3, 0, 1], [3, 1, 2]]
    """
    hm = _mesh(hm)
    v = _vertex(hm, v)
    ring = hm.one_ring(v).tolist()
    faces = hm.vertex_faces(v)
    F = hm.to_faces()
    if hm.is_boundary_vertex(v):
        if faces.size != 2:
            raise ValueError(f"edge_merge: boundary vertex {v} has {faces.size} incident faces; "
                             "expected 2 (boundary case of the inverse of edge split)")
        if diagonal is not None:
            raise ValueError("diagonal: not used at a boundary vertex (the new edge is fixed)")
        x, y, z = ring
        _check_new_edge(hm, x, z, "edge_merge")
        new = [[x, y, z]]
    else:
        if faces.size != 4:
            raise ValueError(f"edge_merge: interior vertex {v} has valence {faces.size}; expected 4")
        diags = [(ring[0], ring[2]), (ring[1], ring[3])]
        if diagonal is None:
            for d in diags:
                try:
                    _check_new_edge(hm, *d, "edge_merge")
                    diagonal = d
                    break
                except ValueError:
                    continue
            if diagonal is None:
                raise ValueError(f"edge_merge: both diagonals {diags} of the ring of {v} already exist")
        d = tuple(int(x) for x in diagonal) if np.ndim(diagonal) == 1 and len(diagonal) == 2 else None
        if d is None or (d not in diags and d[::-1] not in diags):
            raise ValueError(f"diagonal: got {diagonal!r}; expected a pair of opposite neighbours of {v}, "
                             f"one of {diags}")
        _check_new_edge(hm, *d, "edge_merge")
        s = ring.index(d[0])
        r = ring[s:] + ring[:s]                              # r[0] and r[2] are the diagonal
        new = [[r[0], r[1], r[2]], [r[0], r[2], r[3]]]
    F2 = np.concatenate([np.delete(F, faces, axis=0), np.asarray(new, dtype=np.int64)])
    V2, F2 = _remove_vertex(hm.V, F2, v)
    return _rebuild(hm, V2, F2, "edge_merge")


def delete_vertex(hm, v) -> HalfEdgeMesh:
    """Remove a vertex of valence 3 and merge its three faces into one (§2.2.2; inverse of triangle split).

    Parameters
    ----------
    hm : HalfEdgeMesh
    v : int
        Interior vertex with 3 incident faces; or (boundary case §2.2.4) a
        boundary vertex with a single incident face, which is removed.

    Returns
    -------
    HalfEdgeMesh
        :math:`\\Delta = (-1, -3, -2)` interior, :math:`(-1, -2, -1)` boundary.

    Raises
    ------
    ValueError
        Wrong valence; the merged triangle already exists (tetrahedron);
        the boundary face is an isolated triangle.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.halfedge import HalfEdgeMesh
    >>> hm = HalfEdgeMesh.from_faces([[0, 1, 2]], np.eye(3)).triangle_split(0)
    >>> hm.delete_vertex(3).to_faces().tolist()
    [[2, 0, 1]]
    """
    hm = _mesh(hm)
    v = _vertex(hm, v)
    ring = hm.one_ring(v).tolist()
    faces = hm.vertex_faces(v)
    F = hm.to_faces()
    if hm.is_boundary_vertex(v):
        if faces.size != 1:
            raise ValueError(f"delete_vertex: boundary vertex {v} has {faces.size} incident faces; "
                             "expected 1 (boundary case) or an interior vertex of valence 3")
        x, y = ring
        if hm.is_boundary_edge(hm.edge_index(x, y)):
            raise ValueError(f"delete_vertex: face {int(faces[0])} is an isolated triangle; "
                             "deleting its vertex would delete the whole component")
        new = np.zeros((0, 3), dtype=np.int64)
    else:
        if faces.size != 3:
            raise ValueError(f"delete_vertex: interior vertex {v} has valence {faces.size}; expected 3")
        key = tuple(sorted(ring))
        if any(tuple(sorted(r)) == key for r in F.tolist()):
            raise ValueError(f"delete_vertex: the triangle {ring} already exists (tetrahedron); "
                             "merging would create a duplicate face")
        new = np.asarray([ring], dtype=np.int64)
    F2 = np.concatenate([np.delete(F, faces, axis=0), new])
    V2, F2 = _remove_vertex(hm.V, F2, v)
    return _rebuild(hm, V2, F2, "delete_vertex")


# ----------------------------------------------------------------------------- neutral (§2.2.3)

def edge_swap(hm, e, *, check_convex=True) -> HalfEdgeMesh:
    """Replace edge ``e`` by the other diagonal of its quadrilateral (§2.2.3).

    Parameters
    ----------
    hm : HalfEdgeMesh
    e : int
        Interior edge ``(u, w)`` with faces ``(u, w, a)`` and ``(w, u, b)``.
    check_convex : bool
        Refuse if the quadrilateral ``u, b, w, a`` (projected on the plane
        orthogonal to the sum of the two face normals) is not strictly convex.

    Returns
    -------
    HalfEdgeMesh
        Faces become ``(u, b, a)`` and ``(b, w, a)`` (same indices);
        :math:`\\Delta = (0, 0, 0)`.

    Raises
    ------
    ValueError
        Boundary edge; the edge ``(a, b)`` already exists; non-convex quadrilateral.

    Notes
    -----
    Convexity test: with :math:`n` the summed face normal and :math:`q_i`
    the quad corners, all :math:`((q_{i+1}-q_i) \\times (q_{i+2}-q_{i+1})) \\cdot n > 0`.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.halfedge import HalfEdgeMesh
    >>> V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.]])
    >>> hm = HalfEdgeMesh.from_faces([[0, 1, 2], [0, 2, 3]], V)
    >>> hm.edge_swap(hm.edge_index(0, 2)).to_faces().tolist()
    [[1, 2, 3], [0, 1, 3]]
    """
    hm = _mesh(hm)
    e, h0, h1 = _edge(hm, e)
    if hm.face[h0] < 0 or hm.face[h1] < 0:
        raise ValueError(f"edge_swap: edge {e} is a boundary edge; only interior edges can be swapped")
    u, w = int(hm.to[h1]), int(hm.to[h0])                  # h0: u -> w
    a = int(hm.to[hm.next[h0]])                            # face (u, w, a)
    b = int(hm.to[hm.next[h1]])                            # face (w, u, b)
    _check_new_edge(hm, a, b, "edge_swap")
    if check_convex:
        Q = hm.V[[u, b, w, a]]
        P = hm.V
        n = np.cross(P[w] - P[u], P[a] - P[u]) + np.cross(P[u] - P[w], P[b] - P[w])
        d1 = np.roll(Q, -1, axis=0) - Q
        turns = np.cross(d1, np.roll(d1, -1, axis=0)) @ n
        scale = np.abs(d1).max() ** 2 * max(np.linalg.norm(n), 1e-300)
        if not np.all(turns > 1e-12 * scale):
            raise ValueError(f"edge_swap: the quadrilateral ({u}, {b}, {w}, {a}) around edge {e} is not "
                             "convex; swapping would fold the triangles")
    F = hm.to_faces()
    F2 = F.copy()
    F2[hm.face[h0]] = [u, b, a]
    F2[hm.face[h1]] = [b, w, a]
    return _rebuild(hm, hm.V, F2, "edge_swap")


def apply(hm, op: str, element, **kw) -> HalfEdgeMesh:
    """Apply operator ``op`` (a key of :data:`OPERATORS`) to ``element``.

    ``vertex_split`` takes ``element = (v, a, b)``; the others an index.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.halfedge import HalfEdgeMesh
    >>> hm = HalfEdgeMesh.from_faces([[0, 1, 2]], np.eye(3))
    >>> apply(hm, "triangle_split", 0).n_faces
    3
    """
    if op not in OPERATORS:
        raise ValueError(f"op: got {op!r}; expected one of {', '.join(map(repr, OPERATORS))}")
    fn = globals()[op]
    if op == "vertex_split":
        if not isinstance(element, (tuple, list)) or len(element) != 3:
            raise ValueError(f"element: vertex_split needs (v, a, b), got {element!r}")
        return fn(hm, *element, **kw)
    return fn(hm, element, **kw)
