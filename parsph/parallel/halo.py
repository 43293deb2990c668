"""Halo ghosts and migration over a slab decomposition (the only code that moves particles
between ranks).

`migrate` sends every owned particle whose position now lies in another rank's slab to that
rank, with its whole state (every field, integrator history included); a particle may cross
any number of slabs in one step.  `HaloPlan` is built after migration: each rank receives ghost
copies of the other ranks' particles within ``width`` (kernel support plus the sort skin) of its
slab, appended after its owned rows; `HaloPlan.update` refreshes the fields the passes read
before each evaluation, and `HaloPlan.reorder` follows the cell sort of both blocks.
"""
from __future__ import annotations

import numpy as np


def migrate(ps, slabs, comm) -> int:
    """Move owned particles to the ranks that own their positions; returns how many left."""
    if comm.size == 1:
        return 0
    assert ps.n == ps.n_local, "drop ghost rows before migrating"
    dest = slabs.owner(ps.x)
    leaving = dest != comm.rank
    outgoing = [ps.take(np.nonzero(dest == r)[0]) if r != comm.rank else {}
                for r in range(comm.size)]
    ps.keep(~leaving)
    for block in comm.alltoall(outgoing):
        if block:
            ps.append(block)
    ps.n_local = ps.n
    return int(leaving.sum())


class HaloPlan:
    """Which owned rows go to which rank as ghosts, and where received ghosts sit."""

    def __init__(self, ps, slabs, comm, width: float):
        self.comm = comm
        self.send_rows = [np.zeros(0, dtype=np.int64)] * comm.size
        self.ghost_order = np.zeros(0, dtype=np.int64)
        if comm.size == 1:
            return
        coord = ps.x[:ps.n_local, slabs.axis]
        for r in range(comm.size):
            if r == comm.rank:
                continue
            lo, hi = slabs.bounds(r)
            self.send_rows[r] = np.nonzero((coord >= lo - width) & (coord < hi + width))[0]
        received = comm.alltoall([ps.take(rows) for rows in self.send_rows])
        for block in received:
            if block and len(block["id"]):
                ps.append(block)
        self.ghost_order = np.arange(ps.n - ps.n_local)

    @property
    def n_ghost(self) -> int:
        return len(self.ghost_order)

    def reorder(self, order: np.ndarray, n_local: int) -> None:
        """Follow a permutation of the rows that kept owned rows first (new row k = old order[k])."""
        if self.comm.size == 1:
            return
        inverse = np.empty(n_local, dtype=np.int64)
        inverse[order[:n_local]] = np.arange(n_local)
        self.send_rows = [inverse[rows] for rows in self.send_rows]
        self.ghost_order = self.ghost_order[order[n_local:] - n_local]

    def update(self, ps, names) -> None:
        """Copy the owners' current values of fields ``names`` into the ghost rows."""
        if self.comm.size == 1:
            return
        n_local = ps.n_local
        for name in names:
            arr = ps.fields[name]
            received = self.comm.alltoallv([arr[rows] for rows in self.send_rows])
            arr[n_local:] = received[self.ghost_order]
