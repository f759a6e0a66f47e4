"""Tests for geomlab.surfaces (chapter 7): closed forms, identities, finite-difference fallback, bad input."""
import numpy as np
import pytest

from geomlab import surfaces as S
from geomlab.surfaces import ParametricSurface, principal_from_forms, tessellate

RNG = np.random.default_rng(0)


def _interior(surf, n=50, seed=1, margin=0.1):
    rng = np.random.default_rng(seed)
    (a, b), (c, d) = surf.domain
    u = rng.uniform(a + margin * (b - a), b - margin * (b - a), n)
    v = rng.uniform(c + margin * (d - c), d - margin * (d - c), n)
    return u, v


def _fd_copy(surf):
    """The same map without analytic derivatives (finite-difference fallback)."""
    return ParametricSurface(surf.s, domain=surf.domain, periodic=surf.periodic, name=surf.name + "-fd")


# ----------------------------------------------------------------------------- closed forms

def test_sphere_curvatures():
    for r in (0.5, 1.0, 3.0):
        s = S.sphere(r)
        u, v = _interior(s)
        np.testing.assert_allclose(s.gaussian_curvature(u, v), 1 / r ** 2, rtol=1e-12)
        np.testing.assert_allclose(s.mean_curvature(u, v), 1 / r, rtol=1e-12)
        k1, k2, d1, d2 = s.principal_curvatures(u, v)
        np.testing.assert_allclose(k1, 1 / r, rtol=1e-10)
        np.testing.assert_allclose(k2, 1 / r, rtol=1e-10)
        # outward normal = position / r
        np.testing.assert_allclose(s.normal(u, v), s.point(u, v) / r, atol=1e-12)


def test_torus_closed_forms():
    R, r = 3.0, 1.2
    s = S.torus(R, r)
    u, v = _interior(s, 200)
    K = np.cos(v) / (r * (R + r * np.cos(v)))
    H = (R + 2 * r * np.cos(v)) / (2 * r * (R + r * np.cos(v)))
    np.testing.assert_allclose(s.gaussian_curvature(u, v), K, atol=1e-12)
    np.testing.assert_allclose(s.mean_curvature(u, v), H, atol=1e-12)
    k1, k2, d1, d2 = s.principal_curvatures(u, v)
    np.testing.assert_allclose(k1, np.maximum(1 / r, np.cos(v) / (R + r * np.cos(v))), atol=1e-12)
    np.testing.assert_allclose(k1 + k2, 2 * H, atol=1e-12)
    np.testing.assert_allclose(k1 * k2, K, atol=1e-12)


def test_torus_area_by_quadrature():
    R, r = 2.5, 0.7
    s = S.torus(R, r)
    assert s.area() == pytest.approx(4 * np.pi ** 2 * R * r, rel=1e-13)
    assert s.area(method="scipy") == pytest.approx(4 * np.pi ** 2 * R * r, rel=1e-9)
    # a sub-rectangle: the outer half v in [-pi/2, pi/2]
    sub = s.area(domain=((0, 2 * np.pi), (-np.pi / 2, np.pi / 2)))
    assert sub == pytest.approx(2 * np.pi * r * (np.pi * R + 2 * r), rel=1e-12)


def test_sphere_and_ellipsoid_area():
    assert S.sphere(1.5).area(n=40) == pytest.approx(4 * np.pi * 1.5 ** 2, rel=1e-12)
    a, b, c = 2.0, 1.5, 1.0
    # Knud Thomsen is approximate; compare with scipy dblquad instead
    e = S.ellipsoid(a, b, c)
    assert e.area(n=80) == pytest.approx(e.area(method="scipy"), rel=1e-8)


def test_minimal_surfaces_have_zero_mean_curvature():
    for surf in (S.catenoid(1.3), S.helicoid(0.7)):
        u, v = _interior(surf, 100)
        np.testing.assert_allclose(surf.mean_curvature(u, v), 0.0, atol=1e-12)
    cat = S.catenoid(1.3)
    u, v = _interior(cat, 30)
    np.testing.assert_allclose(cat.gaussian_curvature(u, v), -1 / (1.3 ** 2 * np.cosh(v / 1.3) ** 4), rtol=1e-10)
    hel = S.helicoid(0.7)
    u, v = _interior(hel, 30)
    np.testing.assert_allclose(hel.gaussian_curvature(u, v), -0.49 / (0.49 + v ** 2) ** 2, rtol=1e-10)


