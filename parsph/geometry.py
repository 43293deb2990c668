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


def _axis_points(lo, hi, dp, offset):
    """Coordinates lo + (k + offset) dp within [lo, hi] (whole cells)."""
    n = int(np.rint((hi - lo) / dp))
    return lo + (np.arange(n + (1 if offset == 0.0 else 0)) + offset) * dp


def _face_rows(lo, hi, dp, normal, side):
    """The two staggered rows behind one face of the inner box (normal axis, side -1 or +1)."""
    dim, up = len(lo), len(lo) - 1
    rows = []
    for depth, offset in ((0.5, 0.5), (1.5, 0.0)):
        axes = []
        for d in range(dim):
            if d == normal:
                axes.append(np.array([lo[d] - depth * dp if side < 0 else hi[d] + depth * dp]))
            elif d == up:                          # side walls: from the floor surface up
                pts = _axis_points(lo[d], hi[d], dp, offset)
                axes.append(pts[pts > lo[d] + 1e-9 * dp])
            else:                                  # floor and earlier walls cover the corners
                pad = 2 * dp if (normal == up or d > normal) else 0.0
                axes.append(_axis_points(lo[d] - pad, hi[d] + pad, dp, offset))
        grids = np.meshgrid(*axes, indexing="ij")
        rows.append(np.stack([g.ravel() for g in grids], axis=1))
    return np.concatenate(rows)


def _unique_points(points, dp):
    """Drop points that coincide (within dp/4) with an earlier one (faces meet at corners)."""
    keys = np.rint(points / (0.25 * dp)).astype(np.int64)
    _, first = np.unique(keys, axis=0, return_index=True)
    return points[np.sort(first)]


def tank(lo, hi, dp: float, layout: str = "lattice", layers: int = 3) -> np.ndarray:
    """Boundary particles of an open-top tank whose inner (wetted) box is [lo, hi].

    ``lattice``: ``layers`` rows on the dp lattice behind every wall and under the floor.
    ``staggered``: Dalrymple & Knio's (2001) double staggered layer (reference sec. 3.8): a row
    dp/2 behind the wall surface and a second dp further out, shifted by dp/2 along the wall,
    so a fluid particle sliding along the wall always has a wall particle close below it.
    Both layouts have the fluid's number density (one particle per dp^dim).
    """
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    hi = lo + np.rint((hi - lo) / dp) * dp      # whole cells, as `lattice` rounds fluid boxes
    up = len(lo) - 1
    if layout == "staggered":
        faces = [(up, -1)] + [(d, side) for d in range(up) for side in (-1, 1)]
        return _unique_points(np.concatenate([_face_rows(lo, hi, dp, n, s) for n, s in faces]), dp)
    return np.concatenate([lattice(a, b, dp) for a, b in _wall_slabs(lo, hi, layers * dp)])


def _wall_slabs(lo, hi, pad):
    """Boxes of the lattice layout: the floor under everything, then walls normal to each
    horizontal axis in turn (earlier walls span the corners), so no full-box lattice is made."""
    up = len(lo) - 1
    outer_lo, outer_hi = lo - pad, hi + pad
    outer_hi[up] = hi[up]
    floor_hi = outer_hi.copy()
    floor_hi[up] = lo[up]
    slabs = [(outer_lo.copy(), floor_hi)]
    for d in range(up):
        for side in (-1, 1):
            a, b = outer_lo.copy(), outer_hi.copy()
            a[up] = lo[up]
            for e in range(d):                   # axes already walled: stay inside them
                a[e], b[e] = lo[e], hi[e]
            if side < 0:
                b[d] = lo[d]
            else:
                a[d] = hi[d]
            slabs.append((a, b))
    return slabs


# Monaghan-Kos walls (`parsph.physics.repulsive_wall`): one row on each wall surface, a particle
# every dp/2 along it, as Monaghan & Kajtar (2009) advise (boundary spacing at most half the
# fluid's); the row is a partition of unity of eq. 126's P, so any spacing gives a force uniform
# along a straight wall, and the finer one makes the row's ends (corners, wall tops) sharper.
SURFACE_SPACING = 0.5


def _face_row(lo, hi, spacing, axis, coordinate, sign):
    """Points every ``spacing`` from ``lo`` to ``hi`` (edges included) on the plane
    x[axis] = coordinate, each with the normal sign * e_axis."""
    axes = [np.array([coordinate]) if d == axis else
            lo[d] + np.arange(int(np.rint((hi[d] - lo[d]) / spacing)) + 1) * spacing
            for d in range(len(lo))]
    grids = np.meshgrid(*axes, indexing="ij")
    points = np.stack([g.ravel() for g in grids], axis=1)
    normals = np.zeros_like(points)
    normals[:, axis] = sign
    return points, normals


