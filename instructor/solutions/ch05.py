"""Reference solutions of chapter 5's exercises (instructors only; not shipped to students).

Each ``my_…`` function has the name of the notebook's stub.  They use numpy and
scipy only, plus ``curve.derivative`` (the input's own derivatives), never the
geomlab function a core exercise re-implements.
"""
import numpy as np

_GL_X, _GL_W = np.polynomial.legendre.leggauss(20)


def my_signed_curvature(d1, d2):
    d1, d2 = np.asarray(d1, float), np.asarray(d2, float)
    return (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.hypot(d1[:, 0], d1[:, 1]) ** 3


def my_circumcenter(p, q, r):
    p, q, r = (np.asarray(x, float) for x in (p, q, r))
    # |c - p|^2 = |c - q|^2 and |c - p|^2 = |c - r|^2, shifted to p for accuracy
    a, b = q - p, r - p
    A = 2 * np.array([a, b])
    rhs = np.array([a @ a, b @ b])
    return p + np.linalg.solve(A, rhs)


def _speed(curve, t):
    return np.linalg.norm(curve.derivative(np.asarray(t, float)), axis=1)


def _panel_lengths(curve, a, b):
    """Gauss-Legendre (20 points) length of every panel [a_k, b_k]."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    half = 0.5 * (b - a)
    x = (0.5 * (a + b))[:, None] + half[:, None] * _GL_X
    lo, hi = curve.domain
    return half * (_speed(curve, np.clip(x.ravel(), lo, hi)).reshape(x.shape) @ _GL_W)


def my_arc_length(curve):
    lo, hi = curve.domain
    knots = np.linspace(lo, hi, 129)
    return float(_panel_lengths(curve, knots[:-1], knots[1:]).sum())


def my_frenet_frame(curve, t):
    t = np.asarray(t, float)
    d1, d2 = curve.derivative(t), curve.derivative(t, 2)
    speed = np.linalg.norm(d1, axis=1)
    T = d1 / speed[:, None]
    c = np.cross(d1, d2)
    cn = np.linalg.norm(c, axis=1)
    B = c / cn[:, None]
    N = np.cross(B, T)
    return cn / speed ** 3, T, N, B


def my_arc_length_parameters(curve, s):
    s = np.atleast_1d(np.asarray(s, float))
    lo, hi = curve.domain
    knots = np.linspace(lo, hi, 257)
    S = np.concatenate([[0.0], np.cumsum(_panel_lengths(curve, knots[:-1], knots[1:]))])
    k = np.clip(np.searchsorted(S, s, side="right") - 1, 0, len(knots) - 2)
    a, b = knots[k], knots[k + 1]
    # start from linear interpolation in the panel, then safeguarded Newton on s(t) - s
    frac = np.divide(s - S[k], S[k + 1] - S[k], out=np.zeros_like(s), where=S[k + 1] > S[k])
    t = a + np.clip(frac, 0, 1) * (b - a)
    for _ in range(30):
        r = S[k] + _panel_lengths(curve, a, t) - s
        t_new = np.clip(t - r / _speed(curve, t), a, b)
        if np.max(np.abs(t_new - t)) < 1e-14 * max(1.0, hi - lo):
            t = t_new
            break
        t = t_new
    return t