def test_graph_surfaces_against_graph_formula():
    for surf, f in ((S.saddle(0.8), (lambda u, v: (1.6 * u, -1.6 * v, 1.6, 0 * u, -1.6))),
                    (S.monkey_saddle(), (lambda u, v: (3 * u * u - 3 * v * v, -6 * u * v, 6 * u, -6 * v, -6 * u)))):
        u, v = _interior(surf, 40)
        fx, fy, fxx, fxy, fyy = f(u, v)
        w = 1 + fx ** 2 + fy ** 2
        K = (fxx * fyy - fxy ** 2) / w ** 2
        # convex-positive convention with the upward normal: H = -div(grad f / sqrt(w)) / 2
        H = -((1 + fy ** 2) * fxx - 2 * fx * fy * fxy + (1 + fx ** 2) * fyy) / (2 * w ** 1.5)
        np.testing.assert_allclose(surf.gaussian_curvature(u, v), K, atol=1e-12)
        np.testing.assert_allclose(surf.mean_curvature(u, v), H, atol=1e-12)


def test_ellipsoid_gaussian_curvature():
    a, b, c = 2.0, 1.5, 1.0
    e = S.ellipsoid(a, b, c)
    u, v = _interior(e, 60)
    x, y, z = np.moveaxis(e.point(u, v), -1, 0)
    K = 1 / (a * b * c * (x ** 2 / a ** 4 + y ** 2 / b ** 4 + z ** 2 / c ** 4)) ** 2
    np.testing.assert_allclose(e.gaussian_curvature(u, v), K, rtol=1e-10)


def test_cylinder_vs_plane_intrinsic():
    r = 1.7
    cyl, pl = S.cylinder(r), S.plane()
    u, v = _interior(cyl, 20)
    E, F, G = cyl.first_fundamental_form(u, v)
    np.testing.assert_allclose(E, r * r)        # ds^2 = r^2 du^2 + dv^2: flat after u -> r u
    np.testing.assert_allclose(F, 0, atol=1e-15)
    np.testing.assert_allclose(G, 1)
    np.testing.assert_allclose(cyl.gaussian_curvature(u, v), 0, atol=1e-14)
    np.testing.assert_allclose(pl.gaussian_curvature(u * 0.1, v * 0.1), 0, atol=1e-14)
    np.testing.assert_allclose(cyl.mean_curvature(u, v), 1 / (2 * r))
    np.testing.assert_allclose(pl.mean_curvature(u * 0.1, v * 0.1), 0, atol=1e-14)


# ----------------------------------------------------------------------------- identities

@pytest.mark.parametrize("name", S.names())
def test_euler_theorem(name):
    surf = S.named(name)
    u, v = _interior(surf, 25, seed=3)
    k1, k2, d1, d2 = surf.principal_curvatures(u, v)
    assert np.all(k1 >= k2 - 1e-14)
    for theta in np.linspace(0, np.pi, 7):
        w = surf.direction_at_angle(u, v, theta)
        kn = surf.normal_curvature(u, v, w)
        np.testing.assert_allclose(kn, k1 * np.cos(theta) ** 2 + k2 * np.sin(theta) ** 2, atol=1e-10)
        # the 3D tangent is cos(theta) d1 + sin(theta) d2
        t = surf.directional_derivative(u, v, w)
        np.testing.assert_allclose(t, np.cos(theta) * d1[...] + np.sin(theta) * d2, atol=1e-10)
    # k1 and k2 are the max / min over a dense set of directions
    th = np.linspace(0, np.pi, 721)
    kn = np.stack([surf.normal_curvature(u, v, np.stack([np.cos(t) + 0 * u, np.sin(t) + 0 * u], -1)) for t in th])
    np.testing.assert_allclose(kn.max(0), k1, atol=1e-4 * (1 + abs(k1).max()))
    np.testing.assert_allclose(kn.min(0), k2, atol=1e-4 * (1 + abs(k2).max()))


