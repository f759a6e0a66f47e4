r"""Constructions with circles and segments (course notes §16.2.4–§16.2.6).

The apex of a triangle with given side lengths is where two geodesic circles
meet (:func:`apex_point`); on it rest the isosceles and equilateral triangles.
Perpendiculars of equal length at both ends of a base, traced as straightest
geodesics, make the quadrilateral that would be a rectangle in the plane
(:func:`rectangle_attempt`): on a curved surface its top angles are not right.
"""
from __future__ import annotations

import numpy as np

from .._validate import as_nonnegative_int, as_positive
from ..geodesics.tracing import Tracer
from ..meshpoint import MeshPoint, bary_in_face
from .base import CanvasBase
from .circles import agreement_point
from .mesh_points import MeshCurve
from .polygons import GeodesicPolygon, polygon
from .segments import segment

__all__ = ["apex_point", "isosceles_triangle", "equilateral_triangle", "rectangle_attempt"]


def _side_test(cv: CanvasBase, base: MeshCurve, side: int):
    """Vectorised test 'x lies on the ``side`` (+1 left / -1 right) of the base at its midpoint'."""
    m = base.point_at(0.5, cv.V, cv.F)
    M = cv.position(m)
    j, _ = base.piece_at(0.5)
    t = base.positions[j + 1] - base.positions[j]
    n = cv.face_normals[int(base.faces[j])]

    def test(X):
        return side * ((np.cross(t, X - M)) @ n) > 0
    return test


def apex_point(V, F, p1, p2, r1, r2, *, side: int = 1, method: str = "heat", refine: int = 3,
               canvas=None) -> MeshPoint:
    r"""The point at geodesic distances ``r1`` from ``p1`` and ``r2`` from ``p2`` (§16.2.4).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    p1, p2 : int or MeshPoint
    r1, r2 : float
        Positive distances.
    side : {1, -1}, keyword-only
        Which of the (usually two) solutions: left (+1) or right (-1) of the
        geodesic :math:`p_1 \to p_2` seen from outside.
    method : {"heat", "exact", "graph"}, keyword-only
    refine : int, keyword-only
        Correction steps: the targets are shifted by the difference between
        the requested and the true geodesic lengths (:func:`geodesic_segment`)
        to the current apex, removing the bias of the distance field.
    canvas : SurfaceCanvas, optional, keyword-only
        Reuse a canvas built on ``(V, F)``.

    Returns
    -------
    MeshPoint
        Minimiser of :math:`(d_1 - r_1)^2 + (d_2 - r_2)^2` (the intersection
        of the two geodesic circles), refined inside a face.

    Notes
    -----
    Minimised first over the vertices on the requested side, then exactly
    inside nearby faces, where both fields are linear in the barycentric
    coordinates.

    References
    ----------
    Course notes §16.2.4–16.2.5.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(3)
    >>> a = apex_point(V, F, 0, 12, 0.8, 0.8)
    >>> isinstance(a, MeshPoint)
    True
    """
    cv = canvas if canvas is not None else CanvasBase(V, F, distance=method)
    a, b = cv.as_point(p1, name="p1"), cv.as_point(p2, name="p2")
    r1, r2 = as_positive(r1, name="r1"), as_positive(r2, name="r2")
    refine = as_nonnegative_int(refine, name="refine", maximum=20)
    if side not in (1, -1):
        raise ValueError(f"side: got {side!r}; expected 1 (left) or -1 (right)")
    base = segment(cv, a, b)
    D = np.stack([cv.canvas_distance(a, method=method), cv.canvas_distance(b, method=method)])
    goal = np.array([r1, r2])
    targets = goal.copy()
    test = _side_test(cv, base, side)
    c, _ = agreement_point(cv, D, targets, mode="targets", side_test=test)
    for _ in range(refine):           # correct the field's bias with true geodesic lengths
        L = np.array([segment(cv, a, c).length, segment(cv, b, c).length])
        if np.max(np.abs(L - goal)) <= 1e-9 * max(goal.max(), 1e-300):
            break
        targets = targets + (goal - L)
        c, _ = agreement_point(cv, D, targets, mode="targets", side_test=test)
    return c


