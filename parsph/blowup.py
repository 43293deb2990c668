"""What a run that goes wrong looks like, found on one rank's particles (no MPI, no I/O): the
first non-finite state, particle out of the domain or density out of the band, as the one-line
diagnosis the run stops with (`parsph.simulation.Simulation.check` agrees on it across ranks)."""
from __future__ import annotations

import numpy as np

from .particles import FLUID


def local_problem(own, rho0: float, domain_min, domain_max, periodic_axes, density_band,
                  step: int, t: float) -> str:
    """'' when the rows are sound, else the diagnosis naming the particle."""
    where = f"at step {step}, t = {t:.6g} s"
    finite = np.isfinite(own.rho) & np.all(np.isfinite(own.x), axis=1) & \
        np.all(np.isfinite(own.v), axis=1)
    if not finite.all():
        i = int(np.argmin(finite))
        return (f"non-finite state: particle id {own.id[i]} at x = {own.x[i].tolist()}, "
                f"v = {own.v[i].tolist()}, rho = {own.rho[i]} {where}")
    lo, hi = np.asarray(domain_min), np.asarray(domain_max)
    out = np.any(((own.x < lo) | (own.x > hi)) & ~periodic_axes, axis=1)
    if out.any():
        i = int(np.argmax(out))
        return (f"particle id {own.id[i]} left the domain at x = {own.x[i].tolist()} "
                f"(domain {lo.tolist()} .. {hi.tolist()}) {where}")
    low, high = density_band
    ratio = own.rho / rho0
    bad = (ratio < low) | (ratio > high)
    if bad.any():
        i = int(np.argmax(np.abs(ratio - 1.0)))
        return (f"density out of band: particle id {own.id[i]} at x = {own.x[i].tolist()} "
                f"has rho = {own.rho[i]:.6g} kg/m^3 = {ratio[i]:.4g} rho0, outside "
                f"checks.density_band = [{low:g}, {high:g}] {where}")
    return ""


def largest_acceleration(own) -> tuple:
    """(|a|, id, x) of the rows' fluid particle with the largest acceleration ((-1, -1, []) if
    none; a wall's a is the fluid's force on it, not a motion)."""
    fluid = np.flatnonzero(own.kind == FLUID)
    if not len(fluid):
        return -1.0, -1, []
    acc = np.sqrt(np.einsum("ij,ij->i", own.a[fluid], own.a[fluid]))
    i = int(fluid[np.argmax(acc)])
    return float(acc.max()), int(own.id[i]), own.x[i].tolist()


def collapse_message(dt: float, floor: float, dt_floor: float, worst: tuple, step: int,
                     t: float) -> str:
    """The time step fell below the floor: the diagnosis naming the ``worst`` particle."""
    return (f"time step collapsed: dt = {dt:.3g} s < floor {floor:.3g} s "
            f"(checks.dt_floor = {dt_floor:g} of cfl h/c0); largest "
            f"acceleration |a| = {worst[0]:.3g} m/s^2 at particle id {worst[1]}, "
            f"x = {worst[2]}, step {step}, t = {t:.6g} s")
