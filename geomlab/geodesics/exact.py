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
through the windows (§15.3.7); a returned path always has the length of the
distance (1e-9 relative), otherwise :meth:`ExactGeodesics.path` raises.

The propagation below is the readable pure-Python version the notebook steps
through (``method="python"``; a 20k-face sphere needs about 480k windows and
15-50 s).  :mod:`geomlab.geodesics.exact_kernel` is the same loop on flat
arrays compiled with numba (``method="compiled"``, the default when numba is
installed): the same operations in the same order, so the windows, distances
and paths are identical (``tests/test_exact_kernel.py``), within about 2x of
pygeodesic's C++ (``benchmarks/exact_speed.py``).
"""
from __future__ import annotations

import heapq
import math
import numbers
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .._validate import as_choice, as_index, as_nonnegative_int, as_params, as_positive, as_real, check_mesh
from ..ddg import corner_angles
from ..meshpoint import MeshPoint
from ..mesh import is_edge_manifold, is_vertex_manifold, make_manifold
from ._support import prepare_mesh

__all__ = ["ExactGeodesics", "exact_distance", "ExactWindow", "window_distance"]

_REL_EPS = 1e-12        # relative tolerance along edges
_PRUNE = True
_TIE = 1e-11            # back-trace: candidates within this relative distance tie (the simplest wins)
_PATH_RTOL = 1e-9       # back-trace: a returned path's length equals the distance to this relative tolerance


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
    b0, b1 = as_real(b0, name="b0"), as_real(b1, name="b1")
    if not b1 > b0:
        raise ValueError(f"b0, b1: expected b0 < b1, got b0={b0}, b1={b1}")
    d0, d1 = as_positive(d0, name="d0", allow_zero=True), as_positive(d1, name="d1", allow_zero=True)
    sigma = as_positive(sigma, name="sigma", allow_zero=True)
    tol = 1e-12 * max(abs(b0), abs(b1))
    x = as_params(x, name="x", lo=b0 - tol, hi=b1 + tol)
    sx = (d0 ** 2 - d1 ** 2 + b1 ** 2 - b0 ** 2) / (2.0 * (b1 - b0))
    sy = math.sqrt(max(0.0, d0 ** 2 - (sx - b0) ** 2))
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
        dx = x - self.sx                 # dx * dx, not dx ** 2: libm's pow is not always correctly rounded
        return self.sigma + math.sqrt(dx * dx + self.sy * self.sy)

    def key(self):
        sx = self.sx
        dx = self.b0 - sx if sx < self.b0 else (sx - self.b1 if sx > self.b1 else 0.0)
        return self.sigma + math.sqrt(dx * dx + self.sy * self.sy)

    def piece(self, b0, b1):
        return _W(self.e, b0, b1, self.sx, self.sy, self.sigma, self.side, self.src, self.done)


class _WindowArrays:
    """The windows of a compiled propagation, per edge; ``self[e]`` builds edge e's list of _W on first use.

    Behaves as the list of lists of the Python propagation (same windows, same
    order): ``len``, indexing by edge and iteration.  ``wf`` (b0, b1, s_x, s_y,
    sigma) and ``wi`` (edge, side, pseudo-source, flags) hold edge e's windows
    in rows ``ptr[e]:ptr[e + 1]``.
    """

    def __init__(self, wf, wi, ptr):
        self.wf, self.wi, self.ptr = wf, wi, ptr
        self._lists = [None] * (len(ptr) - 1)
        self.touched = False                  # a list was handed out (it may be reordered by its user)

    def __len__(self):
        return len(self._lists)

    def __getitem__(self, e):
        lst = self._lists[e]
        if lst is None:
            a, b = self.ptr[e], self.ptr[e + 1]
            lst = [_W(e, b0, b1, sx, sy, sg, side, src, done=bool(flag & 2))
                   for (b0, b1, sx, sy, sg), (_, side, src, flag) in zip(self.wf[a:b].tolist(),
                                                                       self.wi[a:b].tolist())]
            self._lists[e] = lst
        self.touched = True
        return lst

    def __iter__(self):
        return (self[e] for e in range(len(self._lists)))

    def columns(self):
        """``(edge, b0, b1, s_x, s_y, sigma, pseudo_source)`` arrays of all windows, in list order."""
        f, i = self.wf, self.wi
        return i[:, 0], f[:, 0], f[:, 1], f[:, 2], f[:, 3], f[:, 4], i[:, 2]


# bound at module level so that a test can monkeypatch this module's view of it
from ..accel import compiled  # noqa: E402
from ..accel import numba_available as _numba_available  # noqa: E402


def _edge_records_numpy(V, F, E, EF, FE, L, D):
    """The propagation records of :class:`ExactGeodesics` (see ``__init__``), vectorised by numpy."""
    ne = E.shape[0]
    A = V[E[:, 0]]
    rec_q = np.zeros((ne, 2, 2))
    rec_f = np.zeros((ne, 2, 2, 5))
    rec_i = np.full((ne, 2, 2, 2), -1, dtype=np.int64)
    for k in (0, 1):
        es = np.flatnonzero(EF[:, k] >= 0)
        f = EF[es, k]
        Ff = F[f]
        q = Ff[np.arange(len(es)), np.argmax((Ff != E[es, 0:1]) & (Ff != E[es, 1:2]), axis=1)]
        rel = V[q] - A[es]
        qx = np.einsum("ij,ij->i", rel, D[es])
        qy = np.linalg.norm(rel - qx[:, None] * D[es], axis=1)
        corner_a = np.argmax(Ff == E[es, 0:1], axis=1)
        corner_b = np.argmax(Ff == E[es, 1:2], axis=1)
        rec_q[es, k, 0], rec_q[es, k, 1] = qx, qy
        # edge (a, q) is opposite corner b, with a at (0, 0); edge (b, q) opposite corner a, b at (L, 0)
        for j, (et, u, ux) in enumerate(((FE[f, corner_b], E[es, 0], 0.0), (FE[f, corner_a], E[es, 1], L[es]))):
            first = E[et, 0] == u                  # the target edge starts at the end point a (or b)
            p0x, p0y = np.where(first, ux, qx), np.where(first, 0.0, qy)
            p1x, p1y = np.where(first, qx, ux), np.where(first, qy, 0.0)
            rec_f[es, k, j] = np.stack([p0x, p0y, p1x - p0x, p1y - p0y, L[et]], axis=1)
            nxt = (EF[et, 0] == f).astype(np.int64)  # across et, away from face f
            nxt[EF[et, nxt] < 0] = -1
            rec_i[es, k, j, 0], rec_i[es, k, j, 1] = et, nxt
    return rec_q, rec_f, rec_i


def _edge_records(V, F, E, EF, FE, L, D):
    """The same records, one loop over the (edge, side) pairs (compiled by numba).

    For side k of edge e = (a, b) with face f: q is the corner of f opposite e, written in the
    edge's frame (a at the origin, D[e] the x axis); the target edges (a, q) and (b, q) get their
    first end point p0, the direction p1 - p0, the length, and the side across them away from f.
    """
    ne = E.shape[0]
    rec_q = np.zeros((ne, 2, 2))
    rec_f = np.zeros((ne, 2, 2, 5))
    rec_i = np.full((ne, 2, 2, 2), -1, dtype=np.int64)
    for e in range(ne):
        a, b = E[e, 0], E[e, 1]
        for k in range(2):
            f = EF[e, k]
            if f < 0:
                continue
            corner_a, corner_b, corner_q = -1, -1, -1
            for c in range(3):
                v = F[f, c]
                if v == a and corner_a < 0:
                    corner_a = c
                elif v == b and corner_b < 0:
                    corner_b = c
                elif v != a and v != b and corner_q < 0:
                    corner_q = c
            q = F[f, corner_q]
            rx = V[q, 0] - V[a, 0]
            ry = V[q, 1] - V[a, 1]
            rz = V[q, 2] - V[a, 2]
            qx = rx * D[e, 0] + ry * D[e, 1] + rz * D[e, 2]
            px, py, pz = rx - qx * D[e, 0], ry - qx * D[e, 1], rz - qx * D[e, 2]
            qy = np.sqrt(px * px + py * py + pz * pz)
            rec_q[e, k, 0] = qx
            rec_q[e, k, 1] = qy
            for j in range(2):
                # edge (a, q) is opposite corner b, with a at (0, 0); edge (b, q) opposite corner a, b at (L, 0)
                if j == 0:
                    et, u, ux = FE[f, corner_b], a, 0.0
                else:
                    et, u, ux = FE[f, corner_a], b, L[e]
                if E[et, 0] == u:                       # the target edge starts at the end point a (or b)
                    p0x, p0y, p1x, p1y = ux, 0.0, qx, qy
                else:
                    p0x, p0y, p1x, p1y = qx, qy, ux, 0.0
                rec_f[e, k, j, 0] = p0x
                rec_f[e, k, j, 1] = p0y
                rec_f[e, k, j, 2] = p1x - p0x
                rec_f[e, k, j, 3] = p1y - p0y
                rec_f[e, k, j, 4] = L[et]
                nxt = 1 if EF[et, 0] == f else 0         # across et, away from face f
                if EF[et, nxt] < 0:
                    nxt = -1
                rec_i[e, k, j, 0] = et
                rec_i[e, k, j, 1] = nxt
    return rec_q, rec_f, rec_i


def _pick_method(method):
    """Resolve ``method``: 'auto' -> 'compiled' whenever numba is installed (at every size), else 'python'.

    Once loaded, the compiled kernel is faster at every size (a 320-face sphere: 4.4 ms against
    24 ms for the Python loop); a fresh process pays once about 0.9 s to import numba and load
    the kernel from its disk cache (``python -m geomlab.warmup`` fills the cache).
    """
    as_choice(method, ("auto", "python", "compiled"), name="method")
    if method == "compiled" and not _numba_available():
        raise ValueError("method: 'compiled' needs numba (not installed: pip install numba, or the accel "
                         "extra); expected 'python' or 'auto'")
    if method == "auto":
        return "compiled" if _numba_available() else "python"
    return method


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
        A triangle mesh (with or without boundary, possibly disconnected,
        with unreferenced vertices).  A non-manifold mesh is repaired by
        :func:`geomlab.mesh.make_manifold` (see the notes).  Zero-length
        edges are refused (``ValueError``).
    method : {"auto", "python", "compiled"}, keyword-only
        Who runs the propagation: the pure-Python loop of this module, or
        the numba kernel of :mod:`~geomlab.geodesics.exact_kernel` (same
        windows, distances and paths, bit for bit; compiled once and cached
        on disk).  ``"auto"``: compiled whenever numba is installed, at every
        size, else Python.
        ``"compiled"`` without numba raises ``ValueError``.

    Attributes
    ----------
    method : str
        ``"python"`` or ``"compiled"`` (``"auto"`` resolved).
    V, F : ndarray
        The mesh the windows live on: the input, or its manifold repair
        (same faces in the same order, split vertices appended).
    vertex_parent : (n2,) ndarray of int
        Input vertex of every vertex of :attr:`V` (``arange(n)`` unless repaired).
    repaired : bool
        Whether the input was non-manifold and :attr:`V`, :attr:`F` are its repair.
    edges : (ne, 2) ndarray of int
        Undirected edges ``(i, j)`` of :attr:`F`, ``i < j``; windows are indexed by edge.
    edge_faces : (ne, 2) ndarray of int
        The face on each side of every edge (-1 on the boundary).
    pseudo_source_vertex, total_angle : (n2,) ndarray
        Saddle vertices (total angle :math:`> 2\pi`) and boundary vertices; the
        total angle at each vertex of :attr:`V`.
    distance : (n,) ndarray of float
        After :meth:`propagate`: distance at each input vertex (``inf`` if
        not connected to a source, unreferenced, or not final after a
        partial propagation).
    complete : bool
        After :meth:`propagate`: False if it stopped at ``max_windows`` or
        ``max_distance`` (a partial wavefront).
    radius : float
        After :meth:`propagate`: ``inf`` if complete, else the distance up to
        which everything (distances, windows, paths) is final.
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
    which after squaring twice is a quadratic in :math:`x`.  A child
    window's pseudo-source is placed in the new edge's frame from its
    distances :math:`r_0, r_1` to the edge's end points (intersection of two
    circles), so that the distances at the mesh vertices stay exact even on
    needle-thin triangles.

    Exact geodesics need a manifold: on a non-manifold mesh the windows run on
    :func:`geomlab.mesh.make_manifold`'s repair (non-manifold edges cut,
    pinched vertices split per fan).  A vertex source stands for all its
    copies and the distance of an input vertex is the minimum over its
    copies; a path to it ends at its nearest copy.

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

    def __init__(self, V, F, *, method: str = "auto"):
        V, F = check_mesh(V, F)
        n_in = V.shape[0]
        parent = np.arange(n_in, dtype=np.int64)
        repaired = False
        if not (is_edge_manifold(F) and is_vertex_manifold(F)):
            V, F, parent = make_manifold(V, F)            # windows need a manifold: run on the repair
            parent = np.asarray(parent, dtype=np.int64)
            repaired = True
        # manifold now (checked, or made so by the repair): the topology without checking it again
        V, F, topo = prepare_mesh(V, F)
        self.V, self.F, self._topo = V, F, topo
        self.vertex_parent, self.repaired, self._n_in = parent, repaired, n_in
        order = np.argsort(parent, kind="stable")
        self._copies = (np.concatenate([[0], np.cumsum(np.bincount(parent, minlength=n_in))]), order)
        self.n, self.m = V.shape[0], F.shape[0]
        E, EF, FE = topo.edges, topo.edge_faces, topo.face_edges
        self.edges, self.edge_faces = E, EF
        A, B = V[E[:, 0]], V[E[:, 1]]
        L = np.linalg.norm(B - A, axis=1)
        scale = float(np.mean(L)) if L.size else 1.0
        short = np.flatnonzero(L <= 1e-12 * scale)
        if short.size:
            raise ValueError(f"F: edge(s) {E[short[:10]].tolist()} have zero length (coincident vertices), "
                             "so their faces are degenerate and cannot be unfolded by the exact method; "
                             "merge the vertices with geomlab.io.merge_duplicate_vertices, or use "
                             "heat_distance / fast_marching")
        self._L_arr = L
        # back-trace: steps shorter than this are zero-length (the point is on that edge or at that vertex)
        self._eps_len = 1e-12 * scale + 4e-16 * (float(np.abs(V).max()) if V.size else 0.0)
        D = (B - A) / L[:, None]
        self._dir = D
        theta = corner_angles(V, F)
        total = np.bincount(F.ravel(), weights=theta.ravel(), minlength=self.n)
        self.total_angle = total
        self.pseudo_source_vertex = (total > 2 * np.pi * (1 + 1e-9)) | topo.boundary
        # propagation records per (edge, side), as arrays (the compiled kernel reads them; the
        # Python propagation reads the same numbers as lists, _rec): the opposite vertex q in the
        # edge's frame, and for the two target edges (a, q) and (b, q) of the face the first end
        # point p0, the direction p1 - p0 in the same frame, the length, and the side of the
        # target edge the child windows propagate into (-1 on the boundary)
        if _numba_available():
            rec_q, rec_f, rec_i = compiled(_edge_records)(V, F, E, EF, FE, L, D)
        else:
            rec_q, rec_f, rec_i = _edge_records_numpy(V, F, E, EF, FE, L, D)
        self._rec_q, self._rec_f, self._rec_i = rec_q, rec_f, rec_i
        # faces around each vertex (CSR) for pseudo-source emission and back-tracing
        self._vf_ptr, self._vf_face_arr, self._vf_corner_arr = topo.corner_ptr, topo.corner_face, topo.corner_index
        # apexes of zero-area "cap" faces: a vertex lying on the opposite edge (back-tracing may pass there)
        C = V[F]
        height = np.linalg.norm(np.cross(C[:, 1] - C[:, 0], C[:, 2] - C[:, 0]), axis=1)[:, None] / \
            np.maximum(L[FE], 1e-300)                                          # (m, 3): corner over its edge
        self._apex = {}
        for f, c in zip(*np.nonzero(height <= 1e-9 * L[FE])):
            a, b = C[f, (c + 1) % 3], C[f, (c + 2) % 3]
            t = float((C[f, c] - a) @ (b - a)) / max(float((b - a) @ (b - a)), 1e-300)
            if -1e-9 <= t <= 1 + 1e-9:                                      # on the segment, not beyond
                self._apex.setdefault(int(FE[f, c]), []).append(int(F[f, c]))
        self.distance = None
        self._W = None
        self._windows_cache = None                  # (self._W, windows) of the last propagation
        self.method = _pick_method(method)

    # lists for the pure-Python propagation and the back-trace (built on first use)
    @cached_property
    def _E(self):
        return self.edges.tolist()

    @cached_property
    def _EF(self):
        return self.edge_faces.tolist()

    @cached_property
    def _FE(self):
        return self._topo.face_edges.tolist()

    @cached_property
    def _Flist(self):
        return self.F.tolist()

    @cached_property
    def _L(self):
        return self._L_arr.tolist()

    @cached_property
    def _vf_face(self):
        return self._vf_face_arr.tolist()

    @cached_property
    def _vf_corner(self):
        return self._vf_corner_arr.tolist()

    @cached_property
    def _rec(self):
        """``_rec[e][k] = (q_x, q_y, target_a, target_b)`` (None on a boundary side) with
        ``target = (edge, p0_x, p0_y, d_x, d_y, length, side)``: the arrays of ``__init__`` as lists."""
        q, f, i, EF = self._rec_q.tolist(), self._rec_f.tolist(), self._rec_i.tolist(), self._EF
        return [[(q[e][k][0], q[e][k][1], (i[e][k][0][0], *f[e][k][0], i[e][k][0][1]),
                  (i[e][k][1][0], *f[e][k][1], i[e][k][1][1])) if EF[e][k] >= 0 else None
                 for k in (0, 1)] for e in range(len(EF))]

    # ------------------------------------------------------------------ propagation
    def propagate(self, sources, *, max_windows: int | None = None,
                  max_distance: float | None = None) -> "ExactGeodesics":
        """Run the window propagation from ``sources`` (vertex indices and/or MeshPoints) (§15.3.6).

        Parameters
        ----------
        sources : int, MeshPoint or sequence of them
            On a repaired non-manifold mesh (see the class notes) a vertex
            source stands for all its copies.
        max_windows : int, optional
            Bound on the number of processed windows (default ``2000 * n_edges``,
            never a hang).  When it is reached the propagation **stops with a
            partial wavefront**: :attr:`complete` is False and :attr:`radius`
            is the distance of the first window left unprocessed.
        max_distance : float, optional
            Stop once every window left is farther than this (a geodesic disk).

        Returns
        -------
        self
            With :attr:`distance` (n,), :attr:`windows`, :attr:`complete`
            and :attr:`radius` filled in.  After a partial run, ``distance`` is
            exact on every vertex with distance ``<= radius`` (and on all those
            ``<= max_distance``) and ``inf`` on the vertices not yet final;
            the windows, :meth:`wavefront` and :meth:`path` are exact up to
            ``radius``.

        Raises
        ------
        ValueError
            Bad sources (out of range, unreferenced vertex, ...), or a bad
            ``max_windows`` / ``max_distance``.
        """
        faces, bary, pos = self._topo.sources(self._input_sources(sources), self.V, self.F)
        ne = self.edges.shape[0]
        limit = 2000 * ne if max_windows is None else as_nonnegative_int(max_windows, name="max_windows",
                                                                         minimum=1)
        stop = math.inf if max_distance is None else as_positive(max_distance, name="max_distance",
                                                                 allow_zero=True)
        self._src = (faces, bary, pos)
        # the sources in order: a vertex (index), or a point inside a face (-1 and its three windows)
        seeds = []
        for k in range(len(faces)):
            j = int(np.argmax(bary[k]))
            if bary[k, j] > 1 - 1e-12:                       # a vertex source
                seeds.append((int(self.F[faces[k], j]), None))
            else:
                seeds.append((-1, self._face_point_windows(int(faces[k]), pos[k])))
        if self.method == "compiled":
            d, pops, radius = self._propagate_compiled(seeds, limit, stop)
        else:
            d, pops, radius = self._propagate_python(seeds, limit, stop)
        self.n_windows_processed = pops
        self.complete = not math.isfinite(radius)
        self.radius = radius
        d = np.array(d, dtype=float)
        d[d > radius] = math.inf                             # not final yet (only upper bounds)
        self._dv = d
        self._dv_list = d.tolist()
        if self.repaired:
            out = np.full(self._n_in, math.inf)
            np.minimum.at(out, self.vertex_parent, d)
            self.distance = out
        else:
            self.distance = d
        return self

    def _propagate_python(self, seeds, limit, stop):
        """The window propagation in pure Python (§15.3.6): ``(d, processed windows, radius)``."""
        ne = self.edges.shape[0]
        self._W = [[] for _ in range(ne)]
        self._d = [math.inf] * self.n
        self._heap = []
        self._seq = 0
        self._pseudo = self.pseudo_source_vertex.tolist()
        for k, (v, wins) in enumerate(seeds):
            if v >= 0:
                if self._d[v] > 0:
                    self._d[v] = 0.0
                    self._emit_vertex(v, 0.0, -1 - k)
            else:
                for (e, sx, sy, other) in wins:
                    self._insert(_W(e, 0.0, self._L[e], sx, sy, 0.0, other, -1 - k))
        heap, pops = self._heap, 0
        radius = math.inf
        while heap:
            key = heap[0][0]
            if key > stop:
                radius = key
                break
            kind, obj = heap[0][2], heap[0][3]
            if kind == 0 and obj.alive and not obj.done and pops >= limit:
                radius = key                                 # partial: everything <= key is final
                break
            heapq.heappop(heap)
            if kind == 1:                                    # a pseudo-source vertex
                v = obj
                if self._d[v] == key:
                    self._emit_vertex(v, key, v)
                continue
            if not obj.alive or obj.done:
                continue
            pops += 1
            obj.done = True
            self._propagate_window(obj)
        return self._d, pops, radius

    def _propagate_compiled(self, seeds, limit, stop):
        """The same propagation by the numba kernel (:mod:`geomlab.geodesics.exact_kernel`)."""
        from .exact_kernel import propagate_windows
        ns = len(seeds)
        src_v = np.array([v for v, _ in seeds], dtype=np.int64).reshape(ns)
        src_e = np.zeros((ns, 3), dtype=np.int64)
        src_side = np.zeros((ns, 3), dtype=np.int64)
        src_s = np.zeros((ns, 3, 2))
        for k, (v, wins) in enumerate(seeds):
            if v < 0:
                for c, (e, sx, sy, other) in enumerate(wins):
                    src_e[k, c], src_side[k, c], src_s[k, c] = e, other, (sx, sy)
        i64 = lambda a: np.ascontiguousarray(a, dtype=np.int64)    # noqa: E731 (one compiled signature)
        wf, wi, ptr, d, pops, radius = propagate_windows(
            np.ascontiguousarray(self._L_arr, dtype=float), i64(self.edges), i64(self.edge_faces),
            i64(self._topo.face_edges), i64(self._vf_ptr), i64(self._vf_face_arr), i64(self._vf_corner_arr),
            self._rec_q, self._rec_f, self._rec_i, np.ascontiguousarray(self.pseudo_source_vertex, dtype=bool),
            src_v, src_e, src_side, src_s, int(limit), float(stop))
        self._W = _WindowArrays(wf, wi, ptr)
        return d, int(pops), float(radius)

    def _face_point_windows(self, f, p):
        """The windows of a source point p inside face f on the face's three edges: (edge, s_x, s_y, side)."""
        E, EF = self.edges, self.edge_faces
        out = []
        for c in range(3):
            e = int(self._topo.face_edges[f, c])
            rel = p - self.V[E[e, 0]]
            sx = float(rel @ self._dir[e])
            sy = float(np.linalg.norm(rel - sx * self._dir[e]))
            k = 0 if EF[e, 0] == f else 1
            other = 1 - k if EF[e, 1 - k] >= 0 else -1
            out.append((e, sx, sy, other))
        return out

    def _input_sources(self, sources):
        """Sources in the indexing of :attr:`V` (a vertex of the input -> all its copies)."""
        if not self.repaired:
            return sources
        if isinstance(sources, (MeshPoint, numbers.Integral, np.integer)):
            sources = [sources]
        elif isinstance(sources, np.ndarray):
            if sources.dtype.kind not in "iu":
                return sources                               # the topology's message
            sources = sources.ravel().tolist()
        else:
            try:
                sources = list(sources)
            except TypeError:
                return sources
        out = []
        for s_ in sources:
            if isinstance(s_, (numbers.Integral, np.integer)) and not isinstance(s_, (bool, np.bool_)):
                v = as_index(s_, self._n_in, name="sources: vertex")
                out.extend(self._vertex_copies(v))
            else:
                out.append(s_)
        return out

    def _vertex_copies(self, v):
        ptr, order = self._copies
        return order[ptr[v]:ptr[v + 1]].tolist()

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
            self._insert(_W(e, 0.0, L[e], r[0], r[1], dv, other, src))
            # windows along the two edges through v (not propagated: the source is on the line)
            for e2 in (FE[f][(c + 1) % 3], FE[f][(c + 2) % 3]):
                x = 0.0 if E[e2][0] == v else L[e2]
                self._insert(_W(e2, 0.0, L[e2], x, 0.0, dv, -1, src))

    def _propagate_window(self, w):
        if w.side < 0:
            return
        rec = self._rec[w.e][w.side]
        sx, sy, b0, b1 = w.sx, w.sy, w.b0, w.b1
        for (et, p0x, p0y, dx, dy, Lt, nxt) in (rec[2], rec[3]):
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
            # from its distances to the end points (circle intersection: rotating by the edge
            # direction loses ~1e-7 on a 1e-9-long needle edge, and the vertex distances with it)
            rx, ry = sx - p0x, -sy - p0y
            r0 = math.hypot(rx, ry)
            r1 = math.hypot(rx - dx, ry - dy)
            nsx = 0.5 * ((r0 - r1) * (r0 + r1) / Lt + Lt)
            nsy = math.sqrt(max(0.0, (r0 - nsx) * (r0 + nsx)))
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
        if isinstance(self._W, _WindowArrays) and not self._W.touched:
            e, b0, b1, sx, sy, sg, src = self._W.columns()
        else:
            rows = [(o.e, o.b0, o.b1, o.sx, o.sy, o.sigma, o.src) for lst in self._W for o in lst]
            e, b0, b1, sx, sy, sg, src = (np.array(c) for c in zip(*rows)) if rows else [np.zeros(0)] * 7
        if e.size == 0 or lev.size == 0:
            return np.zeros((0, 3)), np.zeros(0, dtype=np.int64), np.zeros(0)
        e = e.astype(np.int64)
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
        """Distance at a vertex index or a MeshPoint (any point of a face).

        ``inf`` if the point is not reached (another component, or beyond
        :attr:`radius` after a partial propagation).
        """
        self._require()
        if isinstance(point, MeshPoint):
            f = as_index(point.face, self.m, name="point: MeshPoint.face")
            P = np.asarray(point.bary) @ self.V[self.F[f]]
            val = self._best_in_face(f, P, exclude_edge=-1)[0]
            return val if val <= self.radius else math.inf
        v = as_index(point, self._n_in, name="point")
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
        tol = 1e-9 * self._L[e]
        for o in self._W[e]:
            if o.side < 0 or self._EF[e][o.side] != g or o.src == skip_src:
                continue
            x = o.sx + (px - o.sx) * o.sy / (py + o.sy) if py + o.sy > 0 else o.sx
            if o.b0 - tol <= x <= o.b1 + tol:
                out.append((o.sigma + math.hypot(px - o.sx, py + o.sy), min(max(x, o.b0), o.b1), o))
        return out

    def _best_in_face(self, g, P, exclude_edge, skip_src=None):
        """Smallest distance at a point P of face g from its windows, vertices and sources: (value, kind, data)."""
        best = (math.inf, None, None)
        for e in self._FE[g]:
            if e == exclude_edge:
                continue
            for val, x, o in self._candidates_from_edge(e, g, P, skip_src):
                if val < best[0]:
                    best = (val, "edge", (e, x, o))
        d = self._dv_list
        for v in self._Flist[g]:
            if math.isfinite(d[v]) and v != skip_src:
                val = d[v] + float(np.linalg.norm(P - self.V[v]))
                if val < best[0]:
                    best = (val, "vertex", v)
        faces, _, pos = self._src
        for k in np.flatnonzero(faces == g):
            val = float(np.linalg.norm(P - pos[k]))
            if val < best[0]:
                best = (val, "source", int(k))
        return best

    def _back_step(self, P, items, at_vertex, blocked):
        """The next step back from point P (§15.3.7): ``(value, kind, data, face)`` or None.

        ``items``: ``(face, edges)`` pairs; the windows on ``edges`` propagating
        into ``face``, the vertices of ``face`` (other than ``at_vertex``) and the
        sources inside it are the candidates.  A zero-length window step (P on
        that edge: only through a zero-area face, as vertices are handled as
        vertices) is allowed unless its edge is in ``blocked`` (the edges already
        crossed at P).  Among the candidates whose value is within
        ``_TIE`` (relative) of the smallest, the simplest wins: a source, then a
        vertex (the one closest to the sources), then a window.
        """
        d, V, eps = self._dv_list, self.V, self._eps_len
        faces, _, pos = self._src
        cands = []
        for f, edges in items:
            for e in edges:
                A = V[self._E[e][0]]
                for val, x, o in self._candidates_from_edge(e, f, P):
                    if e not in blocked or float(np.linalg.norm(A + x * self._dir[e] - P)) > eps:
                        cands.append((2, val, "edge", (e, x, o), f))
            ws = list(self._Flist[f])
            for e in self._FE[f]:
                ws.extend(self._apex.get(e, ()))      # vertices lying on an edge of f (zero-area caps)
            for w in ws:
                if w != at_vertex and math.isfinite(d[w]):
                    cands.append((0 if d[w] == 0.0 else 1, d[w] + float(np.linalg.norm(P - V[w])),
                                  "vertex", w, f))
            for k in np.flatnonzero(faces == f):
                cands.append((0, float(np.linalg.norm(P - pos[k])), "source", int(k), f))
        if not cands:
            return None
        best = min(c[1] for c in cands)
        if not math.isfinite(best):
            return None
        tol = _TIE * best + eps
        prio, val, kind, data, f = min((c for c in cands if c[1] <= best + tol),
                                       key=lambda c: (c[0], c[1] if c[2] != "vertex" else d[c[3]]))
        return val, kind, data, f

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
            pseudo-source vertices in between); ``(0, 3)`` if the target is
            not connected to any source.  Its length equals the distance
            within ``1e-9`` (relative).
        faces : list of int, if ``return_faces``

        Raises
        ------
        ValueError
            Bad target; :meth:`propagate` not called; a target beyond
            :attr:`radius` of a partial propagation.
        RuntimeError
            If the back-trace cannot be completed into a path of the right
            length (never a truncated path).

        Notes
        -----
        From a point :math:`P` (the target, an edge crossing or a vertex) the
        trace moves to the candidate :math:`Q` minimising :math:`d(Q) + |PQ|`:
        the crossing of the ray from a window's pseudo-source to :math:`P`
        with the window's edge, or a vertex or source of the face.  Near-ties
        (relative ``1e-11``) go to a source, then to a vertex, then to a
        window; zero-length steps are skipped, a vertex is visited at most
        once and the number of steps is bounded (a shortest path crosses
        every edge at most once).
        """
        self._require()
        d = self._dv_list
        if isinstance(target, MeshPoint):
            g = as_index(target.face, self.m, name="target: MeshPoint.face")
            b = np.asarray(target.bary, dtype=float)
            P = b @ self.V[self.F[g]]
            j = int(np.argmax(b))
            if b[j] > 1 - 1e-12:                              # at a vertex
                state, strip = ("vertex", self._Flist[g][j]), []
            else:
                state, strip = ("face", g, P, -1), [g]
            D = self._best_in_face(g, P, exclude_edge=-1)[0]
            what = repr(target)
        else:
            v = as_index(target, self._n_in, name="target")
            u = min(self._vertex_copies(v), key=lambda c: d[c])     # on a repaired mesh: the nearest copy
            D = d[u]
            P = self.V[u]
            state = ("vertex", u)
            strip = []
            what = f"vertex {v}"
        if not math.isfinite(D) or D > self.radius:
            if not self.complete and self._reachable(state):
                raise ValueError(f"target: {what} is beyond the partial propagation (it stopped at "
                                 f"distance {self.radius:.6g}); propagate with a larger max_windows or "
                                 "max_distance")
            return (np.zeros((0, 3)), []) if return_faces else np.zeros((0, 3))
        pts = [np.array(P, dtype=float)]
        visited, blocked = set(), set()             # vertices passed; edges crossed at the current point
        cap = len(self._L) + 2 * self.n + 10
        done = False
        for _ in range(cap):
            if state[0] == "vertex":
                u = state[1]
                if d[u] == 0.0:
                    done = True
                    break
                if u in visited:
                    raise RuntimeError(f"path: the back-trace to target {what} came back to vertex {u} (a cycle); "
                                       "no shortest path returned")
                visited.add(u)
                items = []
                for idx in range(self._vf_ptr[u], self._vf_ptr[u + 1]):
                    f, c = self._vf_face[idx], self._vf_corner[idx]
                    items.append((f, (self._FE[f][c],)))
                Pc = self.V[u]
                step = self._back_step(Pc, items, u, blocked)
            else:
                _, g, Pc, excl = state
                items = [(g, [e for e in self._FE[g] if e != excl])]
                if excl < 0 and isinstance(target, MeshPoint):
                    # a target on an edge: the path may come from the face on the other side
                    for c in range(3):
                        if b[c] <= 1e-12:
                            e = self._FE[g][c]
                            items = [(g, [x for x in self._FE[g] if x != e])]
                            g2 = self._EF[e][1] if self._EF[e][0] == g else self._EF[e][0]
                            if g2 >= 0:
                                items.append((g2, [x for x in self._FE[g2] if x != e]))
                step = self._back_step(Pc, items, -1, blocked)
            if step is None:
                raise RuntimeError(f"path: the back-trace to target {what} found no way back at {Pc.tolist()}; "
                                   "no shortest path returned")
            val, kind, data, f = step
            if not strip or strip[-1] != f:
                strip.append(f)
            if kind == "source":
                pts.append(self._src[2][data])
                done = True
                break
            if kind == "edge":
                e, x, o = data
                Le = self._L[e]
                snap = self._eps_len
                if x > snap and x < Le - snap:
                    X = self.V[self._E[e][0]] + x * self._dir[e]
                    if float(np.linalg.norm(X - Pc)) > self._eps_len:
                        blocked = set()
                    blocked.add(e)
                    pts.append(X)
                    g_next = self._EF[e][1 - o.side]
                    if g_next < 0:  # pragma: no cover - windows always propagate away from a face
                        raise RuntimeError(f"path: the back-trace to target {what} left the mesh at edge {e}")
                    state = ("face", g_next, X, e)
                    if strip[-1] != g_next:
                        strip.append(g_next)
                    continue
                data = self._E[e][0] if x <= snap else self._E[e][1]     # the crossing is at a vertex
                if not math.isfinite(d[data]):
                    raise RuntimeError(f"path: the back-trace to target {what} reached vertex {data} of unknown "
                                       "distance; no shortest path returned")
            pts.append(self.V[data])
            state, blocked = ("vertex", data), set()
        if not done:
            raise RuntimeError(f"path: the back-trace to target {what} did not reach a source in {cap} steps; "
                               "no shortest path returned")
        out = np.array(pts[::-1])
        keep = np.ones(len(out), dtype=bool)
        keep[1:] = np.linalg.norm(np.diff(out, axis=0), axis=1) > self._eps_len
        out = out[keep]
        length = float(np.linalg.norm(np.diff(out, axis=0), axis=1).sum())
        if abs(length - D) > _PATH_RTOL * D + 10 * self._eps_len:
            raise RuntimeError(f"path: the back-trace to target {what} gave a path of length {length!r} for the "
                               f"distance {D!r} (ratio {length / D:.6g}); no shortest path returned")
        return (out, strip[::-1]) if return_faces else out

    def _reachable(self, state):
        """Whether the vertex/face of a back-trace state is connected to a source."""
        lab = self._topo.labels
        v = state[1] if state[0] == "vertex" else self._Flist[state[1]][0]
        faces = self._src[0]
        return bool(np.any(lab[[self._Flist[f][0] for f in faces.tolist()]] == lab[v]))


def exact_distance(V, F, sources) -> np.ndarray:
    r"""Exact polyhedral geodesic distance at every vertex (§15.3, MMP window propagation).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        Triangle mesh; a non-manifold one runs on its repair by
        :func:`geomlab.mesh.make_manifold` (see :class:`ExactGeodesics`).
    sources : int, MeshPoint or sequence of them
        Vertex indices and/or points inside faces.

    Returns
    -------
    d : (n,) ndarray of float
        Length of the shortest path on the polyhedral surface from the nearest
        source; ``inf`` on components without a source and on unreferenced
        vertices.

    Raises
    ------
    ValueError
        Bad mesh or sources, zero-length edges.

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
