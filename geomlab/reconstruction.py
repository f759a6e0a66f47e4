r"""Surface reconstruction from points (chapter 4).

*Explicit* reconstruction meshes the samples directly (one range image at a
time: :func:`range_image_mesh`).  *Implicit* reconstruction estimates a signed
distance function :math:`F` (negative inside, positive outside) from points
:math:`p_i` with oriented normals :math:`n_i`, and extracts its zero set with
marching cubes (:mod:`geomlab.marching`):

* :class:`TangentPlaneSDF` — signed distance to the tangent plane of the
  closest sample (Hoppe et al. 1992): simple, but discontinuous.
* :class:`RBFImplicit` — a smooth global interpolant
  :math:`F(x) = \sum_j w_j\,\varphi(\|x - c_j\|) + \pi(x)` with the constraints
  :math:`F(p_i) = 0`, :math:`F(p_i \pm \varepsilon n_i) = \pm\varepsilon`
  (Carr et al. 2001).
* :class:`MLSImplicit` — moving least squares: at every evaluation point a
  weighted polynomial fit to the same constraints, weights decaying with
  distance (Shen et al. 2004; Alexa et al. 2003): local work, smooth result.

All three are callables ``F(X) -> (k,)`` for ``X`` (k, 3), so they plug into
:func:`reconstruct` (and into :mod:`geomlab.implicit` style code).
"""
from __future__ import annotations

import numpy as np
from scipy import linalg
from scipy.spatial import cKDTree
from scipy.spatial.distance import cdist

from ._validate import as_choice, as_nonnegative_int, as_params, as_points, as_positive
from .marching import marching_cubes, sample_grid

__all__ = ["range_image_mesh", "offset_constraints", "TangentPlaneSDF", "wendland", "RBFImplicit", "MLSImplicit",
           "reconstruct"]


def _points_normals(P, N):
    P = as_points(P, name="P")
    N = as_points(N, name="N", dim=P.shape[1])
    if len(N) != len(P):
        raise ValueError(f"N: has {len(N)} rows; expected one normal per point ({len(P)})")
    nrm = np.linalg.norm(N, axis=1)
    if np.any(nrm < 1e-12):
        raise ValueError(f"N: normal {int(np.argmin(nrm))} is zero; expected oriented unit normals")
    return P, N / nrm[:, None]


def range_image_mesh(depth, *, spacing: float = 1.0, max_edge: float | None = None):
    r"""Explicit reconstruction of one range image: triangulate the pixel grid (§4, explicit).

    Pixel ``(i, j)`` with finite depth ``z`` becomes the vertex
    ``(j * spacing, i * spacing, z)``; every grid square whose four pixels are
    valid gives two triangles; triangles with an edge longer than ``max_edge``
    (a depth discontinuity: the scanner saw two different surfaces) are dropped.

    Parameters
    ----------
    depth : (h, w) array_like; NaN marks pixels with no measurement
    spacing : float
    max_edge : float, optional (default: no limit)

    Returns
    -------
    V : (n, 3) ndarray (valid pixels only)
    F : (m, 3) ndarray of int

    Examples
    --------
    >>> V, F = range_image_mesh(np.zeros((3, 4)))
    >>> V.shape, F.shape
    ((12, 3), (12, 3))
    """
    Z = np.asarray(depth)
    if Z.dtype.kind not in "iuf":                  # bool, complex, str, object
        raise ValueError(f"depth: expected a real-valued (h, w) image, got dtype {Z.dtype}")
    Z = Z.astype(float)
    if Z.ndim != 2 or min(Z.shape) < 2:
        raise ValueError(f"depth: expected an (h, w) image with h, w >= 2, got shape {Z.shape}")
    spacing = as_positive(spacing, name="spacing")
    h, w = Z.shape
    ok = np.isfinite(Z)
    idx = np.full(Z.shape, -1, dtype=np.int64)
    idx[ok] = np.arange(ok.sum())
    ii, jj = np.nonzero(ok)
    V = np.c_[jj * spacing, ii * spacing, Z[ok]]
    a, b, c, d = idx[:-1, :-1], idx[:-1, 1:], idx[1:, 1:], idx[1:, :-1]
    F = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    F = F[(F >= 0).all(axis=1)]
    if max_edge is not None and len(F):
        max_edge = as_positive(max_edge, name="max_edge")
        E = V[F] - V[np.roll(F, 1, axis=1)]
        F = F[np.linalg.norm(E, axis=2).max(axis=1) <= max_edge]
    return V, F


