"""Particle data as a structure of arrays (one numpy array per field).

Every field is a prefix-ordered array: rows ``[0, n)`` are the particles.  The set is
re-ordered by cell every neighbour rebuild (`permute`), so nothing may keep row indices
across steps; the stable identity of a particle is its integer ``id``.
"""
from __future__ import annotations

import numba as nb
import numpy as np

FLUID = 0
BOUNDARY = 1
KIND_NAMES = {FLUID: "fluid", BOUNDARY: "boundary"}


class ParticleSet:
    """Named particle fields, all with the same first dimension.

    Fields always present: ``x`` and ``v`` (n, dim), ``rho``, ``m``, ``p``, ``cs``, ``drhodt``
    (n,), ``a`` (n, dim), ``kind`` (int8) and ``id`` (int64).  Integrators add their history
    fields with `add` so that re-ordering (and, later, migration) carries them along.
    """

    def __init__(self, x, v, rho, m, kind, ids):
        n, dim = x.shape
        self.dim = dim
        self.fields: dict[str, np.ndarray] = {}
        self.add("x", np.ascontiguousarray(x, dtype=np.float64))
        self.add("v", np.ascontiguousarray(v, dtype=np.float64))
        self.add("rho", np.asarray(rho, dtype=np.float64).copy())
        self.add("m", np.asarray(m, dtype=np.float64).copy())
        self.add("kind", np.asarray(kind, dtype=np.int8).copy())
        self.add("id", np.asarray(ids, dtype=np.int64).copy())
        for name in ("p", "cs", "drhodt"):
            self.add(name, np.zeros(n))
        self.add("a", np.zeros((n, dim)))

    def add(self, name: str, array: np.ndarray) -> None:
        if self.fields and len(array) != self.n:
            raise ValueError(f"field {name!r} has {len(array)} rows, expected {self.n}")
        self.fields[name] = array
        setattr(self, name, array)

    @property
    def n(self) -> int:
        return len(self.fields["x"]) if self.fields else 0

    def count(self, kind: int) -> int:
        return int(np.count_nonzero(self.kind == kind))

    def permute(self, order: np.ndarray) -> None:
        """Re-order every field by ``order`` (new row k = old row order[k])."""
        for name, arr in self.fields.items():
            out = np.empty_like(arr)
            _take_rows(arr.reshape(len(arr), -1), order, out.reshape(len(arr), -1))
            self.add(name, out)

    def sorted_by_id(self, name: str) -> np.ndarray:
        """Field ``name`` ordered by particle id (the order of output files)."""
        return self.fields[name][np.argsort(self.id, kind="stable")]


@nb.njit(cache=True)
def _take_rows(src, order, dst):
    for k in range(order.shape[0]):
        for c in range(src.shape[1]):
            dst[k, c] = src[order[k], c]
