import dataclasses

import numpy as np

from geomlab.exercises import ch03
from geomlab.normal_estimation import fit_plane

from exercise_support import assert_caught, solution_module


def test_scatter_checker():
    good = lambda X: (X.mean(0), (X - X.mean(0)).T @ (X - X.mean(0)))
    assert ch03.check_centroid_and_scatter(good)
    assert not ch03.check_centroid_and_scatter(lambda X: (X.mean(0), X.T @ X))      # forgot to centre


def test_plane_normal_checker():
    assert ch03.check_plane_normal(lambda X: -fit_plane(X)[1])                     # sign is free
    largest = lambda X: np.linalg.eigh((X - X.mean(0)).T @ (X - X.mean(0)))[1][:, -1]
    r = ch03.check_plane_normal(largest)
    assert not r and "smallest eigenvalue" in r.message


def test_propagation_checker():
    def good(P, N, pairs):
        N = N.copy()
        for p, c in pairs:
            if N[p] @ N[c] < 0:
                N[c] = -N[c]
        return N

    def against_original(P, N, pairs):                # compares with the *unflipped* parent: wrong
        out = N.copy()
        for p, c in pairs:
            if N[p] @ N[c] < 0:
                out[c] = -out[c]
        return out

    assert ch03.check_propagation(good)
    assert not ch03.check_propagation(against_original)
    assert not ch03.check_propagation(lambda P, N, pairs: N)


# ----------------------------------------------------------------------------- core exercises


import scipy.sparse as sp
from scipy.sparse import csgraph
from scipy.spatial import cKDTree

sol = solution_module(3)


def wrong(r, name):
    """Implemented, failed, and the message names the case and how to get its inputs."""
    return assert_caught(r, lookup=f'ch03.cases("{name}")', printed_ok=False)


def _pca(P, k, *, which=0, centre=True, itself=True):
    _, idx = cKDTree(P).query(P, k + (0 if itself else 1))
    idx = idx if itself else idx[:, 1:]
    X = P[idx]
    Y = X - X.mean(axis=1, keepdims=True) if centre else X
    lam, vec = np.linalg.eigh(np.einsum("nki,nkj->nij", Y, Y))
    return vec[:, :, which], lam


def test_pca_normals_solution_and_wrong_answers():
    assert ch03.check_pca_normals(sol.my_pca_normals, hidden=True)

    def largest_eigenvector(P, k):
        N, lam = _pca(P, k, which=-1)
        return N, lam[:, 0] / lam.sum(1)

    def not_centred(P, k):                           # scatter about the origin, not the centroid
        N, lam = _pca(P, k, centre=False)
        return N, lam[:, 0] / lam.sum(1)

    def variation_over_the_largest(P, k):            # lambda_0 / lambda_max instead of / sum
        N, lam = _pca(P, k)
        return N, lam[:, 0] / lam[:, -1]

    def without_the_point_itself(P, k):              # the k nearest *other* points
        N, lam = _pca(P, k, itself=False)
        return N, lam[:, 0] / lam.sum(1)

    r = wrong(ch03.check_pca_normals(largest_eigenvector), "pca_normals")
    assert r.points == 0 and "off the PCA direction" in r.message
    r = wrong(ch03.check_pca_normals(not_centred), "pca_normals")
    assert r.points < 3 and "off the PCA direction" in r.message
    r = wrong(ch03.check_pca_normals(variation_over_the_largest), "pca_normals")
    assert r.points == 0 and "variation" in r.message
    r = wrong(ch03.check_pca_normals(without_the_point_itself), "pca_normals")
    assert r.points == 0 and "itself included" in r.message


def _pipeline(P, k, *, tree="mst", eps=1e-9, against_original=False, first_component_only=False):
    """Hoppe's pipeline with switches for the mistakes students make."""
    n = len(P)
    N = sol.my_pca_normals(P, k)[0]
    _, idx = cKDTree(P).query(P, k + 1)
    rows, cols = np.repeat(np.arange(n), k), idx[:, 1:].ravel()
    cost = 1.0 - np.abs(np.einsum("ij,ij->i", N[rows], N[cols])) + eps
    G = sp.coo_matrix((cost, (rows, cols)), shape=(n, n)).tocsr()
    G = G.maximum(G.T)
    T = csgraph.minimum_spanning_tree(G) if tree == "mst" else G
    T = T + T.T
    n_comp, labels = csgraph.connected_components(T, directed=False)
    out = N.copy()
    for c in range(1 if first_component_only else n_comp):
        order, pred = csgraph.breadth_first_order(T, int(np.flatnonzero(labels == c)[0]), directed=False)
        for v in order[1:]:
            parent = N[pred[v]] if against_original else out[pred[v]]
            if parent @ out[v] < 0:
                out[v] = -out[v]
    return out


def test_oriented_normals_solution_and_wrong_answers():
    assert ch03.check_oriented_normals(sol.my_oriented_normals, hidden=True)
    # _pipeline builds its tree with scipy.sparse.csgraph, which the exercise forbids (the student writes
    # the tree): caught as such; the wrong variants below are judged on their answers, with csgraph allowed
    r = ch03.check_oriented_normals(lambda P, k: _pipeline(P, k))
    assert not r and r.forbidden_calls == ("scipy.sparse.csgraph",) and r.cases_passed == r.n_cases
    check = dataclasses.replace(ch03.ORIENTED_NORMALS, forbids=()).check
    assert check(lambda P, k: -_pipeline(P, k))                               # one global sign is free

    r = wrong(ch03.check_oriented_normals(lambda P, k: sol.my_pca_normals(P, k)[0]), "oriented_normals")
    assert r.points == 0 and "against the rest" in r.message                  # PCA alone: random signs
    r = wrong(check(lambda P, k: _pipeline(P, k, tree="bfs")), "oriented_normals")
    assert 0 < r.points < 4 and not r.outcomes[5].passed                      # a BFS tree of the graph, no MST
    assert "sparse thin torus" in r.outcomes[5].label
    r = wrong(check(lambda P, k: _pipeline(P, k, against_original=True)), "oriented_normals")
    assert r.points < 4 and "against the rest" in r.message                   # compares with the unflipped parent
    r = wrong(check(lambda P, k: _pipeline(P, k, first_component_only=True)),
              "oriented_normals")
    assert 0 < r.points < 4 and "two spheres" in r.message and "component 1 of 2" in r.message
    r = wrong(check(lambda P, k: _pipeline(P, k, eps=0.0)), "oriented_normals")
    assert 0 < r.points < 4 and "box surface" in r.message                    # zero costs drop the edges


def test_oriented_normals_signs_are_free_per_component():
    case = ch03.cases("oriented_normals")[1]                                   # two spheres
    P, k = case.args
    N = sol.my_oriented_normals(P, k)
    N[250:] *= -1                                                              # flip the second sphere only
    assert ch03.ORIENTED_NORMALS.compare(N, ch03.ORIENTED_NORMALS.reference(P, k)) is None
    N[3] *= -1                                                                 # one point against its sphere
    assert "against the rest" in ch03.ORIENTED_NORMALS.compare(N, ch03.ORIENTED_NORMALS.reference(P, k))


def test_core_stubs_are_todo():
    def stub(*a):
        raise NotImplementedError
    for check in (ch03.check_pca_normals, ch03.check_oriented_normals):
        r = check(stub)
        assert not r.implemented and r.points == 0 and str(r).startswith("TODO")
