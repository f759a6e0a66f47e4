"""The nine neighbourhood relations of a triangle mesh (§2.3.3).

:class:`Adjacency` builds compressed (CSR) tables once, in
:math:`O(m \\log m)`, and then answers each query in :math:`O(k)` for ``k``
returned elements by slicing ``indices[indptr[i]:indptr[i+1]]``.

======  ====================================================  ==============
query   returns                                               matrix shape
======  ====================================================  ==============
``vv``  vertices sharing an edge with vertex ``i``            (n, n)
``ve``  edges incident to vertex ``i``                        (n, e)
``vf``  faces incident to vertex ``i``                        (n, m)
``ev``  the two endpoints of edge ``i``                       (e, n)
``ee``  edges sharing an endpoint with edge ``i``             (e, e)
``ef``  faces incident to edge ``i`` (1 on the boundary)      (e, m)
``fv``  the three vertices of face ``i`` (CCW)                (m, n)
``fe``  the three edges of face ``i``                         (m, e)
``ff``  faces sharing an edge with face ``i``                 (m, m)
======  ====================================================  ==============

Edges are numbered as in :func:`geomlab.mesh.edges` (sorted unique pairs).
Results are sorted by index, except ``fv``/``fe``, which follow the face's
corner order; for the *cyclically ordered* one-ring use
:meth:`geomlab.halfedge.HalfEdgeMesh.one_ring`.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from ._validate import as_choice, as_faces, as_index, as_nonnegative_int
from .mesh import edge_map

__all__ = ["Adjacency", "RELATIONS"]

RELATIONS = ("vv", "ve", "vf", "ev", "ee", "ef", "fv", "fe", "ff")


def _csr(rows, cols, shape) -> sp.csr_matrix:
    A = sp.csr_matrix((np.ones(rows.size, dtype=np.int8), (rows, cols)), shape=shape)
    A.sum_duplicates()
    A.data[:] = 1
    A.sort_indices()
    return A


class Adjacency:
    """All nine neighbourhood relations of a triangle mesh (§2.3.3).

    Parameters
    ----------
    F : (m, 3) array_like of int
        Triangles (any connectivity: non-manifold meshes are fine).
    n_vertices : int, optional
        Number of vertices ``n`` (default ``F.max() + 1``); vertices that no
        face references get empty neighbourhoods.

    Attributes
    ----------
    F : (m, 3) int64
    E : (e, 2) int64
        Edges, as :func:`geomlab.mesh.edges`.
    FE : (m, 3) int64
        Edge of face ``f`` between corners ``k`` and ``k + 1``.

    Notes
    -----
    Incidence matrices :math:`A_{VE}, A_{VF}, A_{EF}` are built from the edge
    map; the others are products or transposes, e.g.
    :math:`A_{VV} = A_{VE} A_{VE}^T - \\mathrm{diag}`,
    :math:`A_{FF} = A_{EF}^T A_{EF} - \\mathrm{diag}`.

    References
    ----------
    M. Botsch et al., *Polygon Mesh Processing*, AK Peters 2010, §2.1.

    Examples
    --------
    >>> adj = Adjacency([[0, 1, 2], [0, 2, 3]])
    >>> adj.vv(0).tolist(), adj.ef(adj.edge_index(0, 2)).tolist(), adj.ff(0).tolist()
    ([1, 2, 3], [0, 1], [1])
    """

    def __init__(self, F, *, n_vertices=None):
        F = as_faces(F)
        n_ref = int(F.max()) + 1
        if n_vertices is None:
            n = n_ref
        else:
            n = as_nonnegative_int(n_vertices, name="n_vertices", minimum=n_ref)
        self.F = F
        self.n_vertices, self.n_faces = n, F.shape[0]
        E, fe = edge_map(F)
        self.E, self.FE = E, fe
        self.n_edges = E.shape[0]
        m, e = self.n_faces, self.n_edges
        ve = _csr(E.ravel(), np.repeat(np.arange(e), 2), (n, e))
        vf = _csr(F.ravel(), np.repeat(np.arange(m), 3), (n, m))
        ef = _csr(fe.ravel(), np.repeat(np.arange(m), 3), (e, m))

        def strip(A):
            A = A.tocsr()
            A.setdiag(0)
            A.eliminate_zeros()
            A.data[:] = 1
            A.sort_indices()
            return A.astype(np.int8)

        vv = strip(ve.astype(np.int32) @ ve.T.astype(np.int32))
        ee = strip(ve.T.astype(np.int32) @ ve.astype(np.int32))
        ff = strip(ef.T.astype(np.int32) @ ef.astype(np.int32))
        fv = sp.csr_matrix((np.ones(3 * m, dtype=np.int8), F.ravel(), 3 * np.arange(m + 1)), shape=(m, n))
        fe_m = sp.csr_matrix((np.ones(3 * m, dtype=np.int8), fe.ravel(), 3 * np.arange(m + 1)), shape=(m, e))
        ev = sp.csr_matrix((np.ones(2 * e, dtype=np.int8), E.ravel(), 2 * np.arange(e + 1)), shape=(e, n))
        self._M = dict(vv=vv, ve=ve, vf=vf, ev=ev, ee=ee, ef=ef, fv=fv, fe=fe_m,
                       ff=ff)
        self._size = dict(v=n, e=e, f=m)
        # cache CSR arrays as int64 for O(k) slicing
        self._ptr = {k: M.indptr.astype(np.int64) for k, M in self._M.items()}
        self._idx = {k: M.indices.astype(np.int64) for k, M in self._M.items()}

    # ------------------------------------------------------------------ queries
    def query(self, relation: str, i) -> np.ndarray:
        """Elements related to element ``i`` by ``relation`` (one of :data:`RELATIONS`), O(k).

        Returns
        -------
        (k,) ndarray of int64
        """
        relation = as_choice(relation, RELATIONS, name="relation")
        i = as_index(i, self._size[relation[0]], name="i")
        p = self._ptr[relation]
        return self._idx[relation][p[i]:p[i + 1]]

    def vv(self, i):
        """Vertices adjacent to vertex ``i`` (sorted)."""
        return self.query("vv", i)

    def ve(self, i):
        """Edges incident to vertex ``i`` (sorted)."""
        return self.query("ve", i)

    def vf(self, i):
        """Faces incident to vertex ``i`` (sorted)."""
        return self.query("vf", i)

    def ev(self, i):
        """Endpoints of edge ``i`` (``E[i]``)."""
        return self.query("ev", i)

    def ee(self, i):
        """Edges sharing an endpoint with edge ``i`` (sorted, excluding ``i``)."""
        return self.query("ee", i)

    def ef(self, i):
        """Faces incident to edge ``i`` (sorted; one face for a boundary edge)."""
        return self.query("ef", i)

    def fv(self, i):
        """Vertices of face ``i`` (CCW corner order, ``F[i]``)."""
        return self.query("fv", i)

    def fe(self, i):
        """Edges of face ``i`` (``FE[i]``: corner 0-1, 1-2, 2-0)."""
        return self.query("fe", i)

    def ff(self, i):
        """Faces sharing an edge with face ``i`` (sorted)."""
        return self.query("ff", i)

    def matrix(self, relation: str) -> sp.csr_matrix:
        """The relation as a 0/1 sparse matrix (CSR, int8), shapes in the module table.

        Examples
        --------
        >>> Adjacency([[0, 1, 2]]).matrix("vv").toarray().tolist()
        [[0, 1, 1], [1, 0, 1], [1, 1, 0]]
        """
        relation = as_choice(relation, RELATIONS, name="relation")
        return self._M[relation].copy()

    def degree(self) -> np.ndarray:
        """Vertex degrees (number of incident edges, §2.1.2), shape (n,)."""
        return np.diff(self._ptr["vv"])

    def edge_index(self, a, b) -> int:
        """Index of the edge joining vertices ``a`` and ``b`` (ValueError if none)."""
        a = as_index(a, self.n_vertices, name="a")
        b = as_index(b, self.n_vertices, name="b")
        lo, hi = min(a, b), max(a, b)
        p = self._ptr["ve"]
        cand = self._idx["ve"][p[lo]:p[lo + 1]]
        hit = cand[self.E[cand, 1] == hi] if lo != hi else cand[:0]
        if hit.size == 0:
            raise ValueError(f"({a}, {b}): vertices {a} and {b} are not joined by an edge")
        return int(hit[0])
