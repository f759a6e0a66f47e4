"""Compile the numba kernels once, into numba's on-disk cache (run by ``course.py`` after installing).

The compiled kernels (graph searches, fast marching, exact geodesics, intrinsic Delaunay flips,
the discrete geodesic graph, PCA normals, the sparse LDL^T factorization, real and complex,
the mesh components and boundary loops) are built with ``numba.njit(cache=True)``: the first call on a machine compiles
them (about half a minute in all on 2 cores) and every later process loads them from the cache in
about a second.  Running this once at set-up time keeps that half minute out of the first
notebook that needs a kernel, so that every notebook stays within its 30 s budget.

    python -m geomlab.warmup

Without numba (a base install) there is nothing to compile and it says so.  It uses tiny meshes
and forces ``method="compiled"``, so it checks nothing but that the kernels compile.
"""
from __future__ import annotations

import importlib.util
import sys
import time


def _factorize_once(V, F):
    """Order, analyse, factorize and solve ``I - L`` (L the cotangent Laplacian: SPD) with the compiled kernels."""
    import numpy as np
    import scipy.sparse as sp
    from .laplacian import cotan_laplacian
    from .sparse_ldl import SymbolicLDL, ldl_factorize
    from .linalg import SPDSolver
    A = (sp.identity(len(V), format="csr") - cotan_laplacian(V, F)).tocsr()
    SPDSolver(A)                                    # its compiled symmetry test
    return ldl_factorize(A, SymbolicLDL(A, method="compiled")).solve(np.ones(len(V)))


def warm_up(log=print) -> list[str]:
    """Call every numba-backed routine once with ``method="compiled"``; returns the names compiled.

    Returns an empty list when numba is not installed.

    Examples
    --------
    >>> isinstance(warm_up(log=lambda *a, **k: None), list)
    True
    """
    if importlib.util.find_spec("numba") is None:
        log("numba is not installed: nothing to compile (the pure-Python kernels are used)")
        return []
    from . import meshgen
    from .geodesics import ExactGeodesics, dijkstra, slf_lll
    from .geodesics.dgg import DiscreteGeodesicGraph
    from .geodesics.fast_marching import FastMarching
    from .intrinsic import intrinsic_delaunay
    from .normal_estimation import pca_normals
    from .parametrization import lscm

    V, F = meshgen.icosphere(1)
    Vd, Fd = meshgen.disk(4, 12)                    # obtuse angles: the unfolding kernel runs too
    steps = {
        "dijkstra": lambda: dijkstra(V, F, 0, method="compiled"),
        "slf_lll": lambda: slf_lll(V, F, 0, method="compiled"),
        "fast marching": lambda: FastMarching(Vd, Fd, method="compiled").distance(0),
        "exact geodesics": lambda: ExactGeodesics(V, F, method="compiled").propagate([0]),
        "intrinsic Delaunay": lambda: intrinsic_delaunay(V, F, method="compiled"),
        "discrete geodesic graph": lambda: DiscreteGeodesicGraph(V, F, eps=0.1, method="compiled"),
        "PCA normals": lambda: pca_normals(V, k=6),
        "sparse LDL^T": lambda: _factorize_once(V, F),
        # the complex (Hermitian) LDL^H, the union-find components and the boundary-loop walk
        "LSCM": lambda: lscm(*meshgen.hemisphere(8, 3)),
    }
    done = []
    for name, step in steps.items():
        t = time.perf_counter()
        step()
        done.append(name)
        log(f"  {name}: {time.perf_counter() - t:.1f} s", flush=True)
    return done


if __name__ == "__main__":
    print("compiling the numba kernels into the cache (once per machine)", flush=True)
    warm_up()
    sys.exit(0)
