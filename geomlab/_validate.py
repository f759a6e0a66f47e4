"""Input validation shared by every public function of :mod:`geomlab`.

Every public function calls one of these helpers on its array arguments
before doing any work, so that bad input fails early with a ``ValueError``
that names the argument, says what was wrong and what was expected:

>>> import numpy as np
>>> from geomlab._validate import check_mesh
>>> V = np.zeros((3, 3)); F = np.array([[0, 1, 3]])
>>> check_mesh(V, F)
Traceback (most recent call last):
    ...
ValueError: F: vertex index 3 (face 0) is out of range; expected indices in [0, 3) for 3 vertices

Conventions (used everywhere in geomlab)
----------------------------------------
* ``V`` : (n, 3) float64 array of vertex positions (C-contiguous copy if needed).
* ``F`` : (m, 3) int64 array of triangles, counter-clockwise seen from outside.
* Points / point clouds: (n, d) float64.
* Vertex indices: Python ints or int64 arrays in ``[0, n)``.

The helpers never modify their input; they return validated (possibly
converted) arrays.

Refused in every coordinate / field argument
--------------------------------------------
* non-real dtypes: boolean, complex, object and string arrays (a boolean
  mask passed where positions are expected is a bug, not ``0.0``/``1.0``);
* NaN and inf;
* coordinates too large or too small to square: the largest magnitude must
  be at most :data:`MAX_MAGNITUDE` (``1e64``) and the extent
  ``max_j (max_i x_ij - min_i x_ij)`` of points that are not all equal must be at
  least :data:`MIN_EXTENT` (``1e-64``).  Geometry algorithms square lengths and
  multiply squared lengths (squared areas, ``r^3`` kernels, ``1/area``), so
  fourth powers of the coordinates have to stay between ``1e-256`` and
  ``1e256`` to keep every intermediate finite and non-zero.  The algorithms are
  scale-covariant, so the remedy is to rescale the input (the message says so);
  the validators never rescale silently.  Fields (``as_field``) have the same
  upper bound (their squares are energies) but no lower one (a field may be
  identically tiny or zero).

The checks cost one ``min`` and one ``max`` reduction per array (they also
detect NaN/inf, which propagate through both).

>>> as_points([[0.0, 1e300]], name="V")
Traceback (most recent call last):
    ...
ValueError: V: coordinates of magnitude 1e+300 overflow when squared; expected |x| <= 1e+64 -- rescale the input
>>> as_points(np.eye(3) > 0, name="V")
Traceback (most recent call last):
    ...
ValueError: V: expected a real numeric (n, d) array of floats, got boolean array of shape (3, 3)
"""
from __future__ import annotations

import numbers

import numpy as np

#: Largest coordinate / field magnitude accepted (fourth powers stay below 1e256).
MAX_MAGNITUDE = 1e64
#: Smallest non-zero extent of a point set accepted (fourth powers stay above 1e-256).
MIN_EXTENT = 1e-64

__all__ = [
    "MAX_MAGNITUDE",
    "MIN_EXTENT",
    "as_points",
    "as_vertices",
    "as_faces",
    "check_mesh",
    "as_index",
    "as_indices",
    "as_field",
    "as_params",
    "as_real",
    "as_positive",
    "as_nonnegative_int",
    "as_choice",
    "as_distance_field",
]


def _describe(a) -> str:
    a = np.asarray(a)
    return f"array of shape {a.shape} and dtype {a.dtype}"


