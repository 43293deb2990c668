"""HDF5 snapshots: one file per output time, ``snap_NNNNN.h5``, rows ordered by particle id.

Layout (documented in the README):
    /particles/position (n, dim)  /particles/velocity (n, dim)  /particles/density (n,)
    /particles/pressure (n,)      /particles/mass (n,)          /particles/id (n,)
    /particles/kind (n,) int8 (0 fluid, 1 boundary)
    attributes on /: time, step, dp, h, dimension, case (the case file's text), parsph_version
A file is written under a temporary name and renamed when complete, so a snapshot that exists
is whole.
"""
from __future__ import annotations

import os
from pathlib import Path

import h5py
import numpy as np

FIELDS = {"position": "x", "velocity": "v", "density": "rho", "pressure": "p", "mass": "m",
          "id": "id", "kind": "kind"}


def snapshot_path(folder: Path, index: int) -> Path:
    return Path(folder) / f"snap_{index:05d}.h5"


def write_snapshot(path: Path, fields: dict, attrs: dict) -> None:
    """Write particle ``fields`` (parsph names, e.g. 'x', 'rho') ordered by id, then rename."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    order = np.argsort(fields["id"], kind="stable")
    with h5py.File(tmp, "w") as f:
        grp = f.create_group("particles")
        for out_name, field in FIELDS.items():
            grp.create_dataset(out_name, data=fields[field][order])
        for key, value in attrs.items():
            f.attrs[key] = value
    os.replace(tmp, path)


def read_snapshot(path: Path) -> tuple[dict, dict]:
    """(fields by output name, attributes) of one snapshot."""
    with h5py.File(path, "r") as f:
        data = {name: f["particles"][name][...] for name in f["particles"]}
        attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
    return data, attrs
