"""The optional accelerator: numba (compiled kernels, among them the sparse LDL^T of geomlab.sparse_ldl).

Both are an optional extra (``pip install "geomlab[accel]"``); without them every algorithm
runs through its pure-Python / scipy path.  The modules with a compiled kernel ask
:func:`numba_available` at call time (so a test can hide numba), never at import time.
"""
from __future__ import annotations

__all__ = ["numba_available", "compiled", "runs_interpreted"]

_COMPILED: dict = {}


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
