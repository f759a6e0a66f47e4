"""Reference solutions of chapter 14's exercises (instructors only; not shipped to students).

Each ``my_…`` function has the name of the notebook's stub.  They use numpy
(and ``heapq``) only, never :mod:`geomlab.geodesics` (the core ones must not,
and the checks detect it).  The straightest geodesic is traced in 3D,
rotating the direction about every crossed edge — an independent route to
the reference, which unfolds the strip into the plane of the start face.
"""
import heapq

import numpy as np


def _corner_angles(V, F):
    """(m, 3) angle at each corner of each face."""
    out = np.empty(F.shape)
    for c in range(3):
        a = V[F[:, (c + 1) % 3]] - V[F[:, c]]
        b = V[F[:, (c + 2) % 3]] - V[F[:, c]]
        out[:, c] = np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.einsum("ij,ij->i", a, b))
    return out


def my_total_angle(V, F):
    V, F = np.asarray(V, float), np.asarray(F)
    return np.bincount(F.ravel(), weights=_corner_angles(V, F).ravel(), minlength=len(V))


def _boundary_vertex_mask(F, n):
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    uniq, count = np.unique(E, axis=0, return_counts=True)
    mask = np.zeros(n, dtype=bool)
    mask[uniq[count == 1].ravel()] = True
    return mask


def my_vertex_class(V, F, tol):
    V, F = np.asarray(V, float), np.asarray(F)
    omega = 2 * np.pi - my_total_angle(V, F)
    cls = np.where(omega > tol, 1, np.where(omega < -tol, -1, 0))
    cls[_boundary_vertex_mask(F, len(V))] = 2
    return cls


def my_dijkstra(G, source):
    n = G.shape[0]
    d = np.full(n, np.inf)
    d[source] = 0.0
    heap = [(0.0, source)]
    done = np.zeros(n, dtype=bool)
    while heap:
        du, u = heapq.heappop(heap)
        if done[u]:
            continue
        done[u] = True
        for k in range(G.indptr[u], G.indptr[u + 1]):
            v, w = G.indices[k], G.data[k]
            if du + w < d[v]:
                d[v] = du + w
                heapq.heappush(heap, (d[v], v))
    return d


def my_latitude_geodesic_curvature(theta, R):
    return np.cos(theta) / (R * np.sin(theta))


def _edge_faces(F):
    """dict: sorted edge (a, b) -> list of faces containing it."""
    out = {}
    for f, (a, b, c) in enumerate(np.asarray(F).tolist()):
        for e in ((a, b), (b, c), (c, a)):
            out.setdefault((min(e), max(e)), []).append(f)
    return out


def my_straightest_geodesic(V, F, face, bary, direction, length):
    V, F = np.asarray(V, float), np.asarray(F)
    faces_of = _edge_faces(F)
    f = int(face)
    x = np.asarray(bary, float) @ V[F[f]]
    n = np.cross(V[F[f, 1]] - V[F[f, 0]], V[F[f, 2]] - V[F[f, 0]])
    n /= np.linalg.norm(n)
    d = np.asarray(direction, float)
    d = d - (d @ n) * n
    d /= np.linalg.norm(d)
    points = [x]
    came_from = None                          # the edge we entered f through
    remaining = float(length)
    while True:
        # the exit edge: the first edge (a, b) of f hit by the ray x + t d, t > 0
        best = None
        for c in range(3):
            a, b = int(F[f, (c + 1) % 3]), int(F[f, (c + 2) % 3])
            if came_from == (min(a, b), max(a, b)):
                continue
            A, B = V[a], V[b]
            e = B - A
            # solve x + t d = A + s e in the face plane: 2x2 system on (t, s) via cross products with n
            M = np.array([[d @ d, -(d @ e)], [d @ e, -(e @ e)]])
            rhs = np.array([(A - x) @ d, (A - x) @ e])
            try:
                t, s = np.linalg.solve(M, rhs)
            except np.linalg.LinAlgError:
                continue                      # parallel to the edge
            if t > 1e-12 and -1e-12 <= s <= 1 + 1e-12 and (best is None or t < best[0]):
                best = (t, s, a, b)
        t, s, a, b = best
        if t >= remaining:
            points.append(x + remaining * d)
            return np.array(points)
        x = V[a] + s * (V[b] - V[a])
        points.append(x)
        remaining -= t
        key = (min(a, b), max(a, b))
        others = [g for g in faces_of[key] if g != f]
        if not others:                        # a boundary edge: the geodesic leaves the mesh
            return np.array(points)
        g = others[0]
        # rotate d about the edge from the plane of f into the plane of g
        u = (V[b] - V[a]) / np.linalg.norm(V[b] - V[a])
        along = d @ u
        across = np.linalg.norm(d - along * u)            # > 0: d points out of f
        c_g = V[[v for v in F[g] if v != a and v != b][0]]
        m_g = (c_g - V[a]) - ((c_g - V[a]) @ u) * u       # in the plane of g, from the edge into g
        m_g /= np.linalg.norm(m_g)
        d = along * u + across * m_g
        d /= np.linalg.norm(d)
        f, came_from = g, key


def my_unfold_one_ring(V, F, v, rescale):
    V, F = np.asarray(V, float), np.asarray(F)
    rows = np.flatnonzero(np.any(F == v, axis=1))
    nxt, prv = {}, {}
    for f in rows:                                         # wedge of f at v: from 'first' to 'second'
        c = int(np.flatnonzero(F[f] == v)[0])
        first, second = int(F[f, (c + 1) % 3]), int(F[f, (c + 2) % 3])
        nxt[first] = (int(f), second)
        prv[second] = first
    starts = [a for a in nxt if a not in prv]              # boundary: the edge (v, a) has one face
    closed = not starts
    first = int(F[rows[0], (int(np.flatnonzero(F[rows[0]] == v)[0]) + 1) % 3]) if closed else starts[0]
    ring, angles = [first], []
    for _ in range(len(rows)):
        f, second = nxt[ring[-1]]
        a, b = V[ring[-1]] - V[v], V[second] - V[v]
        angles.append(np.arctan2(np.linalg.norm(np.cross(a, b)), a @ b))
        ring.append(second)
    phi = np.concatenate([[0.0], np.cumsum(angles)])
    if rescale:
        phi *= (2 * np.pi if closed else np.pi) / phi[-1]
    ring = np.array(ring)
    r = np.linalg.norm(V[ring] - V[v], axis=1)
    return ring, np.c_[r * np.cos(phi), r * np.sin(phi)]
