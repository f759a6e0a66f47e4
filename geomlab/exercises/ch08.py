r"""Exercise checkers for chapter 8, discrete differential geometry of surfaces (notebook 08).

Each ``check_…`` compares the student's function with :mod:`geomlab.ddg` on
several closed meshes and returns a :class:`~geomlab.exercises.CheckResult`
(``PASS`` / ``TODO`` / ``FAIL`` with the first counterexample); it never raises.

>>> from geomlab import ddg
>>> print(check_volume(ddg.volume))
PASS my_volume: 4 case(s) agree with the reference
"""
from __future__ import annotations

import numpy as np

from ._checker import Case, CheckResult, allclose, check_function

__all__ = ["check_angle_defect", "check_vertex_normals", "check_volume", "exercise_meshes"]


def exercise_meshes():
    """Small closed meshes ``[(label, V, F)]`` used by the checkers (deterministic)."""
    from ..surfaces import ellipsoid, sphere, tessellate, torus
    out = []
    V, F = tessellate(torus(2.0, 0.7), 16, 8)
    out.append(("torus 16 x 8", V, F))
    V, F = tessellate(sphere(1.3), 12, 6)
    out.append(("uv sphere r=1.3", V, F))
    V, F = tessellate(ellipsoid(1.5, 1.0, 0.6), 10, 7)
    rng = np.random.default_rng(80)
    out.append(("noisy ellipsoid, shifted", V + rng.normal(scale=0.02, size=V.shape) + [3.0, -1.0, 2.0], F))
    Vt = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    Ft = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    out.append(("tetrahedron", Vt, Ft))
    return out


def _cases():
    return [Case(label, (V, F)) for label, V, F in exercise_meshes()]


def check_angle_defect(student) -> CheckResult:
    r"""Check ``student(V, F) -> (n,)``: the angle defect :math:`2\pi - \sum_j \theta_j` at every vertex
    of a closed mesh (§8.5; the meshes have no boundary)."""
    from ..ddg import angle_defect
    return check_function(student, angle_defect, _cases(), name="my_angle_defect",
                          compare=allclose(atol=1e-8))


def check_vertex_normals(student, *, weighting: str = "area") -> CheckResult:
    r"""Check ``student(V, F) -> (n, 3)``: unit vertex normals, the normalized sum of the incident
    face normals weighted by face area (default) or by ``weighting`` = "angle" / "uniform" (§8.3)."""
    from ..ddg import vertex_normals
    if weighting not in ("area", "angle", "uniform"):
        return CheckResult("my_vertex_normals", False, 0, f"weighting {weighting!r} is not one of "
                           "'area', 'angle', 'uniform'")
    return check_function(student, lambda V, F: vertex_normals(V, F, weighting=weighting), _cases(),
                          name="my_vertex_normals", compare=allclose(atol=1e-8))


def check_volume(student) -> CheckResult:
    r"""Check ``student(V, F) -> float``: the enclosed volume
    :math:`\frac13\sum_f x_f\cdot n_f A_f` of a closed, outward-oriented mesh (§8.4)."""
    from ..ddg import volume
    return check_function(student, volume, _cases(), name="my_volume", compare=allclose(atol=1e-9))
