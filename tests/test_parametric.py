"""Tests of geomlab.parametric (analytic derivatives and normals) and the ch01 exercise checkers."""
import numpy as np
import pytest

from geomlab import parametric as pm

RNG = np.random.default_rng(0)
U = RNG.uniform(0, 2 * np.pi, 50)
W = RNG.uniform(-1.4, 1.4, 50)


def fd(fun, x, h=1e-6):
    return (fun(x + h) - fun(x - h)) / (2 * h)


@pytest.mark.parametrize("curve", [pm.Circle(1.5, center=(1.0, -2.0)), pm.Ellipse(2.0, 0.5),
                                   pm.Helix(0.7, pitch=1.3, turns=2)])
def test_curve_derivative_vs_finite_differences(curve):
    t = np.linspace(*curve.domain, 37)
    assert np.allclose(curve.tangent(t), fd(curve.eval, t), atol=1e-7)
    T = curve.unit_tangent(t)
    assert np.allclose(np.linalg.norm(T, axis=1), 1.0)


def test_circle_and_helix_analytic():
    c = pm.Circle(2.0, center=(1.0, 1.0))
    P = c.eval(U)
    assert P.shape == (50, 2) and np.allclose(np.linalg.norm(P - [1, 1], axis=1), 2.0)
    assert np.allclose(np.einsum("ij,ij->i", c.tangent(U), P - [1, 1]), 0)          # tangent ⟂ radius
    assert np.allclose(c.normal(U), -(P - [1, 1]) / 2.0)                              # left normal of a CCW circle: inward
    h = pm.Helix(1.0, pitch=2 * np.pi)
    assert np.allclose(np.linalg.norm(h.tangent(U), axis=1), np.sqrt(2))             # constant speed
    assert c.eval(0.5).shape == (2,) and c.eval(np.zeros((3, 4))).shape == (3, 4, 2)


def test_generic_curve_with_numeric_derivative():
    c = pm.ParametricCurve(lambda t: np.stack([np.cos(t), np.sin(2 * t), t], -1), domain=(0, 3), dim=3)
    t = np.linspace(0, 3, 11)
    exact = np.stack([-np.sin(t), 2 * np.cos(2 * t), np.ones_like(t)], -1)
    assert np.allclose(c.tangent(t), exact, atol=1e-8)
    c2 = pm.ParametricCurve(lambda t: np.stack([t, t ** 3], -1), derivative=lambda t: np.stack([1 + 0 * t, 3 * t ** 2], -1))
    assert np.allclose(c2.tangent(t), np.stack([1 + 0 * t, 3 * t ** 2], -1))


def test_sphere_normal_is_position_over_radius():
    S = pm.Sphere(2.5, center=(1.0, 0.0, -1.0))
    P = S.eval(U, W)
    N = S.normal(U, W)
    assert np.allclose(N, (P - S.c) / 2.5, atol=1e-14)
    # the generic formula s_u x s_v / |s_u x s_v| agrees away from the poles
    n = np.cross(S.s_u(U, W), S.s_v(U, W))
    assert np.allclose(n / np.linalg.norm(n, axis=1, keepdims=True), N)
    assert np.allclose(np.linalg.norm(n, axis=1), 2.5 ** 2 * np.cos(W))              # area element r^2 cos v
    # at the poles the normal is the limit
    assert np.allclose(S.normal(0.3, np.pi / 2), [0, 0, 1])


@pytest.mark.parametrize("S", [pm.Sphere(1.3), pm.Torus(2.0, 0.6), pm.Cylinder(0.8, height=3.0),
                               pm.Plane((1, 2, 3), (1, 1, 0), (0, 1, 2))])
def test_surface_derivatives_vs_finite_differences(S):
    u, v = U, np.clip(W, *S.domain[1]) if S.domain[1][1] < 3 else W
    assert np.allclose(S.s_u(u, v), fd(lambda x: S.eval(x, v), u), atol=1e-7)
    assert np.allclose(S.s_v(u, v), fd(lambda x: S.eval(u, x), v), atol=1e-7)
    n = np.cross(S.s_u(u, v), S.s_v(u, v))
    assert np.allclose(S.normal(u, v), n / np.linalg.norm(n, axis=1, keepdims=True))
    N = S.normal(u, v)
    assert np.allclose(np.einsum("ij,ij->i", N, S.s_u(u, v)), 0, atol=1e-12)
    assert np.allclose(np.einsum("ij,ij->i", N, S.s_v(u, v)), 0, atol=1e-12)


def test_torus_normal_points_away_from_core_circle():
    T = pm.Torus(2.0, 0.5)
    P = T.eval(U, W)
    core = 2.0 * np.stack([np.cos(U), np.sin(U), 0 * U], -1)
    assert np.allclose(T.normal(U, W), (P - core) / 0.5)


def test_cylinder_normal():
    C = pm.Cylinder(1.5)
    assert np.allclose(C.normal(U, W + 2), np.stack([np.cos(U), np.sin(U), 0 * U], -1))


