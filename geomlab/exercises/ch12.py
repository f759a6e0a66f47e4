r"""Exercises of chapter 12 (mesh deformation).

Warm-ups: uniform differential coordinates, membrane editing
:math:`L x' = \delta` on the free vertices, the ARAP local step (one best
rotation).  Core: Laplacian editing as the notes' least squares
:math:`\min \sum_i A_i\|\Delta x'_i - \delta_i\|^2` (§12.4.1–12.4.2), and
as-rigid-as-possible deformation, a fixed number of local–global iterations
from a given start (§12.6, Sorkine & Alexa 2007), so the result is unique.

Examples
--------
>>> from geomlab.exercises import ch12
>>> def my_umbrella(V, F):
...     raise NotImplementedError
>>> print(ch12.check_umbrella_coordinates(my_umbrella))
TODO umbrella_coordinates: not implemented yet (the stub raises NotImplementedError)
>>> r = ch12.check_best_rotation(ch12._best_rotation)
>>> r.passed, r.max_points
(True, 1)
"""
from __future__ import annotations

import numpy as np

from .. import data, meshgen
from .. import deformation as D
from ._checker import Case, Exercise, allclose, case_lookup

__all__ = ["check_umbrella_coordinates", "check_membrane_edit", "check_best_rotation",
           "check_laplacian_editing", "check_arap", "cases", "EXERCISES"]


def _bumpy_disk():
    V, F = data.load("disk")
    V = V.copy()
    V[:, 2] = 0.05 * np.sin(10 * V[:, 0]) * np.sin(10 * V[:, 1])
    return V, F


def _noisy_hemisphere(seed, amount=0.03, n_lon=16, n_lat=5):
    V, F = meshgen.hemisphere(n_lon, n_lat)
    rng = np.random.default_rng(seed)
    V = V * (1 + amount * rng.standard_normal((len(V), 1)))
    V[np.abs(V[:, 2]) < 1e-9, 2] = 0.0
    return V, F


# ----------------------------------------------------------------------------- warm-ups

def _umbrella_cases(hidden):
    out = [Case("icosphere", meshgen.icosphere(2)), Case("bumpy disk", _bumpy_disk()),
           Case("torus", meshgen.torus(n_major=12, n_minor=6))]
    if hidden:
        out += [Case("noisy hemisphere", _noisy_hemisphere(1201)),
                Case("small torus, other radii", meshgen.torus(1.5, 0.3, n_major=9, n_minor=5))]
    return out


UMBRELLA_COORDINATES = Exercise(
    chapter=12, name="umbrella_coordinates", kind="warm-up", points=1, stub="my_umbrella",
    summary=r"``my_umbrella(V, F) -> (n, 3)``: the uniform differential coordinates "
            r":math:`\delta_i = \frac1{|N_i|}\sum_{j\in N_i} x_j - x_i` (§12.4).",
    reference=lambda V, F: D.differential_coordinates(V, F, laplacian="uniform"), make_cases=_umbrella_cases,
    compare=allclose(atol=1e-10, rtol=1e-8))


def _edit_cases(hidden):
    V, F = _bumpy_disk()
    r = np.linalg.norm(V[:, :2], axis=1)
    h, c = np.flatnonzero(r < 0.2), np.flatnonzero(r > 0.85)
    Vh, Fh = meshgen.hemisphere(16, 5)
    top, rim = [Vh.shape[0] - 1], np.flatnonzero(Vh[:, 2] < 1e-9)
    out = [Case("bumpy disk, lift the centre", (V, F, h, V[h] + [0, 0, 0.4], c)),
           Case("bumpy disk, shift the centre", (V, F, h, V[h] + [0.2, 0.1, 0], c)),
           Case("hemisphere, pull the pole", (Vh, Fh, top, Vh[top] + [0.3, 0, 0.5], rim))]
    if hidden:
        Vn, Fn = _noisy_hemisphere(1202)
        top, rim = [Vn.shape[0] - 1], np.flatnonzero(Vn[:, 2] == 0)
        side = np.flatnonzero(V[:, 0] > 0.7)
        out += [Case("noisy hemisphere, push the pole down", (Vn, Fn, top, Vn[top] - [0, 0, 0.4], rim)),
                Case("bumpy disk, a side handle lifted, half the rim fixed",
                     (V, F, side, V[side] + [0, 0, 0.3], np.flatnonzero((r > 0.85) & (V[:, 0] < 0))))]
    return out


