"""Splines: Bezier curves, B-splines, NURBS and tensor-product surfaces (course notes §13).

The chapter in one module, in the order of the course notes:

* §13.1 Bernstein basis and Bezier curves: :func:`bernstein`,
  :func:`bernstein_derivative`, :func:`bernstein_matrix`, :func:`bezier`,
  :func:`bezier_derivative`.
* §13.2 de Casteljau: :func:`de_casteljau` (all levels), :func:`split_bezier`,
  :func:`subdivide_bezier`.
* §13.3 Bezier splines: :func:`bezier_spline_enforce`, :func:`bezier_spline_continuity`.
* §13.4 B-splines: :func:`bspline_basis` (Cox–de Boor), :func:`uniform_knots`,
  :func:`open_uniform_knots`, :func:`periodic_knots`, :func:`periodic_control_points`,
  :func:`bspline_derivative`.
* §13.5 de Boor: :func:`bspline` (vectorized), :func:`de_boor` (all levels).
* §13.6 knot insertion: :func:`insert_knot` (Boehm), :func:`insert_knots` (Oslo).
* §13.7 surfaces: :func:`bezier_surface`, :func:`bspline_surface`.
* Beyond the notes: :func:`elevate_degree`, :func:`rational_bezier`, :func:`nurbs`,
  :func:`nurbs_circle`.

Conventions
-----------
* Control points ``P`` are an ``(n + 1, d)`` array for a Bezier curve of degree ``n``
  and an ``(n_ctrl, d)`` array for a B-spline, for any dimension ``d``.
* Parameters ``t`` may be a scalar or an array of any shape; curve values have shape
  ``t.shape + (d,)``.
* A knot vector has ``n_ctrl + degree + 1`` non-decreasing entries
  ``u_0 <= ... <= u_m``; the curve is defined on the domain ``[u_p, u_{n_ctrl}]``.
* **Parameters outside the domain raise ``ValueError``** (``[0, 1]`` for Bezier
  curves, ``[u_p, u_{n_ctrl}]`` for B-splines).  Nothing is clamped silently.
  The right end of the domain is included (the last non-empty knot span is used).

References
----------
.. [1] L. Piegl and W. Tiller, *The NURBS Book*, 2nd ed., Springer, 1997.
.. [2] G. Farin, *Curves and Surfaces for CAGD*, 5th ed., Morgan Kaufmann, 2002.
.. [3] T. Lyche and K. Mørken, *Spline Methods* (draft), Univ. of Oslo, 2008.
.. [4] E. Cohen, T. Lyche and R. Riesenfeld, "Discrete B-splines and subdivision
   techniques in computer-aided geometric design and computer graphics",
   *Computer Graphics and Image Processing* 14 (1980) 87–111 (the Oslo algorithm).
.. [5] W. Boehm, "Inserting new knots into B-spline curves", *Computer-Aided Design*
   12 (1980) 199–201.
"""
from __future__ import annotations

import numbers

import numpy as np
from scipy.special import comb

from ._validate import as_choice, as_field, as_nonnegative_int, as_params, as_points, as_positive

__all__ = [
    "bernstein", "bernstein_derivative", "bernstein_matrix", "bezier", "bezier_derivative",
    "de_casteljau", "split_bezier", "subdivide_bezier", "elevate_degree",
    "bezier_spline_enforce", "bezier_spline_continuity",
    "rational_bezier",
    "bspline_basis", "bspline", "de_boor", "bspline_derivative",
    "uniform_knots", "open_uniform_knots", "periodic_knots", "periodic_control_points",
    "insert_knot", "insert_knots",
    "nurbs", "nurbs_circle",
    "bezier_surface", "bspline_surface",
]

CONTINUITIES = ("C0", "G1", "C1", "C2")
_CHUNK = 8192   # parameters per block in bspline (temporaries stay in cache)


# --------------------------------------------------------------------------- validation
def _as_params(t, lo: float, hi: float, *, name: str = "t") -> np.ndarray:
    """Finite float parameters inside the closed domain ``[lo, hi]`` (any shape)."""
    T = as_params(t, name=name)                  # real (not bool/complex/str), finite
    if T.size and (T.min() < lo or T.max() > hi):
        bad = T[(T < lo) | (T > hi)].flat[0]
        raise ValueError(f"{name}: {bad!r} is outside the domain [{lo}, {hi}]; "
                         "parameters are not clamped, pass values inside the domain")
    return T


def _as_degree(degree, n_ctrl: int | None = None, *, name: str = "degree") -> int:
    p = as_nonnegative_int(degree, name=name)
    if n_ctrl is not None and p >= n_ctrl:
        raise ValueError(f"{name}: got {p} with {n_ctrl} control points; expected "
                         f"degree <= n_ctrl - 1 = {n_ctrl - 1} (a degree-p B-spline needs "
                         f"at least p + 1 control points)")
    return p


def as_knots(knots, degree: int, n_ctrl: int, *, name: str = "knots") -> np.ndarray:
    """A valid knot vector for ``n_ctrl`` control points of degree ``degree`` (§13.3), as a float array.

    ``n_ctrl + degree + 1`` finite, non-decreasing values with a non-empty domain
    ``[u_degree, u_n_ctrl]``; otherwise a ValueError naming ``name`` says what is wrong.
    Used by every B-spline function here and by the chapter 13 widget; not in ``__all__``.
    """
    U = as_params(knots, name=name)              # real (not bool/complex/str), finite
    if U.ndim != 1:
        raise ValueError(f"{name}: expected a 1-D knot vector, got shape {U.shape}")
    want = n_ctrl + degree + 1
    if U.size != want:
        raise ValueError(f"{name}: got {U.size} knots for {n_ctrl} control points of degree "
                         f"{degree}; expected n_ctrl + degree + 1 = {want}")
    if not np.all(np.isfinite(U)):
        raise ValueError(f"{name}: contains NaN or inf; expected finite knots")
    dec = np.flatnonzero(np.diff(U) < 0)
    if dec.size:
        i = int(dec[0])
        raise ValueError(f"{name}: decreasing at index {i + 1} ({U[i]} > {U[i + 1]}); "
                         "expected a non-decreasing knot vector")
    if not U[degree] < U[n_ctrl]:
        raise ValueError(f"{name}: the domain [u_p, u_n] = [{U[degree]}, {U[n_ctrl]}] is empty; "
                         "expected u_degree < u_n_ctrl")
    return np.ascontiguousarray(U)


def _as_spline(P, knots, degree, *, name: str = "P"):
    P = as_points(P, name=name)
    p = _as_degree(degree, P.shape[0])
    U = as_knots(knots, p, P.shape[0])
    return P, U, p


def _span(U: np.ndarray, p: int, n: int, t: np.ndarray) -> np.ndarray:
    """Knot span index ``k`` with ``u_k <= t < u_{k+1}`` (last non-empty span at ``t = u_n``)."""
    last = int(np.searchsorted(U, U[n], side="left")) - 1
    # search only the knots that can start a span of the domain: u_p .. u_last
    k = np.searchsorted(U[p + 1:last + 1], t, side="right")
    k += p
    return k


# --------------------------------------------------------------------------- §13.1 Bernstein
def _bern(n: int, i, T: np.ndarray) -> np.ndarray:
    """B_{i,n}(T) with the convention B_{i,n} = 0 for i < 0 or i > n."""
    if n < 0 or i < 0 or i > n:
        return np.zeros_like(T)
    return comb(n, i, exact=False) * T ** i * (1.0 - T) ** (n - i)


