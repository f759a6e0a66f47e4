r"""Exercises of chapter 8, discrete differential geometry of surfaces (notebook 08).

Warm-ups: the angle defect (§8.5), area-weighted vertex normals (§8.3), the enclosed volume by
the divergence theorem (§8.4).
Core: Meyer et al.'s mixed Voronoi vertex areas with the obtuse-triangle rule (§8.2), and the
discrete mean-curvature normal :math:`H\mathbf n = -\tfrac12 M^{-1}L_w\mathbf x` (§8.5, §9.8).

Examples
--------
>>> from geomlab import ddg
>>> r = check_volume(ddg.volume)
>>> r.passed, r.points
(True, 1.0)
>>> cases("mixed_voronoi_areas")[0].label
'one obtuse triangle'
"""
from __future__ import annotations

import dataclasses

import numpy as np

from .. import ddg, meshgen
from ..laplacian import mean_curvature_normal
from ..surfaces import ellipsoid, sphere, tessellate, torus
from ._checker import Case, CheckResult, Exercise, allclose, case_lookup

__all__ = ["check_angle_defect", "check_vertex_normals", "check_volume", "check_mixed_voronoi_areas",
           "check_mean_curvature_normal", "exercise_meshes", "cases", "EXERCISES"]


def exercise_meshes(hidden: bool = False):
    """Small closed meshes ``[(label, V, F)]`` used by the checkers (deterministic); hidden: more of them."""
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
    if hidden:
        rng = np.random.default_rng(808)
        Vi, Fi = meshgen.icosphere(2, radius=0.7)
        out.append(("icosphere(2), radial noise, far away",
                    Vi * (1 + 0.1 * rng.standard_normal((len(Vi), 1))) + [-20.0, 5.0, 11.0], Fi))
        Vb, Fb = meshgen.bumpy_sphere(2)
        out.append(("bumpy sphere", Vb, Fb))
        Vm, Fm = meshgen.torus(1.0, 0.35, n_major=12, n_minor=6)
        out.append(("meshgen torus 12 x 6, jittered", Vm + rng.normal(scale=0.03, size=Vm.shape), Fm))
    return out


def _closed_cases(hidden):
    return [Case(label, (V, F)) for label, V, F in exercise_meshes(hidden)]


# ----------------------------------------------------------------------------- warm-ups

ANGLE_DEFECT = Exercise(
    chapter=8, name="angle_defect", kind="warm-up", points=2,
    summary=r"``my_angle_defect(V, F) -> d`` (n,): the angle defect :math:`2\pi - \sum_j \theta_j` at every "
            r"vertex of a closed mesh (§8.5), :math:`\theta_j` the corner angles of the faces around the vertex.",
    reference=ddg.angle_defect, make_cases=_closed_cases, compare=allclose(atol=1e-8))

VERTEX_NORMALS = Exercise(
    chapter=8, name="vertex_normals", kind="warm-up", points=1,
    summary=r"``my_vertex_normals(V, F) -> N`` (n, 3): unit vertex normals, the normalized sum of the incident "
            r"face normals weighted by face area (§8.3): sum the unnormalized :math:`(v_1-v_0)\times(v_2-v_0)` "
            r"onto the three vertices of each face, then normalize.",
    reference=lambda V, F: ddg.vertex_normals(V, F, weighting="area"), make_cases=_closed_cases,
    compare=allclose(atol=1e-8))

VOLUME = Exercise(
    chapter=8, name="volume", kind="warm-up", points=1,
    summary=r"``my_volume(V, F) -> float``: the volume :math:`\frac13\sum_f x_f\cdot n_f A_f` enclosed by a "
            r"closed, outward-oriented mesh (§8.4); the origin need not be inside.",
    reference=ddg.volume, make_cases=_closed_cases, compare=allclose(atol=1e-9))


