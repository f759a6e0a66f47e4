"""Chapter 1's core exercises: the reference solution passes, plausible wrong answers fail with a case named."""

import numpy as np
import pytest

from geomlab.exercises import ch01

from exercise_support import assert_caught, solution_module

sol = solution_module(1)


def failed_with_a_case(r, name):
    """A wrong answer: implemented, not passed, and the message names a case (and how to get its inputs)."""
    return assert_caught(r, lookup=f'ch01.cases("{name}")', allow_hidden=True)


# ----------------------------------------------------------------------------- csg

def _tree_values(X, S, tree, *, diff=lambda fa, fb: np.maximum(fa, -fb), grad_of_larger=False):
    """A CSG evaluator with pluggable mistakes: value and gradient of the tree."""
    if not isinstance(tree, tuple):
        D = X - S[tree, :-1]
        return (D ** 2).sum(1) - S[tree, -1] ** 2, 2 * D
    op, a, b = tree
    fa, ga = _tree_values(X, S, a, diff=diff, grad_of_larger=grad_of_larger)
    fb, gb = _tree_values(X, S, b, diff=diff, grad_of_larger=grad_of_larger)
    if op == "union":
        f = np.minimum(fa, fb)
        pick_a = (fa >= fb) if grad_of_larger else (fa <= fb)
    elif op == "intersection":
        f = np.maximum(fa, fb)
        pick_a = fa >= fb
    else:
        f = diff(fa, fb)
        pick_a = fa >= -fb
        gb = -gb
    return f, np.where(pick_a[:, None], ga, gb)


def test_csg_solution_and_wrong_answers():
    assert ch01.check_csg(sol.my_csg, hidden=True)

    def difference_without_minus(X, S, tree):       # max(f_a, f_b): intersects instead of subtracting
        f, g = _tree_values(X, S, tree, diff=np.maximum)
        return np.sign(f).astype(int), np.abs(f) / np.linalg.norm(g, axis=1)

    def distance_is_the_value(X, S, tree):           # treats the algebraic spheres as distance functions
        f, g = _tree_values(X, S, tree)
        return np.sign(f).astype(int), np.abs(f)

    def union_gradient_of_the_larger(X, S, tree):    # gradient of the wrong operand in a union
        f, g = _tree_values(X, S, tree, grad_of_larger=True)
        return np.sign(f).astype(int), np.abs(f) / np.linalg.norm(g, axis=1)

    def no_on_class(X, S, tree):                     # f <= 0 counted as inside: the surface points are lost
        f, g = _tree_values(X, S, tree)
        return np.where(f <= 0, -1, 1), np.abs(f) / np.linalg.norm(g, axis=1)

    r = failed_with_a_case(ch01.check_csg(difference_without_minus), "csg")
    assert 0 < r.points < 3 and "difference" in r.message            # unions and intersections still pass
    r = failed_with_a_case(ch01.check_csg(distance_is_the_value), "csg")
    assert "distances" in r.message and r.cases_passed == 0
    r = failed_with_a_case(ch01.check_csg(union_gradient_of_the_larger), "csg")
    assert 0 < r.points < 3 and "union" in r.message and "gradient" in r.message
    r = failed_with_a_case(ch01.check_csg(no_on_class), "csg")
    assert "classes" in r.message and r.cases_passed <= r.n_cases // 2


def test_csg_reproduce_a_fail():
    def difference_without_minus(X, S, tree):
        f, g = _tree_values(X, S, tree, diff=np.maximum)
        return np.sign(f).astype(int), np.abs(f) / np.linalg.norm(g, axis=1)

    r = ch01.check_csg(difference_without_minus)
    k = int(r.message.split('ch01.cases("csg")[')[1].split("]")[0])
    case = ch01.cases("csg")[k]
    got, expected = difference_without_minus(*case.args), ch01.CSG.reference(*case.args)
    assert not np.array_equal(got[0], expected[0]) or not np.allclose(got[1], expected[1])


# ----------------------------------------------------------------------------- knn with ties

def _dists(P, Q):
    return np.linalg.norm(Q[:, None, :] - P[None, :, :], axis=2)


def test_knn_brute_force_solution_and_wrong_answers():
    assert ch01.check_knn_brute_force(sol.my_knn_brute_force, hidden=True)

    def unstable_sort(P, Q, k):                      # np.argsort's default quicksort is not stable
        D = _dists(P, Q)
        i = np.argsort(D, axis=1)[:, :k]
        return np.take_along_axis(D, i, 1), i

    def larger_index_first(P, Q, k):                 # the opposite tie rule
        D = _dists(P, Q)
        i = np.array([np.lexsort((-np.arange(len(P)), d))[:k] for d in D])
        return np.take_along_axis(D, i, 1), i

    def squared_distances(P, Q, k):                  # forgot the square root
        D = _dists(P, Q) ** 2
        i = np.argsort(D, axis=1, kind="stable")[:, :k]
        return np.take_along_axis(D, i, 1), i

    def skips_itself(P, Q, k):                       # drops distance-0 hits, as for a k-NN graph
        D = _dists(P, Q)
        D2 = np.where(D == 0, np.inf, D)
        i = np.argsort(D2, axis=1, kind="stable")[:, :k]
        return np.take_along_axis(D, i, 1), i

    def argpartition_unsorted(P, Q, k):              # the right k points, not sorted by distance
        D = _dists(P, Q)
        i = np.argpartition(D, k - 1, axis=1)[:, :k] if k < len(P) else np.tile(np.arange(len(P)), (len(Q), 1))
        return np.take_along_axis(D, i, 1), i

    r = failed_with_a_case(ch01.check_knn_brute_force(unstable_sort), "knn_brute_force")
    assert 0 < r.points < 3 and "smaller index comes first" in r.message
    r = failed_with_a_case(ch01.check_knn_brute_force(larger_index_first), "knn_brute_force")
    assert 0 < r.points < 3 and "tied points" in r.message
    r = failed_with_a_case(ch01.check_knn_brute_force(squared_distances), "knn_brute_force")
    assert r.points == 0 and "dist differs" in r.message
    r = failed_with_a_case(ch01.check_knn_brute_force(skips_itself), "knn_brute_force")
    assert 0 < r.points < 3
    r = failed_with_a_case(ch01.check_knn_brute_force(argpartition_unsorted), "knn_brute_force")
    assert r.points < 3


def test_knn_brute_force_cases_have_ties():
    """The tie rule is exercised: some visible case has equal distances inside the k nearest."""
    tied = 0
    for c in ch01.cases("knn_brute_force"):
        d, _ = ch01.KNN_BRUTE_FORCE.reference(*c.args)
        tied += int(np.sum(np.diff(d, axis=1) == 0))
    assert tied > 20


def test_warm_up_knn_compares_indices_as_integers():
    r = ch01.check_knn(lambda P, q, k: np.argsort(np.linalg.norm(P - q, axis=1))[:k] + 0.5)
    assert not r and "non-integer" in r.message


@pytest.mark.parametrize("name", ["csg", "knn_brute_force"])
def test_core_stub_is_todo(name):
    def stub(*a):
        raise NotImplementedError
    r = getattr(ch01, f"check_{name}")(stub)
    assert not r.implemented and r.points == 0
