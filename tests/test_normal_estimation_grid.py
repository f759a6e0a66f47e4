"""PCA normals on the grid neighbourhoods of NeighborSearch.self_knn (3D, numba).

The neighbour sets themselves are tested against the kd-tree in tests/test_pointsets.py (same clouds);
here the normals: the compiled grid k-NN + the compiled Jacobi pass against the kd-tree's
neighbourhoods + the same pass, on every cloud (only the summation order of equidistant neighbours may
differ), the threaded passes against one thread, and the scatter matrices against plain k-NN.
"""
import numpy as np
import pytest

pytest.importorskip("numba")

import geomlab.normal_estimation as ne  # noqa: E402
import geomlab.pointsets as ps  # noqa: E402
from geomlab import meshgen  # noqa: E402
from geomlab.pointsets import NeighborSearch  # noqa: E402
from test_pointsets import KNN_CLOUDS as CLOUDS  # noqa: E402


@pytest.mark.parametrize("name", list(CLOUDS))
@pytest.mark.parametrize("k", [3, 16])
def test_neighbourhoods_are_self_knn(name, k):
    P = CLOUDS[name]
    order, idx, counts = ne._neighbourhoods(P, k, None)
    order1, idx1 = NeighborSearch(P).self_knn(k)
    assert counts is None and np.array_equal(order, order1) and np.array_equal(idx, idx1)


@pytest.mark.parametrize("name", list(CLOUDS))
def test_pca_normals_equal_the_kd_tree_path(monkeypatch, name):
    """Grid k-NN + compiled Jacobi against the kd-tree k-NN + the same compiled Jacobi."""
    P = CLOUDS[name]
    N, var = ne.pca_normals(P, k=12)
    monkeypatch.setattr(ps, "_grid_self_knn", lambda P, k, strict: None)         # the kd-tree for every row
    N0, var0 = ne.pca_normals(P, k=12)
    # same neighbour sets; equidistant neighbours may be summed in another order: rounding only
    np.testing.assert_allclose(N, N0, rtol=0, atol=1e-12)
    np.testing.assert_allclose(var, var0, rtol=0, atol=1e-12)


def test_threaded_chunks_give_the_same_bits(monkeypatch):
    P = meshgen.scan_points(30000)[0]
    monkeypatch.setattr(ps, "_GRID_THREADS_FROM", 1000)
    monkeypatch.setattr(ne, "_THREADS_FROM", 1000)
    N, var = ne.pca_normals(P, k=16)
    monkeypatch.setattr(ps, "_GRID_THREADS_FROM", 10 ** 9)                        # one thread
    monkeypatch.setattr(ne, "_THREADS_FROM", 10 ** 9)
    N1, var1 = ne.pca_normals(P, k=16)
    np.testing.assert_array_equal(N, N1)
    np.testing.assert_array_equal(var, var1)


def test_scatter_matrices_use_the_same_neighbourhoods():
    P = CLOUDS["scan"]
    m, S = ne.scatter_matrices(P, k=10)
    _, ref = NeighborSearch(P).knn(P, 10)
    np.testing.assert_allclose(m, P[ref].mean(axis=1), rtol=0, atol=1e-14)
    Y = P[ref] - P[ref].mean(axis=1, keepdims=True)
    np.testing.assert_allclose(S, np.einsum("nki,nkj->nij", Y, Y), rtol=0, atol=1e-13)
