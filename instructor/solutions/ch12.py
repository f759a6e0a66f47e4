"""Reference solutions of chapter 12's exercises (instructors only; not shipped to students).

Each ``my_…`` function has the name of the notebook's stub.  The solutions use
numpy and scipy (and the chapter 9 operators ``geomlab.laplacian.cotan_laplacian``
and ``mass_matrix``, which the statements allow), never the geomlab
deformation they re-implement.  The ARAP solution loops over the one-rings
(one 3x3 SVD per vertex), unlike geomlab's batched version.
"""
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from geomlab.laplacian import cotan_laplacian, mass_matrix


def _adjacency(F, n):
    F = np.asarray(F)
    i, j = F.ravel(), F[:, [1, 2, 0]].ravel()
    A = sp.coo_matrix((np.ones(2 * i.size), (np.r_[i, j], np.r_[j, i])), shape=(n, n)).tocsr()
    A.data[:] = 1.0
    return A


def my_umbrella(V, F):
    V = np.asarray(V, float)
    A = _adjacency(F, len(V))
    deg = np.asarray(A.sum(axis=1)).ravel()
    return (A @ V) / deg[:, None] - V


def _constrained_solve(K, V, known, known_values, rhs_free=None):
    """Minimize with rows ``known`` fixed: K_FF x_F = rhs_F - K_FC x_C."""
    n = len(V)
    K = K.tocsr()
    free = np.setdiff1d(np.arange(n), known)
    X = np.array(V, dtype=float)
    X[known] = known_values
    rhs = -(K[free][:, known] @ X[known])
    if rhs_free is not None:
        rhs = rhs + rhs_free
    X[free] = spla.splu(K[free][:, free].tocsc()).solve(rhs)
    return X


def my_edit(V, F, handles, targets, fixed):
    V = np.asarray(V, float)
    known = np.r_[np.asarray(handles), np.asarray(fixed)]
    Lw = cotan_laplacian(V, F)
    free = np.setdiff1d(np.arange(len(V)), known)
    # L_w x' = L_w x on the free rows (the mass cancels row by row)
    return _constrained_solve(-Lw, V, known, np.r_[np.asarray(targets, float), V[np.asarray(fixed)]],
                              rhs_free=(-Lw @ V)[free])


def my_rotation(E, Ep, w):
    S = np.einsum("k,ki,kj->ij", np.asarray(w, float), np.asarray(E, float), np.asarray(Ep, float))
    U, _, Vt = np.linalg.svd(S)
    R = Vt.T @ U.T
    if np.linalg.det(R) < 0:
        U = U.copy()
        U[:, 2] *= -1
        R = Vt.T @ U.T
    return R


def my_laplacian_editing(V, F, handles, targets, fixed):
    V = np.asarray(V, float)
    Lw = cotan_laplacian(V, F)
    m = mass_matrix(V, F).diagonal()                  # mixed Voronoi areas
    K = (Lw @ sp.diags(1.0 / m) @ Lw).tocsr()         # L^T M L with L = M^-1 L_w
    known = np.r_[np.asarray(handles), np.asarray(fixed)]
    free = np.setdiff1d(np.arange(len(V)), known)
    return _constrained_solve(K, V, known, np.r_[np.asarray(targets, float), V[np.asarray(fixed)]],
                              rhs_free=(K @ V)[free])


def my_arap(V, F, handles, targets, X0, iterations):
    V = np.asarray(V, float)
    n = len(V)
    W = cotan_laplacian(V, F).tocsr()
    handles = np.asarray(handles)
    free = np.setdiff1d(np.arange(n), handles)
    K = (-W).tocsr()
    solve = spla.splu(K[free][:, free].tocsc()).solve
    Kfh = K[free][:, handles]
    X = np.array(X0, dtype=float)
    X[handles] = targets
    rings = [(W.indices[W.indptr[i]:W.indptr[i + 1]], W.data[W.indptr[i]:W.indptr[i + 1]]) for i in range(n)]
    for _ in range(iterations):
        R = np.empty((n, 3, 3))
        for i, (js, ws) in enumerate(rings):          # local step: one best rotation per one-ring
            keep = js != i
            js, ws = js[keep], ws[keep]
            R[i] = my_rotation(V[i] - V[js], X[i] - X[js], ws) if js.size else np.eye(3)
        b = np.zeros((n, 3))
        for i, (js, ws) in enumerate(rings):          # global step right-hand side
            keep = js != i
            js, ws = js[keep], ws[keep]
            b[i] = np.einsum("k,kij,kj->i", 0.5 * ws, R[i][None] + R[js], V[i] - V[js])
        X = X.copy()
        X[free] = solve(b[free] - Kfh @ X[handles])
    return X
