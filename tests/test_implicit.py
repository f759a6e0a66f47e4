"""Tests of geomlab.implicit: values, analytic gradients vs finite differences, CSG, blends, classify."""
import numpy as np
import pytest

from geomlab import implicit as im

RNG = np.random.default_rng(1)
X3 = RNG.uniform(-2, 2, (300, 3))
X2 = RNG.uniform(-2, 2, (300, 2))


def fd_grad(f, X, h=1e-6):
    G = np.empty_like(X)
    for i in range(X.shape[1]):
        e = np.zeros(X.shape[1])
        e[i] = h
        G[:, i] = (f(X + e) - f(X - e)) / (2 * h)
    return G


PRIMS = {
    "sphere": (im.Sphere(1.2, center=(0.1, 0.2, -0.3)), X3),
    "sphere_sdf": (im.Sphere(1.2, sdf=True), X3),
    "circle": (im.Circle(0.8, center=(0.5, 0.0)), X2),
    "torus": (im.Torus(1.0, 0.3), X3),
    "torus_sdf": (im.Torus(1.0, 0.3, sdf=True), X3),
    "plane": (im.Plane((1.0, 2.0, 2.0), offset=0.5), X3),
    "box": (im.Box((0.7, 0.5, 0.9)), X3),
    "box2": (im.Box((0.7, 0.5), center=(0.2, 0.1)), X2),
    "user": (im.ImplicitFunction(lambda X: X[:, 0] ** 3 + X[:, 1] * X[:, 2], dim=3), X3),
}


@pytest.mark.parametrize("name", sorted(PRIMS))
def test_gradient_vs_finite_differences(name):
    f, X = PRIMS[name]
    assert np.allclose(f.gradient(X), fd_grad(f, X), atol=1e-6)


def test_sphere_and_circle_values():
    S = im.Sphere(2.0)
    assert S([0, 0, 2.0]) == 0 and S([0, 0, 0.0]) == -4 and S([3.0, 0, 0]) == 5
    assert np.allclose(S.gradient(X3), 2 * X3)                  # notes: (2x, 2y, 2z)
    P = X3 / np.linalg.norm(X3, axis=1, keepdims=True) * 2.0
    assert np.allclose(S.normal(P), P / 2.0)
    assert np.allclose(S.distance(X3), np.abs(np.linalg.norm(X3, axis=1) - 2))
    assert np.allclose(np.linalg.norm(S.project(X3), axis=1), 2.0)
    C = im.Circle(1.0)
    assert C.dim == 2 and C([0.6, 0.8]) == pytest.approx(0.0)


def test_torus_forms_share_the_zero_set():
    T, Ts = im.Torus(1.0, 0.3), im.Torus(1.0, 0.3, sdf=True)
    u, v = RNG.uniform(0, 2 * np.pi, (2, 100))
    P = np.stack([(1 + 0.3 * np.cos(v)) * np.cos(u), (1 + 0.3 * np.cos(v)) * np.sin(u), 0.3 * np.sin(v)], 1)
    assert np.allclose(T(P), 0, atol=1e-12) and np.allclose(Ts(P), 0, atol=1e-12)
    assert np.array_equal(np.sign(T(X3)), np.sign(Ts(X3)))
    n = np.stack([np.cos(u) * np.cos(v), np.sin(u) * np.cos(v), np.sin(v)], 1)
    assert np.allclose(T.normal(P), n) and np.allclose(Ts.normal(P), n)


def test_sdf_primitives_are_distances():
    B = im.Box((1.0, 2.0, 0.5))
    assert B([3.0, 0, 0]) == 2.0 and B([0, 0, 0.0]) == -0.5
    assert B([2.0, 3.0, 0.0]) == pytest.approx(np.sqrt(2))
    assert np.allclose(np.linalg.norm(im.Torus(sdf=True).gradient(X3), axis=1), 1.0)
    pl = im.Plane((0, 0, 3.0), offset=1.0)
    assert np.allclose(pl(X3), X3[:, 2] - 1.0)