def bernstein(n, i, t):
    r"""Bernstein polynomial :math:`B_{i,n}(t)` (§13.1.2).

    Parameters
    ----------
    n : int
        Degree, ``n >= 0``.
    i : int
        Index, ``0 <= i <= n``.
    t : float or array_like, any shape
        Parameters in ``[0, 1]``.

    Returns
    -------
    B : ndarray, shape of ``t``

    Raises
    ------
    ValueError
        ``n`` negative, ``i`` outside ``[0, n]`` or ``t`` outside ``[0, 1]``.

    Notes
    -----
    .. math:: B_{i,n}(t) = \binom{n}{i} t^i (1-t)^{n-i},\qquad
              B_{i,n}(t) = (1-t) B_{i,n-1}(t) + t B_{i-1,n-1}(t),

    with :math:`B_{0,0} = 1` and :math:`B_{i,n} = 0` for :math:`i \notin [0, n]`.
    Symmetry: :math:`B_{i,n}(t) = B_{n-i,n}(1-t)`.

    References
    ----------
    Farin, *Curves and Surfaces for CAGD*, §5.1.

    Examples
    --------
    >>> float(bernstein(3, 1, 0.5))
    0.375
    """
    n = as_nonnegative_int(n, name="n")
    i = as_nonnegative_int(i, name="i", maximum=n)
    return _bern(n, i, _as_params(t, 0.0, 1.0))


def bernstein_derivative(n, i, t, *, order=1):
    r"""Derivative of order ``order`` of the Bernstein polynomial :math:`B_{i,n}` (§13.1.2).

    Parameters
    ----------
    n, i : int
        Degree and index, ``0 <= i <= n``.
    t : float or array_like, any shape
        Parameters in ``[0, 1]``.
    order : int, keyword-only
        Derivative order ``k >= 0`` (``k > n`` gives zero).

    Returns
    -------
    dB : ndarray, shape of ``t``

    Notes
    -----
    .. math:: B'_{i,n}(t) = n\,\bigl(B_{i-1,n-1}(t) - B_{i,n-1}(t)\bigr),\qquad
              B^{(k)}_{i,n}(t) = \frac{n!}{(n-k)!}\sum_{j=0}^{k} (-1)^{k-j}\binom{k}{j}
              B_{i-j,n-k}(t).

    The factor :math:`n` is missing in the course notes.

    References
    ----------
    Farin, *Curves and Surfaces for CAGD*, §5.3.

    Examples
    --------
    >>> float(bernstein_derivative(3, 0, 0.0))   # d/dt (1-t)^3 at 0
    -3.0
    """
    n = as_nonnegative_int(n, name="n")
    i = as_nonnegative_int(i, name="i", maximum=n)
    k = as_nonnegative_int(order, name="order")
    T = _as_params(t, 0.0, 1.0)
    if k > n:
        return np.zeros_like(T)
    out = np.zeros_like(T)
    for j in range(k + 1):
        out = out + (-1) ** (k - j) * comb(k, j) * _bern(n - k, i - j, T)
    return comb(n, k) * float(np.prod(np.arange(1, k + 1))) * out


def bernstein_matrix(n, t):
    r"""All Bernstein polynomials of degree ``n`` at the parameters ``t`` (§13.1.2).

    Parameters
    ----------
    n : int
        Degree.
    t : array_like, (N,)
        Parameters in ``[0, 1]`` (a scalar is treated as ``N = 1``).

    Returns
    -------
    B : ndarray, (N, n + 1)
        ``B[k, i] = B_{i,n}(t_k)``; rows sum to one (partition of unity).

    Notes
    -----
    :math:`B_{ki} = \binom{n}{i} t_k^i (1-t_k)^{n-i}`.  The collocation matrix of
    equispaced parameters becomes exponentially ill-conditioned as ``n`` grows,
    which is one reason why high-degree Bezier curves are impractical.

    References
    ----------
    Farin, *Curves and Surfaces for CAGD*, §5.1.

    Examples
    --------
    >>> bernstein_matrix(2, [0.0, 0.5]).tolist()
    [[1.0, 0.0, 0.0], [0.25, 0.5, 0.25]]
    """
    n = as_nonnegative_int(n, name="n")
    T = np.atleast_1d(_as_params(t, 0.0, 1.0)).reshape(-1, 1)
    i = np.arange(n + 1)
    return comb(n, i) * T ** i * (1.0 - T) ** (n - i)


def bezier(P, t):
    r"""Evaluate a Bezier curve in Bernstein form (§13.1.2).

    Parameters
    ----------
    P : array_like, (n + 1, d)
        Control points of a degree-``n`` curve.
    t : float or array_like, any shape
        Parameters in ``[0, 1]``.

    Returns
    -------
    X : ndarray, ``t.shape + (d,)``

    Notes
    -----
    .. math:: s(t) = \sum_{i=0}^{n} B_{i,n}(t)\, \mathbf p_i .

    References
    ----------
    Farin, *Curves and Surfaces for CAGD*, §5.1.

    Examples
    --------
    >>> bezier([[0, 0], [1, 2], [2, 0]], 0.5).tolist()
    [1.0, 1.0]
    """
    P = as_points(P)
    T = _as_params(t, 0.0, 1.0)
    B = bernstein_matrix(P.shape[0] - 1, T.ravel())
    return (B @ P).reshape(T.shape + (P.shape[1],))


def bezier_derivative(P, *, order=1):
    r"""Control points of the derivative (hodograph) of a Bezier curve (§13.1.2).

    Parameters
    ----------
    P : array_like, (n + 1, d)
    order : int, keyword-only
        Derivative order ``k`` with ``0 <= k <= n``.

    Returns
    -------
    Q : ndarray, (n + 1 - k, d)
        Control points of :math:`s^{(k)}`, a Bezier curve of degree ``n - k``.

    Notes
    -----
    :math:`s'(t) = n \sum_{i=0}^{n-1} B_{i,n-1}(t)\,(\mathbf p_{i+1} - \mathbf p_i)`, so
    :math:`s'(0) = n(\mathbf p_1 - \mathbf p_0)` and :math:`s'(1) = n(\mathbf p_n - \mathbf p_{n-1})`
    (the endpoint tangents).

    References
    ----------
    Farin, *Curves and Surfaces for CAGD*, §5.3.

    Examples
    --------
    >>> bezier_derivative([[0, 0], [1, 2], [2, 0]]).tolist()
    [[2.0, 4.0], [2.0, -4.0]]
    """
    Q = as_points(P)
    k = as_nonnegative_int(order, name="order", maximum=Q.shape[0] - 1)
    for _ in range(k):
        Q = (Q.shape[0] - 1) * np.diff(Q, axis=0)
    return Q


