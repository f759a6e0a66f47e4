r"""Exercises of chapter 10 (smoothing and fairing).

Warm-ups: one explicit diffusion step and Taubin's loop with a given operator
``L``, membrane fairing.  Core: one implicit (backward-Euler) smoothing step
:math:`(M - hL_w)\,x' = M x` as a sparse solve (§10.4, Desbrun et al. 1999),
and Taubin λ|μ smoothing with the umbrella operator built from ``F`` and the
boundary kept in place (§10.4.2, Taubin 1995).

Examples
--------
>>> import numpy as np
>>> r = check_explicit_step(lambda V, L, h: V + h * (L @ V))
>>> r.passed, r.cases_passed == r.n_cases, r.max_points
(True, True, 1)
>>> cases("implicit_smoothing_step")[2].label
'wavy disk, boundary fixed'
"""
from __future__ import annotations

import numpy as np

from .. import meshgen
from ..laplacian import laplace_beltrami, uniform_laplacian
from ..smoothing import ImplicitSmoother, fair, taubin
from ._checker import Case, Exercise, allclose, case_lookup

__all__ = ["check_explicit_step", "check_taubin", "check_fairing",
           "check_implicit_smoothing_step", "check_taubin_smoothing", "cases", "EXERCISES"]


def _noisy(sub=2, seed=0, amount=0.03):
    """An icosphere with radial noise (seeded)."""
    V, F = meshgen.icosphere(sub)
    rng = np.random.default_rng(seed)
    return V * (1 + amount * rng.standard_normal((len(V), 1))), F


def _wavy_disk(rings=4, sectors=16, *, jitter=0.0, seed=0):
    """A disk with a three-fold wave in z; ``jitter`` moves interior vertices in the plane (obtuse triangles)."""
    V, F = meshgen.disk(rings, sectors)
    V = V.copy()
    r = np.hypot(V[:, 0], V[:, 1])
    if jitter:
        rng = np.random.default_rng(seed)
        inner = r < 1 - 1e-9
        V[inner, :2] += jitter * rng.standard_normal((int(inner.sum()), 2))
        r = np.hypot(V[:, 0], V[:, 1])
    V[:, 2] = 0.3 * np.cos(3 * np.arctan2(V[:, 1], V[:, 0])) * r
    return V, F


def _rim(V):
    return np.flatnonzero(np.isclose(np.hypot(V[:, 0], V[:, 1]), 1))


# ----------------------------------------------------------------------------- warm-ups

def _cases_with_L(hidden):
    V, F = _noisy()
    Vt, Ft = meshgen.torus(n_major=12, n_minor=6)
    out = [("noisy sphere, uniform L", V, uniform_laplacian(F, normalized=True)),
           ("noisy sphere, cotan L", V, laplace_beltrami(V, F)),
           ("torus, cotan L", Vt, laplace_beltrami(Vt, Ft))]
    if hidden:
        V2, F2 = _noisy(2, seed=3, amount=0.05)
        Vd, Fd = _wavy_disk(3, 12)
        out += [("other noisy sphere, uniform L", V2, uniform_laplacian(F2, normalized=True)),
                ("other noisy sphere, cotan L", V2, laplace_beltrami(V2, F2)),
                ("wavy disk, cotan L", Vd, laplace_beltrami(Vd, Fd))]
    return out


def _explicit_cases(hidden):
    return [Case(name, (V, L, 0.2 if "uniform" in name else 2e-3)) for name, V, L in _cases_with_L(hidden)]


EXPLICIT_STEP = Exercise(
    chapter=10, name="explicit_step", kind="warm-up", points=1,
    summary=r"``my_explicit_step(V, L, step) -> V_new`` (n, 3): one forward-Euler diffusion step "
            r":math:`x' = x + h\,L x` with the sparse (n, n) operator ``L`` (§10.4.1).",
    reference=lambda V, L, h: V + h * (L @ V), make_cases=_explicit_cases)


def _ref_taubin(V, L, lam, mu, iterations):
    X = V.copy()
    for _ in range(iterations):
        X = X + lam * (L @ X)
        X = X + mu * (L @ X)
    return X


