"""Execution time of every chapter notebook (the course's < 30 s budget).

    python benchmarks/notebooks.py [notebooks/05-curves.ipynb ...]

Runs each notebook in a fresh kernel with nbclient (as nbval does, without
pytest) and prints a table: wall time, kernel start-up excluded, and the
slowest cell.  Nothing is written back to the notebooks.
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]


def run(path: Path):
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}})
    cell_times = []
    with client.setup_kernel():
        t0 = time.perf_counter()
        for i, cell in enumerate(nb.cells):
            if cell.cell_type != "code":
                continue
            t = time.perf_counter()
            client.execute_cell(cell, i)
            cell_times.append((time.perf_counter() - t, i))
        total = time.perf_counter() - t0
    return total, max(cell_times) if cell_times else (0.0, -1)


def main(argv):
    paths = [Path(p) for p in argv] or sorted((ROOT / "notebooks").glob("*.ipynb"))
    print(f"{'notebook':40s} {'seconds':>8s}   slowest cell")
    grand = 0.0
    for p in paths:
        total, (slow, idx) = run(p)
        grand += total
        flag = "" if total < 30 else "   OVER 30 s"
        print(f"{p.name:40s} {total:8.1f}   cell {idx} ({slow:.1f} s){flag}")
    print(f"{'total':40s} {grand:8.1f}")


if __name__ == "__main__":
    main(sys.argv[1:])
