"""Tests for geomlab.vector_graphics (chapter 16): planar references, exact MMP lengths, Gauss–Bonnet."""
import numpy as np
import pytest
from scipy.spatial import Delaunay

from geomlab import vector_graphics as vg
from geomlab.geodesics.exact import ExactGeodesics
from geomlab.meshgen import defect_nonmanifold_edge, icosphere
from geomlab.meshpoint import MeshPoint, bary_in_face
from geomlab.splines import bezier


# ----------------------------------------------------------------------------- fixtures
def flat_mesh(n=250, seed=0):
    rng = np.random.default_rng(seed)
    P = np.vstack([rng.random((n, 2)), [[0, 0], [1, 0], [1, 1], [0, 1]]])
    F = Delaunay(P).simplices.astype(np.int64)
    V = np.column_stack([P, np.zeros(len(P))])
    cr = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])[:, 2]
    F[cr < 0] = F[cr < 0][:, [0, 2, 1]]
    return V, F


@pytest.fixture(scope="module")
def flat():
    V, F = flat_mesh()
    return V, F, vg.SurfaceCanvas(V, F)


@pytest.fixture(scope="module")
def sphere():
    V, F = icosphere(3)
    V = V / np.linalg.norm(V, axis=1, keepdims=True)
    return V, F, vg.SurfaceCanvas(V, F)


def point_near(cv, x):
    """The mesh point closest to the 3D point x."""
    return vg.locate_points(cv.V, cv.F, np.atleast_2d(x))[0]


def flat_point(cv, xy):
    return point_near(cv, [xy[0], xy[1], 0.0])


def sphere_point(cv, x):
    x = np.asarray(x, float)
    return point_near(cv, x / np.linalg.norm(x))


def check_curve_on_mesh(cv, curve):
    """Every point's position is its (face, bary) position and every piece lies in its face."""
    V, F = cv.V, cv.F
    for p, X in zip(curve.points, curve.positions):
        assert np.allclose(np.asarray(p.bary) @ V[F[p.face]], X, atol=1e-12)
    n = len(curve.points)
    for j, f in enumerate(curve.faces):
        for X in (curve.positions[j], curve.positions[(j + 1) % n]):
            b = bary_in_face(V, F, int(f), X)
            assert np.linalg.norm(b @ V[F[f]] - X) < 1e-9


# ----------------------------------------------------------------------------- §16.1 planar
def test_planar_segment_is_p_plus_alpha_q_minus_p():
    X = vg.planar_segment([1.0, 2.0], [3.0, -2.0], [0.0, 0.25, 1.0])
    assert np.allclose(X, [[1, 2], [1.5, 1.0], [3, -2]])
    with pytest.raises(ValueError, match="alpha"):
        vg.planar_segment([0, 0], [1, 1], [1.5])


def test_planar_circle_and_circumcircle():
    X = vg.planar_circle([0.5, -1.0], 2.0, 17)
    assert np.allclose(np.linalg.norm(X - [0.5, -1.0], axis=1), 2.0)
    rng = np.random.default_rng(1)
    P = rng.random((3, 2))
    c, r = vg.circumcircle(*P)
    assert np.allclose(np.linalg.norm(P - c, axis=1), r)
    with pytest.raises(ValueError, match="collinear"):
        vg.circumcircle([0, 0], [1, 1], [2, 2])
    with pytest.raises(ValueError, match="radius"):
        vg.planar_circle([0, 0], 0.0)


# ----------------------------------------------------------------------------- §16.1.2 mesh coordinates
def test_mesh_coordinates_round_trip():
    p = vg.from_mesh_coordinates(3, 0.2, 0.5)
    assert p.bary == pytest.approx((0.2, 0.5, 0.3))
    assert vg.to_mesh_coordinates(p) == (3, pytest.approx(0.2), pytest.approx(0.5))
    with pytest.raises(ValueError, match="a \\+ b <= 1"):
        vg.from_mesh_coordinates(0, 0.7, 0.6)
    with pytest.raises(ValueError, match="out of range"):
        vg.from_mesh_coordinates(10, 0.1, 0.1, n_faces=5)
    with pytest.raises(ValueError, match="sums to"):
        MeshPoint(0, (0.5, 0.2, 0.2))


