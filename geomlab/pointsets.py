"""Point sets and spatial queries: neighbours, distances to implicit and mesh surfaces (§1.1).

A point cloud is an unordered set of points :math:`P = \\{p_i\\} \\subset \\mathbb R^d`;
every algorithm on it needs fast *neighbourhood* queries, answered by a
spatial partitioning structure (here a KD-tree, :class:`scipy.spatial.cKDTree`, and
for the k nearest neighbours of a 3D cloud's own points, with numba, a uniform grid
whose answers are certified to be the tree's: :class:`NeighborSearch`):

* k nearest neighbours :math:`N_k(q)`: the ``k`` points closest to ``q``;
* ball (radius) neighbours :math:`N_r(q) = \\{p_i : \\|p_i - q\\| \\le r\\}`.

The other typical queries of §1.1 are *inside/outside* (for implicit
shapes: :func:`geomlab.implicit.classify`) and the *distance to a surface*,
here for implicit surfaces (:func:`distance_to_implicit`) and for triangle
meshes (:func:`distance_to_mesh`, exact).

References
----------
.. [1] Bentley, "Multidimensional binary search trees used for associative
   searching", CACM 18(9), 1975.
.. [2] Ericson, *Real-Time Collision Detection*, Morgan Kaufmann 2005, §5.1.5
   (closest point on a triangle), §7.1 (uniform grids).
.. [3] Taubin, "Estimation of planar curves, surfaces and nonplanar space curves
   defined by implicit equations", IEEE PAMI 13(11), 1991 (first-order distance).
"""
from __future__ import annotations

from functools import cached_property

import numpy as np

from ._validate import as_choice, as_nonnegative_int, as_points, as_positive, check_mesh
from .accel import compiled as _compiled, in_chunks as _in_chunks, numba_available as _numba_available

__all__ = ["NeighborSearch", "knn", "ball", "distance_to_implicit", "project_to_implicit",
           "closest_point_triangles", "distance_to_mesh", "MeshDistance"]


