"""SPDSolver: correct solves, and loud refusal of anything that is not an SPD system."""
from __future__ import annotations

import time
import warnings

import numpy as np
import pytest
import scipy.sparse as sp

from geomlab import laplacian, meshgen
from geomlab.accel import numba_available
from geomlab.linalg import SPDSolver


def _spd(n=30, seed=0):
    """A sparse SPD matrix: -L_w + M of a small sphere (the matrix of implicit smoothing)."""
    V, F = meshgen.icosphere(1)
    L = laplacian.cotan_laplacian(V, F)
    M = laplacian.mass_matrix(V, F)
    return (M - 0.1 * L).tocsr()


@pytest.mark.parametrize("method", ["cholesky", "cg"])
def test_solves_match_dense(method):
    A = _spd()
    rng = np.random.default_rng(0)
    B = rng.standard_normal((A.shape[0], 3))
    X = SPDSolver(A, method=method, rtol=1e-12).solve(B)
    ref = np.linalg.solve(A.toarray(), B)
    assert np.abs(X - ref).max() < 1e-9 * np.abs(ref).max()
    x = SPDSolver(A, method=method, rtol=1e-12).solve(B[:, 0])
    assert x.shape == (A.shape[0],) and np.abs(x - ref[:, 0]).max() < 1e-9 * np.abs(ref).max()


def test_cg_warm_start_and_huge_rhs():
    A = _spd()
    b = np.ones(A.shape[0])
    s = SPDSolver(A, method="cg", rtol=1e-12)
    x = s.solve(b)
    assert np.allclose(s.solve(b, x0=x), x)
    with warnings.catch_warnings():                   # residual norms of a 1e200 rhs must not overflow
        warnings.simplefilter("error", RuntimeWarning)
        X = s.solve(1e200 * b)
    assert np.all(np.isfinite(X)) and np.allclose(X / 1e200, x, rtol=1e-8)


@pytest.mark.parametrize("method", ["cholesky", "cg"])
def test_rhs_size_dtype_and_finiteness(method):
    A = _spd()
    n = A.shape[0]
    s = SPDSolver(A, method=method)
    for B, what in [(np.ones(n - 1), "shape"), (np.ones((n + 1, 2)), "shape"), (np.ones((n, 2, 1)), "shape"),
                    (np.ones(n) > 0, "dtype bool"), (np.ones(n) * 1j, "dtype complex")]:
        with pytest.raises(ValueError, match=f"B: .*{what}"):
            s.solve(B)
    b = np.ones(n)
    b[3] = np.nan
    with pytest.raises(ValueError, match="B: contains NaN or inf"):
        s.solve(b)
    with pytest.raises(ValueError, match="x0: expected shape"):
        s.solve(np.ones(n), x0=np.ones(n - 1))
    with pytest.raises(ValueError, match="x0: contains NaN"):
        s.solve(np.ones(n), x0=np.full(n, np.inf))