def test_locate_points_inverts_positions(sphere):
    V, F, cv = sphere
    rng = np.random.default_rng(2)
    pts = [MeshPoint(int(f), tuple(rng.dirichlet([1, 1, 1]))) for f in rng.integers(0, len(F), 25)]
    X = vg.mesh_points_to_positions(V, F, pts)
    back = vg.locate_points(V, F, X)
    assert np.allclose(vg.mesh_points_to_positions(V, F, back), X, atol=1e-12)
    assert np.allclose(vg.mesh_points_to_positions(V, F, [0, 5]), V[[0, 5]])


# ----------------------------------------------------------------------------- §16.2.1 segments
def test_flat_segment_is_the_straight_line(flat):
    V, F, cv = flat
    rng = np.random.default_rng(3)
    for _ in range(8):
        a, b = flat_point(cv, rng.random(2)), flat_point(cv, rng.random(2))
        s = cv.segment(a, b)
        pa, pb = cv.position(a), cv.position(b)
        u = (pb - pa) / np.linalg.norm(pb - pa)
        r = s.positions - pa
        assert np.abs(r - np.outer(r @ u, u)).max() < 1e-10            # on the line
        assert np.all(np.diff(r @ u) >= -1e-12)                          # monotone from p to q
        assert s.length == pytest.approx(np.linalg.norm(pb - pa), abs=1e-10)
        check_curve_on_mesh(cv, s)
    s = vg.geodesic_segment(V, F, 0, 1)                                  # vertex end points
    assert s.length == pytest.approx(np.linalg.norm(V[1] - V[0]), abs=1e-10)


def test_sphere_segment_matches_exact_mmp_and_great_circle(sphere):
    V, F, cv = sphere
    rng = np.random.default_rng(4)
    done = 0
    while done < 4:
        a = MeshPoint(int(rng.integers(len(F))), tuple(rng.dirichlet([2, 2, 2])))
        b = MeshPoint(int(rng.integers(len(F))), tuple(rng.dirichlet([2, 2, 2])))
        if cv.position(a) @ cv.position(b) < -0.8:                      # nearly antipodal: not unique
            continue
        done += 1
        s = cv.segment(a, b)
        d = ExactGeodesics(V, F).propagate(a).distance_at(b)
        assert s.length == pytest.approx(d, rel=1e-3)                 # = exact for almost all pairs
        assert s.length >= d - 1e-9
        pa, pb = cv.position(a), cv.position(b)
        n = np.cross(pa, pb) / np.linalg.norm(np.cross(pa, pb))
        assert np.abs(s.positions @ n).max() < 0.03                    # on the great circle (h ~ 0.15)
        check_curve_on_mesh(cv, s)
        assert cv.segment(b, a).length == pytest.approx(s.length, rel=1e-9)


def test_segment_bends_only_at_saddles_with_angles_at_least_pi():
    from geomlab.meshgen import torus
    V, F = torus(1.0, 0.45, n_major=24, n_minor=12)
    cv = vg.SurfaceCanvas(V, F)
    s = cv.segment(0, 6 * 12 + 6)                   # across the hole: wraps around the inner ring
    d = ExactGeodesics(V, F).propagate(0).distance[6 * 12 + 6]
    assert s.length >= d - 1e-9 and s.length <= d * (1 + 2e-2)
    for j in range(1, len(s.points) - 1):
        v = int(s.vertices[j])
        if v >= 0:                                   # a bend: the vertex must be a saddle (angle > 2 pi)
            assert cv.total_angle[v] > 2 * np.pi


def test_midpoint_halves_the_segment(flat):
    V, F, cv = flat
    a, b = flat_point(cv, [0.1, 0.2]), flat_point(cv, [0.8, 0.7])
    m = cv.midpoint(a, b)
    assert np.allclose(cv.position(m), 0.5 * (cv.position(a) + cv.position(b)), atol=1e-12)


# ----------------------------------------------------------------------------- §16.2.2 circles
def test_distance_isolines_on_sphere_equator(sphere):
    V, F, cv = sphere
    (c,) = vg.distance_isolines(V, F, V[:, 2], 0.1)
    assert c.closed
    assert np.abs(c.positions[:, 2] - 0.1).max() < 1e-12
    assert c.length == pytest.approx(2 * np.pi * np.sqrt(1 - 0.1 ** 2), rel=0.01)
    check_curve_on_mesh(cv, c)
    assert vg.distance_isolines(V, F, V[:, 2], 5.0) == []