def offset_constraints(P, N, epsilon: float):
    r"""The constraint points of §4.1.2: :math:`\{p_i,\ p_i + \varepsilon n_i,\ p_i - \varepsilon n_i\}`.

    Returns
    -------
    C : (3n, 3) ndarray   centres, interleaved as in the notes (``C[3i+k]``)
    d : (3n,) ndarray     target values 0, +ε, −ε
    """
    P, N = _points_normals(P, N)
    epsilon = as_positive(epsilon, name="epsilon")
    C = np.stack([P, P + epsilon * N, P - epsilon * N], axis=1).reshape(-1, P.shape[1])
    d = np.tile([0.0, epsilon, -epsilon], len(P))
    return C, d


class TangentPlaneSDF:
    r"""Signed distance to the tangent plane of the closest sample (§4.1).

    :math:`F(x) = (x - p_j)\cdot n_j`, :math:`j = \arg\min_i\|x - p_i\|`.
    Piecewise linear and discontinuous across the Voronoi cells of the samples.

    Examples
    --------
    >>> F = TangentPlaneSDF([[0, 0, 0.]], [[0, 0, 1.]])
    >>> F([[3, 1, 2.0]])
    array([2.])
    """

    def __init__(self, P, N):
        self.P, self.N = _points_normals(P, N)
        self.tree = cKDTree(self.P)

    def __call__(self, X) -> np.ndarray:
        X = as_points(X, name="X", dim=self.P.shape[1], allow_empty=True)
        _, j = self.tree.query(X)
        return np.einsum("ij,ij->i", X - self.P[j], self.N[j])


def wendland(r, s):
    r"""Wendland's compactly supported kernel :math:`\varphi_{3,1}` with support radius ``s`` (§4.1.2).

    :math:`\varphi(r) = (1 - r/s)_+^4\,(4r/s + 1)`: :math:`C^2`, zero for
    :math:`r \ge s`, and positive definite in up to three dimensions, so the
    interpolation matrix of distinct centres is symmetric positive definite
    *and sparse* (Wendland 1995).

    Examples
    --------
    >>> wendland(np.array([0.0, 0.5, 1.0, 2.0]), 1.0)
    array([1.    , 0.1875, 0.    , 0.    ])
    """
    t = as_params(r, name="r", lo=0.0) / as_positive(s, name="s")
    return np.where(t < 1.0, (1.0 - np.minimum(t, 1.0)) ** 4 * (4.0 * t + 1.0), 0.0)


_KERNELS = {
    "triharmonic": lambda r, s: r ** 3,
    "biharmonic": lambda r, s: r,
    "gaussian": lambda r, s: np.exp(-(r / s) ** 2),
    "wendland": wendland,
}
_POSITIVE_DEFINITE = ("gaussian", "wendland")
_MAX_DENSE = 9000