@pytest.mark.parametrize("method", ["cholesky", "cg"])
def test_matrix_checks(method):
    A = _spd()
    n = A.shape[0]
    with pytest.raises(ValueError, match="A: expected a square matrix"):
        SPDSolver(A[:, :-1], method=method)
    with pytest.raises(ValueError, match="A: expected a square matrix"):
        SPDSolver(np.ones(3), method=method)
    Anan = A.copy()
    Anan.data[5] = np.nan
    with pytest.raises(ValueError, match="A: contains NaN or inf"):
        SPDSolver(Anan, method=method)
    with pytest.raises(ValueError, match="A: expected a real or complex matrix"):
        SPDSolver(A.astype(bool), method=method)
    Ah = (A + 1j * sp.triu(A, 1)).tocsr()                # complex, but A_ij != conj(A_ji)
    with pytest.raises(ValueError, match=r"A: not Hermitian: max \|A_ij - conj\(A_ji\)\|"):
        SPDSolver(Ah, method=method)
    Ans = A.tolil()
    Ans[0, 1] += 0.01                                   # one-sided change: not symmetric
    with pytest.raises(ValueError, match=r"A: not symmetric: max \|A_ij - A_ji\| = 0.01 at \((0, 1|1, 0)\)"):
        SPDSolver(Ans.tocsr(), method=method)
    # asymmetry at rounding level is accepted (e.g. L^T M^-1 L assembled in floating point)
    Ar = A.tolil()
    Ar[0, 1] *= 1 + 1e-14
    SPDSolver(Ar.tocsr(), method=method)
    Az = A.tolil()
    Az[4, 4] = 0.0
    with pytest.raises(ValueError, match=r"A: diagonal entry A\[4, 4\] = 0 is not positive"):
        SPDSolver(Az.tocsr(), method=method)
    with pytest.raises(ValueError, match="rtol"):
        SPDSolver(A, method=method, rtol=-1.0)
    with pytest.raises(ValueError, match="method"):
        SPDSolver(A, method="lu")
    assert SPDSolver(sp.csr_matrix((0, 0)), method=method).solve(np.zeros(0)).shape == (0,)
    assert n > 0


def test_any_storage_of_a_symmetric_matrix_is_accepted():
    """Unsorted indices, duplicate entries and an explicit zero on one side only (a pattern that is
    not symmetric although the values are): accepted, the input left as it was, the same solution."""
    A = _spd()
    n = A.shape[0]
    b = np.random.default_rng(3).standard_normal(n)
    x = SPDSolver(A).solve(b)
    C = A.tocoo()
    half = 0.5 * C.data
    rows = np.r_[C.row, C.row]
    order = np.argsort(rows, kind="stable")
    ptr = np.r_[0, np.cumsum(np.bincount(rows, minlength=n))]
    dup = sp.csr_matrix((np.r_[half, half][order], np.r_[C.col, C.col][order], ptr), shape=A.shape)
    assert dup.nnz == 2 * C.nnz                          # duplicates stored, not summed
    rev = A.copy()
    for i in range(n):                                   # indices reversed within each row
        lo, hi = rev.indptr[i], rev.indptr[i + 1]
        rev.indices[lo:hi] = rev.indices[lo:hi][::-1].copy()
        rev.data[lo:hi] = rev.data[lo:hi][::-1].copy()
    rev.has_sorted_indices = False
    one = sp.csr_matrix((np.r_[C.data, 0.0], (np.r_[C.row, 0], np.r_[C.col, n - 1])), shape=A.shape)
    assert A[0, n - 1] == 0 and one.nnz == C.nnz + 1     # the explicit zero is stored at (0, n-1) only
    for B in (dup, rev, one):
        kept = (B.indptr.copy(), B.indices.copy(), B.data.copy())
        np.testing.assert_allclose(SPDSolver(B).solve(b), x, rtol=1e-12, atol=1e-12 * np.abs(x).max())
        assert all(np.array_equal(k, a) for k, a in zip(kept, (B.indptr, B.indices, B.data)))


def test_indefinite_matrix_refused_by_cholesky():
    A = sp.csr_matrix(np.array([[1.0, 2.0], [2.0, 1.0]]))     # eigenvalues 3 and -1, positive diagonal
    with pytest.raises(ValueError, match="not positive definite"):
        SPDSolver(A)


def test_indefinite_matrix_refused_by_cg():
    # positive diagonal, symmetric, indefinite; b not an eigenvector: plain CG would return a wrong answer
    A = sp.csr_matrix(np.array([[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]]))
    b = np.array([1.0, 0.0, 1.0])
    with pytest.raises(ValueError, match=r"A: not positive definite: conjugate gradient .*p\^T A p"):
        SPDSolver(A, method="cg").solve(b)


def test_cg_not_converged_falls_back_to_the_factorization():
    A = _spd()
    b = np.arange(A.shape[0], dtype=float)
    s = SPDSolver(A, method="cg", maxiter=1)
    x = s.solve(b)
    assert s.backend is not None                        # factorized on demand
    assert np.abs(A @ x - b).max() < 1e-9 * np.abs(b).max()


