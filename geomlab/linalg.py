"""Sparse linear solvers shared by smoothing, fairing, parametrization, deformation and the heat method.

One class, :class:`SPDSolver`, keeps the factorization of a symmetric positive
definite matrix so that repeated solves (slider events, several sources) cost
two triangular solves.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ._validate import as_choice

__all__ = ["SPDSolver"]


class SPDSolver:
    """Solve ``A x = b`` for a fixed sparse SPD matrix; Cholesky (cholespy) or warm-started PCG.

    ``method="cholesky"`` factorizes once (cholespy's sparse Cholesky when it is
    installed, else SuperLU); ``"cg"`` runs a Jacobi-preconditioned conjugate
    gradient on all right-hand sides at once, warm-started from ``x0``, and
    falls back to the factorization if it has not converged after ``maxiter``.

    Parameters
    ----------
    A : (n, n) sparse matrix, symmetric positive definite
    method : {"cholesky", "cg"}
    rtol : float, relative residual of the CG iteration
    maxiter : int, CG iterations before falling back to the factorization

    Raises
    ------
    ValueError
        ``A`` not square, or not positive definite (the factorization fails).

    Examples
    --------
    >>> import scipy.sparse as sp
    >>> A = sp.csr_matrix([[4.0, 1.0], [1.0, 3.0]])
    >>> SPDSolver(A).solve(np.array([1.0, 2.0])).round(6)
    array([0.090909, 0.636364])
    """

    def __init__(self, A, *, method: str = "cholesky", rtol: float = 1e-9, maxiter: int = 2000):
        as_choice(method, ("cholesky", "cg"), name="method")
        self.A = sp.csr_matrix(A)
        if self.A.shape[0] != self.A.shape[1]:
            raise ValueError(f"A: expected a square matrix, got shape {self.A.shape}")
        self.backend = None
        self.method = method
        self.rtol, self.maxiter = rtol, maxiter
        self._chol = None
        d = self.A.diagonal()
        self._dinv = np.divide(1.0, d, out=np.zeros_like(d), where=d != 0)
        if method == "cholesky":
            self._factorize()

    def _factorize(self):
        n = self.A.shape[0]
        try:
            import cholespy
        except ImportError:                              # pragma: no cover - cholespy is a dependency
            lu = spla.splu(self.A.tocsc())
            self._chol = lambda B: lu.solve(B)
            self.backend = "scipy-splu"
            return
        Lo = sp.tril(self.A).tocsr()
        try:
            s = cholespy.CholeskySolverD(n, Lo.indptr.astype(np.int32), Lo.indices.astype(np.int32),
                                         np.ascontiguousarray(Lo.data, dtype=np.float64), cholespy.MatrixType.CSR)
        except (ValueError, RuntimeError) as exc:
            raise ValueError(f"A: the {n}x{n} matrix is not positive definite ({exc}); typical causes are "
                             "unreferenced (isolated) vertices or a disconnected system without constraints") from None
        self.backend = "cholespy"

        def solve(B):
            B = np.ascontiguousarray(B, dtype=np.float64)
            X = np.zeros_like(B)
            s.solve(B, X)
            return X
        self._chol = solve

    def solve(self, B, x0=None):
        B = np.asarray(B, dtype=np.float64)
        if self.method == "cg":
            X, ok = self._pcg(B.reshape(B.shape[0], -1), None if x0 is None else x0.reshape(B.shape[0], -1))
            if ok:
                return X.reshape(B.shape)
            if self._chol is None:
                self._factorize()
        return self._chol(B)

    def _pcg(self, B, X):
        A, dinv = self.A, self._dinv[:, None]
        X = np.zeros_like(B) if X is None else np.array(X, dtype=np.float64)
        R = B - A @ X
        bn = np.linalg.norm(B, axis=0)
        tol = self.rtol * np.where(bn > 0, bn, 1.0)
        Z = dinv * R
        P = Z.copy()
        rz = np.einsum("ij,ij->j", R, Z)
        for _ in range(self.maxiter):
            if np.all(np.linalg.norm(R, axis=0) <= tol):
                return X, True
            AP = A @ P
            pap = np.einsum("ij,ij->j", P, AP)
            alpha = np.divide(rz, pap, out=np.zeros_like(rz), where=pap > 0)
            X += alpha * P
            R -= alpha * AP
            Z = dinv * R
            rz_new = np.einsum("ij,ij->j", R, Z)
            beta = np.divide(rz_new, rz, out=np.zeros_like(rz), where=rz > 0)
            P = Z + beta * P
            rz = rz_new
        return X, bool(np.all(np.linalg.norm(R, axis=0) <= tol))