@pytest.mark.parametrize("name", S.names())
def test_frames_and_shape_operator(name):
    surf = S.named(name)
    u, v = _interior(surf, 20, seed=4)
    k1, k2, d1, d2 = surf.principal_curvatures(u, v)
    n = surf.normal(u, v)
    frame = np.stack([d1, d2, n], -1)
    np.testing.assert_allclose(frame.swapaxes(-1, -2) @ frame, np.broadcast_to(np.eye(3), frame.shape), atol=1e-10)
    np.testing.assert_allclose(np.linalg.det(frame), 1.0, atol=1e-10)   # right-handed
    Sh = surf.shape_operator(u, v)
    ev = np.sort(np.linalg.eigvals(Sh).real, axis=-1)
    np.testing.assert_allclose(ev[..., 1], k1, atol=1e-9)
    np.testing.assert_allclose(ev[..., 0], k2, atol=1e-9)
    np.testing.assert_allclose(np.trace(Sh, axis1=-2, axis2=-1) / 2, surf.mean_curvature(u, v), atol=1e-10)
    np.testing.assert_allclose(np.linalg.det(Sh), surf.gaussian_curvature(u, v), atol=1e-10)
    # Weingarten: dn/du = J S[:, 0] (finite difference of the normal)
    h = 1e-6
    dn = (surf.normal(u + h, v) - surf.normal(u - h, v)) / (2 * h)
    J = surf.jacobian(u, v)
    np.testing.assert_allclose(dn, np.einsum("...ij,...j->...i", J, Sh[..., :, 0]), atol=1e-6)
    # area element = sqrt(EG - F^2)
    E, F, G = surf.first_fundamental_form(u, v)
    np.testing.assert_allclose(surf.area_element(u, v), np.sqrt(E * G - F * F), rtol=1e-12)
    # darboux frame along d1 reproduces (d1, d2, n)
    k1_, k2_, w1, w2 = principal_from_forms(E, F, G, *surf.second_fundamental_form(u, v))
    T, B, nn = surf.darboux_frame(u, v, w1)
    np.testing.assert_allclose(np.abs(np.einsum("...i,...i", T, d1)), 1.0, atol=1e-9)
    np.testing.assert_allclose(nn, n)
    np.testing.assert_allclose(B, np.cross(n, T), atol=1e-14)


@pytest.mark.parametrize("name", S.names())
def test_finite_difference_fallback_matches_analytic(name):
    surf = S.named(name)
    fd = _fd_copy(surf)
    assert surf.analytic and not fd.analytic
    u, v = _interior(surf, 20, seed=5)
    da, df = surf.derivatives(u, v), fd.derivatives(u, v)
    for k in da:
        np.testing.assert_allclose(df[k], da[k], atol=1e-6 * (1 + np.abs(da[k]).max()), err_msg=k)
    np.testing.assert_allclose(fd.gaussian_curvature(u, v), surf.gaussian_curvature(u, v), atol=1e-5)
    np.testing.assert_allclose(fd.mean_curvature(u, v), surf.mean_curvature(u, v), atol=1e-5)


def test_vectorized_shapes():
    t = S.torus()
    u = np.linspace(0.1, 1, 12).reshape(3, 4)
    assert t.point(u, 0.3).shape == (3, 4, 3)
    assert t.jacobian(u, u).shape == (3, 4, 3, 2)
    assert t.shape_operator(u, u).shape == (3, 4, 2, 2)
    k1, k2, d1, d2 = t.principal_curvatures(u, 0.5)
    assert k1.shape == (3, 4) and d2.shape == (3, 4, 3)
    assert t.normal_curvature(u, u, [1.0, 2.0]).shape == (3, 4)
    assert np.ndim(t.gaussian_curvature(0.1, 0.2)) == 0


def test_normal_section_is_planar_and_on_surface():
    t = S.torus(2.0, 1.0)
    u0, v0 = 0.4, 0.9
    for theta in (0.0, 0.7, np.pi / 2):
        w = t.direction_at_angle(u0, v0, theta)
        P = t.normal_section(u0, v0, w, length=1.0, n_points=41)
        T, B, n = t.darboux_frame(u0, v0, w)
        p = t.point(u0, v0)
        assert P.shape[0] == 41
        np.testing.assert_allclose((P - p) @ B, 0, atol=1e-9)       # in the normal plane
        # on the torus: (sqrt(x^2 + y^2) - R)^2 + z^2 = r^2
        rho = np.hypot(P[:, 0], P[:, 1])
        np.testing.assert_allclose((rho - 2.0) ** 2 + P[:, 2] ** 2, 1.0, atol=1e-9)
        # its curvature at p is the normal curvature: fit a parabola in the (T, n) plane
        x, z = (P - p) @ T, (P - p) @ n
        c = np.polyfit(x[15:26], z[15:26], 4)
        assert -2 * c[2] == pytest.approx(float(t.normal_curvature(u0, v0, w)), abs=1e-3)