def as_points(P, *, name: str = "P", dim: int | None = None, min_count: int = 1,
              allow_empty: bool = False) -> np.ndarray:
    """Validate an (n, d) array of finite float coordinates.

    Parameters
    ----------
    P : array_like, (n, d)
    name : str
        Argument name used in error messages.
    dim : int, optional
        Required number of columns ``d`` (any if None).
    min_count : int
        Minimum number of rows.
    allow_empty : bool
        Accept ``n == 0``.

    Returns
    -------
    P : (n, d) ndarray of float64, C-contiguous.
    """
    try:
        A = np.asarray(P)
    except Exception as exc:  # ragged lists etc.
        raise ValueError(f"{name}: could not convert to an array ({exc}); "
                         f"expected an (n, {dim or 'd'}) array of floats") from None
    _check_real_dtype(A, name, f"(n, {dim or 'd'}) array of floats")
    if A.ndim != 2 or (dim is not None and A.shape[1] != dim):
        want = f"(n, {dim})" if dim is not None else "(n, d)"
        raise ValueError(f"{name}: expected an array of shape {want}, got shape {A.shape}")
    if A.shape[0] == 0 and not allow_empty:
        raise ValueError(f"{name}: is empty (shape {A.shape}); expected at least {max(min_count, 1)} row(s)")
    if A.shape[0] < min_count and not (allow_empty and A.shape[0] == 0):
        raise ValueError(f"{name}: has {A.shape[0]} row(s); expected at least {min_count}")
    A = np.ascontiguousarray(A, dtype=np.float64)
    if A.size:
        # whole-array reductions: min(axis=0) of an (n, 3) array is some 40x slower
        lo, hi = A.min(), A.max()
        # a NaN or inf reaches lo or hi (their sum alone may also overflow: then look at A itself)
        if not np.isfinite(lo + hi) and not np.isfinite(A).all():
            bad = np.argwhere(~np.isfinite(A))[0]
            raise ValueError(f"{name}: contains NaN or inf (first at row {bad[0]}, column {bad[1]}); "
                             "expected finite coordinates")
        _check_magnitude(max(-lo, hi), name, "coordinates")
        if hi > lo:                                            # the largest extent along one axis
            extent = max(float(c.max() - c.min()) for c in A.T)      # column by column
            if 0.0 < extent < MIN_EXTENT:
                raise ValueError(f"{name}: points spanning only {extent:.3g} underflow when squared; expected an "
                                 f"extent >= {MIN_EXTENT:g} (or identical points) -- rescale the input")
    return A


def _check_real_dtype(A, name, expected, *, what=None):
    """Refuse boolean, complex, object and string arrays (cheap: looks at the dtype only)."""
    kind = A.dtype.kind
    if kind in "iuf":
        return
    got = {"b": "boolean", "c": "complex", "O": "object", "U": "string", "S": "bytes"}.get(kind, str(A.dtype))
    want = f"real numeric {what}" if what else f"a real numeric {expected}"
    raise ValueError(f"{name}: expected {want}, got {got} array of shape {A.shape}")


def _check_magnitude(mx, name, what):
    if mx > MAX_MAGNITUDE:
        raise ValueError(f"{name}: {what} of magnitude {float(mx):.3g} overflow when squared; "
                         f"expected |x| <= {MAX_MAGNITUDE:g} -- rescale the input")


def as_vertices(V, *, name: str = "V", dim: int = 3) -> np.ndarray:
    """Validate vertex positions: (n, dim) finite float64, n >= 1."""
    return as_points(V, name=name, dim=dim)


def as_faces(F, *, n_vertices: int | None = None, name: str = "F", allow_empty: bool = False,
             degree: int = 3) -> np.ndarray:
    """Validate a face array: (m, degree) int64, indices in ``[0, n_vertices)``.

    A face that repeats a vertex (e.g. ``[0, 0, 1]``) is rejected: it is not a
    triangle.  Float arrays are rejected even if integral, because they usually
    mean that ``V`` and ``F`` were swapped.
    """
    try:
        A = np.asarray(F)
    except Exception as exc:
        raise ValueError(f"{name}: could not convert to an array ({exc}); "
                         f"expected an (m, {degree}) integer array") from None
    if A.dtype == bool or not np.issubdtype(A.dtype, np.integer):
        raise ValueError(f"{name}: expected an integer (m, {degree}) array of vertex indices, "
                         f"got {_describe(A)}")
    if A.ndim != 2 or A.shape[1] != degree:
        raise ValueError(f"{name}: expected an array of shape (m, {degree}), got shape {A.shape}")
    if A.shape[0] == 0 and not allow_empty:
        raise ValueError(f"{name}: is empty (shape {A.shape}); expected at least one face")
    A = np.ascontiguousarray(A, dtype=np.int64)
    if A.size:
        lo = A.min()
        if lo < 0:
            f = int(np.argwhere(A < 0)[0][0])
            raise ValueError(f"{name}: negative vertex index {lo} (face {f}); expected indices >= 0")
        if n_vertices is not None and A.max() >= n_vertices:
            f, c = np.argwhere(A >= n_vertices)[0]
            raise ValueError(f"{name}: vertex index {A[f, c]} (face {f}) is out of range; "
                             f"expected indices in [0, {n_vertices}) for {n_vertices} vertices")
        if degree == 3:                       # cheaper than sorting every row
            rep = (A[:, 0] == A[:, 1]) | (A[:, 1] == A[:, 2]) | (A[:, 0] == A[:, 2])
        else:
            S = np.sort(A, axis=1)
            rep = np.any(S[:, 1:] == S[:, :-1], axis=1)
        if rep.any():
            f = int(np.flatnonzero(rep)[0])
            raise ValueError(f"{name}: face {f} = {A[f].tolist()} repeats a vertex; "
                             f"expected {degree} distinct vertex indices per face")
    return A


