"""Exercise checkers for chapter 4 (surface reconstruction)."""
from __future__ import annotations

import numpy as np

from ..reconstruction import TangentPlaneSDF
from ._checker import Case, check_function

__all__ = ["check_case_index", "check_edge_crossing", "check_tangent_plane_sdf"]


def _ref_case(values, level):
    return int(sum(1 << c for c in range(4) if values[c] < level))


def check_case_index(student):
    """``student(values, level) -> int``: marching-squares case of a cell whose corner values
    ``values[0..3]`` are given counter-clockwise from (0, 0); bit c set when corner c is inside (< level)."""
    rng = np.random.default_rng(4)
    cases = [Case(f"case {c}", (np.where([(c >> k) & 1 for k in range(4)], -1.0, 1.0), 0.0)) for c in range(16)]
    cases += [Case("random values, level 0.3", (rng.normal(size=4), 0.3)),
              Case("a corner exactly on the level counts as outside", (np.array([0.0, -1, 1, 1]), 0.0))]
    return check_function(student, _ref_case, cases, name="marching-squares case index",
                          compare=lambda g, e: None if g == e else f"is {g!r}, expected {e}")


def _ref_crossing(pa, pb, fa, fb, level):
    t = (level - fa) / (fb - fa)
    return pa + t * (pb - pa)


def check_edge_crossing(student):
    """``student(pa, pb, fa, fb, level) -> point``: where the linear interpolant along the edge
    from ``pa`` (value ``fa``) to ``pb`` (value ``fb``) crosses ``level``."""
    rng = np.random.default_rng(5)
    cases = []
    for k in range(5):
        pa, pb = rng.normal(size=(2, 3))
        fa, fb = -rng.random() - 0.01, rng.random() + 0.01
        cases.append(Case(f"random edge {k}", (pa, pb, fa, fb, 0.0)))
    cases.append(Case("level between positive values", (np.zeros(2), np.ones(2), 1.0, 3.0, 2.5)))
    cases.append(Case("decreasing values", (np.zeros(2), np.array([2.0, 0]), 1.0, -1.0, 0.0)))
    return check_function(student, _ref_crossing, cases, name="edge crossing")


def check_tangent_plane_sdf(student):
    """``student(P, N, X) -> (k,)``: signed distance of each row of X to the tangent plane of its
    closest sample (points P, oriented normals N)."""
    rng = np.random.default_rng(6)
    S = rng.normal(size=(200, 3)); S /= np.linalg.norm(S, axis=1, keepdims=True)
    X = rng.normal(size=(50, 3)) * 1.2
    plane = np.c_[rng.random((60, 2)), np.zeros(60)]
    cases = [Case("unit sphere samples", (S, S, X)),
             Case("plane z = 0", (plane, np.tile([0, 0, 1.0], (60, 1)), X))]
    return check_function(student, lambda P, N, X: TangentPlaneSDF(P, N)(X), cases, name="tangent-plane SDF")
