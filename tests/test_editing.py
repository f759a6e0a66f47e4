"""Tests for geomlab.editing: the seven operators of §2.2, boundary cases, illegal edits, random sequences."""
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from geomlab import editing, mesh, meshgen
from geomlab.halfedge import HalfEdgeMesh


def counts(hm):
    return np.array([hm.n_vertices, hm.n_edges, hm.n_faces])


def faceset(F):
    """Faces as a set of cyclically normalised tuples (orientation kept)."""
    out = set()
    for f in np.asarray(F).tolist():
        k = f.index(min(f))
        out.add(tuple(f[k:] + f[:k]))
    return out


def square():
    V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.]])
    return HalfEdgeMesh.from_faces([[0, 1, 2], [0, 2, 3]], V)


def star(k=6, z=0.0):
    """Interior vertex 0 of valence k surrounded by a boundary ring."""
    th = 2 * np.pi * np.arange(k) / k
    V = np.concatenate([[[0, 0, z]], np.stack([np.cos(th), np.sin(th), 0 * th], 1)])
    i = np.arange(k)
    F = np.stack([np.zeros(k, int), 1 + i, 1 + (i + 1) % k], 1)
    return HalfEdgeMesh.from_faces(F, V)


def tetra():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.]])
    return HalfEdgeMesh.from_faces([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]], V)


def ico():
    return HalfEdgeMesh.from_faces(*meshgen.icosphere(1)[::-1])


def expect(hm, hm2, op, boundary):
    d = editing.DELTAS[op][1 if boundary else 0]
    assert hm2.check()
    assert tuple(counts(hm2) - counts(hm)) == d
    assert hm2.euler_characteristic() == hm.euler_characteristic()
    assert mesh.euler_characteristic(hm2.to_faces()) == mesh.euler_characteristic(hm.to_faces())


# ----------------------------------------------------------------------------- each operator

def test_triangle_split_and_inverse_delete_vertex():
    hm = ico()
    F0 = hm.to_faces().copy()
    hm2 = hm.triangle_split(4, point=[0, 0, 2.0])
    expect(hm, hm2, "triangle_split", False)
    assert np.allclose(hm2.V[-1], [0, 0, 2])
    assert np.array_equal(hm.to_faces(), F0)            # argument untouched
    hm3 = hm2.delete_vertex(hm2.V.shape[0] - 1)
    expect(hm2, hm3, "delete_vertex", False)
    assert faceset(hm3.to_faces()) == faceset(F0)


def test_edge_split_interior_and_boundary_and_inverse_merge():
    hm = square()
    e = hm.edge_index(0, 2)
    hm2 = hm.edge_split(e)
    expect(hm, hm2, "edge_split", False)
    assert np.allclose(hm2.V[4], [0.5, 0.5, 0])
    hm3 = hm2.edge_merge(4, diagonal=(0, 2))
    expect(hm2, hm3, "edge_merge", True) if hm2.is_boundary_vertex(4) else expect(hm2, hm3, "edge_merge", False)
    assert faceset(hm3.to_faces()) == faceset(hm.to_faces())
    eb = hm.edge_index(0, 1)
    hb = hm.edge_split(eb)
    expect(hm, hb, "edge_split", True)
    hb2 = hb.edge_merge(4)                                 # boundary valence-2 vertex
    expect(hb, hb2, "edge_merge", True)
    assert faceset(hb2.to_faces()) == faceset(hm.to_faces())


def test_edge_split_then_merge_on_sphere():
    hm = ico()
    e = 10
    u, w = hm.edges()[e]
    hm2 = hm.edge_split(e)
    hm3 = hm2.edge_merge(hm2.V.shape[0] - 1, diagonal=(int(u), int(w)))
    expect(hm2, hm3, "edge_merge", False)
    assert faceset(hm3.to_faces()) == faceset(hm.to_faces())


def test_vertex_split_and_inverse_collapse():
    hm = ico()
    v = 0
    ring = hm.one_ring(v)
    hm2 = hm.vertex_split(v, int(ring[0]), int(ring[2]))
    expect(hm, hm2, "vertex_split", False)
    w = hm2.V.shape[0] - 1
    assert hm2.one_ring(w).size == 3 + 1                    # ring[0..2] plus v
    hm3 = hm2.edge_collapse(hm2.edge_index(v, w), point=hm.V[v])
    expect(hm2, hm3, "edge_collapse", False)
    assert faceset(hm3.to_faces()) == faceset(hm.to_faces())
    assert np.allclose(hm3.V, hm.V)


