"""Chapter 9's core checkers catch plausible wrong answers, give partial credit and name the case.

The reference solutions (``instructor/solutions/ch09.py``) are the starting point of
each wrong answer: one typical mistake is put into a correct assembly.
"""

import numpy as np
import pytest
import scipy.sparse as sp

from geomlab.exercises import ch09

from exercise_support import solution_module


sol = solution_module(9)


def _cot(a, b):
    return np.einsum("ij,ij->i", a, b) / np.linalg.norm(np.cross(a, b), axis=1)


def _face_cotangents(V, F):
    """(rows, cols, half-cotangents) of the three corners of every face, one direction."""
    V, F = np.asarray(V, float), np.asarray(F)
    rows, cols, vals = [], [], []
    for c in range(3):
        o, a, b = F[:, c], F[:, (c + 1) % 3], F[:, (c + 2) % 3]
        rows.append(a), cols.append(b), vals.append(0.5 * _cot(V[a] - V[o], V[b] - V[o]))
    return np.concatenate(rows), np.concatenate(cols), np.concatenate(vals)


def _with_diagonal(W):
    return (W - sp.diags(np.asarray(W.sum(axis=1)).ravel())).tocsr()


# ----------------------------------------------------------------------------- cotan_laplacian

def forgot_the_half(V, F):
    return 2 * sol.my_cotan_laplacian(V, F)


def wrong_sign(V, F):                       # positive semi-definite: the diagonal made positive
    return -sol.my_cotan_laplacian(V, F)


def dense_result(V, F):
    return sol.my_cotan_laplacian(V, F).toarray()


def no_diagonal(V, F):                      # off-diagonal weights only
    L = sol.my_cotan_laplacian(V, F).tolil()
    L.setdiag(0)
    return L.tocsr()


def assigned_not_summed(V, F):              # W[a, b] = w overwrites the other face's cotangent
    n = len(V)
    r, c, w = _face_cotangents(V, F)
    W = sp.lil_matrix((n, n))
    for a, b, x in zip(r, c, w):
        W[a, b] = x
        W[b, a] = x
    return _with_diagonal(W.tocsr())


def boundary_edge_doubled(V, F):            # "every edge has two cotangents": a boundary edge's one counted twice
    n = len(V)
    r, c, w = _face_cotangents(V, F)
    W = sp.coo_matrix((np.r_[w, w], (np.r_[r, c], np.r_[c, r])), shape=(n, n)).tocsr()
    once = sp.coo_matrix((np.ones(2 * len(r)), (np.r_[r, c], np.r_[c, r])), shape=(n, n)).tocsr()
    W = W + W.multiply(once == 1)
    return _with_diagonal(W)


@pytest.mark.parametrize("wrong", [forgot_the_half, wrong_sign, dense_result, no_diagonal,
                                   assigned_not_summed, boundary_edge_doubled])
def test_cotan_laplacian_wrong_answers_fail(wrong):
    r = ch09.check_cotan_laplacian(wrong)
    assert not r and r.implemented and r.points < r.max_points, str(r)
    assert "case " in r.message and "('" in r.message            # names the case
    if wrong is dense_result:
        assert "scipy.sparse" in r.message


def test_cotan_laplacian_partial_credit():
    r = ch09.check_cotan_laplacian(boundary_edge_doubled)        # right on the closed meshes only
    assert 0 < r.cases_passed < r.n_cases and 0 < r.points < 4
    assert "disk" in r.message and 'ch09.cases("cotan_laplacian")[2]' in r.message


# ----------------------------------------------------------------------------- mass_matrix

def _face_areas(V, F):
    V, F = np.asarray(V, float), np.asarray(F)
    return 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)


def forgot_the_third(V, F):
    return sp.diags(np.bincount(np.asarray(F).ravel(), np.repeat(_face_areas(V, F), 3), len(V))).tocsr()


def parallelogram_areas(V, F):              # |cross| without the 1/2
    return 2 * sol.my_mass_matrix(V, F)


def mixed_voronoi(V, F):                    # the other lumping (Meyer et al., §8); the exercise asks for barycentric
    V, F = np.asarray(V, float), np.asarray(F)
    A = _face_areas(V, F)
    m = np.zeros(len(V))
    P = [V[F[:, k]] for k in range(3)]
    cot = [_cot(P[(k + 1) % 3] - P[k], P[(k + 2) % 3] - P[k]) for k in range(3)]   # angle at corner k
    obtuse = np.stack(cot, 1) < 0
    for k in range(3):
        i, j, l = k, (k + 1) % 3, (k + 2) % 3
        vor = (np.sum((P[j] - P[i]) ** 2, 1) * cot[l] + np.sum((P[l] - P[i]) ** 2, 1) * cot[j]) / 8
        a = np.where(obtuse[:, i], A / 2, np.where(obtuse.any(1), A / 4, vor))
        np.add.at(m, F[:, i], a)
    return sp.diags(m).tocsr()


def sized_by_faces(V, F):                   # n = F.max() + 1 misses vertices no face uses
    F = np.asarray(F)
    return sol.my_mass_matrix(V[: F.max() + 1], F)


def dense_mass(V, F):
    return sol.my_mass_matrix(V, F).toarray()


@pytest.mark.parametrize("wrong", [forgot_the_third, parallelogram_areas, mixed_voronoi, dense_mass])
def test_mass_matrix_wrong_answers_fail(wrong):
    r = ch09.check_mass_matrix(wrong)
    assert not r and r.implemented and r.points < r.max_points, str(r)
    assert "case " in r.message


def test_mass_matrix_unused_vertex_only_in_the_graded_run():
    assert ch09.check_mass_matrix(sized_by_faces)                 # the visible meshes use every vertex
    r = ch09.check_mass_matrix(sized_by_faces, hidden=True)
    assert not r and 0 < r.points < 3 and "hidden case" in r.message and "shape" in r.message
    assert r.cases_passed == r.n_cases - 1


def test_mixed_voronoi_areas_are_a_valid_lumping_but_not_this_one():
    V, F = ch09.cases("mass_matrix")[0].args
    assert np.isclose(mixed_voronoi(V, F).sum(), sol.my_mass_matrix(V, F).sum(), rtol=1e-12)   # same total area
    assert not ch09.check_mass_matrix(mixed_voronoi)
