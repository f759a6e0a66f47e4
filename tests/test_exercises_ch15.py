"""Chapter 15's core exercises catch plausible wrong answers, with partial credit and a named case."""
from __future__ import annotations

import heapq

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from geomlab.exercises import ch15
from geomlab.laplacian import cotan_laplacian, mass_matrix

from exercise_support import assert_caught, solution_module


SOL = solution_module(15)


# ----------------------------------------------------------------------------- dijkstra

def _graph(V, F, unit=False):
    E = np.unique(np.sort(np.vstack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0)
    w = np.ones(len(E)) if unit else np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
    nb = [[] for _ in range(len(V))]
    for (i, j), l in zip(E.tolist(), w.tolist()):
        nb[i].append((j, l))
        nb[j].append((i, l))
    return nb


def _heap_dijkstra(nb, sources, n):
    d = np.full(n, np.inf)
    heap = [(0.0, int(s)) for s in sources]
    for s in sources:
        d[int(s)] = 0.0
    while heap:
        du, u = heapq.heappop(heap)
        if du > d[u]:
            continue
        for v, l in nb[u]:
            if du + l < d[v]:
                d[v] = du + l
                heapq.heappush(heap, (d[v], v))
    return d


def dijkstra_hop_count(V, F, sources):
    """Forgot the edge lengths: every arc has length 1 (breadth-first hop count)."""
    return _heap_dijkstra(_graph(V, F, unit=True), sources, len(V))


def dijkstra_first_source_only(V, F, sources):
    """Uses only the first source."""
    return _heap_dijkstra(_graph(V, F), sources[:1], len(V))


def dijkstra_big_number_for_unreachable(V, F, sources):
    """Unreached vertices get 1e9 instead of inf."""
    d = _heap_dijkstra(_graph(V, F), sources, len(V))
    return np.where(np.isfinite(d), d, 1e9)


def dijkstra_fifo_queue(V, F, sources):
    """A FIFO queue, each node expanded once when first reached: the breadth-first order, not the cheapest first."""
    nb, n = _graph(V, F), len(V)
    d = np.full(n, np.inf)
    queue = list(dict.fromkeys(int(s) for s in sources))
    d[queue] = 0.0
    seen = set(queue)
    while queue:
        u = queue.pop(0)
        for v, l in nb[u]:
            d[v] = min(d[v], d[u] + l)
            if v not in seen:
                seen.add(v)
                queue.append(v)
    return d


def dijkstra_chord(V, F, sources):
    """The straight-line (chord) distance to the nearest source instead of a graph distance."""
    V = np.asarray(V, float)
    return np.min(np.linalg.norm(V[:, None, :] - V[np.asarray(sources)][None], axis=2), axis=1)


def dijkstra_calls_geomlab(V, F, sources):
    """Hands in geomlab's own Dijkstra through another name."""
    from geomlab.geodesics import dijkstra as d
    return d(V, F, list(sources))


@pytest.mark.parametrize("wrong,partial", [
    (dijkstra_hop_count, False), (dijkstra_first_source_only, True),
    (dijkstra_big_number_for_unreachable, True), (dijkstra_fifo_queue, None), (dijkstra_chord, None)])
def test_dijkstra_wrong_answers_fail(wrong, partial):
    r = ch15.check_dijkstra(wrong, hidden=True)
    assert_caught(r, partial=partial)


def test_dijkstra_partial_credit_names_a_reproducible_case():
    r = ch15.check_dijkstra(dijkstra_first_source_only)
    assert_caught(r, partial=True)
    assert 'ch15.cases("dijkstra")[1]' in r.message          # the torus with two sources
    V, F, s = ch15.cases("dijkstra")[1].args
    assert np.abs(dijkstra_first_source_only(V, F, s) - ch15.DIJKSTRA.reference(V, F, s)).max() > 0.1


def test_dijkstra_fifo_is_caught_on_a_visible_case():
    r = ch15.check_dijkstra(dijkstra_fifo_queue)
    assert not r and r.cases_passed < r.n_cases


def test_dijkstra_reference_through_an_alias_is_forbidden():
    r = ch15.check_dijkstra(dijkstra_calls_geomlab)
    assert not r and r.points == 0 and "geomlab.geodesics.graphs.dijkstra" in r.forbidden_calls
    assert r.cases_passed == r.n_cases                       # right answers; the call is what fails


# ----------------------------------------------------------------------------- heat method

def _heat(V, F, sources, *, t_power=2, mass="barycentric", div_sign=-1.0, normalise=True, shift="min",
          pin="source"):
    V, F = np.asarray(V, float), np.asarray(F)
    n = len(V)
    E = np.unique(np.sort(np.vstack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0)
    t = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1).mean() ** t_power
    L = cotan_laplacian(V, F)
    M = mass_matrix(V, F, kind=mass)
    delta = np.zeros(n)
    delta[np.asarray(sources)] = 1.0
    u = spla.spsolve((M - t * L).tocsc(), delta)
    G, area = SOL._hat_gradients(V, F)
    g = sum(u[F[:, c], None] * G[c] for c in range(3))
    X = -g / np.linalg.norm(g, axis=1, keepdims=True) if normalise else -g
    div = np.zeros(n)
    for c in range(3):
        np.add.at(div, F[:, c], div_sign * area * np.einsum("ij,ij->i", G[c], X))
    p = int(sources[0]) if pin == "source" else 0
    free = np.arange(n) != p
    phi = np.zeros(n)
    phi[free] = spla.spsolve(sp.csc_matrix(L)[free][:, free], div[free])
    if shift == "min":
        return phi - phi[np.asarray(sources)].min()
    if shift == "mean":
        return phi - phi[np.asarray(sources)].mean()
    return phi


HEAT_WRONG = {
    "t = h instead of h^2": dict(t_power=1),
    "mixed Voronoi mass instead of barycentric": dict(mass="mixed"),
    "divergence with the wrong sign": dict(div_sign=1.0),
    "gradient not normalised (X = -grad u)": dict(normalise=False),
    "shift by the mean over the sources": dict(shift="mean"),
}


@pytest.mark.parametrize("label", list(HEAT_WRONG))
def test_heat_method_wrong_answers_fail(label):
    r = ch15.check_heat_method(lambda V, F, s: _heat(V, F, s, **HEAT_WRONG[label]), hidden=True)
    assert_caught(r)


def test_heat_method_unshifted_solution_gets_partial_credit():
    """Pinned at vertex 0 and never shifted: right only where the source is vertex 0."""
    r = ch15.check_heat_method(lambda V, F, s: _heat(V, F, s, pin="zero", shift=None))
    assert_caught(r, partial=True)
    assert r.outcomes[0].passed and not r.outcomes[1].passed
    assert 'ch15.cases("heat_method")[1]' in r.message


def test_heat_method_shift_by_mean_is_right_for_one_source():
    r = ch15.check_heat_method(lambda V, F, s: _heat(V, F, s, shift="mean"))
    assert_caught(r, partial=True)                          # the ellipsoid has two sources


def test_heat_method_reference_is_forbidden_even_when_thrown_away():
    from geomlab.geodesics.heat import HeatSolver

    def sneaky(V, F, s):
        HeatSolver(V, F)                                      # built, never used
        return SOL.my_heat_method(V, F, s)

    r = ch15.check_heat_method(sneaky)
    assert not r and r.points == 0 and "geomlab.geodesics.heat.HeatSolver" in r.forbidden_calls


def test_heat_method_tolerance_is_far_below_a_wrong_convention():
    """The solution is within 1e-8 of the reference (relative); the smallest wrong convention is >= 1e-3 off."""
    for case in ch15.cases("heat_method", hidden=True):
        e = ch15.HEAT_METHOD.reference(*case.args)
        scale = np.abs(e).max()
        assert np.abs(SOL.my_heat_method(*case.args) - e).max() < 1e-7 * scale, case.label
    V, F, s = ch15.cases("heat_method")[0].args
    e = ch15.HEAT_METHOD.reference(V, F, s)
    for label, kw in HEAT_WRONG.items():
        if label.startswith("shift"):
            continue
        assert np.abs(_heat(V, F, s, **kw) - e).max() > 1e-3 * np.abs(e).max(), label


# ----------------------------------------------------------------------------- warm-ups

def test_warm_ups_keep_their_behaviour():
    assert ch15.check_heat_normalize_gradient(SOL.my_heat_normalize_gradient)
    assert ch15.check_fmm_update(SOL.my_fmm_update)
    assert ch15.check_window_distance(SOL.my_window_distance)
    with np.errstate(invalid="ignore"):                                    # the naive answer's 0/0
        r = ch15.check_heat_normalize_gradient(lambda G: -G / np.linalg.norm(G, axis=1, keepdims=True))
    assert not r and r.implemented and "zero rows" in r.message            # NaN on zero rows
    r = ch15.check_fmm_update(lambda a, b, TA, TB: np.minimum(TA + np.linalg.norm(a, axis=1),
                                                             TB + np.linalg.norm(b, axis=1)))
    assert not r and 0 < r.cases_passed < r.n_cases                        # the fallback alone
    r = ch15.check_window_distance(lambda x, b0, b1, d0, d1, sigma: SOL.my_window_distance(x, b0, b1, d0, d1, 0.0))
    assert not r and 0 < r.cases_passed < r.n_cases                        # forgot sigma
