"""Exercise checkers for chapter 11 (mesh parametrization).

Each ``check_…`` runs the student's function on a few meshes and compares it with
:mod:`geomlab.parametrization`; it returns a :class:`~geomlab.exercises.CheckResult`
that prints ``PASS``, ``TODO`` (the stub still raises ``NotImplementedError``) or
``FAIL`` with the first counterexample, and never raises.

>>> from geomlab.exercises import ch11
>>> def my_count_flips(F, UV):
...     raise NotImplementedError
>>> print(ch11.check_count_flips(my_count_flips))
TODO my_count_flips: not implemented yet (the stub raises NotImplementedError)
"""
from __future__ import annotations

import numpy as np

from .. import data, meshgen
from .. import parametrization as P
from ._checker import Case, CheckResult, allclose, check_function

__all__ = ["check_count_flips", "check_triangle_singular_values", "check_conformal_distortion",
           "check_uniform_tutte"]


def _meshes():
    Vh, Fh = meshgen.hemisphere(12, 4)
    Vd, Fd = meshgen.disk(3, 10)
    Vo, Fo = P.obtuse_disk(40, stretch=20.0, seed=1)
    Vb, Fb = data.load("hemisphere")
    Vb = Vb * [1.0, 0.6, 1.4]
    return [("small hemisphere", Vh, Fh), ("flat disk", Vd, Fd), ("obtuse planar mesh", Vo, Fo),
            ("squashed hemisphere", Vb, Fb)]


def _name(student, default):
    return getattr(student, "__name__", default)


def check_count_flips(student) -> CheckResult:
    """Check ``my_count_flips(F, UV) -> int``: number of UV triangles with signed area <= 0 (§11.1).

    Examples
    --------
    >>> bool(check_count_flips(lambda F, UV: int(P.flipped(F, UV).sum())))
    True
    """
    cases = []
    for label, V, F in _meshes()[:3]:
        for w in ("uniform", "cotan"):
            cases.append(Case(f"{label}, Tutte {w} weights", (F, P.tutte(V, F, weights=w))))
        cases.append(Case(f"{label}, mirrored", (F, P.tutte(V, F) * [1, -1])))
    return check_function(student, lambda F, UV: int(P.flipped(F, UV).sum()), cases,
                          name=_name(student, "my_count_flips"), compare=allclose(atol=0, rtol=0))


def _ref_triangle_sv(p, uv):
    return P.singular_values(p, np.array([[0, 1, 2]]), uv)[0]


def check_triangle_singular_values(student) -> CheckResult:
    """Check ``my_singular_values(p, uv) -> (2,)``: σ1 >= σ2 of the map from one 3D triangle to the plane (§11.2.2).

    ``p`` is (3, 3) (the triangle's corners in 3D), ``uv`` (3, 2) their images.

    Examples
    --------
    >>> def ref(p, uv):
    ...     return P.singular_values(p, np.array([[0, 1, 2]]), uv)[0]
    >>> bool(check_triangle_singular_values(ref))
    True
    """
    rng = np.random.default_rng(11)
    cases = [Case("right triangle, uv = 2 * xy", (np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]),
                                                  np.array([[0., 0], [2, 0], [0, 2]])))]
    for k in range(5):
        p = rng.normal(size=(3, 3))
        uv = rng.normal(size=(3, 2))
        cases.append(Case(f"random triangle {k}", (p, uv)))
    p = rng.normal(size=(3, 3))
    cases.append(Case("flipped image", (p, np.array([[0., 0], [0, 1], [1, 0]]))))
    return check_function(student, _ref_triangle_sv, cases, name=_name(student, "my_singular_values"),
                          compare=allclose(atol=1e-9, rtol=1e-7))


def check_conformal_distortion(student) -> CheckResult:
    """Check ``my_conformal_distortion(V, F, UV) -> (m,)``: σ1/σ2 per triangle (§11.2).

    Examples
    --------
    >>> bool(check_conformal_distortion(lambda V, F, UV: P.distortion(V, F, UV, kind="conformal")))
    True
    """
    cases = []
    for label, V, F in _meshes():
        cases.append(Case(f"{label}, Tutte", (V, F, P.tutte(V, F))))
        cases.append(Case(f"{label}, LSCM", (V, F, P.lscm(V, F))))
    return check_function(student, lambda V, F, UV: P.distortion(V, F, UV, kind="conformal"), cases,
                          name=_name(student, "my_conformal_distortion"), compare=allclose(atol=1e-8, rtol=1e-7))


def check_uniform_tutte(student) -> CheckResult:
    """Check ``my_tutte(V, F, loop, loop_uv) -> (n, 2)``: Tutte's uniform barycentric map (§11.3).

    ``loop`` (b,) are the boundary vertices in order, ``loop_uv`` (b, 2) their
    fixed positions; every interior vertex must be the average of its neighbours.

    Examples
    --------
    >>> bool(check_uniform_tutte(lambda V, F, loop, B: P.tutte(V, F, boundary=B)))
    True
    """
    cases = []
    for label, V, F in _meshes():
        loop = P.boundary_loop(F)
        for shape in ("circle", "square"):
            cases.append(Case(f"{label}, {shape}", (V, F, loop, P.map_boundary(V, loop, shape=shape))))
    return check_function(student, lambda V, F, loop, B: P.tutte(V, F, boundary=B, weights="uniform"), cases,
                          name=_name(student, "my_tutte"), compare=allclose(atol=1e-8, rtol=1e-6))
