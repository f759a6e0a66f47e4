"""Tests of geomlab.smoothing: noise and area reduction, stability, volume, spectral, fairing, bad input."""
import numpy as np
import pytest

from geomlab import meshgen, smoothing as S
from geomlab.ddg import surface_area
from geomlab.laplacian import laplacian_and_mass


def volume(V, F):
    """Signed enclosed volume (divergence theorem), independent of geomlab."""
    return float(np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6)


def noisy_sphere(sub=3, noise=0.02, seed=0):
    V, F = meshgen.icosphere(sub)
    rng = np.random.default_rng(seed)
    return V * (1 + noise * rng.standard_normal((len(V), 1))), F


def sphere_error(X):
    return float(np.sqrt(np.mean((np.linalg.norm(X, axis=1) - 1) ** 2)))


def scan_error(X):
    """RMS distance (along the exact normal) to the noise-free scan surface."""
    P, N = meshgen.scan_surface(X)
    return float(np.sqrt(np.mean(np.einsum("ij,ij->i", X - P, N) ** 2)))


V0, F0 = noisy_sphere()
SCAN = meshgen.noisy_scan(1500, noise=0.01, hole=True, seed=3)


@pytest.mark.parametrize("method", ["explicit", "implicit", "taubin", "optimize"])
@pytest.mark.parametrize("laplacian", ["cotan", "uniform"])
def test_smoothing_reduces_noise_and_area(method, laplacian):
    e0, a0 = sphere_error(V0), surface_area(V0, F0)
    h = S.explicit_step_limit(V0, F0, laplacian=laplacian)
    X = {"explicit": lambda: S.explicit(V0, F0, step=0.4 * h, iterations=10, laplacian=laplacian),
         "implicit": lambda: S.implicit(V0, F0, dt=5 * h, iterations=2, laplacian=laplacian),
         "taubin": lambda: S.taubin(V0, F0, lam=0.4 * h, mu=-0.42 * h, iterations=10, laplacian=laplacian),
         "optimize": lambda: S.optimize(V0, F0, weight=(1 / h) ** 2 / 4, laplacian=laplacian)}[method]()
    # noise relative to a sphere refitted to the result (plain shrinkage is not noise)
    Xs = X / np.linalg.norm(X, axis=1).mean()
    assert sphere_error(Xs) < 0.5 * e0
    assert surface_area(X, F0) < a0


def test_scan_noise_reduced_measured_against_clean_surface():
    V, F = SCAN
    e0 = scan_error(V)
    for X in (S.implicit(V, F, dt=1e-3, iterations=1),
              S.taubin(V, F, iterations=10),
              S.optimize(V, F, weight=1e5)):
        assert scan_error(X) < 0.75 * e0


def test_explicit_stability_limit():
    h = S.explicit_step_limit(V0, F0)
    op = S.SmoothingOperator(V0, F0, "cotan", "fixed")
    ev = np.linalg.eigvals(np.diag(1 / op.m) @ (-op.W.toarray()))
    assert h == pytest.approx(2 / ev.real.max(), rel=1e-4)            # dense check of 2/lambda_max
    below = S.explicit(V0, F0, step=0.95 * h, iterations=200)
    assert np.abs(below).max() < 1.1
    d40, d80 = (np.abs(S.explicit(V0, F0, step=1.1 * h, iterations=it) - V0).max() for it in (40, 80))
    assert d80 > 100 * d40                                           # grows like |1 - 2.2|^t = 1.2^t
    with pytest.raises(ValueError, match="2/lambda_max"):             # blows up: raised, never NaN
        S.explicit(V0, F0, step=1.5 * h, iterations=5000)
    assert S.explicit_step_limit(V0, F0, laplacian="uniform") >= 1.0


def test_implicit_stable_for_huge_dt_and_matches_solvers():
    X = S.implicit(V0, F0, dt=1e8, iterations=3)
    assert np.all(np.isfinite(X))
    c = (V0 * np.asarray(laplacian_and_mass(V0, F0)[1].diagonal())[:, None]).sum(0) / surface_area(V0, F0)
    assert np.abs(X - c).max() < 1e-4                                 # collapses to the centroid
    s1 = S.ImplicitSmoother(V0, F0, dt=1e-3, solver="cholesky")
    s2 = S.ImplicitSmoother(V0, F0, dt=1e-3, solver="cg")
    np.testing.assert_allclose(s1.step(V0), s2.step(V0), atol=1e-8)
    np.testing.assert_allclose(s1.run(V0, 3), S.implicit(V0, F0, dt=1e-3, iterations=3), atol=1e-10)
    Y = S.implicit(V0, F0, dt=1e-3, iterations=2, update_operator=True)
    assert np.all(np.isfinite(Y)) and sphere_error(Y / np.linalg.norm(Y, axis=1).mean()) < sphere_error(V0)


