r"""Exercises of chapter 11 (mesh parametrization).

Warm-ups: count flipped UV triangles, the singular values of one triangle's
map, per-triangle conformal distortion, Tutte's uniform map with given
boundary positions.  Core: the harmonic (Tutte embedding with cotangent
weights) map of a disk with its boundary loop on the unit circle by arc length
(§11.3–11.4, Eck et al. 1995), and the least-squares conformal map with two
pinned vertices (§11.5, Lévy et al. 2002).  Both answers are unique: the
boundary positions, resp. the two pins, are part of the input.

Examples
--------
>>> from geomlab.exercises import ch11
>>> def my_count_flips(F, UV):
...     raise NotImplementedError
>>> print(ch11.check_count_flips(my_count_flips))
TODO count_flips: not implemented yet (the stub raises NotImplementedError)
>>> r = ch11.check_count_flips(lambda F, UV: int(P.flipped(F, UV).sum()))
>>> r.passed, r.points
(True, 1.0)
"""
from __future__ import annotations

import numpy as np

from .. import data, meshgen
from .. import parametrization as P
from ._checker import Case, Exercise, allclose, case_lookup, exact

__all__ = ["check_count_flips", "check_triangle_singular_values", "check_conformal_distortion",
           "check_uniform_tutte", "check_tutte_embedding", "check_lscm", "cases", "EXERCISES"]


def _meshes(hidden=False):
    """(label, V, F): disks — curved, flat, planar with obtuse triangles; hidden: other shapes and seeds."""
    Vh, Fh = meshgen.hemisphere(12, 4)
    Vd, Fd = meshgen.disk(3, 10)
    Vo, Fo = P.obtuse_disk(40, stretch=20.0, seed=1)
    Vb, Fb = data.load("hemisphere")
    out = [("small hemisphere", Vh, Fh), ("flat disk", Vd, Fd), ("obtuse planar mesh", Vo, Fo),
           ("squashed hemisphere", Vb * [1.0, 0.6, 1.4], Fb)]
    if hidden:
        rng = np.random.default_rng(1111)
        Vn, Fn = meshgen.hemisphere(16, 5)
        Vn = Vn * (1 + 0.05 * rng.standard_normal((len(Vn), 1)))
        Vw, Fw = meshgen.disk(4, 14)
        Vw = Vw.copy()
        inner = np.hypot(Vw[:, 0], Vw[:, 1]) < 1 - 1e-9
        Vw[inner, :2] += 0.02 * rng.standard_normal((int(inner.sum()), 2))
        Vw[:, 2] = 0.3 * np.sin(2 * Vw[:, 0]) * np.cos(3 * Vw[:, 1])
        Vo2, Fo2 = P.obtuse_disk(50, stretch=25.0, seed=3)
        out += [("noisy hemisphere", Vn, Fn), ("wavy jittered disk", Vw, Fw), ("other obtuse planar mesh", Vo2, Fo2)]
    return out


# ----------------------------------------------------------------------------- warm-ups

def _flip_cases(hidden):
    out = []
    for label, V, F in _meshes()[:3]:
        for w in ("uniform", "cotan"):
            out.append(Case(f"{label}, Tutte {w} weights", (F, P.tutte(V, F, weights=w))))
        out.append(Case(f"{label}, mirrored", (F, P.tutte(V, F) * [1, -1])))
    if hidden:
        rng = np.random.default_rng(1112)
        for label, V, F in _meshes(True)[4:]:
            UV = P.tutte(V, F, weights="cotan")
            out.append(Case(f"{label}, harmonic", (F, UV)))
            UV = UV.copy()
            k = rng.choice(len(UV), size=max(3, len(UV) // 10), replace=False)
            UV[k] = UV[rng.permutation(k)]
            out.append(Case(f"{label}, some vertices swapped", (F, UV)))
    return out


COUNT_FLIPS = Exercise(
    chapter=11, name="count_flips", kind="warm-up", points=1,
    summary=r"``my_count_flips(F, UV) -> int``: the number of triangles whose UV signed area "
            r":math:`\tfrac12\det(u_1-u_0,\, u_2-u_0)` is :math:`\le 0` (§11.1).",
    reference=lambda F, UV: int(P.flipped(F, UV).sum()), make_cases=_flip_cases, compare=exact())


def _ref_triangle_sv(p, uv):
    return P.singular_values(p, np.array([[0, 1, 2]]), uv)[0]


def _sv_cases(hidden):
    rng = np.random.default_rng(11)
    out = [Case("right triangle, uv = 2 * xy", (np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]]),
                                                np.array([[0., 0], [2, 0], [0, 2]])))]
    for k in range(5):
        out.append(Case(f"random triangle {k}", (rng.normal(size=(3, 3)), rng.normal(size=(3, 2)))))
    out.append(Case("flipped image", (rng.normal(size=(3, 3)), np.array([[0., 0], [0, 1], [1, 0]]))))
    if hidden:
        rng = np.random.default_rng(1113)
        for k in range(3):
            out.append(Case(f"large random triangle {k}", (10 * rng.normal(size=(3, 3)), 5 * rng.normal(size=(3, 2)))))
        out.append(Case("uv collapsed to a segment", (rng.normal(size=(3, 3)), np.array([[0., 0], [1, 1], [2, 2]]))))
    return out


