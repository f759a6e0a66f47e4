"""Exercise checkers for chapter 10 (smoothing and fairing)."""
from __future__ import annotations

import numpy as np

from .. import meshgen
from ..laplacian import laplace_beltrami, uniform_laplacian
from ..smoothing import fair
from ._checker import Case, check_function

__all__ = ["check_explicit_step", "check_taubin", "check_fairing"]


def _noisy(sub=2, seed=0):
    V, F = meshgen.icosphere(sub)
    rng = np.random.default_rng(seed)
    return V * (1 + 0.03 * rng.standard_normal((len(V), 1))), F


def _cases_with_L():
    V, F = _noisy()
    Vt, Ft = meshgen.torus(n_major=12, n_minor=6)
    return [("noisy sphere, uniform L", V, uniform_laplacian(F, normalized=True)),
            ("noisy sphere, cotan L", V, laplace_beltrami(V, F)),
            ("torus, cotan L", Vt, laplace_beltrami(Vt, Ft))]


def check_explicit_step(student):
    """``student(V, L, step) -> V_new``: one explicit step ``V + step * L @ V`` (§10.4.1), (n, 3)."""
    cases = [Case(name, (V, L, 0.2 if "uniform" in name else 2e-3)) for name, V, L in _cases_with_L()]
    return check_function(student, lambda V, L, h: V + h * (L @ V), cases, name="explicit step")


def _ref_taubin(V, L, lam, mu, iterations):
    X = V.copy()
    for _ in range(iterations):
        X = X + lam * (L @ X)
        X = X + mu * (L @ X)
    return X


def check_taubin(student):
    """``student(V, L, lam, mu, iterations) -> V_new``: Taubin's alternating λ / μ steps (§10.4.2)."""
    cases = []
    for name, V, L in _cases_with_L():
        s = 1.0 if "uniform" in name else 4e-3
        cases.append(Case(name, (V, L, 0.5 * s, -0.53 * s, 5)))
    return check_function(student, _ref_taubin, cases, name="Taubin smoothing")


def check_fairing(student):
    """``student(V, F, fixed) -> X``: membrane fairing, ``L_w x = 0`` at free vertices, ``x = V`` at ``fixed`` (§10.8).

    Use the cotangent ``L_w`` (``geomlab.laplacian.cotan_laplacian``).
    """
    V, F = _noisy(2, seed=1)
    Vd, Fd = meshgen.disk(4, 16)
    Vd = Vd.copy()
    Vd[:, 2] = 0.3 * np.cos(3 * np.arctan2(Vd[:, 1], Vd[:, 0])) * np.hypot(Vd[:, 0], Vd[:, 1])
    rim = np.flatnonzero(np.isclose(np.hypot(Vd[:, 0], Vd[:, 1]), 1))
    cases = [Case("sphere, lower half fixed", (V, F, np.flatnonzero(V[:, 2] < 0))),
             Case("wavy disk, rim fixed", (Vd, Fd, rim))]
    return check_function(student, lambda V, F, fx: fair(V, F, fx, order=1), cases, name="membrane fairing")
