"""Tests for geomlab.splines (course notes §13) against scipy and analytic identities."""
import numpy as np
import pytest
from scipy.interpolate import BSpline
from scipy.spatial import ConvexHull
from scipy.special import comb

from geomlab import splines as S


def random_spline(rng, *, p=None, clamp_multiplicity=True):
    """Random knot vector (with a repeated interior knot half the time) and control points."""
    p = int(rng.integers(0, 6)) if p is None else p
    n = int(rng.integers(p + 1, p + 10))
    d = int(rng.integers(1, 4))
    U = np.sort(rng.random(n + p + 1))
    if p > 0 and n > p + 1 and rng.random() < 0.5:
        j = int(rng.integers(p + 1, n))
        U[j] = U[j - 1]
    return rng.normal(size=(n, d)), U, p


def params(rng, U, p, n, size=60):
    t = rng.uniform(U[p], U[n], size)
    t[:2] = U[p], U[n]                    # both domain ends are included
    t[2:2 + min(3, n - p)] = U[p + 1:p + 1 + min(3, n - p)]   # exactly at knots
    return t


# ----------------------------------------------------------------------------- Bernstein
def test_bernstein_closed_form_recursion_symmetry_and_partition():
    t = np.linspace(0, 1, 41)
    for n in range(0, 9):
        B = np.array([S.bernstein(n, i, t) for i in range(n + 1)])
        assert np.allclose(B.sum(0), 1, atol=1e-14)                       # partition of unity
        assert np.all(B >= 0)
        for i in range(n + 1):
            assert np.allclose(B[i], comb(n, i) * t ** i * (1 - t) ** (n - i))
            assert np.allclose(B[i], S.bernstein(n, n - i, 1 - t), atol=1e-14)   # correct symmetry
            if n >= 1:   # recursion B_{i,n} = (1-t) B_{i,n-1} + t B_{i-1,n-1}
                lo = S.bernstein(n - 1, i, t) if i <= n - 1 else 0
                lo2 = S.bernstein(n - 1, i - 1, t) if i >= 1 else 0
                assert np.allclose(B[i], (1 - t) * lo + t * lo2, atol=1e-14)
    # the notes' symmetry B_{i,n}(t) = B_{n-1,n}(1-t) is wrong
    assert not np.allclose(S.bernstein(5, 2, t), S.bernstein(5, 5 - 1, 1 - t))


def test_bernstein_derivative_has_factor_n_and_matches_finite_differences():
    t = np.linspace(0.05, 0.95, 19)
    h = 1e-6
    for n in range(1, 8):
        for i in range(n + 1):
            fd = (S.bernstein(n, i, t + h) - S.bernstein(n, i, t - h)) / (2 * h)
            d1 = S.bernstein_derivative(n, i, t)
            assert np.allclose(d1, fd, atol=1e-6)
            lo = S.bernstein(n - 1, i - 1, t) if i >= 1 else 0
            hi = S.bernstein(n - 1, i, t) if i <= n - 1 else 0
            assert np.allclose(d1, n * (lo - hi))
            fd2 = (S.bernstein_derivative(n, i, t + h) - S.bernstein_derivative(n, i, t - h)) / (2 * h)
            assert np.allclose(S.bernstein_derivative(n, i, t, order=2), fd2, atol=1e-4)
    assert np.all(S.bernstein_derivative(3, 1, t, order=4) == 0)


def test_bernstein_bad_input():
    with pytest.raises(ValueError, match="i: got 4"):
        S.bernstein(3, 4, 0.5)
    with pytest.raises(ValueError, match="outside the domain"):
        S.bernstein(3, 1, 1.5)
    with pytest.raises(ValueError, match="NaN"):
        S.bernstein(3, 1, np.nan)


# ----------------------------------------------------------------------------- Bezier
def test_de_casteljau_equals_bernstein_form_any_dimension():
    rng = np.random.default_rng(0)
    for n in (1, 2, 3, 7, 15):
        for d in (1, 2, 3, 5):
            P = rng.normal(size=(n + 1, d))
            t = rng.random((4, 5))
            levels = S.de_casteljau(P, t)
            assert len(levels) == n + 1 and levels[0].shape == (4, 5, n + 1, d)
            assert all(levels[r].shape == (4, 5, n + 1 - r, d) for r in range(n + 1))
            assert np.allclose(levels[-1][..., 0, :], S.bezier(P, t), atol=1e-12)
            assert S.bezier(P, t).shape == (4, 5, d)


