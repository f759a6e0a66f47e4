r"""Fast marching on triangle meshes (§15.4.2, Kimmel & Sethian 1998).

A Dijkstra-like sweep that solves the eikonal equation :math:`|\nabla\phi| = 1`:
vertices are accepted in order of increasing distance, and a vertex ``C`` of
a triangle ``(C, A, B)`` whose two other corners are accepted gets the value
of the linear function on the triangle that takes the values
:math:`\phi_A, \phi_B` and has unit gradient (a plane wave), provided the
wave comes from inside the triangle; otherwise the Dijkstra-like update
:math:`\min(\phi_A + |CA|, \phi_B + |CB|)`.

Obtuse angles at ``C`` break the causality of this update; as Kimmel and
Sethian propose, the neighbouring triangles are unfolded into the plane of
``(C, A, B)`` until a vertex ``D`` appears inside the section of the angle
where both halves are acute, and ``(C, A, D)``, ``(C, D, B)`` are used instead.
"""
from __future__ import annotations

import heapq
import math

import numpy as np

from .._validate import as_choice, as_field, as_nonnegative_int, as_points
from ._support import prepare_mesh

__all__ = ["fast_marching", "FastMarching", "fmm_update"]


def fmm_update(a, b, TA, TB):
    r"""Plane-wave update of the third corner of a triangle (§15.4.2).

    Parameters
    ----------
    a, b : (k, d) array_like of float
        Vectors from the updated vertex ``C`` to the corners ``A`` and ``B``
        (any dimension ``d >= 2``; the triangle need not be in a plane with
        the axes).
    TA, TB : (k,) array_like of float
        Known distances at ``A`` and ``B``.

    Returns
    -------
    TC : (k,) ndarray of float
        The value at ``C`` of the linear function with
        :math:`T(A) = T_A,\ T(B) = T_B,\ |\nabla T| = 1` if its
        characteristic (the direction :math:`-\nabla T` seen from ``C``) lies
        inside the angle ``ACB``, else :math:`\min(T_A + |a|, T_B + |b|)`.

    Notes
    -----
    With :math:`P = [a; b]` (2 x d) and :math:`Q = (PP^T)^{-1}`, the gradient
    is :math:`g = P^T Q (t - T_C\mathbf 1)`, :math:`t = (T_A, T_B)`, so
    :math:`|g|^2 = 1` is the quadratic
    :math:`(\mathbf 1^TQ\mathbf 1)T_C^2 - 2(\mathbf 1^TQt)T_C + t^TQt - 1 = 0`
    whose larger root is taken.  The update is upwind iff both components
    of :math:`Q(t - T_C\mathbf 1)` are :math:`\le 0`.

    References
    ----------
    R. Kimmel, J. A. Sethian, "Computing geodesic paths on manifolds",
    PNAS 95(15), 1998.

    Examples
    --------
    >>> import numpy as np
    >>> # a plane wave moving along +x reaches C = (0, 0) from A = (-1, 0.5), B = (-1, -0.5)
    >>> fmm_update([[-1.0, 0.5]], [[-1.0, -0.5]], [0.0], [0.0]).round(6).tolist()
    [1.0]
    """
    a = as_points(np.atleast_2d(a), name="a")
    b = as_points(np.atleast_2d(b), name="b")
    if a.shape != b.shape:
        raise ValueError(f"a, b: expected two arrays of the same shape (k, d), got {a.shape}, {b.shape}")
    TA = as_field(np.atleast_1d(TA), a.shape[0], name="TA")
    TB = as_field(np.atleast_1d(TB), a.shape[0], name="TB")
    # T_C is translation- and scale-covariant: shift by min(TA, TB), scale each row to 1 (no over/underflow)
    c = np.minimum(TA, TB)
    s = np.abs(np.column_stack([a, b, TA - c, TB - c])).max(axis=1)
    s = np.where(s > 0, s, 1.0)
    a, b, ta, tb = a / s[:, None], b / s[:, None], (TA - c) / s, (TB - c) / s
    aa, ab, bb = (a * a).sum(1), (a * b).sum(1), (b * b).sum(1)
    det = aa * bb - ab * ab
    flat = ~(det > 0)                       # degenerate triangle: only the edge fallback is defined
    det = np.where(flat, 1.0, det)
    q11, q12, q22 = (np.where(flat, 0.0, x) for x in (bb / det, -ab / det, aa / det))
    return c + s * _update(q11, q12, q22, np.sqrt(aa), np.sqrt(bb), ta, tb)


