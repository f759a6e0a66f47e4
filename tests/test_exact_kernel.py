"""The compiled window propagation (geomlab/geodesics/exact_kernel.py) equals the pure-Python one.

Both run the same floating-point operations in the same order, so the
windows (every field of every window, the same number on every edge, in
the same order), the vertex distances, the number of processed windows,
``complete``/``radius`` of partial runs and the back-traced paths are
**identical** (compared with ``==``, not to a tolerance) on the course scan
(a region of it: boundary, noise), a bumpy sphere, a torus (saddles), a
planar mesh, an L-shaped plane (reflex boundary corner) and a non-manifold
mesh (run on its repair).
"""
import math

import numpy as np
import pytest

from geomlab import data
from geomlab.geodesics import exact as exact_mod
from geomlab.geodesics.exact import ExactGeodesics, exact_distance
from geomlab.meshgen import defect_nonmanifold_edge, disk, torus
from geomlab.meshpoint import MeshPoint
from test_geodesics_exact import l_shape          # the planar L-shaped grid (reflex corner)

numba = pytest.importorskip("numba")          # the accelerator-free pass skips this file (tests/hide_accelerators.py)
from geomlab.geodesics.exact_kernel import hypot2  # noqa: E402


def scan_region(n_faces=2500):
    """The faces of the course scan nearest to vertex 0 (a disk-like patch with boundary)."""
    V, F = data.load("scan")
    dist = np.linalg.norm(V[F].mean(axis=1) - V[0], axis=1)
    keep = F[np.argsort(dist, kind="stable")[:n_faces]]
    used, inv = np.unique(keep, return_inverse=True)
    return V[used], inv.reshape(keep.shape).astype(np.int64)


def jittered_disk(seed=0):
    V, F = disk(8, 24)
    rng = np.random.default_rng(seed)
    V = V.copy()
    V[1:-24, :2] += rng.uniform(-0.004, 0.004, size=(len(V) - 25, 2))
    return V, F


def both(V, F, sources, **kw):
    py = ExactGeodesics(V, F, method="python").propagate(sources, **kw)
    cc = ExactGeodesics(V, F, method="compiled").propagate(sources, **kw)
    return py, cc


def assert_identical(py, cc, targets=()):
    assert py.method == "python" and cc.method == "compiled"
    assert np.array_equal(py.distance, cc.distance)                      # bit for bit (inf where inf)
    assert py.n_windows_processed == cc.n_windows_processed
    assert py.complete == cc.complete
    assert py.radius == cc.radius or (math.isnan(py.radius) and math.isnan(cc.radius))
    # the wavefront is read from the windows in list order: the same points in the same order
    lev = [0.25 * np.nanmax(np.where(np.isfinite(py.distance), py.distance, np.nan))]
    for a, b in zip(py.wavefront(lev), cc.wavefront(lev)):
        assert np.array_equal(a, b)
    Wp, Wc = py.windows, cc.windows
    assert [len(w) for w in Wp] == [len(w) for w in Wc]
    assert Wp == Wc                                                      # every field of every window
    for t in targets:
        assert np.array_equal(py.path(t), cc.path(t))


