"""Gauges: quantities measured from the particles during a run (no I/O; `parsph.io` writes them).

``front``: coordinate of the foremost fluid particle along an axis (dam-break surge front).
``water_level``: free-surface elevation at a horizontal position: the highest point of the
vertical line where the kernel-weighted fluid volume fraction sum_j (m_j/rho_j) W reaches 1/2
(the convention of DualSPHysics' GaugeSWL).  ``pressure``: p at a point interpolated from the
fluid particles by the gauge's ``method`` (`parsph.interpolate.particles`: SPH with Shepard
normalisation, eqs. 41 and 57, by default; linear MLS; Wendland RBF).

A pressure gauge whose point lies on or in a wall (`on_walls`) measures the pressure the fluid
exerts on the wall there, whatever the boundary kind and the method: the point is moved to
the nearest wetted surface s (so a point given on the surface and one half a dp inside the
wall are the same gauge), the first-order corrected SPH sum
(`parsph.interpolate.corrected`, the interpolation of mDBC) gives p and grad p at
q = s + (dp/2) n, a point of the first fluid row, and the gauge reads p(q) + (s - q) . grad p.
Sums at the wall itself are too one-sided (a moment matrix 6 times nearer singular), and
Shepard's or MLS's value there depends on how far from the wall the point is by up to 70%
during a dam-break run-up; the boundary particles are not used, as DBC's carry no pressure
of the fluid's.

``runup``: the highest elevation reached by the water on a ``slope`` item: of the fluid
particles at most ``band`` above the bed (1.5 dp by default, so a splash does not count), within
the slope's extent, the highest (as ``front``, each rank sends its highest).

``force``: the force and moment the fluid exerts on a named body of boundary particles (the
sum over its particles of m_b a_b, a_b being the pass's pair sum on b: the pressure and
viscous terms of eqs. 79/84 from every fluid neighbour, so exactly the momentum the fluid loses
to the body), about a centre; DualSPHysics' MeasureTool "force" output.  Each rank sums its own
particles of the body (`body_load`), rank 0 adds the ranks' sums.

A gauge is evaluated in two halves, so that one rank can do it for all (the design: gauges on
rank 0).  `nearby` picks, on each rank, the fluid particles that can reach the gauge (within
the kernel support of its point or line; for a front, each rank's foremost particle); the run
sends those to rank 0, which sorts them by id and calls `evaluate`.  Sorted by id, the
particles are summed in the same order on any number of ranks.
"""
from __future__ import annotations

import math

import numpy as np

from .interpolate.corrected import corrected_at
from .interpolate.particles import sample
from .particles import FLUID
from .wall_surface import wall_point

SENT_FIELDS = ("id", "x", "m", "rho", "p")      # what a rank sends rank 0 of each particle


def on_walls(gauges: list, geometry: list, dp: float, layers: int, moving: set) -> list:
    """The case's gauges, each pressure gauge on or in a wall given its surface point
    ``surface``, normal ``normal``, evaluation point ``at`` (dp/2 into the fluid) and the
    index of its geometry item ``wall_item``;
    ``moving``: indices of geometry items that move (a gauge cannot follow them yet)."""
    from .config import CaseError
    placed = []
    for k, gauge in enumerate(gauges):
        found = wall_point(geometry, gauge["position"], dp, layers) \
            if gauge["type"] == "pressure" else None
        if found is not None and found[2] in moving:
            raise CaseError(f"gauges[{k}].position = {list(gauge['position'])}: on the moving "
                            f"body {geometry[found[2]].get('body')!r}; a gauge cannot follow a "
                            f"body yet: place it in the fluid")
        if found is not None:
            gauge = dict(gauge, surface=found[0], normal=found[1], wall_item=found[2],
                         at=found[0] + 0.5 * dp * found[1])
        placed.append(gauge)
    return placed


def on_slopes(gauges: list, geometry: list, dp: float) -> list:
    """The case's gauges, each runup gauge given its slope's frame and its band."""
    from .geometry import _slope_frame
    placed = []
    for gauge in gauges:
        if gauge["type"] == "runup":
            origin, tangent, normal, length, _ = _slope_frame(geometry[gauge["slope"]])
            gauge = dict(gauge, origin=origin, tangent=tangent, normal=normal, length=length,
                         band=gauge.get("band") or 1.5 * dp)
        placed.append(gauge)
    return placed


