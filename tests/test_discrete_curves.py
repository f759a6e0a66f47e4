"""Chapter 6: polylines, turning angles, Gauss map, 1D Laplacian flow."""
import numpy as np
import pytest

from geomlab import curves as C
from geomlab import discrete_curves as D

SQUARE = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)


def test_lengths_and_inscribed_convergence():
    assert D.polyline_length(SQUARE, closed=True) == 4.0
    assert D.polyline_length(SQUARE) == 3.0
    errs = [abs(D.polyline_length(D.inscribed_polygon(C.circle(1), n), closed=True) - 2 * np.pi)
            for n in (8, 16, 32, 64)]
    # inscribed polygons are shorter and the error is O(1/n^2): 2 pi - 2 n sin(pi / n)
    for n, e in zip((8, 16, 32, 64), errs):
        assert abs(e - (2 * np.pi - 2 * n * np.sin(np.pi / n))) < 1e-12
    rates = np.log2(np.array(errs[:-1]) / errs[1:])
    assert np.all(rates > 1.95)


def test_tangents_normals():
    T = D.edge_tangents(SQUARE, closed=True)
    np.testing.assert_allclose(T, [[1, 0], [0, 1], [-1, 0], [0, -1]])
    N = D.edge_normals(SQUARE, closed=True)      # CCW square: normals point inward
    np.testing.assert_allclose(N, [[0, 1], [-1, 0], [0, -1], [1, 0]], atol=1e-15)
    Nv = D.vertex_normals(SQUARE, closed=True)
    np.testing.assert_allclose(Nv[0], [np.sqrt(0.5), np.sqrt(0.5)])
    P = np.array([[0, 0], [1, 0], [1, 3]], float)
    u, w = D.vertex_normals(P, weighting="uniform")[1], D.vertex_normals(P, weighting="length")[1]
    np.testing.assert_allclose(u, [-np.sqrt(0.5), np.sqrt(0.5)])
    np.testing.assert_allclose(w, np.array([-3, 1]) / np.sqrt(10))


def test_turning_numbers():
    assert D.turning_number(SQUARE) == 1
    assert D.turning_number(SQUARE[::-1]) == -1
    assert D.turning_number(D.inscribed_polygon(C.lemniscate(), 101)) == 0
    t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    double = np.c_[np.cos(2 * t), np.sin(2 * t)] * (1 + 0.3 * np.cos(t))[:, None]
    assert D.turning_number(double) == 2


def test_total_curvature_open_curve_is_change_of_tangent_angle():
    P = C.ellipse(2, 1)(np.linspace(0, 2.0, 40))
    T = D.edge_tangents(P)
    change = np.arctan2(T[-1, 1], T[-1, 0]) - np.arctan2(T[0, 1], T[0, 0])
    change = (change + np.pi) % (2 * np.pi) - np.pi          # the turn here is < pi
    assert abs(D.total_signed_curvature(P) - change) < 1e-12


def test_vertex_curvature_converges_on_circle():
    k = D.vertex_curvature(D.inscribed_polygon(C.circle(2.0), 400), closed=True)
    np.testing.assert_allclose(k, 0.5, rtol=1e-4)


def test_gauss_map_arcs_are_turning_angles():
    P = D.inscribed_polygon(C.ellipse(2, 1), 30)
    ang, arcs = D.gauss_map(P, closed=True)
    np.testing.assert_allclose(arcs[:, 1] - arcs[:, 0], D.turning_angles(P, closed=True))
    N = D.edge_normals(P, closed=True)
    np.testing.assert_allclose(np.c_[np.cos(ang), np.sin(ang)], N, atol=1e-12)
    assert abs((arcs[:, 1] - arcs[:, 0]).sum() - 2 * np.pi) < 1e-12


def test_laplacian_flow_shrinks_circle_by_eigenvalue():
    n = 40
    P = D.inscribed_polygon(C.circle(1.0), n)
    L = D.curve_laplacian(n)
    np.testing.assert_allclose(L @ np.ones(n), 0, atol=1e-15)
    lam = 0.5
    Q = D.laplacian_flow(P, step=lam, iterations=10)
    # the circle is an eigenvector of L with eigenvalue cos(2 pi / n) - 1
    factor = (1 + lam * (np.cos(2 * np.pi / n) - 1)) ** 10
    np.testing.assert_allclose(np.linalg.norm(Q, axis=1), factor, rtol=1e-12)
    np.testing.assert_allclose(Q.mean(axis=0), 0, atol=1e-12)


