"""Reference solutions of chapter 15's exercises (instructors only; not shipped to students).

Each ``my_…`` function has the name of the notebook's stub.  The core
solutions use numpy, scipy and :mod:`heapq` (and, for the heat method, the
chapter-9 matrices ``cotan_laplacian`` and ``mass_matrix``, which the
exercise allows), never the geomlab function they re-implement.
"""
import heapq

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from geomlab.laplacian import cotan_laplacian, mass_matrix


def my_heat_normalize_gradient(G):
    G = np.asarray(G, float)
    out = np.zeros_like(G)
    n = np.linalg.norm(G, axis=1)
    ok = n > 0
    out[ok] = -G[ok] / n[ok, None]
    return out


def my_fmm_update(a, b, TA, TB):
    a, b = np.atleast_2d(np.asarray(a, float)), np.atleast_2d(np.asarray(b, float))
    TA, TB = np.atleast_1d(np.asarray(TA, float)), np.atleast_1d(np.asarray(TB, float))
    fallback = np.minimum(TA + np.linalg.norm(a, axis=1), TB + np.linalg.norm(b, axis=1))
    out = fallback.copy()
    for k in range(len(TA)):
        P = np.vstack([a[k], b[k]])                       # rows A - C, B - C
        Q = np.linalg.inv(P @ P.T)
        t = np.array([TA[k], TB[k]])
        one = np.ones(2)
        # |grad T|^2 = (t - T 1)^T Q (t - T 1) = 1
        A2, B2, C2 = one @ Q @ one, -2 * one @ Q @ t, t @ Q @ t - 1
        disc = B2 * B2 - 4 * A2 * C2
        if disc < 0:
            continue
        T = (-B2 + np.sqrt(disc)) / (2 * A2)
        if np.all(Q @ (t - T) <= 0) and T >= t.max():
            out[k] = min(T, fallback[k])
    return out


def my_window_distance(x, b0, b1, d0, d1, sigma):
    sx = (d0 ** 2 - d1 ** 2 + b1 ** 2 - b0 ** 2) / (2 * (b1 - b0))
    sy = np.sqrt(max(d0 ** 2 - (sx - b0) ** 2, 0.0))
    return sigma + np.hypot(np.asarray(x, float) - sx, sy)


def _edges(F):
    """Unique undirected edges (e, 2) of the faces."""
    E = np.sort(np.vstack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    return np.unique(E, axis=0)


def my_dijkstra(V, F, sources):
    V, F = np.asarray(V, float), np.asarray(F)
    n = len(V)
    E = _edges(F)
    w = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
    neighbours = [[] for _ in range(n)]
    for (i, j), l in zip(E.tolist(), w.tolist()):
        neighbours[i].append((j, l))
        neighbours[j].append((i, l))
    d = np.full(n, np.inf)
    heap = []
    for s in set(int(s) for s in sources):
        d[s] = 0.0
        heap.append((0.0, s))
    heapq.heapify(heap)
    settled = np.zeros(n, bool)
    while heap:
        du, u = heapq.heappop(heap)
        if settled[u]:
            continue                                      # a stale entry (lazy deletion)
        settled[u] = True
        for v, l in neighbours[u]:
            if du + l < d[v]:
                d[v] = du + l
                heapq.heappush(heap, (d[v], v))
    return d


def _hat_gradients(V, F):
    """Gradients (3, m, 3) of the three hat functions per face, and the face areas (m,)."""
    N = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    twice_area = np.linalg.norm(N, axis=1)
    unit = N / twice_area[:, None]
    G = np.stack([np.cross(unit, V[F[:, (c + 2) % 3]] - V[F[:, (c + 1) % 3]]) / twice_area[:, None]
                  for c in range(3)])
    return G, 0.5 * twice_area


def my_heat_method(V, F, sources):
    V, F = np.asarray(V, float), np.asarray(F)
    n = len(V)
    sources = np.unique(np.asarray(sources, int))
    E = _edges(F)
    t = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1).mean() ** 2
    L = cotan_laplacian(V, F)
    M = mass_matrix(V, F, kind="barycentric")
    # (1) one backward Euler step of the heat flow
    delta = np.zeros(n)
    delta[sources] = 1.0
    u = spla.spsolve((M - t * L).tocsc(), delta)
    # (2) normalised negative gradient per face
    G, area = _hat_gradients(V, F)
    grad = sum(u[F[:, c], None] * G[c] for c in range(3))
    X = -grad / np.linalg.norm(grad, axis=1, keepdims=True)
    # (3) integrated divergence, Poisson solve with one vertex pinned, shift
    div = np.zeros(n)
    for c in range(3):
        np.add.at(div, F[:, c], -area * np.einsum("ij,ij->i", G[c], X))
    free = np.arange(n) != sources[0]
    phi = np.zeros(n)
    phi[free] = spla.spsolve(sp.csc_matrix(L)[free][:, free], div[free])
    return phi - phi[sources].min()
