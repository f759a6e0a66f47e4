"""The machinery behind every exercise checker: cases, comparisons, scored results.

An :class:`Exercise` is one record of the course's exercise registry: which
chapter, which stub the student fills (``my_…``), how many points, which
geomlab functions it asks the student to re-implement, how to build its
cases (visible ones and, for grading, hidden ones) and how to compare the
student's answer with the reference.  ``Exercise.check(student)`` runs every
case, so a partly right function earns partial credit, and returns a
:class:`CheckResult` with a score.

In a *core* exercise the reference is off limits: while the student's
function runs, a profiler hook watches for calls of the code objects of the
functions listed in ``reimplements`` (any call, even one whose result is
thrown away or that raises, and whatever name it was bound to).  Such a check
fails with a message naming the function.
"""
from __future__ import annotations

import copy
import importlib
import inspect
import os
import signal
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

__all__ = ["Case", "CaseOutcome", "CheckResult", "Exercise", "check_function",
           "allclose", "exact", "sparse_allclose", "case_lookup", "describe_inputs"]

KINDS = ("warm-up", "core")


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


@dataclass(frozen=True)
class CaseOutcome:
    """What happened on one case: ``message`` is empty when it passed."""

    index: int
    label: str
    passed: bool
    message: str = ""
    hidden: bool = False


@dataclass
class CheckResult:
    """Outcome of a check; truthy iff every case passed.

    Attributes
    ----------
    name : str
        The exercise ("cotan_laplacian") or function name.
    passed : bool
        Every case passed (and no forbidden call was made).
    n_cases : int
        Number of cases run (visible, plus hidden ones in a graded run).
    message : str
        "ok", or the first problem, with how to reproduce it.
    implemented : bool
        False when the stub still raises ``NotImplementedError`` (a TODO).
    cases_passed : int
        How many of the ``n_cases`` agree with the reference.
    max_points : float
        Points of the exercise (1 when the check is not a registered exercise).
    outcomes : tuple of CaseOutcome
        One entry per case, in order.
    forbidden_calls : tuple of str
        Re-implemented geomlab functions the student's code called (core exercises).
    seconds : float
        Wall time of the student's function over all cases.
    """

    name: str
    passed: bool
    n_cases: int
    message: str
    implemented: bool = True
    cases_passed: int = -1
    max_points: float = 1.0
    outcomes: tuple = ()
    forbidden_calls: tuple = ()
    seconds: float = 0.0
    chapter: int | None = None

    def __post_init__(self):
        if self.cases_passed < 0:
            self.cases_passed = self.n_cases if self.passed else 0

    @property
    def score(self) -> float:
        """Fraction of cases passed, in [0, 1]; 0 for a TODO or a forbidden call."""
        if not self.implemented or self.forbidden_calls or self.n_cases == 0:
            return 0.0
        return self.cases_passed / self.n_cases

    @property
    def points(self) -> float:
        """Points earned: ``max_points * score`` (partial credit per case)."""
        return round(self.max_points * self.score, 4)

    def __bool__(self) -> bool:
        return self.passed

    def require(self) -> "CheckResult":
        """Raise ``AssertionError`` with the verdict unless every case passed.

        The raising variant, for a graded cell (nbgrader, otter-grader):
        ``ch09.check_cotan_laplacian(my_cotan_laplacian).require()``.
        """
        if not self.passed:
            raise AssertionError(str(self))
        return self

    def __str__(self) -> str:
        tally = f"{self.cases_passed}/{self.n_cases} cases"
        if self.passed:
            return f"PASS {self.name}: {tally} agree with the reference ({self.points:g}/{self.max_points:g} points)"
        if not self.implemented:
            return f"TODO {self.name}: not implemented yet ({self.message})"
        return f"FAIL {self.name}: {tally} pass ({self.points:g}/{self.max_points:g} points); {self.message}"

    def __repr__(self) -> str:
        return str(self)

    def _repr_html_(self) -> str:
        import html
        colour = "#1a7f37" if self.passed else ("#9a6700" if not self.implemented else "#cf222e")
        return f'<pre style="color:{colour};font-weight:bold;white-space:pre-wrap">{html.escape(str(self))}</pre>'


# --------------------------------------------------------------------------- comparisons

