"""geomlab against independent implementations (libigl, trimesh, potpourri3d, pygeodesic, scipy).

The libraries are installed by the ``test`` extra (so CI always compares);
outside it each is optional (``pytest.importorskip``).  Meshes: the irregular noisy scan (``tests/robust_meshes.scan``), a
smooth icosphere, and the nasty variants wherever the reference is defined
(libigl returns NaN/inf on zero-area faces, trimesh's defects use
``2 pi - sum theta`` on the boundary as well).

Tolerances (and why)
--------------------
* same formula, same floating-point operations up to order:
  relative 1e-12 (cotan Laplacian, masses, areas, volume, defects, Euler
  number, face adjacency, Dijkstra on the edge graph: 1e-12 absolute);
* same formula, different angle routine (libigl's acos vs Kahan's atan2):
  angle-weighted normals within 1e-5 degrees;
* exact polyhedral geodesics (MMP vs Surazhsky et al. in pygeodesic): 1e-9;
* different discretisations of the same quantity (heat method with other
  defaults, fast marching variants, principal curvatures by different
  fits): bounds on the median / 95th percentile of the relative difference,
  stated in each test and checked against the exact distance where possible.
"""
from __future__ import annotations

import os
import sys

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra as sp_dijkstra

sys.path.insert(0, os.path.dirname(__file__))
import robust_meshes as rm  # noqa: E402

from geomlab import ddg, laplacian, meshgen  # noqa: E402
from geomlab import mesh as gm  # noqa: E402
from geomlab.geodesics import dijkstra, exact_distance, fast_marching, heat_distance  # noqa: E402

MANIFOLD_VARIANTS = ["clean", "holes", "seam", "floating", "pinch"]
ALL_VARIANTS = MANIFOLD_VARIANTS + ["fin", "duplicates", "unreferenced", "degenerate"]


@pytest.fixture(scope="module")
def scan_variants():
    V, F = rm.scan(1500, seed=0)
    return rm.variants(V, F, seed=0)


def _rel(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-300))


def _pad(x, n):
    """libigl sizes some outputs by max(F) + 1: pad trailing unreferenced vertices with 0."""
    out = np.zeros(n)
    out[:len(x)] = x
    return out


def _safe_rows(V, F):
    """Referenced vertices away from (near-)degenerate faces, where the references are defined.

    libigl returns NaN/inf on zero-area faces and unclamped cotangents ~1e9 on
    needles (geomlab clamps at COT_CLAMP = 1e6); trimesh's angles are NaN at
    coincident vertices.  Drop the vertices of faces with an angle < 1e-5 rad
    and their neighbours.
    """
    with np.errstate(all="ignore"):
        theta = ddg.corner_angles(V, F)
    bad = np.zeros(len(V), dtype=bool)
    bad[F[~(theta.min(axis=1) > 1e-5)].ravel()] = True
    # and their neighbours' rows still contain the bad entries: drop them too
    nb = np.zeros(len(V), dtype=bool)
    nb[F[np.isin(F, np.flatnonzero(bad)).any(axis=1)].ravel()] = True
    used = np.bincount(F.ravel(), minlength=len(V)) > 0
    return ~(bad | nb) & used


# ----------------------------------------------------------------------------- libigl

@pytest.mark.parametrize("variant", ALL_VARIANTS)
def test_igl_cotmatrix_and_massmatrix(scan_variants, variant):
    igl = pytest.importorskip("igl")
    V, F, _ = scan_variants[variant]
    n = len(V)
    L = laplacian.cotan_laplacian(V, F)
    with np.errstate(all="ignore"):
        Li = igl.cotmatrix(V, F)
        Mv = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI).diagonal()
        Mb = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_BARYCENTRIC).diagonal()
    Li = sp.csr_matrix(Li, shape=(n, n)) if Li.shape == (n, n) else sp.csr_matrix(
        (Li.tocoo().data, (Li.tocoo().row, Li.tocoo().col)), shape=(n, n))
    M = laplacian.mass_matrix(V, F, kind="mixed").diagonal()
    Mbar = laplacian.mass_matrix(V, F, kind="barycentric").diagonal()
    ok = _safe_rows(V, F)
    D = (L - Li).tocsr()[ok]
    assert abs(D).max() <= 1e-12 * abs(L).max()
    assert np.abs(M - _pad(Mv, n))[ok].max() <= 1e-12 * M.max()
    assert np.abs(Mbar - _pad(Mb, n)).max() <= 1e-9 * Mbar.max()          # needles: 1e-11 differences


