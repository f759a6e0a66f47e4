r"""Local methods for point-to-point geodesic paths (§15.5).

A *triangle strip* is a sequence of faces, each sharing an edge (a *portal*)
with the next.  Unfolded into the plane one triangle at a time (by
intersecting circles), the shortest path inside the strip between a point
of the first and a point of the last face is found by the *funnel*
algorithm (Lee & Preparata 1984): the path can only turn at reflex
vertices of the strip's boundary.  Mapped back onto the mesh it is a
geodesic, and a shortest one if the strip is the right one.

*Straightening* (§15.5.3) corrects the strip: where the path bends at a
vertex whose angle on the side away from the strip is less than
:math:`\pi`, the strip is re-routed through that other half of the vertex's
1-ring and the funnel runs again, until both angles at every bend are
:math:`\ge\pi`.

================================  ============================================
:func:`unfold_strip`              planar layout of a strip (§15.5.1)
:func:`shortest_path_in_strip`    funnel algorithm in the unfolded strip (§15.5.2)
:func:`straighten_path`           funnel and vertex flips until the path is a
                                  geodesic (§15.5.3)
:class:`StripGeodesics`           the same on one mesh, set up once
                                  (chapter 16 uses it for every segment)
:class:`StripPath`                result: final strip, polyline of mesh points,
                                  length, where it crosses every portal
================================  ============================================
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._validate import as_index, as_nonnegative_int, check_mesh
from ..ddg import corner_angles
from ..meshpoint import MeshPoint, bary_in_face
from .polyhedral import MeshTopology

__all__ = ["unfold_strip", "shortest_path_in_strip", "straighten_path", "StripPath", "StripGeodesics"]

_SNAP = 1e-10          # relative: a crossing this close to an edge end is the vertex; a weight this small is 0
_MERGE = 1e-12         # relative to the mean edge length: path points this close are one point


def _as_faces_list(faces, m):
    faces = np.atleast_1d(np.asarray(faces))
    if faces.ndim != 1 or faces.size == 0 or not np.issubdtype(faces.dtype, np.integer):
        raise ValueError(f"faces: expected a non-empty 1-D sequence of face indices, got {faces!r}")
    return [as_index(int(f), m, name="faces") for f in faces]


@dataclass
class StripPath:
    r"""A shortest path inside a triangle strip, mapped onto the mesh (§15.5).

    Attributes
    ----------
    faces : (k,) ndarray of int64
        The strip (for :meth:`StripGeodesics.straighten`: the final,
        re-routed strip).
    point_faces : (p,) ndarray of int64
    point_bary : (p, 3) ndarray of float
        The path's points as (face, barycentric coordinates): the source,
        every portal crossing, the target.  A path through a vertex crosses
        several portals there; those crossings are one point.
    positions : (p, 3) ndarray of float
        Their 3D positions.
    piece_faces : (p - 1,) ndarray of int64
        Face containing the straight piece from point ``j`` to point ``j + 1``.
    vertices : (p,) ndarray of int64
        Mesh vertex at each point, ``-1`` where the point is not a vertex.
    length : float
        Length of the polyline.
    crossings : (k - 1, 3) ndarray of float
        Where the path crosses portal ``t`` (between ``faces[t]`` and ``faces[t + 1]``).
    portals : (k - 1, 2) ndarray of int64
        ``(left, right)`` end vertices of every portal, seen walking along the strip.
    n_flips : int
        Vertex flips done by straightening (0 for a plain funnel path).
    """

    faces: np.ndarray
    point_faces: np.ndarray
    point_bary: np.ndarray
    positions: np.ndarray
    piece_faces: np.ndarray
    vertices: np.ndarray
    length: float
    crossings: np.ndarray
    portals: np.ndarray
    n_flips: int = 0

    @property
    def points(self) -> list:
        """The path's points as a list of :class:`~geomlab.meshpoint.MeshPoint`."""
        return [MeshPoint(int(f), tuple(b)) for f, b in zip(self.point_faces, self.point_bary)]


