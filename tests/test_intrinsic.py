"""Intrinsic Delaunay triangulation and Laplacian (geomlab.intrinsic; Fisher et al. 2007)."""

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.spatial import Delaunay

import robust_meshes as rm
from geomlab import laplacian as gl
from geomlab import mesh as gm
from geomlab.geodesics.heat import HeatSolver, heat_distance
from geomlab.intrinsic import (DELAUNAY_TOLERANCE, cotangents_from_lengths, intrinsic_delaunay,
                               intrinsic_delaunay_laplacian)
from geomlab.meshgen import icosphere, mobius


@pytest.fixture(scope="module")
def slivers():
    return rm.sliver_ellipsoid(1000, seed=0)


def face_areas(V, F):
    return 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)


def offdiag(L):
    O = sp.coo_matrix(L - sp.diags(L.diagonal()))
    return O.data


def weight_floor(T):
    """Lower bound of every interior weight allowed by the flip test.

    An edge is kept when cot a + cot b >= -tau (S_f + S_g), S = cot sum of a face
    (= (l1^2 + l2^2 + l3^2) / 4A), so its weight (cot a + cot b) / 2 >= -tau max S.
    """
    S = cotangents_from_lengths(T.lengths, clamp=False).sum(axis=1)
    return -DELAUNAY_TOLERANCE * float(S.max()) * 1.01


def planar_grid(k=6):
    x, y = np.meshgrid(np.arange(k + 1.0), np.arange(k + 1.0))
    V = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    idx = np.arange((k + 1) ** 2).reshape(k + 1, k + 1)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, 1:].ravel(), idx[1:, :-1].ravel()
    F = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return V, F


def cross2(u, v):
    return u[0] * v[1] - u[1] * v[0]


def scrambled_planar(n=150, seed=0, n_flips=400):
    """Points in a disk, Delaunay by qhull, then random extrinsic flips: a non-Delaunay triangulation."""
    rng = np.random.default_rng(seed)
    r, th = np.sqrt(rng.random(n)), 2 * np.pi * rng.random(n)
    P = np.stack([r * np.cos(th), r * np.sin(th)], 1)
    Fd = Delaunay(P).simplices.astype(np.int64)
    P3 = np.column_stack([P, np.zeros(n)])
    F = Fd.copy()
    for _ in range(n_flips):
        f = rng.integers(len(F))
        i = rng.integers(3)
        a, b = F[f, (i + 1) % 3], F[f, (i + 2) % 3]
        g = np.flatnonzero((F == a).any(1) & (F == b).any(1) & (np.arange(len(F)) != f))
        if g.size != 1:
            continue
        g = g[0]
        c, d = F[f, i], np.setdiff1d(F[g], [a, b])[0]
        s0 = cross2(P[a] - P[c], P[b] - P[c])       # orientation of f
        if cross2(P[a] - P[c], P[d] - P[c]) * s0 <= 1e-3 or cross2(P[d] - P[c], P[b] - P[c]) * s0 <= 1e-3:
            continue                                  # quad not (safely) convex at c
        F[f], F[g] = [c, a, d], [c, d, b]
    return P3, F, Fd


# ----------------------------------------------------------------------------- the triangulation

def test_slivers_have_negative_weights_and_result_has_none(slivers):
    V, F = slivers
    assert (offdiag(gl.cotan_laplacian(V, F)) < 0).mean() > 0.05      # the mesh is really bad
    T = intrinsic_delaunay(V, F)
    assert T.converged and T.n_flips > 100 and T.mollify_epsilon == 0.0
    Lw, M = intrinsic_delaunay_laplacian(V, F)
    assert offdiag(Lw).min() >= weight_floor(T)
    # symmetric, rows sum to zero, negative semi-definite (dense spectrum; 1000 vertices)
    assert abs(Lw - Lw.T).max() == 0
    assert abs(Lw @ np.ones(len(V))).max() < 1e-12 * abs(Lw).max()
    ev = np.linalg.eigvalsh(Lw.toarray())
    assert ev.max() < 1e-10 * abs(ev).max()
    # flips keep the surface: the total area, face by face in sum
    assert abs(M.sum() - face_areas(V, F).sum()) < 1e-12 * face_areas(V, F).sum()
    assert abs(T.areas().sum() - face_areas(V, F).sum()) < 1e-12 * face_areas(V, F).sum()