def allclose(atol: float = 1e-8, rtol: float = 1e-6) -> Callable[[Any, Any], str | None]:
    """Float comparison: None when equal within ``atol + rtol*|expected|``, else a description."""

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
            with np.errstate(invalid="ignore"):
                diff = np.abs(np.nan_to_num(g - e))
            i = np.unravel_index(np.argmax(diff), diff.shape) if diff.ndim else ()
            return (f"differs from the reference by {diff.max():.3g} "
                    f"(at index {tuple(int(x) for x in i)}: got {float(g[i])!r}, expected {float(e[i])!r})")
        return None

    return compare


def exact() -> Callable[[Any, Any], str | None]:
    """Integer comparison: the result must have integer values and equal the reference exactly."""

    def compare(got, expected):
        e = np.asarray(expected)
        try:
            g = np.asarray(got)
        except Exception:
            return f"returned {type(got).__name__}, expected integers like {e.shape}"
        if g.dtype == object or not (np.issubdtype(g.dtype, np.number) or g.dtype == bool):
            return f"returned {g.dtype} values, expected integers"
        if g.shape != e.shape:
            return f"returned shape {g.shape}, expected shape {e.shape}"
        if not np.issubdtype(g.dtype, np.integer) and g.dtype != bool:
            if not np.all(np.isfinite(g)) or np.any(g != np.round(g)):
                return "returned non-integer values where integers (indices, counts) are expected"
        gi, ei = g.astype(np.int64), e.astype(np.int64)
        wrong = gi != ei
        if np.any(wrong):
            if gi.ndim == 0:
                return f"is {int(gi)}, expected {int(ei)}"
            i = tuple(int(x) for x in np.argwhere(wrong)[0])
            return (f"has {int(wrong.sum())} of {wrong.size} entries wrong; first at index {i}: "
                    f"got {int(gi[i])}, expected {int(ei[i])}")
        return None

    return compare


def sparse_allclose(atol: float = 1e-8, rtol: float = 1e-6) -> Callable[[Any, Any], str | None]:
    """Like :func:`allclose`, but the result must be a ``scipy.sparse`` matrix (the reference is one)."""
    dense = allclose(atol=atol, rtol=rtol)

    def compare(got, expected):
        import scipy.sparse as sp
        if not sp.issparse(got):
            return (f"is a {type(got).__name__}; the exercise asks for a scipy.sparse matrix "
                    f"(e.g. scipy.sparse.coo_matrix((values, (rows, cols)), shape=(n, n)).tocsr())")
        return dense(got.toarray(), expected.toarray() if sp.issparse(expected) else expected)

    return compare


def describe_inputs(case: Case, *, max_entries: int = 24, max_chars: int = 400) -> str | None:
    """The case's inputs as Python text when they are small enough to print, else None.

    >>> describe_inputs(Case("two numbers and an int", (np.array([0.5, 1.0]), 3)))
    '[0.5, 1. ], 3'
    """
    parts, total = [], 0
    for a in list(case.args) + list(case.kwargs.values()):
        if isinstance(a, (np.ndarray, list, tuple)):
            try:
                arr = np.asarray(a)
            except Exception:
                return None
            if arr.dtype == object:
                return None
            total += arr.size
            text = np.array2string(arr, separator=", ", threshold=max_entries)
        elif isinstance(a, (int, float, bool, str, np.number)) or a is None:
            total += 1
            text = repr(a)
        else:
            return None
        if total > max_entries:
            return None
        parts.append(text)
    names = [""] * len(case.args) + [f"{k}=" for k in case.kwargs]
    out = ", ".join(n + t for n, t in zip(names, parts))
    return out if len(out) <= max_chars else None


# --------------------------------------------------------------------------- forbidden calls

def _resolve(dotted: str):
    """The object named ``geomlab.module.function`` (or a class, or ``Class.method``)."""
    parts = dotted.split(".")
    for k in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:k]))
        except ImportError:
            continue
        for attr in parts[k:]:
            obj = getattr(obj, attr)
        return obj
    raise ValueError(f"reimplements: cannot import {dotted!r}")


def _code_objects(obj) -> list:
    """Code objects whose execution means ``obj`` was called (functions, methods, classes)."""
    if isinstance(obj, (staticmethod, classmethod)):
        obj = obj.__func__
    if isinstance(obj, property):
        return [c for f in (obj.fget, obj.fset) if f for c in _code_objects(f)]
    if inspect.isclass(obj):
        return [c for k, v in vars(obj).items() if not (k.startswith("__") and k not in ("__init__", "__new__", "__call__"))
                for c in _code_objects(v)]
    if callable(obj):
        inner = inspect.unwrap(obj)
        code = getattr(inner, "__code__", None)
        if code is None:
            py = getattr(inner, "py_func", None)          # a numba dispatcher
            code = getattr(py, "__code__", None)
        return [code] if code is not None else []
    return []