def check_mesh(V, F, *, dim: int = 3) -> tuple[np.ndarray, np.ndarray]:
    """Validate a triangle mesh ``(V, F)`` and return ``(V float64, F int64)``."""
    V = as_vertices(V, dim=dim)
    F = as_faces(F, n_vertices=V.shape[0])
    return V, F


def as_index(i, n: int, *, name: str = "index") -> int:
    """Validate a single index into a range of length ``n``."""
    if isinstance(i, (bool, np.bool_)) or not isinstance(i, (numbers.Integral, np.integer)):
        raise ValueError(f"{name}: expected an integer index, got {i!r} ({type(i).__name__})")
    i = int(i)
    if not 0 <= i < n:
        raise ValueError(f"{name}: {i} is out of range; expected an index in [0, {n})")
    return i


def as_indices(idx, n: int, *, name: str = "indices", allow_empty: bool = False) -> np.ndarray:
    """Validate an array of indices into a range of length ``n``; returns int64 (k,)."""
    A = np.atleast_1d(np.asarray(idx))
    if A.dtype == bool and A.shape == (n,):
        A = np.flatnonzero(A)
    elif A.dtype == bool or not np.issubdtype(A.dtype, np.integer):
        if A.size == 0:
            A = A.astype(np.int64)
        else:
            raise ValueError(f"{name}: expected integer indices, got {_describe(A)}")
    if A.ndim != 1:
        raise ValueError(f"{name}: expected a 1-D array of indices, got shape {A.shape}")
    if A.size == 0 and not allow_empty:
        raise ValueError(f"{name}: is empty; expected at least one index")
    if A.size and (A.min() < 0 or A.max() >= n):
        bad = A[(A < 0) | (A >= n)][0]
        raise ValueError(f"{name}: {bad} is out of range; expected indices in [0, {n})")
    return A.astype(np.int64)


def as_field(u, n: int, *, name: str = "u", allow_matrix: bool = False) -> np.ndarray:
    """Validate a per-element scalar field of length ``n`` (or (n, k) if allowed)."""
    try:
        A = np.asarray(u)
    except Exception as exc:  # ragged lists etc.
        raise ValueError(f"{name}: could not convert to an array ({exc}); "
                         f"expected a numeric array of length {n}") from None
    _check_real_dtype(A, name, f"array of length {n}")
    ok = A.ndim == 1 or (allow_matrix and A.ndim == 2)
    if not ok or A.shape[0] != n:
        want = f"({n},)" + (f" or ({n}, k)" if allow_matrix else "")
        raise ValueError(f"{name}: expected shape {want}, got shape {A.shape}")
    A = np.ascontiguousarray(A, dtype=np.float64)
    if A.size:
        lo, hi = A.min(), A.max()
        if not (np.isfinite(lo) and np.isfinite(hi)):
            raise ValueError(f"{name}: contains NaN or inf at index {int(np.argwhere(~np.isfinite(A))[0][0])}; "
                             "expected finite values")
        _check_magnitude(max(-lo, hi), name, "values")
    return A


