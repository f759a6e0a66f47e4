"""Chapter 11's checkers: the core exercises catch plausible wrong answers, give partial credit and name the case.

Each wrong answer is a correct solution (``instructor/solutions/ch11.py``) with one typical mistake.
"""

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from geomlab import parametrization as P
from geomlab.exercises import ch11
from geomlab.laplacian import cotan_laplacian, uniform_laplacian

from exercise_support import solution_module


sol = solution_module(11)


# ----------------------------------------------------------------------------- tutte_embedding

def _circle(V, loop, *, spacing="chord", clockwise=False, open_polyline=False):
    seg = np.linalg.norm(V[np.roll(loop, -1)] - V[loop], axis=1)
    if spacing == "uniform":
        t = np.arange(len(loop)) / len(loop)
    else:
        total = seg[:-1].sum() if open_polyline else seg.sum()
        t = np.r_[0.0, np.cumsum(seg)[:-1]] / total
    s = -1.0 if clockwise else 1.0
    return np.column_stack([np.cos(2 * np.pi * t), s * np.sin(2 * np.pi * t)])


def uniform_weights(V, F, loop):                     # Tutte's weights, not the cotangent ones
    return sol._dirichlet_solve(uniform_laplacian(F, n_vertices=len(V)), loop, _circle(V, loop))


def uniform_spacing(V, F, loop):                     # t_k = k / b instead of arc length
    return sol._dirichlet_solve(cotan_laplacian(V, F), loop, _circle(V, loop, spacing="uniform"))


def clockwise(V, F, loop):                           # (cos, -sin): every triangle flipped
    return sol._dirichlet_solve(cotan_laplacian(V, F), loop, _circle(V, loop, clockwise=True))


def open_polyline_length(V, F, loop):                # L without the closing edge: the last vertices overshoot
    return sol._dirichlet_solve(cotan_laplacian(V, F), loop, _circle(V, loop, open_polyline=True))


def ignores_the_given_loop(V, F, loop):              # starts wherever boundary_loops happens to start
    own = P.boundary_loop(F)
    return sol._dirichlet_solve(cotan_laplacian(V, F), own, _circle(V, own))


def mean_value_weights(V, F, loop):                  # Floater's weights (positive, but not the harmonic map)
    return sol._dirichlet_solve(P.parametrization_weights(V, F, kind="mean_value"), loop, _circle(V, loop))


@pytest.mark.parametrize("wrong", [uniform_weights, uniform_spacing, clockwise, open_polyline_length,
                                   mean_value_weights])
def test_tutte_embedding_wrong_answers_fail(wrong):
    r = ch11.check_tutte_embedding(wrong)
    assert not r and r.implemented and r.points < 4, str(r)
    assert "case " in r.message and "('" in r.message


def test_tutte_embedding_partial_credit_from_the_hidden_cases():
    assert ch11.check_tutte_embedding(ignores_the_given_loop)            # the visible loops start as boundary_loop
    r = ch11.check_tutte_embedding(ignores_the_given_loop, hidden=True)
    assert not r and r.cases_passed == 4 and 0 < r.points < 4 and "hidden case" in r.message


def test_tutte_embedding_uniform_spacing_is_right_only_on_regular_rims():
    r = ch11.check_tutte_embedding(uniform_spacing)
    assert 0 < r.cases_passed < r.n_cases and 0 < r.points < 4      # hemisphere and disk rims are regular
    assert "obtuse planar mesh" in r.message


# ----------------------------------------------------------------------------- lscm

def _lscm(V, F, pinned, pinned_uv, *, area_sign=-1.0, dirichlet_factor=0.5, weights="cotan"):
    """Minimize dirichlet_factor (u^T K u + v^T K v) + area_sign * A with the pins eliminated."""
    n = len(V)
    K = -(cotan_laplacian(V, F) if weights == "cotan" else uniform_laplacian(F, n_vertices=n))
    a, b = [], []
    for f in np.asarray(F):                          # boundary half-edges as their face traverses them
        for i, j in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])):
            a.append(i), b.append(j)
    a, b = np.array(a), np.array(b)
    # all directed face edges: interior ones cancel in the area, so this is the signed area
    S = sp.coo_matrix((np.r_[np.full(a.size, 0.25), np.full(a.size, -0.25)],
                       (np.r_[a, b], np.r_[n + b, n + a])), shape=(2 * n, 2 * n))
    Q = (dirichlet_factor * sp.block_diag([K, K]) + area_sign * (S + S.T)).tocsr()
    fixed = np.r_[pinned, np.asarray(pinned) + n]
    xp = np.r_[pinned_uv[:, 0], pinned_uv[:, 1]]
    free = np.setdiff1d(np.arange(2 * n), fixed)
    x = np.zeros(2 * n)
    x[fixed] = xp
    x[free] = spla.spsolve(Q[free][:, free].tocsc(), -(Q[free][:, fixed] @ xp))
    return np.column_stack([x[:n], x[n:]])


def test_the_energy_form_of_lscm_passes():          # E_D - A with the area summed over every face edge
    assert ch11.check_lscm(lambda V, F, p, puv: _lscm(V, F, p, puv), hidden=True)


def plus_area(V, F, p, puv):                         # + A: the anti-conformal (mirrored) map
    return _lscm(V, F, p, puv, area_sign=+1.0)


def no_area_term(V, F, p, puv):                      # Dirichlet energy only: v is harmonic with two equal pins
    return _lscm(V, F, p, puv, area_sign=0.0)


def forgot_the_half(V, F, p, puv):                   # (u^T K u + v^T K v) - A: 2 E_D - A
    return _lscm(V, F, p, puv, dirichlet_factor=1.0)


def uniform_dirichlet(V, F, p, puv):                 # graph Laplacian in place of the cotangent one
    return _lscm(V, F, p, puv, weights="uniform")


def pins_swapped(V, F, p, puv):                      # pinned_uv[1] given to pinned[0]
    return sol.my_lscm(V, F, p, puv[::-1])


@pytest.mark.parametrize("wrong", [plus_area, no_area_term, forgot_the_half, uniform_dirichlet, pins_swapped])
def test_lscm_wrong_answers_fail(wrong):
    r = ch11.check_lscm(wrong)
    assert not r and r.implemented and r.points < 4, str(r)
    assert "case " in r.message and "('" in r.message


def projected_to_xy(V, F, p, puv):                  # the planar LSCM formula applied to (x, y), z ignored
    return sol.my_lscm(np.asarray(V) * [1.0, 1.0, 0.0], F, p, puv)


def test_lscm_partial_credit():
    r = ch11.check_lscm(projected_to_xy)                        # right on the two planar meshes only
    assert r.cases_passed == 2 and r.n_cases == 4 and r.points == 2.0
    assert "hemisphere" in r.message and 'ch11.cases("lscm")[0]' in r.message


# ----------------------------------------------------------------------------- warm-ups

def test_count_flips_is_compared_as_an_integer():
    r = ch11.check_count_flips(lambda F, UV: sol.my_count_flips(F, UV) + 0.5)
    assert not r and "non-integer" in r.message
    r = ch11.check_count_flips(lambda F, UV: int(np.count_nonzero(sol._signed_areas(F, UV) < 0)), hidden=True)
    assert r.implemented                                          # '< 0' vs '<= 0' agree unless an area is exactly 0


def test_warm_up_hidden_cases_run():
    for ex in ch11.EXERCISES[:4]:
        r = ex.check(getattr(sol, ex.stub), hidden=True)
        assert r and r.n_cases > len(ex.cases())