def test_boundary_fixed_or_free():
    V, F = SCAN
    from geomlab.mesh import boundary_edges
    b = np.unique(boundary_edges(F))
    for func in (lambda bd: S.implicit(V, F, dt=1e-3, boundary=bd),
                 lambda bd: S.explicit(V, F, step=0.5, iterations=5, laplacian="uniform", boundary=bd),
                 lambda bd: S.taubin(V, F, iterations=3, boundary=bd),
                 lambda bd: S.optimize(V, F, weight=1e5, boundary=bd)):
        Xf = func("fixed")
        assert np.array_equal(Xf[b], V[b])
        Xm = func("free")
        assert np.abs(Xm[b] - V[b]).max() > 1e-4


def test_taubin_keeps_volume_laplacian_shrinks():
    vol0 = volume(V0, F0)
    Xt = S.taubin(V0, F0, lam=0.5, mu=-0.53, iterations=20)
    Xl = S.explicit(V0, F0, step=0.5, iterations=20, laplacian="uniform")
    assert abs(volume(Xt, F0) / vol0 - 1) < 0.02                    # stated bound: within 2 %
    assert volume(Xl, F0) / vol0 < 0.9                               # plain Laplacian loses > 10 %
    assert sphere_error(Xt) < 0.5 * sphere_error(V0)


def test_spectral_all_eigenvectors_reproduce_input():
    V, F = noisy_sphere(sub=1)
    B = S.SpectralBasis(V, F, len(V))
    np.testing.assert_allclose(B.reconstruct(len(V)), V, atol=1e-10)
    np.testing.assert_allclose(S.spectral(V, F, k=len(V)), V, atol=1e-10)
    G = B.basis.T @ (B.mass[:, None] * B.basis)
    np.testing.assert_allclose(G, np.eye(len(V)), atol=1e-10)        # M-orthonormal
    assert np.all(np.diff(B.eigenvalues) >= -1e-12) and B.eigenvalues[0] < 1e-10
    np.testing.assert_allclose(B.filter(np.ones(len(V))), V, atol=1e-10)


def test_spectral_sphere_eigenvalues_and_low_pass():
    V, F = meshgen.icosphere(4)                                      # 2562 vertices: the ARPACK path
    B = S.SpectralBasis(V, F, 16)
    expected = np.repeat([0, 2, 6, 12], [1, 3, 5, 7])                # l (l + 1) on the unit sphere
    np.testing.assert_allclose(B.eigenvalues, expected, rtol=0.01, atol=1e-8)
    Vn, Fn = noisy_sphere(sub=4, noise=0.02, seed=5)
    Bn = S.SpectralBasis(Vn, Fn, 16)
    assert sphere_error(Bn.reconstruct(16) / 1.0) < 0.5 * sphere_error(Vn)
    X1 = Bn.reconstruct(1)
    assert np.allclose(X1, X1[0])                                    # k = 1: the centroid


def test_optimize_limits():
    s = S.OptimizationSmoother(V0, F0, order=2)
    np.testing.assert_allclose(s.solve(1e14), V0, atol=1e-6)
    X1 = S.optimize(V0, F0, weight=4.0, order=1)
    np.testing.assert_allclose(X1, S.implicit(V0, F0, dt=0.25), atol=1e-8)   # membrane = implicit step
    a, b = s.solve(1e3), s.solve(1e5)
    assert np.abs(a - V0).max() > np.abs(b - V0).max()               # smaller weight, smoother


def test_fair_keeps_fixed_and_fills_cap():
    V, F = meshgen.icosphere(3)
    cap = V[:, 2] > 0.6
    Vf = V.copy()
    Vf[cap, 2] = 0.6                                                 # flatten a cap
    fixed = np.flatnonzero(~cap)
    errs = {}
    for order in (1, 2, 3):
        X = S.fair(Vf, F, fixed, order=order)
        assert np.array_equal(X[fixed], Vf[fixed])
        errs[order] = sphere_error(X)
    Xu = S.fair(Vf, F, ~cap, order=2, laplacian="uniform")          # bool mask works too
    assert np.array_equal(Xu[fixed], Vf[fixed])
    assert errs[2] < 0.5 * sphere_error(Vf) and errs[2] < errs[1]   # thin plate bulges back


# ----------------------------------------------------------------------------- bad input

NONMANIFOLD = meshgen.defect_nonmanifold_edge()
PINCHED = meshgen.defect_nonmanifold_vertex()
CALLS = {
    "explicit": lambda V, F: S.explicit(V, F, step=0.1, iterations=1),
    "implicit": lambda V, F: S.implicit(V, F, dt=0.1),
    "taubin": lambda V, F: S.taubin(V, F, lam=0.02, mu=-0.0212, laplacian="cotan"),
    "spectral": lambda V, F: S.spectral(V, F, k=2),
    "optimize": lambda V, F: S.optimize(V, F, weight=1.0),
    "fair": lambda V, F: S.fair(V, F, [0]),
    "limit": lambda V, F: S.explicit_step_limit(V, F),
}


@pytest.mark.parametrize("name", list(CALLS))
def test_nonmanifold_and_bad_meshes(name):
    f = CALLS[name]
    for V, F in (NONMANIFOLD, PINCHED):          # accepted: L_w and M are sums over faces
        out = np.asarray(f(V, F))
        assert np.isfinite(out).all()
        if out.ndim == 2:
            assert out.shape == V.shape
    with pytest.raises(ValueError, match="NaN"):
        f(V0 * np.nan, F0)
    with pytest.raises(ValueError, match="out of range"):
        f(V0[:10], F0)