class RBFImplicit:
    r"""Radial basis function interpolation of the off-surface constraints (§4.1.2).

    Parameters
    ----------
    P, N : (n, 3) array_like
        Points and oriented unit normals.
    epsilon : float, optional
        Offset of the off-surface constraints (default 1 % of the bounding-box diagonal).
    kernel : {"triharmonic", "biharmonic", "gaussian", "wendland"}
        :math:`\varphi(r) = r^3` (default), :math:`r`, :math:`e^{-(r/s)^2}`, or
        Wendland's compactly supported :math:`(1 - r/s)_+^4(4r/s + 1)` (:func:`wendland`).
    width : float, optional
        Gaussian width / Wendland support radius ``s`` (default 10 % of the diagonal).
    smoothing : float
        Added to the diagonal (approximation instead of interpolation of noisy data).
    solver : {"dense", "sparse"}, optional
        ``"sparse"`` (the default for ``"wendland"``, and only for it) assembles
        :math:`\Phi` from the centre pairs closer than ``s`` (a k-d tree) and
        factorizes it by sparse Cholesky (:class:`geomlab.linalg.SPDSolver`);
        ``"dense"`` (the default otherwise) builds the full matrix and solves it
        with LAPACK, :math:`O(N^3)` for :math:`N = 3n` centres.

    Attributes
    ----------
    centers : (3n, 3) ndarray, weights : (3n,) ndarray, poly : (4,) ndarray
        :math:`F(x) = \sum_j w_j\varphi(\|x - c_j\|) + a_0 + a^Tx` (``poly = (a_0, a)``, zero for the
        positive definite kernels).
    nnz : int
        Stored entries of :math:`\Phi` (:math:`N^2` for a dense solve).

    Raises
    ------
    ValueError
        For a bad argument, more than 3000 points with a dense solve, ``solver="sparse"``
        with a global kernel, or a singular system (e.g. for the polynomial kernels: all
        centres on one plane).

    Notes
    -----
    Whether the notes' system :math:`\Phi w = d` can be solved depends on
    :math:`\varphi`.  For the **positive definite** kernels (Gaussian, Wendland in
    up to 3D) :math:`\Phi` is symmetric positive definite for distinct centres:
    one solution, always.  The polynomial kernels :math:`r^3` and :math:`r` are
    only *conditionally* positive definite (:math:`r` with the opposite sign):
    :math:`w^T\Phi w` has a sign only for :math:`w \perp` the linear
    polynomials, so :math:`\Phi` alone is indefinite (and for :math:`r^3` it can be
    singular).  The standard remedy (Carr et al. 2001) adds a linear polynomial
    :math:`\pi(x) = a_0 + a^T x` and the side conditions
    :math:`\sum_j w_j = 0,\ \sum_j w_j c_j = 0`:

    .. math:: \begin{pmatrix}\Phi & Q\\ Q^T & 0\end{pmatrix}\begin{pmatrix}w\\ a\end{pmatrix}
              = \begin{pmatrix}d\\ 0\end{pmatrix}, \qquad Q = (1\ \ c_j^T)_j ,

    symmetric and non-singular iff the centres are distinct and not all on one
    plane (a line in 2D), i.e. :math:`Q` has full column rank.

    With a compactly supported kernel the weights are still coupled in one
    *global* system (as the notes say), but :math:`\Phi` has only the entries of
    centre pairs closer than ``s``: a sparse Cholesky factorization replaces
    the dense solve (Morse et al. 2001).  Far from the data (beyond ``s`` from
    every centre) such an :math:`F` is exactly 0, so its zero set is only
    meaningful near the samples; ``s`` trades the sparsity (few neighbours per
    centre) against the reach of :math:`F`.

    References
    ----------
    J. C. Carr et al., "Reconstruction and representation of 3D objects with
    radial basis functions", SIGGRAPH 2001.  H. Wendland, "Piecewise polynomial,
    positive definite and compactly supported radial functions of minimal degree",
    Adv. Comput. Math. 4 (1995).  B. S. Morse et al., "Interpolating implicit
    surfaces from scattered surface data using compactly supported radial basis
    functions", SMI 2001.  C. A. Micchelli, "Interpolation of scattered data:
    distance matrices and conditionally positive definite functions", Constr.
    Approx. 2 (1986).

    Examples
    --------
    >>> F = RBFImplicit([[0, 0, 0.]], [[0, 0, 1.]], epsilon=0.1, kernel="wendland", width=1.0)
    >>> np.round(F([[0, 0, 0.], [0, 0, 0.1]]), 12) + 0.0      # + 0.0: the sign of a rounded zero is noise
    array([0. , 0.1])
    """

    def __init__(self, P, N, *, epsilon: float | None = None, kernel: str = "triharmonic",
                 width: float | None = None, smoothing: float = 0.0, solver: str | None = None):
        P, N = _points_normals(P, N)
        as_choice(kernel, tuple(_KERNELS), name="kernel")
        if solver is None:
            solver = "sparse" if kernel == "wendland" else "dense"
        as_choice(solver, ("dense", "sparse"), name="solver")
        if solver == "sparse" and kernel != "wendland":
            raise ValueError(f"solver: 'sparse' needs a compactly supported kernel; kernel {kernel!r} is "
                             "global (expected kernel='wendland', or solver='dense')")
        diag = float(np.linalg.norm(np.ptp(P, axis=0))) or 1.0
        self.epsilon = 0.01 * diag if epsilon is None else as_positive(epsilon, name="epsilon")
        self.width = 0.1 * diag if width is None else as_positive(width, name="width")
        smoothing = as_positive(smoothing, name="smoothing", allow_zero=True)
        if solver == "dense" and 3 * len(P) > _MAX_DENSE:
            raise ValueError(f"P: {len(P)} points give a dense {3 * len(P)}-square system; expected at most "
                             "3000 points (subsample, use kernel='wendland' (sparse), or MLSImplicit)")
        self.kernel, self.solver = kernel, solver
        self.centers, d = offset_constraints(P, N, self.epsilon)
        C = self.centers
        dim = C.shape[1]
        self.poly = np.zeros(dim + 1)
        if solver == "sparse":
            self._tree = cKDTree(C)
            self.weights = self._sparse_solve(d, smoothing)
            return
        Phi = _KERNELS[kernel](cdist(C, C), self.width)
        Phi[np.diag_indices_from(Phi)] += smoothing
        self.nnz = Phi.size
        try:
            if kernel in _POSITIVE_DEFINITE:
                self.weights = linalg.solve(Phi, d, assume_a="pos")
            else:
                Q = np.c_[np.ones(len(C)), C]
                A = np.block([[Phi, Q], [Q.T, np.zeros((dim + 1, dim + 1))]])
                sol = linalg.solve(A, np.r_[d, np.zeros(dim + 1)], assume_a="sym")
                self.weights, self.poly = sol[:len(C)], sol[len(C):]
        except (linalg.LinAlgError, ValueError) as exc:
            raise ValueError(f"P: the {kernel} RBF system is singular ({exc}); expected distinct samples"
                             + ("" if kernel in _POSITIVE_DEFINITE else " not all on one plane")) from None
        if not np.all(np.isfinite(self.weights)):
            raise ValueError(f"P: the {kernel} RBF system is singular; expected distinct samples"
                             + ("" if kernel in _POSITIVE_DEFINITE else " not all on one plane"))

    def _sparse_solve(self, d, smoothing):
        import scipy.sparse as sp

        from .linalg import SPDSolver
        C, s = self.centers, self.width
        pairs = self._tree.query_pairs(s, output_type="ndarray")            # i < j, |c_i - c_j| <= s
        i, j = pairs[:, 0], pairs[:, 1]
        v = wendland(np.linalg.norm(C[i] - C[j], axis=1), s)
        n = len(C)
        Phi = sp.coo_matrix((np.r_[v, v, np.full(n, 1.0 + smoothing)],
                             (np.r_[i, j, np.arange(n)], np.r_[j, i, np.arange(n)])), shape=(n, n)).tocsc()
        Phi.eliminate_zeros()
        self.nnz = int(Phi.nnz)
        try:
            w = SPDSolver(Phi).solve(d)
        except ValueError:
            raise ValueError("P: the wendland RBF system is singular (not positive definite); expected "
                             "distinct samples") from None
        return np.asarray(w).ravel()

    def __call__(self, X, *, chunk: int = 4096) -> np.ndarray:
        X = as_points(X, name="X", dim=self.centers.shape[1], allow_empty=True)
        out = np.empty(len(X))
        phi = _KERNELS[self.kernel]
        for s in range(0, len(X), chunk):
            Y = X[s:s + chunk]
            if self.solver == "sparse":
                near = cKDTree(Y).sparse_distance_matrix(self._tree, self.width, output_type="ndarray")
                val = np.bincount(near["i"], weights=wendland(near["v"], self.width) * self.weights[near["j"]],
                                  minlength=len(Y))
                out[s:s + chunk] = val
            else:
                R = cdist(Y, self.centers)
                out[s:s + chunk] = phi(R, self.width) @ self.weights + self.poly[0] + Y @ self.poly[1:]
        return out


