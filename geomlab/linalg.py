"""Sparse linear solvers shared by smoothing, fairing, parametrization, deformation and the heat method.

One class, :class:`SPDSolver`, keeps the factorization of a symmetric (or complex
Hermitian) positive definite matrix so that repeated solves (slider events, several sources) cost
two triangular solves.

What the solver checks (so that a wrong system fails loudly instead of
returning a wrong answer):

* ``A``: a real (or complex) square sparse/dense matrix with finite entries, symmetric
  (Hermitian, ``A = A^H``, when complex)
  within the relative tolerance ``symmetry_rtol`` (``max|A - A^T| <=
  symmetry_rtol * max|A|``, default ``1e-10``: exact assembly and products such
  as ``L^T M^{-1} L`` pass, a transposed or one-sided modification does not),
  with a positive diagonal (necessary for positive definiteness);
* positive definiteness: the Cholesky factorization fails on an indefinite or
  singular matrix; the CG iteration raises as soon as a search direction has
  ``p^T A p <= 0`` and falls back to the factorization (which checks) when it
  has not converged after ``maxiter`` iterations;
* ``B`` (and ``x0``): real, finite, with ``n`` rows; the solution is finite.
"""
from __future__ import annotations


import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ._validate import as_choice, as_nonnegative_int, as_positive
from .accel import compiled, cores, numba_available, thread_pool
from .sparse_ldl import NotPositiveDefinite, SymbolicLDL, canonical_csr, ldl_factorize

__all__ = ["SPDSolver", "cholesky_analysis", "spd_solvers"]

_HINT = ("typical causes are unreferenced (isolated) vertices or a disconnected system without constraints")