def test_csg_min_max():
    a, b = im.Sphere(1.0, sdf=True), im.Sphere(1.0, center=(1.0, 0, 0), sdf=True)
    fa, fb = a(X3), b(X3)
    assert np.array_equal((a | b)(X3), np.minimum(fa, fb)) and np.array_equal(im.union(a, b)(X3), np.minimum(fa, fb))
    assert np.array_equal((a & b)(X3), np.maximum(fa, fb))
    assert np.array_equal((a - b)(X3), np.maximum(fa, -fb))
    # set semantics of the sign
    assert np.array_equal(im.classify(a | b, X3) < 0, (fa < 0) | (fb < 0))
    assert np.array_equal(im.classify(a & b, X3) < 0, (fa < 0) & (fb < 0))
    assert np.array_equal(im.classify(a - b, X3) < 0, (fa < 0) & ~(fb < 0) & (fb != 0))
    for op in (a | b, a & b, a - b):          # away from the crease the gradient is exact
        crease = np.abs(np.abs(fa) - np.abs(fb)) < 1e-3
        assert np.allclose(op.gradient(X3)[~crease], fd_grad(op, X3)[~crease], atol=1e-6)


def test_smooth_min_properties():
    a, b = RNG.normal(size=(2, 1000))
    for k in (0.1, 0.5, 2.0):
        m, h = im.smooth_min(a, b, k=k)
        assert np.all(m <= np.minimum(a, b) + 1e-15) and np.all(m >= np.minimum(a, b) - k / 4 - 1e-15)
        far = np.abs(a - b) >= k
        assert np.allclose(m[far], np.minimum(a, b)[far])
        # dm/da = h, dm/db = 1 - h
        eps = 1e-7
        assert np.allclose((im.smooth_min(a + eps, b, k=k)[0] - im.smooth_min(a - eps, b, k=k)[0]) / (2 * eps), h, atol=1e-6)
        assert np.allclose((im.smooth_min(a, b + eps, k=k)[0] - im.smooth_min(a, b - eps, k=k)[0]) / (2 * eps), 1 - h, atol=1e-6)


@pytest.mark.parametrize("op", ["union", "intersection", "difference"])
def test_smooth_blend_gradient_and_limits(op):
    a, b = im.Sphere(1.0, sdf=True), im.Torus(1.0, 0.4, sdf=True)
    s = im.SmoothBlend(a, b, k=0.3, op=op)
    assert np.allclose(s.gradient(X3), fd_grad(s, X3), atol=1e-5)
    hard = {"union": a | b, "intersection": a & b, "difference": a - b}[op]
    assert np.all(np.abs(s(X3) - hard(X3)) <= 0.3 / 4 + 1e-12)
    tiny = im.SmoothBlend(a, b, k=1e-9, op=op)
    assert np.allclose(tiny(X3), hard(X3), atol=1e-9)
    f = {"union": im.smooth_union, "intersection": im.smooth_intersection, "difference": im.smooth_difference}[op]
    assert np.array_equal(f(a, b, k=0.3)(X3), s(X3))


def test_smooth_union_fills_the_gap():
    a, b = im.Circle(1.0, sdf=True), im.Circle(1.0, center=(2.2, 0), sdf=True)
    mid = np.array([[1.1, 0.0]])
    assert (a | b)(mid)[0] > 0 and im.smooth_union(a, b, k=0.5)(mid)[0] < 0


def test_classify():
    S = im.Sphere(1.0)
    X = np.array([[0, 0, 0], [1, 0, 0], [0, 0, 2], [0, 0.9999, 0]], dtype=float)
    assert im.classify(S, X).tolist() == [-1, 0, 1, -1]
    assert im.classify(S, X, tol=1e-3).tolist() == [-1, 0, 1, 0]
    assert im.classify(lambda P: P[:, 0] - 0.5, X).tolist() == [-1, 1, -1, -1]
    assert im.classify(S, X).dtype == np.int8


def test_numeric_gradient_fallback():
    f = im.ImplicitFunction(lambda X: np.sin(X[:, 0]) * X[:, 1], dim=2)
    G = f.gradient(X2)
    assert np.allclose(G, np.stack([np.cos(X2[:, 0]) * X2[:, 1], np.sin(X2[:, 0])], 1), atol=1e-8)
    g = im.numeric_gradient(lambda X: (X ** 2).sum(1), X3, h=1e-4)
    assert np.allclose(g, 2 * X3, atol=1e-8)