# --------------------------------------------------------------------------- §13.2 de Casteljau
def de_casteljau(P, t):
    r"""All levels of the de Casteljau algorithm (§13.2).

    Parameters
    ----------
    P : array_like, (n + 1, d)
    t : float or array_like, any shape
        Parameters in ``[0, 1]``.

    Returns
    -------
    levels : list of n + 1 ndarrays
        ``levels[r]`` has shape ``t.shape + (n + 1 - r, d)`` and holds the points
        :math:`\mathbf b_0^r, \dots, \mathbf b_{n-r}^r`; ``levels[n][..., 0, :]`` is
        the curve point :math:`s(t)` and ``levels[0]`` the control polygon.

    Notes
    -----
    .. math:: \mathbf b_i^0 = \mathbf p_i,\quad
              \mathbf b_i^r = (1-t)\,\mathbf b_i^{r-1} + t\,\mathbf b_{i+1}^{r-1},\quad
              s(t) = \mathbf b_0^n .

    Only convex combinations are used: the algorithm is numerically stable.

    References
    ----------
    P. de Casteljau, *Outillages méthodes calcul*, Citroën, 1959; Farin §4.1.

    Examples
    --------
    >>> L = de_casteljau([[0, 0], [1, 2], [2, 0]], 0.5)
    >>> [l.shape for l in L], L[-1][0].tolist()
    ([(3, 2), (2, 2), (1, 2)], [1.0, 1.0])
    """
    P = as_points(P)
    T = _as_params(t, 0.0, 1.0)[..., None, None]
    b = np.broadcast_to(P, T.shape[:-2] + P.shape).copy()
    levels = [b]
    for _ in range(P.shape[0] - 1):
        b = (1.0 - T) * b[..., :-1, :] + T * b[..., 1:, :]
        levels.append(b)
    return levels


def split_bezier(P, t):
    r"""Split a Bezier curve at ``t`` into two Bezier curves of the same degree (§13.2).

    Parameters
    ----------
    P : array_like, (n + 1, d)
    t : float
        Split parameter in ``[0, 1]``.

    Returns
    -------
    left, right : ndarray, (n + 1, d)
        ``left`` describes :math:`s([0, t])`, ``right`` describes :math:`s([t, 1])`,
        each reparametrized over ``[0, 1]``.

    Notes
    -----
    ``left = (b_0^0, b_0^1, ..., b_0^n)`` (first points of every level) and
    ``right = (b_0^n, b_1^{n-1}, ..., b_n^0)`` (last points of every level).

    References
    ----------
    Farin, *Curves and Surfaces for CAGD*, §4.6 (subdivision).

    Examples
    --------
    >>> left, right = split_bezier([[0, 0], [1, 2], [2, 0]], 0.5)
    >>> left.tolist(), right.tolist()
    ([[0.0, 0.0], [0.5, 1.0], [1.0, 1.0]], [[1.0, 1.0], [1.5, 1.0], [2.0, 0.0]])
    """
    if np.ndim(t) != 0:
        raise ValueError(f"t: expected a single split parameter, got shape {np.shape(t)}")
    levels = de_casteljau(P, t)
    left = np.stack([lv[0] for lv in levels])
    right = np.stack([lv[-1] for lv in levels[::-1]])
    return left, right


def subdivide_bezier(P, *, levels=1, t=0.5):
    r"""Recursive subdivision of a Bezier curve (§13.2).

    Parameters
    ----------
    P : array_like, (n + 1, d)
    levels : int, keyword-only
        Number of recursive splits ``k`` (``0 <= k <= 20``).
    t : float, keyword-only
        Split parameter used at every step (``0 < t < 1``; ``1/2`` in the notes).

    Returns
    -------
    polygons : ndarray, (2**k, n + 1, d)
        Control polygons of the pieces, in curve order.  As ``k`` grows they
        converge (quadratically in the piece length) to the curve itself.

    Notes
    -----
    Each step replaces every polygon by the two polygons of :func:`split_bezier`.
    For ``t = 1/2`` the distance between the polygons and the curve shrinks by
    about a factor 4 per level.

    References
    ----------
    J. Lane and R. Riesenfeld, "A theoretical development for the computer generation
    and display of piecewise polynomial surfaces", *IEEE PAMI* 2 (1980) 35–46.

    Examples
    --------
    >>> subdivide_bezier([[0, 0], [1, 2], [2, 0]], levels=2).shape
    (4, 3, 2)
    """
    P = as_points(P)
    k = as_nonnegative_int(levels, name="levels", maximum=20)
    t = float(_as_params(t, 0.0, 1.0))
    if not 0.0 < t < 1.0:
        raise ValueError(f"t: got {t}; expected a split parameter strictly inside (0, 1)")
    polys = P[None]
    n = P.shape[0] - 1
    for _ in range(k):
        b = polys
        left, right = [b[:, 0]], [b[:, -1]]
        for _ in range(n):
            b = (1.0 - t) * b[:, :-1] + t * b[:, 1:]
            left.append(b[:, 0])
            right.append(b[:, -1])
        L = np.stack(left, axis=1)
        R = np.stack(right[::-1], axis=1)
        polys = np.stack([L, R], axis=1).reshape(-1, n + 1, P.shape[1])
    return polys


def elevate_degree(P, *, times=1):
    r"""Degree elevation of a Bezier curve: same curve, one more control point (beyond §13).

    Parameters
    ----------
    P : array_like, (n + 1, d)
    times : int, keyword-only
        How many times to elevate (``>= 0``).

    Returns
    -------
    Q : ndarray, (n + 1 + times, d)

    Notes
    -----
    .. math:: \mathbf q_i = \frac{i}{n+1}\,\mathbf p_{i-1} + \Bigl(1 - \frac{i}{n+1}\Bigr)\mathbf p_i,
              \qquad i = 0, \dots, n+1 .

    Repeated elevation makes the control polygon converge to the curve (slowly).

    References
    ----------
    Farin, *Curves and Surfaces for CAGD*, §5.7.

    Examples
    --------
    >>> elevate_degree([[0, 0], [2, 2]]).tolist()
    [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]
    """
    Q = as_points(P)
    r = as_nonnegative_int(times, name="times")
    for _ in range(r):
        n = Q.shape[0] - 1
        a = (np.arange(1, n + 1) / (n + 1))[:, None]
        Q = np.vstack([Q[:1], a * Q[:-1] + (1.0 - a) * Q[1:], Q[-1:]])
    return Q


def rational_bezier(P, w, t):
    r"""Evaluate a rational Bezier curve (beyond §13).

    Parameters
    ----------
    P : array_like, (n + 1, d)
    w : array_like, (n + 1,)
        Positive weights.
    t : float or array_like, any shape
        Parameters in ``[0, 1]``.

    Returns
    -------
    X : ndarray, ``t.shape + (d,)``

    Notes
    -----
    .. math:: s(t) = \frac{\sum_i w_i B_{i,n}(t)\,\mathbf p_i}{\sum_i w_i B_{i,n}(t)} .

    A quadratic with weights :math:`(1, \cos\theta, 1)` and control points on the
    tangent lines is an exact circular arc of angle :math:`2\theta`.

    References
    ----------
    Piegl & Tiller, *The NURBS Book*, §1.4 and §7.2.

    Examples
    --------
    >>> X = rational_bezier([[1, 0], [1, 1], [0, 1]], [1, 2 ** -0.5, 1], [0.0, 0.3, 1.0])
    >>> np.allclose(np.linalg.norm(X, axis=1), 1)
    True
    """
    P = as_points(P)
    W = _as_weights(w, P.shape[0])
    H = bezier(np.hstack([P * W[:, None], W[:, None]]), t)
    return H[..., :-1] / H[..., -1:]


def _as_weights(w, n: int) -> np.ndarray:
    W = as_field(w, n, name="w")
    if np.any(W <= 0):
        i = int(np.flatnonzero(W <= 0)[0])
        raise ValueError(f"w: weight {i} is {W[i]}; expected positive weights")
    return W


