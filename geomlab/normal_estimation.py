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

import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import scipy.sparse as sp
from scipy.sparse import csgraph

from ._validate import as_index, as_nonnegative_int, as_points, as_positive
from .accel import compiled as _compiled, numba_available as _numba_available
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
    in space are close in memory, so the gathers ``P[order][idx]`` stay in cache.  The order is the
    kd-tree's leaf order, or for k-NN in 3D with numba the cell order of :func:`_grid_neighbourhoods`
    (the same neighbour sets, each row sorted by distance).
    """
    if (k is None) == (radius is None):
        raise ValueError("k, radius: give exactly one of k (nearest neighbours) or radius (ball)")
    if k is not None:
        k = as_nonnegative_int(k, name="k", minimum=P.shape[1], maximum=len(P))
        if P.shape[1] == 3 and _numba_available():
            nb = _grid_neighbourhoods(P, k)
            if nb is not None:
                return nb
    search = NeighborSearch(P)
    order = search.order
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    Q = P[order]
    if k is not None:
        return order, rank[search.knn(Q, k)[1]], None
    radius = as_positive(radius, name="radius")
    balls = search.ball(Q, radius)
    counts = np.array([len(b) for b in balls])
    idx = np.full((len(P), counts.max()), -1, dtype=np.int64)
    for i, b in enumerate(balls):
        idx[i, :len(b)] = rank[b]
    return order, idx, counts


# --- k nearest neighbours on a uniform grid (compiled; numba only) --------------------------------
# The k-NN of every point of a 3D cloud by a bucket grid: about 4 points per non-empty cell, cells
# searched ring by ring around the query's cell, a cell skipped when its box is farther than the
# current (k+1)-th candidate, stopped when the (k+1)-th candidate is nearer than everything outside
# the searched block.  The (k+1)-th neighbour is kept to certify the answer: when it is as near as the
# k-th (up to a relative 1e-10 of the squared distance, far above rounding), the k-NN set is not
# unique, and that row is redone by the kd-tree of NeighborSearch, so every neighbour set is exactly
# the kd-tree's (same for rows whose search visits too many cells: far outliers).

_GRID_OCCUPANCY = 4          # target points per non-empty cell
_GRID_TIE = 1e-10            # relative gap between the k-th and (k+1)-th squared distances
_GRID_MAX_CELLS = 4096       # cells one query may visit before it is left to the kd-tree
_GRID_THREADS_FROM = 20000   # points from which the search and the PCA run on all cores


def _grid_bin(P, lo, h, dims, key, counts):
    """Row-major cell of every point, ``key`` (n,), and the number of points per cell, ``counts``."""
    nx, ny, nz = dims[0], dims[1], dims[2]
    for i in range(P.shape[0]):
        ix = min(int((P[i, 0] - lo[0]) / h), nx - 1)
        iy = min(int((P[i, 1] - lo[1]) / h), ny - 1)
        iz = min(int((P[i, 2] - lo[2]) / h), nz - 1)
        c = (ix * ny + iy) * nz + iz
        key[i] = c
        counts[c] += 1


def _grid_sort(key, start, order):
    """Counting sort of the points by cell (stable): ``order`` lists cell 0's points, then cell 1's, ..."""
    fill = start[:-1].copy()
    for i in range(key.shape[0]):
        order[fill[key[i]]] = i
        fill[key[i]] += 1


def _grid_knn(Q, lo, h, dims, start, r0, r1, k, tie, max_cells, slack, idx, flag):
    """k-NN (sorted by distance) of the points ``Q[r0:r1]`` among all of ``Q`` (sorted by cell).

    ``idx[r]`` gets the indices into ``Q``; ``flag[r]`` is set when the set is not certified (a near
    tie between the k-th and the (k+1)-th neighbour, or more than ``max_cells`` cells searched).
    Distances to cell boxes are lowered by ``slack`` (a bound on the rounding of the binning).
    """
    nx, ny, nz = dims[0], dims[1], dims[2]
    bd = np.empty(k + 1)                          # the k + 1 nearest so far, ascending
    bi = np.empty(k + 1, dtype=np.int64)
    for r in range(r0, r1):
        qx, qy, qz = Q[r, 0], Q[r, 1], Q[r, 2]
        cx = min(int((qx - lo[0]) / h), nx - 1)
        cy = min(int((qy - lo[1]) / h), ny - 1)
        cz = min(int((qz - lo[2]) / h), nz - 1)
        for j in range(k + 1):
            bd[j] = np.inf
            bi[j] = -1
        visited = 0
        m = 0                                     # ring: cells at Chebyshev distance m from (cx, cy, cz)
        while True:
            for ix in range(max(cx - m, 0), min(cx + m, nx - 1) + 1):
                bx = qx - (lo[0] + (ix + 1) * h) if ix < cx else (lo[0] + ix * h - qx if ix > cx else 0.0)
                bx = max(bx - slack, 0.0)
                on_x = ix == cx - m or ix == cx + m
                for iy in range(max(cy - m, 0), min(cy + m, ny - 1) + 1):
                    by = qy - (lo[1] + (iy + 1) * h) if iy < cy else (lo[1] + iy * h - qy if iy > cy else 0.0)
                    by = max(by - slack, 0.0)
                    bxy = bx * bx + by * by
                    if bxy * (1.0 - 1e-9) > bd[k]:
                        continue
                    step = 1 if (on_x or iy == cy - m or iy == cy + m) else max(2 * m, 1)
                    for iz in range(cz - m, cz + m + 1, step):
                        if iz < 0 or iz >= nz:
                            continue
                        bz = qz - (lo[2] + (iz + 1) * h) if iz < cz else (lo[2] + iz * h - qz if iz > cz else 0.0)
                        bz = max(bz - slack, 0.0)
                        if (bxy + bz * bz) * (1.0 - 1e-9) > bd[k]:
                            continue
                        visited += 1
                        c = (ix * ny + iy) * nz + iz
                        for p in range(start[c], start[c + 1]):
                            dx, dy, dz = Q[p, 0] - qx, Q[p, 1] - qy, Q[p, 2] - qz
                            d2 = dx * dx + dy * dy + dz * dz
                            if d2 < bd[k]:                # insert, keeping bd ascending
                                j = k
                                while j > 0 and bd[j - 1] > d2:
                                    bd[j] = bd[j - 1]
                                    bi[j] = bi[j - 1]
                                    j -= 1
                                bd[j] = d2
                                bi[j] = p
            # distance from q to the outside of the searched (2m + 1)^3 block (inf: it covers the grid)
            out = np.inf
            if cx - m > 0:
                out = min(out, qx - (lo[0] + (cx - m) * h))
            if cx + m < nx - 1:
                out = min(out, lo[0] + (cx + m + 1) * h - qx)
            if cy - m > 0:
                out = min(out, qy - (lo[1] + (cy - m) * h))
            if cy + m < ny - 1:
                out = min(out, lo[1] + (cy + m + 1) * h - qy)
            if cz - m > 0:
                out = min(out, qz - (lo[2] + (cz - m) * h))
            if cz + m < nz - 1:
                out = min(out, lo[2] + (cz + m + 1) * h - qz)
            if out == np.inf:
                break
            out = max(out - slack, 0.0)
            if bd[k] <= out * out * (1.0 - 1e-9) or visited > max_cells:
                break
            m += 1
        for j in range(k):
            idx[r, j] = bi[j]
        flag[r] = visited > max_cells or (bd[k] < np.inf and bd[k] - bd[k - 1] <= tie * bd[k])


def _in_chunks(kernel, n):
    """Run ``kernel(r0, r1)`` over ``range(n)`` split in one chunk per core (the kernels release the GIL)."""
    workers = min(len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1, 8)
    if n < _GRID_THREADS_FROM or workers < 2:
        kernel(0, n)
        return
    cuts = np.linspace(0, n, workers + 1).astype(np.int64)
    with ThreadPoolExecutor(max_workers=workers) as pool:
        for f in [pool.submit(kernel, int(a), int(b)) for a, b in zip(cuts[:-1], cuts[1:])]:
            f.result()


def _grid_neighbourhoods(P, k):
    """``(order, idx, None)`` as :func:`_neighbourhoods` for k-NN in 3D, by the compiled grid search.

    Returns None when the cloud is too uneven for a uniform grid (too many points per cell).
    """
    n = len(P)
    lo = P.min(axis=0)
    ext = P.max(axis=0) - lo
    if not np.isfinite(ext).all() or ext.max() == 0.0:
        return None
    e = np.maximum(ext, ext.max() * 1e-3)
    h = float((np.prod(e) / n * k) ** (1.0 / 3.0))
    key = np.empty(n, dtype=np.int64)
    for attempt in range(2):                       # the second pass adapts h to the occupancy
        for _ in range(64):                        # at most 4 n + 64 cells
            dims = np.floor(ext / h).astype(np.int64) + 1
            if float(np.prod(dims.astype(np.float64))) <= 4 * n + 64:
                break
            h *= 1.25
        else:
            return None
        counts = np.zeros(int(np.prod(dims)), dtype=np.int64)
        _compiled(_grid_bin)(P, lo, h, dims, key, counts)
        if attempt == 0:
            occupancy = n / np.count_nonzero(counts)          # a surface: occupancy ~ h^2
            h *= float(np.sqrt(_GRID_OCCUPANCY / occupancy))
    if float(counts @ counts) > 64.0 * k * n:      # points scanned per cell visit, on average: too uneven
        return None
    slack = 1e-12 * float(np.abs(lo).max() + ext.max())
    start = np.zeros(len(counts) + 1, dtype=np.int64)
    np.cumsum(counts, out=start[1:])
    order = np.empty(n, dtype=np.int64)
    _compiled(_grid_sort)(key, start, order)
    Q = P[order]
    idx = np.empty((n, k), dtype=np.int64)
    flag = np.zeros(n, dtype=np.bool_)
    knn = _compiled(_grid_knn)
    _in_chunks(lambda r0, r1: knn(Q, lo, h, dims, start, r0, r1, k, _GRID_TIE, _GRID_MAX_CELLS, slack, idx, flag), n)
    redo = np.flatnonzero(flag)
    if len(redo):                                  # not certified: the kd-tree's answer for those rows
        rank = np.empty_like(order)
        rank[order] = np.arange(n)
        idx[redo] = rank[NeighborSearch(P).knn(Q[redo], k)[1]]
    return order, idx, None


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
    With numba, 3D k-NN neighbourhoods come from a compiled bucket-grid search that hands every
    row whose k-NN set is not unique (a tie with the (k+1)-th point) to the kd-tree, so the
    neighbourhoods are exactly those of :class:`~geomlab.pointsets.NeighborSearch`; the scatter
    matrices and their 3x3 eigenproblems are one compiled pass; both run on all cores.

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
        _in_chunks(lambda r0, r1: kernel(Q, idx[r0:r1], cnt[r0:r1], Nr[r0:r1], vr[r0:r1]), len(P))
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
