"""Exercise checkers for chapter 9 (functions on surfaces, Laplace–Beltrami)."""
from __future__ import annotations

import functools

import numpy as np
import scipy.sparse as sp

from .. import meshgen
from ..functions import hat_gradients
from ..laplacian import cotan_laplacian, uniform_laplacian
from ._checker import Case, allclose, check_function

__all__ = ["check_uniform_laplacian", "check_cotan_weight", "check_hat_gradient"]


def _dense(student):
    """Call ``student`` and turn a sparse result into a dense array (keeps its name)."""
    @functools.wraps(student)
    def call(*args, **kwargs):
        out = student(*args, **kwargs)
        return out.toarray() if sp.issparse(out) else out
    return call


def _meshes():
    rng = np.random.default_rng(9)
    Vs, Fs = meshgen.icosphere(1)
    Vt, Ft = meshgen.torus(n_major=8, n_minor=5)
    Vd, Fd = meshgen.disk(2, 8)
    return [("icosphere(1)", Vs * (1 + 0.1 * rng.standard_normal((len(Vs), 1))), Fs),
            ("small torus", Vt, Ft), ("disk with boundary", Vd, Fd)]


def check_uniform_laplacian(student):
    """``student(F, n) -> L`` (n, n): the umbrella operator of §9.5, ``(L f)_i = mean_{j in N(i)} f_j - f_i``.

    Dense array or scipy sparse matrix.
    """
    cases = [Case(name, (F, len(V))) for name, V, F in _meshes()]
    ref = lambda F, n: uniform_laplacian(F, n_vertices=n, normalized=True).toarray()
    return check_function(_dense(student), ref, cases, name="uniform Laplacian")


def _ref_cotan_weight(V, F, i, j):
    return float(cotan_laplacian(V, F)[i, j])


def check_cotan_weight(student):
    """``student(V, F, i, j) -> w_ij``: the cotangent weight (cot a + cot b)/2 of edge ij (§9.6).

    One cotangent on a boundary edge.
    """
    cases = []
    for name, V, F in _meshes():
        for f, c in ((0, 0), (3, 1), (len(F) - 1, 2)):
            i, j = int(F[f, c]), int(F[f, (c + 1) % 3])
            cases.append(Case(f"{name}, edge ({i}, {j})", (V, F, i, j)))
    Vd, Fd = meshgen.disk(2, 8)
    cases.append(Case("disk, boundary edge (9, 10)", (Vd, Fd, 9, 10)))
    return check_function(student, _ref_cotan_weight, cases, name="cotangent weight")


def _ref_hat_gradient(vi, vj, vk):
    return hat_gradients(np.array([vi, vj, vk]), np.array([[0, 1, 2]]))[0, 0]


def check_hat_gradient(student):
    """``student(vi, vj, vk) -> grad B_i`` (3,): gradient of the hat function of vi on triangle (vi, vj, vk) (§9.4.4)."""
    rng = np.random.default_rng(4)
    cases = [Case("right triangle", (np.array([0., 0, 0]), np.array([1., 0, 0]), np.array([0., 1, 0])))]
    cases.append(Case("obtuse triangle", (np.array([0., 0, 0]), np.array([3., 0, 0]), np.array([-1., 0.5, 0]))))
    for k in range(3):
        a, b, c = rng.normal(size=(3, 3))
        cases.append(Case(f"random 3D triangle {k}", (a, b, c)))
    return check_function(student, _ref_hat_gradient, cases, name="hat gradient", compare=allclose(atol=1e-9))
