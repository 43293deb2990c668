"""Mechanical energy of a weakly compressible SPH state (kinetic + gravity + elastic).

With the Tait equation (eq. 85) the fluid stores elastic energy: per unit mass,
e(rho) = int_{rho0}^{rho} p(r)/r^2 dr  (the first law for isentropic flow, de = p/rho^2 drho),
which for p = B((r/rho0)^gamma - 1) integrates to
    e = B/(gamma - 1) (rho^(gamma-1) - rho0^(gamma-1)) / rho0^gamma + B (1/rho - 1/rho0),
(gamma = 1: B ln(rho/rho0)/rho0 + B (1/rho - 1/rho0)); e >= 0 with its minimum 0 at rho0.  The
ideal equations conserve kinetic + potential + elastic energy; artificial viscosity only takes
energy away, so a total that grows means numerical energy creation (an instability).
"""
from __future__ import annotations

import numpy as np

from ..particles import FLUID


def elastic_energy_per_mass(rho, rho0: float, b: float, gamma: float) -> np.ndarray:
    rho = np.asarray(rho, dtype=float)
    tension = b * (1.0 / rho - 1.0 / rho0)
    if gamma == 1.0:
        return b * np.log(rho / rho0) / rho0 + tension
    return b / (gamma - 1.0) * (rho ** (gamma - 1.0) - rho0 ** (gamma - 1.0)) / rho0 ** gamma + tension


def energy_sums(x, v, rho, m, kind, gravity, datum, rho0: float, b: float, gamma: float) -> np.ndarray:
    """[kinetic, potential, elastic] summed over the given rows: kinetic and potential (relative
    to ``datum``, a point) of the fluid, elastic of every particle (walls store it too)."""
    fluid = kind == FLUID
    kinetic = 0.5 * np.sum(m[fluid] * np.einsum("ij,ij->i", v[fluid], v[fluid]))
    potential = -np.sum(m[fluid] * ((x[fluid] - np.asarray(datum)) @ np.asarray(gravity)))
    elastic = np.sum(m * elastic_energy_per_mass(rho, rho0, b, gamma))
    return np.array([kinetic, potential, elastic])