TRIANGLE_SINGULAR_VALUES = Exercise(
    chapter=11, name="triangle_singular_values", kind="warm-up", points=1, stub="my_singular_values",
    summary=r"``my_singular_values(p, uv) -> (2,)``: :math:`\sigma_1 \ge \sigma_2` of the affine map from the 3D "
            r"triangle ``p`` (3, 3) to its image ``uv`` (3, 2) (§11.2.2).",
    reference=_ref_triangle_sv, make_cases=_sv_cases, compare=allclose(atol=1e-9, rtol=1e-7))


def _distortion_cases(hidden):
    out = []
    for label, V, F in _meshes(hidden):
        out.append(Case(f"{label}, Tutte", (V, F, P.tutte(V, F))))
        out.append(Case(f"{label}, LSCM", (V, F, P.lscm(V, F))))
    return out


CONFORMAL_DISTORTION = Exercise(
    chapter=11, name="conformal_distortion", kind="warm-up", points=1,
    summary=r"``my_conformal_distortion(V, F, UV) -> (m,)``: :math:`\sigma_1/\sigma_2` of every triangle (§11.2).",
    reference=lambda V, F, UV: P.distortion(V, F, UV, kind="conformal"), make_cases=_distortion_cases,
    compare=allclose(atol=1e-8, rtol=1e-7))


def _tutte_cases(hidden):
    out = []
    for label, V, F in _meshes(hidden):
        loop = P.boundary_loop(F)
        for shape in ("circle", "square"):
            out.append(Case(f"{label}, {shape}", (V, F, loop, P.map_boundary(V, loop, shape=shape))))
    return out


UNIFORM_TUTTE = Exercise(
    chapter=11, name="uniform_tutte", kind="warm-up", points=2, stub="my_tutte",
    summary=r"``my_tutte(V, F, loop, loop_uv) -> UV`` (n, 2): Tutte's uniform barycentric map (§11.3): "
            r"``UV[loop] = loop_uv`` and every interior vertex at the average of its neighbours.",
    reference=lambda V, F, loop, B: P.tutte(V, F, boundary=B, weights="uniform"), make_cases=_tutte_cases,
    compare=allclose(atol=1e-8, rtol=1e-6))


# ----------------------------------------------------------------------------- core

def _embedding_cases(hidden):
    out = [Case(label, (V, F, P.boundary_loop(F))) for label, V, F in _meshes()]
    if hidden:
        for k, (label, V, F) in enumerate(_meshes(True)):
            loop = P.boundary_loop(F)
            shift = (3 * k + 2) % len(loop)
            out.append(Case(f"{label}, the loop starting at its vertex {shift}", (V, F, np.roll(loop, -shift))))
    return out


def _ref_tutte_embedding(V, F, loop):
    loop = np.asarray(loop)
    B = np.zeros((len(V), 2))
    B[loop] = P.map_boundary(V, loop, shape="circle", spacing="chord")
    return P.harmonic(V, F, boundary=B[P.boundary_loop(F)])


