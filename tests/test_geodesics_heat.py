"""Tests of the heat method (geomlab.geodesics.heat, §15.4.4)."""
import numpy as np
import pytest

from geomlab.geodesics.heat import HeatSolver, face_gradient, heat_distance, vertex_divergence
from geomlab.laplacian import cotan_laplacian
from geomlab.meshgen import defect_nonmanifold_edge, disk, icosphere
from geomlab.meshpoint import MeshPoint


def great_circle(V, p):
    p = p / np.linalg.norm(p)
    return np.arccos(np.clip(V @ p / np.linalg.norm(V, axis=1), -1, 1))


@pytest.fixture(scope="module")
def sphere():
    V, F = icosphere(5)                     # 20480 faces, unit sphere
    return V, F, HeatSolver(V, F)


def test_sphere_great_circle_within_one_percent(sphere):
    V, F, H = sphere
    for s in (0, 17, 1234):
        d = H.distance(s)
        ex = great_circle(V, V[s])
        far = ex > 0
        rel = np.abs(d - ex)[far] / ex[far]
        assert rel.mean() < 0.01
        assert abs(d[s]) < 1e-12


def test_one_off_equals_solver(sphere):
    V, F, H = sphere
    assert np.allclose(heat_distance(V, F, 5), H.distance(5))


def test_gradient_divergence_adjoint_gives_laplacian():
    V, F = icosphere(2)
    rng = np.random.default_rng(0)
    u = rng.normal(size=len(V))
    assert np.allclose(vertex_divergence(V, F, face_gradient(V, F, u)), cotan_laplacian(V, F) @ u)
    # gradient of a linear function on a flat mesh is exact
    Vd, Fd = disk(6, 12)
    g = face_gradient(Vd, Fd, 2 * Vd[:, 0] - Vd[:, 1])
    assert np.allclose(g, [2, -1, 0])


def test_meshpoint_source_inside_face(sphere):
    V, F, H = sphere
    f = 100
    mp = MeshPoint(f, (0.2, 0.3, 0.5))
    p = np.array(mp.bary) @ V[F[f]]
    d = H.distance(mp)
    ex = great_circle(V, p)
    assert np.mean(np.abs(d - ex)[ex > 0.2] / ex[ex > 0.2]) < 0.01
    # the corners of the source face agree (on average) with the in-face distance
    near = np.linalg.norm(V[F[f]] - p, axis=1)
    assert abs(np.array(mp.bary) @ (d[F[f]] - near)) < 1e-12
    # a MeshPoint at a vertex corner gives the vertex result
    b = np.zeros(3); b[1] = 1
    assert np.allclose(H.distance(MeshPoint(f, b)), H.distance(int(F[f, 1])))


def test_multiple_sources_is_min(sphere):
    V, F, H = sphere
    d = H.distance([0, 50])
    ex = np.minimum(great_circle(V, V[0]), great_circle(V, V[50]))
    assert np.mean(np.abs(d - ex)) < 0.01


def test_flat_disk_with_boundary_average_beats_neumann():
    V, F = disk(20, 48)
    c = int(np.argmin(np.linalg.norm(V - [0.6, 0, 0], axis=1)))   # off-centre: the boundary matters
    ex = np.linalg.norm(V - V[c], axis=1)
    errs = {}
    for bc in ("average", "neumann", "dirichlet"):
        d = heat_distance(V, F, c, boundary=bc)
        errs[bc] = np.abs(d - ex)[ex > 0].mean()
    assert errs["average"] < 0.012
    assert errs["average"] < 0.5 * min(errs["neumann"], errs["dirichlet"])   # Crane et al. §3.3


def test_disconnected_component_is_inf_not_nan():
    V1, F1 = icosphere(2)
    V = np.concatenate([V1, V1 + [3, 0, 0]])
    F = np.concatenate([F1, F1 + len(V1)])
    d = HeatSolver(V, F).distance(0)
    assert not np.any(np.isnan(d))
    assert np.all(np.isinf(d[len(V1):]))
    assert np.all(np.isfinite(d[:len(V1)]))


def test_set_t_equals_constructor_t_and_default_is_h2():
    V, F = icosphere(3)
    H = HeatSolver(V, F)
    E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    E = np.unique(np.sort(E, axis=1), axis=0)
    h = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1).mean()
    assert np.isclose(H.t, h ** 2)
    d1 = H.distance(0)
    H.set_t(30 * H.t)
    d2 = H.distance(0)
    assert not np.allclose(d1, d2)
    assert np.allclose(d2, HeatSolver(V, F, t=30 * h ** 2).distance(0))