def as_params(t, *, name: str = "t", lo: float | None = None, hi: float | None = None) -> np.ndarray:
    """Validate real parameter value(s) of any shape (curve/surface parameters, levels, knots).

    Refuses boolean, complex, string and object input (a boolean is not a
    parameter), NaN and inf, magnitudes above :data:`MAX_MAGNITUDE`, and, when
    ``lo``/``hi`` are given, values outside ``[lo, hi]``.

    Returns
    -------
    T : float64 ndarray of the input's shape (0-d for a scalar).

    Examples
    --------
    >>> as_params([0.0, 0.5]).tolist()
    [0.0, 0.5]
    >>> as_params(True)
    Traceback (most recent call last):
        ...
    ValueError: t: expected real numeric parameter value(s), got boolean array of shape ()
    """
    try:
        A = np.asarray(t)
    except Exception as exc:  # ragged lists etc.
        raise ValueError(f"{name}: could not convert to an array ({exc}); expected real parameter value(s)") from None
    _check_real_dtype(A, name, "", what="parameter value(s)")
    A = np.asarray(A, dtype=np.float64)
    if A.size:
        a, b = A.min(), A.max()
        if not (np.isfinite(a) and np.isfinite(b)):
            raise ValueError(f"{name}: contains NaN or inf; expected finite parameter values")
        _check_magnitude(max(-a, b), name, "values")
        if (lo is not None and a < lo) or (hi is not None and b > hi):
            bad = a if lo is not None and a < lo else b
            raise ValueError(f"{name}: {float(bad)!r} is outside the domain [{lo}, {hi}]; "
                             "expected values inside the domain")
    return A


def as_real(x, *, name: str) -> float:
    """Validate a finite real number (not a bool, not a string, |x| <= MAX_MAGNITUDE)."""
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, (numbers.Real, np.floating, np.integer)):
        raise ValueError(f"{name}: expected a real number, got {x!r} ({type(x).__name__})")
    x = float(x)
    if not np.isfinite(x):
        raise ValueError(f"{name}: got {x}; expected a finite real number")
    _check_magnitude(abs(x), name, "value")
    return x


def as_positive(x, *, name: str, allow_zero: bool = False) -> float:
    """Validate a finite positive (or non-negative) real number."""
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, (numbers.Real, np.floating, np.integer)):
        raise ValueError(f"{name}: expected a real number, got {x!r}")
    x = float(x)
    if not np.isfinite(x) or x < 0 or (x == 0 and not allow_zero):
        want = "a finite number >= 0" if allow_zero else "a finite number > 0"
        raise ValueError(f"{name}: got {x}; expected {want}")
    return x


def as_nonnegative_int(k, *, name: str, minimum: int = 0, maximum: int | None = None) -> int:
    """Validate an integer in ``[minimum, maximum]``."""
    if isinstance(k, (bool, np.bool_)) or not isinstance(k, (numbers.Integral, np.integer)):
        raise ValueError(f"{name}: expected an integer, got {k!r} ({type(k).__name__})")
    k = int(k)
    if k < minimum or (maximum is not None and k > maximum):
        hi = "" if maximum is None else f" and <= {maximum}"
        raise ValueError(f"{name}: got {k}; expected an integer >= {minimum}{hi}")
    return k


def as_choice(value, choices, *, name: str):
    """Validate that ``value`` is one of ``choices`` (strings)."""
    if value not in choices:
        raise ValueError(f"{name}: got {value!r}; expected one of {', '.join(map(repr, choices))}")
    return value


def as_distance_field(u, n: int, *, name: str = "u") -> np.ndarray:
    """Validate a distance field on ``n`` vertices: float64, ``+inf`` allowed where it is unreached.

    NaN and ``-inf`` are refused (naming the first vertex that has one); a wrong shape or
    dtype gets :func:`as_field`'s message.

    Examples
    --------
    >>> as_distance_field([0.0, 1.5, np.inf], 3).tolist()
    [0.0, 1.5, inf]
    """
    A = np.asarray(u)
    if A.dtype.kind in "fiu" and A.ndim == 1 and A.shape[0] == n:
        A = A.astype(np.float64)
        bad = np.flatnonzero(np.isnan(A) | (A == -np.inf))
        if bad.size:
            raise ValueError(f"{name}: contains {A[bad[0]]} at vertex {int(bad[0])} ({bad.size} such values); "
                             "expected a distance field: finite values, or +inf on unreached vertices")
        return A
    return as_field(u, n, name=name)          # its message for a wrong shape or dtype