def test_bezier_interpolates_ends_and_endpoint_tangents():
    rng = np.random.default_rng(1)
    P = rng.normal(size=(6, 3))
    assert np.allclose(S.bezier(P, [0.0, 1.0]), P[[0, -1]])
    Q = S.bezier_derivative(P)
    h = 1e-6
    fd0 = (S.bezier(P, h) - S.bezier(P, 0.0)) / h
    assert np.allclose(Q[0], 5 * (P[1] - P[0])) and np.allclose(fd0, Q[0], atol=1e-4)
    t = np.linspace(0, 1, 11)
    fd = (S.bezier(P, np.clip(t + h, 0, 1)) - S.bezier(P, np.clip(t - h, 0, 1))) / (
        np.clip(t + h, 0, 1) - np.clip(t - h, 0, 1))[:, None]
    assert np.allclose(S.bezier(Q, t), fd, atol=1e-4)


def test_split_halves_reproduce_the_curve():
    rng = np.random.default_rng(2)
    P = rng.normal(size=(5, 2))
    for c in (0.3, 0.5, 0.9):
        L, R = S.split_bezier(P, c)
        s = np.linspace(0, 1, 25)
        assert np.allclose(S.bezier(L, s), S.bezier(P, c * s), atol=1e-12)
        assert np.allclose(S.bezier(R, s), S.bezier(P, c + (1 - c) * s), atol=1e-12)
        assert np.allclose(L[-1], R[0])


def test_subdivision_converges_to_the_curve_quadratically():
    P = np.array([[0, 0], [1, 3], [3, -2], [4, 1]], float)
    errs = []
    for k in range(1, 8):
        polys = S.subdivide_bezier(P, levels=k)
        assert polys.shape == (2 ** k, 4, 2)
        # control point i of piece j sits near the curve at its Greville parameter
        a = np.arange(2 ** k)[:, None] / 2 ** k
        g = a + np.arange(4)[None, :] / 3 / 2 ** k
        errs.append(np.linalg.norm(polys - S.bezier(P, g), axis=2).max())
    ratios = np.array(errs[:-1]) / np.array(errs[1:])
    assert np.all(ratios > 3.5) and np.all(ratios < 4.5)     # O(h^2): ~4x per level
    assert errs[-1] < 1e-3
    # the pieces join up and the first/last points are on the curve
    polys = S.subdivide_bezier(P, levels=3)
    assert np.allclose(polys[:-1, -1], polys[1:, 0])
    assert np.allclose(polys[:, 0], S.bezier(P, np.arange(8) / 8))


def test_convex_hull_and_variation_diminishing():
    rng = np.random.default_rng(3)
    for _ in range(5):
        P = rng.normal(size=(7, 2))
        X = S.bezier(P, np.linspace(0, 1, 400))
        hull = ConvexHull(P)
        assert np.all(X @ hull.equations[:, :2].T + hull.equations[:, 2] <= 1e-12)
        for _ in range(20):   # random lines: crossings(curve) <= crossings(polygon)
            a, nrm = rng.normal(size=2) * 0.5, rng.normal(size=2)
            cross = lambda Y: np.count_nonzero(np.diff(np.sign((Y - a) @ nrm)) != 0)
            assert cross(X) <= cross(P)


def test_degree_elevation_preserves_the_curve():
    rng = np.random.default_rng(4)
    P = rng.normal(size=(4, 3))
    t = np.linspace(0, 1, 33)
    for r in (1, 2, 5):
        Q = S.elevate_degree(P, times=r)
        assert Q.shape == (4 + r, 3)
        assert np.allclose(S.bezier(Q, t), S.bezier(P, t), atol=1e-12)


