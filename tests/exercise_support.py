"""What the exercise tests share: the instructor's solution modules and the "wrong answer caught" assertion."""
from __future__ import annotations

import functools
import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SOLUTIONS = ROOT / "instructor" / "solutions"


@functools.lru_cache(maxsize=None)
def solution_module(chapter: int):
    """``instructor/solutions/chNN.py`` (not a package: loaded from its file), once per test session."""
    path = SOLUTIONS / f"ch{chapter:02d}.py"
    spec = importlib.util.spec_from_file_location(f"geomlab_solutions_ch{chapter:02d}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def assert_caught(result, *, partial=None, lookup=None, printed_ok=True, allow_hidden=False):
    """A plausible wrong answer is caught: implemented, FAIL, the message names a case.

    Parameters
    ----------
    partial : None, True or False
        True: strictly between 0 and all the points (right on some cases);
        False: no case passes and no points; None: no claim.
    lookup : str, optional
        ``'chNN.cases("name")'``: the message must say how to get the case's inputs
        (that lookup; or the printed inputs, unless ``printed_ok`` is False; or, with
        ``allow_hidden``, a hidden case).
    """
    assert not result and result.implemented, str(result)
    assert str(result).startswith("FAIL") and "case " in result.message, str(result)
    assert not result.forbidden_calls, str(result)
    if partial is True:
        assert 0 < result.cases_passed < result.n_cases and 0 < result.points < result.max_points, str(result)
    elif partial is False:
        assert result.cases_passed == 0 and result.points == 0, str(result)
    if lookup is not None:
        how = [f"{lookup}["] + (["Inputs: ("] if printed_ok else []) + (["hidden case"] if allow_hidden else [])
        assert any(h in result.message for h in how), result.message
    return result
