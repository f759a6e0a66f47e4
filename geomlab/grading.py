"""Grade a class: execute each submitted notebook headless and score its exercises.

``python3 course.py grade DIR --out grades.csv`` calls :func:`main`.  ``DIR``
holds one notebook per student (``DIR/alice.ipynb``) or one folder per
student (``DIR/alice/09-laplace-beltrami.ipynb``, any depth, several chapters).

Each notebook runs in its own process, in a fresh kernel, with a time limit
per cell and one for the whole notebook; cells that raise are recorded and
execution goes on (as nbgrader does).  Then, in the same kernel, every
exercise of the notebook's chapter (:func:`geomlab.exercises.registry`) is
checked on the student's ``my_…`` function *with the hidden cases* and its own
time limit; each result is written to disk as soon as it is known, so a
notebook that hangs or kills its kernel keeps the points it reached.  One
submission never stops the grading of the others.

Outputs
-------
``grades.csv``
    One row per (student, exercise): ``student, chapter, exercise, cases_passed, cases, points``.
``grades.details.csv``
    The same rows with ``max_points``, ``status`` (pass, fail, todo, forbidden,
    missing, timeout, error) and the checker's message.
``grades.summary.txt``
    Points per student and per exercise, and every notebook that raised or timed out.

Student code is run as it is: grade in a container or a throw-away account
(deploy/INSTRUCTOR.md), as with any autograder.
"""
from __future__ import annotations

import argparse
import csv
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

__all__ = ["Submission", "find_submissions", "chapter_of", "grade_submission", "grade_class", "main",
           "COLUMNS"]

COLUMNS = ("student", "chapter", "exercise", "cases_passed", "cases", "points")
DETAIL_COLUMNS = COLUMNS + ("max_points", "status", "message")


@dataclass(frozen=True)
class Submission:
    """One notebook of one student."""

    student: str
    path: Path
    chapter: int


@dataclass
class NotebookRun:
    """What happened when one submission was executed and graded."""

    submission: Submission
    rows: list = field(default_factory=list)
    problems: list = field(default_factory=list)
    seconds: float = 0.0


def chapter_of(path) -> int | None:
    """The chapter of a notebook: its file name ``NN-…`` or its ``from geomlab.exercises import chNN``."""
    path = Path(path)
    m = re.match(r"(\d{2})[-_]", path.name)
    if m and 1 <= int(m.group(1)) <= 16:
        return int(m.group(1))
    try:
        nb = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    for cell in nb.get("cells", []):
        src = "".join(cell.get("source", []))
        m = re.search(r"geomlab\.exercises import .*\bch(\d{2})\b", src)
        if m and 1 <= int(m.group(1)) <= 16:
            return int(m.group(1))
    return None


def find_submissions(folder) -> tuple[list[Submission], list[str]]:
    """Submissions in ``folder``: ``student.ipynb`` files and ``student/`` folders.

    Returns
    -------
    submissions : list of Submission
        Sorted by student, then chapter.
    skipped : list of str
        Notebooks whose chapter cannot be told (reported, not graded).
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise ValueError(f"DIR: expected a folder of submitted notebooks, got {str(folder)!r}")
    subs, skipped = [], []
    for entry in sorted(folder.iterdir()):
        if entry.name.startswith("."):
            continue
        if entry.is_file() and entry.suffix == ".ipynb":
            found = [(entry.stem, entry)]
        elif entry.is_dir():
            found = [(entry.name, p) for p in sorted(entry.rglob("*.ipynb"))
                     if ".ipynb_checkpoints" not in p.parts]
        else:
            continue
        for student, path in found:
            ch = chapter_of(path)
            if ch is None:
                skipped.append(f"{path}: no chapter (name it NN-….ipynb or import geomlab.exercises.chNN)")
            else:
                subs.append(Submission(student, path, ch))
    return sorted(subs, key=lambda s: (s.student, s.chapter, str(s.path))), skipped


# The code run in the student's kernel after the notebook: it checks each exercise and appends
# one JSON line per exercise to the results file, as soon as it is known.
_GRADE_CELL = """\
def __geomlab_grade(results, chapter, time_limit, namespace):
    import json
    from geomlab.exercises import chapter_module
    for ex in chapter_module(chapter).EXERCISES:
        row = {{"exercise": ex.name, "max_points": ex.points, "cases": len(ex.cases(hidden=True))}}
        student = namespace.get(ex.stub)
        if not callable(student):
            row.update(status="missing", cases_passed=0, points=0.0,
                       message=f"no function {{ex.stub}} in the notebook")
        else:
            try:
                r = ex.check(student, hidden=True, time_limit=time_limit)
            except BaseException as exc:
                row.update(status="error", cases_passed=0, points=0.0,
                           message=f"the check itself raised {{type(exc).__name__}}: {{exc}}")
            else:
                status = ("pass" if r.passed else "todo" if not r.implemented else
                          "forbidden" if r.forbidden_calls else
                          "timeout" if "time limit" in r.message else "fail")
                row.update(status=status, cases_passed=r.cases_passed, cases=r.n_cases, points=r.points,
                           message=str(r))
        with open(results, "a", encoding="utf-8") as fh:
            fh.write(json.dumps(row) + "\\n")
