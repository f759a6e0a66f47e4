"""nbgrader source notebooks from the chapter notebooks and the instructor's solutions.

    python -m geomlab.nbgrader_source COURSE --chapters 9 10   # COURSE/source/chNN/NN-….ipynb
    cd COURSE && nbgrader generate_assignment ch09 && … && nbgrader autograde ch09

nbgrader (https://nbgrader.readthedocs.io) is the standard autograder on
JupyterHub; its source notebooks mark *solution* cells, whose solution region
it replaces by ``raise NotImplementedError()`` in the released assignment,
and *autograder test* cells, locked and worth points.  Here every exercise of
the chapter (:func:`geomlab.exercises.registry`) becomes:

- its stub cell, as a solution cell: the stub's ``def`` line and docstring,
  then ``### BEGIN SOLUTION`` … ``### END SOLUTION`` around the body of the
  instructor's solution (``instructor/solutions/chNN.py``, with the module's
  imports and helpers nested inside it so the cell stands alone);
- the notebook's own check cell, unchanged (feedback on the visible cases);
- a new locked autograder cell, ``grade(NN, "name", my_name)``, worth the
  exercise's points: it runs the hidden cases and returns the points earned,
  which nbgrader takes as partial credit.

See instructor/README.md for the whole route.
"""
from __future__ import annotations

import argparse
import ast
import copy
import textwrap
from pathlib import Path

__all__ = ["source_notebook", "write_course", "NBGRADER_CONFIG"]

ROOT = Path(__file__).resolve().parents[1]

NBGRADER_CONFIG = '''\
# nbgrader configuration of the geomlab course (written by python -m geomlab.nbgrader_source)
c = get_config()  # noqa: F821
c.CourseDirectory.course_id = "geomlab"
c.CourseDirectory.root = "."
# the autograder cells call geomlab's checkers with hidden cases; give slow student code time
c.ExecutePreprocessor.timeout = 300
'''


def _solution_parts(path: Path) -> tuple[str, dict]:
    """(support code, {function name: body source}) of a solution module."""
    text = path.read_text(encoding="utf-8")
    tree = ast.parse(text)
    lines = text.splitlines(keepends=True)
    support, bodies = [], {}
    for node in tree.body:
        first_line = min([node.lineno] + [d.lineno for d in getattr(node, "decorator_list", [])])
        seg = "".join(lines[first_line - 1: node.end_lineno])
        if isinstance(node, ast.FunctionDef) and node.name.startswith("my_"):
            first = node.body[0]
            start = first.lineno - 1
            if isinstance(first, ast.Expr) and isinstance(getattr(first, "value", None), ast.Constant) \
                    and isinstance(first.value.value, str) and len(node.body) > 1:
                start = node.body[1].lineno - 1          # drop the solution's docstring
            bodies[node.name] = textwrap.dedent("".join(lines[start: node.end_lineno]))
        elif isinstance(node, ast.Expr) and isinstance(getattr(node, "value", None), ast.Constant):
            continue                                      # the module docstring
        else:
            support.append(seg)
    return "".join(support), bodies


def _stub_header(src: str, stub: str) -> str:
    """The stub cell's ``def`` line(s) and docstring, without its body."""
    tree = ast.parse(src)
    fn = next(n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == stub)
    lines = src.splitlines(keepends=True)
    first = fn.body[0]
    if isinstance(first, ast.Expr) and isinstance(getattr(first, "value", None), ast.Constant):
        end = first.end_lineno
    else:
        end = first.lineno - 1
    return "".join(lines[fn.lineno - 1: end])


def _meta(**kw) -> dict:
    return {"nbgrader": {"schema_version": 3, "task": False, **kw}}


