"""Exercise checkers for chapter 12 (mesh deformation).

Each ``check_…`` runs the student's function on a few cases and compares it with
:mod:`geomlab.deformation`; it returns a :class:`~geomlab.exercises.CheckResult`
that prints ``PASS``, ``TODO`` (the stub still raises ``NotImplementedError``) or
``FAIL`` with the first counterexample, and never raises.

>>> from geomlab.exercises import ch12
>>> def my_umbrella(V, F):
...     raise NotImplementedError
>>> print(ch12.check_umbrella_coordinates(my_umbrella))
TODO my_umbrella: not implemented yet (the stub raises NotImplementedError)
"""
from __future__ import annotations

import numpy as np

from .. import data, meshgen
from .. import deformation as D
from ._checker import Case, CheckResult, allclose, check_function

__all__ = ["check_umbrella_coordinates", "check_membrane_edit", "check_best_rotation"]


def _name(student, default):
    return getattr(student, "__name__", default)


def _bumpy_disk():
    V, F = data.load("disk")
    V = V.copy()
    V[:, 2] = 0.05 * np.sin(10 * V[:, 0]) * np.sin(10 * V[:, 1])
    return V, F


def check_umbrella_coordinates(student) -> CheckResult:
    """Check ``my_umbrella(V, F) -> (n, 3)``: δ_i = (1/|N_i|) Σ_j x_j − x_i (§12.4).

    Examples
    --------
    >>> bool(check_umbrella_coordinates(lambda V, F: D.differential_coordinates(V, F, laplacian="uniform")))
    True
    """
    cases = [Case("icosphere", meshgen.icosphere(2)), Case("bumpy disk", _bumpy_disk()),
             Case("torus", meshgen.torus(n_major=12, n_minor=6))]
    return check_function(student, lambda V, F: D.differential_coordinates(V, F, laplacian="uniform"), cases,
                          name=_name(student, "my_umbrella"), compare=allclose(atol=1e-10, rtol=1e-8))


def check_membrane_edit(student) -> CheckResult:
    """Check ``my_edit(V, F, handles, targets, fixed) -> (n, 3)``: L x' = δ on the free vertices (§12.4.1).

    Cotangent Laplacian; handles go exactly to ``targets`` (h, 3), ``fixed`` stay put.

    Examples
    --------
    >>> ref = lambda V, F, h, T, c: D.laplacian_deform(V, F, h, T, fixed=c, order=1)
    >>> bool(check_membrane_edit(ref))
    True
    """
    V, F = _bumpy_disk()
    r = np.linalg.norm(V[:, :2], axis=1)
    h, c = np.flatnonzero(r < 0.2), np.flatnonzero(r > 0.85)
    Vh, Fh = meshgen.hemisphere(16, 5)
    top, rim = [Vh.shape[0] - 1], np.flatnonzero(Vh[:, 2] < 1e-9)
    cases = [Case("bumpy disk, lift the centre", (V, F, h, V[h] + [0, 0, 0.4], c)),
             Case("bumpy disk, shift the centre", (V, F, h, V[h] + [0.2, 0.1, 0], c)),
             Case("hemisphere, pull the pole", (Vh, Fh, top, Vh[top] + [0.3, 0, 0.5], rim))]
    return check_function(student, lambda V, F, h, T, c: D.laplacian_deform(V, F, h, T, fixed=c, order=1), cases,
                          name=_name(student, "my_edit"), compare=allclose(atol=1e-8, rtol=1e-6))


def _ref_rotation(E, Ep, w):
    S = (w[:, None, None] * E[:, :, None] * Ep[:, None, :]).sum(axis=0)
    return D._best_rotations(S[None])[0]


def check_best_rotation(student) -> CheckResult:
    """Check ``my_rotation(E, Ep, w) -> (3, 3)``: the ARAP local step (§12.6).

    The rotation R (det +1) minimizing Σ_k w_k ||Ep_k − R E_k||², for rest
    edges ``E`` (k, 3), deformed edges ``Ep`` (k, 3) and weights ``w`` (k,) > 0.

    Examples
    --------
    >>> bool(check_best_rotation(_ref_rotation))
    True
    """
    rng = np.random.default_rng(7)
    cases = []
    for k, ang in enumerate((0.3, 1.2, 2.9)):
        R = D.rotation_matrix(rng.normal(size=3), ang)
        E = rng.normal(size=(6, 3))
        cases.append(Case(f"exact rotation by {ang} rad", (E, E @ R.T, rng.random(6) + 0.1)))
    E = rng.normal(size=(8, 3))
    cases.append(Case("noisy rotation", (E, E @ D.rotation_matrix([1, 2, 3], 0.7).T + 0.05 * rng.normal(size=(8, 3)),
                                          np.ones(8))))
    M = np.diag([1.0, 1.0, -1.0])
    cases.append(Case("a reflection (the answer must still be a rotation)", (E, E @ M.T, np.ones(8))))
    return check_function(student, _ref_rotation, cases, name=_name(student, "my_rotation"),
                          compare=allclose(atol=1e-8, rtol=1e-6))