@pytest.mark.parametrize("t", [0, -1.0, np.nan, "a"])
def test_bad_t(t):
    V, F = icosphere(1)
    with pytest.raises(ValueError, match="t"):
        HeatSolver(V, F, t=t)


def test_bad_sources():
    V, F = icosphere(1)
    H = HeatSolver(V, F)
    with pytest.raises(ValueError, match="out of range"):
        H.distance(len(V))
    with pytest.raises(ValueError, match="out of range"):
        H.distance(MeshPoint(len(F), (1, 0, 0)))
    with pytest.raises(ValueError, match="sums to"):
        H.distance(MeshPoint(0, (0.5, 0.2, 0.2)))
    with pytest.raises(ValueError, match="empty"):
        H.distance([])
    with pytest.raises(ValueError, match="boundary"):
        HeatSolver(V, F, boundary="robin")


def test_nonmanifold_accepted():
    V, F = defect_nonmanifold_edge()              # per-face operators: no manifold needed
    d = HeatSolver(V, F).distance(0)
    assert d[0] == 0 and np.isfinite(d).all() and (d[1:] > 0).all()


def test_backend_is_reported():
    V, F = icosphere(1)
    assert HeatSolver(V, F).backend in ("ldl", "scipy-splu")


def _check_mesh_calls(f):
    """How many times ``geomlab._validate.check_mesh`` runs during ``f()`` (whatever name it was imported as)."""
    import cProfile
    import pstats
    pr = cProfile.Profile()
    pr.enable()
    f()
    pr.disable()
    return sum(v[1] for k, v in pstats.Stats(pr).stats.items()
               if k[2] == "check_mesh" and k[0].replace("\\", "/").endswith("geomlab/_validate.py"))


def test_one_shot_calls_check_the_mesh_once():
    """heat_distance validates (V, F) once and passes the checked arrays inward (it ran check_mesh 4x)."""
    from geomlab.geodesics import dijkstra, fast_marching
    V, F = icosphere(2)
    assert _check_mesh_calls(lambda: heat_distance(V, F, 0)) == 1
    assert _check_mesh_calls(lambda: fast_marching(V, F, 0)) == 1
    assert _check_mesh_calls(lambda: dijkstra(V, F, 0)) == 1
    # the public entry still refuses bad input
    with pytest.raises(ValueError, match="out of range"):
        heat_distance(V, np.vstack([F, [[0, 1, len(V)]]]), 0)


def test_fused_gradient_divergence_kernel_matches_the_numpy_steps():
    # the compiled one-pass kernel of HeatSolver.distance against the vectorised steps it fuses
    from geomlab import data
    from geomlab._triangle_geometry import integrated_divergence
    from geomlab.geodesics.heat import _unit_gradient_divergence
    V, F = data.load("scan")
    h = HeatSolver(V, F)
    u = h.heat(0)
    u = u / np.abs(u).max()
    u[:50] = u[50]                                    # some faces with a zero gradient
    g = np.einsum("fi,fic->fc", u[h._Fg], h._G)
    nrm = np.linalg.norm(g, axis=1)
    X = -np.divide(g, nrm[:, None], out=np.zeros_like(g), where=nrm[:, None] > 0)
    ref = integrated_divergence(h._G, h._A, h._Fg, X, h.n)
    got = _unit_gradient_divergence(u, h._Fg, h._G, h._A, h.n)       # interpreted
    # same sums in another order: rounding of a few terms of size |A_f G X| ~ max|ref|
    assert np.abs(got - ref).max() <= 1e-13 * np.abs(ref).max()


def _grid_with_extras():
    """A flat grid (its diagonals see two right angles: cotangent weights exactly 0), a second
    component (a sphere) and one unreferenced vertex: every special case of the matrix set-up."""
    n = 7
    g = np.linspace(0.0, 1.0, n)
    X, Y = np.meshgrid(g, g)
    Vg = np.c_[X.ravel(), Y.ravel(), np.zeros(n * n)]
    i, j = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    a = (i * n + j).ravel()
    Fg = np.r_[np.c_[a, a + 1, a + n + 1], np.c_[a, a + n + 1, a + n]]
    Vs, Fs = icosphere(1)
    V = np.r_[Vg, Vs + [3.0, 0.0, 0.0], [[9.0, 9.0, 9.0]]]
    return V, np.r_[Fg, Fs + len(Vg)].astype(np.int64)


