"""Tests of geomlab.pointsets: neighbour queries and distances vs brute force and analytic answers."""
import numpy as np
import pytest

from geomlab import implicit as im
from geomlab import meshgen
from geomlab import pointsets as ps

RNG = np.random.default_rng(2)
P = RNG.normal(size=(500, 3))
Q = RNG.normal(size=(60, 3)) * 1.5


def test_knn_vs_brute_force():
    D = np.linalg.norm(Q[:, None] - P[None], axis=2)
    for k in (1, 5, 500):
        d, i = ps.knn(P, Q, k)
        assert d.shape == i.shape == (len(Q), k) and i.dtype == np.int64
        ref = np.argsort(D, axis=1)[:, :k]
        assert np.array_equal(i, ref)
        assert np.allclose(d, np.take_along_axis(D, ref, 1))
    S = ps.NeighborSearch(P)
    d, i = S.nearest(Q)
    assert np.array_equal(i, D.argmin(1)) and len(S) == 500


def test_knn_2d_and_self_query():
    P2 = RNG.uniform(size=(100, 2))
    d, i = ps.knn(P2, P2, 1)
    assert np.array_equal(i[:, 0], np.arange(100)) and np.all(d == 0)


def test_ball_vs_brute_force():
    D = np.linalg.norm(Q[:, None] - P[None], axis=2)
    S = ps.NeighborSearch(P)
    for r in (0.0, 0.3, 0.8, 10.0):
        res = S.ball(Q, r)
        assert len(res) == len(Q)
        for q, ids in enumerate(res):
            want = np.flatnonzero(D[q] <= r)
            want = want[np.argsort(D[q, want], kind="stable")]
            assert np.array_equal(ids, want)
        assert np.array_equal(S.ball_counts(Q, r), (D <= r).sum(1))
    # inclusive boundary, exact
    assert [a.tolist() for a in ps.ball([[0.0], [1.0]], [[0.0]], 1.0)] == [[0, 1]]


def test_empty_queries():
    d, i = ps.knn(P, np.zeros((0, 3)), 3)
    assert d.shape == (0, 3)
    assert ps.ball(P, np.zeros((0, 3)), 1.0) == []


def test_distance_to_implicit_sphere():
    S = im.Sphere(1.5)
    X = Q[np.linalg.norm(Q, axis=1) > 1e-3]
    exact = np.abs(np.linalg.norm(X, axis=1) - 1.5)
    assert np.allclose(ps.distance_to_implicit(S, X, method="newton"), exact, atol=1e-10)
    r = np.linalg.norm(X, axis=1)
    assert np.allclose(ps.distance_to_implicit(S, X), np.abs(r ** 2 - 2.25) / (2 * r))   # |f|/|grad f|
    # first order: error O(d^2) near the surface
    near = 1.5 + np.array([1e-2, 1e-3, -1e-3])
    Xn = np.stack([near, 0 * near, 0 * near], 1)
    err = np.abs(ps.distance_to_implicit(S, Xn) - np.abs(near - 1.5))
    assert np.all(err <= (near - 1.5) ** 2)
    # for a signed distance function the first-order distance is exact
    assert np.allclose(ps.distance_to_implicit(im.Sphere(1.5, sdf=True), X), exact)


def test_project_to_implicit_torus_lands_on_surface():
    T = im.Torus(1.0, 0.3)
    X = np.array([[1.2, 0.1, 0.2], [0.0, 0.9, -0.1], [-1.3, 0.0, 0.05]])
    Y = ps.project_to_implicit(T, X)
    assert np.allclose(T(Y), 0, atol=1e-10)
    exact = np.abs(im.Torus(1.0, 0.3, sdf=True)(X))
    dn = ps.distance_to_implicit(T, X, method="newton")
    assert np.all(dn >= exact - 1e-12) and np.allclose(dn, exact, atol=2e-3)     # an upper bound, close


def test_distance_to_implicit_with_plain_callable():
    f = lambda X: X[:, 2] - 1.0          # noqa: E731
    assert np.allclose(ps.distance_to_implicit(f, [[0.0, 0.0, 3.0]]), [2.0])


