"""Tests of path straightening at vertices (§15.5.3): geomlab.geodesics.strip.straighten_path.

The reference for lengths is geomlab's exact polyhedral distance (MMP window propagation, itself
checked against pygeodesic in tests/test_geodesics_exact_paths.py).  Angles at the vertices of a
path are measured here independently of the library: around the vertex's ordered fan of faces
(MeshTopology.fan), as polar angles of the incoming and outgoing pieces.
"""
import numpy as np
import pytest

from geomlab.ddg import corner_angles
from geomlab.geodesics import StripGeodesics, straighten_path
from geomlab.geodesics.exact import ExactGeodesics
from geomlab.geodesics.graphs import dijkstra_graph, geodesic_graph, shortest_path
from geomlab.geodesics.polyhedral import MeshTopology, total_angle
from geomlab.geodesics.strip import shortest_path_in_strip, unfold_strip
from geomlab.meshgen import defect_nonmanifold_edge, disk, icosphere
from geomlab.meshpoint import MeshPoint, bary_in_face

from test_geodesics_exact import l_shape          # planar L-shaped grid, reflex boundary corner at (1, 1)

# Both lengths below are exact in exact arithmetic (a funnel path in an unfolded strip, MMP windows);
# in floating point each unfolds or propagates through ~10-30 triangles, each step losing a few ulps
# (relative ~1e-16), so they agree to ~1e-14 relative.  1e-10 leaves four orders of margin and is
# still far below any path that goes the wrong way round a vertex (the bends removed here are ~1e-2).
REL = 1e-10
ANGLE_TOL = 1e-9                       # the flip criterion's own tolerance (angle < pi - 1e-9)


def saddle_disk(h=0.03):
    """Flat disk (4 rings, 12 sectors) whose first ring zig-zags by +-h: the centre is a saddle."""
    V, F = disk(4, 12)
    V = V.copy()
    r = np.linalg.norm(V[:, :2], axis=1)
    ring1 = np.flatnonzero(np.isclose(r, r[r > 1e-9].min()))
    ring1 = ring1[np.argsort(np.arctan2(V[ring1, 1], V[ring1, 0]))]
    V[ring1, 2] = h * (-1.0) ** np.arange(len(ring1))
    return V, F


def dual_strip(V, F, fs, ft):
    """The dual-graph shortest path from face fs to face ft: a strip of adjacent faces (§15.5.1)."""
    _, pred = dijkstra_graph(geodesic_graph(V, F, "dual"), fs, return_predecessors=True)
    return shortest_path(pred, ft)


def bend_angles(V, F, path):
    """(vertex, angle on one side, angle on the other side) at every interior vertex of a path."""
    topo, ca = MeshTopology(F, len(V)), corner_angles(V, F)
    out = []
    for c in range(1, len(path.positions) - 1):
        v = int(path.vertices[c])
        if v < 0:
            continue
        fan, closed = topo.fan(v)
        assert closed, "an interior vertex"
        wedge = {f: ca[f, list(F[f]).index(v)] for f, _, _ in fan}

        def polar(face, X):
            acc = 0.0
            for f, a, _ in fan:
                if f == face:
                    e, d = V[a] - V[v], X - V[v]
                    return acc + np.arctan2(np.linalg.norm(np.cross(e, d)), e @ d)
                acc += wedge[f]
            raise AssertionError(f"face {face} is not around vertex {v}")

        theta = sum(wedge.values())
        one = (polar(path.piece_faces[c], path.positions[c + 1])
               - polar(path.piece_faces[c - 1], path.positions[c - 1])) % theta
        out.append((v, one, theta - one))
    return out


def check_path_on_mesh(V, F, path):
    """Points are their (face, bary) positions, pieces lie in their faces, the strip is a strip."""
    for f, b, X in zip(path.point_faces, path.point_bary, path.positions):
        assert np.allclose(b @ V[F[f]], X, atol=1e-12)
    for j, f in enumerate(path.piece_faces):
        for X in path.positions[j:j + 2]:
            assert np.linalg.norm(bary_in_face(V, F, int(f), X) @ V[F[f]] - X) < 1e-12
    assert all(len(set(F[f]) & set(F[g])) == 2 for f, g in zip(path.faces[:-1], path.faces[1:]))
    assert path.length == pytest.approx(np.linalg.norm(np.diff(path.positions, axis=0), axis=1).sum(), rel=1e-14)