def check_vertex_normals(student, *, weighting: str = "area", hidden: bool = False) -> CheckResult:
    r"""Warm-up (1 point): check ``my_vertex_normals``.

    ``student(V, F) -> (n, 3)``: unit vertex normals, the normalized sum of the incident face
    normals weighted by face area (default) or by ``weighting`` = "angle" / "uniform" (§8.3).
    Returns a :class:`~geomlab.exercises.CheckResult`; ``hidden=True`` adds the graded cases.
    """
    if weighting not in ("area", "angle", "uniform"):
        return CheckResult("vertex_normals", False, 0, f"weighting {weighting!r} is not one of "
                           "'area', 'angle', 'uniform'", chapter=8)
    ex = VERTEX_NORMALS if weighting == "area" else dataclasses.replace(
        VERTEX_NORMALS, reference=lambda V, F: ddg.vertex_normals(V, F, weighting=weighting))
    return ex.check(student, hidden=hidden)


# ----------------------------------------------------------------------------- core meshes

def _jittered_disk(seed, n_rings=3, n_sectors=10, scale=0.08):
    V, F = meshgen.disk(n_rings, n_sectors)
    rng = np.random.default_rng(seed)
    V = V + scale * np.c_[rng.standard_normal((len(V), 2)), np.zeros(len(V))]
    return V, F


def _terrain(seed, n=30):
    """A height field over random points: a Delaunay triangulation with many obtuse triangles."""
    from scipy.spatial import Delaunay
    rng = np.random.default_rng(seed)
    P = rng.uniform(-1, 1, (n, 2))
    F = Delaunay(P).simplices.astype(np.int64)
    V = np.c_[P, 0.3 * np.sin(2 * P[:, 0]) * np.cos(3 * P[:, 1])]
    return V, F


def _area_meshes(hidden):
    out = [("one obtuse triangle", np.array([[0.0, 0, 0], [4, 0, 0], [1, 0.5, 0]]), np.array([[0, 1, 2]])),
           ("two triangles, one acute and one obtuse",
            np.array([[0.0, 0, 0], [2, 0, 0], [1, 1.5, 0], [1, -0.4, 0.1]]), np.array([[0, 1, 2], [0, 3, 1]]))]
    out.append(("jittered disk (obtuse triangles, boundary)", *_jittered_disk(8)))
    Vi, Fi = meshgen.icosphere(2)
    rng = np.random.default_rng(88)
    out.append(("icosphere(2), radial noise", Vi * (1 + 0.1 * rng.standard_normal((len(Vi), 1))), Fi))
    out.append(("uv sphere r=1.3 (thin triangles at the poles)", *tessellate(sphere(1.3), 12, 6)))
    if hidden:
        Vt, Ft = tessellate(torus(2.0, 0.7), 16, 8)
        out += [("right triangle, integer coordinates", np.array([[0.0, 0, 0], [3, 0, 0], [0, 2, 0]]),
                 np.array([[0, 1, 2]])),
                ("needle: an angle close to 180°", np.array([[0.0, 0, 0], [1, 0, 0], [0.5, 1e-3, 0]]),
                 np.array([[0, 1, 2]])),
                ("terrain over random points (Delaunay)", *_terrain(888)),
                ("jittered disk, other seed", *_jittered_disk(8008, 4, 12, 0.06)),
                ("torus plus an unused vertex", np.vstack([Vt, [[5.0, 5.0, 5.0]]]), Ft),
                ("hemisphere (boundary)", *meshgen.hemisphere(12, 4))]
    return out


# ----------------------------------------------------------------------------- core: mixed areas

def _mixed_cases(hidden):
    return [Case(label, (V, F)) for label, V, F in _area_meshes(hidden)]


