"""The chapter 5/6 checkers accept the reference and reject wrong answers."""
import numpy as np
import pytest

from geomlab import curves as C
from geomlab import discrete_curves as D
from geomlab.exercises import ch05, ch06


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
