"""Reference solutions of chapter 9's exercises (instructors only; not shipped to students).

Each ``my_…`` function has the name of the notebook's stub.  The core
solutions use numpy and scipy only, never the geomlab function they
re-implement (``tests/test_exercise_solutions.py`` checks that).
"""
import numpy as np
import scipy.sparse as sp


def my_uniform_laplacian(F, n):
    F = np.asarray(F)
    i = F.ravel()
    j = np.roll(F, -1, axis=1).ravel()
    A = sp.coo_matrix((np.ones(2 * len(i)), (np.r_[i, j], np.r_[j, i])), shape=(n, n)).tocsr()
    A.data[:] = 1.0                                   # an edge shared by two faces counts once
    deg = np.asarray(A.sum(axis=1)).ravel()
    inv = np.divide(1.0, deg, out=np.zeros(n), where=deg > 0)
    return sp.diags(inv) @ A - sp.diags((deg > 0).astype(float))


def _cot(a, b):
    """cot of the angle between the rows of a and b."""
    return np.einsum("ij,ij->i", a, b) / np.linalg.norm(np.cross(a, b), axis=1)


def my_cotan_weight(V, F, i, j):
    V, F = np.asarray(V, float), np.asarray(F)
    w = 0.0
    for f in F:
        if i in f and j in f:
            k = next(int(x) for x in f if x != i and x != j)
            w += 0.5 * _cot((V[i] - V[k])[None], (V[j] - V[k])[None])[0]
    return w


def my_hat_gradient(vi, vj, vk):
    vi, vj, vk = (np.asarray(x, float) for x in (vi, vj, vk))
    N = np.cross(vj - vi, vk - vi)
    area2 = np.linalg.norm(N)
    e = vk - vj                                       # the edge opposite vi
    return np.cross(N / area2, e) / area2


def my_cotan_laplacian(V, F):
    V, F = np.asarray(V, float), np.asarray(F)
    n = len(V)
    rows, cols, vals = [], [], []
    for c in range(3):                                # the angle at corner c faces edge (c+1, c+2)
        o, a, b = F[:, c], F[:, (c + 1) % 3], F[:, (c + 2) % 3]
        w = 0.5 * _cot(V[a] - V[o], V[b] - V[o])
        rows += [a, b]
        cols += [b, a]
        vals += [w, w]
    rows, cols, vals = np.concatenate(rows), np.concatenate(cols), np.concatenate(vals)
    W = sp.coo_matrix((vals, (rows, cols)), shape=(n, n)).tocsr()
    return (W - sp.diags(np.asarray(W.sum(axis=1)).ravel())).tocsr()


def my_mass_matrix(V, F):
    V, F = np.asarray(V, float), np.asarray(F)
    area = 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    m = np.bincount(F.ravel(), weights=np.repeat(area / 3.0, 3), minlength=len(V))
    return sp.diags(m).tocsr()