def test_rational_quarter_circle_and_polynomial_cannot():
    t = np.linspace(0, 1, 101)
    X = S.rational_bezier([[1, 0], [1, 1], [0, 1]], [1, np.sqrt(0.5), 1], t)
    assert np.abs(np.linalg.norm(X, axis=1) - 1).max() < 1e-12
    k = 4 / 3 * (np.sqrt(2) - 1)   # best-known cubic approximation: not exact
    Y = S.bezier([[1, 0], [1, k], [k, 1], [0, 1]], t)
    err = np.abs(np.linalg.norm(Y, axis=1) - 1).max()
    assert 1e-4 < err < 1e-3


# ----------------------------------------------------------------------------- Bezier splines
def test_bezier_spline_enforce_each_continuity():
    rng = np.random.default_rng(5)
    segs = [rng.normal(size=(4, 2)) for _ in range(4)]
    for c in ("C0", "G1", "C1", "C2"):
        out = S.bezier_spline_enforce(segs, c)
        assert np.array_equal(out[0], segs[0])                    # fixed segment untouched
        got = S.bezier_spline_continuity(out)
        order = ["none", "C0", "G1", "C1", "C2"]
        assert all(order.index(g) >= order.index(c) for g in got), (c, got)
        # the input was not modified
        assert not np.allclose(segs[1][0], segs[0][-1])
    # mixed degrees and per-join values; C1 derivative matches numerically
    a, b = rng.normal(size=(3, 2)), rng.normal(size=(5, 2))
    A, B = S.bezier_spline_enforce([a, b], ["C1"])
    assert np.allclose(S.bezier_derivative(A)[-1], S.bezier_derivative(B)[0])
    # fixed=1: the left neighbour moves instead
    A2, B2 = S.bezier_spline_enforce([a, b], "C2", fixed=1)
    assert np.array_equal(B2, b)
    assert np.allclose(S.bezier_derivative(A2, order=2)[-1], S.bezier_derivative(B2, order=2)[0])
    # G1 keeps the length of the moved handle
    A3, B3 = S.bezier_spline_enforce([a, b], "G1")
    assert np.isclose(np.linalg.norm(B3[1] - B3[0]), np.linalg.norm(b[1] - b[0]))


def test_bezier_spline_bad_input():
    with pytest.raises(ValueError, match="continuity"):
        S.bezier_spline_enforce([np.zeros((4, 2)), np.ones((4, 2))], "C3")
    with pytest.raises(ValueError, match="C2 needs"):
        S.bezier_spline_enforce([np.zeros((2, 2)), np.ones((4, 2))], "C2")
    with pytest.raises(ValueError, match="2 values for 1 joins"):
        S.bezier_spline_enforce([np.zeros((4, 2)), np.ones((4, 2))], ["C1", "C1"])


# ----------------------------------------------------------------------------- B-splines
def test_bspline_equals_scipy_on_random_knots_and_degrees():
    rng = np.random.default_rng(6)
    for _ in range(150):
        P, U, p = random_spline(rng)
        t = params(rng, U, p, len(P))
        ref = BSpline(U, P, p)(t)
        assert np.abs(S.bspline(P, U, p, t) - ref).max() <= 1e-12 * max(1, np.abs(ref).max())


def test_bspline_basis_equals_scipy_design_matrix_and_partition_of_unity():
    rng = np.random.default_rng(7)
    for _ in range(100):
        P, U, p = random_spline(rng)
        t = params(rng, U, p, len(P))
        B = S.bspline_basis(U, p, t)
        D = BSpline.design_matrix(t, U, p).toarray()
        assert B.shape == (t.size, len(P))
        assert np.abs(B - D).max() <= 1e-12
        assert np.allclose(B.sum(1), 1, atol=1e-12) and np.all(B >= -1e-15)
        assert np.all(np.count_nonzero(B, axis=1) <= p + 1)


