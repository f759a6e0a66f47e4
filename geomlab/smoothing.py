r"""Mesh smoothing and fairing (chapter 10).

All methods move the vertex positions ``X`` (n, 3) with a Laplace operator
``L = M^{-1} L_w`` built **once on the input mesh** (a linear diffusion of
the coordinates; :func:`explicit` and :func:`implicit` can instead rebuild it
at every step with ``update_operator=True``, which is the true
mean-curvature flow of Desbrun et al. 1999).  Two operators:

* ``laplacian="cotan"``: ``L_w`` cotangent weights, ``M`` mixed Voronoi areas
  (:func:`geomlab.laplacian.laplacian_and_mass`); ``L x = -2 H n``.
* ``laplacian="intrinsic_delaunay"``: the same formulas on the intrinsic
  Delaunay triangulation of the surface (:mod:`geomlab.intrinsic`, beyond the
  notes): every interior weight is non-negative, so diffusion obeys the maximum
  principle even on meshes full of obtuse slivers; equal to ``"cotan"`` on
  meshes that are Delaunay already.
* ``laplacian="uniform"``: ``L_w = A - D`` (graph Laplacian), ``M = D``
  (valences), so ``L`` is the umbrella operator
  :math:`\frac1{|N_i|}\sum_j (x_j - x_i)` of the notes (§9.5).

Boundary handling
-----------------
``boundary="fixed"`` (the default everywhere except :func:`spectral`) keeps
boundary vertices where they are (Dirichlet condition): an open scan keeps its
rim.  ``boundary="free"`` lets them move with the natural (Neumann)
condition: the rim shrinks inward, as a boundary curve under curve-shortening
flow.  :func:`spectral` always uses the natural condition (eigenfunctions of
the whole operator).  Unreferenced vertices never move.

Non-manifold meshes and unreferenced vertices
---------------------------------------------
No method needs a manifold: ``L_w`` and ``M`` are sums over faces (like
libigl's ``cotmatrix``/``massmatrix``), so a pinched vertex (the cow) or an
edge with three or more faces (Suzanne, a fin) simply collects the terms of
all its faces.  A boundary vertex is one on an edge with exactly one face
(:func:`geomlab.mesh.boundary_vertices`), also on non-manifold meshes.
Vertices no face uses never move (every method, :func:`spectral` included:
its basis lives on the referenced vertices).

Guarantees
----------
A referenced vertex with zero dual area (all its faces degenerate) raises
``ValueError``.
Explicit methods detect divergence (coordinates growing beyond ``1e6``
times the mesh size) and raise ``ValueError`` naming the stability limit
instead of returning inf/NaN.

References
----------
M. Desbrun, M. Meyer, P. Schröder, A. H. Barr, "Implicit Fairing of Irregular
Meshes using Diffusion and Curvature Flow", SIGGRAPH 1999.
G. Taubin, "A Signal Processing Approach to Fair Surface Design", SIGGRAPH 1995.
B. Vallet, B. Lévy, "Spectral Geometry Processing with Manifold Harmonics", CGF 2008.
M. Botsch, L. Kobbelt, M. Pauly, P. Alliez, B. Lévy, *Polygon Mesh Processing*, 2010, ch. 4.
"""
from __future__ import annotations

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import connected_components

from ._validate import as_choice, as_indices, as_nonnegative_int, as_positive, check_mesh
from .laplacian import laplacian_and_mass, uniform_laplacian
from .linalg import SPDSolver

__all__ = [
    "explicit",
    "explicit_step_limit",
    "implicit",
    "ImplicitSmoother",
    "taubin",
    "spectral",
    "SpectralBasis",
    "optimize",
    "OptimizationSmoother",
    "fair",
]

_LAPLACIANS = ("cotan", "uniform", "intrinsic_delaunay")
_BOUNDARY = ("fixed", "free")
#: Divergence guard of the explicit schemes: |X| may not exceed this times the mesh size.
BLOWUP = 1e6


# ----------------------------------------------------------------------------- shared machinery

def _boundary_vertices(F, n):
    from .mesh import boundary_vertices
    return boundary_vertices(F, n_vertices=n)


