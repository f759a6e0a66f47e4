r"""Points and curves on a mesh (course notes §16.1.2).

A point of a mesh has *mesh coordinates* :math:`(t, a, b)`: a triangle and
two barycentric coordinates (the third is :math:`1 - a - b`), a
:class:`~geomlab.meshpoint.MeshPoint`.  A :class:`MeshCurve` is a polyline of
such points whose straight pieces each lie inside one face: what every
primitive on the surface (segments, circles, polygons, Bézier curves) returns.
"""
from __future__ import annotations

import numbers
from dataclasses import dataclass, field

import numpy as np

from .._validate import as_index, as_nonnegative_int, as_points, check_mesh
from ..meshpoint import MeshPoint, bary_in_face

__all__ = ["to_mesh_coordinates", "from_mesh_coordinates", "mesh_points_to_positions", "locate_points",
           "MeshCurve", "concat_curves"]


def to_mesh_coordinates(point):
    r"""Mesh coordinates :math:`(t_p, a_p, b_p)` of a :class:`MeshPoint` (§16.1.2).

    Parameters
    ----------
    point : MeshPoint

    Returns
    -------
    t, a, b : (int, float, float)
        Triangle index and the first two barycentric coordinates; the third is
        :math:`1 - a - b`.

    Notes
    -----
    :math:`p = a\,v_0 + b\,v_1 + (1 - a - b)\,v_2` with :math:`(v_0, v_1, v_2) = F[t]`.

    References
    ----------
    Course notes §16.1.2; Mancinelli et al., b/Surf (2023).

    Examples
    --------
    >>> to_mesh_coordinates(MeshPoint(4, (0.2, 0.3, 0.5)))
    (4, 0.2, 0.3)
    """
    if not isinstance(point, MeshPoint):
        raise ValueError(f"point: expected a MeshPoint, got {type(point).__name__}")
    return point.face, point.bary[0], point.bary[1]


def from_mesh_coordinates(t, a, b, *, n_faces=None) -> MeshPoint:
    r"""The :class:`MeshPoint` with mesh coordinates :math:`(t, a, b)` (§16.1.2).

    Parameters
    ----------
    t : int
        Triangle index (checked against ``n_faces`` when given).
    a, b : float
        Barycentric coordinates of the first two corners: :math:`a, b \ge 0`,
        :math:`a + b \le 1`.
    n_faces : int, optional, keyword-only

    Returns
    -------
    MeshPoint
        ``MeshPoint(t, (a, b, 1 - a - b))``.

    Raises
    ------
    ValueError
        Out-of-range triangle, negative coordinates or :math:`a + b > 1`.

    Notes
    -----
    Two numbers fix a point of a triangle because barycentric coordinates sum
    to one: :math:`c = 1 - a - b` (the notes leave the third one implicit).

    References
    ----------
    Course notes §16.1.2.

    Examples
    --------
    >>> from_mesh_coordinates(2, 0.25, 0.25).bary
    (0.25, 0.25, 0.5)
    """
    if n_faces is not None:
        t = as_index(t, as_nonnegative_int(n_faces, name="n_faces"), name="t")
    for name, x in (("a", a), ("b", b)):
        if isinstance(x, (bool, np.bool_)) or not isinstance(x, (numbers.Real, np.floating, np.integer)) \
                or not np.isfinite(x):
            raise ValueError(f"{name}: expected a finite real barycentric coordinate, got {x!r}")
    a, b = float(a), float(b)
    if a < -1e-12 or b < -1e-12 or a + b > 1 + 1e-12:
        raise ValueError(f"a, b: got ({a}, {b}); expected a, b >= 0 and a + b <= 1 "
                         "(the third coordinate is 1 - a - b)")
    return MeshPoint(t, (a, b, max(0.0, 1.0 - a - b)))


