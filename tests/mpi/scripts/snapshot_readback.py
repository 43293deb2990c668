"""Under mpirun: step the coarse dam break (3 ranks: equal-height slabs, the top one empty),
write one snapshot through MPI-IO and one through the gather fallback, and check on every rank
that the files are equal and hold exactly its particles' state.  Prints a verdict."""
import sys
import tempfile
from pathlib import Path

import numpy as np

import parsph
from parsph.io.snapshots import FIELDS, read_snapshot
from parsph.simulation import Simulation

settings = ["particles.dp=0.005715", "time.end=1", "parallel.imbalance=1e9"]
sim = Simulation(parsph.load_case(sys.argv[1], settings), quiet=True)
if sim.comm.size == 3:
    sim = Simulation(parsph.load_case(sys.argv[1], settings + [
        "parallel.axis=1", "parallel.balance=false", "domain.min=[-0.02,-0.02]",
        "domain.max=[0.6,0.3]"]), quiet=True)
comm = sim.comm
sim.compile()
for _ in range(300):
    sim.step()
folder = Path(comm.bcast(tempfile.mkdtemp() if comm.rank == 0 else None))
sim.write_snapshot(folder / "mpio.h5")
sim.write_snapshot(folder / "gathered.h5", use_mpio=False)
mpio, attrs = read_snapshot(folder / "mpio.h5")
gathered, _ = read_snapshot(folder / "gathered.h5")
for name in FIELDS:
    assert np.array_equal(mpio[name], gathered[name]), name
own = sim.ps.owned()
rows = np.searchsorted(mpio["id"], own.id)
assert np.array_equal(mpio["id"][rows], own.id)
memory = dict(own.fields, p=sim.owned_pressure())
for out_name, field in FIELDS.items():
    assert np.array_equal(mpio[out_name][rows], memory[field]), out_name
assert attrs["step"] == 300 and attrs["ranks"] == comm.size
total = comm.allreduce(own.n)
assert total == len(mpio["id"]) and np.array_equal(mpio["id"], np.arange(total))
owned = comm.allgather(own.n)
if comm.rank == 0:
    print(f"OK owned={owned}")
