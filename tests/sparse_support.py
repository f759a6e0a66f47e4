"""Shared by tests/test_sparse_ldl.py and tests/test_minimum_degree.py: an SPD matrix with a mesh's
pattern, and the permutation check of an elimination order."""
from __future__ import annotations

import numpy as np

from geomlab.laplacian import cotan_laplacian, mass_matrix


def mesh_matrix(V, F, t=1e-4):
    """``M - t L_w`` (L_w, the cotangent Laplacian, is negative semidefinite): SPD, the mesh's pattern."""
    A = (mass_matrix(V, F) - t * cotan_laplacian(V, F)).tocsr()
    assert A.diagonal().min() > 0.0
    return A


def is_permutation(order, n):
    """``order`` is an int64 permutation of ``0..n-1``."""
    return order.dtype == np.int64 and order.shape == (n,) and np.array_equal(np.sort(order), np.arange(n))
