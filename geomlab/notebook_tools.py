"""Keep committed notebooks clean: no outputs, execution counts or widget state.

Command line (``python3 course.py strip`` calls the first)::

    python -m geomlab.notebook_tools strip notebooks/     # clean every .ipynb in place
    python -m geomlab.notebook_tools check notebooks/     # list violations, exit 1 if any

Only the standard library is used (notebooks are JSON), so this module is
cheap to import and has no GUI dependency.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

__all__ = ["strip_notebook", "notebook_violations", "notebook_files", "MAX_BYTES", "main"]

#: Size limit of a committed notebook (bytes).
MAX_BYTES = 200_000
_VOLATILE_CELL_METADATA = ("execution", "collapsed", "scrolled", "ExecuteTime")


def notebook_files(paths) -> list[Path]:
    """The ``.ipynb`` files named by ``paths`` (files or directories, searched recursively,
    skipping ``.ipynb_checkpoints``), sorted."""
    if isinstance(paths, (str, Path)):
        paths = [paths]
    out = set()
    for p in map(Path, paths):
        if p.is_dir():
            out.update(f for f in p.rglob("*.ipynb") if ".ipynb_checkpoints" not in f.parts)
        elif p.suffix == ".ipynb" and p.is_file():
            out.add(p)
        else:
            raise ValueError(f"paths: {str(p)!r} is neither a directory nor an existing .ipynb file")
    return sorted(out)


def strip_notebook(nb: dict) -> dict:
    """Return a copy of notebook ``nb`` (nbformat v4 JSON) without outputs, counts, widget state.

    Examples
    --------
    >>> nb = {"nbformat": 4, "nbformat_minor": 5, "metadata": {"widgets": {}},
    ...       "cells": [{"cell_type": "code", "source": "1", "metadata": {}, "id": "a",
    ...                  "execution_count": 3, "outputs": [{"output_type": "stream"}]}]}
    >>> s = strip_notebook(nb)
    >>> s["cells"][0]["outputs"], s["cells"][0]["execution_count"], "widgets" in s["metadata"]
    ([], None, False)
    """
    nb = json.loads(json.dumps(nb))
    nb.get("metadata", {}).pop("widgets", None)
    for cell in nb.get("cells", []):
        md = cell.setdefault("metadata", {})
        for key in _VOLATILE_CELL_METADATA:
            md.pop(key, None)
        md.pop("widgets", None)
        if cell.get("cell_type") == "code":
            cell["outputs"] = []
            cell["execution_count"] = None
        else:
            cell.pop("outputs", None)
            cell.pop("execution_count", None)
    return nb


def notebook_violations(path) -> list[str]:
    """Hygiene problems of one notebook file (empty list if clean).

    Checks: valid JSON nbformat v4 (validated by ``nbformat`` if installed),
    no outputs, no execution counts, no widget state, size < :data:`MAX_BYTES`.
    """
    path = Path(path)
    probs = []
    size = path.stat().st_size
    if size >= MAX_BYTES:
        probs.append(f"{path}: {size} bytes; expected < {MAX_BYTES}")
    try:
        nb = json.loads(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        return probs + [f"{path}: not valid JSON ({exc})"]
    if nb.get("nbformat") != 4:
        probs.append(f"{path}: nbformat {nb.get('nbformat')!r}; expected 4")
    try:
        import nbformat
        nbformat.validate(nbformat.from_dict(nb))
    except ImportError:
        pass
    except Exception as exc:   # nbformat.ValidationError and friends
        probs.append(f"{path}: invalid nbformat v4: {str(exc).splitlines()[0]}")
    if "widgets" in nb.get("metadata", {}):
        probs.append(f"{path}: notebook metadata holds widget state (metadata.widgets)")
    for i, cell in enumerate(nb.get("cells", [])):
        if cell.get("outputs"):
            probs.append(f"{path}: cell {i} has {len(cell['outputs'])} output(s)")
        if cell.get("execution_count") is not None:
            probs.append(f"{path}: cell {i} has execution_count {cell['execution_count']}")
        if "widgets" in cell.get("metadata", {}):
            probs.append(f"{path}: cell {i} metadata holds widget state")
    return probs


def _write(path: Path, nb: dict) -> None:
    path.write_text(json.dumps(nb, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    usage = "usage: python -m geomlab.notebook_tools {strip|check} PATH [PATH ...]"
    if not argv or argv[0] not in ("strip", "check"):
        print(usage, file=sys.stderr)
        return 2
    cmd, paths = argv[0], argv[1:] or ["notebooks"]
    try:
        files = notebook_files(paths)
    except ValueError as exc:
        print(exc, file=sys.stderr)
        return 2
    if cmd == "strip":
        for f in files:
            nb = json.loads(f.read_text(encoding="utf-8"))
            clean = strip_notebook(nb)
            if clean != nb:
                _write(f, clean)
                print(f"stripped {f}")
        return 0
    probs = [p for f in files for p in notebook_violations(f)]
    for p in probs:
        print(p)
    print(f"{len(files)} notebook(s) checked, {len(probs)} problem(s)")
    return 1 if probs else 0


if __name__ == "__main__":
    sys.exit(main())