def test_planar_result_is_the_delaunay_triangulation():
    """In the plane, intrinsic = extrinsic flips: the result is qhull's Delaunay triangulation."""
    V, F, Fd = scrambled_planar()
    assert (offdiag(gl.cotan_laplacian(V, F)) < -1e-3).any()
    Lw = gl.cotan_laplacian(V, F, intrinsic_delaunay=True)
    ref = gl.cotan_laplacian(V, Fd)
    assert abs(Lw - ref).max() < 1e-10 * abs(ref).max()
    T = intrinsic_delaunay(V, F)
    assert {tuple(sorted(f)) for f in T.F.tolist()} == {tuple(sorted(f)) for f in Fd.tolist()}
    # every intrinsic length is the straight distance, and hat gradients reproduce u = x exactly
    assert np.allclose(T.lengths, np.linalg.norm(V[T.F[:, [2, 0, 1]]] - V[T.F[:, [1, 2, 0]]], axis=2),
                       rtol=1e-12)
    G, A = T.hat_gradients()
    g = np.einsum("fi,fic->fc", V[T.F, 0], G)
    assert np.allclose(np.linalg.norm(g, axis=1), 1.0, atol=1e-9)


@pytest.mark.parametrize("mesh", ["grid", "icosphere"])
def test_already_delaunay_is_unchanged(mesh):
    V, F = planar_grid() if mesh == "grid" else icosphere(3)
    T = intrinsic_delaunay(V, F)
    assert T.n_flips == 0                      # the grid's right angles (sum exactly pi) stay
    for kind in ("barycentric", "voronoi", "mixed"):
        Lw, M = gl.laplacian_and_mass(V, F, kind=kind, intrinsic_delaunay=True)
        L0, M0 = gl.laplacian_and_mass(V, F, kind=kind)
        assert abs(Lw - L0).max() < 1e-12 and abs(M - M0).max() < 1e-12


def test_matches_robust_laplacian(slivers):
    """Sharp & Crane's implementation (flips on the tufted cover; on a closed mesh the same metric)."""
    robust_laplacian = pytest.importorskip("robust_laplacian")
    V, F = slivers
    Lw, M = intrinsic_delaunay_laplacian(V, F, mollify_factor=0)
    Lr, Mr = robust_laplacian.mesh_laplacian(V, F, mollify_factor=0)
    # the Laplacian of the intrinsic Delaunay triangulation is unique (Bobenko-Springborn);
    # rounding of lengths through ~1000 flips and the two cot formulas: far below 1e-10
    assert abs(Lw + Lr).max() < 1e-10 * abs(Lr).max()
    assert abs(M - Mr).max() < 1e-12 * Mr.max()


def test_compiled_equals_python(slivers):
    pytest.importorskip("numba")
    V, F = slivers
    a = intrinsic_delaunay(V, F, method="python")
    b = intrinsic_delaunay(V, F, method="compiled")
    assert a.n_flips == b.n_flips and np.array_equal(a.F, b.F) and np.array_equal(a.lengths, b.lengths)


def test_auto_compiles_at_every_size(monkeypatch):
    """``method="auto"`` runs the compiled flip loop on any mesh when numba is there (two
    triangles here), the interpreted one without it; both give the same triangulation."""
    import geomlab.intrinsic as intr
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0.5, 0.1, 0], [0.5, -0.1, 0]])
    F = np.array([[0, 1, 2], [1, 0, 3]])          # the long diagonal: one flip makes it Delaunay
    used = []
    real = intr._compiled_kernel
    monkeypatch.setattr(intr, "_compiled_kernel", lambda: used.append(1) or real())
    ref = intrinsic_delaunay(V, F, method="python")
    got = intrinsic_delaunay(V, F)
    assert used == ([1] if intr._numba_available() else [])
    assert ref.n_flips > 0 and got.n_flips == ref.n_flips
    assert np.array_equal(got.F, ref.F) and np.array_equal(got.lengths, ref.lengths)
    monkeypatch.setattr(intr, "_numba_available", lambda: False)         # as in a base install
    used.clear()
    intrinsic_delaunay(V, F)
    assert used == []


def test_orientation_does_not_matter(slivers):
    V, F = slivers
    F2 = F.copy()
    rev = np.random.default_rng(1).random(len(F)) < 0.3
    F2[rev] = F2[rev][:, ::-1]                  # inconsistent orientation across many edges
    L1 = gl.cotan_laplacian(V, F, intrinsic_delaunay=True)
    L2 = gl.cotan_laplacian(V, F2, intrinsic_delaunay=True)
    assert abs(L1 - L2).max() < 1e-10 * abs(L1).max()


def test_non_orientable_mobius():
    V, F = mobius(24, 4)
    V = V * np.array([1.0, 1.0, 3.0])            # stretch: obtuse triangles
    T = intrinsic_delaunay(V, F)
    assert T.converged and T.n_flips > 0
    Lw, M = intrinsic_delaunay_laplacian(V, F)
    bnd = gm.boundary_edges(F)
    inner = sp.coo_matrix(Lw - sp.diags(Lw.diagonal()))
    on_bnd = {tuple(e) for e in np.sort(bnd, axis=1).tolist()}
    w_in = [w for i, j, w in zip(inner.row, inner.col, inner.data) if (min(i, j), max(i, j)) not in on_bnd]
    assert min(w_in) >= weight_floor(T)
    assert abs(M.sum() - face_areas(V, F).sum()) < 1e-12 * face_areas(V, F).sum()
    assert abs(Lw @ np.ones(len(V))).max() < 1e-12 * abs(Lw).max()


