"""Tests of fast marching on triangle meshes (§15.4.2)."""
import numpy as np
import pytest

from geomlab.geodesics.exact import exact_distance
from geomlab.geodesics.fast_marching import FastMarching, fast_marching, fmm_update
from geomlab.meshgen import defect_nonmanifold_edge, disk, icosphere
from geomlab.meshpoint import MeshPoint


def test_local_update_is_a_plane_wave():
    rng = np.random.default_rng(0)
    for _ in range(20):
        n = rng.normal(size=2)
        n /= np.linalg.norm(n)                     # wave direction
        a = -n * rng.uniform(0.5, 1) + rng.normal(scale=0.3, size=2)
        b = -n * rng.uniform(0.5, 1) - rng.normal(scale=0.3, size=2)
        # upwind only if -n lies between a and b
        cross = lambda u, v: u[0] * v[1] - u[1] * v[0]
        if not (np.sign(cross(a, -n)) == np.sign(cross(-n, b)) == np.sign(cross(a, b))):
            continue
        T0 = 2.0
        TA, TB = T0 + a @ n, T0 + b @ n            # plane wave T(x) = T0 + n.x, T(C=0) = T0
        assert fmm_update([a], [b], [TA], [TB])[0] == pytest.approx(T0, abs=1e-12)


def test_local_update_falls_back_to_dijkstra_when_not_upwind():
    # wave along +y: -grad points outside the angle between a and b (both on the x axis side)
    a, b = np.array([1.0, 0.0]), np.array([1.0, 0.1])
    TA, TB = 0.0, 5.0
    assert fmm_update([a], [b], [TA], [TB])[0] == pytest.approx(min(TA + 1, TB + np.hypot(1, 0.1)))


def test_sphere_error_and_first_order_convergence():
    errs, hs = [], []
    for s in (3, 4, 5):
        V, F = icosphere(s)
        ex = np.arccos(np.clip(V @ V[0], -1, 1))
        # exact values in a fixed geodesic ball remove the point-source singularity,
        # leaving the O(h) error of the scheme
        d = FastMarching(V, F).distance(initial=np.where(ex < 0.4, ex, np.inf))
        errs.append(np.abs(d - ex).mean())
        E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]]])
        hs.append(np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1).mean())
    order = np.polyfit(np.log(hs), np.log(errs), 1)[0]
    assert 0.8 < order < 1.3, (order, errs)
    # from a single vertex the error also decreases (more slowly: O(h log 1/h) near the source)
    V, F = icosphere(5)
    ex = np.arccos(np.clip(V @ V[0], -1, 1))
    assert np.abs(fast_marching(V, F, 0) - ex).mean() < 0.015


def test_unfolding_obtuse_triangles_helps():
    V, F = disk(16, 48)                           # many obtuse triangles near the rim
    c = int(np.argmin(np.linalg.norm(V - [0.5, 0.1, 0], axis=1)))
    ex = np.linalg.norm(V - V[c], axis=1)
    fm = FastMarching(V, F)
    assert fm.n_virtual > 0
    e_unf = np.abs(fm.distance(c) - ex).mean()
    e_raw = np.abs(FastMarching(V, F, unfold=False).distance(c) - ex).mean()
    assert e_unf < e_raw
    assert np.all(fm.distance(c) >= ex - 1e-12)   # never shorter than the straight line


def test_meshpoint_source_and_exactness_in_the_source_face():
    V, F = icosphere(3)
    mp = MeshPoint(12, (0.5, 0.3, 0.2))
    d = fast_marching(V, F, mp)
    p = np.array(mp.bary) @ V[F[12]]
    assert np.allclose(d[F[12]], np.linalg.norm(V[F[12]] - p, axis=1))
    ex = exact_distance(V, F, mp)
    assert np.abs(d - ex).mean() < 0.05
    assert np.all(d >= ex - 1e-12)


def test_multiple_sources_and_disconnected():
    V1, F1 = icosphere(2)
    V = np.concatenate([V1, V1 + [3, 0, 0]])
    F = np.concatenate([F1, F1 + len(V1)])
    d = fast_marching(V, F, [0, 5])
    assert np.all(np.isinf(d[len(V1):])) and not np.any(np.isnan(d))
    both = np.minimum(fast_marching(V1, F1, 0), fast_marching(V1, F1, 5))
    assert np.all(d[:len(V1)] <= both + 1e-12)       # two fronts can only help each other
    assert np.abs(d[:len(V1)] - both).mean() < 0.01


def test_bad_input():
    V, F = icosphere(1)
    with pytest.raises(ValueError, match="out of range"):
        fast_marching(V, F, -1)
    with pytest.raises(ValueError, match="sums to"):
        fast_marching(V, F, MeshPoint(0, (0.9, 0.9, 0.0)))
    Vn, Fn = defect_nonmanifold_edge()            # accepted: the update is per triangle
    np.testing.assert_allclose(fast_marching(Vn, Fn, 0), np.linalg.norm(Vn - Vn[0], axis=1), atol=1e-12)
    with pytest.raises(ValueError, match="a, b"):
        fmm_update([[1.0, 0]], [[0.0, 1, 0]], [0.0], [0.0])