def test_scan_region_identical():
    V, F = scan_region()
    py, cc = both(V, F, 0)
    assert py.pseudo_source_vertex.any()                                  # boundary (and saddle) vertices
    assert py.n_windows_processed > 5000
    assert_identical(py, cc, targets=(len(V) - 1, len(V) // 2, MeshPoint(7, (0.2, 0.5, 0.3))))


def test_scan_region_point_and_several_sources_identical():
    V, F = scan_region(1500)
    py, cc = both(V, F, [MeshPoint(100, (0.1, 0.3, 0.6)), 5, MeshPoint(300, (0.0, 0.5, 0.5))])
    assert_identical(py, cc, targets=(17,))


def test_scan_region_partial_runs_identical():
    V, F = scan_region(1500)
    for kw in ({"max_windows": 700}, {"max_windows": 1}, {"max_distance": 0.05}, {"max_distance": 0.0}):
        py, cc = both(V, F, 3, **kw)
        assert not py.complete
        assert_identical(py, cc)


def test_bumpy_sphere_identical():
    V, F = data.load("bumpy_sphere")
    py, cc = both(V, F, 11)
    assert_identical(py, cc, targets=(2000,))


def test_torus_saddles_identical():
    V, F = torus(n_major=20, n_minor=10)
    py, cc = both(V, F, 5)
    assert py.pseudo_source_vertex.any()
    assert_identical(py, cc, targets=(100, 150, 199))


def test_planar_meshes_identical():
    V, F = jittered_disk()
    py, cc = both(V, F, [37, MeshPoint(60, (0.2, 0.3, 0.5))])
    assert_identical(py, cc, targets=(150,))
    V, F = l_shape(4)                                                    # reflex boundary corner
    py, cc = both(V, F, 0)
    assert_identical(py, cc, targets=(len(V) - 1,))


def test_nonmanifold_repair_identical():
    V, F = defect_nonmanifold_edge()
    py, cc = both(V, F, 0)
    assert py.repaired and cc.repaired
    assert_identical(py, cc)


def test_hypot2_is_pythons_math_hypot():
    rng = np.random.default_rng(0)
    x = rng.standard_normal(20000)
    y = x * 10.0 ** rng.uniform(-17, 1, x.size)
    for scale in (1.0, 1e-150, 1e150, 1e-310):
        for a, b in zip((x * scale).tolist(), (y * scale).tolist()):
            assert hypot2(a, b) == math.hypot(a, b)
    assert hypot2(0.0, 0.0) == 0.0 and hypot2(-3.0, 4.0) == 5.0 and hypot2(math.inf, 1.0) == math.inf


def test_method_option(monkeypatch):
    V, F = scan_region(1000)
    assert ExactGeodesics(V, F).method == "compiled"                      # auto, numba installed
    assert ExactGeodesics(*jittered_disk()).method == "compiled"          # at every size (360 faces)
    assert ExactGeodesics(*disk(1, 6)).method == "compiled"               # (6 faces)
    with pytest.raises(ValueError, match="method"):
        ExactGeodesics(V, F, method="fast")
    monkeypatch.setattr(exact_mod, "_numba_available", lambda: False)      # as in a base install
    assert ExactGeodesics(V, F).method == "python"
    with pytest.raises(ValueError, match="numba"):
        ExactGeodesics(V, F, method="compiled")
    assert np.array_equal(exact_distance(V, F, 0), ExactGeodesics(V, F, method="python").propagate(0).distance)


def test_compiled_run_is_reusable():
    V, F = scan_region(800)
    g = ExactGeodesics(V, F, method="compiled")
    d0 = g.propagate(0).distance.copy()
    g.propagate(9)
    assert np.array_equal(g.propagate(0).distance, d0)
    g._W = [[] for _ in g._W]                                            # the lists can be replaced (tests do)
    assert g.distance_at(0) == 0.0


def test_widgets_use_the_compiled_propagation():
    pytest.importorskip("ipywidgets")
    from geomlab.vector_graphics import SurfaceCanvas
    from geomlab.widgets.geodesic_widget import GeodesicWidget
    from geomlab.widgets.vector_graphics_widget import VectorGraphicsWidget
    V, F = scan_region(1200)
    w = GeodesicWidget(V, F, method="exact", sources=[0])
    assert w._exact.method == "compiled"
    assert w.handle_pick(MeshPoint(50, (0.2, 0.3, 0.5)))
    assert np.array_equal(w.distance, exact_distance(V, F, [0, MeshPoint(50, (0.2, 0.3, 0.5))]))
    canvas = SurfaceCanvas(V, F, distance="exact")
    assert np.array_equal(canvas.distance(7), exact_distance(V, F, 7))
    assert canvas._exact.method == "compiled" and canvas.distance(7) is not None   # built once, reused
    vg = VectorGraphicsWidget(V, F, primitive="circle", radius=0.02, distance="exact")
    assert vg.canvas.distance_method == "exact"
    vg.handle_pick(MeshPoint(10, (0.3, 0.3, 0.4)))
    assert vg.curves and not vg.refusal


def test_compiled_edge_records_match_the_numpy_ones():
    # the propagation records of ExactGeodesics: one compiled loop (used with numba) against the
    # vectorised numpy version (used without): same integers, coordinates to rounding of |V| ~ 1
    import numpy as np
    from geomlab import data
    from geomlab.accel import compiled, numba_available
    from geomlab.geodesics import exact as ex
    if not numba_available():
        import pytest
        pytest.skip("numba not installed")
    for name in ("scan", "hemisphere", "disk", "mobius"):
        V, F = data.load(name)
        g = ex.ExactGeodesics(V, F)
        t = g._topo
        args = (g.V, g.F, t.edges, t.edge_faces, t.face_edges, g._L_arr, g._dir)
        (q1, f1, i1), (q2, f2, i2) = ex._edge_records_numpy(*args), compiled(ex._edge_records)(*args)
        assert np.array_equal(i1, i2), name
        assert np.abs(q1 - q2).max() <= 1e-15 and np.abs(f1 - f2).max() <= 1e-15, name