def test_de_boor_levels_and_open_uniform_interpolates_ends():
    rng = np.random.default_rng(8)
    for p in range(1, 6):
        P = rng.normal(size=(p + 4, 2))
        U = S.open_uniform_knots(len(P), p)
        assert np.allclose(S.bspline(P, U, p, [0.0, 1.0]), P[[0, -1]], atol=1e-14)
        L = S.de_boor(P, U, p, 0.37)
        assert len(L) == p + 1 and L[-1].shape == (1, 2)
        assert np.allclose(L[-1][0], S.bspline(P, U, p, 0.37))
    # with n_ctrl = p + 1 an open-uniform B-spline is the Bezier curve
    P = rng.normal(size=(5, 3))
    t = np.linspace(0, 1, 17)
    assert np.allclose(S.bspline(P, S.open_uniform_knots(5, 4), 4, t), S.bezier(P, t), atol=1e-13)


def test_uniform_and_periodic_knots():
    U = S.uniform_knots(6, 3)
    assert U.size == 10 and U[3] == 0 and U[6] == 1 and np.allclose(np.diff(U), np.diff(U)[0])
    rng = np.random.default_rng(9)
    P = rng.normal(size=(7, 2))
    for p in (1, 2, 3):
        W = S.periodic_control_points(P, p)
        K = S.periodic_knots(7, p)
        assert W.shape == (7 + p, 2) and K.size == 7 + 2 * p + 1
        a, b = S.bspline(W, K, p, [0.0, 1.0])
        assert np.allclose(a, b)                              # closed
        if p >= 2:                                            # and C^{p-1} across the seam
            Q, KQ, pq = S.bspline_derivative(W, K, p)
            d0, d1 = S.bspline(Q, KQ, pq, [0.0, 1.0])
            assert np.allclose(d0, d1)


def jump(P, U, p, order, u, eps=1e-10):
    """|s^(order)(u+) - s^(order)(u-)| (order 0: the curve itself)."""
    Q, K, q = P, U, p
    for _ in range(order):
        Q, K, q = S.bspline_derivative(Q, K, q)
    a, b = S.bspline(Q, K, q, [u - eps, u])
    return np.linalg.norm(a - b)


def test_multiplicity_lowers_smoothness_and_interpolates():
    rng = np.random.default_rng(14)
    p = 3
    for m in (1, 2, 3):                  # knot 0.5 of multiplicity m: C^{p-m} there
        n = 4 + m
        U = np.r_[np.zeros(p + 1), np.full(m, 0.5), np.ones(p + 1)]
        P = rng.normal(size=(n, 2))
        for r in range(p - m + 1):        # derivatives up to p - m are continuous
            assert jump(P, U, p, r, 0.5) < 1e-6
        assert jump(P, U, p, p - m + 1, 0.5) > 1e-3   # the next one jumps
    # multiplicity p: the curve passes through control point p_{k-p} (here P[3])
    assert np.allclose(S.bspline(P, U, p, 0.5), P[3])


def test_knot_insertion_boehm_and_oslo_leave_the_curve_unchanged():
    rng = np.random.default_rng(10)
    for _ in range(100):
        P, U, p = random_spline(rng)
        if p == 0:
            continue
        n = len(P)
        t = params(rng, U, p, n)
        ref = BSpline(U, P, p)(t)
        scale = max(1, np.abs(ref).max())
        u = float(rng.uniform(U[p], U[n]))
        Q, V = S.insert_knot(P, U, p, u, times=p)
        assert Q.shape == (n + p, P.shape[1]) and V.size == U.size + p
        assert np.abs(S.bspline(Q, V, p, t) - ref).max() <= 1e-12 * scale
        X = rng.uniform(U[p], U[n], int(rng.integers(1, 6)))
        Q2, V2 = S.insert_knots(P, U, p, X)
        assert np.array_equal(V2, np.sort(np.r_[U, X]))
        assert np.abs(S.bspline(Q2, V2, p, t) - ref).max() <= 1e-12 * scale
        if np.count_nonzero(U == U[n]) < p:                      # at the domain end
            Q3, V3 = S.insert_knot(P, U, p, U[n])
            assert np.abs(S.bspline(Q3, V3, p, t) - ref).max() <= 1e-12 * scale