def mesh_points_to_positions(V, F, points) -> np.ndarray:
    r"""3D positions of mesh points / vertex indices (§16.1.2).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    points : sequence of MeshPoint or int

    Returns
    -------
    X : (k, 3) ndarray of float
        :math:`\sum_i b_i V[F[t, i]]` (or ``V[v]`` for a vertex index).

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> mesh_points_to_positions(V, F, [MeshPoint(0, (0.5, 0.5, 0)), 2]).tolist()
    [[0.5, 0.0, 0.0], [0.0, 1.0, 0.0]]
    """
    V, F = check_mesh(V, F)
    if isinstance(points, (MeshPoint, numbers.Integral, np.integer)):
        points = [points]
    out = []
    for p in points:
        if isinstance(p, MeshPoint):
            f = as_index(p.face, F.shape[0], name="points: MeshPoint.face")
            out.append(np.asarray(p.bary) @ V[F[f]])
        else:
            out.append(V[as_index(p, V.shape[0], name="points: vertex")])
    return np.array(out).reshape(-1, 3)


def _closest_in_triangles(X, A, B, C):
    """Closest points of triangles (A, B, C) (k, 3) to points X (k, 3): (bary (k, 3), dist2 (k,))."""
    e0, e1 = B - A, C - A
    d00, d01, d11 = (e0 * e0).sum(1), (e0 * e1).sum(1), (e1 * e1).sum(1)
    r = X - A
    d20, d21 = (r * e0).sum(1), (r * e1).sum(1)
    den = np.maximum(d00 * d11 - d01 ** 2, 1e-300)
    v = (d11 * d20 - d01 * d21) / den
    w = (d00 * d21 - d01 * d20) / den
    bary = np.column_stack([1 - v - w, v, w])
    inside = bary.min(1) >= 0
    best = np.where(inside[:, None], bary, np.nan)
    P = np.einsum("ki,kij->kj", np.nan_to_num(best), np.stack([A, B, C], 1))
    dist = np.where(inside, ((X - P) ** 2).sum(1), np.inf)
    T = np.stack([A, B, C], 1)
    for i, j in ((0, 1), (1, 2), (2, 0)):
        e = T[:, j] - T[:, i]
        t = np.clip(((X - T[:, i]) * e).sum(1) / np.maximum((e * e).sum(1), 1e-300), 0, 1)
        Q = T[:, i] + t[:, None] * e
        dq = ((X - Q) ** 2).sum(1)
        better = dq < dist
        b = np.zeros_like(bary)
        b[:, i], b[:, j] = 1 - t, t
        best = np.where(better[:, None], b, best)
        dist = np.where(better, dq, dist)
    return best, dist


def locate_points(V, F, X, *, candidates: int = 16) -> list:
    r"""Mesh points closest to 3D points: the inverse of :func:`mesh_points_to_positions` (§16.1.2).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    X : (k, 3) array_like of float
    candidates : int, keyword-only
        Faces (nearest by centroid, from a k-d tree) tested per point.

    Returns
    -------
    points : list of k MeshPoint
        For each point the closest point on the candidate triangles, as
        (face, barycentric coordinates).

    Notes
    -----
    Closest point of a triangle: the orthogonal projection
    :math:`\arg\min_{b} |X - \sum b_i v_i|` if all :math:`b_i \ge 0`, else the
    closest point on one of the three edges (Ericson, *Real-Time Collision
    Detection*, §5.1.5).  Exact for points on the mesh.

    References
    ----------
    C. Ericson, *Real-Time Collision Detection*, Morgan Kaufmann 2005, §5.1.5.

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> p = locate_points(V, F, [[0.25, 0.25, 0.3]])[0]
    >>> p.face, np.round(p.bary, 6).tolist()
    (0, [0.5, 0.25, 0.25])
    """
    from scipy.spatial import cKDTree

    V, F = check_mesh(V, F)
    X = as_points(X, name="X", dim=3)
    c = as_nonnegative_int(candidates, name="candidates", minimum=1)
    c = min(c, F.shape[0])
    _, idx = cKDTree(V[F].mean(1)).query(X, k=c)
    idx = idx.reshape(X.shape[0], c)
    Xr = np.repeat(X, c, axis=0)
    fr = idx.ravel()
    T = V[F[fr]]
    bary, d2 = _closest_in_triangles(Xr, T[:, 0], T[:, 1], T[:, 2])
    d2 = d2.reshape(-1, c)
    j = np.argmin(d2, axis=1)
    k = np.arange(X.shape[0]) * c + j
    return [MeshPoint(int(fr[i]), tuple(np.clip(bary[i], 0, None) / np.clip(bary[i], 0, None).sum()))
            for i in k]


