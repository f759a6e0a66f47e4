"""Reference solutions of chapter 3's exercises (instructors only; not shipped to students).

Each ``my_…`` function has the name of the notebook's stub.  They use numpy
and scipy only, never the geomlab function an exercise re-implements
(``tests/test_exercise_registry.py`` checks that).
"""
import heapq

import numpy as np
import scipy.sparse as sp
from scipy.spatial import cKDTree


def my_centroid_and_scatter(X):
    X = np.asarray(X, float)
    m = X.mean(axis=0)
    Y = X - m
    return m, Y.T @ Y


def my_plane_normal(X):
    _, S = my_centroid_and_scatter(X)
    return np.linalg.eigh(S)[1][:, 0]


def my_propagate(P, N, pairs):
    out = np.array(N, dtype=float)
    for p, c in pairs:
        if out[p] @ out[c] < 0:
            out[c] = -out[c]
    return out


def my_pca_normals(P, k):
    P = np.asarray(P, float)
    _, idx = cKDTree(P).query(P, k)                       # (n, k), the point itself first
    idx = np.asarray(idx).reshape(len(P), k)
    Y = P[idx] - P[idx].mean(axis=1, keepdims=True)       # (n, k, d)
    S = np.einsum("nki,nkj->nij", Y, Y)
    lam, vec = np.linalg.eigh(S)
    lam = np.clip(lam, 0.0, None)
    total = lam.sum(axis=1)
    variation = np.divide(lam[:, 0], total, out=np.zeros_like(total), where=total > 0)
    return vec[:, :, 0], variation


def my_oriented_normals(P, k):
    P = np.asarray(P, float)
    n = len(P)
    N, _ = my_pca_normals(P, k)
    _, idx = cKDTree(P).query(P, k + 1)                   # the point itself, then its k neighbours
    rows, cols = np.repeat(np.arange(n), k), idx[:, 1:].ravel()
    cost = 1.0 - np.abs(np.einsum("ij,ij->i", N[rows], N[cols])) + 1e-9
    G = sp.coo_matrix((cost, (rows, cols)), shape=(n, n)).tocsr()
    G = G.maximum(G.T).tocsr()                            # the Riemannian graph (symmetric)
    # Prim's algorithm grows the minimum spanning tree from the smallest unvisited index of each
    # component; a vertex joins the tree through its cheapest edge (u, v) and is flipped to agree with u
    out = N.copy()
    visited = np.zeros(n, dtype=bool)
    for root in range(n):
        if visited[root]:
            continue
        visited[root] = True
        heap = [(G.data[e], root, int(G.indices[e])) for e in range(G.indptr[root], G.indptr[root + 1])]
        heapq.heapify(heap)
        while heap:
            _, u, v = heapq.heappop(heap)
            if visited[v]:
                continue
            visited[v] = True
            if out[u] @ out[v] < 0:
                out[v] = -out[v]
            for e in range(G.indptr[v], G.indptr[v + 1]):
                w = int(G.indices[e])
                if not visited[w]:
                    heapq.heappush(heap, (G.data[e], v, w))
    return out
