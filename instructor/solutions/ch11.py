"""Reference solutions of chapter 11's exercises (instructors only; not shipped to students).

Each ``my_…`` function has the name of the notebook's stub.  The solutions use
numpy and scipy (and the chapter 9 operator ``geomlab.laplacian.cotan_laplacian``,
which the statements allow), never the geomlab parametrization they
re-implement.  The LSCM solution assembles the per-triangle Cauchy–Riemann
residual (Lévy et al.'s form), not the ``E_D - A`` matrix geomlab uses, so the
two agree only because the minimizer is unique.
"""
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from geomlab.laplacian import cotan_laplacian


def _signed_areas(F, UV):
    F, UV = np.asarray(F), np.asarray(UV, float)
    a = UV[F[:, 1]] - UV[F[:, 0]]
    b = UV[F[:, 2]] - UV[F[:, 0]]
    return 0.5 * (a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])


def my_count_flips(F, UV):
    return int(np.count_nonzero(_signed_areas(F, UV) <= 0))


def _jacobian(p, uv):
    """2x2 Jacobian of the affine map of one triangle, in an orthonormal frame of its plane."""
    e1, e2 = p[1] - p[0], p[2] - p[0]
    t = e1 / np.linalg.norm(e1)
    n = np.cross(e1, e2)
    n /= np.linalg.norm(n)
    b = np.cross(n, t)
    E = np.array([[e1 @ t, e2 @ t], [e1 @ b, e2 @ b]])          # columns: the edges in the frame
    D = np.column_stack([uv[1] - uv[0], uv[2] - uv[0]])
    return D @ np.linalg.inv(E)


def my_singular_values(p, uv):
    p, uv = np.asarray(p, float), np.asarray(uv, float)
    return np.linalg.svd(_jacobian(p, uv), compute_uv=False)


def my_conformal_distortion(V, F, UV):
    V, F, UV = np.asarray(V, float), np.asarray(F), np.asarray(UV, float)
    out = np.empty(len(F))
    for k, f in enumerate(F):
        s1, s2 = np.linalg.svd(_jacobian(V[f], UV[f]), compute_uv=False)
        out[k] = s1 / s2 if s2 > 0 else np.inf
    return out


def _dirichlet_solve(W, loop, loop_uv):
    """Interior rows of W u = 0 with the boundary values substituted."""
    n = W.shape[0]
    interior = np.setdiff1d(np.arange(n), loop)
    W = W.tocsr()
    UV = np.zeros((n, 2))
    UV[loop] = loop_uv
    A = W[interior][:, interior].tocsc()
    UV[interior] = spla.splu(A).solve(-(W[interior][:, loop] @ np.asarray(loop_uv, float)))
    return UV


def my_tutte(V, F, loop, loop_uv):
    F = np.asarray(F)
    n = len(V)
    i, j = F.ravel(), F[:, [1, 2, 0]].ravel()
    A = sp.coo_matrix((np.ones(2 * i.size), (np.r_[i, j], np.r_[j, i])), shape=(n, n)).tocsr()
    A.data[:] = 1.0
    W = A - sp.diags(np.asarray(A.sum(axis=1)).ravel())
    return _dirichlet_solve(W, np.asarray(loop), loop_uv)


def my_tutte_embedding(V, F, loop):
    V, loop = np.asarray(V, float), np.asarray(loop)
    seg = np.linalg.norm(V[np.roll(loop, -1)] - V[loop], axis=1)   # loop[k] -> loop[k+1], closing edge last
    t = np.r_[0.0, np.cumsum(seg)[:-1]] / seg.sum()
    B = np.column_stack([np.cos(2 * np.pi * t), np.sin(2 * np.pi * t)])
    return _dirichlet_solve(cotan_laplacian(V, F), loop, B)


def my_lscm(V, F, pinned, pinned_uv):
    V, F = np.asarray(V, float), np.asarray(F)
    n, m = len(V), len(F)
    P = V[F]                                                      # (m, 3, 3)
    C = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])            # 2A n
    dbl = np.linalg.norm(C, axis=1)
    N = C / dbl[:, None]
    G = np.cross(N[:, None, :], np.roll(P, -2, axis=1) - np.roll(P, -1, axis=1)) / dbl[:, None, None]  # grad B_k
    NG = np.cross(N[:, None, :], G)                               # n x grad B_k
    w = np.sqrt(0.5 * dbl)                                        # sqrt(A_t)
    # residual rows r_t = sqrt(A_t) (sum_k u_k (n x g_k) - v_k g_k), three components per face
    rows = (3 * np.arange(m)[:, None, None] + np.arange(3)[None, None, :]) + np.zeros((1, 3, 1), int)  # (m, k, c)
    cols = np.broadcast_to(F[:, :, None], (m, 3, 3))
    R = sp.coo_matrix((np.r_[(w[:, None, None] * NG).ravel(), -(w[:, None, None] * G).ravel()],
                       (np.r_[rows.ravel(), rows.ravel()], np.r_[cols.ravel(), cols.ravel() + n])),
                      shape=(3 * m, 2 * n)).tocsc()
    pinned = np.asarray(pinned)
    fixed = np.r_[pinned, pinned + n]
    xp = np.r_[np.asarray(pinned_uv, float)[:, 0], np.asarray(pinned_uv, float)[:, 1]]
    free = np.setdiff1d(np.arange(2 * n), fixed)
    Rf, Rp = R[:, free], R[:, fixed]
    x = np.zeros(2 * n)
    x[fixed] = xp
    x[free] = spla.splu((Rf.T @ Rf).tocsc()).solve(-(Rf.T @ (Rp @ xp)))
    return np.column_stack([x[:n], x[n:]])
