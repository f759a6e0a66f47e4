"""geomlab.sparse_ldl: the ordering is a permutation that reduces fill, the factor is the Cholesky
factor (against numpy's dense Cholesky), solves have a small residual, indefinite matrices are refused,
the plain-Python and compiled kernels agree bit for bit, and analyses are shared correctly."""
from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.csgraph import reverse_cuthill_mckee

from geomlab import data, meshgen
from geomlab.accel import numba_available
from geomlab.geodesics.heat import HeatSolver
from geomlab.laplacian import cotan_laplacian
from geomlab.linalg import SPDSolver, cholesky_analysis, spd_solvers
from geomlab.sparse_ldl import NotPositiveDefinite, SymbolicLDL, ldl_factorize, nested_dissection
from sparse_support import is_permutation, mesh_matrix

needs_numba = pytest.mark.skipif(not numba_available(), reason="numba not installed")


def permuted(A, seed=0):
    p = np.random.default_rng(seed).permutation(A.shape[0])
    return A[p][:, p].tocsr()


@pytest.mark.parametrize("method", ["python", pytest.param("compiled", marks=needs_numba)])
def test_orders_are_permutations(method):
    cases = {
        "empty": sp.csr_matrix((0, 0)),
        "one": sp.identity(1, format="csr"),
        "diagonal": sp.identity(30, format="csr"),
        "dense": sp.csr_matrix(np.ones((20, 20))),
        "two components": sp.block_diag([sp.diags([1.0, 4.0, 1.0], [-1, 0, 1], shape=(15, 15))] * 2, format="csr"),
        "star": sp.csr_matrix(np.eye(25) + np.pad(np.ones((1, 24)), ((0, 24), (1, 0)))
                              + np.pad(np.ones((24, 1)), ((1, 0), (0, 24)))),
        "mesh": mesh_matrix(*meshgen.icosphere(2), 1e-3),
    }
    for name, A in cases.items():
        order = nested_dissection(A, method=method)
        assert is_permutation(order, A.shape[0]), name


def test_a_path_is_split_in_the_middle():
    path = sp.diags([1.0, 2.0, 1.0], [-1, 0, 1], shape=(15, 15), format="csr", dtype=float)
    order = nested_dissection(path, leaf_size=1, method="python")
    assert int(order[-1]) == 7                                  # the middle vertex is the last separator
    assert SymbolicLDL(path, order=order, method="python").nnz_L <= 2 * 14


@needs_numba
def test_nested_dissection_reduces_fill_on_a_shuffled_mesh():
    A = permuted(mesh_matrix(*meshgen.icosphere(4), 1e-3))            # 2562 vertices in random order
    natural = SymbolicLDL(A, order=np.arange(A.shape[0]))
    rcm = SymbolicLDL(A, order=reverse_cuthill_mckee(A, symmetric_mode=True).astype(np.int64))
    nd = SymbolicLDL(A)
    # random order: about n^2/3 entries; RCM a band of width ~sqrt(n); ND O(n log n)
    assert nd.nnz_L < 0.1 * natural.nnz_L
    assert nd.flops < 0.5 * rcm.flops
    assert nd.nnz_L < 40 * A.shape[0]


@pytest.mark.parametrize("method", ["python", pytest.param("compiled", marks=needs_numba)])
def test_factor_is_the_cholesky_factor(method):
    A = permuted(mesh_matrix(*meshgen.icosphere(1), 1e-3), seed=3)    # 42 x 42
    S = SymbolicLDL(A, method=method)
    f = ldl_factorize(A, S)
    P = A.toarray()[S.order][:, S.order]
    C = np.linalg.cholesky(P)                                   # P A P^T = C C^T = L D L^T
    # D = diag(C)^2 and L = C diag(C)^-1: agreement to rounding of a well-conditioned 42x42 system
    assert np.allclose(f.D, np.diag(C) ** 2, rtol=1e-12, atol=0)
    Ld = np.eye(len(P))
    Lp, Li, Lx = S._Lp, f._Li, f._Lx
    for j in range(len(P)):
        Ld[Li[Lp[j]:Lp[j + 1]], j] = Lx[Lp[j]:Lp[j + 1]]
    assert np.allclose(Ld, C / np.diag(C), rtol=0, atol=1e-12)


@needs_numba
def test_python_and_compiled_agree_bit_for_bit():
    A = mesh_matrix(*data.load("bumpy_sphere"), 1e-3)
    Sp, Sc = SymbolicLDL(A, method="python"), SymbolicLDL(A, method="compiled")
    assert np.array_equal(Sp.order, Sc.order) and Sp.nnz_L == Sc.nnz_L
    fp, fc = ldl_factorize(A, Sp), ldl_factorize(A, Sc)
    assert np.array_equal(fp.D, fc.D) and np.array_equal(fp._Lx, fc._Lx)
    B = np.random.default_rng(1).standard_normal((A.shape[0], 2))
    assert np.array_equal(fp.solve(B), fc.solve(B))