def test_flat_circle_has_the_radius(flat):
    V, F, cv = flat
    c = flat_point(cv, [0.5, 0.45])
    circ = cv.circle(c, 0.3, method="exact")
    assert len(circ.curves) == 1 and circ.curves[0].closed
    r = np.linalg.norm(circ.curves[0].positions - cv.position(c), axis=1)
    assert np.abs(r - 0.3).max() < 0.015 and np.abs(r - 0.3).mean() < 3e-3   # PL interpolation, h ~ 0.07
    assert circ.length == pytest.approx(2 * np.pi * 0.3, rel=0.01)


@pytest.mark.parametrize("r", [0.5, 1.0, 2.0])
def test_sphere_circle_circumference_is_2pi_sin_r(sphere, r):
    V, F, cv = sphere
    circ = cv.circle(sphere_point(cv, [0.3, -0.2, 1.0]), r)
    assert circ.length == pytest.approx(2 * np.pi * np.sin(r), rel=0.03)


def test_flat_circle_through_three_points_is_the_circumcircle(flat):
    V, F, cv = flat
    P = [flat_point(cv, xy) for xy in ([0.3, 0.3], [0.75, 0.4], [0.45, 0.8])]
    X = np.array([cv.position(p) for p in P])
    c_true, r_true = vg.circumcircle(*X)
    circ = cv.circle_through(*P, method="exact")
    assert np.linalg.norm(cv.position(circ.center) - c_true) < 5e-3
    assert circ.radius == pytest.approx(r_true, abs=5e-3)
    d = np.linalg.norm(X - cv.position(circ.center), axis=1)
    assert np.ptp(d) < 1e-4                                              # equidistant (bias-corrected)
    assert circ.radius == pytest.approx(d.mean(), abs=5e-3)


def test_sphere_circle_through_three_points(sphere):
    V, F, cv = sphere
    X = np.array([[1, 0.1, 0.2], [0.1, 1, 0.15], [0.2, 0.1, 1.0]])
    X /= np.linalg.norm(X, axis=1, keepdims=True)
    circ = vg.circle_through_points(V, F, *[sphere_point(cv, x) for x in X])
    n = np.cross(X[1] - X[0], X[2] - X[0])
    n /= np.linalg.norm(n)
    c = cv.position(circ.center)
    assert np.linalg.norm(c / np.linalg.norm(c) - n) < 0.02            # spherical circumcentre
    assert circ.radius == pytest.approx(np.arccos(n @ X[0]), rel=0.03)


# ----------------------------------------------------------------------------- §16.2.3 triangles
def test_flat_triangle_angles_sum_to_pi_and_area_is_exact(flat):
    V, F, cv = flat
    xy = np.array([[0.2, 0.15], [0.85, 0.3], [0.4, 0.9]])
    P = [flat_point(cv, p) for p in xy]
    T = cv.polygon(P)
    X = np.array([cv.position(p)[:2] for p in P])
    cross2 = lambda a, b: a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    area = 0.5 * abs(cross2(X[1] - X[0], X[2] - X[0]))
    assert T.angles.sum() == pytest.approx(np.pi, abs=1e-9)
    assert T.area == pytest.approx(area, abs=1e-9)
    for i in range(3):                                                   # planar angles
        a, b = X[(i + 1) % 3] - X[i], X[i - 1] - X[i]
        assert T.angles[i] == pytest.approx(np.arccos(a @ b / np.linalg.norm(a) / np.linalg.norm(b)), abs=1e-9)
    # interior faces have their centroids inside the planar triangle
    C = V[F[T.interior_faces]].mean(1)[:, :2]
    s = [cross2(X[(i + 1) % 3] - X[i], C - X[i]) for i in range(3)]
    assert np.all(np.sign(s[0]) == np.sign(s[1])) and np.all(np.sign(s[1]) == np.sign(s[2]))
    assert T.enclosed_curvature == pytest.approx(0.0, abs=1e-9)
    rev = cv.polygon(P[::-1])                                            # orientation does not matter
    assert rev.area == pytest.approx(T.area, abs=1e-12)


def test_sphere_triangle_gauss_bonnet(sphere):
    V, F, cv = sphere
    X = np.array([[1, 0.1, 0.2], [0.1, 1, 0.15], [0.2, 0.1, 1.0]])
    T = vg.geodesic_triangle(V, F, *[sphere_point(cv, x) for x in X])
    assert T.angle_excess == pytest.approx(T.enclosed_curvature, abs=1e-9)   # discrete Gauss–Bonnet
    assert T.angle_excess == pytest.approx(T.area, rel=0.03)                 # K = 1
    Xn = X / np.linalg.norm(X, axis=1, keepdims=True)
    a, b, c = Xn
    smooth = 2 * np.arctan2(abs(a @ np.cross(b, c)), 1 + a @ b + b @ c + c @ a)
    assert T.area == pytest.approx(smooth, rel=0.03)
    assert T.angles.sum() > np.pi + 0.5
    assert np.all(cv.angle_defect[T.interior_vertices] > 0)
    assert len(T.interior_faces) > 0 and T.face_fraction.max() <= 1.0