def source_notebook(chapter: int, *, notebook=None, solutions=None):
    """The nbgrader source version of one chapter notebook.

    Parameters
    ----------
    chapter : int
        1–16.
    notebook : path, optional
        The chapter notebook (default ``notebooks/NN-*.ipynb`` of the repository).
    solutions : path, optional
        The solutions module (default ``instructor/solutions/chNN.py``).

    Returns
    -------
    nbformat.NotebookNode
    """
    import nbformat

    from .exercises import chapter_module

    exercises = chapter_module(chapter).EXERCISES
    if notebook is None:
        found = sorted((ROOT / "notebooks").glob(f"{chapter:02d}-*.ipynb"))
        if len(found) != 1:
            raise ValueError(f"notebook: expected one notebooks/{chapter:02d}-*.ipynb, found {len(found)}")
        notebook = found[0]
    solutions = Path(solutions) if solutions else ROOT / "instructor" / "solutions" / f"ch{chapter:02d}.py"
    if not solutions.is_file():
        raise ValueError(f"solutions: expected the instructor's solutions file, {solutions} does not exist")
    nb = nbformat.read(str(notebook), as_version=4)
    support, bodies = _solution_parts(solutions)
    cells = []
    by_stub = {e.stub: e for e in exercises}
    pending = {}
    for cell in nb.cells:
        src = cell.source
        stub = next((s for s in by_stub if f"def {s}(" in src), None) if cell.cell_type == "code" else None
        if stub is not None:
            if stub not in bodies:
                raise ValueError(f"solutions: {solutions.name} has no function {stub}")
            body = (support.rstrip() + "\n\n" if support.strip() else "") + bodies[stub]
            new = copy.deepcopy(cell)
            new.source = (_stub_header(src, stub) + "    ### BEGIN SOLUTION\n"
                          + textwrap.indent(body.rstrip() + "\n", "    ") + "    ### END SOLUTION\n")
            new.metadata.update(_meta(grade=False, solution=True, locked=False, grade_id=f"{stub}"))
            cells.append(new)
            pending[stub] = by_stub[stub]
            continue
        cells.append(cell)
        done = [s for s, e in pending.items()
                if cell.cell_type == "code" and f"check_{e.name}({s}" in src]
        for s in done:
            e = pending.pop(s)
            test = nbformat.v4.new_code_cell(
                f"# autograded: {e.points} point(s), hidden cases, partial credit\n"
                f"from geomlab.exercises import grade\n"
                f"grade({e.chapter}, {e.name!r}, {e.stub})")
            test.metadata.update(_meta(grade=True, solution=False, locked=True, points=e.points,
                                       grade_id=f"test_{e.name}"))
            cells.append(test)
    missing = sorted(set(by_stub) - {c.metadata.get("nbgrader", {}).get("grade_id") for c in cells})
    if missing or pending:
        raise ValueError(f"notebook: no stub cell for {missing} or no check cell for {sorted(pending)}")
    nb.cells = cells
    return nb


def write_course(course, chapters, **kw) -> list[Path]:
    """Write ``course/source/chNN/<notebook>`` for each chapter and ``course/nbgrader_config.py``."""
    import nbformat

    course = Path(course)
    written = []
    for ch in chapters:
        found = sorted((ROOT / "notebooks").glob(f"{ch:02d}-*.ipynb"))
        nb = source_notebook(ch, **kw)
        target = course / "source" / f"ch{ch:02d}" / found[0].name
        target.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, str(target))
        written.append(target)
    config = course / "nbgrader_config.py"
    if not config.exists():
        config.write_text(NBGRADER_CONFIG, encoding="utf-8")
    return written


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m geomlab.nbgrader_source",
                                description="Write nbgrader source notebooks of the chapters into COURSE/source/.")
    p.add_argument("course", metavar="COURSE", help="the nbgrader course directory")
    p.add_argument("--chapters", type=int, nargs="+", default=list(range(1, 17)))
    a = p.parse_args(argv)
    try:
        for path in write_course(a.course, a.chapters):
            print(path)
    except ValueError as exc:
        p.error(str(exc))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
