r"""Approximate minimum degree (AMD) ordering of a symmetric sparsity pattern, compiled by numba.

The greedy fill-reducing ordering for the sparse :math:`LDL^T` factorization of
:mod:`geomlab.sparse_ldl`: eliminate, at each step, the vertex of (approximately) smallest degree
in the graph of the partly factorized matrix.  On irregular meshes (scans) it gives a sparser
factor than :func:`geomlab.sparse_ldl.nested_dissection`, on regular ones a denser one, so both
can be computed and the one with fewer flops kept (:class:`geomlab.sparse_ldl.SymbolicLDL`).

The kernel :func:`_approximate_minimum_degree` is plain Python over integer arrays (run
interpreted by the tests) that :func:`geomlab.accel.compiled` compiles.

References
----------
.. [1] P. R. Amestoy, T. A. Davis and I. S. Duff, "An approximate minimum degree ordering
   algorithm", SIAM J. Matrix Anal. Appl. 17(4), 886-905, 1996.
.. [2] T. A. Davis, *Direct Methods for Sparse Linear Systems*, SIAM, 2006 (ch. 7).
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .accel import compiled, runs_interpreted

__all__ = ["minimum_degree"]

# node kinds of the quotient graph
_VARIABLE = 0
_ELEMENT = 1
_DEAD = 2        # an absorbed element, or a variable merged into another supervariable / eliminated

# columns of the node record ``nd`` of the kernel (int32)
_PE = 0          # start of the node's list in the workspace iw
_LN = 1          # length of the list
_ELEN = 2        # a variable: how many of the entries are elements
_NV = 3          # supervariable size (0 once merged / eliminated, negative while in L_p)
_KIND = 4        # _VARIABLE, _ELEMENT or _DEAD
_DEG = 5         # approximate external degree (an element: the weighted size of L_e)
_W = 6           # marks (compared against the counter wflg)
_HVAL = 7        # hash of the variable's list
_NEXT = 8        # the next and previous variable in the degree bucket
_PREV = 9
_FIELDS = 10
_MARK_LIMIT = 2**31 - 1
_INT32_WORKSPACE = 2**29   # the workspace (at most ~2.4x this) and the marks stay below 2**31


def _approximate_minimum_degree(n, adj_ptr, adj_idx):
    """Elimination order (``order[k]`` = the vertex eliminated k-th) of the graph ``adj``.

    Quotient graph in one workspace ``iw``: node ``i`` owns ``iw[pe:pe + ln]`` (``pe, ln =
    nd[i, _PE], nd[i, _LN]``); for a variable the first ``nd[i, _ELEN]`` entries are its
    elements ``E_i``, the rest its variables ``A_i``; for an element the entries are its
    variables ``L_e``.  ``nd[i, _NV]`` is the size of supervariable ``i`` (0 once merged or
    eliminated; negative while ``i`` is in the new element ``L_p``), ``nd[i, _DEG]`` its
    approximate external degree (for an element: the weighted size of ``L_e``).  Members of a
    supervariable are a linked list (``first``/``last``/``link``), emitted when it is
    eliminated.  All work arrays are int32 and the fields of a node read together are one
    row of ``nd``: the kernel is bound by memory latency (random access into the graph), so
    halving the footprint and touching one cache line per node instead of eight is what
    makes it fast.
    """
    order = np.empty(n, dtype=np.int64)
    if n == 0:
        return order
    # dense vertices (degree > max(16, 10 sqrt n)) are left out of the graph and ordered last
    dense_limit = max(16, int(10.0 * np.sqrt(float(n))))
    is_dense = np.zeros(n, dtype=np.bool_)
    n_dense = 0
    for i in range(n):
        if adj_ptr[i + 1] - adj_ptr[i] > dense_limit:
            is_dense[i] = True
            n_dense += 1
    n_sparse = n - n_dense
    nnz = adj_ptr[n]
    iwlen = nnz + nnz // 5 + 2 * n
    iw = np.empty(iwlen, dtype=np.int32)
    # the per-node fields read together live in one record (one cache line instead of eight)
    nd = np.zeros((n, _FIELDS), dtype=np.int32)
    for i in range(n):
        nd[i, _NV] = 1
        nd[i, _NEXT] = -1
        nd[i, _PREV] = -1
    head = np.full(n + 1, -1, dtype=np.int32)      # degree buckets (doubly linked)
    hhead = np.full(n, -1, dtype=np.int32)         # hash buckets of the supervariable detection
    hnext = np.full(n, -1, dtype=np.int32)
    first = np.arange(n, dtype=np.int32)           # members of each supervariable
    last = np.arange(n, dtype=np.int32)
    link = np.full(n, -1, dtype=np.int32)
    scratch = np.empty(n, dtype=np.int32)
    pfree = 0
    for i in range(n):
        nd[i, _PE] = pfree
        if is_dense[i]:
            nd[i, _KIND] = _DEAD
            nd[i, _NV] = 0
            continue
        for q in range(adj_ptr[i], adj_ptr[i + 1]):
            j = adj_idx[q]
            if not is_dense[j]:
                iw[pfree] = j
                pfree += 1
        nd[i, _LN] = pfree - nd[i, _PE]
        nd[i, _DEG] = nd[i, _LN]
    mindeg = n
    for i in range(n):
        if nd[i, _KIND] == _VARIABLE:
            d = nd[i, _DEG]
            nd[i, _NEXT] = head[d]
            if head[d] >= 0:
                nd[head[d], _PREV] = i
            head[d] = i
            if d < mindeg:
                mindeg = d
    wflg = 1
    nel = 0          # variables eliminated so far
    k_out = 0        # positions of order filled
    while nel < n_sparse:
        # ---- 1. the pivot: a supervariable of minimum approximate degree
        while head[mindeg] < 0:
            mindeg += 1
        p = head[mindeg]
        head[mindeg] = nd[p, _NEXT]
        if nd[p, _NEXT] >= 0:
            nd[nd[p, _NEXT], _PREV] = -1
        nvpiv = nd[p, _NV]
        nel += nvpiv
        nd[p, _NV] = -nvpiv                       # p is not part of its own L_p
        # ---- 2. the new element L_p = (A_p u union of L_e, e in E_p) \ p, into scratch
        cnt = 0
        degme = 0
        base = nd[p, _PE]
        for t in range(nd[p, _LN]):
            q = iw[base + t]
            if t < nd[p, _ELEN]:
                if nd[q, _KIND] != _ELEMENT:
                    continue
                for s in range(nd[q, _PE], nd[q, _PE] + nd[q, _LN]):
                    i = iw[s]
                    if nd[i, _KIND] == _VARIABLE and nd[i, _NV] > 0:
                        degme += nd[i, _NV]
                        nd[i, _NV] = -nd[i, _NV]
                        scratch[cnt] = i
                        cnt += 1
                nd[q, _KIND] = _DEAD              # element absorption: e is contained in the new p
                nd[q, _LN] = 0
            else:
                i = q
                if nd[i, _KIND] == _VARIABLE and nd[i, _NV] > 0:
                    degme += nd[i, _NV]
                    nd[i, _NV] = -nd[i, _NV]
                    scratch[cnt] = i
                    cnt += 1
        for t in range(cnt):                 # L_p's variables leave their degree buckets
            i = scratch[t]
            if nd[i, _PREV] >= 0:
                nd[nd[i, _PREV], _NEXT] = nd[i, _NEXT]
            else:
                head[nd[i, _DEG]] = nd[i, _NEXT]
            if nd[i, _NEXT] >= 0:
                nd[nd[i, _NEXT], _PREV] = nd[i, _PREV]
        old_len = nd[p, _LN]
        nd[p, _KIND] = _ELEMENT
        nd[p, _ELEN] = 0
        nd[p, _LN] = 0
        if cnt > old_len:                    # does not fit where A_p was: append (compact first if full)
            if pfree + cnt > iwlen:
                live = 0
                for i in range(n):
                    if nd[i, _KIND] != _DEAD:
                        live += nd[i, _LN]
                size = iwlen
                if live + cnt + (live + cnt) // 10 + n > size:
                    size = 2 * (live + cnt) + 2 * n  # compaction alone is not enough: grow
                fresh = np.empty(size, dtype=np.int32)
                pfree = 0
                for i in range(n):
                    if nd[i, _KIND] != _DEAD:
                        for s in range(nd[i, _LN]):
                            fresh[pfree + s] = iw[nd[i, _PE] + s]
                        nd[i, _PE] = pfree
                        pfree += nd[i, _LN]
                iw = fresh
                iwlen = size
            nd[p, _PE] = pfree
            pfree += cnt
        for t in range(cnt):
            iw[nd[p, _PE] + t] = scratch[t]
        nd[p, _LN] = cnt
        nd[p, _DEG] = degme
        # ---- 3. |L_e \ L_p| for every element e next to L_p: nd[e, _W] - wflg
        if wflg > _MARK_LIMIT - 3 * n:           # (rarely) restart the marks before int32 overflows
            for i in range(n):
                nd[i, _W] = 0
            wflg = 1
        for t in range(cnt):
            i = iw[nd[p, _PE] + t]
            nvi = -nd[i, _NV]
            for s in range(nd[i, _PE], nd[i, _PE] + nd[i, _ELEN]):
                e = iw[s]
                if nd[e, _KIND] != _ELEMENT:
                    continue
                if nd[e, _W] >= wflg:
                    nd[e, _W] -= nvi
                else:
                    nd[e, _W] = nd[e, _DEG] + wflg - nvi
        # ---- 4. prune each list of L_p, bound its degree, mass elimination, hash
        for t in range(cnt):
            i = iw[nd[p, _PE] + t]
            nvi = -nd[i, _NV]
            start = nd[i, _PE]
            deg = 0
            ke = 0
            h = 0
            for s in range(start, start + nd[i, _ELEN]):
                e = iw[s]
                if nd[e, _KIND] != _ELEMENT:
                    continue
                dext = nd[e, _W] - wflg
                if dext > 0:
                    deg += dext
                    iw[start + ke] = e
                    ke += 1
                    h += int(e)
                else:                        # L_e inside L_p: aggressive absorption of e
                    nd[e, _KIND] = _DEAD
                    nd[e, _LN] = 0
            kv = 0
            for s in range(start + nd[i, _ELEN], start + nd[i, _LN]):
                j = iw[s]
                if nd[j, _KIND] == _VARIABLE and nd[j, _NV] > 0:   # outside L_p (inside: covered by p)
                    deg += nd[j, _NV]
                    iw[start + ke + kv] = j
                    kv += 1
                    h += int(j)
            if ke == 0 and kv == 0:
                # only p is left next to i: i is eliminated together with p (mass elimination)
                nd[i, _KIND] = _DEAD
                nd[i, _LN] = 0
                nd[i, _ELEN] = 0
                nd[i, _NV] = 0
                degme -= nvi
                nvpiv += nvi
                nel += nvi
                link[last[p]] = first[i]
                last[p] = last[i]
                continue
            # p joins E_i; the first variable (if any) moves to the end (order is irrelevant)
            if kv > 0:
                iw[start + ke + kv] = iw[start + ke]
            iw[start + ke] = p
            nd[i, _ELEN] = ke + 1
            nd[i, _LN] = ke + kv + 1
            if deg < nd[i, _DEG]:
                nd[i, _DEG] = deg
            h = (h + p) % n
            nd[i, _HVAL] = h
            hnext[i] = hhead[h]
            hhead[h] = i
        wflg += n + 1                        # past every nd[e, _W] of this step
        # ---- 5. supervariables: variables of L_p with identical lists are merged
        for t in range(cnt):
            i0 = iw[nd[p, _PE] + t]
            if nd[i0, _NV] >= 0:
                continue
            h = nd[i0, _HVAL]
            i = hhead[h]
            hhead[h] = -1
            while i >= 0:
                if nd[i, _NV] < 0:
                    for s in range(nd[i, _PE], nd[i, _PE] + nd[i, _LN]):
                        nd[iw[s], _W] = wflg
                    prev_j = i
                    j = hnext[i]
                    while j >= 0:
                        same = nd[j, _NV] < 0 and nd[j, _LN] == nd[i, _LN] and nd[j, _ELEN] == nd[i, _ELEN]
                        if same:
                            for s in range(nd[j, _PE], nd[j, _PE] + nd[j, _LN]):
                                if nd[iw[s], _W] != wflg:
                                    same = False
                                    break
                        if same:                 # j is indistinguishable from i: absorb it
                            nd[i, _NV] += nd[j, _NV]
                            nd[j, _NV] = 0
                            nd[j, _KIND] = _DEAD
                            nd[j, _LN] = 0
                            nd[j, _ELEN] = 0
                            if nd[j, _DEG] < nd[i, _DEG]:
                                nd[i, _DEG] = nd[j, _DEG]
                            link[last[i]] = first[j]
                            last[i] = last[j]
                            hnext[prev_j] = hnext[j]
                        else:
                            prev_j = j
                        j = hnext[j]
                    wflg += 1
                i = hnext[i]
        # ---- 6. final degrees, back into the buckets; L_p keeps its principal variables
        kept = 0
        for t in range(cnt):
            i = iw[nd[p, _PE] + t]
            if nd[i, _NV] >= 0:
                continue
            nvi = -nd[i, _NV]
            nd[i, _NV] = nvi
            d = nd[i, _DEG] + degme - nvi
            if d > n_sparse - nel - nvi:
                d = n_sparse - nel - nvi
            nd[i, _DEG] = d
            nd[i, _NEXT] = head[d]
            nd[i, _PREV] = -1
            if head[d] >= 0:
                nd[head[d], _PREV] = i
            head[d] = i
            if d < mindeg:
                mindeg = d
            iw[nd[p, _PE] + kept] = i
            kept += 1
        nd[p, _LN] = kept
        nd[p, _NV] = nvpiv
        nd[p, _DEG] = degme
        if kept == 0:
            nd[p, _KIND] = _DEAD
        # ---- 7. p and everything eliminated with it take the next positions
        v = first[p]
        while v >= 0:
            order[k_out] = v
            k_out += 1
            v = link[v]
    for i in range(n):
        if is_dense[i]:
            order[k_out] = i
            k_out += 1
    return order


def _symmetric_adjacency(n, indptr, indices):
    """CSR adjacency (``ptr, idx``, int64, no diagonal, no duplicates) of the pattern of ``A + A^T``.

    Each off-diagonal entry (r, c) of ``A`` gives c to row r and r to row c; a marker per row
    then drops the repeated neighbours (the symmetric twin of an entry, duplicate entries).
    """
    count = np.zeros(n + 1, dtype=np.int64)
    for r in range(n):
        for q in range(indptr[r], indptr[r + 1]):
            c = indices[q]
            if c != r:
                count[r + 1] += 1
                count[c + 1] += 1
    for r in range(n):
        count[r + 1] += count[r]
    idx = np.empty(count[n], dtype=np.int64)
    fill = count[:n].copy()
    for r in range(n):
        for q in range(indptr[r], indptr[r + 1]):
            c = indices[q]
            if c != r:
                idx[fill[r]] = c
                fill[r] += 1
                idx[fill[c]] = r
                fill[c] += 1
    ptr = np.zeros(n + 1, dtype=np.int64)
    mark = np.full(n, -1, dtype=np.int64)
    k = 0
    for r in range(n):
        for q in range(count[r], fill[r]):
            c = idx[q]
            if mark[c] != r:
                mark[c] = r
                idx[k] = c                  # k <= q: compaction in place
                k += 1
        ptr[r + 1] = k
    return ptr, idx[:k].copy()


def symmetric_adjacency(A, *, method: str = "auto"):
    """The graph of the pattern of ``A + A^T`` without the diagonal, as CSR arrays ``(ptr, idx)`` (int64).

    Raises ValueError if ``A`` is not square (or for a bad ``method``).
    """
    python = runs_interpreted(method)
    shape = getattr(A, "shape", None)
    if shape is None or len(shape) != 2 or shape[0] != shape[1]:
        raise ValueError(f"A: expected a square (n, n) matrix, got shape {shape}")
    if not isinstance(A, sp.csr_matrix):
        A = sp.csr_matrix(A)
    graph = _symmetric_adjacency if python else compiled(_symmetric_adjacency)
    return graph(int(shape[0]), A.indptr.astype(np.int64, copy=False), A.indices.astype(np.int64, copy=False))


def minimum_degree(A, *, method: str = "auto") -> np.ndarray:
    r"""Approximate minimum degree elimination order of the symmetric pattern of ``A``.

    Parameters
    ----------
    A : (n, n) sparse matrix (or array); only the pattern of ``A + A^T`` is used, the diagonal
        is ignored.
    method : {"auto", "compiled", "python"}, keyword-only
        ``"compiled"`` runs the numba kernel, ``"python"`` the same kernel interpreted (slow;
        for reading and testing), ``"auto"`` the compiled one when numba is installed.

    Returns
    -------
    order : (n,) ndarray of int64, a permutation; ``order[k]`` is the row eliminated k-th
        (pass it as ``SymbolicLDL(A, order=order)``).

    Raises
    ------
    ValueError
        ``A`` is not square, its graph has more than ~5e8 entries (the kernel works in int32),
        or ``method`` is not one of the three names (or is
        ``"compiled"`` without numba).

    Notes
    -----
    Eliminating vertex :math:`p` of the graph of :math:`A` joins all its neighbours into a
    clique (the fill); minimum degree eliminates, greedily, a vertex of fewest neighbours.
    The graph of the partly eliminated matrix is kept implicitly as a **quotient graph**
    (Davis 2006, §7.1): its nodes are the uneliminated *variables* and the *elements*, one per
    eliminated pivot, element :math:`e` standing for the clique on its variable set
    :math:`L_e`.  A variable :math:`i` has a list of elements :math:`E_i` and of variables
    :math:`A_i` (the original edges not yet covered by an element).  Eliminating :math:`p`
    makes a new element :math:`L_p = (A_p \cup \bigcup_{e \in E_p} L_e) \setminus p`, and the
    elements of :math:`E_p` are **absorbed** into it (they are subsets of it); so is any
    element :math:`e` with :math:`L_e \subseteq L_p` (aggressive absorption).  The quotient
    graph never needs more storage than the graph of :math:`A` (plus garbage, collected when
    the workspace of :math:`nnz + nnz/5 + 2n` entries fills up).

    The exact degree :math:`|A_i \cup \bigcup_{e \in E_i} L_e \setminus i|` costs too much to
    update; AMD (Amestoy, Davis & Duff 1996) keeps the upper bound, for every :math:`i \in L_p`,

    .. math:: \bar d_i = \min\Bigl(n - k - |i|,\ \bar d_i^{\,old} + |L_p \setminus i|,\
              |A_i \setminus i| + |L_p \setminus i| + \sum_{e \in E_i \setminus p}
              |L_e \setminus L_p|\Bigr),

    where all the :math:`|L_e \setminus L_p|` come from one scan of the lists of
    :math:`L_p` (:math:`|L_e|` minus the members it shares with :math:`L_p`).  Vertices are
    kept in buckets by :math:`\bar d_i`; the pivot is taken from the lowest nonempty one.

    Variables with identical lists (found by hashing the lists, then comparing) are
    **indistinguishable**: they are merged into one *supervariable* and eliminated together,
    with weights :math:`|i|` in all the degree sums.  A variable of :math:`L_p` whose only
    neighbour left is :math:`p` is eliminated with :math:`p` (**mass elimination**).
    Vertices of degree above :math:`\max(16, 10\sqrt n)` are left out and ordered last.

    References
    ----------
    .. [1] P. R. Amestoy, T. A. Davis and I. S. Duff, "An approximate minimum degree ordering
       algorithm", SIAM J. Matrix Anal. Appl. 17(4), 886-905, 1996.
    .. [2] T. A. Davis, *Direct Methods for Sparse Linear Systems*, SIAM, 2006 (ch. 7).

    Examples
    --------
    >>> import scipy.sparse as sp
    >>> star = sp.lil_matrix((6, 6))
    >>> star[0, 1:] = 1.0                                   # vertex 0 joined to 1..5
    >>> order = minimum_degree(star + star.T, method="python")
    >>> sorted(order.tolist()) == list(range(6)), 0 in order[-2:].tolist()   # the centre ~last
    (True, True)
    """
    python = runs_interpreted(method)
    ptr, idx = symmetric_adjacency(A, method=method)
    if len(idx) + 4 * len(ptr) > _INT32_WORKSPACE:
        raise ValueError(f"A: the int32 kernel takes at most about {_INT32_WORKSPACE} graph entries "
                         f"(nnz of A + A^T off the diagonal, plus 4n), got {len(idx) + 4 * len(ptr)}")
    kernel = _approximate_minimum_degree if python else compiled(_approximate_minimum_degree)
    n = len(ptr) - 1
    return kernel(n, ptr, idx)
