r"""Normal estimation for point clouds (chapter 3).

Two steps (Hoppe et al. 1992):

1. **Direction** by local plane fitting: for every point take its ``k``
   nearest neighbours (or an ``r``-ball), and fit the least-squares plane by
   PCA: the plane passes through the centroid :math:`m` and its normal is
   the eigenvector of the scatter matrix :math:`S = \sum_i y_i y_i^T`,
   :math:`y_i = x_i - m`, with the **smallest** eigenvalue.
2. **Orientation** by propagation: the sign of a PCA normal is arbitrary.
   Walk a minimum spanning tree of the neighbourhood graph with edge cost
   :math:`1 - |n_i\cdot n_j|` (so the walk crosses nearly parallel normals
   first) and flip a neighbour whenever :math:`n_i\cdot n_j < 0`.

Works in any dimension ``d`` (``d = 2``: normals of a curve sampled by points).

References
----------
H. Hoppe, T. DeRose, T. Duchamp, J. McDonald, W. Stuetzle, "Surface
reconstruction from unorganized points", SIGGRAPH 1992.
M. Pauly, M. Gross, L. Kobbelt, "Efficient simplification of point-sampled
surfaces", IEEE Visualization 2002 (surface variation).
"""
from __future__ import annotations


import numpy as np
import scipy.sparse as sp
from scipy.sparse import csgraph

from ._validate import as_index, as_nonnegative_int, as_points, as_positive
from .accel import compiled as _compiled, in_chunks as _in_chunks, numba_available as _numba_available
from .pointsets import NeighborSearch

__all__ = ["fit_plane", "scatter_matrices", "pca_normals", "orient_normals", "orient_towards"]


def fit_plane(X):
    r"""Least-squares plane (hyperplane) through points by PCA (§3.1).

    Minimizes :math:`\sum_i ((x_i - c)^T n)^2` over :math:`c` and unit :math:`n`:
    the optimum has :math:`c = m` (the centroid) and :math:`n` the eigenvector of
    :math:`S = Y Y^T` for its smallest eigenvalue.

    Parameters
    ----------
    X : (n, d) array_like, n >= d

    Returns
    -------
    centroid : (d,) ndarray
    normal : (d,) ndarray, unit length (sign arbitrary: see :func:`orient_normals`)
    eigenvalues : (d,) ndarray, ascending; ``eigenvalues[0]`` is the sum of squared distances to the plane.

    Examples
    --------
    >>> c, n, lam = fit_plane([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]])
    >>> c, np.abs(n), lam.round(6)
    (array([0.5, 0.5, 0. ]), array([0., 0., 1.]), array([0., 1., 1.]))
    """
    X = as_points(X, name="X")
    if len(X) < X.shape[1]:
        raise ValueError(f"X: {len(X)} point(s) cannot determine a plane in {X.shape[1]}D; "
                         f"expected at least {X.shape[1]}")
    m = X.mean(axis=0)
    Y = X - m
    lam, vec = np.linalg.eigh(Y.T @ Y)
    return m, vec[:, 0], np.clip(lam, 0.0, None)


def _neighbourhoods(P, k, radius):
    """Neighbour indices of every point, computed in a spatially coherent order.

    Returns ``order`` (n,), ``idx`` (n, k) (or (n, max count), -1 padded) and ``counts`` (None for k-NN),
    where row r of ``idx`` is the neighbourhood of ``P[order[r]]`` and indexes ``P[order]``: points close
    in space are close in memory, so the gathers ``P[order][idx]`` stay in cache.  k-NN neighbourhoods
    come from :meth:`~geomlab.pointsets.NeighborSearch.self_knn` (its order and rows); balls from the
    kd-tree, in its leaf order.
    """
    if (k is None) == (radius is None):
        raise ValueError("k, radius: give exactly one of k (nearest neighbours) or radius (ball)")
    search = NeighborSearch(P)
    if k is not None:
        k = as_nonnegative_int(k, name="k", minimum=P.shape[1], maximum=len(P))
        order, idx = search.self_knn(k)
        return order, idx, None
    order = search.order
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    Q = P[order]
    radius = as_positive(radius, name="radius")
    balls = search.ball(Q, radius)
    counts = np.array([len(b) for b in balls])
    idx = np.full((len(P), counts.max()), -1, dtype=np.int64)
    for i, b in enumerate(balls):
        idx[i, :len(b)] = rank[b]
    return order, idx, counts


_THREADS_FROM = 20000        # points from which the PCA pass runs on all cores