def _sheared_grid(k, shear):
    """A k x k planar grid sheared by ``shear``: every cell splits into an acute and an obtuse triangle."""
    x, y = np.meshgrid(np.linspace(-1, 1, k), np.linspace(-1, 1, k), indexing="ij")
    V = np.column_stack([x.ravel() + shear * y.ravel(), y.ravel(), np.zeros(k * k)])
    i, j = np.meshgrid(np.arange(k - 1), np.arange(k - 1), indexing="ij")
    a = (i * k + j).ravel()
    F = np.vstack([np.column_stack([a, a + k, a + k + 1]), np.column_stack([a, a + k + 1, a + 1])])
    return V, F.astype(np.int64)


def test_obtuse_grid_is_first_order_in_the_max_norm():
    """Kimmel & Sethian: O(h) in the max norm once obtuse angles are split by unfolding.

    The sheared grid has a 140-degree angle in every cell.  Exact values in a fixed disk
    (radius 0.25) remove the point-source singularity.  Before the unfolding walk was
    fixed (it turned the wrong way, so no obtuse angle was ever split) the max error was
    0.78, 0.71, 0.68 here: no convergence.
    """
    hs, errs = [], []
    for k in (13, 25, 49):
        V, F = _sheared_grid(k, 1.2)
        c = (k * k) // 2
        ex = np.linalg.norm(V - V[c], axis=1)
        fm = FastMarching(V, F)
        C = F.ravel()
        a, b = V[np.roll(F, -1, 1).ravel()] - V[C], V[np.roll(F, -2, 1).ravel()] - V[C]
        interior = ~np.isin(C, np.flatnonzero((np.abs(V[:, 1]) == 1) | (np.abs(V[:, 0] - 1.2 * V[:, 1]) == 1)))
        assert fm.n_virtual >= np.sum(((a * b).sum(1) < 0) & interior) * 0.9     # (almost) every obtuse angle split
        d = fm.distance(initial=np.where(ex <= 0.25, ex, np.inf))
        assert np.all(d >= ex - 1e-12)
        hs.append(2 / (k - 1))
        errs.append(np.abs(d - ex)[ex > 0.3].max())
    orders = np.diff(np.log(errs)) / np.diff(np.log(hs))
    assert np.all(orders > 0.9), (orders, errs)
    assert errs[-1] < 0.03


def test_point_source_error_is_h_log_one_over_h():
    """From a single vertex the max error behaves like C h log(1/h) (the source singularity):
    the observed orders 0.4-0.7 are not a defect of the scheme."""
    ratios = []
    for s in (2, 3, 4):
        V, F = icosphere(s)
        h = np.linalg.norm(V[F[:, 0]] - V[F[:, 1]], axis=1).mean()
        ex = np.arccos(np.clip(V @ V[0], -1, 1))
        ratios.append(np.abs(fast_marching(V, F, 0) - ex).max() / (h * np.log(1 / h)))
    assert 0.1 < min(ratios) and max(ratios) < 0.25 and max(ratios) / min(ratios) < 1.2, ratios


def _fmm_meshes():
    from geomlab import data
    out = [("scan", *data.load("scan")), ("torus", *data.load("torus")), ("genus2", *data.load("genus2")),
           ("nonmanifold edge", *defect_nonmanifold_edge()), ("disk", *disk(16, 48))]
    V, F = icosphere(2)
    out.append(("two spheres", np.concatenate([V, V + [3, 0, 0]]), np.concatenate([F, F + len(V)])))
    out.append(("sheared grid", *_sheared_grid(25, 1.2)))
    return out


@pytest.mark.parametrize("name,V,F", _fmm_meshes(), ids=lambda x: x if isinstance(x, str) else "")
def test_compiled_and_python_give_identical_distances(name, V, F):
    """The numba kernels run the same scalar operations in the same order (the same heap
    order, ties broken by vertex): the unfolded triangles and the distances are bit-identical."""
    pytest.importorskip("numba")
    py, cp = FastMarching(V, F, method="python"), FastMarching(V, F, method="compiled")
    assert (py.method, cp.method) == ("python", "compiled")
    assert py.n_virtual == cp.n_virtual
    for x, y in [(py._rc, cp._rc), (py._ra, cp._ra), (py._rb, cp._rb), (py._la, cp._la), (py._lb, cp._lb),
                 (py._ptr, cp._ptr), (py._by_v, cp._by_v)] + list(zip(py._q, cp._q)):
        assert x.shape == y.shape and np.array_equal(x, y)
    sources = [0, MeshPoint(len(F) // 2, (0.2, 0.3, 0.5)), [0, int(F[-1, 1])]]
    for s in sources:
        a, b = py.distance(s), cp.distance(s)
        assert np.array_equal(a, b), (name, s, np.nanmax(np.abs(a - b)))
        assert np.isfinite(a).any() and not np.isnan(a).any()
    init = np.where(np.arange(len(V)) % 7 == 0, 0.5, np.inf)
    assert np.array_equal(py.distance(initial=init), cp.distance(initial=init))
    u = FastMarching(V, F, unfold=False, method="compiled").distance(0)
    assert np.array_equal(u, FastMarching(V, F, unfold=False, method="python").distance(0))


def test_method_choice(monkeypatch):
    import importlib
    fm = importlib.import_module("geomlab.geodesics.fast_marching")
    V, F = icosphere(1)
    with pytest.raises(ValueError, match="method"):
        FastMarching(V, F, method="fast")
    with pytest.raises(ValueError, match="max_unfold"):
        FastMarching(V, F, max_unfold=-1)
    monkeypatch.setattr(fm, "_numba_available", lambda: False)
    assert FastMarching(V, F).method == "python"
    with pytest.raises(ValueError, match="numba"):
        FastMarching(V, F, method="compiled")
