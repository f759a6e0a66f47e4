"""Approximate minimum degree ordering (geomlab.minimum_degree): permutations, fill quality, kernels."""
from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from geomlab import data, meshgen
from geomlab.accel import numba_available
from geomlab.minimum_degree import minimum_degree
from geomlab.sparse_ldl import SymbolicLDL
from sparse_support import is_permutation, mesh_matrix

needs_numba = pytest.mark.skipif(not numba_available(), reason="numba is not installed")
FAST = "compiled" if numba_available() else "python"


def path(n):
    return sp.diags([np.ones(n - 1), 2.0 * np.ones(n), np.ones(n - 1)], [-1, 0, 1], format="csr")


def star(n):
    S = sp.lil_matrix((n, n))
    S[0, 1:] = 1.0
    return (S + S.T + sp.eye(n)).tocsr()


def random_pattern(n, density, seed):
    R = sp.random(n, n, density=density, random_state=np.random.default_rng(seed), format="csr")
    return (R + R.T + sp.eye(n)).tocsr()


def two_components():
    return sp.block_diag([path(9), star(7), sp.csr_matrix(np.ones((5, 5)))], format="csr")


def superlu_order(A):
    """SuperLU's multiple minimum degree on A + A^T, as an elimination order (the reference)."""
    lu = spla.spilu(A.tocsc(), drop_tol=1.0, fill_factor=1, permc_spec="MMD_AT_PLUS_A",
                    diag_pivot_thresh=0.0, options={"SymmetricMode": True})
    return np.argsort(lu.perm_c)


SMALL = {
    "n1": lambda: sp.csr_matrix(np.array([[3.0]])),
    "diagonal": lambda: sp.diags(np.arange(1.0, 8.0), format="csr"),
    "path": lambda: path(15),
    "star": lambda: star(12),
    "big_star": lambda: star(300),                      # centre above the dense threshold
    "dense20": lambda: sp.csr_matrix(np.ones((20, 20))),
    "two_components": two_components,
    "random": lambda: random_pattern(200, 0.02, seed=7),
    "icosphere2": lambda: mesh_matrix(*meshgen.icosphere(2)),
}


def test_empty_matrix():
    for method in ("python", FAST):
        order = minimum_degree(sp.csr_matrix((0, 0)), method=method)
        assert order.shape == (0,) and order.dtype == np.int64


@pytest.mark.parametrize("name", sorted(SMALL))
def test_permutation_small(name):
    A = SMALL[name]()
    assert is_permutation(minimum_degree(A, method="python"), A.shape[0])


@needs_numba
@pytest.mark.parametrize("name", sorted(SMALL))
def test_python_and_compiled_agree(name):
    A = SMALL[name]()
    assert np.array_equal(minimum_degree(A, method="python"), minimum_degree(A, method="compiled"))


@needs_numba
def test_python_and_compiled_agree_mid():
    """A mesh large enough for the workspace to be compacted (2562 vertices)."""
    A = mesh_matrix(*meshgen.bumpy_sphere(4))
    assert np.array_equal(minimum_degree(A, method="python"), minimum_degree(A, method="compiled"))


@needs_numba
def test_python_and_compiled_agree_coupled_copies():
    """Two copies of a mesh matrix joined on a few rows, one row dense (left out, ordered last)."""
    A = mesh_matrix(*meshgen.icosphere(2))
    n = A.shape[0]
    rows = np.random.default_rng(5).choice(n, 10, replace=False)
    C = sp.coo_matrix((np.ones(10), (rows, rows + n)), shape=(2 * n, 2 * n)).tolil()
    C[0, :] = 1.0
    B = (sp.block_diag([A, A]) + C + C.T).tocsr()
    order = minimum_degree(B, method="python")
    assert is_permutation(order, 2 * n) and order[-1] == 0
    assert np.array_equal(order, minimum_degree(B, method="compiled"))


def test_path_has_no_fill():
    n = 40
    order = minimum_degree(path(n), method="python")
    assert SymbolicLDL(path(n), order=order).nnz_L == n - 1


@pytest.mark.parametrize("n", [12, 300])
def test_star_centre_last(n):
    A = star(n)
    order = minimum_degree(A, method="python")
    assert 0 in order[-2:].tolist()                 # the leaves (or all but one) go first
    assert SymbolicLDL(A, order=order).nnz_L == n - 1


def test_two_components_no_fill_beyond_blocks():
    A = two_components()
    order = minimum_degree(A, method="python")
    # path 8 + star 6 + clique 10 entries: a minimum degree order creates no fill here
    assert SymbolicLDL(A, order=order).nnz_L == 8 + 6 + 10


def test_random_pattern_beats_natural_order():
    A = random_pattern(300, 0.01, seed=3)
    order = minimum_degree(A, method=FAST)
    assert is_permutation(order, 300)
    assert SymbolicLDL(A, order=order).nnz_L < 0.5 * SymbolicLDL(A, order=np.arange(300)).nnz_L


@pytest.mark.parametrize("name", ["icosphere3", "icosphere5", "scan", "genus2"])
def test_mesh_fill_close_to_superlu_mmd(name):
    V, F = meshgen.icosphere(int(name[-1])) if name.startswith("icosphere") else data.load(name)
    A = mesh_matrix(V, F)
    order = minimum_degree(A, method=FAST)
    assert is_permutation(order, A.shape[0])
    ours = SymbolicLDL(A, order=order)
    ref = SymbolicLDL(A, order=superlu_order(A))
    assert ours.nnz_L <= 1.3 * ref.nnz_L, (ours.nnz_L, ref.nnz_L)
    assert ours.nnz_L < 0.5 * SymbolicLDL(A, order=np.arange(A.shape[0])).nnz_L


def test_does_not_modify_input():
    A = SMALL["random"]()
    before = (A.indptr.copy(), A.indices.copy(), A.data.copy())
    minimum_degree(A, method="python")
    assert all(np.array_equal(x, y) for x, y in zip(before, (A.indptr, A.indices, A.data)))


def test_errors():
    with pytest.raises(ValueError, match="square"):
        minimum_degree(sp.csr_matrix((3, 4)))
    with pytest.raises(ValueError, match="method"):
        minimum_degree(path(4), method="bogus")