def _check_counts(order, counts, d):
    if counts is not None and counts.min() < d:
        bad = int(np.argmin(counts[np.argsort(order)]))        # first such point in the input order
        raise ValueError(f"radius: the ball around point {bad} holds only {counts.min()} point(s); "
                         f"expected at least {d} (increase radius)")


def _scatter(P, k, radius, neighbourhoods=None):
    """``order``, centroids and scatter matrices in the spatial order of :func:`_neighbourhoods`."""
    order, idx, counts = _neighbourhoods(P, k, radius) if neighbourhoods is None else neighbourhoods
    _check_counts(order, counts, P.shape[1])
    Q = P[order]
    d = P.shape[1]
    if counts is None:
        Xn = Q[idx]                                        # (n, k, d)
        m = Xn.mean(axis=1)
        Y = Xn - m[:, None, :]
    else:
        mask = (idx >= 0)[:, :, None]
        Xn = np.where(mask, Q[np.maximum(idx, 0)], 0.0)
        m = Xn.sum(axis=1) / counts[:, None]
        Y = np.where(mask, Xn - m[:, None, :], 0.0)
    Yc = [np.ascontiguousarray(Y[:, :, i]) for i in range(d)]        # (n, k) per coordinate
    S = np.empty((len(P), d, d))
    for i in range(d):                                  # the d (d + 1) / 2 distinct entries (einsum is 10x slower)
        for j in range(i, d):
            S[:, i, j] = S[:, j, i] = np.einsum("nk,nk->n", Yc[i], Yc[j])
    return order, m, S


def _pca_kernel(Q, idx, counts, N, var):
    r"""Centroid, scatter matrix and its smallest eigenpair for every neighbourhood, in 3D (numba).

    Row ``r`` of ``idx`` (the first ``counts[r]`` entries) indexes ``Q``; ``N[r]`` gets the unit
    eigenvector of the smallest eigenvalue of :math:`S = \sum (x - m)(x - m)^T` and ``var[r]`` the
    surface variation.  The 3x3 symmetric eigenproblem by cyclic Jacobi rotations on scalars
    (Numerical Recipes' update: :math:`a_{pp} \leftarrow a_{pp} - t a_{pq}`, ...; quadratic
    convergence, stopped when the off-diagonal part is below ``1e-18`` of the diagonal): the
    eigenpairs of LAPACK's ``eigh`` to rounding.
    """
    for r in range(idx.shape[0]):
        n = counts[r]
        mx = my = mz = 0.0
        for k in range(n):
            j = idx[r, k]
            mx += Q[j, 0]
            my += Q[j, 1]
            mz += Q[j, 2]
        mx, my, mz = mx / n, my / n, mz / n
        a00 = a01 = a02 = a11 = a12 = a22 = 0.0
        for k in range(n):
            j = idx[r, k]
            x, y, z = Q[j, 0] - mx, Q[j, 1] - my, Q[j, 2] - mz
            a00 += x * x
            a01 += x * y
            a02 += x * z
            a11 += y * y
            a12 += y * z
            a22 += z * z
        v00, v01, v02, v10, v11, v12, v20, v21, v22 = 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0
        for _ in range(32):
            if a01 * a01 + a02 * a02 + a12 * a12 <= 1e-36 * (a00 * a00 + a11 * a11 + a22 * a22):
                break
            if a01 != 0.0:                    # rotation in the (0, 1) plane
                theta = (a11 - a00) / (2.0 * a01)
                t = 0.5 / theta if abs(theta) > 1e150 else 1.0 / (abs(theta) + np.sqrt(theta * theta + 1.0))
                if theta < 0 and abs(theta) <= 1e150:
                    t = -t
                c = 1.0 / np.sqrt(t * t + 1.0)
                s = t * c
                a00, a11 = a00 - t * a01, a11 + t * a01
                a01 = 0.0
                a02, a12 = c * a02 - s * a12, s * a02 + c * a12
                v00, v01 = c * v00 - s * v01, s * v00 + c * v01
                v10, v11 = c * v10 - s * v11, s * v10 + c * v11
                v20, v21 = c * v20 - s * v21, s * v20 + c * v21
            if a02 != 0.0:                    # rotation in the (0, 2) plane
                theta = (a22 - a00) / (2.0 * a02)
                t = 0.5 / theta if abs(theta) > 1e150 else 1.0 / (abs(theta) + np.sqrt(theta * theta + 1.0))
                if theta < 0 and abs(theta) <= 1e150:
                    t = -t
                c = 1.0 / np.sqrt(t * t + 1.0)
                s = t * c
                a00, a22 = a00 - t * a02, a22 + t * a02
                a02 = 0.0
                a01, a12 = c * a01 - s * a12, s * a01 + c * a12
                v00, v02 = c * v00 - s * v02, s * v00 + c * v02
                v10, v12 = c * v10 - s * v12, s * v10 + c * v12
                v20, v22 = c * v20 - s * v22, s * v20 + c * v22
            if a12 != 0.0:                    # rotation in the (1, 2) plane
                theta = (a22 - a11) / (2.0 * a12)
                t = 0.5 / theta if abs(theta) > 1e150 else 1.0 / (abs(theta) + np.sqrt(theta * theta + 1.0))
                if theta < 0 and abs(theta) <= 1e150:
                    t = -t
                c = 1.0 / np.sqrt(t * t + 1.0)
                s = t * c
                a11, a22 = a11 - t * a12, a22 + t * a12
                a12 = 0.0
                a01, a02 = c * a01 - s * a02, s * a01 + c * a02
                v01, v02 = c * v01 - s * v02, s * v01 + c * v02
                v11, v12 = c * v11 - s * v12, s * v11 + c * v12
                v21, v22 = c * v21 - s * v22, s * v21 + c * v22
        lam, x, y, z = a00, v00, v10, v20
        if a11 < lam:
            lam, x, y, z = a11, v01, v11, v21
        if a22 < lam:
            lam, x, y, z = a22, v02, v12, v22
        nrm = np.sqrt(x * x + y * y + z * z)
        N[r, 0], N[r, 1], N[r, 2] = x / nrm, y / nrm, z / nrm
        tot = max(a00, 0.0) + max(a11, 0.0) + max(a22, 0.0)
        var[r] = max(lam, 0.0) / tot if tot > 0 else 0.0