MIXED_VORONOI_AREAS = Exercise(
    chapter=8, name="mixed_voronoi_areas", kind="core", points=4,
    summary=r"``my_mixed_voronoi_areas(V, F) -> A`` (n,): Meyer et al.'s mixed Voronoi area of every vertex "
            r"(§8.2), summed over its faces. In a face with no obtuse angle, corner i gets its Voronoi part "
            r":math:`\tfrac18(\|v_i-v_j\|^2\cot\gamma_k + \|v_i-v_k\|^2\cot\gamma_j)` (:math:`\gamma_j, \gamma_k` "
            r"the angles at the two other corners j, k); in an obtuse face (one angle > 90°) the obtuse corner gets "
            r"half the face area and the two other corners a quarter each. A vertex in no face gets 0. "
            r"The areas sum to the surface area. Tolerance atol 1e-10 + rtol 1e-8.",
    reference=lambda V, F: ddg.vertex_areas(V, F, kind="mixed"), make_cases=_mixed_cases,
    compare=allclose(atol=1e-10, rtol=1e-8),
    reimplements=("geomlab.ddg.vertex_areas", "geomlab.laplacian.mass_matrix", "geomlab.laplacian.laplacian_and_mass",
                  "geomlab.laplacian.laplace_beltrami", "geomlab.intrinsic.intrinsic_delaunay_laplacian"))


# ----------------------------------------------------------------------------- core: mean-curvature normal

def _hn_cases(hidden):
    out = [Case(label, (V, F)) for label, V, F in exercise_meshes(False)]
    Vs, Fs = meshgen.icosphere(2, radius=2.0)
    out.insert(0, Case("icosphere(2), radius 2 (|Hn| ≈ 1/2)", (Vs, Fs)))
    if hidden:
        out += [Case(label, (V, F)) for label, V, F in exercise_meshes(True)[4:]]
        Vt, Ft = tessellate(torus(2.0, 0.7), 16, 8)
        out.append(Case("torus plus an unused vertex (Hn = 0 there)", (np.vstack([Vt, [[5.0, 5.0, 5.0]]]), Ft)))
    return out


MEAN_CURVATURE_NORMAL = Exercise(
    chapter=8, name="mean_curvature_normal", kind="core", points=4,
    summary=r"``my_mean_curvature_normal(V, F) -> Hn`` (n, 3): the discrete mean-curvature normal of a closed "
            r"mesh (§8.5, §9.8; Meyer et al. 2002), "
            r":math:`(H\mathbf n)_i = \frac{1}{4A_i}\sum_{j\in N(i)}(\cot\alpha_{ij}+\cot\beta_{ij})(x_i - x_j)` "
            r"with :math:`\alpha_{ij}, \beta_{ij}` the angles opposite edge ij and :math:`A_i` the mixed Voronoi "
            r"area; that is :math:`-\tfrac12 M^{-1}L_w\mathbf x` (cotangent Laplacian of the positions over the "
            r"area). It points outwards on a sphere, with length 1/r. 0 for a vertex in no face. "
            r"Tolerance atol 1e-8 + rtol 1e-6.",
    reference=mean_curvature_normal, make_cases=_hn_cases, compare=allclose(atol=1e-8, rtol=1e-6),
    reimplements=("geomlab.laplacian.mean_curvature_normal", "geomlab.laplacian.laplace_beltrami",
                  "geomlab.laplacian.cotan_laplacian", "geomlab.laplacian.laplacian_and_mass",
                  "geomlab.laplacian.mass_matrix", "geomlab.intrinsic.intrinsic_delaunay_laplacian",
                  "geomlab.ddg.vertex_areas", "geomlab.ddg.cotangents", "geomlab.ddg.mean_curvature"))

EXERCISES = (ANGLE_DEFECT, VERTEX_NORMALS, VOLUME, MIXED_VORONOI_AREAS, MEAN_CURVATURE_NORMAL)
cases = case_lookup(EXERCISES)
check_angle_defect = ANGLE_DEFECT.checker()
check_volume = VOLUME.checker()
check_mixed_voronoi_areas = MIXED_VORONOI_AREAS.checker()
check_mean_curvature_normal = MEAN_CURVATURE_NORMAL.checker()