@pytest.mark.parametrize("laplacian", ["cotan", "intrinsic_delaunay"])
def test_factorized_matrices_equal_the_scipy_sums_entry_for_entry(laplacian):
    # HeatSolver forms -L + eps M, M - t L and the interior block of M - t L from the data of L;
    # the same floating-point operations as scipy's sums and fancy indexing, so the same bits
    import scipy.sparse as sp
    V, F = _grid_with_extras()
    H = HeatSolver(V, F, laplacian=laplacian)
    L, M = H._Lw, sp.diags(H._Mi, format="csr")
    # the intrinsic Laplacian stores no diagonal entry for the unreferenced vertex: scipy's sum
    assert (H._Lw_diagonal is None) == (laplacian == "intrinsic_delaunay")
    if laplacian == "cotan":
        assert np.array_equal(L.toarray(), cotan_laplacian(V, F).toarray())
        assert np.count_nonzero(L.data == 0) > 10            # zero weights, an empty row: dropped below
    pad = sp.diags((np.bincount(F.ravel(), minlength=len(V)) == 0).astype(float))
    inner = np.flatnonzero(~H._boundary_vertices)
    A = (M - H.t * L + pad).tocsr()
    expected = {"poisson": (-L + H._eps * M + pad).tocsr(), "neumann": A, "dirichlet": A[inner][:, inner]}
    for name, solver in [("poisson", H._poisson), ("neumann", H._heat_n), ("dirichlet", H._heat_d)]:
        got, ref = solver.A, expected[name]
        ref.sort_indices()
        for part in ("indptr", "indices", "data"):
            assert np.array_equal(getattr(got, part), getattr(ref, part)), (name, part)
    assert H._heat_d.A.shape == (len(inner),) * 2 and 0 < len(inner) < len(V)


def test_hat_gradients_equal_the_cross_product_formula_bit_for_bit():
    # _triangle_geometry.hat_gradients_and_areas evaluates np.cross and np.linalg.norm term by
    # term in another memory layout: the same products and sums, so the same bits (a zero-area
    # face included, whose gradients are 0)
    from geomlab import data
    from geomlab._triangle_geometry import hat_gradients_and_areas
    V, F = data.load("bumpy_sphere")[:2]
    V = np.r_[V, [V[F[0, 0]] + 0.5 * (V[F[0, 1]] - V[F[0, 0]])]]
    F = np.r_[F, [[F[0, 0], F[0, 1], len(V) - 1]]]              # degenerate: on the edge of face 0
    P = V[F]
    E = np.roll(P, -2, axis=1) - np.roll(P, -1, axis=1)
    C = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    dbl = np.linalg.norm(C, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(dbl > 0, 1.0 / (dbl * dbl), 0.0)
    G, A = hat_gradients_and_areas(V, F)
    assert np.array_equal(G, np.cross(C[:, None, :], E) * s[:, None, None]) and np.array_equal(A, 0.5 * dbl)
    assert G.flags.c_contiguous and G.shape == (len(F), 3, 3)
    assert A[-1] < 1e-12 * A.max()                              # the degenerate face was built


def test_principal_submatrix_equals_scipy_fancy_indexing():
    # the Dirichlet block's one-pass extraction, on random symmetric patterns with empty rows,
    # no row kept and every row kept
    import scipy.sparse as sp
    from geomlab.geodesics.heat import _principal_submatrix
    rng = np.random.default_rng(3)
    for trial in range(100):
        n = int(rng.integers(1, 25))
        R = sp.random(n, n, density=rng.uniform(0.0, 0.4), random_state=trial, format="csr")
        R = (R + R.T).tocsr()
        R.sort_indices()
        keep = rng.random(n) < [0.0, 1.0, 0.5][trial % 3]
        rows = np.flatnonzero(keep)
        ref = R[rows][:, rows]
        ref.sort_indices()
        got = _principal_submatrix(R, keep)
        assert got.shape == ref.shape == (len(rows), len(rows))
        for part in ("indptr", "indices", "data"):
            assert np.array_equal(getattr(got, part), getattr(ref, part)), (trial, part)
