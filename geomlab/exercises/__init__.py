"""Exercise checkers: compare a student's function with geomlab's reference.

Each chapter has a module ``geomlab.exercises.chNN`` with one ``check_…``
function per exercise.  A checker runs the student's function on several
cases (meshes, curves, parameters), compares with the reference and returns
a :class:`CheckResult` that prints ``PASS`` or the first counterexample.
A stub that raises ``NotImplementedError`` is reported as "not implemented
yet" without raising, so the shipped notebooks run unmodified.
"""
from ._checker import Case, CheckResult, check_function

__all__ = ["Case", "CheckResult", "check_function"]