def test_torus_triangle_gauss_bonnet_with_saddle_bends():
    from geomlab.meshgen import torus
    V, F = torus(1.0, 0.45, n_major=36, n_minor=16)
    cv = vg.SurfaceCanvas(V, F)
    P = [MeshPoint(10, (0.3, 0.3, 0.4)), MeshPoint(200, (0.3, 0.4, 0.3)), MeshPoint(420, (0.5, 0.2, 0.3))]
    T = cv.polygon(P)                      # sides pass the same face twice and bend around saddles
    assert T.angle_excess == pytest.approx(T.enclosed_curvature + T.bend_turning, abs=1e-9)
    assert T.bend_turning < 0 and T.angles.sum() < np.pi                 # negative curvature inside
    assert 0 < T.area < 0.5 * cv.face_areas.sum()
    assert np.all((T.face_fraction >= 0) & (T.face_fraction <= 1))


def test_vertex_corner_triangle_on_the_square():
    V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    F = np.array([[0, 1, 2], [0, 2, 3]])
    T = vg.geodesic_triangle(V, F, 0, 1, 3)
    assert T.area == pytest.approx(0.5, abs=1e-6)
    assert np.allclose(T.angles, [np.pi / 2, np.pi / 4, np.pi / 4], atol=1e-9)


def test_equilateral_triangle_sides_equal_angles_not_pi_over_3(sphere):
    V, F, cv = sphere
    a, b = sphere_point(cv, [1, 0.1, 0.2]), sphere_point(cv, [0.1, 1, 0.15])
    T = vg.equilateral_triangle(V, F, a, b)
    assert np.ptp(T.side_lengths) < 1e-6 * T.side_lengths.max()
    s = T.side_lengths.mean()
    alpha = np.arccos(np.cos(s) / (1 + np.cos(s)))                     # spherical equilateral triangle
    assert np.allclose(T.angles, alpha, rtol=0.03)
    assert np.all(T.angles > np.pi / 3 + 0.2)


def test_isosceles_by_leg_and_by_height(sphere):
    V, F, cv = sphere
    a, b = sphere_point(cv, [1, 0.1, 0.2]), sphere_point(cv, [0.3, 1, 0.1])
    T = vg.isosceles_triangle(V, F, a, b, leg=1.0)
    assert T.side_lengths[1] == pytest.approx(1.0, rel=1e-6)
    assert T.side_lengths[2] == pytest.approx(1.0, rel=1e-6)
    H = vg.isosceles_triangle(V, F, a, b, height=0.6)
    # symmetric on the smooth sphere; straightest geodesics on the polyhedron drift a little
    assert H.side_lengths[1] == pytest.approx(H.side_lengths[2], rel=0.04)
    with pytest.raises(ValueError, match="exactly one"):
        vg.isosceles_triangle(V, F, a, b)


def test_rectangle_attempt_flat_vs_sphere(flat, sphere):
    V, F, cv = flat
    R = vg.rectangle_attempt(V, F, flat_point(cv, [0.2, 0.2]), flat_point(cv, [0.7, 0.25]), 0.4)
    assert np.allclose(R.angles, np.pi / 2, atol=1e-9)
    assert R.side_lengths[2] == pytest.approx(R.side_lengths[0], abs=1e-9)
    V, F, cv = sphere
    Q = vg.rectangle_attempt(V, F, sphere_point(cv, [1, 0.1, 0.2]), sphere_point(cv, [0.6, 0.8, 0.2]), 0.5)
    assert np.allclose(Q.angles[:2], np.pi / 2, atol=1e-6)
    assert Q.angles.sum() > 2 * np.pi + 0.05                            # no rectangle on a sphere
    assert Q.angle_excess == pytest.approx(Q.enclosed_curvature, abs=1e-9)