def isosceles_triangle(V, F, p1, p2, *, leg=None, height=None, side: int = 1,
                       method: str = "heat") -> GeodesicPolygon:
    r"""Isosceles geodesic triangle on the base ``p1 p2`` (§16.2.4).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    p1, p2 : int or MeshPoint
        The base.
    leg : float, optional, keyword-only
        Length of the two equal sides: apex where :math:`d_1 = d_2 = \text{leg}`.
    height : float, optional, keyword-only
        Alternatively: apex at the end of the straightest geodesic of this
        length shot perpendicularly from the base's midpoint.
    side : {1, -1}, keyword-only
    method : {"heat", "exact", "graph"}, keyword-only

    Returns
    -------
    GeodesicPolygon

    Raises
    ------
    ValueError
        Neither or both of ``leg`` and ``height``.

    Notes
    -----
    The notes' three definitions (base + height, base + base angle, base +
    leg) agree in the plane but not on a curved surface: the perpendicular
    from the midpoint is a geodesic, the locus :math:`d_1 = d_2` need not be.

    References
    ----------
    Course notes §16.2.4; Polthier & Schmies (1998) for straightest geodesics.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(3)
    >>> T = isosceles_triangle(V, F, 0, 12, leg=0.9)
    >>> bool(abs(T.side_lengths[1] - T.side_lengths[2]) < 0.05)
    True
    """
    cv = CanvasBase(V, F, distance=method)
    a, b = cv.as_point(p1, name="p1"), cv.as_point(p2, name="p2")
    if (leg is None) == (height is None):
        raise ValueError("leg, height: expected exactly one of them")
    if leg is not None:
        apex = apex_point(V, F, a, b, leg, leg, side=side, method=method, canvas=cv)
    else:
        h = as_positive(height, name="height")
        base = segment(cv, a, b)
        m = base.point_at(0.5, cv.V, cv.F)
        j, _ = base.piece_at(0.5)
        f = int(base.faces[j])
        t = base.positions[j + 1] - base.positions[j]
        m = MeshPoint(f, tuple(bary_in_face(cv.V, cv.F, f, cv.position(m))))
        d = side * np.cross(cv.face_normals[f], t)
        path = Tracer(cv.V, cv.F).trace(m, d, h)
        apex = path.points[-1]
    return polygon(cv, [a, b, apex])


def equilateral_triangle(V, F, p1, p2, *, side: int = 1, method: str = "heat") -> GeodesicPolygon:
    r"""Equilateral-by-sides geodesic triangle on the base ``p1 p2`` (§16.2.5).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    p1, p2 : int or MeshPoint
    side : {1, -1}, keyword-only
    method : {"heat", "exact", "graph"}, keyword-only

    Returns
    -------
    GeodesicPolygon
        Apex where :math:`d_1 = d_2 = d(p_1, p_2)`; the three sides are equal
        (up to the distance-field accuracy) but the angles are not
        :math:`\pi/3`: by Gauss–Bonnet their sum is :math:`\pi + \int_T K\,dA`.

    Notes
    -----
    With geodesic sides only one of "equal sides" and "all angles
    :math:`\pi/3`" can hold on a curved surface (course notes §16.2.5): on the
    unit sphere an equilateral triangle of side :math:`a` has angles
    :math:`\alpha` with :math:`\cos\alpha = \cos a/(1 + \cos a)` (spherical law
    of cosines), so :math:`\alpha > \pi/3`.

    References
    ----------
    Course notes §16.2.5; do Carmo §4-5.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(3)
    >>> T = equilateral_triangle(V, F, 0, 12)
    >>> bool(np.all(T.angles > np.pi / 3))
    True
    """
    cv = CanvasBase(V, F, distance=method)
    a, b = cv.as_point(p1, name="p1"), cv.as_point(p2, name="p2")
    L = segment(cv, a, b).length
    apex = apex_point(V, F, a, b, L, L, side=side, method=method, canvas=cv)
    return polygon(cv, [a, b, apex])


def rectangle_attempt(V, F, p1, p2, height, *, side: int = 1) -> GeodesicPolygon:
    r"""Try to build a rectangle: perpendiculars of equal length at both ends of a base (§16.2.6).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    p1, p2 : int or MeshPoint
        The base (mesh points inside faces give clean right angles).
    height : float
        Length of the two perpendicular sides.
    side : {1, -1}, keyword-only

    Returns
    -------
    GeodesicPolygon
        The quadrilateral :math:`p_1 p_2 p_3 p_4` (a Saccheri quadrilateral):
        right angles at the base, the two top angles are *not* right on a
        curved surface — their sum is :math:`\pi + \int K\,dA` (Gauss–Bonnet
        with :math:`k = 4`), more than :math:`\pi` on a sphere.

    References
    ----------
    Course notes §16.2.6; G. Saccheri, *Euclides ab omni naevo vindicatus*, 1733.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(3)
    >>> from geomlab.meshpoint import MeshPoint
    >>> Q = rectangle_attempt(V, F, MeshPoint(0, (0.4, 0.3, 0.3)), MeshPoint(40, (0.3, 0.4, 0.3)), 0.5)
    >>> bool(Q.angles.sum() > 2 * np.pi)
    True
    """
    cv = CanvasBase(V, F)
    a, b = cv.as_point(p1, name="p1"), cv.as_point(p2, name="p2")
    h = as_positive(height, name="height")
    if side not in (1, -1):
        raise ValueError(f"side: got {side!r}; expected 1 (left) or -1 (right)")
    base = segment(cv, a, b)
    tracer = Tracer(cv.V, cv.F)
    tips = []
    for end, j, sgn in ((a, 0, 1), (b, len(base.faces) - 1, -1)):
        f = int(base.faces[j])
        t = base.positions[j + 1] - base.positions[j]
        mp = MeshPoint(f, tuple(bary_in_face(cv.V, cv.F, f, cv.position(end))))
        d = side * np.cross(cv.face_normals[f], t)
        tips.append(tracer.trace(mp, d, h).points[-1])
    return polygon(cv, [a, b, tips[1], tips[0]])