def _taubin_cases(hidden):
    out = []
    for name, V, L in _cases_with_L(hidden):
        s = 1.0 if "uniform" in name else 4e-3
        it = 5 if "other" not in name else 3
        out.append(Case(name, (V, L, 0.5 * s, -0.53 * s, it)))
    return out


TAUBIN = Exercise(
    chapter=10, name="taubin", kind="warm-up", points=1,
    summary=r"``my_taubin(V, L, lam, mu, iterations) -> V_new`` (n, 3): ``iterations`` pairs of steps "
            r":math:`x \leftarrow x + \lambda L x`, then :math:`x \leftarrow x + \mu L x` (§10.4.2).",
    reference=_ref_taubin, make_cases=_taubin_cases)


def _fairing_cases(hidden):
    V, F = _noisy(2, seed=1)
    Vd, Fd = _wavy_disk()
    out = [Case("sphere, lower half fixed", (V, F, np.flatnonzero(V[:, 2] < 0))),
           Case("wavy disk, rim fixed", (Vd, Fd, _rim(Vd)))]
    if hidden:
        V2, F2 = _noisy(2, seed=11, amount=0.05)
        Vj, Fj = _wavy_disk(4, 14, jitter=0.02, seed=5)
        Vt, Ft = meshgen.torus(n_major=12, n_minor=6)
        out += [Case("other sphere, a polar cap free", (V2, F2, np.flatnonzero(V2[:, 2] < 0.6))),
                Case("jittered wavy disk, rim fixed", (Vj, Fj, _rim(Vj))),
                Case("torus, a band fixed", (Vt, Ft, np.flatnonzero(np.abs(Vt[:, 0]) > 0.9)))]
    return out


FAIRING = Exercise(
    chapter=10, name="fairing", kind="warm-up", points=2,
    summary=r"``my_fairing(V, F, fixed) -> X`` (n, 3): membrane fairing (§10.8), "
            r":math:`(L_w x)_i = 0` at the free vertices with the cotangent :math:`L_w`, "
            r":math:`x_i = v_i` at ``fixed``: solve :math:`(L_w)_{FF}\,x_F = -(L_w)_{FC}\,x_C`.",
    reference=lambda V, F, fx: fair(V, F, fx, order=1), make_cases=_fairing_cases)


# ----------------------------------------------------------------------------- core

def _implicit_cases(hidden):
    V, F = _noisy(2, seed=0, amount=0.05)
    Vt, Ft = meshgen.torus(n_major=12, n_minor=6)
    Vd, Fd = _wavy_disk()
    out = [Case("noisy icosphere(2)", (V, F, 1e-2)),
           Case("small torus", (Vt, Ft, 5e-3)),
           Case("wavy disk, boundary fixed", (Vd, Fd, 1e-2))]
    if hidden:
        V2, F2 = _noisy(2, seed=21, amount=0.08)
        Vj, Fj = _wavy_disk(4, 14, jitter=0.02, seed=7)
        Vh, Fh = meshgen.hemisphere(16, 5)
        Vh = Vh * (1 + 0.03 * np.random.default_rng(22).standard_normal((len(Vh), 1)))
        out += [Case("other noisy icosphere, large step", (V2, F2, 1.0)),
                Case("jittered wavy disk (obtuse triangles)", (Vj, Fj, 2e-2)),
                Case("noisy hemisphere, rim fixed", (Vh, Fh, 5e-3))]
    return out


def _ref_implicit(V, F, h):
    return ImplicitSmoother(V, F, dt=h, laplacian="cotan", boundary="fixed", solver="cholesky").step(V)


