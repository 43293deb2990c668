"""Under mpirun: step a case and check, after every step, that the global id set and the total
mass are exactly those of the start, and that no particle is owned twice.  Prints a verdict."""
import sys

import numpy as np

import parsph
from parsph.simulation import Simulation

case = parsph.load_case(sys.argv[1], sys.argv[3:])
steps = int(sys.argv[2])
sim = Simulation(case, output="/tmp/parsph-conservation", quiet=True)
comm = sim.comm


def state():
    own = sim.ps.owned()
    ids = np.sort(np.concatenate(comm.allgather(own.id)))
    masses = np.concatenate(comm.allgather(own.m))[np.argsort(np.concatenate(comm.allgather(own.id)))]
    return ids, masses


ids0, m0 = state()
sim.compile()
counts = set()
for k in range(steps):
    sim.step()
    ids, m = state()
    assert len(ids) == len(ids0) and np.array_equal(ids, ids0), f"id set changed at step {k + 1}"
    assert np.array_equal(m, m0), f"masses changed at step {k + 1}"
    assert m.sum() == m0.sum()
    counts.add(tuple(comm.allgather(sim.ps.n_local)))
migrated = comm.allreduce(sim.report.counters["migrated"])
if comm.rank == 0:
    print(f"OK steps={steps} migrated={migrated} rank_counts={sorted(counts)[:3]}")
