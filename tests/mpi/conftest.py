"""Launching ``mpirun -n N`` from pytest, as a subprocess with a timeout (a rank that dies early
would otherwise leave the others waiting in a collective)."""
import os
import shutil
import subprocess
import sys

import pytest

from ..conftest import ROOT

SCRIPTS = ROOT / "tests" / "mpi" / "scripts"


def mpi_env() -> dict:
    """Environment for mpirun: as root, more ranks than cores, one numba thread per rank."""
    if shutil.which("mpirun") is None:
        pytest.skip("mpirun not installed")
    return dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                OMPI_MCA_rmaps_base_oversubscribe="1", NUMBA_NUM_THREADS="1")


def mpirun(n: int, args: list, timeout: float = 300) -> subprocess.CompletedProcess:
    cmd = ["mpirun", "-n", str(n), sys.executable, *[str(a) for a in args]]
    out = subprocess.run(cmd, cwd=ROOT, env=mpi_env(), capture_output=True, text=True,
                         timeout=timeout)
    assert out.returncode == 0, f"{' '.join(cmd)} failed:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}"
    return out


def serial(args: list, timeout: float = 300) -> subprocess.CompletedProcess:
    out = subprocess.run([sys.executable, *[str(a) for a in args]], cwd=ROOT, capture_output=True,
                         text=True, timeout=timeout)
    assert out.returncode == 0, out.stderr[-3000:]
    return out
