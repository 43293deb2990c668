"""Comparisons of runs with published data (used by the tests and by tools/)."""
from __future__ import annotations

import math

import numpy as np

G = 9.81


def front_arrival_times(times, fronts, a: float, z_levels, g: float = G) -> np.ndarray:
    """Dimensionless time T = t sqrt(2g/a) at which the surge front first reaches Z = x/a."""
    t = np.asarray(times)
    z = np.maximum.accumulate(np.asarray(fronts) / a)     # first arrival: the front never retreats
    scale = math.sqrt(2 * g / a)
    return np.array([np.interp(level, z, t * scale, left=np.nan, right=np.nan) for level in z_levels])


def experimental_band(datasets, z_levels, widen: float = 0.1) -> np.ndarray:
    """(low, high) of T at each Z over several (T, Z) data sets, widened by ``widen`` of T."""
    at = np.array([[np.interp(z, d["Z"], d["T"]) for z in z_levels] for d in datasets])
    return np.stack([at.min(axis=0) * (1 - widen), at.max(axis=0) * (1 + widen)], axis=1)


def still_water_metrics(sim, gauge_csv, y_gauge: float, depth: float, g: float = G) -> dict:
    """Measures of a tank at rest after a run: the largest fluid speed over sqrt(g H), the largest
    relative error of the gauge pressure against rho0 g (H - y) over the second half of the run,
    and the lowest fluid particle."""
    from .io.tables import read_gauge
    from .particles import FLUID
    fluid = sim.ps.kind == FLUID
    t, p = (np.asarray(v) for v in read_gauge(gauge_csv))
    expected = sim.const.rho0 * g * (depth - y_gauge)
    late = p[t > 0.5 * t[-1]]
    return {"speed_ratio": float(np.linalg.norm(sim.ps.v[fluid], axis=1).max() / math.sqrt(g * depth)),
            "pressure_error": float(np.max(np.abs(late / expected - 1))),
            "pressure_mean_error": float(np.mean(late / expected - 1)),
            "lowest_fluid": float(sim.ps.x[fluid, -1].min())}