def brute_distance(V, F, X):
    A, B, C = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    k, m = len(X), len(F)
    Y, _ = ps.closest_point_triangles(np.repeat(X, m, 0), np.tile(A, (k, 1)), np.tile(B, (k, 1)), np.tile(C, (k, 1)))
    return np.linalg.norm(np.repeat(X, m, 0) - Y, axis=1).reshape(k, m)


def test_closest_point_triangles_vs_trimesh():
    from trimesh.triangles import closest_point
    T = RNG.normal(size=(400, 3, 3))
    X = RNG.normal(size=(400, 3)) * 2
    Y, bary = ps.closest_point_triangles(X, T[:, 0], T[:, 1], T[:, 2])
    assert np.allclose(Y, closest_point(T, X), atol=1e-10)
    assert np.all(bary >= 0) and np.allclose(bary.sum(1), 1)
    assert np.allclose(np.einsum("ij,ijk->ik", bary, T), Y)


def test_closest_point_triangle_all_regions():
    A, B, C = np.array([[0.0, 0, 0]]), np.array([[1.0, 0, 0]]), np.array([[0.0, 1, 0]])
    cases = {(-1, -1, 1): [0, 0, 0], (2, -1, 0): [1, 0, 0], (-1, 2, 0): [0, 1, 0], (0.5, -1, 0): [0.5, 0, 0],
             (-1, 0.5, 2): [0, 0.5, 0], (1, 1, 0): [0.5, 0.5, 0], (0.25, 0.25, -3): [0.25, 0.25, 0]}
    for x, y in cases.items():
        Y, _ = ps.closest_point_triangles([x], A, B, C)
        assert np.allclose(Y[0], y), (x, Y)


@pytest.mark.parametrize("mesh", ["icosphere", "scan", "torus"])
def test_distance_to_mesh_vs_brute_force(mesh):
    V, F = {"icosphere": lambda: meshgen.icosphere(2), "scan": lambda: meshgen.noisy_scan(800, seed=4),
            "torus": lambda: meshgen.torus(n_major=16, n_minor=8)}[mesh]()
    X = np.concatenate([RNG.normal(size=(60, 3)) * 1.2, RNG.normal(size=(10, 3)) * 20, V[:5] + 1e-9])
    d, f, Y = ps.distance_to_mesh(V, F, X)
    Dall = brute_distance(V, F, X)
    assert np.allclose(d, Dall.min(1), atol=1e-12)
    assert np.allclose(Dall[np.arange(len(X)), f], d, atol=1e-12)       # the reported face attains it
    assert np.allclose(np.linalg.norm(X - Y, axis=1), d)
    # an independent reference: trimesh's per-triangle closest points over all faces
    from trimesh.triangles import closest_point
    T = np.tile(V[F], (len(X), 1, 1))
    Xr = np.repeat(X, len(F), 0)
    dt = np.linalg.norm(closest_point(T, Xr) - Xr, axis=1).reshape(len(X), len(F)).min(1)
    assert np.allclose(d, dt, atol=1e-9)


def test_mesh_distance_analytic_sphere():
    V, F = meshgen.icosphere(4)
    X = RNG.normal(size=(50, 3))
    X = X / np.linalg.norm(X, axis=1, keepdims=True) * 3.0
    d, _, _ = ps.MeshDistance(V, F).query(X)
    assert np.all(np.abs(d - 2.0) < 2e-3) and np.all(d >= 2.0 - 1e-12)   # the inscribed mesh is inside