# --------------------------------------------------------------------------- §13.3 Bezier splines
def _as_segments(segments):
    if isinstance(segments, np.ndarray) and segments.ndim == 3:
        segs = [as_points(s, name=f"segments[{k}]") for k, s in enumerate(segments)]
    else:
        try:
            segs = [as_points(s, name=f"segments[{k}]", min_count=2) for k, s in enumerate(segments)]
        except TypeError:
            raise ValueError("segments: expected a sequence of (n + 1, d) control polygons") from None
    if len(segs) == 0:
        raise ValueError("segments: is empty; expected at least one Bezier segment")
    d = {s.shape[1] for s in segs}
    if len(d) != 1:
        raise ValueError(f"segments: control points have different dimensions {sorted(d)}; "
                         "expected the same d for every segment")
    for k, s in enumerate(segs):
        if s.shape[0] < 2:
            raise ValueError(f"segments[{k}]: has {s.shape[0]} point(s); expected at least 2")
    return segs


def _as_continuity(continuity, n_joins: int):
    if isinstance(continuity, str):
        as_choice(continuity, CONTINUITIES, name="continuity")
        return [continuity] * n_joins
    cont = list(continuity)
    if len(cont) != n_joins:
        raise ValueError(f"continuity: got {len(cont)} values for {n_joins} joins; expected "
                         "one string or one value per join")
    for c in cont:
        as_choice(c, CONTINUITIES, name="continuity")
    return cont


def _enforce_join(A, B, c, *, move_right: bool):
    """Enforce continuity ``c`` between segment A (left) and B (right); returns copies."""
    A, B = A.copy(), B.copy()
    na, nb = A.shape[0] - 1, B.shape[0] - 1
    if c == "C2" and (na < 2 or nb < 2):
        raise ValueError(f"continuity: C2 needs segments of degree >= 2, got degrees {na} and {nb}")
    if move_right:
        handle = np.linalg.norm(B[1] - B[0])       # length kept by G1
        B[0] = A[-1]
        if c == "G1":
            d = A[-1] - A[-2]
            nd = np.linalg.norm(d)
            if nd > 0:
                length = handle or nd * na / nb
                B[1] = B[0] + length * d / nd
        elif c in ("C1", "C2"):
            B[1] = B[0] + na / nb * (A[-1] - A[-2])
        if c == "C2":
            ratio = na * (na - 1) / (nb * (nb - 1))
            B[2] = 2 * B[1] - B[0] + ratio * (A[-1] - 2 * A[-2] + A[-3])
    else:
        handle = np.linalg.norm(A[-1] - A[-2])
        A[-1] = B[0]
        if c == "G1":
            e = B[1] - B[0]
            ne = np.linalg.norm(e)
            if ne > 0:
                length = handle or ne * nb / na
                A[-2] = A[-1] - length * e / ne
        elif c in ("C1", "C2"):
            A[-2] = A[-1] - nb / na * (B[1] - B[0])
        if c == "C2":
            ratio = nb * (nb - 1) / (na * (na - 1))
            A[-3] = 2 * A[-2] - A[-1] + ratio * (B[2] - 2 * B[1] + B[0])
    return A, B


def bezier_spline_enforce(segments, continuity="C1", *, fixed=0):
    r"""Enforce C0/G1/C1/C2 joins of a Bezier spline by moving neighbouring points (§13.3).

    Parameters
    ----------
    segments : sequence of array_like, each (n_k + 1, d)
        Control polygons of consecutive Bezier segments (degrees may differ), each
        parametrized over an interval of unit length.
    continuity : {'C0', 'G1', 'C1', 'C2'} or sequence of those
        One value for every join, or one value per join (``len(segments) - 1``).
    fixed : int, keyword-only
        Index of the segment that is not modified.  Constraints propagate outwards
        from it: a join to its right moves the first points of the right segment,
        a join to its left moves the last points of the left segment.

    Returns
    -------
    segments : list of ndarray
        New control polygons (the input is not modified).

    Raises
    ------
    ValueError
        Unknown continuity, C2 with a segment of degree < 2, bad shapes.

    Notes
    -----
    For segments :math:`\mathbf a` (degree :math:`n`) and :math:`\mathbf b`
    (degree :math:`m`) joined at :math:`\mathbf a_n = \mathbf b_0` (C0):

    * G1: :math:`\mathbf b_1 - \mathbf b_0` is a positive multiple of
      :math:`\mathbf a_n - \mathbf a_{n-1}` (the length of the moved handle is kept);
    * C1: :math:`m(\mathbf b_1 - \mathbf b_0) = n(\mathbf a_n - \mathbf a_{n-1})`;
    * C2: additionally :math:`m(m-1)(\mathbf b_2 - 2\mathbf b_1 + \mathbf b_0)
      = n(n-1)(\mathbf a_n - 2\mathbf a_{n-1} + \mathbf a_{n-2})`.

    For cubic segments C2 fixes three of the four points of every following segment:
    local control is lost, the motivation for B-splines.  A degenerate (zero-length)
    fixed tangent leaves a G1 join merely C0.

    References
    ----------
    Farin, *Curves and Surfaces for CAGD*, §7.2 and §8.

    Examples
    --------
    >>> a = [[0, 0], [1, 1], [2, 1], [3, 0]]; b = [[3, 0], [3, -1], [5, -1], [6, 0]]
    >>> bezier_spline_enforce([a, b], "C1")[1][1].tolist()
    [4.0, -1.0]
    """
    segs = _as_segments(segments)
    cont = _as_continuity(continuity, len(segs) - 1)
    s = as_nonnegative_int(fixed, name="fixed", maximum=len(segs) - 1)
    for j in range(s, len(segs) - 1):           # joins to the right of the fixed segment
        segs[j], segs[j + 1] = _enforce_join(segs[j], segs[j + 1], cont[j], move_right=True)
    for j in range(s - 1, -1, -1):              # joins to its left
        segs[j], segs[j + 1] = _enforce_join(segs[j], segs[j + 1], cont[j], move_right=False)
    return segs


def bezier_spline_continuity(segments, *, tol=1e-9):
    r"""Continuity reached at every join of a Bezier spline (§13.3).

    Parameters
    ----------
    segments : sequence of array_like, each (n_k + 1, d)
    tol : float, keyword-only
        Relative tolerance.

    Returns
    -------
    levels : list of str
        For each join the highest of ``'C2', 'C1', 'G1', 'C0', 'none'`` that holds
        (with unit parameter intervals, see :func:`bezier_spline_enforce`).

    Notes
    -----
    C1 implies G1 when the tangent is non-zero; the strongest property is reported.

    References
    ----------
    Farin, *Curves and Surfaces for CAGD*, §7.2.

    Examples
    --------
    >>> bezier_spline_continuity([[[0, 0], [1, 0]], [[1, 0], [3, 0]]])
    ['G1']
    """
    segs = _as_segments(segments)
    tol = as_positive(tol, name="tol")
    out = []
    for A, B in zip(segs[:-1], segs[1:]):
        na, nb = A.shape[0] - 1, B.shape[0] - 1
        scale = max(np.abs(A).max(), np.abs(B).max(), 1.0) * tol
        if np.linalg.norm(A[-1] - B[0]) > scale:
            out.append("none")
            continue
        da, db = na * (A[-1] - A[-2]), nb * (B[1] - B[0])
        if np.linalg.norm(da - db) <= scale * max(na, nb):
            c2 = na >= 2 and nb >= 2 and np.linalg.norm(
                na * (na - 1) * (A[-1] - 2 * A[-2] + A[-3])
                - nb * (nb - 1) * (B[2] - 2 * B[1] + B[0])) <= scale * max(na, nb) ** 2
            out.append("C2" if c2 else "C1")
            continue
        la, lb = np.linalg.norm(da), np.linalg.norm(db)
        g1 = la > 0 and lb > 0 and abs(la * lb - da @ db) <= tol * la * lb
        out.append("G1" if g1 else "C0")
    return out


