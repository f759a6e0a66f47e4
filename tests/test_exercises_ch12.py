"""Chapter 12's checkers: the core exercises catch plausible wrong answers, give partial credit and name the case.

Each wrong answer is a correct solution (``instructor/solutions/ch12.py``) with one typical mistake.
"""

import numpy as np
import pytest
import scipy.sparse as sp

from geomlab.exercises import ch12
from geomlab.laplacian import cotan_laplacian, mass_matrix, uniform_laplacian

from exercise_support import solution_module


sol = solution_module(12)


# ----------------------------------------------------------------------------- laplacian_editing

def _editing(V, F, handles, targets, fixed, *, K=None, delta_sign=1.0, constrain_fixed=True):
    """min x'^T K x' - 2 delta_sign x'^T K x over the free vertices (the template of the wrong answers)."""
    Lw = cotan_laplacian(V, F)
    if K is None:
        K = Lw @ sp.diags(1.0 / mass_matrix(V, F).diagonal()) @ Lw
    fixed = np.asarray(fixed) if constrain_fixed else np.zeros(0, int)
    known = np.r_[np.asarray(handles), fixed]
    free = np.setdiff1d(np.arange(len(V)), known)
    return sol._constrained_solve(K, V, known, np.r_[np.asarray(targets, float), V[fixed]],
                                  rhs_free=delta_sign * (K @ V)[free])


def no_mass(V, F, h, T, c):                           # L_w L_w: forgot M^-1 between the two Laplacians
    Lw = cotan_laplacian(V, F)
    return _editing(V, F, h, T, c, K=Lw @ Lw)


def membrane_instead(V, F, h, T, c):                  # L x' = delta on the free rows (order 1)
    return sol.my_edit(V, F, h, T, c)


def residual_on_free_rows_only(V, F, h, T, c):        # sum over the free vertices instead of all of them
    Lw = cotan_laplacian(V, F).tocsr()
    m = mass_matrix(V, F).diagonal()
    free = np.setdiff1d(np.arange(len(V)), np.r_[h, c])
    Lf = Lw[free]
    return _editing(V, F, h, T, c, K=(Lf.T @ sp.diags(1.0 / m[free]) @ Lf).tocsr())


def uniform_laplacian_editing(V, F, h, T, c):         # graph Laplacian and valences
    W = uniform_laplacian(F, n_vertices=len(V))
    return _editing(V, F, h, T, c, K=W @ sp.diags(-1.0 / W.diagonal()) @ W)


def barycentric_mass_editing(V, F, h, T, c):          # the other lumping
    Lw = cotan_laplacian(V, F)
    return _editing(V, F, h, T, c, K=Lw @ sp.diags(1.0 / mass_matrix(V, F, kind="barycentric").diagonal()) @ Lw)


def fixed_left_free(V, F, h, T, c):                   # only the handles constrained
    return _editing(V, F, h, T, c, constrain_fixed=False)


def minus_delta(V, F, h, T, c):                       # L x' = -delta: the details inverted
    return _editing(V, F, h, T, c, delta_sign=-1.0)


@pytest.mark.parametrize("wrong", [no_mass, membrane_instead, residual_on_free_rows_only, uniform_laplacian_editing,
                                   barycentric_mass_editing, fixed_left_free, minus_delta])
def test_laplacian_editing_wrong_answers_fail(wrong):
    r = ch12.check_laplacian_editing(wrong)
    assert not r and r.implemented and r.points < 4, str(r)
    assert "case " in r.message and "('" in r.message


def test_laplacian_editing_dense_solve_passes():      # any exact solver is fine
    def dense(V, F, h, T, c):
        Lw = cotan_laplacian(V, F).toarray()
        K = Lw @ np.diag(1.0 / mass_matrix(V, F).diagonal()) @ Lw
        known = np.r_[h, c]
        free = np.setdiff1d(np.arange(len(V)), known)
        X = V.copy()
        X[known] = np.r_[T, V[c]]
        X[free] = np.linalg.solve(K[np.ix_(free, free)], (K @ V)[free] - K[np.ix_(free, known)] @ X[known])
        return X
    assert ch12.check_laplacian_editing(dense, hidden=True)


# ----------------------------------------------------------------------------- arap

