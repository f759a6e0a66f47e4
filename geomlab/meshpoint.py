"""Points on a triangle mesh: a face and barycentric coordinates.

A *mesh point* is the pair ``(face, bary)``: ``face`` an index into ``F`` and
``bary`` three non-negative weights summing to one, so that its position is
``bary @ V[F[face]]``.  Vertices are mesh points too (``bary`` a unit vector),
and wherever geomlab takes "sources" (geodesics, picking) it accepts plain
vertex indices or :class:`MeshPoint` objects.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._validate import as_index, check_mesh

__all__ = ["MeshPoint", "mesh_point_position", "as_mesh_points", "vertex_mesh_point", "bary_in_face"]

_BARY_TOL = 1e-6


@dataclass(frozen=True)
class MeshPoint:
    """A point on a mesh given by a face index and barycentric coordinates.

    Parameters
    ----------
    face : int
        Index of the triangle in ``F``.
    bary : (3,) array_like of float
        Barycentric coordinates with respect to ``F[face]``; non-negative and
        summing to one (within 1e-6; they are renormalised).
    """

    face: int
    bary: tuple

    def __post_init__(self):
        b = np.asarray(self.bary, dtype=float)
        if b.shape != (3,):
            raise ValueError(f"MeshPoint.bary: expected 3 barycentric coordinates, got shape {b.shape}")
        if not np.all(np.isfinite(b)):
            raise ValueError("MeshPoint.bary: contains NaN or inf; expected finite coordinates")
        if b.min() < -_BARY_TOL:
            raise ValueError(f"MeshPoint.bary: {b.tolist()} has a negative coordinate; "
                             "expected a point inside the triangle (all coordinates >= 0)")
        if abs(b.sum() - 1.0) > _BARY_TOL:
            raise ValueError(f"MeshPoint.bary: {b.tolist()} sums to {b.sum():.6g}; expected coordinates summing to 1")
        b = np.clip(b, 0.0, None)
        object.__setattr__(self, "bary", tuple(float(x) for x in b / b.sum()))
        if isinstance(self.face, (bool, np.bool_)) or not isinstance(self.face, (int, np.integer)):
            raise ValueError(f"MeshPoint.face: expected an integer face index, got {self.face!r}")
        object.__setattr__(self, "face", int(self.face))

    def position(self, V, F) -> np.ndarray:
        """3D position of the point on the mesh ``(V, F)``."""
        return mesh_point_position(V, F, self)


def vertex_mesh_point(F, v: int) -> MeshPoint:
    """The mesh point of vertex ``v`` (in the first face that contains it)."""
    F = np.asarray(F)
    rows, cols = np.nonzero(F == v)
    if rows.size == 0:
        raise ValueError(f"v: vertex {v} is not referenced by any face")
    b = np.zeros(3)
    b[cols[0]] = 1.0
    return MeshPoint(int(rows[0]), tuple(b))


def mesh_point_position(V, F, p: MeshPoint) -> np.ndarray:
    """Position ``bary @ V[F[face]]`` of a mesh point, shape (3,)."""
    V, F = check_mesh(V, F)
    f = as_index(p.face, F.shape[0], name="MeshPoint.face")
    return np.asarray(p.bary) @ V[F[f]]


def bary_in_face(V, F, f: int, X) -> np.ndarray:
    r"""Barycentric coordinates of a point on (or near) face ``f``, clipped to the triangle (§16.1.2).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    f : int
        Face index.
    X : (3,) array_like of float
        A point on the face (a crossing, an end point of a piece of a curve).

    Returns
    -------
    b : (3,) ndarray of float
        Coordinates w.r.t. ``F[f]`` of the orthogonal projection of ``X`` onto
        the plane of the face, negative entries set to 0 and renormalised to
        sum to one (so ``MeshPoint(f, b)`` is valid for any ``X``).

    Raises
    ------
    ValueError
        ``V``, ``F`` not (n, 3) / (m, 3) arrays, ``f`` out of range, ``F[f]``
        not indices into ``V``, non-finite ``X`` or corners.  Only the face
        read is checked (the function is called once per curve point).

    Notes
    -----
    With :math:`e_0 = B - A`, :math:`e_1 = C - A`, :math:`r = X - A` the normal
    equations :math:`\begin{pmatrix} e_0\cdot e_0 & e_0\cdot e_1\\ e_0\cdot e_1 & e_1\cdot e_1\end{pmatrix}
    \begin{pmatrix} v\\ w\end{pmatrix} = \begin{pmatrix} r\cdot e_0\\ r\cdot e_1\end{pmatrix}`
    give :math:`b = (1 - v - w, v, w)` (C. Ericson, *Real-Time Collision
    Detection*, §3.4); on a degenerate face the result is still a point of the
    triangle.

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> bary_in_face(V, F, 0, [0.25, 0.5, 0.1]).tolist()
    [0.25, 0.25, 0.5]
    """
    V, F = np.asarray(V), np.asarray(F)
    if V.ndim != 2 or V.shape[1] != 3 or F.ndim != 2 or F.shape[1] != 3 or F.dtype.kind not in "iu":
        raise ValueError(f"V, F: expected (n, 3) float and (m, 3) int arrays, got shapes {V.shape}, {F.shape}")
    f = as_index(f, F.shape[0], name="f")
    i, j, k = F[f].tolist()
    n = V.shape[0]
    if not (0 <= i < n and 0 <= j < n and 0 <= k < n):
        raise ValueError(f"F: face {f} = {[i, j, k]} has an index outside [0, {n})")
    T = np.asarray(V[[i, j, k]], dtype=float)
    X = np.asarray(X, dtype=float)
    if X.shape != (3,) or not np.isfinite(T.sum() + X.sum()):
        raise ValueError(f"X: expected a finite point of shape (3,) on a face with finite corners, got {X!r}")
    A, B, C = T
    e0, e1, r = B - A, C - A, X - A
    d00, d01, d11 = e0 @ e0, e0 @ e1, e1 @ e1
    d20, d21 = r @ e0, r @ e1
    den = max(d00 * d11 - d01 ** 2, 1e-300)
    v = (d11 * d20 - d01 * d21) / den
    w = (d00 * d21 - d01 * d20) / den
    b = np.clip(np.array([1 - v - w, v, w]), 0.0, None)
    return b / b.sum()


def as_mesh_points(sources, V, F, *, name: str = "sources"):
    """Normalise sources to arrays ``(faces (k,), bary (k, 3))``.

    ``sources`` may be a vertex index, a :class:`MeshPoint`, or a sequence
    mixing both.  Vertex indices are validated against ``len(V)``, faces
    against ``len(F)``.
    """
    V, F = check_mesh(V, F)
    if isinstance(sources, (MeshPoint, int, np.integer)):
        sources = [sources]
    sources = list(np.atleast_1d(np.asarray(sources, dtype=object)).tolist()) \
        if not isinstance(sources, (list, tuple)) else list(sources)
    if not sources:
        raise ValueError(f"{name}: is empty; expected at least one vertex index or MeshPoint")
    faces, bary = [], []
    for s in sources:
        if isinstance(s, MeshPoint):
            faces.append(as_index(s.face, F.shape[0], name=f"{name}: MeshPoint.face"))
            bary.append(s.bary)
        else:
            v = as_index(s, V.shape[0], name=f"{name}: vertex")
            mp = vertex_mesh_point(F, v)
            faces.append(mp.face)
            bary.append(mp.bary)
    return np.asarray(faces, dtype=np.int64), np.asarray(bary, dtype=float)