def gauge_columns(gauges: list, dim: int) -> dict:
    """{name: CSV column names} of the gauges with several values (force gauges)."""
    names = ["fx", "fz", "moment"] if dim == 2 else ["fx", "fy", "fz", "mx", "my", "mz"]
    return {g["name"]: names for g in gauges if g["type"] == "force"}


def force_bodies(gauges: list) -> list:
    """The names of the bodies force gauges load, in label order."""
    return sorted({g["body"] for g in gauges if g["type"] == "force"})


def with_centres(gauges: list, x: np.ndarray, labels: np.ndarray) -> list:
    """Force gauges given their body's ``label`` and their ``centre`` (default: the body's
    particles' centroid at t = 0; call with every particle)."""
    names = force_bodies(gauges)
    placed = []
    for gauge in gauges:
        if gauge["type"] == "force":
            label = names.index(gauge["body"])
            centre = gauge.get("centre")
            centre = np.asarray(centre, float) if centre is not None else \
                x[labels == label].mean(axis=0)
            gauge = dict(gauge, label=label, centre=centre)
        placed.append(gauge)
    return placed


def body_load(gauge: dict, own) -> np.ndarray:
    """This rank's part of a force gauge: [F (3), M (3)] summed over its rows of the body."""
    rows = own.gauge_body == gauge["label"]
    dim = own.x.shape[1]
    force, arm = np.zeros((rows.sum(), 3)), np.zeros((rows.sum(), 3))   # 2D padded to 3D
    force[:, :dim] = own.m[rows, None] * own.a[rows]
    arm[:, :dim] = own.x[rows] - gauge["centre"]
    return np.concatenate([force.sum(axis=0), np.cross(arm, force).sum(axis=0)])


def force_value(total: np.ndarray, dim: int) -> tuple:
    """The columns of `gauge_columns` from the ranks' summed `body_load`: in 2D (x, z) the
    moment counter-clockwise in the x-z view (as a rotation's angle)."""
    if dim == 3:
        return tuple(total)
    return total[0], total[1], total[5]


def nearby(gauge: dict, own, p: np.ndarray, reach: float) -> dict:
    """This rank's fluid particles that the gauge needs: {field: rows} of `SENT_FIELDS`.

    ``own`` holds the owned rows, ``p`` their pressure, ``reach`` the kernel support (m).
    """
    fluid = own.kind == FLUID
    x = own.x
    if gauge["type"] == "front":
        pick = np.zeros(len(x), bool)
        if fluid.any():
            pick[np.flatnonzero(fluid)[np.argmax(x[fluid, gauge["axis"]])]] = True
    elif gauge["type"] == "runup":
        rel = x - gauge["origin"]
        along = rel @ gauge["tangent"]
        wet = fluid & (rel @ gauge["normal"] <= gauge["band"]) & (along >= 0.0) & \
            (along <= gauge["length"])
        pick = np.zeros(len(x), bool)
        if wet.any():
            pick[np.flatnonzero(wet)[np.argmax(x[wet, -1])]] = True
    elif gauge["type"] == "water_level":
        horizontal = np.asarray(gauge["position"], float)
        pick = fluid & np.all(np.abs(x[:, :-1] - horizontal) < reach, axis=1)
    else:
        point = np.asarray(gauge.get("at", gauge["position"]), float)
        pick = fluid & np.all(np.abs(x - point) < reach, axis=1)
    rows = {"id": own.id, "x": x, "m": own.m, "rho": own.rho, "p": p}
    return {name: rows[name][pick] for name in SENT_FIELDS}


def merge(parts: list[dict]) -> dict:
    """The ranks' `nearby` rows as one set, ordered by particle id."""
    rows = {name: np.concatenate([part[name] for part in parts]) for name in SENT_FIELDS}
    order = np.argsort(rows["id"], kind="stable")
    return {name: values[order] for name, values in rows.items()}