def _rows(faces, lo, hi, spacing):
    """The rows of ``faces`` ((axis, side) pairs, normal sign * e_axis on the side's face)."""
    rows = [_face_row(lo, hi, spacing, axis, (lo if side < 0 else hi)[axis], sign)
            for axis, side, sign in faces]
    return np.concatenate([r[0] for r in rows]), np.concatenate([r[1] for r in rows])


def surface_tank(lo, hi, dp: float):
    """Monaghan-Kos rows of an open-top tank: floor and side walls, normals into the tank.
    Each face has its own full row, so a corner holds one particle of each face."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    hi = lo + np.rint((hi - lo) / dp) * dp      # whole cells, as `tank`
    up = len(lo) - 1
    faces = [(up, -1, 1.0)] + [(d, side, -float(side)) for d in range(up) for side in (-1, 1)]
    return _rows(faces, lo, hi, SURFACE_SPACING * dp)


def surface_block(lo, hi, dp: float):
    """Monaghan-Kos rows on every face of a solid block, normals out of it (its extent rounded
    to whole dp/2, as `lattice` rounds a block to whole dp)."""
    spacing = SURFACE_SPACING * dp
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    hi = lo + np.rint((hi - lo) / spacing) * spacing
    faces = [(d, side, float(side)) for d in range(len(lo)) for side in (-1, 1)]
    return _rows(faces, lo, hi, spacing)


def _slope_frame(item):
    """(origin, t, n, length, width) of a ``slope`` item: the bed runs from ``start`` along the
    unit vector t for ``length``, n is its unit normal into the fluid (upwards), and in 3D it
    spans ``width`` along y from the origin (start and end give x, z of the line and the y
    range); width 0 in 2D."""
    from .config import CaseError
    start, end = np.asarray(item["start"], float), np.asarray(item["end"], float)
    dim = len(start)
    rise = end - start
    width = abs(rise[1]) if dim == 3 else 0.0
    if rise[0] == 0.0 or (dim == 3 and width == 0.0):
        where = "x" if rise[0] == 0.0 else "y (the slope's width)"
        raise CaseError(f"geometry[type=slope].end = {item['end']}: must differ from start = "
                        f"{item['start']} in {where}; a vertical bed is a wall block")
    if dim == 3:
        start = np.array([start[0], min(start[1], end[1]), start[2]])
        rise[1] = 0.0
    length = float(np.linalg.norm(rise))
    t = rise / length
    n = np.zeros(dim)
    n[0], n[-1] = -t[-1] * np.sign(t[0]), abs(t[0])
    return start, t, n, length, width


def _slope_rows(item, dp, layout, layers):
    """The rows of a slope's particles as (depth below the bed, offsets along it, offsets
    across it): `layers` rows dp apart from dp/2 deep (lattice, mdbc), Dalrymple & Knio's two
    staggered rows (sec. 3.8), or one row on the bed every dp/2, ends included (Monaghan-Kos)."""
    _, _, _, length, width = _slope_frame(item)
    dim = len(item["start"])
    if layout == "monaghan_kos":
        spacing = SURFACE_SPACING * dp
        rows = [(0.0, spacing, 0.0)]
    else:
        rows = [(0.5 + r, dp, 0.5) for r in range(layers)] if layout != "staggered" else \
            [(0.5, dp, 0.5), (1.5, dp, 0.0)]
    return [(depth * dp, _axis_points(0.0, length, step, offset),
             _axis_points(0.0, width, step, offset) if dim == 3 else np.zeros(1))
            for depth, step, offset in rows]


def slope(item, dp: float, layout: str = "lattice", layers: int = 3):
    """Boundary particles of a sloping bed (a beach, a ramp) from ``start`` to ``end``: rows
    parallel to the bed on their own spacing dp along and normal to it, not on the fluid's
    lattice (see `_slope_rows`); ``(points, normals)``, the normals (into the fluid) only for
    the Monaghan-Kos layout, else None."""
    origin, t, n, _, _ = _slope_frame(item)
    across = np.eye(len(t))[1]
    points = [origin + a[:, None, None] * t + b[None, :, None] * across - depth * n
              for depth, a, b in _slope_rows(item, dp, layout, layers)]
    points = np.concatenate([p.reshape(-1, len(t)) for p in points])
    return points, np.tile(n, (len(points), 1)) if layout == "monaghan_kos" else None


def slope_size(item, dp: float, layout: str, layers: int):
    """(lo, hi, count) of a slope's particles without making them (`parsph.plausibility`)."""
    origin, t, n, length, width = _slope_frame(item)
    rows = _slope_rows(item, dp, layout, layers)
    deepest = max(depth for depth, _, _ in rows)
    across = np.eye(len(t))[1]
    corners = np.array([origin + a * t + b * across - d * n for a in (0.0, length)
                        for b in (0.0, width) for d in (0.0, deepest)])
    return corners.min(axis=0), corners.max(axis=0), sum(len(a) * len(b) for _, a, b in rows)