class SmoothingOperator:
    """The operator every smoothing scheme here steps with: ``W = L_w`` (n, n), mass ``m`` (n,),
    and the free / fixed vertex split (§10.3).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
        Already validated (``check_mesh``).
    laplacian : {"cotan", "uniform", "intrinsic_delaunay"}
    boundary : {"fixed", "free"}
        ``"fixed"`` pins the boundary vertices; unreferenced vertices are always fixed.

    Attributes
    ----------
    W : (n, n) csr_matrix
        :math:`L_w` (cotangent or uniform weights).
    m : (n,) ndarray
        Vertex masses (1 on unreferenced vertices).
    fixed, used : (n,) bool
    free : (k,) int64
        The vertices that move.

    Shared with the chapter 10 widget (``geomlab.widgets.smoothing_widget``), which caches one
    per weight type.
    """

    def __init__(self, V, F, laplacian, boundary):
        as_choice(laplacian, _LAPLACIANS, name="laplacian")
        as_choice(boundary, _BOUNDARY, name="boundary")
        n = V.shape[0]
        if laplacian in ("cotan", "intrinsic_delaunay"):
            W, M = laplacian_and_mass(V, F, intrinsic_delaunay=laplacian == "intrinsic_delaunay")
            m = M.diagonal().copy()
        else:
            W = uniform_laplacian(F, n_vertices=n)
            m = -W.diagonal()
        used = np.zeros(n, dtype=bool)
        used[F.ravel()] = True
        bad = np.flatnonzero(used & ~(m > 0))
        if bad.size:
            raise ValueError(f"V, F: vertex/vertices {bad[:10].tolist()} have zero dual area "
                             "(every incident face is degenerate); expected non-degenerate faces around "
                             "each vertex (remove zero-area faces first)")
        fixed = ~used
        if boundary == "fixed":
            fixed |= _boundary_vertices(F, n)
        m[~used] = 1.0                                   # harmless: these rows are fixed
        self.W, self.m, self.n = W.tocsr(), m, n
        self.fixed = fixed
        self.used = used
        self.free = np.flatnonzero(~fixed)
        self.laplacian, self.boundary = laplacian, boundary
        self._Wff = None

    @property
    def Wff(self):
        if self._Wff is None:
            if self.free.size == self.n:                 # nothing fixed: no slicing
                self._Wff = self.W
            else:
                self._Wff = self.W[self.free][:, self.free].tocsr()
        return self._Wff

    def lambda_max(self) -> float:
        r"""Largest eigenvalue :math:`\lambda_{\max}` of :math:`-M^{-1}L_w` on the free vertices (§10.4.1).

        The explicit schemes are stable for steps up to :math:`2/\lambda_{\max}`
        (:func:`explicit_step_limit`); ``1e-300`` when nothing is free.
        """
        free = self.free
        if free.size == 0:
            return 1e-300
        s = 1.0 / np.sqrt(self.m[free])
        S = (sp.diags(s) @ (-self.Wff) @ sp.diags(s)).tocsr()
        if free.size < 200:
            return float(np.linalg.eigvalsh(S.toarray())[-1])
        return float(spla.eigsh(S, k=1, which="LA", tol=1e-6, v0=np.ones(free.size),
                                return_eigenvectors=False)[0])

    def apply_L(self, X):
        """``M^{-1} L_w X`` with rows of fixed vertices set to zero."""
        Y = (self.W @ X) / self.m[:, None]
        Y[self.fixed] = 0.0
        return Y


def _validate_mesh(V, F):
    V, F = check_mesh(V, F)
    return V, F


def diverged(X, scale) -> bool:
    """True when ``X`` has NaN/inf or a coordinate beyond ``BLOWUP * scale`` (an explicit scheme blew up)."""
    return not np.all(np.isfinite(X)) or np.abs(X).max() > BLOWUP * scale


def mesh_scale(V) -> float:
    """The size :func:`diverged` compares with: the larger of the bounding-box extent and max |coordinate|."""
    return max(float(np.ptp(V, axis=0).max()), float(np.abs(V).max()), 1e-300)


# ----------------------------------------------------------------------------- explicit