class SPDSolver:
    """Solve ``A x = b`` for a fixed sparse SPD matrix; sparse ``LDL^T`` or warm-started PCG.

    ``method="cholesky"`` factorizes once: the compiled :math:`LDL^T` of
    :mod:`geomlab.sparse_ldl` when numba is installed (``backend == "ldl"``), else
    SuperLU (``"scipy-splu"``); ``"cg"`` runs a Jacobi-preconditioned conjugate
    gradient on all right-hand sides at once, warm-started from ``x0``, and
    falls back to the factorization if it has not converged after ``maxiter``.

    Parameters
    ----------
    A : (n, n) sparse matrix or array_like, symmetric positive definite
        Or complex Hermitian positive definite (``A = A^H``; then every ``A_ij - A_ji`` below
        reads ``A_ij - conj(A_ji)``, and right-hand sides may be complex): the real
        :math:`2n \times 2n` form ``[[Re A, -Im A], [Im A, Re A]]`` of such a system (the conformal
        energy of :func:`geomlab.parametrization.lscm`) costs about twice as much to factorize.
    method : {"cholesky", "cg"}
    rtol : float, relative residual of the CG iteration
    maxiter : int, CG iterations before falling back to the factorization
    symmetry_rtol : float
        Accepted asymmetry relative to the largest entry,
        ``max|A - A^T| <= symmetry_rtol * max|A|``.
    analysis : geomlab.sparse_ldl.SymbolicLDL, optional
        The ordering and symbolic analysis of ``A``'s sparsity pattern, to reuse (another
        solver's :attr:`analysis`, or its :meth:`~geomlab.sparse_ldl.SymbolicLDL.submatrix`):
        matrices of one pattern then share one fill-reducing ordering.  Ignored by the SuperLU
        fallback.

    Attributes
    ----------
    backend : {"ldl", "scipy-splu"} or None (CG that has not needed the factorization)
    analysis : SymbolicLDL or None, of the ``"ldl"`` backend.

    Raises
    ------
    ValueError
        ``A`` not real or complex, not square, not finite, not symmetric (the message gives
        the largest ``|A_ij - A_ji|``), with a non-positive diagonal entry, or not
        positive definite (the factorization fails, or CG meets ``p^T A p <= 0``);
        in :meth:`solve`: ``B`` / ``x0`` of the wrong size or not finite.

    Examples
    --------
    >>> import scipy.sparse as sp
    >>> A = sp.csr_matrix([[4.0, 1.0], [1.0, 3.0]])
    >>> SPDSolver(A).solve(np.array([1.0, 2.0])).round(6)
    array([0.090909, 0.636364])
    >>> SPDSolver(sp.csr_matrix([[4.0, 1.0], [0.0, 3.0]]))
    Traceback (most recent call last):
        ...
    ValueError: A: not symmetric: max |A_ij - A_ji| = 1 at (0, 1), relative 0.25 > symmetry_rtol 1e-10; expected a symmetric positive definite matrix
    """

    def __init__(self, A, *, method: str = "cholesky", rtol: float = 1e-9, maxiter: int = 2000,
                 symmetry_rtol: float = 1e-10, analysis=None):
        as_choice(method, ("cholesky", "cg"), name="method")
        self.rtol = as_positive(rtol, name="rtol")
        self.maxiter = as_nonnegative_int(maxiter, name="maxiter", minimum=1)
        symmetry_rtol = as_positive(symmetry_rtol, name="symmetry_rtol", allow_zero=True)
        if not sp.issparse(A):
            A = np.asarray(A)
            if A.ndim != 2:
                raise ValueError(f"A: expected a square matrix, got an array of shape {A.shape}")
        if A.dtype.kind not in "iufc":
            raise ValueError(f"A: expected a real or complex matrix, got dtype {A.dtype}")
        self.A = canonical_csr(A)                        # sorted indices, duplicates summed: one pattern per matrix
        self._complex = np.iscomplexobj(self.A.data)
        n = self.A.shape[0]
        if not np.all(np.isfinite(self.A.data)):
            raise ValueError("A: contains NaN or inf entries; expected a finite matrix")
        self.backend = None
        self.method = method
        self._chol = None
        self.analysis = None
        if analysis is not None and not isinstance(analysis, SymbolicLDL):
            raise ValueError(f"analysis: expected a geomlab.sparse_ldl.SymbolicLDL, got {type(analysis).__name__}")
        self._analysis = analysis
        self.n = n
        if n == 0:
            self._dinv = np.zeros(0)
            return
        amax = float(np.abs(self.A.data).max()) if self.A.nnz else 0.0
        if not self._symmetric_fast(symmetry_rtol * amax):
            self._check_symmetry(amax, symmetry_rtol)
        d = self.A.diagonal().real                       # (Hermitian: the imaginary parts were checked)
        if not np.all(d > 0):
            i = int(np.flatnonzero(~(d > 0))[0])
            raise ValueError(f"A: diagonal entry A[{i}, {i}] = {d[i]:.3g} is not positive, so the {n}x{n} matrix "
                             f"is not positive definite; {_HINT}")
        self._dinv = 1.0 / d
        if method == "cholesky":
            self._factorize()

    def _symmetric_fast(self, tol):
        """True if ``A`` (canonical CSR) has the pattern of its transpose and ``max|A - A^T| <= tol``.

        False only means "undecided" (another pattern, non-canonical storage, or an entry above
        ``tol``): :meth:`_check_symmetry` then decides and names the worst entry.  For a canonical
        matrix with a symmetric pattern the two compute the same ``max|A_ij - A_ji|``.
        """
        A = self.A
        if not A.has_canonical_format:
            return False
        if numba_available():                             # the same test without building A^T
            symmetric, defect = compiled(_hermitian_defect)(A.shape[0], A.indptr, A.indices, A.data)
            return bool(symmetric) and defect <= tol
        AT = A.T.tocsr()                                   # canonical: sorted indices, no duplicates
        if not (np.array_equal(AT.indptr, A.indptr) and np.array_equal(AT.indices, A.indices)):
            return False
        return not A.nnz or float(np.abs(A.data - AT.data.conj()).max()) <= tol

    def _check_symmetry(self, amax, symmetry_rtol):
        asym = abs(self.A - self.A.T.conj()).tocoo()
        if asym.nnz:
            k = int(np.argmax(asym.data))
            worst = float(asym.data[k])
            if worst > symmetry_rtol * amax:
                kind = ("Hermitian: max |A_ij - conj(A_ji)|" if np.iscomplexobj(self.A.data)
                        else "symmetric: max |A_ij - A_ji|")
                raise ValueError(f"A: not {kind} = {worst:.3g} at ({asym.row[k]}, {asym.col[k]}), "
                                 f"relative {worst / amax:.3g} > symmetry_rtol {symmetry_rtol:g}; "
                                 "expected a symmetric positive definite matrix")

    def _factorize(self):
        n = self.A.shape[0]
        if not numba_available():                        # no accel extra: tests/test_fallbacks.py (hidden pass)
            # symmetric mode, no pivoting: LU = P A P^T with U's diagonal the pivots of LDL^T, all > 0
            # exactly when A is positive definite (a row exchange means a zero pivot: not definite either)
            try:
                lu = spla.splu(self.A.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                               options={"SymmetricMode": True})
            except RuntimeError as exc:
                raise ValueError(f"A: the {n}x{n} matrix is singular ({exc}); {_HINT}") from None
            pivots = lu.U.diagonal()
            if not np.array_equal(lu.perm_r, lu.perm_c) or not np.all(pivots.real > 0):
                raise ValueError(f"A: the {n}x{n} matrix is not positive definite (a pivot of its LDL^T "
                                 f"factorization is {pivots.real.min():.3g}); {_HINT}")
            self._chol = lambda B: lu.solve(B)
            self.backend = "scipy-splu"
            return
        try:
            analysis = self._analysis if self._analysis is not None else SymbolicLDL(self.A)
            factor = ldl_factorize(self.A, analysis)        # (a ValueError for another pattern's analysis)
        except NotPositiveDefinite as exc:
            raise ValueError(f"A: {exc}; {_HINT}") from None
        self.analysis = analysis
        self.backend = "ldl"
        self._chol = factor.solve

    def _as_rhs(self, B, name):
        try:
            B = np.asarray(B)
        except Exception as exc:                          # ragged lists
            raise ValueError(f"{name}: could not convert to an array ({exc}); expected ({self.n},) or ({self.n}, k)") from None
        kinds, what = ("iufc", "a real or complex") if self._complex else ("iuf", "a real")
        if B.dtype.kind not in kinds:
            raise ValueError(f"{name}: expected {what} array of shape ({self.n},) or ({self.n}, k), got dtype {B.dtype}")
        if B.ndim not in (1, 2) or B.shape[0] != self.n:
            raise ValueError(f"{name}: expected shape ({self.n},) or ({self.n}, k) for the {self.n}x{self.n} "
                             f"matrix, got shape {B.shape}")
        B = np.asarray(B, dtype=np.complex128 if self._complex else np.float64)
        if not np.all(np.isfinite(B)):
            raise ValueError(f"{name}: contains NaN or inf; expected finite values")
        return B

    def solve(self, B, x0=None):
        """Solve ``A X = B``; ``B`` of shape (n,) or (n, k), ``x0`` (same shape) warm-starts CG.

        Returns
        -------
        X : ndarray of B's shape, finite.

        Raises
        ------
        ValueError
            ``B`` or ``x0`` not real, of the wrong shape or not finite; ``A`` found
            not positive definite; a non-finite solution (numerically singular ``A``).
        """
        B = self._as_rhs(B, "B")
        if x0 is not None:
            x0 = self._as_rhs(x0, "x0")
            if x0.shape != B.shape:
                raise ValueError(f"x0: expected the shape of B {B.shape}, got shape {x0.shape}")
        if self.n == 0:
            return np.zeros_like(B)
        X = None
        if self.method == "cg":
            # the iteration is linear in B: scale it to max 1 so that residual norms cannot overflow
            scale = float(np.abs(B).max()) or 1.0
            Xc, ok = self._pcg(B.reshape(self.n, -1) / scale,
                               None if x0 is None else x0.reshape(self.n, -1) / scale)
            if ok:
                X = Xc.reshape(B.shape) * scale
            elif self._chol is None:
                self._factorize()
        if X is None:
            X = self._chol(B)
        if not np.all(np.isfinite(X)):
            raise ValueError(f"A: the solve produced NaN or inf, the {self.n}x{self.n} matrix is numerically "
                             f"singular; {_HINT}")
        return X

    def _pcg(self, B, X):
        A, dinv = self.A, self._dinv[:, None]
        X = np.zeros_like(B) if X is None else np.array(X, dtype=B.dtype)
        R = B - A @ X
        bn = np.linalg.norm(B, axis=0)
        tol = self.rtol * np.where(bn > 0, bn, 1.0)
        Z = dinv * R
        P = Z.copy()
        rz = _columnwise_inner(R, Z)
        for it in range(self.maxiter):
            active = np.linalg.norm(R, axis=0) > tol
            if not np.any(active):
                return X, True
            AP = A @ P
            pap = _columnwise_inner(P, AP)
            bad = active & (pap <= 0) & np.any(P != 0, axis=0)
            if np.any(bad):
                j = int(np.flatnonzero(bad)[0])
                raise ValueError(f"A: not positive definite: conjugate gradient found a direction p with "
                                 f"p^T A p = {pap[j]:.3g} <= 0 (iteration {it}, right-hand side {j}); "
                                 "expected a symmetric positive definite matrix")
            alpha = np.divide(rz, pap, out=np.zeros_like(rz), where=active & (pap > 0))
            X += alpha * P
            R -= alpha * AP
            Z = dinv * R
            rz_new = _columnwise_inner(R, Z)
            beta = np.divide(rz_new, rz, out=np.zeros_like(rz), where=rz > 0)
            P = Z + beta * P
            rz = rz_new
        return X, bool(np.all(np.linalg.norm(R, axis=0) <= tol))


