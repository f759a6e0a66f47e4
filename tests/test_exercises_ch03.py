import numpy as np

from geomlab.exercises import ch03
from geomlab.normal_estimation import fit_plane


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