def explicit_step_limit(V, F, *, laplacian: str = "cotan", boundary: str = "fixed") -> float:
    r"""Largest stable step of :func:`explicit`: :math:`2 / \lambda_{\max}` (§10.4.1).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    laplacian : {"cotan", "uniform", "intrinsic_delaunay"}
    boundary : {"fixed", "free"}

    Returns
    -------
    h_max : float
        With :math:`\lambda_{\max}` the largest eigenvalue of :math:`-M^{-1}L_w`
        (restricted to the free vertices), the explicit update
        :math:`x \leftarrow (I + hL)x` is stable iff :math:`|1 - h\lambda| \le 1`
        for every eigenvalue, i.e. :math:`h \le 2/\lambda_{\max}`.  For the
        uniform operator :math:`\lambda_{\max} \le 2`, so ``h_max >= 1``.

    Raises
    ------
    ValueError
        Bad mesh, bad option, zero dual areas.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> h = explicit_step_limit(V, F, laplacian="uniform")
    >>> bool(1.0 <= h < 1.5)
    True
    """
    V, F = _validate_mesh(V, F)
    op = SmoothingOperator(V, F, laplacian, boundary)
    return 2.0 / op.lambda_max()


def explicit(V, F, *, step: float, iterations: int, laplacian: str = "cotan",
             boundary: str = "fixed", update_operator: bool = False) -> np.ndarray:
    r"""Explicit (forward Euler) Laplacian smoothing (§10.3, §10.4.1).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    step : float > 0
        Time step :math:`h` (the notes' :math:`\lambda\,dt`); units of
        length² for ``"cotan"``, dimensionless for ``"uniform"``.
    iterations : int >= 0
    laplacian : {"cotan", "uniform", "intrinsic_delaunay"}
    boundary : {"fixed", "free"}
    update_operator : bool
        Rebuild ``L`` at the current positions every iteration (mean-curvature flow).

    Returns
    -------
    X : (n, 3) ndarray
        :math:`x^{(t+1)} = x^{(t)} + h\,L x^{(t)}` applied ``iterations`` times.

    Raises
    ------
    ValueError
        Bad mesh, bad option, and **divergence**: when
        ``step`` exceeds the stability limit :math:`2/\lambda_{\max}`
        (:func:`explicit_step_limit`) the high frequencies grow like
        :math:`|1 - h\lambda_{\max}|^t`; once coordinates exceed
        ``BLOWUP`` times the mesh size the function raises instead of
        returning inf/NaN.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> X = explicit(V, F, step=0.5, iterations=10, laplacian="uniform")
    >>> bool(abs(X).max() < 1)                  # the sphere shrinks
    True
    """
    V, F = _validate_mesh(V, F)
    h = as_positive(step, name="step")
    it = as_nonnegative_int(iterations, name="iterations", maximum=1_000_000)
    op = SmoothingOperator(V, F, laplacian, boundary)
    scale = mesh_scale(V)
    X = V.copy()
    for t in range(it):
        if update_operator and t > 0:
            op = SmoothingOperator(X, F, laplacian, boundary)
        X += h * op.apply_L(X)
        if diverged(X, scale):
            lim = 2.0 / op.lambda_max()
            raise ValueError(f"step: {h:g} made the explicit scheme diverge at iteration {t + 1} "
                             f"(coordinates exceeded {BLOWUP:g} x the mesh size); expected step <= "
                             f"2/lambda_max = {lim:.4g} for this mesh")
    return X