def _hermitian_defect(n, indptr, indices, data):
    """``(pattern symmetric, max |a_ij - conj(a_ji)|)`` of a canonical CSR matrix, by a binary search
    of every entry's mirror in its (sorted) row: what ``A - A^H`` of the transposed matrix gives,
    without building it (a compiled kernel; :meth:`SPDSolver._symmetric_fast` uses ``A.T``
    without numba, and a test checks that the two agree)."""
    worst = 0.0
    upper = 0
    lower = 0
    for r in range(n):
        for q in range(indptr[r], indptr[r + 1]):
            c = indices[q]
            if c < r:
                lower += 1
                continue
            if c == r:
                d = abs(data[q] - data[q].conjugate())
                if d > worst:
                    worst = d
                continue
            lo = indptr[c]                                # find (c, r) in row c
            hi = indptr[c + 1]
            while lo < hi:
                mid = (lo + hi) // 2
                if indices[mid] < r:
                    lo = mid + 1
                else:
                    hi = mid
            if lo == indptr[c + 1] or indices[lo] != r:
                return False, 0.0
            upper += 1
            d = abs(data[q] - data[lo].conjugate())
            if d > worst:
                worst = d
    return upper == lower, worst


def _columnwise_inner(X, Y):
    """``x_j^T y_j`` for every column j; ``Re(x_j^H y_j)`` for complex columns (Hermitian CG)."""
    if np.iscomplexobj(X):
        return np.einsum("ij,ij->j", X.conj(), Y).real
    return np.einsum("ij,ij->j", X, Y)


