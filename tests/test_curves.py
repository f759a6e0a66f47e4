"""Chapter 5: smooth curves against closed forms."""
import numpy as np
import pytest
from scipy import integrate

from geomlab import curves as C


def test_arc_length_circle_and_helix():
    assert abs(C.arc_length(C.circle(2.5)) - 5 * np.pi) < 1e-8
    h = C.helix(1.5, 0.3, turns=3)
    assert abs(C.arc_length(h) - 6 * np.pi * np.hypot(1.5, 0.3)) < 1e-8
    assert abs(C.arc_length(C.cardioid(1.0)) - 8.0) < 1e-8


def test_arc_length_of_ellipse_matches_elliptic_integral():
    from scipy.special import ellipe
    a, b = 3.0, 1.0
    exact = 4 * a * ellipe(1 - b ** 2 / a ** 2)
    assert abs(C.arc_length(C.ellipse(a, b)) - exact) < 1e-8


def test_same_curve_two_parametrizations():
    t = np.linspace(0, 1, 11)
    P1, P2 = C.line(1)(t), C.line(2)(np.sqrt(t))
    np.testing.assert_allclose(P1, P2, atol=1e-15)
    assert abs(C.arc_length(C.line(1)) - C.arc_length(C.line(2))) < 1e-10
    # the speeds differ: |p1'| constant, |p2'| = 2 sqrt2 u
    np.testing.assert_allclose(C.speed(C.line(2), t), 2 * np.sqrt(2) * t, atol=1e-14)


def test_arc_length_parameters_inverts_length():
    e = C.ellipse(2, 1)
    s = np.linspace(0, C.arc_length(e), 9)
    t = C.arc_length_parameters(e, s)
    for ti, si in zip(t, s):
        assert abs(C.arc_length(e, 0, ti) - si) < 1e-9
    r = C.reparametrize_by_arc_length(e)
    np.testing.assert_allclose(C.speed(r, np.linspace(0, r.domain[1], 7)), 1.0, atol=1e-9)


def test_curvature_closed_forms():
    t = np.linspace(0.1, 6.0, 25)
    np.testing.assert_allclose(C.curvature(C.circle(3.0), t), 1 / 3.0, rtol=1e-12)
    a, b = 2.0, 0.7
    exact = a * b / (a ** 2 * np.sin(t) ** 2 + b ** 2 * np.cos(t) ** 2) ** 1.5
    np.testing.assert_allclose(C.curvature(C.ellipse(a, b), t), exact, rtol=1e-12)
    np.testing.assert_allclose(C.curvature(C.helix(2.0, 0.5), t), 2.0 / (4 + 0.25), rtol=1e-12)
    tt = np.linspace(-1, 1, 9)
    np.testing.assert_allclose(C.curvature(C.parabola(0.5), tt), 1.0 / (1 + tt ** 2) ** 1.5, rtol=1e-12)


def test_clockwise_circle_has_negative_signed_curvature():
    cw = C.Curve(lambda t: np.c_[np.cos(-t), np.sin(-t)], (0, 2 * np.pi))
    assert np.all(C.curvature(cw, np.linspace(0.5, 5, 5)) < 0)


def test_finite_difference_fallback_matches_analytic():
    e = C.ellipse(2, 1)
    fd = C.Curve(e.position, e.domain)
    t = np.linspace(0.2, 6, 11)
    np.testing.assert_allclose(C.curvature(fd, t), C.curvature(e, t), rtol=1e-4)


def test_curvature_normal_is_kappa_times_normal():
    e, t = C.ellipse(2, 1), np.linspace(0, 6, 13)
    np.testing.assert_allclose(C.curvature_normal(e, t), C.curvature(e, t)[:, None] * C.unit_normal(e, t),
                               atol=1e-12)
    h = C.helix(1.0, 0.4)
    K = C.curvature_normal(h, t)
    np.testing.assert_allclose(np.linalg.norm(K, axis=1), C.curvature(h, t), rtol=1e-12)
    np.testing.assert_allclose(np.einsum("ij,ij->i", K, C.unit_tangent(h, t)), 0, atol=1e-12)


def test_osculating_circle_and_three_point_limit():
    e, t = C.ellipse(2, 1), 0.4
    c, r = C.osculating_circle(e, [t])
    assert abs(r[0] - 1 / C.curvature(e, t)[0]) < 1e-12
    errs = []
    for h in (1e-1, 1e-2, 1e-3):
        cc, rr = C.circle_through_points(e([t - h]), e([t]), e([t + h]))
        errs.append(abs(rr[0] - r[0]))
    assert errs[0] > errs[1] > errs[2] and errs[2] < 1e-5
    # straight line: infinite radius, no NaN
    c, r = C.osculating_circle(C.line(1), [0.5])
    assert np.isinf(r[0]) and not np.any(np.isnan(c))


def test_secant_tends_to_tangent():
    e = C.ellipse(2, 1)
    T = C.unit_tangent(e, [1.0])[0]
    errs = [np.linalg.norm(C.secant_direction(e, [1.0], h)[0] - T) for h in (0.5, 0.05, 0.005)]
    assert errs[0] > errs[1] > errs[2] and errs[2] < 5e-3


@pytest.mark.parametrize("call, match", [
    (lambda: C.circle(-1), "r"),
    (lambda: C.circle(np.nan), "r"),
    (lambda: C.line(1)([2.0]), "domain"),
    (lambda: C.circle(1)([np.nan]), "NaN"),
    (lambda: C.circle(1)(np.zeros((2, 2))), "1-D"),
    (lambda: C.arc_length_parameters(C.circle(1), [10.0]), "length"),
    (lambda: C.unit_tangent(C.line(2), [0.0]), "singular"),
    (lambda: C.secant_direction(C.circle(1), [0.0], 0.0), "non-zero"),
    (lambda: C.circle_through_points([0, 0], [1, 0], [np.nan, 0]), "NaN"),
    (lambda: C.circle_through_points([0, 0, 0, 0], [1, 0, 0, 0], [0, 1, 0, 0]), "shape"),
    (lambda: C.line(7), "power"),
])
def test_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_limacon_turning_number_two():
    from geomlab.discrete_curves import inscribed_polygon, turning_number
    assert turning_number(inscribed_polygon(C.limacon(1, 2), 400)) == 2
    fd = C.Curve(C.limacon().position, (0, 2 * np.pi))
    t = np.linspace(0.1, 6, 9)
    np.testing.assert_allclose(C.curvature(fd, t), C.curvature(C.limacon(), t), rtol=1e-4)