__geomlab_grade({results!r}, {chapter}, {time_limit!r}, globals())
"""


def _run_one(path: str, results: str, chapter: int, cell_timeout: float, exercise_timeout: float) -> int:
    """Child process: execute the notebook, then grade it in the same kernel (see ``_GRADE_CELL``)."""
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    nb.cells.append(nbformat.v4.new_code_cell(_GRADE_CELL.format(results=results, chapter=chapter,
                                                                 time_limit=exercise_timeout)))
    client = NotebookClient(nb, timeout=int(cell_timeout), kernel_name="python3", allow_errors=True,
                            interrupt_on_timeout=True, resources={"metadata": {"path": str(Path(path).parent)}})
    problems = []
    try:
        client.execute()
    except Exception as exc:  # the kernel died, or a timeout could not be interrupted
        problems.append(f"execution stopped: {type(exc).__name__}: {str(exc).strip().splitlines()[-1:]}")
    for i, cell in enumerate(nb.cells[:-1]):
        for out in cell.get("outputs", []):
            if out.get("output_type") == "error":
                problems.append(f"cell {i} raised {out.get('ename')}: {out.get('evalue', '')[:120]}")
    with open(results + ".problems", "w", encoding="utf-8") as fh:
        json.dump(problems, fh)
    return 0


def grade_submission(sub: Submission, *, cell_timeout: float = 120, notebook_timeout: float = 600,
                     exercise_timeout: float = 60) -> NotebookRun:
    """Execute and grade one notebook in a child process; never raises for the student's code.

    Every exercise of the chapter gets a row: the ones the kernel did not reach
    (it hung past ``notebook_timeout`` or died) score 0 with status "timeout" or "error".
    """
    from .exercises import chapter_module

    run = NotebookRun(sub)
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="geomlab-grade-") as tmp:
        results = os.path.join(tmp, "results.jsonl")
        cmd = [sys.executable, "-m", "geomlab.grading", "_run_one", str(sub.path), results, str(sub.chapter),
               str(cell_timeout), str(exercise_timeout)]
        env = dict(os.environ, MPLBACKEND="Agg", PYTHONHASHSEED="0")
        proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                start_new_session=True)
        timed_out = False
        try:
            _, err = proc.communicate(timeout=notebook_timeout)
        except subprocess.TimeoutExpired:
            timed_out = True
            try:
                os.killpg(proc.pid, signal.SIGKILL)          # the kernel is in the same session
            except ProcessLookupError:
                pass
            _, err = proc.communicate()
            run.problems.append(f"stopped after the notebook time limit of {notebook_timeout:g} s")
        graded = {}
        if os.path.exists(results):
            with open(results, encoding="utf-8") as fh:
                for line in fh:
                    try:
                        row = json.loads(line)
                    except ValueError:
                        continue
                    graded[row["exercise"]] = row
        if os.path.exists(results + ".problems"):
            with open(results + ".problems", encoding="utf-8") as fh:
                run.problems += json.load(fh)
        elif not timed_out and proc.returncode != 0:
            tail = (err or b"").decode(errors="replace").strip().splitlines()[-1:]
            run.problems.append(f"the grader process failed ({proc.returncode}): {tail}")
    for ex in chapter_module(sub.chapter).EXERCISES:
        row = graded.get(ex.name)
        if row is None:
            why = "timeout" if timed_out else "error"
            row = {"exercise": ex.name, "max_points": ex.points, "cases": len(ex.cases(hidden=True)),
                   "cases_passed": 0, "points": 0.0, "status": why,
                   "message": "not graded: the notebook " + ("ran past its time limit" if timed_out
                                                             else "stopped before grading")}
        row.update(student=sub.student, chapter=sub.chapter)
        run.rows.append(row)
    run.seconds = time.perf_counter() - t0
    return run


def grade_class(folder, *, jobs: int | None = None, **limits) -> tuple[list[NotebookRun], list[str]]:
    """Grade every submission in ``folder`` (``jobs`` notebooks at a time; default: the CPU count)."""
    if jobs is None:
        jobs = os.cpu_count() or 1
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise ValueError(f"jobs: expected a positive integer, got {jobs!r}")
    subs, skipped = find_submissions(folder)
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        runs = list(pool.map(lambda s: grade_submission(s, **limits), subs))
    return runs, skipped


def _summary(runs, skipped, seconds) -> str:
    lines = [f"graded {len(runs)} notebook(s) of {len({r.submission.student for r in runs})} student(s) "
             f"in {seconds:.1f} s", ""]
    per_student: dict = {}
    per_exercise: dict = {}
    for run in runs:
        for row in run.rows:
            got, top = per_student.get(row["student"], (0.0, 0.0))
            per_student[row["student"]] = (got + row["points"], top + row["max_points"])
            key = (row["chapter"], row["exercise"])
            per_exercise.setdefault(key, []).append(row)
    if runs:
        times = sorted(r.seconds for r in runs)
        slow = max(runs, key=lambda r: r.seconds)
        lines += [f"time per notebook: median {times[len(times) // 2]:.1f} s, slowest {slow.seconds:.1f} s "
                  f"({slow.submission.student}, {slow.submission.path.name})", ""]
    lines.append("points per student")
    for student, (got, top) in sorted(per_student.items()):
        lines.append(f"  {student:<24} {got:7.2f} / {top:g}")
    lines += ["", "per exercise: mean points, and how many pass / fail / todo / other"]
    for (ch, name), rows in sorted(per_exercise.items()):
        mean = sum(r["points"] for r in rows) / len(rows)
        count = {s: sum(r["status"] == s for r in rows) for s in ("pass", "fail", "todo")}
        other = len(rows) - sum(count.values())
        lines.append(f"  ch{ch:02d} {name:<28} {mean:5.2f} / {rows[0]['max_points']:<3g} "
                     f"pass {count['pass']}, fail {count['fail']}, todo {count['todo']}, other {other}")
    problems = [(r.submission, p) for r in runs for p in r.problems]
    if problems or skipped:
        lines += ["", "problems (graded anyway, with the points reached)"]
        lines += [f"  {s.student} ({s.path.name}): {p}" for s, p in problems]
        lines += [f"  skipped {s}" for s in skipped]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    """``course.py grade DIR --out grades.csv [--jobs N] [--cell-timeout S] [--notebook-timeout S]``."""
    parser = argparse.ArgumentParser(prog="course.py grade", description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", metavar="DIR", help="submitted notebooks: one file or one folder per student")
    parser.add_argument("--out", default="grades.csv", help="CSV to write (default grades.csv)")
    parser.add_argument("--jobs", type=int, default=None, help="notebooks graded at once (default: CPU count)")
    parser.add_argument("--cell-timeout", type=float, default=120, help="seconds per notebook cell")
    parser.add_argument("--notebook-timeout", type=float, default=600, help="seconds per notebook in all")
    parser.add_argument("--exercise-timeout", type=float, default=60,
                        help="seconds for a student's function over one exercise's cases")
    args = parser.parse_args(argv)
    t0 = time.perf_counter()
    try:
        runs, skipped = grade_class(args.folder, jobs=args.jobs, cell_timeout=args.cell_timeout,
                                    notebook_timeout=args.notebook_timeout,
                                    exercise_timeout=args.exercise_timeout)
    except ValueError as exc:
        parser.error(str(exc))
    seconds = time.perf_counter() - t0
    out = Path(args.out)
    rows = [row for run in runs for row in run.rows]
    with open(out, "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    details = out.with_name(out.stem + ".details.csv")
    with open(details, "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=DETAIL_COLUMNS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    text = _summary(runs, skipped, seconds)
    out.with_name(out.stem + ".summary.txt").write_text(text, encoding="utf-8")
    print(text, end="")
    print(f"wrote {out}, {details.name} and {out.stem}.summary.txt")
    return 0


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "_run_one":
        p, res, ch, ct, et = sys.argv[2:7]
        sys.exit(_run_one(p, res, int(ch), float(ct), float(et)))
    sys.exit(main())
