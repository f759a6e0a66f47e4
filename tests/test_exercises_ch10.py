"""Chapter 10's checkers: the core exercises catch plausible wrong answers, give partial credit and name the case.

Each wrong answer is a correct solution (``instructor/solutions/ch10.py``) with one typical mistake.
"""

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from geomlab.exercises import ch10
from geomlab.laplacian import cotan_laplacian, mass_matrix, uniform_laplacian

from exercise_support import solution_module


sol = solution_module(10)


def _split(F, n, *, fix_boundary=True):
    fixed = sol._boundary_mask(F, n) if fix_boundary else np.zeros(n, dtype=bool)
    return np.flatnonzero(~fixed), np.flatnonzero(fixed)


def _backward_euler(V, F, h, *, Lw=None, m=None, fix_boundary=True, sign=-1.0):
    """(diag(m) + sign h Lw)_FF x_F = m_F x_F - sign h Lw_FB x_B, the template of the wrong answers."""
    n = len(V)
    Lw = cotan_laplacian(V, F) if Lw is None else Lw
    m = mass_matrix(V, F).diagonal() if m is None else m
    free, bnd = _split(F, n, fix_boundary=fix_boundary)
    A = (sp.diags(m[free]) + sign * h * Lw[free][:, free]).tocsc()
    rhs = m[free, None] * V[free] - sign * h * (Lw[free][:, bnd] @ V[bnd])
    X = V.copy()
    X[free] = spla.spsolve(A, rhs)
    return X


# ----------------------------------------------------------------------------- implicit_smoothing_step

def explicit_instead(V, F, h):                       # forward Euler: x + h M^-1 L_w x
    X = V + h * (cotan_laplacian(V, F) @ V) / mass_matrix(V, F).diagonal()[:, None]
    X[sol._boundary_mask(F, len(V))] = V[sol._boundary_mask(F, len(V))]
    return X


def plus_sign(V, F, h):                              # (M + h L_w) x' = M x: anti-diffusion
    return _backward_euler(V, F, h, sign=+1.0)


def forgot_the_mass(V, F, h):                        # (I - h L_w) x' = x
    return _backward_euler(V, F, h, m=np.ones(len(V)))


def barycentric_mass(V, F, h):                       # the other lumping; the statement asks for mixed areas
    return _backward_euler(V, F, h, m=mass_matrix(V, F, kind="barycentric").diagonal())


def boundary_moves(V, F, h):                         # ignored the boundary condition
    return _backward_euler(V, F, h, fix_boundary=False)


def uniform_operator(V, F, h):                       # graph Laplacian and valences instead of L_w and M
    W = uniform_laplacian(F, n_vertices=len(V))
    return _backward_euler(V, F, h, Lw=W, m=-W.diagonal())


@pytest.mark.parametrize("wrong", [explicit_instead, plus_sign, forgot_the_mass, barycentric_mass,
                                   boundary_moves, uniform_operator])
def test_implicit_step_wrong_answers_fail(wrong):
    r = ch10.check_implicit_smoothing_step(wrong)
    assert not r and r.implemented and r.points < 4, str(r)
    assert "case " in r.message and "('" in r.message
    r = ch10.check_implicit_smoothing_step(wrong, hidden=True)
    assert not r and r.points < 4


def test_implicit_step_partial_credit_and_reproduction():
    r = ch10.check_implicit_smoothing_step(boundary_moves)      # right on the closed meshes
    assert r.cases_passed == 2 and r.n_cases == 3 and 0 < r.points < 4
    assert "wavy disk" in r.message and 'ch10.cases("implicit_smoothing_step")[2]' in r.message
    V, F, h = ch10.cases("implicit_smoothing_step")[2].args
    assert np.abs(boundary_moves(V, F, h) - ch10.IMPLICIT_SMOOTHING_STEP.reference(V, F, h)).max() > 1e-4


def test_implicit_step_a_correct_equivalent_form_passes():
    def lumped_inverse(V, F, h):                     # (I - h M^-1 L_w) x' = x is the same system
        n = len(V)
        Lw, m = cotan_laplacian(V, F), mass_matrix(V, F).diagonal()
        free, bnd = _split(F, n)
        A = (sp.eye(free.size) - h * sp.diags(1 / m[free]) @ Lw[free][:, free]).tocsc()
        X = V.copy()
        X[free] = spla.spsolve(A, V[free] + h * (Lw[free][:, bnd] @ V[bnd]) / m[free, None])
        return X
    assert ch10.check_implicit_smoothing_step(lumped_inverse, hidden=True)


# ----------------------------------------------------------------------------- taubin_smoothing

def _umbrella(F, n, *, fix_boundary=True, normalized=True):
    W = uniform_laplacian(F, n_vertices=n, normalized=normalized)
    if fix_boundary:
        W = sp.diags((~sol._boundary_mask(F, n)).astype(float)) @ W
    return W.tocsr()


def no_inflation(V, F, lam, mu, iterations):         # mu replaced by lam: plain shrinking Laplacian smoothing
    return sol.my_taubin_smoothing(V, F, lam, lam, iterations)


def same_positions_twice(V, F, lam, mu, iterations):   # both steps from the same x: x + (lam + mu) L x
    L, X = _umbrella(F, len(V)), V.copy()
    for _ in range(iterations):
        LX = L @ X
        X = X + lam * LX + mu * LX
    return X


def taubin_boundary_moves(V, F, lam, mu, iterations):
    L, X = _umbrella(F, len(V), fix_boundary=False), V.copy()
    for _ in range(iterations):
        X = X + lam * (L @ X)
        X = X + mu * (L @ X)
    return X


def graph_laplacian(V, F, lam, mu, iterations):      # A - D, not divided by the valence
    L, X = _umbrella(F, len(V), normalized=False), V.copy()
    for _ in range(iterations):
        X = X + lam * (L @ X)
        X = X + mu * (L @ X)
    return X


def one_pair_too_many(V, F, lam, mu, iterations):    # off by one: range(iterations + 1)
    return sol.my_taubin_smoothing(V, F, lam, mu, iterations + 1)


@pytest.mark.parametrize("wrong", [no_inflation, same_positions_twice, taubin_boundary_moves,
                                   graph_laplacian, one_pair_too_many])
def test_taubin_smoothing_wrong_answers_fail(wrong):
    r = ch10.check_taubin_smoothing(wrong)
    assert not r and r.implemented and r.points < 3, str(r)
    assert "case " in r.message and "('" in r.message


def test_taubin_smoothing_partial_credit():
    r = ch10.check_taubin_smoothing(taubin_boundary_moves)
    assert r.cases_passed == 2 and 0 < r.points < 3 and "wavy disk" in r.message
    r = ch10.check_taubin_smoothing(taubin_boundary_moves, hidden=True)
    assert 0 < r.points < 3 and r.cases_passed == 3          # the sphere and torus cases


# ----------------------------------------------------------------------------- warm-ups: hidden cases

def test_warm_ups_hidden_cases():
    assert ch10.check_explicit_step(sol.my_explicit_step, hidden=True).n_cases == 6
    r = ch10.check_fairing(lambda V, F, fixed: V.copy(), hidden=True)           # did nothing
    assert not r and r.max_points == 2
    r = ch10.check_taubin(lambda V, L, lam, mu, it: sol.my_taubin(V, L, lam, lam, it), hidden=True)
    assert not r and r.cases_passed == 0