@needs_numba
@pytest.mark.parametrize("name", ["scan", "genus2", "disk"])
def test_solves_have_a_small_residual(name):
    A = mesh_matrix(*data.load(name), 1e-3)
    f = ldl_factorize(A)
    B = np.random.default_rng(2).standard_normal((A.shape[0], 3))
    X = f.solve(B)
    # backward stable: residual ~ n_ops * eps * |A| |X|; 1e-11 relative is far above that, far below an error
    assert np.linalg.norm(A @ X - B) <= 1e-11 * np.linalg.norm(B)
    assert f.solve(B[:, 0]).shape == (A.shape[0],)
    assert np.array_equal(f.solve(B[:, 0]), X[:, 0])


@pytest.mark.parametrize("method", ["python", pytest.param("compiled", marks=needs_numba)])
def test_indefinite_and_singular_matrices_are_refused(method):
    V, F = meshgen.icosphere(1)
    L = cotan_laplacian(V, F).tocsr()
    with pytest.raises(NotPositiveDefinite, match="not positive definite"):
        ldl_factorize(-L, method=method)                        # singular (constants in the kernel)
    A = sp.csr_matrix(np.array([[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]]))
    with pytest.raises(NotPositiveDefinite) as err:
        ldl_factorize(A, method=method)
    assert err.value.pivot == pytest.approx(-3.0) and err.value.row in (0, 1)
    with pytest.raises(ValueError, match="A: .*not positive definite"):
        SPDSolver(A)


def test_bad_arguments():
    A = mesh_matrix(*meshgen.icosphere(1), 1e-3)
    with pytest.raises(ValueError, match="method"):
        nested_dissection(A, method="bogus")
    with pytest.raises(ValueError, match="square"):
        SymbolicLDL(sp.csr_matrix(np.ones((2, 3))))
    with pytest.raises(ValueError, match="permutation"):
        SymbolicLDL(A, order=np.zeros(A.shape[0], dtype=int), method="python")
    S = SymbolicLDL(A, method="python")
    with pytest.raises(ValueError, match="another sparsity pattern"):
        ldl_factorize(sp.identity(A.shape[0], format="csr"), S)
    with pytest.raises(ValueError, match="SymbolicLDL"):
        SPDSolver(A, analysis="amd")


@needs_numba
def test_spd_solver_reuses_an_analysis():
    V, F = data.load("genus2")
    A1, A2 = mesh_matrix(V, F, 1e-3), mesh_matrix(V, F, 1e-1)          # one pattern
    s1 = SPDSolver(A1)
    s2 = SPDSolver(A2, analysis=s1.analysis)
    assert s1.backend == s2.backend == "ldl" and s2.analysis is s1.analysis
    b = np.random.default_rng(4).standard_normal(A1.shape[0])
    assert np.linalg.norm(A2 @ s2.solve(b) - b) <= 1e-11 * np.linalg.norm(b)
    assert np.array_equal(s2.solve(b), SPDSolver(A2).solve(b))          # same ordering: same rounding
    with pytest.raises(ValueError, match="another sparsity pattern"):
        SPDSolver(sp.identity(A1.shape[0], format="csr") * 2.0, analysis=s1.analysis)


@needs_numba
def test_submatrix_keeps_the_order_and_solves_the_block():
    V, F = data.load("disk")
    A = mesh_matrix(V, F, 1e-3)
    S = SymbolicLDL(A)
    keep = np.flatnonzero(np.random.default_rng(5).random(A.shape[0]) < 0.7)
    Aii = A[keep][:, keep]
    sub = S.submatrix(keep, Aii)
    position = {int(v): i for i, v in enumerate(keep)}
    assert sub.order.tolist() == [position[int(v)] for v in S.order if int(v) in position]
    assert sub.nnz_L <= S.nnz_L                                  # a subset in the same order: no new fill
    b = np.ones(len(keep))
    x = SPDSolver(Aii, analysis=sub).solve(b)
    assert np.linalg.norm(Aii @ x - b) <= 1e-11 * np.linalg.norm(b)


@needs_numba
def test_heat_method_shares_one_analysis():
    V, F = data.load("scan")                                      # a boundary: three factorizations
    h = HeatSolver(V, F)
    assert h.backend == "ldl"
    assert h._heat_n.analysis is h._poisson.analysis
    interior = np.flatnonzero(~h._boundary_vertices)
    position = np.full(len(V), -1)
    position[interior] = np.arange(len(interior))
    induced = position[h._poisson.analysis.order]
    assert np.array_equal(h._heat_d.analysis.order, induced[induced >= 0])


@needs_numba
def test_spd_solvers_side_by_side_equal_one_after_the_other():
    V, F = data.load("genus2")
    mats = [mesh_matrix(V, F, t) for t in (1e-4, 1e-3, 1e-2)]
    shared = cholesky_analysis(mats[0])
    together = spd_solvers(mats, analyses=[shared] * 3, threads=3)
    alone = spd_solvers(mats, analyses=[shared] * 3, threads=1)
    b = np.random.default_rng(6).standard_normal(mats[0].shape[0])
    for s, r, A in zip(together, alone, mats):
        assert s.analysis is shared and np.array_equal(s.solve(b), r.solve(b))
        assert np.linalg.norm(A @ s.solve(b) - b) <= 1e-11 * np.linalg.norm(b)
    with pytest.raises(ValueError, match="one per matrix"):
        spd_solvers(mats, analyses=[shared])


