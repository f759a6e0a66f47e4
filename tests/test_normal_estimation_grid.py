"""PCA normals with numba: the k-NN by the compiled grid search is the kd-tree's, exactly.

The grid search certifies every neighbour set by the gap between the k-th and the (k+1)-th
neighbour and hands uncertified rows (ties, far outliers) and too uneven clouds to the kd-tree, so
the neighbour *sets* must equal cKDTree's, integer for integer; the normals then agree with the
kd-tree path's to rounding (only the summation order of equidistant neighbours may differ).
"""
import numpy as np
import pytest

pytest.importorskip("numba")

import geomlab.normal_estimation as ne  # noqa: E402
from geomlab import meshgen  # noqa: E402
from geomlab.pointsets import NeighborSearch  # noqa: E402


def _clouds():
    rng = np.random.default_rng(11)
    g = np.stack(np.meshgrid(np.arange(25.0), np.arange(25.0), indexing="ij"), -1).reshape(-1, 2)
    V = meshgen.icosphere(3)[0]
    return {
        "scan": meshgen.scan_points(6000, seed=3)[0],
        "box": rng.random((3000, 3)),
        "plane grid (ties)": np.c_[g, np.zeros(len(g))],
        "curved grid (ties)": np.c_[g, 0.01 * (g ** 2).sum(axis=1)],
        "cube grid (ties)": np.stack(np.meshgrid(*[np.arange(9.0)] * 3, indexing="ij"), -1).reshape(-1, 3),
        "duplicates": np.concatenate([V, V[:30], np.repeat(V[:1], 15, axis=0)]),
        "far outlier": np.concatenate([rng.random((3000, 3)) * [1, 1, 0.01], [[1e6, 0, 0]]]),
        "two far clusters": np.concatenate([rng.normal(size=(1000, 3)) * 1e-3, 1e3 + rng.normal(size=(1000, 3))]),
        "large offset": 1e8 + rng.random((2000, 3)),
        "near a line": np.c_[np.linspace(0, 1, 300), 1e-6 * rng.standard_normal((300, 2))],
    }


CLOUDS = _clouds()


@pytest.mark.parametrize("name", list(CLOUDS))
@pytest.mark.parametrize("k", [3, 16])
def test_grid_neighbour_sets_are_the_kd_trees(name, k):
    P = CLOUDS[name]
    order, idx, counts = ne._neighbourhoods(P, k, None)
    assert counts is None and idx.shape == (len(P), k)
    np.testing.assert_array_equal(np.sort(order), np.arange(len(P)))             # a permutation
    mine = np.sort(order[idx], axis=1)                                           # input indices
    _, ref = NeighborSearch(P).knn(P[order], k)
    assert np.array_equal(mine, np.sort(ref, axis=1))
    d = np.linalg.norm(P[order][idx] - P[order][:, None], axis=2)
    assert (np.diff(d, axis=1) >= 0).all()                                       # rows sorted by distance


def test_grid_search_covers_every_row_when_k_is_n():
    P = np.random.default_rng(2).random((16, 3))
    order, idx, _ = ne._neighbourhoods(P, 16, None)
    assert (np.sort(idx, axis=1) == np.arange(16)).all()


@pytest.mark.parametrize("name", list(CLOUDS))
def test_pca_normals_equal_the_kd_tree_path(monkeypatch, name):
    """Grid k-NN + compiled Jacobi against the kd-tree k-NN + the same compiled Jacobi (the code before)."""
    P = CLOUDS[name]
    N, var = ne.pca_normals(P, k=12)
    monkeypatch.setattr(ne, "_grid_neighbourhoods", lambda P, k: None)           # the kd-tree for every row
    N0, var0 = ne.pca_normals(P, k=12)
    # same neighbour sets; equidistant neighbours may be summed in another order: rounding only
    np.testing.assert_allclose(N, N0, rtol=0, atol=1e-12)
    np.testing.assert_allclose(var, var0, rtol=0, atol=1e-12)


def test_threaded_chunks_give_the_same_bits(monkeypatch):
    P = meshgen.scan_points(30000)[0]
    monkeypatch.setattr(ne, "_GRID_THREADS_FROM", 1000)
    N, var = ne.pca_normals(P, k=16)
    monkeypatch.setattr(ne, "_GRID_THREADS_FROM", 10 ** 9)                        # one thread
    N1, var1 = ne.pca_normals(P, k=16)
    np.testing.assert_array_equal(N, N1)
    np.testing.assert_array_equal(var, var1)


def test_uneven_cloud_goes_to_the_kd_tree():
    rng = np.random.default_rng(5)
    P = np.concatenate([rng.normal(size=(5000, 3)) * 1e-6, [[1e3, 1e3, 1e3]]])    # one cell holds nearly all
    assert ne._grid_neighbourhoods(P, 8) is None
    assert ne._grid_neighbourhoods(np.zeros((10, 3)), 4) is None                  # all points equal


def test_scatter_matrices_use_the_same_neighbourhoods():
    P = CLOUDS["scan"]
    m, S = ne.scatter_matrices(P, k=10)
    _, ref = NeighborSearch(P).knn(P, 10)
    np.testing.assert_allclose(m, P[ref].mean(axis=1), rtol=0, atol=1e-14)
    Y = P[ref] - P[ref].mean(axis=1, keepdims=True)
    np.testing.assert_allclose(S, np.einsum("nki,nkj->nij", Y, Y), rtol=0, atol=1e-13)