def taubin(V, F, *, lam: float = 0.5, mu: float = -0.53, iterations: int = 10,
           laplacian: str = "uniform", boundary: str = "fixed") -> np.ndarray:
    r"""Taubin λ|μ smoothing: alternate a shrinking and an inflating step (§10.4.2).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    lam : float > 0
        Smoothing (shrinking) factor.
    mu : float < -lam
        Inflating factor; :math:`0 < \lambda < -\mu`.
    iterations : int >= 0
        Number of (λ, μ) pairs.
    laplacian : {"uniform", "cotan", "intrinsic_delaunay"}
        Default uniform as in Taubin's paper (then ``lam``, ``|mu|`` <= 1 are stable).
    boundary : {"fixed", "free"}

    Returns
    -------
    X : (n, 3) ndarray

    Raises
    ------
    ValueError
        Bad mesh, ``lam <= 0``, ``mu >= -lam``, bad option,
        divergence (as :func:`explicit`).

    Notes
    -----
    One pair multiplies the eigencomponent of frequency :math:`k` (eigenvalue of
    :math:`-L`) by :math:`f(k) = (1 - \lambda k)(1 - \mu k)`: :math:`f(0) = 1`,
    :math:`f > 1` slightly on the passband :math:`0 < k < k_{PB}`,
    :math:`k_{PB} = 1/\lambda + 1/\mu > 0`, and :math:`|f| < 1` above, so low
    frequencies (the shape, its volume) are kept and noise is damped.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> X = taubin(V, F, iterations=10)
    >>> bool(abs(np.linalg.norm(X, axis=1).mean() - 1) < 0.02)   # almost no shrinkage
    True
    """
    V, F = _validate_mesh(V, F)
    lam = as_positive(lam, name="lam")
    if not (isinstance(mu, (int, float, np.floating, np.integer)) and not isinstance(mu, bool)
            and np.isfinite(mu)):
        raise ValueError(f"mu: expected a finite real number, got {mu!r}")
    mu = float(mu)
    if not mu < -lam:
        raise ValueError(f"mu: got {mu}; expected mu < -lam = {-lam} (0 < lam < -mu inflates "
                         "back what lam shrinks)")
    it = as_nonnegative_int(iterations, name="iterations", maximum=1_000_000)
    op = SmoothingOperator(V, F, laplacian, boundary)
    scale = mesh_scale(V)
    X = V.copy()
    for t in range(it):
        X += lam * op.apply_L(X)
        X += mu * op.apply_L(X)
        if diverged(X, scale):
            lim = 2.0 / op.lambda_max()
            raise ValueError(f"lam, mu: ({lam:g}, {mu:g}) made Taubin smoothing diverge at iteration "
                             f"{t + 1}; expected lam and |mu| <= 2/lambda_max = {lim:.4g}")
    return X


# ----------------------------------------------------------------------------- implicit

class ImplicitSmoother:
    r"""Backward-Euler diffusion with a factorization kept for repeated steps (§10.4).

    Parameters
    ----------
    V : (n, 3) ndarray of float
        The mesh on which the operator is built (and the default start).
    F : (m, 3) ndarray of int
    dt : float > 0
        Time step (length² for "cotan"; any size is stable).
    laplacian : {"cotan", "uniform", "intrinsic_delaunay"}
    boundary : {"fixed", "free"}
    solver : {"cholesky", "cg"}
        "cholesky": factorize :math:`M - dt\,L_w` once (the compiled LDL^T of
        :mod:`geomlab.sparse_ldl`, else SuperLU) — best for many steps.  "cg": Jacobi-preconditioned
        conjugate gradient warm-started from the current positions — best for
        a single step on a large mesh; falls back to the factorization when it
        does not converge within 2000 iterations.

    Notes
    -----
    :math:`(M - dt\,L_w)\,x^{(t+1)} = M x^{(t)}`, symmetric positive definite,
    unconditionally stable (every eigencomponent is multiplied by
    :math:`1/(1 + dt\,\lambda) \in (0, 1]`).  Fixed vertices are moved to the
    right-hand side.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> s = ImplicitSmoother(V, F, dt=1e3)
    >>> X = s.step(V)
    >>> bool(np.linalg.norm(X - X.mean(0), axis=1).max() < 0.05)   # collapses, no blow-up
    True
    """

    def __init__(self, V, F, *, dt: float, laplacian: str = "cotan", boundary: str = "fixed",
                 solver: str = "cholesky"):
        V, F = _validate_mesh(V, F)
        self.dt = as_positive(dt, name="dt")
        as_choice(solver, ("cholesky", "cg"), name="solver")
        self.V, self.F = V, F
        self.op = SmoothingOperator(V, F, laplacian, boundary)
        op = self.op
        free = op.free
        fixedi = np.flatnonzero(op.fixed)
        self._Wfc = op.W[free][:, fixedi].tocsr() if fixedi.size else sp.csr_matrix((free.size, 0))
        A = (sp.diags(op.m[free]) - self.dt * op.Wff).tocsr()
        self._solver = SPDSolver(A, method=solver) if free.size else None

    def step(self, X=None) -> np.ndarray:
        """One backward-Euler step from positions ``X`` (n, 3) (default: the input ``V``)."""
        X = self.V if X is None else _check_positions(X, self.V.shape[0])
        op = self.op
        Y = X.copy()
        if self._solver is None:
            return Y
        free = op.free
        rhs = op.m[free, None] * X[free]
        if self._Wfc.shape[1]:
            rhs += self.dt * (self._Wfc @ X[op.fixed])
        Y[free] = self._solver.solve(rhs, x0=X[free])
        return Y

    def run(self, X=None, iterations: int = 1) -> np.ndarray:
        """``iterations`` steps from ``X``."""
        it = as_nonnegative_int(iterations, name="iterations", maximum=100_000)
        X = self.V.copy() if X is None else _check_positions(X, self.V.shape[0])
        for _ in range(it):
            X = self.step(X)
        return X


