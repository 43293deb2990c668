"""Under mpirun: after each rebuild, every owned particle's neighbours found on its rank
(owned + ghost rows, within the kernel support) are exactly its neighbours among all particles
(the serial set).  Prints a verdict."""
import sys

import numpy as np
from scipy.spatial import cKDTree

import parsph
from parsph.simulation import Simulation

case = parsph.load_case(sys.argv[1], sys.argv[3:])
steps = int(sys.argv[2])
sim = Simulation(case, output="/tmp/parsph-halo", quiet=True)
comm = sim.comm
sim.compile()
support = sim.const.support
checked = 0
for k in range(steps):
    if k % 25 == 0:
        ps = sim.ps
        sim.halo.update(ps, ("x",))
        own = ps.owned()
        all_x = np.concatenate(comm.allgather(own.x))
        all_id = np.concatenate(comm.allgather(own.id))
        serial = cKDTree(all_x)
        local = cKDTree(ps.x)
        for i in range(own.n):
            mine = {int(ps.id[j]) for j in local.query_ball_point(own.x[i], support * (1 - 1e-12))}
            truth = {int(all_id[j]) for j in serial.query_ball_point(own.x[i], support * (1 - 1e-12))}
            assert mine == truth, f"rank {comm.rank}: particle {own.id[i]} misses {truth - mine}"
        checked += own.n
    sim.step()
checked = comm.allreduce(checked)
ghosts = comm.allreduce(sim.halo.n_ghost)
if comm.rank == 0:
    print(f"OK checked={checked} ghosts={ghosts}")