# ----------------------------------------------------------------------------- a bend that is not justified
def test_unjustified_bend_at_a_flat_vertex_is_flipped_to_the_chord():
    V, F = disk(4, 12)                                # vertex 0: the centre, total angle 2 pi
    ring = sorted((f for f in range(len(F)) if 0 in F[f]), key=lambda f: np.arctan2(*V[F[f]].mean(0)[[1, 0]]))
    s = MeshPoint(ring[0], tuple(np.where(F[ring[0]] == 0, 0.2, 0.4)))
    t = MeshPoint(ring[7], tuple(np.where(F[ring[7]] == 0, 0.2, 0.4)))
    bent = StripGeodesics(V, F).shortest_path(ring[:8], s, t)      # 8 of 12 faces: bends at the centre
    ((v, a1, a2),) = bend_angles(V, F, bent)
    assert v == 0 and min(a1, a2) == pytest.approx(5 * np.pi / 6, abs=1e-9)    # 150 degrees outside: not a geodesic
    P = straighten_path(V, F, ring[:8], s, t)
    assert P.n_flips == 1 and set(P.faces.tolist()) == {ring[0], ring[7], *ring[8:]}   # the other half of the ring
    assert P.length < bent.length * (1 - 1e-2)                    # 0.386 -> 0.373
    assert np.all(P.vertices[1:-1] < 0) and bend_angles(V, F, P) == []
    chord = np.linalg.norm(P.positions[-1] - P.positions[0])
    assert P.length == pytest.approx(chord, rel=REL)
    assert P.length == pytest.approx(ExactGeodesics(V, F).propagate(s).distance_at(t), rel=REL)
    check_path_on_mesh(V, F, P)
    # max_flips=0 keeps the funnel path of the given strip
    P0 = straighten_path(V, F, ring[:8], s, t, max_flips=0)
    assert P0.n_flips == 0 and P0.length == pytest.approx(bent.length, rel=1e-14)


@pytest.mark.parametrize("fs, ft", [(0, 30), (31, 49), (34, 16), (35, 5)])
def test_straightened_dual_strip_path_is_the_exact_geodesic_through_a_saddle(fs, ft):
    V, F = saddle_disk()
    assert total_angle(V, F)[0] > 2 * np.pi + 0.5                # a saddle at the centre
    b = (0.2, 0.3, 0.5)
    s, t = MeshPoint(fs, b), MeshPoint(ft, b)
    strip = dual_strip(V, F, fs, ft)
    before = StripGeodesics(V, F).shortest_path(strip, s, t)
    assert min(min(a1, a2) for _, a1, a2 in bend_angles(V, F, before)) < np.pi - 0.05   # a bend to remove
    P = straighten_path(V, F, strip, s, t)
    assert P.n_flips == 1 and P.length < before.length * (1 - 1e-3)    # one flip; none at the saddle
    bends = bend_angles(V, F, P)
    assert [v for v, _, _ in bends] == [0]                        # through the saddle ...
    assert all(a1 >= np.pi - ANGLE_TOL and a2 >= np.pi - ANGLE_TOL for _, a1, a2 in bends)   # ... as a geodesic
    assert P.length == pytest.approx(ExactGeodesics(V, F).propagate(s).distance_at(t), rel=REL)
    check_path_on_mesh(V, F, P)


def test_a_geodesic_strip_needs_no_flip():
    V, F = icosphere(3)                                # only cone vertices: no shortest path touches one
    g = ExactGeodesics(V, F).propagate(3)
    tgt = MeshPoint(77, (0.2, 0.3, 0.5))
    _, strip = g.path(tgt, return_faces=True)
    P = straighten_path(V, F, strip, 3, tgt)
    assert P.n_flips == 0 and np.all(P.vertices[1:-1] < 0)
    assert P.length == pytest.approx(g.distance_at(tgt), rel=REL)