def _check_positions(X, n):
    from ._validate import as_points
    X = as_points(X, name="X", dim=3)
    if X.shape[0] != n:
        raise ValueError(f"X: has {X.shape[0]} rows; expected {n} (one per vertex)")
    return X


def implicit(V, F, *, dt: float, iterations: int = 1, laplacian: str = "cotan",
             boundary: str = "fixed", update_operator: bool = False, solver: str = "auto") -> np.ndarray:
    r"""Implicit (backward Euler) smoothing / mean-curvature flow (§10.4, Desbrun et al. 1999).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    dt : float > 0
        Time step; stable for any size (huge ``dt`` collapses the mesh towards
        its centroid — a point for closed meshes — without blowing up).
    iterations : int >= 0
    laplacian : {"cotan", "uniform", "intrinsic_delaunay"}
    boundary : {"fixed", "free"}
    update_operator : bool
        Rebuild and refactorize ``L_w`` and ``M`` at every step (true
        mean-curvature flow); default False (one factorization).
    solver : {"auto", "cholesky", "cg"}
        "auto": warm-started CG for a single step, Cholesky for several.

    Returns
    -------
    X : (n, 3) ndarray
        :math:`(M - dt\,L_w)\,x^{(t+1)} = M x^{(t)}` iterated.

    Raises
    ------
    ValueError
        Bad mesh, bad ``dt``/``iterations``/option, zero dual areas.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(3)
    >>> X = implicit(V, F, dt=1e-3, iterations=2)
    >>> bool(0.99 < np.linalg.norm(X, axis=1).mean() < 1.0)
    True
    """
    V, F = _validate_mesh(V, F)
    as_positive(dt, name="dt")
    it = as_nonnegative_int(iterations, name="iterations", maximum=100_000)
    as_choice(solver, ("auto", "cholesky", "cg"), name="solver")
    if solver == "auto":
        solver = "cg" if (it <= 1 or update_operator) else "cholesky"
    X = V.copy()
    if it == 0:
        SmoothingOperator(V, F, laplacian, boundary)              # validate anyway
        return X
    s = ImplicitSmoother(V, F, dt=dt, laplacian=laplacian, boundary=boundary, solver=solver)
    for t in range(it):
        if update_operator and t > 0:
            s = ImplicitSmoother(X, F, dt=dt, laplacian=laplacian, boundary=boundary, solver=solver)
        X = s.step(X)
    return X


# ----------------------------------------------------------------------------- spectral