# --------------------------------------------------------------------------- §13.4 B-splines
def uniform_knots(n_ctrl, degree):
    r"""Uniform (unclamped) knot vector with domain ``[0, 1]`` (§13.4).

    Parameters
    ----------
    n_ctrl : int
        Number of control points.
    degree : int
        Degree ``p < n_ctrl``.

    Returns
    -------
    knots : ndarray, (n_ctrl + degree + 1,)
        Equally spaced knots with :math:`u_p = 0` and :math:`u_{n} = 1`.

    Notes
    -----
    :math:`u_j = (j - p) / (n - p)`.  The curve is :math:`C^{p-1}` everywhere and does
    not interpolate its end control points.

    References
    ----------
    Piegl & Tiller, *The NURBS Book*, §2.2.

    Examples
    --------
    >>> uniform_knots(4, 2).tolist()
    [-1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0]
    """
    n = as_nonnegative_int(n_ctrl, name="n_ctrl", minimum=1)
    p = _as_degree(degree, n)
    return (np.arange(n + p + 1) - p) / (n - p)


def open_uniform_knots(n_ctrl, degree):
    r"""Open-uniform (clamped) knot vector with domain ``[0, 1]`` (§13.4).

    Parameters
    ----------
    n_ctrl : int
    degree : int
        ``p < n_ctrl``.

    Returns
    -------
    knots : ndarray, (n_ctrl + degree + 1,)
        ``p + 1`` zeros, ``n_ctrl - p - 1`` equally spaced interior knots, ``p + 1`` ones.

    Notes
    -----
    End knots of multiplicity :math:`p + 1` make the curve interpolate
    :math:`\mathbf p_0` and :math:`\mathbf p_{n-1}` and be tangent to the end legs of
    the control polygon.  With ``n_ctrl = p + 1`` it is the Bezier curve.

    References
    ----------
    Piegl & Tiller, *The NURBS Book*, §2.2.

    Examples
    --------
    >>> open_uniform_knots(5, 2).tolist()
    [0.0, 0.0, 0.0, 0.3333333333333333, 0.6666666666666666, 1.0, 1.0, 1.0]
    """
    n = as_nonnegative_int(n_ctrl, name="n_ctrl", minimum=1)
    p = _as_degree(degree, n)
    inner = np.linspace(0.0, 1.0, n - p + 1)
    return np.concatenate([np.zeros(p), inner, np.ones(p)])


def periodic_knots(n_ctrl, degree):
    r"""Uniform knots for a closed (periodic) B-spline with ``n_ctrl`` distinct points (§13.4).

    Parameters
    ----------
    n_ctrl : int
        Number of distinct control points of the closed polygon (``>= degree + 1``).
    degree : int

    Returns
    -------
    knots : ndarray, (n_ctrl + 2 * degree + 1,)
        Knots for the *wrapped* polygon of ``n_ctrl + degree`` points returned by
        :func:`periodic_control_points`; the domain is ``[0, 1]``.

    Notes
    -----
    The wrapped polygon repeats the first ``p`` points at its end; with uniform knots
    :math:`u_j = (j - p)/n` the curve closes with :math:`C^{p-1}` continuity.

    References
    ----------
    Piegl & Tiller, *The NURBS Book*, §12.2 (periodic B-splines).

    Examples
    --------
    >>> periodic_knots(3, 1).tolist()
    [-0.3333333333333333, 0.0, 0.3333333333333333, 0.6666666666666666, 1.0, 1.3333333333333333]
    """
    n = as_nonnegative_int(n_ctrl, name="n_ctrl", minimum=1)
    p = _as_degree(degree, n)
    return (np.arange(n + 2 * p + 1) - p) / n


def periodic_control_points(P, degree):
    r"""Wrap a closed control polygon for use with :func:`periodic_knots` (§13.4).

    Parameters
    ----------
    P : array_like, (n_ctrl, d)
    degree : int
        ``p < n_ctrl``.

    Returns
    -------
    Pw : ndarray, (n_ctrl + degree, d)
        ``P`` followed by its first ``p`` rows.

    Notes
    -----
    :math:`\mathbf p_{n+j} = \mathbf p_j` for :math:`j < p`: basis functions are used
    cyclically, the curve is closed and smooth.

    References
    ----------
    Piegl & Tiller, *The NURBS Book*, §12.2.

    Examples
    --------
    >>> periodic_control_points([[0, 0], [1, 0], [0, 1]], 2).shape
    (5, 2)
    """
    P = as_points(P)
    p = _as_degree(degree, P.shape[0])
    return np.vstack([P, P[:p]])


def _basis_nonzero(U: np.ndarray, p: int, k: np.ndarray, X: np.ndarray) -> np.ndarray:
    """Non-zero basis values ``N_{k-p..k, p}`` as (N, p + 1), blossom arguments ``X`` (N, p).

    Level r multiplies by the r x (r + 1) matrix R_r(x_r) of Lyche & Mørken: with all
    columns of X equal to t this is Cox–de Boor restricted to the span k.
    """
    N = np.zeros((k.size, p + 1))
    N[:, 0] = 1.0
    for r in range(1, p + 1):
        x = X[:, r - 1]
        new = np.zeros_like(N)
        for j in range(1, r + 1):
            lo, hi = U[k + j - r], U[k + j]
            w = (x - lo) / (hi - lo)
            b = N[:, j - 1]
            new[:, j - 1] += (1.0 - w) * b
            new[:, j] += w * b
        N = new
    return N


def bspline_basis(knots, degree, t):
    r"""B-spline basis functions :math:`N_{i,p}` at the parameters ``t`` (Cox–de Boor, §13.4).

    Parameters
    ----------
    knots : array_like, (m + 1,)
        Non-decreasing knots; the number of basis functions is ``n_ctrl = m - degree``.
    degree : int
        ``p < n_ctrl``.
    t : array_like, (N,)
        Parameters in the domain ``[u_p, u_{n_ctrl}]`` (a scalar gives ``N = 1``).

    Returns
    -------
    N : ndarray, (N, n_ctrl)
        ``N[k, i] = N_{i,p}(t_k)``; at most ``p + 1`` non-zeros per row, rows sum to 1.

    Notes
    -----
    .. math:: N_{i,0}(t) = [u_i \le t < u_{i+1}],\qquad
              N_{i,p}(t) = \frac{t-u_i}{u_{i+p}-u_i} N_{i,p-1}(t)
              + \frac{u_{i+p+1}-t}{u_{i+p+1}-u_{i+1}} N_{i+1,p-1}(t),

    with the convention :math:`0/0 = 0`.  Only the :math:`p+1` functions that do not
    vanish on the span of ``t`` are computed (Piegl & Tiller, Algorithm A2.2).  At the
    right end of the domain the last non-empty span is used, so the right end point is
    included.

    References
    ----------
    C. de Boor, "On calculating with B-splines", *J. Approx. Theory* 6 (1972) 50–62;
    M. Cox, "The numerical evaluation of B-splines", *IMA J. Appl. Math.* 10 (1972) 134–149.

    Examples
    --------
    >>> bspline_basis([0, 0, 0, 1, 1, 1], 2, [0.5]).tolist()
    [[0.25, 0.5, 0.25]]
    """
    p = as_nonnegative_int(degree, name="degree")
    try:
        m1 = len(knots)
    except TypeError:
        raise ValueError(f"knots: expected a 1-D array of knots, got {knots!r}") from None
    n = m1 - p - 1
    if n < p + 1:
        raise ValueError(f"knots: got {m1} knots for degree {p}; expected at least "
                         f"2 * (degree + 1) = {2 * (p + 1)} knots (n_ctrl = len(knots) - degree - 1 "
                         "must exceed the degree)")
    U = as_knots(knots, p, n)
    T = np.atleast_1d(_as_params(t, U[p], U[n])).ravel()
    k = _span(U, p, n, T)
    vals = _basis_nonzero(U, p, k, np.broadcast_to(T[:, None], (T.size, max(p, 1))))
    out = np.zeros((T.size, n))
    rows = np.arange(T.size)[:, None]
    out[rows, k[:, None] - p + np.arange(p + 1)] = vals
    return out