def test_oslo_equals_repeated_boehm_on_open_uniform():
    rng = np.random.default_rng(11)
    P = rng.normal(size=(8, 2))
    U = S.open_uniform_knots(8, 3)
    X = [0.1, 0.55, 0.55, 0.9]
    Q, V = S.insert_knots(P, U, 3, X)
    R, W = P, U
    for x in X:
        R, W = S.insert_knot(R, W, 3, x)
    assert np.allclose(V, W) and np.allclose(Q, R, atol=1e-13)


def test_bspline_derivative_matches_scipy():
    rng = np.random.default_rng(12)
    for _ in range(50):
        P, U, p = random_spline(rng)
        if p == 0 or np.any(np.unique(U[1:-1], return_counts=True)[1] > p):
            continue
        t = params(rng, U, p, len(P))
        Q, KQ, pq = S.bspline_derivative(P, U, p)
        ref = BSpline(U, P, p).derivative()(t)
        assert np.abs(S.bspline(Q, KQ, pq, t) - ref).max() <= 1e-9 * max(1, np.abs(ref).max())


def test_bspline_bad_input_messages():
    P = np.zeros((5, 2))
    U = S.open_uniform_knots(5, 3)
    with pytest.raises(ValueError, match="decreasing at index"):
        S.bspline(P, U[::-1], 3, 0.5)
    with pytest.raises(ValueError, match="expected n_ctrl \\+ degree \\+ 1 = 9"):
        S.bspline(P, U[:-1], 3, 0.5)
    with pytest.raises(ValueError, match="degree: got 5 with 5 control points"):
        S.bspline(P, np.arange(11.0), 5, 5.0)
    with pytest.raises(ValueError, match="outside the domain"):
        S.bspline(P, U, 3, 1.2)
    with pytest.raises(ValueError, match="outside the domain"):
        S.bspline_basis(U, 3, [-0.1])
    Pn = P.copy(); Pn[2, 1] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        S.bspline(Pn, U, 3, 0.5)
    with pytest.raises(ValueError, match="NaN"):
        S.bezier(Pn, 0.5)
    with pytest.raises(ValueError, match="multiplicity"):
        S.insert_knot(P, U, 3, 0.0)              # end knot already has multiplicity 4
    with pytest.raises(ValueError, match="outside the domain"):
        S.insert_knots(P, U, 3, [0.5, 2.0])
    with pytest.raises(ValueError, match="positive weights"):
        S.rational_bezier([[0, 0], [1, 1]], [1, -1], 0.5)
    with pytest.raises(ValueError, match="expected a control net"):
        S.bezier_surface(np.zeros((3, 2)), [0.5], [0.5])


# ----------------------------------------------------------------------------- NURBS, surfaces
def test_nurbs_circle_has_constant_radius():
    for c, r in (((0, 0), 1.0), ((2.0, -1.0), 3.5)):
        P, w, U, p = S.nurbs_circle(center=c, radius=r)
        X = S.nurbs(P, w, U, p, np.linspace(0, 1, 1001))
        assert np.abs(np.linalg.norm(X - np.asarray(c), axis=1) - r).max() < 1e-12 * max(1, r)
        assert np.allclose(X[0], X[-1])
    # the same control points with unit weights are not a circle
    P, w, U, p = S.nurbs_circle()
    X = S.bspline(P, U, p, np.linspace(0, 1, 101))
    assert np.abs(np.linalg.norm(X, axis=1) - 1).max() > 0.05


def test_bezier_surface_against_double_sum_and_bspline_surface():
    rng = np.random.default_rng(13)
    P = rng.normal(size=(4, 3, 3))
    u, v = np.linspace(0, 1, 5), np.linspace(0, 1, 4)
    S1 = S.bezier_surface(P, u, v)
    ref = sum(S.bernstein(3, i, u)[:, None, None] * S.bernstein(2, j, v)[None, :, None] * P[i, j]
              for i in range(4) for j in range(3))
    assert S1.shape == (5, 4, 3) and np.allclose(S1, ref, atol=1e-13)
    # corners interpolate; open-uniform B-spline surface with n = p + 1 equals Bezier
    assert np.allclose(S1[0, 0], P[0, 0]) and np.allclose(S1[-1, -1], P[-1, -1])
    S2 = S.bspline_surface(P, S.open_uniform_knots(4, 3), S.open_uniform_knots(3, 2), 3, 2, u, v)
    assert np.allclose(S1, S2, atol=1e-13)
    # B-spline surface: an isoparametric curve is a B-spline curve of the column curves
    Q = rng.normal(size=(6, 5, 3))
    Ku, Kv = S.open_uniform_knots(6, 3), S.uniform_knots(5, 2)
    Sg = S.bspline_surface(Q, Ku, Kv, 3, 2, u, v)
    cols = np.stack([S.bspline(Q[:, j], Ku, 3, 0.4) for j in range(5)])
    assert np.allclose(S.bspline_surface(Q, Ku, Kv, 3, 2, [0.4], v)[0], S.bspline(cols, Kv, 2, v))
    assert Sg.shape == (5, 4, 3)