@needs_numba
def test_spd_solvers_work_in_a_forked_child():
    # the factorization pool is per process: a fork child must not wait on the parent's threads
    import multiprocessing as mp
    if "fork" not in mp.get_all_start_methods():
        pytest.skip("no fork on this platform")
    mats = [mesh_matrix(*meshgen.icosphere(2), t) for t in (1e-3, 1e-2)]
    spd_solvers(mats, threads=2)                                  # the parent's pool exists
    ctx = mp.get_context("fork")
    with ctx.Pool(1) as pool:
        res = pool.apply_async(_factorize_two_in_child, (mats,))
        assert res.get(timeout=60) is True


def _factorize_two_in_child(mats):
    b = np.ones(mats[0].shape[0])
    return all(np.linalg.norm(A @ s.solve(b) - b) <= 1e-11 * np.linalg.norm(b)
               for A, s in zip(mats, spd_solvers(mats, threads=2)))


def hermitian_mesh_matrix(V, F, t=1e-3, seed=0):
    """``M - t L_w + i t S`` with S real antisymmetric on the mesh's edges: Hermitian positive definite
    (``|S_ij| <= |L_ij| / 2`` keeps it diagonally dominant where M - tL is)."""
    A = mesh_matrix(V, F, t)
    U = sp.triu(cotan_laplacian(V, F), 1).tocoo()
    w = np.random.default_rng(seed).uniform(-0.5, 0.5, U.nnz) * np.abs(U.data) * t
    S = sp.coo_matrix((w, (U.row, U.col)), shape=A.shape)
    return (A + 1j * (S - S.T)).tocsr()


@pytest.mark.parametrize("method", ["python", pytest.param("compiled", marks=needs_numba)])
def test_hermitian_factor_is_the_cholesky_factor(method):
    H = permuted(hermitian_mesh_matrix(*meshgen.icosphere(1)), seed=5)   # 42 x 42 complex
    assert abs(H - H.conj().T).max() == 0 and np.iscomplexobj(H.data)
    S = SymbolicLDL(H, method=method)
    f = ldl_factorize(H, S)
    P = H.toarray()[S.order][:, S.order]
    C = np.linalg.cholesky(P)                                   # P H P^T = C C^H = L D L^H
    assert f.D.dtype == np.float64 and f._Lx.dtype == np.complex128
    assert np.allclose(f.D, np.abs(np.diag(C)) ** 2, rtol=1e-12, atol=0)
    Ld = np.eye(len(P), dtype=complex)
    Lp, Li, Lx = S._Lp, f._Li, f._Lx
    for j in range(len(P)):
        Ld[Li[Lp[j]:Lp[j + 1]], j] = Lx[Lp[j]:Lp[j + 1]]
    assert np.allclose(Ld, C / np.diag(C), rtol=0, atol=1e-12)
    b = np.random.default_rng(6).standard_normal((len(P), 2)) @ np.array([1.0, 1j])
    assert np.abs(H @ f.solve(b) - b).max() <= 1e-12 * np.abs(b).max()
    assert np.iscomplexobj(f.solve(b.real))                   # a real right-hand side: complex solution


@needs_numba
def test_hermitian_python_and_compiled_agree():
    """Same order and pattern; the values agree to rounding, not bit for bit: CPython divides a
    complex number by a real pivot with Smith's algorithm, numba componentwise (an ulp apart)."""
    H = hermitian_mesh_matrix(*data.load("bumpy_sphere"))
    Sp, Sc = SymbolicLDL(H, method="python"), SymbolicLDL(H, method="compiled")
    assert np.array_equal(Sp.order, Sc.order) and Sp.nnz_L == Sc.nnz_L
    fp, fc = ldl_factorize(H, Sp), ldl_factorize(H, Sc)
    assert np.array_equal(fp._Li, fc._Li)
    assert np.allclose(fp.D, fc.D, rtol=1e-13, atol=0) and np.allclose(fp._Lx, fc._Lx, rtol=0, atol=1e-13)
    B = np.random.default_rng(7).standard_normal((H.shape[0], 2)) + 1j
    assert np.abs(fp.solve(B) - fc.solve(B)).max() <= 1e-12 * np.abs(fc.solve(B)).max()
    assert np.linalg.norm(H @ fc.solve(B) - B) <= 1e-11 * np.linalg.norm(B)


def test_an_indefinite_hermitian_matrix_is_refused():
    H = hermitian_mesh_matrix(*meshgen.icosphere(1))
    lam = np.linalg.eigvalsh(H.toarray())
    with pytest.raises(NotPositiveDefinite):
        ldl_factorize((H - 0.5 * (lam[0] + lam[1]) * sp.identity(H.shape[0])).tocsr(), method="python")
