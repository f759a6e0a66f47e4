"""Reference solutions of chapter 10's exercises (instructors only; not shipped to students).

Each ``my_…`` function has the name of the notebook's stub.  The core
solutions use numpy and scipy only (and, as the statements allow, the
chapter 9 operators of ``geomlab.laplacian``), never the geomlab smoothing
function they re-implement (``tests/test_exercise_registry.py`` checks that).
"""
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from geomlab.laplacian import cotan_laplacian, mass_matrix


def my_explicit_step(V, L, step):
    return V + step * (L @ V)


def my_taubin(V, L, lam, mu, iterations):
    X = np.array(V, dtype=float)
    for _ in range(iterations):
        X = X + lam * (L @ X)
        X = X + mu * (L @ X)
    return X


def my_fairing(V, F, fixed):
    V = np.asarray(V, dtype=float)
    Lw = cotan_laplacian(V, F).tocsr()
    fixed = np.unique(fixed)
    free = np.setdiff1d(np.arange(len(V)), fixed)
    X = V.copy()
    A = Lw[free][:, free].tocsc()
    X[free] = spla.splu(A).solve(-(Lw[free][:, fixed] @ V[fixed]))
    return X


def _boundary_mask(F, n):
    """Vertices on an edge that only one face has."""
    F = np.asarray(F)
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    E, count = np.unique(E, axis=0, return_counts=True)
    mask = np.zeros(n, dtype=bool)
    mask[E[count == 1].ravel()] = True
    return mask


def my_implicit_smoothing_step(V, F, h):
    V = np.asarray(V, dtype=float)
    n = len(V)
    Lw = cotan_laplacian(V, F).tocsr()
    m = mass_matrix(V, F).diagonal()                  # mixed Voronoi areas (the default kind)
    fixed = _boundary_mask(F, n)
    free, bnd = np.flatnonzero(~fixed), np.flatnonzero(fixed)
    A = (sp.diags(m[free]) - h * Lw[free][:, free]).tocsc()
    rhs = m[free, None] * V[free] + h * (Lw[free][:, bnd] @ V[bnd])
    X = V.copy()
    X[free] = spla.splu(A).solve(rhs)
    return X


def my_taubin_smoothing(V, F, lam, mu, iterations):
    X = np.array(V, dtype=float)
    F = np.asarray(F)
    n = len(X)
    i = F.ravel()
    j = F[:, [1, 2, 0]].ravel()
    A = sp.coo_matrix((np.ones(2 * i.size), (np.r_[i, j], np.r_[j, i])), shape=(n, n)).tocsr()
    A.data[:] = 1.0                                   # an interior edge appears in two faces: count it once
    deg = np.asarray(A.sum(axis=1)).ravel()
    L = (sp.diags(1.0 / np.maximum(deg, 1)) @ A - sp.eye(n)).tocsr()
    move = ~_boundary_mask(F, n)
    L = (sp.diags(move.astype(float)) @ L).tocsr()    # boundary rows zero: those vertices stay
    for _ in range(iterations):
        X = X + lam * (L @ X)
        X = X + mu * (L @ X)
    return X