def test_vertex_split_boundary_cases():
    V, F = meshgen.disk(2, 8)
    hm = HalfEdgeMesh.from_faces(F, V)
    v = int(mesh.boundary_loops(F)[0][0])
    ring = hm.one_ring(v)
    hm2 = hm.vertex_split(v, int(ring[0]), int(ring[-1]))
    expect(hm, hm2, "vertex_split", False)
    hm3 = hm.vertex_split(v, int(ring[1]), None)
    expect(hm, hm3, "vertex_split", True)
    hm4 = hm.vertex_split(v, None, int(ring[1]))
    expect(hm, hm4, "vertex_split", True)
    # inverse: boundary collapse of the new boundary edge
    w = hm3.V.shape[0] - 1
    e = hm3.edge_index(v, w)
    assert hm3.is_boundary_edge(e)
    hm5 = hm3.edge_collapse(e, point=hm.V[v])
    expect(hm3, hm5, "edge_collapse", True)
    assert faceset(hm5.to_faces()) == faceset(F)
    with pytest.raises(ValueError, match="before b"):
        hm.vertex_split(v, int(ring[-1]), int(ring[0]))
    with pytest.raises(ValueError, match="interior"):
        ico().vertex_split(0, None, int(ico().one_ring(0)[1]))


def test_edge_collapse_boundary_edge():
    V, F = meshgen.disk(3, 12)
    hm = HalfEdgeMesh.from_faces(F, V)
    be = mesh.boundary_edges(F)[0]
    hm2 = hm.edge_collapse(hm.edge_index(*be))
    expect(hm, hm2, "edge_collapse", True)


def test_edge_swap_square_and_refusals():
    hm = square()
    e = hm.edge_index(0, 2)
    hm2 = hm.edge_swap(e)
    expect(hm, hm2, "edge_swap", False)
    E2 = {tuple(x) for x in hm2.edges().tolist()}
    assert (1, 3) in E2 and (0, 2) not in E2
    # swapping back restores the faces
    assert faceset(hm2.edge_swap(hm2.edge_index(1, 3)).to_faces()) == faceset(hm.to_faces())
    # non-convex quadrilateral (dart): vertex 2 pulled inside
    V = hm.V.copy()
    V[2] = [0.3, 0.3, 0]
    dart = HalfEdgeMesh.from_faces(hm.to_faces(), V)
    with pytest.raises(ValueError, match="not convex"):
        dart.edge_swap(e)
    assert dart.edge_swap(e, check_convex=False).check()
    with pytest.raises(ValueError, match="boundary edge"):
        hm.edge_swap(hm.edge_index(0, 1))
    with pytest.raises(ValueError, match="already exists"):
        tetra().edge_swap(0)


def test_link_condition_refusals():
    with pytest.raises(ValueError, match="link condition"):
        tetra().edge_collapse(0)
    # interior edge joining two boundary vertices: strip of two triangles across a square? use a 3x2 grid
    V = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0], [1, 1, 0], [2, 1, 0.]])
    F = np.array([[0, 1, 4], [0, 4, 3], [1, 2, 5], [1, 5, 4]])
    hm = HalfEdgeMesh.from_faces(F, V)
    with pytest.raises(ValueError, match="two boundary vertices"):
        hm.edge_collapse(hm.edge_index(1, 4))
    # isolated triangle
    one = HalfEdgeMesh.from_faces([[0, 1, 2]], np.eye(3))
    with pytest.raises(ValueError, match="link condition|isolated"):
        one.edge_collapse(0)
    # valence-3 vertex next to the edge: extra common neighbour
    hm = ico().triangle_split(0)
    n = hm.V.shape[0] - 1
    a = int(hm.one_ring(n)[0])
    ok, why = editing.link_condition(hm, hm.edge_index(a, int(hm.one_ring(n)[1])))
    assert not ok and "common neighbour" in why


