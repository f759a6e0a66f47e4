"""Chapter 7's core exercises: the instructor solutions pass, plausible wrong answers fail (with partial credit)."""

import numpy as np

from geomlab.exercises import ch07

from exercise_support import assert_caught, solution_module

S7 = solution_module(7)


def _dot(a, b):
    return np.einsum("...i,...i->...", a, b)


def _principal(surface, u, v, *, sign=-1.0, use_first=True, solver="eig", normalize=True, ascending=False):
    """The solution with one thing changed (the knobs are the wrong answers)."""
    d = surface.derivatives(u, v)
    su, sv = d["s_u"], d["s_v"]
    c = np.cross(su, sv)
    n = c / np.linalg.norm(c, axis=-1, keepdims=True)
    E, F, G = _dot(su, su), _dot(su, sv), _dot(sv, sv)
    I = np.stack([np.stack([E, F], -1), np.stack([F, G], -1)], -2) if use_first else np.broadcast_to(np.eye(2), E.shape + (2, 2))
    L, M, N = (sign * _dot(d[k], n) for k in ("s_uu", "s_uv", "s_vv"))
    II = np.stack([np.stack([L, M], -1), np.stack([M, N], -1)], -2)
    Sh = np.linalg.solve(I, II)
    lam, W = (np.linalg.eigh(Sh) if solver == "eigh" else np.linalg.eig(Sh))
    lam, W = lam.real, W.real
    order = np.argsort(lam if ascending else -lam, axis=-1)
    k = np.take_along_axis(lam, order, -1)
    W = np.take_along_axis(W, order[..., None, :], -1)
    D = np.einsum("...ij,...jk->...ik", np.stack([su, sv], -1), W)
    if normalize:
        D = D / np.linalg.norm(D, axis=-2, keepdims=True)
    return k[..., 0], k[..., 1], D[..., 0], D[..., 1]


def test_principal_curvatures_solution_and_knobs():
    assert ch07.check_principal_curvatures(S7.my_principal_curvatures, hidden=True)
    assert ch07.check_principal_curvatures(lambda s, u, v: _principal(s, u, v), hidden=True)   # the knobs at rest


def test_principal_curvatures_wrong_answers():
    chk = ch07.check_principal_curvatures
    r = assert_caught(chk(lambda s, u, v: _principal(s, u, v, sign=+1.0)))      # the notes' L = s_uu . n
    assert "`k1`" in r.message
    r = assert_caught(chk(lambda s, u, v: _principal(s, u, v, use_first=False)), partial=False)   # eigen of II alone
    r = assert_caught(chk(lambda s, u, v: _principal(s, u, v, solver="eigh")), partial=True)      # I^-1 II is not symmetric
    assert r.outcomes[0].passed                                          # torus: F = M = 0, diagonal
    assert_caught(chk(lambda s, u, v: _principal(s, u, v, normalize=False)), partial=False)
    assert "not a unit vector" in chk(lambda s, u, v: _principal(s, u, v, normalize=False)).message
    assert_caught(chk(lambda s, u, v: _principal(s, u, v, ascending=True)), partial=False)
    r = chk(lambda s, u, v: S7.my_principal_curvatures(s, u, v)[:2] + (np.zeros((len(u), 2)),) * 2)
    assert not r and "shape" in r.message and "3D unit vectors" in r.message                  # parameter-space directions


def test_principal_directions_up_to_sign():
    flipped = lambda s, u, v: tuple(x if i < 2 else -x for i, x in enumerate(S7.my_principal_curvatures(s, u, v)))  # noqa: E731
    assert ch07.check_principal_curvatures(flipped, hidden=True)


def test_surface_area_wrong_answers():
    chk = ch07.check_surface_area
    assert chk(S7.my_surface_area, hidden=True)

    def gauss(surface, domain, n, integrand, jacobian=True):
        (a, b), (c, e) = domain
        x, w = np.polynomial.legendre.leggauss(n)
        U, W = np.meshgrid(0.5 * (b - a) * x + 0.5 * (a + b), 0.5 * (e - c) * x + 0.5 * (c + e), indexing="ij")
        d = surface.derivatives(U, W)
        f = integrand(_dot(d["s_u"], d["s_u"]), _dot(d["s_u"], d["s_v"]), _dot(d["s_v"], d["s_v"]))
        return float((0.25 * (b - a) * (e - c) if jacobian else 1.0) * (w @ f @ w))

    right = lambda E, F, G: np.sqrt(E * G - F * F)  # noqa: E731
    r = assert_caught(chk(lambda s, dom: gauss(s, dom, 40, lambda E, F, G: np.sqrt(E * G))), partial=True)   # forgot F^2
    assert r.outcomes[0].passed and "ellipsoid" in r.message              # the torus has F = 0
    assert_caught(chk(lambda s, dom: gauss(s, dom, 40, right, jacobian=False)), partial=False)   # [-1, 1]^2 weights only
    r = assert_caught(chk(lambda s, dom: gauss(s, s.domain.tolist(), 40, right)), partial=True)  # ignores `domain`
    assert r.outcomes[0].passed and r.outcomes[1].passed and "saddle" in r.message

    def midpoint(surface, domain, n=20):                # midpoint rule, 20 x 20: not accurate enough
        (a, b), (c, e) = domain
        u = a + (np.arange(n) + 0.5) * (b - a) / n
        v = c + (np.arange(n) + 0.5) * (e - c) / n
        U, W = np.meshgrid(u, v, indexing="ij")
        d = surface.derivatives(U, W)
        return float(np.linalg.norm(np.cross(d["s_u"], d["s_v"]), axis=-1).sum() * (b - a) * (e - c) / n ** 2)

    r = assert_caught(chk(midpoint), partial=True)
    assert r.outcomes[0].passed                          # periodic torus: the midpoint rule is spectrally accurate
    assert "differs from the reference" in r.message


def test_reference_is_off_limits_and_warm_ups_keep_their_behaviour():
    r = ch07.check_principal_curvatures(lambda s, u, v: s.principal_curvatures(u, v))
    assert r.points == 0 and "geomlab.surfaces.ParametricSurface.principal_curvatures" in r.forbidden_calls
    r = ch07.check_surface_area(lambda s, dom: float(np.sum(s.area_element(0.0, 0.0))) * 0 + S7.my_surface_area(s, dom))
    assert r.points == 0 and r.forbidden_calls == ("geomlab.surfaces.ParametricSurface.area_element",)
    for name in ("first_fundamental_form", "normal_curvature", "gaussian_curvature_from_forms",
                 "mean_curvature_from_forms"):
        r = getattr(ch07, f"check_{name}")(getattr(S7, f"my_{name}"), hidden=True)
        assert r and r.n_cases > len(ch07.cases(name)), (name, str(r))