class MLSImplicit:
    r"""Moving least-squares implicit function (§4.2).

    At an evaluation point :math:`x`, fit a polynomial
    :math:`f_x(y) = b(y - x)^T a_x` of degree ``degree`` to the off-surface
    constraints :math:`(c_j, d_j)` by *weighted* least squares,
    :math:`a_x = \arg\min_a \sum_j \theta(\|x - c_j\|)\,(b(c_j - x)^Ta - d_j)^2`,
    and return :math:`F(x) = f_x(x) = a_{x,0}`.  The weights move with
    :math:`x`, so every evaluation is a small local fit, yet :math:`F` is as
    smooth as :math:`\theta`.  Centring the basis at :math:`x` keeps the
    normal equations well conditioned.

    Parameters
    ----------
    P, N : (n, 3) array_like
    radius : float, optional
        Support/width :math:`h` of the weight function (default: 3× the mean
        spacing); widened where needed to reach the ``neighbours``-th constraint.
    degree : {0, 1, 2}
        Default 1: degree 2 is more accurate on clean samples but on noisy scans
        fits the noise and adds spurious small sheets near the surface.
    weight : {"wendland", "gaussian"}
        :math:`\theta(r) = (1 - r/h)^4_+(4r/h + 1)` (compact support) or
        :math:`e^{-(r/h)^2}` (global, evaluated on the nearest neighbours).
    neighbours : int
        Constraints used per evaluation (the nearest ones).
    epsilon : float, optional
        Offset of the off-surface constraints (default 1 % of the diagonal).

    Notes
    -----
    Far from the data (no constraint within ``3 radius``) the fit is unreliable and a
    polynomial would extrapolate wildly (spurious sheets); there :math:`F` falls
    back to the tangent-plane distance, so it is never NaN.

    References
    ----------
    C. Shen, J. O'Brien, J. Shewchuk, "Interpolating and approximating implicit
    surfaces from polygon soup", SIGGRAPH 2004. M. Alexa et al., "Computing and
    rendering point set surfaces", IEEE TVCG 2003.
    """

    def __init__(self, P, N, *, radius: float | None = None, degree: int = 1, weight: str = "wendland",
                 neighbours: int = 30, epsilon: float | None = None):
        P, N = _points_normals(P, N)
        self.degree = as_nonnegative_int(degree, name="degree", maximum=2)
        self.weight = as_choice(weight, ("wendland", "gaussian"), name="weight")
        diag = float(np.linalg.norm(np.ptp(P, axis=0))) or 1.0
        self.epsilon = 0.01 * diag if epsilon is None else as_positive(epsilon, name="epsilon")
        self.centers, self.values = offset_constraints(P, N, self.epsilon)
        self.tree = cKDTree(self.centers)
        self.k = as_nonnegative_int(neighbours, name="neighbours", minimum=4, maximum=len(self.centers))
        if radius is None:
            d, _ = cKDTree(P).query(P, 2)
            radius = 3.0 * float(np.mean(d[:, 1])) if len(P) > 1 else 1.0
        self.radius = as_positive(radius, name="radius")
        self._fallback = TangentPlaneSDF(P, N)

    def _basis(self, Y):
        cols = [np.ones(Y.shape[:-1])]
        if self.degree >= 1:
            cols += [Y[..., i] for i in range(Y.shape[-1])]
        if self.degree >= 2:
            d = Y.shape[-1]
            cols += [Y[..., i] * Y[..., j] for i in range(d) for j in range(i, d)]
        return np.stack(cols, axis=-1)

    def __call__(self, X, *, chunk: int = 8192) -> np.ndarray:
        X = as_points(X, name="X", dim=self.centers.shape[1], allow_empty=True)
        out = np.empty(len(X))
        for s in range(0, len(X), chunk):
            out[s:s + chunk] = self._eval(X[s:s + chunk])
        return out

    def _eval(self, X):
        dist, j = self.tree.query(X, self.k)
        # adaptive support: at least the radius, and wide enough to reach the k-th constraint,
        # so every local fit sees enough data to be well posed
        h = np.maximum(self.radius, 1.05 * dist[:, -1:])
        r = dist / h
        if self.weight == "wendland":
            w = np.where(r < 1, (1 - r) ** 4 * (4 * r + 1), 0.0)
        else:
            w = np.exp(-r ** 2)
        B = self._basis(self.centers[j] - X[:, None, :])         # (q, k, m)
        m = B.shape[2]
        BtW = B.transpose(0, 2, 1) * w[:, None, :]
        A = BtW @ B + 1e-10 * np.eye(m)
        rhs = BtW @ self.values[j][..., None]
        # beyond the support of every constraint there is no data to fit: fall back
        enough = ((w > 0).sum(axis=1) >= m) & (dist[:, 0] <= 3.0 * self.radius)
        val = np.empty(len(X))
        if enough.any():
            val[enough] = np.linalg.solve(A[enough], rhs[enough])[:, 0, 0]
        if (~enough).any():
            val[~enough] = self._fallback(X[~enough])
        return val


