"""The optional accelerator: numba (compiled kernels, among them the sparse LDL^T of geomlab.sparse_ldl).

Both are an optional extra (``pip install "geomlab[accel]"``); without them every algorithm
runs through its pure-Python / scipy path.  The modules with a compiled kernel ask
:func:`numba_available` at call time (so a test can hide numba), never at import time.
"""
from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

__all__ = ["numba_available", "compiled", "runs_interpreted", "cores", "thread_pool", "in_chunks"]

_COMPILED: dict = {}
_POOLS: dict = {}


def numba_available() -> bool:
    """Whether ``import numba`` succeeds.

    Examples
    --------
    >>> isinstance(numba_available(), bool)
    True
    """
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


def compiled(func):
    """``func`` compiled by ``numba.njit(cache=True, nogil=True)``, once per process (memoised).

    For kernels written as plain Python (so that they also run, interpreted, without numba):
    the module keeps the Python function and asks for its compiled twin only when numba is
    there.  ``cache=True`` stores the machine code on disk (``python -m geomlab.warmup``), so a
    new process loads it instead of compiling.  Raises ImportError without numba.
    """
    if func not in _COMPILED:
        import numba
        _COMPILED[func] = numba.njit(cache=True, nogil=True)(func)
    return _COMPILED[func]


def runs_interpreted(method: str) -> bool:
    """Whether a kernel option ``method`` in {"auto", "compiled", "python"} runs the plain-Python kernel.

    ``"auto"`` compiles when numba is installed; ``"compiled"`` without numba is a ValueError.

    Examples
    --------
    >>> runs_interpreted("python")
    True
    """
    if method not in ("auto", "compiled", "python"):
        raise ValueError(f"method: expected 'auto', 'compiled' or 'python', got {method!r}")
    if method == "compiled" and not numba_available():
        raise ValueError("method='compiled' needs numba (pip install \"geomlab[accel]\")")
    return method == "python" or (method == "auto" and not numba_available())


def cores() -> int:
    """The cores this process may run on (at most 8): how many threads the compiled kernels use.

    Examples
    --------
    >>> 1 <= cores() <= 8
    True
    """
    n = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(n, 8))


def thread_pool(workers: int) -> ThreadPoolExecutor:
    """The process-wide pool of ``workers`` threads, made on first use (and again in a forked child,
    whose copy of the parent's pool has no threads).

    For compiled kernels, which release the GIL (``nogil=True``): the sparse factorizations of
    :func:`geomlab.linalg.spd_solvers`, the chunks of :func:`in_chunks`.  Starting threads for each
    call would cost more than the work on small meshes.
    """
    key = (os.getpid(), int(workers))
    if key not in _POOLS:
        _POOLS[key] = ThreadPoolExecutor(max_workers=int(workers), thread_name_prefix="geomlab")
    return _POOLS[key]


def in_chunks(kernel, n: int, *, min_size: int) -> None:
    """Run ``kernel(r0, r1)`` over ``range(n)`` in one chunk per core, on :func:`thread_pool`.

    In this thread, in one call, when ``n < min_size`` or there is one core.  ``kernel`` writes
    disjoint slices of its outputs, so the result does not depend on the split.

    Examples
    --------
    >>> import numpy as np
    >>> out = np.zeros(10)
    >>> def fill(r0, r1):
    ...     out[r0:r1] = np.arange(r0, r1)
    >>> in_chunks(fill, 10, min_size=1)
    >>> out.tolist() == list(range(10))
    True
    """
    workers = cores()
    if n < min_size or workers < 2:
        kernel(0, n)
        return
    cuts = [n * i // workers for i in range(workers + 1)]
    for f in [thread_pool(workers).submit(kernel, a, b) for a, b in zip(cuts[:-1], cuts[1:])]:
        f.result()
