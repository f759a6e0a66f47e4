r"""Exact polyhedral geodesic distance by window propagation (§15.3, the MMP algorithm).

The distance from the sources restricted to an edge is encoded by *windows*:
intervals ``[b0, b1]`` of the edge (arc-length from its first vertex)
together with the unfolded position of a (pseudo-)source ``s`` seen through
a strip of faces and the distance ``sigma`` already travelled to reach that
pseudo-source.  On the window

.. math:: d(x) = \sigma + \sqrt{(x - s_x)^2 + s_y^2},\qquad x\in[b_0, b_1],

with ``d0 = d(b0)``, ``d1 = d(b1)`` and ``tau`` the side (face) of the edge
the window propagates into (§15.3.2–15.3.4).  A priority queue of windows,
ordered by their minimum distance (continuous Dijkstra, §15.3.6), propagates
each window across the next face (§15.3.5); a new window is inserted into
the edge's list by the interval-intersection rule of Surazhsky et al.: on
the overlap with an existing window the edge keeps, piece by piece, the
smaller of the two distance functions (the pieces are separated by the roots
of a quadratic).  Saddle and boundary vertices reached by a window become
pseudo-sources with :math:`\sigma = d(v)`.  Shortest paths are traced back
through the windows (§15.3.7).

This is a readable pure-Python reference implementation: a 20k-face sphere
needs about 480k windows and 25–50 s (about 35x pygeodesic's C++, see
``benchmarks/geodesics.py``); use meshes of a few thousand faces interactively.
"""
from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np

from .._validate import as_index
from ..ddg import corner_angles
from ..meshpoint import MeshPoint
from ._support import prepare_mesh

__all__ = ["ExactGeodesics", "exact_distance", "ExactWindow", "window_distance"]

_REL_EPS = 1e-12        # relative tolerance along edges
_PRUNE = True


@dataclass(frozen=True)
class ExactWindow:
    """A window on an edge, as exposed by :attr:`ExactGeodesics.windows` (§15.3.3).

    Attributes
    ----------
    edge : int
        Edge index into :attr:`ExactGeodesics.edges`; positions are measured
        from ``edges[edge, 0]`` towards ``edges[edge, 1]``.
    b0, b1 : float
        End points of the window (arc length along the edge).
    d0, d1 : float
        Distances from the window's pseudo-source to ``b0`` and ``b1`` (Surazhsky
        et al.'s convention, without ``sigma``: the geodesic distance at ``b0``
        is ``sigma + d0``), so that ``window_distance(x, b0, b1, d0, d1, sigma=sigma)``
        evaluates the window.
    sigma : float
        Distance from the source to the window's pseudo-source.
    tau : int
        Side of the edge the window propagates into: 0 or 1 for
        ``edge_faces[edge, tau]``, -1 if it is not propagated (boundary edge,
        or a window along an edge through its own pseudo-source).
    source : (2,) tuple of float
        Unfolded pseudo-source ``(s_x, s_y)``, ``s_y >= 0`` measured on the
        side opposite to ``tau``.
    pseudo_source : int
        Vertex index of the pseudo-source, or ``-1 - k`` for the ``k``-th source.
    """

    edge: int
    b0: float
    b1: float
    d0: float
    d1: float
    sigma: float
    tau: int
    source: tuple
    pseudo_source: int


def window_distance(x, b0, b1, d0, d1, *, sigma: float = 0.0):
    r"""Distance at position ``x`` of a window ``(b0, b1, d0, d1, sigma)`` (§15.3.3).

    Parameters
    ----------
    x : float or ndarray
        Positions along the edge, in ``[b0, b1]``.
    b0, b1 : float
        Window end points, ``b0 < b1``.
    d0, d1 : float
        Distances from the pseudo-source to the end points (without ``sigma``).
    sigma : float
        Distance from the source to the pseudo-source.

    Returns
    -------
    d : float or ndarray
        :math:`\sigma + \sqrt{(x - s_x)^2 + s_y^2}` with the pseudo-source
        :math:`(s_x, s_y)` at the intersection of the circles
        :math:`(s_x - b_0)^2 + s_y^2 = d_0^2` and :math:`(s_x - b_1)^2 + s_y^2 = d_1^2`:
        :math:`s_x = \frac{d_0^2 - d_1^2 + b_1^2 - b_0^2}{2(b_1 - b_0)}`,
        :math:`s_y = \sqrt{\max(0, d_0^2 - (s_x - b_0)^2)}`.

    Examples
    --------
    >>> float(window_distance(0.5, 0.0, 1.0, 1.0, 1.0))   # source at (0.5, sqrt(3)/2)
    0.8660254037844386
    """
    if not b1 > b0:
        raise ValueError(f"b0, b1: expected b0 < b1, got b0={b0}, b1={b1}")
    sx = (d0 ** 2 - d1 ** 2 + b1 ** 2 - b0 ** 2) / (2.0 * (b1 - b0))
    sy = math.sqrt(max(0.0, d0 ** 2 - (sx - b0) ** 2))
    x = np.asarray(x, dtype=float)
    out = sigma + np.sqrt((x - sx) ** 2 + sy ** 2)
    return float(out) if out.ndim == 0 else out