@dataclass
class MeshCurve:
    r"""A polyline on a mesh whose pieces each lie inside one face.

    Attributes
    ----------
    points : list of k MeshPoint
        Vertices of the polyline (edge crossings, vertices passed, end points).
    positions : (k, 3) ndarray of float
        Their 3D positions.
    faces : (k - 1,) ndarray of int64 (k for a closed curve)
        ``faces[j]`` is a face containing the straight piece from point ``j``
        to point ``j + 1`` (to point 0 for the last piece of a closed curve).
    closed : bool
    vertices : (k,) ndarray of int64
        Mesh vertex at each point, ``-1`` where the point is not a vertex.
    """

    points: list
    positions: np.ndarray
    faces: np.ndarray
    closed: bool = False
    vertices: np.ndarray = field(default=None)

    def __post_init__(self):
        if self.vertices is None:
            self.vertices = np.full(len(self.points), -1, dtype=np.int64)

    @property
    def piece_lengths(self) -> np.ndarray:
        """Lengths of the straight pieces, shape (k - 1,) (k if closed)."""
        P = np.vstack([self.positions, self.positions[:1]]) if self.closed else self.positions
        return np.linalg.norm(np.diff(P, axis=0), axis=1)

    @property
    def length(self) -> float:
        """Total length (arc length on the surface)."""
        return float(self.piece_lengths.sum())

    def piece_at(self, fraction: float) -> tuple:
        """``(j, t)``: the piece at ``fraction`` of the arc length (clamped to [0, 1]) and the parameter in it.

        Piece ``j`` runs from point ``j`` to point ``j + 1``; ``(0, 0.0)`` for a curve of length 0.
        """
        L = self.piece_lengths
        cum = np.concatenate([[0.0], np.cumsum(L)])
        s = float(np.clip(fraction, 0.0, 1.0)) * cum[-1]
        if len(L) == 0 or cum[-1] == 0:
            return 0, 0.0
        j = int(np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(L) - 1))
        return j, (0.0 if L[j] == 0 else (s - cum[j]) / L[j])

    def point_at(self, fraction: float, V, F) -> MeshPoint:
        """The mesh point at ``fraction`` of the arc length (clamped to [0, 1]) of an open curve."""
        if len(self.points) < 2 or self.length == 0:
            return self.points[0]
        j, t = self.piece_at(fraction)
        X = (1 - t) * self.positions[j] + t * self.positions[(j + 1) % len(self.points)]
        f = int(self.faces[j])
        return MeshPoint(f, tuple(bary_in_face(V, F, f, X)))

    def reversed(self) -> "MeshCurve":
        """The same curve traversed backwards."""
        return MeshCurve(self.points[::-1], self.positions[::-1].copy(), self.faces[::-1].copy(),
                         self.closed, self.vertices[::-1].copy())


def concat_curves(curves, closed: bool = False) -> MeshCurve:
    """Join open curves end to start, each curve's end being the next one's start.

    Parameters
    ----------
    curves : sequence of MeshCurve
        Open curves; the shared end points are stored once.
    closed : bool
        The last curve ends at the first one's start: the result is a closed
        curve (that point is stored once too).

    Returns
    -------
    MeshCurve
        The sides of a polygon (§16.2.3) as its boundary, the pieces of a
        Bézier curve (§16.3) as one polyline.
    """
    pts, pos, fcs, vts = [], [], [], []
    for c in curves:
        skip = 1 if pts else 0
        pts += c.points[skip:]
        pos.append(c.positions[skip:])
        fcs.append(c.faces)
        vts.append(c.vertices[skip:])
    P = np.vstack(pos)
    faces = np.concatenate(fcs).astype(np.int64)
    verts = np.concatenate(vts).astype(np.int64)
    if closed:                                     # the last point equals the first one
        pts, P, verts = pts[:-1], P[:-1], verts[:-1]
    return MeshCurve(pts, P, faces, closed, verts)