def test_normal_section_stops_at_domain_boundary():
    s = S.saddle(1.0, size=0.5)
    P = s.normal_section(0.2, 0.0, [1.0, 0.0], length=2.0, n_points=41)
    assert 1 < P.shape[0] < 41 and np.all(np.abs(P[:, 0]) <= 0.25 + 1e-9)


def test_tessellate_closed_meshes():
    for surf, chi in ((S.torus(), 0), (S.sphere(), 2), (S.ellipsoid(), 2)):
        V, F = tessellate(surf, 24, 12)
        e = np.unique(np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), 1), axis=0)
        assert V.shape[0] - len(e) + F.shape[0] == chi
        # outward orientation: signed volume positive
        vol = np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6
        assert vol > 0
    V, F = tessellate(S.plane(), 3, 2)
    assert V.shape == (12, 3) and F.shape == (12, 3)


# ----------------------------------------------------------------------------- bad input

BAD_UV = [(np.nan, 0.0), ("a", 0.0), (np.zeros(3), np.zeros(4)), (1j, 0.0), (True, 0.0)]
METHODS = ["point", "jacobian", "normal", "gauss_map", "first_fundamental_form", "second_fundamental_form",
           "shape_operator", "principal_curvatures", "mean_curvature", "gaussian_curvature",
           "area_element", "tangent_plane", "derivatives"]


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("uv", BAD_UV, ids=["nan", "str", "shape", "complex", "bool"])
def test_bad_parameters_raise(method, uv):
    with pytest.raises(ValueError, match=r"^u|^v|u, v"):
        getattr(S.torus(), method)(*uv)


@pytest.mark.parametrize("method", ["normal", "second_fundamental_form", "principal_curvatures",
                                    "mean_curvature", "gaussian_curvature", "shape_operator"])
def test_singular_point_raises(method):
    with pytest.raises(ValueError, match="singular"):
        getattr(S.sphere(), method)(0.3, np.pi / 2)


@pytest.mark.parametrize("method", ["normal_curvature", "directional_derivative", "darboux_frame"])
@pytest.mark.parametrize("d", [[0.0, 0.0], [1.0, 2.0, 3.0], [np.nan, 1.0], [[1.0, 0.0]] * 3],
                         ids=["zero", "len3", "nan", "shape"])
def test_bad_direction_raises(method, d):
    with pytest.raises(ValueError, match="direction"):
        getattr(S.torus(), method)(np.zeros(2), np.zeros(2), d)


def test_bad_constructor_and_factories():
    with pytest.raises(ValueError, match="s:"):
        ParametricSurface(3)
    with pytest.raises(ValueError, match="s:"):
        ParametricSurface(lambda u, v: np.stack([u, v], -1))
    with pytest.raises(ValueError, match="domain"):
        ParametricSurface(lambda u, v: np.stack([u, v, u], -1), domain=((1, 0), (0, 1)))
    with pytest.raises(ValueError, match="s_u"):
        ParametricSurface(lambda u, v: np.stack([u, v, u], -1), s_u="x")
    with pytest.raises(ValueError, match="r"):
        S.torus(1.0, 2.0)
    with pytest.raises(ValueError, match="r"):
        S.sphere(-1.0)
    with pytest.raises(ValueError, match="name"):
        S.named("klein_bottle")
    with pytest.raises(ValueError, match="params"):
        S.named("sphere", R=2)
    with pytest.raises(ValueError, match="method"):
        S.torus().area(method="monte-carlo")
    with pytest.raises(ValueError, match="n"):
        S.torus().area(n=0)
    with pytest.raises(ValueError, match="domain"):
        S.torus().area(domain=((0, np.nan), (0, 1)))
    with pytest.raises(ValueError, match="surface"):
        tessellate("torus", 4, 4)
    with pytest.raises(ValueError, match="nu"):
        tessellate(S.torus(), 0, 4)
    with pytest.raises(ValueError, match="length"):
        S.torus().normal_section(0.0, 0.0, [1.0, 0.0], length=-1)
    with pytest.raises(ValueError, match="E, F, G"):
        principal_from_forms(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="L"):
        principal_from_forms(1.0, 0.0, 1.0, np.nan, 0.0, 0.0)


