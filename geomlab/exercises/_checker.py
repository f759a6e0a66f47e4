"""The generic machinery behind every exercise checker."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

import numpy as np

__all__ = ["Case", "CheckResult", "check_function", "allclose"]


@dataclass(frozen=True)
class Case:
    """One input on which the student's function is compared with the reference.

    Parameters
    ----------
    label : str
        Human-readable description shown in a counterexample ("torus, 800 faces").
    args : tuple
        Positional arguments for both functions.
    kwargs : dict
        Keyword arguments for both functions.
    """

    label: str
    args: tuple = ()
    kwargs: dict = field(default_factory=dict)


@dataclass
class CheckResult:
    """Outcome of a check; truthy iff every case passed."""

    name: str
    passed: bool
    n_cases: int
    message: str
    implemented: bool = True

    def __bool__(self) -> bool:
        return self.passed

    def __str__(self) -> str:
        if self.passed:
            return f"PASS {self.name}: {self.n_cases} case(s) agree with the reference"
        if not self.implemented:
            return f"TODO {self.name}: not implemented yet ({self.message})"
        return f"FAIL {self.name}: {self.message}"

    def __repr__(self) -> str:
        return str(self)

    def _repr_html_(self) -> str:
        colour = "#1a7f37" if self.passed else ("#9a6700" if not self.implemented else "#cf222e")
        import html
        return f'<pre style="color:{colour};font-weight:bold">{html.escape(str(self))}</pre>'


def allclose(atol: float = 1e-8, rtol: float = 1e-6) -> Callable[[Any, Any], str | None]:
    """Comparison that returns None when equal, else a short description of the difference."""

    def compare(got, expected):
        try:
            g = np.asarray(got, dtype=float)
        except Exception:
            return f"returned {type(got).__name__}, expected an array like {np.shape(expected)}"
        e = np.asarray(expected, dtype=float)
        if g.shape != e.shape:
            return f"returned shape {g.shape}, expected shape {e.shape}"
        if not np.all(np.isfinite(g) == np.isfinite(e)):
            return "returned NaN/inf where the reference is finite (or vice versa)"
        if not np.allclose(g, e, atol=atol, rtol=rtol, equal_nan=True):
            diff = np.abs(np.nan_to_num(g - e))
            i = np.unravel_index(np.argmax(diff), diff.shape) if diff.ndim else ()
            return (f"differs from the reference by {diff.max():.3g} "
                    f"(at index {tuple(int(x) for x in i)}: got {g[i]!r}, expected {e[i]!r})")
        return None

    return compare


def check_function(student: Callable, reference: Callable, cases: Sequence[Case], *,
                   name: str | None = None,
                   compare: Callable[[Any, Any], str | None] | None = None) -> CheckResult:
    """Run ``student`` and ``reference`` on every case and compare.

    Parameters
    ----------
    student, reference : callable
        Called as ``f(*case.args, **case.kwargs)``.  Arguments are deep-copied
        for each call, so a function that mutates its input cannot affect the other.
    cases : sequence of Case
    name : str, optional
        Name shown in the result (default: the student's function name).
    compare : callable(got, expected) -> str or None
        Returns None when the results agree, else a description of the
        difference.  Default: :func:`allclose` with atol 1e-8, rtol 1e-6.

    Returns
    -------
    CheckResult
        Truthy iff all cases agree.  A ``NotImplementedError`` from the
        student gives ``implemented=False``; any other exception is reported
        as the counterexample.

    Examples
    --------
    >>> r = check_function(lambda x: 2 * x, lambda x: x + x, [Case("x=3", (3.0,))])
    >>> bool(r)
    True
    """
    import copy

    if not callable(student):
        raise ValueError(f"student: expected a function, got {type(student).__name__}")
    if len(cases) == 0:
        raise ValueError("cases: expected at least one case")
    name = name or getattr(student, "__name__", "exercise")
    compare = compare or allclose()
    for case in cases:
        expected = reference(*copy.deepcopy(case.args), **copy.deepcopy(case.kwargs))
        try:
            got = student(*copy.deepcopy(case.args), **copy.deepcopy(case.kwargs))
        except NotImplementedError as exc:
            return CheckResult(name, False, len(cases), str(exc) or "the stub raises NotImplementedError",
                               implemented=False)
        except Exception as exc:  # the student's bug is the counterexample
            return CheckResult(name, False, len(cases),
                               f"on case '{case.label}' raised {type(exc).__name__}: {exc}")
        if got is None and expected is not None:
            return CheckResult(name, False, len(cases), "returned None: did you forget `return`?",
                               implemented=True)
        problem = compare(got, expected)
        if problem is not None:
            return CheckResult(name, False, len(cases), f"on case '{case.label}' the result {problem}")
    return CheckResult(name, True, len(cases), "ok")