# ----------------------------------------------------------------------------- §16.3 Bézier
def test_flat_geodesic_bezier_is_de_casteljau(flat):
    V, F, cv = flat
    xy = np.array([[0.1, 0.1], [0.3, 0.9], [0.8, 0.95], [0.9, 0.2]])
    P = [flat_point(cv, p) for p in xy]
    B = cv.bezier(P, depth=3, tol=0.0)
    X = np.array([cv.position(p) for p in P])
    ref = bezier(X, np.linspace(0, 1, 9))
    assert np.abs(B.positions - ref).max() < 1e-10
    check_curve_on_mesh(cv, B.curve)


def test_sphere_bezier_on_a_great_circle(sphere):
    V, F, cv = sphere
    th = np.array([0.0, 0.5, 1.0, 1.4])
    X = np.column_stack([np.cos(th), np.sin(th), 0.05 * np.ones(4)])
    P = [sphere_point(cv, x) for x in X]
    B = vg.geodesic_bezier(V, F, P, depth=3)
    assert np.allclose(B.positions[0], cv.position(P[0])) and np.allclose(B.positions[-1], cv.position(P[-1]))
    assert np.abs(B.curve.positions[:, 2] - 0.05).max() < 0.06
    # the curve points advance monotonically along the great circle
    ang = np.arctan2(B.positions[:, 1], B.positions[:, 0])
    assert np.all(np.diff(ang) > 0)
    B0 = cv.bezier(P, depth=0)
    assert len(B0.points) == 2 and B0.n_segments == 4


# ----------------------------------------------------------------------------- bad input
def test_bad_input(flat):
    V, F, cv = flat
    with pytest.raises(ValueError, match="out of range"):
        cv.segment(0, len(V) + 3)
    with pytest.raises(ValueError, match="MeshPoint.face"):
        cv.segment(MeshPoint(len(F) + 1, (1, 0, 0)), 0)
    with pytest.raises(ValueError, match="vertex index or a MeshPoint"):
        cv.segment(0.5, 1)
    Vn, Fn = defect_nonmanifold_edge()            # drawn on make_manifold(V, F): the shared edge itself
    assert vg.geodesic_segment(Vn, Fn, 0, 1).length == pytest.approx(1.0, abs=1e-12)
    with pytest.raises(ValueError, match="out of range"):
        vg.SurfaceCanvas(Vn, Fn).segment(0, len(Vn))     # split copies are not input vertices
    with pytest.raises(ValueError, match="at least 3"):
        cv.polygon([0, 1])
    with pytest.raises(ValueError, match="coincide"):
        cv.polygon([0, 0, 1])
    with pytest.raises(ValueError, match="radius"):
        cv.circle(0, -1.0)
    with pytest.raises(ValueError, match="at least 2"):
        cv.bezier([0])
    with pytest.raises(ValueError, match="method"):
        cv.distance(0, method="magic")
    with pytest.raises(ValueError, match="side"):
        vg.apex_point(V, F, 0, 1, 0.3, 0.3, side=0)
    with pytest.raises(ValueError, match="F"):
        vg.geodesic_segment(V, F.astype(float), 0, 1)


# ----------------------------------------------------------------------------- exercise checkers
def test_exercise_checkers_both_ways():
    from geomlab.exercises import ch16
    from geomlab.splines import split_bezier

    def stub(*args):
        raise NotImplementedError

    good = {
        "check_mesh_point_position": lambda V, F, t, a, b: np.array([a, b, 1 - a - b]) @ V[F[t]],
        "check_agreement_point": lambda D: np.linalg.solve(np.vstack([D[0] - D[1], D[1] - D[2], np.ones(3)]),
                                                           [0.0, 0, 1]),
        "check_spherical_excess": lambda a, b, c: ch16._excess_ref(a, b, c),
        "check_midpoint_split": lambda P: split_bezier(P, 0.5),
    }
    bad = {
        "check_mesh_point_position": lambda V, F, t, a, b: np.array([a, b, 0.0]) @ V[F[t]],   # forgot 1 - a - b
        "check_agreement_point": lambda D: np.ones(3) / 3,
        "check_spherical_excess": lambda a, b, c: 0.0,
        "check_midpoint_split": lambda P: (P, P),
    }
    for name in good:                   # the warm-ups (the core exercises: tests/test_exercises_ch16.py)
        check = getattr(ch16, name)
        assert bool(check(good[name])), name
        r = check(bad[name])
        assert not r and r.implemented and str(r).startswith("FAIL"), name
        r = check(stub)
        assert not r and not r.implemented and str(r).startswith("TODO"), name