def _de_boor_levels(P, U, p, k, T):
    """All de Boor levels on (N, p + 1 - r, d) arrays (for drawing the construction)."""
    D = P[k[:, None] - p + np.arange(p + 1)]          # (N, p + 1, d)
    levels = [D]
    t = T[:, None]
    for r in range(1, p + 1):
        j = np.arange(r, p + 1)
        lo = U[k[:, None] - p + j]                       # u_{k-p+j}
        hi = U[k[:, None] + j + 1 - r]                   # u_{k+j+1-r}
        a = ((t - lo) / (hi - lo))[..., None]            # (N, p + 1 - r, 1)
        D = (1.0 - a) * D[:, :-1] + a * D[:, 1:]
        levels.append(D)
    return levels


def _de_boor_point(P, U, p, k, T):
    """Fast vectorized de Boor: the (p + 1) working points are (d, N) arrays, updated in place.

    Knot values ``u_{k+c}`` are gathered once per offset ``c``; the triangle of affine
    combinations then costs p(p + 1)/2 fused updates over all N parameters at once.
    """
    PT = np.ascontiguousarray(P.T)                          # (d, n)
    D = [np.take(PT, k + (j - p), axis=1) for j in range(p + 1)]   # each (d, N)
    Uk = {c: np.take(U, k + c) for c in range(1 - p, p + 1)}
    a = np.empty_like(T)
    den = np.empty_like(T)
    for r in range(1, p + 1):
        for j in range(p, r - 1, -1):
            lo, hi = Uk[j - p], Uk[j + 1 - r]
            np.subtract(hi, lo, out=den)
            np.subtract(T, lo, out=a)
            a /= den
            Dj = D[j]
            Dj -= D[j - 1]
            Dj *= a
            Dj += D[j - 1]
    return D[p].T


def bspline(P, knots, degree, t):
    r"""Evaluate a B-spline curve with the de Boor algorithm, vectorized (§13.5).

    Parameters
    ----------
    P : array_like, (n_ctrl, d)
        Control points.
    knots : array_like, (n_ctrl + degree + 1,)
        Non-decreasing knot vector.
    degree : int
        ``p < n_ctrl``.
    t : float or array_like, any shape
        Parameters in the domain ``[u_p, u_{n_ctrl}]``.

    Returns
    -------
    X : ndarray, ``t.shape + (d,)``

    Raises
    ------
    ValueError
        Decreasing knots, wrong number of knots, ``degree >= n_ctrl``, ``t`` outside
        the domain, NaN control points.

    Notes
    -----
    For :math:`t \in [u_k, u_{k+1})`, start from :math:`\mathbf d_j^0 = \mathbf p_{k-p+j}`
    and for :math:`r = 1..p`, :math:`j = r..p`:

    .. math:: \alpha = \frac{t - u_{k-p+j}}{u_{k+j+1-r} - u_{k-p+j}},\qquad
              \mathbf d_j^r = (1-\alpha)\,\mathbf d_{j-1}^{r-1} + \alpha\,\mathbf d_j^{r-1},

    then :math:`s(t) = \mathbf d_p^p`.  Spans come from ``np.searchsorted``; all
    parameters are processed at once on arrays of shape ``(N, p + 1, d)``.

    References
    ----------
    C. de Boor, "On calculating with B-splines", *J. Approx. Theory* 6 (1972) 50–62;
    Piegl & Tiller, *The NURBS Book*, Algorithm A3.1.

    Examples
    --------
    >>> bspline([[0, 0], [1, 2], [2, 0]], [0, 0, 0, 1, 1, 1], 2, 0.5).tolist()
    [1.0, 1.0]
    """
    P, U, p = _as_spline(P, knots, degree)
    n = P.shape[0]
    T = _as_params(t, U[p], U[n])
    flat = T.ravel()
    out = np.empty((flat.size, P.shape[1]))
    for s in range(0, flat.size, _CHUNK):      # cache-sized blocks: same maths, ~3x faster
        ts = flat[s:s + _CHUNK]
        out[s:s + _CHUNK] = _de_boor_point(P, U, p, _span(U, p, n, ts), ts)
    return out.reshape(T.shape + (P.shape[1],))


def de_boor(P, knots, degree, t):
    r"""All levels of the de Boor algorithm at the parameters ``t`` (for drawing, §13.5).

    Parameters
    ----------
    P, knots, degree
        As in :func:`bspline`.
    t : float or array_like, any shape
        Parameters in the domain.

    Returns
    -------
    levels : list of p + 1 ndarrays
        ``levels[r]`` has shape ``t.shape + (p + 1 - r, d)``: level 0 holds the
        ``p + 1`` control points active on the span of ``t``, ``levels[p][..., 0, :]``
        is the curve point.

    Notes
    -----
    Same recursion as :func:`bspline` (which keeps only the last level).

    References
    ----------
    Piegl & Tiller, *The NURBS Book*, §3.2.

    Examples
    --------
    >>> [l.shape for l in de_boor([[0, 0], [1, 2], [2, 0], [3, 1]], [0, 0, 0, .5, 1, 1, 1], 2, .3)]
    [(3, 2), (2, 2), (1, 2)]
    """
    P, U, p = _as_spline(P, knots, degree)
    n = P.shape[0]
    T = _as_params(t, U[p], U[n])
    flat = T.ravel()
    k = _span(U, p, n, flat)
    levels = _de_boor_levels(P, U, p, k, flat)
    return [lv.reshape(T.shape + lv.shape[1:]) for lv in levels]