def _update(q11, q12, q22, la, lb, TA, TB):
    fallback = np.minimum(TA + la, TB + lb)
    alpha = q11 + 2 * q12 + q22
    u1, u2 = q11 + q12, q12 + q22
    beta = -2 * (u1 * TA + u2 * TB)
    gamma = q11 * TA * TA + 2 * q12 * TA * TB + q22 * TB * TB - 1
    disc = beta * beta - 4 * alpha * gamma
    with np.errstate(invalid="ignore", divide="ignore"):
        T = (-beta + np.sqrt(disc)) / (2 * alpha)
        c1 = q11 * (TA - T) + q12 * (TB - T)
        c2 = q12 * (TA - T) + q22 * (TB - T)
    ok = (disc >= 0) & np.isfinite(T) & (c1 <= 0) & (c2 <= 0) & (T >= np.maximum(TA, TB))
    return np.where(ok, np.minimum(T, fallback), fallback)


def _march(T, known, ptr, by_v, rc, ra, rb, la, lb, q11, q12, q22):
    r"""The fast marching sweep, in place on ``T`` (distances, ``inf`` = unknown) and ``known``.

    Plain Python that runs as it is on lists (``method="python"``, the version to read and step
    through) and, compiled by numba, on arrays (``method="compiled"``): the same operations in
    the same order, with the same heap (:mod:`heapq`, ordered by ``(T, vertex)``), so both give
    bit-identical distances.

    Record ``k`` is an update triangle ``(C, A, B) = (rc[k], ra[k], rb[k])`` with edge lengths
    ``la[k] = |CA|``, ``lb[k] = |CB|`` and ``Q = (P P^T)^{-1} = [[q11, q12], [q12, q22]]``
    (see :func:`fmm_update`); ``by_v[ptr[v]:ptr[v + 1]]`` are the records with ``v`` as ``A``
    or ``B``.  When a vertex is accepted, each of its records updates ``C``: by the plane wave
    if both ``A`` and ``B`` are known (the larger root of the quadratic, if it is upwind, i.e.
    inside the angle ``ACB``, else the edge fallback), else along the edge from the accepted vertex.
    """
    heap = [(T[v], v) for v in range(len(T)) if T[v] < math.inf]
    heapq.heapify(heap)
    while len(heap) > 0:
        tv, v = heapq.heappop(heap)
        if known[v] or tv > T[v]:
            continue                                  # accepted already, or a stale entry
        known[v] = True
        for k in by_v[ptr[v]:ptr[v + 1]]:
            c = rc[k]
            if known[c]:
                continue
            i, j = ra[k], rb[k]
            if known[i] and known[j]:
                TA, TB = T[i], T[j]
                fallback = min(TA + la[k], TB + lb[k])
                new = fallback
                a11, a12, a22 = q11[k], q12[k], q22[k]
                alpha = a11 + 2 * a12 + a22
                if not alpha <= 0:
                    beta = -2 * ((a11 + a12) * TA + (a12 + a22) * TB)
                    gamma = a11 * TA * TA + 2 * a12 * TA * TB + a22 * TB * TB - 1
                    disc = beta * beta - 4 * alpha * gamma
                    if not disc < 0:
                        t = (-beta + math.sqrt(disc)) / (2 * alpha)
                        upwind = not (a11 * (TA - t) + a12 * (TB - t) > 0 or a12 * (TA - t) + a22 * (TB - t) > 0)
                        if not (t < TA or t < TB) and upwind and t < fallback:
                            new = t
            elif i == v:
                new = tv + la[k]
            else:
                new = tv + lb[k]
            if new < T[c]:
                T[c] = new
                heapq.heappush(heap, (new, c))