def test_single_point_and_inputs_not_mutated():
    S = im.Sphere(1.0)
    x = np.array([0.5, 0.5, 0.5])
    assert isinstance(S(x), float) and S.gradient(x).shape == (3,)
    X = X3.copy()
    (S | im.Torus())(X)
    assert np.array_equal(X, X3)


@pytest.mark.parametrize("call", [
    lambda: im.Sphere(0), lambda: im.Sphere(1, center=(0, 0)), lambda: im.Sphere(1, dim=4),
    lambda: im.Sphere()(np.zeros((3, 2))), lambda: im.Sphere()([[np.nan, 0, 0]]), lambda: im.Sphere()("x"),
    lambda: im.Sphere().gradient(np.zeros((0, 3))), lambda: im.Sphere().normal([0.0, 0.0, 0.0]),
    lambda: im.Sphere().project([0.0, 0.0, 0.0]),
    lambda: im.Torus(1.0, 1.0), lambda: im.Torus(-1, 0.2), lambda: im.Torus(r=np.inf),
    lambda: im.Plane((0, 0, 0)), lambda: im.Plane((1, 0, 0, 0)), lambda: im.Plane((1, 0, 0), offset=np.nan),
    lambda: im.Box((1, -1, 1)), lambda: im.Box((1,)), lambda: im.Box((1, 1), center=(0, 0, 0)),
    lambda: im.Union(im.Sphere(), im.Circle()), lambda: im.Union(im.Sphere(), 3), lambda: im.Sphere() | "a",
    lambda: im.SmoothBlend(im.Sphere(), im.Sphere(), k=0), lambda: im.SmoothBlend(im.Sphere(), im.Sphere(), op="xor"),
    lambda: im.smooth_min([0.0], [1.0], k=-1),
    lambda: im.classify(im.Sphere(), [[0, 0]]), lambda: im.classify(3, [[0, 0, 0]]),
    lambda: im.classify(im.Sphere(), [[0, 0, 0]], tol=-1),
    lambda: im.classify(lambda X: np.full(len(X), np.nan), [[0, 0, 0]]),
    lambda: im.classify(lambda X: np.zeros(5), [[0, 0, 0]]),
    lambda: im.ImplicitFunction(3), lambda: im.ImplicitFunction(np.sum, dim=5),
    lambda: im.ImplicitFunction(np.sum, gradient=1),
    lambda: im.numeric_gradient(None, X3), lambda: im.numeric_gradient(np.sum, X3, h=0),
    lambda: im.numeric_gradient(np.sum, [1.0, 2.0]),
])
def test_bad_input(call):
    with pytest.raises(ValueError):
        call()


# --------------------------------------------------------------------------- exercise checkers (ch01)

def test_check_implicit_torus():
    from geomlab.exercises import ch01

    def good(X, R, r):
        q = (X ** 2).sum(1) + R ** 2 - r ** 2
        return q ** 2 - 4 * R ** 2 * (X[:, 0] ** 2 + X[:, 1] ** 2)

    def typo(X, R, r):                       # 4 R^2 (x^2 + z^2): the wrong axis
        q = (X ** 2).sum(1) + R ** 2 - r ** 2
        return q ** 2 - 4 * R ** 2 * (X[:, 0] ** 2 + X[:, 2] ** 2)

    def stub(X, R, r):
        raise NotImplementedError

    assert ch01.check_implicit_torus(good)
    assert ch01.check_implicit_torus(lambda X, R, r: im.Torus(R, r)(X))
    assert not ch01.check_implicit_torus(typo) and "FAIL" in str(ch01.check_implicit_torus(typo))
    assert not ch01.check_implicit_torus(lambda X, R, r: good(X, R, r)[:-1])
    r = ch01.check_implicit_torus(stub)
    assert not r and not r.implemented


def test_check_smooth_union():
    from geomlab.exercises import ch01

    def good(a, b, k):
        h = np.clip(0.5 + 0.5 * (b - a) / k, 0, 1)
        return b + (a - b) * h - k * h * (1 - h)

    assert ch01.check_smooth_union(good)
    assert not ch01.check_smooth_union(lambda a, b, k: np.minimum(a, b))        # the hard min
    assert not ch01.check_smooth_union(lambda a, b, k: None)
    assert not ch01.check_smooth_union(lambda a, b, k: (_ for _ in ()).throw(NotImplementedError())).implemented