def test_checks_do_not_slow_construction_measurably():
    """The symmetry/finiteness checks are one pass over the nonzeros: small next to the factorization."""
    V, F = meshgen.icosphere(4)                          # 2562 vertices
    A = (laplacian.mass_matrix(V, F) - 0.01 * laplacian.cotan_laplacian(V, F)).tocsr()
    t = time.perf_counter()
    for _ in range(5):
        abs(A - A.T).max()
    t_check = (time.perf_counter() - t) / 5
    t = time.perf_counter()
    SPDSolver(A)
    t_total = time.perf_counter() - t
    assert t_check < 0.05 and t_check < t_total


@pytest.mark.parametrize("method", ["cholesky", "cg"])
def test_hermitian_system_is_its_real_form(method):
    """A complex Hermitian H solves like its real form [[Re H, -Im H], [Im H, Re H]] (2n x 2n)."""
    rng = np.random.default_rng(11)
    A = _spd()
    n = A.shape[0]
    S = sp.random(n, n, density=0.05, random_state=3, format="csr")
    H = (A.astype(complex) + 0.1j * (S - S.T)).tocsr()     # Hermitian; positive definite for this size of Im
    Q = sp.bmat([[H.real, -H.imag], [H.imag, H.real]], format="csr")
    b = rng.standard_normal(n) + 1j * rng.standard_normal(n)
    z = SPDSolver(H, method=method).solve(b)
    x = SPDSolver(Q, method="cholesky").solve(np.concatenate([b.real, b.imag]))
    tol = 1e-10 if method == "cholesky" else 1e-7              # CG stops at rtol 1e-9 of the residual
    assert z.dtype == np.complex128
    assert np.abs(z - (x[:n] + 1j * x[n:])).max() <= tol * np.abs(x).max()
    assert np.abs(H @ z - b).max() <= tol * np.abs(b).max() * 10
    zr = SPDSolver(H, method=method).solve(b.real)             # a real right-hand side of a complex system
    assert zr.dtype == np.complex128 and np.abs(H @ zr - b.real).max() <= tol * 10
    with pytest.raises(ValueError, match="expected a real array"):
        SPDSolver(A, method=method).solve(b)                   # complex B for a real A
    lam_min = np.linalg.eigvalsh(H.toarray())[0]
    with pytest.raises(ValueError, match="not positive definite"):      # positive diagonal, indefinite
        SPDSolver((H - 1.5 * lam_min * sp.identity(n)).tocsr(), method="cholesky")


@pytest.mark.skipif(not numba_available(), reason="numba not installed")
def test_the_compiled_symmetry_test_agrees_with_the_transpose():
    """SPDSolver's symmetry test without A^T (compiled binary search) gives what A - A^H gives."""
    from geomlab.accel import compiled
    from geomlab.linalg import _hermitian_defect
    kernel = compiled(_hermitian_defect)
    n = 40
    for trial in range(120):
        R = sp.random(n, n, density=0.1, random_state=trial, format="csr")
        if trial % 3:
            R = R + 1j * sp.random(n, n, density=0.1, random_state=1000 + trial, format="csr")
        A = (R + R.conj().T if trial % 2 else R).tolil()
        if trial % 5 == 0:
            A[3, 7] = 0.25                                     # one-sided entry: another pattern or value
        A = sp.csr_matrix(A)
        A.sum_duplicates()
        AT = A.T.tocsr()
        pattern = np.array_equal(AT.indptr, A.indptr) and np.array_equal(AT.indices, A.indices)
        symmetric, defect = kernel(n, A.indptr, A.indices, A.data)
        assert bool(symmetric) == pattern, trial
        if pattern and A.nnz:
            ref = float(np.abs(A.data - AT.data.conj()).max())
            # the same differences; |.| of a complex number (hypot) may differ by an ulp between
            # numba and numpy
            assert abs(defect - ref) <= 4 * np.finfo(float).eps * ref, trial
