"""Run a case as a subprocess (serially or under mpirun) and return its summary.json: shared by
the benchmark scripts."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run_case(ranks: int, sets: list[str], case: str = "cases/dam_break_2d.yaml") -> dict:
    """``parsph CASE --set ...`` on ``ranks`` ranks (bound to cores) in a scratch folder."""
    with tempfile.TemporaryDirectory() as out:
        cmd = [sys.executable, "-m", "parsph", str(ROOT / case), "-q", "-o", out,
               *[a for s in sets for a in ("--set", s)]]
        env = dict(os.environ, NUMBA_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
                   OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        if ranks > 1:
            cmd = ["mpirun", "-n", str(ranks), "--bind-to", "core"] + cmd
        subprocess.run(cmd, check=True, cwd=ROOT, env=env)
        return json.loads((Path(out) / "summary.json").read_text())