class _CallWatcher:
    """Context manager recording calls of the given functions (a ``sys.setprofile`` hook).

    ``names`` are functions, methods or classes (their code objects are watched);
    ``packages`` are whole library packages (``"scipy.sparse.csgraph"``): any
    Python-level function of theirs that runs counts as a call of the package.
    Compiled functions run no Python frame of their own, but every public
    routine of scipy's compiled packages validates its input in Python first.
    """

    def __init__(self, names: Sequence[str], packages: Sequence[str] = ()):
        self.codes = {}
        for name in names:
            for code in _code_objects(_resolve(name)):
                self.codes[code] = name
        self.folders = []
        for pkg in packages:
            mod = importlib.import_module(pkg)
            where = getattr(mod, "__path__", None)
            folder = list(where)[0] if where else str(Path(mod.__file__).parent)
            self.folders.append((str(Path(folder)) + os.sep, pkg))
        self._memo: dict = {}
        self.seen: dict[str, None] = {}

    @property
    def active(self) -> bool:
        return bool(self.codes or self.folders)

    def _package_of(self, code):
        hit = self._memo.get(code, False)
        if hit is False:
            hit = next((pkg for folder, pkg in self.folders if code.co_filename.startswith(folder)), None)
            self._memo[code] = hit
        return hit

    def _hook(self, frame, event, arg):
        if event == "call":
            code = frame.f_code
            name = self.codes.get(code)
            if name is None and self.folders:
                name = self._package_of(code)
            if name is not None:
                self.seen[name] = None
        if self._previous is not None:
            self._previous(frame, event, arg)

    def __enter__(self):
        self._previous = sys.getprofile()
        self._previous_threads = threading.getprofile()
        if self.active:
            sys.setprofile(self._hook)
            threading.setprofile(self._hook)
        return self

    def __exit__(self, *exc):
        if self.active:
            if sys.getprofile() != self._hook:           # the student's code switched the watch off
                self.seen["sys.setprofile (the checker's call watch was switched off)"] = None
            sys.setprofile(self._previous)
            threading.setprofile(self._previous_threads)
        return False


class _Timeout(BaseException):
    """Raised inside the student's function when its time limit is reached."""


class _TimeLimit:
    """Interrupt the student's function after ``seconds`` (SIGALRM, main thread, Unix only)."""

    def __init__(self, seconds: float | None):
        self.seconds = seconds
        self.active = (seconds is not None and hasattr(signal, "setitimer")
                       and threading.current_thread() is threading.main_thread())

    def _fire(self, *_):
        raise _Timeout()

    def __enter__(self):
        if self.active:
            self._old = signal.signal(signal.SIGALRM, self._fire)
            signal.setitimer(signal.ITIMER_REAL, self.seconds)
        return self

    def __exit__(self, *exc):
        if self.active:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, self._old)
        return False


# --------------------------------------------------------------------------- running a check

