"""Reference solutions of chapter 2's exercises (instructors only; not shipped to students).

Each ``my_…`` function has the name of the notebook's stub.  They use numpy
and scipy only, never the geomlab function an exercise re-implements
(``tests/test_exercise_registry.py`` checks that).
"""
import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components


def _undirected(F):
    """Unique undirected edges (e, 2), i < j, sorted; and how many faces each has."""
    F = np.asarray(F, dtype=np.int64)
    E = np.sort(np.stack([F.ravel(), F[:, [1, 2, 0]].ravel()], axis=1), axis=1)
    return np.unique(E, axis=0, return_counts=True)


def my_euler_characteristic(F):
    F = np.asarray(F)
    E, _ = _undirected(F)
    return int(np.unique(F).size - len(E) + len(F))


def my_boundary_loop_count(F):
    E, count = _undirected(F)
    B = E[count == 1]
    if len(B) == 0:
        return 0
    verts, inv = np.unique(B, return_inverse=True)
    inv = inv.reshape(B.shape)
    k = len(verts)
    G = sp.coo_matrix((np.ones(len(B)), (inv[:, 0], inv[:, 1])), shape=(k, k))
    return int(connected_components(G, directed=False)[0])


def my_one_ring(F, v):
    F = np.asarray(F)
    around = F[np.any(F == v, axis=1)]
    return np.setdiff1d(np.unique(around), [v])


def my_edges(F):
    return _undirected(F)[0]


def my_halfedge_arrays(F):
    F = np.asarray(F, dtype=np.int64)
    m = len(F)
    n = int(F.max()) + 1
    a, b = F.ravel(), F[:, [1, 2, 0]].ravel()              # half-edge 3f + k runs F[f, k] -> F[f, k + 1]
    H0 = 3 * m
    nxt = (3 * (np.arange(H0) // 3) + (np.arange(H0) + 1) % 3).astype(np.int64)
    key, rkey = a * n + b, b * n + a
    order = np.argsort(key)
    pos = np.minimum(np.searchsorted(key[order], rkey), H0 - 1)
    has_twin = key[order[pos]] == rkey
    lone = np.flatnonzero(~has_twin)                        # sides on the boundary
    nb = lone.size
    bnd = H0 + np.arange(nb)                                # their boundary half-edges, b -> a
    twin = np.empty(H0 + nb, dtype=np.int64)
    twin[:H0][has_twin] = order[pos[has_twin]]
    twin[lone], twin[bnd] = bnd, lone
    vertex = np.concatenate([b, a[lone]])
    face = np.concatenate([np.repeat(np.arange(m), 3), np.full(nb, -1)])
    leaving = np.full(n, -1, dtype=np.int64)
    leaving[b[lone]] = bnd                                  # the boundary half-edge leaving each boundary vertex
    nxt = np.concatenate([nxt, leaving[a[lone]]])
    return nxt, twin, vertex, face


def my_edge_flip(next, twin, vertex, face, h):
    nxt, twin, to, face = (np.array(x, dtype=np.int64) for x in (next, twin, vertex, face))
    t = twin[h]
    h1, t1 = nxt[h], nxt[t]                                 # w -> a in f0, u -> b in f1
    h2, t2 = nxt[h1], nxt[t1]                               # a -> u in f0, b -> w in f1
    a, b = to[h1], to[t1]
    f0, f1 = face[h], face[t]
    to[h], to[t] = a, b
    nxt[t1], nxt[h], nxt[h2] = h, h2, t1                    # f0 = (u, b, a): u -> b, b -> a, a -> u
    nxt[h1], nxt[t], nxt[t2] = t, t2, h1                    # f1 = (w, a, b): w -> a, a -> b, b -> w
    face[t1], face[h1] = f0, f1
    return nxt, twin, to, face
