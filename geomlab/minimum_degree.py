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


def _approximate_minimum_degree(n, adj_ptr, adj_idx):
    """Elimination order (``order[k]`` = the vertex eliminated k-th) of the graph ``adj``.

    Quotient graph in one workspace ``iw``: node ``i`` owns ``iw[pe[i]:pe[i] + ln[i]]``; for a
    variable the first ``elen[i]`` entries are its elements ``E_i``, the rest its variables
    ``A_i``; for an element the entries are its variables ``L_e``.  ``nv[i]`` is the size of
    supervariable ``i`` (0 once merged or eliminated; negative while ``i`` is in the new
    element ``L_p``), ``degree[i]`` its approximate external degree (for an element: the
    weighted size of ``L_e``).  Members of a supervariable are a linked list
    (``first``/``last``/``link``), emitted when it is eliminated.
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
    iw = np.empty(iwlen, dtype=np.int64)
    pe = np.zeros(n, dtype=np.int64)
    ln = np.zeros(n, dtype=np.int64)
    elen = np.zeros(n, dtype=np.int64)
    nv = np.ones(n, dtype=np.int64)
    kind = np.zeros(n, dtype=np.int64)
    degree = np.zeros(n, dtype=np.int64)
    w = np.zeros(n, dtype=np.int64)
    head = np.full(n + 1, -1, dtype=np.int64)      # degree buckets (doubly linked)
    nxt = np.full(n, -1, dtype=np.int64)
    prv = np.full(n, -1, dtype=np.int64)
    hhead = np.full(n, -1, dtype=np.int64)         # hash buckets of the supervariable detection
    hnext = np.full(n, -1, dtype=np.int64)
    hval = np.zeros(n, dtype=np.int64)
    first = np.arange(n, dtype=np.int64)           # members of each supervariable
    last = np.arange(n, dtype=np.int64)
    link = np.full(n, -1, dtype=np.int64)
    scratch = np.empty(n, dtype=np.int64)
    pfree = 0
    for i in range(n):
        pe[i] = pfree
        if is_dense[i]:
            kind[i] = _DEAD
            nv[i] = 0
            continue
        for q in range(adj_ptr[i], adj_ptr[i + 1]):
            j = adj_idx[q]
            if not is_dense[j]:
                iw[pfree] = j
                pfree += 1
        ln[i] = pfree - pe[i]
        degree[i] = ln[i]
    mindeg = n
    for i in range(n):
        if kind[i] == _VARIABLE:
            d = degree[i]
            nxt[i] = head[d]
            if head[d] >= 0:
                prv[head[d]] = i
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
        head[mindeg] = nxt[p]
        if nxt[p] >= 0:
            prv[nxt[p]] = -1
        nvpiv = nv[p]
        nel += nvpiv
        nv[p] = -nvpiv                       # p is not part of its own L_p
        # ---- 2. the new element L_p = (A_p u union of L_e, e in E_p) \ p, into scratch
        cnt = 0
        degme = 0
        base = pe[p]
        for t in range(ln[p]):
            q = iw[base + t]
            if t < elen[p]:
                if kind[q] != _ELEMENT:
                    continue
                for s in range(pe[q], pe[q] + ln[q]):
                    i = iw[s]
                    if kind[i] == _VARIABLE and nv[i] > 0:
                        degme += nv[i]
                        nv[i] = -nv[i]
                        scratch[cnt] = i
                        cnt += 1
                kind[q] = _DEAD              # element absorption: e is contained in the new p
                ln[q] = 0
            else:
                i = q
                if kind[i] == _VARIABLE and nv[i] > 0:
                    degme += nv[i]
                    nv[i] = -nv[i]
                    scratch[cnt] = i
                    cnt += 1
        for t in range(cnt):                 # L_p's variables leave their degree buckets
            i = scratch[t]
            if prv[i] >= 0:
                nxt[prv[i]] = nxt[i]
            else:
                head[degree[i]] = nxt[i]
            if nxt[i] >= 0:
                prv[nxt[i]] = prv[i]
        old_len = ln[p]
        kind[p] = _ELEMENT
        elen[p] = 0
        ln[p] = 0
        if cnt > old_len:                    # does not fit where A_p was: append (compact first if full)
            if pfree + cnt > iwlen:
                live = 0
                for i in range(n):
                    if kind[i] != _DEAD:
                        live += ln[i]
                size = iwlen
                if live + cnt + (live + cnt) // 10 + n > size:
                    size = 2 * (live + cnt) + 2 * n  # compaction alone is not enough: grow
                fresh = np.empty(size, dtype=np.int64)
                pfree = 0
                for i in range(n):
                    if kind[i] != _DEAD:
                        for s in range(ln[i]):
                            fresh[pfree + s] = iw[pe[i] + s]
                        pe[i] = pfree
                        pfree += ln[i]
                iw = fresh
                iwlen = size
            pe[p] = pfree
            pfree += cnt
        for t in range(cnt):
            iw[pe[p] + t] = scratch[t]
        ln[p] = cnt
        degree[p] = degme
        # ---- 3. |L_e \ L_p| for every element e next to L_p: w[e] - wflg
        if wflg > 4611686018427387904 - 4 * n:    # (never in practice) restart the marks
            for i in range(n):
                w[i] = 0
            wflg = 1
        for t in range(cnt):
            i = iw[pe[p] + t]
            nvi = -nv[i]
            for s in range(pe[i], pe[i] + elen[i]):
                e = iw[s]
                if kind[e] != _ELEMENT:
                    continue
                if w[e] >= wflg:
                    w[e] -= nvi
                else:
                    w[e] = degree[e] + wflg - nvi
        # ---- 4. prune each list of L_p, bound its degree, mass elimination, hash
        for t in range(cnt):
            i = iw[pe[p] + t]
            nvi = -nv[i]
            start = pe[i]
            deg = 0
            ke = 0
            h = 0
            for s in range(start, start + elen[i]):
                e = iw[s]
                if kind[e] != _ELEMENT:
                    continue
                dext = w[e] - wflg
                if dext > 0:
                    deg += dext
                    iw[start + ke] = e
                    ke += 1
                    h += e
                else:                        # L_e inside L_p: aggressive absorption of e
                    kind[e] = _DEAD
                    ln[e] = 0
            kv = 0
            for s in range(start + elen[i], start + ln[i]):
                j = iw[s]
                if kind[j] == _VARIABLE and nv[j] > 0:   # outside L_p (inside: covered by p)
                    deg += nv[j]
                    iw[start + ke + kv] = j
                    kv += 1
                    h += j
            if ke == 0 and kv == 0:
                # only p is left next to i: i is eliminated together with p (mass elimination)
                kind[i] = _DEAD
                ln[i] = 0
                elen[i] = 0
                nv[i] = 0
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
            elen[i] = ke + 1
            ln[i] = ke + kv + 1
            if deg < degree[i]:
                degree[i] = deg
            h = (h + p) % n
            hval[i] = h
            hnext[i] = hhead[h]
            hhead[h] = i
        wflg += n + 1                        # past every w[e] of this step
        # ---- 5. supervariables: variables of L_p with identical lists are merged
        for t in range(cnt):
            i0 = iw[pe[p] + t]
            if nv[i0] >= 0:
                continue
            h = hval[i0]
            i = hhead[h]
            hhead[h] = -1
            while i >= 0:
                if nv[i] < 0:
                    for s in range(pe[i], pe[i] + ln[i]):
                        w[iw[s]] = wflg
                    prev_j = i
                    j = hnext[i]
                    while j >= 0:
                        same = nv[j] < 0 and ln[j] == ln[i] and elen[j] == elen[i]
                        if same:
                            for s in range(pe[j], pe[j] + ln[j]):
                                if w[iw[s]] != wflg:
                                    same = False
                                    break
                        if same:                 # j is indistinguishable from i: absorb it
                            nv[i] += nv[j]
                            nv[j] = 0
                            kind[j] = _DEAD
                            ln[j] = 0
                            elen[j] = 0
                            if degree[j] < degree[i]:
                                degree[i] = degree[j]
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
            i = iw[pe[p] + t]
            if nv[i] >= 0:
                continue
            nvi = -nv[i]
            nv[i] = nvi
            d = degree[i] + degme - nvi
            if d > n_sparse - nel - nvi:
                d = n_sparse - nel - nvi
            degree[i] = d
            nxt[i] = head[d]
            prv[i] = -1
            if head[d] >= 0:
                prv[head[d]] = i
            head[d] = i
            if d < mindeg:
                mindeg = d
            iw[pe[p] + kept] = i
            kept += 1
        ln[p] = kept
        nv[p] = nvpiv
        degree[p] = degme
        if kept == 0:
            kind[p] = _DEAD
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
    A = sp.csr_matrix(A)
    graph = _symmetric_adjacency if python else compiled(_symmetric_adjacency)
    return graph(int(shape[0]), A.indptr.astype(np.int64), A.indices.astype(np.int64))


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
        ``A`` is not square, or ``method`` is not one of the three names (or is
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
    kernel = _approximate_minimum_degree if python else compiled(_approximate_minimum_degree)
    n = len(ptr) - 1
    return kernel(n, ptr, idx)