class SpectralBasis:
    r"""The first ``k_max`` manifold harmonics :math:`-L_w\phi = \lambda M\phi` (§10.6–10.7).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    k_max : int, 1 <= k_max <= number of referenced vertices
        Number of eigenpairs (smallest eigenvalues) to compute.
    laplacian : {"cotan", "uniform", "intrinsic_delaunay"}

    Attributes
    ----------
    eigenvalues : (k_max,) ndarray, ascending, >= 0 (the first is ~0: constants)
    basis : (n, k_max) ndarray, M-orthonormal: ``basis.T @ M @ basis = I``;
        rows of unreferenced vertices are 0 (the basis lives on the referenced ones)
    coefficients : (k_max, 3) ndarray, ``basis.T @ M @ V`` (the "Fourier
        coefficients" of the coordinates)

    Notes
    -----
    Unreferenced vertices carry no mass and no stiffness; they are left out
    of the eigenproblem and :meth:`reconstruct` / :meth:`filter` return
    them at their input positions.  Non-manifold meshes need no special
    care (``L_w`` and ``M`` are sums over faces).

    Dense generalized ``eigh`` when ``n <= 2000`` or ``k_max >= n - 1`` (all
    eigenvectors); otherwise ARPACK ``eigsh`` in shift-invert mode around a
    slightly negative shift, on the symmetric form :math:`M^{-1/2} K M^{-1/2}`.  Boundary: natural (Neumann) condition.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(1)
    >>> B = SpectralBasis(V, F, len(V))
    >>> bool(np.allclose(B.reconstruct(len(V)), V))   # all eigenvectors: exact
    True
    """

    def __init__(self, V, F, k_max: int, *, laplacian: str = "cotan"):
        V, F = _validate_mesh(V, F)
        op = SmoothingOperator(V, F, laplacian, "free")
        used = op.used
        self._keep = None if used.all() else np.flatnonzero(used)
        n = int(used.sum())
        k_max = as_nonnegative_int(k_max, name="k_max", minimum=1, maximum=n)
        self.V, self.F, self.k_max, self.laplacian = V, F, k_max, laplacian
        K, m = -op.W, op.m
        if self._keep is not None:
            K, m = K[self._keep][:, self._keep].tocsr(), m[self._keep]
        Vu = V if self._keep is None else V[self._keep]
        if n <= 2000 or k_max >= n - 1:
            lam, phi = sla.eigh(K.toarray(), np.diag(m))
            lam, phi = lam[:k_max], phi[:, :k_max]
        else:
            # symmetric standard form S = M^-1/2 K M^-1/2, psi = M^1/2 phi (cheaper ARPACK iterations)
            s = 1.0 / np.sqrt(m)
            Sm = (sp.diags(s) @ K @ sp.diags(s)).tocsr()
            sigma = -1e-6 * float(np.mean(Sm.diagonal()))
            chol = SPDSolver((Sm - sigma * sp.eye(n)).tocsr(), method="cholesky")
            OPinv = spla.LinearOperator((n, n), matvec=chol.solve, dtype=np.float64)
            lam, psi = spla.eigsh(Sm, k=k_max, sigma=sigma, which="LM", OPinv=OPinv, v0=np.ones(n))
            order = np.argsort(lam)
            lam, phi = lam[order], s[:, None] * psi[:, order]
        self.eigenvalues = np.maximum(lam, 0.0)
        self.coefficients = phi.T @ (m[:, None] * Vu)
        if self._keep is None:
            self.basis, self.mass = phi, m
        else:                                            # scatter: unreferenced rows 0, mass 0
            self.basis = np.zeros((V.shape[0], k_max))
            self.basis[self._keep] = phi
            self.mass = np.zeros(V.shape[0])
            self.mass[self._keep] = m

    def _positions(self, X):
        """Rows of unreferenced vertices back at their input positions."""
        if self._keep is not None:
            Y = self.V.copy()
            Y[self._keep] = X[self._keep]
            return Y
        return X

    def reconstruct(self, k: int) -> np.ndarray:
        """Positions rebuilt from the first ``k`` eigenvectors, (n, 3): ``basis[:, :k] @ coefficients[:k]``.

        Unreferenced vertices keep their input positions.
        """
        k = as_nonnegative_int(k, name="k", minimum=1, maximum=self.k_max)
        return self._positions(self.basis[:, :k] @ self.coefficients[:k])

    def filter(self, gains) -> np.ndarray:
        """Positions with coefficient ``i`` multiplied by ``gains[i]`` (k_max,), (n, 3).

        Unreferenced vertices keep their input positions.
        """
        from ._validate import as_field
        g = as_field(gains, self.k_max, name="gains")
        return self._positions(self.basis @ (g[:, None] * self.coefficients))


