"""Exercises of chapter 9 (functions on surfaces, the Laplace–Beltrami operator).

Warm-ups: the uniform Laplacian, one cotangent weight, one hat gradient.
Core: assemble the cotangent Laplacian ``L_w`` and the lumped mass matrix
``M`` as sparse matrices, from ``V`` and ``F`` alone.

Examples
--------
>>> from geomlab.laplacian import uniform_laplacian
>>> r = check_uniform_laplacian(lambda F, n: uniform_laplacian(F, n_vertices=n, normalized=True))
>>> r.passed, r.cases_passed == r.n_cases
(True, True)
>>> import numpy as np
>>> cases("cotan_laplacian")[0].label
'icosphere(1), radial noise'
"""
from __future__ import annotations

import functools

import numpy as np
import scipy.sparse as sp

from .. import meshgen
from ..functions import hat_gradients
from ..laplacian import cotan_laplacian, mass_matrix, uniform_laplacian
from ._checker import Case, Exercise, allclose, case_lookup, sparse_allclose

__all__ = ["check_uniform_laplacian", "check_cotan_weight", "check_hat_gradient",
           "check_cotan_laplacian", "check_mass_matrix", "cases", "EXERCISES"]


def _dense(student):
    """Call ``student`` and turn a sparse result into a dense array (keeps its name)."""
    @functools.wraps(student)
    def call(*args, **kwargs):
        out = student(*args, **kwargs)
        return out.toarray() if sp.issparse(out) else out
    return call


def _meshes(hidden: bool = False):
    """(label, V, F): a noisy sphere, a torus, a disk with boundary; hidden: other seeds and shapes."""
    rng = np.random.default_rng(9)
    Vs, Fs = meshgen.icosphere(1)
    Vt, Ft = meshgen.torus(n_major=8, n_minor=5)
    Vd, Fd = meshgen.disk(2, 8)
    out = [("icosphere(1), radial noise", Vs * (1 + 0.1 * rng.standard_normal((len(Vs), 1))), Fs),
           ("small torus", Vt, Ft), ("disk with boundary", Vd, Fd)]
    if hidden:
        rng = np.random.default_rng(909)
        Vh, Fh = meshgen.icosphere(2)
        Vg, Fg = meshgen.disk(3, 10)
        Vg = Vg + 0.08 * rng.standard_normal(Vg.shape)           # many obtuse triangles
        Vu = np.vstack([Vt, [[5.0, 5.0, 5.0]]])                 # an unused vertex at the end
        out += [("icosphere(2), other noise", Vh * (1 + 0.15 * rng.standard_normal((len(Vh), 1))), Fh),
                ("jittered disk (obtuse triangles)", Vg, Fg),
                ("torus plus an unused vertex", Vu, Ft)]
    return out


# ----------------------------------------------------------------------------- warm-ups

def _uniform_cases(hidden):
    return [Case(name, (F, len(V))) for name, V, F in _meshes(hidden)]


UNIFORM_LAPLACIAN = Exercise(
    chapter=9, name="uniform_laplacian", kind="warm-up", points=1,
    summary=r"``my_uniform_laplacian(F, n) -> L`` (n, n): the umbrella operator of §9.5, "
            r":math:`(L f)_i = \frac{1}{|N(i)|}\sum_{j \in N(i)} f_j - f_i` (dense or sparse).",
    reference=lambda F, n: uniform_laplacian(F, n_vertices=n, normalized=True).toarray(),
    make_cases=_uniform_cases, prepare=_dense)


def _ref_cotan_weight(V, F, i, j):
    return float(cotan_laplacian(V, F)[i, j])


def _cotan_weight_cases(hidden):
    cases = []
    for name, V, F in _meshes(hidden):
        for f, c in ((0, 0), (3, 1), (len(F) - 1, 2)):
            i, j = int(F[f, c]), int(F[f, (c + 1) % 3])
            cases.append(Case(f"{name}, edge ({i}, {j})", (V, F, i, j)))
    Vd, Fd = meshgen.disk(2, 8)
    cases.insert(9, Case("disk, boundary edge (9, 10)", (Vd, Fd, 9, 10)))
    return cases