def _arap(V, F, handles, targets, X0, iterations, *, W=None, rotation=None, rhs="average", last_global=True):
    """Local-global ARAP with switchable mistakes (the template of the wrong answers)."""
    n = len(V)
    W = cotan_laplacian(V, F).tocsr() if W is None else W.tocsr()
    rotation = rotation or _rotations
    handles = np.asarray(handles)
    free = np.setdiff1d(np.arange(n), handles)
    K = (-W).tocsr()
    X = np.array(X0, dtype=float)
    X[handles] = targets
    C = sp.triu(W, k=1).tocoo()
    I, J, w = np.r_[C.row, C.col], np.r_[C.col, C.row], np.r_[C.data, C.data]
    for it in range(iterations):
        S = np.zeros((n, 3, 3))
        np.add.at(S, I, w[:, None, None] * (V[I] - V[J])[:, :, None] * (X[I] - X[J])[:, None, :])
        R = rotation(S)
        if not last_global and it == iterations - 1:
            return X                                      # stopped after the local step
        e = V[I] - V[J]
        M = {"average": 0.5 * (R[I] + R[J]), "own": R[I], "sum": R[I] + R[J]}[rhs]
        b = np.zeros((n, 3))
        np.add.at(b, I, w[:, None] * np.einsum("kij,kj->ki", M, e))
        X = X.copy()
        X[free] = sp.linalg.spsolve(K[free][:, free].tocsc(), b[free] - K[free][:, handles] @ X[handles])
    return X


def _rotations(S):
    """Batched local step: R_i = V diag(1, 1, det(V U^T)) U^T for S_i = U Sigma V^T."""
    U, _, Vt = np.linalg.svd(S)
    Vm = np.swapaxes(Vt, 1, 2)
    d = np.where(np.linalg.det(Vm @ np.swapaxes(U, 1, 2)) < 0, -1.0, 1.0)
    U = U.copy()
    U[:, :, 2] *= d[:, None]
    return Vm @ np.swapaxes(U, 1, 2)


def _kabsch_no_det_fix(S):
    U, _, Vt = np.linalg.svd(S)
    return np.swapaxes(Vt, 1, 2) @ np.swapaxes(U, 1, 2)


def _transposed(S):
    return np.swapaxes(_rotations(S), 1, 2)


def reflections_allowed(V, F, h, T, X0, it):          # Kabsch without the det fix
    return _arap(V, F, h, T, X0, it, rotation=_kabsch_no_det_fix)


def transposed_rotations(V, F, h, T, X0, it):         # U V^T instead of V U^T
    return _arap(V, F, h, T, X0, it, rotation=_transposed)


def uniform_weights_arap(V, F, h, T, X0, it):
    return _arap(V, F, h, T, X0, it, W=uniform_laplacian(F, n_vertices=len(V)))


def own_rotation_only(V, F, h, T, X0, it):            # R_i e_ij instead of (R_i + R_j)/2 e_ij
    return _arap(V, F, h, T, X0, it, rhs="own")


def forgot_the_half_arap(V, F, h, T, X0, it):         # (R_i + R_j) e_ij
    return _arap(V, F, h, T, X0, it, rhs="sum")


def one_iteration_fewer(V, F, h, T, X0, it):
    return _arap(V, F, h, T, X0, max(it - 1, 0))


def ignores_x0(V, F, h, T, X0, it):                   # starts from the rest shape with the handles moved
    X = np.array(V, dtype=float)
    X[h] = T
    return _arap(V, F, h, T, X, it)


def local_step_last(V, F, h, T, X0, it):              # returns before the last global solve
    return _arap(V, F, h, T, X0, it, last_global=False)


def test_the_template_is_right():
    assert ch12.check_arap(lambda *a: _arap(*a), hidden=True)


@pytest.mark.parametrize("wrong", [reflections_allowed, transposed_rotations, uniform_weights_arap, own_rotation_only,
                                   forgot_the_half_arap, one_iteration_fewer, local_step_last])
def test_arap_wrong_answers_fail(wrong):
    r = ch12.check_arap(wrong)
    assert not r and r.implemented and r.points < 5, str(r)
    assert "case " in r.message and "('" in r.message


def test_arap_partial_credit():
    r = ch12.check_arap(ignores_x0)                       # right wherever X0 is the rest shape with handles moved
    assert r.cases_passed == 3 and r.n_cases == 4 and 0 < r.points < 5
    assert "pushed through" in r.message and 'ch12.cases("arap")[3]' in r.message
    r = ch12.check_arap(ignores_x0, hidden=True)
    assert not r and 0 < r.points < 5 and r.cases_passed < 4


def test_arap_reflections_are_met_on_nearly_flat_one_rings():
    r = ch12.check_arap(reflections_allowed)              # the bumpy disk's one-rings are almost planar
    assert not r and "bumpy disk" in r.message


# ----------------------------------------------------------------------------- warm-ups

def test_best_rotation_reference_is_a_rotation():
    for case in ch12.cases("best_rotation", hidden=True):
        R = ch12.EXERCISES[2].reference(*case.args)
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) > 0


def test_warm_up_hidden_cases_run():
    for ex in ch12.EXERCISES[:3]:
        r = ex.check(getattr(sol, ex.stub), hidden=True)
        assert r and r.n_cases > len(ex.cases())