TUTTE_EMBEDDING = Exercise(
    chapter=11, name="tutte_embedding", kind="core", points=4,
    summary=r"``my_tutte_embedding(V, F, loop) -> UV`` (n, 2): the Tutte embedding with cotangent weights "
            r"(the discrete harmonic map, §11.3–11.4) of a disk.  The boundary ``loop`` (b,) (vertices in order, "
            r"surface on the left) goes to the unit circle by arc length: with "
            r":math:`t_k = \sum_{l<k}\|x_{loop[l+1]} - x_{loop[l]}\| / L` (L the whole loop's length, closing "
            r"edge included), :math:`UV[loop[k]] = (\cos 2\pi t_k, \sin 2\pi t_k)`, so ``loop[0]`` is at (1, 0) "
            r"and the loop runs counter-clockwise.  Interior vertices solve "
            r":math:`\sum_j w_{ij}(u_j - u_i) = 0` with :math:`w_{ij} = \tfrac12(\cot\alpha_{ij}+\cot\beta_{ij})`: "
            r":math:`(L_w)_{II}\,u_I = -(L_w)_{IB}\,u_B`.  Compared to 1e-8 + 1e-6 |uv|.",
    reference=_ref_tutte_embedding, make_cases=_embedding_cases, compare=allclose(atol=1e-8, rtol=1e-6),
    reimplements=("geomlab.parametrization.tutte", "geomlab.parametrization.harmonic",
                  "geomlab.parametrization.map_boundary"))


def _far_pair(V, loop):
    """Two boundary vertices far apart: the farthest from loop[0], then the farthest from that one."""
    X = V[loop]
    a = int(np.argmax(np.linalg.norm(X - X[0], axis=1)))
    b = int(np.argmax(np.linalg.norm(X - X[a], axis=1)))
    return np.array([loop[a], loop[b]])


def _lscm_cases(hidden):
    out = []
    for label, V, F in _meshes():
        p = _far_pair(V, P.boundary_loop(F))
        out.append(Case(f"{label}, pins {p.tolist()} at (0, 0) and (d, 0)",
                        (V, F, p, np.array([[0.0, 0.0], [np.linalg.norm(V[p[1]] - V[p[0]]), 0.0]]))))
    if hidden:
        meshes = _meshes(True)
        for label, V, F in meshes[4:]:
            loop = P.boundary_loop(F)
            p = np.array([loop[1], loop[len(loop) // 3]])
            out.append(Case(f"{label}, pins {p.tolist()} at (0.5, -1) and (0.5, 2)",
                            (V, F, p, np.array([[0.5, -1.0], [0.5, 2.0]]))))
        label, V, F = meshes[5]
        p = np.array([0, len(V) // 2])
        out.append(Case(f"{label}, two interior pins at their xy", (V, F, p, V[p, :2].copy())))
        label, V, F = meshes[2]
        p = _far_pair(V, P.boundary_loop(F))
        out.append(Case(f"{label}, pins at their xy (reproduces the plane)", (V, F, p, V[p, :2].copy())))
    return out


LSCM = Exercise(
    chapter=11, name="lscm", kind="core", points=4,
    summary=r"``my_lscm(V, F, pinned, pinned_uv) -> UV`` (n, 2): the least-squares conformal map (§11.5, "
            r"Lévy et al. 2002) of a disk with the two vertices ``pinned`` (2,) at ``pinned_uv`` (2, 2).  It "
            r"minimizes :math:`\sum_t A_t\,\|n_t \times \nabla u - \nabla v\|^2` (the Cauchy–Riemann residual per "
            r"triangle, :math:`n_t` the outward unit normal), which equals :math:`2(E_D - \mathcal A)` with the "
            r"Dirichlet energy :math:`E_D = -\tfrac12(u^T L_w u + v^T L_w v)` and the signed UV area "
            r":math:`\mathcal A = \tfrac12\sum_{(i\to j)\in\partial S}(u_i v_j - u_j v_i)`; the minimizer over the "
            r"free values is unique.  Compared to 1e-8 + 1e-6 |uv|.",
    reference=lambda V, F, p, puv: P.lscm(V, F, pinned=p, pinned_uv=puv), make_cases=_lscm_cases,
    compare=allclose(atol=1e-8, rtol=1e-6),
    reimplements=("geomlab.parametrization.lscm", "geomlab.parametrization.conformal_energy_matrix",
                  "geomlab.parametrization.conformal_energy_hermitian",
                  "geomlab.parametrization.spectral_conformal"))

EXERCISES = (COUNT_FLIPS, TRIANGLE_SINGULAR_VALUES, CONFORMAL_DISTORTION, UNIFORM_TUTTE, TUTTE_EMBEDDING, LSCM)
cases = case_lookup(EXERCISES)
check_count_flips = COUNT_FLIPS.checker()
check_triangle_singular_values = TRIANGLE_SINGULAR_VALUES.checker()
check_conformal_distortion = CONFORMAL_DISTORTION.checker()
check_uniform_tutte = UNIFORM_TUTTE.checker()
check_tutte_embedding = TUTTE_EMBEDDING.checker()
check_lscm = LSCM.checker()