def _unfold(V, F, FE, EF, count, face, cc, ca, cb, max_unfold, r_out, P_out, ids, px, py):
    r"""Split the obtuse angles ``A C B`` of corners ``(face[k], cc[k], ca[k], cb[k])`` by unfolding (§15.4.2).

    For corner ``k`` the neighbouring triangles are unfolded into the plane of ``(C, A, B)``,
    across the edge opposite ``C`` and on across the edge that the acute section of the angle
    (the directions at most 90 degrees from both ``CA`` and ``CB``) crosses, until a vertex ``r``
    lands inside that section (at most ``max_unfold`` triangles).  Then ``r_out[k] = r`` and
    ``P_out[k]`` holds the unfolded vectors ``C->A``, ``C->r``, ``C->B`` in 3D (9 numbers): the
    updates use the triangles ``(C, A, r)`` and ``(C, r, B)``.  ``r_out[k] = -1`` when there is
    no such vertex: a degenerate triangle, a boundary or non-manifold edge, a strip that wraps
    around, or a zero-length edge on the way.

    ``ids``, ``px``, ``py`` (``max_unfold + 2`` entries) are scratch space: the vertices placed
    so far and their plane coordinates.  Like :func:`_march`, plain Python on lists or compiled
    by numba on arrays, with the same results (scalar arithmetic only).
    """
    for k in range(len(cc)):
        r_out[k] = -1
        f, c, a, b = face[k], cc[k], ca[k], cb[k]
        cx, cy, cz = V[c][0], V[c][1], V[c][2]
        ex, ey, ez = V[a][0] - cx, V[a][1] - cy, V[a][2] - cz          # C -> A
        wx, wy, wz = V[b][0] - cx, V[b][1] - cy, V[b][2] - cz          # C -> B
        nx, ny, nz = ey * wz - ez * wy, ez * wx - ex * wz, ex * wy - ey * wx
        ln = math.sqrt(ex * ex + ey * ey + ez * ez)
        lz = math.sqrt(nx * nx + ny * ny + nz * nz)
        if ln == 0 or lz == 0:
            continue                          # a degenerate face has no plane to unfold in
        # the plane of the face: x along CA, y = n x x; C at the origin
        xx, xy, xz = ex / ln, ey / ln, ez / ln
        nx, ny, nz = nx / lz, ny / lz, nz / lz
        yx, yy, yz = ny * xz - nz * xy, nz * xx - nx * xz, nx * xy - ny * xx
        ids[0], px[0], py[0] = a, ex * xx + ey * xy + ez * xz, 0.0
        ids[1], px[1], py[1] = b, wx * xx + wy * xy + wz * xz, wx * yx + wy * yy + wz * yz
        la = math.sqrt(px[0] * px[0] + py[0] * py[0])
        lb = math.sqrt(px[1] * px[1] + py[1] * py[1])
        uax, uay, ubx, uby = px[0] / la, py[0] / la, px[1] / lb, py[1] / lb
        nv, ip, iq, g = 2, 0, 1, f            # the edge (ids[ip], ids[iq]) of face g is crossed next
        for _ in range(max_unfold):
            p, q = ids[ip], ids[iq]
            j = 0
            while F[g][j] == p or F[g][j] == q:
                j += 1
            e = FE[g][j]                      # the edge (p, q): opposite g's third corner
            if count[e] > 2:
                break                         # no unique face across a non-manifold edge
            h = EF[e][0] if EF[e][0] != g else EF[e][1]
            if h < 0:
                break                         # a boundary edge
            j = 0
            while F[h][j] == p or F[h][j] == q:
                j += 1
            r = F[h][j]
            seen = r == c
            for i in range(nv):
                seen = seen or ids[i] == r
            if seen:
                break                         # the strip wrapped around: no valid unfolding
            # place r: |R - P_p| = |r - p|, |R - P_q| = |r - q|, on the far side of (p, q) from C
            dx, dy = px[iq] - px[ip], py[iq] - py[ip]
            L = math.sqrt(dx * dx + dy * dy)
            if L == 0:
                break                         # a zero-length edge (coincident vertices)
            ux, uy = dx / L, dy / L
            vx, vy = -uy, ux
            if vx * -px[ip] + vy * -py[ip] > 0:
                vx, vy = -vx, -vy             # away from C
            sx, sy, sz = V[r][0] - V[p][0], V[r][1] - V[p][1], V[r][2] - V[p][2]
            rp2 = sx * sx + sy * sy + sz * sz
            sx, sy, sz = V[r][0] - V[q][0], V[r][1] - V[q][1], V[r][2] - V[q][2]
            rq2 = sx * sx + sy * sy + sz * sz
            s = (rp2 - rq2 + L * L) / (2 * L)
            t2 = rp2 - s * s
            t = math.sqrt(t2) if t2 > 0 else 0.0
            Rx, Ry = px[ip] + s * ux + t * vx, py[ip] + s * uy + t * vy
            ids[nv], px[nv], py[nv] = r, Rx, Ry
            ir = nv
            nv += 1
            lr = math.sqrt(Rx * Rx + Ry * Ry)
            if lr == 0:
                break                         # r unfolds onto C: no direction
            da, db = Rx * uax + Ry * uay, Rx * ubx + Ry * uby      # lr * cos of the angles to CA, CB
            if da >= 0 and db >= 0:           # r is inside the acute section: back to 3D
                r_out[k] = r
                P = P_out[k]
                P[0], P[1], P[2] = px[0] * xx + py[0] * yx, px[0] * xy + py[0] * yy, px[0] * xz + py[0] * yz
                P[3], P[4], P[5] = Rx * xx + Ry * yx, Rx * xy + Ry * yy, Rx * xz + Ry * yz
                P[6], P[7], P[8] = px[1] * xx + py[1] * yx, px[1] * xy + py[1] * yy, px[1] * xz + py[1] * yz
                break
            if da < 0:                        # r is more than 90 deg from A: the section crosses (p, r)
                iq, g = ir, h
            else:                             # r is more than 90 deg from B: the section crosses (r, q)
                ip, g = ir, h


