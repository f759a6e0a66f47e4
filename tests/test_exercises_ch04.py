"""Chapter 4's core exercises: the reference solutions pass, plausible wrong answers fail with a case named."""

import numpy as np
import pytest

from geomlab.exercises import ch04

from exercise_support import assert_caught, solution_module

sol = solution_module(4)


def wrong(r, name):
    """Implemented, failed, and the message names the case and how to get its inputs."""
    return assert_caught(r, lookup=f'ch04.cases("{name}")')


# ----------------------------------------------------------------------------- marching squares

_JOIN = {5: [(0, 1), (2, 3)], 10: [(3, 0), (1, 2)]}          # the saddles resolved the other way


def _ms(values, level, *, saddle="separate", midpoint=False, inside=np.less, drop_case=None, swap_xy=False):
    """Marching squares with switches for the mistakes students make."""
    A = np.asarray(values, float)
    f = [A[:-1, :-1], A[1:, :-1], A[1:, 1:], A[:-1, 1:]]
    case = sum(inside(f[c], level).astype(int) << c for c in range(4))
    centre_inside = (f[0] + f[1] + f[2] + f[3]) / 4 < level

    def crossing(cells, e):
        a, b = sol._CORNERS[e], sol._CORNERS[(e + 1) % 4]
        fa, fb = f[e][tuple(cells.T)], f[(e + 1) % 4][tuple(cells.T)]
        t = np.full(len(cells), 0.5) if midpoint else (level - fa) / (fb - fa)
        return cells + a + t[:, None] * (b - a)

    segs = []
    for c in range(1, 15):
        if c == drop_case:
            continue
        cells = np.argwhere(case == c)
        if c in (5, 10) and saddle != "separate":
            join = np.ones(len(cells), bool) if saddle == "join" else centre_inside[tuple(cells.T)]
            groups = [(cells[~join], sol._TABLE[c]), (cells[join], _JOIN[c])]
        else:
            groups = [(cells, sol._TABLE[c])]
        for cl, pairs in groups:
            for e0, e1 in pairs:
                segs.append(np.stack([crossing(cl, e0), crossing(cl, e1)], axis=1))
    S = np.concatenate(segs) if segs else np.zeros((0, 2, 2))
    return S[:, :, ::-1] if swap_xy else S


def test_marching_squares_solution_passes_in_any_order_and_direction():
    assert ch04.check_marching_squares(sol.my_marching_squares, hidden=True)
    rng = np.random.default_rng(1)

    def shuffled(values, level):
        S = sol.my_marching_squares(values, level)
        S = S[rng.permutation(len(S))]
        flip = rng.random(len(S)) < 0.5
        S[flip] = S[flip, ::-1]
        return S

    assert ch04.check_marching_squares(shuffled, hidden=True)
    assert ch04.check_marching_squares(lambda v, l: _ms(v, l), hidden=True)


def test_marching_squares_wrong_answers():
    r = wrong(ch04.check_marching_squares(lambda v, l: _ms(v, l, saddle="centre")), "marching_squares")
    assert 0 < r.points < 4 and "saddle" in r.message                 # the cell-centre rule is another rule
    r = wrong(ch04.check_marching_squares(lambda v, l: _ms(v, l, saddle="join")), "marching_squares")
    assert 0 < r.points < 4 and "case 5" in r.message and "saddle" in r.message
    r = wrong(ch04.check_marching_squares(lambda v, l: _ms(v, l, midpoint=True)), "marching_squares")
    assert r.points < 4 and "not in the reference" in r.message
    r = wrong(ch04.check_marching_squares(lambda v, l: _ms(v, l, inside=np.less_equal)), "marching_squares")
    assert 0 < r.points < 4 and not r.outcomes[6].passed and "exactly at the level" in r.outcomes[6].label
    r = wrong(ch04.check_marching_squares(lambda v, l: _ms(v, l, drop_case=9)), "marching_squares")
    assert 0 < r.points < 4 and "misses" in r.message and "case 9" in r.message
    r = wrong(ch04.check_marching_squares(lambda v, l: _ms(v, l, swap_xy=True)), "marching_squares")
    assert 0 < r.points < 4                                           # symmetric grids still pass
    r = wrong(ch04.check_marching_squares(lambda v, l: np.concatenate([_ms(v, l)] * 2)), "marching_squares")
    assert "times" in r.message


def test_marching_squares_cases_cover_all_16_cases_and_both_saddles():
    seen = set()
    for c in ch04.cases("marching_squares"):
        A, level = c.args
        f = [A[:-1, :-1], A[1:, :-1], A[1:, 1:], A[:-1, 1:]]
        seen |= set(np.unique(sum((f[k] < level).astype(int) << k for k in range(4))).tolist())
    assert seen == set(range(16))


# ----------------------------------------------------------------------------- RBF fit

def _rbf(P, N, eps, *, poly=True, constant=True, kernel=lambda r: r ** 3, signs=(1.0, -1.0), interleave=True):
    P, N = np.asarray(P, float), np.asarray(N, float)
    d = P.shape[1]
    parts = [P, P + signs[0] * eps * N, P + signs[1] * eps * N]
    C = np.stack(parts, 1).reshape(-1, d) if interleave else np.concatenate(parts)
    target = np.tile([0.0, eps, -eps], len(P)) if interleave else np.repeat([0.0, eps, -eps], len(P))
    Phi = kernel(np.linalg.norm(C[:, None] - C[None], axis=2))
    if not poly:
        return np.linalg.solve(Phi, target), np.zeros(d + 1)
    Q = np.c_[np.ones(len(C)), C] if constant else C
    m = Q.shape[1]
    sol_ = np.linalg.lstsq(np.block([[Phi, Q], [Q.T, np.zeros((m, m))]]), np.r_[target, np.zeros(m)], rcond=None)[0]
    a = sol_[len(C):] if constant else np.r_[0.0, sol_[len(C):]]
    return sol_[:len(C)], a


def test_rbf_fit_solution_and_wrong_answers():
    assert ch04.check_rbf_fit(sol.my_rbf_fit, hidden=True)
    assert ch04.check_rbf_fit(lambda P, N, e: _rbf(P, N, e), hidden=True)

    r = wrong(ch04.check_rbf_fit(lambda P, N, e: _rbf(P, N, e, poly=False)), "rbf_fit")
    assert r.points == 0 and "side conditions" in r.message            # Phi w = d alone
    r = wrong(ch04.check_rbf_fit(lambda P, N, e: _rbf(P, N, e, signs=(-1.0, 1.0))), "rbf_fit")
    assert r.points == 0                                               # +eps and -eps swapped
    r = wrong(ch04.check_rbf_fit(lambda P, N, e: _rbf(P, N, e, kernel=lambda r: r)), "rbf_fit")
    assert r.points < 3 and "kernel r^3" in r.message                 # the biharmonic kernel r
    r = wrong(ch04.check_rbf_fit(lambda P, N, e: _rbf(P, N, e, interleave=False)), "rbf_fit")
    assert r.points < 3 and "interleaved" in r.message                # centres in three blocks
    r = wrong(ch04.check_rbf_fit(lambda P, N, e: _rbf(P, N, e, constant=False)), "rbf_fit")
    assert r.points < 3                                               # no constant term a_0


@pytest.mark.parametrize("name", ["marching_squares", "rbf_fit"])
def test_core_stub_is_todo(name):
    def stub(*a):
        raise NotImplementedError
    r = getattr(ch04, f"check_{name}")(stub)
    assert not r.implemented and r.points == 0 and str(r).startswith("TODO")