# ----------------------------------------------------------------------------- exercise checkers (ch07)

def _stub(*a):
    raise NotImplementedError


def test_checker_first_fundamental_form():
    from geomlab.exercises import ch07
    good = lambda su, sv: (np.sum(su * su, -1), np.sum(su * sv, -1), np.sum(sv * sv, -1))  # noqa: E731
    assert ch07.check_first_fundamental_form(good)
    r = ch07.check_first_fundamental_form(lambda su, sv: (np.sum(su * su, -1), np.sum(su * sv, -1),
                                                         np.sum(su * su, -1)))
    assert not r and str(r).startswith("FAIL")
    assert not ch07.check_first_fundamental_form(lambda su, sv: np.sum(su * sv))
    assert str(ch07.check_first_fundamental_form(_stub)).startswith("TODO")


def test_checker_normal_curvature():
    from geomlab.exercises import ch07

    def good(first, second, t):
        (E, F, G), (L, M, N), (a, b) = first, second, t
        return (L * a * a + 2 * M * a * b + N * b * b) / (E * a * a + 2 * F * a * b + G * b * b)

    def wrong(first, second, t):      # the notes' t^T II t / t^T t: forgets the first fundamental form
        (L, M, N), (a, b) = second, t
        return (L * a * a + 2 * M * a * b + N * b * b) / (a * a + b * b)

    assert ch07.check_normal_curvature(good)
    r = ch07.check_normal_curvature(wrong)
    assert not r and "FAIL" in str(r)
    assert not ch07.check_normal_curvature(lambda *a: 1 / 0)
    assert str(ch07.check_normal_curvature(_stub)).startswith("TODO")


def test_checker_curvatures_from_forms():
    from geomlab.exercises import ch07
    K = lambda I, II: (II[0] * II[2] - II[1] ** 2) / (I[0] * I[2] - I[1] ** 2)  # noqa: E731
    H = lambda I, II: (I[0] * II[2] - 2 * I[1] * II[1] + I[2] * II[0]) / (2 * (I[0] * I[2] - I[1] ** 2))  # noqa: E731
    assert ch07.check_gaussian_curvature_from_forms(K)
    assert not ch07.check_gaussian_curvature_from_forms(lambda I, II: II[0] * II[2] - II[1] ** 2)
    assert str(ch07.check_gaussian_curvature_from_forms(_stub)).startswith("TODO")
    assert ch07.check_mean_curvature_from_forms(H)
    assert not ch07.check_mean_curvature_from_forms(lambda I, II: (II[0] + II[2]) / 2)
    assert str(ch07.check_mean_curvature_from_forms(_stub)).startswith("TODO")


def test_more_bad_input():
    with pytest.raises(ValueError, match="E, F, G, L, M, N"):
        principal_from_forms(np.ones(2), np.zeros(3), 1.0, 0.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="nv"):
        tessellate(S.torus(), 4, 2.5)
    with pytest.raises(ValueError, match="theta"):
        S.torus().direction_at_angle(np.zeros(2), np.zeros(2), np.zeros(3))
    with pytest.raises(ValueError, match="theta"):
        S.torus().direction_at_angle(0.0, 0.0, np.nan)
    with pytest.raises(ValueError, match="u, v"):
        S.torus().normal_section(np.zeros(2), 0.0, [1.0, 0.0])
    with pytest.raises(ValueError, match="n_points"):
        S.torus().normal_section(0.0, 0.0, [1.0, 0.0], n_points=1)
    with pytest.raises(ValueError, match="direction"):
        S.torus().normal_section(0.0, 0.0, [0.0, 0.0])
    with pytest.raises(ValueError, match="periodic"):
        ParametricSurface(lambda u, v: np.stack([u, v, u], -1), periodic=(True,))
