"""Chapter 13 exercises: plausible wrong answers to the core exercises fail, with a case named.

The reference solutions pass (``tests/test_exercise_registry.py``); here each
core exercise gets the mistakes a student is likely to make, and a function
right on some cases only earns partial credit.
"""

import numpy as np
import pytest

from geomlab import splines
from geomlab.exercises import ch13

from exercise_support import assert_caught, solution_module

sol = solution_module(13)

pytestmark = pytest.mark.filterwarnings("ignore::RuntimeWarning")   # the wrong answers divide by zero


def _fails(result, *, partial=False):
    """Caught; ``partial=True``: right on some cases only."""
    return assert_caught(result, partial=True if partial else None)


def _last_nonempty(U, p, n):
    return max(k for k in range(p, n) if U[k] < U[k + 1])


def _de_boor_with(P, U, p, t, *, span, denominator=1, upward=False):
    """de Boor with a pluggable span rule, alpha denominator offset and update order."""
    P, U, t = np.asarray(P, float), np.asarray(U, float), np.atleast_1d(np.asarray(t, float))
    out = []
    for x in t:
        k = span(U, p, len(P), x)
        d = [P[k - p + j].copy() for j in range(p + 1)]
        for r in range(1, p + 1):
            js = range(r, p + 1) if upward else range(p, r - 1, -1)
            for j in js:
                i = k - p + j
                den = U[i + p - r + denominator] - U[i]
                a = (x - U[i]) / den
                d[j] = (1 - a) * d[j - 1] + a * d[j]
        out.append(d[p])
    return np.array(out)


def _good_span(U, p, n, x):
    return min(int(np.searchsorted(U, x, side="right")) - 1, _last_nonempty(U, p, n))


# ----------------------------------------------------------------------------- de Boor

def test_de_boor_solution_and_plain_loop_pass():
    assert ch13.check_de_boor(sol.my_de_boor, hidden=True)
    assert ch13.check_de_boor(lambda P, U, p, t: _de_boor_with(P, U, p, t, span=_good_span), hidden=True)


def test_de_boor_span_without_the_minus_one():
    r = ch13.check_de_boor(lambda P, U, p, t: _de_boor_with(
        P, U, p, t, span=lambda U, p, n, x: min(int(np.searchsorted(U, x, side="right")), n - 1)))
    _fails(r)


def test_de_boor_no_rule_at_the_end_of_the_domain():
    # searchsorted - 1 without the last-non-empty-span rule: t = u_n indexes past the control points
    def no_end_rule(P, U, p, t):
        return _de_boor_with(P, U, p, t, span=lambda U, p, n, x: int(np.searchsorted(U, x, side="right")) - 1)
    r = _fails(ch13.check_de_boor(no_end_rule))
    assert "case 1 of 4" in r.message and "IndexError" in r.message
    g = _fails(ch13.check_de_boor(no_end_rule, hidden=True), partial=True)   # right where t < u_n
    assert g.cases_passed == 1


def test_de_boor_wrong_alpha_denominator():
    r = _fails(ch13.check_de_boor(lambda P, U, p, t: _de_boor_with(P, U, p, t, span=_good_span, denominator=0)))
    assert 'ch13.cases("de_boor")[' in r.message        # large inputs: says how to get them


def test_de_boor_updates_in_the_wrong_order():
    # upward j overwrites d_{i-1}^{r-1} before it is used: right for p <= 1 only
    r = _fails(ch13.check_de_boor(lambda P, U, p, t: _de_boor_with(P, U, p, t, span=_good_span, upward=True)),
               partial=True)
    assert r.outcomes[3].passed and not r.outcomes[0].passed       # the linear case passes


def test_de_boor_ignoring_the_knots():
    # de Casteljau on all control points: a Bezier curve, not the B-spline
    def bezier_instead(P, U, p, t):
        P = np.asarray(P, float)
        x = (np.asarray(t) - U[p]) / (U[len(P)] - U[p])
        b = np.repeat(P[None], len(x), axis=0)
        while b.shape[1] > 1:
            b = (1 - x)[:, None, None] * b[:, :-1] + x[:, None, None] * b[:, 1:]
        return b[:, 0]
    _fails(ch13.check_de_boor(bezier_instead))


