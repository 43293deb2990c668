"""Gauges: quantities measured from the particles during a run (no I/O; `parsph.io` writes them).

``front``: coordinate of the foremost fluid particle along an axis (dam-break surge front).
``water_level``: free-surface elevation at a horizontal position: the highest point of the
vertical line where the kernel-weighted fluid volume fraction sum_j (m_j/rho_j) W reaches 1/2
(the convention of DualSPHysics' GaugeSWL).  ``pressure``: SPH interpolation of p at a point
with Shepard normalisation (eqs. 41 and 57) over fluid particles.  Each gauge is computed
from sums (or a maximum) over particles, so the values from disjoint sets of particles combine
exactly: the run loop adds them over ranks.
"""
from __future__ import annotations

import numpy as np

from .particles import FLUID


def front(ps, axis: int = 0) -> float:
    """Foremost fluid coordinate (-inf without fluid, so a maximum over ranks is right)."""
    x = ps.x[ps.kind == FLUID, axis]
    return float(x.max()) if len(x) else -np.inf


def shepard_sums(points, ps, name: str, kernel, h: float):
    """Numerator and denominator of the Shepard-normalised SPH interpolation (eq. 57 with
    dv = m/rho) of field ``name`` over fluid particles at ``points`` (k, dim).  Sums, so that
    partial sums over disjoint sets of particles (ranks) add up."""
    fluid = ps.kind == FLUID
    x = ps.x[fluid]
    vol = ps.m[fluid] / ps.rho[fluid]
    values = ps.fields[name][fluid]
    pts = np.atleast_2d(points)
    num, den = np.zeros(len(pts)), np.zeros(len(pts))
    reach = kernel.support * h
    for k, s in enumerate(pts):
        near = np.all(np.abs(x - s) < reach, axis=1)
        r = np.linalg.norm(x[near] - s, axis=1)
        w = kernel.value(r, h, ps.dim) * vol[near]
        num[k], den[k] = np.dot(w, values[near]), w.sum()
    return num, den


def volume_fraction(points, ps, kernel, h: float):
    """sum_j (m_j/rho_j) W(s - x_j) over fluid particles at each point (eq. 40's sum)."""
    fluid = ps.kind == FLUID
    x = ps.x[fluid]
    vol = ps.m[fluid] / ps.rho[fluid]
    reach = kernel.support * h
    pts = np.atleast_2d(points)
    near = np.all((x >= pts.min(axis=0) - reach) & (x <= pts.max(axis=0) + reach), axis=1)
    xn, vn = x[near], vol[near]
    r = np.linalg.norm(pts[:, None, :] - xn[None, :, :], axis=2)
    return (kernel.value(r, h, ps.dim) * vn[None, :]).sum(axis=1)


def level_heights(bottom: float, top: float, dp: float) -> np.ndarray:
    """Sample heights of a water-level gauge: every dp/4 from bottom to top."""
    return np.arange(bottom, top, 0.25 * dp)


def level_points(position, heights, dim: int) -> np.ndarray:
    return np.column_stack([np.broadcast_to(np.asarray(position, float), (len(heights), dim - 1)),
                            heights])


def level_from_fraction(heights, fraction) -> float:
    """Highest sample height where the fluid volume fraction reaches 1/2; NaN if dry."""
    wet = fraction >= 0.5
    return float(heights[np.nonzero(wet)[0].max()]) if wet.any() else float("nan")