def scatter_matrices(P, *, k: int | None = None, radius: float | None = None):
    r"""Centroid and scatter matrix of every point's neighbourhood (vectorized).

    Parameters
    ----------
    P : (n, d) array_like
    k : int, optional
        Number of nearest neighbours (the point itself included), ``d <= k <= n``.
    radius : float, optional
        Ball radius instead of ``k``; every ball must hold at least ``d`` points.

    Returns
    -------
    centroids : (n, d) ndarray
    S : (n, d, d) ndarray
        :math:`S_i = \sum_{j\in N(i)} (x_j - m_i)(x_j - m_i)^T`.
    """
    P = as_points(P, name="P")
    order, m, S = _scatter(P, k, radius)
    m_out, S_out = np.empty_like(m), np.empty_like(S)
    m_out[order], S_out[order] = m, S
    return m_out, S_out


def pca_normals(P, *, k: int | None = 12, radius: float | None = None):
    r"""Unoriented normal of every point by local PCA (§3.1).

    Parameters
    ----------
    P : (n, d) array_like
    k, radius
        Neighbourhood: ``k`` nearest neighbours (default 12) or an ``r``-ball
        (pass ``k=None, radius=r``).

    Returns
    -------
    N : (n, d) ndarray
        Unit normals (eigenvector of the smallest eigenvalue); signs are arbitrary.
    variation : (n,) ndarray
        Surface variation :math:`\lambda_0 / \sum_j \lambda_j \in [0, 1/d]`:
        0 on a plane, :math:`1/d` for isotropic noise (Pauly et al. 2002).

    Notes
    -----
    k-NN neighbourhoods from :meth:`~geomlab.pointsets.NeighborSearch.self_knn` (in 3D with
    numba a compiled grid search whose neighbour sets are exactly the kd-tree's); with numba in 3D
    the scatter matrices and their 3x3 eigenproblems are one compiled pass, run on all cores.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> P = np.c_[rng.random((100, 2)), np.zeros(100)]
    >>> N, var = pca_normals(P, k=8)
    >>> bool(np.allclose(np.abs(N[:, 2]), 1.0)), float(var.max()) < 1e-12
    (True, True)
    """
    if radius is not None:
        k = None
    P = as_points(P, name="P")
    nb = _neighbourhoods(P, k, radius)                     # in a spatial order
    N, variation = np.empty((len(P), P.shape[1])), np.empty(len(P))
    order, idx, counts = nb
    if P.shape[1] == 3 and _numba_available():             # one compiled pass: scatter and its eigenpair
        _check_counts(order, counts, 3)
        Nr, vr = np.empty((len(P), 3)), np.empty(len(P))
        cnt = np.full(len(P), idx.shape[1], dtype=np.int64) if counts is None else counts.astype(np.int64)
        Q, idx, kernel = P[order], np.ascontiguousarray(idx, dtype=np.int64), _compiled(_pca_kernel)
        _in_chunks(lambda r0, r1: kernel(Q, idx[r0:r1], cnt[r0:r1], Nr[r0:r1], vr[r0:r1]), len(P),
                   min_size=_THREADS_FROM)
        N[order], variation[order] = Nr, vr
        return N, variation
    _, _, S = _scatter(P, k, radius, nb)
    lam, vec = np.linalg.eigh(S)                           # batched, ascending
    lam = np.clip(lam, 0.0, None)
    tot = lam.sum(axis=1)
    N[order] = vec[:, :, 0]
    variation[order] = np.divide(lam[:, 0], tot, out=np.zeros_like(tot), where=tot > 0)
    return N, variation