@pytest.mark.parametrize("variant", MANIFOLD_VARIANTS + ["unreferenced", "degenerate"])
def test_igl_gaussian_curvature_is_angle_defect(scan_variants, variant):
    igl = pytest.importorskip("igl")
    V, F, _ = scan_variants[variant]
    d = ddg.angle_defect(V, F)
    with np.errstate(all="ignore"):
        g = _pad(igl.gaussian_curvature(V, F), len(V))
    b = ddg.boundary_vertices(V, F)
    ok = np.isfinite(g) & _safe_rows(V, F)
    assert np.abs(d - g)[ok & ~b].max() < 1e-12
    if b.any():
        assert np.abs(g - d - np.pi)[ok & b].max() < 1e-12     # geomlab: pi - sum on the boundary


@pytest.mark.parametrize("variant", ALL_VARIANTS)
def test_igl_per_vertex_normals(scan_variants, variant):
    igl = pytest.importorskip("igl")
    V, F, _ = scan_variants[variant]
    N = ddg.vertex_normals(V, F, weighting="angle")
    with np.errstate(all="ignore"):
        Ni = igl.per_vertex_normals(V, F, igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_ANGLE)
        Na = igl.per_vertex_normals(V, F, igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_AREA)
    used = np.bincount(F.ravel(), minlength=len(V)) > 0
    ok = used & np.isfinite(Ni).all(axis=1) & _safe_rows(V, F)
    ang = np.degrees(np.arccos(np.clip(np.einsum("ij,ij->i", N[ok], Ni[ok]), -1, 1)))
    assert ang.max() < 1e-5
    Nar = ddg.vertex_normals(V, F, weighting="area")
    ok = used & np.isfinite(Na).all(axis=1)
    assert np.abs(Nar[ok] - Na[ok]).max() < 1e-10
    assert np.all(N[~used] == 0)                    # geomlab documents zero normals for unreferenced vertices


def test_igl_boundary_loop(scan_variants):
    igl = pytest.importorskip("igl")
    for variant in ("holes", "seam"):
        V, F, _ = scan_variants[variant]
        ref = igl.boundary_loop(F)                  # libigl: the longest loop
        loops = gm.boundary_loops(F)
        longest = max(loops, key=len)
        assert len(ref) == len(longest)
        # same cycle up to the starting point (and orientation: both follow the faces)
        k = int(np.flatnonzero(longest == ref[0])[0])
        assert np.array_equal(np.roll(longest, -k), ref) or np.array_equal(np.roll(longest[::-1], -(len(longest) - 1 - k)), ref)


@pytest.mark.parametrize("shape", ["sphere", "scan"])
def test_igl_principal_curvature(shape):
    igl = pytest.importorskip("igl")
    if shape == "sphere":
        V, F = meshgen.icosphere(4, radius=2.0)
    else:
        V, F = rm.scan(3000, seed=2, noise=0.0)
    k = ddg.principal_curvatures(V, F)
    kmax, kmin = np.maximum(k[0], k[1]), np.minimum(k[0], k[1])
    _, _, pv1, pv2 = igl.principal_curvature(V, F)[:4]
    imax, imin = np.maximum(pv1, pv2), np.minimum(pv1, pv2)
    if shape == "sphere":   # both ~ 1/r = 0.5; a 2-ring quadric fit is biased by ~rho^2/r^2 (~3 % here)
        assert np.allclose(np.abs(kmax), 0.5, rtol=0.05) and np.allclose(np.abs(kmin), 0.5, rtol=0.05)
        assert np.allclose(np.abs(imax), 0.5, rtol=0.05) and np.allclose(np.abs(imin), 0.5, rtol=0.05)
    else:                                         # different fits: agree on the mean curvature on average
        Hg = 0.5 * (kmax + kmin)
        Hi = 0.5 * (imax + imin)
        s = np.sign(np.median(Hg) * np.median(Hi))
        rel = np.abs(Hg - s * Hi) / np.maximum(np.abs(Hi), 1e-3)
        assert np.median(rel) < 0.15


# ----------------------------------------------------------------------------- trimesh

@pytest.mark.parametrize("variant", ALL_VARIANTS)
def test_trimesh_topology_and_measures(scan_variants, variant):
    trimesh = pytest.importorskip("trimesh")
    V, F, _ = scan_variants[variant]
    tm = trimesh.Trimesh(V, F, process=False)
    assert tm.euler_number == gm.euler_characteristic(F) + 0 * len(V)  # both ignore unreferenced vertices
    assert tm.area == pytest.approx(ddg.surface_area(V, F), rel=1e-12)
    if variant in ("clean", "floating", "degenerate", "unreferenced"):
        assert tm.volume == pytest.approx(ddg.volume(V, F), rel=1e-10)
    if variant not in ("fin", "duplicates"):
        used = np.bincount(F.ravel(), minlength=len(V)) > 0
        b = ddg.boundary_vertices(V, F)
        d = ddg.angle_defect(V, F) + np.pi * b            # trimesh: 2 pi - sum theta everywhere
        ok = used & _safe_rows(V, F)
        assert np.abs(tm.vertex_defects - d)[ok].max() < 1e-12


