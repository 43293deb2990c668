"""The communicator: mpi4py's COMM_WORLD under an MPI launcher, else a one-rank stand-in.

`get_comm()` imports mpi4py only when the process was started by an MPI launcher (Open MPI's
``OMPI_COMM_WORLD_SIZE``, or ``PMI_SIZE`` for MPICH-style launchers), so ``import parsph`` and
serial runs work without MPI installed.  Both classes offer the few collectives parsph uses,
with mpi4py's lower-case (pickling) semantics plus `alltoallv` for numpy rows.
"""
from __future__ import annotations

import os

import numpy as np


class SerialComm:
    """One rank: every collective returns its own input."""
    rank = 0
    size = 1
    mpi = None          # no mpi4py communicator (parallel HDF5 needs one)

    def allreduce(self, value, op="sum"):
        return value

    def allgather(self, value):
        return [value]

    def gather(self, value, root=0):
        return [value]

    def bcast(self, value, root=0):
        return value

    def alltoall(self, values):
        return list(values)

    def alltoallv(self, send: list[np.ndarray]) -> np.ndarray:
        return send[0]

    def barrier(self):
        pass

    def abort(self, code: int) -> None:
        raise SystemExit(code)


class MPIComm:
    """mpi4py's COMM_WORLD with reductions named by string ('sum', 'max', 'min')."""

    def __init__(self):
        from mpi4py import MPI
        self._mpi = MPI
        self.comm = MPI.COMM_WORLD
        self.mpi = self.comm            # what h5py's MPI-IO driver takes
        self.rank = self.comm.Get_rank()
        self.size = self.comm.Get_size()
        self._ops = {"sum": MPI.SUM, "max": MPI.MAX, "min": MPI.MIN}

    def allreduce(self, value, op="sum"):
        if isinstance(value, np.ndarray):
            out = np.empty_like(value)
            self.comm.Allreduce(np.ascontiguousarray(value), out, op=self._ops[op])
            return out
        return self.comm.allreduce(value, op=self._ops[op])

    def allgather(self, value):
        return self.comm.allgather(value)

    def gather(self, value, root=0):
        return self.comm.gather(value, root=root)

    def bcast(self, value, root=0):
        return self.comm.bcast(value, root=root)

    def alltoall(self, values):
        return self.comm.alltoall(values)

    def alltoallv(self, send: list[np.ndarray]) -> np.ndarray:
        """Exchange row blocks: ``send[r]`` (rows, ...) goes to rank r; returns the received rows
        stacked in rank order.  All blocks share dtype and trailing shape."""
        template = send[0]
        width = int(np.prod(template.shape[1:])) if template.ndim > 1 else 1
        counts = np.array([len(b) * width for b in send], dtype=np.int64)
        recv_counts = np.empty_like(counts)
        self.comm.Alltoall(counts, recv_counts)
        sendbuf = np.ascontiguousarray(np.concatenate([b.reshape(-1) for b in send]))
        recvbuf = np.empty(int(recv_counts.sum()), dtype=template.dtype)
        offsets = np.concatenate([[0], np.cumsum(counts)[:-1]])
        recv_offsets = np.concatenate([[0], np.cumsum(recv_counts)[:-1]])
        mpi_type = self._mpi._typedict[template.dtype.char]
        self.comm.Alltoallv([sendbuf, (counts, offsets), mpi_type],
                            [recvbuf, (recv_counts, recv_offsets), mpi_type])
        return recvbuf.reshape((-1,) + template.shape[1:])

    def barrier(self):
        self.comm.Barrier()

    def abort(self, code: int) -> None:
        """End every rank now (one rank failed; the others would wait in a collective)."""
        self.comm.Abort(code)


def launched_by_mpi() -> bool:
    return any(k in os.environ for k in ("OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"))


def get_comm():
    return MPIComm() if launched_by_mpi() else SerialComm()
