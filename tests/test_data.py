"""Tests of geomlab.data: every shipped data set loads with its documented topology."""
import numpy as np
import pytest

from geomlab import data, meshgen
from reference_topology import topology


MESHES = [n for n in data.names() if data.describe(n)["kind"] == "mesh"]


def test_names_sorted_and_complete():
    names = data.names()
    assert names == sorted(names) and len(names) == 16
    for must in ("icosphere", "torus", "genus2", "scan", "scan_points", "defect_seam", "mobius"):
        assert must in names


@pytest.mark.parametrize("name", MESHES)
def test_mesh_topology_matches_describe(name):
    info = data.describe(name)
    V, F = data.load(name)
    assert V.dtype == np.float64 and V.shape == (info["n_vertices"], 3)
    assert F.dtype == np.int64 and F.shape == (info["n_faces"], 3)
    t = topology(V, F)
    assert t["chi"] == info["chi"]
    if info["boundary_loops"] is not None:
        assert t["boundary_loops"] == info["boundary_loops"]
    manifold = t["max_faces_per_edge"] <= 2 and not t["bad_vertices"]
    assert manifold == info["manifold"]
    if info["orientable"] is not None:
        assert t["orientable"] == info["orientable"]
    assert t["consistent"] == info["consistently_oriented"]
    if info["genus"] is not None and info["orientable"]:
        assert info["chi"] == 2 - 2 * info["genus"] - info["boundary_loops"]


def test_defects_have_their_defect():
    V, F = data.load("defect_nonmanifold_edge")
    assert topology(V, F)["nonmanifold_edges"] == data.describe("defect_nonmanifold_edge")["nonmanifold_edges"]
    V, F = data.load("defect_nonmanifold_vertex")
    assert topology(V, F)["bad_vertices"] == data.describe("defect_nonmanifold_vertex")["nonmanifold_vertices"]
    V, F = data.load("defect_flipped_face")
    f = data.describe("defect_flipped_face")["flipped_faces"][0]
    c = V[F[f]].mean(0)
    n = np.cross(V[F[f, 1]] - V[F[f, 0]], V[F[f, 2]] - V[F[f, 0]])
    assert n @ c < 0                                     # the flipped face points inward
    G = F.copy()
    G[f] = G[f, [0, 2, 1]]
    assert topology(V, G)["consistent"]                 # flipping it back repairs the mesh
    V, F = data.load("defect_seam")
    from geomlab.io import merge_duplicate_vertices
    V2, F2, _ = merge_duplicate_vertices(V, F)
    assert len(V) - len(V2) == data.describe("defect_seam")["n_duplicates"]
    assert topology(V2, F2)["chi"] == data.describe("defect_seam")["chi_after_merge"]


def test_point_cloud():
    P, N = data.load("scan_points")
    assert P.shape == N.shape == (data.describe("scan_points")["n_points"], 3)
    assert P.dtype == N.dtype == np.float64
    assert np.allclose(np.linalg.norm(N, axis=1), 1.0)
    with np.load(data.path("scan_points"), allow_pickle=False) as z:   # no pickled objects inside
        assert sorted(z.files) == ["N", "P"]


@pytest.mark.parametrize("name", data.names())
def test_files_equal_generators(name):
    assert data.path(name).is_file(), "run scripts/make_data.py"
    A, B = data.load(name)
    A0, B0 = data.GENERATORS[name][1]()
    assert np.array_equal(A, A0) and np.array_equal(B, B0)


def test_missing_file_regenerates(monkeypatch, tmp_path):
    monkeypatch.setattr(data, "DATA_DIR", tmp_path)
    for name in ("torus", "scan_points", "defect_seam"):
        A, B = data.load(name)
        A0, B0 = data.GENERATORS[name][1]()
        assert np.array_equal(A, A0) and np.array_equal(B, B0)


def test_load_returns_fresh_arrays():
    V, F = data.load("icosphere")
    V[:] = 0
    assert not np.all(data.load("icosphere")[0] == 0)


def test_data_dir_is_small():
    total = sum(p.stat().st_size for p in data.DATA_DIR.iterdir())
    assert total < 5 * 2 ** 20


def test_describe_contents():
    d = data.describe("genus2")
    assert d["genus"] == 2 and d["chi"] == -2 and d["file"].endswith(".ply") and d["name"] == "genus2"
    d["chi"] = 99                                        # a copy: the registry is unchanged
    assert data.describe("genus2")["chi"] == -2
    assert data.path("torus").name == "torus.off"


@pytest.mark.parametrize("bad", ["bunny", "", None, 3, "Torus"])
def test_unknown_name(bad):
    with pytest.raises(ValueError, match="expected one of .*icosphere"):
        data.load(bad)
    with pytest.raises(ValueError):
        data.describe(bad)
    with pytest.raises(ValueError):
        data.path(bad)