class NeighborSearch:
    """k nearest and ball neighbours in a point set, set up once, queried many times (§1.1).

    A KD-tree (:class:`scipy.spatial.cKDTree`, built on first use) answers every query; in 3D with
    numba, the k nearest neighbours of the points themselves (:meth:`self_knn`, and :meth:`knn`
    when ``Q`` is ``P``) come from a compiled uniform-grid search that certifies each answer and
    leaves every row it cannot certify to the tree, so the answers are the tree's (see Notes).

    Parameters
    ----------
    P : (n, d) array_like
        The point set.

    Attributes
    ----------
    P : (n, d) float64
    tree : scipy.spatial.cKDTree
        Built on first use.

    Notes
    -----
    The grid search (bucket grid, Ericson 2005 §7.1): cells of about 4 points (the size adapted to
    the occupancy of a first binning, so it suits surfaces as well as volumes), the points sorted by
    cell, and every point's cells searched ring by ring (Chebyshev distance 0, 1, ...) with the
    cells farther than the current (k+1)-th candidate skipped, until that candidate is nearer than
    everything outside the searched block.  The (k+1)-th neighbour certifies the set: when it is as
    near as the k-th (relative gap ``<= 1e-10`` of the squared distances, far above rounding) the
    k-NN set is not unique and the row is answered by the tree; so are rows that visit more than
    4096 cells (far outliers), and whole clouds too uneven for one grid.  The neighbour sets are
    then exactly the tree's.  :meth:`knn` (from 5000 points) also leaves to the tree the rows with
    two (nearly) equidistant neighbours, so its rows equal the tree's in order too (ties are ordered
    by the tree); the grid and the PCA pass of :func:`geomlab.normal_estimation.pca_normals` release the
    GIL and run on all cores.

    Examples
    --------
    >>> S = NeighborSearch([[0.0, 0.0], [1.0, 0.0], [3.0, 0.0]])
    >>> d, i = S.knn([[0.9, 0.0]], k=2)
    >>> i.tolist(), np.round(d, 6).tolist()
    ([[1, 0]], [[0.1, 0.9]])
    >>> [a.tolist() for a in S.ball([[0.0, 0.0]], r=1.5)]
    [[0, 1]]
    """

    def __init__(self, P):
        self.P = as_points(P, name="P")

    @cached_property
    def tree(self):
        """The KD-tree over ``P`` (:class:`scipy.spatial.cKDTree`), built on first use."""
        from scipy.spatial import cKDTree
        return cKDTree(self.P)

    @cached_property
    def order(self) -> np.ndarray:
        """A spatially coherent ordering of ``P``: the kd-tree's leaf order, (n,) int64.

        Points close in space are close in ``P[order]``, so queries and gathers made in this
        order hit the cache (and the tree) far more often than in a random order.
        """
        return np.asarray(self.tree.indices, dtype=np.int64)

    def __len__(self):
        return self.P.shape[0]

    def _queries(self, Q):
        return as_points(Q, name="Q", dim=self.P.shape[1], allow_empty=True)

    def _tree_knn(self, Q, k):
        d, i = self.tree.query(Q, k=k, workers=-1)
        return (np.asarray(d, dtype=np.float64).reshape(len(Q), k),
                np.asarray(i, dtype=np.int64).reshape(len(Q), k))

    def knn(self, Q, k: int = 1):
        """The ``k`` nearest points of ``P`` to every query.

        Parameters
        ----------
        Q : (q, d) array_like
        k : int, 1 <= k <= n

        Returns
        -------
        dist : (q, k) float64
            Euclidean distances, ascending along each row.
        idx : (q, k) int64
            Indices into ``P``.
        """
        Q = self._queries(Q)
        k = as_nonnegative_int(k, name="k", minimum=1, maximum=len(self))
        if not (Q.shape == self.P.shape and np.array_equal(Q, self.P)):
            return self._tree_knn(Q, k)
        # queries of the point set itself: by the grid in 3D (rows with ties left to the tree), else
        # by the tree in its spatial order (each query is answered independently, so the result is
        # the same; several times faster on large unordered clouds)
        grid = _grid_self_knn(self.P, k, strict=True) if len(self) >= _GRID_KNN_FROM else None
        if grid is None:
            order = self.order
            d, i = self._tree_knn(Q[order], k)
        else:
            order, i, d2, flag = grid
            d = np.sqrt(d2)
            i = order[i]
            redo = np.flatnonzero(flag)
            if len(redo):
                d[redo], i[redo] = self._tree_knn(self.P[order[redo]], k)
        d[order], i[order] = d.copy(), i.copy()
        return d, i

    def self_knn(self, k: int):
        """The ``k`` nearest neighbours of every point of ``P``, rows in a spatially coherent order.

        Parameters
        ----------
        k : int, 1 <= k <= n

        Returns
        -------
        order : (n,) int64
            A permutation of the points: points close in space are close in ``P[order]``.
        idx : (n, k) int64
            Row ``r`` is the neighbourhood of ``P[order[r]]`` (the point itself included), as
            indices into ``P[order]``, ascending by distance.  The sets are those of
            :meth:`knn` on ``P`` (equidistant neighbours may come in another order).

        Notes
        -----
        Made for passes over all neighbourhoods (e.g. PCA normals): the gathers ``P[order][idx]``
        stay in cache.  ``order`` is the grid's cell order (3D with numba; see the class Notes) or
        :attr:`order`.

        Examples
        --------
        >>> P = np.array([[0.0, 0, 0], [5, 0, 0], [1, 0, 0], [6, 0, 0]])
        >>> order, idx = NeighborSearch(P).self_knn(2)
        >>> sorted(map(sorted, order[idx].tolist()))
        [[0, 2], [0, 2], [1, 3], [1, 3]]
        """
        k = as_nonnegative_int(k, name="k", minimum=1, maximum=len(self))
        grid = _grid_self_knn(self.P, k, strict=False)
        if grid is not None:
            order, idx, _, flag = grid
            redo = np.flatnonzero(flag)
            if not len(redo):
                return order, idx
        else:
            order, redo = self.order, None
        rank = np.empty_like(order)
        rank[order] = np.arange(len(order))
        if redo is None:
            return order, rank[self._tree_knn(self.P[order], k)[1]]
        idx[redo] = rank[self._tree_knn(self.P[order[redo]], k)[1]]
        return order, idx

    def nearest(self, Q):
        """Nearest point: ``(dist (q,), idx (q,))``."""
        d, i = self.knn(Q, 1)
        return d[:, 0], i[:, 0]

    def ball(self, Q, r: float):
        """All points within distance ``r`` (inclusive) of every query.

        Parameters
        ----------
        Q : (q, d) array_like
        r : float, >= 0

        Returns
        -------
        list of q int64 arrays
            Indices into ``P``, sorted by distance (ties by index).
        """
        Q = self._queries(Q)
        r = as_positive(r, name="r", allow_zero=True)
        out = []
        for q, ids in zip(Q, self.tree.query_ball_point(Q, r)):
            ids = np.asarray(ids, dtype=np.int64)
            d = np.linalg.norm(self.P[ids] - q, axis=1)
            keep = d <= r                          # the tree uses r (1 + eps); be exact
            ids, d = ids[keep], d[keep]
            out.append(ids[np.lexsort((ids, d))])
        return out

    def ball_counts(self, Q, r: float):
        """Number of points within distance ``r`` of each query, (q,) int64."""
        return np.array([len(a) for a in self.ball(Q, r)], dtype=np.int64)