def _obtuse_kernel(V, F, out):
    """``out[3 f + i]``: is the angle at corner ``i`` of face ``f`` obtuse (numba; the numpy test in
    :class:`FastMarching` with the same operations: ``a.b < -1e-14 |a| |b|``)."""
    for f in range(F.shape[0]):
        for i in range(3):
            c, p, q = F[f, i], F[f, (i + 1) % 3], F[f, (i + 2) % 3]
            ax, ay, az = V[p, 0] - V[c, 0], V[p, 1] - V[c, 1], V[p, 2] - V[c, 2]
            bx, by, bz = V[q, 0] - V[c, 0], V[q, 1] - V[c, 1], V[q, 2] - V[c, 2]
            ab = ax * bx + ay * by + az * bz
            out[3 * f + i] = ab < -1e-14 * np.sqrt((ax * ax + ay * ay + az * az) * (bx * bx + by * by + bz * bz))


def _records_kernel(V, F, obtuse, r, P9, rc, ra, rb, la, lb, q11, q12, q22, ptr, by_v):
    """The update records and their vertex CSR in place (numba): what :class:`FastMarching` builds
    with numpy for ``method="python"``, in the same order and with the same operations, bit for bit.

    Records: the acute corners in corner order, then each obtuse corner (``r`` / ``P9`` from
    :func:`_unfold`: split into ``(C, A, r)``, ``(C, r, B)``, or kept); ``by_v[ptr[v]:ptr[v + 1]]``
    the records with ``v`` as ``A`` then as ``B`` (a stable counting sort).
    """
    nr = rc.shape[0]
    pa, pb = np.empty((nr, 3)), np.empty((nr, 3))
    k = 0
    for sweep in range(2):                        # 0: the acute corners, 1: the obtuse ones
        j = 0
        for f in range(F.shape[0]):
            for i in range(3):
                if obtuse[3 * f + i] != (sweep == 1):
                    continue
                c, p, q = F[f, i], F[f, (i + 1) % 3], F[f, (i + 2) % 3]
                if sweep == 1 and r[j] >= 0:
                    rc[k], ra[k], rb[k], rc[k + 1], ra[k + 1], rb[k + 1] = c, p, r[j], c, r[j], q
                    for t in range(3):
                        pa[k, t], pb[k, t], pa[k + 1, t], pb[k + 1, t] = P9[j, t], P9[j, 3 + t], P9[j, 3 + t], P9[j, 6 + t]
                    k += 2
                else:
                    rc[k], ra[k], rb[k] = c, p, q
                    for t in range(3):
                        pa[k, t], pb[k, t] = V[p, t] - V[c, t], V[q, t] - V[c, t]
                    k += 1
                j += sweep
    for k in range(nr):
        aa = pa[k, 0] * pa[k, 0] + pa[k, 1] * pa[k, 1] + pa[k, 2] * pa[k, 2]
        ab = pa[k, 0] * pb[k, 0] + pa[k, 1] * pb[k, 1] + pa[k, 2] * pb[k, 2]
        bb = pb[k, 0] * pb[k, 0] + pb[k, 1] * pb[k, 1] + pb[k, 2] * pb[k, 2]
        det = aa * bb - ab * ab
        if not det > 0:
            det = np.inf                          # degenerate triangles: only edge updates
        x, y, z = bb / det, -ab / det, aa / det
        q11[k] = x if np.isfinite(x) else 0.0
        q12[k] = y if np.isfinite(y) else 0.0
        q22[k] = z if np.isfinite(z) else 0.0
        la[k], lb[k] = np.sqrt(aa), np.sqrt(bb)
    for k in range(nr):
        ptr[ra[k] + 1] += 1
        ptr[rb[k] + 1] += 1
    for v in range(ptr.shape[0] - 1):
        ptr[v + 1] += ptr[v]
    fill = ptr[:-1].copy()
    for k in range(nr):
        by_v[fill[ra[k]]] = k
        fill[ra[k]] += 1
    for k in range(nr):
        by_v[fill[rb[k]]] = k
        fill[rb[k]] += 1


