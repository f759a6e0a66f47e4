r"""Geodesic polygons and triangles (course notes §16.2.3): sides, interior, area, angles.

A polygon's sides are shortest geodesics (:func:`~.segments.segment`).  Its
interior is found by *winding numbers*: every crossing of a side with a mesh
edge is marked :math:`\pm1`, a flood of the vertex graph that adds the marks
of the edges it crosses numbers every vertex 0 (outside) or 1 (inside), and
each face cut by a side gets its exact inside area from the chords of the
curve through it.  Angles are measured intrinsically at the corners, and
Gauss–Bonnet ties them to the enclosed curvature.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import breadth_first_order

from ..meshpoint import MeshPoint
from .base import CanvasBase
from .mesh_points import MeshCurve, concat_curves
from .segments import segment

__all__ = ["GeodesicPolygon", "geodesic_polygon", "geodesic_triangle", "polygon"]

_NUDGE = 1e-7          # relative: curve points at vertices moved off for the winding numbers


@dataclass
class GeodesicPolygon:
    r"""A geodesic polygon (triangle, quadrilateral, ...) on a mesh.

    Attributes
    ----------
    corners : list of MeshPoint
    sides : list of MeshCurve
        ``sides[i]`` from corner ``i`` to corner ``i + 1``.
    side_lengths : (k,) ndarray
    angles : (k,) ndarray
        Interior angles at the corners (radians), measured intrinsically
        (in the face, across an edge, or around a vertex's cone).
    face_fraction : (m,) ndarray
        Fraction of every face's area inside the polygon.
    interior_faces : (j,) ndarray of int64
        Faces entirely inside.
    boundary_faces : (b,) ndarray of int64
        Faces cut by the sides.
    area : float
    interior_vertices : (i,) ndarray of int64
        Mesh vertices strictly inside (corner vertices excluded).
    angle_excess : float
        :math:`\sum_i \alpha_i - (k - 2)\pi`.
    enclosed_curvature : float
        :math:`\sum_{v\ \text{inside}} (2\pi - \Theta_v)` (discrete :math:`\int K dA`).
    bend_turning : float
        :math:`\sum (\pi - \beta)` over vertices the sides bend around, with
        :math:`\beta` the angle on the interior side (0 if no side bends).
    """

    corners: list
    sides: list
    side_lengths: np.ndarray
    angles: np.ndarray
    face_fraction: np.ndarray
    interior_faces: np.ndarray
    boundary_faces: np.ndarray
    area: float
    interior_vertices: np.ndarray
    angle_excess: float
    enclosed_curvature: float
    bend_turning: float = 0.0

    @property
    def boundary(self) -> MeshCurve:
        """The closed boundary curve (all sides joined)."""
        return concat_curves(self.sides, closed=True)


def polygon(cv: CanvasBase, points) -> GeodesicPolygon:
    """Closed geodesic polygon through ``points`` on a canvas (§16.2.3).

    Parameters
    ----------
    cv : CanvasBase
        The mesh (a :class:`~geomlab.vector_graphics.SurfaceCanvas`).
    points : sequence of int or MeshPoint
        At least three corners, consecutive ones distinct.

    Returns
    -------
    GeodesicPolygon
        See :func:`geodesic_polygon`.

    Raises
    ------
    ValueError
        Fewer than three corners, coincident consecutive corners, bad points.
    """
    P = [cv.as_point(p, name=f"points[{i}]") for i, p in enumerate(points)]
    if len(P) < 3:
        raise ValueError(f"points: got {len(P)} point(s); expected at least 3 corners")
    X = np.array([cv.position(p) for p in P])
    for i in range(len(P)):
        if np.linalg.norm(X[i] - X[(i + 1) % len(P)]) <= 1e-12 * cv.mean_edge_length:
            raise ValueError(f"points: corners {i} and {(i + 1) % len(P)} coincide; "
                             "expected distinct consecutive corners")
    sides = [segment(cv, P[i], P[(i + 1) % len(P)]) for i in range(len(P))]
    return _polygon_from_sides(cv, P, sides)


def _wedges(cv: CanvasBase, p: MeshPoint):
    """Ccw wedges around a mesh point: list of (face, start direction (3,), angle), total angle."""
    V, F = cv.V, cv.F
    s = cv.support(p)
    if len(s) == 1:
        v = int(s[0])
        fan, closed = cv.topology.fan(v)
        W = [(f, V[a] - V[v], cv.corner_angles[f, int(np.flatnonzero(F[f] == v)[0])]) for f, a, _ in fan]
        return W, float(sum(w[2] for w in W))
    if len(s) == 2:
        out = []
        for f in cv.faces_with(s):
            loc = [k for k in range(3) if F[f, k] in s]
            k0, k1 = loc
            if (k0 + 1) % 3 != k1:
                k0, k1 = k1, k0
            out.append((int(f), V[F[f, k1]] - V[F[f, k0]], np.pi))
        return out, np.pi * len(out)
    return [(p.face, V[F[p.face, 1]] - V[F[p.face, 0]], 2 * np.pi)], 2 * np.pi


def _polar(cv: CanvasBase, wedges, f, d):
    """Polar angle (ccw, cumulative over the wedges) of direction d lying in face f."""
    acc = 0.0
    n = cv.face_normals
    for g, s, ang in wedges:
        if g == f:
            a = math.atan2(float(n[g] @ np.cross(s, d)), float(s @ d))
            if a < -1e-9:
                a += 2 * np.pi
            return acc + min(max(a, 0.0), ang)
        acc += ang
    # the face is not in the wedge list (direction along an edge): closest wedge by angle
    return float("nan")


def _corner_angle(cv, p, f_out, d_out, f_in, d_back):
    """Ccw angle at p from the outgoing direction to the incoming-reversed one (left side)."""
    W, total = _wedges(cv, p)
    a_out = _polar(cv, W, f_out, d_out)
    a_back = _polar(cv, W, f_in, d_back)
    if not (np.isfinite(a_out) and np.isfinite(a_back)):
        return float("nan"), total
    a = a_back - a_out
    if a < -1e-12:
        a += total
    return float(min(max(a, 0.0), total)), total


def _winding(cv: CanvasBase, curve: MeshCurve):
    """Winding numbers: per-vertex w (n,), ∫_f w dA per face, the value outside; curve made vertex-free."""
    V, F, E = cv.V, cv.F, cv.topology.edges
    n = cv.n
    X = curve.positions
    K = len(curve.points)
    fcs = curve.faces
    # 1. move curve points at vertices off the vertex (around the fan from the previous to the next face)
    newX, newF, newE = [], [], []          # point positions, piece faces, edge id of each point (-1 inside a face)
    for j in range(K):
        fin, fout = int(fcs[j - 1]), int(fcs[j])
        v = int(curve.vertices[j]) if curve.vertices is not None else -1
        if v < 0:
            newX.append(X[j])
            newE.append(_edge_of_point(cv, fin, fout, X[j]))
            newF.append(fout)
            continue
        walks = cv.fan_walk(v, fin, fout)
        walk = min(walks, key=len) if walks else []
        chain = [fin] + walk + [fout]
        eps = _NUDGE
        if fin == fout:
            c = V[F[fin]].mean(0)
            newX.append(V[v] + eps * (c - V[v]) / max(np.linalg.norm(c - V[v]), 1e-300) * cv.mean_edge_length)
            newE.append(-1)
            newF.append(fout)
            continue
        # replace the point by points near v on the edges between consecutive faces of the chain
        for a, b in zip(chain[:-1], chain[1:]):
            x = [u for u in F[a] if u != v and u in F[b]][0]
            newX.append(V[v] + eps * (V[x] - V[v]))
            newE.append(_edge_id(cv, v, x))
            newF.append(b)
    # piece faces: piece from point j to j+1 lies in newF[j]
    Xn = np.array(newX)
    Kn = len(Xn)
    fin = np.roll(np.array(newF), 1)
    fout = np.array(newF)
    # 2. signed crossings of edges
    offset = np.zeros(E.shape[0])
    for j in range(Kn):
        e = newE[j]
        if e < 0 or fin[j] == fout[j]:
            continue
        a = int(fin[j])
        c = Xn[j] - Xn[j - 1]
        u, w = E[e]
        d = V[w] - V[u]
        s = np.sign(cv.face_normals[a] @ np.cross(c, d))
        offset[e] += s
    # 3. vertex winding numbers by BFS over the vertex graph
    A = sp.coo_matrix((np.ones(2 * len(E)), (np.r_[E[:, 0], E[:, 1]], np.r_[E[:, 1], E[:, 0]])),
                      shape=(n, n)).tocsr()
    start = int(F[int(fout[0]), 0])
    order, pred = breadth_first_order(A, start, directed=False, return_predecessors=True)
    key = {}
    for e, (a, b) in enumerate(E):
        key[(int(a), int(b))] = e
    w = np.full(n, np.nan)
    w[start] = 0.0
    for v in order[1:]:
        u = int(pred[v])
        e = key[(min(u, v), max(u, v))]
        w[v] = w[u] + (offset[e] if u < v else -offset[e])
    # consistency of the potential on every edge of the component
    inC = np.isfinite(w[E[:, 0]]) & np.isfinite(w[E[:, 1]])
    bad = np.abs((w[E[:, 1]] - w[E[:, 0]]) - offset)[inC] > 1e-9
    # 4. per-face integral of w using the chords
    integ = np.where(np.isfinite(w[F[:, 0]]), w[F[:, 0]], 0.0) * cv.face_areas
    change = np.flatnonzero(fin != fout)
    runs = []
    if len(change) == 0:
        runs.append((int(fout[0]), list(range(Kn)), True))
    else:
        for k in range(len(change)):
            a = change[k]
            b = change[(k + 1) % len(change)]
            idxs = [(a + t) % Kn for t in range(((b - a) % Kn or Kn) + 1)]
            runs.append((int(fout[a]), idxs, False))
    outside = None
    cut = set()
    n_runs = {}
    for f, _, _ in runs:
        n_runs[f] = n_runs.get(f, 0) + 1
    for f, idxs, closed in runs:
        cut.add(f)
        P = Xn[idxs]
        nrm = cv.face_normals[f]
        Tf = V[F[f]]
        if closed:
            area_left = _poly_area(P, nrm)
            # w(left) = w(c0) + 1 inside the loop (c0 outside of the tiny loop)
            integ[f] += area_left
            outside = w[F[f, 0]]
            continue
        sA, sB = _boundary_param(Tf, P[0]), _boundary_param(Tf, P[-1])
        corners = _corners_between(sB, sA)           # ccw from B to A
        poly = np.vstack([P, Tf[corners]]) if corners else P
        a1 = _poly_area(poly, nrm)                   # the left side P1
        a1 = min(max(a1, 0.0), cv.face_areas[f])
        c0_in_p1 = sA < sB
        if c0_in_p1:
            integ[f] -= cv.face_areas[f] - a1
        else:
            integ[f] += a1
        if outside is None and n_runs[f] == 1:        # right of the only chord of the face
            outside = w[F[f, 0]] - (1.0 if c0_in_p1 else 0.0)
    if outside is None:                       # every crossed face has several chords: the smaller value
        outside = float(np.nanmin(w)) if np.isfinite(w).any() else 0.0
    outside = float(outside)
    unreached = ~np.isfinite(w[F[:, 0]])
    integ[unreached] = outside * cv.face_areas[unreached]      # other components: outside
    return w, integ, outside, bool(bad.any()), cut


def _edge_id(cv, a, b):
    E = cv.topology.edges
    lo, hi = min(a, b), max(a, b)
    cand = np.flatnonzero((E[:, 0] == lo) & (E[:, 1] == hi))
    return int(cand[0]) if len(cand) else -1


def _edge_of_point(cv, fa, fb, X):
    """Edge shared by faces fa != fb (the point X lies on it), else -1."""
    if fa == fb:
        return -1
    F = cv.F
    sh = [u for u in F[fa] if u in F[fb]]
    if len(sh) != 2:
        return -1
    return _edge_id(cv, int(sh[0]), int(sh[1]))


def _boundary_param(T, X):
    """Ccw boundary parameter s in [0, 3) of a point X on the boundary of triangle T (3, 3)."""
    best = (np.inf, 0.0)
    for i in range(3):
        a, b = T[i], T[(i + 1) % 3]
        e = b - a
        t = float(np.clip((X - a) @ e / max(e @ e, 1e-300), 0, 1))
        dist = np.linalg.norm(a + t * e - X)
        if dist < best[0]:
            best = (dist, i + t)
    return best[1] % 3.0


def _corners_between(sB, sA):
    """Corner indices met going ccw from parameter sB to sA."""
    out = []
    span = (sA - sB) % 3.0
    for k in range(1, 4):
        c = (np.floor(sB) + k)
        if (c - sB) % 3.0 < span and (c - sB) % 3.0 > 0:
            out.append(int(c % 3))
    return out


def _poly_area(P, n):
    """Signed area of a planar polygon P (k, 3) about normal n."""
    Q = P - P[0]
    return 0.5 * float(n @ np.cross(Q[:-1], Q[1:]).sum(0)) if len(P) >= 3 else 0.0


def _polygon_from_sides(cv: CanvasBase, corners, sides) -> GeodesicPolygon:
    V, F = cv.V, cv.F
    boundary = concat_curves(sides, closed=True)
    w, integ, outside, bad, cut = _winding(cv, boundary)
    if bad:
        raise ValueError("points: the polygon's sides touch mesh edges degenerately (winding numbers are "
                         "inconsistent); move the corners slightly off the mesh vertices/edges")
    rel = integ - outside * cv.face_areas
    frac = np.clip(rel / np.maximum(cv.face_areas, 1e-300), 0.0, 1.0)
    total = float(cv.face_areas.sum())
    left_area = float((frac * cv.face_areas).sum())
    # interior: the side that does not reach the mesh boundary, else the smaller one
    left_v = np.isfinite(w) & ((w - outside) > 0.5)
    bnd = cv.topology.boundary
    left_bnd, right_bnd = bool((left_v & bnd).any()), bool((~left_v & np.isfinite(w) & bnd).any())
    if left_bnd != right_bnd:
        flip = left_bnd
    else:
        flip = left_area > 0.5 * total
    if flip:
        frac = 1.0 - frac
    area = float((frac * cv.face_areas).sum())
    cut = np.array(sorted(cut), dtype=np.int64)
    inside_face = frac > 1 - 1e-12
    inside_face[cut] = False
    inside_v = left_v.copy()
    if flip:
        inside_v = np.isfinite(w) & ~inside_v
    corner_v = [cv.vertex_of(c) for c in corners]
    for v in corner_v:
        if v >= 0:
            inside_v[v] = False
    # interior angles at the corners, on the interior side
    k = len(corners)
    angles = np.zeros(k)
    for i in range(k):
        s_out, s_in = sides[i], sides[i - 1]
        p = corners[i]
        d_out = s_out.positions[1] - s_out.positions[0]
        d_back = s_in.positions[-2] - s_in.positions[-1]
        a_left, tot = _corner_angle(cv, p, int(s_out.faces[0]), d_out, int(s_in.faces[-1]), d_back)
        angles[i] = (tot - a_left) if flip else a_left
    # bends of the sides at vertices (saddles / boundary)
    bend = 0.0
    for s in sides:
        for j in range(1, len(s.points) - 1):
            v = int(s.vertices[j])
            if v < 0:
                continue
            a_left, tot = _corner_angle(cv, cv.vertex_point(v), int(s.faces[j]),
                                        s.positions[j + 1] - s.positions[j], int(s.faces[j - 1]),
                                        s.positions[j - 1] - s.positions[j])
            beta = (tot - a_left) if flip else a_left
            bend += np.pi - beta
    excess = float(angles.sum() - (k - 2) * np.pi)
    iv = np.flatnonzero(inside_v)
    curvature = float(cv.angle_defect[iv].sum())
    if cv.parent is not None:                            # vertices of the split mesh -> input vertices
        iv = np.unique(cv.parent[iv])
    return GeodesicPolygon(list(corners), list(sides), np.array([s.length for s in sides]), angles, frac,
                           np.flatnonzero(inside_face), cut, area, iv, excess,
                           curvature, float(bend))


def geodesic_polygon(V, F, points) -> GeodesicPolygon:
    r"""A closed polygon of shortest geodesics, its interior, area and angles (§16.2.3).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    points : sequence of int or MeshPoint
        At least three corners.

    Returns
    -------
    GeodesicPolygon
        Sides, interior angles, per-face inside fraction, interior faces,
        area, enclosed curvature and angle excess.  On a closed surface the
        interior is the smaller of the two regions bounded by the sides.

    Raises
    ------
    ValueError
        Fewer than three corners, coincident consecutive corners, bad
        points, non-manifold mesh.

    Notes
    -----
    *Interior by flooding.*  Every crossing of a side with a mesh edge
    :math:`(u, w)` is marked with a sign :math:`\pm1` (which side of the
    curve :math:`w` is on).  Flooding the vertex graph from any vertex and
    adding the marks of the crossed edges gives a winding number :math:`w_v`
    (0 outside, 1 inside) — a flood that knows when it crosses the curve.
    A face's inside area is then exact: :math:`w(c_0)A_f` plus, for every
    *chord* of the curve through the face, the signed area of the part cut
    off on the far side of the corner :math:`c_0` (a polygon of the chord and
    the face boundary).  Curve points at mesh vertices are moved off by
    :math:`10^{-7}h` first so every vertex has a winding number.

    *Angles* are measured intrinsically at each corner (in the face, across
    the edge, or in the cone of a vertex).  Gauss–Bonnet for a geodesic
    polygon with :math:`k` corners:

    .. math:: \sum_i \alpha_i - (k-2)\pi = \int_T K\,dA,

    and on a polyhedral surface :math:`\int_T K\,dA = \sum_{v\in T}(2\pi-\Theta_v)`
    plus ``bend_turning`` :math:`=\sum(\pi-\beta)` for sides bending around
    saddle vertices: ``angle_excess = enclosed_curvature + bend_turning``.

    References
    ----------
    Course notes §16.2.3; do Carmo, *Differential Geometry of Curves and
    Surfaces*, §4-5; K. Polthier, M. Schmies, "Straightest geodesics on
    polyhedral surfaces", 1998.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(3)
    >>> T = geodesic_polygon(V, F, [0, 30, 60])
    >>> bool(abs(T.angle_excess - T.enclosed_curvature) < 1e-8)
    True
    """
    return polygon(CanvasBase(V, F), points)


def geodesic_triangle(V, F, p1, p2, p3) -> GeodesicPolygon:
    r"""Geodesic triangle: three shortest geodesics, interior faces, area, angles (§16.2.3).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    p1, p2, p3 : int or MeshPoint

    Returns
    -------
    GeodesicPolygon
        ``sides`` (3 MeshCurve), ``interior_faces``, ``area``, ``angles`` (3,),
        ``angle_excess`` :math:`=\alpha_1+\alpha_2+\alpha_3-\pi`.

    Notes
    -----
    Gauss–Bonnet: :math:`\alpha_1+\alpha_2+\alpha_3 - \pi = \int_T K\,dA`; on a
    plane the angles sum to :math:`\pi`, on the unit sphere the excess is the
    area.  See :func:`geodesic_polygon`.

    References
    ----------
    do Carmo, *Differential Geometry of Curves and Surfaces*, §4-5.

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]); F = np.array([[0, 1, 2], [0, 2, 3]])
    >>> T = geodesic_triangle(V, F, 0, 1, 3)
    >>> round(T.area, 6), bool(abs(T.angles.sum() - np.pi) < 1e-12)
    (0.5, True)
    """
    return polygon(CanvasBase(V, F), [p1, p2, p3])