def test_non_manifold_edge_sums_back_with_parent():
    V, F = icosphere(2)
    V = V * np.array([1.0, 1.0, 0.3])
    V, F, info = rm.add_fin(V, F)
    assert len(gm.nonmanifold_edges(F)) == 1
    Lw, M = intrinsic_delaunay_laplacian(V, F)
    V2, F2, parent = gm.make_manifold(V, F)
    L2, M2 = intrinsic_delaunay_laplacian(V2, F2)
    P = sp.csr_matrix((np.ones(len(parent)), (np.arange(len(parent)), parent)), shape=(len(V2), len(V)))
    assert abs(Lw - P.T @ L2 @ P).max() < 1e-12 * abs(Lw).max()
    assert abs(M - P.T @ M2 @ P).max() < 1e-15
    assert abs(Lw @ np.ones(len(V))).max() < 1e-12 * abs(Lw).max()


def test_unreferenced_vertices_get_zero_rows(slivers):
    V, F = slivers
    V2, F2 = rm.add_unreferenced(V, F, n=5)[:2]
    Lw, M = intrinsic_delaunay_laplacian(V2, F2)
    extra = np.arange(len(V), len(V2))
    assert abs(Lw[extra]).sum() == 0 and M.diagonal()[extra].sum() == 0
    L0, _ = intrinsic_delaunay_laplacian(V, F)
    assert abs(Lw[:len(V)][:, :len(V)] - L0).max() < 1e-12 * abs(L0).max()


@pytest.mark.parametrize("mollify", [1e-5, 0.0])
def test_degenerate_triangles_stay_finite(mollify):
    V, F, info = rm.degenerate(*rm.bumpy(3))
    assert len(info["zero_area_faces"]) > 0
    T = intrinsic_delaunay(V, F, mollify_factor=mollify)
    Lw, M = intrinsic_delaunay_laplacian(V, F, mollify_factor=mollify)
    assert np.all(np.isfinite(Lw.data)) and np.all(np.isfinite(M.data))
    assert T.converged
    assert (T.mollify_epsilon > 0) == (mollify > 0)
    assert abs(Lw @ np.ones(len(V))).max() < 1e-9 * abs(Lw).max()
    if mollify:
        assert offdiag(Lw).min() >= weight_floor(T)
        # mollification lengthens every edge by eps ~ 1e-5 h: the area grows by O(eps h) per face
        A0 = face_areas(V, F).sum()
        assert A0 < M.sum() < A0 * (1 + 1e-3)


def test_max_flips_bound_warns(slivers):
    V, F = slivers
    with pytest.warns(RuntimeWarning, match="max_flips"):
        T = intrinsic_delaunay(V, F, max_flips=10)
    assert not T.converged and T.n_flips == 10


def test_bad_options_raise():
    V, F = icosphere(1)
    with pytest.raises(ValueError, match="mollify_factor"):
        intrinsic_delaunay(V, F, mollify_factor=-1)
    with pytest.raises(ValueError, match="method"):
        intrinsic_delaunay(V, F, method="fast")
    with pytest.raises(ValueError, match="max_flips"):
        intrinsic_delaunay(V, F, max_flips=-3)
    with pytest.raises(ValueError, match="kind"):
        intrinsic_delaunay_laplacian(V, F, kind="cotan")
    with pytest.raises(ValueError, match="intrinsic_delaunay"):
        gl.cotan_laplacian(V, F, intrinsic_delaunay="yes")
    with pytest.raises(ValueError, match="laplacian"):
        HeatSolver(V, F, laplacian="robust")
    with pytest.raises(ValueError, match="lengths"):
        cotangents_from_lengths(np.ones((2, 2)))


def test_shared_meshes_all_weights_nonnegative(shared_mesh):
    for name in ("cow", "suzanne"):
        V, F = shared_mesh(name)
        assert (offdiag(gl.cotan_laplacian(V, F)) < 0).mean() > 0.05
        T = intrinsic_delaunay(V, F)
        Lw, M = intrinsic_delaunay_laplacian(V, F)
        assert T.converged and offdiag(Lw).min() >= weight_floor(T)
        assert abs(M.sum() - face_areas(V, F).sum()) < 1e-12 * face_areas(V, F).sum()


# ----------------------------------------------------------------------------- heat method