def reconstruct(P, N, *, method: str = "mls", resolution: int = 40, padding: float = 0.1, **options):
    """Implicit reconstruction: fit an SDF and extract its zero set with marching cubes.

    Parameters
    ----------
    P, N : (n, 3) array_like
        Points and oriented normals (see :mod:`geomlab.normal_estimation`).
    method : {"mls", "rbf", "tangent_plane"}
    resolution : int
        Grid samples along the longest side of the bounding box (>= 4).
    padding : float
        Box enlargement as a fraction of the diagonal.
    **options
        Passed to :class:`MLSImplicit` or :class:`RBFImplicit`.

    Returns
    -------
    V : (k, 3) ndarray, F : (m, 3) ndarray of int
        The zero set; watertight where it stays inside the grid.
    """
    P, N = _points_normals(P, N)
    as_choice(method, ("mls", "rbf", "tangent_plane"), name="method")
    resolution = as_nonnegative_int(resolution, name="resolution", minimum=4, maximum=400)
    f = {"mls": MLSImplicit, "rbf": RBFImplicit, "tangent_plane": TangentPlaneSDF}[method](P, N, **options)
    lo, hi = P.min(axis=0), P.max(axis=0)
    pad = padding * float(np.linalg.norm(hi - lo)) + 1e-9
    lo, hi = lo - pad, hi + pad
    h = (hi - lo).max() / (resolution - 1)
    shape = tuple(int(np.ceil(e / h)) + 1 for e in hi - lo)
    vals, spacing, origin = sample_grid(f, lo, lo + h * (np.array(shape) - 1), shape)
    return marching_cubes(vals, spacing=spacing, origin=origin)