# bound at module level so that a test can monkeypatch this module's view of it
from ..accel import compiled as _compiled, numba_available as _numba_available  # noqa: E402


def _pick_method(method):
    """Resolve ``method``: 'auto' -> 'compiled' when numba is installed (at every size), else 'python'."""
    as_choice(method, ("auto", "python", "compiled"), name="method")
    if method == "compiled" and not _numba_available():
        raise ValueError("method: 'compiled' needs numba (not installed: pip install numba, or the accel "
                         "extra); expected 'python' or 'auto'")
    if method == "auto":
        return "compiled" if _numba_available() else "python"
    return method


class FastMarching:
    r"""Fast marching method on a triangle mesh (§15.4.2), with the update triangles precomputed.

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        Any triangle mesh: the update is per triangle, so a pinched vertex
        or an edge with three or more faces just offers more update
        triangles (unfolding for obtuse angles stops at such an edge).
    unfold : bool
        Split obtuse angles by unfolding neighbouring triangles (default True).
    max_unfold : int
        Unfolding steps per obtuse angle before giving up (then the obtuse
        triangle is used as it is).
    method : {"auto", "python", "compiled"}, keyword-only
        ``"python"``: the unfolding and the sweep run as plain Python
        (:func:`_unfold`, :func:`_march`: the version to read).  ``"compiled"``: the
        same two functions compiled by numba (cached on disk; ``python -m geomlab.warmup``
        compiles them once per machine), bit-identical distances.  ``"auto"`` (default):
        compiled whenever numba is installed, at every mesh size.

    Attributes
    ----------
    n_virtual : int
        Number of obtuse corners split by a virtual (unfolded) vertex.
    method : str
        ``"python"`` or ``"compiled"``, as resolved.

    Notes
    -----
    See :func:`fmm_update` for the local solver.  First-order accurate:
    the error decreases like :math:`O(h)`.

    References
    ----------
    R. Kimmel, J. A. Sethian, "Computing geodesic paths on manifolds",
    PNAS 95(15), 1998.  J. A. Sethian, "Level Set Methods and Fast Marching
    Methods", Cambridge University Press, 1999.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(3)
    >>> d = FastMarching(V, F).distance(0)
    >>> bool(abs(d.max() - np.pi) < 0.05)
    True
    """

    def __init__(self, V, F, *, unfold: bool = True, max_unfold: int = 12, method: str = "auto"):
        V, F, topo = prepare_mesh(V, F, edge_manifold=False)
        max_unfold = as_nonnegative_int(max_unfold, name="max_unfold", maximum=10_000)
        self.method = _pick_method(method)
        self.V, self.F, self._topo = V, F, topo
        n = V.shape[0]
        self.n = n
        C = F.ravel()
        A = F[:, [1, 2, 0]].ravel()
        B = F[:, [2, 0, 1]].ravel()
        compiled = self.method == "compiled"
        if compiled:
            obtuse = np.empty(C.size, dtype=np.bool_)
            _compiled(_obtuse_kernel)(V, F, obtuse)
        else:
            a, b = V[A] - V[C], V[B] - V[C]
            obtuse = (a * b).sum(1) < -1e-14 * np.sqrt((a * a).sum(1) * (b * b).sum(1))
        obt = np.flatnonzero(obtuse)
        r = np.full(obt.size, -1, dtype=np.int64)
        P9 = np.zeros((obt.size, 9))
        if unfold and obt.size:
            r, P9 = self._unfold(obt // 3, C[obt], A[obt], B[obt], max_unfold)
        split = r >= 0
        self.n_virtual = int(split.sum())
        if compiled:
            nr = C.size + self.n_virtual
            self._rc, self._ra, self._rb = (np.empty(nr, dtype=np.int64) for _ in range(3))
            self._la, self._lb = np.empty(nr), np.empty(nr)
            self._q = (np.empty(nr), np.empty(nr), np.empty(nr))
            self._ptr, self._by_v = np.zeros(n + 1, dtype=np.int64), np.empty(2 * nr, dtype=np.int64)
            _compiled(_records_kernel)(V, F, obtuse, r, P9, self._rc, self._ra, self._rb, self._la, self._lb,
                                       *self._q, self._ptr, self._by_v)
            self._lists = None
            return
        # records: the acute corners, then each obtuse corner as (C, A, r), (C, r, B) when split, else as it is
        cnt = np.where(split, 2, 1)
        first = np.cumsum(cnt) - cnt
        i1 = first[split]
        i2 = i1 + 1
        rc, ra, rb = np.repeat(C[obt], cnt), np.repeat(A[obt], cnt), np.repeat(B[obt], cnt)
        va, vb = np.repeat(a[obt], cnt, axis=0), np.repeat(b[obt], cnt, axis=0)
        rb[i1], ra[i2] = r[split], r[split]
        va[i1], vb[i1], va[i2], vb[i2] = P9[split, 0:3], P9[split, 3:6], P9[split, 3:6], P9[split, 6:9]
        keep = ~obtuse
        self._rc = np.concatenate([C[keep], rc])
        self._ra = np.concatenate([A[keep], ra])
        self._rb = np.concatenate([B[keep], rb])
        pa, pb = np.concatenate([a[keep], va]), np.concatenate([b[keep], vb])
        aa, abd, bb = (pa * pa).sum(1), (pa * pb).sum(1), (pb * pb).sum(1)
        det = aa * bb - abd * abd
        det = np.where(det > 0, det, np.inf)          # degenerate triangles: only edge updates
        self._q = tuple(np.nan_to_num(q, nan=0.0, posinf=0.0, neginf=0.0)
                        for q in (bb / det, -abd / det, aa / det))
        self._la, self._lb = np.sqrt(aa), np.sqrt(bb)
        # records touching each vertex as A or B (CSR)
        nr = len(self._rc)
        key = np.concatenate([self._ra, self._rb])
        self._by_v = np.concatenate([np.arange(nr), np.arange(nr)])[np.argsort(key, kind="stable")]
        self._ptr = np.concatenate([[0], np.cumsum(np.bincount(key, minlength=n))])
        self._lists = None

    def _unfold(self, face, cc, ca, cb, max_unfold):
        """:func:`_unfold` over the obtuse corners: ``r (k,)`` (-1: not split), ``P (k, 9)``."""
        topo, k = self._topo, len(cc)
        if self.method == "compiled":
            r, P = np.empty(k, dtype=np.int64), np.zeros((k, 9))
            s = max_unfold + 2
            _compiled(_unfold)(self.V, self.F, topo.FE, topo.EF, topo.count, face, cc, ca, cb, max_unfold, r, P,
                               np.empty(s, dtype=np.int64), np.empty(s), np.empty(s))
            return r, P
        r, P = [-1] * k, [[0.0] * 9 for _ in range(k)]
        s = max_unfold + 2
        _unfold(self.V.tolist(), self.F.tolist(), topo.FE.tolist(), topo.EF.tolist(), topo.count.tolist(),
                face.tolist(), cc.tolist(), ca.tolist(), cb.tolist(), max_unfold, r, P, [0] * s, [0.0] * s, [0.0] * s)
        return np.array(r, dtype=np.int64), np.array(P, dtype=np.float64).reshape(k, 9)

    def _records(self):
        return (self._ptr, self._by_v, self._rc, self._ra, self._rb, self._la, self._lb) + self._q

    def distance(self, sources=None, *, initial=None) -> np.ndarray:
        """Distance from ``sources`` (vertex indices and/or MeshPoints) at every vertex, shape (n,).

        Vertices of a MeshPoint's face start with their Euclidean distance to
        the point; unreachable vertices get ``inf``.  ``initial`` (n,) optionally
        gives known start values (``inf`` = unknown), e.g. exact distances near
        the source; the march then solves the eikonal equation with these
        boundary values.
        """
        n = self.n
        T = np.full(n, np.inf)
        if initial is not None:
            init = np.asarray(initial, dtype=float)
            if init.shape != (n,) or np.any(np.isnan(init)) or np.any(init < 0):
                raise ValueError(f"initial: expected ({n},) non-negative values (inf = unknown), "
                                 f"got shape {init.shape}")
            T = init.copy()
        if sources is None:
            if initial is None:
                raise ValueError("sources: expected vertex indices or MeshPoints (or initial values)")
            faces = bary = pos = ()
        else:
            faces, bary, pos = self._topo.sources(sources, self.V, self.F)
        for f, b, p in zip(faces, bary, pos):
            j = int(np.argmax(b))
            if b[j] > 1 - 1e-12:
                T[self.F[f, j]] = 0.0
            else:
                vs = self.F[f]
                T[vs] = np.minimum(T[vs], np.linalg.norm(self.V[vs] - p, axis=1))
        if not np.isfinite(T).any():
            return T
        if self.method == "compiled":
            _compiled(_march)(T, np.zeros(n, dtype=np.bool_), *self._records())
            return T
        if self._lists is None:                      # plain lists for the interpreted sweep
            self._lists = [x.tolist() for x in self._records()]
        Tl = T.tolist()
        _march(Tl, [False] * n, *self._lists)
        return np.array(Tl)


def fast_marching(V, F, sources, *, unfold: bool = True, method: str = "auto") -> np.ndarray:
    r"""Geodesic distance by the fast marching method on a triangle mesh (§15.4.2).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    sources : int, MeshPoint or sequence of them
    unfold : bool
        Handle obtuse triangles by unfolding (Kimmel & Sethian); default True.
    method : {"auto", "python", "compiled"}
        See :class:`FastMarching` (the same distances either way).

    Returns
    -------
    T : (n,) ndarray of float
        First-order approximation of the geodesic distance; ``inf`` where unreachable.

    Notes
    -----
    Solves :math:`|\nabla T| = 1`, :math:`T = 0` at the sources, one
    triangle at a time (see :func:`fmm_update`).

    References
    ----------
    R. Kimmel, J. A. Sethian, "Computing geodesic paths on manifolds", PNAS 95(15), 1998.

    Examples
    --------
    >>> import numpy as np
    >>> from geomlab.meshgen import disk
    >>> V, F = disk(8, 24)
    >>> T = fast_marching(V, F, 0)
    >>> bool(np.abs(T - np.linalg.norm(V, axis=1)).max() < 0.02)     # distance from the centre
    True
    """
    return FastMarching(V, F, unfold=unfold, method=method).distance(sources)
