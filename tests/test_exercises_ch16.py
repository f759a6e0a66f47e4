"""Chapter 16's core exercises catch plausible wrong answers, with partial credit and a named case."""
from __future__ import annotations


import numpy as np
import pytest

from geomlab.exercises import ch16
from geomlab.splines import bezier

from exercise_support import assert_caught, solution_module


SOL = solution_module(16)


# ----------------------------------------------------------------------------- geodesic de Casteljau

def _casteljau(ctrl, depth, mid, *, reverse_right=True, keep_junction_once=True, stop=0):
    ctrl = list(ctrl)
    if depth == stop:
        return [ctrl[0], ctrl[-1]]
    left, right, level = [ctrl[0]], [ctrl[-1]], ctrl
    while len(level) > 1:
        level = [mid(level[i], level[i + 1]) for i in range(len(level) - 1)]
        left.append(level[0])
        right.append(level[-1])
    a = _casteljau(left, depth - 1, mid, reverse_right=reverse_right, keep_junction_once=keep_junction_once, stop=stop)
    b = _casteljau(right[::-1] if reverse_right else right, depth - 1, mid, reverse_right=reverse_right,
                   keep_junction_once=keep_junction_once, stop=stop)
    return a + (b[1:] if keep_junction_once else b)


def casteljau_euclidean_midpoints(control_points, depth, midpoint):
    """Midpoints (p + q)/2 of the 3D positions: right in the plane, off the surface elsewhere."""
    X = np.array([midpoint.position(p) for p in control_points])
    return np.asarray(_casteljau(list(X), depth, lambda p, q: 0.5 * (p + q)))


def casteljau_right_polygon_not_reversed(control_points, depth, midpoint):
    """The right polygon taken as (b_n^0, ..., b_0^n): its half of the curve runs backwards."""
    return _casteljau(control_points, depth, midpoint, reverse_right=False)


def casteljau_junction_twice(control_points, depth, midpoint):
    """Concatenates the halves without dropping the shared point b_0^n."""
    return _casteljau(control_points, depth, midpoint, keep_junction_once=False)


def casteljau_one_level_short(control_points, depth, midpoint):
    """Stops one level early (depth - 1 subdivisions)."""
    return _casteljau(control_points, depth, midpoint, stop=1) if depth > 0 else list(control_points)


def casteljau_corner_cutting(control_points, depth, midpoint):
    """Replaces the polygon by the midpoints of its sides, depth times (corner cutting, not de Casteljau)."""
    P = list(control_points)
    for _ in range(depth):
        P = [P[0]] + [midpoint(P[i], P[i + 1]) for i in range(len(P) - 1)] + [P[-1]]
    return P


def casteljau_calls_bezier(control_points, depth, midpoint):
    """Hands in the canvas's own subdivision."""
    return list(midpoint.canvas.bezier(control_points, depth=depth, tol=0).points)


@pytest.mark.parametrize("wrong,partial", [
    (casteljau_euclidean_midpoints, True), (casteljau_right_polygon_not_reversed, False),
    (casteljau_junction_twice, False), (casteljau_one_level_short, False), (casteljau_corner_cutting, False)])
def test_geodesic_de_casteljau_wrong_answers_fail(wrong, partial):
    r = ch16.check_geodesic_de_casteljau(wrong, hidden=True)
    assert_caught(r, partial=partial)


def test_geodesic_de_casteljau_euclidean_midpoints_pass_only_in_the_plane():
    r = ch16.check_geodesic_de_casteljau(casteljau_euclidean_midpoints)
    assert_caught(r, partial=True)
    assert r.outcomes[0].passed and "flat disk" in r.outcomes[0].label
    assert 'ch16.cases("geodesic_de_casteljau")[1]' in r.message


def test_geodesic_de_casteljau_bezier_call_is_forbidden():
    r = ch16.check_geodesic_de_casteljau(casteljau_calls_bezier)
    assert not r and r.points == 0 and "geomlab.vector_graphics.SurfaceCanvas.bezier" in r.forbidden_calls


def test_geodesic_de_casteljau_flat_case_is_the_planar_bezier_curve():
    ctrl, depth, mid = ch16.cases("geodesic_de_casteljau")[0].args
    X = np.array([mid.position(p) for p in ctrl])
    got = np.array([mid.position(p) for p in SOL.my_geodesic_de_casteljau(ctrl, depth, mid)])
    assert np.abs(got - bezier(X, np.linspace(0, 1, 2 ** depth + 1))).max() < 1e-10


def test_geodesic_de_casteljau_accepts_positions():
    def as_array(ctrl, depth, mid):
        return np.array([mid.position(p) for p in SOL.my_geodesic_de_casteljau(ctrl, depth, mid)])
    assert ch16.check_geodesic_de_casteljau(as_array)


# ----------------------------------------------------------------------------- geodesic circle