def spectral(V, F, *, k: int, laplacian: str = "cotan") -> np.ndarray:
    r"""Low-pass spectral filter: keep the first ``k`` manifold harmonics (§10.7).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    k : int, 1 <= k <= number of referenced vertices
    laplacian : {"cotan", "uniform", "intrinsic_delaunay"}

    Returns
    -------
    X : (n, 3) ndarray
        :math:`X = \Phi_k \Phi_k^T M V` (M-orthogonal projection onto the span
        of the first k eigenvectors); ``k = n`` returns ``V``; ``k = 1`` the
        centroid (area-weighted) at every vertex of a connected mesh.
        Unreferenced vertices stay where they are.

    Raises
    ------
    ValueError
        Bad mesh, ``k`` out of range (more than the referenced vertices).

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> X = spectral(V, F, k=1)
    >>> bool(np.allclose(X, X[0]) and np.allclose(X[0], 0, atol=1e-12))
    True
    """
    return SpectralBasis(V, F, k, laplacian=laplacian).reconstruct(k)


# ----------------------------------------------------------------------------- optimization

def _energy_matrix(op, order):
    """PSD ``K_order = (-W) (M^{-1} (-W))^{order-1}`` (membrane, thin plate, minimum variation)."""
    K = -op.W
    Minv = sp.diags(1.0 / op.m)
    for _ in range(order - 1):
        K = (K @ Minv @ (-op.W)).tocsr()
    return K.tocsr()


class OptimizationSmoother:
    r"""Smoothing as optimization (§10.5), factorizations cached per weight.

    Minimizes :math:`\int_S \|\Delta x\|^2 + w\,\|x - p\|^2` (``order=2``; with
    ``order=1`` the membrane energy :math:`\int\|\nabla x\|^2` replaces the
    first term):

    .. math:: (K + w M)\,x = w M p, \quad K_1 = -L_w,\; K_2 = L_w M^{-1} L_w .

    Parameters
    ----------
    V : (n, 3) ndarray of float
        The noisy positions ``p``.
    F : (m, 3) ndarray of int
    order : {1, 2}
    laplacian : {"cotan", "uniform", "intrinsic_delaunay"}
    boundary : {"fixed", "free"}

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> s = OptimizationSmoother(V, F)
    >>> bool(np.allclose(s.solve(1e12), V, atol=1e-6))      # huge weight: stay at p
    True
    """

    def __init__(self, V, F, *, order: int = 2, laplacian: str = "cotan", boundary: str = "fixed"):
        V, F = _validate_mesh(V, F)
        self.order = as_nonnegative_int(order, name="order", minimum=1, maximum=2)
        self.V, self.F = V, F
        self.op = SmoothingOperator(V, F, laplacian, boundary)
        K = _energy_matrix(self.op, self.order)
        free, fixedi = self.op.free, np.flatnonzero(self.op.fixed)
        self._Kff = K[free][:, free].tocsr()
        self._Kfc = K[free][:, fixedi].tocsr()
        self._cache = {}

    def solve(self, weight: float) -> np.ndarray:
        """Minimizer for data weight ``weight`` > 0 (units length^-4 for order 2, length^-2 for order 1)."""
        w = as_positive(weight, name="weight")
        op, V = self.op, self.V
        X = V.copy()
        free = op.free
        if free.size == 0:
            return X
        if w not in self._cache:
            if len(self._cache) >= 8:
                self._cache.pop(next(iter(self._cache)))
            self._cache[w] = SPDSolver(self._Kff + w * sp.diags(op.m[free]), method="cholesky")
        rhs = w * op.m[free, None] * V[free]
        if self._Kfc.shape[1]:
            rhs -= self._Kfc @ V[op.fixed]
        X[free] = self._cache[w].solve(rhs)
        return X


