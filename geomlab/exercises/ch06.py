"""Exercise checkers for chapter 6 (discrete curves)."""
from __future__ import annotations

import numpy as np

from .. import curves as C
from .. import discrete_curves as D
from ._checker import Case, check_function

__all__ = ["check_polyline_length", "check_turning_angles", "check_laplacian_step"]


def _polygons():
    rng = np.random.default_rng(6)
    t = np.linspace(0, 2 * np.pi, 9, endpoint=False)
    star = np.c_[np.cos(t), np.sin(t)] * np.where(np.arange(9) % 2, 0.4, 1.0)[:, None]
    return [("square", np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)),
            ("clockwise square", np.array([[0, 1], [1, 1], [1, 0], [0, 0]], float)),
            ("star", star),
            ("inscribed limaçon", D.inscribed_polygon(C.limacon(1, 2), 40)),
            ("random polygon", rng.normal(size=(12, 2)))]


def check_polyline_length(student):
    """``student(P, closed) -> float``: length of an open or closed polyline."""
    cases = [Case(f"{name}, closed={c}", (P, c)) for name, P in _polygons() for c in (False, True)]
    return check_function(student, lambda P, closed: D.polyline_length(P, closed=closed), cases,
                          name="polyline length")


def check_turning_angles(student):
    """``student(P) -> alpha``: signed turning angle at every vertex of a closed polygon, (n,)."""
    cases = [Case(name, (P,)) for name, P in _polygons()]
    return check_function(student, lambda P: D.turning_angles(P, closed=True), cases, name="turning angles")


def check_laplacian_step(student):
    """``student(P, lam) -> P_new``: one step p + lam L p of the closed-curve flow of §10.3.1."""
    cases = [Case(f"{name}, λ={lam}", (P, lam)) for name, P in _polygons() for lam in (0.25, 0.9)]
    return check_function(student, lambda P, lam: D.laplacian_flow(P, step=lam, iterations=1), cases,
                          name="Laplacian step")