def check_function(student: Callable, reference: Callable, cases: Sequence[Case], *,
                   name: str | None = None,
                   compare: Callable[[Any, Any], str | None] | None = None,
                   forbidden: Sequence[str] = (),
                   forbidden_packages: Sequence[str] = (),
                   n_visible: int | None = None,
                   reproduce: str | None = None,
                   max_points: float = 1.0,
                   time_limit: float | None = None,
                   chapter: int | None = None) -> CheckResult:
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
    forbidden : sequence of str
        Dotted names of geomlab functions the student may not call (the ones
        a core exercise re-implements).  Any call fails the whole check.
    forbidden_packages : sequence of str
        Library packages that would do the exercise for the student
        (``"scipy.sparse.csgraph"`` in a Dijkstra exercise); using them fails too.
    n_visible : int, optional
        Cases from this index on are hidden (graded runs): their inputs are not printed.
    reproduce : str, optional
        Expression giving a visible case's inputs, with ``{i}`` for its index,
        e.g. ``'ch09.cases("cotan_laplacian")[{i}]'``.
    max_points : float
        Points for all cases; the result earns ``max_points * passed / n``.
    time_limit : float, optional
        Seconds for the student's function over all cases (None: no limit).

    Returns
    -------
    CheckResult
        Truthy iff all cases agree.  A ``NotImplementedError`` from the
        student gives ``implemented=False``; any other exception is reported
        as the counterexample of that case, and the other cases still run.

    Examples
    --------
    >>> r = check_function(lambda x: 2 * x, lambda x: x + x, [Case("x=3", (3.0,))])
    >>> bool(r), r.cases_passed, r.points
    (True, 1, 1.0)
    """
    if not callable(student):
        raise ValueError(f"student: expected a function, got {type(student).__name__}")
    if len(cases) == 0:
        raise ValueError("cases: expected at least one case")
    name = name or getattr(student, "__name__", "exercise")
    compare = compare or allclose()
    n = len(cases)
    n_visible = n if n_visible is None else n_visible
    watcher = _CallWatcher(forbidden, forbidden_packages)
    outcomes = []
    spent = 0.0
    common = dict(n_cases=n, max_points=max_points, chapter=chapter)
    for i, case in enumerate(cases):
        hidden = i >= n_visible
        where = (f"hidden case {i - n_visible + 1} ('{case.label}')" if hidden
                 else f"case {i + 1} of {n_visible} ('{case.label}')")
        expected = reference(*copy.deepcopy(case.args), **copy.deepcopy(case.kwargs))
        args, kwargs = copy.deepcopy(case.args), copy.deepcopy(case.kwargs)
        left = None if time_limit is None else max(time_limit - spent, 1e-3)
        t0 = time.perf_counter()
        try:
            with _TimeLimit(left), watcher:
                got = student(*args, **kwargs)
            problem = None
        except NotImplementedError as exc:
            return CheckResult(name, False, message=str(exc) or "the stub raises NotImplementedError",
                               implemented=False, cases_passed=0, **common)
        except _Timeout:
            spent += time.perf_counter() - t0
            outcomes.append(CaseOutcome(i, case.label, False, f"{where}: time limit of {time_limit:g} s reached", hidden))
            for j in range(i + 1, n):
                outcomes.append(CaseOutcome(j, cases[j].label, False, "not run (time limit)", j >= n_visible))
            break
        except Exception as exc:  # the student's bug is the counterexample
            got, problem = None, f"raised {type(exc).__name__}: {exc}"
        spent += time.perf_counter() - t0
        if problem is None:
            if got is None and expected is not None:
                problem = "returned None (did you forget `return`?)"
            else:
                problem = compare(got, expected)
        if problem is None:
            outcomes.append(CaseOutcome(i, case.label, True, "", hidden))
            continue
        how = ""
        if not hidden:
            shown = describe_inputs(case)
            if shown is not None:
                how = f" Inputs: ({shown})."
            elif reproduce:
                how = f" Inputs: {reproduce.format(i=i)}."
        problem = problem.rstrip(". ")
        if not problem.startswith(("raised", "returned")):
            problem = f"the result {problem}"
        outcomes.append(CaseOutcome(i, case.label, False, f"{where}: {problem}.{how}", hidden))
    forbidden_calls = tuple(watcher.seen)
    passed_n = sum(o.passed for o in outcomes)
    if forbidden_calls:
        calls = ", ".join(f"`{c}`" for c in forbidden_calls)
        return CheckResult(name, False, message=(f"uses {calls}, which is what this exercise asks you to write "
                                                 f"(no points until it does not call it)"),
                           cases_passed=passed_n, outcomes=tuple(outcomes),
                           forbidden_calls=forbidden_calls, seconds=spent, **common)
    failed = [o for o in outcomes if not o.passed]
    message = "ok" if not failed else failed[0].message
    if len(failed) > 1:
        message += f" (and {len(failed) - 1} other case(s) fail)"
    return CheckResult(name, not failed and len(outcomes) == n, message=message, cases_passed=passed_n,
                       outcomes=tuple(outcomes), seconds=spent, **common)


@dataclass(frozen=True)
class Exercise:
    """One exercise of the course: a record of the registry and its checker.

    Parameters
    ----------
    chapter : int
        1–16.
    name : str
        Short name, unique in its chapter (``"cotan_laplacian"``); the stub is ``my_<name>``
        unless ``stub`` says otherwise.
    kind : {"warm-up", "core"}
        A core exercise implements one whole algorithm of the chapter.
    points : int
        Points of the exercise (earned in proportion to the cases passed).
    summary : str
        The contract the student's function meets, shown as the checker's docstring.
    reference : callable
        Computes the expected result of a case (``reference(*case.args, **case.kwargs)``).
    make_cases : callable(hidden: bool) -> list of Case
        The visible cases, followed by the hidden ones when ``hidden`` is true.
    compare : callable(got, expected) -> str or None
        Default :func:`allclose`.
    reimplements : tuple of str
        Dotted names of the geomlab functions the exercise asks the student to
        write; a core exercise's check fails if the student calls any of them.
    stub : str
        Name of the function the student fills in the notebook.
    prepare : callable(student) -> callable, optional
        Adapts the student's function before comparing (e.g. sparse → dense).
    time_limit : float
        Seconds the student's function may take over all cases.
    forbids : tuple of str
        Library packages that would do a core exercise for the student
        (``"scipy.sparse.csgraph"``, ``"scipy.interpolate"``): using them fails the check too.
    """

    chapter: int
    name: str
    kind: str
    points: int
    summary: str
    reference: Callable
    make_cases: Callable[[bool], list]
    compare: Callable | None = None
    reimplements: tuple = ()
    stub: str = ""
    prepare: Callable | None = None
    time_limit: float = 60.0
    forbids: tuple = ()
    _memo: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"kind: expected one of {KINDS}, got {self.kind!r}")
        if not self.stub:
            object.__setattr__(self, "stub", f"my_{self.name}")
        if self.kind == "core" and not self.reimplements:
            raise ValueError(f"{self.name}: a core exercise must list what it reimplements")

    def _built_cases(self, hidden: bool) -> tuple:
        """The cases, built once per exercise and kind (``check_function`` copies their arguments per call)."""
        memo = self._memo
        if hidden not in memo:
            memo[hidden] = tuple(self.make_cases(hidden))
        return memo[hidden]

    def cases(self, *, hidden: bool = False) -> list:
        """The cases of the check: the visible ones (those printed in a FAIL), plus hidden ones.

        A copy: changing its arrays does not change what the check runs.
        """
        return copy.deepcopy(list(self._built_cases(hidden)))

    def check(self, student, *, hidden: bool = False, time_limit: float | None = None) -> CheckResult:
        """Run the student's function on every case; see :func:`check_function`."""
        visible = self._built_cases(False)
        cases = self._built_cases(True) if hidden else visible
        f = self.prepare(student) if (self.prepare is not None and callable(student)) else student
        return check_function(f, self.reference, cases, name=self.name, compare=self.compare,
                              forbidden=self.reimplements if self.kind == "core" else (),
                              forbidden_packages=self.forbids if self.kind == "core" else (),
                              n_visible=len(visible), max_points=self.points,
                              reproduce=f'ch{self.chapter:02d}.cases("{self.name}")[{{i}}]',
                              time_limit=self.time_limit if time_limit is None else time_limit,
                              chapter=self.chapter)

    def grade(self, student) -> float:
        """Points earned with the hidden cases, for an autograded cell (nbgrader's partial credit).

        Prints the verdict; whatever the student's code writes to stderr (warnings)
        is dropped, because nbgrader scores a cell with stderr output as 0.
        """
        import contextlib
        import io
        import warnings
        with contextlib.redirect_stderr(io.StringIO()), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            result = self.check(student, hidden=True)
        print(result)
        return result.points

    def checker(self) -> Callable:
        """A module-level ``check_<name>(student, *, hidden=False)`` function with the summary as docstring."""
        def check(student, *, hidden: bool = False) -> CheckResult:
            return self.check(student, hidden=hidden)
        check.__name__ = check.__qualname__ = f"check_{self.name}"
        kind = "Core exercise" if self.kind == "core" else "Warm-up"
        pts = f"{self.points} point" + ("s" if self.points != 1 else "")
        re = ""
        if self.reimplements:
            re = "\n\nReimplements (do not call): " + ", ".join(f"``{r}``" for r in self.reimplements + self.forbids) + "."
        check.__doc__ = (f"{kind} ({pts}): check ``{self.stub}``.\n\n{self.summary}{re}\n\n"
                         f"Returns a :class:`~geomlab.exercises.CheckResult`; ``hidden=True`` adds the graded cases.")
        return check


def case_lookup(exercises: Sequence[Exercise]) -> Callable:
    """A chapter module's ``cases(name, *, hidden=False)``: the inputs of an exercise's cases.

    ``ch09.cases("cotan_laplacian")[2]`` is the third case; its ``args`` are
    what the student's function received.
    """
    by_name = {e.name: e for e in exercises}

    def cases(name: str, *, hidden: bool = False) -> list:
        """The cases of the exercise ``name`` (see :func:`geomlab.exercises.registry`)."""
        if name not in by_name:
            raise ValueError(f"name: expected one of {sorted(by_name)}, got {name!r}")
        return by_name[name].cases(hidden=hidden)

    return cases
