"""Chapter 14 exercises: plausible wrong answers to the core exercises fail, with a case named.

The reference solutions pass (``tests/test_exercise_registry.py``); here each
core exercise gets the mistakes a student is likely to make, and a function
right on some cases only earns partial credit.  The warm-ups keep their
earlier behaviour (geomlab's own functions pass, wrong ones fail).
"""

import numpy as np
import pytest

from geomlab.exercises import ch14
from geomlab.geodesics.polyhedral import total_angle
from geomlab.geodesics.tracing import Tracer
from geomlab.meshpoint import MeshPoint

from exercise_support import assert_caught, solution_module

sol = solution_module(14)


def _fails(result, *, partial=False):
    """Caught; ``partial=True``: right on some cases only."""
    return assert_caught(result, partial=True if partial else None)


# ----------------------------------------------------------------------------- a tracer with a pluggable edge rule

def _rotate(d, u, m_g, n_g):
    along = d @ u
    return along * u + np.linalg.norm(d - along * u) * m_g


def _project(d, u, m_g, n_g):           # keep the 3D direction, drop its normal part: not straightest
    return d - (d @ n_g) * n_g


def _mirror(d, u, m_g, n_g):            # measures the angle from the other end of the edge
    along = d @ u
    return -along * u + np.linalg.norm(d - along * u) * m_g


def _trace(V, F, face, bary, direction, length, *, turn=_rotate):
    faces_of = sol._edge_faces(F)
    f, x = int(face), np.asarray(bary) @ V[F[face]]
    n = np.cross(V[F[f, 1]] - V[F[f, 0]], V[F[f, 2]] - V[F[f, 0]])
    d = np.asarray(direction, float) - (np.asarray(direction) @ n) * n / (n @ n)
    d /= np.linalg.norm(d)
    pts, came, left = [x], None, float(length)
    for _ in range(10_000):
        best = None
        for c in range(3):
            a, b = int(F[f, (c + 1) % 3]), int(F[f, (c + 2) % 3])
            if came == (min(a, b), max(a, b)):
                continue
            e = V[b] - V[a]
            M = np.array([[d @ d, -(d @ e)], [d @ e, -(e @ e)]])
            try:
                t, s = np.linalg.solve(M, [(V[a] - x) @ d, (V[a] - x) @ e])
            except np.linalg.LinAlgError:
                continue
            if t > 1e-12 and -1e-9 <= s <= 1 + 1e-9 and (best is None or t < best[0]):
                best = (t, s, a, b)
        if best is None:
            break
        t, s, a, b = best
        if t >= left:
            pts.append(x + left * d)
            break
        x = V[a] + s * (V[b] - V[a])
        pts.append(x)
        left -= t
        came = (min(a, b), max(a, b))
        others = [g for g in faces_of[came] if g != f]
        if not others:
            break
        g = others[0]
        u = (V[b] - V[a]) / np.linalg.norm(V[b] - V[a])
        c_g = V[[w for w in F[g] if w != a and w != b][0]]
        m_g = (c_g - V[a]) - ((c_g - V[a]) @ u) * u
        m_g /= np.linalg.norm(m_g)
        n_g = np.cross(u, m_g)
        d = turn(d, u, m_g, n_g)
        d /= np.linalg.norm(d)
        f = g
    return np.array(pts)


def test_straightest_test_tracer_is_right_and_the_reference_is_caught():
    assert ch14.check_straightest_geodesic(_trace, hidden=True)
    r = ch14.check_straightest_geodesic(
        lambda V, F, f, b, d, L: Tracer(V, F).trace(MeshPoint(f, tuple(b)), d, L).positions)
    assert not r and r.points == 0 and r.forbidden_calls == ("geomlab.geodesics.tracing.Tracer",)


def test_straightest_projected_direction_is_not_straightest():
    # projecting the old 3D direction onto the next face is right on a flat mesh only
    r = _fails(ch14.check_straightest_geodesic(lambda *a: _trace(*a, turn=_project)), partial=True)
    assert r.outcomes[0].passed and "flat disk" in r.outcomes[0].label
    assert "edge crossing" in r.message and 'ch14.cases("straightest_geodesic")[' in r.message


def test_straightest_mirrored_at_the_edge():
    r = _fails(ch14.check_straightest_geodesic(lambda *a: _trace(*a, turn=_mirror)))
    assert r.cases_passed == 0 and "case 1 of 4" in r.message


def test_straightest_without_the_edge_crossings():
    r = _fails(ch14.check_straightest_geodesic(lambda *a: _trace(*a)[[0, -1]]))
    assert "point 1 (edge crossing 1)" in r.message


def test_straightest_direction_not_normalised():
    # t measured in units of |direction|: the traced arc length is length * |direction|
    def unnormalised(V, F, f, b, d, L):
        return _trace(V, F, f, b, d, L * np.linalg.norm(d))
    r = _fails(ch14.check_straightest_geodesic(unnormalised, hidden=True), partial=True)
    assert r.outcomes[0].passed                  # it runs into the boundary anyway when |d| >= 1