def test_a_bend_at_a_reflex_boundary_corner_stays():
    V, F = l_shape(4)                                  # reflex boundary corner at (1, 1)
    src = int(np.argmin(np.linalg.norm(V - [0.25, 1.75, 0], axis=1)))
    tgt = int(np.argmin(np.linalg.norm(V - [1.75, 0.25, 0], axis=1)))
    corner = int(np.argmin(np.linalg.norm(V - [1, 1, 0], axis=1)))
    fs, ft = (int(np.flatnonzero((F == v).any(axis=1))[0]) for v in (src, tgt))
    P = straighten_path(V, F, dual_strip(V, F, fs, ft), src, tgt)
    assert corner in P.vertices[1:-1].tolist()         # the path wraps around the corner (no flip there)
    expected = np.linalg.norm(V[src] - V[corner]) + np.linalg.norm(V[corner] - V[tgt])
    assert P.length == pytest.approx(expected, rel=REL)
    assert P.length == pytest.approx(ExactGeodesics(V, F).propagate(src).distance[tgt], rel=REL)
    check_path_on_mesh(V, F, P)


def test_shortest_path_and_unfold_agree_with_the_strip_class():
    V, F = saddle_disk()
    strip = dual_strip(V, F, 3, 47)
    s, t = MeshPoint(3, (0.5, 0.25, 0.25)), MeshPoint(47, (0.1, 0.1, 0.8))
    Q, length = shortest_path_in_strip(V, F, strip, s, t)
    P = StripGeodesics(V, F).shortest_path(strip, s, t)
    assert np.array_equal(Q, P.positions) and length == P.length and P.n_flips == 0
    C, corners = StripGeodesics(V, F).unfold(strip)
    pos, portals = unfold_strip(V, F, strip)
    assert portals == [tuple(int(F[f, k]) for k in c) for f, c in zip(strip[:-1], corners)]
    assert portals == [tuple(p) for p in P.portals.tolist()]
    for f, Cf in zip(strip, C):                         # every face unfolded isometrically
        for i, j in ((0, 1), (1, 2), (2, 0)):
            assert np.linalg.norm(Cf[i] - Cf[j]) == pytest.approx(np.linalg.norm(V[F[f, i]] - V[F[f, j]]), rel=1e-12)


def test_walk_around_a_boundary_vertex_stops_at_the_boundary():
    V, F = disk(2, 8)
    topo = MeshTopology(F, len(V))
    v = int(np.flatnonzero(topo.boundary)[0])
    fan, closed = topo.fan(v)
    assert not closed and len(fan) >= 2
    (fa, a, _), (fb, _, _) = fan[0], fan[-1]
    sg = StripGeodesics(V, F)
    assert sg.walk_around(v, fa, fb, a) is None                   # leaves fa across the boundary edge
    second = [x for x in F[fa] if x not in (v, a)][0]
    assert sg.walk_around(v, fa, fb, int(second)) == [f for f, _, _ in fan[1:-1]]


# ----------------------------------------------------------------------------- bad input
def test_straighten_path_refuses_bad_input():
    V, F = disk(4, 12)
    ring = sorted((f for f in range(len(F)) if 0 in F[f]), key=lambda f: np.arctan2(*V[F[f]].mean(0)[[1, 0]]))
    s = MeshPoint(ring[0], (0.2, 0.3, 0.5))
    t = MeshPoint(ring[3], (0.2, 0.3, 0.5))
    with pytest.raises(ValueError, match="share an edge"):
        straighten_path(V, F, [ring[0], ring[2], ring[3]], s, t)
    with pytest.raises(ValueError, match="source: MeshPoint in face"):
        straighten_path(V, F, ring[1:4], s, t)
    with pytest.raises(ValueError, match="target: vertex"):
        straighten_path(V, F, ring[:4], s, len(V) - 1)             # a boundary vertex, not on ring[3]
    with pytest.raises(ValueError, match="max_flips"):
        straighten_path(V, F, ring[:4], s, t, max_flips=-1)
    with pytest.raises(ValueError, match="faces"):
        straighten_path(V, F, [], s, t)
    with pytest.raises(ValueError, match="faces"):
        straighten_path(V, F, [0, len(F)], s, t)
    with pytest.raises(ValueError, match="source: MeshPoint.face"):
        straighten_path(V, F, ring[:4], MeshPoint(len(F), (1, 0, 0)), t)
    Vn, Fn = defect_nonmanifold_edge()
    with pytest.raises(ValueError, match="make_manifold"):
        straighten_path(Vn, Fn, [0], 0, 1)
    V2, F2 = disk(2, 8)
    for topo in ("a topology", MeshTopology(F2, len(V2))):
        with pytest.raises(ValueError, match="topology"):
            StripGeodesics(V, F, topology=topo)