@pytest.mark.parametrize("name", ["explicit", "implicit", "taubin", "optimize", "limit"])
def test_zero_area_vertex_raises(name):
    V = np.array([[0., 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]])
    F = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 1], [1, 3, 2]])       # closed but flat: zero areas
    with pytest.raises(ValueError, match="dual area"):
        CALLS[name](V, F)


@pytest.mark.parametrize("call, msg", [
    (lambda: S.explicit(V0, F0, step=0, iterations=1), "step"),
    (lambda: S.explicit(V0, F0, step=0.1, iterations=-1), "iterations"),
    (lambda: S.explicit(V0, F0, step=0.1, iterations=1, laplacian="graph"), "laplacian"),
    (lambda: S.implicit(V0, F0, dt=-1.0), "dt"),
    (lambda: S.implicit(V0, F0, dt=1.0, boundary="open"), "boundary"),
    (lambda: S.implicit(V0, F0, dt=1.0, solver="lu"), "solver"),
    (lambda: S.taubin(V0, F0, lam=0.5, mu=-0.4), "mu"),
    (lambda: S.taubin(V0, F0, lam=-0.5, mu=-0.6), "lam"),
    (lambda: S.taubin(V0, F0, lam=0.5, mu=float("nan")), "mu"),
    (lambda: S.spectral(V0, F0, k=0), "k"),
    (lambda: S.spectral(V0, F0, k=len(V0) + 1), "k"),
    (lambda: S.SpectralBasis(V0, F0, 5).reconstruct(6), "k"),
    (lambda: S.optimize(V0, F0, weight=0.0), "weight"),
    (lambda: S.optimize(V0, F0, weight=1.0, order=3), "order"),
    (lambda: S.fair(V0, F0, [], order=2), "empty"),
    (lambda: S.fair(V0, F0, [10**6]), "out of range"),
    (lambda: S.fair(V0, F0, [0], order=4), "order"),
    (lambda: S.ImplicitSmoother(V0, F0, dt=1.0).step(V0[:5]), "rows"),
])
def test_bad_parameters(call, msg):
    with pytest.raises(ValueError, match=msg):
        call()


def test_fair_component_without_fixed_vertex():
    V1, F1 = meshgen.icosphere(1)
    V = np.concatenate([V1, V1 + 3])
    F = np.concatenate([F1, F1 + len(V1)])
    with pytest.raises(ValueError, match="component"):
        S.fair(V, F, [0])


def test_unreferenced_vertices_do_not_move():
    V = np.concatenate([V0, [[7.0, 7.0, 7.0]]])
    X = S.implicit(V, F0, dt=1e-2)
    assert np.array_equal(X[-1], V[-1])
    Y = S.spectral(V, F0, k=3)                   # the basis lives on the referenced vertices
    assert np.array_equal(Y[-1], V[-1])
    np.testing.assert_allclose(Y[:-1], S.spectral(V0, F0, k=3), rtol=0, atol=1e-12)
    with pytest.raises(ValueError, match="k"):
        S.spectral(V, F0, k=len(V))              # more than the referenced vertices


# ----------------------------------------------------------------------------- chapter 10 exercise checkers

def test_ch10_checkers_accept_reference_and_reject_wrong():
    from geomlab.exercises import ch10
    from geomlab.laplacian import cotan_laplacian

    assert ch10.check_explicit_step(lambda V, L, h: V + h * (L @ V))
    assert not ch10.check_explicit_step(lambda V, L, h: V - h * (L @ V))          # wrong sign
    ref = lambda V, L, lam, mu, it: S_taubin_matrix(V, L, lam, mu, it)
    assert ch10.check_taubin(ref)
    assert not ch10.check_taubin(lambda V, L, lam, mu, it: S_taubin_matrix(V, L, lam, lam, it))  # no inflation

    def fairing(V, F, fixed):
        Lw = cotan_laplacian(V, F).tocsr()
        free = np.setdiff1d(np.arange(len(V)), fixed)
        X = V.copy()
        import scipy.sparse.linalg as spla
        X[free] = spla.splu(Lw[free][:, free].tocsc()).solve(-(Lw[free][:, fixed] @ V[fixed]))
        return X
    assert ch10.check_fairing(fairing)
    assert not ch10.check_fairing(lambda V, F, fixed: V.copy())                  # did nothing


def S_taubin_matrix(V, L, lam, mu, it):
    X = V.copy()
    for _ in range(it):
        X = X + lam * (L @ X)
        X = X + mu * (L @ X)
    return X


def test_ch10_stubs_report_todo():
    from geomlab.exercises import ch10

    def my_stub(*args):
        raise NotImplementedError
    for check in (ch10.check_explicit_step, ch10.check_taubin, ch10.check_fairing):
        r = check(my_stub)
        assert not r and not r.implemented and str(r).startswith("TODO")