@pytest.mark.parametrize("variant", ["clean", "holes", "seam", "pinch", "floating"])
def test_trimesh_face_adjacency(scan_variants, variant):
    trimesh = pytest.importorskip("trimesh")
    from geomlab import adjacency
    V, F, _ = scan_variants[variant]
    tm = trimesh.Trimesh(V, F, process=False)
    ref = {tuple(sorted(p)) for p in tm.face_adjacency.tolist()}
    A = sp.triu(adjacency.Adjacency(F, n_vertices=len(V)).matrix("ff"), 1).tocoo()
    ours = set(zip(A.row.tolist(), A.col.tolist()))
    assert ours == ref


# ----------------------------------------------------------------------------- geodesics

@pytest.fixture(scope="module")
def geo_mesh():
    V, F = rm.scan(800, seed=4)
    return V, F


def _exact_ref(V, F, s):
    pyg = pytest.importorskip("pygeodesic.geodesic")
    alg = pyg.PyGeodesicAlgorithmExact(V, F)
    d, _ = alg.geodesicDistances(np.array([s]), None)
    return d


def test_exact_vs_pygeodesic(geo_mesh):
    V, F = geo_mesh
    ref = _exact_ref(V, F, 0)
    d = exact_distance(V, F, 0)
    assert np.abs(d - ref).max() < 1e-9


def test_exact_vs_pygeodesic_with_holes():
    V, F = rm.scan(600, seed=5)
    V, F, _ = rm.punch_holes(V, F, radii=(0.15, 0.3), seed=5)
    s = int(F[0, 0])
    ref = _exact_ref(V, F, s)
    d = exact_distance(V, F, s)
    assert np.abs(d - ref).max() < 1e-9


def test_heat_vs_potpourri3d(geo_mesh):
    pp3d = pytest.importorskip("potpourri3d")
    V, F = geo_mesh
    ex = _exact_ref(V, F, 0)
    ours = heat_distance(V, F, 0)
    ref = pp3d.MeshHeatMethodDistanceSolver(V, F, t_coef=1.0).compute_distance(0)
    m = ex > 0.1
    e_ours = np.abs(ours - ex)[m] / ex[m]
    e_ref = np.abs(ref - ex)[m] / ex[m]
    # same method, t = h^2 (geomlab: mean edge length; potpourri3d: mean edge length squared too)
    assert np.median(np.abs(ours - ref)[m] / ex[m]) < 0.02
    assert np.median(e_ours) < max(2 * np.median(e_ref), 0.03)
    assert np.percentile(e_ours, 95) < max(2 * np.percentile(e_ref, 95), 0.08)


def test_heat_vs_potpourri3d_with_holes_and_seam():
    pp3d = pytest.importorskip("potpourri3d")
    V, F = rm.scan(800, seed=4)
    V, F, _ = rm.punch_holes(V, F, radii=(0.15,), seed=4)
    V, F, _ = rm.cut_seam(V, F)
    s = int(F[0, 0])
    ours = heat_distance(V, F, s)
    ref = pp3d.MeshHeatMethodDistanceSolver(V, F, t_coef=1.0).compute_distance(s)
    m = ref > 0.1
    assert np.isfinite(ours).all()
    assert np.median(np.abs(ours - ref)[m] / ref[m]) < 0.05


def test_fast_marching_vs_potpourri3d(geo_mesh):
    pp3d = pytest.importorskip("potpourri3d")
    V, F = geo_mesh
    ex = _exact_ref(V, F, 0)
    ours = fast_marching(V, F, 0)
    ref = pp3d.MeshFastMarchingDistanceSolver(V, F).compute_distance([[(0, [])]]) \
        if hasattr(pp3d, "MeshFastMarchingDistanceSolver") else None
    m = ex > 0.1
    e_ours = np.abs(ours - ex)[m] / ex[m]
    assert np.median(e_ours) < 0.03
    if ref is not None:
        e_ref = np.abs(np.asarray(ref) - ex)[m] / ex[m]
        assert np.median(e_ours) < max(2 * np.median(e_ref), 0.02)


@pytest.mark.parametrize("variant", ["clean", "holes", "seam", "floating", "unreferenced", "degenerate"])
def test_dijkstra_vs_scipy(scan_variants, variant):
    V, F, _ = scan_variants[variant]
    E = gm.edges(F)
    w = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
    n = len(V)
    # scipy treats explicit zeros as missing edges: a coincident-vertex edge gets a tiny weight instead
    G = sp.csr_matrix((np.r_[w, w] + (np.r_[w, w] == 0) * 1e-300, (np.r_[E[:, 0], E[:, 1]], np.r_[E[:, 1], E[:, 0]])),
                      shape=(n, n))
    s = int(F[0, 0])
    ref = sp_dijkstra(G, indices=s)
    d = dijkstra(V, F, s)
    assert np.array_equal(np.isinf(d), np.isinf(ref))
    fin = np.isfinite(ref)
    assert np.abs(d[fin] - ref[fin]).max() < 1e-12