def test_heat_method_error_within_1_2_of_potpourri_robust(slivers):
    """Mean relative error vs the exact distance (pygeodesic) for 4 sources (~3 s)."""
    pp3d = pytest.importorskip("potpourri3d")
    geo = pytest.importorskip("pygeodesic.geodesic")
    V, F = slivers
    ours = HeatSolver(V, F, laplacian="intrinsic_delaunay")
    plain = HeatSolver(V, F)
    ref = pp3d.MeshHeatMethodDistanceSolver(V, F, t_coef=1.0, use_robust=True)
    exact = geo.PyGeodesicAlgorithmExact(V, F)
    err = {"ours": [], "plain": [], "pp3d": []}
    for s in np.random.default_rng(0).choice(len(V), 4, replace=False):
        d = exact.geodesicDistances(np.array([s]), None)[0]
        far = d > 0
        for k, dk in (("ours", ours.distance(int(s))), ("plain", plain.distance(int(s))),
                      ("pp3d", ref.compute_distance(int(s)))):
            err[k].append(np.mean(np.abs(dk[far] - d[far]) / d[far]))
    e = {k: float(np.mean(v)) for k, v in err.items()}
    assert e["ours"] <= 1.2 * e["pp3d"], e
    assert e["plain"] > 2 * e["ours"], e                # and it matters on this mesh


def test_heat_intrinsic_equals_cotan_on_delaunay_mesh():
    V, F = icosphere(3)
    a = heat_distance(V, F, [0, 17])
    b = heat_distance(V, F, [0, 17], laplacian="intrinsic_delaunay")
    assert np.allclose(a, b, atol=1e-10)


# ----------------------------------------------------------------------------- smoothing

def test_implicit_smoothing_obeys_the_maximum_principle(slivers):
    """One backward-Euler step maps a hat function to a non-negative one iff (M - dt L_w)^-1 >= 0."""
    from geomlab.smoothing import ImplicitSmoother, implicit
    V, F = slivers
    Lc = sp.coo_matrix(gl.cotan_laplacian(V, F))
    worst = np.argmin(np.where(Lc.row != Lc.col, Lc.data, 0))
    ks = [Lc.row[worst], Lc.col[worst], 0]           # the ends of the most negative edge
    X = np.zeros((len(V), 3))
    X[ks, [0, 1, 2]] = 1.0
    dt = 0.1 * np.mean(np.linalg.norm(V[F[:, 0]] - V[F[:, 1]], axis=1)) ** 2
    cot = ImplicitSmoother(V, F, dt=dt, boundary="free").step(X)
    idt = ImplicitSmoother(V, F, dt=dt, boundary="free", laplacian="intrinsic_delaunay").step(X)
    assert cot.min() < -1e-4                          # heat flows from cold to hot
    assert idt.min() > -1e-14                         # M-matrix: the inverse is non-negative
    # heat is conserved: 1^T M x' = 1^T M x since 1^T L_w = 0 (M: mixed cells of the intrinsic triangles)
    m = gl.laplacian_and_mass(V, F, intrinsic_delaunay=True)[1].diagonal()
    assert np.allclose(m @ idt, m @ X, rtol=1e-10)
    # the functional API reaches the same operator
    Y = implicit(V, F, dt=dt, laplacian="intrinsic_delaunay", boundary="free", solver="cholesky")
    Z = ImplicitSmoother(V, F, dt=dt, boundary="free", laplacian="intrinsic_delaunay").step(V)
    assert np.allclose(Y, Z, atol=1e-12)


def test_harmonic_fairing_stays_inside_the_fixed_values(slivers):
    from geomlab.smoothing import fair
    V, F = slivers
    fixed = np.flatnonzero(np.abs(V[:, 2]) > 0.15)    # two caps fixed, the belt is free
    X = fair(V, F, fixed, order=1, laplacian="intrinsic_delaunay")
    assert np.array_equal(X[fixed], V[fixed])
    free = np.setdiff1d(np.arange(len(V)), fixed)
    lo, hi = V[fixed].min(axis=0), V[fixed].max(axis=0)
    span = hi - lo
    assert np.all(X[free] >= lo - 1e-12 * span) and np.all(X[free] <= hi + 1e-12 * span)


@pytest.mark.parametrize("s", [1e-60, 1e60])
def test_scale_covariant_near_the_validation_limits(s):
    """Flip test and areas use fourth powers of lengths: fine for coordinates within 1e+-64."""
    import warnings
    V, F = rm.sliver_ellipsoid(300)
    T, (L, M) = intrinsic_delaunay(V, F), intrinsic_delaunay_laplacian(V, F)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        Ts, (Ls, Ms) = intrinsic_delaunay(V * s, F), intrinsic_delaunay_laplacian(V * s, F)
    assert Ts.n_flips == T.n_flips and np.array_equal(Ts.F, T.F)
    assert abs(Ls - L).max() < 1e-12 * abs(L).max()               # L_w is scale invariant
    assert abs(Ms / s ** 2 - M).max() < 1e-12 * M.max()
