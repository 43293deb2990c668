"""Under mpirun -n 3: particles jump across several slabs in one step and land on the right
rank with their whole state; the id set is unchanged.  Prints a verdict."""
import numpy as np

from parsph.parallel.comm import get_comm
from parsph.parallel.decomp import Slabs
from parsph.parallel.halo import migrate
from parsph.particles import ParticleSet

comm = get_comm()
assert comm.size == 3
slabs = Slabs.uniform(0, 0.0, 3.0, 3)                 # [.., 1), [1, 2), [2, ..)
rng = np.random.default_rng(comm.rank)
n = 50
x = np.column_stack([rng.uniform(comm.rank, comm.rank + 1, n), rng.uniform(0, 1, n)])
ids = comm.rank * 1000 + np.arange(n)
ps = ParticleSet(x, np.zeros_like(x), np.full(n, 1000.0), np.ones(n), np.zeros(n), ids)
ps.add("history", ids.astype(float) * 2.0)             # an integrator field travels along
ps.x[:, 0] = np.where(np.arange(n) % 2 == 0, 2.5 - ps.x[:, 0] + comm.rank, ps.x[:, 0])
ps.x[:, 0] = np.where(np.arange(n) % 5 == 0, (comm.rank + 2) % 3 + 0.5, ps.x[:, 0])
moved = migrate(ps, slabs, comm)
assert np.all(slabs.owner(ps.x) == comm.rank), "a particle is on the wrong rank"
assert np.array_equal(ps.history, ps.id * 2.0), "state did not travel with the particle"
all_ids = np.sort(np.concatenate(comm.allgather(ps.id)))
assert np.array_equal(all_ids, np.sort(np.concatenate([r * 1000 + np.arange(n) for r in range(3)])))
far = comm.allreduce(int(np.sum(np.abs(ps.id // 1000 - comm.rank) == 2)))
total = comm.allreduce(moved)
if comm.rank == 0:
    assert far > 0, "no particle crossed two slabs"
    print(f"OK moved={total} crossed_two_slabs={far}")