def _circle(V, F, d, r, *, lam="right", per="face"):
    V, F, d = np.asarray(V, float), np.asarray(F), np.asarray(d, float)
    inside = d[F] < r
    segs = []
    for f in np.flatnonzero(inside.sum(1) % 3 != 0):
        pts = []
        for c in range(3):
            i, j = F[f, c], F[f, (c + 1) % 3]
            if inside[f, c] == inside[f, (c + 1) % 3]:
                continue
            t = {"right": (r - d[i]) / (d[j] - d[i]), "wrong end": (d[j] - r) / (d[j] - d[i]), "mid": 0.5}[lam]
            pts.append(V[i] + t * (V[j] - V[i]))
        segs.append(pts)
    S = np.array(segs)
    if per == "both directions":
        S = np.concatenate([S, S[:, ::-1]])
    if per == "points":
        S = S.reshape(-1, 3)
    return S


def circle_wrong_end(V, F, d, r):
    """lambda = (d_j - r)/(d_j - d_i): interpolates from the wrong end of the edge."""
    return _circle(V, F, d, r, lam="wrong end")


def circle_edge_midpoints(V, F, d, r):
    """The midpoints of the crossed edges instead of the interpolated crossings."""
    return _circle(V, F, d, r, lam="mid")


def circle_both_directions(V, F, d, r):
    """Every segment twice, once per direction."""
    return _circle(V, F, d, r, per="both directions")


def circle_points_not_segments(V, F, d, r):
    """The crossing points (2k, 3) instead of the segments (k, 2, 3)."""
    return _circle(V, F, d, r, per="points")


def circle_one_corner_inside_only(V, F, d, r):
    """Handles only the faces with one corner inside (forgets those with two)."""
    inside = np.asarray(d)[np.asarray(F)] < r
    keep = inside.sum(1) == 1
    S = SOL.my_geodesic_circle(V, np.asarray(F)[keep], d, r)
    return S


def circle_crashes_when_empty(V, F, d, r):
    """Right, except that an empty level set raises (np.stack of an empty list)."""
    S = SOL.my_geodesic_circle(V, F, d, r)
    return np.stack(list(S))


@pytest.mark.parametrize("wrong,partial", [
    (circle_wrong_end, None), (circle_edge_midpoints, None), (circle_both_directions, None),
    (circle_points_not_segments, None), (circle_one_corner_inside_only, None), (circle_crashes_when_empty, True)])
def test_geodesic_circle_wrong_answers_fail(wrong, partial):
    r = ch16.check_geodesic_circle(wrong, hidden=True)
    assert_caught(r, partial=partial)


def test_geodesic_circle_wrong_answers_pass_at_most_the_empty_case():
    for wrong in (circle_wrong_end, circle_edge_midpoints, circle_both_directions, circle_points_not_segments,
                  circle_one_corner_inside_only):
        r = ch16.check_geodesic_circle(wrong, hidden=True)
        assert {o.label for o in r.outcomes if o.passed} <= {"unit icosphere(2), centre vertex 0, r = 3.5"}, str(r)


def test_geodesic_circle_messages_name_the_problem():
    r = ch16.check_geodesic_circle(circle_both_directions)
    assert "segments, expected" in r.message and 'ch16.cases("geodesic_circle")[0]' in r.message
    r = ch16.check_geodesic_circle(circle_points_not_segments)
    assert "expected (k, 2, 3)" in r.message
    r = ch16.check_geodesic_circle(circle_wrong_end)
    assert "misses" in r.message and "your closest is" in r.message


def test_geodesic_circle_order_and_direction_do_not_matter():
    rng = np.random.default_rng(0)

    def shuffled(V, F, d, r):
        S = SOL.my_geodesic_circle(V, F, d, r)
        S = S[rng.permutation(len(S))]
        flip = rng.random(len(S)) < 0.5
        S[flip] = S[flip][:, ::-1]
        return S

    assert ch16.check_geodesic_circle(shuffled, hidden=True)


def test_geodesic_circle_forbidden_isolines():
    from geomlab.geodesics.compare import isolines

    def via_isolines(V, F, d, r):
        A, B = isolines(V, F, d, [r])
        return np.stack([A, B], axis=1)

    r = ch16.check_geodesic_circle(via_isolines)
    assert not r and r.points == 0 and r.forbidden_calls == ("geomlab.geodesics.compare.isolines",)


# ----------------------------------------------------------------------------- warm-ups

def test_warm_ups_pass_and_catch():
    for e in ch16.EXERCISES:
        if e.kind == "warm-up":
            assert e.check(getattr(SOL, e.stub), hidden=True), e.name
    r = ch16.check_midpoint_split(lambda P: (P[: len(P) // 2 + 1], P[len(P) // 2:]))
    assert not r and r.implemented
    r = ch16.check_spherical_excess(lambda a, b, c: 2 * ch16._excess_ref(a, b, c))
    assert not r and r.implemented and r.cases_passed == 0