MEMBRANE_EDIT = Exercise(
    chapter=12, name="membrane_edit", kind="warm-up", points=2, stub="my_edit",
    summary=r"``my_edit(V, F, handles, targets, fixed) -> (n, 3)``: membrane Laplacian editing (§12.4.1), "
            r":math:`L x' = \delta` on the free vertices with the cotangent :math:`L_w` (equivalently "
            r":math:`L_w d = 0` on the free rows, :math:`d = x' - x`); handles at ``targets`` (h, 3), "
            r"``fixed`` at rest.",
    reference=lambda V, F, h, T, c: D.laplacian_deform(V, F, h, T, fixed=c, order=1), make_cases=_edit_cases,
    compare=allclose(atol=1e-8, rtol=1e-6))


def _best_rotation(E, Ep, w):
    """The rotation R (det +1) minimizing sum_k w_k ||Ep_k - R E_k||^2 (Kabsch with the reflection fixed)."""
    S = (np.asarray(w, float)[:, None] * np.asarray(E, float)).T @ np.asarray(Ep, float)   # sum w e e'^T
    U, _, Vt = np.linalg.svd(S)
    d = 1.0 if np.linalg.det(Vt.T @ U.T) >= 0 else -1.0
    return Vt.T @ np.diag([1.0, 1.0, d]) @ U.T


def _rotation_cases(hidden):
    rng = np.random.default_rng(7)
    out = []
    for ang in (0.3, 1.2, 2.9):
        R = D.rotation_matrix(rng.normal(size=3), ang)
        E = rng.normal(size=(6, 3))
        out.append(Case(f"exact rotation by {ang} rad", (E, E @ R.T, rng.random(6) + 0.1)))
    E = rng.normal(size=(8, 3))
    out.append(Case("noisy rotation", (E, E @ D.rotation_matrix([1, 2, 3], 0.7).T + 0.05 * rng.normal(size=(8, 3)),
                                       np.ones(8))))
    out.append(Case("a reflection (the answer must still be a rotation)", (E, E @ np.diag([1.0, 1.0, -1.0]).T,
                                                                           np.ones(8))))
    if hidden:
        rng = np.random.default_rng(1203)
        E = rng.normal(size=(5, 3))
        R = D.rotation_matrix([0, 1, 1], -1.9)
        out += [Case("rotation plus scale 2", (E, 2 * E @ R.T, rng.random(5) + 0.5)),
                Case("reflection with noise", (E, E @ (np.diag([-1.0, 1.0, 1.0]) @ R).T
                                               + 0.02 * rng.normal(size=(5, 3)), np.ones(5))),
                Case("one-ring of a flat vertex (rank 2)", (np.c_[E[:, :2], np.zeros(5)], np.c_[E[:, :2], np.zeros(5)] @ R.T,
                                                            rng.random(5) + 0.1))]
    return out


BEST_ROTATION = Exercise(
    chapter=12, name="best_rotation", kind="warm-up", points=1, stub="my_rotation",
    summary=r"``my_rotation(E, Ep, w) -> (3, 3)``: the ARAP local step (§12.6), the rotation R (det +1) "
            r"minimizing :math:`\sum_k w_k\|Ep_k - R\,E_k\|^2` for rest edges ``E`` (k, 3), deformed edges "
            r"``Ep`` (k, 3) and weights ``w`` (k,) > 0.",
    reference=_best_rotation, make_cases=_rotation_cases, compare=allclose(atol=1e-8, rtol=1e-6))


# ----------------------------------------------------------------------------- core

