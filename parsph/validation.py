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