IMPLICIT_SMOOTHING_STEP = Exercise(
    chapter=10, name="implicit_smoothing_step", kind="core", points=4,
    summary=r"``my_implicit_smoothing_step(V, F, h) -> X`` (n, 3): one backward-Euler step of the diffusion "
            r"flow (§10.4, Desbrun et al. 1999), :math:`(M - h\,L_w)\,x' = M\,x`, with the cotangent matrix "
            r":math:`L_w` (``geomlab.laplacian.cotan_laplacian``) and the **mixed** Voronoi mass matrix "
            r":math:`M` (``geomlab.laplacian.mass_matrix(V, F)``, kind='mixed', what geomlab's smoothing uses). "
            r"Boundary vertices (on an edge with one face) stay where they are: with F the free and B the "
            r"boundary vertices, solve :math:`(M - hL_w)_{FF}\,x'_F = M_{FF}\,x_F + h\,(L_w)_{FB}\,x_B` "
            r"with a sparse direct solver (``scipy.sparse.linalg.spsolve``).  Compared to 1e-9 + 1e-7 |x|.",
    reference=_ref_implicit, make_cases=_implicit_cases, compare=allclose(atol=1e-9, rtol=1e-7),
    reimplements=("geomlab.smoothing.implicit", "geomlab.smoothing.ImplicitSmoother",
                  "geomlab.smoothing.optimize", "geomlab.smoothing.OptimizationSmoother"))


def _taubin_smoothing_cases(hidden):
    V, F = _noisy(2, seed=2, amount=0.05)
    Vd, Fd = _wavy_disk()
    Vt, Ft = meshgen.torus(n_major=12, n_minor=6)
    out = [Case("noisy icosphere(2), 5 pairs", (V, F, 0.5, -0.53, 5)),
           Case("wavy disk, boundary fixed, 4 pairs", (Vd, Fd, 0.33, -0.34, 4)),
           Case("torus, 3 pairs", (Vt, Ft, 0.6, -0.64, 3))]
    if hidden:
        V2, F2 = _noisy(2, seed=31, amount=0.08)
        Vh, Fh = meshgen.hemisphere(16, 5)
        Vh = Vh * (1 + 0.04 * np.random.default_rng(32).standard_normal((len(Vh), 1)))
        out += [Case("other noisy icosphere, 1 pair", (V2, F2, 0.5, -0.53, 1)),
                Case("noisy hemisphere, rim fixed, 6 pairs", (Vh, Fh, 0.5, -0.55, 6)),
                Case("jittered wavy disk, 10 pairs", (*_wavy_disk(4, 14, jitter=0.02, seed=9), 0.4, -0.42, 10))]
    return out


def _ref_taubin_smoothing(V, F, lam, mu, iterations):
    return taubin(V, F, lam=lam, mu=mu, iterations=iterations, laplacian="uniform", boundary="fixed")


TAUBIN_SMOOTHING = Exercise(
    chapter=10, name="taubin_smoothing", kind="core", points=3,
    summary=r"``my_taubin_smoothing(V, F, lam, mu, iterations) -> X`` (n, 3): Taubin's λ|μ smoothing "
            r"(§10.4.2, Taubin 1995) with the umbrella operator "
            r":math:`(Lx)_i = \frac1{|N(i)|}\sum_{j\in N(i)} x_j - x_i` built from ``F``: ``iterations`` times "
            r":math:`x \leftarrow x + \lambda Lx`, then :math:`x \leftarrow x + \mu Lx` (each step applies "
            r"``L`` to the current positions); boundary vertices never move.  Compared to 1e-9 + 1e-7 |x|.",
    reference=_ref_taubin_smoothing, make_cases=_taubin_smoothing_cases, compare=allclose(atol=1e-9, rtol=1e-7),
    reimplements=("geomlab.smoothing.taubin", "geomlab.smoothing.explicit"))

EXERCISES = (EXPLICIT_STEP, TAUBIN, FAIRING, IMPLICIT_SMOOTHING_STEP, TAUBIN_SMOOTHING)
cases = case_lookup(EXERCISES)
check_explicit_step = EXPLICIT_STEP.checker()
check_taubin = TAUBIN.checker()
check_fairing = FAIRING.checker()
check_implicit_smoothing_step = IMPLICIT_SMOOTHING_STEP.checker()
check_taubin_smoothing = TAUBIN_SMOOTHING.checker()
