"""One HDF5 file written by all ranks at once, visible only when complete.

`write_rows` is the single place where parsph writes particle rows to HDF5.  Every rank passes
its own rows of each dataset; rank r's rows land after rank r-1's (offsets from an exclusive
scan of the counts).  With h5py built against parallel HDF5 the ranks write their hyperslabs
of shared datasets through the MPI-IO driver; without it, under several ranks, the rows are
gathered to rank 0 and written there (with a warning, once).  A rank with no rows takes part
in every collective call (file open, dataset and attribute creation, close) and writes nothing.

Crash safety: the file is written as ``NAME.tmp``; after every rank has closed it, rank 0
flushes it to disk and renames it to ``NAME``.  A rename is atomic, so a file that exists
under its final name is whole, and a run killed at any moment (``kill -9`` of any rank) leaves
at most a stale ``.tmp`` behind.
"""
from __future__ import annotations

import os
import warnings
from pathlib import Path

import h5py
import numpy as np

_warned = []


def parallel_hdf5() -> bool:
    """True when this h5py can open files with the MPI-IO driver."""
    return bool(h5py.get_config().mpi)


def _gather_warning():
    if not _warned:
        _warned.append(True)
        warnings.warn("h5py has no MPI support (it was not built against parallel HDF5): "
                      "gathering all particles to rank 0 for output", RuntimeWarning, stacklevel=3)


def write_rows(path: Path, comm, group: str, datasets: dict, attrs: dict,
               use_mpio: bool | None = None) -> None:
    """Write ``datasets`` ({name: this rank's rows}) into ``/group`` of ``path``, then rename.

    ``attrs`` (the same on every rank) go on the root group.  ``use_mpio=False`` forces the
    gather-to-rank-0 path (what runs where h5py lacks MPI support).
    """
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    mpio = comm.size > 1 and (parallel_hdf5() if use_mpio is None else use_mpio)
    if comm.size > 1 and not mpio:
        if use_mpio is None:
            _gather_warning()
        parts = comm.gather(datasets)
        if comm.rank == 0:
            _write_serial(tmp, group, {k: np.concatenate([p[k] for p in parts]) for k in datasets},
                          attrs)
    elif mpio:
        counts = comm.allgather(len(next(iter(datasets.values()))))
        start, total = sum(counts[:comm.rank]), sum(counts)
        with h5py.File(tmp, "w", driver="mpio", comm=comm.mpi) as f:
            grp = f.create_group(group)
            for name, rows in datasets.items():
                dset = grp.create_dataset(name, (total,) + rows.shape[1:], dtype=rows.dtype)
                if len(rows):
                    dset[start:start + len(rows)] = rows
            _set_attrs(f, attrs)
    else:
        _write_serial(tmp, group, datasets, attrs)
    comm.barrier()                   # every rank has closed the file: it is complete
    if comm.rank == 0:
        _publish(tmp, path)
    comm.barrier()                   # on return the file exists, for every rank


def _write_serial(tmp: Path, group: str, datasets: dict, attrs: dict) -> None:
    with h5py.File(tmp, "w") as f:
        grp = f.create_group(group)
        for name, rows in datasets.items():
            grp.create_dataset(name, data=rows)
        _set_attrs(f, attrs)


def _set_attrs(f, attrs: dict) -> None:
    for key, value in attrs.items():
        f.attrs[key] = value


def _publish(tmp: Path, path: Path) -> None:
    """Flush ``tmp`` to disk and give it its final name (atomic on POSIX file systems)."""
    fd = os.open(tmp, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
    os.replace(tmp, path)