def optimize(V, F, *, weight: float, order: int = 2, laplacian: str = "cotan",
             boundary: str = "fixed") -> np.ndarray:
    r"""Smoothing as optimization: :math:`\min_x \int\|\Delta x\|^2 + w\|x - p\|^2` (§10.5).

    Parameters
    ----------
    V : (n, 3) ndarray of float
    F : (m, 3) ndarray of int
    weight : float > 0
        Data weight ``w`` (like :math:`1/\lambda`): large stays close to ``V``.
    order : {1, 2}
        1: membrane :math:`\int\|\nabla x\|^2` (= one implicit step with dt = 1/w);
        2: the notes' :math:`\int\|\Delta x\|^2`.
    laplacian : {"cotan", "uniform", "intrinsic_delaunay"}
    boundary : {"fixed", "free"}

    Returns
    -------
    X : (n, 3) ndarray

    Raises
    ------
    ValueError
        Bad mesh, ``weight <= 0``, bad ``order``/option.

    Notes
    -----
    Discretely :math:`E(x) = x^T K x + w (x-p)^T M (x-p)` with
    :math:`K_2 = L_w M^{-1} L_w` (:math:`\int\|\Delta x\|^2 \approx \sum_i A_i \|(M^{-1}L_w x)_i\|^2`);
    setting the gradient to zero gives :math:`(K + wM)x = wMp` (SPD).

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> X = optimize(V, F, weight=1.0, order=1)
    >>> bool(np.allclose(X, implicit(V, F, dt=1.0)))
    True
    """
    return OptimizationSmoother(V, F, order=order, laplacian=laplacian, boundary=boundary).solve(weight)


# ----------------------------------------------------------------------------- fairing

def fair(V, F, fixed, *, order: int = 2, laplacian: str = "cotan") -> np.ndarray:
    r"""Fairing: the smoothest surface through fixed vertices (§10.8).

    Parameters
    ----------
    V : (n, 3) ndarray of float
        Positions; those of ``fixed`` are kept exactly, the others are
        recomputed (their input positions only enter through the operator,
        built on the input mesh).
    F : (m, 3) ndarray of int
    fixed : (k,) array_like of int or (n,) bool mask, k >= 1
    order : {1, 2, 3}
        1: membrane, :math:`\Delta x = 0` (minimal-area-like, C0 at the
        fixed region); 2: thin plate, :math:`\Delta^2 x = 0` (C1, the usual
        hole-filling choice); 3: minimum variation, :math:`\Delta^3 x = 0` (C2).
    laplacian : {"cotan", "uniform", "intrinsic_delaunay"}
        "uniform" ignores the input geometry of the free region (useful when
        it is garbage, e.g. a flattened or spiky patch).

    Returns
    -------
    X : (n, 3) ndarray
        ``X[fixed] == V[fixed]`` bit for bit.

    Raises
    ------
    ValueError
        Bad mesh, empty or out-of-range ``fixed``, bad ``order``,
        a connected component without fixed vertices (no unique solution).

    Notes
    -----
    Minimizes :math:`x^T K_k x` over the free vertices,
    :math:`K_k = (-L_w)(M^{-1}(-L_w))^{k-1}`:
    :math:`(K_k)_{FF}\,x_F = -(K_k)_{FC}\,x_C`.  Free boundary vertices get
    the natural boundary condition.

    References
    ----------
    Botsch et al., *Polygon Mesh Processing*, 2010, §4.3.

    Examples
    --------
    >>> from geomlab.meshgen import icosphere
    >>> V, F = icosphere(2)
    >>> far = np.flatnonzero(V[:, 2] < 0.5)
    >>> X = fair(V, F, far, order=2)
    >>> bool(np.array_equal(X[far], V[far]))
    True
    """
    V, F = _validate_mesh(V, F)
    order = as_nonnegative_int(order, name="order", minimum=1, maximum=3)
    fixed = as_indices(fixed, V.shape[0], name="fixed")
    op = SmoothingOperator(V, F, laplacian, "free")
    mask = op.fixed.copy()                              # unreferenced vertices stay too
    mask[fixed] = True
    free = np.flatnonzero(~mask)
    X = V.copy()
    if free.size == 0:
        return X
    ncomp, lab = connected_components(op.W, directed=False)
    has = np.zeros(ncomp, dtype=bool)
    has[lab[fixed]] = True
    if not has[lab[free]].all():
        v = int(free[np.flatnonzero(~has[lab[free]])[0]])
        raise ValueError(f"fixed: the connected component of vertex {v} has no fixed vertex; "
                         "expected at least one fixed vertex per component")
    K = _energy_matrix(op, order)
    fixedi = np.flatnonzero(mask)
    rhs = -(K[free][:, fixedi] @ V[fixedi])
    X[free] = SPDSolver(K[free][:, free], method="cholesky").solve(rhs)
    return X