@pytest.mark.parametrize("call", [
    lambda: ps.knn(P, Q, 0), lambda: ps.knn(P, Q, 501), lambda: ps.knn(P, Q[:, :2], 1),
    lambda: ps.knn(P, Q, 2.5), lambda: ps.knn(np.zeros((0, 3)), Q, 1), lambda: ps.knn([[np.nan, 0, 0]], Q, 1),
    lambda: ps.ball(P, Q, -1.0), lambda: ps.ball(P, Q, np.nan), lambda: ps.ball(P, [[1.0, 2.0]], 1.0),
    lambda: ps.NeighborSearch("abc"), lambda: ps.NeighborSearch(np.ones(3)),
    lambda: ps.distance_to_implicit(im.Sphere(), [[0.0, 0.0, 0.0]]),
    lambda: ps.distance_to_implicit(im.Sphere(), [[0.0, 0.0, 0.0]], method="newton"),
    lambda: ps.distance_to_implicit(im.Sphere(), Q, method="exact"),
    lambda: ps.distance_to_implicit(im.Sphere(), Q[:, :2]), lambda: ps.distance_to_implicit(3, Q),
    lambda: ps.project_to_implicit(im.Sphere(), Q, max_iter=0),
    lambda: ps.project_to_implicit(lambda X: X[:, 0] ** 2 + 1.0, [[1.0, 0, 0]], max_iter=5),
    lambda: ps.project_to_implicit(im.Sphere(), Q, tol=0),
    lambda: ps.distance_to_mesh(*meshgen.icosphere(1), np.zeros((3, 2))),
    lambda: ps.distance_to_mesh(np.zeros((3, 3)), [[0, 1, 3]], Q),
    lambda: ps.distance_to_mesh(*meshgen.icosphere(1), [[np.inf, 0, 0]]),
    lambda: ps.closest_point_triangles(Q, Q, Q, Q[:3]), lambda: ps.closest_point_triangles(Q[:, :2], Q, Q, Q),
    lambda: ps.closest_point_triangles(Q, Q, Q, np.full_like(Q, np.nan)),
])
def test_bad_input(call):
    with pytest.raises(ValueError):
        call()


# --------------------------------------------------------------------------- exercise checker (ch01)

def test_check_knn():
    from geomlab.exercises import ch01

    def good(P, q, k):
        return np.argsort(np.linalg.norm(P - q, axis=1))[:k]

    def farthest(P, q, k):
        return np.argsort(-np.linalg.norm(P - q, axis=1))[:k]

    def off_by_one(P, q, k):
        return np.argsort(np.linalg.norm(P - q, axis=1))[1:k + 1]

    def stub(P, q, k):
        raise NotImplementedError("write me")

    assert ch01.check_knn(good)
    assert not ch01.check_knn(farthest) and not ch01.check_knn(off_by_one)
    r = ch01.check_knn(stub)
    assert not r and not r.implemented and "TODO" in str(r)


def test_knn_of_the_point_set_itself_matches_the_plain_tree_query():
    """Self-queries run in the tree's spatial order; the answer is the tree's, row for row."""
    from scipy.spatial import cKDTree
    for X in (RNG.random((3000, 3)), np.round(RNG.random((800, 3)), 1), RNG.random((400, 2))):   # ties too
        S = ps.NeighborSearch(X)
        assert sorted(S.order.tolist()) == list(range(len(X)))
        for k in (1, 7):
            d, i = S.knn(X, k)
            d0, i0 = cKDTree(X).query(X, k=[*range(1, k + 1)])
            assert np.array_equal(d, d0) and np.array_equal(i, i0)


# ----------------------------------------------------------------------------- self-queries by the grid
# In 3D with numba, NeighborSearch answers self-queries by a compiled grid search that certifies every
# neighbour set by the gap to the (k+1)-th neighbour and hands uncertified rows (ties, far outliers) and
# too uneven clouds to the kd-tree, so the neighbour *sets* must equal cKDTree's, integer for integer
# (and knn's rows, which also leave internal ties to the tree, the tree's rows exactly).  Without numba
# the same tests check the kd-tree path.

def _knn_clouds():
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


KNN_CLOUDS = _knn_clouds()
needs_numba = pytest.mark.skipif(not ps._numba_available(), reason="the grid search needs numba")


@pytest.mark.parametrize("name", list(KNN_CLOUDS))
@pytest.mark.parametrize("k", [3, 16])
def test_self_knn_neighbour_sets_are_the_kd_trees(name, k):
    from scipy.spatial import cKDTree
    X = KNN_CLOUDS[name]
    order, idx = ps.NeighborSearch(X).self_knn(k)
    assert idx.shape == (len(X), k) and idx.dtype == order.dtype == np.int64
    np.testing.assert_array_equal(np.sort(order), np.arange(len(X)))             # a permutation
    mine = np.sort(order[idx], axis=1)                                           # input indices
    _, ref = cKDTree(X).query(X[order], k=[*range(1, k + 1)])
    assert np.array_equal(mine, np.sort(ref, axis=1))
    d = np.linalg.norm(X[order][idx] - X[order][:, None], axis=2)
    assert (np.diff(d, axis=1) >= 0).all()                                       # rows sorted by distance


