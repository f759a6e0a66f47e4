"""The chapter 5/6 checkers accept the reference and reject wrong answers."""
import numpy as np
import pytest

from geomlab import curves as C
from geomlab import discrete_curves as D
from geomlab.exercises import ch05, ch06

from exercise_support import assert_caught, solution_module


def test_ch05_reference_passes_and_wrong_fails():
    ok = lambda d1, d2: (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.linalg.norm(d1, axis=1) ** 3
    unsigned = lambda d1, d2: np.abs(ok(d1, d2))
    assert ch05.check_signed_curvature(ok)
    r = ch05.check_signed_curvature(unsigned)
    assert not r and "clockwise" in r.message
    assert ch05.check_circumcircle(lambda p, q, r: C.circle_through_points(p, q, r)[0][0])
    assert not ch05.check_circumcircle(lambda p, q, r: (p + q + r) / 3)       # centroid is wrong
    assert ch05.check_arc_length(lambda c: C.arc_length(c))
    chord = lambda c: float(np.linalg.norm(np.diff(c.sample(50), axis=0), axis=1).sum())
    assert not ch05.check_arc_length(chord)


def test_ch06_reference_passes_and_wrong_fails():
    assert ch06.check_polyline_length(lambda P, closed: D.polyline_length(P, closed=closed))
    assert not ch06.check_polyline_length(lambda P, closed: D.polyline_length(P))   # ignores closing edge
    assert ch06.check_turning_angles(lambda P: D.turning_angles(P, closed=True))
    unsigned = lambda P: np.abs(D.turning_angles(P, closed=True))
    assert not ch06.check_turning_angles(unsigned)
    assert ch06.check_laplacian_step(lambda P, lam: P + lam * (D.curve_laplacian(len(P)) @ P))
    assert not ch06.check_laplacian_step(lambda P, lam: P + lam * (np.roll(P, 1, 0) - P))


def test_stub_reports_todo_without_raising():
    def my_stub(*a):
        raise NotImplementedError("write me")
    for check in (ch05.check_signed_curvature, ch06.check_turning_angles, ch06.check_polyline_length):
        r = check(my_stub)
        assert not r and not r.implemented and str(r).startswith("TODO")


# ----------------------------------------------------------------------------- core exercises: wrong answers

S5, S6 = solution_module(5), solution_module(6)


def test_ch05_frenet_frame_wrong_answers():
    assert ch05.check_frenet_frame(S5.my_frenet_frame, hidden=True)

    def n_from_acceleration(curve, t):      # N = p''/|p''|: right only for unit-speed curves
        k, T, N, B = S5.my_frenet_frame(curve, t)
        d2 = curve.derivative(t, 2)
        return k, T, d2 / np.linalg.norm(d2, axis=1, keepdims=True), B

    def kappa_without_tangential_part(curve, t):      # |p''| / |p'|^2
        k, T, N, B = S5.my_frenet_frame(curve, t)
        d1, d2 = curve.derivative(t), curve.derivative(t, 2)
        return np.linalg.norm(d2, axis=1) / np.linalg.norm(d1, axis=1) ** 2, T, N, B

    def outward_normal(curve, t):                     # N = T x B: points away from the centre
        k, T, N, B = S5.my_frenet_frame(curve, t)
        return k, T, np.cross(T, B), B

    def binormal_not_normalized(curve, t):
        k, T, N, B = S5.my_frenet_frame(curve, t)
        return k, T, N, np.cross(curve.derivative(t), curve.derivative(t, 2))

    r = assert_caught(ch05.check_frenet_frame(n_from_acceleration), partial=True)
    assert "`N`" in r.message and "twisted cubic" in r.message          # the helix has unit... constant speed
    assert_caught(ch05.check_frenet_frame(kappa_without_tangential_part), partial=True)
    assert "`kappa`" in ch05.check_frenet_frame(kappa_without_tangential_part).message
    assert_caught(ch05.check_frenet_frame(outward_normal), partial=False)
    assert_caught(ch05.check_frenet_frame(binormal_not_normalized), partial=False)
    r = ch05.check_frenet_frame(lambda curve, t: S5.my_frenet_frame(curve, t)[:3])
    assert not r and "expected a tuple (kappa, T, N, B)" in r.message


def test_ch05_arc_length_parameters_wrong_answers():
    assert ch05.check_arc_length_parameters(S5.my_arc_length_parameters, hidden=True)

    def proportional(curve, s):                      # t = t0 + (s / L)(t1 - t0): right only at constant speed
        lo, hi = curve.domain
        return lo + np.asarray(s) / S5.my_arc_length(curve) * (hi - lo)

    def offset_from_start(curve, s):                 # returns t - t0 (forgets where the domain starts)
        return S5.my_arc_length_parameters(curve, s) - curve.domain[0]

    def coarse_table(curve, s):                      # trapezoidal table on 60 samples + linear interpolation
        t = np.linspace(*curve.domain, 60)
        sp = np.linalg.norm(curve.derivative(t), axis=1)
        S = np.concatenate([[0.0], np.cumsum(0.5 * (sp[1:] + sp[:-1]) * np.diff(t))])
        return np.interp(np.asarray(s) * S[-1] / S5.my_arc_length(curve), S, t)

    def from_the_end(curve, s):
        return S5.my_arc_length_parameters(curve, S5.my_arc_length(curve) - np.asarray(s))

    r = assert_caught(ch05.check_arc_length_parameters(proportional), partial=True)
    assert r.outcomes[0].passed and not r.outcomes[1].passed          # circle right, ellipse wrong
    r = assert_caught(ch05.check_arc_length_parameters(offset_from_start), partial=True)
    assert "parabola" in r.message
    assert_caught(ch05.check_arc_length_parameters(coarse_table), partial=True)
    assert_caught(ch05.check_arc_length_parameters(from_the_end))


def test_ch06_discrete_curvature_wrong_answers():
    assert ch06.check_discrete_curvature(S6.my_discrete_curvature, hidden=True)

    def unsigned(P, closed):                          # arccos: loses the sign of right turns
        return np.abs(S6.my_discrete_curvature(P, closed))

    def outgoing_edge_only(P, closed):                # divides by l_i instead of the dual length
        P = np.asarray(P, float)
        E = np.roll(P, -1, axis=0) - P if closed else np.diff(P, axis=0)
        ell = np.linalg.norm(E, axis=1)
        k = S6.my_discrete_curvature(P, closed) * 0.5 * ((np.roll(ell, 1) + ell) if closed else (ell[:-1] + ell[1:]))
        return k / (ell if closed else ell[1:])

    def forgot_half(P, closed):
        return 0.5 * S6.my_discrete_curvature(P, closed)

    def shifted_by_one(P, closed):                    # angle of vertex i stored at i + 1
        k = S6.my_discrete_curvature(P, closed)
        return np.roll(k, 1)

    r = assert_caught(ch06.check_discrete_curvature(unsigned), partial=True)
    assert "clockwise square" in r.message
    r = assert_caught(ch06.check_discrete_curvature(outgoing_edge_only), partial=True)
    assert r.outcomes[0].passed                       # equal edges: the square cannot tell
    assert_caught(ch06.check_discrete_curvature(forgot_half), partial=False)
    assert_caught(ch06.check_discrete_curvature(shifted_by_one), partial=True)
    r = ch06.check_discrete_curvature(lambda P, closed: S6.my_discrete_curvature(P, True))   # ignores `closed`
    assert not r and "open" in r.message and "shape" in r.message


def test_ch06_curve_shortening_flow_wrong_answers():
    assert ch06.check_curve_shortening_flow(S6.my_curve_shortening_flow, hidden=True)

    def uniform_laplacian(P, h, iterations):          # ignores the edge lengths
        X = np.array(P, float)
        for _ in range(iterations):
            X = X + h * (np.roll(X, 1, 0) + np.roll(X, -1, 0) - 2 * X)
        return X

    def no_dual_length(P, h, iterations):             # the length gradient, not divided by the dual length
        X = np.array(P, float)
        for _ in range(iterations):
            E = np.roll(X, -1, 0) - X
            T = E / np.linalg.norm(E, axis=1, keepdims=True)
            X = X + h * (T - np.roll(T, 1, 0))
        return X

    def growing(P, h, iterations):                    # sign flipped: the curve grows
        return 2 * np.asarray(P, float) - S6.my_curve_shortening_flow(P, h, 1) if iterations == 1 else \
            S6.my_curve_shortening_flow(P, -h, iterations)

    def lengths_frozen(P, h, iterations):             # dual lengths of the initial polygon reused
        X = np.array(P, float)
        ell0 = np.linalg.norm(np.roll(X, -1, 0) - X, axis=1)
        dual0 = 0.5 * (ell0 + np.roll(ell0, 1))
        for _ in range(iterations):
            E = np.roll(X, -1, 0) - X
            T = E / np.linalg.norm(E, axis=1, keepdims=True)
            X = X + h * (T - np.roll(T, 1, 0)) / dual0[:, None]
        return X

    assert_caught(ch06.check_curve_shortening_flow(uniform_laplacian), partial=False)
    assert_caught(ch06.check_curve_shortening_flow(no_dual_length), partial=False)
    assert_caught(ch06.check_curve_shortening_flow(growing), partial=False)
    r = assert_caught(ch06.check_curve_shortening_flow(lengths_frozen), partial=True)
    assert r.outcomes[0].passed and r.outcomes[1].passed and "10 steps" in r.message


def test_core_references_and_fails_are_reproducible():
    """A FAIL names the reproducing expression; the geomlab reference scores 0."""
    r = ch06.check_discrete_curvature(lambda P, closed: -S6.my_discrete_curvature(P, closed))
    assert "Inputs:" in r.message
    r = ch05.check_arc_length_parameters(lambda c, s: S5.my_arc_length_parameters(c, s) + 1e-3)
    assert 'ch05.cases("arc_length_parameters")[0]' in r.message
    r = ch05.check_frenet_frame(lambda c, t: (C.curvature(c, t), C.unit_tangent(c, t), C.unit_normal(c, t),
                                               np.cross(C.unit_tangent(c, t), C.unit_normal(c, t))))
    assert r.points == 0 and "geomlab.curves.unit_tangent" in r.forbidden_calls
    r = ch06.check_curve_shortening_flow(lambda P, h, k: D.curve_shortening_flow(P, step=h, iterations=k))
    assert r.points == 0 and r.forbidden_calls == ("geomlab.discrete_curves.curve_shortening_flow",
                                                   "geomlab.discrete_curves.curvature_normals")
