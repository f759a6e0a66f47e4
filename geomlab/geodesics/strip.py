r"""Local methods for point-to-point geodesic paths (§15.5).

A *triangle strip* is a sequence of faces, each sharing an edge (a *portal*)
with the next.  Unfolded into the plane one triangle at a time (by
intersecting circles), the shortest path inside the strip between a point
of the first and a point of the last face is found by the *funnel*
algorithm (Lee & Preparata 1984): the path can only turn at reflex
vertices of the strip's boundary.  Mapped back onto the mesh it is a
geodesic, and a shortest one if the strip is the right one.
"""
from __future__ import annotations

import numpy as np

from .._validate import as_index, check_mesh
from ..meshpoint import MeshPoint

__all__ = ["unfold_strip", "shortest_path_in_strip"]


def _as_faces_list(faces, m):
    faces = np.atleast_1d(np.asarray(faces))
    if faces.ndim != 1 or faces.size == 0 or not np.issubdtype(faces.dtype, np.integer):
        raise ValueError(f"faces: expected a non-empty 1-D sequence of face indices, got {faces!r}")
    return [as_index(int(f), m, name="faces") for f in faces]


def unfold_strip(V, F, faces):
    r"""Unfold a triangle strip into the plane (§15.5.1).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    faces : (k,) sequence of int
        Consecutive faces share an edge.

    Returns
    -------
    P : dict vertex -> (2,) ndarray
        Planar position of every vertex of the strip (the first face is laid
        out with its first vertex at the origin; each next triangle is placed
        on the far side of its portal with its edge lengths preserved).  A
        vertex appearing twice (a strip winding around it) keeps its first
        position.
    portals : list of (int, int)
        The shared edge between consecutive faces as ``(left, right)``
        vertex pairs (left/right as seen walking along the strip).

    Raises
    ------
    ValueError
        If two consecutive faces do not share an edge.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 1]]); F = np.array([[0, 1, 2], [1, 3, 2]])
    >>> P, portals = unfold_strip(V, F, [0, 1])
    >>> portals, bool(np.isclose(np.linalg.norm(P[3] - P[1]), np.linalg.norm(V[3] - V[1])))
    ([(2, 1)], True)
    """
    V, F = check_mesh(V, F)
    fl = _as_faces_list(faces, F.shape[0])
    a, b, c = (int(x) for x in F[fl[0]])
    P = {a: np.zeros(2)}
    lab = np.linalg.norm(V[b] - V[a])
    P[b] = np.array([lab, 0.0])
    P[c] = _third(P[a], P[b], np.linalg.norm(V[c] - V[a]), np.linalg.norm(V[c] - V[b]), +1)
    portals = []
    for f, g in zip(fl[:-1], fl[1:]):
        shared = [int(v) for v in F[f] if v in F[g]]
        if len(shared) != 2:
            raise ValueError(f"faces: faces {f} and {g} do not share an edge; expected a strip of adjacent faces")
        u, w = shared
        r = int(next(v for v in F[g] if v not in shared))
        o = int(next(v for v in F[f] if v not in shared))
        # which side is left: walking from face f across (u, w), left is where the cross product is > 0
        d = P[w] - P[u]
        side_o = np.sign(d[0] * (P[o] - P[u])[1] - d[1] * (P[o] - P[u])[0])
        if r not in P:
            P[r] = _third(P[u], P[w], np.linalg.norm(V[r] - V[u]), np.linalg.norm(V[r] - V[w]), -side_o)
        # o is behind; if o is left of u->w, walking forward (away from o) has w on the left
        portals.append((w, u) if side_o > 0 else (u, w))
    return P, portals


def _third(A, B, ra, rb, side):
    d = B - A
    L = np.linalg.norm(d)
    u = d / L
    nrm = np.array([-u[1], u[0]])
    s = (ra * ra - rb * rb + L * L) / (2 * L)
    t = np.sqrt(max(ra * ra - s * s, 0.0))
    return A + s * u + (t if side >= 0 else -t) * nrm


