r"""Sparse :math:`LDL^T` factorization of a symmetric positive definite matrix, compiled by numba.

Complex Hermitian positive definite matrices are factorized as :math:`LDL^H` by the same kernels
(``conjugate`` is the identity on reals; :math:`D` stays real): :func:`geomlab.parametrization.lscm`
solves its :math:`n \times n` complex system so instead of the real :math:`2n \times 2n` one.

The direct solver behind :class:`geomlab.linalg.SPDSolver` (implicit smoothing, fairing,
deformation, parametrization, the heat method), and the one that lets the heat method (§15.4.4)
factorize its two or three matrices from **one** ordering and **one** symbolic analysis.  Three
steps, each a plain-Python function over arrays (readable, and run interpreted by the tests) that
:func:`geomlab.accel.compiled` compiles:

1. **Ordering**: a permutation :math:`P` that keeps the factor of :math:`PAP^T` sparse.
   Approximate minimum degree (:func:`geomlab.minimum_degree.minimum_degree`) always, and, when
   the factorization is heavy, also :func:`nested_dissection`; the one with fewer flops is kept.
   Automatic nested dissection by level structures (George & Liu 1981,
   §8.2): a breadth-first search from a pseudo-peripheral vertex, its middle level (only the
   vertices that touch the next level) is a separator that is numbered last, and the two sides
   are ordered the same way, recursively.  On a surface mesh a level is a closed curve of about
   :math:`\sqrt{n}` vertices, so the factor has :math:`O(n \log n)` entries.
2. **Symbolic analysis** (:class:`SymbolicLDL`): the elimination tree and the column counts of
   :math:`L` (Davis 2005, ``ldl_symbolic``).  It depends on the sparsity pattern only, and is
   reused by every matrix with that pattern (``M - tL`` and ``-L + \epsilon M`` share it); a
   principal submatrix reuses the ordering (:meth:`SymbolicLDL.submatrix`: eliminating a subset
   of the vertices in the same order cannot create more fill).
3. **Numeric factorization** (:func:`ldl_factorize`), up-looking: row :math:`k` of :math:`L` is
   the solution of a sparse triangular system whose pattern is the reach of row :math:`k` of
   :math:`A` in the elimination tree; :math:`d_k = a_{kk} - \sum_j l_{kj}^2 d_j`.  The matrix is
   positive definite exactly when every :math:`d_k > 0`; the first :math:`d_k \le 16\varepsilon\,a_{kk}`
   stops the factorization and names the pivot (such a pivot has no correct digit; a singular
   semidefinite matrix, such as a Laplacian without constraints, leaves a last pivot of rounding
   size, of either sign, instead of 0 — usually caught, not always, as by any Cholesky).

Solving :math:`Ax = b` is then :math:`x = P^T L^{-T} D^{-1} L^{-1} P b` (:meth:`LDLFactor.solve`).

References
----------
.. [1] T. A. Davis, "Algorithm 849: A concise sparse Cholesky factorization package",
   ACM Trans. Math. Softw. 31(4), 587-591, 2005.
.. [2] A. George and J. W. H. Liu, *Computer Solution of Large Sparse Positive Definite
   Systems*, Prentice-Hall, 1981 (§8.2, automatic nested dissection).
.. [3] T. A. Davis, *Direct Methods for Sparse Linear Systems*, SIAM, 2006 (ch. 4).
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .accel import compiled, runs_interpreted
from .minimum_degree import minimum_degree, symmetric_adjacency

__all__ = ["nested_dissection", "SymbolicLDL", "LDLFactor", "ldl_factorize", "canonical_csr", "NotPositiveDefinite"]

#: a pivot d_k <= PIVOT_RTOL * a_kk is refused (not positive definite, or singular to working precision)
PIVOT_RTOL = 16 * np.finfo(float).eps

#: nested dissection is tried as well when minimum degree leaves more multiply-adds per row than this.
#: Its search costs about 2.4 us per row and can save up to half of the numeric factorization
#: (about 0.7 GFlop/s here), so it pays from some 3400 flops per row: icosphere(6) (8100 per row,
#: 3.3e8 -> 1.4e8 flops); not on irregular scans (~1000) or LSCM's two coupled copies of a
#: mesh (bunny 3500 per row, where minimum degree is also the better order: 2.4e8 against 3.9e8)
TRY_DISSECTION_FLOPS_PER_ROW = 4000

#: sets of at most this many vertices are not split further (their order is the given one)
LEAF_SIZE = 8
#: a separator level leaves at least this fraction of the set on each side
BALANCE = 0.3


# --------------------------------------------------------------------------------------------
# 1. ordering
# --------------------------------------------------------------------------------------------

def _nested_dissection(n, adj_ptr, adj_idx, leaf, balance):
    """Elimination order (``order[k]`` = the vertex eliminated k-th) of the graph ``adj``.

    Every set to be ordered is a slice ``nodes[lo:hi]`` that will take the positions
    ``lo..hi-1`` of the order; a stack holds the slices still to split.
    """
    order = np.empty(n, dtype=np.int64)
    nodes = np.arange(n, dtype=np.int64)
    tmp = np.empty(n, dtype=np.int64)
    member = np.full(n, -1, dtype=np.int64)
    seen = np.full(n, -1, dtype=np.int64)
    level = np.zeros(n, dtype=np.int64)
    queue = np.empty(n, dtype=np.int64)
    lcount = np.zeros(n + 2, dtype=np.int64)
    ucount = np.zeros(n + 2, dtype=np.int64)
    stack = np.empty(2 * n + 2, dtype=np.int64)
    top = 0
    if n > 0:
        stack[0], stack[1] = 0, n
        top = 2
    stamp = 0
    bfs_stamp = 0
    while top > 0:
        top -= 2
        lo, hi = stack[top], stack[top + 1]
        size = hi - lo
        if size <= leaf:
            for i in range(lo, hi):
                order[i] = nodes[i]
            continue
        stamp += 1
        for i in range(lo, hi):
            member[nodes[i]] = stamp
        # breadth-first searches inside the set (member == stamp): the first from nodes[lo], then
        # from the last vertex reached (a pseudo-peripheral vertex) while the depth grows
        start = nodes[lo]
        depth = -1
        count = 0
        for sweep in range(5):
            bfs_stamp += 1
            queue[0] = start
            seen[start] = bfs_stamp
            level[start] = 0
            head, count = 0, 1
            while head < count:
                v = queue[head]
                head += 1
                for p in range(adj_ptr[v], adj_ptr[v + 1]):
                    w = adj_idx[p]
                    if member[w] == stamp and seen[w] != bfs_stamp:
                        seen[w] = bfs_stamp
                        level[w] = level[v] + 1
                        queue[count] = w
                        count += 1
            last = level[queue[count - 1]]
            if count < size or last <= depth:              # disconnected, or no deeper: keep these levels
                break
            depth = last
            start = queue[count - 1]
        if count < size:
            # the set is disconnected: the component reached, then the rest (no separator needed)
            a, b = lo, lo + count
            for i in range(lo, hi):
                v = nodes[i]
                if seen[v] == bfs_stamp:
                    tmp[a] = v
                    a += 1
                else:
                    tmp[b] = v
                    b += 1
            for i in range(lo, hi):
                nodes[i] = tmp[i]
            stack[top], stack[top + 1] = lo, lo + count
            stack[top + 2], stack[top + 3] = lo + count, hi
            top += 4
            continue
        depth = last
        if depth < 2:                                            # (nearly) a clique: nothing to dissect
            for i in range(lo, hi):
                order[i] = nodes[i]
            continue
        # separator level m in 1..depth-1: of the levels that leave at least ``balance`` of the
        # vertices on either side, the one whose separator is smallest (the median level when none does)
        for lv in range(depth + 2):
            lcount[lv] = 0
            ucount[lv] = 0
        for i in range(size):
            v = queue[i]
            lcount[level[v] + 1] += 1
            for p in range(adj_ptr[v], adj_ptr[v + 1]):       # does v touch the next level?
                w = adj_idx[p]
                if member[w] == stamp and level[w] == level[v] + 1:
                    ucount[level[v]] += 1
                    break
        for lv in range(depth + 1):
            lcount[lv + 1] += lcount[lv]                     # lcount[lv] = vertices on levels < lv
        m = -1
        best = size + 1
        best_skew = size + 1
        for lv in range(1, depth):
            below = lcount[lv]
            above = size - lcount[lv + 1]
            width = ucount[lv]                               # the separator that level lv gives
            if below >= balance * size and above >= balance * size:
                skew = abs(below - above)                    # ties: the more balanced level
                if width < best or (width == best and skew < best_skew):
                    best = width
                    best_skew = skew
                    m = lv
        if m < 0:
            m = 1
            while m < depth - 1 and 2 * lcount[m + 1] < size:
                m += 1
        # separator: level-m vertices with a neighbour on level m + 1; the other level-m ones join side A
        a, b = lo, 0
        s = 0
        for i in range(size):
            v = queue[i]
            lv = level[v]
            if lv < m:
                tmp[a] = v
                a += 1
            elif lv == m:
                touches = False
                for p in range(adj_ptr[v], adj_ptr[v + 1]):
                    w = adj_idx[p]
                    if member[w] == stamp and level[w] == m + 1:
                        touches = True
                        break
                if touches:
                    s += 1
                    order[hi - s] = v
                else:
                    tmp[a] = v
                    a += 1
        b = a
        for i in range(size):
            v = queue[i]
            if level[v] > m:
                tmp[b] = v
                b += 1
        for i in range(lo, b):
            nodes[i] = tmp[i]
        for i in range(hi - s, hi):
            nodes[i] = order[i]
        stack[top], stack[top + 1] = lo, a
        stack[top + 2], stack[top + 3] = a, b
        top += 4
    return order


def nested_dissection(A, *, leaf_size: int = LEAF_SIZE, balance: float = BALANCE, method: str = "auto") -> np.ndarray:
    """Fill-reducing elimination order of the symmetric pattern of ``A``.

    Parameters
    ----------
    A : (n, n) sparse matrix; only its pattern (of ``A + A^T``) is used.
    leaf_size : int, keyword-only
        Sets of at most this many vertices keep their order.
    method : {"auto", "compiled", "python"}, keyword-only
        ``"python"`` runs the plain-Python kernel (slow; for reading and testing).

    Returns
    -------
    order : (n,) ndarray of int64, a permutation; ``order[k]`` is the row eliminated k-th.

    Examples
    --------
    >>> import scipy.sparse as sp
    >>> path = sp.diags([1.0, 2.0, 1.0], [-1, 0, 1], shape=(7, 7))     # the path 0-1-...-6
    >>> order = nested_dissection(path, leaf_size=1, method="python")
    >>> sorted(order.tolist()) == list(range(7)), int(order[-1])        # a middle vertex is last
    (True, 3)
    """
    n = A.shape[0]
    ptr, idx = symmetric_adjacency(A, method=method)
    kernel = _nested_dissection if runs_interpreted(method) else compiled(_nested_dissection)
    return kernel(n, ptr, idx, int(leaf_size), float(balance))


# --------------------------------------------------------------------------------------------
# 2. symbolic analysis
# --------------------------------------------------------------------------------------------

def _etree_counts(n, Bp, Bi):
    """Elimination tree and column counts of ``L`` (Davis's ``ldl_symbolic``).

    ``Bp, Bi``: the rows of the lower triangle of the permuted matrix (row k holds the
    columns j <= k).  Returns ``parent`` (-1 at a root) and ``Lp`` (column pointers of L).
    """
    parent = np.full(n, -1, dtype=np.int64)
    flag = np.empty(n, dtype=np.int64)
    counts = np.zeros(n, dtype=np.int64)
    for k in range(n):
        flag[k] = k
        for p in range(Bp[k], Bp[k + 1]):
            i = Bi[p]
            while i < k and flag[i] != k:                # walk up from i to the root of its subtree
                if parent[i] == -1:
                    parent[i] = k
                counts[i] += 1                           # l_ki is an entry of column i
                flag[i] = k
                i = parent[i]
    Lp = np.zeros(n + 1, dtype=np.int64)
    for k in range(n):
        Lp[k + 1] = Lp[k] + counts[k]
    return parent, Lp


def _permuted_lower(n, indptr, indices, inverse):
    """Pattern of the lower triangle of ``P A P^T`` by rows, and where each entry comes from.

    Entry ``(r, c)`` of ``A`` (position ``q`` of its CSR arrays) goes to row
    ``max(inverse[r], inverse[c])``; of each symmetric pair only the one with
    ``inverse[c] <= inverse[r]`` is kept.  Returns ``Bp, Bi, source`` with ``B.data = A.data[source]``.
    """
    counts = np.zeros(n + 1, dtype=np.int64)
    for r in range(n):
        for q in range(indptr[r], indptr[r + 1]):
            if inverse[indices[q]] <= inverse[r]:
                counts[inverse[r] + 1] += 1
    for k in range(n):
        counts[k + 1] += counts[k]
    Bp = counts.copy()
    Bi = np.empty(Bp[n], dtype=np.int64)
    source = np.empty(Bp[n], dtype=np.int64)
    fill = counts[:n].copy()
    for r in range(n):
        k = inverse[r]
        for q in range(indptr[r], indptr[r + 1]):
            j = inverse[indices[q]]
            if j <= k:
                Bi[fill[k]] = j
                source[fill[k]] = q
                fill[k] += 1
    return Bp, Bi, source


class SymbolicLDL:
    """Ordering and symbolic analysis of a symmetric sparsity pattern, shared by its matrices.

    Parameters
    ----------
    A : (n, n) sparse matrix with a symmetric pattern (canonical CSR is kept as is).
    order : (n,) array of int, keyword-only
        An elimination order to use.  By default: :func:`geomlab.minimum_degree.minimum_degree`,
        and :func:`nested_dissection` as well when the factorization is heavy
        (``flops > TRY_DISSECTION_FLOPS_PER_ROW * n``); the one with fewer flops is kept.
    method : {"auto", "compiled", "python"}, keyword-only

    Attributes
    ----------
    n : int
    order : (n,) int64, ``order[k]`` is the row eliminated k-th.
    ordering : {"minimum degree", "nested dissection", "given"}
    nnz_L : int, entries of the strictly lower factor ``L``.
    flops : float, multiply-adds of the numeric factorization, ``sum_j c_j (c_j + 3) / 2``.

    Examples
    --------
    >>> import scipy.sparse as sp
    >>> A = sp.diags([-1.0, 4.0, -1.0], [-1, 0, 1], shape=(6, 6), format="csr")
    >>> S = SymbolicLDL(A, method="python")
    >>> S.nnz_L <= 2 * 5                                   # a path: little fill
    True
    >>> x = ldl_factorize(A, S, method="python").solve(np.ones(6))
    >>> bool(np.allclose(A @ x, 1.0))
    True
    """

    def __init__(self, A, *, order=None, method: str = "auto"):
        A = canonical_csr(A)
        n = A.shape[0]
        self.n = n
        self.method = method
        self._indptr, self._indices = A.indptr, A.indices
        if order is None:
            # approximate minimum degree first; nested dissection too when the factorization is
            # heavy enough (flops per row) for its better separators to pay for the search
            self.ordering = "minimum degree"
            best = _symbolic(A, minimum_degree(A, method=method), method)
            if best[-1] > TRY_DISSECTION_FLOPS_PER_ROW * max(n, 1):
                other = _symbolic(A, nested_dissection(A, method=method), method)
                if other[-1] < best[-1]:
                    best, self.ordering = other, "nested dissection"
        else:
            order = np.asarray(order, dtype=np.int64)
            if order.shape != (n,) or not np.array_equal(np.sort(order), np.arange(n)):
                raise ValueError(f"order: expected a permutation of 0..{n - 1}, got an array of shape {order.shape}")
            self.ordering = "given"
            best = _symbolic(A, order, method)
        self.order, self._Bp, self._Bi, self._source, self._parent, self._Lp, self.flops = best
        self.nnz_L = int(self._Lp[-1])

    def matches(self, A) -> bool:
        """Whether the canonical CSR matrix ``A`` has exactly the analysed pattern."""
        return (A.shape == (self.n, self.n) and np.array_equal(A.indptr, self._indptr)
                and np.array_equal(A.indices, self._indices))

    def submatrix(self, keep, A_sub) -> "SymbolicLDL":
        """Analysis of the principal submatrix ``A_sub = A[keep][:, keep]``, in the induced order.

        Eliminating a subset of the vertices in the order they had can only lose fill (the
        filled graph of the submatrix is a subgraph of the filled graph), so no new ordering
        is computed.
        """
        keep = np.asarray(keep, dtype=np.int64)
        position = np.full(self.n, -1, dtype=np.int64)
        position[keep] = np.arange(len(keep))
        sub = position[self.order]
        return SymbolicLDL(A_sub, order=sub[sub >= 0], method=self.method)


def _symbolic(A, order, method):
    """``(order, Bp, Bi, source, parent, Lp, flops)``: the permuted pattern, elimination tree and
    column pointers of ``L`` for the canonical CSR ``A`` in the elimination ``order``."""
    n = A.shape[0]
    python = runs_interpreted(method)
    inverse = np.empty(n, dtype=np.int64)
    inverse[order] = np.arange(n)
    k_perm = _permuted_lower if python else compiled(_permuted_lower)
    k_tree = _etree_counts if python else compiled(_etree_counts)
    Bp, Bi, source = k_perm(n, A.indptr.astype(np.int64, copy=False), A.indices.astype(np.int64, copy=False), inverse)
    parent, Lp = k_tree(n, Bp, Bi)
    counts = np.diff(Lp)
    return order, Bp, Bi, source, parent, Lp, float(np.sum(counts * (counts + 3.0) / 2.0))


def canonical_csr(A):
    """``A`` as a float64 (complex128 if complex) CSR matrix in canonical form (sorted indices, no
    duplicates); a copy only when it was not canonical.  Raises ValueError if ``A`` is not square."""
    if not (isinstance(A, sp.csr_matrix) and A.dtype in (np.float64, np.complex128)):
        A = sp.csr_matrix(A)
        A = A.astype(np.complex128 if np.iscomplexobj(A.data) else np.float64, copy=False)
    if A.shape[0] != A.shape[1]:
        raise ValueError(f"A: expected a square matrix, got shape {A.shape}")
    if not A.has_canonical_format:
        A = A.copy()
        A.sum_duplicates()
    return A


# --------------------------------------------------------------------------------------------
# 3. numeric factorization and solves
# --------------------------------------------------------------------------------------------

def _ldl_numeric(n, Bp, Bi, Bx, Lp, parent, Li, Lx, D, pivot_rtol):
    """Up-looking numeric LDL^H (Davis's ``ldl_numeric``); returns n, or the first k with
    ``d_k <= pivot_rtol * a_kk`` (not positive definite, or singular up to rounding).

    Real symmetric or complex Hermitian ``B`` (``conjugate`` is the identity on reals): row k
    of ``L`` solves ``L_11 D y = A[:k, k]``, the conjugate of the stored row k of the lower
    triangle, so ``l_kj = conj(y_j) / d_j`` and ``d_k = a_kk - sum_j l_kj y_j`` (real).
    """
    Y = np.zeros(n, dtype=Bx.dtype)
    pattern = np.empty(n, dtype=np.int64)
    flag = np.empty(n, dtype=np.int64)
    filled = np.zeros(n, dtype=np.int64)
    for k in range(n):
        top = n
        flag[k] = k
        akk = 0.0
        for p in range(Bp[k], Bp[k + 1]):
            i = Bi[p]
            Y[i] += Bx[p].conjugate()                   # scatter column k of A (rows <= k)
            if i == k:
                akk += Bx[p].real
            length = 0
            while i < k and flag[i] != k:               # the path from i towards k in the tree
                pattern[length] = i
                length += 1
                flag[i] = k
                i = parent[i]
            while length > 0:                           # pattern[top:] is a topological order
                top -= 1
                length -= 1
                pattern[top] = pattern[length]
        d = Y[k].real
        Y[k] = 0.0
        for t in range(top, n):
            i = pattern[t]
            yi = Y[i]
            Y[i] = 0.0
            end = Lp[i] + filled[i]
            for p in range(Lp[i], end):
                Y[Li[p]] -= Lx[p] * yi
            l_ki = yi.conjugate() / D[i]
            d -= (l_ki * yi).real
            Li[end] = k
            Lx[end] = l_ki
            filled[i] += 1
        D[k] = d
        if not d > pivot_rtol * abs(akk):
            return k
    return n


def _ldl_solve(n, Lp, Li, Lx, D, order, B):
    """``X = A^{-1} B`` for ``B`` of shape (n, m), from the factor of ``P A P^T``, one column at a time.

    ``B`` has the dtype of the result (complex when ``L`` or the right-hand side is complex)."""
    m = B.shape[1]
    out = np.empty_like(B)
    x = np.empty_like(B[:, 0])
    for c in range(m):
        for k in range(n):
            x[k] = B[order[k], c]                        # x = P b
        for j in range(n):                               # L y = x  (unit lower, by columns)
            xj = x[j]
            if xj != 0:                                  # a sparse b (a heat source) touches few columns
                for p in range(Lp[j], Lp[j + 1]):
                    x[Li[p]] -= Lx[p] * xj
        for j in range(n):                               # D z = y
            x[j] /= D[j]
        for j in range(n - 1, -1, -1):                   # L^H w = z
            s = x[j]
            for p in range(Lp[j], Lp[j + 1]):
                s -= Lx[p].conjugate() * x[Li[p]]
            x[j] = s
        for k in range(n):
            out[order[k], c] = x[k]                      # x = P^T w
    return out


class NotPositiveDefinite(ValueError):
    """The factorization met a pivot ``d_k <= 0`` (``row``: the original row index)."""

    def __init__(self, row, pivot, n):
        self.row, self.pivot = int(row), float(pivot)
        super().__init__(f"the {n}x{n} matrix is not positive definite (pivot {pivot:.3g} of its LDL^T "
                         f"factorization at row {row})")


class LDLFactor:
    """``P A P^T = L D L^T`` of one matrix (made by :func:`ldl_factorize`); :meth:`solve` solves ``A x = b``."""

    def __init__(self, analysis, Li, Lx, D):
        self.analysis = analysis
        self._Li, self._Lx, self.D = Li, Lx, D

    def solve(self, B) -> np.ndarray:
        """``A^{-1} B`` for ``B`` of shape (n,) or (n, k) (float, finite: the caller checks)."""
        B = np.asarray(B, dtype=np.result_type(self._Lx.dtype, B, np.float64))
        S = self.analysis
        kernel = _ldl_solve if runs_interpreted(S.method) else compiled(_ldl_solve)
        X = kernel(S.n, S._Lp, self._Li, self._Lx, self.D, S.order, np.ascontiguousarray(B.reshape(S.n, -1)))
        return X.reshape(B.shape)


def ldl_factorize(A, analysis: SymbolicLDL | None = None, *, method: str = "auto") -> LDLFactor:
    """Numeric :math:`LDL^T` factorization of the SPD matrix ``A`` (:math:`LDL^H` if complex Hermitian).

    Parameters
    ----------
    A : (n, n) sparse matrix, real symmetric or complex Hermitian (not checked here:
        :class:`geomlab.linalg.SPDSolver` does).
    analysis : SymbolicLDL, optional
        Of ``A``'s pattern (computed when omitted).
    method : {"auto", "compiled", "python"}, keyword-only (when ``analysis`` is omitted).

    Raises
    ------
    NotPositiveDefinite (a ValueError)
        A pivot ``d_k <= 16 eps a_kk``: ``A`` is not positive definite, or singular to working precision.
    ValueError
        ``analysis`` is of another pattern.
    """
    A = canonical_csr(A)
    S = SymbolicLDL(A, method=method) if analysis is None else analysis
    if not S.matches(A):
        raise ValueError(f"analysis: of another sparsity pattern than A (shape {A.shape}, {A.nnz} entries); "
                         "expected the analysis of A's pattern")
    n = S.n
    Bx = A.data[S._source]
    Li = np.empty(S.nnz_L, dtype=np.int64)
    Lx = np.empty(S.nnz_L, dtype=A.dtype)
    D = np.empty(n)
    kernel = _ldl_numeric if runs_interpreted(S.method) else compiled(_ldl_numeric)
    # a pivot below 16 eps a_kk has no correct digit: the matrix is singular to working precision
    # (a singular semidefinite one, such as a Laplacian without constraints, leaves such a pivot,
    # measured 2-140 eps a_kk, of either sign); legitimate pivots of badly shaped meshes reach
    # 600 eps a_kk (needles: a_kk ~ 1e16), so the bound must stay small
    k = kernel(n, S._Bp, S._Bi, Bx, S._Lp, S._parent, Li, Lx, D, PIVOT_RTOL)
    if k < n:
        raise NotPositiveDefinite(S.order[k], D[k], n)
    return LDLFactor(S, Li, Lx, D)
