"""Gauges: quantities measured from the particles during a run (no I/O; `parsph.io` writes them).

``front``: coordinate of the foremost fluid particle along an axis (dam-break surge front).
``water_level``: free-surface elevation at a horizontal position: the highest point of the
vertical line where the kernel-weighted fluid volume fraction sum_j (m_j/rho_j) W reaches 1/2
(the convention of DualSPHysics' GaugeSWL).  ``pressure``: SPH interpolation of p at a point
with Shepard normalisation (eqs. 41 and 57) over fluid particles.
"""
from __future__ import annotations

import numpy as np

from .particles import FLUID


def front(ps, axis: int = 0) -> float:
    return float(np.max(ps.x[ps.kind == FLUID, axis]))


def shepard_at(points, ps, name: str, kernel, h: float):
    """Shepard-normalised SPH interpolation (eq. 57 with dv = m/rho) of field ``name`` over fluid
    particles at ``points`` (k, dim); NaN where no fluid particle is within the support."""
    fluid = ps.kind == FLUID
    x = ps.x[fluid]
    vol = ps.m[fluid] / ps.rho[fluid]
    values = ps.fields[name][fluid]
    out = np.full(len(points), np.nan)
    reach = kernel.support * h
    for k, s in enumerate(np.atleast_2d(points)):
        near = np.all(np.abs(x - s) < reach, axis=1)
        r = np.linalg.norm(x[near] - s, axis=1)
        w = kernel.value(r, h, ps.dim) * vol[near]
        if w.sum() > 0:
            out[k] = float(np.dot(w, values[near]) / w.sum())
    return out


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


def water_level(ps, position, kernel, h: float, dp: float, bottom: float, top: float) -> float:
    """Free-surface elevation above ``position`` (x in 2D, (x, y) in 3D); NaN if dry."""
    heights = np.arange(bottom, top, 0.25 * dp)
    pts = np.column_stack([np.broadcast_to(np.asarray(position, float), (len(heights), ps.dim - 1)),
                           heights])
    wet = volume_fraction(pts, ps, kernel, h) >= 0.5
    return float(heights[np.nonzero(wet)[0].max()]) if wet.any() else float("nan")


def pressure(ps, position, kernel, h: float) -> float:
    return float(shepard_at(np.asarray(position, float)[None, :], ps, "p", kernel, h)[0])