@dataclass(frozen=True)
class _End:
    """An end point of a strip path: as given (a MeshPoint), its position, support and vertex."""

    point: MeshPoint
    position: np.ndarray
    support: frozenset
    vertex: int


class StripGeodesics:
    r"""Unfolding, funnel and straightening of triangle strips on one mesh (§15.5).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        Any triangle mesh for :meth:`unfold` and :meth:`shortest_path`;
        :meth:`straighten` and :meth:`walk_around` walk across edges and need a
        manifold mesh (see :func:`geomlab.mesh.make_manifold`).
    topology : geomlab.geodesics.polyhedral.MeshTopology, optional, keyword-only
        The topology of ``F`` when the caller has built it already (else it is
        built on first use).

    Attributes
    ----------
    V, F : the validated mesh.
    mean_edge_length : float
        Scale of the mesh (path points closer than ``1e-12`` times it are merged).
    topology : MeshTopology
        Face neighbours and boundary vertices (built on first use).
    corner_angles : (m, 3) ndarray of float
    total_angle : (n,) ndarray of float
        :math:`\Theta_v`, the sum of the corner angles at every vertex.

    Raises
    ------
    ValueError
        Invalid mesh, ``topology`` not the topology of ``F``.

    Notes
    -----
    One object serves many queries: chapter 16 straightens every geodesic
    segment with one :class:`StripGeodesics` per canvas.

    References
    ----------
    D. T. Lee, F. P. Preparata, "Euclidean shortest paths in the presence of
    rectilinear barriers", Networks 14(3), 1984; J. S. B. Mitchell, D. M. Mount,
    C. H. Papadimitriou, "The discrete geodesic problem", SIAM J. Comput. 16,
    1987; N. Sharp, K. Crane, "You can find geodesic paths in triangle meshes
    by just flipping edges", ACM Trans. Graph. 39(6), 2020.

    Examples
    --------
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 1]]); F = np.array([[0, 1, 2], [1, 3, 2]])
    >>> P = StripGeodesics(V, F).shortest_path([0, 1], 0, 3)
    >>> bool(np.isclose(P.length, np.sqrt(0.5) + np.sqrt(1.5))), P.portals.tolist()
    (True, [[2, 1]])
    """

    def __init__(self, V, F, *, topology=None):
        V, F = check_mesh(V, F)
        if topology is not None and not (isinstance(topology, MeshTopology) and topology.F.shape == F.shape
                                         and np.array_equal(topology.F, F)):
            raise ValueError("topology: expected the MeshTopology of F "
                             "(geomlab.geodesics.polyhedral.MeshTopology(F, len(V))) or None")
        self.V, self.F = V, F
        self._topology = topology
        self._corner_angles = None
        self._total_angle = None
        lengths = np.linalg.norm(V[F] - V[F[:, [1, 2, 0]]], axis=2)
        self.mean_edge_length = float(lengths.mean()) if lengths.size else 0.0

    # ------------------------------------------------------------------ lazily built mesh data
    @property
    def topology(self) -> MeshTopology:
        """Face neighbours across edges and boundary vertices (needs a manifold mesh)."""
        if self._topology is None:
            self._topology = MeshTopology(self.F, self.V.shape[0])
        return self._topology

    @property
    def corner_angles(self) -> np.ndarray:
        """Corner angles (m, 3), see :func:`geomlab.ddg.corner_angles`."""
        if self._corner_angles is None:
            self._corner_angles = corner_angles(self.V, self.F)
        return self._corner_angles

    @property
    def total_angle(self) -> np.ndarray:
        r""":math:`\Theta_v`, the sum of the corner angles at every vertex (n,)."""
        if self._total_angle is None:
            self._total_angle = np.bincount(self.F.ravel(), weights=self.corner_angles.ravel(),
                                            minlength=self.V.shape[0])
        return self._total_angle

    # ------------------------------------------------------------------ points
    def support(self, point, *, name: str = "point") -> np.ndarray:
        """Vertices of ``point.face`` with a non-zero weight: 1 for a vertex, 2 on an edge, 3 inside."""
        if not isinstance(point, MeshPoint):
            raise ValueError(f"{name}: expected a MeshPoint, got {type(point).__name__}")
        f = as_index(point.face, self.F.shape[0], name=f"{name}: MeshPoint.face")
        return self.F[f][np.asarray(point.bary) > _SNAP]

    def _end(self, p, face, name):
        F = self.F
        if isinstance(p, MeshPoint):
            sup = self.support(p, name=name)
            if not set(sup.tolist()) <= set(F[face].tolist()):
                raise ValueError(f"{name}: MeshPoint in face {p.face} does not lie on face {face}; "
                                 f"expected a point of face {face}")
            mp = p
        else:
            v = as_index(p, self.V.shape[0], name=name)
            if v not in F[face]:
                raise ValueError(f"{name}: vertex {v} is not a corner of face {face}")
            mp = MeshPoint(face, tuple((F[face] == v).astype(float)))
            sup = np.array([v])
        X = np.asarray(mp.bary) @ self.V[F[mp.face]]
        return _End(mp, X, frozenset(int(u) for u in sup), int(sup[0]) if len(sup) == 1 else -1)

    def _bary(self, end: _End, face: int) -> np.ndarray:
        """Barycentric coordinates of an end point in ``face`` (a face it lies on)."""
        if end.point.face == face:
            return np.asarray(end.point.bary)
        return bary_in_face(self.V, self.F, face, end.position)

    # ------------------------------------------------------------------ §15.5.1 unfolding
    def unfold(self, faces):
        r"""Planar layout of a strip, one copy of every face (§15.5.1).

        Parameters
        ----------
        faces : (k,) sequence of int
            Consecutive faces share an edge.

        Returns
        -------
        C : (k, 3, 2) ndarray of float
            Corners of ``faces[t]`` in the plane, in the order of ``F[faces[t]]``.
            The first face has its first corner at the origin and its second on
            the positive x-axis; every next face is placed on the far side of
            its portal with its edge lengths preserved.
        portal_corners : (k - 1, 2) ndarray of int64
            Corners (0, 1 or 2) of ``faces[t]`` at the left and right end of
            portal ``t``, seen walking along the strip.

        Raises
        ------
        ValueError
            Bad face indices, consecutive faces that do not share an edge.

        Notes
        -----
        The third corner :math:`z` of the next face, across the portal
        :math:`(u, w)`, is at :math:`u' + x\,\hat e + y\,\hat e^\perp` with
        :math:`x = (z - u)\cdot e/|e|`, :math:`y = |(z - u)\times e|/|e|`,
        :math:`e = w - u`, on the side of :math:`\hat e^\perp` opposite the
        previous face: the intersection of the circles of radii
        :math:`|z - u|`, :math:`|z - w|` around :math:`u'`, :math:`w'`.  A face
        winding around a vertex several times gets its own copy each time.
        """
        S = _as_faces_list(faces, self.F.shape[0])
        return self._unfold(np.asarray(S, dtype=np.int64))

    def _unfold(self, S):
        V, F = self.V, self.F
        T = len(S)
        F0, F1 = F[S[:-1]], F[S[1:]]                                  # (T-1, 3)
        in1 = (F0[:, :, None] == F1[:, None, :]).any(2)                # corners of f0 shared with f1
        in0 = (F1[:, :, None] == F0[:, None, :]).any(2)
        bad = (in1.sum(1) != 2) | (in0.sum(1) != 2)
        if bad.any():
            t = int(np.flatnonzero(bad)[0])
            raise ValueError(f"faces: faces {int(S[t])} and {int(S[t + 1])} do not share an edge; "
                             "expected a strip of adjacent faces")
        m0 = np.argmin(in1, axis=1)                                     # corner of f0 not shared
        z1 = np.argmin(in0, axis=1)                                     # corner of f1 not shared
        r = np.arange(T - 1)
        ku, kw = (m0 + 1) % 3, (m0 + 2) % 3                             # corners of f0 on the portal
        u, w, z = F0[r, ku], F0[r, kw], F1[r, z1]
        e3 = V[w] - V[u]
        L = np.linalg.norm(e3, axis=1)
        rz = V[z] - V[u]
        xx = (rz * e3).sum(1) / L
        yy = np.linalg.norm(np.cross(rz, e3), axis=1) / L
        pu = np.argmax(F1 == u[:, None], axis=1)                        # u, w among the corners of f1
        pw = np.argmax(F1 == w[:, None], axis=1)
        a, b, c = V[F[S[0]]]
        lab = float(np.linalg.norm(b - a))
        Cl = [[[0.0, 0.0], [lab, 0.0],
               [float((c - a) @ (b - a)) / lab, float(np.linalg.norm(np.cross(c - a, b - a))) / lab]]]
        xx, yy = xx.tolist(), yy.tolist()
        kul, kwl, m0l, pul, pwl, z1l = ku.tolist(), kw.tolist(), m0.tolist(), pu.tolist(), pw.tolist(), z1.tolist()
        for t in range(1, T):
            prev = Cl[t - 1]
            A2, B2, P2 = prev[kul[t - 1]], prev[kwl[t - 1]], prev[m0l[t - 1]]
            ex, ey = B2[0] - A2[0], B2[1] - A2[1]
            ln = math.hypot(ex, ey) or 1e-300
            ex, ey = ex / ln, ey / ln
            sgn = 1.0 if (-ey * (P2[0] - A2[0]) + ex * (P2[1] - A2[1])) > 0 else -1.0
            x, y = xx[t - 1], yy[t - 1]
            Z2 = [A2[0] + x * ex + sgn * y * ey, A2[1] + x * ey - sgn * y * ex]
            row = [None, None, None]
            row[pul[t - 1]], row[pwl[t - 1]], row[z1l[t - 1]] = A2, B2, Z2
            Cl.append(row)
        C = np.array(Cl, dtype=float).reshape(T, 3, 2)
        # left/right ends of each portal seen from the opposite corner (the unfolding of a consistently
        # oriented mesh is counter-clockwise: corner m+1 on the right, m+2 on the left)
        P, A, B = C[r, m0], C[r, ku], C[r, kw]
        cr = (A - P)[:, 0] * (B - P)[:, 1] - (A - P)[:, 1] * (B - P)[:, 0]
        ccw = cr >= -1e-12 * np.linalg.norm(A - P, axis=1) * np.linalg.norm(B - P, axis=1)
        corners = np.column_stack([np.where(ccw, kw, ku), np.where(ccw, ku, kw)]).astype(np.int64)
        return C, corners.reshape(T - 1, 2)

    # ------------------------------------------------------------------ §15.5.2 funnel
    def shortest_path(self, faces, source, target) -> StripPath:
        r"""Shortest path inside a strip by unfolding and the funnel algorithm (§15.5.2).

        Parameters
        ----------
        faces : (k,) sequence of int
        source, target : int or MeshPoint
            A vertex of ``faces[0]`` (``faces[-1]``) or a mesh point lying on
            it (a vertex or edge point may be given in a neighbouring face).

        Returns
        -------
        StripPath
            ``n_flips = 0``; see :func:`shortest_path_in_strip`.

        Raises
        ------
        ValueError
            Bad faces or points, a point not on its end face.
        """
        S = _as_faces_list(faces, self.F.shape[0])
        s, t = self._end(source, S[0], "source"), self._end(target, S[-1], "target")
        return self._path_in(S, s, t)[0]

    def _path_in(self, strip, s: _End, t: _End):
        """Funnel path in the strip: (StripPath, vertex runs [(v, first face, last face, point index)])."""
        V, F = self.V, self.F
        S = np.asarray(strip, dtype=np.int64)
        C, corners = self._unfold(S)
        bp, bq = self._bary(s, int(S[0])), self._bary(t, int(S[-1]))
        s2, e2 = bp @ C[0], bq @ C[-1]
        T1 = len(S) - 1
        r = np.arange(T1)
        kl, kr = corners[:, 0], corners[:, 1]
        L2, R2 = C[r, kl], C[r, kr]
        il, ir = F[S[:-1], kl], F[S[:-1], kr]
        apexes = _funnel(s2, e2, L2, R2)
        pts2 = np.array([a_[0] for a_ in apexes])
        idx = np.array([a_[1] for a_ in apexes])
        # crossing of every portal with the funnel path (vectorized)
        seg = np.searchsorted(idx, r + 1, side="left") - 1          # idx[seg] < t+1 <= idx[seg+1]
        A2, B2 = pts2[seg], pts2[seg + 1]
        d, e, wv = B2 - A2, L2 - R2, A2 - R2
        den = d[:, 0] * e[:, 1] - d[:, 1] * e[:, 0]
        with np.errstate(divide="ignore", invalid="ignore"):
            lam = (d[:, 0] * wv[:, 1] - d[:, 1] * wv[:, 0]) / den
        bad = ~np.isfinite(lam)
        lam[bad] = (np.linalg.norm(A2 - L2, axis=1) < np.linalg.norm(A2 - R2, axis=1))[bad].astype(float)
        lam = np.clip(lam, 0.0, 1.0)
        lam[lam < _SNAP] = 0.0
        lam[lam > 1 - _SNAP] = 1.0
        X = (1 - lam[:, None]) * V[ir] + lam[:, None] * V[il]
        pb = np.zeros((T1, 3))
        pb[r, kr] = 1 - lam
        pb[r, kl] += lam
        cverts = np.where(lam == 0.0, ir, np.where(lam == 1.0, il, -1))
        pos = np.vstack([s.position[None], X, t.position[None]])
        pfaces = np.concatenate([[s.point.face], S[:-1], [t.point.face]]).astype(np.int64)
        pbary = np.vstack([np.asarray(s.point.bary)[None], pb, np.asarray(t.point.bary)[None]])
        verts = np.concatenate([[s.vertex], cverts, [t.vertex]]).astype(np.int64)
        # merge coincident consecutive points (a path through a vertex crosses several portals there)
        K = len(pos) - 1
        tol = _MERGE * max(self.mean_edge_length, 1e-300)
        keep, kfaces = [0], []
        for j in range(1, K + 1):
            if np.linalg.norm(pos[j] - pos[keep[-1]]) <= tol:
                if j == K and len(keep) > 1:
                    keep[-1] = j
                elif j == K:                                    # source = target: keep both ends
                    kfaces.append(int(S[j - 1]))
                    keep.append(j)
                continue
            kfaces.append(int(S[j - 1]))                        # piece j-1 -> j lies in strip[j-1]
            keep.append(j)
        keep = np.array(keep)
        P = pos[keep]
        path = StripPath(S.copy(), pfaces[keep], pbary[keep], P, np.array(kfaces, dtype=np.int64), verts[keep],
                         float(np.linalg.norm(np.diff(P, axis=0), axis=1).sum()), X,
                         np.column_stack([il, ir]).astype(np.int64).reshape(T1, 2))
        runs = []
        for ci, j in enumerate(keep.tolist()):
            v = int(verts[j])
            if v < 0 or ci == 0 or ci == len(keep) - 1:
                continue
            lo = hi = j - 1                                     # portal index of point j
            while hi + 1 < T1 and verts[hi + 2] == v:
                hi += 1
            runs.append((v, lo, hi + 1, ci))
        return path, runs

    # ------------------------------------------------------------------ §15.5.3 straightening
    def straighten(self, faces, source, target, *, max_flips: int | None = None) -> StripPath:
        r"""Funnel path, then vertex flips until it is a geodesic (§15.5.3); see :func:`straighten_path`."""
        S = _as_faces_list(faces, self.F.shape[0])
        s, t = self._end(source, S[0], "source"), self._end(target, S[-1], "target")
        if max_flips is not None:
            max_flips = as_nonnegative_int(max_flips, name="max_flips")
        self.topology                                           # noqa: B018 - a non-manifold mesh fails here
        S = self._trim(_simplify(S), s, t)
        limit = 10 * len(S) + 100 if max_flips is None else max_flips
        path, runs = self._path_in(S, s, t)
        n = 0
        for _ in range(limit):
            cand = self._flip_candidate(S, path, runs)
            if cand is None:
                break
            v, i, j, w = cand
            walk = self.walk_around(v, S[i], S[j], w)
            if walk is None:
                break
            S = self._trim(_simplify(S[:i + 1] + walk + S[j:]), s, t)
            path, runs = self._path_in(S, s, t)
            n += 1
        path.n_flips = n
        return path

    def _trim(self, strip, s: _End, t: _End):
        """Drop leading (trailing) faces while the next (previous) one also contains the source (target)."""
        F = self.F
        contains = lambda f, sup: sup <= set(F[f].tolist())   # noqa: E731
        i = 0
        while i + 1 < len(strip) and contains(strip[i + 1], s.support):
            i += 1
        j = len(strip) - 1
        while j - 1 > i and contains(strip[j - 1], t.support):
            j -= 1
        return strip[i:j + 1]

    def _flip_candidate(self, strip, path: StripPath, runs):
        """The bend with the smallest angle (< pi) on the side away from the strip: (v, i, j, w) or None."""
        V, F = self.V, self.F
        boundary, angles, total = self.topology.boundary, self.corner_angles, self.total_angle
        best = None
        for v, i, j, ci in runs:
            if j <= i or boundary[v]:
                continue
            fi, fj = strip[i], strip[j]
            x = [u for u in F[fi] if u != v and u in F[strip[i + 1]]]
            y = [u for u in F[fj] if u != v and u in F[strip[j - 1]]]
            if not x or not y:
                continue
            w = int([u for u in F[fi] if u != v and u != x[0]][0])
            z = int([u for u in F[fj] if u != v and u != y[0]][0])
            fan = sum(angles[f, int(np.flatnonzero(F[f] == v)[0])] for f in strip[i:j + 1])
            Pv = V[v]
            b_in = _angle(V[w] - Pv, path.positions[ci - 1] - Pv)
            b_out = _angle(V[z] - Pv, path.positions[ci + 1] - Pv)
            theta_other = total[v] - (fan - b_in - b_out)
            if theta_other < np.pi - 1e-9 and (best is None or theta_other < best[0]):
                best = (theta_other, (v, i, j, w))
        return None if best is None else best[1]

    def walk_around(self, v, fa, fb, w):
        """Faces around vertex ``v`` strictly between faces ``fa`` and ``fb``, leaving ``fa`` across edge ``(v, w)``.

        Parameters
        ----------
        v : int
            A vertex of ``fa`` and ``fb``.
        fa, fb : int
            Faces.
        w : int
            The other end of the edge of ``fa`` at ``v`` that the walk crosses first.

        Returns
        -------
        list of int or None
            The faces met before ``fb``; None when the walk reaches the
            boundary (or comes back to ``fa``) first.

        Raises
        ------
        ValueError
            Bad indices, ``v``/``w`` not an edge of ``fa``, ``v`` not a vertex of ``fb``,
            a non-manifold mesh.
        """
        F, n, m = self.F, self.V.shape[0], self.F.shape[0]
        v, w = as_index(v, n, name="v"), as_index(w, n, name="w")
        fa, fb = as_index(fa, m, name="fa"), as_index(fb, m, name="fb")
        ca = F[fa].tolist()
        if v == w or v not in ca or w not in ca or v not in F[fb].tolist():
            raise ValueError(f"v, w, fa, fb: expected an edge ({v}, {w}) of face {fa} = {F[fa].tolist()} "
                             f"and a face {fb} = {F[fb].tolist()} around vertex {v}")
        nb = self.topology.neighbors
        out, g, other = [], fa, w
        for _ in range(m + 1):
            third = int(np.flatnonzero((F[g] != v) & (F[g] != other))[0])
            h = int(nb[g, third])
            if h == fb:
                return out
            if h < 0 or h == fa:
                return None
            out.append(h)
            g = h
            other = int(F[g][(F[g] != v) & (F[g] != other)][0])
        return None