def bspline_derivative(P, knots, degree, *, order=1):
    r"""Derivative of a B-spline curve as a B-spline of lower degree (§13.4).

    Parameters
    ----------
    P, knots, degree
        As in :func:`bspline`.
    order : int, keyword-only
        Derivative order ``1 <= k <= degree``.

    Returns
    -------
    Q : ndarray, (n_ctrl - k, d)
    knots_q : ndarray, (n_ctrl + degree + 1 - 2k,)
        ``knots[k:-k]``.
    degree_q : int
        ``degree - k``.

    Notes
    -----
    .. math:: s'(t) = \sum_{i=0}^{n-2} N_{i+1,p-1}(t)\,\mathbf q_i,\qquad
              \mathbf q_i = \frac{p}{u_{i+p+1} - u_{i+1}}(\mathbf p_{i+1} - \mathbf p_i),

    with :math:`\mathbf q_i = 0` where the denominator vanishes (that basis function is zero).

    References
    ----------
    Piegl & Tiller, *The NURBS Book*, §3.3, Eq. (3.4).

    Examples
    --------
    >>> Q, kq, pq = bspline_derivative([[0, 0], [1, 2], [2, 0]], [0, 0, 0, 1, 1, 1], 2)
    >>> Q.tolist(), pq
    ([[2.0, 4.0], [2.0, -4.0]], 1)
    """
    Q, U, p = _as_spline(P, knots, degree)
    k = as_nonnegative_int(order, name="order", minimum=1, maximum=max(p, 1))
    if p == 0:
        raise ValueError("degree: a degree-0 B-spline is piecewise constant; expected degree >= 1")
    for _ in range(k):
        den = U[p + 1:p + Q.shape[0]] - U[1:Q.shape[0]]
        scale = np.divide(p, den, out=np.zeros_like(den), where=den > 0)
        Q = scale[:, None] * np.diff(Q, axis=0)
        U, p = U[1:-1], p - 1
    return Q, U, p


# --------------------------------------------------------------------------- §13.6 knot insertion
def _check_new_knot(U, p, n, u, times):
    lo, hi = U[p], U[n]
    if not lo <= u <= hi:
        raise ValueError(f"u: {u} is outside the domain [{lo}, {hi}]; expected a knot in the domain")
    s = int(np.count_nonzero(U == u))
    if s + times > p:
        raise ValueError(f"times: knot {u} has multiplicity {s}; inserting {times} more would exceed "
                         f"the degree {p} (expected multiplicity + times <= degree)")


def insert_knot(P, knots, degree, u, times=1):
    r"""Insert the knot ``u`` ``times`` times with Boehm's algorithm; the curve is unchanged (§13.6).

    Parameters
    ----------
    P, knots, degree
        As in :func:`bspline`.
    u : float
        New knot, in the domain ``[u_p, u_{n_ctrl}]``.
    times : int
        Number of insertions ``r >= 1``, with ``multiplicity(u) + r <= degree``.

    Returns
    -------
    P_new : ndarray, (n_ctrl + times, d)
    knots_new : ndarray, (n_ctrl + degree + 1 + times,)

    Notes
    -----
    For :math:`u \in [u_k, u_{k+1})` the new points are
    :math:`\mathbf q_i = \mathbf p_i` for :math:`i \le k-p`,
    :math:`\mathbf q_i = (1-a_i)\,\mathbf p_{i-1} + a_i \mathbf p_i` with
    :math:`a_i = \frac{u - u_i}{u_{i+p} - u_i}` for :math:`k-p+1 \le i \le k`, and
    :math:`\mathbf q_i = \mathbf p_{i-1}` for :math:`i \ge k+1`.
    Inserting a knot until its multiplicity is ``p`` puts a control point on the curve.

    References
    ----------
    W. Boehm, "Inserting new knots into B-spline curves", *CAD* 12 (1980) 199–201;
    Piegl & Tiller, *The NURBS Book*, §5.2.

    Examples
    --------
    >>> Q, U = insert_knot([[0, 0], [1, 2], [2, 0]], [0, 0, 0, 1, 1, 1], 2, 0.5)
    >>> Q.tolist(), U.tolist()
    ([[0.0, 0.0], [0.5, 1.0], [1.5, 1.0], [2.0, 0.0]], [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0])
    """
    Q, U, p = _as_spline(P, knots, degree)
    if np.ndim(u) != 0:
        raise ValueError(f"u: expected a single knot value, got shape {np.shape(u)} "
                         "(use insert_knots for several)")
    u = float(_as_params(u, U[p], U[Q.shape[0]], name="u"))
    r = as_nonnegative_int(times, name="times", minimum=1)
    _check_new_knot(U, p, Q.shape[0], u, r)
    for _ in range(r):
        n = Q.shape[0]
        k = int(_span(U, p, n, np.array([u]))[0])
        i = np.arange(k - p + 1, k + 1)
        a = ((u - U[i]) / (U[i + p] - U[i]))[:, None]
        mid = (1.0 - a) * Q[i - 1] + a * Q[i]
        Q = np.vstack([Q[:k - p + 1], mid, Q[k:]])
        U = np.insert(U, k + 1, u)
    return Q, U


def insert_knots(P, knots, degree, new_knots):
    r"""Insert several knots at once with the Oslo algorithm; the curve is unchanged (§13.6).

    Parameters
    ----------
    P, knots, degree
        As in :func:`bspline`.
    new_knots : array_like, (r,)
        Knots to insert (any order, repetitions allowed), inside the domain; the final
        multiplicity of every knot must stay ``<= degree``.

    Returns
    -------
    P_new : ndarray, (n_ctrl + r, d)
    knots_new : ndarray, (n_ctrl + degree + 1 + r,)
        The sorted union :math:`\tau` of the old and new knots.

    Notes
    -----
    Every new control point is a blossom (polar form) value of the curve,
    :math:`\mathbf q_i = \mathcal B[s](\tau_{i+1}, \dots, \tau_{i+p})`, computed on a span
    :math:`\mu` of the old knots inside the support of the new basis function by the
    generalized de Boor recursion (argument :math:`\tau_{i+r}` at level :math:`r`).
    This equals :math:`\mathbf q_i = \sum_j \alpha_{j,p}(i)\,\mathbf p_j` with the discrete
    B-splines :math:`\alpha` of the Oslo algorithm; all points are computed at once.

    References
    ----------
    E. Cohen, T. Lyche, R. Riesenfeld, *CGIP* 14 (1980) 87–111 (Oslo algorithm);
    Lyche & Mørken, *Spline Methods*, §4.2.

    Examples
    --------
    >>> Q, U = insert_knots([[0, 0], [1, 2], [2, 0]], [0, 0, 0, 1, 1, 1], 2, [0.5, 0.25])
    >>> U.tolist()
    [0.0, 0.0, 0.0, 0.25, 0.5, 1.0, 1.0, 1.0]
    """
    P, U, p = _as_spline(P, knots, degree)
    n = P.shape[0]
    X = np.atleast_1d(_as_params(new_knots, U[p], U[n], name="new_knots")).ravel()
    if X.size == 0:
        return P.copy(), U.copy()
    tau = np.sort(np.concatenate([U, X]))
    vals, counts = np.unique(X, return_counts=True)
    for v, c in zip(vals, counts):
        _check_new_knot(U, p, n, float(v), int(c))
    n_new = n + X.size
    i = np.arange(n_new)
    lo = np.maximum(tau[i], tau[p])
    hi = np.minimum(tau[i + p + 1], tau[n_new])
    mid = np.where(hi > lo, 0.5 * (lo + hi), lo)
    mu = np.clip(_span(U, p, n, np.clip(mid, U[p], U[n])), p, n - 1)
    if p == 0:
        return P[mu], tau
    args = tau[i[:, None] + np.arange(1, p + 1)]        # (n_new, p) blossom arguments
    A = _basis_nonzero(U, p, mu, args)                  # rows of the Oslo matrix
    Q = np.einsum("ij,ijd->id", A, P[mu[:, None] - p + np.arange(p + 1)])
    return Q, tau


