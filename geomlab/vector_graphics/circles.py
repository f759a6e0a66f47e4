r"""Geodesic circles (course notes §16.2.2): isolines of a geodesic distance field.

A circle of centre :math:`c` and radius :math:`r` is :math:`\{x : d_M(c, x) = r\}`.
On a mesh the distance :math:`d_c` is a per-vertex field (heat method, exact
MMP windows or a Steiner graph, :data:`~.base.DISTANCE_METHODS`) and the circle is
its level set, extracted by marching triangles (:func:`distance_isolines`).
The circle through three points is centred where the three distance fields
agree (:func:`agreement_point`, also used for the apex of §16.2.4).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import as_field, as_nonnegative_int, as_positive, as_real, check_mesh
from ..geodesics.polyhedral import MeshTopology
from ..meshpoint import MeshPoint
from .base import CanvasBase
from .mesh_points import MeshCurve
from .segments import segment

__all__ = ["distance_isolines", "GeodesicCircle", "geodesic_circle", "circle_through_points",
           "circle", "circle_through", "agreement_point"]


def distance_isolines(V, F, u, value) -> list:
    r"""The level set :math:`u = \text{value}` of a per-vertex field as closed/open mesh curves (§16.2.2).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        A triangle mesh; a non-manifold one is chained on
        :func:`geomlab.mesh.make_manifold` ``(V, F)`` (same faces, so the
        curves' MeshPoints refer to the input faces; a curve ends where it
        meets an edge with three or more faces).
    u : (n,) array_like of float
        Per-vertex values (linear in each face); ``inf`` counts as above every level.
    value : float

    Returns
    -------
    curves : list of MeshCurve
        The connected components of the level set, each chained into a
        polyline of edge points; ``closed`` for loops.  Oriented with the
        region :math:`u < \text{value}` on the left (counter-clockwise around
        a circle's centre seen from outside).

    Notes
    -----
    Marching triangles: an edge :math:`(i, j)` with :math:`u_i < \ell \le u_j`
    is crossed at :math:`x = v_i + \lambda (v_j - v_i)`,
    :math:`\lambda = (\ell - u_i)/(u_j - u_i)`; a face has 0 or 2 crossed
    edges, joined by a segment.  The segments are chained through their shared
    edge points.  Crossings are computed for all edges at once (vectorized).

    References
    ----------
    W. Lorensen, H. Cline, "Marching cubes", SIGGRAPH 1987 (the 2D/triangle case).

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]); F = np.array([[0, 1, 2], [0, 2, 3]])
    >>> (c,) = distance_isolines(V, F, V[:, 0], 0.5)
    >>> c.closed, np.round(c.positions, 3).tolist()
    (False, [[0.5, 0.0, 0.0], [0.5, 0.5, 0.0], [0.5, 1.0, 0.0]])
    """
    V, F = check_mesh(V, F)
    u = np.asarray(u)
    if u.dtype.kind not in "fiu" or u.shape != (V.shape[0],):
        as_field(u, V.shape[0], name="u")                   # raises: names the wrong dtype or shape
    u = u.astype(np.float64)
    if np.isnan(u).any() or (u == -np.inf).any():
        i = int(np.flatnonzero(np.isnan(u) | (u == -np.inf))[0])
        raise ValueError(f"u: contains {u[i]} at vertex {i}; expected finite values (or +inf on unreached vertices)")
    value = as_real(value, name="value")
    topo, V, F, parent = MeshTopology.of_any_mesh(V, F)   # non-manifold: chain on the split mesh
    if parent is not None:
        u = u[parent]
    E, FE = topo.edges, topo.face_edges
    above = u >= value
    ua, ub = u[E[:, 0]], u[E[:, 1]]
    crossed = above[E[:, 0]] != above[E[:, 1]]
    with np.errstate(invalid="ignore", divide="ignore"):
        lam = np.where(crossed & np.isfinite(ua) & np.isfinite(ub), (value - ua) / (ub - ua), np.nan)
    lam = np.where(crossed & ~np.isfinite(ub), 0.0, lam)        # an infinite end: crossing at the finite end
    lam = np.where(crossed & ~np.isfinite(ua), 1.0, lam)
    lam = np.clip(lam, 0.0, 1.0)
    X = V[E[:, 0]] + lam[:, None] * (V[E[:, 1]] - V[E[:, 0]])
    fc = crossed[FE]                                              # (m, 3)
    faces = np.flatnonzero(fc.sum(1) == 2)
    if faces.size == 0:
        return []
    # the two crossed edges of each face, oriented so that u < value lies on the left
    loc = np.argsort(~fc[faces], axis=1, kind="stable")[:, :2]
    e1 = FE[faces, loc[:, 0]]
    e2 = FE[faces, loc[:, 1]]
    N = np.cross(V[F[faces, 1]] - V[F[faces, 0]], V[F[faces, 2]] - V[F[faces, 0]])
    below = ~above[F[faces]]
    Y = (V[F[faces]] * below[:, :, None]).sum(1) / np.maximum(below.sum(1), 1)[:, None]
    s = np.einsum("ij,ij->i", N, np.cross(X[e2] - X[e1], Y - X[e1]))
    swap = s < 0
    e1, e2 = np.where(swap, e2, e1), np.where(swap, e1, e2)
    nxt = {int(a): (int(b), int(f)) for a, b, f in zip(e1, e2, faces)}
    has_prev = set(int(b) for b in e2)
    curves = []
    used = set()
    starts = [int(a) for a in e1 if int(a) not in has_prev] + [int(a) for a in e1]
    for s0 in starts:
        if s0 in used:
            continue
        chain, fcs = [s0], []
        cur = s0
        closed = False
        for _ in range(len(nxt) + 1):
            used.add(cur)
            if cur not in nxt:
                break
            b, f = nxt[cur]
            fcs.append(f)
            if b == s0:
                closed = True
                break
            chain.append(b)
            cur = b
        pts = []
        for k, e in enumerate(chain):
            f = fcs[k] if k < len(fcs) else fcs[-1]
            bb = np.zeros(3)
            i, j = E[e]
            bb[list(F[f]).index(i)] = 1 - lam[e]
            bb[list(F[f]).index(j)] = lam[e]
            pts.append(MeshPoint(int(f), tuple(bb)))
        curves.append(MeshCurve(pts, X[chain].copy(), np.array(fcs, dtype=np.int64), closed))
    return curves


@dataclass
class GeodesicCircle:
    """A geodesic circle: ``center`` (MeshPoint), ``radius``, ``curves`` (list of MeshCurve), ``distance`` (n,)."""

    center: MeshPoint
    radius: float
    curves: list
    distance: np.ndarray

    @property
    def length(self) -> float:
        """Total length of all components (the circumference)."""
        return float(sum(c.length for c in self.curves))


def circle(cv: CanvasBase, center, radius, *, method: str | None = None) -> GeodesicCircle:
    r"""Geodesic circle :math:`\{x : d_c(x) = r\}` on a canvas (§16.2.2).

    Parameters
    ----------
    cv : CanvasBase
        The mesh (a :class:`~geomlab.vector_graphics.SurfaceCanvas`).
    center : int or MeshPoint
    radius : float
        Positive radius.
    method : {"heat", "exact", "graph"}, optional, keyword-only
        Default: the canvas' method.

    Returns
    -------
    GeodesicCircle
        See :func:`geodesic_circle`; ``distance`` is on the input vertices.
    """
    c = cv.as_point(center, name="center")
    r = as_positive(radius, name="radius")
    d = cv.canvas_distance(c, method=method)
    return GeodesicCircle(c, r, distance_isolines(cv.V, cv.F, d, r), cv.to_input(d))


def circle_through(cv: CanvasBase, p1, p2, p3, *, method: str | None = None, refine: int = 3) -> GeodesicCircle:
    """Geodesic circle through three points on a canvas (§16.2.2).

    Parameters
    ----------
    cv : CanvasBase
    p1, p2, p3 : int or MeshPoint
    method : {"heat", "exact", "graph"}, optional, keyword-only
    refine : int, keyword-only
        Bias corrections, see :func:`circle_through_points`.

    Returns
    -------
    GeodesicCircle
    """
    refine = as_nonnegative_int(refine, name="refine")
    P = [cv.as_point(p, name=f"p{i + 1}") for i, p in enumerate((p1, p2, p3))]
    D = np.stack([cv.canvas_distance(p, method=method) for p in P])      # (3, n2)
    c, r = agreement_point(cv, D, np.zeros(3))
    for _ in range(refine):       # remove the field's bias: shift d_i by (true length - d_i(c))
        L = np.array([segment(cv, c, p).length for p in P])
        if np.ptp(L) <= 1e-9 * max(L.max(), 1e-300):
            break
        dc = D[:, cv.F[c.face]] @ np.asarray(c.bary)
        D = D + (L - dc)[:, None]
        c, r = agreement_point(cv, D, np.zeros(3))
    return circle(cv, c, r, method=method)


def agreement_point(cv: CanvasBase, D, targets, *, mode: str = "equal", side_test=None):
    r"""The mesh point where piecewise-linear distance fields agree (§16.2.2, §16.2.4).

    Parameters
    ----------
    cv : CanvasBase
    D : (k, n2) ndarray of float
        Distance fields on the canvas' vertices (``inf`` where unreached).
    targets : (k,) array_like of float
        With ``mode="targets"``: the wanted values :math:`r_i`.
    mode : {"equal", "targets"}, keyword-only
        Minimise the variance :math:`\sum_i (D_i - \bar D)^2` (centre of a
        circle through points) or :math:`\sum_i (D_i - r_i)^2` (intersection of
        circles).
    side_test : callable, optional, keyword-only
        ``side_test(X (j, 3)) -> (j,) bool``: only points where it holds.

    Returns
    -------
    point : MeshPoint
    value : float
        The common value :math:`\bar D` at the point (``nan`` for ``mode="targets"``).

    Raises
    ------
    ValueError
        No vertex or face qualifies (unreachable points, empty side).

    Notes
    -----
    First over the vertices, then exactly inside the faces of the two-ring of
    the best ones: with the fields linear in the barycentric coordinates
    :math:`b` of a face the objective is a quadratic :math:`b^\top Q b`,
    minimised over the triangle (KKT system, then its edges).  Among vertices
    agreeing almost as well, the ones with the smallest common distance are
    taken (on a sphere the fields also agree at the antipode).
    """
    V, F = cv.V, cv.F
    with np.errstate(invalid="ignore"):                        # inf - inf on unreached vertices
        if mode == "equal":
            R = D - D.mean(0)
        else:
            R = D - np.asarray(targets)[:, None]
        obj = (R ** 2).sum(0)
    obj = np.where(np.isfinite(obj), obj, np.inf)
    if side_test is not None:
        obj = np.where(side_test(V), obj, np.inf)
    if not np.isfinite(obj).any():
        raise ValueError("no vertex satisfies the construction (unreachable points or empty side)")
    if mode == "equal":
        # the fields also agree far away (on a sphere at the antipode, with radius pi - r):
        # among the near-agreeing vertices take those with the smallest common distance
        good = np.flatnonzero(np.sqrt(obj) <= np.sqrt(obj.min()) + cv.mean_edge_length)
        order = good[np.argsort(np.nanmean(np.where(np.isfinite(D[:, good]), D[:, good], np.inf), 0))][:4]
    else:
        order = np.argsort(obj)[:4]
    faces = np.unique(np.concatenate([cv.vertex_faces(int(v)) for v in order]))
    # one-ring of the one-ring for robustness
    faces = np.unique(np.concatenate([cv.vertex_faces(int(v)) for v in np.unique(F[faces])]))
    best = (np.inf, None)
    for f in faces:
        Df = D[:, F[f]]                                            # (k, 3 corners)
        if not np.all(np.isfinite(Df)):
            continue
        Rf = Df - Df.mean(0) if mode == "equal" else Df - np.asarray(targets)[:, None]
        b = _min_quadratic_on_simplex(Rf)
        if side_test is not None and not side_test((b @ V[F[f]])[None])[0]:
            continue
        val = float(((Rf @ b) ** 2).sum())
        if val < best[0]:
            best = (val, (int(f), b))
    if best[1] is None:
        raise ValueError("no face satisfies the construction")
    f, b = best[1]
    mp = MeshPoint(f, tuple(b))
    return mp, float((D[:, F[f]] @ b).mean()) if mode == "equal" else float("nan")


def _min_quadratic_on_simplex(R):
    r"""argmin over the triangle simplex of :math:`\sum_i (r_i\cdot b)^2`, R (k, 3)."""
    Q = R.T @ R
    K = np.zeros((4, 4))
    K[:3, :3] = 2 * Q
    K[:3, 3] = K[3, :3] = 1.0
    sol = np.linalg.lstsq(K, np.array([0, 0, 0, 1.0]), rcond=None)[0][:3]
    cands = []
    if sol.min() >= -1e-12:
        cands.append(np.clip(sol, 0, None) / np.clip(sol, 0, None).sum())
    for i, j in ((0, 1), (1, 2), (2, 0)):
        e = np.zeros(3); e[i] = 1.0
        g = np.zeros(3); g[j] = 1.0
        d = g - e                                         # b = e + t d, t in [0, 1]
        a2 = d @ Q @ d
        a1 = 2 * e @ Q @ d
        t = 0.0 if a2 <= 1e-300 else float(np.clip(-a1 / (2 * a2), 0, 1))
        cands.append(e + t * d)
        cands.append(e)
    vals = [b @ Q @ b for b in cands]
    return cands[int(np.argmin(vals))]


def geodesic_circle(V, F, center, radius, *, method: str = "heat") -> GeodesicCircle:
    r"""Geodesic circle of centre ``center`` and radius ``radius`` (§16.2.2).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    center : int or MeshPoint
    radius : float
        Positive radius.
    method : {"heat", "exact", "graph"}, keyword-only
        How the distance field :math:`d_c` is computed.

    Returns
    -------
    GeodesicCircle
        ``curves``: the isoline(s) :math:`d_c = r` (several components when
        the circle wraps around a handle, none if :math:`r` exceeds the
        largest distance); ``distance``: the field :math:`d_c` (n,).

    Raises
    ------
    ValueError
        Invalid mesh, center or radius.

    Notes
    -----
    :math:`C(c, r) = \{x \in M : d_M(c, x) = r\}` with :math:`d_M` the geodesic
    distance; extracted from the piecewise-linear interpolant of the
    per-vertex field :math:`d_c` by marching triangles
    (:func:`distance_isolines`).  On the unit sphere its length is
    :math:`2\pi\sin r` (not :math:`2\pi r`): the Bertrand–Diguet–Puiseux
    theorem :math:`K = \lim_{r\to 0} 3(2\pi r - L(r))/(\pi r^3)`.

    References
    ----------
    Course notes §16.2.2; K. Crane et al., "Geodesics in Heat", 2013; do Carmo §4-6.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(3)
    >>> circ = geodesic_circle(V, F, 0, 1.0)
    >>> bool(abs(circ.length / (2 * np.pi * np.sin(1.0)) - 1) < 0.05)
    True
    """
    return circle(CanvasBase(V, F, distance=method), center, radius)


def circle_through_points(V, F, p1, p2, p3, *, method: str = "heat", refine: int = 3) -> GeodesicCircle:
    r"""The geodesic circle through three points (§16.2.2).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
    p1, p2, p3 : int or MeshPoint
    method : {"heat", "exact", "graph"}, keyword-only
    refine : int, keyword-only
        Bias corrections: each field is shifted so that it equals the true
        geodesic length (:func:`geodesic_segment`) at the current centre, and
        the centre is recomputed.

    Returns
    -------
    GeodesicCircle
        Centre :math:`c` where the three distance fields agree, radius
        :math:`r = (d_1 + d_2 + d_3)(c)/3`, and the circle :math:`d_c = r`.

    Notes
    -----
    The centre minimises the variance of the three distances,

    .. math:: \operatorname{Var}(c) = \tfrac13\sum_i (d_i(c) - \bar d(c))^2 ,

    first over the vertices, then exactly inside the faces around the best
    vertices: with :math:`d_i` linear in the barycentric coordinates
    :math:`b` of a face, :math:`\operatorname{Var} = b^\top Q b` is a
    quadratic minimised over the triangle (KKT system, then its edges).  The
    circle is then extracted from :math:`d_c` as in :func:`geodesic_circle`.
    A circle through three points exists only if the fields agree somewhere
    (not for three points on one line of the plane); on a sphere they agree
    at two antipodal points, and the smaller radius is taken.

    References
    ----------
    Course notes §16.2.2.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(3)
    >>> circ = circle_through_points(V, F, 0, 10, 20)
    >>> d = [circ.distance[v] for v in (0, 10, 20)]
    >>> bool(np.ptp(d) < 0.05 * circ.radius)
    True
    """
    return circle_through(CanvasBase(V, F, distance=method), p1, p2, p3, refine=refine)

