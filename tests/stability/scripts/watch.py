"""Run one stability case (serially or under mpirun) and print its verdict on rank 0.

    python tests/stability/scripts/watch.py NAME SIZE [KEY=VALUE ...]

The last line is the verdict; the exit code is 0 when stable, 1 otherwise.
"""
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))

import parsph  # noqa: E402
from parsph.stability import StabilityWatch  # noqa: E402
from tests.stability.cases import CASES  # noqa: E402


def verdict(name: str, size: str, extra=(), comm=None):
    path, sets, limits = CASES[name]
    case = parsph.load_case(ROOT / path, sets[size] + [f"name={name}", *extra])
    sim = parsph.Simulation(case, output=f"/tmp/parsph-stability-{name}", quiet=True, comm=comm)
    return StabilityWatch(sim, limits).run(), sim


if __name__ == "__main__":
    result, sim = verdict(sys.argv[1], sys.argv[2], sys.argv[3:])
    migrated = sim.comm.allreduce(sim.report.counters["migrated"])
    if sim.comm.rank == 0:
        print(f"slab edges {sim.slabs.edges.tolist()}, {migrated} particles migrated", flush=True)
        print(result.line(), flush=True)
    sys.exit(0 if result.stable else 1)