def evaluate(gauge: dict, near: dict, kernel, h: float, dim: int, bottom: float, top: float,
             dp: float, counts: dict | None = None) -> float:
    """The gauge's value from the merged nearby particles (NaN where it sees no fluid);
    ``counts`` gains the points where an MLS or a wall gauge's sum fell back to Shepard."""
    if gauge["type"] == "front":
        return float(near["x"][:, gauge["axis"]].max()) if len(near["id"]) else -np.inf
    if gauge["type"] == "runup":
        return float(near["x"][:, -1].max()) if len(near["id"]) else float("nan")
    vol = near["m"] / near["rho"]
    if gauge["type"] == "water_level":
        if not len(near["id"]):
            return float("nan")
        reach = kernel.support * h
        heights = level_heights(bottom, top, dp, near["x"][:, -1].min() - reach,
                                near["x"][:, -1].max() + reach)
        fraction = volume_fraction(level_points(gauge["position"], heights, dim), near["x"], vol,
                                   kernel, h)
        return level_from_fraction(heights, fraction)
    if "surface" in gauge:
        value, gradient, corrected = corrected_at(gauge["at"], near["x"], near["p"], vol,
                                                  kernel, h)
        if counts is not None and not corrected:
            counts["mls_fallbacks"] = counts.get("mls_fallbacks", 0) + 1
        return float(value + (gauge["surface"] - gauge["at"]) @ gradient)
    point = np.asarray(gauge["position"], float)[None]
    return float(sample(gauge["method"], near["x"], near["p"], vol, kernel, h, point,
                        counts=counts)[0])


FRACTION_CHUNK = 256     # points per block of `volume_fraction` (bounds its memory)


def volume_fraction(points, x, vol, kernel, h: float):
    """sum_j V_j W(s - x_j) at each point s (eq. 40's sum with V_j = m_j/rho_j).

    Points go in blocks, each against only the particles within the kernel's reach of the
    block's vertical span (particles sorted by height), so a deep column stays cheap."""
    points = np.atleast_2d(points)
    reach = kernel.support * h
    order = np.argsort(x[:, -1], kind="stable")
    xs, vs = x[order], vol[order]
    out = np.empty(len(points))
    for start in range(0, len(points), FRACTION_CHUNK):
        block = points[start:start + FRACTION_CHUNK]
        lo = np.searchsorted(xs[:, -1], block[:, -1].min() - reach, "left")
        hi = np.searchsorted(xs[:, -1], block[:, -1].max() + reach, "right")
        r = np.linalg.norm(block[:, None, :] - xs[None, lo:hi, :], axis=2)
        out[start:start + len(block)] = (kernel.value(r, h, x.shape[1]) * vs[None, lo:hi]).sum(axis=1)
    return out


def level_heights(bottom: float, top: float, dp: float, low: float, high: float) -> np.ndarray:
    """Sample heights of a water-level gauge: every dp/4 from bottom to top, only those within
    [low, high] (where the fluid near the gauge can reach: the domain may be far taller)."""
    step = 0.25 * dp
    first = max(math.floor((low - bottom) / step), 0)
    stop = min(math.ceil((top - bottom) / step), math.ceil((high - bottom) / step) + 1)
    return bottom + np.arange(first, max(stop, first)) * step


def level_points(position, heights, dim: int) -> np.ndarray:
    return np.column_stack([np.broadcast_to(np.asarray(position, float), (len(heights), dim - 1)),
                            heights])


def level_from_fraction(heights, fraction) -> float:
    """Where the fluid volume fraction falls through 1/2 above the highest wet sample, linearly
    interpolated to the next sample (a wave gauge must resolve far less than the dp/4 spacing
    of the samples: a wave 10 dp high is 40 samples); NaN if dry."""
    wet = fraction >= 0.5
    if not wet.any():
        return float("nan")
    k = int(np.nonzero(wet)[0].max())
    if k + 1 == len(heights):
        return float(heights[k])
    share = (fraction[k] - 0.5) / (fraction[k] - fraction[k + 1])
    return float(heights[k] + share * (heights[k + 1] - heights[k]))