def cholesky_analysis(A):
    """The ordering and symbolic analysis that :class:`SPDSolver` would compute for ``A``, to share.

    Returns a :class:`geomlab.sparse_ldl.SymbolicLDL` of ``A``'s pattern, or None without numba
    (the SuperLU fallback orders every matrix itself).  Pass it as ``SPDSolver(B, analysis=...)``
    for every ``B`` with the same pattern, or its ``submatrix(keep, B)`` for a principal block.
    """
    return SymbolicLDL(A) if numba_available() else None


def spd_solvers(matrices, *, analyses=None, threads: int | None = None) -> list:
    """``[SPDSolver(A, analysis=a) for A, a in zip(matrices, analyses)]``, factorized side by side.

    The compiled factorization releases the GIL, so on a machine with several cores the
    heat method's two or three matrices are factorized at the same time; each solver is the
    one that would be built alone (bit for bit).  ``threads`` defaults to
    ``min(len(matrices), geomlab.accel.cores())``; 1 builds them one after the other.
    """
    matrices = list(matrices)
    analyses = [None] * len(matrices) if analyses is None else list(analyses)
    if len(analyses) != len(matrices):
        raise ValueError(f"analyses: expected one per matrix ({len(matrices)}), got {len(analyses)}")
    workers = min(len(matrices), cores()) if threads is None else \
        as_nonnegative_int(threads, name="threads", minimum=1)
    if workers <= 1 or len(matrices) <= 1:
        return [SPDSolver(A, analysis=a) for A, a in zip(matrices, analyses)]
    # the first matrix in this thread, the others in the shared pool (threads are started once)
    futures = [thread_pool(workers - 1).submit(SPDSolver, A, analysis=a) for A, a in zip(matrices[1:], analyses[1:])]
    first = SPDSolver(matrices[0], analysis=analyses[0])
    return [first] + [f.result() for f in futures]