# --------------------------------------------------------------------------- NURBS
def nurbs(P, w, knots, degree, t):
    r"""Evaluate a NURBS curve (non-uniform rational B-spline; beyond §13).

    Parameters
    ----------
    P : array_like, (n_ctrl, d)
    w : array_like, (n_ctrl,)
        Positive weights.
    knots, degree, t
        As in :func:`bspline`.

    Returns
    -------
    X : ndarray, ``t.shape + (d,)``

    Notes
    -----
    .. math:: s(t) = \frac{\sum_i w_i N_{i,p}(t)\,\mathbf p_i}{\sum_i w_i N_{i,p}(t)},

    i.e. a B-spline in homogeneous coordinates :math:`(w_i \mathbf p_i, w_i)` followed
    by the perspective division.

    References
    ----------
    Piegl & Tiller, *The NURBS Book*, §4.2.

    Examples
    --------
    >>> P, w, U, p = nurbs_circle()
    >>> bool(np.allclose(np.linalg.norm(nurbs(P, w, U, p, [0.1, 0.6]), axis=1), 1.0))
    True
    """
    P = as_points(P)
    W = _as_weights(w, P.shape[0])
    H = bspline(np.hstack([P * W[:, None], W[:, None]]), knots, degree, t)
    return H[..., :-1] / H[..., -1:]


def nurbs_circle(*, center=(0.0, 0.0), radius=1.0):
    r"""The exact full circle as a quadratic NURBS with 9 control points (beyond §13).

    Parameters
    ----------
    center : (2,) array_like, keyword-only
    radius : float, keyword-only
        ``> 0``.

    Returns
    -------
    P : ndarray, (9, 2)
        Corners and edge midpoints of the circumscribed square (closed: ``P[0] == P[8]``).
    w : ndarray, (9,)
        ``1`` at the edge midpoints, :math:`\sqrt2/2` at the corners.
    knots : ndarray, (12,)
        ``[0, 0, 0, 1/4, 1/4, 1/2, 1/2, 3/4, 3/4, 1, 1, 1]``.
    degree : int
        2.

    Notes
    -----
    Each quarter is the rational quadratic Bezier arc with weights
    :math:`(1, \cos 45^\circ, 1)`, which satisfies :math:`x^2 + y^2 = r^2` exactly;
    the double interior knots join the quarters with :math:`C^1`/G1 continuity.
    No polynomial curve can do this: :math:`x(t)^2 + y(t)^2 = 1` for polynomials forces
    them to be constant.

    References
    ----------
    Piegl & Tiller, *The NURBS Book*, §7.5, Example Ex7.2.

    Examples
    --------
    >>> P, w, U, p = nurbs_circle(radius=2.0)
    >>> P.shape, w.shape, U.shape, p
    ((9, 2), (9,), (12,), 2)
    """
    c = as_points(np.reshape(as_params(center, name="center"), (1, -1)), name="center", dim=2)[0]
    r = as_positive(radius, name="radius")
    sq = np.array([[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]],
                  dtype=float)
    w = np.ones(9)
    w[1::2] = np.sqrt(0.5)
    knots = np.array([0, 0, 0, .25, .25, .5, .5, .75, .75, 1, 1, 1], dtype=float)
    return c + r * sq, w, knots, 2


# --------------------------------------------------------------------------- §13.7 surfaces
def _as_net(P, name="P"):
    A = as_params(P, name=name)                  # real (not bool/complex/str), finite
    if A.ndim != 3 or min(A.shape) < 1:
        raise ValueError(f"{name}: expected a control net of shape (n + 1, m + 1, d), got shape {A.shape}")
    if not np.all(np.isfinite(A)):
        raise ValueError(f"{name}: contains NaN or inf; expected finite control points")
    return A


def _as_grid_params(u, lo, hi, name):
    U = _as_params(u, lo, hi, name=name)
    if U.ndim > 1:
        raise ValueError(f"{name}: expected a 1-D array of parameters, got shape {U.shape}")
    return np.atleast_1d(U)


def bezier_surface(P, u, v):
    r"""Evaluate a tensor-product Bezier surface on the grid ``u x v`` (§13.7.1).

    Parameters
    ----------
    P : array_like, (n + 1, m + 1, d)
        Control net (degree ``n`` in ``u``, ``m`` in ``v``).
    u : array_like, (Nu,)
        Parameters in ``[0, 1]``.
    v : array_like, (Nv,)
        Parameters in ``[0, 1]``.

    Returns
    -------
    S : ndarray, (Nu, Nv, d)

    Notes
    -----
    .. math:: S(u, v) = \sum_{i=0}^{n}\sum_{j=0}^{m} B_{i,n}(u)\,B_{j,m}(v)\,\mathbf p_{ij}
              \quad (\text{i.e. } S = B_u\, P\, B_v^T \text{ per coordinate}).

    References
    ----------
    Farin, *Curves and Surfaces for CAGD*, §14.

    Examples
    --------
    >>> P = np.zeros((2, 2, 3)); P[1, :, 0] = 1; P[:, 1, 1] = 1
    >>> bezier_surface(P, [0.5], [0.25]).tolist()
    [[[0.5, 0.25, 0.0]]]
    """
    P = _as_net(P)
    Bu = bernstein_matrix(P.shape[0] - 1, _as_grid_params(u, 0.0, 1.0, "u"))
    Bv = bernstein_matrix(P.shape[1] - 1, _as_grid_params(v, 0.0, 1.0, "v"))
    return np.einsum("ai,ijd,bj->abd", Bu, P, Bv)


def bspline_surface(P, knots_u, knots_v, degree_u, degree_v, u, v):
    r"""Evaluate a tensor-product B-spline surface on the grid ``u x v`` (§13.7.2).

    Parameters
    ----------
    P : array_like, (nu, nv, d)
        Control net.
    knots_u : array_like, (nu + degree_u + 1,)
    knots_v : array_like, (nv + degree_v + 1,)
    degree_u, degree_v : int
    u : array_like, (Nu,)
        Parameters in the ``u`` domain.
    v : array_like, (Nv,)
        Parameters in the ``v`` domain.

    Returns
    -------
    S : ndarray, (Nu, Nv, d)

    Notes
    -----
    .. math:: S(u, v) = \sum_{i}\sum_{j} N_{i,p}(u)\,N_{j,q}(v)\,\mathbf p_{ij}.

    References
    ----------
    Piegl & Tiller, *The NURBS Book*, §3.4.

    Examples
    --------
    >>> P = np.zeros((3, 3, 3)); P[..., 2] = 1.0
    >>> k = [0, 0, 0, 1, 1, 1]
    >>> bspline_surface(P, k, k, 2, 2, [0.5], [0.5]).tolist()
    [[[0.0, 0.0, 1.0]]]
    """
    P = _as_net(P)
    pu = _as_degree(degree_u, P.shape[0], name="degree_u")
    pv = _as_degree(degree_v, P.shape[1], name="degree_v")
    Ku = as_knots(knots_u, pu, P.shape[0], name="knots_u")
    Kv = as_knots(knots_v, pv, P.shape[1], name="knots_v")
    Nu = bspline_basis(Ku, pu, _as_grid_params(u, Ku[pu], Ku[P.shape[0]], "u"))
    Nv = bspline_basis(Kv, pv, _as_grid_params(v, Kv[pv], Kv[P.shape[1]], "v"))
    return np.einsum("ai,ijd,bj->abd", Nu, P, Nv)
