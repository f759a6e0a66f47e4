#!/usr/bin/env python3
"""Build a synthetic class of submitted notebooks, to try ``course.py grade`` on.

    python instructor/synthetic_class.py OUT --chapter 9 --students 30
    python3 course.py grade OUT --out grades.csv

Each submission is the chapter's notebook as a student would hand it in:

- ``correct``: every stub replaced by the reference solution (``instructor/solutions/chNN.py``);
- ``partly-wrong``: the solutions, but one core exercise answers ``None`` on every other call
  (partial credit) and one warm-up returns twice the right answer;
- ``stubs``: the notebook as shipped (every check TODO);
- ``raises``: the solutions, plus a cell that raises before the exercises;
- ``loops``: the solutions, plus one exercise that loops forever (and, in every fourth, a
  top-level cell that loops forever).

The mix for ``--students 30``: 14 correct, 8 partly wrong, 4 stubs, 2 raise, 2 loop.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _notebook(chapter: int) -> dict:
    path, = (ROOT / "notebooks").glob(f"{chapter:02d}-*.ipynb")
    return json.loads(path.read_text(encoding="utf-8"))


def _code(src: str) -> dict:
    return {"cell_type": "code", "metadata": {}, "execution_count": None, "outputs": [],
            "source": src.splitlines(keepends=True)}


def submission(chapter: int, kind: str, *, exercises, loop_top_level: bool = False,
               only_exercise_cells: bool = False) -> dict:
    """The chapter notebook with the stubs answered according to ``kind``.

    ``only_exercise_cells`` limits the notebook to its first code cell (the imports) plus the
    exercise cells, for fast tests.
    """
    nb = _notebook(chapter)
    solution = (ROOT / "instructor" / "solutions" / f"ch{chapter:02d}.py").read_text(encoding="utf-8")
    stubs = {e.stub for e in exercises}
    cells = nb["cells"]
    if only_exercise_cells:
        first = next(i for i, c in enumerate(cells) if c["cell_type"] == "code")
        cells = [cells[first]] + [c for c in cells if c["cell_type"] == "code"
                                  and any(f"def {s}(" in "".join(c["source"]) or f"({s})" in "".join(c["source"])
                                          for s in stubs)]
    if kind != "stubs":
        out = []
        for c in cells:
            src = "".join(c["source"])
            if c["cell_type"] == "code" and any(f"def {s}(" in src for s in stubs):
                c = dict(c, source=["# answered in the solution cell above\n"])
            out.append(c)
        cells = out
        first = next(i for i, c in enumerate(cells) if c["cell_type"] == "code")
        extra = [_code(solution)]
        core = [e for e in exercises if e.kind == "core"]
        warm = [e for e in exercises if e.kind == "warm-up"]
        if kind == "partly-wrong":
            if core:
                extra.append(_code(
                    f"_right_{core[0].stub} = {core[0].stub}\n_calls = [0]\n\n"
                    f"def {core[0].stub}(*args, **kwargs):\n"
                    f"    _calls[0] += 1\n"
                    f"    return _right_{core[0].stub}(*args, **kwargs) if _calls[0] % 2 else None\n"))
            if warm:
                extra.append(_code(
                    f"_right_{warm[0].stub} = {warm[0].stub}\n\n"
                    f"def {warm[0].stub}(*args, **kwargs):\n"
                    f"    import numpy as np\n"
                    f"    return 2 * np.asarray(_right_{warm[0].stub}(*args, **kwargs), dtype=float) + 1\n"))
        elif kind == "raises":
            extra.append(_code("raise RuntimeError('a bug in a cell above the exercises')\n"))
        elif kind == "loops":
            target = core[-1] if core else exercises[-1]
            extra.append(_code(f"def {target.stub}(*args, **kwargs):\n    while True:\n        pass\n"))
            if loop_top_level:
                extra.append(_code("while True:   # forgot the stopping condition\n    pass\n"))
        cells = cells[: first + 1] + extra + cells[first + 1:]
    return dict(nb, cells=cells)


MIX_30 = ["correct"] * 14 + ["partly-wrong"] * 8 + ["stubs"] * 4 + ["raises"] * 2 + ["loops"] * 2


def build(out, *, chapter: int = 9, students: int = 30, only_exercise_cells: bool = False) -> list[tuple]:
    """Write ``students`` submissions into ``out``; returns (student, kind) pairs."""
    from geomlab.exercises import chapter_module

    exercises = chapter_module(chapter).EXERCISES
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    kinds = ["correct", "partly-wrong", "stubs", "raises", "loops"]
    mix = (MIX_30 * (students // 30 + 1))[:students] if students >= 30 else \
        [kinds[k % len(kinds)] for k in range(students)]
    made = []
    for k, kind in enumerate(mix):
        student = f"student{k + 1:02d}-{kind}"
        nb = submission(chapter, kind, exercises=exercises, loop_top_level=(kind == "loops" and k % 2 == 1),
                        only_exercise_cells=only_exercise_cells)
        name = f"{chapter:02d}-submission.ipynb"
        target = out / student / name if k % 2 else out / f"{student}.ipynb"   # both layouts
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(json.dumps(nb, indent=1), encoding="utf-8")
        made.append((student, kind))
    return made


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("out")
    p.add_argument("--chapter", type=int, default=9)
    p.add_argument("--students", type=int, default=30)
    p.add_argument("--only-exercise-cells", action="store_true",
                   help="keep only the import cell and the exercise cells (fast)")
    a = p.parse_args(argv)
    for student, kind in build(a.out, chapter=a.chapter, students=a.students,
                               only_exercise_cells=a.only_exercise_cells):
        print(student, kind)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