def test_broadcasting():
    S = pm.Torus()
    assert S.eval(np.zeros((4, 1)), np.zeros((1, 5))).shape == (4, 5, 3)
    assert S.normal(0.1, 0.2).shape == (3,)


def test_generic_surface_normal_and_singularity():
    S = pm.ParametricSurface(lambda u, v: np.stack([u, v, u ** 2 - v ** 2], -1), domain=((-1, 1), (-1, 1)))
    u, v = RNG.uniform(-1, 1, 20), RNG.uniform(-1, 1, 20)
    n = np.stack([-2 * u, 2 * v, np.ones_like(u)], -1)
    assert np.allclose(S.normal(u, v), n / np.linalg.norm(n, axis=1, keepdims=True), atol=1e-8)
    cone = pm.ParametricSurface(lambda u, v: np.stack([v * np.cos(u), v * np.sin(u), v], -1),
                                domain=((0, 2 * np.pi), (0, 1)))
    with pytest.raises(ValueError, match="singular"):
        cone.normal(np.array([0.5, 1.0]), np.array([0.5, 0.0]))       # the apex v = 0


def test_sample_surface_topology_and_orientation():
    for S, nu, nv, chi in ((pm.Sphere(), 17, 9, 2), (pm.Torus(), 20, 10, 0), (pm.Cylinder(), 12, 4, 0)):
        V, F = pm.sample_surface(S, nu, nv)
        E = np.unique(np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), 1), axis=0)
        assert len(V) - len(E) + len(F) == chi
        assert len(np.unique(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=0)) == 3 * len(F)
    V, F = pm.sample_surface(pm.Sphere(), 33, 17)
    assert len(V) == 32 * 15 + 2
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    assert np.all(np.einsum("ij,ij->i", n, V[F].mean(1)) > 0)            # outward = s_u x s_v
    vol = np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6
    assert 0 < 4 / 3 * np.pi - vol < 0.1                                # inscribed polyhedron


def test_sample_curve():
    t, P = pm.sample_curve(pm.Helix(turns=1), 9)
    assert t[0] == 0 and np.isclose(t[-1], 2 * np.pi) and P.shape == (9, 3)


@pytest.mark.parametrize("call", [
    lambda: pm.Circle(0), lambda: pm.Circle(1, center=(0, 0, 0)), lambda: pm.Circle(np.nan),
    lambda: pm.Circle().eval(np.nan), lambda: pm.Circle().eval("a"), lambda: pm.Circle().eval([0, np.inf]),
    lambda: pm.Ellipse(-1, 1), lambda: pm.Helix(turns=0), lambda: pm.Helix(pitch=np.nan),
    lambda: pm.ParametricCurve(3), lambda: pm.ParametricCurve(np.sin, dim=4),
    lambda: pm.ParametricCurve(np.sin, domain=(1, 0)),
    lambda: pm.ParametricCurve(lambda t: np.stack([t ** 2, t ** 3], -1),
                              derivative=lambda t: np.stack([2 * t, 3 * t ** 2], -1)).unit_tangent(0.0),
    lambda: pm.Helix().normal(0.0),
    lambda: pm.Sphere(-1), lambda: pm.Sphere(center=(0, 0)), lambda: pm.Sphere().eval([0, 1], [0, 1, 2]),
    lambda: pm.Sphere().normal(np.nan, 0.0), lambda: pm.Torus(1, 2), lambda: pm.Torus(0, 0),
    lambda: pm.Cylinder(height=0), lambda: pm.Plane(a=(1, 0, 0), b=(2, 0, 0)),
    lambda: pm.ParametricSurface(domain=((0, 1), (1, 1))), lambda: pm.ParametricSurface(domain=5),
    lambda: pm.ParametricSurface("f"),
    lambda: pm.sample_surface(pm.Circle()), lambda: pm.sample_surface(pm.Sphere(), 1, 5),
    lambda: pm.sample_surface(pm.Sphere(), 5, 2.5), lambda: pm.sample_curve(pm.Sphere()),
    lambda: pm.sample_curve(pm.Circle(), 1),
])
def test_bad_input(call):
    with pytest.raises(ValueError):
        call()


# --------------------------------------------------------------------------- exercise checker (ch01)

def test_check_sphere_normal():
    from geomlab.exercises import ch01

    def good(r, u, v):
        return np.stack([np.cos(u) * np.cos(v), np.sin(u) * np.cos(v), np.sin(v)], -1)

    def unnormalised(r, u, v):
        return r * good(r, u, v)

    def inward(r, u, v):
        return -good(r, u, v)

    def stub(r, u, v):
        raise NotImplementedError

    assert ch01.check_sphere_normal(good)
    for wrong in (unnormalised, inward, lambda r, u, v: 1 / 0):
        res = ch01.check_sphere_normal(wrong)
        assert not res and res.implemented and str(res).startswith("FAIL")
    res = ch01.check_sphere_normal(stub)
    assert not res and not res.implemented and str(res).startswith("TODO")