def _simplify(strip):
    """Remove repeated faces and back-tracks (f, g, f) from a strip; keeps its first and last face."""
    out = []
    for f in strip:
        if out and out[-1] == f:
            continue
        if len(out) >= 2 and out[-2] == f:      # f, g, f: back-track across the same edge
            out.pop()
            continue
        out.append(f)
    return out


def _angle(a, b):
    """Unsigned angle between 3D vectors."""
    return float(np.arctan2(np.linalg.norm(np.cross(a, b)), a @ b))


def _funnel(start, goal, lefts, rights):
    """Simple stupid funnel algorithm: the apexes of the shortest path as [(point, portal index)].

    Portal ``i`` (1..k) is ``(lefts[i-1], rights[i-1])``; index 0 is the start and k+1 the goal.
    The apex moves to a portal end point whenever the other side of the funnel crosses over it
    (Lee–Preparata, in Mononen's formulation).
    """
    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    st, en = (float(start[0]), float(start[1])), (float(goal[0]), float(goal[1]))
    Ls = [st] + [(float(P[0]), float(P[1])) for P in lefts] + [en]
    Rs = [st] + [(float(P[0]), float(P[1])) for P in rights] + [en]
    n = len(Ls)
    ai = li = ri = 0
    apex, left, right = st, st, st
    out = [(st, 0)]
    i = 1
    for _ in range(4 * n * n + 100):                    # bounded (restarts move the apex forward)
        if i >= n:
            break
        L, R = Ls[i], Rs[i]
        if cross(apex, right, R) >= 0:                  # R tightens the right side
            if ai == ri or cross(apex, left, R) < 0:
                right, ri = R, i
            else:                                       # crosses over the left side: new apex
                apex, ai = left, li
                out.append((apex, ai))
                left, right, li, ri = apex, apex, ai, ai
                i = ai + 1
                continue
        if cross(apex, left, L) <= 0:                   # L tightens the left side
            if ai == li or cross(apex, right, L) > 0:
                left, li = L, i
            else:
                apex, ai = right, ri
                out.append((apex, ai))
                left, right, li, ri = apex, apex, ai, ai
                i = ai + 1
                continue
        i += 1
    out.append((en, n - 1))
    return out