def _constraints(hidden):
    """(label, V, F, handles, targets, fixed) shared by the two core exercises."""
    V, F = _bumpy_disk()
    r = np.linalg.norm(V[:, :2], axis=1)
    centre, rim = np.flatnonzero(r < 0.2), np.flatnonzero(r > 0.85)
    Vh, Fh = meshgen.hemisphere(16, 5)
    top, hrim = np.array([Vh.shape[0] - 1]), np.flatnonzero(Vh[:, 2] < 1e-9)
    out = [("bumpy disk, lift the centre", V, F, centre, V[centre] + [0, 0, 0.4], rim),
           ("hemisphere, pull the pole sideways", Vh, Fh, top, Vh[top] + [0.4, 0, 0.2], hrim),
           ("bumpy disk, twist the centre by 0.8 rad", V, F, centre,
            D.transform(V[centre], rotation=D.rotation_matrix([0, 0, 1], 0.8)) + [0, 0, 0.2], rim)]
    if hidden:
        Vn, Fn = _noisy_hemisphere(1204)
        top, nrim = np.array([Vn.shape[0] - 1]), np.flatnonzero(Vn[:, 2] == 0)
        Vc, Fc = meshgen.cube(3)
        lo, hi = np.flatnonzero(Vc[:, 2] < -0.99), np.flatnonzero(Vc[:, 2] > 0.99)
        bend = D.transform(Vc[hi], rotation=D.rotation_matrix([1, 0, 0], 0.5), center=[0, 0, 1])
        side = np.flatnonzero(V[:, 0] > 0.7)
        out += [("noisy hemisphere, push the pole down", Vn, Fn, top, Vn[top] - [0, 0, 0.5], nrim),
                ("cube, bottom fixed, top tilted", Vc, Fc, hi, bend + [0.3, 0, 0], lo),
                ("bumpy disk, a side handle lifted", V, F, side, V[side] + [0, 0, 0.3],
                 np.flatnonzero((r > 0.85) & (V[:, 0] < 0)))]
    return out


def _editing_cases(hidden):
    return [Case(label, (V, F, h, T, c)) for label, V, F, h, T, c in _constraints(hidden)]


LAPLACIAN_EDITING = Exercise(
    chapter=12, name="laplacian_editing", kind="core", points=4,
    summary=r"``my_laplacian_editing(V, F, handles, targets, fixed) -> X`` (n, 3): Laplacian surface editing as "
            r"the notes' least squares (§12.4.1–12.4.2): minimize :math:`\sum_{i=1}^n A_i\|(Lx')_i - \delta_i\|^2` "
            r"over the free vertices, with :math:`L = M^{-1}L_w` (cotangent :math:`L_w`, **mixed** Voronoi mass "
            r":math:`M = \mathrm{diag}(A_i)`, ``geomlab.laplacian.mass_matrix(V, F)``), :math:`\delta = Lx` of the "
            r"rest shape, the sum over **all** vertices, ``X[handles] = targets`` and ``X[fixed] = V[fixed]``.  The "
            r"normal equations are :math:`(L_wM^{-1}L_w)_{F\cdot}\,x' = (L_wM^{-1}L_w\,x)_F`: solve "
            r":math:`K_{FF}\,x'_F = (Kx)_F - K_{FC}\,x'_C` with :math:`K = L_wM^{-1}L_w` (sparse, SPD).  "
            r"Compared to 1e-8 + 1e-6 |x|.",
    reference=lambda V, F, h, T, c: D.LaplacianEditor(V, F, h, c, order=2).deform(T), make_cases=_editing_cases,
    compare=allclose(atol=1e-8, rtol=1e-6),
    reimplements=("geomlab.deformation.laplacian_deform", "geomlab.deformation.LaplacianEditor"))


