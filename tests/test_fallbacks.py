"""The optional accelerators and their fallbacks give the same answers.

Runs in both passes of ``python3 course.py test``: normally (numba installed: the
compiled Dijkstra/SLF-LLL kernels and the compiled LDL^T of geomlab.sparse_ldl) and
with the accelerators hidden (``-p hide_accelerators``: scipy's ``splu`` and
the pure-Python/numpy graph searches), at the sizes where the accelerated path
is normally chosen.  The answers are checked against independent references
(scipy.sparse.csgraph, the linear system's residual, great-circle distances).
"""
from __future__ import annotations

import importlib.util
import os

import numpy as np
import pytest
from scipy.sparse import csgraph

from geomlab import data, meshgen
from geomlab.geodesics import graphs
from geomlab.geodesics.heat import HeatSolver
from geomlab.linalg import SPDSolver
from geomlab.smoothing import ImplicitSmoother

HIDDEN = os.environ.get("GEOMLAB_ACCELERATORS_HIDDEN") == "1"


def test_the_pass_is_what_it_says():
    if HIDDEN:
        for m in ("numba", "llvmlite"):
            with pytest.raises(ImportError):
                __import__(m)
        assert not graphs._numba_available()
    else:
        found = {m: importlib.util.find_spec(m) is not None for m in ("numba",)}
        if not all(found.values()):
            pytest.skip(f"accelerators not installed ({found}): only the hidden pass applies")
        assert graphs._numba_available()


def test_spd_solver_backend_and_residual():
    rng = np.random.default_rng(0)
    V, F = data.load("scan")
    X = ImplicitSmoother(V, F, dt=1e-4)
    A = X._solver.A
    assert X._solver.backend == ("scipy-splu" if HIDDEN else "ldl")
    B = rng.standard_normal((A.shape[0], 3))
    Y = X._solver.solve(B)
    assert np.linalg.norm(A @ Y - B) <= 1e-10 * np.linalg.norm(B)


def test_implicit_smoothing_on_the_scan():
    V, F = data.load("scan")
    s = ImplicitSmoother(V, F, dt=1e-5)
    Y = s.run(V, iterations=3)
    assert Y.shape == V.shape and np.all(np.isfinite(Y))
    # smoothing shrinks the (noisy) surface a little and keeps it where it was
    assert np.linalg.norm(Y - V, axis=1).max() < 0.05
    assert np.abs(Y.mean(axis=0) - V.mean(axis=0)).max() < 0.01
    # one step is the solution of (M - dt L_w) y = M x on the free vertices
    y1 = s.step(V)
    op = s.op
    A = s._solver.A
    rhs = op.m[op.free, None] * V[op.free] + s.dt * (s._Wfc @ V[op.fixed])
    assert np.linalg.norm(A @ y1[op.free] - rhs) <= 1e-9 * np.linalg.norm(rhs)


def test_heat_method_on_a_sphere():
    V, F = meshgen.icosphere(5)                                 # 10 242 vertices
    V = V / np.linalg.norm(V, axis=1, keepdims=True)
    h = HeatSolver(V, F)
    assert h.backend == ("scipy-splu" if HIDDEN else "ldl")
    d = h.distance([0])
    exact = np.arccos(np.clip(V @ V[0], -1.0, 1.0))
    assert d[0] == pytest.approx(0.0, abs=1e-12)
    assert np.abs(d - exact).max() < 0.05 * np.pi


@pytest.mark.parametrize("search", ["dijkstra", "slf_lll"])
def test_graph_search_at_the_compiled_size(search):
    V, F = meshgen.icosphere(6)                                 # 40 962 nodes
    M = graphs.geodesic_graph(V, F).graph
    N = M.shape[0]
    pure = ("heap", "frontier") if search == "dijkstra" else ("deque", "batch")
    chosen = graphs._pick_method("auto", pure, N)
    assert chosen == (pure[1] if HIDDEN else "compiled")
    # with numba the kernels are compiled at every size (cached on disk), without it heap/deque on small graphs
    assert graphs._pick_method("auto", pure, 10) == (pure[0] if HIDDEN else "compiled")
    if HIDDEN:
        with pytest.raises(ValueError, match="numba"):
            graphs._pick_method("compiled", pure, N)
    fn = graphs.dijkstra_graph if search == "dijkstra" else graphs.slf_lll_graph
    src = [0, N // 2]
    d = fn(M, src, method="auto")
    ref = csgraph.dijkstra(M, directed=True, indices=src).min(axis=0)
    np.testing.assert_allclose(d, ref, rtol=1e-12, atol=1e-12)


def test_fast_marching_kernel_on_a_sphere():
    """Fast marching runs its compiled kernels when numba is there (at every size) and the
    interpreted ones without it; both against great circles on a 20k-face sphere."""
    from geomlab.geodesics.fast_marching import FastMarching
    V, F = meshgen.icosphere(5)
    V = V / np.linalg.norm(V, axis=1, keepdims=True)
    fm = FastMarching(V, F)
    assert fm.method == ("python" if HIDDEN else "compiled")
    assert FastMarching(*meshgen.icosphere(1)).method == fm.method          # the size does not matter
    d = fm.distance([0])
    exact = np.arccos(np.clip(V @ V[0], -1.0, 1.0))
    assert d[0] == 0.0
    assert np.abs(d - exact).max() < 0.02 * np.pi
    if HIDDEN:
        with pytest.raises(ValueError, match="numba"):
            FastMarching(V, F, method="compiled")