# =========================================================================== functions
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
        position; :meth:`StripGeodesics.unfold` gives every face its own copy.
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
    sg = StripGeodesics(V, F)
    S = _as_faces_list(faces, sg.F.shape[0])
    C, corners = sg.unfold(S)
    P = {}
    for f, Cf in zip(S, C):
        for v, x in zip(sg.F[f].tolist(), Cf):
            P.setdefault(int(v), x.copy())
    portals = [(int(sg.F[f, lc]), int(sg.F[f, rc])) for f, (lc, rc) in zip(S[:-1], corners.tolist())]
    return P, portals


def shortest_path_in_strip(V, F, faces, source, target):
    r"""Shortest path inside a triangle strip by unfolding and the funnel algorithm (§15.5.2).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    faces : (k,) sequence of int
        The strip; ``source`` lies in ``faces[0]`` and ``target`` in ``faces[-1]``.
    source, target : MeshPoint or int
        Points (a vertex must belong to the corresponding end face; a mesh
        point must lie on it).

    Returns
    -------
    path : (p, 3) ndarray of float
        The polyline on the mesh: the source, every crossing of a portal
        edge, the target.  Turns happen only at strip vertices.
    length : float
        Its length.

    Notes
    -----
    The funnel keeps the apex (last turning point) and the two sides of the
    cone of directions from it that stay inside the strip; each portal
    narrows one side; when a side would cross the other, the crossed side's
    end point becomes a turning vertex (a reflex vertex of the strip) and
    the new apex.  :func:`straighten_path` also corrects the strip.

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
    P = StripGeodesics(V, F).shortest_path(faces, source, target)
    return P.positions, P.length


def straighten_path(V, F, faces, source, target, *, max_flips: int | None = None) -> StripPath:
    r"""Straighten a path at vertices until it is a geodesic (§15.5.3).

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int
        A manifold, consistently oriented triangle mesh.
    faces : (k,) sequence of int
        The initial strip (e.g. a dual-graph shortest path), consecutive faces
        sharing an edge; ``source`` lies on ``faces[0]``, ``target`` on ``faces[-1]``.
    source, target : int or MeshPoint
    max_flips : int, optional, keyword-only
        Bound on the flips (default ``10 k + 100``; each flip shortens the path).

    Returns
    -------
    StripPath
        The final strip (``faces``), the path (``points``, ``positions``,
        ``vertices``), its ``length`` and the number of flips ``n_flips``.

    Raises
    ------
    ValueError
        Bad mesh (or a non-manifold one), faces or points; a point not on its
        end face; consecutive faces without a common edge; negative ``max_flips``.

    Notes
    -----
    1. The funnel algorithm gives the shortest path *inside the strip*
       (:func:`shortest_path_in_strip`); it bends only at strip vertices.
    2. At a bend at an interior vertex :math:`v` the angle on the strip side is
       :math:`\theta \ge \pi`.  A shortest path bends at :math:`v` only if the
       angle on the other side, :math:`\Theta_v - \theta`, is :math:`\ge\pi`
       too (Mitchell, Mount & Papadimitriou 1987, Lemma 3.4: a geodesic
       through a vertex has angles :math:`\ge\pi` on both sides; so it bends
       only at saddle vertices, :math:`\Theta_v > 2\pi`, and boundary vertices).
    3. Otherwise the strip is *flipped*: its faces around :math:`v` are
       replaced by the other half of the 1-ring, and step 1 is repeated.  The
       vertex with the smallest outside angle goes first.  The old path,
       pushed to the other side of :math:`v`, is a path in the new strip, and
       bending there by less than :math:`\pi` it is not the shortest one: every
       flip strictly shortens the path, so the loop ends.

    The result is a *locally* shortest path (a geodesic of the polyhedral
    surface): straight in every unfolding, angles :math:`\ge\pi` on both sides
    at its interior vertices.  Whether it is the shortest one depends on the
    homotopy class of the initial strip (on which side of the cone vertices,
    :math:`\Theta_v < 2\pi`, it passes).

    References
    ----------
    J. S. B. Mitchell, D. M. Mount, C. H. Papadimitriou, "The discrete geodesic
    problem", SIAM J. Comput. 16, 1987; N. Sharp, K. Crane, "You can find
    geodesic paths in triangle meshes by just flipping edges", ACM Trans.
    Graph. 39(6), 2020; Lee & Preparata (1984) for the funnel.

    Examples
    --------
    A strip of 8 of the 12 faces around the centre of a flat disk: the funnel
    path bends at the centre (240° on the strip side, 120° outside); one flip
    to the other 4 faces gives the straight chord.

    >>> from geomlab.meshgen import disk
    >>> V, F = disk(4, 12)
    >>> ring = sorted((f for f in range(len(F)) if 0 in F[f]), key=lambda f: np.arctan2(*V[F[f]].mean(0)[[1, 0]]))
    >>> s = MeshPoint(ring[0], tuple(np.where(F[ring[0]] == 0, 0.2, 0.4)))
    >>> t = MeshPoint(ring[7], tuple(np.where(F[ring[7]] == 0, 0.2, 0.4)))
    >>> bent = shortest_path_in_strip(V, F, ring[:8], s, t)[1]
    >>> P = straighten_path(V, F, ring[:8], s, t)
    >>> P.n_flips, len(P.faces), bool(P.length < bent)
    (1, 6, True)
    >>> bool(np.isclose(P.length, np.linalg.norm(P.positions[-1] - P.positions[0]), rtol=1e-12))
    True
    """
    return StripGeodesics(V, F).straighten(faces, source, target, max_flips=max_flips)
