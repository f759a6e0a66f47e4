"""Tests for geomlab.storage: measured bytes against the §2.3 predictions."""
import numpy as np
import pytest

from geomlab import meshgen, storage


def test_notes_figures():
    assert storage.predicted_bytes_per_vertex("triangle_list") == 72.0
    assert storage.predicted_bytes_per_vertex("indexed_face_set") == 36.0
    assert storage.predicted_bytes_per_vertex("indexed_face_set", float_bytes=8, index_bytes=8) == 72.0


@pytest.mark.parametrize("sub", [2, 4])
def test_measured_matches_prediction(sub):
    V, F = meshgen.icosphere(sub)
    b = storage.bytes_per_vertex(V, F)
    r = F.shape[0] / V.shape[0]
    assert F.shape[0] == 2 * V.shape[0] - 4        # f = 2v - 4 exactly (Euler, genus 0), so f/v -> 2
    assert b["triangle_list"] == pytest.approx(storage.predicted_bytes_per_vertex("triangle_list", faces_per_vertex=r))
    assert b["indexed_face_set"] == pytest.approx(storage.predicted_bytes_per_vertex("indexed_face_set", faces_per_vertex=r))
    assert b["halfedge"] == pytest.approx(storage.predicted_bytes_per_vertex("halfedge", faces_per_vertex=r))
    assert b["triangle_list"] == pytest.approx(72, rel=0.03)
    assert b["indexed_face_set"] == pytest.approx(36, rel=0.03)
    # triangle list is twice the indexed face set; half-edge is the heaviest
    assert b["halfedge"] > b["triangle_list"] > b["indexed_face_set"]


def test_roundtrip_triangle_list():
    V, F = meshgen.torus(n_major=8, n_minor=5)
    T = storage.triangle_list(V, F)
    assert T.shape == (F.shape[0], 3, 3) and T.dtype == np.float32
    V2, F2 = storage.from_triangle_list(storage.triangle_list(V, F, float_dtype=np.float64))
    assert V2.shape == V.shape
    assert np.allclose(V2[F2], V[F])


def test_genus_changes_ratio():
    V, F = meshgen.disk(6, 24)                   # with boundary: f/v < 2
    b = storage.bytes_per_vertex(V, F)
    assert b["faces_per_vertex"] < 2
    assert b["triangle_list"] < 72


def test_bad_input():
    V, F = meshgen.icosphere(1)
    with pytest.raises(ValueError, match="float_dtype"):
        storage.triangle_list(V, F, float_dtype=np.int32)
    with pytest.raises(ValueError, match="index_dtype"):
        storage.indexed_face_set(V, F, index_dtype=np.float32)
    with pytest.raises(ValueError, match="cannot index"):
        storage.indexed_face_set(np.zeros((300, 3)), F, index_dtype=np.int8)
    with pytest.raises(ValueError, match="kind"):
        storage.predicted_bytes_per_vertex("soup")
    with pytest.raises(ValueError, match=r"\(m, 3, 3\)"):
        storage.from_triangle_list(np.zeros((2, 3)))
    with pytest.raises(ValueError, match="NaN"):
        storage.bytes_per_vertex(np.full((3, 3), np.nan), [[0, 1, 2]])
