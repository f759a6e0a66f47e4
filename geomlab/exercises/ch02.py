"""Exercise checkers for chapter 2 (meshes): Euler characteristic, boundary loops, one-ring, edges.

Each ``check_…`` runs the student's function on several meshes and compares
with :mod:`geomlab.mesh`; it returns a :class:`~geomlab.exercises.CheckResult`
(prints PASS / TODO / FAIL) and never raises for a wrong student function.

Examples
--------
>>> from geomlab.mesh import euler_characteristic
>>> bool(check_euler_characteristic(euler_characteristic))
True
"""
from __future__ import annotations

import numpy as np

from .. import meshgen
from ..adjacency import Adjacency
from ..mesh import boundary_loops, edges, euler_characteristic
from ._checker import Case, check_function

__all__ = ["check_euler_characteristic", "check_boundary_loop_count", "check_one_ring", "check_edges"]


def _meshes():
    _, Fs = meshgen.icosphere(1)
    _, Ft = meshgen.torus(n_major=10, n_minor=6)
    _, Fd = meshgen.disk(2, 8)
    _, Fh = meshgen.defect_hole(1)
    _, Fm = meshgen.mobius(12, 2)
    # two components with unreferenced vertices in between
    Fu = np.concatenate([Fs, Ft + Fs.max() + 4])
    # annulus: a disk with its centre fan removed (two boundary loops)
    Fa = Fd[~np.any(Fd == 0, axis=1)]
    return {"icosphere (chi 2)": Fs, "torus (chi 0)": Ft, "disk (1 loop)": Fd,
            "sphere with a hole": Fh, "Möbius strip": Fm, "sphere + torus, unused vertices": Fu,
            "annulus (2 loops)": Fa}


def _int_compare(got, expected):
    try:
        g = int(got)
    except Exception:
        return f"returned {type(got).__name__}; expected an int"
    if g != got:
        return f"returned {got!r}, which is not an integer"
    return None if g == expected else f"is {g}, expected {expected}"


def check_euler_characteristic(student):
    """Check ``student(F) -> int`` computing :math:`\\chi = v - e + f` (§2.1.8).

    ``v`` counts only the vertices that appear in ``F``.
    """
    cases = [Case(k, (F,)) for k, F in _meshes().items()]
    return check_function(student, euler_characteristic, cases, name="euler_characteristic",
                          compare=_int_compare)


def _n_loops(F):
    return len(boundary_loops(F))


def check_boundary_loop_count(student):
    """Check ``student(F) -> int``, the number of boundary loops ``b`` (§2.1.2, §2.1.8)."""
    M = _meshes()
    cases = [Case(k, (M[k],)) for k in ("icosphere (chi 2)", "disk (1 loop)", "annulus (2 loops)",
                                        "sphere with a hole", "Möbius strip", "torus (chi 0)")]
    return check_function(student, _n_loops, cases, name="boundary_loop_count", compare=_int_compare)


def _vv(F, v):
    return Adjacency(F).vv(v)


def _set_compare(got, expected):
    try:
        g = np.asarray(got).astype(np.int64).ravel()
    except Exception:
        return f"returned {type(got).__name__}; expected an array of vertex indices"
    if g.size != np.unique(g).size:
        return f"{sorted(g.tolist())} contains a vertex twice"
    if sorted(g.tolist()) != sorted(np.asarray(expected).tolist()):
        return f"is {sorted(g.tolist())}, expected (in any order) {sorted(np.asarray(expected).tolist())}"
    return None


def check_one_ring(student):
    """Check ``student(F, v) -> array`` of the neighbours of ``v`` (any order) (§2.3.3, VV)."""
    M = _meshes()
    cases = [Case("icosphere, vertex 0 (valence 5)", (M["icosphere (chi 2)"], 0)),
             Case("icosphere, vertex 20 (valence 6)", (M["icosphere (chi 2)"], 20)),
             Case("disk, centre vertex", (M["disk (1 loop)"], 0)),
             Case("disk, boundary vertex", (M["disk (1 loop)"], int(M["disk (1 loop)"].max()))),
             Case("torus, vertex 7", (M["torus (chi 0)"], 7))]
    return check_function(student, _vv, cases, name="one_ring", compare=_set_compare)


def _edges_compare(got, expected):
    try:
        g = np.asarray(got)
    except Exception:
        return f"returned {type(got).__name__}; expected an (e, 2) array"
    if g.shape != expected.shape:
        return f"has shape {g.shape}, expected {expected.shape}"
    return None if np.array_equal(g, expected) else "differs (rows must be (i, j) with i < j, sorted, unique)"


def check_edges(student):
    """Check ``student(F) -> (e, 2)`` unique sorted edges ``i < j`` in lexicographic order (§2.1.3)."""
    M = _meshes()
    cases = [Case(k, (M[k],)) for k in ("disk (1 loop)", "icosphere (chi 2)", "Möbius strip")]
    return check_function(student, edges, cases, name="edges", compare=_edges_compare)