def test_open_flow_keeps_end_points_and_reduces_roughness():
    rng = np.random.default_rng(0)
    x = np.linspace(0, 1, 50)
    P = np.c_[x, 0.05 * rng.standard_normal(50)]
    Q = D.laplacian_flow(P, step=0.5, iterations=20, closed=False)
    np.testing.assert_array_equal(Q[[0, -1]], P[[0, -1]])
    assert np.abs(np.diff(Q[:, 1], 2)).sum() < 0.2 * np.abs(np.diff(P[:, 1], 2)).sum()


def test_curvature_normals_converge_to_p_ss_and_are_the_length_gradient():
    e = C.ellipse(2.0, 1.0)
    errs = []
    for n in (32, 64, 128):
        t = np.linspace(0, 2 * np.pi, n, endpoint=False)
        errs.append(np.abs(D.curvature_normals(e(t), closed=True) - C.curvature_normal(e, t)).max())
    assert np.all(np.log2(np.array(errs[:-1]) / errs[1:]) > 1.9)           # second order on the ellipse
    rng = np.random.default_rng(7)
    P = rng.normal(size=(9, 2))
    KN = D.curvature_normals(P, closed=True)
    Lb = 0.5 * (D.edge_lengths(P, closed=True) + np.roll(D.edge_lengths(P, closed=True), 1))
    h = 1e-6
    for i in (0, 4):                                                        # -grad len by central differences
        g = [(D.polyline_length(P + h * np.eye(9, 1, -i) @ d[None], closed=True)
              - D.polyline_length(P - h * np.eye(9, 1, -i) @ d[None], closed=True)) / (2 * h)
             for d in np.eye(2)]
        np.testing.assert_allclose(KN[i] * Lb[i], -np.array(g), atol=1e-7)
    np.testing.assert_allclose(np.linalg.norm(KN * Lb[:, None], axis=1),
                               2 * np.abs(np.sin(D.turning_angles(P, closed=True) / 2)), atol=1e-12)
    O = D.curvature_normals(P, closed=False)
    assert O.shape == P.shape and not O[[0, -1]].any()
    np.testing.assert_allclose(O[1:-1], KN[1:-1])


def test_curve_shortening_flow_shrinks_a_circle_as_sqrt_r2_minus_2t():
    t = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    P = 1.5 * np.c_[np.cos(t), np.sin(t)]
    Q, hist = D.curve_shortening_flow(P, step=2e-5, iterations=5000, return_history=True)
    assert hist.shape == (5001, 400, 2)
    r = np.linalg.norm(Q, axis=1)
    np.testing.assert_allclose(r, np.sqrt(1.5 ** 2 - 2 * 0.1), rtol=1e-4)
    lengths = [D.polyline_length(X, closed=True) for X in hist[::500]]
    assert np.all(np.diff(lengths) < 0)
    rng = np.random.default_rng(1)
    x = np.linspace(0, 1, 30)
    W = np.c_[x, 0.03 * rng.standard_normal(30)]
    Wq = D.curve_shortening_flow(W, step=1e-4, iterations=50, closed=False)
    np.testing.assert_array_equal(Wq[[0, -1]], W[[0, -1]])
    assert D.polyline_length(Wq) < D.polyline_length(W)


@pytest.mark.parametrize("call, match", [
    (lambda: D.polyline_length([[0, 0]]), "at least 2"),
    (lambda: D.polyline_length([[0, 0], [np.nan, 1]]), "NaN"),
    (lambda: D.edge_tangents([[0, 0], [0, 0], [1, 1]]), "zero length"),
    (lambda: D.edge_normals(np.zeros((4, 3)) + np.arange(4)[:, None]), r"shape \(n, 2\)"),
    (lambda: D.vertex_normals(SQUARE, weighting="angle"), "weighting"),
    (lambda: D.turning_number([[0, 0], [1, 0]]), "at least 3"),
    (lambda: D.laplacian_flow(SQUARE, step=1.5), "unstable"),
    (lambda: D.laplacian_flow(SQUARE, iterations=-1), "iterations"),
    (lambda: D.curve_shortening_flow(SQUARE, step=0.0), "step"),
    (lambda: D.curve_shortening_flow(SQUARE, step=0.1, iterations=-2), "iterations"),
    (lambda: D.curvature_normals([[0, 0], [0, 0], [1, 1]], closed=True), "zero length"),
    (lambda: D.inscribed_polygon(C.circle(1), 1), "n"),
    (lambda: D.turning_angles("abc"), "numeric"),
])
def test_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()