def build(geometry: list[dict], dp: float, layout: str, layers: int):
    """Positions, kinds and wall normals of all particles of a case's ``geometry`` list (the
    normals are those of the ``monaghan_kos`` layout's walls, zero for every other particle)."""
    return build_labelled(geometry, dp, layout, layers)[:3]


def build_labelled(geometry: list[dict], dp: float, layout: str, layers: int):
    """`build`, plus each particle's item: the index in ``geometry`` of the item that made it
    (how bodies, e.g. a paddle, find their particles)."""
    positions, kinds, normals, items = [], [], [], []
    for index, item in enumerate(geometry):
        lo, hi = item.get("min"), item.get("max")
        normal = None
        if item["type"] == "fluid_box":
            pts, kind = lattice(lo, hi, dp), FLUID
        elif item["type"] == "slope":
            (pts, normal), kind = slope(item, dp, layout, layers), BOUNDARY
        elif layout == "monaghan_kos" and item["type"] in ("tank", "wall"):
            surface = surface_tank if item["type"] == "tank" else surface_block
            (pts, normal), kind = surface(lo, hi, dp), BOUNDARY
        elif item["type"] == "tank":
            pts, kind = tank(lo, hi, dp, layout, layers), BOUNDARY
        elif item["type"] == "wall":
            pts, kind = lattice(lo, hi, dp), BOUNDARY
        else:  # the schema admits no other type
            raise ValueError(f"unknown geometry type {item['type']!r}")
        positions.append(pts)
        kinds.append(np.full(len(pts), kind, dtype=np.int8))
        normals.append(np.zeros_like(pts) if normal is None else normal)
        items.append(np.full(len(pts), index, dtype=np.int64))
    x = np.concatenate(positions)
    kind = np.concatenate(kinds)
    normal = np.concatenate(normals)
    item_of = np.concatenate(items)
    # A boundary block overlapping fluid (e.g. a wall inside a fluid box) removes that fluid.
    keep = _outside_walls(x, kind, geometry, dp, layout)
    return x[keep], kind[keep], normal[keep], item_of[keep]


def _outside_walls(x, kind, geometry, dp, layout="lattice"):
    """False for the fluid particles inside a ``wall`` block grown by dp/2, or less than dp/2
    (normal to the bed) from a ``slope``'s first row, within its horizontal extent: those
    below the bed where that row is dp/2 under it (the water is then the volume above the bed,
    as on a flat floor: its mean gap to that row dp; a dp/2 margin left a void that sank at
    12% of sqrt(gH) over a 1:10 slope), those below dp/2 above it for Monaghan-Kos' row."""
    keep = np.ones(len(x), dtype=bool)
    tol = 1e-9 * dp     # a fluid row exactly dp from the wall's first row stays
    for item in geometry:
        if item["type"] == "wall":
            lo = np.asarray(item["min"]) - 0.5 * dp + tol
            hi = np.asarray(item["max"]) + 0.5 * dp - tol
            inside = np.all((x > lo) & (x < hi), axis=1)
            keep &= ~(inside & (kind == FLUID))
        elif item["type"] == "slope":       # however deep under the bed
            origin, t, n, length, width = _slope_frame(item)
            least = 0.5 * dp if layout == "monaghan_kos" else 0.0
            along, run = x[:, 0] - origin[0], t[0] * length
            inside = (along > min(0.0, run) - tol) & (along < max(0.0, run) + tol)
            if x.shape[1] == 3:
                inside &= (x[:, 1] > origin[1] - tol) & (x[:, 1] < origin[1] + width + tol)
            keep &= ~(inside & ((x - origin) @ n < least - tol) & (kind == FLUID))
    return keep