class _W:
    """Internal mutable window (see ExactWindow for the meaning of the fields)."""

    __slots__ = ("e", "b0", "b1", "sx", "sy", "sigma", "side", "src", "alive", "done")

    def __init__(self, e, b0, b1, sx, sy, sigma, side, src, done=False):
        self.e, self.b0, self.b1, self.sx, self.sy = e, b0, b1, sx, sy
        self.sigma, self.side, self.src = sigma, side, src
        self.alive, self.done = True, done

    def at(self, x):
        return self.sigma + math.sqrt((x - self.sx) ** 2 + self.sy ** 2)

    def key(self):
        sx = self.sx
        dx = self.b0 - sx if sx < self.b0 else (sx - self.b1 if sx > self.b1 else 0.0)
        return self.sigma + math.sqrt(dx * dx + self.sy * self.sy)

    def piece(self, b0, b1):
        return _W(self.e, b0, b1, self.sx, self.sy, self.sigma, self.side, self.src, self.done)


def _crossings(a, o, lo, hi):
    """Roots in (lo, hi) of d_a(x) = d_o(x) (after squaring: a quadratic)."""
    s = o.sigma - a.sigma
    al = -2.0 * (a.sx - o.sx)
    be = a.sx * a.sx + a.sy * a.sy - o.sx * o.sx - o.sy * o.sy - s * s
    A = al * al - 4 * s * s
    B = 2 * al * be + 8 * s * s * o.sx
    C = be * be - 4 * s * s * (o.sx * o.sx + o.sy * o.sy)
    out = []
    if abs(s) <= 1e-14 * (1.0 + abs(a.sigma)):
        # equal sigmas: d_a = d_o on the perpendicular bisector of the two sources (linear)
        if al != 0.0:
            x = -(a.sx * a.sx + a.sy * a.sy - o.sx * o.sx - o.sy * o.sy) / al
            out.append(x)
    elif abs(A) < 1e-300:
        if abs(B) > 1e-300:
            out.append(-C / B)
    else:
        disc = B * B - 4 * A * C
        if -1e-12 * B * B < disc < 0:          # a double root lost to rounding
            disc = 0.0
        if disc >= 0:
            r = math.sqrt(disc)
            q = -0.5 * (B + math.copysign(r, B))
            if q != 0:
                out.append(C / q)
            out.append(q / A)
    return [x for x in out if lo < x < hi]