@pytest.mark.parametrize("name", list(KNN_CLOUDS))
@pytest.mark.parametrize("k", [1, 3, 16])
def test_knn_self_query_by_the_grid_is_the_kd_trees_row_for_row(monkeypatch, name, k):
    from scipy.spatial import cKDTree
    monkeypatch.setattr(ps, "_GRID_KNN_FROM", 0)                                 # the grid for small clouds too
    X = KNN_CLOUDS[name]
    S = ps.NeighborSearch(X)
    d, i = S.knn(X, k)
    d0, i0 = cKDTree(X).query(X, k=[*range(1, k + 1)])
    assert d.dtype == np.float64 and i.dtype == np.int64
    assert np.array_equal(i, i0) and np.array_equal(d, d0)                       # same bits


@needs_numba
def test_grid_search_answers_most_rows_and_builds_no_tree():
    """On a scan every row is certified by the grid: the kd-tree is never built (it is lazy)."""
    X = KNN_CLOUDS["scan"]
    order, idx, dist2, flag = ps._grid_self_knn(X, 16, strict=True)
    assert not flag.any()
    np.testing.assert_allclose(np.sqrt(dist2), np.linalg.norm(X[order][idx] - X[order][:, None], axis=2),
                               rtol=1e-15, atol=0)
    S = ps.NeighborSearch(X)
    S.self_knn(16)
    S.knn(X, 16)
    assert "tree" not in vars(S)
    assert sorted(S.order.tolist()) == list(range(len(X))) and "tree" in vars(S)   # .order builds it


@needs_numba
def test_grid_flags_ties_for_the_tree():
    """The plane grid is all ties: (nearly) every row goes to the tree, more of them for knn (strict)."""
    X = KNN_CLOUDS["plane grid (ties)"]
    loose = ps._grid_self_knn(X, 16, strict=False)[3]
    strict = ps._grid_self_knn(X, 16, strict=True)[3]
    assert strict.all() and loose.sum() > 0.9 * len(X) and not (loose & ~strict).any()


def test_self_knn_covers_every_row_when_k_is_n(monkeypatch):
    X = np.random.default_rng(2).random((16, 3))
    order, idx = ps.NeighborSearch(X).self_knn(16)
    assert (np.sort(idx, axis=1) == np.arange(16)).all()
    monkeypatch.setattr(ps, "_GRID_KNN_FROM", 0)
    d, i = ps.NeighborSearch(X).knn(X, 16)
    assert (np.sort(i, axis=1) == np.arange(16)).all() and (np.diff(d, axis=1) >= 0).all()


@needs_numba
def test_uneven_cloud_goes_to_the_kd_tree():
    rng = np.random.default_rng(5)
    X = np.concatenate([rng.normal(size=(5000, 3)) * 1e-6, [[1e3, 1e3, 1e3]]])    # one cell holds nearly all
    assert ps._grid_self_knn(X, 8, strict=False) is None
    assert ps._grid_self_knn(np.zeros((10, 3)), 4, strict=False) is None        # all points equal
    assert ps._grid_self_knn(X[:, :2], 8, strict=False) is None                 # 2D: the tree
    order, idx = ps.NeighborSearch(X).self_knn(8)
    np.testing.assert_array_equal(order, ps.NeighborSearch(X).order)             # the tree's order


@needs_numba
def test_threaded_grid_search_gives_the_same_bits(monkeypatch):
    X = meshgen.scan_points(30000)[0]
    monkeypatch.setattr(ps, "_GRID_THREADS_FROM", 1000)
    order, idx = ps.NeighborSearch(X).self_knn(16)
    d, i = ps.NeighborSearch(X).knn(X, 16)
    monkeypatch.setattr(ps, "_GRID_THREADS_FROM", 10 ** 9)                        # one thread
    order1, idx1 = ps.NeighborSearch(X).self_knn(16)
    d1, i1 = ps.NeighborSearch(X).knn(X, 16)
    assert np.array_equal(order, order1) and np.array_equal(idx, idx1)
    assert np.array_equal(d, d1) and np.array_equal(i, i1)
