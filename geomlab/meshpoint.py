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

__all__ = ["MeshPoint", "mesh_point_position", "as_mesh_points", "vertex_mesh_point"]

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