def test_de_boor_reference_is_caught_through_the_basis():
    r = ch13.check_de_boor(lambda P, U, p, t: splines.bspline_basis(U, p, t) @ np.asarray(P))
    assert not r and r.points == 0 and "geomlab.splines.bspline_basis" in r.forbidden_calls
    assert r.cases_passed == r.n_cases                            # right answers, forbidden route


# ----------------------------------------------------------------------------- Boehm insertion

def test_boehm_knots_appended_unsorted():
    def appended(P, U, p, new):
        Q, _ = sol.my_boehm_insertion(P, U, p, new)
        return Q, np.append(U, new)
    r = _fails(ch13.check_boehm_insertion(appended))
    assert "knots_new differs" in r.message


def test_boehm_span_found_once_in_the_old_knots():
    def stale_span(P, U, p, new):
        P, U0 = np.asarray(P, float), np.asarray(U, float)
        U = U0.copy()
        for u in np.asarray(new, float):
            k = min(int(np.searchsorted(U0, u, side="right")) - 1, _last_nonempty(U0, p, len(U0) - p - 1))
            Q = np.vstack([P[:k - p + 1]] + [((1 - (u - U[i]) / (U[i + p] - U[i])) * P[i - 1]
                                              + (u - U[i]) / (U[i + p] - U[i]) * P[i])[None]
                                             for i in range(k - p + 1, k + 1)] + [P[k:]])
            P, U = Q, np.sort(np.r_[U, u])
        return P, U
    r = _fails(ch13.check_boehm_insertion(stale_span, hidden=True), partial=True)
    assert r.outcomes[6].passed                                    # a single new knot: right
    assert "changes the curve" in r.message


def test_boehm_wrong_denominator():
    def wrong_a(P, U, p, new):
        P, U = np.asarray(P, float), np.asarray(U, float)
        for u in np.asarray(new, float):
            n = len(P)
            k = min(int(np.searchsorted(U, u, side="right")) - 1, _last_nonempty(U, p, n))
            mid = [(1 - (u - U[i]) / (U[i + p + 1] - U[i])) * P[i - 1] + (u - U[i]) / (U[i + p + 1] - U[i]) * P[i]
                   for i in range(k - p + 1, k + 1)]
            P = np.vstack([P[:k - p + 1], np.array(mid).reshape(-1, P.shape[1]), P[k:]])
            U = np.insert(U, k + 1, u)
        return P, U
    r = _fails(ch13.check_boehm_insertion(wrong_a))
    assert "changes the curve" in r.message


def test_boehm_no_rule_at_the_end_of_the_domain():
    def no_end_rule(P, U, p, new):
        P, U = np.asarray(P, float), np.asarray(U, float)
        for u in np.asarray(new, float):
            k = int(np.searchsorted(U, u, side="right")) - 1
            mid = [(1 - (u - U[i]) / (U[i + p] - U[i])) * P[i - 1] + (u - U[i]) / (U[i + p] - U[i]) * P[i]
                   for i in range(k - p + 1, k + 1)]
            P = np.vstack([P[:k - p + 1], np.array(mid), P[k:]])
            U = np.insert(U, k + 1, u)
        return P, U
    r = _fails(ch13.check_boehm_insertion(no_end_rule), partial=True)
    assert not r.outcomes[3].passed and "case 4 of 4" in r.message   # clamping inserts u_n


def test_boehm_with_geomlab_insert_knot_is_caught():
    def loop(P, U, p, new):
        for u in new:
            P, U = splines.insert_knot(P, U, p, u)
        return P, U
    r = ch13.check_boehm_insertion(loop)
    assert not r and r.forbidden_calls == ("geomlab.splines.insert_knot",) and r.points == 0


def test_boehm_result_not_a_pair():
    r = _fails(ch13.check_boehm_insertion(lambda P, U, p, new: sol.my_boehm_insertion(P, U, p, new)[0]))
    assert "expected a tuple" in r.message


@pytest.mark.parametrize("name", ["bernstein", "de_casteljau", "cox_de_boor", "insert_knot"])
def test_warm_up_solutions_pass_hidden_cases(name):
    r = getattr(ch13, f"check_{name}")(getattr(sol, f"my_{name}"), hidden=True)
    assert r and r.points == r.max_points