def knn(P, Q, k: int = 1):
    """One-off k-nearest-neighbour query; see :meth:`NeighborSearch.knn`.

    Parameters
    ----------
    P : (n, d) array_like
    Q : (q, d) array_like
    k : int, 1 <= k <= n

    Returns
    -------
    dist : (q, k) float64
    idx : (q, k) int64

    Examples
    --------
    >>> knn([[0.0], [1.0], [5.0]], [[4.0]], 2)[1].tolist()
    [[2, 1]]
    """
    return NeighborSearch(P).knn(Q, k)


def ball(P, Q, r: float):
    """One-off radius query; see :meth:`NeighborSearch.ball`.

    Examples
    --------
    >>> [a.tolist() for a in ball([[0.0], [1.0], [5.0]], [[0.5], [9.0]], 0.5)]
    [[0, 1], []]
    """
    return NeighborSearch(P).ball(Q, r)


# ----------------------------------------------------------------------------- k-NN on a uniform grid
# The k-NN of every point of a 3D cloud by a bucket grid (compiled; numba only), the self-query path of
# NeighborSearch (see its Notes): about 4 points per non-empty cell, cells searched ring by ring around
# the query's cell, a cell skipped when its box is farther than the current (k+1)-th candidate, stopped
# when the (k+1)-th candidate is nearer than everything outside the searched block.  The (k+1)-th
# neighbour is kept to certify the answer: when it is as near as the k-th (up to a relative 1e-10 of
# the squared distance, far above rounding), the k-NN set is not unique, and the row is flagged for the
# kd-tree (same for rows whose search visits too many cells: far outliers).

_GRID_OCCUPANCY = 4          # target points per non-empty cell
_GRID_TIE = 1e-10            # relative gap between the k-th and (k+1)-th squared distances
_GRID_MAX_CELLS = 4096       # cells one query may visit before it is left to the kd-tree
_GRID_THREADS_FROM = 20000   # points from which the search runs on all cores
_GRID_KNN_FROM = 5000        # knn: smaller clouds go to the tree (as fast; numba is not loaded for them)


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


