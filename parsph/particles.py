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
    """Named particle fields, all with the same first dimension; owned rows first, then ghosts.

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
        self.n_local = n        # rows [0, n_local) are owned; the rest are ghost copies

    def add(self, name: str, array: np.ndarray) -> None:
        if self.fields and len(array) != self.n:
            raise ValueError(f"field {name!r} has {len(array)} rows, expected {self.n}")
        self.fields[name] = array
        setattr(self, name, array)

    def _map_fields(self, fn) -> None:
        """Replace every field by fn(field), one at a time (at most one spare array alive)."""
        for name in list(self.fields):
            new = fn(self.fields[name], name)
            self.fields[name] = new
            setattr(self, name, new)

    @property
    def n(self) -> int:
        return len(self.fields["x"]) if self.fields else 0

    def count(self, kind: int) -> int:
        """Owned particles of one kind."""
        return int(np.count_nonzero(self.owned().kind == kind))

    def owned(self) -> "RowView":
        """The owned rows [0, n_local) as views: what integrators and diagnostics work on."""
        return RowView(self, self.n_local)

    def drop_ghosts(self) -> None:
        """Keep the owned rows [0, n_local) only."""
        if self.n_local < self.n:
            self._map_fields(lambda arr, _name: arr[:self.n_local].copy())

    def take(self, rows: np.ndarray) -> dict:
        """Copies of every field at ``rows`` (to send a particle's whole state elsewhere)."""
        return {name: arr[rows] for name, arr in self.fields.items()}

    def append(self, block: dict) -> None:
        """Add rows given as {field: array}; fields missing from ``block`` get zeros."""
        count = len(next(iter(block.values()))) if block else 0

        def extend(arr, name):
            extra = block.get(name)
            if extra is None:
                extra = np.zeros((count,) + arr.shape[1:], dtype=arr.dtype)
            return np.concatenate([arr, extra.astype(arr.dtype, copy=False)])
        self._map_fields(extend)

    def keep(self, mask: np.ndarray) -> None:
        """Keep only the rows where ``mask`` is true (no ghosts may be present)."""
        if not mask.all():
            self._map_fields(lambda arr, _name: arr[mask])
        self.n_local = self.n

    def permute(self, order: np.ndarray) -> None:
        """Re-order every field by ``order`` (new row k = old row order[k])."""
        def reorder(arr, _name):
            out = np.empty_like(arr)
            width = int(np.prod(arr.shape[1:]))
            _take_rows(arr.reshape(len(arr), width), order, out.reshape(len(arr), width))
            return out
        self._map_fields(reorder)

    def sorted_by_id(self, name: str) -> np.ndarray:
        """Owned rows of field ``name`` ordered by particle id (the order of output files)."""
        own = self.owned()
        return own.fields[name][np.argsort(own.id, kind="stable")]


class RowView:
    """Leading rows of a ParticleSet, as views of its arrays (valid until it is re-ordered)."""

    def __init__(self, ps: ParticleSet, n: int):
        self.dim = ps.dim
        self.n = n
        self.fields = {name: arr[:n] for name, arr in ps.fields.items()}
        for name, arr in self.fields.items():
            setattr(self, name, arr)

    def count(self, kind: int) -> int:
        return int(np.count_nonzero(self.kind == kind))


@nb.njit(cache=True)
def _take_rows(src, order, dst):
    for k in range(order.shape[0]):
        for c in range(src.shape[1]):
            dst[k, c] = src[order[k], c]