def test_merge_and_delete_refusals():
    hm = star(6)
    with pytest.raises(ValueError, match="valence 6; expected 4"):
        hm.edge_merge(0)
    with pytest.raises(ValueError, match="valence 6; expected 3"):
        hm.delete_vertex(0)
    with pytest.raises(ValueError, match="diagonal"):
        star(4).edge_merge(0, diagonal=(1, 2))
    with pytest.raises(ValueError, match="already exists"):
        tetra().delete_vertex(3)
    with pytest.raises(ValueError, match="isolated triangle"):
        HalfEdgeMesh.from_faces([[0, 1, 2]], np.eye(3)).delete_vertex(0)
    h4 = star(4)
    expect(h4, h4.edge_merge(0), "edge_merge", False)
    h3 = star(3)
    expect(h3, h3.delete_vertex(0), "delete_vertex", False)
    # boundary case of delete_vertex: an ear
    hb = square()
    expect(hb, hb.delete_vertex(1), "delete_vertex", True)


def test_bad_arguments():
    hm = ico()
    with pytest.raises(ValueError, match="out of range"):
        hm.triangle_split(10_000)
    with pytest.raises(ValueError, match="integer"):
        hm.edge_split(1.5)
    with pytest.raises(ValueError, match="shape"):
        hm.edge_split(0, point=[0, 0])
    with pytest.raises(ValueError, match="NaN"):
        hm.triangle_split(0, point=[np.nan, 0, 0])
    with pytest.raises(ValueError, match="not a neighbour"):
        hm.vertex_split(0, 0, int(hm.one_ring(0)[1]))
    with pytest.raises(ValueError, match="distinct"):
        hm.vertex_split(0, int(hm.one_ring(0)[1]), int(hm.one_ring(0)[1]))
    with pytest.raises(ValueError, match="HalfEdgeMesh"):
        editing.edge_swap(hm.to_faces(), 0)
    with pytest.raises(ValueError, match="op"):
        editing.apply(hm, "edge_flip", 0)


# ----------------------------------------------------------------------------- random sequences

def random_edit(hm, op, r1, r2, r3):
    """Apply op to an element chosen by the random numbers; returns (new mesh, boundary flag)."""
    if op == "triangle_split":
        return hm.triangle_split(int(r1 * hm.n_faces)), False
    if op in ("edge_split", "edge_collapse", "edge_swap"):
        e = int(r1 * hm.n_edges)
        return getattr(hm, op)(e), hm.is_boundary_edge(e)
    used = np.flatnonzero(hm.vertex_halfedge >= 0)
    if op in ("edge_merge", "delete_vertex") and r2 > 0.3:   # aim at vertices of the right valence
        nf = np.bincount(hm.to_faces().ravel(), minlength=hm.V.shape[0])
        isb = np.zeros(hm.V.shape[0], bool)
        isb[hm.boundary_vertices()] = True
        want = (4, 2) if op == "edge_merge" else (3, 1)
        cand = np.flatnonzero(np.where(isb, nf == want[1], nf == want[0]) & (nf > 0))
        used = cand if cand.size else used
    v = int(used[int(r1 * used.size)])
    bnd = hm.is_boundary_vertex(v)
    if op == "vertex_split":
        ring = hm.one_ring(v).tolist()
        i, j = int(r2 * len(ring)), int(r3 * len(ring))
        if bnd and r3 > 0.7:
            return hm.vertex_split(v, ring[i], None), True
        return hm.vertex_split(v, ring[i], ring[j]), False
    return getattr(hm, op)(v), bnd


BASES = {"sphere": ico, "disk": lambda: HalfEdgeMesh.from_faces(*meshgen.disk(2, 8)[::-1]),
         "torus": lambda: HalfEdgeMesh.from_faces(*meshgen.torus(n_major=8, n_minor=5)[::-1])}
edit = st.tuples(st.sampled_from(sorted(editing.OPERATORS)), st.floats(0, 0.999), st.floats(0, 0.999),
                 st.floats(0, 0.999))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(base=st.sampled_from(sorted(BASES)), edits=st.lists(edit, min_size=1, max_size=12))
def test_random_legal_edits_keep_invariants(base, edits):
    hm = BASES[base]()
    chi0 = hm.euler_characteristic()
    for op, r1, r2, r3 in edits:
        before = hm.to_faces().copy()
        try:
            hm2, bnd = random_edit(hm, op, r1, r2, r3)
        except ValueError as exc:                 # refused: clear message, mesh untouched
            assert str(exc)
            assert np.array_equal(hm.to_faces(), before)
            continue
        expect(hm, hm2, op, bnd)
        assert np.array_equal(hm.to_faces(), before)
        hm = hm2
    assert hm.euler_characteristic() == chi0
    assert mesh.genus(hm.to_faces()) == mesh.genus(BASES[base]().to_faces())
