"""Row blocks sent to the ranks that a key assigns them (for writing snapshots in id order).

`by_key_range` gives rank r the rows whose key lies in the r-th of equal key ranges over the
global [min, max], sorted by key; the concatenation of the ranks' blocks in rank order is then
the whole set sorted by key, whatever rank held a row before.  One all-to-all.
"""
from __future__ import annotations

import numpy as np


def by_key_range(fields: dict, key: str, comm) -> dict:
    """Every field of ``fields`` (same first dimension) moved and sorted by ``fields[key]``."""
    keys = fields[key]
    if comm.size > 1:
        lo = comm.allreduce(int(keys.min()) if len(keys) else np.iinfo(np.int64).max, op="min")
        hi = comm.allreduce(int(keys.max()) if len(keys) else np.iinfo(np.int64).min, op="max")
        width = max(hi - lo + 1, 1)
        dest = ((keys - lo) * comm.size) // width if len(keys) else keys
        outgoing = [{k: v[dest == r] for k, v in fields.items()} for r in range(comm.size)]
        blocks = comm.alltoall(outgoing)
        fields = {k: np.concatenate([b[k] for b in blocks]) for k in fields}
        keys = fields[key]
    order = np.argsort(keys, kind="stable")
    return {k: v[order] for k, v in fields.items()}