# ----------------------------------------------------------------------------- exercises
def test_exercise_checkers_both_ways():
    from math import comb as icomb

    from geomlab.exercises import ch13

    def stub(*args):
        raise NotImplementedError

    def my_bernstein(n, i, t):
        return icomb(n, i) * t ** i * (1 - t) ** (n - i)

    def bad_bernstein(n, i, t):            # the notes' typo-style bug: wrong exponent
        return icomb(n, i) * t ** i * (1 - t) ** (n - i - 1)

    def my_de_casteljau(P, t):
        b = np.array(P, float)
        while len(b) > 1:
            b = (1 - t) * b[:-1] + t * b[1:]
        return b[0]

    def bad_de_casteljau(P, t):
        b = np.array(P, float)
        while len(b) > 1:
            b = t * b[:-1] + (1 - t) * b[1:]      # swapped weights
        return b[0]

    def my_cox_de_boor(U, i, p, t):
        if p == 0:
            return float(U[i] <= t < U[i + 1])
        a = (t - U[i]) / (U[i + p] - U[i]) if U[i + p] > U[i] else 0.0
        b = (U[i + p + 1] - t) / (U[i + p + 1] - U[i + 1]) if U[i + p + 1] > U[i + 1] else 0.0
        return a * my_cox_de_boor(U, i, p - 1, t) + b * my_cox_de_boor(U, i + 1, p - 1, t)

    def bad_cox_de_boor(U, i, p, t):       # no 0/0 = 0 convention -> NaN on clamped knots
        if p == 0:
            return float(U[i] <= t < U[i + 1])
        a = (t - U[i]) / (U[i + p] - U[i])
        b = (U[i + p + 1] - t) / (U[i + p + 1] - U[i + 1])
        return a * bad_cox_de_boor(U, i, p - 1, t) + b * bad_cox_de_boor(U, i + 1, p - 1, t)

    def my_insert_knot(P, U, p, u):
        k = int(np.searchsorted(U, u, side="right") - 1)
        Q = [P[i] if i <= k - p else P[i - 1] if i > k else
             (1 - (u - U[i]) / (U[i + p] - U[i])) * P[i - 1] + (u - U[i]) / (U[i + p] - U[i]) * P[i]
             for i in range(len(P) + 1)]
        return np.array(Q), np.insert(U, k + 1, u)

    def bad_insert_knot(P, U, p, u):       # forgets to update the knot vector
        return my_insert_knot(P, U, p, u)[0], np.asarray(U)

    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        for check, good, bad in [(ch13.check_bernstein, my_bernstein, bad_bernstein),
                                 (ch13.check_de_casteljau, my_de_casteljau, bad_de_casteljau),
                                 (ch13.check_cox_de_boor, my_cox_de_boor, bad_cox_de_boor),
                                 (ch13.check_insert_knot, my_insert_knot, bad_insert_knot)]:
            ok, ko, todo = check(good), check(bad), check(stub)
            assert ok and str(ok).startswith("PASS"), str(ok)
            assert not ko and str(ko).startswith("FAIL"), str(ko)
            assert not todo and str(todo).startswith("TODO"), str(todo)
    assert "knots_new" in str(ch13.check_insert_knot(bad_insert_knot))
    assert "returned None" in str(ch13.check_bernstein(lambda n, i, t: None))
