r"""Principal curvatures of triangle meshes by fitting (§8.5.1 and §8.5.2).

Two estimators of the shape operator at every vertex, both fully vectorized
(no Python loop over vertices): the neighbourhoods are stored as a sparse
CSR matrix (row i = the neighbours of vertex i, i included), every
per-neighbour quantity is a flat array over the non-zeros, and the per-vertex
normal equations are summed with :func:`numpy.add.reduceat` and solved as a
stack with :func:`numpy.linalg.solve`.

* :func:`quadric_fit` (§8.5.1): in the local frame :math:`(t_1, t_2, n_p)` fit
  :math:`z = a x^2 + b y^2 + c xy + d x + e y` through p to the neighbours
  (k-ring or ball of radius r, the scale parameter), then read off the
  fundamental forms of the graph at the origin.
* :func:`normal_curvature_fit` (§8.5.2): one normal curvature per incident
  edge, :math:`\kappa_{ij} = 2 (v_i - v_j)\cdot n_i / \|v_i - v_j\|^2`, and a
  least-squares fit of :math:`\kappa_{ij} = t_{ij}^T \mathrm{II}\, t_{ij}`.

Sign convention: as in :mod:`geomlab.surfaces`, curvatures are positive
where the surface bends away from the (outward) vertex normal; a sphere of
radius r gives :math:`\kappa_1 = \kappa_2 = 1/r`.

Both fits only use a vertex neighbourhood, so they need no manifold: at a
pinched vertex or on an edge with three faces the neighbours of all sheets
enter the fit (neighbours whose normal faces away are discarded by the
quadric fit).  Vertices no face uses are skipped: they get
:math:`\kappa_1 = \kappa_2 = 0` and zero direction vectors (documented
instead of NaN), and they never count as neighbours.

References
----------
M. Botsch et al., *Polygon Mesh Processing*, AK Peters 2010, §3.3–3.4.
G. Taubin, "Estimating the tensor of curvature of a surface from a polyhedral
approximation", ICCV 1995.
F. Cazals, M. Pouget, "Estimating differential quantities using polynomial
fitting of osculating jets", SGP 2003.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from ._validate import as_nonnegative_int, as_points, as_positive, check_mesh
from ._triangle_geometry import vertex_normals
from .surfaces import principal_from_forms

__all__ = ["neighborhoods", "local_frames", "quadric_fit", "normal_curvature_fit"]


def _adjacency(F, n) -> sp.csr_matrix:
    a = F.ravel()
    b = F[:, [1, 2, 0]].ravel()
    A = sp.csr_matrix((np.ones(2 * a.size, dtype=np.float32), (np.concatenate([a, b]), np.concatenate([b, a]))),
                      shape=(n, n))
    A.data[:] = 1.0
    return A


def neighborhoods(V, F, *, rings: int | None = 2, radius: float | None = None) -> sp.csr_matrix:
    r"""Vertex neighbourhoods as a sparse pattern (row i: the neighbours of vertex i, i included).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    rings : int >= 1, optional
        k-ring neighbourhood (vertices at most ``rings`` edges away), from
        the sparsity pattern of :math:`(A + I)^k`.  Ignored if ``radius`` is given.
    radius : float > 0, optional
        Euclidean ball of this radius around each vertex (a
        :class:`scipy.spatial.cKDTree` query): the scale parameter of §8.5.1.

    Returns
    -------
    N : (n, n) scipy.sparse.csr_matrix
        Pattern (values are 1, no duplicates).

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> int(neighborhoods(V, F, rings=1).nnz)
    16
    """
    V, F = check_mesh(V, F)
    n = V.shape[0]
    if radius is not None:
        radius = as_positive(radius, name="radius")
        from scipy.spatial import cKDTree
        T = cKDTree(V)
        D = T.sparse_distance_matrix(T, radius, output_type="coo_matrix")
        N = sp.csr_matrix((np.ones(D.nnz, dtype=np.float32), (D.row, D.col)), shape=(n, n))
        N = (N + sp.identity(n, dtype=np.float32, format="csr")).tocsr()
    else:
        if rings is None:
            raise ValueError("rings, radius: got None for both; expected a ring count or a radius")
        rings = as_nonnegative_int(rings, name="rings", minimum=1, maximum=10)
        A = (_adjacency(F, n) + sp.identity(n, dtype=np.float32, format="csr")).tocsr()
        A.data[:] = 1.0
        N = A
        for _ in range(rings - 1):
            N = (N @ A).tocsr()
            N.data[:] = 1.0
    N.sum_duplicates()
    N.data[:] = 1.0
    return N


def local_frames(normals) -> tuple[np.ndarray, np.ndarray]:
    r"""Orthonormal tangent bases :math:`(t_1, t_2)` with :math:`(t_1, t_2, n)` right-handed.

    Parameters
    ----------
    normals : (n, 3) ndarray of float, unit length

    Returns
    -------
    t1, t2 : (n, 3) ndarray of float

    Examples
    --------
    >>> t1, t2 = local_frames(np.array([[0., 0, 1]]))
    >>> float(np.cross(t1, t2)[0] @ [0, 0, 1])
    1.0
    """
    N = as_points(normals, name="normals", dim=3)
    ln = np.linalg.norm(N, axis=1)
    if np.any(np.abs(ln - 1) > 1e-6):
        i = int(np.flatnonzero(np.abs(ln - 1) > 1e-6)[0])
        raise ValueError(f"normals: row {i} has length {ln[i]:.3g}; expected unit normals")
    axis = np.zeros_like(N)
    axis[np.arange(len(N)), np.argmin(np.abs(N), axis=1)] = 1.0     # least aligned coordinate axis
    t1 = np.cross(N, axis)
    t1 /= np.linalg.norm(t1, axis=1, keepdims=True)
    return t1, np.cross(N, t1)


def _normals_for(V, F, normals, used):
    """Unit normals (n, 3); raises for a referenced vertex without one (unreferenced rows are 0)."""
    if normals is None:
        Nv = vertex_normals(V, F, weighting="angle")
    else:
        Nv = as_points(normals, name="normals", dim=3)
        if Nv.shape[0] != V.shape[0]:
            raise ValueError(f"normals: expected shape ({V.shape[0]}, 3), got {Nv.shape}")
        ln = np.linalg.norm(Nv, axis=1, keepdims=True)
        Nv = np.divide(Nv, ln, out=np.zeros_like(Nv), where=ln > 0)
    zero = (np.linalg.norm(Nv, axis=1) == 0) & used
    if zero.any() and normals is None:
        # the face normals cancel (a flap of two back-to-back faces, as on Suzanne): take the
        # normal of the vertex's first non-degenerate face, one side of the flap
        Nf = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
        ln = np.linalg.norm(Nf, axis=1)
        for i in np.flatnonzero(zero):
            fs = np.flatnonzero((F == i).any(axis=1) & (ln > 0))
            if fs.size:
                Nv[i] = Nf[fs[0]] / ln[fs[0]]
        zero = (np.linalg.norm(Nv, axis=1) == 0) & used
    if zero.any():
        i = int(np.flatnonzero(zero)[0])
        raise ValueError(f"V, F: vertex {i} has no normal (its faces are degenerate / cancel); "
                         "expected every referenced vertex to lie on a non-degenerate face")
    Nv = Nv.copy() if normals is not None else Nv
    Nv[~used] = 0.0
    return Nv


def _used(F, n):
    used = np.zeros(n, dtype=bool)
    used[F.ravel()] = True
    return used


def _expand(used, k1, k2, d1, d2):
    """Results on the used vertices scattered to all n (0 and zero vectors elsewhere)."""
    n = used.size
    K1, K2, D1, D2 = np.zeros(n), np.zeros(n), np.zeros((n, 3)), np.zeros((n, 3))
    K1[used], K2[used], D1[used], D2[used] = k1, k2, d1, d2
    return K1, K2, D1, D2


def _rowsum(x, starts):
    return np.add.reduceat(x, starts)


def _directions(Nv, t1, t2, w1, s_x=None, s_y=None):
    """3D unit principal directions from parameter-space ``w1`` (n, 2), projected on the tangent plane."""
    if s_x is None:
        D1 = w1[:, :1] * t1 + w1[:, 1:] * t2
    else:
        D1 = w1[:, :1] * s_x + w1[:, 1:] * s_y
    D1 = D1 - np.einsum("ij,ij->i", D1, Nv)[:, None] * Nv
    D1 /= np.linalg.norm(D1, axis=1, keepdims=True)
    return D1, np.cross(Nv, D1)


def quadric_fit(V, F, *, rings: int | None = 2, radius: float | None = None, normals=None):
    r"""Principal curvatures by fitting a quadric in the local frame of each vertex (§8.5.1).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    rings : int, default 2
        Neighbourhood = k-ring (see :func:`neighborhoods`).
    radius : float, optional
        Neighbourhood = ball of this radius (overrides ``rings``): the scale
        parameter of the notes.  Larger radii smooth noise but add bias
        :math:`O(r^2)`-ish on curved regions.
    normals : (n, 3) array_like, optional
        Vertex normals defining the local frames (default: angle-weighted
        :func:`geomlab.ddg.vertex_normals`).

    Returns
    -------
    k1, k2 : (n,) ndarray of float
        ``k1 >= k2``; 0 at unreferenced vertices.
    d1, d2 : (n, 3) ndarray of float
        Unit principal directions in the tangent plane of the vertex normal,
        ``(d1, d2, n)`` right-handed; zero vectors at unreferenced vertices.

    Raises
    ------
    ValueError
        Bad ``V``/``F``/``normals``/``rings``/``radius``; a referenced vertex
        without normal; a vertex with fewer than 5 neighbours
        (the fit has 5 unknowns) or whose neighbours are degenerate (collinear).
        Non-manifold meshes are accepted (the fit is local); where fewer
        than 5 neighbours pass the normal test of step (3) (the free tip of a
        fin) all neighbours are used.

    Notes
    -----
    The neighbourhoods are gathered into a padded (n, k) index array (padding
    and discarded neighbours get weight 0), the 5x5 normal equations of all
    vertices are assembled from row sums of monomials and solved with one
    batched :func:`numpy.linalg.solve`.

    Steps of the notes: (1) gather the neighbours; (2) frame :math:`(t_1, t_2, n_p)`;
    (3) discard neighbours with :math:`n_i\cdot n_p < 0` (the notes' "n_i · w" is a typo
    for :math:`n_i\cdot n_p`); (4) local coordinates :math:`(x, y, z)`; (5) least squares
    for :math:`z = a x^2 + b y^2 + c xy + d x + e y` (coordinates scaled by the mean
    neighbour distance for conditioning); (6) at the origin
    :math:`E = 1 + d^2, F = de, G = 1 + e^2` and, with :math:`w = \sqrt{1 + d^2 + e^2}`,
    :math:`L = -2a/w, M = -c/w, N = -2b/w`; the principal curvatures are the
    eigenvalues of :math:`\mathrm I^{-1}\mathrm{II}` (the notes say "SVD"; the
    shape operator is not symmetric in a non-orthonormal basis, so it is an
    eigen-decomposition, done as a symmetric generalized problem).

    References
    ----------
    Botsch et al., *Polygon Mesh Processing*, §3.3; Cazals & Pouget, SGP 2003.

    Examples
    --------
    >>> from geomlab.surfaces import sphere, tessellate
    >>> V, F = tessellate(sphere(2.0), 48, 24)
    >>> k1, k2, d1, d2 = quadric_fit(V, F)
    >>> bool(np.allclose(k1, 0.5, atol=0.02) and np.allclose(k2, 0.5, atol=0.02))
    True
    """
    V, F = check_mesh(V, F)
    used = _used(F, V.shape[0])
    Nv = _normals_for(V, F, normals, used)
    Nb = neighborhoods(V, F, rings=rings, radius=radius)
    if not used.all():                       # fit on the used vertices only (renumbered)
        keep = np.flatnonzero(used)
        Nb, V, Nv = Nb[keep][:, keep].tocsr(), V[keep], Nv[keep]
    k1, k2, d1, d2 = _quadric(V, Nv, Nb)
    return (k1, k2, d1, d2) if used.all() else _expand(used, k1, k2, d1, d2)


def _quadric(V, Nv, Nb):
    """The quadric fit on vertices that all have a normal; ``Nb`` the neighbourhood pattern."""
    n = V.shape[0]
    idx = _padded(Nb)                                                  # (n, k), padded with i itself
    t1, t2 = local_frames(Nv)
    # local coordinates, coordinate-major: D_c = V_c[idx] - V_c[i]  (n, k) for c = x, y, z
    Vt, Nt = V.T, Nv.T
    D = [Vt[c][idx] - Vt[c][:, None] for c in range(3)]
    x = D[0] * t1[:, :1] + D[1] * t1[:, 1:2] + D[2] * t1[:, 2:]
    y = D[0] * t2[:, :1] + D[1] * t2[:, 1:2] + D[2] * t2[:, 2:]
    z = D[0] * Nv[:, :1] + D[1] * Nv[:, 1:2] + D[2] * Nv[:, 2:]
    del D
    ndot = Nt[0][idx] * Nv[:, :1] + Nt[1][idx] * Nv[:, 1:2] + Nt[2][idx] * Nv[:, 2:]
    other = idx != np.arange(n)[:, None]
    w = (ndot > 0) & other
    count = w.sum(axis=1)
    few = count < 5
    if few.any():          # e.g. the tip of a fin, whose neighbours all face sideways: keep them all
        w[few] = other[few]
        count = w.sum(axis=1)
    if np.any(count < 5):
        i = int(np.flatnonzero(count < 5)[0])
        raise ValueError(f"V, F: vertex {i} has only {int(count[i])} usable neighbours; expected at least 5 "
                         "for the quadric fit (increase rings or radius)")
    h = (np.sqrt(x * x + y * y + z * z) * w).sum(axis=1) / count      # mean neighbour distance
    sc = w / h[:, None]                                                # scale; discarded rows -> 0
    x *= sc
    y *= sc
    z *= sc
    # normal equations from the moments S[p, q] = sum x^p y^q (p + q <= 4) and sum x^p y^q z
    xx, yy, xy = x * x, y * y, x * y
    m = {"xx": xx, "yy": yy, "xy": xy, "x": x, "y": y}
    mom = {}

    def S(*keys):
        key = "*".join(sorted(keys))
        if key not in mom:
            prod = m[keys[0]] if len(keys) == 1 else m[keys[0]] * m[keys[1]]
            mom[key] = prod.sum(axis=1)
        return mom[key]

    basis = ["xx", "yy", "xy", "x", "y"]
    ATA = np.empty((n, 5, 5))
    for i, a_ in enumerate(basis):
        for j in range(i, 5):
            ATA[:, i, j] = ATA[:, j, i] = S(a_, basis[j])
    ATb = np.stack([(m[b_] * z).sum(axis=1) for b_ in basis], axis=1)
    sxx, sxy, syy = ATA[:, 3, 3], ATA[:, 3, 4], ATA[:, 4, 4]
    flat = sxx * syy - sxy * sxy <= 1e-8 * (sxx + syy) ** 2
    if flat.any():
        i = int(np.flatnonzero(flat)[0])
        raise ValueError(f"V, F: the neighbours of vertex {i} are degenerate (collinear in the tangent plane); "
                         "expected a neighbourhood spanning the tangent plane")
    ATA += (1e-12 * np.trace(ATA, axis1=1, axis2=2))[:, None, None] * np.eye(5)
    coef = np.linalg.solve(ATA, ATb[..., None])[..., 0]
    a, b, c = coef[:, 0] / h, coef[:, 1] / h, coef[:, 2] / h
    d, e = coef[:, 3], coef[:, 4]
    ww = np.sqrt(1 + d * d + e * e)
    k1, k2, w1, w2 = principal_from_forms(1 + d * d, d * e, 1 + e * e, -2 * a / ww, -c / ww, -2 * b / ww)
    s_x = t1 + d[:, None] * Nv
    s_y = t2 + e[:, None] * Nv
    d1, d2 = _directions(Nv, t1, t2, w1, s_x, s_y)
    return k1, k2, d1, d2


def _padded(N: sp.csr_matrix) -> np.ndarray:
    """Rows of a CSR pattern as an (n, k_max) index array padded with the row index itself."""
    n = N.shape[0]
    cnt = np.diff(N.indptr)
    rows = np.repeat(np.arange(n), cnt)
    pos = np.arange(N.indices.size) - N.indptr[rows]
    P = np.repeat(np.arange(n)[:, None], int(cnt.max()) if n else 0, axis=1)
    P[rows, pos] = N.indices
    return P


def normal_curvature_fit(V, F, *, normals=None):
    r"""Principal curvatures by least squares on edge normal curvatures (§8.5.2).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    normals : (n, 3) array_like, optional
        Vertex normals (default: angle-weighted :func:`geomlab.ddg.vertex_normals`).

    Returns
    -------
    k1, k2 : (n,) ndarray of float
        ``k1 >= k2``; 0 at unreferenced vertices.
    d1, d2 : (n, 3) ndarray of float
        Unit principal directions, ``(d1, d2, n)`` right-handed; zero
        vectors at unreferenced vertices.

    Raises
    ------
    ValueError
        Bad input; a referenced vertex without normal; a vertex whose
        edges to its 1-ring, and then to its 2-ring, do not determine the 3
        unknowns (fewer than 3 edges, or all parallel).  Non-manifold meshes
        are accepted.  A vertex whose 1-ring is too small (the corner of a
        lone triangle) is fitted on the edges to its 2-ring.

    Notes
    -----
    For each edge :math:`(v_i, v_j)`, the circle through :math:`v_j` tangent at
    :math:`v_i` to the plane :math:`n_i^\perp` has curvature

    .. math:: \kappa_{ij} = \frac{2\,(v_i - v_j)\cdot n_i}{\|v_i - v_j\|^2}

    (**the notes omit the factor 2**: for a chord of length d on a circle of
    radius R, :math:`(v_i - v_j)\cdot n_i = d^2/2R`).  With :math:`t_{ij}` the
    unit projection of :math:`v_j - v_i` on the tangent plane, written
    :math:`(x, y)` in the frame :math:`(t_1, t_2)`, least squares for
    :math:`\kappa_{ij} = L x^2 + 2M xy + N y^2` gives II (in an orthonormal
    frame I is the identity, so the shape operator is II itself, symmetric).
    Boundary vertices use their available edges.

    References
    ----------
    Botsch et al., *Polygon Mesh Processing*, §3.4; Taubin, ICCV 1995.

    Examples
    --------
    >>> from geomlab.surfaces import sphere, tessellate
    >>> V, F = tessellate(sphere(2.0), 48, 24)
    >>> k1, k2, d1, d2 = normal_curvature_fit(V, F)
    >>> bool(np.allclose(np.median(k1), 0.5, atol=0.02))
    True
    """
    V, F = check_mesh(V, F)
    used = _used(F, V.shape[0])
    Nv = _normals_for(V, F, normals, used)
    A = _adjacency(F, V.shape[0])
    A.sum_duplicates()
    A.sort_indices()
    if not used.all():                       # fit on the used vertices only (renumbered)
        keep = np.flatnonzero(used)
        A, V, Nv = A[keep][:, keep].tocsr(), V[keep], Nv[keep]
        A.sort_indices()
    k1, k2, d1, d2 = _normal_lsq(V, Nv, A)
    return (k1, k2, d1, d2) if used.all() else _expand(used, k1, k2, d1, d2)


def _normal_lsq(V, Nv, A):
    """The normal-curvature fit on vertices that all have a normal; ``A`` the adjacency (sorted CSR).

    A vertex whose incident edges do not determine II (fewer than 3, or all
    parallel: a corner of a lone triangle, a thin flap) is fitted on the
    edges to its 2-ring instead; if that fails too, ValueError.
    """
    ok, sol = _normal_lsq_system(V, Nv, A)
    if not ok.all():
        bad = ~ok
        A2 = A @ A
        A2 = (A2 + A).tocsr()
        A2.setdiag(0)
        A2.eliminate_zeros()
        W = (sp.diags(bad.astype(np.float32)) @ A2).tocoo()
        # 2-ring vertices at the same position (split copies on a seam) give no direction: dropped
        far = np.einsum("ij,ij->i", V[W.col] - V[W.row], V[W.col] - V[W.row]) > 0
        W = sp.csr_matrix((np.ones(int(far.sum()), dtype=np.float32), (W.row[far], W.col[far])), shape=A.shape)
        A = (sp.diags(ok.astype(np.float32)) @ A + W).tocsr()
        A.eliminate_zeros()
        A.data[:] = 1.0
        A.sort_indices()
        ok, sol = _normal_lsq_system(V, Nv, A)
        if not ok.all():
            i = int(np.flatnonzero(~ok)[0])
            c = int(A.indptr[i + 1] - A.indptr[i])
            if c < 3:
                raise ValueError(f"V, F: vertex {i} has {c} incident edge(s) (counting its 2-ring); expected "
                                 "at least 3 for the normal-curvature fit")
            raise ValueError(f"V, F: the edge directions at vertex {i} do not determine the second fundamental "
                             "form (too few distinct directions, even in its 2-ring); expected >= 3 "
                             "non-parallel edges")
    L, M, N, t1, t2 = sol
    n = V.shape[0]
    one, zero = np.ones(n), np.zeros(n)
    k1, k2, w1, w2 = principal_from_forms(one, zero, one, L, M, N)
    d1, d2 = _directions(Nv, t1, t2, w1)
    return k1, k2, d1, d2


def _normal_lsq_system(V, Nv, A):
    """Per-vertex least squares for II from the edges in ``A``: ``ok`` (n,) and ``(L, M, N, t1, t2)``."""
    n = V.shape[0]
    counts = np.diff(A.indptr)
    starts, cols = A.indptr[:-1], A.indices
    rows = np.repeat(np.arange(n), counts)
    t1, t2 = local_frames(Nv)
    D = V[cols] - V[rows]
    nd = np.einsum("ij,ij->i", D, Nv[rows])
    dd = np.einsum("ij,ij->i", D, D)
    if np.any(dd == 0):
        k = int(np.flatnonzero(dd == 0)[0])
        raise ValueError(f"V: vertices {int(rows[k])} and {int(cols[k])} coincide (zero-length edge); "
                         "expected distinct vertex positions")
    kappa = -2.0 * nd / dd
    x = np.einsum("ij,ij->i", D, t1[rows])
    y = np.einsum("ij,ij->i", D, t2[rows])
    ln = np.hypot(x, y)
    x, y = np.divide(x, ln, out=np.zeros_like(x), where=ln > 0), np.divide(y, ln, out=np.zeros_like(y), where=ln > 0)
    c3 = [x * x, 2 * x * y, y * y]
    ATA = np.zeros((n, 3, 3))
    ATb = np.zeros((n, 3))
    has = counts > 0                                   # reduceat needs non-empty rows
    sel = slice(None) if has.all() else has
    st = starts[sel]
    for i in range(3):
        for j in range(i, 3):
            ATA[sel, i, j] = ATA[sel, j, i] = _rowsum(c3[i] * c3[j], st)
        ATb[sel, i] = _rowsum(c3[i] * kappa, st)
    ok = (counts >= 3) & (np.linalg.det(ATA) > 1e-10 * np.trace(ATA, axis1=1, axis2=2) ** 3)
    if ok.all():
        LMN = np.linalg.solve(ATA, ATb[..., None])[..., 0]
    else:
        LMN = np.zeros((n, 3))
        if ok.any():
            LMN[ok] = np.linalg.solve(ATA[ok], ATb[ok][..., None])[..., 0]
    return ok, (LMN[:, 0], LMN[:, 1], LMN[:, 2], t1, t2)