def _arap_cases(hidden):
    out = []
    for (label, V, F, h, T, c), it in zip(_constraints(False), (3, 4, 3)):
        H = np.concatenate([h, c])                      # the fixed vertices are handles that stay at rest
        TT = np.concatenate([T, V[c]])
        X0 = V.copy()
        X0[H] = TT
        out.append(Case(f"{label}; X0 = rest shape with the handles moved, {it} iterations", (V, F, H, TT, X0, it)))
    Vh, Fh = meshgen.hemisphere(16, 5)
    rim, top = np.flatnonzero(Vh[:, 2] < 1e-9), np.array([Vh.shape[0] - 1])
    H = np.concatenate([top, rim])
    X0 = Vh * [1.0, 1.0, -1.0]                          # the dome pushed through: reflections in the local step
    out.append(Case("hemisphere pushed through (X0 its mirror image), 2 iterations", (Vh, Fh, H, X0[H], X0, 2)))
    if hidden:
        rng = np.random.default_rng(1205)
        for k, (label, V, F, h, T, c) in enumerate(_constraints(True)):
            H = np.concatenate([h, c])
            TT = np.concatenate([T, V[c]])
            if k % 2 == 0:                              # start from the membrane solve (geomlab's default start)
                X0 = D.ARAPDeformer(V, F, h, c).initial_guess(T)
                how = "X0 = membrane initial guess"
            else:                                       # a noisy start
                X0 = V + 0.02 * rng.standard_normal(V.shape)
                X0[H] = TT
                how = "X0 = noisy rest shape"
            out.append(Case(f"{label}; {how}, {2 + k % 3} iterations", (V, F, H, TT, X0, 2 + k % 3)))
        out.append(Case("hemisphere pushed through, 0 iterations", (Vh, Fh, np.concatenate([top, rim]),
                                                                    (Vh * [1.0, 1.0, -1.0])[np.concatenate([top, rim])],
                                                                    Vh * [1.0, 1.0, -1.0], 0)))
    return out


def _ref_arap(V, F, handles, targets, X0, iterations):
    return D.ARAPDeformer(V, F, handles, weights="cotan").deform(targets, iterations=iterations, X0=X0)


ARAP = Exercise(
    chapter=12, name="arap", kind="core", points=5,
    summary=r"``my_arap(V, F, handles, targets, X0, iterations) -> X`` (n, 3): as-rigid-as-possible deformation "
            r"(§12.6, Sorkine & Alexa 2007), exactly ``iterations`` local–global iterations starting from ``X0`` "
            r"(n, 3) (whose ``handles`` rows already equal ``targets``); ``X[handles] = targets`` (h, 3) throughout.  "
            r"Weights :math:`w_{ij} = (L_w)_{ij}` (cotangent, as they are, also when negative), rest edges "
            r":math:`e_{ij} = x_i - x_j`, current edges :math:`e'_{ij} = x'_i - x'_j`, over every mesh edge ij.  "
            r"*Local*: :math:`S_i = \sum_{j\in N(i)} w_{ij}\,e_{ij}e'^T_{ij}`, SVD :math:`S_i = U\Sigma V^T`, "
            r":math:`R_i = V\,\mathrm{diag}(1, 1, \det(VU^T))\,U^T` (the sign on the smallest singular value).  "
            r"*Global*: :math:`\sum_j w_{ij}(x'_i - x'_j) = \sum_j \tfrac{w_{ij}}2 (R_i + R_j)(x_i - x_j)` at every "
            r"free vertex, i.e. :math:`(-L_w)_{FF}\,x'_F = b_F + (L_w)_{FH}\,x'_H`.  Return the positions after the "
            r"last global step (``X0`` itself for 0 iterations).  Compared to 1e-7 + 1e-6 |x| (a correct "
            r"solution agrees to about 1e-13).",
    reference=_ref_arap, make_cases=_arap_cases, compare=allclose(atol=1e-7, rtol=1e-6),
    reimplements=("geomlab.deformation.ARAPDeformer", "geomlab.deformation.arap_deform",
                  "geomlab.deformation._local_step"))

EXERCISES = (UMBRELLA_COORDINATES, MEMBRANE_EDIT, BEST_ROTATION, LAPLACIAN_EDITING, ARAP)
cases = case_lookup(EXERCISES)
check_umbrella_coordinates = UMBRELLA_COORDINATES.checker()
check_membrane_edit = MEMBRANE_EDIT.checker()
check_best_rotation = BEST_ROTATION.checker()
check_laplacian_editing = LAPLACIAN_EDITING.checker()
check_arap = ARAP.checker()
