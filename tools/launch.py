"""Run a case as a subprocess (serially or under mpirun) and return its summary.json: shared by
the benchmark scripts."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run_case(ranks: int, sets: list[str], case: str = "cases/dam_break_2d.yaml",
             out: str | Path | None = None) -> dict:
    """``parsph CASE --set ...`` on ``ranks`` ranks (bound to cores) in ``out`` (default: a
    scratch folder, removed afterwards); the summary gets the process's ``wall_seconds``.  A run
    that stops with a diagnosis (exit 3) returns its summary, whose ``error`` says why."""
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(out or scratch)
        cmd = [sys.executable, "-m", "parsph", str(ROOT / case), "-q", "-o", str(folder),
               *[a for s in sets for a in ("--set", s)]]
        env = dict(os.environ, NUMBA_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
                   OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        if ranks > 1:
            cmd = ["mpirun", "-n", str(ranks), "--bind-to", "core"] + cmd
        start = time.perf_counter()
        done = subprocess.run(cmd, cwd=ROOT, env=env)
        summary_file = folder / "summary.json"
        if done.returncode != 0 and not (done.returncode == 3 and summary_file.exists()):
            raise subprocess.CalledProcessError(done.returncode, cmd)
        summary = json.loads(summary_file.read_text())  # exit 3: the run stopped, with a diagnosis
        return dict(summary, wall_seconds=time.perf_counter() - start)
