"""Geometry primitives: fluid boxes, open-top tanks and solid walls on one lattice of spacing dp.

The same functions serve 2D and 3D (the last axis is vertical).  Fluid particles sit at
``min + (k + 1/2) dp``, so a wall surface lies half a spacing from the first fluid row and
half a spacing from the first boundary row.
"""
from __future__ import annotations

import numpy as np

from .particles import BOUNDARY, FLUID


def lattice(lo, hi, dp: float, offset: float = 0.5) -> np.ndarray:
    """Points ``lo + (k + offset) dp`` inside the box [lo, hi] (counts rounded to whole cells)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    counts = np.rint((hi - lo) / dp).astype(int) + (1 if offset == 0.0 else 0)
    axes = [lo[d] + (np.arange(max(c, 0)) + offset) * dp for d, c in enumerate(counts)]
    grids = np.meshgrid(*axes, indexing="ij")
    return np.stack([g.ravel() for g in grids], axis=1)


def _outside_inner(points, lo, hi, depth, tol):
    """Mask of points at least ``depth`` outside the inner box: beyond a side wall or below the floor."""
    up = points.shape[1] - 1
    below_floor = points[:, up] <= lo[up] - depth + tol
    side = np.zeros(len(points), dtype=bool)
    for d in range(up):
        side |= (points[:, d] <= lo[d] - depth + tol) | (points[:, d] >= hi[d] + depth - tol)
    return below_floor | side


def tank(lo, hi, dp: float, layout: str = "lattice", layers: int = 3) -> np.ndarray:
    """Boundary particles of an open-top tank whose inner (wetted) box is [lo, hi].

    ``lattice``: ``layers`` rows on the dp lattice behind every wall and under the floor.
    ``staggered``: Dalrymple & Knio's (2001) double staggered layer (reference sec. 3.8): one row
    at dp/2 behind the wall surface and a second at dp, shifted by dp/2 along the wall, so a fluid
    particle sliding along the wall never sees a gap.
    """
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    up = len(lo) - 1
    tol = 1e-9 * dp
    if layout == "staggered":
        rows = [(1, 0.5, 0.5 * dp), (1, 0.0, dp)]       # (thickness in dp, lattice offset, depth)
    else:
        rows = [(layers, 0.5, 0.5 * dp)]
    parts = []
    for thickness, offset, depth in rows:
        pad = thickness * dp
        outer_lo = lo - pad
        outer_hi = hi + pad
        outer_hi[up] = hi[up]
        pts = lattice(outer_lo, outer_hi, dp, offset)
        parts.append(pts[_outside_inner(pts, lo, hi, depth, tol)])
    return np.concatenate(parts)


def build(geometry: list[dict], dp: float, layout: str, layers: int):
    """Positions and kinds of all particles of a case's ``geometry`` list."""
    positions, kinds = [], []
    for item in geometry:
        if item["type"] == "fluid_box":
            pts, kind = lattice(item["min"], item["max"], dp), FLUID
        elif item["type"] == "tank":
            pts, kind = tank(item["min"], item["max"], dp, layout, layers), BOUNDARY
        elif item["type"] == "wall":
            pts, kind = lattice(item["min"], item["max"], dp), BOUNDARY
        else:  # the schema admits no other type
            raise ValueError(f"unknown geometry type {item['type']!r}")
        positions.append(pts)
        kinds.append(np.full(len(pts), kind, dtype=np.int8))
    x = np.concatenate(positions)
    kind = np.concatenate(kinds)
    # A boundary block overlapping fluid (e.g. a wall inside a fluid box) removes that fluid.
    x, kind = _remove_fluid_inside_walls(x, kind, geometry, dp)
    return x, kind


def _remove_fluid_inside_walls(x, kind, geometry, dp):
    keep = np.ones(len(x), dtype=bool)
    for item in geometry:
        if item["type"] == "wall":
            lo, hi = np.asarray(item["min"]) - 0.5 * dp, np.asarray(item["max"]) + 0.5 * dp
            inside = np.all((x > lo) & (x < hi), axis=1)
            keep &= ~(inside & (kind == FLUID))
    return x[keep], kind[keep]