def orient_normals(P, N, *, k: int = 10, root: int | None = None, root_direction=None):
    r"""Consistently orient normals by propagation along a minimum spanning tree (§3, Hoppe 1992).

    Parameters
    ----------
    P : (n, d) array_like
    N : (n, d) array_like
        Unoriented unit normals.
    k : int
        Neighbours in the graph (symmetrized k-NN graph).
    root : int, optional
        Where the propagation starts (default: the point with the largest last
        coordinate, whose normal is turned to point along ``+e_d``, i.e. outward
        for a closed surface).
    root_direction : (d,) array_like, optional
        Direction the root's normal should agree with (default ``+e_d``).

    Returns
    -------
    N_oriented : (n, d) ndarray
        A copy of ``N`` with some normals flipped; each connected component of
        the k-NN graph is propagated from its own highest point.

    Notes
    -----
    Edge costs :math:`1 - |n_i\cdot n_j| + \varepsilon` make the tree prefer
    nearly parallel neighbours, so sharp regions are crossed last; along each
    tree edge the child is flipped if :math:`n_{parent}\cdot n_{child} < 0`.
    """
    P = as_points(P, name="P")
    N = as_points(N, name="N", dim=P.shape[1])
    if len(N) != len(P):
        raise ValueError(f"N: has {len(N)} rows; expected one normal per point ({len(P)})")
    k = as_nonnegative_int(k, name="k", minimum=1, maximum=max(1, len(P) - 1))
    d = P.shape[1]
    up = np.eye(d)[-1] if root_direction is None else as_points(np.atleast_2d(root_direction),
                                                              name="root_direction", dim=d)[0]
    n = len(P)
    if n == 1:
        return N * np.sign(N[0] @ up or 1.0)
    _, idx = NeighborSearch(P).knn(P, k + 1)
    rows = np.repeat(np.arange(n), k)
    cols = idx[:, 1:].ravel()
    w = 1.0 - np.abs(np.einsum("ij,ij->i", N[rows], N[cols])) + 1e-9
    G = sp.coo_matrix((w, (rows, cols)), shape=(n, n)).tocsr()
    G = G.maximum(G.T)
    T = csgraph.minimum_spanning_tree(G)
    T = T + T.T
    n_comp, labels = csgraph.connected_components(T, directed=False)
    out = N.copy()
    roots = []
    for c in range(n_comp):
        members = np.flatnonzero(labels == c)
        roots.append(members[np.argmax(P[members, -1])])
    if root is not None:
        r = as_index(root, n, name="root")
        roots[labels[r]] = r
    sign = np.ones(n)
    for r in roots:
        order, pred = csgraph.breadth_first_order(T, r, directed=False, return_predecessors=True)
        child, parent = order[1:], pred[order[1:]]
        agree = np.where(np.einsum("ij,ij->i", N[parent], N[child]) < 0, -1.0, 1.0)
        s, pa, ag = sign.tolist(), parent.tolist(), agree.tolist()
        s[r] = -1.0 if N[r] @ up < 0 else 1.0
        for v, p, a in zip(child.tolist(), pa, ag):          # BFS order: parents before children
            s[v] = s[p] * a
        sign = np.asarray(s)
    return out * sign[:, None]


def orient_towards(P, N, viewpoint):
    """Flip normals to face a viewpoint (e.g. the scanner position): ``n · (viewpoint - p) >= 0``."""
    P = as_points(P, name="P")
    N = as_points(N, name="N", dim=P.shape[1])
    v = as_points(np.atleast_2d(viewpoint), name="viewpoint", dim=P.shape[1])[0]
    s = np.einsum("ij,ij->i", N, v - P)
    return np.where((s < 0)[:, None], -N, N)
