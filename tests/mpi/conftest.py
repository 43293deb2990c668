"""Launching ``mpirun -n N`` from pytest, as a subprocess with a timeout (a rank that dies early
would otherwise leave the others waiting in a collective)."""
import os
import shutil
import subprocess
import sys

import pytest

from ..conftest import ROOT

SCRIPTS = ROOT / "tests" / "mpi" / "scripts"


def mpirun(n: int, args: list, timeout: float = 300) -> subprocess.CompletedProcess:
    if shutil.which("mpirun") is None:
        pytest.skip("mpirun not installed")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1", NUMBA_NUM_THREADS="1")
    cmd = ["mpirun", "-n", str(n), sys.executable, *[str(a) for a in args]]
    out = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=timeout)
    assert out.returncode == 0, f"{' '.join(cmd)} failed:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}"
    return out


def serial(args: list, timeout: float = 300) -> subprocess.CompletedProcess:
    out = subprocess.run([sys.executable, *[str(a) for a in args]], cwd=ROOT, capture_output=True,
                         text=True, timeout=timeout)
    assert out.returncode == 0, out.stderr[-3000:]
    return out