def test_straightest_walks_past_the_boundary():
    def past(V, F, f, b, d, L):
        X = _trace(V, F, f, b, d, L)
        run = np.linalg.norm(np.diff(X, axis=0), axis=1).sum()
        if run < L - 1e-9:                       # stopped at the boundary: adds an end point off the mesh
            step = X[-1] - X[-2]
            X = np.vstack([X, X[-1] + (L - run) * step / np.linalg.norm(step)])
        return X
    r = _fails(ch14.check_straightest_geodesic(past), partial=True)
    assert "has 5 points, expected 4" in r.message and "case 1 of 4" in r.message


# ----------------------------------------------------------------------------- unfolding a 1-ring

def _unfold(V, F, v, rescale, *, boundary_turn=np.pi, clockwise=False, repeat=True, unit=False):
    ring, P = sol.my_unfold_one_ring(V, F, v, False)
    closed = ring[0] == ring[-1] and len(ring) > 2
    r = np.linalg.norm(P, axis=1)
    phi = np.concatenate([[0.0], np.cumsum(np.abs(np.angle((P[1:, 0] + 1j * P[1:, 1])
                                                           / (P[:-1, 0] + 1j * P[:-1, 1]))))])
    if clockwise:
        ring, r, phi = ring[::-1], r[::-1], phi[-1] - phi[::-1]
    if rescale:
        phi = phi * (2 * np.pi if closed else boundary_turn) / phi[-1]
    if unit:
        r = np.ones_like(r)
    Q = np.c_[r * np.cos(phi), r * np.sin(phi)]
    if closed and not repeat:
        return ring[:-1], Q[:-1]
    return ring, Q


def test_unfold_test_variant_is_right():
    assert ch14.check_unfold_one_ring(_unfold, hidden=True)


def test_unfold_boundary_rescaled_to_a_full_turn():
    r = _fails(ch14.check_unfold_one_ring(lambda *a: _unfold(*a, boundary_turn=2 * np.pi), hidden=True),
               partial=True)
    assert "hidden case" in r.message and "boundary vertex 33, rescaled" in r.message
    assert "P differs" in r.message


def test_unfold_clockwise():
    r = _fails(ch14.check_unfold_one_ring(lambda *a: _unfold(*a, clockwise=True)))
    assert r.cases_passed == 0 and "ring has" in r.message


def test_unfold_interior_ring_not_closed():
    r = _fails(ch14.check_unfold_one_ring(lambda *a: _unfold(*a, repeat=False)), partial=True)
    assert r.outcomes[2].passed                                  # the boundary vertex is right
    assert "ring returned shape (5,), expected shape (6,)" in r.message and "repeats its first" in r.message


def test_unfold_unit_radius():
    r = _fails(ch14.check_unfold_one_ring(lambda *a: _unfold(*a, unit=True)))
    assert "P differs" in r.message


def test_unfold_equal_angles():
    def equal(V, F, v, rescale):
        ring, P = sol.my_unfold_one_ring(V, F, v, rescale)
        r = np.linalg.norm(P, axis=1)
        phi = np.linspace(0, 2 * np.pi, len(ring))                  # as if the 1-ring were regular and flat
        return ring, np.c_[r * np.cos(phi), r * np.sin(phi)]
    _fails(ch14.check_unfold_one_ring(equal))


def test_unfold_through_the_halfedge_one_ring_is_caught():
    from geomlab.halfedge import HalfEdgeMesh

    def via_halfedge(V, F, v, rescale):
        HalfEdgeMesh.from_faces(F, V).one_ring(v)
        return sol.my_unfold_one_ring(V, F, v, rescale)
    r = ch14.check_unfold_one_ring(via_halfedge)
    assert not r and r.points == 0 and "geomlab.halfedge.HalfEdgeMesh.one_ring" in r.forbidden_calls


# ----------------------------------------------------------------------------- warm-ups

def test_warm_ups_keep_their_behaviour():
    assert ch14.check_total_angle(total_angle, hidden=True)
    r = _fails(ch14.check_total_angle(lambda V, F: total_angle(V, F) / 2))
    assert r.cases_passed == 0
    assert not ch14.check_vertex_class(lambda V, F, tol: np.zeros(len(V), dtype=int))
    r = ch14.check_latitude_geodesic_curvature(lambda th, R: -np.cos(th) / (np.sin(th) * R))
    assert not r and r.cases_passed == 1                          # the equator: 0 either way


@pytest.mark.parametrize("name", ["total_angle", "vertex_class", "dijkstra", "latitude_geodesic_curvature"])
def test_warm_up_solutions_pass_hidden_cases(name):
    r = getattr(ch14, f"check_{name}")(getattr(sol, f"my_{name}"), hidden=True)
    assert r and r.points == r.max_points