COTAN_WEIGHT = Exercise(
    chapter=9, name="cotan_weight", kind="warm-up", points=1,
    summary=r"``my_cotan_weight(V, F, i, j) -> w_ij``: the cotangent weight "
            r":math:`(\cot\alpha_{ij} + \cot\beta_{ij})/2` of edge ij (§9.6); one cotangent on a boundary edge.",
    reference=_ref_cotan_weight, make_cases=_cotan_weight_cases)


def _ref_hat_gradient(vi, vj, vk):
    return hat_gradients(np.array([vi, vj, vk]), np.array([[0, 1, 2]]))[0, 0]


def _hat_cases(hidden):
    rng = np.random.default_rng(4)
    cases = [Case("right triangle", (np.array([0., 0, 0]), np.array([1., 0, 0]), np.array([0., 1, 0]))),
             Case("obtuse triangle", (np.array([0., 0, 0]), np.array([3., 0, 0]), np.array([-1., 0.5, 0])))]
    for k in range(3):
        a, b, c = rng.normal(size=(3, 3))
        cases.append(Case(f"random 3D triangle {k}", (a, b, c)))
    if hidden:
        rng = np.random.default_rng(404)
        for k in range(3):
            a, b, c = 10 * rng.normal(size=(3, 3))
            cases.append(Case(f"large random triangle {k}", (a, b, c)))
    return cases


HAT_GRADIENT = Exercise(
    chapter=9, name="hat_gradient", kind="warm-up", points=1,
    summary=r"``my_hat_gradient(vi, vj, vk) -> grad B_i`` (3,): the gradient of the hat function of "
            r"``vi`` on the triangle (vi, vj, vk), :math:`\nabla B_i = (N \times e_i)/(2A)` (§9.4.4).",
    reference=_ref_hat_gradient, make_cases=_hat_cases, compare=allclose(atol=1e-9))


# ----------------------------------------------------------------------------- core

def _mesh_cases(hidden):
    return [Case(name, (V, F)) for name, V, F in _meshes(hidden)]


COTAN_LAPLACIAN = Exercise(
    chapter=9, name="cotan_laplacian", kind="core", points=4,
    summary=r"``my_cotan_laplacian(V, F) -> L_w`` (n, n) scipy.sparse: assemble the cotangent matrix "
            r"of §9.6 from the faces, :math:`(L_w)_{ij} = \tfrac12(\cot\alpha_{ij} + \cot\beta_{ij})` "
            r"on every edge (one term on a boundary edge), :math:`(L_w)_{ii} = -\sum_j (L_w)_{ij}`. "
            r"Vectorised: three cotangents per face, then one ``scipy.sparse.coo_matrix`` with "
            r"duplicates summed.",
    reference=cotan_laplacian, make_cases=_mesh_cases, compare=sparse_allclose(atol=1e-9),
    reimplements=("geomlab.laplacian.cotan_laplacian", "geomlab.laplacian.laplacian_and_mass",
                  "geomlab.laplacian.laplace_beltrami", "geomlab.intrinsic.intrinsic_delaunay_laplacian",
                  "geomlab.ddg.cotangents"))

MASS_MATRIX = Exercise(
    chapter=9, name="mass_matrix", kind="core", points=3,
    summary=r"``my_mass_matrix(V, F) -> M`` (n, n) scipy.sparse diagonal: the barycentric lumped mass of "
            r"§9.7, :math:`M_{ii} = \tfrac13 \sum_{f \ni i} A_f` (0 for a vertex in no face).",
    reference=lambda V, F: mass_matrix(V, F, kind="barycentric"), make_cases=_mesh_cases,
    compare=sparse_allclose(atol=1e-12),
    reimplements=("geomlab.laplacian.mass_matrix", "geomlab.laplacian.laplacian_and_mass",
                  "geomlab.laplacian.laplace_beltrami", "geomlab.ddg.vertex_areas"))

EXERCISES = (UNIFORM_LAPLACIAN, COTAN_WEIGHT, HAT_GRADIENT, COTAN_LAPLACIAN, MASS_MATRIX)
cases = case_lookup(EXERCISES)
check_uniform_laplacian = UNIFORM_LAPLACIAN.checker()
check_cotan_weight = COTAN_WEIGHT.checker()
check_hat_gradient = HAT_GRADIENT.checker()
check_cotan_laplacian = COTAN_LAPLACIAN.checker()
check_mass_matrix = MASS_MATRIX.checker()