class ExactGeodesics:
    r"""Exact polyhedral distance by window propagation (MMP, §15.3).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        A manifold triangle mesh (with or without boundary, possibly
        disconnected).

    Attributes
    ----------
    edges : (ne, 2) ndarray of int
        Undirected edges ``(i, j)``, ``i < j``; windows are indexed by edge.
    edge_faces : (ne, 2) ndarray of int
        The face on each side of every edge (-1 on the boundary).
    pseudo_source_vertex : (n,) ndarray of bool
        Saddle vertices (total angle :math:`> 2\pi`) and boundary vertices.
    distance : (n,) ndarray of float
        After :meth:`propagate`: distance at each vertex (``inf`` if unreachable).
    windows : list of list of ExactWindow
        After :meth:`propagate`: the windows on each edge, sorted by ``b0``.

    Notes
    -----
    Window propagation across a face: with the edge on the x-axis, the
    pseudo-source at :math:`(s_x, -s_y)` and a point :math:`P` of the next
    face, the ray from the source to :math:`P` crosses the edge at
    :math:`x = s_x + (P_x - s_x)\,s_y/(P_y + s_y)`; the child window on an
    opposite edge is the set of its points with :math:`x\in[b_0, b_1]`, an
    interval because the map is projective.  Two windows overlapping on
    :math:`[a, b]` are compared by solving :math:`d_1(x) = d_2(x)`,
    which after squaring twice is a quadratic in :math:`x`.

    References
    ----------
    J. S. B. Mitchell, D. M. Mount, C. H. Papadimitriou, "The Discrete Geodesic
    Problem", SIAM J. Comput. 16(4), 1987.
    V. Surazhsky, T. Surazhsky, D. Kirsanov, S. J. Gortler, H. Hoppe, "Fast Exact
    and Approximate Geodesics on Meshes", ACM Trans. Graph. 24(3), 2005.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]); F = np.array([[0, 1, 2], [0, 2, 3]])
    >>> g = ExactGeodesics(V, F).propagate(0)
    >>> g.distance.round(6).tolist()
    [0.0, 1.0, 1.414214, 1.0]
    >>> g.path(2).round(3).tolist()
    [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0]]
    """

    def __init__(self, V, F):
        V, F, topo = prepare_mesh(V, F, vertex_manifold=True)
        self.V, self.F, self._topo = V, F, topo
        self.n, self.m = V.shape[0], F.shape[0]
        E, EF, FE = topo.E, topo.EF, topo.FE
        self.edges, self.edge_faces = E, EF
        ne = E.shape[0]
        A, B = V[E[:, 0]], V[E[:, 1]]
        L = np.linalg.norm(B - A, axis=1)
        scale = float(np.mean(L)) if L.size else 1.0
        short = np.flatnonzero(L <= 1e-12 * scale)
        if short.size:
            raise ValueError(f"F: edge(s) {E[short[:10]].tolist()} have zero length (coincident vertices), "
                             "so their faces are degenerate and cannot be unfolded by the exact method; "
                             "merge the vertices with geomlab.io.merge_duplicate_vertices, or use "
                             "heat_distance / fast_marching")
        self._L = L.tolist()
        D = (B - A) / L[:, None]
        self._dir = D
        theta = corner_angles(V, F)
        total = np.bincount(F.ravel(), weights=theta.ravel(), minlength=self.n)
        self.total_angle = total
        self.pseudo_source_vertex = (total > 2 * np.pi * (1 + 1e-9)) | topo.boundary_vertex
        # propagation records per (edge, side): opposite vertex and the two target edges
        rec = [[None, None] for _ in range(ne)]
        for k in (0, 1):
            es = np.flatnonzero(EF[:, k] >= 0)
            f = EF[es, k]
            Ff = F[f]
            q = Ff[np.arange(len(es)), np.argmax((Ff != E[es, 0:1]) & (Ff != E[es, 1:2]), axis=1)]
            rel = V[q] - A[es]
            qx = np.einsum("ij,ij->i", rel, D[es])
            qy = np.linalg.norm(rel - qx[:, None] * D[es], axis=1)
            corner_q = np.argmax(Ff == q[:, None], axis=1)
            corner_a = np.argmax(Ff == E[es, 0:1], axis=1)
            corner_b = np.argmax(Ff == E[es, 1:2], axis=1)
            ea = FE[f, corner_b]              # edge (a, q) is opposite corner b
            eb = FE[f, corner_a]              # edge (b, q) is opposite corner a
            for i in range(len(es)):
                e, ff = int(es[i]), int(f[i])
                a2, q2 = (0.0, 0.0), (float(qx[i]), float(qy[i]))
                b2 = (float(L[e]), 0.0)
                targets = []
                for et, (pu, pv), (u, w) in ((int(ea[i]), (a2, q2), (E[e, 0], q[i])),
                                             (int(eb[i]), (b2, q2), (E[e, 1], q[i]))):
                    p0, p1 = (pu, pv) if E[et, 0] == u else (pv, pu)
                    nxt = 1 if EF[et, 0] == ff else 0
                    if EF[et, nxt] < 0:
                        nxt = -1
                    targets.append((et, p0[0], p0[1], p1[0] - p0[0], p1[1] - p0[1], float(L[et]), nxt))
                rec[e][k] = (ff, int(q[i]), q2[0], q2[1], targets[0], targets[1])
            del corner_q
        self._rec = rec
        # faces around each vertex (CSR) for pseudo-source emission and back-tracing
        order = np.argsort(F.ravel(), kind="stable")
        self._vf_ptr = np.concatenate([[0], np.cumsum(np.bincount(F.ravel(), minlength=self.n))])
        self._vf_face = (order // 3).tolist()
        self._vf_corner = (order % 3).tolist()
        self._E = E.tolist()
        self._EF = EF.tolist()
        self._FE = FE.tolist()
        self._Flist = F.tolist()
        self.distance = None
        self._W = None
        self._windows_cache = None                  # (self._W, windows) of the last propagation

    # ------------------------------------------------------------------ propagation
    def propagate(self, sources, *, max_windows: int | None = None) -> "ExactGeodesics":
        """Run the window propagation from ``sources`` (vertex indices and/or MeshPoints).

        Parameters
        ----------
        sources : int, MeshPoint or sequence of them
        max_windows : int, optional
            Bound on the number of processed windows (default ``2000 * n_edges``);
            ``RuntimeError`` if exceeded (never a hang).

        Returns
        -------
        self
            With :attr:`distance` (n,) and :attr:`windows` filled in.
        """
        faces, bary, pos = self._topo.sources(sources, self.V, self.F)
        ne = len(self._L)
        limit = 2000 * ne if max_windows is None else int(max_windows)
        self._src = (faces, bary, pos)
        self._W = [[] for _ in range(ne)]
        self._d = [math.inf] * self.n
        self._heap = []
        self._seq = 0
        self._pseudo = self.pseudo_source_vertex.tolist()
        for k in range(len(faces)):
            j = int(np.argmax(bary[k]))
            if bary[k, j] > 1 - 1e-12:                       # a vertex source
                v = self._Flist[faces[k]][j]
                if self._d[v] > 0:
                    self._d[v] = 0.0
                    self._emit_vertex(v, 0.0, -1 - k)
            else:
                self._emit_face_point(int(faces[k]), pos[k], -1 - k)
        heap, pops = self._heap, 0
        while heap:
            key, _, kind, obj = heapq.heappop(heap)
            if kind == 1:                                    # a pseudo-source vertex
                v = obj
                if self._d[v] == key:
                    self._emit_vertex(v, key, v)
                continue
            if not obj.alive or obj.done:
                continue
            pops += 1
            if pops > limit:
                raise RuntimeError(f"exact geodesics: more than {limit} windows processed; "
                                   "the mesh may be degenerate (pass a larger max_windows)")
            obj.done = True
            self._propagate_window(obj)
        self.n_windows_processed = pops
        self.distance = np.array(self._d)
        return self

    def _push(self, key, kind, obj):
        self._seq += 1
        heapq.heappush(self._heap, (key, self._seq, kind, obj))

    def _emit_vertex(self, v, dv, src):
        """Windows from vertex v (a source or a pseudo-source) on the opposite edges of its faces."""
        E, L, FE, EF = self._E, self._L, self._FE, self._EF
        for idx in range(self._vf_ptr[v], self._vf_ptr[v + 1]):
            f, c = self._vf_face[idx], self._vf_corner[idx]
            e = FE[f][c]
            k = 0 if EF[e][0] == f else 1
            r = self._rec[e][k]
            other = 1 - k if EF[e][1 - k] >= 0 else -1
            self._insert(_W(e, 0.0, L[e], r[2], r[3], dv, other, src))
            # windows along the two edges through v (not propagated: the source is on the line)
            for e2 in (FE[f][(c + 1) % 3], FE[f][(c + 2) % 3]):
                x = 0.0 if E[e2][0] == v else L[e2]
                self._insert(_W(e2, 0.0, L[e2], x, 0.0, dv, -1, src))

    def _emit_face_point(self, f, p, src):
        E, L, FE, EF = self._E, self._L, self._FE, self._EF
        for c in range(3):
            e = FE[f][c]
            rel = p - self.V[E[e][0]]
            sx = float(rel @ self._dir[e])
            sy = float(np.linalg.norm(rel - sx * self._dir[e]))
            k = 0 if EF[e][0] == f else 1
            other = 1 - k if EF[e][1 - k] >= 0 else -1
            self._insert(_W(e, 0.0, L[e], sx, sy, 0.0, other, src))

    def _propagate_window(self, w):
        if w.side < 0:
            return
        rec = self._rec[w.e][w.side]
        sx, sy, b0, b1 = w.sx, w.sy, w.b0, w.b1
        for (et, p0x, p0y, dx, dy, Lt, nxt) in (rec[4], rec[5]):
            # x(t) >= b0  <=>  c0 + c1 t >= 0 ;  x(t) <= b1  <=>  g0 + g1 t <= 0
            lo, hi = 0.0, 1.0
            c0 = (p0x - sx) * sy - (b0 - sx) * (p0y + sy)
            c1 = dx * sy - (b0 - sx) * dy
            g0 = (p0x - sx) * sy - (b1 - sx) * (p0y + sy)
            g1 = dx * sy - (b1 - sx) * dy
            ok = True
            for (a0, a1, sgn) in ((c0, c1, 1.0), (g0, g1, -1.0)):
                a0, a1 = sgn * a0, sgn * a1                 # require a0 + a1 t >= 0
                if a1 > 0:
                    lo = max(lo, -a0 / a1)
                elif a1 < 0:
                    hi = min(hi, -a0 / a1)
                elif a0 < 0:
                    ok = False
            if not ok or hi - lo <= _REL_EPS:
                continue
            # source in the target edge frame
            rx, ry = sx - p0x, -sy - p0y
            ux, uy = dx / Lt, dy / Lt
            nsx = rx * ux + ry * uy
            nsy = abs(-rx * uy + ry * ux)
            self._insert(_W(et, lo * Lt, hi * Lt, nsx, nsy, w.sigma, nxt, w.src))

    def _insert(self, w):
        """Insert window w into its edge's list keeping, piecewise, the smaller distance."""
        cur = self._W[w.e]
        Le = self._L[w.e]
        eps = _REL_EPS * Le
        lo, hi = w.b0, w.b1
        # pruning by the vertex distances (upper bounds from real paths): if
        # d_w(x) > D(v0) + x on the whole window (d_w(x) - x decreases, so test x = b1),
        # or d_w(x) > D(v1) + L - x (test x = b0), nothing is reached through w
        # that is not reached at least as fast around the edge's end point
        E = self._E[w.e]
        d = self._d
        if _PRUNE and (w.at(hi) - hi > d[E[0]] * (1 + 1e-12) or w.at(lo) - (Le - lo) > d[E[1]] * (1 + 1e-12)):
            return
        over = [o for o in cur if o.b1 > lo + eps and o.b0 < hi - eps]
        if not over:
            winners = [(lo, hi)]
        else:
            pts = [lo, hi]
            for o in over:
                a, b = max(lo, o.b0), min(hi, o.b1)
                if lo < o.b0 < hi:
                    pts.append(o.b0)
                if lo < o.b1 < hi:
                    pts.append(o.b1)
                pts.extend(_crossings(w, o, a, b))
            pts.sort()
            winners = []
            for x0, x1 in zip(pts[:-1], pts[1:]):
                if x1 - x0 <= eps:
                    continue
                xm = 0.5 * (x0 + x1)
                owner = None
                for o in over:
                    if o.b0 <= xm <= o.b1:
                        owner = o
                        break
                if owner is not None:
                    do = owner.at(xm)
                    if w.at(xm) >= do - 1e-13 * (1.0 + do):
                        continue
                if winners and x0 - winners[-1][1] <= eps:
                    winners[-1] = (winners[-1][0], x1)
                else:
                    winners.append((x0, x1))
            if not winners:
                return
            # trim the existing windows where the new one wins
            for o in over:
                rest = [(o.b0, o.b1)]
                for (a, b) in winners:
                    nxt = []
                    for (c, d) in rest:
                        if b <= c + eps or a >= d - eps:
                            nxt.append((c, d))
                            continue
                        if a - c > eps:
                            nxt.append((c, a))
                        if d - b > eps:
                            nxt.append((b, d))
                    rest = nxt
                if len(rest) == 1 and rest[0] == (o.b0, o.b1):
                    continue
                o.alive = False
                cur.remove(o)
                for (c, d) in rest:
                    p = o.piece(c, d)
                    cur.append(p)
                    if not p.done:
                        self._push(p.key(), 0, p)
        for (a, b) in winners:
            p = w if (a, b) == (lo, hi) else w.piece(a, b)
            cur.append(p)
            if p.side >= 0:
                self._push(p.key(), 0, p)
            else:
                p.done = True
            if a <= eps:
                self._vertex_candidate(E[0], p.at(0.0))
            if b >= Le - eps:
                self._vertex_candidate(E[1], p.at(Le))

    def _vertex_candidate(self, v, dv):
        if dv < self._d[v] * (1 - 1e-14) - 1e-300:
            self._d[v] = dv
            if self._pseudo[v]:
                self._push(dv, 1, v)

    # ------------------------------------------------------------------ results
    @property
    def windows(self):
        """The windows on every edge after :meth:`propagate`: ``windows[e]`` a list of ExactWindow."""
        if self._W is None:
            raise ValueError("windows: call propagate(sources) first")
        if self._windows_cache is not None and self._windows_cache[0] is self._W:
            return self._windows_cache[1]
        out = []
        for lst in self._W:
            lst.sort(key=lambda o: o.b0)
            out.append([ExactWindow(o.e, o.b0, o.b1, o.at(o.b0) - o.sigma, o.at(o.b1) - o.sigma, o.sigma, o.side,
                                    (o.sx, o.sy), o.src) for o in lst])
        self._windows_cache = (self._W, out)       # built once per propagation
        return out

    def wavefront(self, levels):
        r"""Points of the level sets :math:`d = \ell` on the edges, computed from the windows (§15.3.3).

        Parameters
        ----------
        levels : (k,) array_like of float

        Returns
        -------
        points : (p, 3) ndarray of float
            Every point of an edge where a window's distance equals a level:
            :math:`x = s_x \pm \sqrt{(\ell - \sigma)^2 - s_y^2}` inside ``[b0, b1]``.
        pseudo_source : (p,) ndarray of int
            The window's pseudo-source for each point (vertex index, or
            ``-1 - k`` for the k-th source), to colour the front.
        level : (p,) ndarray of float
        """
        self._require()
        lev = np.atleast_1d(np.asarray(levels, dtype=float))
        rows = [(o.e, o.b0, o.b1, o.sx, o.sy, o.sigma, o.src) for lst in self._W for o in lst]
        if not rows or lev.size == 0:
            return np.zeros((0, 3)), np.zeros(0, dtype=np.int64), np.zeros(0)
        e, b0, b1, sx, sy, sg, src = (np.array(c) for c in zip(*rows))
        r2 = (lev[None, :] - sg[:, None]) ** 2 - sy[:, None] ** 2
        pts, lab, lv = [], [], []
        for sign in (-1.0, 1.0):
            with np.errstate(invalid="ignore"):
                x = sx[:, None] + sign * np.sqrt(r2)
            ok = (r2 >= 0) & (lev[None, :] >= sg[:, None]) & (x >= b0[:, None]) & (x <= b1[:, None])
            i, j = np.nonzero(ok)
            pts.append(self.V[self.edges[e[i], 0]] + x[i, j, None] * self._dir[e[i]])
            lab.append(src[i]); lv.append(lev[j])
        return np.concatenate(pts), np.concatenate(lab).astype(np.int64), np.concatenate(lv)

    def distance_at(self, point) -> float:
        """Distance at a vertex index or a MeshPoint (any point of a face)."""
        self._require()
        if isinstance(point, MeshPoint):
            f = as_index(point.face, self.m, name="point: MeshPoint.face")
            P = np.asarray(point.bary) @ self.V[self.F[f]]
            best = self._best_in_face(f, P, exclude_edge=-1)
            return best[0]
        v = as_index(point, self.n, name="point")
        return float(self.distance[v])

    def _require(self):
        if self.distance is None:
            raise ValueError("call propagate(sources) before querying distances or paths")

    def _candidates_from_edge(self, e, g, P, skip_src=None):
        """(value, x, window) for windows on edge e propagating into face g whose ray hits P."""
        E = self._E[e]
        A = self.V[E[0]]
        rel = P - A
        px = float(rel @ self._dir[e])
        py = float(np.linalg.norm(rel - px * self._dir[e]))
        out = []
        for o in self._W[e]:
            if o.side < 0 or self._EF[e][o.side] != g or o.src == skip_src:
                continue
            x = o.sx + (px - o.sx) * o.sy / (py + o.sy) if py + o.sy > 0 else o.sx
            tol = 1e-9 * self._L[e]
            if o.b0 - tol <= x <= o.b1 + tol:
                out.append((o.sigma + math.hypot(px - o.sx, py + o.sy), min(max(x, o.b0), o.b1), o))
        return out

    def _best_in_face(self, g, P, exclude_edge, skip_src=None):
        """Best way back from a point P of face g: (value, kind, data)."""
        best = (math.inf, None, None)
        for e in self._FE[g]:
            if e == exclude_edge:
                continue
            for val, x, o in self._candidates_from_edge(e, g, P, skip_src):
                if val < best[0]:
                    best = (val, "edge", (e, x, o))
        for v in self._Flist[g]:
            if (self._pseudo[v] or self.distance[v] == 0.0) and math.isfinite(self.distance[v]) \
                    and v != skip_src:
                val = self.distance[v] + float(np.linalg.norm(P - self.V[v]))
                if val < best[0] - 1e-12:
                    best = (val, "vertex", v)
        faces, _, pos = self._src
        for k in np.flatnonzero(faces == g):
            val = float(np.linalg.norm(P - pos[k]))
            if val <= best[0] + 1e-12:
                best = (val, "source", k)
        return best

    def path(self, target, *, return_faces: bool = False):
        """Shortest path from the nearest source to ``target`` by back-tracing (§15.3.7).

        Parameters
        ----------
        target : int or MeshPoint
        return_faces : bool
            Also return the faces the path crosses (a triangle strip from the
            source's face to the target's when no pseudo-source is passed).

        Returns
        -------
        P : (k, 3) ndarray of float
            Polyline from the source to the target (edge crossings and
            pseudo-source vertices in between); ``(0, 3)`` if unreachable.
        faces : list of int, if ``return_faces``
        """
        self._require()
        pts = []
        faces, bary, pos = self._src
        if isinstance(target, MeshPoint):
            g = as_index(target.face, self.m, name="target: MeshPoint.face")
            P = np.asarray(target.bary) @ self.V[self.F[g]]
            state = ("face", g, P, -1)
        else:
            v = as_index(target, self.n, name="target")
            if not math.isfinite(self.distance[v]):
                return (np.zeros((0, 3)), []) if return_faces else np.zeros((0, 3))
            P = self.V[v]
            state = ("vertex", v)
        pts.append(P)
        strip = [state[1]] if state[0] == "face" else []
        for _ in range(4 * self.m + 10):
            if state[0] == "vertex":
                v = state[1]
                if self.distance[v] == 0.0:
                    break
                best = (math.inf, None, None)
                for idx in range(self._vf_ptr[v], self._vf_ptr[v + 1]):
                    f = self._vf_face[idx]
                    c = self._best_in_face(f, self.V[v], exclude_edge=-1, skip_src=v)
                    if c[0] < best[0]:
                        best, f_best = c, f
            else:
                _, g, P, excl = state
                best = self._best_in_face(g, P, exclude_edge=excl)
            val, kind, data = best
            if kind is None:
                break
            if state[0] == "vertex":
                strip.append(f_best)
            if kind == "source":
                pts.append(pos[data])
                break
            if kind == "vertex":
                pts.append(self.V[data])
                state = ("vertex", data)
                continue
            e, x, o = data
            X = self.V[self._E[e][0]] + x * self._dir[e]
            pts.append(X)
            g_next = self._EF[e][1 - o.side]
            if g_next < 0:
                break
            state = ("face", g_next, X, e)
            strip.append(g_next)
        out = np.array(pts[::-1])
        keep = np.ones(len(out), dtype=bool)
        keep[1:] = np.linalg.norm(np.diff(out, axis=0), axis=1) > 1e-12
        return (out[keep], strip[::-1]) if return_faces else out[keep]


def exact_distance(V, F, sources) -> np.ndarray:
    r"""Exact polyhedral geodesic distance at every vertex (§15.3, MMP window propagation).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        Manifold triangle mesh.
    sources : int, MeshPoint or sequence of them
        Vertex indices and/or points inside faces.

    Returns
    -------
    d : (n,) ndarray of float
        Length of the shortest path on the polyhedral surface from the nearest
        source; ``inf`` on components without a source.

    Notes
    -----
    See :class:`ExactGeodesics` (windows, pseudo-sources, back-tracing).

    References
    ----------
    V. Surazhsky, T. Surazhsky, D. Kirsanov, S. J. Gortler, H. Hoppe, "Fast Exact
    and Approximate Geodesics on Meshes", ACM Trans. Graph. 24(3), 2005.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 1]]); F = np.array([[0, 1, 2], [1, 3, 2]])
    >>> d = exact_distance(V, F, 0)       # the second triangle is unfolded about edge (1, 2)
    >>> bool(np.isclose(d[3], np.sqrt(0.5) + np.sqrt(1.5)))
    True
    """
    return ExactGeodesics(V, F).propagate(sources).distance