def _grid_knn(Q, lo, h, dims, start, r0, r1, k, tie, max_cells, slack, strict, idx, dist, flag):
    """k-NN (sorted by distance) of the points ``Q[r0:r1]`` among all of ``Q`` (sorted by cell).

    ``idx[r]`` gets the indices into ``Q`` and, unless ``dist`` is empty, ``dist[r]`` the squared
    distances; ``flag[r]`` is set when the set is not certified (a near tie between the k-th and the
    (k+1)-th neighbour, or more than ``max_cells`` cells searched) and, if ``strict``, also when two of
    the k neighbours are (nearly) equidistant.  Distances to cell boxes are lowered by ``slack`` (a
    bound on the rounding of the binning).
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
        if dist.shape[0] > 0:
            for j in range(k):
                dist[r, j] = bd[j]
        bad = visited > max_cells or (bd[k] < np.inf and bd[k] - bd[k - 1] <= tie * bd[k])
        if strict and not bad:
            for j in range(1, k):
                if bd[j] - bd[j - 1] <= tie * bd[j]:
                    bad = True
                    break
        flag[r] = bad


def _grid_self_knn(P, k, *, strict):
    """The k-NN of every point of ``P`` (n, 3) by the compiled grid search, in the grid's cell order.

    Returns ``(order, idx, dist2, flag)``: row ``r`` of ``idx`` (n, k) is the neighbourhood of
    ``P[order[r]]`` as indices into ``P[order]``, ascending by distance, ``dist2`` (n, k) its squared
    distances (only if ``strict``, else (0, k)), ``flag`` (n,) the rows to redo by the kd-tree.  None
    without numba, outside 3D, and when the cloud is too uneven for a uniform grid.
    """
    if P.shape[1] != 3 or not _numba_available():
        return None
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
    dist2 = np.empty((n if strict else 0, k))
    flag = np.zeros(n, dtype=np.bool_)
    search = _compiled(_grid_knn)
    _in_chunks(lambda r0, r1: search(Q, lo, h, dims, start, r0, r1, k, _GRID_TIE, _GRID_MAX_CELLS, slack,
                                     strict, idx, dist2, flag), n, min_size=_GRID_THREADS_FROM)
    return order, idx, dist2, flag


# ----------------------------------------------------------------------------- implicit

def _implicit_values(f, P):
    val = np.asarray(f(P), dtype=float)
    if val.shape != (len(P),):
        raise ValueError(f"f: returned shape {val.shape}; expected ({len(P)},)")
    return val


def _gradient(f, P):
    if hasattr(f, "gradient"):
        return np.asarray(f.gradient(P), dtype=float).reshape(P.shape)
    from .implicit import numeric_gradient
    return numeric_gradient(f, P)


def project_to_implicit(f, X, *, max_iter: int = 50, tol: float = 1e-12):
    """Project points onto :math:`f = 0` by Newton steps along the gradient.

    Parameters
    ----------
    f : Implicit or callable
        ``f(X) -> (k,)``; gradients from ``f.gradient`` or central differences.
    X : (k, m) array_like
    max_iter : int, >= 1
    tol : float, > 0
        Stop when the first-order distance :math:`|f|/|\\nabla f|` is below
        ``tol`` times ``max(1, |x|)``.

    Returns
    -------
    Y : (k, m) float64
        Points with :math:`f(Y) \\approx 0`.

    Raises
    ------
    ValueError
        Gradient zero at an iterate or no convergence in ``max_iter`` steps
        (the message names the first failing row).

    Notes
    -----
    :math:`x_{j+1} = x_j - f(x_j)\\,\\nabla f(x_j) / |\\nabla f(x_j)|^2`.  For a
    sphere or a plane the gradient lines are straight and normal to the
    surface, so the limit is the exact closest point; in general it is *a*
    nearby surface point (the distance is an upper bound).

    Examples
    --------
    >>> from geomlab.implicit import Sphere
    >>> np.round(project_to_implicit(Sphere(2.0), [[3.0, 0.0, 0.0]]), 12).tolist()
    [[2.0, 0.0, 0.0]]
    """
    if not callable(f):
        raise ValueError(f"f: expected an Implicit or callable, got {type(f).__name__}")
    P = as_points(X, name="X", dim=getattr(f, "dim", None))
    max_iter = as_nonnegative_int(max_iter, name="max_iter", minimum=1, maximum=10000)
    tol = as_positive(tol, name="tol")
    Y = P.copy()
    scale = np.maximum(1.0, np.linalg.norm(P, axis=1))
    active = np.ones(len(P), dtype=bool)
    for _ in range(max_iter):
        Ya = Y[active]
        val, G = _implicit_values(f, Ya), _gradient(f, Ya)
        g2 = np.einsum("ij,ij->i", G, G)
        if np.any(g2 == 0):
            row = int(np.flatnonzero(active)[np.flatnonzero(g2 == 0)[0]])
            raise ValueError(f"X: the gradient of f vanishes while projecting row {row}; "
                             "expected points where grad f != 0 (e.g. not the centre of a sphere)")
        step = (val / g2)[:, None] * G
        Y[active] = Ya - step
        done = np.linalg.norm(step, axis=1) <= tol * scale[active]
        active[np.flatnonzero(active)[done]] = False
        if not active.any():
            return Y
    row = int(np.flatnonzero(active)[0])
    raise ValueError(f"X: Newton projection did not converge in {max_iter} iterations for row {row}; "
                     "expected points close enough to the surface (or raise max_iter)")


def distance_to_implicit(f, X, *, method: str = "first_order", max_iter: int = 50):
    """Distance from points to the implicit surface :math:`f = 0` (§1.1, §1.3).

    Parameters
    ----------
    f : Implicit or callable
    X : (k, m) array_like
    method : {'first_order', 'newton'}
        ``'first_order'``: :math:`|f(x)| / |\\nabla f(x)|` (exact for a signed
        distance function, a first-order approximation otherwise).
        ``'newton'``: :math:`|x - y|` with ``y`` from :func:`project_to_implicit`
        (exact for spheres and planes).
    max_iter : int
        For ``'newton'``.

    Returns
    -------
    d : (k,) float64

    Raises
    ------
    ValueError
        Bad points, unknown method, or a vanishing gradient.

    Notes
    -----
    First order: the Taylor expansion :math:`f(x + \\delta n) \\approx f(x) +
    \\delta |\\nabla f|` vanishes at :math:`\\delta = -f/|\\nabla f|`.  For
    :math:`f = |x|^2 - r^2` this gives :math:`(|x|^2 - r^2)/(2|x|)`, which is
    :math:`||x| - r|` to first order in :math:`|x| - r`.

    Examples
    --------
    >>> from geomlab.implicit import Sphere
    >>> X = [[0.0, 0.0, 1.5]]
    >>> float(distance_to_implicit(Sphere(1.0), X)[0]), float(distance_to_implicit(Sphere(1.0), X, method="newton")[0])
    (0.4166666666666667, 0.5)
    """
    if not callable(f):
        raise ValueError(f"f: expected an Implicit or callable, got {type(f).__name__}")
    method = as_choice(method, ("first_order", "newton"), name="method")
    max_iter = as_nonnegative_int(max_iter, name="max_iter", minimum=1, maximum=10000)
    P = as_points(X, name="X", dim=getattr(f, "dim", None))
    if method == "newton":
        return np.linalg.norm(P - project_to_implicit(f, P, max_iter=max_iter), axis=1)
    val, G = _implicit_values(f, P), _gradient(f, P)
    g = np.linalg.norm(G, axis=1)
    bad = (g == 0) & (val != 0)
    if bad.any():
        raise ValueError(f"X: the gradient of f vanishes at row {int(np.flatnonzero(bad)[0])}; "
                         "the first-order distance |f|/|grad f| is undefined there")
    return np.abs(val) / np.where(g == 0, 1.0, g)


# ----------------------------------------------------------------------------- mesh distance

def closest_point_triangles(X, A, B, C):
    """Closest points on triangles ``(A[i], B[i], C[i])`` to points ``X[i]`` (exact, vectorized).

    Parameters
    ----------
    X, A, B, C : (k, 3) array_like
        Query points and triangle corners (row ``i`` pairs ``X[i]`` with triangle ``i``).

    Returns
    -------
    Y : (k, 3) float64
        Closest points.
    bary : (k, 3) float64
        Barycentric coordinates of ``Y`` w.r.t. ``(A, B, C)`` (non-negative, sum 1).

    Notes
    -----
    Ericson's region test: the Voronoi regions of the three vertices, the
    three edges and the face of the triangle are tested with dot products
    :math:`d_1 .. d_6` of :math:`b - a, c - a` with :math:`x - a, x - b, x - c`
    and the signed areas :math:`v_a, v_b, v_c`; inside the face the
    barycentrics are :math:`(v_a, v_b, v_c)/(v_a + v_b + v_c)`.

    References
    ----------
    .. [1] Ericson, *Real-Time Collision Detection*, 2005, §5.1.5.

    Examples
    --------
    >>> Y, b = closest_point_triangles([[0.2, 0.2, 1.0]], [[0, 0, 0]], [[1, 0, 0]], [[0, 1, 0]])
    >>> np.round(Y, 12).tolist(), np.round(b, 12).tolist()
    ([[0.2, 0.2, 0.0]], [[0.6, 0.2, 0.2]])
    """
    X = as_points(X, name="X", dim=3)
    A, B, C = (as_points(M, name=nm, dim=3) for M, nm in ((A, "A"), (B, "B"), (C, "C")))
    if not (len(X) == len(A) == len(B) == len(C)):
        raise ValueError(f"X, A, B, C: have {len(X)}, {len(A)}, {len(B)}, {len(C)} rows; expected equal counts")
    dot = lambda U, W: np.einsum("ij,ij->i", U, W)  # noqa: E731
    ab, ac = B - A, C - A
    ap, bp, cp = X - A, X - B, X - C
    d1, d2, d3, d4, d5, d6 = dot(ab, ap), dot(ac, ap), dot(ab, bp), dot(ac, bp), dot(ab, cp), dot(ac, cp)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2

    def div(a, b):
        return a / np.where(b == 0, 1.0, b) * (b != 0)

    s = va + vb + vc                                     # face region (default)
    v, w = div(vb, s), div(vc, s)
    bary = np.stack([1 - v - w, v, w], 1)
    regions = [                                          # applied from lowest to highest priority
        ((va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0),    # edge BC
         lambda: (lambda t: np.stack([0 * t, 1 - t, t], 1))(div(d4 - d3, (d4 - d3) + (d5 - d6)))),
        ((vb <= 0) & (d2 >= 0) & (d6 <= 0),              # edge AC
         lambda: (lambda t: np.stack([1 - t, 0 * t, t], 1))(div(d2, d2 - d6))),
        ((d6 >= 0) & (d5 <= d6), lambda: np.tile([0.0, 0.0, 1.0], (len(X), 1))),        # vertex C
        ((vc <= 0) & (d1 >= 0) & (d3 <= 0),              # edge AB
         lambda: (lambda t: np.stack([1 - t, t, 0 * t], 1))(div(d1, d1 - d3))),
        ((d3 >= 0) & (d4 <= d3), lambda: np.tile([0.0, 1.0, 0.0], (len(X), 1))),        # vertex B
        ((d1 <= 0) & (d2 <= 0), lambda: np.tile([1.0, 0.0, 0.0], (len(X), 1))),         # vertex A
    ]
    for mask, fn in regions:
        if mask.any():
            bary = np.where(mask[:, None], fn(), bary)
    bary = np.clip(bary, 0.0, 1.0)
    bary /= bary.sum(1, keepdims=True)
    Y = bary[:, :1] * A + bary[:, 1:2] * B + bary[:, 2:] * C
    return Y, bary


class MeshDistance:
    """Exact point-to-triangle-mesh distance with a KD-tree over face centroids.

    Parameters
    ----------
    V : (n, 3) array_like
    F : (m, 3) array_like of int

    Notes
    -----
    Let :math:`R = \\max_f \\max_{v \\in f} |v - c_f|` (largest centroid–corner
    distance).  A triangle whose centroid is at distance :math:`\\rho` from
    ``x`` is at distance :math:`\\ge \\rho - R`.  The query evaluates the
    exact distance to the faces of the ``k`` nearest centroids and stops as
    soon as the best distance is :math:`\\le \\rho_k - R` (``k`` doubles
    otherwise, up to ``m``), so the result is exact.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> md = MeshDistance(*icosphere(2))
    >>> d, f, Y = md.query([[0.0, 0.0, 3.0]])
    >>> bool(abs(d[0] - 2.0) < 1e-12)
    True
    """

    def __init__(self, V, F):
        from scipy.spatial import cKDTree
        self.V, self.F = check_mesh(V, F)
        T = self.V[self.F]
        self.centroids = T.mean(axis=1)
        self.R = float(np.linalg.norm(T - self.centroids[:, None], axis=2).max())
        self.tree = cKDTree(self.centroids)

    def query(self, X):
        """``(d (k,), face (k,) int64, closest (k, 3))`` for query points X (k, 3).

        ``face`` is one of the closest faces (several tie when the closest
        point is a shared vertex or edge).
        """
        X = as_points(X, name="X", dim=3, allow_empty=True)
        m = len(self.F)
        q = len(X)
        d_best = np.full(q, np.inf)
        f_best = np.zeros(q, dtype=np.int64)
        y_best = np.zeros((q, 3))
        todo = np.arange(q)
        k = min(8, m)
        while todo.size:
            rho, idx = self.tree.query(X[todo], k=[*range(1, k + 1)])
            rho, idx = rho.reshape(len(todo), k), idx.reshape(len(todo), k)
            Xr = np.repeat(X[todo], k, axis=0)
            Fi = self.F[idx.ravel()]
            Y, _ = closest_point_triangles(Xr, self.V[Fi[:, 0]], self.V[Fi[:, 1]], self.V[Fi[:, 2]])
            d = np.linalg.norm(Xr - Y, axis=1).reshape(len(todo), k)
            j = np.argmin(d, axis=1)
            r = np.arange(len(todo))
            d_best[todo], f_best[todo] = d[r, j], idx[r, j]
            y_best[todo] = Y.reshape(len(todo), k, 3)[r, j]
            if k == m:
                break
            todo = todo[d[r, j] > rho[:, -1] - self.R]
            k = min(2 * k, m)
        return d_best, f_best, y_best


def distance_to_mesh(V, F, X):
    """Exact unsigned distance from points to a triangle mesh (§1.1).

    Parameters
    ----------
    V : (n, 3) array_like
    F : (m, 3) array_like of int
    X : (k, 3) array_like
        Query points.

    Returns
    -------
    d : (k,) float64
        :math:`\\min_f \\operatorname{dist}(x, T_f)`.
    face : (k,) int64
        A face attaining the minimum.
    closest : (k, 3) float64
        The closest point on the mesh.

    Raises
    ------
    ValueError
        Invalid mesh or query points.

    Notes
    -----
    Exact point–triangle distance (:func:`closest_point_triangles`)
    restricted by the centroid KD-tree bound of :class:`MeshDistance`; reuse
    a :class:`MeshDistance` object for repeated queries.

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]); F = np.array([[0, 1, 2]])
    >>> d, f, Y = distance_to_mesh(V, F, [[2.0, 0.0, 0.0], [0.25, 0.25, -1.0]])
    >>> d.tolist(), Y.tolist()
    ([1.0, 1.0], [[1.0, 0.0, 0.0], [0.25, 0.25, 0.0]])
    """
    return MeshDistance(V, F).query(X)