def _cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _funnel(start, goal, lefts, rights):
    """Simple stupid funnel: indices into the portal lists where the path turns, with the points."""
    portals = list(zip(lefts, rights)) + [(goal, goal)]
    path = [start]
    apex, left, right = start, portals[0][0], portals[0][1]
    ia = il = ir = 0
    i = 1
    guard = 0
    while i < len(portals) and guard < 10 * len(portals) ** 2 + 10:
        guard += 1
        pl, pr = portals[i]
        # tighten the right side
        if _cross(apex, right, pr) >= 0:           # pr is left of (or on) the right ray: narrower
            if np.allclose(apex, right) or _cross(apex, left, pr) < 0:
                right, ir = pr, i
            else:                                  # crossed over the left side: left becomes a corner
                path.append(left)
                apex, ia = left, il
                left, right, il, ir = apex, apex, ia, ia
                i = ia + 1
                continue
        if _cross(apex, left, pl) <= 0:            # pl is right of (or on) the left ray
            if np.allclose(apex, left) or _cross(apex, right, pl) > 0:
                left, il = pl, i
            else:
                path.append(right)
                apex, ia = right, ir
                left, right, il, ir = apex, apex, ia, ia
                i = ia + 1
                continue
        i += 1
    path.append(goal)
    return path


def shortest_path_in_strip(V, F, faces, source, target):
    r"""Shortest path inside a triangle strip by unfolding and the funnel algorithm (§15.5.2).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    faces : (k,) sequence of int
        The strip; ``source`` lies in ``faces[0]`` and ``target`` in ``faces[-1]``.
    source, target : MeshPoint or int
        Points (a vertex must belong to the corresponding end face).

    Returns
    -------
    path : (p, 3) ndarray of float
        The polyline on the mesh: the source, every crossing of a portal
        edge, the target.  Turns happen only at strip vertices.
    length : float
        Its length (the length of the unfolded straight pieces).

    Notes
    -----
    The funnel keeps the apex (last turning point) and the two sides of the
    cone of directions from it that stay inside the strip; each portal
    narrows one side; when a side would cross the other, the crossed side's
    end point becomes a turning vertex (a reflex vertex of the strip) and
    the new apex.

    References
    ----------
    D. T. Lee, F. P. Preparata, "Euclidean shortest paths in the presence of
    rectilinear barriers", Networks 14(3), 1984; J. Hershberger, J. Snoeyink,
    "Computing minimum length paths of a given homotopy class", CGTA 4, 1994.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 1]]); F = np.array([[0, 1, 2], [1, 3, 2]])
    >>> path, length = shortest_path_in_strip(V, F, [0, 1], 0, 3)
    >>> bool(np.isclose(length, np.sqrt(0.5) + np.sqrt(1.5)))
    True
    """
    V, F = check_mesh(V, F)
    fl = _as_faces_list(faces, F.shape[0])
    P, portals = unfold_strip(V, F, fl)

    def locate(p, f, name):
        if isinstance(p, MeshPoint):
            if p.face != f:
                raise ValueError(f"{name}: MeshPoint in face {p.face}; expected a point of face {f}")
            b = np.asarray(p.bary)
        else:
            v = as_index(p, V.shape[0], name=name)
            if v not in F[f]:
                raise ValueError(f"{name}: vertex {v} is not a corner of face {f}")
            b = (F[f] == v).astype(float)
        tri = F[f]
        return sum(bi * P[int(vi)] for bi, vi in zip(b, tri)), b @ V[tri]

    s2, s3 = locate(source, fl[0], "source")
    t2, t3 = locate(target, fl[-1], "target")
    if not portals:
        return np.array([s3, t3]), float(np.linalg.norm(t3 - s3))
    lefts = [P[u] for u, _ in portals]
    rights = [P[w] for _, w in portals]
    corners = _funnel(s2, t2, lefts, rights)
    length = float(sum(np.linalg.norm(b - a) for a, b in zip(corners[:-1], corners[1:])))
    # map to 3D: walk the portals and intersect each with the current straight piece
    out = [s3]
    k = 0
    for (u, w), L2, R2 in zip(portals, lefts, rights):
        while k + 1 < len(corners) - 1 and _on_portal(corners[k + 1], L2, R2):
            k += 1
        a, b = corners[k], corners[k + 1]
        x = _segment_param(a, b, L2, R2)
        out.append((1 - x) * V[u] + x * V[w])
    out.append(t3)
    path = np.array(out)
    keep = np.ones(len(path), dtype=bool)
    keep[1:] = np.linalg.norm(np.diff(path, axis=0), axis=1) > 1e-12
    return path[keep], length


def _on_portal(p, L, R):
    return np.allclose(p, L) or np.allclose(p, R)


def _segment_param(a, b, L, R):
    """Parameter x in [0, 1] along L->R where the line a->b crosses the portal."""
    d = b - a
    e = R - L
    den = d[0] * e[1] - d[1] * e[0]
    if abs(den) < 1e-300:
        return 0.0 if np.linalg.norm(a - L) < np.linalg.norm(a - R) else 1.0
    x = ((L[0] - a[0]) * d[1] - (L[1] - a[1]) * d[0]) / den
    return float(np.clip(x, 0.0, 1.0))
